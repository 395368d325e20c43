/// @file interp_f32.h
/// @brief float32 quaternion interpolation: slerp and nlerp on the shortest path.
///
/// Conventions (conventions.h): components (w, x, y, z), Hamilton, q maps sensor to earth.
/// Inputs are passed by value (they may alias the output). Inputs need not be unit: both are
/// normalised first, and b is negated when a . b < 0 so the path is the shorter one (q and -q
/// are the same orientation). Every function writes the identity on error, never NaN.
#ifndef IMUQ_INTERP_F32_H
#define IMUQ_INTERP_F32_H

#include "imuq/quat_f32.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Spherical linear interpolation from a (t = 0) to b (t = 1) on the shortest path, at
/// constant angular speed: angle(a, out) = t angle(a, b). The 4-D angle W between a and b is
/// taken as 2 atan2(|b - a|, |b + a|) (accurate at every angle); below W = 1e-4 rad the
/// weights fall back to (1 - t, t) (nlerp, whose error there is O(W^3), far below float
/// rounding). t outside [0, 1] extrapolates along the same great circle. |out| = 1 to 2e-7.
/// Subnormal and huge (up to FLT_MAX) inputs are accepted (normalised first). out may be &a
/// or &b.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE (out = identity) for a zero input;
///         IMUQ_ERR_NOT_FINITE (out = identity) for NaN/Inf in a, b or t, and when a huge |t|
///         makes t W overflow (|t| near FLT_MAX with W > 1 rad); IMUQ_ERR_NULL if out is NULL.
///         The inputs are checked in the order t, a, b; the first bad one sets the status.
imuq_status_t imuq_quat_slerp_f32(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                  imuq_quat_f32_t *out);
/// Normalised linear interpolation on the shortest path: normalise((1 - t) a + t b). Cheaper
/// than slerp, exact at the ends and at the midpoint, but not of constant angular speed (it
/// moves faster near the middle; the difference grows with the angle between a and b).
/// @return as imuq_quat_slerp_f32; additionally IMUQ_ERR_NOT_FINITE (out = identity) when a
///         huge |t| overflows the weighted sum.
imuq_status_t imuq_quat_nlerp_f32(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                  imuq_quat_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_INTERP_F32_H */
