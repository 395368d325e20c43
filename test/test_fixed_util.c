/* The fixed-point math layer's inline helpers (src/math/fixed_internal.h) against exact int64
 * references: the 32 x 32 -> 64 products (inline and out-of-line forms), the rounding shifts
 * with their bounded-operand forms, the saturated rounded product fx_mulq (exact, or within
 * 1 LSB on the by-parts path of ARMv6-M), the small-factor products the Madgwick filter uses.
 * Built as usual and, by `make fixed-parts-test`, with IMUQ_FIXED_TEST_MUL_BY_PARTS, so the
 * Cortex-M0 arithmetic of the filters is checked on the host too. White-box. */
#include <math.h>
#include <stdint.h>

#include "../src/math/fixed_internal.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define N_RANDOM ((unsigned long)IMUQ_TEST_ITERS(200000L))

static uint64_t rng_state = 0x9E3779B97F4A7C15u;
static uint32_t rnd32(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint32_t)(rng_state >> 32);
}

/* a random int32 with a random magnitude (every bit length equally likely) */
static int32_t rnd_i32(void)
{
    const unsigned bits = rnd32() % 32u;
    const uint32_t m = rnd32() >> (31u - bits);
    const int32_t v = (int32_t)(m & 0x7FFFFFFFu);
    return (rnd32() & 1u) ? -v : v;
}

/* round(p / 2^n), ties up, for any int64 p and 1 <= n <= 62 (floor by the C division of a
 * non-negative offset value) */
static int64_t ref_rshr(int64_t p, unsigned n)
{
    const int64_t d = (int64_t)((uint64_t)1u << n);
    const int64_t h = d / 2;
    int64_t q = (p + h) / d; /* |p| <= 2^62 here: no overflow */
    if ((p + h) % d != 0 && (p + h) < 0) {
        q -= 1; /* C truncates towards zero; floor wanted */
    }
    return q;
}

static int32_t sat(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : (int32_t)v);
}

static const int32_t k_edges[] = {0, 1, -1, 2, -2, 0x7FFF, -0x8000, 0x10000, -0x10000,
                                  0x3FFFFFFF, -0x40000000, INT32_MAX, INT32_MIN, INT32_MAX - 1,
                                  INT32_MIN + 1, 0x12345678, -0x12345678};
#define N_EDGES (sizeof k_edges / sizeof k_edges[0])

static void test_mul64_AllForms_ExactAgainstInt64(void)
{
    for (unsigned long i = 0UL; i < N_RANDOM + N_EDGES * N_EDGES; i++) {
        int32_t a;
        int32_t b;
        if (i < N_EDGES * N_EDGES) {
            a = k_edges[i / N_EDGES];
            b = k_edges[i % N_EDGES];
        } else {
            a = rnd_i32();
            b = rnd_i32();
        }
        const int64_t p = (int64_t)a * (int64_t)b;
        const uint32_t ua = fx_uabs32(a);
        const uint32_t ub = (uint32_t)b;
        TEST_ASSERT_TRUE(fx_mul64(a, b) == p);
        TEST_ASSERT_TRUE(fx_mul64_inl(a, b) == p);
        TEST_ASSERT_TRUE(fx_umul64(ua, ub) == (uint64_t)ua * (uint64_t)ub);
        TEST_ASSERT_TRUE(fx_umul64_inl(ua, ub) == (uint64_t)ua * (uint64_t)ub);
        TEST_ASSERT_TRUE(fx_mul64_su(a, ub) == (int64_t)a * (int64_t)ub);
        TEST_ASSERT_TRUE(fx_mul64_su_inl(a, ub) == (int64_t)a * (int64_t)ub);
    }
}

static void test_rshr_LimFormsEqualTheGeneralOnes(void)
{
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const int32_t a = rnd_i32();
        const int32_t b = rnd_i32();
        const int64_t p = (int64_t)a * (int64_t)b; /* |p| <= 2^62 */
        const unsigned n = 1u + rnd32() % 62u;
        TEST_ASSERT_TRUE(fx_rshr64_lim(p, n) == fx_rshr64(p, n));
        TEST_ASSERT_TRUE(fx_rshr64(p, n) == ref_rshr(p, n));
        const unsigned n32 = 1u + rnd32() % 31u;
        const int32_t x = a / 2; /* below INT32_MAX - 2^30 */
        TEST_ASSERT_TRUE(fx_rshr32_lim(x, n32) == fx_rshr32(x, n32));
        TEST_ASSERT_TRUE((int64_t)fx_rshr32(x, n32) == ref_rshr(x, n32));
        TEST_ASSERT_TRUE(fx_rshr_sat32(p, n) == sat(ref_rshr(p, n)));
    }
    /* the bounds of the lim forms */
    TEST_ASSERT_TRUE(fx_rshr64_lim(INT64_C(1) << 62, 1u) == INT64_C(1) << 61);
    TEST_ASSERT_TRUE(fx_rshr64_lim(-(INT64_C(1) << 62), 62u) == -1);
    TEST_ASSERT_TRUE(fx_rshr32_lim(INT32_MAX - 0x4000, 15u) == 65535); /* (2^31 - 1) / 2^15 */
    TEST_ASSERT_TRUE(fx_rshr32_lim(INT32_MIN, 31u) == -1);
}

/* fx_mulq: round(a b / 2^n) saturated; exact unless the by-parts path is on (18 <= n <= 31:
 * within 1 LSB, saturating alike) */
static void test_mulq_RoundedSaturatedProduct(void)
{
    unsigned worst = 0u;
    for (unsigned long i = 0UL; i < N_RANDOM + N_EDGES * N_EDGES * 4UL; i++) {
        int32_t a;
        int32_t b;
        unsigned n;
        if (i < N_EDGES * N_EDGES * 4UL) {
            a = k_edges[(i / 4UL) / N_EDGES];
            b = k_edges[(i / 4UL) % N_EDGES];
            n = (unsigned[]){1u, 18u, 30u, 31u}[i % 4UL];
        } else {
            a = rnd_i32();
            b = rnd_i32();
            n = 1u + rnd32() % 31u;
        }
        const int32_t ref = sat(ref_rshr((int64_t)a * (int64_t)b, n));
        const int32_t got = fx_mulq(a, b, n);
        const int64_t d = (int64_t)got - ref;
        const unsigned e = (unsigned)(d < 0 ? -d : d);
        worst = e > worst ? e : worst;
        if (FX_MUL_BY_PARTS && n >= 18u && n <= 31u) {
            TEST_ASSERT_TRUE(e <= 1u);
        } else {
            TEST_ASSERT_EQUAL_INT(ref, got);
        }
    }
    imuq_test_printf("    fx_mulq: largest difference from round(a b / 2^n) %u LSB (%s path)\n", worst,
                     FX_MUL_BY_PARTS ? "by-parts" : "64-bit product");
}

/* the Madgwick filter's small products: fx_mul_rshr32 exact for |a b| < 2^31 - 2^(n-1);
 * fx_mulq30_small within 2 LSB of round(a b / 2^30) for |a| < 1.75 2^30, |b| <= 2^28 */
static void test_smallProducts_WithinTheirBounds(void)
{
    unsigned worst = 0u;
    for (unsigned long i = 0UL; i < N_RANDOM; i++) {
        const int32_t a = (int32_t)(rnd32() % 65535u) - 32767; /* below 2^16: exact in int32 */
        const int32_t b = (int32_t)(rnd32() % 65535u) - 32767;
        const unsigned n = 1u + rnd32() % 31u;
        TEST_ASSERT_TRUE((int64_t)fx_mul_rshr32(a, b, n) == ref_rshr((int64_t)a * b, n));
        const int32_t q = (int32_t)((int64_t)(rnd32() % 3758096383u) - 1879048191); /* |q| < 1.75 2^30 */
        const int32_t t = (int32_t)((int64_t)(rnd32() % 536870913u) - 268435456); /* |t| <= 2^28 */
        const int64_t d = (int64_t)fx_mulq30_small(q, t) - ref_rshr((int64_t)q * t, 30u);
        const unsigned e = (unsigned)(d < 0 ? -d : d);
        worst = e > worst ? e : worst;
        TEST_ASSERT_TRUE(e <= 2u);
    }
    imuq_test_printf("    fx_mulq30_small: largest difference %u LSB\n", worst);
}

/* a random unit quaternion in Q1.30 (and its double copy) */
static void rnd_unit_q30(int32_t q[4], double d[4])
{
    double n;
    do {
        n = 0.0;
        for (int i = 0; i < 4; i++) {
            d[i] = (double)(int32_t)rnd32() / 2147483648.0;
            n += d[i] * d[i];
        }
    } while (n < 1e-3 || n > 1.0);
    n = sqrt(n);
    for (int i = 0; i < 4; i++) {
        d[i] /= n;
        q[i] = (int32_t)lround(d[i] * 1073741824.0);
        d[i] = (double)q[i] / 1073741824.0;
    }
}

static void ref_qmul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

static void ref_rotate(const double q[4], const double v[3], double r[3])
{
    const double t[4] = {-q[1] * v[0] - q[2] * v[1] - q[3] * v[2], q[0] * v[0] + q[2] * v[2] - q[3] * v[1],
                         q[0] * v[1] - q[1] * v[2] + q[3] * v[0], q[0] * v[2] + q[1] * v[1] - q[2] * v[0]};
    const double c[4] = {q[0], -q[1], -q[2], -q[3]};
    double o[4];
    ref_qmul(t, c, o);
    r[0] = o[1];
    r[1] = o[2];
    r[2] = o[3];
}

/* The robust filter's kernels: the Q1.30 product (4 LSB: four fx_mulq roundings), the coarse
 * product and the Q1.15 rotation (to 2^-15 of their Q1.15 rounding), the fine rotation, the
 * rotation rows, normalisation (one Newton step near unit, exact otherwise, zero -> identity) */
static void test_quatKernels_AgainstDouble(void)
{
    double w_mul = 0.0, w_coarse = 0.0, w_rot15 = 0.0, w_fine = 0.0, w_rows = 0.0, w_norm = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM / 4UL; i++) {
        int32_t a[4], b[4], o[4], v[3], r3[3], rows[6], r2[6];
        double ad[4], bd[4], rd[4], vd[3], rr[3];
        rnd_unit_q30(a, ad);
        rnd_unit_q30(b, bd);
        ref_qmul(ad, bd, rd);
        fx_q30_mul(a, b, o);
        for (int k = 0; k < 4; k++) {
            w_mul = fmax(w_mul, fabs((double)o[k] - rd[k] * 1073741824.0));
        }
        fx_q30_mul_coarse(a, b, o);
        for (int k = 0; k < 4; k++) {
            w_coarse = fmax(w_coarse, fabs((double)o[k] / 1073741824.0 - rd[k]));
        }
        for (int k = 0; k < 3; k++) {
            v[k] = (int32_t)(rnd32() % 268435455u) - 134217727; /* within +-2^27 */
            vd[k] = (double)v[k];
        }
        ref_rotate(ad, vd, rr);
        fx_q30_rotate15(a, v, r3);
        for (int k = 0; k < 3; k++) {
            w_rot15 = fmax(w_rot15, fabs((double)r3[k] - rr[k]) / 134217728.0);
        }
        fx_q30_rotate_fine(a, v, r3);
        for (int k = 0; k < 3; k++) {
            w_fine = fmax(w_fine, fabs((double)r3[k] - rr[k]));
        }
        fx_q30_rot_rows(a, rows, false);
        fx_q30_rot_rows(a, r2, true);
        {
            const double w = ad[0], x = ad[1], y = ad[2], z = ad[3];
            const double ref[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                                   2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                                   2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
            for (int k = 0; k < 6; k++) {
                w_rows = fmax(w_rows, fabs((double)rows[k] / 1073741824.0 - ref[k]));
            }
            for (int k = 0; k < 3; k++) {
                w_rows = fmax(w_rows, fabs((double)r2[k] / 1073741824.0 - ref[6 + k]));
            }
        }
        /* scaled off unit by up to 1e-4 (Newton step) or by 2x (exact path) */
        {
            const double f = (i % 2UL == 0UL) ? 1.0 + 1e-4 * ((double)(int32_t)rnd32() / 2147483648.0) : 0.5;
            int32_t q[4];
            for (int k = 0; k < 4; k++) {
                q[k] = (int32_t)lround(ad[k] * f * 1073741824.0);
            }
            fx_q30_normalize(q);
            for (int k = 0; k < 4; k++) {
                w_norm = fmax(w_norm, fabs((double)q[k] / 1073741824.0 - ad[k]));
            }
        }
    }
    imuq_test_printf("    q30_mul %.1f LSB, mul_coarse %.2e, rotate15 %.2e (of 2^27), rotate_fine %.1f LSB, "
                     "rows %.2e, normalize %.2e\n", w_mul, w_coarse, w_rot15, w_fine, w_rows, w_norm);
    TEST_ASSERT_TRUE(w_mul <= 4.5);
    TEST_ASSERT_TRUE(w_coarse < 2e-4);
    TEST_ASSERT_TRUE(w_rot15 < 2e-4);
    TEST_ASSERT_TRUE(w_fine <= 12.0);
    TEST_ASSERT_TRUE(w_rows < 2e-4);
    TEST_ASSERT_TRUE(w_norm < 1e-8 * 16.0);
    {
        int32_t z[4] = {0, 0, 0, 0};
        fx_q30_normalize(z);
        TEST_ASSERT_EQUAL_INT(FX_ONE_Q30, z[0]);
        TEST_ASSERT_EQUAL_INT(0, z[1]);
    }
}

/* CORDIC with magnitude: angle within 2.5e-6 rad of atan2, magnitude within 1 LSB + 1e-7
 * relative (saturated beyond int32), over every quadrant and magnitudes from 1 to 2^31.5;
 * (0, 0) gives 0 and 0 */
static void test_cordic_AngleAndMagnitude(void)
{
    double wa = 0.0, wm = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM / 4UL; i++) {
        const int32_t y = rnd_i32();
        const int32_t x = rnd_i32();
        int32_t mag = 0;
        const int32_t a = fx_cordic_atan2_mag(y, x, &mag);
        if (x == 0 && y == 0) {
            continue;
        }
        double d = (double)a / 536870912.0 - atan2((double)y, (double)x);
        if (d > 3.14159265358979323846) { /* (-pi, pi] against atan2's [-pi, pi] */
            d -= 2.0 * 3.14159265358979323846;
        } else if (d < -3.14159265358979323846) {
            d += 2.0 * 3.14159265358979323846;
        }
        d = fabs(d);
        wa = fmax(wa, d);
        const double m = hypot((double)x, (double)y);
        if (m < 2147483647.0) {
            /* the magnitude is an integer: 1 LSB, plus the CORDIC's relative error */
            wm = fmax(wm, (fabs((double)mag - m) - 1.0) / m);
        } else {
            TEST_ASSERT_EQUAL_INT(INT32_MAX, mag); /* saturated */
        }
    }
    imuq_test_printf("    cordic: angle %.2e rad, magnitude %.2e relative\n", wa, wm);
    TEST_ASSERT_TRUE(wa < 2.5e-6);
    TEST_ASSERT_TRUE(wm < 1e-7);
    {
        int32_t mag = 7;
        TEST_ASSERT_EQUAL_INT(0, fx_cordic_atan2_mag(0, 0, &mag));
        TEST_ASSERT_EQUAL_INT(0, mag);
    }
}

/* the Kalman-gain scalars: recip within 2^-14 relative, mul_pow2_sat within 0.5 + 2^-30 relative
 * and saturating at 2^62, shift_sat32 and shl_sat32 saturating */
static void test_gainScalars_WithinTheirBounds(void)
{
    double wr = 0.0, wp = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM / 4UL; i++) {
        const uint64_t x = ((uint64_t)rnd32() << (rnd32() % 31u)) | 1u;
        int e = 0;
        const uint32_t m = fx_recip(x, &e);
        wr = fmax(wr, fabs((double)m * pow(2.0, -(double)e) * (double)x - 1.0));
        const uint64_t a = ((uint64_t)rnd32() << (rnd32() % 20u)) | 1u;
        const uint32_t b = rnd32() | 1u;
        const int sh = (int)(rnd32() % 40u) - 30;
        const double ref = (double)a * (double)b * pow(2.0, (double)sh);
        const uint64_t p = fx_mul_pow2_sat(a, b, sh);
        if (ref < 4.0e18) {
            /* a reduced to 32 bits (2^-31 relative), then one rounding of the result */
            wp = fmax(wp, (fabs((double)p - ref) - 0.5) / ref);
        } else if (ref >= 4.7e18) {
            TEST_ASSERT_TRUE(p == (uint64_t)1u << 62);
        }
    }
    imuq_test_printf("    recip %.2e, mul_pow2_sat %.2e relative\n", wr, wp);
    TEST_ASSERT_TRUE(wr < 6.2e-5);
    TEST_ASSERT_TRUE(wp < 1e-9);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, fx_shift_sat32(INT64_C(1) << 40, -5));
    TEST_ASSERT_EQUAL_INT(INT32_MIN, fx_shift_sat32(-(INT64_C(1) << 40), 0));
    TEST_ASSERT_EQUAL_INT(3, fx_shift_sat32(12, 2));
    TEST_ASSERT_EQUAL_INT(0, fx_shift_sat32(INT64_C(1) << 60, 63));
    TEST_ASSERT_EQUAL_INT(INT32_MAX, fx_shl_sat32(INT32_MAX / 2 + 1, 1));
    TEST_ASSERT_EQUAL_INT(-64, fx_shl_sat32(-2, 5));
}

/* the Madgwick filter's Q15 direction kernels: block15 puts the largest component in
 * [2^14, 2^15) with one common rounding shift, unit15 gives a Q15 unit vector (2^-15 class),
 * rsqrt_norm 2^31 / sqrt(x) on [2^30, 2^32) and isqrt_fast sqrt(x) on [2^14, 2^32), both to
 * 2^-14 relative (plus the final rounding) */
static void test_q15Kernels_WithinTheirBounds(void)
{
    double wu = 0.0, wr = 0.0, wi = 0.0;
    for (unsigned long i = 0UL; i < N_RANDOM / 4UL; i++) {
        const int n = (i % 2UL == 0UL) ? 3 : 4;
        const unsigned bits = 1u + rnd32() % 30u; /* |v_i| <= 2^30 */
        int32_t v[4], w[4], u[4];
        double vn = 0.0;
        for (int k = 0; k < n; k++) {
            v[k] = (int32_t)((int64_t)(rnd32() % ((1u << bits) + 1u)) - (int64_t)(1u << (bits - 1u)));
            vn += (double)v[k] * (double)v[k];
        }
        const bool nz = vn > 0.0;
        TEST_ASSERT_TRUE(fx_block15(v, w, n) == nz);
        TEST_ASSERT_TRUE(fx_unit15(v, u, n) == nz);
        if (!nz) {
            continue;
        }
        int32_t m = 0;
        for (int k = 0; k < n; k++) {
            m = (w[k] < 0 ? -w[k] : w[k]) > m ? (w[k] < 0 ? -w[k] : w[k]) : m;
        }
        TEST_ASSERT_TRUE(m >= 16384 - 1 && m <= 32767);
        vn = sqrt(vn);
        for (int k = 0; k < n; k++) {
            wu = fmax(wu, fabs((double)u[k] / 32768.0 - (double)v[k] / vn));
        }
        const uint32_t x = 0x40000000u + (rnd32() % 0xC0000000u);
        wr = fmax(wr, fabs((double)fx_rsqrt_norm(x) * sqrt((double)x) / 2147483648.0 - 1.0));
        const uint32_t y = 16384u + rnd32() % (UINT32_MAX - 16384u);
        wi = fmax(wi, (fabs((double)fx_isqrt_fast(y) - sqrt((double)y)) - 0.5) / sqrt((double)y));
    }
    imuq_test_printf("    unit15 %.2e, rsqrt_norm %.2e relative, isqrt_fast %.2e relative\n", wu, wr, wi);
    TEST_ASSERT_TRUE(wu < 2.5e-4);
    TEST_ASSERT_TRUE(wr < 1e-4);
    TEST_ASSERT_TRUE(wi < 1e-4);
    {
        const int32_t z[3] = {0, 0, 0};
        int32_t o[3] = {5, 5, 5};
        TEST_ASSERT_FALSE(fx_unit15(z, o, 3));
        TEST_ASSERT_EQUAL_INT(0, o[0]);
    }
}

int main(void)
{
    imuq_test_begin("test_fixed_util");
    RUN_TEST(test_mul64_AllForms_ExactAgainstInt64);
    RUN_TEST(test_rshr_LimFormsEqualTheGeneralOnes);
    RUN_TEST(test_mulq_RoundedSaturatedProduct);
    RUN_TEST(test_smallProducts_WithinTheirBounds);
    RUN_TEST(test_quatKernels_AgainstDouble);
    RUN_TEST(test_cordic_AngleAndMagnitude);
    RUN_TEST(test_gainScalars_WithinTheirBounds);
    RUN_TEST(test_q15Kernels_WithinTheirBounds);
    return imuq_test_end();
}
