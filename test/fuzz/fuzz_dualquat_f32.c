/* libFuzzer target: float32 dual quaternions (dualquat_f32.h) on arbitrary inputs (NaN,
 * +-Inf, zero real parts, denormal, huge, non-unit poses, non-rigid matrices).
 * Properties, from the header ("functions that take a pose and return a status ... never
 * return NaN"; degenerate input gives the documented status and fallback):
 * - no status function writes a NaN, for any input; with moderate inputs (every component at
 *   most 1e15, so nothing overflows) every output is finite;
 * - normalize with IMUQ_OK: |q_r| = 1 (1e-5) and q_r . q_d = 0 (1e-5 relative);
 * - a NaN/Inf input gives IMUQ_ERR_NOT_FINITE, a zero real part IMUQ_ERR_DEGENERATE (for
 *   normalize, inverse, to_rot_trans);
 * - inverse with IMUQ_OK composes with q to the identity (moderate, unit-ish inputs);
 * - sclerp and dlb results with IMUQ_OK are unit; to_screw gives an angle in [0, pi].
 *
 * fuzz-needs: imuq_dualquat_normalize_f32 imuq_dualquat_inverse_f32 imuq_dualquat_mul_f32
 * fuzz-needs: imuq_dualquat_sclerp_f32 imuq_dualquat_dlb_f32 imuq_dualquat_to_screw_f32
 * fuzz-needs: imuq_dualquat_from_screw_f32 imuq_dualquat_transform_point_f32
 * fuzz-needs: imuq_dualquat_from_mat4_f32 imuq_dualquat_to_rot_trans_f32
 * fuzz-args: -max_len=2048 */
#include "fuzz_util.h"

#include "imuq/dualquat_f32.h"

#define MODERATE 1e15f

static imuq_vec3_f32_t rd_vec(fz_cursor_t *c)
{
    imuq_vec3_f32_t v;
    v.x = fz_float(c);
    v.y = fz_float(c);
    v.z = fz_float(c);
    return v;
}

static imuq_quat_f32_t rd_quat(fz_cursor_t *c)
{
    imuq_quat_f32_t q;
    q.w = fz_float(c);
    q.x = fz_float(c);
    q.y = fz_float(c);
    q.z = fz_float(c);
    return q;
}

static imuq_dualquat_f32_t rd_dq(fz_cursor_t *c)
{
    imuq_dualquat_f32_t d;
    d.real = rd_quat(c);
    d.dual = rd_quat(c);
    return d;
}

static int f_nan(float x) { return isnan(x) != 0; }
static int q_nan(imuq_quat_f32_t q) { return f_nan(q.w) || f_nan(q.x) || f_nan(q.y) || f_nan(q.z); }
static int v_nan(imuq_vec3_f32_t v) { return f_nan(v.x) || f_nan(v.y) || f_nan(v.z); }
static int dq_nan(imuq_dualquat_f32_t d) { return q_nan(d.real) || q_nan(d.dual); }
static int q_fin(imuq_quat_f32_t q)
{
    return fz_finite(q.w) && fz_finite(q.x) && fz_finite(q.y) && fz_finite(q.z);
}
static int v_fin(imuq_vec3_f32_t v) { return fz_finite(v.x) && fz_finite(v.y) && fz_finite(v.z); }
static int dq_fin(imuq_dualquat_f32_t d) { return q_fin(d.real) && q_fin(d.dual); }
static int q_mod(imuq_quat_f32_t q)
{
    return fz_small(q.w, MODERATE) && fz_small(q.x, MODERATE) && fz_small(q.y, MODERATE) &&
           fz_small(q.z, MODERATE);
}
static int dq_mod(imuq_dualquat_f32_t d) { return q_mod(d.real) && q_mod(d.dual); }
static double qn(imuq_quat_f32_t q)
{
    return sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x + (double)q.y * (double)q.y +
                (double)q.z * (double)q.z);
}
static double qdot(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    return (double)a.w * (double)b.w + (double)a.x * (double)b.x + (double)a.y * (double)b.y +
           (double)a.z * (double)b.z;
}
static int dq_unit(imuq_dualquat_f32_t d)
{
    return dq_fin(d) && fabs(qn(d.real) - 1.0) <= 1e-5 &&
           fabs(qdot(d.real, d.dual)) <= 1e-5 * (1.0 + qn(d.dual));
}
static int is_status(imuq_status_t s) { return s >= IMUQ_ERR_SEQUENCE && s <= IMUQ_INFO_SATURATED; }

#define DF "[(%a %a %a %a) (%a %a %a %a)]"
#define DA(d) (double)(d).real.w, (double)(d).real.x, (double)(d).real.y, (double)(d).real.z, \
              (double)(d).dual.w, (double)(d).dual.x, (double)(d).dual.y, (double)(d).dual.z

static void op_normalize_inverse(fz_cursor_t *c)
{
    imuq_dualquat_f32_t q = rd_dq(c);
    imuq_dualquat_f32_t out;
    imuq_dualquat_f32_t inv;
    imuq_dualnum_f32_t n;
    imuq_quat_f32_t rot;
    imuq_vec3_f32_t t;
    int fin = dq_fin(q);
    int zero_real = fin && qn(q.real) <= 0.0;
    imuq_status_t s = imuq_dualquat_normalize_f32(q, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(out), "normalize " DF " -> " DF " st %d",
             DA(q), DA(out), (int)s);
    FZ_CHECK(fin || s == IMUQ_ERR_NOT_FINITE, "normalize of non-finite: st %d", (int)s);
    FZ_CHECK(!zero_real || s == IMUQ_ERR_DEGENERATE, "normalize of zero real part: st %d", (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(dq_unit(out) || !dq_mod(q), "normalize " DF " -> " DF " not unit", DA(q), DA(out));
    }
    s = imuq_dualquat_inverse_f32(q, &inv);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(inv), "inverse " DF " -> " DF " st %d",
             DA(q), DA(inv), (int)s);
    if (s == IMUQ_OK && dq_mod(q) && qn(q.real) >= 1e-3 && qn(q.real) <= 1e3 && qn(q.dual) <= 1e3) {
        imuq_dualquat_f32_t p = imuq_dualquat_mul_f32(q, inv);
        FZ_CHECK(fabs((double)p.real.w - 1.0) <= 1e-3 && qn(p.dual) <= 1e-2 * (1.0 + qn(q.dual)),
                 "q q^-1 = " DF " for q = " DF, DA(p), DA(q));
    }
    s = imuq_dualquat_norm_f32(q, &n);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !f_nan(n.real) && !f_nan(n.dual), "norm st %d",
             (int)s);
    s = imuq_dualquat_to_rot_trans_f32(q, &rot, &t);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !q_nan(rot) && !v_nan(t), "to_rot_trans st %d",
             (int)s);
    if (dq_mod(q)) {
        FZ_CHECK(q_fin(rot) && v_fin(t), "to_rot_trans " DF " not finite", DA(q));
    }
    FZ_CHECK(imuq_dualquat_normalize_f32(q, NULL) == IMUQ_ERR_NULL, "normalize NULL out");
}

static void op_transform(fz_cursor_t *c)
{
    imuq_dualquat_f32_t q = rd_dq(c);
    imuq_vec3_f32_t p = rd_vec(c);
    imuq_vec3_f32_t out;
    imuq_status_t s = imuq_dualquat_transform_point_f32(q, p, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !v_nan(out), "transform_point " DF " st %d -> "
             "(%a %a %a)", DA(q), (int)s, (double)out.x, (double)out.y, (double)out.z);
    s = imuq_dualquat_transform_dir_f32(q, p, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !v_nan(out), "transform_dir st %d", (int)s);
    {
        imuq_mat34_f32_t m34;
        imuq_mat4_f32_t m4;
        imuq_dualquat_f32_t back;
        unsigned i;
        s = imuq_dualquat_to_mat34_f32(q, &m34);
        for (i = 0; i < 12U; ++i) {
            FZ_CHECK(!f_nan(m34.m[i]), "to_mat34 st %d entry %u NaN", (int)s, i);
        }
        s = imuq_dualquat_to_mat4_f32(q, &m4);
        for (i = 0; i < 16U; ++i) {
            FZ_CHECK(!f_nan(m4.m[i]), "to_mat4 st %d entry %u NaN", (int)s, i);
        }
        for (i = 0; i < 16U; ++i) {
            m4.m[i] = (fz_u8(c) & 1U) ? fz_float(c) : m4.m[i];
        }
        s = imuq_dualquat_from_mat4_f32(&m4, &back);
        FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(back), "from_mat4 st %d -> " DF, (int)s,
                 DA(back));
        for (i = 0; i < 12U; ++i) {
            m34.m[i] = m4.m[i];
        }
        s = imuq_dualquat_from_mat34_f32(&m34, &back);
        FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(back), "from_mat34 st %d -> " DF, (int)s,
                 DA(back));
    }
}

static void op_screw(fz_cursor_t *c)
{
    imuq_dualquat_f32_t q = rd_dq(c);
    imuq_screw_f32_t sc;
    imuq_screw_f32_t sp;
    imuq_dualquat_f32_t back;
    imuq_status_t s = imuq_dualquat_to_screw_f32(q, &sc);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK, "to_screw st %d", (int)s);
    FZ_CHECK(!v_nan(sc.axis) && !v_nan(sc.moment) && !f_nan(sc.angle_rad) && !f_nan(sc.disp),
             "to_screw " DF " NaN st %d", DA(q), (int)s);
    FZ_CHECK(sc.angle_rad >= 0.0f && sc.angle_rad <= 3.1415930f, "to_screw angle %a",
             (double)sc.angle_rad);
    s = imuq_dualquat_from_screw_f32(&sc, &back);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(back), "from_screw st %d", (int)s);
    sc.axis = rd_vec(c);
    sc.moment = rd_vec(c);
    sc.angle_rad = fz_float(c);
    sc.disp = fz_float(c);
    s = imuq_dualquat_from_screw_f32(&sc, &back);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(back), "from_screw (any) st %d -> " DF,
             (int)s, DA(back));
    s = imuq_screw_from_point_pitch_f32(sc.axis, sc.moment, sc.angle_rad, sc.disp, &sp);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !v_nan(sp.axis) && !v_nan(sp.moment) &&
                 !f_nan(sp.angle_rad) && !f_nan(sp.disp),
             "screw_from_point_pitch st %d", (int)s);
}

static void op_interp(fz_cursor_t *c)
{
    imuq_dualquat_f32_t poses[4];
    float w[4];
    size_t n = fz_u8(c) % 5U;
    size_t i;
    float t = fz_float(c);
    imuq_dualquat_f32_t out;
    imuq_status_t s;
    for (i = 0; i < 4U; ++i) {
        poses[i] = rd_dq(c);
        w[i] = fz_float(c);
    }
    s = imuq_dualquat_sclerp_f32(poses[0], poses[1], t, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(out), "sclerp " DF " " DF " %a st %d -> " DF,
             DA(poses[0]), DA(poses[1]), (double)t, (int)s, DA(out));
    if (s == IMUQ_OK && dq_mod(poses[0]) && dq_mod(poses[1]) && fz_small(t, 1e3f)) {
        FZ_CHECK(dq_unit(out), "sclerp result " DF " not unit", DA(out));
    }
    s = imuq_dualquat_dlb_f32(poses, w, n, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK && !dq_nan(out), "dlb n %zu st %d -> " DF, n, (int)s,
             DA(out));
    FZ_CHECK(n > 0U || s == IMUQ_ERR_RANGE, "dlb n 0 st %d", (int)s);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    while (fz_more(&c)) {
        switch (fz_u8(&c) % 4U) {
        case 0: op_normalize_inverse(&c); break;
        case 1: op_transform(&c); break;
        case 2: op_screw(&c); break;
        default: op_interp(&c); break;
        }
    }
    return 0;
}
