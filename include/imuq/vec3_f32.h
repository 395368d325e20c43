/// @file vec3_f32.h
/// @brief float32 3-vectors. Conventions: see conventions.h.
///
/// All functions take and return vectors by value, so arguments may alias freely.
/// Functions without a status never produce NaN from finite input (except on float
/// overflow of huge inputs, documented per function).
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
/// Cross product a x b.
imuq_vec3_f32_t imuq_vec3_cross_f32(imuq_vec3_f32_t a, imuq_vec3_f32_t b);
/// Euclidean norm |a|, computed without overflow for large finite components.
float imuq_vec3_norm_f32(imuq_vec3_f32_t a);
/// Squared norm a . a.
float imuq_vec3_norm_sq_f32(imuq_vec3_f32_t a);
/// True when all three components are finite (no NaN, no Inf).
bool imuq_vec3_is_finite_f32(imuq_vec3_f32_t a);
/// Unit vector along v.
/// @param out receives v / |v|; on error it receives (0, 0, 0).
/// @return IMUQ_OK; IMUQ_ERR_NOT_FINITE if v holds NaN/Inf; IMUQ_ERR_DEGENERATE if |v| is zero
///         or too small to normalise; IMUQ_ERR_NULL if out is NULL.
imuq_status_t imuq_vec3_normalize_f32(imuq_vec3_f32_t v, imuq_vec3_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_VEC3_F32_H */
