/* Axis alignment: the 24 right-angle mountings and an arbitrary mounting rotation. */
#include "imuq/align.h"

#include <stddef.h>


/* Sensor axis i points along body axis AX[i] with sign SG[i] (the enum name read as digits). */
typedef struct align_entry {
    uint8_t axis[3];
    int8_t sign[3];
    char name[7];
} align_entry_t;

#define X_ 0u
#define Y_ 1u
#define Z_ 2u
#define E(a0, s0, a1, s1, a2, s2, nm) { { a0, a1, a2 }, { s0, s1, s2 }, nm }
static const align_entry_t k_align[IMUQ_ALIGN_COUNT] = {
    E(X_, 1, Y_, 1, Z_, 1, "+X+Y+Z"),     E(X_, 1, Y_, -1, Z_, -1, "+X-Y-Z"),
    E(X_, -1, Y_, 1, Z_, -1, "-X+Y-Z"),   E(X_, -1, Y_, -1, Z_, 1, "-X-Y+Z"),
    E(X_, 1, Z_, 1, Y_, -1, "+X+Z-Y"),    E(X_, 1, Z_, -1, Y_, 1, "+X-Z+Y"),
    E(X_, -1, Z_, 1, Y_, 1, "-X+Z+Y"),    E(X_, -1, Z_, -1, Y_, -1, "-X-Z-Y"),
    E(Y_, 1, X_, 1, Z_, -1, "+Y+X-Z"),    E(Y_, 1, X_, -1, Z_, 1, "+Y-X+Z"),
    E(Y_, -1, X_, 1, Z_, 1, "-Y+X+Z"),    E(Y_, -1, X_, -1, Z_, -1, "-Y-X-Z"),
    E(Y_, 1, Z_, 1, X_, 1, "+Y+Z+X"),     E(Y_, 1, Z_, -1, X_, -1, "+Y-Z-X"),
    E(Y_, -1, Z_, 1, X_, -1, "-Y+Z-X"),   E(Y_, -1, Z_, -1, X_, 1, "-Y-Z+X"),
    E(Z_, 1, X_, 1, Y_, 1, "+Z+X+Y"),     E(Z_, 1, X_, -1, Y_, -1, "+Z-X-Y"),
    E(Z_, -1, X_, 1, Y_, -1, "-Z+X-Y"),   E(Z_, -1, X_, -1, Y_, 1, "-Z-X+Y"),
    E(Z_, 1, Y_, 1, X_, -1, "+Z+Y-X"),    E(Z_, 1, Y_, -1, X_, 1, "+Z-Y+X"),
    E(Z_, -1, Y_, 1, X_, 1, "-Z+Y+X"),    E(Z_, -1, Y_, -1, X_, -1, "-Z-Y-X"),
};
#undef E

static const align_entry_t *entry(imuq_align_t align)
{
    unsigned a = (unsigned)align;
    return (a < (unsigned)IMUQ_ALIGN_COUNT) ? &k_align[a] : &k_align[0];
}

static int valid(imuq_align_t align) { return (unsigned)align < (unsigned)IMUQ_ALIGN_COUNT; }

const char *imuq_align_name(imuq_align_t align)
{
    return valid(align) ? k_align[(unsigned)align].name : "invalid";
}

static char upper(char c)
{
    static const char lo[] = "abcdefghijklmnopqrstuvwxyz";
    static const char up[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ";
    for (unsigned i = 0u; i < 26u; ++i) {
        if (c == lo[i]) {
            return up[i];
        }
    }
    return c;
}

imuq_status_t imuq_align_from_name(const char *name, imuq_align_t *out)
{
    unsigned a;
    unsigned i;
    if (name == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    for (a = 0u; a < (unsigned)IMUQ_ALIGN_COUNT; a++) {
        const char *ref = k_align[a].name;
        for (i = 0u; i < 6u; i++) {
            if (name[i] == '\0' || upper(name[i]) != ref[i]) {
                break;
            }
        }
        if (i == 6u && name[6] == '\0') {
            *out = (imuq_align_t)a;
            return IMUQ_OK;
        }
    }
    *out = IMUQ_ALIGN_PX_PY_PZ;
    return IMUQ_ERR_RANGE;
}

/* R[row][col] as an integer (-1, 0, 1): column i is the body direction of sensor axis i. */
static int rmat(const align_entry_t *e, unsigned row, unsigned col)
{
    return (e->axis[col] == row) ? (int)e->sign[col] : 0;
}

/* 4 q_k^2 in {0, 1, 2, 4} and the signs of q, from R with integer arithmetic (exact). */
// NOLINTNEXTLINE(readability-function-cognitive-complexity): one branch per sign pattern of the 24 right-angle mountings
static void quat_parts(imuq_align_t align, int m2[4], int sg[4])
{
    const align_entry_t *e = entry(align);
    int r[3][3];
    int prod[4]; /* 4 q_p q_k for the pivot p */
    unsigned row;
    unsigned col;
    unsigned k;
    unsigned p = 0u;
    for (row = 0u; row < 3u; row++) {
        for (col = 0u; col < 3u; col++) {
            r[row][col] = rmat(e, row, col);
        }
    }
    m2[0] = 1 + r[0][0] + r[1][1] + r[2][2];
    m2[1] = 1 + r[0][0] - r[1][1] - r[2][2];
    m2[2] = 1 - r[0][0] + r[1][1] - r[2][2];
    m2[3] = 1 - r[0][0] - r[1][1] + r[2][2];
    for (k = 1u; k < 4u; k++) {
        if (m2[k] > m2[p]) {
            p = k;
        }
    }
    /* 4 q_a q_b for every pair, indexed [a][b] */
    {
        int pq[4][4];
        pq[0][1] = r[2][1] - r[1][2];
        pq[0][2] = r[0][2] - r[2][0];
        pq[0][3] = r[1][0] - r[0][1];
        pq[1][2] = r[0][1] + r[1][0];
        pq[1][3] = r[0][2] + r[2][0];
        pq[2][3] = r[1][2] + r[2][1];
        for (k = 0u; k < 4u; k++) {
            if (k == p) {
                prod[k] = 1;
            } else {
                prod[k] = (k < p) ? pq[k][p] : pq[p][k];
            }
        }
    }
    for (k = 0u; k < 4u; k++) {
        sg[k] = (prod[k] < 0) ? -1 : 1;
    }
    /* canonical: w >= 0, and for w == 0 the first non-zero of x, y, z positive */
    {
        int flip = 0;
        if (m2[0] != 0) {
            flip = (sg[0] < 0);
        } else {
            for (k = 1u; k < 4u; k++) {
                if (m2[k] != 0) {
                    flip = (sg[k] < 0);
                    break;
                }
            }
        }
        if (flip) {
            for (k = 0u; k < 4u; k++) {
                sg[k] = -sg[k];
            }
        }
    }
}

imuq_quat_f32_t imuq_align_to_quat_f32(imuq_align_t align)
{
    static const float mag[5] = { 0.0f, 0.5f, 0.70710678118654752f, 0.0f, 1.0f };
    int m2[4];
    int sg[4];
    float c[4];
    unsigned k;
    imuq_quat_f32_t q;
    quat_parts(align, m2, sg);
    for (k = 0u; k < 4u; k++) {
        c[k] = (sg[k] < 0) ? -mag[m2[k]] : mag[m2[k]];
    }
    q.w = c[0];
    q.x = c[1];
    q.y = c[2];
    q.z = c[3];
    return q;
}

imuq_quat_q30_t imuq_align_to_quat_q30(imuq_align_t align)
{
    static const int32_t mag[5] = { 0, 0x20000000, 759250125, 0, 0x40000000 };
    int m2[4];
    int sg[4];
    int32_t c[4];
    unsigned k;
    imuq_quat_q30_t q;
    quat_parts(align, m2, sg);
    for (k = 0u; k < 4u; k++) {
        c[k] = (sg[k] < 0) ? -mag[m2[k]] : mag[m2[k]];
    }
    q.w = c[0];
    q.x = c[1];
    q.y = c[2];
    q.z = c[3];
    return q;
}

imuq_vec3_f32_t imuq_align_vec3_f32(imuq_align_t align, imuq_vec3_f32_t v)
{
    const align_entry_t *e = entry(align);
    float in[3];
    float out[3] = { 0.0f, 0.0f, 0.0f };
    unsigned i;
    imuq_vec3_f32_t r;
    in[0] = v.x;
    in[1] = v.y;
    in[2] = v.z;
    for (i = 0u; i < 3u; i++) {
        out[e->axis[i]] = (e->sign[i] < 0) ? -in[i] : in[i];
    }
    r.x = out[0];
    r.y = out[1];
    r.z = out[2];
    return r;
}

static int32_t neg_sat(int32_t a) { return (a == INT32_MIN) ? INT32_MAX : -a; }

imuq_vec3_i32_t imuq_align_vec3_i32(imuq_align_t align, imuq_vec3_i32_t v)
{
    const align_entry_t *e = entry(align);
    int32_t in[3];
    int32_t out[3] = { 0, 0, 0 };
    unsigned i;
    imuq_vec3_i32_t r;
    in[0] = v.x;
    in[1] = v.y;
    in[2] = v.z;
    for (i = 0u; i < 3u; i++) {
        out[e->axis[i]] = (e->sign[i] < 0) ? neg_sat(in[i]) : in[i];
    }
    r.x = out[0];
    r.y = out[1];
    r.z = out[2];
    return r;
}

imuq_vec3_i32_t imuq_align_vec3_i16(imuq_align_t align, imuq_vec3_i16_t v)
{
    imuq_vec3_i32_t w;
    w.x = v.x;
    w.y = v.y;
    w.z = v.z;
    return imuq_align_vec3_i32(align, w); /* |int16| <= 32768: never saturates */
}

imuq_status_t imuq_align_imu_f32(imuq_align_t align, imuq_vec3_f32_t *v, unsigned n)
{
    unsigned k;
    if (v == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (n < 1u || n > 3u || !valid(align)) {
        return IMUQ_ERR_RANGE;
    }
    for (k = 0u; k < n; k++) {
        v[k] = imuq_align_vec3_f32(align, v[k]);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_align_imu_i16(imuq_align_t align, const imuq_vec3_i16_t *in,
                                 imuq_vec3_i32_t *out, unsigned n)
{
    unsigned k;
    if (in == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (n < 1u || n > 3u || !valid(align)) {
        return IMUQ_ERR_RANGE;
    }
    for (k = 0u; k < n; k++) {
        out[k] = imuq_align_vec3_i16(align, in[k]);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_align_rotate_imu_f32(imuq_quat_f32_t q_bs, imuq_vec3_f32_t *v, unsigned n)
{
    imuq_quat_f32_t q;
    imuq_status_t st;
    unsigned k;
    if (v == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (n < 1u || n > 3u) {
        return IMUQ_ERR_RANGE;
    }
    st = imuq_quat_normalize_f32(q_bs, &q);
    if (st != IMUQ_OK) {
        return st;
    }
    for (k = 0u; k < n; k++) {
        v[k] = imuq_quat_rotate_f32(q, v[k]);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_align_rotate_imu_q30(imuq_quat_q30_t q_bs, imuq_vec3_q25_t *gyr,
                                        imuq_vec3_q16_t *acc, imuq_vec3_q16_t *mag)
{
    if (gyr != NULL) {
        imuq_vec3_q30_t g;
        g.x = gyr->x;
        g.y = gyr->y;
        g.z = gyr->z;
        g = imuq_quat_rotate_q30(q_bs, g); /* format-agnostic product */
        gyr->x = g.x;
        gyr->y = g.y;
        gyr->z = g.z;
    }
    if (acc != NULL) {
        *acc = imuq_quat_rotate_q16(q_bs, *acc);
    }
    if (mag != NULL) {
        *mag = imuq_quat_rotate_q16(q_bs, *mag);
    }
    return IMUQ_OK;
}
