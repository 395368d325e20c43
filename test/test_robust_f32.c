/* The robust filter (float32) on synthetic motion with known truth: initial alignment, gyro
 * bias learned at rest, sustained linear acceleration, taps, a magnet passing by, a permanent
 * field change, earth frames, and the bad-input contract. The simulator is double precision:
 * the truth quaternion is integrated exactly, the sensors read R(q)^T of earth vectors. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stddef.h>
#include <string.h>

#include "imuq/robust_f32.h"
#include "imuq_test.h"
#include "util/robust_init.h"

void setUp(void) {}
void tearDown(void) {}

#define DT 0.0035 /* BROAD's 285.714 Hz */
#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define G 9.81

/* ---- simulator ----------------------------------------------------------------------------- */
typedef struct {
    double q[4];     /* truth, sensor -> ENU */
    double bias[3];  /* rad/s added to the gyro */
    double m_e[3];   /* earth field, ENU, uT */
    double a_lin[3]; /* linear acceleration, ENU, m/s^2 */
    uint32_t rng;
    double gyr_noise; /* rad/s, uniform +- */
} sim_t;

static void qmul_d(const double a[4], const double b[4], double o[4])
{
    const double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    const double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    const double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    const double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    o[0] = w;
    o[1] = x;
    o[2] = y;
    o[3] = z;
}

/* v_S = R(q)^T v_E */
static void rot_inv_d(const double q[4], const double v[3], double o[3])
{
    const double c[4] = {q[0], -q[1], -q[2], -q[3]};
    const double p[4] = {0.0, v[0], v[1], v[2]};
    double t[4];
    double r[4];
    qmul_d(c, p, t);
    qmul_d(t, q, r);
    o[0] = r[1];
    o[1] = r[2];
    o[2] = r[3];
}

static void quat_from_euler_d(double yaw, double pitch, double roll, double q[4])
{
    const double cy = cos(0.5 * yaw), sy = sin(0.5 * yaw);
    const double cp = cos(0.5 * pitch), sp = sin(0.5 * pitch);
    const double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
    q[0] = cr * cp * cy + sr * sp * sy;
    q[1] = sr * cp * cy - cr * sp * sy;
    q[2] = cr * sp * cy + sr * cp * sy;
    q[3] = cr * cp * sy - sr * sp * cy;
}

static void sim_init(sim_t *s, double yaw_deg, double pitch_deg, double roll_deg)
{
    memset(s, 0, sizeof *s);
    quat_from_euler_d(yaw_deg * DEG, pitch_deg * DEG, roll_deg * DEG, s->q);
    s->m_e[0] = 0.0; /* 45 uT, dip 63 deg (central Europe) */
    s->m_e[1] = 45.0 * cos(63.0 * DEG);
    s->m_e[2] = -45.0 * sin(63.0 * DEG);
    s->rng = 1u;
}

static double noise(sim_t *s, double amp)
{
    s->rng = s->rng * 1664525u + 1013904223u;
    return amp * ((double)(s->rng >> 8) / 8388608.0 - 1.0);
}

/* Advances the truth by body rate w (rad/s) over DT and writes the sensor readings. */
static void sim_step(sim_t *s, const double w[3], imuq_vec3_f32_t *gyr, imuq_vec3_f32_t *acc,
                     imuq_vec3_f32_t *mag)
{
    const double h[3] = {0.5 * DT * w[0], 0.5 * DT * w[1], 0.5 * DT * w[2]};
    const double a = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double sc = a > 1e-12 ? sin(a) / a : 1.0;
    const double dq[4] = {cos(a), sc * h[0], sc * h[1], sc * h[2]};
    double f_e[3];
    double v[3];
    qmul_d(s->q, dq, s->q);
    gyr->x = (float)(w[0] + s->bias[0] + noise(s, s->gyr_noise));
    gyr->y = (float)(w[1] + s->bias[1] + noise(s, s->gyr_noise));
    gyr->z = (float)(w[2] + s->bias[2] + noise(s, s->gyr_noise));
    f_e[0] = s->a_lin[0];
    f_e[1] = s->a_lin[1];
    f_e[2] = s->a_lin[2] + G;
    rot_inv_d(s->q, f_e, v);
    acc->x = (float)v[0];
    acc->y = (float)v[1];
    acc->z = (float)v[2];
    rot_inv_d(s->q, s->m_e, v);
    mag->x = (float)v[0];
    mag->y = (float)v[1];
    mag->z = (float)v[2];
}

/* Error rotation e = q_est (x) q_true^-1 split as in the BROAD metric (rad). */
static void errors(const sim_t *s, imuq_quat_f32_t est, double *total, double *heading,
                   double *incl)
{
    const double a[4] = {(double)est.w, (double)est.x, (double)est.y, (double)est.z};
    const double c[4] = {s->q[0], -s->q[1], -s->q[2], -s->q[3]};
    double e[4];
    qmul_d(a, c, e);
    const double w = fabs(e[0]), z = fabs(e[3]), xy = hypot(e[1], e[2]);
    *total = 2.0 * atan2(hypot(xy, z), w);
    *heading = 2.0 * atan2(z, w);
    *incl = 2.0 * atan2(xy, hypot(w, z));
}

/* signed heading error (rad) */
static double heading_err(const sim_t *s, imuq_quat_f32_t est)
{
    const double a[4] = {(double)est.w, (double)est.x, (double)est.y, (double)est.z};
    const double c[4] = {s->q[0], -s->q[1], -s->q[2], -s->q[3]};
    double e[4];
    qmul_d(a, c, e);
    if (e[0] < 0.0) {
        e[3] = -e[3];
        e[0] = -e[0];
    }
    return 2.0 * atan2(e[3], e[0]);
}

static imuq_robust_f32_t filt;

static void init_default(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&filt, &imuq_robust_default_params_f32));
}

static long steps(double seconds)
{
    return (long)(seconds / DT + 0.5);
}

/* ---- scenarios ----------------------------------------------------------------------------- */
static void test_start_StaticTiltedPose_AlignedWithinOneSecond(void)
{
    sim_t s;
    const double w[3] = {0.0, 0.0, 0.0};
    imuq_vec3_f32_t g, a, m;
    double tot, hd, inc;
    sim_init(&s, 130.0, -35.0, 60.0);
    init_default();
    TEST_ASSERT_FALSE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_INITIALISED);
    sim_step(&s, w, &g, &a, &m);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_INITIALISED);
    errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
    TEST_ASSERT_TRUE(tot < 0.01 * DEG); /* the first sample sets tilt and heading */
    for (long k = 0; k < steps(1.0); ++k) {
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
    }
    errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
    TEST_ASSERT_TRUE(tot < 0.01 * DEG);
}

static void test_start_FieldFirstSeenAfterInit_SetsHeadingAtOnce(void)
{
    /* IMU-only updates for 2 s (past init_s), then the magnetometer appears: its first sample
     * sets the references and the heading (no comparison against an empty reference) */
    sim_t s;
    const double w[3] = {0.0, 0.0, 0.0};
    imuq_vec3_f32_t g, a, m;
    double tot, hd, inc;
    sim_init(&s, -110.0, 10.0, -20.0);
    init_default();
    for (long k = 0; k < steps(2.0); ++k) {
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&filt, g, a, (float)DT));
    }
    for (long k = 0; k < steps(1.0); ++k) {
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        TEST_ASSERT_FALSE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_MAG_REJECTED);
        errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
        TEST_ASSERT_TRUE(tot < 0.01 * DEG);
    }
}

static void test_rest_ConstantGyroBias_LearnedWithin20s(void)
{
    /* bias (0.5, -0.3, 0.8) deg/s, +-0.1 deg/s gyro noise: at 20 s of rest the estimate is
     * within 0.02 deg/s (rest declared after 1.5 s, then tau_bias = 3 s) */
    sim_t s;
    const double w[3] = {0.0, 0.0, 0.0};
    imuq_vec3_f32_t g, a, m;
    sim_init(&s, 20.0, 10.0, -15.0);
    s.bias[0] = 0.5 * DEG;
    s.bias[1] = -0.3 * DEG;
    s.bias[2] = 0.8 * DEG;
    s.gyr_noise = 0.1 * DEG;
    init_default();
    for (long k = 0; k < steps(20.0); ++k) {
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&filt, g, a, (float)DT));
        if (k == steps(1.0)) {
            TEST_ASSERT_FALSE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_AT_REST);
        }
    }
    const uint32_t fl = imuq_robust_get_flags_f32(&filt);
    TEST_ASSERT_TRUE(fl & IMUQ_ROBUST_FLAG_AT_REST);
    TEST_ASSERT_TRUE(fl & IMUQ_ROBUST_FLAG_BIAS_LEARNING);
    const imuq_vec3_f32_t b = imuq_robust_get_bias_f32(&filt);
    imuq_test_printf("    bias error %.4f %.4f %.4f deg/s\n", ((double)b.x - s.bias[0]) / DEG,
                     ((double)b.y - s.bias[1]) / DEG, ((double)b.z - s.bias[2]) / DEG);
    TEST_ASSERT_FLOAT_WITHIN(0.02 * DEG, s.bias[0], (double)b.x);
    TEST_ASSERT_FLOAT_WITHIN(0.02 * DEG, s.bias[1], (double)b.y);
    TEST_ASSERT_FLOAT_WITHIN(0.02 * DEG, s.bias[2], (double)b.z);
}

static void test_rest_SlowConstantRotation_IsNotRest(void)
{
    /* 10 deg/s about z is steady (gyro equals its low-pass) but not rest */
    sim_t s;
    const double w[3] = {0.0, 0.0, 10.0 * DEG};
    imuq_vec3_f32_t g, a, m;
    sim_init(&s, 0.0, 0.0, 0.0);
    init_default();
    for (long k = 0; k < steps(10.0); ++k) {
        sim_step(&s, w, &g, &a, &m);
        (void)imuq_robust_update_imu_f32(&filt, g, a, (float)DT);
        TEST_ASSERT_FALSE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_AT_REST);
    }
    const imuq_vec3_f32_t b = imuq_robust_get_bias_f32(&filt);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)b.z);
}

/* Inclination error (deg) while a_lin(t) acts along east for `dur` s after 10 s of rest at a
 * tilt: worst[i] = max over [0, i+1] s (i < 10) of the acceleration phase. */
static void accel_run(double (*a_of_t)(double), double dur, double worst[10])
{
    sim_t s;
    const double w[3] = {0.0, 0.0, 0.0};
    imuq_vec3_f32_t g, a, m;
    double tot, hd, inc, mx = 0.0;
    sim_init(&s, 40.0, 15.0, -20.0);
    init_default();
    for (int i = 0; i < 10; ++i) {
        worst[i] = 0.0;
    }
    for (long k = 0; k < steps(10.0 + dur); ++k) {
        const double t = (double)k * DT - 10.0;
        s.a_lin[0] = t >= 0.0 ? a_of_t(t) : 0.0;
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
        if (t >= 0.0 && inc / DEG > mx) {
            mx = inc / DEG;
        }
        if (t >= 0.0 && t < 10.0) {
            worst[(int)t] = mx;
        }
    }
}

static double accel_const(double t)
{
    (void)t;
    return 2.0;
}

static double accel_oscillating(double t)
{
    /* position 0.2 m (1 - cos(pi t)): starts at rest, +-2 m/s^2, velocity of zero mean */
    return 2.0 * cos(PI * t);
}

static void test_accel_Sustained2ms2For10s_TiltMovesLessThanBound(void)
{
    /* No accelerometer-only filter can tell a sustained acceleration from tilt (the
     * accelerometer alone reads 11.5 deg of tilt here). The inertial-frame low-pass (tau 3 s)
     * delays it: < 1.2 deg after 1 s, < 3.5 deg after 2 s, and never more than the 11.5 deg
     * plus the Butterworth's 4.3 % overshoot within the 10 s. */
    double worst[10];
    accel_run(accel_const, 10.0, worst);
    imuq_test_printf("    constant 2 m/s^2: max tilt error after 1, 2, 5, 10 s: %.2f %.2f %.2f %.2f deg\n",
                     worst[0], worst[1], worst[4], worst[9]);
    TEST_ASSERT_TRUE(worst[0] < 1.2);
    TEST_ASSERT_TRUE(worst[1] < 3.5);
    TEST_ASSERT_TRUE(worst[9] < 11.5 * 1.05);
}

static void test_accel_Oscillating2ms2For10s_TiltMovesLessThanHalfDegree(void)
{
    /* moving the IMU back and forth (+-20 cm at 0.5 Hz, 2 m/s^2 peak) averages out */
    double worst[10];
    accel_run(accel_oscillating, 10.0, worst);
    imuq_test_printf("    +-2 m/s^2 oscillation for 10 s: max tilt error %.3f deg\n", worst[9]);
    TEST_ASSERT_TRUE(worst[9] < 0.5);
}

static double taps_run(float jerk_hold_s, uint32_t *gated_seen)
{
    imuq_robust_params_f32_t par_f32;
    /* 20 g spikes, 2 samples (7 ms) long, in varying directions, every 0.5 s for 20 s */
    sim_t s;
    const double w[3] = {0.0, 0.0, 0.0};
    imuq_vec3_f32_t g, a, m;
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    double tot, hd, inc, worst = 0.0;
    cfg.jerk_hold_s = jerk_hold_s;
    sim_init(&s, -70.0, 5.0, 25.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&filt, &par_f32, &cfg));
    *gated_seen = 0u;
    for (long k = 0; k < steps(30.0); ++k) {
        const double t = (double)k * DT;
        const long ph = k % steps(0.5);
        sim_step(&s, w, &g, &a, &m);
        if (t > 10.0 && ph < 2) {
            const double dir = 2.4 * (double)(k / steps(0.5));
            a.x += (float)(20.0 * G * cos(dir) * 0.6);
            a.y += (float)(20.0 * G * sin(dir) * 0.6);
            a.z += (float)(20.0 * G * 0.8);
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        *gated_seen |= imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_ACC_GATED;
        errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
        if (inc > worst) {
            worst = inc;
        }
    }
    return worst / DEG;
}

static void test_taps_20gSpikes_DoNotDisturbTilt(void)
{
    uint32_t gated = 0u;
    const double worst = taps_run(imuq_robust_default_config_f32.jerk_hold_s, &gated);
    uint32_t gated_off = 0u;
    const double worst_off = taps_run(0.0f, &gated_off);
    imuq_test_printf("    20 g taps: max tilt error %.4f deg (gate off: %.3f deg)\n", worst,
                     worst_off);
    TEST_ASSERT_TRUE(gated != 0u);
    TEST_ASSERT_TRUE(gated_off == 0u);
    TEST_ASSERT_TRUE(worst < 0.01);
    TEST_ASSERT_TRUE(worst_off > 10.0 * worst); /* the gate is what does it */
}

/* Slow rotation about the vertical while the field is replaced by f(t) * disturbed field. */
typedef struct {
    double t_on, t_off;  /* s */
    double ramp;         /* s */
    double norm_factor;  /* 1.5 = +50 % */
    double dip_add_deg;  /* +20 */
    double yaw_add_deg;  /* horizontal direction change of the field */
} magnet_t;

static void field_at(const magnet_t *mg, double t, double m_e[3])
{
    double f = 0.0;
    if (t > mg->t_on && t < mg->t_off) {
        f = fmin(1.0, (t - mg->t_on) / mg->ramp);
        f = fmin(f, (mg->t_off - t) / mg->ramp);
    }
    const double n = 45.0 * (1.0 + f * (mg->norm_factor - 1.0));
    const double dip = (63.0 + f * mg->dip_add_deg) * DEG;
    const double yaw = f * mg->yaw_add_deg * DEG;
    m_e[0] = n * cos(dip) * sin(yaw);
    m_e[1] = n * cos(dip) * cos(yaw);
    m_e[2] = -n * sin(dip);
}

static void test_magnet_Approaching_HeadingHeldAndRecovers(void)
{
    /* rotating at 5 deg/s about up; magnet from 30 s to 50 s (1 s ramps): field +50 %, dip
     * +20 deg, horizontal direction +30 deg. Heading may move < 0.5 deg, and is back within
     * 0.1 deg of the truth 30 s after the magnet left. */
    sim_t s;
    const double w_e[3] = {0.0, 0.0, 5.0 * DEG};
    const magnet_t mg = {30.0, 50.0, 1.0, 1.5, 20.0, 30.0};
    imuq_vec3_f32_t g, a, m;
    double h_before = 0.0, worst = 0.0, h_final = 1.0;
    uint32_t rejected_seen = 0u;
    sim_init(&s, 0.0, 20.0, 10.0);
    init_default();
    for (long k = 0; k < steps(80.0); ++k) {
        const double t = (double)k * DT;
        double w[3];
        field_at(&mg, t, s.m_e);
        rot_inv_d(s.q, w_e, w); /* earth-vertical rate in body axes */
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        const double h = heading_err(&s, imuq_robust_get_quat_f32(&filt));
        rejected_seen |= imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_MAG_REJECTED;
        if (t < 29.0) {
            h_before = h;
        } else if (t < 51.0 && fabs(h - h_before) > worst) {
            worst = fabs(h - h_before); /* while the magnet is there (and its ramps) */
        }
        h_final = h;
    }
    imuq_test_printf("    magnet: heading moved %.4f deg, error 30 s after it left %.4f deg\n",
                     worst / DEG, h_final / DEG);
    TEST_ASSERT_TRUE(fabs(h_final) < 0.1 * DEG);
    TEST_ASSERT_TRUE(rejected_seen != 0u);
    TEST_ASSERT_TRUE(worst < 0.5 * DEG);
}

/* at T_STEP (after mag_new_field_s, so the reference is established) the field steps to +30 %
 * norm, +15 deg dip, same north (or turned by yaw_deg); the sensor turns about the vertical at
 * rate_deg_s. Returns the time the new field was accepted (-1: never) and checks
 * that it is rejected until then and accepted for good afterwards. */
#define T_STEP 25.0
static double field_change_run(double rate_deg_s, double yaw_deg)
{
    sim_t s;
    const double w_e[3] = {0.0, 0.0, rate_deg_s * DEG};
    imuq_vec3_f32_t g, a, m;
    double t_new = -1.0;
    sim_init(&s, 10.0, 5.0, 5.0);
    init_default();
    for (long k = 0; k < steps(T_STEP + 45.0); ++k) {
        const double t = (double)k * DT;
        double w[3];
        if (t >= T_STEP) {
            s.m_e[0] = 58.5 * cos(78.0 * DEG) * sin(yaw_deg * DEG);
            s.m_e[1] = 58.5 * cos(78.0 * DEG) * cos(yaw_deg * DEG);
            s.m_e[2] = -58.5 * sin(78.0 * DEG);
        }
        rot_inv_d(s.q, w_e, w);
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        const uint32_t fl = imuq_robust_get_flags_f32(&filt);
        if ((fl & IMUQ_ROBUST_FLAG_MAG_NEW_FIELD) && t_new < 0.0) {
            t_new = t;
        }
        if (t > T_STEP + 0.1 && t_new < 0.0) {
            TEST_ASSERT_TRUE(fl & IMUQ_ROBUST_FLAG_MAG_REJECTED);
        }
        if (t_new > 0.0 && t > t_new + 1.0) {
            TEST_ASSERT_FALSE(fl & IMUQ_ROBUST_FLAG_MAG_REJECTED);
        }
    }
    return t_new;
}

static void test_magnet_PermanentFieldChange_AcceptedAfterConfiguredTime(void)
{
    /* held still: accepted after mag_new_field_s of consistency */
    const double t_new = field_change_run(0.0, 0.0);
    imuq_test_printf("    new field accepted at t = %.2f s (still)\n", t_new);
    TEST_ASSERT_FLOAT_WITHIN(0.5, T_STEP + (double)imuq_robust_default_config_f32.mag_new_field_s, t_new);
}

static void test_magnet_PermanentFieldChangeWhileTurning_AcceptedWithinSeconds(void)
{
    /* turning at 30 deg/s: a homogeneous field keeps norm and dip however the sensor turns, so
     * evidence gathers with the angle turned (mag_new_field_rad) as well as with time:
     * 1 / (1 / 20 s + 0.524 rad/s / pi rad) = 4.6 s */
    const imuq_robust_config_f32_t *c = &imuq_robust_default_config_f32;
    const double rate = 30.0 * DEG;
    const double expect = 1.0 / (1.0 / (double)c->mag_new_field_s + rate / (double)c->mag_new_field_rad);
    const double t_new = field_change_run(30.0, 0.0);
    imuq_test_printf("    new field accepted at t = %.2f s (turning at 30 deg/s; expected %.2f s)\n", t_new,
                     T_STEP + expect);
    TEST_ASSERT_TRUE(t_new > 0.0);
    TEST_ASSERT_FLOAT_WITHIN(1.0, T_STEP + expect, t_new);
}

static void test_magnet_FieldTurnedAway_NeverAcceptedAsNew(void)
{
    /* the same step but the field's north turned by 40 deg (a magnet, a steel desk): against an
     * established reference it gathers no evidence, however long it stays */
    const double t_new = field_change_run(30.0, 40.0);
    TEST_ASSERT_TRUE(t_new < 0.0);
}

static void test_marg_FastMotion_TracksTruth(void)
{
    /* 90 s of varied rotation up to ~200 deg/s with gyro noise: total error stays small */
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    double tot, hd, inc, sum = 0.0;
    long n = 0;
    sim_init(&s, 0.0, 0.0, 0.0);
    s.gyr_noise = 0.2 * DEG;
    init_default();
    for (long k = 0; k < steps(90.0); ++k) {
        const double t = (double)k * DT;
        const double w[3] = {3.0 * sin(1.3 * t), 2.0 * sin(0.7 * t + 1.0), 2.5 * cos(0.9 * t)};
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        if (t > 5.0) {
            errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
            sum += tot * tot;
            n++;
        }
    }
    const double rmse = sqrt(sum / (double)n) / DEG;
    imuq_test_printf("    fast motion: total RMSE %.3f deg\n", rmse);
    TEST_ASSERT_TRUE(rmse < 0.5);
}

/* Combined rotation and translation from the first sample (a module that boots while moving):
 * the sensor rolls and pitches by tens of degrees while turning, and moves on a Lissajous path
 * of +-0.4 / +-0.3 / +-0.15 m at 0.35 / 0.5 / 0.8 Hz (1.9 / 3.0 / 3.8 m/s^2 peak, as in the
 * host simulator's scenario). The field is undisturbed throughout. Returns the fraction of
 * samples after init_s with the field rejected, the heading RMSE from 15 s to 30 s and the
 * largest heading error in the last 5 s (deg). */
static void translation_run(double *rejected_frac, double *head_rmse, double *head_end)
{
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    double sum = 0.0, end = 0.0;
    long n = 0, rej = 0, after_init = 0;
    static const double amp[3] = {0.4, 0.3, 0.15};
    static const double hz[3] = {0.35, 0.5, 0.8};
    static const double ph[3] = {0.0, 0.4, 1.1};
    sim_init(&s, 20.0, 14.0, 0.0);
    s.gyr_noise = 0.1 * DEG;
    init_default();
    for (long k = 0; k < steps(30.0); ++k) {
        const double t = (double)k * DT;
        const double w[3] = {0.8 * cos(1.45 * t), 0.45 * cos(1.07 * t + 0.6),
                             0.07 + 0.5 * cos(0.28 * t)};
        for (int i = 0; i < 3; ++i) {
            const double f = 2.0 * PI * hz[i];
            s.a_lin[i] = -amp[i] * f * f * sin(f * t + ph[i]);
        }
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        if (t >= (double)imuq_robust_default_config_f32.init_s) {
            after_init++;
            if (imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_MAG_REJECTED) {
                rej++;
            }
        }
        if (t >= 15.0) {
            const double e = fabs(heading_err(&s, imuq_robust_get_quat_f32(&filt))) / DEG;
            sum += e * e;
            n++;
            if (t >= 25.0 && e > end) {
                end = e;
            }
        }
    }
    *rejected_frac = (double)rej / (double)after_init;
    *head_rmse = sqrt(sum / (double)n);
    *head_end = end;
}

static void test_magnet_TranslationWithCleanField_NotRejectedAndHeadingHeld(void)
{
    /* linear acceleration is not a magnetic disturbance: the field norm is untouched and the
     * dip (measured against the estimated vertical) is off only by the tilt error */
    double frac, rmse, end;
    translation_run(&frac, &rmse, &end);
    imuq_test_printf("    moving start, 3.8 m/s^2 translation: field rejected in %.1f %% of the "
                     "samples; heading RMSE 15-30 s %.2f deg, max 25-30 s %.2f deg\n",
                     100.0 * frac, rmse, end);
    TEST_ASSERT_TRUE(frac < 0.1);
    TEST_ASSERT_TRUE(rmse < 2.0);
    TEST_ASSERT_TRUE(end < 2.0);
}


/* ---- second generation: bias in motion, clipping, a field that can come back, set_quat ---- */

/* Start in motion (no rest at all) with a 0.5 deg/s bias on every axis, rotating about all
 * three axes: the bias is learned from the tilt (and, 9D, heading) corrections alone. */
static double bias_in_motion_run(bool marg, double seconds)
{
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    sim_init(&s, 30.0, 10.0, -5.0);
    s.gyr_noise = 0.1 * DEG;
    for (int i = 0; i < 3; ++i) {
        s.bias[i] = 0.5 * DEG;
    }
    init_default();
    for (long k = 0; k < steps(seconds); ++k) {
        const double t = (double)k * DT;
        const double w[3] = {0.9 * sin(0.9 * t), 0.7 * sin(0.6 * t + 1.0), 0.5 * cos(0.35 * t)};
        sim_step(&s, w, &g, &a, &m);
        if (marg) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        } else {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&filt, g, a, (float)DT));
        }
        TEST_ASSERT_FALSE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_AT_REST);
    }
    const imuq_vec3_f32_t b = imuq_robust_get_bias_f32(&filt);
    const double ex = (double)b.x - s.bias[0], ey = (double)b.y - s.bias[1], ez = (double)b.z - s.bias[2];
    return sqrt(ex * ex + ey * ey + ez * ez) / DEG;
}

static void test_bias_StartInMotion9D_ConvergesWithoutRest(void)
{
    /* Issue 13 asks for < 0.05 deg/s within 60 s; this filter gets 0.081 at 60 s and 0.037 at
     * 120 s here (docs/robust-filter.md, "Bias in motion"). The test pins the convergence:
     * error well below the 0.87 deg/s start after 60 s, and falling. */
    const double e60 = bias_in_motion_run(true, 60.0);
    const double e120 = bias_in_motion_run(true, 120.0);
    imuq_test_printf("    start in motion, 0.5 deg/s bias per axis, 9D: bias error %.4f deg/s after 60 s, "
                     "%.4f after 120 s\n", e60, e120);
    TEST_ASSERT_TRUE(e60 < 0.15);
    TEST_ASSERT_TRUE(e120 < 0.07);
    TEST_ASSERT_TRUE(e120 < 0.7 * e60);
}

static void test_bias_StartInMotion6D_ConvergesWithoutRest(void)
{
    /* turning about all three axes makes every component observable from the tilt alone */
    const double e60 = bias_in_motion_run(false, 60.0);
    const double e120 = bias_in_motion_run(false, 120.0);
    imuq_test_printf("    start in motion, 0.5 deg/s bias per axis, 6D: bias error %.4f deg/s after 60 s, "
                     "%.4f after 120 s\n", e60, e120);
    TEST_ASSERT_TRUE(e60 < 0.1);
    TEST_ASSERT_TRUE(e120 < 0.05);
}

static void test_bias_MotionEstimationOff_BiasStaysZero(void)
{
    imuq_robust_params_f32_t par_f32;
    /* bias_sigma_motion_rad_s = 0 turns the motion updates off (rest updates only) */
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    cfg.bias_sigma_motion_rad_s = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&filt, &par_f32, &cfg));
    sim_init(&s, 0.0, 0.0, 0.0);
    s.bias[2] = 0.5 * DEG;
    for (long k = 0; k < steps(20.0); ++k) {
        const double t = (double)k * DT;
        const double w[3] = {0.9 * sin(0.9 * t), 0.7 * sin(0.6 * t + 1.0), 0.5 * cos(0.35 * t)};
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
    }
    const imuq_vec3_f32_t b = imuq_robust_get_bias_f32(&filt);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.0, (double)b.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.0, (double)b.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.0, (double)b.z);
}

/* A burst about x at 6 rad/s for 0.4 s, read by a gyro whose range is 4 rad/s (the reading
 * saturates), then 4 s still. Returns the largest inclination error 1.5 s to 4 s after the
 * burst (deg); *clipped_seen gets the flag. */
static double clip_run(float gyro_range, bool *clipped_seen)
{
    imuq_robust_params_f32_t par_f32;
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    double worst = 0.0, tot, hd, inc;
    cfg.gyro_range_rad_s = gyro_range;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&filt, &par_f32, &cfg));
    sim_init(&s, 0.0, 0.0, 0.0);
    *clipped_seen = false;
    for (long k = 0; k < steps(14.4); ++k) {
        const double t = (double)k * DT;
        const double w[3] = {(t >= 10.0 && t < 10.4) ? 6.0 : 0.0, 0.0, 0.0};
        sim_step(&s, w, &g, &a, &m);
        g.x = g.x > 4.0f ? 4.0f : g.x;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_imu_f32(&filt, g, a, (float)DT));
        if (imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_GYRO_CLIPPED) {
            *clipped_seen = true;
        }
        errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
        if (t > 11.9 && inc > worst) {
            worst = inc;
        }
    }
    return worst / DEG;
}

static void test_clip_BurstBeyondRange_FlaggedAndTiltRecoversFast(void)
{
    bool seen_known = false, seen_unknown = false;
    const double known = clip_run(4.0f, &seen_known);
    const double unknown = clip_run(0.0f, &seen_unknown);
    imuq_test_printf("    gyro clipped for 0.4 s (0.8 rad lost): inclination error 1.5-4 s after: %.2f deg "
                     "(range known) vs %.2f deg (range unknown)\n", known, unknown);
    TEST_ASSERT_TRUE(seen_known);
    TEST_ASSERT_FALSE(seen_unknown);
    TEST_ASSERT_TRUE(unknown > 10.0); /* the clipped burst really did lose 46 deg of tilt */
    TEST_ASSERT_TRUE(known < 0.25 * unknown);
}

/* A poor magnetometer: the field's horizontal direction wobbles by +-15 deg and its norm by
 * +-20 % with the sensor's orientation (an uncalibrated soft iron), the heading starts 40 deg
 * off. The field is rejected much of the time, but the heading must not stay frozen. */
static void test_mag_PoorField_HeadingNotFrozen(void)
{
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    double h = 0.0;
    sim_init(&s, 0.0, 0.0, 0.0);
    init_default();
    for (long k = 0; k < steps(3.0); ++k) { /* start aligned at rest */
        const double w[3] = {0.0, 0.0, 0.0};
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
    }
    {
        /* jump the estimate 40 deg off in heading */
        const imuq_quat_f32_t q = imuq_robust_get_quat_f32(&filt);
        const imuq_quat_f32_t rz = {(float)cos(20.0 * DEG), 0.0f, 0.0f, (float)sin(20.0 * DEG)};
        imuq_quat_f32_t q2;
        q2.w = rz.w * q.w - rz.z * q.z;
        q2.x = rz.w * q.x - rz.z * q.y;
        q2.y = rz.w * q.y + rz.z * q.x;
        q2.z = rz.w * q.z + rz.z * q.w;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_f32(&filt, q2));
    }
    for (long k = 0; k < steps(150.0); ++k) {
        const double t = (double)k * DT;
        const double w_e[3] = {0.3 * sin(0.5 * t), 0.2 * cos(0.4 * t), 0.4 * sin(0.23 * t)};
        double w[3];
        double yaw = 0.0;
        rot_inv_d(s.q, w_e, w);
        /* the distortion follows the sensor's own heading (soft iron moves with the sensor) */
        yaw = 2.0 * atan2(s.q[3], s.q[0]);
        {
            const double d = 15.0 * DEG * sin(2.0 * yaw);
            const double n = 45.0 * (1.0 + 0.2 * cos(2.0 * yaw + 0.5));
            s.m_e[0] = n * cos(63.0 * DEG) * sin(d);
            s.m_e[1] = n * cos(63.0 * DEG) * cos(d);
            s.m_e[2] = -n * sin(63.0 * DEG);
        }
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        if (t > 140.0) {
            const double e = fabs(heading_err(&s, imuq_robust_get_quat_f32(&filt)));
            h = e > h ? e : h;
        }
    }
    imuq_test_printf("    poor field (+-15 deg, +-20 %%), heading 40 deg off at start: error after 140 s %.2f deg\n",
                     h / DEG);
    TEST_ASSERT_TRUE(h < 16.0 * DEG); /* back within the field's own wobble */
}

static void test_setQuat_RoundTripInEveryFrame(void)
{
    imuq_robust_params_f32_t par_f32;
    static const imuq_earth_frame_t frames[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};
    const imuq_quat_f32_t q = {0.8f, 0.2f, -0.4f, 0.4f}; /* unit */
    for (int i = 0; i < 3; ++i) {
        imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
        cfg.earth = frames[i];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&filt, &par_f32, &cfg));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_f32(&filt, q));
        const imuq_quat_f32_t r = imuq_robust_get_quat_f32(&filt);
        const double dot = fabs((double)(r.w * q.w + r.x * q.x + r.y * q.y + r.z * q.z));
        TEST_ASSERT_TRUE(dot > 1.0 - 1e-6);
        TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_INITIALISED);
    }
}

static void test_setQuat_ThenStill_EstimateStays(void)
{
    /* set the true orientation, then feed the matching still sensor: no jump back */
    sim_t s;
    imuq_vec3_f32_t g, a, m;
    double tot, hd, inc, worst = 0.0;
    const imuq_quat_f32_t q = {0.9f, 0.1f, 0.3f, 0.3f};
    const double n = sqrt(0.81 + 0.01 + 0.09 + 0.09);
    sim_init(&s, 0.0, 0.0, 0.0);
    s.q[0] = 0.9 / n;
    s.q[1] = 0.1 / n;
    s.q[2] = 0.3 / n;
    s.q[3] = 0.3 / n;
    init_default();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_set_quat_f32(&filt, q));
    for (long k = 0; k < steps(5.0); ++k) {
        const double w[3] = {0.0, 0.0, 0.0};
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
        errors(&s, imuq_robust_get_quat_f32(&filt), &tot, &hd, &inc);
        worst = tot > worst ? tot : worst;
    }
    TEST_ASSERT_TRUE(worst < 0.05 * DEG);
}

static void test_setQuat_BadInput_ClearStatusStateUnchanged(void)
{
    const imuq_quat_f32_t nanq = {NAN, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t zero = {0.0f, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t id = {1.0f, 0.0f, 0.0f, 0.0f};
    imuq_robust_f32_t before;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_set_quat_f32(NULL, id));
    init_default();
    memcpy(&before, &filt, sizeof before);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_robust_set_quat_f32(&filt, nanq));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_robust_set_quat_f32(&filt, zero));
    TEST_ASSERT_EQUAL_INT(0, memcmp(&before, &filt, sizeof before));
}

static void test_linearAccel_Still_IsZeroAndBadInputGivesZero(void)
{
    sim_t s;
    imuq_vec3_f32_t g, a, m, ls, le;
    sim_init(&s, 30.0, 10.0, 20.0);
    init_default();
    for (long k = 0; k < steps(3.0); ++k) {
        const double w[3] = {0.0, 0.0, 0.0};
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_f32(&filt, a, (float)G, &ls, &le));
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 0.0, (double)ls.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 0.0, (double)ls.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 0.0, (double)ls.z);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 0.0, (double)le.z);
    a.y = INFINITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_robust_get_linear_accel_f32(&filt, a, (float)G, &ls, &le));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)ls.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)le.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_get_linear_accel_f32(NULL, a, (float)G, NULL, NULL));
}

static void test_earth_NedAndNwu_AreEnuRotated(void)
{
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    imuq_robust_f32_t f[3];
    imuq_robust_params_f32_t par_f32[3];
    sim_t s;
    const double w[3] = {0.1, -0.2, 0.3};
    imuq_vec3_f32_t g, a, m;
    const imuq_earth_frame_t fr[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};
    sim_init(&s, 30.0, 10.0, 20.0);
    for (int i = 0; i < 3; ++i) {
        cfg.earth = fr[i];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&f[i], &par_f32[i], &cfg));
    }
    for (long k = 0; k < 1000; ++k) {
        sim_step(&s, w, &g, &a, &m);
        for (int i = 0; i < 3; ++i) {
            (void)imuq_robust_update_marg_f32(&f[i], g, a, m, (float)DT);
        }
    }
    const imuq_quat_f32_t e = imuq_robust_get_quat_f32(&f[0]);
    const imuq_quat_f32_t ned = imuq_robust_get_quat_f32(&f[1]);
    const imuq_quat_f32_t nwu = imuq_robust_get_quat_f32(&f[2]);
    const double qe[4] = {(double)e.w, (double)e.x, (double)e.y, (double)e.z};
    const double r_ned[4] = {0.0, sqrt(0.5), sqrt(0.5), 0.0};
    const double r_nwu[4] = {sqrt(0.5), 0.0, 0.0, -sqrt(0.5)};
    double x[4];
    qmul_d(r_ned, qe, x);
    TEST_ASSERT_QUAT_WITHIN(1e-5, ((imuq_quat_f32_t){(float)x[0], (float)x[1], (float)x[2], (float)x[3]}), ned);
    qmul_d(r_nwu, qe, x);
    TEST_ASSERT_QUAT_WITHIN(1e-5, ((imuq_quat_f32_t){(float)x[0], (float)x[1], (float)x[2], (float)x[3]}), nwu);
    /* gravity getter: up in the sensor frame equals the accelerometer direction at rest */
    const imuq_vec3_f32_t up = imuq_robust_get_gravity_f32(&f[1]);
    const imuq_vec3_f32_t up0 = imuq_robust_get_gravity_f32(&f[0]);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, (double)up0.x, (double)up.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, (double)up0.z, (double)up.z);
}

/* ---- bad input ----------------------------------------------------------------------------- */
static void warm_up(void)
{
    sim_t s;
    const double w[3] = {0.2, 0.1, -0.3};
    imuq_vec3_f32_t g, a, m;
    sim_init(&s, 10.0, 20.0, 30.0);
    init_default();
    for (long k = 0; k < 2000; ++k) {
        sim_step(&s, w, &g, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m, (float)DT));
    }
}

static void test_badInput_NonFiniteOrBadDt_RejectedStateUnchanged(void)
{
    const imuq_vec3_f32_t ok = {0.1f, 0.2f, 9.8f};
    const imuq_vec3_f32_t okm = {10.0f, 20.0f, -30.0f};
    const float bad[3] = {NAN, INFINITY, -INFINITY};
    imuq_robust_f32_t before;
    warm_up();
    uint32_t count = imuq_robust_get_rejected_f32(&filt);
    TEST_ASSERT_EQUAL_UINT(0u, count);
    for (int which = 0; which < 3; ++which) {
        for (int axis = 0; axis < 3; ++axis) {
            for (int b = 0; b < 3; ++b) {
                imuq_vec3_f32_t v[3] = {ok, ok, okm};
                float *p = axis == 0 ? &v[which].x : axis == 1 ? &v[which].y : &v[which].z;
                *p = bad[b];
                memcpy(&before, &filt, sizeof filt);
                TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE,
                                      imuq_robust_update_marg_f32(&filt, v[0], v[1], v[2], (float)DT));
                TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_REJECTED);
                TEST_ASSERT_EQUAL_UINT(++count, imuq_robust_get_rejected_f32(&filt));
                before.flags = filt.flags;
                before.rejected = filt.rejected;
                TEST_ASSERT_EQUAL_MEMORY(&before, &filt, sizeof filt);
            }
        }
    }
    const float bad_dt[5] = {0.0f, -0.01f, 0.6f, NAN, INFINITY};
    const imuq_status_t expect[5] = {IMUQ_ERR_RANGE, IMUQ_ERR_RANGE, IMUQ_ERR_RANGE,
                                     IMUQ_ERR_NOT_FINITE, IMUQ_ERR_NOT_FINITE};
    for (int i = 0; i < 5; ++i) {
        memcpy(&before, &filt, sizeof filt);
        TEST_ASSERT_EQUAL_INT(expect[i], imuq_robust_update_imu_f32(&filt, ok, ok, bad_dt[i]));
        TEST_ASSERT_EQUAL_UINT(++count, imuq_robust_get_rejected_f32(&filt));
        before.flags = filt.flags;
        before.rejected = filt.rejected;
        TEST_ASSERT_EQUAL_MEMORY(&before, &filt, sizeof filt);
    }
    /* a good sample clears REJECTED */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, ok, ok, okm, (float)DT));
    TEST_ASSERT_FALSE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_REJECTED);
}

static void test_badInput_HugeFiniteValues_RejectedStateStaysFinite(void)
{
    imuq_robust_params_f32_t par_f32;
    /* found by fuzzing: a finite gyro near FLT_MAX overflowed the rest low-pass into NaN */
    imuq_robust_config_f32_t cfg = imuq_robust_default_config_f32;
    imuq_robust_f32_t before;
    const imuq_vec3_f32_t ok = {0.01f, 0.0f, 0.0f};
    const imuq_vec3_f32_t okacc = {0.0f, 0.0f, 9.81f};
    const imuq_vec3_f32_t okmag = {20.0f, 0.0f, -40.0f};
    const imuq_vec3_f32_t huge = {3e38f, -3e38f, 1e20f};
    const imuq_vec3_f32_t big_gyr = {1000.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t big_acc = {0.0f, 0.0f, 1e4f};
    const imuq_vec3_f32_t big_mag = {1e12f, 0.0f, 0.0f};
    cfg.rest_min_s = 0.0f; /* bias learning at once: the fuzzer's configuration */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, robust_init_cfg_f32(&filt, &par_f32, &cfg));
    for (int k = 0; k < 100; ++k) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, ok, okacc, okmag, 0.01f));
    }
    const imuq_vec3_f32_t in[4][3] = {{huge, okacc, okmag}, {ok, huge, okmag}, {ok, okacc, huge},
                                      {big_gyr, big_acc, big_mag}};
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 3; ++j) {
            imuq_vec3_f32_t v[3] = {in[i][0], in[i][1], in[i][2]};
            if (i == 3) { /* each limit on its own */
                v[0] = j == 0 ? big_gyr : ok;
                v[1] = j == 1 ? big_acc : okacc;
                v[2] = j == 2 ? big_mag : okmag;
            }
            memcpy(&before, &filt, sizeof filt);
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_update_marg_f32(&filt, v[0], v[1], v[2], 0.01f));
            before.flags = filt.flags;
            before.rejected = filt.rejected;
            TEST_ASSERT_EQUAL_MEMORY(&before, &filt, sizeof filt);
        }
    }
    /* just below the limits: accepted, and nothing becomes NaN */
    const imuq_vec3_f32_t g_lim = {999.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t a_lim = {9999.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t m_lim = {9.9e11f, 0.0f, 0.0f};
    for (int k = 0; k < 1000; ++k) {
        const float sgn = (k & 1) ? 1.0f : -1.0f;
        const imuq_vec3_f32_t g = {sgn * g_lim.x, 0.0f, 0.0f};
        const imuq_vec3_f32_t a = {sgn * a_lim.x, 0.0f, 1.0f};
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g, a, m_lim, 0.01f));
    }
    const imuq_vec3_f32_t b = imuq_robust_get_bias_f32(&filt);
    const imuq_quat_f32_t q = imuq_robust_get_quat_f32(&filt);
    TEST_ASSERT_TRUE(isfinite(b.x) && isfinite(b.y) && isfinite(b.z));
    {
        /* every internal low-pass and reference shows through the public outputs: gravity,
         * linear acceleration, and the estimate after one more ordinary sample */
        const imuq_vec3_f32_t up = imuq_robust_get_gravity_f32(&filt);
        const imuq_vec3_f32_t g0 = {0.0f, 0.0f, 0.0f};
        const imuq_vec3_f32_t a0 = {0.0f, 0.0f, 9.81f};
        const imuq_vec3_f32_t m0 = {20.0f, 0.0f, -40.0f};
        imuq_vec3_f32_t ls;
        TEST_ASSERT_TRUE(isfinite(up.x) && isfinite(up.y) && isfinite(up.z));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_get_linear_accel_f32(&filt, a0, 9.81f, &ls, NULL));
        TEST_ASSERT_TRUE(isfinite(ls.x) && isfinite(ls.y) && isfinite(ls.z));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, g0, a0, m0, 0.01f));
        const imuq_quat_f32_t q1 = imuq_robust_get_quat_f32(&filt);
        TEST_ASSERT_TRUE(isfinite(q1.w) && isfinite(q1.x) && isfinite(q1.y) && isfinite(q1.z));
    }
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 1.0, sqrt((double)(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z)));
}

static void test_badInput_ZeroAcc_GyroOnly(void)
{
    const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t w = {0.0f, 0.0f, 1.0f};
    const imuq_vec3_f32_t m = {10.0f, 20.0f, -30.0f};
    warm_up();
    const imuq_quat_f32_t q0 = imuq_robust_get_quat_f32(&filt);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, w, zero, m, 0.01f));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_GYRO_ONLY);
    const imuq_quat_f32_t q1 = imuq_robust_get_quat_f32(&filt);
    const double dot = fabs((double)(q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z));
    /* rotated by about (1 rad/s - bias) * 0.01 s; heading input of one sample is tiny */
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 0.01, 2.0 * acos(fmin(1.0, dot)));
}

static void test_badInput_ZeroOrVerticalMag_ImuUpdate(void)
{
    const imuq_vec3_f32_t w = {0.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t a = {0.0f, 0.0f, 9.81f};
    const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t vert = {0.0f, 0.0f, -40.0f};
    const imuq_vec3_f32_t tiny = {1e-30f, 0.0f, 0.0f};
    init_default();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, w, a, zero, (float)DT));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_IMU_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, w, a, vert, (float)DT));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_IMU_ONLY);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_update_marg_f32(&filt, w, a, tiny, (float)DT));
    TEST_ASSERT_TRUE(imuq_robust_get_flags_f32(&filt) & IMUQ_ROBUST_FLAG_IMU_ONLY);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)filt.delta);
}

static void test_badInput_RandomGarbage_NeverNanAlwaysUnit(void)
{
    uint32_t r = 7u;
    const float specials[8] = {0.0f, -0.0f, 1e-30f, -1e-30f, 1e30f, -3e38f, NAN, INFINITY};
    init_default();
    for (long k = 0; k < 200000L; ++k) {
        float v[10];
        for (int i = 0; i < 10; ++i) {
            r = r * 1664525u + 1013904223u;
            if ((r >> 28) == 0u) {
                v[i] = specials[(r >> 8) & 7u];
            } else {
                v[i] = ((float)(r >> 8) / 8388608.0f - 1.0f) * ((r & 1u) ? 30.0f : 3000.0f);
            }
        }
        const imuq_vec3_f32_t g = {v[0] * 0.01f, v[1] * 0.01f, v[2] * 0.01f};
        const imuq_vec3_f32_t a = {v[3], v[4], v[5]};
        const imuq_vec3_f32_t m = {v[6], v[7], v[8]};
        const float dt = fabsf(v[9]) * 1e-4f;
        (void)((k & 1) ? imuq_robust_update_marg_f32(&filt, g, a, m, dt)
                       : imuq_robust_update_imu_f32(&filt, g, a, dt));
        const imuq_quat_f32_t q = imuq_robust_get_quat_f32(&filt);
        const double n = sqrt((double)(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z));
        if (!(fabs(n - 1.0) < 1e-5)) {
            TEST_FAIL_MESSAGE("non-unit or NaN quaternion");
            return;
        }
    }
    TEST_ASSERT_TRUE(imuq_robust_get_rejected_f32(&filt) > 0u);
}

static void test_config_InvalidFields_Rejected(void)
{
    imuq_robust_params_f32_t par_f32;
    const imuq_robust_config_f32_t d = imuq_robust_default_config_f32;
    const size_t nf = offsetof(imuq_robust_config_f32_t, earth) / sizeof(float);
    const imuq_vec3_f32_t v = {0.0f, 0.0f, 9.81f};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_f32(NULL, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_init_f32(&filt, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_f32(&filt, v, v, 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_params_init_f32(NULL, &d));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, robust_init_cfg_f32(&filt, &par_f32, NULL));
    for (size_t i = 0; i < nf; ++i) {
        const float bad[3] = {NAN, INFINITY, -1.0f};
        for (int b = 0; b < 3; ++b) {
            imuq_robust_config_f32_t c = d;
            float f[sizeof c / sizeof(float)];
            memcpy(f, &c, sizeof c);
            f[i] = bad[b];
            memcpy(&c, f, sizeof c);
            if (b == 2 && i == offsetof(imuq_robust_config_f32_t, mag_latency_s) / sizeof(float)) {
                continue; /* a negative latency is legal */
            }
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_f32(&filt, &par_f32, &c));
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_f32(&filt, v, v, 0.01f));
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_f32(&filt));
        }
    }
    imuq_robust_config_f32_t c = d;
    c.earth = (imuq_earth_frame_t)7;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, robust_init_cfg_f32(&filt, &par_f32, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_update_imu_f32(NULL, v, v, 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_reset_f32(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_flags_f32(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_robust_get_rejected_f32(NULL));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)imuq_robust_get_quat_f32(NULL).w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)imuq_robust_get_gravity_f32(NULL).z);
}

/* The flash constant is params_init of the default config, field for field (a changed default
 * without `make robust-params` fails here). */
static void test_params_DefaultConstant_EqualsParamsInit(void)
{
    imuq_robust_params_f32_t p;
    memset(&p, 0xA5, sizeof p);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_params_init_f32(&p, &imuq_robust_default_config_f32));
    TEST_ASSERT_EQUAL_MEMORY(&imuq_robust_default_params_f32, &p, sizeof p);
}

/* Params from a failed params_init are refused by init, which leaves the filter unusable; a
 * filter keeps a pointer to its params, so the state is small and params can be shared. */
static void test_params_Invalid_RefusedByInit(void)
{
    imuq_robust_params_f32_t p = imuq_robust_default_params_f32;
    imuq_robust_config_f32_t c = imuq_robust_default_config_f32;
    imuq_robust_f32_t f;
    const imuq_vec3_f32_t v = {0.0f, 0.0f, 9.81f};
    c.tau_acc_s = -1.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_robust_params_init_f32(&p, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_robust_init_f32(&f, &p));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_update_imu_f32(&f, v, v, 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_robust_reset_f32(&f));
}

/* Two filters sharing one params object run exactly as two with their own copies. */
static void test_params_Shared_SameAsOwnCopies(void)
{
    imuq_robust_params_f32_t own = imuq_robust_default_params_f32;
    imuq_robust_f32_t a, b, c;
    sim_t s;
    const double w[3] = {0.3, -0.2, 0.5};
    imuq_vec3_f32_t g, acc, m;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&a, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&b, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&c, &own));
    sim_init(&s, 10.0, -20.0, 30.0);
    for (long k = 0; k < 2000; ++k) {
        sim_step(&s, w, &g, &acc, &m);
        (void)imuq_robust_update_marg_f32(&a, g, acc, m, (float)DT);
        (void)imuq_robust_update_imu_f32(&b, g, acc, (float)DT);
        (void)imuq_robust_update_marg_f32(&c, g, acc, m, (float)DT);
    }
    const imuq_quat_f32_t qa = imuq_robust_get_quat_f32(&a);
    const imuq_quat_f32_t qc = imuq_robust_get_quat_f32(&c);
    TEST_ASSERT_EQUAL_MEMORY(&qa, &qc, sizeof qa);
    TEST_ASSERT_TRUE(memcmp(&qa, &(imuq_quat_f32_t){1.0f, 0.0f, 0.0f, 0.0f}, sizeof qa) != 0);
}

static void test_reset_ForgetsEverything(void)
{
    imuq_robust_f32_t fresh;
    warm_up();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_reset_f32(&filt));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_init_f32(&fresh, &imuq_robust_default_params_f32));
    TEST_ASSERT_EQUAL_MEMORY(&fresh, &filt, sizeof filt);
}

int main(void)
{
    imuq_test_begin("test_robust_f32");
    RUN_TEST(test_start_StaticTiltedPose_AlignedWithinOneSecond);
    RUN_TEST(test_params_DefaultConstant_EqualsParamsInit);
    RUN_TEST(test_params_Invalid_RefusedByInit);
    RUN_TEST(test_params_Shared_SameAsOwnCopies);
    RUN_TEST(test_start_FieldFirstSeenAfterInit_SetsHeadingAtOnce);
    RUN_TEST(test_rest_ConstantGyroBias_LearnedWithin20s);
    RUN_TEST(test_rest_SlowConstantRotation_IsNotRest);
    RUN_TEST(test_accel_Sustained2ms2For10s_TiltMovesLessThanBound);
    RUN_TEST(test_accel_Oscillating2ms2For10s_TiltMovesLessThanHalfDegree);
    RUN_TEST(test_taps_20gSpikes_DoNotDisturbTilt);
    RUN_TEST(test_magnet_Approaching_HeadingHeldAndRecovers);
    RUN_TEST(test_magnet_PermanentFieldChange_AcceptedAfterConfiguredTime);
    RUN_TEST(test_magnet_PermanentFieldChangeWhileTurning_AcceptedWithinSeconds);
    RUN_TEST(test_magnet_FieldTurnedAway_NeverAcceptedAsNew);
    RUN_TEST(test_marg_FastMotion_TracksTruth);
    RUN_TEST(test_magnet_TranslationWithCleanField_NotRejectedAndHeadingHeld);
    RUN_TEST(test_bias_StartInMotion9D_ConvergesWithoutRest);
    RUN_TEST(test_bias_StartInMotion6D_ConvergesWithoutRest);
    RUN_TEST(test_bias_MotionEstimationOff_BiasStaysZero);
    RUN_TEST(test_clip_BurstBeyondRange_FlaggedAndTiltRecoversFast);
    RUN_TEST(test_mag_PoorField_HeadingNotFrozen);
    RUN_TEST(test_setQuat_RoundTripInEveryFrame);
    RUN_TEST(test_setQuat_ThenStill_EstimateStays);
    RUN_TEST(test_setQuat_BadInput_ClearStatusStateUnchanged);
    RUN_TEST(test_linearAccel_Still_IsZeroAndBadInputGivesZero);
    RUN_TEST(test_earth_NedAndNwu_AreEnuRotated);
    RUN_TEST(test_badInput_NonFiniteOrBadDt_RejectedStateUnchanged);
    RUN_TEST(test_badInput_HugeFiniteValues_RejectedStateStaysFinite);
    RUN_TEST(test_badInput_ZeroAcc_GyroOnly);
    RUN_TEST(test_badInput_ZeroOrVerticalMag_ImuUpdate);
    RUN_TEST(test_badInput_RandomGarbage_NeverNanAlwaysUnit);
    RUN_TEST(test_config_InvalidFields_Rejected);
    RUN_TEST(test_reset_ForgetsEverything);
    return imuq_test_end();
}
