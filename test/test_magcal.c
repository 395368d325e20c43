/* Online magnetometer calibrator (magcal.h) on synthetic data: the targets of issue 16
 * (0.3 deg rms after soft + hard iron, fit error <= 1 %, 4-parameter fit within 0.1 deg,
 * degenerate data never accepted), acceptance rules and the bounded state. */
#include <math.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/sensor_synth.h"

void setUp(void) {}
void tearDown(void) {}

#define FIELD_UT 50.0
#define NOISE_REL 0.005 /* 0.5 % of the field, per component */
#define N_SAMPLES 500
#define STEPS_PER_SAMPLE 2

static imuq_magcal_f32_t cal;

/* 500 samples spread over the sphere, noisy, each followed by solver steps, then steps until
 * the solver is idle for a full cycle. */
static void feed(syn_rng_t *r, const syn_distortion_t *d, double field, double noise)
{
    unsigned i;
    unsigned k;
    for (i = 0u; i < N_SAMPLES; i++) {
        double m[3];
        double u[3];
        syn_dir(r, m);
        for (k = 0u; k < 3u; k++) {
            m[k] *= field;
        }
        syn_apply(d, m, u);
        for (k = 0u; k < 3u; k++) {
            u[k] += noise * field * syn_gauss(r);
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_add_f32(&cal, syn_vec(u)));
        for (k = 0u; k < STEPS_PER_SAMPLE; k++) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_step_f32(&cal));
        }
    }
    for (k = 0u; k < 400u; k++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_step_f32(&cal));
    }
}

/* rms angle (deg) of calibrated noise-free directions against the truth */
static double rms_deg(syn_rng_t *r, const syn_distortion_t *d, double field)
{
    imuq_mag_model_f32_t m;
    double sum = 0.0;
    unsigned i;
    const unsigned n = 1000u;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_model_f32(&cal, &m));
    for (i = 0u; i < n; i++) {
        double t[3];
        double u[3];
        imuq_vec3_f32_t c;
        unsigned k;
        syn_dir(r, t);
        for (k = 0u; k < 3u; k++) {
            u[k] = t[k] * field;
        }
        {
            double tmp[3];
            syn_apply(d, u, tmp);
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_f32(&m, syn_vec(tmp), &c));
        }
        {
            double a = syn_angle_deg(c, t);
            sum += a * a;
        }
    }
    return sqrt(sum / (double)n);
}

static void test_magcal_SoftAndHardIron_DirectionsWithin0p3DegRms(void)
{
    uint64_t seed;
    double worst = 0.0;
    for (seed = 1u; seed <= 10u; seed++) {
        syn_rng_t r = { seed * 7919u };
        syn_distortion_t d;
        imuq_magcal_info_t info;
        double e;
        syn_random_distortion(&r, FIELD_UT, &d);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
        feed(&r, &d, FIELD_UT, NOISE_REL);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
        TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_CALIBRATED, info.state);
        TEST_ASSERT_EQUAL_INT(10, info.params);
        TEST_ASSERT_TRUE(info.fit_error_pct <= 1.0f);
        TEST_ASSERT_TRUE(info.fit_error_pct > 0.1f); /* the 0.5 % noise is visible */
        { /* det(W^-1) = 1: the fitted field is B cbrt(det W) */
            const double *w = d.w;
            double det = w[0] * (w[4] * w[8] - w[5] * w[7]) - w[1] * (w[3] * w[8] - w[5] * w[6]) +
                         w[2] * (w[3] * w[7] - w[4] * w[6]);
            TEST_ASSERT_FLOAT_WITHIN(0.25, FIELD_UT * cbrt(det), info.field_ut);
        }
        e = rms_deg(&r, &d, FIELD_UT);
        imuq_test_printf("  seed %u: %.3f deg, fit error %.2f %%\n", (unsigned)seed, e, (double)info.fit_error_pct);
        worst = (e > worst) ? e : worst;
        TEST_ASSERT_TRUE(e <= 0.3);
    }
    imuq_test_printf("  worst rms over 10 distortions: %.3f deg\n", worst);
}

/* Issue target 0.1 deg: each bin's field strength is a running mean (up to 8 samples), so the
 * centre is no longer limited by one noisy sample per bin (measured 0.025-0.080 deg; 0.055-0.136
 * with the newest sample alone), see docs/calibration.md. */
/* the 0.1 deg holds from the default 96 bins up; 54 bins (GRID 3, the small-state
 * option) keep fewer points: 0.04-0.11 deg */
#if IMUQ_MAGCAL_GRID >= 4
#define FOUR_PARAM_MAX_DEG 0.1
#else
#define FOUR_PARAM_MAX_DEG 0.15
#endif

static void test_magcal_HardIronOnly_FourParamWithin0p1Deg(void)
{
    uint64_t seed;
    imuq_magcal_config_f32_t cfg = imuq_magcal_default_config_f32;
    cfg.max_params = 4u;
    for (seed = 1u; seed <= 5u; seed++) {
        syn_rng_t r = { seed * 104729u };
        syn_distortion_t d;
        const double one[3] = { 1.0, 1.0, 1.0 };
        const double id[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
        double v[3];
        double dir[3];
        imuq_magcal_info_t info;
        unsigned k;
        double e;
        syn_dir(&r, dir);
        for (k = 0u; k < 3u; k++) {
            v[k] = 2.0 * FIELD_UT * dir[k]; /* hard iron twice the field */
        }
        syn_distortion(one, id, v, &d);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &cfg));
        feed(&r, &d, FIELD_UT, NOISE_REL);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
        TEST_ASSERT_EQUAL_INT(4, info.params);
        e = rms_deg(&r, &d, FIELD_UT);
        imuq_test_printf("  seed %u: %.4f deg\n", (unsigned)seed, e);
        TEST_ASSERT_TRUE(e <= FOUR_PARAM_MAX_DEG);
    }
}

/* 3000 noisy samples on a ring: field (h cos a, h sin a, v) FIELD_UT, a stepping by 2 pi / period
 * (v = 0: a great circle, one plane; v != 0: a cone), two solver steps each */
static void feed_ring(syn_rng_t *r, const syn_distortion_t *d, double h, double v, double period)
{
    unsigned i;
    unsigned k;
    for (i = 0u; i < 3000u; i++) {
        double a = 6.283185307179586 * (double)i / period;
        double m[3] = { h * FIELD_UT * cos(a), h * FIELD_UT * sin(a), v * FIELD_UT };
        double u[3];
        syn_apply(d, m, u);
        for (k = 0u; k < 3u; k++) {
            u[k] += NOISE_REL * FIELD_UT * syn_gauss(r);
        }
        (void)imuq_magcal_add_f32(&cal, syn_vec(u));
        (void)imuq_magcal_step_f32(&cal);
        (void)imuq_magcal_step_f32(&cal);
    }
}

/* samples on a great circle (rotation about one axis, field in the plane), noisy */
static void test_magcal_OnePlane_NeverAccepted(void)
{
    syn_rng_t r = { 42u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    syn_random_distortion(&r, FIELD_UT, &d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    feed_ring(&r, &d, 1.0, 0.0, 97.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_COLLECTING, info.state);
    TEST_ASSERT_EQUAL_UINT(0u, info.accepted);
}

/* a cone: heading rotation only, the field at 60 deg dip (a small circle) */
static void test_magcal_OneCone_NeverAccepted(void)
{
    syn_rng_t r = { 43u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    syn_random_distortion(&r, FIELD_UT, &d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    feed_ring(&r, &d, 0.5, -0.866, 89.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(0u, info.accepted);
}

static void test_magcal_OneDirection_NeverAccepted(void)
{
    syn_rng_t r = { 44u };
    imuq_magcal_info_t info;
    unsigned i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    for (i = 0u; i < 2000u; i++) {
        imuq_vec3_f32_t u = { 20.0f + (float)(0.25 * syn_gauss(&r)), -35.0f + (float)(0.25 * syn_gauss(&r)),
                              40.0f + (float)(0.25 * syn_gauss(&r)) };
        (void)imuq_magcal_add_f32(&cal, u);
        (void)imuq_magcal_step_f32(&cal);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(0u, info.accepted);
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_COLLECTING, info.state);
}

static void test_magcal_FieldBelowPlausible_NeverAccepted(void)
{
    syn_rng_t r = { 45u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    syn_random_distortion(&r, 10.0, &d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    feed(&r, &d, 10.0, NOISE_REL); /* 10 uT: below field_min_ut = 15 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(0u, info.accepted);
    TEST_ASSERT_TRUE(info.solves > 0u);
}

static void test_magcal_SoftIronBeyondConditionBound_NeverAccepted(void)
{
    syn_rng_t r = { 46u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    const double s[3] = { 0.45, 1.0, 1.5 }; /* condition 3.3 > cond_max 3 */
    const double id[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    const double v[3] = { 10.0, 5.0, -3.0 };
    syn_distortion(s, id, v, &d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    feed(&r, &d, FIELD_UT, NOISE_REL);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_COLLECTING, info.state);
}

/* a stored exact solution is not replaced by fits of noisy data that are no better */
static void test_magcal_StoredExactModel_NotReplacedByNoWorseFit(void)
{
    syn_rng_t r = { 47u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    imuq_mag_model_f32_t m;
    const double one[3] = { 1.0, 1.0, 1.0 };
    const double id[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    const double v[3] = { 20.0, -35.0, 10.0 };
    syn_distortion(one, id, v, &d);
    imuq_mag_model_identity_f32(&m);
    m.hard_iron.x = 20.0f;
    m.hard_iron.y = -35.0f;
    m.hard_iron.z = 10.0f;
    m.field = (float)FIELD_UT;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_set_model_f32(&cal, &m, 10u, 0.5f));
    feed(&r, &d, FIELD_UT, NOISE_REL);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_UINT(0u, info.accepted);
    TEST_ASSERT_TRUE(info.solves > 0u);
    /* re-evaluated on the samples: no longer the 0.5 % given to set_model, and what the 0.5 %
     * noise leaves after the bins' averaging (0.1-0.5 % at GRID 3-5) */
    TEST_ASSERT_TRUE(fabs((double)info.fit_error_pct - 0.5) > 1e-4);
    TEST_ASSERT_TRUE(info.fit_error_pct > 0.05f && info.fit_error_pct < 1.0f);
}

/* a solve is spread over calls: accumulate, solve and evaluate phases take several steps */
static void test_magcal_Solve_SpreadOverSeveralCalls(void)
{
    syn_rng_t r = { 48u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    unsigned i;
    unsigned steps = 0u;
    syn_random_distortion(&r, FIELD_UT, &d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    for (i = 0u; i < N_SAMPLES; i++) {
        double m[3];
        double u[3];
        syn_dir(&r, m);
        m[0] *= FIELD_UT;
        m[1] *= FIELD_UT;
        m[2] *= FIELD_UT;
        syn_apply(&d, m, u);
        (void)imuq_magcal_add_f32(&cal, syn_vec(u));
    }
    do {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_step_f32(&cal));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
        steps++;
    } while (info.solves == 0u && steps < 1000u);
    /* 1 start + BINS/CHUNK accumulate + >= 1 solve + BINS/CHUNK evaluate */
    TEST_ASSERT_TRUE(steps >= 2u + 2u * (unsigned)(IMUQ_MAGCAL_BINS / IMUQ_MAGCAL_CHUNK));
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_CALIBRATED, info.state);
    TEST_ASSERT_TRUE(info.fit_error_pct < 0.05f); /* noise-free */
}

static void test_magcal_State_Within2KB(void)
{
    TEST_ASSERT_TRUE(IMUQ_MAGCAL_GRID > 4 || sizeof(imuq_magcal_f32_t) <= 2048u);
    TEST_ASSERT_EQUAL_INT(6 * IMUQ_MAGCAL_GRID * IMUQ_MAGCAL_GRID, IMUQ_MAGCAL_BINS);
    imuq_test_printf("  sizeof(imuq_magcal_f32_t) = %u bytes, %d bins\n", (unsigned)sizeof(imuq_magcal_f32_t),
                     IMUQ_MAGCAL_BINS);
}

static void test_magcal_Reset_ForgetsSolution(void)
{
    syn_rng_t r = { 49u };
    syn_distortion_t d;
    imuq_magcal_info_t info;
    syn_random_distortion(&r, FIELD_UT, &d);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_init_f32(&cal, &imuq_magcal_default_config_f32));
    feed(&r, &d, FIELD_UT, NOISE_REL);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_CALIBRATED, info.state);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_reset_f32(&cal));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_magcal_get_info_f32(&cal, &info));
    TEST_ASSERT_EQUAL_INT(IMUQ_MAGCAL_COLLECTING, info.state);
    TEST_ASSERT_EQUAL_UINT(0u, info.samples);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 0.0, info.coverage_pct);
}

static void test_magcal_BadConfig_Rejected(void)
{
    imuq_magcal_config_f32_t c = imuq_magcal_default_config_f32;
    c.field_max_ut = c.field_min_ut;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_magcal_step_f32(&cal));
    c = imuq_magcal_default_config_f32;
    c.max_params = 6u;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    c = imuq_magcal_default_config_f32;
    c.cover_10_pct = 20.0f; /* below cover_7_pct */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
    c = imuq_magcal_default_config_f32;
    c.min_bins = 9u;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_magcal_init_f32(&cal, &c));
}

int main(void)
{
    imuq_test_begin("test_magcal");
    RUN_TEST(test_magcal_SoftAndHardIron_DirectionsWithin0p3DegRms);
    RUN_TEST(test_magcal_HardIronOnly_FourParamWithin0p1Deg);
    RUN_TEST(test_magcal_OnePlane_NeverAccepted);
    RUN_TEST(test_magcal_OneCone_NeverAccepted);
    RUN_TEST(test_magcal_OneDirection_NeverAccepted);
    RUN_TEST(test_magcal_FieldBelowPlausible_NeverAccepted);
    RUN_TEST(test_magcal_SoftIronBeyondConditionBound_NeverAccepted);
    RUN_TEST(test_magcal_StoredExactModel_NotReplacedByNoWorseFit);
    RUN_TEST(test_magcal_Solve_SpreadOverSeveralCalls);
    RUN_TEST(test_magcal_State_Within2KB);
    RUN_TEST(test_magcal_Reset_ForgetsSolution);
    RUN_TEST(test_magcal_BadConfig_Rejected);
    return imuq_test_end();
}
