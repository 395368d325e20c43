/* Private helpers of the integer-only fixed-point path (src/math/fixed.c, src/math/quat_q30.c).
 * Everything is static inline and integer-only; no float, no libm, no undefined behaviour:
 * right shifts of negative values go through the complement (C99 6.5.7p5 leaves `>>` of a
 * negative value implementation-defined), left shifts of signed values are multiplications. */
#ifndef IMUQ_FIXED_INTERNAL_H
#define IMUQ_FIXED_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "imuq/fixed.h"

/* Internal entry points shared between the fixed-point sources (not public API). */

/* sin and cos of angle / 2 (angle Q2.29 rad, one extra fraction bit of the CORDIC argument),
 * Q1.30; defined in fixed.c, used by quat_q30.c for half-angle quaternions. */
void imuq_fx_sincos_half_q30(imuq_angle_q29_t angle, imuq_q30_t *s, imuq_q30_t *c);

/* ARMv6-M (Cortex-M0/M0+, and ARMv8-M baseline) has only a 32x32->32 multiply, and gcc turns
 * a 64-bit product into a call to __aeabi_lmul (a full 64x64 product, ~45 instructions with
 * the call). There the 32x32->64 products below are built from four 16x16->32 MULS (~20
 * instructions, inline). AVR (8-bit, a 64-bit product is a call to __muldi3) takes the same
 * path: the filters' products then stay in 32-bit arithmetic, which is what keeps the robust
 * fixed-point filter within the 64 KB an Arduino Mega reaches directly (examples/FixedPoint).
 * Elsewhere (ARMv7-M SMULL/UMULL, RV32M MULH) the plain C product is already one or two
 * instructions. IMUQ_FIXED_TEST_MUL_BY_PARTS forces the by-parts path on any target, so that
 * host builds test it (`make fixed-parts-test`). */
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__) || defined(__AVR__) || \
    defined(IMUQ_FIXED_TEST_MUL_BY_PARTS)
#define FX_MUL_BY_PARTS 1
#else
#define FX_MUL_BY_PARTS 0
#endif

/* Exact 32x32 -> 64 unsigned product: the one multiply rule of the fixed-point code. Inline
 * form, for the filters' hot paths. */
static inline uint64_t fx_umul64_inl(uint32_t a, uint32_t b)
{
#if FX_MUL_BY_PARTS
    const uint32_t al = a & 0xFFFFu;
    const uint32_t ah = a >> 16;
    const uint32_t bl = b & 0xFFFFu;
    const uint32_t bh = b >> 16;
    const uint32_t ll = al * bl;
    const uint32_t lh = al * bh;
    const uint32_t mid = lh + ah * bl;
    uint32_t hh = ah * bh;
    uint32_t lo;
    if (mid < lh) {
        hh += 0x10000u; /* carry out of the middle sum */
    }
    lo = ll + (mid << 16);
    if (lo < ll) {
        hh += 1u;
    }
    hh += mid >> 16;
    return ((uint64_t)hh << 32) | lo;
#else
    return (uint64_t)a * (uint64_t)b;
#endif
}

/* fx_umul64_inl out of line on the by-parts path (one copy per object), so that the 16
 * products of a quaternion product in the core do not each expand to ~25 instructions of code:
 * it costs a call (~6 instructions) and saves ~10 KB of Cortex-M0 text. */
#if FX_MUL_BY_PARTS && defined(__GNUC__)
__attribute__((noinline))
#endif
static uint64_t fx_umul64(uint32_t a, uint32_t b)
{
    return fx_umul64_inl(a, b);
}

/* |x| as uint32 (|INT32_MIN| = 2^31 is representable). */
static inline uint32_t fx_uabs32(int32_t x)
{
    return x < 0 ? 0u - (uint32_t)x : (uint32_t)x;
}

/* Exact 32x32 -> 64 signed product (|a| |b| <= 2^62 fits int64, so the sign is applied
 * without any conversion issue); _inl: with the inline multiply. */
static inline int64_t fx_mul64(int32_t a, int32_t b)
{
#if FX_MUL_BY_PARTS
    const int64_t m = (int64_t)fx_umul64(fx_uabs32(a), fx_uabs32(b));
    return ((a < 0) != (b < 0)) ? -m : m;
#else
    return (int64_t)a * (int64_t)b;
#endif
}

static inline int64_t fx_mul64_inl(int32_t a, int32_t b)
{
#if FX_MUL_BY_PARTS
    const int64_t m = (int64_t)fx_umul64_inl(fx_uabs32(a), fx_uabs32(b));
    return ((a < 0) != (b < 0)) ? -m : m;
#else
    return (int64_t)a * (int64_t)b;
#endif
}

/* Exact signed x unsigned 32x32 product (|a| b < 2^63). */
static inline int64_t fx_mul64_su(int32_t a, uint32_t b)
{
    const int64_t m = (int64_t)fx_umul64(fx_uabs32(a), b);
    return a < 0 ? -m : m;
}

static inline int64_t fx_mul64_su_inl(int32_t a, uint32_t b)
{
    const int64_t m = (int64_t)fx_umul64_inl(fx_uabs32(a), b);
    return a < 0 ? -m : m;
}

/* floor(x / 2^n), 0 <= n <= 63, defined for every x. `>>` is applied to non-negative values
 * only (C99 6.5.7p5) and gcc/clang compile the pair to one arithmetic shift. MISRA 10.1
 * (shift and ~ of a signed operand) is a documented deviation here and in fx_asr32: the
 * fixed-point idiom, checked by the tests for INT32_MIN / INT64_MIN. */
static inline int64_t fx_asr64(int64_t x, unsigned n)
{
    return x >= 0 ? (x >> n) : ~((~x) >> n);
}

/* floor(x / 2^n), 0 <= n <= 31. */
static inline int32_t fx_asr32(int32_t x, unsigned n)
{
    return x >= 0 ? (x >> n) : ~((~x) >> n);
}

/* round(x / 2^n) to nearest, ties up, 1 <= n <= 63; never overflows. (The rounding bit is
 * named before its cast: MISRA 10.8 forbids casting a composite expression.) */
static inline int64_t fx_rshr64(int64_t x, unsigned n)
{
    const unsigned s = n - 1u;
    const uint64_t half_bit = ((uint64_t)x >> s) & 1u;
    return fx_asr64(x, n) + (int64_t)half_bit;
}

/* round(x / 2^n), 1 <= n <= 31, for int32 x. */
static inline int32_t fx_rshr32(int32_t x, unsigned n)
{
    const unsigned s = n - 1u;
    const uint32_t half_bit = ((uint32_t)x >> s) & 1u;
    return fx_asr32(x, n) + (int32_t)half_bit;
}

/* round(x / 2^n) to nearest, ties up, for x <= INT32_MAX - 2^(n-1) and 1 <= n <= 31: the
 * same result as fx_rshr32 in one addition and one shift (hot paths with bounded operands). */
static inline int32_t fx_rshr32_lim(int32_t x, unsigned n)
{
    const unsigned s = n - 1u;
    const uint32_t half = (uint32_t)1u << s;
    return fx_asr32(x + (int32_t)half, n);
}

/* round(a b / 2^n), 1 <= n <= 31, for |a b| < 2^31 - 2^(n-1) (small fixed-point factors whose
 * product fits int32). */
static inline int32_t fx_mul_rshr32(int32_t a, int32_t b, unsigned n)
{
    return fx_rshr32_lim(a * b, n);
}

/* round(a b / 2^30) within 2 LSB, in 32-bit arithmetic, for |a| < 1.75 2^30 (a Q1.30
 * component) and |b| <= 2^28 (a small Q1.30 increment). a = ah 2^15 + al, b = bh 2^15 + bl
 * (al, bl in [0, 2^15)): |ah bh| < 2^29, |ah bl| < 1.75 2^30, al bh < 2^28; al bl / 2^30 < 1
 * is dropped. */
static inline int32_t fx_mulq30_small(int32_t a, int32_t b)
{
    const int32_t ah = fx_asr32(a, 15);
    const int32_t bh = fx_asr32(b, 15);
    const uint32_t alu = (uint32_t)a & 0x7FFFu;
    const uint32_t blu = (uint32_t)b & 0x7FFFu;
    const int32_t al = (int32_t)alu;
    const int32_t bl = (int32_t)blu;
    return ah * bh + fx_asr32(ah * bl + 0x4000, 15) + fx_asr32(al * bh + 0x4000, 15);
}

/* round(x / 2^n) to nearest, ties up, for |x| <= 2^62 and 1 <= n <= 62: the same result as
 * fx_rshr64 in one 64-bit addition and one shift (the filters' hot paths, whose operands are
 * bounded by construction). */
static inline int64_t fx_rshr64_lim(int64_t x, unsigned n)
{
    const unsigned s = n - 1u;
    const uint64_t half = (uint64_t)1u << s;
    return fx_asr64(x + (int64_t)half, n);
}

static inline int32_t fx_sat32(int64_t x)
{
    return x > INT32_MAX ? INT32_MAX : (x < INT32_MIN ? INT32_MIN : (int32_t)x);
}

/* a + b and a - b saturated to int32, in 32-bit arithmetic (the same results as fx_sat32 of
 * the 64-bit sum, without 64-bit compares: much smaller code on the M0). */
static inline int32_t fx_add_sat32(int32_t a, int32_t b)
{
    if (b > 0 && a > INT32_MAX - b) {
        return INT32_MAX;
    }
    if (b < 0 && a < INT32_MIN - b) {
        return INT32_MIN;
    }
    return a + b;
}

static inline int32_t fx_sub_sat32(int32_t a, int32_t b)
{
    if (b < 0 && a > INT32_MAX + b) {
        return INT32_MAX;
    }
    if (b > 0 && a < INT32_MIN + b) {
        return INT32_MIN;
    }
    return a - b;
}

/* x * 2^n for |x * 2^n| < 2^63 and n <= 62 (signed left shift without UB; the power of two
 * is formed unsigned, MISRA 10.1). */
static inline int64_t fx_shl64(int64_t x, unsigned n)
{
    const uint64_t p = (uint64_t)1 << n;
    const int64_t sp = (int64_t)p;
    return x * sp;
}

/* round(x / 2^n) saturated to int32, |x| <= 2^62, 1 <= n <= 62. */
static inline int32_t fx_rshr_sat32(int64_t x, unsigned n)
{
    return fx_sat32(fx_rshr64_lim(x, n));
}

/* fx_mulq's exact form, out of line (and cold) on the by-parts path so that its rare use near
 * saturation leaves the hot path alone. */
#if FX_MUL_BY_PARTS
#if defined(__GNUC__)
__attribute__((noinline, cold, unused))
#endif
static int32_t fx_mulq_exact(int32_t a, int32_t b, unsigned n)
{
    return fx_rshr_sat32(fx_mul64_inl(a, b), n);
}
#endif

/* round(a * b / 2^n), saturated to int32: the filters' product of two fixed-point numbers.
 * Exact where the core has a 32 x 32 -> 64 multiply. On the by-parts path it is built from
 * four 16 x 16 -> 32 MULS in 32-bit arithmetic, |error| <= 1 LSB, for 18 <= n <= 31 (other n
 * take the exact path). */
static inline int32_t fx_mulq(int32_t a, int32_t b, unsigned n)
{
#if FX_MUL_BY_PARTS
    if (n >= 18u && n <= 31u) {
        const int32_t ah = fx_asr32(a, 16);
        const int32_t bh = fx_asr32(b, 16);
        const uint32_t alu = (uint32_t)a & 0xFFFFu;
        const uint32_t blu = (uint32_t)b & 0xFFFFu;
        const int32_t al = (int32_t)alu;
        const int32_t bl = (int32_t)blu;
        /* a b = ah bh 2^32 + (ah bl + al bh) 2^16 + al bl. The middle terms in units of 2^17:
         * each half is below 2^30 and (al bl) / 2^17 below 2^15, so the sum fits int32. */
        const int32_t mid = fx_asr32(ah * bl, 1) + fx_asr32(al * bh, 1) +
                            (int32_t)(((uint32_t)al * (uint32_t)bl) >> 17);
        const unsigned k = n - 17u;
        const uint32_t rbit = ((uint32_t)mid >> (k - 1u)) & 1u; /* rounding bit */
        const int32_t lo = fx_asr32(mid, k) + (int32_t)rbit;
        const int32_t hh = ah * bh; /* |hh| <= 2^30 */
        const uint32_t limu = 0x3FFFFFFFu >> (31u - n); /* hh 2^(32-n) within int32 */
        const int32_t lim = (int32_t)limu;
        if (hh > lim || hh < -lim) {
            /* hh 2^(32-n) alone leaves int32, but lo (up to 2^(48-n)) may bring the sum
             * back: near saturation, the exact product (rare; test_fixed_util) */
            return fx_mulq_exact(a, b, n);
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
    return fx_rshr_sat32(fx_mul64_inl(a, b), n);
}

/* Number of leading zero bits of a non-zero uint32 / uint64 (portable, no builtins). */
static inline unsigned fx_clz32(uint32_t x)
{
    unsigned n = 0u;
    if ((x & 0xFFFF0000u) == 0u) {
        n += 16u;
        x <<= 16;
    }
    if ((x & 0xFF000000u) == 0u) {
        n += 8u;
        x <<= 8;
    }
    if ((x & 0xF0000000u) == 0u) {
        n += 4u;
        x <<= 4;
    }
    if ((x & 0xC0000000u) == 0u) {
        n += 2u;
        x <<= 2;
    }
    if ((x & 0x80000000u) == 0u) {
        n += 1u;
    }
    return n;
}

static inline unsigned fx_clz64(uint64_t x)
{
    const uint32_t hi = (uint32_t)(x >> 32);
    return hi != 0u ? fx_clz32(hi) : 32u + fx_clz32((uint32_t)x);
}

/* round(x * m / 2^n) with sign-magnitude rounding (ties away from zero), saturated, for any
 * int32 x, uint32 m and 1 <= n <= 63 (|x| m < 2^63). */
static inline int32_t fx_scale_round(int32_t x, uint32_t m, unsigned n)
{
    const uint64_t half = n > 0u ? (uint64_t)1 << ((n - 1u) & 63u) : 0u;
    const uint64_t p = (fx_umul64(fx_uabs32(x), m) + half) >> (n & 63u);
    const int64_t v = p > (uint64_t)INT32_MAX + 1u ? (int64_t)INT32_MAX + 1 : (int64_t)p;
    return fx_sat32(x < 0 ? -v : v);
}

/* (a * b) >> 62 for a, b < 2^62 (128-bit product from 32-bit limbs; result < 2^62). */
static inline uint64_t fx_umul64_shr62(uint64_t a, uint64_t b)
{
    const uint32_t a0 = (uint32_t)a;
    const uint32_t a1 = (uint32_t)(a >> 32);
    const uint32_t b0 = (uint32_t)b;
    const uint32_t b1 = (uint32_t)(b >> 32);
    const uint64_t p00 = fx_umul64(a0, b0);
    const uint64_t p01 = fx_umul64(a0, b1);
    const uint64_t p10 = fx_umul64(a1, b0);
    const uint64_t p11 = fx_umul64(a1, b1);
    const uint64_t mid = (p00 >> 32) + (uint32_t)p01 + (uint32_t)p10;
    const uint64_t lo = (mid << 32) | (uint32_t)p00;
    const uint64_t hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
    return (hi << 2) | (lo >> 62);
}

/* ---- the filters' fixed-point kernels ----------------------------------------------------
 * Cost-engineered for the Cortex-M0 (no long multiply): Q1.30 quaternion products and
 * normalisation built on fx_mulq, measurement rotations with the quaternion rounded to Q1.15
 * (every product two 16 x 16 MULS), a 20-iteration CORDIC that also gives the magnitude, and
 * the small scalar helpers of a fixed-point Kalman gain. Used by robust_q30.c; bounds and
 * errors in the comments, checked by test_fixed_util (also by-parts). */
#define FX_ONE_Q30 ((int32_t)0x40000000)
#define FX_TWO_PI_Q29 ((int64_t)3373259426) /* round(2 pi 2^29) */
#define FX_P2_15 32768
#define FX_P2_27 134217728
#define FX_P2_20_I64 ((int64_t)1048576)

static inline int32_t fx_shl_sat32(int32_t x, unsigned n)
{
    const uint32_t p = (uint32_t)1u << n; /* n <= 5 */
    return fx_sat32(fx_mul64_inl(x, (int32_t)p));
}

static inline int64_t fx_iabs64(int64_t x)
{
    return x < 0 ? -x : x;
}

/* Q1.30 Hamilton product, each component one rounding of an exact int64 sum. */
static inline void fx_q30_mul(const int32_t a[4], const int32_t b[4], int32_t out[4])
{
    const int32_t a0 = a[0];
    const int32_t a1 = a[1];
    const int32_t a2 = a[2];
    const int32_t a3 = a[3];
    const int32_t b0 = b[0];
    const int32_t b1 = b[1];
    const int32_t b2 = b[2];
    const int32_t b3 = b[3];
    out[0] = fx_sat32((int64_t)fx_mulq(a0, b0, 30) - fx_mulq(a1, b1, 30) - fx_mulq(a2, b2, 30) - fx_mulq(a3, b3, 30));
    out[1] = fx_sat32((int64_t)fx_mulq(a0, b1, 30) + fx_mulq(a1, b0, 30) + fx_mulq(a2, b3, 30) - fx_mulq(a3, b2, 30));
    out[2] = fx_sat32((int64_t)fx_mulq(a0, b2, 30) - fx_mulq(a1, b3, 30) + fx_mulq(a2, b0, 30) + fx_mulq(a3, b1, 30));
    out[3] = fx_sat32((int64_t)fx_mulq(a0, b3, 30) + fx_mulq(a1, b2, 30) - fx_mulq(a2, b1, 30) + fx_mulq(a3, b0, 30));
}

/* v / |v| in Q1.30 for an int32 vector of any format (n components); false if zero. */
static inline bool fx_unitize_q30(int32_t *v, int n)
{
    uint64_t n2 = 0u;
    int e;
    for (int i = 0; i < n; ++i) {
        n2 += fx_umul64_inl(fx_uabs32(v[i]), fx_uabs32(v[i]));
    }
    if (n2 == 0u) {
        return false;
    }
    const uint32_t m = imuq_rsqrt_u64(n2, &e); /* 1/sqrt(n2) = m 2^-30 2^-e, m <= 2^31 */
    for (int i = 0; i < n; ++i) {
        const int64_t p = (int64_t)fx_umul64_inl(fx_uabs32(v[i]), m);
        const int32_t r = fx_rshr_sat32(p, (unsigned)e);
        v[i] = v[i] < 0 ? -r : r;
    }
    return true;
}

/* Normalises a Q1.30 quaternion. Nearly unit (| |q|^2 - 1 | < 2^-10, every step of the filter)
 * by one Newton step, 1/sqrt(1 + d) ~ 1 - d/2 (residual 3d^2/8, removed by the next step);
 * otherwise exactly; zero becomes the identity. */
static inline void fx_q30_normalize(int32_t q[4])
{
    const int64_t n2 = (int64_t)fx_mulq(q[0], q[0], 30) + fx_mulq(q[1], q[1], 30) +
                       fx_mulq(q[2], q[2], 30) + fx_mulq(q[3], q[3], 30);
    const int64_t d = n2 - FX_ONE_Q30;
    if (fx_iabs64(d) < FX_P2_20_I64) {
        const int32_t f = (int32_t)(FX_ONE_Q30 - fx_asr64(d, 1));
        for (int i = 0; i < 4; ++i) {
            q[i] = fx_mulq(q[i], f, 30);
        }
    } else if (!fx_unitize_q30(q, 4)) {
        q[0] = FX_ONE_Q30;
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
static inline int32_t fx_mul15(int32_t q15, int32_t v)
{
    const int32_t lim = FX_P2_15;
    const int32_t q = q15 > lim ? lim : (q15 < -lim ? -lim : q15);
    const int32_t vh = fx_asr32(v, 16); /* |vh| < 2^14 */
    const uint32_t vlu = (uint32_t)v & 0xFFFFu;
    const int32_t vl = (int32_t)vlu;
    return q * vh * 2 + fx_asr32(q * vl + 16384, 15);
}

static inline int32_t fx_clamp27(int32_t v)
{
    const int32_t lim = FX_P2_27;
    return v > lim ? lim : (v < -lim ? -lim : v);
}

/* out = R(q) v for unit Q1.30 q, for measurement vectors v in any format with components
 * clamped to +-2^27 (acc Q11.20: +-128 m/s^2; mag Q15.16: +-2048). q is rounded to Q1.15, so
 * the rotation is exact to 2^-15 (3e-5 rad, averaged by the filter's low-passes) and every
 * product is two 16 x 16 multiplies in 32-bit arithmetic (a Cortex-M0 has no long multiply):
 * |t_i| <= 2 sqrt(3) 2^27 < 2^30 and every sum below stays under 2^27 + 3 2^29 < 2^31. */
static inline void fx_q30_rotate15(const int32_t q[4], const int32_t v[3], int32_t out[3])
{
    const int32_t w = fx_rshr_sat32(q[0], 15);
    const int32_t x = fx_rshr_sat32(q[1], 15);
    const int32_t y = fx_rshr_sat32(q[2], 15);
    const int32_t z = fx_rshr_sat32(q[3], 15);
    const int32_t vx = fx_clamp27(v[0]);
    const int32_t vy = fx_clamp27(v[1]);
    const int32_t vz = fx_clamp27(v[2]);
    /* t = 2 (u x v), then v + w t + u x t */
    const int32_t tx = 2 * (fx_mul15(y, vz) - fx_mul15(z, vy));
    const int32_t ty = 2 * (fx_mul15(z, vx) - fx_mul15(x, vz));
    const int32_t tz = 2 * (fx_mul15(x, vy) - fx_mul15(y, vx));
    out[0] = vx + fx_mul15(w, tx) + fx_mul15(y, tz) - fx_mul15(z, ty);
    out[1] = vy + fx_mul15(w, ty) + fx_mul15(z, tx) - fx_mul15(x, tz);
    out[2] = vz + fx_mul15(w, tz) + fx_mul15(x, ty) - fx_mul15(y, tx);
}

/* a (x) b to Q1.15 precision, result in Q1.30: for q6 = q_a (x) q_g, which only rotates the
 * magnetometer (qrotate rounds it to Q1.15 anyway). Sixteen 16 x 16 MULS. */
static inline void fx_q30_mul_coarse(const int32_t a[4], const int32_t b[4], int32_t out[4])
{
    const int32_t a0 = fx_rshr_sat32(a[0], 15);
    const int32_t a1 = fx_rshr_sat32(a[1], 15);
    const int32_t a2 = fx_rshr_sat32(a[2], 15);
    const int32_t a3 = fx_rshr_sat32(a[3], 15);
    const int32_t b0 = fx_rshr_sat32(b[0], 15);
    const int32_t b1 = fx_rshr_sat32(b[1], 15);
    const int32_t b2 = fx_rshr_sat32(b[2], 15);
    const int32_t b3 = fx_rshr_sat32(b[3], 15);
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
    out[0] = fx_sat32((int64_t)p00 - (int64_t)p11 - (int64_t)p22 - (int64_t)p33);
    out[1] = fx_sat32((int64_t)p01 + (int64_t)p10 + (int64_t)p23 - (int64_t)p32);
    out[2] = fx_sat32((int64_t)p02 - (int64_t)p13 + (int64_t)p20 + (int64_t)p31);
    out[3] = fx_sat32((int64_t)p03 + (int64_t)p12 - (int64_t)p21 + (int64_t)p30);
}

/* corr (x) a for a tilt correction corr = (1 + d0, c1, c2, 0) (unit, Q1.30) as
 * a + (d0, c1, c2, 0)-terms: each product has a small factor, so a in Q1.15 suffices (relative
 * error 2^-15 of the correction itself). */
static inline void fx_q30_correct(const int32_t corr[4], const int32_t a[4], int32_t out[4])
{
    const int32_t d0 = corr[0] - FX_ONE_Q30;
    const int32_t c1 = corr[1];
    const int32_t c2 = corr[2];
    const int32_t a0 = fx_rshr_sat32(a[0], 15);
    const int32_t a1 = fx_rshr_sat32(a[1], 15);
    const int32_t a2 = fx_rshr_sat32(a[2], 15);
    const int32_t a3 = fx_rshr_sat32(a[3], 15);
    const int32_t o0 = fx_sat32((int64_t)a[0] + fx_mul15(a0, d0) - fx_mul15(a1, c1) - fx_mul15(a2, c2));
    const int32_t o1 = fx_sat32((int64_t)a[1] + fx_mul15(a1, d0) + fx_mul15(a0, c1) + fx_mul15(a3, c2));
    const int32_t o2 = fx_sat32((int64_t)a[2] + fx_mul15(a2, d0) - fx_mul15(a3, c1) + fx_mul15(a0, c2));
    const int32_t o3 = fx_sat32((int64_t)a[3] + fx_mul15(a3, d0) + fx_mul15(a2, c1) - fx_mul15(a1, c2));
    out[0] = o0;
    out[1] = o1;
    out[2] = o2;
    out[3] = o3;
}

#define FX_CORDIC20_ITER 20u               /* residual angle < atan(2^-19) = 1.9e-6 rad */
#define FX_CORDIC20_INV_GAIN_Q30 652032874 /* round(2^30 / prod sqrt(1 + 2^-2i)) (to 1e-12 for 20) */

/* atan2(y, x) in Q2.29 rad, (-pi, pi], by CORDIC vectoring (20 iterations: error < 2e-6 rad),
 * and *mag = sqrt(x^2 + y^2) in the unit of x and y (1 LSB + 1e-7 relative; INT32_MAX beyond
 * int32). (0, 0) gives 0. */
static inline int32_t fx_cordic_atan2_mag(int32_t y, int32_t x, int32_t *mag)
{
    static const int32_t k_atan_q29[24] = { /* atan(2^-i) in Q2.29, i = 0..23 */
        421657428, 248918915, 131521918, 66762579, 33510843, 16771758, 8387925, 4194219,
        2097141,   1048575,   524288,    262144,   131072,   65536,    32768,    16384,
        8192,      4096,      2048,      1024,     512,      256,      128,      64};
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
    uint32_t mm = (uint32_t)(X > fx_iabs64(Y) ? X : fx_iabs64(Y));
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
        xi = (int32_t)fx_rshr64_lim(X, (unsigned)sh);
        yi = (int32_t)fx_rshr64_lim(Y, (unsigned)sh);
    } else {
        /* |X|, |Y| < 2^28 here: the scaled values fit int32 */
        const uint64_t upu = (uint64_t)1u << (unsigned)(-sh);
        const int64_t up = (int64_t)upu;
        xi = (int32_t)(X * up);
        yi = (int32_t)(Y * up);
    }
    for (unsigned i = 0u; i < FX_CORDIC20_ITER; ++i) {
        const int32_t dx = fx_asr32(yi, i);
        const int32_t dy = fx_asr32(xi, i);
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
    const int64_t r = fx_mulq(xi, FX_CORDIC20_INV_GAIN_Q30, 30);
    if (sh >= 0) {
        const uint64_t up = (uint64_t)1u << (unsigned)sh;
        *mag = fx_sat32(r * (int64_t)up);
    } else {
        *mag = fx_rshr_sat32(r, (unsigned)(-sh));
    }
    const int64_t a = (int64_t)z + off;
    return a > IMUQ_ANGLE_Q29_PI ? (int32_t)(a - FX_TWO_PI_Q29) : (int32_t)a;
}

static inline int32_t fx_wrap_q29(int64_t a)
{
    if (a > IMUQ_ANGLE_Q29_PI) {
        a -= FX_TWO_PI_Q29;
    } else if (a < -(int64_t)IMUQ_ANGLE_Q29_PI) {
        a += FX_TWO_PI_Q29;
    } else {
        /* within (-pi, pi] */
    }
    return fx_sat32(a);
}


static inline int32_t fx_clamp_abs(int32_t v, int32_t lim)
{
    return v > lim ? lim : (v < -lim ? -lim : v);
}

/* a * b * 2^sh (sh may be negative), saturated at 2^62; a is reduced to 32 bits first
 * (relative precision 2^-31, for the noise densities) */
static inline uint64_t fx_mul_pow2_sat(uint64_t a, uint32_t b, int sh)
{
    int e = sh;
    uint64_t x = a;
    while (x > (uint64_t)UINT32_MAX) {
        x >>= 1;
        ++e;
    }
    uint64_t p = fx_umul64_inl((uint32_t)x, b);
    const uint64_t lim = (uint64_t)1u << 62;
    if (p == 0u) {
        return 0u;
    }
    while (e > 0) {
        if (p >= lim) {
            return lim;
        }
        p <<= 1;
        --e;
    }
    if (e < 0) {
        const unsigned r = (unsigned)(-e);
        p = r >= 64u ? 0u : ((p >> (r - 1u)) + 1u) >> 1;
    }
    return p < lim ? p : lim;
}

/* 1/x ~ m 2^-e for x > 0: x normalised to 16 bits and one 32-bit division (relative
 * precision ~2^-15, ample for a Kalman gain). */
static inline uint32_t fx_recip(uint64_t x, int *e)
{
    int sh = 0;
    uint64_t n = x;
    while (n >= 65536u) {
        n >>= 1;
        ++sh;
    }
    while (n < 32768u) {
        n <<= 1;
        --sh;
    }
    *e = 32 + sh;
    return UINT32_MAX / (uint32_t)n;
}

/* x 2^-n for a signed 64-bit x, n possibly <= 0 (then a saturated left shift), to int32 */
static inline int32_t fx_shift_sat32(int64_t x, int n)
{
    if (n > 62) {
        return 0;
    }
    if (n > 0) {
        return fx_rshr_sat32(x, (unsigned)n);
    }
    int64_t v = x;
    for (int i = 0; i < -n; ++i) {
        if (fx_iabs64(v) > INT32_MAX) {
            break;
        }
        v *= 2;
    }
    return fx_sat32(v);
}

/* out = R(q) v at the full Q1.30 precision of q (the tilt loop: its correction c / dt is a
 * bias measurement, so the 2^-15 rotation of fx_q30_rotate15 would be noise of ~1e-2 rad/s); v in any
 * format with |v| < 2^30, out saturated. */
static inline void fx_q30_rotate_fine(const int32_t q[4], const int32_t v[3], int32_t out[3])
{
    const int32_t tx = fx_sat32(2 * ((int64_t)fx_mulq(q[2], v[2], 30) - fx_mulq(q[3], v[1], 30)));
    const int32_t ty = fx_sat32(2 * ((int64_t)fx_mulq(q[3], v[0], 30) - fx_mulq(q[1], v[2], 30)));
    const int32_t tz = fx_sat32(2 * ((int64_t)fx_mulq(q[1], v[1], 30) - fx_mulq(q[2], v[0], 30)));
    out[0] = fx_sat32((int64_t)v[0] + fx_mulq(q[0], tx, 30) + fx_mulq(q[2], tz, 30) - fx_mulq(q[3], ty, 30));
    out[1] = fx_sat32((int64_t)v[1] + fx_mulq(q[0], ty, 30) + fx_mulq(q[3], tx, 30) - fx_mulq(q[1], tz, 30));
    out[2] = fx_sat32((int64_t)v[2] + fx_mulq(q[0], tz, 30) + fx_mulq(q[1], ty, 30) - fx_mulq(q[2], tx, 30));
}

/* Rows 0 and 1 (r[0..5]) or row 2 (r[0..2]) of R(q), Q1.30, from q to Q1.15. */
static inline void fx_q30_rot_rows(const int32_t q[4], int32_t r[6], bool row2_only)
{
    const int32_t w = fx_clamp_abs(fx_rshr_sat32(q[0], 15), FX_P2_15);
    const int32_t x = fx_clamp_abs(fx_rshr_sat32(q[1], 15), FX_P2_15);
    const int32_t y = fx_clamp_abs(fx_rshr_sat32(q[2], 15), FX_P2_15);
    const int32_t z = fx_clamp_abs(fx_rshr_sat32(q[3], 15), FX_P2_15);
    /* |component| <= 2^15 (rsh32 of a Q1.30 value near unit): each product fits int32 (named
     * before widening), the sums do not */
    const int32_t xx = x * x;
    const int32_t yy = y * y;
    const int32_t xz = x * z;
    const int32_t wy = w * y;
    const int32_t yz = y * z;
    const int32_t wx = w * x;
    if (row2_only) {
        r[0] = fx_sat32(2 * ((int64_t)xz - wy));
        r[1] = fx_sat32(2 * ((int64_t)yz + wx));
        r[2] = fx_sat32(FX_ONE_Q30 - 2 * ((int64_t)xx + yy));
        return;
    }
    const int32_t zz = z * z;
    const int32_t xy = x * y;
    const int32_t wz = w * z;
    r[0] = fx_sat32(FX_ONE_Q30 - 2 * ((int64_t)yy + zz));
    r[1] = fx_sat32(2 * ((int64_t)xy - wz));
    r[2] = fx_sat32(2 * ((int64_t)xz + wy));
    r[3] = fx_sat32(2 * ((int64_t)xy + wz));
    r[4] = fx_sat32(FX_ONE_Q30 - 2 * ((int64_t)xx + zz));
    r[5] = fx_sat32(2 * ((int64_t)yz - wx));
}


/* ---- the Madgwick filter's Q15 direction kernels ------------------------------------------
 * Unit directions to 15 bits in 32-bit arithmetic only (a block shift, a seeded 1/sqrt with
 * three Newton steps): the gradient of the Madgwick filter needs directions, not exact
 * magnitudes. Checked by test_fixed_util. Plain static (FX_UNUSED: no warning where a source
 * does not use them), not inline: the compiler's own inlining choice is what the Madgwick
 * filter's Cortex-M0 counts were measured with. */
#if defined(__GNUC__)
#define FX_UNUSED __attribute__((unused))
#else
#define FX_UNUSED
#endif
/* y ~= 2^31 / sqrt(x) for x in [2^30, 2^32), y in (2^15, 2^16); relative error ~2^-15.
 * Seed: 2^17 / sqrt(i + 1/2) for x in [i 2^28, (i + 1) 2^28); then three Newton steps
 * y <- y (3 - x y^2 / 2^62) / 2 in 32-bit arithmetic (bounds: y < 2^16, t X < 3 2^30). */
static FX_UNUSED uint32_t fx_rsqrt_norm(uint32_t x)
{
    static const uint16_t seed[12] = {61788u, 55889u, 51411u, 47861u, 44957u, 42525u,
                                      40450u, 38651u, 37073u, 35673u, 34421u, 33292u};
    const uint32_t xs = x >> 16; /* [2^14, 2^16) */
    uint32_t y = seed[(x >> 28) - 4u];
    int i;
    for (i = 0; i < 3; ++i) {
        const uint32_t t = (y * y) >> 16;  /* y^2 / 2^16 < 2^16 */
        const uint32_t e = 3u * 0x40000000u - t * xs; /* ~2^31 */
        y = (y * (e >> 16)) >> 15;
        if (y > 65535u) {
            y = 65535u;
        }
    }
    return y;
}

/* Exponent step of fx_block15: the sh for which m / 2^sh lies in [2^14, 2^15), for
 * 1 <= m < 2^31: 17 - clz(m) (m = 2^14 has 17 leading zeros). */
static inline int fx_block15_shift(uint32_t m)
{
    return 17 - (int)fx_clz32(m);
}

/* Block shift: w_i = round(v_i / 2^sh) with a common sh chosen so that max |w_i| lies in
 * [2^14, 2^15) (n <= 6, |v_i| <= 2^30). Keeps the relative precision of the largest
 * component at 15 bits whatever the scale. Returns false (w zeroed) for a zero vector. */
static FX_UNUSED bool fx_block15(const int32_t *v, int32_t *w, int n)
{
    uint32_t m = 0u;
    int i;
    int sh;
    for (i = 0; i < n; ++i) {
        const uint32_t a = (v[i] < 0) ? 0u - (uint32_t)v[i] : (uint32_t)v[i];
        if (a > m) {
            m = a;
        }
        w[i] = 0;
    }
    if (m == 0u) {
        return false;
    }
    sh = fx_block15_shift(m);
    for (i = 0; i < n; ++i) {
        if (sh > 0) {
            w[i] = fx_rshr32_lim(v[i], (unsigned)sh);
            if (w[i] > 0x7FFF) { /* rounding up to 2^15 */
                w[i] = 0x7FFF;
            } else if (w[i] < -0x7FFF) {
                w[i] = -0x7FFF;
            } else {
                /* within 15 bits */
            }
        } else {
            const uint32_t scale = (uint32_t)1u << (unsigned)(-sh);
            w[i] = v[i] * (int32_t)scale; /* |w| < 2^15: no overflow */
        }
    }
    return true;
}

/* Normalises v[0..n-1] (n = 3 or 4, any scale, |v_i| <= 2^30) to a unit vector in Q15
 * (relative error ~2^-15). Returns false (out zeroed) for a zero vector.
 * Cost: a few shifts, n + 9 products. */
static FX_UNUSED bool fx_unit15(const int32_t *v, int32_t *out, int n)
{
    int32_t w[4];
    uint32_t n2 = 0u;
    uint32_t r = 0u;
    int i;
    /* a zero vector leaves w zeroed and r = 0, so the last loop writes the zero output (one
     * loop for both cases: a separate zeroing loop would become a memset call) */
    const bool ok = fx_block15(v, w, n);
    for (i = 0; i < n; ++i) {
        n2 += (uint32_t)w[i] * (uint32_t)w[i];
    }
    /* n2 in [2^28, 4 2^30): scale into [2^30, 2^32) */
    if (!ok) {
        /* r stays 0 */
    } else if (n2 < 0x40000000u) {
        r = fx_rsqrt_norm(n2 << 2) << 1; /* 2^31 / sqrt(n2) */
    } else {
        r = fx_rsqrt_norm(n2);
    }
    /* out = w / sqrt(n2) * 2^15 = w (r / 2) / 2^15; |w (r / 2)| <= 2^30 */
    for (i = 0; i < n; ++i) {
        out[i] = fx_rshr32_lim(w[i] * (int32_t)(r >> 1), 15);
    }
    return ok;
}

/* sqrt(x) for x in [2^14, 2^32) (Q2n in, Qn out), within 2^-14 relative plus the final rounding
 * (the 1/sqrt of fx_rsqrt_norm; test_fixed_util). */
static FX_UNUSED int32_t fx_isqrt_fast(uint32_t x)
{
    unsigned j = 0u;
    uint32_t s;
    while (x < 0x40000000u) {
        x <<= 2;
        j++;
    }
    s = ((x >> 16) * fx_rsqrt_norm(x)) >> 15; /* sqrt(x) in [2^15, 2^16) */
    s = (s + (((uint32_t)1u << j) >> 1)) >> j;
    return (int32_t)s;
}

#endif /* IMUQ_FIXED_INTERNAL_H */
