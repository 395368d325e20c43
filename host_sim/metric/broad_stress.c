/* host_sim: stress variants of BROAD trials (see broad_stress.h). */
#include "broad_stress.h"

#include <stdlib.h>
#include <string.h>

#define STRESS_PI 3.14159265358979323846

const char *imuq_stress_name(imuq_stress_variant_t v)
{
    static const char *const names[IMUQ_STRESS_COUNT] = {"base", "r95", "r48", "bias"};
    return ((unsigned)v < (unsigned)IMUQ_STRESS_COUNT) ? names[v] : NULL;
}

static int alloc_rows(imuq_imu_data_t *out, const imuq_imu_data_t *in, size_t n)
{
    out->rows = NULL;
    out->n = 0;
    out->has_mag = in->has_mag;
    out->has_truth = in->has_truth;
    if (n == 0) {
        return -1;
    }
    out->rows = calloc(n, sizeof out->rows[0]);
    if (out->rows == NULL) {
        return -1;
    }
    out->n = n;
    return 0;
}

/* block means of k samples; time, truth and flag of the block's last sample */
static int decimate(const imuq_imu_data_t *in, size_t k, imuq_imu_data_t *out)
{
    const size_t nb = in->n / k;
    size_t b;
    if (alloc_rows(out, in, nb) != 0) {
        return -1;
    }
    for (b = 0; b < nb; ++b) {
        const imuq_imu_row_t *last = &in->rows[b * k + k - 1];
        imuq_imu_row_t *o = &out->rows[b];
        int j;
        *o = *last;
        for (j = 0; j < 3; ++j) {
            double sg = 0.0;
            double sa = 0.0;
            double sm = 0.0;
            size_t i;
            for (i = 0; i < k; ++i) {
                sg += (double)in->rows[b * k + i].gyr[j];
                sa += (double)in->rows[b * k + i].acc[j];
                sm += (double)in->rows[b * k + i].mag[j];
            }
            o->gyr[j] = (float)(sg / (double)k);
            o->acc[j] = (float)(sa / (double)k);
            o->mag[j] = (float)(sm / (double)k);
        }
    }
    return 0;
}

static int start_in_motion(const imuq_imu_data_t *in, imuq_imu_data_t *out)
{
    static const double bias_deg_s[3] = {0.3, -0.5, 0.4};
    size_t i0 = 0;
    size_t i;
    while (i0 < in->n && in->rows[i0].moving == 0) {
        i0++;
    }
    if (i0 >= in->n || alloc_rows(out, in, in->n - i0) != 0) {
        return -1;
    }
    for (i = 0; i < out->n; ++i) {
        imuq_imu_row_t *o = &out->rows[i];
        int j;
        *o = in->rows[i0 + i];
        o->t = in->rows[i0 + i].t - in->rows[i0].t;
        for (j = 0; j < 3; ++j) {
            o->gyr[j] = (float)((double)o->gyr[j] + bias_deg_s[j] * (STRESS_PI / 180.0));
        }
    }
    return 0;
}

int imuq_stress_make(const imuq_imu_data_t *in, imuq_stress_variant_t v, imuq_imu_data_t *out)
{
    int rc = -1;
    out->rows = NULL;
    out->n = 0;
    switch (v) {
    case IMUQ_STRESS_BASE:
        if (alloc_rows(out, in, in->n) == 0) {
            memcpy(out->rows, in->rows, in->n * sizeof in->rows[0]);
            rc = 0;
        }
        break;
    case IMUQ_STRESS_R95:
        rc = decimate(in, 3, out);
        break;
    case IMUQ_STRESS_R48:
        rc = decimate(in, 6, out);
        break;
    case IMUQ_STRESS_BIAS:
        rc = start_in_motion(in, out);
        break;
    default:
        break;
    }
    if (rc != 0) {
        free(out->rows);
        out->rows = NULL;
        out->n = 0;
    }
    return rc;
}
