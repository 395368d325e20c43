/* Helpers shared by the bad-input matrix suites (test/test_bad_*.c): constructors, the junk
 * filler, finite / NaN predicates, the bad-input constants and the assertions that mean the
 * same in every suite. Everything is `static inline`, so a suite that does not use a helper
 * gets no -Wunused-function warning (gcc and clang). Helpers whose meaning differs between
 * suites (tolerances, argument order, fixed-point vs float identity) stay in their suite. */
#ifndef IMUQ_TEST_BAD_INPUT_UTIL_H
#define IMUQ_TEST_BAD_INPUT_UTIL_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "imuq/imuq.h"
#include "imuq_test.h"

/* vec3(), quat4(), qnorm_d(), vnorm_d(), ...: the float core suites' helpers */
#include "core_test_util.h"

/* ---- constants ------------------------------------------------------------------------------ */
#define PI_D 3.14159265358979323846
#define DENORM 1.0e-40f /* subnormal (FLT_MIN is 1.18e-38) */
#define HUGE_F 1.0e30f
#define JUNK 7.0f       /* a value that no function writes: shows an output was overwritten */

/* ---- constructors --------------------------------------------------------------------------- */
/* the short names the suites use for the float core helpers' vec3() / quat4() */
static inline imuq_vec3_f32_t v3(float x, float y, float z) { return vec3(x, y, z); }
static inline imuq_quat_f32_t q4(float w, float x, float y, float z) { return quat4(w, x, y, z); }

static inline imuq_vec3_q16_t v16(int32_t x, int32_t y, int32_t z)
{
    imuq_vec3_q16_t v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static inline imuq_quat_f32_t junk_q(void) { return q4(JUNK, JUNK, JUNK, JUNK); }
static inline imuq_vec3_f32_t junk_v(void) { return v3(JUNK, JUNK, JUNK); }

/* ---- predicates ----------------------------------------------------------------------------- */
static inline bool v_fin(imuq_vec3_f32_t v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }
static inline bool q_fin(imuq_quat_f32_t q)
{
    return isfinite(q.w) && isfinite(q.x) && isfinite(q.y) && isfinite(q.z);
}
static inline bool v_nan(imuq_vec3_f32_t v) { return isnan(v.x) || isnan(v.y) || isnan(v.z); }
static inline bool q_nan(imuq_quat_f32_t q) { return isnan(q.w) || isnan(q.x) || isnan(q.y) || isnan(q.z); }

/* ---- assertions ----------------------------------------------------------------------------- */

/* exactly (1, 0, 0, 0) */
static inline void assert_identity_f32(imuq_quat_f32_t q)
{
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, q.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, q.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, q.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, q.z);
}

/* A filter estimate: finite and unit (| |q| - 1 | <= 1e-5, the fuzz targets' bound). */
static inline void assert_unit_f(imuq_quat_f32_t q)
{
    TEST_ASSERT_TRUE(q_fin(q));
    TEST_ASSERT_DOUBLE_WITHIN(1e-5, 1.0, qnorm_d(q));
}

/* A fixed-point filter estimate: | |q| - 1 | <= 8 LSB of Q1.30. */
static inline void assert_unit_q(imuq_quat_q30_t q)
{
    const double s = 1.0 / 1073741824.0;
    const double n = sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                          (double)q.y * (double)q.y + (double)q.z * (double)q.z) * s;
    TEST_ASSERT_DOUBLE_WITHIN(8.0 * s, 1.0, n);
}

/* ---- filter inputs (Madgwick and robust suites): a still sensor, 100 Hz ----------------------- */
#define DT 0.01f
#define DT_Q32 ((imuq_dt_q32_t)42949673u) /* 0.01 s */

static const imuq_vec3_f32_t k_gyr = {0.01f, -0.02f, 0.03f};
static const imuq_vec3_f32_t k_acc = {0.3f, -0.2f, 9.7f};
static const imuq_vec3_f32_t k_mag = {20.0f, 5.0f, -40.0f};
static const imuq_vec3_f32_t k_zero = {0.0f, 0.0f, 0.0f};

static const imuq_vec3_q25_t k_gyr_q = {335544, -671089, 1006633};   /* 0.01, -0.02, 0.03 rad/s */
static const imuq_vec3_q16_t k_acc_q = {19661, -13107, 635699};      /* 0.3, -0.2, 9.7 m/s^2 */
static const imuq_vec3_q16_t k_mag_q = {1310720, 327680, -2621440};  /* 20, 5, -40 uT */
static const imuq_vec3_q16_t k_zero_q = {0, 0, 0};

#endif /* IMUQ_TEST_BAD_INPUT_UTIL_H */
