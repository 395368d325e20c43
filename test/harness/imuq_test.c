/* imuq's in-house, Unity-style test harness: see imuq_test.h. */
#include "imuq_test.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* The default output: stdout on a host; a target build names its own character output at
 * compile time with -DIMUQ_TEST_PUTC=function (void function(char)), e.g. semihosting. */
#ifdef IMUQ_TEST_PUTC
void IMUQ_TEST_PUTC(char c);
static void default_putc(char c) { IMUQ_TEST_PUTC(c); }
#else
static void default_putc(char c) { (void)putchar(c); }
#endif

static imuq_test_putc_fn g_putc = default_putc;
static jmp_buf g_abort_case;
static const char *g_suite = "suite";
static const char *g_case = "";
static unsigned g_passed;
static unsigned g_failed;
static unsigned g_skipped;
static int g_case_state; /* 0 running, 1 failed, 2 ignored */

void imuq_test_set_output(imuq_test_putc_fn fn) { g_putc = (fn != NULL) ? fn : default_putc; }

static void out_str(const char *s)
{
    while (*s != '\0') {
        g_putc(*s);
        ++s;
    }
}

static void out_vfmt(const char *fmt, va_list ap)
{
    char buf[512];
    (void)vsnprintf(buf, sizeof buf, fmt, ap);
    out_str(buf);
}

void imuq_test_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    out_vfmt(fmt, ap);
    va_end(ap);
}

void imuq_test_begin(const char *suite_name)
{
    g_suite = (suite_name != NULL) ? suite_name : "suite";
    g_passed = 0U;
    g_failed = 0U;
    g_skipped = 0U;
    imuq_test_printf("== %s\n", g_suite);
}

int imuq_test_end(void)
{
    imuq_test_printf("-- %s\n", g_suite);
    if (g_skipped > 0U) {
        imuq_test_printf("%u passed, %u failed, %u skipped\n", g_passed, g_failed, g_skipped);
    } else {
        imuq_test_printf("%u passed, %u failed\n", g_passed, g_failed);
    }
    return (g_failed == 0U) ? 0 : 1;
}

void imuq_test_run(void (*fn)(void), const char *name)
{
    g_case = name;
    g_case_state = 0;
    if (setjmp(g_abort_case) == 0) {
        setUp();
        fn();
    }
    /* tearDown runs after a failure too, but a failure inside tearDown must not loop. */
    if (setjmp(g_abort_case) == 0) {
        tearDown();
    }
    if (g_case_state == 0) {
        ++g_passed;
        imuq_test_printf("PASS %s\n", name);
    } else if (g_case_state == 1) {
        ++g_failed;
    } else {
        ++g_skipped;
    }
}

static void fail_header(const char *file, int line)
{
    imuq_test_printf("%s:%d: FAIL %s: ", file, line, g_case);
}

static void abort_case(int state)
{
    if (g_case_state == 0) {
        g_case_state = state;
    }
    longjmp(g_abort_case, 1);
}

void imuq_test_assert(int cond, const char *expr, const char *file, int line)
{
    if (!cond) {
        fail_header(file, line);
        imuq_test_printf("expected true: %s\n", expr);
        abort_case(1);
    }
}

void imuq_test_assert_int(long long expected, long long actual, const char *expr,
                          const char *file, int line)
{
    if (expected != actual) {
        fail_header(file, line);
        imuq_test_printf("%s: expected %lld, actual %lld\n", expr, expected, actual);
        abort_case(1);
    }
}

void imuq_test_assert_uint(unsigned long long expected, unsigned long long actual,
                           const char *expr, const char *file, int line, int hex)
{
    if (expected != actual) {
        fail_header(file, line);
        if (hex) {
            imuq_test_printf("%s: expected 0x%llX, actual 0x%llX\n", expr, expected, actual);
        } else {
            imuq_test_printf("%s: expected %llu, actual %llu\n", expr, expected, actual);
        }
        abort_case(1);
    }
}

void imuq_test_assert_within(double delta, double expected, double actual, const char *expr,
                             const char *file, int line)
{
    /* Written so that a NaN anywhere fails: the comparison is false for NaN. */
    const double diff = fabs(expected - actual);
    if (!(diff <= delta)) {
        fail_header(file, line);
        imuq_test_printf("%s: expected %.9g +/- %.3g, actual %.9g (diff %.3g)\n", expr, expected,
                         delta, actual, diff);
        abort_case(1);
    }
}

void imuq_test_assert_memory(const void *expected, const void *actual, size_t len,
                             const char *expr, const char *file, int line)
{
    const unsigned char *e = (const unsigned char *)expected;
    const unsigned char *a = (const unsigned char *)actual;
    size_t i;
    for (i = 0U; i < len; ++i) {
        if (e[i] != a[i]) {
            fail_header(file, line);
            imuq_test_printf("%s: byte %lu differs: expected 0x%02X, actual 0x%02X\n", expr,
                             (unsigned long)i, (unsigned)e[i], (unsigned)a[i]);
            abort_case(1);
        }
    }
}

double imuq_test_quat_angle(const double e[4], const double a[4])
{
    double ne = 0.0;
    double na = 0.0;
    double dot = 0.0;
    double dm = 0.0;
    double dp = 0.0;
    int i;
    for (i = 0; i < 4; ++i) {
        ne += e[i] * e[i];
        na += a[i] * a[i];
    }
    ne = sqrt(ne);
    na = sqrt(na);
    if (!(ne > 0.0) || !(na > 0.0)) {
        return (double)NAN;
    }
    for (i = 0; i < 4; ++i) {
        dot += (e[i] / ne) * (a[i] / na);
    }
    for (i = 0; i < 4; ++i) {
        const double ei = (dot < 0.0) ? -e[i] / ne : e[i] / ne;
        const double ai = a[i] / na;
        dm += (ai - ei) * (ai - ei);
        dp += (ai + ei) * (ai + ei);
    }
    return 4.0 * atan2(sqrt(dm), sqrt(dp));
}

void imuq_test_assert_quat(double tol_rad, const double e[4], const double a[4],
                           const char *expr, const char *file, int line)
{
    const double angle = imuq_test_quat_angle(e, a);
    if (!(angle <= tol_rad)) {
        fail_header(file, line);
        imuq_test_printf("%s: expected (%.9g, %.9g, %.9g, %.9g), actual (%.9g, %.9g, %.9g, %.9g)"
                         ", angle %.3g rad > %.3g\n",
                         expr, e[0], e[1], e[2], e[3], a[0], a[1], a[2], a[3], angle, tol_rad);
        abort_case(1);
    }
}

void imuq_test_fail(const char *msg, const char *file, int line)
{
    fail_header(file, line);
    imuq_test_printf("%s\n", msg);
    abort_case(1);
}

void imuq_test_ignore(const char *msg, const char *file, int line)
{
    imuq_test_printf("%s:%d: SKIP %s: %s\n", file, line, g_case, msg);
    abort_case(2);
}
