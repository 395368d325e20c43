/* host_sim: the built-in synthetic IMU scenario (see scenario.h). */
#include <math.h>
#include <string.h>

#include "sim/scenario.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define G0 9.80665

imuq_scenario_config_t imuq_scenario_default_config(void)
{
    imuq_scenario_config_t c;
    memset(&c, 0, sizeof c);
    c.rate_hz = 200.0;
    c.duration_s = 20.0;
    c.seed = 1U;
    c.gyro_noise_rad_s = 0.003;
    c.gyro_bias_rad_s[0] = 0.010;
    c.gyro_bias_rad_s[1] = -0.007;
    c.gyro_bias_rad_s[2] = 0.004;
    c.gyro_lsb_rad_s = 2000.0 * DEG / 32768.0;
    c.acc_noise_m_s2 = 0.03;
    c.acc_lsb_m_s2 = 8.0 * G0 / 32768.0;
    c.mag_noise_ut = 0.4;
    c.mag_lsb_ut = 0.15;
    c.mag_field_ut = 50.0;
    c.mag_dip_deg = 60.0;
    c.translate = true;
    c.rest_s = 2.0;
    c.ramp_s = 1.0;
    return c;
}

int imuq_scenario_init(imuq_scenario_t *s, const imuq_scenario_config_t *cfg)
{
    if (s == NULL || cfg == NULL || !(cfg->rate_hz > 0.0) || !(cfg->duration_s > 0.0) ||
        !isfinite(cfg->rate_hz) || !isfinite(cfg->duration_s) || !(cfg->rest_s >= 0.0) ||
        !(cfg->rest_s < 1e6) || !(cfg->ramp_s >= 0.0) || !(cfg->ramp_s < 1e6) ||
        cfg->rate_hz * cfg->duration_s > 1e9) {
        return -1;
    }
    s->cfg = *cfg;
    /* xorshift needs a non-zero state: force the low bit */
    s->rng = (cfg->seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL) | 1U;
    s->index = 0U;
    s->count = (uint64_t)floor(cfg->rate_hz * cfg->duration_s + 0.5);
    return 0;
}

/* xorshift64* and Box-Muller: deterministic Gaussian noise. */
static double uniform01(uint64_t *st)
{
    uint64_t x = *st;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *st = x;
    return ((double)((x * 0x2545F4914F6CDD1DULL) >> 11) + 0.5) / 9007199254740992.0;
}

static double gauss(uint64_t *st)
{
    double u1 = uniform01(st);
    double u2 = uniform01(st);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

static double wrap_pi(double a)
{
    while (a > PI) {
        a -= 2.0 * PI;
    }
    while (a <= -PI) {
        a += 2.0 * PI;
    }
    return a;
}

/* Motion envelope: 0 during the rest phase, then a smoothstep u^2 (3 - 2u) over ramp_s up to
 * 1, so angles, rates, velocity and position all start from rest continuously. e[0..2]: value,
 * first and second time derivative. */
static void envelope(const imuq_scenario_config_t *cfg, double tm, double e[3])
{
    if (tm < 0.0) {
        e[0] = 0.0;
        e[1] = 0.0;
        e[2] = 0.0;
    } else if (tm >= cfg->ramp_s) {
        e[0] = 1.0;
        e[1] = 0.0;
        e[2] = 0.0;
    } else {
        const double r = cfg->ramp_s;
        const double u = tm / r;
        e[0] = u * u * (3.0 - 2.0 * u);
        e[1] = 6.0 * u * (1.0 - u) / r;
        e[2] = 6.0 * (1.0 - 2.0 * u) / (r * r);
    }
}

void imuq_scenario_truth(const imuq_scenario_config_t *cfg, double t_s, double q[4],
                         double euler_rad[3], double gyr_rad_s[3], double acc_lin_e[3])
{
    const double wr = 2.0 * PI * 0.23;
    const double wp = 2.0 * PI * 0.17;
    const double wy = 2.0 * PI * 0.045;
    const double tm = t_s - cfg->rest_s; /* motion time */
    double env[3];
    double phi0;
    double theta0;
    double psi0;
    double phi;
    double theta;
    double psi;
    double dphi;
    double dtheta;
    double dpsi;
    double cr;
    double sr;
    double cp;
    double sp;
    double cy;
    double sy;
    envelope(cfg, tm, env);
    /* motion angles (envelope 1) and their rates, then scaled by the envelope */
    phi0 = 35.0 * DEG * sin(wr * tm);
    theta0 = 25.0 * DEG * sin(wp * tm + 0.6);
    psi0 = 100.0 * DEG * sin(wy * tm) + 4.0 * DEG * tm;
    phi = env[0] * phi0;
    theta = env[0] * theta0;
    psi = env[0] * psi0;
    dphi = env[1] * phi0 + env[0] * 35.0 * DEG * wr * cos(wr * tm);
    dtheta = env[1] * theta0 + env[0] * 25.0 * DEG * wp * cos(wp * tm + 0.6);
    dpsi = env[1] * psi0 + env[0] * (100.0 * DEG * wy * cos(wy * tm) + 4.0 * DEG);
    cr = cos(phi / 2.0);
    sr = sin(phi / 2.0);
    cp = cos(theta / 2.0);
    sp = sin(theta / 2.0);
    cy = cos(psi / 2.0);
    sy = sin(psi / 2.0);
    /* q = qz(yaw) qy(pitch) qx(roll) */
    q[0] = cy * cp * cr + sy * sp * sr;
    q[1] = cy * cp * sr - sy * sp * cr;
    q[2] = cy * sp * cr + sy * cp * sr;
    q[3] = sy * cp * cr - cy * sp * sr;
    euler_rad[0] = phi;
    euler_rad[1] = theta;
    euler_rad[2] = wrap_pi(psi);
    /* body rates from ZYX Euler rates */
    gyr_rad_s[0] = dphi - sin(theta) * dpsi;
    gyr_rad_s[1] = cos(phi) * dtheta + sin(phi) * cos(theta) * dpsi;
    gyr_rad_s[2] = -sin(phi) * dtheta + cos(phi) * cos(theta) * dpsi;
    if (cfg->translate) {
        /* position p_i = env A_i sin(f_i tm + c_i); acceleration is its second derivative */
        static const double amp[3] = {0.4, 0.3, 0.15};
        static const double hz[3] = {0.35, 0.5, 0.8};
        static const double ph[3] = {0.0, 0.4, 1.1};
        int i;
        for (i = 0; i < 3; ++i) {
            const double f = 2.0 * PI * hz[i];
            const double sn = amp[i] * sin(f * tm + ph[i]);
            const double cs = amp[i] * f * cos(f * tm + ph[i]);
            acc_lin_e[i] = env[2] * sn + 2.0 * env[1] * cs - env[0] * f * f * sn;
        }
    } else {
        acc_lin_e[0] = 0.0;
        acc_lin_e[1] = 0.0;
        acc_lin_e[2] = 0.0;
    }
}

/* v_S = R(q)^T v_E */
static void rotate_to_sensor(const double q[4], const double ve[3], double vs[3])
{
    const double w = q[0];
    const double x = q[1];
    const double y = q[2];
    const double z = q[3];
    const double r[3][3] = {
        {1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)},
        {2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)},
        {2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)}};
    int i;
    for (i = 0; i < 3; ++i) {
        vs[i] = r[0][i] * ve[0] + r[1][i] * ve[1] + r[2][i] * ve[2];
    }
}

/* Quantises v to an int16 count of lsb (clipped); returns 1 when clipped. */
static int quantise(double v, double lsb, int16_t *raw, float *out)
{
    double c;
    int clipped = 0;
    if (!(lsb > 0.0)) {
        *raw = 0;
        *out = (float)v;
        return 0;
    }
    c = floor(v / lsb + 0.5);
    if (c > 32767.0) {
        c = 32767.0;
        clipped = 1;
    } else if (c < -32768.0) {
        c = -32768.0;
        clipped = 1;
    }
    *raw = (int16_t)c;
    *out = (float)(c * lsb);
    return clipped;
}

int imuq_scenario_next(imuq_scenario_t *s, imuq_scenario_sample_t *o)
{
    const imuq_scenario_config_t *c = &s->cfg;
    double spec_e[3];
    double v[3];
    double mag_e[3];
    int i;
    if (s->index >= s->count) {
        return 0;
    }
    memset(o, 0, sizeof *o);
    o->t_s = (double)s->index / c->rate_hz;
    imuq_scenario_truth(c, o->t_s, o->q, o->euler_rad, o->gyr_true, o->acc_lin_e);
    /* gyro */
    for (i = 0; i < 3; ++i) {
        double g = o->gyr_true[i] + c->gyro_bias_rad_s[i] + c->gyro_noise_rad_s * gauss(&s->rng);
        o->saturated += (uint32_t)quantise(g, c->gyro_lsb_rad_s, &o->raw_gyr[i], &o->gyr[i]);
    }
    /* accelerometer: specific force a - g_E, g_E = (0, 0, -g0) in ENU */
    spec_e[0] = o->acc_lin_e[0];
    spec_e[1] = o->acc_lin_e[1];
    spec_e[2] = o->acc_lin_e[2] + G0;
    rotate_to_sensor(o->q, spec_e, v);
    for (i = 0; i < 3; ++i) {
        double a = v[i] + c->acc_noise_m_s2 * gauss(&s->rng);
        o->saturated += (uint32_t)quantise(a, c->acc_lsb_m_s2, &o->raw_acc[i], &o->acc[i]);
    }
    /* magnetometer */
    mag_e[0] = 0.0;
    mag_e[1] = c->mag_field_ut * cos(c->mag_dip_deg * DEG);
    mag_e[2] = -c->mag_field_ut * sin(c->mag_dip_deg * DEG);
    rotate_to_sensor(o->q, mag_e, v);
    for (i = 0; i < 3; ++i) {
        double m = v[i] + c->mag_noise_ut * gauss(&s->rng);
        o->saturated += (uint32_t)quantise(m, c->mag_lsb_ut, &o->raw_mag[i], &o->mag[i]);
    }
    ++s->index;
    return 1;
}
