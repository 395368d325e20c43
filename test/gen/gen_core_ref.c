/* gen_core_ref: double-precision reference vectors for the float32 core (issue 2).
 *
 *   make core-ref      (rebuilds this program with the host cc and rewrites test/ref/core_ref.h)
 *
 * Every table row holds float inputs (in[]) and double expected outputs (out[]). Inputs are
 * drawn from a fixed-seed splitmix64 generator, rounded to float first, and the expected
 * values are then computed in double FROM THE ROUNDED INPUTS, so a row states exactly what an
 * ideal implementation returns for the very floats the test passes in. Wherever possible the
 * reference uses a different method than the library (rotation by two Hamilton products,
 * matrices from rotated basis vectors, Euler angles through the matrix, slerp through
 * exp/log, shortest arc from axis and angle), so a shared mistake cannot cancel out.
 * The output is deterministic: same source, same header, on any host with IEEE double. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define NIN 10
#define NOUT 9
#define MAXROWS 64
#define NRANDOM 24

typedef struct {
    double w, x, y, z;
} qd;
typedef struct {
    double x, y, z;
} vd;
typedef struct {
    float in[NIN];
    double out[NOUT];
    int st;
} row_t;

static row_t g_rows[MAXROWS];
static int g_n;
static uint64_t g_seed = 0x1D0C0FFEE2026ULL;

static const double PI = 3.14159265358979323846;

/* ---- PRNG -------------------------------------------------------------------------------- */
static uint64_t splitmix64(void)
{
    uint64_t z = (g_seed += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}
/* uniform in [-1, 1) */
static double urand(void) { return (double)(splitmix64() >> 11) * (2.0 / 9007199254740992.0) - 1.0; }
/* Rounds to float. The volatile store is needed: gcc 12.2 -O2 (SLP vectorizer) was seen to
 * keep the unrounded double of a (float) conversion for later double arithmetic, so the
 * expected values were computed from inputs other than the printed ones. */
static float fr(double x)
{
    volatile float f = (float)x;
    return f;
}

/* ---- double algebra ----------------------------------------------------------------------- */
static qd q_make(double w, double x, double y, double z)
{
    qd q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}
static vd v_make(double x, double y, double z)
{
    vd v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}
static qd q_mul(qd a, qd b)
{
    return q_make(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                  a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                  a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                  a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}
static qd q_conj(qd q) { return q_make(q.w, -q.x, -q.y, -q.z); }
static double q_norm(qd q) { return sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
static qd q_scale(qd q, double s) { return q_make(q.w * s, q.x * s, q.y * s, q.z * s); }
static qd q_unit(qd q) { return q_scale(q, 1.0 / q_norm(q)); }
static qd q_canon(qd q) { return q.w < 0.0 ? q_scale(q, -1.0) : q; }
static double v_norm(vd v) { return sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
static vd v_scale(vd v, double s) { return v_make(v.x * s, v.y * s, v.z * s); }
static vd v_cross(vd a, vd b)
{
    return v_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static double v_dot(vd a, vd b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vd q_rot(qd q, vd v)
{
    const qd r = q_mul(q_mul(q, q_make(0.0, v.x, v.y, v.z)), q_conj(q));
    return v_make(r.x, r.y, r.z);
}
static qd q_exp(qd q)
{
    const double th = sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const double k = th > 0.0 ? sin(th) / th : 1.0;
    const double m = exp(q.w);
    return q_make(m * cos(th), m * k * q.x, m * k * q.y, m * k * q.z);
}
static qd q_log(qd q)
{
    const double n = q_norm(q);
    const double s = sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const double th = atan2(s, q.w);
    const double k = s > 0.0 ? th / s : 0.0;
    return q_make(log(n), k * q.x, k * q.y, k * q.z);
}
static qd q_axis_angle(vd axis, double angle)
{
    const vd n = v_scale(axis, 1.0 / v_norm(axis));
    const double s = sin(0.5 * angle);
    return q_make(cos(0.5 * angle), n.x * s, n.y * s, n.z * s);
}
/* R = Rz(yaw) Ry(pitch) Rx(roll) as a product of three axis rotations */
static qd q_euler(double roll, double pitch, double yaw)
{
    const qd qz = q_axis_angle(v_make(0, 0, 1), yaw);
    const qd qy = q_axis_angle(v_make(0, 1, 0), pitch);
    const qd qx = q_axis_angle(v_make(1, 0, 0), roll);
    return q_mul(q_mul(qz, qy), qx);
}
/* matrix from the images of the basis vectors (columns) */
static void q_to_mat(qd q, double m[9])
{
    const qd u = q_unit(q);
    const vd c0 = q_rot(u, v_make(1, 0, 0));
    const vd c1 = q_rot(u, v_make(0, 1, 0));
    const vd c2 = q_rot(u, v_make(0, 0, 1));
    m[0] = c0.x;
    m[3] = c0.y;
    m[6] = c0.z;
    m[1] = c1.x;
    m[4] = c1.y;
    m[7] = c1.z;
    m[2] = c2.x;
    m[5] = c2.y;
    m[8] = c2.z;
}
/* double Shepperd on a (nearly orthonormal) float matrix, normalised, w >= 0 */
static qd mat_to_q(const double m[9])
{
    const double t = m[0] + m[4] + m[8];
    qd q;
    if (t >= m[0] && t >= m[4] && t >= m[8]) {
        const double r = sqrt(1.0 + t);
        q = q_make(0.5 * r, (m[7] - m[5]) / (2 * r), (m[2] - m[6]) / (2 * r), (m[3] - m[1]) / (2 * r));
    } else if (m[0] >= m[4] && m[0] >= m[8]) {
        const double r = sqrt(1.0 + m[0] - m[4] - m[8]);
        q = q_make((m[7] - m[5]) / (2 * r), 0.5 * r, (m[1] + m[3]) / (2 * r), (m[2] + m[6]) / (2 * r));
    } else if (m[4] >= m[8]) {
        const double r = sqrt(1.0 - m[0] + m[4] - m[8]);
        q = q_make((m[2] - m[6]) / (2 * r), (m[1] + m[3]) / (2 * r), 0.5 * r, (m[5] + m[7]) / (2 * r));
    } else {
        const double r = sqrt(1.0 - m[0] - m[4] + m[8]);
        q = q_make((m[3] - m[1]) / (2 * r), (m[2] + m[6]) / (2 * r), (m[5] + m[7]) / (2 * r), 0.5 * r);
    }
    return q_canon(q_unit(q));
}

/* ---- random inputs (already float-representable) ----------------------------------------- */
static qd rand_unit_q(void)
{
    for (;;) {
        const qd q = q_make(urand(), urand(), urand(), urand());
        const double n = q_norm(q);
        if (n > 0.1 && n < 1.0) {
            const qd u = q_unit(q);
            return q_make(fr(u.w), fr(u.x), fr(u.y), fr(u.z));
        }
    }
}
static qd rand_q(double scale)
{
    return q_make(fr(scale * urand()), fr(scale * urand()), fr(scale * urand()), fr(scale * urand()));
}
static vd rand_v(double scale) { return v_make(fr(scale * urand()), fr(scale * urand()), fr(scale * urand())); }

/* ---- row helpers --------------------------------------------------------------------------- */
static row_t *new_row(void)
{
    row_t *r = &g_rows[g_n++];
    memset(r, 0, sizeof *r);
    return r;
}
static void put_q(float *p, qd q)
{
    p[0] = fr(q.w);
    p[1] = fr(q.x);
    p[2] = fr(q.y);
    p[3] = fr(q.z);
}
static void put_v(float *p, vd v)
{
    p[0] = fr(v.x);
    p[1] = fr(v.y);
    p[2] = fr(v.z);
}
static qd get_q(const float *p) { return q_make(p[0], p[1], p[2], p[3]); }
static vd get_v(const float *p) { return v_make(p[0], p[1], p[2]); }
static void out_q(double *o, qd q)
{
    o[0] = q.w;
    o[1] = q.x;
    o[2] = q.y;
    o[3] = q.z;
}
static void out_v(double *o, vd v)
{
    o[0] = v.x;
    o[1] = v.y;
    o[2] = v.z;
}

/* a float literal that round-trips: 9 significant digits, always with a '.' or exponent */
static void print_float(float f)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.9g", (double)f);
    if (strchr(buf, '.') == NULL && strchr(buf, 'e') == NULL && strchr(buf, 'n') == NULL) {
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
    printf("/* %s */\n#define CORE_REF_%s_N %d\n", what, upper, g_n);
    printf("static const core_ref_row_t core_ref_%s[CORE_REF_%s_N] = {\n", name, upper);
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
        printf("}, %d},\n", g_rows[i].st);
    }
    printf("};\n\n");
    g_n = 0;
}

/* ---- tables --------------------------------------------------------------------------------- */
typedef void (*fill_fn)(row_t *r);

static void fill_rows(int n, fill_fn f)
{
    int i;
    for (i = 0; i < n; ++i) {
        f(new_row());
    }
}

static void vec_binary(int op)
{
    int i;
    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        const double sc = (i % 3 == 0) ? 1000.0 : 1.0;
        vd a;
        vd b;
        put_v(r->in, rand_v(sc));
        put_v(r->in + 3, rand_v(1.0));
        a = get_v(r->in);
        b = get_v(r->in + 3);
        switch (op) {
        case 0: out_v(r->out, v_make(a.x + b.x, a.y + b.y, a.z + b.z)); break;
        case 1: out_v(r->out, v_make(a.x - b.x, a.y - b.y, a.z - b.z)); break;
        case 2: r->out[0] = v_dot(a, b); break;
        default: out_v(r->out, v_cross(a, b)); break;
        }
    }
}

static void fill_vec_scale(row_t *r)
{
    vd a;
    double s;
    put_v(r->in, rand_v(10.0));
    r->in[3] = fr(10.0 * urand());
    a = get_v(r->in);
    s = r->in[3];
    out_v(r->out, v_scale(a, s));
}

static void vec_norm_rows(int normalize)
{
    static const double scales[] = {1.0, 1e-3, 1e3, 1e-20, 1e20, 1e-38, 1e38, 1e-42};
    int i;
    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        vd a;
        double n;
        put_v(r->in, rand_v(scales[i % 8]));
        a = get_v(r->in);
        n = v_norm(a);
        if (!(n > 0.0)) { /* all three rounded to zero: redraw at unit scale */
            put_v(r->in, rand_v(1.0));
            a = get_v(r->in);
            n = v_norm(a);
        }
        if (normalize) {
            out_v(r->out, v_scale(a, 1.0 / n));
        } else {
            r->out[0] = n;
        }
    }
}

static void fill_quat_add(row_t *r)
{
    qd a;
    qd b;
    put_q(r->in, rand_q(2.0));
    put_q(r->in + 4, rand_q(2.0));
    a = get_q(r->in);
    b = get_q(r->in + 4);
    out_q(r->out, q_make(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z));
}
static void fill_quat_scale(row_t *r)
{
    put_q(r->in, rand_q(2.0));
    r->in[4] = fr(4.0 * urand());
    out_q(r->out, q_scale(get_q(r->in), r->in[4]));
}
static void fill_quat_mul(row_t *r)
{
    put_q(r->in, rand_q(1.5));
    put_q(r->in + 4, rand_q(1.5));
    out_q(r->out, q_mul(get_q(r->in), get_q(r->in + 4)));
}
static void fill_quat_dot(row_t *r)
{
    qd a;
    qd b;
    put_q(r->in, rand_q(2.0));
    put_q(r->in + 4, rand_q(2.0));
    a = get_q(r->in);
    b = get_q(r->in + 4);
    r->out[0] = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

static void quat_norm_rows(int mode) /* 0 norm, 1 normalize, 2 inverse */
{
    static const double scales[] = {1.0, 0.01, 100.0, 1e-20, 1e20, 1e-38, 1e37, 1e-41};
    int i;
    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        qd q;
        double n;
        const double sc = (mode == 2 && i % 8 >= 5) ? 1.0 : scales[i % 8];
        put_q(r->in, rand_q(sc));
        q = get_q(r->in);
        n = q_norm(q);
        if (mode == 0) {
            r->out[0] = n;
        } else if (mode == 1) {
            out_q(r->out, q_scale(q, 1.0 / n));
        } else {
            out_q(r->out, q_scale(q_conj(q), 1.0 / (n * n)));
        }
    }
}

static void fill_rotate(int inverse)
{
    int i;
    for (i = 0; i < NRANDOM; ++i) {
        row_t *r = new_row();
        qd q;
        put_q(r->in, rand_unit_q());
        put_v(r->in + 4, rand_v(i % 4 == 0 ? 100.0 : 1.0));
        /* the unit input in float is not exactly unit: rotate by its normalised version */
        q = q_unit(get_q(r->in));
        out_v(r->out, q_rot(inverse ? q_conj(q) : q, get_v(r->in + 4)));
    }
}

static void fill_angle_between(row_t *r)
{
    static int k;
    qd a = rand_unit_q();
    qd b;
    qd d;
    const double step[] = {1.0, 1e-3, 1e-6, 3.0};
    const vd ax = rand_v(1.0);
    b = q_mul(a, q_axis_angle(ax, step[k % 4] * 0.5 * (urand() + 1.0)));
    if (k % 5 == 4) {
        b = q_scale(b, -2.5); /* sign and scale must not matter */
    }
    ++k;
    put_q(r->in, a);
    put_q(r->in + 4, b);
    d = q_mul(q_conj(q_unit(get_q(r->in))), q_unit(get_q(r->in + 4)));
    r->out[0] = 2.0 * atan2(sqrt(d.x * d.x + d.y * d.y + d.z * d.z), fabs(d.w));
}

static void fill_canonical(row_t *r)
{
    static int k;
    qd q = rand_q(1.0);
    if (k % 4 == 1) {
        q.w = 0.0;
    } else if (k % 4 == 2) {
        q.w = 0.0;
        q.x = 0.0;
    }
    ++k;
    put_q(r->in, q);
    q = get_q(r->in);
    if (q.w < 0.0 || (q.w == 0.0 && (q.x < 0.0 || (q.x == 0.0 && (q.y < 0.0 || (q.y == 0.0 && q.z < 0.0)))))) {
        q = q_scale(q, -1.0);
    }
    out_q(r->out, q);
}

static void fill_exp(row_t *r)
{
    static int k;
    const double vs[] = {1.0, 3.0, 1e-5, 10.0};
    put_q(r->in, q_make(fr(urand()), 0, 0, 0));
    put_v(r->in + 1, rand_v(vs[k++ % 4]));
    out_q(r->out, q_exp(get_q(r->in)));
}

static void fill_log(row_t *r)
{
    static int k;
    qd q = rand_q(k % 3 == 0 ? 5.0 : 1.0);
    if (k % 6 == 1) { /* near identity */
        q = q_make(fr(0.5 + 0.5 * fabs(urand())), fr(1e-5 * urand()), fr(1e-5 * urand()), fr(1e-5 * urand()));
    } else if (k % 6 == 2) { /* near -identity: angle near pi */
        q = q_make(-1.0, fr(1e-4 * urand()), fr(1e-4 * urand()), fr(1e-4 * urand()));
    }
    ++k;
    put_q(r->in, q);
    out_q(r->out, q_log(get_q(r->in)));
}

static void fill_from_rotvec(row_t *r)
{
    static int k;
    const double scales[] = {1.0, 3.0, 1e-6, 1e-2, 10.0, 1e-9};
    vd v;
    double th;
    put_v(r->in, rand_v(scales[k++ % 6]));
    v = get_v(r->in);
    th = v_norm(v);
    out_q(r->out, q_axis_angle(v, th));
}

static void fill_to_rotvec(row_t *r)
{
    static int k;
    const double ang[] = {1.0, 3.1415, 1e-6, 2.5, 3.14159, 1e-3};
    const vd ax = rand_v(1.0);
    qd q = q_axis_angle(ax, ang[k % 6] * (k % 6 == 0 ? (urand() + 1.0) : 1.0));
    vd v;
    double s;
    double th;
    if (k % 4 == 3) {
        q = q_scale(q, -1.0); /* the same rotation */
    }
    ++k;
    put_q(r->in, q);
    q = q_canon(q_unit(get_q(r->in)));
    v = v_make(q.x, q.y, q.z);
    s = v_norm(v);
    th = 2.0 * atan2(s, q.w);
    out_v(r->out, s > 0.0 ? v_scale(v, th / s) : v);
}

static void fill_integrate(row_t *r)
{
    static int k;
    const double rate[] = {1.0, 10.0, 1e-3, 30.0};
    qd q;
    vd w;
    double dt;
    double th;
    put_q(r->in, rand_unit_q());
    put_v(r->in + 4, rand_v(rate[k % 4]));
    r->in[7] = fr(k % 3 == 0 ? 0.1 : 0.001 + 0.01 * fabs(urand()));
    ++k;
    q = q_unit(get_q(r->in));
    w = get_v(r->in + 4);
    dt = r->in[7];
    th = v_norm(w) * dt;
    out_q(r->out, q_mul(q, q_axis_angle(w, th)));
}

static void fill_two_vectors(row_t *r)
{
    static int k;
    vd a = rand_v(k % 3 == 0 ? 50.0 : 1.0);
    vd b = rand_v(1.0);
    vd c;
    double ang;
    if (k % 6 == 1) { /* nearly parallel */
        b = v_make(a.x + 1e-4 * urand(), a.y + 1e-4 * urand(), a.z + 1e-4 * urand());
    } else if (k % 6 == 2) { /* nearly antiparallel, about 1e-2 rad from pi */
        b = v_make(-a.x + 1e-2 * urand(), -a.y + 1e-2 * urand(), -a.z + 1e-2 * urand());
    }
    ++k;
    put_v(r->in, a);
    put_v(r->in + 3, b);
    a = get_v(r->in);
    b = get_v(r->in + 3);
    c = v_cross(a, b);
    ang = atan2(v_norm(c), v_dot(a, b));
    out_q(r->out, q_axis_angle(c, ang));
}

static void fill_to_mat3(row_t *r)
{
    static int k;
    put_q(r->in, k++ % 3 == 0 ? rand_q(3.0) : rand_unit_q());
    q_to_mat(get_q(r->in), r->out);
}

static void fill_from_mat3(row_t *r)
{
    static int k;
    double m[9];
    double mf[9];
    int i;
    qd q;
    /* cycle through the four Shepperd branches: small rotation, half turns about x, y, z */
    switch (k % 4) {
    case 0: q = rand_unit_q(); break;
    case 1: q = q_axis_angle(v_make(1.0, 0.05 * urand(), 0.05 * urand()), 3.1 + 0.04 * urand()); break;
    case 2: q = q_axis_angle(v_make(0.05 * urand(), 1.0, 0.05 * urand()), 3.1 + 0.04 * urand()); break;
    default: q = q_axis_angle(v_make(0.05 * urand(), 0.05 * urand(), 1.0), 3.1 + 0.04 * urand()); break;
    }
    ++k;
    q_to_mat(q, m);
    for (i = 0; i < 9; ++i) {
        r->in[i] = fr(m[i]);
        mf[i] = r->in[i];
    }
    out_q(r->out, mat_to_q(mf));
}

static void fill_from_axis_angle(row_t *r)
{
    static int k;
    const double ang[] = {1.0, 3.14159, 1e-6, -2.0, 5.0, 0.0};
    put_v(r->in, rand_v(k % 2 ? 7.0 : 1.0));
    r->in[3] = fr(ang[k % 6] * (k % 6 == 0 ? 2.0 * urand() : 1.0));
    ++k;
    out_q(r->out, q_axis_angle(get_v(r->in), r->in[3]));
}

static void fill_to_axis_angle(row_t *r)
{
    static int k;
    const double ang[] = {1.0, 3.1415926, 1e-6, 2.5, 3.14, 1e-3};
    qd q = q_axis_angle(rand_v(1.0), ang[k % 6]);
    vd v;
    double s;
    if (k % 4 == 3) {
        q = q_scale(q, -0.75);
    }
    ++k;
    put_q(r->in, q);
    q = q_canon(q_unit(get_q(r->in)));
    v = v_make(q.x, q.y, q.z);
    s = v_norm(v);
    out_v(r->out, v_scale(v, 1.0 / s));
    r->out[3] = 2.0 * atan2(s, q.w);
}

static void fill_from_euler(row_t *r)
{
    r->in[0] = fr(PI * urand());
    r->in[1] = fr(0.5 * PI * urand());
    r->in[2] = fr(PI * urand());
    out_q(r->out, q_euler(r->in[0], r->in[1], r->in[2]));
}

static void fill_to_euler(row_t *r)
{
    static int k;
    double m[9];
    /* pitch within 80 deg: away from gimbal lock (a separate test covers the lock) */
    qd q = q_euler(PI * urand(), 0.44 * PI * urand(), PI * urand());
    if (k++ % 3 == 2) {
        q = q_scale(q, -1.3);
    }
    put_q(r->in, q);
    q_to_mat(get_q(r->in), m);
    r->out[0] = atan2(m[7], m[8]);
    r->out[1] = asin(-m[6]);
    r->out[2] = atan2(m[3], m[0]);
}

static void fill_from_gravity(row_t *r)
{
    static int k;
    const int frame = k % 3; /* 0 ENU, 1 NED, 2 NWU */
    const double up = frame == 1 ? -1.0 : 1.0;
    vd a = rand_v(10.0);
    vd u;
    if (k / 3 == 0) { /* level, at rest: specific force points up */
        a = v_make(0.0, 0.0, up * 9.80665);
    } else if (k / 3 == 1) { /* upside down */
        a = v_make(0.0, 0.0, -up * 9.80665);
    }
    ++k;
    put_v(r->in, a);
    r->in[3] = (float)frame;
    a = get_v(r->in);
    u = v_scale(a, up / v_norm(a));
    out_q(r->out, q_euler(atan2(u.y, u.z), atan2(-u.x, sqrt(u.y * u.y + u.z * u.z)), 0.0));
}

static void fill_interp(row_t *r, int slerp)
{
    static int k;
    const double t_fixed[] = {0.0, 1.0, 0.5, 0.25, 1.5, -0.5};
    qd a = rand_unit_q();
    qd b = k % 5 == 1 ? q_mul(a, q_axis_angle(rand_v(1.0), 1e-5)) : rand_unit_q();
    qd ua;
    qd ub;
    double t;
    if (k % 5 == 2) {
        b = q_scale(b, -1.0);
    }
    put_q(r->in, a);
    put_q(r->in + 4, b);
    r->in[8] = fr(k < 6 ? t_fixed[k] : 0.5 * (urand() + 1.0));
    ++k;
    ua = q_unit(get_q(r->in));
    ub = q_unit(get_q(r->in + 4));
    t = r->in[8];
    if (ua.w * ub.w + ua.x * ub.x + ua.y * ub.y + ua.z * ub.z < 0.0) {
        ub = q_scale(ub, -1.0);
    }
    if (slerp) {
        const qd l = q_log(q_mul(q_conj(ua), ub));
        out_q(r->out, q_mul(ua, q_exp(q_make(0.0, t * l.x, t * l.y, t * l.z))));
    } else {
        const qd m = q_make((1 - t) * ua.w + t * ub.w, (1 - t) * ua.x + t * ub.x,
                            (1 - t) * ua.y + t * ub.y, (1 - t) * ua.z + t * ub.z);
        out_q(r->out, q_unit(m));
    }
}
static void fill_slerp(row_t *r) { fill_interp(r, 1); }
static void fill_nlerp(row_t *r) { fill_interp(r, 0); }

int main(void)
{
    printf("/* GENERATED by test/gen/gen_core_ref.c (make core-ref). Do not edit.\n"
           " * Double-precision reference vectors for the float32 core, computed from the\n"
           " * float-rounded inputs shown. in[]: inputs, out[]: expected outputs, st: status. */\n"
           "#ifndef IMUQ_TEST_CORE_REF_H\n#define IMUQ_TEST_CORE_REF_H\n\n"
           "typedef struct {\n    float in[%d];\n    double out[%d];\n    int st;\n} core_ref_row_t;\n\n",
           NIN, NOUT);

    vec_binary(0);
    emit("vec3_add", "in: a[3] b[3]; out: a + b", 6, 3);
    vec_binary(1);
    emit("vec3_sub", "in: a[3] b[3]; out: a - b", 6, 3);
    fill_rows(NRANDOM, fill_vec_scale);
    emit("vec3_scale", "in: a[3] s; out: s a", 4, 3);
    vec_binary(2);
    emit("vec3_dot", "in: a[3] b[3]; out: a . b", 6, 1);
    vec_binary(3);
    emit("vec3_cross", "in: a[3] b[3]; out: a x b", 6, 3);
    vec_norm_rows(0);
    emit("vec3_norm", "in: a[3] (tiny to huge); out: |a|", 3, 1);
    vec_norm_rows(1);
    emit("vec3_normalize", "in: a[3] (tiny to huge); out: a / |a|", 3, 3);

    fill_rows(NRANDOM, fill_quat_add);
    emit("quat_add", "in: a[4] b[4]; out: a + b", 8, 4);
    fill_rows(NRANDOM, fill_quat_scale);
    emit("quat_scale", "in: q[4] s; out: s q", 5, 4);
    fill_rows(NRANDOM, fill_quat_mul);
    emit("quat_mul", "in: a[4] b[4]; out: Hamilton product a b", 8, 4);
    fill_rows(NRANDOM, fill_quat_dot);
    emit("quat_dot", "in: a[4] b[4]; out: a . b", 8, 1);
    quat_norm_rows(0);
    emit("quat_norm", "in: q[4] (tiny to huge); out: |q|", 4, 1);
    quat_norm_rows(1);
    emit("quat_normalize", "in: q[4] (tiny to huge); out: q / |q|", 4, 4);
    quat_norm_rows(2);
    emit("quat_inverse", "in: q[4]; out: q* / |q|^2", 4, 4);
    fill_rotate(0);
    emit("quat_rotate", "in: q[4] (unit) v[3]; out: q (0, v) q* by two Hamilton products", 7, 3);
    fill_rotate(1);
    emit("quat_rotate_inv", "in: q[4] (unit) v[3]; out: q* (0, v) q", 7, 3);
    fill_rows(NRANDOM, fill_angle_between);
    emit("quat_angle_between", "in: a[4] b[4]; out: angle of a* b in [0, pi]", 8, 1);
    fill_rows(NRANDOM, fill_canonical);
    emit("quat_canonical", "in: q[4]; out: +/-q with the first non-zero component positive", 4, 4);
    fill_rows(NRANDOM, fill_exp);
    emit("quat_exp", "in: q[4]; out: exp(q)", 4, 4);
    fill_rows(NRANDOM, fill_log);
    emit("quat_log", "in: q[4]; out: log(q)", 4, 4);
    fill_rows(NRANDOM, fill_from_rotvec);
    emit("quat_from_rotvec", "in: rv[3]; out: unit quaternion of axis-angle rv", 3, 4);
    fill_rows(NRANDOM, fill_to_rotvec);
    emit("quat_to_rotvec", "in: q[4]; out: rotation vector, angle in [0, pi]", 4, 3);
    fill_rows(NRANDOM, fill_integrate);
    emit("quat_integrate", "in: q[4] omega[3] dt; out: q (x) exp(omega dt / 2)", 8, 4);
    fill_rows(NRANDOM, fill_two_vectors);
    emit("quat_from_two_vectors", "in: from[3] to[3]; out: shortest arc (axis from x to)", 6, 4);

    fill_rows(NRANDOM, fill_to_mat3);
    emit("quat_to_mat3", "in: q[4]; out: row-major matrix from the rotated basis vectors", 4, 9);
    fill_rows(NRANDOM, fill_from_mat3);
    emit("quat_from_mat3", "in: m[9] row-major; out: quaternion with w >= 0", 9, 4);
    fill_rows(NRANDOM, fill_from_axis_angle);
    emit("quat_from_axis_angle", "in: axis[3] angle; out: unit quaternion", 4, 4);
    fill_rows(NRANDOM, fill_to_axis_angle);
    emit("quat_to_axis_angle", "in: q[4]; out: axis[3] angle", 4, 4);
    fill_rows(NRANDOM, fill_from_euler);
    emit("quat_from_euler", "in: roll pitch yaw; out: qz(yaw) qy(pitch) qx(roll)", 3, 4);
    fill_rows(NRANDOM, fill_to_euler);
    emit("quat_to_euler", "in: q[4], |pitch| < 80 deg; out: roll pitch yaw from the matrix", 4, 3);
    fill_rows(NRANDOM, fill_from_gravity);
    emit("quat_from_gravity", "in: acc[3] frame (0 ENU, 1 NED, 2 NWU); out: yaw-free tilt", 4, 4);

    fill_rows(NRANDOM, fill_slerp);
    emit("quat_slerp", "in: a[4] b[4] t; out: a (a* b)^t on the shortest path", 9, 4);
    fill_rows(NRANDOM, fill_nlerp);
    emit("quat_nlerp", "in: a[4] b[4] t; out: normalised (1 - t) a + t b, shortest path", 9, 4);

    printf("#endif /* IMUQ_TEST_CORE_REF_H */\n");
    return 0;
}
