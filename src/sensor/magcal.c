/* Online magnetometer calibrator (magcal.h). */
#include "imuq/magcal.h"

#include <stddef.h>

#include "../math/imuq_math.h"
#include "ellipsoid.h"

/* The state bound of the issue: the default bin count must stay below 2 KB. */
typedef char magcal_state_fits_2k[(IMUQ_MAGCAL_GRID != 4 || sizeof(imuq_magcal_f32_t) <= 2048u) ? 1 : -1];

enum { PH_IDLE = 0, PH_ACCUM = 1, PH_SOLVE = 2, PH_EVAL = 3 };

const imuq_magcal_config_f32_t imuq_magcal_default_config_f32 = {
    15.0f, /* field_min_ut */
    100.0f, /* field_max_ut */
    3.0f,  /* cond_max */
    5.0f,  /* fit_max_pct */
    0.1f,  /* margin */
    35.0f, /* cover_7_pct */
    50.0f, /* cover_10_pct */
    0.04f, /* spread_min */
    14u,   /* min_bins */
    10u,   /* max_params */
};

static int in_range(float x, float lo, float hi) { return x >= lo && x <= hi; }

static int cfg_ok(const imuq_magcal_config_f32_t *c)
{
    return in_range(c->field_min_ut, 1.0f, 999.0f) && in_range(c->field_max_ut, 1.0f, 1000.0f) &&
           c->field_max_ut > c->field_min_ut && in_range(c->cond_max, 1.0f, 100.0f) &&
           c->fit_max_pct > 0.0f && c->fit_max_pct <= 50.0f && in_range(c->margin, 0.0f, 0.999f) &&
           in_range(c->cover_7_pct, 0.0f, 100.0f) && in_range(c->cover_10_pct, c->cover_7_pct, 100.0f) &&
           c->spread_min > 0.0f && c->spread_min <= 1.0f && c->min_bins >= 10u &&
           c->min_bins <= (uint16_t)IMUQ_MAGCAL_BINS &&
           (c->max_params == 4u || c->max_params == 7u || c->max_params == 10u);
}

static void clear(imuq_magcal_f32_t *s)
{
    unsigned i;
    for (i = 0u; i < (unsigned)((IMUQ_MAGCAL_BINS + 31) / 32); i++) {
        s->filled[i] = 0u;
    }
    for (i = 0u; i < (unsigned)IMUQ_MAGCAL_BINS; i++) {
        s->bin[i][0] = 0.0f;
        s->bin[i][1] = 0.0f;
        s->bin[i][2] = 0.0f;
        s->bin_r[i] = 0.0f;
        s->bin_n[i] = 0u;
    }
    s->lo.x = s->lo.y = s->lo.z = 0.0f;
    s->hi.x = s->hi.y = s->hi.z = 0.0f;
    imuq_mag_model_identity_f32(&s->model);
    imuq_mag_model_identity_f32(&s->cand);
    ell_mom_reset(s->mom);
    s->c0.x = s->c0.y = s->c0.z = 0.0f;
    s->s0 = 1.0f;
    s->model_fit_pct = 0.0f;
    s->sum_cand = 0.0f;
    s->sum_model = 0.0f;
    s->samples = 0u;
    s->rejected = 0u;
    s->solves = 0u;
    s->accepted = 0u;
    s->n_filled = 0u;
    s->changed = 0u;
    s->cursor = 0u;
    s->acc_n = 0u;
    s->phase = PH_IDLE;
    s->try_params = 0u;
    s->model_params = 0u;
    s->model_n = 0u;
}

imuq_status_t imuq_magcal_init_f32(imuq_magcal_f32_t *self, const imuq_magcal_config_f32_t *cfg)
{
    if (self == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    self->ready = 0u;
    if (!cfg_ok(cfg)) {
        return IMUQ_ERR_CONFIG;
    }
    self->cfg = *cfg;
    clear(self);
    self->ready = 1u;
    return IMUQ_OK;
}

imuq_status_t imuq_magcal_reset_f32(imuq_magcal_f32_t *self)
{
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    clear(self);
    return IMUQ_OK;
}

static int model_finite(const imuq_mag_model_f32_t *m)
{
    unsigned i;
    if (!IMUQ_ISFINITE(m->hard_iron.x) || !IMUQ_ISFINITE(m->hard_iron.y) ||
        !IMUQ_ISFINITE(m->hard_iron.z) || !IMUQ_ISFINITE(m->field)) {
        return 0;
    }
    for (i = 0u; i < 9u; i++) {
        if (!IMUQ_ISFINITE(m->soft_inv[i])) {
            return 0;
        }
    }
    return 1;
}

imuq_status_t imuq_magcal_set_model_f32(imuq_magcal_f32_t *self, const imuq_mag_model_f32_t *model,
                                        uint8_t params, float fit_pct)
{
    if (self == NULL || model == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!model_finite(model) || !IMUQ_ISFINITE(fit_pct)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    if ((params != 4u && params != 7u && params != 10u) ||
        !in_range(model->field, self->cfg.field_min_ut, self->cfg.field_max_ut) ||
        !in_range(fit_pct, 0.0f, self->cfg.fit_max_pct)) {
        return IMUQ_ERR_RANGE;
    }
    self->model = *model;
    self->model_params = params;
    self->model_fit_pct = fit_pct;
    self->model_n = (uint16_t)IMUQ_MAGCAL_BINS; /* as if fitted on every bin */
    return IMUQ_OK;
}

static imuq_vec3_f32_t centre(const imuq_magcal_f32_t *s)
{
    imuq_vec3_f32_t c;
    if (s->model_params != 0u) {
        return s->model.hard_iron;
    }
    c.x = 0.5f * (s->lo.x + s->hi.x);
    c.y = 0.5f * (s->lo.y + s->hi.y);
    c.z = 0.5f * (s->lo.z + s->hi.z);
    return c;
}

/* Cube-face bin of direction d: face = 2 axis + (negative), cell from the two other
 * components divided by the largest (gnomonic projection), -1 for d = 0. */
static int bin_of(imuq_vec3_f32_t d)
{
    float ax = IMUQ_FABSF(d.x);
    float ay = IMUQ_FABSF(d.y);
    float az = IMUQ_FABSF(d.z);
    float big;
    float a;
    float b;
    int face;
    int i;
    int j;
    float inv;
    if (ax >= ay && ax >= az) {
        big = d.x;
        a = d.y;
        b = d.z;
        face = 0;
    } else if (ay >= az) {
        big = d.y;
        a = d.z;
        b = d.x;
        face = 2;
    } else {
        big = d.z;
        a = d.x;
        b = d.y;
        face = 4;
    }
    if (!(IMUQ_FABSF(big) > 0.0f)) {
        return -1;
    }
    if (big < 0.0f) {
        face += 1;
    }
    inv = (0.5f * (float)IMUQ_MAGCAL_GRID) / IMUQ_FABSF(big);
    i = (int)(a * inv + 0.5f * (float)IMUQ_MAGCAL_GRID);
    j = (int)(b * inv + 0.5f * (float)IMUQ_MAGCAL_GRID);
    i = (i < 0) ? 0 : ((i >= IMUQ_MAGCAL_GRID) ? IMUQ_MAGCAL_GRID - 1 : i);
    j = (j < 0) ? 0 : ((j >= IMUQ_MAGCAL_GRID) ? IMUQ_MAGCAL_GRID - 1 : j);
    return (face * IMUQ_MAGCAL_GRID + i) * IMUQ_MAGCAL_GRID + j;
}

/* Samples in a bin's mean field strength at the most: a running mean over the last ~8
 * samples of a direction (the radial noise of the bin's point falls by up to sqrt(8)), still
 * following a distortion that changes. */
#define BIN_AVG_MAX 8u

/* Writes sample u (d = u - the centre the bin was chosen with) into bin k. Until the model has
 * all the parameters the configuration allows, the bin keeps the newest sample as it is (the
 * field's shape is not known well enough to average on). Then the bin keeps the newest sample's
 * direction from the model's centre at the running mean of the bin's calibrated field strengths
 * |W^-1 (u - V)|: the noise that moves a fit, the radial one, is averaged, and averaging
 * strengths rather than points does not pull the point inside the field's surface (the mean of
 * points on a curved surface lies inside it). A new model re-expresses the means in its own
 * units (rebase_bins). */
static void bin_put(imuq_magcal_f32_t *s, unsigned k, imuq_vec3_f32_t u, imuq_vec3_f32_t d)
{
    static const float k_inv[BIN_AVG_MAX + 1u] = {0.0f, 1.0f, 0.5f, 1.0f / 3.0f, 0.25f, 0.2f,
                                                  1.0f / 6.0f, 1.0f / 7.0f, 0.125f};
    const float *wi = s->model.soft_inv;
    unsigned n = s->bin_n[k];
    float m0;
    float m1;
    float m2;
    float ru;
    float r;
    float f;
    if (s->model_params < s->cfg.max_params) {
        s->bin[k][0] = u.x;
        s->bin[k][1] = u.y;
        s->bin[k][2] = u.z;
        return;
    }
    m0 = wi[0] * d.x + wi[1] * d.y + wi[2] * d.z;
    m1 = wi[3] * d.x + wi[4] * d.y + wi[5] * d.z;
    m2 = wi[6] * d.x + wi[7] * d.y + wi[8] * d.z;
    ru = IMUQ_SQRTF(m0 * m0 + m1 * m1 + m2 * m2);
    n = (n < BIN_AVG_MAX) ? n + 1u : BIN_AVG_MAX;
    s->bin_n[k] = (uint8_t)n;
    r = s->bin_r[k] + k_inv[n] * (ru - s->bin_r[k]); /* n = 1: r = ru */
    s->bin_r[k] = r;
    f = (ru > 0.0f) ? r / ru : 1.0f;
    s->bin[k][0] = s->model.hard_iron.x + d.x * f;
    s->bin[k][1] = s->model.hard_iron.y + d.y * f;
    s->bin[k][2] = s->model.hard_iron.z + d.z * f;
}

imuq_status_t imuq_magcal_add_f32(imuq_magcal_f32_t *self, imuq_vec3_f32_t raw_ut)
{
    const imuq_vec3_f32_t u = raw_ut;
    float lim;
    float r_min;
    imuq_vec3_f32_t d;
    int k;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (!IMUQ_ISFINITE(u.x) || !IMUQ_ISFINITE(u.y) || !IMUQ_ISFINITE(u.z)) {
        self->rejected++;
        return IMUQ_ERR_NOT_FINITE;
    }
    lim = 8.0f * self->cfg.field_max_ut;
    if (!(IMUQ_FABSF(u.x) <= lim && IMUQ_FABSF(u.y) <= lim && IMUQ_FABSF(u.z) <= lim)) {
        self->rejected++;
        return IMUQ_ERR_RANGE;
    }
    if (self->samples == 0u) {
        self->lo = u;
        self->hi = u;
    } else {
        self->lo.x = (u.x < self->lo.x) ? u.x : self->lo.x;
        self->lo.y = (u.y < self->lo.y) ? u.y : self->lo.y;
        self->lo.z = (u.z < self->lo.z) ? u.z : self->lo.z;
        self->hi.x = (u.x > self->hi.x) ? u.x : self->hi.x;
        self->hi.y = (u.y > self->hi.y) ? u.y : self->hi.y;
        self->hi.z = (u.z > self->hi.z) ? u.z : self->hi.z;
    }
    self->samples++;
    d = imuq_vec3_sub_f32(u, centre(self));
    /* a sample within field_min_ut / 2 of the centre cannot lie on a plausible field sphere:
     * it would only fill bins with noise (a module at rest, before the centre is known) */
    r_min = 0.5f * self->cfg.field_min_ut;
    k = (imuq_vec3_dot_f32(d, d) >= r_min * r_min) ? bin_of(d) : -1;
    if (k >= 0) {
        unsigned w = (unsigned)k >> 5;
        uint32_t bit = (uint32_t)1u << ((unsigned)k & 31u);
        if ((self->filled[w] & bit) == 0u) {
            self->filled[w] |= bit;
            self->n_filled++;
        }
        bin_put(self, (unsigned)k, u, d);
        if (self->changed < 0xFFFFu) {
            self->changed++;
        }
    }
    return IMUQ_OK;
}

static int is_filled(const imuq_magcal_f32_t *s, unsigned k)
{
    return (s->filled[k >> 5] & ((uint32_t)1u << (k & 31u))) != 0u;
}

static imuq_vec3_f32_t bin_vec(const imuq_magcal_f32_t *s, unsigned k)
{
    imuq_vec3_f32_t v;
    v.x = s->bin[k][0];
    v.y = s->bin[k][1];
    v.z = s->bin[k][2];
    return v;
}

static void start_solve(imuq_magcal_f32_t *s)
{
    float r = 0.5f * ((s->hi.x - s->lo.x) + (s->hi.y - s->lo.y) + (s->hi.z - s->lo.z)) / 3.0f;
    if (s->model_params != 0u && s->model.field > 0.0f) {
        r = s->model.field;
    }
    if (!(r > 0.0f)) {
        return;
    }
    s->c0 = centre(s);
    s->s0 = 1.0f / r;
    ell_mom_reset(s->mom);
    s->acc_n = 0u;
    s->cursor = 0u;
    s->changed = 0u;
    s->phase = PH_ACCUM;
}

/* e = (|W^-1 (u - V)|^2 / B^2 - 1) / 2, the first-order relative field error; inv_b2 = 1/B^2 */
static float rel_err(const imuq_mag_model_f32_t *m, float inv_b2, const float *u)
{
    const float *w = m->soft_inv;
    float d0 = u[0] - m->hard_iron.x;
    float d1 = u[1] - m->hard_iron.y;
    float d2 = u[2] - m->hard_iron.z;
    float v0 = w[0] * d0 + w[1] * d1 + w[2] * d2;
    float v1 = w[3] * d0 + w[4] * d1 + w[5] * d2;
    float v2 = w[6] * d0 + w[7] * d1 + w[8] * d2;
    return 0.5f * ((v0 * v0 + v1 * v1 + v2 * v2) * inv_b2 - 1.0f);
}

/* A new model: the bins' mean field strengths were in the old model's calibrated units; each
 * becomes the new model's strength of the bin's point (which sits at the old mean), so the
 * means carry on (96 products of W^-1, once per accepted model). */
static void rebase_bins(imuq_magcal_f32_t *s)
{
    const float *wi = s->model.soft_inv;
    const imuq_vec3_f32_t c = s->model.hard_iron;
    unsigned k;
    for (k = 0u; k < (unsigned)IMUQ_MAGCAL_BINS; k++) {
        if (s->bin_n[k] != 0u) {
            const float dx = s->bin[k][0] - c.x;
            const float dy = s->bin[k][1] - c.y;
            const float dz = s->bin[k][2] - c.z;
            const float m0 = wi[0] * dx + wi[1] * dy + wi[2] * dz;
            const float m1 = wi[3] * dx + wi[4] * dy + wi[5] * dz;
            const float m2 = wi[6] * dx + wi[7] * dy + wi[8] * dz;
            s->bin_r[k] = IMUQ_SQRTF(m0 * m0 + m1 * m1 + m2 * m2);
        }
    }
}

static void decide(imuq_magcal_f32_t *s)
{
    /* residual rms per degree of freedom: a fit with p parameters over n samples absorbs p of
     * the n noise components, so sum / n would favour the larger model by sqrt(1 - p / n) */
    float n = (float)s->acc_n;
    float dof_c = n - (float)s->try_params;
    float dof_m = n - (float)s->model_params;
    float fit_c = 100.0f * IMUQ_SQRTF(s->sum_cand / ((dof_c >= 1.0f) ? dof_c : 1.0f));
    /* the accepted model is judged on the raw rms (it was not fitted to all of these samples),
     * which can only make it look better: replacing it stays conservative */
    float fit_m = 100.0f * IMUQ_SQRTF(s->sum_model / ((n >= 1.0f) ? n : 1.0f));
    float fit_m_dof = 100.0f * IMUQ_SQRTF(s->sum_model / ((dof_m >= 1.0f) ? dof_m : 1.0f));
    int take;
    s->solves++;
    if (s->model_params != 0u && IMUQ_ISFINITE(fit_m_dof)) {
        s->model_fit_pct = fit_m_dof;
    }
    if (!IMUQ_ISFINITE(fit_c) || !(fit_c <= s->cfg.fit_max_pct)) {
        take = 0;
    } else if (s->model_params == 0u ||
               fit_c < (1.0f - s->cfg.margin - 1.0f / IMUQ_SQRTF(2.0f * ((dof_c >= 1.0f) ? dof_c : 1.0f))) * fit_m) {
        /* the first solution, or better by the margin plus the sampling uncertainty of an rms
         * over dof values */
        take = 1;
    } else {
        /* no worse, and better determined: more parameters, or a quarter more samples */
        take = (fit_c <= fit_m) && ((s->try_params > s->model_params) ||
                                    (4u * (unsigned)s->acc_n >= 5u * (unsigned)s->model_n));
    }
    if (take) {
        s->model = s->cand;
        s->model_params = s->try_params;
        s->model_fit_pct = fit_c;
        s->model_n = s->acc_n;
        s->accepted++;
        rebase_bins(s);
    }
    s->phase = PH_IDLE;
}

static void solve_once(imuq_magcal_f32_t *s)
{
    imuq_mag_model_f32_t m;
    float cond = 0.0f;
    imuq_status_t st = ell_solve(s->mom, s->acc_n, s->try_params, s->c0, s->s0, 0.0f, &m, &cond);
    if (st == IMUQ_OK && model_finite(&m) &&
        in_range(m.field, s->cfg.field_min_ut, s->cfg.field_max_ut) && cond <= s->cfg.cond_max) {
        s->cand = m;
        s->cursor = 0u;
        s->acc_n = 0u;
        s->sum_cand = 0.0f;
        s->sum_model = 0.0f;
        s->phase = PH_EVAL;
        return;
    }
    /* fall back to fewer parameters in the next call */
    if (s->try_params == 10u) {
        s->try_params = 7u;
    } else if (s->try_params == 7u) {
        s->try_params = 4u;
    } else {
        s->solves++;
        s->phase = PH_IDLE;
    }
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): the phases of the spread-out solve (accumulate, solve, evaluate) as one state machine
imuq_status_t imuq_magcal_step_f32(imuq_magcal_f32_t *self)
{
    unsigned k;
    unsigned end;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    switch (self->phase) {
    case PH_IDLE:
        if (self->changed > 0u && self->n_filled >= self->cfg.min_bins) {
            start_solve(self);
        }
        break;
    case PH_ACCUM: {
        end = (unsigned)self->cursor + (unsigned)IMUQ_MAGCAL_CHUNK;
        end = (end > (unsigned)IMUQ_MAGCAL_BINS) ? (unsigned)IMUQ_MAGCAL_BINS : end;
        /* cppcheck-suppress knownConditionTrueFalse ; end > cursor while a chunk remains */
        for (k = self->cursor; k < end; k++) {
            if (is_filled(self, k)) {
                ell_mom_add(self->mom, imuq_vec3_scale_f32(imuq_vec3_sub_f32(bin_vec(self, k), self->c0), self->s0));
                self->acc_n++;
            }
        }
        self->cursor = (uint16_t)end;
        if (end >= (unsigned)IMUQ_MAGCAL_BINS) {
            float cover = 100.0f * (float)self->acc_n / (float)IMUQ_MAGCAL_BINS;
            if (ell_spread(self->mom, self->acc_n) < self->cfg.spread_min || self->acc_n < self->cfg.min_bins) {
                self->solves++;
                self->phase = PH_IDLE; /* degenerate: one plane, one direction */
            } else {
                uint8_t p = (cover >= self->cfg.cover_10_pct) ? 10u
                            : ((cover >= self->cfg.cover_7_pct) ? 7u : 4u);
                self->try_params = (p > self->cfg.max_params) ? self->cfg.max_params : p;
                self->phase = PH_SOLVE;
            }
        }
        break;
    }
    case PH_SOLVE:
        solve_once(self);
        break;
    default: { /* PH_EVAL */
        const float ic = 1.0f / (self->cand.field * self->cand.field);
        const float im = (self->model_params != 0u) ? 1.0f / (self->model.field * self->model.field) : 0.0f;
        float sc = self->sum_cand;
        float sm = self->sum_model;
        end = (unsigned)self->cursor + (unsigned)IMUQ_MAGCAL_CHUNK;
        end = (end > (unsigned)IMUQ_MAGCAL_BINS) ? (unsigned)IMUQ_MAGCAL_BINS : end;
        /* cppcheck-suppress knownConditionTrueFalse ; end > cursor while a chunk remains */
        for (k = self->cursor; k < end; k++) {
            if (is_filled(self, k)) {
                float ec = rel_err(&self->cand, ic, self->bin[k]);
                sc += ec * ec;
                if (self->model_params != 0u) {
                    float em = rel_err(&self->model, im, self->bin[k]);
                    sm += em * em;
                }
                self->acc_n++;
            }
        }
        self->sum_cand = sc;
        self->sum_model = sm;
        self->cursor = (uint16_t)end;
        if (end >= (unsigned)IMUQ_MAGCAL_BINS) {
            decide(self);
        }
        break;
    }
    }
    return IMUQ_OK;
}

imuq_status_t imuq_magcal_get_model_f32(const imuq_magcal_f32_t *self, imuq_mag_model_f32_t *out)
{
    if (self == NULL || out == NULL) {
        if (out != NULL) {
            imuq_mag_model_identity_f32(out);
        }
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        imuq_mag_model_identity_f32(out);
        return IMUQ_ERR_NOT_INIT;
    }
    if (self->model_params == 0u) {
        imuq_mag_model_identity_f32(out);
    } else {
        *out = self->model;
    }
    return IMUQ_OK;
}

imuq_status_t imuq_magcal_get_info_f32(const imuq_magcal_f32_t *self, imuq_magcal_info_t *out)
{
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    out->state = IMUQ_MAGCAL_COLLECTING;
    out->params = 0u;
    out->fit_error_pct = 0.0f;
    out->coverage_pct = 0.0f;
    out->field_ut = 0.0f;
    out->samples = 0u;
    out->rejected = 0u;
    out->solves = 0u;
    out->accepted = 0u;
    if (self == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (self->model_params != 0u) {
        out->state = IMUQ_MAGCAL_CALIBRATED;
        out->params = self->model_params;
        out->fit_error_pct = self->model_fit_pct;
        out->field_ut = self->model.field;
    }
    out->coverage_pct = 100.0f * (float)self->n_filled / (float)IMUQ_MAGCAL_BINS;
    out->samples = self->samples;
    out->rejected = self->rejected;
    out->solves = self->solves;
    out->accepted = self->accepted;
    return IMUQ_OK;
}

imuq_status_t imuq_magcal_apply_f32(const imuq_magcal_f32_t *self, imuq_vec3_f32_t raw_ut,
                                    imuq_vec3_f32_t *out)
{
    if (self == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (self->ready != 1u) {
        out->x = 0.0f;
        out->y = 0.0f;
        out->z = 0.0f;
        return IMUQ_ERR_NOT_INIT;
    }
    if (self->model_params == 0u) {
        imuq_mag_model_f32_t id;
        imuq_mag_model_identity_f32(&id);
        return imuq_mag_model_apply_f32(&id, raw_ut, out);
    }
    return imuq_mag_model_apply_f32(&self->model, raw_ut, out);
}
