/* Tests of the integer-only Madgwick filter (include/imuq/madgwick_q30.h): configuration,
 * start-up, agreement with the float32 filter on synthetic noisy motion, the bad-input
 * contract, raw-count inputs, a random-input property test and the outputs. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "imuq/fixed_conv.h"
#include "imuq/madgwick_f32.h"
#include "imuq/madgwick_q30.h"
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

static qd_t qd_norm(qd_t q)
{
    const double n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return qd(q.w / n, q.x / n, q.y / n, q.z / n);
}

static void qd_rot_inv(qd_t q, const double v[3], double out[3])
{
    const qd_t r = qd_mul(qd_mul(qd(q.w, -q.x, -q.y, -q.z), qd(0.0, v[0], v[1], v[2])), q);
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

static uint32_t g_rng = 7u;
static uint32_t rnd_u32(void)
{
    g_rng = g_rng * 1664525u + 1013904223u;
    return g_rng;
}

static double rnd(void) /* uniform [-1, 1) */
{
    return (double)(rnd_u32() >> 8) / 8388608.0 - 1.0;
}

static imuq_vec3_f32_t v3(double x, double y, double z)
{
    imuq_vec3_f32_t v;
    v.x = (float)x;
    v.y = (float)y;
    v.z = (float)z;
    return v;
}

static imuq_vec3_q16_t vq16(int32_t x, int32_t y, int32_t z)
{
    imuq_vec3_q16_t v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static double angle_q30_f32(imuq_quat_q30_t a, imuq_quat_f32_t b)
{
    const double x[4] = {(double)a.w, (double)a.x, (double)a.y, (double)a.z};
    const double y[4] = {(double)b.w, (double)b.x, (double)b.y, (double)b.z};
    return imuq_test_quat_angle(x, y);
}

/* ENU readings at truth q: acc 9.81 up, field 20 uT north and 40 uT down */
static void sense(qd_t q, double a[3], double m[3])
{
    const double up[3] = {0.0, 0.0, 9.81}, field[3] = {0.0, 20.0, -40.0};
    qd_rot_inv(q, up, a);
    qd_rot_inv(q, field, m);
}

static imuq_madgwick_q30_t make_q30(float beta)
{
    imuq_madgwick_q30_t f;
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    c.beta_rad_s_q25 = imuq_rate_q25_from_f32(beta);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&f, &c));
    return f;
}

static void test_init_DefaultConfig_MatchesTheFloatDefaults(void)
{
    imuq_madgwick_q30_t f;
    const imuq_quat_q30_t id = {IMUQ_Q30_ONE, 0, 0, 0};
    imuq_quat_q30_t q;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&f, &imuq_madgwick_default_config_q30));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, imuq_madgwick_default_config_f32.beta, imuq_rate_q25_to_f32(imuq_madgwick_default_config_q30.beta_rad_s_q25));
    TEST_ASSERT_FLOAT_WITHIN(1e-9, imuq_madgwick_default_config_f32.dt_max_s, imuq_dt_q32_to_f32(imuq_madgwick_default_config_q30.dt_max_s_uq32));
    TEST_ASSERT_EQUAL_INT(imuq_madgwick_default_config_f32.earth, imuq_madgwick_default_config_q30.earth);
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_q30(&f));
    q = imuq_madgwick_get_quat_q30(&f);
    TEST_ASSERT_TRUE(imuq_test_quat_angle((const double[4]){(double)id.w, 0.0, 0.0, 0.0},
                                          (const double[4]){(double)q.w, (double)q.x, (double)q.y, (double)q.z}) < 1e-8);
    TEST_ASSERT_TRUE(sizeof(imuq_madgwick_q30_t) <= 64u);
}

static void test_init_InvalidConfig_ReturnsConfigError(void)
{
    imuq_madgwick_config_q30_t c;
    imuq_madgwick_q30_t f;
    int i;
    for (i = 0; i < 8; ++i) {
        c = imuq_madgwick_default_config_q30;
        switch (i) {
        case 0: c.beta_rad_s_q25 = -1; break;
        case 1: c.beta_rad_s_q25 = 17 * IMUQ_RATE_Q25_ONE; break;
        case 2: c.zeta_rad_s2_q25 = -1; break;
        case 3: c.dt_max_s_uq32 = 0u; break;
        case 4: c.gyro_lsb_q37 = 0; break;
        case 5: c.earth = (imuq_earth_frame_t)9; break;
        case 6: c.start = (imuq_madgwick_start_t)9; break;
        default: c.zeta_rad_s2_q25 = 17 * IMUQ_RATE_Q25_ONE; break;
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_madgwick_init_q30(&f, &c));
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_update_imu_q30(&f, (imuq_vec3_q25_t){0, 0, 0}, vq16(0, 0, 65536), 1000u));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_init_q30(NULL, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_init_q30(&f, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_marg_q30(NULL, (imuq_vec3_q25_t){0, 0, 0}, vq16(0, 0, 1), vq16(1, 0, 0), 1000u));
}

/* The fixed and float filters on the same synthetic noisy motion: 60 s at 286 Hz of a varying
 * rotation with accelerometer, gyro and magnetometer noise. The angle between their outputs
 * after the first 2 s stays <= 0.1 deg (the BROAD figure of `make accuracy`), MARG and IMU. */
static void agreement(int use_mag, double *worst_out)
{
    const double dt = 0.0035;
    qd_t t = qd_axis_angle(0.4, -1.0, 0.2, 0.9);
    imuq_madgwick_config_f32_t cf = imuq_madgwick_default_config_f32;
    imuq_madgwick_f32_t f;
    imuq_madgwick_q30_t x = make_q30(0.12f);
    double worst = 0.0;
    int k;
    cf.beta = 0.12f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &cf));
    for (k = 0; k < 17143; ++k) {
        const double tt = (double)k * dt;
        const double w[3] = {1.5 * sin(0.9 * tt), 1.0 * cos(0.5 * tt + 0.3), 0.8 * sin(0.35 * tt + 1.0)};
        const double n = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        double a[3], m[3];
        imuq_vec3_f32_t g, af, mf;
        t = qd_norm(qd_mul(t, qd_axis_angle(w[0], w[1], w[2] + 1e-12, n * dt)));
        sense(t, a, m);
        g = v3(w[0] + 0.005 * rnd(), w[1] + 0.005 * rnd(), w[2] + 0.005 * rnd());
        af = v3(a[0] + 0.2 * rnd(), a[1] + 0.2 * rnd(), a[2] + 0.2 * rnd());
        mf = v3(m[0] + 0.5 * rnd(), m[1] + 0.5 * rnd(), m[2] + 0.5 * rnd());
        if (use_mag) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_f32(&f, g, af, mf, (float)dt));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, imuq_vec3_q25_from_f32(g), imuq_vec3_q16_from_f32(af),
                                                                         imuq_vec3_q16_from_f32(mf), imuq_dt_q32_from_f32((float)dt)));
        } else {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_f32(&f, g, af, (float)dt));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, imuq_vec3_q25_from_f32(g), imuq_vec3_q16_from_f32(af),
                                                                        imuq_dt_q32_from_f32((float)dt)));
        }
        if (tt > 2.0) {
            const double e = angle_q30_f32(imuq_madgwick_get_quat_q30(&x), imuq_madgwick_get_quat_f32(&f));
            worst = (e > worst) ? e : worst;
        }
    }
    *worst_out = worst;
}

static void test_agreement_Marg_FixedWithinTenthDegreeOfFloat(void)
{
    double worst;
    agreement(1, &worst);
    imuq_test_printf("  fixed vs float, MARG: max %.4f deg\n", worst / DEG);
    TEST_ASSERT_TRUE(worst <= 0.1 * DEG);
}

static void test_agreement_Imu_FixedWithinTenthDegreeOfFloat(void)
{
    double worst;
    agreement(0, &worst);
    imuq_test_printf("  fixed vs float, IMU: max %.4f deg\n", worst / DEG);
    TEST_ASSERT_TRUE(worst <= 0.1 * DEG);
}

static void test_firstSample_MatchesTheFloatFilter(void)
{
    int k;
    for (k = 0; k < 50; ++k) {
        const qd_t t = qd_norm(qd(rnd(), rnd(), rnd(), rnd()));
        imuq_madgwick_f32_t f;
        imuq_madgwick_q30_t x = make_q30(0.1f);
        double a[3], m[3];
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &imuq_madgwick_default_config_f32));
        sense(t, a, m);
        (void)imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), v3(a[0], a[1], a[2]), v3(m[0], m[1], m[2]), 0.01f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, (imuq_vec3_q25_t){0, 0, 0},
                                                                     imuq_vec3_q16_from_f32(v3(a[0], a[1], a[2])),
                                                                     imuq_vec3_q16_from_f32(v3(m[0], m[1], m[2])), 42950000u));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED, imuq_madgwick_get_flags_q30(&x));
        TEST_ASSERT_TRUE(angle_q30_f32(imuq_madgwick_get_quat_q30(&x), imuq_madgwick_get_quat_f32(&f)) < 2e-4);
    }
}

/* The integer start-up in the directions where a half-angle formula degenerates (upside down,
 * acc along +-x and +-y, the field's horizontal part due south) and a field along acc (IMU
 * start, IMU_ONLY): the float filter's orientation and flags, MARG and IMU. */
static void test_firstSample_DegenerateDirections_MatchTheFloatFilter(void)
{
    static const double dirs[][3] = {{0, 0, 9.8}, {0, 0, -9.8}, {9.8, 0, 0}, {-9.8, 0, 0}, {0, 9.8, 0},
                                     {0, -9.8, 0}, {0, 1e-4, -9.8}, {0.3, -0.4, -9.7}};
    static const double fields[][3] = {{20, 0, -40}, {-20, 0, -40}, {0, 30, 10}, {5, -30, 2}};
    int i, j, mode;
    for (mode = 0; mode < 2; ++mode) {
        for (i = 0; i < (int)(sizeof dirs / sizeof dirs[0]); ++i) {
            for (j = 0; j < 5; ++j) {
                /* j == 4: the field along acc */
                const double *m = (j < 4) ? fields[j] : dirs[i];
                imuq_madgwick_f32_t f;
                imuq_madgwick_q30_t x = make_q30(0.1f);
                const imuq_vec3_f32_t af = v3(dirs[i][0], dirs[i][1], dirs[i][2]);
                const imuq_vec3_f32_t mf = v3(m[0], m[1], m[2]);
                double e;
                TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &imuq_madgwick_default_config_f32));
                if (mode == 0) {
                    (void)imuq_madgwick_update_marg_f32(&f, v3(0, 0, 0), af, mf, 0.01f);
                    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, (imuq_vec3_q25_t){0, 0, 0},
                                                                                 imuq_vec3_q16_from_f32(af),
                                                                                 imuq_vec3_q16_from_f32(mf), 42950000u));
                } else {
                    (void)imuq_madgwick_update_imu_f32(&f, v3(0, 0, 0), af, 0.01f);
                    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, (imuq_vec3_q25_t){0, 0, 0},
                                                                                imuq_vec3_q16_from_f32(af), 42950000u));
                }
                TEST_ASSERT_EQUAL_HEX(imuq_madgwick_get_flags_f32(&f), imuq_madgwick_get_flags_q30(&x));
                e = angle_q30_f32(imuq_madgwick_get_quat_q30(&x), imuq_madgwick_get_quat_f32(&f));
                TEST_ASSERT_TRUE(e < 2e-4);
                if (mode == 1) {
                    break; /* no field in IMU mode */
                }
            }
        }
    }
}

/* nearest integer (the target libc has no lrint) */
static int32_t round_i32(double v)
{
    return (int32_t)(v >= 0.0 ? v + 0.5 : v - 0.5);
}

/* A large gyro-only step (|w| dt / 2 up to 0.35 rad: |n|^2 - 1 beyond the series' 2^-7, so
 * the 1/|n| prescale runs before the series) lands where the double-precision first-order step
 * n = q + q (x) (0, w dt / 2), q' = n / |n| does: direction within 1e-7 rad, |q'| = 1. */
static void test_integrate_LargeStep_PrescaleKeepsTheDirection(void)
{
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    imuq_madgwick_q30_t x;
    double worst = 0.0;
    int far = 0;
    int k;
    c.earth = IMUQ_EARTH_NWU;
    c.start = IMUQ_MADGWICK_START_IDENTITY;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&x, &c));
    for (k = 0; k < 500; ++k) {
        const qd_t t = qd_norm(qd(rnd(), rnd(), rnd(), rnd()));
        const imuq_quat_q30_t q0 = {round_i32(t.w * 1073741824.0), round_i32(t.x * 1073741824.0),
                                    round_i32(t.y * 1073741824.0), round_i32(t.z * 1073741824.0)};
        const imuq_vec3_q25_t w = {round_i32(20.0 * rnd() * 33554432.0), round_i32(20.0 * rnd() * 33554432.0),
                                   round_i32(20.0 * rnd() * 33554432.0)};
        const uint32_t dt = 85899346u; /* 0.02 s */
        const double h = (double)dt / 4294967296.0 / 2.0 / 33554432.0;
        qd_t s, n;
        imuq_quat_q30_t q;
        double e2;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&x, q0));
        q = imuq_madgwick_get_quat_q30(&x);
        s = qd((double)q.w, (double)q.x, (double)q.y, (double)q.z);
        n = qd_mul(s, qd(0.0, (double)w.x * h, (double)w.y * h, (double)w.z * h));
        n = qd(s.w + n.w, s.x + n.x, s.y + n.y, s.z + n.z);
        e2 = (n.w * n.w + n.x * n.x + n.y * n.y + n.z * n.z) / (1073741824.0 * 1073741824.0) - 1.0;
        far += (fabs(e2) > 1.0 / 128.0) ? 1 : 0;
        n = qd_norm(n);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, w, vq16(0, 0, 0), dt));
        TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_q30(&x));
        q = imuq_madgwick_get_quat_q30(&x);
        {
            const double a[4] = {(double)q.w, (double)q.x, (double)q.y, (double)q.z};
            const double b[4] = {n.w, n.x, n.y, n.z};
            const double e = imuq_test_quat_angle(a, b);
            const double len = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]);
            worst = (e > worst) ? e : worst;
            TEST_ASSERT_TRUE(e < 1e-7);
            TEST_ASSERT_FLOAT_WITHIN(4.0, 1073741824.0, len);
        }
    }
    imuq_test_printf("  large steps: %d of 500 beyond the series, max %.2e rad\n", far, worst);
    TEST_ASSERT_TRUE(far > 400);
}

/* ---- bad input ----------------------------------------------------------------------------- */
static imuq_madgwick_q30_t started_q30(void)
{
    imuq_madgwick_q30_t x = make_q30(0.1f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, (imuq_vec3_q25_t){0, 0, 0}, vq16(65536, 131072, 589824),
                                                                 vq16(1310720, 196608, -2621440), 42950000u));
    return x;
}

static void test_badInput_BadDtOrOutOfRangeComponent_RejectedStateUnchanged(void)
{
    imuq_madgwick_q30_t x = started_q30();
    const imuq_vec3_q25_t g = {IMUQ_RATE_Q25_ONE, 0, 0};
    int32_t before[7], after[7];
    memcpy(before, x.q, sizeof x.q);
    memcpy(before + 4, x.bias, sizeof x.bias);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_q30(&x, g, vq16(0, 0, 65536), 0u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_q30(&x, g, vq16(0, 0, 65536), imuq_madgwick_default_config_q30.dt_max_s_uq32 + 1u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_q30(&x, g, vq16(0, 0, 0x40000001), 42950000u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_q30(&x, g, vq16(INT32_MIN, 0, 0), 42950000u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_marg_q30(&x, g, vq16(0, 0, 65536), vq16(0, INT32_MAX, 0), 42950000u));
    memcpy(after, x.q, sizeof x.q);
    memcpy(after + 4, x.bias, sizeof x.bias);
    TEST_ASSERT_EQUAL_MEMORY(before, after, sizeof before);
    TEST_ASSERT_EQUAL_UINT(5u, imuq_madgwick_get_rejected_q30(&x));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_REJECTED, imuq_madgwick_get_flags_q30(&x));
    /* the limits themselves are accepted */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, g, vq16(0, 0, 0x40000000), imuq_madgwick_default_config_q30.dt_max_s_uq32));
}

static void test_badInput_ZeroAcceleration_GyroOnlyAndZeroMag_ImuOnly(void)
{
    imuq_madgwick_q30_t x = started_q30(), y = started_q30();
    const imuq_vec3_q25_t g = {IMUQ_RATE_Q25_ONE / 2, IMUQ_RATE_Q25_ONE / 4, 0};
    const imuq_vec3_q16_t acc = {65536, 131072, 589824};
    imuq_quat_q30_t qx, qy;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, g, vq16(0, 0, 0), 42950000u));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_q30(&x));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, g, vq16(0, 0, 0), vq16(5, 5, 5), 42950000u));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_q30(&x));
    /* zero mag and mag parallel to acc: IMU update, identical to update_imu */
    x = started_q30();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, g, acc, vq16(0, 0, 0), 42950000u));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY, imuq_madgwick_get_flags_q30(&x));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, g, acc, vq16(-2 * 65536, -4 * 65536, -18 * 65536), 42950000u));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_INITIALISED | IMUQ_MADGWICK_FLAG_IMU_ONLY, imuq_madgwick_get_flags_q30(&x));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&y, g, acc, 42950000u));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&y, g, acc, 42950000u));
    qx = imuq_madgwick_get_quat_q30(&x);
    qy = imuq_madgwick_get_quat_q30(&y);
    TEST_ASSERT_EQUAL_MEMORY(&qy, &qx, sizeof qx);
    /* before start-up a zero acc leaves the filter waiting */
    x = make_q30(0.1f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, g, vq16(0, 0, 0), 42950000u));
    TEST_ASSERT_EQUAL_HEX(IMUQ_MADGWICK_FLAG_GYRO_ONLY, imuq_madgwick_get_flags_q30(&x));
}

/* Random int32 inputs, extremes included, any dt: |q| stays within 8 LSB of 1 (issue 8). */
static void test_property_RandomIntegerInputs_KeepTheQuaternionUnit(void)
{
    const int32_t special[6] = {0, INT32_MIN, INT32_MAX, 0x40000000, -0x40000000, 1};
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    imuq_madgwick_q30_t x;
    double worst = 0.0;
    int k, i;
    c.zeta_rad_s2_q25 = IMUQ_RATE_Q25_ONE / 10;
    c.beta_rad_s_q25 = 4 * IMUQ_RATE_Q25_ONE;
    c.dt_max_s_uq32 = 0xFFFFFFFFu;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&x, &c));
    for (k = 0; k < IMUQ_TEST_ITERS(200000); ++k) {
        int32_t in[9];
        imuq_quat_q30_t q;
        double n2;
        uint32_t dt = rnd_u32();
        imuq_status_t st;
        for (i = 0; i < 9; ++i) {
            const uint32_t r = rnd_u32();
            in[i] = ((r & 15u) == 0u) ? special[(r >> 4) % 6u] : (int32_t)(r >> ((r >> 27) & 31u)) - (int32_t)(r >> 29);
        }
        if ((k & 3) == 0) {
            dt >>= 12; /* realistic steps too */
        }
        st = (k & 1) ? imuq_madgwick_update_marg_q30(&x, (imuq_vec3_q25_t){in[0], in[1], in[2]}, vq16(in[3], in[4], in[5]),
                                                     vq16(in[6], in[7], in[8]), dt)
                     : imuq_madgwick_update_imu_q30(&x, (imuq_vec3_q25_t){in[0], in[1], in[2]}, vq16(in[3], in[4], in[5]), dt);
        TEST_ASSERT_TRUE(st == IMUQ_OK || st == IMUQ_ERR_RANGE);
        q = imuq_madgwick_get_quat_q30(&x);
        n2 = sqrt((double)q.w * q.w + (double)q.x * q.x + (double)q.y * q.y + (double)q.z * q.z);
        worst = (fabs(n2 - 1073741824.0) > worst) ? fabs(n2 - 1073741824.0) : worst;
        TEST_ASSERT_FLOAT_WITHIN(8.0, 1073741824.0, n2);
    }
    imuq_test_printf("  max | |q| - 1 |: %.2f LSB\n", worst);
}

/* ---- raw counts ---------------------------------------------------------------------------- */
static void test_raw_CountsAndMicroseconds_EqualThePhysicalUnitPath(void)
{
    imuq_madgwick_q30_t x = started_q30(), y = started_q30();
    const int16_t graw[3] = {100, -250, 32767}, araw[3] = {300, -200, 16000}, mraw[3] = {-400, 900, -1200};
    imuq_vec3_q25_t g;
    imuq_quat_q30_t qx, qy;
    /* counts * lsb, lsb = gyro_lsb_q37 / 2^37 rad/s: Q25 = counts * lsb_q37 / 2^12 */
    g.x = (int32_t)(((int64_t)graw[0] * x.gyro_lsb_q37 + 2048) / 4096);
    g.y = (int32_t)(-(((int64_t)-graw[1] * x.gyro_lsb_q37 + 2047) / 4096));
    g.z = (int32_t)(((int64_t)graw[2] * x.gyro_lsb_q37 + 2048) / 4096);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_raw_q30(&x, graw, araw, mraw, 3500u));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&y, g, vq16(araw[0], araw[1], araw[2]), vq16(mraw[0], mraw[1], mraw[2]),
                                                                 imuq_dt_from_us_q32(3500u)));
    qx = imuq_madgwick_get_quat_q30(&x);
    qy = imuq_madgwick_get_quat_q30(&y);
    TEST_ASSERT_EQUAL_MEMORY(&qy, &qx, sizeof qx);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_raw_q30(&x, graw, araw, 3500u));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&y, g, vq16(araw[0], araw[1], araw[2]), imuq_dt_from_us_q32(3500u)));
    qx = imuq_madgwick_get_quat_q30(&x);
    qy = imuq_madgwick_get_quat_q30(&y);
    TEST_ASSERT_EQUAL_MEMORY(&qy, &qx, sizeof qx);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_imu_raw_q30(&x, NULL, araw, 3500u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_update_marg_raw_q30(&x, graw, araw, NULL, 3500u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_madgwick_update_imu_raw_q30(&x, graw, araw, 0u));
}

/* The residual of the fixed filter: 0 at the true orientation of noise-free data, equal to
 * the float filter's at the same (rotated) estimate, and the documented errors. */
static void test_residual_MatchesFloatAndIsZeroAtTruth(void)
{
    const qd_t t = qd_axis_angle(0.2, 1.0, 0.3, 0.8);
    const qd_t off = qd_axis_angle(1.0, -0.5, 0.2, 0.9);
    imuq_madgwick_config_f32_t cf = imuq_madgwick_default_config_f32;
    imuq_madgwick_q30_t x = make_q30(0.1f);
    imuq_madgwick_f32_t f;
    imuq_quat_q30_t q;
    imuq_vec3_q16_t acc, mag;
    imuq_q16_t r = 77;
    float rf = 0.0f;
    double a[3], m[3];
    sense(t, a, m);
    acc = imuq_vec3_q16_from_f32(v3(a[0], a[1], a[2]));
    mag = imuq_vec3_q16_from_f32(v3(m[0], m[1], m[2]));
    q.w = (int32_t)lround(t.w * 1073741824.0);
    q.x = (int32_t)lround(t.x * 1073741824.0);
    q.y = (int32_t)lround(t.y * 1073741824.0);
    q.z = (int32_t)lround(t.z * 1073741824.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_madgwick_get_residual_q30(&(imuq_madgwick_q30_t){0}, acc, mag, &r));
    TEST_ASSERT_EQUAL_INT(0, r);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&x, q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_q30(&x, acc, mag, &r));
    TEST_ASSERT_TRUE(r >= 0 && r < 8); /* Q15.16: below 1.2e-4 (input rounding) */
    /* another estimate: the same residual as the float filter's (Q15.16 and rotations) */
    q.w = (int32_t)lround(off.w * 1073741824.0);
    q.x = (int32_t)lround(off.x * 1073741824.0);
    q.y = (int32_t)lround(off.y * 1073741824.0);
    q.z = (int32_t)lround(off.z * 1073741824.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&x, q));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &cf));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_f32(&f, imuq_quat_q30_to_f32(q)));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_f32(&f, v3(a[0], a[1], a[2]), v3(m[0], m[1], m[2]), &rf));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_residual_q30(&x, acc, mag, &r));
    TEST_ASSERT_TRUE(rf > 0.1f);
    TEST_ASSERT_FLOAT_WITHIN(1e-4, (double)rf, (double)r / 65536.0);
    /* errors */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_madgwick_get_residual_q30(&x, vq16(0, 0, 0), mag, &r));
    TEST_ASSERT_EQUAL_INT(0, r);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_madgwick_get_residual_q30(&x, acc, vq16(0, 0, 0), &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_residual_q30(NULL, acc, mag, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_residual_q30(&x, acc, mag, NULL));
}

/* ---- outputs ----------------------------------------------------------------------------- */
static void test_outputs_FramesGravityLinearAccelEulerReset(void)
{
    const qd_t t = qd_axis_angle(0.2, 1.0, 0.3, 0.8);
    imuq_madgwick_config_q30_t c = imuq_madgwick_default_config_q30;
    imuq_madgwick_q30_t x, n;
    imuq_quat_q30_t q, qn, conv;
    imuq_quat_f32_t cf;
    imuq_vec3_q30_t up;
    imuq_vec3_q16_t ls, le, acc;
    imuq_euler_q29_t e;
    double a[3], m[3];
    sense(t, a, m);
    acc = imuq_vec3_q16_from_f32(v3(a[0], a[1], a[2]));
    x = make_q30(0.1f);
    q.w = (int32_t)lround(t.w * 1073741824.0);
    q.x = (int32_t)lround(t.x * 1073741824.0);
    q.y = (int32_t)lround(t.y * 1073741824.0);
    q.z = (int32_t)lround(t.z * 1073741824.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&x, q));
    TEST_ASSERT_TRUE(angle_q30_f32(imuq_madgwick_get_quat_q30(&x), imuq_quat_q30_to_f32(q)) < 1e-7);
    up = imuq_madgwick_get_gravity_q30(&x);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, a[2] / 9.81, imuq_q30_to_f32(up.z));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_linear_accel_q30(&x, acc, imuq_q16_from_f32(9.81f), &ls, &le));
    TEST_ASSERT_TRUE(abs(ls.x) < 8 && abs(ls.y) < 8 && abs(ls.z) < 8);
    TEST_ASSERT_TRUE(abs(le.x) < 8 && abs(le.y) < 8 && abs(le.z) < 8);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_linear_accel_q30(NULL, acc, 0, &ls, &le));
    TEST_ASSERT_EQUAL_INT(0, ls.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_get_euler_q30(&x, &e));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_get_euler_q30(NULL, &e));
    /* the same physical orientation given in NED: both filters hold the same internal state */
    c.earth = IMUQ_EARTH_NED;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&n, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_quat_earth_frame_f32(IMUQ_EARTH_ENU, IMUQ_EARTH_NED, &cf));
    conv = imuq_quat_mul_q30(imuq_quat_q30_from_f32(cf), q);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_set_quat_q30(&n, conv));
    qn = imuq_madgwick_get_quat_q30(&n);
    TEST_ASSERT_TRUE(angle_q30_f32(qn, imuq_quat_q30_to_f32(conv)) < 1e-6);
    {
        /* through the public API: the same sensor samples move both estimates alike, so the
         * NED one stays the ENU one re-expressed */
        imuq_vec3_q25_t g;
        int k;
        g.x = IMUQ_RATE_Q25_ONE / 10;
        g.y = -IMUQ_RATE_Q25_ONE / 20;
        g.z = IMUQ_RATE_Q25_ONE / 5;
        for (k = 0; k < 50; ++k) {
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&x, g, acc, imuq_dt_from_us_q32(3500u)));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_imu_q30(&n, g, acc, imuq_dt_from_us_q32(3500u)));
        }
        conv = imuq_quat_mul_q30(imuq_quat_q30_from_f32(cf), imuq_madgwick_get_quat_q30(&x));
        TEST_ASSERT_TRUE(angle_q30_f32(imuq_madgwick_get_quat_q30(&n), imuq_quat_q30_to_f32(conv)) < 1e-6);
        TEST_ASSERT_TRUE(angle_q30_f32(imuq_madgwick_get_quat_q30(&x), imuq_quat_q30_to_f32(q)) > 1e-3);
    }
    TEST_ASSERT_EQUAL_INT(0, imuq_madgwick_get_bias_q30(&x).x);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_madgwick_set_quat_q30(&x, (imuq_quat_q30_t){0, 0, 0, 0}));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_reset_q30(&x));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_flags_q30(&x));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_madgwick_reset_q30(NULL));
    TEST_ASSERT_EQUAL_UINT(0u, imuq_madgwick_get_rejected_q30(NULL));
}

/* Bias compensation in fixed point follows the float filter's. */
static void test_bias_FollowsTheFloatFilter(void)
{
    imuq_madgwick_config_f32_t cf = imuq_madgwick_default_config_f32;
    imuq_madgwick_config_q30_t cx = imuq_madgwick_default_config_q30;
    imuq_madgwick_f32_t f;
    imuq_madgwick_q30_t x;
    const double dt = 0.01, w[3] = {0.05, -0.04, 0.03}, bias[3] = {0.02, -0.015, 0.01};
    qd_t t = qd_axis_angle(1.0, 1.0, 0.0, 0.3);
    imuq_vec3_f32_t bf;
    imuq_vec3_q25_t bx;
    int k;
    cf.zeta = 0.01f;
    cf.beta = 0.05f;
    cx.zeta_rad_s2_q25 = imuq_rate_q25_from_f32(0.01f);
    cx.beta_rad_s_q25 = imuq_rate_q25_from_f32(0.05f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_f32(&f, &cf));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_init_q30(&x, &cx));
    for (k = 0; k < 12000; ++k) {
        double a[3], m[3];
        const imuq_vec3_f32_t g = v3(w[0] + bias[0], w[1] + bias[1], w[2] + bias[2]);
        t = qd_norm(qd_mul(t, qd_axis_angle(w[0], w[1], w[2], sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * dt)));
        sense(t, a, m);
        (void)imuq_madgwick_update_marg_f32(&f, g, v3(a[0], a[1], a[2]), v3(m[0], m[1], m[2]), (float)dt);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_madgwick_update_marg_q30(&x, imuq_vec3_q25_from_f32(g), imuq_vec3_q16_from_f32(v3(a[0], a[1], a[2])),
                                                                     imuq_vec3_q16_from_f32(v3(m[0], m[1], m[2])), imuq_dt_q32_from_f32((float)dt)));
    }
    bf = imuq_madgwick_get_bias_f32(&f);
    bx = imuq_madgwick_get_bias_q30(&x);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, bf.x, imuq_rate_q25_to_f32(bx.x));
    TEST_ASSERT_FLOAT_WITHIN(1e-3, bf.y, imuq_rate_q25_to_f32(bx.y));
    TEST_ASSERT_FLOAT_WITHIN(1e-3, bf.z, imuq_rate_q25_to_f32(bx.z));
    TEST_ASSERT_FLOAT_WITHIN(4e-3, bias[0], imuq_rate_q25_to_f32(bx.x));
}

int main(void)
{
    imuq_test_begin("test_madgwick_q30");
    RUN_TEST(test_init_DefaultConfig_MatchesTheFloatDefaults);
    RUN_TEST(test_init_InvalidConfig_ReturnsConfigError);
    RUN_TEST(test_agreement_Marg_FixedWithinTenthDegreeOfFloat);
    RUN_TEST(test_agreement_Imu_FixedWithinTenthDegreeOfFloat);
    RUN_TEST(test_firstSample_MatchesTheFloatFilter);
    RUN_TEST(test_firstSample_DegenerateDirections_MatchTheFloatFilter);
    RUN_TEST(test_integrate_LargeStep_PrescaleKeepsTheDirection);
    RUN_TEST(test_badInput_BadDtOrOutOfRangeComponent_RejectedStateUnchanged);
    RUN_TEST(test_badInput_ZeroAcceleration_GyroOnlyAndZeroMag_ImuOnly);
    RUN_TEST(test_property_RandomIntegerInputs_KeepTheQuaternionUnit);
    RUN_TEST(test_raw_CountsAndMicroseconds_EqualThePhysicalUnitPath);
    RUN_TEST(test_outputs_FramesGravityLinearAccelEulerReset);
    RUN_TEST(test_residual_MatchesFloatAndIsZeroAtTruth);
    RUN_TEST(test_bias_FollowsTheFloatFilter);
    return imuq_test_end();
}
