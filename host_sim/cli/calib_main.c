/* imuq-calib: calibrations from a recording (issue 16).
 *
 *   imuq-calib --in FILE.csv [--gravity G] [--rest-s S] [--json OUT.json]
 *
 * Reads a replay CSV (t,gx,gy,gz,ax,ay,az[,mx,my,mz], s, rad/s, m/s^2, uT) and computes:
 * - rest windows: stretches of at least --rest-s seconds (default 1) with |gyro| < 0.1 rad/s
 *   and every accelerometer axis within 0.3 m/s^2 of the window start; consecutive windows in
 *   the same orientation (mean acceleration within 10 degrees) are merged into one;
 * - the gyro offset (imuq_calib_gyro_offset_f32 over the rest windows);
 * - the accelerometer model (imuq_calib_acc_fit_f32) when there are >= 6 orientations;
 * - the magnetometer model: every sample through the online calibrator (magcal.h), with the
 *   solver run to completion after each one, so the result is what the device would reach.
 * Prints a C initialiser of each model and a JSON object (stdout, or --json FILE, the format
 * imuq-replay --mag-cal FILE reads). Exit status 0, 1 (nothing could be computed), 2 (usage). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/imu_csv.h"
#include "imuq/calib.h"
#include "imuq/magcal.h"

#define MAX_WIN 64

typedef struct {
    imuq_vec3_f32_t acc_mean[MAX_WIN];
    imuq_vec3_f32_t gyr_mean[MAX_WIN];
    double dur[MAX_WIN];
    unsigned n;
} windows_t;

static void usage(FILE *f)
{
    (void)fprintf(f, "usage: imuq-calib --in FILE.csv [--gravity G] [--rest-s S] [--json OUT.json]\n"
                     "  --in FILE     recording t,gx,gy,gz,ax,ay,az[,mx,my,mz] (s, rad/s, m/s^2, uT)\n"
                     "  --gravity G   local gravity in m/s^2 (default 9.80665)\n"
                     "  --rest-s S    shortest rest window in s (default 1)\n"
                     "  --json FILE   write the JSON there instead of stdout\n");
}

static double angle_deg(imuq_vec3_f32_t a, imuq_vec3_f32_t b)
{
    double d = (double)imuq_vec3_dot_f32(a, b);
    double n = (double)imuq_vec3_norm_f32(a) * (double)imuq_vec3_norm_f32(b);
    if (n <= 0.0) {
        return 180.0;
    }
    d /= n;
    d = (d > 1.0) ? 1.0 : ((d < -1.0) ? -1.0 : d);
    return acos(d) * 57.29577951308232;
}

static void add_window(windows_t *w, const imuq_imu_data_t *d, size_t a, size_t b)
{
    double sa[3] = { 0.0, 0.0, 0.0 };
    double sg[3] = { 0.0, 0.0, 0.0 };
    size_t k;
    int j;
    imuq_vec3_f32_t am;
    imuq_vec3_f32_t gm;
    double n = (double)(b - a);
    double dur = d->rows[b - 1].t - d->rows[a].t;
    for (k = a; k < b; ++k) {
        for (j = 0; j < 3; ++j) {
            sa[j] += (double)d->rows[k].acc[j];
            sg[j] += (double)d->rows[k].gyr[j];
        }
    }
    am.x = (float)(sa[0] / n);
    am.y = (float)(sa[1] / n);
    am.z = (float)(sa[2] / n);
    gm.x = (float)(sg[0] / n);
    gm.y = (float)(sg[1] / n);
    gm.z = (float)(sg[2] / n);
    if (w->n > 0 && angle_deg(w->acc_mean[w->n - 1], am) < 10.0) { /* same orientation: merge */
        double t0 = w->dur[w->n - 1];
        double t1 = dur;
        double f0 = t0 / (t0 + t1);
        double f1 = t1 / (t0 + t1);
        imuq_vec3_f32_t *pa = &w->acc_mean[w->n - 1];
        imuq_vec3_f32_t *pg = &w->gyr_mean[w->n - 1];
        pa->x = (float)(f0 * (double)pa->x + f1 * (double)am.x);
        pa->y = (float)(f0 * (double)pa->y + f1 * (double)am.y);
        pa->z = (float)(f0 * (double)pa->z + f1 * (double)am.z);
        pg->x = (float)(f0 * (double)pg->x + f1 * (double)gm.x);
        pg->y = (float)(f0 * (double)pg->y + f1 * (double)gm.y);
        pg->z = (float)(f0 * (double)pg->z + f1 * (double)gm.z);
        w->dur[w->n - 1] = t0 + t1;
        return;
    }
    if (w->n < MAX_WIN) {
        w->acc_mean[w->n] = am;
        w->gyr_mean[w->n] = gm;
        w->dur[w->n] = dur;
        w->n++;
    }
}

static int still(const imuq_imu_row_t *r, const imuq_imu_row_t *ref)
{
    double g = sqrt((double)(r->gyr[0] * r->gyr[0] + r->gyr[1] * r->gyr[1] + r->gyr[2] * r->gyr[2]));
    int j;
    if (g >= 0.1) {
        return 0;
    }
    for (j = 0; j < 3; ++j) {
        if (fabs((double)r->acc[j] - (double)ref->acc[j]) >= 0.3) {
            return 0;
        }
    }
    return 1;
}

static void find_windows(const imuq_imu_data_t *d, double rest_s, windows_t *w)
{
    size_t a = 0;
    w->n = 0;
    while (a < d->n) {
        size_t b = a + 1;
        while (b < d->n && still(&d->rows[b], &d->rows[a])) {
            ++b;
        }
        if (b - a > 1 && d->rows[b - 1].t - d->rows[a].t >= rest_s) {
            add_window(w, d, a, b);
        }
        a = b;
    }
}

static void print_vec_c(FILE *f, const char *name, imuq_vec3_f32_t v)
{
    (void)fprintf(f, "    .%s = { %.7gf, %.7gf, %.7gf },\n", name, (double)v.x, (double)v.y, (double)v.z);
}

static void print_mat_c(FILE *f, const char *name, const float *m)
{
    int i;
    (void)fprintf(f, "    .%s = {", name);
    for (i = 0; i < 9; ++i) {
        (void)fprintf(f, " %.7gf%s", (double)m[i], (i < 8) ? "," : " },\n");
    }
}

static void print_mat_json(FILE *f, const char *name, const float *m, int n, const char *tail)
{
    int i;
    (void)fprintf(f, "\"%s\": [", name);
    for (i = 0; i < n; ++i) {
        (void)fprintf(f, "%.7g%s", (double)m[i], (i < n - 1) ? ", " : "]");
    }
    (void)fprintf(f, "%s", tail);
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity): option parsing and the three calibrations of one command-line tool
int main(int argc, char **argv)
{
    const char *in = NULL;
    const char *json = NULL;
    double gravity = 9.80665;
    double rest_s = 1.0;
    imuq_imu_data_t d;
    char err[IMUQ_CSV_ERR_LEN + 64];
    windows_t w;
    imuq_vec3_f32_t gyr_off = { 0.0f, 0.0f, 0.0f };
    imuq_calib_f32_t acc;
    imuq_status_t acc_st = IMUQ_ERR_RANGE;
    imuq_status_t gyr_st = IMUQ_ERR_RANGE;
    static imuq_magcal_f32_t cal;
    imuq_magcal_info_t info;
    imuq_mag_model_f32_t mag;
    FILE *fj = stdout;
    int i;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (i + 1 < argc && strcmp(argv[i], "--in") == 0) {
            in = argv[++i];
        } else if (i + 1 < argc && strcmp(argv[i], "--json") == 0) {
            json = argv[++i];
        } else if (i + 1 < argc && strcmp(argv[i], "--gravity") == 0) {
            gravity = strtod(argv[++i], NULL);
        } else if (i + 1 < argc && strcmp(argv[i], "--rest-s") == 0) {
            rest_s = strtod(argv[++i], NULL);
        } else {
            (void)fprintf(stderr, "imuq-calib: unknown option or missing value '%s' (see --help)\n", argv[i]);
            return 2;
        }
    }
    if (in == NULL || !(gravity > 0.0) || !(rest_s > 0.0)) {
        usage(stderr);
        return 2;
    }
    if (imuq_imu_csv_load(in, &d, err, sizeof err) != 0) {
        (void)fprintf(stderr, "imuq-calib: %s\n", err);
        return 2;
    }
    find_windows(&d, rest_s, &w);
    (void)imuq_calib_init_f32(&acc, 1.0f, 0);
    if (w.n > 0) {
        gyr_st = imuq_calib_gyro_offset_f32(w.gyr_mean, w.n, &gyr_off);
    }
    if (w.n >= 6) {
        acc_st = imuq_calib_acc_fit_f32(w.acc_mean, w.n, (float)gravity, &acc);
    }
    (void)imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32);
    if (d.has_mag) {
        for (size_t k = 0; k < d.n; ++k) {
            imuq_vec3_f32_t u;
            unsigned s;
            u.x = d.rows[k].mag[0];
            u.y = d.rows[k].mag[1];
            u.z = d.rows[k].mag[2];
            (void)imuq_magcal_add_f32(&cal, u);
            for (s = 0; s < 4u * (unsigned)IMUQ_MAGCAL_BINS / IMUQ_MAGCAL_CHUNK; ++s) {
                if (cal.phase == 0u && cal.changed == 0u) {
                    break; /* idle */
                }
                (void)imuq_magcal_step_f32(&cal);
            }
        }
    }
    (void)imuq_magcal_get_info_f32(&cal, &info);
    (void)imuq_magcal_get_model_f32(&cal, &mag);
    (void)fprintf(stdout, "/* imuq-calib %s: %u rest orientation(s), %zu samples */\n", in, w.n, d.n);
    (void)fprintf(stdout, "/* gyro offset (rad/s): %s */\nstatic const imuq_vec3_f32_t gyro_offset = { %.7gf, %.7gf, %.7gf };\n",
                  imuq_status_str(gyr_st), (double)gyr_off.x, (double)gyr_off.y, (double)gyr_off.z);
    (void)fprintf(stdout, "/* accelerometer (m/s^2 in, m/s^2 out): %s */\nstatic const imuq_calib_f32_t acc_model = {\n",
                  imuq_status_str(acc_st));
    print_vec_c(stdout, "offset_counts", acc.offset_counts);
    print_vec_c(stdout, "scale", acc.scale);
    print_mat_c(stdout, "misalign", acc.misalign);
    (void)fprintf(stdout, "    .sat_counts = 0,\n};\n");
    (void)fprintf(stdout, "/* magnetometer (uT): %s, %u parameters, fit error %.2f %%, coverage %.0f %% */\n"
                          "static const imuq_mag_model_f32_t mag_model = {\n",
                  (info.state == IMUQ_MAGCAL_CALIBRATED) ? "calibrated" : "keep rotating (not calibrated)",
                  info.params, (double)info.fit_error_pct, (double)info.coverage_pct);
    print_vec_c(stdout, "hard_iron", mag.hard_iron);
    print_mat_c(stdout, "soft_inv", mag.soft_inv);
    (void)fprintf(stdout, "    .field = %.7gf,\n};\n", (double)mag.field);
    if (json != NULL) {
        fj = fopen(json, "w");
        if (fj == NULL) {
            (void)fprintf(stderr, "imuq-calib: cannot write %s\n", json);
            imuq_imu_data_free(&d);
            return 1;
        }
    }
    {
        float v[3];
        (void)fprintf(fj, "{\n  \"gyro\": {\"status\": \"%s\", ", imuq_status_str(gyr_st));
        v[0] = gyr_off.x;
        v[1] = gyr_off.y;
        v[2] = gyr_off.z;
        print_mat_json(fj, "offset_rad_s", v, 3, "},\n");
        (void)fprintf(fj, "  \"acc\": {\"status\": \"%s\", ", imuq_status_str(acc_st));
        v[0] = acc.offset_counts.x;
        v[1] = acc.offset_counts.y;
        v[2] = acc.offset_counts.z;
        print_mat_json(fj, "offset", v, 3, ", ");
        v[0] = acc.scale.x;
        v[1] = acc.scale.y;
        v[2] = acc.scale.z;
        print_mat_json(fj, "scale", v, 3, ", ");
        print_mat_json(fj, "misalign", acc.misalign, 9, "},\n");
        (void)fprintf(fj, "  \"mag\": {\"calibrated\": %s, \"params\": %u, \"fit_error_pct\": %.3f, \"coverage_pct\": %.1f, \"field_ut\": %.3f, ",
                      (info.state == IMUQ_MAGCAL_CALIBRATED) ? "true" : "false", info.params,
                      (double)info.fit_error_pct, (double)info.coverage_pct, (double)mag.field);
        v[0] = mag.hard_iron.x;
        v[1] = mag.hard_iron.y;
        v[2] = mag.hard_iron.z;
        print_mat_json(fj, "hard_iron_ut", v, 3, ", ");
        print_mat_json(fj, "soft_inv", mag.soft_inv, 9, "}\n}\n");
    }
    if (fj != stdout) {
        (void)fclose(fj);
    }
    imuq_imu_data_free(&d);
    return (gyr_st == IMUQ_OK || acc_st == IMUQ_OK || info.state == IMUQ_MAGCAL_CALIBRATED) ? 0 : 1;
}
