/* Madgwick filter, float32: the rarely used part of the API (see madgwick_f32.c for init and
 * the update path): start-up from the first sample, set_quaternion, Euler, gravity, linear
 * acceleration and the objective residual. A separate object, so that an application links
 * only what it calls. */
#include <stddef.h>

#include "imuq/madgwick_f32.h"
#include "imuq_math.h"
#include "madgwick_f32_internal.h"

#define NORM_SQ_MIN IMUQ_MADGWICK_NORM_SQ_MIN
#define MAG_HORIZ_SQ_MIN IMUQ_MADGWICK_MAG_HORIZ_SQ_MIN

/* Saturation bound of the linear-acceleration inputs: far above any sensor, and low enough that
 * acc - g_norm up and its rotation cannot overflow. */
#define LIN_ACC_MAX 1e30f

/* x - x is 0 for finite x and NaN for +-Inf and NaN. */
static bool finite3(imuq_vec3_f32_t v)
{
    return IMUQ_ISFINITE((v.x - v.x) + (v.y - v.y) + (v.z - v.z));
}


void imuq_madgwick_first_sample_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t a,
                                    imuq_vec3_f32_t m, bool use_mag)
{
    imuq_quat_f32_t qt;
    uint32_t flags = IMUQ_MADGWICK_FLAG_INITIALISED;
    (void)imuq_quat_from_gravity_f32(a, IMUQ_EARTH_NWU, &qt);
    if (use_mag) {
        const imuq_vec3_f32_t h = imuq_quat_rotate_f32(qt, m);
        const float hxy = h.x * h.x + h.y * h.y;
        const float m2 = imuq_vec3_norm_sq_f32(m);
        if (hxy > MAG_HORIZ_SQ_MIN * m2 && m2 > NORM_SQ_MIN) {
            /* rotate about up by -heading so that the horizontal field points north (+x) */
            const float half = -0.5f * IMUQ_ATAN2F(h.y, h.x);
            imuq_quat_f32_t qz;
            qz.w = IMUQ_COSF(half);
            qz.x = 0.0f;
            qz.y = 0.0f;
            qz.z = IMUQ_SINF(half);
            (void)imuq_quat_normalize_f32(imuq_quat_mul_f32(qz, qt), &qt);
        } else {
            flags |= IMUQ_MADGWICK_FLAG_IMU_ONLY;
        }
    }
    imuq_madgwick_store_quat(self, qt);
    self->flags = flags;
}

imuq_status_t imuq_madgwick_set_quaternion_f32(imuq_madgwick_f32_t *self, imuq_quat_f32_t q)
{
    imuq_quat_f32_t n;
    imuq_status_t st;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_madgwick_is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    st = imuq_quat_normalize_f32(q, &n);
    if (st != IMUQ_OK) {
        return st;
    }
    imuq_madgwick_store_quat(
        self, imuq_quat_mul_f32(imuq_quat_conj_f32(imuq_madgwick_frame_from_nwu(self->earth)), n));
    self->flags |= IMUQ_MADGWICK_FLAG_INITIALISED;
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_get_euler_f32(const imuq_madgwick_f32_t *self, imuq_euler_f32_t *out)
{
    if (self == NULL || out == NULL) {
        if (out != NULL) {
            out->roll = 0.0f;
            out->pitch = 0.0f;
            out->yaw = 0.0f;
        }
        return IMUQ_ERR_NULL;
    }
    return imuq_quat_to_euler_f32(imuq_madgwick_get_quat_f32(self), out);
}

imuq_vec3_f32_t imuq_madgwick_get_gravity_f32(const imuq_madgwick_f32_t *self)
{
    const imuq_vec3_f32_t up = {0.0f, 0.0f, 1.0f};
    if (self == NULL || !imuq_madgwick_is_ready(self)) {
        return up;
    }
    return imuq_quat_rotate_inv_f32(imuq_madgwick_nwu_quat(self), up);
}

imuq_status_t imuq_madgwick_get_linear_accel_f32(const imuq_madgwick_f32_t *self,
                                                 imuq_vec3_f32_t acc, float g_norm,
                                                 imuq_vec3_f32_t *sensor, imuq_vec3_f32_t *earth)
{
    const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    imuq_vec3_f32_t lin;
    imuq_status_t st = IMUQ_OK;
    if (self == NULL) {
        st = IMUQ_ERR_NULL;
    } else if (!finite3(acc) || !IMUQ_ISFINITE(g_norm)) {
        st = IMUQ_ERR_NOT_FINITE;
    } else {
        /* valid input: st stays IMUQ_OK */
    }
    if (st != IMUQ_OK) {
        if (sensor != NULL) {
            *sensor = zero;
        }
        if (earth != NULL) {
            *earth = zero;
        }
        return st;
    }
    {
        /* saturate acc and g_norm at +-LIN_ACC_MAX (one loop: the code stays small) */
        float v[4];
        imuq_vec3_f32_t a;
        int i;
        v[0] = acc.x;
        v[1] = acc.y;
        v[2] = acc.z;
        v[3] = g_norm;
        for (i = 0; i < 4; ++i) {
            if (IMUQ_FABSF(v[i]) > LIN_ACC_MAX) {
                v[i] = (v[i] > 0.0f) ? LIN_ACC_MAX : -LIN_ACC_MAX;
            }
        }
        a.x = v[0];
        a.y = v[1];
        a.z = v[2];
        lin = imuq_vec3_sub_f32(a, imuq_vec3_scale_f32(imuq_madgwick_get_gravity_f32(self), v[3]));
    }
    if (sensor != NULL) {
        *sensor = lin;
    }
    if (earth != NULL) {
        *earth = imuq_quat_rotate_f32(imuq_madgwick_get_quat_f32(self), lin);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_residual_f32(const imuq_madgwick_f32_t *self, imuq_vec3_f32_t acc,
                                         imuq_vec3_f32_t mag, float *out)
{
    imuq_vec3_f32_t a;
    imuq_vec3_f32_t m;
    imuq_vec3_f32_t h;
    imuq_vec3_f32_t b;
    imuq_vec3_f32_t up;
    imuq_vec3_f32_t v;
    imuq_quat_f32_t q;
    imuq_status_t st;
    float fx;
    float fy;
    float fz;
    float gx;
    float gy;
    float gz;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = 0.0f;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_vec3_normalize_f32(acc, &a);
    if (st == IMUQ_OK) {
        st = imuq_vec3_normalize_f32(mag, &m);
    }
    if (st != IMUQ_OK) {
        return st;
    }
    q = imuq_madgwick_nwu_quat(self);
    h = imuq_quat_rotate_f32(q, m);
    b.x = IMUQ_SQRTF(h.x * h.x + h.y * h.y);
    b.y = 0.0f;
    b.z = h.z;
    up.x = 0.0f;
    up.y = 0.0f;
    up.z = 1.0f;
    v = imuq_quat_rotate_inv_f32(q, up);
    fx = v.x - a.x;
    fy = v.y - a.y;
    fz = v.z - a.z;
    v = imuq_quat_rotate_inv_f32(q, b);
    gx = v.x - m.x;
    gy = v.y - m.y;
    gz = v.z - m.z;
    *out = IMUQ_SQRTF(fx * fx + fy * fy + fz * fz + gx * gx + gy * gy + gz * gz);
    return IMUQ_OK;
}

