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

/* Exact 32x32 -> 64 unsigned product. On the by-parts path it is kept out of line (one copy
 * per object) so that the 16 products of a quaternion product do not each expand to ~25
 * instructions of code: it costs a call (~6 instructions) and saves ~10 KB of Cortex-M0 text. */
#if FX_MUL_BY_PARTS && defined(__GNUC__)
__attribute__((noinline))
#endif
static uint64_t fx_umul64(uint32_t a, uint32_t b)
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

/* |x| as uint32 (|INT32_MIN| = 2^31 is representable). */
static inline uint32_t fx_uabs32(int32_t x)
{
    return x < 0 ? 0u - (uint32_t)x : (uint32_t)x;
}

/* Exact 32x32 -> 64 signed product. */
static inline int64_t fx_mul64(int32_t a, int32_t b)
{
#if FX_MUL_BY_PARTS
    /* |a| |b| <= 2^62 fits int64, so the sign is applied without any conversion issue. */
    const int64_t m = (int64_t)fx_umul64(fx_uabs32(a), fx_uabs32(b));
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
