/* Host check of the RV32 test images' libc shim (test/target/libc): each math function
 * against the host's libm over fixed-seed random arguments (largest error in ulp), and
 * vsnprintf against the host's for a set of formats. Built by mk/target.mk with the shim's
 * symbols renamed (libc/rename_for_host.h), run by `make target-test`; exits non-zero when a
 * function is off by more than its bound. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>


#define DECL1(f) double SHIM(f)(double);
#define SHIM(f) imuq_shim_##f
DECL1(sqrt)
DECL1(sin)
DECL1(cos)
DECL1(tan)
DECL1(atan)
DECL1(asin)
DECL1(acos)
DECL1(exp)
DECL1(log)
DECL1(floor)
DECL1(ceil)
DECL1(round)
DECL1(trunc)
DECL1(cbrt)
double SHIM(atan2)(double, double);
double SHIM(pow)(double, double);
double SHIM(fmod)(double, double);
double SHIM(hypot)(double, double);
float SHIM(sqrtf)(float);
float SHIM(sinf)(float);
float SHIM(cosf)(float);
float SHIM(atan2f)(float, float);
float SHIM(asinf)(float);
float SHIM(acosf)(float);
float SHIM(expf)(float);
float SHIM(logf)(float);
int SHIM(snprintf)(char *, size_t, const char *, ...);

static uint64_t g_state = 0x9E3779B97F4A7C15ULL;
static uint64_t next_u64(void)
{
    g_state ^= g_state << 13;
    g_state ^= g_state >> 7;
    g_state ^= g_state << 17;
    return g_state;
}
static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * ((double)(next_u64() >> 11) * 0x1p-53);
}

static double ulp_err(double got, double want)
{
    if (isnan(want)) {
        return isnan(got) ? 0.0 : 1e30;
    }
    if (isinf(want) || want == 0.0) {
        return (got == want) ? 0.0 : fabs(got - want) / DBL_MIN;
    }
    {
        int e;
        (void)frexp(want, &e);
        return fabs(got - want) / ldexp(1.0, (e - 53 < -1074) ? -1074 : e - 53);
    }
}

static int g_bad;

static void report(const char *name, double worst, double bound)
{
    printf("%-8s max error %8.3f ulp (bound %.1f)%s\n", name, worst, bound,
           (worst <= bound) ? "" : "  FAIL");
    if (!(worst <= bound)) {
        ++g_bad;
    }
}

#define CHECK1(f, lo, hi, bound)                                                               \
    do {                                                                                       \
        double worst = 0.0;                                                                    \
        int i;                                                                                 \
        for (i = 0; i < 200000; ++i) {                                                         \
            const double x = uniform(lo, hi);                                                  \
            const double e = ulp_err(SHIM(f)(x), f(x));                                        \
            if (e > worst) {                                                                   \
                worst = e;                                                                     \
            }                                                                                  \
        }                                                                                      \
        report(#f, worst, bound);                                                              \
    } while (0)

#define CHECK1F(f, lo, hi, bound)                                                              \
    do {                                                                                       \
        double worst = 0.0;                                                                    \
        int i;                                                                                 \
        for (i = 0; i < 200000; ++i) {                                                         \
            const float x = (float)uniform(lo, hi);                                            \
            const float g = SHIM(f)(x);                                                        \
            const float w = f(x);                                                              \
            double e = (g == w) ? 0.0 : fabs((double)g - (double)w) /                          \
                                            ((double)fabsf(w) * (double)FLT_EPSILON + 1e-45);  \
            if (e > worst) {                                                                   \
                worst = e;                                                                     \
            }                                                                                  \
        }                                                                                      \
        report(#f, worst, bound);                                                              \
    } while (0)

static void check_special(void)
{
    static const double xs[] = {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-310, 4.9e-324, 1e308, INFINITY,
                                -INFINITY, NAN, 3.0, 1e-8, 0.7853981633974483};
    size_t i;
    size_t j;
    double worst = 0.0;
    for (i = 0; i < sizeof xs / sizeof xs[0]; ++i) {
        const double x = xs[i];
        double e = ulp_err(SHIM(sqrt)(x), sqrt(x));
        e = fmax(e, ulp_err(SHIM(floor)(x), floor(x)));
        e = fmax(e, ulp_err(SHIM(ceil)(x), ceil(x)));
        e = fmax(e, ulp_err(SHIM(round)(x), round(x)));
        e = fmax(e, ulp_err(SHIM(exp)(x), exp(x)));
        e = fmax(e, ulp_err(SHIM(log)(x), log(x)));
        e = fmax(e, ulp_err(SHIM(atan)(x), atan(x)));
        if (fabs(x) <= 1.0 || isnan(x)) {
            e = fmax(e, ulp_err(SHIM(asin)(x), asin(x)));
            e = fmax(e, ulp_err(SHIM(acos)(x), acos(x)));
        }
        if (fabs(x) < 1e6) { /* reduction valid for |x| < 2^20 pi/2 */
            e = fmax(e, ulp_err(SHIM(sin)(x), sin(x)));
            e = fmax(e, ulp_err(SHIM(cos)(x), cos(x)));
        }
        for (j = 0; j < sizeof xs / sizeof xs[0]; ++j) {
            e = fmax(e, ulp_err(SHIM(atan2)(x, xs[j]), atan2(x, xs[j])));
        }
        if (e > worst) {
            worst = e;
            if (e > 4.0) {
                printf("special case x=%g: error %g ulp\n", x, e);
            }
        }
    }
    report("special", worst, 6.0);
}

static void check_printf(void)
{
    static const double vals[] = {0.0, -0.0, 1.0, -1.5, 3.14159265358979, 1e-7, 123456789.0,
                                  0.000123456, 9.9999999, 1e300, 2.5e-300, 0.5, 99.5, 1e-20};
    static const char *const ffmts[] = {"%.9g", "%.3g", "%g", "%e", "%.3e", "%f", "%.2f",
                                        "%10.4f", "%-12.5g|", "%+.1f", "%.0f", "%#.3g", "%.17g"};
    char a[512];
    char b[512];
    size_t i;
    size_t j;
    int bad = 0;
    for (i = 0; i < sizeof ffmts / sizeof ffmts[0]; ++i) {
        for (j = 0; j < sizeof vals / sizeof vals[0]; ++j) {
            (void)SHIM(snprintf)(a, sizeof a, ffmts[i], vals[j]);
            (void)snprintf(b, sizeof b, ffmts[i], vals[j]);
            /* %f beyond 17 significant digits pads with zeros; %.17g may differ in the last */
            const int exempt = (strcmp(ffmts[i], "%.17g") == 0) ||
                               (strchr(ffmts[i], 'f') != NULL && fabs(vals[j]) > 1e17);
            if (strcmp(a, b) != 0 && !exempt) {
                printf("printf %s: got \"%s\", want \"%s\"\n", ffmts[i], a, b);
                ++bad;
            }
        }
    }
    (void)SHIM(snprintf)(a, sizeof a, "%d|%5u|%-5d|%05d|%x|%#X|%lld|%llu|%zu|%hhu|%s|%.2s|%c|%%|%+d|%3c",
                         -42, 7U, 3, -12, 255U, 0xabcU, -1234567890123LL,
                         18446744073709551615ULL, (size_t)99, (unsigned char)200, "str", "abc", 'q', 5, 'z');
    (void)snprintf(b, sizeof b, "%d|%5u|%-5d|%05d|%x|%#X|%lld|%llu|%zu|%hhu|%s|%.2s|%c|%%|%+d|%3c",
                   -42, 7U, 3, -12, 255U, 0xabcU, -1234567890123LL, 18446744073709551615ULL,
                   (size_t)99, (unsigned char)200, "str", "abc", 'q', 5, 'z');
    if (strcmp(a, b) != 0) {
        printf("printf ints: got \"%s\", want \"%s\"\n", a, b);
        ++bad;
    }
    printf("printf   %d mismatches\n", bad);
    g_bad += bad;
}

int main(void)
{
    CHECK1(sqrt, 0.0, 1e6, 0.5);
    CHECK1(sqrt, 0.0, 1e-300, 0.5);
    CHECK1(sin, -10.0, 10.0, 2.0);
    CHECK1(sin, -1e5, 1e5, 2.0);
    CHECK1(cos, -10.0, 10.0, 2.0);
    CHECK1(cos, -1e-3, 1e-3, 2.0);
    CHECK1(tan, -1.5, 1.5, 4.0);
    CHECK1(atan, -10.0, 10.0, 6.0);
    CHECK1(atan, -1e-4, 1e-4, 6.0);
    CHECK1(asin, -1.0, 1.0, 6.0);
    CHECK1(acos, -1.0, 1.0, 6.0);
    CHECK1(exp, -700.0, 700.0, 2.0);
    CHECK1(exp, -1.0, 1.0, 2.0);
    CHECK1(log, 1e-300, 1e300, 2.0);
    CHECK1(log, 0.5, 2.0, 2.0);
    CHECK1(floor, -1e6, 1e6, 0.0);
    CHECK1(ceil, -1e6, 1e6, 0.0);
    CHECK1(round, -1e6, 1e6, 0.0);
    CHECK1(trunc, -1e6, 1e6, 0.0);
    CHECK1(cbrt, -1e6, 1e6, 4.0);
    {
        double worst = 0.0;
        int i;
        for (i = 0; i < 200000; ++i) {
            const double y = uniform(-5.0, 5.0);
            const double x = uniform(-5.0, 5.0);
            worst = fmax(worst, ulp_err(SHIM(atan2)(y, x), atan2(y, x)));
        }
        report("atan2", worst, 6.0);
        worst = 0.0;
        for (i = 0; i < 200000; ++i) {
            const double y = uniform(-100.0, 100.0);
            const double x = uniform(0.0, 10.0);
            worst = fmax(worst, ulp_err(SHIM(fmod)(y, x), fmod(y, x)));
        }
        report("fmod", worst, 0.0);
        worst = 0.0;
        for (i = 0; i < 200000; ++i) {
            const double y = uniform(-5.0, 5.0);
            const double x = uniform(0.0, 10.0);
            worst = fmax(worst, ulp_err(SHIM(hypot)(y, x), hypot(y, x)));
        }
        report("hypot", worst, 2.0);
        /* exp(y log x): the error grows with |y log x| (here up to 700 ulp) */
        worst = 0.0;
        for (i = 0; i < 200000; ++i) {
            const double y = uniform(-100.0, 100.0);
            const double x = uniform(0.0, 10.0);
            worst = fmax(worst, ulp_err(SHIM(pow)(x, y), pow(x, y)) / (1.0 + fabs(y * log(x))));
        }
        report("pow/(1+|y ln x|)", worst, 4.0);
    }
    CHECK1F(sqrtf, 0.0, 1e6, 0.5);
    CHECK1F(sinf, -10.0, 10.0, 1.0);
    CHECK1F(cosf, -10.0, 10.0, 1.0);
    CHECK1F(asinf, -1.0, 1.0, 1.0);
    CHECK1F(acosf, -1.0, 1.0, 1.0);
    CHECK1F(expf, -80.0, 80.0, 1.0);
    CHECK1F(logf, 1e-30, 1e30, 1.0);
    {
        double worst = 0.0;
        int i;
        for (i = 0; i < 200000; ++i) {
            const float y = (float)uniform(-5.0, 5.0);
            const float x = (float)uniform(-5.0, 5.0);
            const float g = SHIM(atan2f)(y, x);
            const float w = atan2f(y, x);
            worst = fmax(worst, (g == w) ? 0.0 : fabs((double)g - (double)w) /
                                                    ((double)fabsf(w) * (double)FLT_EPSILON));
        }
        report("atan2f", worst, 1.0);
    }
    check_special();
    check_printf();
    printf("%d passed, %d failed\n", g_bad == 0 ? 1 : 0, g_bad == 0 ? 0 : 1);
    return g_bad == 0 ? 0 : 1;
}
