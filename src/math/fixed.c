/* Integer-only fixed-point primitives (include/imuq/fixed.h). No float, no libm, no division.
 * Constants are computed offline in 50-digit precision (mpmath) and rounded to nearest. */
#include "imuq/fixed.h"

#include <stddef.h>

#include "fixed_internal.h"

/* ---- shifts, saturation, add/sub ------------------------------------------------------ */

/* Shift counts beyond the width give the exact answer: floor(x / 2^n) is 0 or -1 for any
 * n >= 31 (int32) / n >= 63 (int64), and round(x / 2^n) is 0 for any n >= 64. */
int32_t imuq_asr_i32(int32_t x, unsigned n)
{
    return fx_asr32(x, (n > 31u) ? 31u : n);
}

int64_t imuq_asr_i64(int64_t x, unsigned n)
{
    return fx_asr64(x, (n > 63u) ? 63u : n);
}

int64_t imuq_rshr_i64(int64_t x, unsigned n)
{
    if (n == 0u) {
        return x;
    }
    if (n > 63u) {
        return 0; /* |x| / 2^64 <= 1/2, and -1/2 rounds up to 0 */
    }
    return fx_rshr64(x, n);
}

int32_t imuq_sat_i32(int64_t x)
{
    return fx_sat32(x);
}

int32_t imuq_add_sat_i32(int32_t a, int32_t b)
{
    return fx_sat32((int64_t)a + (int64_t)b);
}

int32_t imuq_sub_sat_i32(int32_t a, int32_t b)
{
    return fx_sat32((int64_t)a - (int64_t)b);
}

int32_t imuq_neg_sat_i32(int32_t a)
{
    return a == INT32_MIN ? INT32_MAX : -a;
}

int32_t imuq_abs_sat_i32(int32_t a)
{
    return a == INT32_MIN ? INT32_MAX : (a < 0 ? -a : a);
}

/* ---- multiplication ------------------------------------------------------------------- */

int32_t imuq_mul_q30(int32_t a, int32_t b)
{
    return fx_sat32(fx_rshr64(fx_mul64(a, b), 30u));
}

int32_t imuq_mul_q16(int32_t a, int32_t b)
{
    return fx_sat32(fx_rshr64(fx_mul64(a, b), 16u));
}

int32_t imuq_mul_shift_i32(int32_t a, int32_t b, unsigned shift)
{
    const int64_t p = fx_mul64(a, b);
    if (shift == 0u) {
        return fx_sat32(p);
    }
    if (shift > 63u) {
        return 0; /* |p| <= 2^62, so |p| / 2^64 <= 1/4 */
    }
    return fx_sat32(fx_rshr64(p, shift));
}

/* ---- square roots --------------------------------------------------------------------- */

uint32_t imuq_isqrt_u32(uint32_t x)
{
    uint32_t res = 0u;
    uint32_t bit = (uint32_t)1 << 30;
    while (bit > x) {
        bit >>= 2;
    }
    while (bit != 0u) {
        if (x >= res + bit) {
            x -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return res;
}

uint32_t imuq_isqrt_u64(uint64_t x)
{
    uint64_t res = 0u;
    uint64_t bit = (uint64_t)1 << 62;
    if (x <= UINT32_MAX) {
        return imuq_isqrt_u32((uint32_t)x);
    }
    while (bit > x) {
        bit >>= 2;
    }
    while (bit != 0u) {
        if (x >= res + bit) {
            x -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return (uint32_t)res;
}

imuq_q30_t imuq_sqrt_q30(imuq_q30_t x)
{
    uint64_t v;
    uint32_t r;
    if (x <= 0) {
        return 0;
    }
    v = (uint64_t)(uint32_t)x << 30;
    r = imuq_isqrt_u64(v);
    /* Round to nearest: v - r^2 > r  <=>  sqrt(v) > r + 1/2 (v integer). */
    if (v - fx_umul64(r, r) > (uint64_t)r) {
        r += 1u;
    }
    return (imuq_q30_t)r;
}

/* Linear minimax seeds of 1/sqrt(X): relative error <= 2.24 % on [1, 2) and on [2, 4).
 * y0 = A - B X with A in Q31, B in Q32 (X in Q30). */
#define RSQRT_A1 2715141244u /* 1.2643362 */
#define RSQRT_B1 1230508130u /* 0.2865 */
#define RSQRT_A2 1919894785u /* 1.2643362 / sqrt(2) */
#define RSQRT_B2 435050322u  /* 0.2865 / (2 sqrt(2)) */

/* 1.0 in Q62. */
#define ONE_Q62 INT64_C(0x4000000000000000)

/* One Newton step y <- y (3 - X y^2) / 2 for y in Q31, X in Q30 (both unsigned). */
static uint32_t rsqrt_newton(uint32_t y, uint32_t X)
{
    const uint64_t half = (uint64_t)1 << 30; /* rounding of the >> 31 */
    const uint64_t y2 = (fx_umul64(y, y) + half) >> 31;                 /* Q31 */
    const uint64_t t = (fx_umul64(X, (uint32_t)y2) + half) >> 31;       /* Q30 */
    const uint32_t t32 = (uint32_t)t;
    const uint32_t r = ((uint32_t)3 << 30) - t32;                       /* Q30 */
    const uint64_t yn = (fx_umul64(y, r) + half) >> 31;
    return (uint32_t)yn;
}

uint32_t imuq_rsqrt_u64(uint64_t x, int *exp)
{
    unsigned s;
    uint64_t xn;
    uint32_t X;
    uint32_t Xlo;
    uint32_t y;
    uint64_t yy;
    uint64_t prod;
    int64_t d;
    int64_t d40;
    int64_t yn;
    if (x == 0u) {
        if (exp != NULL) {
            *exp = 0;
        }
        return 0u;
    }
    s = fx_clz64(x) & ~1u;
    xn = x << s; /* [2^62, 2^64): X = xn / 2^62 in [1, 4) */
    X = (uint32_t)(xn >> 32);
    Xlo = (uint32_t)xn;
    if (X - ((uint32_t)1 << 30) <= ((uint32_t)1 << 20)) {
        /* X within 2^-10 of 1 (normalising a nearly unit vector): one Newton step from 1. */
        y = ((uint32_t)3 << 30) - X;
    } else if (X >= 0xFFC00000u) {
        /* X within 2^-10 (relative) of 4. */
        y = ((uint32_t)3 << 29) - (X >> 3);
    } else {
        if (X < ((uint32_t)2 << 30)) {
            y = RSQRT_A1 - (uint32_t)(fx_umul64(RSQRT_B1, X) >> 31);
        } else {
            y = RSQRT_A2 - (uint32_t)(fx_umul64(RSQRT_B2, X) >> 31);
        }
        y = rsqrt_newton(y, X);
        y = rsqrt_newton(y, X);
    }
    /* Final step in extended precision: d = 1 - X y^2 from the full 64-bit X, then
     * y += y d / 2. The residual after it is below 1e-12 relative. */
    yy = fx_umul64(y, y); /* Q62 */
    prod = (fx_umul64(X, (uint32_t)(yy >> 32)) << 2) + (fx_umul64(X, (uint32_t)yy) >> 30) +
           (fx_umul64(Xlo, (uint32_t)(yy >> 31)) >> 31);
    /* prod ~ X y^2 in Q62; the last term is the contribution of the low 32 bits of xn. */
    d = ONE_Q62 - (int64_t)prod; /* prod < 2^63: X y^2 is within 1 % of 1.0 in Q62 */
    d40 = fx_asr64(d, 22);
    if (d40 > INT32_MAX) {
        d40 = INT32_MAX;
    } else if (d40 < -INT32_MAX) {
        d40 = -INT32_MAX;
    } else {
        /* in range */
    }
    yn = (int64_t)y + fx_rshr64(fx_mul64_su((int32_t)d40, y), 41u);
    if (exp != NULL) {
        const unsigned half_s = s / 2u;
        *exp = 32 - (int)half_s;
    }
    return (uint32_t)yn;
}

imuq_q30_t imuq_rsqrt_q30(imuq_q30_t x)
{
    int e = 0;
    uint32_t m;
    if (x < (IMUQ_Q30_ONE / 4)) {
        return INT32_MAX;
    }
    m = imuq_rsqrt_u64((uint64_t)(uint32_t)x, &e);
    if (e == 16) {
        m = (m >> 1) + (m & 1u);
    }
    return m > (uint32_t)INT32_MAX ? INT32_MAX : (imuq_q30_t)m;
}

/* ---- trigonometry --------------------------------------------------------------------- */

/* 2/pi in Q63 = CH * 2^32 + CL. */
#define TWO_OVER_PI_HI 1367130551
#define TWO_OVER_PI_LO 656542357
/* pi in Q31 and Q29. */
#define PI_Q31 INT64_C(6746518852)

/* sin(pi/2 f) = f * sum S_k f^(2k), S_k = (-1)^k (pi/2)^(2k+1) / (2k+1)!: S_0 in Q30, the
 * others in Q31 (all fit int32, so every Horner step is one 32x32 product). */
#define SIN_S0_Q30 1686629713
static const int32_t k_sin_coef[6] = {0, -1387197337, 171138612, -10053990, 344545, -7728};
/* cos(pi/2 f) = sum C_k f^(2k), C_k = (-1)^k (pi/2)^(2k) / (2k)!: C_1 in Q30, C_2.. in Q31. */
#define COS_C1_Q30 (-1324675879)
static const int32_t k_cos_coef[7] = {0, 0, 544751120, -44803984, 1974096, -54121, 1012};

/* angle * 2/pi in Q60 from an angle in Q(29 + extra) (extra = 0: Q2.29, 1: half angle). */
static int64_t angle_to_t60(int32_t a, unsigned extra)
{
    const int64_t t = fx_mul64(a, TWO_OVER_PI_HI) + fx_asr64(fx_mul64(a, TWO_OVER_PI_LO), 32u);
    return extra == 0u ? t : fx_rshr64(t, extra);
}

/* sin and cos (Q1.30) of (pi/2) t, t in Q60 with |t| < 2^62. */
static void sincos_t60(int64_t t60, int32_t *s_out, int32_t *c_out)
{
    const int64_t k = fx_rshr64(t60, 60u);
    const int64_t f60 = t60 - fx_shl64(k, 60u);
    const int32_t f = (int32_t)fx_rshr64(f60, 29u);               /* Q31, [-2^30, 2^30] */
    const int32_t u = (int32_t)fx_rshr64(fx_mul64(f, f), 31u);   /* f^2 in Q31, <= 2^29 */
    int32_t p = k_sin_coef[5];
    int32_t c = k_cos_coef[6];
    int32_t sn;
    int32_t cs;
    int i;
    for (i = 4; i >= 1; --i) {
        p = k_sin_coef[i] + (int32_t)fx_rshr64(fx_mul64(p, u), 31u);
    }
    for (i = 5; i >= 2; --i) {
        c = k_cos_coef[i] + (int32_t)fx_rshr64(fx_mul64(c, u), 31u);
    }
    /* last steps in Q30 (S_0 and C_1 exceed 1) */
    p = SIN_S0_Q30 + (int32_t)fx_rshr64(fx_mul64(p, u), 32u);
    c = COS_C1_Q30 + (int32_t)fx_rshr64(fx_mul64(c, u), 32u);
    sn = (int32_t)fx_rshr64(fx_mul64(p, f), 31u);
    cs = (int32_t)(IMUQ_Q30_ONE + fx_rshr64(fx_mul64(c, u), 31u));
    if (sn > IMUQ_Q30_ONE) {
        sn = IMUQ_Q30_ONE;
    } else if (sn < -IMUQ_Q30_ONE) {
        sn = -IMUQ_Q30_ONE;
    } else {
        /* |sin| <= 1 */
    }
    if (cs > IMUQ_Q30_ONE) {
        cs = IMUQ_Q30_ONE;
    }
    switch ((unsigned)((uint64_t)k & 3u)) {
    case 0u:
        *s_out = sn;
        *c_out = cs;
        break;
    case 1u:
        *s_out = cs;
        *c_out = -sn;
        break;
    case 2u:
        *s_out = -sn;
        *c_out = -cs;
        break;
    default:
        *s_out = -cs;
        *c_out = sn;
        break;
    }
}

void imuq_sincos_q30(imuq_angle_q29_t angle, imuq_q30_t *sin_out, imuq_q30_t *cos_out)
{
    int32_t s;
    int32_t c;
    sincos_t60(angle_to_t60(angle, 0u), &s, &c);
    if (sin_out != NULL) {
        *sin_out = s;
    }
    if (cos_out != NULL) {
        *cos_out = c;
    }
}

imuq_q30_t imuq_sin_q30(imuq_angle_q29_t angle)
{
    int32_t s;
    int32_t c;
    sincos_t60(angle_to_t60(angle, 0u), &s, &c);
    return s;
}

imuq_q30_t imuq_cos_q30(imuq_angle_q29_t angle)
{
    int32_t s;
    int32_t c;
    sincos_t60(angle_to_t60(angle, 0u), &s, &c);
    return c;
}

void imuq_fx_sincos_half_q30(imuq_angle_q29_t angle, imuq_q30_t *s, imuq_q30_t *c)
{
    sincos_t60(angle_to_t60(angle, 1u), s, c);
}

/* atan(2^-i) in Q31. */
static const int32_t k_cordic_atan[31] = {
    1686629713, 995675659, 526087673, 267050317, 134043374, 67087031, 33551702, 16776875,
    8388565,    4194299,   2097151,   1048576,   524288,    262144,   131072,   65536,
    32768,      16384,     8192,      4096,      2048,      1024,     512,      256,
    128,        64,        32,        16,        8,         4,        2};

/* Scales (X, Y), X >= 0, so that the larger magnitude lies in [2^28, 2^29] (exact left shift,
 * or a rounded right shift for operands above 2^29): the CORDIC gain (1.647) times sqrt(2)
 * then stays below 2^31. */
static void cordic_prescale(int64_t *X, int64_t *Y)
{
    const uint64_t ay = (uint64_t)(*Y < 0 ? -*Y : *Y);
    const uint64_t m = (uint64_t)*X > ay ? (uint64_t)*X : ay;
    const unsigned lz = fx_clz64(m);
    if (lz > 35u) {
        *X = fx_shl64(*X, lz - 35u);
        *Y = fx_shl64(*Y, lz - 35u);
    } else if (lz < 35u) {
        *X = fx_rshr64(*X, 35u - lz);
        *Y = fx_rshr64(*Y, 35u - lz);
    } else {
        /* already in [2^28, 2^29) */
    }
}

/* CORDIC vectoring: the angle (Q31) of (x, y), x >= 0, |angle| <= pi / 2. */
static int64_t cordic_vector(int32_t xi, int32_t yi)
{
    int64_t z = 0;
    unsigned i;
    for (i = 0u; i < 31u; ++i) {
        const int32_t dx = i == 0u ? yi : fx_rshr32(yi, i);
        const int32_t dy = i == 0u ? xi : fx_rshr32(xi, i);
        if (yi > 0) {
            xi += dx;
            yi -= dy;
            z += k_cordic_atan[i];
        } else {
            xi -= dx;
            yi += dy;
            z -= k_cordic_atan[i];
        }
    }
    return z;
}

imuq_angle_q29_t imuq_atan2_q29(int32_t y, int32_t x)
{
    int64_t X = x;
    int64_t Y = y;
    int64_t off = 0;
    int64_t r;
    if (y == 0) {
        return x >= 0 ? 0 : IMUQ_ANGLE_Q29_PI;
    }
    if (x == 0) {
        return y > 0 ? IMUQ_ANGLE_Q29_HALF_PI : -IMUQ_ANGLE_Q29_HALF_PI;
    }
    if (X < 0) {
        X = -X;
        Y = -Y;
        off = y > 0 ? PI_Q31 : -PI_Q31;
    }
    cordic_prescale(&X, &Y);
    r = fx_rshr64(off + cordic_vector((int32_t)X, (int32_t)Y), 2u);
    if (r > IMUQ_ANGLE_Q29_PI) {
        r = IMUQ_ANGLE_Q29_PI;
    } else if (r <= -IMUQ_ANGLE_Q29_PI) {
        r = -IMUQ_ANGLE_Q29_PI + 1;
    } else {
        /* in (-pi, pi] */
    }
    return (imuq_angle_q29_t)r;
}

/* sqrt(1 - x^2) in Q1.30 for |x| <= 1.0 (Q1.30), rounded. */
static int32_t cos_from_sin_q30(int32_t x)
{
    const uint64_t v = ((uint64_t)1 << 60) - (uint64_t)fx_mul64(x, x);
    uint32_t r = imuq_isqrt_u64(v);
    if (v - fx_umul64(r, r) > (uint64_t)r) {
        r += 1u;
    }
    return (int32_t)r;
}

imuq_angle_q29_t imuq_asin_q29(imuq_q30_t x)
{
    if (x >= IMUQ_Q30_ONE) {
        return IMUQ_ANGLE_Q29_HALF_PI;
    }
    if (x <= -IMUQ_Q30_ONE) {
        return -IMUQ_ANGLE_Q29_HALF_PI;
    }
    return imuq_atan2_q29(x, cos_from_sin_q30(x));
}

imuq_angle_q29_t imuq_acos_q29(imuq_q30_t x)
{
    if (x >= IMUQ_Q30_ONE) {
        return 0;
    }
    if (x <= -IMUQ_Q30_ONE) {
        return IMUQ_ANGLE_Q29_PI;
    }
    return imuq_atan2_q29(cos_from_sin_q30(x), x);
}

imuq_angle_q29_t imuq_angle_wrap_q29(imuq_angle_q29_t angle)
{
    const int64_t two_pi = INT64_C(3373259426);
    int64_t a = angle;
    if (a > IMUQ_ANGLE_Q29_PI) {
        a -= two_pi;
    } else if (a <= -IMUQ_ANGLE_Q29_PI) {
        a += two_pi;
    } else {
        /* in (-pi, pi] */
    }
    return (imuq_angle_q29_t)a;
}

/* ---- time step ------------------------------------------------------------------------ */

imuq_dt_q32_t imuq_dt_from_us_q32(uint32_t us)
{
    /* dt = us * 2^32 / 10^6 = us * 4294.967296 exactly: the integer part 4294 plus the
     * fraction 0.967296 in Q32 (4154504686, error 0.45 / 2^32). */
    if (us >= 1000000u) {
        return UINT32_MAX;
    }
    return us * 4294u + (uint32_t)((fx_umul64(us, 4154504686u) + 0x80000000u) >> 32);
}

/* ---- fixed 3-vectors ------------------------------------------------------------------ */

int32_t imuq_vec3_dot_q30(imuq_vec3_q30_t a, imuq_vec3_q30_t b)
{
    /* Each product is < 2^62 in magnitude; halving each keeps the sum of three in range. */
    const int64_t s = fx_asr64(fx_mul64(a.x, b.x), 1u) + fx_asr64(fx_mul64(a.y, b.y), 1u) +
                      fx_asr64(fx_mul64(a.z, b.z), 1u);
    return fx_sat32(fx_rshr64(s, 29u));
}

imuq_vec3_q30_t imuq_vec3_cross_q30(imuq_vec3_q30_t a, imuq_vec3_q30_t b)
{
    /* A difference of two 32x32 products lies in (-2^63, 2^63): no overflow. */
    imuq_vec3_q30_t r;
    r.x = fx_sat32(fx_rshr64(fx_mul64(a.y, b.z) - fx_mul64(a.z, b.y), 30u));
    r.y = fx_sat32(fx_rshr64(fx_mul64(a.z, b.x) - fx_mul64(a.x, b.z), 30u));
    r.z = fx_sat32(fx_rshr64(fx_mul64(a.x, b.y) - fx_mul64(a.y, b.x), 30u));
    return r;
}

/* Unit vector of (x, y, z), any common scale. */
static imuq_status_t normalize3(int32_t x, int32_t y, int32_t z, imuq_vec3_q30_t *out)
{
    uint32_t m = fx_uabs32(x);
    unsigned sh;
    uint64_t n;
    uint32_t r;
    int e = 0;
    unsigned shift;
    if (fx_uabs32(y) > m) {
        m = fx_uabs32(y);
    }
    if (fx_uabs32(z) > m) {
        m = fx_uabs32(z);
    }
    if (m == 0u) {
        out->x = 0;
        out->y = 0;
        out->z = 0;
        return IMUQ_ERR_DEGENERATE;
    }
    /* Scale exactly so that the largest magnitude is in [2^30, 2^31]. */
    sh = fx_clz32(m);
    sh = sh > 0u ? sh - 1u : 0u;
    x = (int32_t)fx_shl64(x, sh);
    y = (int32_t)fx_shl64(y, sh);
    z = (int32_t)fx_shl64(z, sh);
    n = (uint64_t)fx_mul64(x, x) + (uint64_t)fx_mul64(y, y) + (uint64_t)fx_mul64(z, z);
    r = imuq_rsqrt_u64(n, &e); /* 1/|v| = r 2^(-30 - e), e in {31, 32} */
    shift = (unsigned)e;
    out->x = fx_scale_round(x, r, shift);
    out->y = fx_scale_round(y, r, shift);
    out->z = fx_scale_round(z, r, shift);
    return IMUQ_OK;
}

imuq_status_t imuq_vec3_normalize_q30(imuq_vec3_q30_t v, imuq_vec3_q30_t *out)
{
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    return normalize3(v.x, v.y, v.z, out);
}

imuq_status_t imuq_vec3_direction_q16(imuq_vec3_q16_t v, imuq_vec3_q30_t *out)
{
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    return normalize3(v.x, v.y, v.z, out);
}
