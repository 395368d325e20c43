/* host_sim: BROAD error metric (see broad_metric.h). */
#include "metric/broad_metric.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG (180.0 / 3.14159265358979323846)

static void qnorm(const double *q, double out[4])
{
    const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    int i;
    for (i = 0; i < 4; ++i) {
        out[i] = q[i] / n;
    }
}

/* e = normalise(a (x) conj(b)) for unit a, b */
static void error_quat(const double *est, const double *tru, double e[4])
{
    double a[4];
    double b[4];
    double r[4];
    qnorm(est, a);
    qnorm(tru, b);
    b[1] = -b[1];
    b[2] = -b[2];
    b[3] = -b[3];
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    qnorm(r, e);
}

void imuq_broad_error_angles(const double e[4], double *total, double *heading, double *incl)
{
    const double w = fabs(e[0]);
    const double z = fabs(e[3]);
    const double xy = hypot(e[1], e[2]);
    *total = 2.0 * atan2(hypot(xy, z), w);
    *heading = 2.0 * atan2(z, w);
    *incl = 2.0 * atan2(xy, hypot(w, z));
}

static int finite4(const double *q)
{
    return isfinite(q[0]) && isfinite(q[1]) && isfinite(q[2]) && isfinite(q[3]);
}

int imuq_broad_score(const double *q_est, const double *q_true, const int *moving, size_t n,
                     bool align_heading, imuq_broad_result_t *out)
{
    size_t i;
    size_t m = 0;
    double sww = 0.0;
    double swz = 0.0;
    double szz = 0.0;
    double c = 1.0;
    double s = 0.0;
    double delta = 0.0;
    double st = 0.0;
    double sh = 0.0;
    double si = 0.0;
    memset(out, 0, sizeof *out);
    /* pass 1: validity and the heading-offset normal equations */
    for (i = 0; i < n; ++i) {
        const double *qe = q_est + 4 * i;
        double e[4];
        if (!moving[i] || !finite4(q_true + 4 * i)) {
            continue;
        }
        if (!finite4(qe) || sqrt(qe[0] * qe[0] + qe[1] * qe[1] + qe[2] * qe[2] + qe[3] * qe[3]) <= 1e-6) {
            return -1;
        }
        error_quat(qe, q_true + 4 * i, e);
        sww += e[0] * e[0];
        swz += e[0] * e[3];
        szz += e[3] * e[3];
        m++;
    }
    if (m == 0) {
        return -1;
    }
    if (align_heading) {
        /* principal eigenvector (c, s) of [[sww, -swz], [-swz, szz]] */
        const double phi = 0.5 * atan2(-2.0 * swz, sww - szz);
        c = cos(phi);
        s = sin(phi);
        if (c < 0.0) {
            c = -c;
            s = -s;
        }
        delta = 2.0 * atan2(s, c);
    }
    for (i = 0; i < n; ++i) {
        double e[4];
        double tt;
        double hh;
        double ii;
        if (!moving[i] || !finite4(q_true + 4 * i)) {
            continue;
        }
        error_quat(q_est + 4 * i, q_true + 4 * i, e);
        if (align_heading) { /* (c, 0, 0, s) (x) e */
            double r[4];
            r[0] = c * e[0] - s * e[3];
            r[1] = c * e[1] - s * e[2];
            r[2] = c * e[2] + s * e[1];
            r[3] = c * e[3] + s * e[0];
            memcpy(e, r, sizeof e);
        }
        imuq_broad_error_angles(e, &tt, &hh, &ii);
        st += tt * tt;
        sh += hh * hh;
        si += ii * ii;
    }
    out->total_rmse_deg = sqrt(st / (double)m) * DEG;
    out->heading_rmse_deg = sqrt(sh / (double)m) * DEG;
    out->inclination_rmse_deg = sqrt(si / (double)m) * DEG;
    out->heading_offset_deg = -delta * DEG;
    out->n_scored = m;
    return 0;
}
