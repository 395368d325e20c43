/* Internal: the float32 math layer's inline helpers, shared by the core (quaternion,
 * conversion, dual-quaternion sources) and the filters: constructors (C99 has no
 * designated-initialiser return for these types in one expression that every compiler at our
 * warning level accepts) and the hot-path quaternion operations with the FMA rule (IMUQ_FMAF:
 * fused where the target has a single-precision FMA, plain elsewhere; the association below is
 * part of the contract, so every user rounds the same way). static inline: no code unless
 * used. */
#ifndef IMUQ_INTERNAL_F32_UTIL_H
#define IMUQ_INTERNAL_F32_UTIL_H

#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"

#include "imuq_math.h"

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

/* Power-of-two rescaling of the norms (exact: no rounding is added). A vector or quaternion
 * whose squared norm exceeds 1e30 has a component >= 2^48; times 2^-66 every component lies
 * in [2^-18, 2^62] at the top, so four squares stay below 2^126. A squared norm below 1e-30
 * means |q| < 2^-49.8; times 2^100 that is below 2^50.2 and a subnormal component (>= 2^-149)
 * becomes >= 2^-49, whose square is a normal float. */
#define IMUQ_NORM_DOWN 0x1p-66f
#define IMUQ_NORM_DOWN_INV 0x1p66f
#define IMUQ_NORM_UP 0x1p100f
#define IMUQ_NORM_UP_INV 0x1p-100f

/* The vector part (x, y, z) of q. */
static inline imuq_vec3_f32_t quat_vec(imuq_quat_f32_t q) { return vec_make(q.x, q.y, q.z); }

/* Hamilton product a (x) b, each component one product and three fused multiply-adds, in the
 * order w, x, y, z of a (the robust filter's association). */
static inline imuq_quat_f32_t imuq_f32_qmul(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return quat_make(IMUQ_FMAF(-a.z, b.z, IMUQ_FMAF(-a.y, b.y, IMUQ_FMAF(-a.x, b.x, a.w * b.w))),
                     IMUQ_FMAF(-a.z, b.y, IMUQ_FMAF(a.y, b.z, IMUQ_FMAF(a.x, b.w, a.w * b.x))),
                     IMUQ_FMAF(a.z, b.x, IMUQ_FMAF(a.y, b.w, IMUQ_FMAF(-a.x, b.z, a.w * b.y))),
                     IMUQ_FMAF(a.z, b.w, IMUQ_FMAF(-a.y, b.x, IMUQ_FMAF(a.x, b.y, a.w * b.z))));
}

/* a (x) b for a with a.z == 0 (a tilt correction has no vertical part): imuq_f32_qmul without
 * the a.z terms, same rounding for the others. */
static inline imuq_quat_f32_t imuq_f32_qmul_z0(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return quat_make(IMUQ_FMAF(-a.y, b.y, IMUQ_FMAF(-a.x, b.x, a.w * b.w)),
                     IMUQ_FMAF(a.y, b.z, IMUQ_FMAF(a.x, b.w, a.w * b.x)),
                     IMUQ_FMAF(a.y, b.w, IMUQ_FMAF(-a.x, b.z, a.w * b.y)),
                     IMUQ_FMAF(-a.y, b.x, IMUQ_FMAF(a.x, b.y, a.w * b.z)));
}

/* q / |q| with 1 / sqrtf; |q|^2 outside (1e-12, 1e12) (a degenerate or non-finite q, which
 * unit inputs never produce) gives the identity. */
static inline imuq_quat_f32_t imuq_f32_qnormalise(imuq_quat_f32_t q)
{
    const float n2 = IMUQ_FMAF(q.z, q.z, IMUQ_FMAF(q.y, q.y, IMUQ_FMAF(q.x, q.x, q.w * q.w)));
    if ((n2 > 1e-12f) && (n2 < 1e12f)) {
        const float inv = 1.0f / IMUQ_SQRTF(n2);
        return quat_make(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
    }
    return quat_make(1.0f, 0.0f, 0.0f, 0.0f);
}

/* R(q) v for unit q: v + 2w (u x v) + 2 u x (u x v), u = (x, y, z), with t = 2 (u x v). */
static inline imuq_vec3_f32_t imuq_f32_qrotate(imuq_quat_f32_t q, imuq_vec3_f32_t v)
{
    const float tx = 2.0f * IMUQ_FMAF(q.y, v.z, -q.z * v.y);
    const float ty = 2.0f * IMUQ_FMAF(q.z, v.x, -q.x * v.z);
    const float tz = 2.0f * IMUQ_FMAF(q.x, v.y, -q.y * v.x);
    return vec_make(IMUQ_FMAF(q.w, tx, v.x) + IMUQ_FMAF(q.y, tz, -q.z * ty),
                    IMUQ_FMAF(q.w, ty, v.y) + IMUQ_FMAF(q.z, tx, -q.x * tz),
                    IMUQ_FMAF(q.w, tz, v.z) + IMUQ_FMAF(q.x, ty, -q.y * tx));
}

#endif /* IMUQ_INTERNAL_F32_UTIL_H */
