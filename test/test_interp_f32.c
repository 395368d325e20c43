/* Tests of interp_f32: slerp and nlerp against double references (test/ref/core_ref.h, from
 * test/gen/gen_core_ref.c, where slerp is computed as a (a* b)^t through exp/log), the
 * properties of issue 2 over 10,000 random pairs with fixed seeds (endpoints, midpoint,
 * constant angular speed, shortest path, unit norm), and degenerate input. */
#include <float.h>
#include <math.h>

#include "util/core_test_util.h"
#include "ref/core_ref.h"

void setUp(void) {}
void tearDown(void) {}

static double maxd(double a, double b) { return a > b ? a : b; }

static void assert_identity(imuq_quat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)q.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.z);
}

/* ==== reference vectors ===================================================================== */

/* Rows: t = 0, 1, 0.5, 0.25, 1.5 (extrapolation), -0.5, then random t; pairs 1e-5 rad apart
 * (the linear-weight fallback) and pairs on opposite hemispheres (shortest path). */
static void test_slerp_MatchesReference(void)
{
    int i;
    for (i = 0; i < CORE_REF_QUAT_SLERP_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_slerp[i];
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(quat_at(r->in), quat_at(r->in + 4),
                                                           r->in[8], &q));
        check_rot_row("quat_slerp", i, 6.0 * F32_EPS, r->out, q);
    }
}

static void test_nlerp_MatchesReference(void)
{
    int i;
    for (i = 0; i < CORE_REF_QUAT_NLERP_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_nlerp[i];
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(quat_at(r->in), quat_at(r->in + 4),
                                                           r->in[8], &q));
        check_rot_row("quat_nlerp", i, 6.0 * F32_EPS, r->out, q);
    }
}

/* ==== properties ============================================================================= */

/* slerp(a, b, 0) = a and slerp(a, b, 1) = b as rotations, to 1e-6 rad (measured ~ eps). */
static void test_slerp_RandomPairs_IsExactAtTheEnds(void)
{
    rng_t g = rng_seed(0x51E4F001ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = rng_unit_quat(&g);
        const imuq_quat_f32_t b = rng_unit_quat(&g);
        imuq_quat_f32_t q0;
        imuq_quat_f32_t q1;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 0.0f, &q0));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 1.0f, &q1));
        worst = maxd(worst, qangle_d(a, q0));
        worst = maxd(worst, qangle_d(b, q1));
    }
    report_max("slerp end points (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* The midpoint is equally far (half the angle) from both ends. */
static void test_slerp_RandomPairs_MidpointIsHalfway(void)
{
    rng_t g = rng_seed(0x51E4F002ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = rng_unit_quat(&g);
        const imuq_quat_f32_t b = rng_unit_quat(&g);
        const double ab = qangle_d(a, b);
        imuq_quat_f32_t m;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 0.5f, &m));
        worst = maxd(worst, fabs(qangle_d(a, m) - 0.5 * ab));
        worst = maxd(worst, fabs(qangle_d(m, b) - 0.5 * ab));
    }
    report_max("slerp midpoint: |angle(a, m) - angle(a, b) / 2| (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* Constant angular speed: angle(slerp(t1), slerp(t2)) = |t2 - t1| angle(a, b), and the path
 * is a geodesic (angle(a, q(t)) = t angle(a, b)). */
static void test_slerp_RandomPairs_HasConstantAngularSpeed(void)
{
    rng_t g = rng_seed(0x51E4F003ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = rng_unit_quat(&g);
        const imuq_quat_f32_t b = rng_unit_quat(&g);
        const float t1 = rng_range(&g, 0.0, 1.0);
        const float t2 = rng_range(&g, 0.0, 1.0);
        const double ab = qangle_d(a, b);
        imuq_quat_f32_t q1;
        imuq_quat_f32_t q2;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, t1, &q1));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, t2, &q2));
        worst = maxd(worst, fabs(qangle_d(q1, q2) - fabs((double)t2 - (double)t1) * ab));
        worst = maxd(worst, fabs(qangle_d(a, q1) - (double)t1 * ab));
    }
    report_max("slerp speed: |angle(q(t1), q(t2)) - |t2 - t1| angle(a, b)| (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* b and -b are the same orientation: slerp takes the shorter way, whichever sign is given,
 * so the angle travelled never exceeds pi / 2 per half interval. */
static void test_slerp_RandomPairs_TakesTheShortestPath(void)
{
    rng_t g = rng_seed(0x51E4F004ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = rng_unit_quat(&g);
        const imuq_quat_f32_t b = rng_unit_quat(&g);
        const float t = rng_range(&g, 0.0, 1.0);
        imuq_quat_f32_t p;
        imuq_quat_f32_t n;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, t, &p));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, imuq_quat_scale_f32(b, -1.0f), t, &n));
        TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, qangle_d(p, n));
        TEST_ASSERT_TRUE(qangle_d(a, p) <= (double)t * qangle_d(a, b) + 1e-6);
    }
}

/* |slerp| = 1 and |nlerp| = 1 to 2e-7, inputs of any positive scale. */
static void test_slerpAndNlerp_RandomPairs_AreUnitTo2e7(void)
{
    rng_t g = rng_seed(0x51E4F005ULL);
    double worst_s = 0.0;
    double worst_n = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = imuq_quat_scale_f32(rng_unit_quat(&g), rng_range(&g, 0.01, 100.0));
        const imuq_quat_f32_t b = imuq_quat_scale_f32(rng_unit_quat(&g), rng_range(&g, 0.01, 100.0));
        const float t = rng_range(&g, -0.5, 1.5);
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, t, &q));
        worst_s = maxd(worst_s, fabs(qnorm_d(q) - 1.0));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, b, t, &q));
        worst_n = maxd(worst_n, fabs(qnorm_d(q) - 1.0));
    }
    report_max("||slerp| - 1|", worst_s, 2e-7);
    report_max("||nlerp| - 1|", worst_n, 2e-7);
    TEST_ASSERT_FLOAT_WITHIN(2e-7, 0.0, worst_s);
    TEST_ASSERT_FLOAT_WITHIN(2e-7, 0.0, worst_n);
}

/* Nearly parallel inputs (1e-7 .. 1e-4 rad apart: the linear-weight fallback) still give a
 * point on the short arc at the right fraction, and identical inputs give the input. */
static void test_slerp_NearlyParallelInputs_UseTheFallbackWithoutNaN(void)
{
    rng_t g = rng_seed(0x51E4F006ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = rng_unit_quat(&g);
        const double ang = pow(10.0, -7.0 + 3.0 * 0.5 * (rng_u(&g) + 1.0));
        imuq_quat_f32_t d;
        imuq_quat_f32_t b;
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(rng_dir(&g), to_f32(ang), &d));
        b = imuq_quat_mul_f32(a, d);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 0.3f, &q));
        TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q));
        TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.3 * qangle_d(a, b), qangle_d(a, q));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, a, 0.7f, &q));
        TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 0.0, qangle_d(a, q));
    }
}

/* Half turn apart (dot = 0): slerp is well defined and passes through the quarter turn. */
static void test_slerp_QuarterWayToHalfTurn_IsExact(void)
{
    const imuq_quat_f32_t a = {1.0f, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t b = {0.0f, 0.0f, 0.0f, 1.0f}; /* 180 deg about z */
    imuq_quat_f32_t q;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 0.5f, &q));
    TEST_ASSERT_QUAT_WITHIN(2.0 * F32_EPS, quat4(0.70710678f, 0.0f, 0.0f, 0.70710678f), q);
}

/* t outside [0, 1] extrapolates along the same great circle at the same speed. */
static void test_slerp_TOutsideUnitInterval_Extrapolates(void)
{
    const imuq_quat_f32_t a = {1.0f, 0.0f, 0.0f, 0.0f};
    imuq_quat_f32_t b;
    imuq_quat_f32_t q;
    imuq_quat_f32_t e;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(vec3(0.0f, 1.0f, 0.0f), 0.4f, &b));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 2.5f, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(vec3(0.0f, 1.0f, 0.0f), 1.0f, &e));
    TEST_ASSERT_QUAT_WITHIN(8.0 * F32_EPS, e, q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, -1.0f, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(vec3(0.0f, 1.0f, 0.0f), -0.4f, &e));
    TEST_ASSERT_QUAT_WITHIN(8.0 * F32_EPS, e, q);
}

/* nlerp: exact ends, shortest path, and the same midpoint as slerp (by symmetry). */
static void test_nlerp_RandomPairs_EndsShortestPathAndMidpoint(void)
{
    rng_t g = rng_seed(0x51E4F007ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t a = rng_unit_quat(&g);
        const imuq_quat_f32_t b = rng_unit_quat(&g);
        imuq_quat_f32_t q;
        imuq_quat_f32_t s;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, b, 0.0f, &q));
        TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 0.0, qangle_d(a, q));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, imuq_quat_scale_f32(b, -1.0f), 1.0f, &q));
        TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 0.0, qangle_d(b, q));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, b, 0.5f, &q));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 0.5f, &s));
        TEST_ASSERT_FLOAT_WITHIN(6.0 * F32_EPS, 0.0, qangle_d(q, s));
        TEST_ASSERT_TRUE(qangle_d(a, q) <= 0.5 * qangle_d(a, b) + 1e-6);
    }
}

/* ==== degenerate input ======================================================================== */

static void test_slerpAndNlerp_ZeroInput_ReturnsDegenerateAndIdentity(void)
{
    const imuq_quat_f32_t zero = {0.0f, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t k = {0.0f, 0.0f, 0.0f, 1.0f};
    imuq_quat_f32_t q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_slerp_f32(zero, k, 0.5f, &q));
    assert_identity(q);
    q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_slerp_f32(k, zero, 0.5f, &q));
    assert_identity(q);
    q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_nlerp_f32(zero, k, 0.5f, &q));
    assert_identity(q);
}

static void test_slerpAndNlerp_NonFiniteInputOrT_ReturnsNotFiniteAndIdentity(void)
{
    const imuq_quat_f32_t nan = {NAN, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t inf = {0.0f, INFINITY, 0.0f, 0.0f};
    const imuq_quat_f32_t k = {0.0f, 0.0f, 0.0f, 1.0f};
    imuq_quat_f32_t q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_slerp_f32(nan, k, 0.5f, &q));
    assert_identity(q);
    q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_slerp_f32(k, inf, 0.5f, &q));
    assert_identity(q);
    q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_slerp_f32(k, k, NAN, &q));
    assert_identity(q);
    q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_nlerp_f32(k, k, INFINITY, &q));
    assert_identity(q);
    q = k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_nlerp_f32(k, nan, 0.5f, &q));
    assert_identity(q);
}

static void test_slerpAndNlerp_NullOut_ReturnsErrNull(void)
{
    const imuq_quat_f32_t k = {0.0f, 0.0f, 0.0f, 1.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_slerp_f32(k, k, 0.5f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_nlerp_f32(k, k, 0.5f, NULL));
}

/* Huge finite t: slerp's weights sin(k W) / sin W stay bounded, so the result is a unit
 * quaternion; nlerp's weights (1 - t, t) may overflow, which is reported as
 * IMUQ_ERR_NOT_FINITE with the identity. Never NaN either way. */
static void test_slerpAndNlerp_HugeT_NeverReturnNaN(void)
{
    const imuq_quat_f32_t a = {1.0f, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t b = {0.8f, 0.6f, 0.0f, 0.0f};
    imuq_quat_f32_t q;
    imuq_status_t st;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 1e30f, &q));
    TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(q));
    st = imuq_quat_nlerp_f32(a, quat4(-0.8f, 0.6f, 0.0f, 0.0f), FLT_MAX, &q);
    TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q));
    TEST_ASSERT_TRUE(st == IMUQ_OK || st == IMUQ_ERR_NOT_FINITE);
    if (st == IMUQ_ERR_NOT_FINITE) {
        assert_identity(q);
    } else {
        TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(q));
    }
}

int main(void)
{
    imuq_test_begin("test_interp_f32");
    RUN_TEST(test_slerp_MatchesReference);
    RUN_TEST(test_nlerp_MatchesReference);
    RUN_TEST(test_slerp_RandomPairs_IsExactAtTheEnds);
    RUN_TEST(test_slerp_RandomPairs_MidpointIsHalfway);
    RUN_TEST(test_slerp_RandomPairs_HasConstantAngularSpeed);
    RUN_TEST(test_slerp_RandomPairs_TakesTheShortestPath);
    RUN_TEST(test_slerpAndNlerp_RandomPairs_AreUnitTo2e7);
    RUN_TEST(test_slerp_NearlyParallelInputs_UseTheFallbackWithoutNaN);
    RUN_TEST(test_slerp_QuarterWayToHalfTurn_IsExact);
    RUN_TEST(test_slerp_TOutsideUnitInterval_Extrapolates);
    RUN_TEST(test_nlerp_RandomPairs_EndsShortestPathAndMidpoint);
    RUN_TEST(test_slerpAndNlerp_ZeroInput_ReturnsDegenerateAndIdentity);
    RUN_TEST(test_slerpAndNlerp_NonFiniteInputOrT_ReturnsNotFiniteAndIdentity);
    RUN_TEST(test_slerpAndNlerp_NullOut_ReturnsErrNull);
    RUN_TEST(test_slerpAndNlerp_HugeT_NeverReturnNaN);
    return imuq_test_end();
}
