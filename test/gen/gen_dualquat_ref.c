/* gen_dualquat_ref: double-precision reference vectors for the dual quaternions (issue 3).
 *
 *   make dualquat-ref   (rebuilds this program with the host cc, rewrites test/ref/dualquat_ref.h)
 *
 * Random rigid transforms are drawn with a fixed-seed splitmix64 generator as a rotation
 * quaternion and a translation, rounded to float (the inputs the test passes to imuq), and
 * then handled purely as 4x4 homogeneous matrices in double: composed by matrix product,
 * inverted as [R^T | -R^T t], applied to points, decomposed into a screw (axis, angle,
 * displacement, moment; the point on the axis from a 3x3 linear solve) and interpolated along
 * that screw (Rodrigues' formula). No dual quaternion appears here, so the reference shares no
 * formula with the code under test. Rows: in[] float inputs, out[] double expected values. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define NIN 16
#define NOUT 12
#define MAXROWS 64
#define NRANDOM 32

typedef struct {
    float in[NIN];
    double out[NOUT];
} row_t;

static row_t g_rows[MAXROWS];
static int g_n;
static uint64_t g_seed = 0xD0A1C0DE2026ULL;

/* ---- PRNG ---------------------------------------------------------------------------------- */
static uint64_t splitmix64(void)
{
    uint64_t z = (g_seed += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}
static double urand(void) { return (double)(splitmix64() >> 11) * (2.0 / 9007199254740992.0) - 1.0; }
/* The volatile store is needed: gcc 12.2 -O2 (SLP vectorizer) was seen to keep the unrounded
 * double of a (float) conversion for later double arithmetic. */
static float fr(double x)
{
    volatile float f = (float)x;
    return f;
}

/* ---- 4x4 matrices (row-major, double) --------------------------------------------------------- */
typedef struct {
    double m[16];
} mat4;

static mat4 mat_identity(void)
{
    mat4 r;
    memset(&r, 0, sizeof r);
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0;
    return r;
}

static mat4 mat_mul(const mat4 *a, const mat4 *b)
{
    mat4 r;
    int i;
    int j;
    int k;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            double s = 0.0;
            for (k = 0; k < 4; ++k) {
                s += a->m[4 * i + k] * b->m[4 * k + j];
            }
            r.m[4 * i + j] = s;
        }
    }
    return r;
}

/* rigid inverse [R^T | -R^T t] */
static mat4 mat_rigid_inverse(const mat4 *a)
{
    mat4 r = mat_identity();
    int i;
    int j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            r.m[4 * i + j] = a->m[4 * j + i];
        }
    }
    for (i = 0; i < 3; ++i) {
        r.m[4 * i + 3] = -(r.m[4 * i] * a->m[3] + r.m[4 * i + 1] * a->m[7] + r.m[4 * i + 2] * a->m[11]);
    }
    return r;
}

/* pose from the FLOAT inputs: quaternion (w, x, y, z) normalised in double, translation */
static mat4 mat_from_pose(const float *q, const float *t)
{
    const double n = sqrt((double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2] + (double)q[3] * q[3]);
    const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    mat4 r = mat_identity();
    r.m[0] = 1 - 2 * (y * y + z * z);
    r.m[1] = 2 * (x * y - w * z);
    r.m[2] = 2 * (x * z + w * y);
    r.m[4] = 2 * (x * y + w * z);
    r.m[5] = 1 - 2 * (x * x + z * z);
    r.m[6] = 2 * (y * z - w * x);
    r.m[8] = 2 * (x * z - w * y);
    r.m[9] = 2 * (y * z + w * x);
    r.m[10] = 1 - 2 * (x * x + y * y);
    r.m[3] = t[0];
    r.m[7] = t[1];
    r.m[11] = t[2];
    return r;
}

/* Rodrigues: rotation by angle about unit axis l */
static void rodrigues(const double l[3], double angle, double r[9])
{
    const double c = cos(angle);
    const double s = sin(angle);
    const double v = 1.0 - c;
    r[0] = c + l[0] * l[0] * v;
    r[1] = l[0] * l[1] * v - l[2] * s;
    r[2] = l[0] * l[2] * v + l[1] * s;
    r[3] = l[1] * l[0] * v + l[2] * s;
    r[4] = c + l[1] * l[1] * v;
    r[5] = l[1] * l[2] * v - l[0] * s;
    r[6] = l[2] * l[0] * v - l[1] * s;
    r[7] = l[2] * l[1] * v + l[0] * s;
    r[8] = c + l[2] * l[2] * v;
}

/* solve the 3x3 system A x = b by Cramer's rule */
static void solve3(const double a[9], const double b[3], double x[3])
{
    const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                       a[2] * (a[3] * a[7] - a[4] * a[6]);
    int k;
    for (k = 0; k < 3; ++k) {
        double m[9];
        memcpy(m, a, sizeof m);
        m[k] = b[0];
        m[3 + k] = b[1];
        m[6 + k] = b[2];
        x[k] = (m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                m[2] * (m[3] * m[7] - m[4] * m[6])) /
               det;
    }
}

/* Screw of a rigid matrix (Chasles): angle in [0, pi], unit axis l, displacement d along l,
 * point p on the axis closest to the origin (from (I - R + l l^T) p = t - d l). Returns 0 for
 * a pure translation (angle == 0). */
typedef struct {
    double angle, d, l[3], p[3];
} screw;

static int mat_screw(const mat4 *a, screw *s)
{
    const double w[3] = {0.5 * (a->m[9] - a->m[6]), 0.5 * (a->m[2] - a->m[8]), 0.5 * (a->m[4] - a->m[1])};
    const double sn = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double cs = 0.5 * (a->m[0] + a->m[5] + a->m[10] - 1.0);
    const double t[3] = {a->m[3], a->m[7], a->m[11]};
    double m[9];
    double tp[3];
    int i;
    int j;
    s->angle = atan2(sn, cs);
    if (sn == 0.0) {
        return 0;
    }
    for (i = 0; i < 3; ++i) {
        s->l[i] = w[i] / sn;
    }
    s->d = t[0] * s->l[0] + t[1] * s->l[1] + t[2] * s->l[2];
    for (i = 0; i < 3; ++i) {
        tp[i] = t[i] - s->d * s->l[i];
        for (j = 0; j < 3; ++j) {
            m[3 * i + j] = (i == j ? 1.0 : 0.0) - a->m[4 * i + j] + s->l[i] * s->l[j];
        }
    }
    solve3(m, tp, s->p);
    return 1;
}

/* A * (A^-1 B)^tau along the screw of A^-1 B */
static mat4 mat_sclerp(const mat4 *a, const mat4 *b, double tau)
{
    const mat4 ai = mat_rigid_inverse(a);
    const mat4 d = mat_mul(&ai, b);
    mat4 step = mat_identity();
    screw s;
    int i;
    int j;
    if (!mat_screw(&d, &s)) {
        step.m[3] = tau * d.m[3];
        step.m[7] = tau * d.m[7];
        step.m[11] = tau * d.m[11];
    } else {
        double r[9];
        rodrigues(s.l, tau * s.angle, r);
        for (i = 0; i < 3; ++i) {
            double rp = 0.0;
            for (j = 0; j < 3; ++j) {
                step.m[4 * i + j] = r[3 * i + j];
                rp += r[3 * i + j] * s.p[j];
            }
            step.m[4 * i + 3] = s.p[i] - rp + tau * s.d * s.l[i];
        }
    }
    return mat_mul(a, &step);
}

/* ---- random poses ------------------------------------------------------------------------------ */
static void rand_unit_q(double q[4])
{
    for (;;) {
        double n;
        int k;
        for (k = 0; k < 4; ++k) {
            q[k] = urand();
        }
        n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (n > 0.1 && n < 1.0) {
            for (k = 0; k < 4; ++k) {
                q[k] /= n;
            }
            return;
        }
    }
}

static void put_pose(float *p, double scale)
{
    double q[4];
    int k;
    rand_unit_q(q);
    for (k = 0; k < 4; ++k) {
        p[k] = fr(q[k]);
    }
    for (k = 0; k < 3; ++k) {
        p[4 + k] = fr(scale * urand());
    }
}

/* a pose b = a * exp(small screw): relative rotation of the given angle about a random axis */
static void put_relative(const float *a, float *b, double angle, double trans)
{
    double axis[3];
    double n;
    double qa[4];
    double qr[4];
    int k;
    for (k = 0; k < 3; ++k) {
        axis[k] = urand();
    }
    n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    for (k = 0; k < 4; ++k) {
        qa[k] = a[k];
    }
    qr[0] = cos(0.5 * angle);
    for (k = 0; k < 3; ++k) {
        qr[1 + k] = sin(0.5 * angle) * axis[k] / n;
    }
    /* qa (x) qr */
    b[0] = fr(qa[0] * qr[0] - qa[1] * qr[1] - qa[2] * qr[2] - qa[3] * qr[3]);
    b[1] = fr(qa[0] * qr[1] + qa[1] * qr[0] + qa[2] * qr[3] - qa[3] * qr[2]);
    b[2] = fr(qa[0] * qr[2] - qa[1] * qr[3] + qa[2] * qr[0] + qa[3] * qr[1]);
    b[3] = fr(qa[0] * qr[3] + qa[1] * qr[2] - qa[2] * qr[1] + qa[3] * qr[0]);
    for (k = 0; k < 3; ++k) {
        b[4 + k] = fr(a[4 + k] + trans * urand());
    }
}

static row_t *new_row(void)
{
    row_t *r = &g_rows[g_n++];
    memset(r, 0, sizeof *r);
    return r;
}

static void out_mat(double *o, const mat4 *m)
{
    int k;
    for (k = 0; k < 12; ++k) {
        o[k] = m->m[k];
    }
}

/* a float literal that round-trips: 9 significant digits, always with a '.' or exponent */
static void print_float(float f)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.9g", (double)f);
    if (strchr(buf, '.') == NULL && strchr(buf, 'e') == NULL) {
        strcat(buf, ".0");
    }
    printf("%sf", buf);
}

static void emit(const char *name, const char *what, int nin, int nout)
{
    int i;
    int k;
    char upper[64];
    for (i = 0; name[i] != '\0' && i < 63; ++i) {
        upper[i] = (char)((name[i] >= 'a' && name[i] <= 'z') ? name[i] - 32 : name[i]);
    }
    upper[i] = '\0';
    printf("/* %s */\n#define DQ_REF_%s_N %d\n", what, upper, g_n);
    printf("static const dq_ref_row_t dq_ref_%s[DQ_REF_%s_N] = {\n", name, upper);
    for (i = 0; i < g_n; ++i) {
        printf("    {{");
        for (k = 0; k < nin; ++k) {
            printf("%s", k ? ", " : "");
            print_float(g_rows[i].in[k]);
        }
        printf("},\n     {");
        for (k = 0; k < nout; ++k) {
            printf("%s%.17g", k ? ", " : "", g_rows[i].out[k]);
        }
        printf("}},\n");
    }
    printf("};\n\n");
    g_n = 0;
}

int main(void)
{
    static const double scales[4] = {1.0, 10.0, 0.01, 100.0};
    int i;
    int k;
    printf("/* GENERATED by test/gen/gen_dualquat_ref.c (make dualquat-ref). Do not edit.\n"
           " * Double-precision 4x4-matrix references for the dual quaternions, computed from\n"
           " * the float inputs shown. A pose is in[0..3] = rotation quaternion (w, x, y, z),\n"
           " * in[4..6] = translation; matrices are the top 3 rows of the 4x4, row-major. */\n"
           "#ifndef IMUQ_TEST_DUALQUAT_REF_H\n#define IMUQ_TEST_DUALQUAT_REF_H\n\n"
           "typedef struct {\n    float in[%d];\n    double out[%d];\n} dq_ref_row_t;\n\n",
           NIN, NOUT);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        mat4 m;
        put_pose(r->in, scales[i % 4]);
        m = mat_from_pose(r->in, r->in + 4);
        out_mat(r->out, &m);
    }
    emit("pose", "in: pose A; out: matrix of A", 7, 12);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        mat4 a;
        mat4 b;
        mat4 m;
        put_pose(r->in, scales[i % 4]);
        put_pose(r->in + 7, scales[(i + 1) % 4]);
        a = mat_from_pose(r->in, r->in + 4);
        b = mat_from_pose(r->in + 7, r->in + 11);
        m = mat_mul(&a, &b);
        out_mat(r->out, &m);
    }
    emit("compose", "in: pose A, pose B; out: matrix of A B (B applied first)", 14, 12);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        mat4 a;
        mat4 m;
        put_pose(r->in, scales[i % 4]);
        a = mat_from_pose(r->in, r->in + 4);
        m = mat_rigid_inverse(&a);
        out_mat(r->out, &m);
    }
    emit("invert", "in: pose A; out: matrix of A^-1", 7, 12);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        mat4 a;
        put_pose(r->in, scales[i % 4]);
        for (k = 0; k < 3; ++k) {
            r->in[7 + k] = fr(scales[(i + 2) % 4] * urand());
        }
        a = mat_from_pose(r->in, r->in + 4);
        for (k = 0; k < 3; ++k) {
            const double rp = a.m[4 * k] * r->in[7] + a.m[4 * k + 1] * r->in[8] + a.m[4 * k + 2] * r->in[9];
            r->out[k] = rp + a.m[4 * k + 3]; /* point */
            r->out[3 + k] = rp;              /* direction */
        }
    }
    emit("transform", "in: pose A, p[3]; out: A p (point), R p (direction)", 10, 6);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        mat4 a;
        screw s;
        put_pose(r->in, scales[i % 4]);
        a = mat_from_pose(r->in, r->in + 4);
        (void)mat_screw(&a, &s);
        r->out[0] = s.angle;
        r->out[1] = s.d;
        for (k = 0; k < 3; ++k) {
            r->out[2 + k] = s.l[k];
        }
        /* moment m = p x l */
        r->out[5] = s.p[1] * s.l[2] - s.p[2] * s.l[1];
        r->out[6] = s.p[2] * s.l[0] - s.p[0] * s.l[2];
        r->out[7] = s.p[0] * s.l[1] - s.p[1] * s.l[0];
    }
    emit("screw", "in: pose A; out: angle, disp, axis[3], moment[3] of its screw", 7, 8);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        static const double angles[8] = {1.0, 2.5, 0.3, 1e-3, 1e-5, 2.0, 0.0, 3.0};
        static const double taus[8] = {0.5, 0.5, 0.25, 0.5, 0.75, 0.0, 0.5, 1.0};
        mat4 a;
        mat4 b;
        mat4 m;
        put_pose(r->in, scales[i % 4]);
        if (i < 8 && angles[i] == 0.0) {
            memcpy(r->in + 7, r->in, 4 * sizeof(float)); /* same rotation: pure translation */
            for (k = 0; k < 3; ++k) {
                r->in[11 + k] = fr(r->in[4 + k] + urand());
            }
        } else {
            put_relative(r->in, r->in + 7, i < 8 ? angles[i] : 2.8 * 0.5 * (urand() + 1.0),
                         scales[(i + 3) % 4]);
        }
        r->in[14] = fr(i < 8 ? taus[i] : 0.5 * (urand() + 1.0));
        a = mat_from_pose(r->in, r->in + 4);
        b = mat_from_pose(r->in + 7, r->in + 11);
        m = mat_sclerp(&a, &b, r->in[14]);
        out_mat(r->out, &m);
    }
    emit("sclerp", "in: pose A, pose B, tau; out: matrix of A (A^-1 B)^tau along its screw", 15, 12);

    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        float pose[7];
        mat4 a;
        double m9[9];
        double q[4];
        double tr;
        put_pose(pose, scales[i % 4]);
        a = mat_from_pose(pose, pose + 4);
        for (k = 0; k < 16; ++k) {
            r->in[k] = fr(a.m[k]);
        }
        /* expected: the pose of the FLOAT matrix: quaternion by Shepperd in double, w >= 0 */
        for (k = 0; k < 9; ++k) {
            m9[k] = r->in[4 * (k / 3) + k % 3];
        }
        tr = m9[0] + m9[4] + m9[8];
        if (tr >= m9[0] && tr >= m9[4] && tr >= m9[8]) {
            const double s = 2.0 * sqrt(1.0 + tr);
            q[0] = 0.25 * s; q[1] = (m9[7] - m9[5]) / s; q[2] = (m9[2] - m9[6]) / s; q[3] = (m9[3] - m9[1]) / s;
        } else if (m9[0] >= m9[4] && m9[0] >= m9[8]) {
            const double s = 2.0 * sqrt(1.0 + m9[0] - m9[4] - m9[8]);
            q[0] = (m9[7] - m9[5]) / s; q[1] = 0.25 * s; q[2] = (m9[1] + m9[3]) / s; q[3] = (m9[2] + m9[6]) / s;
        } else if (m9[4] >= m9[8]) {
            const double s = 2.0 * sqrt(1.0 - m9[0] + m9[4] - m9[8]);
            q[0] = (m9[2] - m9[6]) / s; q[1] = (m9[1] + m9[3]) / s; q[2] = 0.25 * s; q[3] = (m9[5] + m9[7]) / s;
        } else {
            const double s = 2.0 * sqrt(1.0 - m9[0] - m9[4] + m9[8]);
            q[0] = (m9[3] - m9[1]) / s; q[1] = (m9[2] + m9[6]) / s; q[2] = (m9[5] + m9[7]) / s; q[3] = 0.25 * s;
        }
        {
            const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) * (q[0] < 0 ? -1.0 : 1.0);
            for (k = 0; k < 4; ++k) {
                r->out[k] = q[k] / n;
            }
        }
        r->out[4] = r->in[3];
        r->out[5] = r->in[7];
        r->out[6] = r->in[11];
    }
    emit("from_mat4", "in: float 4x4 matrix; out: rotation quaternion (w >= 0), translation", 16, 7);

    printf("#endif /* IMUQ_TEST_DUALQUAT_REF_H */\n");
    return 0;
}
