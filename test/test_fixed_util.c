/* The fixed-point math layer's inline helpers (src/math/fixed_internal.h) against exact int64
 * references: the 32 x 32 -> 64 products (inline and out-of-line forms), the rounding shifts
 * with their bounded-operand forms, the saturated rounded product fx_mulq (exact, or within
 * 1 LSB on the by-parts path of ARMv6-M), the small-factor products the Madgwick filter uses.
 * Built as usual and, by `make fixed-parts-test`, with IMUQ_FIXED_TEST_MUL_BY_PARTS, so the
 * Cortex-M0 arithmetic of the filters is checked on the host too. White-box. */
#include <stdint.h>

#include "../src/math/fixed_internal.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define N_RANDOM ((unsigned long)IMUQ_TEST_ITERS(200000L))

static uint64_t rng_state = 0x9E3779B97F4A7C15u;
static uint32_t rnd32(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint32_t)(rng_state >> 32);
}

/* a random int32 with a random magnitude (every bit length equally likely) */
static int32_t rnd_i32(void)
{
    const unsigned bits = rnd32() % 32u;
    const uint32_t m = rnd32() >> (31u - bits);
    const int32_t v = (int32_t)(m & 0x7FFFFFFFu);
    return (rnd32() & 1u) ? -v : v;
}

/* round(p / 2^n), ties up, for any int64 p and 1 <= n <= 62 (floor by the C division of a
 * non-negative offset value) */
static int64_t ref_rshr(int64_t p, unsigned n)
{
    const int64_t d = (int64_t)((uint64_t)1u << n);
    const int64_t h = d / 2;
    int64_t q = (p + h) / d; /* |p| <= 2^62 here: no overflow */
    if ((p + h) % d != 0 && (p + h) < 0) {
        q -= 1; /* C truncates towards zero; floor wanted */
    }
    return q;
}

static int32_t sat(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : (int32_t)v);
}

static const int32_t k_edges[] = {0, 1, -1, 2, -2, 0x7FFF, -0x8000, 0x10000, -0x10000,
                                  0x3FFFFFFF, -0x40000000, INT32_MAX, INT32_MIN, INT32_MAX - 1,
                                  INT32_MIN + 1, 0x12345678, -0x12345678};
#define N_EDGES (sizeof k_edges / sizeof k_edges[0])

static void test_mul64_AllForms_ExactAgainstInt64(void)
{
    for (unsigned long i = 0UL; i < N_RANDOM + N_EDGES * N_EDGES; i++) {
        int32_t a;
        int32_t b;
        if (i < N_EDGES * N_EDGES) {
            a = k_edges[i / N_EDGES];
            b = k_edges[i % N_EDGES];
        } else {
            a = rnd_i32();
            b = rnd_i32();
        }
        const int64_t p = (int64_t)a * (int64_t)b;
        const uint32_t ua = fx_uabs32(a);
        const uint32_t ub = (uint32_t)b;
        TEST_ASSERT_TRUE(fx_mul64(a, b) == p);
        TEST_ASSERT_TRUE(fx_mul64_inl(a, b) == p);
        TEST_ASSERT_TRUE(fx_umul64(ua, ub) == (uint64_t)ua * (uint64_t)ub);
        TEST_ASSERT_TRUE(fx_umul64_inl(ua, ub) == (uint64_t)ua * (uint64_t)ub);
        TEST_ASSERT_TRUE(fx_mul64_su(a, ub) == (int64_t)a * (int64_t)ub);
        TEST_ASSERT_TRUE(fx_mul64_su_inl(a, ub) == (int64_t)a * (int64_t)ub);
    }
}

static void test_rshr_LimFormsEqualTheGeneralOnes(void)
{
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const int32_t a = rnd_i32();
        const int32_t b = rnd_i32();
        const int64_t p = (int64_t)a * (int64_t)b; /* |p| <= 2^62 */
        const unsigned n = 1u + rnd32() % 62u;
        TEST_ASSERT_TRUE(fx_rshr64_lim(p, n) == fx_rshr64(p, n));
        TEST_ASSERT_TRUE(fx_rshr64(p, n) == ref_rshr(p, n));
        const unsigned n32 = 1u + rnd32() % 31u;
        const int32_t x = a / 2; /* below INT32_MAX - 2^30 */
        TEST_ASSERT_TRUE(fx_rshr32_lim(x, n32) == fx_rshr32(x, n32));
        TEST_ASSERT_TRUE((int64_t)fx_rshr32(x, n32) == ref_rshr(x, n32));
        TEST_ASSERT_TRUE(fx_rshr_sat32(p, n) == sat(ref_rshr(p, n)));
    }
    /* the bounds of the lim forms */
    TEST_ASSERT_TRUE(fx_rshr64_lim(INT64_C(1) << 62, 1u) == INT64_C(1) << 61);
    TEST_ASSERT_TRUE(fx_rshr64_lim(-(INT64_C(1) << 62), 62u) == -1);
    TEST_ASSERT_TRUE(fx_rshr32_lim(INT32_MAX - 0x4000, 15u) == 65535); /* (2^31 - 1) / 2^15 */
    TEST_ASSERT_TRUE(fx_rshr32_lim(INT32_MIN, 31u) == -1);
}

/* fx_mulq: round(a b / 2^n) saturated; exact unless the by-parts path is on (18 <= n <= 31:
 * within 1 LSB, saturating alike) */
static void test_mulq_RoundedSaturatedProduct(void)
{
    unsigned worst = 0u;
    for (unsigned long i = 0UL; i < N_RANDOM + N_EDGES * N_EDGES * 4UL; i++) {
        int32_t a;
        int32_t b;
        unsigned n;
        if (i < N_EDGES * N_EDGES * 4UL) {
            a = k_edges[(i / 4UL) / N_EDGES];
            b = k_edges[(i / 4UL) % N_EDGES];
            n = (unsigned[]){1u, 18u, 30u, 31u}[i % 4UL];
        } else {
            a = rnd_i32();
            b = rnd_i32();
            n = 1u + rnd32() % 31u;
        }
        const int32_t ref = sat(ref_rshr((int64_t)a * (int64_t)b, n));
        const int32_t got = fx_mulq(a, b, n);
        const int64_t d = (int64_t)got - ref;
        const unsigned e = (unsigned)(d < 0 ? -d : d);
        worst = e > worst ? e : worst;
        if (FX_MUL_BY_PARTS && n >= 18u && n <= 31u) {
            TEST_ASSERT_TRUE(e <= 1u);
        } else {
            TEST_ASSERT_EQUAL_INT(ref, got);
        }
    }
    imuq_test_printf("    fx_mulq: largest difference from round(a b / 2^n) %u LSB (%s path)\n", worst,
                     FX_MUL_BY_PARTS ? "by-parts" : "64-bit product");
}

/* the Madgwick filter's small products: fx_mul_rshr32 exact for |a b| < 2^31 - 2^(n-1);
 * fx_mulq30_small within 2 LSB of round(a b / 2^30) for |a| < 1.75 2^30, |b| <= 2^28 */
static void test_smallProducts_WithinTheirBounds(void)
{
    unsigned worst = 0u;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const int32_t a = (int32_t)(rnd32() % 65535u) - 32767; /* below 2^16: exact in int32 */
        const int32_t b = (int32_t)(rnd32() % 65535u) - 32767;
        const unsigned n = 1u + rnd32() % 31u;
        TEST_ASSERT_TRUE((int64_t)fx_mul_rshr32(a, b, n) == ref_rshr((int64_t)a * b, n));
        const int32_t q = (int32_t)((int64_t)(rnd32() % 3758096383u) - 1879048191); /* |q| < 1.75 2^30 */
        const int32_t t = (int32_t)((int64_t)(rnd32() % 536870913u) - 268435456); /* |t| <= 2^28 */
        const int64_t d = (int64_t)fx_mulq30_small(q, t) - ref_rshr((int64_t)q * t, 30u);
        const unsigned e = (unsigned)(d < 0 ? -d : d);
        worst = e > worst ? e : worst;
        TEST_ASSERT_TRUE(e <= 2u);
    }
    imuq_test_printf("    fx_mulq30_small: largest difference %u LSB\n", worst);
}

int main(void)
{
    imuq_test_begin("test_fixed_util");
    RUN_TEST(test_mul64_AllForms_ExactAgainstInt64);
    RUN_TEST(test_rshr_LimFormsEqualTheGeneralOnes);
    RUN_TEST(test_mulq_RoundedSaturatedProduct);
    RUN_TEST(test_smallProducts_WithinTheirBounds);
    return imuq_test_end();
}
