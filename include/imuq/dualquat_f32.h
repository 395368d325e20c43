/// @file dualquat_f32.h
/// @brief float32 unit dual quaternions for rigid transforms (rotation + translation).
///
/// A dual quaternion q = q_r + eps q_d (eps^2 = 0) holds a rigid transform in 8 floats
/// (a 3x4 matrix needs 12). Built on quat_f32; see docs/dual-quaternions.md.
///
/// Conventions (conventions.h, docs/conventions.md):
/// - quaternion components (w, x, y, z), Hamilton product;
/// - a transform T maps points p -> R p + t (rotation first, then translation). Its dual
///   quaternion is q = q_t (x) q_r with q_t = 1 + eps (0, t/2), i.e. q_d = 1/2 (0, t) (x) q_r,
///   and t = 2 q_d (x) q_r* (vector part);
/// - composition: `a (x) b` applies b first, then a (like matrices: M(a b) = M(a) M(b));
/// - like quaternions, a pose maps sensor (or body) coordinates to the reference frame, and
///   q and -q are the same transform;
/// - matrices are row-major: a 3x4 [R | t] (m[4 * row + col]) or a 4x4 homogeneous matrix
///   with last row (0, 0, 0, 1) (m[4 * row + col]).
///
/// A *unit* dual quaternion satisfies both |q_r| = 1 and q_r . q_d = 0. Functions that take a
/// pose and return a status accept non-unit input and project it first (as
/// imuq_dualquat_normalize_f32 does), so they never return NaN. Aliasing: inputs are passed
/// by value or const pointer; an output may be the same object as an input, or point into
/// one (imuq_dualquat_normalize_f32(q, &q), imuq_dualquat_dlb_f32(p, w, n, &p[0])).
///
/// Degenerate input, everywhere: a (near-)zero real part (|q_r| <= 1e-30, which includes
/// every all-subnormal real part) gives IMUQ_ERR_DEGENERATE, NaN/Inf gives
/// IMUQ_ERR_NOT_FINITE, a NULL pointer IMUQ_ERR_NULL (nothing written through the NULL
/// pointer), and a finite input whose result does not fit in float (translations or moments
/// near FLT_MAX) IMUQ_ERR_RANGE; the output then holds the documented fallback (the identity
/// transform unless stated). Subnormal components next to normal ones are ordinary input.
#ifndef IMUQ_DUALQUAT_F32_H
#define IMUQ_DUALQUAT_F32_H

#include <stdbool.h>
#include <stddef.h>

#include "imuq/quat_f32.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Dual quaternion real + eps dual.
typedef struct imuq_dualquat_f32 {
    imuq_quat_f32_t real; ///< q_r: the rotation
    imuq_quat_f32_t dual; ///< q_d = 1/2 (0, t) (x) q_r for a unit dual quaternion
} imuq_dualquat_f32_t;

/// Dual number a + eps b (the norm of a dual quaternion is one).
typedef struct imuq_dualnum_f32 {
    float real;
    float dual;
} imuq_dualnum_f32_t;

/// 3x4 rigid transform [R | t], row-major: m[4 * row + col], t in column 3.
typedef struct imuq_mat34_f32 {
    float m[12];
} imuq_mat34_f32_t;

/// 4x4 homogeneous transform, row-major: m[4 * row + col], last row (0, 0, 0, 1).
typedef struct imuq_mat4_f32 {
    float m[16];
} imuq_mat4_f32_t;

/// Screw motion: rotation by angle_rad about the line through the axis (Pluecker coordinates
/// l = axis, m = moment) combined with a translation disp along it. Every rigid transform is
/// one (Chasles). Pure translation: angle 0, axis = direction of travel, moment 0.
typedef struct imuq_screw_f32 {
    imuq_vec3_f32_t axis;   ///< unit direction l of the screw axis
    imuq_vec3_f32_t moment; ///< m = p x l for any point p on the axis
    float angle_rad;        ///< rotation about the axis, rad (to_screw returns [0, pi])
    float disp;             ///< translation along the axis (same unit as t)
} imuq_screw_f32_t;

/* ---- construction -------------------------------------------------------------------------- */

/// The identity transform (1, 0, 0, 0) + eps (0, 0, 0, 0).
imuq_dualquat_f32_t imuq_dualquat_identity_f32(void);
/// Transform "rotate by rot, then translate by t": q_r = rot / |rot|, q_d = 1/2 (0, t) q_r.
/// rot is normalised as imuq_quat_normalize_f32 does: any non-zero finite rot, subnormal to
/// FLT_MAX (it is a rotation, not a dual quaternion's real part, so no 1e-30 threshold).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE for rot = 0 (exactly); IMUQ_ERR_NOT_FINITE for NaN/Inf in rot or
///         t; IMUQ_ERR_RANGE when t/2 (x) rot overflows (|t| near FLT_MAX); IMUQ_ERR_NULL if
///         out is NULL. On error out = identity.
imuq_status_t imuq_dualquat_from_rot_trans_f32(imuq_quat_f32_t rot, imuq_vec3_f32_t t,
                                               imuq_dualquat_f32_t *out);
/// Pure translation by t: 1 + eps (0, t/2); t = 0 gives the identity, and every finite t fits
/// (t/2 never overflows).
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE (out = identity) for NaN/Inf in t; IMUQ_ERR_NULL if
///         out is NULL.
imuq_status_t imuq_dualquat_from_translation_f32(imuq_vec3_f32_t t, imuq_dualquat_f32_t *out);
/// Pure rotation: rot / |rot| + eps 0. Errors as imuq_dualquat_from_rot_trans_f32.
imuq_status_t imuq_dualquat_from_rotation_f32(imuq_quat_f32_t rot, imuq_dualquat_f32_t *out);
/// From a 3x4 [R | t] matrix; R goes through Shepperd's method (imuq_quat_from_mat3_f32), so a
/// slightly non-orthonormal R gives the normalised estimate. R is divided by its RMS row norm
/// first, so a uniformly scaled rotation s R (s > 0, tiny or huge) gives the rotation of R.
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE for NaN/Inf entries; IMUQ_ERR_DEGENERATE when R is
///         (near-)zero (every |R_ij| <= 1e-30: no rotation to extract); IMUQ_ERR_RANGE when
///         t overflows the dual part (as from_rot_trans); IMUQ_ERR_NULL if m (out = identity)
///         or out is NULL. Fallback identity.
imuq_status_t imuq_dualquat_from_mat34_f32(const imuq_mat34_f32_t *m, imuq_dualquat_f32_t *out);
/// From a 4x4 homogeneous matrix. The last row must be (0, 0, 0, 1) within 1e-5 (otherwise
/// it is not a rigid transform: IMUQ_ERR_RANGE, out = identity; this includes the all-zero
/// matrix); else as from_mat34 (checked in this order: NULL, NaN/Inf, last row, R = 0).
imuq_status_t imuq_dualquat_from_mat4_f32(const imuq_mat4_f32_t *m, imuq_dualquat_f32_t *out);
/// From screw parameters: q = cos(T/2) + sin(T/2) L with the dual angle T = angle + eps disp
/// and dual axis L = axis + eps moment. The axis is normalised and the moment's component
/// along it removed (a Pluecker line needs l . m = 0).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE for a zero axis; IMUQ_ERR_NOT_FINITE for NaN/Inf;
///         IMUQ_ERR_RANGE when the dual part overflows (moment or disp near FLT_MAX);
///         IMUQ_ERR_NULL. Fallback identity.
imuq_status_t imuq_dualquat_from_screw_f32(const imuq_screw_f32_t *s, imuq_dualquat_f32_t *out);
/// Screw parameters from an axis direction, a point on the axis, an angle and a pitch
/// (translation per radian along the axis, so disp = pitch * angle): moment = point x axis.
/// The axis is normalised (any non-zero finite length, subnormal to FLT_MAX).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE for a zero axis; IMUQ_ERR_NOT_FINITE for NaN/Inf;
///         IMUQ_ERR_RANGE when the moment or pitch * angle overflows (point or pitch near
///         FLT_MAX); IMUQ_ERR_NULL. On error *out is the identity screw (axis x, all else 0).
imuq_status_t imuq_screw_from_point_pitch_f32(imuq_vec3_f32_t axis, imuq_vec3_f32_t point,
                                              float angle_rad, float pitch,
                                              imuq_screw_f32_t *out);

/* ---- extraction ------------------------------------------------------------------------------ */

/// Rotation quaternion (unit) and translation t = 2 q_d q_r* of dq (projected to a unit dual
/// quaternion first). Either output pointer (or both) may be NULL if not wanted; the status
/// is the same. rot may point into the caller's dq (dq is passed by value).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE for a zero / non-finite dq;
///         IMUQ_ERR_RANGE when |t| exceeds FLT_MAX; each with rot = identity, t = 0.
imuq_status_t imuq_dualquat_to_rot_trans_f32(imuq_dualquat_f32_t dq, imuq_quat_f32_t *rot,
                                             imuq_vec3_f32_t *t);
/// Translation of a unit dq, t = 2 q_d q_r*, from the components (no normalisation: for a
/// non-unit dq divide by |q_r|^2 or use imuq_dualquat_to_rot_trans_f32). IEEE semantics.
imuq_vec3_f32_t imuq_dualquat_translation_f32(imuq_dualquat_f32_t dq);
/// 3x4 matrix [R | t] of dq (projected first). Errors as to_rot_trans; fallback [I | 0];
/// IMUQ_ERR_NULL if out is NULL. Every entry of *out is written.
imuq_status_t imuq_dualquat_to_mat34_f32(imuq_dualquat_f32_t dq, imuq_mat34_f32_t *out);
/// 4x4 homogeneous matrix of dq (projected first). Errors as to_rot_trans; fallback I;
/// IMUQ_ERR_NULL if out is NULL. Every entry of *out is written.
imuq_status_t imuq_dualquat_to_mat4_f32(imuq_dualquat_f32_t dq, imuq_mat4_f32_t *out);
/// Screw parameters of dq (projected first, sign made w_r >= 0 so angle is in [0, pi]).
/// Robust near zero rotation: below 1e-6 rad (where the axis would be ill-defined and
/// infinitely far away) the motion is reported as a pure translation: angle 0, axis t/|t|
/// (x when t = 0), moment 0, disp |t|; the rotation dropped there is < 1e-6 rad.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE; IMUQ_ERR_RANGE when the
///         translation or the moment exceeds FLT_MAX; each with the identity screw (axis x,
///         all else 0); IMUQ_ERR_NULL.
imuq_status_t imuq_dualquat_to_screw_f32(imuq_dualquat_f32_t dq, imuq_screw_f32_t *out);

/* ---- algebra ---------------------------------------------------------------------------------- */

/// Product a (x) b: the transform that applies b first, then a.
/// real = a_r b_r, dual = a_r b_d + a_d b_r. IEEE semantics (no status).
imuq_dualquat_f32_t imuq_dualquat_mul_f32(imuq_dualquat_f32_t a, imuq_dualquat_f32_t b);
/// Quaternion conjugate q* = q_r* + eps q_d* (for a unit dq: the inverse transform).
imuq_dualquat_f32_t imuq_dualquat_conj_quat_f32(imuq_dualquat_f32_t q);
/// Dual-number conjugate q_r - eps q_d.
imuq_dualquat_f32_t imuq_dualquat_conj_dual_f32(imuq_dualquat_f32_t q);
/// Combined conjugate q_r* - eps q_d* (the one in the point formula p' = q p q_combined).
imuq_dualquat_f32_t imuq_dualquat_conj_full_f32(imuq_dualquat_f32_t q);
/// Inverse q^-1 = q_r^-1 - eps q_r^-1 q_d q_r^-1, for any dq with a non-zero real part (for a
/// unit dq this is the quaternion conjugate). q q^-1 = 1 to float rounding.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE; IMUQ_ERR_RANGE when the
///         inverse is not representable: its dual part overflows (tiny real part, large dual
///         part), or |q_r| >= ~1e30 so that its real part would fall to <= 1e-30; each with
///         out = identity; IMUQ_ERR_NULL.
imuq_status_t imuq_dualquat_inverse_f32(imuq_dualquat_f32_t q, imuq_dualquat_f32_t *out);
/// Dual-number norm |q| = |q_r| + eps (q_r . q_d) / |q_r| (1 + eps 0 for a unit dq).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE (out = 0 + eps 0) for q_r = 0; IMUQ_ERR_NOT_FINITE
///         (out = 0 + eps 0); IMUQ_ERR_RANGE (out = 0 + eps 0) when a part of the norm exceeds
///         FLT_MAX; IMUQ_ERR_NULL.
imuq_status_t imuq_dualquat_norm_f32(imuq_dualquat_f32_t q, imuq_dualnum_f32_t *out);
/// Unit dual quaternion nearest in the dual-number sense: q / |q|, which makes |q_r| = 1 and
/// then removes the component of q_d along q_r (repeating the projection while rounding leaves
/// a noticeable part along q_r), so q_r . q_d = 0. Measured: ||q_r| - 1| <= 2e-7,
/// |q_r . q_d| <= 1e-6 for |t| up to ~20 (the residual is ~0.5 ulp of |q_d|, i.e. it scales
/// with the translation). Components up to FLT_MAX are accepted (when |q_r| itself would
/// overflow, q is scaled down first, which does not change q / |q|).
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE for q_r = 0 (a pure dual part encodes no transform);
///         IMUQ_ERR_NOT_FINITE; IMUQ_ERR_RANGE when q_d / |q_r| overflows (tiny real part,
///         large dual part); IMUQ_ERR_NULL. Fallback identity.
imuq_status_t imuq_dualquat_normalize_f32(imuq_dualquat_f32_t q, imuq_dualquat_f32_t *out);
/// True when all eight components are finite.
bool imuq_dualquat_is_finite_f32(imuq_dualquat_f32_t q);

/* ---- transforming ------------------------------------------------------------------------------ */

/// p' = R p + t for the transform dq, without building a matrix: the rotation uses the
/// efficient quaternion form and t = 2 (w_r v_d - w_d v_r + v_r x v_d). Equals the seed's
/// (1 + eps p') = q (1 + eps p) conj_full(q) within float rounding. A non-unit real part is
/// accounted for (its |q_r|^2 is divided out; outside |q_r|^2 in [1e-4, 1e4] the dual
/// quaternion is projected to unit first); the component of q_d along q_r is ignored.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE (out = p unchanged, or 0 if p
///         itself is not finite); IMUQ_ERR_RANGE (out = p) when t or the result exceeds
///         FLT_MAX; IMUQ_ERR_NULL.
imuq_status_t imuq_dualquat_transform_point_f32(imuq_dualquat_f32_t dq, imuq_vec3_f32_t p,
                                                imuq_vec3_f32_t *out);
/// d' = R d: a direction (free vector) is rotated, not translated. Only the real part is used
/// (the dual part just has to be finite: a translation beyond FLT_MAX is no error here).
/// Errors as transform_point: IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE (out = d unchanged, or
/// 0 if d itself is not finite); IMUQ_ERR_RANGE (out = d) when |d| near FLT_MAX overflows
/// inside the rotation; IMUQ_ERR_NULL.
imuq_status_t imuq_dualquat_transform_dir_f32(imuq_dualquat_f32_t dq, imuq_vec3_f32_t d,
                                              imuq_vec3_f32_t *out);

/* ---- interpolation -------------------------------------------------------------------------------- */

/// Screw linear interpolation from a (t = 0) to b (t = 1): a (x) (a* b)^t, a constant-speed
/// motion along the screw taking a to b (rotation and translation progress together). The
/// shortest path is used (b is negated when a_r . b_r < 0), the result is exact at the ends
/// to float rounding, and it is stable near the identity (for a relative rotation -> 0 it
/// becomes linear interpolation of the translation, with no division by the angle). t outside
/// [0, 1] extrapolates. Inputs are projected to unit first.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE (for a, b or t; out = identity);
///         IMUQ_ERR_RANGE (out = identity) when translations near FLT_MAX or a huge |t|
///         overflow; IMUQ_ERR_NULL.
imuq_status_t imuq_dualquat_sclerp_f32(imuq_dualquat_f32_t a, imuq_dualquat_f32_t b, float t,
                                       imuq_dualquat_f32_t *out);
/// Dual quaternion linear blending (Kavan et al.): normalise(sum w_i s_i q_i) with s_i = +/-1
/// chosen so every real part lies in the hemisphere of the pose with the largest |weight|
/// (antipodality: q and -q are the same pose). Weights need not sum to 1: they are divided by
/// the largest |weight| (the blend does not depend on their scale), so any finite weights work,
/// subnormal to FLT_MAX. One pose of non-zero weight returns that pose (made unit). out may
/// point into poses (it is written after the last read).
/// @return IMUQ_OK; IMUQ_ERR_NULL for NULL poses/weights/out (out = identity unless out is
///         NULL); IMUQ_ERR_RANGE for n = 0; IMUQ_ERR_NOT_FINITE for NaN/Inf in any pose or
///         weight; IMUQ_ERR_DEGENERATE when a pose has a zero real part, or the weighted sum
///         has (all weights 0, or weights that cancel); IMUQ_ERR_RANGE when the weighted sum
///         of translations near FLT_MAX overflows. Fallback identity.
imuq_status_t imuq_dualquat_dlb_f32(const imuq_dualquat_f32_t *poses, const float *weights,
                                    size_t n, imuq_dualquat_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_DUALQUAT_F32_H */
