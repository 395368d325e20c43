/// @file vec3_f32.h
/// @brief float32 3-vectors (x, y, z). Conventions: see conventions.h and docs/conventions.md.
///
/// All functions take and return vectors by value, so arguments may alias freely. No
/// function touches double precision.
///
/// Degenerate input: the plain arithmetic (add, sub, scale, dot, cross, norm_sq) follows IEEE
/// float semantics: it never produces NaN from finite input of moderate size (components
/// below ~1e19, so that no product overflows), NaN/Inf in gives NaN/Inf out, and a result
/// beyond FLT_MAX overflows to Inf (to NaN where two overflowed products cancel, Inf - Inf,
/// in dot and cross). Subnormal input is computed normally (products may underflow to 0).
/// Check inputs with imuq_vec3_is_finite_f32, or use imuq_vec3_normalize_f32, which returns a
/// status and never writes NaN.
#ifndef IMUQ_VEC3_F32_H
#define IMUQ_VEC3_F32_H

#include <stdbool.h>

#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// A 3-vector of float32 (x, y, z).
typedef struct imuq_vec3_f32 {
    float x;
    float y;
    float z;
} imuq_vec3_f32_t;

/// Component-wise a + b.
imuq_vec3_f32_t imuq_vec3_add_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b);
/// Component-wise a - b.
imuq_vec3_f32_t imuq_vec3_sub_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b);
/// s * a.
imuq_vec3_f32_t imuq_vec3_scale_f32(imuq_vec3_f32_t a, float s);
/// Dot product a . b.
float imuq_vec3_dot_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b);
/// Cross product a x b (right-handed: x cross y = z).
imuq_vec3_f32_t imuq_vec3_cross_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b);
/// Euclidean norm |a|, accurate to 2 float ulps for every finite input (measured <= 1.4 ulp
/// over 100,000 vectors from 2^-140 to 2^126): components are rescaled by a power of two
/// (exactly) when their squares would underflow (subnormal vectors keep a non-zero norm) or
/// overflow (FLT_MAX components are fine).
/// @return |a| >= 0; 0 for the zero vector; +Inf when |a| exceeds FLT_MAX or a component is
///         +/-Inf; NaN when a component is NaN.
float imuq_vec3_norm_f32(imuq_vec3_f32_t a);
/// Squared norm a . a (no rescaling: overflows to Inf above ~1.8e19, underflows to 0 below
/// ~1e-23).
float imuq_vec3_norm_sq_f32(imuq_vec3_f32_t a);
/// True when all three components are finite (no NaN, no Inf).
bool imuq_vec3_is_finite_f32(imuq_vec3_f32_t a);
/// Unit vector along v, |out| = 1 to 2e-7, for any non-zero finite v (subnormal to FLT_MAX).
/// @param out receives v / |v|; on error it receives (0, 0, 0). May not be NULL; may be &v.
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE if v holds NaN/Inf; IMUQ_ERR_DEGENERATE if v is exactly
///         the zero vector (+0 or -0 components); IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_vec3_normalize_f32(imuq_vec3_f32_t v, imuq_vec3_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_VEC3_F32_H */
