/* The fixed-point robust filter's low-pass gains (lp_gains, static in src/filter/robust_q30.c,
 * so this suite compiles that source itself) against double precision: the 2nd-order
 * Butterworth gains k_e = C^2 / D, k_p = (2 sqrt(2) C + 2 C^2) / D, C = tan x, D = 1 +
 * sqrt(2) C + C^2, x = w_c dt / 2 from the same quantised half_wc and dt, over the time
 * constants and steps a config admits, and on both sides of the short form's thresholds
 * (x = 2^-7, D - 1 = 2^-6). The gains are computed every update (no cache in the state), so
 * their accuracy is what every sample gets. Built as usual and by `make fixed-parts-test`
 * (the Cortex-M0 products on the host). White-box. */
#include <math.h>
#include <stdint.h>

#include "../src/filter/robust_q30.c"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

typedef struct {
    double ke;
    double kp;
} ref_gains_t;

static ref_gains_t ref_gains(uint32_t half_wc_q24, imuq_dt_q32_t dt)
{
    ref_gains_t r;
    double x = (double)half_wc_q24 / 16777216.0 * ((double)dt / 4294967296.0);
    if (x > 0.25) {
        x = 0.25;
    }
    const double c = tan(x);
    const double d = 1.0 + sqrt(2.0) * c + c * c;
    r.ke = c * c / d;
    r.kp = (2.0 * sqrt(2.0) * c + 2.0 * c * c) / d;
    return r;
}

static double rel_tol(uint32_t half_wc_q24, imuq_dt_q32_t dt)
{
    const double x = (double)half_wc_q24 / 16777216.0 * ((double)dt / 4294967296.0);
    /* C = x below 2^-7 (relative x^2 / 3, twice that in C^2), the series x + x^3/3 above
     * (relative 2 x^4 / 15, and its x^3 term formed in Q1.30: ~0.01 x^2 / 3); the C^2
     * mantissa keeps 30 bits down to x = 2^-25, x itself is Q40 (truncated: 2^-40 / x,
     * twice that in C^2); the products a few LSB */
    const double approx = x < 0.0078125 ? 2.0 * x * x / 3.0 : 4.0 * x * x * x * x / 15.0 + 0.01 * x * x;
    const double mant = x < 2.98e-8 ? 1.0 : 0.0;
    return approx * 1.05 + mant + 2.0 * 9.094947e-13 / x + 1e-8;
}

static unsigned n_checked;
static double worst_ke;
static double worst_kp;

static void check(uint32_t hw, imuq_dt_q32_t dt)
{
    lp_gains_t g;
    lp_gains(hw, dt, &g);
    const ref_gains_t r = ref_gains(hw, dt);
    const double ke = ldexp((double)g.ke_m, -(int)g.ke_sh);
    const double kp = (double)g.kp / 1073741824.0;
    const double tol = rel_tol(hw, dt);
    const double eke = fabs(ke - r.ke) / r.ke;
    const double ekp = fabs(kp - r.kp) - 8.0 / 1073741824.0; /* k_p: Q1.30, 8 LSB absolute */
    if (eke > worst_ke) {
        worst_ke = eke;
    }
    if (ekp / r.kp > worst_kp) {
        worst_kp = ekp / r.kp;
    }
    n_checked++;
    if (!(eke <= tol) || !(ekp <= tol * r.kp)) {
        imuq_test_printf("    half_wc_q24 %lu dt %lu: k_e %.12g (want %.12g), k_p %.12g (want %.12g), tol %.3g\n",
                         (unsigned long)hw, (unsigned long)dt, ke, r.ke, kp, r.kp, tol);
        TEST_FAIL_MESSAGE("low-pass gain outside its bound");
    }
}

/* half_wc_q24 exactly as params_init derives it from a tau_acc in Q16.16 */
static uint32_t half_wc_of(double tau_s)
{
    imuq_robust_config_q30_t c = imuq_robust_default_config_q30;
    imuq_robust_params_q30_t p;
    c.tau_acc_s_q16 = (int32_t)(tau_s * 65536.0 + 0.5);
    c.dt_max_s_uq32 = 42949673u; /* 10 ms: valid for every tau here */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_robust_params_init_q30(&p, &c));
    return p.half_wc_q24;
}

static void test_gains_EveryTauAndStep_WithinTheirBound(void)
{
    static const double taus[] = {0.05, 0.3, 1.0, 3.0, 10.0, 100.0};
    n_checked = 0u;
    worst_ke = 0.0;
    worst_kp = 0.0;
    for (unsigned i = 0u; i < sizeof taus / sizeof taus[0]; ++i) {
        const uint32_t hw = half_wc_of(taus[i]);
        /* dt from 1 us to 0.9 s, 40 steps per decade */
        for (int k = 0; k <= 240; ++k) {
            const double dt = 1e-6 * pow(10.0, (double)k / 40.0);
            if (dt < 0.9) {
                check(hw, (imuq_dt_q32_t)(dt * 4294967296.0 + 0.5));
            }
        }
    }
    imuq_test_printf("    %u cases: worst relative error k_e %.2e, k_p %.2e\n", n_checked, worst_ke, worst_kp);
    TEST_ASSERT_TRUE(n_checked > 1000u);
}

/* On both sides of x = 2^-7 (C = x / the series) and of D - 1 = 2^-6 (1/D by its series /
 * Newton), and at the clamp x = 0.25: within bound, and the two sides agree to the larger
 * bound of the two. */
static void test_gains_AroundTheThresholds_Continuous(void)
{
    const uint32_t hw = half_wc_of(0.3); /* every threshold at a dt below 0.11 s */
    const double hwd = (double)hw / 16777216.0;
    static const double xs[] = {0.0078125, 0.0110, 0.25};
    for (unsigned i = 0u; i < sizeof xs / sizeof xs[0]; ++i) {
        const double dt0 = xs[i] / hwd;
        TEST_ASSERT_TRUE(dt0 < 0.5);
        const imuq_dt_q32_t d0 = (imuq_dt_q32_t)(dt0 * 4294967296.0);
        lp_gains_t a;
        lp_gains_t b;
        for (imuq_dt_q32_t d = d0 - 4000u; d <= d0 + 4000u; d += 250u) {
            check(hw, d);
        }
        lp_gains(hw, d0 - 1u, &a);
        lp_gains(hw, d0 + 1u, &b);
        const double ka = ldexp((double)a.ke_m, -(int)a.ke_sh);
        const double kb = ldexp((double)b.ke_m, -(int)b.ke_sh);
        const double ta = rel_tol(hw, d0 - 1u);
        const double tb = rel_tol(hw, d0 + 1u);
        const double t2 = 2.0 * (ta > tb ? ta : tb);
        TEST_ASSERT_TRUE(fabs(ka - kb) <= t2 * kb);
        TEST_ASSERT_TRUE(fabs((double)a.kp - (double)b.kp) <= t2 * (double)b.kp + 16.0);
    }
}

int main(void)
{
    imuq_test_begin("test_robust_q30_gains");
    RUN_TEST(test_gains_EveryTauAndStep_WithinTheirBound);
    RUN_TEST(test_gains_AroundTheThresholds_Continuous);
    return imuq_test_end();
}
