/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"), fixed.h, quat_q30.h and
 * fixed_conv.h: one test per cell, in the order of the tables.
 * Test names: test_bad_<row key>_<column> (columns nan, inf, zero, denormal, huge, nonunit,
 * alias, null, dt); test/scripts/check_bad_matrix.sh checks that every cell has its test.
 *
 * There is no NaN in integers, so the fixed-point columns are zero, INT32_MIN / MAX and huge
 * (suffix huge), non-unit q, aliasing and NULL. Every test asserts the documented result of
 * every function of its row: the status and the values written (outputs are pre-filled with
 * a canary so that "identity" / "zero" / "nothing written" are checked), and that results
 * stay in range. References are computed in double. Black box: only the public headers. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "imuq/fixed_conv.h"
#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

#define ONE IMUQ_Q30_ONE
#define MIN32 INT32_MIN
#define MAX32 INT32_MAX
#define CANARY ((int32_t)0x5A5A5A5A)
#define LSB30 (1.0 / 1073741824.0) /* 2^-30 */
#define LSB29 (1.0 / 536870912.0)  /* 2^-29 */
/* Documented bounds (fixed.h, quat_q30.h). */
#define NORM_LSB 4.0  /* normalize, rotate: <= 4 LSB per component */
#define DIR_LSB 2.0   /* vec3_normalize: <= 2 LSB per component */
#define TRIG_LSB 2.0  /* sin / cos: <= 2 LSB */
#define ANGLE_TOL 1e-7 /* atan2 family: measured <= 2e-8 rad */

/* ---- helpers ------------------------------------------------------------------------------ */

static imuq_quat_q30_t q30(int32_t w, int32_t x, int32_t y, int32_t z)
{
    imuq_quat_q30_t q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

static imuq_vec3_q30_t v30(int32_t x, int32_t y, int32_t z)
{
    imuq_vec3_q30_t v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static imuq_quat_q30_t canary_quat(void)
{
    return q30(CANARY, CANARY, CANARY, CANARY);
}

static imuq_vec3_q30_t canary_vec(void)
{
    return v30(CANARY, CANARY, CANARY);
}

static void assert_quat_eq(imuq_quat_q30_t e, imuq_quat_q30_t a)
{
    TEST_ASSERT_EQUAL_INT(e.w, a.w);
    TEST_ASSERT_EQUAL_INT(e.x, a.x);
    TEST_ASSERT_EQUAL_INT(e.y, a.y);
    TEST_ASSERT_EQUAL_INT(e.z, a.z);
}

static void assert_identity(imuq_quat_q30_t a)
{
    assert_quat_eq(q30(ONE, 0, 0, 0), a);
}

static void assert_vec_eq(imuq_vec3_q30_t e, imuq_vec3_q30_t a)
{
    TEST_ASSERT_EQUAL_INT(e.x, a.x);
    TEST_ASSERT_EQUAL_INT(e.y, a.y);
    TEST_ASSERT_EQUAL_INT(e.z, a.z);
}

static double d30(int32_t v)
{
    return (double)v * LSB30;
}

static double qnorm(imuq_quat_q30_t q)
{
    return sqrt(d30(q.w) * d30(q.w) + d30(q.x) * d30(q.x) + d30(q.y) * d30(q.y) +
                d30(q.z) * d30(q.z));
}

/* | |q| - 1 | within the documented 4 LSB. */
static void assert_unit(imuq_quat_q30_t q)
{
    TEST_ASSERT_DOUBLE_WITHIN(NORM_LSB * LSB30, 1.0, qnorm(q));
}

/* Component-wise within tol LSB of the unit quaternion in the direction of (w, x, y, z). */
static void assert_quat_dir(double tol_lsb, double w, double x, double y, double z,
                            imuq_quat_q30_t a)
{
    const double n = sqrt(w * w + x * x + y * y + z * z);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, w / n / LSB30, (double)a.w);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, x / n / LSB30, (double)a.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, y / n / LSB30, (double)a.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, z / n / LSB30, (double)a.z);
}

static void assert_vec_dir(double tol_lsb, double x, double y, double z, imuq_vec3_q30_t a)
{
    const double n = sqrt(x * x + y * y + z * z);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, x / n / LSB30, (double)a.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, y / n / LSB30, (double)a.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, z / n / LSB30, (double)a.z);
}

/* Rotation angle (rad) between a and the double quaternion e (q and -q equal). */
static void assert_rot_within(double tol_rad, const double e[4], imuq_quat_q30_t a)
{
    const double ad[4] = {d30(a.w), d30(a.x), d30(a.y), d30(a.z)};
    TEST_ASSERT_TRUE(imuq_test_quat_angle(e, ad) <= tol_rad);
}

static double angle_rad(imuq_angle_q29_t a)
{
    return (double)a * LSB29;
}

/* Hamilton product in double. */
static void dmul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* R(q / |q|) v (inv = 0) or R^T v (inv = 1), in double, saturated to the int32 range. */
static void ref_rotate(imuq_quat_q30_t qi, const int32_t vi[3], int inv, double out[3])
{
    const double n = qnorm(qi);
    const double w = d30(qi.w) / n;
    const double x = d30(qi.x) / n;
    const double y = d30(qi.y) / n;
    const double z = d30(qi.z) / n;
    const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                         2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                         2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
    int i;
    for (i = 0; i < 3; ++i) {
        double s = 0.0;
        int j;
        for (j = 0; j < 3; ++j) {
            s += (inv ? r[3 * j + i] : r[3 * i + j]) * (double)vi[j];
        }
        if (s > (double)MAX32) {
            s = (double)MAX32;
        } else if (s < (double)MIN32) {
            s = (double)MIN32;
        }
        out[i] = s;
    }
}

/* All four rotate functions of q applied to v (as Q1.30 and as Q15.16) against ref_rotate. */
static void check_rotations(imuq_quat_q30_t q, const int32_t v[3])
{
    double e[3];
    const imuq_vec3_q30_t a = imuq_quat_rotate_q30(q, v30(v[0], v[1], v[2]));
    const imuq_vec3_q30_t b = imuq_quat_rotate_inv_q30(q, v30(v[0], v[1], v[2]));
    const imuq_vec3_q16_t c = imuq_quat_rotate_q16(q, v16(v[0], v[1], v[2]));
    const imuq_vec3_q16_t d = imuq_quat_rotate_inv_q16(q, v16(v[0], v[1], v[2]));
    /* documented: 4 LSB per max(1, |v|) (|v| in units of 1.0 = 2^30) */
    const double len = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
    const double tol = NORM_LSB * (len * LSB30 > 1.0 ? len * LSB30 : 1.0);
    ref_rotate(q, v, 0, e);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[0], (double)a.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[1], (double)a.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[2], (double)a.z);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[0], (double)c.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[1], (double)c.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[2], (double)c.z);
    ref_rotate(q, v, 1, e);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[0], (double)b.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[1], (double)b.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[2], (double)b.z);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[0], (double)d.x);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[1], (double)d.y);
    TEST_ASSERT_DOUBLE_WITHIN(tol, e[2], (double)d.z);
}

/* ============================ fixed.h ====================================================== */

/* ---- asr_i32/i64, rshr_i64 (`fixed_shift`) ---- */

static void test_bad_fixed_shift_zero(void)
{
    unsigned n;
    for (n = 0u; n <= 70u; ++n) {
        TEST_ASSERT_EQUAL_INT(0, imuq_asr_i32(0, n));
        TEST_ASSERT_EQUAL_INT(0, imuq_asr_i64(0, n));
        TEST_ASSERT_EQUAL_INT(0, imuq_rshr_i64(0, n));
    }
    /* a zero shift count returns x */
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_asr_i32(MIN32, 0u));
    TEST_ASSERT_EQUAL_INT(INT64_MIN, imuq_asr_i64(INT64_MIN, 0u));
    TEST_ASSERT_EQUAL_INT(INT64_MAX, imuq_rshr_i64(INT64_MAX, 0u));
}

static void test_bad_fixed_shift_huge(void)
{
    /* extreme values */
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i32(MIN32, 31u));
    TEST_ASSERT_EQUAL_INT(0, imuq_asr_i32(MAX32, 31u));
    TEST_ASSERT_EQUAL_INT(-1073741824, imuq_asr_i32(MIN32, 1u));
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i64(INT64_MIN, 63u));
    TEST_ASSERT_EQUAL_INT(0, imuq_asr_i64(INT64_MAX, 63u));
    TEST_ASSERT_EQUAL_INT(INT64_C(-4611686018427387904), imuq_asr_i64(INT64_MIN, 1u));
    TEST_ASSERT_EQUAL_INT(INT64_C(4611686018427387904), imuq_rshr_i64(INT64_MAX, 1u));
    TEST_ASSERT_EQUAL_INT(1, imuq_rshr_i64(INT64_MAX, 63u));  /* 1 - 2^-63 -> 1 */
    TEST_ASSERT_EQUAL_INT(-1, imuq_rshr_i64(INT64_MIN, 63u)); /* -1 exactly */
    /* shift counts beyond the width: the exact floor / round, never the count modulo 32 */
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i32(MIN32, 32u));
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i32(-5, 100u));
    TEST_ASSERT_EQUAL_INT(0, imuq_asr_i32(5, 32u));
    TEST_ASSERT_EQUAL_INT(0, imuq_asr_i32(MAX32, UINT32_MAX));
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i64(INT64_MIN, 64u));
    TEST_ASSERT_EQUAL_INT(-1, imuq_asr_i64(-1, UINT32_MAX));
    TEST_ASSERT_EQUAL_INT(0, imuq_asr_i64(INT64_MAX, 200u));
    TEST_ASSERT_EQUAL_INT(0, imuq_rshr_i64(INT64_MIN, 64u)); /* -1/2 rounds up to 0 */
    TEST_ASSERT_EQUAL_INT(0, imuq_rshr_i64(INT64_MAX, 64u));
    TEST_ASSERT_EQUAL_INT(0, imuq_rshr_i64(-1, 1000u));
}

/* ---- sat_i32, add/sub/neg/abs_sat_i32 (`fixed_sat`) ---- */

static void test_bad_fixed_sat_zero(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_sat_i32(0));
    TEST_ASSERT_EQUAL_INT(0, imuq_add_sat_i32(0, 0));
    TEST_ASSERT_EQUAL_INT(0, imuq_sub_sat_i32(0, 0));
    TEST_ASSERT_EQUAL_INT(0, imuq_neg_sat_i32(0));
    TEST_ASSERT_EQUAL_INT(0, imuq_abs_sat_i32(0));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_add_sat_i32(MIN32, 0));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_sub_sat_i32(MAX32, 0));
}

static void test_bad_fixed_sat_huge(void)
{
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_sat_i32(INT64_MAX));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_sat_i32(INT64_MIN));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_sat_i32((int64_t)MAX32 + 1));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_sat_i32((int64_t)MIN32 - 1));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_sat_i32((int64_t)MIN32));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_add_sat_i32(MAX32, 1));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_add_sat_i32(MAX32, MAX32));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_add_sat_i32(MIN32, -1));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_add_sat_i32(MIN32, MIN32));
    TEST_ASSERT_EQUAL_INT(-1, imuq_add_sat_i32(MAX32, MIN32));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_sub_sat_i32(MIN32, 1));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_sub_sat_i32(MAX32, -1));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_sub_sat_i32(0, MIN32));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_sub_sat_i32(MIN32, MAX32));
    TEST_ASSERT_EQUAL_INT(0, imuq_sub_sat_i32(MIN32, MIN32));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_neg_sat_i32(MIN32));
    TEST_ASSERT_EQUAL_INT(-MAX32, imuq_neg_sat_i32(MAX32));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_abs_sat_i32(MIN32));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_abs_sat_i32(-MAX32));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_abs_sat_i32(MAX32));
}

/* ---- mul_q30, mul_q16, mul_shift_i32 (`fixed_mul`) ---- */

static void test_bad_fixed_mul_zero(void)
{
    unsigned s;
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_q30(0, MIN32));
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_q30(MAX32, 0));
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_q16(0, MIN32));
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_q16(MAX32, 0));
    for (s = 0u; s <= 70u; ++s) {
        TEST_ASSERT_EQUAL_INT(0, imuq_mul_shift_i32(0, MIN32, s));
        TEST_ASSERT_EQUAL_INT(0, imuq_mul_shift_i32(MAX32, 0, s));
    }
}

static void test_bad_fixed_mul_huge(void)
{
    /* (-2)^2 = 4 and -2 * 2 = -4 saturate; exact products do not */
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_mul_q30(MIN32, MIN32));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_mul_q30(MIN32, MAX32));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_mul_q30(MIN32, -ONE)); /* +2 */
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_mul_q30(MIN32, ONE));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_mul_q30(MAX32, ONE));
    TEST_ASSERT_EQUAL_INT(1, imuq_mul_q30(1, ONE / 2));  /* 0.5 LSB rounds up */
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_q30(-1, ONE / 2)); /* -0.5 LSB rounds up */
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_mul_q16(MIN32, MIN32));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_mul_q16(MAX32, MIN32));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_mul_q16(MIN32, IMUQ_Q16_ONE));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_mul_shift_i32(MIN32, MIN32, 0u));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_mul_shift_i32(MIN32, MAX32, 0u));
    TEST_ASSERT_EQUAL_INT(1, imuq_mul_shift_i32(MIN32, MIN32, 62u));
    TEST_ASSERT_EQUAL_INT(1, imuq_mul_shift_i32(MIN32, MIN32, 63u)); /* 1/2 rounds up */
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_shift_i32(MIN32, MAX32, 63u)); /* -1/2 + 2^-32 */
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_shift_i32(MIN32, MIN32, 64u));
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_shift_i32(MIN32, MIN32, 1000u));
    TEST_ASSERT_EQUAL_INT(0, imuq_mul_shift_i32(MAX32, MIN32, UINT32_MAX));
    TEST_ASSERT_EQUAL_INT(2, imuq_mul_shift_i32(3, 1, 1u)); /* 1.5 -> 2 */
}

/* ---- isqrt_u32/u64 (`isqrt`) ---- */

static void test_bad_isqrt_zero(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_isqrt_u32(0u));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_isqrt_u64(0u));
}

static void test_bad_isqrt_huge(void)
{
    const uint64_t m2 = (uint64_t)UINT32_MAX * UINT32_MAX;
    TEST_ASSERT_EQUAL_UINT(65535u, imuq_isqrt_u32(UINT32_MAX));
    TEST_ASSERT_EQUAL_UINT(65535u, imuq_isqrt_u32(65535u * 65535u));
    TEST_ASSERT_EQUAL_UINT(65534u, imuq_isqrt_u32(65535u * 65535u - 1u));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_isqrt_u64(UINT64_MAX));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_isqrt_u64(m2));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX - 1u, imuq_isqrt_u64(m2 - 1u));
    TEST_ASSERT_EQUAL_UINT(65536u, imuq_isqrt_u64((uint64_t)UINT32_MAX + 1u));
}

/* ---- sqrt_q30 (`sqrt_q30`) ---- */

static void test_bad_sqrt_q30_zero(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_sqrt_q30(0));
}

static void test_bad_sqrt_q30_huge(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_sqrt_q30(MIN32)); /* negative -> 0 */
    TEST_ASSERT_EQUAL_INT(0, imuq_sqrt_q30(-1));
    TEST_ASSERT_EQUAL_INT(ONE, imuq_sqrt_q30(ONE));
    /* the largest input, just below 2: within 0.5 LSB of sqrt */
    TEST_ASSERT_DOUBLE_WITHIN(0.5, sqrt(d30(MAX32)) / LSB30, (double)imuq_sqrt_q30(MAX32));
    TEST_ASSERT_EQUAL_INT(32768, imuq_sqrt_q30(1)); /* sqrt(2^-30) = 2^-15 */
}

/* ---- rsqrt_q30 (`rsqrt_q30`) ---- */

static void test_bad_rsqrt_q30_zero(void)
{
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rsqrt_q30(0));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rsqrt_q30(1));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rsqrt_q30(ONE / 4 - 1)); /* just below 0.25 */
}

static void test_bad_rsqrt_q30_huge(void)
{
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rsqrt_q30(MIN32)); /* negative: saturates */
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rsqrt_q30(-1));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rsqrt_q30(ONE / 4)); /* 1/sqrt(0.25) = 2 */
    TEST_ASSERT_EQUAL_INT(ONE, imuq_rsqrt_q30(ONE));
    TEST_ASSERT_DOUBLE_WITHIN(1.0, 1.0 / sqrt(d30(MAX32)) / LSB30,
                              (double)imuq_rsqrt_q30(MAX32));
}

/* ---- rsqrt_u64 (`rsqrt_u64`) ---- */

/* m 2^(-30 - e) against 1/sqrt(x): within 1 LSB of m, m in [2^30, 2^31], e in [1, 32]. */
static void check_rsqrt_u64(uint64_t x)
{
    int e = -100;
    const uint32_t m = imuq_rsqrt_u64(x, &e);
    const double ref_m = 1.0 / sqrt((double)x) * ldexp(1.0, 30 + e);
    TEST_ASSERT_TRUE(e >= 1 && e <= 32);
    TEST_ASSERT_TRUE(m >= (uint32_t)1 << 30 && m <= (uint32_t)1 << 31);
    TEST_ASSERT_DOUBLE_WITHIN(1.0, ref_m, (double)m);
}

static void test_bad_rsqrt_u64_zero(void)
{
    int e = 99;
    TEST_ASSERT_EQUAL_UINT(0u, imuq_rsqrt_u64(0u, &e)); /* 0 is no valid mantissa */
    TEST_ASSERT_EQUAL_INT(0, e);
}

static void test_bad_rsqrt_u64_huge(void)
{
    int e = 0;
    TEST_ASSERT_EQUAL_UINT((uint32_t)1 << 30, imuq_rsqrt_u64(UINT64_MAX, &e));
    TEST_ASSERT_EQUAL_INT(32, e);
    check_rsqrt_u64(UINT64_MAX);
    check_rsqrt_u64(UINT64_MAX / 3u);
    check_rsqrt_u64((uint64_t)1 << 63);
    check_rsqrt_u64(1u);
    check_rsqrt_u64(3u);
}

static void test_bad_rsqrt_u64_null(void)
{
    const uint64_t xs[4] = {0u, 1u, 12345u, UINT64_MAX};
    unsigned i;
    for (i = 0u; i < 4u; ++i) {
        int e = 0;
        const uint32_t with_exp = imuq_rsqrt_u64(xs[i], &e);
        TEST_ASSERT_EQUAL_UINT(with_exp, imuq_rsqrt_u64(xs[i], NULL));
    }
}

/* ---- sincos/sin/cos_q30 (`sincos`) ---- */

/* sincos, sin and cos of a against double, within 2 LSB, and in [-1, 1]. */
static void check_sincos(imuq_angle_q29_t a)
{
    int32_t s = CANARY;
    int32_t c = CANARY;
    imuq_sincos_q30(a, &s, &c);
    TEST_ASSERT_DOUBLE_WITHIN(TRIG_LSB, sin(angle_rad(a)) / LSB30, (double)s);
    TEST_ASSERT_DOUBLE_WITHIN(TRIG_LSB, cos(angle_rad(a)) / LSB30, (double)c);
    TEST_ASSERT_TRUE(s >= -ONE && s <= ONE && c >= -ONE && c <= ONE);
    TEST_ASSERT_EQUAL_INT(s, imuq_sin_q30(a));
    TEST_ASSERT_EQUAL_INT(c, imuq_cos_q30(a));
}

static void test_bad_sincos_zero(void)
{
    int32_t s = CANARY;
    int32_t c = CANARY;
    imuq_sincos_q30(0, &s, &c);
    TEST_ASSERT_EQUAL_INT(0, s);
    TEST_ASSERT_EQUAL_INT(ONE, c);
    TEST_ASSERT_EQUAL_INT(0, imuq_sin_q30(0));
    TEST_ASSERT_EQUAL_INT(ONE, imuq_cos_q30(0));
}

static void test_bad_sincos_huge(void)
{
    check_sincos(MIN32); /* -4 rad */
    check_sincos(MAX32); /* 4 rad */
    check_sincos(-MAX32);
    check_sincos(IMUQ_ANGLE_Q29_PI);
    check_sincos(-IMUQ_ANGLE_Q29_PI);
    check_sincos(1);
    check_sincos(-1);
}

static void test_bad_sincos_alias(void)
{
    /* the angle is passed by value: an output may be stored over it */
    const imuq_angle_q29_t a0 = IMUQ_ANGLE_Q29_HALF_PI / 3; /* 30 degrees */
    int32_t a = a0;
    int32_t c = CANARY;
    int32_t b = a0;
    imuq_sincos_q30(a, &a, &c);
    TEST_ASSERT_EQUAL_INT(imuq_sin_q30(a0), a);
    TEST_ASSERT_EQUAL_INT(imuq_cos_q30(a0), c);
    b = imuq_cos_q30(b);
    TEST_ASSERT_EQUAL_INT(c, b);
    b = a0;
    b = imuq_sin_q30(b);
    TEST_ASSERT_EQUAL_INT(a, b);
}

static void test_bad_sincos_null(void)
{
    const imuq_angle_q29_t a = IMUQ_ANGLE_Q29_HALF_PI / 3;
    int32_t s = CANARY;
    int32_t c = CANARY;
    imuq_sincos_q30(a, NULL, &c);
    TEST_ASSERT_EQUAL_INT(imuq_cos_q30(a), c);
    imuq_sincos_q30(a, &s, NULL);
    TEST_ASSERT_EQUAL_INT(imuq_sin_q30(a), s);
    imuq_sincos_q30(a, NULL, NULL); /* nothing to write, no crash */
}

/* ---- atan2_q29 (`atan2`) ---- */

static void check_atan2(int32_t y, int32_t x)
{
    const imuq_angle_q29_t r = imuq_atan2_q29(y, x);
    TEST_ASSERT_TRUE(r > -IMUQ_ANGLE_Q29_PI && r <= IMUQ_ANGLE_Q29_PI);
    TEST_ASSERT_DOUBLE_WITHIN(ANGLE_TOL, atan2((double)y, (double)x), angle_rad(r));
}

static void test_bad_atan2_zero(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_atan2_q29(0, 0)); /* no direction: 0 */
    TEST_ASSERT_EQUAL_INT(0, imuq_atan2_q29(0, 5));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_atan2_q29(0, -5));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_atan2_q29(0, MIN32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_atan2_q29(5, 0));
    TEST_ASSERT_EQUAL_INT(-IMUQ_ANGLE_Q29_HALF_PI, imuq_atan2_q29(-5, 0));
    TEST_ASSERT_EQUAL_INT(-IMUQ_ANGLE_Q29_HALF_PI, imuq_atan2_q29(MIN32, 0));
}

static void test_bad_atan2_huge(void)
{
    check_atan2(MIN32, MIN32);
    check_atan2(MIN32, MAX32);
    check_atan2(MAX32, MIN32);
    check_atan2(MAX32, MAX32);
    check_atan2(1, MIN32);  /* just below +pi */
    check_atan2(-1, MIN32); /* just above -pi */
    check_atan2(MIN32, 1);
    check_atan2(1, MAX32);
}

/* ---- asin/acos_q29 (`asin_acos`) ---- */

static void test_bad_asin_acos_zero(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_asin_q29(0));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_acos_q29(0));
}

static void test_bad_asin_acos_huge(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(MAX32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(ONE));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(ONE + 1));
    TEST_ASSERT_EQUAL_INT(-IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(MIN32));
    TEST_ASSERT_EQUAL_INT(-IMUQ_ANGLE_Q29_HALF_PI, imuq_asin_q29(-ONE));
    TEST_ASSERT_EQUAL_INT(0, imuq_acos_q29(MAX32));
    TEST_ASSERT_EQUAL_INT(0, imuq_acos_q29(ONE));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_acos_q29(MIN32));
    TEST_ASSERT_EQUAL_INT(IMUQ_ANGLE_Q29_PI, imuq_acos_q29(-ONE));
    /* just inside the range */
    TEST_ASSERT_DOUBLE_WITHIN(ANGLE_TOL, asin(d30(ONE - 1)), angle_rad(imuq_asin_q29(ONE - 1)));
    TEST_ASSERT_DOUBLE_WITHIN(ANGLE_TOL, acos(d30(1 - ONE)), angle_rad(imuq_acos_q29(1 - ONE)));
}

/* ---- angle_wrap_q29 (`angle_wrap`) ---- */

static void test_bad_angle_wrap_zero(void)
{
    TEST_ASSERT_EQUAL_INT(0, imuq_angle_wrap_q29(0));
}

static void test_bad_angle_wrap_huge(void)
{
    const imuq_angle_q29_t pi = IMUQ_ANGLE_Q29_PI;
    const imuq_angle_q29_t hi = imuq_angle_wrap_q29(MAX32);
    const imuq_angle_q29_t lo = imuq_angle_wrap_q29(MIN32);
    TEST_ASSERT_DOUBLE_WITHIN(2.0 * LSB29, angle_rad(MAX32) - 2.0 * PI_D, angle_rad(hi));
    TEST_ASSERT_DOUBLE_WITHIN(2.0 * LSB29, angle_rad(MIN32) + 2.0 * PI_D, angle_rad(lo));
    TEST_ASSERT_TRUE(hi > -pi && hi <= pi && lo > -pi && lo <= pi);
    TEST_ASSERT_EQUAL_INT(pi, imuq_angle_wrap_q29(pi));
    TEST_ASSERT_EQUAL_INT(pi, imuq_angle_wrap_q29(-pi)); /* (-pi, pi]: -pi -> pi */
    TEST_ASSERT_EQUAL_INT(-pi + 1, imuq_angle_wrap_q29(pi + 1));
}

/* ---- dt_from_us_q32 (`dt_from_us`) ---- */

static void test_bad_dt_from_us_zero(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_from_us_q32(0u));
}

static void test_bad_dt_from_us_huge(void)
{
    TEST_ASSERT_EQUAL_UINT(4294963001u, imuq_dt_from_us_q32(999999u)); /* round(999999 * 2^32 / 1e6) */
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_from_us_q32(1000000u));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_from_us_q32(1000001u));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_from_us_q32(UINT32_MAX));
}

/* ---- vec3_dot/cross_q30 (`vec3_dot_cross`) ---- */

static void test_bad_vec3_dot_cross_zero(void)
{
    const imuq_vec3_q30_t z = v30(0, 0, 0);
    const imuq_vec3_q30_t v = v30(MIN32, MAX32, 12345);
    TEST_ASSERT_EQUAL_INT(0, imuq_vec3_dot_q30(z, v));
    TEST_ASSERT_EQUAL_INT(0, imuq_vec3_dot_q30(v, z));
    assert_vec_eq(z, imuq_vec3_cross_q30(z, v));
    assert_vec_eq(z, imuq_vec3_cross_q30(v, z));
    assert_vec_eq(z, imuq_vec3_cross_q30(v, v)); /* parallel: zero */
}

static void test_bad_vec3_dot_cross_huge(void)
{
    const imuq_vec3_q30_t m = v30(MIN32, MIN32, MIN32);
    const imuq_vec3_q30_t x = v30(MAX32, MAX32, MAX32);
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_vec3_dot_q30(m, m)); /* 12 saturates */
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_vec3_dot_q30(m, x));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_vec3_dot_q30(x, x));
    assert_vec_eq(v30(0, 0, 0), imuq_vec3_cross_q30(m, x)); /* parallel */
    assert_vec_eq(v30(0, 0, MAX32), imuq_vec3_cross_q30(v30(MIN32, 0, 0), v30(0, MIN32, 0)));
    /* x y' - y x' = 2^63 - 2^31 in the exact product: no overflow, saturates */
    assert_vec_eq(v30(0, 0, MAX32),
                  imuq_vec3_cross_q30(v30(MIN32, MIN32, 0), v30(MAX32, MIN32, 0)));
    assert_vec_eq(v30(0, 0, MIN32),
                  imuq_vec3_cross_q30(v30(MAX32, MIN32, 0), v30(MIN32, MIN32, 0)));
}

/* ---- vec3_normalize_q30 (`vec3_normalize`) ---- */

static void test_bad_vec3_normalize_zero(void)
{
    imuq_vec3_q30_t out = canary_vec();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_vec3_normalize_q30(v30(0, 0, 0), &out));
    assert_vec_eq(v30(0, 0, 0), out);
}

static void test_bad_vec3_normalize_huge(void)
{
    imuq_vec3_q30_t out = canary_vec();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(v30(MIN32, MIN32, MIN32), &out));
    assert_vec_dir(DIR_LSB, -1.0, -1.0, -1.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(v30(MIN32, 0, 0), &out));
    assert_vec_dir(DIR_LSB, -1.0, 0.0, 0.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(v30(MAX32, MIN32, 1), &out));
    assert_vec_dir(DIR_LSB, (double)MAX32, (double)MIN32, 1.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(v30(0, 0, -1), &out));
    assert_vec_dir(DIR_LSB, 0.0, 0.0, -1.0, out);
}

static void test_bad_vec3_normalize_alias(void)
{
    imuq_vec3_q30_t v = v30(3 * 100000, 4 * 100000, 0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_normalize_q30(v, &v));
    assert_vec_dir(DIR_LSB, 3.0, 4.0, 0.0, v);
}

static void test_bad_vec3_normalize_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_normalize_q30(v30(1, 2, 3), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_normalize_q30(v30(0, 0, 0), NULL));
}

/* ---- vec3_direction_q16 (`vec3_direction`) ---- */

static void test_bad_vec3_direction_zero(void)
{
    imuq_vec3_q30_t out = canary_vec();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_vec3_direction_q16(v16(0, 0, 0), &out));
    assert_vec_eq(v30(0, 0, 0), out);
}

static void test_bad_vec3_direction_huge(void)
{
    imuq_vec3_q30_t out = canary_vec();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_direction_q16(v16(MIN32, MIN32, MIN32), &out));
    assert_vec_dir(DIR_LSB, -1.0, -1.0, -1.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_direction_q16(v16(0, MAX32, 0), &out));
    assert_vec_dir(DIR_LSB, 0.0, 1.0, 0.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_vec3_direction_q16(v16(1, 0, MIN32), &out));
    assert_vec_dir(DIR_LSB, 1.0, 0.0, (double)MIN32, out);
}

static void test_bad_vec3_direction_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_direction_q16(v16(1, 2, 3), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_vec3_direction_q16(v16(0, 0, 0), NULL));
}

/* ============================ quat_q30.h =================================================== */

/* ---- add/sub/scale/mul/conj/dot/norm_sq (`quat_arith`) ---- */

static void test_bad_quat_arith_zero(void)
{
    const imuq_quat_q30_t z = q30(0, 0, 0, 0);
    const imuq_quat_q30_t q = q30(MIN32, MAX32, ONE, -ONE);
    assert_quat_eq(z, imuq_quat_add_q30(z, z));
    assert_quat_eq(q, imuq_quat_add_q30(q, z));
    assert_quat_eq(z, imuq_quat_sub_q30(q, q));
    assert_quat_eq(z, imuq_quat_scale_q30(q, 0));
    assert_quat_eq(z, imuq_quat_scale_q30(z, MIN32));
    assert_quat_eq(z, imuq_quat_mul_q30(z, q));
    assert_quat_eq(z, imuq_quat_mul_q30(q, z));
    assert_quat_eq(z, imuq_quat_conj_q30(z));
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_dot_q30(z, q));
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_norm_sq_q30(z));
}

static void test_bad_quat_arith_huge(void)
{
    const imuq_quat_q30_t m = q30(MIN32, MIN32, MIN32, MIN32);
    const imuq_quat_q30_t x = q30(MAX32, MAX32, MAX32, MAX32);
    assert_quat_eq(x, imuq_quat_add_q30(x, x));
    assert_quat_eq(m, imuq_quat_add_q30(m, m));
    assert_quat_eq(q30(-1, -1, -1, -1), imuq_quat_add_q30(m, x));
    assert_quat_eq(m, imuq_quat_sub_q30(m, x));
    assert_quat_eq(x, imuq_quat_sub_q30(x, m));
    assert_quat_eq(x, imuq_quat_scale_q30(m, MIN32)); /* (-2)(-2) = 4 saturates */
    assert_quat_eq(m, imuq_quat_scale_q30(m, ONE));
    assert_quat_eq(m, imuq_quat_scale_q30(x, MIN32));
    /* (-2, -2, -2, -2)^2 = (4 - 12, 8, 8, 8) saturates; the sums of four 2^62 products do
     * not overflow */
    assert_quat_eq(q30(MIN32, MAX32, MAX32, MAX32), imuq_quat_mul_q30(m, m));
    assert_quat_eq(q30(MAX32, MIN32, MIN32, MIN32), imuq_quat_mul_q30(m, x));
    assert_quat_eq(q30(MIN32, MAX32, MAX32, MAX32), imuq_quat_conj_q30(m));
    assert_quat_eq(q30(MAX32, -MAX32, -MAX32, -MAX32), imuq_quat_conj_q30(x));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_quat_dot_q30(m, m));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_quat_dot_q30(m, x));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_quat_norm_sq_q30(m));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_quat_norm_sq_q30(x));
}

static void test_bad_quat_arith_nonunit(void)
{
    /* |q| = 0.707: every operation is plain arithmetic, no normalisation */
    const imuq_quat_q30_t q = q30(ONE / 2, ONE / 2, 0, 0);
    assert_quat_eq(q30(ONE, ONE, 0, 0), imuq_quat_add_q30(q, q));
    assert_quat_eq(q30(0, 0, 0, 0), imuq_quat_sub_q30(q, q));
    assert_quat_eq(q30(ONE / 4, ONE / 4, 0, 0), imuq_quat_scale_q30(q, ONE / 2));
    assert_quat_eq(q30(0, ONE / 2, 0, 0), imuq_quat_mul_q30(q, q));
    assert_quat_eq(q30(ONE / 2, -ONE / 2, 0, 0), imuq_quat_conj_q30(q));
    TEST_ASSERT_EQUAL_INT(ONE / 2, imuq_quat_dot_q30(q, q));
    TEST_ASSERT_EQUAL_INT(ONE / 2, imuq_quat_norm_sq_q30(q));
}

/* ---- normalize_q30 (`quat_normalize`) ---- */

static void test_bad_quat_normalize_zero(void)
{
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_normalize_q30(q30(0, 0, 0, 0), &out));
    assert_identity(out);
}

static void test_bad_quat_normalize_huge(void)
{
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_normalize_q30(q30(MIN32, MIN32, MIN32, MIN32), &out));
    assert_quat_dir(NORM_LSB, -1.0, -1.0, -1.0, -1.0, out);
    assert_unit(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(q30(MAX32, MIN32, MAX32, MIN32), &out));
    assert_quat_dir(NORM_LSB, (double)MAX32, (double)MIN32, (double)MAX32, (double)MIN32, out);
    assert_unit(out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(q30(MIN32, 0, 0, 0), &out));
    assert_quat_dir(NORM_LSB, -1.0, 0.0, 0.0, 0.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(q30(0, 0, 1, 0), &out));
    assert_quat_dir(NORM_LSB, 0.0, 0.0, 1.0, 0.0, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(q30(1, -1, 1, -1), &out));
    assert_quat_dir(NORM_LSB, 1.0, -1.0, 1.0, -1.0, out);
}

static void test_bad_quat_normalize_nonunit(void)
{
    /* both paths: far from unit (|q| = 0.3, 1.9) and nearly unit (| |q|^2 - 1 | < 2^-8) */
    const imuq_quat_q30_t qs[3] = {q30(ONE / 10, -2 * ONE / 10, ONE / 5, 0),
                                   q30(ONE - ONE / 10, ONE, ONE, ONE),
                                   q30(ONE + (ONE >> 10), 0, 0, 0)};
    unsigned i;
    for (i = 0u; i < 3u; ++i) {
        imuq_quat_q30_t out = canary_quat();
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(qs[i], &out));
        assert_quat_dir(NORM_LSB, d30(qs[i].w), d30(qs[i].x), d30(qs[i].y), d30(qs[i].z), out);
        assert_unit(out);
    }
}

static void test_bad_quat_normalize_alias(void)
{
    imuq_quat_q30_t q = q30(ONE / 3, ONE / 3, -ONE / 3, ONE / 3);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_normalize_q30(q, &q));
    assert_quat_dir(NORM_LSB, 0.5, 0.5, -0.5, 0.5, q);
    q = q30(0, 0, 0, 0);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_normalize_q30(q, &q));
    assert_identity(q);
}

static void test_bad_quat_normalize_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_normalize_q30(q30(ONE, 0, 0, 0), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_normalize_q30(q30(0, 0, 0, 0), NULL));
}

/* ---- rotate/rotate_inv_q30, _q16 (`quat_rotate`) ---- */

static void test_bad_quat_rotate_zero(void)
{
    /* zero q returns v unchanged; zero v gives zero */
    const imuq_quat_q30_t z = q30(0, 0, 0, 0);
    const imuq_quat_q30_t q = q30(ONE / 2, ONE / 2, ONE / 2, ONE / 2);
    const imuq_vec3_q30_t v = v30(MIN32, 12345, MAX32);
    const imuq_vec3_q16_t w = v16(MIN32, 12345, MAX32);
    imuq_vec3_q16_t r16;
    assert_vec_eq(v, imuq_quat_rotate_q30(z, v));
    assert_vec_eq(v, imuq_quat_rotate_inv_q30(z, v));
    r16 = imuq_quat_rotate_q16(z, w);
    assert_vec_eq(v, v30(r16.x, r16.y, r16.z));
    r16 = imuq_quat_rotate_inv_q16(z, w);
    assert_vec_eq(v, v30(r16.x, r16.y, r16.z));
    assert_vec_eq(v30(0, 0, 0), imuq_quat_rotate_q30(q, v30(0, 0, 0)));
    assert_vec_eq(v30(0, 0, 0), imuq_quat_rotate_inv_q30(q, v30(0, 0, 0)));
    r16 = imuq_quat_rotate_q16(q, v16(0, 0, 0));
    assert_vec_eq(v30(0, 0, 0), v30(r16.x, r16.y, r16.z));
    r16 = imuq_quat_rotate_inv_q16(q, v16(0, 0, 0));
    assert_vec_eq(v30(0, 0, 0), v30(r16.x, r16.y, r16.z));
}

static void test_bad_quat_rotate_huge(void)
{
    const int32_t vm[3] = {MAX32, MIN32, MAX32};
    const int32_t vx[3] = {ONE, 0, 0};
    const imuq_quat_q30_t z90 = q30(759250125, 0, 0, 759250125); /* 90 deg about z */
    check_rotations(q30(ONE, 0, 0, 0), vm);                      /* extreme v */
    check_rotations(z90, vm);                                    /* saturating results */
    check_rotations(q30(MIN32, MIN32, MIN32, MIN32), vx);        /* extreme q */
    check_rotations(q30(MIN32, MIN32, MIN32, MIN32), vm);
    check_rotations(q30(MAX32, 0, MIN32, 0), vm);
}

static void test_bad_quat_rotate_nonunit(void)
{
    /* far from unit (normalised first) and nearly unit (first-order 1/|q|^2) */
    const int32_t v[3] = {ONE / 3, -ONE / 2, ONE / 5};
    check_rotations(q30(ONE, ONE, 0, 0), v);            /* |q| = sqrt(2) */
    check_rotations(q30(ONE / 8, 0, -ONE / 8, ONE / 8), v); /* |q| = 0.22 */
    check_rotations(q30(ONE + (ONE >> 16), 0, 0, 0), v);    /* |q|^2 - 1 = 2^-15 */
    check_rotations(q30(ONE / 2 + 1000, ONE / 2, -ONE / 2, ONE / 2), v);
}

/* ---- integrate_q30 (`quat_integrate`) ---- */

/* q (x) exp((0, omega dt / 2)) in double, from the fixed inputs. */
static void ref_integrate(imuq_quat_q30_t q, imuq_vec3_q25_t w, imuq_dt_q32_t dt, double r[4])
{
    const double s = (double)dt / 4294967296.0 / 2.0 / 33554432.0;
    const double h[3] = {(double)w.x * s, (double)w.y * s, (double)w.z * s};
    const double a = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double k = a > 0.0 ? sin(a) / a : 1.0;
    const double e[4] = {cos(a), h[0] * k, h[1] * k, h[2] * k};
    const double n = qnorm(q);
    const double qd[4] = {d30(q.w) / n, d30(q.x) / n, d30(q.y) / n, d30(q.z) / n};
    dmul(qd, e, r);
}

static imuq_vec3_q25_t rate(int32_t x, int32_t y, int32_t z)
{
    imuq_vec3_q25_t w;
    w.x = x;
    w.y = y;
    w.z = z;
    return w;
}

static void test_bad_quat_integrate_zero(void)
{
    const imuq_quat_q30_t q = q30(ONE / 2, ONE / 4, 0, 0); /* non-unit */
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_integrate_q30(q30(0, 0, 0, 0), rate(ONE, 0, 0), 42949673u,
                                                  &out));
    assert_identity(out);
    /* dt == 0 and omega == 0: q normalised */
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(q, rate(MAX32, MIN32, 5), 0u, &out));
    assert_quat_dir(NORM_LSB, 2.0, 1.0, 0.0, 0.0, out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(q, rate(0, 0, 0), UINT32_MAX, &out));
    assert_quat_dir(NORM_LSB, 2.0, 1.0, 0.0, 0.0, out);
}

static void test_bad_quat_integrate_huge(void)
{
    /* +-64 rad/s on every axis for ~1 s (110 rad), and the most extreme q */
    const imuq_vec3_q25_t ws[3] = {rate(MIN32, MIN32, MIN32), rate(MAX32, MAX32, MAX32),
                                   rate(MAX32, MIN32, 0)};
    const imuq_quat_q30_t qs[2] = {q30(ONE, 0, 0, 0), q30(MIN32, MIN32, MIN32, MIN32)};
    unsigned i;
    unsigned j;
    for (i = 0u; i < 3u; ++i) {
        for (j = 0u; j < 2u; ++j) {
            imuq_quat_q30_t out = canary_quat();
            double r[4];
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(qs[j], ws[i], UINT32_MAX, &out));
            assert_unit(out);
            ref_integrate(qs[j], ws[i], UINT32_MAX, r);
            assert_rot_within(5e-7, r, out); /* documented <= 2^7 * 2 LSB per component */
        }
    }
}

static void test_bad_quat_integrate_nonunit(void)
{
    const imuq_quat_q30_t q = q30(ONE, ONE, -ONE / 2, 0); /* |q| = 1.5 */
    const imuq_vec3_q25_t w = rate(IMUQ_RATE_Q25_ONE, -IMUQ_RATE_Q25_ONE / 2, 3);
    const imuq_dt_q32_t dt = imuq_dt_from_us_q32(10000u);
    imuq_quat_q30_t out = canary_quat();
    double r[4];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(q, w, dt, &out));
    assert_unit(out);
    ref_integrate(q, w, dt, r);
    assert_rot_within(2e-8, r, out);
}

static void test_bad_quat_integrate_alias(void)
{
    const imuq_quat_q30_t q0 = q30(ONE / 2, ONE / 2, ONE / 2, ONE / 2);
    const imuq_vec3_q25_t w = rate(0, 0, IMUQ_RATE_Q25_ONE);
    const imuq_dt_q32_t dt = imuq_dt_from_us_q32(10000u);
    imuq_quat_q30_t sep = canary_quat();
    imuq_quat_q30_t q = q0;
    double r[4];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(q0, w, dt, &sep));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_integrate_q30(q, w, dt, &q));
    assert_quat_eq(sep, q);
    /* and both are the right answer (double reference) */
    assert_unit(q);
    ref_integrate(q0, w, dt, r);
    assert_rot_within(2e-8, r, q);
}

static void test_bad_quat_integrate_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_integrate_q30(q30(ONE, 0, 0, 0), rate(1, 2, 3), 100u, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_integrate_q30(q30(0, 0, 0, 0), rate(1, 2, 3), 100u, NULL));
}

/* ---- to_mat3_q30 (`quat_to_mat3`) ---- */

static void assert_mat_near(const int32_t e[9], const imuq_mat3_q30_t *m, double tol_lsb)
{
    unsigned i;
    for (i = 0u; i < 9u; ++i) {
        TEST_ASSERT_DOUBLE_WITHIN(tol_lsb, (double)e[i], (double)m->m[i]);
        TEST_ASSERT_TRUE(m->m[i] >= -ONE && m->m[i] <= ONE);
    }
}

static imuq_mat3_q30_t canary_mat(void)
{
    imuq_mat3_q30_t m;
    unsigned i;
    for (i = 0u; i < 9u; ++i) {
        m.m[i] = CANARY;
    }
    return m;
}

static void test_bad_quat_to_mat3_zero(void)
{
    static const int32_t id[9] = {ONE, 0, 0, 0, ONE, 0, 0, 0, ONE};
    imuq_mat3_q30_t m = canary_mat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_to_mat3_q30(q30(0, 0, 0, 0), &m));
    assert_mat_near(id, &m, 0.0);
}

static void test_bad_quat_to_mat3_huge(void)
{
    /* (-1, -1, -1, -1) / 2: 120 deg about (1, 1, 1), x -> y -> z */
    static const int32_t cyc[9] = {0, 0, ONE, ONE, 0, 0, 0, ONE, 0};
    static const int32_t id[9] = {ONE, 0, 0, 0, ONE, 0, 0, 0, ONE};
    imuq_mat3_q30_t m = canary_mat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_mat3_q30(q30(MIN32, MIN32, MIN32, MIN32), &m));
    assert_mat_near(cyc, &m, NORM_LSB);
    m = canary_mat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_mat3_q30(q30(MAX32, 0, 0, 0), &m));
    assert_mat_near(id, &m, NORM_LSB);
    m = canary_mat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_mat3_q30(q30(MIN32, 0, 0, 0), &m));
    assert_mat_near(id, &m, NORM_LSB);
}

static void test_bad_quat_to_mat3_nonunit(void)
{
    /* (1, 1, 0, 0): 90 deg about x, normalised first */
    static const int32_t rx[9] = {ONE, 0, 0, 0, 0, -ONE, 0, ONE, 0};
    imuq_mat3_q30_t m = canary_mat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_mat3_q30(q30(ONE, ONE, 0, 0), &m));
    assert_mat_near(rx, &m, NORM_LSB);
    m = canary_mat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_mat3_q30(q30(ONE / 64, ONE / 64, 0, 0), &m));
    assert_mat_near(rx, &m, NORM_LSB);
}

static void test_bad_quat_to_mat3_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_mat3_q30(q30(ONE, 0, 0, 0), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_mat3_q30(q30(0, 0, 0, 0), NULL));
}

/* ---- to_euler_q30 (`quat_to_euler`) ---- */

static imuq_euler_q29_t canary_euler(void)
{
    imuq_euler_q29_t e;
    e.roll = CANARY;
    e.pitch = CANARY;
    e.yaw = CANARY;
    return e;
}

static void assert_euler_near(double roll, double pitch, double yaw, imuq_euler_q29_t e)
{
    TEST_ASSERT_DOUBLE_WITHIN(1.7e-5, roll, angle_rad(e.roll)); /* documented bound */
    TEST_ASSERT_DOUBLE_WITHIN(1.7e-5, pitch, angle_rad(e.pitch));
    TEST_ASSERT_DOUBLE_WITHIN(1.7e-5, yaw, angle_rad(e.yaw));
}

static void test_bad_quat_to_euler_zero(void)
{
    imuq_euler_q29_t e = canary_euler();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_quat_to_euler_q30(q30(0, 0, 0, 0), &e));
    TEST_ASSERT_EQUAL_INT(0, e.roll);
    TEST_ASSERT_EQUAL_INT(0, e.pitch);
    TEST_ASSERT_EQUAL_INT(0, e.yaw);
    /* cos(pitch) = 0 (90 degrees nose up, then 30 degrees of yaw): gimbal lock, roll 0 */
    {
        imuq_euler_q29_t ein;
        imuq_quat_q30_t q;
        ein.roll = 0;
        ein.pitch = IMUQ_ANGLE_Q29_HALF_PI;
        ein.yaw = IMUQ_ANGLE_Q29_HALF_PI / 3;
        q = imuq_quat_from_euler_q30(ein);
        e = canary_euler();
        TEST_ASSERT_EQUAL_INT(IMUQ_INFO_GIMBAL_LOCK, imuq_quat_to_euler_q30(q, &e));
        TEST_ASSERT_EQUAL_INT(0, e.roll);
        assert_euler_near(0.0, PI_D / 2.0, PI_D / 6.0, e);
    }
}

static void test_bad_quat_to_euler_huge(void)
{
    /* (-1, -1, -1, -1) / 2 = R [[0,0,1],[1,0,0],[0,1,0]]: roll 90, pitch 0, yaw 90 deg */
    imuq_euler_q29_t e = canary_euler();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_q30(q30(MIN32, MIN32, MIN32, MIN32), &e));
    assert_euler_near(PI_D / 2.0, 0.0, PI_D / 2.0, e);
    e = canary_euler();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_q30(q30(MAX32, 0, 0, 0), &e));
    assert_euler_near(0.0, 0.0, 0.0, e);
    e = canary_euler();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_q30(q30(0, 0, 0, MIN32), &e)); /* yaw pi */
    assert_euler_near(0.0, 0.0, PI_D, e);
}

static void test_bad_quat_to_euler_nonunit(void)
{
    /* 1.9 x and 0.001 x (cos 15, sin 15, 0, 0): roll 30 degrees (the reference is the roll
     * of the rounded components) */
    const double c = cos(PI_D / 12.0);
    const double s = sin(PI_D / 12.0);
    const double scale[2] = {1.9, 1e-3};
    unsigned i;
    for (i = 0u; i < 2u; ++i) {
        const imuq_quat_q30_t q =
            q30((int32_t)(scale[i] * c / LSB30), (int32_t)(scale[i] * s / LSB30), 0, 0);
        imuq_euler_q29_t e = canary_euler();
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_to_euler_q30(q, &e));
        assert_euler_near(2.0 * atan2((double)q.x, (double)q.w), 0.0, 0.0, e);
    }
}

static void test_bad_quat_to_euler_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_euler_q30(q30(ONE, 0, 0, 0), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_to_euler_q30(q30(0, 0, 0, 0), NULL));
}

/* ---- from_euler_q30 (`quat_from_euler`) ---- */

static imuq_euler_q29_t euler(int32_t r, int32_t p, int32_t y)
{
    imuq_euler_q29_t e;
    e.roll = r;
    e.pitch = p;
    e.yaw = y;
    return e;
}

/* Rz(yaw) Ry(pitch) Rx(roll) in double. */
static void ref_from_euler(imuq_euler_q29_t e, double q[4])
{
    const double hr = angle_rad(e.roll) / 2.0;
    const double hp = angle_rad(e.pitch) / 2.0;
    const double hy = angle_rad(e.yaw) / 2.0;
    const double qz[4] = {cos(hy), 0.0, 0.0, sin(hy)};
    const double qy[4] = {cos(hp), 0.0, sin(hp), 0.0};
    const double qx[4] = {cos(hr), sin(hr), 0.0, 0.0};
    double t[4];
    dmul(qz, qy, t);
    dmul(t, qx, q);
}

static void test_bad_quat_from_euler_zero(void)
{
    assert_identity(imuq_quat_from_euler_q30(euler(0, 0, 0)));
}

static void test_bad_quat_from_euler_huge(void)
{
    const imuq_euler_q29_t es[4] = {euler(MIN32, MIN32, MIN32), euler(MAX32, MAX32, MAX32),
                                    euler(MIN32, MAX32, 0), euler(0, -MAX32, MIN32)};
    unsigned i;
    for (i = 0u; i < 4u; ++i) {
        double r[4];
        const imuq_quat_q30_t q = imuq_quat_from_euler_q30(es[i]);
        assert_unit(q);
        ref_from_euler(es[i], r);
        assert_rot_within(2e-8, r, q);
    }
}

/* ---- from_axis_angle_q30 (`quat_from_axis_angle`) ---- */

static void ref_axis_angle(double ax, double ay, double az, double angle, double q[4])
{
    const double n = sqrt(ax * ax + ay * ay + az * az);
    q[0] = cos(angle / 2.0);
    q[1] = sin(angle / 2.0) * ax / n;
    q[2] = sin(angle / 2.0) * ay / n;
    q[3] = sin(angle / 2.0) * az / n;
}

static void test_bad_quat_from_axis_angle_zero(void)
{
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_axis_angle_q30(v30(0, 0, 0), IMUQ_ANGLE_Q29_PI, &out));
    assert_identity(out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_q30(v30(0, ONE, 0), 0, &out));
    assert_identity(out);
}

static void test_bad_quat_from_axis_angle_huge(void)
{
    const imuq_vec3_q30_t axes[3] = {v30(MIN32, MIN32, MIN32), v30(MAX32, 0, 0),
                                     v30(1, MIN32, MAX32)};
    const imuq_angle_q29_t angles[3] = {MIN32, MAX32, IMUQ_ANGLE_Q29_PI};
    unsigned i;
    unsigned j;
    for (i = 0u; i < 3u; ++i) {
        for (j = 0u; j < 3u; ++j) {
            imuq_quat_q30_t out = canary_quat();
            double r[4];
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_axis_angle_q30(axes[i], angles[j], &out));
            assert_unit(out);
            ref_axis_angle((double)axes[i].x, (double)axes[i].y, (double)axes[i].z,
                           angle_rad(angles[j]), r);
            assert_rot_within(2e-8, r, out);
        }
    }
}

static void test_bad_quat_from_axis_angle_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_axis_angle_q30(v30(ONE, 0, 0), 5, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_quat_from_axis_angle_q30(v30(0, 0, 0), 5, NULL));
}

/* ---- angle_between_q29 (`quat_angle_between`) ---- */

static void test_bad_quat_angle_between_zero(void)
{
    const imuq_quat_q30_t z = q30(0, 0, 0, 0);
    const imuq_quat_q30_t q = q30(ONE / 2, ONE / 2, ONE / 2, ONE / 2);
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_angle_between_q29(z, q));
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_angle_between_q29(q, z));
    TEST_ASSERT_EQUAL_INT(0, imuq_quat_angle_between_q29(z, z));
}

static void test_bad_quat_angle_between_huge(void)
{
    const imuq_quat_q30_t m = q30(MIN32, MIN32, MIN32, MIN32);
    const imuq_quat_q30_t x = q30(MAX32, MAX32, MAX32, MAX32);
    imuq_angle_q29_t a;
    /* q and -q are the same orientation */
    TEST_ASSERT_DOUBLE_WITHIN(1e-6, 0.0, angle_rad(imuq_quat_angle_between_q29(m, x)));
    a = imuq_quat_angle_between_q29(q30(MIN32, 0, 0, 0), q30(0, MAX32, 0, 0));
    TEST_ASSERT_DOUBLE_WITHIN(ANGLE_TOL, PI_D, angle_rad(a));
    TEST_ASSERT_TRUE(a >= 0 && a <= IMUQ_ANGLE_Q29_PI);
    a = imuq_quat_angle_between_q29(m, q30(MIN32, 0, 0, 0));
    TEST_ASSERT_DOUBLE_WITHIN(ANGLE_TOL, 2.0 * PI_D / 3.0, angle_rad(a));
}

static void test_bad_quat_angle_between_nonunit(void)
{
    /* 1.9 x identity and 0.001 x (cos 15, 0, 0, sin 15): 30 degrees */
    const double c = cos(PI_D / 12.0);
    const double s = sin(PI_D / 12.0);
    const imuq_quat_q30_t b = q30((int32_t)(1e-3 * c / LSB30), 0, 0, (int32_t)(1e-3 * s / LSB30));
    const imuq_angle_q29_t a = imuq_quat_angle_between_q29(q30(2040109465, 0, 0, 0), b);
    /* the reference is the angle of the rounded b */
    TEST_ASSERT_DOUBLE_WITHIN(ANGLE_TOL, 2.0 * atan2((double)b.z, (double)b.w), angle_rad(a));
}

/* ---- canonical_q30 (`quat_canonical`) ---- */

static void test_bad_quat_canonical_zero(void)
{
    assert_quat_eq(q30(0, 0, 0, 0), imuq_quat_canonical_q30(q30(0, 0, 0, 0)));
    assert_quat_eq(q30(0, 0, 0, 5), imuq_quat_canonical_q30(q30(0, 0, 0, -5)));
}

static void test_bad_quat_canonical_huge(void)
{
    assert_quat_eq(q30(MAX32, MAX32, 0, -MAX32),
                   imuq_quat_canonical_q30(q30(MIN32, MIN32, 0, MAX32)));
    assert_quat_eq(q30(0, MAX32, -5, -5), imuq_quat_canonical_q30(q30(0, MIN32, 5, 5)));
    assert_quat_eq(q30(0, 0, 0, MAX32), imuq_quat_canonical_q30(q30(0, 0, 0, MIN32)));
    assert_quat_eq(q30(MAX32, MIN32, MIN32, MIN32),
                   imuq_quat_canonical_q30(q30(MAX32, MIN32, MIN32, MIN32)));
}

static void test_bad_quat_canonical_nonunit(void)
{
    assert_quat_eq(q30(2, -3, 0, 0), imuq_quat_canonical_q30(q30(-2, 3, 0, 0)));
    assert_quat_eq(q30(ONE + ONE / 2, 0, 0, 0), imuq_quat_canonical_q30(q30(ONE + ONE / 2, 0, 0, 0)));
}

/* ---- nlerp_q30 (`quat_nlerp`) ---- */

/* normalize(a + t (+-b - a)) in double (shortest path). */
static void ref_nlerp(imuq_quat_q30_t a, imuq_quat_q30_t b, int32_t t, double r[4])
{
    const double ad[4] = {d30(a.w), d30(a.x), d30(a.y), d30(a.z)};
    const double bd[4] = {d30(b.w), d30(b.x), d30(b.y), d30(b.z)};
    const double dot = ad[0] * bd[0] + ad[1] * bd[1] + ad[2] * bd[2] + ad[3] * bd[3];
    const double sg = dot < 0.0 ? -1.0 : 1.0;
    const double td = d30(t);
    int i;
    for (i = 0; i < 4; ++i) {
        r[i] = ad[i] + td * (sg * bd[i] - ad[i]);
    }
}

static void test_bad_quat_nlerp_zero(void)
{
    const imuq_quat_q30_t q = q30(ONE, 0, 0, 0);
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_nlerp_q30(q30(0, 0, 0, 0), q, ONE / 2, &out));
    assert_identity(out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_nlerp_q30(q30(0, ONE, 0, 0), q30(0, 0, 0, 0), 0, &out));
    assert_identity(out);
    /* a zero result: a - (b - a) with b = 2a (t = -1) */
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_nlerp_q30(q30(0, ONE / 2, 0, 0), q30(0, ONE, 0, 0), -ONE,
                                              &out));
    assert_identity(out);
}

static void test_bad_quat_nlerp_huge(void)
{
    const imuq_quat_q30_t as[2] = {q30(ONE, 0, 0, 0), q30(MIN32, MIN32, MIN32, MIN32)};
    const imuq_quat_q30_t bs[2] = {q30(0, 0, ONE, 0), q30(MAX32, MIN32, MAX32, MIN32)};
    const int32_t ts[4] = {MIN32, MAX32, 0, ONE};
    unsigned i;
    unsigned j;
    unsigned k;
    for (i = 0u; i < 2u; ++i) {
        for (j = 0u; j < 2u; ++j) {
            for (k = 0u; k < 4u; ++k) {
                imuq_quat_q30_t out = canary_quat();
                double r[4];
                TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(as[i], bs[j], ts[k], &out));
                assert_unit(out);
                ref_nlerp(as[i], bs[j], ts[k], r);
                assert_rot_within(2e-8, r, out);
            }
        }
    }
}

static void test_bad_quat_nlerp_nonunit(void)
{
    const imuq_quat_q30_t a = q30(ONE + ONE / 2, 0, 0, 0);
    const imuq_quat_q30_t b = q30(0, 0, 0, ONE / 16);
    imuq_quat_q30_t out = canary_quat();
    double r[4];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(a, b, ONE / 3, &out));
    assert_unit(out);
    ref_nlerp(a, b, ONE / 3, r);
    assert_rot_within(2e-8, r, out);
}

static void test_bad_quat_nlerp_alias(void)
{
    const imuq_quat_q30_t a0 = q30(ONE, 0, 0, 0);
    const imuq_quat_q30_t b0 = q30(0, 0, 0, ONE);
    imuq_quat_q30_t sep = canary_quat();
    imuq_quat_q30_t a = a0;
    imuq_quat_q30_t b = b0;
    double r[4];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(a0, b0, ONE / 4, &sep));
    ref_nlerp(a0, b0, ONE / 4, r);
    assert_unit(sep);
    assert_rot_within(2e-8, r, sep);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(a, b, ONE / 4, &a));
    assert_quat_eq(sep, a);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_nlerp_q30(a0, b, ONE / 4, &b));
    assert_quat_eq(sep, b);
}

static void test_bad_quat_nlerp_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_nlerp_q30(q30(ONE, 0, 0, 0), q30(ONE, 0, 0, 0), 0, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_nlerp_q30(q30(0, 0, 0, 0), q30(0, 0, 0, 0), 0, NULL));
}

/* ---- slerp_q30 (`quat_slerp`) ---- */

static void test_bad_quat_slerp_zero(void)
{
    const imuq_quat_q30_t q = q30(ONE, 0, 0, 0);
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_slerp_q30(q30(0, 0, 0, 0), q, ONE / 2, &out));
    assert_identity(out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_slerp_q30(q30(0, ONE, 0, 0), q30(0, 0, 0, 0), ONE, &out));
    assert_identity(out);
}

static void test_bad_quat_slerp_huge(void)
{
    /* t outside [0, 1] is clamped: a (t <= 0) or +-b (t >= 1), normalised */
    const imuq_quat_q30_t a = q30(MIN32, MIN32, MIN32, MIN32);
    const imuq_quat_q30_t b = q30(MAX32, 0, MIN32, 0);
    const double ad[4] = {-1.0, -1.0, -1.0, -1.0};
    const double bd[4] = {1.0, 0.0, -1.0, 0.0};
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a, b, MIN32, &out));
    assert_unit(out);
    assert_rot_within(2e-8, ad, out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a, b, MAX32, &out));
    assert_unit(out);
    assert_rot_within(2e-7, bd, out); /* documented slerp error */
}

static void test_bad_quat_slerp_nonunit(void)
{
    /* 1.5 x identity to 0.01 x (90 deg about z): halfway is 45 deg about z */
    const imuq_quat_q30_t a = q30(ONE + ONE / 2, 0, 0, 0);
    const imuq_quat_q30_t b = q30(10737418, 0, 0, 10737418);
    const double half[4] = {cos(PI_D / 8.0), 0.0, 0.0, sin(PI_D / 8.0)};
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a, b, ONE / 2, &out));
    assert_unit(out);
    assert_rot_within(2e-7, half, out);
}

static void test_bad_quat_slerp_alias(void)
{
    const imuq_quat_q30_t a0 = q30(ONE, 0, 0, 0);
    const imuq_quat_q30_t b0 = q30(0, ONE, 0, 0);
    imuq_quat_q30_t sep = canary_quat();
    imuq_quat_q30_t a = a0;
    imuq_quat_q30_t b = b0;
    /* 180 deg about x, a third of the way: (cos(pi/6), sin(pi/6), 0, 0) */
    const double e[4] = {cos(PI_D / 6.0), sin(PI_D / 6.0), 0.0, 0.0};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a0, b0, ONE / 3, &sep));
    assert_unit(sep);
    assert_rot_within(2e-7, e, sep); /* documented slerp error */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a, b, ONE / 3, &a));
    assert_quat_eq(sep, a);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_slerp_q30(a0, b, ONE / 3, &b));
    assert_quat_eq(sep, b);
}

static void test_bad_quat_slerp_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_slerp_q30(q30(ONE, 0, 0, 0), q30(0, ONE, 0, 0), 0, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_slerp_q30(q30(0, 0, 0, 0), q30(0, 0, 0, 0), 0, NULL));
}

/* ---- from_two_vectors_q30 (`quat_from_two_vectors`) ---- */

static void test_bad_quat_from_two_vectors_zero(void)
{
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_two_vectors_q30(v30(0, 0, 0), v30(ONE, 0, 0), &out));
    assert_identity(out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE,
                          imuq_quat_from_two_vectors_q30(v30(ONE, 0, 0), v30(0, 0, 0), &out));
    assert_identity(out);
}

static void test_bad_quat_from_two_vectors_huge(void)
{
    const double z90[4] = {cos(PI_D / 4.0), 0.0, 0.0, sin(PI_D / 4.0)};
    const double id[4] = {1.0, 0.0, 0.0, 0.0};
    imuq_quat_q30_t out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK,
                          imuq_quat_from_two_vectors_q30(v30(MIN32, 0, 0), v30(0, MIN32, 0), &out));
    assert_unit(out);
    assert_rot_within(2e-8, z90, out);
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_q30(v30(MAX32, MIN32, MAX32),
                                                                  v30(1, -1, 1), &out));
    assert_unit(out);
    assert_rot_within(2e-8, id, out);
    /* antiparallel extremes: 180 degrees about an axis perpendicular to `from` */
    out = canary_quat();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_two_vectors_q30(v30(MIN32, MIN32, MIN32),
                                                                  v30(MAX32, MAX32, MAX32), &out));
    assert_unit(out);
    TEST_ASSERT_DOUBLE_WITHIN(NORM_LSB, 0.0, (double)out.w);
    TEST_ASSERT_DOUBLE_WITHIN(8.0 * LSB30, 0.0, d30(out.x) + d30(out.y) + d30(out.z));
}

static void test_bad_quat_from_two_vectors_null(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_two_vectors_q30(v30(ONE, 0, 0), v30(0, ONE, 0), NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL,
                          imuq_quat_from_two_vectors_q30(v30(0, 0, 0), v30(0, 0, 0), NULL));
}

/* ============================ fixed_conv.h ================================================= */

#define NAN_F ((float)NAN)
#define INF_F ((float)INFINITY)
#define TINY_F 1.4e-45f /* the smallest denormal */

/* Every scalar float -> fixed conversion of x, against `expect` for each format, via the
 * scalar, vector and Euler functions. e30, e16, e29, e25: the expected Q1.30, Q15.16, Q2.29
 * and Q6.25 values. */
static void check_from(float x, int32_t e30, int32_t e16, int32_t e29, int32_t e25)
{
    imuq_vec3_f32_t v;
    imuq_euler_f32_t ef;
    imuq_vec3_q30_t a;
    imuq_vec3_q16_t b;
    imuq_vec3_q25_t c;
    imuq_euler_q29_t e;
    v.x = x;
    v.y = 0.0f;
    v.z = x;
    ef.roll = x;
    ef.pitch = x;
    ef.yaw = 0.0f;
    TEST_ASSERT_EQUAL_INT(e30, imuq_fixed_from_f32(x, 30u));
    TEST_ASSERT_EQUAL_INT(e16, imuq_fixed_from_f32(x, 16u));
    TEST_ASSERT_EQUAL_INT(e30, imuq_q30_from_f32(x));
    TEST_ASSERT_EQUAL_INT(e16, imuq_q16_from_f32(x));
    TEST_ASSERT_EQUAL_INT(e29, imuq_angle_q29_from_f32(x));
    TEST_ASSERT_EQUAL_INT(e25, imuq_rate_q25_from_f32(x));
    a = imuq_vec3_q30_from_f32(v);
    b = imuq_vec3_q16_from_f32(v);
    c = imuq_vec3_q25_from_f32(v);
    e = imuq_euler_q29_from_f32(ef);
    TEST_ASSERT_EQUAL_INT(e30, a.x);
    TEST_ASSERT_EQUAL_INT(0, a.y);
    TEST_ASSERT_EQUAL_INT(e30, a.z);
    TEST_ASSERT_EQUAL_INT(e16, b.x);
    TEST_ASSERT_EQUAL_INT(0, b.y);
    TEST_ASSERT_EQUAL_INT(e16, b.z);
    TEST_ASSERT_EQUAL_INT(e25, c.x);
    TEST_ASSERT_EQUAL_INT(0, c.y);
    TEST_ASSERT_EQUAL_INT(e25, c.z);
    TEST_ASSERT_EQUAL_INT(e29, e.roll);
    TEST_ASSERT_EQUAL_INT(e29, e.pitch);
    TEST_ASSERT_EQUAL_INT(0, e.yaw);
}

/* ---- *_from_f32 of scalars, vectors and Euler angles (`conv_from`) ---- */

static void test_bad_conv_from_nan(void)
{
    check_from(NAN_F, 0, 0, 0, 0);
    check_from(-NAN_F, 0, 0, 0, 0);
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(NAN_F, 0u));
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(NAN_F, 62u));
}

static void test_bad_conv_from_inf(void)
{
    check_from(INF_F, MAX32, MAX32, MAX32, MAX32);
    check_from(-INF_F, MIN32, MIN32, MIN32, MIN32);
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_fixed_from_f32(INF_F, 0u));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_fixed_from_f32(-INF_F, 62u));
}

static void test_bad_conv_from_zero(void)
{
    check_from(0.0f, 0, 0, 0, 0);
    check_from(-0.0f, 0, 0, 0, 0);
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(0.0f, 62u));
}

static void test_bad_conv_from_denormal(void)
{
    check_from(DENORM, 0, 0, 0, 0);
    check_from(-DENORM, 0, 0, 0, 0);
    check_from(TINY_F, 0, 0, 0, 0);
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(DENORM, 62u)); /* 4.6e-22 LSB */
    TEST_ASSERT_EQUAL_INT(0, imuq_fixed_from_f32(-DENORM, 1000u));
}

static void test_bad_conv_from_huge(void)
{
    check_from(FLT_MAX, MAX32, MAX32, MAX32, MAX32);
    check_from(-FLT_MAX, MIN32, MIN32, MIN32, MIN32);
    check_from(1e30f, MAX32, MAX32, MAX32, MAX32);
    /* the edges of each format: -2^31 LSB is representable, +2^31 LSB saturates */
    check_from(-2.0f, MIN32, -2 * IMUQ_Q16_ONE, -2 * IMUQ_ANGLE_Q29_ONE, -2 * IMUQ_RATE_Q25_ONE);
    check_from(2.0f, MAX32, 2 * IMUQ_Q16_ONE, 2 * IMUQ_ANGLE_Q29_ONE, 2 * IMUQ_RATE_Q25_ONE);
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_angle_q29_from_f32(-4.0f));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_angle_q29_from_f32(4.0f));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_rate_q25_from_f32(64.0f));
    TEST_ASSERT_EQUAL_INT(MIN32, imuq_q16_from_f32(-32768.0f));
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_q16_from_f32(32768.0f));
    /* frac_bits above 62 are treated as 62 */
    TEST_ASSERT_EQUAL_INT(imuq_fixed_from_f32(2.0e-12f, 62u), imuq_fixed_from_f32(2.0e-12f, 63u));
    TEST_ASSERT_EQUAL_INT(imuq_fixed_from_f32(-2.0e-12f, 62u),
                          imuq_fixed_from_f32(-2.0e-12f, UINT32_MAX));
    TEST_ASSERT_EQUAL_INT(9223372, imuq_fixed_from_f32(2.0e-12f, 1000u)); /* 2e-12 2^62 */
    TEST_ASSERT_EQUAL_INT(MAX32, imuq_fixed_from_f32(1.0f, 1000u));
}

/* ---- quat_q30_from_f32 (`conv_quat_from`) ---- */

static void test_bad_conv_quat_from_nan(void)
{
    /* the NaN component becomes 0, the others are converted (no normalisation) */
    assert_quat_eq(q30(0, ONE / 2, 0, 0), imuq_quat_q30_from_f32(q4(NAN_F, 0.5f, 0.0f, 0.0f)));
    assert_quat_eq(q30(0, 0, 0, 0), imuq_quat_q30_from_f32(q4(NAN_F, NAN_F, NAN_F, NAN_F)));
}

static void test_bad_conv_quat_from_inf(void)
{
    assert_quat_eq(q30(MAX32, MIN32, ONE, 0),
                   imuq_quat_q30_from_f32(q4(INF_F, -INF_F, 1.0f, 0.0f)));
}

static void test_bad_conv_quat_from_zero(void)
{
    assert_quat_eq(q30(0, 0, 0, 0), imuq_quat_q30_from_f32(q4(0.0f, -0.0f, 0.0f, -0.0f)));
}

static void test_bad_conv_quat_from_denormal(void)
{
    assert_quat_eq(q30(ONE, 0, 0, 0),
                   imuq_quat_q30_from_f32(q4(1.0f, DENORM, -DENORM, TINY_F)));
}

static void test_bad_conv_quat_from_huge(void)
{
    assert_quat_eq(q30(MAX32, MIN32, MAX32, MIN32),
                   imuq_quat_q30_from_f32(q4(FLT_MAX, -FLT_MAX, 2.0f, -2.0f)));
}

static void test_bad_conv_quat_from_nonunit(void)
{
    /* component-wise, no normalisation */
    assert_quat_eq(q30(ONE / 2, ONE / 2, 0, 0), imuq_quat_q30_from_f32(q4(0.5f, 0.5f, 0.0f, 0.0f)));
    assert_quat_eq(q30(ONE + ONE / 2, ONE + ONE / 2, -ONE - ONE / 2, ONE + ONE / 2),
                   imuq_quat_q30_from_f32(q4(1.5f, 1.5f, -1.5f, 1.5f)));
}

/* ---- *_to_f32 of scalars, dt, vectors and Euler angles (`conv_to`) ---- */

static void test_bad_conv_to_zero(void)
{
    const imuq_vec3_f32_t a = imuq_vec3_q30_to_f32(v30(0, 0, 0));
    const imuq_vec3_f32_t b = imuq_vec3_q16_to_f32(v16(0, 0, 0));
    const imuq_vec3_f32_t c = imuq_vec3_q25_to_f32(rate(0, 0, 0));
    const imuq_euler_f32_t e = imuq_euler_q29_to_f32(euler(0, 0, 0));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_fixed_to_f32(0, 0u));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_fixed_to_f32(0, 1000u));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_q30_to_f32(0));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_q16_to_f32(0));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_angle_q29_to_f32(0));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_rate_q25_to_f32(0));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_dt_q32_to_f32(0u));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, a.x + a.y + a.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, b.x + b.y + b.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, c.x + c.y + c.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, e.roll + e.pitch + e.yaw);
}

static void test_bad_conv_to_huge(void)
{
    /* exact up to float rounding (relative 2^-24), always finite */
    const double rel = 1.0 / 16777216.0;
    const imuq_vec3_f32_t a = imuq_vec3_q30_to_f32(v30(MIN32, MAX32, 1));
    const imuq_vec3_f32_t b = imuq_vec3_q16_to_f32(v16(MIN32, MAX32, 1));
    const imuq_vec3_f32_t c = imuq_vec3_q25_to_f32(rate(MIN32, MAX32, 1));
    const imuq_euler_f32_t e = imuq_euler_q29_to_f32(euler(MIN32, MAX32, 1));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -2.0f, imuq_q30_to_f32(MIN32));
    TEST_ASSERT_FLOAT_WITHIN(2.0 * rel, 2.0, imuq_q30_to_f32(MAX32));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -32768.0f, imuq_q16_to_f32(MIN32));
    TEST_ASSERT_FLOAT_WITHIN(32768.0 * rel, 32768.0, imuq_q16_to_f32(MAX32));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -4.0f, imuq_angle_q29_to_f32(MIN32));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -64.0f, imuq_rate_q25_to_f32(MIN32));
    TEST_ASSERT_FLOAT_WITHIN(rel, 1.0, imuq_dt_q32_to_f32(UINT32_MAX));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -2147483648.0f, imuq_fixed_to_f32(MIN32, 0u));
    /* 2^-62 is the smallest scale (frac_bits above 62 are treated as 62): a normal float */
    TEST_ASSERT_DOUBLE_WITHIN(0.0, ldexp(1.0, -62), (double)imuq_fixed_to_f32(1, 62u));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, ldexp(1.0, -62), (double)imuq_fixed_to_f32(1, 1000u));
    TEST_ASSERT_DOUBLE_WITHIN(0.0, -0.5, (double)imuq_fixed_to_f32(MIN32, 1000u) * ldexp(1.0, 30));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -2.0f, a.x);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * rel, 2.0, a.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, (float)LSB30, a.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -32768.0f, b.x);
    TEST_ASSERT_FLOAT_WITHIN(32768.0 * rel, 32768.0, b.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -64.0f, c.x);
    TEST_ASSERT_FLOAT_WITHIN(64.0 * rel, 64.0, c.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -4.0f, e.roll);
    TEST_ASSERT_FLOAT_WITHIN(4.0 * rel, 4.0, e.pitch);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, (float)LSB29, e.yaw);
}

/* ---- quat_q30_to_f32 (`conv_quat_to`) ---- */

static void test_bad_conv_quat_to_zero(void)
{
    const imuq_quat_f32_t f = imuq_quat_q30_to_f32(q30(0, 0, 0, 0));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, f.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, f.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, f.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, f.z);
}

static void test_bad_conv_quat_to_huge(void)
{
    const double rel = 1.0 / 16777216.0;
    const imuq_quat_f32_t f = imuq_quat_q30_to_f32(q30(MIN32, MAX32, 1, -1));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, -2.0f, f.w);
    TEST_ASSERT_FLOAT_WITHIN(2.0 * rel, 2.0, f.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, (float)LSB30, f.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, (float)-LSB30, f.z);
}

static void test_bad_conv_quat_to_nonunit(void)
{
    /* component-wise, no normalisation */
    const imuq_quat_f32_t f = imuq_quat_q30_to_f32(q30(ONE / 2, ONE / 2, 0, ONE + ONE / 2));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.5f, f.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.5f, f.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, f.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 1.5f, f.z);
}

/* ---- dt_q32_from_f32 (`conv_dt`) ---- */

static void test_bad_conv_dt_nan(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(NAN_F));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-NAN_F));
}

static void test_bad_conv_dt_inf(void)
{
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_q32_from_f32(INF_F));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-INF_F));
}

static void test_bad_conv_dt_zero(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(0.0f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-0.0f));
}

static void test_bad_conv_dt_denormal(void)
{
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(DENORM)); /* 4.3e-31 LSB */
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(TINY_F));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-DENORM));
}

static void test_bad_conv_dt_huge(void)
{
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_q32_from_f32(1.0f));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_q32_from_f32(FLT_MAX));
    TEST_ASSERT_EQUAL_UINT(UINT32_MAX, imuq_dt_q32_from_f32(1e30f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-FLT_MAX));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_dt_q32_from_f32(-1.0f));
    /* the largest float below 1 s: 1 - 2^-24 s, exact */
    TEST_ASSERT_EQUAL_UINT(4294967040u, imuq_dt_q32_from_f32(0.99999994f));
}

int main(void)
{
    imuq_test_begin("test_bad_fixed");
    /* fixed.h */
    RUN_TEST(test_bad_fixed_shift_zero);
    RUN_TEST(test_bad_fixed_shift_huge);
    RUN_TEST(test_bad_fixed_sat_zero);
    RUN_TEST(test_bad_fixed_sat_huge);
    RUN_TEST(test_bad_fixed_mul_zero);
    RUN_TEST(test_bad_fixed_mul_huge);
    RUN_TEST(test_bad_isqrt_zero);
    RUN_TEST(test_bad_isqrt_huge);
    RUN_TEST(test_bad_sqrt_q30_zero);
    RUN_TEST(test_bad_sqrt_q30_huge);
    RUN_TEST(test_bad_rsqrt_q30_zero);
    RUN_TEST(test_bad_rsqrt_q30_huge);
    RUN_TEST(test_bad_rsqrt_u64_zero);
    RUN_TEST(test_bad_rsqrt_u64_huge);
    RUN_TEST(test_bad_rsqrt_u64_null);
    RUN_TEST(test_bad_sincos_zero);
    RUN_TEST(test_bad_sincos_huge);
    RUN_TEST(test_bad_sincos_alias);
    RUN_TEST(test_bad_sincos_null);
    RUN_TEST(test_bad_atan2_zero);
    RUN_TEST(test_bad_atan2_huge);
    RUN_TEST(test_bad_asin_acos_zero);
    RUN_TEST(test_bad_asin_acos_huge);
    RUN_TEST(test_bad_angle_wrap_zero);
    RUN_TEST(test_bad_angle_wrap_huge);
    RUN_TEST(test_bad_dt_from_us_zero);
    RUN_TEST(test_bad_dt_from_us_huge);
    RUN_TEST(test_bad_vec3_dot_cross_zero);
    RUN_TEST(test_bad_vec3_dot_cross_huge);
    RUN_TEST(test_bad_vec3_normalize_zero);
    RUN_TEST(test_bad_vec3_normalize_huge);
    RUN_TEST(test_bad_vec3_normalize_alias);
    RUN_TEST(test_bad_vec3_normalize_null);
    RUN_TEST(test_bad_vec3_direction_zero);
    RUN_TEST(test_bad_vec3_direction_huge);
    RUN_TEST(test_bad_vec3_direction_null);
    /* quat_q30.h */
    RUN_TEST(test_bad_quat_arith_zero);
    RUN_TEST(test_bad_quat_arith_huge);
    RUN_TEST(test_bad_quat_arith_nonunit);
    RUN_TEST(test_bad_quat_normalize_zero);
    RUN_TEST(test_bad_quat_normalize_huge);
    RUN_TEST(test_bad_quat_normalize_nonunit);
    RUN_TEST(test_bad_quat_normalize_alias);
    RUN_TEST(test_bad_quat_normalize_null);
    RUN_TEST(test_bad_quat_rotate_zero);
    RUN_TEST(test_bad_quat_rotate_huge);
    RUN_TEST(test_bad_quat_rotate_nonunit);
    RUN_TEST(test_bad_quat_integrate_zero);
    RUN_TEST(test_bad_quat_integrate_huge);
    RUN_TEST(test_bad_quat_integrate_nonunit);
    RUN_TEST(test_bad_quat_integrate_alias);
    RUN_TEST(test_bad_quat_integrate_null);
    RUN_TEST(test_bad_quat_to_mat3_zero);
    RUN_TEST(test_bad_quat_to_mat3_huge);
    RUN_TEST(test_bad_quat_to_mat3_nonunit);
    RUN_TEST(test_bad_quat_to_mat3_null);
    RUN_TEST(test_bad_quat_to_euler_zero);
    RUN_TEST(test_bad_quat_to_euler_huge);
    RUN_TEST(test_bad_quat_to_euler_nonunit);
    RUN_TEST(test_bad_quat_to_euler_null);
    RUN_TEST(test_bad_quat_from_euler_zero);
    RUN_TEST(test_bad_quat_from_euler_huge);
    RUN_TEST(test_bad_quat_from_axis_angle_zero);
    RUN_TEST(test_bad_quat_from_axis_angle_huge);
    RUN_TEST(test_bad_quat_from_axis_angle_null);
    RUN_TEST(test_bad_quat_angle_between_zero);
    RUN_TEST(test_bad_quat_angle_between_huge);
    RUN_TEST(test_bad_quat_angle_between_nonunit);
    RUN_TEST(test_bad_quat_canonical_zero);
    RUN_TEST(test_bad_quat_canonical_huge);
    RUN_TEST(test_bad_quat_canonical_nonunit);
    RUN_TEST(test_bad_quat_nlerp_zero);
    RUN_TEST(test_bad_quat_nlerp_huge);
    RUN_TEST(test_bad_quat_nlerp_nonunit);
    RUN_TEST(test_bad_quat_nlerp_alias);
    RUN_TEST(test_bad_quat_nlerp_null);
    RUN_TEST(test_bad_quat_slerp_zero);
    RUN_TEST(test_bad_quat_slerp_huge);
    RUN_TEST(test_bad_quat_slerp_nonunit);
    RUN_TEST(test_bad_quat_slerp_alias);
    RUN_TEST(test_bad_quat_slerp_null);
    RUN_TEST(test_bad_quat_from_two_vectors_zero);
    RUN_TEST(test_bad_quat_from_two_vectors_huge);
    RUN_TEST(test_bad_quat_from_two_vectors_null);
    /* fixed_conv.h */
    RUN_TEST(test_bad_conv_from_nan);
    RUN_TEST(test_bad_conv_from_inf);
    RUN_TEST(test_bad_conv_from_zero);
    RUN_TEST(test_bad_conv_from_denormal);
    RUN_TEST(test_bad_conv_from_huge);
    RUN_TEST(test_bad_conv_quat_from_nan);
    RUN_TEST(test_bad_conv_quat_from_inf);
    RUN_TEST(test_bad_conv_quat_from_zero);
    RUN_TEST(test_bad_conv_quat_from_denormal);
    RUN_TEST(test_bad_conv_quat_from_huge);
    RUN_TEST(test_bad_conv_quat_from_nonunit);
    RUN_TEST(test_bad_conv_to_zero);
    RUN_TEST(test_bad_conv_to_huge);
    RUN_TEST(test_bad_conv_quat_to_zero);
    RUN_TEST(test_bad_conv_quat_to_huge);
    RUN_TEST(test_bad_conv_quat_to_nonunit);
    RUN_TEST(test_bad_conv_dt_nan);
    RUN_TEST(test_bad_conv_dt_inf);
    RUN_TEST(test_bad_conv_dt_zero);
    RUN_TEST(test_bad_conv_dt_denormal);
    RUN_TEST(test_bad_conv_dt_huge);
    return imuq_test_end();
}
