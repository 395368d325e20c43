/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"): one test per cell.
 * Test names: test_bad_<row key>_<column> (columns nan, inf, zero, denormal, huge, nonunit,
 * alias, null, dt); test/scripts/check_bad_matrix.sh checks that every cell has its test.
 *
 * This suite covers the float core: vec3_f32.h, quat_f32.h, convert_f32.h, interp_f32.h and
 * status.h. Each test asserts the documented result of its cell for every function of the
 * row: the status and the values written (identity, zero, unit, finite, or IEEE propagation).
 * Denormal inputs are 1e-40f-ish, huge ones 1e30f and FLT_MAX. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

#define SQRT1_2_F 0.70710678118654752440f
#define HALF_PI_D 1.57079632679489661923
/* |out| = 1 to 2e-7 is what the headers promise for unit results. */
#define UNIT_TOL 2e-7

/* ---- helpers ----------------------------------------------------------------------------- */
/* 90 deg about z, and the same rotation scaled */
static imuq_quat_f32_t rz90(void) { return q4(SQRT1_2_F, 0.0f, 0.0f, SQRT1_2_F); }

static int fin(float x) { return isfinite(x) ? 1 : 0; }
static int pinf(float x) { return isinf(x) && x > 0.0f; }
static int minf(float x) { return isinf(x) && x < 0.0f; }

static void assert_q_exact(float w, float x, float y, float z, imuq_quat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, w, q.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, x, q.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, y, q.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, z, q.z);
}

static void assert_q_near(double tol, double w, double x, double y, double z, imuq_quat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(tol, w, q.w);
    TEST_ASSERT_FLOAT_WITHIN(tol, x, q.x);
    TEST_ASSERT_FLOAT_WITHIN(tol, y, q.y);
    TEST_ASSERT_FLOAT_WITHIN(tol, z, q.z);
}

static void assert_v_exact(float x, float y, float z, imuq_vec3_f32_t v)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, x, v.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, y, v.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, z, v.z);
}

static void assert_v_near(double tol, double x, double y, double z, imuq_vec3_f32_t v)
{
    TEST_ASSERT_FLOAT_WITHIN(tol, x, v.x);
    TEST_ASSERT_FLOAT_WITHIN(tol, y, v.y);
    TEST_ASSERT_FLOAT_WITHIN(tol, z, v.z);
}

static void assert_zero_q(imuq_quat_f32_t q) { assert_q_exact(0.0f, 0.0f, 0.0f, 0.0f, q); }
static void assert_zero_v(imuq_vec3_f32_t v) { assert_v_exact(0.0f, 0.0f, 0.0f, v); }

static void assert_unit(imuq_quat_f32_t q)
{
    TEST_ASSERT_TRUE(q_fin(q));
    TEST_ASSERT_FLOAT_WITHIN(UNIT_TOL, 1.0, qnorm_d(q));
}

/* unit, and the same rotation as e (q and -q equal) within tol rad */
static void assert_rot(double tol, imuq_quat_f32_t e, imuq_quat_f32_t q)
{
    assert_unit(q);
    TEST_ASSERT_QUAT_WITHIN(tol, e, q);
}

static void assert_identity_mat(const imuq_mat3_f32_t *m)
{
    int i;
    for (i = 0; i < 9; ++i) {
        TEST_ASSERT_FLOAT_WITHIN(0.0, (i % 4 == 0) ? 1.0 : 0.0, m->m[i]);
    }
}

/* Rz(90 deg) = [0 -1 0; 1 0 0; 0 0 1] */
static void assert_rz90_mat(double tol, const imuq_mat3_f32_t *m)
{
    static const double e[9] = {0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0};
    int i;
    for (i = 0; i < 9; ++i) {
        TEST_ASSERT_FLOAT_WITHIN(tol, e[i], m->m[i]);
    }
}

static imuq_mat3_f32_t mat9(float a, float b, float c, float d, float e, float f, float g, float h,
                            float i)
{
    imuq_mat3_f32_t m;
    m.m[0] = a;
    m.m[1] = b;
    m.m[2] = c;
    m.m[3] = d;
    m.m[4] = e;
    m.m[5] = f;
    m.m[6] = g;
    m.m[7] = h;
    m.m[8] = i;
    return m;
}

static imuq_mat3_f32_t mat_scaled_rz90(float s) { return mat9(0.0f, -s, 0.0f, s, 0.0f, 0.0f, 0.0f, 0.0f, s); }

/* ================================ vec3_f32.h ================================================ */

/* Finite moderate input gives the exact finite result (b = (1, 2, 3), c = (-4, 5, 6)). */
static void check_vec3_arith_moderate(void)
{
    const imuq_vec3_f32_t b = v3(1.0f, 2.0f, 3.0f);
    const imuq_vec3_f32_t c = v3(-4.0f, 5.0f, 6.0f);
    assert_v_exact(-3.0f, 7.0f, 9.0f, imuq_vec3_add_f32(b, c));
    assert_v_exact(5.0f, -3.0f, -3.0f, imuq_vec3_sub_f32(b, c));
    assert_v_exact(2.0f, 4.0f, 6.0f, imuq_vec3_scale_f32(b, 2.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 24.0, imuq_vec3_dot_f32(b, c));
    assert_v_exact(-3.0f, -18.0f, 13.0f, imuq_vec3_cross_f32(b, c));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 14.0, imuq_vec3_norm_sq_f32(b));
}

static void test_bad_vec3_arith_nan(void)
{
    const imuq_vec3_f32_t a = v3(NAN, 0.0f, 0.0f);
    const imuq_vec3_f32_t b = v3(1.0f, 2.0f, 3.0f);
    TEST_ASSERT_TRUE(isnan(imuq_vec3_add_f32(a, b).x));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_sub_f32(b, a).x));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_scale_f32(a, 2.0f).x));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_scale_f32(b, NAN).y));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_dot_f32(a, b)));
    TEST_ASSERT_TRUE(v_nan(imuq_vec3_cross_f32(a, b)));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_norm_sq_f32(a)));
    check_vec3_arith_moderate();
}

static void test_bad_vec3_arith_inf(void)
{
    const imuq_vec3_f32_t a = v3(INFINITY, 0.0f, 0.0f);
    const imuq_vec3_f32_t b = v3(1.0f, 2.0f, 3.0f);
    imuq_vec3_f32_t r;
    TEST_ASSERT_TRUE(pinf(imuq_vec3_add_f32(a, b).x));
    TEST_ASSERT_TRUE(minf(imuq_vec3_sub_f32(b, a).x));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_scale_f32(a, 2.0f).x));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_scale_f32(b, INFINITY).z));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_dot_f32(a, b)));
    r = imuq_vec3_cross_f32(a, b);
    TEST_ASSERT_TRUE(minf(r.y) && pinf(r.z));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_norm_sq_f32(a)));
    /* Inf - Inf is NaN, as IEEE says */
    TEST_ASSERT_TRUE(isnan(imuq_vec3_sub_f32(a, a).x));
    check_vec3_arith_moderate();
}

static void test_bad_vec3_arith_zero(void)
{
    const imuq_vec3_f32_t z = v3(0.0f, 0.0f, 0.0f);
    const imuq_vec3_f32_t b = v3(1.0f, 2.0f, 3.0f);
    assert_v_exact(1.0f, 2.0f, 3.0f, imuq_vec3_add_f32(z, b));
    assert_v_exact(1.0f, 2.0f, 3.0f, imuq_vec3_sub_f32(b, z));
    assert_zero_v(imuq_vec3_scale_f32(b, 0.0f));
    assert_zero_v(imuq_vec3_scale_f32(z, 5.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_dot_f32(z, b));
    assert_zero_v(imuq_vec3_cross_f32(z, b));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_norm_sq_f32(z));
}

static void test_bad_vec3_arith_denormal(void)
{
    const imuq_vec3_f32_t d = v3(DENORM, -DENORM, 2.0f * DENORM);
    const imuq_vec3_f32_t b = v3(1.0f, 2.0f, 3.0f);
    const double dd = (double)DENORM;
    imuq_vec3_f32_t r;
    /* doubling and negation of subnormals are exact */
    assert_v_exact(2.0f * DENORM, -2.0f * DENORM, 4.0f * DENORM, imuq_vec3_add_f32(d, d));
    assert_zero_v(imuq_vec3_sub_f32(d, d));
    assert_v_exact(2.0f * DENORM, -2.0f * DENORM, 4.0f * DENORM, imuq_vec3_scale_f32(d, 2.0f));
    /* products with normal numbers round to the subnormal grid (2^-149 = 1.4e-45) */
    TEST_ASSERT_FLOAT_WITHIN(1e-44, 5.0 * dd, imuq_vec3_dot_f32(d, b));
    r = imuq_vec3_cross_f32(d, b);
    assert_v_near(1e-44, -7.0 * dd, -1.0 * dd, 3.0 * dd, r);
    /* squares underflow to 0 (documented), never NaN */
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_dot_f32(d, d));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_norm_sq_f32(d));
}

static void test_bad_vec3_arith_huge(void)
{
    const imuq_vec3_f32_t h = v3(FLT_MAX, 0.0f, 0.0f);
    const imuq_vec3_f32_t g = v3(HUGE_F, HUGE_F, HUGE_F);
    /* overflow goes to Inf */
    TEST_ASSERT_TRUE(pinf(imuq_vec3_add_f32(h, h).x));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_sub_f32(h, imuq_vec3_scale_f32(h, -1.0f)).x));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_scale_f32(h, 2.0f).x));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_dot_f32(g, g)));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_cross_f32(g, v3(HUGE_F, -HUGE_F, 0.0f)).x));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_norm_sq_f32(g)));
    /* huge but representable results stay finite */
    assert_v_exact(2.0f * HUGE_F, 2.0f * HUGE_F, 2.0f * HUGE_F, imuq_vec3_add_f32(g, g));
    assert_zero_v(imuq_vec3_sub_f32(h, h));
    TEST_ASSERT_FLOAT_WITHIN(1e32, 1e38, imuq_vec3_scale_f32(g, 1e8f).x);
    TEST_ASSERT_FLOAT_WITHIN(1e32, 1e38, imuq_vec3_norm_sq_f32(v3(1e19f, 0.0f, 0.0f)));
    assert_v_exact(0.0f, HUGE_F, -HUGE_F, imuq_vec3_cross_f32(g, v3(1.0f, 0.0f, 0.0f)));
    /* two overflowed products that cancel give Inf - Inf = NaN, as IEEE says */
    TEST_ASSERT_TRUE(v_nan(imuq_vec3_cross_f32(g, g)));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_dot_f32(g, v3(HUGE_F, -HUGE_F, 0.0f))));
}

static void test_bad_vec3_norm_nan(void)
{
    TEST_ASSERT_TRUE(isnan(imuq_vec3_norm_f32(v3(NAN, 0.0f, 0.0f))));
    TEST_ASSERT_TRUE(isnan(imuq_vec3_norm_f32(v3(1.0f, INFINITY, NAN))));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 5.0, imuq_vec3_norm_f32(v3(3.0f, 0.0f, 4.0f)));
}

static void test_bad_vec3_norm_inf(void)
{
    TEST_ASSERT_TRUE(pinf(imuq_vec3_norm_f32(v3(INFINITY, 0.0f, 0.0f))));
    TEST_ASSERT_TRUE(pinf(imuq_vec3_norm_f32(v3(1.0f, -INFINITY, 1.0f))));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 5.0, imuq_vec3_norm_f32(v3(0.0f, -3.0f, 4.0f)));
}

static void test_bad_vec3_norm_zero(void)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_norm_f32(v3(0.0f, 0.0f, 0.0f)));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_norm_f32(v3(-0.0f, 0.0f, -0.0f)));
}

static void test_bad_vec3_norm_denormal(void)
{
    const imuq_vec3_f32_t v = v3(3.0f * DENORM, 4.0f * DENORM, 0.0f);
    const double e = vnorm_d(v);
    const float n = imuq_vec3_norm_f32(v);
    /* no underflow to 0: within 2 ulps of the subnormal result (ulp 2^-149) */
    TEST_ASSERT_TRUE(n > 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(3e-45, e, n);
    TEST_ASSERT_TRUE(imuq_vec3_norm_f32(v3(0.0f, 0.0f, -DENORM)) > 0.0f);
}

static void test_bad_vec3_norm_huge(void)
{
    const float h = 0.5f * FLT_MAX;
    float n = imuq_vec3_norm_f32(v3(h, h, 0.0f));
    /* no spurious overflow: FLT_MAX / 2 components are fine */
    TEST_ASSERT_TRUE(fin(n));
    TEST_ASSERT_FLOAT_WITHIN(2.4e-7 * (double)h * 1.4142135623730951, (double)h * 1.4142135623730951,
                             n);
    n = imuq_vec3_norm_f32(v3(HUGE_F, HUGE_F, HUGE_F));
    TEST_ASSERT_FLOAT_WITHIN(2.4e-7 * 1.7320508e30, 1.7320508075688772e30, n);
    /* |a| > FLT_MAX is +Inf, as documented */
    TEST_ASSERT_TRUE(pinf(imuq_vec3_norm_f32(v3(FLT_MAX, FLT_MAX, 0.0f))));
}

static void test_bad_vec3_is_finite_nan(void)
{
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(v3(NAN, 0.0f, 0.0f)));
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(v3(0.0f, NAN, 0.0f)));
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(v3(0.0f, 0.0f, NAN)));
}

static void test_bad_vec3_is_finite_inf(void)
{
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(v3(INFINITY, 0.0f, 0.0f)));
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(v3(0.0f, -INFINITY, 0.0f)));
    TEST_ASSERT_FALSE(imuq_vec3_is_finite_f32(v3(0.0f, 0.0f, INFINITY)));
}

static void test_bad_vec3_is_finite_zero(void)
{
    TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(v3(0.0f, -0.0f, 0.0f)));
}

static void test_bad_vec3_is_finite_denormal(void)
{
    TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(v3(DENORM, -DENORM, 1.4e-45f)));
}

static void test_bad_vec3_is_finite_huge(void)
{
    TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(v3(FLT_MAX, -FLT_MAX, HUGE_F)));
}

static void test_bad_vec3_normalize_nan(void)
{
    imuq_vec3_f32_t out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_vec3_normalize_f32(v3(NAN, 1.0f, 1.0f), &out));
    assert_zero_v(out);
    out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_vec3_normalize_f32(v3(0.0f, 0.0f, NAN), &out));
    assert_zero_v(out);
}

static void test_bad_vec3_normalize_inf(void)
{
    imuq_vec3_f32_t out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_vec3_normalize_f32(v3(INFINITY, 0.0f, 0.0f), &out));
    assert_zero_v(out);
    out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_vec3_normalize_f32(v3(1.0f, -INFINITY, INFINITY), &out));
    assert_zero_v(out);
}

static void test_bad_vec3_normalize_zero(void)
{
    imuq_vec3_f32_t out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_vec3_normalize_f32(v3(0.0f, 0.0f, 0.0f), &out));
    assert_zero_v(out);
    out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_vec3_normalize_f32(v3(-0.0f, 0.0f, -0.0f), &out));
    assert_zero_v(out);
}

static void test_bad_vec3_normalize_denormal(void)
{
    const imuq_vec3_f32_t v = v3(3.0f * DENORM, -4.0f * DENORM, 0.0f);
    const double n = vnorm_d(v);
    imuq_vec3_f32_t out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_f32(v, &out));
    assert_v_near(2.4e-7, (double)v.x / n, (double)v.y / n, 0.0, out);
    TEST_ASSERT_FLOAT_WITHIN(UNIT_TOL, 1.0, vnorm_d(out));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_f32(v3(0.0f, 1.4e-45f, 0.0f), &out));
    assert_v_exact(0.0f, 1.0f, 0.0f, out);
}

static void test_bad_vec3_normalize_huge(void)
{
    imuq_vec3_f32_t out = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_f32(v3(FLT_MAX, FLT_MAX, -FLT_MAX), &out));
    assert_v_near(2.4e-7, 0.57735026918962573, 0.57735026918962573, -0.57735026918962573, out);
    TEST_ASSERT_FLOAT_WITHIN(UNIT_TOL, 1.0, vnorm_d(out));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_f32(v3(0.0f, 0.0f, HUGE_F), &out));
    assert_v_exact(0.0f, 0.0f, 1.0f, out);
}

static void test_bad_vec3_normalize_alias(void)
{
    imuq_vec3_f32_t v = v3(3.0f, 0.0f, -4.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_f32(v, &v));
    assert_v_near(1.2e-7, 0.6, 0.0, -0.8, v);
    v = v3(0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_vec3_normalize_f32(v, &v));
    assert_zero_v(v);
}

static void test_bad_vec3_normalize_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_normalize_f32(v3(1.0f, 2.0f, 3.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_normalize_f32(v3(NAN, 0.0f, 0.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_normalize_f32(v3(0.0f, 0.0f, 0.0f), NULL));
}

/* ================================ quat_f32.h ================================================ */

static void test_bad_quat_conj_nan(void)
{
    imuq_quat_f32_t r = imuq_quat_conj_f32(q4(NAN, 1.0f, 2.0f, 3.0f));
    TEST_ASSERT_TRUE(isnan(r.w));
    TEST_ASSERT_FLOAT_WITHIN(0.0, -1.0, r.x);
    r = imuq_quat_conj_f32(q4(1.0f, 0.0f, NAN, 0.0f));
    TEST_ASSERT_TRUE(isnan(r.y));
    assert_q_exact(1.0f, -2.0f, -3.0f, -4.0f, imuq_quat_conj_f32(q4(1.0f, 2.0f, 3.0f, 4.0f)));
}

static void test_bad_quat_conj_inf(void)
{
    const imuq_quat_f32_t r = imuq_quat_conj_f32(q4(INFINITY, INFINITY, -INFINITY, 0.0f));
    TEST_ASSERT_TRUE(pinf(r.w) && minf(r.x) && pinf(r.y));
    assert_q_exact(1.0f, -2.0f, -3.0f, -4.0f, imuq_quat_conj_f32(q4(1.0f, 2.0f, 3.0f, 4.0f)));
}

static void test_bad_quat_conj_zero(void)
{
    assert_zero_q(imuq_quat_conj_f32(q4(0.0f, 0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_conj_denormal(void)
{
    assert_q_exact(DENORM, -DENORM, DENORM, -1.4e-45f, imuq_quat_conj_f32(q4(DENORM, DENORM, -DENORM, 1.4e-45f)));
}

static void test_bad_quat_conj_huge(void)
{
    assert_q_exact(FLT_MAX, -FLT_MAX, FLT_MAX, -HUGE_F,
                   imuq_quat_conj_f32(q4(FLT_MAX, FLT_MAX, -FLT_MAX, HUGE_F)));
}

static void test_bad_quat_conj_nonunit(void)
{
    assert_q_exact(2.0f, -3.0f, -4.0f, -5.0f, imuq_quat_conj_f32(q4(2.0f, 3.0f, 4.0f, 5.0f)));
}

/* a = (1, 2, 3, 4), b = (5, 6, 7, 8), both non-unit: exact finite results, |a b| = |a| |b| */
static void check_quat_arith_moderate(void)
{
    const imuq_quat_f32_t a = q4(1.0f, 2.0f, 3.0f, 4.0f);
    const imuq_quat_f32_t b = q4(5.0f, 6.0f, 7.0f, 8.0f);
    const imuq_quat_f32_t ab = imuq_quat_mul_f32(a, b);
    assert_q_exact(6.0f, 8.0f, 10.0f, 12.0f, imuq_quat_add_f32(a, b));
    assert_q_exact(2.0f, 4.0f, 6.0f, 8.0f, imuq_quat_scale_f32(a, 2.0f));
    assert_q_exact(-60.0f, 12.0f, 30.0f, 24.0f, ab);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 70.0, imuq_quat_dot_f32(a, b));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 30.0, imuq_quat_norm_sq_f32(a));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 30.0 * 174.0, imuq_quat_norm_sq_f32(ab));
}

static void test_bad_quat_arith_nan(void)
{
    const imuq_quat_f32_t a = q4(NAN, 0.0f, 0.0f, 0.0f);
    const imuq_quat_f32_t b = q4(1.0f, 2.0f, 3.0f, 4.0f);
    const imuq_quat_f32_t m = imuq_quat_mul_f32(a, b);
    TEST_ASSERT_TRUE(isnan(imuq_quat_add_f32(a, b).w));
    TEST_ASSERT_TRUE(isnan(imuq_quat_scale_f32(a, 2.0f).w));
    TEST_ASSERT_TRUE(isnan(imuq_quat_scale_f32(b, NAN).z));
    /* a.w multiplies every component of b */
    TEST_ASSERT_TRUE(isnan(m.w) && isnan(m.x) && isnan(m.y) && isnan(m.z));
    TEST_ASSERT_TRUE(isnan(imuq_quat_dot_f32(a, b)));
    TEST_ASSERT_TRUE(isnan(imuq_quat_norm_sq_f32(a)));
    check_quat_arith_moderate();
}

static void test_bad_quat_arith_inf(void)
{
    const imuq_quat_f32_t a = q4(INFINITY, 0.0f, 0.0f, 0.0f);
    const imuq_quat_f32_t b = q4(1.0f, 2.0f, 3.0f, 4.0f);
    const imuq_quat_f32_t m = imuq_quat_mul_f32(a, b);
    TEST_ASSERT_TRUE(pinf(imuq_quat_add_f32(a, b).w));
    TEST_ASSERT_TRUE(pinf(imuq_quat_scale_f32(a, 2.0f).w));
    TEST_ASSERT_TRUE(minf(imuq_quat_scale_f32(b, -INFINITY).x));
    TEST_ASSERT_TRUE(pinf(m.w) && pinf(m.x) && pinf(m.y) && pinf(m.z));
    TEST_ASSERT_TRUE(pinf(imuq_quat_dot_f32(a, b)));
    TEST_ASSERT_TRUE(pinf(imuq_quat_norm_sq_f32(a)));
    /* Inf * 0 is NaN, as IEEE says */
    TEST_ASSERT_TRUE(q_nan(imuq_quat_mul_f32(a, q4(0.0f, 1.0f, 0.0f, 0.0f))));
    check_quat_arith_moderate();
}

static void test_bad_quat_arith_zero(void)
{
    const imuq_quat_f32_t z = q4(0.0f, 0.0f, 0.0f, 0.0f);
    const imuq_quat_f32_t b = q4(1.0f, 2.0f, 3.0f, 4.0f);
    assert_q_exact(1.0f, 2.0f, 3.0f, 4.0f, imuq_quat_add_f32(z, b));
    assert_zero_q(imuq_quat_scale_f32(b, 0.0f));
    assert_zero_q(imuq_quat_mul_f32(z, b));
    assert_zero_q(imuq_quat_mul_f32(b, z));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_dot_f32(z, b));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_norm_sq_f32(z));
}

static void test_bad_quat_arith_denormal(void)
{
    const imuq_quat_f32_t d = q4(DENORM, DENORM, 0.0f, 0.0f);
    const imuq_quat_f32_t b = q4(1.0f, 2.0f, 3.0f, 4.0f);
    const imuq_quat_f32_t dd = imuq_quat_mul_f32(d, d);
    assert_q_exact(2.0f * DENORM, 2.0f * DENORM, 0.0f, 0.0f, imuq_quat_add_f32(d, d));
    assert_q_exact(2.0f * DENORM, 2.0f * DENORM, 0.0f, 0.0f, imuq_quat_scale_f32(d, 2.0f));
    assert_q_exact(DENORM, DENORM, 0.0f, 0.0f, imuq_quat_mul_f32(d, imuq_quat_identity_f32()));
    /* products of two subnormals underflow to 0, never NaN */
    TEST_ASSERT_TRUE(q_fin(dd));
    assert_zero_q(dd);
    TEST_ASSERT_FLOAT_WITHIN(1e-44, 3.0 * (double)DENORM, imuq_quat_dot_f32(d, b));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_norm_sq_f32(d));
}

static void test_bad_quat_arith_huge(void)
{
    const imuq_quat_f32_t h = q4(FLT_MAX, 0.0f, 0.0f, 0.0f);
    const imuq_quat_f32_t g = q4(HUGE_F, HUGE_F, HUGE_F, HUGE_F);
    TEST_ASSERT_TRUE(pinf(imuq_quat_add_f32(h, h).w));
    TEST_ASSERT_TRUE(pinf(imuq_quat_scale_f32(h, 2.0f).w));
    TEST_ASSERT_TRUE(pinf(imuq_quat_mul_f32(h, h).w));
    TEST_ASSERT_TRUE(pinf(imuq_quat_dot_f32(g, g)));
    TEST_ASSERT_TRUE(pinf(imuq_quat_norm_sq_f32(q4(1e20f, 0.0f, 0.0f, 0.0f))));
    /* representable results stay finite */
    assert_q_exact(2.0f * HUGE_F, 2.0f * HUGE_F, 2.0f * HUGE_F, 2.0f * HUGE_F,
                   imuq_quat_add_f32(g, g));
    assert_q_exact(FLT_MAX, 0.0f, 0.0f, 0.0f, imuq_quat_mul_f32(h, imuq_quat_identity_f32()));
    TEST_ASSERT_FLOAT_WITHIN(1e32, 1e38, imuq_quat_norm_sq_f32(q4(1e19f, 0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_arith_nonunit(void)
{
    const imuq_quat_f32_t a = q4(2.0f, 0.0f, 0.0f, 0.0f);
    const imuq_quat_f32_t b = q4(0.0f, 3.0f, 0.0f, 0.0f);
    assert_q_exact(0.0f, 6.0f, 0.0f, 0.0f, imuq_quat_mul_f32(a, b));
    assert_q_exact(2.0f, 3.0f, 0.0f, 0.0f, imuq_quat_add_f32(a, b));
    assert_q_exact(4.0f, 0.0f, 0.0f, 0.0f, imuq_quat_scale_f32(a, 2.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_dot_f32(a, b));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 4.0, imuq_quat_norm_sq_f32(a));
    check_quat_arith_moderate();
}

static void test_bad_quat_norm_nan(void)
{
    TEST_ASSERT_TRUE(isnan(imuq_quat_norm_f32(q4(NAN, 0.0f, 0.0f, 0.0f))));
    TEST_ASSERT_TRUE(isnan(imuq_quat_norm_f32(q4(1.0f, INFINITY, 0.0f, NAN))));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 5.0, imuq_quat_norm_f32(q4(1.0f, 2.0f, 2.0f, 4.0f)));
}

static void test_bad_quat_norm_inf(void)
{
    TEST_ASSERT_TRUE(pinf(imuq_quat_norm_f32(q4(1.0f, -INFINITY, 0.0f, 0.0f))));
    TEST_ASSERT_TRUE(pinf(imuq_quat_norm_f32(q4(INFINITY, INFINITY, INFINITY, INFINITY))));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 5.0, imuq_quat_norm_f32(q4(-1.0f, 2.0f, -2.0f, 4.0f)));
}

static void test_bad_quat_norm_zero(void)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_norm_f32(q4(0.0f, 0.0f, 0.0f, 0.0f)));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_norm_f32(q4(-0.0f, -0.0f, 0.0f, -0.0f)));
}

static void test_bad_quat_norm_denormal(void)
{
    const imuq_quat_f32_t q = q4(3.0f * DENORM, 0.0f, 4.0f * DENORM, 0.0f);
    const float n = imuq_quat_norm_f32(q);
    TEST_ASSERT_TRUE(n > 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(3e-45, qnorm_d(q), n);
}

static void test_bad_quat_norm_huge(void)
{
    const float h = 0.5f * FLT_MAX;
    TEST_ASSERT_FLOAT_WITHIN(0.0, FLT_MAX, imuq_quat_norm_f32(q4(FLT_MAX, 0.0f, 0.0f, 0.0f)));
    TEST_ASSERT_FLOAT_WITHIN(0.0, FLT_MAX, imuq_quat_norm_f32(q4(h, h, h, h)));
    TEST_ASSERT_FLOAT_WITHIN(2.4e-7 * 2e30, 2e30,
                             imuq_quat_norm_f32(q4(HUGE_F, HUGE_F, HUGE_F, HUGE_F)));
    TEST_ASSERT_TRUE(pinf(imuq_quat_norm_f32(q4(FLT_MAX, FLT_MAX, 0.0f, 0.0f))));
}

static void test_bad_quat_norm_nonunit(void)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 2.0, imuq_quat_norm_f32(q4(2.0f, 0.0f, 0.0f, 0.0f)));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.5, imuq_quat_norm_f32(q4(0.0f, 0.0f, 0.0f, -0.5f)));
}

static void test_bad_quat_is_finite_nan(void)
{
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(NAN, 0.0f, 0.0f, 0.0f)));
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(1.0f, NAN, 0.0f, 0.0f)));
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(1.0f, 0.0f, NAN, 0.0f)));
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(1.0f, 0.0f, 0.0f, NAN)));
}

static void test_bad_quat_is_finite_inf(void)
{
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(INFINITY, 0.0f, 0.0f, 0.0f)));
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(1.0f, -INFINITY, 0.0f, 0.0f)));
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(1.0f, 0.0f, INFINITY, 0.0f)));
    TEST_ASSERT_FALSE(imuq_quat_is_finite_f32(q4(1.0f, 0.0f, 0.0f, -INFINITY)));
}

static void test_bad_quat_is_finite_zero(void)
{
    TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q4(0.0f, -0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_is_finite_denormal(void)
{
    TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q4(DENORM, -DENORM, 1.4e-45f, 0.0f)));
}

static void test_bad_quat_is_finite_huge(void)
{
    TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q4(FLT_MAX, -FLT_MAX, HUGE_F, -HUGE_F)));
}

static void test_bad_quat_is_finite_nonunit(void)
{
    TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q4(2.0f, 3.0f, 4.0f, 5.0f)));
}

static void test_bad_quat_normalize_nan(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_normalize_f32(q4(NAN, 1.0f, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_normalize_f32(q4(1.0f, 0.0f, 0.0f, NAN), &out));
    assert_identity_f32(out);
}

static void test_bad_quat_normalize_inf(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_normalize_f32(q4(INFINITY, 0.0f, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_normalize_f32(q4(1.0f, 0.0f, -INFINITY, 0.0f), &out));
    assert_identity_f32(out);
}

static void test_bad_quat_normalize_zero(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_normalize_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_normalize_f32(q4(-0.0f, 0.0f, -0.0f, 0.0f), &out));
    assert_identity_f32(out);
}

static void test_bad_quat_normalize_denormal(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_f32(q4(DENORM, 0.0f, 0.0f, DENORM), &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_f32(q4(0.0f, 1.4e-45f, 0.0f, 0.0f), &out));
    assert_q_exact(0.0f, 1.0f, 0.0f, 0.0f, out);
}

static void test_bad_quat_normalize_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_normalize_f32(q4(FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX), &out));
    assert_q_near(1.2e-7, 0.5, 0.5, 0.5, 0.5, out);
    assert_unit(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_f32(q4(HUGE_F, 0.0f, 0.0f, HUGE_F), &out));
    assert_rot(1e-6, rz90(), out);
}

static void test_bad_quat_normalize_nonunit(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_f32(q4(1.0f, 2.0f, 2.0f, 4.0f), &out));
    assert_q_near(1.2e-7, 0.2, 0.4, 0.4, 0.8, out);
    assert_unit(out);
}

static void test_bad_quat_normalize_alias(void)
{
    imuq_quat_f32_t q = q4(0.0f, 0.0f, -3.0f, 4.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_f32(q, &q));
    assert_q_near(1.2e-7, 0.0, 0.0, -0.6, 0.8, q);
    q = q4(NAN, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_normalize_f32(q, &q));
    assert_identity_f32(q);
}

static void test_bad_quat_normalize_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_normalize_f32(q4(1.0f, 0.0f, 0.0f, 0.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_normalize_f32(q4(NAN, 0.0f, 0.0f, 0.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_normalize_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), NULL));
}

static void test_bad_quat_inverse_nan(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_inverse_f32(q4(1.0f, NAN, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
}

static void test_bad_quat_inverse_inf(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_inverse_f32(q4(-INFINITY, 0.0f, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
}

static void test_bad_quat_inverse_zero(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_inverse_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
}

/* |q| below 1/FLT_MAX (~2.9e-39): DEGENERATE, identity; a subnormal q above it is inverted. */
static void test_bad_quat_inverse_denormal(void)
{
    const imuq_quat_f32_t q = q4(0.0f, 5.0e-39f, 0.0f, 0.0f);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_inverse_f32(q4(DENORM, DENORM, 0.0f, 0.0f), &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_inverse_f32(q, &out));
    TEST_ASSERT_TRUE(q_fin(out));
    TEST_ASSERT_FLOAT_WITHIN(1e-6 / (double)q.x, -1.0 / (double)q.x, out.x);
    assert_q_near(1e-6, 1.0, 0.0, 0.0, 0.0, imuq_quat_mul_f32(q, out));
}

static void test_bad_quat_inverse_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    /* 1/|q| = 1/(2 FLT_MAX) is subnormal: finite, right signs, never exactly zero */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_inverse_f32(q4(FLT_MAX, FLT_MAX, -FLT_MAX, FLT_MAX), &out));
    TEST_ASSERT_TRUE(q_fin(out));
    TEST_ASSERT_FLOAT_WITHIN(1e-3 * 7.3e-40, 0.5 / (2.0 * (double)FLT_MAX), out.w);
    TEST_ASSERT_FLOAT_WITHIN(1e-3 * 7.3e-40, -0.5 / (2.0 * (double)FLT_MAX), out.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-3 * 7.3e-40, 0.5 / (2.0 * (double)FLT_MAX), out.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-3 * 7.3e-40, -0.5 / (2.0 * (double)FLT_MAX), out.z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_inverse_f32(q4(HUGE_F, 0.0f, 0.0f, 0.0f), &out));
    assert_q_near(1e-36, 1e-30, 0.0, 0.0, 0.0, out);
}

static void test_bad_quat_inverse_nonunit(void)
{
    const imuq_quat_f32_t q = q4(1.0f, 2.0f, 3.0f, 4.0f);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_inverse_f32(q, &out));
    assert_q_near(1e-7, 1.0 / 30.0, -2.0 / 30.0, -3.0 / 30.0, -4.0 / 30.0, out);
    assert_q_near(1e-6, 1.0, 0.0, 0.0, 0.0, imuq_quat_mul_f32(q, out));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_inverse_f32(q4(2.0f, 0.0f, 0.0f, 0.0f), &out));
    assert_q_exact(0.5f, 0.0f, 0.0f, 0.0f, out);
}

static void test_bad_quat_inverse_alias(void)
{
    imuq_quat_f32_t q = q4(0.0f, 0.0f, 2.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_inverse_f32(q, &q));
    assert_q_exact(0.0f, 0.0f, -0.5f, 0.0f, q);
    q = q4(0.0f, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_inverse_f32(q, &q));
    assert_identity_f32(q);
}

static void test_bad_quat_inverse_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_inverse_f32(q4(1.0f, 0.0f, 0.0f, 0.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_inverse_f32(q4(NAN, 0.0f, 0.0f, 0.0f), NULL));
}

/* rotate and rotate_inv of (1, 0, 0) by 90 deg about z: (0, 1, 0) and (0, -1, 0) */
static void check_rotate_moderate(void)
{
    assert_v_near(2e-7, 0.0, 1.0, 0.0, imuq_quat_rotate_f32(rz90(), v3(1.0f, 0.0f, 0.0f)));
    assert_v_near(2e-7, 0.0, -1.0, 0.0, imuq_quat_rotate_inv_f32(rz90(), v3(1.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_rotate_nan(void)
{
    const imuq_vec3_f32_t v = v3(1.0f, 2.0f, 3.0f);
    TEST_ASSERT_TRUE(v_nan(imuq_quat_rotate_f32(q4(NAN, 0.0f, 0.0f, 1.0f), v)));
    TEST_ASSERT_TRUE(v_nan(imuq_quat_rotate_inv_f32(q4(NAN, 0.0f, 0.0f, 1.0f), v)));
    TEST_ASSERT_TRUE(v_nan(imuq_quat_rotate_f32(rz90(), v3(NAN, 0.0f, 0.0f))));
    TEST_ASSERT_TRUE(v_nan(imuq_quat_rotate_inv_f32(rz90(), v3(0.0f, NAN, 0.0f))));
    check_rotate_moderate();
}

static void test_bad_quat_rotate_inf(void)
{
    const imuq_vec3_f32_t v = v3(1.0f, 2.0f, 3.0f);
    TEST_ASSERT_FALSE(v_fin(imuq_quat_rotate_f32(q4(INFINITY, 0.0f, 0.0f, 1.0f), v)));
    TEST_ASSERT_FALSE(v_fin(imuq_quat_rotate_inv_f32(q4(1.0f, 0.0f, -INFINITY, 0.0f), v)));
    TEST_ASSERT_FALSE(v_fin(imuq_quat_rotate_f32(rz90(), v3(INFINITY, 0.0f, 0.0f))));
    TEST_ASSERT_FALSE(v_fin(imuq_quat_rotate_inv_f32(rz90(), v3(0.0f, 0.0f, -INFINITY))));
    check_rotate_moderate();
}

static void test_bad_quat_rotate_zero(void)
{
    const imuq_quat_f32_t z = q4(0.0f, 0.0f, 0.0f, 0.0f);
    const imuq_vec3_f32_t v = v3(1.0f, -2.0f, 3.0f);
    /* q = 0 returns v unchanged; v = 0 gives 0 */
    assert_v_exact(1.0f, -2.0f, 3.0f, imuq_quat_rotate_f32(z, v));
    assert_v_exact(1.0f, -2.0f, 3.0f, imuq_quat_rotate_inv_f32(z, v));
    assert_zero_v(imuq_quat_rotate_f32(rz90(), v3(0.0f, 0.0f, 0.0f)));
    assert_zero_v(imuq_quat_rotate_inv_f32(rz90(), v3(0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_rotate_denormal(void)
{
    const double d = (double)DENORM;
    assert_v_near(1e-44, 0.0, d, 0.0, imuq_quat_rotate_f32(rz90(), v3(DENORM, 0.0f, 0.0f)));
    assert_v_near(1e-44, 0.0, -d, 0.0, imuq_quat_rotate_inv_f32(rz90(), v3(DENORM, 0.0f, 0.0f)));
    /* a subnormal (non-unit) q: v + |q|^2 (R v - v) = v to float precision */
    assert_v_exact(1.0f, 2.0f, 3.0f, imuq_quat_rotate_f32(q4(DENORM, 0.0f, 0.0f, DENORM), v3(1.0f, 2.0f, 3.0f)));
    assert_v_exact(1.0f, 2.0f, 3.0f,
                   imuq_quat_rotate_inv_f32(q4(DENORM, 0.0f, 0.0f, DENORM), v3(1.0f, 2.0f, 3.0f)));
}

static void test_bad_quat_rotate_huge(void)
{
    /* IEEE overflow: 2 u x v exceeds FLT_MAX */
    TEST_ASSERT_FALSE(v_fin(imuq_quat_rotate_f32(rz90(), v3(FLT_MAX, 0.0f, 0.0f))));
    TEST_ASSERT_FALSE(v_fin(imuq_quat_rotate_inv_f32(rz90(), v3(FLT_MAX, 0.0f, 0.0f))));
    /* representable results stay finite and right */
    assert_v_near(1e24, 0.0, 1e30, 0.0, imuq_quat_rotate_f32(rz90(), v3(HUGE_F, 0.0f, 0.0f)));
    assert_v_near(1e24, 0.0, -1e30, 0.0, imuq_quat_rotate_inv_f32(rz90(), v3(HUGE_F, 0.0f, 0.0f)));
}

/* pre: for q = s u (u unit) the result is v + s^2 (R(u) v - v) */
static void test_bad_quat_rotate_nonunit(void)
{
    const imuq_quat_f32_t q = imuq_quat_scale_f32(rz90(), 2.0f);
    const double s2 = qnorm_d(q) * qnorm_d(q);
    const imuq_vec3_f32_t v = v3(1.0f, 0.0f, 0.0f);
    assert_v_near(4e-6, 1.0 - s2, s2, 0.0, imuq_quat_rotate_f32(q, v));
    assert_v_near(4e-6, 1.0 - s2, -s2, 0.0, imuq_quat_rotate_inv_f32(q, v));
    /* a pure scalar q leaves v unchanged whatever its size */
    assert_v_exact(1.0f, 0.0f, 0.0f, imuq_quat_rotate_f32(q4(3.0f, 0.0f, 0.0f, 0.0f), v));
}

static void test_bad_quat_angle_between_nan(void)
{
    const imuq_quat_f32_t n = q4(NAN, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_angle_between_f32(n, rz90()));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_angle_between_f32(rz90(), n));
}

static void test_bad_quat_angle_between_inf(void)
{
    const imuq_quat_f32_t i = q4(1.0f, INFINITY, 0.0f, 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_angle_between_f32(i, rz90()));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_angle_between_f32(rz90(), i));
}

static void test_bad_quat_angle_between_zero(void)
{
    const imuq_quat_f32_t z = q4(0.0f, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_angle_between_f32(z, rz90()));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_quat_angle_between_f32(rz90(), z));
}

static void test_bad_quat_angle_between_denormal(void)
{
    TEST_ASSERT_FLOAT_WITHIN(1e-6, HALF_PI_D,
                             imuq_quat_angle_between_f32(q4(DENORM, 0.0f, 0.0f, 0.0f),
                                                         q4(DENORM, 0.0f, 0.0f, DENORM)));
}

static void test_bad_quat_angle_between_huge(void)
{
    TEST_ASSERT_FLOAT_WITHIN(1e-6, HALF_PI_D,
                             imuq_quat_angle_between_f32(q4(FLT_MAX, 0.0f, 0.0f, 0.0f),
                                                         q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX)));
}

static void test_bad_quat_angle_between_nonunit(void)
{
    TEST_ASSERT_FLOAT_WITHIN(1e-6, HALF_PI_D,
                             imuq_quat_angle_between_f32(q4(3.0f, 0.0f, 0.0f, 0.0f),
                                                         imuq_quat_scale_f32(rz90(), -5.0f)));
}

static void test_bad_quat_canonical_nan(void)
{
    imuq_quat_f32_t r = imuq_quat_canonical_f32(q4(NAN, 1.0f, 2.0f, 3.0f));
    TEST_ASSERT_TRUE(isnan(r.w));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, r.x);
    r = imuq_quat_canonical_f32(q4(-1.0f, NAN, 0.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, r.w);
    TEST_ASSERT_TRUE(isnan(r.x));
    assert_q_exact(0.5f, -0.5f, -0.5f, -0.5f, imuq_quat_canonical_f32(q4(-0.5f, 0.5f, 0.5f, 0.5f)));
}

static void test_bad_quat_canonical_inf(void)
{
    const imuq_quat_f32_t r = imuq_quat_canonical_f32(q4(-INFINITY, 1.0f, 0.0f, 0.0f));
    TEST_ASSERT_TRUE(pinf(r.w));
    TEST_ASSERT_FLOAT_WITHIN(0.0, -1.0, r.x);
    assert_q_exact(0.5f, -0.5f, -0.5f, -0.5f, imuq_quat_canonical_f32(q4(-0.5f, 0.5f, 0.5f, 0.5f)));
}

static void test_bad_quat_canonical_zero(void)
{
    assert_zero_q(imuq_quat_canonical_f32(q4(0.0f, 0.0f, 0.0f, 0.0f)));
    /* w = 0: the first non-zero of x, y, z is made positive */
    assert_q_exact(0.0f, 0.0f, 1.0f, -2.0f, imuq_quat_canonical_f32(q4(-0.0f, 0.0f, -1.0f, 2.0f)));
}

static void test_bad_quat_canonical_denormal(void)
{
    assert_q_exact(DENORM, -1.0f, 0.0f, 0.0f, imuq_quat_canonical_f32(q4(-DENORM, 1.0f, 0.0f, 0.0f)));
    assert_q_exact(0.0f, DENORM, -1.0f, 0.0f, imuq_quat_canonical_f32(q4(0.0f, -DENORM, 1.0f, 0.0f)));
}

static void test_bad_quat_canonical_huge(void)
{
    assert_q_exact(FLT_MAX, -FLT_MAX, 0.0f, HUGE_F,
                   imuq_quat_canonical_f32(q4(-FLT_MAX, FLT_MAX, 0.0f, -HUGE_F)));
}

static void test_bad_quat_canonical_nonunit(void)
{
    assert_q_exact(2.0f, -1.0f, 0.0f, 0.0f, imuq_quat_canonical_f32(q4(-2.0f, 1.0f, 0.0f, 0.0f)));
    assert_q_exact(3.0f, 1.0f, 0.0f, 0.0f, imuq_quat_canonical_f32(q4(3.0f, 1.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_exp_nan(void)
{
    assert_identity_f32(imuq_quat_exp_f32(q4(NAN, 0.0f, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_exp_f32(q4(0.0f, NAN, 0.0f, 0.0f)));
}

static void test_bad_quat_exp_inf(void)
{
    assert_identity_f32(imuq_quat_exp_f32(q4(INFINITY, 0.0f, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_exp_f32(q4(0.0f, 0.0f, -INFINITY, 0.0f)));
}

static void test_bad_quat_exp_zero(void)
{
    assert_identity_f32(imuq_quat_exp_f32(q4(0.0f, 0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_exp_denormal(void)
{
    assert_q_exact(1.0f, DENORM, 0.0f, 0.0f, imuq_quat_exp_f32(q4(0.0f, DENORM, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_exp_f32(q4(DENORM, 0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_exp_huge(void)
{
    imuq_quat_f32_t e;
    /* e^w beyond float range: the magnitude saturates at FLT_MAX */
    assert_q_exact(FLT_MAX, 0.0f, 0.0f, 0.0f, imuq_quat_exp_f32(q4(100.0f, 0.0f, 0.0f, 0.0f)));
    e = imuq_quat_exp_f32(q4(HUGE_F, 0.0f, 0.0f, 1.0f));
    TEST_ASSERT_TRUE(q_fin(e));
    TEST_ASSERT_FLOAT_WITHIN(1e-6 * (double)FLT_MAX, cos(1.0) * (double)FLT_MAX, e.w);
    TEST_ASSERT_FLOAT_WITHIN(1e-6 * (double)FLT_MAX, sin(1.0) * (double)FLT_MAX, e.z);
    /* huge |v|: still unit (e^0 = 1) */
    e = imuq_quat_exp_f32(q4(0.0f, HUGE_F, 0.0f, 0.0f));
    TEST_ASSERT_TRUE(q_fin(e));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, qnorm_d(e));
    /* |v| beyond FLT_MAX: identity */
    assert_identity_f32(imuq_quat_exp_f32(q4(0.0f, FLT_MAX, FLT_MAX, 0.0f)));
    /* e^w underflows to 0 for w = -1e30: the zero quaternion, finite */
    e = imuq_quat_exp_f32(q4(-HUGE_F, 1.0f, 0.0f, 0.0f));
    TEST_ASSERT_TRUE(q_fin(e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, qnorm_d(e));
}

static void test_bad_quat_exp_nonunit(void)
{
    const imuq_quat_f32_t e = imuq_quat_exp_f32(q4(1.0f, 0.5f, 0.0f, 0.0f));
    const double ee = exp(1.0);
    assert_q_near(1e-6 * ee, ee * cos(0.5), ee * sin(0.5), 0.0, 0.0, e);
}

static void test_bad_quat_log_nan(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_log_f32(q4(NAN, 0.0f, 0.0f, 0.0f), &out));
    assert_zero_q(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_log_f32(q4(1.0f, 0.0f, NAN, 0.0f), &out));
    assert_zero_q(out);
}

static void test_bad_quat_log_inf(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_log_f32(q4(INFINITY, 0.0f, 0.0f, 0.0f), &out));
    assert_zero_q(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_log_f32(q4(1.0f, 0.0f, 0.0f, -INFINITY), &out));
    assert_zero_q(out);
}

static void test_bad_quat_log_zero(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_log_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), &out));
    assert_zero_q(out);
}

static void test_bad_quat_log_denormal(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q4(DENORM, 0.0f, 0.0f, 0.0f), &out));
    assert_q_near(1e-5, log((double)DENORM), 0.0, 0.0, 0.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q4(0.0f, DENORM, 0.0f, 0.0f), &out));
    assert_q_near(1e-5, log((double)DENORM), HALF_PI_D, 0.0, 0.0, out);
}

static void test_bad_quat_log_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    const double t = PI_D / 3.0 / sqrt(3.0); /* theta = atan2(sqrt 3, 1) along (1, 1, 1)/sqrt 3 */
    /* ln|q| is finite although |q| = 2 FLT_MAX is not representable */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_log_f32(q4(FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX), &out));
    assert_q_near(3e-5, log((double)FLT_MAX) + log(2.0), t, t, t, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q4(HUGE_F, 0.0f, 0.0f, 0.0f), &out));
    assert_q_near(1e-5, log(1e30), 0.0, 0.0, 0.0, out);
}

static void test_bad_quat_log_nonunit(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q4(2.0f, 0.0f, 0.0f, 0.0f), &out));
    assert_q_near(1e-6, log(2.0), 0.0, 0.0, 0.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q4(0.0f, 0.0f, 3.0f, 0.0f), &out));
    assert_q_near(1e-6, log(3.0), 0.0, HALF_PI_D, 0.0, out);
    /* negative real: half turn about x (documented) */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q4(-2.0f, 0.0f, 0.0f, 0.0f), &out));
    assert_q_near(1e-6, log(2.0), PI_D, 0.0, 0.0, out);
}

static void test_bad_quat_log_alias(void)
{
    imuq_quat_f32_t q = q4(0.0f, 0.0f, 0.0f, 2.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_log_f32(q, &q));
    assert_q_near(1e-6, log(2.0), 0.0, 0.0, HALF_PI_D, q);
    q = q4(0.0f, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_log_f32(q, &q));
    assert_zero_q(q);
}

static void test_bad_quat_log_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_log_f32(q4(1.0f, 0.0f, 0.0f, 0.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_log_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), NULL));
}

static void test_bad_quat_from_rotvec_nan(void)
{
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(NAN, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(1.0f, 0.0f, NAN)));
}

static void test_bad_quat_from_rotvec_inf(void)
{
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(INFINITY, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(0.0f, -INFINITY, 0.0f)));
}

static void test_bad_quat_from_rotvec_zero(void)
{
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(0.0f, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(-0.0f, 0.0f, -0.0f)));
}

static void test_bad_quat_from_rotvec_denormal(void)
{
    const imuq_quat_f32_t q = imuq_quat_from_rotvec_f32(v3(DENORM, 0.0f, 0.0f));
    assert_unit(q);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, q.w);
    TEST_ASSERT_FLOAT_WITHIN(3e-45, 0.5 * (double)DENORM, q.x);
}

static void test_bad_quat_from_rotvec_huge(void)
{
    assert_unit(imuq_quat_from_rotvec_f32(v3(HUGE_F, 0.0f, 0.0f)));
    assert_unit(imuq_quat_from_rotvec_f32(v3(0.0f, 0.0f, FLT_MAX)));
    /* |rv| beyond FLT_MAX: identity */
    assert_identity_f32(imuq_quat_from_rotvec_f32(v3(FLT_MAX, FLT_MAX, 0.0f)));
}

static void test_bad_quat_to_rotvec_nan(void)
{
    imuq_vec3_f32_t v = imuq_quat_to_rotvec_f32(q4(NAN, 0.0f, 0.0f, 0.0f));
    assert_zero_v(v);
    v = imuq_quat_to_rotvec_f32(q4(0.7f, 0.7f, NAN, 0.0f));
    assert_zero_v(v);
}

static void test_bad_quat_to_rotvec_inf(void)
{
    assert_zero_v(imuq_quat_to_rotvec_f32(q4(INFINITY, 0.0f, 0.0f, 0.0f)));
    assert_zero_v(imuq_quat_to_rotvec_f32(q4(0.0f, 0.0f, 0.0f, -INFINITY)));
}

static void test_bad_quat_to_rotvec_zero(void)
{
    assert_zero_v(imuq_quat_to_rotvec_f32(q4(0.0f, 0.0f, 0.0f, 0.0f)));
    assert_zero_v(imuq_quat_to_rotvec_f32(imuq_quat_identity_f32()));
}

static void test_bad_quat_to_rotvec_denormal(void)
{
    assert_v_near(1e-6, HALF_PI_D, 0.0, 0.0, imuq_quat_to_rotvec_f32(q4(DENORM, DENORM, 0.0f, 0.0f)));
}

static void test_bad_quat_to_rotvec_huge(void)
{
    assert_v_near(1e-6, HALF_PI_D, 0.0, 0.0,
                  imuq_quat_to_rotvec_f32(q4(FLT_MAX, FLT_MAX, 0.0f, 0.0f)));
    assert_zero_v(imuq_quat_to_rotvec_f32(q4(FLT_MAX, 0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_to_rotvec_nonunit(void)
{
    assert_v_near(1e-6, 0.0, 0.0, HALF_PI_D, imuq_quat_to_rotvec_f32(q4(2.0f, 0.0f, 0.0f, 2.0f)));
    /* sign made canonical first: -q is the same rotation */
    assert_v_near(1e-6, 0.0, 0.0, -HALF_PI_D, imuq_quat_to_rotvec_f32(q4(-2.0f, 0.0f, 0.0f, 2.0f)));
}

static void test_bad_quat_integrate_nan(void)
{
    const imuq_quat_f32_t q = q4(0.0f, 0.0f, 0.0f, 3.0f);
    const imuq_vec3_f32_t w = v3(0.0f, 0.0f, 1.0f);
    imuq_quat_f32_t out = junk_q();
    /* NaN in q: identity */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_integrate_f32(q4(NAN, 0.0f, 0.0f, 0.0f), w, 0.01f, &out));
    assert_identity_f32(out);
    /* NaN in omega or dt: q normalised */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_integrate_f32(q, v3(NAN, 0.0f, 0.0f), 0.01f, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_integrate_f32(q, w, NAN, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
    /* q is checked first: a zero q with NaN omega is DEGENERATE */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_integrate_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), v3(NAN, 0.0f, 0.0f),
                                                  0.01f, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_integrate_inf(void)
{
    const imuq_quat_f32_t q = q4(0.0f, 0.0f, 0.0f, 3.0f);
    const imuq_vec3_f32_t w = v3(0.0f, 0.0f, 1.0f);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_integrate_f32(q4(1.0f, INFINITY, 0.0f, 0.0f), w, 0.01f, &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_integrate_f32(q, v3(0.0f, -INFINITY, 0.0f), 0.01f, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_integrate_f32(q, w, INFINITY, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
}

static void test_bad_quat_integrate_zero(void)
{
    const imuq_quat_f32_t q = q4(0.0f, 0.0f, 0.0f, 3.0f);
    const imuq_vec3_f32_t w = v3(0.0f, 0.0f, 1.0f);
    imuq_quat_f32_t out = junk_q();
    /* q = 0: DEGENERATE, identity */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_integrate_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), w, 0.01f, &out));
    assert_identity_f32(out);
    /* dt = 0 or omega = 0: q normalised, OK */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(q, w, 0.0f, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(q, v3(0.0f, 0.0f, 0.0f), 0.01f, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
    /* dt < 0: RANGE, q normalised */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_quat_integrate_f32(q, w, -0.01f, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
}

static void test_bad_quat_integrate_denormal(void)
{
    imuq_quat_f32_t out = junk_q();
    /* subnormal q: normalised, then rotated by 0.5 rad about z */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(q4(DENORM, 0.0f, 0.0f, 0.0f),
                                                           v3(0.0f, 0.0f, 1.0f), 0.5f, &out));
    assert_rot(1e-6, q4((float)cos(0.25), 0.0f, 0.0f, (float)sin(0.25)), out);
    /* subnormal rate or dt: no rotation */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(rz90(), v3(DENORM, 0.0f, 0.0f), 1.0f, &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(rz90(), v3(1.0f, 0.0f, 0.0f), DENORM, &out));
    assert_rot(1e-6, rz90(), out);
}

static void test_bad_quat_integrate_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    /* huge q: normalised */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX),
                                                           v3(0.0f, 0.0f, 0.0f), 0.01f, &out));
    assert_rot(1e-6, rz90(), out);
    /* huge rate, finite omega dt: a unit result */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(rz90(), v3(HUGE_F, 0.0f, 0.0f), 1e-3f, &out));
    assert_unit(out);
    /* omega dt overflows: RANGE, q normalised */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE,
                          imuq_quat_integrate_f32(q4(0.0f, 0.0f, 0.0f, 3.0f), v3(FLT_MAX, 0.0f, 0.0f),
                                                  10.0f, &out));
    assert_q_exact(0.0f, 0.0f, 0.0f, 1.0f, out);
}

static void test_bad_quat_integrate_nonunit(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(q4(2.0f, 0.0f, 0.0f, 0.0f),
                                                           v3(0.0f, 0.0f, (float)PI_D), 0.5f, &out));
    assert_rot(1e-6, rz90(), out);
}

static void test_bad_quat_integrate_alias(void)
{
    imuq_quat_f32_t q = q4(2.0f, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_f32(q, v3(0.0f, 0.0f, (float)PI_D), 0.5f, &q));
    assert_rot(1e-6, rz90(), q);
}

static void test_bad_quat_integrate_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_integrate_f32(rz90(), v3(0.0f, 0.0f, 1.0f), 0.01f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_integrate_f32(q4(NAN, 0.0f, 0.0f, 0.0f), v3(0.0f, 0.0f, 1.0f),
                                                  -1.0f, NULL));
}

static void test_bad_quat_from_two_vectors_nan(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_two_vectors_f32(v3(NAN, 0.0f, 0.0f), v3(0.0f, 1.0f, 0.0f), &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_two_vectors_f32(v3(1.0f, 0.0f, 0.0f), v3(0.0f, NAN, 0.0f), &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_two_vectors_inf(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_two_vectors_f32(v3(INFINITY, 0.0f, 0.0f), v3(0.0f, 1.0f, 0.0f),
                                                         &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_two_vectors_f32(v3(1.0f, 0.0f, 0.0f), v3(0.0f, 0.0f, -INFINITY),
                                                         &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_two_vectors_zero(void)
{
    const imuq_vec3_f32_t z = v3(0.0f, 0.0f, 0.0f);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_two_vectors_f32(z, v3(0.0f, 1.0f, 0.0f), &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_two_vectors_f32(v3(1.0f, 0.0f, 0.0f), z, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_two_vectors_denormal(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_f32(v3(DENORM, 0.0f, 0.0f),
                                                                  v3(0.0f, DENORM, 0.0f), &out));
    assert_rot(1e-6, rz90(), out);
}

static void test_bad_quat_from_two_vectors_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_f32(v3(FLT_MAX, 0.0f, 0.0f),
                                                                  v3(0.0f, FLT_MAX, 0.0f), &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_f32(v3(HUGE_F, HUGE_F, 0.0f),
                                                                  v3(-HUGE_F, HUGE_F, 0.0f), &out));
    assert_rot(1e-6, rz90(), out);
}

static void test_bad_quat_from_two_vectors_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_two_vectors_f32(v3(1.0f, 0.0f, 0.0f),
                                                                        v3(0.0f, 1.0f, 0.0f), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_two_vectors_f32(v3(0.0f, 0.0f, 0.0f),
                                                                        v3(NAN, 1.0f, 0.0f), NULL));
}

/* ========================== convert_f32.h, interp_f32.h ===================================== */

static void test_bad_quat_to_mat3_nan(void)
{
    imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(NAN, 0.0f, 0.0f, 0.0f));
    assert_identity_mat(&m);
    m = imuq_quat_to_mat3_f32(q4(0.5f, 0.5f, NAN, 0.5f));
    assert_identity_mat(&m);
}

static void test_bad_quat_to_mat3_inf(void)
{
    imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(1.0f, INFINITY, 0.0f, 0.0f));
    assert_identity_mat(&m);
    m = imuq_quat_to_mat3_f32(q4(-INFINITY, 0.0f, 0.0f, 0.0f));
    assert_identity_mat(&m);
}

static void test_bad_quat_to_mat3_zero(void)
{
    const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(0.0f, 0.0f, 0.0f, 0.0f));
    assert_identity_mat(&m);
}

static void test_bad_quat_to_mat3_denormal(void)
{
    const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(DENORM, 0.0f, 0.0f, DENORM));
    assert_rz90_mat(1e-6, &m);
}

static void test_bad_quat_to_mat3_huge(void)
{
    const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX));
    assert_rz90_mat(1e-6, &m);
}

static void test_bad_quat_to_mat3_nonunit(void)
{
    const imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q4(-3.0f, 0.0f, 0.0f, -3.0f));
    assert_rz90_mat(1e-6, &m);
}

static const imuq_mat3_f32_t *mat123(void)
{
    static const imuq_mat3_f32_t m = {{1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f}};
    return &m;
}

static void test_bad_mat3_mul_vec3_nan(void)
{
    imuq_mat3_f32_t m = *mat123();
    imuq_vec3_f32_t r = imuq_mat3_mul_vec3_f32(&m, v3(NAN, 0.0f, 0.0f));
    TEST_ASSERT_TRUE(isnan(r.x) && isnan(r.y) && isnan(r.z));
    m.m[4] = NAN;
    r = imuq_mat3_mul_vec3_f32(&m, v3(1.0f, 1.0f, 1.0f));
    TEST_ASSERT_TRUE(isnan(r.y));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 6.0, r.x);
    assert_v_exact(6.0f, 15.0f, 24.0f, imuq_mat3_mul_vec3_f32(mat123(), v3(1.0f, 1.0f, 1.0f)));
}

static void test_bad_mat3_mul_vec3_inf(void)
{
    imuq_mat3_f32_t m = *mat123();
    imuq_vec3_f32_t r = imuq_mat3_mul_vec3_f32(&m, v3(INFINITY, 0.0f, 0.0f));
    TEST_ASSERT_TRUE(pinf(r.x) && pinf(r.y) && pinf(r.z));
    m.m[0] = -INFINITY;
    r = imuq_mat3_mul_vec3_f32(&m, v3(1.0f, 1.0f, 1.0f));
    TEST_ASSERT_TRUE(minf(r.x));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 15.0, r.y);
    assert_v_exact(6.0f, 15.0f, 24.0f, imuq_mat3_mul_vec3_f32(mat123(), v3(1.0f, 1.0f, 1.0f)));
}

static void test_bad_mat3_mul_vec3_zero(void)
{
    const imuq_mat3_f32_t z = mat9(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
    assert_zero_v(imuq_mat3_mul_vec3_f32(&z, v3(1.0f, 2.0f, 3.0f)));
    assert_zero_v(imuq_mat3_mul_vec3_f32(mat123(), v3(0.0f, 0.0f, 0.0f)));
}

static void test_bad_mat3_mul_vec3_denormal(void)
{
    const imuq_mat3_f32_t id = mat9(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    const imuq_mat3_f32_t dm = mat_scaled_rz90(DENORM);
    assert_v_exact(DENORM, -DENORM, 2.0f * DENORM, imuq_mat3_mul_vec3_f32(&id, v3(DENORM, -DENORM, 2.0f * DENORM)));
    assert_v_exact(-DENORM, DENORM, DENORM, imuq_mat3_mul_vec3_f32(&dm, v3(1.0f, 1.0f, 1.0f)));
}

static void test_bad_mat3_mul_vec3_huge(void)
{
    const imuq_mat3_f32_t id = mat9(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    const imuq_mat3_f32_t hm = mat_scaled_rz90(FLT_MAX);
    imuq_vec3_f32_t r;
    assert_v_exact(FLT_MAX, -HUGE_F, 0.0f, imuq_mat3_mul_vec3_f32(&id, v3(FLT_MAX, -HUGE_F, 0.0f)));
    assert_v_exact(-FLT_MAX, FLT_MAX, FLT_MAX, imuq_mat3_mul_vec3_f32(&hm, v3(1.0f, 1.0f, 1.0f)));
    /* IEEE overflow */
    r = imuq_mat3_mul_vec3_f32(&hm, v3(2.0f, 0.0f, 0.0f));
    TEST_ASSERT_TRUE(pinf(r.y));
    r = imuq_mat3_mul_vec3_f32(mat123(), v3(FLT_MAX, FLT_MAX, 0.0f));
    TEST_ASSERT_TRUE(pinf(r.x) && pinf(r.y) && pinf(r.z));
}

static void test_bad_mat3_mul_vec3_null(void)
{
    assert_zero_v(imuq_mat3_mul_vec3_f32(NULL, v3(1.0f, 2.0f, 3.0f)));
    assert_zero_v(imuq_mat3_mul_vec3_f32(NULL, v3(NAN, INFINITY, 0.0f)));
}

static void test_bad_quat_from_mat3_nan(void)
{
    imuq_mat3_f32_t m = mat_scaled_rz90(1.0f);
    imuq_quat_f32_t out = junk_q();
    m.m[5] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_from_mat3_f32(&m, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_mat3_inf(void)
{
    imuq_mat3_f32_t m = mat_scaled_rz90(1.0f);
    imuq_quat_f32_t out = junk_q();
    m.m[8] = -INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_quat_from_mat3_f32(&m, &out));
    assert_identity_f32(out);
}

/* The zero matrix is a finite non-rotation: its Shepperd estimate is exactly the identity. */
static void test_bad_quat_from_mat3_zero(void)
{
    const imuq_mat3_f32_t z = mat9(0.0f, -0.0f, 0.0f, 0.0f, 0.0f, -0.0f, 0.0f, 0.0f, 0.0f);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&z, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_mat3_denormal(void)
{
    const imuq_mat3_f32_t dm = mat_scaled_rz90(DENORM);
    const imuq_mat3_f32_t rz = mat9(DENORM, -1.0f, 0.0f, 1.0f, -DENORM, DENORM, 0.0f, 0.0f, 1.0f);
    imuq_quat_f32_t out = junk_q();
    /* all entries subnormal: DENORM R is a scaled rotation, so it gives the rotation of R */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&dm, &out));
    assert_rot(1e-6, rz90(), out);
    /* a rotation with subnormal entries */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&rz, &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_TRUE(out.w >= 0.0f);
}

/* m is divided by its RMS row norm first: FLT_MAX R gives the rotation of R. */
static void test_bad_quat_from_mat3_huge(void)
{
    const imuq_mat3_f32_t hm = mat_scaled_rz90(FLT_MAX);
    const imuq_mat3_f32_t big = mat9(HUGE_F, 0.0f, 0.0f, 0.0f, HUGE_F, 0.0f, 0.0f, 0.0f, HUGE_F);
    const imuq_mat3_f32_t all = mat9(FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX, -FLT_MAX,
                                     -FLT_MAX, FLT_MAX, FLT_MAX);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&hm, &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_TRUE(out.w >= 0.0f);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&big, &out));
    assert_rot(1e-6, imuq_quat_identity_f32(), out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_mat3_f32(&all, &out));
    assert_unit(out);
    TEST_ASSERT_TRUE(out.w >= 0.0f);
}

static void test_bad_quat_from_mat3_null(void)
{
    const imuq_mat3_f32_t rz = mat_scaled_rz90(1.0f);
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_mat3_f32(NULL, &out));
    assert_identity_f32(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_mat3_f32(&rz, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_mat3_f32(NULL, NULL));
}

static void test_bad_quat_from_axis_angle_nan(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_axis_angle_f32(v3(0.0f, NAN, 1.0f), 1.0f, &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 1.0f), NAN, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_axis_angle_inf(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_axis_angle_f32(v3(INFINITY, 0.0f, 0.0f), 1.0f, &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 1.0f), -INFINITY, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_axis_angle_zero(void)
{
    imuq_quat_f32_t out = junk_q();
    /* zero axis: DEGENERATE, identity; zero angle: the identity, OK */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 0.0f), 1.0f, &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 1.0f), 0.0f, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_from_axis_angle_denormal(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, DENORM),
                                                                 (float)HALF_PI_D, &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 1.0f), DENORM, &out));
    assert_rot(1e-6, imuq_quat_identity_f32(), out);
}

static void test_bad_quat_from_axis_angle_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, FLT_MAX),
                                                                 (float)HALF_PI_D, &out));
    assert_rot(1e-6, rz90(), out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(v3(1.0f, 0.0f, 0.0f), HUGE_F, &out));
    assert_unit(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_f32(v3(1.0f, 0.0f, 0.0f), FLT_MAX, &out));
    assert_unit(out);
}

static void test_bad_quat_from_axis_angle_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 1.0f), 1.0f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_axis_angle_f32(v3(0.0f, 0.0f, 0.0f), NAN, NULL));
}

static void check_axis_angle_fallback(imuq_status_t expect, imuq_quat_f32_t q)
{
    imuq_vec3_f32_t axis = junk_v();
    float angle = JUNK;
    TEST_ASSERT_EQUAL_INT(expect, imuq_quat_to_axis_angle_f32(q, &axis, &angle));
    assert_v_exact(1.0f, 0.0f, 0.0f, axis);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, angle);
}

static void check_axis_angle_rz90(imuq_quat_f32_t q)
{
    imuq_vec3_f32_t axis = junk_v();
    float angle = JUNK;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(q, &axis, &angle));
    assert_v_near(1e-6, 0.0, 0.0, 1.0, axis);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, HALF_PI_D, angle);
}

static void test_bad_quat_to_axis_angle_nan(void)
{
    check_axis_angle_fallback(IMUQ_ERR_NOT_FINITE, q4(NAN, 0.0f, 0.0f, 0.0f));
    check_axis_angle_fallback(IMUQ_ERR_NOT_FINITE, q4(0.7f, 0.0f, 0.0f, NAN));
}

static void test_bad_quat_to_axis_angle_inf(void)
{
    check_axis_angle_fallback(IMUQ_ERR_NOT_FINITE, q4(INFINITY, 0.0f, 0.0f, 0.0f));
    check_axis_angle_fallback(IMUQ_ERR_NOT_FINITE, q4(0.0f, -INFINITY, 0.0f, 0.0f));
}

static void test_bad_quat_to_axis_angle_zero(void)
{
    check_axis_angle_fallback(IMUQ_ERR_DEGENERATE, q4(0.0f, 0.0f, 0.0f, 0.0f));
    /* the zero rotation (not an error): axis (1, 0, 0), angle 0 */
    check_axis_angle_fallback(IMUQ_OK, imuq_quat_identity_f32());
}

static void test_bad_quat_to_axis_angle_denormal(void)
{
    check_axis_angle_rz90(q4(DENORM, 0.0f, 0.0f, DENORM));
}

static void test_bad_quat_to_axis_angle_huge(void)
{
    check_axis_angle_rz90(q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX));
}

static void test_bad_quat_to_axis_angle_nonunit(void)
{
    imuq_vec3_f32_t axis = junk_v();
    float angle = JUNK;
    check_axis_angle_rz90(q4(2.0f, 0.0f, 0.0f, 2.0f));
    /* -q: canonical sign first, so the angle stays in [0, pi] and the axis flips */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_axis_angle_f32(q4(-2.0f, 0.0f, 0.0f, 2.0f), &axis,
                                                               &angle));
    assert_v_near(1e-6, 0.0, 0.0, -1.0, axis);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, HALF_PI_D, angle);
}

static void test_bad_quat_to_axis_angle_null(void)
{
    imuq_vec3_f32_t axis = junk_v();
    float angle = JUNK;
    /* the non-NULL output still gets the fallback */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_axis_angle_f32(rz90(), NULL, &angle));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, angle);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_axis_angle_f32(rz90(), &axis, NULL));
    assert_v_exact(1.0f, 0.0f, 0.0f, axis);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_axis_angle_f32(rz90(), NULL, NULL));
}

static imuq_euler_f32_t eul(float roll, float pitch, float yaw)
{
    imuq_euler_f32_t e;
    e.roll = roll;
    e.pitch = pitch;
    e.yaw = yaw;
    return e;
}

static void test_bad_quat_from_euler_nan(void)
{
    assert_identity_f32(imuq_quat_from_euler_f32(eul(NAN, 0.1f, 0.2f)));
    assert_identity_f32(imuq_quat_from_euler_f32(eul(0.1f, NAN, 0.2f)));
    assert_identity_f32(imuq_quat_from_euler_f32(eul(0.1f, 0.2f, NAN)));
}

static void test_bad_quat_from_euler_inf(void)
{
    assert_identity_f32(imuq_quat_from_euler_f32(eul(INFINITY, 0.0f, 0.0f)));
    assert_identity_f32(imuq_quat_from_euler_f32(eul(0.0f, -INFINITY, 0.0f)));
    assert_identity_f32(imuq_quat_from_euler_f32(eul(0.0f, 0.0f, INFINITY)));
}

static void test_bad_quat_from_euler_zero(void)
{
    assert_identity_f32(imuq_quat_from_euler_f32(eul(0.0f, 0.0f, 0.0f)));
}

static void test_bad_quat_from_euler_denormal(void)
{
    const imuq_quat_f32_t q = imuq_quat_from_euler_f32(eul(DENORM, -DENORM, DENORM));
    assert_rot(1e-6, imuq_quat_identity_f32(), q);
}

static void test_bad_quat_from_euler_huge(void)
{
    assert_unit(imuq_quat_from_euler_f32(eul(HUGE_F, 0.0f, 0.0f)));
    assert_unit(imuq_quat_from_euler_f32(eul(0.0f, -HUGE_F, 0.0f)));
    assert_unit(imuq_quat_from_euler_f32(eul(FLT_MAX, FLT_MAX, -FLT_MAX)));
}

static void check_euler_fallback(imuq_status_t expect, imuq_quat_f32_t q)
{
    imuq_euler_f32_t e = eul(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(expect, imuq_quat_to_euler_f32(q, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, e.roll);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, e.pitch);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, e.yaw);
}

/* q is yaw +90 deg (about z): roll 0, pitch 0, yaw pi/2 */
static void check_euler_yaw90(imuq_quat_f32_t q)
{
    imuq_euler_f32_t e = eul(JUNK, JUNK, JUNK);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_f32(q, &e));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, e.roll);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, e.pitch);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, HALF_PI_D, e.yaw);
}

static void test_bad_quat_to_euler_nan(void)
{
    check_euler_fallback(IMUQ_ERR_NOT_FINITE, q4(NAN, 0.0f, 0.0f, 0.0f));
    check_euler_fallback(IMUQ_ERR_NOT_FINITE, q4(0.5f, 0.5f, NAN, 0.5f));
}

static void test_bad_quat_to_euler_inf(void)
{
    check_euler_fallback(IMUQ_ERR_NOT_FINITE, q4(INFINITY, 0.0f, 0.0f, 0.0f));
    check_euler_fallback(IMUQ_ERR_NOT_FINITE, q4(0.0f, 0.0f, 0.0f, -INFINITY));
}

static void test_bad_quat_to_euler_zero(void)
{
    check_euler_fallback(IMUQ_ERR_DEGENERATE, q4(0.0f, 0.0f, 0.0f, 0.0f));
}

static void test_bad_quat_to_euler_denormal(void)
{
    check_euler_yaw90(q4(DENORM, 0.0f, 0.0f, DENORM));
}

static void test_bad_quat_to_euler_huge(void)
{
    check_euler_yaw90(q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX));
}

static void test_bad_quat_to_euler_nonunit(void)
{
    check_euler_yaw90(q4(2.0f, 0.0f, 0.0f, 2.0f));
    check_euler_yaw90(q4(-0.5f, 0.0f, 0.0f, -0.5f));
}

static void test_bad_quat_to_euler_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_euler_f32(rz90(), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_euler_f32(q4(NAN, 0.0f, 0.0f, 0.0f), NULL));
}

static void check_gravity_fallback(imuq_status_t expect, imuq_vec3_f32_t acc, imuq_earth_frame_t fr)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(expect, imuq_quat_from_gravity_f32(acc, fr, &out));
    assert_identity_f32(out);
}

/* acc along sensor +y read as "up" in ENU: a roll of +90 deg maps it onto +z */
static void check_gravity_y_up(imuq_vec3_f32_t acc)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_gravity_f32(acc, IMUQ_EARTH_ENU, &out));
    assert_rot(1e-6, q4(SQRT1_2_F, SQRT1_2_F, 0.0f, 0.0f), out);
    assert_v_near(1e-6, 0.0, 0.0, 1.0, imuq_quat_rotate_f32(out, v3(0.0f, 1.0f, 0.0f)));
}

static void test_bad_quat_from_gravity_nan(void)
{
    check_gravity_fallback(IMUQ_ERR_NOT_FINITE, v3(NAN, 0.0f, 9.8f), IMUQ_EARTH_ENU);
    check_gravity_fallback(IMUQ_ERR_NOT_FINITE, v3(0.0f, 0.0f, NAN), IMUQ_EARTH_NED);
}

static void test_bad_quat_from_gravity_inf(void)
{
    check_gravity_fallback(IMUQ_ERR_NOT_FINITE, v3(0.0f, INFINITY, 9.8f), IMUQ_EARTH_NWU);
    check_gravity_fallback(IMUQ_ERR_NOT_FINITE, v3(0.0f, 0.0f, -INFINITY), IMUQ_EARTH_ENU);
}

static void test_bad_quat_from_gravity_zero(void)
{
    check_gravity_fallback(IMUQ_ERR_DEGENERATE, v3(0.0f, 0.0f, 0.0f), IMUQ_EARTH_ENU);
    check_gravity_fallback(IMUQ_ERR_DEGENERATE, v3(-0.0f, 0.0f, -0.0f), IMUQ_EARTH_NED);
}

static void test_bad_quat_from_gravity_denormal(void)
{
    check_gravity_y_up(v3(0.0f, DENORM, 0.0f));
}

/* huge acc: direction only; a frame value outside imuq_earth_frame_t: RANGE, identity */
static void test_bad_quat_from_gravity_huge(void)
{
    check_gravity_y_up(v3(0.0f, FLT_MAX, 0.0f));
    check_gravity_y_up(v3(0.0f, HUGE_F, 0.0f));
    check_gravity_fallback(IMUQ_ERR_RANGE, v3(0.0f, 0.0f, 9.8f), (imuq_earth_frame_t)3);
    check_gravity_fallback(IMUQ_ERR_RANGE, v3(0.0f, 0.0f, 9.8f), (imuq_earth_frame_t)100);
}

static void test_bad_quat_from_gravity_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_gravity_f32(v3(0.0f, 0.0f, 9.8f), IMUQ_EARTH_ENU, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_gravity_f32(v3(NAN, 0.0f, 0.0f), (imuq_earth_frame_t)3, NULL));
}

/* a frame value outside imuq_earth_frame_t (the "huge" column of an enum): RANGE, identity */
static void test_bad_quat_earth_frame_huge(void)
{
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE,
                          imuq_quat_earth_frame_f32((imuq_earth_frame_t)3, IMUQ_EARTH_ENU, &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE,
                          imuq_quat_earth_frame_f32(IMUQ_EARTH_NED, (imuq_earth_frame_t)100, &out));
    assert_identity_f32(out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_earth_frame_f32(IMUQ_EARTH_NWU, IMUQ_EARTH_NWU, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_earth_frame_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_earth_frame_f32(IMUQ_EARTH_ENU, IMUQ_EARTH_NED, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_earth_frame_f32((imuq_earth_frame_t)3, IMUQ_EARTH_NED, NULL));
}

typedef imuq_status_t (*interp_fn)(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                   imuq_quat_f32_t *out);

static void check_interp_fallback(imuq_status_t expect, imuq_quat_f32_t a, imuq_quat_f32_t b,
                                  float t)
{
    static const interp_fn fns[2] = {imuq_quat_slerp_f32, imuq_quat_nlerp_f32};
    int i;
    for (i = 0; i < 2; ++i) {
        imuq_quat_f32_t out = junk_q();
        TEST_ASSERT_EQUAL_INT(expect, fns[i](a, b, t, &out));
        assert_identity_f32(out);
    }
}

/* the midpoint of a and b (b = a rotated 90 deg about z) is 45 deg about z, for both */
static void check_interp_mid45(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    const imuq_quat_f32_t e = q4((float)cos(PI_D / 8.0), 0.0f, 0.0f, (float)sin(PI_D / 8.0));
    imuq_quat_f32_t out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, b, 0.5f, &out));
    assert_rot(1e-6, e, out);
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, b, 0.5f, &out));
    assert_rot(1e-6, e, out);
}

static void test_bad_quat_slerp_nan(void)
{
    const imuq_quat_f32_t k = rz90();
    check_interp_fallback(IMUQ_ERR_NOT_FINITE, q4(NAN, 0.0f, 0.0f, 0.0f), k, 0.5f);
    check_interp_fallback(IMUQ_ERR_NOT_FINITE, k, q4(1.0f, NAN, 0.0f, 0.0f), 0.5f);
    check_interp_fallback(IMUQ_ERR_NOT_FINITE, k, k, NAN);
}

static void test_bad_quat_slerp_inf(void)
{
    const imuq_quat_f32_t k = rz90();
    check_interp_fallback(IMUQ_ERR_NOT_FINITE, q4(INFINITY, 0.0f, 0.0f, 0.0f), k, 0.5f);
    check_interp_fallback(IMUQ_ERR_NOT_FINITE, k, q4(1.0f, 0.0f, -INFINITY, 0.0f), 0.5f);
    check_interp_fallback(IMUQ_ERR_NOT_FINITE, k, k, INFINITY);
}

static void test_bad_quat_slerp_zero(void)
{
    const imuq_quat_f32_t z = q4(0.0f, 0.0f, 0.0f, 0.0f);
    check_interp_fallback(IMUQ_ERR_DEGENERATE, z, rz90(), 0.5f);
    check_interp_fallback(IMUQ_ERR_DEGENERATE, rz90(), z, 0.5f);
}

static void test_bad_quat_slerp_denormal(void)
{
    imuq_quat_f32_t out = junk_q();
    check_interp_mid45(q4(DENORM, 0.0f, 0.0f, 0.0f), q4(DENORM, 0.0f, 0.0f, DENORM));
    /* a subnormal t: the start */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(imuq_quat_identity_f32(), rz90(), DENORM, &out));
    assert_rot(1e-6, imuq_quat_identity_f32(), out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(imuq_quat_identity_f32(), rz90(), DENORM, &out));
    assert_rot(1e-6, imuq_quat_identity_f32(), out);
}

/* huge a, b: normalised first; |t| so large that the weights overflow: NOT_FINITE, identity */
static void test_bad_quat_slerp_huge(void)
{
    const imuq_quat_f32_t a = imuq_quat_identity_f32();
    imuq_quat_f32_t out = junk_q();
    check_interp_mid45(q4(FLT_MAX, 0.0f, 0.0f, 0.0f), q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX));
    /* huge but harmless t: unit */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, rz90(), HUGE_F, &out));
    assert_unit(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, rz90(), HUGE_F, &out));
    assert_unit(out);
    /* slerp: t W overflows (4-D angle W = 1.5 rad > 1) */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_slerp_f32(a, q4((float)cos(1.5), (float)sin(1.5), 0.0f, 0.0f),
                                              FLT_MAX, &out));
    assert_identity_f32(out);
    /* nlerp: (1 - t) a + t b overflows */
    out = junk_q();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_quat_nlerp_f32(q4(0.6f, -0.8f, 0.0f, 0.0f), q4(0.6f, 0.8f, 0.0f, 0.0f),
                                              FLT_MAX, &out));
    assert_identity_f32(out);
}

static void test_bad_quat_slerp_nonunit(void)
{
    check_interp_mid45(q4(3.0f, 0.0f, 0.0f, 0.0f), q4(2.0f, 0.0f, 0.0f, 2.0f));
    /* -b is the same rotation: the shortest path is taken */
    check_interp_mid45(q4(3.0f, 0.0f, 0.0f, 0.0f), q4(-2.0f, 0.0f, 0.0f, -2.0f));
}

static void test_bad_quat_slerp_alias(void)
{
    const imuq_quat_f32_t e = q4((float)cos(PI_D / 8.0), 0.0f, 0.0f, (float)sin(PI_D / 8.0));
    imuq_quat_f32_t a = q4(2.0f, 0.0f, 0.0f, 0.0f);
    imuq_quat_f32_t q = q4(0.0f, 0.0f, 0.0f, 5.0f);
    /* out is one of the inputs, or the same variable for all three */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(a, rz90(), 0.5f, &a));
    assert_rot(1e-6, e, a);
    a = q4(2.0f, 0.0f, 0.0f, 0.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(a, rz90(), 0.5f, &a));
    assert_rot(1e-6, e, a);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_f32(q, q, 0.3f, &q));
    assert_q_near(1e-7, 0.0, 0.0, 0.0, 1.0, q);
    q = q4(0.0f, 0.0f, 0.0f, 5.0f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_f32(q, q, 0.3f, &q));
    assert_q_near(1e-7, 0.0, 0.0, 0.0, 1.0, q);
}

static void test_bad_quat_slerp_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_slerp_f32(rz90(), rz90(), 0.5f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_nlerp_f32(rz90(), rz90(), 0.5f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_slerp_f32(q4(NAN, 0.0f, 0.0f, 0.0f), rz90(), 0.5f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_nlerp_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), rz90(), 0.5f, NULL));
}

/* =================================== status.h =============================================== */

/* Every defined code has its own non-empty name (never "unknown"); a value outside the enum
 * gives "unknown", never NULL. */
static void test_bad_status_str_unknown(void)
{
    static const imuq_status_t codes[] = {
        IMUQ_OK, IMUQ_INFO_GIMBAL_LOCK, IMUQ_INFO_SATURATED, IMUQ_INFO_PENDING, IMUQ_INFO_REPLACED,
        IMUQ_INFO_SEQUENCE, IMUQ_ERR_NULL,
        IMUQ_ERR_NOT_FINITE, IMUQ_ERR_DEGENERATE, IMUQ_ERR_RANGE, IMUQ_ERR_CONFIG,
        IMUQ_ERR_NOT_INIT, IMUQ_ERR_LENGTH, IMUQ_ERR_CRC, IMUQ_ERR_UNKNOWN_ID, IMUQ_ERR_SEQUENCE};
    /* values that fit every enum representation (signed char included) */
    static const int unknown[] = {6, 7, 42, 127, -11, -12, -100, -128};
    const size_t n = sizeof codes / sizeof codes[0];
    size_t i;
    size_t j;
    TEST_ASSERT_EQUAL_INT(16, n);
    for (i = 0U; i < n; ++i) {
        const char *s = imuq_status_str(codes[i]);
        TEST_ASSERT_NOT_NULL(s);
        TEST_ASSERT_TRUE(s[0] != '\0');
        TEST_ASSERT_TRUE(strcmp(s, "unknown") != 0);
        TEST_ASSERT_TRUE(strncmp(s, "IMUQ_", 5U) == 0);
        for (j = 0U; j < i; ++j) {
            TEST_ASSERT_TRUE(strcmp(s, imuq_status_str(codes[j])) != 0);
        }
    }
    TEST_ASSERT_TRUE(strcmp(imuq_status_str(IMUQ_OK), "IMUQ_OK") == 0);
    TEST_ASSERT_TRUE(strcmp(imuq_status_str(IMUQ_ERR_SEQUENCE), "IMUQ_ERR_SEQUENCE") == 0);
    for (i = 0U; i < sizeof unknown / sizeof unknown[0]; ++i) {
        const char *s = imuq_status_str((imuq_status_t)unknown[i]);
        TEST_ASSERT_NOT_NULL(s);
        TEST_ASSERT_TRUE(strcmp(s, "unknown") == 0);
    }
}

int main(void)
{
    imuq_test_begin("test_bad_core");
    RUN_TEST(test_bad_vec3_arith_nan);
    RUN_TEST(test_bad_vec3_arith_inf);
    RUN_TEST(test_bad_vec3_arith_zero);
    RUN_TEST(test_bad_vec3_arith_denormal);
    RUN_TEST(test_bad_vec3_arith_huge);
    RUN_TEST(test_bad_vec3_norm_nan);
    RUN_TEST(test_bad_vec3_norm_inf);
    RUN_TEST(test_bad_vec3_norm_zero);
    RUN_TEST(test_bad_vec3_norm_denormal);
    RUN_TEST(test_bad_vec3_norm_huge);
    RUN_TEST(test_bad_vec3_is_finite_nan);
    RUN_TEST(test_bad_vec3_is_finite_inf);
    RUN_TEST(test_bad_vec3_is_finite_zero);
    RUN_TEST(test_bad_vec3_is_finite_denormal);
    RUN_TEST(test_bad_vec3_is_finite_huge);
    RUN_TEST(test_bad_vec3_normalize_nan);
    RUN_TEST(test_bad_vec3_normalize_inf);
    RUN_TEST(test_bad_vec3_normalize_zero);
    RUN_TEST(test_bad_vec3_normalize_denormal);
    RUN_TEST(test_bad_vec3_normalize_huge);
    RUN_TEST(test_bad_vec3_normalize_alias);
    RUN_TEST(test_bad_vec3_normalize_null);
    RUN_TEST(test_bad_quat_conj_nan);
    RUN_TEST(test_bad_quat_conj_inf);
    RUN_TEST(test_bad_quat_conj_zero);
    RUN_TEST(test_bad_quat_conj_denormal);
    RUN_TEST(test_bad_quat_conj_huge);
    RUN_TEST(test_bad_quat_conj_nonunit);
    RUN_TEST(test_bad_quat_arith_nan);
    RUN_TEST(test_bad_quat_arith_inf);
    RUN_TEST(test_bad_quat_arith_zero);
    RUN_TEST(test_bad_quat_arith_denormal);
    RUN_TEST(test_bad_quat_arith_huge);
    RUN_TEST(test_bad_quat_arith_nonunit);
    RUN_TEST(test_bad_quat_norm_nan);
    RUN_TEST(test_bad_quat_norm_inf);
    RUN_TEST(test_bad_quat_norm_zero);
    RUN_TEST(test_bad_quat_norm_denormal);
    RUN_TEST(test_bad_quat_norm_huge);
    RUN_TEST(test_bad_quat_norm_nonunit);
    RUN_TEST(test_bad_quat_is_finite_nan);
    RUN_TEST(test_bad_quat_is_finite_inf);
    RUN_TEST(test_bad_quat_is_finite_zero);
    RUN_TEST(test_bad_quat_is_finite_denormal);
    RUN_TEST(test_bad_quat_is_finite_huge);
    RUN_TEST(test_bad_quat_is_finite_nonunit);
    RUN_TEST(test_bad_quat_normalize_nan);
    RUN_TEST(test_bad_quat_normalize_inf);
    RUN_TEST(test_bad_quat_normalize_zero);
    RUN_TEST(test_bad_quat_normalize_denormal);
    RUN_TEST(test_bad_quat_normalize_huge);
    RUN_TEST(test_bad_quat_normalize_nonunit);
    RUN_TEST(test_bad_quat_normalize_alias);
    RUN_TEST(test_bad_quat_normalize_null);
    RUN_TEST(test_bad_quat_inverse_nan);
    RUN_TEST(test_bad_quat_inverse_inf);
    RUN_TEST(test_bad_quat_inverse_zero);
    RUN_TEST(test_bad_quat_inverse_denormal);
    RUN_TEST(test_bad_quat_inverse_huge);
    RUN_TEST(test_bad_quat_inverse_nonunit);
    RUN_TEST(test_bad_quat_inverse_alias);
    RUN_TEST(test_bad_quat_inverse_null);
    RUN_TEST(test_bad_quat_rotate_nan);
    RUN_TEST(test_bad_quat_rotate_inf);
    RUN_TEST(test_bad_quat_rotate_zero);
    RUN_TEST(test_bad_quat_rotate_denormal);
    RUN_TEST(test_bad_quat_rotate_huge);
    RUN_TEST(test_bad_quat_rotate_nonunit);
    RUN_TEST(test_bad_quat_angle_between_nan);
    RUN_TEST(test_bad_quat_angle_between_inf);
    RUN_TEST(test_bad_quat_angle_between_zero);
    RUN_TEST(test_bad_quat_angle_between_denormal);
    RUN_TEST(test_bad_quat_angle_between_huge);
    RUN_TEST(test_bad_quat_angle_between_nonunit);
    RUN_TEST(test_bad_quat_canonical_nan);
    RUN_TEST(test_bad_quat_canonical_inf);
    RUN_TEST(test_bad_quat_canonical_zero);
    RUN_TEST(test_bad_quat_canonical_denormal);
    RUN_TEST(test_bad_quat_canonical_huge);
    RUN_TEST(test_bad_quat_canonical_nonunit);
    RUN_TEST(test_bad_quat_exp_nan);
    RUN_TEST(test_bad_quat_exp_inf);
    RUN_TEST(test_bad_quat_exp_zero);
    RUN_TEST(test_bad_quat_exp_denormal);
    RUN_TEST(test_bad_quat_exp_huge);
    RUN_TEST(test_bad_quat_exp_nonunit);
    RUN_TEST(test_bad_quat_log_nan);
    RUN_TEST(test_bad_quat_log_inf);
    RUN_TEST(test_bad_quat_log_zero);
    RUN_TEST(test_bad_quat_log_denormal);
    RUN_TEST(test_bad_quat_log_huge);
    RUN_TEST(test_bad_quat_log_nonunit);
    RUN_TEST(test_bad_quat_log_alias);
    RUN_TEST(test_bad_quat_log_null);
    RUN_TEST(test_bad_quat_from_rotvec_nan);
    RUN_TEST(test_bad_quat_from_rotvec_inf);
    RUN_TEST(test_bad_quat_from_rotvec_zero);
    RUN_TEST(test_bad_quat_from_rotvec_denormal);
    RUN_TEST(test_bad_quat_from_rotvec_huge);
    RUN_TEST(test_bad_quat_to_rotvec_nan);
    RUN_TEST(test_bad_quat_to_rotvec_inf);
    RUN_TEST(test_bad_quat_to_rotvec_zero);
    RUN_TEST(test_bad_quat_to_rotvec_denormal);
    RUN_TEST(test_bad_quat_to_rotvec_huge);
    RUN_TEST(test_bad_quat_to_rotvec_nonunit);
    RUN_TEST(test_bad_quat_integrate_nan);
    RUN_TEST(test_bad_quat_integrate_inf);
    RUN_TEST(test_bad_quat_integrate_zero);
    RUN_TEST(test_bad_quat_integrate_denormal);
    RUN_TEST(test_bad_quat_integrate_huge);
    RUN_TEST(test_bad_quat_integrate_nonunit);
    RUN_TEST(test_bad_quat_integrate_alias);
    RUN_TEST(test_bad_quat_integrate_null);
    RUN_TEST(test_bad_quat_from_two_vectors_nan);
    RUN_TEST(test_bad_quat_from_two_vectors_inf);
    RUN_TEST(test_bad_quat_from_two_vectors_zero);
    RUN_TEST(test_bad_quat_from_two_vectors_denormal);
    RUN_TEST(test_bad_quat_from_two_vectors_huge);
    RUN_TEST(test_bad_quat_from_two_vectors_null);
    RUN_TEST(test_bad_quat_to_mat3_nan);
    RUN_TEST(test_bad_quat_to_mat3_inf);
    RUN_TEST(test_bad_quat_to_mat3_zero);
    RUN_TEST(test_bad_quat_to_mat3_denormal);
    RUN_TEST(test_bad_quat_to_mat3_huge);
    RUN_TEST(test_bad_quat_to_mat3_nonunit);
    RUN_TEST(test_bad_mat3_mul_vec3_nan);
    RUN_TEST(test_bad_mat3_mul_vec3_inf);
    RUN_TEST(test_bad_mat3_mul_vec3_zero);
    RUN_TEST(test_bad_mat3_mul_vec3_denormal);
    RUN_TEST(test_bad_mat3_mul_vec3_huge);
    RUN_TEST(test_bad_mat3_mul_vec3_null);
    RUN_TEST(test_bad_quat_from_mat3_nan);
    RUN_TEST(test_bad_quat_from_mat3_inf);
    RUN_TEST(test_bad_quat_from_mat3_zero);
    RUN_TEST(test_bad_quat_from_mat3_denormal);
    RUN_TEST(test_bad_quat_from_mat3_huge);
    RUN_TEST(test_bad_quat_from_mat3_null);
    RUN_TEST(test_bad_quat_from_axis_angle_nan);
    RUN_TEST(test_bad_quat_from_axis_angle_inf);
    RUN_TEST(test_bad_quat_from_axis_angle_zero);
    RUN_TEST(test_bad_quat_from_axis_angle_denormal);
    RUN_TEST(test_bad_quat_from_axis_angle_huge);
    RUN_TEST(test_bad_quat_from_axis_angle_null);
    RUN_TEST(test_bad_quat_to_axis_angle_nan);
    RUN_TEST(test_bad_quat_to_axis_angle_inf);
    RUN_TEST(test_bad_quat_to_axis_angle_zero);
    RUN_TEST(test_bad_quat_to_axis_angle_denormal);
    RUN_TEST(test_bad_quat_to_axis_angle_huge);
    RUN_TEST(test_bad_quat_to_axis_angle_nonunit);
    RUN_TEST(test_bad_quat_to_axis_angle_null);
    RUN_TEST(test_bad_quat_from_euler_nan);
    RUN_TEST(test_bad_quat_from_euler_inf);
    RUN_TEST(test_bad_quat_from_euler_zero);
    RUN_TEST(test_bad_quat_from_euler_denormal);
    RUN_TEST(test_bad_quat_from_euler_huge);
    RUN_TEST(test_bad_quat_to_euler_nan);
    RUN_TEST(test_bad_quat_to_euler_inf);
    RUN_TEST(test_bad_quat_to_euler_zero);
    RUN_TEST(test_bad_quat_to_euler_denormal);
    RUN_TEST(test_bad_quat_to_euler_huge);
    RUN_TEST(test_bad_quat_to_euler_nonunit);
    RUN_TEST(test_bad_quat_to_euler_null);
    RUN_TEST(test_bad_quat_from_gravity_nan);
    RUN_TEST(test_bad_quat_from_gravity_inf);
    RUN_TEST(test_bad_quat_from_gravity_zero);
    RUN_TEST(test_bad_quat_from_gravity_denormal);
    RUN_TEST(test_bad_quat_from_gravity_huge);
    RUN_TEST(test_bad_quat_from_gravity_null);
    RUN_TEST(test_bad_quat_earth_frame_huge);
    RUN_TEST(test_bad_quat_earth_frame_null);
    RUN_TEST(test_bad_quat_slerp_nan);
    RUN_TEST(test_bad_quat_slerp_inf);
    RUN_TEST(test_bad_quat_slerp_zero);
    RUN_TEST(test_bad_quat_slerp_denormal);
    RUN_TEST(test_bad_quat_slerp_huge);
    RUN_TEST(test_bad_quat_slerp_nonunit);
    RUN_TEST(test_bad_quat_slerp_alias);
    RUN_TEST(test_bad_quat_slerp_null);
    RUN_TEST(test_bad_status_str_unknown);
    return imuq_test_end();
}
