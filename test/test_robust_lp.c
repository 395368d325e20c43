/* The robust filter's float32 0.1 Hz Butterworth low-pass against a double-precision
 * reference (the textbook direct-form biquad with the same bilinear-transform coefficients,
 * computed in double): step, step on a large offset, ramp and a noisy 10^6-sample run at the
 * BROAD rate (286 Hz, tau 3 s: poles within 0.2 % of 1). A direct-form biquad computed in
 * float32 is run alongside to show why the increment form exists. */
#include <math.h>
#include <stdint.h>

#include "imuq/robust_f32.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define TAU 3.0
#define DT 0.0035
#define N_LONG 1000000L

typedef struct {
    double b0, b1, b2, a1, a2;
    double x1, x2, y1, y2;
} biquad_d;

static biquad_d biquad_d_init(double tau, double dt, double y0)
{
    biquad_d f;
    const double c = tan(0.5 * dt * sqrt(2.0) / tau);
    const double d = 1.0 + sqrt(2.0) * c + c * c;
    f.b0 = c * c / d;
    f.b1 = 2.0 * f.b0;
    f.b2 = f.b0;
    f.a1 = 2.0 * (c * c - 1.0) / d;
    f.a2 = (1.0 - sqrt(2.0) * c + c * c) / d;
    f.x1 = f.x2 = f.y1 = f.y2 = y0;
    return f;
}

static double biquad_d_step(biquad_d *f, double x)
{
    const double y = f->b0 * x + f->b1 * f->x1 + f->b2 * f->x2 - f->a1 * f->y1 - f->a2 * f->y2;
    f->x2 = f->x1;
    f->x1 = x;
    f->y2 = f->y1;
    f->y1 = y;
    return y;
}

/* the same direct form in float32 (coefficients rounded from double) */
typedef struct {
    float b0, b1, b2, a1, a2;
    float x1, x2, y1, y2;
} biquad_f;

static biquad_f biquad_f_init(const biquad_d *d, float y0)
{
    biquad_f f;
    f.b0 = (float)d->b0;
    f.b1 = (float)d->b1;
    f.b2 = (float)d->b2;
    f.a1 = (float)d->a1;
    f.a2 = (float)d->a2;
    f.x1 = f.x2 = f.y1 = f.y2 = y0;
    return f;
}

static float biquad_f_step(biquad_f *f, float x)
{
    const float y = f->b0 * x + f->b1 * f->x1 + f->b2 * f->x2 - f->a1 * f->y1 - f->a2 * f->y2;
    f->x2 = f->x1;
    f->x1 = x;
    f->y2 = f->y1;
    f->y1 = y;
    return y;
}

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s;
}

typedef double (*input_fn)(long n, uint32_t *rng);

typedef struct {
    double max_err;     /* max |float - double| over the run, input units */
    double max_err_df;  /* the same for the float32 direct form */
    double final_err;   /* |float - double| at the end */
} run_result;

static run_result run(input_fn in, double y0, long n)
{
    imuq_robust_lp2_f32_t lp;
    biquad_d ref = biquad_d_init(TAU, DT, y0);
    biquad_f df = biquad_f_init(&ref, (float)y0);
    run_result r = {0.0, 0.0, 0.0};
    uint32_t rng = 12345u;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_lp2_init_f32(&lp, (float)TAU, (float)DT, (float)y0));
    for (long k = 0; k < n; ++k) {
        const double x = in(k, &rng);
        const double yd = biquad_d_step(&ref, (double)(float)x); /* same rounded input */
        const double yf = (double)imuq_robust_lp2_step_f32(&lp, (float)x);
        const double ydf = (double)biquad_f_step(&df, (float)x);
        if (fabs(yf - yd) > r.max_err) {
            r.max_err = fabs(yf - yd);
        }
        if (fabs(ydf - yd) > r.max_err_df) {
            r.max_err_df = fabs(ydf - yd);
        }
        r.final_err = fabs(yf - yd);
    }
    return r;
}

static double in_step(long n, uint32_t *rng)
{
    (void)n;
    (void)rng;
    return 9.81;
}

static double in_small_step(long n, uint32_t *rng)
{
    (void)rng;
    return n < 1000 ? 9.81 : 9.82;
}

static double in_ramp(long n, uint32_t *rng)
{
    (void)rng;
    return 9.81 + 1e-5 * (double)n; /* 2.9e-3 (m/s^2)/s, reaching 19.8 at 1e6 samples */
}

static double in_noisy(long n, uint32_t *rng)
{
    /* gravity-sized offset, a slow 0.02 Hz wave and +-3 uniform noise */
    const double u = (double)(lcg(rng) >> 8) / 16777216.0 - 0.5;
    return 9.81 + 0.3 * sin(2.0 * 3.14159265358979 * 0.02 * DT * (double)n) + 6.0 * u;
}

static void test_lp2_StepFromZero_MatchesDoubleReference(void)
{
    const run_result r = run(in_step, 0.0, N_LONG);
    imuq_test_printf("    step 0 -> 9.81: max err %.3g, direct-form float32 %.3g\n", r.max_err,
                     r.max_err_df);
    TEST_ASSERT_TRUE(r.max_err < 3e-6);
    TEST_ASSERT_TRUE(r.final_err < 2e-6);
}

static void test_lp2_SmallStepOnGravity_MatchesDoubleReference(void)
{
    const run_result r = run(in_small_step, 9.81, N_LONG);
    imuq_test_printf("    step 9.81 -> 9.82: max err %.3g, direct-form float32 %.3g\n", r.max_err,
                     r.max_err_df);
    TEST_ASSERT_TRUE(r.max_err < 3e-6);
    TEST_ASSERT_TRUE(r.final_err < 2e-6);
    /* the reason for the formulation: the float32 direct form is far off */
    TEST_ASSERT_TRUE(r.max_err_df > 1000.0 * r.max_err);
}

static void test_lp2_Ramp_MatchesDoubleReference(void)
{
    const run_result r = run(in_ramp, 9.81, N_LONG);
    imuq_test_printf("    ramp 9.81 -> 19.8: max err %.3g, direct-form float32 %.3g\n", r.max_err,
                     r.max_err_df);
    TEST_ASSERT_TRUE(r.max_err < 5e-6);
}

static void test_lp2_NoisyMillionSamples_MatchesDoubleReference(void)
{
    const run_result r = run(in_noisy, 9.81, N_LONG);
    imuq_test_printf("    noisy 1e6 samples: max err %.3g, direct-form float32 %.3g\n", r.max_err,
                     r.max_err_df);
    TEST_ASSERT_TRUE(r.max_err < 5e-6);
    TEST_ASSERT_TRUE(r.max_err_df > 1000.0 * r.max_err);
}

static void test_lp2_DcGainIsOneAndCutoffAsConfigured(void)
{
    /* steady-state amplitude of a sine at f_c = sqrt(2)/(2 pi tau) is 1/sqrt(2) (-3 dB) */
    imuq_robust_lp2_f32_t lp;
    const double fc = sqrt(2.0) / (2.0 * 3.14159265358979 * TAU);
    double peak = 0.0;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_lp2_init_f32(&lp, (float)TAU, (float)DT, 0.0f));
    for (long k = 0; k < 400000L; ++k) {
        const double x = sin(2.0 * 3.14159265358979 * fc * DT * (double)k);
        const double y = (double)imuq_robust_lp2_step_f32(&lp, (float)x);
        if (k > 200000L && fabs(y) > peak) {
            peak = fabs(y);
        }
    }
    TEST_ASSERT_FLOAT_WITHIN(2e-3, sqrt(0.5), peak);
}

static void test_lp2_BadArguments_ReturnErrors(void)
{
    imuq_robust_lp2_f32_t lp;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_robust_lp2_init_f32(NULL, 3.0f, 0.01f, 0.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_lp2_init_f32(&lp, 3.0f, 0.0f, 0.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_robust_lp2_init_f32(&lp, 0.001f, 0.01f, 0.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_robust_lp2_init_f32(&lp, NAN, 0.01f, 0.0f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_lp2_init_f32(&lp, 3.0f, 0.01f, 1.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, (double)imuq_robust_lp2_step_f32(&lp, NAN));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, (double)imuq_robust_lp2_step_f32(NULL, 1.0f));
}

int main(void)
{
    imuq_test_begin("test_robust_lp");
    RUN_TEST(test_lp2_StepFromZero_MatchesDoubleReference);
    RUN_TEST(test_lp2_SmallStepOnGravity_MatchesDoubleReference);
    RUN_TEST(test_lp2_Ramp_MatchesDoubleReference);
    RUN_TEST(test_lp2_NoisyMillionSamples_MatchesDoubleReference);
    RUN_TEST(test_lp2_DcGainIsOneAndCutoffAsConfigured);
    RUN_TEST(test_lp2_BadArguments_ReturnErrors);
    return imuq_test_end();
}
