/* Internal: what src/filter/madgwick_q30.c (init and the update path) and src/filter/madgwick_q30_util.c
 * (start-up from the first sample, set_quaternion, raw-count updates, Euler, gravity, linear
 * acceleration) share: integer helpers and state access. Integer-only. Not installed. */
#ifndef IMUQ_INTERNAL_MADGWICK_Q30_H
#define IMUQ_INTERNAL_MADGWICK_Q30_H

#include <stdbool.h>

#include "imuq/madgwick_q30.h"
#include "../math/fixed_internal.h"

#define READY_MARK 1u /* the one init marker of the filters: ready == 1u */
/* 1e-4 in Q30: |h_xy|^2 below this (unit m): field parallel to the vertical */
#define MAG_HORIZ_SQ_MIN_Q30 107374
#define SQRT_HALF_Q30 ((int32_t)759250125)

/* ---- integer helpers --------------------------------------------------------------------- */
/* Shifts, rounding, saturation and the 32 x 32 -> 64 products are the math layer's
 * (fixed_internal.h: one multiply rule per core; one SMULL on ARMv7-M, four MULS on ARMv6-M). */
static inline int32_t asr(int32_t x, unsigned n)
{
    return fx_asr32(x, n);
}

/* round(a b / 2^14), round(a b / 2^15) for |a b| < 2^31 - 2^14 */
static inline int32_t mul14(int32_t a, int32_t b)
{
    return asr(a * b + 0x2000, 14);
}

static inline int32_t mul15(int32_t a, int32_t b)
{
    return asr(a * b + 0x4000, 15);
}

/* round(a b / 2^30) within 2 LSB, in 32-bit arithmetic, for |a| < 1.75 2^30 (a Q1.30
 * component) and |b| <= 2^28 (a small Q1.30 increment). a = ah 2^15 + al, b = bh 2^15 + bl
 * (al, bl in [0, 2^15)): |ah bh| < 2^29, |ah bl| < 1.75 2^30, al bh < 2^28; al bl / 2^30 < 1
 * is dropped. */
static inline int32_t mulq30s(int32_t a, int32_t b)
{
    const int32_t ah = asr(a, 15);
    const int32_t bh = asr(b, 15);
    const uint32_t alu = (uint32_t)a & 0x7FFFu;
    const uint32_t blu = (uint32_t)b & 0x7FFFu;
    const int32_t al = (int32_t)alu;
    const int32_t bl = (int32_t)blu;
    return ah * bh + asr(ah * bl + 0x4000, 15) + asr(al * bh + 0x4000, 15);
}

/* ---- state helpers ----------------------------------------------------------------------- */
static inline imuq_quat_q30_t frame_from_nwu(uint8_t earth)
{
    imuq_quat_q30_t c = {IMUQ_Q30_ONE, 0, 0, 0};
    if (earth == (uint8_t)IMUQ_EARTH_ENU) {
        c.w = SQRT_HALF_Q30;
        c.z = SQRT_HALF_Q30;
    } else if (earth == (uint8_t)IMUQ_EARTH_NED) {
        c.w = 0;
        c.x = IMUQ_Q30_ONE;
    } else {
        /* NWU: the identity */
    }
    return c;
}

static inline imuq_quat_q30_t nwu_quat(const imuq_madgwick_q30_t *self)
{
    imuq_quat_q30_t q;
    q.w = self->q[0];
    q.x = self->q[1];
    q.y = self->q[2];
    q.z = self->q[3];
    return q;
}

static inline void store_quat(imuq_madgwick_q30_t *self, imuq_quat_q30_t q)
{
    self->q[0] = q.w;
    self->q[1] = q.x;
    self->q[2] = q.y;
    self->q[3] = q.z;
}

static inline bool is_ready(const imuq_madgwick_q30_t *self)
{
    return self->ready == READY_MARK;
}

/* First valid sample (madgwick_q30_util.c): a15, m15 Q15 unit vectors; use_mag false for IMU.
 * Sets the quaternion and the flags. */
void imuq_madgwick_first_sample_q30(imuq_madgwick_q30_t *self, const int32_t *a15,
                                    const int32_t *m15, bool use_mag);

#endif /* IMUQ_INTERNAL_MADGWICK_Q30_H */
