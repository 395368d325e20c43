/* Internal: tiny float32 constructors shared by the quaternion, conversion and dual-quaternion
 * sources (C99 has no designated-initialiser return for these types in one expression that
 * every compiler at our warning level accepts). static inline: no code unless used. */
#ifndef IMUQ_INTERNAL_F32_UTIL_H
#define IMUQ_INTERNAL_F32_UTIL_H

#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"

static inline imuq_quat_f32_t quat_make(float w, float x, float y, float z)
{
    imuq_quat_f32_t q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

static inline imuq_vec3_f32_t vec_make(float x, float y, float z)
{
    imuq_vec3_f32_t v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

/* The vector part (x, y, z) of q. */
static inline imuq_vec3_f32_t quat_vec(imuq_quat_f32_t q) { return vec_make(q.x, q.y, q.z); }

#endif /* IMUQ_INTERNAL_F32_UTIL_H */
