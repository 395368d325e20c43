/* Bad-input matrix of docs/reliability.md, section "align.h, calib.h, magcal.h": one test per
 * cell (test_bad_<row key>_<column>). Each test asserts the documented result of the row's
 * functions (the `///` comments of include/imuq/align.h, calib.h, magcal.h): the status, the
 * fallback written, and that no NaN comes out. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

static imuq_magcal_f32_t cal;

static void assert_zero_v(imuq_vec3_f32_t v)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, v.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, v.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, v.z);
}

static imuq_calib_f32_t model1(void)
{
    imuq_calib_f32_t m;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_init_f32(&m, 0.001f, 32767));
    m.offset_counts.x = 5.0f;
    return m;
}

static imuq_mag_model_f32_t mag1(void)
{
    imuq_mag_model_f32_t m;
    imuq_mag_model_identity_f32(&m);
    m.hard_iron = v3(20.0f, -35.0f, 10.0f);
    m.soft_inv[0] = 0.9f;
    m.field = 50.0f;
    return m;
}

/* ---- align_f32: vec3_f32, imu_f32 --------------------------------------------------------- */
static void test_bad_align_f32_nan(void)
{
    imuq_vec3_f32_t v[1] = { { NAN, 1.0f, 2.0f } };
    imuq_vec3_f32_t o = imuq_align_vec3_f32(IMUQ_ALIGN_PY_NX_PZ, v[0]);
    TEST_ASSERT_TRUE(isnan(o.y) && o.x < -0.5f && o.z > 1.5f); /* moved, not spread */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_imu_f32(IMUQ_ALIGN_PY_NX_PZ, v, 1u));
    TEST_ASSERT_TRUE(isnan(v[0].y) && isfinite(v[0].x) && isfinite(v[0].z));
}
static void test_bad_align_f32_inf(void)
{
    imuq_vec3_f32_t o = imuq_align_vec3_f32(IMUQ_ALIGN_PY_NX_PZ, v3(INFINITY, 1.0f, 2.0f));
    TEST_ASSERT_TRUE(isinf(o.y) && o.y > 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -1.0, o.x);
}
static void test_bad_align_f32_zero(void)
{
    imuq_vec3_f32_t o = imuq_align_vec3_f32(IMUQ_ALIGN_NX_NY_PZ, k_zero);
    assert_zero_v(o);
    TEST_ASSERT_TRUE(signbit(o.x) && signbit(o.y) && !signbit(o.z)); /* -0: a sign flip */
    o = imuq_align_vec3_f32(IMUQ_ALIGN_COUNT, v3(1.0f, 2.0f, 3.0f)); /* invalid: identity */
    TEST_ASSERT_FLOAT_WITHIN(0.0, 2.0, o.y);
}
static void test_bad_align_f32_huge(void)
{
    imuq_vec3_f32_t o = imuq_align_vec3_f32(IMUQ_ALIGN_NZ_NY_NX, v3(FLT_MAX, -FLT_MAX, HUGE_F));
    TEST_ASSERT_FLOAT_WITHIN(0.0, -HUGE_F, o.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, FLT_MAX, o.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, -FLT_MAX, o.z);
}
static void test_bad_align_f32_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_align_imu_f32(IMUQ_ALIGN_PX_PY_PZ, NULL, 3u));
}

/* ---- align_int: vec3_i16, vec3_i32, imu_i16 ------------------------------------------------ */
static void test_bad_align_int_zero(void)
{
    imuq_vec3_i16_t z16 = { 0, 0, 0 };
    imuq_vec3_i32_t o = imuq_align_vec3_i16(IMUQ_ALIGN_NY_NZ_PX, z16);
    TEST_ASSERT_EQUAL_INT(0, o.x);
    TEST_ASSERT_EQUAL_INT(0, o.y);
    TEST_ASSERT_EQUAL_INT(0, o.z);
}
static void test_bad_align_int_huge(void)
{
    imuq_vec3_i16_t m16 = { INT16_MIN, INT16_MIN, INT16_MAX };
    imuq_vec3_i32_t m32 = { INT32_MIN, INT32_MAX, INT32_MIN };
    imuq_vec3_i32_t o = imuq_align_vec3_i16(IMUQ_ALIGN_NX_NY_PZ, m16);
    TEST_ASSERT_EQUAL_INT(32768, o.x); /* exact */
    TEST_ASSERT_EQUAL_INT(32768, o.y);
    TEST_ASSERT_EQUAL_INT(32767, o.z);
    o = imuq_align_vec3_i32(IMUQ_ALIGN_NX_NY_PZ, m32);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, o.x); /* -INT32_MIN saturates */
    TEST_ASSERT_EQUAL_INT(-INT32_MAX, o.y);
    TEST_ASSERT_EQUAL_INT(INT32_MIN, o.z);
}
static void test_bad_align_int_null(void)
{
    imuq_vec3_i16_t in[1] = { { 1, 2, 3 } };
    imuq_vec3_i32_t out[1] = { { 7, 7, 7 } };
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_align_imu_i16(IMUQ_ALIGN_PX_PY_PZ, NULL, out, 1u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_align_imu_i16(IMUQ_ALIGN_PX_PY_PZ, in, NULL, 1u));
    TEST_ASSERT_EQUAL_INT(7, out[0].x);
}

/* ---- align_rotate: rotate_imu_f32, rotate_imu_q30 ------------------------------------------ */
static void test_bad_align_rotate_nan(void)
{
    imuq_vec3_f32_t v[2] = { { 1.0f, 2.0f, 3.0f }, { 4.0f, 5.0f, 6.0f } };
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_align_rotate_imu_f32(q4(NAN, 0.0f, 0.0f, 0.0f), v, 2u));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, v[0].x); /* unchanged */
    TEST_ASSERT_FLOAT_WITHIN(0.0, 6.0, v[1].z);
}
static void test_bad_align_rotate_inf(void)
{
    imuq_vec3_f32_t v[1] = { { 1.0f, 2.0f, 3.0f } };
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_align_rotate_imu_f32(q4(1.0f, INFINITY, 0.0f, 0.0f), v, 1u));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 2.0, v[0].y);
}
static void test_bad_align_rotate_zero(void)
{
    imuq_vec3_f32_t v[1] = { { 1.0f, 2.0f, 3.0f } };
    imuq_quat_q30_t z = { 0, 0, 0, 0 };
    imuq_vec3_q16_t a = k_acc_q;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_align_rotate_imu_f32(q4(0.0f, 0.0f, 0.0f, 0.0f), v, 1u));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 3.0, v[0].z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_rotate_imu_q30(z, NULL, &a, NULL));
    TEST_ASSERT_EQUAL_INT(k_acc_q.z, a.z); /* zero q returns v */
}
static void test_bad_align_rotate_huge(void)
{
    /* q = 1e30 (cos 45, 0, 0, sin 45): normalised first, a 90 degree turn about z */
    imuq_vec3_f32_t v[1] = { { 1.0f, 0.0f, 0.0f } };
    imuq_quat_q30_t qq = { INT32_MAX, 0, 0, INT32_MAX };
    imuq_vec3_q16_t a = { INT32_MAX, 0, 0 };
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_rotate_imu_f32(q4(7.0710678e29f, 0.0f, 0.0f, 7.0710678e29f), v, 1u));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, v[0].y);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, v[0].x);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_rotate_imu_q30(qq, NULL, &a, NULL));
    TEST_ASSERT_TRUE(a.y > INT32_MAX - 64); /* saturating, not wrapping */
}
static void test_bad_align_rotate_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_align_rotate_imu_f32(q4(1.0f, 0.0f, 0.0f, 0.0f), NULL, 1u));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_rotate_imu_q30(imuq_quat_identity_q30(), NULL, NULL, NULL));
}

/* ---- calib_apply: apply_f32, apply_vec3_f32 ------------------------------------------------- */
static void test_bad_calib_apply_nan(void)
{
    imuq_calib_f32_t m = model1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_apply_vec3_f32(&m, v3(1.0f, NAN, 0.0f), &o));
    assert_zero_v(o);
}
static void test_bad_calib_apply_inf(void)
{
    imuq_calib_f32_t m = model1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_apply_vec3_f32(&m, v3(-INFINITY, 0.0f, 0.0f), &o));
    assert_zero_v(o);
}
static void test_bad_calib_apply_zero(void)
{
    imuq_calib_f32_t m = model1();
    imuq_vec3_i32_t u = { 0, 0, 0 };
    imuq_vec3_f32_t o = junk_v();
    uint8_t sat = 9u;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_f32(&m, u, &o, &sat));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, -0.005, o.x); /* the offset */
    TEST_ASSERT_EQUAL_UINT(0u, sat);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_vec3_f32(&m, k_zero, &o));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, -0.005, o.x);
}
static void test_bad_calib_apply_huge(void)
{
    imuq_calib_f32_t m = model1();
    imuq_vec3_i32_t u = { INT32_MAX, INT32_MIN, 0 };
    imuq_vec3_f32_t o = junk_v();
    uint8_t sat = 0u;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_calib_apply_f32(&m, u, &o, &sat));
    TEST_ASSERT_EQUAL_UINT(IMUQ_CALIB_SAT_X | IMUQ_CALIB_SAT_Y, sat);
    TEST_ASSERT_TRUE(v_fin(o));
    TEST_ASSERT_FLOAT_WITHIN(1.0, 2147483.6, o.x);
}
static void test_bad_calib_apply_null(void)
{
    imuq_calib_f32_t m = model1();
    imuq_vec3_i32_t u = { 1, 2, 3 };
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_f32(NULL, u, &o, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_f32(&m, u, NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_vec3_f32(NULL, k_acc, &o));
    TEST_ASSERT_FLOAT_WITHIN(0.0, JUNK, o.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_init_f32(NULL, 1.0f, 0));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_check_f32(NULL));
}

/* ---- calib_fixed: apply_q25, apply_q16 ----------------------------------------------------- */
static void test_bad_calib_fixed_zero(void)
{
    imuq_calib_f32_t m = model1();
    imuq_calib_q30_t q;
    imuq_vec3_i32_t u = { 0, 0, 0 };
    imuq_vec3_q16_t o;
    m.offset_counts.x = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_q16(&q, u, &o, NULL));
    TEST_ASSERT_EQUAL_INT(0, o.x);
    TEST_ASSERT_EQUAL_INT(0, o.z);
}
static void test_bad_calib_fixed_huge(void)
{
    imuq_calib_f32_t m = model1();
    imuq_calib_q30_t q;
    imuq_vec3_i32_t u = { INT32_MAX, INT32_MIN, 1 };
    imuq_vec3_q16_t o;
    imuq_vec3_q25_t g;
    uint8_t sat = 0u;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_calib_apply_q16(&q, u, &o, &sat));
    TEST_ASSERT_EQUAL_UINT(3u, sat);
    /* counts clamped to 2^20: 0.001 * (2^20 - 5) and -0.001 * 2^20 in Q15.16 */
    TEST_ASSERT_FLOAT_WITHIN(2.0, (double)0.001f * (1048576.0 - 5.0) * 65536.0, o.x);
    TEST_ASSERT_FLOAT_WITHIN(2.0, -(double)0.001f * 1048576.0 * 65536.0, o.y);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_calib_apply_q25(&q, u, &g, NULL));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, g.x); /* 1048 rad/s: beyond Q6.25, saturated */
    TEST_ASSERT_EQUAL_INT(INT32_MIN, g.y);
}
static void test_bad_calib_fixed_null(void)
{
    imuq_calib_q30_t q;
    imuq_calib_f32_t m = model1();
    imuq_vec3_i32_t u = { 1, 2, 3 };
    imuq_vec3_q16_t o = { 7, 7, 7 };
    imuq_vec3_q25_t g = { 7, 7, 7 };
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_q16(NULL, u, &o, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_q16(&q, u, NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_q25(NULL, u, &g, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_apply_q25(&q, u, NULL, NULL));
    TEST_ASSERT_EQUAL_INT(7, o.x);
    TEST_ASSERT_EQUAL_INT(7, g.x);
}

/* ---- mag_apply: mag_model_apply_f32, magcal_apply_f32 -------------------------------------- */
static void test_bad_mag_apply_nan(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_mag_model_apply_f32(&m, v3(NAN, 0.0f, 0.0f), &o));
    assert_zero_v(o);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_magcal_apply_f32(&cal, v3(0.0f, NAN, 0.0f), &o));
    assert_zero_v(o);
}
static void test_bad_mag_apply_inf(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_mag_model_apply_f32(&m, v3(0.0f, 0.0f, -INFINITY), &o));
    assert_zero_v(o);
}
static void test_bad_mag_apply_zero(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_f32(&m, k_zero, &o));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, -18.0, o.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 35.0, o.y);
}
static void test_bad_mag_apply_huge(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_f32(&m, v3(HUGE_F, -HUGE_F, 0.0f), &o));
    TEST_ASSERT_TRUE(v_fin(o));
    TEST_ASSERT_FLOAT_WITHIN(1e24, 0.9e30, o.x);
}
static void test_bad_mag_apply_null(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_mag_model_apply_f32(NULL, k_mag, &o));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_mag_model_apply_f32(&m, k_mag, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_apply_f32(NULL, k_mag, &o));
    TEST_ASSERT_FLOAT_WITHIN(0.0, JUNK, o.x);
    imuq_mag_model_identity_f32(NULL); /* no crash */
}

/* ---- mag_fixed: mag_model_apply_q30 -------------------------------------------------------- */
static void test_bad_mag_fixed_zero(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_mag_model_q30_t q;
    imuq_vec3_q16_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_q30(&q, k_zero_q, &o));
    TEST_ASSERT_FLOAT_WITHIN(2.0, -18.0 * 65536.0, o.x);
    TEST_ASSERT_FLOAT_WITHIN(2.0, 35.0 * 65536.0, o.y);
}
static void test_bad_mag_fixed_huge(void)
{
    imuq_mag_model_f32_t m = mag1();
    imuq_mag_model_q30_t q;
    imuq_vec3_q16_t u = v16(INT32_MIN, INT32_MAX, INT32_MIN);
    imuq_vec3_q16_t o;
    m.soft_inv[0] = 1.9f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_q30(&q, u, &o));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, o.x); /* saturated, not wrapped */
    TEST_ASSERT_EQUAL_INT(INT32_MAX, o.y);
}
static void test_bad_mag_fixed_null(void)
{
    imuq_mag_model_q30_t q;
    imuq_vec3_q16_t o = v16(7, 7, 7);
    imuq_mag_model_f32_t m = mag1();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_mag_model_apply_q30(NULL, k_mag_q, &o));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_mag_model_apply_q30(&q, k_mag_q, NULL));
    TEST_ASSERT_EQUAL_INT(7, o.x);
}

/* ---- calib_conv: init_f32, check_f32, calib_to_q30, mag_model_to_q30 ------------------------ */
static void test_bad_calib_conv_nan(void)
{
    imuq_calib_f32_t m = model1();
    imuq_calib_q30_t q;
    imuq_mag_model_f32_t mm = mag1();
    imuq_mag_model_q30_t mq;
    m.misalign[4] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_check_f32(&m));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(0, q.gain_q30[0]);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_init_f32(&m, NAN, 0));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, m.scale.x);
    mm.soft_inv[2] = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_mag_model_to_q30(&mm, &mq));
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, mq.soft_inv_q30[0]); /* identity */
}
static void test_bad_calib_conv_inf(void)
{
    imuq_calib_f32_t m = model1();
    imuq_calib_q30_t q;
    imuq_mag_model_f32_t mm = mag1();
    imuq_mag_model_q30_t mq;
    m.offset_counts.y = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_to_q30(&m, &q));
    mm.hard_iron.z = -INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_mag_model_to_q30(&mm, &mq));
    TEST_ASSERT_EQUAL_INT(0, mq.hard_iron_q16.x);
}
static void test_bad_calib_conv_zero(void)
{
    imuq_calib_f32_t m = model1();
    imuq_calib_q30_t q;
    m.scale.y = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_check_f32(&m));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_to_q30(&m, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_init_f32(&m, 0.0f, 0));
}
static void test_bad_calib_conv_huge(void)
{
    imuq_calib_f32_t m = model1();
    imuq_calib_q30_t q;
    imuq_mag_model_f32_t mm = mag1();
    imuq_mag_model_q30_t mq;
    m.offset_counts.x = 1e7f; /* beyond IMUQ_CALIB_COUNTS_MAX */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_to_q30(&m, &q));
    m = model1();
    m.scale.z = HUGE_F;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_to_q30(&m, &q));
    mm.soft_inv[0] = 2.0f; /* outside [-2, 2) */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_mag_model_to_q30(&mm, &mq));
    mm = mag1();
    mm.hard_iron.x = 40000.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_mag_model_to_q30(&mm, &mq));
}
static void test_bad_calib_conv_null(void)
{
    imuq_calib_f32_t m = model1();
    imuq_mag_model_f32_t mm = mag1();
    imuq_calib_q30_t q;
    imuq_mag_model_q30_t mq;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_to_q30(NULL, &q));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_to_q30(&m, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_mag_model_to_q30(NULL, &mq));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_mag_model_to_q30(&mm, NULL));
}

/* ---- acc_fit: calib_acc_fit_f32 ------------------------------------------------------------ */
static void six(imuq_vec3_f32_t *m)
{
    unsigned k;
    for (k = 0u; k < 6u; k++) {
        float s = (k % 2u == 0u) ? 9.8f : -9.8f;
        m[k] = v3((k / 2u == 0u) ? s : 0.1f, (k / 2u == 1u) ? s : 0.0f, (k / 2u == 2u) ? s : 0.0f);
    }
}
static void test_bad_acc_fit_nan(void)
{
    imuq_vec3_f32_t m[6];
    imuq_calib_f32_t out;
    six(m);
    m[3].y = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_acc_fit_f32(m, 6u, 9.80665f, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.scale.y);
    six(m);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_acc_fit_f32(m, 6u, NAN, &out));
}
static void test_bad_acc_fit_inf(void)
{
    imuq_vec3_f32_t m[6];
    imuq_calib_f32_t out;
    six(m);
    m[0].z = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_acc_fit_f32(m, 6u, 9.80665f, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.offset_counts.z);
    six(m);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_acc_fit_f32(m, 6u, INFINITY, &out));
}
static void test_bad_acc_fit_zero(void)
{
    imuq_vec3_f32_t m[6];
    imuq_calib_f32_t out;
    unsigned k;
    for (k = 0u; k < 6u; k++) {
        m[k] = k_zero;
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_calib_acc_fit_f32(m, 6u, 9.80665f, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.scale.x);
    six(m);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_acc_fit_f32(m, 6u, 0.0f, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_acc_fit_f32(m, 0u, 9.80665f, &out));
}
static void test_bad_acc_fit_huge(void)
{
    imuq_vec3_f32_t m[6];
    imuq_calib_f32_t out;
    unsigned k;
    six(m);
    for (k = 0u; k < 6u; k++) {
        m[k] = imuq_vec3_scale_f32(m[k], 1e37f); /* squares overflow */
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_calib_acc_fit_f32(m, 6u, 9.80665f, &out));
    TEST_ASSERT_TRUE(v_fin(out.scale));
}
static void test_bad_acc_fit_null(void)
{
    imuq_vec3_f32_t m[6];
    imuq_calib_f32_t out;
    six(m);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_acc_fit_f32(NULL, 6u, 9.80665f, &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_acc_fit_f32(m, 6u, 9.80665f, NULL));
}

/* ---- gyro_offset: calib_gyro_offset_f32 ---------------------------------------------------- */
static void test_bad_gyro_offset_nan(void)
{
    imuq_vec3_f32_t w[2] = { { 0.01f, 0.0f, 0.0f }, { NAN, 0.0f, 0.0f } };
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_gyro_offset_f32(w, 2u, &o));
    assert_zero_v(o);
}
static void test_bad_gyro_offset_inf(void)
{
    imuq_vec3_f32_t w[1] = { { 0.01f, INFINITY, 0.0f } };
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_calib_gyro_offset_f32(w, 1u, &o));
    assert_zero_v(o);
}
static void test_bad_gyro_offset_zero(void)
{
    imuq_vec3_f32_t w[1] = { { 0.0f, 0.0f, 0.0f } };
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_gyro_offset_f32(w, 1u, &o));
    assert_zero_v(o);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_gyro_offset_f32(w, 0u, &o));
}
static void test_bad_gyro_offset_huge(void)
{
    imuq_vec3_f32_t w[2] = { { FLT_MAX, -FLT_MAX, 1.0f }, { FLT_MAX, -FLT_MAX, 1.0f } };
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_gyro_offset_f32(w, 2u, &o));
    TEST_ASSERT_TRUE(v_fin(o)); /* scaled before the sum: no overflow */
    TEST_ASSERT_FLOAT_WITHIN(1e32, FLT_MAX, o.x);
}
static void test_bad_gyro_offset_null(void)
{
    imuq_vec3_f32_t w[1] = { { 0.0f, 0.0f, 0.0f } };
    imuq_vec3_f32_t o = junk_v();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_gyro_offset_f32(NULL, 1u, &o));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_calib_gyro_offset_f32(w, 1u, NULL));
}

/* ---- magcal_add: magcal_add_f32 ------------------------------------------------------------ */
static void test_bad_magcal_add_nan(void)
{
    imuq_magcal_info_t info;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_magcal_add_f32(&cal, v3(NAN, 0.0f, 1.0f)));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(1u, info.rejected);
    TEST_ASSERT_EQUAL_UINT(0u, info.samples);
}
static void test_bad_magcal_add_inf(void)
{
    imuq_magcal_info_t info;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_magcal_add_f32(&cal, v3(0.0f, -INFINITY, 1.0f)));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(1u, info.rejected);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, info.coverage_pct);
}
static void test_bad_magcal_add_zero(void)
{
    imuq_magcal_info_t info;
    unsigned k;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    for (k = 0u; k < 200u; k++) { /* at the centre: accepted, not binned, never a solution */
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_add_f32(&cal, k_zero));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_step_f32(&cal));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(200u, info.samples);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, info.coverage_pct);
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_COLLECTING, info.state);
}
static void test_bad_magcal_add_huge(void)
{
    imuq_magcal_info_t info;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_magcal_add_f32(&cal, v3(HUGE_F, 0.0f, 0.0f)));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_magcal_add_f32(&cal, v3(0.0f, 801.0f, 0.0f))); /* > 8 field_max */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_add_f32(&cal, v3(0.0f, 799.0f, 0.0f)));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(2u, info.rejected);
    TEST_ASSERT_EQUAL_UINT(1u, info.samples);
}
static void test_bad_magcal_add_null(void)
{
    imuq_magcal_f32_t fresh;
    imuq_mag_model_f32_t m;
    imuq_magcal_info_t info;
    memset(&fresh, 0, sizeof fresh);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_add_f32(NULL, k_mag));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_step_f32(NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_get_model_f32(NULL, &m));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, m.soft_inv[0]);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_get_info_f32(NULL, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_reset_f32(NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_set_model_f32(NULL, &m, 4u, 1.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_magcal_add_f32(&fresh, k_mag));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_magcal_get_info_f32(&fresh, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_magcal_get_model_f32(&fresh, &m));
}

/* ---- magcal_init: init_f32, set_model_f32 -------------------------------------------------- */
static void test_bad_magcal_init_nan(void)
{
    imuq_magcal_config_f32_t c = imuq_magcal_default_config_f32;
    imuq_mag_model_f32_t m = mag1();
    c.margin = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_magcal_add_f32(&cal, k_mag));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    m.hard_iron.y = NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_magcal_set_model_f32(&cal, &m, 10u, 1.0f));
}
static void test_bad_magcal_init_inf(void)
{
    imuq_magcal_config_f32_t c = imuq_magcal_default_config_f32;
    imuq_mag_model_f32_t m = mag1();
    imuq_magcal_info_t info;
    c.field_max_ut = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_magcal_set_model_f32(&cal, &m, 10u, INFINITY));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_COLLECTING, info.state);
}
static void test_bad_magcal_init_zero(void)
{
    imuq_magcal_config_f32_t c;
    imuq_mag_model_f32_t m = mag1();
    memset(&c, 0, sizeof c);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    m.field = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_magcal_set_model_f32(&cal, &m, 10u, 1.0f));
    m = mag1();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_magcal_set_model_f32(&cal, &m, 0u, 1.0f));
}
static void test_bad_magcal_init_huge(void)
{
    imuq_magcal_config_f32_t c = imuq_magcal_default_config_f32;
    imuq_mag_model_f32_t m = mag1();
    c.cond_max = HUGE_F;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    c = imuq_magcal_default_config_f32;
    c.min_bins = 0xFFFFu;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    m.field = HUGE_F;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_magcal_set_model_f32(&cal, &m, 10u, 1.0f));
    m = mag1();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_magcal_set_model_f32(&cal, &m, 10u, 60.0f));
}
static void test_bad_magcal_init_null(void)
{
    imuq_mag_model_f32_t m = mag1();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_init_f32(NULL, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_init_f32(&cal, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_magcal_set_model_f32(&cal, NULL, 10u, 1.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_set_model_f32(&cal, &m, 10u, 1.0f));
}

int main(void)
{
    imuq_test_begin("test_bad_sensor");
    RUN_TEST(test_bad_align_f32_nan);
    RUN_TEST(test_bad_align_f32_inf);
    RUN_TEST(test_bad_align_f32_zero);
    RUN_TEST(test_bad_align_f32_huge);
    RUN_TEST(test_bad_align_f32_null);
    RUN_TEST(test_bad_align_int_zero);
    RUN_TEST(test_bad_align_int_huge);
    RUN_TEST(test_bad_align_int_null);
    RUN_TEST(test_bad_align_rotate_nan);
    RUN_TEST(test_bad_align_rotate_inf);
    RUN_TEST(test_bad_align_rotate_zero);
    RUN_TEST(test_bad_align_rotate_huge);
    RUN_TEST(test_bad_align_rotate_null);
    RUN_TEST(test_bad_calib_apply_nan);
    RUN_TEST(test_bad_calib_apply_inf);
    RUN_TEST(test_bad_calib_apply_zero);
    RUN_TEST(test_bad_calib_apply_huge);
    RUN_TEST(test_bad_calib_apply_null);
    RUN_TEST(test_bad_calib_fixed_zero);
    RUN_TEST(test_bad_calib_fixed_huge);
    RUN_TEST(test_bad_calib_fixed_null);
    RUN_TEST(test_bad_mag_apply_nan);
    RUN_TEST(test_bad_mag_apply_inf);
    RUN_TEST(test_bad_mag_apply_zero);
    RUN_TEST(test_bad_mag_apply_huge);
    RUN_TEST(test_bad_mag_apply_null);
    RUN_TEST(test_bad_mag_fixed_zero);
    RUN_TEST(test_bad_mag_fixed_huge);
    RUN_TEST(test_bad_mag_fixed_null);
    RUN_TEST(test_bad_calib_conv_nan);
    RUN_TEST(test_bad_calib_conv_inf);
    RUN_TEST(test_bad_calib_conv_zero);
    RUN_TEST(test_bad_calib_conv_huge);
    RUN_TEST(test_bad_calib_conv_null);
    RUN_TEST(test_bad_acc_fit_nan);
    RUN_TEST(test_bad_acc_fit_inf);
    RUN_TEST(test_bad_acc_fit_zero);
    RUN_TEST(test_bad_acc_fit_huge);
    RUN_TEST(test_bad_acc_fit_null);
    RUN_TEST(test_bad_gyro_offset_nan);
    RUN_TEST(test_bad_gyro_offset_inf);
    RUN_TEST(test_bad_gyro_offset_zero);
    RUN_TEST(test_bad_gyro_offset_huge);
    RUN_TEST(test_bad_gyro_offset_null);
    RUN_TEST(test_bad_magcal_add_nan);
    RUN_TEST(test_bad_magcal_add_inf);
    RUN_TEST(test_bad_magcal_add_zero);
    RUN_TEST(test_bad_magcal_add_huge);
    RUN_TEST(test_bad_magcal_add_null);
    RUN_TEST(test_bad_magcal_init_nan);
    RUN_TEST(test_bad_magcal_init_inf);
    RUN_TEST(test_bad_magcal_init_zero);
    RUN_TEST(test_bad_magcal_init_huge);
    RUN_TEST(test_bad_magcal_init_null);
    return imuq_test_end();
}
