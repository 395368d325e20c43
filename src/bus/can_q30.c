/* Integer entry point of the imuq CAN codec (include/imuq/can_q30.h): the classic frames of
 * imuq_can_encode from fixed-point values, integer arithmetic only (no float, no libm), so
 * that an integer-only firmware links no float helper. The IDs, data IDs and CRCs come from
 * the public functions of can.c and can_crc.c (integer-only themselves); the bytes are packed
 * with shifts, little-endian, as docs/can-protocol.md specifies. */
#include "imuq/can_q30.h"

#include <stddef.h>

#include "../math/fixed_internal.h"

/* Byte positions of the classic messages (docs/can-protocol.md). */
#define POS_CRC 0U
#define POS_COUNTER 1U
#define POS_SIG0 2U
#define ST_POS_FLAGS 2U
#define ST_POS_REJECTED 4U
#define ST_POS_ERRORS 5U
#define ST_POS_SAMPLES 6U
#define ST_COUNT_MAX 255U
#define COUNTER_MASK 0x0FU

/* raw = x * M / 2^N per signal. 18000 / pi * 2^19 rounded (relative error 2e-11). */
#define EULER_M 3003948965U
#define EULER_N 48U
#define QUAT_M 1U
#define QUAT_N 16U
#define GYRO_M 1000U
#define GYRO_N 25U
#define ACCEL_M 100U
#define ACCEL_N 16U

/* x * m / 2^n rounded to nearest (ties away from zero), saturated to +-32767. */
static int32_t raw16(int32_t x, uint32_t m, unsigned n, bool *saturated)
{
    const int32_t r = fx_scale_round(x, m, n);
    if (r > IMUQ_CAN_RAW_MAX) {
        *saturated = true;
        return IMUQ_CAN_RAW_MAX;
    }
    if (r < IMUQ_CAN_RAW_MIN) {
        *saturated = true;
        return IMUQ_CAN_RAW_MIN;
    }
    return r;
}

/* n little-endian bytes of v at d[pos]. */
static void put_le(uint8_t *d, unsigned pos, uint32_t v, unsigned n)
{
    for (unsigned i = 0U; i < n; i++) {
        d[pos + i] = (uint8_t)((v >> (8U * i)) & 0xFFU);
    }
}

/* A raw value in [-32767, 32767] as its 16-bit two's complement pattern. */
static void put_raw16(uint8_t *d, unsigned pos, int32_t v)
{
    put_le(d, pos, (uint32_t)(v < 0 ? v + 65536 : v), 2U);
}

static void put_three(uint8_t *d, int32_t a, int32_t b, int32_t c, uint32_t m, unsigned n,
                      bool *saturated)
{
    put_raw16(d, POS_SIG0, raw16(a, m, n, saturated));
    put_raw16(d, POS_SIG0 + 2U, raw16(b, m, n, saturated));
    put_raw16(d, POS_SIG0 + 4U, raw16(c, m, n, saturated));
}

static uint8_t count8(uint32_t v, bool *saturated)
{
    if (v > ST_COUNT_MAX) {
        *saturated = true;
        return (uint8_t)ST_COUNT_MAX;
    }
    return (uint8_t)v;
}

imuq_status_t imuq_can_encode_q30(const imuq_can_addr_t *addr, imuq_can_msg_t msg,
                                  uint8_t counter, const imuq_can_values_q30_t *values,
                                  imuq_can_frame_t *out)
{
    if (addr == NULL || values == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if ((unsigned)msg >= (unsigned)IMUQ_CAN_MSG_FD_STATE || addr->node_id > IMUQ_CAN_MAX_NODE) {
        return IMUQ_ERR_RANGE;
    }
    const uint32_t max_id = addr->extended ? IMUQ_CAN_MAX_EXT_ID : IMUQ_CAN_MAX_STD_ID;
    const uint32_t id = imuq_can_id(addr->base_id, msg, addr->node_id);
    if (addr->base_id > max_id || id > max_id) {
        return IMUQ_ERR_RANGE;
    }

    bool saturated = false;
    uint8_t *d = out->data;
    for (unsigned i = 0U; i < IMUQ_CAN_MAX_DLEN; i++) {
        d[i] = 0U;
    }
    out->id = id;
    out->extended = addr->extended;
    out->fd = false;
    out->len = (uint8_t)IMUQ_CAN_CLASSIC_LEN;

    switch (msg) {
    case IMUQ_CAN_MSG_QUAT:
        put_raw16(d, 0U, raw16(values->quat.w, QUAT_M, QUAT_N, &saturated));
        put_raw16(d, 2U, raw16(values->quat.x, QUAT_M, QUAT_N, &saturated));
        put_raw16(d, 4U, raw16(values->quat.y, QUAT_M, QUAT_N, &saturated));
        put_raw16(d, 6U, raw16(values->quat.z, QUAT_M, QUAT_N, &saturated));
        return saturated ? IMUQ_INFO_SATURATED : IMUQ_OK; /* QUAT is unprotected */
    case IMUQ_CAN_MSG_EULER:
        put_three(d, values->euler.roll, values->euler.pitch, values->euler.yaw, EULER_M,
                  EULER_N, &saturated);
        break;
    case IMUQ_CAN_MSG_GYRO:
        put_three(d, values->gyr_rad_s.x, values->gyr_rad_s.y, values->gyr_rad_s.z, GYRO_M,
                  GYRO_N, &saturated);
        break;
    case IMUQ_CAN_MSG_ACCEL:
        put_three(d, values->acc_m_s2.x, values->acc_m_s2.y, values->acc_m_s2.z, ACCEL_M,
                  ACCEL_N, &saturated);
        break;
    case IMUQ_CAN_MSG_STATUS:
    default:
        put_le(d, ST_POS_FLAGS, values->flags & 0xFFFFU, 2U);
        d[ST_POS_REJECTED] = count8(values->rejected_samples, &saturated);
        d[ST_POS_ERRORS] = count8(values->errors, &saturated);
        put_le(d, ST_POS_SAMPLES, values->sample_count & 0xFFFFU, 2U);
        break;
    }
    d[POS_COUNTER] = (uint8_t)(counter & COUNTER_MASK);
    /* E2E: CRC-8 over the data ID (low byte first) and bytes 1..7. */
    const uint16_t data_id = imuq_can_data_id(msg, addr->node_id);
    uint8_t buf[2U + IMUQ_CAN_CLASSIC_LEN - 1U];
    put_le(buf, 0U, data_id, 2U);
    for (unsigned i = 1U; i < IMUQ_CAN_CLASSIC_LEN; i++) {
        buf[1U + i] = d[i];
    }
    d[POS_CRC] = imuq_crc8_sae_j1850(buf, sizeof buf);
    return saturated ? IMUQ_INFO_SATURATED : IMUQ_OK;
}
