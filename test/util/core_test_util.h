/* Shared helpers of the float32 core suites (test_vec3_f32, test_quat_f32, test_convert_f32,
 * test_interp_f32): a fixed-seed PRNG, random inputs, and double-precision measurements.
 * Everything is `static` so each suite gets its own copy; a helper a suite does not use is
 * marked unused to keep -Wunused-function quiet. */
#ifndef IMUQ_TEST_CORE_TEST_UTIL_H
#define IMUQ_TEST_CORE_TEST_UTIL_H

#include <math.h>
#include <stdint.h>

#include "imuq/imuq.h"
#include "imuq_test.h"

#if defined(__GNUC__)
#define CORE_UNUSED __attribute__((unused))
#else
#define CORE_UNUSED
#endif

/* float32 machine epsilon (2^-23) and unit roundoff (2^-24), as doubles */
#define F32_EPS 1.1920928955078125e-7
#define F32_U 5.9604644775390625e-8

/* Property tests run this many random inputs each (issue 2: at least 10,000). */
#define PROP_N 10000

/* ---- PRNG: splitmix64, fixed seed per property ------------------------------------------- */
typedef struct {
    uint64_t s;
} rng_t;

static CORE_UNUSED rng_t rng_seed(uint64_t seed)
{
    rng_t r;
    r.s = seed;
    return r;
}

static CORE_UNUSED uint64_t rng_next(rng_t *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* uniform double in [-1, 1) */
static CORE_UNUSED double rng_u(rng_t *r)
{
    return (double)(rng_next(r) >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* Rounds to float through a volatile: gcc 12.2 -O2 (SLP vectorizer) was seen to reuse the
 * unrounded double of a (float) conversion in later double arithmetic, which would make a
 * double reference disagree with the float actually passed in. */
static CORE_UNUSED float to_f32(double x)
{
    volatile float f = (float)x;
    return f;
}

/* uniform float in [lo, hi) */
static CORE_UNUSED float rng_range(rng_t *r, double lo, double hi)
{
    return to_f32(lo + (hi - lo) * 0.5 * (rng_u(r) + 1.0));
}

static CORE_UNUSED imuq_vec3_f32_t rng_vec(rng_t *r, double scale)
{
    imuq_vec3_f32_t v;
    v.x = to_f32(scale * rng_u(r));
    v.y = to_f32(scale * rng_u(r));
    v.z = to_f32(scale * rng_u(r));
    return v;
}

/* uniformly distributed unit quaternion (rejection from the 4-ball), normalised in double and
 * rounded to float */
static CORE_UNUSED imuq_quat_f32_t rng_unit_quat(rng_t *r)
{
    for (;;) {
        const double w = rng_u(r);
        const double x = rng_u(r);
        const double y = rng_u(r);
        const double z = rng_u(r);
        const double n = sqrt(w * w + x * x + y * y + z * z);
        if (n > 0.1 && n < 1.0) {
            imuq_quat_f32_t q;
            q.w = to_f32(w / n);
            q.x = to_f32(x / n);
            q.y = to_f32(y / n);
            q.z = to_f32(z / n);
            return q;
        }
    }
}

/* non-zero unit-ish direction */
static CORE_UNUSED imuq_vec3_f32_t rng_dir(rng_t *r)
{
    for (;;) {
        const imuq_vec3_f32_t v = rng_vec(r, 1.0);
        const double n2 = (double)(v.x * v.x + v.y * v.y + v.z * v.z);
        if (n2 > 0.01 && n2 < 1.0) {
            return v;
        }
    }
}

/* ---- double measurements ----------------------------------------------------------------- */
typedef struct {
    double w, x, y, z;
} qd_t;
typedef struct {
    double x, y, z;
} vd_t;

static CORE_UNUSED qd_t qd(imuq_quat_f32_t q)
{
    qd_t r;
    r.w = (double)q.w;
    r.x = (double)q.x;
    r.y = (double)q.y;
    r.z = (double)q.z;
    return r;
}

static CORE_UNUSED vd_t vd(imuq_vec3_f32_t v)
{
    vd_t r;
    r.x = (double)v.x;
    r.y = (double)v.y;
    r.z = (double)v.z;
    return r;
}

static CORE_UNUSED double qnorm_d(imuq_quat_f32_t qf)
{
    const qd_t q = qd(qf);
    return sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

static CORE_UNUSED double vnorm_d(imuq_vec3_f32_t vf)
{
    const vd_t v = vd(vf);
    return sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

/* angle (rad) between the rotations a and b, in double (q and -q equal) */
static CORE_UNUSED double qangle_d(imuq_quat_f32_t a, imuq_quat_f32_t b)
{
    const double da[4] = {(double)a.w, (double)a.x, (double)a.y, (double)a.z};
    const double db[4] = {(double)b.w, (double)b.x, (double)b.y, (double)b.z};
    return imuq_test_quat_angle(da, db);
}

/* angle (rad) between two non-zero vectors, in double, accurate at 0 and pi */
static CORE_UNUSED double vangle_d(imuq_vec3_f32_t af, imuq_vec3_f32_t bf)
{
    const vd_t a = vd(af);
    const vd_t b = vd(bf);
    const double cx = a.y * b.z - a.z * b.y;
    const double cy = a.z * b.x - a.x * b.z;
    const double cz = a.x * b.y - a.y * b.x;
    const double d = a.x * b.x + a.y * b.y + a.z * b.z;
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), d);
}

/* q (0, v) q* in double, q normalised first */
static CORE_UNUSED void qrot_d(imuq_quat_f32_t qf, imuq_vec3_f32_t vf, double out[3])
{
    const qd_t q = qd(qf);
    const vd_t v = vd(vf);
    const double n = qnorm_d(qf);
    const double w = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
    /* p = q (0, v) */
    const double pw = -x * v.x - y * v.y - z * v.z;
    const double px = w * v.x + y * v.z - z * v.y;
    const double py = w * v.y - x * v.z + z * v.x;
    const double pz = w * v.z + x * v.y - y * v.x;
    /* p q* */
    out[0] = -pw * x + px * w - py * z + pz * y;
    out[1] = -pw * y + px * z + py * w - pz * x;
    out[2] = -pw * z - px * y + py * x + pz * w;
}

/* Euclidean distance between a float vector and a double vector */
static CORE_UNUSED double vdist_d(imuq_vec3_f32_t af, const double b[3])
{
    const vd_t a = vd(af);
    const double dx = a.x - b[0];
    const double dy = a.y - b[1];
    const double dz = a.z - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

/* |got - exact| in float ulps of the exact value (the ulp of a subnormal is 2^-149) */
static CORE_UNUSED double ulps_off(double got, double exact)
{
    int e;
    double ulp;
    (void)frexp(exact, &e); /* exact = m 2^e, m in [0.5, 1): ulp = 2^(e - 24) */
    ulp = ldexp(1.0, e - 24);
    if (ulp < ldexp(1.0, -149)) {
        ulp = ldexp(1.0, -149);
    }
    return fabs(got - exact) / ulp;
}

/* random float of magnitude about 2^e (uniform in [-2^e, 2^e)) */
static CORE_UNUSED float rng_scaled(rng_t *r, int e)
{
    return to_f32(ldexp(rng_u(r), e));
}

/* ---- building from reference rows -------------------------------------------------------- */
static CORE_UNUSED imuq_quat_f32_t quat_at(const float *p)
{
    imuq_quat_f32_t q;
    q.w = p[0];
    q.x = p[1];
    q.y = p[2];
    q.z = p[3];
    return q;
}

static CORE_UNUSED imuq_vec3_f32_t vec_at(const float *p)
{
    imuq_vec3_f32_t v;
    v.x = p[0];
    v.y = p[1];
    v.z = p[2];
    return v;
}

static CORE_UNUSED imuq_quat_f32_t quat4(float w, float x, float y, float z)
{
    imuq_quat_f32_t q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

static CORE_UNUSED imuq_vec3_f32_t vec3(float x, float y, float z)
{
    imuq_vec3_f32_t v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

/* Checks |actual - expected| <= tol, naming the table row on failure. */
static CORE_UNUSED void check_row(const char *table, int row, int comp, double tol,
                                  double expected, double actual)
{
    if (!(fabs(actual - expected) <= tol)) {
        imuq_test_printf("  %s row %d component %d: expected %.9g, got %.9g (tol %.3g)\n", table,
                         row, comp, expected, actual, tol);
    }
    TEST_ASSERT_FLOAT_WITHIN(tol, expected, actual);
}

/* Quaternion component-wise check against a reference row (no sign freedom). */
static CORE_UNUSED void check_quat_row(const char *table, int row, double tol, const double *e,
                                       imuq_quat_f32_t a)
{
    check_row(table, row, 0, tol, e[0], (double)a.w);
    check_row(table, row, 1, tol, e[1], (double)a.x);
    check_row(table, row, 2, tol, e[2], (double)a.y);
    check_row(table, row, 3, tol, e[3], (double)a.z);
}

/* Rotation check against a reference row (q and -q equal): angle between them <= tol_rad. */
static CORE_UNUSED void check_rot_row(const char *table, int row, double tol_rad, const double *e,
                                      imuq_quat_f32_t a)
{
    const double da[4] = {(double)a.w, (double)a.x, (double)a.y, (double)a.z};
    const double ang = imuq_test_quat_angle(e, da);
    if (!(ang <= tol_rad)) {
        imuq_test_printf("  %s row %d: rotation differs by %.3g rad (tol %.3g)\n", table, row, ang,
                         tol_rad);
    }
    TEST_ASSERT_FLOAT_WITHIN(tol_rad, 0.0, ang);
}

static CORE_UNUSED void check_vec_row(const char *table, int row, double tol, const double *e,
                                      imuq_vec3_f32_t a)
{
    check_row(table, row, 0, tol, e[0], (double)a.x);
    check_row(table, row, 1, tol, e[1], (double)a.y);
    check_row(table, row, 2, tol, e[2], (double)a.z);
}

/* Running maximum, printed by property tests so the achieved figure is visible in the log. */
static CORE_UNUSED void report_max(const char *what, double max, double tol)
{
    imuq_test_printf("  %s: max %.3g (tolerance %.3g)\n", what, max, tol);
}

#endif /* IMUQ_TEST_CORE_TEST_UTIL_H */
