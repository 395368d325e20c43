/* Private helpers of the integer-only fixed-point path (src/math/fixed.c, src/math/quat_q30.c).
 * Everything is static inline and integer-only; no float, no libm, no undefined behaviour:
 * right shifts of negative values go through the complement (C99 6.5.7p5 leaves `>>` of a
 * negative value implementation-defined), left shifts of signed values are multiplications. */
#ifndef IMUQ_FIXED_INTERNAL_H
#define IMUQ_FIXED_INTERNAL_H

#include <stdint.h>

#include "imuq/fixed.h"

/* Internal entry points shared between the fixed-point sources (not public API). */

/* sin and cos of angle / 2 (angle Q2.29 rad, one extra fraction bit of the CORDIC argument),
 * Q1.30; defined in fixed.c, used by quat_q30.c for half-angle quaternions. */
void imuq_fx_sincos_half_q30(imuq_angle_q29_t angle, imuq_q30_t *s, imuq_q30_t *c);

/* ARMv6-M (Cortex-M0/M0+, and ARMv8-M baseline) has only a 32x32->32 multiply, and gcc turns
 * a 64-bit product into a call to __aeabi_lmul (a full 64x64 product, ~45 instructions with
 * the call). There the 32x32->64 products below are built from four 16x16->32 MULS (~20
 * instructions, inline). Elsewhere (ARMv7-M SMULL/UMULL, RV32M MULH) the plain C product is
 * already one or two instructions. IMUQ_FIXED_TEST_MUL_BY_PARTS forces the by-parts path on any
 * target, so that host builds test it (`make fixed-parts-test`). */
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__) || \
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

#endif /* IMUQ_FIXED_INTERNAL_H */
