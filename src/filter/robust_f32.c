/* imuq robust orientation filter, float32. Design and numerics: docs/robust-filter.md.
 * Internally the earth frame is ENU; getters convert to cfg.earth. */
#include "imuq/robust_f32.h"

#include <stddef.h>

#include "../math/imuq_f32_util.h"
#include "../math/imuq_math.h"

/* The filter is written for fused multiply-add: on cores with a single-precision FMA
 * (Cortex-M4F/M7) it saves about 100 of the ~990 instructions of a MARG update. ISO C mode
 * (-std=c99) turns contraction off, so the fused sites are spelled out with IMUQ_FMAF
 * (imuq_math.h: one fused instruction where the FPU has it, a * b + c elsewhere). The results
 * differ from an FMA-less host only at rounding level (the tests hold on both). */
#define FMA(a, b, c) IMUQ_FMAF(a, b, c)

#define DEG_F (IMUQ_PI_F / 180.0f)
#define SQRT2_F 1.41421356237309505f
#define SQRT_HALF_F 0.70710678118654752f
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
/* s: the bias measurement updates run once per this much time (bias_block) */
#define BIAS_BLOCK_S 0.1f

const imuq_robust_config_f32_t imuq_robust_default_config_f32 = {
    .tau_acc_s = 3.0f,
    .tau_heading_s = 10.0f,
    .rest_tau_s = 0.5f,
    .rest_min_s = 1.5f,
    .rest_gyr_rad_s = 2.0f * DEG_F,
    .rest_acc_m_s2 = 0.5f,
    .rest_rate_rad_s = 4.0f * DEG_F,
    .bias_sigma_init_rad_s = 1.0f * DEG_F,
    .bias_sigma_motion_rad_s = 0.1f * DEG_F,
    .bias_sigma_rest_rad_s = 0.03f * DEG_F,
    .bias_forget_s = 50.0f,
    .tau_bias_s = 3.0f,
    .bias_max_rad_s = 2.0f * DEG_F,
    .bias_acc_m_s2 = 2.0f,
    .jerk_m_s3 = 8000.0f,
    .jerk_hold_s = 0.03f,
    .tau_mag_ref_s = 20.0f,
    .mag_norm_rel = 0.06f,
    .mag_dip_rad = 0.2f,
    .mag_new_field_s = 20.0f,
    .mag_new_field_rad = IMUQ_PI_F,
    .mag_reject_max_s = 20.0f,
    .mag_latency_s = 0.0f,
    .gyro_range_rad_s = 0.0f,
    .clip_recover_s = 2.0f,
    .init_s = 1.0f,
    .dt_max_s = 0.5f,
    .earth = IMUQ_EARTH_ENU,
};

/* ---- small private helpers (the quaternion ones are the math layer's, imuq_f32_util.h) - */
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

static float clampf(float v, float lim)
{
    return v > lim ? lim : (v < -lim ? -lim : v);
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
    /* C = tan(x): x < 0.1 rad at any sane rate (tau >= 20 dt); the series' next term,
     * 2x^5/15, is below 1.4e-5 of x there */
    float cc = x * FMA(x * x, 1.0f / 3.0f, 1.0f);
    if (!(x < 0.1f)) {
        /* x = half_wc dt <= 141 (tau >= 0.05 s, dt <= 10 s): the short reduction is exact */
        float sn;
        float cs;
        imuq_sincosf_small(x, &sn, &cs);
        cc = sn / cs;
    }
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

/* The filter's own channels of the same low-pass: the accelerometer keeps the trapezoidal
 * input (previous input u), the rotation-matrix channels of the bias estimator use the current
 * input twice (half a sample of extra delay against a group delay of tau: negligible), and
 * neither carries the rounding residue (a few 1e-7 of a unit vector). */
static inline void lp2_step_u(float k_e, float k_p, float *y, float *p, float *u, float x)
{
    const float y0 = *y;
    const float p0 = *p;
    const float dp = FMA(-k_p, p0, k_e * ((*u - y0) + (x - y0)));
    *y = y0 + FMA(2.0f, p0, dp);
    *p = p0 + dp;
    *u = x;
}

static inline void lp2_step_x(float k_e, float k_p, float *y, float *p, float x)
{
    const float y0 = *y;
    const float p0 = *p;
    const float dp = FMA(-k_p, p0, 2.0f * k_e * (x - y0));
    *y = y0 + FMA(2.0f, p0, dp);
    *p = p0 + dp;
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
           in_range(c->rest_rate_rad_s, 1e-9f, 10.0f) &&
           in_range(c->bias_sigma_init_rad_s, 0.0f, 1.0f) &&
           in_range(c->bias_sigma_motion_rad_s, 0.0f, 1.0f) &&
           in_range(c->bias_sigma_rest_rad_s, 1e-6f, 1.0f) &&
           in_range(c->bias_forget_s, 1.0f, 1e5f) && in_range(c->tau_bias_s, 0.01f, 1000.0f) &&
           in_range(c->bias_max_rad_s, 0.0f, 1.0f) && in_range(c->bias_acc_m_s2, 0.0f, 1000.0f) && in_range(c->jerk_m_s3, 1.0f, 1e9f) &&
           in_range(c->jerk_hold_s, 0.0f, 10.0f) && in_range(c->tau_mag_ref_s, 0.1f, 10000.0f) &&
           in_range(c->mag_norm_rel, 1e-6f, 1.0f) && in_range(c->mag_dip_rad, 1e-6f, 1.5f) &&
           in_range(c->mag_new_field_s, 0.1f, 10000.0f) &&
           in_range(c->mag_new_field_rad, 0.01f, 10000.0f) &&
           in_range(c->mag_reject_max_s, 0.1f, 10000.0f) &&
           in_range(c->mag_latency_s, -0.1f, 0.1f) && in_range(c->gyro_range_rad_s, 0.0f, 1000.0f) &&
           in_range(c->clip_recover_s, 0.0f, 100.0f) && in_range(c->init_s, 0.0f, 10.0f) &&
           in_range(c->dt_max_s, 1e-6f, 10.0f) &&
           (c->earth == IMUQ_EARTH_ENU || c->earth == IMUQ_EARTH_NED || c->earth == IMUQ_EARTH_NWU);
}

static void reset_state(imuq_robust_f32_t *s)
{
    const imuq_quat_f32_t id = {1.0f, 0.0f, 0.0f, 0.0f};
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = 0.0f;
        s->gyr_lp[i] = 0.0f;
        s->acc_lp[i] = 0.0f;
        s->lp_y[i] = 0.0f;
        s->lp_p[i] = 0.0f;
        s->lp_u[i] = 0.0f;
        s->theta_prev[i] = 0.0f;
    }
    for (int i = 0; i < 6; ++i) {
        s->rl_y[i] = 0.0f;
        s->rl_p[i] = 0.0f;
    }
    /* P0 = sigma_init^2 I */
    s->bias_p[0] = s->par->bias_p0;
    s->bias_p[1] = 0.0f;
    s->bias_p[2] = 0.0f;
    s->bias_p[3] = s->par->bias_p0;
    s->bias_p[4] = 0.0f;
    s->bias_p[5] = s->par->bias_p0;
    s->qg = id;
    s->qa = id;
    s->delta = 0.0f;
    s->mag_norm = 0.0f;
    s->mag_dip = 0.0f;
    s->cand_norm = 0.0f;
    s->cand_dip = 0.0f;
    s->rest_t = 0.0f;
    s->gate_t = 0.0f;
    s->reject_t = 0.0f;
    s->cand_t = 0.0f;
    s->ref_e = 0.0f;
    s->clip_t = 0.0f;
    s->t = 0.0f;
    s->acc_n = 0u;
    s->mag_n = 0u;
    s->rl_ok = 0u;
    s->flags = 0u;
    s->rejected = 0u;
    s->bk_t = 0.0f;
    s->bk_w = 0.0f;
    s->bk_hw = 0.0f;
    s->bk_he = 0.0f;
    s->bk_e[0] = 0.0f;
    s->bk_e[1] = 0.0f;
    s->bk_q = (imuq_quat_f32_t){0.0f, 0.0f, 0.0f, 0.0f};
    s->bk_qt = 0.0f;
}

imuq_status_t imuq_robust_params_init_f32(imuq_robust_params_f32_t *par,
                                          const imuq_robust_config_f32_t *cfg)
{
    if (par == NULL) {
        return IMUQ_ERR_NULL;
    }
    par->ready = 0u;
    if (cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!config_valid(cfg)) {
        return IMUQ_ERR_CONFIG;
    }
    imuq_robust_params_f32_t *p = par;
    const float s_m2 = cfg->bias_sigma_motion_rad_s * cfg->bias_sigma_motion_rad_s;
    const float s_r2 = cfg->bias_sigma_rest_rad_s * cfg->bias_sigma_rest_rad_s;
    p->half_wc = SQRT_HALF_F / cfg->tau_acc_s;
    p->inv_tau_rest = 1.0f / cfg->rest_tau_s;
    p->inv_tau_ref = 1.0f / cfg->tau_mag_ref_s;
    p->inv_tau_head = 1.0f / cfg->tau_heading_s;
    p->rest_min_s = cfg->rest_min_s;
    p->rest_gyr_sq = cfg->rest_gyr_rad_s * cfg->rest_gyr_rad_s;
    p->rest_acc_sq = cfg->rest_acc_m_s2 * cfg->rest_acc_m_s2;
    p->rest_rate_sq = cfg->rest_rate_rad_s * cfg->rest_rate_rad_s;
    /* Continuous-time Kalman filter of the bias: random walk of intensity q (the motion sigma
     * is reached after bias_forget_s without observation), measurements of noise density r.
     * Under continuous observation P settles at sqrt(q r); r = sigma^4 / q makes that sigma^2.
     * Per sample: P += q dt, measurement variance r / dt, so the information gathered per
     * second is the same at every sample rate. */
    p->bias_p0 = cfg->bias_sigma_init_rad_s * cfg->bias_sigma_init_rad_s;
    p->bias_q = (s_m2 > 0.0f ? s_m2 : s_r2) / cfg->bias_forget_s;
    p->bias_r_motion = s_m2 > 0.0f ? s_m2 * s_m2 / p->bias_q : 0.0f;
    p->bias_p_rest = s_r2;
    p->tau_bias_s = cfg->tau_bias_s;
    /* the heading correction lags a drift by tau_heading, the tilt correction by tau_acc: its
     * rate is a proportionally less direct measurement */
    p->bias_r_head = p->bias_r_motion * (cfg->tau_heading_s / cfg->tau_acc_s);
    p->bias_max = cfg->bias_max_rad_s;
    p->inv_bias_acc_sq = cfg->bias_acc_m_s2 > 0.0f ? 1.0f / (cfg->bias_acc_m_s2 * cfg->bias_acc_m_s2) : 0.0f;
    p->jerk_m_s3 = cfg->jerk_m_s3;
    p->jerk_hold_s = cfg->jerk_hold_s;
    p->inv_norm_rel = 1.0f / cfg->mag_norm_rel;
    p->inv_dip = 1.0f / cfg->mag_dip_rad;
    p->inv_new_field_s = 1.0f / cfg->mag_new_field_s;
    p->inv_new_field_rad = 1.0f / cfg->mag_new_field_rad;
    p->reject_max_s = cfg->mag_reject_max_s;
    p->latency_s = cfg->mag_latency_s;
    p->clip_rad_s = 0.98f * cfg->gyro_range_rad_s;
    p->clip_recover_s = cfg->clip_recover_s;
    p->init_s = cfg->init_s;
    p->settle_s = cfg->init_s + 2.0f * cfg->tau_acc_s;
    p->dt_max_s = cfg->dt_max_s;
    p->earth = (uint8_t)cfg->earth;
    p->reserved[0] = 0u;
    p->reserved[1] = 0u;
    p->ready = 1u;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_init_f32(imuq_robust_f32_t *self, const imuq_robust_params_f32_t *par)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    if (par == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (par->ready != 1u) {
        return IMUQ_ERR_CONFIG;
    }
    self->par = par;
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

/* ---- bias: a Kalman filter on the three components --------------------------------------- */

/* P += q dt on the diagonal, capped at P0 (nothing observed: the uncertainty grows back to
 * the start-up value, not beyond). */
static void bias_predict(imuq_robust_f32_t *s, float dt)
{
    const float q = s->par->bias_q * dt;
    const float cap = s->par->bias_p0;
    static const int diag[3] = {0, 3, 5};
    for (int i = 0; i < 3; ++i) {
        const float v = s->bias_p[diag[i]] + q;
        s->bias_p[diag[i]] = v < cap ? v : cap;
    }
}

/* P h for a measurement row h (3) */
static void sym_mul(const float p[6], const float h[3], float out[3])
{
    out[0] = FMA(p[2], h[2], FMA(p[1], h[1], p[0] * h[0]));
    out[1] = FMA(p[4], h[2], FMA(p[3], h[1], p[1] * h[0]));
    out[2] = FMA(p[5], h[2], FMA(p[4], h[1], p[2] * h[0]));
}

/* One scalar measurement of the bias in integrated form: per sample, y = h . b + noise of
 * variance r / w (w: the sample's weight in seconds, dt or dt times a field weight); a block of
 * samples with the same row h carries the information W / r, W = sum w, and the weighted
 * innovation sum E = sum w (y - h . b^). The update is then K = P h W / (h P h W + r),
 * b^ += K E / W, P -= K (P h)^T: one update per block equals the per-sample sequential updates
 * while h and P change little within the block. */
static void bias_update1(imuq_robust_f32_t *s, const float h[3], float e_sum, float w_sum,
                         float r)
{
    float ph[3];
    sym_mul(s->bias_p, h, ph);
    const float sv = FMA(w_sum, FMA(ph[2], h[2], FMA(ph[1], h[1], ph[0] * h[0])), r);
    if (!(sv > 0.0f)) {
        return;
    }
    const float inv = 1.0f / sv;
    const float ke = e_sum * inv;
    s->bias[0] = FMA(ph[0], ke, s->bias[0]);
    s->bias[1] = FMA(ph[1], ke, s->bias[1]);
    s->bias[2] = FMA(ph[2], ke, s->bias[2]);
    /* P -= k (P h)^T, symmetric, k = P h W / sv */
    const float k0 = ph[0] * w_sum * inv;
    const float k1 = ph[1] * w_sum * inv;
    const float k2 = ph[2] * w_sum * inv;
    s->bias_p[0] = FMA(-k0, ph[0], s->bias_p[0]);
    s->bias_p[1] = FMA(-k0, ph[1], s->bias_p[1]);
    s->bias_p[2] = FMA(-k0, ph[2], s->bias_p[2]);
    s->bias_p[3] = FMA(-k1, ph[1], s->bias_p[3]);
    s->bias_p[4] = FMA(-k1, ph[2], s->bias_p[4]);
    s->bias_p[5] = FMA(-k2, ph[2], s->bias_p[5]);
}

/* After a sample's updates: the bias within its clip, the covariance diagonal not rounded
 * below zero. */
static void bias_clip(imuq_robust_f32_t *s)
{
    const float m = s->par->bias_max;
    if (m > 0.0f) { /* 0: no clip */
        for (int i = 0; i < 3; ++i) {
            s->bias[i] = clampf(s->bias[i], m);
        }
    }
    s->bias_p[0] = s->bias_p[0] > 0.0f ? s->bias_p[0] : 0.0f;
    s->bias_p[3] = s->bias_p[3] > 0.0f ? s->bias_p[3] : 0.0f;
    s->bias_p[5] = s->bias_p[5] > 0.0f ? s->bias_p[5] : 0.0f;
}

/* Empties the block sums (start, reset, set_quat, and after each block). */
static void bias_block_clear(imuq_robust_f32_t *s)
{
    s->bk_t = 0.0f;
    s->bk_w = 0.0f;
    s->bk_hw = 0.0f;
    s->bk_he = 0.0f;
    s->bk_e[0] = 0.0f;
    s->bk_e[1] = 0.0f;
    s->bk_q.w = 0.0f;
    s->bk_q.x = 0.0f;
    s->bk_q.y = 0.0f;
    s->bk_q.z = 0.0f;
    s->bk_qt = 0.0f;
}

/* Rest detection and the rest bias update; returns the flags it sets. */
static uint32_t rest_step(imuq_robust_f32_t *s, float dt, const float g[3],
                          const float a[3], bool acc_ok, float *dev_a2)
{
    const imuq_robust_params_f32_t *c = s->par;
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
            const float da = a[i] - s->acc_lp[i];
            s->acc_lp[i] = FMA(k_rest, da, s->acc_lp[i]);
            da2 = FMA(da, da, da2);
        }
    }
    *dev_a2 = da2;
    if (acc_ok && dg2 < c->rest_gyr_sq && da2 < c->rest_acc_sq && dr2 < c->rest_rate_sq) {
        if (s->rest_t < c->rest_min_s + c->tau_bias_s) {
            s->rest_t += dt;
        }
    } else {
        s->rest_t = 0.0f;
    }
    if (!(s->rest_t >= c->rest_min_s)) {
        return 0u;
    }
    /* at rest the low-passed gyro measures the bias directly, one axis at a time */
/* At rest the low-passed gyro measures the bias directly. Its gain is that of a time-weighted
     * mean over the rest so far (growing memory: a short rest already counts fully) until that is
     * slower than tau_bias; the bias covariance moves towards sigma_rest^2 at the same rate. */
    const float t_learn = s->rest_t - c->rest_min_s + dt;
    const float k = dt / (t_learn < c->tau_bias_s ? t_learn : c->tau_bias_s);
    const float kb = k < 1.0f ? k : 1.0f;
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = FMA(kb, s->gyr_lp[i] - s->bias[i], s->bias[i]);
    }
    for (int i = 0; i < 6; ++i) {
        const float target = (i == 0 || i == 3 || i == 5) ? c->bias_p_rest : 0.0f;
        s->bias_p[i] = FMA(kb, target - s->bias_p[i], s->bias_p[i]);
    }
    bias_clip(s);
    return IMUQ_ROBUST_FLAG_AT_REST | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* q_g <- q_g (x) exp((0, w dt / 2)), exact exponential map (series below 0.1 rad half-angle,
 * where its truncation error is below 3e-13). */
static void strapdown(imuq_robust_f32_t *s, const float w[3], float dt)
{
    /* rotation vector of this interval with the two-interval coning correction
     * theta = a_k + (1/12) a_(k-1) x a_k (Bortz; Miller 1983): a sample is the mean rate over
     * its interval, and the correction restores most of the non-commutativity of a rotation
     * whose axis turns during the interval (fast rotation at a low sample rate). */
    const float ax = dt * w[0];
    const float ay = dt * w[1];
    const float az = dt * w[2];
    const float *pa = s->theta_prev;
    const float hx = 0.5f * FMA(1.0f / 12.0f, FMA(pa[1], az, -pa[2] * ay), ax);
    const float hy = 0.5f * FMA(1.0f / 12.0f, FMA(pa[2], ax, -pa[0] * az), ay);
    const float hz = 0.5f * FMA(1.0f / 12.0f, FMA(pa[0], ay, -pa[1] * ax), az);
    s->theta_prev[0] = ax;
    s->theta_prev[1] = ay;
    s->theta_prev[2] = az;
    const imuq_quat_f32_t dq = imuq_f32_exp_half(hx, hy, hz);
    s->qg = imuq_f32_qrenorm(imuq_f32_qmul(s->qg, dq));
}

/* Accelerometer: tap gate, low-pass in the quasi-inertial frame, tilt correction of q_a, and
 * the bias update in motion from that correction. */
// NOLINTNEXTLINE(readability-function-cognitive-complexity): one accelerometer step of the filter (tap gate, initial mean, low-pass, tilt, bias update): splitting it would pass half the state through arguments
static uint32_t acc_step(imuq_robust_f32_t *s, const float a[3], float dt, float dev_a2,
                         bool at_rest, imuq_quat_f32_t *q6_out)
{
    const imuq_robust_params_f32_t *c = s->par;
    uint32_t fl = 0u;
    float ai[3];
    float k_e = 0.0f;
    float k_p = 0.0f;
    bool lp_ran = false;
    imuq_f32_qrotate3(s->qg, a, ai);
    /* a tap: jerk |da/dt| (a derivative in m/s^3, not a difference of samples, so the
     * threshold means the same at every rate; at low rates the sensor's own averaging leaves
     * less of a tap, and the gate fires less, as it should). Taken in the quasi-inertial frame,
     * where gravity stands still however fast the sensor turns; lp_u holds the previous
     * sample there. */
    const float dx = ai[0] - s->lp_u[0];
    const float dy = ai[1] - s->lp_u[1];
    const float dz = ai[2] - s->lp_u[2];
    const float jdt = c->jerk_m_s3 * dt;
    const bool tap = s->acc_n > 0u && FMA(dz, dz, FMA(dy, dy, dx * dx)) > jdt * jdt;
    if (tap) {
        s->gate_t = c->jerk_hold_s;
    }
    if (s->gate_t > 0.0f) {
        s->gate_t -= dt;
        fl |= IMUQ_ROBUST_FLAG_ACC_GATED;
        for (int i = 0; i < 3; ++i) {
            s->lp_u[i] = ai[i];
        }
    } else if (s->t < c->init_s || s->acc_n == 0u) {
        /* initial alignment: running mean, rate state zero */
        if (s->acc_n < UINT16_MAX) {
            s->acc_n++;
        }
        const float kn = 1.0f / (float)s->acc_n;
        for (int i = 0; i < 3; ++i) {
            s->lp_y[i] = FMA(kn, ai[i] - s->lp_y[i], s->lp_y[i]);
            s->lp_p[i] = 0.0f;
            s->lp_u[i] = ai[i];
        }
    } else {
        /* after clipping, while the accelerometer is quiet, the tilt follows it 10x faster:
         * the strapdown lost track during the clipped burst, and the error would otherwise
         * decay with tau_acc */
        const bool fast = s->clip_t > 0.0f && dev_a2 < 16.0f * c->rest_acc_sq;
        lp2_gains(fast ? 10.0f * c->half_wc : c->half_wc, dt, &k_e, &k_p);
        for (int i = 0; i < 3; ++i) {
            lp2_step_u(k_e, k_p, &s->lp_y[i], &s->lp_p[i], &s->lp_u[i], ai[i]);
        }
        lp_ran = !fast;
        if (fast) {
            fl |= IMUQ_ROBUST_FLAG_CLIP_RECOVERY;
        }
    }
    /* tilt: rotate q_a so that R(q_a) y points up */
    float v[3];
    float cx = 0.0f;
    float cy = 0.0f;
    imuq_f32_qrotate3(s->qa, s->lp_y, v);
    const float n2 = FMA(v[2], v[2], FMA(v[1], v[1], v[0] * v[0]));
    if (n2 > ACC_MIN_SQ) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        const float vz = v[2] * inv;
        imuq_quat_f32_t corr = {0.0f, 1.0f, 0.0f, 0.0f};
        if (vz > -0.999999f) {
            const float w = IMUQ_SQRTF(FMA(0.5f, vz, 0.5f));
            const float f = 0.5f * inv / w;
            corr.w = w;
            corr.x = v[1] * f;
            corr.y = -v[0] * f;
        }
        cx = 2.0f * corr.x;
        cy = 2.0f * corr.y;
        s->qa = imuq_f32_qrenorm(imuq_f32_qmul_z0(corr, s->qa));
    }
    /* Bias in motion. The tilt correction turns the estimate at the rate c (earth frame,
     * horizontal); a residual bias b - b^ drifts the quasi-inertial frame at R (b - b^), seen
     * through the same low-pass as gravity: c = LP[R] (b - b^) (b^ changes slowly against
     * tau_acc, so LP[R b^] = LP[R] b^). The rows of LP[R] are the measurement rows and -c the
     * innovation (VQF, Laidig & Seel 2023, uses the same model; the filter here is our own:
     * continuous-time noise, sequential scalar updates). */
    const imuq_quat_f32_t q6 = imuq_f32_qmul(s->qa, s->qg);
    *q6_out = q6;
    if (!lp_ran) {
        /* restart the rotation low-passes with the tilt low-pass */
        s->rl_ok = 0u;
        s->bk_q = (imuq_quat_f32_t){0.0f, 0.0f, 0.0f, 0.0f};
        s->bk_qt = 0.0f;
        s->bk_e[0] = 0.0f;
        s->bk_e[1] = 0.0f;
        s->bk_w = 0.0f;
        return fl;
    }
    /* the rotation's mean over the block (low-passed at the block rate in bias_block: a
     * boxcar before the block-rate sampling, so no rotation frequency aliases to zero) */
    s->bk_q.w = FMA(dt, q6.w, s->bk_q.w);
    s->bk_q.x = FMA(dt, q6.x, s->bk_q.x);
    s->bk_q.y = FMA(dt, q6.y, s->bk_q.y);
    s->bk_q.z = FMA(dt, q6.z, s->bk_q.z);
    s->bk_qt += dt;
    if (s->rl_ok == 0u) {
        return fl; /* the rows start at this block's end */
    }
    /* no motion updates while the tilt low-pass still settles from its start (a start in
     * motion leaves a tilt error that decays with tau_acc: it would read as bias) */
    if (at_rest || !(c->bias_r_motion > 0.0f) || s->clip_t > 0.0f || s->t < c->settle_s) {
        return fl;
    }
    /* noise-aware: the correction rate is the noisier the more linear acceleration the
     * accelerometer carries (its deviation from the rest low-pass, a band-limited measure):
     * the sample's weight is dt / (1 + dev^2 / bias_acc^2). The innovation -c / dt, clipped to
     * bias_max, enters the block sums as w (-c / dt). */
    const float inv_f = 1.0f / FMA(dev_a2, c->inv_bias_acc_sq, 1.0f);
    const float w = dt * inv_f;
    float ex = -cx * inv_f;
    float ey = -cy * inv_f;
    if (c->bias_max > 0.0f) {
        const float lim = c->bias_max * w;
        ex = clampf(ex, lim);
        ey = clampf(ey, lim);
    }
    s->bk_e[0] += ex;
    s->bk_e[1] += ey;
    s->bk_w += w;
    return fl | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* Evidence a field sample adds while consistent: time, and the angle turned (a homogeneous
 * field keeps norm and dip while the sensor turns). */
static float evidence(const float w[3], float dt, const imuq_robust_params_f32_t *c)
{
    const float wr = IMUQ_SQRTF(FMA(w[2], w[2], FMA(w[1], w[1], w[0] * w[0])));
    return dt * FMA(wr, c->inv_new_field_rad, c->inv_new_field_s);
}

/* Magnetometer: disturbance weighting, reference learning, new fields, heading, and the
 * vertical bias component from the heading correction. Returns flags. */
// NOLINTNEXTLINE(readability-function-cognitive-complexity): one magnetometer step (references, candidate evidence, fallback weight, heading, bias): the branches are the documented cases of docs/robust-filter.md
static uint32_t mag_step(imuq_robust_f32_t *s, const float m_in[3], const float w[3], float dt,
                         bool bias_ok, imuq_quat_f32_t q6)
{
    const imuq_robust_params_f32_t *c = s->par;
    float m[3] = {m_in[0], m_in[1], m_in[2]};
    if (c->latency_s > 0.0f || c->latency_s < 0.0f) {
        const float td = c->latency_s;
        m[0] = FMA(td, FMA(m_in[1], w[2], -m_in[2] * w[1]), m[0]);
        m[1] = FMA(td, FMA(m_in[2], w[0], -m_in[0] * w[2]), m[1]);
        m[2] = FMA(td, FMA(m_in[0], w[1], -m_in[1] * w[0]), m[2]);
    }
    float me[3];
    imuq_f32_qrotate3(q6, m, me);
    const float h2 = FMA(me[1], me[1], me[0] * me[0]);
    const float n2 = FMA(me[2], me[2], h2);
    if (!(n2 > 1e-20f) || !(h2 > MAG_HORIZ_MIN_SQ * n2)) {
        return IMUQ_ROBUST_FLAG_IMU_ONLY;
    }
    const float hn = IMUQ_SQRTF(h2);
    const float norm = IMUQ_SQRTF(n2);
    const float dip = imuq_f32_atan2_fast(me[2], hn);
    const float err = imuq_f32_wrap_pi(imuq_f32_atan2_fast(me[0], me[1]) - s->delta);
    uint32_t fl = 0u;
    /* Growing memory: the references and the heading are means of everything seen, weighted
     * in proportion to time (gain 2 / (n + 1): sample i of n weighs i), until that is slower
     * than their configured time constants (docs/robust-filter.md, "Start in motion"). */
    if (s->mag_n < UINT16_MAX) {
        s->mag_n++;
    }
    const float kn = s->mag_n < UINT16_MAX ? 2.0f / ((float)s->mag_n + 1.0f) : 0.0f;
    const float kt = dt * c->inv_tau_ref;
    const float k_ref = kn > kt ? kn : kt;
    const float kh = gain1(dt, c->inv_tau_head);
    const float k_head = kn > kh ? kn : kh;
    if (s->mag_n == 1u) {
        /* the first field sample ever: nothing to compare with yet */
        s->ref_e = 0.0f;
        s->mag_norm = FMA(k_ref, norm - s->mag_norm, s->mag_norm);
        s->mag_dip = FMA(k_ref, dip - s->mag_dip, s->mag_dip);
        s->cand_norm = s->mag_norm;
        s->cand_dip = s->mag_dip;
        s->delta = imuq_f32_wrap_pi(FMA(k_head, err, s->delta));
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
        s->cand_t = 0.0f;
        if (s->ref_e < 1.0f) {
            s->ref_e = FMA(wt, evidence(w, dt, c), s->ref_e);
        }
    } else {
        fl |= IMUQ_ROBUST_FLAG_MAG_REJECTED;
        if (s->reject_t < c->reject_max_s) {
            s->reject_t += dt;
        }
        /* A new field is a candidate while it stays within the thresholds of itself; the time
         * it needs grows as it is less steady (a clean new field: mag_new_field_s). */
        const float cn = (norm - s->cand_norm) * c->inv_norm_rel / s->cand_norm;
        const float cd = (dip - s->cand_dip) * c->inv_dip;
        const float cs = FMA(cd, cd, cn * cn);
        /* Against an established reference, a candidate must also point where the heading
         * estimate says north is: the Earth's field keeps its horizontal direction from one
         * place to the next, a magnet or a steel part turns it. (A young reference, as at a
         * start next to a magnet, has no heading worth defending.) */
        const bool agrees = s->ref_e < 1.0f || IMUQ_FABSF(err) * c->inv_dip < 1.0f;
        if (cs < 1.0f && !agrees) {
            s->cand_norm = FMA(gain1(dt, c->inv_tau_rest), norm - s->cand_norm, s->cand_norm);
            s->cand_dip = FMA(gain1(dt, c->inv_tau_rest), dip - s->cand_dip, s->cand_dip);
        } else if (cs < 1.0f) {
            const float kc = gain1(dt, c->inv_tau_rest);
            s->cand_norm = FMA(kc, norm - s->cand_norm, s->cand_norm);
            s->cand_dip = FMA(kc, dip - s->cand_dip, s->cand_dip);
            /* evidence: time, and above all rotation, during which the candidate stayed
             * consistent. A homogeneous field keeps its norm and dip while the sensor turns;
             * the field near a magnet or a steel part changes as the sensor moves. */
            s->cand_t = FMA(1.0f - cs, evidence(w, dt, c), s->cand_t);
            /* A reference with little evidence of its own (a start next to a magnet, a field
             * seen only briefly) gives way as soon as the candidate has more. */
            if (s->cand_t >= 1.0f || s->cand_t > s->ref_e) {
                s->mag_norm = s->cand_norm;
                s->mag_dip = s->cand_dip;
                s->ref_e = s->cand_t < 1.0f ? s->cand_t : 1.0f;
                s->reject_t = 0.0f;
                s->cand_t = 0.0f;
                /* the heading was built on the old field: learn it afresh, fast */
                s->mag_n = 1u;
                fl |= IMUQ_ROBUST_FLAG_MAG_NEW_FIELD;
            }
        } else {
            s->cand_norm = norm;
            s->cand_dip = dip;
            s->cand_t = 0.0f;
        }
        if (s->reject_t >= c->reject_max_s) {
            /* rejected for long: a field that is merely noisy is still the best heading
             * reference there is, so it keeps a small weight that falls with its deviation */
            wt = 0.5f / (1.0f + FMA(dd, dd, dn * dn));
        }
    }
    const float corr = k_head * wt * err;
    s->delta = imuq_f32_wrap_pi(s->delta + corr);
    /* only once the heading loop runs at its own time constant: while the growing memory
     * (start-up, a new field) still pulls the heading in, the correction is that initial
     * error, not a drift */
    if (bias_ok && c->bias_r_motion > 0.0f && wt > 0.0f && kn <= kh) {
        /* the heading correction rate corr / dt undoes a vertical drift R_z (b - b^); weight
         * dt wt; the row R_z is that of the block's mean rotation (bias_block) */
        const float wh = dt * wt;
        float e = -corr * wt;
        if (c->bias_max > 0.0f) {
            e = clampf(e, c->bias_max * wh);
        }
        s->bk_he += e;
        s->bk_hw += wh;
    }
    return fl;
}

/* The bias measurement updates run once per block of BIAS_BLOCK_S: the samples' information
 * is summed (bias_update1) and applied in one update per measurement row: the tilt rows of the
 * low-passed rotation (which change slowly by construction; taken at the block's end) and the
 * weighted mean of the vertical row of the heading updates. A block is time, not a count of
 * samples: below 1 / BIAS_BLOCK_S every sample is its own block. */
static void bias_block(imuq_robust_f32_t *s, float dt)
{
    s->bk_t += dt;
    if (s->bk_t < BIAS_BLOCK_S) {
        return;
    }
    /* the random walk of the block's duration (nothing between reads the covariance but the
     * rest blend, which moves it towards a target anyway) */
    bias_predict(s, s->bk_t);
    /* the block's mean rotation (the current one if the tilt low-pass did not run) */
    imuq_quat_f32_t qm = imuq_f32_qmul(s->qa, s->qg);
    const float n2 = FMA(s->bk_q.z, s->bk_q.z,
                         FMA(s->bk_q.y, s->bk_q.y, FMA(s->bk_q.x, s->bk_q.x, s->bk_q.w * s->bk_q.w)));
    if (s->bk_qt > 0.0f && n2 > 0.0f) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        qm.w = s->bk_q.w * inv;
        qm.x = s->bk_q.x * inv;
        qm.y = s->bk_q.y * inv;
        qm.z = s->bk_q.z * inv;
        /* rows 0, 1 of R of the block's mean rotation, through the tilt low-pass at the
         * block's duration */
        float r6[6];
        imuq_f32_rot_rows01(qm, r6);
        if (s->rl_ok == 0u) {
            for (int i = 0; i < 6; ++i) {
                s->rl_y[i] = r6[i];
                s->rl_p[i] = 0.0f;
            }
            s->rl_ok = 1u;
        } else {
            float k_e;
            float k_p;
            lp2_gains(s->par->half_wc, s->bk_qt, &k_e, &k_p);
            for (int i = 0; i < 6; ++i) {
                lp2_step_x(k_e, k_p, &s->rl_y[i], &s->rl_p[i], r6[i]);
            }
        }
    }
    if (s->bk_w > 0.0f) {
        bias_update1(s, &s->rl_y[0], s->bk_e[0], s->bk_w, s->par->bias_r_motion);
        bias_update1(s, &s->rl_y[3], s->bk_e[1], s->bk_w, s->par->bias_r_motion);
    }
    if (s->bk_hw > 0.0f) {
        float h[3];
        imuq_f32_rot_row2(qm, h);
        bias_update1(s, h, s->bk_he, s->bk_hw, s->par->bias_r_head);
    }
    if (s->bk_w > 0.0f || s->bk_hw > 0.0f) {
        bias_clip(s);
    }
    bias_block_clear(s);
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): the bad-input contract of both updates in one place (docs/reliability.md)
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
          dt <= self->par->dt_max_s)) {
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
    const float clip = self->par->clip_rad_s;
    if (clip > 0.0f && (IMUQ_FABSF(g[0]) >= clip || IMUQ_FABSF(g[1]) >= clip ||
                        IMUQ_FABSF(g[2]) >= clip)) {
        fl |= IMUQ_ROBUST_FLAG_GYRO_CLIPPED;
        self->clip_t = self->par->clip_recover_s;
    } else if (self->clip_t > 0.0f) {
        self->clip_t -= dt;
    } else {
        /* no clipping */
    }
    float dev_a2 = 0.0f;
    const uint32_t rest_fl = rest_step(self, dt, g, a, acc_ok, &dev_a2);
    fl |= rest_fl;
    const float w[3] = {g[0] - self->bias[0], g[1] - self->bias[1], g[2] - self->bias[2]};
    strapdown(self, w, dt);
    imuq_quat_f32_t q6;
    if (acc_ok) {
        fl |= acc_step(self, a, dt, dev_a2, rest_fl != 0u, &q6);
        fl |= IMUQ_ROBUST_FLAG_INITIALISED;
    } else {
        fl |= IMUQ_ROBUST_FLAG_GYRO_ONLY;
        q6 = imuq_f32_qmul(self->qa, self->qg);
    }
    if (mag != NULL) {
        const float m[3] = {mag->x, mag->y, mag->z};
        if (self->acc_n > 0u) {
            fl |= mag_step(self, m, w, dt,
                           rest_fl == 0u && self->clip_t <= 0.0f && self->t >= self->par->init_s, q6);
        } else {
            fl |= IMUQ_ROBUST_FLAG_IMU_ONLY;
        }
    }
    bias_block(self, dt);
    if (self->t < self->par->settle_s) {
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

/* ENU <-> output frame: q_out = r (x) q_enu */
static imuq_quat_f32_t frame_rot(uint8_t earth)
{
    imuq_quat_f32_t r = {1.0f, 0.0f, 0.0f, 0.0f};
    if ((imuq_earth_frame_t)earth == IMUQ_EARTH_NWU) {
        r.w = SQRT_HALF_F;
        r.z = -SQRT_HALF_F;
    } else if ((imuq_earth_frame_t)earth == IMUQ_EARTH_NED) {
        r.w = 0.0f;
        r.x = SQRT_HALF_F;
        r.y = SQRT_HALF_F;
    } else {
        /* ENU: the internal frame */
    }
    return r;
}

/* Estimate in ENU. */
static imuq_quat_f32_t quat_enu(const imuq_robust_f32_t *s)
{
    imuq_quat_f32_t qz = {1.0f, 0.0f, 0.0f, 0.0f};
    imuq_sincosf_small(0.5f * s->delta, &qz.z, &qz.w); /* |delta| <= pi */
    return imuq_f32_qnormalise(imuq_f32_qmul(qz, imuq_f32_qmul(s->qa, s->qg)));
}

imuq_quat_f32_t imuq_robust_get_quat_f32(const imuq_robust_f32_t *self)
{
    imuq_quat_f32_t out = {1.0f, 0.0f, 0.0f, 0.0f};
    if (self == NULL || self->ready != 1u || (self->flags & IMUQ_ROBUST_FLAG_INITIALISED) == 0u) {
        /* before init and before the first sample sets the orientation: identity in every
         * earth frame (as the Madgwick filters) */
        return out;
    }
    return imuq_f32_qnormalise(imuq_f32_qmul(frame_rot(self->par->earth), quat_enu(self)));
}

imuq_status_t imuq_robust_set_quat_f32(imuq_robust_f32_t *self, imuq_quat_f32_t q)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    imuq_quat_f32_t qn;
    const imuq_status_t st = imuq_quat_normalize_f32(q, &qn); /* any non-zero finite scale */
    if (st != IMUQ_OK) {
        return st;
    }
    /* q_enu = r* (x) q; held as q_g with no tilt or heading correction on top. The tilt
     * low-pass restarts at the orientation's gravity (the estimate does not jump back), the
     * heading memory restarts (the field is compared with the new heading). */
    imuq_quat_f32_t rc = frame_rot(self->par->earth);
    rc.x = -rc.x;
    rc.y = -rc.y;
    rc.z = -rc.z;
    const imuq_quat_f32_t id = {1.0f, 0.0f, 0.0f, 0.0f};
    self->qg = imuq_f32_qnormalise(imuq_f32_qmul(rc, qn));
    self->qa = id;
    self->delta = 0.0f;
    /* R(q_g) a_S of a sensor at rest in that orientation is "up" times g */
    const float lp_norm2 = FMA(self->lp_y[2], self->lp_y[2],
                               FMA(self->lp_y[1], self->lp_y[1], self->lp_y[0] * self->lp_y[0]));
    const float gref = lp_norm2 > 1.0f ? IMUQ_SQRTF(lp_norm2) : 9.81f;
    for (int i = 0; i < 3; ++i) {
        self->lp_y[i] = 0.0f;
        self->lp_p[i] = 0.0f;
        self->lp_u[i] = 0.0f;
    }
    self->lp_y[2] = gref;
    self->lp_u[2] = gref;
    if (self->acc_n == 0u) {
        self->acc_n = 1u;
    }
    if (self->t < self->par->init_s) {
        self->t = self->par->init_s; /* an orientation is given: no initial alignment */
    }
    self->rl_ok = 0u;
    bias_block_clear(self);
    self->mag_n = 0u;
    self->flags |= IMUQ_ROBUST_FLAG_INITIALISED;
    return IMUQ_OK;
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
    /* R(q)^T (0, 0, 1): the third row of R(q), as the bias update's heading row */
    float r[3];
    imuq_f32_rot_row2(quat_enu(self), r);
    up.x = r[0];
    up.y = r[1];
    up.z = r[2];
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

/* |components| beyond this saturate in get_linear_accel, so the outputs stay finite */
#define LIN_ACC_MAX 1e30f

imuq_status_t imuq_robust_get_linear_accel_f32(const imuq_robust_f32_t *self, imuq_vec3_f32_t acc,
                                               float g_norm, imuq_vec3_f32_t *sensor,
                                               imuq_vec3_f32_t *earth)
{
    const imuq_vec3_f32_t zero = {0.0f, 0.0f, 0.0f};
    imuq_status_t st = IMUQ_OK;
    if (self == NULL) {
        st = IMUQ_ERR_NULL;
    } else if (!(probe3(acc) + (g_norm - g_norm) >= 0.0f)) {
        st = IMUQ_ERR_NOT_FINITE;
    } else {
        /* valid input */
    }
    if (st != IMUQ_OK) {
        if (sensor != NULL) {
            *sensor = zero;
        }
        if (earth != NULL) {
            *earth = zero;
        }
        return st;
    }
    float v[4] = {acc.x, acc.y, acc.z, g_norm};
    for (int i = 0; i < 4; ++i) {
        v[i] = clampf(v[i], LIN_ACC_MAX);
    }
    const imuq_vec3_f32_t up = imuq_robust_get_gravity_f32(self);
    imuq_vec3_f32_t lin;
    lin.x = FMA(-v[3], up.x, v[0]);
    lin.y = FMA(-v[3], up.y, v[1]);
    lin.z = FMA(-v[3], up.z, v[2]);
    if (sensor != NULL) {
        *sensor = lin;
    }
    if (earth != NULL) {
        float le[3] = {lin.x, lin.y, lin.z};
        imuq_f32_qrotate3(imuq_robust_get_quat_f32(self), le, le);
        earth->x = le[0];
        earth->y = le[1];
        earth->z = le[2];
    }
    return IMUQ_OK;
}

uint32_t imuq_robust_get_flags_f32(const imuq_robust_f32_t *self)
{
    return self == NULL ? 0u : self->flags;
}

uint32_t imuq_robust_get_rejected_f32(const imuq_robust_f32_t *self)
{
    return self == NULL ? 0u : self->rejected;
}

/* BEGIN generated by make robust-params (test/gen/gen_robust_params.c): params_init of the
 * default config; do not edit. The unit tests check it against params_init. */
const imuq_robust_params_f32_t imuq_robust_default_params_f32 = {
    .half_wc = 0x1.e2b7dep-3f,
    .inv_tau_rest = 0x1p+1f,
    .inv_tau_ref = 0x1.99999ap-5f,
    .inv_tau_head = 0x1.99999ap-4f,
    .rest_min_s = 0x1.8p+0f,
    .rest_gyr_sq = 0x1.3f6a1ep-10f,
    .rest_acc_sq = 0x1p-2f,
    .rest_rate_sq = 0x1.3f6a1ep-8f,
    .bias_p0 = 0x1.3f6a1ep-12f,
    .bias_q = 0x1.05aa14p-24f,
    .bias_r_motion = 0x1.3f6a1ep-13f,
    .bias_r_head = 0x1.0a2dc4p-11f,
    .bias_p_rest = 0x1.265f54p-22f,
    .tau_bias_s = 0x1.8p+1f,
    .bias_max = 0x1.1df46ap-5f,
    .inv_bias_acc_sq = 0x1p-2f,
    .jerk_m_s3 = 0x1.f4p+12f,
    .jerk_hold_s = 0x1.eb851ep-6f,
    .inv_norm_rel = 0x1.0aaaacp+4f,
    .inv_dip = 0x1.4p+2f,
    .inv_new_field_s = 0x1.99999ap-5f,
    .inv_new_field_rad = 0x1.45f306p-2f,
    .reject_max_s = 0x1.4p+4f,
    .latency_s = 0x0p+0f,
    .clip_rad_s = 0x0p+0f,
    .clip_recover_s = 0x1p+1f,
    .init_s = 0x1p+0f,
    .settle_s = 0x1.cp+2f,
    .dt_max_s = 0x1p-1f,
    .earth = 0u,
    .ready = 1u,
    .reserved = {0u, 0u},
};
/* END generated */
