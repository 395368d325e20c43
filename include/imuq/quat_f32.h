/// @file quat_f32.h
/// @brief float32 quaternion algebra.
///
/// Conventions (conventions.h, docs/conventions.md):
/// - components stored (w, x, y, z), w the scalar part;
/// - Hamilton product: i^2 = j^2 = k^2 = ijk = -1, ij = k; `a (x) b` as rotations applies b
///   first, then a;
/// - a unit q is the orientation of the sensor frame S in the earth frame E (ENU, NED or NWU,
///   see imuq_earth_frame_t) and maps sensor vectors to earth vectors: v_E = q (0, v_S) q*;
/// - angles in radians, angular rates in rad/s in the sensor frame.
///
/// Aliasing: arguments are passed by value, so they may alias; an output written through a
/// pointer may alias an input (imuq_quat_normalize_f32(q, &q) is fine).
///
/// Degenerate input: functions that return a status write a documented fallback (usually the
/// identity) on error, so their output is never NaN. Plain arithmetic without a status (add,
/// scale, mul, conj, dot, norm_sq, rotate) follows IEEE semantics: never NaN from finite
/// input of moderate size (components below ~1e19, so that no product overflows), but NaN/Inf
/// in gives NaN/Inf out, and a result beyond FLT_MAX overflows to Inf (to NaN where overflowed
/// terms cancel); check with imuq_quat_is_finite_f32. conj is exact for every input.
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
/// Hamilton product a (x) b: as rotations, b is applied first, then a. Not renormalised: for
/// unit inputs |a b| = |a| |b| to 2e-7 (relative).
imuq_quat_f32_t imuq_quat_mul_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// Conjugate (w, -x, -y, -z): the inverse rotation of a unit q. Exact.
imuq_quat_f32_t imuq_quat_conj_f32(imuq_quat_f32_t q);
/// 4-D dot product a . b (for unit a, b: cos of half the angle between them, up to sign).
float imuq_quat_dot_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// Norm |q|, accurate to 2 ulps for every finite q (measured <= 1.7 ulp over 100,000 q from
/// 2^-140 to 2^126; rescaled by a power of two, exactly, where the squares would overflow or
/// underflow: no overflow for FLT_MAX components, no underflow for subnormal ones).
/// @return 0 for the zero quaternion; +Inf when |q| > FLT_MAX or a component is Inf; NaN when
///         a component is NaN.
float imuq_quat_norm_f32(imuq_quat_f32_t q);
/// Squared norm |q|^2 (no rescaling: overflows to Inf above ~1.8e19).
float imuq_quat_norm_sq_f32(imuq_quat_f32_t q);
/// True when all four components are finite.
bool imuq_quat_is_finite_f32(imuq_quat_f32_t q);
/// q / |q|, with ||out| - 1| <= 2e-7, for any non-zero finite q (subnormal to FLT_MAX).
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE (out = identity) if q holds NaN/Inf;
///         IMUQ_ERR_DEGENERATE (out = identity) if q is exactly zero; IMUQ_ERR_NULL if out is
///         NULL.
imuq_status_t imuq_quat_normalize_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out);
/// q^-1 = q* / |q|^2 (for unit q, the conjugate).
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE (out = identity) for NaN/Inf; IMUQ_ERR_DEGENERATE
///         (out = identity) for q = 0 or |q| < 1/FLT_MAX (inverse not representable);
///         IMUQ_ERR_NULL if out is NULL. Huge q (up to FLT_MAX components) is inverted too:
///         the result is subnormal for |q| > 1/FLT_MIN (~8.5e37) but never rounded to 0.
imuq_status_t imuq_quat_inverse_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out);
/// Rotates v by unit q: q (0, v) q* (sensor -> earth), computed as v + w t + u x t with
/// t = 2 u x v, u = (x, y, z) (15 multiplications; equal to the sandwich product within
/// 1e-6 |v|). q must be unit and is NOT normalised here (hot path): for q = s u with u unit
/// the result is v + s^2 (R(u) v - v), so normalise first if |q| may have drifted (q = 0
/// returns v unchanged). No status: IEEE semantics (NaN/Inf in gives NaN/Inf out; a result
/// beyond FLT_MAX overflows to Inf).
imuq_vec3_f32_t imuq_quat_rotate_f32(imuq_quat_f32_t q, imuq_vec3_f32_t v);
/// Rotates v by the inverse of unit q: q* (0, v) q (earth -> sensor). Same form and caveat as
/// imuq_quat_rotate_f32.
imuq_vec3_f32_t imuq_quat_rotate_inv_f32(imuq_quat_f32_t q, imuq_vec3_f32_t v);
/// Angle in rad, [0, pi], of the rotation from a to b (q and -q are the same orientation),
/// computed as 2 atan2(|v|, |w|) of a* b = |a|^2 + a* (b - a) (b's sign chosen so that
/// a . b >= 0): the difference b - a is exact for nearby inputs of similar norm (within a
/// factor 2), so tiny angles keep their relative accuracy between ANY two orientations
/// (measured <= 2.5e-13 rad over 20,000 unit pairs 1e-6 rad apart); inputs of unlike norm get
/// the accuracy of the plain product (absolute ~1e-7 rad). Accurate near pi too. Inputs need
/// not be unit (|q|^2 outside [1e-30, 1e30], subnormal to FLT_MAX, is normalised first); zero
/// or non-finite input returns 0.
float imuq_quat_angle_between_f32(imuq_quat_f32_t a, imuq_quat_f32_t b);
/// The same rotation with w >= 0; when w is zero (+0 or -0), the first non-zero of x, y, z is
/// made positive. Exact (sign changes only); NaN components are passed through.
imuq_quat_f32_t imuq_quat_canonical_f32(imuq_quat_f32_t q);
/// Quaternion exponential exp(q) = e^w (cos|v|, v/|v| sin|v|) for any finite q (stable at
/// v = 0). The magnitude saturates at FLT_MAX when e^w would overflow (w > ~88.7); NaN/Inf
/// input (or |v| beyond FLT_MAX) returns the identity.
imuq_quat_f32_t imuq_quat_exp_f32(imuq_quat_f32_t q);
/// Quaternion logarithm: (ln|q|, u theta) with q = |q| (cos theta + u sin theta), theta in
/// [0, pi]; exp(log(q)) = q. For a negative real q (theta = pi, axis undefined) the axis is x:
/// out = (ln|q|, pi, 0, 0). Any finite non-zero q is accepted, subnormal to FLT_MAX
/// components: ln|q| is computed from two factors of |q|, so it is finite even where |q|
/// itself exceeds FLT_MAX. out may be &q.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE (out = 0) for q = 0; IMUQ_ERR_NOT_FINITE (out = 0)
///         for NaN/Inf; IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_quat_log_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out);
/// Unit quaternion of the rotation vector rv (axis * angle, rad): exp((0, rv/2)).
/// Stable for tiny angles (series below 1e-4 rad); NaN/Inf input, or |rv| beyond FLT_MAX,
/// returns the identity.
imuq_quat_f32_t imuq_quat_from_rotvec_f32(imuq_vec3_f32_t rv);
/// Rotation vector (axis * angle, angle in [0, pi]) of q (normalised first, sign made
/// canonical, so any finite non-zero q from subnormal to FLT_MAX components is accepted); the
/// inverse of from_rotvec. Identity, zero and non-finite q give (0, 0, 0).
imuq_vec3_f32_t imuq_quat_to_rotvec_f32(imuq_quat_f32_t q);
/// Integrates a body angular rate: out = q (x) exp((0, omega dt / 2)), renormalised. The
/// increment is applied on the right because omega is measured in the sensor frame. Exact
/// (to float rounding) for a rate that is constant over dt; no small-angle approximation.
/// @return IMUQ_OK (dt == 0 gives q normalised);
///         IMUQ_ERR_DEGENERATE / IMUQ_ERR_NOT_FINITE (out = identity) for zero or non-finite q;
///         IMUQ_ERR_NOT_FINITE (out = q normalised) for NaN/Inf in omega or dt;
///         IMUQ_ERR_RANGE (out = q normalised) for dt < 0, or when omega * dt overflows float;
///         IMUQ_ERR_NULL if out is NULL. q is checked first (a zero or non-finite q decides
///         the status whatever omega and dt are), then omega and dt. out may be &q.
imuq_status_t imuq_quat_integrate_f32(imuq_quat_f32_t q, imuq_vec3_f32_t omega_rad_s, float dt_s,
                                      imuq_quat_f32_t *out);
/// Shortest-arc unit quaternion rotating the direction of `from` onto the direction of `to`
/// (its axis is from x to; inputs need not be unit: any non-zero finite vectors, subnormal to
/// FLT_MAX, are normalised first). Accurate up to the antiparallel case:
/// exactly antiparallel vectors give a half turn (w = 0) about the unit axis e - (e . f) f
/// (f = from / |from|, e the basis axis in which |from| is smallest, x before y before z on a
/// tie): perpendicular to `from` and in the plane of `from` and e; parallel vectors give the
/// identity.
/// @return IMUQ_OK; IMUQ_ERR_DEGENERATE (out = identity) if either vector is zero;
///         IMUQ_ERR_NOT_FINITE (out = identity) for NaN/Inf; IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_quat_from_two_vectors_f32(imuq_vec3_f32_t from, imuq_vec3_f32_t to,
                                             imuq_quat_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_QUAT_F32_H */
