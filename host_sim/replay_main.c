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

#include "broad_metric.h"
#include "filter_adapter.h"
#include "imu_csv.h"

static void usage(FILE *f)
{
    const imuq_filter_adapter_t *const *a;
    fprintf(f,
            "usage: imuq-replay --in FILE.csv --out EST.csv [--filter NAME] [--beta B] [--zeta Z]\n"
            "                   [--6d] [--earth enu|ned|nwu] [--rate HZ] [--score] [--align-heading]\n"
            "  --in FILE      input CSV with header: t,gx,gy,gz,ax,ay,az[,mx,my,mz][,qw,qx,qy,qz,moving]\n"
            "                 (s, rad/s, m/s^2, uT; other columns ignored); '-' reads stdin\n"
            "  --out FILE     estimate CSV t,qw,qx,qy,qz (sensor -> earth); '-' writes stdout\n"
            "  --filter NAME  filter (default madgwick):\n");
    for (a = imuq_filter_list(); *a != NULL; ++a) {
        fprintf(f, "                   %-15s %s\n", (*a)->name, (*a)->description);
    }
    fprintf(f,
            "  --beta B       gain in rad/s (filter default if absent)\n"
            "  --zeta Z       gyro-bias gain in rad/s^2 (filter default if absent)\n"
            "  --6d           ignore the magnetometer (IMU mode)\n"
            "  --earth FRAME  earth frame of the output (default enu, as BROAD)\n"
            "  --rate HZ      fixed sample rate: dt = 1/HZ instead of differences of t\n"
            "  --score        print total_rmse_deg=... heading_rmse_deg=... inclination_rmse_deg=...\n"
            "                 (BROAD metric; needs the truth columns and --earth enu)\n"
            "  --align-heading  with --score: remove one constant heading offset first\n");
}

static int parse_float(const char *opt, const char *s, float *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0' || errno != 0 || !isfinite(v)) {
        fprintf(stderr, "imuq-replay: %s: '%s' is not a number\n", opt, s);
        return -1;
    }
    *out = (float)v;
    return 0;
}

int main(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *filter_name = "madgwick";
    imuq_filter_options_t opt = imuq_filter_default_options();
    float rate = 0.0f;
    int score = 0, align = 0, i, rc = 0;
    const imuq_filter_adapter_t *ad;
    imuq_imu_data_t data;
    char err[IMUQ_CSV_ERR_LEN + 64];
    char tmp_name[4096];
    void *filt;
    double *est = NULL, *tru = NULL;
    int *mov = NULL;
    unsigned long rejected = 0;
    FILE *fo;
    size_t k;

    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const int has_val = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--6d") == 0) {
            opt.six_d = true;
        } else if (strcmp(a, "--score") == 0) {
            score = 1;
        } else if (strcmp(a, "--align-heading") == 0) {
            align = 1;
        } else if (!has_val && (strcmp(a, "--in") == 0 || strcmp(a, "--out") == 0 ||
                                strcmp(a, "--filter") == 0 || strcmp(a, "--beta") == 0 ||
                                strcmp(a, "--zeta") == 0 || strcmp(a, "--earth") == 0 ||
                                strcmp(a, "--rate") == 0)) {
            fprintf(stderr, "imuq-replay: %s needs a value\n", a);
            return 2;
        } else if (strcmp(a, "--in") == 0) {
            in = argv[++i];
        } else if (strcmp(a, "--out") == 0) {
            out = argv[++i];
        } else if (strcmp(a, "--filter") == 0) {
            filter_name = argv[++i];
        } else if (strcmp(a, "--beta") == 0) {
            if (parse_float(a, argv[++i], &opt.beta) != 0 || opt.beta < 0.0f) {
                fprintf(stderr, "imuq-replay: --beta must be a number >= 0\n");
                return 2;
            }
        } else if (strcmp(a, "--zeta") == 0) {
            if (parse_float(a, argv[++i], &opt.zeta) != 0 || opt.zeta < 0.0f) {
                fprintf(stderr, "imuq-replay: --zeta must be a number >= 0\n");
                return 2;
            }
        } else if (strcmp(a, "--rate") == 0) {
            if (parse_float(a, argv[++i], &rate) != 0 || !(rate > 0.0f)) {
                fprintf(stderr, "imuq-replay: --rate must be a number > 0\n");
                return 2;
            }
        } else if (strcmp(a, "--earth") == 0) {
            const char *e = argv[++i];
            if (strcmp(e, "enu") == 0) {
                opt.earth = IMUQ_EARTH_ENU;
            } else if (strcmp(e, "ned") == 0) {
                opt.earth = IMUQ_EARTH_NED;
            } else if (strcmp(e, "nwu") == 0) {
                opt.earth = IMUQ_EARTH_NWU;
            } else {
                fprintf(stderr, "imuq-replay: --earth must be enu, ned or nwu, not '%s'\n", e);
                return 2;
            }
        } else {
            fprintf(stderr, "imuq-replay: unknown option '%s' (see --help)\n", a);
            return 2;
        }
    }
    if (in == NULL || out == NULL) {
        fprintf(stderr, "imuq-replay: --in and --out are required (see --help)\n");
        return 2;
    }
    if (align && !score) {
        fprintf(stderr, "imuq-replay: --align-heading needs --score\n");
        return 2;
    }
    if (score && opt.earth != IMUQ_EARTH_ENU) {
        fprintf(stderr, "imuq-replay: --score compares with ENU truth: use --earth enu\n");
        return 2;
    }
    ad = imuq_filter_find(filter_name);
    if (ad == NULL) {
        fprintf(stderr, "imuq-replay: unknown filter '%s' (see --help)\n", filter_name);
        return 2;
    }

    if (imuq_imu_csv_load(in, &data, err, sizeof err) != 0) {
        fprintf(stderr, "imuq-replay: %s\n", err);
        return 2;
    }
    if (score && !data.has_truth) {
        fprintf(stderr, "imuq-replay: --score: %s has no truth columns (qw,qx,qy,qz,moving)\n", in);
        imuq_imu_data_free(&data);
        return 2;
    }
    if (rate > 0.0f) {
        opt.rate_hz = rate;
    } else if (data.n > 1 && data.rows[data.n - 1].t > data.rows[0].t) {
        opt.rate_hz = (float)((double)(data.n - 1) / (data.rows[data.n - 1].t - data.rows[0].t));
    }
    filt = ad->create(&opt, err, sizeof err);
    if (filt == NULL) {
        fprintf(stderr, "imuq-replay: %s: %s\n", ad->name, err);
        imuq_imu_data_free(&data);
        return 1;
    }

    if (strcmp(out, "-") == 0) {
        fo = stdout;
        tmp_name[0] = '\0';
    } else {
        (void)snprintf(tmp_name, sizeof tmp_name, "%s.tmp.%ld", out, (long)getpid());
        fo = fopen(tmp_name, "w");
        if (fo == NULL) {
            fprintf(stderr, "imuq-replay: cannot write %s: %s\n", tmp_name, strerror(errno));
            ad->destroy(filt);
            imuq_imu_data_free(&data);
            return 1;
        }
    }
    if (score) {
        est = malloc(data.n * 4 * sizeof *est);
        tru = malloc(data.n * 4 * sizeof *tru);
        mov = malloc(data.n * sizeof *mov);
        if (est == NULL || tru == NULL || mov == NULL) {
            fprintf(stderr, "imuq-replay: out of memory\n");
            rc = 1;
        }
    }
    if (rc == 0 && fprintf(fo, "t,qw,qx,qy,qz\n") < 0) {
        rc = 1;
    }
    for (k = 0; rc == 0 && k < data.n; ++k) {
        const imuq_imu_row_t *r = &data.rows[k];
        imuq_filter_sample_t s;
        imuq_quat_f32_t q;
        float dt;
        int j;
        if (rate > 0.0f) {
            dt = 1.0f / rate;
        } else if (k > 0) {
            dt = (float)(r->t - data.rows[k - 1].t);
        } else {
            dt = (data.n > 1) ? (float)(data.rows[1].t - r->t) : 1.0f / opt.rate_hz;
        }
        for (j = 0; j < 3; ++j) {
            s.gyr[j] = r->gyr[j];
            s.acc[j] = r->acc[j];
            s.mag[j] = r->mag[j];
        }
        s.has_mag = data.has_mag && !opt.six_d;
        if (ad->update(filt, &s, dt) < 0) {
            rejected++;
        }
        q = ad->quat(filt);
        if (fprintf(fo, "%.6f,%.9f,%.9f,%.9f,%.9f\n", r->t, (double)q.w, (double)q.x,
                    (double)q.y, (double)q.z) < 0) {
            rc = 1;
        }
        if (score) {
            est[4 * k + 0] = (double)q.w;
            est[4 * k + 1] = (double)q.x;
            est[4 * k + 2] = (double)q.y;
            est[4 * k + 3] = (double)q.z;
            for (j = 0; j < 4; ++j) {
                tru[4 * k + (size_t)j] = r->truth[j];
            }
            mov[k] = r->moving;
        }
    }
    if (fo != stdout) {
        if (fclose(fo) != 0) {
            rc = 1;
        }
    } else if (fflush(fo) != 0) {
        rc = 1;
    }
    if (rc != 0) {
        fprintf(stderr, "imuq-replay: writing %s failed\n", out);
    } else if (tmp_name[0] != '\0' && rename(tmp_name, out) != 0) {
        fprintf(stderr, "imuq-replay: cannot rename %s to %s: %s\n", tmp_name, out, strerror(errno));
        rc = 1;
    }
    if (rc != 0 && tmp_name[0] != '\0') {
        (void)remove(tmp_name);
    }
    if (rejected > 0) {
        fprintf(stderr, "imuq-replay: %lu of %zu samples rejected by the filter\n", rejected, data.n);
    }
    if (rc == 0 && score) {
        imuq_broad_result_t res;
        FILE *fs = (fo == stdout) ? stderr : stdout;
        if (imuq_broad_score(est, tru, mov, data.n, align != 0, &res) != 0) {
            fprintf(stderr, "imuq-replay: --score: no scorable samples\n");
            rc = 2;
        } else {
            fprintf(fs, "total_rmse_deg=%.4f heading_rmse_deg=%.4f inclination_rmse_deg=%.4f\n",
                    res.total_rmse_deg, res.heading_rmse_deg, res.inclination_rmse_deg);
        }
    }
    free(est);
    free(tru);
    free(mov);
    ad->destroy(filt);
    imuq_imu_data_free(&data);
    return rc;
}
