/* Tests of convert_f32: rotation matrices (Shepperd), axis-angle, Euler ZYX with the gimbal
 * lock rule, tilt from gravity in the three earth frames, and the frame-change quaternions.
 * Reference vectors: test/ref/core_ref.h (test/gen/gen_core_ref.c); properties over 10,000
 * random inputs with fixed seeds; degenerate input (zero, NaN, Inf, NULL). */
#include <float.h>
#include <math.h>

#include "util/core_test_util.h"
#include "ref/core_ref.h"

void setUp(void) {}
void tearDown(void) {}

#define PI_D 3.14159265358979323846
#define HALF_PI_D 1.57079632679489661923
/* pi rounded to float (3.14159274, just above pi): the bound of the documented (-pi, pi] */
#define IMUQ_PI_F_TEST 3.14159265358979323846f

static double maxd(double a, double b) { return a > b ? a : b; }

static void assert_identity(imuq_quat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)q.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.z);
}

static void assert_identity_matrix(const imuq_mat3_f32_t *m)
{
    int i;
    for (i = 0; i < 9; ++i) {
        TEST_ASSERT_FLOAT_WITHIN(0.0, (i % 4 == 0) ? 1.0 : 0.0, (double)m->m[i]);
    }
}

static imuq_mat3_f32_t mat_at(const float *p)
{
    imuq_mat3_f32_t m;
    int i;
    for (i = 0; i < 9; ++i) {
        m.m[i] = p[i];
    }
    return m;
}

/* ZYX angles -> rotation, in double, as the product of three axis rotations */
static void euler_to_quat_d(double roll, double pitch, double yaw, double q[4])
{
    const double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
    const double cp = cos(0.5 * pitch), sp = sin(0.5 * pitch);
    const double cy = cos(0.5 * yaw), sy = sin(0.5 * yaw);
    /* qz(yaw) qy(pitch) = (cy cp, -sy sp, cy sp, sy cp); then (x) qx(roll) */
    const double a[4] = {cy * cp, -sy * sp, cy * sp, sy * cp};
    q[0] = a[0] * cr - a[1] * sr;
    q[1] = a[0] * sr + a[1] * cr;
    q[2] = a[2] * cr + a[3] * sr;
    q[3] = a[3] * cr - a[2] * sr;
}

static double euler_rot_angle(imuq_euler_f32_t e, imuq_quat_f32_t q)
{
    double d[4];
    const double a[4] = {(double)q.w, (double)q.x, (double)q.y, (double)q.z};
    euler_to_quat_d((double)e.roll, (double)e.pitch, (double)e.yaw, d);
    return imuq_test_quat_angle(d, a);
}

static double wrap_d(double a)
{
    while (a > PI_D) {
        a -= 2.0 * PI_D;
    }
    while (a <= -PI_D) {
        a += 2.0 * PI_D;
    }
    return a;
}

/* ==== reference vectors ===================================================================== */

static void test_toMat3_MatchesReference(void)
{
    int i;
    int k;
    for (i = 0; i < CORE_REF_QUAT_TO_MAT3_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_to_mat3[i];
        const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(quat_at(r->in));
        for (k = 0; k < 9; ++k) {
            check_row("quat_to_mat3", i, k, 6.0 * F32_EPS, r->out[k], (double)m.m[k]);
        }
    }
}

/* Rows exercise all four Shepperd branches (trace largest, then each diagonal element). */
static void test_fromMat3_MatchesReferenceInEveryBranch(void)
{
    int i;
    for (i = 0; i < CORE_REF_QUAT_FROM_MAT3_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_from_mat3[i];
        const imuq_mat3_f32_t m = mat_at(r->in);
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&m, &q));
        TEST_ASSERT_TRUE(q.w >= 0.0f);
        check_quat_row("quat_from_mat3", i, 4.0 * F32_EPS, r->out, q);
    }
}

static void test_axisAngle_MatchesReferenceBothWays(void)
{
    int i;
    for (i = 0; i < CORE_REF_QUAT_FROM_AXIS_ANGLE_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_from_axis_angle[i];
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(vec_at(r->in), r->in[3], &q));
        check_quat_row("quat_from_axis_angle", i, 3.0 * F32_EPS, r->out, q);
    }
    for (i = 0; i < CORE_REF_QUAT_TO_AXIS_ANGLE_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_to_axis_angle[i];
        imuq_vec3_f32_t axis;
        float angle;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(quat_at(r->in), &axis, &angle));
        /* the axis is ill-conditioned as sin(angle / 2) -> 0: allow eps / sin(angle / 2) */
        check_vec_row("quat_to_axis_angle", i, 4.0 * F32_EPS / sin(0.5 * r->out[3]), r->out, axis);
        check_row("quat_to_axis_angle", i, 3, 4.0 * F32_EPS * (1.0 + r->out[3]), r->out[3],
                  (double)angle);
    }
}

static void test_euler_MatchesReferenceBothWays(void)
{
    int i;
    for (i = 0; i < CORE_REF_QUAT_FROM_EULER_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_from_euler[i];
        imuq_euler_f32_t e;
        e.roll = r->in[0];
        e.pitch = r->in[1];
        e.yaw = r->in[2];
        check_quat_row("quat_from_euler", i, 4.0 * F32_EPS, r->out, imuq_quat_from_euler_f32(e));
    }
    /* |pitch| < 80 deg in these rows: roll and yaw are conditioned by 1 / cos(pitch) <= 5.8 */
    for (i = 0; i < CORE_REF_QUAT_TO_EULER_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_to_euler[i];
        imuq_euler_f32_t e;
        const double c = 1.0 / cos(r->out[1]);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_f32(quat_at(r->in), &e));
        check_row("quat_to_euler", i, 0, 8.0 * F32_EPS * c, 0.0, wrap_d((double)e.roll - r->out[0]));
        check_row("quat_to_euler", i, 1, 8.0 * F32_EPS, r->out[1], (double)e.pitch);
        check_row("quat_to_euler", i, 2, 8.0 * F32_EPS * c, 0.0, wrap_d((double)e.yaw - r->out[2]));
    }
}

static void test_fromGravity_MatchesReferenceInAllFrames(void)
{
    int i;
    for (i = 0; i < CORE_REF_QUAT_FROM_GRAVITY_N; ++i) {
        const core_ref_row_t *r = &core_ref_quat_from_gravity[i];
        imuq_quat_f32_t q;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_gravity_f32(
                                           vec_at(r->in), (imuq_earth_frame_t)(int)r->in[3], &q));
        check_rot_row("quat_from_gravity", i, 6.0 * F32_EPS, r->out, q);
    }
}

/* ==== matrices ================================================================================ */

/* The property: rotating by q equals multiplying by its matrix, to 1e-6 relative. */
static void test_rotate_RandomInputs_EqualsMatrixProduct(void)
{
    rng_t g = rng_seed(0xC0417E01ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t q = rng_unit_quat(&g);
        const imuq_vec3_f32_t v = rng_vec(&g, pow(10.0, 3.0 * rng_u(&g)));
        const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q);
        const imuq_vec3_f32_t a = imuq_quat_rotate_f32(q, v);
        const imuq_vec3_f32_t b = imuq_mat3_mul_vec3_f32(&m, v);
        const double bd[3] = {(double)b.x, (double)b.y, (double)b.z};
        worst = maxd(worst, vdist_d(a, bd) / vnorm_d(v));
    }
    report_max("|rotate(q, v) - M(q) v| / |v|", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* M M^T = I and det M = +1 (within float rounding), for unit and non-unit q. */
static void test_toMat3_RandomQuaternions_IsOrthonormalWithDetOne(void)
{
    rng_t g = rng_seed(0xC0417E02ULL);
    double worst = 0.0;
    int i;
    int r;
    int c;
    int k;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t q = imuq_quat_scale_f32(rng_unit_quat(&g), rng_range(&g, 0.1, 10.0));
        const imuq_mat3_f32_t mf = imuq_quat_to_mat3_f32(q);
        double m[9];
        double det;
        for (k = 0; k < 9; ++k) {
            m[k] = (double)mf.m[k];
        }
        for (r = 0; r < 3; ++r) {
            for (c = 0; c < 3; ++c) {
                const double d = m[3 * r] * m[3 * c] + m[3 * r + 1] * m[3 * c + 1] +
                                 m[3 * r + 2] * m[3 * c + 2];
                worst = maxd(worst, fabs(d - (r == c ? 1.0 : 0.0)));
            }
        }
        det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
              m[2] * (m[3] * m[7] - m[4] * m[6]);
        worst = maxd(worst, fabs(det - 1.0));
    }
    /* 6 eps: each entry carries ~2-3 roundings and a row product adds two entries' errors.
     * Scaling by 2 / |u|^2 instead of 2 (removing the normalisation's own length error) is
     * what keeps the maximum at ~5.2 eps; with a plain 2 it reaches ~7.9 eps. */
    report_max("|M M^T - I|, |det M - 1|", worst, 6.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(6.0 * F32_EPS, 0.0, worst);
}

/* q -> matrix -> q returns the rotation to 1e-6 rad (issue 2), and w >= 0. */
static void test_mat3_RandomQuaternions_RoundTrip(void)
{
    rng_t g = rng_seed(0xC0417E03ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t q = rng_unit_quat(&g);
        const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q);
        imuq_quat_f32_t back;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&m, &back));
        TEST_ASSERT_TRUE(back.w >= 0.0f);
        TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(back));
        worst = maxd(worst, qangle_d(q, back));
    }
    report_max("q -> matrix -> q (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* Half turns about x, y and z (trace -1: the trace branch alone would divide by ~0) and
 * half turns about diagonals. */
static void test_fromMat3_HalfTurns_AreExact(void)
{
    static const float half_x[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    static const float half_y[9] = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
    static const float half_z[9] = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
    static const float half_xy[9] = {0, 1, 0, 1, 0, 0, 0, 0, -1}; /* about (1,1,0)/sqrt2 */
    const imuq_mat3_f32_t mx = mat_at(half_x);
    const imuq_mat3_f32_t my = mat_at(half_y);
    const imuq_mat3_f32_t mz = mat_at(half_z);
    const imuq_mat3_f32_t mxy = mat_at(half_xy);
    imuq_quat_f32_t q;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&mx, &q));
    TEST_ASSERT_QUAT_WITHIN(0.0, quat4(0.0f, 1.0f, 0.0f, 0.0f), q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&my, &q));
    TEST_ASSERT_QUAT_WITHIN(0.0, quat4(0.0f, 0.0f, 1.0f, 0.0f), q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&mz, &q));
    TEST_ASSERT_QUAT_WITHIN(0.0, quat4(0.0f, 0.0f, 0.0f, 1.0f), q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&mxy, &q));
    TEST_ASSERT_QUAT_WITHIN(2.0 * F32_EPS, quat4(0.0f, 0.70710678f, 0.70710678f, 0.0f), q);
}

/* Rotation matrix of the unit quaternion q (double), times s, rounded to float. */
static imuq_mat3_f32_t scaled_mat_of_quat_d(const double q[4], double s)
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double r[9] = {1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
                         2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
                         2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)};
    imuq_mat3_f32_t m;
    int i;
    for (i = 0; i < 9; ++i) {
        m.m[i] = to_f32(s * r[i]);
    }
    return m;
}

/* Angle (rad) between the float result and the double quaternion q. */
static double angle_to_d(const double q[4], imuq_quat_f32_t a)
{
    const double da[4] = {(double)a.w, (double)a.x, (double)a.y, (double)a.z};
    return imuq_test_quat_angle(q, da);
}

/* s R gives the rotation of R for any scale s > 0 (Shepperd's 4 w^2 = 1 + trace holds only for
 * s = 1): FLT_MAX R with R = 120 deg about (1, 2, 3)/sqrt(14) came out 2.78 deg off,
 * 1.01 (FLT_MAX / 4) R with R from ZYX (30, 20, 10) deg 12.3 deg off. */
static void test_fromMat3_ScaledRotation_GivesTheRotationOfR(void)
{
    const double n = sqrt(14.0);
    const double h = PI_D / 3.0; /* half of 120 deg */
    const double q1[4] = {cos(h), sin(h) / n, 2.0 * sin(h) / n, 3.0 * sin(h) / n};
    double q2[4];
    rng_t g = rng_seed(0x5CA1EDULL);
    double worst = 0.0;
    imuq_mat3_f32_t m;
    imuq_quat_f32_t q;
    int i;
    euler_to_quat_d(10.0 * PI_D / 180.0, 20.0 * PI_D / 180.0, 30.0 * PI_D / 180.0, q2);
    m = scaled_mat_of_quat_d(q1, (double)FLT_MAX);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&m, &q));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, angle_to_d(q1, q));
    m = scaled_mat_of_quat_d(q2, 1.01 * (double)FLT_MAX / 4.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&m, &q));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, angle_to_d(q2, q));
    /* random rotations, scales 2^-120 .. 2^127 (subnormal entries excluded: they lose digits) */
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t qr = rng_unit_quat(&g);
        const double qrd[4] = {(double)qr.w, (double)qr.x, (double)qr.y, (double)qr.z};
        const double s = ldexp(1.0 + 0.5 * (rng_u(&g) + 1.0), (int)(123.5 * rng_u(&g)) + 3);
        m = scaled_mat_of_quat_d(qrd, s < (double)FLT_MAX ? s : (double)FLT_MAX);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&m, &q));
        worst = maxd(worst, angle_to_d(qrd, q));
    }
    report_max("s R -> q, random R and s (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

static void test_fromMat3_NonFiniteOrNull_ReturnsErrorAndIdentity(void)
{
    static const float ident[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    imuq_mat3_f32_t m = mat_at(ident);
    imuq_quat_f32_t q = quat4(0.0f, 1.0f, 0.0f, 0.0f);
    m.m[5] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_from_mat3_f32(&m, &q));
    assert_identity(q);
    m.m[5] = -INFINITY;
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_from_mat3_f32(&m, &q));
    assert_identity(q);
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_mat3_f32(NULL, &q));
    assert_identity(q);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_mat3_f32(&m, NULL));
}

/* A finite matrix that is not a rotation (here all zeros) still gives a unit quaternion. */
static void test_fromMat3_ZeroMatrix_GivesUnitQuaternion(void)
{
    imuq_mat3_f32_t m;
    imuq_quat_f32_t q;
    int i;
    for (i = 0; i < 9; ++i) {
        m.m[i] = 0.0f;
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&m, &q));
    TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(q));
}

static void test_toMat3_ZeroOrNonFinite_IsIdentityMatrix(void)
{
    imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(quat4(0.0f, 0.0f, 0.0f, 0.0f));
    assert_identity_matrix(&m);
    m = imuq_quat_to_mat3_f32(quat4(NAN, 0.0f, 0.0f, 0.0f));
    assert_identity_matrix(&m);
    m = imuq_quat_to_mat3_f32(quat4(1.0f, INFINITY, 0.0f, 0.0f));
    assert_identity_matrix(&m);
}

static void test_mat3MulVec3_NullMatrix_GivesZero(void)
{
    const imuq_vec3_f32_t v = imuq_mat3_mul_vec3_f32(NULL, vec3(1.0f, 2.0f, 3.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, vnorm_d(v));
}

/* ==== axis-angle ============================================================================= */

/* q -> axis-angle -> q to 1e-6 rad; the angle is in [0, pi] and the axis is unit. */
static void test_axisAngle_RandomQuaternions_RoundTrip(void)
{
    rng_t g = rng_seed(0xC0417E10ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_quat_f32_t q = rng_unit_quat(&g);
        imuq_vec3_f32_t axis;
        float angle;
        imuq_quat_f32_t back;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(q, &axis, &angle));
        TEST_ASSERT_TRUE(angle >= 0.0f && (double)angle <= PI_D + 2.0 * F32_EPS);
        TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, vnorm_d(axis));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(axis, angle, &back));
        worst = maxd(worst, qangle_d(q, back));
    }
    report_max("q -> axis-angle -> q (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* Stable at tiny angles (1e-7 rad keeps its relative accuracy) and at pi. */
static void test_toAxisAngle_TinyAndHalfTurnAngles_AreAccurate(void)
{
    imuq_vec3_f32_t axis;
    float angle;
    imuq_quat_f32_t q;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(vec3(0.0f, 0.0f, 2.0f), 1e-7f, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(q, &axis, &angle));
    TEST_ASSERT_FLOAT_WITHIN(1e-7 * 2.0 * F32_EPS, 1e-7, (double)angle);
    TEST_ASSERT_FLOAT_WITHIN(F32_EPS, 1.0, (double)axis.z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(quat4(0.0f, 0.0f, -1.0f, 0.0f),
                                                               &axis, &angle));
    TEST_ASSERT_FLOAT_WITHIN(F32_EPS, PI_D, (double)angle);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)axis.y); /* canonical sign: y positive */
    /* pi - 1e-6 rad */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(vec3(1.0f, 0.0f, 0.0f),
                                                                 (float)(PI_D - 1e-6), &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(q, &axis, &angle));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, PI_D - 1e-6, (double)angle);
}

static void test_toAxisAngle_IdentityHasAxisXAndZeroAngle(void)
{
    imuq_vec3_f32_t axis;
    float angle = 5.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(quat4(-3.0f, 0.0f, 0.0f, 0.0f),
                                                               &axis, &angle));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)angle);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)axis.x);
}

static void test_toAxisAngle_BadInput_ReturnsErrorAxisXAngleZero(void)
{
    imuq_vec3_f32_t axis = vec3(0.0f, 5.0f, 0.0f);
    float angle = 5.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_to_axis_angle_f32(quat4(0.0f, 0.0f, 0.0f, 0.0f), &axis, &angle));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)axis.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)angle);
    angle = 5.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_to_axis_angle_f32(quat4(NAN, 0.0f, 0.0f, 0.0f), &axis, &angle));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)angle);
    angle = 5.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_to_axis_angle_f32(quat4(1.0f, 0.0f, 0.0f, 0.0f), NULL, &angle));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)angle);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_to_axis_angle_f32(quat4(1.0f, 0.0f, 0.0f, 0.0f), &axis, NULL));
}

static void test_fromAxisAngle_BadInput_ReturnsErrorAndIdentity(void)
{
    imuq_quat_f32_t q = quat4(0.0f, 1.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_axis_angle_f32(vec3(0.0f, 0.0f, 0.0f), 1.0f, &q));
    assert_identity(q);
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_axis_angle_f32(vec3(NAN, 0.0f, 0.0f), 1.0f, &q));
    assert_identity(q);
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_axis_angle_f32(vec3(1.0f, 0.0f, 0.0f), INFINITY, &q));
    assert_identity(q);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_axis_angle_f32(vec3(1.0f, 0.0f, 0.0f), 1.0f, NULL));
}

/* ==== Euler ZYX ============================================================================== */

/* Convention: R = Rz(yaw) Ry(pitch) Rx(roll). Pure yaw of +90 deg maps sensor x to earth y;
 * pure pitch of +90 deg maps sensor x to earth -z (nose down in a z-up frame: z x y = -x). */
static void test_fromEuler_SingleAxisAngles_FollowZYXConvention(void)
{
    imuq_euler_f32_t e = {0.0f, 0.0f, 1.5707963f};
    imuq_vec3_f32_t v = imuq_quat_rotate_f32(imuq_quat_from_euler_f32(e), vec3(1.0f, 0.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 1.0, (double)v.y);
    e.yaw = 0.0f;
    e.pitch = 1.5707963f;
    v = imuq_quat_rotate_f32(imuq_quat_from_euler_f32(e), vec3(1.0f, 0.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, -1.0, (double)v.z);
    e.pitch = 0.0f;
    e.roll = 1.5707963f;
    v = imuq_quat_rotate_f32(imuq_quat_from_euler_f32(e), vec3(0.0f, 1.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 1.0, (double)v.z);
}

/* q -> Euler -> q to 1e-6 rad over random orientations with |pitch| up to 89.9 deg (issue 2:
 * "away from gimbal lock"); the angles lie in their documented ranges. */
static void test_euler_RandomQuaternions_RoundTrip(void)
{
    rng_t g = rng_seed(0xC0417E20ULL);
    double worst = 0.0;
    double worst_d = 0.0;
    int n = 0;
    while (n < PROP_N) {
        const imuq_quat_f32_t q = rng_unit_quat(&g);
        imuq_euler_f32_t e;
        const imuq_status_t st = imuq_quat_to_euler_f32(q, &e);
        if (fabs((double)e.pitch) > HALF_PI_D - 1.745e-3) {
            continue; /* within 0.1 deg of the lock: tested separately */
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, st);
        TEST_ASSERT_TRUE(e.roll > -IMUQ_PI_F_TEST && e.roll <= IMUQ_PI_F_TEST);
        TEST_ASSERT_TRUE(e.yaw > -IMUQ_PI_F_TEST && e.yaw <= IMUQ_PI_F_TEST);
        worst_d = maxd(worst_d, euler_rot_angle(e, q));
        worst = maxd(worst, qangle_d(q, imuq_quat_from_euler_f32(e)));
        ++n;
    }
    /* the angles themselves (rebuilt in double) and the float round trip through from_euler */
    report_max("q -> Euler angles, rebuilt in double (rad)", worst_d, 1e-6);
    report_max("q -> Euler -> q, float from_euler (rad)", worst, 1e-6);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst_d);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst);
}

/* Euler -> q -> Euler for |pitch| < 60 deg: the angles themselves come back to
 * 8 eps / cos(pitch) <= 1.9e-6 rad (roll and yaw are conditioned by 1 / cos(pitch)). */
static void test_euler_RandomAngles_RoundTripAwayFromLock(void)
{
    rng_t g = rng_seed(0xC0417E21ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_euler_f32_t e;
        imuq_euler_f32_t back;
        double c;
        e.roll = rng_range(&g, -PI_D + 1e-3, PI_D - 1e-3);
        e.pitch = rng_range(&g, -PI_D / 3.0, PI_D / 3.0);
        e.yaw = rng_range(&g, -PI_D + 1e-3, PI_D - 1e-3);
        c = cos((double)e.pitch);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_f32(imuq_quat_from_euler_f32(e), &back));
        worst = maxd(worst, fabs(wrap_d((double)back.roll - (double)e.roll)) * c);
        worst = maxd(worst, fabs((double)back.pitch - (double)e.pitch));
        worst = maxd(worst, fabs(wrap_d((double)back.yaw - (double)e.yaw)) * c);
    }
    report_max("Euler -> q -> Euler, angle error * cos(pitch) (rad)", worst, 8.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.0, worst);
}

/* Exactly at pitch = +/-90 deg: IMUQ_INFO_GIMBAL_LOCK, roll = 0, pitch = +/-pi/2, the whole
 * rotation about the vertical in yaw (yaw - roll at +90, yaw + roll at -90), and the
 * angles rebuild q to 1e-6 rad. */
static void test_toEuler_AtGimbalLock_ReportsLockWithRollZero(void)
{
    rng_t g = rng_seed(0xC0417E22ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const double sign = (i % 2 == 0) ? 1.0 : -1.0;
        const double roll = (double)rng_range(&g, -PI_D, PI_D);
        const double yaw = (double)rng_range(&g, -PI_D, PI_D);
        double qd4[4];
        imuq_quat_f32_t q;
        imuq_euler_f32_t e;
        euler_to_quat_d(roll, sign * HALF_PI_D, yaw, qd4);
        q = quat4(to_f32(qd4[0]), to_f32(qd4[1]), to_f32(qd4[2]), to_f32(qd4[3]));
        TEST_ASSERT_EQUAL_INT(IMUQ_INFO_GIMBAL_LOCK, imuq_quat_to_euler_f32(q, &e));
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)e.roll);
        TEST_ASSERT_FLOAT_WITHIN(F32_EPS, sign * HALF_PI_D, (double)e.pitch);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.0, wrap_d((double)e.yaw - (yaw - sign * roll)));
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, euler_rot_angle(e, q));
    }
}

/* Inside the locked band (|pitch| > pi/2 - ~1.4e-5 rad) the lock is reported and the rebuilt
 * rotation is within the documented 4 B < 4e-5 rad; just outside it the split is regular and
 * the round trip holds to 1e-6 rad. */
static void test_toEuler_NearGimbalLock_BandEdgesBehaveAsDocumented(void)
{
    rng_t g = rng_seed(0xC0417E23ULL);
    int i;
    for (i = 0; i < 2000; ++i) {
        const double sign = (i % 2 == 0) ? 1.0 : -1.0;
        const double roll = (double)rng_range(&g, -PI_D, PI_D);
        const double yaw = (double)rng_range(&g, -PI_D, PI_D);
        double qd4[4];
        imuq_quat_f32_t q;
        imuq_euler_f32_t e;
        /* 5e-6 rad from the pole: inside the band */
        euler_to_quat_d(roll, sign * (HALF_PI_D - 5e-6), yaw, qd4);
        q = quat4(to_f32(qd4[0]), to_f32(qd4[1]), to_f32(qd4[2]), to_f32(qd4[3]));
        TEST_ASSERT_EQUAL_INT(IMUQ_INFO_GIMBAL_LOCK, imuq_quat_to_euler_f32(q, &e));
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)e.roll);
        TEST_ASSERT_FLOAT_WITHIN(4e-5, 0.0, euler_rot_angle(e, q));
        /* 1e-3 rad from the pole: outside */
        euler_to_quat_d(roll, sign * (HALF_PI_D - 1e-3), yaw, qd4);
        q = quat4(to_f32(qd4[0]), to_f32(qd4[1]), to_f32(qd4[2]), to_f32(qd4[3]));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_f32(q, &e));
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, euler_rot_angle(e, q));
        TEST_ASSERT_FLOAT_WITHIN(1e-5, sign * (HALF_PI_D - 1e-3), (double)e.pitch);
    }
}

static void test_toEuler_BadInput_ReturnsErrorAndZeroAngles(void)
{
    imuq_euler_f32_t e = {1.0f, 1.0f, 1.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_to_euler_f32(quat4(0.0f, 0.0f, 0.0f, 0.0f), &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)e.roll + (double)e.pitch + (double)e.yaw);
    e.roll = 1.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_to_euler_f32(quat4(1.0f, 0.0f, NAN, 0.0f), &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)e.roll);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_euler_f32(quat4(1.0f, 0.0f, 0.0f, 0.0f), NULL));
}

static void test_fromEuler_NonFiniteAngle_ReturnsIdentity(void)
{
    imuq_euler_f32_t e = {0.1f, NAN, 0.2f};
    assert_identity(imuq_quat_from_euler_f32(e));
    e.pitch = 0.0f;
    e.yaw = -INFINITY;
    assert_identity(imuq_quat_from_euler_f32(e));
}

/* ==== tilt from gravity ======================================================================= */

/* At rest the accelerometer measures the specific force, which points UP: +z in ENU and NWU,
 * -z in NED. The tilt quaternion maps the measured direction onto it, and has zero yaw. */
static void test_fromGravity_RandomAccelerations_MapOntoUpWithZeroYaw(void)
{
    static const imuq_earth_frame_t frames[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};
    rng_t g = rng_seed(0xC0417E30ULL);
    double worst = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const imuq_earth_frame_t f = frames[i % 3];
        const double up = (f == IMUQ_EARTH_NED) ? -1.0 : 1.0;
        const imuq_vec3_f32_t a = rng_vec(&g, 20.0);
        const double n = vnorm_d(a);
        imuq_quat_f32_t q;
        imuq_euler_f32_t e;
        double r[3];
        if (n < 1e-3) {
            continue;
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_gravity_f32(a, f, &q));
        TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(q));
        qrot_d(q, a, r);
        worst = maxd(worst, sqrt(r[0] * r[0] + r[1] * r[1]) / n + fabs(r[2] / n - up));
        /* zero ZYX yaw: the sensor x axis, in earth coordinates (cos y cos p, sin y cos p,
         * -sin p), has no earth-y component (checked this way, not through to_euler, whose
         * yaw is conditioned by 1 / cos(pitch)) */
        qrot_d(q, vec3(1.0f, 0.0f, 0.0f), r);
        TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, r[1]);
        /* and to_euler agrees where it is well conditioned */
        if (imuq_quat_to_euler_f32(q, &e) == IMUQ_OK && cos((double)e.pitch) > 0.1) {
            TEST_ASSERT_FLOAT_WITHIN(40.0 * F32_EPS, 0.0, (double)e.yaw);
        }
    }
    report_max("|R(q) acc^ - up|", worst, 6.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(6.0 * F32_EPS, 0.0, worst);
}

static void test_fromGravity_LevelSensorAtRest_IsIdentityInEveryFrame(void)
{
    imuq_quat_f32_t q;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_from_gravity_f32(vec3(0.0f, 0.0f, 9.81f), IMUQ_EARTH_ENU, &q));
    assert_identity(q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_from_gravity_f32(vec3(0.0f, 0.0f, 9.81f), IMUQ_EARTH_NWU, &q));
    assert_identity(q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_from_gravity_f32(vec3(0.0f, 0.0f, -9.81f), IMUQ_EARTH_NED, &q));
    assert_identity(q);
}

/* Upside down (z-up frame, acc = -z): a half turn in roll, never a NaN. Along +x: pitch
 * -90 deg with roll 0 (sensor x points up). */
static void test_fromGravity_UpsideDownAndVerticalX_AreHandled(void)
{
    imuq_quat_f32_t q;
    imuq_euler_f32_t e;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_from_gravity_f32(vec3(0.0f, -0.0f, -9.81f), IMUQ_EARTH_ENU, &q));
    TEST_ASSERT_QUAT_WITHIN(2.0 * F32_EPS, quat4(0.0f, 1.0f, 0.0f, 0.0f), q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_from_gravity_f32(vec3(9.81f, 0.0f, 0.0f), IMUQ_EARTH_ENU, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_GIMBAL_LOCK, imuq_quat_to_euler_f32(q, &e));
    TEST_ASSERT_FLOAT_WITHIN(F32_EPS, -HALF_PI_D, (double)e.pitch);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)e.roll);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, (double)e.yaw);
}

/* The same physical tilt in NED and ENU differs only by the frame change. */
static void test_fromGravity_NedAndEnuAgreeThroughTheFrameChange(void)
{
    rng_t g = rng_seed(0xC0417E31ULL);
    int i;
    for (i = 0; i < 1000; ++i) {
        const imuq_vec3_f32_t a = rng_dir(&g);
        imuq_quat_f32_t q_enu;
        imuq_quat_f32_t q_ned;
        imuq_quat_f32_t c;
        imuq_vec3_f32_t up_enu;
        imuq_vec3_f32_t up_ned;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_gravity_f32(a, IMUQ_EARTH_ENU, &q_enu));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_gravity_f32(a, IMUQ_EARTH_NED, &q_ned));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_earth_frame_f32(IMUQ_EARTH_ENU, IMUQ_EARTH_NED, &c));
        /* the measured up direction, mapped into ENU, then to NED, equals NED's up */
        up_enu = imuq_quat_rotate_f32(q_enu, a);
        up_ned = imuq_quat_rotate_f32(c, up_enu);
        TEST_ASSERT_FLOAT_WITHIN(6.0 * F32_EPS, (double)imuq_quat_rotate_f32(q_ned, a).z,
                                 (double)up_ned.z);
    }
}

static void test_fromGravity_BadInput_ReturnsErrorAndIdentity(void)
{
    imuq_quat_f32_t q = quat4(0.0f, 1.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_gravity_f32(vec3(0.0f, 0.0f, 0.0f), IMUQ_EARTH_ENU, &q));
    assert_identity(q);
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_gravity_f32(vec3(0.0f, NAN, 9.8f), IMUQ_EARTH_NED, &q));
    assert_identity(q);
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_gravity_f32(vec3(INFINITY, 0.0f, 9.8f), IMUQ_EARTH_NWU, &q));
    assert_identity(q);
    q.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_quat_from_gravity_f32(vec3(0.0f, 0.0f, 9.8f),
                                                                     (imuq_earth_frame_t)7, &q));
    assert_identity(q);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_gravity_f32(vec3(0.0f, 0.0f, 9.8f), IMUQ_EARTH_ENU, NULL));
}

/* ==== earth frames ============================================================================ */

/* East, north and up expressed in each frame, mapped by the frame-change quaternions. */
static void test_earthFrame_MapsEastNorthUpBetweenEveryPair(void)
{
    /* rows: ENU, NED, NWU; columns: east, north, up in that frame's coordinates */
    static const float axes[3][3][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
    int from;
    int to;
    int k;
    for (from = 0; from < 3; ++from) {
        for (to = 0; to < 3; ++to) {
            imuq_quat_f32_t q;
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_earth_frame_f32((imuq_earth_frame_t)from,
                                                                     (imuq_earth_frame_t)to, &q));
            TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(q));
            for (k = 0; k < 3; ++k) {
                const imuq_vec3_f32_t v = imuq_quat_rotate_f32(q, vec_at(axes[from][k]));
                TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, (double)axes[to][k][0], (double)v.x);
                TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, (double)axes[to][k][1], (double)v.y);
                TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, (double)axes[to][k][2], (double)v.z);
            }
        }
    }
}

/* Re-expressing an orientation: q_S->NED = q_ENU->NED (x) q_S->ENU maps sensor vectors to the
 * same physical directions. */
static void test_earthFrame_ReexpressesAnOrientation(void)
{
    rng_t g = rng_seed(0xC0417E40ULL);
    imuq_quat_f32_t c;
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_earth_frame_f32(IMUQ_EARTH_NWU, IMUQ_EARTH_NED, &c));
    for (i = 0; i < 1000; ++i) {
        const imuq_quat_f32_t q_nwu = rng_unit_quat(&g);
        const imuq_quat_f32_t q_ned = imuq_quat_mul_f32(c, q_nwu);
        const imuq_vec3_f32_t v = rng_vec(&g, 1.0);
        const imuq_vec3_f32_t a = imuq_quat_rotate_f32(q_nwu, v); /* NWU coordinates */
        const imuq_vec3_f32_t b = imuq_quat_rotate_f32(q_ned, v); /* NED coordinates */
        /* NWU (n, w, u) -> NED (n, -w, -u) */
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, (double)a.x, (double)b.x);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, -(double)a.y, (double)b.y);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, -(double)a.z, (double)b.z);
    }
}

static void test_earthFrame_BadFrameOrNull_ReturnsError(void)
{
    imuq_quat_f32_t q = quat4(0.0f, 1.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE,
                          imuq_quat_earth_frame_f32((imuq_earth_frame_t)3, IMUQ_EARTH_ENU, &q));
    assert_identity(q);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE,
                          imuq_quat_earth_frame_f32(IMUQ_EARTH_NED, (imuq_earth_frame_t)-1, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_earth_frame_f32(IMUQ_EARTH_NED, IMUQ_EARTH_ENU, NULL));
}

int main(void)
{
    imuq_test_begin("test_convert_f32");
    RUN_TEST(test_toMat3_MatchesReference);
    RUN_TEST(test_fromMat3_MatchesReferenceInEveryBranch);
    RUN_TEST(test_axisAngle_MatchesReferenceBothWays);
    RUN_TEST(test_euler_MatchesReferenceBothWays);
    RUN_TEST(test_fromGravity_MatchesReferenceInAllFrames);
    RUN_TEST(test_rotate_RandomInputs_EqualsMatrixProduct);
    RUN_TEST(test_toMat3_RandomQuaternions_IsOrthonormalWithDetOne);
    RUN_TEST(test_mat3_RandomQuaternions_RoundTrip);
    RUN_TEST(test_fromMat3_HalfTurns_AreExact);
    RUN_TEST(test_fromMat3_ScaledRotation_GivesTheRotationOfR);
    RUN_TEST(test_fromMat3_NonFiniteOrNull_ReturnsErrorAndIdentity);
    RUN_TEST(test_fromMat3_ZeroMatrix_GivesUnitQuaternion);
    RUN_TEST(test_toMat3_ZeroOrNonFinite_IsIdentityMatrix);
    RUN_TEST(test_mat3MulVec3_NullMatrix_GivesZero);
    RUN_TEST(test_axisAngle_RandomQuaternions_RoundTrip);
    RUN_TEST(test_toAxisAngle_TinyAndHalfTurnAngles_AreAccurate);
    RUN_TEST(test_toAxisAngle_IdentityHasAxisXAndZeroAngle);
    RUN_TEST(test_toAxisAngle_BadInput_ReturnsErrorAxisXAngleZero);
    RUN_TEST(test_fromAxisAngle_BadInput_ReturnsErrorAndIdentity);
    RUN_TEST(test_fromEuler_SingleAxisAngles_FollowZYXConvention);
    RUN_TEST(test_euler_RandomQuaternions_RoundTrip);
    RUN_TEST(test_euler_RandomAngles_RoundTripAwayFromLock);
    RUN_TEST(test_toEuler_AtGimbalLock_ReportsLockWithRollZero);
    RUN_TEST(test_toEuler_NearGimbalLock_BandEdgesBehaveAsDocumented);
    RUN_TEST(test_toEuler_BadInput_ReturnsErrorAndZeroAngles);
    RUN_TEST(test_fromEuler_NonFiniteAngle_ReturnsIdentity);
    RUN_TEST(test_fromGravity_RandomAccelerations_MapOntoUpWithZeroYaw);
    RUN_TEST(test_fromGravity_LevelSensorAtRest_IsIdentityInEveryFrame);
    RUN_TEST(test_fromGravity_UpsideDownAndVerticalX_AreHandled);
    RUN_TEST(test_fromGravity_NedAndEnuAgreeThroughTheFrameChange);
    RUN_TEST(test_fromGravity_BadInput_ReturnsErrorAndIdentity);
    RUN_TEST(test_earthFrame_MapsEastNorthUpBetweenEveryPair);
    RUN_TEST(test_earthFrame_ReexpressesAnOrientation);
    RUN_TEST(test_earthFrame_BadFrameOrNull_ReturnsError);
    return imuq_test_end();
}
