/// @file quat_q30.h
/// @brief Integer-only fixed-point quaternions (Q1.30 components), mirroring quat_f32.h,
///        convert_f32.h and interp_f32.h.
///
/// Conventions (conventions.h): components (w, x, y, z); Hamilton product; q maps sensor to
/// earth, v_E = q (0, v_S) q*; matrices are 3x3 row-major with v_E = M v_S; Euler angles are
/// Tait-Bryan ZYX, R = Rz(yaw) Ry(pitch) Rx(roll).
///
/// Naming: the float function imuq_<object>_<op>_f32 has the fixed-point twin
/// imuq_<object>_<op>_q30, where the suffix names the format of the quaternion; other
/// arguments carry their own format in their type (imuq_angle_q29_t, imuq_vec3_q25_t rates,
/// imuq_dt_q32_t time step, imuq_vec3_q16_t sensor vectors; see fixed.h), and a function that
/// returns an angle ends in _q29 (imuq_quat_angle_between_q29).
///
/// Formats: every quaternion component is Q1.30 (int32, [-2, 2), LSB 2^-30 = 9.3e-10).
/// A unit quaternion therefore has headroom for the small norm growth of integration.
///
/// Arguments are passed by value, so they may alias; an output pointer may point at an input
/// value's storage. Functions returning a status write a documented fallback (the identity)
/// on error, except for a NULL output pointer: that returns IMUQ_ERR_NULL and writes nothing
/// (never a crash). No function has undefined behaviour for any int32 input (there is no
/// NaN in integers); results that do not fit saturate ("scaling and overflow behaviour" per
/// function). Nothing divides (a Cortex-M0
/// has no divide instruction): slerp normalises instead of dividing by sin(omega).
///
/// Accuracy (measured by test/test_quat_q30.c and `make fixed-report`; see
/// docs/fixed-point.md): mul, rotate and normalize <= 4 LSB per component, | |q| - 1 | <= 4
/// LSB after normalize, Euler / angle_between <= 1.7e-5 rad (measured <= 1.2e-6 within 0.02 rad
/// of gimbal lock, RMS 2e-8).
#ifndef IMUQ_QUAT_Q30_H
#define IMUQ_QUAT_Q30_H

#include <stdint.h>

#include "imuq/conventions.h"
#include "imuq/fixed.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// A Q1.30 quaternion w + x i + y j + z k (1.0 == IMUQ_Q30_ONE).
typedef struct imuq_quat_q30 {
    imuq_q30_t w;
    imuq_q30_t x;
    imuq_q30_t y;
    imuq_q30_t z;
} imuq_quat_q30_t;

/// A 3x3 rotation matrix in Q1.30, row-major: m[3 * row + col].
typedef struct imuq_mat3_q30 {
    imuq_q30_t m[9];
} imuq_mat3_q30_t;

/// Tait-Bryan ZYX angles in Q2.29 radians.
typedef struct imuq_euler_q29 {
    imuq_angle_q29_t roll;  ///< rad Q2.29, (-pi, pi]
    imuq_angle_q29_t pitch; ///< rad Q2.29, [-pi/2, pi/2]
    imuq_angle_q29_t yaw;   ///< rad Q2.29, (-pi, pi]
} imuq_euler_q29_t;

/// (1, 0, 0, 0).
imuq_quat_q30_t imuq_quat_identity_q30(void);
/// Component-wise a + b; saturates per component.
imuq_quat_q30_t imuq_quat_add_q30(imuq_quat_q30_t a, imuq_quat_q30_t b);
/// Component-wise a - b; saturates per component.
imuq_quat_q30_t imuq_quat_sub_q30(imuq_quat_q30_t a, imuq_quat_q30_t b);
/// s * q with s in Q1.30; rounded, saturates per component.
imuq_quat_q30_t imuq_quat_scale_q30(imuq_quat_q30_t q, imuq_q30_t s);
/// Hamilton product a (x) b (b applied first, then a). Scaling and overflow behaviour: each
/// component is the exact sum of four 64-bit products, rounded once to Q1.30 (error <= 0.5
/// LSB + 2^-28 LSB); a component outside [-2, 2) (only for non-unit inputs) saturates.
/// 16 products of 32x32->64 (~880 Cortex-M0 instructions).
imuq_quat_q30_t imuq_quat_mul_q30(imuq_quat_q30_t a, imuq_quat_q30_t b);
/// Conjugate (w, -x, -y, -z); -INT32_MIN saturates to INT32_MAX.
imuq_quat_q30_t imuq_quat_conj_q30(imuq_quat_q30_t q);
/// a . b in Q1.30, rounded; saturates to the int32 range (|a . b| < 2 for unit inputs).
imuq_q30_t imuq_quat_dot_q30(imuq_quat_q30_t a, imuq_quat_q30_t b);
/// |q|^2 in Q1.30, rounded. Scaling and overflow behaviour: values >= 2.0 (possible only for
/// non-unit q) saturate to INT32_MAX. 4 products.
imuq_q30_t imuq_quat_norm_sq_q30(imuq_quat_q30_t q);
/// q / |q| for any non-zero q (any scale: every int32 component is accepted). Error <= 4 LSB
/// per component and | |out| - 1 | <= 4 LSB (measured <= 2). The zero quaternion writes the
/// identity and returns IMUQ_ERR_DEGENERATE. A nearly unit q (| |q|^2 - 1 | <= 2^-8, the
/// filter case) takes 4 + 2 + 4 products (1/|q| as a cubic in 1 - |q|^2; ~610 Cortex-M0
/// instructions), any other q 4 + 5..12 + 4 (imuq_rsqrt_u64; ~1,040); no division.
/// out == NULL returns IMUQ_ERR_NULL; out may point at q.
imuq_status_t imuq_quat_normalize_q30(imuq_quat_q30_t q, imuq_quat_q30_t *out);
/// Rotates v by q / |q|: q (0, v) q* (sensor -> earth), as R v with the homogeneous matrix in
/// Q31 and a first-order 1/|q|^2 correction (a q with | |q|^2 - 1 | > 2^-14 is normalised
/// first; a zero q returns v). Error <= 4 LSB per component (measured < 2). Scaling and
/// overflow behaviour: the product is format-agnostic, so v may be any Qm.n int32 vector
/// (see imuq_quat_rotate_q16); components that leave the int32 range saturate. 29 products.
imuq_vec3_q30_t imuq_quat_rotate_q30(imuq_quat_q30_t q, imuq_vec3_q30_t v);
/// Rotates v by the inverse of unit q: q* (0, v) q (earth -> sensor); as imuq_quat_rotate_q30.
imuq_vec3_q30_t imuq_quat_rotate_inv_q30(imuq_quat_q30_t q, imuq_vec3_q30_t v);
/// Rotates a Q15.16 vector by unit q (sensor -> earth); result Q15.16, saturating.
imuq_vec3_q16_t imuq_quat_rotate_q16(imuq_quat_q30_t q, imuq_vec3_q16_t v);
/// Rotates a Q15.16 vector by the inverse of unit q (earth -> sensor).
imuq_vec3_q16_t imuq_quat_rotate_inv_q16(imuq_quat_q30_t q, imuq_vec3_q16_t v);
/// Integrates a body angular rate over one step: out = q (x) exp((0, omega dt / 2)),
/// renormalised; exact for a rate constant over dt.
/// Scaling: omega in Q6.25 rad/s (any int32 value, up to 64 rad/s per axis), dt in UQ0.32 s
/// (imuq_dt_from_us_q32 converts microseconds). The half-angle vector h = omega dt / 2 is
/// formed exactly in 64-bit. For |h| <= 0.5 rad per axis (e.g. 2000 deg/s at >= 70 Hz)
/// exp(h) is a degree-12 series in |h|^2 (truncation < 2e-12): error <= 4 LSB per component
/// relative to the exact step. Larger steps halve h k times (k <= 7) and square back,
/// with error <= 2^k * 2 LSB (<= 2.4e-7). dt == 0 or omega == 0 returns q normalised; a
/// non-unit q is normalised. Zero q writes the identity and returns IMUQ_ERR_DEGENERATE;
/// out == NULL returns IMUQ_ERR_NULL; out may point at q.
imuq_status_t imuq_quat_integrate_q30(imuq_quat_q30_t q, imuq_vec3_q25_t omega_rad_s,
                                      imuq_dt_q32_t dt_s, imuq_quat_q30_t *out);
/// Rotation matrix (Q1.30 elements in [-1, 1]) of q, which is normalised first.
/// Zero q writes the identity matrix and returns IMUQ_ERR_DEGENERATE; out == NULL returns
/// IMUQ_ERR_NULL.
imuq_status_t imuq_quat_to_mat3_q30(imuq_quat_q30_t q, imuq_mat3_q30_t *out);
/// ZYX Euler angles of q (normalised first), each Q2.29 rad, error <= 1.7e-5 rad (measured
/// <= 1.2e-6 within 0.02 rad of gimbal lock, RMS 2e-8). pitch = atan2(-m20, sqrt(m00^2 +
/// m10^2)) stays accurate near +/-90 degrees. When cos(pitch) < 2^-12 returns
/// IMUQ_INFO_GIMBAL_LOCK with roll = 0 and the whole rotation about the vertical in yaw.
/// Zero q writes zeros and returns IMUQ_ERR_DEGENERATE; out == NULL returns IMUQ_ERR_NULL.
imuq_status_t imuq_quat_to_euler_q30(imuq_quat_q30_t q, imuq_euler_q29_t *out);
/// Unit quaternion of ZYX Euler angles (Q2.29 rad, any value).
imuq_quat_q30_t imuq_quat_from_euler_q30(imuq_euler_q29_t e);
/// Unit quaternion (w >= 0 for |angle| <= pi) of a rotation by angle (Q2.29 rad, any value in
/// [-4, 4)) about axis, whose components may be in any one int32 format (normalised
/// internally). A zero axis writes the identity and returns IMUQ_ERR_DEGENERATE; out == NULL
/// returns IMUQ_ERR_NULL.
imuq_status_t imuq_quat_from_axis_angle_q30(imuq_vec3_q30_t axis, imuq_angle_q29_t angle,
                                            imuq_quat_q30_t *out);
/// Angle of the rotation from a to b, Q2.29 rad in [0, pi] (q and -q are the same
/// orientation), computed as 2 atan2(|vec(a* b)|, |scalar(a* b)|), accurate for tiny angles.
/// Inputs need not be unit; a zero input returns 0.
imuq_angle_q29_t imuq_quat_angle_between_q29(imuq_quat_q30_t a, imuq_quat_q30_t b);
/// The same rotation with w >= 0 (and when w == 0 the first non-zero of x, y, z positive).
/// -INT32_MIN components saturate to INT32_MAX.
imuq_quat_q30_t imuq_quat_canonical_q30(imuq_quat_q30_t q);
/// Normalised linear interpolation from a (t = 0) to b (t = 1) on the shortest path;
/// t in Q1.30, any value (outside [0, 1] extrapolates). A zero result (or zero input) writes
/// the identity and returns IMUQ_ERR_DEGENERATE; out == NULL returns IMUQ_ERR_NULL. out may
/// point at a or b.
imuq_status_t imuq_quat_nlerp_q30(imuq_quat_q30_t a, imuq_quat_q30_t b, imuq_q30_t t,
                                  imuq_quat_q30_t *out);
/// Spherical linear interpolation (constant angular speed) from a to b on the shortest path,
/// t in Q1.30 in [0, 1] (values outside are clamped). Inputs are normalised. Falls back to
/// nlerp when the 4-D angle between a and b is below 2^-7 rad (deviation < 2e-8 rad). The
/// division by sin(omega) is replaced by a normalisation. Error <= 2e-7 rad.
/// Zero input writes the identity and returns IMUQ_ERR_DEGENERATE; out == NULL returns
/// IMUQ_ERR_NULL. out may point at a or b.
imuq_status_t imuq_quat_slerp_q30(imuq_quat_q30_t a, imuq_quat_q30_t b, imuq_q30_t t,
                                  imuq_quat_q30_t *out);
/// Shortest-arc unit quaternion rotating the direction of `from` onto the direction of `to`;
/// both vectors may be in any one int32 format (normalised internally). Antiparallel vectors
/// give a 180 degree rotation about an axis perpendicular to `from`. A zero vector writes the
/// identity and returns IMUQ_ERR_DEGENERATE; out == NULL returns IMUQ_ERR_NULL.
imuq_status_t imuq_quat_from_two_vectors_q30(imuq_vec3_q30_t from, imuq_vec3_q30_t to,
                                             imuq_quat_q30_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_QUAT_Q30_H */
