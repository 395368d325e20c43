/* Host side of the CAN codec (host_sim/can_values.c): the DBC-named value lines that
 * `make interop` compares with cantools, and the receiver statistics of imuq-canrx's summary.
 * The codec itself is tested by test_can, which also runs on every target. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "transport/can_values.h"
#include "imuq/can.h"
#include "imuq_test.h"
#include "ref/can_vectors.h"

void setUp(void) {}
void tearDown(void) {}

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
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_rx_init(&rx, &imuq_can_rx_default_config));
    return rx;
}

/* ---- the DBC-named value lines ----------------------------------------------------------- */

static imuq_can_frame_t vector_frame(size_t i)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = can_vectors[i].id;
    f.len = can_vectors[i].len;
    f.fd = (can_vectors[i].msg == IMUQ_CAN_MSG_FD_STATE);
    memcpy(f.data, can_vectors[i].data, sizeof f.data);
    return f;
}

static size_t find_vector(imuq_can_msg_t msg, size_t nth)
{
    for (size_t i = 0; i < CAN_VECTOR_COUNT; i++) {
        if (can_vectors[i].msg == msg && nth-- == 0U) {
            return i;
        }
    }
    TEST_FAIL_MESSAGE("no such vector");
    return 0U;
}

static void assert_line(const char *expected, const imuq_can_frame_t *f)
{
    char line[IMUQ_CAN_VALUES_LINE_MAX];
    imuq_status_t s = IMUQ_ERR_NULL;
    const size_t n = imuq_can_format_values(f, NULL, line, sizeof line, &s);
    if (strcmp(expected, line) != 0) {
        imuq_test_printf("expected: %s\nactual:   %s\n", expected, line);
    }
    TEST_ASSERT_TRUE(strcmp(expected, line) == 0);
    TEST_ASSERT_EQUAL_UINT(strlen(expected), n);
}

static void test_formatValues_UsesDbcNamesAndPhysicalValues(void)
{
    char e[IMUQ_CAN_VALUES_LINE_MAX];
    imuq_can_frame_t f = vector_frame(find_vector(IMUQ_CAN_MSG_QUAT, 1U));
    assert_line("IMUQ_QUAT QW=1.99993896484375 QX=-1.99993896484375 QY=0.75347900390625 "
                "QZ=-6.103515625e-05", &f);
    f = vector_frame(find_vector(IMUQ_CAN_MSG_EULER, 1U));
    snprintf(e, sizeof e, "IMUQ_EULER EULER_CRC=%u EULER_COUNTER=15 ROLL=180.00 PITCH=-90.00 "
             "YAW=-180.00", (unsigned)f.data[0]);
    assert_line(e, &f);
    f = vector_frame(find_vector(IMUQ_CAN_MSG_GYRO, 0U));
    snprintf(e, sizeof e, "IMUQ_GYRO GYRO_CRC=%u GYRO_COUNTER=1 GYRO_X=32.767 GYRO_Y=-32.767 "
             "GYRO_Z=0.000", (unsigned)f.data[0]);
    assert_line(e, &f);
    f = vector_frame(find_vector(IMUQ_CAN_MSG_ACCEL, 0U));
    snprintf(e, sizeof e, "IMUQ_ACCEL ACCEL_CRC=%u ACCEL_COUNTER=2 ACCEL_X=9.81 ACCEL_Y=-9.81 "
             "ACCEL_Z=327.67", (unsigned)f.data[0]);
    assert_line(e, &f);
    f = vector_frame(find_vector(IMUQ_CAN_MSG_STATUS, 0U));
    snprintf(e, sizeof e, "IMUQ_STATUS STATUS_CRC=%u STATUS_COUNTER=3 FILTER_FLAGS=42435 "
             "REJECTED_SAMPLES=255 ERROR_COUNT=0 SAMPLE_COUNT=65535", (unsigned)f.data[0]);
    assert_line(e, &f);
    f = vector_frame(find_vector(IMUQ_CAN_MSG_FD_STATE, 0U));
    const unsigned long crc = (unsigned long)f.data[0] | ((unsigned long)f.data[1] << 8) |
                              ((unsigned long)f.data[2] << 16) | ((unsigned long)f.data[3] << 24);
    snprintf(e, sizeof e, "IMUQ_FD_STATE FD_CRC=%lu FD_COUNTER=255 FD_FLAGS=48879 "
             "FD_TIMESTAMP=3735928559 FD_QW=0.5 FD_QX=0.5 FD_QY=-0.5 FD_QZ=0.5 FD_ROLL=1 "
             "FD_PITCH=-0.5 FD_YAW=3 FD_GYRO_X=-100.25 FD_GYRO_Y=0.00100000005 FD_GYRO_Z=7 "
             "FD_ACCEL_X=9.80665016 FD_ACCEL_Y=-0.125 FD_ACCEL_Z=1000000", crc);
    assert_line(e, &f);
}

static void test_formatValues_InvalidFramesAndGaps_AreMarked(void)
{
    imuq_can_frame_t f = vector_frame(find_vector(IMUQ_CAN_MSG_GYRO, 1U));
    f.data[5] ^= 0x10U;
    assert_line("INVALID id=0x125 len=8 status=IMUQ_ERR_CRC", &f);
    f.id = 0x7FFU;
    assert_line("INVALID id=0x7FF len=8 status=IMUQ_ERR_UNKNOWN_ID", &f);
    f = vector_frame(find_vector(IMUQ_CAN_MSG_GYRO, 1U));
    f.len = 7U;
    assert_line("INVALID id=0x125 len=7 status=IMUQ_ERR_LENGTH", &f);

    /* a receiver with state: the gap is appended */
    imuq_can_rx_t rx = fresh_rx();
    const imuq_can_addr_t a = addr_node(0U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    char line[IMUQ_CAN_VALUES_LINE_MAX];
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_STATUS, 0U, &v, &f));
    (void)imuq_can_rx_decode(&rx, &f, &out, &r);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_STATUS, 4U, &v, &f));
    imuq_status_t s = imuq_can_rx_decode(&rx, &f, &out, &r);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SEQUENCE, s);
    TEST_ASSERT_TRUE(imuq_can_format_decoded(&f, s, &out, &r, line, sizeof line) > 0U);
    TEST_ASSERT_TRUE(strstr(line, "IMUQ_STATUS STATUS_CRC=") == line);
    TEST_ASSERT_TRUE(strstr(line, " STATUS_COUNTER=4 ") != NULL);
    TEST_ASSERT_TRUE(strstr(line, " LOST=3") != NULL);
    s = imuq_can_rx_decode(&rx, &f, &out, &r);
    TEST_ASSERT_TRUE(imuq_can_format_decoded(&f, s, &out, &r, line, sizeof line) > 0U);
    TEST_ASSERT_TRUE(strstr(line, " REPEATED=1") != NULL);
}

static void test_formatValues_SmallBuffer_GivesZeroAndEmptyString(void)
{
    const imuq_can_frame_t f = vector_frame(find_vector(IMUQ_CAN_MSG_FD_STATE, 0U));
    char line[IMUQ_CAN_VALUES_LINE_MAX];
    const size_t full = imuq_can_format_values(&f, NULL, line, sizeof line, NULL);
    TEST_ASSERT_TRUE(full > 0U);
    memset(line, 'x', sizeof line);
    TEST_ASSERT_EQUAL_UINT(0U, imuq_can_format_values(&f, NULL, line, full, NULL));
    TEST_ASSERT_EQUAL_UINT(0U, strlen(line));
    TEST_ASSERT_EQUAL_UINT(full, imuq_can_format_values(&f, NULL, line, full + 1U, NULL));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_can_format_values(NULL, NULL, line, sizeof line, NULL));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_can_format_values(&f, NULL, NULL, 0U, NULL));
}

/* ---- receiver statistics ------------------------------------------------------------------ */

/* Decodes a GYRO frame of node 0 with counter c and adds it to *st. */
static void count_gyro(imuq_can_rx_t *rx, imuq_can_rx_stats_t *st, uint8_t c)
{
    const imuq_can_addr_t a = addr_node(0U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    imuq_can_frame_t f;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, c, &v, &f));
    imuq_can_rx_stats_add(st, imuq_can_rx_decode(rx, &f, &out, &r), &r);
}

/* A repeated frame is counted as repeated, not among the counter jumps (imuq-canrx counted
 * it as a jump, against its summary line "N counter jumps, M repeated"); both are valid
 * frames. */
static void test_rxStats_RepeatedFrame_CountsAsRepeatedNotAsJump(void)
{
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_rx_stats_t st;
    memset(&st, 0, sizeof st);
    count_gyro(&rx, &st, 0U);
    count_gyro(&rx, &st, 1U);
    count_gyro(&rx, &st, 1U); /* repeated */
    count_gyro(&rx, &st, 5U); /* 2, 3, 4 lost */
    TEST_ASSERT_EQUAL_UINT(4U, st.frames);
    TEST_ASSERT_EQUAL_UINT(4U, st.ok);
    TEST_ASSERT_EQUAL_UINT(4U, st.per_msg[IMUQ_CAN_MSG_GYRO]);
    TEST_ASSERT_EQUAL_UINT(1U, st.repeated);
    TEST_ASSERT_EQUAL_UINT(1U, st.counter_jumps);
    TEST_ASSERT_EQUAL_UINT(3U, st.lost_frames);
}

/* A frame that fails its CRC counts as a CRC error and nothing else. */
static void test_rxStats_CrcError_CountsOnlyAsCrcError(void)
{
    const imuq_can_addr_t a = addr_node(0U);
    const imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_values_t out = imuq_can_values_zero();
    imuq_can_rx_t rx = fresh_rx();
    imuq_can_rx_stats_t st;
    imuq_can_rx_result_t r;
    imuq_can_frame_t f;
    memset(&st, 0, sizeof st);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_can_encode(&a, IMUQ_CAN_MSG_GYRO, 0U, &v, &f));
    f.data[3] ^= 0x10U;
    imuq_can_rx_stats_add(&st, imuq_can_rx_decode(&rx, &f, &out, &r), &r);
    TEST_ASSERT_EQUAL_UINT(1U, st.frames);
    TEST_ASSERT_EQUAL_UINT(0U, st.ok);
    TEST_ASSERT_EQUAL_UINT(1U, st.crc_errors);
    TEST_ASSERT_EQUAL_UINT(0U, st.per_msg[IMUQ_CAN_MSG_GYRO]);
    TEST_ASSERT_EQUAL_UINT(0U, st.repeated + st.counter_jumps + st.lost_frames);
}

int main(void)
{
    imuq_test_begin("test_host_can_values");
    RUN_TEST(test_formatValues_UsesDbcNamesAndPhysicalValues);
    RUN_TEST(test_formatValues_InvalidFramesAndGaps_AreMarked);
    RUN_TEST(test_formatValues_SmallBuffer_GivesZeroAndEmptyString);
    RUN_TEST(test_rxStats_RepeatedFrame_CountsAsRepeatedNotAsJump);
    RUN_TEST(test_rxStats_CrcError_CountsOnlyAsCrcError);
    return imuq_test_end();
}
