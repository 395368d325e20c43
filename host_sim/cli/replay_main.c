/* imuq-replay: runs an imuq filter over a recorded IMU CSV and writes the estimate, one row per
 * input row; optionally scores it with the BROAD metric. See usage() and docs/filter.md.
 *
 * Exit status: 0 success; 2 usage error or malformed input (the message names the line);
 * 1 other failures (I/O, filter creation). The output file is written to a temporary name
 * and renamed when complete, so a failed run never leaves a file that looks complete. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "imuq/magcal.h"
#include "metric/broad_metric.h"
#include "sim/filter_adapter.h"
#include "sim/imu_csv.h"
#include "sim/mag_distort.h"
#include "sim/viewer.h"

static void usage(FILE *f)
{
    const imuq_filter_adapter_t *const *a;
    (void)fprintf(f,
                  "usage: imuq-replay --in FILE.csv --out EST.csv [--filter NAME] [--beta B] [--zeta Z]\n"
                  "                   [--6d] [--earth enu|ned|nwu] [--rate HZ] [--score] [--align-heading]\n"
                  "                   [--html FILE]\n"
                  "  --in FILE      input CSV with header: t,gx,gy,gz,ax,ay,az[,mx,my,mz][,qw,qx,qy,qz,moving]\n"
                  "                 (s, rad/s, m/s^2, uT; other columns ignored); '-' reads stdin\n"
                  "  --out FILE     estimate CSV t,qw,qx,qy,qz (sensor -> earth); '-' writes stdout\n"
                  "  --filter NAME  filter (default madgwick):\n");
    for (a = imuq_filter_list(); *a != NULL; ++a) {
        (void)fprintf(f, "                   %-15s %s\n", (*a)->name, (*a)->description);
    }
    (void)fprintf(f,
                  "  --beta B       gain in rad/s (filter default if absent)\n"
                  "  --zeta Z       gyro-bias gain in rad/s^2 (filter default if absent)\n"
                  "  --6d           ignore the magnetometer (IMU mode)\n"
                  "  --earth FRAME  earth frame of the output (default enu, as BROAD)\n"
                  "  --rate HZ      fixed sample rate: dt = 1/HZ instead of differences of t\n"
                  "  --score        print total_rmse_deg=... heading_rmse_deg=... inclination_rmse_deg=...\n"
                  "                 (BROAD metric; needs the truth columns and --earth enu)\n"
                  "  --align-heading  with --score: remove one constant heading offset first\n"
                  "  --mag-distort  distort the magnetometer first (issue 16 experiment): hard iron\n"
                  "                 (20, -35, 10) uT, soft-iron scales (1.15, 0.90, 1.05) under a 20 deg\n"
                  "                 rotation about (1, 1, 1)\n"
                  "  --mag-cal auto|FILE  calibrate the magnetometer before the filter: auto runs the\n"
                  "                 online calibrator (samples at ~20 Hz, one solver step each), FILE\n"
                  "                 applies a model from imuq-calib's JSON (hard_iron_ut, soft_inv)\n"
                  "  --html FILE    also write the orientation viewer (one self-contained HTML page)\n");
}

static int parse_float(const char *opt, const char *s, float *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0' || errno != 0 || !isfinite(v)) {
        (void)fprintf(stderr, "imuq-replay: %s: '%s' is not a number\n", opt, s);
        return -1;
    }
    *out = (float)v;
    return 0;
}

#define REPLAY_HELP (-1) /* parse_args: --help printed, exit 0 */

typedef struct {
    const char *in;
    const char *out;
    const char *filter_name;
    const char *html; /* --html, NULL when absent */
    imuq_filter_options_t opt;
    float rate; /* --rate, 0 when absent */
    int score;
    int align;
    int distort;         /* --mag-distort */
    const char *mag_cal; /* --mag-cal: NULL, "auto" or a file */
} replay_args_t;

typedef struct {
    replay_args_t args;
    const imuq_filter_adapter_t *ad;
    imuq_imu_data_t data;
    void *filt;
    FILE *fo;
    int to_stdout;      /* --out - */
    char tmp_name[4096]; /* "" when writing stdout */
    double *est;        /* --score: estimates, truth and moving flags (n x 4, n x 4, n) */
    double *tru;
    int *mov;
    imuq_viewer_sample_t *vs; /* --html: one per row */
    unsigned long rejected;
    imuq_magcal_f32_t cal;      /* --mag-cal auto */
    imuq_mag_model_f32_t model; /* --mag-cal FILE */
    unsigned decim;
    double t_cal;               /* first time calibrated (s from the start), < 0: never */
    double t_cal10;             /* first 10-parameter solution */
} replay_t;

static int is_value_option(const char *a)
{
    return strcmp(a, "--in") == 0 || strcmp(a, "--out") == 0 || strcmp(a, "--filter") == 0 ||
           strcmp(a, "--beta") == 0 || strcmp(a, "--zeta") == 0 || strcmp(a, "--earth") == 0 ||
           strcmp(a, "--rate") == 0 || strcmp(a, "--mag-cal") == 0 || strcmp(a, "--html") == 0;
}

static int parse_earth(const char *e, imuq_earth_frame_t *earth)
{
    if (strcmp(e, "enu") == 0) {
        *earth = IMUQ_EARTH_ENU;
    } else if (strcmp(e, "ned") == 0) {
        *earth = IMUQ_EARTH_NED;
    } else if (strcmp(e, "nwu") == 0) {
        *earth = IMUQ_EARTH_NWU;
    } else {
        (void)fprintf(stderr, "imuq-replay: --earth must be enu, ned or nwu, not '%s'\n", e);
        return 2;
    }
    return 0;
}

/* option a (one of is_value_option) with its value v; 0, or 2 on a bad value (message printed) */
static int parse_value_option(replay_args_t *p, const char *a, const char *v)
{
    if (strcmp(a, "--in") == 0) {
        p->in = v;
    } else if (strcmp(a, "--out") == 0) {
        p->out = v;
    } else if (strcmp(a, "--filter") == 0) {
        p->filter_name = v;
    } else if (strcmp(a, "--html") == 0) {
        p->html = v;
    } else if (strcmp(a, "--beta") == 0) {
        if (parse_float(a, v, &p->opt.beta) != 0 || p->opt.beta < 0.0f) {
            (void)fprintf(stderr, "imuq-replay: --beta must be a number >= 0\n");
            return 2;
        }
    } else if (strcmp(a, "--zeta") == 0) {
        if (parse_float(a, v, &p->opt.zeta) != 0 || p->opt.zeta < 0.0f) {
            (void)fprintf(stderr, "imuq-replay: --zeta must be a number >= 0\n");
            return 2;
        }
    } else if (strcmp(a, "--rate") == 0) {
        if (parse_float(a, v, &p->rate) != 0 || !(p->rate > 0.0f)) {
            (void)fprintf(stderr, "imuq-replay: --rate must be a number > 0\n");
            return 2;
        }
    } else if (strcmp(a, "--mag-cal") == 0) {
        p->mag_cal = v;
    } else { /* --earth */
        return parse_earth(v, &p->opt.earth);
    }
    return 0;
}

/* the command line into p; 0, REPLAY_HELP, or 2 on a usage error (message printed) */
static int parse_args(replay_args_t *p, int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return REPLAY_HELP;
        }
        if (strcmp(a, "--6d") == 0) {
            p->opt.six_d = true;
        } else if (strcmp(a, "--score") == 0) {
            p->score = 1;
        } else if (strcmp(a, "--align-heading") == 0) {
            p->align = 1;
        } else if (strcmp(a, "--mag-distort") == 0) {
            p->distort = 1;
        } else if (is_value_option(a)) {
            int rc;
            if (i + 1 >= argc) {
                (void)fprintf(stderr, "imuq-replay: %s needs a value\n", a);
                return 2;
            }
            rc = parse_value_option(p, a, argv[++i]);
            if (rc != 0) {
                return rc;
            }
        } else {
            (void)fprintf(stderr, "imuq-replay: unknown option '%s' (see --help)\n", a);
            return 2;
        }
    }
    return 0;
}

/* the combinations of options; 0, or 2 (message printed) */
static int check_args(const replay_args_t *p)
{
    if (p->in == NULL || p->out == NULL) {
        (void)fprintf(stderr, "imuq-replay: --in and --out are required (see --help)\n");
        return 2;
    }
    if (p->align && !p->score) {
        (void)fprintf(stderr, "imuq-replay: --align-heading needs --score\n");
        return 2;
    }
    if (p->score && p->opt.earth != IMUQ_EARTH_ENU) {
        (void)fprintf(stderr, "imuq-replay: --score compares with ENU truth: use --earth enu\n");
        return 2;
    }
    return 0;
}

/* loads --in and sets the filter rate; 0, or 2 (message printed, nothing left allocated) */
static int load_input(replay_t *r)
{
    char err[IMUQ_CSV_ERR_LEN + 64];
    const imuq_imu_data_t *d = &r->data;
    if (imuq_imu_csv_load(r->args.in, &r->data, err, sizeof err) != 0) {
        (void)fprintf(stderr, "imuq-replay: %s\n", err);
        return 2;
    }
    if (r->args.score && !d->has_truth) {
        (void)fprintf(stderr, "imuq-replay: --score: %s has no truth columns (qw,qx,qy,qz,moving)\n", r->args.in);
        imuq_imu_data_free(&r->data);
        return 2;
    }
    if (r->args.rate > 0.0f) {
        r->args.opt.rate_hz = r->args.rate;
    } else if (d->n > 1 && d->rows[d->n - 1].t > d->rows[0].t) {
        r->args.opt.rate_hz = (float)((double)(d->n - 1) / (d->rows[d->n - 1].t - d->rows[0].t));
    }
    return 0;
}

/* stdout for "-", else a temporary file next to --out; 0, or 1 (message printed) */
static int open_output(replay_t *r)
{
    if (strcmp(r->args.out, "-") == 0) {
        r->fo = stdout;
        r->to_stdout = 1;
        r->tmp_name[0] = '\0';
        return 0;
    }
    (void)snprintf(r->tmp_name, sizeof r->tmp_name, "%s.tmp.%ld", r->args.out, (long)getpid());
    r->fo = fopen(r->tmp_name, "w");
    if (r->fo == NULL) {
        (void)fprintf(stderr, "imuq-replay: cannot write %s: %s\n", r->tmp_name, strerror(errno));
        return 1;
    }
    return 0;
}

static float sample_dt(const replay_t *r, size_t k)
{
    const imuq_imu_data_t *d = &r->data;
    if (r->args.rate > 0.0f) {
        return 1.0f / r->args.rate;
    }
    if (k > 0) {
        return (float)(d->rows[k].t - d->rows[k - 1].t);
    }
    return (d->n > 1) ? (float)(d->rows[1].t - d->rows[0].t) : 1.0f / r->args.opt.rate_hz;
}

/* ---- issue 16: magnetometer distortion and calibration before the filter ----------------- */
/* reads "hard_iron_ut": [x, y, z] and "soft_inv": [9 numbers] from imuq-calib's JSON */
static int read_numbers(const char *text, const char *key, float *out, int n)
{
    const char *p = strstr(text, key);
    int i;
    if (p == NULL || (p = strchr(p, '[')) == NULL) {
        return -1;
    }
    ++p;
    for (i = 0; i < n; ++i) {
        char *end;
        double v = strtod(p, &end);
        if (end == p || !isfinite(v)) {
            return -1;
        }
        out[i] = (float)v;
        p = end;
        while (*p == ' ' || *p == ',' || *p == '\n' || *p == '\t' || *p == '\r') {
            ++p;
        }
    }
    return 0;
}

static int load_model(replay_t *r, const char *path)
{
    char buf[8192];
    size_t n;
    float v[3];
    FILE *f = fopen(path, "r");
    imuq_mag_model_identity_f32(&r->model);
    if (f == NULL) {
        (void)fprintf(stderr, "imuq-replay: --mag-cal: cannot open %s\n", path);
        return 2;
    }
    n = fread(buf, 1, sizeof buf - 1, f);
    (void)fclose(f);
    buf[n] = '\0';
    if (read_numbers(buf, "\"hard_iron_ut\"", v, 3) != 0 ||
        read_numbers(buf, "\"soft_inv\"", r->model.soft_inv, 9) != 0) {
        (void)fprintf(stderr, "imuq-replay: --mag-cal: %s has no hard_iron_ut [3] and soft_inv [9]\n", path);
        return 2;
    }
    r->model.hard_iron.x = v[0];
    r->model.hard_iron.y = v[1];
    r->model.hard_iron.z = v[2];
    return 0;
}

static int mag_setup(replay_t *r)
{
    r->t_cal = -1.0;
    r->t_cal10 = -1.0;
    r->decim = 0;
    if (r->args.mag_cal == NULL) {
        return 0;
    }
    if (strcmp(r->args.mag_cal, "auto") == 0) {
        if (imuq_magcal_init_f32(&r->cal, &imuq_magcal_default_config_f32) != IMUQ_OK) {
            return 1;
        }
        return 0;
    }
    return load_model(r, r->args.mag_cal);
}

/* distortion (--mag-distort), then the calibration (--mag-cal) of one sample, in place;
 * false while --mag-cal auto has no solution yet */
static bool mag_chain(replay_t *r, size_t k, float mag[3])
{
    imuq_vec3_f32_t u;
    imuq_vec3_f32_t m;
    if (r->args.distort) {
        imuq_host_mag_distort(mag, mag);
    }
    if (r->args.mag_cal == NULL) {
        return true;
    }
    u.x = mag[0];
    u.y = mag[1];
    u.z = mag[2];
    if (strcmp(r->args.mag_cal, "auto") == 0) {
        /* the calibrator runs at ~20 Hz beside the filter: every n-th sample, one step each */
        double rate = (r->args.opt.rate_hz > 0.0f) ? (double)r->args.opt.rate_hz : 100.0;
        unsigned every = (unsigned)(rate / 20.0 + 0.5);
        imuq_magcal_info_t info;
        (void)imuq_magcal_get_info_f32(&r->cal, &info);
        if (every == 0u) {
            every = 1u;
        }
        if (r->decim++ % every == 0u) {
            (void)imuq_magcal_add_f32(&r->cal, u);
            (void)imuq_magcal_step_f32(&r->cal);
            (void)imuq_magcal_get_info_f32(&r->cal, &info);
            if (info.state == IMUQ_MAGCAL_CALIBRATED && r->t_cal < 0.0) {
                r->t_cal = r->data.rows[k].t - r->data.rows[0].t;
            }
            if (info.params == 10u && r->t_cal10 < 0.0) {
                r->t_cal10 = r->data.rows[k].t - r->data.rows[0].t;
            }
        }
        if (info.state != IMUQ_MAGCAL_CALIBRATED) {
            return false;
        }
        if (imuq_magcal_apply_f32(&r->cal, u, &m) != IMUQ_OK) {
            m = u;
        }
    } else if (imuq_mag_model_apply_f32(&r->model, u, &m) != IMUQ_OK) {
        m = u;
    }
    mag[0] = m.x;
    mag[1] = m.y;
    mag[2] = m.z;
    return true;
}

static void mag_report(const replay_t *r)
{
    imuq_magcal_info_t info;
    if (r->args.mag_cal == NULL || strcmp(r->args.mag_cal, "auto") != 0) {
        return;
    }
    (void)imuq_magcal_get_info_f32(&r->cal, &info);
    (void)fprintf(stderr,
                  "imuq-replay: mag-cal %s, %u parameters, fit error %.2f %%, coverage %.0f %%, field %.1f uT, "
                  "calibrated at %.1f s, 10-parameter at %.1f s (-1: never), %u solves, %u accepted\n",
                  (info.state == IMUQ_MAGCAL_CALIBRATED) ? "calibrated" : "keep rotating", info.params,
                  (double)info.fit_error_pct, (double)info.coverage_pct, (double)info.field_ut, r->t_cal,
                  r->t_cal10, (unsigned)info.solves, (unsigned)info.accepted);
}

/* row k through the filter, to the output and (--score) to the score buffers; 0, or 1 */
static int replay_row(replay_t *r, size_t k)
{
    const imuq_imu_row_t *row = &r->data.rows[k];
    imuq_filter_sample_t s;
    imuq_quat_f32_t q;
    int rc = 0;
    int j;
    for (j = 0; j < 3; ++j) {
        s.gyr[j] = row->gyr[j];
        s.acc[j] = row->acc[j];
        s.mag[j] = row->mag[j];
    }
    s.has_mag = r->data.has_mag && !r->args.opt.six_d;
    if (s.has_mag && (r->args.distort || r->args.mag_cal != NULL)) {
        /* while the online calibrator is still collecting, the filter runs without the
         * magnetometer (IMU update): an uncalibrated field would set a wrong heading */
        s.has_mag = mag_chain(r, k, s.mag);
    }
    if (r->ad->update(r->filt, &s, sample_dt(r, k)) < 0) {
        r->rejected++;
    }
    q = r->ad->quat(r->filt);
    if (fprintf(r->fo, "%.6f,%.9f,%.9f,%.9f,%.9f\n", row->t, (double)q.w, (double)q.x, (double)q.y,
                (double)q.z) < 0) {
        rc = 1;
    }
    if (r->vs != NULL) {
        imuq_viewer_sample_t *v = &r->vs[k];
        v->t_s = row->t - r->data.rows[0].t;
        v->est_q[0] = (double)q.w;
        v->est_q[1] = (double)q.x;
        v->est_q[2] = (double)q.y;
        v->est_q[3] = (double)q.z;
        for (j = 0; j < 4; ++j) {
            v->truth_q[j] = r->data.has_truth ? row->truth[j] : (double)NAN;
        }
        v->flags = r->ad->flags(r->filt);
    }
    if (r->args.score) {
        r->est[4 * k + 0] = (double)q.w;
        r->est[4 * k + 1] = (double)q.x;
        r->est[4 * k + 2] = (double)q.y;
        r->est[4 * k + 3] = (double)q.z;
        for (j = 0; j < 4; ++j) {
            r->tru[4 * k + (size_t)j] = row->truth[j];
        }
        r->mov[k] = row->moving;
    }
    return rc;
}

/* the whole replay to the open output; 0, or 1 (out of memory, write error) */
static int replay_rows(replay_t *r)
{
    const size_t n = r->data.n;
    int rc = 0;
    size_t k;
    if (r->args.score) {
        r->est = malloc(n * 4 * sizeof *r->est);
        r->tru = malloc(n * 4 * sizeof *r->tru);
        r->mov = malloc(n * sizeof *r->mov);
        if (r->est == NULL || r->tru == NULL || r->mov == NULL) {
            (void)fprintf(stderr, "imuq-replay: out of memory\n");
            rc = 1;
        }
    }
    if (rc == 0 && r->args.html != NULL) {
        r->vs = malloc((n > 0U ? n : 1U) * sizeof *r->vs);
        if (r->vs == NULL) {
            (void)fprintf(stderr, "imuq-replay: out of memory\n");
            rc = 1;
        }
    }
    if (rc == 0 && fprintf(r->fo, "t,qw,qx,qy,qz\n") < 0) {
        rc = 1;
    }
    for (k = 0; rc == 0 && k < n; ++k) {
        rc = replay_row(r, k);
    }
    return rc;
}

/* closes (or flushes) the output and renames the temporary file to --out, or removes it */
static int finish_output(replay_t *r, int rc)
{
    if (!r->to_stdout) {
        if (fclose(r->fo) != 0) {
            rc = 1;
        }
    } else if (fflush(r->fo) != 0) {
        rc = 1;
    }
    r->fo = NULL;
    if (rc != 0) {
        (void)fprintf(stderr, "imuq-replay: writing %s failed\n", r->args.out);
    } else if (r->tmp_name[0] != '\0' && rename(r->tmp_name, r->args.out) != 0) {
        (void)fprintf(stderr, "imuq-replay: cannot rename %s to %s: %s\n", r->tmp_name, r->args.out,
                      strerror(errno));
        rc = 1;
    }
    if (rc != 0 && r->tmp_name[0] != '\0') {
        (void)remove(r->tmp_name);
    }
    return rc;
}

/* --score: the BROAD metric to stdout (stderr when the estimate went to stdout); 0, 1 or 2 */
static int print_score(const replay_t *r)
{
    imuq_broad_result_t res;
    FILE *fs = r->to_stdout ? stderr : stdout;
    if (imuq_broad_score(r->est, r->tru, r->mov, r->data.n, r->args.align != 0, &res) != 0) {
        (void)fprintf(stderr, "imuq-replay: --score: no scorable samples\n");
        return 2;
    }
    if (fprintf(fs, "total_rmse_deg=%.4f heading_rmse_deg=%.4f inclination_rmse_deg=%.4f\n",
                res.total_rmse_deg, res.heading_rmse_deg, res.inclination_rmse_deg) < 0) {
        return 1;
    }
    return 0;
}

static void viewer_get(const void *ctx, size_t i, imuq_viewer_sample_t *out)
{
    const replay_t *r = ctx;
    *out = r->vs[i];
}

/* --html: the viewer page; 0, or 1 (message printed) */
static int write_html(const replay_t *r)
{
    static const char *const earth[] = {"enu", "ned", "nwu"};
    char title[512];
    char err[512];
    const char *base = strrchr(r->args.in, '/');
    imuq_viewer_input_t in;
    (void)snprintf(title, sizeof title, "imuq-replay: %s%s", (base != NULL) ? base + 1 : r->args.in,
                   r->args.opt.six_d ? " (6D)" : "");
    in.title = title;
    in.filter = r->ad->name;
    in.earth = earth[(unsigned)r->args.opt.earth % 3U];
    in.n = r->data.n;
    in.get = viewer_get;
    in.ctx = r;
    in.max_points = 0U;
    if (imuq_viewer_write_html(r->args.html, &in, err, sizeof err) != 0) {
        (void)fprintf(stderr, "imuq-replay: --html: %s\n", err);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    replay_t r;
    int rc;

    r.args.in = NULL;
    r.args.out = NULL;
    r.args.filter_name = "madgwick";
    r.args.html = NULL;
    r.args.opt = imuq_filter_default_options();
    r.args.rate = 0.0f;
    r.args.score = 0;
    r.args.align = 0;
    r.args.distort = 0;
    r.args.mag_cal = NULL;
    r.filt = NULL;
    r.fo = NULL;
    r.to_stdout = 0;
    r.tmp_name[0] = '\0';
    r.est = NULL;
    r.tru = NULL;
    r.mov = NULL;
    r.vs = NULL;
    r.rejected = 0;

    rc = parse_args(&r.args, argc, argv);
    if (rc == REPLAY_HELP) {
        return 0;
    }
    if (rc == 0) {
        rc = check_args(&r.args);
    }
    if (rc != 0) {
        return rc;
    }
    r.ad = imuq_filter_find(r.args.filter_name);
    if (r.ad == NULL) {
        (void)fprintf(stderr, "imuq-replay: unknown filter '%s' (see --help)\n", r.args.filter_name);
        return 2;
    }
    rc = load_input(&r);
    if (rc != 0) {
        return rc;
    }
    rc = mag_setup(&r);
    if (rc != 0) {
        imuq_imu_data_free(&r.data);
        return rc;
    }
    {
        char err[IMUQ_CSV_ERR_LEN + 64];
        r.filt = r.ad->create(&r.args.opt, err, sizeof err);
        if (r.filt == NULL) {
            (void)fprintf(stderr, "imuq-replay: %s: %s\n", r.ad->name, err);
            imuq_imu_data_free(&r.data);
            return 1;
        }
    }
    if (open_output(&r) != 0) {
        r.ad->destroy(r.filt);
        imuq_imu_data_free(&r.data);
        return 1;
    }
    rc = finish_output(&r, replay_rows(&r));
    if (r.rejected > 0) {
        (void)fprintf(stderr, "imuq-replay: %lu of %zu samples rejected by the filter\n", r.rejected, r.data.n);
    }
    mag_report(&r);
    if (rc == 0 && r.args.html != NULL) {
        rc = write_html(&r);
    }
    if (rc == 0 && r.args.score) {
        rc = print_score(&r);
    }
    free(r.est);
    free(r.tru);
    free(r.mov);
    free(r.vs);
    r.ad->destroy(r.filt);
    imuq_imu_data_free(&r.data);
    return rc;
}
