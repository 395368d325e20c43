/* The robust filters (float32 and Q1.30) in every earth frame before their first sample:
 * get_quat must return the identity after init and after reset, as the headers say and as
 * both Madgwick filters do. Issue 14 found (0, .7071, .7071, 0) in NED and
 * (.7071, 0, 0, -.7071) in NWU: the internal ENU identity re-expressed in the output frame.
 * Black-box: only the public API is used. */
#include <math.h>
#include <stdint.h>

#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"
#include "imuq_test.h"
#include "util/robust_init.h"

void setUp(void) {}
void tearDown(void) {}

static const imuq_earth_frame_t frames[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};

/* q and -q are the same rotation: compare |w| with 1 and the vector part with 0. */
static void assert_identity_f32(imuq_quat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, fabs((double)q.w));
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, (double)q.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, (double)q.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, (double)q.z);
}

static void assert_identity_q30(imuq_quat_q30_t q)
{
    const double one = (double)IMUQ_Q30_ONE;
    TEST_ASSERT_FLOAT_WITHIN(4.0 / one, 1.0, fabs((double)q.w / one));
    TEST_ASSERT_FLOAT_WITHIN(4.0 / one, 0.0, (double)q.x / one);
    TEST_ASSERT_FLOAT_WITHIN(4.0 / one, 0.0, (double)q.y / one);
    TEST_ASSERT_FLOAT_WITHIN(4.0 / one, 0.0, (double)q.z / one);
}

static void test_robustF32_GetQuatAfterInitBeforeAnySample_IsIdentityInEveryFrame(void)
{
    imuq_robust_params_f32_t par_f32;
    int i;
    for (i = 0; i < 3; ++i) {
        imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
        imuq_robust_f32_t f;
        cfg.earth = frames[i];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&f, &par_f32, &cfg));
        assert_identity_f32(imuq_robust_get_quat_f32(&f));
    }
}

/* A few level samples move the estimate off its start; reset must bring back the identity. */
static void test_robustF32_GetQuatAfterResetBeforeAnySample_IsIdentityInEveryFrame(void)
{
    imuq_robust_params_f32_t par_f32;
    const imuq_vec3_f32_t gyr = {0.3f, -0.2f, 0.1f};
    const imuq_vec3_f32_t acc = {1.0f, 2.0f, 9.0f};
    int i;
    for (i = 0; i < 3; ++i) {
        imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
        imuq_robust_f32_t f;
        int k;
        cfg.earth = frames[i];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&f, &par_f32, &cfg));
        for (k = 0; k < 50; ++k) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&f, gyr, acc, 0.01f));
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_reset_f32(&f));
        assert_identity_f32(imuq_robust_get_quat_f32(&f));
    }
}

static void test_robustQ30_GetQuatAfterInitBeforeAnySample_IsIdentityInEveryFrame(void)
{
    imuq_robust_params_q30_t par_q30;
    int i;
    for (i = 0; i < 3; ++i) {
        imuq_robust_config_q30_t cfg = imuq_robust_default_config_q30;
        imuq_robust_q30_t f;
        cfg.earth = frames[i];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&f, &par_q30, &cfg));
        assert_identity_q30(imuq_robust_get_quat_q30(&f));
    }
}

static void test_robustQ30_GetQuatAfterResetBeforeAnySample_IsIdentityInEveryFrame(void)
{
    imuq_robust_params_q30_t par_q30;
    /* rad/s in Q6.25, m/s^2 in Q15.16, dt 0.01 s in UQ0.32 */
    imuq_vec3_q25_t gyr;
    imuq_vec3_q16_t acc;
    const imuq_dt_q32_t dt = (imuq_dt_q32_t)42949673u;
    int i;
    gyr.x = (int32_t)(0.3 * 33554432.0);
    gyr.y = (int32_t)(-0.2 * 33554432.0);
    gyr.z = (int32_t)(0.1 * 33554432.0);
    acc.x = (int32_t)(1.0 * 65536.0);
    acc.y = (int32_t)(2.0 * 65536.0);
    acc.z = (int32_t)(9.0 * 65536.0);
    for (i = 0; i < 3; ++i) {
        imuq_robust_config_q30_t cfg = imuq_robust_default_config_q30;
        imuq_robust_q30_t f;
        int k;
        cfg.earth = frames[i];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&f, &par_q30, &cfg));
        for (k = 0; k < 50; ++k) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&f, gyr, acc, dt));
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_reset_q30(&f));
        assert_identity_q30(imuq_robust_get_quat_q30(&f));
    }
}

int main(void)
{
    imuq_test_begin("test_robust_frames");
    RUN_TEST(test_robustF32_GetQuatAfterInitBeforeAnySample_IsIdentityInEveryFrame);
    RUN_TEST(test_robustF32_GetQuatAfterResetBeforeAnySample_IsIdentityInEveryFrame);
    RUN_TEST(test_robustQ30_GetQuatAfterInitBeforeAnySample_IsIdentityInEveryFrame);
    RUN_TEST(test_robustQ30_GetQuatAfterResetBeforeAnySample_IsIdentityInEveryFrame);
    return imuq_test_end();
}
