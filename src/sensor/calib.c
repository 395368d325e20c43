/* Sensor models in float32, the accelerometer fit and the gyro offset (see calib.h). */
#include "imuq/calib.h"

#include <stddef.h>

#include "../math/imuq_math.h"
#include "ellipsoid.h"

static void identity9(float *m)
{
    unsigned i;
    for (i = 0u; i < 9u; i++) {
        m[i] = (i % 4u == 0u) ? 1.0f : 0.0f;
    }
}

static int finite3(imuq_vec3_f32_t v)
{
    return IMUQ_ISFINITE(v.x) && IMUQ_ISFINITE(v.y) && IMUQ_ISFINITE(v.z);
}

static void set_ideal(imuq_calib_f32_t *out, float s, int32_t sat)
{
    out->offset_counts.x = 0.0f;
    out->offset_counts.y = 0.0f;
    out->offset_counts.z = 0.0f;
    out->scale.x = s;
    out->scale.y = s;
    out->scale.z = s;
    identity9(out->misalign);
    out->sat_counts = sat;
}

imuq_status_t imuq_calib_init_f32(imuq_calib_f32_t *out, float scale_per_count, int32_t sat_counts)
{
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!IMUQ_ISFINITE(scale_per_count) || !(IMUQ_FABSF(scale_per_count) > 0.0f) || sat_counts < 0) {
        set_ideal(out, 1.0f, 0);
        return IMUQ_ERR_RANGE;
    }
    set_ideal(out, scale_per_count, sat_counts);
    return IMUQ_OK;
}

imuq_status_t imuq_calib_check_f32(const imuq_calib_f32_t *m)
{
    unsigned i;
    if (m == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!finite3(m->offset_counts) || !finite3(m->scale)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    for (i = 0u; i < 9u; i++) {
        if (!IMUQ_ISFINITE(m->misalign[i])) {
            return IMUQ_ERR_NOT_FINITE;
        }
    }
    if (!(IMUQ_FABSF(m->scale.x) > 0.0f) || !(IMUQ_FABSF(m->scale.y) > 0.0f) ||
        !(IMUQ_FABSF(m->scale.z) > 0.0f) || m->sat_counts < 0) {
        return IMUQ_ERR_RANGE;
    }
    return IMUQ_OK;
}

static imuq_vec3_f32_t model_f32(const imuq_calib_f32_t *m, imuq_vec3_f32_t u)
{
    float d0 = (u.x - m->offset_counts.x) * m->scale.x;
    float d1 = (u.y - m->offset_counts.y) * m->scale.y;
    float d2 = (u.z - m->offset_counts.z) * m->scale.z;
    const float *a = m->misalign;
    imuq_vec3_f32_t v;
    v.x = a[0] * d0 + a[1] * d1 + a[2] * d2;
    v.y = a[3] * d0 + a[4] * d1 + a[5] * d2;
    v.z = a[6] * d0 + a[7] * d1 + a[8] * d2;
    return v;
}

static uint8_t sat_bits(int32_t sat, imuq_vec3_i32_t u)
{
    uint8_t b = 0u;
    if (sat > 0) {
        if (u.x >= sat || u.x <= -sat) {
            b |= IMUQ_CALIB_SAT_X;
        }
        if (u.y >= sat || u.y <= -sat) {
            b |= IMUQ_CALIB_SAT_Y;
        }
        if (u.z >= sat || u.z <= -sat) {
            b |= IMUQ_CALIB_SAT_Z;
        }
    }
    return b;
}

imuq_status_t imuq_calib_apply_f32(const imuq_calib_f32_t *model, imuq_vec3_i32_t u,
                                   imuq_vec3_f32_t *out, uint8_t *sat)
{
    imuq_vec3_f32_t uf;
    uint8_t b;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    uf.x = (float)u.x;
    uf.y = (float)u.y;
    uf.z = (float)u.z;
    *out = model_f32(model, uf);
    b = sat_bits(model->sat_counts, u);
    if (sat != NULL) {
        *sat = b;
    }
    return (b != 0u) ? IMUQ_INFO_SATURATED : IMUQ_OK;
}

imuq_status_t imuq_calib_apply_vec3_f32(const imuq_calib_f32_t *model, imuq_vec3_f32_t u,
                                        imuq_vec3_f32_t *out)
{
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!finite3(u)) {
        out->x = 0.0f;
        out->y = 0.0f;
        out->z = 0.0f;
        return IMUQ_ERR_NOT_FINITE;
    }
    *out = model_f32(model, u);
    return IMUQ_OK;
}

void imuq_mag_model_identity_f32(imuq_mag_model_f32_t *out)
{
    if (out == NULL) {
        return;
    }
    out->hard_iron.x = 0.0f;
    out->hard_iron.y = 0.0f;
    out->hard_iron.z = 0.0f;
    identity9(out->soft_inv);
    out->field = 0.0f;
}

imuq_status_t imuq_mag_model_apply_f32(const imuq_mag_model_f32_t *model, imuq_vec3_f32_t u,
                                       imuq_vec3_f32_t *out)
{
    float d0;
    float d1;
    float d2;
    const float *w;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!finite3(u)) {
        out->x = 0.0f;
        out->y = 0.0f;
        out->z = 0.0f;
        return IMUQ_ERR_NOT_FINITE;
    }
    w = model->soft_inv;
    d0 = u.x - model->hard_iron.x;
    d1 = u.y - model->hard_iron.y;
    d2 = u.z - model->hard_iron.z;
    out->x = w[0] * d0 + w[1] * d1 + w[2] * d2;
    out->y = w[3] * d0 + w[4] * d1 + w[5] * d2;
    out->z = w[6] * d0 + w[7] * d1 + w[8] * d2;
    return IMUQ_OK;
}

imuq_status_t imuq_calib_acc_fit_f32(const imuq_vec3_f32_t *acc_mean, unsigned n, float gravity,
                                     imuq_calib_f32_t *out)
{
    float mom[ELL_MOM];
    imuq_vec3_f32_t c0 = { 0.0f, 0.0f, 0.0f };
    imuq_mag_model_f32_t fit;
    float r2 = 0.0f;
    float s0;
    float cond;
    unsigned i;
    unsigned j;
    imuq_status_t st;
    if (acc_mean == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    set_ideal(out, 1.0f, 0);
    if (n < 6u || !IMUQ_ISFINITE(gravity) || !(gravity > 0.0f)) {
        return IMUQ_ERR_RANGE;
    }
    for (i = 0u; i < n; i++) {
        if (!finite3(acc_mean[i])) {
            return IMUQ_ERR_NOT_FINITE;
        }
        c0.x += acc_mean[i].x;
        c0.y += acc_mean[i].y;
        c0.z += acc_mean[i].z;
    }
    c0.x /= (float)n;
    c0.y /= (float)n;
    c0.z /= (float)n;
    for (i = 0u; i < n; i++) {
        imuq_vec3_f32_t d = imuq_vec3_sub_f32(acc_mean[i], c0);
        r2 += imuq_vec3_dot_f32(d, d);
    }
    r2 /= (float)n;
    if (!(r2 > 0.0f) || !IMUQ_ISFINITE(r2)) {
        return IMUQ_ERR_DEGENERATE;
    }
    s0 = 1.0f / IMUQ_SQRTF(r2);
    ell_mom_reset(mom);
    for (i = 0u; i < n; i++) {
        ell_mom_add(mom, imuq_vec3_scale_f32(imuq_vec3_sub_f32(acc_mean[i], c0), s0));
    }
    if (ell_spread(mom, n) < 1e-3f) {
        return IMUQ_ERR_DEGENERATE;
    }
    st = ell_solve(mom, n, (n >= 9u) ? 10u : 7u, c0, s0, gravity, &fit, &cond);
    if (st != IMUQ_OK) {
        return IMUQ_ERR_DEGENERATE;
    }
    /* W^-1 = M diag(s): s = diagonal, M = W^-1 diag(1/s) (unit diagonal) */
    out->offset_counts = fit.hard_iron;
    out->scale.x = fit.soft_inv[0];
    out->scale.y = fit.soft_inv[4];
    out->scale.z = fit.soft_inv[8];
    for (i = 0u; i < 3u; i++) {
        for (j = 0u; j < 3u; j++) {
            out->misalign[3u * i + j] = (i == j) ? 1.0f : fit.soft_inv[(size_t)3u * i + j] / fit.soft_inv[(size_t)4u * j];
        }
    }
    return IMUQ_OK;
}

imuq_status_t imuq_calib_gyro_offset_f32(const imuq_vec3_f32_t *gyr_mean, unsigned n,
                                         imuq_vec3_f32_t *out)
{
    imuq_vec3_f32_t s = { 0.0f, 0.0f, 0.0f };
    unsigned i;
    if (gyr_mean == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    out->x = 0.0f;
    out->y = 0.0f;
    out->z = 0.0f;
    if (n == 0u) {
        return IMUQ_ERR_RANGE;
    }
    for (i = 0u; i < n; i++) {
        if (!finite3(gyr_mean[i])) {
            return IMUQ_ERR_NOT_FINITE;
        }
    }
    for (i = 0u; i < n; i++) { /* scaled before the sum: no overflow for any finite mean */
        s = imuq_vec3_add_f32(s, imuq_vec3_scale_f32(gyr_mean[i], 1.0f / (float)n));
    }
    *out = s;
    return IMUQ_OK;
}
