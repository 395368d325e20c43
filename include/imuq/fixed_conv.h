/// @file fixed_conv.h
/// @brief float32 <-> fixed-point conversions, for host code, tests and tools.
///
/// These use float arithmetic, so they live in src/math/fixed_conv.c, outside the integer-only
/// path: a Cortex-M0 build of the fixed-point filter need not link them. Formats: fixed.h.
///
/// Float -> fixed conversions round to nearest (ties away from zero), saturate values outside
/// the format's range, +Inf and -Inf to INT32_MAX / INT32_MIN (UINT32_MAX / 0 for the
/// unsigned dt), map NaN to 0 (the documented answer for bad input) and denormals to 0.
/// Fixed -> float conversions are exact up to float rounding (24-bit mantissa) and always
/// finite. Arguments and results are passed by value; no pointers, no aliasing concerns.
#ifndef IMUQ_FIXED_CONV_H
#define IMUQ_FIXED_CONV_H

#include <stdint.h>

#include "imuq/convert_f32.h"
#include "imuq/fixed.h"
#include "imuq/quat_f32.h"
#include "imuq/quat_q30.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// x * 2^frac_bits rounded, saturated to int32; NaN -> 0. frac_bits in [0, 62] (larger values
/// are treated as 62).
int32_t imuq_fixed_from_f32(float x, unsigned frac_bits);
/// x / 2^frac_bits as float. frac_bits in [0, 62] (larger values are treated as 62).
float imuq_fixed_to_f32(int32_t x, unsigned frac_bits);

/// Q1.30 from float (saturates outside [-2, 2), NaN -> 0).
imuq_q30_t imuq_q30_from_f32(float x);
/// Q1.30 to float.
float imuq_q30_to_f32(imuq_q30_t x);
/// Q15.16 from float (saturates outside [-32768, 32768), NaN -> 0).
imuq_q16_t imuq_q16_from_f32(float x);
/// Q15.16 to float.
float imuq_q16_to_f32(imuq_q16_t x);
/// Q2.29 angle from radians (saturates outside [-4, 4), NaN -> 0; wrap first if needed).
imuq_angle_q29_t imuq_angle_q29_from_f32(float rad);
/// Q2.29 angle to radians.
float imuq_angle_q29_to_f32(imuq_angle_q29_t a);
/// Q6.25 rate from rad/s (saturates outside [-64, 64), NaN -> 0).
imuq_rate_q25_t imuq_rate_q25_from_f32(float rad_s);
/// Q6.25 rate to rad/s.
float imuq_rate_q25_to_f32(imuq_rate_q25_t r);
/// UQ0.32 time step from seconds: dt <= 0 or NaN -> 0, dt >= 1 s -> UINT32_MAX.
imuq_dt_q32_t imuq_dt_q32_from_f32(float dt_s);
/// UQ0.32 time step to seconds.
float imuq_dt_q32_to_f32(imuq_dt_q32_t dt);

/// Component-wise Q1.30 quaternion from float (no normalisation).
imuq_quat_q30_t imuq_quat_q30_from_f32(imuq_quat_f32_t q);
/// Component-wise float quaternion from Q1.30.
imuq_quat_f32_t imuq_quat_q30_to_f32(imuq_quat_q30_t q);
/// Q1.30 vector from float.
imuq_vec3_q30_t imuq_vec3_q30_from_f32(imuq_vec3_f32_t v);
/// Q1.30 vector to float.
imuq_vec3_f32_t imuq_vec3_q30_to_f32(imuq_vec3_q30_t v);
/// Q15.16 vector from float.
imuq_vec3_q16_t imuq_vec3_q16_from_f32(imuq_vec3_f32_t v);
/// Q15.16 vector to float.
imuq_vec3_f32_t imuq_vec3_q16_to_f32(imuq_vec3_q16_t v);
/// Q6.25 rate vector from rad/s.
imuq_vec3_q25_t imuq_vec3_q25_from_f32(imuq_vec3_f32_t v);
/// Q6.25 rate vector to rad/s.
imuq_vec3_f32_t imuq_vec3_q25_to_f32(imuq_vec3_q25_t v);
/// Euler angles (Q2.29) to float radians.
imuq_euler_f32_t imuq_euler_q29_to_f32(imuq_euler_q29_t e);
/// Euler angles from float radians (each saturates outside [-4, 4)).
imuq_euler_q29_t imuq_euler_q29_from_f32(imuq_euler_f32_t e);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_FIXED_CONV_H */
