/* DroneCAN (include/imuq/dronecan.h): float16 against a double-precision reference at every
 * boundary and over every float16 value, the serialisers against frames made by the real
 * `dronecan` package (test/ref/dronecan_vectors.h, test/gen/gen_dronecan_vectors.py), round
 * trips at random and extreme values, multi-frame reassembly with frames lost, repeated and
 * out of order, and the node (NodeStatus timing, the GetNodeInfo answer). Black box. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "ref/dronecan_vectors.h"

void setUp(void) {}
void tearDown(void) {}

#define N_ELEMS(a) (sizeof(a) / sizeof((a)[0]))

static uint32_t rng_state = 12345U;
static uint32_t rng(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return rng_state;
}

/* ---- float16 reference (double precision, independent of the code under test) ----------- */

/* The value of a float16 bit pattern, from the IEEE 754 definition. */
static double f16_value(uint16_t h)
{
    const int e = (h >> 10) & 0x1F;
    const int m = h & 0x3FF;
    const double s = ((h & 0x8000U) != 0U) ? -1.0 : 1.0;
    if (e == 0) {
        return s * ldexp((double)m, -24);
    }
    return s * ldexp(1.0 + (double)m / 1024.0, e - 15);
}

/* Exact equality without -Wfloat-equal (the reference needs exact ties). */
static int deq(double a, double b)
{
    return !(a < b) && !(a > b);
}

/* Round to nearest float16, ties to even, saturating at 65504 (finite x). */
static uint16_t ref_f16(double x)
{
    const uint16_t sign = (signbit(x) != 0) ? 0x8000U : 0U;
    const double a = fabs(x);
    if (a >= 65504.0) {
        return (uint16_t)(sign | 0x7BFFU);
    }
    /* The positive codes are monotonic: find the largest code with value <= a. */
    unsigned lo = 0U;
    unsigned hi = 0x7BFFU;
    while (lo < hi) {
        const unsigned mid = (lo + hi + 1U) / 2U;
        if (f16_value((uint16_t)mid) <= a) {
            lo = mid;
        } else {
            hi = mid - 1U;
        }
    }
    const double below = f16_value((uint16_t)lo);
    const double above = f16_value((uint16_t)(lo + 1U));
    unsigned h = lo;
    if ((a - below) > (above - a) || (deq(a - below, above - a) && (lo & 1U) != 0U)) {
        h = lo + 1U;
    }
    return (uint16_t)(sign | h);
}

static float bits_f(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static void test_f16_EveryValue_RoundTripsExactly(void)
{
    for (uint32_t h = 0U; h <= 0xFFFFU; h++) {
        if ((h & 0x7C00U) == 0x7C00U) {
            continue; /* Inf and NaN: own tests */
        }
        const float f = imuq_dronecan_f16_to_f32((uint16_t)h);
        TEST_ASSERT_EQUAL_HEX(h, imuq_dronecan_f16_from_f32(f));
        TEST_ASSERT_DOUBLE_WITHIN(0.0, f16_value((uint16_t)h), (double)f);
    }
}

static void test_f16_Boundaries_MatchTheReference(void)
{
    const double min_sub = ldexp(1.0, -24);
    const double min_norm = ldexp(1.0, -14);
    const double cases[] = {
        0.0, -0.0, min_sub, min_sub / 2.0 /* tie -> 0 */, min_sub * 0.5000001, min_sub * 0.49,
        min_sub * 1.5 /* tie -> 2 (even) */, min_sub * 2.5 /* tie -> 2 */, min_norm,
        min_norm - min_sub / 2.0 /* tie at the subnormal/normal border -> even */,
        min_norm * (1.0 - ldexp(1.0, -12)), 1.0, 1.0 + ldexp(1.0, -11) /* tie -> 1.0 */,
        1.0 + 3.0 * ldexp(1.0, -11) /* tie -> up (even) */, 2047.0, 2049.0 /* tie -> 2048 */,
        2051.0 /* tie -> 2052 */, 65504.0, 65519.0, 65519.996, 65520.0, 1.0e6, 3.0e38,
        -65504.0, -65520.0, -1.0e30, 0.1, -0.1, 3.14159265358979, 9.80665};
    for (size_t i = 0U; i < N_ELEMS(cases); i++) {
        const float f = (float)cases[i];
        TEST_ASSERT_EQUAL_HEX(ref_f16((double)f), imuq_dronecan_f16_from_f32(f));
    }
    /* The saturated value and both signs. */
    TEST_ASSERT_EQUAL_HEX(0x7BFFU, imuq_dronecan_f16_from_f32(65520.0f));
    TEST_ASSERT_EQUAL_HEX(0xFBFFU, imuq_dronecan_f16_from_f32(-FLT_MAX));
    TEST_ASSERT_EQUAL_HEX(0x0001U, imuq_dronecan_f16_from_f32(bits_f(0x33000001U)));
    TEST_ASSERT_EQUAL_HEX(0x0000U, imuq_dronecan_f16_from_f32(bits_f(0x33000000U))); /* 2^-25: tie */
    TEST_ASSERT_EQUAL_HEX(0x0001U, imuq_dronecan_f16_from_f32(bits_f(0x33800000U))); /* 2^-24 */
    TEST_ASSERT_EQUAL_HEX(0x8000U, imuq_dronecan_f16_from_f32(-FLT_MIN));
    TEST_ASSERT_EQUAL_HEX(0x0000U, imuq_dronecan_f16_from_f32(bits_f(0x00000001U)));
}

static void test_f16_InfAndNaN_GiveTheDocumentedValues(void)
{
    TEST_ASSERT_EQUAL_HEX(0x7BFFU, imuq_dronecan_f16_from_f32(INFINITY));
    TEST_ASSERT_EQUAL_HEX(0xFBFFU, imuq_dronecan_f16_from_f32(-INFINITY));
    TEST_ASSERT_EQUAL_HEX(0x7E00U, imuq_dronecan_f16_from_f32(bits_f(0x7FC00000U)));
    TEST_ASSERT_EQUAL_HEX(0xFE00U, imuq_dronecan_f16_from_f32(bits_f(0xFF800001U)));
    TEST_ASSERT_TRUE(isinf(imuq_dronecan_f16_to_f32(0x7C00U)));
    TEST_ASSERT_TRUE(imuq_dronecan_f16_to_f32(0xFC00U) < 0.0f);
    TEST_ASSERT_TRUE(isnan(imuq_dronecan_f16_to_f32(0x7E00U)));
}

static void test_f16_RandomFloats_MatchTheReference(void)
{
    for (int i = 0; i < 200000; i++) {
        /* Exponents around the float16 range, every mantissa pattern. */
        const uint32_t exp = 95U + (rng() % 50U); /* 2^-32 .. 2^17 */
        const uint32_t b = (rng() & 0x807FFFFFU) | (exp << 23);
        const float f = bits_f(b);
        TEST_ASSERT_EQUAL_HEX(ref_f16((double)f), imuq_dronecan_f16_from_f32(f));
        TEST_ASSERT_EQUAL_HEX(ref_f16((double)f), imuq_dronecan_f16_from_f32_bits(b));
    }
}

static void test_f16FromFixed_MatchesTheReference_AtRandomAndAtLimits(void)
{
    const int32_t edge[] = {0, 1, -1, 2, 3, INT32_MAX, INT32_MIN, INT32_MIN + 1, 0x40000000,
                            -0x40000000, 0x3FFFFFFF, 0x00000800, 0x00000801, 0x00000FFF, 0x7FF,
                            0x1001, 0x1003, 0x1FFF};
    for (uint8_t fb = 0U; fb <= 31U; fb++) {
        for (size_t i = 0U; i < N_ELEMS(edge); i++) {
            const double x = ldexp((double)edge[i], -(int)fb);
            TEST_ASSERT_EQUAL_HEX(ref_f16(x), imuq_dronecan_f16_from_fixed(edge[i], fb));
        }
    }
    for (int i = 0; i < 100000; i++) {
        const uint8_t fb = (uint8_t)(rng() % 32U);
        const int32_t v = (int32_t)(rng() >> (rng() % 31U)) * (((rng() & 1U) != 0U) ? -1 : 1);
        TEST_ASSERT_EQUAL_HEX(ref_f16(ldexp((double)v, -(int)fb)),
                              imuq_dronecan_f16_from_fixed(v, fb));
    }
    /* frac_bits past 31 is taken as 31. */
    TEST_ASSERT_EQUAL_HEX(imuq_dronecan_f16_from_fixed(123456, 31U),
                          imuq_dronecan_f16_from_fixed(123456, 200U));
}

/* ---- CRC ------------------------------------------------------------------------------------- */

static void test_crc16_CheckValue_Is29B1(void)
{
    const uint8_t s[] = "123456789";
    TEST_ASSERT_EQUAL_HEX(0x29B1U, imuq_dronecan_crc16_add(0xFFFFU, s, 9U));
    TEST_ASSERT_EQUAL_HEX(0x1234U, imuq_dronecan_crc16_add(0x1234U, NULL, 9U));
    TEST_ASSERT_EQUAL_HEX(0x1234U, imuq_dronecan_crc16_add(0x1234U, s, 0U));
    /* In pieces: the same as in one go. */
    const uint16_t a = imuq_dronecan_crc16_add(0xFFFFU, s, 4U);
    TEST_ASSERT_EQUAL_HEX(0x29B1U, imuq_dronecan_crc16_add(a, s + 4, 5U));
}

/* ---- serialisers against the real package ----------------------------------------------------- */

static void expect_frames(const dc_vec_frame_t *v, size_t nv, const imuq_can_frame_t *f, size_t n)
{
    TEST_ASSERT_EQUAL_UINT(nv, n);
    for (size_t i = 0U; (i < nv) && (i < n); i++) {
        TEST_ASSERT_EQUAL_HEX(v[i].id, f[i].id);
        TEST_ASSERT_TRUE(f[i].extended);
        TEST_ASSERT_FALSE(f[i].fd);
        TEST_ASSERT_EQUAL_UINT(v[i].len, f[i].len);
        TEST_ASSERT_EQUAL_MEMORY(v[i].data, f[i].data, v[i].len);
        for (size_t k = f[i].len; k < IMUQ_CAN_MAX_DLEN; k++) {
            TEST_ASSERT_EQUAL_HEX(0U, f[i].data[k]);
        }
    }
}

static void frame_msg(uint16_t dtid, uint64_t sig, uint8_t tid, uint8_t prio, const uint8_t *p,
                      size_t len, imuq_can_frame_t *f, size_t cap, size_t *n)
{
    const imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_MESSAGE, dtid, sig, prio, 42U, 0U, tid};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_encode_transfer(&t, p, len, f, cap, n));
}

static imuq_dronecan_solution_t vec_solution(void)
{
    const imuq_quat_f32_t q = {0.8125f, 0.5f, -0.25f, 0.125f};
    const imuq_vec3_f32_t g = {0.0078125f, -3.0f, 1024.0f};
    const imuq_vec3_f32_t a = {0.0f, -9.8125f, 65504.0f};
    imuq_dronecan_solution_t s;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_from_f32(&s, 0x00123456789ABCULL, &q, &g, &a));
    return s;
}

static void test_solution_Frames_EqualTheDronecanPackage(void)
{
    const imuq_dronecan_solution_t s = vec_solution();
    uint8_t p[64];
    size_t len = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_encode(&s, p, sizeof p, &len));
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_SOLUTION_LEN, len);
    imuq_can_frame_t f[8];
    size_t n = 0U;
    frame_msg(IMUQ_DRONECAN_SOLUTION_ID, IMUQ_DRONECAN_SOLUTION_SIGNATURE, 5U, 16U, p, len, f, 8U, &n);
    expect_frames(dc_vec_solution, N_ELEMS(dc_vec_solution), f, n);
    TEST_ASSERT_EQUAL_UINT(imuq_dronecan_frame_count(len), n);
}

static void test_rawImu_Frames_EqualTheDronecanPackage(void)
{
    const imuq_vec3_f32_t g = {0.5f, -0.5f, 2.0f};
    const imuq_vec3_f32_t a = {0.25f, -9.8125f, 10.0f};
    const imuq_vec3_f32_t gi = {0.001f, -0.002f, 0.003f};
    const imuq_vec3_f32_t ai = {0.1f, 0.2f, -0.3f};
    imuq_dronecan_raw_imu_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_raw_imu_from_f32(&r, 5000U, 0.005f, &g, &a, &gi, &ai));
    uint8_t p[64];
    size_t len = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_raw_imu_encode(&r, p, sizeof p, &len));
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_RAW_IMU_LEN, len);
    imuq_can_frame_t f[8];
    size_t n = 0U;
    frame_msg(IMUQ_DRONECAN_RAW_IMU_ID, IMUQ_DRONECAN_RAW_IMU_SIGNATURE, 31U, 16U, p, len, f, 8U, &n);
    expect_frames(dc_vec_raw_imu, N_ELEMS(dc_vec_raw_imu), f, n);
}

static void test_mag2AndNodeStatus_Frames_EqualTheDronecanPackage(void)
{
    const imuq_vec3_f32_t b = {0.25f, -0.125f, 0.4375f};
    imuq_dronecan_mag2_t m;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_mag2_from_f32(&m, 7U, &b));
    uint8_t p[16];
    size_t len = 0U;
    imuq_can_frame_t f[2];
    size_t n = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_mag2_encode(&m, p, sizeof p, &len));
    frame_msg(IMUQ_DRONECAN_MAG2_ID, IMUQ_DRONECAN_MAG2_SIGNATURE, 0U, 16U, p, len, f, 2U, &n);
    expect_frames(dc_vec_mag2, N_ELEMS(dc_vec_mag2), f, n);

    const imuq_dronecan_node_status_t st = {0x01020304U, 2U, 1U, 5U, 0xBEEFU};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_encode(&st, p, sizeof p, &len));
    frame_msg(IMUQ_DRONECAN_NODE_STATUS_ID, IMUQ_DRONECAN_NODE_STATUS_SIGNATURE, 9U, 16U, p, len,
              f, 2U, &n);
    expect_frames(dc_vec_node_status, N_ELEMS(dc_vec_node_status), f, n);
}

static imuq_dronecan_node_info_t vec_info(void)
{
    static const char name[] = "org.imuq.ahrs";
    imuq_dronecan_node_info_t in;
    memset(&in, 0, sizeof in);
    in.status.uptime_sec = 77U;
    in.status.vendor_specific_status_code = 1U;
    in.sw_major = 0U;
    in.sw_minor = 1U;
    in.sw_optional_field_flags = 1U;
    in.sw_vcs_commit = 0xDEADBEEFU;
    in.hw_major = 2U;
    in.hw_minor = 3U;
    for (uint8_t i = 0U; i < 16U; i++) {
        in.unique_id[i] = i;
    }
    in.name = (const uint8_t *)name;
    in.name_len = strlen(name);
    return in;
}

static void test_nodeInfo_Frames_EqualTheDronecanPackage(void)
{
    const imuq_dronecan_node_info_t in = vec_info();
    uint8_t p[IMUQ_DRONECAN_NODE_INFO_MAX_LEN];
    size_t len = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_info_encode(&in, p, sizeof p, &len));
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_NODE_INFO_FIXED_LEN + 13U, len);
    const imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_RESPONSE, IMUQ_DRONECAN_GET_NODE_INFO_ID,
                                        IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE, 30U, 42U, 10U, 3U};
    imuq_can_frame_t f[20];
    size_t n = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_encode_transfer(&t, p, len, f, 20U, &n));
    expect_frames(dc_vec_node_info, N_ELEMS(dc_vec_node_info), f, n);
    const imuq_dronecan_transfer_t rq = {IMUQ_DRONECAN_KIND_REQUEST, IMUQ_DRONECAN_GET_NODE_INFO_ID,
                                         IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE, 30U, 10U, 42U, 3U};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_encode_transfer(&rq, NULL, 0U, f, 20U, &n));
    expect_frames(dc_vec_node_info_request, N_ELEMS(dc_vec_node_info_request), f, n);
}

/* ---- round trips ------------------------------------------------------------------------------ */

static uint16_t rand_f16(void)
{
    uint16_t h;
    do {
        h = (uint16_t)rng();
    } while ((h & 0x7C00U) == 0x7C00U);
    return h;
}

static void test_solution_RandomAndExtreme_RoundTrip(void)
{
    for (int i = 0; i < 2000; i++) {
        imuq_dronecan_solution_t s;
        s.timestamp_us = ((uint64_t)rng() << 32 | rng()) & 0x00FFFFFFFFFFFFFFULL;
        for (int k = 0; k < 4; k++) {
            s.orientation_xyzw[k] = (i == 0) ? 0x7BFFU : (i == 1) ? 0xFBFFU : rand_f16();
        }
        for (int k = 0; k < 3; k++) {
            s.angular_velocity[k] = (i == 2) ? 0x0001U : rand_f16();
            s.linear_acceleration[k] = (i == 2) ? 0x8001U : rand_f16();
        }
        uint8_t p[IMUQ_DRONECAN_SOLUTION_LEN];
        size_t len = 0U;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_encode(&s, p, sizeof p, &len));
        imuq_dronecan_solution_t d;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_decode(p, len, &d));
        TEST_ASSERT_EQUAL_HEX(s.timestamp_us, d.timestamp_us);
        TEST_ASSERT_EQUAL_MEMORY(s.orientation_xyzw, d.orientation_xyzw, sizeof s.orientation_xyzw);
        TEST_ASSERT_EQUAL_MEMORY(s.angular_velocity, d.angular_velocity, sizeof s.angular_velocity);
        TEST_ASSERT_EQUAL_MEMORY(s.linear_acceleration, d.linear_acceleration,
                                 sizeof s.linear_acceleration);
    }
    /* The timestamp is sent modulo 2^56. */
    imuq_dronecan_solution_t s = vec_solution();
    s.timestamp_us = 0xFF00000000000001ULL;
    uint8_t p[IMUQ_DRONECAN_SOLUTION_LEN];
    size_t len = 0U;
    imuq_dronecan_solution_t d;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_encode(&s, p, sizeof p, &len));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_decode(p, len, &d));
    TEST_ASSERT_EQUAL_HEX(1U, d.timestamp_us);
}

static void test_solution_DecodesCovariancesFromOtherSenders(void)
{
    /* Hand-built payload: orientation covariance of 2, angular velocity covariance 0, tail
     * covariance 3 (a sender other than imuq may fill them). */
    uint8_t p[64];
    memset(p, 0, sizeof p);
    size_t o = 7U;
    for (int k = 0; k < 4; k++) {
        p[o++] = 0x00U;
        p[o++] = 0x3CU; /* 1.0 */
    }
    p[o++] = 0x02U; /* void4 + length 2 */
    o += 4U;
    for (int k = 0; k < 3; k++) {
        p[o++] = 0x00U;
        p[o++] = 0x40U; /* 2.0 */
    }
    p[o++] = 0x00U;
    for (int k = 0; k < 3; k++) {
        p[o++] = 0x00U;
        p[o++] = 0xC0U; /* -2.0 */
    }
    o += 6U;
    imuq_dronecan_solution_t d;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_decode(p, o, &d));
    TEST_ASSERT_EQUAL_HEX(0x3C00U, d.orientation_xyzw[3]);
    TEST_ASSERT_EQUAL_HEX(0x4000U, d.angular_velocity[2]);
    TEST_ASSERT_EQUAL_HEX(0xC000U, d.linear_acceleration[0]);
    /* Odd tail (not whole float16), or a length prefix past 9: rejected. */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, o - 1U, &d));
    p[15] = 0x0AU;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, o, &d));
}

static void test_nodeInfo_RandomNamesAndCertificates_RoundTrip(void)
{
    uint8_t name[IMUQ_DRONECAN_NAME_MAX];
    uint8_t cert[IMUQ_DRONECAN_CERT_MAX];
    for (int i = 0; i < 300; i++) {
        imuq_dronecan_node_info_t in = vec_info();
        in.name_len = (i == 0) ? IMUQ_DRONECAN_NAME_MAX : rng() % (IMUQ_DRONECAN_NAME_MAX + 1U);
        in.certificate_len = (i == 0) ? IMUQ_DRONECAN_CERT_MAX : rng() % 40U;
        for (size_t k = 0U; k < in.name_len; k++) {
            name[k] = (uint8_t)rng();
        }
        for (size_t k = 0U; k < in.certificate_len; k++) {
            cert[k] = (uint8_t)rng();
        }
        in.name = name;
        in.certificate = cert;
        in.status.uptime_sec = rng();
        in.status.health = (uint8_t)(rng() & 3U);
        in.status.mode = (uint8_t)(rng() & 7U);
        in.status.sub_mode = (uint8_t)(rng() & 7U);
        in.sw_image_crc = (uint64_t)rng() << 32 | rng();
        uint8_t p[IMUQ_DRONECAN_NODE_INFO_MAX_LEN];
        size_t len = 0U;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_info_encode(&in, p, sizeof p, &len));
        imuq_dronecan_node_info_t d;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_info_decode(p, len, &d));
        TEST_ASSERT_EQUAL_UINT(in.status.uptime_sec, d.status.uptime_sec);
        TEST_ASSERT_EQUAL_UINT(in.status.health, d.status.health);
        TEST_ASSERT_EQUAL_UINT(in.status.mode, d.status.mode);
        TEST_ASSERT_EQUAL_UINT(in.status.sub_mode, d.status.sub_mode);
        TEST_ASSERT_EQUAL_HEX(in.sw_image_crc, d.sw_image_crc);
        TEST_ASSERT_EQUAL_HEX(in.sw_vcs_commit, d.sw_vcs_commit);
        TEST_ASSERT_EQUAL_MEMORY(in.unique_id, d.unique_id, 16U);
        TEST_ASSERT_EQUAL_UINT(in.name_len, d.name_len);
        TEST_ASSERT_EQUAL_UINT(in.certificate_len, d.certificate_len);
        TEST_ASSERT_EQUAL_MEMORY(name, d.name, in.name_len);
        TEST_ASSERT_EQUAL_MEMORY(cert, d.certificate, in.certificate_len);
    }
}

static void test_rawImuMag2Status_RoundTrip(void)
{
    for (int i = 0; i < 500; i++) {
        imuq_dronecan_raw_imu_t r;
        r.timestamp_us = rng();
        r.integration_interval = rng();
        for (int k = 0; k < 3; k++) {
            r.rate_gyro_latest[k] = rand_f16();
            r.accelerometer_latest[k] = rand_f16();
            r.rate_gyro_integral[k] = rng();
            r.accelerometer_integral[k] = rng();
        }
        uint8_t p[IMUQ_DRONECAN_RAW_IMU_LEN];
        size_t len = 0U;
        imuq_dronecan_raw_imu_t rd;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_raw_imu_encode(&r, p, sizeof p, &len));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_raw_imu_decode(p, len, &rd));
        TEST_ASSERT_EQUAL_MEMORY(&r.rate_gyro_integral, &rd.rate_gyro_integral, 12U);
        TEST_ASSERT_EQUAL_MEMORY(&r.accelerometer_latest, &rd.accelerometer_latest, 6U);
        TEST_ASSERT_EQUAL_HEX(r.integration_interval, rd.integration_interval);
        const imuq_dronecan_mag2_t m = {(uint8_t)rng(), {rand_f16(), rand_f16(), rand_f16()}};
        imuq_dronecan_mag2_t md;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_mag2_encode(&m, p, sizeof p, &len));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_mag2_decode(p, len, &md));
        TEST_ASSERT_EQUAL_UINT(m.sensor_id, md.sensor_id);
        TEST_ASSERT_EQUAL_MEMORY(m.magnetic_field_ga, md.magnetic_field_ga, 6U);
        const imuq_dronecan_node_status_t s = {rng(), (uint8_t)(rng() & 3U), (uint8_t)(rng() & 7U),
                                               (uint8_t)(rng() & 7U), (uint16_t)rng()};
        imuq_dronecan_node_status_t sd;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_encode(&s, p, sizeof p, &len));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_decode(p, len, &sd));
        TEST_ASSERT_EQUAL_UINT(s.uptime_sec, sd.uptime_sec);
        TEST_ASSERT_EQUAL_UINT(s.health, sd.health);
        TEST_ASSERT_EQUAL_UINT(s.mode, sd.mode);
        TEST_ASSERT_EQUAL_UINT(s.sub_mode, sd.sub_mode);
        TEST_ASSERT_EQUAL_UINT(s.vendor_specific_status_code, sd.vendor_specific_status_code);
    }
}

static void test_fromF32_NonFiniteAndSaturation_AreReported(void)
{
    const imuq_quat_f32_t qn = {NAN, 0.0f, 0.0f, 0.0f};
    const imuq_quat_f32_t q = {1.0f, 0.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t g = {1.0e6f, 0.0f, -1.0e6f};
    const imuq_vec3_f32_t a = {INFINITY, 1.0f, 2.0f};
    const imuq_vec3_f32_t z = {0.0f, 0.0f, 0.0f};
    imuq_dronecan_solution_t s;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_dronecan_solution_from_f32(&s, 0U, &qn, &z, &z));
    TEST_ASSERT_EQUAL_HEX(0x3C00U, s.orientation_xyzw[3]);
    TEST_ASSERT_EQUAL_HEX(0U, s.orientation_xyzw[0]);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_dronecan_solution_from_f32(&s, 0U, &q, &g, &z));
    TEST_ASSERT_EQUAL_HEX(0x7BFFU, s.angular_velocity[0]);
    TEST_ASSERT_EQUAL_HEX(0xFBFFU, s.angular_velocity[2]);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_dronecan_solution_from_f32(&s, 0U, &q, &g, &a));
    TEST_ASSERT_EQUAL_HEX(0U, s.linear_acceleration[0]);
    TEST_ASSERT_EQUAL_HEX(0x3C00U, s.linear_acceleration[1]);
}

/* ---- reassembly -------------------------------------------------------------------------------- */

typedef struct rx_fixture {
    imuq_dronecan_rx_t rx;
    imuq_dronecan_rx_slot_t slots[2];
    uint8_t bufs[2][64];
    imuq_dronecan_rx_type_t types[2];
} rx_fixture_t;

static void rx_setup(rx_fixture_t *fx, size_t nslots)
{
    fx->types[0].kind = IMUQ_DRONECAN_KIND_MESSAGE;
    fx->types[0].data_type_id = IMUQ_DRONECAN_SOLUTION_ID;
    fx->types[0].signature = IMUQ_DRONECAN_SOLUTION_SIGNATURE;
    fx->types[1].kind = IMUQ_DRONECAN_KIND_MESSAGE;
    fx->types[1].data_type_id = IMUQ_DRONECAN_NODE_STATUS_ID;
    fx->types[1].signature = IMUQ_DRONECAN_NODE_STATUS_SIGNATURE;
    for (size_t i = 0U; i < 2U; i++) {
        fx->slots[i].buf = fx->bufs[i];
        fx->slots[i].capacity = sizeof fx->bufs[i];
    }
    const imuq_dronecan_rx_config_t c = {fx->types, 2U, 0U, fx->slots, nslots};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_rx_init(&fx->rx, &c));
}

/* The Solution vector's frames from source node src with transfer ID tid. */
static size_t solution_frames(imuq_can_frame_t *f, uint8_t src, uint8_t tid)
{
    const imuq_dronecan_solution_t s = vec_solution();
    uint8_t p[IMUQ_DRONECAN_SOLUTION_LEN];
    size_t len = 0U;
    size_t n = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_encode(&s, p, sizeof p, &len));
    const imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_SOLUTION_ID,
                                        IMUQ_DRONECAN_SOLUTION_SIGNATURE, 16U, src, 0U, tid};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_encode_transfer(&t, p, len, f, 8U, &n));
    return n;
}

/* Feeds frames in the order given; returns the number of completed transfers. */
static int feed(rx_fixture_t *fx, const imuq_can_frame_t *f, const int *order, size_t n,
                imuq_status_t *last)
{
    int done = 0;
    imuq_dronecan_rx_transfer_t tr;
    for (size_t i = 0U; i < n; i++) {
        *last = imuq_dronecan_rx_accept(&fx->rx, &f[order[i]], 1000U * (uint64_t)i, &tr);
        if (*last == IMUQ_OK) {
            done++;
            imuq_dronecan_solution_t d;
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_solution_decode(tr.payload, tr.len, &d));
            TEST_ASSERT_EQUAL_HEX(0x00123456789ABCULL, d.timestamp_us);
        }
    }
    return done;
}

static void test_rx_InOrder_Completes_AndStatusIsPendingBefore(void)
{
    rx_fixture_t fx;
    rx_setup(&fx, 1U);
    imuq_can_frame_t f[8];
    const size_t n = solution_frames(f, 42U, 5U);
    TEST_ASSERT_EQUAL_UINT(5U, n);
    imuq_dronecan_rx_transfer_t tr;
    for (size_t i = 0U; i + 1U < n; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f[i], 10U, &tr));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_rx_accept(&fx.rx, &f[n - 1U], 10U, &tr));
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_SOLUTION_LEN, tr.len);
    TEST_ASSERT_EQUAL_UINT(42U, tr.t.source_node_id);
    TEST_ASSERT_EQUAL_UINT(5U, tr.t.transfer_id);
    TEST_ASSERT_EQUAL_UINT(16U, tr.t.priority);
    TEST_ASSERT_EQUAL_INT(IMUQ_DRONECAN_KIND_MESSAGE, tr.t.kind);
    TEST_ASSERT_EQUAL_UINT(1U, fx.rx.stats.transfers);
}

static void test_rx_LostRepeatedOutOfOrder_AreRejectedAndCounted(void)
{
    imuq_can_frame_t f[8];
    (void)solution_frames(f, 42U, 5U);
    imuq_status_t last = IMUQ_OK;
    rx_fixture_t fx;
    /* Lost frame 2 (toggle breaks). */
    const int lost1[] = {0, 2, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(0, feed(&fx, f, lost1, 4U, &last));
    TEST_ASSERT_EQUAL_UINT(3U, fx.rx.stats.sequence); /* frame 2, then 3 and 4 with no transfer */
    /* Two lost frames: the toggle matches again, the CRC fails. */
    const int lost2[] = {0, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(0, feed(&fx, f, lost2, 3U, &last));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CRC, last);
    TEST_ASSERT_EQUAL_UINT(1U, fx.rx.stats.crc);
    /* A repeated frame. */
    const int rep[] = {0, 1, 1, 2, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(0, feed(&fx, f, rep, 6U, &last));
    TEST_ASSERT_TRUE(fx.rx.stats.sequence >= 1U);
    /* Out of order. */
    const int ooo[] = {0, 2, 1, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(0, feed(&fx, f, ooo, 5U, &last));
    TEST_ASSERT_EQUAL_UINT(4U, fx.rx.stats.sequence);
    /* No start frame. */
    const int nostart[] = {1, 2, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(0, feed(&fx, f, nostart, 4U, &last));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, last);
    /* The whole transfer repeated (same transfer ID): taken once. */
    const int twice[] = {0, 1, 2, 3, 4, 0, 1, 2, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(1, feed(&fx, f, twice, 10U, &last));
    TEST_ASSERT_EQUAL_UINT(5U, fx.rx.stats.sequence);
    /* After a broken transfer, the next good one still completes. */
    const int recover[] = {0, 2, 0, 1, 2, 3, 4};
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(1, feed(&fx, f, recover, 7U, &last));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, last);
}

static void test_rx_NewTransferId_ReplacesAnUnfinishedTransfer(void)
{
    rx_fixture_t fx;
    rx_setup(&fx, 1U);
    imuq_can_frame_t a[8];
    imuq_can_frame_t b[8];
    (void)solution_frames(a, 42U, 5U);
    (void)solution_frames(b, 42U, 6U);
    imuq_dronecan_rx_transfer_t tr;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &a[0], 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &a[1], 0U, &tr));
    for (int i = 0; i < 4; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &b[i], 0U, &tr));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &a[2], 0U, &tr));
    /* The rejected frame of the old transfer abandoned the new one: restart b. */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &b[4], 0U, &tr));
}

static void test_rx_TwoSources_InterleavedWithTwoSlots_BothComplete(void)
{
    rx_fixture_t fx;
    rx_setup(&fx, 2U);
    imuq_can_frame_t a[8];
    imuq_can_frame_t b[8];
    (void)solution_frames(a, 42U, 5U);
    (void)solution_frames(b, 43U, 5U);
    imuq_dronecan_rx_transfer_t tr;
    int done = 0;
    for (int i = 0; i < 5; i++) {
        done += (imuq_dronecan_rx_accept(&fx.rx, &a[i], 0U, &tr) == IMUQ_OK) ? 1 : 0;
        done += (imuq_dronecan_rx_accept(&fx.rx, &b[i], 0U, &tr) == IMUQ_OK) ? 1 : 0;
    }
    TEST_ASSERT_EQUAL_INT(2, done);
    /* One slot: the second source's start finds it busy. */
    rx_setup(&fx, 1U);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &a[0], 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &b[0], 0U, &tr));
    TEST_ASSERT_EQUAL_UINT(1U, fx.rx.stats.no_slot);
}

static void test_rx_Timeout_AbandonsTheTransfer(void)
{
    rx_fixture_t fx;
    rx_setup(&fx, 1U);
    imuq_can_frame_t f[8];
    (void)solution_frames(f, 42U, 5U);
    imuq_dronecan_rx_transfer_t tr;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f[0], 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING,
                          imuq_dronecan_rx_accept(&fx.rx, &f[1], IMUQ_DRONECAN_TRANSFER_TIMEOUT_US, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE,
                          imuq_dronecan_rx_accept(&fx.rx, &f[2], IMUQ_DRONECAN_TRANSFER_TIMEOUT_US + 1U, &tr));
    TEST_ASSERT_EQUAL_UINT(1U, fx.rx.stats.timeouts);
    /* A repeated transfer ID is accepted again once the timeout has passed. */
    rx_setup(&fx, 1U);
    imuq_can_frame_t st[1];
    size_t n = 0U;
    const imuq_dronecan_node_status_t s = {1U, 0U, 0U, 0U, 0U};
    uint8_t p[8];
    size_t len = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_encode(&s, p, sizeof p, &len));
    frame_msg(IMUQ_DRONECAN_NODE_STATUS_ID, IMUQ_DRONECAN_NODE_STATUS_SIGNATURE, 1U, 16U, p, len, st, 1U, &n);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_rx_accept(&fx.rx, &st[0], 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &st[0], 10U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_rx_accept(&fx.rx, &st[0], 3000000U, &tr));
}

/* ---- node ----------------------------------------------------------------------------------------- */

static void node_setup(imuq_dronecan_node_t *node)
{
    imuq_dronecan_node_config_t c = imuq_dronecan_node_default_config;
    c.unique_id[0] = 0xABU;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_init(node, &c));
}

static void test_node_NodeStatus_EverySecond_WithUptimeAndHealth(void)
{
    imuq_dronecan_node_t node;
    node_setup(&node);
    imuq_can_frame_t f[4];
    size_t n = 0U;
    int sent = 0;
    uint8_t tids[8];
    for (uint64_t t = 5000000U; t <= 8000000U; t += 5000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_step(&node, t, 1U, 0U, f, 4U, &n));
        if (n == 1U) {
            imuq_dronecan_node_status_t s;
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_decode(f[0].data, f[0].len - 1U, &s));
            TEST_ASSERT_EQUAL_UINT((t - 5000000U) / 1000000U, s.uptime_sec);
            TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_OK, s.health);
            TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_MODE_OPERATIONAL, s.mode);
            TEST_ASSERT_EQUAL_HEX(0x1001552AU, f[0].id);
            tids[sent] = (uint8_t)(f[0].data[f[0].len - 1U] & 0x1FU);
            sent++;
        }
    }
    TEST_ASSERT_EQUAL_INT(4, sent); /* t = 5, 6, 7, 8 s */
    for (int i = 0; i < sent; i++) {
        TEST_ASSERT_EQUAL_UINT((unsigned)i, tids[i]);
    }
}

static void test_node_HealthFromFlags_FollowsTheDocumentedMap(void)
{
    uint8_t h = 9U;
    uint8_t m = 9U;
    imuq_dronecan_health_from_flags(0U, 0U, &h, &m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_MODE_INITIALIZATION, m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_OK, h);
    imuq_dronecan_health_from_flags(1U, 0U, &h, &m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_MODE_OPERATIONAL, m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_OK, h);
    imuq_dronecan_health_from_flags(1U | 2U, 0U, &h, &m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_WARNING, h);
    imuq_dronecan_health_from_flags(1U | 8U, 0U, &h, &m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_WARNING, h);
    imuq_dronecan_health_from_flags(1U | 4U, 0U, &h, &m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_OK, h); /* IMU-only is a normal mode */
    imuq_dronecan_health_from_flags(1U, 3U, &h, &m);
    TEST_ASSERT_EQUAL_UINT(IMUQ_DRONECAN_HEALTH_ERROR, h);
    imuq_dronecan_health_from_flags(1U, 3U, NULL, NULL); /* outputs optional */
}

static void test_node_GetNodeInfoRequest_IsAnsweredAndDecodes(void)
{
    imuq_dronecan_node_t node;
    node_setup(&node);
    imuq_can_frame_t req;
    memset(&req, 0, sizeof req);
    req.id = dc_vec_node_info_request[0].id;
    req.extended = true;
    req.len = dc_vec_node_info_request[0].len;
    memcpy(req.data, dc_vec_node_info_request[0].data, req.len);
    imuq_can_frame_t f[20];
    size_t n = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_status_step(&node, 1000000U, 1U, 0U, f, 20U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_handle_frame(&node, &req, 4500000U, 1U, 0U, f, 20U, &n));
    TEST_ASSERT_EQUAL_UINT(imuq_dronecan_frame_count(IMUQ_DRONECAN_NODE_INFO_FIXED_LEN + 13U), n);
    /* Reassemble the answer as a client (node 10) would. */
    imuq_dronecan_rx_t rx;
    imuq_dronecan_rx_slot_t slot;
    uint8_t buf[IMUQ_DRONECAN_NODE_INFO_MAX_LEN];
    slot.buf = buf;
    slot.capacity = sizeof buf;
    const imuq_dronecan_rx_type_t ty = {IMUQ_DRONECAN_KIND_RESPONSE, IMUQ_DRONECAN_GET_NODE_INFO_ID,
                                        IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE};
    const imuq_dronecan_rx_config_t c = {&ty, 1U, 10U, &slot, 1U};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_rx_init(&rx, &c));
    imuq_dronecan_rx_transfer_t tr;
    imuq_status_t st = IMUQ_ERR_NULL;
    for (size_t i = 0U; i < n; i++) {
        st = imuq_dronecan_rx_accept(&rx, &f[i], 4500000U, &tr);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, st);
    TEST_ASSERT_EQUAL_UINT(3U, tr.t.transfer_id);  /* the request's */
    TEST_ASSERT_EQUAL_UINT(30U, tr.t.priority);    /* the request's */
    TEST_ASSERT_EQUAL_UINT(10U, tr.t.dest_node_id);
    TEST_ASSERT_EQUAL_UINT(42U, tr.t.source_node_id);
    imuq_dronecan_node_info_t info;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_info_decode(tr.payload, tr.len, &info));
    TEST_ASSERT_EQUAL_UINT(3U, info.status.uptime_sec);
    TEST_ASSERT_EQUAL_UINT(13U, info.name_len);
    TEST_ASSERT_EQUAL_MEMORY("org.imuq.ahrs", info.name, 13U);
    TEST_ASSERT_EQUAL_HEX(0xABU, info.unique_id[0]);
    TEST_ASSERT_EQUAL_UINT(IMUQ_VERSION_MINOR, info.sw_minor);
    TEST_ASSERT_EQUAL_UINT(1U, node.requests_answered);
    /* A request to another node, or another service: no answer. */
    req.id = (req.id & ~0x7F00U) | (43U << 8);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_handle_frame(&node, &req, 5000000U, 1U, 0U, f, 20U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    req.id = (req.id & ~0x00FF7F00U) | (42U << 8) | (2U << 16);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_handle_frame(&node, &req, 5000000U, 1U, 0U, f, 20U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    /* Too little room for the answer. */
    req.id = dc_vec_node_info_request[0].id;
    req.data[0] = 0xC4U; /* next transfer ID */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_handle_frame(&node, &req, 5000000U, 1U, 0U, f, 3U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
}

static void test_node_Publish_AdvancesTransferIdsPerType(void)
{
    imuq_dronecan_node_t node;
    node_setup(&node);
    const imuq_dronecan_solution_t s = vec_solution();
    imuq_can_frame_t f[8];
    size_t n = 0U;
    for (unsigned i = 0U; i < 40U; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_publish_solution(&node, &s, f, 8U, &n));
        TEST_ASSERT_EQUAL_UINT(i % 32U, f[0].data[7] & 0x1FU);
    }
    /* Capacity too small: nothing sent, the transfer ID is kept. */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_publish_solution(&node, &s, f, 4U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_publish_solution(&node, &s, f, 8U, &n));
    TEST_ASSERT_EQUAL_UINT(40U % 32U, f[0].data[7] & 0x1FU);
    const imuq_dronecan_mag2_t m = {1U, {0U, 0U, 0U}};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_publish_mag2(&node, &m, f, 8U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, f[0].data[7] & 0x1FU);
}

int main(void)
{
    imuq_test_begin("test_dronecan");
    RUN_TEST(test_f16_EveryValue_RoundTripsExactly);
    RUN_TEST(test_f16_Boundaries_MatchTheReference);
    RUN_TEST(test_f16_InfAndNaN_GiveTheDocumentedValues);
    RUN_TEST(test_f16_RandomFloats_MatchTheReference);
    RUN_TEST(test_f16FromFixed_MatchesTheReference_AtRandomAndAtLimits);
    RUN_TEST(test_crc16_CheckValue_Is29B1);
    RUN_TEST(test_solution_Frames_EqualTheDronecanPackage);
    RUN_TEST(test_rawImu_Frames_EqualTheDronecanPackage);
    RUN_TEST(test_mag2AndNodeStatus_Frames_EqualTheDronecanPackage);
    RUN_TEST(test_nodeInfo_Frames_EqualTheDronecanPackage);
    RUN_TEST(test_solution_RandomAndExtreme_RoundTrip);
    RUN_TEST(test_solution_DecodesCovariancesFromOtherSenders);
    RUN_TEST(test_nodeInfo_RandomNamesAndCertificates_RoundTrip);
    RUN_TEST(test_rawImuMag2Status_RoundTrip);
    RUN_TEST(test_fromF32_NonFiniteAndSaturation_AreReported);
    RUN_TEST(test_rx_InOrder_Completes_AndStatusIsPendingBefore);
    RUN_TEST(test_rx_LostRepeatedOutOfOrder_AreRejectedAndCounted);
    RUN_TEST(test_rx_NewTransferId_ReplacesAnUnfinishedTransfer);
    RUN_TEST(test_rx_TwoSources_InterleavedWithTwoSlots_BothComplete);
    RUN_TEST(test_rx_Timeout_AbandonsTheTransfer);
    RUN_TEST(test_node_NodeStatus_EverySecond_WithUptimeAndHealth);
    RUN_TEST(test_node_HealthFromFlags_FollowsTheDocumentedMap);
    RUN_TEST(test_node_GetNodeInfoRequest_IsAnsweredAndDecodes);
    RUN_TEST(test_node_Publish_AdvancesTransferIdsPerType);
    return imuq_test_end();
}
