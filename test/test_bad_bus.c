/* Bad-input matrix of docs/reliability.md, dronecan.h (and canopen.h): one test per row,
 * test_bad_<row key>; test/scripts/check_bad_matrix.sh checks that every row has its test.
 * Outputs are filled with a canary byte first, so "untouched" is checked byte for byte.
 * Black box: only the public headers. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define CANARY 0xA5U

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

/* ---- DroneCAN ---------------------------------------------------------------------------- */

static imuq_dronecan_solution_t good_solution(void)
{
    imuq_dronecan_solution_t s;
    memset(&s, 0, sizeof s);
    s.orientation_xyzw[3] = 0x3C00U;
    return s;
}

static void test_bad_dc_f16_nonfinite(void)
{
    TEST_ASSERT_EQUAL_HEX(IMUQ_DRONECAN_F16_NAN, imuq_dronecan_f16_from_f32(NAN));
    TEST_ASSERT_EQUAL_HEX(0x8000U | IMUQ_DRONECAN_F16_NAN, imuq_dronecan_f16_from_f32(-NAN));
    TEST_ASSERT_EQUAL_HEX(IMUQ_DRONECAN_F16_MAX, imuq_dronecan_f16_from_f32(INFINITY));
    TEST_ASSERT_EQUAL_HEX(0x8000U | IMUQ_DRONECAN_F16_MAX, imuq_dronecan_f16_from_f32(-INFINITY));
    TEST_ASSERT_EQUAL_HEX(IMUQ_DRONECAN_F16_MAX, imuq_dronecan_f16_from_f32_bits(0x7F800000U));
    TEST_ASSERT_EQUAL_HEX(IMUQ_DRONECAN_F16_NAN, imuq_dronecan_f16_from_f32_bits(0x7FFFFFFFU));
}

static void test_bad_dc_fill_nonfinite(void)
{
    const imuq_quat_f32_t q = {1.0f, INFINITY, 0.0f, 0.0f};
    const imuq_vec3_f32_t v = {NAN, 1.0f, -INFINITY};
    const imuq_vec3_f32_t z = {0.0f, 0.0f, 0.0f};
    imuq_dronecan_solution_t s;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_dronecan_solution_from_f32(&s, 1U, &q, &v, &z));
    TEST_ASSERT_EQUAL_HEX(0U, s.orientation_xyzw[0]);
    TEST_ASSERT_EQUAL_HEX(0x3C00U, s.orientation_xyzw[3]); /* identity */
    TEST_ASSERT_EQUAL_HEX(0U, s.angular_velocity[0]);
    TEST_ASSERT_EQUAL_HEX(0x3C00U, s.angular_velocity[1]);
    TEST_ASSERT_EQUAL_HEX(0U, s.angular_velocity[2]);
    imuq_dronecan_raw_imu_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED,
                          imuq_dronecan_raw_imu_from_f32(&r, 1U, NAN, &z, &z, &v, &z));
    TEST_ASSERT_EQUAL_HEX(0U, r.integration_interval);
    TEST_ASSERT_EQUAL_HEX(0U, r.rate_gyro_integral[0]);
    TEST_ASSERT_EQUAL_HEX(0x3F800000U, r.rate_gyro_integral[1]);
    imuq_dronecan_mag2_t m;
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_dronecan_mag2_from_f32(&m, 0U, &v));
    TEST_ASSERT_EQUAL_HEX(0U, m.magnetic_field_ga[2]);
    /* Saturation alone: INFO_SATURATED, the saturated value. */
    const imuq_vec3_f32_t big = {7.0e4f, -7.0e4f, 0.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED, imuq_dronecan_mag2_from_f32(&m, 0U, &big));
    TEST_ASSERT_EQUAL_HEX(0x7BFFU, m.magnetic_field_ga[0]);
    TEST_ASSERT_EQUAL_HEX(0xFBFFU, m.magnetic_field_ga[1]);
}

static void test_bad_dc_fill_null(void)
{
    const imuq_quat_f32_t q = {1.0f, 0.0f, 0.0f, 0.0f};
    const imuq_vec3_f32_t z = {0.0f, 0.0f, 0.0f};
    imuq_dronecan_solution_t s;
    memset(&s, CANARY, sizeof s);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_from_f32(NULL, 0U, &q, &z, &z));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_from_f32(&s, 0U, NULL, &z, &z));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_from_f32(&s, 0U, &q, NULL, &z));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_from_f32(&s, 0U, &q, &z, NULL));
    TEST_ASSERT_TRUE(all_bytes(&s, sizeof s, CANARY));
    imuq_dronecan_raw_imu_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_raw_imu_from_f32(&r, 0U, 0.0f, &z, &z, &z, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_raw_imu_from_f32(NULL, 0U, 0.0f, &z, &z, &z, &z));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_mag2_from_f32(NULL, 0U, &z));
    imuq_dronecan_mag2_t m;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_mag2_from_f32(&m, 0U, NULL));
}

static void test_bad_dc_encode_null(void)
{
    const imuq_dronecan_solution_t s = good_solution();
    uint8_t out[64];
    size_t len = 99U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_encode(NULL, out, 64U, &len));
    TEST_ASSERT_EQUAL_UINT(0U, len);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_encode(&s, NULL, 64U, &len));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_encode(&s, out, 64U, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_raw_imu_encode(NULL, out, 64U, &len));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_mag2_encode(NULL, out, 64U, &len));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_status_encode(NULL, out, 64U, &len));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_info_encode(NULL, out, 64U, &len));
}

static void test_bad_dc_encode_length(void)
{
    const imuq_dronecan_solution_t s = good_solution();
    uint8_t out[64];
    size_t len = 99U;
    memset(out, CANARY, sizeof out);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_encode(&s, out, IMUQ_DRONECAN_SOLUTION_LEN - 1U, &len));
    TEST_ASSERT_EQUAL_UINT(0U, len);
    imuq_dronecan_raw_imu_t r;
    memset(&r, 0, sizeof r);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_raw_imu_encode(&r, out, IMUQ_DRONECAN_RAW_IMU_LEN - 1U, &len));
    const imuq_dronecan_mag2_t m = {0U, {0U, 0U, 0U}};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_mag2_encode(&m, out, 6U, &len));
    const imuq_dronecan_node_status_t st = {0U, 0U, 0U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_status_encode(&st, out, 6U, &len));
    imuq_dronecan_node_info_t in;
    memset(&in, 0, sizeof in);
    in.name = (const uint8_t *)"x";
    in.name_len = 1U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_info_encode(&in, out, IMUQ_DRONECAN_NODE_INFO_FIXED_LEN, &len));
    TEST_ASSERT_TRUE(all_bytes(out, sizeof out, CANARY));
}

static void test_bad_dc_encode_range(void)
{
    uint8_t out[64];
    size_t len = 99U;
    memset(out, CANARY, sizeof out);
    imuq_dronecan_node_status_t st = {0U, 4U, 0U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_node_status_encode(&st, out, 64U, &len));
    st.health = 0U;
    st.mode = 8U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_node_status_encode(&st, out, 64U, &len));
    st.mode = 0U;
    st.sub_mode = 8U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_node_status_encode(&st, out, 64U, &len));
    TEST_ASSERT_EQUAL_UINT(0U, len);
    imuq_dronecan_node_info_t in;
    memset(&in, 0, sizeof in);
    in.name = out;
    in.name_len = IMUQ_DRONECAN_NAME_MAX + 1U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_node_info_encode(&in, out, 64U, &len));
    in.name_len = 0U;
    in.certificate_len = 256U;
    in.certificate = out;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_node_info_encode(&in, out, 64U, &len));
    in.certificate_len = 3U;
    in.certificate = NULL;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_node_info_encode(&in, out, 64U, &len));
    TEST_ASSERT_TRUE(all_bytes(out, sizeof out, CANARY));
}

static void test_bad_dc_decode_null(void)
{
    uint8_t p[64] = {0};
    imuq_dronecan_solution_t s;
    imuq_dronecan_raw_imu_t r;
    imuq_dronecan_mag2_t m;
    imuq_dronecan_node_status_t st;
    imuq_dronecan_node_info_t in;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_decode(NULL, 29U, &s));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_solution_decode(p, 29U, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_raw_imu_decode(NULL, 47U, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_mag2_decode(p, 7U, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_status_decode(NULL, 7U, &st));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_info_decode(p, 41U, NULL));
    (void)m;
    (void)in;
}

static void test_bad_dc_decode_length(void)
{
    uint8_t p[IMUQ_DRONECAN_NODE_INFO_MAX_LEN + 8U];
    memset(p, 0, sizeof p);
    imuq_dronecan_solution_t s;
    memset(&s, CANARY, sizeof s);
    for (size_t n = 0U; n < IMUQ_DRONECAN_SOLUTION_LEN; n++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, n, &s));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, 29U + 19U, &s)); /* tail 9.5 */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, 29U + 20U, &s)); /* tail 10 */
    p[15] = 0x0FU; /* covariance length 15 > 9 */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, 64U, &s));
    p[15] = 0x09U; /* 9, but the payload ends inside the array */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_solution_decode(p, 20U, &s));
    TEST_ASSERT_TRUE(all_bytes(&s, sizeof s, CANARY));
    memset(p, 0, sizeof p);
    imuq_dronecan_raw_imu_t r;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_raw_imu_decode(p, 46U, &r));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_raw_imu_decode(p, 47U + 73U, &r));
    imuq_dronecan_mag2_t m;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_mag2_decode(p, 6U, &m));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_mag2_decode(p, 8U, &m));
    imuq_dronecan_node_status_t st;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_status_decode(p, 6U, &st));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_status_decode(p, 8U, &st));
    imuq_dronecan_node_info_t in;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_info_decode(p, 40U, &in));
    p[40] = 10U; /* certificate of 10 bytes, only 5 there */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_info_decode(p, 46U, &in));
    p[40] = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_node_info_decode(p, 41U + 81U, &in));
}

static void test_bad_dc_transfer_range(void)
{
    imuq_can_frame_t f[2];
    memset(f, CANARY, sizeof f);
    size_t n = 99U;
    const uint8_t p[1] = {0};
    imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_MESSAGE, 341U, 0U, 32U, 42U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    t.priority = 0U;
    t.source_node_id = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    t.source_node_id = 128U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    t.source_node_id = 1U;
    t.transfer_id = 32U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    t.transfer_id = 0U;
    t.kind = IMUQ_DRONECAN_KIND_REQUEST;
    t.dest_node_id = 5U;
    t.data_type_id = 256U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    t.data_type_id = 1U;
    t.dest_node_id = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    t.kind = (imuq_dronecan_kind_t)7;
    t.dest_node_id = 5U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_encode_transfer(&t, p, 1U, f, 2U, &n));
    uint32_t id = 0xDEADU;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_dronecan_make_id(&t, &id));
    TEST_ASSERT_EQUAL_HEX(0xDEADU, id);
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_TRUE(all_bytes(f, sizeof f, CANARY));
}

static void test_bad_dc_transfer_length(void)
{
    imuq_can_frame_t f[4];
    memset(f, CANARY, sizeof f);
    size_t n = 99U;
    uint8_t p[40] = {0};
    const imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_MESSAGE, 1000U, 1U, 16U, 42U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_encode_transfer(&t, p, 29U, f, 4U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_TRUE(all_bytes(f, sizeof f, CANARY));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_encode_transfer(&t, NULL, 3U, f, 4U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_encode_transfer(NULL, p, 3U, f, 4U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_encode_transfer(&t, p, 3U, NULL, 4U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_encode_transfer(&t, p, 3U, f, 4U, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_make_id(NULL, NULL));
}

typedef struct dc_rx_fx {
    imuq_dronecan_rx_t rx;
    imuq_dronecan_rx_slot_t slot;
    uint8_t buf[16];
    imuq_dronecan_rx_type_t type;
} dc_rx_fx_t;

static void dc_rx_setup(dc_rx_fx_t *fx, uint8_t local)
{
    fx->type.kind = IMUQ_DRONECAN_KIND_MESSAGE;
    fx->type.data_type_id = IMUQ_DRONECAN_SOLUTION_ID;
    fx->type.signature = IMUQ_DRONECAN_SOLUTION_SIGNATURE;
    fx->slot.buf = fx->buf;
    fx->slot.capacity = sizeof fx->buf;
    const imuq_dronecan_rx_config_t c = {&fx->type, 1U, local, &fx->slot, 1U};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_rx_init(&fx->rx, &c));
}

static imuq_can_frame_t dc_frame(uint32_t id, uint8_t len, uint8_t tail)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.extended = true;
    f.len = len;
    if (len > 0U) {
        f.data[len - 1U] = tail;
    }
    return f;
}

#define SOL_ID ((16U << 24) | (1000U << 8) | 42U)

static void test_bad_dc_rx_config(void)
{
    dc_rx_fx_t fx;
    fx.slot.buf = fx.buf;
    fx.slot.capacity = sizeof fx.buf;
    fx.type.kind = IMUQ_DRONECAN_KIND_MESSAGE;
    imuq_dronecan_rx_config_t c = {&fx.type, 1U, 0U, &fx.slot, 1U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_rx_init(NULL, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_rx_init(&fx.rx, NULL));
    c.types = NULL;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_rx_init(&fx.rx, &c));
    c.types = &fx.type;
    c.slot_count = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_rx_init(&fx.rx, &c));
    c.slot_count = 1U;
    c.local_node_id = 128U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_rx_init(&fx.rx, &c));
    c.local_node_id = 0U;
    fx.slot.capacity = 6U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_rx_init(&fx.rx, &c));
    /* Not ready after a failed init. */
    const imuq_can_frame_t f = dc_frame(SOL_ID, 1U, 0xC0U);
    imuq_dronecan_rx_transfer_t tr;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_rx_accept(NULL, &f, 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_rx_accept(&fx.rx, NULL, 0U, &tr));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, NULL));
}

static void test_bad_dc_rx_malformed(void)
{
    dc_rx_fx_t fx;
    dc_rx_setup(&fx, 0U);
    imuq_dronecan_rx_transfer_t tr;
    memset(&tr, CANARY, sizeof tr);
    imuq_can_frame_t f = dc_frame(0x123U, 8U, 0xC0U);
    f.extended = false;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 8U, 0xC0U);
    f.fd = true;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 0U, 0U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 8U, 0xC0U);
    f.len = 9U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 2U, 0x80U); /* a start frame with no room for the CRC */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    /* A short frame in the middle of a transfer. */
    f = dc_frame(SOL_ID, 8U, 0x80U);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 5U, 0x20U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    TEST_ASSERT_EQUAL_UINT(6U, fx.rx.stats.malformed);
    TEST_ASSERT_TRUE(all_bytes(&tr, sizeof tr, CANARY));
}

static void test_bad_dc_rx_unknown(void)
{
    dc_rx_fx_t fx;
    dc_rx_setup(&fx, 42U);
    imuq_dronecan_rx_transfer_t tr;
    memset(&tr, CANARY, sizeof tr);
    imuq_can_frame_t f = dc_frame((16U << 24) | (1000U << 8) | 0U, 8U, 0xC0U); /* anonymous */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame((16U << 24) | (1001U << 8) | 9U, 8U, 0xC0U); /* type not in the table */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame((16U << 24) | (1U << 16) | 0x8000U | (41U << 8) | 0x80U | 9U, 1U, 0xC0U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_UNKNOWN_ID, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    TEST_ASSERT_EQUAL_UINT(3U, fx.rx.stats.unknown);
    TEST_ASSERT_TRUE(all_bytes(&tr, sizeof tr, CANARY));
}

static void test_bad_dc_rx_sequence(void)
{
    dc_rx_fx_t fx;
    dc_rx_setup(&fx, 0U);
    imuq_dronecan_rx_transfer_t tr;
    imuq_can_frame_t f = dc_frame(SOL_ID, 8U, 0xA0U); /* start with toggle 1 */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 8U, 0x20U); /* continuation, nothing open */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 8U, 0x81U);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 8U, 0x22U); /* another transfer ID */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    TEST_ASSERT_EQUAL_UINT(3U, fx.rx.stats.sequence);
}

static void test_bad_dc_rx_crc(void)
{
    dc_rx_fx_t fx;
    dc_rx_setup(&fx, 0U);
    imuq_dronecan_rx_transfer_t tr;
    memset(&tr, CANARY, sizeof tr);
    imuq_can_frame_t f = dc_frame(SOL_ID, 8U, 0x80U);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    f = dc_frame(SOL_ID, 3U, 0x60U); /* CRC 0x0000 cannot match */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CRC, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
    TEST_ASSERT_EQUAL_UINT(1U, fx.rx.stats.crc);
    TEST_ASSERT_TRUE(all_bytes(&tr, sizeof tr, CANARY));
}

static void test_bad_dc_rx_overflow(void)
{
    dc_rx_fx_t fx;
    dc_rx_setup(&fx, 0U); /* 16-byte buffer */
    imuq_dronecan_rx_transfer_t tr;
    imuq_can_frame_t f = dc_frame(SOL_ID, 8U, 0x80U);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr)); /* 5 */
    f = dc_frame(SOL_ID, 8U, 0x20U);
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_PENDING, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr)); /* 12 */
    f = dc_frame(SOL_ID, 8U, 0x00U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr)); /* 19 */
    TEST_ASSERT_EQUAL_UINT(1U, fx.rx.stats.overflow);
    f = dc_frame(SOL_ID, 8U, 0x20U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_SEQUENCE, imuq_dronecan_rx_accept(&fx.rx, &f, 0U, &tr));
}

static void test_bad_dc_node_config(void)
{
    imuq_dronecan_node_t node;
    imuq_dronecan_node_config_t c = imuq_dronecan_node_default_config;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_init(NULL, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_init(&node, NULL));
    c.node_id = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    c.node_id = 128U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    c = imuq_dronecan_node_default_config;
    c.priority = 32U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    c = imuq_dronecan_node_default_config;
    c.status_period_us = 1999U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    c.status_period_us = 1000001U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    c = imuq_dronecan_node_default_config;
    c.name = NULL;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    c.name = "";
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    static const char long_name[] = "0123456789012345678901234567890123456789"
                                    "01234567890123456789012345678901234567890";
    c.name = long_name; /* 81 characters */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_dronecan_node_init(&node, &c));
    /* Not ready: every call says so and writes no frame. */
    imuq_can_frame_t f[20];
    size_t n = 99U;
    const imuq_dronecan_solution_t s = good_solution();
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_dronecan_node_publish_solution(&node, &s, f, 20U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_dronecan_node_status_step(&node, 0U, 0U, 0U, f, 20U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_dronecan_node_handle_frame(&node, &f[0], 0U, 0U, 0U, f, 20U, &n));
}

static void test_bad_dc_node_null(void)
{
    imuq_dronecan_node_t node;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_init(&node, &imuq_dronecan_node_default_config));
    imuq_can_frame_t f[20];
    size_t n = 99U;
    const imuq_dronecan_solution_t s = good_solution();
    const imuq_dronecan_raw_imu_t r = {0U, 0U, {0U, 0U, 0U}, {0U, 0U, 0U}, {0U, 0U, 0U}, {0U, 0U, 0U}};
    const imuq_dronecan_mag2_t m = {0U, {0U, 0U, 0U}};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_publish_solution(NULL, &s, f, 20U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_publish_solution(&node, NULL, f, 20U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_publish_raw_imu(&node, &r, NULL, 20U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_publish_mag2(&node, &m, f, 20U, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_status_step(NULL, 0U, 0U, 0U, f, 20U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_dronecan_node_handle_frame(&node, NULL, 0U, 0U, 0U, f, 20U, &n));
    /* Nothing was consumed: the first publish still uses transfer ID 0. */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_dronecan_node_publish_solution(&node, &s, f, 20U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, f[0].data[7] & 0x1FU);
}

/* ---- CANopen ----------------------------------------------------------------------------- */

static imuq_can_frame_t co_frame(uint32_t id, uint8_t len)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.len = len;
    return f;
}

static void co_ready(imuq_canopen_device_t *dev)
{
    imuq_can_frame_t out[8];
    size_t n = 0U;
    const imuq_canopen_values_t v = {{16384, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_canopen_init(dev, &imuq_canopen_default_config));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_canopen_step(dev, 0U, &v, out, 8U, &n));
}

static void test_bad_co_init_config(void)
{
    imuq_canopen_device_t dev;
    imuq_canopen_config_t c = imuq_canopen_default_config;
    c.node_id = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    c.node_id = 128U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    c = imuq_canopen_default_config;
    c.tpdo[1].trans_type = 250U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    c = imuq_canopen_default_config;
    c.tpdo[0].map_count = 9U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    c = imuq_canopen_default_config;
    c.tpdo[0].map[0] = 0x10000020U; /* not mappable */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    c = imuq_canopen_default_config;
    c.tpdo[2].map_count = 5U;
    c.tpdo[2].map[3] = 0x20030110U;
    c.tpdo[2].map[4] = 0x20030110U; /* 80 bits */
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    c = imuq_canopen_default_config;
    c.tpdo[3].cob_id = 0x2000048AU;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_CONFIG, imuq_canopen_init(&dev, &c));
    /* Not ready after a failed init: every call says so. */
    imuq_can_frame_t out[8];
    size_t n = 99U;
    const imuq_canopen_values_t v = {{16384, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_canopen_step(&dev, 0U, &v, out, 8U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    const imuq_can_frame_t f = co_frame(0x000U, 2U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NOT_INIT, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
}

static void test_bad_co_null(void)
{
    imuq_canopen_device_t dev;
    co_ready(&dev);
    imuq_can_frame_t out[8];
    size_t n = 99U;
    const imuq_canopen_values_t v = {{16384, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0U, 0U, 0U};
    const imuq_can_frame_t f = co_frame(0x000U, 2U);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_init(NULL, &imuq_canopen_default_config));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_init(&dev, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_step(&dev, 0U, NULL, out, 8U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_step(NULL, 0U, &v, out, 8U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_step(&dev, 0U, &v, NULL, 8U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_step(&dev, 0U, &v, out, 8U, NULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_handle_frame(&dev, NULL, 0U, out, 8U, &n));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_handle_frame(NULL, &f, 0U, out, 8U, &n));
    uint32_t val = 0xDEADU;
    uint8_t size = 9U;
    TEST_ASSERT_EQUAL_HEX(IMUQ_CANOPEN_ABORT_NO_OBJECT, imuq_canopen_od_read(NULL, 0x1000U, 0U, &val, &size));
    TEST_ASSERT_EQUAL_HEX(IMUQ_CANOPEN_ABORT_NO_OBJECT, imuq_canopen_od_read(&dev, 0x1000U, 0U, NULL, &size));
    TEST_ASSERT_EQUAL_HEX(IMUQ_CANOPEN_ABORT_NO_SUBINDEX, imuq_canopen_od_read(&dev, 0x1000U, 1U, &val, &size));
    TEST_ASSERT_EQUAL_HEX(0xDEADU, val);
    TEST_ASSERT_EQUAL_UINT(9U, size);
}

static void test_bad_co_frame_length(void)
{
    imuq_canopen_device_t dev;
    co_ready(&dev);
    const imuq_canopen_device_t before = dev;
    imuq_can_frame_t out[8];
    size_t n = 99U;
    imuq_can_frame_t f = co_frame(0x000U, 1U); /* NMT of 1 byte */
    f.data[0] = IMUQ_CANOPEN_NMT_START;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
    f.len = 3U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
    f = co_frame(0x60AU, 7U); /* SDO of 7 bytes */
    f.data[0] = 0x40U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
    f.len = 8U;
    f.extended = true;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
    f.extended = false;
    f.fd = true;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
    f.fd = false;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 3U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
    TEST_ASSERT_EQUAL_INT(IMUQ_CANOPEN_STATE_PRE_OPERATIONAL, dev.state);
    TEST_ASSERT_EQUAL_UINT(before.sdo_requests, dev.sdo_requests);
    const imuq_canopen_values_t v = {{16384, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0U, 0U, 0U};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_step(&dev, 1000U, &v, out, 5U, &n));
    TEST_ASSERT_EQUAL_UINT(0U, n);
}

static void test_bad_co_nmt_unknown(void)
{
    imuq_canopen_device_t dev;
    co_ready(&dev);
    imuq_can_frame_t out[8];
    size_t n = 99U;
    const uint8_t bad[] = {0x00U, 0x03U, 0x7FU, 0x83U, 0xFFU};
    for (size_t i = 0U; i < sizeof bad; i++) {
        imuq_can_frame_t f = co_frame(0x000U, 2U);
        f.data[0] = bad[i];
        f.data[1] = 0U;
        TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
        TEST_ASSERT_EQUAL_UINT(0U, n);
        TEST_ASSERT_EQUAL_INT(IMUQ_CANOPEN_STATE_PRE_OPERATIONAL, dev.state);
    }
}

static void test_bad_co_foreign_id(void)
{
    imuq_canopen_device_t dev;
    co_ready(&dev);
    imuq_can_frame_t out[8];
    size_t n = 99U;
    const uint32_t ids[] = {0x60BU, 0x58AU, 0x18AU, 0x70AU, 0x7FFU, 0x001U};
    for (size_t i = 0U; i < sizeof ids / sizeof ids[0]; i++) {
        imuq_can_frame_t f = co_frame(ids[i], 8U);
        f.data[0] = 0x40U;
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &n));
        TEST_ASSERT_EQUAL_UINT(0U, n);
    }
    TEST_ASSERT_EQUAL_UINT(0U, dev.sdo_requests);
}

static void test_bad_co_values_nonfinite(void)
{
    imuq_canopen_values_t v;
    const float q[4] = {1.0f, 0.0f, INFINITY, 0.0f};
    const float e[3] = {NAN, 0.0f, 0.0f};
    const float g[3] = {0.0f, -INFINITY, 0.0f};
    const float a[3] = {0.0f, 0.0f, NAN};
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED, imuq_canopen_values_from_f32(&v, q, e, g, a, 0U, 0U, 0U));
    TEST_ASSERT_EQUAL_INT(16384, v.quat[0]);
    TEST_ASSERT_EQUAL_INT(0, v.quat[2]);
    TEST_ASSERT_EQUAL_INT(0, v.euler[0]);
    TEST_ASSERT_EQUAL_INT(0, v.gyr[1]);
    TEST_ASSERT_EQUAL_INT(0, v.acc[2]);
}

static void test_bad_co_values_null(void)
{
    imuq_canopen_values_t v;
    memset(&v, CANARY, sizeof v);
    const float q[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    const float z[3] = {0.0f, 0.0f, 0.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_values_from_f32(NULL, q, z, z, z, 0U, 0U, 0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_values_from_f32(&v, NULL, z, z, z, 0U, 0U, 0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_values_from_f32(&v, q, NULL, z, z, 0U, 0U, 0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_values_from_f32(&v, q, z, NULL, z, 0U, 0U, 0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_NULL, imuq_canopen_values_from_f32(&v, q, z, z, NULL, 0U, 0U, 0U));
    TEST_ASSERT_TRUE(all_bytes(&v, sizeof v, CANARY));
}

int main(void)
{
    imuq_test_begin("test_bad_bus");
    RUN_TEST(test_bad_dc_f16_nonfinite);
    RUN_TEST(test_bad_dc_fill_nonfinite);
    RUN_TEST(test_bad_dc_fill_null);
    RUN_TEST(test_bad_dc_encode_null);
    RUN_TEST(test_bad_dc_encode_length);
    RUN_TEST(test_bad_dc_encode_range);
    RUN_TEST(test_bad_dc_decode_null);
    RUN_TEST(test_bad_dc_decode_length);
    RUN_TEST(test_bad_dc_transfer_range);
    RUN_TEST(test_bad_dc_transfer_length);
    RUN_TEST(test_bad_dc_rx_config);
    RUN_TEST(test_bad_dc_rx_malformed);
    RUN_TEST(test_bad_dc_rx_unknown);
    RUN_TEST(test_bad_dc_rx_sequence);
    RUN_TEST(test_bad_dc_rx_crc);
    RUN_TEST(test_bad_dc_rx_overflow);
    RUN_TEST(test_bad_dc_node_config);
    RUN_TEST(test_bad_dc_node_null);
    RUN_TEST(test_bad_co_init_config);
    RUN_TEST(test_bad_co_null);
    RUN_TEST(test_bad_co_frame_length);
    RUN_TEST(test_bad_co_nmt_unknown);
    RUN_TEST(test_bad_co_foreign_id);
    RUN_TEST(test_bad_co_values_nonfinite);
    RUN_TEST(test_bad_co_values_null);
    return imuq_test_end();
}
