/* dualquat_f32: unit dual quaternions for rigid transforms (float32). Conventions: see
 * include/imuq/dualquat_f32.h and docs/dual-quaternions.md. No double anywhere. */
#include "imuq/dualquat_f32.h"

#include <stddef.h>

#include "imuq/convert_f32.h"
#include "imuq_math.h"
#include "imuq_f32_util.h"

/* |q_r| below this counts as a zero real part: q_d / |q_r| could overflow and the rotation
 * is undefined. */
#define IMUQ_DQ_MIN_REAL 1e-30f
/* Below this rotation angle (rad) to_screw reports a pure translation: the screw axis lies
 * ~|t| / angle away and its direction is noise. */
#define IMUQ_DQ_SCREW_MIN_ANGLE 1e-6f
/* Below this argument sin(a) / a is replaced by 1 - a^2 / 6 (error a^4 / 120 < 1e-18). */
#define IMUQ_DQ_SMALL_ANGLE 1e-4f
/* transform_point uses the real part as it is when |q_r|^2 lies in this band, and projects
 * the dual quaternion to unit first otherwise (keeps n2 |p| away from overflow). */
#define IMUQ_DQ_FAST_N2_LO 1e-4f
#define IMUQ_DQ_FAST_N2_HI 1e4f
/* normalize: at most this many projections of q_d off q_r, stopping once the part left along
 * q_r is below IMUQ_DQ_PROJ_DONE times the largest component of q_d. */
#define IMUQ_DQ_MAX_PROJECTIONS 6U
#define IMUQ_DQ_PROJ_DONE 1e-10f
/* Tolerance on the last row (0, 0, 0, 1) of a homogeneous matrix. */
#define IMUQ_DQ_MAT4_ROW_TOL 1e-5f

static imuq_dualquat_f32_t dq_make(imuq_quat_f32_t r, imuq_quat_f32_t d)
{
    imuq_dualquat_f32_t q;
    q.real = r;
    q.dual = d;
    return q;
}

static float max4_abs(imuq_quat_f32_t q)
{
    float m = IMUQ_FABSF(q.w);
    if (IMUQ_FABSF(q.x) > m) {
        m = IMUQ_FABSF(q.x);
    }
    if (IMUQ_FABSF(q.y) > m) {
        m = IMUQ_FABSF(q.y);
    }
    if (IMUQ_FABSF(q.z) > m) {
        m = IMUQ_FABSF(q.z);
    }
    return m;
}

/* max(m, |v.x|, |v.y|, |v.z|) */
static float max3_abs(float m, imuq_vec3_f32_t v)
{
    float r = m;
    if (IMUQ_FABSF(v.x) > r) {
        r = IMUQ_FABSF(v.x);
    }
    if (IMUQ_FABSF(v.y) > r) {
        r = IMUQ_FABSF(v.y);
    }
    if (IMUQ_FABSF(v.z) > r) {
        r = IMUQ_FABSF(v.z);
    }
    return r;
}

static imuq_dualquat_f32_t dq_scale(imuq_dualquat_f32_t q, float s)
{
    return dq_make(imuq_quat_scale_f32(q.real, s), imuq_quat_scale_f32(q.dual, s));
}

static imuq_vec3_f32_t vec_zero(void)
{
    return vec_make(0.0f, 0.0f, 0.0f);
}

static imuq_screw_f32_t screw_identity(void)
{
    imuq_screw_f32_t s;
    s.axis = vec_make(1.0f, 0.0f, 0.0f);
    s.moment = vec_zero();
    s.angle_rad = 0.0f;
    s.disp = 0.0f;
    return s;
}

/* sin(a) / a for a >= 0, accurate at 0. */
static float dq_sinc(float a)
{
    if (a < IMUQ_DQ_SMALL_ANGLE) {
        return 1.0f - a * a * (1.0f / 6.0f);
    }
    return IMUQ_SINF(a) / a;
}

/* t = 2 q_d q_r* (vector part) = 2 (w_r v_d - w_d v_r + v_r x v_d), unit dq assumed. */
static imuq_vec3_f32_t dq_trans(imuq_dualquat_f32_t q)
{
    const imuq_vec3_f32_t vr = quat_vec(q.real);
    const imuq_vec3_f32_t vd = quat_vec(q.dual);
    const imuq_vec3_f32_t c = imuq_vec3_cross_f32(vr, vd);
    return vec_make(2.0f * (q.real.w * vd.x - q.dual.w * vr.x + c.x),
                    2.0f * (q.real.w * vd.y - q.dual.w * vr.y + c.y),
                    2.0f * (q.real.w * vd.z - q.dual.w * vr.z + c.z));
}

/* q_d = 1/2 (0, t) (x) q_r */
static imuq_quat_f32_t dual_of(imuq_quat_f32_t r, imuq_vec3_f32_t t)
{
    return imuq_quat_scale_f32(imuq_quat_mul_f32(quat_make(0.0f, t.x, t.y, t.z), r), 0.5f);
}

bool imuq_dualquat_is_finite_f32(imuq_dualquat_f32_t q)
{
    return imuq_quat_is_finite_f32(q.real) && imuq_quat_is_finite_f32(q.dual);
}

imuq_dualquat_f32_t imuq_dualquat_identity_f32(void)
{
    return dq_make(imuq_quat_identity_f32(), quat_make(0.0f, 0.0f, 0.0f, 0.0f));
}

imuq_status_t imuq_dualquat_normalize_f32(imuq_dualquat_f32_t q, imuq_dualquat_f32_t *out)
{
    imuq_dualquat_f32_t v = q;
    float n;
    imuq_quat_f32_t r;
    imuq_quat_f32_t d;
    unsigned pass;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_dualquat_is_finite_f32(q)) {
        *out = imuq_dualquat_identity_f32();
        return IMUQ_ERR_NOT_FINITE;
    }
    n = imuq_quat_norm_f32(v.real);
    if (!IMUQ_ISFINITE(n)) {
        /* components near FLT_MAX: |q_r| (at most 2 FLT_MAX) overflows, and q_d / Inf would
         * silently drop the translation. q / |q| does not change when q is scaled, so scale
         * by 1/4 (exact; |q_r| is then at most FLT_MAX / 2). */
        v = dq_scale(v, 0.25f);
        n = imuq_quat_norm_f32(v.real);
    }
    if (!(n > IMUQ_DQ_MIN_REAL)) {
        *out = imuq_dualquat_identity_f32();
        return IMUQ_ERR_DEGENERATE;
    }
    /* q / |q| with the dual-number norm |q| = n + eps (r . d) / n:
     * (r + eps d) / (n + eps s) = r / n + eps (d / n - r s / n^2), i.e. divide both parts by n
     * and remove from d / n its component along r / n. */
    (void)imuq_quat_normalize_f32(v.real, &r);
    d = quat_make(v.dual.w / n, v.dual.x / n, v.dual.y / n, v.dual.z / n);
    if (!imuq_quat_is_finite_f32(d)) {
        *out = imuq_dualquat_identity_f32(); /* dual part beyond float range after scaling */
        return IMUQ_ERR_RANGE;
    }
    /* Each projection pass leaves about eps |d| along r, so a dual part that lies almost
     * along r (|d_perp| << |d|, e.g. non-unit input) needs several: repeat until what is left
     * along r is negligible (2 passes for ordinary input, at most 6 for |d| / |d_perp| up to
     * the float range). */
    for (pass = 0U; pass < IMUQ_DQ_MAX_PROJECTIONS; ++pass) {
        const float dot = imuq_quat_dot_f32(r, d);
        const float dmax = max4_abs(d);
        if ((pass >= 2U) && !(IMUQ_FABSF(dot) > (IMUQ_DQ_PROJ_DONE * dmax))) {
            break;
        }
        d = imuq_quat_add_f32(d, imuq_quat_scale_f32(r, -dot));
    }
    if (!imuq_quat_is_finite_f32(d)) {
        *out = imuq_dualquat_identity_f32(); /* |q_d| / |q_r| beyond FLT_MAX */
        return IMUQ_ERR_RANGE;
    }
    *out = dq_make(r, d);
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_from_rot_trans_f32(imuq_quat_f32_t rot, imuq_vec3_f32_t t,
                                               imuq_dualquat_f32_t *out)
{
    imuq_quat_f32_t r;
    imuq_quat_f32_t d;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_dualquat_identity_f32();
    if (!imuq_vec3_is_finite_f32(t)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    st = imuq_quat_normalize_f32(rot, &r);
    if (st != IMUQ_OK) {
        return st;
    }
    d = dual_of(r, t);
    if (!imuq_quat_is_finite_f32(d)) {
        return IMUQ_ERR_RANGE; /* |t| near FLT_MAX: the dual part overflows */
    }
    *out = dq_make(r, d);
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_from_translation_f32(imuq_vec3_f32_t t, imuq_dualquat_f32_t *out)
{
    return imuq_dualquat_from_rot_trans_f32(imuq_quat_identity_f32(), t, out);
}

imuq_status_t imuq_dualquat_from_rotation_f32(imuq_quat_f32_t rot, imuq_dualquat_f32_t *out)
{
    return imuq_dualquat_from_rot_trans_f32(rot, vec_zero(), out);
}

imuq_status_t imuq_dualquat_from_mat34_f32(const imuq_mat34_f32_t *m, imuq_dualquat_f32_t *out)
{
    imuq_mat3_f32_t r;
    imuq_quat_f32_t q;
    imuq_status_t st;
    size_t row;
    float rmax;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_dualquat_identity_f32();
    if (m == NULL) {
        return IMUQ_ERR_NULL;
    }
    for (row = 0U; row < 12U; ++row) {
        if (!IMUQ_ISFINITE(m->m[row])) {
            return IMUQ_ERR_NOT_FINITE;
        }
    }
    rmax = 0.0f;
    for (row = 0U; row < 3U; ++row) {
        r.m[3U * row] = m->m[4U * row];
        r.m[(3U * row) + 1U] = m->m[(4U * row) + 1U];
        r.m[(3U * row) + 2U] = m->m[(4U * row) + 2U];
        rmax = max3_abs(rmax, vec_make(r.m[3U * row], r.m[(3U * row) + 1U], r.m[(3U * row) + 2U]));
    }
    if (!(rmax > IMUQ_DQ_MIN_REAL)) {
        return IMUQ_ERR_DEGENERATE; /* (near-)zero R holds no rotation (Shepperd would say I) */
    }
    /* imuq_quat_from_mat3_f32 divides R by its RMS row norm: s R (s > 0, e.g. a matrix with a
     * unit scale factor) gives the quaternion of R. */
    st = imuq_quat_from_mat3_f32(&r, &q);
    if (st != IMUQ_OK) {
        return st;
    }
    return imuq_dualquat_from_rot_trans_f32(q, vec_make(m->m[3], m->m[7], m->m[11]), out);
}

imuq_status_t imuq_dualquat_from_mat4_f32(const imuq_mat4_f32_t *m, imuq_dualquat_f32_t *out)
{
    imuq_mat34_f32_t top;
    unsigned i;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_dualquat_identity_f32();
    if (m == NULL) {
        return IMUQ_ERR_NULL;
    }
    for (i = 0U; i < 16U; ++i) {
        if (!IMUQ_ISFINITE(m->m[i])) {
            return IMUQ_ERR_NOT_FINITE;
        }
    }
    if ((IMUQ_FABSF(m->m[12]) > IMUQ_DQ_MAT4_ROW_TOL) ||
        (IMUQ_FABSF(m->m[13]) > IMUQ_DQ_MAT4_ROW_TOL) ||
        (IMUQ_FABSF(m->m[14]) > IMUQ_DQ_MAT4_ROW_TOL) ||
        (IMUQ_FABSF(m->m[15] - 1.0f) > IMUQ_DQ_MAT4_ROW_TOL)) {
        return IMUQ_ERR_RANGE; /* projective or scaled: not a rigid transform */
    }
    for (i = 0U; i < 12U; ++i) {
        top.m[i] = m->m[i];
    }
    return imuq_dualquat_from_mat34_f32(&top, out);
}

imuq_status_t imuq_screw_from_point_pitch_f32(imuq_vec3_f32_t axis, imuq_vec3_f32_t point,
                                              float angle_rad, float pitch,
                                              imuq_screw_f32_t *out)
{
    imuq_vec3_f32_t l;
    imuq_screw_f32_t s;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = screw_identity();
    if (!imuq_vec3_is_finite_f32(point) || !IMUQ_ISFINITE(angle_rad) || !IMUQ_ISFINITE(pitch)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    st = imuq_vec3_normalize_f32(axis, &l);
    if (st != IMUQ_OK) {
        return st;
    }
    s.axis = l;
    s.moment = imuq_vec3_cross_f32(point, l);
    s.angle_rad = angle_rad;
    s.disp = pitch * angle_rad;
    if (!imuq_vec3_is_finite_f32(s.moment) || !IMUQ_ISFINITE(s.disp)) {
        return IMUQ_ERR_RANGE; /* point or pitch * angle near FLT_MAX overflowed */
    }
    *out = s;
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_from_screw_f32(const imuq_screw_f32_t *s, imuq_dualquat_f32_t *out)
{
    imuq_vec3_f32_t l;
    imuq_vec3_f32_t m;
    imuq_status_t st;
    float c;
    float sn;
    float hd;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_dualquat_identity_f32();
    if (s == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_vec3_is_finite_f32(s->moment) || !IMUQ_ISFINITE(s->angle_rad) ||
        !IMUQ_ISFINITE(s->disp)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    st = imuq_vec3_normalize_f32(s->axis, &l);
    if (st != IMUQ_OK) {
        return st;
    }
    /* a Pluecker line has l . m = 0 */
    m = imuq_vec3_sub_f32(s->moment, imuq_vec3_scale_f32(l, imuq_vec3_dot_f32(s->moment, l)));
    c = IMUQ_COSF(0.5f * s->angle_rad);
    sn = IMUQ_SINF(0.5f * s->angle_rad);
    hd = 0.5f * s->disp;
    /* cos(T/2) + sin(T/2) L, T = angle + eps disp, L = l + eps m:
     * real = (c, sn l), dual = (-hd sn, hd c l + sn m) */
    out->real = quat_make(c, sn * l.x, sn * l.y, sn * l.z);
    out->dual = quat_make(-hd * sn, hd * c * l.x + sn * m.x, hd * c * l.y + sn * m.y,
                          hd * c * l.z + sn * m.z);
    if (!imuq_dualquat_is_finite_f32(*out)) {
        *out = imuq_dualquat_identity_f32(); /* moment or disp near FLT_MAX overflowed */
        return IMUQ_ERR_RANGE;
    }
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_to_rot_trans_f32(imuq_dualquat_f32_t dq, imuq_quat_f32_t *rot,
                                             imuq_vec3_f32_t *t)
{
    imuq_dualquat_f32_t u;
    imuq_status_t st = imuq_dualquat_normalize_f32(dq, &u); /* identity on error */
    imuq_vec3_f32_t tr = vec_zero();
    if (st == IMUQ_OK) {
        tr = dq_trans(u);
        if (!imuq_vec3_is_finite_f32(tr)) {
            u = imuq_dualquat_identity_f32(); /* |t| beyond FLT_MAX */
            tr = vec_zero();
            st = IMUQ_ERR_RANGE;
        }
    }
    if (rot != NULL) {
        *rot = u.real;
    }
    if (t != NULL) {
        *t = tr;
    }
    return st;
}

imuq_vec3_f32_t imuq_dualquat_translation_f32(imuq_dualquat_f32_t dq)
{
    return dq_trans(dq);
}

imuq_status_t imuq_dualquat_to_mat34_f32(imuq_dualquat_f32_t dq, imuq_mat34_f32_t *out)
{
    imuq_quat_f32_t r;
    imuq_vec3_f32_t t;
    imuq_mat3_f32_t m;
    imuq_status_t st;
    size_t row;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_dualquat_to_rot_trans_f32(dq, &r, &t);
    m = imuq_quat_to_mat3_f32(r);
    for (row = 0U; row < 3U; ++row) {
        out->m[4U * row] = m.m[3U * row];
        out->m[(4U * row) + 1U] = m.m[(3U * row) + 1U];
        out->m[(4U * row) + 2U] = m.m[(3U * row) + 2U];
    }
    out->m[3] = t.x;
    out->m[7] = t.y;
    out->m[11] = t.z;
    return st;
}

imuq_status_t imuq_dualquat_to_mat4_f32(imuq_dualquat_f32_t dq, imuq_mat4_f32_t *out)
{
    imuq_mat34_f32_t top;
    imuq_status_t st;
    unsigned i;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    st = imuq_dualquat_to_mat34_f32(dq, &top);
    for (i = 0U; i < 12U; ++i) {
        out->m[i] = top.m[i];
    }
    out->m[12] = 0.0f;
    out->m[13] = 0.0f;
    out->m[14] = 0.0f;
    out->m[15] = 1.0f;
    return st;
}

imuq_status_t imuq_dualquat_to_screw_f32(imuq_dualquat_f32_t dq, imuq_screw_f32_t *out)
{
    imuq_dualquat_f32_t u;
    imuq_vec3_f32_t t;
    imuq_vec3_f32_t l;
    imuq_vec3_f32_t tp;
    imuq_vec3_f32_t p;
    imuq_status_t st;
    float s;
    float angle;
    float d;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = screw_identity();
    st = imuq_dualquat_normalize_f32(dq, &u);
    if (st != IMUQ_OK) {
        return st;
    }
    if (u.real.w < 0.0f) {
        u = dq_scale(u, -1.0f); /* angle in [0, pi] */
    }
    t = dq_trans(u);
    if (!imuq_vec3_is_finite_f32(t)) {
        return IMUQ_ERR_RANGE; /* |t| beyond FLT_MAX */
    }
    s = imuq_vec3_norm_f32(quat_vec(u.real));
    angle = 2.0f * IMUQ_ATAN2F(s, u.real.w);
    if (angle < IMUQ_DQ_SCREW_MIN_ANGLE) {
        /* pure translation */
        const float n = imuq_vec3_norm_f32(t);
        if (n > 0.0f) {
            out->axis = vec_make(t.x / n, t.y / n, t.z / n);
            out->disp = n;
        }
        return IMUQ_OK;
    }
    l = vec_make(u.real.x / s, u.real.y / s, u.real.z / s);
    d = imuq_vec3_dot_f32(t, l);
    tp = imuq_vec3_sub_f32(t, imuq_vec3_scale_f32(l, d));
    /* point of the axis closest to the origin: p = 1/2 (t_perp + cot(angle / 2) l x t), with
     * cot(angle / 2) = w_r / |v_r| */
    p = imuq_vec3_scale_f32(
        imuq_vec3_add_f32(tp, imuq_vec3_scale_f32(imuq_vec3_cross_f32(l, t), u.real.w / s)), 0.5f);
    out->axis = l;
    out->moment = imuq_vec3_cross_f32(p, l);
    out->angle_rad = angle;
    out->disp = d;
    if (!imuq_vec3_is_finite_f32(out->moment) || !IMUQ_ISFINITE(d)) {
        *out = screw_identity(); /* translation or axis distance beyond float range */
        return IMUQ_ERR_RANGE;
    }
    return IMUQ_OK;
}

imuq_dualquat_f32_t imuq_dualquat_mul_f32(imuq_dualquat_f32_t a, imuq_dualquat_f32_t b)
{
    return dq_make(imuq_quat_mul_f32(a.real, b.real),
                   imuq_quat_add_f32(imuq_quat_mul_f32(a.real, b.dual),
                                     imuq_quat_mul_f32(a.dual, b.real)));
}

imuq_dualquat_f32_t imuq_dualquat_conj_quat_f32(imuq_dualquat_f32_t q)
{
    return dq_make(imuq_quat_conj_f32(q.real), imuq_quat_conj_f32(q.dual));
}

imuq_dualquat_f32_t imuq_dualquat_conj_dual_f32(imuq_dualquat_f32_t q)
{
    return dq_make(q.real, imuq_quat_scale_f32(q.dual, -1.0f));
}

imuq_dualquat_f32_t imuq_dualquat_conj_full_f32(imuq_dualquat_f32_t q)
{
    return dq_make(imuq_quat_conj_f32(q.real), imuq_quat_scale_f32(imuq_quat_conj_f32(q.dual), -1.0f));
}

imuq_status_t imuq_dualquat_inverse_f32(imuq_dualquat_f32_t q, imuq_dualquat_f32_t *out)
{
    imuq_quat_f32_t ri;
    imuq_quat_f32_t d;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_dualquat_identity_f32();
    if (!imuq_dualquat_is_finite_f32(q)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    if (!(imuq_quat_norm_f32(q.real) > IMUQ_DQ_MIN_REAL)) {
        return IMUQ_ERR_DEGENERATE;
    }
    st = imuq_quat_inverse_f32(q.real, &ri);
    if (st != IMUQ_OK) {
        return st;
    }
    if (!(imuq_quat_norm_f32(ri) > IMUQ_DQ_MIN_REAL)) {
        return IMUQ_ERR_RANGE; /* |q_r| >= 1e30: the inverse's real part underflows to ~0 */
    }
    /* (r + eps d)^-1 = r^-1 - eps r^-1 d r^-1 */
    d = imuq_quat_scale_f32(imuq_quat_mul_f32(imuq_quat_mul_f32(ri, q.dual), ri), -1.0f);
    if (!imuq_quat_is_finite_f32(d)) {
        return IMUQ_ERR_RANGE; /* the inverse's dual part overflows float */
    }
    *out = dq_make(ri, d);
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_norm_f32(imuq_dualquat_f32_t q, imuq_dualnum_f32_t *out)
{
    float n;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    out->real = 0.0f;
    out->dual = 0.0f;
    if (!imuq_dualquat_is_finite_f32(q)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    n = imuq_quat_norm_f32(q.real);
    if (!(n > IMUQ_DQ_MIN_REAL)) {
        return IMUQ_ERR_DEGENERATE;
    }
    /* (r . d) / n, written as (r / n) . d so that huge r cannot overflow the dot product */
    const float dual = imuq_quat_dot_f32(imuq_quat_scale_f32(q.real, 1.0f / n), q.dual);
    if (!IMUQ_ISFINITE(n) || !IMUQ_ISFINITE(dual)) {
        return IMUQ_ERR_RANGE; /* |q_r| or the dual part of the norm beyond FLT_MAX */
    }
    out->real = n;
    out->dual = dual;
    return IMUQ_OK;
}

/* R v for r = s u (u unit), inv_n2 = 1 / s^2: the efficient form v + w t + u x t
 * (t = 2 u x v) with its rotation terms, which carry s^2, divided by s^2. */
static imuq_vec3_f32_t rotate_scaled(imuq_quat_f32_t r, float inv_n2, imuq_vec3_f32_t v)
{
    const imuq_vec3_f32_t u = quat_vec(r);
    const imuq_vec3_f32_t t = imuq_vec3_scale_f32(imuq_vec3_cross_f32(u, v), 2.0f);
    const imuq_vec3_f32_t d = imuq_vec3_add_f32(imuq_vec3_scale_f32(t, r.w), imuq_vec3_cross_f32(u, t));
    return imuq_vec3_add_f32(v, imuq_vec3_scale_f32(d, inv_n2));
}

/* Common front of the transforms: the rotation part to use and the translation, scaled for a
 * non-unit real part. */
static imuq_status_t transform_prepare(imuq_dualquat_f32_t dq, imuq_quat_f32_t *r, float *inv_n2,
                                       imuq_vec3_f32_t *t)
{
    float n2;
    imuq_dualquat_f32_t u;
    imuq_status_t st;
    if (!imuq_dualquat_is_finite_f32(dq)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    n2 = imuq_quat_norm_sq_f32(dq.real);
    if ((n2 >= IMUQ_DQ_FAST_N2_LO) && (n2 <= IMUQ_DQ_FAST_N2_HI)) {
        /* For q = s u (u unit) the efficient rotate() gives v + s^2 (R v - v), and 2 q_d q_r*
         * carries s^2 too: both are corrected by 1 / |q_r|^2 below. */
        *inv_n2 = 1.0f / n2;
        *r = dq.real;
        *t = imuq_vec3_scale_f32(dq_trans(dq), *inv_n2);
        return IMUQ_OK;
    }
    st = imuq_dualquat_normalize_f32(dq, &u);
    if (st != IMUQ_OK) {
        return st;
    }
    *inv_n2 = 1.0f;
    *r = u.real;
    *t = dq_trans(u);
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_transform_point_f32(imuq_dualquat_f32_t dq, imuq_vec3_f32_t p,
                                                imuq_vec3_f32_t *out)
{
    imuq_quat_f32_t r;
    imuq_vec3_f32_t t;
    float k;
    imuq_status_t st;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_vec3_is_finite_f32(p)) {
        *out = vec_zero();
        return IMUQ_ERR_NOT_FINITE;
    }
    st = transform_prepare(dq, &r, &k, &t);
    if (st != IMUQ_OK) {
        *out = p;
        return st;
    }
    *out = imuq_vec3_add_f32(rotate_scaled(r, k, p), t);
    if (!imuq_vec3_is_finite_f32(*out) || !imuq_vec3_is_finite_f32(t)) {
        *out = p; /* the transformed point (or t itself) lies beyond float range */
        return IMUQ_ERR_RANGE;
    }
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_transform_dir_f32(imuq_dualquat_f32_t dq, imuq_vec3_f32_t d,
                                              imuq_vec3_f32_t *out)
{
    imuq_quat_f32_t r = dq.real;
    float k = 1.0f;
    float n2;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!imuq_vec3_is_finite_f32(d)) {
        *out = vec_zero();
        return IMUQ_ERR_NOT_FINITE;
    }
    if (!imuq_dualquat_is_finite_f32(dq)) {
        *out = d;
        return IMUQ_ERR_NOT_FINITE;
    }
    /* Only the rotation is used: the dual part (the translation) just has to be finite, so a
     * translation beyond float range is no error here. */
    n2 = imuq_quat_norm_sq_f32(dq.real);
    if ((n2 >= IMUQ_DQ_FAST_N2_LO) && (n2 <= IMUQ_DQ_FAST_N2_HI)) {
        k = 1.0f / n2;
    } else if (imuq_quat_norm_f32(dq.real) > IMUQ_DQ_MIN_REAL) {
        (void)imuq_quat_normalize_f32(dq.real, &r); /* cannot fail: finite, non-zero */
    } else {
        *out = d;
        return IMUQ_ERR_DEGENERATE;
    }
    *out = rotate_scaled(r, k, d);
    if (!imuq_vec3_is_finite_f32(*out)) {
        *out = d; /* |d| near FLT_MAX overflowed inside the rotation */
        return IMUQ_ERR_RANGE;
    }
    return IMUQ_OK;
}

imuq_status_t imuq_dualquat_sclerp_f32(imuq_dualquat_f32_t a, imuq_dualquat_f32_t b, float t,
                                       imuq_dualquat_f32_t *out)
{
    imuq_dualquat_f32_t ua;
    imuq_dualquat_f32_t ub;
    imuq_dualquat_f32_t delta;
    imuq_dualquat_f32_t step;
    imuq_vec3_f32_t tr;
    imuq_vec3_f32_t l;
    imuq_vec3_f32_t tp;
    imuq_vec3_f32_t lxt;
    imuq_vec3_f32_t tt;
    imuq_status_t st;
    float s;
    float h;
    float th;
    float ratio;
    float d;
    float cb;
    float sb;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    *out = imuq_dualquat_identity_f32();
    if (!IMUQ_ISFINITE(t)) {
        return IMUQ_ERR_NOT_FINITE;
    }
    st = imuq_dualquat_normalize_f32(a, &ua);
    if (st == IMUQ_OK) {
        st = imuq_dualquat_normalize_f32(b, &ub);
    }
    if (st != IMUQ_OK) {
        return st;
    }
    if (imuq_quat_dot_f32(ua.real, ub.real) < 0.0f) {
        ub = dq_scale(ub, -1.0f); /* shortest path */
    }
    /* relative motion a* b (unit), rotation half angle h in [0, pi/2] since w >= 0 */
    delta = imuq_dualquat_mul_f32(imuq_dualquat_conj_quat_f32(ua), ub);
    tr = dq_trans(delta);
    s = imuq_vec3_norm_f32(quat_vec(delta.real));
    h = IMUQ_ATAN2F(s, delta.real.w);
    if (s > 0.0f) {
        l = vec_make(delta.real.x / s, delta.real.y / s, delta.real.z / s);
    } else {
        l = vec_make(1.0f, 0.0f, 0.0f); /* no rotation: any axis, its terms vanish below */
    }
    /* delta^t: rotation t*2h about l through the screw axis, plus t * d along it. With
     * d = t_r . l, t_perp = t_r - d l, the translation of delta^t is
     *   t d l + sin(t h)/sin(h) [cos((1 - t) h) t_perp - sin((1 - t) h) (l x t_r)],
     * which needs no point on the axis (that point goes to infinity as h -> 0) and whose
     * ratio sin(t h)/sin(h) = t sinc(t h)/sinc(h) tends to t: at h = 0 it is t * t_r. */
    th = t * h;
    ratio = t * dq_sinc(IMUQ_FABSF(th)) / dq_sinc(h);
    d = imuq_vec3_dot_f32(tr, l);
    tp = imuq_vec3_sub_f32(tr, imuq_vec3_scale_f32(l, d));
    lxt = imuq_vec3_cross_f32(l, tr);
    cb = IMUQ_COSF((1.0f - t) * h);
    sb = IMUQ_SINF((1.0f - t) * h);
    tt = imuq_vec3_add_f32(imuq_vec3_scale_f32(l, t * d),
                           imuq_vec3_scale_f32(imuq_vec3_sub_f32(imuq_vec3_scale_f32(tp, cb),
                                                                 imuq_vec3_scale_f32(lxt, sb)),
                                               ratio));
    step.real = quat_make(IMUQ_COSF(th), IMUQ_SINF(th) * l.x, IMUQ_SINF(th) * l.y,
                          IMUQ_SINF(th) * l.z);
    if (!imuq_vec3_is_finite_f32(tt) || !imuq_vec3_is_finite_f32(tr)) {
        return IMUQ_ERR_RANGE; /* huge translations or |t| extrapolation overflowed */
    }
    step.dual = dual_of(step.real, tt);
    return imuq_dualquat_normalize_f32(imuq_dualquat_mul_f32(ua, step), out);
}

imuq_status_t imuq_dualquat_dlb_f32(const imuq_dualquat_f32_t *poses, const float *weights,
                                    size_t n, imuq_dualquat_f32_t *out)
{
    imuq_dualquat_f32_t pivot;
    imuq_dualquat_f32_t u;
    imuq_dualquat_f32_t sum;
    imuq_status_t st = IMUQ_OK;
    size_t i;
    size_t ip = 0U;
    float wmax = 0.0f;
    if (out == NULL) {
        return IMUQ_ERR_NULL;
    }
    /* *out is written only at the end, after the last read of poses: out may point into
     * poses (alias ok). */
    if ((poses == NULL) || (weights == NULL)) {
        st = IMUQ_ERR_NULL;
    } else if (n == 0U) {
        st = IMUQ_ERR_RANGE;
    } else {
        for (i = 0U; i < n; ++i) {
            if (!IMUQ_ISFINITE(weights[i]) || !imuq_dualquat_is_finite_f32(poses[i])) {
                st = IMUQ_ERR_NOT_FINITE;
                break;
            }
            if (IMUQ_FABSF(weights[i]) > wmax) {
                wmax = IMUQ_FABSF(weights[i]);
                ip = i;
            }
        }
    }
    if (st == IMUQ_OK) {
        st = imuq_dualquat_normalize_f32(poses[ip], &pivot);
    }
    if (st != IMUQ_OK) {
        *out = imuq_dualquat_identity_f32();
        return st;
    }
    if (!(wmax > 0.0f)) {
        *out = imuq_dualquat_identity_f32(); /* all weights zero: no pose to blend */
        return IMUQ_ERR_DEGENERATE;
    }
    sum = dq_scale(imuq_dualquat_identity_f32(), 0.0f);
    for (i = 0U; i < n; ++i) {
        st = imuq_dualquat_normalize_f32(poses[i], &u);
        if (st != IMUQ_OK) {
            *out = imuq_dualquat_identity_f32();
            return st;
        }
        /* The blend is scale-invariant in the weights: w / wmax (|.| <= 1) keeps huge weights
         * from overflowing the sum and denormal ones from vanishing in it. Antipodality:
         * blend every pose on the pivot's side of the 4-sphere. */
        const float wi = weights[i] / wmax;
        const float w = (imuq_quat_dot_f32(u.real, pivot.real) < 0.0f) ? -wi : wi;
        sum.real = imuq_quat_add_f32(sum.real, imuq_quat_scale_f32(u.real, w));
        sum.dual = imuq_quat_add_f32(sum.dual, imuq_quat_scale_f32(u.dual, w));
    }
    if (!imuq_dualquat_is_finite_f32(sum)) {
        *out = imuq_dualquat_identity_f32(); /* translations near FLT_MAX overflowed the sum */
        return IMUQ_ERR_RANGE;
    }
    return imuq_dualquat_normalize_f32(sum, out);
}
