/* imuq's in-house, Unity-style test harness.
 *
 * A suite is one executable: it defines setUp() and tearDown(), calls imuq_test_begin(),
 * RUN_TEST(test_x) for each case, and returns imuq_test_end(). Output goes through one
 * character hook (imuq_test_set_output) so the same runner can print over semihosting or a
 * UART. The last line a suite prints is "N passed, M failed" (", K skipped" when any case was
 * ignored). A failing assertion prints file:line, the expression, expected and actual, and
 * ends the current case (setjmp/longjmp, as Unity does). */
#ifndef IMUQ_TEST_H
#define IMUQ_TEST_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void (*imuq_test_putc_fn)(char c);

/* Iteration-count divisor for long loops. Host builds run every iteration (1); the target
 * images under QEMU (mk/target.mk) may set IMUQ_TEST_SCALE higher, and define
 * IMUQ_TEST_TARGET. A suite writes `for (i = 0; i < IMUQ_TEST_ITERS(100000); ++i)`; the
 * result is never below 1. */
#ifndef IMUQ_TEST_SCALE
#define IMUQ_TEST_SCALE 1
#endif
#define IMUQ_TEST_ITERS(n) (((n) / IMUQ_TEST_SCALE > 0) ? (n) / IMUQ_TEST_SCALE : 1)

/* Each suite defines these two (they may be empty). */
void setUp(void);
void tearDown(void);

void imuq_test_set_output(imuq_test_putc_fn fn);
void imuq_test_begin(const char *suite_name);
int imuq_test_end(void); /* prints the summary; returns 0 when nothing failed, else 1 */
void imuq_test_run(void (*fn)(void), const char *name);

/* Formatted output through the hook (printf syntax), for tests that print figures. */
void imuq_test_printf(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/* Assertion back ends: they return when the check holds, and long-jump out of the case
 * otherwise. */
void imuq_test_assert(int cond, const char *expr, const char *file, int line);
void imuq_test_assert_int(long long expected, long long actual, const char *expr,
                          const char *file, int line);
void imuq_test_assert_uint(unsigned long long expected, unsigned long long actual,
                           const char *expr, const char *file, int line, int hex);
void imuq_test_assert_within(double delta, double expected, double actual, const char *expr,
                             const char *file, int line);
void imuq_test_assert_memory(const void *expected, const void *actual, size_t len,
                             const char *expr, const char *file, int line);
void imuq_test_assert_quat(double tol_rad, const double e[4], const double a[4],
                           const char *expr, const char *file, int line);
void imuq_test_fail(const char *msg, const char *file, int line);
void imuq_test_ignore(const char *msg, const char *file, int line);

/* Angle in rad between the rotations e and a (both normalised first; q and -q are equal),
 * computed in double precision so that tolerances of 1e-7 rad are meaningful. */
double imuq_test_quat_angle(const double e[4], const double a[4]);

#define RUN_TEST(fn) imuq_test_run((fn), #fn)

#define TEST_ASSERT_TRUE(c) imuq_test_assert(!!(c), #c, __FILE__, __LINE__)
#define TEST_ASSERT_FALSE(c) imuq_test_assert(!(c), "!(" #c ")", __FILE__, __LINE__)
#define TEST_ASSERT(c) TEST_ASSERT_TRUE(c)
#define TEST_ASSERT_NULL(p) imuq_test_assert((p) == NULL, #p " == NULL", __FILE__, __LINE__)
#define TEST_ASSERT_NOT_NULL(p) imuq_test_assert((p) != NULL, #p " != NULL", __FILE__, __LINE__)
#define TEST_ASSERT_EQUAL_INT(e, a)                                                             \
    imuq_test_assert_int((long long)(e), (long long)(a), #a, __FILE__, __LINE__)
#define TEST_ASSERT_EQUAL(e, a) TEST_ASSERT_EQUAL_INT(e, a)
#define TEST_ASSERT_EQUAL_UINT(e, a)                                                            \
    imuq_test_assert_uint((unsigned long long)(e), (unsigned long long)(a), #a, __FILE__,      \
                          __LINE__, 0)
#define TEST_ASSERT_EQUAL_HEX(e, a)                                                             \
    imuq_test_assert_uint((unsigned long long)(e), (unsigned long long)(a), #a, __FILE__,      \
                          __LINE__, 1)
#define TEST_ASSERT_FLOAT_WITHIN(delta, e, a)                                                   \
    imuq_test_assert_within((double)(delta), (double)(e), (double)(a), #a, __FILE__, __LINE__)
#define TEST_ASSERT_DOUBLE_WITHIN(delta, e, a) TEST_ASSERT_FLOAT_WITHIN(delta, e, a)
#define TEST_ASSERT_EQUAL_MEMORY(e, a, len)                                                     \
    imuq_test_assert_memory((e), (a), (len), #a, __FILE__, __LINE__)
/* Works with any struct that has w, x, y, z members (float or double). */
#define TEST_ASSERT_QUAT_WITHIN(tol_rad, e, a)                                                  \
    do {                                                                                       \
        const double imuq_e_[4] = {(double)(e).w, (double)(e).x, (double)(e).y, (double)(e).z};  \
        const double imuq_a_[4] = {(double)(a).w, (double)(a).x, (double)(a).y, (double)(a).z};  \
        imuq_test_assert_quat((double)(tol_rad), imuq_e_, imuq_a_, #a, __FILE__, __LINE__);     \
    } while (0)
#define TEST_FAIL_MESSAGE(msg) imuq_test_fail((msg), __FILE__, __LINE__)
#define TEST_IGNORE_MESSAGE(msg) imuq_test_ignore((msg), __FILE__, __LINE__)
#define TEST_IGNORE() imuq_test_ignore("", __FILE__, __LINE__)

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_TEST_H */
