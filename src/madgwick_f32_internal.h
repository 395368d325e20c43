/* Internal: what src/madgwick_f32.c (init and the update path) and src/madgwick_f32_util.c
 * (start-up from the first sample, set_quaternion, Euler, gravity, linear acceleration,
 * residual) share. Not installed. */
#ifndef IMUQ_INTERNAL_MADGWICK_F32_H
#define IMUQ_INTERNAL_MADGWICK_F32_H

#include "imuq/madgwick_f32.h"

#define IMUQ_MADGWICK_READY_MARK 0xA5u
/* |v|^2 bounds (in the caller's unit squared) for acc and mag: below MIN a vector is "zero",
 * above MAX (or non-finite) the sample is rejected, so that squaring cannot overflow. */
#define IMUQ_MADGWICK_NORM_SQ_MIN 1e-30f
#define IMUQ_MADGWICK_NORM_SQ_MAX 1e30f
/* (sin 0.57 deg)^2: a magnetometer with a smaller horizontal part is "parallel to gravity". */
#define IMUQ_MADGWICK_MAG_HORIZ_SQ_MIN 1e-4f
#define IMUQ_MADGWICK_SQRT_HALF_F 0.70710678118654752f

/* c with q_frame = c (x) q_NWU, indexed by imuq_earth_frame_t (earth is validated by init):
 * ENU +90 deg about up (north (x) -> y), NED half turn about north, NWU identity. */
static const imuq_quat_f32_t imuq_madgwick_frame_c[3] = {
    {IMUQ_MADGWICK_SQRT_HALF_F, 0.0f, 0.0f, IMUQ_MADGWICK_SQRT_HALF_F},
    {0.0f, 1.0f, 0.0f, 0.0f},
    {1.0f, 0.0f, 0.0f, 0.0f}};

static inline imuq_quat_f32_t imuq_madgwick_frame_from_nwu(uint8_t earth)
{
    return imuq_madgwick_frame_c[earth <= (uint8_t)IMUQ_EARTH_NWU ? earth
                                                                  : (uint8_t)IMUQ_EARTH_NWU];
}

static inline imuq_quat_f32_t imuq_madgwick_nwu_quat(const imuq_madgwick_f32_t *self)
{
    imuq_quat_f32_t q;
    q.w = self->q[0];
    q.x = self->q[1];
    q.y = self->q[2];
    q.z = self->q[3];
    return q;
}

static inline void imuq_madgwick_store_quat(imuq_madgwick_f32_t *self, imuq_quat_f32_t q)
{
    self->q[0] = q.w;
    self->q[1] = q.x;
    self->q[2] = q.y;
    self->q[3] = q.z;
}

static inline bool imuq_madgwick_is_ready(const imuq_madgwick_f32_t *self)
{
    return self->ready == IMUQ_MADGWICK_READY_MARK;
}

/* First valid sample (madgwick_f32_util.c): tilt from acc, heading from mag (when use_mag and
 * usable); acc is usable (the caller checked its norm). Sets the quaternion and the flags
 * (INITIALISED, plus IMU_ONLY when mag was requested but unusable). */
void imuq_madgwick_first_sample_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t a,
                                    imuq_vec3_f32_t m, bool use_mag);

#endif /* IMUQ_INTERNAL_MADGWICK_F32_H */
