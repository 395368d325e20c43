/* The integer-only robust filter: agreement with the float32 filter on synthetic motion (6D and
 * 9D, with bias, noise, a magnet and taps), its default config against the float defaults, the
 * bad-input contract, and extreme int32 inputs. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/fixed_conv.h"
#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"
#include "imuq_test.h"
#include "util/robust_init.h"

void setUp(void) {}
void tearDown(void) {}

#define DT 0.0035
#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static imuq_robust_f32_t ff;
static imuq_robust_q30_t fx;

/* angle (rad) between a float and a Q1.30 quaternion, accurate near zero */
static double angle_between(imuq_quat_f32_t a, imuq_quat_q30_t b)
{
    const double s = 1.0 / 1073741824.0;
    const double bw = b.w * s, bx = b.x * s, by = b.y * s, bz = b.z * s;
    /* e = conj(a) (x) b */
    const double aw = (double)a.w, ax = -(double)a.x, ay = -(double)a.y, az = -(double)a.z;
    const double ew = aw * bw - ax * bx - ay * by - az * bz;
    const double ex = aw * bx + ax * bw + ay * bz - az * by;
    const double ey = aw * by - ax * bz + ay * bw + az * bx;
    const double ez = aw * bz + ax * by - ay * bx + az * bw;
    return 2.0 * atan2(sqrt(ex * ex + ey * ey + ez * ez), fabs(ew));
}

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s;
}

static double unoise(uint32_t *s)
{
    return (double)(lcg(s) >> 8) / 8388608.0 - 1.0;
}

/* Synthetic 9D run: sensor readings made in double from a rotating truth (integrated with the
 * exact exponential), bias, noise, a magnet from 40 s to 55 s, taps from 60 s; both filters
 * get the same (rounded) samples. Returns the max angle between them after 2 s. */
static double agreement_run(bool six_d, double seconds)
{
    double q[4] = {1.0, 0.0, 0.0, 0.0};
    uint32_t rng = 99u;
    double worst = 0.0;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&ff, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&fx, &imuq_robust_default_params_q30));
    const long n = (long)(seconds / DT);
    for (long k = 0; k < n; ++k) {
        const double t = (double)k * DT;
        const double amp = t < 20.0 ? 0.0 : 1.0; /* 20 s rest, then motion */
        const double w[3] = {amp * 2.0 * sin(1.1 * t), amp * 1.5 * sin(0.6 * t + 1.0),
                             amp * 2.5 * cos(0.8 * t)};
        /* advance the truth */
        const double h[3] = {0.5 * DT * w[0], 0.5 * DT * w[1], 0.5 * DT * w[2]};
        const double an = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        const double sc = an > 1e-15 ? sin(an) / an : 1.0;
        const double dq[4] = {cos(an), sc * h[0], sc * h[1], sc * h[2]};
        const double q0[4] = {q[0], q[1], q[2], q[3]};
        q[0] = q0[0] * dq[0] - q0[1] * dq[1] - q0[2] * dq[2] - q0[3] * dq[3];
        q[1] = q0[0] * dq[1] + q0[1] * dq[0] + q0[2] * dq[3] - q0[3] * dq[2];
        q[2] = q0[0] * dq[2] - q0[1] * dq[3] + q0[2] * dq[0] + q0[3] * dq[1];
        q[3] = q0[0] * dq[3] + q0[1] * dq[2] - q0[2] * dq[1] + q0[3] * dq[0];
        /* R(q)^T applied to earth vectors: rows of R(q) */
        const double r00 = 1 - 2 * (q[2] * q[2] + q[3] * q[3]), r01 = 2 * (q[1] * q[2] - q[0] * q[3]);
        const double r02 = 2 * (q[1] * q[3] + q[0] * q[2]), r10 = 2 * (q[1] * q[2] + q[0] * q[3]);
        const double r11 = 1 - 2 * (q[1] * q[1] + q[3] * q[3]), r12 = 2 * (q[2] * q[3] - q[0] * q[1]);
        const double r20 = 2 * (q[1] * q[3] - q[0] * q[2]), r21 = 2 * (q[2] * q[3] + q[0] * q[1]);
        const double r22 = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);
        const double lin = t > 30.0 && t < 35.0 ? 3.0 * sin(3.0 * t) : 0.0;
        const double fe[3] = {lin, 0.5 * lin, 9.81};
        const double magnet = t > 40.0 && t < 55.0 ? 1.0 : 0.0;
        const double me[3] = {magnet * 15.0, 20.0 + magnet * 10.0, -40.0 - magnet * 20.0};
        double tap = 0.0;
        if (t > 60.0 && (k % 143) < 2) {
            tap = 150.0;
        }
        imuq_vec3_f32_t g, a, m;
        g.x = (float)(w[0] + 0.004 + 0.002 * unoise(&rng));
        g.y = (float)(w[1] - 0.003 + 0.002 * unoise(&rng));
        g.z = (float)(w[2] + 0.005 + 0.002 * unoise(&rng));
        a.x = (float)(r00 * fe[0] + r10 * fe[1] + r20 * fe[2] + 0.02 * unoise(&rng) + tap);
        a.y = (float)(r01 * fe[0] + r11 * fe[1] + r21 * fe[2] + 0.02 * unoise(&rng));
        a.z = (float)(r02 * fe[0] + r12 * fe[1] + r22 * fe[2] + 0.02 * unoise(&rng));
        m.x = (float)(r00 * me[0] + r10 * me[1] + r20 * me[2] + 0.1 * unoise(&rng));
        m.y = (float)(r01 * me[0] + r11 * me[1] + r21 * me[2] + 0.1 * unoise(&rng));
        m.z = (float)(r02 * me[0] + r12 * me[1] + r22 * me[2] + 0.1 * unoise(&rng));
        /* the float filter gets exactly the values the fixed one can represent */
        const imuq_vec3_q25_t gq = imuq_vec3_q25_from_f32(g);
        const imuq_vec3_q16_t aq = imuq_vec3_q16_from_f32(a);
        const imuq_vec3_q16_t mq = imuq_vec3_q16_from_f32(m);
        const imuq_dt_q32_t dq32 = imuq_dt_q32_from_f32((float)DT);
        g = imuq_vec3_q25_to_f32(gq);
        a = imuq_vec3_q16_to_f32(aq);
        m = imuq_vec3_q16_to_f32(mq);
        if (six_d) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&ff, g, a, (float)DT));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&fx, gq, aq, dq32));
        } else {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&ff, g, a, m, (float)DT));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, gq, aq, mq, dq32));
        }
        if (t >= 2.0) {
            const double d = angle_between(imuq_robust_get_quat_f32(&ff), imuq_robust_get_quat_q30(&fx));
            if (d > worst) {
                worst = d;
            }
        }
    }
    return worst / DEG;
}

/* A start in motion: rotation and a 1.9 / 3.0 / 3.8 m/s^2 Lissajous translation from the first
 * sample, clean field (the case where a dip reference frozen at start-up rejected the field).
 * Returns the largest fixed-float angle after 2 s (deg); *rejected: fraction of the samples
 * after 1 s in which the fixed filter rejected the field. */
static double moving_start_run(double seconds, double *rejected)
{
    double q[4] = {0.9659258, 0.0, 0.2588190, 0.0}; /* pitched 30 deg */
    uint32_t rng = 7u;
    double worst = 0.0;
    long rej = 0, counted = 0;
    static const double amp[3] = {0.4, 0.3, 0.15};
    static const double hz[3] = {0.35, 0.5, 0.8};
    static const double ph[3] = {0.0, 0.4, 1.1};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&ff, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&fx, &imuq_robust_default_params_q30));
    const long n = (long)(seconds / DT);
    for (long k = 0; k < n; ++k) {
        const double t = (double)k * DT;
        const double w[3] = {0.8 * cos(1.45 * t), 0.45 * cos(1.07 * t + 0.6),
                             0.07 + 0.5 * cos(0.28 * t)};
        const double h[3] = {0.5 * DT * w[0], 0.5 * DT * w[1], 0.5 * DT * w[2]};
        const double an = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        const double sc = an > 1e-15 ? sin(an) / an : 1.0;
        const double dq[4] = {cos(an), sc * h[0], sc * h[1], sc * h[2]};
        const double q0[4] = {q[0], q[1], q[2], q[3]};
        q[0] = q0[0] * dq[0] - q0[1] * dq[1] - q0[2] * dq[2] - q0[3] * dq[3];
        q[1] = q0[0] * dq[1] + q0[1] * dq[0] + q0[2] * dq[3] - q0[3] * dq[2];
        q[2] = q0[0] * dq[2] - q0[1] * dq[3] + q0[2] * dq[0] + q0[3] * dq[1];
        q[3] = q0[0] * dq[3] + q0[1] * dq[2] - q0[2] * dq[1] + q0[3] * dq[0];
        const double r00 = 1 - 2 * (q[2] * q[2] + q[3] * q[3]), r01 = 2 * (q[1] * q[2] - q[0] * q[3]);
        const double r02 = 2 * (q[1] * q[3] + q[0] * q[2]), r10 = 2 * (q[1] * q[2] + q[0] * q[3]);
        const double r11 = 1 - 2 * (q[1] * q[1] + q[3] * q[3]), r12 = 2 * (q[2] * q[3] - q[0] * q[1]);
        const double r20 = 2 * (q[1] * q[3] - q[0] * q[2]), r21 = 2 * (q[2] * q[3] + q[0] * q[1]);
        const double r22 = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);
        double fe[3];
        for (int i = 0; i < 3; ++i) {
            const double f = 2.0 * 3.14159265358979323846 * hz[i];
            fe[i] = -amp[i] * f * f * sin(f * t + ph[i]);
        }
        fe[2] += 9.81;
        const double me[3] = {0.0, 22.0, -40.0};
        imuq_vec3_f32_t g, a, m;
        g.x = (float)(w[0] + 0.004 + 0.002 * unoise(&rng));
        g.y = (float)(w[1] - 0.003 + 0.002 * unoise(&rng));
        g.z = (float)(w[2] + 0.005 + 0.002 * unoise(&rng));
        a.x = (float)(r00 * fe[0] + r10 * fe[1] + r20 * fe[2] + 0.02 * unoise(&rng));
        a.y = (float)(r01 * fe[0] + r11 * fe[1] + r21 * fe[2] + 0.02 * unoise(&rng));
        a.z = (float)(r02 * fe[0] + r12 * fe[1] + r22 * fe[2] + 0.02 * unoise(&rng));
        m.x = (float)(r00 * me[0] + r10 * me[1] + r20 * me[2] + 0.1 * unoise(&rng));
        m.y = (float)(r01 * me[0] + r11 * me[1] + r21 * me[2] + 0.1 * unoise(&rng));
        m.z = (float)(r02 * me[0] + r12 * me[1] + r22 * me[2] + 0.1 * unoise(&rng));
        const imuq_vec3_q25_t gq = imuq_vec3_q25_from_f32(g);
        const imuq_vec3_q16_t aq = imuq_vec3_q16_from_f32(a);
        const imuq_vec3_q16_t mq = imuq_vec3_q16_from_f32(m);
        const imuq_dt_q32_t dq32 = imuq_dt_q32_from_f32((float)DT);
        g = imuq_vec3_q25_to_f32(gq);
        a = imuq_vec3_q16_to_f32(aq);
        m = imuq_vec3_q16_to_f32(mq);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&ff, g, a, m, (float)DT));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, gq, aq, mq, dq32));
        if (t >= 1.0) {
            counted++;
            if (imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_MAG_REJECTED) {
                rej++;
            }
        }
        if (t >= 2.0) {
            const double d = angle_between(imuq_robust_get_quat_f32(&ff), imuq_robust_get_quat_q30(&fx));
            if (d > worst) {
                worst = d;
            }
        }
    }
    *rejected = (double)rej / (double)counted;
    return worst / DEG;
}

static void test_agreement_MovingStartWithTranslation_FixedAgreesAndKeepsTheField(void)
{
    double rejected;
    const double worst = moving_start_run(30.0, &rejected);
    imuq_test_printf("    moving start: max |fixed - float| after 2 s %.5f deg; field rejected "
                     "in %.1f %% of the samples\n", worst, 100.0 * rejected);
    TEST_ASSERT_TRUE(worst < 0.01);
    TEST_ASSERT_TRUE(rejected < 0.1);
}

static void test_agreement_Marg_FixedWithin0p01DegOfFloat(void)
{
    const double worst = agreement_run(false, 80.0);
    imuq_test_printf("    9D: max |fixed - float| after 2 s: %.5f deg\n", worst);
    TEST_ASSERT_TRUE(worst < 0.01);
    /* and the flags the scenario provokes agree at the end of the run */
    const uint32_t mask = IMUQ_ROBUST_FLAG_INITIALISED | IMUQ_ROBUST_FLAG_AT_REST;
    TEST_ASSERT_EQUAL_HEX(imuq_robust_get_flags_f32(&ff) & mask, imuq_robust_get_flags_q30(&fx) & mask);
}

static void test_agreement_Imu_FixedWithin0p01DegOfFloat(void)
{
    const double worst = agreement_run(true, 80.0);
    imuq_test_printf("    6D: max |fixed - float| after 2 s: %.5f deg\n", worst);
    TEST_ASSERT_TRUE(worst < 0.01);
}

static void test_agreement_BiasMatchesFloat(void)
{
    (void)agreement_run(true, 19.0); /* rest only: bias learned */
    const imuq_vec3_f32_t bf = imuq_robust_get_bias_f32(&ff);
    const imuq_vec3_f32_t bq = imuq_vec3_q25_to_f32(imuq_robust_get_bias_q30(&fx));
    TEST_ASSERT_FLOAT_WITHIN(5e-5, 0.004, (double)bf.x); /* noise +-0.002 rad/s */
    TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)bf.x, (double)bq.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)bf.y, (double)bq.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)bf.z, (double)bq.z);
    TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_BIAS_LEARNING);
}

static void test_config_DefaultsEqualFloatDefaults(void)
{
    const imuq_robust_config_f32_t *f = &imuq_robust_default_config_f32;
    const imuq_robust_config_q30_t *q = &imuq_robust_default_config_q30;
    const double s16 = 65536.0, s25 = 33554432.0, s29 = 536870912.0, s30 = 1073741824.0;
#define NEAR16(F, Q) TEST_ASSERT_FLOAT_WITHIN(0.5, (double)f->F * s16, (double)q->Q)
#define NEAR25(F, Q) TEST_ASSERT_FLOAT_WITHIN(1.0, (double)f->F * s25, (double)q->Q)
    NEAR16(tau_acc_s, tau_acc_s_q16);
    NEAR16(tau_heading_s, tau_heading_s_q16);
    NEAR16(rest_tau_s, rest_tau_s_q16);
    NEAR16(rest_min_s, rest_min_s_q16);
    NEAR25(rest_gyr_rad_s, rest_gyr_rad_s_q25);
    NEAR16(rest_acc_m_s2, rest_acc_m_s2_q16);
    NEAR25(rest_rate_rad_s, rest_rate_rad_s_q25);
    NEAR25(bias_sigma_init_rad_s, bias_sigma_init_rad_s_q25);
    NEAR25(bias_sigma_motion_rad_s, bias_sigma_motion_rad_s_q25);
    NEAR25(bias_sigma_rest_rad_s, bias_sigma_rest_rad_s_q25);
    NEAR16(bias_forget_s, bias_forget_s_q16);
    NEAR16(tau_bias_s, tau_bias_s_q16);
    NEAR25(bias_max_rad_s, bias_max_rad_s_q25);
    NEAR16(bias_acc_m_s2, bias_acc_m_s2_q16);
    TEST_ASSERT_FLOAT_WITHIN(0.5, (double)f->jerk_m_s3 * 256.0, (double)q->jerk_m_s3_q8);
    NEAR16(jerk_hold_s, jerk_hold_s_q16);
    NEAR16(tau_mag_ref_s, tau_mag_ref_s_q16);
    TEST_ASSERT_FLOAT_WITHIN(4.0, (double)f->mag_norm_rel * s30, (double)q->mag_norm_rel_q30);
    TEST_ASSERT_FLOAT_WITHIN(2.0, (double)f->mag_dip_rad * s29, (double)q->mag_dip_rad_q29);
    NEAR16(mag_new_field_s, mag_new_field_s_q16);
    NEAR16(mag_new_field_rad, mag_new_field_rad_q16);
    NEAR16(mag_reject_max_s, mag_reject_max_s_q16);
    NEAR16(mag_latency_s, mag_latency_s_q16);
    NEAR25(gyro_range_rad_s, gyro_range_rad_s_q25);
    NEAR16(clip_recover_s, clip_recover_s_q16);
    NEAR16(init_s, init_s_q16);
    TEST_ASSERT_FLOAT_WITHIN(0.5, (double)f->dt_max_s * 4294967296.0, (double)q->dt_max_s_uq32);
#undef NEAR16
#undef NEAR25
    TEST_ASSERT_EQUAL_INT((int)f->earth, (int)q->earth);
}

static void test_config_InvalidFields_Rejected(void)
{
    imuq_robust_params_q30_t par_q30;
    const imuq_robust_config_q30_t d = imuq_robust_default_config_q30;
    /* every int32 field up to dt_max_s_uq32 (a uint32 whose extremes are valid steps) */
    const size_t nf = offsetof(imuq_robust_config_q30_t, dt_max_s_uq32) / sizeof(int32_t);
    const size_t i_range = offsetof(imuq_robust_config_q30_t, gyro_range_rad_s_q25) / sizeof(int32_t);
    const imuq_vec3_q25_t g = {0, 0, 0};
    const imuq_vec3_q16_t a = {0, 0, 9 * 65536};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_q30(NULL, &imuq_robust_default_params_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_q30(&fx, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_q30(&fx, g, a, 1000000u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_params_init_q30(NULL, &d));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, robust_init_cfg_q30(&fx, &par_q30, NULL));
    for (size_t i = 0; i < nf; ++i) {
        const int32_t bad[2] = {INT32_MIN, INT32_MAX};
        for (int b = 0; b < 2; ++b) {
            imuq_robust_config_q30_t c = d;
            if (i == i_range && b == 1) {
                continue; /* INT32_MAX is 64 rad/s - 1 LSB: a valid full scale */
            }
            int32_t f[sizeof c / sizeof(int32_t)];
            memcpy(f, &c, sizeof c);
            f[i] = bad[b];
            memcpy(&c, f, sizeof c);
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_q30(&fx, &par_q30, &c));
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_q30(&fx, g, a, 1000000u));
        }
    }
    /* the low-pass step limit: tau_acc 0.1 s with dt_max 0.5 s is refused */
    imuq_robust_config_q30_t c = d;
    c.tau_acc_s_q16 = 6554;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_q30(&fx, &par_q30, &c));
    c.dt_max_s_uq32 = 42949673u; /* 10 ms: fine */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&fx, &par_q30, &c));
    c = d;
    c.dt_max_s_uq32 = 0u;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_q30(&fx, &par_q30, &c));
    c = d;
    c.gyro_range_rad_s_q25 = -1;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_q30(&fx, &par_q30, &c));
    c = d;
    c.earth = (imuq_earth_frame_t)9;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_q30(&fx, &par_q30, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_update_imu_q30(NULL, g, a, 1000000u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_reset_q30(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_flags_q30(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_rejected_q30(NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_robust_get_quat_q30(NULL).w);
}

static void test_badInput_BadDt_RejectedStateUnchanged(void)
{
    imuq_robust_q30_t before;
    const imuq_vec3_q25_t g = {1000, -2000, 3000};
    const imuq_vec3_q16_t a = {65536, 0, 9 * 65536};
    const imuq_vec3_q16_t m = {20 * 65536, 0, -40 * 65536};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&fx, &imuq_robust_default_params_q30));
    for (int k = 0; k < 500; ++k) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, g, a, m, 15032385u));
    }
    const uint32_t bad[3] = {0u, (uint32_t)(0.5001 * 4294967296.0), UINT32_MAX};
    for (int i = 0; i < 3; ++i) {
        memcpy(&before, &fx, sizeof fx);
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_update_marg_q30(&fx, g, a, m, bad[i]));
        TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_REJECTED);
        TEST_ASSERT_EQUAL_UINT((unsigned)i + 1u, imuq_robust_get_rejected_q30(&fx));
        before.flags = fx.flags;
        before.rejected = fx.rejected;
        TEST_ASSERT_EQUAL_MEMORY(&before, &fx, sizeof fx);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, g, a, m, 15032385u));
    TEST_ASSERT_FALSE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_REJECTED);
}

static void test_badInput_ZeroAccAndBadMag_Fallbacks(void)
{
    const imuq_vec3_q25_t g = {0, 0, IMUQ_RATE_Q25_ONE};
    const imuq_vec3_q16_t zero = {0, 0, 0};
    const imuq_vec3_q16_t a = {0, 0, 9 * 65536};
    const imuq_vec3_q16_t vert = {0, 0, -40 * 65536};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&fx, &imuq_robust_default_params_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, g, a, zero, 42949673u));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_IMU_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, g, a, vert, 42949673u));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_IMU_ONLY);
    const imuq_quat_q30_t q0 = imuq_robust_get_quat_q30(&fx);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_q30(&fx, g, zero, zero, 42949673u));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_GYRO_ONLY);
    const imuq_quat_q30_t q1 = imuq_robust_get_quat_q30(&fx);
    /* turned by 1 rad/s x 10 ms about z */
    const imuq_quat_f32_t f0 = imuq_quat_q30_to_f32(q0);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.01, angle_between(f0, q1));
}

static void test_badInput_ExtremeIntegers_QuaternionStaysUnit(void)
{
    uint32_t r = 3u;
    const int32_t specials[6] = {0, 1, -1, INT32_MAX, INT32_MIN, 65536};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&fx, &imuq_robust_default_params_q30));
    for (long k = 0; k < 100000L; ++k) {
        int32_t v[9];
        for (int i = 0; i < 9; ++i) {
            lcg(&r);
            v[i] = (r >> 29) == 0u ? specials[(r >> 8) % 6u] : (int32_t)(lcg(&r) >> ((r >> 3) & 31u)) * ((r & 1u) ? 1 : -1);
        }
        const imuq_vec3_q25_t g = {v[0], v[1], v[2]};
        const imuq_vec3_q16_t a = {v[3], v[4], v[5]};
        const imuq_vec3_q16_t m = {v[6], v[7], v[8]};
        uint32_t dt = lcg(&r) >> (1u + ((r >> 5) & 15u));
        if ((r & 0x700u) == 0u) {
            dt = (r & 0x800u) ? 0u : UINT32_MAX; /* rejected */
        }
        (void)((k & 1) ? imuq_robust_update_marg_q30(&fx, g, a, m, dt)
                       : imuq_robust_update_imu_q30(&fx, g, a, dt));
        const imuq_quat_q30_t q = imuq_robust_get_quat_q30(&fx);
        const double s = 1.0 / 1073741824.0;
        const double n = sqrt((double)q.w * q.w + (double)q.x * q.x + (double)q.y * q.y + (double)q.z * q.z) * s;
        if (!(fabs(n - 1.0) < 1e-8)) {
            imuq_test_printf("    sample %ld: |q| = %.10f\n", k, n);
            TEST_FAIL_MESSAGE("non-unit quaternion");
            return;
        }
    }
    TEST_ASSERT_TRUE(imuq_robust_get_rejected_q30(&fx) > 0u);
}

/* The flash constant is params_init of the default config, field for field (a changed default
 * without `make robust-params` fails here). */
static void test_params_DefaultConstant_EqualsParamsInit(void)
{
    imuq_robust_params_q30_t p;
    memset(&p, 0xA5, sizeof p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_params_init_q30(&p, &imuq_robust_default_config_q30));
    TEST_ASSERT_EQUAL_MEMORY(&imuq_robust_default_params_q30, &p, sizeof p);
}

/* Params from a failed params_init are refused by init (the filter stays unusable); a filter
 * on the flash constant runs exactly as one on its own copy. */
static void test_params_InvalidRefused_SharedSameAsOwnCopy(void)
{
    imuq_robust_params_q30_t p = imuq_robust_default_params_q30;
    imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
    imuq_robust_q30_t f1, f2;
    const imuq_vec3_q25_t g = {3355443, -1677722, 838861}; /* 0.1, -0.05, 0.025 rad/s */
    const imuq_vec3_q16_t a = {65536, -32768, 9 * 65536};
    const imuq_vec3_q16_t m = {20 * 65536, 5 * 65536, -40 * 65536};
    c.tau_acc_s_q16 = 0;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_robust_params_init_q30(&p, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_robust_init_q30(&f1, &p));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_q30(&f1, g, a, 15032385u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_q30(&f1));
    p = imuq_robust_default_params_q30;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&f1, &imuq_robust_default_params_q30));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&f2, &p));
    for (int k = 0; k < 3000; ++k) {
        (void)imuq_robust_update_marg_q30(&f1, g, a, m, 15032385u); /* 3.5 ms */
        (void)imuq_robust_update_marg_q30(&f2, g, a, m, 15032385u);
    }
    const imuq_quat_q30_t q1 = imuq_robust_get_quat_q30(&f1);
    const imuq_quat_q30_t q2 = imuq_robust_get_quat_q30(&f2);
    TEST_ASSERT_EQUAL_MEMORY(&q1, &q2, sizeof q1);
    TEST_ASSERT_TRUE(q1.w != IMUQ_Q30_ONE);
}

static void test_reset_ForgetsEverything(void)
{
    imuq_robust_q30_t fresh;
    memset(&fresh, 0, sizeof fresh); /* the padding of a 64-bit host (fx is static: zeroed) */
    (void)agreement_run(false, 5.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_reset_q30(&fx));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_q30(&fresh, &imuq_robust_default_params_q30));
    TEST_ASSERT_EQUAL_MEMORY(&fresh, &fx, sizeof fx);
}

static void test_setQuat_EveryEarthFrame_GetQuatReturnsItAndEulerGravityAgreeWithFloat(void)
{
    imuq_robust_params_q30_t par_q30;
    imuq_robust_params_f32_t par_f32;
    const imuq_earth_frame_t frames[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};
    const imuq_quat_f32_t qf = {0.8775826f, 0.2397128f, -0.3595692f, 0.1917702f};
    const imuq_quat_q30_t qq = imuq_quat_q30_from_f32(qf);
    for (int e = 0; e < 3; ++e) {
        imuq_robust_config_f32_t cf = imuq_robust_default_config_f32;
        imuq_robust_config_q30_t cq = imuq_robust_default_config_q30;
        cf.earth = frames[e];
        cq.earth = frames[e];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&ff, &par_f32, &cf));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&fx, &par_q30, &cq));
        /* before the first sample: identity in every frame (issue 14, finding 5) */
        TEST_ASSERT_EQUAL_INT(IMUQ_Q30_ONE, imuq_robust_get_quat_q30(&fx).w);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_f32(&ff, qf));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_q30(&fx, qq));
        TEST_ASSERT_TRUE(angle_between(qf, imuq_robust_get_quat_q30(&fx)) < 1e-6);
        TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_INITIALISED);
        {
            imuq_euler_f32_t ef;
            imuq_euler_q29_t eq;
            const imuq_vec3_f32_t gf = imuq_robust_get_gravity_f32(&ff);
            const imuq_vec3_q30_t gq = imuq_robust_get_gravity_q30(&fx);
            const double s29 = 1.0 / 536870912.0, s30 = 1.0 / 1073741824.0;
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_euler_f32(&ff, &ef));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_euler_q30(&fx, &eq));
            TEST_ASSERT_FLOAT_WITHIN(1e-5, (double)ef.roll, eq.roll * s29);
            TEST_ASSERT_FLOAT_WITHIN(1e-5, (double)ef.pitch, eq.pitch * s29);
            TEST_ASSERT_FLOAT_WITHIN(1e-5, (double)ef.yaw, eq.yaw * s29);
            TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)gf.x, gq.x * s30);
            TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)gf.y, gq.y * s30);
            TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)gf.z, gq.z * s30);
        }
        /* and the estimate continues from there: a sensor at rest in that orientation */
        for (int k = 0; k < 300; ++k) {
            const imuq_vec3_q25_t g = {0, 0, 0};
            const imuq_vec3_q30_t up = imuq_robust_get_gravity_q30(&fx);
            const imuq_vec3_q16_t a = {(int32_t)(up.x / 16384 * 10), (int32_t)(up.y / 16384 * 10),
                                       (int32_t)(up.z / 16384 * 10)};
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&fx, g, a, 15032385u));
        }
        TEST_ASSERT_TRUE(angle_between(qf, imuq_robust_get_quat_q30(&fx)) < 0.01 * DEG);
    }
}

static void test_clipping_GyroAtFullScale_FlaggedThenFastRecovery(void)
{
    imuq_robust_params_q30_t par_q30;
    imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
    const imuq_vec3_q16_t a = {0, 0, (int32_t)(9.81 * 65536)};
    const imuq_vec3_q25_t still = {0, 0, 0};
    const imuq_vec3_q25_t clipped = {(int32_t)(0.99 * 10.0 * 33554432.0), 0, 0};
    c.gyro_range_rad_s_q25 = (int32_t)(10.0 * 33554432.0); /* 10 rad/s full scale */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_q30(&fx, &par_q30, &c));
    for (int k = 0; k < 1500; ++k) { /* 5 s at rest */
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&fx, still, a, 15032385u));
    }
    TEST_ASSERT_FALSE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_GYRO_CLIPPED);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&fx, clipped, a, 15032385u));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_GYRO_CLIPPED);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&fx, still, a, 15032385u));
    {
        const uint32_t fl = imuq_robust_get_flags_q30(&fx);
        TEST_ASSERT_FALSE(fl & IMUQ_ROBUST_FLAG_GYRO_CLIPPED);
        TEST_ASSERT_TRUE(fl & IMUQ_ROBUST_FLAG_CLIP_RECOVERY);
    }
    for (int k = 0; k < 700; ++k) { /* past clip_recover_s = 2 s */
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_q30(&fx, still, a, 15032385u));
    }
    TEST_ASSERT_FALSE(imuq_robust_get_flags_q30(&fx) & IMUQ_ROBUST_FLAG_CLIP_RECOVERY);
}

int main(void)
{
    imuq_test_begin("test_robust_q30");
    RUN_TEST(test_params_DefaultConstant_EqualsParamsInit);
    RUN_TEST(test_params_InvalidRefused_SharedSameAsOwnCopy);
    RUN_TEST(test_agreement_Marg_FixedWithin0p01DegOfFloat);
    RUN_TEST(test_agreement_Imu_FixedWithin0p01DegOfFloat);
    RUN_TEST(test_agreement_BiasMatchesFloat);
    RUN_TEST(test_agreement_MovingStartWithTranslation_FixedAgreesAndKeepsTheField);
    RUN_TEST(test_config_DefaultsEqualFloatDefaults);
    RUN_TEST(test_config_InvalidFields_Rejected);
    RUN_TEST(test_badInput_BadDt_RejectedStateUnchanged);
    RUN_TEST(test_badInput_ZeroAccAndBadMag_Fallbacks);
    RUN_TEST(test_badInput_ExtremeIntegers_QuaternionStaysUnit);
    RUN_TEST(test_reset_ForgetsEverything);
    RUN_TEST(test_setQuat_EveryEarthFrame_GetQuatReturnsItAndEulerGravityAgreeWithFloat);
    RUN_TEST(test_clipping_GyroAtFullScale_FlaggedThenFastRecovery);
    return imuq_test_end();
}
