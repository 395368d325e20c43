/* Madgwick filter, integer-only fixed point: the rarely used part of the API (see
 * madgwick_q30.c for init, the update path and the start-up from the first sample):
 * set_quat, the residual, the raw-count updates, Euler, gravity and linear acceleration. A separate
 * object, so that an application links only what it calls. No float, no division. */
#include <stddef.h>

#include "imuq/madgwick_q30.h"
#include "madgwick_q30_internal.h"

imuq_status_t imuq_madgwick_set_quat_q30(imuq_madgwick_q30_t *self, imuq_quat_q30_t q)
{
    imuq_quat_q30_t n;
    imuq_status_t st;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    st = imuq_quat_normalize_q30(q, &n);
    if (st != IMUQ_OK) {
        return st;
    }
    (void)imuq_quat_normalize_q30(
        imuq_quat_mul_q30(imuq_quat_conj_q30(frame_from_nwu(self->earth)), n), &n);
    store_quat(self, n);
    self->flags |= IMUQ_MADGWICK_FLAG_INITIALISED;
    return IMUQ_OK;
}

/* raw counts * gyro_lsb_q37 -> Q6.25 rad/s (>> 12), saturating */
static imuq_vec3_q25_t gyro_from_raw(const imuq_madgwick_q30_t *self, const int16_t *g)
{
    imuq_vec3_q25_t r;
    r.x = fx_sat32(fx_rshr64_lim(fx_mul64_inl(g[0], self->gyro_lsb_q37), 12));
    r.y = fx_sat32(fx_rshr64_lim(fx_mul64_inl(g[1], self->gyro_lsb_q37), 12));
    r.z = fx_sat32(fx_rshr64_lim(fx_mul64_inl(g[2], self->gyro_lsb_q37), 12));
    return r;
}

static imuq_vec3_q16_t vec_from_raw(const int16_t *v)
{
    imuq_vec3_q16_t r;
    r.x = v[0];
    r.y = v[1];
    r.z = v[2];
    return r;
}

imuq_status_t imuq_madgwick_update_imu_raw_q30(imuq_madgwick_q30_t *self, const int16_t gyr[3],
                                               const int16_t acc[3], uint32_t dt_us)
{
    if (self == NULL || gyr == NULL || acc == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    return imuq_madgwick_update_imu_q30(self, gyro_from_raw(self, gyr), vec_from_raw(acc),
                                        imuq_dt_from_us_q32(dt_us));
}

imuq_status_t imuq_madgwick_update_marg_raw_q30(imuq_madgwick_q30_t *self, const int16_t gyr[3],
                                                const int16_t acc[3], const int16_t mag[3],
                                                uint32_t dt_us)
{
    if (self == NULL || gyr == NULL || acc == NULL || mag == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    return imuq_madgwick_update_marg_q30(self, gyro_from_raw(self, gyr), vec_from_raw(acc),
                                         vec_from_raw(mag), imuq_dt_from_us_q32(dt_us));
}

imuq_status_t imuq_madgwick_get_euler_q30(const imuq_madgwick_q30_t *self, imuq_euler_q29_t *out)
{
    if (self == NULL || out == NULL) {
        if (out != NULL) {
            out->roll = 0;
            out->pitch = 0;
            out->yaw = 0;
        }
        return IMUQ_ERR_NULL;
    }
    return imuq_quat_to_euler_q30(imuq_madgwick_get_quat_q30(self), out);
}

imuq_vec3_q30_t imuq_madgwick_get_gravity_q30(const imuq_madgwick_q30_t *self)
{
    imuq_vec3_q30_t up = {0, 0, IMUQ_Q30_ONE};
    if (self == NULL || !is_ready(self)) {
        return up;
    }
    return imuq_quat_rotate_inv_q30(nwu_quat(self), up);
}

imuq_status_t imuq_madgwick_get_linear_accel_q30(const imuq_madgwick_q30_t *self,
                                                 imuq_vec3_q16_t acc, imuq_q16_t g_norm,
                                                 imuq_vec3_q16_t *sensor, imuq_vec3_q16_t *earth)
{
    imuq_vec3_q16_t lin = {0, 0, 0};
    imuq_vec3_q30_t up;
    if (self == NULL) {
        if (sensor != NULL) {
            *sensor = lin;
        }
        if (earth != NULL) {
            *earth = lin;
        }
        return IMUQ_ERR_NULL;
    }
    up = imuq_madgwick_get_gravity_q30(self);
    lin.x = imuq_sub_sat_i32(acc.x, imuq_mul_q30(g_norm, up.x));
    lin.y = imuq_sub_sat_i32(acc.y, imuq_mul_q30(g_norm, up.y));
    lin.z = imuq_sub_sat_i32(acc.z, imuq_mul_q30(g_norm, up.z));
    if (sensor != NULL) {
        *sensor = lin;
    }
    if (earth != NULL) {
        *earth = imuq_quat_rotate_q16(imuq_madgwick_get_quat_q30(self), lin);
    }
    return IMUQ_OK;
}

/* |a - b|^2 in Q60 for Q1.30 vectors (|a|, |b| <= 1 + a few LSB: no overflow) */
static uint64_t sq_dist_q60(imuq_vec3_q30_t a, imuq_vec3_q30_t b)
{
    const int64_t dx = (int64_t)a.x - (int64_t)b.x;
    const int64_t dy = (int64_t)a.y - (int64_t)b.y;
    const int64_t dz = (int64_t)a.z - (int64_t)b.z;
    return (uint64_t)(dx * dx) + (uint64_t)(dy * dy) + (uint64_t)(dz * dz);
}

imuq_status_t imuq_madgwick_get_residual_q30(const imuq_madgwick_q30_t *self, imuq_vec3_q16_t acc,
                                             imuq_vec3_q16_t mag, imuq_q16_t *out)
{
    const imuq_vec3_q30_t up = {0, 0, IMUQ_Q30_ONE};
    imuq_vec3_q30_t a;
    imuq_vec3_q30_t m;
    imuq_vec3_q30_t h;
    imuq_vec3_q30_t b;
    imuq_quat_q30_t q;
    imuq_status_t st;
    uint64_t s;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = 0;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    st = imuq_vec3_direction_q16(acc, &a);
    if (st == IMUQ_OK) {
        st = imuq_vec3_direction_q16(mag, &m);
    }
    if (st != IMUQ_OK) {
        return st;
    }
    q = nwu_quat(self);
    /* the filter's own reference: b = (|h_xy|, 0, h_z) of h = R m (NWU) */
    h = imuq_quat_rotate_q30(q, m);
    b.x = (int32_t)imuq_isqrt_u64((uint64_t)((int64_t)h.x * h.x) + (uint64_t)((int64_t)h.y * h.y));
    b.y = 0;
    b.z = h.z;
    /* |f|^2 / 2 in Q60: each of the two three-term sums is below 3 * 2^62, halved so that
     * their sum fits uint64: s = |f|^2 2^59 */
    s = (sq_dist_q60(imuq_quat_rotate_inv_q30(q, up), a) >> 1) +
        (sq_dist_q60(imuq_quat_rotate_inv_q30(q, b), m) >> 1);
    /* |f| in Q16 = sqrt(|f|^2 2^32) = sqrt(s / 2^27) */
    *out = (imuq_q16_t)imuq_isqrt_u64(s >> 27);
    return IMUQ_OK;
}
