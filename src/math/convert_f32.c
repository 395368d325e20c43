/* convert_f32: quaternion <-> rotation matrix, axis-angle, Euler ZYX, tilt from gravity, and
 * the quaternions between the earth frames. Conventions: see include/imuq/conventions.h. */
#include "imuq/convert_f32.h"

#include <stddef.h>

#include "imuq_math.h"
#include "imuq_f32_util.h"

/* Gimbal lock: the Euler split is declared locked when the magnitude B (pitch near +90 deg)
 * or A (pitch near -90 deg) defined in imuq_quat_to_euler_f32 falls below this. A, B are
 * sqrt(1 -/+ sin(pitch)), so the locked band is |pitch| > pi/2 - ~1.4e-5 rad (0.0008 deg). */
#define IMUQ_EULER_LOCK_AB 1e-5f
/* 2 pi = IMUQ_TWO_PI_HI + IMUQ_TWO_PI_LO (Cody-Waite split): subtracting the float 2 pi
 * alone (6.28318548) would shift the angle by 1.7e-7 rad. */
#define IMUQ_TWO_PI_HI 6.28318548202514648438f
#define IMUQ_TWO_PI_LO (-1.74845553146951715e-7f)
#define IMUQ_SQRT1_2_F 0.70710678118654752440f

/* Wraps an angle in (-3 pi, 3 pi) into (-pi, pi]. */
static float euler_wrap_pi(float angle)
{
    float a = angle;
    if (a > IMUQ_PI_F) {
        a = (a - IMUQ_TWO_PI_HI) - IMUQ_TWO_PI_LO;
    } else if (a <= -IMUQ_PI_F) {
        a = (a + IMUQ_TWO_PI_HI) + IMUQ_TWO_PI_LO;
    } else {
        /* already in (-pi, pi] */
    }
    if (a <= -IMUQ_PI_F) {
        a = IMUQ_PI_F; /* -pi (within rounding) is reported as +pi */
    }
    return a;
}

/* Largest |entry| of m, or -1 when an entry is NaN or Inf. */
static float mat3_max_abs(const imuq_mat3_f32_t *m)
{
    float mx = 0.0f;
    unsigned i;
    for (i = 0U; i < 9U; ++i) {
        const float a = IMUQ_FABSF(m->m[i]);
        if (!IMUQ_ISFINITE(a)) {
            return -1.0f;
        }
        if (a > mx) {
            mx = a;
        }
    }
    return mx;
}

imuq_mat3_f32_t imuq_quat_to_mat3_f32(imuq_quat_f32_t q)
{
    imuq_mat3_f32_t r;
    imuq_quat_f32_t u;
    float xx;
    float yy;
    float zz;
    float xy;
    float xz;
    float yz;
    float wx;
    float wy;
    float wz;
    float s;
    (void)imuq_quat_normalize_f32(q, &u); /* identity on error */
    /* s = 2 / |u|^2 rather than 2: cancels the normalisation's own ~1e-7 length error, so
     * the matrix is orthonormal to rounding of its elements. */
    s = 2.0f / imuq_quat_norm_sq_f32(u);
    xx = u.x * u.x;
    yy = u.y * u.y;
    zz = u.z * u.z;
    xy = u.x * u.y;
    xz = u.x * u.z;
    yz = u.y * u.z;
    wx = u.w * u.x;
    wy = u.w * u.y;
    wz = u.w * u.z;
    r.m[0] = 1.0f - s * (yy + zz);
    r.m[1] = s * (xy - wz);
    r.m[2] = s * (xz + wy);
    r.m[3] = s * (xy + wz);
    r.m[4] = 1.0f - s * (xx + zz);
    r.m[5] = s * (yz - wx);
    r.m[6] = s * (xz - wy);
    r.m[7] = s * (yz + wx);
    r.m[8] = 1.0f - s * (xx + yy);
    return r;
}

imuq_vec3_f32_t imuq_mat3_mul_vec3_f32(const imuq_mat3_f32_t *m, imuq_vec3_f32_t v)
{
    if (m == NULL) {
        return vec_make(0.0f, 0.0f, 0.0f);
    }
    return vec_make(m->m[0] * v.x + m->m[1] * v.y + m->m[2] * v.z,
                    m->m[3] * v.x + m->m[4] * v.y + m->m[5] * v.z,
                    m->m[6] * v.x + m->m[7] * v.y + m->m[8] * v.z);
}

imuq_status_t imuq_quat_from_mat3_f32(const imuq_mat3_f32_t *m, imuq_quat_f32_t *out)
{
    imuq_mat3_f32_t scaled;
    const imuq_mat3_f32_t *p = m;
    float mx;
    float m00;
    float m11;
    float m22;
    float tr;
    float r;
    float k;
    imuq_quat_f32_t q;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (m == NULL) {
        *out = imuq_quat_identity_f32();
        return IMUQ_ERR_NULL;
    }
    mx = mat3_max_abs(m);
    if (mx < 0.0f) {
        *out = imuq_quat_identity_f32();
        return IMUQ_ERR_NOT_FINITE;
    }
    if (mx > 0.0f) {
        /* Shepperd's radicands (4 w^2 = 1 + trace, ...) hold for a rotation, not for s R:
         * divide m by its RMS row norm s = sqrt(sum m_ij^2 / 3), after dividing by max |m_ij|
         * so that the squares neither overflow nor underflow. Then s R gives the quaternion
         * of R for huge and tiny s alike, and every entry is at most sqrt(3). */
        float ss = 0.0f;
        float ks;
        unsigned i;
        for (i = 0U; i < 9U; ++i) {
            scaled.m[i] = m->m[i] / mx;
            ss += scaled.m[i] * scaled.m[i];
        }
        ks = IMUQ_SQRTF(3.0f / ss); /* ss in [1, 9]: the largest entry is now 1 */
        for (i = 0U; i < 9U; ++i) {
            scaled.m[i] *= ks;
        }
        p = &scaled;
    }
    m00 = p->m[0];
    m11 = p->m[4];
    m22 = p->m[8];
    tr = m00 + m11 + m22;
    /* Shepperd: take the square root of the largest of 4w^2, 4x^2, 4y^2, 4z^2 (each is
     * 1 + a signed sum of the diagonal) so the divisor below is never smaller than 1/2. The
     * four radicands add up to 4, so the largest is at least 1. */
    if ((tr >= m00) && (tr >= m11) && (tr >= m22)) {
        r = IMUQ_SQRTF(1.0f + tr);
        k = 0.5f / r;
        q = quat_make(0.5f * r, (p->m[7] - p->m[5]) * k, (p->m[2] - p->m[6]) * k,
                      (p->m[3] - p->m[1]) * k);
    } else if ((m00 >= m11) && (m00 >= m22)) {
        r = IMUQ_SQRTF(1.0f + m00 - m11 - m22);
        k = 0.5f / r;
        q = quat_make((p->m[7] - p->m[5]) * k, 0.5f * r, (p->m[1] + p->m[3]) * k,
                      (p->m[2] + p->m[6]) * k);
    } else if (m11 >= m22) {
        r = IMUQ_SQRTF(1.0f - m00 + m11 - m22);
        k = 0.5f / r;
        q = quat_make((p->m[2] - p->m[6]) * k, (p->m[1] + p->m[3]) * k, 0.5f * r,
                      (p->m[5] + p->m[7]) * k);
    } else {
        r = IMUQ_SQRTF(1.0f - m00 - m11 + m22);
        k = 0.5f / r;
        q = quat_make((p->m[3] - p->m[1]) * k, (p->m[2] + p->m[6]) * k,
                      (p->m[5] + p->m[7]) * k, 0.5f * r);
    }
    /* After the scaling above (or for the zero matrix) the chosen radicand is >= 1 and no sum
     * overflows, so q is finite and non-zero here. */
    (void)imuq_quat_normalize_f32(q, &q);
    if (q.w < 0.0f) {
        q = quat_make(-q.w, -q.x, -q.y, -q.z);
    }
    *out = q;
    return IMUQ_OK;
}

imuq_status_t imuq_quat_from_axis_angle_f32(imuq_vec3_f32_t axis, float angle_rad,
                                           imuq_quat_f32_t *out)
{
    imuq_vec3_f32_t n;
    imuq_status_t st;
    float h;
    float s;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!IMUQ_ISFINITE(angle_rad)) {
        *out = imuq_quat_identity_f32();
        return IMUQ_ERR_NOT_FINITE;
    }
    st = imuq_vec3_normalize_f32(axis, &n);
    if (st != IMUQ_OK) {
        *out = imuq_quat_identity_f32();
        return st;
    }
    h = 0.5f * angle_rad;
    s = IMUQ_SINF(h);
    return imuq_quat_normalize_f32(quat_make(IMUQ_COSF(h), n.x * s, n.y * s, n.z * s), out);
}

imuq_status_t imuq_quat_to_axis_angle_f32(imuq_quat_f32_t q, imuq_vec3_f32_t *axis,
                                         float *angle_rad)
{
    imuq_quat_f32_t u;
    imuq_status_t st;
    float s;
    if (axis != NULL) {
        *axis = vec_make(1.0f, 0.0f, 0.0f);
    }
    if (angle_rad != NULL) {
        *angle_rad = 0.0f;
    }
    if ((axis == NULL) || (angle_rad == NULL)) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_quat_normalize_f32(q, &u);
    if (st != IMUQ_OK) {
        return st;
    }
    u = imuq_quat_canonical_f32(u);
    s = imuq_vec3_norm_f32(vec_make(u.x, u.y, u.z));
    if (!(s > 0.0f)) {
        return IMUQ_OK;
    }
    /* atan2 of sine and cosine of the half angle: accurate near 0 and near pi, where acos(w)
     * and asin(s) respectively lose half their digits. */
    *angle_rad = 2.0f * IMUQ_ATAN2F(s, IMUQ_FABSF(u.w));
    *axis = vec_make(u.x / s, u.y / s, u.z / s);
    return IMUQ_OK;
}

imuq_quat_f32_t imuq_quat_from_euler_f32(imuq_euler_f32_t e)
{
    float cr;
    float sr;
    float cp;
    float sp;
    float cy;
    float sy;
    imuq_quat_f32_t q;
    if (!IMUQ_ISFINITE(e.roll) || !IMUQ_ISFINITE(e.pitch) || !IMUQ_ISFINITE(e.yaw)) {
        return imuq_quat_identity_f32();
    }
    cr = IMUQ_COSF(0.5f * e.roll);
    sr = IMUQ_SINF(0.5f * e.roll);
    cp = IMUQ_COSF(0.5f * e.pitch);
    sp = IMUQ_SINF(0.5f * e.pitch);
    cy = IMUQ_COSF(0.5f * e.yaw);
    sy = IMUQ_SINF(0.5f * e.yaw);
    /* q = qz(yaw) qy(pitch) qx(roll) */
    q = quat_make(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                  cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy);
    (void)imuq_quat_normalize_f32(q, &q);
    return q;
}

imuq_status_t imuq_quat_to_euler_f32(imuq_quat_f32_t q, imuq_euler_f32_t *out)
{
    imuq_quat_f32_t u;
    imuq_status_t st;
    float a;
    float b;
    float alpha;
    float beta;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    out->roll = 0.0f;
    out->pitch = 0.0f;
    out->yaw = 0.0f;
    st = imuq_quat_normalize_f32(q, &u);
    if (st != IMUQ_OK) {
        return st;
    }
    /* With half angles r, p, y of q = qz(yaw) qy(pitch) qx(roll):
     *   (w + y, z - x) = (cos p + sin p) (cos(y - r), sin(y - r)) = A (cos alpha, sin alpha)
     *   (w - y, z + x) = (cos p - sin p) (cos(y + r), sin(y + r)) = B (cos beta,  sin beta)
     * so yaw = alpha + beta, roll = beta - alpha and pitch = atan2(A^2 - B^2, 2 A B).
     * Every quantity comes from sums of components, not from asin near 1, so the pitch is
     * accurate up to +/-90 deg, and the rotation rebuilt from the angles differs from q by
     * float rounding only, however close to gimbal lock. B -> 0 at pitch +90 deg (only
     * yaw - roll is defined), A -> 0 at -90 deg (only yaw + roll). */
    a = imuq_vec3_norm_f32(vec_make(u.w + u.y, u.z - u.x, 0.0f));
    b = imuq_vec3_norm_f32(vec_make(u.w - u.y, u.z + u.x, 0.0f));
    out->pitch = IMUQ_ATAN2F((a - b) * (a + b), 2.0f * a * b);
    alpha = IMUQ_ATAN2F(u.z - u.x, u.w + u.y);
    beta = IMUQ_ATAN2F(u.z + u.x, u.w - u.y);
    if (b < IMUQ_EULER_LOCK_AB) {
        out->pitch = IMUQ_HALF_PI_F;
        out->yaw = euler_wrap_pi(2.0f * alpha);
        return IMUQ_INFO_GIMBAL_LOCK;
    }
    if (a < IMUQ_EULER_LOCK_AB) {
        out->pitch = -IMUQ_HALF_PI_F;
        out->yaw = euler_wrap_pi(2.0f * beta);
        return IMUQ_INFO_GIMBAL_LOCK;
    }
    out->yaw = euler_wrap_pi(alpha + beta);
    out->roll = euler_wrap_pi(beta - alpha);
    return IMUQ_OK;
}

imuq_status_t imuq_quat_from_gravity_f32(imuq_vec3_f32_t acc, imuq_earth_frame_t frame,
                                        imuq_quat_f32_t *out)
{
    imuq_vec3_f32_t a;
    imuq_euler_f32_t e;
    imuq_status_t st;
    float up;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_quat_identity_f32();
    switch (frame) {
    case IMUQ_EARTH_ENU:
    case IMUQ_EARTH_NWU:
        up = 1.0f;
        break;
    case IMUQ_EARTH_NED:
        up = -1.0f;
        break;
    default:
        return IMUQ_ERR_RANGE;
    }
    st = imuq_vec3_normalize_f32(acc, &a);
    if (st != IMUQ_OK) {
        return st;
    }
    /* Yaw = 0 and R(q) a = up * e_z: with R = Ry(pitch) Rx(roll), the sensor-frame image of
     * e_z is the third row of R, (-sin p, cos p sin r, cos p cos r) = up * a. Adding 0.0f
     * turns -0 into +0 so a level sensor gives roll 0, not -0 or -pi. */
    e.yaw = 0.0f;
    e.roll = euler_wrap_pi(IMUQ_ATAN2F(up * a.y + 0.0f, up * a.z + 0.0f));
    e.pitch = IMUQ_ATAN2F(-up * a.x, imuq_vec3_norm_f32(vec_make(a.y, a.z, 0.0f)));
    *out = imuq_quat_from_euler_f32(e);
    return IMUQ_OK;
}

imuq_status_t imuq_quat_earth_frame_f32(imuq_earth_frame_t from, imuq_earth_frame_t to,
                                        imuq_quat_f32_t *out)
{
    /* q[from][to] with v_to = q (0, v_from) q*. ENU -> NED: half turn about (1, 1, 0)/sqrt2;
     * ENU -> NWU: -90 deg about z; NED -> NWU: half turn about x. The reverse directions are
     * the conjugates. */
    static const float table[3][3][4] = {
        /* from ENU */
        {{1.0f, 0.0f, 0.0f, 0.0f},
         {0.0f, IMUQ_SQRT1_2_F, IMUQ_SQRT1_2_F, 0.0f},
         {IMUQ_SQRT1_2_F, 0.0f, 0.0f, -IMUQ_SQRT1_2_F}},
        /* from NED */
        {{0.0f, -IMUQ_SQRT1_2_F, -IMUQ_SQRT1_2_F, 0.0f},
         {1.0f, 0.0f, 0.0f, 0.0f},
         {0.0f, 1.0f, 0.0f, 0.0f}},
        /* from NWU */
        {{IMUQ_SQRT1_2_F, 0.0f, 0.0f, IMUQ_SQRT1_2_F},
         {0.0f, -1.0f, 0.0f, 0.0f},
         {1.0f, 0.0f, 0.0f, 0.0f}}};
    const unsigned f = (unsigned)from;
    const unsigned t = (unsigned)to;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if ((f > 2U) || (t > 2U)) {
        *out = imuq_quat_identity_f32();
        return IMUQ_ERR_RANGE;
    }
    *out = quat_make(table[f][t][0], table[f][t][1], table[f][t][2], table[f][t][3]);
    return IMUQ_OK;
}
