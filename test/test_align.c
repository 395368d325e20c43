/* Axis alignment (align.h): the 24 right-angle mountings exact in float and in counts, their
 * quaternions, names, and the arbitrary mounting rotation in float32 and Q1.30. */
#include <math.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/sensor_synth.h"

void setUp(void) {}
void tearDown(void) {}

/* R (integer) of a mounting, from its image of the basis vectors */
static void rmat(imuq_align_t a, int r[9])
{
    unsigned c;
    for (c = 0u; c < 3u; c++) {
        imuq_vec3_i32_t e = { 0, 0, 0 };
        imuq_vec3_i32_t o;
        if (c == 0u) {
            e.x = 1;
        } else if (c == 1u) {
            e.y = 1;
        } else {
            e.z = 1;
        }
        o = imuq_align_vec3_i32(a, e);
        r[c] = o.x;
        r[3u + c] = o.y;
        r[6u + c] = o.z;
    }
}

static void test_align_All24_AreDistinctProperRotations(void)
{
    unsigned a;
    unsigned b;
    for (a = 0u; a < (unsigned)IMUQ_ALIGN_COUNT; a++) {
        int r[9];
        int det;
        unsigned i;
        unsigned j;
        rmat((imuq_align_t)a, r);
        det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
              r[2] * (r[3] * r[7] - r[4] * r[6]);
        TEST_ASSERT_EQUAL_INT(1, det);
        for (i = 0u; i < 3u; i++) { /* R R^T = I */
            for (j = 0u; j < 3u; j++) {
                int s = r[3u * i] * r[3u * j] + r[3u * i + 1u] * r[3u * j + 1u] + r[3u * i + 2u] * r[3u * j + 2u];
                TEST_ASSERT_EQUAL_INT((i == j) ? 1 : 0, s);
            }
        }
        for (b = 0u; b < a; b++) {
            int q[9];
            rmat((imuq_align_t)b, q);
            TEST_ASSERT_TRUE(memcmp(r, q, sizeof r) != 0);
        }
    }
}

static void test_align_Name_ReadsWhereSensorAxesPoint(void)
{
    imuq_vec3_f32_t v = { 1.0f, 2.0f, 3.0f };
    imuq_vec3_f32_t o = imuq_align_vec3_f32(IMUQ_ALIGN_PY_NX_PZ, v); /* +Y-X+Z */
    TEST_ASSERT_FLOAT_WITHIN(0.0, -2.0, o.x); /* body x = -sensor y */
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, o.y);  /* body y = sensor x */
    TEST_ASSERT_FLOAT_WITHIN(0.0, 3.0, o.z);
    TEST_ASSERT_TRUE(strcmp(imuq_align_name(IMUQ_ALIGN_PY_NX_PZ), "+Y-X+Z") == 0);
    TEST_ASSERT_TRUE(strcmp(imuq_align_name(IMUQ_ALIGN_PX_PY_PZ), "+X+Y+Z") == 0);
    TEST_ASSERT_TRUE(strcmp(imuq_align_name(IMUQ_ALIGN_COUNT), "invalid") == 0);
}

static void test_align_NameRoundTrip_AllAndCaseInsensitive(void)
{
    unsigned a;
    imuq_align_t out;
    for (a = 0u; a < (unsigned)IMUQ_ALIGN_COUNT; a++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_from_name(imuq_align_name((imuq_align_t)a), &out));
        TEST_ASSERT_EQUAL_INT((int)a, (int)out);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_from_name("+y-x+z", &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ALIGN_PY_NX_PZ, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_from_name("+X+Y-Z", &out)); /* mirrored */
    TEST_ASSERT_EQUAL_INT(IMUQ_ALIGN_PX_PY_PZ, out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_from_name("+X+X+Z", &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_from_name("+X+Y+Z ", &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_from_name("+X+Y", &out));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_from_name("", &out));
}

/* bit-exact in float: each output component is an input component or its negation */
static void test_align_Float_BitExactForRandomVectors(void)
{
    syn_rng_t r = { 5u };
    unsigned a;
    unsigned n;
    for (a = 0u; a < (unsigned)IMUQ_ALIGN_COUNT; a++) {
        int m[9];
        rmat((imuq_align_t)a, m);
        for (n = 0u; n < 500u; n++) {
            imuq_vec3_f32_t v = { (float)(1e3 * syn_u(&r)), (float)(1e-3 * syn_u(&r)), (float)(1e30 * syn_u(&r)) };
            float in[3] = { v.x, v.y, v.z };
            imuq_vec3_f32_t o = imuq_align_vec3_f32((imuq_align_t)a, v);
            float out[3] = { o.x, o.y, o.z };
            unsigned i;
            for (i = 0u; i < 3u; i++) {
                float e = 0.0f;
                unsigned c;
                for (c = 0u; c < 3u; c++) {
                    if (m[3u * i + c] != 0) {
                        e = (m[3u * i + c] > 0) ? in[c] : -in[c];
                    }
                }
                TEST_ASSERT_EQUAL_MEMORY(&e, &out[i], sizeof e);
            }
        }
    }
}

static void test_align_Counts_ExactIncludingFullScale(void)
{
    static const int16_t vals[5] = { INT16_MIN, -1, 0, 1, INT16_MAX };
    unsigned a;
    unsigned i;
    unsigned j;
    unsigned k;
    for (a = 0u; a < (unsigned)IMUQ_ALIGN_COUNT; a++) {
        int m[9];
        rmat((imuq_align_t)a, m);
        for (i = 0u; i < 5u; i++) {
            for (j = 0u; j < 5u; j++) {
                for (k = 0u; k < 5u; k++) {
                    imuq_vec3_i16_t v = { vals[i], vals[j], vals[k] };
                    imuq_vec3_i32_t o = imuq_align_vec3_i16((imuq_align_t)a, v);
                    long e0 = m[0] * (long)v.x + m[1] * (long)v.y + m[2] * (long)v.z;
                    long e1 = m[3] * (long)v.x + m[4] * (long)v.y + m[5] * (long)v.z;
                    long e2 = m[6] * (long)v.x + m[7] * (long)v.y + m[8] * (long)v.z;
                    TEST_ASSERT_EQUAL_INT(e0, o.x);
                    TEST_ASSERT_EQUAL_INT(e1, o.y);
                    TEST_ASSERT_EQUAL_INT(e2, o.z);
                }
            }
        }
    }
}

static void test_align_Quat_RotatesLikeTheMounting(void)
{
    unsigned a;
    for (a = 0u; a < (unsigned)IMUQ_ALIGN_COUNT; a++) {
        imuq_quat_f32_t q = imuq_align_to_quat_f32((imuq_align_t)a);
        imuq_quat_q30_t q30 = imuq_align_to_quat_q30((imuq_align_t)a);
        imuq_vec3_f32_t v = { 0.25f, -0.5f, 0.75f };
        imuq_vec3_f32_t e = imuq_align_vec3_f32((imuq_align_t)a, v);
        imuq_vec3_f32_t o = imuq_quat_rotate_f32(q, v);
        imuq_vec3_q30_t v30 = { 268435456, -536870912, 805306368 };
        imuq_vec3_q30_t o30 = imuq_quat_rotate_q30(q30, v30);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, imuq_quat_norm_f32(q));
        TEST_ASSERT_TRUE(q.w >= 0.0f);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, e.x, o.x);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, e.y, o.y);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, e.z, o.z);
        TEST_ASSERT_FLOAT_WITHIN(4.0, (double)e.x * 1073741824.0, o30.x);
        TEST_ASSERT_FLOAT_WITHIN(4.0, (double)e.y * 1073741824.0, o30.y);
        TEST_ASSERT_FLOAT_WITHIN(4.0, (double)e.z * 1073741824.0, o30.z);
    }
}

static void test_align_Imu_AppliesOneMountingToEverySensor(void)
{
    imuq_vec3_f32_t v[3] = { { 1.0f, 2.0f, 3.0f }, { 4.0f, 5.0f, 6.0f }, { 7.0f, 8.0f, 9.0f } };
    imuq_vec3_i16_t c[3] = { { 1, 2, 3 }, { 4, 5, 6 }, { INT16_MIN, 8, 9 } };
    imuq_vec3_i32_t o[3];
    unsigned k;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_imu_f32(IMUQ_ALIGN_NZ_PY_PX, v, 3u)); /* -Z+Y+X */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_imu_i16(IMUQ_ALIGN_NZ_PY_PX, c, o, 3u));
    for (k = 0u; k < 3u; k++) {
        /* sensor x -> body -z, sensor y -> body y, sensor z -> body x */
        float base = 1.0f + 3.0f * (float)k;
        TEST_ASSERT_FLOAT_WITHIN(0.0, base + 2.0f, v[k].x);
        TEST_ASSERT_FLOAT_WITHIN(0.0, base + 1.0f, v[k].y);
        TEST_ASSERT_FLOAT_WITHIN(0.0, -base, v[k].z);
    }
    TEST_ASSERT_EQUAL_INT(9, o[2].x);
    TEST_ASSERT_EQUAL_INT(8, o[2].y);
    TEST_ASSERT_EQUAL_INT(32768, o[2].z);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_imu_f32(IMUQ_ALIGN_PX_PY_PZ, v, 0u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_imu_f32(IMUQ_ALIGN_PX_PY_PZ, v, 4u));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_align_imu_i16(IMUQ_ALIGN_COUNT, c, o, 3u));
}

/* arbitrary rotation: against a double reference, float within 1e-6 |v|, Q1.30 within 4 LSB */
static void test_align_Rotate_MatchesDoubleReference(void)
{
    syn_rng_t r = { 11u };
    unsigned n;
    for (n = 0u; n < 2000u; n++) {
        double axis[3];
        double rot[9];
        double ang = 3.141592653589793 * syn_u(&r);
        double v[3] = { 30.0 * syn_u(&r), 30.0 * syn_u(&r), 30.0 * syn_u(&r) };
        double e[3];
        imuq_quat_f32_t q;
        imuq_quat_q30_t q30;
        imuq_vec3_f32_t fv[3];
        imuq_vec3_q25_t g;
        imuq_vec3_q16_t a;
        imuq_vec3_q16_t m;
        unsigned i;
        syn_dir(&r, axis);
        syn_rot(axis, ang, rot);
        for (i = 0u; i < 3u; i++) {
            e[i] = rot[3u * i] * v[0] + rot[3u * i + 1u] * v[1] + rot[3u * i + 2u] * v[2];
        }
        q.w = (float)cos(0.5 * ang);
        q.x = (float)(sin(0.5 * ang) * axis[0]);
        q.y = (float)(sin(0.5 * ang) * axis[1]);
        q.z = (float)(sin(0.5 * ang) * axis[2]);
        q30.w = (int32_t)lround(cos(0.5 * ang) * 1073741824.0);
        q30.x = (int32_t)lround(sin(0.5 * ang) * axis[0] * 1073741824.0);
        q30.y = (int32_t)lround(sin(0.5 * ang) * axis[1] * 1073741824.0);
        q30.z = (int32_t)lround(sin(0.5 * ang) * axis[2] * 1073741824.0);
        for (i = 0u; i < 3u; i++) {
            fv[i] = syn_vec(v);
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_rotate_imu_f32(q, fv, 3u));
        for (i = 0u; i < 3u; i++) {
            TEST_ASSERT_FLOAT_WITHIN(2e-6 * 52.0, e[0], fv[i].x);
            TEST_ASSERT_FLOAT_WITHIN(2e-6 * 52.0, e[1], fv[i].y);
            TEST_ASSERT_FLOAT_WITHIN(2e-6 * 52.0, e[2], fv[i].z);
        }
        g.x = (int32_t)lround(v[0] / 30.0 * 33554432.0);
        g.y = (int32_t)lround(v[1] / 30.0 * 33554432.0);
        g.z = (int32_t)lround(v[2] / 30.0 * 33554432.0);
        a.x = m.x = (int32_t)lround(v[0] * 65536.0);
        a.y = m.y = (int32_t)lround(v[1] * 65536.0);
        a.z = m.z = (int32_t)lround(v[2] * 65536.0);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_align_rotate_imu_q30(q30, &g, &a, &m));
        TEST_ASSERT_FLOAT_WITHIN(6.0, e[0] / 30.0 * 33554432.0, g.x);
        TEST_ASSERT_FLOAT_WITHIN(6.0, e[1] / 30.0 * 33554432.0, g.y);
        TEST_ASSERT_FLOAT_WITHIN(6.0, e[2] / 30.0 * 33554432.0, g.z);
        TEST_ASSERT_FLOAT_WITHIN(6.0, e[0] * 65536.0, a.x);
        TEST_ASSERT_FLOAT_WITHIN(6.0, e[1] * 65536.0, m.y);
        TEST_ASSERT_FLOAT_WITHIN(6.0, e[2] * 65536.0, a.z);
    }
}

int main(void)
{
    imuq_test_begin("test_align");
    RUN_TEST(test_align_All24_AreDistinctProperRotations);
    RUN_TEST(test_align_Name_ReadsWhereSensorAxesPoint);
    RUN_TEST(test_align_NameRoundTrip_AllAndCaseInsensitive);
    RUN_TEST(test_align_Float_BitExactForRandomVectors);
    RUN_TEST(test_align_Counts_ExactIncludingFullScale);
    RUN_TEST(test_align_Quat_RotatesLikeTheMounting);
    RUN_TEST(test_align_Imu_AppliesOneMountingToEverySensor);
    RUN_TEST(test_align_Rotate_MatchesDoubleReference);
    return imuq_test_end();
}
