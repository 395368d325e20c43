/// @file convert_f32.h
/// @brief float32 conversions between quaternions, rotation matrices, axis-angle, Euler ZYX
///        angles and tilt from gravity.
///
/// Conventions (conventions.h): components (w, x, y, z); q maps sensor to earth; matrices are
/// 3x3 row-major with v_E = M v_S; Euler angles are Tait-Bryan ZYX in radians.
#ifndef IMUQ_CONVERT_F32_H
#define IMUQ_CONVERT_F32_H

#include "imuq/conventions.h"
#include "imuq/quat_f32.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// A 3x3 rotation matrix, row-major: m[3 * row + col].
typedef struct imuq_mat3_f32 {
    float m[9];
} imuq_mat3_f32_t;

/// Tait-Bryan ZYX angles in radians: R = Rz(yaw) Ry(pitch) Rx(roll).
typedef struct imuq_euler_f32 {
    float roll;  ///< rad, (-pi, pi]
    float pitch; ///< rad, [-pi/2, pi/2]
    float yaw;   ///< rad, (-pi, pi]
} imuq_euler_f32_t;

/// Rotation matrix of q (q need not be unit: it is normalised first; zero/non-finite -> identity).
imuq_mat3_f32_t imuq_quat_to_mat3_f32(imuq_quat_f32_t q);
/// Product m v (3x3 row-major matrix times column vector). NULL m returns (0, 0, 0).
imuq_vec3_f32_t imuq_mat3_mul_vec3_f32(const imuq_mat3_f32_t *m, imuq_vec3_f32_t v);
/// Unit quaternion (w >= 0) of rotation matrix m, accurate for every trace (Shepperd's method).
/// Non-finite entries write identity and return IMUQ_ERR_NOT_FINITE.
imuq_status_t imuq_quat_from_mat3_f32(const imuq_mat3_f32_t *m, imuq_quat_f32_t *out);
/// Unit quaternion of a rotation by angle_rad about axis (need not be unit).
/// Zero-length or non-finite axis/angle write identity and return the error.
imuq_status_t imuq_quat_from_axis_angle_f32(imuq_vec3_f32_t axis, float angle_rad,
                                           imuq_quat_f32_t *out);
/// Axis (unit) and angle (rad, [0, pi]) of q. For a zero rotation the axis is (1, 0, 0) and the
/// angle 0. Stable near 0 and near pi.
imuq_status_t imuq_quat_to_axis_angle_f32(imuq_quat_f32_t q, imuq_vec3_f32_t *axis,
                                         float *angle_rad);
/// Unit quaternion of the ZYX Euler angles e.
imuq_quat_f32_t imuq_quat_from_euler_f32(imuq_euler_f32_t e);
/// ZYX Euler angles of q. Near pitch = +/-90 degrees returns IMUQ_INFO_GIMBAL_LOCK with
/// roll = 0 and the whole rotation about the vertical in yaw.
imuq_status_t imuq_quat_to_euler_f32(imuq_quat_f32_t q, imuq_euler_f32_t *out);
/// Tilt-only orientation (zero heading component) from a specific-force (accelerometer) vector
/// measured at rest, which points up in the earth frame. Zero/non-finite acc writes identity.
imuq_status_t imuq_quat_from_gravity_f32(imuq_vec3_f32_t acc, imuq_earth_frame_t frame,
                                        imuq_quat_f32_t *out);

/// Quaternion that re-expresses earth-frame vectors: v_to = q (0, v_from) q*. To change the
/// earth frame of an orientation, q_S->to = q (x) q_S->from. ENU->NED is a half turn about
/// (1, 1, 0)/sqrt(2), ENU->NWU is -90 deg about z, NED->NWU a half turn about x; the reverse
/// directions are the conjugates, from == to gives the identity.
/// @return IMUQ_OK; IMUQ_ERR_RANGE (out = identity) for a value outside imuq_earth_frame_t;
///         IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_quat_earth_frame_f32(imuq_earth_frame_t from, imuq_earth_frame_t to,
                                        imuq_quat_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CONVERT_F32_H */
