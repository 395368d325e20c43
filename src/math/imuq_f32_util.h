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

/* q renormalised after a product of unit quaternions: |q|^2 = 1 + e with |e| ~ 1e-7, so one
 * Newton step of 1/sqrt, (3 - |q|^2) / 2, is exact to ~e^2 and needs no square root or
 * division. Anything further from unit (cannot happen from unit inputs) takes
 * imuq_f32_qnormalise. */
static inline imuq_quat_f32_t imuq_f32_qrenorm(imuq_quat_f32_t q)
{
    const float n2 = IMUQ_FMAF(q.z, q.z, IMUQ_FMAF(q.y, q.y, IMUQ_FMAF(q.x, q.x, q.w * q.w)));
    if (!(IMUQ_FABSF(n2 - 1.0f) < 1e-3f)) {
        return imuq_f32_qnormalise(q);
    }
    const float f = IMUQ_FMAF(-0.5f, n2, 1.5f);
    return quat_make(q.w * f, q.x * f, q.y * f, q.z * f);
}

/* imuq_f32_qrotate on float[3]: out = R(q) v for unit q; out may alias v. */
static inline void imuq_f32_qrotate3(imuq_quat_f32_t q, const float v[3], float out[3])
{
    const imuq_vec3_f32_t r = imuq_f32_qrotate(q, vec_make(v[0], v[1], v[2]));
    out[0] = r.x;
    out[1] = r.y;
    out[2] = r.z;
}

/* exp((0, h)) for a half rotation vector h: (cos |h|, sin |h| h / |h|). Below |h|^2 = 0.01
 * (0.1 rad) the series, whose truncation error there is below 3e-13; above,
 * imuq_sincosf_small (imuq_cosf and imuq_sinf up to |h| = 65536; a step beyond is
 * physically impossible and stays finite). The exact exponential map of the strapdown
 * integration. */
static inline imuq_quat_f32_t imuq_f32_exp_half(float hx, float hy, float hz)
{
    const float p2 = IMUQ_FMAF(hz, hz, IMUQ_FMAF(hy, hy, hx * hx));
    float cs;
    float sc;
    if (p2 < 0.01f) {
        cs = IMUQ_FMAF(-p2, IMUQ_FMAF(-p2, IMUQ_FMAF(-p2, 1.0f / 720.0f, 1.0f / 24.0f), 0.5f), 1.0f);
        sc = IMUQ_FMAF(-p2, IMUQ_FMAF(-p2, IMUQ_FMAF(-p2, 1.0f / 5040.0f, 1.0f / 120.0f), 1.0f / 6.0f),
                       1.0f);
    } else {
        const float p = IMUQ_SQRTF(p2);
        float sn;
        imuq_sincosf_small(p, &sn, &cs);
        sc = sn / p;
    }
    return quat_make(cs, sc * hx, sc * hy, sc * hz);
}

/* a wrapped into [-pi, pi] for a in [-3 pi, 3 pi] (a difference of two wrapped angles). */
static inline float imuq_f32_wrap_pi(float a)
{
    if (a > IMUQ_PI_F) {
        a -= 2.0f * IMUQ_PI_F;
    } else if (a < -IMUQ_PI_F) {
        a += 2.0f * IMUQ_PI_F;
    } else {
        /* within [-pi, pi] */
    }
    return a;
}

/* atan2 with |error| < 2.1e-4 rad (0.012 deg, largest where |y| = |x|; test_f32_util), odd in y
 * and exact at 0, so a feedback loop driving it to zero has no bias; (0, 0) gives 0. The filters' heading and dip (imuq_atan2f, the public
 * trigonometry, is the accurate one). */
static inline float imuq_f32_atan2_fast(float y, float x)
{
    const float ax = IMUQ_FABSF(x);
    const float ay = IMUQ_FABSF(y);
    const float mx = ax > ay ? ax : ay;
    const float mn = ax > ay ? ay : ax;
    if (!(mx > 1e-30f)) {
        return 0.0f;
    }
    const float a = mn / mx;
    const float s = a * a;
    float r = IMUQ_FMAF(IMUQ_FMAF(IMUQ_FMAF(-0.0464964749f, s, 0.15931422f), s, -0.327622764f) * s, a, a);
    if (ay > ax) {
        r = IMUQ_HALF_PI_F - r;
    }
    if (x < 0.0f) {
        r = IMUQ_PI_F - r;
    }
    return y < 0.0f ? -r : r;
}

/* Rows 0 and 1 of R(q) (r[0..2], r[3..5]: the earth x and y components of the sensor axes),
 * unit q. */
static inline void imuq_f32_rot_rows01(imuq_quat_f32_t q, float r[6])
{
    const float xx = q.x * q.x;
    const float yy = q.y * q.y;
    const float zz = q.z * q.z;
    r[0] = 1.0f - 2.0f * (yy + zz);
    r[1] = 2.0f * IMUQ_FMAF(q.x, q.y, -q.w * q.z);
    r[2] = 2.0f * IMUQ_FMAF(q.x, q.z, q.w * q.y);
    r[3] = 2.0f * IMUQ_FMAF(q.x, q.y, q.w * q.z);
    r[4] = 1.0f - 2.0f * (xx + zz);
    r[5] = 2.0f * IMUQ_FMAF(q.y, q.z, -q.w * q.x);
}

/* Row 2 of R(q) (the earth z components of the sensor axes), unit q. */
static inline void imuq_f32_rot_row2(imuq_quat_f32_t q, float r[3])
{
    r[0] = 2.0f * IMUQ_FMAF(q.x, q.z, -q.w * q.y);
    r[1] = 2.0f * IMUQ_FMAF(q.y, q.z, q.w * q.x);
    r[2] = 1.0f - 2.0f * IMUQ_FMAF(q.x, q.x, q.y * q.y);
}

#endif /* IMUQ_INTERNAL_F32_UTIL_H */
