/* imuq robust orientation filter, float32. Design and numerics: docs/robust-filter.md.
 * Internally the earth frame is ENU; getters convert to cfg.earth. */
#include "imuq/robust_f32.h"

#include <stddef.h>

#include "imuq_math.h"

/* The filter is written for fused multiply-add: on cores with a single-precision FMA
 * (Cortex-M4F/M7) it saves about 100 of the ~990 instructions of a MARG update. ISO C mode
 * (-std=c99) turns contraction off, so the fused sites are spelled out with IMUQ_FMAF
 * (imuq_math.h: one fused instruction where the FPU has it, a * b + c elsewhere). The results
 * differ from an FMA-less host only at rounding level (the tests hold on both). */
#define FMA(a, b, c) IMUQ_FMAF(a, b, c)

#define DEG_F (IMUQ_PI_F / 180.0f)
#define SQRT2_F 1.41421356237309505f
#define SQRT_HALF_F 0.70710678118654752f
#define TWO_PI_F 6.28318530717958648f
/* Largest accepted input norms (squared): 1000 rad/s, 1e4 m/s^2 (1000 g), 1e12 in the
 * magnetometer's unit. Beyond them a sample is rejected (IMUQ_ERR_RANGE): no sensor reads
 * that, and every square and low-pass state stays far from FLT_MAX. */
#define GYR_MAX_SQ 1e6f
#define ACC_MAX_SQ 1e8f
#define MAG_MAX_SQ 1e24f
/* The stand-alone low-pass (imuq_robust_lp2_*) ignores inputs at or above this magnitude: the
 * output of a stable filter stays within ~1.1 times its inputs, so no state can overflow. */
#define LP2_ABS_MAX 1e30f
/* Below this squared length (m/s^2)^2 the accelerometer is treated as absent. */
#define ACC_MIN_SQ 1e-6f
/* sin^2(0.6 deg): a field closer than this to vertical carries no heading. */
#define MAG_HORIZ_MIN_SQ 1.0966e-4f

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
    const float a0 = a[0];
    const float a1 = a[1];
    const float a2 = a[2];
    const float a3 = a[3];
    const float b0 = b[0];
    const float b1 = b[1];
    const float b2 = b[2];
    const float b3 = b[3];
    out[0] = FMA(-a3, b3, FMA(-a2, b2, FMA(-a1, b1, a0 * b0)));
    out[1] = FMA(-a3, b2, FMA(a2, b3, FMA(a1, b0, a0 * b1)));
    out[2] = FMA(a3, b1, FMA(a2, b0, FMA(-a1, b3, a0 * b2)));
    out[3] = FMA(a3, b0, FMA(-a2, b1, FMA(a1, b2, a0 * b3)));
}

/* a (x) b for a with a[3] == 0 (the tilt correction has no vertical part) */
static void qmul_z0(const float a[4], const float b[4], float out[4])
{
    const float a0 = a[0];
    const float a1 = a[1];
    const float a2 = a[2];
    const float b0 = b[0];
    const float b1 = b[1];
    const float b2 = b[2];
    const float b3 = b[3];
    out[0] = FMA(-a2, b2, FMA(-a1, b1, a0 * b0));
    out[1] = FMA(a2, b3, FMA(a1, b0, a0 * b1));
    out[2] = FMA(a2, b0, FMA(-a1, b3, a0 * b2));
    out[3] = FMA(-a2, b1, FMA(a1, b2, a0 * b3));
}

/* q normalised in place; a degenerate q (cannot happen from unit inputs) becomes identity. */
static void qnormalize(float q[4])
{
    const float w = q[0];
    const float x = q[1];
    const float y = q[2];
    const float z = q[3];
    const float n2 = FMA(z, z, FMA(y, y, FMA(x, x, w * w)));
    if (n2 > 1e-12f && n2 < 1e12f) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        q[0] = w * inv;
        q[1] = x * inv;
        q[2] = y * inv;
        q[3] = z * inv;
    } else {
        q[0] = 1.0f;
        q[1] = 0.0f;
        q[2] = 0.0f;
        q[3] = 0.0f;
    }
}

/* out = R(q) v for unit q: v + 2w (u x v) + 2 u x (u x v). Inputs are read into locals
 * first (out may alias v, and the compiler need not reload after each store). */
static void qrotate(const float q[4], const float v[3], float out[3])
{
    const float w = q[0];
    const float x = q[1];
    const float y = q[2];
    const float z = q[3];
    const float vx = v[0];
    const float vy = v[1];
    const float vz = v[2];
    const float tx = 2.0f * FMA(y, vz, -z * vy);
    const float ty = 2.0f * FMA(z, vx, -x * vz);
    const float tz = 2.0f * FMA(x, vy, -y * vx);
    out[0] = FMA(w, tx, vx) + FMA(y, tz, -z * ty);
    out[1] = FMA(w, ty, vy) + FMA(z, tx, -x * tz);
    out[2] = FMA(w, tz, vz) + FMA(x, ty, -y * tx);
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
    float r = FMA(FMA(FMA(-0.0464964749f, s, 0.15931422f), s, -0.327622764f) * s, a, a);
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
    } else {
        /* within [-pi, pi] */
    }
    return a;
}

/* x - x is 0 for finite x and NaN for NaN or +-Inf (IEEE 754; imuq is never built with
 * -ffinite-math-only): summing the probes checks many values with one comparison. */
static float probe3(imuq_vec3_f32_t v)
{
    return (v.x - v.x) + (v.y - v.y) + (v.z - v.z);
}

static float sq3(imuq_vec3_f32_t v)
{
    return FMA(v.z, v.z, FMA(v.y, v.y, v.x * v.x));
}

/* 2nd-order Butterworth low-pass, bilinear transform with prewarping: w_c = sqrt(2) / tau,
 * C = tan(w_c dt / 2), D = 1 + sqrt(2) C + C^2 (the textbook biquad b0 = C^2 / D, ...).
 * Increment form of the same system (trapezoidal rule on y' = v, v' = w^2 (x - y) - sqrt(2) w v
 * with p = (dt / 2) v): dp = k_e (e0 + e1) - k_p p, y += 2 p + dp, p += dp, where e0 = x_prev - y
 * and e1 = x - y. Every product is of a small gain with a small difference, and no coefficient
 * near 1 ever multiplies the large output y (docs/robust-filter.md, "Numerics"). */
static inline void lp2_gains(float half_wc, float dt, float *k_e, float *k_p)
{
    const float x = half_wc * dt;
    /* C = tan(x): x < 0.1 rad at any sane rate (tau >= 20 dt); the series' next term is
     * 2x^5/15 < 1.4e-6 relative */
    const float cc = x < 0.1f ? x * FMA(x * x, 1.0f / 3.0f, 1.0f) : IMUQ_SINF(x) / IMUQ_COSF(x);
    const float inv_d = 1.0f / FMA(cc, cc, FMA(SQRT2_F, cc, 1.0f));
    *k_e = cc * cc * inv_d;
    *k_p = FMA(2.0f * SQRT2_F, cc, 2.0f * cc * cc) * inv_d;
}

static inline void lp2_step(float k_e, float k_p, float *y, float *lo, float *p, float *u, float x)
{
    const float y0 = *y;
    const float p0 = *p;
    const float dp = FMA(-k_p, p0, k_e * ((*u - y0) + (x - y0)));
    /* y += increment with error feedback (Fast2Sum, |y| >= |inc|): the increment is ~1e-5 of
     * y and varies slowly, so plain rounding errs the same way for thousands of samples */
    const float inc = FMA(2.0f, p0, dp) + *lo;
    const float yn = y0 + inc;
    *lo = inc - (yn - y0);
    *y = yn;
    *p = p0 + dp;
    *u = x;
}

imuq_status_t imuq_robust_lp2_init_f32(imuq_robust_lp2_f32_t *lp, float tau_s, float dt_s, float y0)
{
    if (lp == NULL) {
        return IMUQ_ERR_NULL;
    }
    lp->y = 0.0f;
    lp->lo = 0.0f;
    lp->p = 0.0f;
    lp->u = 0.0f;
    lp->k_e = 0.0f;
    lp->k_p = 0.0f;
    if (!IMUQ_ISFINITE(tau_s) || !IMUQ_ISFINITE(dt_s) || !IMUQ_ISFINITE(y0)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    if (!(dt_s > 0.0f) || !(tau_s >= dt_s) || !(IMUQ_FABSF(y0) < LP2_ABS_MAX)) {
        return IMUQ_ERR_RANGE;
    }
    /* x = (sqrt(1/2) / tau) dt formed as sqrt(1/2) (dt / tau): dt / tau is in (0, 1] for every
     * accepted pair, while 1 / tau overflows for tau below ~2e-39 */
    lp2_gains(SQRT_HALF_F * (dt_s / tau_s), 1.0f, &lp->k_e, &lp->k_p);
    lp->y = y0;
    lp->u = y0;
    return IMUQ_OK;
}

float imuq_robust_lp2_step_f32(imuq_robust_lp2_f32_t *lp, float x)
{
    if (lp == NULL) {
        return 0.0f;
    }
    if (IMUQ_FABSF(x) < LP2_ABS_MAX) { /* false for NaN and +-Inf as well */
        lp2_step(lp->k_e, lp->k_p, &lp->y, &lp->lo, &lp->p, &lp->u, x);
    }
    return lp->y;
}

/* First-order gain dt / tau (at most 1), computed per call from dt (no cache), so a varying
 * dt is exact to first order: the effective time constant is tau + dt/2. */
static float gain1(float dt, float inv_tau)
{
    const float k = dt * inv_tau;
    return k < 1.0f ? k : 1.0f;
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
        s->lp_lo[i] = 0.0f;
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
    s->acc_n = 0u;
    s->mag_n = 0u;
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
    imuq_robust_params_f32_t *p = &self->par;
    p->half_wc = SQRT_HALF_F / cfg->tau_acc_s;
    p->inv_tau_rest = 1.0f / cfg->rest_tau_s;
    p->inv_tau_bias = 1.0f / cfg->tau_bias_s;
    p->inv_tau_ref = 1.0f / cfg->tau_mag_ref_s;
    p->inv_tau_head = 1.0f / cfg->tau_heading_s;
    p->rest_min_s = cfg->rest_min_s;
    p->rest_gyr_sq = cfg->rest_gyr_rad_s * cfg->rest_gyr_rad_s;
    p->rest_acc_sq = cfg->rest_acc_m_s2 * cfg->rest_acc_m_s2;
    p->rest_rate_sq = cfg->rest_rate_rad_s * cfg->rest_rate_rad_s;
    p->bias_max = cfg->bias_max_rad_s;
    p->jerk_sq = cfg->jerk_m_s2 * cfg->jerk_m_s2;
    p->jerk_hold_s = cfg->jerk_hold_s;
    p->inv_norm_rel = 1.0f / cfg->mag_norm_rel;
    p->inv_dip = 1.0f / cfg->mag_dip_rad;
    p->new_field_s = cfg->mag_new_field_s;
    p->latency_s = cfg->mag_latency_s;
    p->init_s = cfg->init_s;
    p->dt_max_s = cfg->dt_max_s;
    self->earth = (uint8_t)cfg->earth;
    self->reserved[0] = 0u;
    self->reserved[1] = 0u;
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
static uint32_t rest_step(imuq_robust_f32_t *s, float dt, const float g[3],
                          const float a[3], bool acc_ok)
{
    const imuq_robust_params_f32_t *c = &s->par;
    const float k_rest = gain1(dt, c->inv_tau_rest);
    float dg2 = 0.0f;
    float da2 = 0.0f;
    float dr2 = 0.0f;
    for (int i = 0; i < 3; ++i) {
        const float gl = FMA(k_rest, g[i] - s->gyr_lp[i], s->gyr_lp[i]);
        const float dg = g[i] - gl;
        const float dr = gl - s->bias[i];
        s->gyr_lp[i] = gl;
        dg2 = FMA(dg, dg, dg2);
        dr2 = FMA(dr, dr, dr2);
        if (acc_ok) {
            const float al = FMA(k_rest, a[i] - s->acc_lp[i], s->acc_lp[i]);
            const float da = a[i] - al;
            s->acc_lp[i] = al;
            da2 = FMA(da, da, da2);
        }
    }
    if (acc_ok && dg2 < c->rest_gyr_sq && da2 < c->rest_acc_sq && dr2 < c->rest_rate_sq) {
        if (s->rest_t < c->rest_min_s) {
            s->rest_t += dt;
        }
    } else {
        s->rest_t = 0.0f;
    }
    if (!(s->rest_t >= c->rest_min_s)) {
        return 0u;
    }
    const float k_bias = gain1(dt, c->inv_tau_bias);
    float b2 = 0.0f;
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = FMA(k_bias, s->gyr_lp[i] - s->bias[i], s->bias[i]);
        b2 = FMA(s->bias[i], s->bias[i], b2);
    }
    if (b2 > c->bias_max * c->bias_max) {
        const float f = c->bias_max / IMUQ_SQRTF(b2);
        for (int i = 0; i < 3; ++i) {
            s->bias[i] *= f;
        }
    }
    return IMUQ_ROBUST_FLAG_AT_REST | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* q_g <- q_g (x) exp((0, w dt / 2)), exact exponential map (series below 0.1 rad half-angle,
 * where its truncation error is below 3e-13). */
static void strapdown(imuq_robust_f32_t *s, const float w[3], float dt)
{
    const float hx = 0.5f * dt * w[0];
    const float hy = 0.5f * dt * w[1];
    const float hz = 0.5f * dt * w[2];
    const float p2 = FMA(hz, hz, FMA(hy, hy, hx * hx));
    float cs;
    float sc;
    if (p2 < 0.01f) {
        cs = FMA(-p2, FMA(-p2, FMA(-p2, 1.0f / 720.0f, 1.0f / 24.0f), 0.5f), 1.0f);
        sc = FMA(-p2, FMA(-p2, FMA(-p2, 1.0f / 5040.0f, 1.0f / 120.0f), 1.0f / 6.0f), 1.0f);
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
    const imuq_robust_params_f32_t *c = &s->par;
    uint32_t fl = 0u;
    float ai[3];
    qrotate(s->qg, a, ai);
    const float dx = a[0] - s->acc_prev[0];
    const float dy = a[1] - s->acc_prev[1];
    const float dz = a[2] - s->acc_prev[2];
    const bool jerk = s->acc_n > 0u && FMA(dz, dz, FMA(dy, dy, dx * dx)) > c->jerk_sq;
    s->acc_prev[0] = a[0];
    s->acc_prev[1] = a[1];
    s->acc_prev[2] = a[2];
    if (jerk) {
        s->gate_t = c->jerk_hold_s;
    }
    if (s->gate_t > 0.0f) {
        s->gate_t -= dt;
        fl |= IMUQ_ROBUST_FLAG_ACC_GATED;
    } else if (s->t < c->init_s || s->acc_n == 0u) {
        /* initial alignment: running mean, rate state zero */
        if (s->acc_n < UINT16_MAX) {
            s->acc_n++;
        }
        const float kn = 1.0f / (float)s->acc_n;
        for (int i = 0; i < 3; ++i) {
            s->lp_y[i] = FMA(kn, ai[i] - s->lp_y[i], s->lp_y[i]);
            s->lp_lo[i] = 0.0f;
            s->lp_p[i] = 0.0f;
            s->lp_u[i] = ai[i];
        }
    } else {
        /* Butterworth in increment form (lp2_step): float32 holds its accuracy */
        float k_e;
        float k_p;
        lp2_gains(c->half_wc, dt, &k_e, &k_p);
        for (int i = 0; i < 3; ++i) {
            lp2_step(k_e, k_p, &s->lp_y[i], &s->lp_lo[i], &s->lp_p[i], &s->lp_u[i], ai[i]);
        }
    }
    /* tilt: rotate q_a so that R(q_a) y points up */
    float v[3];
    qrotate(s->qa, s->lp_y, v);
    const float n2 = FMA(v[2], v[2], FMA(v[1], v[1], v[0] * v[0]));
    if (n2 > ACC_MIN_SQ) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        const float vz = v[2] * inv;
        float corr[4];
        if (vz > -0.999999f) {
            const float w = IMUQ_SQRTF(FMA(0.5f, vz, 0.5f));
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
        qmul_z0(corr, s->qa, s->qa);
        qnormalize(s->qa);
    }
    return fl;
}

/* Magnetometer: disturbance weighting, reference learning, heading. Returns flags. */
static uint32_t mag_step(imuq_robust_f32_t *s, const float m_in[3],
                         const float w[3], float dt)
{
    const imuq_robust_params_f32_t *c = &s->par;
    float m[3] = {m_in[0], m_in[1], m_in[2]};
    if (c->latency_s > 0.0f || c->latency_s < 0.0f) {
        const float td = c->latency_s;
        m[0] = FMA(td, FMA(m_in[1], w[2], -m_in[2] * w[1]), m[0]);
        m[1] = FMA(td, FMA(m_in[2], w[0], -m_in[0] * w[2]), m[1]);
        m[2] = FMA(td, FMA(m_in[0], w[1], -m_in[1] * w[0]), m[2]);
    }
    float q6[4];
    float me[3];
    qmul(s->qa, s->qg, q6);
    qrotate(q6, m, me);
    const float h2 = FMA(me[1], me[1], me[0] * me[0]);
    const float n2 = FMA(me[2], me[2], h2);
    if (!(n2 > 1e-20f) || !(h2 > MAG_HORIZ_MIN_SQ * n2)) {
        return IMUQ_ROBUST_FLAG_IMU_ONLY;
    }
    const float hn = IMUQ_SQRTF(h2);
    const float norm = IMUQ_SQRTF(n2);
    const float dip = atan2_approx(me[2], hn);
    const float err = wrap_pi(atan2_approx(me[0], me[1]) - s->delta);
    uint32_t fl = 0u;
    /* Growing memory: the references and the heading are means of everything seen, weighted
     * in proportion to time (gain 2 / (n + 1): sample i of n weighs i), until that is slower
     * than their configured time constants, i.e. while the elapsed time is below twice the time
     * constant. None of them is frozen by the first second: after a start in motion the tilt,
     * hence the measured dip and heading, is still converging then (tau_acc), and a dip
     * reference fixed from it would reject the true field for mag_new_field_s; the later, better
     * samples weigh more. At rest from the start this is as exact as a plain mean. */
    if (s->mag_n < UINT16_MAX) {
        s->mag_n++;
    }
    /* n saturated (65535 samples): the configured time constants alone, however long */
    const float kn = s->mag_n < UINT16_MAX ? 2.0f / ((float)s->mag_n + 1.0f) : 0.0f;
    const float kt = dt * c->inv_tau_ref;
    const float k_ref = kn > kt ? kn : kt;
    const float kh = gain1(dt, c->inv_tau_head);
    const float k_head = kn > kh ? kn : kh;
    if (s->mag_n == 1u || s->t < c->init_s) {
        /* initial alignment (or the first field sample ever, e.g. after IMU-only updates):
         * nothing to compare with yet, every sample counts fully */
        s->mag_norm = FMA(k_ref, norm - s->mag_norm, s->mag_norm);
        s->mag_dip = FMA(k_ref, dip - s->mag_dip, s->mag_dip);
        s->cand_norm = s->mag_norm;
        s->cand_dip = s->mag_dip;
        s->delta = wrap_pi(FMA(k_head, err, s->delta));
        return 0u;
    }
    const float dn = (norm - s->mag_norm) * c->inv_norm_rel / s->mag_norm;
    const float dd = (dip - s->mag_dip) * c->inv_dip;
    const float wn = FMA(-dn, dn, 1.0f);
    const float wd = FMA(-dd, dd, 1.0f);
    float wt = 0.0f;
    if (wn > 0.0f && wd > 0.0f) {
        wt = wn * wd;
        const float kr = k_ref * wt;
        s->mag_norm = FMA(kr, norm - s->mag_norm, s->mag_norm);
        s->mag_dip = FMA(kr, dip - s->mag_dip, s->mag_dip);
        s->cand_norm = norm;
        s->cand_dip = dip;
        s->reject_t = 0.0f;
    } else {
        fl |= IMUQ_ROBUST_FLAG_MAG_REJECTED;
        /* a new field is a candidate while it stays within the thresholds of itself */
        const float cn = (norm - s->cand_norm) * c->inv_norm_rel / s->cand_norm;
        const float cd = (dip - s->cand_dip) * c->inv_dip;
        if (cn * cn < 1.0f && cd * cd < 1.0f) {
            s->cand_norm = FMA(k_ref, norm - s->cand_norm, s->cand_norm);
            s->cand_dip = FMA(k_ref, dip - s->cand_dip, s->cand_dip);
            s->reject_t += dt;
            if (s->reject_t >= c->new_field_s) {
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
    s->delta = wrap_pi(FMA(k_head * wt, err, s->delta));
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
    /* One test covers NaN, Inf and impossible magnitudes: the squared norms compare false or
     * too large for all of them (physically impossible magnitudes would overflow the
     * low-passes, Inf - Inf). Only a rejected sample pays for telling the cases apart. */
    const float g2 = sq3(gyr);
    const float a2 = sq3(acc);
    const float m2 = mag != NULL ? sq3(*mag) : 0.0f;
    if (!(g2 < GYR_MAX_SQ && a2 < ACC_MAX_SQ && m2 < MAG_MAX_SQ && dt > 0.0f &&
          dt <= self->par.dt_max_s)) {
        float probe = probe3(gyr) + probe3(acc) + (dt - dt);
        if (mag != NULL) {
            probe += probe3(*mag);
        }
        if (self->rejected < UINT32_MAX) {
            self->rejected++;
        }
        self->flags = keep | IMUQ_ROBUST_FLAG_REJECTED;
        return probe >= 0.0f ? IMUQ_ERR_RANGE : IMUQ_ERR_NOT_FINITE;
    }
    const float g[3] = {gyr.x, gyr.y, gyr.z};
    const float a[3] = {acc.x, acc.y, acc.z};
    const bool acc_ok = a2 > ACC_MIN_SQ;
    uint32_t fl = keep;
    if (self->t <= 0.0f) {
        /* first valid sample: the rest low-passes start at the sample */
        for (int i = 0; i < 3; ++i) {
            self->gyr_lp[i] = g[i];
            self->acc_lp[i] = a[i];
        }
    }
    fl |= rest_step(self, dt, g, a, acc_ok);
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
        if (self->acc_n > 0u) {
            fl |= mag_step(self, m, w, dt);
        } else {
            fl |= IMUQ_ROBUST_FLAG_IMU_ONLY;
        }
    }
    if (self->t < self->par.init_s) {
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
    if ((imuq_earth_frame_t)self->earth == IMUQ_EARTH_NWU) {
        const float r[4] = {SQRT_HALF_F, 0.0f, 0.0f, -SQRT_HALF_F};
        qmul(r, q, q);
    } else if ((imuq_earth_frame_t)self->earth == IMUQ_EARTH_NED) {
        const float r[4] = {0.0f, SQRT_HALF_F, SQRT_HALF_F, 0.0f};
        qmul(r, q, q);
    } else {
        /* ENU: the internal frame */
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
        if (out != NULL) {
            out->roll = 0.0f;
            out->pitch = 0.0f;
            out->yaw = 0.0f;
        }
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
    up.x = 2.0f * FMA(q[1], q[3], -q[0] * q[2]);
    up.y = 2.0f * FMA(q[2], q[3], q[0] * q[1]);
    up.z = FMA(q[3], q[3], FMA(-q[2], q[2], FMA(-q[1], q[1], q[0] * q[0])));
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
