/* Sensor models (calib.h): counts to units in float and fixed point with saturation flags,
 * the magnetometer model, the accelerometer six-position / multi-position fit and the gyro
 * offset. */
#include <math.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/sensor_synth.h"

void setUp(void) {}
void tearDown(void) {}

/* a gyro: 2000 dps full scale on 16 bits, offsets and scales off, a small cross-axis term */
static imuq_calib_f32_t gyro_model(void)
{
    imuq_calib_f32_t m;
    const float s = 2000.0f / 32768.0f * 0.017453292f; /* rad/s per count */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_init_f32(&m, s, 32767));
    m.offset_counts.x = 12.5f;
    m.offset_counts.y = -7.25f;
    m.offset_counts.z = 3.0f;
    m.scale.x = s * 1.01f;
    m.scale.z = s * 0.98f;
    m.misalign[1] = 0.01f;
    m.misalign[5] = -0.02f;
    return m;
}

static void test_calib_ApplyF32_IsMDiagSTimesUMinusB(void)
{
    imuq_calib_f32_t m = gyro_model();
    imuq_vec3_i32_t u = { 1000, -2000, 500 };
    imuq_vec3_f32_t v;
    uint8_t sat = 0xFFu;
    double d0 = (1000.0 - 12.5) * (double)m.scale.x;
    double d1 = (-2000.0 + 7.25) * (double)m.scale.y;
    double d2 = (500.0 - 3.0) * (double)m.scale.z;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_f32(&m, u, &v, &sat));
    TEST_ASSERT_EQUAL_UINT(0u, sat);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, d0 + 0.01 * d1, v.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, d1 - 0.02 * d2, v.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-6, d2, v.z);
}

static void test_calib_FullScaleCounts_FlaggedPerAxisAfterAlignment(void)
{
    imuq_calib_f32_t m = gyro_model();
    imuq_vec3_i16_t raw = { INT16_MIN, 100, INT16_MAX };
    imuq_vec3_i32_t u = imuq_align_vec3_i16(IMUQ_ALIGN_NX_NY_PZ, raw); /* -(-32768) = 32768 */
    imuq_vec3_f32_t v;
    uint8_t sat = 0u;
    TEST_ASSERT_EQUAL_INT(32768, u.x);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_calib_apply_f32(&m, u, &v, &sat));
    TEST_ASSERT_EQUAL_UINT(IMUQ_CALIB_SAT_X | IMUQ_CALIB_SAT_Z, sat);
    TEST_ASSERT_TRUE(v.x > 30.0f); /* still computed */
    u.x = 32766;
    u.z = -32766;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_f32(&m, u, &v, &sat));
    TEST_ASSERT_EQUAL_UINT(0u, sat);
    u.y = -32767;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_calib_apply_f32(&m, u, &v, NULL));
    m.sat_counts = 0; /* disabled */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_f32(&m, u, &v, &sat));
    TEST_ASSERT_EQUAL_UINT(0u, sat);
}

/* fixed point straight into the filters' formats, against the float model */
static void test_calib_Fixed_MatchesFloatInFilterFormats(void)
{
    imuq_calib_f32_t g = gyro_model();
    imuq_calib_f32_t a;
    imuq_calib_q30_t gq;
    imuq_calib_q30_t aq;
    syn_rng_t r = { 3u };
    unsigned n;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_init_f32(&a, 16.0f * 9.80665f / 32768.0f, 32767));
    a.offset_counts.y = -40.0f;
    a.misalign[3] = 0.005f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_to_q30(&g, &gq));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_to_q30(&a, &aq));
    for (n = 0u; n < 5000u; n++) {
        imuq_vec3_i32_t u = { (int32_t)(32767.0 * syn_u(&r)), (int32_t)(32767.0 * syn_u(&r)),
                              (int32_t)(32767.0 * syn_u(&r)) };
        imuq_vec3_f32_t gf;
        imuq_vec3_f32_t af;
        imuq_vec3_q25_t g25;
        imuq_vec3_q16_t a16;
        (void)imuq_calib_apply_f32(&g, u, &gf, NULL);
        (void)imuq_calib_apply_f32(&a, u, &af, NULL);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_q25(&gq, u, &g25, NULL));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_apply_q16(&aq, u, &a16, NULL));
        /* float rounding of the reference (~1e-7 relative of 35 rad/s) plus 1 LSB */
        TEST_ASSERT_FLOAT_WITHIN(2e-6 * 36.0 * 33554432.0 + 1.0, (double)gf.x * 33554432.0, g25.x);
        TEST_ASSERT_FLOAT_WITHIN(2e-6 * 36.0 * 33554432.0 + 1.0, (double)gf.y * 33554432.0, g25.y);
        TEST_ASSERT_FLOAT_WITHIN(2e-6 * 36.0 * 33554432.0 + 1.0, (double)gf.z * 33554432.0, g25.z);
        TEST_ASSERT_FLOAT_WITHIN(2e-6 * 160.0 * 65536.0 + 1.0, (double)af.x * 65536.0, a16.x);
        TEST_ASSERT_FLOAT_WITHIN(2e-6 * 160.0 * 65536.0 + 1.0, (double)af.y * 65536.0, a16.y);
        TEST_ASSERT_FLOAT_WITHIN(2e-6 * 160.0 * 65536.0 + 1.0, (double)af.z * 65536.0, a16.z);
    }
}

static void test_calib_FixedFullScale_FlaggedAndSaturatedNotWrapped(void)
{
    imuq_calib_f32_t g = gyro_model();
    imuq_calib_q30_t gq;
    imuq_vec3_i32_t u = { INT32_MAX, INT32_MIN, 32767 };
    imuq_vec3_q25_t o;
    uint8_t sat = 0u;
    g.scale.x = 0.01f; /* 0.01 rad/s per count: clamped counts give > 64 rad/s */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_to_q30(&g, &gq));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_calib_apply_q25(&gq, u, &o, &sat));
    TEST_ASSERT_EQUAL_UINT(7u, sat);
    TEST_ASSERT_EQUAL_INT(INT32_MAX, o.x);
    TEST_ASSERT_TRUE(o.y < 0);
}

static void test_calib_MagModel_FloatAndFixedAgree(void)
{
    imuq_mag_model_f32_t m;
    imuq_mag_model_q30_t mq;
    imuq_vec3_f32_t u = { 30.0f, -60.0f, 12.0f };
    imuq_vec3_f32_t o;
    imuq_vec3_q16_t uq = { 30 * 65536, -60 * 65536, 12 * 65536 };
    imuq_vec3_q16_t oq;
    imuq_mag_model_identity_f32(&m);
    m.hard_iron.x = 20.0f;
    m.hard_iron.y = -35.0f;
    m.hard_iron.z = 10.0f;
    m.soft_inv[0] = 0.9f;
    m.soft_inv[1] = m.soft_inv[3] = 0.05f;
    m.soft_inv[8] = 1.1f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_f32(&m, u, &o));
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 0.9 * 10.0 + 0.05 * -25.0, o.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 0.05 * 10.0 - 25.0, o.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 1.1 * 2.0, o.z);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_to_q30(&m, &mq));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_mag_model_apply_q30(&mq, uq, &oq));
    TEST_ASSERT_FLOAT_WITHIN(2.0, (double)o.x * 65536.0, oq.x);
    TEST_ASSERT_FLOAT_WITHIN(2.0, (double)o.y * 65536.0, oq.y);
    TEST_ASSERT_FLOAT_WITHIN(2.0, (double)o.z * 65536.0, oq.z);
}

/* issue target: offsets +-0.3 m/s^2 and scale errors +-3 % recovered within 0.01 m/s^2 and
 * 0.05 % from the six classic positions (noise-free window means) */
static void test_calib_SixPosition_RecoversOffsetAndScale(void)
{
    syn_rng_t r = { 21u };
    unsigned trial;
    const double g = 9.80665;
    for (trial = 0u; trial < 50u; trial++) {
        double b[3];
        double s[3];
        imuq_vec3_f32_t mean[6];
        imuq_calib_f32_t out;
        unsigned k;
        for (k = 0u; k < 3u; k++) {
            b[k] = 0.3 * syn_u(&r);
            s[k] = 1.0 + 0.03 * syn_u(&r); /* reading = (true / s) + b: the model's s is 1/s_err */
        }
        for (k = 0u; k < 6u; k++) {
            double t[3] = { 0.0, 0.0, 0.0 };
            double u[3];
            unsigned i;
            t[k / 2u] = (k % 2u == 0u) ? g : -g;
            for (i = 0u; i < 3u; i++) {
                u[i] = t[i] / s[i] + b[i];
            }
            mean[k] = syn_vec(u);
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_acc_fit_f32(mean, 6u, (float)g, &out));
        TEST_ASSERT_FLOAT_WITHIN(0.01, b[0], out.offset_counts.x);
        TEST_ASSERT_FLOAT_WITHIN(0.01, b[1], out.offset_counts.y);
        TEST_ASSERT_FLOAT_WITHIN(0.01, b[2], out.offset_counts.z);
        TEST_ASSERT_FLOAT_WITHIN(0.0005 * s[0], s[0], out.scale.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0005 * s[1], s[1], out.scale.y);
        TEST_ASSERT_FLOAT_WITHIN(0.0005 * s[2], s[2], out.scale.z);
        for (k = 0u; k < 9u; k++) {
            TEST_ASSERT_FLOAT_WITHIN(1e-6, (k % 4u == 0u) ? 1.0 : 0.0, out.misalign[k]);
        }
    }
}

/* with 12 orientations the symmetric cross-axis terms come out too */
static void test_calib_TwelvePositions_RecoversCrossAxis(void)
{
    syn_rng_t r = { 22u };
    const double g = 9.80665;
    const double b[3] = { 0.2, -0.25, 0.1 };
    /* true = T (u - b), T symmetric */
    const double t[9] = { 1.02, 0.01, -0.015, 0.01, 0.97, 0.02, -0.015, 0.02, 1.01 };
    double tinv[9];
    imuq_vec3_f32_t mean[12];
    imuq_calib_f32_t out;
    unsigned k;
    { /* inverse of t by cofactors */
        double det = t[0] * (t[4] * t[8] - t[5] * t[7]) - t[1] * (t[3] * t[8] - t[5] * t[6]) +
                     t[2] * (t[3] * t[7] - t[4] * t[6]);
        tinv[0] = (t[4] * t[8] - t[5] * t[7]) / det;
        tinv[1] = (t[2] * t[7] - t[1] * t[8]) / det;
        tinv[2] = (t[1] * t[5] - t[2] * t[4]) / det;
        tinv[3] = (t[5] * t[6] - t[3] * t[8]) / det;
        tinv[4] = (t[0] * t[8] - t[2] * t[6]) / det;
        tinv[5] = (t[2] * t[3] - t[0] * t[5]) / det;
        tinv[6] = (t[3] * t[7] - t[4] * t[6]) / det;
        tinv[7] = (t[1] * t[6] - t[0] * t[7]) / det;
        tinv[8] = (t[0] * t[4] - t[1] * t[3]) / det;
    }
    for (k = 0u; k < 12u; k++) {
        double d[3];
        double u[3];
        unsigned i;
        syn_dir(&r, d);
        for (i = 0u; i < 3u; i++) {
            d[i] *= g;
        }
        for (i = 0u; i < 3u; i++) {
            u[i] = tinv[3u * i] * d[0] + tinv[3u * i + 1u] * d[1] + tinv[3u * i + 2u] * d[2] + b[i];
        }
        mean[k] = syn_vec(u);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_acc_fit_f32(mean, 12u, (float)g, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.002, b[0], out.offset_counts.x);
    TEST_ASSERT_FLOAT_WITHIN(0.002, b[1], out.offset_counts.y);
    TEST_ASSERT_FLOAT_WITHIN(0.002, b[2], out.offset_counts.z);
    TEST_ASSERT_FLOAT_WITHIN(2e-4, t[0], out.scale.x);
    TEST_ASSERT_FLOAT_WITHIN(2e-4, t[4], out.scale.y);
    TEST_ASSERT_FLOAT_WITHIN(2e-4, t[8], out.scale.z);
    TEST_ASSERT_FLOAT_WITHIN(2e-4, t[1] / t[4], out.misalign[1]);
    TEST_ASSERT_FLOAT_WITHIN(2e-4, t[5] / t[8], out.misalign[5]);
    TEST_ASSERT_FLOAT_WITHIN(2e-4, t[6] / t[0], out.misalign[6]);
}

static void test_calib_AccFitOnePlane_Degenerate(void)
{
    imuq_vec3_f32_t mean[8];
    imuq_calib_f32_t out;
    unsigned k;
    for (k = 0u; k < 8u; k++) {
        float a = 0.785398f * (float)k;
        mean[k].x = 9.8f * cosf(a);
        mean[k].y = 9.8f * sinf(a);
        mean[k].z = 0.1f;
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, imuq_calib_acc_fit_f32(mean, 8u, 9.80665f, &out));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.scale.x); /* identity fallback */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_calib_acc_fit_f32(mean, 5u, 9.80665f, &out));
}

static void test_calib_GyroOffset_IsMeanOfRestWindows(void)
{
    imuq_vec3_f32_t w[3] = { { 0.01f, -0.02f, 0.003f }, { 0.012f, -0.018f, 0.001f }, { 0.011f, -0.022f, 0.002f } };
    imuq_vec3_f32_t o;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_calib_gyro_offset_f32(w, 3u, &o));
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.011, o.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-7, -0.02, o.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-7, 0.002, o.z);
}

int main(void)
{
    imuq_test_begin("test_calib");
    RUN_TEST(test_calib_ApplyF32_IsMDiagSTimesUMinusB);
    RUN_TEST(test_calib_FullScaleCounts_FlaggedPerAxisAfterAlignment);
    RUN_TEST(test_calib_Fixed_MatchesFloatInFilterFormats);
    RUN_TEST(test_calib_FixedFullScale_FlaggedAndSaturatedNotWrapped);
    RUN_TEST(test_calib_MagModel_FloatAndFixedAgree);
    RUN_TEST(test_calib_SixPosition_RecoversOffsetAndScale);
    RUN_TEST(test_calib_TwelvePositions_RecoversCrossAxis);
    RUN_TEST(test_calib_AccFitOnePlane_Degenerate);
    RUN_TEST(test_calib_GyroOffset_IsMeanOfRestWindows);
    return imuq_test_end();
}
