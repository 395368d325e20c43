/* imuq robust orientation filter, integer-only fixed point (robust_q30.h). The algorithm is
 * that of robust_f32.c step for step; docs/robust-filter.md ("Fixed point") lists the internal
 * formats. No float or double anywhere in this file. */
#include "imuq/robust_q30.h"

#include <stdbool.h>
#include <stddef.h>

#define ONE_Q30 ((int32_t)0x40000000)
#define TWO_PI_Q29 ((int64_t)3373259426) /* round(2 pi 2^29) */
#define SQRT2_Q30 ((int64_t)1518500250)
#define TWO_SQRT2_Q30 ((int64_t)3037000500)
#define SQRT_HALF_Q30 ((int32_t)759250125)
/* acc below 1/256 m/s^2 (Q20 squared, Q40) is treated as absent */
#define ACC_MIN_SQ_Q40 ((uint64_t)1 << 24)
/* sin^2(0.6 deg) in Q30: a field closer than this to vertical carries no heading */
#define MAG_HORIZ_MIN_Q30 ((uint64_t)117745)
/* vz (Q30) at or below -0.999999: upside down, turn about x */
#define VZ_FLIP_Q30 (-1073740750)

#define US_PER_S 1000000u

const imuq_robust_config_q30_t imuq_robust_default_config_q30 = {
    .tau_acc_s_q16 = 3 * 65536,
    .tau_heading_s_q16 = 10 * 65536,
    .rest_tau_s_q16 = 32768,
    .rest_min_s_q16 = 98304,
    .rest_gyr_q25 = 1171271,  /* 2 deg/s */
    .rest_acc_q16 = 32768,    /* 0.5 m/s^2 */
    .rest_rate_q25 = 2342541, /* 4 deg/s */
    .tau_bias_s_q16 = 3 * 65536,
    .bias_max_q25 = 1171271, /* 2 deg/s */
    .jerk_q16 = 10 * 65536,
    .jerk_hold_s_q16 = 1966, /* 0.03 s */
    .tau_mag_ref_s_q16 = 20 * 65536,
    .mag_norm_rel_q30 = 64424509, /* 0.06 */
    .mag_dip_q29 = 107374182,     /* 0.2 rad */
    .mag_new_field_s_q16 = 60 * 65536,
    .mag_latency_s_q16 = 0,
    .init_s_q16 = 65536,
    .dt_max_s_q16 = 32768,
    .earth = IMUQ_EARTH_ENU,
};

/* ---- integer helpers --------------------------------------------------------------------- */
static int32_t sat32(int64_t x)
{
    return x > INT32_MAX ? INT32_MAX : (x < INT32_MIN ? INT32_MIN : (int32_t)x);
}

/* round(x / 2^n), saturated to int32 */
static int32_t rsh32(int64_t x, unsigned n)
{
    return sat32(imuq_rshr_i64(x, n));
}

static int32_t shl_sat(int32_t x, unsigned n)
{
    return sat32((int64_t)x * ((int64_t)1 << n));
}

static int64_t iabs64(int64_t x)
{
    return x < 0 ? -x : x;
}

/* Q1.30 Hamilton product, each component one rounding of an exact int64 sum. */
static void qmul(const int32_t a[4], const int32_t b[4], int32_t out[4])
{
    const int64_t w = (int64_t)a[0] * b[0] - (int64_t)a[1] * b[1] - (int64_t)a[2] * b[2] -
                      (int64_t)a[3] * b[3];
    const int64_t x = (int64_t)a[0] * b[1] + (int64_t)a[1] * b[0] + (int64_t)a[2] * b[3] -
                      (int64_t)a[3] * b[2];
    const int64_t y = (int64_t)a[0] * b[2] - (int64_t)a[1] * b[3] + (int64_t)a[2] * b[0] +
                      (int64_t)a[3] * b[1];
    const int64_t z = (int64_t)a[0] * b[3] + (int64_t)a[1] * b[2] - (int64_t)a[2] * b[1] +
                      (int64_t)a[3] * b[0];
    out[0] = rsh32(w, 30);
    out[1] = rsh32(x, 30);
    out[2] = rsh32(y, 30);
    out[3] = rsh32(z, 30);
}

/* v / |v| in Q1.30 for an int32 vector of any format (n components); false if zero. */
static bool unitize(int32_t *v, int n)
{
    uint64_t n2 = 0u;
    int e;
    for (int i = 0; i < n; ++i) {
        n2 += (uint64_t)((int64_t)v[i] * v[i]);
    }
    if (n2 == 0u) {
        return false;
    }
    const uint32_t m = imuq_rsqrt_u64(n2, &e); /* 1/sqrt(n2) = m 2^-30 2^-e */
    for (int i = 0; i < n; ++i) {
        v[i] = rsh32((int64_t)v[i] * (int64_t)m, (unsigned)e);
    }
    return true;
}

static void qnormalize(int32_t q[4])
{
    if (!unitize(q, 4)) {
        q[0] = ONE_Q30;
        q[1] = 0;
        q[2] = 0;
        q[3] = 0;
    }
}

/* out = R(q) v for unit Q1.30 q and v in any format (same format out). */
static void qrotate(const int32_t q[4], const int32_t v[3], int32_t out[3])
{
    const int32_t tx = rsh32((int64_t)q[2] * v[2] - (int64_t)q[3] * v[1], 29);
    const int32_t ty = rsh32((int64_t)q[3] * v[0] - (int64_t)q[1] * v[2], 29);
    const int32_t tz = rsh32((int64_t)q[1] * v[1] - (int64_t)q[2] * v[0], 29);
    out[0] = sat32((int64_t)v[0] +
                   imuq_rshr_i64((int64_t)q[0] * tx + (int64_t)q[2] * tz - (int64_t)q[3] * ty, 30));
    out[1] = sat32((int64_t)v[1] +
                   imuq_rshr_i64((int64_t)q[0] * ty + (int64_t)q[3] * tx - (int64_t)q[1] * tz, 30));
    out[2] = sat32((int64_t)v[2] +
                   imuq_rshr_i64((int64_t)q[0] * tz + (int64_t)q[1] * ty - (int64_t)q[2] * tx, 30));
}

/* round(sqrt(x)) for x < 2^64 (result saturates at INT32_MAX as int32). */
static int32_t isqrt64(uint64_t x)
{
    int e;
    unsigned k = 0u;
    if (x == 0u) {
        return 0;
    }
    const uint32_t m = imuq_rsqrt_u64(x, &e);
    uint64_t xh = x;
    while (xh >> 32) {
        xh >>= 1;
        ++k;
    }
    /* sqrt(x) = x / sqrt(x) = xh 2^k m 2^-30 2^-e */
    const unsigned sh = (unsigned)(30 + e) - k;
    const uint64_t r = ((uint64_t)xh * m + ((uint64_t)1 << (sh - 1u))) >> sh;
    return r > (uint64_t)INT32_MAX ? INT32_MAX : (int32_t)r;
}

static int32_t wrap_q29(int64_t a)
{
    if (a > IMUQ_ANGLE_Q29_PI) {
        a -= TWO_PI_Q29;
    } else if (a < -(int64_t)IMUQ_ANGLE_Q29_PI) {
        a += TWO_PI_Q29;
    }
    return sat32(a);
}

/* ---- gains -------------------------------------------------------------------------------- */
typedef struct {
    int32_t ke_m;     /* k_e = ke_m 2^-ke_sh */
    unsigned ke_sh;
    int32_t kp;       /* Q1.30 */
    int32_t k1[4];    /* Q1.30 first-order gains: rest, bias, ref, heading */
    uint32_t dt_us;
} gains_t;

/* Butterworth gains as in robust_f32.c: x = w_c dt / 2, C = tan x ~ x (1 + x^2 / 3),
 * D = 1 + sqrt(2) C + C^2, k_e = C^2 / D, k_p = (2 sqrt(2) C + 2 C^2) / D. 1/D by Newton. */
static void lp_gains(uint32_t half_wc_q24, imuq_dt_q32_t dt, gains_t *g)
{
    const uint64_t x40 = ((uint64_t)half_wc_q24 * dt) >> 16; /* Q56 -> Q40, x <= 0.25 */
    const int64_t x30 = (int64_t)(x40 >> 10);
    const int64_t x3_30 = imuq_rshr_i64(imuq_rshr_i64(x30 * x30, 30) * x30, 30);
    const int64_t c40 = (int64_t)x40 + imuq_rshr_i64(x3_30 * 1431655765, 32) * 1024; /* + x^3/3 */
    unsigned s = 0u;
    int64_t cm = c40;
    while (cm >= ((int64_t)1 << 31)) {
        cm >>= 1;
        ++s;
    }
    const int64_t c30 = imuq_rshr_i64(c40, 10);
    const int64_t c2_30 = imuq_rshr_i64(c30 * c30, 30);
    const int64_t d = imuq_rshr_i64(SQRT2_Q30 * c30, 30) + c2_30; /* D - 1, Q30 */
    int64_t r = ONE_Q30 - d + imuq_rshr_i64(d * d, 30);          /* 1/(1+d) to O(d^3) */
    for (int i = 0; i < 3; ++i) {
        const int64_t dr = imuq_rshr_i64((ONE_Q30 + d) * r, 30); /* D r, Q30 */
        r = imuq_rshr_i64(r * (2 * (int64_t)ONE_Q30 - dr), 30);
    }
    /* k_e = cm^2 2^(2s) 2^-80 r 2^-30: keep a 31-bit mantissa */
    const int64_t c2m = imuq_rshr_i64(cm * cm, 31);             /* 2^(2s - 80 + 31) units */
    g->ke_m = rsh32(c2m * r, 30);                              /* k_e = ke_m 2^-(49 - 2s) */
    g->ke_sh = 49u - 2u * s;
    g->kp = rsh32(imuq_rshr_i64(TWO_SQRT2_Q30 * c30, 30) + 2 * c2_30, 0);
    g->kp = rsh32((int64_t)g->kp * r, 30);
}

static void make_gains(const imuq_robust_q30_t *s, imuq_dt_q32_t dt, gains_t *g)
{
    lp_gains(s->half_wc_q24, dt, g);
    for (int i = 0; i < 4; ++i) {
        const uint64_t k = ((uint64_t)dt * s->inv_tau_q16[i]) >> 18; /* Q48 -> Q30 */
        g->k1[i] = k > (uint64_t)ONE_Q30 ? ONE_Q30 : (int32_t)k;
    }
    g->dt_us = (uint32_t)(((uint64_t)dt * US_PER_S + 0x80000000u) >> 32);
}

/* ---- config -------------------------------------------------------------------------------- */
static bool in_range(int32_t v, int32_t lo, int32_t hi)
{
    return v >= lo && v <= hi;
}

#define S_Q16(sec) ((int32_t)((sec) * 65536))

static bool config_valid(const imuq_robust_config_q30_t *c)
{
    if (!(in_range(c->tau_acc_s_q16, 3277, S_Q16(100)) &&
          in_range(c->tau_heading_s_q16, 3277, S_Q16(1000)) &&
          in_range(c->rest_tau_s_q16, 655, S_Q16(10)) &&
          in_range(c->rest_min_s_q16, 0, S_Q16(100)) &&
          in_range(c->rest_gyr_q25, 1, IMUQ_RATE_Q25_ONE) &&
          in_range(c->rest_acc_q16, 1, S_Q16(10)) &&
          in_range(c->rest_rate_q25, 1, IMUQ_RATE_Q25_ONE) &&
          in_range(c->tau_bias_s_q16, 655, S_Q16(1000)) &&
          in_range(c->bias_max_q25, 0, IMUQ_RATE_Q25_ONE) &&
          in_range(c->jerk_q16, 6554, S_Q16(100)) &&
          in_range(c->jerk_hold_s_q16, 0, S_Q16(10)) &&
          in_range(c->tau_mag_ref_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_norm_rel_q30, 1073742, ONE_Q30) &&
          in_range(c->mag_dip_q29, 536871, 805306368) &&
          in_range(c->mag_new_field_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_latency_s_q16, -6554, 6554) && in_range(c->init_s_q16, 0, S_Q16(10)) &&
          in_range(c->dt_max_s_q16, 1, 65535) &&
          (c->earth == IMUQ_EARTH_ENU || c->earth == IMUQ_EARTH_NED ||
           c->earth == IMUQ_EARTH_NWU))) {
        return false;
    }
    /* low-pass step x = dt_max sqrt(2) / (2 tau_acc) <= 0.25 (the gain formulas' range) */
    return (int64_t)c->dt_max_s_q16 * 2 * SQRT2_Q30 <= (int64_t)c->tau_acc_s_q16 * ONE_Q30;
}

static uint32_t s_q16_to_us(int32_t t)
{
    return (uint32_t)(((uint64_t)(uint32_t)t * US_PER_S + 32768u) >> 16);
}

static uint32_t inv_q16(int32_t tau_q16)
{
    return (uint32_t)((((uint64_t)1 << 32) + (uint64_t)(tau_q16 / 2)) / (uint64_t)tau_q16);
}

static void reset_state(imuq_robust_q30_t *s)
{
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = 0;
        s->gyr_lp[i] = 0;
        s->acc_lp[i] = 0;
        s->lp_y[i] = 0;
        s->lp_p[i] = 0;
        s->lp_u[i] = 0;
        s->acc_prev[i] = 0;
    }
    s->qg[0] = ONE_Q30;
    s->qa[0] = ONE_Q30;
    for (int i = 1; i < 4; ++i) {
        s->qg[i] = 0;
        s->qa[i] = 0;
    }
    s->delta = 0;
    s->mag_norm = 0;
    s->mag_dip = 0;
    s->cand_norm = 0;
    s->cand_dip = 0;
    s->rest_us = 0u;
    s->gate_us = 0u;
    s->reject_us = 0u;
    s->t_us = 0u;
    s->acc_n = 0u;
    s->mag_n = 0u;
    s->flags = 0u;
    s->rejected = 0u;
}

imuq_status_t imuq_robust_init_q30(imuq_robust_q30_t *self, const imuq_robust_config_q30_t *cfg)
{
    if (self == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    if (!config_valid(cfg)) {
        return IMUQ_ERR_CONFIG;
    }
    /* sqrt(2)/2 / tau: Q30 / Q16 -> Q14, scaled to Q24 */
    self->half_wc_q24 =
        (uint32_t)((((uint64_t)SQRT_HALF_Q30 << 10) + (uint64_t)(cfg->tau_acc_s_q16 / 2)) /
                   (uint64_t)cfg->tau_acc_s_q16);
    self->inv_tau_q16[0] = inv_q16(cfg->rest_tau_s_q16);
    self->inv_tau_q16[1] = inv_q16(cfg->tau_bias_s_q16);
    self->inv_tau_q16[2] = inv_q16(cfg->tau_mag_ref_s_q16);
    self->inv_tau_q16[3] = inv_q16(cfg->tau_heading_s_q16);
    self->rest_gyr_sq = rsh32((int64_t)cfg->rest_gyr_q25 * cfg->rest_gyr_q25, 20);
    self->rest_rate_sq = rsh32((int64_t)cfg->rest_rate_q25 * cfg->rest_rate_q25, 20);
    self->rest_acc_sq = rsh32((int64_t)cfg->rest_acc_q16 * cfg->rest_acc_q16, 8);
    self->bias_max = shl_sat(cfg->bias_max_q25, 5);
    self->jerk_sq = rsh32((int64_t)cfg->jerk_q16 * cfg->jerk_q16, 22);
    self->jerk_hold_us = s_q16_to_us(cfg->jerk_hold_s_q16);
    self->rest_min_us = s_q16_to_us(cfg->rest_min_s_q16);
    self->norm_rel = cfg->mag_norm_rel_q30;
    self->inv_dip_q16 =
        (int32_t)((((uint64_t)1 << 45) + (uint64_t)(cfg->mag_dip_q29 / 2)) / (uint64_t)cfg->mag_dip_q29);
    self->new_field_us = s_q16_to_us(cfg->mag_new_field_s_q16);
    self->latency_q16 = cfg->mag_latency_s_q16;
    self->init_us = s_q16_to_us(cfg->init_s_q16);
    self->dt_max_q32 = (uint32_t)cfg->dt_max_s_q16 << 16;
    self->earth = (uint8_t)cfg->earth;
    reset_state(self);
    self->ready = 1u;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_reset_q30(imuq_robust_q30_t *self)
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

/* ---- steps --------------------------------------------------------------------------------- */
/* d^2 in Q(2f - sh) when |d| < 2^31, else "huge" */
static int64_t sq_shift(int64_t d, unsigned sh, bool *huge)
{
    if (iabs64(d) >= ((int64_t)1 << 31)) {
        *huge = true;
        return 0;
    }
    return (d * d) >> sh;
}

static uint32_t rest_step(imuq_robust_q30_t *s, const gains_t *k, const int32_t g30[3],
                          const int32_t a20[3], bool acc_ok)
{
    int64_t dg2 = 0;
    int64_t da2 = 0;
    int64_t dr2 = 0;
    bool huge = false;
    for (int i = 0; i < 3; ++i) {
        s->gyr_lp[i] = rsh32((int64_t)s->gyr_lp[i] +
                                 imuq_rshr_i64((int64_t)k->k1[0] * ((int64_t)g30[i] - s->gyr_lp[i]), 30),
                             0);
        dg2 += sq_shift((int64_t)g30[i] - s->gyr_lp[i], 30, &huge);
        dr2 += sq_shift((int64_t)s->gyr_lp[i] - s->bias[i], 30, &huge);
        if (acc_ok) {
            s->acc_lp[i] = sat32((int64_t)s->acc_lp[i] +
                                 imuq_rshr_i64((int64_t)k->k1[0] * ((int64_t)a20[i] - s->acc_lp[i]), 30));
            da2 += sq_shift((int64_t)a20[i] - s->acc_lp[i], 16, &huge);
        }
    }
    if (acc_ok && !huge && dg2 < s->rest_gyr_sq && da2 < s->rest_acc_sq && dr2 < s->rest_rate_sq) {
        if (s->rest_us < s->rest_min_us) {
            s->rest_us += k->dt_us;
        }
    } else {
        s->rest_us = 0u;
    }
    if (s->rest_us < s->rest_min_us) {
        return 0u;
    }
    int64_t b2 = 0;
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = sat32((int64_t)s->bias[i] +
                           imuq_rshr_i64((int64_t)k->k1[1] * ((int64_t)s->gyr_lp[i] - s->bias[i]), 30));
        b2 += ((int64_t)s->bias[i] * s->bias[i]) >> 30;
    }
    if (b2 > (((int64_t)s->bias_max * s->bias_max) >> 30)) {
        int32_t u[3] = {s->bias[0], s->bias[1], s->bias[2]};
        if (unitize(u, 3)) {
            for (int i = 0; i < 3; ++i) {
                s->bias[i] = rsh32((int64_t)u[i] * s->bias_max, 30);
            }
        }
    }
    return IMUQ_ROBUST_FLAG_AT_REST | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* q_g <- q_g (x) exp((0, w dt / 2)); w in Q6.25. Series to p^6 for a half-angle <= 0.5 rad,
 * larger steps halved first and the increment squared back. */
static void strapdown(imuq_robust_q30_t *s, const int32_t w25[3], imuq_dt_q32_t dt)
{
    int64_t h64[3];
    int32_t h[3];
    unsigned halvings = 0u;
    for (int i = 0; i < 3; ++i) {
        h64[i] = imuq_rshr_i64((int64_t)w25[i] * (int64_t)dt, 28); /* Q57 -> Q30 of w dt / 2 */
    }
    /* up to 32 rad per step: halve until every component is below 0.5 rad */
    while ((iabs64(h64[0]) | iabs64(h64[1]) | iabs64(h64[2])) >= ((int64_t)1 << 29) && halvings < 16u) {
        for (int i = 0; i < 3; ++i) {
            h64[i] = imuq_rshr_i64(h64[i], 1);
        }
        ++halvings;
    }
    for (int i = 0; i < 3; ++i) {
        h[i] = (int32_t)h64[i];
    }
    int64_t p2 = 0;
    for (;;) {
        p2 = imuq_rshr_i64((int64_t)h[0] * h[0] + (int64_t)h[1] * h[1] + (int64_t)h[2] * h[2], 30);
        if (p2 <= (ONE_Q30 >> 2) || halvings >= 16u) {
            break;
        }
        for (int i = 0; i < 3; ++i) {
            h[i] = rsh32(h[i], 1);
        }
        ++halvings;
    }
    const int64_t p4 = imuq_rshr_i64(p2 * p2, 30);
    const int64_t p6 = imuq_rshr_i64(p4 * p2, 30);
    /* divisions by constants as multiplications by round(2^32 / n) (no 64-bit divide call) */
    const int64_t cs = ONE_Q30 - imuq_rshr_i64(p2, 1) + imuq_rshr_i64(p4 * 178956971, 32) -
                       imuq_rshr_i64(p6 * 5965232, 32);
    const int64_t sc = ONE_Q30 - imuq_rshr_i64(p2 * 715827883, 32) +
                       imuq_rshr_i64(p4 * 35791394, 32) - imuq_rshr_i64(p6 * 852176, 32);
    int32_t dq[4] = {sat32(cs), rsh32(sc * h[0], 30), rsh32(sc * h[1], 30), rsh32(sc * h[2], 30)};
    for (unsigned i = 0u; i < halvings; ++i) {
        qmul(dq, dq, dq);
    }
    qmul(s->qg, dq, s->qg);
    qnormalize(s->qg);
}

static uint32_t acc_step(imuq_robust_q30_t *s, const gains_t *k, const int32_t a20[3],
                         imuq_vec3_q16_t acc)
{
    uint32_t fl = 0u;
    int32_t ai[3];
    qrotate(s->qg, a20, ai);
    const int32_t a5[3] = {rsh32(acc.x, 11), rsh32(acc.y, 11), rsh32(acc.z, 11)};
    int64_t j2 = 0;
    for (int i = 0; i < 3; ++i) {
        const int32_t c = a5[i] > INT16_MAX ? INT16_MAX : (a5[i] < INT16_MIN ? INT16_MIN : a5[i]);
        const int64_t d = (int64_t)c - s->acc_prev[i];
        j2 += d * d;
        s->acc_prev[i] = (int16_t)c;
    }
    if (s->acc_n > 0u && j2 > s->jerk_sq) {
        s->gate_us = s->jerk_hold_us;
    }
    if (s->gate_us > 0u) {
        s->gate_us = s->gate_us > k->dt_us ? s->gate_us - k->dt_us : 0u;
        fl |= IMUQ_ROBUST_FLAG_ACC_GATED;
    } else if (s->t_us < s->init_us || s->acc_n == 0u) {
        if (s->acc_n < UINT16_MAX) {
            s->acc_n++;
        }
        for (int i = 0; i < 3; ++i) {
            const int64_t x40 = (int64_t)ai[i] * ((int64_t)1 << 20);
            s->lp_y[i] += (x40 - s->lp_y[i]) / (int64_t)s->acc_n;
            s->lp_p[i] = 0;
            s->lp_u[i] = ai[i];
        }
    } else {
        /* the increment form of robust_f32.c, in Q40 with exact int64 accumulation */
        for (int i = 0; i < 3; ++i) {
            const int64_t y = s->lp_y[i];
            const int64_t e0 = (int64_t)s->lp_u[i] * ((int64_t)1 << 20) - y;
            const int64_t e1 = (int64_t)ai[i] * ((int64_t)1 << 20) - y;
            const int32_t sum22 = rsh32(e0 + e1, 18);
            const int32_t p36 = rsh32(s->lp_p[i], 4);
            const int64_t dp = imuq_rshr_i64((int64_t)k->ke_m * sum22, k->ke_sh + 22u - 40u) -
                               imuq_rshr_i64((int64_t)k->kp * p36, 26);
            s->lp_y[i] = y + 2 * s->lp_p[i] + dp;
            s->lp_p[i] += dp;
            s->lp_u[i] = ai[i];
        }
    }
    /* tilt: rotate q_a so that R(q_a) y points up */
    const int32_t y20[3] = {rsh32(s->lp_y[0], 20), rsh32(s->lp_y[1], 20), rsh32(s->lp_y[2], 20)};
    int32_t v[3];
    qrotate(s->qa, y20, v);
    uint64_t n2 = 0u;
    for (int i = 0; i < 3; ++i) {
        n2 += (uint64_t)((int64_t)v[i] * v[i]);
    }
    if (n2 > ACC_MIN_SQ_Q40 && unitize(v, 3)) {
        int32_t corr[4];
        if (v[2] > VZ_FLIP_Q30) {
            /* shortest arc from v to up: (1 + vz, vy, -vx, 0) normalised (Q29 before) */
            corr[0] = (int32_t)(((int64_t)ONE_Q30 + v[2]) / 2);
            corr[1] = v[1] / 2;
            corr[2] = -(v[0] / 2);
            corr[3] = 0;
            qnormalize(corr);
        } else {
            corr[0] = 0;
            corr[1] = ONE_Q30;
            corr[2] = 0;
            corr[3] = 0;
        }
        qmul(corr, s->qa, s->qa);
        qnormalize(s->qa);
    }
    return fl;
}

static uint32_t mag_step(imuq_robust_q30_t *s, const gains_t *k, imuq_vec3_q16_t mag,
                         const int32_t w25[3])
{
    int32_t m[3] = {mag.x, mag.y, mag.z};
    if (s->latency_q16 != 0) {
        const int32_t c[3] = {
            rsh32((int64_t)mag.y * w25[2] - (int64_t)mag.z * w25[1], 25),
            rsh32((int64_t)mag.z * w25[0] - (int64_t)mag.x * w25[2], 25),
            rsh32((int64_t)mag.x * w25[1] - (int64_t)mag.y * w25[0], 25)};
        for (int i = 0; i < 3; ++i) {
            m[i] = sat32((int64_t)m[i] + imuq_rshr_i64((int64_t)s->latency_q16 * c[i], 16));
        }
    }
    int32_t mi[3];
    int32_t me[3];
    qrotate(s->qg, m, mi);
    qrotate(s->qa, mi, me);
    const uint64_t h2 = (uint64_t)((int64_t)me[0] * me[0]) + (uint64_t)((int64_t)me[1] * me[1]);
    const uint64_t n2 = h2 + (uint64_t)((int64_t)me[2] * me[2]);
    if (n2 == 0u || h2 <= (n2 >> 30) * MAG_HORIZ_MIN_Q30) {
        return IMUQ_ROBUST_FLAG_IMU_ONLY;
    }
    const int32_t hn = isqrt64(h2);
    const int32_t norm = isqrt64(n2);
    const int32_t dip = imuq_atan2_q29(me[2], hn);
    const int32_t err = wrap_q29((int64_t)imuq_atan2_q29(me[0], me[1]) - s->delta);
    uint32_t fl = 0u;
    if (s->mag_n == 0u || s->t_us < s->init_us) {
        if (s->mag_n < UINT16_MAX) {
            s->mag_n++;
        }
        const int32_t n = (int32_t)s->mag_n;
        s->mag_norm += (norm - s->mag_norm) / n;
        s->mag_dip += (int32_t)(((int64_t)dip - s->mag_dip) / n);
        s->cand_norm = s->mag_norm;
        s->cand_dip = s->mag_dip;
        s->delta = wrap_q29((int64_t)s->delta + err / n);
        return 0u;
    }
    /* weights 1 - dn^2, 1 - dd^2 (Q30), dn = (norm - ref) / (rel ref), dd = (dip - ref) / th */
    const int64_t den = imuq_rshr_i64((int64_t)s->norm_rel * s->mag_norm, 30); /* Q16 */
    const int64_t num = (int64_t)norm - s->mag_norm;
    int64_t wt = 0;
    const int64_t dd = imuq_rshr_i64(((int64_t)dip - s->mag_dip) * s->inv_dip_q16, 15); /* Q30 */
    if (den > 0 && iabs64(num) < den && iabs64(dd) < ONE_Q30) {
        const int64_t dn = (num * ((int64_t)1 << 30)) / den;
        const int64_t wn = ONE_Q30 - imuq_rshr_i64(dn * dn, 30);
        const int64_t wd = ONE_Q30 - imuq_rshr_i64(dd * dd, 30);
        wt = imuq_rshr_i64(wn * wd, 30);
    }
    if (wt > 0) {
        const int64_t kr = imuq_rshr_i64((int64_t)k->k1[2] * wt, 30);
        s->mag_norm = sat32((int64_t)s->mag_norm + imuq_rshr_i64(kr * num, 30));
        s->mag_dip = sat32((int64_t)s->mag_dip + imuq_rshr_i64(kr * ((int64_t)dip - s->mag_dip), 30));
        s->cand_norm = norm;
        s->cand_dip = dip;
        s->reject_us = 0u;
    } else {
        fl |= IMUQ_ROBUST_FLAG_MAG_REJECTED;
        const int64_t cden = imuq_rshr_i64((int64_t)s->norm_rel * s->cand_norm, 30);
        const int64_t cnum = (int64_t)norm - s->cand_norm;
        const int64_t cdd = ((int64_t)dip - s->cand_dip) * s->inv_dip_q16; /* Q45 */
        if (iabs64(cnum) < cden && iabs64(cdd) < ((int64_t)1 << 45)) {
            s->cand_norm = sat32((int64_t)s->cand_norm + imuq_rshr_i64((int64_t)k->k1[2] * cnum, 30));
            s->cand_dip = sat32((int64_t)s->cand_dip +
                                imuq_rshr_i64((int64_t)k->k1[2] * ((int64_t)dip - s->cand_dip), 30));
            s->reject_us += k->dt_us;
            if (s->reject_us >= s->new_field_us) {
                s->mag_norm = s->cand_norm;
                s->mag_dip = s->cand_dip;
                s->reject_us = 0u;
                fl |= IMUQ_ROBUST_FLAG_MAG_NEW_FIELD;
            }
        } else {
            s->cand_norm = norm;
            s->cand_dip = dip;
            s->reject_us = 0u;
        }
    }
    const int64_t kh = imuq_rshr_i64((int64_t)k->k1[3] * wt, 30);
    s->delta = wrap_q29((int64_t)s->delta + imuq_rshr_i64(kh * err, 30));
    return fl;
}

static imuq_status_t update(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr, imuq_vec3_q16_t acc,
                            const imuq_vec3_q16_t *mag, imuq_dt_q32_t dt)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    const uint32_t keep = self->flags & IMUQ_ROBUST_FLAG_INITIALISED;
    if (dt == 0u || dt > self->dt_max_q32) {
        if (self->rejected < UINT32_MAX) {
            self->rejected++;
        }
        self->flags = keep | IMUQ_ROBUST_FLAG_REJECTED;
        return IMUQ_ERR_RANGE;
    }
    gains_t k;
    make_gains(self, dt, &k);
    const int32_t g30[3] = {shl_sat(gyr.x, 5), shl_sat(gyr.y, 5), shl_sat(gyr.z, 5)};
    const int32_t a20[3] = {shl_sat(acc.x, 4), shl_sat(acc.y, 4), shl_sat(acc.z, 4)};
    uint64_t an2 = 0u;
    for (int i = 0; i < 3; ++i) {
        an2 += (uint64_t)((int64_t)a20[i] * a20[i]);
    }
    const bool acc_ok = an2 > ACC_MIN_SQ_Q40;
    uint32_t fl = keep;
    if (self->t_us == 0u) {
        for (int i = 0; i < 3; ++i) {
            self->gyr_lp[i] = g30[i];
            self->acc_lp[i] = a20[i];
        }
    }
    fl |= rest_step(self, &k, g30, a20, acc_ok);
    const int32_t w25[3] = {sat32((int64_t)gyr.x - imuq_rshr_i64(self->bias[0], 5)),
                            sat32((int64_t)gyr.y - imuq_rshr_i64(self->bias[1], 5)),
                            sat32((int64_t)gyr.z - imuq_rshr_i64(self->bias[2], 5))};
    strapdown(self, w25, dt);
    if (acc_ok) {
        fl |= acc_step(self, &k, a20, acc);
        fl |= IMUQ_ROBUST_FLAG_INITIALISED;
    } else {
        fl |= IMUQ_ROBUST_FLAG_GYRO_ONLY;
    }
    if (mag != NULL) {
        if (self->acc_n > 0u) {
            fl |= mag_step(self, &k, *mag, w25);
        } else {
            fl |= IMUQ_ROBUST_FLAG_IMU_ONLY;
        }
    }
    if (self->t_us < self->init_us) {
        self->t_us += k.dt_us;
    }
    if (self->t_us == 0u) {
        self->t_us = 1u; /* init 0 or dt below 0.5 us: still mark the first sample as done */
    }
    self->flags = fl;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_update_imu_q30(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr,
                                         imuq_vec3_q16_t acc, imuq_dt_q32_t dt)
{
    return update(self, gyr, acc, NULL, dt);
}

imuq_status_t imuq_robust_update_marg_q30(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr,
                                          imuq_vec3_q16_t acc, imuq_vec3_q16_t mag,
                                          imuq_dt_q32_t dt)
{
    return update(self, gyr, acc, &mag, dt);
}

imuq_quat_q30_t imuq_robust_get_quat_q30(const imuq_robust_q30_t *self)
{
    imuq_quat_q30_t out = {ONE_Q30, 0, 0, 0};
    if (self == NULL || self->ready != 1u) {
        return out;
    }
    int32_t qz[4] = {0, 0, 0, 0};
    int32_t t[4];
    int32_t q[4];
    imuq_sincos_q30(imuq_asr_i32(self->delta, 1), &qz[3], &qz[0]);
    qmul(self->qa, self->qg, t);
    qmul(qz, t, q);
    if (self->earth == (uint8_t)IMUQ_EARTH_NWU) {
        const int32_t r[4] = {SQRT_HALF_Q30, 0, 0, -SQRT_HALF_Q30};
        qmul(r, q, q);
    } else if (self->earth == (uint8_t)IMUQ_EARTH_NED) {
        const int32_t r[4] = {0, SQRT_HALF_Q30, SQRT_HALF_Q30, 0};
        qmul(r, q, q);
    }
    qnormalize(q);
    out.w = q[0];
    out.x = q[1];
    out.y = q[2];
    out.z = q[3];
    return out;
}

imuq_vec3_q25_t imuq_robust_get_bias_q30(const imuq_robust_q30_t *self)
{
    imuq_vec3_q25_t b = {0, 0, 0};
    if (self != NULL && self->ready == 1u) {
        b.x = rsh32(self->bias[0], 5);
        b.y = rsh32(self->bias[1], 5);
        b.z = rsh32(self->bias[2], 5);
    }
    return b;
}

uint32_t imuq_robust_get_flags_q30(const imuq_robust_q30_t *self)
{
    return self == NULL ? 0u : self->flags;
}

uint32_t imuq_robust_get_rejected_q30(const imuq_robust_q30_t *self)
{
    return self == NULL ? 0u : self->rejected;
}
