/* The imuq CAN message set: encoder, transmit scheduler, decoder (see include/imuq/can.h and
 * docs/can-protocol.md). Every byte is packed with shifts, little-endian, so the code does
 * not depend on the host's byte order; float bits are read with IMUQ_MEMCPY into a uint32_t. */
#include "imuq/can.h"

#include "../math/imuq_math.h"
#include "../math/imuq_mem.h"

/* Byte positions shared by the protected classic messages. */
#define POS_CRC 0U
#define POS_COUNTER 1U
#define POS_SIG0 2U /* first int16 signal */
#define COUNTER_MASK 0x0FU
#define FD_COUNTER_MASK 0xFFU

/* FD_STATE layout (byte offsets). */
#define FD_POS_CRC 0U
#define FD_POS_COUNTER 4U
#define FD_POS_FLAGS 6U
#define FD_POS_TIME 8U
#define FD_POS_QUAT 12U
#define FD_POS_EULER 28U
#define FD_POS_GYRO 40U
#define FD_POS_ACCEL 52U
#define FD_CRC_FROM 4U /* the CRC covers bytes 4..63 */

/* STATUS layout. */
#define ST_POS_FLAGS 2U
#define ST_POS_REJECTED 4U
#define ST_POS_ERRORS 5U
#define ST_POS_SAMPLES 6U
#define ST_COUNT_MAX 255U

#define DATA_ID_BASE 0x5000U
#define RAD_TO_CDEG (18000.0f / IMUQ_PI_F)
#define CDEG_TO_RAD (IMUQ_PI_F / 18000.0f)

/* Encoder problems, accumulated over one frame. */
#define ENC_SATURATED 1U
#define ENC_NOT_FINITE 2U

/* ---- byte packing ------------------------------------------------------------------------ */

static void put_u16(uint8_t *d, unsigned pos, uint32_t v)
{
    d[pos] = (uint8_t)(v & 0xFFU);
    d[pos + 1U] = (uint8_t)((v >> 8) & 0xFFU);
}

static void put_u32(uint8_t *d, unsigned pos, uint32_t v)
{
    d[pos] = (uint8_t)(v & 0xFFU);
    d[pos + 1U] = (uint8_t)((v >> 8) & 0xFFU);
    d[pos + 2U] = (uint8_t)((v >> 16) & 0xFFU);
    d[pos + 3U] = (uint8_t)((v >> 24) & 0xFFU);
}

static uint32_t get_u16(const uint8_t *d, unsigned pos)
{
    return (uint32_t)d[pos] | ((uint32_t)d[pos + 1U] << 8);
}

static uint32_t get_u32(const uint8_t *d, unsigned pos)
{
    return (uint32_t)d[pos] | ((uint32_t)d[pos + 1U] << 8) | ((uint32_t)d[pos + 2U] << 16) |
           ((uint32_t)d[pos + 3U] << 24);
}

/* Two's complement int16 from its bits, without implementation-defined conversions. */
static int32_t get_i16(const uint8_t *d, unsigned pos)
{
    const uint32_t u = get_u16(d, pos);
    return ((u & 0x8000U) != 0U) ? (int32_t)u - 65536 : (int32_t)u;
}

static void put_i16(uint8_t *d, unsigned pos, int32_t v)
{
    /* v is in [-32767, 32767]; adding 65536 to a negative value gives its 16-bit pattern. */
    put_u16(d, pos, (uint32_t)(v < 0 ? v + 65536 : v));
}

static uint32_t float_bits(float f)
{
    uint32_t u;
    IMUQ_MEMCPY(&u, &f, sizeof u);
    return u;
}

static float bits_float(uint32_t u)
{
    float f;
    IMUQ_MEMCPY(&f, &u, sizeof f);
    return f;
}

/* physical * inv_scale rounded to nearest (ties away from zero), saturated to +-32767. */
static int32_t to_raw16(float physical, float inv_scale, unsigned *problems)
{
    if (!IMUQ_ISFINITE(physical)) {
        *problems |= ENC_NOT_FINITE;
        return 0;
    }
    const float x = physical * inv_scale;
    const float r = (x >= 0.0f) ? x + 0.5f : x - 0.5f;
    if (r >= 32768.0f) {
        *problems |= ENC_SATURATED;
        return IMUQ_CAN_RAW_MAX;
    }
    if (r <= -32768.0f) {
        *problems |= ENC_SATURATED;
        return IMUQ_CAN_RAW_MIN;
    }
    return (int32_t)r; /* truncation toward zero completes the rounding */
}

static float finite_or_zero(float f, unsigned *problems)
{
    if (!IMUQ_ISFINITE(f)) {
        *problems |= ENC_NOT_FINITE;
        return 0.0f;
    }
    return f;
}

static bool quat_finite(imuq_quat_f32_t q)
{
    return IMUQ_ISFINITE(q.w) && IMUQ_ISFINITE(q.x) && IMUQ_ISFINITE(q.y) && IMUQ_ISFINITE(q.z);
}

static imuq_quat_f32_t quat_identity(void)
{
    imuq_quat_f32_t q = {1.0f, 0.0f, 0.0f, 0.0f};
    return q;
}

static uint32_t sat_count(uint32_t v, unsigned *problems)
{
    if (v > ST_COUNT_MAX) {
        *problems |= ENC_SATURATED;
        return ST_COUNT_MAX;
    }
    return v;
}

static imuq_status_t problems_status(unsigned problems)
{
    if ((problems & ENC_NOT_FINITE) != 0U) {
        return IMUQ_INFO_REPLACED;
    }
    if ((problems & ENC_SATURATED) != 0U) {
        return IMUQ_INFO_SATURATED;
    }
    return IMUQ_OK;
}

/* ---- message set ------------------------------------------------------------------------- */

imuq_can_values_t imuq_can_values_zero(void)
{
    imuq_can_values_t v;
    v.quat = quat_identity();
    v.euler.roll = 0.0f;
    v.euler.pitch = 0.0f;
    v.euler.yaw = 0.0f;
    v.gyr_rad_s.x = 0.0f;
    v.gyr_rad_s.y = 0.0f;
    v.gyr_rad_s.z = 0.0f;
    v.acc_m_s2 = v.gyr_rad_s;
    v.flags = 0U;
    v.rejected_samples = 0U;
    v.errors = 0U;
    v.sample_count = 0U;
    v.timestamp_us = 0U;
    return v;
}

static bool msg_valid(imuq_can_msg_t msg)
{
    return (unsigned)msg < (unsigned)IMUQ_CAN_MSG_COUNT;
}

const char *imuq_can_msg_name(imuq_can_msg_t msg)
{
    static const char *const names[IMUQ_CAN_MSG_COUNT] = {
        "IMUQ_QUAT", "IMUQ_EULER", "IMUQ_GYRO", "IMUQ_ACCEL", "IMUQ_STATUS", "IMUQ_FD_STATE"};
    return msg_valid(msg) ? names[msg] : "?";
}

uint8_t imuq_can_msg_len(imuq_can_msg_t msg)
{
    if (!msg_valid(msg)) {
        return 0U;
    }
    return (msg == IMUQ_CAN_MSG_FD_STATE) ? (uint8_t)IMUQ_CAN_FD_LEN
                                          : (uint8_t)IMUQ_CAN_CLASSIC_LEN;
}

uint32_t imuq_can_id(uint32_t base_id, imuq_can_msg_t msg, uint8_t node_id)
{
    return base_id + 0x10U * (uint32_t)msg + (uint32_t)node_id;
}

uint16_t imuq_can_data_id(imuq_can_msg_t msg, uint8_t node_id)
{
    return (uint16_t)((DATA_ID_BASE + 0x100U * ((uint32_t)msg & 0xFFU) + (uint32_t)node_id) &
                      0xFFFFU);
}

/* Rolling counter range of msg: 4 bits (classic), 8 bits (FD_STATE). */
static uint32_t counter_mask(imuq_can_msg_t msg)
{
    uint32_t mask = COUNTER_MASK;
    if (msg == IMUQ_CAN_MSG_FD_STATE) {
        mask = FD_COUNTER_MASK;
    }
    return mask;
}

static uint32_t max_id(bool extended)
{
    return extended ? IMUQ_CAN_MAX_EXT_ID : IMUQ_CAN_MAX_STD_ID;
}

static bool block_fits(uint32_t base_id, bool extended)
{
    return base_id <= max_id(extended) - (IMUQ_CAN_ID_SPAN - 1U);
}

/* CRC-8 of a protected classic message: data ID (low, high), then bytes 1..7. */
static uint8_t classic_crc(const uint8_t *d, uint16_t data_id)
{
    uint8_t buf[2U + IMUQ_CAN_CLASSIC_LEN - 1U];
    buf[0] = (uint8_t)(data_id & 0xFFU);
    buf[1] = (uint8_t)(data_id >> 8);
    for (unsigned i = 1U; i < IMUQ_CAN_CLASSIC_LEN; i++) {
        buf[1U + i] = d[i];
    }
    return imuq_crc8_sae_j1850(buf, sizeof buf);
}

/* CRC-32 of FD_STATE: data ID (low, high), then bytes 4..63. */
static uint32_t fd_crc(const uint8_t *d, uint16_t data_id)
{
    uint8_t buf[2U + IMUQ_CAN_FD_LEN - FD_CRC_FROM];
    buf[0] = (uint8_t)(data_id & 0xFFU);
    buf[1] = (uint8_t)(data_id >> 8);
    for (unsigned i = FD_CRC_FROM; i < IMUQ_CAN_FD_LEN; i++) {
        buf[2U + i - FD_CRC_FROM] = d[i];
    }
    return imuq_crc32_autosar(buf, sizeof buf);
}

/* ---- encoder ----------------------------------------------------------------------------- */

static void encode_vec3_i16(uint8_t *d, imuq_vec3_f32_t v, float inv_scale, unsigned *problems)
{
    put_i16(d, POS_SIG0, to_raw16(v.x, inv_scale, problems));
    put_i16(d, POS_SIG0 + 2U, to_raw16(v.y, inv_scale, problems));
    put_i16(d, POS_SIG0 + 4U, to_raw16(v.z, inv_scale, problems));
}

static void put_f32(uint8_t *d, unsigned pos, float f, unsigned *problems)
{
    put_u32(d, pos, float_bits(finite_or_zero(f, problems)));
}

static void encode_fd(uint8_t *d, uint8_t counter, const imuq_can_values_t *v, unsigned *problems)
{
    imuq_quat_f32_t q = v->quat;
    if (!quat_finite(q)) {
        *problems |= ENC_NOT_FINITE;
        q = quat_identity();
    }
    d[FD_POS_COUNTER] = counter;
    put_u16(d, FD_POS_FLAGS, v->flags & 0xFFFFU);
    put_u32(d, FD_POS_TIME, v->timestamp_us);
    put_f32(d, FD_POS_QUAT, q.w, problems);
    put_f32(d, FD_POS_QUAT + 4U, q.x, problems);
    put_f32(d, FD_POS_QUAT + 8U, q.y, problems);
    put_f32(d, FD_POS_QUAT + 12U, q.z, problems);
    put_f32(d, FD_POS_EULER, v->euler.roll, problems);
    put_f32(d, FD_POS_EULER + 4U, v->euler.pitch, problems);
    put_f32(d, FD_POS_EULER + 8U, v->euler.yaw, problems);
    put_f32(d, FD_POS_GYRO, v->gyr_rad_s.x, problems);
    put_f32(d, FD_POS_GYRO + 4U, v->gyr_rad_s.y, problems);
    put_f32(d, FD_POS_GYRO + 8U, v->gyr_rad_s.z, problems);
    put_f32(d, FD_POS_ACCEL, v->acc_m_s2.x, problems);
    put_f32(d, FD_POS_ACCEL + 4U, v->acc_m_s2.y, problems);
    put_f32(d, FD_POS_ACCEL + 8U, v->acc_m_s2.z, problems);
}

imuq_status_t imuq_can_encode(const imuq_can_addr_t *addr, imuq_can_msg_t msg, uint8_t counter,
                              const imuq_can_values_t *values, imuq_can_frame_t *out)
{
    if (addr == NULL || values == NULL || out == NULL) {
        return IMUQ_ERR_NULL;
    }
    if (!msg_valid(msg) || addr->node_id > IMUQ_CAN_MAX_NODE) {
        return IMUQ_ERR_RANGE;
    }
    const uint32_t id = imuq_can_id(addr->base_id, msg, addr->node_id);
    if (addr->base_id > max_id(addr->extended) || id > max_id(addr->extended)) {
        return IMUQ_ERR_RANGE;
    }

    unsigned problems = 0U;
    uint8_t *d = out->data;
    for (unsigned i = 0U; i < IMUQ_CAN_MAX_DLEN; i++) {
        d[i] = 0U;
    }
    out->id = id;
    out->extended = addr->extended;
    out->fd = (msg == IMUQ_CAN_MSG_FD_STATE);
    out->len = imuq_can_msg_len(msg);

    const uint16_t data_id = imuq_can_data_id(msg, addr->node_id);
    switch (msg) {
    case IMUQ_CAN_MSG_QUAT: {
        imuq_quat_f32_t q = values->quat;
        if (!quat_finite(q)) {
            problems |= ENC_NOT_FINITE;
            q = quat_identity();
        }
        put_i16(d, 0U, to_raw16(q.w, 16384.0f, &problems));
        put_i16(d, 2U, to_raw16(q.x, 16384.0f, &problems));
        put_i16(d, 4U, to_raw16(q.y, 16384.0f, &problems));
        put_i16(d, 6U, to_raw16(q.z, 16384.0f, &problems));
        return problems_status(problems);
    }
    case IMUQ_CAN_MSG_EULER:
        put_i16(d, POS_SIG0, to_raw16(values->euler.roll, RAD_TO_CDEG, &problems));
        put_i16(d, POS_SIG0 + 2U, to_raw16(values->euler.pitch, RAD_TO_CDEG, &problems));
        put_i16(d, POS_SIG0 + 4U, to_raw16(values->euler.yaw, RAD_TO_CDEG, &problems));
        break;
    case IMUQ_CAN_MSG_GYRO:
        encode_vec3_i16(d, values->gyr_rad_s, 1000.0f, &problems);
        break;
    case IMUQ_CAN_MSG_ACCEL:
        encode_vec3_i16(d, values->acc_m_s2, 100.0f, &problems);
        break;
    case IMUQ_CAN_MSG_STATUS:
        put_u16(d, ST_POS_FLAGS, values->flags & 0xFFFFU);
        d[ST_POS_REJECTED] = (uint8_t)sat_count(values->rejected_samples, &problems);
        d[ST_POS_ERRORS] = (uint8_t)sat_count(values->errors, &problems);
        put_u16(d, ST_POS_SAMPLES, values->sample_count & 0xFFFFU);
        break;
    case IMUQ_CAN_MSG_FD_STATE:
    default:
        encode_fd(d, counter, values, &problems);
        put_u32(d, FD_POS_CRC, fd_crc(d, data_id));
        return problems_status(problems);
    }
    d[POS_COUNTER] = (uint8_t)(counter & COUNTER_MASK);
    d[POS_CRC] = classic_crc(d, data_id);
    return problems_status(problems);
}

/* ---- scheduler --------------------------------------------------------------------------- */

const imuq_can_tx_config_t imuq_can_tx_default_config = {
    {IMUQ_CAN_DEFAULT_BASE_ID, false, 0U},
    {[IMUQ_CAN_MSG_QUAT] = 1U,
     [IMUQ_CAN_MSG_EULER] = 2U,
     [IMUQ_CAN_MSG_GYRO] = 2U,
     [IMUQ_CAN_MSG_ACCEL] = 2U,
     [IMUQ_CAN_MSG_STATUS] = 20U,
     [IMUQ_CAN_MSG_FD_STATE] = 0U}};

imuq_status_t imuq_can_tx_init(imuq_can_tx_t *tx, const imuq_can_tx_config_t *cfg)
{
    if (tx == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    tx->initialised = false;
    if (cfg->addr.node_id > IMUQ_CAN_MAX_NODE || !block_fits(cfg->addr.base_id, cfg->addr.extended)) {
        return IMUQ_ERR_CONFIG;
    }
    tx->cfg = *cfg;
    tx->sample_index = 0U;
    for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_COUNT; m++) {
        tx->counter[m] = 0U;
        tx->frames_sent[m] = 0U;
    }
    tx->saturated = 0U;
    tx->not_finite = 0U;
    tx->initialised = true;
    return IMUQ_OK;
}

imuq_status_t imuq_can_tx_step(imuq_can_tx_t *tx, const imuq_can_values_t *values,
                               imuq_can_frame_t *frames, size_t capacity, size_t *count)
{
    if (tx == NULL || values == NULL || frames == NULL || count == NULL) {
        return IMUQ_ERR_NULL;
    }
    *count = 0U;
    if (!tx->initialised) {
        return IMUQ_ERR_NOT_INIT;
    }
    bool due[IMUQ_CAN_MSG_COUNT];
    size_t n_due = 0U;
    for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_COUNT; m++) {
        const uint32_t div = tx->cfg.divider[m];
        due[m] = (div != 0U) && (tx->sample_index % div == 0U);
        n_due += due[m] ? 1U : 0U;
    }
    if (n_due > capacity) {
        return IMUQ_ERR_LENGTH;
    }
    imuq_status_t worst = IMUQ_OK;
    size_t n = 0U;
    for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_COUNT; m++) {
        if (!due[m]) {
            continue;
        }
        const imuq_can_msg_t msg = (imuq_can_msg_t)m;
        const imuq_status_t s = imuq_can_encode(&tx->cfg.addr, msg, tx->counter[m], values,
                                                &frames[n]);
        if (s < IMUQ_OK) {
            return s; /* cannot happen after a successful init */
        }
        if (s == IMUQ_INFO_REPLACED) {
            tx->not_finite++;
            worst = IMUQ_INFO_REPLACED;
        } else if (s == IMUQ_INFO_SATURATED) {
            tx->saturated++;
            if (worst == IMUQ_OK) {
                worst = IMUQ_INFO_SATURATED;
            }
        } else {
            /* IMUQ_OK: nothing to count */
        }
        tx->counter[m] = (uint8_t)(((uint32_t)tx->counter[m] + 1U) & counter_mask(msg));
        tx->frames_sent[m]++;
        n++;
    }
    tx->sample_index++;
    *count = n;
    return worst;
}

/* ---- decoder ----------------------------------------------------------------------------- */

const imuq_can_rx_config_t imuq_can_rx_default_config = {IMUQ_CAN_DEFAULT_BASE_ID, false,
                                                          0xFFFFU};

imuq_status_t imuq_can_rx_init(imuq_can_rx_t *rx, const imuq_can_rx_config_t *cfg)
{
    if (rx == NULL || cfg == NULL) {
        return IMUQ_ERR_NULL;
    }
    rx->initialised = false;
    if (!block_fits(cfg->base_id, cfg->extended)) {
        return IMUQ_ERR_CONFIG;
    }
    rx->cfg = *cfg;
    for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_COUNT; m++) {
        rx->seen[m] = 0U;
        for (unsigned n = 0U; n < IMUQ_CAN_NODE_COUNT; n++) {
            rx->last_counter[n][m] = 0U;
        }
    }
    rx->initialised = true;
    return IMUQ_OK;
}

/* Unit quaternion from four finite components; all zero gives identity. Scaled by the largest
 * magnitude first, so neither huge (FD: 1e30) nor tiny (1e-30) components over- or underflow. */
static imuq_quat_f32_t renormalise(imuq_quat_f32_t q, bool *degenerate)
{
    float m = IMUQ_FABSF(q.w);
    m = (IMUQ_FABSF(q.x) > m) ? IMUQ_FABSF(q.x) : m;
    m = (IMUQ_FABSF(q.y) > m) ? IMUQ_FABSF(q.y) : m;
    m = (IMUQ_FABSF(q.z) > m) ? IMUQ_FABSF(q.z) : m;
    if (!(m > 0.0f)) {
        *degenerate = true;
        return quat_identity();
    }
    /* divide (not multiply by 1/m, which overflows for subnormal m): |q_i| / m <= 1 */
    const imuq_quat_f32_t s = {q.w / m, q.x / m, q.y / m, q.z / m};
    const float n2 = s.w * s.w + s.x * s.x + s.y * s.y + s.z * s.z; /* in [1, 4] */
    const float inv = 1.0f / IMUQ_SQRTF(n2);
    imuq_quat_f32_t r = {s.w * inv, s.x * inv, s.y * inv, s.z * inv};
    return r;
}

static float get_f32(const uint8_t *d, unsigned pos, bool *not_finite)
{
    const float f = bits_float(get_u32(d, pos));
    if (!IMUQ_ISFINITE(f)) {
        *not_finite = true;
        return 0.0f;
    }
    return f;
}

static imuq_vec3_f32_t get_vec3_f32(const uint8_t *d, unsigned pos, bool *not_finite)
{
    imuq_vec3_f32_t v;
    v.x = get_f32(d, pos, not_finite);
    v.y = get_f32(d, pos + 4U, not_finite);
    v.z = get_f32(d, pos + 8U, not_finite);
    return v;
}

static imuq_vec3_f32_t get_vec3_i16(const uint8_t *d, float scale)
{
    imuq_vec3_f32_t v;
    v.x = (float)get_i16(d, POS_SIG0) * scale;
    v.y = (float)get_i16(d, POS_SIG0 + 2U) * scale;
    v.z = (float)get_i16(d, POS_SIG0 + 4U) * scale;
    return v;
}

/* Writes the message's values; returns IMUQ_OK, IMUQ_ERR_DEGENERATE or IMUQ_ERR_NOT_FINITE. */
static imuq_status_t decode_values(imuq_can_msg_t msg, const uint8_t *d, imuq_can_values_t *v,
                                   imuq_can_rx_result_t *res)
{
    bool degenerate = false;
    bool not_finite = false;
    switch (msg) {
    case IMUQ_CAN_MSG_QUAT: {
        imuq_quat_f32_t w;
        w.w = (float)get_i16(d, 0U) * IMUQ_CAN_QUAT_SCALE;
        w.x = (float)get_i16(d, 2U) * IMUQ_CAN_QUAT_SCALE;
        w.y = (float)get_i16(d, 4U) * IMUQ_CAN_QUAT_SCALE;
        w.z = (float)get_i16(d, 6U) * IMUQ_CAN_QUAT_SCALE;
        res->quat_wire = w;
        v->quat = renormalise(w, &degenerate);
        break;
    }
    case IMUQ_CAN_MSG_EULER:
        v->euler.roll = (float)get_i16(d, POS_SIG0) * CDEG_TO_RAD;
        v->euler.pitch = (float)get_i16(d, POS_SIG0 + 2U) * CDEG_TO_RAD;
        v->euler.yaw = (float)get_i16(d, POS_SIG0 + 4U) * CDEG_TO_RAD;
        break;
    case IMUQ_CAN_MSG_GYRO:
        v->gyr_rad_s = get_vec3_i16(d, IMUQ_CAN_GYRO_SCALE_RAD_S);
        break;
    case IMUQ_CAN_MSG_ACCEL:
        v->acc_m_s2 = get_vec3_i16(d, IMUQ_CAN_ACCEL_SCALE_M_S2);
        break;
    case IMUQ_CAN_MSG_STATUS:
        v->flags = get_u16(d, ST_POS_FLAGS);
        v->rejected_samples = d[ST_POS_REJECTED];
        v->errors = d[ST_POS_ERRORS];
        v->sample_count = get_u16(d, ST_POS_SAMPLES);
        break;
    case IMUQ_CAN_MSG_FD_STATE:
    default: {
        bool q_bad = false;
        imuq_quat_f32_t w;
        w.w = get_f32(d, FD_POS_QUAT, &q_bad);
        w.x = get_f32(d, FD_POS_QUAT + 4U, &q_bad);
        w.y = get_f32(d, FD_POS_QUAT + 8U, &q_bad);
        w.z = get_f32(d, FD_POS_QUAT + 12U, &q_bad);
        if (q_bad) {
            not_finite = true;
            w = quat_identity();
        }
        res->quat_wire = w;
        v->quat = renormalise(w, &degenerate);
        v->flags = get_u16(d, FD_POS_FLAGS);
        v->timestamp_us = get_u32(d, FD_POS_TIME);
        v->euler.roll = get_f32(d, FD_POS_EULER, &not_finite);
        v->euler.pitch = get_f32(d, FD_POS_EULER + 4U, &not_finite);
        v->euler.yaw = get_f32(d, FD_POS_EULER + 8U, &not_finite);
        v->gyr_rad_s = get_vec3_f32(d, FD_POS_GYRO, &not_finite);
        v->acc_m_s2 = get_vec3_f32(d, FD_POS_ACCEL, &not_finite);
        break;
    }
    }
    if (not_finite) {
        return IMUQ_ERR_NOT_FINITE;
    }
    return degenerate ? IMUQ_ERR_DEGENERATE : IMUQ_OK;
}

/* Identifier: the frame's message and node; false (msg, node untouched) for a frame of another
 * format (standard/extended), outside the configured ID span, or from a node not in the mask. */
static bool rx_lookup_id(const imuq_can_rx_t *rx, const imuq_can_frame_t *frame,
                         imuq_can_msg_t *msg, uint8_t *node)
{
    if (frame->extended != rx->cfg.extended || frame->id < rx->cfg.base_id ||
        frame->id - rx->cfg.base_id >= IMUQ_CAN_ID_SPAN) {
        return false;
    }
    const uint32_t offset = frame->id - rx->cfg.base_id;
    const uint8_t n = (uint8_t)(offset & 0x0FU);
    if ((((uint32_t)rx->cfg.node_mask >> n) & 1U) == 0U) {
        return false;
    }
    *msg = (imuq_can_msg_t)(offset >> 4);
    *node = n;
    return true;
}

/* Format and length: CAN FD exactly for the FD state message, and the message's own length. */
static bool rx_format_ok(const imuq_can_frame_t *frame, imuq_can_msg_t msg)
{
    const bool is_fd = (msg == IMUQ_CAN_MSG_FD_STATE);
    return frame->len <= IMUQ_CAN_MAX_DLEN && frame->fd == is_fd &&
           frame->len == imuq_can_msg_len(msg);
}

/* CRC: false for a mismatch. On success writes the frame's counter (0 for the quaternion
 * message, which carries neither CRC nor counter). */
static bool rx_crc_ok(const uint8_t *d, imuq_can_msg_t msg, uint8_t node, uint8_t *counter)
{
    const uint16_t data_id = imuq_can_data_id(msg, node);
    *counter = 0U;
    if (msg == IMUQ_CAN_MSG_FD_STATE) {
        if (get_u32(d, FD_POS_CRC) != fd_crc(d, data_id)) {
            return false;
        }
        *counter = d[FD_POS_COUNTER];
    } else if (msg != IMUQ_CAN_MSG_QUAT) {
        if (d[POS_CRC] != classic_crc(d, data_id)) {
            return false;
        }
        *counter = (uint8_t)(d[POS_COUNTER] & COUNTER_MASK);
    } else {
        /* IMUQ_QUAT: no CRC, no counter */
    }
    return true;
}

/* Counter: records the counter of (msg, node) and returns false if it is not the successor of
 * the previous one from that node (result->repeated / ->lost say how). The first frame of a
 * stream and the quaternion message (no counter) always pass. */
static bool rx_sequence_ok(imuq_can_rx_t *rx, imuq_can_msg_t msg, uint8_t node, uint8_t counter,
                           imuq_can_rx_result_t *result)
{
    bool ok = true;
    if (msg != IMUQ_CAN_MSG_QUAT) {
        const uint32_t bit = (uint32_t)1U << node;
        if (((uint32_t)rx->seen[msg] & bit) != 0U) {
            const uint32_t delta =
                ((uint32_t)counter - (uint32_t)rx->last_counter[node][msg]) & counter_mask(msg);
            if (delta != 1U) {
                ok = false;
                result->repeated = (delta == 0U);
                result->lost = (delta == 0U) ? 0U : delta - 1U;
            }
        }
        rx->seen[msg] = (uint16_t)((uint32_t)rx->seen[msg] | bit);
        rx->last_counter[node][msg] = counter;
    }
    return ok;
}

imuq_status_t imuq_can_rx_decode(imuq_can_rx_t *rx, const imuq_can_frame_t *frame,
                                 imuq_can_values_t *values, imuq_can_rx_result_t *result)
{
    if (rx == NULL || frame == NULL || values == NULL || result == NULL) {
        return IMUQ_ERR_NULL;
    }
    result->msg = IMUQ_CAN_MSG_COUNT;
    result->node_id = 0U;
    result->counter = 0U;
    result->lost = 0U;
    result->repeated = false;
    result->decoded = false;
    result->quat_wire = quat_identity();
    if (!rx->initialised) {
        return IMUQ_ERR_NOT_INIT;
    }

    imuq_can_msg_t msg = IMUQ_CAN_MSG_COUNT;
    uint8_t node = 0U;
    if (!rx_lookup_id(rx, frame, &msg, &node)) {
        return IMUQ_ERR_UNKNOWN_ID;
    }
    result->msg = msg;
    result->node_id = node;

    if (!rx_format_ok(frame, msg)) {
        return IMUQ_ERR_LENGTH;
    }

    uint8_t counter = 0U;
    if (!rx_crc_ok(frame->data, msg, node, &counter)) {
        return IMUQ_ERR_CRC;
    }
    result->counter = counter;

    const bool seq_ok = rx_sequence_ok(rx, msg, node, counter, result);
    const imuq_status_t vs = decode_values(msg, frame->data, values, result);
    result->decoded = true;
    if (vs != IMUQ_OK) {
        return vs; /* a fallback value was written: that failure outranks the counter */
    }
    return seq_ok ? IMUQ_OK : IMUQ_INFO_SEQUENCE;
}
