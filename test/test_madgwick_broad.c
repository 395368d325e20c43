/* Host suite: the replay CSV reader (host_sim/sim/imu_csv.h), the BROAD metric
 * (host_sim/metric/broad_metric.h), and the Madgwick filters through their adapters replayed on a
 * short BROAD excerpt (test/data/broad_07_excerpt.csv, see test/data/README.md) with pinned
 * RMSE values. Runs from the repository top (make test). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metric/broad_metric.h"
#include "sim/filter_adapter.h"
#include "sim/imu_csv.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define EXCERPT "test/data/broad_07_excerpt.csv"
#define PI 3.14159265358979323846

/* a scratch file in the system's temporary directory (a host suite: the build tree may not
 * exist when ctest runs it from a fresh CMake build) */
static const char *tmp_csv(const char *content)
{
    static char path[512];
    const char *dir = getenv("TMPDIR");
    FILE *f;
    (void)snprintf(path, sizeof path, "%s/imuq_madgwick_broad_tmp.csv",
                   (dir != NULL && dir[0] != '\0') ? dir : "/tmp");
    f = fopen(path, "w");
    TEST_ASSERT_NOT_NULL(f);
    fputs(content, f);
    fclose(f);
    return path;
}

/* ---- CSV reader ---------------------------------------------------------------------------- */
static void test_csv_ColumnsByNameAnyOrder_ExtraColumnsIgnored(void)
{
    imuq_imu_data_t d;
    char err[600];
    const char *p = tmp_csv("az,extra,t,gx,gy,gz,ax,ay\r\n9.8,x,0.0,0.1,0.2,0.3,1,2\r\n\n9.7,y,0.01,nan,0,0,1,2\n");
    TEST_ASSERT_EQUAL_INT(0, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT(2u, d.n);
    TEST_ASSERT_FALSE(d.has_mag);
    TEST_ASSERT_FALSE(d.has_truth);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 9.8, d.rows[0].acc[2]);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.2, d.rows[0].gyr[1]);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.01, d.rows[1].t);
    TEST_ASSERT_TRUE(isnan(d.rows[1].gyr[0])); /* sensor NaN is data, the filter rejects it */
    TEST_ASSERT_EQUAL_UINT(4u, d.rows[1].line);
    imuq_imu_data_free(&d);
}

static void test_csv_MalformedLine_ErrorNamesTheLine(void)
{
    imuq_imu_data_t d;
    char err[600];
    const char *p = tmp_csv("t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,1\n0.1,0,0,0,0,1\n");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, ":3:"));
    TEST_ASSERT_NOT_NULL(strstr(err, "6 fields"));
    TEST_ASSERT_NULL(d.rows);
    p = tmp_csv("t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,1\n0,0,0,0,0,0,1\n0.1,0,0,zero,0,0,1\n");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, ":4:"));
    TEST_ASSERT_NOT_NULL(strstr(err, "'gz'"));
    p = tmp_csv("t,gx,gy,gz,ax,ay,az\nnan,0,0,0,0,0,1\n");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, ":2:"));
}

static void test_csv_MissingColumns_AreAllListed(void)
{
    imuq_imu_data_t d;
    char err[600];
    const char *p = tmp_csv("t,gx,gz,ax,ay\n0,0,0,0,0\n");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "missing columns: gy, az"));
    p = tmp_csv("t,gx,gy,gz,ax,ay,az,mx,my\n0,0,0,0,0,0,1,1,1\n");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "mz"));
    p = tmp_csv("");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "empty"));
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load("build/test/does-not-exist.csv", &d, err, sizeof err));
    p = tmp_csv("\n\nt,gx,gy,ax,ay,az\n0,0,0,0,0,1\n"); /* the header's own line is named */
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, ":3: missing column: gz"));
    {
        static const char nul[] = "t,gx,gy,gz,ax,ay,az\n0,0,0\0,0,0,0,1\n";
        const char *pn = tmp_csv("");
        FILE *f = fopen(pn, "wb");
        TEST_ASSERT_NOT_NULL(f);
        TEST_ASSERT_EQUAL_UINT(sizeof nul - 1u, fwrite(nul, 1, sizeof nul - 1u, f));
        fclose(f);
        TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(pn, &d, err, sizeof err));
        TEST_ASSERT_NOT_NULL(strstr(err, ":2: NUL"));
    }
    p = tmp_csv("t,gx,gx,gz,ax,ay,az\n");
    TEST_ASSERT_EQUAL_INT(-1, imuq_imu_csv_load(p, &d, err, sizeof err));
    TEST_ASSERT_NOT_NULL(strstr(err, "twice"));
}

/* ---- BROAD metric -------------------------------------------------------------------------- */
static void qmul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* est = err (x) truth for a fixed earth-frame error: the metric must return its angles */
static void test_broadMetric_KnownErrors_GiveTheirAngles(void)
{
    enum { N = 50 };
    double est[4 * N], tru[4 * N];
    int mov[N], i;
    imuq_broad_result_t r;
    const double yaw10[4] = {cos(5.0 * PI / 180.0), 0.0, 0.0, sin(5.0 * PI / 180.0)};
    const double tilt5[4] = {cos(2.5 * PI / 180.0), sin(2.5 * PI / 180.0), 0.0, 0.0};
    for (i = 0; i < N; ++i) {
        const double t[4] = {cos(0.1 * i), sin(0.1 * i) * 0.6, sin(0.1 * i) * 0.8, 0.0};
        memcpy(tru + 4 * i, t, sizeof t);
        qmul(yaw10, t, est + 4 * i);
        mov[i] = 1;
    }
    TEST_ASSERT_EQUAL_INT(0, imuq_broad_score(est, tru, mov, N, false, &r));
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 10.0, r.total_rmse_deg);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 10.0, r.heading_rmse_deg);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.0, r.inclination_rmse_deg);
    TEST_ASSERT_EQUAL_UINT(N, r.n_scored);
    TEST_ASSERT_EQUAL_INT(0, imuq_broad_score(est, tru, mov, N, true, &r));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.0, r.total_rmse_deg);
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 10.0, fabs(r.heading_offset_deg));
    for (i = 0; i < N; ++i) {
        qmul(tilt5, tru + 4 * i, est + 4 * i);
    }
    /* rows not moving or with NaN truth are not scored; q and -q are the same */
    mov[0] = 0;
    tru[4] = (double)NAN;
    est[8] = -est[8];
    est[9] = -est[9];
    est[10] = -est[10];
    est[11] = -est[11];
    TEST_ASSERT_EQUAL_INT(0, imuq_broad_score(est, tru, mov, N, false, &r));
    TEST_ASSERT_EQUAL_UINT(N - 2, r.n_scored);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 5.0, r.total_rmse_deg);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 5.0, r.inclination_rmse_deg);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.0, r.heading_rmse_deg);
    est[12] = (double)NAN; /* a scored row with a bad estimate is an error */
    TEST_ASSERT_EQUAL_INT(-1, imuq_broad_score(est, tru, mov, N, false, &r));
    for (i = 0; i < N; ++i) {
        mov[i] = 0;
    }
    TEST_ASSERT_EQUAL_INT(-1, imuq_broad_score(est, tru, mov, N, false, &r));
}

/* ---- the excerpt ------------------------------------------------------------------------- */
typedef struct {
    double marg, imu_aligned;
    double *q9, *q6;
} replay_t;

static void replay(const imuq_imu_data_t *d, const char *name, int six_d, double *q)
{
    const imuq_filter_adapter_t *ad = imuq_filter_find(name);
    imuq_filter_options_t opt = imuq_filter_default_options();
    char err[200];
    void *f;
    size_t k;
    TEST_ASSERT_NOT_NULL(ad);
    opt.beta = 0.12f;
    opt.six_d = six_d != 0;
    opt.rate_hz = 2000.0f / 7.0f;
    f = ad->create(&opt, err, sizeof err);
    TEST_ASSERT_NOT_NULL(f);
    for (k = 0; k < d->n; ++k) {
        imuq_filter_sample_t s;
        imuq_quat_f32_t e;
        int j;
        const float dt = (float)(k > 0 ? d->rows[k].t - d->rows[k - 1].t : d->rows[1].t - d->rows[0].t);
        for (j = 0; j < 3; ++j) {
            s.gyr[j] = d->rows[k].gyr[j];
            s.acc[j] = d->rows[k].acc[j];
            s.mag[j] = d->rows[k].mag[j];
        }
        s.has_mag = !six_d;
        TEST_ASSERT_EQUAL_INT(0, ad->update(f, &s, dt));
        e = ad->quat(f);
        q[4 * k] = (double)e.w;
        q[4 * k + 1] = (double)e.x;
        q[4 * k + 2] = (double)e.y;
        q[4 * k + 3] = (double)e.z;
    }
    TEST_ASSERT_TRUE(ad->flags(f) & 1u);
    ad->destroy(f);
}

static void score_excerpt(const char *name, double *marg, double *imu_al, double *max_vs_float)
{
    imuq_imu_data_t d;
    char err[600];
    double *q9, *q6, *qf = NULL, *tru;
    int *mov;
    size_t k;
    imuq_broad_result_t r;
    TEST_ASSERT_EQUAL_INT(0, imuq_imu_csv_load(EXCERPT, &d, err, sizeof err));
    TEST_ASSERT_TRUE(d.has_mag && d.has_truth);
    TEST_ASSERT_EQUAL_UINT(14500u, d.n);
    q9 = malloc(d.n * 4 * sizeof *q9);
    q6 = malloc(d.n * 4 * sizeof *q6);
    tru = malloc(d.n * 4 * sizeof *tru);
    mov = malloc(d.n * sizeof *mov);
    TEST_ASSERT_TRUE(q9 && q6 && tru && mov);
    for (k = 0; k < d.n; ++k) {
        memcpy(tru + 4 * k, d.rows[k].truth, 4 * sizeof *tru);
        mov[k] = d.rows[k].moving;
    }
    replay(&d, name, 0, q9);
    replay(&d, name, 1, q6);
    TEST_ASSERT_EQUAL_INT(0, imuq_broad_score(q9, tru, mov, d.n, false, &r));
    *marg = r.total_rmse_deg;
    TEST_ASSERT_EQUAL_INT(0, imuq_broad_score(q6, tru, mov, d.n, true, &r));
    *imu_al = r.total_rmse_deg;
    if (max_vs_float != NULL) {
        int mode;
        *max_vs_float = 0.0;
        qf = malloc(d.n * 4 * sizeof *qf);
        TEST_ASSERT_NOT_NULL(qf);
        for (mode = 0; mode < 2; ++mode) {
            const double *qx = mode ? q6 : q9;
            replay(&d, "madgwick", mode, qf);
            for (k = 0; k < d.n; ++k) {
                const double a = imuq_test_quat_angle(qx + 4 * k, qf + 4 * k) * 180.0 / PI;
                if (d.rows[k].t - d.rows[0].t > 2.0 && a > *max_vs_float) {
                    *max_vs_float = a;
                }
            }
        }
    }
    free(qf);
    free(q9);
    free(q6);
    free(tru);
    free(mov);
    imuq_imu_data_free(&d);
}

/* Pinned on this excerpt (BROAD trial 07, 51 s from 7 s before the motion starts), beta 0.12.
 * A change of the filter arithmetic that moves these by more than 0.005 deg is a regression to
 * look at (the full-trial figures are in docs/filter.md, `make accuracy`). */
static void test_broadExcerpt_Float_PinnedRmse(void)
{
    double marg, imu;
    score_excerpt("madgwick", &marg, &imu, NULL);
    imuq_test_printf("  excerpt, float: 9D %.4f deg, 6D aligned %.4f deg\n", marg, imu);
    TEST_ASSERT_FLOAT_WITHIN(0.005, 3.6942, marg);
    TEST_ASSERT_FLOAT_WITHIN(0.005, 3.0104, imu);
}

static void test_broadExcerpt_Fixed_PinnedRmseAndAgreement(void)
{
    double marg, imu, agree;
    score_excerpt("madgwick-fixed", &marg, &imu, &agree);
    imuq_test_printf("  excerpt, fixed: 9D %.4f deg, 6D aligned %.4f deg, max vs float %.4f deg\n", marg, imu, agree);
    TEST_ASSERT_FLOAT_WITHIN(0.005, 3.6942, marg);
    TEST_ASSERT_FLOAT_WITHIN(0.005, 3.0104, imu);
    TEST_ASSERT_TRUE(agree <= 0.1);
}

int main(void)
{
    imuq_test_begin("test_madgwick_broad");
    RUN_TEST(test_csv_ColumnsByNameAnyOrder_ExtraColumnsIgnored);
    RUN_TEST(test_csv_MalformedLine_ErrorNamesTheLine);
    RUN_TEST(test_csv_MissingColumns_AreAllListed);
    RUN_TEST(test_broadMetric_KnownErrors_GiveTheirAngles);
    RUN_TEST(test_broadExcerpt_Float_PinnedRmse);
    RUN_TEST(test_broadExcerpt_Fixed_PinnedRmseAndAgreement);
    return imuq_test_end();
}
