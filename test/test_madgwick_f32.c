/* Tests of the float32 Madgwick filter (include/imuq/madgwick_f32.h) on synthetic motion with
 * known truth, generated here in double: exact orientation, noise-free or with a fixed-seed
 * noise, sensor readings a = R^T (g up), m = R^T field in the chosen earth frame. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/convert_f32.h"
#include "imuq/madgwick_f32.h"
#include "imuq/quat_f32.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define DEG (3.14159265358979323846 / 180.0)

typedef struct {
    double w, x, y, z;
} qd_t;

static qd_t qd(double w, double x, double y, double z)
{
    qd_t q;
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

static qd_t qd_mul(qd_t a, qd_t b)
{
    return qd(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
              a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}

static qd_t qd_conj(qd_t q)
{
    return qd(q.w, -q.x, -q.y, -q.z);
}

static qd_t qd_norm(qd_t q)
{
    const double n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return qd(q.w / n, q.x / n, q.y / n, q.z / n);
}

/* earth -> sensor: R^T v = q* v q */
static void qd_rot_inv(qd_t q, const double v[3], double out[3])
{
    const qd_t r = qd_mul(qd_mul(qd_conj(q), qd(0.0, v[0], v[1], v[2])), q);
    out[0] = r.x;
    out[1] = r.y;
    out[2] = r.z;
}

static qd_t qd_axis_angle(double x, double y, double z, double ang)
{
    const double n = sqrt(x * x + y * y + z * z);
    const double s = sin(0.5 * ang) / n;
    return qd(cos(0.5 * ang), x * s, y * s, z * s);
}

/* q (x) exp(w dt / 2), exact for constant w */
static qd_t qd_integrate(qd_t q, const double w[3], double dt)
{
    const double n = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (n < 1e-300) {
        return q;
    }
    return qd_norm(qd_mul(q, qd_axis_angle(w[0], w[1], w[2], n * dt)));
}

static imuq_quat_f32_t qf(qd_t q)
{
    imuq_quat_f32_t r;
    r.w = (float)q.w;
    r.x = (float)q.x;
    r.y = (float)q.y;
    r.z = (float)q.z;
    return r;
}

static imuq_vec3_f32_t v3(double x, double y, double z)
{
    imuq_vec3_f32_t v;
    v.x = (float)x;
    v.y = (float)y;
    v.z = (float)z;
    return v;
}

static imuq_vec3_f32_t vf(float x, float y, float z)
{
    imuq_vec3_f32_t v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

/* angle (rad) between a float estimate and a double truth */
static double err_rad(imuq_quat_f32_t e, qd_t t)
{
    const double a[4] = {(double)e.w, (double)e.x, (double)e.y, (double)e.z};
    const double b[4] = {t.w, t.x, t.y, t.z};
    return imuq_test_quat_angle(a, b);
}

/* up and a magnetic field (20 uT north, 40 uT down) in frame e */
static void earth_refs(imuq_earth_frame_t e, double up[3], double field[3])
{
    double north[3] = {1.0, 0.0, 0.0};
    int i;
    up[0] = 0.0;
    up[1] = 0.0;
    up[2] = (e == IMUQ_EARTH_NED) ? -1.0 : 1.0;
    if (e == IMUQ_EARTH_ENU) {
        north[0] = 0.0;
        north[1] = 1.0;
    }
    for (i = 0; i < 3; ++i) {
        field[i] = 20.0 * north[i] - 40.0 * up[i];
    }
}

static uint32_t g_rng = 1u;
static double rnd(void) /* uniform [-1, 1) */
{
    g_rng = g_rng * 1664525u + 1013904223u;
    return (double)(g_rng >> 8) / 8388608.0 - 1.0;
}

static qd_t random_quat(void)
{
    return qd_norm(qd(rnd(), rnd(), rnd(), rnd()));
}

/* noise-free readings at truth q */
static void sense(qd_t q, imuq_earth_frame_t e, imuq_vec3_f32_t *a, imuq_vec3_f32_t *m)
{
    double up[3], field[3], s[3];
    earth_refs(e, up, field);
    up[0] *= 9.81;
    up[1] *= 9.81;
    up[2] *= 9.81;
    qd_rot_inv(q, up, s);
    *a = v3(s[0], s[1], s[2]);
    qd_rot_inv(q, field, s);
    *m = v3(s[0], s[1], s[2]);
}

static imuq_madgwick_f32_t make_filter(float beta, imuq_earth_frame_t e)
{
    imuq_madgwick_f32_t f;
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    c.beta = beta;
    c.earth = e;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    return f;
}

/* ---- configuration ----------------------------------------------------------------------- */
static void test_init_DefaultConfig_IsValidAndUninitialised(void)
{
    imuq_madgwick_f32_t f;
    const imuq_quat_f32_t id = {1.0f, 0.0f, 0.0f, 0.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &imuq_madgwick_default_config_f32));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_f32(&f));
    TEST_ASSERT_QUAT_WITHIN(0.0, id, imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_TRUE(sizeof(imuq_madgwick_f32_t) <= 64u);
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.1, imuq_madgwick_default_config_f32.beta);
    TEST_ASSERT_EQUAL_INT(IMUQ_EARTH_ENU, imuq_madgwick_default_config_f32.earth);
}

/* Out-of-range numbers, NaN, Inf and NULL are test_bad_filter's (test_bad_madgwick_init_*);
 * here the enum fields. */
static void test_init_InvalidEarthOrStart_ReturnsConfigErrorAndLeavesFilterUnusable(void)
{
    imuq_madgwick_config_f32_t c;
    imuq_madgwick_f32_t f;
    int i;
    for (i = 0; i < 2; ++i) {
        c = imuq_madgwick_default_config_f32;
        if (i == 0) {
            c.earth = (imuq_earth_frame_t)7;
        } else {
            c.start = (imuq_madgwick_start_t)5;
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_madgwick_init_f32(&f, &c));
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                              imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), v3(0, 0, 1), 0.01f));
    }
}

/* ---- start-up ---------------------------------------------------------------------------- */
static void test_firstSample_Marg_SetsTheTrueOrientationInEveryFrame(void)
{
    const imuq_earth_frame_t frames[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};
    int fi, k;
    for (fi = 0; fi < 3; ++fi) {
        for (k = 0; k < 50; ++k) {
            const qd_t t = random_quat();
            imuq_madgwick_f32_t f = make_filter(0.1f, frames[fi]);
            imuq_vec3_f32_t a, m;
            sense(t, frames[fi], &a, &m);
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(0.1, 0.2, 0.3), a, m, 0.01f));
            TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
            TEST_ASSERT_TRUE(err_rad(imuq_madgwick_get_quat_f32(&f), t) < 2e-5);
        }
    }
}

static void test_firstSample_Imu_SetsTheTrueTilt(void)
{
    int k;
    for (k = 0; k < 50; ++k) {
        const qd_t t = random_quat();
        imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
        imuq_vec3_f32_t a, m, up;
        sense(t, IMUQ_EARTH_ENU, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), a, 0.01f));
        up = imuq_madgwick_get_gravity_f32(&f);
        TEST_ASSERT_FLOAT_WITHIN(2e-6, (double)a.x / 9.81, up.x);
        TEST_ASSERT_FLOAT_WITHIN(2e-6, (double)a.y / 9.81, up.y);
        TEST_ASSERT_FLOAT_WITHIN(2e-6, (double)a.z / 9.81, up.z);
    }
}

/* The closed-form start-up (no trigonometry) gives the orientation of
 * imuq_quat_from_gravity_f32 (yaw 0) in IMU mode, also for the directions where a half-angle
 * formula degenerates: upside down, acc along +-x and +-y, and tiny or huge scales. */
static void test_firstSample_Imu_EqualsQuatFromGravityIncludingDegenerateDirections(void)
{
    static const float dirs[][3] = {{0, 0, 1},     {0, 0, -1},       {1, 0, 0},     {-1, 0, 0},
                                    {0, 1, 0},     {0, -1, 0},       {0, 1e-8f, -1}, {0, -1e-8f, -1},
                                    {0.3f, -0.4f, -0.8f}, {-0.9f, 0.1f, 0.2f}, {1e-14f, 0, -1e-14f},
                                    {3e14f, 1e14f, -2e14f}};
    int i;
    for (i = 0; i < (int)(sizeof dirs / sizeof dirs[0]); ++i) {
        const imuq_vec3_f32_t a = vf(dirs[i][0], dirs[i][1], dirs[i][2]);
        imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_NWU);
        imuq_quat_f32_t want;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_from_gravity_f32(a, IMUQ_EARTH_NWU, &want));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), a, 0.01f));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
        TEST_ASSERT_QUAT_WITHIN(1e-6, want, imuq_madgwick_get_quat_f32(&f));
    }
}

/* MARG start-up with the horizontal field pointing anywhere, exactly south included (the
 * heading half-angle's degenerate case): acc maps to up and the field's horizontal part to
 * north; a field along acc gives the IMU start and IMU_ONLY. */
static void test_firstSample_Marg_AnyHeadingIncludingSouth_MapsFieldToNorth(void)
{
    static const float heads[] = {0.0f, 1.0f, -1.0f, 3.14159265f, -3.14159265f, 2.5f, -2.5f, 1.5707964f};
    int i;
    for (i = 0; i < (int)(sizeof heads / sizeof heads[0]); ++i) {
        /* sensor frame: acc up along z (tilted a little), field with horizontal direction heads[i] */
        const imuq_vec3_f32_t a = vf(0.1f, -0.2f, 9.8f);
        const imuq_vec3_f32_t m = vf(20.0f * cosf(heads[i]), 20.0f * sinf(heads[i]), -40.0f);
        imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_NWU);
        imuq_quat_f32_t q;
        imuq_vec3_f32_t up;
        imuq_vec3_f32_t h;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), a, m, 0.01f));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
        q = imuq_madgwick_get_quat_f32(&f);
        up = imuq_quat_rotate_f32(q, a);
        h = imuq_quat_rotate_f32(q, m);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, (double)up.x / 9.8025);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.0, (double)up.y / 9.8025);
        TEST_ASSERT_FLOAT_WITHIN(2e-6, 0.0, (double)h.y / 20.0); /* heading north: h_y = 0, h_x > 0 */
        TEST_ASSERT_TRUE(h.x > 0.0f);
    }
    {
        imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_NWU);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), vf(0, 0, 9.8f),
                                                                      vf(0, 0, -40.0f), 0.01f));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY,
                              imuq_madgwick_get_flags_f32(&f));
    }
}

/* The MARG step weights the magnetometer by |a| / |m|^2 with |m|^2 in (1e-20, 1e20); beyond,
 * the full path normalises m first. Either way one update depends on the field's direction
 * only: from the same state, the field in uT, scaled by 1e-4, 1e-12 and 1e12 (the two
 * paths), gives the same estimate to rounding. (A long run would not do: the normalised
 * gradient step dithers by beta dt near convergence and amplifies rounding.) */
static void test_update_MagnetometerScale_DoesNotChangeTheStep(void)
{
    static const float scales[] = {1.0f, 1e-4f, 1e-12f, 1e12f};
    const imuq_quat_f32_t q0 = qf(qd_axis_angle(0.3, -0.5, 0.8, 25.0 * DEG));
    imuq_quat_f32_t q[4];
    int s;
    for (s = 0; s < 4; ++s) {
        imuq_madgwick_f32_t f = make_filter(0.3f, IMUQ_EARTH_ENU);
        const imuq_vec3_f32_t m = vf(20.0f * scales[s], 5.0f * scales[s], -40.0f * scales[s]);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, q0));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, vf(0.3f, -0.2f, 0.4f),
                                                                      vf(0.5f, 0.3f, 9.7f), m, 0.01f));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
        q[s] = imuq_madgwick_get_quat_f32(&f);
    }
    TEST_ASSERT_TRUE(err_rad(q[0], qd((double)q0.w, (double)q0.x, (double)q0.y, (double)q0.z)) > 1e-3); /* the step did move */
    TEST_ASSERT_QUAT_WITHIN(1e-6, q[0], q[1]);
    TEST_ASSERT_QUAT_WITHIN(1e-6, q[0], q[2]);
    TEST_ASSERT_QUAT_WITHIN(1e-6, q[0], q[3]);
}

/* START_IDENTITY installs no start-up hook (a firmware calling only the updates does not link
 * the start-up code either way); FIRST_SAMPLE installs it. */
static void test_init_StartMode_SetsTheStartupHookOnlyForFirstSample(void)
{
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    imuq_madgwick_f32_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    TEST_ASSERT_TRUE(f.startup != NULL);
    c.start = IMUQ_MADGWICK_START_IDENTITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    TEST_ASSERT_TRUE(f.startup == NULL);
}

static void test_startIdentity_StartsAtIdentityInitialised(void)
{
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    imuq_madgwick_f32_t f;
    const imuq_quat_f32_t id = {1.0f, 0.0f, 0.0f, 0.0f};
    c.start = IMUQ_MADGWICK_START_IDENTITY;
    c.earth = IMUQ_EARTH_NED;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_QUAT_WITHIN(1e-7, id, imuq_madgwick_get_quat_f32(&f));
}

/* ---- convergence and steady state ---------------------------------------------------------- */
/* Madgwick's discrete update q_k = q_(k-1) + dt q_dot(q_(k-1), w_k, a_k, m_k) ends one sample
 * period ahead of the sample's time: against the truth one period later the error is only the
 * dither of the normalised gradient step (~beta dt); against the sample's own time a constant
 * rotation adds |w| dt. Both are checked. */
static double lead_err(imuq_quat_f32_t e, qd_t t, const double w[3], double dt)
{
    return err_rad(e, qd_integrate(t, w, dt));
}

/* A 90 degree initial error (about a tilted axis) falls below 1 degree within 20 s
 * (beta 0.1 rad/s at 100 Hz: Madgwick's filter closes the error at ~beta rad/s). */
static void test_convergence_From90DegreesError_Within20Seconds(void)
{
    const double dt = 0.01, w[3] = {0.2, -0.1, 0.3};
    qd_t t = qd_axis_angle(1.0, 2.0, 3.0, 0.7);
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
    double conv_t = -1.0;
    int k;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, qf(qd_mul(t, qd_axis_angle(1.0, -1.0, 0.5, 90.0 * DEG)))));
    TEST_ASSERT_TRUE(fabs(err_rad(imuq_madgwick_get_quat_f32(&f), t) - 90.0 * DEG) < 1e-5);
    for (k = 0; k < 3000; ++k) {
        imuq_vec3_f32_t a, m;
        t = qd_integrate(t, w, dt);
        sense(t, IMUQ_EARTH_ENU, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(w[0], w[1], w[2]), a, m, (float)dt));
        if (conv_t < 0.0 && err_rad(imuq_madgwick_get_quat_f32(&f), t) < 1.0 * DEG) {
            conv_t = (double)(k + 1) * dt;
        }
    }
    imuq_test_printf("  90 deg -> 1 deg in %.2f s (beta 0.1, 100 Hz)\n", conv_t);
    TEST_ASSERT_TRUE(conv_t > 0.0 && conv_t <= 20.0);
    TEST_ASSERT_TRUE(lead_err(imuq_madgwick_get_quat_f32(&f), t, w, dt) < 0.1 * DEG);
}

/* Noise-free constant rotation (0.62 rad/s) at 286 Hz, beta 0.1: from 10 s on, the MARG error
 * stays <= 0.05 deg against the truth one period later, and <= 0.05 deg + |w| dt against the
 * sample's time. The IMU filter puts the whole step into the two tilt axes, so its dither is
 * larger: its tilt stays <= 0.08 deg (measured 0.057). */
static void test_steadyState_NoiseFreeConstantRotation_Below005Degrees(void)
{
    const double dt = 0.0035, w[3] = {0.3, -0.2, 0.5};
    const double wdt = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * dt;
    qd_t t = qd_axis_angle(0.3, 1.0, -0.2, 1.1);
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
    imuq_madgwick_f32_t g = make_filter(0.1f, IMUQ_EARTH_ENU);
    double worst = 0.0, worst_now = 0.0, worst_tilt = 0.0;
    int k;
    for (k = 0; k < 8572; ++k) { /* 30 s */
        imuq_vec3_f32_t a, m, an, mn, up;
        t = qd_integrate(t, w, dt);
        sense(t, IMUQ_EARTH_ENU, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(w[0], w[1], w[2]), a, m, (float)dt));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&g, v3(w[0], w[1], w[2]), a, (float)dt));
        if (k * dt >= 10.0) {
            const double e = lead_err(imuq_madgwick_get_quat_f32(&f), t, w, dt);
            const double e_now = err_rad(imuq_madgwick_get_quat_f32(&f), t);
            double dot;
            sense(qd_integrate(t, w, dt), IMUQ_EARTH_ENU, &an, &mn);
            up = imuq_madgwick_get_gravity_f32(&g);
            dot = ((double)up.x * (double)an.x + (double)up.y * (double)an.y + (double)up.z * (double)an.z) / 9.81;
            worst = (e > worst) ? e : worst;
            worst_now = (e_now > worst_now) ? e_now : worst_now;
            dot = acos(dot > 1.0 ? 1.0 : dot);
            worst_tilt = (dot > worst_tilt) ? dot : worst_tilt;
        }
    }
    imuq_test_printf("  steady state: MARG %.4f deg (%.4f at the sample time, |w| dt %.4f), IMU tilt %.4f deg\n",
                     worst / DEG, worst_now / DEG, wdt / DEG, worst_tilt / DEG);
    TEST_ASSERT_TRUE(worst <= 0.05 * DEG);
    TEST_ASSERT_TRUE(worst_now <= 0.05 * DEG + wdt);
    TEST_ASSERT_TRUE(worst_tilt <= 0.08 * DEG);
}

/* ---- the magnetic reference ---------------------------------------------------------------- */
/* The classic C code's reference: it computes b_x = sqrt(h_x^2 + h_y^2), b_z = h_z and then uses
 * them as 2 b_x, 2 b_z, i.e. its prediction is R^T b / 2. Residual at truth, in double. */
static double halved_reference_residual(qd_t t, const imuq_vec3_f32_t m)
{
    const double n = sqrt((double)m.x * (double)m.x + (double)m.y * (double)m.y + (double)m.z * (double)m.z);
    const qd_t h = qd_mul(qd_mul(t, qd(0.0, (double)m.x / n, (double)m.y / n, (double)m.z / n)), qd_conj(t));
    const double b[3] = {0.5 * sqrt(h.x * h.x + h.y * h.y), 0.0, 0.5 * h.z};
    double p[3];
    qd_rot_inv(t, b, p);
    return sqrt((p[0] - (double)m.x / n) * (p[0] - (double)m.x / n) + (p[1] - (double)m.y / n) * (p[1] - (double)m.y / n) +
                (p[2] - (double)m.z / n) * (p[2] - (double)m.z / n));
}

static void test_residual_AtTheTrueOrientation_IsZero_HalvedReferenceIsNot(void)
{
    int k;
    for (k = 0; k < 100; ++k) {
        const qd_t t = random_quat();
        /* NWU so that the filter's internal frame is the truth's frame */
        imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_NWU);
        imuq_vec3_f32_t a, m;
        float res = -1.0f;
        sense(t, IMUQ_EARTH_NWU, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, qf(t)));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_f32(&f, a, m, &res));
        TEST_ASSERT_TRUE(res >= 0.0f && res <= 1e-6f);
        TEST_ASSERT_TRUE(halved_reference_residual(t, m) > 0.4);
    }
}

/* One update equals Madgwick's published equations (his C code with the corrected reference),
 * evaluated here in double: checks the closed form q (x) (r, u) the filter uses. */
static qd_t classic_step(qd_t q, const double g[3], const double acc[3], const double mag[3], double beta,
                         double dt, int use_mag)
{
    double q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z, s0, s1, s2, s3, n;
    const double na = sqrt(acc[0] * acc[0] + acc[1] * acc[1] + acc[2] * acc[2]);
    const double ax = acc[0] / na, ay = acc[1] / na, az = acc[2] / na;
    double qd0 = 0.5 * (-q1 * g[0] - q2 * g[1] - q3 * g[2]);
    double qd1 = 0.5 * (q0 * g[0] + q2 * g[2] - q3 * g[1]);
    double qd2 = 0.5 * (q0 * g[1] - q1 * g[2] + q3 * g[0]);
    double qd3 = 0.5 * (q0 * g[2] + q1 * g[1] - q2 * g[0]);
    const double f1 = 2.0 * (q1 * q3 - q0 * q2) - ax, f2 = 2.0 * (q0 * q1 + q2 * q3) - ay;
    const double f3 = 1.0 - 2.0 * (q1 * q1 + q2 * q2) - az;
    s0 = -2.0 * q2 * f1 + 2.0 * q1 * f2;
    s1 = 2.0 * q3 * f1 + 2.0 * q0 * f2 - 4.0 * q1 * f3;
    s2 = -2.0 * q0 * f1 + 2.0 * q3 * f2 - 4.0 * q2 * f3;
    s3 = 2.0 * q1 * f1 + 2.0 * q2 * f2;
    if (use_mag) {
        const double nm = sqrt(mag[0] * mag[0] + mag[1] * mag[1] + mag[2] * mag[2]);
        const double mx = mag[0] / nm, my = mag[1] / nm, mz = mag[2] / nm;
        const qd_t h = qd_mul(qd_mul(q, qd(0.0, mx, my, mz)), qd_conj(q));
        const double b2x = 2.0 * sqrt(h.x * h.x + h.y * h.y), b2z = 2.0 * h.z; /* corrected */
        const double b4x = 2.0 * b2x, b4z = 2.0 * b2z;
        const double f4 = b2x * (0.5 - q2 * q2 - q3 * q3) + b2z * (q1 * q3 - q0 * q2) - mx;
        const double f5 = b2x * (q1 * q2 - q0 * q3) + b2z * (q0 * q1 + q2 * q3) - my;
        const double f6 = b2x * (q0 * q2 + q1 * q3) + b2z * (0.5 - q1 * q1 - q2 * q2) - mz;
        s0 += -b2z * q2 * f4 + (-b2x * q3 + b2z * q1) * f5 + b2x * q2 * f6;
        s1 += b2z * q3 * f4 + (b2x * q2 + b2z * q0) * f5 + (b2x * q3 - b4z * q1) * f6;
        s2 += (-b4x * q2 - b2z * q0) * f4 + (b2x * q1 + b2z * q3) * f5 + (b2x * q0 - b4z * q2) * f6;
        s3 += (-b4x * q3 + b2z * q1) * f4 + (-b2x * q0 + b2z * q2) * f5 + b2x * q1 * f6;
    }
    n = sqrt(s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
    qd0 -= beta * s0 / n;
    qd1 -= beta * s1 / n;
    qd2 -= beta * s2 / n;
    qd3 -= beta * s3 / n;
    return qd_norm(qd(q0 + qd0 * dt, q1 + qd1 * dt, q2 + qd2 * dt, q3 + qd3 * dt));
}

static void test_update_EqualsMadgwicksEquationsWithTheCorrectedReference(void)
{
    int k, mode;
    for (mode = 0; mode < 2; ++mode) {
        for (k = 0; k < 200; ++k) {
            const qd_t q = random_quat();
            const double g[3] = {2.0 * rnd(), 2.0 * rnd(), 2.0 * rnd()};
            const double a[3] = {5.0 * rnd(), 5.0 * rnd(), 5.0 * rnd() + 9.0};
            const double m[3] = {30.0 * rnd(), 30.0 * rnd(), 30.0 * rnd()};
            const double beta = 0.5, dt = 0.02;
            imuq_madgwick_f32_t f = make_filter((float)beta, IMUQ_EARTH_NWU);
            const qd_t e = classic_step(qd_norm(q), g, a, m, beta, dt, mode);
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, qf(q)));
            if (mode) {
                TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(g[0], g[1], g[2]), v3(a[0], a[1], a[2]),
                                                                             v3(m[0], m[1], m[2]), (float)dt));
            } else {
                TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(g[0], g[1], g[2]), v3(a[0], a[1], a[2]),
                                                                            (float)dt));
            }
            /* the step is beta dt = 0.01 rad: float rounding of q (~1e-7) dominates */
            TEST_ASSERT_TRUE(err_rad(imuq_madgwick_get_quat_f32(&f), e) < 1e-6);
        }
    }
}

/* ---- bad input ----------------------------------------------------------------------------- */
static void state_copy(const imuq_madgwick_f32_t *f, float out[7])
{
    memcpy(out, f->q, sizeof f->q);
    memcpy(out + 4, f->bias, sizeof f->bias);
}

static void test_badInput_NonFiniteAnyInput_RejectedStateUnchangedCounted(void)
{
    const float bad[3] = {(float)NAN, (float)INFINITY, -(float)INFINITY};
    int which, b, mode;
    uint32_t count = 0u;
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    imuq_madgwick_f32_t f;
    c.zeta = 0.01f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), v3(1, 2, 9), v3(20, 3, -40), 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(0.1, 0, 0), v3(1, 2, 9), v3(20, 3, -40), 0.01f));
    for (mode = 0; mode < 2; ++mode) {
        for (which = 0; which < 10; ++which) {
            for (b = 0; b < 3; ++b) {
                float in[10] = {0.1f, -0.2f, 0.3f, 1.0f, 2.0f, 9.0f, 20.0f, 3.0f, -40.0f, 0.01f};
                float before[7], after[7];
                imuq_status_t st;
                if (mode == 0 && which >= 6 && which <= 8) {
                    continue; /* IMU has no mag */
                }
                in[which] = bad[b];
                state_copy(&f, before);
                if (mode) {
                    st = imuq_madgwick_update_marg_f32(&f, vf(in[0], in[1], in[2]), vf(in[3], in[4], in[5]),
                                                       vf(in[6], in[7], in[8]), in[9]);
                } else {
                    st = imuq_madgwick_update_imu_f32(&f, vf(in[0], in[1], in[2]), vf(in[3], in[4], in[5]), in[9]);
                }
                state_copy(&f, after);
                count++;
                TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, st);
                TEST_ASSERT_EQUAL_MEMORY(before, after, sizeof before);
                TEST_ASSERT_EQUAL_UINT(count, imuq_madgwick_get_rejected_f32(&f));
                TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_REJECTED,
                                      imuq_madgwick_get_flags_f32(&f));
            }
        }
    }
}

static void test_badInput_BadDt_RejectedWithRangeError(void)
{
    const float dts[4] = {0.0f, -0.01f, 0.6f, 1e30f};
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
    float before[7], after[7];
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), v3(1, 2, 9), 0.01f));
    state_copy(&f, before);
    for (i = 0; i < 4; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_f32(&f, v3(0.1, 0, 0), v3(1, 2, 9), dts[i]));
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_marg_f32(&f, v3(0.1, 0, 0), v3(1, 2, 9), v3(1, 0, 0), dts[i]));
    }
    state_copy(&f, after);
    TEST_ASSERT_EQUAL_MEMORY(before, after, sizeof before);
    TEST_ASSERT_EQUAL_UINT(8u, imuq_madgwick_get_rejected_f32(&f));
    /* the limit itself is accepted */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(0.1, 0, 0), v3(1, 2, 9), 0.5f));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_f32(&f));
}

static void test_badInput_HugeFiniteValues_RejectedWithRangeError(void)
{
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
    float before[7], after[7];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), v3(1, 2, 9), 0.01f));
    state_copy(&f, before);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_f32(&f, v3(1e30, 0, 0), v3(1, 2, 9), 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), v3(1e20, 2, 9), 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), v3(1, 2, 9), v3(0, 3e20, 0), 0.01f));
    /* a NaN elsewhere in the same sample takes precedence over RANGE */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_madgwick_update_imu_f32(&f, vf((float)NAN, 0.0f, 0.0f), v3(1e20, 2, 9), 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_madgwick_update_marg_f32(&f, vf(0.0f, (float)NAN, 0.0f), v3(1, 2, 9), v3(0, 3e20, 0), 0.01f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), v3(3e20, 2, 9), v3(1, 0, 0), (float)NAN));
    state_copy(&f, after);
    TEST_ASSERT_EQUAL_MEMORY(before, after, sizeof before);
}

static void test_badInput_ZeroAcceleration_IntegratesTheGyroOnly(void)
{
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_NWU);
    const imuq_vec3_f32_t w = {0.3f, -0.4f, 0.5f};
    imuq_quat_f32_t q0, expect, got;
    int i;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), v3(1, 2, 9), 0.01f));
    q0 = imuq_madgwick_get_quat_f32(&f);
    for (i = 0; i < 2; ++i) {
        const imuq_status_t st = (i == 0) ? imuq_madgwick_update_imu_f32(&f, w, v3(0, 0, 0), 0.01f)
                                          : imuq_madgwick_update_marg_f32(&f, w, v3(0, 0, 0), v3(20, 0, -40), 0.01f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, st);
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_f32(&f));
    }
    (void)imuq_quat_integrate_f32(q0, w, 0.02f, &expect);
    got = imuq_madgwick_get_quat_f32(&f);
    /* Euler integration vs the exact exponential: second order, (|w| dt)^2 / 8 ~ 6e-6 */
    TEST_ASSERT_QUAT_WITHIN(2e-5, expect, got);
    /* before start-up a zero acc leaves the filter waiting */
    f = make_filter(0.1f, IMUQ_EARTH_ENU);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, w, v3(0, 0, 0), 0.01f));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_f32(&f));
    /* a NaN magnetometer is still a bad sample when acc is zero */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_madgwick_update_marg_f32(&f, w, v3(0, 0, 0), vf((float)NAN, 0.0f, 0.0f), 0.01f));
}

static void test_badInput_ZeroOrVerticalMagnetometer_FallsBackToImu(void)
{
    int i;
    for (i = 0; i < 3; ++i) {
        imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
        imuq_madgwick_f32_t g = make_filter(0.1f, IMUQ_EARTH_ENU);
        const imuq_vec3_f32_t a = {1.0f, 2.0f, 9.0f};
        const imuq_vec3_f32_t w = {0.1f, 0.2f, -0.1f};
        imuq_vec3_f32_t m = {0.0f, 0.0f, 0.0f};
        if (i == 1) {
            m = imuq_vec3_scale_f32(a, -4.0f); /* parallel to gravity */
        } else if (i == 2) {
            m = imuq_vec3_scale_f32(a, 1e-20f); /* too small to normalise */
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&g, w, a, 0.01f));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, w, a, m, 0.01f));
        TEST_ASSERT_TRUE(imuq_madgwick_get_flags_f32(&f) & IMUQ_MADGWICK_FLAG_IMU_ONLY);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&g, w, v3(1.5, 2, 9), 0.01f));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, w, v3(1.5, 2, 9), m, 0.01f));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY, imuq_madgwick_get_flags_f32(&f));
        TEST_ASSERT_QUAT_WITHIN(1e-7, imuq_madgwick_get_quat_f32(&g), imuq_madgwick_get_quat_f32(&f));
    }
}

/* Any input sequence (random values, specials, extremes, bad dt) keeps q finite and unit. */
static void test_property_RandomInputSequences_NeverNaNAlwaysUnit(void)
{
    const float special[8] = {0.0f, -0.0f, (float)NAN, (float)INFINITY, 1e30f, -1e-30f, 3.4e38f, 1e-45f};
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    imuq_madgwick_f32_t f;
    int k, i;
    c.zeta = 0.05f;
    c.beta = 2.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    for (k = 0; k < IMUQ_TEST_ITERS(200000); ++k) {
        float in[10];
        imuq_quat_f32_t q;
        imuq_status_t st;
        for (i = 0; i < 10; ++i) {
            const double r = rnd();
            in[i] = (r > 0.9) ? special[(g_rng >> 5) & 7u] : (float)(r * ((i < 3) ? 20.0 : 50.0));
        }
        in[9] = (float)fabs((double)in[9]) * 0.01f;
        st = (k & 1) ? imuq_madgwick_update_marg_f32(&f, vf(in[0], in[1], in[2]), vf(in[3], in[4], in[5]),
                                                     vf(in[6], in[7], in[8]), in[9])
                     : imuq_madgwick_update_imu_f32(&f, vf(in[0], in[1], in[2]), vf(in[3], in[4], in[5]), in[9]);
        TEST_ASSERT_TRUE(st == IMUQ_OK || st == IMUQ_ERR_NOT_FINITE || st == IMUQ_ERR_RANGE);
        q = imuq_madgwick_get_quat_f32(&f);
        TEST_ASSERT_TRUE(imuq_quat_is_finite_f32(q));
        TEST_ASSERT_FLOAT_WITHIN(1e-5, 1.0, imuq_quat_norm_f32(q));
        TEST_ASSERT_TRUE(imuq_vec3_is_finite_f32(imuq_madgwick_get_bias_f32(&f)));
    }
}

/* ---- frames and outputs ------------------------------------------------------------------ */
static void test_frames_SameMotionInEveryFrame_GivesTheSameRotation(void)
{
    const imuq_earth_frame_t frames[3] = {IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU};
    imuq_madgwick_f32_t f[3];
    const double dt = 0.005, w[3] = {0.4, 0.1, -0.3};
    qd_t t = qd_axis_angle(1.0, 0.0, 1.0, 0.4);
    int k, i;
    for (i = 0; i < 3; ++i) {
        f[i] = make_filter(0.1f, frames[i]);
    }
    for (k = 0; k < 2000; ++k) {
        t = qd_integrate(t, w, dt);
        for (i = 0; i < 3; ++i) {
            imuq_vec3_f32_t a, m, noise = {0.05f * (float)rnd(), 0.05f * (float)rnd(), 0.05f * (float)rnd()};
            /* the same sensor readings for all three (the physical field is one) */
            sense(t, IMUQ_EARTH_ENU, &a, &m);
            a = imuq_vec3_add_f32(a, noise);
            (void)imuq_madgwick_update_marg_f32(&f[i], v3(w[0], w[1], w[2]), a, m, (float)dt);
        }
    }
    for (i = 1; i < 3; ++i) {
        imuq_quat_f32_t c, conv;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_earth_frame_f32(frames[i], IMUQ_EARTH_ENU, &c));
        conv = imuq_quat_mul_f32(c, imuq_madgwick_get_quat_f32(&f[i]));
        /* noise differs per filter (drawn separately), so compare loosely */
        TEST_ASSERT_QUAT_WITHIN(0.5 * DEG, imuq_madgwick_get_quat_f32(&f[0]), conv);
    }
    TEST_ASSERT_TRUE(err_rad(imuq_madgwick_get_quat_f32(&f[0]), t) < 0.5 * DEG);
}

static void test_outputs_GravityLinearAccelEulerAtTruth(void)
{
    const qd_t t = qd_axis_angle(0.2, 1.0, 0.3, 0.8);
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
    imuq_vec3_f32_t a, m, up, ls, le;
    imuq_euler_f32_t e, e2;
    sense(t, IMUQ_EARTH_ENU, &a, &m);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, qf(t)));
    up = imuq_madgwick_get_gravity_f32(&f);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)a.x / 9.81, up.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, (double)a.z / 9.81, up.z);
    /* at rest the linear acceleration is zero; an extra 1 m/s^2 along sensor x shows up */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, a, 9.81f, &ls, &le));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 0.0, imuq_vec3_norm_f32(ls));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 0.0, imuq_vec3_norm_f32(le));
    a.x += 1.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_f32(&f, a, 9.81f, &ls, NULL));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 1.0, ls.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_madgwick_get_linear_accel_f32(&f, vf((float)NAN, 0.0f, 0.0f), 9.81f, &ls, &le));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, ls.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_linear_accel_f32(NULL, a, 9.81f, &ls, &le));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_euler_f32(&f, &e));
    (void)imuq_quat_to_euler_f32(qf(t), &e2);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, e2.roll, e.roll);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, e2.pitch, e.pitch);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, e2.yaw, e.yaw);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_euler_f32(NULL, &e));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, e.yaw);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, imuq_vec3_norm_f32(imuq_madgwick_get_bias_f32(&f)));
}

static void test_setQuaternionAndReset_ValidateAndRestart(void)
{
    imuq_madgwick_f32_t f = make_filter(0.1f, IMUQ_EARTH_ENU);
    const imuq_quat_f32_t q = {0.5f, 0.5f, -0.5f, 0.5f}, zero = {0.0f, 0.0f, 0.0f, 0.0f};
    imuq_quat_f32_t nanq = q;
    nanq.y = (float)NAN;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, imuq_quat_scale_f32(q, 3.0f)));
    TEST_ASSERT_QUAT_WITHIN(1e-6, q, imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_madgwick_set_quat_f32(&f, nanq));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_madgwick_set_quat_f32(&f, zero));
    TEST_ASSERT_QUAT_WITHIN(1e-6, q, imuq_madgwick_get_quat_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), v3(0, 0, 1), 0.0f));
    TEST_ASSERT_EQUAL_UINT(1u, imuq_madgwick_get_rejected_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_reset_f32(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_f32(&f));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_f32(&f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_set_quat_f32(NULL, q));
}

/* Gyro bias drift compensation (zeta): a constant bias is learned while the MARG references
 * observe every axis. zeta 0.01 rad/s^2 at 100 Hz, slow rotation: within 120 s the estimate is
 * within 20% of the true bias, and the orientation error stays small; zeta 0 learns nothing. */
static void test_bias_ZetaLearnsAConstantGyroBias(void)
{
    const double dt = 0.01, w[3] = {0.05, -0.04, 0.03}, bias[3] = {0.02, -0.015, 0.01};
    imuq_madgwick_config_f32_t c = imuq_madgwick_default_config_f32;
    imuq_madgwick_f32_t f;
    imuq_vec3_f32_t b;
    qd_t t = qd_axis_angle(1.0, 1.0, 0.0, 0.3);
    double e;
    int k;
    c.zeta = 0.01f;
    c.beta = 0.05f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &c));
    for (k = 0; k < 12000; ++k) {
        imuq_vec3_f32_t a, m;
        t = qd_integrate(t, w, dt);
        sense(t, IMUQ_EARTH_ENU, &a, &m);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, v3(w[0] + bias[0], w[1] + bias[1], w[2] + bias[2]),
                                                                     a, m, (float)dt));
    }
    b = imuq_madgwick_get_bias_f32(&f);
    e = sqrt(((double)b.x - bias[0]) * ((double)b.x - bias[0]) + ((double)b.y - bias[1]) * ((double)b.y - bias[1]) +
             ((double)b.z - bias[2]) * ((double)b.z - bias[2]));
    imuq_test_printf("  bias error after 120 s: %.5f rad/s of %.5f\n", e, sqrt(bias[0] * bias[0] + bias[1] * bias[1] + bias[2] * bias[2]));
    TEST_ASSERT_TRUE(e < 0.2 * sqrt(bias[0] * bias[0] + bias[1] * bias[1] + bias[2] * bias[2]));
    TEST_ASSERT_TRUE(err_rad(imuq_madgwick_get_quat_f32(&f), t) < 1.0 * DEG);
}

int main(void)
{
    imuq_test_begin("test_madgwick_f32");
    RUN_TEST(test_init_DefaultConfig_IsValidAndUninitialised);
    RUN_TEST(test_init_InvalidEarthOrStart_ReturnsConfigErrorAndLeavesFilterUnusable);
    RUN_TEST(test_firstSample_Marg_SetsTheTrueOrientationInEveryFrame);
    RUN_TEST(test_firstSample_Imu_SetsTheTrueTilt);
    RUN_TEST(test_firstSample_Imu_EqualsQuatFromGravityIncludingDegenerateDirections);
    RUN_TEST(test_firstSample_Marg_AnyHeadingIncludingSouth_MapsFieldToNorth);
    RUN_TEST(test_update_MagnetometerScale_DoesNotChangeTheStep);
    RUN_TEST(test_init_StartMode_SetsTheStartupHookOnlyForFirstSample);
    RUN_TEST(test_startIdentity_StartsAtIdentityInitialised);
    RUN_TEST(test_convergence_From90DegreesError_Within20Seconds);
    RUN_TEST(test_steadyState_NoiseFreeConstantRotation_Below005Degrees);
    RUN_TEST(test_residual_AtTheTrueOrientation_IsZero_HalvedReferenceIsNot);
    RUN_TEST(test_update_EqualsMadgwicksEquationsWithTheCorrectedReference);
    RUN_TEST(test_badInput_NonFiniteAnyInput_RejectedStateUnchangedCounted);
    RUN_TEST(test_badInput_BadDt_RejectedWithRangeError);
    RUN_TEST(test_badInput_HugeFiniteValues_RejectedWithRangeError);
    RUN_TEST(test_badInput_ZeroAcceleration_IntegratesTheGyroOnly);
    RUN_TEST(test_badInput_ZeroOrVerticalMagnetometer_FallsBackToImu);
    RUN_TEST(test_property_RandomInputSequences_NeverNaNAlwaysUnit);
    RUN_TEST(test_frames_SameMotionInEveryFrame_GivesTheSameRotation);
    RUN_TEST(test_outputs_GravityLinearAccelEulerAtTruth);
    RUN_TEST(test_setQuaternionAndReset_ValidateAndRestart);
    RUN_TEST(test_bias_ZetaLearnsAConstantGyroBias);
    return imuq_test_end();
}
