/* Bad-input matrix of docs/reliability.md ("Bad-input matrix"), can.h: one test per row.
 * CAN rows have no kind columns, so each test is test_bad_<row key>; test/scripts/
 * check_bad_matrix.sh checks that every row has its test. Outputs are filled with a canary
 * byte first, so "untouched" / "nothing written" is checked byte for byte; receiver and
 * scheduler states are compared with a byte copy taken before the call. Black box: only the
 * public header is used (raw frames with a valid CRC are built with the public CRC functions
 * and the documented layout). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"
#include "util/bad_input_util.h"

void setUp(void) {}
void tearDown(void) {}

#define CANARY 0xA5U
#define RAD_TO_DEG(rad) ((double)(rad) * 180.0 / PI_D)

/* 1 when every byte of p[0..n-1] is v. */
static int all_bytes(const void *p, size_t n, uint8_t v)
{
    const uint8_t *b = (const uint8_t *)p;
    for (size_t i = 0U; i < n; i++) {
        if (b[i] != v) {
            return 0;
        }
    }
    return 1;
}

/* Default base, 11-bit identifiers, the given node. */
static imuq_can_addr_t addr_node(uint8_t node)
{
    const imuq_can_addr_t a = {IMUQ_CAN_DEFAULT_BASE_ID, false, node};
    return a;
}

static void rx_default(imuq_can_rx_t *rx)
{
    const imuq_can_rx_config_t cfg = imuq_can_rx_default_config;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(rx, &cfg));
}

/* Encodes msg of node 0 (default base, 11-bit) into *f. */
static imuq_status_t enc0(imuq_can_msg_t msg, uint8_t counter, const imuq_can_values_t *v,
                          imuq_can_frame_t *f)
{
    const imuq_can_addr_t a = addr_node(0U);
    return imuq_can_encode(&a, msg, counter, v, f);
}

/* A valid frame of (msg, node 0) with the given counter. */
static imuq_can_frame_t frame_of(imuq_can_msg_t msg, uint8_t counter, const imuq_can_values_t *v)
{
    imuq_can_frame_t f;
    const imuq_status_t s = enc0(msg, counter, v, &f);
    TEST_ASSERT_TRUE(s == IMUQ_OK || s == IMUQ_INFO_SATURATED);
    return f;
}

/* Decodes f, expecting an error that leaves *values (canary-filled here) and the receiver
 * state untouched. */
static void expect_untouched(imuq_can_rx_t *rx, const imuq_can_frame_t *f, imuq_status_t want)
{
    imuq_can_rx_t before;
    imuq_can_values_t v;
    imuq_can_rx_result_t r;
    memcpy(&before, rx, sizeof before);
    memset(&v, CANARY, sizeof v);
    TEST_ASSERT_EQUAL_INT(want, imuq_can_rx_decode(rx, f, &v, &r));
    TEST_ASSERT_TRUE(all_bytes(&v, sizeof v, CANARY));
    TEST_ASSERT_EQUAL_MEMORY(&before, rx, sizeof before);
}

/* Rewrites the CRC-32 of an FD_STATE frame of node 0 after its payload was changed
 * (docs/can-protocol.md: CRC-32/AUTOSAR over the data ID, low byte first, and bytes 4..63,
 * stored little-endian in bytes 0..3). */
static void fd_reseal(imuq_can_frame_t *f)
{
    uint8_t buf[2U + 60U];
    const uint16_t did = imuq_can_data_id(IMUQ_CAN_MSG_FD_STATE, 0U);
    buf[0] = (uint8_t)(did & 0xFFU);
    buf[1] = (uint8_t)(did >> 8);
    memcpy(&buf[2], &f->data[4], 60U);
    const uint32_t crc = imuq_crc32_autosar(buf, sizeof buf);
    for (unsigned i = 0U; i < 4U; i++) {
        f->data[i] = (uint8_t)((crc >> (8U * i)) & 0xFFU);
    }
}

/* Stores the bits of x little-endian at f->data[pos..pos+3]. */
static void put_float(imuq_can_frame_t *f, unsigned pos, float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof u);
    for (unsigned i = 0U; i < 4U; i++) {
        f->data[pos + i] = (uint8_t)((u >> (8U * i)) & 0xFFU);
    }
}

static unsigned get_u16(const imuq_can_frame_t *f, unsigned pos)
{
    return (unsigned)f->data[pos] | ((unsigned)f->data[pos + 1U] << 8);
}

/* ---- encode ------------------------------------------------------------------------------ */

/* NaN / +-Inf values are sent as 0 (a quaternion with any non-finite component as the
 * identity) with IMUQ_INFO_REPLACED (positive), and the frame is still valid: it decodes with
 * IMUQ_OK. */
static void test_bad_can_encode_nonfinite(void)
{
    const float bad[3] = {(float)NAN, (float)INFINITY, -(float)INFINITY};
    const imuq_can_addr_t a = addr_node(0U);
    for (unsigned k = 0U; k < 3U; k++) {
        imuq_can_values_t v = imuq_can_values_zero();
        imuq_can_values_t out;
        imuq_can_rx_result_t r;
        imuq_can_frame_t f;
        imuq_can_rx_t rx;
        v.quat.x = bad[k];
        v.quat.y = 0.5f;
        v.euler.roll = bad[k];
        v.euler.pitch = 0.25f;
        v.euler.yaw = 100.0f; /* saturates too: not-finite takes precedence */
        v.gyr_rad_s.x = 1.5f;
        v.gyr_rad_s.y = bad[k];
        v.acc_m_s2.x = -9.81f;
        v.acc_m_s2.z = bad[k];
        v.timestamp_us = 123456U;
        const imuq_can_msg_t msgs[5] = {IMUQ_CAN_MSG_QUAT, IMUQ_CAN_MSG_EULER, IMUQ_CAN_MSG_GYRO,
                                        IMUQ_CAN_MSG_ACCEL, IMUQ_CAN_MSG_FD_STATE};
        for (unsigned m = 0U; m < 5U; m++) {
            memset(&f, CANARY, sizeof f);
            TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_can_encode(&a, msgs[m], 0U, &v, &f));
            TEST_ASSERT_EQUAL_UINT(imuq_can_msg_len(msgs[m]), f.len);
            TEST_ASSERT_TRUE(all_bytes(&f.data[f.len], IMUQ_CAN_MAX_DLEN - f.len, 0U));
            rx_default(&rx);
            out = imuq_can_values_zero();
            TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        }
        /* QUAT: identity on the wire, (16384, 0, 0, 0), not just the bad component zeroed */
        memset(&f, CANARY, sizeof f);
        (void)imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f);
        TEST_ASSERT_EQUAL_HEX(0x4000U, get_u16(&f, 0U));
        TEST_ASSERT_EQUAL_HEX(0U, get_u16(&f, 2U));
        TEST_ASSERT_EQUAL_HEX(0U, get_u16(&f, 4U));
        TEST_ASSERT_EQUAL_HEX(0U, get_u16(&f, 6U));
        /* EULER: roll 0, pitch kept, yaw saturated */
        rx_default(&rx);
        out = imuq_can_values_zero();
        (void)imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 0U, &v, &f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.euler.roll);
        TEST_ASSERT_FLOAT_WITHIN(1e-4, 0.25, out.euler.pitch);
        TEST_ASSERT_FLOAT_WITHIN(1e-3, 327.67, RAD_TO_DEG(out.euler.yaw));
        /* GYRO / ACCEL: the bad component 0, the others kept */
        (void)imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 0U, &v, &f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(1e-3, 1.5, out.gyr_rad_s.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.gyr_rad_s.y);
        (void)imuq_can_encode(&a, IMUQ_CAN_MSG_ACCEL, 0U, &v, &f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(1e-2, -9.81, out.acc_m_s2.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.acc_m_s2.z);
        /* FD: quaternion identity, bad floats 0, the rest bit-exact */
        (void)imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, 0U, &v, &f);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(0.0, 1.0, r.quat_wire.w);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, r.quat_wire.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, r.quat_wire.y);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.euler.roll);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.25, out.euler.pitch);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 100.0, out.euler.yaw);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.gyr_rad_s.y);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 1.5, out.gyr_rad_s.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.acc_m_s2.z);
        TEST_ASSERT_EQUAL_UINT(123456U, out.timestamp_us);
    }
}

/* Out-of-range values: int16 signals +-32767 LSB, STATUS counts 255, IMUQ_INFO_SATURATED;
 * the documented wraps (flags' high bits, sample_count, counter) are not reported. */
static void test_bad_can_encode_saturate(void)
{
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t f;

    v.quat.w = 2.5f;
    v.quat.z = -1e30f;
    memset(&f, CANARY, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, enc0(IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x7FFFU, get_u16(&f, 0U)); /* +32767 */
    TEST_ASSERT_EQUAL_HEX(0x8001U, get_u16(&f, 6U)); /* -32767, never -32768 */

    v = imuq_can_values_zero();
    v.euler.roll = 10.0f; /* 572.96 deg */
    v.euler.pitch = -(float)FLT_MAX;
    v.euler.yaw = 0.1f;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, enc0(IMUQ_CAN_MSG_EULER, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x7FFFU, get_u16(&f, 2U));
    TEST_ASSERT_EQUAL_HEX(0x8001U, get_u16(&f, 4U));

    v.gyr_rad_s.x = 1e30f;
    v.gyr_rad_s.y = 32.767f; /* exactly the largest value: not saturated */
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, enc0(IMUQ_CAN_MSG_GYRO, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x7FFFU, get_u16(&f, 2U));
    v.gyr_rad_s.x = 0.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, enc0(IMUQ_CAN_MSG_GYRO, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x7FFFU, get_u16(&f, 4U));

    v.acc_m_s2.z = -400.0f;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, enc0(IMUQ_CAN_MSG_ACCEL, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x8001U, get_u16(&f, 6U));

    v = imuq_can_values_zero();
    v.rejected_samples = 1000U;
    v.errors = UINT32_MAX;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, enc0(IMUQ_CAN_MSG_STATUS, 0U, &v, &f));
    TEST_ASSERT_EQUAL_UINT(255U, f.data[4]);
    TEST_ASSERT_EQUAL_UINT(255U, f.data[5]);

    /* documented wraps, status IMUQ_OK */
    v = imuq_can_values_zero();
    v.flags = 0xABCD1234U;
    v.sample_count = 0x12345U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, enc0(IMUQ_CAN_MSG_STATUS, 0x13U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x1234U, get_u16(&f, 2U));
    TEST_ASSERT_EQUAL_HEX(0x2345U, get_u16(&f, 6U));
    TEST_ASSERT_EQUAL_HEX(0x3U, f.data[1] & 0x0FU);

    /* and the saturated frames decode as the limit values */
    {
        imuq_can_rx_t rx;
        imuq_can_values_t out = imuq_can_values_zero();
        imuq_can_rx_result_t r;
        v = imuq_can_values_zero();
        v.euler.roll = 10.0f;
        v.gyr_rad_s.x = -1e30f;
        rx_default(&rx);
        f = frame_of(IMUQ_CAN_MSG_EULER, 0U, &v);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(1e-3, 327.67, RAD_TO_DEG(out.euler.roll));
        f = frame_of(IMUQ_CAN_MSG_GYRO, 0U, &v);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(1e-5, -32.767, out.gyr_rad_s.x);
    }
}

/* Invalid msg, node_id > 15, identifier past 11 / 29 bits: IMUQ_ERR_RANGE, *out untouched. */
static void test_bad_can_encode_range(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t f;
    imuq_can_addr_t a = addr_node(0U);
    const imuq_can_msg_t bad_msgs[3] = {IMUQ_CAN_MSG_COUNT, (imuq_can_msg_t)7,
                                        (imuq_can_msg_t)255};
    memset(&f, CANARY, sizeof f);
    for (unsigned i = 0U; i < 3U; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, bad_msgs[i], 0U, &v, &f));
    }
    a.node_id = 16U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    a.node_id = 255U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 0U, &v, &f));
    a.node_id = 15U;
    a.base_id = 0x7F0U; /* QUAT of node 15 is 0x7FF: fits; EULER 0x80F does not */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 0U, &v, &f));
    a.base_id = 0x800U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    a.extended = true;
    a.base_id = 0x1FFFFFF0U; /* 29-bit: QUAT 0x1FFFFFFF fits, FD_STATE does not */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, 0U, &v, &f));
    a.base_id = 0xFFFFFFF0U; /* the identifier would wrap to 0x4F in 32 bits */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, 0U, &v, &f));
    TEST_ASSERT_TRUE(all_bytes(&f, sizeof f, CANARY));

    /* the limits are exact */
    a.extended = false;
    a.base_id = 0x7F0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x7FFU, f.id);
    a.extended = true;
    a.base_id = 0x1FFFFFF0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_HEX(0x1FFFFFFFU, f.id);
}

/* NULL addr, values or out: IMUQ_ERR_NULL (checked before the range), *out untouched. */
static void test_bad_can_encode_null(void)
{
    const imuq_can_addr_t a = addr_node(0U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t f;
    memset(&f, CANARY, sizeof f);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(NULL, IMUQ_CAN_MSG_QUAT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 0U, NULL, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(&a, IMUQ_CAN_MSG_FD_STATE, 0U, &v, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(NULL, IMUQ_CAN_MSG_COUNT, 0U, &v, &f));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_encode(NULL, IMUQ_CAN_MSG_QUAT, 0U, NULL, NULL));
    TEST_ASSERT_TRUE(all_bytes(&f, sizeof f, CANARY));
}

/* ---- rx_decode --------------------------------------------------------------------------- */

/* Identifier below / past the block, the other format, a node not in node_mask:
 * IMUQ_ERR_UNKNOWN_ID, values and counter state untouched. */
static void test_bad_can_decode_unknown_id(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_t rx;
    imuq_can_rx_config_t cfg = imuq_can_rx_default_config;
    imuq_can_frame_t f;
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    cfg.node_mask = 0x0001U; /* node 0 only */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &cfg));
    f = frame_of(IMUQ_CAN_MSG_EULER, 3U, &v); /* a known counter state first */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));

    f = frame_of(IMUQ_CAN_MSG_EULER, 4U, &v);
    f.id = IMUQ_CAN_DEFAULT_BASE_ID - 1U;
    expect_untouched(&rx, &f, IMUQ_ERR_UNKNOWN_ID);
    f.id = IMUQ_CAN_DEFAULT_BASE_ID + IMUQ_CAN_ID_SPAN; /* first ID past the block */
    expect_untouched(&rx, &f, IMUQ_ERR_UNKNOWN_ID);
    f.id = 0U;
    expect_untouched(&rx, &f, IMUQ_ERR_UNKNOWN_ID);
    f = frame_of(IMUQ_CAN_MSG_EULER, 4U, &v);
    f.extended = true; /* same number, other format */
    expect_untouched(&rx, &f, IMUQ_ERR_UNKNOWN_ID);
    {
        imuq_can_addr_t a = addr_node(1U); /* node 1 is not in the mask */
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_EULER, 4U, &v, &f));
        expect_untouched(&rx, &f, IMUQ_ERR_UNKNOWN_ID);
    }
    /* the counter state did not move: counter 4 of node 0 is the successor of 3 */
    f = frame_of(IMUQ_CAN_MSG_EULER, 4U, &v);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
}

/* Wrong FD flag, wrong length, len > 64: IMUQ_ERR_LENGTH, values and counter state untouched;
 * bytes past len are never read (a read of data[64..] would be past the frame object, which
 * `make sanitize` reports; garbage past len changes nothing). */
static void test_bad_can_decode_length(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    const uint8_t classic_bad_len[5] = {0U, 1U, 7U, 9U, 64U};
    const uint8_t fd_bad_len[6] = {0U, 8U, 48U, 63U, 65U, 255U};
    imuq_can_rx_t rx;
    imuq_can_frame_t f;
    imuq_can_values_t out;
    imuq_can_values_t out2;
    imuq_can_rx_result_t r;
    rx_default(&rx);

    for (unsigned i = 0U; i < 5U; i++) {
        f = frame_of(IMUQ_CAN_MSG_GYRO, 0U, &v);
        f.len = classic_bad_len[i];
        expect_untouched(&rx, &f, IMUQ_ERR_LENGTH);
    }
    f = frame_of(IMUQ_CAN_MSG_GYRO, 0U, &v);
    f.fd = true; /* classic message in an FD frame of the right length */
    expect_untouched(&rx, &f, IMUQ_ERR_LENGTH);
    f = frame_of(IMUQ_CAN_MSG_QUAT, 0U, &v);
    f.len = 200U;
    expect_untouched(&rx, &f, IMUQ_ERR_LENGTH);
    for (unsigned i = 0U; i < 6U; i++) {
        f = frame_of(IMUQ_CAN_MSG_FD_STATE, 0U, &v);
        f.len = fd_bad_len[i];
        expect_untouched(&rx, &f, IMUQ_ERR_LENGTH);
    }
    f = frame_of(IMUQ_CAN_MSG_FD_STATE, 0U, &v);
    f.fd = false;
    expect_untouched(&rx, &f, IMUQ_ERR_LENGTH);

    /* garbage past len: same status and values as the zero-filled frame */
    {
        imuq_can_rx_t rx2;
        imuq_can_values_t w = imuq_can_values_zero();
        w.acc_m_s2.y = 3.21f;
        rx_default(&rx2);
        f = frame_of(IMUQ_CAN_MSG_ACCEL, 0U, &w);
        memset(&out, 0, sizeof out);
        memset(&out2, 0, sizeof out2);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
        memset(&f.data[8], 0xEE, IMUQ_CAN_MAX_DLEN - 8U);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx2, &f, &out2, &r));
        TEST_ASSERT_EQUAL_MEMORY(&out, &out2, sizeof out);
        TEST_ASSERT_FLOAT_WITHIN(1e-2, 3.21, out2.acc_m_s2.y);
    }
}

/* Any single-bit error of a protected payload (every message but the unprotected IMUQ_QUAT),
 * or a frame under another node's ID: IMUQ_ERR_CRC, values and counter state untouched. */
static void test_bad_can_decode_crc(void)
{
    const imuq_can_msg_t msgs[5] = {IMUQ_CAN_MSG_EULER, IMUQ_CAN_MSG_GYRO, IMUQ_CAN_MSG_ACCEL,
                                    IMUQ_CAN_MSG_STATUS, IMUQ_CAN_MSG_FD_STATE};
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    imuq_can_rx_t rx;
    v.euler.roll = 0.5f;
    v.gyr_rad_s.z = -2.0f;
    v.acc_m_s2.x = 9.81f;
    v.flags = 0x5AU;
    v.sample_count = 777U;
    rx_default(&rx);
    for (unsigned m = 0U; m < 5U; m++) {
        const imuq_can_frame_t good = frame_of(msgs[m], 2U, &v);
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &good, &out, &r));
        const imuq_can_frame_t next = frame_of(msgs[m], 3U, &v);
        for (unsigned bit = 0U; bit < 8U * next.len; bit++) {
            imuq_can_frame_t f = next;
            f.data[bit / 8U] = (uint8_t)(f.data[bit / 8U] ^ (1U << (bit % 8U)));
            expect_untouched(&rx, &f, IMUQ_ERR_CRC);
        }
        /* the same payload under node 1's identifier: node 1's data ID does not match */
        imuq_can_frame_t other = next;
        other.id += 1U;
        expect_untouched(&rx, &other, IMUQ_ERR_CRC);
        /* the counter state did not move: 3 still follows 2 */
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &next, &out, &r));
    }
}

/* Counter jump or repeat: IMUQ_INFO_SEQUENCE with result->lost / ->repeated, values written,
 * and the counter state follows the frame. */
static void test_bad_can_decode_sequence(void)
{
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_can_rx_t rx;
    imuq_can_frame_t f;
    rx_default(&rx);
    f = frame_of(IMUQ_CAN_MSG_GYRO, 3U, &v);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));

    v.gyr_rad_s.x = 1.25f;
    f = frame_of(IMUQ_CAN_MSG_GYRO, 7U, &v); /* 4, 5, 6 lost */
    memset(&out, CANARY, sizeof out);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(3U, r.lost);
    TEST_ASSERT_FALSE(r.repeated);
    TEST_ASSERT_TRUE(r.decoded);
    TEST_ASSERT_EQUAL_UINT(7U, r.counter);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, 1.25, out.gyr_rad_s.x);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.gyr_rad_s.y);

    v.gyr_rad_s.x = -0.5f;
    f = frame_of(IMUQ_CAN_MSG_GYRO, 7U, &v); /* repeated */
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(0U, r.lost);
    TEST_ASSERT_TRUE(r.repeated);
    TEST_ASSERT_FLOAT_WITHIN(1e-3, -0.5, out.gyr_rad_s.x);

    f = frame_of(IMUQ_CAN_MSG_GYRO, 8U, &v); /* the state followed: 8 is the successor */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(0U, r.lost);
    TEST_ASSERT_FALSE(r.repeated);

    f = frame_of(IMUQ_CAN_MSG_GYRO, 7U, &v); /* backwards: 14 lost modulo 16 */
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(14U, r.lost);

    f = frame_of(IMUQ_CAN_MSG_FD_STATE, 250U, &v);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_decode(&rx, &f, &out, &r));
    v.timestamp_us = 99U;
    f = frame_of(IMUQ_CAN_MSG_FD_STATE, 4U, &v); /* 251..255, 0..3 lost: 9 */
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_EQUAL_UINT(9U, r.lost);
    TEST_ASSERT_FALSE(r.repeated);
    TEST_ASSERT_EQUAL_UINT(99U, out.timestamp_us);
}

/* Decodes f into *out, canary-filled first, so every field checked afterwards was written. */
static imuq_status_t decode_into(imuq_can_rx_t *rx, const imuq_can_frame_t *f,
                                 imuq_can_values_t *out, imuq_can_rx_result_t *r)
{
    memset(out, CANARY, sizeof *out);
    return imuq_can_rx_decode(rx, f, out, r);
}

/* The FD_STATE frame of v (node 0) with the float at byte pos replaced by x and the CRC made
 * valid again: what a sender that is not imuq could put on the bus. */
static imuq_can_frame_t fd_patched(uint8_t counter, const imuq_can_values_t *v, unsigned pos,
                                   float x)
{
    imuq_can_frame_t f = frame_of(IMUQ_CAN_MSG_FD_STATE, counter, v);
    put_float(&f, pos, x);
    fd_reseal(&f);
    return f;
}

/* All-zero quaternion (QUAT or FD): identity and IMUQ_ERR_DEGENERATE; a non-finite FD float:
 * 0 (the identity for a quaternion component) and IMUQ_ERR_NOT_FINITE, which takes
 * precedence; the other fields are written in both cases. */
static void test_bad_can_decode_degenerate(void)
{
    const float bad[3] = {(float)NAN, (float)INFINITY, -(float)INFINITY};
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t vz;
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_can_rx_t rx;
    imuq_can_frame_t f;
    rx_default(&rx);

    memset(&f, 0, sizeof f); /* QUAT carries no CRC: an all-zero payload is a valid frame */
    f.id = imuq_can_id(IMUQ_CAN_DEFAULT_BASE_ID, IMUQ_CAN_MSG_QUAT, 0U);
    f.len = 8U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, decode_into(&rx, &f, &out, &r));
    assert_identity_f32(out.quat);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, r.quat_wire.w);

    v.quat.w = 0.0f; /* sent as given: all zero */
    v.euler.pitch = 0.75f;
    v.timestamp_us = 42U;
    vz = v;
    f = frame_of(IMUQ_CAN_MSG_FD_STATE, 0U, &v);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_DEGENERATE, decode_into(&rx, &f, &out, &r));
    assert_identity_f32(out.quat);
    TEST_ASSERT_FLOAT_WITHIN(0.0, 0.75, out.euler.pitch);
    TEST_ASSERT_EQUAL_UINT(42U, out.timestamp_us);

    v.quat.w = 0.5f;
    v.quat.x = 0.5f;
    v.quat.y = 0.5f;
    v.quat.z = 0.5f;
    for (unsigned k = 0U; k < 3U; k++) {
        const uint8_t n = (uint8_t)(3U * k);
        f = fd_patched((uint8_t)(n + 1U), &v, 28U, bad[k]); /* euler.roll */
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, decode_into(&rx, &f, &out, &r));
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.euler.roll);
        TEST_ASSERT_FLOAT_WITHIN(1e-6, 0.5, out.quat.x);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.75, out.euler.pitch);

        f = fd_patched((uint8_t)(n + 2U), &v, 16U, bad[k]); /* quat.x: all of q -> identity */
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, decode_into(&rx, &f, &out, &r));
        assert_identity_f32(out.quat);
        assert_identity_f32(r.quat_wire);
        TEST_ASSERT_EQUAL_UINT(42U, out.timestamp_us);

        f = fd_patched((uint8_t)(n + 3U), &vz, 60U, bad[k]); /* zero q and a bad acc.z */
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, decode_into(&rx, &f, &out, &r));
        assert_identity_f32(out.quat);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.0, out.acc_m_s2.z);
        TEST_ASSERT_FLOAT_WITHIN(0.0, 0.75, out.euler.pitch);
    }
}

/* A fallback value (here a non-finite FD float) outranks a counter jump: IMUQ_ERR_NOT_FINITE,
 * with lost still set and decoded true. A CRC error decodes nothing: decoded false. */
static void test_bad_can_decode_fallback_jump(void)
{
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    imuq_can_rx_t rx;
    imuq_can_frame_t f;
    rx_default(&rx);
    v.quat.w = 1.0f;
    f = frame_of(IMUQ_CAN_MSG_FD_STATE, 10U, &v);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, decode_into(&rx, &f, &out, &r));
    TEST_ASSERT_TRUE(r.decoded);
    f = fd_patched(13U, &v, 28U, (float)NAN); /* 11, 12 lost; euler.roll NaN */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_FINITE, decode_into(&rx, &f, &out, &r));
    TEST_ASSERT_TRUE(r.decoded);
    TEST_ASSERT_EQUAL_UINT(2U, r.lost);
    TEST_ASSERT_FALSE(r.repeated);
    f = frame_of(IMUQ_CAN_MSG_FD_STATE, 14U, &v);
    f.data[8] ^= 0x01U; /* payload bit flipped: CRC error */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CRC, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_FALSE(r.decoded);
}

/* NULL rx, frame, values or result: IMUQ_ERR_NULL, nothing written. Before a successful init:
 * IMUQ_ERR_NOT_INIT, values untouched, result reset. */
static void test_bad_can_decode_null_uninit(void)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    const imuq_can_frame_t f = frame_of(IMUQ_CAN_MSG_EULER, 0U, &v);
    imuq_can_rx_t rx;
    imuq_can_rx_t before;
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    rx_default(&rx);
    memcpy(&before, &rx, sizeof before);
    memset(&out, CANARY, sizeof out);
    memset(&r, CANARY, sizeof r);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(NULL, &f, &out, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(&rx, NULL, &out, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(&rx, &f, NULL, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_decode(&rx, &f, &out, NULL));
    TEST_ASSERT_TRUE(all_bytes(&out, sizeof out, CANARY));
    TEST_ASSERT_TRUE(all_bytes(&r, sizeof r, CANARY));
    TEST_ASSERT_EQUAL_MEMORY(&before, &rx, sizeof before);

    memset(&rx, 0, sizeof rx); /* never initialised */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_TRUE(all_bytes(&out, sizeof out, CANARY));
    TEST_ASSERT_EQUAL_INT(IMUQ_CAN_MSG_COUNT, r.msg);
    TEST_ASSERT_EQUAL_UINT(0U, r.node_id);
    TEST_ASSERT_EQUAL_UINT(0U, r.counter);
    TEST_ASSERT_EQUAL_UINT(0U, r.lost);
    TEST_ASSERT_FALSE(r.repeated);
}

/* ---- init, scheduler, helpers ------------------------------------------------------------ */

/* A working tx (init with good), then init with bad: IMUQ_ERR_CONFIG, marked not initialised,
 * and tx_step answers IMUQ_ERR_NOT_INIT without writing a frame. */
static void expect_tx_config(const imuq_can_tx_config_t *good, const imuq_can_tx_config_t *bad)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
    size_t count = 99U;
    imuq_can_tx_t tx;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, good));
    TEST_ASSERT_TRUE(tx.initialised);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_can_tx_init(&tx, bad));
    TEST_ASSERT_FALSE(tx.initialised);
    memset(frames, CANARY, sizeof frames);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_can_tx_step(&tx, &v, frames, IMUQ_CAN_MSG_COUNT, &count));
    TEST_ASSERT_EQUAL_UINT(0U, count);
    TEST_ASSERT_TRUE(all_bytes(frames, sizeof frames, CANARY));
}

/* The same for rx: a working receiver, then a bad config: CONFIG, not initialised, decode
 * answers IMUQ_ERR_NOT_INIT and writes no values. */
static void expect_rx_config(const imuq_can_rx_config_t *bad)
{
    const imuq_can_values_t v = imuq_can_values_zero();
    const imuq_can_frame_t f = frame_of(IMUQ_CAN_MSG_GYRO, 0U, &v);
    imuq_can_rx_t rx;
    imuq_can_values_t out;
    imuq_can_rx_result_t r;
    rx_default(&rx);
    TEST_ASSERT_TRUE(rx.initialised);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_can_rx_init(&rx, bad));
    TEST_ASSERT_FALSE(rx.initialised);
    memset(&out, CANARY, sizeof out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_can_rx_decode(&rx, &f, &out, &r));
    TEST_ASSERT_TRUE(all_bytes(&out, sizeof out, CANARY));
}

/* tx_init: node_id > 15 or a block past 11 / 29 bits; rx_init: a block past the range:
 * IMUQ_ERR_CONFIG, and the object is marked not initialised (step / decode: NOT_INIT). Each bad
 * config is applied to an object freshly initialised with a good one. */
static void test_bad_can_init_config(void)
{
    const imuq_can_tx_config_t good = imuq_can_tx_default_config;
    imuq_can_tx_config_t tc = good;
    imuq_can_tx_t tx;
    imuq_can_rx_t rx;
    imuq_can_rx_config_t rc = imuq_can_rx_default_config;

    tc.addr.node_id = 16U;
    expect_tx_config(&good, &tc);
    tc.addr.node_id = 0U;
    tc.addr.base_id = 0x7A1U; /* 0x7A1 + 0x5F = 0x800 */
    expect_tx_config(&good, &tc);
    tc.addr.extended = true;
    tc.addr.base_id = 0x1FFFFFA1U;
    expect_tx_config(&good, &tc);
    tc.addr.base_id = 0xFFFFFFFFU;
    expect_tx_config(&good, &tc);
    tc.addr.base_id = 0x1FFFFFA0U; /* the last block that fits */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&tx, &tc));
    TEST_ASSERT_TRUE(tx.initialised);

    rc.base_id = 0x7A1U;
    expect_rx_config(&rc);
    rc.extended = true;
    rc.base_id = 0x1FFFFFA1U;
    expect_rx_config(&rc);
    rc.base_id = 0xFFFFFFFFU;
    expect_rx_config(&rc);
    rc.base_id = 0x1FFFFFA0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &rc));
    TEST_ASSERT_TRUE(rx.initialised);
}

/* tx_init / rx_init with a NULL object or configuration: IMUQ_ERR_NULL, object untouched. */
static void test_bad_can_init_null(void)
{
    const imuq_can_tx_config_t tc = imuq_can_tx_default_config;
    const imuq_can_rx_config_t rc = imuq_can_rx_default_config;
    imuq_can_tx_t tx;
    imuq_can_rx_t rx;
    memset(&tx, CANARY, sizeof tx);
    memset(&rx, CANARY, sizeof rx);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_init(NULL, &tc));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_init(&tx, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_init(NULL, &rc));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_rx_init(&rx, NULL));
    TEST_ASSERT_TRUE(all_bytes(&tx, sizeof tx, CANARY));
    TEST_ASSERT_TRUE(all_bytes(&rx, sizeof rx, CANARY));
}

/* A default scheduler after init, a byte copy of it, zero values and canary-filled frames. */
typedef struct tx_fixture {
    imuq_can_tx_t tx;
    imuq_can_tx_t before;
    imuq_can_values_t v;
    imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT];
    size_t count;
} tx_fixture_t;

static void tx_fixture(tx_fixture_t *t)
{
    const imuq_can_tx_config_t cfg = imuq_can_tx_default_config;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_init(&t->tx, &cfg));
    memcpy(&t->before, &t->tx, sizeof t->before);
    t->v = imuq_can_values_zero();
    memset(t->frames, CANARY, sizeof t->frames);
    t->count = 99U;
}

/* Neither a frame nor the scheduler was written. */
static void tx_expect_untouched(const tx_fixture_t *t)
{
    TEST_ASSERT_TRUE(all_bytes(t->frames, sizeof t->frames, CANARY));
    TEST_ASSERT_EQUAL_MEMORY(&t->before, &t->tx, sizeof t->before);
}

/* Capacity smaller than the frames due: IMUQ_ERR_LENGTH, *count 0, frames and the scheduler
 * untouched; the sample is not consumed (the next call with room sends the same frames). */
static void test_bad_can_tx_step_capacity(void)
{
    tx_fixture_t t;
    tx_fixture(&t);
    /* sample 0 is due for QUAT, EULER, GYRO, ACCEL and STATUS: 5 frames */
    for (size_t cap = 0U; cap < 5U; cap++) {
        t.count = 99U;
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH,
                              imuq_can_tx_step(&t.tx, &t.v, t.frames, cap, &t.count));
        TEST_ASSERT_EQUAL_UINT(0U, t.count);
        tx_expect_untouched(&t);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_tx_step(&t.tx, &t.v, t.frames, 5U, &t.count));
    TEST_ASSERT_EQUAL_UINT(5U, t.count);
    TEST_ASSERT_EQUAL_UINT(1U, t.tx.sample_index);
    TEST_ASSERT_EQUAL_HEX(imuq_can_id(IMUQ_CAN_DEFAULT_BASE_ID, IMUQ_CAN_MSG_STATUS, 0U),
                          t.frames[4].id);
    TEST_ASSERT_TRUE(all_bytes(&t.frames[5], sizeof t.frames[5], CANARY));
}

/* NULL tx, values, frames or count: IMUQ_ERR_NULL, nothing written. Never initialised:
 * IMUQ_ERR_NOT_INIT, *count 0, frames untouched. */
static void test_bad_can_tx_step_null_uninit(void)
{
    const size_t cap = IMUQ_CAN_MSG_COUNT;
    tx_fixture_t t;
    tx_fixture(&t);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(NULL, &t.v, t.frames, cap, &t.count));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(&t.tx, NULL, t.frames, cap, &t.count));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(&t.tx, &t.v, NULL, cap, &t.count));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_can_tx_step(&t.tx, &t.v, t.frames, cap, NULL));
    TEST_ASSERT_EQUAL_UINT(99U, t.count);
    tx_expect_untouched(&t);

    memset(&t.tx, 0, sizeof t.tx); /* never initialised */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT,
                          imuq_can_tx_step(&t.tx, &t.v, t.frames, cap, &t.count));
    TEST_ASSERT_EQUAL_UINT(0U, t.count);
    TEST_ASSERT_TRUE(all_bytes(t.frames, sizeof t.frames, CANARY));
}

/* An invalid message value: name "?", length 0. */
static void test_bad_can_msg_invalid(void)
{
    const imuq_can_msg_t bad[3] = {IMUQ_CAN_MSG_COUNT, (imuq_can_msg_t)7, (imuq_can_msg_t)255};
    for (unsigned i = 0U; i < 3U; i++) {
        TEST_ASSERT_EQUAL_INT(0, strcmp("?", imuq_can_msg_name(bad[i])));
        TEST_ASSERT_EQUAL_UINT(0U, imuq_can_msg_len(bad[i]));
    }
    TEST_ASSERT_EQUAL_INT(0, strcmp("IMUQ_FD_STATE", imuq_can_msg_name(IMUQ_CAN_MSG_FD_STATE)));
    TEST_ASSERT_EQUAL_UINT(64U, imuq_can_msg_len(IMUQ_CAN_MSG_FD_STATE));
}

/* data == NULL with any len reads as an empty message: the CRC of no bytes (0x00,
 * 0x00000000), and nothing is dereferenced (len SIZE_MAX would run far past any buffer). */
static void test_bad_can_crc_null(void)
{
    const uint8_t one = 0x31U;
    TEST_ASSERT_EQUAL_HEX(0x00U, imuq_crc8_sae_j1850(&one, 0U));
    TEST_ASSERT_EQUAL_HEX(0x00000000U, imuq_crc32_autosar(&one, 0U));
    TEST_ASSERT_EQUAL_HEX(0x00U, imuq_crc8_sae_j1850(NULL, 0U));
    TEST_ASSERT_EQUAL_HEX(0x00U, imuq_crc8_sae_j1850(NULL, 8U));
    TEST_ASSERT_EQUAL_HEX(0x00U, imuq_crc8_sae_j1850(NULL, SIZE_MAX));
    TEST_ASSERT_EQUAL_HEX(0x00000000U, imuq_crc32_autosar(NULL, 0U));
    TEST_ASSERT_EQUAL_HEX(0x00000000U, imuq_crc32_autosar(NULL, 62U));
    TEST_ASSERT_EQUAL_HEX(0x00000000U, imuq_crc32_autosar(NULL, SIZE_MAX));
    /* a real byte still counts */
    TEST_ASSERT_TRUE(imuq_crc8_sae_j1850(&one, 1U) != 0x00U);
    TEST_ASSERT_TRUE(imuq_crc32_autosar(&one, 1U) != 0x00000000U);
}

int main(void)
{
    imuq_test_begin("test_bad_can");
    RUN_TEST(test_bad_can_encode_nonfinite);
    RUN_TEST(test_bad_can_encode_saturate);
    RUN_TEST(test_bad_can_encode_range);
    RUN_TEST(test_bad_can_encode_null);
    RUN_TEST(test_bad_can_decode_unknown_id);
    RUN_TEST(test_bad_can_decode_length);
    RUN_TEST(test_bad_can_decode_crc);
    RUN_TEST(test_bad_can_decode_sequence);
    RUN_TEST(test_bad_can_decode_degenerate);
    RUN_TEST(test_bad_can_decode_fallback_jump);
    RUN_TEST(test_bad_can_decode_null_uninit);
    RUN_TEST(test_bad_can_init_config);
    RUN_TEST(test_bad_can_init_null);
    RUN_TEST(test_bad_can_tx_step_capacity);
    RUN_TEST(test_bad_can_tx_step_null_uninit);
    RUN_TEST(test_bad_can_msg_invalid);
    RUN_TEST(test_bad_can_crc_null);
    return imuq_test_end();
}
