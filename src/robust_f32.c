/* imuq robust orientation filter, float32. Design and numerics: docs/robust-filter.md.
 * Internally the earth frame is ENU; getters convert to cfg.earth. */
#include "imuq/robust_f32.h"

#include <stddef.h>

#include "imuq_math.h"

#define DEG_F (IMUQ_PI_F / 180.0f)
#define SQRT2_F 1.41421356237309505f
#define SQRT_HALF_F 0.70710678118654752f
#define TWO_PI_F 6.28318530717958648f
/* Below this squared length (m/s^2)^2 the accelerometer is treated as absent. */
#define ACC_MIN_SQ 1e-6f
/* sin^2(0.6 deg): a field closer than this to vertical carries no heading. */
#define MAG_HORIZ_MIN_SQ 1.0966e-4f
/* Relative change of dt that triggers a recomputation of the cached gains. */
#define DT_GAIN_TOL 1e-3f

const imuq_robust_config_f32_t imuq_robust_default_config_f32 = {
    .tau_acc_s = 3.0f,
    .tau_heading_s = 10.0f,
    .rest_tau_s = 0.5f,
    .rest_min_s = 1.5f,
    .rest_gyr_rad_s = 2.0f * DEG_F,
    .rest_acc_m_s2 = 0.5f,
    .rest_rate_rad_s = 4.0f * DEG_F,
    .tau_bias_s = 3.0f,
    .bias_max_rad_s = 2.0f * DEG_F,
    .jerk_m_s2 = 10.0f,
    .jerk_hold_s = 0.03f,
    .tau_mag_ref_s = 20.0f,
    .mag_norm_rel = 0.06f,
    .mag_dip_rad = 0.2f,
    .mag_new_field_s = 60.0f,
    .mag_latency_s = 0.0f,
    .init_s = 1.0f,
    .dt_max_s = 0.5f,
    .earth = IMUQ_EARTH_ENU,
};

/* ---- small private helpers (float[4] quaternions w, x, y, z) ----------------------------- */
static void qmul(const float a[4], const float b[4], float out[4])
{
    const float w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    const float x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    const float y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    const float z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    out[0] = w;
    out[1] = x;
    out[2] = y;
    out[3] = z;
}

/* q normalised in place; a degenerate q (cannot happen from unit inputs) becomes identity. */
static void qnormalize(float q[4])
{
    const float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (n2 > 1e-12f && n2 < 1e12f) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        q[0] *= inv;
        q[1] *= inv;
        q[2] *= inv;
        q[3] *= inv;
    } else {
        q[0] = 1.0f;
        q[1] = 0.0f;
        q[2] = 0.0f;
        q[3] = 0.0f;
    }
}

/* out = R(q) v for unit q: v + 2w (u x v) + 2 u x (u x v). */
static void qrotate(const float q[4], const float v[3], float out[3])
{
    const float tx = 2.0f * (q[2] * v[2] - q[3] * v[1]);
    const float ty = 2.0f * (q[3] * v[0] - q[1] * v[2]);
    const float tz = 2.0f * (q[1] * v[1] - q[2] * v[0]);
    out[0] = v[0] + q[0] * tx + (q[2] * tz - q[3] * ty);
    out[1] = v[1] + q[0] * ty + (q[3] * tx - q[1] * tz);
    out[2] = v[2] + q[0] * tz + (q[1] * ty - q[2] * tx);
}

/* atan2 with |error| < 1.2e-5 rad, odd in y and exact at 0, so a feedback loop driving it to
 * zero has no bias. (0, 0) gives 0. */
static float atan2_approx(float y, float x)
{
    const float ax = IMUQ_FABSF(x);
    const float ay = IMUQ_FABSF(y);
    const float mx = ax > ay ? ax : ay;
    const float mn = ax > ay ? ay : ax;
    if (!(mx > 1e-30f)) {
        return 0.0f;
    }
    const float a = mn / mx;
    const float s = a * a;
    float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
    if (ay > ax) {
        r = IMUQ_HALF_PI_F - r;
    }
    if (x < 0.0f) {
        r = IMUQ_PI_F - r;
    }
    return y < 0.0f ? -r : r;
}

static float wrap_pi(float a)
{
    if (a > IMUQ_PI_F) {
        a -= TWO_PI_F;
    } else if (a < -IMUQ_PI_F) {
        a += TWO_PI_F;
    }
    return a;
}

/* 1 - exp(-dt / tau), accurate also for dt << tau (no cancellation). */
static float first_order_gain(float dt, float tau)
{
    const float x = dt / tau;
    if (x < 0.01f) {
        return x * (1.0f - x * (0.5f - x * (1.0f / 6.0f)));
    }
    return 1.0f - IMUQ_EXPF(-x);
}

static bool finite3(imuq_vec3_f32_t v)
{
    return IMUQ_ISFINITE(v.x) && IMUQ_ISFINITE(v.y) && IMUQ_ISFINITE(v.z);
}

/* Gains for one sample period dt. Acc low-pass: 2nd-order Butterworth by the bilinear
 * transform with prewarping, w_c = sqrt(2) / tau_acc, C = tan(w_c dt / 2), written in the
 * increment form of the trapezoidal rule (see docs): dp = k_e (e0 + e1) - k_p p. */
static void update_gains(imuq_robust_f32_t *s, float dt)
{
    const imuq_robust_config_f32_t *c = &s->cfg;
    const float half = 0.5f * dt * (SQRT2_F / c->tau_acc_s);
    const float cc = IMUQ_SINF(half) / IMUQ_COSF(half);
    const float d = 1.0f + SQRT2_F * cc + cc * cc;
    s->k_e = cc * cc / d;
    s->k_p = (2.0f * SQRT2_F * cc + 2.0f * cc * cc) / d;
    s->k_rest = first_order_gain(dt, c->rest_tau_s);
    s->k_bias = first_order_gain(dt, c->tau_bias_s);
    s->k_ref = first_order_gain(dt, c->tau_mag_ref_s);
    s->k_head = first_order_gain(dt, c->tau_heading_s);
    s->dt_c = dt;
}

static bool in_range(float v, float lo, float hi)
{
    return IMUQ_ISFINITE(v) && v >= lo && v <= hi;
}

static bool config_valid(const imuq_robust_config_f32_t *c)
{
    return in_range(c->tau_acc_s, 0.05f, 100.0f) && in_range(c->tau_heading_s, 0.05f, 1000.0f) &&
           in_range(c->rest_tau_s, 0.01f, 10.0f) && in_range(c->rest_min_s, 0.0f, 100.0f) &&
           in_range(c->rest_gyr_rad_s, 1e-9f, 10.0f) && in_range(c->rest_acc_m_s2, 1e-9f, 100.0f) &&
           in_range(c->rest_rate_rad_s, 1e-9f, 10.0f) && in_range(c->tau_bias_s, 0.01f, 1000.0f) &&
           in_range(c->bias_max_rad_s, 0.0f, 1.0f) && in_range(c->jerk_m_s2, 1e-9f, 1e6f) &&
           in_range(c->jerk_hold_s, 0.0f, 10.0f) && in_range(c->tau_mag_ref_s, 0.1f, 10000.0f) &&
           in_range(c->mag_norm_rel, 1e-6f, 1.0f) && in_range(c->mag_dip_rad, 1e-6f, 1.5f) &&
           in_range(c->mag_new_field_s, 0.1f, 10000.0f) &&
           in_range(c->mag_latency_s, -0.1f, 0.1f) && in_range(c->init_s, 0.0f, 10.0f) &&
           in_range(c->dt_max_s, 1e-6f, 10.0f) &&
           (c->earth == IMUQ_EARTH_ENU || c->earth == IMUQ_EARTH_NED || c->earth == IMUQ_EARTH_NWU);
}

static void reset_state(imuq_robust_f32_t *s)
{
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = 0.0f;
        s->gyr_lp[i] = 0.0f;
        s->acc_lp[i] = 0.0f;
        s->lp_y[i] = 0.0f;
        s->lp_p[i] = 0.0f;
        s->lp_u[i] = 0.0f;
        s->acc_prev[i] = 0.0f;
    }
    s->qg[0] = 1.0f;
    s->qa[0] = 1.0f;
    for (int i = 1; i < 4; ++i) {
        s->qg[i] = 0.0f;
        s->qa[i] = 0.0f;
    }
    s->delta = 0.0f;
    s->mag_norm = 0.0f;
    s->mag_dip = 0.0f;
    s->cand_norm = 0.0f;
    s->cand_dip = 0.0f;
    s->rest_t = 0.0f;
    s->gate_t = 0.0f;
    s->reject_t = 0.0f;
    s->t = 0.0f;
    s->acc_n = 0.0f;
    s->mag_n = 0.0f;
    s->dt_c = 0.0f;
    s->k_e = 0.0f;
    s->k_p = 0.0f;
    s->k_rest = 0.0f;
    s->k_bias = 0.0f;
    s->k_ref = 0.0f;
    s->k_head = 0.0f;
    s->flags = 0u;
    s->rejected = 0u;
}

imuq_status_t imuq_robust_init_f32(imuq_robust_f32_t *self, const imuq_robust_config_f32_t *cfg)
{
    if (self == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    if (!config_valid(cfg)) {
        return IMUQ_ERR_CONFIG;
    }
    self->cfg = *cfg;
    reset_state(self);
    self->ready = 1u;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_reset_f32(imuq_robust_f32_t *self)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    reset_state(self);
    return IMUQ_OK;
}

/* Rest detection and bias learning; returns the flags it sets. */
static uint32_t rest_step(imuq_robust_f32_t *s, const float g[3], const float a[3], bool acc_ok,
                          float dt)
{
    const imuq_robust_config_f32_t *c = &s->cfg;
    const float k = s->k_rest;
    float dg2 = 0.0f;
    float da2 = 0.0f;
    float dr2 = 0.0f;
    for (int i = 0; i < 3; ++i) {
        s->gyr_lp[i] += k * (g[i] - s->gyr_lp[i]);
        const float dg = g[i] - s->gyr_lp[i];
        const float dr = s->gyr_lp[i] - s->bias[i];
        dg2 += dg * dg;
        dr2 += dr * dr;
        if (acc_ok) {
            s->acc_lp[i] += k * (a[i] - s->acc_lp[i]);
            const float da = a[i] - s->acc_lp[i];
            da2 += da * da;
        }
    }
    if (acc_ok && dg2 < c->rest_gyr_rad_s * c->rest_gyr_rad_s &&
        da2 < c->rest_acc_m_s2 * c->rest_acc_m_s2 &&
        dr2 < c->rest_rate_rad_s * c->rest_rate_rad_s) {
        if (s->rest_t < c->rest_min_s) {
            s->rest_t += dt;
        }
    } else {
        s->rest_t = 0.0f;
    }
    if (!(s->rest_t >= c->rest_min_s)) {
        return 0u;
    }
    float b2 = 0.0f;
    for (int i = 0; i < 3; ++i) {
        s->bias[i] += s->k_bias * (s->gyr_lp[i] - s->bias[i]);
        b2 += s->bias[i] * s->bias[i];
    }
    if (b2 > c->bias_max_rad_s * c->bias_max_rad_s) {
        const float f = c->bias_max_rad_s / IMUQ_SQRTF(b2);
        for (int i = 0; i < 3; ++i) {
            s->bias[i] *= f;
        }
    }
    return IMUQ_ROBUST_FLAG_AT_REST | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* q_g <- q_g (x) exp((0, w dt / 2)), exact exponential map (series below 0.1 rad half-angle). */
static void strapdown(imuq_robust_f32_t *s, const float w[3], float dt)
{
    const float hx = 0.5f * dt * w[0];
    const float hy = 0.5f * dt * w[1];
    const float hz = 0.5f * dt * w[2];
    const float p2 = hx * hx + hy * hy + hz * hz;
    float cs;
    float sc;
    if (p2 < 0.01f) {
        cs = 1.0f - p2 * (0.5f - p2 * (1.0f / 24.0f - p2 * (1.0f / 720.0f)));
        sc = 1.0f - p2 * (1.0f / 6.0f - p2 * (1.0f / 120.0f - p2 * (1.0f / 5040.0f)));
    } else {
        const float p = IMUQ_SQRTF(p2);
        cs = IMUQ_COSF(p);
        sc = IMUQ_SINF(p) / p;
    }
    const float dq[4] = {cs, sc * hx, sc * hy, sc * hz};
    qmul(s->qg, dq, s->qg);
    qnormalize(s->qg);
}

/* Accelerometer: jerk gate, low-pass in the quasi-inertial frame, tilt correction of q_a. */
static uint32_t acc_step(imuq_robust_f32_t *s, const float a[3], float dt)
{
    const imuq_robust_config_f32_t *c = &s->cfg;
    uint32_t fl = 0u;
    float ai[3];
    qrotate(s->qg, a, ai);
    const float dx = a[0] - s->acc_prev[0];
    const float dy = a[1] - s->acc_prev[1];
    const float dz = a[2] - s->acc_prev[2];
    const bool jerk = s->acc_n > 0.0f && dx * dx + dy * dy + dz * dz > c->jerk_m_s2 * c->jerk_m_s2;
    s->acc_prev[0] = a[0];
    s->acc_prev[1] = a[1];
    s->acc_prev[2] = a[2];
    if (jerk) {
        s->gate_t = c->jerk_hold_s;
    }
    if (s->gate_t > 0.0f) {
        s->gate_t -= dt;
        fl |= IMUQ_ROBUST_FLAG_ACC_GATED;
    } else if (s->t < c->init_s || s->acc_n < 1.0f) {
        /* initial alignment: running mean, rate state zero */
        s->acc_n += 1.0f;
        const float k = 1.0f / s->acc_n;
        for (int i = 0; i < 3; ++i) {
            s->lp_y[i] += k * (ai[i] - s->lp_y[i]);
            s->lp_p[i] = 0.0f;
            s->lp_u[i] = ai[i];
        }
    } else {
        /* Trapezoidal (bilinear) Butterworth in increment form: the states are the output y
         * and p = (dt/2) dy/dt, both updated by small increments computed from differences,
         * so no coefficient near 1 multiplies a large state (see docs/robust-filter.md). */
        for (int i = 0; i < 3; ++i) {
            const float e0 = s->lp_u[i] - s->lp_y[i];
            const float e1 = ai[i] - s->lp_y[i];
            const float dp = s->k_e * (e0 + e1) - s->k_p * s->lp_p[i];
            s->lp_y[i] += 2.0f * s->lp_p[i] + dp;
            s->lp_p[i] += dp;
            s->lp_u[i] = ai[i];
        }
    }
    /* tilt: rotate q_a so that R(q_a) y points up */
    float v[3];
    qrotate(s->qa, s->lp_y, v);
    const float n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (n2 > ACC_MIN_SQ) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        const float vz = v[2] * inv;
        float corr[4];
        if (vz > -0.999999f) {
            const float w = IMUQ_SQRTF(0.5f * (1.0f + vz));
            const float f = 0.5f * inv / w;
            corr[0] = w;
            corr[1] = v[1] * f;
            corr[2] = -v[0] * f;
            corr[3] = 0.0f;
        } else {
            corr[0] = 0.0f;
            corr[1] = 1.0f;
            corr[2] = 0.0f;
            corr[3] = 0.0f;
        }
        qmul(corr, s->qa, s->qa);
        qnormalize(s->qa);
    }
    return fl;
}

/* Magnetometer: disturbance weighting, reference learning, heading. Returns flags. */
static uint32_t mag_step(imuq_robust_f32_t *s, const float m_in[3], const float w[3], float dt)
{
    const imuq_robust_config_f32_t *c = &s->cfg;
    float m[3] = {m_in[0], m_in[1], m_in[2]};
    if (c->mag_latency_s > 0.0f || c->mag_latency_s < 0.0f) {
        const float td = c->mag_latency_s;
        m[0] += td * (m_in[1] * w[2] - m_in[2] * w[1]);
        m[1] += td * (m_in[2] * w[0] - m_in[0] * w[2]);
        m[2] += td * (m_in[0] * w[1] - m_in[1] * w[0]);
    }
    float mi[3];
    float me[3];
    qrotate(s->qg, m, mi);
    qrotate(s->qa, mi, me);
    const float h2 = me[0] * me[0] + me[1] * me[1];
    const float n2 = h2 + me[2] * me[2];
    if (!(n2 > 1e-20f) || !(h2 > MAG_HORIZ_MIN_SQ * n2)) {
        return IMUQ_ROBUST_FLAG_IMU_ONLY;
    }
    const float hn = IMUQ_SQRTF(h2);
    const float norm = IMUQ_SQRTF(n2);
    const float dip = atan2_approx(me[2], hn);
    const float err = wrap_pi(atan2_approx(me[0], me[1]) - s->delta);
    uint32_t fl = 0u;
    if (s->mag_n < 1.0f || s->t < c->init_s) {
        s->mag_n += 1.0f;
        const float k = 1.0f / s->mag_n;
        s->mag_norm += k * (norm - s->mag_norm);
        s->mag_dip += k * (dip - s->mag_dip);
        s->cand_norm = s->mag_norm;
        s->cand_dip = s->mag_dip;
        s->delta = wrap_pi(s->delta + k * err);
        return 0u;
    }
    const float dn = (norm - s->mag_norm) / (c->mag_norm_rel * s->mag_norm);
    const float dd = (dip - s->mag_dip) / c->mag_dip_rad;
    const float wn = 1.0f - dn * dn;
    const float wd = 1.0f - dd * dd;
    float wt = 0.0f;
    if (wn > 0.0f && wd > 0.0f) {
        wt = wn * wd;
        const float k = s->k_ref * wt;
        s->mag_norm += k * (norm - s->mag_norm);
        s->mag_dip += k * (dip - s->mag_dip);
        s->cand_norm = norm;
        s->cand_dip = dip;
        s->reject_t = 0.0f;
    } else {
        fl |= IMUQ_ROBUST_FLAG_MAG_REJECTED;
        /* a new field is a candidate while it stays within the thresholds of itself */
        const float cn = (norm - s->cand_norm) / (c->mag_norm_rel * s->cand_norm);
        const float cd = (dip - s->cand_dip) / c->mag_dip_rad;
        if (cn * cn < 1.0f && cd * cd < 1.0f) {
            s->cand_norm += s->k_ref * (norm - s->cand_norm);
            s->cand_dip += s->k_ref * (dip - s->cand_dip);
            s->reject_t += dt;
            if (s->reject_t >= c->mag_new_field_s) {
                s->mag_norm = s->cand_norm;
                s->mag_dip = s->cand_dip;
                s->reject_t = 0.0f;
                fl |= IMUQ_ROBUST_FLAG_MAG_NEW_FIELD;
            }
        } else {
            s->cand_norm = norm;
            s->cand_dip = dip;
            s->reject_t = 0.0f;
        }
    }
    s->delta = wrap_pi(s->delta + s->k_head * wt * err);
    return fl;
}

static imuq_status_t update(imuq_robust_f32_t *self, imuq_vec3_f32_t gyr, imuq_vec3_f32_t acc,
                            const imuq_vec3_f32_t *mag, float dt)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    const uint32_t keep = self->flags & IMUQ_ROBUST_FLAG_INITIALISED;
    imuq_status_t st = IMUQ_OK;
    if (!finite3(gyr) || !finite3(acc) || (mag != NULL && !finite3(*mag)) || !IMUQ_ISFINITE(dt)) {
        st = IMUQ_ERR_NOT_FINITE;
    } else if (!(dt > 0.0f) || dt > self->cfg.dt_max_s) {
        st = IMUQ_ERR_RANGE;
    }
    if (st != IMUQ_OK) {
        if (self->rejected < UINT32_MAX) {
            self->rejected++;
        }
        self->flags = keep | IMUQ_ROBUST_FLAG_REJECTED;
        return st;
    }
    const float d = dt - self->dt_c;
    if (d > DT_GAIN_TOL * self->dt_c || d < -DT_GAIN_TOL * self->dt_c) {
        update_gains(self, dt);
    }
    const float g[3] = {gyr.x, gyr.y, gyr.z};
    const float a[3] = {acc.x, acc.y, acc.z};
    const bool acc_ok = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] > ACC_MIN_SQ;
    uint32_t fl = keep;
    if (self->t <= 0.0f) {
        /* first valid sample: the rest low-passes start at the sample */
        for (int i = 0; i < 3; ++i) {
            self->gyr_lp[i] = g[i];
            self->acc_lp[i] = a[i];
        }
    }
    fl |= rest_step(self, g, a, acc_ok, dt);
    const float w[3] = {g[0] - self->bias[0], g[1] - self->bias[1], g[2] - self->bias[2]};
    strapdown(self, w, dt);
    if (acc_ok) {
        fl |= acc_step(self, a, dt);
        fl |= IMUQ_ROBUST_FLAG_INITIALISED;
    } else {
        fl |= IMUQ_ROBUST_FLAG_GYRO_ONLY;
    }
    if (mag != NULL) {
        const float m[3] = {mag->x, mag->y, mag->z};
        if (self->acc_n > 0.0f) {
            fl |= mag_step(self, m, w, dt);
        } else {
            fl |= IMUQ_ROBUST_FLAG_IMU_ONLY;
        }
    }
    if (self->t < self->cfg.init_s) {
        self->t += dt;
    }
    if (self->t <= 0.0f) {
        self->t = dt; /* init_s == 0: still mark the first sample as done */
    }
    self->flags = fl;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_update_imu_f32(imuq_robust_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                         imuq_vec3_f32_t acc_m_s2, float dt_s)
{
    return update(self, gyr_rad_s, acc_m_s2, NULL, dt_s);
}

imuq_status_t imuq_robust_update_marg_f32(imuq_robust_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                          imuq_vec3_f32_t acc_m_s2, imuq_vec3_f32_t mag,
                                          float dt_s)
{
    return update(self, gyr_rad_s, acc_m_s2, &mag, dt_s);
}

/* Estimate in ENU as float[4]. */
static void quat_enu(const imuq_robust_f32_t *s, float q[4])
{
    const float h = 0.5f * s->delta;
    const float qz[4] = {IMUQ_COSF(h), 0.0f, 0.0f, IMUQ_SINF(h)};
    float t[4];
    qmul(s->qa, s->qg, t);
    qmul(qz, t, q);
    qnormalize(q);
}

imuq_quat_f32_t imuq_robust_get_quat_f32(const imuq_robust_f32_t *self)
{
    imuq_quat_f32_t out = {1.0f, 0.0f, 0.0f, 0.0f};
    if (self == NULL || self->ready != 1u) {
        return out;
    }
    float q[4];
    quat_enu(self, q);
    if (self->cfg.earth == IMUQ_EARTH_NWU) {
        const float r[4] = {SQRT_HALF_F, 0.0f, 0.0f, -SQRT_HALF_F};
        qmul(r, q, q);
    } else if (self->cfg.earth == IMUQ_EARTH_NED) {
        const float r[4] = {0.0f, SQRT_HALF_F, SQRT_HALF_F, 0.0f};
        qmul(r, q, q);
    }
    qnormalize(q);
    out.w = q[0];
    out.x = q[1];
    out.y = q[2];
    out.z = q[3];
    return out;
}

imuq_status_t imuq_robust_get_euler_f32(const imuq_robust_f32_t *self, imuq_euler_f32_t *out)
{
    if (self == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    return imuq_quat_to_euler_f32(imuq_robust_get_quat_f32(self), out);
}

imuq_vec3_f32_t imuq_robust_get_gravity_f32(const imuq_robust_f32_t *self)
{
    imuq_vec3_f32_t up = {0.0f, 0.0f, 1.0f};
    if (self == NULL || self->ready != 1u) {
        return up;
    }
    float q[4];
    quat_enu(self, q);
    /* R(q)^T (0, 0, 1): the third row of R(q) */
    up.x = 2.0f * (q[1] * q[3] - q[0] * q[2]);
    up.y = 2.0f * (q[2] * q[3] + q[0] * q[1]);
    up.z = q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3];
    return up;
}

imuq_vec3_f32_t imuq_robust_get_bias_f32(const imuq_robust_f32_t *self)
{
    imuq_vec3_f32_t b = {0.0f, 0.0f, 0.0f};
    if (self != NULL && self->ready == 1u) {
        b.x = self->bias[0];
        b.y = self->bias[1];
        b.z = self->bias[2];
    }
    return b;
}

uint32_t imuq_robust_get_flags_f32(const imuq_robust_f32_t *self)
{
    return self == NULL ? 0u : self->flags;
}

uint32_t imuq_robust_get_rejected_f32(const imuq_robust_f32_t *self)
{
    return self == NULL ? 0u : self->rejected;
}
