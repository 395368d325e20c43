/* The float32 math layer's inline helpers (src/math/imuq_f32_util.h: the FMA-rule quaternion
 * product, the product with a.z = 0, normalisation and renormalisation, rotation, the exact
 * exponential map, the fast atan2 and the angle wrap) against double references over
 * random inputs, and the degenerate cases of the normalisation. White-box: the helpers are
 * internal, shared by the core and the filters. */
#include <math.h>
#include <stdint.h>

#include "../src/math/imuq_f32_util.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define N_RANDOM ((unsigned long)IMUQ_TEST_ITERS(100000L))

static uint64_t rng_state = 0x243F6A8885A308D3u;
static double rnd(void) /* uniform in [-1, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static imuq_quat_f32_t rnd_unit(void)
{
    double q[4];
    double n = 0.0;
    do {
        n = 0.0;
        for (int i = 0; i < 4; i++) {
            q[i] = rnd();
            n += q[i] * q[i];
        }
    } while (n < 1e-3 || n > 1.0);
    n = sqrt(n);
    return quat_make((float)(q[0] / n), (float)(q[1] / n), (float)(q[2] / n), (float)(q[3] / n));
}

static void ref_mul(imuq_quat_f32_t a, imuq_quat_f32_t b, double r[4])
{
    const double aw = (double)a.w, ax = (double)a.x, ay = (double)a.y, az = (double)a.z;
    const double bw = (double)b.w, bx = (double)b.x, by = (double)b.y, bz = (double)b.z;
    r[0] = aw * bw - ax * bx - ay * by - az * bz;
    r[1] = aw * bx + ax * bw + ay * bz - az * by;
    r[2] = aw * by - ax * bz + ay * bw + az * bx;
    r[3] = aw * bz + ax * by - ay * bx + az * bw;
}

static void test_qmul_RandomUnit_MatchesDoubleWithin3Ulp(void)
{
    double worst = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const imuq_quat_f32_t a = rnd_unit();
        imuq_quat_f32_t b = rnd_unit();
        double r[4];
        ref_mul(a, b, r);
        const imuq_quat_f32_t p = imuq_f32_qmul(a, b);
        const double got[4] = {(double)p.w, (double)p.x, (double)p.y, (double)p.z};
        for (int k = 0; k < 4; k++) {
            const double e = fabs(got[k] - r[k]);
            worst = e > worst ? e : worst;
        }
        b.z = 0.0f; /* unused by qmul_z0 on a */
        imuq_quat_f32_t a0 = a;
        a0.z = 0.0f;
        const imuq_quat_f32_t p0 = imuq_f32_qmul_z0(a0, b);
        const imuq_quat_f32_t p1 = imuq_f32_qmul(a0, b);
        TEST_ASSERT_FLOAT_WITHIN(1e-7f, p1.w, p0.w);
        TEST_ASSERT_FLOAT_WITHIN(1e-7f, p1.x, p0.x);
        TEST_ASSERT_FLOAT_WITHIN(1e-7f, p1.y, p0.y);
        TEST_ASSERT_FLOAT_WITHIN(1e-7f, p1.z, p0.z);
    }
    TEST_ASSERT_TRUE(worst < 3.6e-7); /* 3 ulp of 1 */
}

static void test_qrotate_RandomUnit_MatchesDoubleRotation(void)
{
    double worst = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const imuq_quat_f32_t q = rnd_unit();
        const imuq_vec3_f32_t v = vec_make((float)rnd(), (float)rnd(), (float)rnd());
        /* q (0, v) q* in double */
        double t[4];
        double r[4];
        ref_mul(q, quat_make(0.0f, v.x, v.y, v.z), t);
        const double qc[4] = {(double)q.w, -(double)q.x, -(double)q.y, -(double)q.z};
        r[1] = t[0] * qc[1] + t[1] * qc[0] + t[2] * qc[3] - t[3] * qc[2];
        r[2] = t[0] * qc[2] - t[1] * qc[3] + t[2] * qc[0] + t[3] * qc[1];
        r[3] = t[0] * qc[3] + t[1] * qc[2] - t[2] * qc[1] + t[3] * qc[0];
        const imuq_vec3_f32_t g = imuq_f32_qrotate(q, v);
        const double e[3] = {fabs((double)g.x - r[1]), fabs((double)g.y - r[2]),
                             fabs((double)g.z - r[3])};
        for (int k = 0; k < 3; k++) {
            worst = e[k] > worst ? e[k] : worst;
        }
    }
    TEST_ASSERT_TRUE(worst < 1.5e-6);
}

static void test_qnormalise_RandomScale_UnitAndSameDirection(void)
{
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const imuq_quat_f32_t u = rnd_unit();
        const float s = (float)pow(10.0, 5.0 * rnd()); /* 1e-5 .. 1e5 */
        const imuq_quat_f32_t n = imuq_f32_qnormalise(quat_make(u.w * s, u.x * s, u.y * s, u.z * s));
        TEST_ASSERT_FLOAT_WITHIN(4e-7f, u.w, n.w);
        TEST_ASSERT_FLOAT_WITHIN(4e-7f, u.x, n.x);
        TEST_ASSERT_FLOAT_WITHIN(4e-7f, u.y, n.y);
        TEST_ASSERT_FLOAT_WITHIN(4e-7f, u.z, n.z);
    }
}

static void test_qnormalise_DegenerateOrNotFinite_GivesIdentity(void)
{
    const float inf = (float)HUGE_VAL;
    const imuq_quat_f32_t bad[5] = {
        {0.0f, 0.0f, 0.0f, 0.0f}, {1e-7f, 0.0f, 0.0f, 0.0f}, {1e7f, 0.0f, 0.0f, 0.0f},
        {inf, 0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -inf, 0.0f}};
    for (int i = 0; i < 5; i++) {
        const imuq_quat_f32_t n = imuq_f32_qnormalise(bad[i]);
        TEST_ASSERT_FLOAT_WITHIN(0.0f, 1.0f, n.w);
        TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, n.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, n.y);
        TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, n.z);
    }
    imuq_quat_f32_t nan_q = {0.0f, 0.0f, 0.0f, 0.0f};
    nan_q.x = inf - inf;
    const imuq_quat_f32_t n = imuq_f32_qnormalise(nan_q);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 1.0f, n.w);
    /* just inside the range: normalised, not replaced */
    const imuq_quat_f32_t small = imuq_f32_qnormalise(quat_make(0.0f, 2e-6f, 0.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-7f, 1.0f, small.x);
}

/* qrenorm: one Newton step for |q|^2 within 1e-3 of 1 (the state of a filter after a product
 * of unit quaternions), else the exact normalisation; qrotate3 is qrotate on float[3] and may
 * write over its input. */
static void test_qrenorm_NearUnitAndFar_UnitAndSameDirection(void)
{
    double worst = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const imuq_quat_f32_t u = rnd_unit();
        const float s = (float)(1.0 + 4e-4 * rnd()); /* |q|^2 within 1e-3 of 1 */
        const imuq_quat_f32_t n = imuq_f32_qrenorm(quat_make(u.w * s, u.x * s, u.y * s, u.z * s));
        const double n2 = (double)n.w * (double)n.w + (double)n.x * (double)n.x +
                          (double)n.y * (double)n.y + (double)n.z * (double)n.z;
        const double e = fabs(sqrt(n2) - 1.0);
        worst = e > worst ? e : worst;
        TEST_ASSERT_FLOAT_WITHIN(5e-7f, u.w, n.w);
        TEST_ASSERT_FLOAT_WITHIN(5e-7f, u.z, n.z);
    }
    imuq_test_printf("    qrenorm: largest | |q| - 1 | after one Newton step %.2e\n", worst);
    TEST_ASSERT_TRUE(worst < 4e-7);
    /* far from unit: the exact path */
    const imuq_quat_f32_t far = imuq_f32_qrenorm(quat_make(0.0f, 3.0f, 4.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-7f, 0.6f, far.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-7f, 0.8f, far.y);
    const imuq_quat_f32_t zero = imuq_f32_qrenorm(quat_make(0.0f, 0.0f, 0.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 1.0f, zero.w);
    /* qrotate3, in place */
    const imuq_quat_f32_t q = rnd_unit();
    float v[3] = {0.3f, -0.7f, 0.2f};
    const imuq_vec3_f32_t r = imuq_f32_qrotate(q, vec_make(v[0], v[1], v[2]));
    imuq_f32_qrotate3(q, v, v);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, r.x, v[0]);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, r.y, v[1]);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, r.z, v[2]);
}

/* exp_half(h) = (cos |h|, sin |h| h / |h|) on both sides of the series' 0.1 rad limit */
static void test_expHalf_SeriesAndTrig_MatchDouble(void)
{
    double worst = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const double scale = (i % 2UL == 0UL) ? 0.0577 : 1.5; /* |h| below 0.1 rad, and beyond */
        const float h[3] = {(float)(scale * rnd()), (float)(scale * rnd()), (float)(scale * rnd())};
        const double p = sqrt((double)h[0] * (double)h[0] + (double)h[1] * (double)h[1] +
                              (double)h[2] * (double)h[2]);
        const double c = cos(p);
        const double k = p > 0.0 ? sin(p) / p : 1.0;
        const imuq_quat_f32_t e = imuq_f32_exp_half(h[0], h[1], h[2]);
        const double d[4] = {fabs((double)e.w - c), fabs((double)e.x - k * (double)h[0]),
                             fabs((double)e.y - k * (double)h[1]), fabs((double)e.z - k * (double)h[2])};
        for (int j = 0; j < 4; j++) {
            worst = d[j] > worst ? d[j] : worst;
        }
    }
    imuq_test_printf("    exp_half: largest component error %.2e\n", worst);
    TEST_ASSERT_TRUE(worst < 1e-6);
    const imuq_quat_f32_t id = imuq_f32_exp_half(0.0f, 0.0f, 0.0f);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 1.0f, id.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, id.x);
}

/* atan2_fast: |error| < 2.1e-4 rad over every quadrant (the polynomial's error at a = 1 is
 * 2.03e-4; the comment once promised 1.2e-5), odd in y, exact on the axes, (0, 0)
 * gives 0; wrap_pi brings [-3 pi, 3 pi] into [-pi, pi] */
static void test_atan2Fast_AndWrap_Bounds(void)
{
    double worst = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const float y = (float)rnd();
        const float x = (float)rnd();
        const double e = fabs((double)imuq_f32_atan2_fast(y, x) - atan2((double)y, (double)x));
        worst = e > worst ? e : worst;
        TEST_ASSERT_FLOAT_WITHIN(0.0f, -imuq_f32_atan2_fast(y, x), imuq_f32_atan2_fast(-y, x));
    }
    imuq_test_printf("    atan2_fast: largest error %.2e rad\n", worst);
    TEST_ASSERT_TRUE(worst < 2.1e-4);
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_f32_atan2_fast(0.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(0.0f, 0.0f, imuq_f32_atan2_fast(0.0f, 2.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-7f, IMUQ_HALF_PI_F, imuq_f32_atan2_fast(2.0f, 0.0f));
    TEST_ASSERT_FLOAT_WITHIN(1e-7f, IMUQ_PI_F, imuq_f32_atan2_fast(0.0f, -2.0f));
    for (int k = -30; k <= 30; k++) {
        const float a = (float)k * 0.1f * IMUQ_PI_F;
        const float w = imuq_f32_wrap_pi(a);
        TEST_ASSERT_TRUE(w >= -IMUQ_PI_F && w <= IMUQ_PI_F);
        TEST_ASSERT_FLOAT_WITHIN(2e-6f, 0.0f, sinf(0.5f * (w - a)) * cosf(0.5f * (w - a)));
    }
}

int main(void)
{
    imuq_test_begin("test_f32_util");
    RUN_TEST(test_qmul_RandomUnit_MatchesDoubleWithin3Ulp);
    RUN_TEST(test_qrotate_RandomUnit_MatchesDoubleRotation);
    RUN_TEST(test_qnormalise_RandomScale_UnitAndSameDirection);
    RUN_TEST(test_qnormalise_DegenerateOrNotFinite_GivesIdentity);
    RUN_TEST(test_qrenorm_NearUnitAndFar_UnitAndSameDirection);
    RUN_TEST(test_expHalf_SeriesAndTrig_MatchDouble);
    RUN_TEST(test_atan2Fast_AndWrap_Bounds);
    return imuq_test_end();
}
