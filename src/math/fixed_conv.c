/* float32 <-> fixed-point conversions (include/imuq/fixed_conv.h). Float arithmetic only
 * (no double); not part of the integer-only path. */
#include "imuq/fixed_conv.h"

#include "imuq_math.h"

/* 2^n as a float, 0 <= n <= 62 (exact). */
static float pow2f(unsigned n)
{
    float p = 1.0f;
    while (n >= 16u) {
        p *= 65536.0f;
        n -= 16u;
    }
    {
        const uint32_t low = (uint32_t)1 << n; /* n < 16 here */
        const float lowf = (float)low;
        return p * lowf;
    }
}

/* Round-to-nearest (ties away from zero) float -> int64 for finite |v| < 2^62: both callers
 * check the range (and NaN / Inf) first. */
static int64_t round_to_i64(float v)
{
    /* Split off the integer part first: v + 0.5f itself rounds (0.49999997f + 0.5f is
     * 1.0f), so it would misround just below .5. For |v| < 2^23, v - trunc(v) is exact;
     * above, every float is an integer. */
    const float a = (v >= 0.0f) ? v : -v;
    int64_t i = (int64_t)a;
    if (a < 8388608.0f && (a - (float)i) >= 0.5f) {
        ++i;
    }
    return (v >= 0.0f) ? i : -i;
}

int32_t imuq_fixed_from_f32(float x, unsigned frac_bits)
{
    float v;
    if (frac_bits > 62u) {
        frac_bits = 62u;
    }
    if (!IMUQ_ISFINITE(x)) {
        return x > 0.0f ? INT32_MAX : (x < 0.0f ? INT32_MIN : 0); /* NaN -> 0 */
    }
    v = x * pow2f(frac_bits);
    if (v >= 2147483648.0f) {
        return INT32_MAX;
    }
    if (v <= -2147483648.0f) {
        return INT32_MIN;
    }
    {
        const int64_t r = round_to_i64(v);
        return r > INT32_MAX ? INT32_MAX : (r < INT32_MIN ? INT32_MIN : (int32_t)r);
    }
}

float imuq_fixed_to_f32(int32_t x, unsigned frac_bits)
{
    if (frac_bits > 62u) {
        frac_bits = 62u;
    }
    return (float)x / pow2f(frac_bits);
}

imuq_q30_t imuq_q30_from_f32(float x) { return imuq_fixed_from_f32(x, 30u); }
float imuq_q30_to_f32(imuq_q30_t x) { return imuq_fixed_to_f32(x, 30u); }
imuq_q16_t imuq_q16_from_f32(float x) { return imuq_fixed_from_f32(x, 16u); }
float imuq_q16_to_f32(imuq_q16_t x) { return imuq_fixed_to_f32(x, 16u); }
imuq_angle_q29_t imuq_angle_q29_from_f32(float rad) { return imuq_fixed_from_f32(rad, 29u); }
float imuq_angle_q29_to_f32(imuq_angle_q29_t a) { return imuq_fixed_to_f32(a, 29u); }
imuq_rate_q25_t imuq_rate_q25_from_f32(float rad_s) { return imuq_fixed_from_f32(rad_s, 25u); }
float imuq_rate_q25_to_f32(imuq_rate_q25_t r) { return imuq_fixed_to_f32(r, 25u); }

imuq_dt_q32_t imuq_dt_q32_from_f32(float dt_s)
{
    float v;
    if (!(dt_s > 0.0f)) { /* also NaN */
        return 0u;
    }
    if (dt_s >= 1.0f) {
        return UINT32_MAX;
    }
    v = dt_s * 4294967296.0f;
    if (v >= 4294967296.0f) {
        return UINT32_MAX;
    }
    return (imuq_dt_q32_t)round_to_i64(v);
}

float imuq_dt_q32_to_f32(imuq_dt_q32_t dt)
{
    return (float)dt / 4294967296.0f;
}

imuq_quat_q30_t imuq_quat_q30_from_f32(imuq_quat_f32_t q)
{
    imuq_quat_q30_t r;
    r.w = imuq_q30_from_f32(q.w);
    r.x = imuq_q30_from_f32(q.x);
    r.y = imuq_q30_from_f32(q.y);
    r.z = imuq_q30_from_f32(q.z);
    return r;
}

imuq_quat_f32_t imuq_quat_q30_to_f32(imuq_quat_q30_t q)
{
    imuq_quat_f32_t r;
    r.w = imuq_q30_to_f32(q.w);
    r.x = imuq_q30_to_f32(q.x);
    r.y = imuq_q30_to_f32(q.y);
    r.z = imuq_q30_to_f32(q.z);
    return r;
}

imuq_vec3_q30_t imuq_vec3_q30_from_f32(imuq_vec3_f32_t v)
{
    imuq_vec3_q30_t r;
    r.x = imuq_fixed_from_f32(v.x, 30u);
    r.y = imuq_fixed_from_f32(v.y, 30u);
    r.z = imuq_fixed_from_f32(v.z, 30u);
    return r;
}

imuq_vec3_f32_t imuq_vec3_q30_to_f32(imuq_vec3_q30_t v)
{
    imuq_vec3_f32_t r;
    r.x = imuq_fixed_to_f32(v.x, 30u);
    r.y = imuq_fixed_to_f32(v.y, 30u);
    r.z = imuq_fixed_to_f32(v.z, 30u);
    return r;
}

imuq_vec3_q16_t imuq_vec3_q16_from_f32(imuq_vec3_f32_t v)
{
    imuq_vec3_q16_t r;
    r.x = imuq_fixed_from_f32(v.x, 16u);
    r.y = imuq_fixed_from_f32(v.y, 16u);
    r.z = imuq_fixed_from_f32(v.z, 16u);
    return r;
}

imuq_vec3_f32_t imuq_vec3_q16_to_f32(imuq_vec3_q16_t v)
{
    imuq_vec3_f32_t r;
    r.x = imuq_fixed_to_f32(v.x, 16u);
    r.y = imuq_fixed_to_f32(v.y, 16u);
    r.z = imuq_fixed_to_f32(v.z, 16u);
    return r;
}

imuq_vec3_q25_t imuq_vec3_q25_from_f32(imuq_vec3_f32_t v)
{
    imuq_vec3_q25_t r;
    r.x = imuq_fixed_from_f32(v.x, 25u);
    r.y = imuq_fixed_from_f32(v.y, 25u);
    r.z = imuq_fixed_from_f32(v.z, 25u);
    return r;
}

imuq_vec3_f32_t imuq_vec3_q25_to_f32(imuq_vec3_q25_t v)
{
    imuq_vec3_f32_t r;
    r.x = imuq_fixed_to_f32(v.x, 25u);
    r.y = imuq_fixed_to_f32(v.y, 25u);
    r.z = imuq_fixed_to_f32(v.z, 25u);
    return r;
}

imuq_euler_f32_t imuq_euler_q29_to_f32(imuq_euler_q29_t e)
{
    imuq_euler_f32_t r;
    r.roll = imuq_angle_q29_to_f32(e.roll);
    r.pitch = imuq_angle_q29_to_f32(e.pitch);
    r.yaw = imuq_angle_q29_to_f32(e.yaw);
    return r;
}

imuq_euler_q29_t imuq_euler_q29_from_f32(imuq_euler_f32_t e)
{
    imuq_euler_q29_t r;
    r.roll = imuq_angle_q29_from_f32(e.roll);
    r.pitch = imuq_angle_q29_from_f32(e.pitch);
    r.yaw = imuq_angle_q29_from_f32(e.yaw);
    return r;
}
