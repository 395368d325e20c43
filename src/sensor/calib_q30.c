/* Sensor models in fixed point: integer only (calib.h). The float-to-fixed conversions live
 * in calib_conv.c, so a fixed-point firmware links no float code from here. */
#include "imuq/calib.h"

#include <stddef.h>

/* |acc| beyond 2^40 saturates every output format after any left shift allowed here. */
#define CALIB_ACC_CLAMP ((int64_t)1 << 40)

static int32_t clamp_counts(int32_t c)
{
    if (c > IMUQ_CALIB_COUNTS_MAX) {
        return IMUQ_CALIB_COUNTS_MAX;
    }
    if (c < -IMUQ_CALIB_COUNTS_MAX) {
        return -IMUQ_CALIB_COUNTS_MAX;
    }
    return c;
}

static uint8_t sat_bits(int32_t sat, const int32_t u[3])
{
    uint8_t b = 0u;
    if (sat > 0) {
        for (unsigned i = 0u; i < 3u; i++) {
            if (u[i] >= sat || u[i] <= -sat) {
                b = (uint8_t)(b | (1u << i));
            }
        }
    }
    return b;
}

/* out = G (u - b) in a format with frac fraction bits; int64 products, rounded, saturated. */
static imuq_status_t apply_fx(const imuq_calib_q30_t *m, imuq_vec3_i32_t uv, unsigned frac,
                              int32_t out[3], uint8_t *sat)
{
    int32_t u[3];
    int32_t d[3];
    int sh;
    unsigned i;
    uint8_t b;
    u[0] = uv.x;
    u[1] = uv.y;
    u[2] = uv.z;
    b = sat_bits(m->sat_counts, u);
    for (i = 0u; i < 3u; i++) {
        /* |u 2^8| <= 2^28 and |b| <= 2^28 by validation (clamped again here): fits int32 */
        int32_t off = m->offset_counts_q8[i];
        off = (off > (IMUQ_CALIB_COUNTS_MAX << 8)) ? (IMUQ_CALIB_COUNTS_MAX << 8) : off;
        off = (off < -(IMUQ_CALIB_COUNTS_MAX << 8)) ? -(IMUQ_CALIB_COUNTS_MAX << 8) : off;
        d[i] = clamp_counts(u[i]) * 256 - off;
    }
    sh = 38 - (int)frac - (int)m->gain_exp;
    for (i = 0u; i < 3u; i++) {
        int64_t acc = (int64_t)m->gain_q30[(size_t)3u * i] * d[0] + (int64_t)m->gain_q30[(size_t)3u * i + 1u] * d[1] +
                      (int64_t)m->gain_q30[3u * i + 2u] * d[2];
        if (sh > 0) {
            out[i] = imuq_sat_i32(imuq_rshr_i64(acc, (unsigned)sh));
        } else {
            acc = (acc > CALIB_ACC_CLAMP) ? CALIB_ACC_CLAMP : acc;
            acc = (acc < -CALIB_ACC_CLAMP) ? -CALIB_ACC_CLAMP : acc;
            out[i] = imuq_sat_i32(acc * ((int64_t)1 << (unsigned)(-sh < 20 ? -sh : 20)));
        }
    }
    if (sat != NULL) {
        *sat = b;
    }
    return (b != 0u) ? IMUQ_INFO_SATURATED : IMUQ_OK;
}

imuq_status_t imuq_calib_apply_q25(const imuq_calib_q30_t *model, imuq_vec3_i32_t u,
                                   imuq_vec3_q25_t *out, uint8_t *sat)
{
    int32_t v[3];
    imuq_status_t st;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = apply_fx(model, u, IMUQ_RATE_Q25_FRAC, v, sat);
    out->x = v[0];
    out->y = v[1];
    out->z = v[2];
    return st;
}

imuq_status_t imuq_calib_apply_q16(const imuq_calib_q30_t *model, imuq_vec3_i32_t u,
                                   imuq_vec3_q16_t *out, uint8_t *sat)
{
    int32_t v[3];
    imuq_status_t st;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = apply_fx(model, u, IMUQ_Q16_FRAC, v, sat);
    out->x = v[0];
    out->y = v[1];
    out->z = v[2];
    return st;
}

imuq_status_t imuq_mag_model_apply_q30(const imuq_mag_model_q30_t *model, imuq_vec3_q16_t u,
                                       imuq_vec3_q16_t *out)
{
    int32_t d[3];
    int32_t r[3];
    unsigned i;
    if (model == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    d[0] = imuq_sub_sat_i32(u.x, model->hard_iron_q16.x);
    d[1] = imuq_sub_sat_i32(u.y, model->hard_iron_q16.y);
    d[2] = imuq_sub_sat_i32(u.z, model->hard_iron_q16.z);
    for (i = 0u; i < 3u; i++) {
        const imuq_q30_t *w = &model->soft_inv_q30[(size_t)3u * i];
        int64_t acc = (int64_t)w[0] * d[0] + (int64_t)w[1] * d[1] + (int64_t)w[2] * d[2];
        r[i] = imuq_sat_i32(imuq_rshr_i64(acc, IMUQ_Q30_FRAC));
    }
    out->x = r[0];
    out->y = r[1];
    out->z = r[2];
    return IMUQ_OK;
}
