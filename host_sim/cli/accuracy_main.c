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

#include "metric/broad_metric.h"
#include "metric/broad_stress.h"
#include "sim/filter_adapter.h"
#include "sim/imu_csv.h"

#define MAX_TRIALS 64
#define MAX_FILTERS 8
#define RAD2DEG (180.0 / 3.14159265358979323846)

typedef struct {
    const char *prefix;
    double marg;
    double imu_aligned;
} reference_t;

/* Madgwick (corrected, beta 0.12) reference rows of the BROAD README */
static const reference_t k_ref[] = {{"02_", 1.67, 2.37}, {"07_", 4.51, 7.24}, {"15_", 8.69, 15.83},
                                    {"24_", 2.00, 2.09}, {"28_", 6.18, 6.48}};

typedef struct {
    double marg; /* RMSE deg */
    double marg_al;
    double imu_al;
    double *q9; /* estimates (n x 4) */
    double *q6;
} run_t;

/* everything main() collects: options, filters, trials, results */
typedef struct {
    const char *dir;
    const char *md;
    char filters_buf[512];
    float beta;
    int nf;
    const char *fname[MAX_FILTERS];
    const imuq_filter_adapter_t *ad[MAX_FILTERS];
    int partner[MAX_FILTERS];
    int nt;
    char *trial[MAX_TRIALS];
    run_t res[MAX_TRIALS][MAX_FILTERS];
    double agree9[MAX_TRIALS][MAX_FILTERS];
    double agree6[MAX_TRIALS][MAX_FILTERS];
    int stress; /* --stress: also the stress matrix (broad_stress.h) */
    double st[MAX_TRIALS][MAX_FILTERS][IMUQ_STRESS_COUNT][2]; /* [..][0] 9D, [1] 6D aligned */
} accuracy_t;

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
        (void)fprintf(stderr, "imuq-accuracy: %s: %s\n", ad->name, err);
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
        const double *p = a + 4 * k;
        const double *q = b + 4 * k;
        double dot;
        double na;
        double nb;
        double ang;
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

static void usage(void)
{
    (void)fprintf(stderr, "usage: imuq-accuracy --dir DIR [--filters a,b] [--beta B] [--stress] [--markdown FILE]\n");
}

/* options into a; 0, or 2 on a usage error (message printed) */
static int parse_args(accuracy_t *a, int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--dir") == 0 && i + 1 < argc) {
            a->dir = argv[++i];
        } else if (strcmp(argv[i], "--filters") == 0 && i + 1 < argc) {
            (void)snprintf(a->filters_buf, sizeof a->filters_buf, "%s", argv[++i]);
        } else if (strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
            a->md = argv[++i];
        } else if (strcmp(argv[i], "--stress") == 0) {
            a->stress = 1;
        } else if (strcmp(argv[i], "--beta") == 0 && i + 1 < argc) {
            a->beta = strtof(argv[++i], NULL);
        } else {
            usage();
            return 2;
        }
    }
    if (a->dir == NULL) {
        (void)fprintf(stderr, "imuq-accuracy: --dir is required\n");
        return 2;
    }
    return 0;
}

/* the filter list into a->ad/fname, and each NAME's NAME-fixed partner; 0, or 2 (unknown) */
static int parse_filters(accuracy_t *a)
{
    char *tok;
    int i;
    int j;
    for (tok = strtok(a->filters_buf, ","); tok != NULL && a->nf < MAX_FILTERS;
         tok = strtok(NULL, ",")) {
        a->ad[a->nf] = imuq_filter_find(tok);
        if (a->ad[a->nf] == NULL) {
            (void)fprintf(stderr, "imuq-accuracy: unknown filter '%s'\n", tok);
            return 2;
        }
        a->fname[a->nf] = a->ad[a->nf]->name;
        a->nf++;
    }
    for (i = 0; i < a->nf; ++i) { /* NAME and NAME-fixed */
        a->partner[i] = -1;
        for (j = 0; j < a->nf; ++j) {
            const size_t len = strlen(a->fname[i]);
            if (strncmp(a->fname[j], a->fname[i], len) == 0 && strcmp(a->fname[j] + len, "-fixed") == 0) {
                a->partner[i] = j;
            }
        }
    }
    return 0;
}

static void free_trials(accuracy_t *a)
{
    int i;
    for (i = 0; i < a->nt; ++i) {
        free(a->trial[i]);
        a->trial[i] = NULL;
    }
    a->nt = 0;
}

/* the *.csv paths of a->dir, sorted; 0, 1 (out of memory) or 2 (cannot open); frees on failure */
static int list_trials(accuracy_t *a)
{
    DIR *dp = opendir(a->dir);
    const struct dirent *de;
    if (dp == NULL) {
        (void)fprintf(stderr, "imuq-accuracy: cannot open %s\n", a->dir);
        return 2;
    }
    while ((de = readdir(dp)) != NULL && a->nt < MAX_TRIALS) {
        const size_t len = strlen(de->d_name);
        if (len > 4 && strcmp(de->d_name + len - 4, ".csv") == 0) {
            const size_t size = strlen(a->dir) + len + 2;
            char *path = malloc(size);
            if (path == NULL) {
                (void)closedir(dp);
                free_trials(a);
                return 1;
            }
            (void)snprintf(path, size, "%s/%s", a->dir, de->d_name);
            a->trial[a->nt++] = path;
        }
    }
    (void)closedir(dp);
    qsort(a->trial, (size_t)a->nt, sizeof a->trial[0], cmp_str);
    return 0;
}

static double score_or_nan(const double *q, const double *tru, const int *mov, size_t n, bool align)
{
    imuq_broad_result_t r;
    return (imuq_broad_score(q, tru, mov, n, align, &r) == 0) ? r.total_rmse_deg : (double)NAN;
}

/* filter j over trial data d (9D and 6D) into a->res[i][j]; 0, or 1 on failure */
static int run_and_score(accuracy_t *a, int i, int j, const imuq_imu_data_t *d, const double *tru,
                         const int *mov)
{
    run_t *x = &a->res[i][j];
    x->q9 = malloc(d->n * 4 * sizeof(double));
    x->q6 = malloc(d->n * 4 * sizeof(double));
    if (x->q9 == NULL || x->q6 == NULL || run_filter(a->ad[j], d, false, a->beta, x->q9) != 0 ||
        run_filter(a->ad[j], d, true, a->beta, x->q6) != 0) {
        return 1;
    }
    x->marg = score_or_nan(x->q9, tru, mov, d->n, false);
    x->marg_al = score_or_nan(x->q9, tru, mov, d->n, true);
    x->imu_al = score_or_nan(x->q6, tru, mov, d->n, true);
    return 0;
}

/* every filter over the truth d of trial i, and the fixed/float agreement */
static int score_loaded_trial(accuracy_t *a, int i, const imuq_imu_data_t *d)
{
    double *tru = malloc(d->n * 4 * sizeof *tru);
    int *mov = malloc(d->n * sizeof *mov);
    int rc = 0;
    int j;
    size_t k;
    if (tru == NULL || mov == NULL) {
        rc = 1;
    }
    for (k = 0; rc == 0 && k < d->n; ++k) {
        memcpy(tru + 4 * k, d->rows[k].truth, 4 * sizeof *tru);
        mov[k] = d->rows[k].moving;
    }
    for (j = 0; rc == 0 && j < a->nf; ++j) {
        rc = run_and_score(a, i, j, d, tru, mov);
    }
    for (j = 0; rc == 0 && j < a->nf; ++j) {
        a->agree9[i][j] = (double)NAN;
        a->agree6[i][j] = (double)NAN;
        if (a->partner[j] >= 0) {
            a->agree9[i][j] = max_angle_after_2s(d, a->res[i][j].q9, a->res[i][a->partner[j]].q9);
            a->agree6[i][j] = max_angle_after_2s(d, a->res[i][j].q6, a->res[i][a->partner[j]].q6);
        }
    }
    for (j = 0; j < a->nf; ++j) {
        free(a->res[i][j].q9);
        free(a->res[i][j].q6);
        a->res[i][j].q9 = NULL;
        a->res[i][j].q6 = NULL;
    }
    free(tru);
    free(mov);
    return rc;
}

/* the stress variants of trial i (9D BROAD-exact, 6D heading-aligned) for every filter */
static int stress_trial(accuracy_t *a, int i, const imuq_imu_data_t *d)
{
    int v;
    for (v = 0; v < (int)IMUQ_STRESS_COUNT; ++v) {
        imuq_imu_data_t x;
        double *q = NULL;
        double *tru = NULL;
        int *mov = NULL;
        int rc = 0;
        int j;
        size_t k;
        if (imuq_stress_make(d, (imuq_stress_variant_t)v, &x) != 0) {
            (void)fprintf(stderr, "imuq-accuracy: stress variant %s of %s failed\n",
                          imuq_stress_name((imuq_stress_variant_t)v), a->trial[i]);
            return 1;
        }
        q = malloc(x.n * 4 * sizeof *q);
        tru = malloc(x.n * 4 * sizeof *tru);
        mov = malloc(x.n * sizeof *mov);
        rc = (q == NULL || tru == NULL || mov == NULL) ? 1 : 0;
        for (k = 0; rc == 0 && k < x.n; ++k) {
            memcpy(tru + 4 * k, x.rows[k].truth, 4 * sizeof *tru);
            mov[k] = x.rows[k].moving;
        }
        for (j = 0; rc == 0 && j < a->nf; ++j) {
            rc = run_filter(a->ad[j], &x, false, a->beta, q);
            a->st[i][j][v][0] = score_or_nan(q, tru, mov, x.n, false);
            if (rc == 0) {
                rc = run_filter(a->ad[j], &x, true, a->beta, q);
            }
            a->st[i][j][v][1] = score_or_nan(q, tru, mov, x.n, true);
        }
        free(q);
        free(tru);
        free(mov);
        imuq_imu_data_free(&x);
        if (rc != 0) {
            return rc;
        }
    }
    return 0;
}

/* loads trial i and scores it; 0, 1 (out of memory, filter) or 2 (malformed trial) */
static int score_trial(accuracy_t *a, int i)
{
    imuq_imu_data_t d;
    char err[IMUQ_CSV_ERR_LEN + 64];
    int rc;
    if (imuq_imu_csv_load(a->trial[i], &d, err, sizeof err) != 0) {
        (void)fprintf(stderr, "imuq-accuracy: %s\n", err);
        return 2;
    }
    rc = score_loaded_trial(a, i, &d);
    if (rc == 0 && a->stress) {
        rc = stress_trial(a, i, &d);
    }
    imuq_imu_data_free(&d);
    return rc;
}

static const char *trial_base(const accuracy_t *a, int t)
{
    const char *b = strrchr(a->trial[t], '/');
    return b ? b + 1 : a->trial[t];
}

/* " 02 | 07 | ..." (the two-digit trial numbers) */
static void print_trial_columns(FILE *f, const accuracy_t *a)
{
    int t;
    for (t = 0; t < a->nt; ++t) {
        (void)fprintf(f, " %.2s |", trial_base(a, t));
    }
}

static void print_rmse_table(FILE *f, const accuracy_t *a)
{
    int j;
    int t;
    (void)fprintf(f, "Total RMSE in degrees, BROAD metric (beta %.2f; 9D: BROAD-exact / heading-aligned; "
                     "6D: heading-aligned).\n\n| filter | mode |", (double)a->beta);
    print_trial_columns(f, a);
    (void)fprintf(f, " mean |\n|---|---|");
    for (t = 0; t <= a->nt; ++t) {
        (void)fprintf(f, "---|");
    }
    (void)fprintf(f, "\n");
    for (j = 0; j < a->nf; ++j) {
        double s1 = 0.0;
        double s2 = 0.0;
        double s3 = 0.0;
        (void)fprintf(f, "| %s | 9D |", a->fname[j]);
        for (t = 0; t < a->nt; ++t) {
            (void)fprintf(f, " %.2f / %.2f |", a->res[t][j].marg, a->res[t][j].marg_al);
            s1 += a->res[t][j].marg;
            s2 += a->res[t][j].marg_al;
        }
        (void)fprintf(f, " %.2f / %.2f |\n| %s | 6D |", s1 / a->nt, s2 / a->nt, a->fname[j]);
        for (t = 0; t < a->nt; ++t) {
            (void)fprintf(f, " %.2f |", a->res[t][j].imu_al);
            s3 += a->res[t][j].imu_al;
        }
        (void)fprintf(f, " %.2f |\n", s3 / a->nt);
    }
}

static void print_agreement_table(FILE *f, const accuracy_t *a, int j)
{
    int t;
    (void)fprintf(f, "\nLargest angle between %s and %s after the first 2 s (deg; target <= 0.1):\n\n"
                     "| mode |", a->fname[a->partner[j]], a->fname[j]);
    print_trial_columns(f, a);
    (void)fprintf(f, "\n|---|");
    for (t = 0; t < a->nt; ++t) {
        (void)fprintf(f, "---|");
    }
    (void)fprintf(f, "\n| 9D |");
    for (t = 0; t < a->nt; ++t) {
        (void)fprintf(f, " %.4f |", a->agree9[t][j]);
    }
    (void)fprintf(f, "\n| 6D |");
    for (t = 0; t < a->nt; ++t) {
        (void)fprintf(f, " %.4f |", a->agree6[t][j]);
    }
    (void)fprintf(f, "\n");
}

/* the stress matrix: per filter, trial x variant (9D / 6D aligned), and the means */
static void print_stress_table(FILE *f, const accuracy_t *a)
{
    int j;
    int t;
    int v;
    (void)fprintf(f, "\nStress matrix (../shared/tools/broad/stress.py definitions; total RMSE in degrees, "
                     "9D BROAD-exact / 6D heading-aligned).\n\n| filter | trial |");
    for (v = 0; v < (int)IMUQ_STRESS_COUNT; ++v) {
        (void)fprintf(f, " %s 9D | %s 6D |", imuq_stress_name((imuq_stress_variant_t)v),
                      imuq_stress_name((imuq_stress_variant_t)v));
    }
    (void)fprintf(f, "\n|---|---|");
    for (v = 0; v < (int)IMUQ_STRESS_COUNT; ++v) {
        (void)fprintf(f, "---|---|");
    }
    (void)fprintf(f, "\n");
    for (j = 0; j < a->nf; ++j) {
        double sum[IMUQ_STRESS_COUNT][2] = {{0.0, 0.0}};
        for (t = 0; t < a->nt; ++t) {
            (void)fprintf(f, "| %s | %.2s |", a->fname[j], trial_base(a, t));
            for (v = 0; v < (int)IMUQ_STRESS_COUNT; ++v) {
                (void)fprintf(f, " %.3f | %.3f |", a->st[t][j][v][0], a->st[t][j][v][1]);
                sum[v][0] += a->st[t][j][v][0];
                sum[v][1] += a->st[t][j][v][1];
            }
            (void)fprintf(f, "\n");
        }
        (void)fprintf(f, "| %s | **mean** |", a->fname[j]);
        for (v = 0; v < (int)IMUQ_STRESS_COUNT; ++v) {
            (void)fprintf(f, " **%.3f** | **%.3f** |", sum[v][0] / a->nt, sum[v][1] / a->nt);
        }
        (void)fprintf(f, "\n");
    }
}

/* the tables to f; write errors are found by the caller through ferror/fclose */
static void print_tables(FILE *f, const accuracy_t *a)
{
    int j;
    print_rmse_table(f, a);
    if (a->stress) {
        print_stress_table(f, a);
    }
    for (j = 0; j < a->nf; ++j) {
        if (a->partner[j] >= 0) {
            print_agreement_table(f, a, j);
        }
    }
}

/* the tables to a->md (when given); 0, or 1 when it cannot be written (message printed) */
static int write_markdown(const accuracy_t *a)
{
    FILE *fm;
    int bad;
    if (a->md == NULL) {
        return 0;
    }
    fm = fopen(a->md, "w");
    if (fm == NULL) {
        (void)fprintf(stderr, "imuq-accuracy: cannot write %s\n", a->md);
        return 1;
    }
    print_tables(fm, a);
    bad = ferror(fm) != 0;
    if (fclose(fm) != 0 || bad) {
        (void)fprintf(stderr, "imuq-accuracy: writing %s failed\n", a->md);
        return 1;
    }
    return 0;
}

/* the Madgwick row of trial i (name b) against the README reference; 1 when it is off */
static int check_reference(const accuracy_t *a, int i, int j, const char *b)
{
    int fail = 0;
    size_t r;
    for (r = 0; r < sizeof k_ref / sizeof k_ref[0]; ++r) {
        if (strncmp(b, k_ref[r].prefix, 3) == 0 &&
            (!(fabs(a->res[i][j].marg - k_ref[r].marg) <= 0.02) ||
             !(fabs(a->res[i][j].imu_al - k_ref[r].imu_aligned) <= 0.02))) {
            (void)fprintf(stderr, "accuracy: FAIL %s: madgwick %.3f / %.3f, reference %.2f / %.2f\n", b,
                          a->res[i][j].marg, a->res[i][j].imu_al, k_ref[r].marg, k_ref[r].imu_aligned);
            fail = 1;
        }
    }
    return fail;
}

/* fixed/float agreement and reference rows; 1 when any check fails (messages printed) */
// NOLINTNEXTLINE(readability-function-cognitive-complexity): one loop over trials, filters and stress cells with a message per failed check
static int check_results(const accuracy_t *a)
{
    int fail = 0;
    int i;
    int j;
    for (i = 0; i < a->nt; ++i) {
        const char *b = trial_base(a, i);
        for (j = 0; j < a->nf; ++j) {
            if (a->partner[j] >= 0 && (!(a->agree9[i][j] <= 0.1) || !(a->agree6[i][j] <= 0.1))) {
                (void)fprintf(stderr, "accuracy: FAIL %s: %s vs %s differ by %.4f (9D) / %.4f (6D) deg\n", b,
                              a->fname[j], a->fname[a->partner[j]], a->agree9[i][j], a->agree6[i][j]);
                fail = 1;
            }
            if (a->stress && a->partner[j] >= 0) {
                int v;
                int k;
                for (v = 0; v < (int)IMUQ_STRESS_COUNT; ++v) {
                    for (k = 0; k < 2; ++k) {
                        const double d = fabs(a->st[i][j][v][k] - a->st[i][a->partner[j]][v][k]);
                        if (!(d <= 0.1)) {
                            (void)fprintf(stderr, "accuracy: FAIL %s %s %s: %s %.3f vs %s %.3f deg\n", b,
                                          imuq_stress_name((imuq_stress_variant_t)v), k ? "6D" : "9D",
                                          a->fname[j], a->st[i][j][v][k], a->fname[a->partner[j]],
                                          a->st[i][a->partner[j]][v][k]);
                            fail = 1;
                        }
                    }
                }
            }
            if (strcmp(a->fname[j], "madgwick") == 0 && !(fabs((double)a->beta - 0.12) > 1e-6)) {
                fail |= check_reference(a, i, j, b);
            }
        }
    }
    return fail;
}

int main(int argc, char **argv)
{
    static accuracy_t a; /* large (results of every trial x filter): not on the stack */
    int rc;
    int fail;
    int i;

    (void)snprintf(a.filters_buf, sizeof a.filters_buf, "%s", "madgwick,madgwick-fixed");
    a.beta = 0.12f;
    rc = parse_args(&a, argc, argv);
    if (rc == 0) {
        rc = parse_filters(&a);
    }
    if (rc == 0) {
        rc = list_trials(&a);
    }
    for (i = 0; rc == 0 && i < a.nt; ++i) {
        rc = score_trial(&a, i);
    }
    if (rc == 0) {
        rc = write_markdown(&a);
    }
    if (rc != 0) {
        free_trials(&a);
        return rc;
    }
    print_tables(stdout, &a);
    fail = check_results(&a);
    (void)printf("\naccuracy: %s\n", fail ? "FAILED (see above)" : "all checks passed (reference rows within 0.02 deg, fixed/float within 0.1 deg, with --stress on every stress cell too)");
    free_trials(&a);
    if (fflush(stdout) != 0 || ferror(stdout) != 0) {
        (void)fprintf(stderr, "imuq-accuracy: writing stdout failed\n");
        return 1;
    }
    return fail;
}
