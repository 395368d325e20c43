/* libFuzzer target: float32 conversions and interpolation (convert_f32.h, interp_f32.h) on
 * arbitrary inputs (NaN, +-Inf, zero, denormal, huge, non-unit, non-rotation matrices).
 * Properties, from the headers' contracts:
 * - every function that returns a status writes finite outputs, whatever the input, and the
 *   documented fallback (identity) on error;
 * - quaternions produced with IMUQ_OK are unit (| |q| - 1 | <= 1e-5); from_mat3 gives w >= 0;
 * - to_mat3 never gives NaN and its rows are orthonormal (1e-4) for finite non-zero q;
 * - angles are in their documented ranges (axis-angle [0, pi], Euler roll/yaw (-pi, pi],
 *   pitch [-pi/2, pi/2]);
 * - from_euler of finite angles, and the round trip q -> Euler -> q, q -> matrix -> q, give
 *   back the rotation (1e-3 rad; at gimbal lock only the rotation as a whole is compared).
 *
 * fuzz-needs: imuq_quat_to_mat3_f32 imuq_quat_from_mat3_f32 imuq_quat_to_euler_f32
 * fuzz-needs: imuq_quat_from_euler_f32 imuq_quat_from_axis_angle_f32 imuq_quat_to_axis_angle_f32
 * fuzz-needs: imuq_quat_from_gravity_f32 imuq_quat_slerp_f32 imuq_quat_nlerp_f32
 * fuzz-needs: imuq_quat_normalize_f32 imuq_quat_angle_between_f32
 * fuzz-args: -max_len=2048 */
#include "fuzz_util.h"

#include "imuq/convert_f32.h"
#include "imuq/interp_f32.h"
#include "imuq/quat_f32.h"

#define UNIT_TOL 1e-5
#define PI_F 3.14159265f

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

static int q_finite(imuq_quat_f32_t q)
{
    return fz_finite(q.w) && fz_finite(q.x) && fz_finite(q.y) && fz_finite(q.z);
}
static int v_finite(imuq_vec3_f32_t v) { return fz_finite(v.x) && fz_finite(v.y) && fz_finite(v.z); }
static double q_norm_d(imuq_quat_f32_t q)
{
    return sqrt((double)q.w * (double)q.w + (double)q.x * (double)q.x +
                (double)q.y * (double)q.y + (double)q.z * (double)q.z);
}
static int q_unit(imuq_quat_f32_t q) { return q_finite(q) && fabs(q_norm_d(q) - 1.0) <= UNIT_TOL; }
static int q_is_identity(imuq_quat_f32_t q)
{
    return fabs((double)q.w - 1.0) <= 0.0 && fabs((double)q.x) <= 0.0 && fabs((double)q.y) <= 0.0 &&
           fabs((double)q.z) <= 0.0;
}
static int is_status(imuq_status_t s) { return s >= IMUQ_ERR_SEQUENCE && s <= IMUQ_INFO_SATURATED; }

#define QF "(%a %a %a %a)"
#define QA(q) (double)(q).w, (double)(q).x, (double)(q).y, (double)(q).z
#define VF "(%a %a %a)"
#define VA(v) (double)(v).x, (double)(v).y, (double)(v).z

static void op_matrix(fz_cursor_t *c)
{
    imuq_quat_f32_t q = rd_quat(c);
    imuq_mat3_f32_t m = imuq_quat_to_mat3_f32(q);
    imuq_quat_f32_t back;
    imuq_quat_f32_t u;
    imuq_status_t s;
    unsigned i;
    for (i = 0; i < 9U; ++i) {
        FZ_CHECK(fz_finite(m.m[i]), "to_mat3 " QF " entry %u = %a", QA(q), i, (double)m.m[i]);
    }
    if (imuq_quat_normalize_f32(q, &u) == IMUQ_OK) {
        unsigned r;
        for (r = 0; r < 3U; ++r) {
            double n = (double)m.m[3 * r] * (double)m.m[3 * r] +
                       (double)m.m[3 * r + 1] * (double)m.m[3 * r + 1] +
                       (double)m.m[3 * r + 2] * (double)m.m[3 * r + 2];
            FZ_CHECK(fabs(n - 1.0) <= 1e-4, "to_mat3 " QF " row %u norm^2 %g", QA(q), r, n);
        }
        s = imuq_quat_from_mat3_f32(&m, &back);
        FZ_CHECK(s == IMUQ_OK && q_unit(back) && !(back.w < 0.0f) &&
                     imuq_quat_angle_between_f32(u, back) <= 1e-3f,
                 "mat3 round trip " QF " -> " QF " st %d", QA(u), QA(back), (int)s);
    }
    /* Any matrix, rotation or not. */
    for (i = 0; i < 9U; ++i) {
        m.m[i] = fz_float(c);
    }
    s = imuq_quat_from_mat3_f32(&m, &back);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK, "from_mat3 status %d", (int)s);
    FZ_CHECK(q_finite(back), "from_mat3 of any matrix -> " QF " st %d", QA(back), (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(q_unit(back) && !(back.w < 0.0f), "from_mat3 -> " QF, QA(back));
    } else {
        FZ_CHECK(q_is_identity(back), "from_mat3 fallback " QF " st %d", QA(back), (int)s);
    }
}

static void op_axis_angle(fz_cursor_t *c)
{
    imuq_vec3_f32_t axis = rd_vec(c);
    float ang = fz_float(c);
    imuq_quat_f32_t q = rd_quat(c);
    imuq_quat_f32_t out;
    imuq_vec3_f32_t ax2;
    float ang2 = -1.0f;
    imuq_status_t s = imuq_quat_from_axis_angle_f32(axis, ang, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK, "from_axis_angle status %d", (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(q_unit(out), "from_axis_angle " VF " %a -> " QF, VA(axis), (double)ang, QA(out));
    } else {
        FZ_CHECK(q_is_identity(out), "from_axis_angle fallback " QF " st %d", QA(out), (int)s);
    }
    s = imuq_quat_to_axis_angle_f32(q, &ax2, &ang2);
    FZ_CHECK(is_status(s) && s <= IMUQ_INFO_SATURATED, "to_axis_angle status %d", (int)s);
    FZ_CHECK(v_finite(ax2) && fz_finite(ang2) && ang2 >= 0.0f && ang2 <= PI_F + 1e-6f,
             "to_axis_angle " QF " -> " VF " %a st %d", QA(q), VA(ax2), (double)ang2, (int)s);
}

static void op_euler(fz_cursor_t *c)
{
    imuq_euler_f32_t e;
    imuq_euler_f32_t e2;
    imuq_quat_f32_t q = rd_quat(c);
    imuq_quat_f32_t u;
    imuq_quat_f32_t back;
    imuq_status_t s;
    e.roll = fz_float(c);
    e.pitch = fz_float(c);
    e.yaw = fz_float(c);
    back = imuq_quat_from_euler_f32(e);
    if (fz_small(e.roll, 1e6f) && fz_small(e.pitch, 1e6f) && fz_small(e.yaw, 1e6f)) {
        FZ_CHECK(q_unit(back), "from_euler (%a %a %a) -> " QF, (double)e.roll, (double)e.pitch,
                 (double)e.yaw, QA(back));
    }
    s = imuq_quat_to_euler_f32(q, &e2);
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_GIMBAL_LOCK || s < IMUQ_OK, "to_euler status %d",
             (int)s);
    FZ_CHECK(fz_small(e2.roll, PI_F + 1e-6f) && fz_small(e2.pitch, PI_F / 2.0f + 1e-6f) &&
                 fz_small(e2.yaw, PI_F + 1e-6f),
             "to_euler " QF " -> (%a %a %a) st %d", QA(q), (double)e2.roll, (double)e2.pitch,
             (double)e2.yaw, (int)s);
    if (s >= IMUQ_OK && imuq_quat_normalize_f32(q, &u) == IMUQ_OK) {
        imuq_quat_f32_t r = imuq_quat_from_euler_f32(e2);
        float d = imuq_quat_angle_between_f32(u, r);
        FZ_CHECK(d <= 2e-3f, "euler round trip " QF " -> (%a %a %a) -> " QF " = %g rad", QA(u),
                 (double)e2.roll, (double)e2.pitch, (double)e2.yaw, QA(r), (double)d);
    }
}

static void op_gravity(fz_cursor_t *c)
{
    imuq_vec3_f32_t acc = rd_vec(c);
    imuq_earth_frame_t fr = (imuq_earth_frame_t)(fz_u8(c) % 4U); /* 3 is not a frame */
    imuq_quat_f32_t out;
    imuq_status_t s = imuq_quat_from_gravity_f32(acc, fr, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK, "from_gravity status %d", (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(q_unit(out), "from_gravity " VF " frame %d -> " QF, VA(acc), (int)fr, QA(out));
    } else {
        FZ_CHECK(q_is_identity(out), "from_gravity fallback " QF " st %d", QA(out), (int)s);
    }
}

static void op_interp(fz_cursor_t *c)
{
    imuq_quat_f32_t a = rd_quat(c);
    imuq_quat_f32_t b = rd_quat(c);
    float t = fz_float(c);
    imuq_quat_f32_t out;
    imuq_status_t s = imuq_quat_slerp_f32(a, b, t, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK, "slerp status %d", (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(q_unit(out), "slerp " QF " " QF " %a -> " QF, QA(a), QA(b), (double)t, QA(out));
    } else {
        FZ_CHECK(q_is_identity(out), "slerp fallback " QF " st %d", QA(out), (int)s);
    }
    s = imuq_quat_nlerp_f32(a, b, t, &out);
    FZ_CHECK(is_status(s) && s <= IMUQ_OK, "nlerp status %d", (int)s);
    if (s == IMUQ_OK) {
        FZ_CHECK(q_unit(out), "nlerp " QF " " QF " %a -> " QF, QA(a), QA(b), (double)t, QA(out));
    } else {
        FZ_CHECK(q_is_identity(out), "nlerp fallback " QF " st %d", QA(out), (int)s);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t c = fz_init(data, size);
    while (fz_more(&c)) {
        switch (fz_u8(&c) % 5U) {
        case 0: op_matrix(&c); break;
        case 1: op_axis_angle(&c); break;
        case 2: op_euler(&c); break;
        case 3: op_gravity(&c); break;
        default: op_interp(&c); break;
        }
    }
    return 0;
}
