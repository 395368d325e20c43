/* Fixed-point primitives (include/imuq/fixed.h): behaviour at the edges, and the error table
 * of every primitive against double references (test/util/fixed_err.c): >= 100,000 random inputs
 * per operation (fixed seed; divided by IMUQ_TEST_SCALE on targets) plus boundary lists. */
#include <stdint.h>

#include <math.h>

#include "util/fixed_err.h"
#include "imuq/fixed.h"
#include "imuq/fixed_conv.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define N_RANDOM ((unsigned long)IMUQ_TEST_ITERS(100000L))

/* Measures op and asserts its bound, that it ran, and that no structural check failed. */
static void check_op(const char *name)
{
    const fxe_op_t *op = fxe_find(name);
    fxe_stats_t st;
    TEST_ASSERT_NOT_NULL(op);
    fxe_measure(op, &st, N_RANDOM);
    imuq_test_printf("  %-40s max %.4g rms %.3g (bound %.3g %s, %lu cases)\n", op->name,
                     st.max_err, fxe_rms(&st), op->bound, op->unit, st.cases);
    TEST_ASSERT_TRUE(st.cases >= N_RANDOM - N_RANDOM / 20u); /* a few degenerate inputs skip */
    TEST_ASSERT_TRUE(st.n > 0u);
    TEST_ASSERT_EQUAL_UINT(0u, st.failures);
    TEST_ASSERT_TRUE(st.max_err <= op->bound);
}

/* ---- shifts and saturation --------------------------------------------------------------- */

static void test_asr_IsFloorDivisionForNegativeValues(void)
{
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i32(-1, 1u));
    TEST_ASSERT_EQUAL_INT(-2, imuq_asr_i32(-3, 1u));
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i32(INT32_MIN, 31u));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_asr_i32(INT32_MIN, 0u));
    TEST_ASSERT_EQUAL_INT(1, imuq_asr_i32(3, 1u));
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i64(INT64_MIN, 63u));
    TEST_ASSERT_EQUAL_INT(-4, imuq_asr_i64(-7, 1u));
}

static void test_rshr_RoundsToNearestTiesUpWithoutOverflow(void)
{
    TEST_ASSERT_EQUAL_INT(2, imuq_rshr_i64(3, 1u));   /* 1.5 -> 2 */
    TEST_ASSERT_EQUAL_INT(-1, imuq_rshr_i64(-3, 1u)); /* -1.5 -> -1 */
    TEST_ASSERT_EQUAL_INT(-2, imuq_rshr_i64(-7, 2u)); /* -1.75 -> -2 */
    TEST_ASSERT_EQUAL_INT(INT64_C(4611686018427387904), imuq_rshr_i64(INT64_MAX, 1u));
    TEST_ASSERT_EQUAL_INT(INT64_C(-4611686018427387904), imuq_rshr_i64(INT64_MIN, 1u));
    TEST_ASSERT_EQUAL_INT(5, imuq_rshr_i64(5, 0u));
}

static void test_addSub_SaturateAtBothEnds(void)
{
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_add_sat_i32(INT32_MAX, 1));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_add_sat_i32(INT32_MIN, -1));
    TEST_ASSERT_EQUAL_INT(-1, imuq_add_sat_i32(INT32_MAX, INT32_MIN));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_sub_sat_i32(0, INT32_MIN));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_sub_sat_i32(INT32_MIN, 1));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_neg_sat_i32(INT32_MIN));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_abs_sat_i32(INT32_MIN));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_sat_i32(INT64_MAX));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_sat_i32(INT64_MIN));
}

/* ---- multiplication -------------------------------------------------------------------- */

static void test_mulQ30_OneIsNeutralAndMinTimesMinSaturates(void)
{
    TEST_ASSERT_EQUAL_INT(123456789, imuq_mul_q30(IMUQ_Q30_ONE, 123456789));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_mul_q30(IMUQ_Q30_ONE, INT32_MIN));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_mul_q30(INT32_MIN, INT32_MIN)); /* 4.0 */
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_mul_q30(INT32_MIN, INT32_MAX)); /* -4.0 */
    TEST_ASSERT_EQUAL_INT(1, imuq_mul_q30(1, 1 << 29));                   /* 0.5 LSB -> 1 */
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_q30(-1, 1 << 29));                  /* -0.5 LSB -> 0 */
    TEST_ASSERT_EQUAL_INT(3 * IMUQ_Q16_ONE,
                          imuq_mul_q16(IMUQ_Q16_ONE + IMUQ_Q16_ONE / 2, 2 * IMUQ_Q16_ONE));
    TEST_ASSERT_EQUAL_INT(6, imuq_mul_shift_i32(2, 3, 0u));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_mul_shift_i32(INT32_MIN, INT32_MIN, 0u));
}

static void test_errorTable_AddSub(void) { check_op("imuq_add_sat_i32 / sub / neg / abs"); }
static void test_errorTable_MulQ30(void) { check_op("imuq_mul_q30"); }
static void test_errorTable_MulQ16(void) { check_op("imuq_mul_q16"); }

/* ---- square roots ---------------------------------------------------------------------- */

static void test_sqrt_ExactSquaresAndEdges(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_isqrt_u32(0u));
    TEST_ASSERT_EQUAL_UINT(65535u, imuq_isqrt_u32(UINT32_MAX));
    TEST_ASSERT_EQUAL_UINT(65536u, imuq_isqrt_u64(UINT64_C(4294967296)));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_isqrt_u64(UINT64_MAX));
    TEST_ASSERT_EQUAL_UINT(4294967294u, imuq_isqrt_u64(UINT64_C(0xFFFFFFFE00000000)));
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_sqrt_q30(IMUQ_Q30_ONE));
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE / 2, imuq_sqrt_q30(IMUQ_Q30_ONE / 4));
    TEST_ASSERT_EQUAL_INT(0, imuq_sqrt_q30(-5));
    TEST_ASSERT_EQUAL_INT(0, imuq_sqrt_q30(INT32_MIN));
}

static void test_rsqrt_ExactAtOneAndSaturatesBelowRange(void)
{
    int e = 99;
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_rsqrt_q30(IMUQ_Q30_ONE));
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE / 2 * 2, imuq_rsqrt_q30(IMUQ_Q30_ONE));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_rsqrt_q30(1 << 28)); /* 1/sqrt(0.25) = 2 */
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_rsqrt_q30((1 << 28) - 1));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_rsqrt_q30(0));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_rsqrt_q30(INT32_MIN));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_rsqrt_u64(0u, &e));
    TEST_ASSERT_EQUAL_INT(0, e);
    TEST_ASSERT_EQUAL_UINT(1u << 31, imuq_rsqrt_u64(1u, &e)); /* 1 = 2^31 2^(-30-1) */
    TEST_ASSERT_EQUAL_INT(1, e);
    TEST_ASSERT_EQUAL_UINT(1u << 31, imuq_rsqrt_u64(UINT64_C(1) << 60, NULL));
}

static void test_errorTable_Isqrt(void) { check_op("imuq_isqrt_u32 / _u64"); }
static void test_errorTable_SqrtQ30(void) { check_op("imuq_sqrt_q30"); }
static void test_errorTable_RsqrtQ30(void) { check_op("imuq_rsqrt_q30"); }
static void test_errorTable_RsqrtU64(void) { check_op("imuq_rsqrt_u64"); }

/* ---- trigonometry ---------------------------------------------------------------------- */

static void test_sincos_CardinalAnglesWithinOneLsb(void)
{
    int32_t s;
    int32_t c;
    imuq_sincos_q30(0, &s, &c);
    TEST_ASSERT_EQUAL_INT(0, s);
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, c);
    imuq_sincos_q30(IMUQ_ANGLE_Q29_HALF_PI, &s, &c);
    TEST_ASSERT_TRUE(s >= IMUQ_Q30_ONE - 1 && s <= IMUQ_Q30_ONE);
    TEST_ASSERT_TRUE(c >= -1 && c <= 1);
    imuq_sincos_q30(-IMUQ_ANGLE_Q29_PI, &s, &c);
    TEST_ASSERT_TRUE(s >= -1 && s <= 1);
    TEST_ASSERT_TRUE(c >= -IMUQ_Q30_ONE && c <= -IMUQ_Q30_ONE + 1);
    imuq_sincos_q30(IMUQ_ANGLE_Q29_PI, NULL, NULL); /* NULL outputs are allowed */
    TEST_ASSERT_EQUAL_INT(imuq_sin_q30(12345678), -imuq_sin_q30(-12345678));
    TEST_ASSERT_EQUAL_INT(imuq_cos_q30(12345678), imuq_cos_q30(-12345678));
}

static void test_atan2_SpecialCasesAreExact(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_atan2_q29(0, 0));
    TEST_ASSERT_EQUAL_INT(0, imuq_atan2_q29(0, 5));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_atan2_q29(0, -5));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_atan2_q29(0, INT32_MIN));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_atan2_q29(7, 0));
    TEST_ASSERT_EQUAL_INT(-IMUQ_ANGLE_Q29_HALF_PI, imuq_atan2_q29(INT32_MIN, 0));
    /* (-1, -1) direction: -3 pi / 4, and the result is never below -pi */
    TEST_ASSERT_DOUBLE_WITHIN(2e-8, -2.35619449019234492,
                              imuq_atan2_q29(INT32_MIN, INT32_MIN) / 536870912.0);
    TEST_ASSERT_TRUE(imuq_atan2_q29(-1, INT32_MIN) > -IMUQ_ANGLE_Q29_PI);
    TEST_ASSERT_TRUE(imuq_atan2_q29(1, INT32_MIN) <= IMUQ_ANGLE_Q29_PI);
}

static void test_asinAcos_ClampOutsideUnitRange(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(INT32_MAX));
    TEST_ASSERT_EQUAL_INT(-IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(INT32_MIN));
    TEST_ASSERT_EQUAL_INT(0, imuq_asin_q29(0));
    TEST_ASSERT_EQUAL_INT(0, imuq_acos_q29(INT32_MAX));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_acos_q29(INT32_MIN));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_acos_q29(0));
}

static void test_angleWrap_MapsIntoMinusPiToPi(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_angle_wrap_q29(IMUQ_ANGLE_Q29_PI));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_angle_wrap_q29(-IMUQ_ANGLE_Q29_PI));
    TEST_ASSERT_EQUAL_INT(5, imuq_angle_wrap_q29(5));
    TEST_ASSERT_TRUE(imuq_angle_wrap_q29(INT32_MAX) < 0);
    TEST_ASSERT_TRUE(imuq_angle_wrap_q29(INT32_MIN) > 0);
    TEST_ASSERT_TRUE(imuq_angle_wrap_q29(INT32_MIN) <= IMUQ_ANGLE_Q29_PI);
}

static void test_errorTable_SinCos(void) { check_op("imuq_sincos_q30"); }
static void test_errorTable_Atan2(void) { check_op("imuq_atan2_q29"); }
static void test_errorTable_AsinAcos(void) { check_op("imuq_asin_q29 / acos_q29"); }

/* ---- time step and vectors ------------------------------------------------------------- */

static void test_dtFromUs_IsExactAtRoundValuesAndSaturatesAtOneSecond(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_from_us_q32(0u));
    TEST_ASSERT_EQUAL_UINT(4294967u, imuq_dt_from_us_q32(1000u));     /* 4294967.296 */
    TEST_ASSERT_EQUAL_UINT(2147483648u, imuq_dt_from_us_q32(500000u)); /* exactly 0.5 s */
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_from_us_q32(1000000u));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_from_us_q32(UINT32_MAX));
}

static void test_vec3Normalize_ZeroVectorIsDegenerate(void)
{
    const imuq_vec3_q30_t z = {0, 0, 0};
    imuq_vec3_q30_t o = {1, 2, 3};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_vec3_normalize_q30(z, &o));
    TEST_ASSERT_EQUAL_INT(0, o.x);
    TEST_ASSERT_EQUAL_INT(0, o.y);
    TEST_ASSERT_EQUAL_INT(0, o.z);
}

static void test_vec3Direction_Q16MatchesNormalizeAndIsScaleFree(void)
{
    const imuq_vec3_q16_t a = {3 * IMUQ_Q16_ONE, 0, -4 * IMUQ_Q16_ONE};
    const imuq_vec3_q30_t b = {3, 0, -4};
    imuq_vec3_q30_t oa;
    imuq_vec3_q30_t ob;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_direction_q16(a, &oa));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(b, &ob));
    TEST_ASSERT_EQUAL_INT(ob.x, oa.x);
    TEST_ASSERT_EQUAL_INT(ob.z, oa.z);
    TEST_ASSERT_TRUE(oa.x >= 644245094 - 1 && oa.x <= 644245094 + 1); /* 0.6 */
    TEST_ASSERT_TRUE(oa.z >= -858993459 - 1 && oa.z <= -858993459 + 1); /* -0.8 */
}

static void test_errorTable_DtFromUs(void) { check_op("imuq_dt_from_us_q32"); }
static void test_errorTable_Vec3Normalize(void) { check_op("imuq_vec3_normalize_q30"); }
static void test_errorTable_Vec3DotCross(void) { check_op("imuq_vec3_dot_q30 / cross_q30"); }


/* ---- float <-> fixed conversions (fixed_conv.h) ---------------------------------------- */

static void test_conv_RoundsSaturatesAndMapsNanToZero(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_q30_from_f32(1.0f));
    TEST_ASSERT_EQUAL_INT(-IMUQ_Q30_ONE / 2, imuq_q30_from_f32(-0.5f));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_q30_from_f32(2.0f));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_q30_from_f32(-2.0f));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_q30_from_f32(INFINITY));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_q30_from_f32(-INFINITY));
    TEST_ASSERT_EQUAL_INT(0, imuq_q30_from_f32(NAN));
    TEST_ASSERT_EQUAL_INT(1, imuq_q30_from_f32(9.3132257e-10f));  /* 1 LSB */
    TEST_ASSERT_EQUAL_INT(-1, imuq_q30_from_f32(-9.3132257e-10f));
    TEST_ASSERT_EQUAL_INT(3 * IMUQ_Q16_ONE / 2, imuq_q16_from_f32(1.5f));
    TEST_ASSERT_EQUAL_INT(1, imuq_q16_from_f32(1.0f / 65536.0f * 0.75f)); /* 0.75 LSB -> 1 */
    /* (float)pi = 3.14159274, exactly 1686629760 in Q2.29 */
    TEST_ASSERT_EQUAL_INT(1686629760, imuq_angle_q29_from_f32(3.14159265f));
    TEST_ASSERT_EQUAL_INT(IMUQ_RATE_Q25_ONE, imuq_rate_q25_from_f32(1.0f));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_rate_q25_from_f32(100.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.25, imuq_q30_to_f32(IMUQ_Q30_ONE / 4));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, -2.5, imuq_q16_to_f32(-5 * IMUQ_Q16_ONE / 2));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 1.0, imuq_rate_q25_to_f32(IMUQ_RATE_Q25_ONE));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 1.5707963, imuq_angle_q29_to_f32(IMUQ_ANGLE_Q29_HALF_PI));
}

static void test_convDt_ClampsToItsRange(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(0.0f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-1.0f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(NAN));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_q32_from_f32(1.0f));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_q32_from_f32(INFINITY));
    TEST_ASSERT_EQUAL_UINT(2147483648u, imuq_dt_q32_from_f32(0.5f));
    /* 0.01f = 0.0099999998, within float resolution (4 LSB at 4.3e7) of the exact 10 ms */
    TEST_ASSERT_DOUBLE_WITHIN(4.0, (double)imuq_dt_from_us_q32(10000u), (double)imuq_dt_q32_from_f32(0.01f));
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.001, imuq_dt_q32_to_f32(imuq_dt_from_us_q32(1000u)));
}

static void test_convStructs_RoundTripComponentWise(void)
{
    const imuq_quat_f32_t q = {0.5f, -0.5f, 0.25f, -0.75f};
    const imuq_vec3_f32_t v = {1.0f, -2.0f, 0.125f};
    const imuq_euler_f32_t e = {0.1f, -0.2f, 3.0f};
    const imuq_quat_f32_t q2 = imuq_quat_q30_to_f32(imuq_quat_q30_from_f32(q));
    const imuq_vec3_f32_t v16 = imuq_vec3_q16_to_f32(imuq_vec3_q16_from_f32(v));
    const imuq_vec3_f32_t v25 = imuq_vec3_q25_to_f32(imuq_vec3_q25_from_f32(v));
    const imuq_vec3_f32_t v30 = imuq_vec3_q30_to_f32(imuq_vec3_q30_from_f32(v));
    const imuq_euler_f32_t e2 = imuq_euler_q29_to_f32(imuq_euler_q29_from_f32(e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, q.w, q2.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, q.z, q2.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, v.y, v16.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, v.z, v25.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, v.x, v30.x); /* 1.0 fits Q1.30 */
    TEST_ASSERT_EQUAL_INT(INT32_MIN, imuq_vec3_q30_from_f32(v).y); /* -2.0 saturates */
    TEST_ASSERT_FLOAT_WITHIN(2e-7, e.yaw, e2.yaw);
    TEST_ASSERT_EQUAL_INT(3, imuq_fixed_from_f32(0.75f, 2u));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.75, imuq_fixed_to_f32(3, 2u));
}

/* Regression (fuzz finding): adding 0.5f in float rounds 0.49999997f + 0.5f up to 1.0f, so a
 * value just below one half LSB was rounded up. Rounding must split off the integer part. */
static void test_conv_JustBelowHalfAnLsb_RoundsDown(void)
{
    const float below_half = 0.49999997f; /* the float just below 0.5 */
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(below_half, 0u));
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(-below_half, 0u));
    TEST_ASSERT_EQUAL_INT(1, imuq_fixed_from_f32(0.5f, 0u));
    TEST_ASSERT_EQUAL_INT(-1, imuq_fixed_from_f32(-0.5f, 0u));
    TEST_ASSERT_EQUAL_INT(3, imuq_fixed_from_f32(2.5f, 0u));
    TEST_ASSERT_EQUAL_INT(2, imuq_fixed_from_f32(2.49999976f, 0u));
    /* the same in a Q format: 0.49999997 LSB of Q1.30 */
    TEST_ASSERT_EQUAL_INT(0, imuq_q30_from_f32(below_half * (1.0f / 1073741824.0f)));
}

int main(void)
{
    imuq_test_begin("test_fixed");
    RUN_TEST(test_asr_IsFloorDivisionForNegativeValues);
    RUN_TEST(test_rshr_RoundsToNearestTiesUpWithoutOverflow);
    RUN_TEST(test_addSub_SaturateAtBothEnds);
    RUN_TEST(test_mulQ30_OneIsNeutralAndMinTimesMinSaturates);
    RUN_TEST(test_errorTable_AddSub);
    RUN_TEST(test_errorTable_MulQ30);
    RUN_TEST(test_errorTable_MulQ16);
    RUN_TEST(test_sqrt_ExactSquaresAndEdges);
    RUN_TEST(test_rsqrt_ExactAtOneAndSaturatesBelowRange);
    RUN_TEST(test_errorTable_Isqrt);
    RUN_TEST(test_errorTable_SqrtQ30);
    RUN_TEST(test_errorTable_RsqrtQ30);
    RUN_TEST(test_errorTable_RsqrtU64);
    RUN_TEST(test_sincos_CardinalAnglesWithinOneLsb);
    RUN_TEST(test_atan2_SpecialCasesAreExact);
    RUN_TEST(test_asinAcos_ClampOutsideUnitRange);
    RUN_TEST(test_angleWrap_MapsIntoMinusPiToPi);
    RUN_TEST(test_errorTable_SinCos);
    RUN_TEST(test_errorTable_Atan2);
    RUN_TEST(test_errorTable_AsinAcos);
    RUN_TEST(test_dtFromUs_IsExactAtRoundValuesAndSaturatesAtOneSecond);
    RUN_TEST(test_vec3Normalize_ZeroVectorIsDegenerate);
    RUN_TEST(test_vec3Direction_Q16MatchesNormalizeAndIsScaleFree);
    RUN_TEST(test_errorTable_DtFromUs);
    RUN_TEST(test_errorTable_Vec3Normalize);
    RUN_TEST(test_errorTable_Vec3DotCross);
    RUN_TEST(test_conv_RoundsSaturatesAndMapsNanToZero);
    RUN_TEST(test_convDt_ClampsToItsRange);
    RUN_TEST(test_convStructs_RoundTripComponentWise);
    RUN_TEST(test_conv_JustBelowHalfAnLsb_RoundsDown);
    return imuq_test_end();
}
