/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"): one test per cell.
 * Test names: test_bad_<row key>_<column> (columns nan, inf, zero, denormal, huge, nonunit,
 * alias, null, dt); test/scripts/check_bad_matrix.sh checks that every cell has its test.
 * This suite: robust_f32.h (rows robust_*) and robust_q30.h (rows robust_q30_*), in the order
 * of the tables. A rejected sample must leave the state struct byte-identical except the
 * rejection counter and the flags (checked with memcmp of the whole struct). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/robust_init.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

/* Default config, after 2 s of MARG samples (past the 1 s initial alignment). */
static void ready_f(imuq_robust_f32_t *f)
{
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(f, &imuq_robust_default_params_f32));
    for (i = 0; i < 200; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(f, k_gyr, k_acc, k_mag, DT));
    }
    TEST_ASSERT_TRUE((imuq_robust_get_flags_f32(f) & IMUQ_ROBUST_FLAG_INITIALISED) != 0u);
}

static void assert_rejected_f(const imuq_robust_f32_t *before, const imuq_robust_f32_t *after,
                              imuq_status_t want, imuq_status_t st)
{
    imuq_robust_f32_t e;
    TEST_ASSERT_EQUAL_INT(want, st);
    memcpy(&e, before, sizeof e);
    e.rejected = before->rejected + 1u;
    e.flags = (before->flags & IMUQ_ROBUST_FLAG_INITIALISED) | IMUQ_ROBUST_FLAG_REJECTED;
    TEST_ASSERT_EQUAL_MEMORY(&e, after, sizeof e);
    TEST_ASSERT_EQUAL_UINT(before->rejected + 1u, imuq_robust_get_rejected_f32(after));
    TEST_ASSERT_TRUE((imuq_robust_get_flags_f32(after) & IMUQ_ROBUST_FLAG_REJECTED) != 0u);
    assert_unit_f(imuq_robust_get_quat_f32(after));
}

static void expect_reject_f(imuq_vec3_f32_t g, imuq_vec3_f32_t a, imuq_vec3_f32_t m, float dt,
                            imuq_status_t want, bool imu_too)
{
    imuq_robust_f32_t f;
    imuq_robust_f32_t before;
    ready_f(&f);
    memcpy(&before, &f, sizeof f);
    assert_rejected_f(&before, &f, want, imuq_robust_update_marg_f32(&f, g, a, m, dt));
    if (imu_too) {
        memcpy(&before, &f, sizeof f);
        assert_rejected_f(&before, &f, want, imuq_robust_update_imu_f32(&f, g, a, dt));
    }
}

static void expect_flags_f(imuq_robust_f32_t *f, uint32_t set, uint32_t clear)
{
    const uint32_t fl = imuq_robust_get_flags_f32(f);
    TEST_ASSERT_EQUAL_HEX(set, fl & set);
    TEST_ASSERT_EQUAL_HEX(0u, fl & clear);
}

/* ---- robust_f32.h: init ------------------------------------------------------------------------ */
static void expect_config_f(imuq_robust_config_f32_t c)
{
    imuq_robust_params_f32_t par_f32;
    imuq_robust_f32_t f;
    memset(&f, 0x5A, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_f32(&f, &par_f32, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_f32(&f, k_gyr, k_acc, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_f32(&f));
}

static void expect_config_ok_f(imuq_robust_config_f32_t c)
{
    imuq_robust_params_f32_t par_f32;
    imuq_robust_f32_t f;
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&f, &par_f32, &c));
    for (i = 0; i < 300; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_mag, DT));
    }
    assert_unit_f(imuq_robust_get_quat_f32(&f));
}

static void test_bad_robust_init_nan(void)
{
    imuq_robust_config_f32_t c = imuq_robust_default_config_f32;
    c.tau_acc_s = NAN;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.mag_latency_s = NAN;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.dt_max_s = NAN;
    expect_config_f(c);
}

static void test_bad_robust_init_inf(void)
{
    imuq_robust_config_f32_t c = imuq_robust_default_config_f32;
    c.tau_heading_s = INFINITY;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.init_s = -INFINITY;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.jerk_m_s3 = INFINITY;
    expect_config_f(c);
}

static void test_bad_robust_init_zero(void)
{
    imuq_robust_config_f32_t c = imuq_robust_default_config_f32;
    /* fields whose range starts at 0 */
    c.rest_min_s = 0.0f;
    c.bias_max_rad_s = 0.0f;
    c.jerk_hold_s = 0.0f;
    c.mag_latency_s = 0.0f;
    c.init_s = 0.0f;
    expect_config_ok_f(c);
    /* fields that must be > 0 */
    c = imuq_robust_default_config_f32;
    c.tau_acc_s = 0.0f;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.rest_gyr_rad_s = 0.0f;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.dt_max_s = 0.0f;
    expect_config_f(c);
}

static void test_bad_robust_init_denormal(void)
{
    imuq_robust_config_f32_t c = imuq_robust_default_config_f32;
    c.init_s = DENORM;
    c.rest_min_s = DENORM;
    c.mag_latency_s = -DENORM;
    expect_config_ok_f(c);
    c = imuq_robust_default_config_f32;
    c.rest_acc_m_s2 = DENORM;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.dt_max_s = DENORM;
    expect_config_f(c);
}

static void test_bad_robust_init_huge(void)
{
    imuq_robust_config_f32_t c = imuq_robust_default_config_f32;
    c.tau_acc_s = 1.0e30f;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.tau_mag_ref_s = FLT_MAX;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.bias_max_rad_s = 1.5f;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.dt_max_s = 10.5f;
    expect_config_f(c);
    c = imuq_robust_default_config_f32;
    c.earth = (imuq_earth_frame_t)7;
    expect_config_f(c);
}

static void test_bad_robust_init_null(void)
{
    imuq_robust_params_f32_t par_f32;
    imuq_robust_f32_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_f32(NULL, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, robust_init_cfg_f32(&f, &par_f32, NULL));
    /* params_init(NULL par) and init(NULL par); a par left by params_init(par, NULL) is refused */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_params_init_f32(NULL, &imuq_robust_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&f, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_f32(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_f32(&f));
    par_f32 = imuq_robust_default_params_f32;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_params_init_f32(&par_f32, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_robust_init_f32(&f, &par_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_f32(&f));
}

static void test_bad_robust_reset_null(void)
{
    imuq_robust_f32_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_reset_f32(NULL));
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_f32(&f));
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_reset_f32(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_flags_f32(&f));
}

/* ---- update_imu, update_marg --------------------------------------------------------------------- */
static void test_bad_robust_update_nan(void)
{
    expect_reject_f(v3(NAN, 0.0f, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, v3(0.0f, NAN, 9.8f), k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, k_acc, v3(1.0f, 2.0f, NAN), DT, IMUQ_ERR_NOT_FINITE, false);
    expect_reject_f(k_gyr, k_acc, k_mag, NAN, IMUQ_ERR_NOT_FINITE, true);
    /* NaN takes precedence over RANGE conditions in the same sample */
    expect_reject_f(v3(NAN, 0.0f, 0.0f), v3(FLT_MAX, 0.0f, 0.0f), k_mag, 100.0f,
                    IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(v3(2000.0f, 0.0f, 0.0f), k_acc, v3(NAN, 0.0f, 0.0f), DT, IMUQ_ERR_NOT_FINITE,
                    false);
}

static void test_bad_robust_update_inf(void)
{
    expect_reject_f(v3(0.0f, INFINITY, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, v3(-INFINITY, 0.0f, 9.8f), k_mag, DT, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(k_gyr, k_acc, v3(INFINITY, 0.0f, 0.0f), DT, IMUQ_ERR_NOT_FINITE, false);
    expect_reject_f(k_gyr, k_acc, k_mag, INFINITY, IMUQ_ERR_NOT_FINITE, true);
    expect_reject_f(v3(INFINITY, 0.0f, 0.0f), k_acc, k_mag, 0.0f, IMUQ_ERR_NOT_FINITE, true);
}

static void test_bad_robust_update_zero(void)
{
    imuq_robust_f32_t f;
    imuq_robust_f32_t before;
    imuq_quat_f32_t q0;
    imuq_quat_f32_t q1;
    ready_f(&f);
    /* acc = 0: gyro only (a 0.01 rad turn about x integrated) */
    q0 = imuq_robust_get_quat_f32(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&f, v3(1.0f, 0.0f, 0.0f), k_zero, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_INITIALISED | IMUQ_ROBUST_FLAG_GYRO_ONLY,
                   IMUQ_ROBUST_FLAG_REJECTED);
    q1 = imuq_robust_get_quat_f32(&f);
    TEST_ASSERT_DOUBLE_WITHIN(1e-3, 0.01, 2.0 * acos(fmin(1.0, fabs((double)imuq_quat_dot_f32(q0, q1)))));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_zero, k_mag, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_GYRO_ONLY, IMUQ_ROBUST_FLAG_REJECTED);
    /* mag = 0, and a vertical field: IMU update */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_zero, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_IMU_ONLY, IMUQ_ROBUST_FLAG_GYRO_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(
                                       &f, k_gyr, k_acc,
                                       imuq_vec3_scale_f32(imuq_robust_get_gravity_f32(&f), -40.0f),
                                       DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_IMU_ONLY, IMUQ_ROBUST_FLAG_GYRO_ONLY);
    /* gyro = 0: a normal update */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_zero, k_acc, k_mag, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_INITIALISED,
                   IMUQ_ROBUST_FLAG_IMU_ONLY | IMUQ_ROBUST_FLAG_GYRO_ONLY);
    assert_unit_f(imuq_robust_get_quat_f32(&f));
    /* dt = 0 and -0: rejected */
    memcpy(&before, &f, sizeof f);
    assert_rejected_f(&before, &f, IMUQ_ERR_RANGE, imuq_robust_update_imu_f32(&f, k_gyr, k_acc, 0.0f));
    memcpy(&before, &f, sizeof f);
    assert_rejected_f(&before, &f, IMUQ_ERR_RANGE,
                      imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_mag, -0.0f));
}

static void test_bad_robust_update_denormal(void)
{
    imuq_robust_f32_t f;
    const imuq_vec3_f32_t dn = {DENORM, -DENORM, DENORM};
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&f, k_gyr, dn, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_GYRO_ONLY, 0u);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_acc, dn, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_IMU_ONLY, IMUQ_ROBUST_FLAG_GYRO_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, dn, k_acc, k_mag, DT));
    expect_flags_f(&f, IMUQ_ROBUST_FLAG_INITIALISED,
                   IMUQ_ROBUST_FLAG_IMU_ONLY | IMUQ_ROBUST_FLAG_GYRO_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&f, k_gyr, k_acc, DENORM));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_mag, DENORM));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_rejected_f32(&f));
    assert_unit_f(imuq_robust_get_quat_f32(&f));
    /* from the start: subnormal dt as the very first samples */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&f, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_mag, DENORM));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_mag, DENORM));
    assert_unit_f(imuq_robust_get_quat_f32(&f));
}

static void test_bad_robust_update_huge(void)
{
    imuq_robust_f32_t f;
    int i;
    expect_reject_f(k_gyr, k_acc, k_mag, 0.51f, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, k_acc, k_mag, FLT_MAX, IMUQ_ERR_RANGE, true);
    expect_reject_f(v3(1000.0f, 0.0f, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(v3(FLT_MAX, -FLT_MAX, 0.0f), k_acc, k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, v3(0.0f, 0.0f, 1.0e4f), k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, v3(-FLT_MAX, 0.0f, FLT_MAX), k_mag, DT, IMUQ_ERR_RANGE, true);
    expect_reject_f(k_gyr, k_acc, v3(1.0e12f, 0.0f, 0.0f), DT, IMUQ_ERR_RANGE, false);
    expect_reject_f(k_gyr, k_acc, v3(0.0f, FLT_MAX, 0.0f), DT, IMUQ_ERR_RANGE, false);
    /* just below the limits: accepted, estimate unit */
    ready_f(&f);
    for (i = 0; i < 100; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&f, v3(999.0f, 0.0f, 0.0f),
                                                                   v3(0.0f, 9999.0f, 0.0f),
                                                                   v3(0.0f, 0.0f, 9.9e11f), DT));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&f, v3(-500.0f, 500.0f, 500.0f),
                                                                  v3(-9000.0f, 0.0f, 0.0f), DT));
        assert_unit_f(imuq_robust_get_quat_f32(&f));
    }
}

static void test_bad_robust_update_null(void)
{
    imuq_robust_f32_t f;
    imuq_robust_f32_t before;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_update_imu_f32(NULL, k_gyr, k_acc, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_update_marg_f32(NULL, k_gyr, k_acc, k_mag, DT));
    memset(&f, 0, sizeof f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_f32(&f, k_gyr, k_acc, DT));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_robust_update_marg_f32(&f, k_gyr, k_acc, k_mag, DT));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

/* ---- getters ---------------------------------------------------------------------------------- */
static void test_bad_robust_getters_null(void)
{
    imuq_robust_params_f32_t par_f32;
    imuq_robust_f32_t f;
    const imuq_vec3_f32_t up = imuq_robust_get_gravity_f32(NULL);
    const imuq_vec3_f32_t b = imuq_robust_get_bias_f32(NULL);
    TEST_ASSERT_QUAT_WITHIN(0.0, imuq_quat_identity_f32(), imuq_robust_get_quat_f32(NULL));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(up.x) + fabsf(up.y));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, up.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(b.x) + fabsf(b.y) + fabsf(b.z));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_flags_f32(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_rejected_f32(NULL));
    {
        /* a failed init leaves the state unusable: the getters answer as before init */
        imuq_robust_config_f32_t bad = imuq_robust_default_config_f32;
        bad.tau_acc_s = -1.0f;
        ready_f(&f);
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_f32(&f, &par_f32, &bad));
    }
    TEST_ASSERT_QUAT_WITHIN(0.0, imuq_quat_identity_f32(), imuq_robust_get_quat_f32(&f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, imuq_robust_get_gravity_f32(&f).z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_robust_get_bias_f32(&f).x);
}


/* ---- set_quat (row robust_set_quat) ---- */
static void expect_set_quat_f(imuq_quat_f32_t q, imuq_status_t want)
{
    imuq_robust_f32_t f;
    imuq_robust_f32_t before;
    ready_f(&f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(want, imuq_robust_set_quat_f32(&f, q));
    if (want != IMUQ_OK) {
        TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
    } else {
        assert_unit_f(imuq_robust_get_quat_f32(&f));
    }
}

static void test_bad_robust_set_quat_nan(void)
{
    const imuq_quat_f32_t q = {NAN, 0.0f, 0.0f, 0.0f};
    expect_set_quat_f(q, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_robust_set_quat_inf(void)
{
    const imuq_quat_f32_t q = {1.0f, -INFINITY, 0.0f, 0.0f};
    expect_set_quat_f(q, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_robust_set_quat_zero(void)
{
    const imuq_quat_f32_t q = {0.0f, 0.0f, 0.0f, 0.0f};
    expect_set_quat_f(q, IMUQ_ERR_DEGENERATE);
}

static void test_bad_robust_set_quat_denormal(void)
{
    const imuq_quat_f32_t q = {1e-40f, 1e-40f, 0.0f, 0.0f}; /* subnormal: normalised */
    expect_set_quat_f(q, IMUQ_OK);
}

static void test_bad_robust_set_quat_huge(void)
{
    const imuq_quat_f32_t q = {FLT_MAX, -FLT_MAX, 0.0f, FLT_MAX}; /* rescaled, then normalised */
    expect_set_quat_f(q, IMUQ_OK);
}

static void test_bad_robust_set_quat_nonunit(void)
{
    imuq_robust_f32_t f;
    const imuq_quat_f32_t q = {2.0f, 0.0f, 0.0f, 2.0f};
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_f32(&f, q));
    {
        const imuq_quat_f32_t r = imuq_robust_get_quat_f32(&f);
        assert_unit_f(r);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.70710678, fabsf(r.w));
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.70710678, fabsf(r.z));
    }
}

static void test_bad_robust_set_quat_null(void)
{
    imuq_robust_params_f32_t par_f32;
    imuq_robust_f32_t f;
    imuq_robust_config_f32_t bad = imuq_robust_default_config_f32;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_set_quat_f32(NULL, imuq_quat_identity_f32()));
    bad.dt_max_s = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_f32(&f, &par_f32, &bad));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_set_quat_f32(&f, imuq_quat_identity_f32()));
}

/* ---- get_linear_accel (row robust_linear_accel) ---- */
static void expect_lin_zeroed_f(imuq_vec3_f32_t a, float g)
{
    imuq_robust_f32_t f;
    imuq_vec3_f32_t s = {1.0f, 1.0f, 1.0f};
    imuq_vec3_f32_t e = {1.0f, 1.0f, 1.0f};
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_robust_get_linear_accel_f32(&f, a, g, &s, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(s.x) + fabsf(s.y) + fabsf(s.z) + fabsf(e.x) + fabsf(e.y) + fabsf(e.z));
}

static void test_bad_robust_linear_accel_nan(void)
{
    const imuq_vec3_f32_t a = {NAN, 0.0f, 9.8f};
    expect_lin_zeroed_f(a, 9.81f);
    expect_lin_zeroed_f(k_acc, NAN);
}

static void test_bad_robust_linear_accel_inf(void)
{
    const imuq_vec3_f32_t a = {0.0f, INFINITY, 9.8f};
    expect_lin_zeroed_f(a, 9.81f);
    expect_lin_zeroed_f(k_acc, -INFINITY);
}

static void test_bad_robust_linear_accel_zero(void)
{
    /* acc = 0 gives -g up; g = 0 gives acc itself */
    imuq_robust_f32_t f;
    const imuq_vec3_f32_t z = {0.0f, 0.0f, 0.0f};
    imuq_vec3_f32_t s;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_f32(&f, z, 9.81f, &s, NULL));
    {
        const imuq_vec3_f32_t up = imuq_robust_get_gravity_f32(&f);
        TEST_ASSERT_FLOAT_WITHIN(1e-5, -9.81f * up.z, s.z);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_f32(&f, k_acc, 0.0f, &s, NULL));
    TEST_ASSERT_FLOAT_WITHIN(0.0, k_acc.x, s.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, k_acc.z, s.z);
}

static void test_bad_robust_linear_accel_huge(void)
{
    imuq_robust_f32_t f;
    const imuq_vec3_f32_t a = {FLT_MAX, -FLT_MAX, FLT_MAX};
    imuq_vec3_f32_t s;
    imuq_vec3_f32_t e;
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_f32(&f, a, FLT_MAX, &s, &e));
    TEST_ASSERT_TRUE(isfinite(s.x) && isfinite(s.y) && isfinite(s.z));
    TEST_ASSERT_TRUE(isfinite(e.x) && isfinite(e.y) && isfinite(e.z));
    TEST_ASSERT_TRUE(fabsf(s.x) <= 2e30f);
}

static void test_bad_robust_linear_accel_null(void)
{
    imuq_robust_f32_t f;
    imuq_vec3_f32_t s = {1.0f, 1.0f, 1.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_linear_accel_f32(NULL, k_acc, 9.81f, &s, NULL));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(s.x) + fabsf(s.y) + fabsf(s.z));
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_f32(&f, k_acc, 9.81f, NULL, NULL));
}

static void test_bad_robust_get_euler_null(void)
{
    imuq_robust_f32_t f;
    imuq_euler_f32_t e = {1.0f, 2.0f, 3.0f};
    ready_f(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_euler_f32(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_euler_f32(NULL, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, fabsf(e.roll) + fabsf(e.pitch) + fabsf(e.yaw));
}

/* ---- lp2_init --------------------------------------------------------------------------------- */
static void expect_lp2_error(float tau, float dt, float y0, imuq_status_t want)
{
    imuq_robust_lp2_f32_t lp;
    imuq_robust_lp2_f32_t zero;
    memset(&lp, 0x5A, sizeof lp);
    memset(&zero, 0, sizeof zero);
    TEST_ASSERT_EQUAL_INT(want, imuq_robust_lp2_init_f32(&lp, tau, dt, y0));
    TEST_ASSERT_EQUAL_MEMORY(&zero, &lp, sizeof lp);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_robust_lp2_step_f32(&lp, 1.0f));
}

/* init ok; after n steps of x the output is finite and within [lo, hi] */
static void expect_lp2_ok(float tau, float dt, float y0, float x, int n, float lo, float hi)
{
    imuq_robust_lp2_f32_t lp;
    float y = 0.0f;
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_lp2_init_f32(&lp, tau, dt, y0));
    for (i = 0; i < n; ++i) {
        y = imuq_robust_lp2_step_f32(&lp, x);
        TEST_ASSERT_TRUE(isfinite(y));
    }
    TEST_ASSERT_TRUE(y >= lo && y <= hi);
}

static void test_bad_robust_lp2_init_nan(void)
{
    expect_lp2_error(NAN, 0.01f, 0.0f, IMUQ_ERR_NOT_FINITE);
    expect_lp2_error(3.0f, NAN, 0.0f, IMUQ_ERR_NOT_FINITE);
    expect_lp2_error(3.0f, 0.01f, NAN, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_robust_lp2_init_inf(void)
{
    expect_lp2_error(INFINITY, 0.01f, 0.0f, IMUQ_ERR_NOT_FINITE);
    expect_lp2_error(3.0f, INFINITY, 0.0f, IMUQ_ERR_NOT_FINITE);
    expect_lp2_error(3.0f, 0.01f, -INFINITY, IMUQ_ERR_NOT_FINITE);
}

static void test_bad_robust_lp2_init_zero(void)
{
    expect_lp2_error(3.0f, 0.0f, 0.0f, IMUQ_ERR_RANGE);
    expect_lp2_error(0.0f, 0.01f, 0.0f, IMUQ_ERR_RANGE);
    expect_lp2_error(0.0f, 0.0f, 0.0f, IMUQ_ERR_RANGE);
    /* y0 = 0 is a normal start: a step of 1 converges to 1 */
    expect_lp2_ok(0.1f, 0.01f, 0.0f, 1.0f, 1000, 0.999f, 1.001f);
}

static void test_bad_robust_lp2_init_denormal(void)
{
    /* subnormal dt: gains round to 0, the output holds y0 */
    expect_lp2_ok(3.0f, DENORM, 2.0f, 5.0f, 100, 2.0f, 2.0f);
    /* subnormal tau and dt (dt <= tau): accepted, finite */
    expect_lp2_ok(DENORM, DENORM, 2.0f, 5.0f, 100, 2.0f, 5.0f);
    expect_lp2_ok(3.0f, 0.01f, DENORM, 0.0f, 10, -1e-30f, 1e-30f);
    expect_lp2_error(-DENORM, -DENORM, 0.0f, IMUQ_ERR_RANGE);
}

static void test_bad_robust_lp2_init_huge(void)
{
    expect_lp2_error(3.0f, 4.0f, 0.0f, IMUQ_ERR_RANGE); /* dt > tau */
    expect_lp2_error(3.0f, FLT_MAX, 0.0f, IMUQ_ERR_RANGE);
    expect_lp2_error(3.0f, 0.01f, 1.0e30f, IMUQ_ERR_RANGE);
    expect_lp2_error(3.0f, 0.01f, -FLT_MAX, IMUQ_ERR_RANGE);
    /* huge tau: gains round to 0, output holds */
    expect_lp2_ok(FLT_MAX, 0.01f, 1.0f, 100.0f, 100, 1.0f, 1.0f);
    expect_lp2_ok(1.0e30f, 1.0e29f, 1.0f, 100.0f, 100, 1.0f, 110.0f); /* overshoot < 5 % */
    expect_lp2_ok(3.0f, 0.01f, 9.0e29f, -9.0e29f, 10, -9.1e29f, 9.1e29f);
}

static void test_bad_robust_lp2_init_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_lp2_init_f32(NULL, 3.0f, 0.01f, 0.0f));
}

/* ---- lp2_step --------------------------------------------------------------------------------- */
/* After some history, x is ignored: state and output unchanged */
static void expect_lp2_ignored(float x)
{
    imuq_robust_lp2_f32_t lp;
    imuq_robust_lp2_f32_t before;
    float y;
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_lp2_init_f32(&lp, 0.5f, 0.01f, 1.0f));
    for (i = 0; i < 10; ++i) {
        (void)imuq_robust_lp2_step_f32(&lp, 3.0f);
    }
    memcpy(&before, &lp, sizeof lp);
    y = imuq_robust_lp2_step_f32(&lp, x);
    TEST_ASSERT_EQUAL_MEMORY(&before, &lp, sizeof lp);
    TEST_ASSERT_FLOAT_WITHIN(0.0, before.y, y);
}

static void test_bad_robust_lp2_step_nan(void)
{
    expect_lp2_ignored(NAN);
    expect_lp2_ignored(-NAN);
}

static void test_bad_robust_lp2_step_inf(void)
{
    expect_lp2_ignored(INFINITY);
    expect_lp2_ignored(-INFINITY);
}

static void test_bad_robust_lp2_step_zero(void)
{
    expect_lp2_ok(0.1f, 0.01f, 1.0f, 0.0f, 1000, -1e-3f, 1e-3f);
    expect_lp2_ok(0.1f, 0.01f, 1.0f, -0.0f, 1000, -1e-3f, 1e-3f);
}

static void test_bad_robust_lp2_step_denormal(void)
{
    expect_lp2_ok(0.1f, 0.01f, 1.0f, DENORM, 1000, -1e-3f, 1e-3f);
    expect_lp2_ok(0.1f, 0.01f, DENORM, DENORM, 100, -1e-30f, 1e-30f);
}

static void test_bad_robust_lp2_step_huge(void)
{
    expect_lp2_ignored(1.0e30f);
    expect_lp2_ignored(-FLT_MAX);
    /* just below: accepted, and alternating full-scale steps stay finite */
    {
        imuq_robust_lp2_f32_t lp;
        int i;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_lp2_init_f32(&lp, 0.05f, 0.05f, -9.9e29f));
        for (i = 0; i < 1000; ++i) {
            const float y = imuq_robust_lp2_step_f32(&lp, (i & 8) != 0 ? 9.9e29f : -9.9e29f);
            TEST_ASSERT_TRUE(isfinite(y) && fabsf(y) < 2.0e30f);
        }
    }
}

static void test_bad_robust_lp2_step_null(void)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_robust_lp2_step_f32(NULL, 1.0f));
}

/* ======================= robust_q30.h ========================================================== */


static void ready_q(imuq_robust_q30_t *f)
{
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(f, &imuq_robust_default_params_q30));
    for (i = 0; i < 200; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(f, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    }
}

static void expect_config_q(imuq_robust_config_q30_t c)
{
    imuq_robust_params_q30_t par_q30;
    imuq_robust_q30_t f;
    memset(&f, 0x5A, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_q30(&f, &par_q30, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_q30(&f, k_gyr_q, k_acc_q, DT_Q32));
}

static void expect_config_ok_q(imuq_robust_config_q30_t c)
{
    imuq_robust_params_q30_t par_q30;
    imuq_robust_q30_t f;
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&f, &par_q30, &c));
    for (i = 0; i < 300; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                              imuq_robust_update_marg_q30(&f, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    }
    assert_unit_q(imuq_robust_get_quat_q30(&f));
}

static void test_bad_robust_q30_init_zero(void)
{
    imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
    c.rest_min_s_q16 = 0;
    c.bias_max_rad_s_q25 = 0;
    c.jerk_hold_s_q16 = 0;
    c.mag_latency_s_q16 = 0;
    c.init_s_q16 = 0;
    c.bias_sigma_init_rad_s_q25 = 0;
    c.bias_sigma_motion_rad_s_q25 = 0;
    c.bias_acc_m_s2_q16 = 0;
    c.gyro_range_rad_s_q25 = 0;
    c.clip_recover_s_q16 = 0;
    expect_config_ok_q(c);
    c = imuq_robust_default_config_q30;
    c.tau_acc_s_q16 = 0;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.rest_gyr_rad_s_q25 = 0;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.bias_sigma_rest_rad_s_q25 = 0;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.bias_forget_s_q16 = 0;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.mag_norm_rel_q30 = 0;
    expect_config_q(c);
}

static void test_bad_robust_q30_init_huge(void)
{
    imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
    c.tau_acc_s_q16 = INT32_MAX;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.mag_latency_s_q16 = INT32_MIN;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.tau_mag_ref_s_q16 = INT32_MIN;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.mag_dip_rad_q29 = INT32_MAX;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.bias_forget_s_q16 = INT32_MAX;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.gyro_range_rad_s_q25 = INT32_MIN;
    expect_config_q(c);
    c = imuq_robust_default_config_q30; /* INT32_MAX: 64 rad/s - 1 LSB, a valid full scale */
    c.gyro_range_rad_s_q25 = INT32_MAX;
    expect_config_ok_q(c);
    c = imuq_robust_default_config_q30;
    c.bias_sigma_motion_rad_s_q25 = INT32_MAX;
    expect_config_q(c);
    c = imuq_robust_default_config_q30;
    c.earth = (imuq_earth_frame_t)9;
    expect_config_q(c);
}

static void test_bad_robust_q30_init_dt(void)
{
    imuq_robust_params_q30_t par_q30;
    imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
    c.dt_max_s_uq32 = 0u;
    expect_config_q(c);
    c = imuq_robust_default_config_q30; /* tau_acc too short for dt_max (x > 0.25) */
    c.tau_acc_s_q16 = 3277;
    expect_config_q(c);
    c = imuq_robust_default_config_q30; /* the largest dt_max (1 s - 1 LSB) with tau_acc 3 s */
    c.dt_max_s_uq32 = UINT32_MAX;
    expect_config_ok_q(c);
    c.dt_max_s_uq32 = 1u; /* the smallest */
    {
        imuq_robust_q30_t f;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&f, &par_q30, &c));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&f, k_gyr_q, k_acc_q, 1u));
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_update_imu_q30(&f, k_gyr_q, k_acc_q, 2u));
    }
}

static void test_bad_robust_q30_init_null(void)
{
    imuq_robust_params_q30_t par_q30;
    imuq_robust_q30_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_q30(NULL, &imuq_robust_default_params_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, robust_init_cfg_q30(&f, &par_q30, NULL));
    /* params_init(NULL par) and init(NULL par); a par left by params_init(par, NULL) is refused */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_params_init_q30(NULL, &imuq_robust_default_config_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&f, &imuq_robust_default_params_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_q30(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_q30(&f));
    par_q30 = imuq_robust_default_params_q30;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_params_init_q30(&par_q30, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_robust_init_q30(&f, &par_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_q30(&f));
}

static void test_bad_robust_q30_reset_null(void)
{
    imuq_robust_q30_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_reset_q30(NULL));
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_q30(&f));
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_reset_q30(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_flags_q30(&f));
}

static void expect_flags_q(const imuq_robust_q30_t *f, uint32_t set, uint32_t clear)
{
    const uint32_t fl = imuq_robust_get_flags_q30(f);
    TEST_ASSERT_EQUAL_HEX(set, fl & set);
    TEST_ASSERT_EQUAL_HEX(0u, fl & clear);
}

static void test_bad_robust_q30_update_zero(void)
{
    imuq_robust_q30_t f;
    const imuq_vec3_q25_t g0 = {0, 0, 0};
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&f, k_gyr_q, k_zero_q, DT_Q32));
    expect_flags_q(&f, IMUQ_ROBUST_FLAG_INITIALISED | IMUQ_ROBUST_FLAG_GYRO_ONLY,
                   IMUQ_ROBUST_FLAG_REJECTED);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&f, k_gyr_q, v16(255, 0, 0),
                                                               k_mag_q, DT_Q32)); /* < 1/256 */
    expect_flags_q(&f, IMUQ_ROBUST_FLAG_GYRO_ONLY, IMUQ_ROBUST_FLAG_REJECTED);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&f, k_gyr_q, k_acc_q, k_zero_q, DT_Q32));
    expect_flags_q(&f, IMUQ_ROBUST_FLAG_IMU_ONLY, IMUQ_ROBUST_FLAG_GYRO_ONLY);
    /* a field along the estimate's vertical (R(q)^T up, 40 units): IMU update */
    {
        const imuq_quat_q30_t q = imuq_robust_get_quat_q30(&f);
        const double s = 40.0 * 65536.0 / (1073741824.0 * 1073741824.0);
        const double w = (double)q.w;
        const double x = (double)q.x;
        const double y = (double)q.y;
        const double z = (double)q.z;
        const imuq_vec3_q16_t m = v16((int32_t)(2.0 * (x * z - w * y) * s),
                                      (int32_t)(2.0 * (y * z + w * x) * s),
                                      (int32_t)((w * w - x * x - y * y + z * z) * s));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&f, g0, k_acc_q, m, DT_Q32));
    }
    expect_flags_q(&f, IMUQ_ROBUST_FLAG_IMU_ONLY, IMUQ_ROBUST_FLAG_GYRO_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&f, g0, k_acc_q, k_mag_q, DT_Q32));
    expect_flags_q(&f, IMUQ_ROBUST_FLAG_INITIALISED,
                   IMUQ_ROBUST_FLAG_IMU_ONLY | IMUQ_ROBUST_FLAG_GYRO_ONLY);
    assert_unit_q(imuq_robust_get_quat_q30(&f));
}

static void test_bad_robust_q30_update_huge(void)
{
    imuq_robust_q30_t f;
    const imuq_vec3_q25_t gmax = {INT32_MAX, INT32_MIN, INT32_MAX};
    const imuq_vec3_q25_t gmin = {INT32_MIN, INT32_MIN, INT32_MIN};
    int i;
    ready_q(&f);
    for (i = 0; i < 100; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(
                                           &f, gmax, v16(INT32_MIN, INT32_MAX, INT32_MIN),
                                           v16(INT32_MAX, INT32_MIN, INT32_MAX), DT_Q32));
        assert_unit_q(imuq_robust_get_quat_q30(&f));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(
                                           &f, gmin, v16(INT32_MAX, INT32_MAX, INT32_MAX), DT_Q32));
        assert_unit_q(imuq_robust_get_quat_q30(&f));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(
                                           &f, k_gyr_q, k_acc_q, v16(INT32_MIN, INT32_MIN, INT32_MIN),
                                           DT_Q32));
        assert_unit_q(imuq_robust_get_quat_q30(&f));
    }
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_rejected_q30(&f));
    /* the largest dt at the largest rate */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&f, gmax, k_acc_q, 0x80000000u));
    assert_unit_q(imuq_robust_get_quat_q30(&f));
}

static void test_bad_robust_q30_update_dt(void)
{
    imuq_robust_q30_t f;
    imuq_robust_q30_t before;
    imuq_robust_q30_t e;
    const imuq_dt_q32_t bad[3] = {0u, 0x80000001u, UINT32_MAX}; /* dt_max = 0.5 s */
    int i;
    int marg;
    ready_q(&f);
    for (i = 0; i < 3; ++i) {
        for (marg = 0; marg < 2; ++marg) {
            imuq_status_t st;
            memcpy(&before, &f, sizeof f);
            st = marg != 0 ? imuq_robust_update_marg_q30(&f, k_gyr_q, k_acc_q, k_mag_q, bad[i])
                           : imuq_robust_update_imu_q30(&f, k_gyr_q, k_acc_q, bad[i]);
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, st);
            memcpy(&e, &before, sizeof e);
            e.rejected = before.rejected + 1u;
            e.flags = (before.flags & IMUQ_ROBUST_FLAG_INITIALISED) | IMUQ_ROBUST_FLAG_REJECTED;
            TEST_ASSERT_EQUAL_MEMORY(&e, &f, sizeof e);
            TEST_ASSERT_EQUAL_UINT(before.rejected + 1u, imuq_robust_get_rejected_q30(&f));
        }
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_robust_update_marg_q30(&f, k_gyr_q, k_acc_q, k_mag_q, 0x80000000u));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&f, k_gyr_q, k_acc_q, 1u));
    assert_unit_q(imuq_robust_get_quat_q30(&f));
}

static void test_bad_robust_q30_update_null(void)
{
    imuq_robust_q30_t f;
    imuq_robust_q30_t before;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_update_imu_q30(NULL, k_gyr_q, k_acc_q, DT_Q32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_robust_update_marg_q30(NULL, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    memset(&f, 0, sizeof f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_robust_update_imu_q30(&f, k_gyr_q, k_acc_q, DT_Q32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_robust_update_marg_q30(&f, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
}

static void test_bad_robust_q30_getters_null(void)
{
    imuq_robust_params_q30_t par_q30;
    const imuq_quat_q30_t id = imuq_quat_identity_q30();
    const imuq_quat_q30_t q = imuq_robust_get_quat_q30(NULL);
    const imuq_vec3_q25_t b = imuq_robust_get_bias_q30(NULL);
    const imuq_vec3_q30_t g = imuq_robust_get_gravity_q30(NULL);
    imuq_robust_q30_t f;
    TEST_ASSERT_EQUAL_MEMORY(&id, &q, sizeof q);
    TEST_ASSERT_EQUAL_INT(0, b.x | b.y | b.z);
    TEST_ASSERT_EQUAL_INT(0, g.x | g.y);
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, g.z);
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_flags_q30(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_rejected_q30(NULL));
    memset(&f, 0x77, sizeof f);
    f.ready = 0u;
    {
        const imuq_quat_q30_t q2 = imuq_robust_get_quat_q30(&f);
        TEST_ASSERT_EQUAL_MEMORY(&id, &q2, sizeof q2);
        TEST_ASSERT_EQUAL_INT(0, imuq_robust_get_bias_q30(&f).x);
        TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_robust_get_gravity_q30(&f).z);
    }
    /* after init, before the first sample: identity in every earth frame */
    {
        imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
        int e;
        for (e = 0; e < 3; ++e) {
            c.earth = e == 0 ? IMUQ_EARTH_ENU : (e == 1 ? IMUQ_EARTH_NED : IMUQ_EARTH_NWU);
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&f, &par_q30, &c));
            {
                const imuq_quat_q30_t q3 = imuq_robust_get_quat_q30(&f);
                TEST_ASSERT_EQUAL_MEMORY(&id, &q3, sizeof q3);
            }
        }
    }
}

static void test_bad_robust_q30_linear_accel_zero(void)
{
    imuq_robust_q30_t f;
    const imuq_vec3_q16_t z = {0, 0, 0};
    const imuq_q16_t g = (imuq_q16_t)(9.80665 * 65536.0 + 0.5);
    imuq_vec3_q16_t s;
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_q30(&f, z, g, &s, NULL));
    {
        const imuq_vec3_q30_t up = imuq_robust_get_gravity_q30(&f);
        TEST_ASSERT_FLOAT_WITHIN(2.0, (double)-imuq_mul_q30(g, up.z), (double)s.z);
    }
    {
        const imuq_vec3_q16_t a = {1000, -2000, 640000};
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_q30(&f, a, 0, &s, NULL));
        TEST_ASSERT_EQUAL_INT(a.x, s.x);
        TEST_ASSERT_EQUAL_INT(a.z, s.z);
    }
}

static void test_bad_robust_q30_linear_accel_huge(void)
{
    imuq_robust_q30_t f;
    const imuq_vec3_q16_t a = {INT32_MIN, INT32_MAX, INT32_MIN};
    imuq_vec3_q16_t s;
    imuq_vec3_q16_t e;
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_q30(&f, a, INT32_MAX, &s, &e));
    /* up.z near 1 at rest: INT32_MIN - INT32_MAX saturates */
    TEST_ASSERT_EQUAL_INT(INT32_MIN, s.z);
    {
        /* INT32_MAX - INT32_MIN up.z, up.z near 1: saturates the other way */
        const imuq_vec3_q16_t a2 = {0, 0, INT32_MAX};
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_q30(&f, a2, INT32_MIN, &s, &e));
        TEST_ASSERT_EQUAL_INT(INT32_MAX, s.z);
    }
}

static void test_bad_robust_q30_linear_accel_null(void)
{
    imuq_robust_q30_t f;
    const imuq_vec3_q16_t a = {0, 0, 642000};
    imuq_vec3_q16_t s = {1, 1, 1};
    imuq_vec3_q16_t e = {1, 1, 1};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_linear_accel_q30(NULL, a, 642000, &s, &e));
    TEST_ASSERT_EQUAL_INT(0, s.x | s.y | s.z | e.x | e.y | e.z);
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_q30(&f, a, 642000, NULL, NULL));
}

static void test_bad_robust_q30_get_euler_null(void)
{
    imuq_euler_q29_t e = {1, 2, 3};
    imuq_robust_q30_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_euler_q30(NULL, &e));
    TEST_ASSERT_EQUAL_INT(0, e.roll | e.pitch | e.yaw);
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_euler_q30(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_euler_q30(&f, &e));
}

static void test_bad_robust_q30_set_quat_zero(void)
{
    imuq_robust_q30_t f;
    imuq_robust_q30_t before;
    const imuq_quat_q30_t zero = {0, 0, 0, 0};
    const imuq_quat_q30_t tiny = {1 << 19, 0, 0, 0}; /* |q|^2 = 2^-22: still accepted */
    const imuq_quat_q30_t too_small = {1 << 9, 1 << 9, 0, 0}; /* |q|^2 = 2^-41 */
    ready_q(&f);
    memcpy(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_set_quat_q30(&f, zero));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_set_quat_q30(&f, too_small));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_q30(&f, tiny));
    {
        const imuq_quat_q30_t q = imuq_robust_get_quat_q30(&f);
        TEST_ASSERT_TRUE(abs((q.w) - (IMUQ_Q30_ONE)) <= 8);
        TEST_ASSERT_TRUE(abs((q.x) - (0)) <= 8);
    }
}

static void test_bad_robust_q30_set_quat_huge(void)
{
    imuq_robust_q30_t f;
    const imuq_quat_q30_t ext = {INT32_MIN, INT32_MIN, INT32_MAX, INT32_MIN};
    ready_q(&f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_q30(&f, ext));
    {
        /* (-1, -1, 1, -1) / 2 up to sign, to within a few LSB */
        const imuq_quat_q30_t q = imuq_robust_get_quat_q30(&f);
        const int32_t h = IMUQ_Q30_ONE / 2;
        const int32_t sg = q.w < 0 ? 1 : -1;
        assert_unit_q(q);
        TEST_ASSERT_TRUE(abs((sg * q.w) - (-h)) <= 8);
        TEST_ASSERT_TRUE(abs((sg * q.x) - (-h)) <= 8);
        TEST_ASSERT_TRUE(abs((sg * q.y) - (h)) <= 8);
        TEST_ASSERT_TRUE(abs((sg * q.z) - (-h)) <= 8);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&f, k_gyr_q, k_acc_q, k_mag_q, DT_Q32));
    assert_unit_q(imuq_robust_get_quat_q30(&f));
}

static void test_bad_robust_q30_set_quat_null(void)
{
    imuq_robust_q30_t f;
    const imuq_quat_q30_t id = imuq_quat_identity_q30();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_set_quat_q30(NULL, id));
    memset(&f, 0, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_set_quat_q30(&f, id));
}

int main(void)
{
    imuq_test_begin("test_bad_robust");
    RUN_TEST(test_bad_robust_init_nan);
    RUN_TEST(test_bad_robust_init_inf);
    RUN_TEST(test_bad_robust_init_zero);
    RUN_TEST(test_bad_robust_init_denormal);
    RUN_TEST(test_bad_robust_init_huge);
    RUN_TEST(test_bad_robust_init_null);
    RUN_TEST(test_bad_robust_reset_null);
    RUN_TEST(test_bad_robust_update_nan);
    RUN_TEST(test_bad_robust_update_inf);
    RUN_TEST(test_bad_robust_update_zero);
    RUN_TEST(test_bad_robust_update_denormal);
    RUN_TEST(test_bad_robust_update_huge);
    RUN_TEST(test_bad_robust_update_null);
    RUN_TEST(test_bad_robust_getters_null);
    RUN_TEST(test_bad_robust_set_quat_nan);
    RUN_TEST(test_bad_robust_set_quat_inf);
    RUN_TEST(test_bad_robust_set_quat_zero);
    RUN_TEST(test_bad_robust_set_quat_denormal);
    RUN_TEST(test_bad_robust_set_quat_huge);
    RUN_TEST(test_bad_robust_set_quat_nonunit);
    RUN_TEST(test_bad_robust_set_quat_null);
    RUN_TEST(test_bad_robust_linear_accel_nan);
    RUN_TEST(test_bad_robust_linear_accel_inf);
    RUN_TEST(test_bad_robust_linear_accel_zero);
    RUN_TEST(test_bad_robust_linear_accel_huge);
    RUN_TEST(test_bad_robust_linear_accel_null);
    RUN_TEST(test_bad_robust_get_euler_null);
    RUN_TEST(test_bad_robust_lp2_init_nan);
    RUN_TEST(test_bad_robust_lp2_init_inf);
    RUN_TEST(test_bad_robust_lp2_init_zero);
    RUN_TEST(test_bad_robust_lp2_init_denormal);
    RUN_TEST(test_bad_robust_lp2_init_huge);
    RUN_TEST(test_bad_robust_lp2_init_null);
    RUN_TEST(test_bad_robust_lp2_step_nan);
    RUN_TEST(test_bad_robust_lp2_step_inf);
    RUN_TEST(test_bad_robust_lp2_step_zero);
    RUN_TEST(test_bad_robust_lp2_step_denormal);
    RUN_TEST(test_bad_robust_lp2_step_huge);
    RUN_TEST(test_bad_robust_lp2_step_null);
    RUN_TEST(test_bad_robust_q30_init_zero);
    RUN_TEST(test_bad_robust_q30_init_huge);
    RUN_TEST(test_bad_robust_q30_init_dt);
    RUN_TEST(test_bad_robust_q30_init_null);
    RUN_TEST(test_bad_robust_q30_reset_null);
    RUN_TEST(test_bad_robust_q30_update_zero);
    RUN_TEST(test_bad_robust_q30_update_huge);
    RUN_TEST(test_bad_robust_q30_update_dt);
    RUN_TEST(test_bad_robust_q30_update_null);
    RUN_TEST(test_bad_robust_q30_getters_null);
    RUN_TEST(test_bad_robust_q30_linear_accel_zero);
    RUN_TEST(test_bad_robust_q30_linear_accel_huge);
    RUN_TEST(test_bad_robust_q30_linear_accel_null);
    RUN_TEST(test_bad_robust_q30_get_euler_null);
    RUN_TEST(test_bad_robust_q30_set_quat_zero);
    RUN_TEST(test_bad_robust_q30_set_quat_huge);
    RUN_TEST(test_bad_robust_q30_set_quat_null);
    return imuq_test_end();
}
