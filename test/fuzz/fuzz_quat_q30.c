/* libFuzzer target: the integer-only fixed-point quaternion functions (quat_q30.h) and the
 * fixed-point primitives they rest on, on arbitrary int32 inputs (INT32_MIN/MAX, 0, +-1,
 * +-2^30, random patterns, scaled sensor-sized values). UBSan (built in) reports any signed
 * overflow or invalid shift: the header promises no UB for any int32 input.
 * Properties, from the header:
 * - normalize of a non-zero q: IMUQ_OK and | |out| - 2^30 | <= 4 LSB; zero: IMUQ_ERR_DEGENERATE
 *   and the identity; the same fallback for every status function given a zero input;
 * - integrate, from_euler, from_axis_angle, nlerp, slerp, from_two_vectors: unit results
 *   (8 LSB) when IMUQ_OK; from_two_vectors maps the direction of `from` onto `to` (1e-6);
 * - to_mat3 rows unit (16 LSB); Euler and angle_between in their ranges; canonical w >= 0;
 * - rotate by a unit q keeps the length of a vector (components <= 2^28) within 8 LSB.
 *
 * fuzz-needs: imuq_quat_normalize_q30 imuq_quat_mul_q30 imuq_quat_integrate_q30
 * fuzz-needs: imuq_quat_to_mat3_q30 imuq_quat_to_euler_q30 imuq_quat_from_euler_q30
 * fuzz-needs: imuq_quat_from_axis_angle_q30 imuq_quat_angle_between_q29
 * fuzz-needs: imuq_quat_nlerp_q30 imuq_quat_slerp_q30 imuq_quat_from_two_vectors_q30
 * fuzz-needs: imuq_quat_rotate_q30 imuq_quat_canonical_q30
 * fuzz-args: -max_len=2048 */
#include "fuzz_util.h"

#include "imuq/fixed.h"
#include "imuq/quat_q30.h"

#define ONE 1073741824.0
#define PI_Q29 (3.14159265358979 * 536870912.0)

static int32_t rd_i32(fz_cursor_t *c)
{
    uint8_t tag = fz_u8(c);
    if (tag < 48U) {
        static const int32_t edge[12] = {0, 1, -1, INT32_MAX, INT32_MIN, 1 << 30, -(1 << 30),
                                         (1 << 30) + 1, (1 << 30) - 1, 1 << 29, 759250125,
                                         -759250125};
        return edge[tag % 12U];
    }
    if (tag < 112U) {
        uint32_t u = fz_u32(c);
        int32_t v;
        memcpy(&v, &u, sizeof v);
        return v;
    }
    return (int32_t)fz_i16(c) * (int32_t)(1 << (tag % 16U));
}

static imuq_quat_q30_t rd_quat(fz_cursor_t *c)
{
    imuq_quat_q30_t q;
    q.w = rd_i32(c);
    q.x = rd_i32(c);
    q.y = rd_i32(c);
    q.z = rd_i32(c);
    return q;
}

static imuq_vec3_q30_t rd_vec(fz_cursor_t *c)
{
    imuq_vec3_q30_t v;
    v.x = rd_i32(c);
    v.y = rd_i32(c);
    v.z = rd_i32(c);
    return v;
}

static double qn(imuq_quat_q30_t q)
{
    return sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x + (double)q.y * (double)q.y +
                (double)q.z * (double)q.z);
}
static double vn(imuq_vec3_q30_t v)
{
    return sqrt((double)v.x * (double)v.x + (double)v.y * (double)v.y + (double)v.z * (double)v.z);
}
static int q_zero(imuq_quat_q30_t q) { return q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0; }
static int v_zero(imuq_vec3_q30_t v) { return v.x == 0 && v.y == 0 && v.z == 0; }
static int q_ident(imuq_quat_q30_t q) { return q.w == (1 << 30) && q.x == 0 && q.y == 0 && q.z == 0; }
static int q_unit(imuq_quat_q30_t q, double lsb) { return fabs(qn(q) - ONE) <= lsb; }

#define QF "(%ld %ld %ld %ld)"
#define QA(q) (long)(q).w, (long)(q).x, (long)(q).y, (long)(q).z
#define VF "(%ld %ld %ld)"
#define VA(v) (long)(v).x, (long)(v).y, (long)(v).z

/* Status function result: OK and unit, or DEGENERATE and the identity. */
static void check_unit_or_identity(imuq_status_t s, imuq_quat_q30_t out, double lsb,
                                   const char *what)
{
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_DEGENERATE, "%s status %d", what, (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(q_unit(out, lsb), "%s -> " QF ", | |q| - 1 | = %.2f LSB", what, QA(out),
                 fabs(qn(out) - ONE));
    } else {
        FZ_CHECK(q_ident(out), "%s fallback " QF, what, QA(out));
    }
}

static void op_basic(fz_cursor_t *c)
{
    imuq_quat_q30_t a = rd_quat(c);
    imuq_quat_q30_t b = rd_quat(c);
    imuq_q30_t s = rd_i32(c);
    imuq_quat_q30_t out;
    imuq_status_t st = imuq_quat_normalize_q30(a, &out);
    imuq_quat_q30_t k;
    imuq_angle_q29_t ang;
    FZ_CHECK(q_zero(a) ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_OK, "normalize " QF " st %d",
             QA(a), (int)st);
    check_unit_or_identity(st, out, 4.0, "normalize");
    (void)imuq_quat_add_q30(a, b);
    (void)imuq_quat_sub_q30(a, b);
    (void)imuq_quat_scale_q30(a, s);
    (void)imuq_quat_mul_q30(a, b);
    (void)imuq_quat_conj_q30(a);
    (void)imuq_quat_dot_q30(a, b);
    (void)imuq_quat_norm_sq_q30(a);
    k = imuq_quat_canonical_q30(a);
    FZ_CHECK(k.w >= 0, "canonical " QF " -> " QF, QA(a), QA(k));
    ang = imuq_quat_angle_between_q29(a, b);
    FZ_CHECK(ang >= 0 && (double)ang <= PI_Q29 + 64.0, "angle_between " QF " " QF " = %ld",
             QA(a), QA(b), (long)ang);
    if (st == IMUQ_OK) {
        imuq_quat_q30_t ub;
        if (imuq_quat_normalize_q30(b, &ub) == IMUQ_OK) {
            imuq_quat_q30_t p = imuq_quat_mul_q30(out, ub);
            FZ_CHECK(q_unit(p, 16.0), "mul of unit " QF " " QF " -> " QF " (%.1f LSB)", QA(out),
                     QA(ub), QA(p), fabs(qn(p) - ONE));
        }
    }
}

static void op_rotate_integrate(fz_cursor_t *c)
{
    imuq_quat_q30_t q = rd_quat(c);
    imuq_vec3_q30_t v = rd_vec(c);
    imuq_vec3_q25_t w;
    imuq_dt_q32_t dt = fz_u32(c);
    imuq_quat_q30_t u;
    imuq_quat_q30_t out;
    imuq_status_t st;
    w.x = rd_i32(c);
    w.y = rd_i32(c);
    w.z = rd_i32(c);
    (void)imuq_quat_rotate_q30(q, v);
    (void)imuq_quat_rotate_inv_q30(q, v);
    if (imuq_quat_normalize_q30(q, &u) == IMUQ_OK) {
        imuq_vec3_q30_t vs = v;
        imuq_vec3_q30_t r;
        vs.x /= 8;
        vs.y /= 8;
        vs.z /= 8;
        r = imuq_quat_rotate_q30(u, vs);
        FZ_CHECK(fabs(vn(r) - vn(vs)) <= 8.0 + 1e-8 * vn(vs), "rotate " QF " " VF " -> " VF,
                 QA(u), VA(vs), VA(r));
        r = imuq_quat_rotate_inv_q30(u, vs);
        FZ_CHECK(fabs(vn(r) - vn(vs)) <= 8.0 + 1e-8 * vn(vs), "rotate_inv " QF " " VF " -> " VF,
                 QA(u), VA(vs), VA(r));
    }
    st = imuq_quat_integrate_q30(q, w, dt, &out);
    FZ_CHECK(q_zero(q) ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_OK, "integrate " QF " st %d",
             QA(q), (int)st);
    check_unit_or_identity(st, out, 8.0, "integrate");
}

static void op_convert(fz_cursor_t *c)
{
    imuq_quat_q30_t q = rd_quat(c);
    imuq_mat3_q30_t m;
    imuq_euler_q29_t e;
    imuq_vec3_q30_t axis = rd_vec(c);
    imuq_angle_q29_t angle = rd_i32(c);
    imuq_quat_q30_t out;
    imuq_status_t st = imuq_quat_to_mat3_q30(q, &m);
    unsigned r;
    FZ_CHECK(q_zero(q) ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_OK, "to_mat3 st %d", (int)st);
    for (r = 0; r < 3U; ++r) {
        double n = sqrt((double)m.m[3 * r] * (double)m.m[3 * r] +
                        (double)m.m[3 * r + 1] * (double)m.m[3 * r + 1] +
                        (double)m.m[3 * r + 2] * (double)m.m[3 * r + 2]);
        FZ_CHECK(fabs(n - ONE) <= 16.0, "to_mat3 " QF " row %u norm error %.1f LSB", QA(q), r,
                 fabs(n - ONE));
    }
    st = imuq_quat_to_euler_q30(q, &e);
    FZ_CHECK(st == IMUQ_OK || st == IMUQ_INFO_GIMBAL_LOCK || st == IMUQ_ERR_DEGENERATE,
             "to_euler st %d", (int)st);
    FZ_CHECK(fabs((double)e.roll) <= PI_Q29 + 64.0 && fabs((double)e.pitch) <= PI_Q29 / 2.0 + 64.0 &&
                 fabs((double)e.yaw) <= PI_Q29 + 64.0,
             "to_euler " QF " -> (%ld %ld %ld)", QA(q), (long)e.roll, (long)e.pitch, (long)e.yaw);
    out = imuq_quat_from_euler_q30(e);
    FZ_CHECK(q_unit(out, 8.0), "from_euler -> " QF, QA(out));
    e.roll = rd_i32(c);
    e.pitch = rd_i32(c);
    e.yaw = rd_i32(c);
    out = imuq_quat_from_euler_q30(e);
    FZ_CHECK(q_unit(out, 8.0), "from_euler (%ld %ld %ld) -> " QF " (%.1f LSB)", (long)e.roll,
             (long)e.pitch, (long)e.yaw, QA(out), fabs(qn(out) - ONE));
    st = imuq_quat_from_axis_angle_q30(axis, angle, &out);
    FZ_CHECK(v_zero(axis) ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_OK, "from_axis_angle st %d",
             (int)st);
    check_unit_or_identity(st, out, 8.0, "from_axis_angle");
}

static void op_interp(fz_cursor_t *c)
{
    imuq_quat_q30_t a = rd_quat(c);
    imuq_quat_q30_t b = rd_quat(c);
    imuq_q30_t t = rd_i32(c);
    imuq_vec3_q30_t from = rd_vec(c);
    imuq_vec3_q30_t to = rd_vec(c);
    imuq_quat_q30_t out;
    imuq_status_t st = imuq_quat_nlerp_q30(a, b, t, &out);
    check_unit_or_identity(st, out, 8.0, "nlerp");
    st = imuq_quat_slerp_q30(a, b, t, &out);
    FZ_CHECK((q_zero(a) || q_zero(b)) ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_OK, "slerp st %d",
             (int)st);
    check_unit_or_identity(st, out, 8.0, "slerp");
    st = imuq_quat_from_two_vectors_q30(from, to, &out);
    FZ_CHECK((v_zero(from) || v_zero(to)) ? st == IMUQ_ERR_DEGENERATE : st == IMUQ_OK,
             "from_two_vectors " VF " " VF " st %d", VA(from), VA(to), (int)st);
    check_unit_or_identity(st, out, 8.0, "from_two_vectors");
    if (st == IMUQ_OK) {
        /* R(out) from / |from| == to / |to|, evaluated in double. */
        double w = (double)out.w / ONE, x = (double)out.x / ONE, y = (double)out.y / ONE,
               z = (double)out.z / ONE;
        double f[3] = {(double)from.x / vn(from), (double)from.y / vn(from), (double)from.z / vn(from)};
        double g[3] = {(double)to.x / vn(to), (double)to.y / vn(to), (double)to.z / vn(to)};
        double rr[3];
        double d;
        rr[0] = (1 - 2 * (y * y + z * z)) * f[0] + 2 * (x * y - w * z) * f[1] + 2 * (x * z + w * y) * f[2];
        rr[1] = 2 * (x * y + w * z) * f[0] + (1 - 2 * (x * x + z * z)) * f[1] + 2 * (y * z - w * x) * f[2];
        rr[2] = 2 * (x * z - w * y) * f[0] + 2 * (y * z + w * x) * f[1] + (1 - 2 * (x * x + y * y)) * f[2];
        d = sqrt((rr[0] - g[0]) * (rr[0] - g[0]) + (rr[1] - g[1]) * (rr[1] - g[1]) +
                 (rr[2] - g[2]) * (rr[2] - g[2]));
        FZ_CHECK(d <= 1e-6, "from_two_vectors " VF " " VF " -> " QF " misses by %g", VA(from),
                 VA(to), QA(out), d);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    while (fz_more(&c)) {
        switch (fz_u8(&c) % 4U) {
        case 0: op_basic(&c); break;
        case 1: op_rotate_integrate(&c); break;
        case 2: op_convert(&c); break;
        default: op_interp(&c); break;
        }
    }
    return 0;
}
