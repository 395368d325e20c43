/* imuq-accuracy: scores filters on a directory of BROAD-format trials (make accuracy).
 *
 *   imuq-accuracy --dir DIR [--filters a,b,...] [--beta B] [--markdown FILE]
 *
 * For every *.csv in DIR (sorted) and every filter: 9D (MARG) total RMSE with the BROAD metric
 * and heading-aligned, and 6D (IMU) heading-aligned RMSE. For every filter NAME listed together
 * with NAME-fixed: the largest angle between the two estimates over the samples after the
 * first 2 s, in both modes. The Madgwick rows are checked against the reference numbers of
 * ../shared/data/broad/README.md (within 0.02 deg) and the fixed/float agreement against
 * 0.1 deg; exit status 1 when a check fails. */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "broad_metric.h"
#include "filter_adapter.h"
#include "imu_csv.h"

#define MAX_TRIALS 64
#define MAX_FILTERS 8
#define RAD2DEG (180.0 / 3.14159265358979323846)

typedef struct {
    const char *prefix;
    double marg, imu_aligned;
} reference_t;

/* Madgwick (corrected, beta 0.12) reference rows of the BROAD README */
static const reference_t k_ref[] = {{"02_", 1.67, 2.37}, {"07_", 4.51, 7.24}, {"15_", 8.69, 15.83},
                                    {"24_", 2.00, 2.09}, {"28_", 6.18, 6.48}};

typedef struct {
    double marg, marg_al, imu_al; /* RMSE deg */
    double *q9, *q6;              /* estimates (n x 4) */
} run_t;

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static int run_filter(const imuq_filter_adapter_t *ad, const imuq_imu_data_t *d, bool six_d,
                      float beta, double *q_out)
{
    imuq_filter_options_t opt = imuq_filter_default_options();
    char err[256];
    void *f;
    size_t k;
    opt.beta = beta;
    opt.six_d = six_d;
    opt.earth = IMUQ_EARTH_ENU;
    if (d->n > 1) {
        opt.rate_hz = (float)((double)(d->n - 1) / (d->rows[d->n - 1].t - d->rows[0].t));
    }
    f = ad->create(&opt, err, sizeof err);
    if (f == NULL) {
        fprintf(stderr, "imuq-accuracy: %s: %s\n", ad->name, err);
        return -1;
    }
    for (k = 0; k < d->n; ++k) {
        const imuq_imu_row_t *r = &d->rows[k];
        imuq_filter_sample_t s;
        imuq_quat_f32_t q;
        const float dt = (float)(k > 0 ? r->t - d->rows[k - 1].t
                                       : (d->n > 1 ? d->rows[1].t - r->t : 0.01));
        int j;
        for (j = 0; j < 3; ++j) {
            s.gyr[j] = r->gyr[j];
            s.acc[j] = r->acc[j];
            s.mag[j] = r->mag[j];
        }
        s.has_mag = d->has_mag && !six_d;
        (void)ad->update(f, &s, dt);
        q = ad->quat(f);
        q_out[4 * k + 0] = (double)q.w;
        q_out[4 * k + 1] = (double)q.x;
        q_out[4 * k + 2] = (double)q.y;
        q_out[4 * k + 3] = (double)q.z;
    }
    ad->destroy(f);
    return 0;
}

/* largest angle (deg) between a and b over rows with t - t0 > 2 s */
static double max_angle_after_2s(const imuq_imu_data_t *d, const double *a, const double *b)
{
    double worst = 0.0;
    size_t k;
    for (k = 0; k < d->n; ++k) {
        const double *p = a + 4 * k, *q = b + 4 * k;
        double dot, na, nb, ang;
        if (d->rows[k].t - d->rows[0].t <= 2.0) {
            continue;
        }
        dot = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
        na = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
        nb = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        dot = fabs(dot) / (na * nb);
        ang = 2.0 * acos(dot > 1.0 ? 1.0 : dot) * RAD2DEG;
        if (ang > worst) {
            worst = ang;
        }
    }
    return worst;
}

int main(int argc, char **argv)
{
    const char *dir = NULL, *md = NULL;
    char filters_buf[512] = "madgwick,madgwick-fixed";
    const char *fname[MAX_FILTERS];
    const imuq_filter_adapter_t *ad[MAX_FILTERS];
    int nf = 0, nt = 0, i, j, fail = 0;
    char *trial[MAX_TRIALS];
    static run_t res[MAX_TRIALS][MAX_FILTERS];
    double agree9[MAX_TRIALS][MAX_FILTERS], agree6[MAX_TRIALS][MAX_FILTERS];
    int partner[MAX_FILTERS];
    float beta = 0.12f;
    DIR *dp;
    struct dirent *de;
    FILE *fm = NULL;
    char *tok;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--dir") == 0 && i + 1 < argc) {
            dir = argv[++i];
        } else if (strcmp(argv[i], "--filters") == 0 && i + 1 < argc) {
            (void)snprintf(filters_buf, sizeof filters_buf, "%s", argv[++i]);
        } else if (strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
            md = argv[++i];
        } else if (strcmp(argv[i], "--beta") == 0 && i + 1 < argc) {
            beta = strtof(argv[++i], NULL);
        } else {
            fprintf(stderr, "usage: imuq-accuracy --dir DIR [--filters a,b] [--beta B] [--markdown FILE]\n");
            return 2;
        }
    }
    if (dir == NULL) {
        fprintf(stderr, "imuq-accuracy: --dir is required\n");
        return 2;
    }
    for (tok = strtok(filters_buf, ","); tok != NULL && nf < MAX_FILTERS; tok = strtok(NULL, ",")) {
        ad[nf] = imuq_filter_find(tok);
        if (ad[nf] == NULL) {
            fprintf(stderr, "imuq-accuracy: unknown filter '%s'\n", tok);
            return 2;
        }
        fname[nf] = ad[nf]->name;
        nf++;
    }
    for (i = 0; i < nf; ++i) { /* NAME and NAME-fixed */
        partner[i] = -1;
        for (j = 0; j < nf; ++j) {
            const size_t len = strlen(fname[i]);
            if (strncmp(fname[j], fname[i], len) == 0 && strcmp(fname[j] + len, "-fixed") == 0) {
                partner[i] = j;
            }
        }
    }
    dp = opendir(dir);
    if (dp == NULL) {
        fprintf(stderr, "imuq-accuracy: cannot open %s\n", dir);
        return 2;
    }
    while ((de = readdir(dp)) != NULL && nt < MAX_TRIALS) {
        const size_t len = strlen(de->d_name);
        if (len > 4 && strcmp(de->d_name + len - 4, ".csv") == 0) {
            trial[nt] = malloc(strlen(dir) + len + 2);
            if (trial[nt] == NULL) {
                return 1;
            }
            sprintf(trial[nt], "%s/%s", dir, de->d_name);
            nt++;
        }
    }
    closedir(dp);
    qsort(trial, (size_t)nt, sizeof trial[0], cmp_str);

    for (i = 0; i < nt; ++i) {
        imuq_imu_data_t d;
        char err[IMUQ_CSV_ERR_LEN + 64];
        double *tru;
        int *mov;
        size_t k;
        if (imuq_imu_csv_load(trial[i], &d, err, sizeof err) != 0) {
            fprintf(stderr, "imuq-accuracy: %s\n", err);
            return 2;
        }
        tru = malloc(d.n * 4 * sizeof *tru);
        mov = malloc(d.n * sizeof *mov);
        if (tru == NULL || mov == NULL) {
            return 1;
        }
        for (k = 0; k < d.n; ++k) {
            memcpy(tru + 4 * k, d.rows[k].truth, 4 * sizeof *tru);
            mov[k] = d.rows[k].moving;
        }
        for (j = 0; j < nf; ++j) {
            imuq_broad_result_t r;
            run_t *x = &res[i][j];
            x->q9 = malloc(d.n * 4 * sizeof(double));
            x->q6 = malloc(d.n * 4 * sizeof(double));
            if (x->q9 == NULL || x->q6 == NULL || run_filter(ad[j], &d, false, beta, x->q9) != 0 ||
                run_filter(ad[j], &d, true, beta, x->q6) != 0) {
                return 1;
            }
            x->marg = (imuq_broad_score(x->q9, tru, mov, d.n, false, &r) == 0) ? r.total_rmse_deg : (double)NAN;
            x->marg_al = (imuq_broad_score(x->q9, tru, mov, d.n, true, &r) == 0) ? r.total_rmse_deg : (double)NAN;
            x->imu_al = (imuq_broad_score(x->q6, tru, mov, d.n, true, &r) == 0) ? r.total_rmse_deg : (double)NAN;
        }
        for (j = 0; j < nf; ++j) {
            agree9[i][j] = agree6[i][j] = (double)NAN;
            if (partner[j] >= 0) {
                agree9[i][j] = max_angle_after_2s(&d, res[i][j].q9, res[i][partner[j]].q9);
                agree6[i][j] = max_angle_after_2s(&d, res[i][j].q6, res[i][partner[j]].q6);
            }
        }
        for (j = 0; j < nf; ++j) {
            free(res[i][j].q9);
            free(res[i][j].q6);
        }
        free(tru);
        free(mov);
        imuq_imu_data_free(&d);
    }

    if (md != NULL) {
        fm = fopen(md, "w");
        if (fm == NULL) {
            fprintf(stderr, "imuq-accuracy: cannot write %s\n", md);
            return 1;
        }
    }
    for (i = 0; i < 2; ++i) {
        FILE *f = (i == 0) ? stdout : fm;
        int t;
        if (f == NULL) {
            continue;
        }
        fprintf(f, "Total RMSE in degrees, BROAD metric (beta %.2f; 9D: BROAD-exact / heading-aligned; "
                   "6D: heading-aligned).\n\n| filter | mode |", (double)beta);
        for (t = 0; t < nt; ++t) {
            const char *b = strrchr(trial[t], '/');
            fprintf(f, " %.2s |", b ? b + 1 : trial[t]);
        }
        fprintf(f, " mean |\n|---|---|");
        for (t = 0; t <= nt; ++t) {
            fprintf(f, "---|");
        }
        fprintf(f, "\n");
        for (j = 0; j < nf; ++j) {
            double s1 = 0.0, s2 = 0.0, s3 = 0.0;
            fprintf(f, "| %s | 9D |", fname[j]);
            for (t = 0; t < nt; ++t) {
                fprintf(f, " %.2f / %.2f |", res[t][j].marg, res[t][j].marg_al);
                s1 += res[t][j].marg;
                s2 += res[t][j].marg_al;
            }
            fprintf(f, " %.2f / %.2f |\n| %s | 6D |", s1 / nt, s2 / nt, fname[j]);
            for (t = 0; t < nt; ++t) {
                fprintf(f, " %.2f |", res[t][j].imu_al);
                s3 += res[t][j].imu_al;
            }
            fprintf(f, " %.2f |\n", s3 / nt);
        }
        for (j = 0; j < nf; ++j) {
            if (partner[j] < 0) {
                continue;
            }
            fprintf(f, "\nLargest angle between %s and %s after the first 2 s (deg; target <= 0.1):\n\n"
                       "| mode |", fname[partner[j]], fname[j]);
            for (t = 0; t < nt; ++t) {
                const char *b = strrchr(trial[t], '/');
                fprintf(f, " %.2s |", b ? b + 1 : trial[t]);
            }
            fprintf(f, "\n|---|");
            for (t = 0; t < nt; ++t) {
                fprintf(f, "---|");
            }
            fprintf(f, "\n| 9D |");
            for (t = 0; t < nt; ++t) {
                fprintf(f, " %.4f |", agree9[t][j]);
            }
            fprintf(f, "\n| 6D |");
            for (t = 0; t < nt; ++t) {
                fprintf(f, " %.4f |", agree6[t][j]);
            }
            fprintf(f, "\n");
        }
    }
    if (fm != NULL) {
        fclose(fm);
    }
    /* checks */
    for (i = 0; i < nt; ++i) {
        const char *b = strrchr(trial[i], '/');
        b = b ? b + 1 : trial[i];
        for (j = 0; j < nf; ++j) {
            size_t r;
            if (partner[j] >= 0 && (!(agree9[i][j] <= 0.1) || !(agree6[i][j] <= 0.1))) {
                fprintf(stderr, "accuracy: FAIL %s: %s vs %s differ by %.4f (9D) / %.4f (6D) deg\n", b,
                        fname[j], fname[partner[j]], agree9[i][j], agree6[i][j]);
                fail = 1;
            }
            if (strcmp(fname[j], "madgwick") != 0 || fabs((double)beta - 0.12) > 1e-6) {
                continue;
            }
            for (r = 0; r < sizeof k_ref / sizeof k_ref[0]; ++r) {
                if (strncmp(b, k_ref[r].prefix, 3) == 0 &&
                    (!(fabs(res[i][j].marg - k_ref[r].marg) <= 0.02) ||
                     !(fabs(res[i][j].imu_al - k_ref[r].imu_aligned) <= 0.02))) {
                    fprintf(stderr, "accuracy: FAIL %s: madgwick %.3f / %.3f, reference %.2f / %.2f\n", b,
                            res[i][j].marg, res[i][j].imu_al, k_ref[r].marg, k_ref[r].imu_aligned);
                    fail = 1;
                }
            }
        }
    }
    printf("\naccuracy: %s\n", fail ? "FAILED (see above)" : "all checks passed (reference rows within 0.02 deg, fixed/float within 0.1 deg)");
    for (i = 0; i < nt; ++i) {
        free(trial[i]);
    }
    return fail;
}
