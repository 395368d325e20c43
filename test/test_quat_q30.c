/* Q1.30 quaternions (include/imuq/quat_q30.h): behaviour, bad input, and the error table of
 * every operation against double references (test/util/fixed_err.c): >= 100,000 random inputs per
 * operation (fixed seed; divided by IMUQ_TEST_SCALE on targets) plus boundary lists, and 10^6
 * successive products with renormalisation. */
#include <math.h>
#include <stdint.h>

#include "util/fixed_err.h"
#include "imuq/quat_q30.h"
#include "imuq_test.h"
#include "ref/fixed_ref.h"

void setUp(void) {}
void tearDown(void) {}

#define N_RANDOM ((unsigned long)IMUQ_TEST_ITERS(100000L))
#define ONE IMUQ_Q30_ONE
#define Q30D 1073741824.0
#define Q29D 536870912.0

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

static imuq_quat_q30_t qq(int32_t w, int32_t x, int32_t y, int32_t z)
{
    imuq_quat_q30_t q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

/* Q1.30 -> double quaternion for TEST_ASSERT_QUAT_WITHIN. */
typedef struct {
    double w, x, y, z;
} tq_t;

static tq_t tq(imuq_quat_q30_t q)
{
    tq_t r;
    r.w = q.w / Q30D;
    r.x = q.x / Q30D;
    r.y = q.y / Q30D;
    r.z = q.z / Q30D;
    return r;
}

/* cos and sin of angle/2 in Q1.30 computed in double (test-side reference). */
static imuq_quat_q30_t axis_rot(double angle, int axis)
{
    const int32_t c = (int32_t)floor(cos(angle / 2.0) * Q30D + 0.5);
    const int32_t s = (int32_t)floor(sin(angle / 2.0) * Q30D + 0.5);
    return qq(c, axis == 0 ? s : 0, axis == 1 ? s : 0, axis == 2 ? s : 0);
}

#define ASSERT_NEAR_I32(tol, e, a) TEST_ASSERT_DOUBLE_WITHIN((double)(tol), (double)(e), (double)(a))

/* ---- algebra ----------------------------------------------------------------------------- */

static void test_mul_IdentityIsNeutralExactly(void)
{
    const imuq_quat_q30_t q = qq(123456789, -987654321, 55555555, -1);
    const imuq_quat_q30_t l = imuq_quat_mul_q30(imuq_quat_identity_q30(), q);
    const imuq_quat_q30_t r = imuq_quat_mul_q30(q, imuq_quat_identity_q30());
    TEST_ASSERT_EQUAL_MEMORY(&q, &l, sizeof q);
    TEST_ASSERT_EQUAL_MEMORY(&q, &r, sizeof q);
}

static void test_mul_IsNotCommutativeAndFollowsHamilton(void)
{
    /* i j = k, j i = -k */
    const imuq_quat_q30_t i = qq(0, ONE, 0, 0);
    const imuq_quat_q30_t j = qq(0, 0, ONE, 0);
    const imuq_quat_q30_t ij = imuq_quat_mul_q30(i, j);
    const imuq_quat_q30_t ji = imuq_quat_mul_q30(j, i);
    TEST_ASSERT_EQUAL_INT(ONE, ij.z);
    TEST_ASSERT_EQUAL_INT(-ONE, ji.z);
    TEST_ASSERT_EQUAL_INT(0, ij.w);
}

static void test_mul_ExtremeComponentsSaturate(void)
{
    const imuq_quat_q30_t m = qq(INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN);
    const imuq_quat_q30_t p = imuq_quat_mul_q30(m, m); /* w = 4 - 12 = -8, x = y = z = 8 */
    TEST_ASSERT_EQUAL_INT(INT32_MIN, p.w);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, p.x);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, p.y);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, p.z);
}

static void test_conjAddSubScaleDot_SaturateAndAreExact(void)
{
    const imuq_quat_q30_t q = qq(1, INT32_MIN, 5, -7);
    const imuq_quat_q30_t c = imuq_quat_conj_q30(q);
    const imuq_quat_q30_t big = qq(INT32_MAX, INT32_MIN, 1, -1);
    const imuq_quat_q30_t s = imuq_quat_add_q30(big, big);
    const imuq_quat_q30_t d = imuq_quat_sub_q30(big, qq(-1, 1, 0, 0));
    const imuq_quat_q30_t h = imuq_quat_scale_q30(qq(ONE, -ONE, 2, 3), ONE / 2);
    TEST_ASSERT_EQUAL_INT(1, c.w);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, c.x);
    TEST_ASSERT_EQUAL_INT(-5, c.y);
    TEST_ASSERT_EQUAL_INT(7, c.z);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, s.w);
    TEST_ASSERT_EQUAL_INT(INT32_MIN, s.x);
    TEST_ASSERT_EQUAL_INT(2, s.y);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, d.w);
    TEST_ASSERT_EQUAL_INT(INT32_MIN, d.x);
    TEST_ASSERT_EQUAL_INT(ONE / 2, h.w);
    TEST_ASSERT_EQUAL_INT(-ONE / 2, h.x);
    TEST_ASSERT_EQUAL_INT(1, h.y);
    TEST_ASSERT_EQUAL_INT(2, h.z); /* 1.5 rounds up */
    TEST_ASSERT_EQUAL_INT(ONE, imuq_quat_norm_sq_q30(imuq_quat_identity_q30()));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, imuq_quat_norm_sq_q30(qq(INT32_MIN, INT32_MIN, 0, 0)));
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_dot_q30(qq(0, ONE, 0, 0), qq(0, 0, ONE, 0)));
}

static void test_errorTable_Mul(void) { check_op("imuq_quat_mul_q30"); }

/* ---- normalise --------------------------------------------------------------------------- */

static void test_normalize_ZeroQuaternion_ReturnsIdentityAndError(void)
{
    imuq_quat_q30_t o = qq(1, 2, 3, 4);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_normalize_q30(qq(0, 0, 0, 0), &o));
    TEST_ASSERT_EQUAL_INT(ONE, o.w);
    TEST_ASSERT_EQUAL_INT(0, o.x + o.y + o.z);
}

static void test_normalize_OneLsbAndMinimumComponentsGiveUnitAxes(void)
{
    imuq_quat_q30_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(qq(0, 0, 0, 1), &o));
    TEST_ASSERT_EQUAL_INT(ONE, o.z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(qq(0, INT32_MIN, 0, 0), &o));
    TEST_ASSERT_EQUAL_INT(-ONE, o.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_normalize_q30(qq(INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN), &o));
    TEST_ASSERT_EQUAL_INT(-ONE / 2, o.w);
    TEST_ASSERT_EQUAL_INT(-ONE / 2, o.z);
}

static void test_errorTable_Normalize(void) { check_op("imuq_quat_normalize_q30"); }
static void test_errorTable_NormalizeUnitNorm(void) { check_op("imuq_quat_normalize_q30: | |q|-1 |"); }

static void test_errorTable_MillionProductsKeepUnitNorm(void)
{
    /* 10 x N_RANDOM = 10^6 steps on the host */
    check_op("mul + normalize chain, 10 n steps");
}

/* ---- rotation ---------------------------------------------------------------------------- */

static void test_rotate_QuarterTurnAboutZMapsXToY(void)
{
    const imuq_quat_q30_t q = axis_rot(1.5707963267948966, 2);
    const imuq_vec3_q30_t x = {ONE, 0, 0};
    const imuq_vec3_q30_t y = imuq_quat_rotate_q30(q, x);
    const imuq_vec3_q30_t back = imuq_quat_rotate_inv_q30(q, y);
    ASSERT_NEAR_I32(2, 0, y.x);
    ASSERT_NEAR_I32(2, ONE, y.y);
    ASSERT_NEAR_I32(2, 0, y.z);
    ASSERT_NEAR_I32(3, ONE, back.x);
    ASSERT_NEAR_I32(3, 0, back.y);
}

static void test_rotate_ZeroQuaternionLeavesVectorUnchanged(void)
{
    const imuq_vec3_q16_t v = {INT32_MIN, 5, INT32_MAX};
    const imuq_vec3_q16_t o = imuq_quat_rotate_q16(qq(0, 0, 0, 0), v);
    TEST_ASSERT_EQUAL_INT(v.x, o.x);
    TEST_ASSERT_EQUAL_INT(v.y, o.y);
    TEST_ASSERT_EQUAL_INT(v.z, o.z);
}

static void test_rotateQ16_LargeGravityVectorKeepsItsLength(void)
{
    /* 9.80665 m/s^2 along z, tilted 30 degrees about x: (0, -4.9033, 8.4928) */
    const imuq_quat_q30_t q = axis_rot(0.5235987755982988, 0);
    const imuq_vec3_q16_t g = {0, 0, 642688}; /* 9.80664 in Q15.16 */
    const imuq_vec3_q16_t o = imuq_quat_rotate_q16(q, g);
    ASSERT_NEAR_I32(1, 0, o.x);
    ASSERT_NEAR_I32(1.5, -321344.0, o.y);
    ASSERT_NEAR_I32(1.5, 556584.97, o.z);
    /* inverse rotation back */
    {
        const imuq_vec3_q16_t b = imuq_quat_rotate_inv_q16(q, o);
        ASSERT_NEAR_I32(2, 642688, b.z);
    }
}

static void test_errorTable_Rotate(void) { check_op("imuq_quat_rotate_q30"); }
static void test_errorTable_RotateInv(void) { check_op("imuq_quat_rotate_inv_q30"); }
static void test_errorTable_RotateQ16(void) { check_op("imuq_quat_rotate_q16"); }

/* ---- integration --------------------------------------------------------------------- */

static void test_integrate_ConstantRateReachesExactAngle(void)
{
    /* 1 rad/s about z for 1000 steps of 1 ms: a rotation of exactly 1 rad */
    imuq_quat_q30_t q = imuq_quat_identity_q30();
    const imuq_vec3_q25_t w = {0, 0, IMUQ_RATE_Q25_ONE};
    const imuq_dt_q32_t dt = imuq_dt_from_us_q32(1000u);
    const double dt_s = dt / 4294967296.0;
    int i;
    for (i = 0; i < 1000; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(q, w, dt, &q));
    }
    {
        /* Each step is within 4 LSB per component of the exact step (<= 1.5e-8 rad); at a
         * constant rate the rounding of h = w dt / 2 to Q1.30 repeats (here 0.125 LSB of h,
         * 2.3e-7 rad after 1000 steps), so the bound is 1e-6 rad, not sqrt(1000) steps. */
        const double half = 1000.0 * dt_s / 2.0;
        const tq_t e = {cos(half), 0.0, 0.0, sin(half)};
        TEST_ASSERT_QUAT_WITHIN(1e-6, e, tq(q));
    }
}

static void test_integrate_ZeroDtReturnsNormalisedInput(void)
{
    const imuq_vec3_q25_t w = {INT32_MAX, INT32_MIN, 12345};
    imuq_quat_q30_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(qq(0, 0, 2 * 12345, 0), w, 0u, &o));
    TEST_ASSERT_EQUAL_INT(ONE, o.y);
    TEST_ASSERT_EQUAL_INT(0, o.w);
}

static void test_integrate_ZeroQuaternionIsDegenerate(void)
{
    const imuq_vec3_q25_t w = {1, 2, 3};
    imuq_quat_q30_t o = qq(5, 5, 5, 5);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_integrate_q30(qq(0, 0, 0, 0), w, 1000u, &o));
    TEST_ASSERT_EQUAL_INT(ONE, o.w);
}

static void test_integrate_FullScaleRateOverOneSecondIsAccurate(void)
{
    /* 63.99 rad/s about x for (almost) 1 s: the large-step path (halving and squaring) */
    const imuq_vec3_q25_t w = {INT32_MAX, 0, 0};
    imuq_quat_q30_t o;
    const double ang = (INT32_MAX / 33554432.0) * (UINT32_MAX / 4294967296.0);
    const tq_t e = {cos(ang / 2.0), sin(ang / 2.0), 0.0, 0.0};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(imuq_quat_identity_q30(), w, UINT32_MAX, &o));
    TEST_ASSERT_QUAT_WITHIN(3e-7, e, tq(o));
}

static void test_errorTable_Integrate(void) { check_op("imuq_quat_integrate_q30"); }
static void test_errorTable_IntegrateLargeSteps(void) { check_op("imuq_quat_integrate_q30 (large steps)"); }

/* ---- conversions ----------------------------------------------------------------------- */

static void test_toMat3_IdentityAndDegenerate(void)
{
    imuq_mat3_q30_t m;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_mat3_q30(imuq_quat_identity_q30(), &m));
    TEST_ASSERT_EQUAL_INT(ONE, m.m[0]);
    TEST_ASSERT_EQUAL_INT(ONE, m.m[4]);
    TEST_ASSERT_EQUAL_INT(ONE, m.m[8]);
    TEST_ASSERT_EQUAL_INT(0, m.m[1]);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_to_mat3_q30(qq(0, 0, 0, 0), &m));
    TEST_ASSERT_EQUAL_INT(ONE, m.m[0]);
    TEST_ASSERT_EQUAL_INT(0, m.m[3]);
}

static void test_toEuler_KnownAnglesRoundTrip(void)
{
    imuq_euler_q29_t e;
    imuq_euler_q29_t in;
    imuq_quat_q30_t q;
    in.roll = (int32_t)(0.3 * Q29D);
    in.pitch = (int32_t)(-1.2 * Q29D);
    in.yaw = (int32_t)(2.9 * Q29D);
    q = imuq_quat_from_euler_q30(in);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_q30(q, &e));
    ASSERT_NEAR_I32(1e-8 * Q29D, in.roll, e.roll);
    ASSERT_NEAR_I32(1e-8 * Q29D, in.pitch, e.pitch);
    ASSERT_NEAR_I32(1e-8 * Q29D, in.yaw, e.yaw);
}

static void test_toEuler_GimbalLockPutsRotationInYaw(void)
{
    /* roll 0.4, pitch +90 deg, yaw 1.0: only yaw - roll = 0.6 is observable */
    imuq_euler_q29_t in;
    imuq_euler_q29_t e;
    imuq_quat_q30_t back;
    in.roll = (int32_t)(0.4 * Q29D);
    in.pitch = IMUQ_ANGLE_Q29_HALF_PI;
    in.yaw = (int32_t)(1.0 * Q29D);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_GIMBAL_LOCK, imuq_quat_to_euler_q30(imuq_quat_from_euler_q30(in), &e));
    TEST_ASSERT_EQUAL_INT(0, e.roll);
    ASSERT_NEAR_I32(1e-5 * Q29D, IMUQ_ANGLE_Q29_HALF_PI, e.pitch);
    ASSERT_NEAR_I32(1e-5 * Q29D, 0.6 * Q29D, e.yaw);
    /* the returned angles describe the same rotation */
    back = imuq_quat_from_euler_q30(e);
    TEST_ASSERT_TRUE(imuq_quat_angle_between_q29(back, imuq_quat_from_euler_q30(in)) < (int32_t)(1e-5 * Q29D));
    /* and at pitch -90 degrees yaw holds yaw + roll */
    in.pitch = -IMUQ_ANGLE_Q29_HALF_PI;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_GIMBAL_LOCK, imuq_quat_to_euler_q30(imuq_quat_from_euler_q30(in), &e));
    ASSERT_NEAR_I32(1e-5 * Q29D, 1.4 * Q29D, e.yaw);
}

static void test_toEuler_ZeroQuaternionIsDegenerate(void)
{
    imuq_euler_q29_t e;
    e.roll = 1;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_to_euler_q30(qq(0, 0, 0, 0), &e));
    TEST_ASSERT_EQUAL_INT(0, e.roll);
    TEST_ASSERT_EQUAL_INT(0, e.pitch);
    TEST_ASSERT_EQUAL_INT(0, e.yaw);
}

static void test_fromAxisAngle_HalfTurnAndZeroAxis(void)
{
    const imuq_vec3_q30_t ax = {7, 0, 0};
    const imuq_vec3_q30_t zero = {0, 0, 0};
    imuq_quat_q30_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_q30(ax, IMUQ_ANGLE_Q29_PI, &o));
    ASSERT_NEAR_I32(1, 0, o.w);
    ASSERT_NEAR_I32(1, ONE, o.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_from_axis_angle_q30(zero, 1000, &o));
    TEST_ASSERT_EQUAL_INT(ONE, o.w);
}

static void test_errorTable_ToMat3(void) { check_op("imuq_quat_to_mat3_q30"); }
static void test_errorTable_ToEuler(void) { check_op("imuq_quat_to_euler_q30"); }
static void test_errorTable_FromEuler(void) { check_op("imuq_quat_from_euler_q30"); }
static void test_errorTable_FromAxisAngle(void) { check_op("imuq_quat_from_axis_angle_q30"); }

/* ---- comparison, interpolation, two vectors -------------------------------------------- */

static void test_angleBetween_NegatedIsZeroAndZeroInputIsZero(void)
{
    const imuq_quat_q30_t q = qq(ONE / 2, -ONE / 2, ONE / 2, ONE / 2);
    const imuq_quat_q30_t n = qq(-ONE / 2, ONE / 2, -ONE / 2, -ONE / 2);
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_angle_between_q29(q, n));
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_angle_between_q29(q, qq(0, 0, 0, 0)));
    ASSERT_NEAR_I32(2, IMUQ_ANGLE_Q29_PI, imuq_quat_angle_between_q29(imuq_quat_identity_q30(), qq(0, 0, 0, ONE)));
}

static void test_canonical_ForcesPositiveScalarAndSaturates(void)
{
    const imuq_quat_q30_t a = imuq_quat_canonical_q30(qq(-1, 2, -3, 4));
    const imuq_quat_q30_t b = imuq_quat_canonical_q30(qq(0, 0, -5, 1));
    const imuq_quat_q30_t c = imuq_quat_canonical_q30(qq(INT32_MIN, 0, 0, 0));
    const imuq_quat_q30_t d = imuq_quat_canonical_q30(qq(0, 3, -4, 0));
    TEST_ASSERT_EQUAL_INT(1, a.w);
    TEST_ASSERT_EQUAL_INT(-2, a.x);
    TEST_ASSERT_EQUAL_INT(5, b.y);
    TEST_ASSERT_EQUAL_INT(-1, b.z);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, c.w);
    TEST_ASSERT_EQUAL_INT(3, d.x);
    TEST_ASSERT_EQUAL_INT(-4, d.y);
}

static void test_nlerp_EndpointsAndShortestPath(void)
{
    const imuq_quat_q30_t a = axis_rot(0.2, 1);
    const imuq_quat_q30_t b = axis_rot(1.0, 1);
    const imuq_quat_q30_t nb = qq(-b.w, -b.x, -b.y, -b.z);
    imuq_quat_q30_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(a, nb, 0, &o));
    TEST_ASSERT_QUAT_WITHIN(1e-8, tq(a), tq(o));
    TEST_ASSERT_TRUE(o.w > 0); /* stays on a's side */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(a, nb, ONE, &o));
    TEST_ASSERT_QUAT_WITHIN(1e-8, tq(b), tq(o));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_nlerp_q30(a, qq(0, 0, 0, 0), 5, &o));
    TEST_ASSERT_EQUAL_INT(ONE, o.w);
}

static void test_slerp_HalfwayHasHalfTheAngleAndClampsT(void)
{
    const imuq_quat_q30_t a = imuq_quat_identity_q30();
    const imuq_quat_q30_t b = axis_rot(2.0, 2);
    imuq_quat_q30_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a, b, ONE / 4, &o));
    TEST_ASSERT_QUAT_WITHIN(2e-8, tq(axis_rot(0.5, 2)), tq(o));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a, b, INT32_MAX, &o)); /* t > 1 -> 1 */
    TEST_ASSERT_QUAT_WITHIN(2e-8, tq(b), tq(o));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_slerp_q30(qq(0, 0, 0, 0), b, 0, &o));
}

static void test_fromTwoVectors_AntiparallelIsHalfTurnAboutPerpendicularAxis(void)
{
    const imuq_vec3_q30_t u = {ONE / 3, ONE / 2, -ONE / 5};
    const imuq_vec3_q30_t v = {-2 * (ONE / 3), -ONE, 2 * (ONE / 5)};
    imuq_quat_q30_t q;
    imuq_vec3_q30_t ru;
    imuq_vec3_q30_t un;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_q30(u, v, &q));
    ASSERT_NEAR_I32(1, 0, q.w);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(u, &un));
    ru = imuq_quat_rotate_q30(q, un);
    ASSERT_NEAR_I32(8, -un.x, ru.x);
    ASSERT_NEAR_I32(8, -un.y, ru.y);
    ASSERT_NEAR_I32(8, -un.z, ru.z);
}

static void test_fromTwoVectors_ParallelIsIdentityAndZeroIsDegenerate(void)
{
    const imuq_vec3_q30_t u = {3, -4, 12};
    const imuq_vec3_q30_t v = {3 * 1048576, -4 * 1048576, 12 * 1048576};
    const imuq_vec3_q30_t z = {0, 0, 0};
    imuq_quat_q30_t q;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_q30(u, v, &q));
    ASSERT_NEAR_I32(1, ONE, q.w);
    ASSERT_NEAR_I32(1, 0, q.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_from_two_vectors_q30(u, z, &q));
    TEST_ASSERT_EQUAL_INT(ONE, q.w);
}

static void test_errorTable_AngleBetween(void) { check_op("imuq_quat_angle_between_q29"); }
static void test_errorTable_Nlerp(void) { check_op("imuq_quat_nlerp_q30"); }
static void test_errorTable_Slerp(void) { check_op("imuq_quat_slerp_q30"); }
static void test_errorTable_FromTwoVectors(void) { check_op("imuq_quat_from_two_vectors_q30"); }


/* ---- committed reference vectors (test/gen/gen_fixed_ref.py, mpmath 50 digits) --------- */

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static double wrap_pi(double d)
{
    while (d > 3.14159265358979323846) {
        d -= 6.28318530717958647692;
    }
    while (d < -3.14159265358979323846) {
        d += 6.28318530717958647692;
    }
    return d;
}

static void test_referenceVectors_TrigWithinDocumentedErrors(void)
{
    size_t i;
    for (i = 0u; i < N_OF(k_ref_sincos); ++i) {
        int32_t s;
        int32_t c;
        imuq_sincos_q30(k_ref_sincos[i].a, &s, &c);
        TEST_ASSERT_DOUBLE_WITHIN(2.0, k_ref_sincos[i].s, s); /* <= 2 LSB */
        TEST_ASSERT_DOUBLE_WITHIN(2.0, k_ref_sincos[i].c, c);
    }
    for (i = 0u; i < N_OF(k_ref_atan2); ++i) {
        const double got = imuq_atan2_q29(k_ref_atan2[i].y, k_ref_atan2[i].x) / Q29D;
        TEST_ASSERT_DOUBLE_WITHIN(2e-8, 0.0, wrap_pi(got - k_ref_atan2[i].rad));
    }
    for (i = 0u; i < N_OF(k_ref_asin); ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(2e-8, k_ref_asin[i].rad, imuq_asin_q29(k_ref_asin[i].x) / Q29D);
    }
    for (i = 0u; i < N_OF(k_ref_rsqrt); ++i) {
        const double r = k_ref_rsqrt[i].r > 2147483647.0 ? 2147483647.0 : k_ref_rsqrt[i].r;
        TEST_ASSERT_DOUBLE_WITHIN(1.0, r, imuq_rsqrt_q30(k_ref_rsqrt[i].x));
    }
}

static void test_referenceVectors_QuaternionOpsWithinDocumentedErrors(void)
{
    size_t i;
    unsigned k;
    for (i = 0u; i < N_OF(k_ref_qmul); ++i) {
        const fxr_qmul_t *v = &k_ref_qmul[i];
        const imuq_quat_q30_t r = imuq_quat_mul_q30(qq(v->a[0], v->a[1], v->a[2], v->a[3]),
                                                   qq(v->b[0], v->b[1], v->b[2], v->b[3]));
        const int32_t got[4] = {r.w, r.x, r.y, r.z};
        for (k = 0u; k < 4u; ++k) {
            double e = v->r[k];
            e = e > 2147483647.0 ? 2147483647.0 : (e < -2147483648.0 ? -2147483648.0 : e);
            TEST_ASSERT_DOUBLE_WITHIN(0.5 + 1e-6, e, got[k]);
        }
    }
    for (i = 0u; i < N_OF(k_ref_qnorm); ++i) {
        const fxr_qnorm_t *v = &k_ref_qnorm[i];
        imuq_quat_q30_t r;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(qq(v->q[0], v->q[1], v->q[2], v->q[3]), &r));
        TEST_ASSERT_DOUBLE_WITHIN(1.0, v->r[0], r.w);
        TEST_ASSERT_DOUBLE_WITHIN(1.0, v->r[1], r.x);
        TEST_ASSERT_DOUBLE_WITHIN(1.0, v->r[2], r.y);
        TEST_ASSERT_DOUBLE_WITHIN(1.0, v->r[3], r.z);
    }
    for (i = 0u; i < N_OF(k_ref_integ); ++i) {
        const fxr_integ_t *v = &k_ref_integ[i];
        imuq_vec3_q25_t w;
        imuq_quat_q30_t r;
        /* the small-step series path: 4 LSB; large steps (halving and squaring): 128 LSB */
        const double h = fabs((double)v->w[0]) + fabs((double)v->w[1]) + fabs((double)v->w[2]);
        const double tol = h / 33554432.0 * v->dt / 4294967296.0 / 2.0 > 0.5 ? 128.0 : 4.0;
        w.x = v->w[0];
        w.y = v->w[1];
        w.z = v->w[2];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(qq(v->q[0], v->q[1], v->q[2], v->q[3]), w, v->dt, &r));
        TEST_ASSERT_DOUBLE_WITHIN(tol, v->r[0], r.w);
        TEST_ASSERT_DOUBLE_WITHIN(tol, v->r[1], r.x);
        TEST_ASSERT_DOUBLE_WITHIN(tol, v->r[2], r.y);
        TEST_ASSERT_DOUBLE_WITHIN(tol, v->r[3], r.z);
    }
    for (i = 0u; i < N_OF(k_ref_euler); ++i) {
        const fxr_euler_t *v = &k_ref_euler[i];
        imuq_euler_q29_t e;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_q30(qq(v->q[0], v->q[1], v->q[2], v->q[3]), &e));
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, 0.0, wrap_pi(e.roll / Q29D - v->roll));
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, 0.0, wrap_pi(e.pitch / Q29D - v->pitch));
        TEST_ASSERT_DOUBLE_WITHIN(1e-7, 0.0, wrap_pi(e.yaw / Q29D - v->yaw));
    }
}

int main(void)
{
    imuq_test_begin("test_quat_q30");
    RUN_TEST(test_mul_IdentityIsNeutralExactly);
    RUN_TEST(test_mul_IsNotCommutativeAndFollowsHamilton);
    RUN_TEST(test_mul_ExtremeComponentsSaturate);
    RUN_TEST(test_conjAddSubScaleDot_SaturateAndAreExact);
    RUN_TEST(test_errorTable_Mul);
    RUN_TEST(test_normalize_ZeroQuaternion_ReturnsIdentityAndError);
    RUN_TEST(test_normalize_OneLsbAndMinimumComponentsGiveUnitAxes);
    RUN_TEST(test_errorTable_Normalize);
    RUN_TEST(test_errorTable_NormalizeUnitNorm);
    RUN_TEST(test_errorTable_MillionProductsKeepUnitNorm);
    RUN_TEST(test_rotate_QuarterTurnAboutZMapsXToY);
    RUN_TEST(test_rotate_ZeroQuaternionLeavesVectorUnchanged);
    RUN_TEST(test_rotateQ16_LargeGravityVectorKeepsItsLength);
    RUN_TEST(test_errorTable_Rotate);
    RUN_TEST(test_errorTable_RotateInv);
    RUN_TEST(test_errorTable_RotateQ16);
    RUN_TEST(test_integrate_ConstantRateReachesExactAngle);
    RUN_TEST(test_integrate_ZeroDtReturnsNormalisedInput);
    RUN_TEST(test_integrate_ZeroQuaternionIsDegenerate);
    RUN_TEST(test_integrate_FullScaleRateOverOneSecondIsAccurate);
    RUN_TEST(test_errorTable_Integrate);
    RUN_TEST(test_errorTable_IntegrateLargeSteps);
    RUN_TEST(test_toMat3_IdentityAndDegenerate);
    RUN_TEST(test_toEuler_KnownAnglesRoundTrip);
    RUN_TEST(test_toEuler_GimbalLockPutsRotationInYaw);
    RUN_TEST(test_toEuler_ZeroQuaternionIsDegenerate);
    RUN_TEST(test_fromAxisAngle_HalfTurnAndZeroAxis);
    RUN_TEST(test_errorTable_ToMat3);
    RUN_TEST(test_errorTable_ToEuler);
    RUN_TEST(test_errorTable_FromEuler);
    RUN_TEST(test_errorTable_FromAxisAngle);
    RUN_TEST(test_angleBetween_NegatedIsZeroAndZeroInputIsZero);
    RUN_TEST(test_canonical_ForcesPositiveScalarAndSaturates);
    RUN_TEST(test_nlerp_EndpointsAndShortestPath);
    RUN_TEST(test_slerp_HalfwayHasHalfTheAngleAndClampsT);
    RUN_TEST(test_fromTwoVectors_AntiparallelIsHalfTurnAboutPerpendicularAxis);
    RUN_TEST(test_fromTwoVectors_ParallelIsIdentityAndZeroIsDegenerate);
    RUN_TEST(test_errorTable_AngleBetween);
    RUN_TEST(test_errorTable_Nlerp);
    RUN_TEST(test_errorTable_Slerp);
    RUN_TEST(test_errorTable_FromTwoVectors);
    RUN_TEST(test_referenceVectors_TrigWithinDocumentedErrors);
    RUN_TEST(test_referenceVectors_QuaternionOpsWithinDocumentedErrors);
    return imuq_test_end();
}
