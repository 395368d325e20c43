/* Integer-only Q1.30 quaternions (include/imuq/quat_q30.h). No float, no libm. */
#include "imuq/quat_q30.h"

#include <stdbool.h>
#include <stddef.h>

#include "fixed_internal.h"

/* Powers of two as constants, not as signed shifts (MISRA 10.1). */
#define ONE_Q30 IMUQ_Q30_ONE
#define ONE_Q31 INT64_C(2147483648)         /* 1.0 in Q31 */
#define ONE_Q58 INT64_C(0x0400000000000000)  /* 1.0 in Q58 */
#define TWO_Q58 INT64_C(0x0800000000000000)  /* 2.0 in Q58 */

static imuq_quat_q30_t quat(int32_t w, int32_t x, int32_t y, int32_t z)
{
    imuq_quat_q30_t q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

/* Sum of four 32x32 products (Q60), rounded to Q30 and saturated. Each product is halved
 * twice first (floor, error < 2^-28 LSB) so that the sum of four cannot overflow. */
static int32_t sum4(int64_t p0, int64_t p1, int64_t p2, int64_t p3)
{
    const int64_t s = fx_asr64(p0, 2u) + fx_asr64(p1, 2u) + fx_asr64(p2, 2u) + fx_asr64(p3, 2u);
    return fx_sat32(fx_rshr64(s, 28u));
}

imuq_quat_q30_t imuq_quat_identity_q30(void)
{
    return quat(ONE_Q30, 0, 0, 0);
}

imuq_quat_q30_t imuq_quat_add_q30(imuq_quat_q30_t a, imuq_quat_q30_t b)
{
    return quat(fx_sat32((int64_t)a.w + b.w), fx_sat32((int64_t)a.x + b.x),
                fx_sat32((int64_t)a.y + b.y), fx_sat32((int64_t)a.z + b.z));
}

imuq_quat_q30_t imuq_quat_sub_q30(imuq_quat_q30_t a, imuq_quat_q30_t b)
{
    return quat(fx_sat32((int64_t)a.w - b.w), fx_sat32((int64_t)a.x - b.x),
                fx_sat32((int64_t)a.y - b.y), fx_sat32((int64_t)a.z - b.z));
}

imuq_quat_q30_t imuq_quat_scale_q30(imuq_quat_q30_t q, imuq_q30_t s)
{
    return quat(fx_sat32(fx_rshr64(fx_mul64(q.w, s), 30u)),
                fx_sat32(fx_rshr64(fx_mul64(q.x, s), 30u)),
                fx_sat32(fx_rshr64(fx_mul64(q.y, s), 30u)),
                fx_sat32(fx_rshr64(fx_mul64(q.z, s), 30u)));
}

imuq_quat_q30_t imuq_quat_mul_q30(imuq_quat_q30_t a, imuq_quat_q30_t b)
{
    imuq_quat_q30_t r;
    r.w = sum4(fx_mul64(a.w, b.w), -fx_mul64(a.x, b.x), -fx_mul64(a.y, b.y), -fx_mul64(a.z, b.z));
    r.x = sum4(fx_mul64(a.w, b.x), fx_mul64(a.x, b.w), fx_mul64(a.y, b.z), -fx_mul64(a.z, b.y));
    r.y = sum4(fx_mul64(a.w, b.y), -fx_mul64(a.x, b.z), fx_mul64(a.y, b.w), fx_mul64(a.z, b.x));
    r.z = sum4(fx_mul64(a.w, b.z), fx_mul64(a.x, b.y), -fx_mul64(a.y, b.x), fx_mul64(a.z, b.w));
    return r;
}

imuq_quat_q30_t imuq_quat_conj_q30(imuq_quat_q30_t q)
{
    return quat(q.w, imuq_neg_sat_i32(q.x), imuq_neg_sat_i32(q.y), imuq_neg_sat_i32(q.z));
}

imuq_q30_t imuq_quat_dot_q30(imuq_quat_q30_t a, imuq_quat_q30_t b)
{
    return sum4(fx_mul64(a.w, b.w), fx_mul64(a.x, b.x), fx_mul64(a.y, b.y), fx_mul64(a.z, b.z));
}

imuq_q30_t imuq_quat_norm_sq_q30(imuq_quat_q30_t q)
{
    return imuq_quat_dot_q30(q, q);
}

/* Normalises a 4-vector of int32 components of any common scale. */
static imuq_status_t normalize4(int32_t w, int32_t x, int32_t y, int32_t z, imuq_quat_q30_t *out)
{
    uint32_t m = fx_uabs32(w);
    unsigned sh;
    uint64_t n;
    uint32_t r;
    int e = 0;
    if (fx_uabs32(x) > m) {
        m = fx_uabs32(x);
    }
    if (fx_uabs32(y) > m) {
        m = fx_uabs32(y);
    }
    if (fx_uabs32(z) > m) {
        m = fx_uabs32(z);
    }
    if (m == 0u) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    if (m >= ((uint32_t)1 << 29) && m <= ((uint32_t)1 << 30) + ((uint32_t)1 << 24)) {
        /* Nearly unit q (the filter case): with e = 1 - |q|^2 and |e| <= 2^-8,
         * 1/|q| = 1 + e/2 + 3e^2/8 + 5e^3/16 (+ 35e^4/128 < 7e-11). 4 + 2 + 4 products, no
         * scaling, no seed. */
        const uint64_t n4 = ((uint64_t)fx_mul64(w, w) >> 2) + ((uint64_t)fx_mul64(x, x) >> 2) +
                            ((uint64_t)fx_mul64(y, y) >> 2) + ((uint64_t)fx_mul64(z, z) >> 2);
        const int64_t d = ONE_Q58 - (int64_t)n4; /* e in Q58 */
        const int64_t e_max = INT64_C(0x0004000000000000); /* 2^-8 in Q58 */
        if (d <= e_max && d >= -e_max) {
            const int32_t e1 = (int32_t)fx_rshr64(d, 25u); /* e in Q33, |e1| <= 2^25 */
            const int32_t e2 = (int32_t)fx_rshr64(fx_mul64(e1, e1), 33u);
            const int32_t e3 = (int32_t)fx_rshr64(fx_mul64(e2, e1), 33u);
            /* 1/|q| - 1 in Q36: e/2 = 4 e1, 3e^2/8 = 3 e2, 5e^3/16 = 5 e3 / 2 (|c| < 2^28) */
            const int32_t c = 4 * e1 + 3 * e2 + fx_rshr32(5 * e3, 1u);
            out->w = fx_sat32((int64_t)w + fx_rshr64(fx_mul64(w, c), 36u));
            out->x = fx_sat32((int64_t)x + fx_rshr64(fx_mul64(x, c), 36u));
            out->y = fx_sat32((int64_t)y + fx_rshr64(fx_mul64(y, c), 36u));
            out->z = fx_sat32((int64_t)z + fx_rshr64(fx_mul64(z, c), 36u));
            return IMUQ_OK;
        }
    }
    /* Exact scaling so that the largest magnitude lies in [2^30, 2^31]. */
    sh = fx_clz32(m);
    sh = sh > 0u ? sh - 1u : 0u;
    if (sh != 0u) {
        w = (int32_t)fx_shl64(w, sh);
        x = (int32_t)fx_shl64(x, sh);
        y = (int32_t)fx_shl64(y, sh);
        z = (int32_t)fx_shl64(z, sh);
    }
    /* n = |q|^2 / 4 (each square <= 2^62; the quarter keeps the sum of four in range). */
    n = ((uint64_t)fx_mul64(w, w) >> 2) + ((uint64_t)fx_mul64(x, x) >> 2) +
        ((uint64_t)fx_mul64(y, y) >> 2) + ((uint64_t)fx_mul64(z, z) >> 2);
    r = imuq_rsqrt_u64(n, &e); /* 1/sqrt(n) = r 2^(-30-e); 1/|q| = r 2^(-31-e) */
    /* out = q 2^30 / |q| = q r 2^(-1-e) */
    out->w = fx_scale_round(w, r, (unsigned)e + 1u);
    out->x = fx_scale_round(x, r, (unsigned)e + 1u);
    out->y = fx_scale_round(y, r, (unsigned)e + 1u);
    out->z = fx_scale_round(z, r, (unsigned)e + 1u);
    return IMUQ_OK;
}

/* Normalises a 4-vector of int64 components (exact Q60 sums and such): the components are
 * first shifted (rounded) so that the largest fits in [2^30, 2^31). */
static imuq_status_t normalize4_i64(int64_t w, int64_t x, int64_t y, int64_t z,
                                    imuq_quat_q30_t *out)
{
    uint64_t m = 0u;
    const int64_t c[4] = {w, x, y, z};
    int32_t s[4];
    unsigned i;
    unsigned lz;
    for (i = 0u; i < 4u; ++i) {
        const uint64_t a = c[i] < 0 ? 0u - (uint64_t)c[i] : (uint64_t)c[i];
        if (a > m) {
            m = a;
        }
    }
    if (m == 0u) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    lz = fx_clz64(m);
    for (i = 0u; i < 4u; ++i) {
        s[i] = lz >= 33u ? (int32_t)c[i] : fx_sat32(fx_rshr64(c[i], 33u - lz));
    }
    return normalize4(s[0], s[1], s[2], s[3], out);
}

imuq_status_t imuq_quat_normalize_q30(imuq_quat_q30_t q, imuq_quat_q30_t *out)
{
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    return normalize4(q.w, q.x, q.y, q.z, out);
}

/* Homogeneous rotation-matrix entries of q in Q58, |q|^2 R(q / |q|), and |q|^2 in Q58.
 * The products are quartered (floor, error 2^-58) so that no sum overflows for any int32 q. */
typedef struct mat58 {
    int64_t m[9];
    int64_t n2;
} mat58_t;

static mat58_t mat58_of(imuq_quat_q30_t q)
{
    const int64_t ww = fx_asr64(fx_mul64(q.w, q.w), 2u);
    const int64_t xx = fx_asr64(fx_mul64(q.x, q.x), 2u);
    const int64_t yy = fx_asr64(fx_mul64(q.y, q.y), 2u);
    const int64_t zz = fx_asr64(fx_mul64(q.z, q.z), 2u);
    const int64_t xy = fx_asr64(fx_mul64(q.x, q.y), 2u);
    const int64_t xz = fx_asr64(fx_mul64(q.x, q.z), 2u);
    const int64_t yz = fx_asr64(fx_mul64(q.y, q.z), 2u);
    const int64_t wx = fx_asr64(fx_mul64(q.w, q.x), 2u);
    const int64_t wy = fx_asr64(fx_mul64(q.w, q.y), 2u);
    const int64_t wz = fx_asr64(fx_mul64(q.w, q.z), 2u);
    mat58_t r;
    r.m[0] = ww + xx - yy - zz;
    r.m[1] = 2 * (xy - wz);
    r.m[2] = 2 * (xz + wy);
    r.m[3] = 2 * (xy + wz);
    r.m[4] = ww - xx + yy - zz;
    r.m[5] = 2 * (yz - wx);
    r.m[6] = 2 * (xz - wy);
    r.m[7] = 2 * (yz + wx);
    r.m[8] = ww - xx - yy + zz;
    r.n2 = ww + xx + yy + zz;
    return r;
}

/* |n2 - 1| (Q58) below which the first-order correction 1/|q|^2 ~ 2 - |q|^2 is exact to
 * 2^-28 relative. */
#define NEAR_UNIT_Q58 INT64_C(0x0000100000000000) /* 2^44 */

/* out = R(q/|q|) v (transpose = 0) or R^T v (transpose = 1). R in Q31: the entries of the
 * homogeneous matrix |q|^2 R scaled by 1/|q|^2 ~ 1 + d + d^2 (d = 1 - |q|^2) before they are
 * rounded to int32 (an entry near 1 of a q slightly longer than 1 must not saturate before
 * the correction), v any Qm.n; the three products are halved so that their sum stays in
 * range, and rounded once. A q far from unit is normalised first; a zero q leaves v
 * unchanged. */
static void rotate3(imuq_quat_q30_t q, int32_t vx, int32_t vy, int32_t vz, int transpose,
                    int32_t out[3])
{
    mat58_t m;
    static const unsigned char k_transposed[9] = {0, 3, 6, 1, 4, 7, 2, 5, 8};
    int32_t r[9];
    int32_t delta;
    int32_t corr;
    unsigned i;
    m = mat58_of(q);
    if (m.n2 - ONE_Q58 > NEAR_UNIT_Q58 || ONE_Q58 - m.n2 > NEAR_UNIT_Q58) {
        imuq_quat_q30_t u;
        if (normalize4(q.w, q.x, q.y, q.z, &u) != IMUQ_OK) {
            out[0] = vx;
            out[1] = vy;
            out[2] = vz;
            return;
        }
        m = mat58_of(u);
    }
    /* 1/|q|^2 - 1 ~ delta + delta^2 in Q31, delta = 1 - |q|^2 (|delta| <= 2^17 here, so the
     * truncation delta^3 is below 2^-42) */
    delta = (int32_t)fx_rshr64(ONE_Q58 - m.n2, 27u);
    corr = delta + (int32_t)fx_rshr64(fx_mul64(delta, delta), 31u);
    for (i = 0u; i < 9u; ++i) {
        const unsigned k = transpose ? k_transposed[i] : i;
        const int64_t h = fx_rshr64(m.m[k], 27u);          /* Q31, |h| <= 2^31 (1 + 2^-14) */
        const int32_t hh = (int32_t)fx_asr64(h, 1u);        /* h / 2 fits int32 */
        r[i] = fx_sat32(h + fx_rshr64(fx_mul64(hh, corr), 30u));
    }
    for (i = 0u; i < 3u; ++i) {
        const int32_t *row = &r[(size_t)3u * i];
        const int64_t acc = fx_asr64(fx_mul64(row[0], vx), 1u) +
                            fx_asr64(fx_mul64(row[1], vy), 1u) + fx_asr64(fx_mul64(row[2], vz), 1u);
        out[i] = fx_sat32(fx_rshr64(acc, 30u)); /* |R v| <= sqrt(3) 2^31: saturates */
    }
}

imuq_vec3_q30_t imuq_quat_rotate_q30(imuq_quat_q30_t q, imuq_vec3_q30_t v)
{
    int32_t o[3];
    imuq_vec3_q30_t r;
    rotate3(q, v.x, v.y, v.z, 0, o);
    r.x = o[0];
    r.y = o[1];
    r.z = o[2];
    return r;
}

imuq_vec3_q30_t imuq_quat_rotate_inv_q30(imuq_quat_q30_t q, imuq_vec3_q30_t v)
{
    int32_t o[3];
    imuq_vec3_q30_t r;
    rotate3(q, v.x, v.y, v.z, 1, o);
    r.x = o[0];
    r.y = o[1];
    r.z = o[2];
    return r;
}

imuq_vec3_q16_t imuq_quat_rotate_q16(imuq_quat_q30_t q, imuq_vec3_q16_t v)
{
    int32_t o[3];
    imuq_vec3_q16_t r;
    rotate3(q, v.x, v.y, v.z, 0, o);
    r.x = o[0];
    r.y = o[1];
    r.z = o[2];
    return r;
}

imuq_vec3_q16_t imuq_quat_rotate_inv_q16(imuq_quat_q30_t q, imuq_vec3_q16_t v)
{
    int32_t o[3];
    imuq_vec3_q16_t r;
    rotate3(q, v.x, v.y, v.z, 1, o);
    r.x = o[0];
    r.y = o[1];
    r.z = o[2];
    return r;
}

/* 1/(2k)! and 1/(2k+1)! in Q31 (cos and sinc series in a^2); the leading 1 is implicit. */
static const int32_t k_cos_series[7] = {0, 1073741824, 89478485, 2982616, 53261, 592, 4};
static const int32_t k_sinc_series[6] = {0, 357913941, 17895697, 426088, 5918, 54};

/* exp((0, h)) for |h_i| <= 2^29 (0.5 rad) in Q30: (cos a, sinc(a) h), a = |h|. */
static void exp_small(const int32_t h[3], int32_t e[4])
{
    /* a^2 in Q31 (<= 0.75) */
    const int32_t a2 = (int32_t)fx_rshr64(
        fx_mul64(h[0], h[0]) + fx_mul64(h[1], h[1]) + fx_mul64(h[2], h[2]), 29u);
    int32_t c = k_cos_series[6];
    int32_t s = k_sinc_series[5];
    uint32_t sinc;
    int i;
    for (i = 5; i >= 1; --i) {
        c = k_cos_series[i] - (int32_t)fx_rshr64(fx_mul64(c, a2), 31u);
    }
    for (i = 4; i >= 1; --i) {
        s = k_sinc_series[i] - (int32_t)fx_rshr64(fx_mul64(s, a2), 31u);
    }
    /* c = 1/2 - a^2/24 + ..., cos = 1 - a^2 c; s = 1/6 - ..., sinc = 1 - a^2 s (in (0.87, 1],
     * kept unsigned in Q31 so that 1.0 is representable). */
    e[0] = (int32_t)(ONE_Q30 - fx_rshr64(fx_mul64(c, a2), 32u));
    sinc = (uint32_t)(ONE_Q31 - fx_rshr64(fx_mul64(s, a2), 31u));
    for (i = 0; i < 3; ++i) {
        e[i + 1] = (int32_t)fx_rshr64(fx_mul64_su(h[i], sinc), 31u);
    }
}

imuq_status_t imuq_quat_integrate_q30(imuq_quat_q30_t q, imuq_vec3_q25_t omega_rad_s,
                                      imuq_dt_q32_t dt_s, imuq_quat_q30_t *out)
{
    /* h = omega dt / 2: Q25 x UQ32 = Q57; / 2 and to Q30: shift 28. |h| < 2^35. */
    int64_t h64[3];
    int32_t h[3];
    int32_t e[4];
    uint64_t m = 0u;
    unsigned k = 0u;
    unsigned i;
    imuq_quat_q30_t qe;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    h64[0] = fx_rshr64(fx_mul64_su(omega_rad_s.x, dt_s), 28u);
    h64[1] = fx_rshr64(fx_mul64_su(omega_rad_s.y, dt_s), 28u);
    h64[2] = fx_rshr64(fx_mul64_su(omega_rad_s.z, dt_s), 28u);
    for (i = 0u; i < 3u; ++i) {
        const uint64_t a = h64[i] < 0 ? 0u - (uint64_t)h64[i] : (uint64_t)h64[i];
        if (a > m) {
            m = a;
        }
    }
    /* Large steps: exp(h) = exp(h / 2^k)^(2^k). */
    while ((m >> k) > ((uint64_t)1 << 29)) {
        ++k;
    }
    for (i = 0u; i < 3u; ++i) {
        h[i] = (int32_t)(k == 0u ? h64[i] : fx_rshr64(h64[i], k));
    }
    exp_small(h, e);
    for (i = 0u; i < k; ++i) {
        /* (w, v)^2 = (w^2 - v.v, 2 w v), then renormalise to stop the error from growing. */
        const int32_t w2 = sum4(fx_mul64(e[0], e[0]), -fx_mul64(e[1], e[1]),
                                -fx_mul64(e[2], e[2]), -fx_mul64(e[3], e[3]));
        imuq_quat_q30_t sq;
        sq.w = w2;
        sq.x = fx_sat32(fx_rshr64(fx_mul64(e[0], e[1]), 29u));
        sq.y = fx_sat32(fx_rshr64(fx_mul64(e[0], e[2]), 29u));
        sq.z = fx_sat32(fx_rshr64(fx_mul64(e[0], e[3]), 29u));
        (void)normalize4(sq.w, sq.x, sq.y, sq.z, &sq);
        e[0] = sq.w;
        e[1] = sq.x;
        e[2] = sq.y;
        e[3] = sq.z;
    }
    if (fx_uabs32(q.w) > (uint32_t)ONE_Q30 || fx_uabs32(q.x) > (uint32_t)ONE_Q30 ||
        fx_uabs32(q.y) > (uint32_t)ONE_Q30 || fx_uabs32(q.z) > (uint32_t)ONE_Q30) {
        /* |q| may reach 2 or more: q (x) e would saturate, so normalise q first (a q with
         * every component <= 1 in magnitude has |q| <= 2 and |q (x) e| = |q|) */
        (void)normalize4(q.w, q.x, q.y, q.z, &q);
    }
    qe = imuq_quat_mul_q30(q, quat(e[0], e[1], e[2], e[3]));
    return normalize4(qe.w, qe.x, qe.y, qe.z, out);
}

imuq_status_t imuq_quat_to_mat3_q30(imuq_quat_q30_t q, imuq_mat3_q30_t *out)
{
    imuq_quat_q30_t u;
    mat58_t m;
    int64_t k31;
    unsigned i;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = normalize4(q.w, q.x, q.y, q.z, &u);
    m = mat58_of(u);
    k31 = fx_rshr64(TWO_Q58 - m.n2, 27u); /* 1/|u|^2 to first order, Q31 */
    for (i = 0u; i < 9u; ++i) {
        const int64_t e31 = fx_rshr64(m.m[i], 27u); /* |e31| <= 2^31 (+tiny) */
        int32_t v = fx_sat32(fx_rshr64(e31 * k31, 32u));
        if (v > ONE_Q30) {
            v = ONE_Q30;
        } else if (v < -ONE_Q30) {
            v = -ONE_Q30;
        } else {
            /* in [-1, 1] */
        }
        out->m[i] = v;
    }
    return st;
}

/* A Q58 matrix entry to Q1.30. */
static int32_t q58_to_q30(int64_t v)
{
    return fx_sat32(fx_rshr64(v, 28u));
}

imuq_status_t imuq_quat_to_euler_q30(imuq_quat_q30_t q, imuq_euler_q29_t *out)
{
    imuq_quat_q30_t u;
    mat58_t m;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (normalize4(q.w, q.x, q.y, q.z, &u) != IMUQ_OK) {
        out->roll = 0;
        out->pitch = 0;
        out->yaw = 0;
        return IMUQ_ERR_DEGENERATE;
    }
    m = mat58_of(u);
    /* cos(pitch) = sqrt(m00^2 + m10^2), in Q30 from the Q30-rounded entries (exact sum). */
    {
        const int32_t m00 = q58_to_q30(m.m[0]);
        const int32_t m10 = q58_to_q30(m.m[3]);
        const uint64_t c2 = (uint64_t)fx_mul64(m00, m00) + (uint64_t)fx_mul64(m10, m10);
        uint32_t cp = imuq_isqrt_u64(c2);
        if (c2 - fx_umul64(cp, cp) > (uint64_t)cp) {
            cp += 1u;
        }
        if (cp > (uint32_t)INT32_MAX) {
            cp = (uint32_t)INT32_MAX;
        }
        out->pitch = imuq_atan2_q29(fx_sat32(-(int64_t)q58_to_q30(m.m[6])), (int32_t)cp);
        if (cp < ((uint32_t)1 << 18)) {
            /* Gimbal lock: roll = 0, yaw = atan2(-m01, m11) holds the whole rotation about
             * the vertical. */
            out->roll = 0;
            out->yaw = imuq_atan2_q29(fx_sat32(-(int64_t)q58_to_q30(m.m[1])), q58_to_q30(m.m[4]));
            return IMUQ_INFO_GIMBAL_LOCK;
        }
        out->roll = imuq_atan2_q29(q58_to_q30(m.m[7]), q58_to_q30(m.m[8]));
        out->yaw = imuq_atan2_q29(m10, m00);
    }
    return IMUQ_OK;
}

imuq_quat_q30_t imuq_quat_from_euler_q30(imuq_euler_q29_t e)
{
    int32_t sr;
    int32_t cr;
    int32_t sp;
    int32_t cp;
    int32_t sy;
    int32_t cy;
    int32_t a;
    int32_t b;
    int32_t c;
    int32_t d;
    imuq_quat_q30_t q;
    imuq_fx_sincos_half_q30(e.roll, &sr, &cr);
    imuq_fx_sincos_half_q30(e.pitch, &sp, &cp);
    imuq_fx_sincos_half_q30(e.yaw, &sy, &cy);
    a = (int32_t)fx_rshr64(fx_mul64(cp, cy), 30u);
    b = (int32_t)fx_rshr64(fx_mul64(sp, sy), 30u);
    c = (int32_t)fx_rshr64(fx_mul64(sp, cy), 30u);
    d = (int32_t)fx_rshr64(fx_mul64(cp, sy), 30u);
    q.w = fx_sat32(fx_rshr64(fx_mul64(cr, a) + fx_mul64(sr, b), 30u));
    q.x = fx_sat32(fx_rshr64(fx_mul64(sr, a) - fx_mul64(cr, b), 30u));
    q.y = fx_sat32(fx_rshr64(fx_mul64(cr, c) + fx_mul64(sr, d), 30u));
    q.z = fx_sat32(fx_rshr64(fx_mul64(cr, d) - fx_mul64(sr, c), 30u));
    return q;
}

imuq_status_t imuq_quat_from_axis_angle_q30(imuq_vec3_q30_t axis, imuq_angle_q29_t angle,
                                            imuq_quat_q30_t *out)
{
    imuq_vec3_q30_t u;
    int32_t s;
    int32_t c;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (imuq_vec3_normalize_q30(axis, &u) != IMUQ_OK) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    imuq_fx_sincos_half_q30(angle, &s, &c);
    *out = quat(c, (int32_t)fx_rshr64(fx_mul64(s, u.x), 30u),
                (int32_t)fx_rshr64(fx_mul64(s, u.y), 30u),
                (int32_t)fx_rshr64(fx_mul64(s, u.z), 30u));
    return IMUQ_OK;
}

imuq_angle_q29_t imuq_quat_angle_between_q29(imuq_quat_q30_t a, imuq_quat_q30_t b)
{
    /* d = a* (x) b from exact Q60 sums (the halving keeps four products in range). */
    const int64_t dw = fx_asr64(fx_mul64(a.w, b.w), 2u) + fx_asr64(fx_mul64(a.x, b.x), 2u) +
                       fx_asr64(fx_mul64(a.y, b.y), 2u) + fx_asr64(fx_mul64(a.z, b.z), 2u);
    const int64_t dx = fx_asr64(fx_mul64(a.w, b.x), 2u) - fx_asr64(fx_mul64(a.x, b.w), 2u) -
                       fx_asr64(fx_mul64(a.y, b.z), 2u) + fx_asr64(fx_mul64(a.z, b.y), 2u);
    const int64_t dy = fx_asr64(fx_mul64(a.w, b.y), 2u) + fx_asr64(fx_mul64(a.x, b.z), 2u) -
                       fx_asr64(fx_mul64(a.y, b.w), 2u) - fx_asr64(fx_mul64(a.z, b.x), 2u);
    const int64_t dz = fx_asr64(fx_mul64(a.w, b.z), 2u) - fx_asr64(fx_mul64(a.x, b.y), 2u) +
                       fx_asr64(fx_mul64(a.y, b.x), 2u) - fx_asr64(fx_mul64(a.z, b.w), 2u);
    imuq_quat_q30_t d;
    uint64_t v2;
    uint32_t vn;
    int32_t wabs;
    /* Normalising keeps the relative precision of tiny vector parts. */
    if (normalize4_i64(dw, dx, dy, dz, &d) != IMUQ_OK) {
        return 0;
    }
    if (a.w == 0 && a.x == 0 && a.y == 0 && a.z == 0) {
        return 0;
    }
    v2 = (uint64_t)fx_mul64(d.x, d.x) + (uint64_t)fx_mul64(d.y, d.y) +
         (uint64_t)fx_mul64(d.z, d.z);
    vn = imuq_isqrt_u64(v2);
    if (v2 - fx_umul64(vn, vn) > (uint64_t)vn) {
        vn += 1u;
    }
    wabs = imuq_abs_sat_i32(d.w);
    if (vn > (uint32_t)INT32_MAX) {
        vn = (uint32_t)INT32_MAX;
    }
    {
        const int64_t ang = 2 * (int64_t)imuq_atan2_q29((int32_t)vn, wabs);
        return (imuq_angle_q29_t)(ang > IMUQ_ANGLE_Q29_PI ? IMUQ_ANGLE_Q29_PI : ang);
    }
}

imuq_quat_q30_t imuq_quat_canonical_q30(imuq_quat_q30_t q)
{
    bool neg = false;
    if (q.w < 0) {
        neg = true;
    } else if (q.w == 0) {
        if (q.x != 0) {
            neg = q.x < 0;
        } else if (q.y != 0) {
            neg = q.y < 0;
        } else {
            neg = q.z < 0;
        }
    } else {
        /* w > 0: canonical */
    }
    if (!neg) {
        return q;
    }
    return quat(imuq_neg_sat_i32(q.w), imuq_neg_sat_i32(q.x), imuq_neg_sat_i32(q.y),
                imuq_neg_sat_i32(q.z));
}

/* a + t (b' - a) with b' = +/-b on a's side, in int64, then normalised. */
static imuq_status_t nlerp_raw(imuq_quat_q30_t a, imuq_quat_q30_t b, imuq_q30_t t,
                               imuq_quat_q30_t *out)
{
    const int64_t dot4 = fx_asr64(fx_mul64(a.w, b.w), 2u) + fx_asr64(fx_mul64(a.x, b.x), 2u) +
                         fx_asr64(fx_mul64(a.y, b.y), 2u) + fx_asr64(fx_mul64(a.z, b.z), 2u);
    const int64_t sgn = (dot4 < 0) ? INT64_C(-1) : INT64_C(1);
    const int64_t aw = a.w;
    const int64_t ax = a.x;
    const int64_t ay = a.y;
    const int64_t az = a.z;
    /* (b' - a) < 2^32 in magnitude, t <= 2^31: products < 2^63. Result in Q60 halved. */
    const int64_t rw = fx_shl64(aw, 29u) + fx_asr64((sgn * b.w - aw) * t, 1u);
    const int64_t rx = fx_shl64(ax, 29u) + fx_asr64((sgn * b.x - ax) * t, 1u);
    const int64_t ry = fx_shl64(ay, 29u) + fx_asr64((sgn * b.y - ay) * t, 1u);
    const int64_t rz = fx_shl64(az, 29u) + fx_asr64((sgn * b.z - az) * t, 1u);
    return normalize4_i64(rw, rx, ry, rz, out);
}

imuq_status_t imuq_quat_nlerp_q30(imuq_quat_q30_t a, imuq_quat_q30_t b, imuq_q30_t t,
                                  imuq_quat_q30_t *out)
{
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if ((a.w == 0 && a.x == 0 && a.y == 0 && a.z == 0) ||
        (b.w == 0 && b.x == 0 && b.y == 0 && b.z == 0)) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    return nlerp_raw(a, b, t, out);
}

imuq_status_t imuq_quat_slerp_q30(imuq_quat_q30_t a, imuq_quat_q30_t b, imuq_q30_t t,
                                  imuq_quat_q30_t *out)
{
    imuq_quat_q30_t ua;
    imuq_quat_q30_t ub;
    int64_t dot;
    imuq_angle_q29_t omega;
    int32_t s0;
    int32_t s1;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (normalize4(a.w, a.x, a.y, a.z, &ua) != IMUQ_OK ||
        normalize4(b.w, b.x, b.y, b.z, &ub) != IMUQ_OK) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    if (t < 0) {
        t = 0;
    } else if (t > ONE_Q30) {
        t = ONE_Q30;
    } else {
        /* in [0, 1] */
    }
    dot = fx_mul64(ua.w, ub.w) + fx_mul64(ua.x, ub.x) + fx_mul64(ua.y, ub.y) +
          fx_mul64(ua.z, ub.z);
    if (dot < 0) {
        ub = quat(-ub.w, -ub.x, -ub.y, -ub.z);
    }
    /* 4-D angle between ua and ub: half the rotation angle between them. */
    omega = fx_asr32(imuq_quat_angle_between_q29(ua, ub), 1u); /* >= 0 */
    if (omega < INT32_C(0x00400000)) { /* 2^-7 rad: nlerp's deviation from slerp is < 2e-8 rad */
        return nlerp_raw(ua, ub, t, out);
    }
    /* sin((1 - t) omega) ua + sin(t omega) ub has norm sin(omega): normalising it replaces
     * the division by sin(omega). */
    s0 = imuq_sin_q30((imuq_angle_q29_t)fx_rshr64(fx_mul64(ONE_Q30 - t, omega), 30u));
    s1 = imuq_sin_q30((imuq_angle_q29_t)fx_rshr64(fx_mul64(t, omega), 30u));
    return normalize4_i64(fx_mul64(s0, ua.w) + fx_mul64(s1, ub.w),
                          fx_mul64(s0, ua.x) + fx_mul64(s1, ub.x),
                          fx_mul64(s0, ua.y) + fx_mul64(s1, ub.y),
                          fx_mul64(s0, ua.z) + fx_mul64(s1, ub.z), out);
}

/* Scales v exactly (left shift) so that its largest magnitude lies in [2^30, 2^31]. */
static void scale_up3(imuq_vec3_q30_t *v)
{
    uint32_t m = fx_uabs32(v->x);
    unsigned sh;
    if (fx_uabs32(v->y) > m) {
        m = fx_uabs32(v->y);
    }
    if (fx_uabs32(v->z) > m) {
        m = fx_uabs32(v->z);
    }
    sh = fx_clz32(m);
    sh = sh > 0u ? sh - 1u : 0u;
    v->x = (int32_t)fx_shl64(v->x, sh);
    v->y = (int32_t)fx_shl64(v->y, sh);
    v->z = (int32_t)fx_shl64(v->z, sh);
}

/* |v| 2^30 as (v . u) / |u| for u = unit(v) as computed (|u| within a few LSB of 1): the
 * error of v . u is quadratic in u's direction error and linear in its norm error, which
 * the first-order factor 1 - (|u|^2 - 1) / 2 removes. */
static uint64_t length_q30(imuq_vec3_q30_t v, imuq_vec3_q30_t u)
{
    const int64_t s = fx_mul64(v.x, u.x) + fx_mul64(v.y, u.y) + fx_mul64(v.z, u.z);
    const uint64_t n2 = (uint64_t)fx_mul64(u.x, u.x) + (uint64_t)fx_mul64(u.y, u.y) +
                        (uint64_t)fx_mul64(u.z, u.z);
    const int64_t d_max = INT64_C(0x200000000); /* 2^33 */
    /* (|u|^2 - 1) 2^60, small: u is unit to a few LSB, so n2 ~ 2^60 fits int64 */
    int64_t d = (int64_t)n2 - INT64_C(0x1000000000000000);
    const uint64_t l = s > 0 ? (uint64_t)s : 0u;
    const uint64_t l_hi = l >> 32;
    int64_t r;
    if (d > d_max) {
        d = d_max;
    } else if (d < -d_max) {
        d = -d_max;
    } else {
        /* |d| <= 2^33 */
    }
    /* l (1 - d / 2^61) = l - (l / 2^32) (d / 4) / 2^27, both factors 32-bit */
    r = (int64_t)l - fx_asr64(fx_mul64((int32_t)l_hi, (int32_t)fx_asr64(d, 2u)), 27u);
    return (uint64_t)r;
}

imuq_status_t imuq_quat_from_two_vectors_q30(imuq_vec3_q30_t from, imuq_vec3_q30_t to,
                                             imuq_quat_q30_t *out)
{
    imuq_vec3_q30_t u;
    imuq_vec3_q30_t v;
    uint64_t lu;
    uint64_t lv;
    int64_t w;
    int64_t cx;
    int64_t cy;
    int64_t cz;
    int64_t tiny;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (imuq_vec3_normalize_q30(from, &u) != IMUQ_OK ||
        imuq_vec3_normalize_q30(to, &v) != IMUQ_OK) {
        *out = quat(ONE_Q30, 0, 0, 0);
        return IMUQ_ERR_DEGENERATE;
    }
    /* q ~ (|f||t| + f.t, f x t) from the exact (scaled) inputs, in units of input^2 / 4, so
     * that nearly antiparallel vectors keep their precision: rounding the inputs to unit
     * vectors first would cost ~1 LSB / sin(angle). */
    scale_up3(&from);
    scale_up3(&to);
    lu = length_q30(from, u); /* < 2^62 */
    lv = length_q30(to, v);
    /* |f||t| / 4 <= 3 2^62 / 4 and |f . t| / 4 likewise: w < 1.5 2^62. */
    w = (int64_t)fx_umul64_shr62(lu, lv) + fx_asr64(fx_mul64(from.x, to.x), 2u) +
        fx_asr64(fx_mul64(from.y, to.y), 2u) + fx_asr64(fx_mul64(from.z, to.z), 2u);
    cx = fx_asr64(fx_mul64(from.y, to.z) - fx_mul64(from.z, to.y), 2u);
    cy = fx_asr64(fx_mul64(from.z, to.x) - fx_mul64(from.x, to.z), 2u);
    cz = fx_asr64(fx_mul64(from.x, to.y) - fx_mul64(from.y, to.x), 2u);
    if (w < 0) {
        w = 0;
    }
    /* |f||t| / 4 >> 40: below it the rotation axis is not determined (antiparallel). */
    tiny = (int64_t)(fx_umul64_shr62(lu, lv) >> 40);
    if (w <= tiny && (cx < 0 ? -cx : cx) <= tiny && (cy < 0 ? -cy : cy) <= tiny &&
        (cz < 0 ? -cz : cz) <= tiny) {
        /* Antiparallel: 180 degrees about an axis perpendicular to u, u x e with e the basis
         * vector on which u is smallest. */
        const uint32_t ax = fx_uabs32(u.x);
        const uint32_t ay = fx_uabs32(u.y);
        const uint32_t az = fx_uabs32(u.z);
        imuq_vec3_q30_t p;
        if (ax <= ay && ax <= az) {
            p.x = 0; /* u x (1,0,0) = (0, u.z, -u.y) */
            p.y = u.z;
            p.z = -u.y;
        } else if (ay <= az) {
            p.x = -u.z; /* u x (0,1,0) = (-u.z, 0, u.x) */
            p.y = 0;
            p.z = u.x;
        } else {
            p.x = u.y; /* u x (0,0,1) = (u.y, -u.x, 0) */
            p.y = -u.x;
            p.z = 0;
        }
        return normalize4(0, p.x, p.y, p.z, out);
    }
    return normalize4_i64(w, cx, cy, cz, out);
}
