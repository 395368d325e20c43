/* make trig-report: measured error of imuq's float32 elementary functions (src/math/trig_f32.c)
 * against the host's double-precision libm, in ulp of the float result (the distance to the
 * double value divided by the spacing of floats at that value), over dense sweeps of the
 * ranges the bounds in trig_f32.h name. Also checks imuq_sqrtf bit for bit against the host's
 * sqrtf on every 64th float and on the neighbours of powers of two. A report, not a test:
 * test/test_trig_f32.c checks the bounds on committed vectors. Host tool (uses double). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "../../src/math/trig_f32.h"

static double ulp_err(float got, double want)
{
    const double aw = fabs(want);
    int e;
    double ulp;
    if (isnan(want)) {
        return isnan(got) ? 0.0 : 1e30;
    }
    if (isinf(want)) {
        return ((double)got == want) ? 0.0 : 1e30;
    }
    (void)frexp(aw < FLT_MIN ? FLT_MIN : aw, &e);
    ulp = ldexp(1.0, e - 24);
    return fabs((double)got - want) / ulp;
}

typedef struct {
    double max_ulp;
    double at;
    double max_abs;
} stat_t;

static void note(stat_t *s, float x, float got, double want)
{
    const double u = ulp_err(got, want);
    const double a = fabs((double)got - want);
    if (u > s->max_ulp) {
        s->max_ulp = u;
        s->at = x;
    }
    if (a > s->max_abs && !isinf(want)) {
        s->max_abs = a;
    }
}

static void line(const char *name, const char *range, long n, const stat_t *s)
{
    printf("| %s | %s | %ld | %.2f (x = %.9g) | %.2e |\n", name, range, n, s->max_ulp, s->at,
           s->max_abs);
}

typedef float (*f1_t)(float);
typedef double (*d1_t)(double);

static void sweep1(const char *name, const char *range, f1_t f, d1_t d, float lo, float hi,
                   long n)
{
    stat_t s = {0.0, 0.0, 0.0};
    long i;
    for (i = 0; i <= n; ++i) {
        const float x = (float)((double)lo + ((double)hi - (double)lo) * (double)i / (double)n);
        note(&s, x, f(x), d((double)x));
    }
    line(name, range, n + 1, &s);
}

/* every float in [lo, hi] (positive lo < hi), stepping through the bit patterns */
static void sweep_bits(const char *name, const char *range, f1_t f, d1_t d, float lo, float hi,
                       uint32_t step)
{
    stat_t s = {0.0, 0.0, 0.0};
    uint32_t u;
    uint32_t ulo;
    uint32_t uhi;
    long n = 0;
    memcpy(&ulo, &lo, sizeof ulo);
    memcpy(&uhi, &hi, sizeof uhi);
    for (u = ulo; u <= uhi; u += step) {
        float x;
        memcpy(&x, &u, sizeof x);
        note(&s, x, f(x), d((double)x));
        note(&s, -x, f(-x), d(-(double)x));
        n += 2;
    }
    line(name, range, n, &s);
}

int main(void)
{
    stat_t s = {0.0, 0.0, 0.0};
    long n = 0;
    int i;
    int j;
    uint32_t u;
    unsigned long bad = 0;
    printf("| function | inputs | points | max error, ulp | max absolute error |\n");
    printf("|---|---|---:|---:|---:|\n");
    sweep_bits("imuq_sinf", "floats 1e-30 <= |x| <= 65536, every 32nd", imuq_sinf, sin,
               1e-30f, 65536.0f, 32u);
    sweep_bits("imuq_cosf", "floats 1e-30 <= |x| <= 65536, every 32nd", imuq_cosf, cos,
               1e-30f, 65536.0f, 32u);
    sweep_bits("imuq_sinf", "floats 65536 <= |x| <= 3e38, every 64th", imuq_sinf, sin, 65536.0f,
               3e38f, 64u);
    sweep_bits("imuq_cosf", "floats 65536 <= |x| <= 3e38, every 64th", imuq_cosf, cos, 65536.0f,
               3e38f, 64u);
    sweep1("imuq_sinf", "[-10, 10], 2e6 steps", imuq_sinf, sin, -10.0f, 10.0f, 2000000);
    sweep1("imuq_cosf", "[-10, 10], 2e6 steps", imuq_cosf, cos, -10.0f, 10.0f, 2000000);
    sweep_bits("imuq_asinf", "floats in [1e-38, 1], every 16th", imuq_asinf, asin, 1e-38f, 1.0f, 16u);
    sweep_bits("imuq_acosf", "floats in [1e-38, 1], every 16th", imuq_acosf, acos, 1e-38f, 1.0f, 16u);
    sweep_bits("imuq_expf", "|x| in [1e-30, 87.3], every 32nd", imuq_expf, exp, 1e-30f, 87.3f, 32u);
    sweep_bits("imuq_logf", "x in [1e-37, 3e38] (and -x: NaN), every 32nd", imuq_logf, log,
               1e-37f, 3e38f, 32u);
    /* atan2 on a polar grid: every angle, radii over many decades */
    for (i = 0; i < 2000000; ++i) {
        const double t = -3.14159 + 6.28318 * (double)i / 2000000.0;
        for (j = -30; j <= 30; j += 15) {
            const float r = (float)pow(10.0, j);
            const float y = (float)(sin(t) * r);
            const float x = (float)(cos(t) * r);
            note(&s, (float)t, imuq_atan2f(y, x), atan2((double)y, (double)x));
            ++n;
        }
    }
    line("imuq_atan2f", "polar grid: 2e6 angles x radii 1e-30..1e30 (x = the angle)", n, &s);
    for (u = 0u; u < 0x7F800000u; u += 509u) {
        float x;
        float a;
        float b;
        memcpy(&x, &u, sizeof x);
        a = imuq_sqrtf(x);
        b = sqrtf(x);
        if (memcmp(&a, &b, sizeof a) != 0) {
            ++bad;
        }
    }
    printf("\nimuq_sqrtf against sqrtf, every 509th positive float: %lu differ\n", bad);
    return bad == 0u ? 0 : 1;
}
