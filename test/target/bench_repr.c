/* Representation benchmark image for QEMU (make bench-target -> docs/representations.md;
 * test support, not library code).
 *
 * For each representation of a rotation (quaternion, 3x3 matrix, axis-angle, ZYX Euler
 * angles; float32, and the Q1.30 quaternion) and of a rigid transform (dual quaternion, 3x4
 * matrix), IMUQ_BENCH_K operations on different inputs between the markers
 * imuq_bench_begin()/imuq_bench_end(), counted by test/target/count_insns.sh: compose two,
 * rotate (transform) a vector, renormalise, interpolate halfway. Quaternion and dual-
 * quaternion operations are imuq's; the library has no matrix, axis-angle or Euler
 * algebra, so those are written here the textbook way (matrix product, Rodrigues' formula,
 * Gram-Schmidt) or, where a representation has no direct operation (composing axis-angle or
 * Euler angles, interpolating anything but quaternions), go through imuq's conversions to
 * and from quaternions, as a user would. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "imuq/convert_f32.h"
#include "imuq/interp_f32.h"
#include "imuq/quat_f32.h"
#include "imuq/vec3_f32.h"
#include "target_io.h"

#if IMUQ_BENCH_HAVE_DUALQUAT_F32
#include "imuq/dualquat_f32.h"
#endif
#if IMUQ_BENCH_HAVE_QUAT_Q30
#include "imuq/quat_q30.h"
#endif

#ifndef IMUQ_BENCH_K
#define IMUQ_BENCH_K 8
#endif
#define K IMUQ_BENCH_K

int main(void);

volatile uint32_t imuq_bench_mark;
__attribute__((noinline, noclone, used)) void imuq_bench_begin(void);
__attribute__((noinline, noclone, used)) void imuq_bench_end(void);
void imuq_bench_begin(void)
{
    __asm volatile("" ::: "memory"); /* no store or load moves across a marker */
    imuq_bench_mark = 1U;
}
void imuq_bench_end(void)
{
    __asm volatile("" ::: "memory");
    imuq_bench_mark = 2U;
}

typedef struct {
    imuq_vec3_f32_t axis; /* unit */
    float angle;          /* rad */
} axang_t;

static imuq_quat_f32_t g_q[K + 1];
static imuq_mat3_f32_t g_m[K + 1];
static axang_t g_aa[K + 1];
static imuq_euler_f32_t g_e[K + 1];
static imuq_vec3_f32_t g_v[K];

/* Results go here (external linkage) so that nothing is optimised away. */
extern imuq_quat_f32_t s_q[K];
extern imuq_mat3_f32_t s_m[K];
extern axang_t s_aa[K];
extern imuq_euler_f32_t s_e[K];
extern imuq_vec3_f32_t s_v[K];
extern imuq_status_t s_st[K];
imuq_quat_f32_t s_q[K];
imuq_mat3_f32_t s_m[K];
axang_t s_aa[K];
imuq_euler_f32_t s_e[K];
imuq_vec3_f32_t s_v[K];
imuq_status_t s_st[K];

static uint32_t g_rng = 2463534242U;
static float uniform(void)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    return (float)(g_rng >> 8) * (2.0f / 16777216.0f) - 1.0f; /* [-1, 1) */
}

/* ---- textbook operations of the representations the library does not compute with ---- */
static imuq_mat3_f32_t mat3_mul(const imuq_mat3_f32_t *a, const imuq_mat3_f32_t *b)
{
    imuq_mat3_f32_t r;
    int i;
    int j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            r.m[3 * i + j] = a->m[3 * i] * b->m[j] + a->m[3 * i + 1] * b->m[3 + j] +
                             a->m[3 * i + 2] * b->m[6 + j];
        }
    }
    return r;
}

/* Gram-Schmidt on the rows: x normalised, y made orthogonal to x, z = x cross y. */
static imuq_mat3_f32_t mat3_orthonormalise(const imuq_mat3_f32_t *a)
{
    imuq_vec3_f32_t x = {a->m[0], a->m[1], a->m[2]};
    imuq_vec3_f32_t y = {a->m[3], a->m[4], a->m[5]};
    imuq_vec3_f32_t z;
    imuq_mat3_f32_t r;
    (void)imuq_vec3_normalize_f32(x, &x);
    y = imuq_vec3_sub_f32(y, imuq_vec3_scale_f32(x, imuq_vec3_dot_f32(x, y)));
    (void)imuq_vec3_normalize_f32(y, &y);
    z = imuq_vec3_cross_f32(x, y);
    r.m[0] = x.x;
    r.m[1] = x.y;
    r.m[2] = x.z;
    r.m[3] = y.x;
    r.m[4] = y.y;
    r.m[5] = y.z;
    r.m[6] = z.x;
    r.m[7] = z.y;
    r.m[8] = z.z;
    return r;
}

/* Rodrigues: v cos a + (k x v) sin a + k (k . v)(1 - cos a). */
static imuq_vec3_f32_t axang_rotate(const axang_t *r, imuq_vec3_f32_t v)
{
    const float c = cosf(r->angle);
    const float s = sinf(r->angle);
    const imuq_vec3_f32_t kxv = imuq_vec3_cross_f32(r->axis, v);
    const float kv = imuq_vec3_dot_f32(r->axis, v) * (1.0f - c);
    imuq_vec3_f32_t out;
    out.x = v.x * c + kxv.x * s + r->axis.x * kv;
    out.y = v.y * c + kxv.y * s + r->axis.y * kv;
    out.z = v.z * c + kxv.z * s + r->axis.z * kv;
    return out;
}

static axang_t axang_compose(const axang_t *a, const axang_t *b)
{
    imuq_quat_f32_t qa;
    imuq_quat_f32_t qb;
    axang_t r;
    (void)imuq_quat_from_axis_angle_f32(a->axis, a->angle, &qa);
    (void)imuq_quat_from_axis_angle_f32(b->axis, b->angle, &qb);
    (void)imuq_quat_to_axis_angle_f32(imuq_quat_mul_f32(qa, qb), &r.axis, &r.angle);
    return r;
}

static axang_t axang_renormalise(const axang_t *a)
{
    axang_t r = *a;
    (void)imuq_vec3_normalize_f32(a->axis, &r.axis);
    if (r.angle > 3.14159265f) {
        r.angle -= 6.28318531f;
    } else if (r.angle < -3.14159265f) {
        r.angle += 6.28318531f;
    }
    return r;
}

static axang_t axang_interp(const axang_t *a, const axang_t *b, float t)
{
    imuq_quat_f32_t qa;
    imuq_quat_f32_t qb;
    imuq_quat_f32_t q;
    axang_t r;
    (void)imuq_quat_from_axis_angle_f32(a->axis, a->angle, &qa);
    (void)imuq_quat_from_axis_angle_f32(b->axis, b->angle, &qb);
    (void)imuq_quat_slerp_f32(qa, qb, t, &q);
    (void)imuq_quat_to_axis_angle_f32(q, &r.axis, &r.angle);
    return r;
}

static imuq_euler_f32_t euler_compose(imuq_euler_f32_t a, imuq_euler_f32_t b)
{
    imuq_euler_f32_t r;
    (void)imuq_quat_to_euler_f32(imuq_quat_mul_f32(imuq_quat_from_euler_f32(a),
                                                   imuq_quat_from_euler_f32(b)),
                                 &r);
    return r;
}

/* R = Rz(yaw) Ry(pitch) Rx(roll) built from the six sines and cosines, times v. */
static imuq_vec3_f32_t euler_rotate(imuq_euler_f32_t e, imuq_vec3_f32_t v)
{
    const float cr = cosf(e.roll);
    const float sr = sinf(e.roll);
    const float cp = cosf(e.pitch);
    const float sp = sinf(e.pitch);
    const float cy = cosf(e.yaw);
    const float sy = sinf(e.yaw);
    imuq_vec3_f32_t o;
    o.x = cy * cp * v.x + (cy * sp * sr - sy * cr) * v.y + (cy * sp * cr + sy * sr) * v.z;
    o.y = sy * cp * v.x + (sy * sp * sr + cy * cr) * v.y + (sy * sp * cr - cy * sr) * v.z;
    o.z = -sp * v.x + cp * sr * v.y + cp * cr * v.z;
    return o;
}

static float wrap_pi(float a)
{
    if (a > 3.14159265f) {
        return a - 6.28318531f;
    }
    if (a <= -3.14159265f) {
        return a + 6.28318531f;
    }
    return a;
}

static imuq_euler_f32_t euler_renormalise(imuq_euler_f32_t e)
{
    e.roll = wrap_pi(e.roll);
    e.pitch = wrap_pi(e.pitch);
    e.yaw = wrap_pi(e.yaw);
    return e;
}

static imuq_euler_f32_t euler_interp(imuq_euler_f32_t a, imuq_euler_f32_t b, float t)
{
    imuq_quat_f32_t q;
    imuq_euler_f32_t r;
    (void)imuq_quat_slerp_f32(imuq_quat_from_euler_f32(a), imuq_quat_from_euler_f32(b), t, &q);
    (void)imuq_quat_to_euler_f32(q, &r);
    return r;
}

static imuq_mat3_f32_t mat3_interp(const imuq_mat3_f32_t *a, const imuq_mat3_f32_t *b, float t)
{
    imuq_quat_f32_t qa;
    imuq_quat_f32_t qb;
    imuq_quat_f32_t q;
    (void)imuq_quat_from_mat3_f32(a, &qa);
    (void)imuq_quat_from_mat3_f32(b, &qb);
    (void)imuq_quat_slerp_f32(qa, qb, t, &q);
    return imuq_quat_to_mat3_f32(q);
}

#if IMUQ_BENCH_HAVE_DUALQUAT_F32
static imuq_dualquat_f32_t g_dq[K + 1];
static imuq_mat34_f32_t g_t[K + 1];
extern imuq_dualquat_f32_t s_dq[K];
extern imuq_mat34_f32_t s_t[K];
imuq_dualquat_f32_t s_dq[K];
imuq_mat34_f32_t s_t[K];

static imuq_mat34_f32_t mat34_mul(const imuq_mat34_f32_t *a, const imuq_mat34_f32_t *b)
{
    imuq_mat34_f32_t r;
    int i;
    int j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 4; ++j) {
            r.m[4 * i + j] = a->m[4 * i] * b->m[j] + a->m[4 * i + 1] * b->m[4 + j] +
                             a->m[4 * i + 2] * b->m[8 + j];
        }
        r.m[4 * i + 3] += a->m[4 * i + 3];
    }
    return r;
}

static imuq_vec3_f32_t mat34_apply(const imuq_mat34_f32_t *a, imuq_vec3_f32_t p)
{
    imuq_vec3_f32_t o;
    o.x = a->m[0] * p.x + a->m[1] * p.y + a->m[2] * p.z + a->m[3];
    o.y = a->m[4] * p.x + a->m[5] * p.y + a->m[6] * p.z + a->m[7];
    o.z = a->m[8] * p.x + a->m[9] * p.y + a->m[10] * p.z + a->m[11];
    return o;
}

static imuq_mat34_f32_t mat34_orthonormalise(const imuq_mat34_f32_t *a)
{
    imuq_mat3_f32_t r3;
    imuq_mat34_f32_t r = *a;
    int i;
    for (i = 0; i < 3; ++i) {
        r3.m[3 * i] = a->m[4 * i];
        r3.m[3 * i + 1] = a->m[4 * i + 1];
        r3.m[3 * i + 2] = a->m[4 * i + 2];
    }
    r3 = mat3_orthonormalise(&r3);
    for (i = 0; i < 3; ++i) {
        r.m[4 * i] = r3.m[3 * i];
        r.m[4 * i + 1] = r3.m[3 * i + 1];
        r.m[4 * i + 2] = r3.m[3 * i + 2];
    }
    return r;
}

static imuq_mat34_f32_t mat34_interp(const imuq_mat34_f32_t *a, const imuq_mat34_f32_t *b, float t)
{
    imuq_dualquat_f32_t da;
    imuq_dualquat_f32_t db;
    imuq_dualquat_f32_t d;
    imuq_mat34_f32_t r;
    (void)imuq_dualquat_from_mat34_f32(a, &da);
    (void)imuq_dualquat_from_mat34_f32(b, &db);
    (void)imuq_dualquat_sclerp_f32(da, db, t, &d);
    (void)imuq_dualquat_to_mat34_f32(d, &r);
    return r;
}
#endif

#if IMUQ_BENCH_HAVE_QUAT_Q30
static imuq_quat_q30_t g_qq[K + 1];
static imuq_vec3_q30_t g_vq[K];
extern imuq_quat_q30_t s_qq[K];
extern imuq_vec3_q30_t s_vq[K];
imuq_quat_q30_t s_qq[K];
imuq_vec3_q30_t s_vq[K];
static int32_t q30(float v) { return (int32_t)(v * 1073741824.0f); }
#endif

static void setup(void)
{
    int i;
    for (i = 0; i <= K; ++i) {
        imuq_vec3_f32_t axis = {uniform(), uniform(), uniform() + 0.1f};
        const float angle = 3.0f * uniform();
        (void)imuq_vec3_normalize_f32(axis, &axis);
        (void)imuq_quat_from_axis_angle_f32(axis, angle, &g_q[i]);
        g_m[i] = imuq_quat_to_mat3_f32(g_q[i]);
        g_aa[i].axis = axis;
        g_aa[i].angle = angle;
        (void)imuq_quat_to_euler_f32(g_q[i], &g_e[i]);
        if (i < K) {
            g_v[i].x = uniform();
            g_v[i].y = uniform();
            g_v[i].z = uniform();
        }
#if IMUQ_BENCH_HAVE_DUALQUAT_F32
        {
            const imuq_vec3_f32_t tr = {uniform(), uniform(), uniform()};
            (void)imuq_dualquat_from_rot_trans_f32(g_q[i], tr, &g_dq[i]);
            (void)imuq_dualquat_to_mat34_f32(g_dq[i], &g_t[i]);
        }
#endif
#if IMUQ_BENCH_HAVE_QUAT_Q30
        g_qq[i].w = q30(g_q[i].w);
        g_qq[i].x = q30(g_q[i].x);
        g_qq[i].y = q30(g_q[i].y);
        g_qq[i].z = q30(g_q[i].z);
        if (i < K) {
            g_vq[i].x = q30(0.5f * g_v[i].x);
            g_vq[i].y = q30(0.5f * g_v[i].y);
            g_vq[i].z = q30(0.5f * g_v[i].z);
        }
#endif
    }
    /* slightly denormalised inputs for the renormalisation cases */
    for (i = 0; i < K; ++i) {
        const float f = 1.0f + 1e-3f * uniform();
        int j;
        g_q[i] = imuq_quat_scale_f32(g_q[i], f);
        for (j = 0; j < 9; ++j) {
            g_m[i].m[j] *= 1.0f + 1e-3f * uniform();
        }
    }
}

#define CASE(name, body)                                                                        \
    do {                                                                                        \
        int i;                                                                                  \
        imuq_target_puts("case " name " -\n");                                                  \
        imuq_bench_begin();                                                                     \
        for (i = 0; i < K; ++i) {                                                               \
            body;                                                                               \
        }                                                                                       \
        imuq_bench_end();                                                                       \
    } while (0)

int main(void)
{
    char line[64];
    setup();
    (void)snprintf(line, sizeof line, "bench K %u warmup 0\n", (unsigned)K);
    imuq_target_puts(line);
    imuq_target_puts("case empty -\n");
    imuq_bench_begin();
    imuq_bench_end();

    CASE("quat_compose", s_q[i] = imuq_quat_mul_f32(g_q[i], g_q[i + 1]));
    CASE("quat_rotate", s_v[i] = imuq_quat_rotate_f32(g_q[i], g_v[i]));
    CASE("quat_renorm", s_st[i] = imuq_quat_normalize_f32(g_q[i], &s_q[i]));
    CASE("quat_interp", s_st[i] = imuq_quat_slerp_f32(g_q[i], g_q[i + 1], 0.5f, &s_q[i]));
    CASE("quat_nlerp", s_st[i] = imuq_quat_nlerp_f32(g_q[i], g_q[i + 1], 0.5f, &s_q[i]));

    CASE("mat3_compose", s_m[i] = mat3_mul(&g_m[i], &g_m[i + 1]));
    CASE("mat3_rotate", s_v[i] = imuq_mat3_mul_vec3_f32(&g_m[i], g_v[i]));
    CASE("mat3_renorm", s_m[i] = mat3_orthonormalise(&g_m[i]));
    CASE("mat3_interp", s_m[i] = mat3_interp(&g_m[i], &g_m[i + 1], 0.5f));

    CASE("axang_compose", s_aa[i] = axang_compose(&g_aa[i], &g_aa[i + 1]));
    CASE("axang_rotate", s_v[i] = axang_rotate(&g_aa[i], g_v[i]));
    CASE("axang_renorm", s_aa[i] = axang_renormalise(&g_aa[i]));
    CASE("axang_interp", s_aa[i] = axang_interp(&g_aa[i], &g_aa[i + 1], 0.5f));

    CASE("euler_compose", s_e[i] = euler_compose(g_e[i], g_e[i + 1]));
    CASE("euler_rotate", s_v[i] = euler_rotate(g_e[i], g_v[i]));
    CASE("euler_renorm", s_e[i] = euler_renormalise(g_e[i]));
    CASE("euler_interp", s_e[i] = euler_interp(g_e[i], g_e[i + 1], 0.5f));

#if IMUQ_BENCH_HAVE_QUAT_Q30
    CASE("q30_compose", s_qq[i] = imuq_quat_mul_q30(g_qq[i], g_qq[i + 1]));
    CASE("q30_rotate", s_vq[i] = imuq_quat_rotate_q30(g_qq[i], g_vq[i]));
    CASE("q30_renorm", s_st[i] = imuq_quat_normalize_q30(g_qq[i], &s_qq[i]));
    CASE("q30_interp", s_st[i] = imuq_quat_slerp_q30(g_qq[i], g_qq[i + 1], IMUQ_Q30_ONE / 2, &s_qq[i]));
    CASE("q30_nlerp", s_st[i] = imuq_quat_nlerp_q30(g_qq[i], g_qq[i + 1], IMUQ_Q30_ONE / 2, &s_qq[i]));
#endif

#if IMUQ_BENCH_HAVE_DUALQUAT_F32
    CASE("dq_compose", s_dq[i] = imuq_dualquat_mul_f32(g_dq[i], g_dq[i + 1]));
    CASE("dq_rotate", s_st[i] = imuq_dualquat_transform_point_f32(g_dq[i], g_v[i], &s_v[i]));
    CASE("dq_renorm", s_st[i] = imuq_dualquat_normalize_f32(g_dq[i], &s_dq[i]));
    CASE("dq_interp", s_st[i] = imuq_dualquat_sclerp_f32(g_dq[i], g_dq[i + 1], 0.5f, &s_dq[i]));
    CASE("mat34_compose", s_t[i] = mat34_mul(&g_t[i], &g_t[i + 1]));
    CASE("mat34_rotate", s_v[i] = mat34_apply(&g_t[i], g_v[i]));
    CASE("mat34_renorm", s_t[i] = mat34_orthonormalise(&g_t[i]));
    CASE("mat34_interp", s_t[i] = mat34_interp(&g_t[i], &g_t[i + 1], 0.5f));
#endif
    imuq_target_puts("bench done\n");
    return 0;
}
