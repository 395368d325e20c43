/* Float-to-fixed conversion of the sensor models (start-up code; float, no double). */
#include "imuq/calib.h"

#include <stddef.h>

#include "../math/imuq_math.h"

/* round(x) for |x| < 2^31 - 64, as int32 (no libm lroundf). */
static int32_t round_i32(float x)
{
    return (int32_t)((x >= 0.0f) ? (x + 0.5f) : (x - 0.5f));
}

static void zero_q30(imuq_calib_q30_t *out, int32_t sat)
{
    unsigned i;
    for (i = 0u; i < 3u; i++) {
        out->offset_counts_q8[i] = 0;
    }
    for (i = 0u; i < 9u; i++) {
        out->gain_q30[i] = 0;
    }
    out->gain_exp = 0;
    out->sat_counts = sat;
}

imuq_status_t imuq_calib_to_q30(const imuq_calib_f32_t *model, imuq_calib_q30_t *out)
{
    float g[9];
    float off[3];
    float gmax = 0.0f;
    float scale;
    int e = 0;
    unsigned i;
    unsigned j;
    imuq_status_t st;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_calib_check_f32(model);
    zero_q30(out, (st == IMUQ_OK) ? model->sat_counts : 0);
    if (st != IMUQ_OK) {
        return st;
    }
    off[0] = model->offset_counts.x;
    off[1] = model->offset_counts.y;
    off[2] = model->offset_counts.z;
    for (i = 0u; i < 3u; i++) {
        if (!(IMUQ_FABSF(off[i]) <= (float)IMUQ_CALIB_COUNTS_MAX)) {
            return IMUQ_ERR_RANGE;
        }
    }
    for (i = 0u; i < 3u; i++) {
        const float s[3] = { model->scale.x, model->scale.y, model->scale.z };
        for (j = 0u; j < 3u; j++) {
            g[3u * i + j] = model->misalign[3u * i + j] * s[j];
            gmax = (IMUQ_FABSF(g[3u * i + j]) > gmax) ? IMUQ_FABSF(g[3u * i + j]) : gmax;
        }
    }
    if (!IMUQ_ISFINITE(gmax) || !(gmax > 0.0f)) {
        return IMUQ_ERR_RANGE;
    }
    /* gmax 2^-e in [0.5, 1) */
    scale = 1.0f;
    while (gmax * scale >= 1.0f && e < 21) {
        scale *= 0.5f;
        e++;
    }
    while (gmax * scale < 0.5f && e > -61) {
        scale *= 2.0f;
        e--;
    }
    if (e > 20 || e < -60) {
        return IMUQ_ERR_RANGE;
    }
    for (i = 0u; i < 9u; i++) {
        out->gain_q30[i] = round_i32(g[i] * scale * 1073741824.0f);
    }
    for (i = 0u; i < 3u; i++) {
        out->offset_counts_q8[i] = round_i32(off[i] * 256.0f);
    }
    out->gain_exp = (int8_t)e;
    return IMUQ_OK;
}

imuq_status_t imuq_mag_model_to_q30(const imuq_mag_model_f32_t *model, imuq_mag_model_q30_t *out)
{
    const float lim_w = 2.0f - 1.0f / 1073741824.0f * 128.0f;
    const float lim_v = 32767.0f;
    float v[3];
    unsigned i;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    out->hard_iron_q16.x = 0;
    out->hard_iron_q16.y = 0;
    out->hard_iron_q16.z = 0;
    for (i = 0u; i < 9u; i++) {
        out->soft_inv_q30[i] = (i % 4u == 0u) ? IMUQ_Q30_ONE : 0;
    }
    v[0] = model->hard_iron.x;
    v[1] = model->hard_iron.y;
    v[2] = model->hard_iron.z;
    for (i = 0u; i < 3u; i++) {
        if (!IMUQ_ISFINITE(v[i])) {
            return IMUQ_ERR_NOT_FINITE;
        }
    }
    for (i = 0u; i < 9u; i++) {
        if (!IMUQ_ISFINITE(model->soft_inv[i])) {
            return IMUQ_ERR_NOT_FINITE;
        }
    }
    for (i = 0u; i < 3u; i++) {
        if (!(IMUQ_FABSF(v[i]) <= lim_v)) {
            return IMUQ_ERR_RANGE;
        }
    }
    for (i = 0u; i < 9u; i++) {
        if (!(model->soft_inv[i] < lim_w && model->soft_inv[i] >= -2.0f)) {
            return IMUQ_ERR_RANGE;
        }
    }
    for (i = 0u; i < 9u; i++) {
        float w = model->soft_inv[i] * 1073741824.0f;
        out->soft_inv_q30[i] = (w >= 2147483520.0f) ? INT32_MAX : round_i32(w);
    }
    out->hard_iron_q16.x = round_i32(v[0] * 65536.0f);
    out->hard_iron_q16.y = round_i32(v[1] * 65536.0f);
    out->hard_iron_q16.z = round_i32(v[2] * 65536.0f);
    return IMUQ_OK;
}
