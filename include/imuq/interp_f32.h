/// @file interp_f32.h
/// @brief float32 quaternion interpolation: slerp and nlerp on the shortest path.
#ifndef IMUQ_INTERP_F32_H
#define IMUQ_INTERP_F32_H

#include "imuq/quat_f32.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Spherical linear interpolation from a (t = 0) to b (t = 1) on the shortest path, constant
/// angular speed; falls back to nlerp when a and b are nearly parallel. Inputs are normalised.
/// t outside [0, 1] extrapolates. Non-finite or zero input writes identity and returns the error.
imuq_status_t imuq_quat_slerp_f32(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                  imuq_quat_f32_t *out);
/// Normalised linear interpolation on the shortest path (cheaper, non-constant speed).
imuq_status_t imuq_quat_nlerp_f32(imuq_quat_f32_t a, imuq_quat_f32_t b, float t,
                                  imuq_quat_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_INTERP_F32_H */
