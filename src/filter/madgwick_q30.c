/* Madgwick's filter in integer-only fixed point (see madgwick_q30.h and docs/filter.md).
 *
 * Same algorithm as src/filter/madgwick_f32.c (Madgwick's gradient with the corrected magnetic
 * reference, NWU internally), with these number formats:
 * - state q: Q1.30, integrated with exact 64-bit products (the only place where the small
 *   per-step increments must not lose bits);
 * - the gradient: measured directions, quaternion products, objective f and gradient s in
 *   "Q14" (value * 2^14, 16-bit precision) with 32-bit products; only the direction of s is
 *   used, so its absolute scale is free and every sum is bounded well inside int32 (bounds in
 *   the comments);
 * - unit directions come from a block shift (to 15 bits) and a 1/sqrt with a 12-entry seed and
 *   three Newton steps in 32-bit arithmetic (relative error ~2^-15);
 * - renormalisation of q uses the series 1/sqrt(1 + e) = 1 - e/2 + 3e^2/8 - 5e^3/16 for
 *   |e| < 2^-7 (the filter case), after a 15-bit 1/|n| prescale otherwise (normalise()).
 * No float, no double, no division. Right shifts of signed values go through fx_asr32(), which is
 * defined for negative values (complement trick) and compiles to one arithmetic shift.
 * The rarely used API (start-up from the first sample, set_quat, the raw-count updates,
 * Euler, gravity, linear acceleration) is in madgwick_q30_util.c, so an application links
 * only what it uses. */
#include "imuq/madgwick_q30.h"

#include <stddef.h>

#include "madgwick_q30_internal.h"

/* acc/mag components must lie in [-2^30, 2^30] */
#define IN_LIMIT 0x40000000u
/* per-step half-angle and gain k = beta dt are limited to 0.25 (Q1.30) so that |n| < 2 */
#define STEP_LIMIT_Q30 ((int32_t)0x10000000)

const imuq_madgwick_config_q30_t imuq_madgwick_default_config_q30 = {
    3355443,       /* beta 0.1 rad/s in Q6.25 */
    0,             /* zeta off */
    2147483648u,   /* dt_max 0.5 s in UQ0.32 */
    146413717,     /* +/-2000 deg/s on 16 bits: 1.0653e-3 rad/s per count * 2^37 */
    IMUQ_EARTH_ENU, IMUQ_MADGWICK_START_FIRST_SAMPLE};

/* ---- integer helpers (asr ... sat32: madgwick_q30_internal.h) ----------------------------- */
static inline bool in_limit(int32_t x)
{
    return (uint32_t)x + IN_LIMIT <= 2u * IN_LIMIT;
}

/* ---- state helpers (frame, quaternion access: madgwick_q30_internal.h) ------------------ */
static void first_sample(imuq_madgwick_q30_t *self, const int32_t *a15, const int32_t *m15,
                         uint8_t use_mag);

static void restart(imuq_madgwick_q30_t *self)
{
    /* the identity in the configured frame: q_NWU = c* (frame_from_nwu), written out */
    self->q[0] = IMUQ_Q30_ONE;
    self->q[1] = 0;
    self->q[2] = 0;
    self->q[3] = 0;
    if (self->earth == (uint8_t)IMUQ_EARTH_ENU) {
        self->q[0] = SQRT_HALF_Q30;
        self->q[3] = -SQRT_HALF_Q30;
    } else if (self->earth == (uint8_t)IMUQ_EARTH_NED) {
        self->q[0] = 0;
        self->q[1] = -IMUQ_Q30_ONE;
    } else {
        /* NWU: the identity */
    }
    self->bias[0] = 0;
    self->bias[1] = 0;
    self->bias[2] = 0;
    self->rejected = 0u;
    self->flags = (self->start == (uint8_t)IMUQ_MADGWICK_START_IDENTITY)
                      ? IMUQ_MADGWICK_FLAG_INITIALISED
                      : 0u;
}

imuq_status_t imuq_madgwick_init_q30(imuq_madgwick_q30_t *self,
                                     const imuq_madgwick_config_q30_t *cfg)
{
    if (self == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    self->reserved = 0u;
    if (cfg->beta_rad_s_q25 < 0 || cfg->beta_rad_s_q25 > 16 * IMUQ_RATE_Q25_ONE ||
        cfg->zeta_rad_s2_q25 < 0 || cfg->zeta_rad_s2_q25 > 16 * IMUQ_RATE_Q25_ONE ||
        cfg->dt_max_s_uq32 == 0u || cfg->gyro_lsb_q37 <= 0) {
        return IMUQ_ERR_CONFIG;
    }
    if (!imuq_filter_earth_valid((int)cfg->earth) || !imuq_filter_start_valid((int)cfg->start)) {
        return IMUQ_ERR_CONFIG;
    }
    self->beta = cfg->beta_rad_s_q25;
    self->zeta = cfg->zeta_rad_s2_q25;
    self->dt_max = cfg->dt_max_s_uq32;
    self->gyro_lsb_q37 = cfg->gyro_lsb_q37;
    self->earth = (uint8_t)cfg->earth;
    self->start = (uint8_t)cfg->start;
    self->startup = (cfg->start == IMUQ_MADGWICK_START_FIRST_SAMPLE) ? first_sample : NULL;
    restart(self);
    self->ready = READY_MARK;
    return IMUQ_OK;
}

imuq_status_t imuq_madgwick_reset_q30(imuq_madgwick_q30_t *self)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    restart(self);
    return IMUQ_OK;
}

#if defined(__GNUC__)
#define COLD __attribute__((noinline, cold))
#else
#define COLD
#endif

/* The first sample through self->startup (NULL for START_IDENTITY, which never gets here).
 * Out of line and cold: the indirect call then leaves the update's register allocation alone. */
static COLD void start_up(imuq_madgwick_q30_t *self, const int32_t *a15, const int32_t *m15,
                          uint8_t use_mag)
{
    if (self->startup != NULL) {
        self->startup(self, a15, m15, use_mag);
    }
}

static imuq_status_t reject(imuq_madgwick_q30_t *self)
{
    if (self->rejected != UINT32_MAX) {
        self->rejected++;
    }
    self->flags = (self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) | IMUQ_MADGWICK_FLAG_REJECTED;
    return IMUQ_ERR_RANGE;
}

/* q = n / |n| for |n| in [1/2, 2) (n = q + d with a unit q: |d| <= 0.44 + 0.25). |n|^2 in Q30
 * from n = nh 2^15 + nl: n^2 / 2^30 = nh^2 + 2 nh nl / 2^15 (+ < 1 LSB); sum nh^2 < 4 2^30
 * fits uint32, |nh nl| < 2^31. Near the unit sphere (|e| = ||n|^2 - 1| < 2^-7, the filter
 * case) the series 1 / sqrt(1 + e) = 1 - e/2 + 3 e^2/8 - 5 e^3/16 (truncation 35 e^4 / 128 <
 * 2^-29 e); farther out (a large step) n is first scaled by a 15-bit 1/|n| (fx_rsqrt_norm),
 * which brings |e| below 2^-12, and the series then finishes in a second pass. */
static void normalise(imuq_madgwick_q30_t *self, int32_t *n)
{
    int pass;
    int i;
    for (pass = 0; pass < 2; ++pass) {
        uint32_t sq = 0u;
        int32_t cross = 0;
        for (i = 0; i < 4; ++i) {
            const int32_t nh = fx_asr32(n[i], 15);
            const uint32_t nlu = (uint32_t)n[i] & 0x7FFFu;
            const int32_t nl = (int32_t)nlu;
            const uint32_t ah = (nh < 0) ? (uint32_t)-nh : (uint32_t)nh;
            sq += ah * ah;
            cross += fx_asr32(nh * nl + 0x2000, 14);
        }
        if (sq > 0x40000000u - 0x800000u && sq < 0x40000000u + 0x800000u) {
            /* 1 / sqrt(1 + e) = 1 - delta: q = n - n delta */
            int32_t e2;
            int32_t delta;
            int32_t eps;
            if (sq >= 0x40000000u) {
                const uint32_t above = sq - 0x40000000u;
                eps = (int32_t)above;
            } else {
                const uint32_t below = 0x40000000u - sq;
                eps = -(int32_t)below;
            }
            eps += cross;
            e2 = fx_asr32(fx_asr32(eps, 8) * fx_asr32(eps, 8), 14); /* e^2 in Q30, < 2^17 */
            delta = fx_asr32(eps, 1) - fx_asr32(3 * e2, 3) + fx_asr32(5 * fx_mulq30_small(e2, eps), 4);
            for (i = 0; i < 4; ++i) {
                self->q[i] = n[i] - fx_mulq30_small(n[i], delta);
            }
            return;
        }
        if (sq >= 0x10000000u) {
            /* r = 2^15 / |n| (< 2^16 + 1): sq in [2^30, 2^32) gives 2^16 / |n|, sq in
             * [2^28, 2^30) (times 4) 2^15 / |n|; n r / 2^15 = nh r + nl r / 2^15, |nh r| <= 2^30 */
            const uint32_t r = (sq >= 0x40000000u) ? (fx_rsqrt_norm(sq) >> 1) : fx_rsqrt_norm(sq << 2);
            for (i = 0; i < 4; ++i) {
                const uint32_t nlu = (uint32_t)n[i] & 0x7FFFu;
                n[i] = fx_asr32(n[i], 15) * (int32_t)r + (int32_t)((nlu * r + 0x4000u) >> 15);
            }
        } else {
            break; /* |n| < 1/2: not reachable from a unit q; q is kept */
        }
    }
}

/* Integrates q' = q + q (x) (0, (w - b) dt / 2) - k s_hat (k = beta dt; s_hat Q15 unit or
 * NULL for gyro only; q15: q in Q15, as q15_of, needed with s_hat), updates the bias
 * (zeta > 0), renormalises and commits. */
static imuq_status_t integrate(imuq_madgwick_q30_t *self, imuq_vec3_q25_t g, uint32_t dt,
                               const int32_t *q15, const int32_t *sh, uint32_t flags)
{
    const int32_t q0 = self->q[0];
    const int32_t q1 = self->q[1];
    const int32_t q2 = self->q[2];
    const int32_t q3 = self->q[3];
    int32_t *const b = self->bias; /* updated in place (integrate always commits) */
    int32_t th[3];
    int32_t n[4];
    const int32_t gv[3] = {g.x, g.y, g.z};
    int32_t d[4];
    int i;
    if (sh != NULL && self->zeta > 0) {
        /* Madgwick eqs. (47)-(48): w_e = 2 q* (x) s_hat (Q15 q and s_hat: Q30, |w_e / 2| <= 1);
         * b += zeta dt w_e */
        const int32_t a0 = q15[0];
        const int32_t a1 = q15[1];
        const int32_t a2 = q15[2];
        const int32_t a3 = q15[3];
        int32_t we[3];
        const int64_t kz = fx_mul64_su_inl(self->zeta, dt); /* zeta dt, Q57 */
        const int64_t kz25 = fx_rshr64_lim(kz, 32); /* Q25, in [0, 16] */
        const uint32_t kz25u = (uint32_t)kz25;
        we[0] = a0 * sh[1] - a1 * sh[0] - a2 * sh[3] + a3 * sh[2];
        we[1] = a0 * sh[2] + a1 * sh[3] - a2 * sh[0] - a3 * sh[1];
        we[2] = a0 * sh[3] - a1 * sh[2] + a2 * sh[1] - a3 * sh[0];
        for (i = 0; i < 3; ++i) {
            /* |kz25 we| <= 2^29 2^30 (+ rounding): the shifted product fits int32 */
            b[i] = fx_add_sat32(b[i], (int32_t)fx_rshr64_lim(fx_mul64_su_inl(we[i], kz25u), 29));
        }
    }
    for (i = 0; i < 3; ++i) {
        /* half-angle (w - b) dt / 2: Q25 x UQ0.32 = Q57, / 2 -> Q30 is >> 28 */
        const int32_t w = fx_sub_sat32(gv[i], b[i]);
        int64_t t = fx_rshr64_lim(fx_mul64_su_inl(w, dt), 28);
        if (t > STEP_LIMIT_Q30) {
            t = STEP_LIMIT_Q30;
        } else if (t < -STEP_LIMIT_Q30) {
            t = -STEP_LIMIT_Q30;
        } else {
            /* within the step limit */
        }
        th[i] = (int32_t)t;
    }
    /* q (x) (0, th) in Q1.30 (|th| <= 2^28: 32-bit partial products); |d_i| <= 0.44 */
    d[0] = -fx_mulq30_small(q1, th[0]) - fx_mulq30_small(q2, th[1]) - fx_mulq30_small(q3, th[2]);
    d[1] = fx_mulq30_small(q0, th[0]) + fx_mulq30_small(q2, th[2]) - fx_mulq30_small(q3, th[1]);
    d[2] = fx_mulq30_small(q0, th[1]) - fx_mulq30_small(q1, th[2]) + fx_mulq30_small(q3, th[0]);
    d[3] = fx_mulq30_small(q0, th[2]) + fx_mulq30_small(q1, th[1]) - fx_mulq30_small(q2, th[0]);
    if (sh != NULL) {
        /* k = beta dt: Q25 x UQ0.32 = Q57 -> Q30 (>> 27), limited to 0.25; k s_hat (Q15):
         * k = kh 2^15 + kl, |kh s| <= 2^28, kl s < 2^30 */
        int64_t k64 = fx_rshr64_lim(fx_mul64_su_inl(self->beta, dt), 27);
        int32_t k;
        int32_t kh;
        int32_t kl;
        uint32_t klu;
        if (k64 > STEP_LIMIT_Q30) {
            k64 = STEP_LIMIT_Q30;
        }
        k = (int32_t)k64;
        kh = fx_asr32(k, 15);
        klu = (uint32_t)k & 0x7FFFu;
        kl = (int32_t)klu;
        for (i = 0; i < 4; ++i) {
            d[i] -= kh * sh[i] + fx_asr32(kl * sh[i] + 0x4000, 15);
        }
    }
    n[0] = q0 + d[0];
    n[1] = q1 + d[1];
    n[2] = q2 + d[2];
    n[3] = q3 + d[3];
    normalise(self, n);
    self->flags = flags;
    return IMUQ_OK;
}

/* (cos t/2, sin t/2) in Q15 of the angle t with len (cos t, sin t) = (c, s) (Q15): the
 * direction of (len + c, s) or, when c < 0, of (s, len - c) (the same rotation), so no
 * vanishing pair is normalised; len = 0 gives the angle 0. */
static void half_angle15(int32_t c, int32_t s, int32_t len, int32_t *h)
{
    int32_t v[2];
    v[0] = (c < 0) ? s : len + c;
    v[1] = (c < 0) ? len - c : s;
    if (!fx_unit15(v, h, 2)) {
        h[0] = 0x8000;
    }
}

/* The first valid sample (a15, m15: Q15 unit vectors; use_mag 0 for IMU), in closed form as
 * the float filter's first_sample (no trigonometry): the tilt q = qy(pitch) (x) qx(roll)
 * (yaw 0; roll = atan2(a_y, a_z), pitch = atan2(-a_x, |(a_y, a_z)|)), then, with a field
 * that has a horizontal part, a turn about up by minus the heading of h = Ry Rx m. Q15
 * pieces (the start-up needs no more), committed through integrate() (its renormalisation
 * to Q1.30, no rotation). Called
 * through self->startup (init sets it for START_FIRST_SAMPLE): the updates do not reference
 * it, so a firmware links it only through init. */
static void first_sample(imuq_madgwick_q30_t *self, const int32_t *a15, const int32_t *m15,
                         uint8_t use_mag)
{
    const imuq_vec3_q25_t still = {0, 0, 0};
    uint32_t flags = IMUQ_MADGWICK_FLAG_INITIALISED;
    int32_t r[2];
    int32_t hr[2];
    int32_t hp[2];
    int32_t q[4];
    int32_t z[2] = {0x8000, 0};
    int32_t ryz;
    /* full roll angle (cos, sin) = unit (a_z, a_y), (1, 0) when a is along x; then
     * |(a_y, a_z)| = (a_z, a_y) . r (cos pitch, Q15; each a unit pair dotted: <= 2^30) */
    r[0] = a15[2];
    r[1] = a15[1];
    if (!fx_unit15(r, r, 2)) {
        r[0] = 0x8000;
    }
    ryz = fx_rshr32_lim(a15[2] * r[0] + a15[1] * r[1], 15);
    half_angle15(r[0], r[1], 0x8000, hr);
    half_angle15(ryz, -a15[0], 0x8000, hp);
    q[0] = fx_mul_rshr32(hp[0], hr[0], 15u);
    q[1] = fx_mul_rshr32(hp[0], hr[1], 15u);
    q[2] = fx_mul_rshr32(hp[1], hr[0], 15u);
    q[3] = -fx_mul_rshr32(hp[1], hr[1], 15u);
    if (use_mag != 0u) {
        int32_t h[2];
        int32_t t;
        /* Rx m = (m_x, c m_y - s m_z, s m_y + c m_z), then Ry: h_x = cos p m_x + sin p t;
         * each a unit pair dotted with a part of the unit m: <= 2^30 */
        h[1] = fx_rshr32_lim(r[0] * m15[1] - r[1] * m15[2], 15);
        t = fx_rshr32_lim(r[1] * m15[1] + r[0] * m15[2], 15);
        h[0] = fx_rshr32_lim(ryz * m15[0] - a15[0] * t, 15);
        if ((uint32_t)(h[0] * h[0]) + (uint32_t)(h[1] * h[1]) > (uint32_t)MAG_HORIZ_SQ_MIN_Q30) {
            /* half of -heading from the unit (h_x, h_y) */
            int32_t u[2];
            (void)fx_unit15(h, u, 2);
            half_angle15(u[0], -u[1], 0x8000, z);
        } else {
            flags |= IMUQ_MADGWICK_FLAG_IMU_ONLY;
        }
    }
    /* q = qz (x) q with qz = (z_0, 0, 0, z_1) (the identity (2^15, 0) without a heading): Q30,
     * a unit pair dotted with a pair of q's components: <= 2^30 */
    self->q[0] = z[0] * q[0] - z[1] * q[3];
    self->q[1] = z[0] * q[1] - z[1] * q[2];
    self->q[2] = z[0] * q[2] + z[1] * q[1];
    self->q[3] = z[0] * q[3] + z[1] * q[0];
    /* |q| = 1 within ~2^-13: renormalised and committed by a step without rotation */
    (void)integrate(self, still, 0u, NULL, NULL, flags);
}

/* Validates dt and acc (and mag when given); returns 1 to go on, 0 when the sample was fully
 * handled (rejected, gyro-only or start-up), with *st set. a15/m15 receive the directions. */
static int prologue(imuq_madgwick_q30_t *self, imuq_vec3_q25_t g, imuq_vec3_q16_t acc,
                    const imuq_vec3_q16_t *mag, uint32_t dt, int32_t *a15, int32_t *m15,
                    bool *mag_ok, imuq_status_t *st)
{
    const int32_t av[3] = {acc.x, acc.y, acc.z};
    *mag_ok = false;
    if (dt == 0u || dt > self->dt_max || !in_limit(acc.x) || !in_limit(acc.y) ||
        !in_limit(acc.z)) {
        *st = reject(self);
        return 0;
    }
    if (mag != NULL) {
        const int32_t mv[3] = {mag->x, mag->y, mag->z};
        if (!in_limit(mag->x) || !in_limit(mag->y) || !in_limit(mag->z)) {
            *st = reject(self);
            return 0;
        }
        *mag_ok = fx_unit15(mv, m15, 3);
    }
    *st = IMUQ_OK;
    if (!fx_unit15(av, a15, 3)) {
        if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) != 0u) {
            *st = integrate(self, g, dt, NULL, NULL,
                            IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY);
        } else {
            self->flags = IMUQ_MADGWICK_FLAG_GYRO_ONLY;
        }
        return 0;
    }
    if ((self->flags & IMUQ_MADGWICK_FLAG_INITIALISED) == 0u) {
        start_up(self, a15, m15, (mag != NULL && *mag_ok) ? 1u : 0u);
        if (mag != NULL && !*mag_ok) {
            self->flags |= IMUQ_MADGWICK_FLAG_IMU_ONLY;
        }
        return 0;
    }
    return 1;
}

/* The gradient J^T f / 2 of madgwick_f32.c from Q15 inputs. f (Q15, |f_i| <= 2) is first
 * block-shifted to 15 bits (s is linear in f, and only its direction is used), so small
 * residuals keep their relative precision; the Jacobian entries are Q14 (<= 3 2^14), every
 * product < 3 2^29 and the sums (after >> 4) stay < 2^28. s == 0 when f == 0. */
static void gradient(const int32_t *q15, const int32_t *f, int nf, int32_t bx, int32_t bz,
                     int32_t *s)
{
    int32_t g[6];
    const int32_t q0 = fx_rshr32_lim(q15[0], 1);
    const int32_t q1 = fx_rshr32_lim(q15[1], 1);
    const int32_t q2 = fx_rshr32_lim(q15[2], 1);
    const int32_t q3 = fx_rshr32_lim(q15[3], 1);
    (void)fx_block15(f, g, nf); /* f == 0: g zeroed, so s == 0 below */
    s[0] = fx_asr32(-q2 * g[0], 4) + fx_asr32(q1 * g[1], 4);
    s[1] = fx_asr32(q3 * g[0], 4) + fx_asr32(q0 * g[1], 4) - fx_asr32(q1 * g[2], 3);
    s[2] = fx_asr32(-q0 * g[0], 4) + fx_asr32(q3 * g[1], 4) - fx_asr32(q2 * g[2], 3);
    s[3] = fx_asr32(q1 * g[0], 4) + fx_asr32(q2 * g[1], 4);
    if (nf == 6) {
        const int32_t bx14 = fx_rshr32_lim(bx, 1);
        const int32_t bz14 = fx_rshr32_lim(bz, 1);
        const int32_t bxq0 = fx_mul_rshr32(bx14, q0, 14u);
        const int32_t bxq1 = fx_mul_rshr32(bx14, q1, 14u);
        const int32_t bxq2 = fx_mul_rshr32(bx14, q2, 14u);
        const int32_t bxq3 = fx_mul_rshr32(bx14, q3, 14u);
        const int32_t bzq0 = fx_mul_rshr32(bz14, q0, 14u);
        const int32_t bzq1 = fx_mul_rshr32(bz14, q1, 14u);
        const int32_t bzq2 = fx_mul_rshr32(bz14, q2, 14u);
        const int32_t bzq3 = fx_mul_rshr32(bz14, q3, 14u);
        s[0] += fx_asr32(-bzq2 * g[3], 4) + fx_asr32((bzq1 - bxq3) * g[4], 4) + fx_asr32(bxq2 * g[5], 4);
        s[1] += fx_asr32(bzq3 * g[3], 4) + fx_asr32((bxq2 + bzq0) * g[4], 4) +
                fx_asr32((bxq3 - 2 * bzq1) * g[5], 4);
        s[2] += fx_asr32((-2 * bxq2 - bzq0) * g[3], 4) + fx_asr32((bxq1 + bzq3) * g[4], 4) +
                fx_asr32((bxq0 - 2 * bzq2) * g[5], 4);
        s[3] += fx_asr32((-2 * bxq3 + bzq1) * g[3], 4) + fx_asr32((bzq2 - bxq0) * g[4], 4) +
                fx_asr32(bxq1 * g[5], 4);
    }
}

/* gravity residual f_1..f_3 (Q15) from Q15 q and the Q15 unit acc */
static void gravity_residual(const int32_t *q, const int32_t *a, int32_t *f)
{
    f[0] = 2 * (fx_mul_rshr32(q[1], q[3], 15u) - fx_mul_rshr32(q[0], q[2], 15u)) - a[0];
    f[1] = 2 * (fx_mul_rshr32(q[0], q[1], 15u) + fx_mul_rshr32(q[2], q[3], 15u)) - a[1];
    f[2] = 0x8000 - 2 * (fx_mul_rshr32(q[1], q[1], 15u) + fx_mul_rshr32(q[2], q[2], 15u)) - a[2];
}

static void q15_of(const imuq_madgwick_q30_t *self, int32_t *q)
{
    int i;
    for (i = 0; i < 4; ++i) {
        q[i] = fx_rshr32_lim(self->q[i], 15);
    }
}

/* IMU correction: gradient, direction, integration */
static imuq_status_t imu_correct(imuq_madgwick_q30_t *self, imuq_vec3_q25_t g, uint32_t dt,
                                 const int32_t *q, const int32_t *a, uint32_t flags)
{
    int32_t f[3];
    int32_t s[4];
    int32_t sh[4];
    gravity_residual(q, a, f);
    gradient(q, f, 3, 0, 0, s);
    (void)fx_unit15(s, sh, 4); /* s == 0 (at the optimum): no correction */
    return integrate(self, g, dt, q, sh, flags);
}

imuq_status_t imuq_madgwick_update_imu_q30(imuq_madgwick_q30_t *self, imuq_vec3_q25_t gyr,
                                           imuq_vec3_q16_t acc, imuq_dt_q32_t dt)
{
    int32_t a[3];
    int32_t q[4];
    bool mag_ok;
    imuq_status_t st;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    /* no field: prologue writes no m15, and the start-up reads none (use_mag 0) */
    if (!prologue(self, gyr, acc, NULL, dt, a, NULL, &mag_ok, &st)) {
        return st;
    }
    q15_of(self, q);
    return imu_correct(self, gyr, dt, q, a, IMUQ_MADGWICK_FLAG_INITIALISED);
}

imuq_status_t imuq_madgwick_update_marg_q30(imuq_madgwick_q30_t *self, imuq_vec3_q25_t gyr,
                                            imuq_vec3_q16_t acc, imuq_vec3_q16_t mag,
                                            imuq_dt_q32_t dt)
{
    int32_t a[3];
    int32_t m[3];
    int32_t q[4];
    int32_t f[6];
    int32_t s[4];
    int32_t sh[4];
    int32_t q0q0;
    int32_t q0q1;
    int32_t q0q2;
    int32_t q0q3;
    int32_t q1q1;
    int32_t q1q2;
    int32_t q1q3;
    int32_t q2q2;
    int32_t q2q3;
    int32_t q3q3;
    int32_t hx;
    int32_t hy;
    int32_t hz;
    int32_t bx;
    int32_t bz;
    int32_t hx2;
    int32_t hy2;
    uint32_t hxy;
    bool mag_ok;
    imuq_status_t st;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!is_ready(self)) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!prologue(self, gyr, acc, &mag, dt, a, m, &mag_ok, &st)) {
        return st;
    }
    q15_of(self, q);
    if (!mag_ok) {
        return imu_correct(self, gyr, dt, q, a,
                           IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
    }
    /* products of Q15 unit-bounded values: Q15, each |.| <= 2^15 */
    q0q0 = fx_mul_rshr32(q[0], q[0], 15u);
    q0q1 = fx_mul_rshr32(q[0], q[1], 15u);
    q0q2 = fx_mul_rshr32(q[0], q[2], 15u);
    q0q3 = fx_mul_rshr32(q[0], q[3], 15u);
    q1q1 = fx_mul_rshr32(q[1], q[1], 15u);
    q1q2 = fx_mul_rshr32(q[1], q[2], 15u);
    q1q3 = fx_mul_rshr32(q[1], q[3], 15u);
    q2q2 = fx_mul_rshr32(q[2], q[2], 15u);
    q2q3 = fx_mul_rshr32(q[2], q[3], 15u);
    q3q3 = fx_mul_rshr32(q[3], q[3], 15u);
    /* h = R(q) m, summed as (R m) / 2 in Q30 (each row of R has unit norm, so every partial
     * sum stays below 2^29 * sqrt(2)), then Q15 */
    hx = fx_rshr32_lim(fx_asr32(m[0] * (q0q0 + q1q1 - q2q2 - q3q3), 1) + m[1] * (q1q2 - q0q3) +
                  m[2] * (q1q3 + q0q2), 14);
    hy = fx_rshr32_lim(m[0] * (q1q2 + q0q3) + fx_asr32(m[1] * (q0q0 - q1q1 + q2q2 - q3q3), 1) +
                  m[2] * (q2q3 - q0q1), 14);
    hz = fx_rshr32_lim(m[0] * (q1q3 - q0q2) + m[1] * (q2q3 + q0q1) +
                  fx_asr32(m[2] * (q0q0 - q1q1 - q2q2 + q3q3), 1), 14);
    hx2 = hx * hx; /* < 2^30 each: the signed products are exact */
    hy2 = hy * hy;
    hxy = (uint32_t)hx2 + (uint32_t)hy2; /* Q30 */
    if (hxy < (uint32_t)MAG_HORIZ_SQ_MIN_Q30) { /* field vertical: no heading information */
        return imu_correct(self, gyr, dt, q, a,
                           IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY);
    }
    /* corrected reference: b_x = sqrt(h_x^2 + h_y^2), b_z = h_z (Q15, |b| <= 1) */
    bx = fx_isqrt_fast(hxy);
    bz = hz;
    /* objective f (Q15, |f_i| <= 2); (b_x, b_z) dotted with a unit-norm pair of entries of R
     * stays <= 2^30 */
    gravity_residual(q, a, f);
    f[3] = fx_rshr32_lim(bx * (0x8000 - 2 * (q2q2 + q3q3)) + bz * 2 * (q1q3 - q0q2), 15) - m[0];
    f[4] = fx_rshr32_lim(bx * 2 * (q1q2 - q0q3) + bz * 2 * (q0q1 + q2q3), 15) - m[1];
    f[5] = fx_rshr32_lim(bx * 2 * (q0q2 + q1q3) + bz * (0x8000 - 2 * (q1q1 + q2q2)), 15) - m[2];
    gradient(q, f, 6, bx, bz, s);
    (void)fx_unit15(s, sh, 4);
    return integrate(self, gyr, dt, q, sh, IMUQ_MADGWICK_FLAG_INITIALISED);
}

/* sqrt(1/2) d in Q1.30, d = a + b or a - b of two components of a unit q (|d| <= sqrt(2)
 * 2^30 + a few LSB: fits int32), rounded */
static int32_t half_sum_q30(int32_t d)
{
    return (int32_t)fx_rshr64_lim(fx_mul64_su_inl(d, (uint32_t)SQRT_HALF_Q30), 30u);
}

/* c (x) q for the frame's c (frame_from_nwu), written out: imuq_quat_mul_q30 without its
 * products by 0 and 2^30 (ENU: sqrt(1/2) times a sum, within 1 LSB of the general product),
 * in less code. */
static imuq_quat_q30_t to_frame(uint8_t earth, imuq_quat_q30_t q)
{
    imuq_quat_q30_t r = q; /* NWU: the identity */
    if (earth == (uint8_t)IMUQ_EARTH_ENU) {
        r.w = half_sum_q30(q.w - q.z);
        r.x = half_sum_q30(q.x - q.y);
        r.y = half_sum_q30(q.y + q.x);
        r.z = half_sum_q30(q.z + q.w);
    } else if (earth == (uint8_t)IMUQ_EARTH_NED) {
        r.w = -q.x; /* |q_i| <= 2^30 + a few LSB: no overflow */
        r.x = q.w;
        r.y = -q.z;
        r.z = q.y;
    } else {
        /* NWU */
    }
    return r;
}

imuq_quat_q30_t imuq_madgwick_get_quat_q30(const imuq_madgwick_q30_t *self)
{
    imuq_quat_q30_t q = {IMUQ_Q30_ONE, 0, 0, 0}; /* the identity (inline: no library call) */
    if (self != NULL && is_ready(self)) {
        q = to_frame(self->earth, nwu_quat(self));
    }
    return q;
}

imuq_vec3_q25_t imuq_madgwick_get_bias_q30(const imuq_madgwick_q30_t *self)
{
    imuq_vec3_q25_t b = {0, 0, 0};
    if (self != NULL && is_ready(self)) {
        b.x = self->bias[0];
        b.y = self->bias[1];
        b.z = self->bias[2];
    }
    return b;
}

uint32_t imuq_madgwick_get_flags_q30(const imuq_madgwick_q30_t *self)
{
    return (self == NULL) ? 0u : self->flags;
}

uint32_t imuq_madgwick_get_rejected_q30(const imuq_madgwick_q30_t *self)
{
    return (self == NULL) ? 0u : self->rejected;
}
