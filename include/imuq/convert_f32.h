/// @file convert_f32.h
/// @brief float32 conversions between quaternions, rotation matrices, axis-angle, Euler ZYX
///        angles, tilt from gravity, and between the earth frames.
///
/// Conventions (conventions.h, docs/conventions.md): components (w, x, y, z); Hamilton; q maps
/// sensor to earth; matrices are 3x3 row-major with v_E = M v_S; Euler angles are Tait-Bryan
/// ZYX in radians, R = Rz(yaw) Ry(pitch) Rx(roll). Quaternions, vectors and angles are passed
/// by value (arguments by value cannot alias anything); inputs passed by pointer are const and
/// may alias an output. Every function with a status writes a documented fallback on error, never
/// NaN.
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

/// Rotation matrix of q. q need not be unit: it is normalised first (zero or non-finite q
/// gives the identity matrix). Orthonormal to float rounding (|M M^T - I| < 8 eps).
imuq_mat3_f32_t imuq_quat_to_mat3_f32(imuq_quat_f32_t q);
/// Product m v (3x3 row-major matrix times column vector). NULL m returns (0, 0, 0). No
/// status: IEEE semantics (NaN/Inf in m or v gives NaN/Inf out, a product beyond FLT_MAX
/// overflows to Inf; finite input of moderate size never gives NaN). v may be the variable
/// the result is assigned to (v = imuq_mat3_mul_vec3_f32(&m, v)).
imuq_vec3_f32_t imuq_mat3_mul_vec3_f32(const imuq_mat3_f32_t *m, imuq_vec3_f32_t v);
/// Unit quaternion (w >= 0) of rotation matrix m, accurate for every trace (Shepperd's method:
/// the largest of 4w^2, 4x^2, 4y^2, 4z^2 is taken from the diagonal, so half turns are
/// exact). m is first divided by its RMS row norm sqrt(sum m_ij^2 / 3) (computed without
/// overflow or underflow), so s R gives the rotation of R for every s > 0, subnormal to
/// FLT_MAX (measured <= 4e-7 rad over 10,000 random R and s). A finite m that is not a scaled
/// rotation gives the normalised Shepperd estimate of that divided m (not the nearest
/// rotation) with IMUQ_OK; the zero matrix gives the identity.
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE (out = identity) for NaN/Inf entries; IMUQ_ERR_NULL if
///         m (out = identity) or out is NULL.
imuq_status_t imuq_quat_from_mat3_f32(const imuq_mat3_f32_t *m, imuq_quat_f32_t *out);
/// Unit quaternion of a rotation by angle_rad about axis (need not be unit; any finite angle,
/// angles beyond pi give the equivalent rotation, possibly with w < 0).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE (out = identity) for a zero axis; IMUQ_ERR_NOT_FINITE
///         (out = identity) for NaN/Inf in axis or angle; IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_quat_from_axis_angle_f32(imuq_vec3_f32_t axis, float angle_rad,
                                           imuq_quat_f32_t *out);
/// Axis (unit) and angle (rad, [0, pi]) of q (normalised first; the canonical sign w >= 0 is
/// used, so the angle never exceeds pi). For a zero rotation the axis is (1, 0, 0) and the
/// angle 0. Stable near 0 and near pi (angle = 2 atan2(|v|, w)).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE for zero / non-finite q and
///         IMUQ_ERR_NULL if either pointer is NULL, each writing axis (1, 0, 0) and angle 0
///         through the non-NULL pointers.
imuq_status_t imuq_quat_to_axis_angle_f32(imuq_quat_f32_t q, imuq_vec3_f32_t *axis,
                                         float *angle_rad);
/// Unit quaternion of the ZYX Euler angles e: qz(yaw) (x) qy(pitch) (x) qx(roll). Any finite
/// angles are accepted; a NaN/Inf angle returns the identity.
imuq_quat_f32_t imuq_quat_from_euler_f32(imuq_euler_f32_t e);
/// ZYX Euler angles of q (normalised first). The angles are computed from sums of components
/// (no asin), so pitch is accurate up to +/-90 deg and the rotation rebuilt from the angles
/// equals q to float rounding everywhere outside the locked band.
/// Gimbal lock: within ~1.4e-5 rad of pitch = +/-90 deg (where roll and yaw are no longer
/// separable in float) returns IMUQ_INFO_GIMBAL_LOCK with pitch = +/-pi/2 exactly, roll = 0
/// and the whole rotation about the vertical in yaw (yaw = yaw - roll at +90 deg,
/// yaw + roll at -90 deg); the rebuilt rotation is then within 4e-5 rad of q (exact at
/// +/-90 deg).
/// @return IMUQ_OK; IMUQ_INFO_GIMBAL_LOCK as above; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE
///         (out = all zero) for zero / non-finite q; IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_quat_to_euler_f32(imuq_quat_f32_t q, imuq_euler_f32_t *out);
/// Tilt-only orientation from a specific-force (accelerometer) vector measured at rest, which
/// points UP in the earth frame: R(out) acc/|acc| = +z in ENU and NWU, -z in NED. "Tilt-only"
/// means zero ZYX yaw in that frame: out = qy(pitch) (x) qx(roll), the sensor x axis has no
/// earth-y component. Level at rest gives the identity in every frame; upside down gives a
/// roll of pi; acc along +x (sensor x pointing up) gives roll 0 and pitch -90 deg in ENU/NWU,
/// +90 deg in NED (where a positive pitch raises the nose towards -z, i.e. up).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE (out = identity) for acc = 0; IMUQ_ERR_NOT_FINITE
///         (out = identity) for NaN/Inf; IMUQ_ERR_RANGE (out = identity) for a frame value
///         outside imuq_earth_frame_t; IMUQ_ERR_NULL if out is NULL.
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
