/// @file fixed.h
/// @brief Integer-only fixed-point primitives: formats, saturating add/sub, rounding
///        multiplies, integer and inverse square roots, sin/cos, atan2, asin, fixed 3-vectors.
///
/// Everything here compiles to integer instructions only (no float, no double, no libm):
/// `make cross` checks the Cortex-M0 objects. Only `<stdint.h>` is used.
///
/// ## Formats (all two's complement; "Qm.n" = m integer bits + n fraction bits + sign)
/// | type                 | meaning                       | format  | range          | LSB          |
/// |----------------------|-------------------------------|---------|----------------|--------------|
/// | imuq_q30_t           | quaternion / unit-vector part | Q1.30   | [-2, 2)        | 9.31e-10     |
/// | imuq_q16_t           | general (sensor) value        | Q15.16  | [-32768, 32768)| 1.53e-5      |
/// | imuq_angle_q29_t     | angle, radians                | Q2.29   | [-4, 4) rad    | 1.86e-9 rad  |
/// | imuq_rate_q25_t      | angular rate, rad/s           | Q6.25   | [-64, 64) rad/s| 2.98e-8 rad/s|
/// | imuq_dt_q32_t        | time step, seconds (unsigned) | UQ0.32  | [0, 1) s       | 2.33e-10 s   |
///
/// Q6.25 covers a +/-2000 deg/s gyroscope (34.9 rad/s) with 83 % headroom (+/-3667 deg/s).
/// Angles in Q2.29 hold every value of (-pi, pi]; atan2/asin/Euler return this format.
///
/// ## Rounding and saturation
/// Products are formed exactly in int64_t and rounded to nearest (ties towards +infinity,
/// i.e. floor(x + 1/2)). A result that does not fit its format saturates to INT32_MIN or
/// INT32_MAX; each function states its "scaling and overflow behaviour" (CMSIS-DSP style).
/// No function has undefined behaviour for any input value (INT32_MIN included).
///
/// Right shifts of negative values are implementation-defined in C99 (6.5.7p5), so imuq never
/// applies `>>` to a negative signed value: imuq_asr_i32/imuq_asr_i64 compute floor(x / 2^n)
/// through the complement (~x >= 0), which is defined everywhere and compiles to one
/// arithmetic shift on gcc and clang.
///
/// ## Cost notes (Cortex-M0: 32x32->32 MULS only, no divide)
/// A 32x32->64 product is a call to __aeabi_lmul on ARMv6-M; the functions below document how
/// many they use. No function in this header divides.
///
/// ## Bad input
/// There is no NaN or Inf in integers: every int32 / uint32 / uint64 value is accepted and
/// gives the documented (saturated or clamped) answer, without undefined behaviour. Shift
/// counts beyond the width give the exact result (0 or -1). The two functions that return a
/// status (imuq_vec3_normalize_q30, imuq_vec3_direction_q16) return IMUQ_ERR_NULL for a NULL
/// output and write nothing; imuq_sincos_q30 and imuq_rsqrt_u64 accept NULL outputs.
///
/// Arguments are passed by value, so an output pointer may point at an input's storage;
/// output pointers of one call must not alias each other.
#ifndef IMUQ_FIXED_H
#define IMUQ_FIXED_H

#include <stdint.h>

#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Q1.30: quaternion and unit-vector components, [-2, 2), 1.0 == IMUQ_Q30_ONE.
typedef int32_t imuq_q30_t;
/// Q15.16: general values such as sensor readings in physical units.
typedef int32_t imuq_q16_t;
/// Q2.29 angle in radians, [-4, 4).
typedef int32_t imuq_angle_q29_t;
/// Q6.25 angular rate in rad/s, [-64, 64).
typedef int32_t imuq_rate_q25_t;
/// Q6.25 angular acceleration in rad/s^2 (a bias drift gain such as the Madgwick zeta): same
/// format and range as imuq_rate_q25_t, 1.0 rad/s^2 == IMUQ_RATE_Q25_ONE.
typedef int32_t imuq_ang_accel_q25_t;
/// UQ0.32 time step in seconds, [0, 1): seconds * 2^32.
typedef uint32_t imuq_dt_q32_t;

/// 1.0 in Q1.30.
#define IMUQ_Q30_ONE ((int32_t)0x40000000)
/// 1.0 in Q15.16.
#define IMUQ_Q16_ONE ((int32_t)0x00010000)
/// 1.0 rad/s in Q6.25.
#define IMUQ_RATE_Q25_ONE ((int32_t)0x02000000)
/// 1.0 rad in Q2.29.
#define IMUQ_ANGLE_Q29_ONE ((int32_t)0x20000000)
/// pi in Q2.29 (round(pi * 2^29)).
#define IMUQ_ANGLE_Q29_PI ((int32_t)1686629713)
/// pi / 2 in Q2.29.
#define IMUQ_ANGLE_Q29_HALF_PI ((int32_t)843314857)
/// Number of fraction bits of each format.
#define IMUQ_Q30_FRAC 30
#define IMUQ_Q16_FRAC 16
#define IMUQ_ANGLE_Q29_FRAC 29
#define IMUQ_RATE_Q25_FRAC 25
#define IMUQ_DT_Q32_FRAC 32

/// A 3-vector of Q1.30 values (unit vectors, directions).
typedef struct imuq_vec3_q30 {
    imuq_q30_t x;
    imuq_q30_t y;
    imuq_q30_t z;
} imuq_vec3_q30_t;

/// A 3-vector of Q15.16 values (accelerometer, magnetometer in physical units).
typedef struct imuq_vec3_q16 {
    imuq_q16_t x;
    imuq_q16_t y;
    imuq_q16_t z;
} imuq_vec3_q16_t;

/// A 3-vector of Q6.25 angular rates in rad/s (gyroscope).
typedef struct imuq_vec3_q25 {
    imuq_rate_q25_t x;
    imuq_rate_q25_t y;
    imuq_rate_q25_t z;
} imuq_vec3_q25_t;

// ---- shifts, saturation, add/sub --------------------------------------------------------

/// floor(x / 2^n) for any x and any n (defined-behaviour arithmetic shift right); n >= 31
/// gives 0 or -1, the exact answer.
int32_t imuq_asr_i32(int32_t x, unsigned n);
/// floor(x / 2^n) for any x and any n; n >= 63 gives 0 or -1.
int64_t imuq_asr_i64(int64_t x, unsigned n);
/// round(x / 2^n) to nearest, ties towards +inf, for any x and n (n == 0 returns x, n >= 64
/// returns 0). Cannot overflow (computed as floor(x / 2^n) + bit n-1 of x).
int64_t imuq_rshr_i64(int64_t x, unsigned n);
/// x clamped to [INT32_MIN, INT32_MAX].
int32_t imuq_sat_i32(int64_t x);
/// Saturating a + b. Scaling and overflow behaviour: any Q format (both operands in the same
/// one); results outside [INT32_MIN, INT32_MAX] saturate.
int32_t imuq_add_sat_i32(int32_t a, int32_t b);
/// Saturating a - b (same scaling and saturation as imuq_add_sat_i32).
int32_t imuq_sub_sat_i32(int32_t a, int32_t b);
/// Saturating -a: -INT32_MIN saturates to INT32_MAX.
int32_t imuq_neg_sat_i32(int32_t a);
/// Saturating |a|: |INT32_MIN| saturates to INT32_MAX.
int32_t imuq_abs_sat_i32(int32_t a);

// ---- multiplication -----------------------------------------------------------------------

/// round(a * b / 2^30). Scaling and overflow behaviour: a, b and result in Q1.30 (or any pair
/// Qa.n x Q1.30 -> Qa.n); the exact product is rounded to nearest; results outside the int32
/// range (only possible when both |a|, |b| >= 1.0) saturate. One 32x32->64 product.
int32_t imuq_mul_q30(int32_t a, int32_t b);
/// round(a * b / 2^16), Q15.16 x Q15.16 -> Q15.16, rounded, saturating as imuq_mul_q30.
int32_t imuq_mul_q16(int32_t a, int32_t b);
/// round(a * b / 2^shift), any shift (>= 64 gives 0): the general mixed-format multiply
/// (Qa.m x Qb.n -> Q(m + n - shift)). Rounded to nearest; saturates to the int32 range.
int32_t imuq_mul_shift_i32(int32_t a, int32_t b, unsigned shift);

// ---- square roots -------------------------------------------------------------------------

/// floor(sqrt(x)), exact for every uint32 x. Integer-only bit-by-bit method, 16 steps.
uint32_t imuq_isqrt_u32(uint32_t x);
/// floor(sqrt(x)), exact for every uint64 x (result < 2^32). 32 steps of shifts and adds.
uint32_t imuq_isqrt_u64(uint64_t x);
/// sqrt(x) in Q1.30, rounded to nearest (error <= 0.5 LSB). Scaling and overflow behaviour:
/// input Q1.30 in [0, 2); negative input returns 0 (never a NaN-like value). Output in
/// [0, sqrt(2)), cannot saturate.
imuq_q30_t imuq_sqrt_q30(imuq_q30_t x);
/// 1 / sqrt(x) in Q1.30. Scaling and overflow behaviour: input Q1.30; the documented accurate
/// range is x in [0.25, 2) (output (0.7071, 2]), error <= 1 LSB; 1/sqrt(0.25) = 2 and inputs
/// x < 0.25 (including x <= 0) saturate to INT32_MAX. Table-free, no division: see
/// imuq_rsqrt_u64.
imuq_q30_t imuq_rsqrt_q30(imuq_q30_t x);
/// General inverse square root of an unsigned 64-bit value, in floating form:
/// returns m in [2^30, 2^31] (Q1.30 mantissa in [1, 2]) and sets *exp so that
/// 1/sqrt(x) ~= m * 2^(-30 - *exp) (*exp in [1, 32]); error <= 1 LSB of m (measured 0.51).
/// Every uint64 x is accepted (UINT64_MAX gives m = 2^30, *exp = 32).
/// x == 0 (1/sqrt(0) is unbounded) returns 0, which no other x returns, and sets *exp = 0.
/// exp may be NULL: m is still returned, nothing is written. Used by every normalisation.
/// Method: even-shift normalisation to X in [1, 4), a linear minimax seed (2.2 %) and two
/// Newton steps (12 products of 32x32->64), or, when X is within 2^-10 of 1 or 4 (nearly
/// unit vectors), the seed (3 - X) / 2; then one Newton step in extended precision.
uint32_t imuq_rsqrt_u64(uint64_t x, int *exp);

// ---- trigonometry -------------------------------------------------------------------------

/// sin and cos of an angle in Q2.29 rad (any int32 value, [-4, 4) rad), in Q1.30.
/// Method: exact reduction by pi/2 in 64-bit, then Taylor polynomials of degree 11 / 12 in
/// [-pi/4, pi/4] (truncation < 7e-12). Error <= 2 LSB Q1.30 (1.9e-9; measured 1.06 LSB); the
/// bound asserted by the tests is 2e-8. Output in [-1, 1]: cannot saturate. 15 products.
/// Either pointer may be NULL.
void imuq_sincos_q30(imuq_angle_q29_t angle, imuq_q30_t *sin_out, imuq_q30_t *cos_out);
/// sin(angle), see imuq_sincos_q30.
imuq_q30_t imuq_sin_q30(imuq_angle_q29_t angle);
/// cos(angle), see imuq_sincos_q30.
imuq_q30_t imuq_cos_q30(imuq_angle_q29_t angle);
/// atan2(y, x) in Q2.29 rad, (-pi, pi]. y and x in any one common format (the ratio matters);
/// every int32 pair is accepted (INT32_MIN included). atan2(0, 0) (no direction) returns 0,
/// as C's atan2f(+0, +0) does; atan2(0, x < 0) returns +pi. Method: CORDIC vectoring, 31
/// iterations with rounded shifts on operands pre-normalised to [2^28, 2^29], a 31-entry atan
/// table (124 bytes); no multiply, no divide. Error <= 2e-8 rad measured (bound asserted:
/// 1.7e-5 rad).
imuq_angle_q29_t imuq_atan2_q29(int32_t y, int32_t x);
/// asin(x) in Q2.29 rad, [-pi/2, pi/2], for x in Q1.30. Inputs outside [-1, 1] clamp to
/// +/-pi/2. Computed as atan2(x, sqrt(1 - x^2)); error as imuq_atan2_q29.
imuq_angle_q29_t imuq_asin_q29(imuq_q30_t x);
/// acos(x) in Q2.29 rad, [0, pi], for x in Q1.30; clamps outside [-1, 1].
imuq_angle_q29_t imuq_acos_q29(imuq_q30_t x);
/// angle wrapped into (-pi, pi] (Q2.29); every int32 input is accepted.
imuq_angle_q29_t imuq_angle_wrap_q29(imuq_angle_q29_t angle);

// ---- time step ---------------------------------------------------------------------------

/// Converts microseconds to UQ0.32 seconds, rounded (error <= 0.5 LSB + 1e-4 LSB).
/// Scaling and overflow behaviour: us >= 1,000,000 (1 s) saturates to UINT32_MAX.
/// One 32x32->64 product (us * 4294.967296 as integer part plus a Q32 fraction), no division.
imuq_dt_q32_t imuq_dt_from_us_q32(uint32_t us);

// ---- fixed 3-vectors ---------------------------------------------------------------------

/// a . b in Q1.30 (a, b Q1.30), rounded; saturates. Works for any Qa.n . Q1.30 -> Qa.n.
int32_t imuq_vec3_dot_q30(imuq_vec3_q30_t a, imuq_vec3_q30_t b);
/// a x b in Q1.30, rounded (0.5 LSB); saturates per component.
imuq_vec3_q30_t imuq_vec3_cross_q30(imuq_vec3_q30_t a, imuq_vec3_q30_t b);
/// Unit vector (Q1.30) in the direction of v, whose components may be in any one format
/// (Q1.30, Q15.16, raw counts: only the direction matters). Error <= 2 LSB per component.
/// Every int32 component is accepted (INT32_MIN included). A zero vector writes (0, 0, 0)
/// and returns IMUQ_ERR_DEGENERATE; out == NULL returns IMUQ_ERR_NULL. out may point at v.
imuq_status_t imuq_vec3_normalize_q30(imuq_vec3_q30_t v, imuq_vec3_q30_t *out);
/// Unit vector (Q1.30) in the direction of a Q15.16 vector; as imuq_vec3_normalize_q30
/// (zero: (0, 0, 0) and IMUQ_ERR_DEGENERATE; out == NULL: IMUQ_ERR_NULL).
imuq_status_t imuq_vec3_direction_q16(imuq_vec3_q16_t v, imuq_vec3_q30_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_FIXED_H */
