/* vec3_f32: float32 3-vector helpers. Conventions: see include/imuq/conventions.h. */
#include "imuq/vec3_f32.h"

#include <float.h>
#include <stddef.h>

#include "imuq_math.h"
#include "imuq_f32_util.h"

/* Squared norms inside [IMUQ_V3_N2_LO, IMUQ_V3_N2_HI] are computed directly; outside that
 * band the norm rescales by a power of two and normalize divides by the largest magnitude
 * first, so that neither underflow nor overflow can spoil the result. */
#define IMUQ_V3_N2_LO 1e-30f
#define IMUQ_V3_N2_HI 1e30f

imuq_vec3_f32_t imuq_vec3_add_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b)
{
    imuq_vec3_f32_t r;
    r.x = a.x + b.x;
    r.y = a.y + b.y;
    r.z = a.z + b.z;
    return r;
}

imuq_vec3_f32_t imuq_vec3_sub_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b)
{
    imuq_vec3_f32_t r;
    r.x = a.x - b.x;
    r.y = a.y - b.y;
    r.z = a.z - b.z;
    return r;
}

imuq_vec3_f32_t imuq_vec3_scale_f32(imuq_vec3_f32_t a, float s)
{
    imuq_vec3_f32_t r;
    r.x = a.x * s;
    r.y = a.y * s;
    r.z = a.z * s;
    return r;
}

float imuq_vec3_dot_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

imuq_vec3_f32_t imuq_vec3_cross_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b)
{
    imuq_vec3_f32_t r;
    r.x = a.y * b.z - a.z * b.y;
    r.y = a.z * b.x - a.x * b.z;
    r.z = a.x * b.y - a.y * b.x;
    return r;
}

float imuq_vec3_norm_sq_f32(imuq_vec3_f32_t a)
{
    return a.x * a.x + a.y * a.y + a.z * a.z;
}

bool imuq_vec3_is_finite_f32(imuq_vec3_f32_t a)
{
    return IMUQ_ISFINITE(a.x) && IMUQ_ISFINITE(a.y) && IMUQ_ISFINITE(a.z);
}

static float max3(float a, float b, float c)
{
    float m = a;
    if (b > m) {
        m = b;
    }
    if (c > m) {
        m = c;
    }
    return m;
}

float imuq_vec3_norm_f32(imuq_vec3_f32_t a)
{
    const float n2 = imuq_vec3_norm_sq_f32(a);
    float k;
    float k_inv;
    if ((n2 >= IMUQ_V3_N2_LO) && (n2 <= IMUQ_V3_N2_HI)) {
        return IMUQ_SQRTF(n2);
    }
    if (!imuq_vec3_is_finite_f32(a)) {
        /* NaN if any component is NaN, else +Inf */
        return IMUQ_FABSF(a.x) + IMUQ_FABSF(a.y) + IMUQ_FABSF(a.z);
    }
    /* Rescale by a power of two (exact, unlike dividing by the largest component): the norm
     * keeps the rounding of the unscaled path. */
    if (n2 > IMUQ_V3_N2_HI) {
        k = IMUQ_NORM_DOWN;
        k_inv = IMUQ_NORM_DOWN_INV;
    } else {
        k = IMUQ_NORM_UP;
        k_inv = IMUQ_NORM_UP_INV;
    }
    return IMUQ_SQRTF(imuq_vec3_norm_sq_f32(imuq_vec3_scale_f32(a, k))) * k_inv;
}

imuq_status_t imuq_vec3_normalize_f32(imuq_vec3_f32_t v, imuq_vec3_f32_t *out)
{
    static const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    float n2;
    float n;
    imuq_vec3_f32_t s;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_vec3_is_finite_f32(v)) {
        *out = zero;
        return IMUQ_ERR_NOT_FINITE;
    }
    n2 = imuq_vec3_norm_sq_f32(v);
    if ((n2 >= IMUQ_V3_N2_LO) && (n2 <= IMUQ_V3_N2_HI)) {
        s = v;
    } else {
        const float m = max3(IMUQ_FABSF(v.x), IMUQ_FABSF(v.y), IMUQ_FABSF(v.z));
        if (!(m > 0.0f)) {
            *out = zero;
            return IMUQ_ERR_DEGENERATE;
        }
        /* Division (not multiplication by 1/m): 1/m overflows for subnormal m. */
        s.x = v.x / m;
        s.y = v.y / m;
        s.z = v.z / m;
        n2 = imuq_vec3_norm_sq_f32(s);
    }
    n = IMUQ_SQRTF(n2);
    out->x = s.x / n;
    out->y = s.y / n;
    out->z = s.z / n;
    return IMUQ_OK;
}
