/// @file quat_f32.h
/// @brief float32 quaternion algebra.
///
/// Conventions (conventions.h): components (w, x, y, z); Hamilton product; q maps sensor to
/// earth, v_E = q (0, v_S) q*. Arguments are passed by value, so they may alias; outputs
/// written through a pointer may alias an input too. Functions that return a status write a
/// documented fallback (usually the identity) on error, so their output is never NaN.
#ifndef IMUQ_QUAT_F32_H
#define IMUQ_QUAT_F32_H

#include <stdbool.h>

#include "imuq/conventions.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// A float32 quaternion w + x i + y j + z k.
typedef struct imuq_quat_f32 {
    float w;
    float x;
    float y;
    float z;
} imuq_quat_f32_t;

/// (1, 0, 0, 0).
imuq_quat_f32_t imuq_quat_identity_f32(void);
/// Component-wise a + b.
imuq_quat_f32_t imuq_quat_add_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// s * q.
imuq_quat_f32_t imuq_quat_scale_f32(imuq_quat_f32_t q, float s);
/// Hamilton product a (x) b: as rotations, b is applied first, then a.
imuq_quat_f32_t imuq_quat_mul_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// Conjugate (w, -x, -y, -z).
imuq_quat_f32_t imuq_quat_conj_f32(imuq_quat_f32_t q);
/// 4-D dot product a . b.
float imuq_quat_dot_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// Norm |q|.
float imuq_quat_norm_f32(imuq_quat_f32_t q);
/// Squared norm |q|^2.
float imuq_quat_norm_sq_f32(imuq_quat_f32_t q);
/// True when all four components are finite.
bool imuq_quat_is_finite_f32(imuq_quat_f32_t q);
/// q / |q|. On NaN/Inf (IMUQ_ERR_NOT_FINITE) or zero norm (IMUQ_ERR_DEGENERATE) writes identity.
imuq_status_t imuq_quat_normalize_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out);
/// q* / |q|^2. On NaN/Inf or zero norm writes identity and returns the error.
imuq_status_t imuq_quat_inverse_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out);
/// Rotates v by unit q: q (0, v) q* (sensor -> earth), in an efficient form equal within rounding.
imuq_vec3_f32_t imuq_quat_rotate_f32(imuq_quat_f32_t q, imuq_vec3_f32_t v);
/// Rotates v by the inverse of unit q: q* (0, v) q (earth -> sensor).
imuq_vec3_f32_t imuq_quat_rotate_inv_f32(imuq_quat_f32_t q, imuq_vec3_f32_t v);
/// Angle in rad, [0, pi], of the rotation from a to b (q and -q are the same orientation).
/// Accurate for tiny angles. Inputs need not be unit; zero or non-finite input returns 0.
float imuq_quat_angle_between_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// The same rotation with w >= 0 (and, when w == 0, the first non-zero of x, y, z positive).
imuq_quat_f32_t imuq_quat_canonical_f32(imuq_quat_f32_t q);
/// Quaternion exponential exp(q) for any finite q. Non-finite input returns identity.
imuq_quat_f32_t imuq_quat_exp_f32(imuq_quat_f32_t q);
/// Quaternion logarithm: (ln|q|, u theta) with q = |q| (cos theta + u sin theta), theta in [0, pi].
/// Zero or non-finite q writes (0, 0, 0, 0) and returns IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE.
imuq_status_t imuq_quat_log_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out);
/// Unit quaternion of the rotation vector rv (axis * angle, rad): exp((0, rv/2)).
/// Stable for tiny angles; non-finite input returns identity.
imuq_quat_f32_t imuq_quat_from_rotvec_f32(imuq_vec3_f32_t rv);
/// Rotation vector (axis * angle, angle in [0, pi]) of unit q; the inverse of from_rotvec.
imuq_vec3_f32_t imuq_quat_to_rotvec_f32(imuq_quat_f32_t q);
/// Integrates a body angular rate: out = q (x) exp((0, omega dt / 2)), renormalised.
/// Exact for a rate that is constant over dt.
/// @return IMUQ_ERR_NOT_FINITE (out = q normalised, or identity) for NaN/Inf in any input,
///         IMUQ_ERR_RANGE for dt < 0 (out = q normalised); dt == 0 returns q normalised.
imuq_status_t imuq_quat_integrate_f32(imuq_quat_f32_t q, imuq_vec3_f32_t omega_rad_s, float dt_s,
                                      imuq_quat_f32_t *out);
/// Shortest-arc unit quaternion rotating the direction of `from` onto the direction of `to`.
/// Antiparallel vectors give a 180 degree rotation about an axis perpendicular to `from`.
/// Zero-length or non-finite input writes identity and returns the error.
imuq_status_t imuq_quat_from_two_vectors_f32(imuq_vec3_f32_t from, imuq_vec3_f32_t to,
                                             imuq_quat_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_QUAT_F32_H */
