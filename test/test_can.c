/* The CAN message codec: CRCs against the AUTOSAR check values, byte layout against frames
 * encoded by cantools from docs/imuq.dbc (test/ref/can_vectors.h, made by
 * test/gen/gen_can_vectors.py), round trips at the limits of every signal, saturation,
 * non-finite input, every single-bit error of every protected payload, counter wrap and loss
 * counting, bad lengths, unknown identifiers and the transmit scheduler. Library only: it
 * runs on every target of `make target-test`; the host-side value lines and receiver
 * statistics (host_sim/can_values.c) are tested by test_host_can_values. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "imuq/can.h"
#include "imuq_test.h"
#include "ref/can_vectors.h"

void setUp(void) {}
void tearDown(void) {}

#define PI_D 3.14159265358979323846
#define DEG(rad) ((double)(rad) * 180.0 / PI_D)
#define RAD(deg) ((float)((deg) * PI_D / 180.0))

static const uint8_t check_input[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

static imuq_can_addr_t addr_node(uint8_t node)
{
    imuq_can_addr_t a;
    a.base_id = IMUQ_CAN_DEFAULT_BASE_ID;
    a.extended = false;
    a.node_id = node;
    return a;
}

static imuq_can_rx_t fresh_rx(void)
{
    imuq_can_rx_t rx;
    const imuq_can_rx_config_t cfg = imuq_can_rx_default_config;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &cfg));
    return rx;
}

/* Encodes v as msg of node 0 with counter 0 and decodes it with a fresh receiver. */
static imuq_status_t round_trip(imuq_can_msg_t msg, const imuq_can_values_t *v,
                                imuq_can_values_t *out, imuq_can_rx_result_t *res,
                                imuq_status_t *enc_status)
{
    const imuq_can_addr_t a = addr_node(0U);
    imuq_can_frame_t f;
    imuq_can_rx_t rx = fresh_rx();
    *enc_status = imuq_can_encode(&a, msg, 0U, v, &f);
    *out = imuq_can_values_zero();
    return imuq_can_rx_decode(&rx, &f, out, res);
}

/* ---- checksums --------------------------------------------------------------------------- */

/* AUTOSAR SWS CRC Library, CRC-8 SAE-J1850 and CRC-32P4 example tables. */
typedef struct {
    uint8_t data[9];
    size_t len;
    uint8_t crc8;
    uint32_t crc32;
} crc_vector_t;

static const crc_vector_t crc_vectors[] = {
    {{0x00, 0x00, 0x00, 0x00}, 4, 0x59, 0x6FB32240UL},
    {{0xF2, 0x01, 0x83}, 3, 0x37, 0x4F721A25UL},
    {{0x0F, 0xAA, 0x00, 0x55}, 4, 0x79, 0x20662DF8UL},
    {{0x00, 0xFF, 0x55, 0x11}, 4, 0xB8, 0x9BD7996EUL},
    {{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}, 9, 0xCB, 0xA65A343DUL},
    {{0x92, 0x6B, 0x55}, 3, 0x8C, 0xEE688A78UL},
    {{0xFF, 0xFF, 0xFF, 0xFF}, 4, 0x74, 0xFFFFFFFFUL},
};

static void test_crc8_CheckValueAndAutosarVectors_Match(void)
{
    TEST_ASSERT_EQUAL_HEX(0x4BU, imuq_crc8_sae_j1850(check_input, sizeof check_input));
    for (size_t i = 0; i < sizeof crc_vectors / sizeof crc_vectors[0]; i++) {
        TEST_ASSERT_EQUAL_HEX(crc_vectors[i].crc8,
                              imuq_crc8_sae_j1850(crc_vectors[i].data, crc_vectors[i].len));
    }
    TEST_ASSERT_EQUAL_HEX(0x00U, imuq_crc8_sae_j1850(NULL, 0U));
}

static void test_crc32_CheckValueAndAutosarVectors_Match(void)
{
    TEST_ASSERT_EQUAL_HEX(0x1697D06AUL, imuq_crc32_autosar(check_input, sizeof check_input));
    for (size_t i = 0; i < sizeof crc_vectors / sizeof crc_vectors[0]; i++) {
        TEST_ASSERT_EQUAL_HEX(crc_vectors[i].crc32,
                              imuq_crc32_autosar(crc_vectors[i].data, crc_vectors[i].len));
    }
    TEST_ASSERT_EQUAL_HEX(0x00000000UL, imuq_crc32_autosar(NULL, 0U));
}

/* ---- message set basics ------------------------------------------------------------------ */

static void test_ids_FollowBasePlusMessagePlusNode(void)
{
    TEST_ASSERT_EQUAL_HEX(0x100U, imuq_can_id(0x100U, IMUQ_CAN_MSG_QUAT, 0U));
    TEST_ASSERT_EQUAL_HEX(0x113U, imuq_can_id(0x100U, IMUQ_CAN_MSG_EULER, 3U));
    TEST_ASSERT_EQUAL_HEX(0x15FU, imuq_can_id(0x100U, IMUQ_CAN_MSG_FD_STATE, 15U));
    TEST_ASSERT_EQUAL_HEX(0x18FF0042UL, imuq_can_id(0x18FF0000UL, IMUQ_CAN_MSG_STATUS, 2U));
    TEST_ASSERT_EQUAL_HEX(0x5100U, imuq_can_data_id(IMUQ_CAN_MSG_EULER, 0U));
    TEST_ASSERT_EQUAL_HEX(0x550FU, imuq_can_data_id(IMUQ_CAN_MSG_FD_STATE, 15U));
    TEST_ASSERT_EQUAL_UINT(8U, imuq_can_msg_len(IMUQ_CAN_MSG_STATUS));
    TEST_ASSERT_EQUAL_UINT(64U, imuq_can_msg_len(IMUQ_CAN_MSG_FD_STATE));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_can_msg_len(IMUQ_CAN_MSG_COUNT));
    TEST_ASSERT_TRUE(strcmp(imuq_can_msg_name(IMUQ_CAN_MSG_FD_STATE), "IMUQ_FD_STATE") == 0);
    TEST_ASSERT_TRUE(strcmp(imuq_can_msg_name(IMUQ_CAN_MSG_QUAT), "IMUQ_QUAT") == 0);
    TEST_ASSERT_TRUE(strcmp(imuq_can_msg_name(IMUQ_CAN_MSG_COUNT), "?") == 0);
}

/* ---- byte layout pinned by the DBC ------------------------------------------------------- */

static void test_encode_MatchesDbcVectorsByteForByte(void)
{
    for (size_t i = 0; i < CAN_VECTOR_COUNT; i++) {
        const can_vector_t *vec = &can_vectors[i];
        const imuq_can_addr_t a = addr_node(vec->node);
        imuq_can_frame_t f;
        memset(&f, 0xA5, sizeof f);
        const imuq_status_t s = imuq_can_encode(&a, vec->msg, vec->counter, &vec->values, &f);
        if (s != IMUQ_OK) {
            imuq_test_printf("vector %u: %s\n", (unsigned)i, vec->what);
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, s);
        TEST_ASSERT_EQUAL_HEX(vec->id, f.id);
        TEST_ASSERT_EQUAL_UINT(vec->len, f.len);
        TEST_ASSERT_FALSE(f.extended);
        TEST_ASSERT_EQUAL_INT(vec->msg == IMUQ_CAN_MSG_FD_STATE, f.fd);
        if (memcmp(vec->data, f.data, sizeof f.data) != 0) {
            imuq_test_printf("vector %u: %s\n", (unsigned)i, vec->what);
        }
        TEST_ASSERT_EQUAL_MEMORY(vec->data, f.data, sizeof f.data); /* bytes past len are 0 */
    }
}

static void assert_values_equal(imuq_can_msg_t msg, const imuq_can_values_t *e,
                                const imuq_can_values_t *a, const imuq_can_rx_result_t *r)
{
    switch (msg) {
    case IMUQ_CAN_MSG_QUAT:
        TEST_ASSERT_FLOAT_WITHIN(1e-7, e->quat.w, r->quat_wire.w);
        TEST_ASSERT_FLOAT_WITHIN(1e-7, e->quat.x, r->quat_wire.x);
        TEST_ASSERT_FLOAT_WITHIN(1e-7, e->quat.y, r->quat_wire.y);
        TEST_ASSERT_FLOAT_WITHIN(1e-7, e->quat.z, r->quat_wire.z);
        TEST_ASSERT_QUAT_WITHIN(1e-6, r->quat_wire, a->quat);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 1.0, sqrt((double)a->quat.w * (double)a->quat.w +
                                                 (double)a->quat.x * (double)a->quat.x +
                                                 (double)a->quat.y * (double)a->quat.y +
                                                 (double)a->quat.z * (double)a->quat.z));
        break;
    case IMUQ_CAN_MSG_EULER:
        TEST_ASSERT_FLOAT_WITHIN(1e-3, DEG(e->euler.roll), DEG(a->euler.roll));
        TEST_ASSERT_FLOAT_WITHIN(1e-3, DEG(e->euler.pitch), DEG(a->euler.pitch));
        TEST_ASSERT_FLOAT_WITHIN(1e-3, DEG(e->euler.yaw), DEG(a->euler.yaw));
        break;
    case IMUQ_CAN_MSG_GYRO:
        TEST_ASSERT_FLOAT_WITHIN(1e-5, e->gyr_rad_s.x, a->gyr_rad_s.x);
        TEST_ASSERT_FLOAT_WITHIN(1e-5, e->gyr_rad_s.y, a->gyr_rad_s.y);
        TEST_ASSERT_FLOAT_WITHIN(1e-5, e->gyr_rad_s.z, a->gyr_rad_s.z);
        break;
    case IMUQ_CAN_MSG_ACCEL:
        TEST_ASSERT_FLOAT_WITHIN(1e-4, e->acc_m_s2.x, a->acc_m_s2.x);
        TEST_ASSERT_FLOAT_WITHIN(1e-4, e->acc_m_s2.y, a->acc_m_s2.y);
        TEST_ASSERT_FLOAT_WITHIN(1e-4, e->acc_m_s2.z, a->acc_m_s2.z);
        break;
    case IMUQ_CAN_MSG_STATUS:
        TEST_ASSERT_EQUAL_HEX(e->flags, a->flags);
        TEST_ASSERT_EQUAL_UINT(e->rejected_samples, a->rejected_samples);
        TEST_ASSERT_EQUAL_UINT(e->errors, a->errors);
        TEST_ASSERT_EQUAL_UINT(e->sample_count, a->sample_count);
        break;
    case IMUQ_CAN_MSG_FD_STATE:
    default:
        /* floats travel bit-exactly; only the quaternion is renormalised */
        TEST_ASSERT_TRUE(memcmp(&e->quat, &r->quat_wire, sizeof e->quat) == 0);
        TEST_ASSERT_QUAT_WITHIN(1e-6, e->quat, a->quat);
        TEST_ASSERT_TRUE(memcmp(&e->euler, &a->euler, sizeof e->euler) == 0);
        TEST_ASSERT_TRUE(memcmp(&e->gyr_rad_s, &a->gyr_rad_s, sizeof e->gyr_rad_s) == 0);
        TEST_ASSERT_TRUE(memcmp(&e->acc_m_s2, &a->acc_m_s2, sizeof e->acc_m_s2) == 0);
        TEST_ASSERT_EQUAL_HEX(e->flags, a->flags);
        TEST_ASSERT_EQUAL_HEX(e->timestamp_us, a->timestamp_us);
        break;
    }
}

static void test_decode_DbcVectors_GiveTheirValues(void)
{
    for (size_t i = 0; i < CAN_VECTOR_COUNT; i++) {
        const can_vector_t *vec = &can_vectors[i];
        imuq_can_rx_t rx = fresh_rx();
        imuq_can_frame_t f;
        memset(&f, 0, sizeof f);
        f.id = vec->id;
        f.len = vec->len;
        f.fd = (vec->msg == IMUQ_CAN_MSG_FD_STATE);
        memcpy(f.data, vec->data, sizeof f.data);
        imuq_can_values_t v = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &v, &r));
        TEST_ASSERT_EQUAL_INT(vec->msg, r.msg);
        TEST_ASSERT_EQUAL_UINT(vec->node, r.node_id);
        TEST_ASSERT_EQUAL_UINT(vec->msg == IMUQ_CAN_MSG_QUAT ? 0U : vec->counter, r.counter);
        assert_values_equal(vec->msg, &vec->values, &v, &r);
    }
}

static void test_decode_BytesPastLen_AreIgnored(void)
{
    for (size_t i = 0; i < CAN_VECTOR_COUNT; i++) {
        const can_vector_t *vec = &can_vectors[i];
        if (vec->len == IMUQ_CAN_MAX_DLEN) {
            continue;
        }
        imuq_can_rx_t rx = fresh_rx();
        imuq_can_frame_t f;
        memset(&f, 0xFF, sizeof f); /* garbage past len */
        f.id = vec->id;
        f.len = vec->len;
        f.fd = false;
        f.extended = false;
        memcpy(f.data, vec->data, vec->len);
        imuq_can_values_t v = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &v, &r));
        assert_values_equal(vec->msg, &vec->values, &v, &r);
    }
}

/* ---- round trips at the limits ----------------------------------------------------------- */

static void test_roundTrip_QuatAtLimits_IsExactOnTheWire(void)
{
    const float lim = 32767.0f / 16384.0f;
    const float cases[][4] = {{lim, -lim, lim, -lim},  {-lim, lim, 0.0f, 0.0f},
                              {1.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, -1.0f},
                              {0.5f, -0.5f, 0.5f, -0.5f}, {1.0f / 16384.0f, 0.0f, 0.0f, 0.0f}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        imuq_can_values_t v = imuq_can_values_zero();
        v.quat.w = cases[i][0];
        v.quat.x = cases[i][1];
        v.quat.y = cases[i][2];
        v.quat.z = cases[i][3];
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_status_t es;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_QUAT, &v, &out, &r, &es));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
        assert_values_equal(IMUQ_CAN_MSG_QUAT, &v, &out, &r);
    }
}

static void test_roundTrip_QuatRandomUnit_WithinHalfLsbAndRenormalised(void)
{
    uint32_t seed = 12345U;
    for (int i = 0; i < 2000; i++) {
        float c[4];
        double n2 = 0.0;
        for (int k = 0; k < 4; k++) {
            seed = seed * 1664525U + 1013904223U;
            c[k] = (float)((double)(seed >> 8) / 8388608.0 - 1.0);
            n2 += (double)c[k] * (double)c[k];
        }
        if (n2 < 1e-3) {
            continue;
        }
        const float inv = (float)(1.0 / sqrt(n2));
        imuq_can_values_t v = imuq_can_values_zero();
        v.quat.w = c[0] * inv;
        v.quat.x = c[1] * inv;
        v.quat.y = c[2] * inv;
        v.quat.z = c[3] * inv;
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_status_t es;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_QUAT, &v, &out, &r, &es));
        const double half_lsb = 0.5 / 16384.0 + 1e-9;
        TEST_ASSERT_FLOAT_WITHIN(half_lsb, v.quat.w, r.quat_wire.w);
        TEST_ASSERT_FLOAT_WITHIN(half_lsb, v.quat.x, r.quat_wire.x);
        TEST_ASSERT_FLOAT_WITHIN(half_lsb, v.quat.y, r.quat_wire.y);
        TEST_ASSERT_FLOAT_WITHIN(half_lsb, v.quat.z, r.quat_wire.z);
        TEST_ASSERT_QUAT_WITHIN(2.0 / 16384.0, v.quat, out.quat); /* ~0.007 deg */
    }
}

static void test_roundTrip_EulerAtLimits(void)
{
    const double cdeg[] = {32767.0, -32767.0, 0.0, 1.0, -1.0, 18000.0, -18000.0, 9000.0, 12345.0};
    for (size_t i = 0; i < sizeof cdeg / sizeof cdeg[0]; i++) {
        imuq_can_values_t v = imuq_can_values_zero();
        v.euler.roll = RAD(cdeg[i] / 100.0);
        v.euler.pitch = RAD(-cdeg[i] / 100.0);
        v.euler.yaw = RAD(cdeg[(i + 1U) % (sizeof cdeg / sizeof cdeg[0])] / 100.0);
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_status_t es;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_EULER, &v, &out, &r, &es));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
        assert_values_equal(IMUQ_CAN_MSG_EULER, &v, &out, &r);
    }
}

static void test_roundTrip_GyroAndAccelAtLimits(void)
{
    const float raw[] = {32767.0f, -32767.0f, 0.0f, 1.0f, -1.0f, 12345.0f};
    for (size_t i = 0; i < sizeof raw / sizeof raw[0]; i++) {
        const size_t j = (i + 1U) % (sizeof raw / sizeof raw[0]);
        imuq_can_values_t v = imuq_can_values_zero();
        v.gyr_rad_s.x = raw[i] * 0.001f;
        v.gyr_rad_s.y = -raw[i] * 0.001f;
        v.gyr_rad_s.z = raw[j] * 0.001f;
        v.acc_m_s2.x = raw[i] * 0.01f;
        v.acc_m_s2.y = -raw[i] * 0.01f;
        v.acc_m_s2.z = raw[j] * 0.01f;
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_status_t es;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_GYRO, &v, &out, &r, &es));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
        assert_values_equal(IMUQ_CAN_MSG_GYRO, &v, &out, &r);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_ACCEL, &v, &out, &r, &es));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
        assert_values_equal(IMUQ_CAN_MSG_ACCEL, &v, &out, &r);
    }
}

static void test_roundTrip_StatusAtLimits(void)
{
    const uint32_t flags[] = {0U, 0xFFFFU, 0x8001U};
    const uint32_t counts[] = {0U, 255U, 1U};
    const uint32_t samples[] = {0U, 65535U, 32768U};
    for (size_t i = 0; i < 3U; i++) {
        imuq_can_values_t v = imuq_can_values_zero();
        v.flags = flags[i];
        v.rejected_samples = counts[i];
        v.errors = counts[(i + 1U) % 3U];
        v.sample_count = samples[i];
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_status_t es;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_STATUS, &v, &out, &r, &es));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
        assert_values_equal(IMUQ_CAN_MSG_STATUS, &v, &out, &r);
    }
}

static void test_roundTrip_FdState_IsBitExact(void)
{
    imuq_can_values_t v = imuq_can_values_zero();
    v.quat.w = 0.7071068f;
    v.quat.x = -0.7071068f;
    v.euler.roll = 3.1415927f;
    v.euler.pitch = -1.5707964f;
    v.euler.yaw = -3.1415927f;
    v.gyr_rad_s.x = 3.4028235e38f; /* FLT_MAX */
    v.gyr_rad_s.y = -1.17549435e-38f; /* -FLT_MIN */
    v.gyr_rad_s.z = 1.4e-45f;         /* smallest subnormal */
    v.acc_m_s2.x = -9.80665f;
    v.acc_m_s2.y = 0.0f;
    v.acc_m_s2.z = 1234.5f;
    v.flags = 0xFFFFU;
    v.timestamp_us = 0xFFFFFFFFUL;
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_status_t es;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_FD_STATE, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
    assert_values_equal(IMUQ_CAN_MSG_FD_STATE, &v, &out, &r);
}

/* ---- saturation, rounding, non-finite input ---------------------------------------------- */

static void test_encode_OutOfRange_SaturatesAndSaysSo(void)
{
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_status_t es;

    v.quat.w = 3.0f;
    v.quat.x = -2.0f; /* -32768 LSB: outside the symmetric range */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_QUAT, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, es);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, 32767.0 / 16384.0, r.quat_wire.w);
    TEST_ASSERT_FLOAT_WITHIN(1e-9, -32767.0 / 16384.0, r.quat_wire.x);

    v.euler.roll = RAD(400.0);
    v.euler.pitch = RAD(-1000.0);
    v.euler.yaw = RAD(327.67);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_EULER, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, es);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 327.67, DEG(out.euler.roll));
    TEST_ASSERT_FLOAT_WITHIN(1e-3, -327.67, DEG(out.euler.pitch));
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 327.67, DEG(out.euler.yaw));

    v.gyr_rad_s.x = 100.0f;
    v.gyr_rad_s.y = -32.7676f;
    v.gyr_rad_s.z = 1e30f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_GYRO, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, es);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 32.767, out.gyr_rad_s.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, -32.767, out.gyr_rad_s.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-5, 32.767, out.gyr_rad_s.z);

    v.acc_m_s2.x = -1000.0f;
    v.acc_m_s2.y = 327.68f;
    v.acc_m_s2.z = 9.81f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_ACCEL, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, es);
    TEST_ASSERT_FLOAT_WITHIN(1e-4, -327.67, out.acc_m_s2.x);
    TEST_ASSERT_FLOAT_WITHIN(1e-4, 327.67, out.acc_m_s2.y);
    TEST_ASSERT_FLOAT_WITHIN(1e-4, 9.81, out.acc_m_s2.z);

    v.rejected_samples = 1000U;
    v.errors = 0xFFFFFFFFUL;
    v.flags = 0x12345U;         /* cut to 16 bits: not a saturation */
    v.sample_count = 0x12345U;  /* modulo 65536 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_STATUS, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, es);
    TEST_ASSERT_EQUAL_UINT(255U, out.rejected_samples);
    TEST_ASSERT_EQUAL_UINT(255U, out.errors);
    TEST_ASSERT_EQUAL_HEX(0x2345U, out.flags);
    TEST_ASSERT_EQUAL_HEX(0x2345U, out.sample_count);

    v = imuq_can_values_zero();
    v.flags = 0x12345U;
    v.sample_count = 0x12345U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_STATUS, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
}

static void test_encode_Rounding_IsToNearestTiesAwayFromZero(void)
{
    const imuq_can_addr_t a = addr_node(0U);
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t f;
    v.acc_m_s2.x = 0.015f;   /* 1.5 LSB (slightly less in float) */
    v.acc_m_s2.y = -0.025f;  /* -2.5 LSB */
    v.acc_m_s2.z = 0.0149f;  /* 1.49 LSB */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_ACCEL, 0U, &v, &f));
    /* float(0.015) * 100 is within rounding of 1.5: accept 1 or 2 there; the others are clear.
     * Exact ties are checked on the quaternion below (powers of two). */
    const int16_t x = (int16_t)(f.data[2] | (f.data[3] << 8));
    TEST_ASSERT_TRUE(x == 1 || x == 2);
    TEST_ASSERT_EQUAL_HEX(0xFD, f.data[4]); /* -3 */
    TEST_ASSERT_EQUAL_HEX(0xFF, f.data[5]);
    TEST_ASSERT_EQUAL_HEX(0x01, f.data[6]);
    TEST_ASSERT_EQUAL_HEX(0x00, f.data[7]);
    v.quat.w = 0.5f / 16384.0f;   /* exactly 0.5 LSB -> 1 */
    v.quat.x = -1.5f / 16384.0f;  /* exactly -1.5 LSB -> -2 */
    v.quat.y = 0.49f / 16384.0f;  /* -> 0 */
    v.quat.z = -0.49f / 16384.0f; /* -> 0 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    const uint8_t expect[8] = {0x01, 0x00, 0xFE, 0xFF, 0x00, 0x00, 0x00, 0x00};
    TEST_ASSERT_EQUAL_MEMORY(expect, f.data, 8U);
}

static void test_encode_NonFinite_SendsZeroOrIdentityAndReportsIt(void)
{
    const float nan = (float)NAN;
    const float inf = (float)INFINITY;
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_status_t es;

    v.quat.x = nan;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_QUAT, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, es);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, r.quat_wire.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, r.quat_wire.x);

    v = imuq_can_values_zero();
    v.euler.roll = nan;
    v.euler.pitch = RAD(1000.0); /* saturation too: not-finite wins */
    v.euler.yaw = RAD(10.0);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_EULER, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, es);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.euler.roll);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 327.67, DEG(out.euler.pitch));
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 10.0, DEG(out.euler.yaw));

    v = imuq_can_values_zero();
    v.gyr_rad_s.y = -inf;
    v.acc_m_s2.z = inf;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_GYRO, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, es);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.gyr_rad_s.y);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_ACCEL, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, es);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.acc_m_s2.z);

    v.quat.z = inf;
    v.euler.yaw = nan;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_FD_STATE, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, es);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.quat.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.quat.z);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.euler.yaw);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.gyr_rad_s.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.acc_m_s2.z);
}

static void test_encode_BadArguments_AreRejected(void)
{
    imuq_can_addr_t a = addr_node(0U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t f;
    memset(&f, 0x5A, sizeof f);
    const imuq_can_frame_t before = f;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(NULL, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, NULL, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_COUNT, 0U, &v, &f));
    a.node_id = 16U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    a.node_id = 0U;
    a.base_id = 0x7F0U; /* QUAT 0x7F0 fits, EULER 0x800 does not */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 0U, &v, &f));
    TEST_ASSERT_EQUAL_MEMORY(&before, &f, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x7F0U, f.id);
    a.extended = true; /* 0x800 is a fine 29-bit ID */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 0U, &v, &f));
    TEST_ASSERT_TRUE(f.extended);
    TEST_ASSERT_EQUAL_HEX(0x800U, f.id);
}

/* ---- E2E: every single-bit error is detected --------------------------------------------- */

static void test_decode_EverySingleBitFlip_OfEveryProtectedPayload_IsDetected(void)
{
    const imuq_can_msg_t protected_msgs[] = {IMUQ_CAN_MSG_EULER, IMUQ_CAN_MSG_GYRO,
                                             IMUQ_CAN_MSG_ACCEL, IMUQ_CAN_MSG_STATUS,
                                             IMUQ_CAN_MSG_FD_STATE};
    unsigned flips = 0U;
    for (size_t i = 0; i < CAN_VECTOR_COUNT; i++) {
        const can_vector_t *vec = &can_vectors[i];
        bool is_protected = false;
        for (size_t k = 0; k < sizeof protected_msgs / sizeof protected_msgs[0]; k++) {
            is_protected = is_protected || (vec->msg == protected_msgs[k]);
        }
        if (!is_protected) {
            continue;
        }
        const imuq_can_addr_t a = addr_node(vec->node);
        imuq_can_frame_t good;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, vec->msg, vec->counter, &vec->values, &good));
        for (unsigned bit = 0U; bit < 8U * good.len; bit++) {
            imuq_can_frame_t bad = good;
            bad.data[bit / 8U] = (uint8_t)(bad.data[bit / 8U] ^ (1U << (bit % 8U)));
            imuq_can_rx_t rx = fresh_rx();
            imuq_can_values_t v = imuq_can_values_zero();
            const imuq_can_values_t v_before = v;
            imuq_can_rx_result_t r;
            const imuq_status_t s = imuq_can_rx_decode(&rx, &bad, &v, &r);
            if (s != IMUQ_ERR_CRC) {
                imuq_test_printf("%s: bit %u not detected\n", vec->what, bit);
            }
            TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CRC, s);
            TEST_ASSERT_EQUAL_MEMORY(&v_before, &v, sizeof v); /* values untouched */
            TEST_ASSERT_EQUAL_UINT(0U, rx.seen[vec->msg]);     /* counter state untouched */
            flips++;
        }
    }
    /* 9 classic vectors (EULER 3, GYRO 2, ACCEL 2, STATUS 2) x 64 bits + 2 FD x 512 bits */
    TEST_ASSERT_EQUAL_UINT(9U * 64U + 2U * 512U, flips);
}

static void test_decode_FrameUnderAnotherProtectedId_FailsCrc(void)
{
    /* a protected frame sent under any other identifier of the same format (another message
     * or another node) must not pass: the data ID in the CRC tells them apart */
    for (size_t i = 0; i < CAN_VECTOR_COUNT; i++) {
        const can_vector_t *vec = &can_vectors[i];
        if (vec->msg == IMUQ_CAN_MSG_QUAT) {
            continue;
        }
        const imuq_can_addr_t a = addr_node(vec->node);
        imuq_can_frame_t f;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, vec->msg, vec->counter, &vec->values, &f));
        for (uint32_t off = 0x10U; off < IMUQ_CAN_ID_SPAN; off++) {
            imuq_can_frame_t g = f;
            g.id = IMUQ_CAN_DEFAULT_BASE_ID + off;
            if (g.id == f.id) {
                continue;
            }
            imuq_can_rx_t rx = fresh_rx();
            imuq_can_values_t v = imuq_can_values_zero();
            imuq_can_rx_result_t r;
            const imuq_status_t s = imuq_can_rx_decode(&rx, &g, &v, &r);
            const bool same_format = ((off >> 4) == IMUQ_CAN_MSG_FD_STATE) == f.fd;
            TEST_ASSERT_EQUAL_INT(same_format ? IMUQ_ERR_CRC : IMUQ_ERR_LENGTH, s);
        }
    }
}

/* ---- counters ---------------------------------------------------------------------------- */

static void test_counter_WrapsWithoutError_AndLossIsCounted(void)
{
    const imuq_can_addr_t a = addr_node(4U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_frame_t f;
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    /* 40 consecutive frames: counter 0..15, 0..15, 0..7 */
    for (uint32_t k = 0U; k < 40U; k++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, (uint8_t)k, &v, &f));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_EQUAL_UINT(k % 16U, r.counter);
        TEST_ASSERT_EQUAL_UINT(0U, r.lost);
    }
    /* last was 39 (7). Skip 3 (8, 9, 10), send 11 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 11U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(3U, r.lost);
    TEST_ASSERT_FALSE(r.repeated);
    /* next in sequence is fine again */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 12U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
    /* loss across the wrap: 12 -> 2 loses 13, 14, 15, 0, 1 */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 2U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(5U, r.lost);
    /* repeated frame */
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(0U, r.lost);
    TEST_ASSERT_TRUE(r.repeated);
    /* 15 lost is the most a 4-bit counter can tell: 2 -> 2 + 16 would look repeated */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 1U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(14U, r.lost);
}

static void test_counter_SequenceError_StillDeliversValues(void)
{
    const imuq_can_addr_t a = addr_node(0U);
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_frame_t f;
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_ACCEL, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
    v.acc_m_s2.z = 9.81f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_ACCEL, 5U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(4U, r.lost);
    TEST_ASSERT_FLOAT_WITHIN(1e-4, 9.81, out.acc_m_s2.z);
}

static void test_counter_FdCounter_Wraps256_AndCountsLoss(void)
{
    const imuq_can_addr_t a = addr_node(1U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_frame_t f;
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    for (uint32_t k = 250U; k < 262U; k++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, (uint8_t)(k & 0xFFU), &v, &f));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
    }
    /* last 261 -> 5; send 105: 99 lost */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, 105U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(99U, r.lost);
}

static void test_counter_NodesAndMessages_AreTrackedSeparately(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_frame_t f;
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    for (uint8_t k = 0U; k < 20U; k++) {
        for (uint8_t node = 0U; node < 16U; node += 5U) {
            const imuq_can_addr_t a = addr_node(node);
            /* each node starts at its own counter */
            const uint8_t c = (uint8_t)(k + node);
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, c, &v, &f));
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
            TEST_ASSERT_EQUAL_UINT(node, r.node_id);
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_STATUS, (uint8_t)(3U * k), &v, &f));
            const imuq_status_t s = imuq_can_rx_decode(&rx, &f, &out, &r);
            /* status counter jumps by 3 each time: 2 lost, except for the first frame */
            TEST_ASSERT_EQUAL_INT(k == 0U ? IMUQ_OK : IMUQ_INFO_SEQUENCE, s);
            TEST_ASSERT_EQUAL_UINT(k == 0U ? 0U : 2U, r.lost);
        }
    }
}

/* ---- length and identifier checks -------------------------------------------------------- */

static void test_decode_BadLengthOrFormat_IsRejected(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_COUNT; m++) {
        const imuq_can_addr_t a = addr_node(2U);
        imuq_can_frame_t good;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, (imuq_can_msg_t)m, 0U, &v, &good));
        const uint8_t lens[] = {0U, 1U, 7U, 9U, 12U, 48U, 63U, 64U, 65U, 255U, 8U};
        for (size_t i = 0; i < sizeof lens / sizeof lens[0]; i++) {
            for (int fd = 0; fd < 2; fd++) {
                imuq_can_frame_t f = good;
                f.len = lens[i];
                f.fd = fd != 0;
                if (f.len == good.len && f.fd == good.fd) {
                    continue;
                }
                imuq_can_rx_t rx = fresh_rx();
                imuq_can_values_t out = imuq_can_values_zero();
                const imuq_can_values_t before = out;
                imuq_can_rx_result_t r;
                TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_can_rx_decode(&rx, &f, &out, &r));
                TEST_ASSERT_EQUAL_INT(m, r.msg);
                TEST_ASSERT_EQUAL_MEMORY(&before, &out, sizeof out);
            }
        }
    }
}

static void test_decode_UnknownId_IsRejected(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    const imuq_can_addr_t a = addr_node(0U);
    imuq_can_frame_t good;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 0U, &v, &good));
    const uint32_t ids[] = {0x000U, 0x0FFU, 0x160U, 0x7FFU, 0x1120U};
    for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++) {
        imuq_can_frame_t f = good;
        f.id = ids[i];
        imuq_can_rx_t rx = fresh_rx();
        imuq_can_values_t out = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_can_rx_decode(&rx, &f, &out, &r));
    }
    /* the right number in the other format */
    imuq_can_frame_t f = good;
    f.extended = true;
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_can_rx_decode(&rx, &f, &out, &r));
    /* a node outside the mask */
    imuq_can_rx_config_t cfg = imuq_can_rx_default_config;
    cfg.node_mask = 0xFFFEU;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_can_rx_decode(&rx, &good, &out, &r));
    cfg.node_mask = 0x0001U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &good, &out, &r));
}

static void test_decode_ExtendedIds_RoundTrip(void)
{
    imuq_can_tx_config_t tc = imuq_can_tx_default_config;
    tc.addr.base_id = 0x18FF0000UL;
    tc.addr.extended = true;
    tc.addr.node_id = 9U;
    tc.divider[IMUQ_CAN_MSG_FD_STATE] = 1U;
    imuq_can_tx_t tx;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, &tc));
    imuq_can_rx_config_t rc = imuq_can_rx_default_config;
    rc.base_id = 0x18FF0000UL;
    rc.extended = true;
    imuq_can_rx_t rx;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &rc));
    imuq_can_values_t v = imuq_can_values_zero();
    v.euler.yaw = RAD(-45.0);
    imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
    size_t n = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&tx, &v, frames, IMUQ_CAN_MSG_COUNT, &n));
    TEST_ASSERT_EQUAL_UINT(6U, n);
    for (size_t i = 0; i < n; i++) {
        TEST_ASSERT_TRUE(frames[i].extended);
        TEST_ASSERT_EQUAL_HEX(0x18FF0009UL + 0x10U * i, frames[i].id);
        imuq_can_values_t out = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &frames[i], &out, &r));
        TEST_ASSERT_EQUAL_UINT(9U, r.node_id);
        if (r.msg == IMUQ_CAN_MSG_EULER) {
            TEST_ASSERT_FLOAT_WITHIN(1e-3, -45.0, DEG(out.euler.yaw));
        }
    }
}

static void test_decode_ZeroQuaternion_GivesIdentityAndDegenerate(void)
{
    imuq_can_values_t v = imuq_can_values_zero();
    v.quat.w = 0.0f;
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_status_t es;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, round_trip(IMUQ_CAN_MSG_QUAT, &v, &out, &r, &es));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.quat.w);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, round_trip(IMUQ_CAN_MSG_FD_STATE, &v, &out, &r, &es));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.quat.w);
}

static void test_decode_FdQuaternionOfExtremeScale_IsRenormalised(void)
{
    /* the norm of (1e30, 0, 0, -1e30) overflows float, that of 1e-40 (subnormal) underflows:
     * both still give the unit quaternion of their direction */
    const float scales[] = {1e30f, 3.4e38f, 1e-40f, 1.4e-45f, 1.0f};
    for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
        imuq_can_values_t v = imuq_can_values_zero();
        v.quat.w = scales[i];
        v.quat.x = 0.0f;
        v.quat.y = 0.0f;
        v.quat.z = -scales[i];
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_status_t es;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, round_trip(IMUQ_CAN_MSG_FD_STATE, &v, &out, &r, &es));
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, es);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.70710678, out.quat.w);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, -0.70710678, out.quat.z);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.quat.x);
    }
}

static void test_decode_NonFiniteFdFloat_GivesZeroAndNotFinite(void)
{
    const imuq_can_addr_t a = addr_node(3U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, 0U, &v, &f));
    /* a NaN in GYRO_Y (bytes 44..47) and +Inf in QX (bytes 16..19), with a valid CRC: a sender
     * that does not follow the encoder's contract */
    f.data[44] = 0x00U;
    f.data[45] = 0x00U;
    f.data[46] = 0xC0U;
    f.data[47] = 0x7FU;
    f.data[16] = 0x00U;
    f.data[17] = 0x00U;
    f.data[18] = 0x80U;
    f.data[19] = 0x7FU;
    const uint16_t did = imuq_can_data_id(IMUQ_CAN_MSG_FD_STATE, 3U);
    uint8_t buf[62];
    buf[0] = (uint8_t)(did & 0xFFU);
    buf[1] = (uint8_t)(did >> 8);
    memcpy(&buf[2], &f.data[4], 60U);
    const uint32_t crc = imuq_crc32_autosar(buf, sizeof buf);
    for (unsigned i = 0U; i < 4U; i++) {
        f.data[i] = (uint8_t)((crc >> (8U * i)) & 0xFFU);
    }
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_values_t out = imuq_can_values_zero();
    out.gyr_rad_s.y = 5.0f;
    imuq_can_rx_result_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.gyr_rad_s.y);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, out.quat.w);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.quat.x);
}

static void test_decode_BadArguments_AreRejected(void)
{
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(NULL, &f, &v, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(&rx, NULL, &v, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(&rx, &f, NULL, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(&rx, &f, &v, NULL));
    imuq_can_rx_config_t cfg = imuq_can_rx_default_config;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_init(NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_init(&rx, NULL));
    cfg.base_id = 0x7A1U; /* 0x7A1 + 0x5F = 0x800 */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_can_rx_init(&rx, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_can_rx_decode(&rx, &f, &v, &r));
    cfg.base_id = 0x7A0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &cfg));
    cfg.extended = true;
    cfg.base_id = 0x1FFFFFA1UL;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_can_rx_init(&rx, &cfg));
    cfg.base_id = 0x1FFFFFA0UL;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &cfg));
}

/* ---- scheduler --------------------------------------------------------------------------- */

static void test_scheduler_DefaultDividers_GiveTheDocumentedRates(void)
{
    const imuq_can_tx_config_t cfg = imuq_can_tx_default_config;
    imuq_can_tx_t tx;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, &cfg));
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_values_t v = imuq_can_values_zero();
    uint32_t per_msg[IMUQ_CAN_MSG_COUNT] = {0};
    for (uint32_t k = 0U; k < 200U; k++) { /* 1 s at 200 Hz */
        imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
        size_t n = 99U;
        v.sample_count = k;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&tx, &v, frames, IMUQ_CAN_MSG_COUNT, &n));
        uint32_t last_id = 0U;
        for (size_t i = 0; i < n; i++) {
            TEST_ASSERT_TRUE(i == 0U || frames[i].id > last_id); /* lowest ID first */
            last_id = frames[i].id;
            imuq_can_values_t out = imuq_can_values_zero();
            imuq_can_rx_result_t r;
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &frames[i], &out, &r));
            per_msg[r.msg]++;
            if (r.msg == IMUQ_CAN_MSG_STATUS) {
                TEST_ASSERT_EQUAL_UINT(k, out.sample_count);
                TEST_ASSERT_EQUAL_UINT(0U, k % 20U);
            }
        }
    }
    TEST_ASSERT_EQUAL_UINT(200U, per_msg[IMUQ_CAN_MSG_QUAT]);
    TEST_ASSERT_EQUAL_UINT(100U, per_msg[IMUQ_CAN_MSG_EULER]);
    TEST_ASSERT_EQUAL_UINT(100U, per_msg[IMUQ_CAN_MSG_GYRO]);
    TEST_ASSERT_EQUAL_UINT(100U, per_msg[IMUQ_CAN_MSG_ACCEL]);
    TEST_ASSERT_EQUAL_UINT(10U, per_msg[IMUQ_CAN_MSG_STATUS]);
    TEST_ASSERT_EQUAL_UINT(0U, per_msg[IMUQ_CAN_MSG_FD_STATE]);
    TEST_ASSERT_EQUAL_UINT(200U, tx.sample_index);
    TEST_ASSERT_EQUAL_UINT(100U, tx.frames_sent[IMUQ_CAN_MSG_EULER]);
    TEST_ASSERT_EQUAL_UINT(100U % 16U, tx.counter[IMUQ_CAN_MSG_EULER]);
}

static void test_scheduler_CustomDividers_AndFd(void)
{
    imuq_can_tx_config_t cfg = imuq_can_tx_default_config;
    cfg.divider[IMUQ_CAN_MSG_QUAT] = 0U;
    cfg.divider[IMUQ_CAN_MSG_EULER] = 3U;
    cfg.divider[IMUQ_CAN_MSG_GYRO] = 0U;
    cfg.divider[IMUQ_CAN_MSG_ACCEL] = 0U;
    cfg.divider[IMUQ_CAN_MSG_STATUS] = 0U;
    cfg.divider[IMUQ_CAN_MSG_FD_STATE] = 1U;
    imuq_can_tx_t tx;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, &cfg));
    imuq_can_rx_t rx = fresh_rx();
    const imuq_can_values_t v = imuq_can_values_zero();
    for (uint32_t k = 0U; k < 600U; k++) { /* FD counter wraps twice */
        imuq_can_frame_t frames[2];
        size_t n = 0U;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&tx, &v, frames, 2U, &n));
        TEST_ASSERT_EQUAL_UINT((k % 3U == 0U) ? 2U : 1U, n);
        TEST_ASSERT_TRUE(frames[n - 1U].fd);
        TEST_ASSERT_EQUAL_UINT(64U, frames[n - 1U].len);
        for (size_t i = 0; i < n; i++) {
            imuq_can_values_t out = imuq_can_values_zero();
            imuq_can_rx_result_t r;
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &frames[i], &out, &r));
        }
    }
    TEST_ASSERT_EQUAL_UINT(600U, tx.frames_sent[IMUQ_CAN_MSG_FD_STATE]);
    TEST_ASSERT_EQUAL_UINT(600U % 256U, tx.counter[IMUQ_CAN_MSG_FD_STATE]);
}

static void test_scheduler_SmallCapacity_ConsumesNothing(void)
{
    const imuq_can_tx_config_t cfg = imuq_can_tx_default_config;
    imuq_can_tx_t tx;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, &cfg));
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
    size_t n = 7U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_can_tx_step(&tx, &v, frames, 4U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_EQUAL_UINT(0U, tx.sample_index);
    TEST_ASSERT_EQUAL_UINT(0U, tx.counter[IMUQ_CAN_MSG_EULER]);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&tx, &v, frames, 5U, &n)); /* 5 due */
    TEST_ASSERT_EQUAL_UINT(5U, n);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&tx, &v, frames, 1U, &n)); /* only QUAT */
    TEST_ASSERT_EQUAL_UINT(1U, n);
    TEST_ASSERT_EQUAL_HEX(0x100U, frames[0].id);
}

static void test_scheduler_BadConfigAndProblems_AreReported(void)
{
    imuq_can_tx_t tx;
    imuq_can_tx_config_t cfg = imuq_can_tx_default_config;
    const imuq_can_values_t v0 = imuq_can_values_zero();
    imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
    size_t n = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_init(NULL, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_init(&tx, NULL));
    cfg.addr.node_id = 16U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_can_tx_init(&tx, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_can_tx_step(&tx, &v0, frames, 6U, &n));
    cfg.addr.node_id = 0U;
    cfg.addr.base_id = 0x7A1U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_can_tx_init(&tx, &cfg));
    cfg.addr.extended = true;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, &cfg));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(NULL, &v0, frames, 6U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(&tx, NULL, frames, 6U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(&tx, &v0, NULL, 6U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(&tx, &v0, frames, 6U, NULL));

    imuq_can_values_t v = v0;
    v.acc_m_s2.x = 1000.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_can_tx_step(&tx, &v, frames, 6U, &n));
    TEST_ASSERT_EQUAL_UINT(5U, n);
    TEST_ASSERT_EQUAL_UINT(1U, tx.saturated);
    v.gyr_rad_s.x = (float)NAN; /* GYRO not finite, ACCEL saturated: sample 1 sends QUAT only */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&tx, &v, frames, 6U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_can_tx_step(&tx, &v, frames, 6U, &n));
    TEST_ASSERT_EQUAL_UINT(4U, n);
    TEST_ASSERT_EQUAL_UINT(1U, tx.not_finite);
    TEST_ASSERT_EQUAL_UINT(2U, tx.saturated);
}

int main(void)
{
    imuq_test_begin("test_can");
    RUN_TEST(test_crc8_CheckValueAndAutosarVectors_Match);
    RUN_TEST(test_crc32_CheckValueAndAutosarVectors_Match);
    RUN_TEST(test_ids_FollowBasePlusMessagePlusNode);
    RUN_TEST(test_encode_MatchesDbcVectorsByteForByte);
    RUN_TEST(test_decode_DbcVectors_GiveTheirValues);
    RUN_TEST(test_decode_BytesPastLen_AreIgnored);
    RUN_TEST(test_roundTrip_QuatAtLimits_IsExactOnTheWire);
    RUN_TEST(test_roundTrip_QuatRandomUnit_WithinHalfLsbAndRenormalised);
    RUN_TEST(test_roundTrip_EulerAtLimits);
    RUN_TEST(test_roundTrip_GyroAndAccelAtLimits);
    RUN_TEST(test_roundTrip_StatusAtLimits);
    RUN_TEST(test_roundTrip_FdState_IsBitExact);
    RUN_TEST(test_encode_OutOfRange_SaturatesAndSaysSo);
    RUN_TEST(test_encode_Rounding_IsToNearestTiesAwayFromZero);
    RUN_TEST(test_encode_NonFinite_SendsZeroOrIdentityAndReportsIt);
    RUN_TEST(test_encode_BadArguments_AreRejected);
    RUN_TEST(test_decode_EverySingleBitFlip_OfEveryProtectedPayload_IsDetected);
    RUN_TEST(test_decode_FrameUnderAnotherProtectedId_FailsCrc);
    RUN_TEST(test_counter_WrapsWithoutError_AndLossIsCounted);
    RUN_TEST(test_counter_SequenceError_StillDeliversValues);
    RUN_TEST(test_counter_FdCounter_Wraps256_AndCountsLoss);
    RUN_TEST(test_counter_NodesAndMessages_AreTrackedSeparately);
    RUN_TEST(test_decode_BadLengthOrFormat_IsRejected);
    RUN_TEST(test_decode_UnknownId_IsRejected);
    RUN_TEST(test_decode_ExtendedIds_RoundTrip);
    RUN_TEST(test_decode_ZeroQuaternion_GivesIdentityAndDegenerate);
    RUN_TEST(test_decode_FdQuaternionOfExtremeScale_IsRenormalised);
    RUN_TEST(test_decode_NonFiniteFdFloat_GivesZeroAndNotFinite);
    RUN_TEST(test_decode_BadArguments_AreRejected);
    RUN_TEST(test_scheduler_DefaultDividers_GiveTheDocumentedRates);
    RUN_TEST(test_scheduler_CustomDividers_AndFd);
    RUN_TEST(test_scheduler_SmallCapacity_ConsumesNothing);
    RUN_TEST(test_scheduler_BadConfigAndProblems_AreReported);
    return imuq_test_end();
}
