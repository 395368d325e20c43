/* Tests of dualquat_f32 (issue 3): against double-precision 4x4-matrix references
 * (test/ref/dualquat_ref.h from test/gen/gen_dualquat_ref.c), properties over 10,000 random
 * poses with fixed seeds, the worked example of docs/dual-quaternions.md (printed), and the
 * documented statuses for degenerate input. */
#include <float.h>
#include <math.h>

#include "util/core_test_util.h"
#include "ref/dualquat_ref.h"

void setUp(void) {}
void tearDown(void) {}

#define PI_D 3.14159265358979323846

static double maxd(double a, double b) { return a > b ? a : b; }

/* ---- double-precision rigid transforms (row-major 3x4: R | t) -------------------------------- */
typedef struct {
    double m[12];
} m34d;

static m34d m34_from_pose(imuq_quat_f32_t qf, imuq_vec3_f32_t tf)
{
    const qd_t q0 = qd(qf);
    const double n = qnorm_d(qf);
    const double w = q0.w / n, x = q0.x / n, y = q0.y / n, z = q0.z / n;
    m34d r;
    r.m[0] = 1 - 2 * (y * y + z * z);
    r.m[1] = 2 * (x * y - w * z);
    r.m[2] = 2 * (x * z + w * y);
    r.m[4] = 2 * (x * y + w * z);
    r.m[5] = 1 - 2 * (x * x + z * z);
    r.m[6] = 2 * (y * z - w * x);
    r.m[8] = 2 * (x * z - w * y);
    r.m[9] = 2 * (y * z + w * x);
    r.m[10] = 1 - 2 * (x * x + y * y);
    r.m[3] = (double)tf.x;
    r.m[7] = (double)tf.y;
    r.m[11] = (double)tf.z;
    return r;
}

static m34d m34_mul(const m34d *a, const m34d *b)
{
    m34d r;
    int i;
    int j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 4; ++j) {
            r.m[4 * i + j] = a->m[4 * i] * b->m[j] + a->m[4 * i + 1] * b->m[4 + j] +
                             a->m[4 * i + 2] * b->m[8 + j] + (j == 3 ? a->m[4 * i + 3] : 0.0);
        }
    }
    return r;
}

static void m34_apply(const m34d *a, imuq_vec3_f32_t pf, double out[3])
{
    const vd_t p = vd(pf);
    int i;
    for (i = 0; i < 3; ++i) {
        out[i] = a->m[4 * i] * p.x + a->m[4 * i + 1] * p.y + a->m[4 * i + 2] * p.z + a->m[4 * i + 3];
    }
}

/* max |M(dq) - e| over the rotation entries and over the translation entries */
static void compare_m34(imuq_dualquat_f32_t dq, const double *e, double *rot_err, double *trans_err)
{
    imuq_mat34_f32_t m;
    int k;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_mat34_f32(dq, &m));
    *rot_err = 0.0;
    *trans_err = 0.0;
    for (k = 0; k < 12; ++k) {
        const double d = fabs((double)m.m[k] - e[k]);
        if (k % 4 == 3) {
            *trans_err = maxd(*trans_err, d);
        } else {
            *rot_err = maxd(*rot_err, d);
        }
    }
}

static double tnorm3(const double *e) { return sqrt(e[3] * e[3] + e[7] * e[7] + e[11] * e[11]); }

static imuq_dualquat_f32_t pose_at(const float *p)
{
    imuq_dualquat_f32_t dq;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(quat_at(p), vec_at(p + 4), &dq));
    return dq;
}

static imuq_dualquat_f32_t rng_pose(rng_t *g, double tscale, imuq_quat_f32_t *q, imuq_vec3_f32_t *t)
{
    imuq_dualquat_f32_t dq;
    *q = rng_unit_quat(g);
    *t = rng_vec(g, tscale);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(*q, *t, &dq));
    return dq;
}

static void assert_dq_identity(imuq_dualquat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)q.real.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.real.x + (double)q.real.y + (double)q.real.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.dual.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)q.dual.x + (double)q.dual.y + (double)q.dual.z);
}

/* distance of two dual quaternions as transforms: rotation angle and translation difference */
static void dq_distance(imuq_dualquat_f32_t a, imuq_dualquat_f32_t b, double *ang, double *dt)
{
    imuq_quat_f32_t ra;
    imuq_quat_f32_t rb;
    imuq_vec3_f32_t ta;
    imuq_vec3_f32_t tb;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(a, &ra, &ta));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(b, &rb, &tb));
    *ang = qangle_d(ra, rb);
    {
        const double d[3] = {(double)tb.x, (double)tb.y, (double)tb.z};
        *dt = vdist_d(ta, d);
    }
}

/* ==== worked example (docs/dual-quaternions.md) ================================================ */

/* Rotation of 90 deg about z, then translation t = (1, 2, 3): the numbers of the document. */
static void test_workedExample_MatchesTheDocumentAndPrintsIt(void)
{
    const float c = 0.70710678f;
    const imuq_quat_f32_t rot = {c, 0.0f, 0.0f, c};
    const imuq_vec3_f32_t t = {1.0f, 2.0f, 3.0f};
    const imuq_vec3_f32_t p = {1.0f, 0.0f, 0.0f};
    imuq_dualquat_f32_t dq;
    imuq_vec3_f32_t pp;
    imuq_vec3_f32_t te;
    imuq_screw_f32_t s;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(rot, t, &dq));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(dq, p, &pp));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(dq, &s));
    te = imuq_dualquat_translation_f32(dq);
    imuq_test_printf("  worked example: q_r = (%.8f, %.8f, %.8f, %.8f)\n", (double)dq.real.w,
                     (double)dq.real.x, (double)dq.real.y, (double)dq.real.z);
    imuq_test_printf("  worked example: q_d = (%.8f, %.8f, %.8f, %.8f)\n", (double)dq.dual.w,
                     (double)dq.dual.x, (double)dq.dual.y, (double)dq.dual.z);
    imuq_test_printf("  worked example: t = 2 q_d q_r* = (%.6f, %.6f, %.6f)\n", (double)te.x,
                     (double)te.y, (double)te.z);
    imuq_test_printf("  worked example: p = (1, 0, 0) -> (%.6f, %.6f, %.6f)\n", (double)pp.x,
                     (double)pp.y, (double)pp.z);
    imuq_test_printf("  worked example: screw angle %.6f rad, disp %.6f, axis (%.6f, %.6f, %.6f),"
                     " moment (%.6f, %.6f, %.6f)\n",
                     (double)s.angle_rad, (double)s.disp, (double)s.axis.x, (double)s.axis.y,
                     (double)s.axis.z, (double)s.moment.x, (double)s.moment.y, (double)s.moment.z);
    /* q_d = 1/2 (0, t) q_r = (-3c, 3c, c, 3c) / 2 */
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, -1.5 * sqrt(0.5), (double)dq.dual.w);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 1.5 * sqrt(0.5), (double)dq.dual.x);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 0.5 * sqrt(0.5), (double)dq.dual.y);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 1.5 * sqrt(0.5), (double)dq.dual.z);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 1.0, (double)pp.x);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 3.0, (double)pp.y);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 3.0, (double)pp.z);
    /* screw: 90 deg about z through (-0.5, 1.5, 0), 3 along z */
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, PI_D / 2.0, (double)s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 3.0, (double)s.disp);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 1.0, (double)s.axis.z);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 1.5, (double)s.moment.x);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.5, (double)s.moment.y);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.0, (double)s.moment.z);
}

/* ==== against the double 4x4-matrix references ================================================ */

/* Rotation entries within 8 eps, translation entries within 8 eps (1 + |t|). */
static void test_fromRotTrans_MatchesMatrixReference(void)
{
    int i;
    for (i = 0; i < DQ_REF_POSE_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_pose[i];
        double er;
        double et;
        compare_m34(pose_at(r->in), r->out, &er, &et);
        check_row("pose rotation", i, 0, 8.0 * F32_EPS, 0.0, er);
        check_row("pose translation", i, 0, 8.0 * F32_EPS * (1.0 + tnorm3(r->out)), 0.0, et);
    }
}

static void test_mul_MatchesMatrixProductReference(void)
{
    int i;
    for (i = 0; i < DQ_REF_COMPOSE_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_compose[i];
        const double ta = vnorm_d(vec_at(r->in + 4));
        const double tb = vnorm_d(vec_at(r->in + 11));
        double er;
        double et;
        compare_m34(imuq_dualquat_mul_f32(pose_at(r->in), pose_at(r->in + 7)), r->out, &er, &et);
        check_row("compose rotation", i, 0, 12.0 * F32_EPS, 0.0, er);
        check_row("compose translation", i, 0, 12.0 * F32_EPS * (1.0 + ta + tb), 0.0, et);
    }
}

static void test_inverse_MatchesRigidInverseReference(void)
{
    int i;
    for (i = 0; i < DQ_REF_INVERT_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_invert[i];
        imuq_dualquat_f32_t inv;
        double er;
        double et;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_inverse_f32(pose_at(r->in), &inv));
        compare_m34(inv, r->out, &er, &et);
        check_row("invert rotation", i, 0, 8.0 * F32_EPS, 0.0, er);
        check_row("invert translation", i, 0, 12.0 * F32_EPS * (1.0 + tnorm3(r->out)), 0.0, et);
    }
}

static void test_transformPointAndDir_MatchMatrixReference(void)
{
    int i;
    for (i = 0; i < DQ_REF_TRANSFORM_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_transform[i];
        const imuq_dualquat_f32_t dq = pose_at(r->in);
        const imuq_vec3_f32_t p = vec_at(r->in + 7);
        const double scale = 1.0 + vnorm_d(p) + vnorm_d(vec_at(r->in + 4));
        imuq_vec3_f32_t out;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(dq, p, &out));
        check_vec_row("transform point", i, 8.0 * F32_EPS * scale, r->out, out);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_dir_f32(dq, p, &out));
        check_vec_row("transform direction", i, 8.0 * F32_EPS * (1.0 + vnorm_d(p)), r->out + 3, out);
    }
}

/* Screw parameters against Chasles' decomposition of the matrix (point on the axis from a
 * linear solve). The axis is conditioned by 1 / sin(angle) near a half turn and the moment
 * (distance of the axis) by |t| / sin(angle / 2); tolerances scale with both. */
static void test_toScrew_MatchesChaslesReference(void)
{
    int i;
    for (i = 0; i < DQ_REF_SCREW_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_screw[i];
        const double t = vnorm_d(vec_at(r->in + 4));
        const double sa = sin(r->out[0]);
        const double sh = sin(0.5 * r->out[0]);
        imuq_screw_f32_t s;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(pose_at(r->in), &s));
        check_row("screw angle", i, 0, 4.0 * F32_EPS, r->out[0], (double)s.angle_rad);
        check_row("screw disp", i, 0, 16.0 * F32_EPS * (1.0 + t) / sa, r->out[1], (double)s.disp);
        check_vec_row("screw axis", i, 8.0 * F32_EPS / sa, r->out + 2, s.axis);
        check_vec_row("screw moment", i, 16.0 * F32_EPS * (1.0 + t) / (sa * sh), r->out + 5,
                      s.moment);
    }
}

/* ScLERP against A (A^-1 B)^tau computed on matrices along the screw: rows include tau = 0.5
 * (the midpoint), 0, 1, relative rotations of 1e-3 and 1e-5 rad (near identity) and a pure
 * translation. */
static void test_sclerp_MatchesScrewReferenceIncludingMidpoint(void)
{
    int i;
    for (i = 0; i < DQ_REF_SCLERP_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_sclerp[i];
        const double scale = 1.0 + vnorm_d(vec_at(r->in + 4)) + vnorm_d(vec_at(r->in + 11));
        imuq_dualquat_f32_t m;
        double er;
        double et;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(pose_at(r->in), pose_at(r->in + 7),
                                                                r->in[14], &m));
        compare_m34(m, r->out, &er, &et);
        check_row("sclerp rotation", i, 0, 12.0 * F32_EPS, 0.0, er);
        check_row("sclerp translation", i, 0, 24.0 * F32_EPS * scale, 0.0, et);
    }
}

static void test_fromMat4_MatchesReference(void)
{
    int i;
    int k;
    for (i = 0; i < DQ_REF_FROM_MAT4_N; ++i) {
        const dq_ref_row_t *r = &dq_ref_from_mat4[i];
        imuq_mat4_f32_t m;
        imuq_dualquat_f32_t dq;
        imuq_quat_f32_t rot;
        imuq_vec3_f32_t t;
        for (k = 0; k < 16; ++k) {
            m.m[k] = r->in[k];
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat4_f32(&m, &dq));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(dq, &rot, &t));
        check_rot_row("from_mat4 rotation", i, 4.0 * F32_EPS, r->out, rot);
        check_vec_row("from_mat4 translation", i, 4.0 * F32_EPS * (1.0 + vnorm_d(t)), r->out + 4, t);
    }
}

/* ==== properties over 10,000 random poses ======================================================= */

/* construction -> extraction: rotation to 1e-6 rad, translation to 1e-5 relative (issue 3),
 * through to_rot_trans, translation(), the 3x4 matrix and back, and the 4x4 matrix and back. */
static void test_construction_RandomPoses_RoundTrip(void)
{
    rng_t g = rng_seed(0xD0A10001ULL);
    double worst_r = 0.0;
    double worst_t = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t q;
        imuq_vec3_f32_t t;
        const imuq_dualquat_f32_t dq = rng_pose(&g, pow(10.0, 4.0 * rng_u(&g)), &q, &t);
        const double tn = vnorm_d(t);
        const double tt[3] = {(double)t.x, (double)t.y, (double)t.z};
        imuq_quat_f32_t rq;
        imuq_vec3_f32_t rt;
        imuq_mat34_f32_t m34;
        imuq_mat4_f32_t m4;
        imuq_dualquat_f32_t back;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(dq, &rq, &rt));
        worst_r = maxd(worst_r, qangle_d(q, rq));
        worst_t = maxd(worst_t, vdist_d(rt, tt) / tn);
        worst_t = maxd(worst_t, vdist_d(imuq_dualquat_translation_f32(dq), tt) / tn);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_mat34_f32(dq, &m34));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat34_f32(&m34, &back));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(back, &rq, &rt));
        worst_r = maxd(worst_r, qangle_d(q, rq));
        worst_t = maxd(worst_t, vdist_d(rt, tt) / tn);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_mat4_f32(dq, &m4));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat4_f32(&m4, &back));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(back, &rq, &rt));
        worst_r = maxd(worst_r, qangle_d(q, rq));
        worst_t = maxd(worst_t, vdist_d(rt, tt) / tn);
    }
    report_max("construction -> extraction, rotation (rad)", worst_r, 1e-6);
    report_max("construction -> extraction, translation (relative)", worst_t, 1e-5);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst_r);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 0.0, worst_t);
}

/* a (x) b equals the matrix product M(a) M(b) (computed in double from the float poses). */
static void test_mul_RandomPoses_EqualsMatrixProduct(void)
{
    rng_t g = rng_seed(0xD0A10002ULL);
    double worst_r = 0.0;
    double worst_t = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t qa;
        imuq_quat_f32_t qb;
        imuq_vec3_f32_t ta;
        imuq_vec3_f32_t tb;
        const imuq_dualquat_f32_t a = rng_pose(&g, 10.0, &qa, &ta);
        const imuq_dualquat_f32_t b = rng_pose(&g, 10.0, &qb, &tb);
        const m34d ma = m34_from_pose(qa, ta);
        const m34d mb = m34_from_pose(qb, tb);
        const m34d e = m34_mul(&ma, &mb);
        double er;
        double et;
        compare_m34(imuq_dualquat_mul_f32(a, b), e.m, &er, &et);
        worst_r = maxd(worst_r, er);
        worst_t = maxd(worst_t, et / (1.0 + vnorm_d(ta) + vnorm_d(tb)));
    }
    report_max("|M(a b) - M(a) M(b)|, rotation entries", worst_r, 12.0 * F32_EPS);
    report_max("|M(a b) - M(a) M(b)|, translation / (1 + |ta| + |tb|)", worst_t, 12.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(12.0 * F32_EPS, 0.0, worst_r);
    TEST_ASSERT_FLOAT_WITHIN(12.0 * F32_EPS, 0.0, worst_t);
}

/* q q^-1 = q^-1 q = identity (rotation within 8 eps rad, translation within 8 eps (1 + |t|)). */
static void test_inverse_RandomPoses_ComposesToIdentity(void)
{
    rng_t g = rng_seed(0xD0A10003ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t q;
        imuq_vec3_f32_t t;
        const imuq_dualquat_f32_t a = rng_pose(&g, 100.0, &q, &t);
        const double tol_t = 8.0 * F32_EPS * (1.0 + vnorm_d(t));
        imuq_dualquat_f32_t inv;
        double ang;
        double dt;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_inverse_f32(a, &inv));
        dq_distance(imuq_dualquat_mul_f32(a, inv), imuq_dualquat_identity_f32(), &ang, &dt);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.0, ang);
        TEST_ASSERT_FLOAT_WITHIN(tol_t, 0.0, dt);
        dq_distance(imuq_dualquat_mul_f32(inv, a), imuq_dualquat_identity_f32(), &ang, &dt);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.0, ang);
        TEST_ASSERT_FLOAT_WITHIN(tol_t, 0.0, dt);
    }
}

/* transform_point equals the matrix applied to the point (double) and the seed's sandwich
 * formula (1 + eps p') = q (1 + eps p) conj_full(q), evaluated in float. */
static void test_transform_RandomPoses_EqualsMatrixAndSandwich(void)
{
    rng_t g = rng_seed(0xD0A10004ULL);
    double worst_m = 0.0;
    double worst_s = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t q;
        imuq_vec3_f32_t t;
        const imuq_dualquat_f32_t a = rng_pose(&g, 10.0, &q, &t);
        const imuq_vec3_f32_t p = rng_vec(&g, 10.0);
        const m34d m = m34_from_pose(q, t);
        const double scale = 1.0 + vnorm_d(p) + vnorm_d(t);
        imuq_dualquat_f32_t pd;
        imuq_dualquat_f32_t s;
        imuq_vec3_f32_t out;
        double e[3];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(a, p, &out));
        m34_apply(&m, p, e);
        worst_m = maxd(worst_m, vdist_d(out, e) / scale);
        pd.real = imuq_quat_identity_f32();
        pd.dual = quat4(0.0f, p.x, p.y, p.z);
        s = imuq_dualquat_mul_f32(imuq_dualquat_mul_f32(a, pd), imuq_dualquat_conj_full_f32(a));
        worst_s = maxd(worst_s, fabs((double)s.dual.x - (double)out.x) / scale);
        worst_s = maxd(worst_s, fabs((double)s.dual.y - (double)out.y) / scale);
        worst_s = maxd(worst_s, fabs((double)s.dual.z - (double)out.z) / scale);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 1.0, (double)s.real.w);
    }
    report_max("|transform_point - M p| / (1 + |p| + |t|)", worst_m, 8.0 * F32_EPS);
    report_max("|transform_point - q p q_full*| / (1 + |p| + |t|)", worst_s, 16.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS, 0.0, worst_m);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, 0.0, worst_s);
}

/* normalise: random 8-vectors (scales 1e-3 .. 1e3, a dual part with a large component along
 * the real part, |t| up to ~20 after normalisation) end with |q_r| = 1 and q_r . q_d = 0 to
 * 1e-6 absolute (issue 3), and describe the same transform as the input. The orthogonality
 * residual can only be as small as the rounding of q_d's components (it scales with |q_d|),
 * so its figure relative to 1 + |q_d| is printed too. */
static void test_normalize_RandomDualQuaternions_SatisfyBothConstraints(void)
{
    rng_t g = rng_seed(0xD0A10005ULL);
    double worst_n = 0.0;
    double worst_o = 0.0;
    double worst_rel = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        const float scale = to_f32(pow(10.0, 3.0 * rng_u(&g)));
        imuq_dualquat_f32_t q;
        imuq_dualquat_f32_t u;
        imuq_vec3_f32_t p;
        imuq_vec3_f32_t a;
        imuq_vec3_f32_t b;
        qd_t r;
        qd_t d;
        double o;
        q.real = imuq_quat_scale_f32(rng_unit_quat(&g), scale);
        q.dual = quat4(rng_range(&g, -5.0, 5.0), rng_range(&g, -5.0, 5.0), rng_range(&g, -5.0, 5.0),
                       rng_range(&g, -5.0, 5.0));
        q.dual = imuq_quat_scale_f32(q.dual, scale);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_normalize_f32(q, &u));
        r = qd(u.real);
        d = qd(u.dual);
        o = fabs(r.w * d.w + r.x * d.x + r.y * d.y + r.z * d.z);
        worst_n = maxd(worst_n, fabs(qnorm_d(u.real) - 1.0));
        worst_o = maxd(worst_o, o);
        worst_rel = maxd(worst_rel, o / (1.0 + qnorm_d(u.dual)));
        /* the same transform (transform_point projects internally) */
        p = rng_vec(&g, 1.0);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(q, p, &a));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(u, p, &b));
        TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * (1.0 + vnorm_d(a)), (double)a.x, (double)b.x);
        TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * (1.0 + vnorm_d(a)), (double)a.y, (double)b.y);
        TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * (1.0 + vnorm_d(a)), (double)a.z, (double)b.z);
    }
    report_max("||q_r| - 1| after normalize", worst_n, 1e-6);
    report_max("|q_r . q_d| after normalize", worst_o, 1e-6);
    report_max("|q_r . q_d| / (1 + |q_d|) after normalize", worst_rel, 2.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst_n);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst_o);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 0.0, worst_rel);
}

/* A dual part lying almost exactly along the real part (|d_perp| / |d| ~ 1e-14): one or two
 * projections leave rounding noise of ~eps |d| along q_r; normalise must keep projecting
 * (found by the dualquat_f32 fuzz target). */
static void test_normalize_DualPartAlmostAlongRealPart_StillOrthogonal(void)
{
    imuq_dualquat_f32_t q;
    imuq_dualquat_f32_t u;
    q.real = quat4(0x1.90909p+17f, 0x1.90909p+17f, 0x1.90909p+17f, 0x1.21212p-127f);
    q.dual = quat4(0x1.b0b0bp+49f, 0x1.b0b0bp+49f, 0x1.b0b0bp+49f, -0x1.91ap+2f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_normalize_f32(q, &u));
    TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, qnorm_d(u.real));
    TEST_ASSERT_FLOAT_WITHIN(F32_EPS * (1.0 + qnorm_d(u.dual)), 0.0,
                             (double)u.real.w * (double)u.dual.w + (double)u.real.x * (double)u.dual.x +
                                 (double)u.real.y * (double)u.dual.y + (double)u.real.z * (double)u.dual.z);
}

/* ScLERP returns the ends at t = 0 and 1, and its midpoint m is the screw halfway: applying
 * the half step a* m twice gives the whole relative motion a* b. */
static void test_sclerp_RandomPairs_ExactEndsAndHalfwayMidpoint(void)
{
    rng_t g = rng_seed(0xD0A10006ULL);
    double worst_end = 0.0;
    double worst_mid = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t qa;
        imuq_quat_f32_t qb;
        imuq_vec3_f32_t ta;
        imuq_vec3_f32_t tb;
        const imuq_dualquat_f32_t a = rng_pose(&g, 10.0, &qa, &ta);
        const imuq_dualquat_f32_t b = rng_pose(&g, 10.0, &qb, &tb);
        const double scale = 1.0 + vnorm_d(ta) + vnorm_d(tb);
        imuq_dualquat_f32_t s;
        imuq_dualquat_f32_t half;
        imuq_dualquat_f32_t whole;
        double ang;
        double dt;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.0f, &s));
        dq_distance(s, a, &ang, &dt);
        worst_end = maxd(worst_end, maxd(ang, dt / scale));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 1.0f, &s));
        dq_distance(s, b, &ang, &dt);
        worst_end = maxd(worst_end, maxd(ang, dt / scale));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.5f, &s));
        half = imuq_dualquat_mul_f32(imuq_dualquat_conj_quat_f32(a), s);
        whole = imuq_dualquat_mul_f32(imuq_dualquat_conj_quat_f32(a), b);
        dq_distance(imuq_dualquat_mul_f32(half, half), whole, &ang, &dt);
        worst_mid = maxd(worst_mid, maxd(ang, dt / scale));
    }
    report_max("sclerp ends (rad, translation relative)", worst_end, 16.0 * F32_EPS);
    report_max("sclerp midpoint: (a* m)^2 vs a* b", worst_mid, 32.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, 0.0, worst_end);
    TEST_ASSERT_FLOAT_WITHIN(32.0 * F32_EPS, 0.0, worst_mid);
}

/* Constant screw speed: the relative motion a* sclerp(t) has t times the screw angle and
 * t times the displacement of a* b, about the same axis. */
static void test_sclerp_RandomPairs_HasConstantScrewSpeed(void)
{
    rng_t g = rng_seed(0xD0A10007ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t qa;
        imuq_quat_f32_t qb;
        imuq_vec3_f32_t ta;
        imuq_vec3_f32_t tb;
        const imuq_dualquat_f32_t a = rng_pose(&g, 1.0, &qa, &ta);
        const imuq_dualquat_f32_t b = rng_pose(&g, 1.0, &qb, &tb);
        const float t = rng_range(&g, 0.05, 0.95);
        imuq_screw_f32_t whole;
        imuq_screw_f32_t part;
        imuq_dualquat_f32_t s;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(
                                           imuq_dualquat_mul_f32(imuq_dualquat_conj_quat_f32(a), b), &whole));
        if (whole.angle_rad > 3.0f || whole.angle_rad < 0.1f) {
            continue; /* axis ill-conditioned near a half turn; near zero it is a translation */
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, t, &s));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(
                                           imuq_dualquat_mul_f32(imuq_dualquat_conj_quat_f32(a), s), &part));
        TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, (double)t * (double)whole.angle_rad, (double)part.angle_rad);
        TEST_ASSERT_FLOAT_WITHIN(64.0 * F32_EPS / sin(0.5 * (double)part.angle_rad),
                                 (double)t * (double)whole.disp, (double)part.disp);
        TEST_ASSERT_FLOAT_WITHIN(64.0 * F32_EPS / sin(0.5 * (double)part.angle_rad), 1.0,
                                 (double)imuq_vec3_dot_f32(whole.axis, part.axis));
    }
}

/* DLB of one pose (any non-zero weight) returns that pose; of a pose twice (once negated,
 * antipodal) also returns it. */
static void test_dlb_OnePose_ReturnsThatPose(void)
{
    rng_t g = rng_seed(0xD0A10008ULL);
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t q;
        imuq_vec3_f32_t t;
        const imuq_dualquat_f32_t a = rng_pose(&g, 10.0, &q, &t);
        const float w = rng_range(&g, 0.1, 3.0);
        imuq_dualquat_f32_t two[2];
        float ws[2];
        imuq_dualquat_f32_t out;
        double ang;
        double dt;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(&a, &w, 1U, &out));
        dq_distance(out, a, &ang, &dt);
        TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, ang);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * (1.0 + vnorm_d(t)), 0.0, dt);
        two[0] = a;
        two[1] = imuq_dualquat_mul_f32(a, imuq_dualquat_identity_f32());
        two[1].real = imuq_quat_scale_f32(two[1].real, -1.0f);
        two[1].dual = imuq_quat_scale_f32(two[1].dual, -1.0f);
        ws[0] = w;
        ws[1] = 1.0f;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(two, ws, 2U, &out));
        dq_distance(out, a, &ang, &dt);
        TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, ang);
        TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * (1.0 + vnorm_d(t)), 0.0, dt);
    }
}

/* screw -> dual quaternion -> screw and dual quaternion -> screw -> dual quaternion. */
static void test_screw_RandomPoses_RoundTrip(void)
{
    rng_t g = rng_seed(0xD0A10009ULL);
    double worst_r = 0.0;
    double worst_t = 0.0;
    int i;
    for (i = 0; i < PROP_N; ++i) {
        imuq_quat_f32_t q;
        imuq_vec3_f32_t t;
        const imuq_dualquat_f32_t a = rng_pose(&g, 10.0, &q, &t);
        imuq_screw_f32_t s;
        imuq_dualquat_f32_t back;
        double ang;
        double dt;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(a, &s));
        TEST_ASSERT_TRUE(s.angle_rad >= 0.0f && (double)s.angle_rad <= PI_D + 4.0 * F32_EPS);
        TEST_ASSERT_FLOAT_WITHIN(2e-7, 1.0, vnorm_d(s.axis));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &back));
        dq_distance(a, back, &ang, &dt);
        worst_r = maxd(worst_r, ang);
        /* the moment (axis distance) is conditioned by 1 / sin(angle / 2) */
        worst_t = maxd(worst_t, dt * sin(0.5 * (double)s.angle_rad) / (1.0 + vnorm_d(t)));
    }
    report_max("pose -> screw -> pose, rotation (rad)", worst_r, 1e-6);
    report_max("pose -> screw -> pose, translation * sin(angle/2) / (1 + |t|)", worst_t, 16.0 * F32_EPS);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, worst_r);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, 0.0, worst_t);
}

/* ==== specific behaviour ========================================================================= */

/* Composition order: translate-only a after rotate-only b rotates first, then translates. */
static void test_mul_AppliesRightOperandFirst(void)
{
    const float c = 0.70710678f;
    imuq_dualquat_f32_t rot;
    imuq_dualquat_f32_t tr;
    imuq_vec3_f32_t p;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rotation_f32(quat4(c, 0.0f, 0.0f, c), &rot));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_translation_f32(vec3(5.0f, 0.0f, 0.0f), &tr));
    /* tr (x) rot: rotate (1,0,0) -> (0,1,0), then translate -> (5,1,0) */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(imuq_dualquat_mul_f32(tr, rot),
                                                                     vec3(1.0f, 0.0f, 0.0f), &p));
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 5.0, 5.0, (double)p.x);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 5.0, 1.0, (double)p.y);
    /* rot (x) tr: translate -> (6,0,0), then rotate -> (0,6,0) */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(imuq_dualquat_mul_f32(rot, tr),
                                                                     vec3(1.0f, 0.0f, 0.0f), &p));
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 6.0, 0.0, (double)p.x);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 6.0, 6.0, (double)p.y);
}

/* The three conjugates by definition, and q conj_quat(q) = 1 for a unit q. */
static void test_conjugates_FollowTheirDefinitions(void)
{
    rng_t g = rng_seed(0xD0A1000AULL);
    imuq_quat_f32_t q;
    imuq_vec3_f32_t t;
    const imuq_dualquat_f32_t a = rng_pose(&g, 3.0, &q, &t);
    const imuq_dualquat_f32_t cq = imuq_dualquat_conj_quat_f32(a);
    const imuq_dualquat_f32_t cd = imuq_dualquat_conj_dual_f32(a);
    const imuq_dualquat_f32_t cf = imuq_dualquat_conj_full_f32(a);
    const imuq_dualquat_f32_t one = imuq_dualquat_mul_f32(a, cq);
    TEST_ASSERT_FLOAT_WITHIN(0.0, (double)a.real.w, (double)cq.real.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -(double)a.real.x, (double)cq.real.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, (double)a.dual.w, (double)cq.dual.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -(double)a.dual.y, (double)cq.dual.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, (double)a.real.z, (double)cd.real.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -(double)a.dual.w, (double)cd.dual.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -(double)a.dual.z, (double)cd.dual.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -(double)a.real.y, (double)cf.real.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -(double)a.dual.w, (double)cf.dual.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, (double)a.dual.x, (double)cf.dual.x);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 1.0, (double)one.real.w);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * 3.0, 0.0, qnorm_d(one.dual));
}

/* Dual-number norm: 1 + eps 0 for a unit dq; s (1 + eps 0) for s q; |q_r| + eps (q_r.q_d)/|q_r|. */
static void test_norm_IsTheDualNumberNorm(void)
{
    rng_t g = rng_seed(0xD0A1000BULL);
    imuq_quat_f32_t q;
    imuq_vec3_f32_t t;
    const imuq_dualquat_f32_t a = rng_pose(&g, 3.0, &q, &t);
    imuq_dualquat_f32_t b;
    imuq_dualnum_f32_t n;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_norm_f32(a, &n));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS, 1.0, (double)n.real);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * 3.0, 0.0, (double)n.dual);
    b.real = imuq_quat_scale_f32(a.real, 4.0f);
    b.dual = imuq_quat_add_f32(imuq_quat_scale_f32(a.dual, 4.0f), imuq_quat_scale_f32(a.real, 2.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_norm_f32(b, &n));
    TEST_ASSERT_FLOAT_WITHIN(4.0 * 2.0 * F32_EPS, 4.0, (double)n.real);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * 8.0 * F32_EPS * 3.0, 2.0, (double)n.dual); /* (4r).(2r)/4 = 2 */
}

/* A rotation about an axis through a point keeps the points of that axis fixed and moves
 * along it by angle * pitch; a screw with angle 0 is a pure translation by disp. */
static void test_fromScrew_OffsetAxisAndPureTranslation(void)
{
    imuq_screw_f32_t s;
    imuq_dualquat_f32_t dq;
    imuq_vec3_f32_t p;
    const imuq_vec3_f32_t point = {2.0f, -1.0f, 0.5f};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_screw_from_point_pitch_f32(vec3(0.0f, 0.0f, 3.0f), point,
                                                                   1.2f, 0.25f, &s));
    TEST_ASSERT_FLOAT_WITHIN(F32_EPS, 0.3, (double)s.disp);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &dq));
    /* the point on the axis moves only along the axis, by 0.3 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(dq, point, &p));
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, 2.0, (double)p.x);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, -1.0, (double)p.y);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS, 0.8, (double)p.z);
    /* pure translation: angle 0, 2.5 along (0, 1, 0) */
    s.axis = vec3(0.0f, 2.0f, 0.0f);
    s.moment = vec3(0.0f, 0.0f, 0.0f);
    s.angle_rad = 0.0f;
    s.disp = 2.5f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &dq));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(dq, vec3(1.0f, 1.0f, 1.0f), &p));
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 1.0, (double)p.x);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 3.5, 3.5, (double)p.y);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 1.0, (double)p.z);
}

/* Robust near zero rotation: a pure translation, a 1e-8 rad rotation (below the 1e-6 rad
 * threshold) and the identity are reported as translations (or the identity screw). */
static void test_toScrew_NearZeroRotation_IsReportedAsTranslation(void)
{
    const imuq_quat_f32_t tiny = {1.0f, 5e-9f, 0.0f, 0.0f};
    imuq_dualquat_f32_t dq;
    imuq_screw_f32_t s;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_translation_f32(vec3(0.0f, -3.0f, 4.0f), &dq));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(dq, &s));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 5.0, 5.0, (double)s.disp);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, -0.6, (double)s.axis.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, vnorm_d(s.moment));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(tiny, vec3(0.0f, 0.0f, 2.0f), &dq));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(dq, &s));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS * 2.0, 2.0, (double)s.disp);
    TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(s.moment));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(imuq_dualquat_identity_f32(), &s));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)s.axis.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)s.disp + (double)s.angle_rad);
}

/* Near the identity ScLERP becomes linear interpolation of the translation: relative
 * rotations of 0, 1e-9 and 1e-6 rad give finite results at the right place. */
static void test_sclerp_NearIdentity_IsStableAndLinear(void)
{
    static const float angles[3] = {0.0f, 1e-9f, 1e-6f};
    int k;
    for (k = 0; k < 3; ++k) {
        const imuq_quat_f32_t r = {1.0f, 0.5f * angles[k], 0.0f, 0.0f};
        imuq_dualquat_f32_t a;
        imuq_dualquat_f32_t b;
        imuq_dualquat_f32_t m;
        imuq_vec3_f32_t t;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_translation_f32(vec3(1.0f, 2.0f, 3.0f), &a));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(r, vec3(3.0f, 2.0f, -1.0f), &b));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.25f, &m));
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(m));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(m, NULL, &t));
        TEST_ASSERT_FLOAT_WITHIN(1e-5, 1.5, (double)t.x);
        TEST_ASSERT_FLOAT_WITHIN(1e-5, 2.0, (double)t.y);
        TEST_ASSERT_FLOAT_WITHIN(1e-5, 2.0, (double)t.z);
    }
}

/* b and -b are the same pose: ScLERP takes the same (shortest) path for both. */
static void test_sclerp_NegatedEnd_GivesTheSameMotion(void)
{
    rng_t g = rng_seed(0xD0A1000CULL);
    int i;
    for (i = 0; i < 1000; ++i) {
        imuq_quat_f32_t q;
        imuq_vec3_f32_t t;
        const imuq_dualquat_f32_t a = rng_pose(&g, 5.0, &q, &t);
        imuq_dualquat_f32_t b = rng_pose(&g, 5.0, &q, &t);
        imuq_dualquat_f32_t p;
        imuq_dualquat_f32_t n;
        double ang;
        double dt;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.3f, &p));
        b.real = imuq_quat_scale_f32(b.real, -1.0f);
        b.dual = imuq_quat_scale_f32(b.dual, -1.0f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.3f, &n));
        dq_distance(p, n, &ang, &dt);
        TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, ang);
        TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * 11.0, 0.0, dt);
    }
}

/* DLB with antipodality: blending a pose with the negated copy of another gives the same as
 * with the copy itself; two poses of equal rotation blend their translations linearly. */
static void test_dlb_AntipodalInputsAndTranslationAverage(void)
{
    const float c = 0.70710678f;
    imuq_dualquat_f32_t p[3];
    const float w[3] = {0.25f, 0.75f, 0.0f};
    imuq_dualquat_f32_t out1;
    imuq_dualquat_f32_t out2;
    imuq_vec3_f32_t t;
    double ang;
    double dt;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(quat4(c, 0.0f, c, 0.0f),
                                                                    vec3(0.0f, 0.0f, 0.0f), &p[0]));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(quat4(c, 0.0f, c, 0.0f),
                                                                    vec3(4.0f, 8.0f, -4.0f), &p[1]));
    p[2] = p[1];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 3U, &out1));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(out1, NULL, &t));
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * 8.0, 3.0, (double)t.x);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * 8.0, 6.0, (double)t.y);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * 8.0, -3.0, (double)t.z);
    p[1].real = imuq_quat_scale_f32(p[1].real, -1.0f);
    p[1].dual = imuq_quat_scale_f32(p[1].dual, -1.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 3U, &out2));
    dq_distance(out1, out2, &ang, &dt);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, ang);
    TEST_ASSERT_FLOAT_WITHIN(8.0 * F32_EPS * 8.0, 0.0, dt);
}

static void test_toRotTrans_NonUnitInput_IsProjectedFirst(void)
{
    rng_t g = rng_seed(0xD0A1000DULL);
    imuq_quat_f32_t q;
    imuq_vec3_f32_t t;
    imuq_dualquat_f32_t a = rng_pose(&g, 3.0, &q, &t);
    imuq_quat_f32_t r;
    imuq_vec3_f32_t tt;
    /* scale by 7 and add a component of q_d along q_r: neither changes the transform */
    a.real = imuq_quat_scale_f32(a.real, 7.0f);
    a.dual = imuq_quat_add_f32(imuq_quat_scale_f32(a.dual, 7.0f), imuq_quat_scale_f32(a.real, 0.3f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(a, &r, &tt));
    TEST_ASSERT_FLOAT_WITHIN(4.0 * F32_EPS, 0.0, qangle_d(q, r));
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * 3.0, (double)t.x, (double)tt.x);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * 3.0, (double)t.y, (double)tt.y);
    TEST_ASSERT_FLOAT_WITHIN(16.0 * F32_EPS * 3.0, (double)t.z, (double)tt.z);
}

/* ==== degenerate input ============================================================================= */

static void test_normalize_ZeroRealNaNOrNull_ReturnsStatusAndIdentity(void)
{
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t out;
    q.real = quat4(0.0f, 0.0f, 0.0f, 0.0f);
    q.dual = quat4(1.0f, 2.0f, 3.0f, 4.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_normalize_f32(q, &out));
    assert_dq_identity(out);
    q.real = quat4(1.0f, 0.0f, 0.0f, 0.0f);
    q.dual.y = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_normalize_f32(q, &out));
    assert_dq_identity(out);
    q.dual.y = 0.0f;
    q.real.x = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_normalize_f32(q, &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_normalize_f32(q, NULL));
    /* tiny real part with a large dual part: dual / |q_r| overflows -> reported, not Inf */
    q.real = quat4(2e-30f, 0.0f, 0.0f, 0.0f);
    q.dual = quat4(0.0f, 1e20f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_normalize_f32(q, &out));
    assert_dq_identity(out);
    /* |q_d| / |q_r| just beyond FLT_MAX: every component fits, the projection overflows
     * (found by the dualquat_f32 fuzz target) */
    q.real = quat4(-0.25f, 1.0f, 0.5f, -1.1754942e-38f);
    q.dual = quat4(1.1754944e-38f, FLT_MAX, -FLT_MAX, 1.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_normalize_f32(q, &out));
    assert_dq_identity(out);
}

static void test_inverseAndNorm_ZeroRealOrNaN_ReturnStatus(void)
{
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t out;
    imuq_dualnum_f32_t n;
    q.real.w = 0.0f;
    q.dual.x = 1.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_inverse_f32(q, &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_norm_f32(q, &n));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)n.real + (double)n.dual);
    q.real.w = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_inverse_f32(q, &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_norm_f32(q, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_inverse_f32(q, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_norm_f32(q, NULL));
}

static void test_transform_DegenerateInput_LeavesPointAndReportsStatus(void)
{
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    const imuq_vec3_f32_t p = {1.0f, 2.0f, 3.0f};
    imuq_vec3_f32_t out;
    q.real.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_transform_point_f32(q, p, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 2.0, (double)out.y);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_transform_dir_f32(q, p, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 3.0, (double)out.z);
    q.real.w = 1.0f;
    q.dual.z = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_transform_point_f32(q, p, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)out.x);
    q.dual.z = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_transform_point_f32(q, vec3(NAN, 0.0f, 0.0f), &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, vnorm_d(out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_transform_point_f32(q, p, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_transform_dir_f32(q, p, NULL));
    /* non-unit real part far outside [1e-2, 1e2]: projected, still correct */
    q.real.w = 1e6f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(q, p, &out));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * F32_EPS * 2.0, 2.0, (double)out.y);
}

static void test_constructors_BadInput_ReturnStatusAndIdentity(void)
{
    imuq_dualquat_f32_t out;
    imuq_screw_f32_t s;
    imuq_mat34_f32_t m34;
    imuq_mat4_f32_t m4;
    int k;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_from_rot_trans_f32(
                                                   quat4(0.0f, 0.0f, 0.0f, 0.0f), vec3(1.0f, 0.0f, 0.0f), &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rot_trans_f32(
                                                   quat4(1.0f, 0.0f, 0.0f, 0.0f), vec3(NAN, 0.0f, 0.0f), &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_translation_f32(vec3(0.0f, INFINITY, 0.0f), &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rotation_f32(quat4(NAN, 0.0f, 0.0f, 0.0f), &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_rotation_f32(quat4(1.0f, 0.0f, 0.0f, 0.0f), NULL));
    /* screw: zero axis, NaN angle, NULL */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_screw_from_point_pitch_f32(
                                                   vec3(0.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 0.0f), 1.0f, 0.0f, &s));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)s.axis.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_screw_from_point_pitch_f32(
                                                   vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 0.0f), NAN, 0.0f, &s));
    s.axis = vec3(0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_from_screw_f32(&s, &out));
    assert_dq_identity(out);
    s.axis = vec3(1.0f, 0.0f, 0.0f);
    s.disp = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_screw_f32(&s, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_screw_f32(NULL, &out));
    assert_dq_identity(out);
    /* matrices: NaN, NULL, a 4x4 whose last row is not (0, 0, 0, 1) */
    for (k = 0; k < 12; ++k) {
        m34.m[k] = (k % 5 == 0) ? 1.0f : 0.0f;
    }
    m34.m[7] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_mat34_f32(&m34, &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_mat34_f32(NULL, &out));
    for (k = 0; k < 16; ++k) {
        m4.m[k] = (k % 5 == 0) ? 1.0f : 0.0f;
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat4_f32(&m4, &out));
    m4.m[15] = 2.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_mat4_f32(&m4, &out));
    assert_dq_identity(out);
    m4.m[15] = 1.0f;
    m4.m[13] = 0.5f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_mat4_f32(&m4, &out));
    m4.m[13] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_mat4_f32(&m4, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_mat4_f32(NULL, &out));
}

static void test_extraction_BadInput_ReturnsStatusAndFallbacks(void)
{
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_quat_f32_t r;
    imuq_vec3_f32_t t;
    imuq_mat34_f32_t m34;
    imuq_mat4_f32_t m4;
    imuq_screw_f32_t s;
    q.real.w = 0.0f;
    q.dual.w = 5.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_to_rot_trans_f32(q, &r, &t));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)r.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, vnorm_d(t));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_to_mat34_f32(q, &m34));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)m34.m[5]);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)m34.m[3]);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_to_mat4_f32(q, &m4));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)m4.m[15]);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_to_screw_f32(q, &s));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)s.axis.x);
    q.real.w = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_to_rot_trans_f32(q, &r, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_to_screw_f32(q, &s));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_mat34_f32(q, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_mat4_f32(q, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_screw_f32(q, NULL));
}

static void test_sclerpAndDlb_BadInput_ReturnStatusAndIdentity(void)
{
    imuq_dualquat_f32_t zero = imuq_dualquat_identity_f32();
    const imuq_dualquat_f32_t one = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t poses[2];
    float w[2] = {0.0f, 0.0f};
    imuq_dualquat_f32_t out;
    zero.real.w = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_sclerp_f32(one, one, NAN, &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_sclerp_f32(zero, one, 0.5f, &out));
    assert_dq_identity(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_sclerp_f32(one, zero, 0.5f, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_sclerp_f32(one, one, 0.5f, NULL));
    poses[0] = one;
    poses[1] = one;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_dlb_f32(poses, w, 2U, &out));
    assert_dq_identity(out);
    w[0] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_dlb_f32(poses, w, 2U, &out));
    w[0] = 1.0f;
    poses[1] = zero;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_dlb_f32(poses, w, 2U, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_dlb_f32(poses, w, 0U, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_dlb_f32(NULL, w, 1U, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_dlb_f32(poses, NULL, 1U, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_dlb_f32(poses, w, 1U, NULL));
    /* two exactly opposite weights of the same pose cancel: degenerate, not NaN */
    poses[1] = one;
    w[0] = 1.0f;
    w[1] = -1.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_dlb_f32(poses, w, 2U, &out));
    assert_dq_identity(out);
}

/* Finite inputs whose results overflow float (found by the dualquat_f32 fuzz target: Inf - Inf
 * gave NaN with IMUQ_OK): IMUQ_ERR_RANGE with the fallback. */
static void test_overflowingResults_ReturnRangeNotNaN(void)
{
    const float c = 0.70710678f;
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t out;
    imuq_screw_f32_t s;
    imuq_vec3_f32_t v;
    q.dual = quat4(FLT_MAX, -FLT_MAX, FLT_MAX, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_transform_point_f32(q, vec3(1.0f, 2.0f, 3.0f), &v));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 2.0, (double)v.y);
    q.real = quat4(0.8f, 0.6f, 0.0f, 0.0f);
    q.dual = quat4(0.0f, FLT_MAX, -FLT_MAX, FLT_MAX);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_to_screw_f32(q, &s));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)s.axis.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)s.disp + vnorm_d(s.moment));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_to_rot_trans_f32(q, NULL, &v));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, vnorm_d(v));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE,
                          imuq_dualquat_from_rot_trans_f32(quat4(c, 0.0f, 0.0f, c), vec3(FLT_MAX, -FLT_MAX, 0.0f), &out));
    assert_dq_identity(out);
    /* moment . axis overflows while projecting the moment onto the Pluecker condition */
    s.axis = vec3(1.0f, 1.0f, 1.0f);
    s.moment = vec3(FLT_MAX, FLT_MAX, FLT_MAX);
    s.angle_rad = 1.0f;
    s.disp = FLT_MAX;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_screw_f32(&s, &out));
    assert_dq_identity(out);
    /* |R d| = |d| > FLT_MAX after a 45 deg turn of (FLT_MAX, FLT_MAX, 0) onto an axis */
    q.real = quat4(0.92387953f, 0.0f, 0.0f, 0.38268343f);
    q.dual = quat4(0.0f, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_transform_dir_f32(q, vec3(FLT_MAX, FLT_MAX, 0.0f), &v));
    TEST_ASSERT_FLOAT_WITHIN(0.0, (double)FLT_MAX, (double)v.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)v.z);
}

/* Never NaN: 10,000 random dual quaternions whose components span 1e-38 .. 1e38 through every
 * function with a status. Each returns a valid status and, whatever it is, finite output. */
static void test_extremeFiniteInputs_NeverProduceNaN(void)
{
    rng_t g = rng_seed(0xD0A1000EULL);
    int i;
    int k;
    for (i = 0; i < PROP_N; ++i) {
        imuq_dualquat_f32_t q[2];
        float comp[16];
        imuq_dualquat_f32_t out;
        imuq_vec3_f32_t v;
        imuq_quat_f32_t r;
        imuq_screw_f32_t s;
        imuq_dualnum_f32_t n;
        imuq_mat34_f32_t m;
        const float w[2] = {rng_range(&g, -2.0, 2.0), to_f32(pow(10.0, 38.0 * rng_u(&g)))};
        for (k = 0; k < 16; ++k) {
            comp[k] = to_f32(rng_u(&g) * pow(10.0, 38.0 * rng_u(&g)));
        }
        q[0].real = quat_at(comp);
        q[0].dual = quat_at(comp + 4);
        q[1].real = quat_at(comp + 8);
        q[1].dual = quat_at(comp + 12);
        v = vec_at(comp + 5);
        TEST_ASSERT_TRUE(imuq_dualquat_normalize_f32(q[0], &out) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(out));
        TEST_ASSERT_TRUE(imuq_dualquat_inverse_f32(q[0], &out) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(out));
        TEST_ASSERT_TRUE(imuq_dualquat_sclerp_f32(q[0], q[1], w[0], &out) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(out));
        TEST_ASSERT_TRUE(imuq_dualquat_dlb_f32(q, w, 2U, &out) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(out));
        TEST_ASSERT_TRUE(imuq_dualquat_from_rot_trans_f32(q[0].real, v, &out) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(out));
        TEST_ASSERT_TRUE(imuq_dualquat_to_rot_trans_f32(q[0], &r, &v) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(r) && imuq_vec3_is_finite_f32(v));
        TEST_ASSERT_TRUE(imuq_dualquat_to_mat34_f32(q[1], &m) <= IMUQ_OK);
        for (k = 0; k < 12; ++k) {
            TEST_ASSERT_TRUE(isfinite(m.m[k]));
        }
        TEST_ASSERT_TRUE(imuq_dualquat_to_screw_f32(q[0], &s) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(s.axis) && imuq_vec3_is_finite_f32(s.moment) &&
                         isfinite(s.angle_rad) && isfinite(s.disp));
        s.moment = vec_at(comp + 9);
        s.disp = comp[15];
        TEST_ASSERT_TRUE(imuq_dualquat_from_screw_f32(&s, &out) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(out));
        TEST_ASSERT_TRUE(imuq_dualquat_norm_f32(q[1], &n) <= IMUQ_OK);
        TEST_ASSERT_TRUE(isfinite(n.real) && isfinite(n.dual));
        TEST_ASSERT_TRUE(imuq_dualquat_transform_point_f32(q[1], vec_at(comp + 1), &v) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(v));
        TEST_ASSERT_TRUE(imuq_dualquat_transform_dir_f32(q[1], vec_at(comp + 1), &v) <= IMUQ_OK);
        TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(v));
    }
}

int main(void)
{
    imuq_test_begin("test_dualquat_f32");
    RUN_TEST(test_workedExample_MatchesTheDocumentAndPrintsIt);
    RUN_TEST(test_fromRotTrans_MatchesMatrixReference);
    RUN_TEST(test_mul_MatchesMatrixProductReference);
    RUN_TEST(test_inverse_MatchesRigidInverseReference);
    RUN_TEST(test_transformPointAndDir_MatchMatrixReference);
    RUN_TEST(test_toScrew_MatchesChaslesReference);
    RUN_TEST(test_sclerp_MatchesScrewReferenceIncludingMidpoint);
    RUN_TEST(test_fromMat4_MatchesReference);
    RUN_TEST(test_construction_RandomPoses_RoundTrip);
    RUN_TEST(test_mul_RandomPoses_EqualsMatrixProduct);
    RUN_TEST(test_inverse_RandomPoses_ComposesToIdentity);
    RUN_TEST(test_transform_RandomPoses_EqualsMatrixAndSandwich);
    RUN_TEST(test_normalize_RandomDualQuaternions_SatisfyBothConstraints);
    RUN_TEST(test_normalize_DualPartAlmostAlongRealPart_StillOrthogonal);
    RUN_TEST(test_sclerp_RandomPairs_ExactEndsAndHalfwayMidpoint);
    RUN_TEST(test_sclerp_RandomPairs_HasConstantScrewSpeed);
    RUN_TEST(test_dlb_OnePose_ReturnsThatPose);
    RUN_TEST(test_screw_RandomPoses_RoundTrip);
    RUN_TEST(test_mul_AppliesRightOperandFirst);
    RUN_TEST(test_conjugates_FollowTheirDefinitions);
    RUN_TEST(test_norm_IsTheDualNumberNorm);
    RUN_TEST(test_fromScrew_OffsetAxisAndPureTranslation);
    RUN_TEST(test_toScrew_NearZeroRotation_IsReportedAsTranslation);
    RUN_TEST(test_sclerp_NearIdentity_IsStableAndLinear);
    RUN_TEST(test_sclerp_NegatedEnd_GivesTheSameMotion);
    RUN_TEST(test_dlb_AntipodalInputsAndTranslationAverage);
    RUN_TEST(test_toRotTrans_NonUnitInput_IsProjectedFirst);
    RUN_TEST(test_normalize_ZeroRealNaNOrNull_ReturnsStatusAndIdentity);
    RUN_TEST(test_inverseAndNorm_ZeroRealOrNaN_ReturnStatus);
    RUN_TEST(test_transform_DegenerateInput_LeavesPointAndReportsStatus);
    RUN_TEST(test_constructors_BadInput_ReturnStatusAndIdentity);
    RUN_TEST(test_extraction_BadInput_ReturnsStatusAndFallbacks);
    RUN_TEST(test_sclerpAndDlb_BadInput_ReturnStatusAndIdentity);
    RUN_TEST(test_overflowingResults_ReturnRangeNotNaN);
    RUN_TEST(test_extremeFiniteInputs_NeverProduceNaN);
    return imuq_test_end();
}
