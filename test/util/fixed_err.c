/* Error measurement of the fixed-point path against double references (see fixed_err.h).
 * Inputs come from a local xorshift64* generator with a fixed seed per operation, so every
 * figure is reproducible and independent of the order in which operations run. */
#include "fixed_err.h"

#include <math.h>
#include <string.h>

#include "imuq/fixed.h"
#include "imuq/quat_q30.h"

#define Q30 1073741824.0     /* 2^30 */
#define Q29 536870912.0      /* 2^29 */
#define Q25 33554432.0       /* 2^25 */
#define Q16 65536.0          /* 2^16 */
#define Q32 4294967296.0     /* 2^32 */
#define PI_D 3.14159265358979323846

/* ---- PRNG ------------------------------------------------------------------------------ */
typedef struct rng {
    uint64_t s;
} rng_t;

static void rng_seed(rng_t *r, uint64_t seed)
{
    r->s = seed ^ 0x9E3779B97F4A7C15ull;
    if (r->s == 0u) {
        r->s = 1u;
    }
}

static uint64_t rng_u64(rng_t *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * 2685821657736338717ull;
}

static uint32_t rng_u32(rng_t *r) { return (uint32_t)(rng_u64(r) >> 32); }

/* Full-range int32 without implementation-defined conversion. */
static int32_t rng_i32(rng_t *r)
{
    const uint32_t u = rng_u32(r);
    return u >= 0x80000000u ? (int32_t)(u - 0x80000000u) + INT32_MIN : (int32_t)u;
}

/* Uniform double in [0, 1). */
static double rng_unit(rng_t *r) { return (double)(rng_u64(r) >> 11) * (1.0 / 9007199254740992.0); }

/* Uniform double in [a, b). */
static double rng_range(rng_t *r, double a, double b) { return a + (b - a) * rng_unit(r); }

/* ---- helpers --------------------------------------------------------------------------- */
static double round_d(double x) { return floor(x + 0.5); }

static double clamp32(double x)
{
    return x > 2147483647.0 ? 2147483647.0 : (x < -2147483648.0 ? -2147483648.0 : x);
}

/* Nearest int32 (saturating) of a double. */
static int32_t to_i32(double x)
{
    return (int32_t)clamp32(round_d(x));
}

static void record(fxe_stats_t *st, double err, double ref, double got)
{
    st->n++;
    st->sum_sq += err * err;
    if (err > st->max_err || st->n == 1u) {
        if (err >= st->max_err) {
            st->max_err = err;
            st->worst_ref = ref;
            st->worst_got = got;
        }
    }
}

static void note_inputs(fxe_stats_t *st, double err_before, const int32_t *in, unsigned k)
{
    unsigned i;
    if (st->max_err > err_before) {
        for (i = 0u; i < 8u; ++i) {
            st->worst[i] = i < k ? in[i] : 0;
        }
    }
}

static const int32_t k_bound[] = {INT32_MIN,         INT32_MIN + 1, -(1 << 30) - 1, -(1 << 30),
                                  -(1 << 30) + 1,    -2,            -1,             0,
                                  1,                 2,             (1 << 30) - 1,  1 << 30,
                                  (1 << 30) + 1,     INT32_MAX - 1, INT32_MAX};
#define N_BOUND (sizeof k_bound / sizeof k_bound[0])

/* Boundary quaternion number i (< N_BOUND^2), from the boundary values. */
static imuq_quat_q30_t bound_quat(unsigned i)
{
    const unsigned a = i % N_BOUND;
    const unsigned b = i / N_BOUND;
    imuq_quat_q30_t q;
    q.w = k_bound[a];
    q.x = k_bound[b];
    q.y = k_bound[(a + b) % N_BOUND];
    q.z = k_bound[(a * b + 1u) % N_BOUND];
    return q;
}
#define N_BOUND_QUAT (N_BOUND * N_BOUND)

/* Number of boundary quaternions used: all of them on the host, a stride on small runs. */
static unsigned bound_stride(unsigned long n_random)
{
    return n_random >= 10000u ? 1u : 7u;
}

typedef struct qd {
    double w, x, y, z;
} qd_t;

static qd_t qd_of(imuq_quat_q30_t q)
{
    qd_t r;
    r.w = q.w / Q30;
    r.x = q.x / Q30;
    r.y = q.y / Q30;
    r.z = q.z / Q30;
    return r;
}

static qd_t qd_mul(qd_t a, qd_t b)
{
    qd_t r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return r;
}

static double qd_norm(qd_t q) { return sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }

static qd_t qd_scale(qd_t q, double s)
{
    qd_t r;
    r.w = q.w * s;
    r.x = q.x * s;
    r.y = q.y * s;
    r.z = q.z * s;
    return r;
}

static qd_t qd_normalize(qd_t q) { return qd_scale(q, 1.0 / qd_norm(q)); }

/* Random unit quaternion (uniform on S^3), quantised to Q1.30. */
static imuq_quat_q30_t rand_unit_quat(rng_t *r)
{
    qd_t d;
    double n;
    imuq_quat_q30_t q;
    do {
        d.w = rng_range(r, -1.0, 1.0);
        d.x = rng_range(r, -1.0, 1.0);
        d.y = rng_range(r, -1.0, 1.0);
        d.z = rng_range(r, -1.0, 1.0);
        n = qd_norm(d);
    } while (n > 1.0 || n < 1e-3);
    d = qd_scale(d, 1.0 / n);
    q.w = to_i32(d.w * Q30);
    q.x = to_i32(d.x * Q30);
    q.y = to_i32(d.y * Q30);
    q.z = to_i32(d.z * Q30);
    return q;
}

/* Error in LSB of fixed-point component got against the double reference ref (already in
 * LSB units), with the reference saturated like the function under test. */
static void rec_lsb(fxe_stats_t *st, int32_t got, double ref_lsb, const int32_t *in, unsigned k)
{
    const double before = st->max_err;
    const double ref = clamp32(ref_lsb);
    record(st, fabs((double)got - ref), ref, (double)got);
    note_inputs(st, before, in, k);
}

static void rec_abs(fxe_stats_t *st, double got, double ref, const int32_t *in, unsigned k)
{
    const double before = st->max_err;
    record(st, fabs(got - ref), ref, got);
    note_inputs(st, before, in, k);
}

/* Angle difference wrapped into [-pi, pi], absolute. */
static double ang_diff(double a, double b)
{
    double d = a - b;
    while (d > PI_D) {
        d -= 2.0 * PI_D;
    }
    while (d < -PI_D) {
        d += 2.0 * PI_D;
    }
    return fabs(d);
}

static void rec_ang(fxe_stats_t *st, int32_t got_q29, double ref, const int32_t *in, unsigned k)
{
    const double before = st->max_err;
    const double got = got_q29 / Q29;
    record(st, ang_diff(got, ref), ref, got);
    note_inputs(st, before, in, k);
}

/* Rotation angle between two quaternions (double; q and -q equal). */
static double qd_angle(qd_t a, qd_t b)
{
    const qd_t ca = {a.w, -a.x, -a.y, -a.z};
    const qd_t d = qd_mul(ca, b);
    const double v = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return 2.0 * atan2(v, fabs(d.w));
}

/* Compares the four components of got with ref (unit-scale double quaternion), in LSB. */
static void rec_quat(fxe_stats_t *st, imuq_quat_q30_t got, qd_t ref, const int32_t *in,
                     unsigned k)
{
    rec_lsb(st, got.w, ref.w * Q30, in, k);
    rec_lsb(st, got.x, ref.x * Q30, in, k);
    rec_lsb(st, got.y, ref.y * Q30, in, k);
    rec_lsb(st, got.z, ref.z * Q30, in, k);
}

/* Rotation matrix of the unit quaternion q/|q| (double). */
static void qd_mat(qd_t q, double m[9])
{
    const qd_t u = qd_normalize(q);
    const double w = u.w, x = u.x, y = u.y, z = u.z;
    m[0] = 1.0 - 2.0 * (y * y + z * z);
    m[1] = 2.0 * (x * y - w * z);
    m[2] = 2.0 * (x * z + w * y);
    m[3] = 2.0 * (x * y + w * z);
    m[4] = 1.0 - 2.0 * (x * x + z * z);
    m[5] = 2.0 * (y * z - w * x);
    m[6] = 2.0 * (x * z - w * y);
    m[7] = 2.0 * (y * z + w * x);
    m[8] = 1.0 - 2.0 * (x * x + y * y);
}

static void pack_q(int32_t *in, imuq_quat_q30_t q)
{
    in[0] = q.w;
    in[1] = q.x;
    in[2] = q.y;
    in[3] = q.z;
}

/* ---- primitives ------------------------------------------------------------------------ */

static void run_add_sat(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned a;
    unsigned b;
    rng_seed(&r, 1u);
    for (i = 0u; i < n; ++i) {
        const int32_t x = rng_i32(&r);
        const int32_t y = (i & 1u) ? rng_i32(&r) : imuq_asr_i32(rng_i32(&r), rng_u32(&r) % 32u);
        const int32_t in[2] = {x, y};
        rec_lsb(st, imuq_add_sat_i32(x, y), (double)x + (double)y, in, 2u);
        rec_lsb(st, imuq_sub_sat_i32(x, y), (double)x - (double)y, in, 2u);
        st->cases++;
    }
    for (a = 0u; a < N_BOUND; ++a) {
        for (b = 0u; b < N_BOUND; ++b) {
            const int32_t in[2] = {k_bound[a], k_bound[b]};
            rec_lsb(st, imuq_add_sat_i32(in[0], in[1]), (double)in[0] + (double)in[1], in, 2u);
            rec_lsb(st, imuq_sub_sat_i32(in[0], in[1]), (double)in[0] - (double)in[1], in, 2u);
            rec_lsb(st, imuq_neg_sat_i32(in[0]), -(double)in[0], in, 1u);
            rec_lsb(st, imuq_abs_sat_i32(in[0]), fabs((double)in[0]), in, 1u);
            st->cases++;
        }
    }
}

static void run_mul_q30(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned a;
    unsigned b;
    rng_seed(&r, 2u);
    for (i = 0u; i < n; ++i) {
        const int32_t x = rng_i32(&r);
        const int32_t y = (i & 1u) ? rng_i32(&r) : imuq_asr_i32(rng_i32(&r), 1u + rng_u32(&r) % 31u);
        const int32_t in[2] = {x, y};
        rec_lsb(st, imuq_mul_q30(x, y), (double)x * (double)y / Q30, in, 2u);
        st->cases++;
    }
    for (a = 0u; a < N_BOUND; ++a) {
        for (b = 0u; b < N_BOUND; ++b) {
            const int32_t in[2] = {k_bound[a], k_bound[b]};
            rec_lsb(st, imuq_mul_q30(in[0], in[1]), (double)in[0] * (double)in[1] / Q30, in, 2u);
            st->cases++;
        }
    }
}

static void run_mul_q16(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned a;
    unsigned b;
    rng_seed(&r, 3u);
    for (i = 0u; i < n; ++i) {
        const int32_t x = imuq_asr_i32(rng_i32(&r), rng_u32(&r) % 24u);
        const int32_t y = imuq_asr_i32(rng_i32(&r), rng_u32(&r) % 24u);
        const int32_t in[2] = {x, y};
        rec_lsb(st, imuq_mul_q16(x, y), (double)x * (double)y / Q16, in, 2u);
        st->cases++;
    }
    for (a = 0u; a < N_BOUND; ++a) {
        for (b = 0u; b < N_BOUND; ++b) {
            const int32_t in[2] = {k_bound[a], k_bound[b]};
            rec_lsb(st, imuq_mul_q16(in[0], in[1]), (double)in[0] * (double)in[1] / Q16, in, 2u);
            st->cases++;
        }
    }
}

/* isqrt: the error is 1 when r^2 <= x < (r + 1)^2 fails, else 0 (exact check on integers). */
static void run_isqrt(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    static const uint64_t edges[] = {0u,           1u,          2u,          3u,
                                     4u,           0xFFFFFFFFu, 0x100000000ull,
                                     0xFFFFFFFE00000001ull, 0xFFFFFFFE00000000ull,
                                     UINT64_MAX,   UINT64_MAX - 1u};
    rng_seed(&r, 4u);
    for (i = 0u; i < n + sizeof edges / sizeof edges[0]; ++i) {
        const uint64_t x = i < n ? rng_u64(&r) >> (rng_u32(&r) % 64u) : edges[i - n];
        const uint32_t x32 = (uint32_t)(x >> (rng_u32(&r) % 2u ? 32 : 0));
        const uint32_t s64 = imuq_isqrt_u64(x);
        const uint32_t s32 = imuq_isqrt_u32(x32);
        const int ok64 = (uint64_t)s64 * s64 <= x && x - (uint64_t)s64 * s64 <= 2u * (uint64_t)s64;
        const int ok32 = (uint64_t)s32 * s32 <= x32 &&
                         (uint64_t)x32 - (uint64_t)s32 * s32 <= 2u * (uint64_t)s32;
        const int32_t in[2] = {(int32_t)(uint32_t)(x >> 33), (int32_t)(x32 >> 1)};
        rec_abs(st, ok64 ? 0.0 : 1.0, 0.0, in, 2u);
        rec_abs(st, ok32 ? 0.0 : 1.0, 0.0, in, 2u);
        st->cases++;
    }
}

static void run_sqrt_q30(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned b;
    rng_seed(&r, 5u);
    for (i = 0u; i < n; ++i) {
        const int32_t x = (int32_t)(rng_u32(&r) >> (1u + rng_u32(&r) % 31u));
        const int32_t in[1] = {x};
        rec_lsb(st, imuq_sqrt_q30(x), sqrt((double)x * Q30), in, 1u);
        st->cases++;
    }
    for (b = 0u; b < N_BOUND; ++b) {
        const int32_t in[1] = {k_bound[b]};
        const double ref = k_bound[b] <= 0 ? 0.0 : sqrt((double)k_bound[b] * Q30);
        rec_lsb(st, imuq_sqrt_q30(k_bound[b]), ref, in, 1u);
        st->cases++;
    }
}

/* rsqrt_q30 over its documented range [0.25, 2), and the saturation below it. */
static void run_rsqrt_q30(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned b;
    static const int32_t extra[] = {(1 << 28) - 1, 1 << 28, (1 << 28) + 1, (1 << 29) - 1,
                                    1 << 29,       (1 << 30) - 1, (1 << 30) + 1};
    rng_seed(&r, 6u);
    for (i = 0u; i < n; ++i) {
        const int32_t x = (1 << 28) + (int32_t)(rng_u32(&r) % (0x80000000u - (1u << 28)));
        const int32_t in[1] = {x};
        rec_lsb(st, imuq_rsqrt_q30(x), Q30 / sqrt((double)x / Q30), in, 1u);
        st->cases++;
    }
    for (b = 0u; b < N_BOUND + sizeof extra / sizeof extra[0]; ++b) {
        const int32_t x = b < N_BOUND ? k_bound[b] : extra[b - N_BOUND];
        const int32_t in[1] = {x};
        const double ref = x < (1 << 28) ? 2147483647.0 : Q30 / sqrt((double)x / Q30);
        rec_lsb(st, imuq_rsqrt_q30(x), ref, in, 1u);
        st->cases++;
    }
}

/* rsqrt_u64: error of the mantissa in its LSB (2^-30 of [1, 2]). */
static void run_rsqrt_u64(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    static const uint64_t edges[] = {1u, 2u, 3u, 4u, UINT64_MAX, UINT64_MAX - 1u,
                                     (uint64_t)1 << 62, ((uint64_t)1 << 62) - 1u,
                                     (uint64_t)1 << 60, ((uint64_t)1 << 60) + 1u,
                                     ((uint64_t)1 << 60) - 1u, (uint64_t)1 << 63};
    rng_seed(&r, 7u);
    for (i = 0u; i < n + sizeof edges / sizeof edges[0]; ++i) {
        uint64_t x = i < n ? rng_u64(&r) >> (rng_u32(&r) % 64u) : edges[i - n];
        int e = 0;
        uint32_t m;
        double ref;
        int32_t in[2];
        if (i < n && (i & 3u) == 0u) {
            /* nearly unit quaternion norms: 2^60 (1 + eps) */
            x = ((uint64_t)1 << 60) + (uint64_t)(rng_u32(&r) >> 8) * (rng_u32(&r) % 2u ? 1u : 0u);
        }
        if (x == 0u) {
            x = 1u;
        }
        m = imuq_rsqrt_u64(x, &e);
        ref = ldexp(1.0 / sqrt((double)x), 30 + e);
        in[0] = (int32_t)(uint32_t)(x >> 33);
        in[1] = (int32_t)((uint32_t)x >> 1);
        rec_abs(st, (double)m, ref, in, 2u);
        if (m < (1u << 30) || m > (1u << 31)) {
            st->failures++;
        }
        st->cases++;
    }
}

static void run_sincos(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned b;
    static const int32_t extra[] = {IMUQ_ANGLE_Q29_PI,      -IMUQ_ANGLE_Q29_PI,
                                    IMUQ_ANGLE_Q29_HALF_PI, -IMUQ_ANGLE_Q29_HALF_PI,
                                    421657428,              -421657428, /* pi/4 */
                                    1264972285,             -1264972285, /* 3 pi/4 */
                                    IMUQ_ANGLE_Q29_HALF_PI + 1, IMUQ_ANGLE_Q29_PI - 1};
    rng_seed(&r, 8u);
    for (i = 0u; i < n + N_BOUND + sizeof extra / sizeof extra[0]; ++i) {
        const int32_t a = i < n ? rng_i32(&r) : (i < n + N_BOUND ? k_bound[i - n] : extra[i - n - N_BOUND]);
        int32_t s;
        int32_t c;
        const int32_t in[1] = {a};
        imuq_sincos_q30(a, &s, &c);
        rec_abs(st, s / Q30, sin(a / Q29), in, 1u);
        rec_abs(st, c / Q30, cos(a / Q29), in, 1u);
        if (s != imuq_sin_q30(a) || c != imuq_cos_q30(a)) {
            st->failures++;
        }
        st->cases++;
    }
    (void)b;
}

static void run_atan2(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned a;
    unsigned b;
    rng_seed(&r, 9u);
    for (i = 0u; i < n; ++i) {
        int32_t y = rng_i32(&r);
        int32_t x = rng_i32(&r);
        int32_t in[2];
        if ((i & 3u) == 1u) {
            y = imuq_asr_i32(y, rng_u32(&r) % 32u); /* small angles / large ratios */
        } else if ((i & 3u) == 2u) {
            x = imuq_asr_i32(x, rng_u32(&r) % 32u);
            y = imuq_asr_i32(y, rng_u32(&r) % 32u);
        }
        in[0] = y;
        in[1] = x;
        rec_ang(st, imuq_atan2_q29(y, x), (x == 0 && y == 0) ? 0.0 : atan2((double)y, (double)x),
                in, 2u);
        st->cases++;
    }
    for (a = 0u; a < N_BOUND; ++a) {
        for (b = 0u; b < N_BOUND; ++b) {
            const int32_t in[2] = {k_bound[a], k_bound[b]};
            const double ref =
                (in[0] == 0 && in[1] == 0) ? 0.0 : atan2((double)in[0], (double)in[1]);
            rec_ang(st, imuq_atan2_q29(in[0], in[1]), ref, in, 2u);
            st->cases++;
        }
    }
}

static void run_asin_acos(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    rng_seed(&r, 10u);
    for (i = 0u; i < n + N_BOUND; ++i) {
        int32_t x = i < n ? (int32_t)(rng_u32(&r) % 0x80000001u) - (1 << 30) : k_bound[i - n];
        double xd;
        int32_t in[1];
        if (i < n && (i & 3u) == 0u) {
            /* near +/-1, where asin is steep */
            x = (x < 0 ? -(1 << 30) : (1 << 30)) - (x < 0 ? -1 : 1) * (int32_t)(rng_u32(&r) >> (8u + rng_u32(&r) % 24u));
        }
        in[0] = x;
        xd = x / Q30;
        if (xd > 1.0) {
            xd = 1.0;
        } else if (xd < -1.0) {
            xd = -1.0;
        }
        rec_ang(st, imuq_asin_q29(x), asin(xd), in, 1u);
        rec_ang(st, imuq_acos_q29(x), acos(xd), in, 1u);
        st->cases++;
    }
}

static void run_dt(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    static const uint32_t edges[] = {0u, 1u, 999999u, 1000000u, 1000001u, UINT32_MAX, 10000u};
    rng_seed(&r, 11u);
    for (i = 0u; i < n + sizeof edges / sizeof edges[0]; ++i) {
        const uint32_t us = i < n ? rng_u32(&r) % 1000000u : edges[i - n];
        const double ref = us >= 1000000u ? 4294967295.0 : (double)us * Q32 / 1e6;
        const int32_t in[1] = {(int32_t)(us >> 1)};
        rec_abs(st, (double)imuq_dt_from_us_q32(us), ref, in, 1u);
        st->cases++;
    }
}

static imuq_vec3_q30_t rand_vec_any(rng_t *r)
{
    imuq_vec3_q30_t v;
    const unsigned sh = rng_u32(r) % 31u;
    v.x = imuq_asr_i32(rng_i32(r), sh);
    v.y = imuq_asr_i32(rng_i32(r), sh);
    v.z = imuq_asr_i32(rng_i32(r), sh);
    return v;
}

static void run_vec3_normalize(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    const unsigned long nb = N_BOUND * N_BOUND * N_BOUND;
    rng_seed(&r, 12u);
    for (i = 0u; i < n + nb; ++i) {
        imuq_vec3_q30_t v;
        imuq_vec3_q30_t o;
        double len;
        int32_t in[3];
        imuq_status_t s;
        if (i < n) {
            v = rand_vec_any(&r);
        } else {
            const unsigned long k = i - n;
            v.x = k_bound[k % N_BOUND];
            v.y = k_bound[(k / N_BOUND) % N_BOUND];
            v.z = k_bound[k / (N_BOUND * N_BOUND)];
        }
        in[0] = v.x;
        in[1] = v.y;
        in[2] = v.z;
        s = imuq_vec3_normalize_q30(v, &o);
        len = sqrt((double)v.x * v.x + (double)v.y * v.y + (double)v.z * v.z);
        if (!(len > 0.0)) {
            if (s != IMUQ_ERR_DEGENERATE || o.x != 0 || o.y != 0 || o.z != 0) {
                st->failures++;
            }
            continue;
        }
        if (s != IMUQ_OK) {
            st->failures++;
        }
        rec_lsb(st, o.x, v.x / len * Q30, in, 3u);
        rec_lsb(st, o.y, v.y / len * Q30, in, 3u);
        rec_lsb(st, o.z, v.z / len * Q30, in, 3u);
        st->cases++;
    }
}

static void run_vec3_dot_cross(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    const unsigned long nb = N_BOUND * N_BOUND;
    rng_seed(&r, 13u);
    for (i = 0u; i < n + nb; ++i) {
        imuq_vec3_q30_t a;
        imuq_vec3_q30_t b;
        imuq_vec3_q30_t c;
        int32_t in[6];
        if (i < n) {
            a = rand_vec_any(&r);
            b = rand_vec_any(&r);
        } else {
            const unsigned long k = i - n;
            a.x = k_bound[k % N_BOUND];
            a.y = k_bound[k / N_BOUND];
            a.z = k_bound[(k + 3u) % N_BOUND];
            b.x = k_bound[(k * 7u) % N_BOUND];
            b.y = k_bound[(k / N_BOUND + 5u) % N_BOUND];
            b.z = k_bound[(k * 3u + 1u) % N_BOUND];
        }
        in[0] = a.x;
        in[1] = a.y;
        in[2] = a.z;
        in[3] = b.x;
        in[4] = b.y;
        in[5] = b.z;
        c = imuq_vec3_cross_q30(a, b);
        rec_lsb(st, imuq_vec3_dot_q30(a, b),
                ((double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z) / Q30, in, 6u);
        rec_lsb(st, c.x, ((double)a.y * b.z - (double)a.z * b.y) / Q30, in, 6u);
        rec_lsb(st, c.y, ((double)a.z * b.x - (double)a.x * b.z) / Q30, in, 6u);
        rec_lsb(st, c.z, ((double)a.x * b.y - (double)a.y * b.x) / Q30, in, 6u);
        st->cases++;
    }
}

/* ---- quaternions ----------------------------------------------------------------------- */

/* Random quaternion for the product: unit (3 in 4) or any int32 components. */
static imuq_quat_q30_t rand_quat_mix(rng_t *r, unsigned long i)
{
    imuq_quat_q30_t q;
    if ((i & 3u) != 3u) {
        return rand_unit_quat(r);
    }
    q.w = rng_i32(r);
    q.x = rng_i32(r);
    q.y = rng_i32(r);
    q.z = rng_i32(r);
    return q;
}

static void run_quat_mul(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned a;
    unsigned b;
    const unsigned stride = bound_stride(n);
    int32_t in[8];
    rng_seed(&r, 20u);
    for (i = 0u; i < n; ++i) {
        const imuq_quat_q30_t qa = rand_quat_mix(&r, i);
        const imuq_quat_q30_t qb = rand_quat_mix(&r, i >> 2);
        pack_q(in, qa);
        pack_q(in + 4, qb);
        rec_quat(st, imuq_quat_mul_q30(qa, qb), qd_mul(qd_of(qa), qd_of(qb)), in, 8u);
        st->cases++;
    }
    for (a = 0u; a < N_BOUND_QUAT; a += stride) {
        for (b = 0u; b < N_BOUND_QUAT; b += stride) {
            const imuq_quat_q30_t qa = bound_quat(a);
            const imuq_quat_q30_t qb = bound_quat(b);
            pack_q(in, qa);
            pack_q(in + 4, qb);
            rec_quat(st, imuq_quat_mul_q30(qa, qb), qd_mul(qd_of(qa), qd_of(qb)), in, 8u);
            st->cases++;
        }
    }
}

/* Random quaternion of any scale: a unit direction times 2^-k [0.5, 2), or raw int32. */
static imuq_quat_q30_t rand_quat_any_scale(rng_t *r, unsigned long i)
{
    imuq_quat_q30_t q;
    if ((i & 7u) == 7u) {
        q.w = rng_i32(r);
        q.x = rng_i32(r);
        q.y = rng_i32(r);
        q.z = rng_i32(r);
    } else if ((i & 3u) == 1u) {
        /* nearly unit, around the fast path's limit | |q|^2 - 1 | <= 2^-8 */
        const qd_t u = qd_of(rand_unit_quat(r));
        const double s = (1.0 + rng_range(r, -1.0 / 400.0, 1.0 / 400.0)) * Q30;
        q.w = to_i32(u.w * s);
        q.x = to_i32(u.x * s);
        q.y = to_i32(u.y * s);
        q.z = to_i32(u.z * s);
    } else {
        const qd_t u = qd_of(rand_unit_quat(r));
        const double s = ldexp(rng_range(r, 0.5, 1.9), -(int)(rng_u32(r) % 28u)) * Q30;
        q.w = to_i32(u.w * s);
        q.x = to_i32(u.x * s);
        q.y = to_i32(u.y * s);
        q.z = to_i32(u.z * s);
    }
    return q;
}

static void check_normalize(fxe_stats_t *st, fxe_stats_t *st_norm, imuq_quat_q30_t q)
{
    int32_t in[4];
    imuq_quat_q30_t o;
    const qd_t d = qd_of(q);
    const double len = qd_norm(d);
    const imuq_status_t s = imuq_quat_normalize_q30(q, &o);
    pack_q(in, q);
    if (!(len > 0.0)) {
        if (s != IMUQ_ERR_DEGENERATE || o.w != IMUQ_Q30_ONE || o.x != 0 || o.y != 0 || o.z != 0) {
            st->failures++;
        }
        return;
    }
    if (s != IMUQ_OK) {
        st->failures++;
    }
    if (st != 0) {
        rec_quat(st, o, qd_scale(d, 1.0 / len), in, 4u);
    }
    if (st_norm != 0) {
        rec_abs(st_norm, qd_norm(qd_of(o)) * Q30, Q30, in, 4u);
    }
    if (st != 0) {
        st->cases++;
    }
    if (st_norm != 0) {
        st_norm->cases++;
    }
}

static void run_normalize_common(fxe_stats_t *st, fxe_stats_t *st_norm, unsigned long n)
{
    rng_t r;
    unsigned long i;
    unsigned b;
    rng_seed(&r, 21u);
    for (i = 0u; i < n; ++i) {
        check_normalize(st, st_norm, rand_quat_any_scale(&r, i));
    }
    for (b = 0u; b < N_BOUND_QUAT; ++b) {
        check_normalize(st, st_norm, bound_quat(b));
    }
}

static void run_quat_normalize(fxe_stats_t *st, unsigned long n)
{
    run_normalize_common(st, 0, n);
}

static void run_quat_normalize_norm(fxe_stats_t *st, unsigned long n)
{
    run_normalize_common(0, st, n);
}

/* Rotation of v by q/|q| (double), v in any scale; transposed for the inverse. */
static void rot_ref(imuq_quat_q30_t q, const double v[3], int inverse, double out[3])
{
    double m[9];
    unsigned i;
    qd_mat(qd_of(q), m);
    for (i = 0u; i < 3u; ++i) {
        out[i] = inverse ? m[i] * v[0] + m[3u + i] * v[1] + m[6u + i] * v[2]
                         : m[3u * i] * v[0] + m[3u * i + 1u] * v[1] + m[3u * i + 2u] * v[2];
    }
}

/* Random q near unit: quantised unit, then a few LSB (or, 1 in 8, up to 30 %) off. */
static imuq_quat_q30_t rand_quat_near_unit(rng_t *r, unsigned long i)
{
    imuq_quat_q30_t q = rand_unit_quat(r);
    if ((i & 7u) == 7u) {
        const double s = rng_range(r, 0.7, 1.3);
        q.w = to_i32(q.w * s);
        q.x = to_i32(q.x * s);
        q.y = to_i32(q.y * s);
        q.z = to_i32(q.z * s);
    } else {
        q.w += (int32_t)(rng_u32(r) % 9u) - 4;
        q.x += (int32_t)(rng_u32(r) % 9u) - 4;
    }
    return q;
}

static void run_rotate_generic(fxe_stats_t *st, unsigned long n, int q16, int inverse,
                               uint64_t seed)
{
    rng_t r;
    unsigned long i;
    unsigned a;
    unsigned b;
    const unsigned stride = bound_stride(n);
    int32_t in[8];
    rng_seed(&r, seed);
    for (i = 0u; i < n + (N_BOUND_QUAT / stride) * N_BOUND; ++i) {
        imuq_quat_q30_t q;
        int32_t v[3];
        double vd[3];
        double ref[3];
        int32_t o[3];
        if (i < n) {
            q = rand_quat_near_unit(&r, i);
            if (q16) {
                v[0] = rng_i32(&r) >> 0;
                v[0] = imuq_asr_i32(rng_i32(&r), rng_u32(&r) % 20u);
                v[1] = imuq_asr_i32(rng_i32(&r), rng_u32(&r) % 20u);
                v[2] = imuq_asr_i32(rng_i32(&r), rng_u32(&r) % 20u);
            } else {
                v[0] = (int32_t)(rng_u32(&r) % 0x80000001u) - (1 << 30);
                v[1] = (int32_t)(rng_u32(&r) % 0x80000001u) - (1 << 30);
                v[2] = (int32_t)(rng_u32(&r) % 0x80000001u) - (1 << 30);
            }
        } else {
            const unsigned long k = i - n;
            a = (unsigned)(k / N_BOUND) * stride;
            b = (unsigned)(k % N_BOUND);
            q = bound_quat(a);
            v[0] = k_bound[b];
            v[1] = k_bound[(b + 4u) % N_BOUND];
            v[2] = k_bound[(b * 2u + 1u) % N_BOUND];
        }
        pack_q(in, q);
        in[4] = v[0];
        in[5] = v[1];
        in[6] = v[2];
        vd[0] = v[0];
        vd[1] = v[1];
        vd[2] = v[2];
        if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) {
            ref[0] = vd[0]; /* documented: a zero q leaves v unchanged */
            ref[1] = vd[1];
            ref[2] = vd[2];
        } else {
            rot_ref(q, vd, inverse, ref);
        }
        if (q16) {
            imuq_vec3_q16_t vv;
            imuq_vec3_q16_t ov;
            vv.x = v[0];
            vv.y = v[1];
            vv.z = v[2];
            ov = inverse ? imuq_quat_rotate_inv_q16(q, vv) : imuq_quat_rotate_q16(q, vv);
            o[0] = ov.x;
            o[1] = ov.y;
            o[2] = ov.z;
        } else {
            imuq_vec3_q30_t vv;
            imuq_vec3_q30_t ov;
            vv.x = v[0];
            vv.y = v[1];
            vv.z = v[2];
            ov = inverse ? imuq_quat_rotate_inv_q30(q, vv) : imuq_quat_rotate_q30(q, vv);
            o[0] = ov.x;
            o[1] = ov.y;
            o[2] = ov.z;
        }
        {
            /* error per unit of |v| (Q1.30: per 1.0; Q15.16: per 2^14), at least 1 */
            const double unit = q16 ? 16384.0 : Q30;
            const double len = sqrt(vd[0] * vd[0] + vd[1] * vd[1] + vd[2] * vd[2]) / unit;
            const double scale = len > 1.0 ? len : 1.0;
            unsigned k;
            for (k = 0u; k < 3u; ++k) {
                const double before = st->max_err;
                const double rc = clamp32(ref[k]);
                record(st, fabs((double)o[k] - rc) / scale, rc, (double)o[k]);
                note_inputs(st, before, in, 7u);
            }
        }
        st->cases++;
    }
}

static void run_rotate_q30(fxe_stats_t *st, unsigned long n) { run_rotate_generic(st, n, 0, 0, 22u); }
static void run_rotate_inv_q30(fxe_stats_t *st, unsigned long n) { run_rotate_generic(st, n, 0, 1, 23u); }
static void run_rotate_q16(fxe_stats_t *st, unsigned long n) { run_rotate_generic(st, n, 1, 0, 24u); }

/* Exact integration step in double: normalize(q (x) exp((0, w dt / 2))). */
static qd_t integrate_ref(imuq_quat_q30_t q, imuq_vec3_q25_t w, imuq_dt_q32_t dt)
{
    const double t = dt / Q32;
    const double h[3] = {w.x / Q25 * t / 2.0, w.y / Q25 * t / 2.0, w.z / Q25 * t / 2.0};
    const double a = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double sc = a > 1e-300 ? sin(a) / a : 1.0;
    qd_t e;
    e.w = cos(a);
    e.x = sc * h[0];
    e.y = sc * h[1];
    e.z = sc * h[2];
    return qd_normalize(qd_mul(qd_of(q), e));
}

static void run_integrate_generic(fxe_stats_t *st, unsigned long n, int large, uint64_t seed)
{
    rng_t r;
    unsigned long i;
    int32_t in[8];
    static const int32_t rate_edges[] = {INT32_MIN, INT32_MAX, 0, 1, -1};
    static const uint32_t dt_edges[] = {0u, 1u, UINT32_MAX, 4294967u};
    const unsigned long ne = large ? 5u * 5u * 5u * 4u : 0u;
    rng_seed(&r, seed);
    for (i = 0u; i < n + ne; ++i) {
        const imuq_quat_q30_t q = rand_unit_quat(&r);
        imuq_vec3_q25_t w;
        imuq_dt_q32_t dt;
        imuq_quat_q30_t o;
        if (i >= n) {
            const unsigned long k = i - n;
            w.x = rate_edges[k % 5u];
            w.y = rate_edges[(k / 5u) % 5u];
            w.z = rate_edges[(k / 25u) % 5u];
            dt = dt_edges[k / 125u];
        } else if (large) {
            w.x = rng_i32(&r);
            w.y = rng_i32(&r);
            w.z = rng_i32(&r);
            dt = rng_u32(&r);
        } else {
            const double lim = 34.9 * Q25; /* 2000 deg/s */
            w.x = to_i32(rng_range(&r, -lim, lim));
            w.y = to_i32(rng_range(&r, -lim, lim));
            w.z = to_i32(rng_range(&r, -lim, lim));
            dt = (imuq_dt_q32_t)(rng_u32(&r) / 70u); /* up to 1/70 s */
        }
        pack_q(in, q);
        in[4] = w.x;
        in[5] = w.y;
        in[6] = w.z;
        in[7] = (int32_t)(dt >> 1);
        if (imuq_quat_integrate_q30(q, w, dt, &o) != IMUQ_OK) {
            st->failures++;
        }
        rec_quat(st, o, integrate_ref(q, w, dt), in, 8u);
        st->cases++;
    }
}

static void run_integrate_small(fxe_stats_t *st, unsigned long n) { run_integrate_generic(st, n, 0, 25u); }
static void run_integrate_large(fxe_stats_t *st, unsigned long n) { run_integrate_generic(st, n, 1, 26u); }

static void run_to_mat3(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[4];
    rng_seed(&r, 27u);
    for (i = 0u; i < n + N_BOUND_QUAT; ++i) {
        const imuq_quat_q30_t q = i < n ? rand_quat_near_unit(&r, i) : bound_quat((unsigned)(i - n));
        imuq_mat3_q30_t m;
        double ref[9];
        unsigned k;
        const imuq_status_t s = imuq_quat_to_mat3_q30(q, &m);
        pack_q(in, q);
        if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) {
            if (s != IMUQ_ERR_DEGENERATE || m.m[0] != IMUQ_Q30_ONE || m.m[1] != 0) {
                st->failures++;
            }
            continue;
        }
        qd_mat(qd_of(q), ref);
        for (k = 0u; k < 9u; ++k) {
            rec_lsb(st, m.m[k], ref[k] * Q30, in, 4u);
        }
        st->cases++;
    }
}

/* Quaternion of ZYX Euler angles (double). */
static qd_t qd_from_euler(double roll, double pitch, double yaw)
{
    const double cr = cos(roll / 2), sr = sin(roll / 2);
    const double cp = cos(pitch / 2), sp = sin(pitch / 2);
    const double cy = cos(yaw / 2), sy = sin(yaw / 2);
    qd_t q;
    q.w = cr * cp * cy + sr * sp * sy;
    q.x = sr * cp * cy - cr * sp * sy;
    q.y = cr * sp * cy + sr * cp * sy;
    q.z = cr * cp * sy - sr * sp * cy;
    return q;
}

static void run_to_euler(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[4];
    rng_seed(&r, 28u);
    for (i = 0u; i < n; ++i) {
        imuq_quat_q30_t q;
        imuq_euler_q29_t e;
        double m[9];
        double cp;
        imuq_status_t s;
        if ((i & 7u) == 7u) {
            /* near (not at) gimbal lock: |pitch| within [2^-10, 0.02] rad of 90 degrees */
            const double d = rng_range(&r, 1.0 / 1024.0, 0.02);
            const qd_t u = qd_from_euler(rng_range(&r, -PI_D, PI_D),
                                         (rng_u32(&r) & 1u) ? PI_D / 2 - d : d - PI_D / 2,
                                         rng_range(&r, -PI_D, PI_D));
            q.w = to_i32(u.w * Q30);
            q.x = to_i32(u.x * Q30);
            q.y = to_i32(u.y * Q30);
            q.z = to_i32(u.z * Q30);
        } else {
            q = rand_quat_near_unit(&r, i);
        }
        pack_q(in, q);
        qd_mat(qd_of(q), m);
        cp = sqrt(m[0] * m[0] + m[3] * m[3]);
        s = imuq_quat_to_euler_q30(q, &e);
        if (cp < 1.0 / 2048.0) {
            continue; /* gimbal-lock region: tested separately */
        }
        if (s != IMUQ_OK) {
            st->failures++;
        }
        rec_ang(st, e.roll, atan2(m[7], m[8]), in, 4u);
        rec_ang(st, e.pitch, atan2(-m[6], cp), in, 4u);
        rec_ang(st, e.yaw, atan2(m[3], m[0]), in, 4u);
        st->cases++;
    }
}

static void run_from_euler(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[3];
    rng_seed(&r, 29u);
    for (i = 0u; i < n; ++i) {
        imuq_euler_q29_t e;
        e.roll = to_i32(rng_range(&r, -PI_D, PI_D) * Q29);
        e.pitch = to_i32(rng_range(&r, -PI_D / 2, PI_D / 2) * Q29);
        e.yaw = to_i32(rng_range(&r, -PI_D, PI_D) * Q29);
        in[0] = e.roll;
        in[1] = e.pitch;
        in[2] = e.yaw;
        rec_quat(st, imuq_quat_from_euler_q30(e), qd_from_euler(e.roll / Q29, e.pitch / Q29, e.yaw / Q29),
                 in, 3u);
        st->cases++;
    }
}

static void run_from_axis_angle(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[4];
    rng_seed(&r, 30u);
    for (i = 0u; i < n; ++i) {
        const imuq_vec3_q30_t ax = rand_vec_any(&r);
        const int32_t ang = i < n / 2u ? to_i32(rng_range(&r, -PI_D, PI_D) * Q29) : rng_i32(&r);
        const double len = sqrt((double)ax.x * ax.x + (double)ax.y * ax.y + (double)ax.z * ax.z);
        imuq_quat_q30_t o;
        qd_t ref;
        const imuq_status_t s = imuq_quat_from_axis_angle_q30(ax, ang, &o);
        in[0] = ax.x;
        in[1] = ax.y;
        in[2] = ax.z;
        in[3] = ang;
        if (!(len > 0.0)) {
            if (s != IMUQ_ERR_DEGENERATE) {
                st->failures++;
            }
            continue;
        }
        ref.w = cos(ang / Q29 / 2);
        ref.x = sin(ang / Q29 / 2) * ax.x / len;
        ref.y = sin(ang / Q29 / 2) * ax.y / len;
        ref.z = sin(ang / Q29 / 2) * ax.z / len;
        rec_quat(st, o, ref, in, 4u);
        st->cases++;
    }
}

/* b = a (x) small rotation, for tiny angles; or an independent random b. */
static imuq_quat_q30_t near_quat(rng_t *r, imuq_quat_q30_t a, unsigned long i)
{
    if ((i & 1u) == 0u) {
        const double ang = ldexp(rng_range(r, 1.0, 2.0), -(int)(rng_u32(r) % 30u));
        const qd_t d = qd_mul(qd_of(a), qd_from_euler(ang, ang * 0.3, -ang * 0.7));
        imuq_quat_q30_t b;
        b.w = to_i32(d.w * Q30);
        b.x = to_i32(d.x * Q30);
        b.y = to_i32(d.y * Q30);
        b.z = to_i32(d.z * Q30);
        return b;
    }
    return rand_unit_quat(r);
}

static void run_angle_between(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[8];
    rng_seed(&r, 31u);
    for (i = 0u; i < n; ++i) {
        const imuq_quat_q30_t a = rand_quat_near_unit(&r, i);
        const imuq_quat_q30_t b = near_quat(&r, a, i);
        pack_q(in, a);
        pack_q(in + 4, b);
        rec_ang(st, imuq_quat_angle_between_q29(a, b), qd_angle(qd_of(a), qd_of(b)), in, 8u);
        st->cases++;
    }
}

static void run_nlerp(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[8];
    rng_seed(&r, 32u);
    for (i = 0u; i < n; ++i) {
        const imuq_quat_q30_t a = rand_unit_quat(&r);
        const imuq_quat_q30_t b = near_quat(&r, a, i);
        const int32_t t = (int32_t)(rng_u32(&r) % (0x40000001u));
        qd_t da = qd_of(a);
        qd_t db = qd_of(b);
        qd_t ref;
        imuq_quat_q30_t o;
        const double td = t / Q30;
        if (da.w * db.w + da.x * db.x + da.y * db.y + da.z * db.z < 0.0) {
            db = qd_scale(db, -1.0);
        }
        ref.w = da.w + td * (db.w - da.w);
        ref.x = da.x + td * (db.x - da.x);
        ref.y = da.y + td * (db.y - da.y);
        ref.z = da.z + td * (db.z - da.z);
        pack_q(in, a);
        pack_q(in + 4, b);
        if (qd_norm(ref) < 1e-6) {
            continue;
        }
        if (imuq_quat_nlerp_q30(a, b, t, &o) != IMUQ_OK) {
            st->failures++;
        }
        rec_quat(st, o, qd_normalize(ref), in, 8u);
        st->cases++;
    }
}

static void run_slerp(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[8];
    rng_seed(&r, 33u);
    for (i = 0u; i < n; ++i) {
        const imuq_quat_q30_t a = rand_unit_quat(&r);
        const imuq_quat_q30_t b = near_quat(&r, a, i);
        const int32_t t = (int32_t)(rng_u32(&r) % (0x40000001u));
        qd_t da = qd_normalize(qd_of(a));
        qd_t db = qd_normalize(qd_of(b));
        qd_t ref;
        imuq_quat_q30_t o;
        const double td = t / Q30;
        double d = da.w * db.w + da.x * db.x + da.y * db.y + da.z * db.z;
        double om;
        if (d < 0.0) {
            db = qd_scale(db, -1.0);
            d = -d;
        }
        om = qd_angle(da, db) / 2.0;
        if (om < 1e-12) {
            ref = da;
        } else {
            const double s0 = sin((1.0 - td) * om) / sin(om);
            const double s1 = sin(td * om) / sin(om);
            ref.w = s0 * da.w + s1 * db.w;
            ref.x = s0 * da.x + s1 * db.x;
            ref.y = s0 * da.y + s1 * db.y;
            ref.z = s0 * da.z + s1 * db.z;
        }
        pack_q(in, a);
        pack_q(in + 4, b);
        if (imuq_quat_slerp_q30(a, b, t, &o) != IMUQ_OK) {
            st->failures++;
        }
        {
            const double before = st->max_err;
            const double e = qd_angle(qd_of(o), ref);
            record(st, e, 0.0, e);
            note_inputs(st, before, in, 8u);
        }
        st->cases++;
    }
}

static void run_two_vectors(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    int32_t in[6];
    rng_seed(&r, 34u);
    for (i = 0u; i < n; ++i) {
        const imuq_vec3_q30_t u = rand_vec_any(&r);
        imuq_vec3_q30_t v = rand_vec_any(&r);
        if ((i & 7u) == 7u) {
            /* nearly antiparallel: v = -u plus a perturbation of 1 .. 2^20 LSB */
            const int32_t k = (int32_t)(1u << (rng_u32(&r) % 21u));
            v.x = imuq_sat_i32(-(int64_t)u.x + (int64_t)(rng_u32(&r) % 3u) * k - k);
            v.y = imuq_sat_i32(-(int64_t)u.y + (int64_t)(rng_u32(&r) % 3u) * k - k);
            v.z = imuq_sat_i32(-(int64_t)u.z + (int64_t)(rng_u32(&r) % 3u) * k - k);
        }
        {
        const double lu = sqrt((double)u.x * u.x + (double)u.y * u.y + (double)u.z * u.z);
        const double lv = sqrt((double)v.x * v.x + (double)v.y * v.y + (double)v.z * v.z);
        imuq_quat_q30_t o;
        qd_t ref;
        double ud[3];
        double vd[3];
        imuq_status_t s;
        in[0] = u.x;
        in[1] = u.y;
        in[2] = u.z;
        in[3] = v.x;
        in[4] = v.y;
        in[5] = v.z;
        s = imuq_quat_from_two_vectors_q30(u, v, &o);
        if (!(lu > 0.0) || !(lv > 0.0)) {
            if (s != IMUQ_ERR_DEGENERATE) {
                st->failures++;
            }
            continue;
        }
        ud[0] = u.x / lu;
        ud[1] = u.y / lu;
        ud[2] = u.z / lu;
        vd[0] = v.x / lv;
        vd[1] = v.y / lv;
        vd[2] = v.z / lv;
        ref.w = 1.0 + ud[0] * vd[0] + ud[1] * vd[1] + ud[2] * vd[2];
        ref.x = ud[1] * vd[2] - ud[2] * vd[1];
        ref.y = ud[2] * vd[0] - ud[0] * vd[2];
        ref.z = ud[0] * vd[1] - ud[1] * vd[0];
        if (qd_norm(ref) < 1e-6) {
            continue; /* antiparallel within 1e-6 rad: axis undetermined, tested separately */
        }
        if (s != IMUQ_OK) {
            st->failures++;
        }
        rec_quat(st, o, qd_normalize(ref), in, 6u);
        st->cases++;
        }
    }
}

/* 10 n successive products of random unit quaternions, each followed by normalize: the
 * largest | |q| - 1 | seen, in LSB. */
static void run_chain(fxe_stats_t *st, unsigned long n)
{
    rng_t r;
    unsigned long i;
    imuq_quat_q30_t q = imuq_quat_identity_q30();
    int32_t in[4];
    rng_seed(&r, 35u);
    for (i = 0u; i < 10u * n; ++i) {
        const imuq_quat_q30_t d = rand_unit_quat(&r);
        pack_q(in, q);
        (void)imuq_quat_normalize_q30(imuq_quat_mul_q30(q, d), &q);
        rec_abs(st, qd_norm(qd_of(q)) * Q30, Q30, in, 4u);
        st->cases++;
    }
}

/* ---- table ----------------------------------------------------------------------------- */

static const fxe_op_t k_ops[] = {
    {"imuq_add_sat_i32 / sub / neg / abs", "full int32 range + boundary pairs", "LSB", 0.0,
     run_add_sat},
    {"imuq_mul_q30", "full int32 range + boundary pairs (saturating)", "LSB Q1.30", 0.5000001,
     run_mul_q30},
    {"imuq_mul_q16", "Q15.16 values of all magnitudes + boundary pairs", "LSB Q15.16", 0.5000001,
     run_mul_q16},
    {"imuq_isqrt_u32 / _u64", "all magnitudes; floor(sqrt) exactness violations", "count", 0.0,
     run_isqrt},
    {"imuq_sqrt_q30", "[0, 2) all magnitudes + boundaries", "LSB Q1.30", 0.5000001, run_sqrt_q30},
    {"imuq_rsqrt_q30", "[0.25, 2) (documented range) + boundaries", "LSB Q1.30", 1.0,
     run_rsqrt_q30},
    {"imuq_rsqrt_u64", "all uint64 magnitudes, 1/4 near 2^60", "LSB of mantissa", 1.0,
     run_rsqrt_u64},
    {"imuq_sincos_q30", "every Q2.29 angle [-4, 4) rad + boundaries", "abs", 2e-8, run_sincos},
    {"imuq_atan2_q29", "full int32 y, x, small ratios + boundary pairs", "rad", 1.7e-5,
     run_atan2},
    {"imuq_asin_q29 / acos_q29", "[-1, 1], dense near +/-1, + boundaries (clamped)", "rad",
     1.7e-5, run_asin_acos},
    {"imuq_dt_from_us_q32", "[0, 1 s) in us + saturation", "LSB UQ0.32", 0.5001, run_dt},
    {"imuq_vec3_normalize_q30", "any scale + boundary triples", "LSB Q1.30", 2.0,
     run_vec3_normalize},
    {"imuq_vec3_dot_q30 / cross_q30", "any scale + boundary vectors (saturating)", "LSB Q1.30",
     0.5000001, run_vec3_dot_cross},
    {"imuq_quat_mul_q30", "unit (3/4) and any int32 (1/4) + 225x225 boundary quaternions",
     "LSB Q1.30", 4.0, run_quat_mul},
    {"imuq_quat_normalize_q30", "1/4 within 0.25 % of unit, scales 2^-28..2, raw int32 + boundaries",
     "LSB Q1.30", 4.0, run_quat_normalize},
    {"imuq_quat_normalize_q30: | |q|-1 |", "same inputs", "LSB Q1.30", 4.0,
     run_quat_normalize_norm},
    {"imuq_quat_rotate_q30", "q unit +/-4 LSB or 0.7..1.3 x, v in [-1, 1]^3 + boundaries",
     "LSB per max(1, |v|)", 4.0, run_rotate_q30},
    {"imuq_quat_rotate_inv_q30", "as rotate_q30", "LSB per max(1, |v|)", 4.0,
     run_rotate_inv_q30},
    {"imuq_quat_rotate_q16", "as rotate_q30, v any Q15.16", "LSB per max(1, |v|/2^14)", 4.0,
     run_rotate_q16},
    {"imuq_quat_integrate_q30", "|w| <= 2000 deg/s per axis, dt <= 1/70 s", "LSB Q1.30", 4.0,
     run_integrate_small},
    {"imuq_quat_integrate_q30 (large steps)", "any Q6.25 rate, any dt < 1 s + boundaries",
     "LSB Q1.30", 128.0, run_integrate_large},
    {"imuq_quat_to_mat3_q30", "as rotate_q30 + boundary quaternions", "LSB Q1.30", 4.0,
     run_to_mat3},
    {"imuq_quat_to_euler_q30", "random q, 1/8 within 0.02 rad of gimbal lock", "rad", 1.7e-5,
     run_to_euler},
    {"imuq_quat_from_euler_q30", "roll, yaw in (-pi, pi], pitch in [-pi/2, pi/2]",
     "LSB Q1.30", 4.0, run_from_euler},
    {"imuq_quat_from_axis_angle_q30", "axis any scale, angle any", "LSB Q1.30", 4.0,
     run_from_axis_angle},
    {"imuq_quat_angle_between_q29", "random pairs and pairs 2^-29..2 rad apart", "rad", 1.7e-5,
     run_angle_between},
    {"imuq_quat_nlerp_q30", "t in [0, 1], random and close pairs", "LSB Q1.30", 4.0, run_nlerp},
    {"imuq_quat_slerp_q30", "t in [0, 1], random and close pairs", "rad", 2e-7, run_slerp},
    {"imuq_quat_from_two_vectors_q30", "any scale, 1/8 nearly antiparallel (> 1e-6 rad)", "LSB Q1.30",
     4.0, run_two_vectors},
    {"mul + normalize chain, 10 n steps", "| |q|-1 | after every step", "LSB Q1.30", 8.0,
     run_chain},
};

const fxe_op_t *fxe_ops(size_t *count)
{
    *count = sizeof k_ops / sizeof k_ops[0];
    return k_ops;
}

const fxe_op_t *fxe_find(const char *name)
{
    size_t i;
    for (i = 0u; i < sizeof k_ops / sizeof k_ops[0]; ++i) {
        if (strcmp(k_ops[i].name, name) == 0) {
            return &k_ops[i];
        }
    }
    return 0;
}

void fxe_measure(const fxe_op_t *op, fxe_stats_t *st, unsigned long n_random)
{
    memset(st, 0, sizeof *st);
    op->run(st, n_random);
}

double fxe_rms(const fxe_stats_t *st)
{
    return st->n > 0u ? sqrt(st->sum_sq / (double)st->n) : 0.0;
}
