/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"): one test per cell.
 * Test names: test_bad_<row key>_<column> (columns nan, inf, zero, denormal, huge, nonunit,
 * alias, null, dt); test/scripts/check_bad_matrix.sh checks that every cell has its test.
 *
 * Section "dualquat_f32.h": each test asserts the cell's documented result (the `///` comments
 * of include/imuq/dualquat_f32.h) for every function of the row: the status, and the values
 * written (identity fallback, unchanged point, unit result, ...). Outputs are pre-filled with
 * junk (7.0f) before a call, so a fallback that is not written shows up. The reference pose P
 * is "rotate 90 deg about z, then translate by (1, 2, 3)", with its dual part worked out by
 * hand: q_d = 1/2 (0, 1, 2, 3) (x) (c, 0, 0, c) = c (-1.5, 1.5, 0.5, 1.5), c = cos(pi/4). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

#define C45 0.70710678f  /* cos(pi/4) = sin(pi/4) */
#define TOL 1e-6         /* unit-scale results */
#define SUB_TOL 1e-44    /* subnormal results: a few subnormal ulps (1.4e-45) */

/* ---- constructors and reference values ----------------------------------------------------- */

static imuq_dualquat_f32_t dq8(imuq_quat_f32_t r, imuq_quat_f32_t d)
{
    imuq_dualquat_f32_t q;
    q.real = r;
    q.dual = d;
    return q;
}

static imuq_quat_f32_t qscale(imuq_quat_f32_t q, float s) { return q4(s * q.w, s * q.x, s * q.y, s * q.z); }
static imuq_dualquat_f32_t dqscale(imuq_dualquat_f32_t q, float s) { return dq8(qscale(q.real, s), qscale(q.dual, s)); }

/* P: 90 deg about z, then t = (1, 2, 3) (unit). */
static imuq_quat_f32_t p_rot(void) { return q4(C45, 0.0f, 0.0f, C45); }
static imuq_vec3_f32_t p_trans(void) { return v3(1.0f, 2.0f, 3.0f); }
static imuq_dualquat_f32_t pose_p(void)
{
    return dq8(p_rot(), q4(-1.5f * C45, 1.5f * C45, 0.5f * C45, 1.5f * C45));
}
/* its 3x4 matrix: R = [[0, -1, 0], [1, 0, 0], [0, 0, 1]], t = (1, 2, 3) */
static imuq_mat34_f32_t mat34_p(void)
{
    imuq_mat34_f32_t m = {{0.0f, -1.0f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f, 2.0f, 0.0f, 0.0f, 1.0f, 3.0f}};
    return m;
}
static imuq_mat4_f32_t mat4_of(const imuq_mat34_f32_t *m)
{
    imuq_mat4_f32_t h;
    int i;
    for (i = 0; i < 12; ++i) {
        h.m[i] = m->m[i];
    }
    h.m[12] = 0.0f;
    h.m[13] = 0.0f;
    h.m[14] = 0.0f;
    h.m[15] = 1.0f;
    return h;
}
/* S: screw about the z axis through the origin, angle pi/2, disp 3: the pose
 * (c, 0, 0, c) + eps (-1.5 c, 0, 0, 1.5 c) (rotate 90 deg about z, translate (0, 0, 3)). */
static imuq_screw_f32_t screw_s(void)
{
    imuq_screw_f32_t s;
    s.axis = v3(0.0f, 0.0f, 1.0f);
    s.moment = v3(0.0f, 0.0f, 0.0f);
    s.angle_rad = 1.57079633f;
    s.disp = 3.0f;
    return s;
}
static imuq_dualquat_f32_t pose_s(void)
{
    return dq8(p_rot(), q4(-1.5f * C45, 0.0f, 0.0f, 1.5f * C45));
}
static imuq_dualquat_f32_t dq_junk(void)
{
    return dq8(junk_q(), junk_q());
}
static imuq_screw_f32_t screw_junk(void)
{
    imuq_screw_f32_t s;
    s.axis = junk_v();
    s.moment = junk_v();
    s.angle_rad = JUNK;
    s.disp = JUNK;
    return s;
}
/* pose whose real part is all subnormal (|q_r| <= 1e-30: degenerate) */
static imuq_dualquat_f32_t dq_denorm_real(void)
{
    return dq8(q4(DENORM, DENORM, 0.0f, DENORM), q4(0.0f, 1.0f, 2.0f, 3.0f));
}
/* P with subnormal components next to the normal ones (ordinary input) */
static imuq_dualquat_f32_t pose_p_denorm(void)
{
    imuq_dualquat_f32_t q = pose_p();
    q.real.x = DENORM;
    q.real.y = -DENORM;
    q.dual.y += DENORM;
    return q;
}
/* P with one NaN / one Inf component (real or dual part) */
static imuq_dualquat_f32_t pose_p_with(int k, float bad)
{
    imuq_dualquat_f32_t q = pose_p();
    float *c[8];
    c[0] = &q.real.w;
    c[1] = &q.real.x;
    c[2] = &q.real.y;
    c[3] = &q.real.z;
    c[4] = &q.dual.w;
    c[5] = &q.dual.x;
    c[6] = &q.dual.y;
    c[7] = &q.dual.z;
    *c[k] = bad;
    return q;
}
/* the pose "components near FLT_MAX": real (M, 0, 0, M) (|q_r| = 1.41 M overflows float),
 * rotation (c, 0, 0, c), translation (0.1, 0.2, 0.3): q_d = 1/2 (0, t) (x) q_r */
static imuq_dualquat_f32_t pose_fltmax(void)
{
    const float m = FLT_MAX;
    return dq8(q4(m, 0.0f, 0.0f, m), q4(-0.15f * m, 0.15f * m, 0.05f * m, 0.15f * m));
}

/* ---- assertions ---------------------------------------------------------------------------- */

static void assert_q_exact(imuq_quat_f32_t e, imuq_quat_f32_t a)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, e.w, a.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, e.x, a.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, e.y, a.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, e.z, a.z);
}

static void assert_dq_identity(imuq_dualquat_f32_t q)
{
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), q.real);
    assert_q_exact(q4(0.0f, 0.0f, 0.0f, 0.0f), q.dual);
}

static void assert_q_near(imuq_quat_f32_t e, imuq_quat_f32_t a, double tol)
{
    TEST_ASSERT_FLOAT_WITHIN(tol, e.w, a.w);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.x, a.x);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.y, a.y);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.z, a.z);
}

/* componentwise, sign included */
static void assert_dq_near(imuq_dualquat_f32_t e, imuq_dualquat_f32_t a, double tol)
{
    assert_q_near(e.real, a.real, tol);
    assert_q_near(e.dual, a.dual, tol);
}

static void assert_v_near(imuq_vec3_f32_t e, imuq_vec3_f32_t a, double tol)
{
    TEST_ASSERT_FLOAT_WITHIN(tol, e.x, a.x);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.y, a.y);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.z, a.z);
}

static void assert_v_exact(imuq_vec3_f32_t e, imuq_vec3_f32_t a) { assert_v_near(e, a, 0.0); }

static double qdot_d(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return (double)a.w * (double)b.w + (double)a.x * (double)b.x + (double)a.y * (double)b.y +
           (double)a.z * (double)b.z;
}

/* |q_r| = 1 and q_r . q_d = 0 */
static void assert_dq_unit(imuq_dualquat_f32_t q)
{
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(q));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, sqrt(qdot_d(q.real, q.real)));
    TEST_ASSERT_FLOAT_WITHIN(1e-6 * (1.0 + sqrt(qdot_d(q.dual, q.dual))), 0.0, qdot_d(q.real, q.dual));
}

static void assert_screw_identity(imuq_screw_f32_t s)
{
    assert_v_exact(v3(1.0f, 0.0f, 0.0f), s.axis);
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), s.moment);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, s.disp);
}

static void assert_screw_near(imuq_screw_f32_t e, imuq_screw_f32_t a, double tol)
{
    assert_v_near(e.axis, a.axis, tol);
    assert_v_near(e.moment, a.moment, tol);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.angle_rad, a.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(tol, e.disp, a.disp);
}

/* [R | t] entries against R of e (row-major 3x3) and t; tol 0 = exact */
static void assert_m34_near(const float *e12, const imuq_mat34_f32_t *m, double tol)
{
    int i;
    for (i = 0; i < 12; ++i) {
        TEST_ASSERT_FLOAT_WITHIN(tol, e12[i], m->m[i]);
    }
}

static void assert_m34_identity(const imuq_mat34_f32_t *m)
{
    static const float id[12] = {1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f};
    assert_m34_near(id, m, 0.0);
}

static void assert_m4_identity(const imuq_mat4_f32_t *m)
{
    int i;
    for (i = 0; i < 16; ++i) {
        TEST_ASSERT_FLOAT_WITHIN(0.0, (i % 5 == 0) ? 1.0 : 0.0, m->m[i]);
    }
}

static void assert_m4_of_p(const imuq_mat4_f32_t *m, double tol)
{
    const imuq_mat34_f32_t p = mat34_p();
    int i;
    for (i = 0; i < 12; ++i) {
        TEST_ASSERT_FLOAT_WITHIN(tol, p.m[i], m->m[i]);
    }
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, m->m[12]);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, m->m[13]);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, m->m[14]);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, m->m[15]);
}

static bool dnan(imuq_dualquat_f32_t q)
{
    return isnan(q.real.w) || isnan(q.real.x) || isnan(q.real.y) || isnan(q.real.z) ||
           isnan(q.dual.w) || isnan(q.dual.x) || isnan(q.dual.y) || isnan(q.dual.z);
}

/* ==== identity: every cell n/a (no arguments), no tests ====================================== */

/* ==== from_rot_trans, from_rotation ============================================================ */

static void test_bad_dualquat_from_rot_trans_nan(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rot_trans_f32(q4(C45, NAN, 0.0f, C45), p_trans(), &o));
    assert_dq_identity(o);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rot_trans_f32(p_rot(), v3(1.0f, NAN, 3.0f), &o));
    assert_dq_identity(o);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rotation_f32(q4(NAN, 0.0f, 0.0f, 0.0f), &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_rot_trans_inf(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rot_trans_f32(q4(INFINITY, 0.0f, 0.0f, 0.0f), p_trans(), &o));
    assert_dq_identity(o);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rot_trans_f32(p_rot(), v3(0.0f, 0.0f, -INFINITY), &o));
    assert_dq_identity(o);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_rotation_f32(q4(0.0f, -INFINITY, 0.0f, 0.0f), &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_rot_trans_zero(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_from_rot_trans_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), p_trans(), &o));
    assert_dq_identity(o);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_from_rotation_f32(q4(0.0f, -0.0f, 0.0f, 0.0f), &o));
    assert_dq_identity(o);
    /* t = 0 is ordinary: a pure rotation */
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(p_rot(), v3(0.0f, 0.0f, 0.0f), &o));
    assert_q_near(p_rot(), o.real, TOL);
    assert_q_exact(q4(0.0f, 0.0f, 0.0f, 0.0f), o.dual);
}

static void test_bad_dualquat_from_rot_trans_denormal(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    /* an all-subnormal rotation is normalised like any other non-zero quaternion */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(q4(DENORM, 0.0f, 0.0f, DENORM), p_trans(), &o));
    assert_dq_near(pose_p(), o, TOL);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rotation_f32(q4(DENORM, 0.0f, 0.0f, DENORM), &o));
    assert_q_near(p_rot(), o.real, TOL);
    /* subnormal translation: dual part (0, t/2) */
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(q4(1.0f, 0.0f, 0.0f, 0.0f), v3(DENORM, 0.0f, 0.0f), &o));
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), o.real);
    TEST_ASSERT_FLOAT_WITHIN(SUB_TOL, 0.5e-40, o.dual.x);
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(o));
}

static void test_bad_dualquat_from_rot_trans_huge(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    /* huge rot is normalised; a translation of 1e30 fits */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(qscale(p_rot(), 1e30f), v3(1e30f, 2e30f, 3e30f), &o));
    assert_q_near(p_rot(), o.real, TOL);
    assert_q_near(qscale(pose_p().dual, 1e30f), o.dual, 1e24);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rotation_f32(q4(FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX), &o));
    assert_q_near(q4(0.5f, 0.5f, 0.5f, 0.5f), o.real, TOL);
    /* |t| near FLT_MAX: t/2 (x) rot overflows -> RG, identity */
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_rot_trans_f32(p_rot(), v3(FLT_MAX, -FLT_MAX, 0.0f), &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_rot_trans_nonunit(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(qscale(p_rot(), 5.0f), p_trans(), &o));
    assert_dq_near(pose_p(), o, TOL);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rotation_f32(qscale(p_rot(), 0.25f), &o));
    assert_q_near(p_rot(), o.real, TOL);
    assert_q_exact(q4(0.0f, 0.0f, 0.0f, 0.0f), o.dual);
}

static void test_bad_dualquat_from_rot_trans_alias(void)
{
    /* the rotation is read from the output variable itself */
    imuq_dualquat_f32_t dq = pose_p();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rot_trans_f32(dq.real, p_trans(), &dq));
    assert_dq_near(pose_p(), dq, TOL);
    dq = pose_p();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_rotation_f32(dq.real, &dq));
    assert_q_near(p_rot(), dq.real, TOL);
    assert_q_exact(q4(0.0f, 0.0f, 0.0f, 0.0f), dq.dual);
}

static void test_bad_dualquat_from_rot_trans_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_rot_trans_f32(p_rot(), p_trans(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_rotation_f32(p_rot(), NULL));
}

/* ==== from_translation ============================================================================ */

static void test_bad_dualquat_from_translation_nan(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_translation_f32(v3(NAN, 0.0f, 0.0f), &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_translation_inf(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_translation_f32(v3(0.0f, -INFINITY, 1.0f), &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_translation_zero(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_translation_f32(v3(0.0f, 0.0f, 0.0f), &o));
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), o.real);
    assert_q_exact(q4(0.0f, 0.0f, 0.0f, 0.0f), o.dual);
}

static void test_bad_dualquat_from_translation_denormal(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_translation_f32(v3(DENORM, -DENORM, 2.0f), &o));
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), o.real);
    TEST_ASSERT_FLOAT_WITHIN(SUB_TOL, 0.5e-40, o.dual.x);
    TEST_ASSERT_FLOAT_WITHIN(SUB_TOL, -0.5e-40, o.dual.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, o.dual.z);
}

static void test_bad_dualquat_from_translation_huge(void)
{
    /* every finite t fits: t/2 never overflows */
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_translation_f32(v3(FLT_MAX, -FLT_MAX, 1e30f), &o));
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), o.real);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, o.dual.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.5 * (double)FLT_MAX, o.dual.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -0.5 * (double)FLT_MAX, o.dual.y);
    TEST_ASSERT_FLOAT_WITHIN(1e23, 0.5e30, o.dual.z);
}

static void test_bad_dualquat_from_translation_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_translation_f32(p_trans(), NULL));
}

/* ==== from_mat34, from_mat4 ======================================================================= */

static void check_from_mat_both(const imuq_mat34_f32_t *m, imuq_status_t e34, imuq_status_t e4)
{
    imuq_dualquat_f32_t o = dq_junk();
    const imuq_mat4_f32_t h = mat4_of(m);
    TEST_ASSERT_EQUAL_INT(e34, imuq_dualquat_from_mat34_f32(m, &o));
    if (e34 != IMUQ_OK) {
        assert_dq_identity(o);
    }
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(e4, imuq_dualquat_from_mat4_f32(&h, &o));
    if (e4 != IMUQ_OK) {
        assert_dq_identity(o);
    }
}

static void test_bad_dualquat_from_mat_nan(void)
{
    imuq_mat34_f32_t m = mat34_p();
    imuq_mat4_f32_t h;
    imuq_dualquat_f32_t o = dq_junk();
    m.m[5] = NAN; /* in R */
    check_from_mat_both(&m, IMUQ_ERR_NOT_FINITE, IMUQ_ERR_NOT_FINITE);
    m = mat34_p();
    m.m[11] = NAN; /* in t */
    check_from_mat_both(&m, IMUQ_ERR_NOT_FINITE, IMUQ_ERR_NOT_FINITE);
    m = mat34_p();
    h = mat4_of(&m);
    h.m[14] = NAN; /* in the last row */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_mat4_f32(&h, &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_mat_inf(void)
{
    imuq_mat34_f32_t m = mat34_p();
    imuq_mat4_f32_t h;
    imuq_dualquat_f32_t o = dq_junk();
    m.m[0] = INFINITY;
    check_from_mat_both(&m, IMUQ_ERR_NOT_FINITE, IMUQ_ERR_NOT_FINITE);
    m = mat34_p();
    m.m[3] = -INFINITY;
    check_from_mat_both(&m, IMUQ_ERR_NOT_FINITE, IMUQ_ERR_NOT_FINITE);
    m = mat34_p();
    h = mat4_of(&m);
    h.m[15] = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_mat4_f32(&h, &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_mat_zero(void)
{
    imuq_mat34_f32_t m;
    imuq_mat4_f32_t h;
    imuq_dualquat_f32_t o = dq_junk();
    int i;
    /* R = 0 (with and without a translation): no rotation, DG */
    for (i = 0; i < 12; ++i) {
        m.m[i] = 0.0f;
    }
    check_from_mat_both(&m, IMUQ_ERR_DEGENERATE, IMUQ_ERR_DEGENERATE);
    m.m[3] = 1.0f;
    m.m[7] = 2.0f;
    check_from_mat_both(&m, IMUQ_ERR_DEGENERATE, IMUQ_ERR_DEGENERATE);
    /* the all-zero 4x4 fails the last-row check first */
    for (i = 0; i < 16; ++i) {
        h.m[i] = 0.0f;
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_mat4_f32(&h, &o));
    assert_dq_identity(o);
    /* t = 0 with a rotation is ordinary */
    m = mat34_p();
    m.m[3] = 0.0f;
    m.m[7] = 0.0f;
    m.m[11] = 0.0f;
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat34_f32(&m, &o));
    assert_q_near(p_rot(), o.real, TOL);
    assert_q_near(q4(0.0f, 0.0f, 0.0f, 0.0f), o.dual, TOL);
}

static void test_bad_dualquat_from_mat_denormal(void)
{
    imuq_mat34_f32_t m = mat34_p();
    imuq_mat4_f32_t h;
    imuq_dualquat_f32_t o = dq_junk();
    int i;
    /* subnormal entries next to a rotation: ordinary */
    m.m[0] = DENORM;
    m.m[2] = -DENORM;
    m.m[9] = DENORM;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat34_f32(&m, &o));
    assert_dq_near(pose_p(), o, TOL);
    h = mat4_of(&m);
    h.m[12] = DENORM; /* within the last-row tolerance */
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat4_f32(&h, &o));
    assert_dq_near(pose_p(), o, TOL);
    /* an all-subnormal R counts as zero (every |R_ij| <= 1e-30): DG */
    for (i = 0; i < 12; ++i) {
        m.m[i] = DENORM;
    }
    check_from_mat_both(&m, IMUQ_ERR_DEGENERATE, IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_from_mat_huge(void)
{
    imuq_mat34_f32_t m = mat34_p();
    imuq_mat4_f32_t h;
    imuq_dualquat_f32_t o = dq_junk();
    int row;
    int col;
    /* R scaled by 1e30 and by FLT_MAX (entries 0 and +-FLT_MAX): the rotation of R (scaled
     * rotations are exact; the largest entry is divided out first, so nothing overflows) */
    static const float scale[2] = {1e30f, FLT_MAX};
    int k;
    for (k = 0; k < 2; ++k) {
        m = mat34_p();
        for (row = 0; row < 3; ++row) {
            for (col = 0; col < 3; ++col) {
                m.m[4 * row + col] *= scale[k];
            }
        }
        o = dq_junk();
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat34_f32(&m, &o));
        assert_dq_near(pose_p(), o, TOL);
        h = mat4_of(&m);
        o = dq_junk();
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat4_f32(&h, &o));
        assert_dq_near(pose_p(), o, TOL);
    }
    /* t near FLT_MAX: the dual part overflows -> RG, identity */
    m = mat34_p();
    m.m[3] = FLT_MAX;
    m.m[7] = -FLT_MAX;
    check_from_mat_both(&m, IMUQ_ERR_RANGE, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_from_mat_nonunit(void)
{
    imuq_mat34_f32_t m = mat34_p();
    imuq_mat4_f32_t h;
    imuq_dualquat_f32_t o = dq_junk();
    int row;
    int col;
    /* 2 R: the rotation of R */
    for (row = 0; row < 3; ++row) {
        for (col = 0; col < 3; ++col) {
            m.m[4 * row + col] *= 2.0f;
        }
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat34_f32(&m, &o));
    assert_dq_near(pose_p(), o, TOL);
    /* any other finite R: the normalised Shepperd estimate, a unit pose */
    m = mat34_p();
    m.m[1] = -0.5f;
    m.m[6] = 0.7f;
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_mat34_f32(&m, &o));
    assert_dq_unit(o);
    /* mat4 with a last row other than (0, 0, 0, 1): not rigid, RG and identity */
    m = mat34_p();
    h = mat4_of(&m);
    h.m[15] = 2.0f;
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_mat4_f32(&h, &o));
    assert_dq_identity(o);
    h.m[15] = 1.0f;
    h.m[13] = 1e-3f;
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_mat4_f32(&h, &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_mat_null(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    const imuq_mat34_f32_t m = mat34_p();
    const imuq_mat4_f32_t h = mat4_of(&m);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_mat34_f32(NULL, &o));
    assert_dq_identity(o);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_mat34_f32(&m, NULL));
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_mat4_f32(NULL, &o));
    assert_dq_identity(o);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_mat4_f32(&h, NULL));
}

/* ==== from_screw ==================================================================================== */

static void test_bad_dualquat_from_screw_nan(void)
{
    imuq_dualquat_f32_t o;
    imuq_screw_f32_t s;
    int k;
    for (k = 0; k < 4; ++k) {
        s = screw_s();
        if (k == 0) {
            s.axis.y = NAN;
        } else if (k == 1) {
            s.moment.x = NAN;
        } else if (k == 2) {
            s.angle_rad = NAN;
        } else {
            s.disp = NAN;
        }
        o = dq_junk();
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_screw_f32(&s, &o));
        assert_dq_identity(o);
    }
}

static void test_bad_dualquat_from_screw_inf(void)
{
    imuq_dualquat_f32_t o;
    imuq_screw_f32_t s;
    int k;
    for (k = 0; k < 4; ++k) {
        s = screw_s();
        if (k == 0) {
            s.axis.z = INFINITY;
        } else if (k == 1) {
            s.moment.y = -INFINITY;
        } else if (k == 2) {
            s.angle_rad = INFINITY;
        } else {
            s.disp = -INFINITY;
        }
        o = dq_junk();
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_from_screw_f32(&s, &o));
        assert_dq_identity(o);
    }
}

static void test_bad_dualquat_from_screw_zero(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    imuq_screw_f32_t s = screw_s();
    s.axis = v3(0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_from_screw_f32(&s, &o));
    assert_dq_identity(o);
    /* zero angle and displacement about a valid axis: the identity, IMUQ_OK */
    s = screw_s();
    s.angle_rad = 0.0f;
    s.disp = 0.0f;
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &o));
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), o.real);
    assert_q_near(q4(0.0f, 0.0f, 0.0f, 0.0f), o.dual, 0.0);
}

static void test_bad_dualquat_from_screw_denormal(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    imuq_screw_f32_t s = screw_s();
    s.axis = v3(0.0f, 0.0f, DENORM); /* normalised like any non-zero axis */
    s.moment = v3(DENORM, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &o));
    assert_dq_near(pose_s(), o, TOL);
}

static void test_bad_dualquat_from_screw_huge(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    imuq_screw_f32_t s = screw_s();
    /* a huge angle is reduced by cos/sin: a unit pose */
    s.angle_rad = 1e30f;
    s.disp = 1e30f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &o));
    assert_dq_unit(o);
    /* moment and disp near FLT_MAX overflow the dual part: RG, identity */
    s.axis = v3(1.0f, 1.0f, 1.0f);
    s.moment = v3(FLT_MAX, FLT_MAX, FLT_MAX);
    s.angle_rad = 1.0f;
    s.disp = FLT_MAX;
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_from_screw_f32(&s, &o));
    assert_dq_identity(o);
}

static void test_bad_dualquat_from_screw_nonunit(void)
{
    /* axis of length 5 and a moment with a component along it: normalised / projected off */
    imuq_dualquat_f32_t o = dq_junk();
    imuq_screw_f32_t s = screw_s();
    s.axis = v3(0.0f, 0.0f, 5.0f);
    s.moment = v3(0.0f, 0.0f, 7.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_from_screw_f32(&s, &o));
    assert_dq_near(pose_s(), o, TOL);
}

static void test_bad_dualquat_from_screw_null(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    const imuq_screw_f32_t s = screw_s();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_screw_f32(NULL, &o));
    assert_dq_identity(o);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_from_screw_f32(&s, NULL));
}

/* ==== screw_from_point_pitch ========================================================================= */

static void check_point_pitch_error(imuq_vec3_f32_t axis, imuq_vec3_f32_t point, float angle,
                                    float pitch, imuq_status_t e)
{
    imuq_screw_f32_t s = screw_junk();
    TEST_ASSERT_EQUAL_INT(e, imuq_screw_from_point_pitch_f32(axis, point, angle, pitch, &s));
    assert_screw_identity(s);
}

static void test_bad_screw_from_point_pitch_nan(void)
{
    const imuq_vec3_f32_t z = v3(0.0f, 0.0f, 1.0f);
    const imuq_vec3_f32_t p = v3(1.0f, 0.0f, 0.0f);
    check_point_pitch_error(v3(NAN, 0.0f, 1.0f), p, 1.0f, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_point_pitch_error(z, v3(0.0f, NAN, 0.0f), 1.0f, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_point_pitch_error(z, p, NAN, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_point_pitch_error(z, p, 1.0f, NAN, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_screw_from_point_pitch_inf(void)
{
    const imuq_vec3_f32_t z = v3(0.0f, 0.0f, 1.0f);
    const imuq_vec3_f32_t p = v3(1.0f, 0.0f, 0.0f);
    check_point_pitch_error(v3(0.0f, INFINITY, 1.0f), p, 1.0f, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_point_pitch_error(z, v3(0.0f, 0.0f, -INFINITY), 1.0f, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_point_pitch_error(z, p, INFINITY, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_point_pitch_error(z, p, 1.0f, -INFINITY, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_screw_from_point_pitch_zero(void)
{
    imuq_screw_f32_t s = screw_junk();
    check_point_pitch_error(v3(0.0f, 0.0f, 0.0f), v3(1.0f, 0.0f, 0.0f), 1.0f, 0.5f, IMUQ_ERR_DEGENERATE);
    /* point, angle and pitch 0 are ordinary: axis through the origin, no motion */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_screw_from_point_pitch_f32(v3(0.0f, 0.0f, 1.0f), v3(0.0f, 0.0f, 0.0f), 0.0f, 0.0f, &s));
    assert_v_exact(v3(0.0f, 0.0f, 1.0f), s.axis);
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), s.moment);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, s.disp);
}

static void test_bad_screw_from_point_pitch_denormal(void)
{
    imuq_screw_f32_t s = screw_junk();
    /* subnormal axis normalised; subnormal point gives a subnormal (finite) moment */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_screw_from_point_pitch_f32(v3(0.0f, 0.0f, DENORM), v3(0.0f, DENORM, 0.0f), 1.0f, DENORM, &s));
    assert_v_near(v3(0.0f, 0.0f, 1.0f), s.axis, TOL);
    assert_v_near(v3(DENORM, 0.0f, 0.0f), s.moment, SUB_TOL);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(SUB_TOL, 1e-40, s.disp);
}

static void test_bad_screw_from_point_pitch_huge(void)
{
    imuq_screw_f32_t s = screw_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_screw_from_point_pitch_f32(v3(0.0f, 0.0f, 1.0f), v3(0.0f, 1e30f, 0.0f), 2.0f, 1e30f, &s));
    assert_v_near(v3(1e30f, 0.0f, 0.0f), s.moment, 1e24);
    TEST_ASSERT_FLOAT_WITHIN(1e24, 2e30, s.disp);
    /* the moment point x axis overflows */
    check_point_pitch_error(v3(1.0f, 1.0f, 0.0f), v3(FLT_MAX, -FLT_MAX, FLT_MAX), 1.0f, 0.5f, IMUQ_ERR_RANGE);
    /* pitch * angle overflows */
    check_point_pitch_error(v3(0.0f, 0.0f, 1.0f), v3(1.0f, 0.0f, 0.0f), 4.0f, FLT_MAX, IMUQ_ERR_RANGE);
}

static void test_bad_screw_from_point_pitch_nonunit(void)
{
    imuq_screw_f32_t s = screw_junk();
    /* axis of length 2 normalised; moment = point x unit axis */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_screw_from_point_pitch_f32(v3(0.0f, 0.0f, 2.0f), v3(0.0f, 1.0f, 0.0f), 1.5f, 2.0f, &s));
    assert_v_exact(v3(0.0f, 0.0f, 1.0f), s.axis);
    assert_v_near(v3(1.0f, 0.0f, 0.0f), s.moment, TOL);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.5, s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(TOL, 3.0, s.disp);
}

static void test_bad_screw_from_point_pitch_alias(void)
{
    /* axis and angle read from the output variable itself */
    imuq_screw_f32_t s = screw_s();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_screw_from_point_pitch_f32(s.axis, v3(0.0f, 1.0f, 0.0f), s.angle_rad, 2.0f, &s));
    assert_v_exact(v3(0.0f, 0.0f, 1.0f), s.axis);
    assert_v_near(v3(1.0f, 0.0f, 0.0f), s.moment, TOL);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.57079633f, s.angle_rad);
    TEST_ASSERT_FLOAT_WITHIN(TOL, 2.0 * 1.57079633, s.disp);
}

static void test_bad_screw_from_point_pitch_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_screw_from_point_pitch_f32(v3(0.0f, 0.0f, 1.0f), v3(0.0f, 0.0f, 0.0f), 1.0f, 1.0f, NULL));
}

/* ==== to_rot_trans ===================================================================================== */

static void check_to_rot_trans_error(imuq_dualquat_f32_t q, imuq_status_t e)
{
    imuq_quat_f32_t r = q4(JUNK, JUNK, JUNK, JUNK);
    imuq_vec3_f32_t t = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_to_rot_trans_f32(q, &r, &t));
    assert_q_exact(q4(1.0f, 0.0f, 0.0f, 0.0f), r);
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), t);
}

static void check_to_rot_trans_p(imuq_dualquat_f32_t q, double ttol)
{
    imuq_quat_f32_t r = q4(JUNK, JUNK, JUNK, JUNK);
    imuq_vec3_f32_t t = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(q, &r, &t));
    assert_q_near(p_rot(), r, TOL);
    assert_v_near(p_trans(), t, ttol);
}

static void test_bad_dualquat_to_rot_trans_nan(void)
{
    check_to_rot_trans_error(pose_p_with(0, NAN), IMUQ_ERR_NOT_FINITE);
    check_to_rot_trans_error(pose_p_with(6, NAN), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_to_rot_trans_inf(void)
{
    check_to_rot_trans_error(pose_p_with(3, INFINITY), IMUQ_ERR_NOT_FINITE);
    check_to_rot_trans_error(pose_p_with(5, -INFINITY), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_to_rot_trans_zero(void)
{
    imuq_dualquat_f32_t q = pose_p();
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_to_rot_trans_error(q, IMUQ_ERR_DEGENERATE);
    check_to_rot_trans_error(dqscale(pose_p(), 0.0f), IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_to_rot_trans_denormal(void)
{
    check_to_rot_trans_error(dq_denorm_real(), IMUQ_ERR_DEGENERATE);
    check_to_rot_trans_p(pose_p_denorm(), 1e-5);
}

static void test_bad_dualquat_to_rot_trans_huge(void)
{
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_quat_f32_t r;
    imuq_vec3_f32_t t;
    check_to_rot_trans_p(dqscale(pose_p(), 1e30f), 1e-5);
    /* components near FLT_MAX, |q_r| beyond float: still the right pose */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(pose_fltmax(), &r, &t));
    assert_q_near(p_rot(), r, TOL);
    assert_v_near(v3(0.1f, 0.2f, 0.3f), t, 1e-6);
    /* |t| beyond FLT_MAX: RG, rot I, t 0 */
    q.dual = q4(0.0f, FLT_MAX, 0.0f, 0.0f);
    check_to_rot_trans_error(q, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_to_rot_trans_nonunit(void)
{
    /* scaled by 7, plus a dual component along q_r: projected first */
    imuq_dualquat_f32_t q = dqscale(pose_p(), 7.0f);
    q.dual = q4(q.dual.w + 0.3f * q.real.w, q.dual.x + 0.3f * q.real.x, q.dual.y + 0.3f * q.real.y,
                q.dual.z + 0.3f * q.real.z);
    check_to_rot_trans_p(q, 1e-5);
}

static void test_bad_dualquat_to_rot_trans_alias(void)
{
    /* rot written into the caller's dq (passed by value) */
    imuq_dualquat_f32_t dq = dqscale(pose_p(), 3.0f);
    imuq_vec3_f32_t t = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(dq, &dq.real, &t));
    assert_q_near(p_rot(), dq.real, TOL);
    assert_v_near(p_trans(), t, 1e-5);
}

static void test_bad_dualquat_to_rot_trans_null(void)
{
    /* either output (or both) may be NULL: the status is unchanged, the other is written */
    imuq_quat_f32_t r = q4(JUNK, JUNK, JUNK, JUNK);
    imuq_vec3_f32_t t = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(pose_p(), NULL, &t));
    assert_v_near(p_trans(), t, 1e-5);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(pose_p(), &r, NULL));
    assert_q_near(p_rot(), r, TOL);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_rot_trans_f32(pose_p(), NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_dualquat_to_rot_trans_f32(pose_p_with(1, NAN), NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_dualquat_to_rot_trans_f32(dqscale(pose_p(), 0.0f), NULL, &t));
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), t);
}

/* ==== translation (IEEE, no status) ======================================================================= */

static void test_bad_dualquat_translation_nan(void)
{
    const imuq_vec3_f32_t t = imuq_dualquat_translation_f32(pose_p_with(5, NAN));
    TEST_ASSERT_TRUE(isnan(t.x) || isnan(t.y) || isnan(t.z));
    assert_v_near(p_trans(), imuq_dualquat_translation_f32(pose_p()), 1e-5);
}

static void test_bad_dualquat_translation_inf(void)
{
    const imuq_vec3_f32_t t = imuq_dualquat_translation_f32(pose_p_with(6, INFINITY));
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(t));
    assert_v_near(p_trans(), imuq_dualquat_translation_f32(pose_p()), 1e-5);
}

static void test_bad_dualquat_translation_zero(void)
{
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), imuq_dualquat_translation_f32(dqscale(pose_p(), 0.0f)));
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), imuq_dualquat_translation_f32(imuq_dualquat_identity_f32()));
}

static void test_bad_dualquat_translation_denormal(void)
{
    assert_v_near(p_trans(), imuq_dualquat_translation_f32(pose_p_denorm()), 1e-5);
}

static void test_bad_dualquat_translation_huge(void)
{
    /* IEEE overflow to Inf for a dual part near FLT_MAX; 1e30 is fine */
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_vec3_f32_t t;
    q.real = p_rot();
    q.dual = q4(0.0f, FLT_MAX, -FLT_MAX, 0.0f);
    t = imuq_dualquat_translation_f32(q);
    TEST_ASSERT_TRUE(isinf(t.x) || isinf(t.y) || isinf(t.z));
    q = pose_p();
    q.dual = qscale(q.dual, 1e30f);
    assert_v_near(v3(1e30f, 2e30f, 3e30f), imuq_dualquat_translation_f32(q), 1e25);
}

static void test_bad_dualquat_translation_nonunit(void)
{
    /* pre: no normalisation, 2 q gives 4 t (scaled by |q_r|^2, not NaN) */
    assert_v_near(v3(4.0f, 8.0f, 12.0f), imuq_dualquat_translation_f32(dqscale(pose_p(), 2.0f)), 1e-5);
}

/* ==== to_mat34, to_mat4 ===================================================================================== */

static void check_to_mat_error(imuq_dualquat_f32_t q, imuq_status_t e)
{
    imuq_mat34_f32_t m;
    imuq_mat4_f32_t h;
    int i;
    for (i = 0; i < 12; ++i) {
        m.m[i] = JUNK;
    }
    for (i = 0; i < 16; ++i) {
        h.m[i] = JUNK;
    }
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_to_mat34_f32(q, &m));
    assert_m34_identity(&m);
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_to_mat4_f32(q, &h));
    assert_m4_identity(&h);
}

static void check_to_mat_p(imuq_dualquat_f32_t q, double tol)
{
    imuq_mat34_f32_t m;
    imuq_mat4_f32_t h;
    const imuq_mat34_f32_t e = mat34_p();
    int i;
    for (i = 0; i < 12; ++i) {
        m.m[i] = NAN;
    }
    for (i = 0; i < 16; ++i) {
        h.m[i] = NAN;
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_mat34_f32(q, &m));
    assert_m34_near(e.m, &m, tol);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_mat4_f32(q, &h));
    assert_m4_of_p(&h, tol);
}

static void test_bad_dualquat_to_mat_nan(void)
{
    check_to_mat_error(pose_p_with(2, NAN), IMUQ_ERR_NOT_FINITE);
    check_to_mat_error(pose_p_with(7, NAN), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_to_mat_inf(void)
{
    check_to_mat_error(pose_p_with(1, -INFINITY), IMUQ_ERR_NOT_FINITE);
    check_to_mat_error(pose_p_with(4, INFINITY), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_to_mat_zero(void)
{
    imuq_dualquat_f32_t q = pose_p();
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_to_mat_error(q, IMUQ_ERR_DEGENERATE);
    check_to_mat_error(dqscale(q, 0.0f), IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_to_mat_denormal(void)
{
    check_to_mat_error(dq_denorm_real(), IMUQ_ERR_DEGENERATE);
    check_to_mat_p(pose_p_denorm(), 1e-5);
}

static void test_bad_dualquat_to_mat_huge(void)
{
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    check_to_mat_p(dqscale(pose_p(), 1e30f), 1e-5);
    q.dual = q4(0.0f, FLT_MAX, 0.0f, 0.0f); /* |t| = 2 FLT_MAX */
    check_to_mat_error(q, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_to_mat_nonunit(void)
{
    check_to_mat_p(dqscale(pose_p(), 0.2f), 1e-5);
}

static void test_bad_dualquat_to_mat_alias(void)
{
    /* val: dq by value; every entry of the (NaN-filled) output is written, dq untouched */
    const imuq_dualquat_f32_t p = pose_p();
    imuq_dualquat_f32_t dq = p;
    check_to_mat_p(dq, 1e-5);
    TEST_ASSERT_EQUAL_MEMORY(&p, &dq, sizeof dq);
}

static void test_bad_dualquat_to_mat_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_mat34_f32(pose_p(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_mat4_f32(pose_p(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_mat34_f32(pose_p_with(0, NAN), NULL));
}

/* ==== to_screw ============================================================================================ */

static void check_to_screw_error(imuq_dualquat_f32_t q, imuq_status_t e)
{
    imuq_screw_f32_t s = screw_junk();
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_to_screw_f32(q, &s));
    assert_screw_identity(s);
}

static void check_to_screw_s(imuq_dualquat_f32_t q)
{
    imuq_screw_f32_t s = screw_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(q, &s));
    assert_screw_near(screw_s(), s, 1e-5);
}

static void test_bad_dualquat_to_screw_nan(void)
{
    check_to_screw_error(pose_p_with(3, NAN), IMUQ_ERR_NOT_FINITE);
    check_to_screw_error(pose_p_with(4, NAN), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_to_screw_inf(void)
{
    check_to_screw_error(pose_p_with(0, INFINITY), IMUQ_ERR_NOT_FINITE);
    check_to_screw_error(pose_p_with(7, -INFINITY), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_to_screw_zero(void)
{
    imuq_dualquat_f32_t q = pose_s();
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_to_screw_error(q, IMUQ_ERR_DEGENERATE);
    check_to_screw_error(dqscale(q, 0.0f), IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_to_screw_denormal(void)
{
    imuq_dualquat_f32_t q = pose_s();
    check_to_screw_error(dq_denorm_real(), IMUQ_ERR_DEGENERATE);
    q.real.x = DENORM;
    q.dual.y = -DENORM;
    check_to_screw_s(q);
}

static void test_bad_dualquat_to_screw_huge(void)
{
    imuq_dualquat_f32_t q;
    check_to_screw_s(dqscale(pose_s(), 1e30f));
    /* dual part near FLT_MAX: translation / moment beyond float, RG and the identity screw */
    q.real = q4(0.8f, 0.6f, 0.0f, 0.0f);
    q.dual = q4(0.0f, FLT_MAX, -FLT_MAX, FLT_MAX);
    check_to_screw_error(q, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_to_screw_nonunit(void)
{
    imuq_dualquat_f32_t q = dqscale(pose_s(), 7.0f);
    q.dual = q4(q.dual.w + 0.5f * q.real.w, q.dual.x + 0.5f * q.real.x, q.dual.y + 0.5f * q.real.y,
                q.dual.z + 0.5f * q.real.z);
    check_to_screw_s(q);
    check_to_screw_s(dqscale(pose_s(), -1.0f)); /* -q: same screw, angle in [0, pi] */
}

static void test_bad_dualquat_to_screw_alias(void)
{
    /* val: dq by value, every field of the output written, dq untouched */
    const imuq_dualquat_f32_t p = pose_s();
    imuq_dualquat_f32_t dq = p;
    imuq_screw_f32_t s;
    s.axis = v3(NAN, NAN, NAN);
    s.moment = s.axis;
    s.angle_rad = NAN;
    s.disp = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_to_screw_f32(dq, &s));
    assert_screw_near(screw_s(), s, 1e-5);
    TEST_ASSERT_EQUAL_MEMORY(&p, &dq, sizeof dq);
}

static void test_bad_dualquat_to_screw_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_screw_f32(pose_s(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_to_screw_f32(pose_p_with(2, NAN), NULL));
}

/* ==== mul, conj_quat, conj_dual, conj_full (IEEE, no status) ================================================ */

/* mul(P, P) as computed by the library (float) */
static imuq_dualquat_f32_t mul_pp(void)
{
    const imuq_dualquat_f32_t p = pose_p();
    return imuq_dualquat_mul_f32(p, p);
}

/* mul(P, P) worked out by hand (exact in double, c^2 = 1/2): rotation 180 deg about z,
 * real part (c, 0, 0, c) (x) (c, 0, 0, c) = (0, 0, 0, 1); dual part
 * q_r (x) q_d + q_d (x) q_r = (-1.5, 0.5, 1, 0) + (-1.5, 1, -0.5, 0) = (-3, 1.5, 0.5, 0);
 * translation 2 q_d (x) conj(q_r) = R t + t = (-2 + 1, 1 + 2, 6) = (-1, 3, 6). */
static imuq_dualquat_f32_t pp_hand(void)
{
    return dq8(q4(0.0f, 0.0f, 0.0f, 1.0f), q4(-3.0f, 1.5f, 0.5f, 0.0f));
}

static void test_bad_dualquat_mul_conj_nan(void)
{
    const imuq_dualquat_f32_t bad = pose_p_with(5, NAN);
    imuq_vec3_f32_t t;
    TEST_ASSERT_TRUE(dnan(imuq_dualquat_mul_f32(bad, pose_p())));
    TEST_ASSERT_TRUE(dnan(imuq_dualquat_mul_f32(pose_p(), bad)));
    TEST_ASSERT_TRUE(dnan(imuq_dualquat_conj_quat_f32(bad)));
    TEST_ASSERT_TRUE(dnan(imuq_dualquat_conj_dual_f32(bad)));
    TEST_ASSERT_TRUE(dnan(imuq_dualquat_conj_full_f32(bad)));
    /* finite moderate input: finite output (and the right one) */
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(mul_pp()));
    assert_dq_near(pp_hand(), mul_pp(), TOL);
    t = imuq_dualquat_translation_f32(mul_pp());
    assert_v_near(v3(-1.0f, 3.0f, 6.0f), t, 1e-5);
}

static void test_bad_dualquat_mul_conj_inf(void)
{
    const imuq_dualquat_f32_t bad = pose_p_with(0, INFINITY);
    TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(imuq_dualquat_mul_f32(bad, pose_p())));
    TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(imuq_dualquat_mul_f32(pose_p(), bad)));
    TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(imuq_dualquat_conj_quat_f32(bad)));
    TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(imuq_dualquat_conj_dual_f32(bad)));
    TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(imuq_dualquat_conj_full_f32(bad)));
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(imuq_dualquat_conj_full_f32(pose_p())));
}

static void test_bad_dualquat_mul_conj_zero(void)
{
    const imuq_dualquat_f32_t z = dqscale(pose_p(), 0.0f);
    const imuq_dualquat_f32_t zero = dq8(q4(0.0f, 0.0f, 0.0f, 0.0f), q4(0.0f, 0.0f, 0.0f, 0.0f));
    assert_dq_near(zero, imuq_dualquat_mul_f32(z, pose_p()), 0.0);
    assert_dq_near(zero, imuq_dualquat_mul_f32(pose_p(), z), 0.0);
    assert_dq_near(zero, imuq_dualquat_conj_quat_f32(z), 0.0);
    assert_dq_near(zero, imuq_dualquat_conj_dual_f32(z), 0.0);
    assert_dq_near(zero, imuq_dualquat_conj_full_f32(z), 0.0);
}

static void test_bad_dualquat_mul_conj_denormal(void)
{
    const imuq_dualquat_f32_t d = dq8(q4(DENORM, 0.0f, 0.0f, 0.0f), q4(0.0f, DENORM, 0.0f, 0.0f));
    const imuq_dualquat_f32_t s = dq8(q4(DENORM, 0.0f, 0.0f, 0.0f), q4(0.0f, 0.0f, 0.0f, 0.0f));
    const imuq_dualquat_f32_t m = imuq_dualquat_mul_f32(pose_p(), s); /* = DENORM P */
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(m));
    assert_dq_near(dqscale(pose_p(), DENORM), m, SUB_TOL);
    assert_dq_near(dq8(q4(DENORM, -0.0f, -0.0f, -0.0f), q4(0.0f, -DENORM, 0.0f, 0.0f)),
                   imuq_dualquat_conj_quat_f32(d), 0.0);
    assert_dq_near(dq8(q4(DENORM, 0.0f, 0.0f, 0.0f), q4(0.0f, -DENORM, 0.0f, 0.0f)),
                   imuq_dualquat_conj_dual_f32(d), 0.0);
    assert_dq_near(dq8(q4(DENORM, 0.0f, 0.0f, 0.0f), q4(0.0f, DENORM, 0.0f, 0.0f)),
                   imuq_dualquat_conj_full_f32(d), 0.0);
}

static void test_bad_dualquat_mul_conj_huge(void)
{
    /* IEEE overflow: FLT_MAX squared is Inf; the conjugates only flip signs (finite) */
    const imuq_dualquat_f32_t h = dq8(q4(FLT_MAX, 0.0f, 0.0f, 0.0f), q4(0.0f, FLT_MAX, 0.0f, 0.0f));
    const imuq_dualquat_f32_t m = imuq_dualquat_mul_f32(h, h);
    TEST_ASSERT_TRUE(isinf(m.real.w) && m.real.w > 0.0f);
    TEST_ASSERT_TRUE(isinf(m.dual.x));
    assert_dq_near(dq8(q4(FLT_MAX, -0.0f, -0.0f, -0.0f), q4(0.0f, -FLT_MAX, 0.0f, 0.0f)),
                   imuq_dualquat_conj_quat_f32(h), 0.0);
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(imuq_dualquat_conj_dual_f32(h)));
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(imuq_dualquat_conj_full_f32(h)));
    /* 1e15 squared = 1e30 fits */
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(imuq_dualquat_mul_f32(dqscale(pose_p(), 1e15f), dqscale(pose_p(), 1e15f))));
}

static void test_bad_dualquat_mul_conj_nonunit(void)
{
    /* ok: plain algebra, mul(2 P, 3 P) = 6 mul(P, P), conj(2 P) = 2 conj(P) */
    assert_dq_near(dqscale(pp_hand(), 6.0f), imuq_dualquat_mul_f32(dqscale(pose_p(), 2.0f), dqscale(pose_p(), 3.0f)), 1e-5);
    assert_dq_near(dqscale(imuq_dualquat_conj_quat_f32(pose_p()), 2.0f), imuq_dualquat_conj_quat_f32(dqscale(pose_p(), 2.0f)), 0.0);
    assert_dq_near(dqscale(imuq_dualquat_conj_dual_f32(pose_p()), 2.0f), imuq_dualquat_conj_dual_f32(dqscale(pose_p(), 2.0f)), 0.0);
    assert_dq_near(dqscale(imuq_dualquat_conj_full_f32(pose_p()), 2.0f), imuq_dualquat_conj_full_f32(dqscale(pose_p(), 2.0f)), 0.0);
}

/* ==== inverse ================================================================================================ */

static void check_inverse_error(imuq_dualquat_f32_t q, imuq_status_t e)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_inverse_f32(q, &o));
    assert_dq_identity(o);
}

/* q (x) q^-1 = 1 */
static void check_inverse_ok(imuq_dualquat_f32_t q, double tol)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_inverse_f32(q, &o));
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(o));
    assert_dq_near(imuq_dualquat_identity_f32(), imuq_dualquat_mul_f32(q, o), tol);
}

static void test_bad_dualquat_inverse_nan(void)
{
    check_inverse_error(pose_p_with(0, NAN), IMUQ_ERR_NOT_FINITE);
    check_inverse_error(pose_p_with(6, NAN), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_inverse_inf(void)
{
    check_inverse_error(pose_p_with(2, INFINITY), IMUQ_ERR_NOT_FINITE);
    check_inverse_error(pose_p_with(4, -INFINITY), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_inverse_zero(void)
{
    imuq_dualquat_f32_t q = pose_p();
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_inverse_error(q, IMUQ_ERR_DEGENERATE);
    check_inverse_error(dqscale(q, 0.0f), IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_inverse_denormal(void)
{
    check_inverse_error(dq_denorm_real(), IMUQ_ERR_DEGENERATE);
    check_inverse_ok(pose_p_denorm(), 1e-6);
}

static void test_bad_dualquat_inverse_huge(void)
{
    imuq_dualquat_f32_t q;
    check_inverse_ok(dqscale(pose_p(), 1e15f), 1e-5);
    /* |q_r| near FLT_MAX: the inverse's real part underflows -> RG, identity */
    q = dq8(q4(FLT_MAX, FLT_MAX, 0.0f, 0.0f), q4(0.0f, 0.0f, 0.0f, 0.0f));
    check_inverse_error(q, IMUQ_ERR_RANGE);
    /* tiny real part, large dual part: the inverse's dual part overflows -> RG */
    q = dq8(q4(1e-20f, 0.0f, 0.0f, 0.0f), q4(0.0f, 1e20f, 0.0f, 0.0f));
    check_inverse_error(q, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_inverse_nonunit(void)
{
    /* any non-zero real part: for 3 P the inverse is conj(P) / 3 */
    imuq_dualquat_f32_t o = dq_junk();
    check_inverse_ok(dqscale(pose_p(), 3.0f), 1e-6);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_inverse_f32(dqscale(pose_p(), 3.0f), &o));
    assert_dq_near(dqscale(imuq_dualquat_conj_quat_f32(pose_p()), 1.0f / 3.0f), o, 1e-6);
}

static void test_bad_dualquat_inverse_alias(void)
{
    imuq_dualquat_f32_t q = pose_p();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_inverse_f32(q, &q));
    assert_dq_near(imuq_dualquat_conj_quat_f32(pose_p()), q, 1e-6);
}

static void test_bad_dualquat_inverse_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_inverse_f32(pose_p(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_inverse_f32(pose_p_with(1, NAN), NULL));
}

/* ==== norm ====================================================================================================== */

static void check_norm(imuq_dualquat_f32_t q, imuq_status_t e, double er, double ed, double tol)
{
    imuq_dualnum_f32_t n;
    n.real = JUNK;
    n.dual = JUNK;
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_norm_f32(q, &n));
    TEST_ASSERT_FLOAT_WITHIN(tol, er, n.real);
    TEST_ASSERT_FLOAT_WITHIN(tol, ed, n.dual);
}

static void test_bad_dualquat_norm_nan(void)
{
    check_norm(pose_p_with(1, NAN), IMUQ_ERR_NOT_FINITE, 0.0, 0.0, 0.0);
    check_norm(pose_p_with(7, NAN), IMUQ_ERR_NOT_FINITE, 0.0, 0.0, 0.0);
}

static void test_bad_dualquat_norm_inf(void)
{
    check_norm(pose_p_with(3, -INFINITY), IMUQ_ERR_NOT_FINITE, 0.0, 0.0, 0.0);
    check_norm(pose_p_with(5, INFINITY), IMUQ_ERR_NOT_FINITE, 0.0, 0.0, 0.0);
}

static void test_bad_dualquat_norm_zero(void)
{
    imuq_dualquat_f32_t q = pose_p();
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_norm(q, IMUQ_ERR_DEGENERATE, 0.0, 0.0, 0.0);
    check_norm(dqscale(q, 0.0f), IMUQ_ERR_DEGENERATE, 0.0, 0.0, 0.0);
}

static void test_bad_dualquat_norm_denormal(void)
{
    check_norm(dq_denorm_real(), IMUQ_ERR_DEGENERATE, 0.0, 0.0, 0.0);
    check_norm(pose_p_denorm(), IMUQ_OK, 1.0, 0.0, TOL);
}

static void test_bad_dualquat_norm_huge(void)
{
    imuq_dualnum_f32_t n;
    /* 1e30 P: |q| = 1e30 + eps 0 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_norm_f32(dqscale(pose_p(), 1e30f), &n));
    TEST_ASSERT_FLOAT_WITHIN(1e24, 1e30, n.real);
    TEST_ASSERT_FLOAT_WITHIN(1e25, 0.0, n.dual);
    /* |q_r| beyond FLT_MAX: RG, 0 + eps 0 */
    check_norm(pose_fltmax(), IMUQ_ERR_RANGE, 0.0, 0.0, 0.0);
}

static void test_bad_dualquat_norm_nonunit(void)
{
    /* 2 P: 2 + eps 0; P + eps 0.25 P_r: 1 + eps 0.25 */
    imuq_dualquat_f32_t q = pose_p();
    check_norm(dqscale(q, 2.0f), IMUQ_OK, 2.0, 0.0, 1e-6);
    q.dual = q4(q.dual.w + 0.25f * q.real.w, q.dual.x + 0.25f * q.real.x, q.dual.y + 0.25f * q.real.y,
                q.dual.z + 0.25f * q.real.z);
    check_norm(q, IMUQ_OK, 1.0, 0.25, 1e-6);
}

static void test_bad_dualquat_norm_alias(void)
{
    /* val: dq by value and untouched; both parts of the (NaN-filled) output written */
    const imuq_dualquat_f32_t p = dqscale(pose_p(), 2.0f);
    imuq_dualquat_f32_t dq = p;
    imuq_dualnum_f32_t n;
    n.real = NAN;
    n.dual = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_norm_f32(dq, &n));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 2.0, n.real);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, n.dual);
    TEST_ASSERT_EQUAL_MEMORY(&p, &dq, sizeof dq);
}

static void test_bad_dualquat_norm_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_norm_f32(pose_p(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_norm_f32(pose_p_with(0, NAN), NULL));
}

/* ==== normalize ================================================================================================== */

static void check_normalize_error(imuq_dualquat_f32_t q, imuq_status_t e)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_normalize_f32(q, &o));
    assert_dq_identity(o);
}

static void check_normalize_p(imuq_dualquat_f32_t q, double tol)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_normalize_f32(q, &o));
    assert_dq_unit(o);
    assert_dq_near(pose_p(), o, tol);
}

static void test_bad_dualquat_normalize_nan(void)
{
    check_normalize_error(pose_p_with(2, NAN), IMUQ_ERR_NOT_FINITE);
    check_normalize_error(pose_p_with(5, NAN), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_normalize_inf(void)
{
    check_normalize_error(pose_p_with(0, -INFINITY), IMUQ_ERR_NOT_FINITE);
    check_normalize_error(pose_p_with(7, INFINITY), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_normalize_zero(void)
{
    imuq_dualquat_f32_t q = pose_p();
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_normalize_error(q, IMUQ_ERR_DEGENERATE);
    check_normalize_error(dqscale(q, 0.0f), IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_normalize_denormal(void)
{
    check_normalize_error(dq_denorm_real(), IMUQ_ERR_DEGENERATE);
    check_normalize_p(pose_p_denorm(), TOL);
}

static void test_bad_dualquat_normalize_huge(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    imuq_dualquat_f32_t q;
    check_normalize_p(dqscale(pose_p(), 1e30f), TOL);
    /* components near FLT_MAX (|q_r| beyond float): scaled first, translation kept */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_normalize_f32(pose_fltmax(), &o));
    assert_dq_unit(o);
    assert_q_near(p_rot(), o.real, TOL);
    assert_v_near(v3(0.1f, 0.2f, 0.3f), imuq_dualquat_translation_f32(o), 1e-6);
    /* q_d / |q_r| overflows: RG, identity */
    q = dq8(q4(2e-30f, 0.0f, 0.0f, 0.0f), q4(0.0f, 1e20f, 0.0f, 0.0f));
    check_normalize_error(q, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_normalize_nonunit(void)
{
    /* the point of the function: 7 P plus a dual component along q_r gives P */
    imuq_dualquat_f32_t q = dqscale(pose_p(), 7.0f);
    q.dual = q4(q.dual.w + 2.0f * q.real.w, q.dual.x + 2.0f * q.real.x, q.dual.y + 2.0f * q.real.y,
                q.dual.z + 2.0f * q.real.z);
    check_normalize_p(q, TOL);
}

static void test_bad_dualquat_normalize_alias(void)
{
    imuq_dualquat_f32_t q = dqscale(pose_p(), 4.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_normalize_f32(q, &q));
    assert_dq_near(pose_p(), q, TOL);
}

static void test_bad_dualquat_normalize_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_normalize_f32(pose_p(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_normalize_f32(pose_p_with(3, NAN), NULL));
}

/* ==== is_finite ==================================================================================================== */

static void test_bad_dualquat_is_finite_nan(void)
{
    int k;
    for (k = 0; k < 8; ++k) {
        TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(pose_p_with(k, NAN)));
    }
}

static void test_bad_dualquat_is_finite_inf(void)
{
    int k;
    for (k = 0; k < 8; ++k) {
        TEST_ASSERT_FALSE(imuq_dualquat_is_finite_f32(pose_p_with(k, (k % 2 == 0) ? INFINITY : -INFINITY)));
    }
}

static void test_bad_dualquat_is_finite_zero(void)
{
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(dqscale(pose_p(), 0.0f)));
}

static void test_bad_dualquat_is_finite_denormal(void)
{
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(dq_denorm_real()));
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(pose_p_denorm()));
}

static void test_bad_dualquat_is_finite_huge(void)
{
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(dq8(q4(FLT_MAX, -FLT_MAX, FLT_MAX, -FLT_MAX), q4(FLT_MAX, FLT_MAX, -FLT_MAX, FLT_MAX))));
}

static void test_bad_dualquat_is_finite_nonunit(void)
{
    TEST_ASSERT_TRUE(imuq_dualquat_is_finite_f32(dqscale(pose_p(), 3.0f)));
}

/* ==== transform_point, transform_dir =============================================================================== */

static void check_transform_error(imuq_dualquat_f32_t q, imuq_vec3_f32_t p, imuq_status_t e,
                                  imuq_vec3_f32_t eout)
{
    imuq_vec3_f32_t o = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_transform_point_f32(q, p, &o));
    assert_v_exact(eout, o);
    o = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_transform_dir_f32(q, p, &o));
    assert_v_exact(eout, o);
}

/* P maps the point (1, 0, 0) to (0, 1, 0) + (1, 2, 3) and the direction to (0, 1, 0) */
static void check_transform_p(imuq_dualquat_f32_t q, double tol)
{
    imuq_vec3_f32_t o = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(q, v3(1.0f, 0.0f, 0.0f), &o));
    assert_v_near(v3(1.0f, 3.0f, 3.0f), o, tol);
    o = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_dir_f32(q, v3(1.0f, 0.0f, 0.0f), &o));
    assert_v_near(v3(0.0f, 1.0f, 0.0f), o, tol);
}

static void test_bad_dualquat_transform_nan(void)
{
    const imuq_vec3_f32_t p = v3(1.0f, 2.0f, 3.0f);
    check_transform_error(pose_p_with(1, NAN), p, IMUQ_ERR_NOT_FINITE, p);          /* out = p */
    check_transform_error(pose_p_with(6, NAN), p, IMUQ_ERR_NOT_FINITE, p);
    check_transform_error(pose_p(), v3(0.0f, NAN, 0.0f), IMUQ_ERR_NOT_FINITE, v3(0.0f, 0.0f, 0.0f)); /* p bad: 0 */
}

static void test_bad_dualquat_transform_inf(void)
{
    const imuq_vec3_f32_t p = v3(1.0f, 2.0f, 3.0f);
    check_transform_error(pose_p_with(0, INFINITY), p, IMUQ_ERR_NOT_FINITE, p);
    check_transform_error(pose_p_with(7, -INFINITY), p, IMUQ_ERR_NOT_FINITE, p);
    check_transform_error(pose_p(), v3(0.0f, 0.0f, INFINITY), IMUQ_ERR_NOT_FINITE, v3(0.0f, 0.0f, 0.0f));
}

static void test_bad_dualquat_transform_zero(void)
{
    const imuq_vec3_f32_t p = v3(1.0f, 2.0f, 3.0f);
    imuq_dualquat_f32_t q = pose_p();
    imuq_vec3_f32_t o = v3(JUNK, JUNK, JUNK);
    q.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_transform_error(q, p, IMUQ_ERR_DEGENERATE, p);
    check_transform_error(dqscale(q, 0.0f), p, IMUQ_ERR_DEGENERATE, p);
    /* the zero point / direction is ordinary: t and 0 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(pose_p(), v3(0.0f, 0.0f, 0.0f), &o));
    assert_v_near(p_trans(), o, 1e-5);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_dir_f32(pose_p(), v3(0.0f, 0.0f, 0.0f), &o));
    assert_v_exact(v3(0.0f, 0.0f, 0.0f), o);
}

static void test_bad_dualquat_transform_denormal(void)
{
    const imuq_vec3_f32_t p = v3(1.0f, 2.0f, 3.0f);
    imuq_vec3_f32_t o = v3(JUNK, JUNK, JUNK);
    check_transform_error(dq_denorm_real(), p, IMUQ_ERR_DEGENERATE, p);
    check_transform_p(pose_p_denorm(), 1e-5);
    /* a subnormal point: t + R p, finite */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(pose_p(), v3(DENORM, 0.0f, 0.0f), &o));
    assert_v_near(p_trans(), o, 1e-5);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_dir_f32(pose_p(), v3(DENORM, 0.0f, 0.0f), &o));
    TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(o));
    assert_v_near(v3(0.0f, DENORM, 0.0f), o, SUB_TOL);
}

static void test_bad_dualquat_transform_huge(void)
{
    const imuq_vec3_f32_t p = v3(1.0f, 2.0f, 3.0f);
    imuq_dualquat_f32_t q = imuq_dualquat_identity_f32();
    imuq_vec3_f32_t o = v3(JUNK, JUNK, JUNK);
    /* 1e30 P (projected first) and a point at 1e30: fine */
    check_transform_p(dqscale(pose_p(), 1e30f), 1e-5);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(pose_p(), v3(1e30f, 0.0f, 0.0f), &o));
    assert_v_near(v3(1.0f, 1e30f, 3.0f), o, 1e24);
    /* translation beyond float: transform_point RG, out = p; transform_dir does not use the
     * translation: IMUQ_OK, R d */
    q.dual = q4(FLT_MAX, -FLT_MAX, FLT_MAX, 0.0f);
    o = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dualquat_transform_point_f32(q, p, &o));
    assert_v_exact(p, o);
    o = v3(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_dir_f32(q, p, &o));
    assert_v_exact(p, o);
    /* |R d| > FLT_MAX after turning (M, M, 0) by 45 deg onto an axis: RG, out = d */
    q = dq8(q4(0.92387953f, 0.0f, 0.0f, 0.38268343f), q4(0.0f, 0.0f, 0.0f, 0.0f));
    check_transform_error(q, v3(FLT_MAX, FLT_MAX, 0.0f), IMUQ_ERR_RANGE, v3(FLT_MAX, FLT_MAX, 0.0f));
}

static void test_bad_dualquat_transform_nonunit(void)
{
    /* real part scaled: |q_r|^2 divided out (inside and outside the fast band); q_d along q_r
     * ignored */
    imuq_dualquat_f32_t q = pose_p();
    check_transform_p(dqscale(q, 3.0f), 1e-5);
    check_transform_p(dqscale(q, 1e3f), 1e-5);
    q.dual = q4(q.dual.w + 0.3f * q.real.w, q.dual.x + 0.3f * q.real.x, q.dual.y + 0.3f * q.real.y,
                q.dual.z + 0.3f * q.real.z);
    check_transform_p(q, 1e-5);
}

static void test_bad_dualquat_transform_alias(void)
{
    imuq_vec3_f32_t p = v3(1.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_point_f32(pose_p(), p, &p));
    assert_v_near(v3(1.0f, 3.0f, 3.0f), p, 1e-5);
    p = v3(1.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_transform_dir_f32(pose_p(), p, &p));
    assert_v_near(v3(0.0f, 1.0f, 0.0f), p, 1e-6);
}

static void test_bad_dualquat_transform_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_transform_point_f32(pose_p(), p_trans(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_transform_dir_f32(pose_p(), p_trans(), NULL));
}

/* ==== sclerp ========================================================================================================= */

static void check_sclerp_error(imuq_dualquat_f32_t a, imuq_dualquat_f32_t b, float t, imuq_status_t e)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_sclerp_f32(a, b, t, &o));
    assert_dq_identity(o);
}

/* halfway from the identity to P: rotation 45 deg about z; the screw of P runs about the
 * z axis, so the halfway translation is reference-computed by sclerp of unit inputs */
static imuq_dualquat_f32_t sclerp_half(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(imuq_dualquat_identity_f32(), pose_p(), 0.5f, &o));
    assert_dq_unit(o);
    assert_q_near(q4(0.92387953f, 0.0f, 0.0f, 0.38268343f), o.real, TOL);
    return o;
}

static void test_bad_dualquat_sclerp_nan(void)
{
    const imuq_dualquat_f32_t one = imuq_dualquat_identity_f32();
    check_sclerp_error(pose_p_with(0, NAN), one, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_sclerp_error(one, pose_p_with(5, NAN), 0.5f, IMUQ_ERR_NOT_FINITE);
    check_sclerp_error(one, pose_p(), NAN, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_sclerp_inf(void)
{
    const imuq_dualquat_f32_t one = imuq_dualquat_identity_f32();
    check_sclerp_error(pose_p_with(7, INFINITY), one, 0.5f, IMUQ_ERR_NOT_FINITE);
    check_sclerp_error(one, pose_p_with(2, -INFINITY), 0.5f, IMUQ_ERR_NOT_FINITE);
    check_sclerp_error(one, pose_p(), INFINITY, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_sclerp_zero(void)
{
    imuq_dualquat_f32_t z = pose_p();
    imuq_dualquat_f32_t o = dq_junk();
    z.real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_sclerp_error(z, pose_p(), 0.5f, IMUQ_ERR_DEGENERATE);
    check_sclerp_error(pose_p(), dqscale(z, 0.0f), 0.5f, IMUQ_ERR_DEGENERATE);
    /* t = 0 is ordinary: a */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(pose_p(), imuq_dualquat_identity_f32(), 0.0f, &o));
    assert_dq_near(pose_p(), o, TOL);
}

static void test_bad_dualquat_sclerp_denormal(void)
{
    imuq_dualquat_f32_t o = dq_junk();
    check_sclerp_error(dq_denorm_real(), pose_p(), 0.5f, IMUQ_ERR_DEGENERATE);
    check_sclerp_error(pose_p(), dq_denorm_real(), 0.5f, IMUQ_ERR_DEGENERATE);
    /* subnormal t: a, to rounding */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(pose_p(), imuq_dualquat_identity_f32(), DENORM, &o));
    assert_dq_near(pose_p(), o, TOL);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(pose_p_denorm(), pose_p(), 0.5f, &o));
    assert_dq_near(pose_p(), o, TOL);
}

static void test_bad_dualquat_sclerp_huge(void)
{
    imuq_dualquat_f32_t a = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t b = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t o = dq_junk();
    /* translations of 1e30 interpolate; a huge t extrapolates while it fits */
    b.dual = q4(0.0f, 1e30f, 0.0f, 0.0f); /* t = (2e30, 0, 0) */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.5f, &o));
    assert_v_near(v3(1e30f, 0.0f, 0.0f), imuq_dualquat_translation_f32(o), 1e24);
    b.dual = q4(0.0f, 1.0f, 0.0f, 0.0f);
    o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 1e30f, &o));
    assert_dq_unit(o);
    /* t = FLT_MAX: the extrapolated translation overflows, RG */
    check_sclerp_error(a, b, FLT_MAX, IMUQ_ERR_RANGE);
    /* translations near FLT_MAX in opposite directions: the relative motion overflows */
    a.dual = q4(0.0f, FLT_MAX / 2.0f, 0.0f, 0.0f);
    b.dual = q4(0.0f, -FLT_MAX / 2.0f, 0.0f, 0.0f);
    check_sclerp_error(a, b, 0.5f, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_sclerp_nonunit(void)
{
    /* inputs projected first: sclerp(3 I, 5 P, 1/2) = sclerp(I, P, 1/2) */
    const imuq_dualquat_f32_t h = sclerp_half();
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(dqscale(imuq_dualquat_identity_f32(), 3.0f), dqscale(pose_p(), 5.0f), 0.5f, &o));
    assert_dq_near(h, o, TOL);
}

static void test_bad_dualquat_sclerp_alias(void)
{
    const imuq_dualquat_f32_t h = sclerp_half();
    imuq_dualquat_f32_t a = imuq_dualquat_identity_f32();
    imuq_dualquat_f32_t b = pose_p();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.5f, &a));
    assert_dq_near(h, a, 0.0);
    a = imuq_dualquat_identity_f32();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_sclerp_f32(a, b, 0.5f, &b));
    assert_dq_near(h, b, 0.0);
}

static void test_bad_dualquat_sclerp_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_sclerp_f32(pose_p(), pose_p(), 0.5f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_sclerp_f32(pose_p(), pose_p(), NAN, NULL));
}

/* ==== dlb ================================================================================================================= */

static void check_dlb_error(const imuq_dualquat_f32_t *p, const float *w, size_t n, imuq_status_t e)
{
    imuq_dualquat_f32_t o = dq_junk();
    TEST_ASSERT_EQUAL_INT(e, imuq_dualquat_dlb_f32(p, w, n, &o));
    assert_dq_identity(o);
}

/* equal blend of P and the pure translation by (1, 2, 3), computed with weights (1, 1) */
static void dlb_pair(imuq_dualquat_f32_t p[2])
{
    p[0] = pose_p();
    p[1] = imuq_dualquat_identity_f32();
    p[1].dual = q4(0.0f, 0.5f, 1.0f, 1.5f);
}

static imuq_dualquat_f32_t dlb_pair_blend(void)
{
    imuq_dualquat_f32_t p[2];
    const float w[2] = {1.0f, 1.0f};
    imuq_dualquat_f32_t o = dq_junk();
    dlb_pair(p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 2U, &o));
    assert_dq_unit(o);
    /* rotation halfway (45 deg about z), translation (1, 2, 3) kept by both */
    assert_q_near(q4(0.92387953f, 0.0f, 0.0f, 0.38268343f), o.real, TOL);
    assert_v_near(p_trans(), imuq_dualquat_translation_f32(o), 1e-5);
    return o;
}

static void test_bad_dualquat_dlb_nan(void)
{
    imuq_dualquat_f32_t p[2];
    float w[2] = {1.0f, 1.0f};
    dlb_pair(p);
    p[1] = pose_p_with(4, NAN);
    check_dlb_error(p, w, 2U, IMUQ_ERR_NOT_FINITE);
    dlb_pair(p);
    w[1] = NAN;
    check_dlb_error(p, w, 2U, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_dlb_inf(void)
{
    imuq_dualquat_f32_t p[2];
    float w[2] = {1.0f, 1.0f};
    dlb_pair(p);
    p[0] = pose_p_with(1, -INFINITY);
    check_dlb_error(p, w, 2U, IMUQ_ERR_NOT_FINITE);
    dlb_pair(p);
    w[0] = INFINITY;
    check_dlb_error(p, w, 2U, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_dualquat_dlb_zero(void)
{
    imuq_dualquat_f32_t p[2];
    float w[2] = {0.0f, 0.0f};
    dlb_pair(p);
    check_dlb_error(p, w, 2U, IMUQ_ERR_DEGENERATE);  /* all weights zero */
    w[0] = 1.0f;
    w[1] = -1.0f;
    p[1] = p[0];
    check_dlb_error(p, w, 2U, IMUQ_ERR_DEGENERATE);  /* weights that cancel */
    w[1] = 1.0f;
    p[1].real = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_dlb_error(p, w, 2U, IMUQ_ERR_DEGENERATE);  /* a pose with a zero real part */
    check_dlb_error(p, w, 0U, IMUQ_ERR_RANGE);       /* n = 0 */
}

static void test_bad_dualquat_dlb_denormal(void)
{
    const imuq_dualquat_f32_t e = dlb_pair_blend();
    imuq_dualquat_f32_t p[2];
    const float w[2] = {DENORM, DENORM};
    imuq_dualquat_f32_t o = dq_junk();
    /* subnormal weights: divided by the largest, the same blend as (1, 1) */
    dlb_pair(p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 2U, &o));
    assert_dq_near(e, o, TOL);
    /* a pose with an all-subnormal real part is degenerate */
    p[1] = dq_denorm_real();
    check_dlb_error(p, w, 2U, IMUQ_ERR_DEGENERATE);
}

static void test_bad_dualquat_dlb_huge(void)
{
    const imuq_dualquat_f32_t e = dlb_pair_blend();
    imuq_dualquat_f32_t p[3];
    float w[3] = {FLT_MAX, FLT_MAX, 1.0f};
    imuq_dualquat_f32_t o = dq_junk();
    /* weights at FLT_MAX: the same blend as (1, 1) */
    dlb_pair(p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 2U, &o));
    assert_dq_near(e, o, TOL);
    /* three translations near FLT_MAX: the weighted sum overflows, RG */
    p[0] = imuq_dualquat_identity_f32();
    p[0].dual = q4(0.0f, FLT_MAX / 2.0f, 0.0f, 0.0f);
    p[1] = p[0];
    p[2] = p[0];
    w[0] = 1.0f;
    w[1] = 1.0f;
    w[2] = 1.0f;
    check_dlb_error(p, w, 3U, IMUQ_ERR_RANGE);
}

static void test_bad_dualquat_dlb_nonunit(void)
{
    /* poses projected first: 3 P and 0.5 T blend like P and T */
    const imuq_dualquat_f32_t e = dlb_pair_blend();
    imuq_dualquat_f32_t p[2];
    const float w[2] = {2.0f, 2.0f};
    imuq_dualquat_f32_t o = dq_junk();
    dlb_pair(p);
    p[0] = dqscale(p[0], 3.0f);
    p[1] = dqscale(p[1], 0.5f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 2U, &o));
    assert_dq_near(e, o, TOL);
}

static void test_bad_dualquat_dlb_alias(void)
{
    /* out points into poses: written after the last read */
    const imuq_dualquat_f32_t e = dlb_pair_blend();
    imuq_dualquat_f32_t p[2];
    const float w[2] = {1.0f, 1.0f};
    dlb_pair(p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 2U, &p[0]));
    assert_dq_near(e, p[0], 0.0);
    dlb_pair(p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dualquat_dlb_f32(p, w, 2U, &p[1]));
    assert_dq_near(e, p[1], 0.0);
}

static void test_bad_dualquat_dlb_null(void)
{
    imuq_dualquat_f32_t p[2];
    const float w[2] = {1.0f, 1.0f};
    dlb_pair(p);
    check_dlb_error(NULL, w, 2U, IMUQ_ERR_NULL);
    check_dlb_error(p, NULL, 2U, IMUQ_ERR_NULL);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dualquat_dlb_f32(p, w, 2U, NULL));
}

int main(void)
{
    imuq_test_begin("test_bad_dualquat");
    RUN_TEST(test_bad_dualquat_from_rot_trans_nan);
    RUN_TEST(test_bad_dualquat_from_rot_trans_inf);
    RUN_TEST(test_bad_dualquat_from_rot_trans_zero);
    RUN_TEST(test_bad_dualquat_from_rot_trans_denormal);
    RUN_TEST(test_bad_dualquat_from_rot_trans_huge);
    RUN_TEST(test_bad_dualquat_from_rot_trans_nonunit);
    RUN_TEST(test_bad_dualquat_from_rot_trans_alias);
    RUN_TEST(test_bad_dualquat_from_rot_trans_null);
    RUN_TEST(test_bad_dualquat_from_translation_nan);
    RUN_TEST(test_bad_dualquat_from_translation_inf);
    RUN_TEST(test_bad_dualquat_from_translation_zero);
    RUN_TEST(test_bad_dualquat_from_translation_denormal);
    RUN_TEST(test_bad_dualquat_from_translation_huge);
    RUN_TEST(test_bad_dualquat_from_translation_null);
    RUN_TEST(test_bad_dualquat_from_mat_nan);
    RUN_TEST(test_bad_dualquat_from_mat_inf);
    RUN_TEST(test_bad_dualquat_from_mat_zero);
    RUN_TEST(test_bad_dualquat_from_mat_denormal);
    RUN_TEST(test_bad_dualquat_from_mat_huge);
    RUN_TEST(test_bad_dualquat_from_mat_nonunit);
    RUN_TEST(test_bad_dualquat_from_mat_null);
    RUN_TEST(test_bad_dualquat_from_screw_nan);
    RUN_TEST(test_bad_dualquat_from_screw_inf);
    RUN_TEST(test_bad_dualquat_from_screw_zero);
    RUN_TEST(test_bad_dualquat_from_screw_denormal);
    RUN_TEST(test_bad_dualquat_from_screw_huge);
    RUN_TEST(test_bad_dualquat_from_screw_nonunit);
    RUN_TEST(test_bad_dualquat_from_screw_null);
    RUN_TEST(test_bad_screw_from_point_pitch_nan);
    RUN_TEST(test_bad_screw_from_point_pitch_inf);
    RUN_TEST(test_bad_screw_from_point_pitch_zero);
    RUN_TEST(test_bad_screw_from_point_pitch_denormal);
    RUN_TEST(test_bad_screw_from_point_pitch_huge);
    RUN_TEST(test_bad_screw_from_point_pitch_nonunit);
    RUN_TEST(test_bad_screw_from_point_pitch_alias);
    RUN_TEST(test_bad_screw_from_point_pitch_null);
    RUN_TEST(test_bad_dualquat_to_rot_trans_nan);
    RUN_TEST(test_bad_dualquat_to_rot_trans_inf);
    RUN_TEST(test_bad_dualquat_to_rot_trans_zero);
    RUN_TEST(test_bad_dualquat_to_rot_trans_denormal);
    RUN_TEST(test_bad_dualquat_to_rot_trans_huge);
    RUN_TEST(test_bad_dualquat_to_rot_trans_nonunit);
    RUN_TEST(test_bad_dualquat_to_rot_trans_alias);
    RUN_TEST(test_bad_dualquat_to_rot_trans_null);
    RUN_TEST(test_bad_dualquat_translation_nan);
    RUN_TEST(test_bad_dualquat_translation_inf);
    RUN_TEST(test_bad_dualquat_translation_zero);
    RUN_TEST(test_bad_dualquat_translation_denormal);
    RUN_TEST(test_bad_dualquat_translation_huge);
    RUN_TEST(test_bad_dualquat_translation_nonunit);
    RUN_TEST(test_bad_dualquat_to_mat_nan);
    RUN_TEST(test_bad_dualquat_to_mat_inf);
    RUN_TEST(test_bad_dualquat_to_mat_zero);
    RUN_TEST(test_bad_dualquat_to_mat_denormal);
    RUN_TEST(test_bad_dualquat_to_mat_huge);
    RUN_TEST(test_bad_dualquat_to_mat_nonunit);
    RUN_TEST(test_bad_dualquat_to_mat_alias);
    RUN_TEST(test_bad_dualquat_to_mat_null);
    RUN_TEST(test_bad_dualquat_to_screw_nan);
    RUN_TEST(test_bad_dualquat_to_screw_inf);
    RUN_TEST(test_bad_dualquat_to_screw_zero);
    RUN_TEST(test_bad_dualquat_to_screw_denormal);
    RUN_TEST(test_bad_dualquat_to_screw_huge);
    RUN_TEST(test_bad_dualquat_to_screw_nonunit);
    RUN_TEST(test_bad_dualquat_to_screw_alias);
    RUN_TEST(test_bad_dualquat_to_screw_null);
    RUN_TEST(test_bad_dualquat_mul_conj_nan);
    RUN_TEST(test_bad_dualquat_mul_conj_inf);
    RUN_TEST(test_bad_dualquat_mul_conj_zero);
    RUN_TEST(test_bad_dualquat_mul_conj_denormal);
    RUN_TEST(test_bad_dualquat_mul_conj_huge);
    RUN_TEST(test_bad_dualquat_mul_conj_nonunit);
    RUN_TEST(test_bad_dualquat_inverse_nan);
    RUN_TEST(test_bad_dualquat_inverse_inf);
    RUN_TEST(test_bad_dualquat_inverse_zero);
    RUN_TEST(test_bad_dualquat_inverse_denormal);
    RUN_TEST(test_bad_dualquat_inverse_huge);
    RUN_TEST(test_bad_dualquat_inverse_nonunit);
    RUN_TEST(test_bad_dualquat_inverse_alias);
    RUN_TEST(test_bad_dualquat_inverse_null);
    RUN_TEST(test_bad_dualquat_norm_nan);
    RUN_TEST(test_bad_dualquat_norm_inf);
    RUN_TEST(test_bad_dualquat_norm_zero);
    RUN_TEST(test_bad_dualquat_norm_denormal);
    RUN_TEST(test_bad_dualquat_norm_huge);
    RUN_TEST(test_bad_dualquat_norm_nonunit);
    RUN_TEST(test_bad_dualquat_norm_alias);
    RUN_TEST(test_bad_dualquat_norm_null);
    RUN_TEST(test_bad_dualquat_normalize_nan);
    RUN_TEST(test_bad_dualquat_normalize_inf);
    RUN_TEST(test_bad_dualquat_normalize_zero);
    RUN_TEST(test_bad_dualquat_normalize_denormal);
    RUN_TEST(test_bad_dualquat_normalize_huge);
    RUN_TEST(test_bad_dualquat_normalize_nonunit);
    RUN_TEST(test_bad_dualquat_normalize_alias);
    RUN_TEST(test_bad_dualquat_normalize_null);
    RUN_TEST(test_bad_dualquat_is_finite_nan);
    RUN_TEST(test_bad_dualquat_is_finite_inf);
    RUN_TEST(test_bad_dualquat_is_finite_zero);
    RUN_TEST(test_bad_dualquat_is_finite_denormal);
    RUN_TEST(test_bad_dualquat_is_finite_huge);
    RUN_TEST(test_bad_dualquat_is_finite_nonunit);
    RUN_TEST(test_bad_dualquat_transform_nan);
    RUN_TEST(test_bad_dualquat_transform_inf);
    RUN_TEST(test_bad_dualquat_transform_zero);
    RUN_TEST(test_bad_dualquat_transform_denormal);
    RUN_TEST(test_bad_dualquat_transform_huge);
    RUN_TEST(test_bad_dualquat_transform_nonunit);
    RUN_TEST(test_bad_dualquat_transform_alias);
    RUN_TEST(test_bad_dualquat_transform_null);
    RUN_TEST(test_bad_dualquat_sclerp_nan);
    RUN_TEST(test_bad_dualquat_sclerp_inf);
    RUN_TEST(test_bad_dualquat_sclerp_zero);
    RUN_TEST(test_bad_dualquat_sclerp_denormal);
    RUN_TEST(test_bad_dualquat_sclerp_huge);
    RUN_TEST(test_bad_dualquat_sclerp_nonunit);
    RUN_TEST(test_bad_dualquat_sclerp_alias);
    RUN_TEST(test_bad_dualquat_sclerp_null);
    RUN_TEST(test_bad_dualquat_dlb_nan);
    RUN_TEST(test_bad_dualquat_dlb_inf);
    RUN_TEST(test_bad_dualquat_dlb_zero);
    RUN_TEST(test_bad_dualquat_dlb_denormal);
    RUN_TEST(test_bad_dualquat_dlb_huge);
    RUN_TEST(test_bad_dualquat_dlb_nonunit);
    RUN_TEST(test_bad_dualquat_dlb_alias);
    RUN_TEST(test_bad_dualquat_dlb_null);
    return imuq_test_end();
}
