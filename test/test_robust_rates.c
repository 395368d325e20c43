/* The robust filter's rate invariance (issue 13): the host simulator's built-in scenario (20 s:
 * 2 s rest, then combined rotation and translation, noise, bias, int16 quantisation, a 50 uT
 * field) played at 25, 50, 100, 200, 400 and 1000 Hz through one default configuration. Every
 * gain, gate and hold of the filter is in continuous time, so the 9D error after warm-up must
 * be the same at every rate: within 0.3 deg of the 200 Hz figure from 50 Hz up, within 1 deg
 * at 25 Hz. Host suite (links host_sim's scenario). */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "imuq/robust_f32.h"
#include "imuq_test.h"
#include "sim/scenario.h"

void setUp(void) {}
void tearDown(void) {}

#define WARMUP_S 2.0

/* rms angle (deg) between estimate and truth over the samples after WARMUP_S */
static double scenario_rms(double rate_hz, bool marg)
{
    imuq_scenario_config_t sc = imuq_scenario_default_config();
    imuq_scenario_t s;
    imuq_scenario_sample_t x;
    imuq_robust_f32_t f;
    double sum = 0.0;
    long n = 0;
    sc.rate_hz = rate_hz;
    TEST_ASSERT_EQUAL_INT(0, imuq_scenario_init(&s, &sc));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&f, &imuq_robust_default_params_f32));
    while (imuq_scenario_next(&s, &x) == 1) {
        const imuq_vec3_f32_t g = {x.gyr[0], x.gyr[1], x.gyr[2]};
        const imuq_vec3_f32_t a = {x.acc[0], x.acc[1], x.acc[2]};
        const imuq_vec3_f32_t m = {x.mag[0], x.mag[1], x.mag[2]};
        const float dt = (float)(1.0 / rate_hz);
        const imuq_status_t st = marg ? imuq_robust_update_marg_f32(&f, g, a, m, dt)
                                      : imuq_robust_update_imu_f32(&f, g, a, dt);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, st);
        if (x.t_s >= WARMUP_S) {
            const imuq_quat_f32_t q = imuq_robust_get_quat_f32(&f);
            double d = fabs((double)q.w * x.q[0] + (double)q.x * x.q[1] + (double)q.y * x.q[2] +
                            (double)q.z * x.q[3]);
            d = d > 1.0 ? 1.0 : d;
            const double ang = 2.0 * acos(d) * (180.0 / 3.14159265358979323846);
            sum += ang * ang;
            n++;
        }
    }
    TEST_ASSERT_TRUE(n > 0);
    return sqrt(sum / (double)n);
}

static void test_rates_Scenario9D_SameAccuracyFrom25HzTo1kHz(void)
{
    static const double rates[] = {25.0, 50.0, 100.0, 200.0, 400.0, 1000.0};
    double e[6];
    const double ref = scenario_rms(200.0, true);
    for (int i = 0; i < 6; ++i) {
        e[i] = scenario_rms(rates[i], true);
        imuq_test_printf("    %6.0f Hz: 9D rms after warm-up %.3f deg (200 Hz: %.3f)\n", rates[i], e[i], ref);
    }
    for (int i = 0; i < 6; ++i) {
        TEST_ASSERT_TRUE(isfinite(e[i]));
        if (rates[i] >= 50.0) {
            TEST_ASSERT_FLOAT_WITHIN(0.3, ref, e[i]);
        } else {
            TEST_ASSERT_FLOAT_WITHIN(1.0, ref, e[i]);
        }
    }
}

int main(void)
{
    imuq_test_begin("test_robust_rates");
    RUN_TEST(test_rates_Scenario9D_SameAccuracyFrom25HzTo1kHz);
    return imuq_test_end();
}
