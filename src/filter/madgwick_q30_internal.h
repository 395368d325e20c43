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

/* ---- integer helpers: the math layer's (fixed_internal.h) ------------------------------ */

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

#endif /* IMUQ_INTERNAL_MADGWICK_Q30_H */
