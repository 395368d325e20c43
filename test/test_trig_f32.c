/* Tests of imuq's float32 elementary functions (src/math/trig_f32.c, internal header): the
 * error bounds documented in trig_f32.h on committed double-precision references
 * (test/ref/trig_ref.h, from test/gen/gen_trig_ref.c), exact square roots, and the C99
 * special values. `make trig-report` measures the same bounds on dense sweeps. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "../src/math/trig_f32.h"
#include "imuq_test.h"
#include "ref/trig_ref.h"

void setUp(void) {}
void tearDown(void) {}

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* Spacing of floats at |y| (normal range): 2^(exponent - 23). */
static double ulp_of(double y)
{
    int e;
    const double ay = fabs(y) < (double)FLT_MIN ? (double)FLT_MIN : fabs(y);
    (void)frexp(ay, &e);
    return ldexp(1.0, e - 24);
}

/* |got - want| <= max(ulps * ulp(want), abs_tol) */
static void check(const char *what, int i, double ulps, double abs_tol, double want, float got)
{
    const double err = fabs((double)got - want);
    double tol = ulps * ulp_of(want);
    if (abs_tol > tol) {
        tol = abs_tol;
    }
    if (!(err <= tol)) {
        char msg[96];
        (void)snprintf(msg, sizeof msg, "%s row %d: error %.3g > %.3g", what, i, err, tol);
        TEST_FAIL_MESSAGE(msg);
    }
}

static uint32_t bits(float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static float from_bits(uint32_t u)
{
    float x;
    memcpy(&x, &u, sizeof x);
    return x;
}

static void test_sin_SmallArguments_Within2Ulp(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_sin); ++i) {
        check("sin", i, 2.0, 0.0, trig_ref_sin[i].y, imuq_sinf(trig_ref_sin[i].x));
    }
}

static void test_cos_SmallArguments_Within2Ulp(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_cos); ++i) {
        check("cos", i, 2.0, 0.0, trig_ref_cos[i].y, imuq_cosf(trig_ref_cos[i].x));
    }
}

static void test_sinCos_LargeArguments_Within3UlpOr12e8(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_sin_big); ++i) {
        check("sin big", i, 3.0, 1.2e-7, trig_ref_sin_big[i].y, imuq_sinf(trig_ref_sin_big[i].x));
    }
    for (i = 0; i < N_OF(trig_ref_cos_big); ++i) {
        check("cos big", i, 3.0, 1.2e-7, trig_ref_cos_big[i].y, imuq_cosf(trig_ref_cos_big[i].x));
    }
}

static void test_sinCos_HugeFiniteArguments_StayOnUnitCircle(void)
{
    static const float xs[] = {65537.0f, 1e6f, 12345678.0f, 1e20f, -3e38f, FLT_MAX};
    int i;
    for (i = 0; i < N_OF(xs); ++i) {
        const float s = imuq_sinf(xs[i]);
        const float c = imuq_cosf(xs[i]);
        TEST_ASSERT_TRUE(s >= -1.0f && s <= 1.0f);
        TEST_ASSERT_TRUE(c >= -1.0f && c <= 1.0f);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, (double)s * (double)s + (double)c * (double)c);
    }
}

static void test_sinCos_SpecialValues_FollowC99(void)
{
    TEST_ASSERT_EQUAL_HEX(0x00000000u, bits(imuq_sinf(0.0f)));
    TEST_ASSERT_EQUAL_HEX(0x80000000u, bits(imuq_sinf(-0.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(1.0f), bits(imuq_cosf(-0.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(1e-30f), bits(imuq_sinf(1e-30f)));
    TEST_ASSERT_TRUE(isnan(imuq_sinf(INFINITY)));
    TEST_ASSERT_TRUE(isnan(imuq_cosf(-INFINITY)));
    TEST_ASSERT_TRUE(isnan(imuq_sinf(NAN)));
    TEST_ASSERT_TRUE(isnan(imuq_cosf(NAN)));
    TEST_ASSERT_FLOAT_WITHIN(0.0, -imuq_sinf(2.5f), imuq_sinf(-2.5f)); /* odd */
    TEST_ASSERT_FLOAT_WITHIN(0.0, imuq_cosf(2.5f), imuq_cosf(-2.5f));  /* even */
}

/* imuq_sincosf_small: bit for bit imuq_sinf and imuq_cosf up to |x| = 65536 (a sweep of
 * every quadrant and scale, both signs, the quadrant boundaries); beyond, finite and near the
 * unit circle; |x| > 2^30 gives (0, 1); NaN and +-Inf give NaN. */
static void test_sincosSmall_EqualsSinAndCosWhereExactAndStaysFinite(void)
{
    static const float big[] = {65537.0f, 1e6f, 4e6f, 12345678.0f, 1e9f};
    uint32_t u = 1u;
    int i;
    float s, c;
    for (i = 0; i < 200000; ++i) {
        float x;
        u = u * 1664525u + 1013904223u;
        x = from_bits(0x30000000u + (u >> 4) % (bits(65536.0f) - 0x30000000u));
        x = ((u & 1u) != 0u) ? -x : x;
        if (i < 64) {
            x = (float)i * 0.785398163f; /* near the quadrant boundaries k pi/4 */
        }
        imuq_sincosf_small(x, &s, &c);
        TEST_ASSERT_EQUAL_HEX(bits(imuq_sinf(x)), bits(s));
        TEST_ASSERT_EQUAL_HEX(bits(imuq_cosf(x)), bits(c));
    }
    imuq_sincosf_small(65536.0f, &s, &c);
    TEST_ASSERT_EQUAL_HEX(bits(imuq_sinf(65536.0f)), bits(s));
    TEST_ASSERT_EQUAL_HEX(bits(imuq_cosf(65536.0f)), bits(c));
    imuq_sincosf_small(-0.0f, &s, &c);
    TEST_ASSERT_EQUAL_HEX(0x80000000u, bits(s));
    TEST_ASSERT_EQUAL_HEX(bits(1.0f), bits(c));
    for (i = 0; i < N_OF(big); ++i) {
        imuq_sincosf_small(big[i], &s, &c);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, (double)s * (double)s + (double)c * (double)c);
    }
    imuq_sincosf_small(3e30f, &s, &c);
    TEST_ASSERT_EQUAL_HEX(0u, bits(s));
    TEST_ASSERT_EQUAL_HEX(bits(1.0f), bits(c));
    imuq_sincosf_small(NAN, &s, &c);
    TEST_ASSERT_TRUE(isnan(s) && isnan(c));
    imuq_sincosf_small(-INFINITY, &s, &c);
    TEST_ASSERT_TRUE(isnan(s) && isnan(c));
}

static void test_atan2_AllQuadrantsAndScales_Within2p5Ulp(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_atan2); ++i) {
        check("atan2", i, 2.5, 0.0, trig_ref_atan2[i].a,
              imuq_atan2f(trig_ref_atan2[i].y, trig_ref_atan2[i].x));
    }
}

static void test_atan2_ZerosAndInfinities_FollowC99(void)
{
    const float pi = 3.14159265f;
    TEST_ASSERT_EQUAL_HEX(0x00000000u, bits(imuq_atan2f(0.0f, 0.0f)));
    TEST_ASSERT_EQUAL_HEX(0x80000000u, bits(imuq_atan2f(-0.0f, 0.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(pi), bits(imuq_atan2f(0.0f, -0.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(-pi), bits(imuq_atan2f(-0.0f, -0.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(pi), bits(imuq_atan2f(0.0f, -1.0f)));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 1.5707963, imuq_atan2f(1.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, -1.5707963, imuq_atan2f(-1.0f, -0.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.78539816, imuq_atan2f(INFINITY, INFINITY));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, -2.3561945, imuq_atan2f(-INFINITY, -INFINITY));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 1.5707963, imuq_atan2f(INFINITY, 5.0f));
    TEST_ASSERT_EQUAL_HEX(bits(pi), bits(imuq_atan2f(5.0f, -INFINITY)));
    TEST_ASSERT_EQUAL_HEX(0x00000000u, bits(imuq_atan2f(5.0f, INFINITY)));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.78539816, imuq_atan2f(FLT_MAX, FLT_MAX));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.78539816, imuq_atan2f(1e-45f, 1e-45f)); /* subnormal */
    TEST_ASSERT_TRUE(isnan(imuq_atan2f(NAN, 1.0f)));
    TEST_ASSERT_TRUE(isnan(imuq_atan2f(1.0f, NAN)));
}

static void test_asinAcos_UnitInterval_Within3Ulp(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_asin); ++i) {
        check("asin", i, 3.0, 0.0, trig_ref_asin[i].y, imuq_asinf(trig_ref_asin[i].x));
    }
    for (i = 0; i < N_OF(trig_ref_acos); ++i) {
        check("acos", i, 3.0, 1.2e-7, trig_ref_acos[i].y, imuq_acosf(trig_ref_acos[i].x));
    }
}

static void test_asinAcos_OutsideUnitInterval_ReturnNaN(void)
{
    TEST_ASSERT_TRUE(isnan(imuq_asinf(1.0000001f)));
    TEST_ASSERT_TRUE(isnan(imuq_acosf(-1.0000001f)));
    TEST_ASSERT_TRUE(isnan(imuq_asinf(INFINITY)));
    TEST_ASSERT_TRUE(isnan(imuq_acosf(NAN)));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 1.5707963, imuq_asinf(1.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_acosf(1.0f));
    TEST_ASSERT_FLOAT_WITHIN(2e-7, 3.1415927, imuq_acosf(-1.0f));
    TEST_ASSERT_EQUAL_HEX(0x80000000u, bits(imuq_asinf(-0.0f)));
}

static void test_exp_NormalResults_Within1p5Ulp(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_exp); ++i) {
        check("exp", i, 1.5, 0.0, trig_ref_exp[i].y, imuq_expf(trig_ref_exp[i].x));
    }
}

static void test_exp_OverflowUnderflowAndSubnormal_AreCorrect(void)
{
    TEST_ASSERT_TRUE(isinf(imuq_expf(88.8f)) && imuq_expf(88.8f) > 0.0f);
    TEST_ASSERT_TRUE(isinf(imuq_expf(INFINITY)));
    TEST_ASSERT_EQUAL_HEX(0u, bits(imuq_expf(-104.0f)));
    TEST_ASSERT_EQUAL_HEX(0u, bits(imuq_expf(-INFINITY)));
    TEST_ASSERT_TRUE(isnan(imuq_expf(NAN)));
    TEST_ASSERT_EQUAL_HEX(bits(1.0f), bits(imuq_expf(0.0f)));
    TEST_ASSERT_FLOAT_WITHIN(3.4e38 * 1.8e-7, exp((double)88.7228f), imuq_expf(88.7228f));
    /* subnormal results: within one subnormal step (1.4e-45) and a relative 2^-22 */
    TEST_ASSERT_FLOAT_WITHIN(2.9e-45 + 1.7e-44 * 2.4e-7, exp(-100.0), imuq_expf(-100.0f));
    TEST_ASSERT_FLOAT_WITHIN(2.9e-45, exp(-103.0), imuq_expf(-103.0f));
}

static void test_log_PositiveArguments_Within1p5Ulp(void)
{
    int i;
    for (i = 0; i < N_OF(trig_ref_log); ++i) {
        check("log", i, 1.5, 0.0, trig_ref_log[i].y, imuq_logf(trig_ref_log[i].x));
    }
    TEST_ASSERT_FLOAT_WITHIN(1.5 * 7.6e-6, log((double)1e-45f), imuq_logf(1e-45f)); /* subnormal */
    TEST_ASSERT_FLOAT_WITHIN(1.5 * 7.6e-6, log((double)FLT_MAX), imuq_logf(FLT_MAX));
}

static void test_log_SpecialValues_FollowC99(void)
{
    TEST_ASSERT_TRUE(isinf(imuq_logf(0.0f)) && imuq_logf(0.0f) < 0.0f);
    TEST_ASSERT_TRUE(isinf(imuq_logf(-0.0f)) && imuq_logf(-0.0f) < 0.0f);
    TEST_ASSERT_TRUE(isnan(imuq_logf(-1.0f)));
    TEST_ASSERT_TRUE(isnan(imuq_logf(-INFINITY)));
    TEST_ASSERT_TRUE(isnan(imuq_logf(NAN)));
    TEST_ASSERT_TRUE(isinf(imuq_logf(INFINITY)));
    TEST_ASSERT_EQUAL_HEX(0u, bits(imuq_logf(1.0f)));
}

/* sqrt: correctly rounded. Exact squares, the neighbours of 1 and 2, subnormals, and a sweep
 * checked by the defining property of round-to-nearest: r is the float nearest sqrt(x), so
 * (r - ulp/2)^2 < x < (r + ulp/2)^2, evaluated exactly in double. */
static void test_sqrt_IsCorrectlyRounded(void)
{
    uint32_t u;
    int checked = 0;
    TEST_ASSERT_EQUAL_HEX(bits(2.0f), bits(imuq_sqrtf(4.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(3.0f), bits(imuq_sqrtf(9.0f)));
    TEST_ASSERT_EQUAL_HEX(0x3FB504F3u, bits(imuq_sqrtf(2.0f)));
    TEST_ASSERT_EQUAL_HEX(bits(1.0f), bits(imuq_sqrtf(1.0f)));
    TEST_ASSERT_EQUAL_HEX(0x1A3504F3u, bits(imuq_sqrtf(from_bits(1u)))); /* sqrt(2^-149) */
    TEST_ASSERT_EQUAL_HEX(0x5F7FFFFFu, bits(imuq_sqrtf(FLT_MAX)));
    for (u = 0x00000001u; u < 0x7F800000u; u += 0x0001F3A7u) {
        const float x = from_bits(u);
        const float r = imuq_sqrtf(x);
        const double h = ulp_of((double)r) * 0.5;
        const double lo = ((double)r - h) * ((double)r - h);
        const double hi = ((double)r + h) * ((double)r + h);
        if (!((double)x > lo && (double)x < hi)) {
            TEST_FAIL_MESSAGE("sqrt not correctly rounded");
        }
        ++checked;
    }
    TEST_ASSERT_TRUE(checked > 16000);
}

static void test_sqrt_SpecialValues_FollowIeee(void)
{
    TEST_ASSERT_EQUAL_HEX(0x00000000u, bits(imuq_sqrtf(0.0f)));
    TEST_ASSERT_EQUAL_HEX(0x80000000u, bits(imuq_sqrtf(-0.0f)));
    TEST_ASSERT_TRUE(isnan(imuq_sqrtf(-1.0f)));
    TEST_ASSERT_TRUE(isnan(imuq_sqrtf(-1e-45f)));
    TEST_ASSERT_TRUE(isnan(imuq_sqrtf(NAN)));
    TEST_ASSERT_TRUE(isinf(imuq_sqrtf(INFINITY)));
}

int main(void)
{
    imuq_test_begin("test_trig_f32");
    RUN_TEST(test_sin_SmallArguments_Within2Ulp);
    RUN_TEST(test_cos_SmallArguments_Within2Ulp);
    RUN_TEST(test_sinCos_LargeArguments_Within3UlpOr12e8);
    RUN_TEST(test_sinCos_HugeFiniteArguments_StayOnUnitCircle);
    RUN_TEST(test_sinCos_SpecialValues_FollowC99);
    RUN_TEST(test_sincosSmall_EqualsSinAndCosWhereExactAndStaysFinite);
    RUN_TEST(test_atan2_AllQuadrantsAndScales_Within2p5Ulp);
    RUN_TEST(test_atan2_ZerosAndInfinities_FollowC99);
    RUN_TEST(test_asinAcos_UnitInterval_Within3Ulp);
    RUN_TEST(test_asinAcos_OutsideUnitInterval_ReturnNaN);
    RUN_TEST(test_exp_NormalResults_Within1p5Ulp);
    RUN_TEST(test_exp_OverflowUnderflowAndSubnormal_AreCorrect);
    RUN_TEST(test_log_PositiveArguments_Within1p5Ulp);
    RUN_TEST(test_log_SpecialValues_FollowC99);
    RUN_TEST(test_sqrt_IsCorrectlyRounded);
    RUN_TEST(test_sqrt_SpecialValues_FollowIeee);
    return imuq_test_end();
}
