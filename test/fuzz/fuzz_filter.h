/* Shared by the filter fuzz drivers (fuzz_filter_f32.h, fuzz_filter_q30.h): what a driver
 * knows about a filter's state without knowing its type, the actions an op byte can select,
 * and the check that a rejected sample left the state alone.
 *
 * Why function pointers over wrappers: a driver calls the filter through a table whose
 * functions take `void *self`; calling imuq_madgwick_reset_f32 through a pointer of another
 * type would be undefined behaviour, so each table entry is a one-line wrapper, generated per
 * filter by the FZF_*_FILTER macros (every filter of one type follows the same naming). */
#ifndef IMUQ_FUZZ_FILTER_H
#define IMUQ_FUZZ_FILTER_H

#include "fuzz_util.h"

#include "imuq/status.h"

/* What op % 16 selects. FZF_UPDATE is 0, so a table names only the other actions:
 * f32: update_imu / update_marg, chosen by op bit 4;
 * q30: update_imu_raw / update_marg_raw, chosen by op bit 4 (op bit 5: a 32-bit dt). */
typedef enum fzf_action {
    FZF_UPDATE = 0,
    FZF_RESET,
    FZF_SET_QUAT,
    FZF_GETTERS,
    FZF_UPDATE_Q_IMU, /* q30: update_imu with Q-format vectors and a UQ0.32 dt */
    FZF_UPDATE_Q_MARG /* q30: update_marg, likewise */
} fzf_action_t;

/* Where a filter keeps its rejection counter and flags word (both uint32_t). */
typedef struct fzf_layout {
    size_t size;            /* sizeof the state struct */
    size_t off_rejected;    /* offsetof(state, rejected) */
    size_t off_flags;       /* offsetof(state, flags) */
    uint32_t flag_rejected; /* the filter's ..._FLAG_REJECTED bit */
} fzf_layout_t;

#define FZF_LAYOUT(state_t, flag)                                                             \
    {sizeof(state_t), offsetof(state_t, rejected), offsetof(state_t, flags), (flag)}

/* The three state slots a driver needs: the filter, its copy before a call, and scratch. */
typedef struct fzf_slots {
    void *f;
    void *before;
    void *cmp;
} fzf_slots_t;

static inline fzf_slots_t fzf_slots(void *three_states, size_t size)
{
    fzf_slots_t s;
    unsigned char *p = (unsigned char *)three_states;
    s.f = p;
    s.before = p + size;
    s.cmp = p + 2U * size;
    return s;
}

static inline uint32_t fzf_u32_at(const void *state, size_t off)
{
    uint32_t v;
    memcpy(&v, (const unsigned char *)state + off, sizeof v);
    return v;
}

/* Status s != IMUQ_OK was returned for a sample: the state must be unchanged except the
 * rejection counter (one more, or saturated) and the flags word (REJECTED set). Byte copies,
 * so padding counts too. */
static inline void fzf_check_rejected(const fzf_layout_t *l, const fzf_slots_t *st,
                                      uint32_t flags_now, imuq_status_t s, const char *what)
{
    const uint32_t rej_before = fzf_u32_at(st->before, l->off_rejected);
    const uint32_t rej_now = fzf_u32_at(st->f, l->off_rejected);
    unsigned char *cmp = (unsigned char *)st->cmp;
    memcpy(cmp, st->f, l->size);
    memcpy(cmp + l->off_rejected, (const unsigned char *)st->before + l->off_rejected,
           sizeof(uint32_t));
    memcpy(cmp + l->off_flags, (const unsigned char *)st->before + l->off_flags,
           sizeof(uint32_t));
    FZ_CHECK(memcmp(st->before, cmp, l->size) == 0,
             "%s: rejected sample (status %d) changed the state", what, (int)s);
    FZ_CHECK(rej_now == rej_before + 1U || rej_before == UINT32_MAX,
             "%s: rejection counter %u -> %u", what, (unsigned)rej_before, (unsigned)rej_now);
    FZ_CHECK((flags_now & l->flag_rejected) != 0U, "%s: REJECTED flag not set", what);
}

#endif /* IMUQ_FUZZ_FILTER_H */
