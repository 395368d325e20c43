/* imuq robust orientation filter, integer-only fixed point (robust_q30.h). The algorithm is
 * that of robust_f32.c step for step; docs/robust-filter.md ("Fixed point") lists the internal
 * formats. No float or double anywhere in this file. */
#include "imuq/robust_q30.h"
#include "fixed_internal.h"

#include <stdbool.h>
#include <stddef.h>

#define ONE_Q30 ((int32_t)0x40000000)
#define TWO_PI_Q29 ((int64_t)3373259426) /* round(2 pi 2^29) */
#define SQRT2_Q30 ((int64_t)1518500250)
#define SQRT_HALF_Q30 ((int32_t)759250125)
/* acc below 1/256 m/s^2 (Q20 squared, Q40) is treated as absent */
#define ACC_MIN_SQ_Q40 ((uint64_t)1 << 24)
/* sin(0.6 deg) in Q30: a field closer than this to vertical carries no heading */
#define MAG_SIN_MIN_Q30 11243993
/* vz (Q30) at or below -0.999999: upside down, turn about x */
#define VZ_FLIP_Q30 (-1073740750)

#define US_PER_S 1000000u

/* Powers of two as plain constants (a left shift of a signed 1 is MISRA 10.1). */
#define P2_14 16384
#define P2_15 32768
#define P2_16 65536
#define P2_24 16777216
#define P2_26 67108864
#define P2_27 134217728
#define P2_20_I64 ((int64_t)1048576)
#define P2_24_I64 ((int64_t)16777216)
#define P2_29_I64 ((int64_t)536870912)
#define P2_30_I64 ((int64_t)1073741824)
#define P2_31_I64 ((int64_t)2147483648)
#define P2_45_I64 ((int64_t)35184372088832)

const imuq_robust_config_q30_t imuq_robust_default_config_q30 = {
    .tau_acc_s_q16 = 3 * 65536,
    .tau_heading_s_q16 = 10 * 65536,
    .rest_tau_s_q16 = 32768,
    .rest_min_s_q16 = 98304,
    .rest_gyr_q25 = 1171271,  /* 2 deg/s */
    .rest_acc_q16 = 32768,    /* 0.5 m/s^2 */
    .rest_rate_q25 = 2342541, /* 4 deg/s */
    .tau_bias_s_q16 = 3 * 65536,
    .bias_max_q25 = 1171271, /* 2 deg/s */
    .jerk_q16 = 10 * 65536,
    .jerk_hold_s_q16 = 1966, /* 0.03 s */
    .tau_mag_ref_s_q16 = 20 * 65536,
    .mag_norm_rel_q30 = 64424509, /* 0.06 */
    .mag_dip_q29 = 107374182,     /* 0.2 rad */
    .mag_new_field_s_q16 = 60 * 65536,
    .mag_latency_s_q16 = 0,
    .init_s_q16 = 65536,
    .dt_max_s_q16 = 32768,
    .earth = IMUQ_EARTH_ENU,
};

/* ---- integer helpers --------------------------------------------------------------------
 * The hot path avoids library calls: on ARMv6-M (Cortex-M0) a 64-bit product is a call to
 * __aeabi_lmul (64 x 64 bits, ~40 instructions) and imuq_rshr_i64 a call as well; the inline
 * forms below cost a third of that. */
static int32_t sat32(int64_t x)
{
    return x > INT32_MAX ? INT32_MAX : (x < INT32_MIN ? INT32_MIN : (int32_t)x);
}

/* |a| as uint32 (INT32_MIN gives 2^31) */
static inline uint32_t uabs32(int32_t a)
{
    return a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
}

/* exact a * b for uint32 operands */
static inline uint64_t umul64(uint32_t a, uint32_t b)
{
#if defined(__ARM_ARCH_6M__)
    /* four 16 x 16 -> 32 MULS (ARMv6-M has no long multiply) */
    const uint32_t al = a & 0xFFFFu;
    const uint32_t ah = a >> 16;
    const uint32_t bl = b & 0xFFFFu;
    const uint32_t bh = b >> 16;
    const uint32_t ll = al * bl;
    const uint32_t m1 = al * bh;
    const uint32_t m2 = ah * bl;
    uint32_t hi = ah * bh;
    const uint32_t lo1 = ll + (m1 << 16);
    hi += (m1 >> 16) + (lo1 < ll ? 1u : 0u);
    const uint32_t lo2 = lo1 + (m2 << 16);
    hi += (m2 >> 16) + (lo2 < lo1 ? 1u : 0u);
    return ((uint64_t)hi << 32) | lo2;
#else
    return (uint64_t)a * b;
#endif
}

/* exact a * b for int32 operands (|result| <= 2^62) */
static inline int64_t mul64(int32_t a, int32_t b)
{
    const int64_t r = (int64_t)umul64(uabs32(a), uabs32(b));
    return (a < 0) != (b < 0) ? -r : r;
}

/* exact a * b for an int32 and a uint32 (|result| < 2^63) */
static inline int64_t mul64su(int32_t a, uint32_t b)
{
    const int64_t r = (int64_t)umul64(uabs32(a), b);
    return a < 0 ? -r : r;
}

/* floor(x / 2^n): the one signed arithmetic shift of the fixed-point code (fixed_internal.h,
 * where its MISRA 10.1 deviation is documented). */
static inline int64_t asr64(int64_t x, unsigned n)
{
    return fx_asr64(x, n);
}

static inline int32_t asr32(int32_t x, unsigned n)
{
    return fx_asr32(x, n);
}

/* round(x / 2^n) (ties up) for |x| < 2^62, 1 <= n <= 62 */
static inline int64_t rsh64(int64_t x, unsigned n)
{
    const unsigned s = n - 1u;
    const uint64_t half = (uint64_t)1u << s;
    return asr64(x + (int64_t)half, n);
}

/* round(a * b / 2^n), saturated to int32. Exact where the core has a 32 x 32 -> 64 multiply.
 * On ARMv6-M (no long multiply: a 64-bit product is a call to __aeabi_lmul) it is built from
 * four 16 x 16 -> 32 MULS in 32-bit arithmetic, |error| <= 1 LSB, for 18 <= n <= 31 (other n
 * take the exact path). */
static inline int32_t mulq(int32_t a, int32_t b, unsigned n)
{
#if defined(__ARM_ARCH_6M__)
    if (n >= 18u && n <= 31u) {
        const int32_t ah = asr32(a, 16);
        const int32_t bh = asr32(b, 16);
        const uint32_t alu = (uint32_t)a & 0xFFFFu;
        const uint32_t blu = (uint32_t)b & 0xFFFFu;
        const int32_t al = (int32_t)alu;
        const int32_t bl = (int32_t)blu;
        /* a b = ah bh 2^32 + (ah bl + al bh) 2^16 + al bl. The middle terms in units of 2^17:
         * each half is below 2^30 and (al bl) / 2^17 below 2^15, so the sum fits int32. */
        const int32_t mid = asr32(ah * bl, 1) + asr32(al * bh, 1) +
                            (int32_t)(((uint32_t)al * (uint32_t)bl) >> 17);
        const unsigned k = n - 17u;
        const uint32_t rbit = ((uint32_t)mid >> (k - 1u)) & 1u; /* rounding bit */
        const int32_t lo = asr32(mid, k) + (int32_t)rbit;
        const int32_t hh = ah * bh; /* |hh| <= 2^30 */
        const uint32_t limu = 0x3FFFFFFFu >> (31u - n); /* hh 2^(32-n) within int32 */
        const int32_t lim = (int32_t)limu;
        if (hh > lim || hh < -lim) {
            return hh > 0 ? INT32_MAX : INT32_MIN;
        }
        const uint32_t scale = (uint32_t)1u << (32u - n);
        const int32_t hi = hh * (int32_t)scale;
        if (lo > 0 && hi > INT32_MAX - lo) {
            return INT32_MAX;
        }
        if (lo < 0 && hi < INT32_MIN - lo) {
            return INT32_MIN;
        }
        return hi + lo;
    }
#endif
    return sat32(rsh64(mul64(a, b), n));
}

/* round(x / 2^n), saturated to int32 */
static inline int32_t rsh32(int64_t x, unsigned n)
{
    return sat32(rsh64(x, n));
}

static int32_t shl_sat(int32_t x, unsigned n)
{
    const uint32_t p = (uint32_t)1u << n; /* n <= 5 */
    return sat32(mul64(x, (int32_t)p));
}

static int64_t iabs64(int64_t x)
{
    return x < 0 ? -x : x;
}

/* Q1.30 Hamilton product, each component one rounding of an exact int64 sum. */
static void qmul(const int32_t a[4], const int32_t b[4], int32_t out[4])
{
    const int32_t a0 = a[0];
    const int32_t a1 = a[1];
    const int32_t a2 = a[2];
    const int32_t a3 = a[3];
    const int32_t b0 = b[0];
    const int32_t b1 = b[1];
    const int32_t b2 = b[2];
    const int32_t b3 = b[3];
    out[0] = sat32((int64_t)mulq(a0, b0, 30) - mulq(a1, b1, 30) - mulq(a2, b2, 30) - mulq(a3, b3, 30));
    out[1] = sat32((int64_t)mulq(a0, b1, 30) + mulq(a1, b0, 30) + mulq(a2, b3, 30) - mulq(a3, b2, 30));
    out[2] = sat32((int64_t)mulq(a0, b2, 30) - mulq(a1, b3, 30) + mulq(a2, b0, 30) + mulq(a3, b1, 30));
    out[3] = sat32((int64_t)mulq(a0, b3, 30) + mulq(a1, b2, 30) - mulq(a2, b1, 30) + mulq(a3, b0, 30));
}

/* v / |v| in Q1.30 for an int32 vector of any format (n components); false if zero. */
static bool unitize(int32_t *v, int n)
{
    uint64_t n2 = 0u;
    int e;
    for (int i = 0; i < n; ++i) {
        n2 += umul64(uabs32(v[i]), uabs32(v[i]));
    }
    if (n2 == 0u) {
        return false;
    }
    const uint32_t m = imuq_rsqrt_u64(n2, &e); /* 1/sqrt(n2) = m 2^-30 2^-e, m <= 2^31 */
    for (int i = 0; i < n; ++i) {
        const int64_t p = (int64_t)umul64(uabs32(v[i]), m);
        const int32_t r = rsh32(p, (unsigned)e);
        v[i] = v[i] < 0 ? -r : r;
    }
    return true;
}

/* Normalises a Q1.30 quaternion. Nearly unit (| |q|^2 - 1 | < 2^-10, every step of the filter)
 * by one Newton step, 1/sqrt(1 + d) ~ 1 - d/2 (residual 3d^2/8, removed by the next step);
 * otherwise exactly; zero becomes the identity. */
static void qnormalize(int32_t q[4])
{
    const int64_t n2 = (int64_t)mulq(q[0], q[0], 30) + mulq(q[1], q[1], 30) +
                       mulq(q[2], q[2], 30) + mulq(q[3], q[3], 30);
    const int64_t d = n2 - ONE_Q30;
    if (iabs64(d) < P2_20_I64) {
        const int32_t f = (int32_t)(ONE_Q30 - asr64(d, 1));
        for (int i = 0; i < 4; ++i) {
            q[i] = mulq(q[i], f, 30);
        }
    } else if (!unitize(q, 4)) {
        q[0] = ONE_Q30;
        q[1] = 0;
        q[2] = 0;
        q[3] = 0;
    } else {
        /* normalised exactly by unitize */
    }
}

/* round(q v / 2^15) for |q| <= 2^15 (Q1.15) and |v| < 2^30: two 16 x 16 MULS, all in int32
 * (|q vh 2| <= 2^30, |q vl| < 2^31), |error| <= 1 LSB. q is clamped to +-2^15 first: a Q1.30
 * component a few LSB above 1 (a not yet renormalised state) rounds to 2^15 + 1, and
 * (2^15 + 1) vl + 2^14 would overflow int32 (found by the robust_q30 fuzz target). */
static inline int32_t mul15(int32_t q15, int32_t v)
{
    const int32_t lim = P2_15;
    const int32_t q = q15 > lim ? lim : (q15 < -lim ? -lim : q15);
    const int32_t vh = asr32(v, 16); /* |vh| < 2^14 */
    const uint32_t vlu = (uint32_t)v & 0xFFFFu;
    const int32_t vl = (int32_t)vlu;
    return q * vh * 2 + asr32(q * vl + 16384, 15);
}

static inline int32_t clamp27(int32_t v)
{
    const int32_t lim = P2_27;
    return v > lim ? lim : (v < -lim ? -lim : v);
}

/* out = R(q) v for unit Q1.30 q, for measurement vectors v in any format with components
 * clamped to +-2^27 (acc Q11.20: +-128 m/s^2; mag Q15.16: +-2048). q is rounded to Q1.15, so
 * the rotation is exact to 2^-15 (3e-5 rad, averaged by the filter's low-passes) and every
 * product is two 16 x 16 multiplies in 32-bit arithmetic (a Cortex-M0 has no long multiply):
 * |t_i| <= 2 sqrt(3) 2^27 < 2^30 and every sum below stays under 2^27 + 3 2^29 < 2^31. */
static void qrotate(const int32_t q[4], const int32_t v[3], int32_t out[3])
{
    const int32_t w = rsh32(q[0], 15);
    const int32_t x = rsh32(q[1], 15);
    const int32_t y = rsh32(q[2], 15);
    const int32_t z = rsh32(q[3], 15);
    const int32_t vx = clamp27(v[0]);
    const int32_t vy = clamp27(v[1]);
    const int32_t vz = clamp27(v[2]);
    /* t = 2 (u x v), then v + w t + u x t */
    const int32_t tx = 2 * (mul15(y, vz) - mul15(z, vy));
    const int32_t ty = 2 * (mul15(z, vx) - mul15(x, vz));
    const int32_t tz = 2 * (mul15(x, vy) - mul15(y, vx));
    out[0] = vx + mul15(w, tx) + mul15(y, tz) - mul15(z, ty);
    out[1] = vy + mul15(w, ty) + mul15(z, tx) - mul15(x, tz);
    out[2] = vz + mul15(w, tz) + mul15(x, ty) - mul15(y, tx);
}

/* a (x) b to Q1.15 precision, result in Q1.30: for q6 = q_a (x) q_g, which only rotates the
 * magnetometer (qrotate rounds it to Q1.15 anyway). Sixteen 16 x 16 MULS. */
static void qmul_coarse(const int32_t a[4], const int32_t b[4], int32_t out[4])
{
    const int32_t a0 = rsh32(a[0], 15);
    const int32_t a1 = rsh32(a[1], 15);
    const int32_t a2 = rsh32(a[2], 15);
    const int32_t a3 = rsh32(a[3], 15);
    const int32_t b0 = rsh32(b[0], 15);
    const int32_t b1 = rsh32(b[1], 15);
    const int32_t b2 = rsh32(b[2], 15);
    const int32_t b3 = rsh32(b[3], 15);
    /* |a_i b_j| <= 2^30: each product fits int32 (named before widening: MISRA 10.8), the sum
     * of four does not */
    const int32_t p00 = a0 * b0;
    const int32_t p01 = a0 * b1;
    const int32_t p02 = a0 * b2;
    const int32_t p03 = a0 * b3;
    const int32_t p10 = a1 * b0;
    const int32_t p11 = a1 * b1;
    const int32_t p12 = a1 * b2;
    const int32_t p13 = a1 * b3;
    const int32_t p20 = a2 * b0;
    const int32_t p21 = a2 * b1;
    const int32_t p22 = a2 * b2;
    const int32_t p23 = a2 * b3;
    const int32_t p30 = a3 * b0;
    const int32_t p31 = a3 * b1;
    const int32_t p32 = a3 * b2;
    const int32_t p33 = a3 * b3;
    out[0] = sat32((int64_t)p00 - (int64_t)p11 - (int64_t)p22 - (int64_t)p33);
    out[1] = sat32((int64_t)p01 + (int64_t)p10 + (int64_t)p23 - (int64_t)p32);
    out[2] = sat32((int64_t)p02 - (int64_t)p13 + (int64_t)p20 + (int64_t)p31);
    out[3] = sat32((int64_t)p03 + (int64_t)p12 - (int64_t)p21 + (int64_t)p30);
}

/* corr (x) a for a tilt correction corr = (1 + d0, c1, c2, 0) (unit, Q1.30) as
 * a + (d0, c1, c2, 0)-terms: each product has a small factor, so a in Q1.15 suffices (relative
 * error 2^-15 of the correction itself). */
static void qcorrect(const int32_t corr[4], const int32_t a[4], int32_t out[4])
{
    const int32_t d0 = corr[0] - ONE_Q30;
    const int32_t c1 = corr[1];
    const int32_t c2 = corr[2];
    const int32_t a0 = rsh32(a[0], 15);
    const int32_t a1 = rsh32(a[1], 15);
    const int32_t a2 = rsh32(a[2], 15);
    const int32_t a3 = rsh32(a[3], 15);
    const int32_t o0 = sat32((int64_t)a[0] + mul15(a0, d0) - mul15(a1, c1) - mul15(a2, c2));
    const int32_t o1 = sat32((int64_t)a[1] + mul15(a1, d0) + mul15(a0, c1) + mul15(a3, c2));
    const int32_t o2 = sat32((int64_t)a[2] + mul15(a2, d0) - mul15(a3, c1) + mul15(a0, c2));
    const int32_t o3 = sat32((int64_t)a[3] + mul15(a3, d0) + mul15(a2, c1) - mul15(a1, c2));
    out[0] = o0;
    out[1] = o1;
    out[2] = o2;
    out[3] = o3;
}

/* atan(2^-i) in Q2.29, i = 0..23 */
static const int32_t k_atan_q29[24] = {
    421657428, 248918915, 131521918, 66762579, 33510843, 16771758, 8387925, 4194219,
    2097141,   1048575,   524288,    262144,   131072,   65536,    32768,    16384,
    8192,      4096,      2048,      1024,     512,      256,      128,      64};
#define CORDIC_ITER 20u               /* residual angle < atan(2^-19) = 1.9e-6 rad */
#define CORDIC_INV_GAIN_Q30 652032874 /* round(2^30 / prod sqrt(1 + 2^-2i)) (to 1e-12 for 20) */

/* atan2(y, x) in Q2.29 rad, (-pi, pi], by CORDIC vectoring (20 iterations: error < 2e-6 rad),
 * and *mag = sqrt(x^2 + y^2) in the unit of x and y (relative error ~1e-7). (0, 0) gives 0. */
static int32_t cordic_atan2(int32_t y, int32_t x, int32_t *mag)
{
    int64_t X = x;
    int64_t Y = y;
    int32_t z = 0;
    int32_t off = 0;
    if (X < 0) {
        X = -X;
        Y = -Y;
        off = y >= 0 ? IMUQ_ANGLE_Q29_PI : -IMUQ_ANGLE_Q29_PI;
    }
    /* |X|, |Y| <= 2^31: the larger magnitude fits uint32 */
    uint32_t mm = (uint32_t)(X > iabs64(Y) ? X : iabs64(Y));
    if (mm == 0u) {
        *mag = 0;
        return 0;
    }
    /* bit length of mm, then bring it to [2^27, 2^28]: with the gain 1.65 and sqrt 2 < 2^30 */
    int len = 1;
    for (unsigned step = 16u; step > 0u; step >>= 1) {
        if (mm >= ((uint32_t)1 << step)) {
            mm >>= step;
            len += (int)step;
        }
    }
    const int sh = len - 28;
    int32_t xi;
    int32_t yi;
    if (sh > 0) {
        xi = (int32_t)rsh64(X, (unsigned)sh);
        yi = (int32_t)rsh64(Y, (unsigned)sh);
    } else {
        /* |X|, |Y| < 2^28 here: the scaled values fit int32 */
        const uint64_t upu = (uint64_t)1u << (unsigned)(-sh);
        const int64_t up = (int64_t)upu;
        xi = (int32_t)(X * up);
        yi = (int32_t)(Y * up);
    }
    for (unsigned i = 0u; i < CORDIC_ITER; ++i) {
        const int32_t dx = asr32(yi, i);
        const int32_t dy = asr32(xi, i);
        if (yi > 0) {
            xi += dx;
            yi -= dy;
            z += k_atan_q29[i];
        } else {
            xi -= dx;
            yi += dy;
            z -= k_atan_q29[i];
        }
    }
    const int64_t r = mulq(xi, CORDIC_INV_GAIN_Q30, 30);
    if (sh >= 0) {
        const uint64_t up = (uint64_t)1u << (unsigned)sh;
        *mag = sat32(r * (int64_t)up);
    } else {
        *mag = rsh32(r, (unsigned)(-sh));
    }
    const int64_t a = (int64_t)z + off;
    return a > IMUQ_ANGLE_Q29_PI ? (int32_t)(a - TWO_PI_Q29) : (int32_t)a;
}

static int32_t wrap_q29(int64_t a)
{
    if (a > IMUQ_ANGLE_Q29_PI) {
        a -= TWO_PI_Q29;
    } else if (a < -(int64_t)IMUQ_ANGLE_Q29_PI) {
        a += TWO_PI_Q29;
    } else {
        /* within (-pi, pi] */
    }
    return sat32(a);
}

/* ---- gains -------------------------------------------------------------------------------- */
typedef struct {
    int32_t ke_m;     /* k_e = ke_m 2^-ke_sh */
    unsigned ke_sh;
    int32_t kp;       /* Q1.30 */
    int32_t k1[4];    /* Q1.30 first-order gains: rest, bias, ref, heading */
    uint32_t dt_us;
} gains_t;

/* Butterworth gains as in robust_f32.c: x = w_c dt / 2, C = tan x ~ x (1 + x^2 / 3),
 * D = 1 + sqrt(2) C + C^2, k_e = C^2 / D, k_p = (2 sqrt(2) C + 2 C^2) / D, 1/D by Newton.
 * Config validation keeps x <= 0.25. */
static void lp_gains(uint32_t half_wc_q24, imuq_dt_q32_t dt, gains_t *g)
{
    const uint64_t x40 = umul64(half_wc_q24, dt) >> 16; /* Q56 -> Q40, < 2^38 */
    const int32_t x30 = (int32_t)(x40 >> 10);
    const int32_t x2_30 = mulq(x30, x30, 30);
    const int32_t x3_30 = mulq(x2_30, x30, 30);
    const int64_t c40 = (int64_t)x40 + rsh64(mul64(x3_30, 1431655765), 32) * 1024; /* + x^3/3 */
    unsigned sh = 0u;
    int64_t cm = c40;
    while (cm >= P2_31_I64) {
        cm = asr64(cm, 1);
        ++sh;
    }
    const int32_t c30 = (int32_t)rsh64(c40, 10);
    const int32_t c2_30 = mulq(c30, c30, 30);
    const int32_t d = mulq((int32_t)SQRT2_Q30, c30, 30) + c2_30; /* D - 1, Q30 */
    int32_t r = ONE_Q30 - d + mulq(d, d, 30);                    /* 1/D to O(d^3) */
    int iters = 3;
    if (d < P2_24) {
        iters = 1; /* d < 2^-6: d^3 is already < 4 LSB */
    }
    for (int i = 0; i < iters; ++i) {
        const int32_t dr = mulq(ONE_Q30 + d, r, 30); /* D r, Q30 */
        r = mulq(r, sat32(2 * (int64_t)ONE_Q30 - dr), 30); /* 2 - D r ~ 1 */
    }
    /* k_e = cm^2 2^(2 sh - 80) r 2^-30, kept as a 31-bit mantissa: k_e = ke_m 2^-(49 - 2 sh) */
    const int32_t c2m = (int32_t)rsh64(mul64((int32_t)cm, (int32_t)cm), 31);
    g->ke_m = mulq(c2m, r, 30);
    g->ke_sh = 49u - 2u * sh;
    const int32_t kp0 = mulq((int32_t)SQRT2_Q30, c30, 29) + 2 * c2_30; /* Q30 */
    g->kp = mulq(kp0, r, 30);
}

static void make_gains(const imuq_robust_q30_t *s, imuq_dt_q32_t dt, gains_t *g)
{
    lp_gains(s->half_wc_q24, dt, g);
    for (int i = 0; i < 4; ++i) {
        const uint64_t k = umul64(dt, s->inv_tau_q16[i]) >> 18; /* Q48 -> Q30 */
        g->k1[i] = k > (uint64_t)ONE_Q30 ? ONE_Q30 : (int32_t)k;
    }
    g->dt_us = (uint32_t)((umul64(dt, US_PER_S) + 0x80000000u) >> 32);
}

/* ---- config -------------------------------------------------------------------------------- */
static bool in_range(int32_t v, int32_t lo, int32_t hi)
{
    return v >= lo && v <= hi;
}

#define S_Q16(sec) ((int32_t)((sec) * 65536))

static bool config_valid(const imuq_robust_config_q30_t *c)
{
    if (!(in_range(c->tau_acc_s_q16, 3277, S_Q16(100)) &&
          in_range(c->tau_heading_s_q16, 3277, S_Q16(1000)) &&
          in_range(c->rest_tau_s_q16, 655, S_Q16(10)) &&
          in_range(c->rest_min_s_q16, 0, S_Q16(100)) &&
          in_range(c->rest_gyr_q25, 1, IMUQ_RATE_Q25_ONE) &&
          in_range(c->rest_acc_q16, 1, S_Q16(10)) &&
          in_range(c->rest_rate_q25, 1, IMUQ_RATE_Q25_ONE) &&
          in_range(c->tau_bias_s_q16, 655, S_Q16(1000)) &&
          in_range(c->bias_max_q25, 0, IMUQ_RATE_Q25_ONE) &&
          in_range(c->jerk_q16, 6554, S_Q16(100)) &&
          in_range(c->jerk_hold_s_q16, 0, S_Q16(10)) &&
          in_range(c->tau_mag_ref_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_norm_rel_q30, 1073742, ONE_Q30) &&
          in_range(c->mag_dip_q29, 536871, 805306368) &&
          in_range(c->mag_new_field_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_latency_s_q16, -6554, 6554) && in_range(c->init_s_q16, 0, S_Q16(10)) &&
          in_range(c->dt_max_s_q16, 1, 65535) &&
          (c->earth == IMUQ_EARTH_ENU || c->earth == IMUQ_EARTH_NED ||
           c->earth == IMUQ_EARTH_NWU))) {
        return false;
    }
    /* low-pass step x = dt_max sqrt(2) / (2 tau_acc) <= 0.25 (the gain formulas' range) */
    return (int64_t)c->dt_max_s_q16 * 2 * SQRT2_Q30 <= (int64_t)c->tau_acc_s_q16 * ONE_Q30;
}

static uint32_t s_q16_to_us(int32_t t)
{
    return (uint32_t)(((uint64_t)(uint32_t)t * US_PER_S + 32768u) >> 16);
}

static uint32_t inv_q16(int32_t tau_q16)
{
    const int32_t half = tau_q16 / 2; /* tau_q16 > 0 (config_valid) */
    const uint64_t q = (((uint64_t)1u << 32) + (uint64_t)half) / (uint64_t)tau_q16;
    return (uint32_t)q;
}

static void reset_state(imuq_robust_q30_t *s)
{
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = 0;
        s->gyr_lp[i] = 0;
        s->acc_lp[i] = 0;
        s->lp_y[i] = 0;
        s->lp_p[i] = 0;
        s->lp_u[i] = 0;
        s->acc_prev[i] = 0;
    }
    s->qg[0] = ONE_Q30;
    s->qa[0] = ONE_Q30;
    for (int i = 1; i < 4; ++i) {
        s->qg[i] = 0;
        s->qa[i] = 0;
    }
    s->delta = 0;
    s->mag_norm = 0;
    s->mag_dip = 0;
    s->cand_norm = 0;
    s->cand_dip = 0;
    s->rest_us = 0u;
    s->gate_us = 0u;
    s->reject_us = 0u;
    s->t_us = 0u;
    s->acc_n = 0u;
    s->mag_n = 0u;
    s->flags = 0u;
    s->rejected = 0u;
}

imuq_status_t imuq_robust_init_q30(imuq_robust_q30_t *self, const imuq_robust_config_q30_t *cfg)
{
    if (self == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    if (!config_valid(cfg)) {
        return IMUQ_ERR_CONFIG;
    }
    /* sqrt(2)/2 / tau: Q30 / Q16 -> Q14, scaled to Q24 (every field is positive here) */
    const int32_t tau_half = cfg->tau_acc_s_q16 / 2;
    const uint64_t half_wc =
        (((uint64_t)SQRT_HALF_Q30 << 10) + (uint64_t)tau_half) / (uint64_t)cfg->tau_acc_s_q16;
    self->half_wc_q24 = (uint32_t)half_wc;
    self->inv_tau_q16[0] = inv_q16(cfg->rest_tau_s_q16);
    self->inv_tau_q16[1] = inv_q16(cfg->tau_bias_s_q16);
    self->inv_tau_q16[2] = inv_q16(cfg->tau_mag_ref_s_q16);
    self->inv_tau_q16[3] = inv_q16(cfg->tau_heading_s_q16);
    self->rest_gyr_sq = rsh32((int64_t)cfg->rest_gyr_q25 * cfg->rest_gyr_q25, 20);
    self->rest_rate_sq = rsh32((int64_t)cfg->rest_rate_q25 * cfg->rest_rate_q25, 20);
    self->rest_acc_sq = rsh32((int64_t)cfg->rest_acc_q16 * cfg->rest_acc_q16, 12); /* Q20 */
    self->bias_max = shl_sat(cfg->bias_max_q25, 5);
    self->jerk_sq = rsh32((int64_t)cfg->jerk_q16 * cfg->jerk_q16, 22);
    self->jerk_hold_us = s_q16_to_us(cfg->jerk_hold_s_q16);
    self->rest_min_us = s_q16_to_us(cfg->rest_min_s_q16);
    self->norm_rel = cfg->mag_norm_rel_q30;
    const int32_t dip_half = cfg->mag_dip_q29 / 2;
    const uint64_t inv_dip =
        (((uint64_t)1u << 45) + (uint64_t)dip_half) / (uint64_t)cfg->mag_dip_q29;
    self->inv_dip_q16 = (int32_t)inv_dip;
    self->new_field_us = s_q16_to_us(cfg->mag_new_field_s_q16);
    self->latency_q16 = cfg->mag_latency_s_q16;
    self->init_us = s_q16_to_us(cfg->init_s_q16);
    self->dt_max_q32 = (uint32_t)cfg->dt_max_s_q16 << 16;
    self->earth = (uint8_t)cfg->earth;
    reset_state(self);
    self->ready = 1u;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_reset_q30(imuq_robust_q30_t *self)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    reset_state(self);
    return IMUQ_OK;
}

/* ---- steps --------------------------------------------------------------------------------- */
/* (d / 2^sh)^2 in 32 bits for |d| < lim (lim <= 2^(sh + 15)); at or above lim sets *huge (the
 * caller's threshold is below lim^2). The rest thresholds need ~1e-3 relative precision only. */
static uint32_t sq_small(int64_t d, unsigned sh, int64_t lim, bool *huge)
{
    if (iabs64(d) >= lim) {
        *huge = true;
        return 0u;
    }
    const int32_t r = (int32_t)rsh64(d, sh);
    const int32_t r2 = r * r; /* |r| < 2^15 */
    return (uint32_t)r2;
}

/* x + k (target - x), k in Q1.30; the difference saturates at the int32 range */
static int32_t follow(int32_t x, int32_t k, int32_t target)
{
    return sat32((int64_t)x + mulq(k, sat32((int64_t)target - x), 30));
}

static uint32_t rest_step(imuq_robust_q30_t *s, const gains_t *k, const int32_t g30[3],
                          const int32_t a20[3], bool acc_ok)
{
    /* gyro differences in Q1.15 (|d| < 1 rad/s, the largest threshold), squares Q2.30; acc
     * differences in Q10 (|d| < 16 m/s^2, above the largest threshold 10), squares Q20 */
    uint32_t dg2 = 0u;
    uint32_t da2 = 0u;
    uint32_t dr2 = 0u;
    bool huge = false;
    for (int i = 0; i < 3; ++i) {
        const int32_t gl = follow(s->gyr_lp[i], k->k1[0], g30[i]);
        s->gyr_lp[i] = gl;
        dg2 += sq_small((int64_t)g30[i] - gl, 15, P2_30_I64, &huge);
        dr2 += sq_small((int64_t)gl - s->bias[i], 15, P2_30_I64, &huge);
        if (acc_ok) {
            const int32_t al = follow(s->acc_lp[i], k->k1[0], a20[i]);
            s->acc_lp[i] = al;
            da2 += sq_small((int64_t)a20[i] - al, 10, P2_24_I64, &huge);
        }
    }
    if (acc_ok && !huge && dg2 < (uint32_t)s->rest_gyr_sq && da2 < (uint32_t)s->rest_acc_sq &&
        dr2 < (uint32_t)s->rest_rate_sq) {
        if (s->rest_us < s->rest_min_us) {
            s->rest_us += k->dt_us;
        }
    } else {
        s->rest_us = 0u;
    }
    if (s->rest_us < s->rest_min_us) {
        return 0u;
    }
    int64_t b2 = 0;
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = follow(s->bias[i], k->k1[1], s->gyr_lp[i]);
        b2 += mulq(s->bias[i], s->bias[i], 30);
    }
    if (b2 > mulq(s->bias_max, s->bias_max, 30)) {
        int32_t u[3] = {s->bias[0], s->bias[1], s->bias[2]};
        if (unitize(u, 3)) {
            for (int i = 0; i < 3; ++i) {
                s->bias[i] = mulq(u[i], s->bias_max, 30);
            }
        }
    }
    return IMUQ_ROBUST_FLAG_AT_REST | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* q_g <- q_g (x) exp((0, w dt / 2)); w in Q6.25. Series to p^6 for a half-angle <= 0.5 rad
 * (truncation < 1e-7; at 286 Hz and 2000 deg/s the half-angle is 0.06 rad: < 1e-14); larger
 * steps are halved first and the increment squared back. */
static void strapdown(imuq_robust_q30_t *s, const int32_t w25[3], imuq_dt_q32_t dt)
{
    int64_t h64[3];
    int32_t h[3];
    unsigned halvings = 0u;
    for (int i = 0; i < 3; ++i) {
        h64[i] = rsh64(mul64su(w25[i], dt), 28); /* Q57 -> Q30 of w dt / 2 */
    }
    /* up to 32 rad per step: halve until every component is below 0.5 rad */
    while ((iabs64(h64[0]) | iabs64(h64[1]) | iabs64(h64[2])) >= P2_29_I64 &&
           halvings < 16u) {
        for (int i = 0; i < 3; ++i) {
            h64[i] = rsh64(h64[i], 1);
        }
        ++halvings;
    }
    for (int i = 0; i < 3; ++i) {
        h[i] = (int32_t)h64[i];
    }
    int32_t p2;
    for (;;) {
        p2 = sat32((int64_t)mulq(h[0], h[0], 30) + mulq(h[1], h[1], 30) + mulq(h[2], h[2], 30));
        if (p2 <= (ONE_Q30 / 4) || halvings >= 16u) {
            break;
        }
        for (int i = 0; i < 3; ++i) {
            h[i] = (int32_t)rsh64(h[i], 1);
        }
        ++halvings;
    }
    const int32_t p4 = mulq(p2, p2, 30);
    const int32_t p6 = mulq(p4, p2, 30);
    /* divisions by constants as multiplications by round(2^31 / n) */
    const int64_t cs = (int64_t)ONE_Q30 - asr32(p2, 1) + mulq(p4, 89478485, 31) -
                       mulq(p6, 2982616, 31);
    const int32_t sc = sat32((int64_t)ONE_Q30 - mulq(p2, 357913941, 31) + mulq(p4, 17895697, 31) -
                             mulq(p6, 426088, 31));
    int32_t dq[4] = {sat32(cs), mulq(sc, h[0], 30), mulq(sc, h[1], 30),
                     mulq(sc, h[2], 30)};
    for (unsigned i = 0u; i < halvings; ++i) {
        qmul(dq, dq, dq);
    }
    qmul(s->qg, dq, s->qg);
    qnormalize(s->qg);
}

/* Jerk gate: a jump between consecutive samples (Q10.5 m/s^2 copies) starts the hold. */
static void jerk_gate(imuq_robust_q30_t *s, imuq_vec3_q16_t acc)
{
    const int32_t a5[3] = {rsh32(acc.x, 11), rsh32(acc.y, 11), rsh32(acc.z, 11)};
    uint32_t j2 = 0u; /* unsigned: a sum of squares */
    bool jerk_big = false;
    for (int i = 0; i < 3; ++i) {
        const int32_t c = a5[i] > INT16_MAX ? INT16_MAX : (a5[i] < INT16_MIN ? INT16_MIN : a5[i]);
        const int32_t d = c - s->acc_prev[i];
        if (d > 32767 || d < -32767) {
            jerk_big = true; /* > 1024 m/s^2 between samples */
        } else {
            j2 += ((uint32_t)d * (uint32_t)d) >> 2; /* Q10 / 4: sum of three < 2^31 */
        }
        s->acc_prev[i] = (int16_t)c;
    }
    if (s->acc_n > 0u && (jerk_big || j2 > ((uint32_t)s->jerk_sq >> 2))) { /* jerk_sq >= 0 */
        s->gate_us = s->jerk_hold_us;
    }
}

/* Tilt: rotate q_a so that R(q_a) y points up. */
static void tilt_step(imuq_robust_q30_t *s)
{
    const int32_t y20[3] = {rsh32(s->lp_y[0], 20), rsh32(s->lp_y[1], 20), rsh32(s->lp_y[2], 20)};
    int32_t v[3];
    qrotate(s->qa, y20, v);
    int32_t corr[4] = {ONE_Q30, 0, 0, 0};
    bool have = false;
    /* Every step the correction is tiny (v within ~14 deg of up: vz^2 > 16 (vx^2 + vy^2)).
     * Then the shortest arc (|v| + vz, vy, -vx, 0) is (1, vy / 2vz, -vx / 2vz, 0) to second
     * order in the angle (|v| = vz (1 + O(theta^2))), and 1/vz to 2^-14 is plenty: one 32-bit
     * division instead of a square root. Larger corrections take the exact path. */
    if (v[2] > P2_14) {
        const int32_t h15 = asr32(v[2], 15);
        const int32_t xs = asr32(v[0], 15);
        const int32_t ys = asr32(v[1], 15);
        if (h15 <= 32767 && xs * xs + ys * ys < (h15 * h15) / 16) {
            const int32_t vz8 = asr32(v[2], 8) > 0 ? asr32(v[2], 8) : 1;
            const uint32_t ru = 0x40000000u / (uint32_t)vz8; /* 2^30 / vz8 */
            const int32_t r = (int32_t)ru; /* 2^38 / vz, Q(38 - f) */
            /* vy / (2 vz) in Q30: (vy r / 2^8) / 2 */
            corr[1] = mulq(v[1], r, 9);
            corr[2] = -mulq(v[0], r, 9);
            have = true;
        }
    }
    if (!have) {
        uint64_t n2 = 0u;
        for (int i = 0; i < 3; ++i) {
            n2 += umul64(uabs32(v[i]), uabs32(v[i]));
        }
        if (n2 > ACC_MIN_SQ_Q40 && unitize(v, 3)) {
            if (v[2] > VZ_FLIP_Q30) {
                /* (1 + vz, vy, -vx, 0) / 2, normalised */
                corr[0] = (int32_t)(((int64_t)ONE_Q30 + v[2]) / 2);
                corr[1] = v[1] / 2;
                corr[2] = -(v[0] / 2);
                qnormalize(corr);
            } else {
                corr[0] = 0;
                corr[1] = ONE_Q30;
            }
            have = true;
        }
    }
    if (have) {
        if (corr[0] > (ONE_Q30 / 2) && corr[1] < P2_26 && corr[1] > -P2_26 && corr[2] < P2_26 &&
            corr[2] > -P2_26) {
            qcorrect(corr, s->qa, s->qa); /* every step: a small correction */
        } else {
            qmul(corr, s->qa, s->qa); /* start-up or upside down */
        }
        qnormalize(s->qa);
    }
}

static uint32_t acc_step(imuq_robust_q30_t *s, const gains_t *k, const int32_t a20[3],
                         imuq_vec3_q16_t acc)
{
    uint32_t fl = 0u;
    int32_t ai[3];
    qrotate(s->qg, a20, ai);
    jerk_gate(s, acc);
    if (s->gate_us > 0u) {
        s->gate_us = s->gate_us > k->dt_us ? s->gate_us - k->dt_us : 0u;
        fl |= IMUQ_ROBUST_FLAG_ACC_GATED;
    } else if (s->t_us < s->init_us || s->acc_n == 0u) {
        if (s->acc_n < UINT16_MAX) {
            s->acc_n++;
        }
        for (int i = 0; i < 3; ++i) {
            const int64_t x40 = (int64_t)ai[i] * P2_20_I64;
            s->lp_y[i] += (x40 - s->lp_y[i]) / (int64_t)s->acc_n;
            s->lp_p[i] = 0;
            s->lp_u[i] = ai[i];
        }
    } else {
        /* the increment form of robust_f32.c, in Q40 with exact int64 accumulation */
        const unsigned ke_shift = k->ke_sh + 22u - 40u;
        for (int i = 0; i < 3; ++i) {
            const int64_t y = s->lp_y[i];
            const int64_t e0 = (int64_t)s->lp_u[i] * P2_20_I64 - y;
            const int64_t e1 = (int64_t)ai[i] * P2_20_I64 - y;
            const int32_t sum22 = rsh32(e0 + e1, 18);
            const int32_t p36 = rsh32(s->lp_p[i], 4);
            const int64_t dp = (int64_t)mulq(k->ke_m, sum22, ke_shift) - mulq(k->kp, p36, 26);
            s->lp_y[i] = y + 2 * s->lp_p[i] + dp;
            s->lp_p[i] += dp;
            s->lp_u[i] = ai[i];
        }
    }
    tilt_step(s);
    return fl;
}

static uint32_t mag_step(imuq_robust_q30_t *s, const gains_t *k, imuq_vec3_q16_t mag,
                         const int32_t w25[3])
{
    int32_t m[3] = {mag.x, mag.y, mag.z};
    if (s->latency_q16 != 0) {
        const int32_t c[3] = {rsh32(mul64(mag.y, w25[2]) - mul64(mag.z, w25[1]), 25),
                              rsh32(mul64(mag.z, w25[0]) - mul64(mag.x, w25[2]), 25),
                              rsh32(mul64(mag.x, w25[1]) - mul64(mag.y, w25[0]), 25)};
        for (int i = 0; i < 3; ++i) {
            m[i] = sat32((int64_t)m[i] + rsh64(mul64(s->latency_q16, c[i]), 16));
        }
    }
    int32_t q6[4];
    int32_t me[3];
    qmul_coarse(s->qa, s->qg, q6);
    qrotate(q6, m, me);
    int32_t hn;
    int32_t norm;
    const int32_t heading = cordic_atan2(me[0], me[1], &hn);
    const int32_t dip = cordic_atan2(me[2], hn, &norm);
    if (norm == 0 || mul64(hn, ONE_Q30) <= mul64(norm, MAG_SIN_MIN_Q30)) {
        return IMUQ_ROBUST_FLAG_IMU_ONLY;
    }
    const int32_t err = wrap_q29((int64_t)heading - s->delta);
    uint32_t fl = 0u;
    /* growing memory, gain 2 / (n + 1) while faster than the time constants (see
     * robust_f32.c): Q30, n + 1 >= 2 so the quotient fits */
    if (s->mag_n < UINT16_MAX) {
        s->mag_n++;
    }
    const uint32_t knu = (s->mag_n < UINT16_MAX) ? 0x80000000u / ((uint32_t)s->mag_n + 1u) : 0u;
    const int32_t kn = (int32_t)knu; /* <= 2^30: n + 1 >= 2 */
    const int32_t k_ref = kn > k->k1[2] ? kn : k->k1[2];
    const int32_t k_head = kn > k->k1[3] ? kn : k->k1[3];
    if (s->mag_n == 1u || s->t_us < s->init_us) {
        s->mag_norm = follow(s->mag_norm, k_ref, norm);
        s->mag_dip = follow(s->mag_dip, k_ref, dip);
        s->cand_norm = s->mag_norm;
        s->cand_dip = s->mag_dip;
        s->delta = wrap_q29((int64_t)s->delta + mulq(k_head, err, 30));
        return 0u;
    }
    /* weights 1 - dn^2, 1 - dd^2 (Q30), dn = (norm - ref) / (rel ref), dd = (dip - ref) / th */
    const int32_t den = mulq(s->norm_rel, s->mag_norm, 30); /* Q16 */
    const int32_t num = sat32((int64_t)norm - s->mag_norm);
    const int64_t dd = rsh64(mul64(sat32((int64_t)dip - s->mag_dip), s->inv_dip_q16), 15); /* Q30 */
    int32_t wt = 0;
    if (den > 0 && iabs64(num) < den && iabs64(dd) < ONE_Q30) {
        /* |num| < den: the quotient is below 1. One 32-bit division to Q15 (both scaled so
         * that den < 2^16; relative precision 2^-15, ample for a soft weight), then Q30. */
        int32_t nn = num;
        int32_t dd16 = den;
        while (dd16 >= P2_16) {
            dd16 = asr32(dd16, 1);
            nn = asr32(nn, 1);
        }
        const int32_t dn = nn * 32768 / dd16 * 32768;
        const int32_t wn = ONE_Q30 - mulq(dn, dn, 30);
        const int32_t wd = ONE_Q30 - mulq((int32_t)dd, (int32_t)dd, 30);
        wt = mulq(wn, wd, 30);
    }
    if (wt > 0) {
        const int32_t kr = mulq(k_ref, wt, 30);
        s->mag_norm = follow(s->mag_norm, kr, norm);
        s->mag_dip = follow(s->mag_dip, kr, dip);
        s->cand_norm = norm;
        s->cand_dip = dip;
        s->reject_us = 0u;
    } else {
        fl |= IMUQ_ROBUST_FLAG_MAG_REJECTED;
        const int32_t cden = mulq(s->norm_rel, s->cand_norm, 30);
        const int64_t cnum = (int64_t)norm - s->cand_norm;
        const int64_t cdd = mul64(sat32((int64_t)dip - s->cand_dip), s->inv_dip_q16); /* Q45 */
        if (iabs64(cnum) < cden && iabs64(cdd) < P2_45_I64) {
            s->cand_norm = follow(s->cand_norm, k_ref, norm);
            s->cand_dip = follow(s->cand_dip, k_ref, dip);
            s->reject_us += k->dt_us;
            if (s->reject_us >= s->new_field_us) {
                s->mag_norm = s->cand_norm;
                s->mag_dip = s->cand_dip;
                s->reject_us = 0u;
                fl |= IMUQ_ROBUST_FLAG_MAG_NEW_FIELD;
            }
        } else {
            s->cand_norm = norm;
            s->cand_dip = dip;
            s->reject_us = 0u;
        }
    }
    const int32_t kh = mulq(k_head, wt, 30);
    s->delta = wrap_q29((int64_t)s->delta + mulq(kh, err, 30));
    return fl;
}

static imuq_status_t update(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr, imuq_vec3_q16_t acc,
                            const imuq_vec3_q16_t *mag, imuq_dt_q32_t dt)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    const uint32_t keep = self->flags & IMUQ_ROBUST_FLAG_INITIALISED;
    if (dt == 0u || dt > self->dt_max_q32) {
        if (self->rejected < UINT32_MAX) {
            self->rejected++;
        }
        self->flags = keep | IMUQ_ROBUST_FLAG_REJECTED;
        return IMUQ_ERR_RANGE;
    }
    gains_t k;
    make_gains(self, dt, &k);
    const int32_t g30[3] = {shl_sat(gyr.x, 5), shl_sat(gyr.y, 5), shl_sat(gyr.z, 5)};
    const int32_t a20[3] = {shl_sat(acc.x, 4), shl_sat(acc.y, 4), shl_sat(acc.z, 4)};
    uint64_t an2 = 0u;
    for (int i = 0; i < 3; ++i) {
        an2 += umul64(uabs32(a20[i]), uabs32(a20[i]));
    }
    const bool acc_ok = an2 > ACC_MIN_SQ_Q40;
    uint32_t fl = keep;
    if (self->t_us == 0u) {
        for (int i = 0; i < 3; ++i) {
            self->gyr_lp[i] = g30[i];
            self->acc_lp[i] = a20[i];
        }
    }
    fl |= rest_step(self, &k, g30, a20, acc_ok);
    const int32_t w25[3] = {sat32((int64_t)gyr.x - rsh64(self->bias[0], 5)),
                            sat32((int64_t)gyr.y - rsh64(self->bias[1], 5)),
                            sat32((int64_t)gyr.z - rsh64(self->bias[2], 5))};
    strapdown(self, w25, dt);
    if (acc_ok) {
        fl |= acc_step(self, &k, a20, acc);
        fl |= IMUQ_ROBUST_FLAG_INITIALISED;
    } else {
        fl |= IMUQ_ROBUST_FLAG_GYRO_ONLY;
    }
    if (mag != NULL) {
        if (self->acc_n > 0u) {
            fl |= mag_step(self, &k, *mag, w25);
        } else {
            fl |= IMUQ_ROBUST_FLAG_IMU_ONLY;
        }
    }
    if (self->t_us < self->init_us) {
        self->t_us += k.dt_us;
    }
    if (self->t_us == 0u) {
        self->t_us = 1u; /* init 0 or dt below 0.5 us: still mark the first sample as done */
    }
    self->flags = fl;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_update_imu_q30(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr,
                                         imuq_vec3_q16_t acc, imuq_dt_q32_t dt)
{
    return update(self, gyr, acc, NULL, dt);
}

imuq_status_t imuq_robust_update_marg_q30(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr,
                                          imuq_vec3_q16_t acc, imuq_vec3_q16_t mag,
                                          imuq_dt_q32_t dt)
{
    return update(self, gyr, acc, &mag, dt);
}

imuq_quat_q30_t imuq_robust_get_quat_q30(const imuq_robust_q30_t *self)
{
    imuq_quat_q30_t out = {ONE_Q30, 0, 0, 0};
    if (self == NULL || self->ready != 1u) {
        return out;
    }
    int32_t qz[4] = {0, 0, 0, 0};
    int32_t t[4];
    int32_t q[4];
    imuq_sincos_q30(imuq_asr_i32(self->delta, 1), &qz[3], &qz[0]);
    qmul(self->qa, self->qg, t);
    qmul(qz, t, q);
    if (self->earth == (uint8_t)IMUQ_EARTH_NWU) {
        const int32_t r[4] = {SQRT_HALF_Q30, 0, 0, -SQRT_HALF_Q30};
        qmul(r, q, q);
    } else if (self->earth == (uint8_t)IMUQ_EARTH_NED) {
        const int32_t r[4] = {0, SQRT_HALF_Q30, SQRT_HALF_Q30, 0};
        qmul(r, q, q);
    } else {
        /* ENU: the internal frame */
    }
    qnormalize(q);
    out.w = q[0];
    out.x = q[1];
    out.y = q[2];
    out.z = q[3];
    return out;
}

imuq_vec3_q25_t imuq_robust_get_bias_q30(const imuq_robust_q30_t *self)
{
    imuq_vec3_q25_t b = {0, 0, 0};
    if (self != NULL && self->ready == 1u) {
        b.x = rsh32(self->bias[0], 5);
        b.y = rsh32(self->bias[1], 5);
        b.z = rsh32(self->bias[2], 5);
    }
    return b;
}

uint32_t imuq_robust_get_flags_q30(const imuq_robust_q30_t *self)
{
    return self == NULL ? 0u : self->flags;
}

uint32_t imuq_robust_get_rejected_q30(const imuq_robust_q30_t *self)
{
    return self == NULL ? 0u : self->rejected;
}
