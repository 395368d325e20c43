/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"): one test per cell.
 * Test names: test_bad_<row key>_<column> (columns nan, inf, zero, denormal, huge, nonunit,
 * alias, null, dt); test/scripts/check_bad_matrix.sh checks that every cell has its test.
 * This suite: madgwick_f32.h (rows madgwick_*) and madgwick_q30.h (rows madgwick_q30_*), in
 * the order of the tables. A rejected sample must leave the state struct byte-identical
 * except the rejection counter and the flags (checked with memcmp of the whole struct). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/fixed_conv.h"
#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

/* ---- float helpers ----------------------------------------------------------------------- */
/* A filter with default config after a few MARG updates (initialised, moving). */
static void ready_f(imuq_madgwick_f32_t *f)
{
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(f, &imuq_madgwick_default_config_f32));
    for (i = 0; i < 20; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(f, k_gyr, k_acc, k_mag, DT));
    }
    TEST_ASSERT_TRUE((imuq_madgwick_get_flags_f32(f) & IMUQ_MADGWICK_FLAG_INITIALISED) != 0u);
}

/* st == want, and *after equals *before except counter + 1 and the REJECTED flag. */
static void assert_rejected_f(const imuq_madgwick_f32_t *before, const imuq_madgwick_f32_t *after,
                              imuq_status_t want, imuq_status_t st)
{
    imuq_madgwick_f32_t e;
    TEST_ASSERT_EQUAL_INT(want, st);
    memcpy(&e, before, sizeof e);
    e.rejected = before->rejected + 1u;
    e.flags = (before->flags & IMUQ_MADGWICK_FLAG_INITIALISED) | IMUQ_MADGWICK_FLAG_REJECTED;
    TEST_ASSERT_EQUAL_MEMORY(&e, after, sizeof e);
    TEST_ASSERT_EQUAL_UINT(before->rejected + 1u, imuq_madgwick_get_rejected_f32(after));
    TEST_ASSERT_TRUE((imuq_madgwick_get_flags_f32(after) & IMUQ_MADGWICK_FLAG_REJECTED) != 0u);
    assert_unit_f(imuq_madgwick_get_quat_f32(after));
}

/* Both updates with (g, a, m, dt) on a ready filter must reject with want. */
static void expect_reject_f(imuq_vec3_f32_t g, imuq_vec3_f32_t a, imuq_vec3_f32_t m, float dt,
                            imuq_status_t want, bool imu_too)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_f32_t before;
    ready_f(&f);
    memcpy(&before, &f, sizeof f);
    assert_rejected_f(&before, &f, want, imuq_madgwick_update_marg_f32(&f, g, a, m, dt));
    if (imu_too) {
        memcpy(&before, &f, sizeof f);
        assert_rejected_f(&before, &f, want, imuq_madgwick_update_imu_f32(&f, g, a, dt));
    }
}

/* ---- madgwick_f32.h: init ------------------------------------------------------------------ */
static void expect_config_f(imuq_madgwick_config_f32_t c)
{
    imuq_madgwick_f32_t f;
    memset(&f, 0x5A, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_madgwick_init_f32(&f, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_update_imu_f32(&f, k_gyr, k_acc, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_reset_f32(&f));
}

static void test_bad_madgwick_init_nan(void)
{
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    c.beta = NAN;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.zeta = NAN;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.dt_max_s = NAN;
    expect_config_f(c);
}

static void test_bad_madgwick_init_inf(void)
{
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    c.beta = INFINITY;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.zeta = -INFINITY;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.dt_max_s = INFINITY;
    expect_config_f(c);
}

static void test_bad_madgwick_init_zero(void)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    imuq_quat_f32_t q;
    int i;
    /* beta = 0: valid, gyro only: a tilted acc never corrects the identity start */
    c.beta = 0.0f;
    c.zeta = 0.0f;
    c.start = IMUQ_MADGWICK_START_IDENTITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    for (i = 0; i < 50; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                              imuq_madgwick_update_imu_f32(&f, k_zero, v3(5.0f, 0.0f, 5.0f), DT));
    }
    q = imuq_madgwick_get_quat_f32(&f);
    TEST_ASSERT_QUAT_WITHIN(1e-6, imuq_quat_identity_f32(), q);
    /* dt_max = 0: invalid */
    c = imuq_madgwick_default_config_f32;
    c.dt_max_s = 0.0f;
    expect_config_f(c);
}

static void test_bad_madgwick_init_denormal(void)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    c.beta = DENORM;
    c.zeta = DENORM;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, k_mag, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, k_mag, DT));
    assert_unit_f(imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_TRUE(v_fin(imuq_madgwick_get_bias_f32(&f)));
}

static void test_bad_madgwick_init_huge(void)
{
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    c.beta = 1.0e7f;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.zeta = FLT_MAX;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.dt_max_s = 10.5f;
    expect_config_f(c);
    c = imuq_madgwick_default_config_f32;
    c.beta = -1.0f;
    expect_config_f(c);
}

static void test_bad_madgwick_init_null(void)
{
    imuq_madgwick_f32_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_init_f32(NULL, &imuq_madgwick_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_init_f32(&f, NULL));
}

/* ---- reset ---------------------------------------------------------------------------------- */
static void test_bad_madgwick_reset_null(void)
{
    imuq_madgwick_f32_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_reset_f32(NULL));
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_reset_f32(&f));
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_reset_f32(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_f32(&f));
}

/* ---- update_imu, update_marg ------------------------------------------------------------------ */
static void test_bad_madgwick_update_nan(void)
{
    expect_reject_f(v3(NAN, 0.0f, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, v3(0.0f, NAN, 9.8f), k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, k_acc, v3(1.0f, 2.0f, NAN), DT, IMUQ_ERR_NOT_FINITE, false);
    expect_reject_f(k_gyr, k_acc, k_mag, NAN, IMUQ_ERR_NOT_FINITE, true);
    /* NaN takes precedence over a RANGE condition in the same sample */
    expect_reject_f(v3(NAN, 0.0f, 0.0f), v3(FLT_MAX, 0.0f, 0.0f), k_mag, DT,
                    IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, v3(1e20f, 0.0f, 0.0f), v3(NAN, 0.0f, 0.0f), DT, IMUQ_ERR_NOT_FINITE,
                    false);
}

static void test_bad_madgwick_update_inf(void)
{
    expect_reject_f(v3(0.0f, INFINITY, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, v3(-INFINITY, 0.0f, 9.8f), k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, k_acc, v3(INFINITY, 0.0f, 0.0f), DT, IMUQ_ERR_NOT_FINITE, false);
    expect_reject_f(k_gyr, k_acc, k_mag, INFINITY, IMUQ_ERR_NOT_FINITE, true);
    /* non-finite input takes precedence over a bad dt */
    expect_reject_f(v3(INFINITY, 0.0f, 0.0f), k_acc, k_mag, 100.0f, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, k_acc, v3(0.0f, NAN, 0.0f), 0.0f, IMUQ_ERR_NOT_FINITE, false);
}

static void test_bad_madgwick_update_zero(void)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_f32_t before;
    imuq_quat_f32_t q0;
    imuq_quat_f32_t q1;
    /* acc = 0: gyro only, for both updates */
    ready_f(&f);
    q0 = imuq_madgwick_get_quat_f32(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(1.0f, 0.0f, 0.0f), k_zero, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    q1 = imuq_madgwick_get_quat_f32(&f);
    TEST_ASSERT_DOUBLE_WITHIN(1e-4, 0.01, 2.0 * acos(fabs((double)imuq_quat_dot_f32(q0, q1))));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_marg_f32(&f, k_gyr, k_zero, k_mag, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    assert_unit_f(imuq_madgwick_get_quat_f32(&f));
    /* mag = 0, and mag parallel to acc: IMU update */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, k_zero, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(
                                       &f, k_gyr, k_acc, imuq_vec3_scale_f32(k_acc, -3.0f), DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    assert_unit_f(imuq_madgwick_get_quat_f32(&f));
    /* gyro = 0: a normal update */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_zero, k_acc, k_mag, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
    /* dt = 0 (and -0): rejected */
    memcpy(&before, &f, sizeof f);
    assert_rejected_f(&before, &f, IMUQ_ERR_RANGE,
                      imuq_madgwick_update_imu_f32(&f, k_gyr, k_acc, 0.0f));
    memcpy(&before, &f, sizeof f);
    assert_rejected_f(&before, &f, IMUQ_ERR_RANGE,
                      imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, k_mag, -0.0f));
    /* before start-up, acc = 0 integrates nothing */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &imuq_madgwick_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, k_gyr, k_zero, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_f32(&f));
}

static void test_bad_madgwick_update_denormal(void)
{
    imuq_madgwick_f32_t f;
    const imuq_vec3_f32_t dn = {DENORM, -DENORM, DENORM};
    ready_f(&f);
    /* subnormal acc / mag: treated as zero */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, k_gyr, dn, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_gyr, dn, k_mag, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, dn, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                          imuq_madgwick_get_flags_f32(&f));
    /* subnormal gyro and dt: normal updates */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, dn, k_acc, k_mag, DT));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, k_gyr, k_acc, DENORM));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, k_mag, DENORM));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_f32(&f));
    assert_unit_f(imuq_madgwick_get_quat_f32(&f));
}

static void test_bad_madgwick_update_huge(void)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_f32_t g;
    /* dt above dt_max, up to FLT_MAX */
    expect_reject_f(k_gyr, k_acc, k_mag, 0.51f, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, k_acc, k_mag, FLT_MAX, IMUQ_ERR_RANGE, true);
    /* |acc|^2 or |mag|^2 >= 1e30, gyro whose step overflows */
    expect_reject_f(k_gyr, v3(0.0f, 0.0f, 2.0e15f), k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, v3(FLT_MAX, -FLT_MAX, FLT_MAX), k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, k_acc, v3(-FLT_MAX, 0.0f, 0.0f), DT, IMUQ_ERR_RANGE, false);
    expect_reject_f(v3(HUGE_F, 0.0f, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(v3(FLT_MAX, FLT_MAX, -FLT_MAX), k_acc, k_mag, DT, IMUQ_ERR_RANGE, true);
    /* large but representable acc / mag: direction only, same estimate as unit scale */
    ready_f(&f);
    memcpy(&g, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(
                                       &f, k_gyr, imuq_vec3_scale_f32(k_acc, 1e13f),
                                       imuq_vec3_scale_f32(k_mag, 1e13f), DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&g, k_gyr, k_acc, k_mag, DT));
    TEST_ASSERT_QUAT_WITHIN(1e-5, imuq_madgwick_get_quat_f32(&g), imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(
                                       &f, k_gyr, imuq_vec3_scale_f32(k_acc, 1e13f), DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&g, k_gyr, k_acc, DT));
    TEST_ASSERT_QUAT_WITHIN(1e-5, imuq_madgwick_get_quat_f32(&g), imuq_madgwick_get_quat_f32(&f));
    assert_unit_f(imuq_madgwick_get_quat_f32(&f));
}

static void test_bad_madgwick_update_null(void)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_f32_t before;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_imu_f32(NULL, k_gyr, k_acc, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_marg_f32(NULL, k_gyr, k_acc, k_mag, DT));
    /* before init: NOT_INIT, nothing written */
    memset(&f, 0, sizeof f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_update_imu_f32(&f, k_gyr, k_acc, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_update_marg_f32(&f, k_gyr, k_acc, k_mag, DT));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

/* ---- set_quaternion ----------------------------------------------------------------------------- */
static void expect_setq_f(imuq_quat_f32_t q, imuq_status_t want)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_f32_t before;
    ready_f(&f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(want, imuq_madgwick_set_quat_f32(&f, q));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

/* set q (any scale) and read back its normalised value */
static void expect_setq_ok_f(imuq_quat_f32_t q, imuq_quat_f32_t expected)
{
    imuq_madgwick_f32_t f;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, q));
    TEST_ASSERT_QUAT_WITHIN(1e-6, expected, imuq_madgwick_get_quat_f32(&f));
    assert_unit_f(imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_TRUE((imuq_madgwick_get_flags_f32(&f) & IMUQ_MADGWICK_FLAG_INITIALISED) != 0u);
}

static void test_bad_madgwick_set_quaternion_nan(void)
{
    expect_setq_f(q4(NAN, 0.0f, 0.0f, 0.0f), IMUQ_ERR_NOT_FINITE);
    expect_setq_f(q4(1.0f, 0.0f, 0.0f, NAN), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_madgwick_set_quaternion_inf(void)
{
    expect_setq_f(q4(INFINITY, 0.0f, 0.0f, 0.0f), IMUQ_ERR_NOT_FINITE);
    expect_setq_f(q4(1.0f, -INFINITY, 0.0f, 0.0f), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_madgwick_set_quaternion_zero(void)
{
    expect_setq_f(q4(0.0f, 0.0f, 0.0f, 0.0f), IMUQ_ERR_DEGENERATE);
    expect_setq_f(q4(-0.0f, 0.0f, -0.0f, 0.0f), IMUQ_ERR_DEGENERATE);
}

static void test_bad_madgwick_set_quaternion_denormal(void)
{
    expect_setq_ok_f(q4(0.0f, DENORM, 0.0f, 0.0f), q4(0.0f, 1.0f, 0.0f, 0.0f));
}

static void test_bad_madgwick_set_quaternion_huge(void)
{
    expect_setq_ok_f(q4(FLT_MAX, 0.0f, 0.0f, FLT_MAX),
                     q4(0.70710678f, 0.0f, 0.0f, 0.70710678f));
    expect_setq_ok_f(q4(HUGE_F, 0.0f, 0.0f, 0.0f), q4(1.0f, 0.0f, 0.0f, 0.0f));
}

static void test_bad_madgwick_set_quaternion_nonunit(void)
{
    expect_setq_ok_f(q4(2.0f, 0.0f, 2.0f, 0.0f), q4(0.70710678f, 0.0f, 0.70710678f, 0.0f));
    expect_setq_ok_f(q4(0.001f, 0.0f, 0.0f, 0.0f), q4(1.0f, 0.0f, 0.0f, 0.0f));
}

static void test_bad_madgwick_set_quaternion_null(void)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_f32_t before;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_set_quat_f32(NULL, imuq_quat_identity_f32()));
    memset(&f, 0, sizeof f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_set_quat_f32(&f, imuq_quat_identity_f32()));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

/* ---- getters -------------------------------------------------------------------------------- */
static void test_bad_madgwick_getters_null(void)
{
    imuq_madgwick_f32_t f;
    const imuq_vec3_f32_t up = imuq_madgwick_get_gravity_f32(NULL);
    const imuq_vec3_f32_t b = imuq_madgwick_get_bias_f32(NULL);
    TEST_ASSERT_QUAT_WITHIN(0.0, imuq_quat_identity_f32(), imuq_madgwick_get_quat_f32(NULL));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, up.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, up.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, up.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(b.x) + fabsf(b.y) + fabsf(b.z));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_f32(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_f32(NULL));
    /* before init, through the public API: a zeroed (never initialised) struct, and junk
     * memory after an init that failed its config check: identity, up, zero bias */
    memset(&f, 0, sizeof f);
    TEST_ASSERT_QUAT_WITHIN(0.0, imuq_quat_identity_f32(), imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, imuq_madgwick_get_gravity_f32(&f).z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_madgwick_get_bias_f32(&f).x);
    {
        imuq_madgwick_config_f32_t bad = imuq_madgwick_default_config_f32;
        bad.beta = -1.0f;
        memset(&f, 0x77, sizeof f);
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_madgwick_init_f32(&f, &bad));
    }
    TEST_ASSERT_QUAT_WITHIN(0.0, imuq_quat_identity_f32(), imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, imuq_madgwick_get_gravity_f32(&f).z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_madgwick_get_bias_f32(&f).x);
}

static void test_bad_madgwick_get_euler_null(void)
{
    imuq_madgwick_f32_t f;
    imuq_euler_f32_t e = {1.0f, 2.0f, 3.0f};
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_euler_f32(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_euler_f32(NULL, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(e.roll) + fabsf(e.pitch) + fabsf(e.yaw));
}

/* ---- get_linear_accel ------------------------------------------------------------------------ */
static void expect_lin_nf(imuq_vec3_f32_t acc, float g)
{
    imuq_madgwick_f32_t f;
    imuq_vec3_f32_t s = {1.0f, 1.0f, 1.0f};
    imuq_vec3_f32_t e = {1.0f, 1.0f, 1.0f};
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                          imuq_madgwick_get_linear_accel_f32(&f, acc, g, &s, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(s.x) + fabsf(s.y) + fabsf(s.z));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(e.x) + fabsf(e.y) + fabsf(e.z));
}

/* |s| and |e| match, and s = acc - g up */
static void expect_lin_ok(imuq_vec3_f32_t acc, float g, double tol)
{
    imuq_madgwick_f32_t f;
    imuq_vec3_f32_t s;
    imuq_vec3_f32_t e;
    imuq_vec3_f32_t up;
    ready_f(&f);
    up = imuq_madgwick_get_gravity_f32(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, acc, g, &s, &e));
    TEST_ASSERT_TRUE(v_fin(s) && v_fin(e));
    TEST_ASSERT_DOUBLE_WITHIN(tol, (double)acc.x - (double)g * (double)up.x, s.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol, (double)acc.y - (double)g * (double)up.y, s.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol, (double)acc.z - (double)g * (double)up.z, s.z);
    TEST_ASSERT_DOUBLE_WITHIN(tol * 4.0, (double)imuq_vec3_norm_f32(s), imuq_vec3_norm_f32(e));
}

static void test_bad_madgwick_linear_accel_nan(void)
{
    expect_lin_nf(v3(NAN, 0.0f, 9.8f), 9.80665f);
    expect_lin_nf(k_acc, NAN);
}

static void test_bad_madgwick_linear_accel_inf(void)
{
    expect_lin_nf(v3(0.0f, -INFINITY, 9.8f), 9.80665f);
    expect_lin_nf(k_acc, INFINITY);
}

static void test_bad_madgwick_linear_accel_zero(void)
{
    expect_lin_ok(k_zero, 9.80665f, 1e-5);
    expect_lin_ok(k_acc, 0.0f, 1e-5);
}

static void test_bad_madgwick_linear_accel_denormal(void)
{
    /* results ~1e-40: a few subnormal ulps (1.4e-45 each), so a flushed-to-zero or
     * wrongly scaled result fails */
    expect_lin_ok(v3(DENORM, DENORM, DENORM), DENORM, 1e-44);
}

static void test_bad_madgwick_linear_accel_huge(void)
{
    imuq_madgwick_f32_t f;
    imuq_vec3_f32_t s;
    imuq_vec3_f32_t e;
    expect_lin_ok(v3(1e20f, -1e20f, 1e20f), 9.80665f, 1e14);
    /* beyond +-1e30: saturated, outputs finite */
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(
                                       &f, v3(FLT_MAX, -FLT_MAX, FLT_MAX), FLT_MAX, &s, &e));
    TEST_ASSERT_TRUE(v_fin(s) && v_fin(e));
    TEST_ASSERT_TRUE(fabsf(s.x) <= 2.0e30f && fabsf(s.x) >= 1.0e29f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(
                                       &f, v3(-FLT_MAX, 0.0f, 0.0f), -FLT_MAX, &s, &e));
    TEST_ASSERT_TRUE(v_fin(s) && v_fin(e));
}

static void test_bad_madgwick_linear_accel_alias(void)
{
    /* acc by value; either output may be NULL, and one pointer may serve both (earth wins) */
    imuq_madgwick_f32_t f;
    imuq_vec3_f32_t s;
    imuq_vec3_f32_t e;
    imuq_vec3_f32_t both;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, k_acc, 9.8f, &s, &e));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, k_acc, 9.8f, NULL, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, k_acc, 9.8f, &both, NULL));
    TEST_ASSERT_EQUAL_MEMORY(&s, &both, sizeof s);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, k_acc, 9.8f, NULL, &both));
    TEST_ASSERT_EQUAL_MEMORY(&e, &both, sizeof e);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, k_acc, 9.8f, &both, &both));
    TEST_ASSERT_EQUAL_MEMORY(&e, &both, sizeof e);
}

static void test_bad_madgwick_linear_accel_null(void)
{
    imuq_vec3_f32_t s = {1.0f, 1.0f, 1.0f};
    imuq_vec3_f32_t e = {1.0f, 1.0f, 1.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_get_linear_accel_f32(NULL, k_acc, 9.8f, &s, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(s.x) + fabsf(s.y) + fabsf(s.z));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(e.x) + fabsf(e.y) + fabsf(e.z));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_get_linear_accel_f32(NULL, k_acc, 9.8f, NULL, NULL));
}

/* ---- residual -------------------------------------------------------------------------------- */
static void expect_residual(imuq_vec3_f32_t a, imuq_vec3_f32_t m, imuq_status_t want)
{
    imuq_madgwick_f32_t f;
    float r = 5.0f;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(want, imuq_madgwick_get_residual_f32(&f, a, m, &r));
    TEST_ASSERT_TRUE(isfinite(r));
    if (want != IMUQ_OK) {
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, r);
    } else {
        TEST_ASSERT_TRUE(r >= 0.0f && r <= 4.0f);
    }
}

static void test_bad_madgwick_residual_nan(void)
{
    expect_residual(v3(NAN, 0.0f, 1.0f), k_mag, IMUQ_ERR_NOT_FINITE);
    expect_residual(k_acc, v3(0.0f, NAN, 1.0f), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_madgwick_residual_inf(void)
{
    expect_residual(v3(INFINITY, 0.0f, 1.0f), k_mag, IMUQ_ERR_NOT_FINITE);
    expect_residual(k_acc, v3(0.0f, 0.0f, -INFINITY), IMUQ_ERR_NOT_FINITE);
}

static void test_bad_madgwick_residual_zero(void)
{
    expect_residual(k_zero, k_mag, IMUQ_ERR_DEGENERATE);
    expect_residual(k_acc, k_zero, IMUQ_ERR_DEGENERATE);
}

static void test_bad_madgwick_residual_denormal(void)
{
    /* directions only: subnormal vectors are normalised exactly */
    imuq_madgwick_f32_t f;
    float r1;
    float r2;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_f32(&f, v3(0.0f, 0.0f, DENORM),
                                                              v3(DENORM, 0.0f, -DENORM), &r1));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_f32(&f, v3(0.0f, 0.0f, 1.0f),
                                                              v3(1.0f, 0.0f, -1.0f), &r2));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, r2, r1);
}

static void test_bad_madgwick_residual_huge(void)
{
    imuq_madgwick_f32_t f;
    float r1;
    float r2;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_f32(&f, v3(0.0f, 0.0f, FLT_MAX),
                                                              v3(FLT_MAX, 0.0f, -FLT_MAX), &r1));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_f32(&f, v3(0.0f, 0.0f, 1.0f),
                                                              v3(1.0f, 0.0f, -1.0f), &r2));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, r2, r1);
}

static void test_bad_madgwick_residual_null(void)
{
    imuq_madgwick_f32_t f;
    float r = 5.0f;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_residual_f32(&f, k_acc, k_mag, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_residual_f32(NULL, k_acc, k_mag, &r));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, r);
}

/* ======================= madgwick_q30.h ======================================================== */
#define DT_US 10000u

static const int16_t k_gyr_raw[3] = {10, -20, 30};
static const int16_t k_acc_raw[3] = {500, -300, 16000};
static const int16_t k_mag_raw[3] = {300, 80, -600};

static void ready_q(imuq_madgwick_q30_t *f, const imuq_madgwick_config_q30_t *c)
{
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(f, c));
    for (i = 0; i < 20; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                              imuq_madgwick_update_marg_q30(f, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    }
}

static void assert_rejected_q(const imuq_madgwick_q30_t *before, const imuq_madgwick_q30_t *after,
                              imuq_status_t st)
{
    imuq_madgwick_q30_t e;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, st);
    memcpy(&e, before, sizeof e);
    e.rejected = before->rejected + 1u;
    e.flags = (before->flags & IMUQ_MADGWICK_FLAG_INITIALISED) | IMUQ_MADGWICK_FLAG_REJECTED;
    TEST_ASSERT_EQUAL_MEMORY(&e, after, sizeof e);
    TEST_ASSERT_EQUAL_UINT(before->rejected + 1u, imuq_madgwick_get_rejected_q30(after));
    TEST_ASSERT_TRUE((imuq_madgwick_get_flags_q30(after) & IMUQ_MADGWICK_FLAG_REJECTED) != 0u);
}

static void expect_reject_q(imuq_vec3_q25_t g, imuq_vec3_q16_t a, imuq_vec3_q16_t m,
                            imuq_dt_q32_t dt, bool imu_too)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_q30_t before;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    memcpy(&before, &f, sizeof f);
    assert_rejected_q(&before, &f, imuq_madgwick_update_marg_q30(&f, g, a, m, dt));
    if (imu_too) {
        memcpy(&before, &f, sizeof f);
        assert_rejected_q(&before, &f, imuq_madgwick_update_imu_q30(&f, g, a, dt));
    }
}

static void expect_config_q(imuq_madgwick_config_q30_t c)
{
    imuq_madgwick_q30_t f;
    memset(&f, 0x5A, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_madgwick_init_q30(&f, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_update_imu_q30(&f, k_gyr_q, k_acc_q, DT_Q32));
}

/* ---- init ----------------------------------------------------------------------------------------- */
static void test_bad_madgwick_q30_init_zero(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    const imuq_vec3_q25_t g0 = {0, 0, 0};
    int i;
    c.beta_rad_s_q25 = 0;
    c.zeta_rad_s2_q25 = 0;
    c.start = IMUQ_MADGWICK_START_IDENTITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&f, &c));
    for (i = 0; i < 50; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                              imuq_madgwick_update_imu_q30(&f, g0, v16(327680, 0, 327680), DT_Q32));
    }
    {
        const imuq_quat_q30_t q = imuq_madgwick_get_quat_q30(&f);
        const imuq_quat_q30_t id = imuq_quat_identity_q30();
        TEST_ASSERT_EQUAL_MEMORY(&id, &q, sizeof q); /* beta = 0: no correction at all */
    }
    c = imuq_madgwick_default_config_q30;
    c.gyro_lsb_q37 = 0;
    expect_config_q(c);
}

static void test_bad_madgwick_q30_init_huge(void)
{
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    c.beta_rad_s_q25 = INT32_MAX;
    expect_config_q(c);
    c = imuq_madgwick_default_config_q30;
    c.beta_rad_s_q25 = INT32_MIN;
    expect_config_q(c);
    c = imuq_madgwick_default_config_q30;
    c.zeta_rad_s2_q25 = 16 * IMUQ_RATE_Q25_ONE + 1;
    expect_config_q(c);
    c = imuq_madgwick_default_config_q30;
    c.gyro_lsb_q37 = INT32_MIN;
    expect_config_q(c);
    c = imuq_madgwick_default_config_q30; /* the upper bounds themselves are valid */
    c.beta_rad_s_q25 = 16 * IMUQ_RATE_Q25_ONE;
    c.zeta_rad_s2_q25 = 16 * IMUQ_RATE_Q25_ONE;
    c.gyro_lsb_q37 = INT32_MAX;
    {
        imuq_madgwick_q30_t f;
        ready_q(&f, &c);
        assert_unit_q(imuq_madgwick_get_quat_q30(&f));
    }
}

static void test_bad_madgwick_q30_init_dt(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    c.dt_max_s_uq32 = 0u;
    expect_config_q(c);
    c.dt_max_s_uq32 = UINT32_MAX;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&f, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_imu_q30(&f, k_gyr_q, k_acc_q, UINT32_MAX));
    assert_unit_q(imuq_madgwick_get_quat_q30(&f));
}

static void test_bad_madgwick_q30_init_null(void)
{
    imuq_madgwick_q30_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_init_q30(NULL, &imuq_madgwick_default_config_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_init_q30(&f, NULL));
}

static void test_bad_madgwick_q30_reset_null(void)
{
    imuq_madgwick_q30_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_reset_q30(NULL));
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_reset_q30(&f));
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_reset_q30(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_q30(&f));
}

/* ---- update_imu / update_marg --------------------------------------------------------------------- */
static void test_bad_madgwick_q30_update_zero(void)
{
    imuq_madgwick_q30_t f;
    const imuq_vec3_q25_t g0 = {0, 0, 0};
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&f, k_gyr_q, k_zero_q, DT_Q32));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_q30(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_marg_q30(&f, k_gyr_q, k_zero_q, k_mag_q, DT_Q32));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_q30(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_marg_q30(&f, k_gyr_q, k_acc_q, k_zero_q, DT_Q32));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                          imuq_madgwick_get_flags_q30(&f));
    /* a vertical field (parallel to the estimate's vertical) */
    {
        const imuq_vec3_q30_t up = imuq_madgwick_get_gravity_q30(&f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(
                                           &f, g0, k_acc_q, v16(up.x / 1024, up.y / 1024, up.z / 1024),
                                           DT_Q32));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                              imuq_madgwick_get_flags_q30(&f));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&f, g0, k_acc_q, k_mag_q, DT_Q32));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_q30(&f));
    assert_unit_q(imuq_madgwick_get_quat_q30(&f));
}

static void test_bad_madgwick_q30_update_huge(void)
{
    imuq_madgwick_q30_t f;
    const imuq_vec3_q25_t gmax = {INT32_MAX, INT32_MIN, INT32_MAX};
    int i;
    /* acc / mag components beyond +-2^30: rejected */
    expect_reject_q(k_gyr_q, v16(0x40000001, 0, 0), k_mag_q, DT_Q32, true);
    expect_reject_q(k_gyr_q, v16(0, INT32_MIN, 0), k_mag_q, DT_Q32, true);
    expect_reject_q(k_gyr_q, v16(INT32_MAX, INT32_MAX, INT32_MAX), k_mag_q, DT_Q32, true);
    expect_reject_q(k_gyr_q, k_acc_q, v16(0, 0, INT32_MIN), DT_Q32, false);
    /* +-2^30 itself and any gyro: accepted, unit */
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(
                                       &f, k_gyr_q, v16(-0x40000000, 0x40000000, 0x40000000),
                                       v16(0x40000000, -0x40000000, 0), DT_Q32));
    for (i = 0; i < 100; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                              imuq_madgwick_update_marg_q30(&f, gmax, k_acc_q, k_mag_q, DT_Q32));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&f, gmax, k_acc_q, DT_Q32));
        assert_unit_q(imuq_madgwick_get_quat_q30(&f));
    }
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_q30(&f));
}

static void test_bad_madgwick_q30_update_dt(void)
{
    imuq_madgwick_q30_t f;
    expect_reject_q(k_gyr_q, k_acc_q, k_mag_q, 0u, true);
    expect_reject_q(k_gyr_q, k_acc_q, k_mag_q, imuq_madgwick_default_config_q30.dt_max_s_uq32 + 1u, true);
    expect_reject_q(k_gyr_q, k_acc_q, k_mag_q, UINT32_MAX, true);
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(
                                       &f, k_gyr_q, k_acc_q, k_mag_q,
                                       imuq_madgwick_default_config_q30.dt_max_s_uq32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&f, k_gyr_q, k_acc_q, 1u));
    assert_unit_q(imuq_madgwick_get_quat_q30(&f));
}

static void test_bad_madgwick_q30_update_null(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_q30_t before;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_imu_q30(NULL, k_gyr_q, k_acc_q, DT_Q32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_marg_q30(NULL, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    memset(&f, 0, sizeof f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_update_imu_q30(&f, k_gyr_q, k_acc_q, DT_Q32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_update_marg_q30(&f, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

/* ---- update_imu_raw / update_marg_raw -------------------------------------------------------------- */
static void test_bad_madgwick_q30_update_raw_zero(void)
{
    imuq_madgwick_q30_t f;
    const int16_t z[3] = {0, 0, 0};
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_raw_q30(&f, k_gyr_raw, z, DT_US));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_q30(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_marg_raw_q30(&f, k_gyr_raw, z, k_mag_raw, DT_US));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY,
                          imuq_madgwick_get_flags_q30(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_marg_raw_q30(&f, k_gyr_raw, k_acc_raw, z, DT_US));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                          imuq_madgwick_get_flags_q30(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_raw_q30(&f, z, k_acc_raw, k_mag_raw, DT_US));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_q30(&f));
    assert_unit_q(imuq_madgwick_get_quat_q30(&f));
}

static void test_bad_madgwick_q30_update_raw_huge(void)
{
    imuq_madgwick_q30_t f;
    const int16_t hi[3] = {INT16_MAX, INT16_MIN, INT16_MAX};
    const int16_t lo[3] = {INT16_MIN, INT16_MIN, INT16_MIN};
    int i;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    for (i = 0; i < 50; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_raw_q30(&f, hi, lo, hi, DT_US));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_raw_q30(&f, lo, hi, DT_US));
        assert_unit_q(imuq_madgwick_get_quat_q30(&f));
    }
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_q30(&f));
}

static void test_bad_madgwick_q30_update_raw_dt(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_q30_t before;
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    const uint32_t bad[3] = {0u, 1000000u, UINT32_MAX};
    int i;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    for (i = 0; i < 3; ++i) {
        memcpy(&before, &f, sizeof f);
        assert_rejected_q(&before, &f,
                          imuq_madgwick_update_imu_raw_q30(&f, k_gyr_raw, k_acc_raw, bad[i]));
        memcpy(&before, &f, sizeof f);
        assert_rejected_q(&before, &f, imuq_madgwick_update_marg_raw_q30(&f, k_gyr_raw, k_acc_raw,
                                                                          k_mag_raw, bad[i]));
    }
    /* dt_us >= 1 s is treated as 1 s: accepted when dt_max allows ~1 s */
    c.dt_max_s_uq32 = UINT32_MAX;
    ready_q(&f, &c);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_update_imu_raw_q30(&f, k_gyr_raw, k_acc_raw, UINT32_MAX));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_raw_q30(&f, k_gyr_raw, k_acc_raw,
                                                                      k_mag_raw, 2000000u));
    assert_unit_q(imuq_madgwick_get_quat_q30(&f));
}

static void test_bad_madgwick_q30_update_raw_null(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_q30_t before;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_imu_raw_q30(NULL, k_gyr_raw, k_acc_raw, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_imu_raw_q30(&f, NULL, k_acc_raw, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_imu_raw_q30(&f, k_gyr_raw, NULL, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_marg_raw_q30(NULL, k_gyr_raw, k_acc_raw,
                                                                            k_mag_raw, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_marg_raw_q30(&f, NULL, k_acc_raw, k_mag_raw, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_marg_raw_q30(&f, k_gyr_raw, NULL, k_mag_raw, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_update_marg_raw_q30(&f, k_gyr_raw, k_acc_raw, NULL, DT_US));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_update_imu_raw_q30(&f, k_gyr_raw, k_acc_raw, DT_US));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_update_marg_raw_q30(
                                                 &f, k_gyr_raw, k_acc_raw, k_mag_raw, DT_US));
}

/* ---- set_quaternion ---------------------------------------------------------------------------- */
static void test_bad_madgwick_q30_set_quaternion_zero(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_q30_t before;
    const imuq_quat_q30_t z = {0, 0, 0, 0};
    ready_q(&f, &imuq_madgwick_default_config_q30);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_madgwick_set_quat_q30(&f, z));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

static void test_bad_madgwick_q30_set_quaternion_huge(void)
{
    imuq_madgwick_q30_t f;
    const imuq_quat_q30_t big = {INT32_MIN, 0, 0, INT32_MAX};
    const imuq_quat_q30_t big2 = {INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN};
    imuq_quat_q30_t q;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&f, big));
    q = imuq_madgwick_get_quat_q30(&f);
    assert_unit_q(q);
    /* (-1, 0, 0, 1)/sqrt 2 */
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.70710678, fabs((double)q.w / 1073741824.0));
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.70710678, fabs((double)q.z / 1073741824.0));
    TEST_ASSERT_TRUE((q.w < 0) != (q.z < 0));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&f, big2));
    assert_unit_q(imuq_madgwick_get_quat_q30(&f));
}

static void test_bad_madgwick_q30_set_quaternion_null(void)
{
    imuq_madgwick_q30_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_set_quat_q30(NULL, imuq_quat_identity_q30()));
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_set_quat_q30(&f, imuq_quat_identity_q30()));
}

/* ---- getters ----------------------------------------------------------------------------------- */
static void test_bad_madgwick_q30_getters_null(void)
{
    const imuq_quat_q30_t id = imuq_quat_identity_q30();
    const imuq_quat_q30_t q = imuq_madgwick_get_quat_q30(NULL);
    const imuq_vec3_q30_t up = imuq_madgwick_get_gravity_q30(NULL);
    const imuq_vec3_q25_t b = imuq_madgwick_get_bias_q30(NULL);
    imuq_madgwick_q30_t f;
    TEST_ASSERT_EQUAL_MEMORY(&id, &q, sizeof q);
    TEST_ASSERT_EQUAL_INT(0, up.x);
    TEST_ASSERT_EQUAL_INT(0, up.y);
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, up.z);
    TEST_ASSERT_EQUAL_INT(0, b.x | b.y | b.z);
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_q30(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_q30(NULL));
    /* before init, through the public API: zeroed, and junk after a failed init */
    memset(&f, 0, sizeof f);
    {
        const imuq_quat_q30_t q2 = imuq_madgwick_get_quat_q30(&f);
        TEST_ASSERT_EQUAL_MEMORY(&id, &q2, sizeof q2);
        TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_madgwick_get_gravity_q30(&f).z);
        TEST_ASSERT_EQUAL_INT(0, imuq_madgwick_get_bias_q30(&f).x);
    }
    {
        imuq_madgwick_config_q30_t bad = imuq_madgwick_default_config_q30;
        bad.beta_rad_s_q25 = -1;
        memset(&f, 0x77, sizeof f);
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_madgwick_init_q30(&f, &bad));
    }
    {
        const imuq_quat_q30_t q2 = imuq_madgwick_get_quat_q30(&f);
        TEST_ASSERT_EQUAL_MEMORY(&id, &q2, sizeof q2);
        TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_madgwick_get_gravity_q30(&f).z);
        TEST_ASSERT_EQUAL_INT(0, imuq_madgwick_get_bias_q30(&f).x);
    }
}

static void test_bad_madgwick_q30_get_euler_null(void)
{
    imuq_madgwick_q30_t f;
    imuq_euler_q29_t e = {1, 2, 3};
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_euler_q30(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_euler_q30(NULL, &e));
    TEST_ASSERT_EQUAL_INT(0, e.roll | e.pitch | e.yaw);
}

/* ---- get_linear_accel ---------------------------------------------------------------------------- */
static void test_bad_madgwick_q30_linear_accel_zero(void)
{
    imuq_madgwick_q30_t f;
    imuq_vec3_q16_t s;
    imuq_vec3_q16_t e;
    const int32_t g = 642682; /* 9.80665 in Q15.16 */
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_q30(&f, k_zero_q, g, &s, &e));
    /* -g up in the sensor frame; in the earth frame, -g along the vertical */
    TEST_ASSERT_DOUBLE_WITHIN(4.0, -(double)g * (double)imuq_madgwick_get_gravity_q30(&f).z /
                                       1073741824.0, s.z);
    TEST_ASSERT_DOUBLE_WITHIN(8.0, -(double)g, e.z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_q30(&f, k_acc_q, 0, &s, &e));
    TEST_ASSERT_EQUAL_MEMORY(&k_acc_q, &s, sizeof s);
}

static void test_bad_madgwick_q30_linear_accel_huge(void)
{
    imuq_madgwick_q30_t f;
    imuq_vec3_q16_t s;
    imuq_vec3_q16_t e;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_q30(
                                       &f, v16(INT32_MIN, INT32_MAX, INT32_MIN), INT32_MAX, &s, &e));
    /* acc.z = INT32_MIN minus ~INT32_MAX up.z: saturates at INT32_MIN */
    TEST_ASSERT_EQUAL_INT(INT32_MIN, s.z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_q30(
                                       &f, v16(INT32_MAX, INT32_MAX, INT32_MAX), INT32_MIN, &s, &e));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, s.z);
}

/* get_residual_q30 with a zero acc or mag: DEGENERATE, *out = 0 (not the old value) */
static void test_bad_madgwick_q30_residual_zero(void)
{
    imuq_madgwick_q30_t f;
    imuq_q16_t r = 77;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_madgwick_get_residual_q30(&f, v16(0, 0, 0), k_mag_q, &r));
    TEST_ASSERT_EQUAL_INT(0, r);
    r = 77;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_madgwick_get_residual_q30(&f, k_acc_q, v16(0, 0, 0), &r));
    TEST_ASSERT_EQUAL_INT(0, r);
}

/* INT32 extremes are directions like any other scale: the residual equals that of the same
 * directions at unit scale, and the float filter's at the same estimate */
static void test_bad_madgwick_q30_residual_huge(void)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_f32_t g;
    imuq_q16_t r_big = -1;
    imuq_q16_t r_unit = -1;
    float r_f = -1.0f;
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_q30(
                                       &f, v16(INT32_MAX, INT32_MIN, INT32_MAX),
                                       v16(INT32_MIN, INT32_MIN, INT32_MAX), &r_big));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_q30(
                                       &f, v16(65536, -65536, 65536),
                                       v16(-65536, -65536, 65536), &r_unit));
    TEST_ASSERT_TRUE(r_big > 0 && r_big <= 321126); /* (0, 4.9] in Q15.16 */
    TEST_ASSERT_TRUE(r_big - r_unit <= 4 && r_unit - r_big <= 4);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_init_f32(&g, &imuq_madgwick_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_set_quat_f32(&g, imuq_quat_q30_to_f32(
                                                             imuq_madgwick_get_quat_q30(&f))));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_get_residual_f32(&g, v3(1.0f, -1.0f, 1.0f),
                                                         v3(-1.0f, -1.0f, 1.0f), &r_f));
    TEST_ASSERT_FLOAT_WITHIN(2e-4, (double)r_f, (double)r_big / 65536.0);
}

/* NULL self or out: ERR_NULL, *out = 0 when out is given; before init: NOT_INIT, *out = 0 */
static void test_bad_madgwick_q30_residual_null(void)
{
    imuq_madgwick_q30_t f;
    imuq_q16_t r = 77;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_get_residual_q30(NULL, k_acc_q, k_mag_q, &r));
    TEST_ASSERT_EQUAL_INT(0, r);
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_get_residual_q30(&f, k_acc_q, k_mag_q, NULL));
    memset(&f, 0, sizeof f);
    r = 77;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_madgwick_get_residual_q30(&f, k_acc_q, k_mag_q, &r));
    TEST_ASSERT_EQUAL_INT(0, r);
}

static void test_bad_madgwick_q30_linear_accel_null(void)
{
    imuq_madgwick_q30_t f;
    imuq_vec3_q16_t s = {1, 1, 1};
    imuq_vec3_q16_t e = {1, 1, 1};
    imuq_vec3_q16_t s_ref;
    imuq_vec3_q16_t e_ref;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_madgwick_get_linear_accel_q30(NULL, k_acc_q, 642682, &s, &e));
    TEST_ASSERT_EQUAL_INT(0, s.x | s.y | s.z | e.x | e.y | e.z);
    ready_q(&f, &imuq_madgwick_default_config_q30);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_get_linear_accel_q30(&f, k_acc_q, 642682, NULL, NULL));
    /* reference: both outputs in one call */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_get_linear_accel_q30(&f, k_acc_q, 642682, &s_ref, &e_ref));
    s = v16(1, 1, 1);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_get_linear_accel_q30(&f, k_acc_q, 642682, &s, NULL));
    TEST_ASSERT_EQUAL_INT(s_ref.x, s.x);
    TEST_ASSERT_EQUAL_INT(s_ref.y, s.y);
    TEST_ASSERT_EQUAL_INT(s_ref.z, s.z);
    e = v16(1, 1, 1);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_madgwick_get_linear_accel_q30(&f, k_acc_q, 642682, NULL, &e));
    TEST_ASSERT_EQUAL_INT(e_ref.x, e.x);
    TEST_ASSERT_EQUAL_INT(e_ref.y, e.y);
    TEST_ASSERT_EQUAL_INT(e_ref.z, e.z);
}

int main(void)
{
    imuq_test_begin("test_bad_filter");
    RUN_TEST(test_bad_madgwick_init_nan);
    RUN_TEST(test_bad_madgwick_init_inf);
    RUN_TEST(test_bad_madgwick_init_zero);
    RUN_TEST(test_bad_madgwick_init_denormal);
    RUN_TEST(test_bad_madgwick_init_huge);
    RUN_TEST(test_bad_madgwick_init_null);
    RUN_TEST(test_bad_madgwick_reset_null);
    RUN_TEST(test_bad_madgwick_update_nan);
    RUN_TEST(test_bad_madgwick_update_inf);
    RUN_TEST(test_bad_madgwick_update_zero);
    RUN_TEST(test_bad_madgwick_update_denormal);
    RUN_TEST(test_bad_madgwick_update_huge);
    RUN_TEST(test_bad_madgwick_update_null);
    RUN_TEST(test_bad_madgwick_set_quaternion_nan);
    RUN_TEST(test_bad_madgwick_set_quaternion_inf);
    RUN_TEST(test_bad_madgwick_set_quaternion_zero);
    RUN_TEST(test_bad_madgwick_set_quaternion_denormal);
    RUN_TEST(test_bad_madgwick_set_quaternion_huge);
    RUN_TEST(test_bad_madgwick_set_quaternion_nonunit);
    RUN_TEST(test_bad_madgwick_set_quaternion_null);
    RUN_TEST(test_bad_madgwick_getters_null);
    RUN_TEST(test_bad_madgwick_get_euler_null);
    RUN_TEST(test_bad_madgwick_linear_accel_nan);
    RUN_TEST(test_bad_madgwick_linear_accel_inf);
    RUN_TEST(test_bad_madgwick_linear_accel_zero);
    RUN_TEST(test_bad_madgwick_linear_accel_denormal);
    RUN_TEST(test_bad_madgwick_linear_accel_huge);
    RUN_TEST(test_bad_madgwick_linear_accel_alias);
    RUN_TEST(test_bad_madgwick_linear_accel_null);
    RUN_TEST(test_bad_madgwick_residual_nan);
    RUN_TEST(test_bad_madgwick_residual_inf);
    RUN_TEST(test_bad_madgwick_residual_zero);
    RUN_TEST(test_bad_madgwick_residual_denormal);
    RUN_TEST(test_bad_madgwick_residual_huge);
    RUN_TEST(test_bad_madgwick_residual_null);
    RUN_TEST(test_bad_madgwick_q30_init_zero);
    RUN_TEST(test_bad_madgwick_q30_init_huge);
    RUN_TEST(test_bad_madgwick_q30_init_dt);
    RUN_TEST(test_bad_madgwick_q30_init_null);
    RUN_TEST(test_bad_madgwick_q30_reset_null);
    RUN_TEST(test_bad_madgwick_q30_update_zero);
    RUN_TEST(test_bad_madgwick_q30_update_huge);
    RUN_TEST(test_bad_madgwick_q30_update_dt);
    RUN_TEST(test_bad_madgwick_q30_update_null);
    RUN_TEST(test_bad_madgwick_q30_update_raw_zero);
    RUN_TEST(test_bad_madgwick_q30_update_raw_huge);
    RUN_TEST(test_bad_madgwick_q30_update_raw_dt);
    RUN_TEST(test_bad_madgwick_q30_update_raw_null);
    RUN_TEST(test_bad_madgwick_q30_set_quaternion_zero);
    RUN_TEST(test_bad_madgwick_q30_set_quaternion_huge);
    RUN_TEST(test_bad_madgwick_q30_set_quaternion_null);
    RUN_TEST(test_bad_madgwick_q30_getters_null);
    RUN_TEST(test_bad_madgwick_q30_get_euler_null);
    RUN_TEST(test_bad_madgwick_q30_linear_accel_zero);
    RUN_TEST(test_bad_madgwick_q30_linear_accel_huge);
    RUN_TEST(test_bad_madgwick_q30_linear_accel_null);
    RUN_TEST(test_bad_madgwick_q30_residual_zero);
    RUN_TEST(test_bad_madgwick_q30_residual_huge);
    RUN_TEST(test_bad_madgwick_q30_residual_null);
    return imuq_test_end();
}
