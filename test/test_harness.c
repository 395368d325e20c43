/* Tests of the test harness itself: every assertion must pass on good values and fail on
 * bad ones, or no other suite can be trusted. A failing assertion is observed through a
 * nested case run with the output hook captured. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

typedef struct {
    double w, x, y, z;
} quat_d;

/* ---- passing checks ---------------------------------------------------------------------- */
static void test_asserts_PassOnGoodValues(void)
{
    const uint8_t a[3] = {1, 2, 3};
    const uint8_t b[3] = {1, 2, 3};
    const quat_d q = {1.0, 0.0, 0.0, 0.0};
    const quat_d neg_q = {-1.0, 0.0, 0.0, 0.0};
    TEST_ASSERT_TRUE(1);
    TEST_ASSERT_FALSE(0);
    TEST_ASSERT_EQUAL_INT(-5, -5);
    TEST_ASSERT_EQUAL_UINT(7U, 7U);
    TEST_ASSERT_EQUAL_HEX(0xABU, 0xABU);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, 1.0 + 1e-7);
    TEST_ASSERT_EQUAL_MEMORY(a, b, sizeof a);
    TEST_ASSERT_QUAT_WITHIN(1e-12, q, neg_q);
}

static void test_quatAngle_IsAccurateForTinyAngles(void)
{
    /* rotation of 1e-7 rad about x: float acos would return ~3e-4 here */
    const double h = 0.5e-7;
    const double e[4] = {1.0, 0.0, 0.0, 0.0};
    const double a[4] = {cos(h), sin(h), 0.0, 0.0};
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 1e-7, imuq_test_quat_angle(e, a));
}

static void test_quatAngle_TreatsNegatedQuaternionAsEqual(void)
{
    const double e[4] = {0.5, 0.5, -0.5, 0.5};
    const double a[4] = {-0.5, -0.5, 0.5, -0.5};
    TEST_ASSERT_DOUBLE_WITHIN(1e-15, 0.0, imuq_test_quat_angle(e, a));
}

static void test_quatAngle_HalfTurnIsPi(void)
{
    const double e[4] = {1.0, 0.0, 0.0, 0.0};
    const double a[4] = {0.0, 0.0, 0.0, 1.0};
    TEST_ASSERT_DOUBLE_WITHIN(1e-12, 3.14159265358979, imuq_test_quat_angle(e, a));
}

/* ---- failing checks: each body below must fail; the runner inverts the verdict ----------- */
static void body_true(void) { TEST_ASSERT_TRUE(0); }
static void body_false(void) { TEST_ASSERT_FALSE(1); }
static void body_int(void) { TEST_ASSERT_EQUAL_INT(1, 2); }
static void body_uint(void) { TEST_ASSERT_EQUAL_UINT(1U, 2U); }
static void body_hex(void) { TEST_ASSERT_EQUAL_HEX(0x10U, 0x11U); }
static void body_within(void) { TEST_ASSERT_FLOAT_WITHIN(1e-3, 1.0, 1.01); }
static void body_within_nan(void) { TEST_ASSERT_FLOAT_WITHIN(1e30, 0.0, (double)NAN); }
static void body_memory(void)
{
    const uint8_t a[3] = {1, 2, 3};
    const uint8_t b[3] = {1, 2, 4};
    TEST_ASSERT_EQUAL_MEMORY(a, b, sizeof a);
}
static void body_quat(void)
{
    const quat_d e = {1.0, 0.0, 0.0, 0.0};
    const quat_d a = {cos(1e-3), sin(1e-3), 0.0, 0.0}; /* 2e-3 rad */
    TEST_ASSERT_QUAT_WITHIN(1e-3, e, a);
}
static void body_quat_nan(void)
{
    const quat_d e = {1.0, 0.0, 0.0, 0.0};
    const quat_d a = {(double)NAN, 0.0, 0.0, 0.0};
    TEST_ASSERT_QUAT_WITHIN(10.0, e, a);
}
static void body_fail(void) { TEST_FAIL_MESSAGE("explicit failure"); }

/* Output capture: the nested runs print through this hook into a buffer. */
static char g_capture[8192];
static size_t g_capture_len;
static int g_nested_rc;
static unsigned g_nested_cases;

static void capture_putc(char c)
{
    if (g_capture_len + 1U < sizeof g_capture) {
        g_capture[g_capture_len++] = c;
        g_capture[g_capture_len] = '\0';
    }
}

static unsigned count_occurrences(const char *hay, const char *needle)
{
    unsigned n = 0U;
    const char *p = strstr(hay, needle);
    while (p != NULL) {
        ++n;
        p = strstr(p + 1, needle);
    }
    return n;
}

/* Every must-fail body was reported as a failure with file:line, none passed. */
static void test_everyAssertion_FailsOnBadValues(void)
{
    char expected[64];
    (void)snprintf(expected, sizeof expected, "0 passed, %u failed\n", g_nested_cases);
    TEST_ASSERT_EQUAL_INT(1, g_nested_rc);
    TEST_ASSERT_NOT_NULL(strstr(g_capture, expected));
    TEST_ASSERT_EQUAL_UINT(g_nested_cases, count_occurrences(g_capture, ": FAIL must_fail: "));
    TEST_ASSERT_NOT_NULL(strstr(g_capture, "test_harness.c:"));
}

static void body_ignored(void) { TEST_IGNORE_MESSAGE("reason shown"); }

static void test_ignore_IsCountedAsSkippedWithItsReason(void)
{
    TEST_ASSERT_EQUAL_UINT(1U, count_occurrences(g_capture, "SKIP must_skip: reason shown"));
    TEST_ASSERT_EQUAL_UINT(1U, count_occurrences(g_capture, ", 1 skipped"));
}

int main(void)
{
    static void (*const must_fail[])(void) = {
        body_true, body_false,  body_int,  body_uint,     body_hex, body_within,
        body_within_nan, body_memory, body_quat, body_quat_nan, body_fail};
    size_t i;

    /* Phase 1: run the must-fail bodies as a nested suite, output captured. */
    g_nested_cases = (unsigned)(sizeof must_fail / sizeof must_fail[0]);
    imuq_test_set_output(capture_putc);
    imuq_test_begin("nested");
    for (i = 0U; i < (size_t)g_nested_cases; ++i) {
        imuq_test_run(must_fail[i], "must_fail");
    }
    g_nested_rc = imuq_test_end();
    imuq_test_begin("nested_skip");
    imuq_test_run(body_ignored, "must_skip");
    (void)imuq_test_end();
    imuq_test_set_output(NULL);

    /* Phase 2: the real suite. */
    imuq_test_begin("test_harness");
    RUN_TEST(test_asserts_PassOnGoodValues);
    RUN_TEST(test_quatAngle_IsAccurateForTinyAngles);
    RUN_TEST(test_quatAngle_TreatsNegatedQuaternionAsEqual);
    RUN_TEST(test_quatAngle_HalfTurnIsPi);
    RUN_TEST(test_everyAssertion_FailsOnBadValues);
    RUN_TEST(test_ignore_IsCountedAsSkippedWithItsReason);
    return imuq_test_end();
}
