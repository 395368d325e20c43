/* interp_f32: slerp and nlerp on the shortest path. Conventions: include/imuq/conventions.h. */
#include "imuq/interp_f32.h"

#include <stddef.h>

#include "imuq_math.h"

/* Below this 4-D angle (rad) between the inputs slerp uses the linear weights (1 - t, t):
 * they differ from sin((1 - t) W) / sin W and sin(t W) / sin W by a relative O(W^2) < 1e-8,
 * and sin W itself would be too small to divide by safely. */
#define IMUQ_SLERP_LINEAR_ANGLE 1e-4f

static imuq_quat_f32_t quat_lincomb(float sa, imuq_quat_f32_t a, float sb, imuq_quat_f32_t b)
{
    imuq_quat_f32_t r;
    r.w = sa * a.w + sb * b.w;
    r.x = sa * a.x + sb * b.x;
    r.y = sa * a.y + sb * b.y;
    r.z = sa * a.z + sb * b.z;
    return r;
}

/* Normalises both inputs and flips b onto a's hemisphere. */
static imuq_status_t prepare(imuq_quat_f32_t a, imuq_quat_f32_t b, float t, imuq_quat_f32_t *ua,
                             imuq_quat_f32_t *ub)
{
    imuq_status_t st;
    if (!IMUQ_ISFINITE(t)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    st = imuq_quat_normalize_f32(a, ua);
    if (st == IMUQ_OK) {
        st = imuq_quat_normalize_f32(b, ub);
    }
    if (st != IMUQ_OK) {
        return st;
    }
    if (imuq_quat_dot_f32(*ua, *ub) < 0.0f) {
        *ub = imuq_quat_scale_f32(*ub, -1.0f);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_quat_slerp_f32(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                  imuq_quat_f32_t *out)
{
    imuq_quat_f32_t ua;
    imuq_quat_f32_t ub;
    imuq_quat_f32_t d;
    imuq_quat_f32_t s;
    imuq_status_t st;
    float omega;
    float sa;
    float sb;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = prepare(a, b, t, &ua, &ub);
    if (st != IMUQ_OK) {
        *out = imuq_quat_identity_f32();
        return st;
    }
    /* The 4-D angle W between ua and ub from |ub - ua| and |ub + ua| (accurate at every
     * angle, unlike acos of the dot product near 1). */
    d = imuq_quat_add_f32(ub, imuq_quat_scale_f32(ua, -1.0f));
    s = imuq_quat_add_f32(ub, ua);
    omega = 2.0f * IMUQ_ATAN2F(imuq_quat_norm_f32(d), imuq_quat_norm_f32(s));
    if (omega < IMUQ_SLERP_LINEAR_ANGLE) {
        sa = 1.0f - t;
        sb = t;
    } else {
        const float sin_omega = IMUQ_SINF(omega);
        sa = IMUQ_SINF((1.0f - t) * omega) / sin_omega;
        sb = IMUQ_SINF(t * omega) / sin_omega;
    }
    st = imuq_quat_normalize_f32(quat_lincomb(sa, ua, sb, ub), out);
    return st;
}

imuq_status_t imuq_quat_nlerp_f32(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                  imuq_quat_f32_t *out)
{
    imuq_quat_f32_t ua;
    imuq_quat_f32_t ub;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = prepare(a, b, t, &ua, &ub);
    if (st != IMUQ_OK) {
        *out = imuq_quat_identity_f32();
        return st;
    }
    return imuq_quat_normalize_f32(quat_lincomb(1.0f - t, ua, t, ub), out);
}
