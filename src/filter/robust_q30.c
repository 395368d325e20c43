/* imuq robust orientation filter, integer-only fixed point (robust_q30.h). The algorithm is
 * that of robust_f32.c step for step; docs/robust-filter.md ("Fixed point") lists the internal
 * formats. No float or double anywhere in this file. */
#include "imuq/robust_q30.h"
#include "../math/fixed_internal.h"

#include <stdbool.h>
#include <stddef.h>

/* The state keeps the flags word in 16 bits. */
typedef char robust_q30_flags_fit_16_bits[(IMUQ_ROBUST_FLAG_CLIP_RECOVERY <= 0x8000u) ? 1 : -1];

#define ONE_Q30 ((int32_t)0x40000000)
/* UQ0.32 s: the bias measurement updates run once per 0.1 s (bias_block) */
#define BIAS_BLOCK_T 429496730u
#define TWO_PI_Q29 ((int64_t)3373259426) /* round(2 pi 2^29) */
#define SQRT2_Q30 ((int64_t)1518500250)
#define SQRT_HALF_Q30 ((int32_t)759250125)
/* acc below 1/256 m/s^2 (Q20 squared, Q40) is treated as absent */
#define ACC_MIN_SQ_Q40 ((uint64_t)1 << 24)
/* sin(0.6 deg) in Q30: a field closer than this to vertical carries no heading */
#define MAG_SIN_MIN_Q30 11243993
/* vz (Q30) at or below -0.999999: upside down, turn about x */
#define VZ_FLIP_Q30 (-1073740750)


/* Powers of two as plain constants (a left shift of a signed 1 is MISRA 10.1). */
#define P2_14 16384
#define P2_15 32768
#define P2_16 65536
#define P2_24 16777216
#define P2_26 67108864
#define P2_27 134217728
#define P2_28 268435456
#define P2_20_I64 ((int64_t)1048576)
#define P2_24_I64 ((int64_t)16777216)
#define P2_29_I64 ((int64_t)536870912)
#define P2_30_I64 ((int64_t)1073741824)
#define P2_31_I64 ((int64_t)2147483648)

const imuq_robust_config_q30_t imuq_robust_default_config_q30 = {
    .tau_acc_s_q16 = 3 * 65536,
    .tau_heading_s_q16 = 10 * 65536,
    .rest_tau_s_q16 = 32768,
    .rest_min_s_q16 = 98304,
    .rest_gyr_rad_s_q25 = 1171271,  /* 2 deg/s */
    .rest_acc_m_s2_q16 = 32768,     /* 0.5 m/s^2 */
    .rest_rate_rad_s_q25 = 2342541, /* 4 deg/s */
    .bias_sigma_init_rad_s_q25 = 585636,  /* 1 deg/s */
    .bias_sigma_motion_rad_s_q25 = 58564, /* 0.1 deg/s */
    .bias_sigma_rest_rad_s_q25 = 17569,   /* 0.03 deg/s */
    .bias_forget_s_q16 = 50 * 65536,
    .tau_bias_s_q16 = 3 * 65536,
    .bias_max_rad_s_q25 = 1171271, /* 2 deg/s */
    .bias_acc_m_s2_q16 = 2 * 65536,
    .jerk_m_s3_q8 = (int32_t)8000 * 256, /* 16-bit int targets: the product in 32 bits */
    .jerk_hold_s_q16 = 1966, /* 0.03 s */
    .tau_mag_ref_s_q16 = 20 * 65536,
    .mag_norm_rel_q30 = 64424509, /* 0.06 */
    .mag_dip_rad_q29 = 107374182, /* 0.2 rad */
    .mag_new_field_s_q16 = 20 * 65536,
    .mag_new_field_rad_q16 = 205887, /* pi */
    .mag_reject_max_s_q16 = 20 * 65536,
    .mag_latency_s_q16 = 0,
    .gyro_range_rad_s_q25 = 0,
    .clip_recover_s_q16 = 2 * 65536,
    .init_s_q16 = 65536,
    .dt_max_s_uq32 = 0x80000000u, /* 0.5 s */
    .earth = IMUQ_EARTH_ENU,
};

/* ---- integer helpers --------------------------------------------------------------------
 * Products, shifts and saturation are the math layer's (fixed_internal.h: one multiply rule
 * per core, its inline forms on the hot path, fx_mulq for the products of two fixed-point
 * numbers); what follows is specific to this filter. */
/* ---- gains -------------------------------------------------------------------------------- */
typedef struct {
    int32_t ke_m;     /* k_e = ke_m 2^-ke_sh */
    unsigned ke_sh;
    int32_t kp;       /* Q1.30 */
} lp_gains_t;

typedef struct {
    int32_t k1[4];    /* Q1.30 first-order gains dt / tau: rest, bias (<= 1), ref (<= 2), heading (<= 1) */
    uint32_t dt_t;    /* Q12.20 s (the timers) */
    uint32_t dt_t16;  /* Q16.16 s (the rejection timer) */
} gains_t;

/* Butterworth gains as in robust_f32.c: x = w_c dt / 2, C = tan x ~ x (1 + x^2 / 3),
 * D = 1 + sqrt(2) C + C^2, k_e = C^2 / D, k_p = (2 sqrt(2) C + 2 C^2) / D. Computed every
 * update (no cache in the state), so the usual case is cheap: below x = 2^-7 (tau_acc 3 s:
 * any rate above 30 Hz) C = x, whose relative error x^2 / 3 < 2.1e-5 moves the cutoff by as
 * much (the low-pass's unit DC gain does not depend on the gains), and below D - 1 = 2^-6 the
 * series 1/D = 1 - sqrt(2) C + C^2 - C^4 is exact to C^5 (< 0.25 LSB); larger steps take the
 * x^3 term and Newton's 1/D. x is limited to 0.25 (config validation keeps the normal gains
 * there; the 10x faster clip recovery is clamped to it). */
static void lp_gains(uint32_t half_wc_q24, imuq_dt_q32_t dt, lp_gains_t *g)
{
    uint64_t x40 = fx_umul64_inl(half_wc_q24, dt) >> 16; /* Q56 -> Q40 */
    const uint64_t xmax = (uint64_t)1u << 38;   /* 0.25 */
    if (x40 > xmax) {
        x40 = xmax;
    }
    int64_t c40 = (int64_t)x40;
    if (x40 >= ((uint64_t)1u << 33)) { /* x >= 2^-7: + x^3 / 3 */
        const int32_t x30 = (int32_t)(x40 >> 10);
        const int32_t x2_30 = fx_mulq(x30, x30, 30);
        const int32_t x3_30 = fx_mulq(x2_30, x30, 30);
        c40 += fx_rshr64_lim(fx_mul64_inl(x3_30, 1431655765), 32) * 1024;
    }
    /* C = cm 2^(sh - up - 40) with cm in [2^30, 2^31) (a long tau at a high rate makes C
     * small: its square keeps 30 bits all the same) */
    unsigned sh = 0u;
    unsigned up = 0u;
    int64_t cm = c40;
    while (cm >= P2_31_I64) {
        cm = fx_asr64(cm, 1);
        ++sh;
    }
    uint32_t cu = (uint32_t)cm; /* < 2^31 */
    while (cu != 0u && cu < 0x40000000u && up < 15u) {
        cu <<= 1;
        ++up;
    }
    const int32_t c30 = (int32_t)fx_rshr64_lim(c40, 10);
    /* C^2 = c2m 2^-(49 - 2 sh + 2 up), a 31-bit mantissa; in Q30 for the sums */
    const int32_t c2m = (int32_t)fx_rshr64_lim(fx_mul64_inl((int32_t)cu, (int32_t)cu), 31);
    const unsigned c2_sh = 19u + 2u * up - 2u * sh;
    const int32_t c2_30 = c2_sh <= 31u ? fx_rshr32(c2m, c2_sh) : 0; /* (c2m may be near INT32_MAX) */
    int32_t s2;      /* sqrt(2) C, Q30 */
    if (c30 <= P2_28) {
        s2 = fx_mulq30_small((int32_t)SQRT2_Q30, c30); /* within 2 LSB */
    } else {
        s2 = fx_mulq((int32_t)SQRT2_Q30, c30, 30);
    }
    const int32_t d = s2 + c2_30; /* D - 1, Q30 */
    int32_t r;
    if (d < P2_24) {
        r = ONE_Q30 - s2 + c2_30;
        if (c2_30 >= P2_15) { /* C^4 below 1 LSB otherwise */
            r -= fx_mulq(c2_30, c2_30, 30);
        }
    } else {
        r = ONE_Q30 - d + fx_mulq(d, d, 30); /* 1/D to O(d^3), then Newton */
        for (int i = 0; i < 3; ++i) {
            const int32_t dr = fx_mulq(ONE_Q30 + d, r, 30); /* D r, Q30 */
            r = fx_mulq(r, fx_sat32(2 * (int64_t)ONE_Q30 - dr), 30); /* 2 - D r ~ 1 */
        }
    }
    g->ke_m = fx_mulq(c2m, r, 30); /* k_e = ke_m 2^-(49 - 2 sh + 2 up) */
    g->ke_sh = 49u + 2u * up - 2u * sh;
    const int32_t kp0 = 2 * (s2 + c2_30); /* Q30 */
    g->kp = (kp0 <= P2_28 && r < ONE_Q30 + P2_28) ? fx_mulq30_small(r, kp0) : fx_mulq(kp0, r, 30);
}

static void make_gains(const imuq_robust_params_q30_t *p, imuq_dt_q32_t dt, gains_t *g)
{
    for (int i = 0; i < 4; ++i) {
        const uint64_t k = fx_umul64_inl(dt, p->inv_tau_q16[i]) >> 18; /* Q48 -> Q30 */
        const uint64_t lim = i == 2 ? (uint64_t)INT32_MAX : (uint64_t)ONE_Q30;
        g->k1[i] = k > lim ? (int32_t)lim : (int32_t)k;
    }
    g->dt_t = (uint32_t)(((uint64_t)dt + 2048u) >> 12);
    g->dt_t16 = (uint32_t)(((uint64_t)dt + 32768u) >> 16);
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
          in_range(c->rest_gyr_rad_s_q25, 1, IMUQ_RATE_Q25_ONE) &&
          in_range(c->rest_acc_m_s2_q16, 1, S_Q16(10)) &&
          in_range(c->rest_rate_rad_s_q25, 1, IMUQ_RATE_Q25_ONE) &&
          in_range(c->bias_sigma_init_rad_s_q25, 0, IMUQ_RATE_Q25_ONE) &&
          in_range(c->bias_sigma_motion_rad_s_q25, 0, IMUQ_RATE_Q25_ONE) &&
          in_range(c->bias_sigma_rest_rad_s_q25, 34, IMUQ_RATE_Q25_ONE) &&
          in_range(c->bias_forget_s_q16, S_Q16(1), S_Q16(32767)) &&
          in_range(c->tau_bias_s_q16, 655, S_Q16(1000)) &&
          in_range(c->bias_max_rad_s_q25, 0, IMUQ_RATE_Q25_ONE) &&
          in_range(c->bias_acc_m_s2_q16, 0, S_Q16(1000)) &&
          in_range(c->jerk_m_s3_q8, 256, 2048000000) &&
          in_range(c->jerk_hold_s_q16, 0, S_Q16(10)) &&
          in_range(c->tau_mag_ref_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_norm_rel_q30, 1073742, ONE_Q30) &&
          in_range(c->mag_dip_rad_q29, 536871, 805306368) &&
          in_range(c->mag_new_field_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_new_field_rad_q16, 655, S_Q16(10000)) &&
          in_range(c->mag_reject_max_s_q16, 6554, S_Q16(10000)) &&
          in_range(c->mag_latency_s_q16, -6554, 6554) &&
          in_range(c->gyro_range_rad_s_q25, 0, INT32_MAX) &&
          in_range(c->clip_recover_s_q16, 0, S_Q16(100)) &&
          in_range(c->init_s_q16, 0, S_Q16(10)) && c->dt_max_s_uq32 > 0u &&
          (c->earth == IMUQ_EARTH_ENU || c->earth == IMUQ_EARTH_NED ||
           c->earth == IMUQ_EARTH_NWU))) {
        return false;
    }
    /* low-pass step x = dt_max sqrt(2) / (2 tau_acc) <= 0.25 (the gain formulas' range):
     * dt sqrt(2) (Q62, >> 16: Q46) <= tau / 2 (Q16 << 29: Q46) */
    return (fx_umul64_inl(c->dt_max_s_uq32, (uint32_t)SQRT2_Q30) >> 16) <=
           ((uint64_t)(uint32_t)c->tau_acc_s_q16 << 29);
}

static uint32_t inv_q16(int32_t tau_q16)
{
    const int32_t half = tau_q16 / 2; /* tau_q16 > 0 (config_valid) */
    const uint64_t q = (((uint64_t)1u << 32) + (uint64_t)half) / (uint64_t)tau_q16;
    return q > UINT32_MAX ? UINT32_MAX : (uint32_t)q;
}

/* a variance in Q50 (rad/s)^2 to the covariance scale 2^-pf */
static uint64_t var_to_pf(uint64_t v_q50, unsigned pf)
{
    return fx_mul_pow2_sat(v_q50, 1u, (int)pf - 50);
}

/* Empties the bias-update block sums (start, reset, set_quat, after each block). */
static void bias_block_clear(imuq_robust_q30_t *s)
{
    s->bk_t = 0u;
    s->bk_w = 0u;
    s->bk_hw = 0u;
    s->bk_he = 0;
    for (int i = 0; i < 4; ++i) {
        s->bk_q[i] = 0;
    }
    s->bk_qt = 0u;
    s->bk_e[0] = 0;
    s->bk_e[1] = 0;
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
        s->theta_prev[i] = 0;
    }
    for (int i = 0; i < 6; ++i) {
        s->rl_y[i] = 0;
        s->rl_p[i] = 0;
    }
    s->bias_p[0] = s->par->bias_p0;
    s->bias_p[1] = 0;
    s->bias_p[2] = 0;
    s->bias_p[3] = s->par->bias_p0;
    s->bias_p[4] = 0;
    s->bias_p[5] = s->par->bias_p0;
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
    s->rest_t = 0u;
    s->gate_t = 0u;
    s->reject_t = 0u;
    s->cand_t = 0;
    s->ref_e = 0;
    s->clip_t = 0u;
    s->t = 0u;
    s->acc_n = 0u;
    s->mag_n = 0u;
    s->rl_ok = 0u;
    s->flags = 0u;
    s->rejected = 0u;
    bias_block_clear(s);
}

static void init_params(imuq_robust_params_q30_t *p, const imuq_robust_config_q30_t *cfg)
{
    /* sqrt(2)/2 / tau: Q30 / Q16 -> Q14, scaled to Q24 (every field is positive here) */
    const int32_t tau_half = cfg->tau_acc_s_q16 / 2;
    const uint64_t half_wc =
        (((uint64_t)SQRT_HALF_Q30 << 10) + (uint64_t)tau_half) / (uint64_t)cfg->tau_acc_s_q16;
    p->half_wc_q24 = (uint32_t)half_wc;
    p->inv_tau_q16[0] = inv_q16(cfg->rest_tau_s_q16);
    p->inv_tau_q16[1] = inv_q16(cfg->tau_bias_s_q16);
    p->inv_tau_q16[2] = inv_q16(cfg->tau_mag_ref_s_q16);
    p->inv_tau_q16[3] = inv_q16(cfg->tau_heading_s_q16);
    p->rest_min = (uint32_t)cfg->rest_min_s_q16 << 4;
    p->tau_bias = (uint32_t)cfg->tau_bias_s_q16 << 4;
    p->rest_hold = p->rest_min + p->tau_bias;
    p->rest_gyr_sq = (uint32_t)fx_rshr_sat32((int64_t)cfg->rest_gyr_rad_s_q25 * cfg->rest_gyr_rad_s_q25, 20);
    p->rest_rate_sq = (uint32_t)fx_rshr_sat32((int64_t)cfg->rest_rate_rad_s_q25 * cfg->rest_rate_rad_s_q25, 20);
    p->rest_acc_sq = (uint32_t)fx_rshr_sat32((int64_t)cfg->rest_acc_m_s2_q16 * cfg->rest_acc_m_s2_q16, 12);
    /* bias Kalman filter (robust_f32.c): variances in Q50 (rad/s)^2, stored at the scale 2^-pf
     * chosen so that the largest variance, max(P0, P_rest), is at most 2^28 LSB */
    const uint64_t si2 = fx_umul64_inl((uint32_t)cfg->bias_sigma_init_rad_s_q25, (uint32_t)cfg->bias_sigma_init_rad_s_q25);
    const uint64_t sm2 = fx_umul64_inl((uint32_t)cfg->bias_sigma_motion_rad_s_q25, (uint32_t)cfg->bias_sigma_motion_rad_s_q25);
    const uint64_t sr2 = fx_umul64_inl((uint32_t)cfg->bias_sigma_rest_rad_s_q25, (uint32_t)cfg->bias_sigma_rest_rad_s_q25);
    const uint64_t vmax = si2 > sr2 ? si2 : sr2;
    unsigned pf = 28u;
    while (pf < 77u && vmax <= ((uint64_t)1u << (77u - pf))) {
        ++pf; /* vmax 2^(pf - 50) <= 2^28 still holds one step further */
    }
    p->pf = (uint8_t)pf;
    p->bias_p0 = (int32_t)var_to_pf(si2, pf);
    p->bias_p_rest = (int32_t)var_to_pf(sr2, pf);
    /* q = s^2 / forget per second; q dt = bias_q_m dt 2^-bias_q_sh */
    {
        const uint64_t s2 = sm2 > 0u ? sm2 : sr2;
        int ex = (int)pf - 50 + 16; /* s2 (Q50) / forget (Q16) in 2^-pf per s */
        uint64_t num = s2;
        while (num < ((uint64_t)1u << 61)) {
            num <<= 1;
            --ex;
        }
        uint64_t qt = num / (uint64_t)(uint32_t)cfg->bias_forget_s_q16;
        while (qt > (uint64_t)UINT32_MAX) {
            qt >>= 1;
            ++ex;
        }
        const int sh = 32 - ex;
        if (sh < 0) {
            p->bias_q_m = UINT32_MAX;
            p->bias_q_sh = 0u;
        } else if (sh > 63) {
            p->bias_q_m = 0u;
            p->bias_q_sh = 0u;
        } else {
            p->bias_q_m = (uint32_t)qt;
            p->bias_q_sh = (uint8_t)sh;
        }
    }
    /* r = s_m^4 / q = s_m^2 forget ((rad/s)^2 s); heading: times tau_heading / tau_acc */
    p->bias_r_motion = sm2 > 0u ? fx_mul_pow2_sat(var_to_pf(sm2, pf), (uint32_t)cfg->bias_forget_s_q16, -16) : 0u;
    {
        const uint64_t ratio = ((uint64_t)(uint32_t)cfg->tau_heading_s_q16 << 16) / (uint64_t)(uint32_t)cfg->tau_acc_s_q16;
        p->bias_r_head = fx_mul_pow2_sat(p->bias_r_motion, (uint32_t)ratio, -16);
    }
    p->bias_max = fx_shl_sat32(cfg->bias_max_rad_s_q25, 5);
    if (cfg->bias_acc_m_s2_q16 > 0) {
        const uint64_t b2 = fx_umul64_inl((uint32_t)cfg->bias_acc_m_s2_q16, (uint32_t)cfg->bias_acc_m_s2_q16); /* Q32 */
        const uint64_t inv = ((uint64_t)1u << 48) / b2;
        p->inv_bias_acc_sq = inv > UINT32_MAX ? UINT32_MAX : (uint32_t)inv;
    } else {
        p->inv_bias_acc_sq = 0u;
    }
    p->jerk_q8 = (uint32_t)cfg->jerk_m_s3_q8;
    p->jerk_hold = (uint32_t)cfg->jerk_hold_s_q16 << 4;
    p->norm_rel = cfg->mag_norm_rel_q30;
    const int32_t dip_half = cfg->mag_dip_rad_q29 / 2;
    const uint64_t inv_dip =
        (((uint64_t)1u << 45) + (uint64_t)dip_half) / (uint64_t)cfg->mag_dip_rad_q29;
    p->inv_dip_q16 = (int32_t)inv_dip;
    p->inv_nf_s_q16 = inv_q16(cfg->mag_new_field_s_q16);
    p->inv_nf_rad_q16 = inv_q16(cfg->mag_new_field_rad_q16);
    p->reject_max = (uint32_t)cfg->mag_reject_max_s_q16;
    p->latency_q16 = cfg->mag_latency_s_q16;
    /* 0.98 gyro_range, rounded */
    p->clip_q25 = (int32_t)((fx_umul64_inl((uint32_t)cfg->gyro_range_rad_s_q25, 1052266988u) + 0x20000000u) >> 30);
    p->clip_recover = (uint32_t)cfg->clip_recover_s_q16 << 4;
    p->init = (uint32_t)cfg->init_s_q16 << 4;
    p->settle = p->init + ((uint32_t)cfg->tau_acc_s_q16 << 5); /* init + 2 tau_acc, 2^-20 s */
    p->dt_max = cfg->dt_max_s_uq32;
    p->earth = (uint8_t)cfg->earth;
}

imuq_status_t imuq_robust_params_init_q30(imuq_robust_params_q30_t *par,
                                          const imuq_robust_config_q30_t *cfg)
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
    init_params(par, cfg);
    par->ready = 1u;
    return IMUQ_OK;
}

imuq_status_t imuq_robust_init_q30(imuq_robust_q30_t *self, const imuq_robust_params_q30_t *par)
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

/* ---- bias: a Kalman filter on the three components (robust_f32.c) -------------------------- */
static void bias_predict(imuq_robust_q30_t *s, imuq_dt_q32_t dt)
{
    const imuq_robust_params_q30_t *c = s->par;
    const uint64_t qd = fx_umul64_inl(c->bias_q_m, dt) >> c->bias_q_sh;
    const int64_t q = qd > (uint64_t)INT32_MAX ? INT32_MAX : (int64_t)qd;
    static const int diag[3] = {0, 3, 5};
    for (int i = 0; i < 3; ++i) {
        const int64_t v = (int64_t)s->bias_p[diag[i]] + q;
        s->bias_p[diag[i]] = v < c->bias_p0 ? (int32_t)v : c->bias_p0;
    }
}

static void bias_clip(imuq_robust_q30_t *s)
{
    if (s->par->bias_max <= 0) {
        return; /* 0: no clip */
    }
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = fx_clamp_abs(s->bias[i], s->par->bias_max);
    }
}

/* One scalar measurement in "integrated" form: with the noise variance r / dtw of the float
 * filter (dtw = dt, or dt w for the heading), the gain k = P h / (h P h + r / dtw) is
 * (P h dtw) / (h P h dtw + r), and k e = P h (e dtw) / (h P h dtw + r). h Q1.30, e_dtw Q1.30 rad
 * (the clipped innovation times dtw), dtw UQ0.32 s, r at the covariance scale. */
static void bias_update1(imuq_robust_q30_t *s, const int32_t h[3], int32_t e_dtw, uint32_t dtw,
                         uint64_t r)
{
    const int32_t *p = s->bias_p;
    /* P h and h P h with h rounded to Q1.15 (relative 3e-5, for a gain): 16 x 16 products.
     * |P| <= 2^28 (the scale pf), so |P h| < 2^30 as mul15 requires. */
    const int32_t h15[3] = {fx_rshr_sat32(h[0], 15), fx_rshr_sat32(h[1], 15), fx_rshr_sat32(h[2], 15)};
    const int32_t ph[3] = {fx_mul15(h15[0], p[0]) + fx_mul15(h15[1], p[1]) + fx_mul15(h15[2], p[2]),
                           fx_mul15(h15[0], p[1]) + fx_mul15(h15[1], p[3]) + fx_mul15(h15[2], p[4]),
                           fx_mul15(h15[0], p[2]) + fx_mul15(h15[1], p[4]) + fx_mul15(h15[2], p[5])};
    const int64_t hph = (int64_t)fx_mul15(h15[0], ph[0]) + fx_mul15(h15[1], ph[1]) + fx_mul15(h15[2], ph[2]);
    const uint64_t hphd = hph > 0 ? fx_umul64_inl((uint32_t)fx_sat32(hph), dtw) >> 32 : 0u;
    const uint64_t sv = hphd + r;
    if (sv == 0u) {
        return;
    }
    int e;
    const uint32_t m = fx_recip(sv, &e);
    for (int i = 0; i < 3; ++i) {
        /* gain per unit of e dtw, Q8.24 1/s: ph m 2^-e */
        const int32_t kb = fx_shift_sat32(fx_mul64_su_inl(ph[i], m), e - 24);
        s->bias[i] = fx_sat32((int64_t)s->bias[i] + fx_mulq(kb, e_dtw, 24));
        /* the Kalman gain kb dtw, Q3.28; P -= k (P h)^T (the upper triangle) */
        const int32_t k = fx_rshr_sat32(fx_mul64_su_inl(kb, dtw), 28);
        const int lo = i == 0 ? 0 : (i == 1 ? 3 : 5);
        for (int j = i; j < 3; ++j) {
            s->bias_p[lo + j - i] = fx_sat32((int64_t)s->bias_p[lo + j - i] - fx_mulq(k, ph[j], 28));
        }
    }
    s->bias_p[0] = s->bias_p[0] > 0 ? s->bias_p[0] : 0;
    s->bias_p[3] = s->bias_p[3] > 0 ? s->bias_p[3] : 0;
    s->bias_p[5] = s->bias_p[5] > 0 ? s->bias_p[5] : 0;
}

/* ---- steps --------------------------------------------------------------------------------- */
/* (d / 2^sh)^2 in 32 bits for |d| < lim (lim <= 2^(sh + 15)); at or above lim sets *huge (the
 * caller's threshold is below lim^2). The rest thresholds need ~1e-3 relative precision only. */
static uint32_t sq_small(int64_t d, unsigned sh, int64_t lim, bool *huge)
{
    if (fx_iabs64(d) >= lim) {
        *huge = true;
        return 0u;
    }
    const int32_t r = (int32_t)fx_rshr64_lim(d, sh);
    const int32_t r2 = r * r; /* |r| < 2^15 */
    return (uint32_t)r2;
}

/* x + k (target - x), k in Q1.30; the difference saturates at the int32 range */
static int32_t follow(int32_t x, int32_t k, int32_t target)
{
    return fx_sat32((int64_t)x + fx_mulq(k, fx_sat32((int64_t)target - x), 30));
}

static uint32_t add_sat_u32(uint32_t a, uint32_t b)
{
    return a > UINT32_MAX - b ? UINT32_MAX : a + b;
}

static uint32_t sub_sat_u32(uint32_t a, uint32_t b)
{
    return a > b ? a - b : 0u;
}

/* Rest detection and the rest bias update; *dev_a2 = |acc - its rest low-pass|^2, Q12.20
 * (saturates at 2^31). Returns the flags it sets. */
static uint32_t rest_step(imuq_robust_q30_t *s, const gains_t *k, imuq_dt_q32_t dt,
                          const int32_t g30[3], const int32_t a20[3], bool acc_ok,
                          uint32_t *dev_a2)
{
    const imuq_robust_params_q30_t *c = s->par;
    /* gyro differences in Q1.15 (|d| < 1 rad/s, the largest threshold), squares Q2.30; acc
     * differences Q20, squares Q40 -> Q20 */
    uint32_t dg2 = 0u;
    uint64_t da2 = 0u;
    uint32_t dr2 = 0u;
    bool huge = false;
    for (int i = 0; i < 3; ++i) {
        const int32_t gl = follow(s->gyr_lp[i], k->k1[0], g30[i]);
        s->gyr_lp[i] = gl;
        dg2 += sq_small((int64_t)g30[i] - gl, 15, P2_30_I64, &huge);
        dr2 += sq_small((int64_t)gl - s->bias[i], 15, P2_30_I64, &huge);
        if (acc_ok) {
            const int32_t da = fx_sat32((int64_t)a20[i] - s->acc_lp[i]);
            s->acc_lp[i] = follow(s->acc_lp[i], k->k1[0], a20[i]);
            da2 += fx_umul64_inl(fx_uabs32(da), fx_uabs32(da)) >> 20;
        }
    }
    *dev_a2 = da2 > (uint64_t)INT32_MAX ? (uint32_t)INT32_MAX : (uint32_t)da2;
    if (acc_ok && !huge && dg2 < c->rest_gyr_sq && da2 < (uint64_t)c->rest_acc_sq &&
        dr2 < c->rest_rate_sq) {
        if (s->rest_t < c->rest_hold) {
            s->rest_t = add_sat_u32(s->rest_t, k->dt_t);
        }
    } else {
        s->rest_t = 0u;
    }
    if (s->rest_t < c->rest_min) {
        return 0u;
    }
    /* growing memory over the rest so far, then tau_bias; the covariance moves to P_rest */
    const uint32_t t_learn = add_sat_u32(s->rest_t - c->rest_min, k->dt_t);
    int32_t kb = k->k1[1];
    if (t_learn < c->tau_bias && t_learn > 0u) {
        const uint64_t q = ((uint64_t)dt << 18) / t_learn; /* UQ32 / Q20 -> Q30 */
        kb = q > (uint64_t)ONE_Q30 ? ONE_Q30 : (int32_t)q;
    }
    for (int i = 0; i < 3; ++i) {
        s->bias[i] = follow(s->bias[i], kb, s->gyr_lp[i]);
    }
    for (int i = 0; i < 6; ++i) {
        const int32_t target = (i == 0 || i == 3 || i == 5) ? c->bias_p_rest : 0;
        s->bias_p[i] = follow(s->bias_p[i], kb, target);
    }
    bias_clip(s);
    return IMUQ_ROBUST_FLAG_AT_REST | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* q_g <- q_g (x) exp((0, theta / 2)); w in Q6.25, theta = w dt + (1/12) theta_prev x (w dt)
 * (two-interval coning correction, as robust_f32.c). Series to p^6 for a half-angle <= 0.5
 * rad (truncation < 1e-7); larger steps are halved first and the increment squared back. */
static void strapdown(imuq_robust_q30_t *s, const int32_t w25[3], imuq_dt_q32_t dt)
{
    int64_t h64[3];
    int32_t h[3];
    int64_t a64[3];
    int32_t a30[3];
    unsigned halvings = 0u;
    for (int i = 0; i < 3; ++i) {
        a64[i] = fx_rshr64_lim(fx_mul64_su_inl(w25[i], dt), 27); /* Q57 -> Q30 of w dt */
        a30[i] = fx_sat32(a64[i]);
    }
    {
        const int32_t *pa = s->theta_prev; /* Q25 */
        const int32_t cx = fx_sat32((int64_t)fx_mulq(pa[1], a30[2], 25) - fx_mulq(pa[2], a30[1], 25));
        const int32_t cy = fx_sat32((int64_t)fx_mulq(pa[2], a30[0], 25) - fx_mulq(pa[0], a30[2], 25));
        const int32_t cz = fx_sat32((int64_t)fx_mulq(pa[0], a30[1], 25) - fx_mulq(pa[1], a30[0], 25));
        const int32_t cone[3] = {cx, cy, cz};
        for (int i = 0; i < 3; ++i) {
            /* 1/12 = round(2^31 / 12) 2^-31 */
            h64[i] = fx_rshr64_lim(a64[i] + fx_mulq(cone[i], 178956971, 31), 1);
            s->theta_prev[i] = fx_rshr_sat32(a64[i], 5);
        }
    }
    /* up to 32 rad per step: halve until every component is below 0.5 rad */
    while ((fx_iabs64(h64[0]) | fx_iabs64(h64[1]) | fx_iabs64(h64[2])) >= P2_29_I64 &&
           halvings < 16u) {
        for (int i = 0; i < 3; ++i) {
            h64[i] = fx_rshr64_lim(h64[i], 1);
        }
        ++halvings;
    }
    for (int i = 0; i < 3; ++i) {
        h[i] = (int32_t)h64[i];
    }
    int32_t p2;
    for (;;) {
        p2 = fx_sat32((int64_t)fx_mulq(h[0], h[0], 30) + fx_mulq(h[1], h[1], 30) + fx_mulq(h[2], h[2], 30));
        if (p2 <= (ONE_Q30 / 4) || halvings >= 16u) {
            break;
        }
        for (int i = 0; i < 3; ++i) {
            h[i] = (int32_t)fx_rshr64_lim(h[i], 1);
        }
        ++halvings;
    }
    const int32_t p4 = fx_mulq(p2, p2, 30);
    const int32_t p6 = fx_mulq(p4, p2, 30);
    /* divisions by constants as multiplications by round(2^31 / n) */
    const int64_t cs = (int64_t)ONE_Q30 - fx_asr32(p2, 1) + fx_mulq(p4, 89478485, 31) -
                       fx_mulq(p6, 2982616, 31);
    const int32_t sc = fx_sat32((int64_t)ONE_Q30 - fx_mulq(p2, 357913941, 31) + fx_mulq(p4, 17895697, 31) -
                             fx_mulq(p6, 426088, 31));
    int32_t dq[4] = {fx_sat32(cs), fx_mulq(sc, h[0], 30), fx_mulq(sc, h[1], 30),
                     fx_mulq(sc, h[2], 30)};
    for (unsigned i = 0u; i < halvings; ++i) {
        fx_q30_mul(dq, dq, dq);
    }
    fx_q30_mul(s->qg, dq, s->qg);
    fx_q30_normalize(s->qg);
}

/* vz^2 > 16 (vx^2 + vy^2) on Q15 parts: |xs|, |ys| < h15 <= 32767 first, so the squares and
 * their sum fit in 32 bits (a wild low-pass state could otherwise overflow them: a fuzzing
 * finding) */
static bool small_tilt(int32_t xs, int32_t ys, int32_t h15)
{
    const int32_t axs = xs < 0 ? -xs : xs;
    const int32_t ays = ys < 0 ? -ys : ys;
    return h15 <= 32767 && axs < h15 && ays < h15 &&
           (uint32_t)(axs * axs) + (uint32_t)(ays * ays) < (uint32_t)(h15 * h15) / 16u;
}

/* Tilt: rotate q_a so that R(q_a) y points up; *cx, *cy (Q1.30 rad, saturated) are the
 * correction about earth x and y, 2 corr.x and 2 corr.y as in robust_f32.c. */
static void tilt_step(imuq_robust_q30_t *s, int32_t *cx, int32_t *cy)
{
    /* y in Q8.23 (|y| < 2^30: the low-pass input is clamped to 221 m/s^2 per axis) */
    const int32_t y23[3] = {fx_clamp_abs(fx_rshr_sat32(s->lp_y[0], 17), 0x3FFFFFFF),
                            fx_clamp_abs(fx_rshr_sat32(s->lp_y[1], 17), 0x3FFFFFFF),
                            fx_clamp_abs(fx_rshr_sat32(s->lp_y[2], 17), 0x3FFFFFFF)};
    int32_t v[3];
    fx_q30_rotate_fine(s->qa, y23, v);
    int32_t corr[4] = {ONE_Q30, 0, 0, 0};
    bool have = false;
    *cx = 0;
    *cy = 0;
    /* Every step the correction is tiny (v within ~14 deg of up: vz^2 > 16 (vx^2 + vy^2)).
     * Then the shortest arc (|v| + vz, vy, -vx, 0) is (1, vy / 2vz, -vx / 2vz, 0) to second
     * order in the angle (|v| = vz (1 + O(theta^2))), and 1/vz to 2^-14 is plenty: one 32-bit
     * division instead of a square root. Larger corrections take the exact path. */
    if (v[2] > P2_14) {
        const int32_t h15 = fx_asr32(v[2], 15);
        const int32_t xs = fx_asr32(v[0], 15);
        const int32_t ys = fx_asr32(v[1], 15);
        if (small_tilt(xs, ys, h15)) {
            const int32_t vz11 = fx_asr32(v[2], 11) > 0 ? fx_asr32(v[2], 11) : 1;
            const uint32_t ru = 0x40000000u / (uint32_t)vz11; /* 2^30 / vz11 */
            const int32_t r = (int32_t)ru; /* 2^41 / vz */
            /* vy / (2 vz) in Q30: vy r 2^-12 */
            corr[1] = fx_mulq(v[1], r, 12);
            corr[2] = -fx_mulq(v[0], r, 12);
            have = true;
        }
    }
    if (!have) {
        uint64_t n2 = 0u;
        for (int i = 0; i < 3; ++i) {
            n2 += fx_umul64_inl(fx_uabs32(v[i]), fx_uabs32(v[i]));
        }
        if (n2 > (ACC_MIN_SQ_Q40 << 6) && fx_unitize_q30(v, 3)) { /* Q46 */
            if (v[2] > VZ_FLIP_Q30) {
                /* (1 + vz, vy, -vx, 0) / 2, normalised */
                corr[0] = (int32_t)(((int64_t)ONE_Q30 + v[2]) / 2);
                corr[1] = v[1] / 2;
                corr[2] = -(v[0] / 2);
                fx_q30_normalize(corr);
            } else {
                corr[0] = 0;
                corr[1] = ONE_Q30;
            }
            have = true;
        }
    }
    if (have) {
        *cx = fx_sat32(2 * (int64_t)corr[1]);
        *cy = fx_sat32(2 * (int64_t)corr[2]);
        if (corr[0] > (ONE_Q30 / 2) && corr[1] < P2_26 && corr[1] > -P2_26 && corr[2] < P2_26 &&
            corr[2] > -P2_26) {
            fx_q30_correct(corr, s->qa, s->qa); /* every step: a small correction */
        } else {
            fx_q30_mul(corr, s->qa, s->qa); /* start-up or upside down */
        }
        fx_q30_normalize(s->qa);
    }
}

/* round(a dt) for a Q-any int32 and dt UQ0.32 */
static int32_t mul_dt(int32_t a, uint32_t dt)
{
    return fx_rshr_sat32(fx_mul64_su_inl(a, dt), 32);
}

/* One step of a rotation-matrix low-pass channel (current input twice): y Q1.30, p Q34. */
static void lp_step_x(const lp_gains_t *g, int32_t *y, int32_t *p, int32_t x)
{
    const int32_t diff = fx_sat32((int64_t)x - *y);
    /* 2 k_e diff in Q34: ke_m diff 2^-(ke_sh - 5), as a product rounded at 2^-31 and a shift
     * (mulq stays on the M0's 16 x 16 path; the double rounding costs at most 1 LSB) */
    const unsigned n = g->ke_sh - 5u;
    const int32_t ked = n <= 31u ? fx_mulq(g->ke_m, diff, n) : fx_rshr_sat32(fx_mulq(g->ke_m, diff, 31), n - 31u);
    const int64_t dp = (int64_t)ked - fx_mulq(g->kp, *p, 30);
    *y = fx_sat32((int64_t)*y + fx_rshr64_lim(2 * (int64_t)*p + dp, 4));
    *p = fx_sat32((int64_t)*p + dp);
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): the fixed-point twin of robust_f32.c acc_step, step for step
static uint32_t acc_step(imuq_robust_q30_t *s, const gains_t *k, imuq_dt_q32_t dt,
                         const int32_t a20[3], uint32_t dev_a2, bool at_rest)
{
    const imuq_robust_params_q30_t *c = s->par;
    uint32_t fl = 0u;
    int32_t ai[3];
    lp_gains_t g = {0, 40u, 0};
    bool lp_ran = false;
    fx_q30_rotate15(s->qg, a20, ai);
    /* tap: jerk |d a_I / dt| against jerk_m_s3, in the quasi-inertial frame (lp_u holds the
     * previous sample there) */
    {
        uint64_t d2 = 0u;
        for (int i = 0; i < 3; ++i) {
            const int32_t d = ai[i] - s->lp_u[i]; /* |ai|, |lp_u| < 2^29 */
            d2 += fx_umul64_inl(fx_uabs32(d), fx_uabs32(d));
        }
        uint64_t jdt = fx_umul64_inl(c->jerk_q8, dt) >> 20; /* Q20 m/s^2 */
        if (jdt > ((uint64_t)1u << 30)) {
            jdt = (uint64_t)1u << 30;
        }
        if (s->acc_n > 0u && d2 > fx_umul64_inl((uint32_t)jdt, (uint32_t)jdt)) {
            s->gate_t = c->jerk_hold;
        }
    }
    if (s->gate_t > 0u) {
        s->gate_t = sub_sat_u32(s->gate_t, k->dt_t);
        fl |= IMUQ_ROBUST_FLAG_ACC_GATED;
        for (int i = 0; i < 3; ++i) {
            s->lp_u[i] = ai[i];
        }
    } else if (s->t < c->init || s->acc_n == 0u) {
        if (s->acc_n < UINT16_MAX) {
            s->acc_n++;
        }
        for (int i = 0; i < 3; ++i) {
            const int64_t x40 = (int64_t)ai[i] * P2_20_I64;
            s->lp_y[i] += (x40 - s->lp_y[i]) / (int64_t)s->acc_n;
            s->lp_p[i] = 0;
            s->lp_u[i] = ai[i];
        }
    } else {
        /* after clipping, while the accelerometer is quiet, the tilt follows it 10x faster */
        const bool fast = s->clip_t > 0u && (uint64_t)dev_a2 < 16u * (uint64_t)c->rest_acc_sq;
        if (fast) {
            lp_gains(c->half_wc_q24 * 10u, dt, &g);
        } else {
            lp_gains(c->half_wc_q24, dt, &g);
        }
        /* the increment form of robust_f32.c, in Q40 with exact int64 accumulation */
        const unsigned ke_shift = g.ke_sh + 22u - 40u;
        for (int i = 0; i < 3; ++i) {
            const int64_t y = s->lp_y[i];
            const int64_t e0 = (int64_t)s->lp_u[i] * P2_20_I64 - y;
            const int64_t e1 = (int64_t)ai[i] * P2_20_I64 - y;
            const int32_t sum22 = fx_rshr_sat32(e0 + e1, 18);
            const int32_t p36 = fx_rshr_sat32(s->lp_p[i], 4);
            const int64_t dp = (int64_t)fx_mulq(g.ke_m, sum22, ke_shift) - fx_mulq(g.kp, p36, 26);
            s->lp_y[i] = y + 2 * s->lp_p[i] + dp;
            s->lp_p[i] += dp;
            s->lp_u[i] = ai[i];
        }
        lp_ran = !fast;
        if (fast) {
            fl |= IMUQ_ROBUST_FLAG_CLIP_RECOVERY;
        }
    }
    int32_t cx;
    int32_t cy;
    tilt_step(s, &cx, &cy);
    /* bias in motion: the rotation's mean over the block, whose rows 0, 1 go through the tilt
     * low-pass at the block rate (bias_block) */
    if (!lp_ran) {
        s->rl_ok = 0u;
        for (int i = 0; i < 4; ++i) {
            s->bk_q[i] = 0;
        }
        s->bk_qt = 0u;
        s->bk_e[0] = 0;
        s->bk_e[1] = 0;
        s->bk_w = 0u;
        return fl;
    }
    int32_t q6[4];
    fx_q30_mul_coarse(s->qa, s->qg, q6);
    for (int i = 0; i < 4; ++i) {
        s->bk_q[i] = fx_sat32((int64_t)s->bk_q[i] + fx_asr64(fx_mul64_su_inl(q6[i], dt), 32));
    }
    s->bk_qt = add_sat_u32(s->bk_qt, dt);
    if (s->rl_ok == 0u) {
        return fl; /* the rows start at this block's end */
    }
    if (at_rest || c->bias_r_motion == 0u || s->clip_t > 0u || s->t < c->settle) {
        return fl;
    }
    /* the sample's weight dt / f, f = 1 + |acc - rest low-pass|^2 / bias_acc^2 (Q16), and
     * the innovation -c (LP[R b^] = LP[R] b^, as the float filter) times 1 / f, clipped to
     * bias_max times the weight: into the block sums (bias_block) */
    const uint64_t f = 65536u + ((fx_umul64_inl(dev_a2, c->inv_bias_acc_sq)) >> 20);
    const uint32_t inv_f = UINT32_MAX / (f > (uint64_t)INT32_MAX ? (uint32_t)INT32_MAX : (uint32_t)f);
    const uint32_t dtw = (uint32_t)(fx_umul64_inl(dt, inv_f) >> 16);
    const int32_t bmdt = mul_dt(c->bias_max, dtw);
    const int32_t c01[2] = {cx, cy};
    for (int j = 0; j < 2; ++j) {
        int32_t e = fx_mulq(fx_sat32(-(int64_t)c01[j]), (int32_t)inv_f, 16);
        if (c->bias_max > 0) {
            e = fx_clamp_abs(e, bmdt);
        }
        s->bk_e[j] = fx_sat32((int64_t)s->bk_e[j] + e);
    }
    s->bk_w = add_sat_u32(s->bk_w, dtw);
    return fl | IMUQ_ROBUST_FLAG_BIAS_LEARNING;
}

/* (num / (rel ref)) in Q15, saturated to +-2^21 (64); ref > 0 expected (else saturated) */
static int32_t rel_dev_q15(int32_t num, int32_t ref, int32_t rel)
{
    const int32_t den = fx_mulq(rel, ref, 30);
    const int32_t big = 2097152;
    if (den <= 0) {
        return num >= 0 ? big : -big;
    }
    if (fx_iabs64(num) < den) {
        /* |num| < den: one 32-bit division to Q15 (both scaled so that den < 2^16) */
        int32_t nn = num;
        int32_t dd16 = den;
        while (dd16 >= P2_16) {
            dd16 = fx_asr32(dd16, 1);
            nn = fx_asr32(nn, 1);
        }
        return nn * 32768 / dd16;
    }
    const int64_t q = ((int64_t)num * 32768) / den;
    return q > big ? big : (q < -big ? -big : (int32_t)q);
}

/* (x / 2^15)^2 in Q30 (int64) */
static int64_t sq_q15(int32_t x)
{
    return fx_mul64_inl(x, x);
}

/* New-field evidence of one sample, Q1.30: dt (|w| / new_field_rad + 1 / new_field_s), |w|
 * from w to Q15 (saturated) */
static int32_t evidence(const imuq_robust_params_q30_t *c, const int32_t w25[3], imuq_dt_q32_t dt)
{
    const int32_t w15[3] = {fx_rshr_sat32(w25[0], 10), fx_rshr_sat32(w25[1], 10), fx_rshr_sat32(w25[2], 10)};
    const uint64_t n2 = fx_umul64_inl(fx_uabs32(w15[0]), fx_uabs32(w15[0])) +
                        fx_umul64_inl(fx_uabs32(w15[1]), fx_uabs32(w15[1])) +
                        fx_umul64_inl(fx_uabs32(w15[2]), fx_uabs32(w15[2]));
    const uint64_t rate = ((fx_umul64_inl(imuq_isqrt_u64(n2), c->inv_nf_rad_q16) + 16384u) >> 15) + c->inv_nf_s_q16;
    const uint64_t e64 = (rate > UINT32_MAX ? (uint64_t)UINT32_MAX * dt : fx_umul64_inl((uint32_t)rate, dt)) >> 18;
    return e64 > (uint64_t)INT32_MAX ? INT32_MAX : (int32_t)e64;
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): the fixed-point twin of robust_f32.c mag_step, step for step (the Q-format saturations add branches)
static uint32_t mag_step(imuq_robust_q30_t *s, const gains_t *k, imuq_dt_q32_t dt,
                         imuq_vec3_q16_t mag, const int32_t w25[3], bool bias_ok)
{
    const imuq_robust_params_q30_t *c = s->par;
    int32_t m[3] = {mag.x, mag.y, mag.z};
    if (c->latency_q16 != 0) {
        const int32_t cr[3] = {fx_rshr_sat32(fx_mul64_inl(mag.y, w25[2]) - fx_mul64_inl(mag.z, w25[1]), 25),
                               fx_rshr_sat32(fx_mul64_inl(mag.z, w25[0]) - fx_mul64_inl(mag.x, w25[2]), 25),
                               fx_rshr_sat32(fx_mul64_inl(mag.x, w25[1]) - fx_mul64_inl(mag.y, w25[0]), 25)};
        for (int i = 0; i < 3; ++i) {
            m[i] = fx_sat32((int64_t)m[i] + fx_rshr64_lim(fx_mul64_inl(c->latency_q16, cr[i]), 16));
        }
    }
    int32_t q6[4];
    int32_t me[3];
    fx_q30_mul_coarse(s->qa, s->qg, q6);
    fx_q30_rotate15(q6, m, me);
    int32_t hn;
    int32_t norm;
    const int32_t heading = fx_cordic_atan2_mag(me[0], me[1], &hn);
    const int32_t dip = fx_cordic_atan2_mag(me[2], hn, &norm);
    if (norm == 0 || fx_mul64_inl(hn, ONE_Q30) <= fx_mul64_inl(norm, MAG_SIN_MIN_Q30)) {
        return IMUQ_ROBUST_FLAG_IMU_ONLY;
    }
    const int32_t err = fx_wrap_q29((int64_t)heading - s->delta);
    uint32_t fl = 0u;
    if (s->mag_n < UINT16_MAX) {
        s->mag_n++;
    }
    const uint32_t knu = (s->mag_n < UINT16_MAX) ? 0x80000000u / ((uint32_t)s->mag_n + 1u) : 0u;
    const int32_t kn = (int32_t)knu; /* <= 2^30: n + 1 >= 2 */
    const int32_t k_ref = kn > k->k1[2] ? kn : k->k1[2];
    const int32_t kh = k->k1[3];
    const int32_t k_head = kn > kh ? kn : kh;
    if (s->mag_n == 1u) {
        s->ref_e = 0;
        s->mag_norm = follow(s->mag_norm, k_ref, norm);
        s->mag_dip = follow(s->mag_dip, k_ref, dip);
        s->cand_norm = s->mag_norm;
        s->cand_dip = s->mag_dip;
        s->delta = fx_wrap_q29((int64_t)s->delta + fx_mulq(k_head, err, 30));
        return 0u;
    }
    /* evidence per sample, Q1.30: dt (|w| / new_field_rad + 1 / new_field_s); |w| only when
     * it is used */
    int32_t ev = -1;
    const int32_t dn = rel_dev_q15(fx_sat32((int64_t)norm - s->mag_norm), s->mag_norm, c->norm_rel);
    const int64_t dd30 = fx_rshr64_lim(fx_mul64_inl(fx_sat32((int64_t)dip - s->mag_dip), c->inv_dip_q16), 15);
    const int32_t dd = (int32_t)(fx_iabs64(dd30) >= ((int64_t)1 << 36) ? (dd30 < 0 ? -2097152 : 2097152)
                                                                   : fx_rshr64_lim(dd30, 15)); /* Q15 */
    int32_t wt = 0;
    if (dn < 32768 && dn > -32768 && fx_iabs64(dd30) < ONE_Q30) {
        const int32_t dn30 = dn * 32768;
        const int32_t wn = ONE_Q30 - fx_mulq(dn30, dn30, 30);
        const int32_t wd = ONE_Q30 - fx_mulq((int32_t)dd30, (int32_t)dd30, 30);
        wt = fx_mulq(wn, wd, 30);
        const int32_t kr = fx_mulq(k_ref, wt, 30);
        s->mag_norm = follow(s->mag_norm, kr, norm);
        s->mag_dip = follow(s->mag_dip, kr, dip);
        s->cand_norm = norm;
        s->cand_dip = dip;
        s->reject_t = 0u;
        s->cand_t = 0;
        if (s->ref_e < ONE_Q30) {
            ev = evidence(c, w25, dt);
            s->ref_e = fx_sat32((int64_t)s->ref_e + fx_mulq(wt, ev, 30));
        } else {
            s->ref_e = ONE_Q30;
        }
    } else {
        fl |= IMUQ_ROBUST_FLAG_MAG_REJECTED;
        if (s->reject_t < c->reject_max) {
            s->reject_t = add_sat_u32(s->reject_t, k->dt_t16);
        }
        const int32_t cn = rel_dev_q15(fx_sat32((int64_t)norm - s->cand_norm), s->cand_norm, c->norm_rel);
        const int64_t cd30 = fx_rshr64_lim(fx_mul64_inl(fx_sat32((int64_t)dip - s->cand_dip), c->inv_dip_q16), 15);
        const int32_t cd = (int32_t)(fx_iabs64(cd30) >= ((int64_t)1 << 36) ? (cd30 < 0 ? -2097152 : 2097152)
                                                                       : fx_rshr64_lim(cd30, 15));
        const int64_t cs = sq_q15(cn) + sq_q15(cd); /* Q30 */
        /* against an established reference the candidate must point where the heading says
         * north is: |err| / mag_dip < 1 (err Q29, inv_dip Q16: the product is Q45) */
        const bool agrees = s->ref_e < ONE_Q30 ||
                            fx_iabs64(fx_mul64_inl(err, c->inv_dip_q16)) < ((int64_t)1 << 45);
        if (cs < ONE_Q30 && !agrees) {
            s->cand_norm = follow(s->cand_norm, k->k1[0], norm);
            s->cand_dip = follow(s->cand_dip, k->k1[0], dip);
        } else if (cs < ONE_Q30) {
            s->cand_norm = follow(s->cand_norm, k->k1[0], norm);
            s->cand_dip = follow(s->cand_dip, k->k1[0], dip);
            if (ev < 0) {
                ev = evidence(c, w25, dt);
            }
            s->cand_t = fx_sat32((int64_t)s->cand_t + fx_mulq((int32_t)(ONE_Q30 - cs), ev, 30));
            if (s->cand_t >= ONE_Q30 || s->cand_t > s->ref_e) {
                s->mag_norm = s->cand_norm;
                s->mag_dip = s->cand_dip;
                s->ref_e = s->cand_t < ONE_Q30 ? s->cand_t : ONE_Q30;
                s->reject_t = 0u;
                s->cand_t = 0;
                s->mag_n = 1u;
                fl |= IMUQ_ROBUST_FLAG_MAG_NEW_FIELD;
            }
        } else {
            s->cand_norm = norm;
            s->cand_dip = dip;
            s->cand_t = 0;
        }
        if (s->reject_t >= c->reject_max) {
            /* 0.5 / (1 + dn^2 + dd^2), Q30 */
            const uint64_t den = (uint64_t)ONE_Q30 + (uint64_t)(sq_q15(dn) + sq_q15(dd));
            wt = (int32_t)(((uint64_t)1u << 59) / den);
        }
    }
    const int32_t corr = fx_mulq(fx_mulq(k_head, wt, 30), err, 30); /* Q29 rad */
    s->delta = fx_wrap_q29((int64_t)s->delta + corr);
    if (bias_ok && c->bias_r_motion > 0u && wt > 0 && kn <= kh) {
        /* the heading correction rate corr / dt undoes a vertical drift; innovation -corr / dt
         * clipped to bias_max, in the integrated form times dt w */
        int32_t e29 = -corr;
        if (c->bias_max > 0) {
            e29 = fx_clamp_abs(e29, fx_asr32(mul_dt(c->bias_max, dt), 1));
        }
        const uint32_t dtw = (uint32_t)(fx_umul64_inl(dt, (uint32_t)wt) >> 30);
        const int32_t e_dtw = fx_mulq(fx_sat32(2 * (int64_t)e29), wt, 30);
        /* into the block sums; the vertical row is that of the block's mean rotation */
        s->bk_he = fx_sat32((int64_t)s->bk_he + e_dtw);
        s->bk_hw = add_sat_u32(s->bk_hw, dtw);
    }
    return fl;
}

/* The bias measurement updates once per block of BIAS_BLOCK_T (as the float filter's
 * bias_block): the tilt rows of the low-passed rotation at the block's end, and the weighted
 * mean of the heading updates' vertical rows (sum / weight: one reciprocal per block). */
static void bias_block(imuq_robust_q30_t *s, imuq_dt_q32_t dt)
{
    s->bk_t = add_sat_u32(s->bk_t, dt);
    if (s->bk_t < BIAS_BLOCK_T) {
        return;
    }
    bias_predict(s, s->bk_t); /* the random walk of the block's duration */
    /* the block's mean rotation (the current one if the tilt low-pass did not run) */
    int32_t qm[4];
    fx_q30_mul_coarse(s->qa, s->qg, qm);
    int32_t qb[4] = {s->bk_q[0], s->bk_q[1], s->bk_q[2], s->bk_q[3]};
    if (s->bk_qt > 0u && fx_unitize_q30(qb, 4)) {
        for (int i = 0; i < 4; ++i) {
            qm[i] = qb[i];
        }
        int32_t r6[6];
        fx_q30_rot_rows(qm, r6, false);
        if (s->rl_ok == 0u) {
            for (int i = 0; i < 6; ++i) {
                s->rl_y[i] = r6[i];
                s->rl_p[i] = 0;
            }
            s->rl_ok = 1u;
        } else {
            lp_gains_t g;
            lp_gains(s->par->half_wc_q24, s->bk_qt, &g);
            for (int i = 0; i < 6; ++i) {
                lp_step_x(&g, &s->rl_y[i], &s->rl_p[i], r6[i]);
            }
        }
    }
    if (s->bk_w > 0u) {
        bias_update1(s, &s->rl_y[0], s->bk_e[0], s->bk_w, s->par->bias_r_motion);
        bias_update1(s, &s->rl_y[3], s->bk_e[1], s->bk_w, s->par->bias_r_motion);
    }
    if (s->bk_hw > 0u) {
        int32_t h[6];
        fx_q30_rot_rows(qm, h, true);
        bias_update1(s, h, s->bk_he, s->bk_hw, s->par->bias_r_head);
    }
    if (s->bk_w > 0u || s->bk_hw > 0u) {
        bias_clip(s);
    }
    bias_block_clear(s);
}

/* Gyro clipping: an axis at or beyond the threshold flags the sample and starts the recovery
 * time; otherwise the recovery time runs down. Returns the flag it sets. */
static uint32_t clip_step(imuq_robust_q30_t *s, imuq_vec3_q25_t gyr, uint32_t dt_t)
{
    const int32_t clip = s->par->clip_q25;
    if (clip > 0 && (fx_uabs32(gyr.x) >= (uint32_t)clip || fx_uabs32(gyr.y) >= (uint32_t)clip ||
                     fx_uabs32(gyr.z) >= (uint32_t)clip)) {
        s->clip_t = s->par->clip_recover;
        return IMUQ_ROBUST_FLAG_GYRO_CLIPPED;
    }
    if (s->clip_t > 0u) {
        s->clip_t = sub_sat_u32(s->clip_t, dt_t);
    }
    return 0u;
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
    if (dt == 0u || dt > self->par->dt_max) {
        if (self->rejected < UINT32_MAX) {
            self->rejected++;
        }
        self->flags = (uint16_t)(keep | IMUQ_ROBUST_FLAG_REJECTED);
        return IMUQ_ERR_RANGE;
    }
    const imuq_robust_params_q30_t *c = self->par;
    gains_t k;
    make_gains(self->par, dt, &k); /* four products: cheaper than caching them per dt */
    const int32_t g30[3] = {fx_shl_sat32(gyr.x, 5), fx_shl_sat32(gyr.y, 5), fx_shl_sat32(gyr.z, 5)};
    const int32_t a20[3] = {fx_shl_sat32(acc.x, 4), fx_shl_sat32(acc.y, 4), fx_shl_sat32(acc.z, 4)};
    uint64_t an2 = 0u;
    for (int i = 0; i < 3; ++i) {
        an2 += fx_umul64_inl(fx_uabs32(a20[i]), fx_uabs32(a20[i]));
    }
    const bool acc_ok = an2 > ACC_MIN_SQ_Q40;
    uint32_t fl = keep;
    if (self->t == 0u) {
        for (int i = 0; i < 3; ++i) {
            self->gyr_lp[i] = g30[i];
            self->acc_lp[i] = a20[i];
        }
    }
    fl |= clip_step(self, gyr, k.dt_t);
    uint32_t dev_a2 = 0u;
    const uint32_t rest_fl = rest_step(self, &k, dt, g30, a20, acc_ok, &dev_a2);
    fl |= rest_fl;
    const int32_t w25[3] = {fx_sat32((int64_t)gyr.x - fx_rshr64_lim(self->bias[0], 5)),
                            fx_sat32((int64_t)gyr.y - fx_rshr64_lim(self->bias[1], 5)),
                            fx_sat32((int64_t)gyr.z - fx_rshr64_lim(self->bias[2], 5))};
    strapdown(self, w25, dt);
    if (acc_ok) {
        fl |= acc_step(self, &k, dt, a20, dev_a2, rest_fl != 0u);
        fl |= IMUQ_ROBUST_FLAG_INITIALISED;
    } else {
        fl |= IMUQ_ROBUST_FLAG_GYRO_ONLY;
    }
    if (mag != NULL) {
        if (self->acc_n > 0u) {
            fl |= mag_step(self, &k, dt, *mag, w25,
                           rest_fl == 0u && self->clip_t == 0u && self->t >= c->init);
        } else {
            fl |= IMUQ_ROBUST_FLAG_IMU_ONLY;
        }
    }
    bias_block(self, dt);
    if (self->t < c->settle) {
        self->t = add_sat_u32(self->t, k.dt_t);
    }
    if (self->t == 0u) {
        self->t = 1u; /* init 0 or dt below 0.5 us: still mark the first sample as done */
    }
    self->flags = (uint16_t)fl; /* bits 0-10 (the check below the includes) */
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

/* ENU -> output frame rotation r (q_out = r (x) q_enu) */
static void frame_rot(uint8_t earth, int32_t r[4])
{
    r[0] = ONE_Q30;
    r[1] = 0;
    r[2] = 0;
    r[3] = 0;
    if (earth == (uint8_t)IMUQ_EARTH_NWU) {
        r[0] = SQRT_HALF_Q30;
        r[3] = -SQRT_HALF_Q30;
    } else if (earth == (uint8_t)IMUQ_EARTH_NED) {
        r[0] = 0;
        r[1] = SQRT_HALF_Q30;
        r[2] = SQRT_HALF_Q30;
    } else {
        /* ENU: the internal frame */
    }
}

static void quat_enu(const imuq_robust_q30_t *s, int32_t q[4])
{
    int32_t qz[4] = {0, 0, 0, 0};
    int32_t t[4];
    imuq_sincos_q30(imuq_asr_i32(s->delta, 1), &qz[3], &qz[0]);
    fx_q30_mul(s->qa, s->qg, t);
    fx_q30_mul(qz, t, q);
    fx_q30_normalize(q);
}

imuq_quat_q30_t imuq_robust_get_quat_q30(const imuq_robust_q30_t *self)
{
    imuq_quat_q30_t out = {ONE_Q30, 0, 0, 0};
    if (self == NULL || self->ready != 1u || (self->flags & IMUQ_ROBUST_FLAG_INITIALISED) == 0u) {
        /* identity in every earth frame before the first orientation-setting sample */
        return out;
    }
    int32_t q[4];
    int32_t r[4];
    quat_enu(self, q);
    frame_rot(self->par->earth, r);
    fx_q30_mul(r, q, q);
    fx_q30_normalize(q);
    out.w = q[0];
    out.x = q[1];
    out.y = q[2];
    out.z = q[3];
    return out;
}

imuq_status_t imuq_robust_set_quat_q30(imuq_robust_q30_t *self, imuq_quat_q30_t q)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    /* halved components: the sum of four squares fits uint64 */
    int32_t v[4] = {fx_asr32(q.w, 1), fx_asr32(q.x, 1), fx_asr32(q.y, 1), fx_asr32(q.z, 1)};
    uint64_t n2 = 0u;
    for (int i = 0; i < 4; ++i) {
        n2 += fx_umul64_inl(fx_uabs32(v[i]), fx_uabs32(v[i]));
    }
    if (n2 <= ((uint64_t)1u << 18)) { /* |q|^2 <= 2^-40 */
        return IMUQ_ERR_RANGE;
    }
    (void)fx_unitize_q30(v, 4);
    int32_t r[4];
    frame_rot(self->par->earth, r);
    r[1] = -r[1];
    r[2] = -r[2];
    r[3] = -r[3];
    fx_q30_mul(r, v, self->qg);
    fx_q30_normalize(self->qg);
    self->qa[0] = ONE_Q30;
    self->qa[1] = 0;
    self->qa[2] = 0;
    self->qa[3] = 0;
    self->delta = 0;
    /* the tilt low-pass restarts at the orientation's gravity */
    uint64_t g2 = 0u;
    for (int i = 0; i < 3; ++i) {
        const int32_t y20 = fx_rshr_sat32(self->lp_y[i], 20);
        g2 += fx_umul64_inl(fx_uabs32(y20), fx_uabs32(y20));
    }
    const int32_t gref = g2 > ((uint64_t)1u << 40) ? (int32_t)imuq_isqrt_u64(g2) : 10286531; /* 9.81 */
    for (int i = 0; i < 3; ++i) {
        self->lp_y[i] = 0;
        self->lp_p[i] = 0;
        self->lp_u[i] = 0;
    }
    self->lp_y[2] = (int64_t)gref * P2_20_I64;
    self->lp_u[2] = gref;
    if (self->acc_n == 0u) {
        self->acc_n = 1u;
    }
    if (self->t < self->par->init) {
        self->t = self->par->init;
    }
    if (self->t == 0u) {
        self->t = 1u;
    }
    self->rl_ok = 0u;
    bias_block_clear(self);
    self->mag_n = 0u;
    self->flags = (uint16_t)(self->flags | IMUQ_ROBUST_FLAG_INITIALISED);
    return IMUQ_OK;
}

imuq_status_t imuq_robust_get_euler_q30(const imuq_robust_q30_t *self, imuq_euler_q29_t *out)
{
    if (self == NULL || out == NULL) {
        if (out != NULL) {
            out->roll = 0;
            out->pitch = 0;
            out->yaw = 0;
        }
        return IMUQ_ERR_NULL;
    }
    return imuq_quat_to_euler_q30(imuq_robust_get_quat_q30(self), out);
}

imuq_vec3_q30_t imuq_robust_get_gravity_q30(const imuq_robust_q30_t *self)
{
    imuq_vec3_q30_t up = {0, 0, ONE_Q30};
    if (self == NULL || self->ready != 1u) {
        return up;
    }
    int32_t q[4];
    int32_t r[3];
    quat_enu(self, q);
    /* R(q)^T (0, 0, 1): the third row of R(q) */
    r[0] = fx_sat32(2 * ((int64_t)fx_mulq(q[1], q[3], 30) - fx_mulq(q[0], q[2], 30)));
    r[1] = fx_sat32(2 * ((int64_t)fx_mulq(q[2], q[3], 30) + fx_mulq(q[0], q[1], 30)));
    r[2] = fx_sat32((int64_t)fx_mulq(q[0], q[0], 30) - fx_mulq(q[1], q[1], 30) - fx_mulq(q[2], q[2], 30) +
                 fx_mulq(q[3], q[3], 30));
    up.x = r[0];
    up.y = r[1];
    up.z = r[2];
    return up;
}

imuq_vec3_q25_t imuq_robust_get_bias_q30(const imuq_robust_q30_t *self)
{
    imuq_vec3_q25_t b = {0, 0, 0};
    if (self != NULL && self->ready == 1u) {
        b.x = fx_rshr_sat32(self->bias[0], 5);
        b.y = fx_rshr_sat32(self->bias[1], 5);
        b.z = fx_rshr_sat32(self->bias[2], 5);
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

imuq_status_t imuq_robust_get_linear_accel_q30(const imuq_robust_q30_t *self, imuq_vec3_q16_t acc,
                                               imuq_q16_t g_norm, imuq_vec3_q16_t *sensor,
                                               imuq_vec3_q16_t *earth)
{
    imuq_vec3_q16_t lin = {0, 0, 0};
    if (self == NULL) {
        if (sensor != NULL) {
            *sensor = lin;
        }
        if (earth != NULL) {
            *earth = lin;
        }
        return IMUQ_ERR_NULL;
    }
    const imuq_vec3_q30_t up = imuq_robust_get_gravity_q30(self);
    lin.x = imuq_sub_sat_i32(acc.x, imuq_mul_q30(g_norm, up.x));
    lin.y = imuq_sub_sat_i32(acc.y, imuq_mul_q30(g_norm, up.y));
    lin.z = imuq_sub_sat_i32(acc.z, imuq_mul_q30(g_norm, up.z));
    if (sensor != NULL) {
        *sensor = lin;
    }
    if (earth != NULL) {
        *earth = imuq_quat_rotate_q16(imuq_robust_get_quat_q30(self), lin);
    }
    return IMUQ_OK;
}

/* BEGIN generated by make robust-params (test/gen/gen_robust_params.c): params_init of the
 * default config; do not edit. The unit tests check it against params_init. */
const imuq_robust_params_q30_t imuq_robust_default_params_q30 = {
    .bias_r_motion = 83733950u,
    .bias_r_head = 279112741u,
    .half_wc_q24 = 3954428u,
    .inv_tau_q16 = {131072u, 21845u, 3277u, 6554u},
    .rest_min = 1572864u,
    .rest_hold = 4718592u,
    .tau_bias = 3145728u,
    .rest_gyr_sq = 1308323u,
    .rest_rate_sq = 5233286u,
    .rest_acc_sq = 262144u,
    .bias_p0 = 167465588,
    .bias_p_rest = 150718,
    .bias_q_m = 2195034941u,
    .bias_max = 37480672,
    .inv_bias_acc_sq = 16384u,
    .jerk_q8 = 2048000u,
    .jerk_hold = 31456u,
    .norm_rel = 64424509,
    .inv_dip_q16 = 327680,
    .inv_nf_s_q16 = 3277u,
    .inv_nf_rad_q16 = 20861u,
    .reject_max = 1310720u,
    .latency_q16 = 0,
    .clip_q25 = 0,
    .clip_recover = 2097152u,
    .init = 1048576u,
    .settle = 7340032u,
    .dt_max = 2147483648u,
    .pf = 39u,
    .bias_q_sh = 48u,
    .earth = 0u,
    .ready = 1u,
};
/* END generated */
