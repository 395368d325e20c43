/* quat_f32: float32 quaternion algebra. Conventions: see include/imuq/conventions.h
 * (w, x, y, z; Hamilton; q maps sensor to earth). No double anywhere: every literal has `f`
 * and every math function goes through imuq_math.h. */
#include "imuq/quat_f32.h"

#include <float.h>
#include <stddef.h>

#include "imuq_math.h"
#include "imuq_f32_util.h"

/* Squared norms inside this band are used directly; outside it the components are scaled by
 * the largest magnitude first (no underflow to zero, no overflow to Inf). */
#define IMUQ_Q_N2_LO 1e-30f
#define IMUQ_Q_N2_HI 1e30f
/* Below this angle (rad) sin(a)/a is replaced by its Taylor polynomial 1 - a^2/6: the first
 * omitted term, a^4/120, is < 1e-18, far below float resolution. */
#define IMUQ_Q_SMALL_ANGLE 1e-4f

static float max4(float a, float b, float c, float d)
{
    float m = a;
    if (b > m) {
        m = b;
    }
    if (c > m) {
        m = c;
    }
    if (d > m) {
        m = d;
    }
    return m;
}

/* sin(a)/a for a >= 0, accurate at 0. */
static float sinc(float a)
{
    if (a < IMUQ_Q_SMALL_ANGLE) {
        return 1.0f - a * a * (1.0f / 6.0f);
    }
    return IMUQ_SINF(a) / a;
}

imuq_quat_f32_t imuq_quat_identity_f32(void)
{
    return quat_make(1.0f, 0.0f, 0.0f, 0.0f);
}

imuq_quat_f32_t imuq_quat_add_f32(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return quat_make(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
}

imuq_quat_f32_t imuq_quat_scale_f32(imuq_quat_f32_t q, float s)
{
    return quat_make(q.w * s, q.x * s, q.y * s, q.z * s);
}

imuq_quat_f32_t imuq_quat_mul_f32(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return quat_make(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                     a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                     a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                     a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}

imuq_quat_f32_t imuq_quat_conj_f32(imuq_quat_f32_t q)
{
    return quat_make(q.w, -q.x, -q.y, -q.z);
}

float imuq_quat_dot_f32(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

float imuq_quat_norm_sq_f32(imuq_quat_f32_t q)
{
    return imuq_quat_dot_f32(q, q);
}

bool imuq_quat_is_finite_f32(imuq_quat_f32_t q)
{
    return IMUQ_ISFINITE(q.w) && IMUQ_ISFINITE(q.x) && IMUQ_ISFINITE(q.y) && IMUQ_ISFINITE(q.z);
}

float imuq_quat_norm_f32(imuq_quat_f32_t q)
{
    const float n2 = imuq_quat_norm_sq_f32(q);
    float k;
    float k_inv;
    if ((n2 >= IMUQ_Q_N2_LO) && (n2 <= IMUQ_Q_N2_HI)) {
        return IMUQ_SQRTF(n2);
    }
    if (!imuq_quat_is_finite_f32(q)) {
        /* NaN if any component is NaN, else +Inf */
        return IMUQ_FABSF(q.w) + IMUQ_FABSF(q.x) + IMUQ_FABSF(q.y) + IMUQ_FABSF(q.z);
    }
    /* Rescale by a power of two (exact, unlike dividing by the largest component): the norm
     * keeps the rounding of the unscaled path. */
    if (n2 > IMUQ_Q_N2_HI) {
        k = IMUQ_NORM_DOWN;
        k_inv = IMUQ_NORM_DOWN_INV;
    } else {
        k = IMUQ_NORM_UP;
        k_inv = IMUQ_NORM_UP_INV;
    }
    return IMUQ_SQRTF(imuq_quat_norm_sq_f32(quat_make(q.w * k, q.x * k, q.y * k, q.z * k))) *
           k_inv;
}

/* Unit quaternion along q, and |q| = (*scale) * (*rest) as two factors (their product
 * overflows for |q| > FLT_MAX although both are finite); returns the status normalize
 * documents. On error *u is the identity and both factors are 0. */
static imuq_status_t quat_unit2(imuq_quat_f32_t q, imuq_quat_f32_t *u, float *scale, float *rest)
{
    float n2;
    float m;
    float k;
    imuq_quat_f32_t s;
    *scale = 0.0f;
    *rest = 0.0f;
    if (!imuq_quat_is_finite_f32(q)) {
        *u = imuq_quat_identity_f32();
        return IMUQ_ERR_NOT_FINITE;
    }
    n2 = imuq_quat_norm_sq_f32(q);
    if ((n2 >= IMUQ_Q_N2_LO) && (n2 <= IMUQ_Q_N2_HI)) {
        k = IMUQ_SQRTF(n2);
        m = 1.0f;
        s = q;
    } else {
        m = max4(IMUQ_FABSF(q.w), IMUQ_FABSF(q.x), IMUQ_FABSF(q.y), IMUQ_FABSF(q.z));
        if (!(m > 0.0f)) {
            *u = imuq_quat_identity_f32();
            return IMUQ_ERR_DEGENERATE;
        }
        /* Division (not multiplication by 1/m): 1/m overflows for subnormal m. */
        s = quat_make(q.w / m, q.x / m, q.y / m, q.z / m);
        k = IMUQ_SQRTF(imuq_quat_norm_sq_f32(s));
    }
    /* Four divisions rather than one reciprocal and four products: one rounding less, which
     * keeps ||q| - 1| within about 2 float ulps. */
    *u = quat_make(s.w / k, s.x / k, s.y / k, s.z / k);
    *scale = m;
    *rest = k;
    return IMUQ_OK;
}

/* quat_unit2 with |q| as one number (+Inf beyond FLT_MAX, 0 on error). */
static imuq_status_t quat_unit(imuq_quat_f32_t q, imuq_quat_f32_t *u, float *n)
{
    float m;
    float k;
    const imuq_status_t st = quat_unit2(q, u, &m, &k);
    *n = m * k;
    return st;
}

imuq_status_t imuq_quat_normalize_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out)
{
    imuq_quat_f32_t u;
    float n;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = quat_unit(q, &u, &n);
    *out = u;
    return st;
}

imuq_status_t imuq_quat_inverse_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out)
{
    imuq_quat_f32_t u;
    float m;
    float k;
    float n2;
    float inv_n;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_quat_is_finite_f32(q)) {
        *out = imuq_quat_identity_f32();
        return IMUQ_ERR_NOT_FINITE;
    }
    n2 = imuq_quat_norm_sq_f32(q);
    if ((n2 >= IMUQ_Q_N2_LO) && (n2 <= IMUQ_Q_N2_HI)) {
        /* q* / |q|^2 directly: one rounding per component. */
        *out = quat_make(q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2);
        return IMUQ_OK;
    }
    st = quat_unit2(q, &u, &m, &k);
    if (st != IMUQ_OK) {
        *out = u;
        return st;
    }
    /* 1/|q| = (1/k)/m from the two factors of |q| = m k: their product overflows for
     * |q| > FLT_MAX, which would make the inverse exactly 0 instead of subnormal. */
    inv_n = (1.0f / k) / m;
    if (!IMUQ_ISFINITE(inv_n)) {
        /* |q| below 1/FLT_MAX: the inverse is not representable. */
        *out = imuq_quat_identity_f32();
        return IMUQ_ERR_DEGENERATE;
    }
    /* q^-1 = conj(u) / |q| */
    *out = imuq_quat_scale_f32(imuq_quat_conj_f32(u), inv_n);
    return IMUQ_OK;
}

imuq_vec3_f32_t imuq_quat_rotate_f32(imuq_quat_f32_t q, imuq_vec3_f32_t v)
{
    /* v' = v + w t + u x t with t = 2 (u x v), u = (x, y, z): 15 multiplications instead of
     * the 28 of two Hamilton products, equal to q (0, v) q* for unit q. */
    const imuq_vec3_f32_t u = quat_vec(q);
    const imuq_vec3_f32_t t = imuq_vec3_scale_f32(imuq_vec3_cross_f32(u, v), 2.0f);
    const imuq_vec3_f32_t ut = imuq_vec3_cross_f32(u, t);
    return vec_make(v.x + q.w * t.x + ut.x, v.y + q.w * t.y + ut.y, v.z + q.w * t.z + ut.z);
}

imuq_vec3_f32_t imuq_quat_rotate_inv_f32(imuq_quat_f32_t q, imuq_vec3_f32_t v)
{
    return imuq_quat_rotate_f32(imuq_quat_conj_f32(q), v);
}

float imuq_quat_angle_between_f32(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    imuq_quat_f32_t ua = a;
    imuq_quat_f32_t ub = b;
    imuq_quat_f32_t dl;
    imuq_quat_f32_t p;
    float n;
    const float na2 = imuq_quat_norm_sq_f32(a);
    const float nb2 = imuq_quat_norm_sq_f32(b);
    if (!imuq_quat_is_finite_f32(a) || !imuq_quat_is_finite_f32(b)) {
        return 0.0f;
    }
    /* Inputs whose squared norms are far from overflow and underflow are used as they are
     * (a* b = |a| |b| (cos, u sin), the scale cancels in atan2); others are normalised. */
    if (!((na2 >= IMUQ_Q_N2_LO) && (na2 <= IMUQ_Q_N2_HI)) && (quat_unit(a, &ua, &n) != IMUQ_OK)) {
        return 0.0f;
    }
    if (!((nb2 >= IMUQ_Q_N2_LO) && (nb2 <= IMUQ_Q_N2_HI)) && (quat_unit(b, &ub, &n) != IMUQ_OK)) {
        return 0.0f;
    }
    if (imuq_quat_dot_f32(ua, ub) < 0.0f) {
        ub = quat_make(-ub.w, -ub.x, -ub.y, -ub.z); /* q and -q: the same orientation */
    }
    /* a* b = a* (a + d) = |a|^2 + a* d with d = b - a. For nearby a, b the difference d is
     * exact (Sterbenz), so the small vector part comes from products with d and keeps its
     * relative accuracy; a* b multiplied out would cancel terms of size |a| |b| to it. */
    dl = quat_make(ub.w - ua.w, ub.x - ua.x, ub.y - ua.y, ub.z - ua.z);
    p = imuq_quat_mul_f32(imuq_quat_conj_f32(ua), dl);
    /* atan2 of the half-angle sine and cosine: accurate at 0 and at pi, unlike acos(w). */
    return 2.0f * IMUQ_ATAN2F(imuq_vec3_norm_f32(quat_vec(p)),
                              IMUQ_FABSF(imuq_quat_norm_sq_f32(ua) + p.w));
}

imuq_quat_f32_t imuq_quat_canonical_f32(imuq_quat_f32_t q)
{
    float lead = q.w;
    if (!(lead > 0.0f) && !(lead < 0.0f)) {
        lead = q.x;
        if (!(lead > 0.0f) && !(lead < 0.0f)) {
            lead = q.y;
            if (!(lead > 0.0f) && !(lead < 0.0f)) {
                lead = q.z;
            }
        }
    }
    if (lead < 0.0f) {
        return quat_make(-q.w, -q.x, -q.y, -q.z);
    }
    return q;
}

imuq_quat_f32_t imuq_quat_exp_f32(imuq_quat_f32_t q)
{
    const imuq_vec3_f32_t v = quat_vec(q);
    float theta;
    float mag;
    float k;
    if (!imuq_quat_is_finite_f32(q)) {
        return imuq_quat_identity_f32();
    }
    theta = imuq_vec3_norm_f32(v);
    if (!IMUQ_ISFINITE(theta)) {
        return imuq_quat_identity_f32();
    }
    mag = IMUQ_EXPF(q.w);
    if (!IMUQ_ISFINITE(mag)) {
        mag = FLT_MAX; /* e^w beyond float range: saturate the magnitude, never Inf/NaN */
    }
    k = sinc(theta);
    /* (v k) has magnitude |sin theta| <= 1 before the magnitude is applied: no overflow. */
    return quat_make(mag * IMUQ_COSF(theta), mag * (v.x * k), mag * (v.y * k), mag * (v.z * k));
}

imuq_status_t imuq_quat_log_f32(imuq_quat_f32_t q, imuq_quat_f32_t *out)
{
    imuq_quat_f32_t u;
    imuq_vec3_f32_t axis;
    float m;
    float k0;
    float ln;
    float s;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = quat_unit2(q, &u, &m, &k0);
    if (st != IMUQ_OK) {
        *out = quat_make(0.0f, 0.0f, 0.0f, 0.0f);
        return st;
    }
    /* ln|q| = ln(m) + ln(k): finite even where |q| = m k itself exceeds FLT_MAX */
    ln = IMUQ_LOGF(m) + IMUQ_LOGF(k0);
    s = imuq_vec3_norm_f32(quat_vec(u));
    /* The axis comes from q's own vector part (normalised with its own scaling), not from u:
     * where |v| << |w| the components of u are subnormal and have lost most of their digits,
     * which matters near theta = pi (w < 0). */
    if ((s > 0.0f) && (imuq_vec3_normalize_f32(quat_vec(q), &axis) == IMUQ_OK)) {
        const float theta = IMUQ_ATAN2F(s, u.w); /* [0, pi] */
        *out = quat_make(ln, axis.x * theta, axis.y * theta, axis.z * theta);
    } else if (u.w < 0.0f) {
        /* q = -|q|: a half turn whose axis is undefined; the x axis is chosen. */
        *out = quat_make(ln, IMUQ_PI_F, 0.0f, 0.0f);
    } else {
        *out = quat_make(ln, 0.0f, 0.0f, 0.0f);
    }
    return IMUQ_OK;
}

imuq_quat_f32_t imuq_quat_from_rotvec_f32(imuq_vec3_f32_t rv)
{
    float theta;
    float half;
    float k;
    imuq_quat_f32_t q;
    if (!imuq_vec3_is_finite_f32(rv)) {
        return imuq_quat_identity_f32();
    }
    theta = imuq_vec3_norm_f32(rv);
    if (!IMUQ_ISFINITE(theta)) {
        return imuq_quat_identity_f32();
    }
    half = 0.5f * theta;
    k = 0.5f * sinc(half); /* sin(theta / 2) / theta */
    q = quat_make(IMUQ_COSF(half), rv.x * k, rv.y * k, rv.z * k);
    (void)imuq_quat_normalize_f32(q, &q);
    return q;
}

imuq_vec3_f32_t imuq_quat_to_rotvec_f32(imuq_quat_f32_t q)
{
    imuq_quat_f32_t u;
    float n;
    float s;
    float k;
    if (quat_unit(q, &u, &n) != IMUQ_OK) {
        return vec_make(0.0f, 0.0f, 0.0f);
    }
    u = imuq_quat_canonical_f32(u);
    s = imuq_vec3_norm_f32(quat_vec(u));
    if (!(s > 0.0f)) {
        return vec_make(0.0f, 0.0f, 0.0f);
    }
    /* angle = 2 atan2(s, w) in [0, pi] since w >= 0; (angle / s) is accurate for tiny s. */
    k = 2.0f * IMUQ_ATAN2F(s, IMUQ_FABSF(u.w)) / s;
    return vec_make(u.x * k, u.y * k, u.z * k);
}

imuq_status_t imuq_quat_integrate_f32(imuq_quat_f32_t q, imuq_vec3_f32_t omega_rad_s, float dt_s,
                                      imuq_quat_f32_t *out)
{
    imuq_quat_f32_t qn;
    imuq_vec3_f32_t rv;
    float n;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = quat_unit(q, &qn, &n);
    if (st != IMUQ_OK) {
        *out = qn; /* identity */
        return st;
    }
    if (!imuq_vec3_is_finite_f32(omega_rad_s) || !IMUQ_ISFINITE(dt_s)) {
        *out = qn;
        return IMUQ_ERR_NOT_FINITE;
    }
    if (dt_s < 0.0f) {
        *out = qn;
        return IMUQ_ERR_RANGE;
    }
    rv = imuq_vec3_scale_f32(omega_rad_s, dt_s);
    if (!imuq_vec3_is_finite_f32(rv) || !IMUQ_ISFINITE(imuq_vec3_norm_f32(rv))) {
        *out = qn; /* omega * dt overflows float: no meaningful rotation */
        return IMUQ_ERR_RANGE;
    }
    /* Body rate: the increment is applied on the right (in the sensor frame). */
    return imuq_quat_normalize_f32(imuq_quat_mul_f32(qn, imuq_quat_from_rotvec_f32(rv)), out);
}

imuq_status_t imuq_quat_from_two_vectors_f32(imuq_vec3_f32_t from, imuq_vec3_f32_t to,
                                             imuq_quat_f32_t *out)
{
    imuq_vec3_f32_t a;
    imuq_vec3_f32_t b;
    imuq_vec3_f32_t h;
    imuq_vec3_f32_t c;
    float cn;
    float co;
    float sn;
    float p;
    float w;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_vec3_normalize_f32(from, &a);
    if (st == IMUQ_OK) {
        st = imuq_vec3_normalize_f32(to, &b);
    }
    if (st != IMUQ_OK) {
        *out = imuq_quat_identity_f32();
        return st;
    }
    /* q ~ (1 + cos t, sin t n) with cos t = a.b / P, sin t n = a x b / P, P = |a| |b| (a and b
     * are unit only to rounding; dividing by P keeps their length errors of ~1e-7 out of the
     * angle, which matters within ~1e-6 rad of antiparallel). The cross product is taken as
     * a x (a + b): near antiparallel a + b is exact (Sterbenz) and small, so a x b keeps its
     * relative accuracy instead of cancelling. For cos t < 0, 1 + cos t is computed as
     * sin^2 t / (1 - cos t), which does not cancel either. */
    h = imuq_vec3_add_f32(a, b);
    c = imuq_vec3_cross_f32(a, h);
    cn = imuq_vec3_norm_f32(c);
    co = imuq_vec3_dot_f32(a, b);
    p = IMUQ_SQRTF(imuq_vec3_norm_sq_f32(a) * imuq_vec3_norm_sq_f32(b));
    if (!(cn > 0.0f)) {
        if (co > 0.0f) {
            *out = imuq_quat_identity_f32(); /* parallel */
            return IMUQ_OK;
        }
        /* Exactly antiparallel: a half turn about the axis perpendicular to a that lies in
         * the plane of a and the basis axis in which a is smallest (deterministic). */
        {
            const float ax = IMUQ_FABSF(a.x);
            const float ay = IMUQ_FABSF(a.y);
            const float az = IMUQ_FABSF(a.z);
            imuq_vec3_f32_t e;
            if ((ax <= ay) && (ax <= az)) {
                e = vec_make(1.0f, 0.0f, 0.0f);
            } else if (ay <= az) {
                e = vec_make(0.0f, 1.0f, 0.0f);
            } else {
                e = vec_make(0.0f, 0.0f, 1.0f);
            }
            /* (a x e) x a = e |a|^2 - a (a . e): e with its part along a removed */
            (void)imuq_vec3_normalize_f32(imuq_vec3_cross_f32(imuq_vec3_cross_f32(a, e), a), &c);
        }
        *out = quat_make(0.0f, c.x, c.y, c.z);
        return IMUQ_OK;
    }
    co = co / p;
    sn = cn / p;
    if (co >= 0.0f) {
        w = 1.0f + co;
    } else {
        w = (sn * sn) / (1.0f - co);
    }
    return imuq_quat_normalize_f32(quat_make(w, c.x / p, c.y / p, c.z / p), out);
}
