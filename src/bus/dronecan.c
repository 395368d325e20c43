/* DroneCAN (UAVCAN v0): float16 from integers, DSDL bit packing, transfers, reassembly and
 * the node (see include/imuq/dronecan.h). Integer-only: no float type appears in this file,
 * so a fixed-point firmware links it without float helpers. Bytes and bits are placed with
 * shifts in the order the header documents, independent of the host's byte order. */
#include "imuq/dronecan.h"

#include "imuq/config.h"

/* Filter flag bits (filter_common: the same low four bits in every filter). */
#define FLAG_INITIALISED 0x1U
#define FLAG_GYRO_ONLY 0x2U
#define FLAG_REJECTED 0x8U

#define TAIL_SOT 0x80U
#define TAIL_EOT 0x40U
#define TAIL_TOGGLE 0x20U

#define COV9_PREFIX_BITS 4U  /* float16[<=9]: ceil(log2(10)) */
#define COV_MAX_SOLUTION 9U
#define COV_MAX_RAW_IMU 36U
#define CERT_PREFIX_BITS 8U  /* uint8[<=255] */
#define STATUS_PERIOD_MIN_US 2000U
#define STATUS_PERIOD_MAX_US 1000000U
#define US_PER_S 1000000U

/* ---- bit stream (DSDL v0 order) ------------------------------------------------------------ */

/* k (1..8) bits of c into the stream at bit offset off, most significant first. */
static void put_chunk(uint8_t *b, size_t off, uint32_t c, unsigned k)
{
    for (unsigned i = 0U; i < k; i++) {
        const size_t pos = off + i;
        const uint8_t mask = (uint8_t)(0x80U >> (pos & 7U));
        if (((c >> (k - 1U - i)) & 1U) != 0U) {
            b[pos >> 3] = (uint8_t)(b[pos >> 3] | mask);
        } else {
            b[pos >> 3] = (uint8_t)(b[pos >> 3] & (uint8_t)~mask);
        }
    }
}

/* An n-bit scalar (n <= 64): its little-endian bytes, then the n % 8 top bits. */
static void put_bits(uint8_t *b, size_t *off, uint64_t v, unsigned n)
{
    unsigned done = 0U;
    while ((n - done) >= 8U) {
        put_chunk(b, *off, (uint32_t)((v >> done) & 0xFFU), 8U);
        *off += 8U;
        done += 8U;
    }
    if (n > done) {
        const unsigned r = n - done;
        put_chunk(b, *off, (uint32_t)((v >> done) & (((uint32_t)1U << r) - 1U)), r);
        *off += r;
    }
}

typedef struct reader {
    const uint8_t *b;
    size_t bits; /* stream length */
    size_t off;
    bool short_input;
} reader_t;

static uint32_t get_chunk(const reader_t *r, size_t off, unsigned k)
{
    uint32_t c = 0U;
    for (unsigned i = 0U; i < k; i++) {
        const size_t pos = off + i;
        c = (c << 1) | (((uint32_t)r->b[pos >> 3] >> (7U - (pos & 7U))) & 1U);
    }
    return c;
}

static uint64_t get_bits(reader_t *r, unsigned n)
{
    uint64_t v = 0U;
    unsigned done = 0U;
    if ((r->short_input) || ((r->bits - r->off) < n)) {
        r->short_input = true;
        return 0U;
    }
    while ((n - done) >= 8U) {
        v |= (uint64_t)get_chunk(r, r->off, 8U) << done;
        r->off += 8U;
        done += 8U;
    }
    if (n > done) {
        v |= (uint64_t)get_chunk(r, r->off, n - done) << done;
        r->off += n - done;
    }
    return v;
}

static void put_f16s(uint8_t *b, size_t *off, const uint16_t *h, unsigned n)
{
    for (unsigned i = 0U; i < n; i++) {
        put_bits(b, off, h[i], 16U);
    }
}

static void get_f16s(reader_t *r, uint16_t *h, unsigned n)
{
    for (unsigned i = 0U; i < n; i++) {
        h[i] = (uint16_t)get_bits(r, 16U);
    }
}

/* A prefixed covariance array: checks its length against max and skips it. */
static bool skip_cov(reader_t *r, unsigned prefix_bits, unsigned max)
{
    const uint64_t n = get_bits(r, prefix_bits);
    if (r->short_input || (n > max)) {
        return false;
    }
    (void)get_bits(r, 0U);
    if ((r->bits - r->off) < (size_t)n * 16U) {
        return false;
    }
    r->off += (size_t)n * 16U;
    return true;
}

/* The tail covariance array (no prefix): what is left, whole float16 values, at most max. */
static bool tail_cov_ok(const reader_t *r, unsigned max)
{
    const size_t left = r->bits - r->off;
    return (!r->short_input) && ((left % 16U) == 0U) && ((left / 16U) <= max);
}

static void zero(uint8_t *b, size_t n)
{
    for (size_t i = 0U; i < n; i++) {
        b[i] = 0U;
    }
}

/* ---- float16 --------------------------------------------------------------------------------- */

uint16_t imuq_dronecan_f16_from_f32_bits(uint32_t bits)
{
    const uint16_t sign = (uint16_t)((bits >> 16) & 0x8000U);
    const uint32_t exp = (bits >> 23) & 0xFFU;
    const uint32_t man = bits & 0x7FFFFFU;
    if (exp == 0xFFU) {
        return (man != 0U) ? (uint16_t)(sign | IMUQ_DRONECAN_F16_NAN)
                           : (uint16_t)(sign | IMUQ_DRONECAN_F16_MAX);
    }
    if (exp == 0U) {
        return sign; /* zero or a float32 subnormal (< 2^-126): far below 2^-25 */
    }
    const int32_t e = (int32_t)exp - 127 + 15;
    if (e >= 31) {
        return (uint16_t)(sign | IMUQ_DRONECAN_F16_MAX);
    }
    uint32_t h;
    uint32_t rem;
    uint32_t half;
    if (e >= 1) {
        h = ((uint32_t)e << 10) | (man >> 13);
        rem = man & 0x1FFFU;
        half = 0x1000U;
    } else {
        const uint32_t shift = (uint32_t)(14 - e); /* 14..: subnormal result */
        const uint32_t m = man | 0x800000U;
        if (shift > 24U) {
            return sign; /* below half the smallest subnormal (2^-25) */
        }
        h = m >> shift;
        rem = m & (((uint32_t)1U << shift) - 1U);
        half = (uint32_t)1U << (shift - 1U);
    }
    if ((rem > half) || ((rem == half) && ((h & 1U) != 0U))) {
        h++; /* a carry into the exponent is the correct next value */
    }
    if (h > IMUQ_DRONECAN_F16_MAX) {
        h = IMUQ_DRONECAN_F16_MAX;
    }
    return (uint16_t)(sign | h);
}

uint16_t imuq_dronecan_f16_from_fixed(int32_t v, uint8_t frac_bits)
{
    const uint32_t fb = (frac_bits > 31U) ? 31U : (uint32_t)frac_bits;
    const uint16_t sign = (v < 0) ? 0x8000U : 0U;
    /* |v| in unsigned arithmetic (INT32_MIN has no positive int32). */
    const uint32_t a = (v < 0) ? (0U - (uint32_t)v) : (uint32_t)v;
    if (a == 0U) {
        return sign;
    }
    /* a = 2^msb * 1.f; value = a * 2^-fb: float exponent msb - fb. */
    uint32_t msb = 31U;
    while (((a >> msb) & 1U) == 0U) {
        msb--;
    }
    const int32_t e2 = (int32_t)msb - (int32_t)fb;
    /* Rounded straight to the float16 width (going through float32 would round twice). */
    const int32_t e = e2 + 15;
    if (e >= 31) {
        return (uint16_t)(sign | IMUQ_DRONECAN_F16_MAX);
    }
    /* Significand bits kept: 11 for normals, fewer for subnormals. */
    int32_t keep = (e >= 1) ? 11 : (11 - (1 - e));
    if (keep <= 0) {
        /* Below the smallest subnormal: rounds to 0 or to 2^-24 (ties to even: 0). */
        if (keep == 0) {
            /* value in [2^-25, 2^-24): above half when a is not a power of two */
            const bool above = (a & ~((uint32_t)1U << msb)) != 0U;
            return above ? (uint16_t)(sign | 1U) : sign;
        }
        return sign;
    }
    const uint32_t drop = (msb + 1U > (uint32_t)keep) ? (msb + 1U - (uint32_t)keep) : 0U;
    uint32_t sig = (drop > 0U) ? (a >> drop) : (a << ((uint32_t)keep - (msb + 1U)));
    if (drop > 0U) {
        const uint32_t rem = a & (((uint32_t)1U << drop) - 1U);
        const uint32_t half = (uint32_t)1U << (drop - 1U);
        if ((rem > half) || ((rem == half) && ((sig & 1U) != 0U))) {
            sig++;
        }
    }
    uint32_t h;
    if (e >= 1) {
        /* sig holds 1.f in 11 bits (or 2.0 after a carry: the exponent field absorbs it). */
        h = ((uint32_t)e << 10) + (sig - 0x400U);
    } else {
        h = sig; /* subnormal: the significand is the value in units of 2^-24 */
    }
    if (h > IMUQ_DRONECAN_F16_MAX) {
        h = IMUQ_DRONECAN_F16_MAX;
    }
    return (uint16_t)(sign | h);
}

/* ---- CRC ------------------------------------------------------------------------------------- */

uint16_t imuq_dronecan_crc16_add(uint16_t crc, const uint8_t *data, size_t len)
{
    uint32_t c = crc;
    if (data == NULL) {
        return crc;
    }
    for (size_t i = 0U; i < len; i++) {
        c ^= (uint32_t)data[i] << 8;
        for (unsigned k = 0U; k < 8U; k++) {
            c = ((c & 0x8000U) != 0U) ? ((c << 1) ^ 0x1021U) : (c << 1);
            c &= 0xFFFFU;
        }
    }
    return (uint16_t)c;
}

uint16_t imuq_dronecan_transfer_crc(uint64_t signature, const uint8_t *payload, size_t len)
{
    uint8_t sig[8];
    for (unsigned i = 0U; i < 8U; i++) {
        sig[i] = (uint8_t)((signature >> (8U * i)) & 0xFFU);
    }
    uint16_t crc = imuq_dronecan_crc16_add(0xFFFFU, sig, sizeof sig);
    return imuq_dronecan_crc16_add(crc, payload, len);
}

/* ---- messages -------------------------------------------------------------------------------- */

#define TS_BITS 56U
#define TS_MASK ((((uint64_t)1U) << TS_BITS) - 1U)

static imuq_status_t enc_check(const void *msg, const uint8_t *out, size_t *len)
{
    if ((msg == NULL) || (out == NULL) || (len == NULL)) {
        if (len != NULL) {
            *len = 0U;
        }
        return IMUQ_ERR_NULL;
    }
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_solution_encode(const imuq_dronecan_solution_t *msg, uint8_t *out,
                                            size_t capacity, size_t *len)
{
    imuq_status_t st = enc_check(msg, out, len);
    if (st != IMUQ_OK) {
        return st;
    }
    *len = 0U;
    if (capacity < IMUQ_DRONECAN_SOLUTION_LEN) {
        return IMUQ_ERR_LENGTH;
    }
    size_t off = 0U;
    zero(out, IMUQ_DRONECAN_SOLUTION_LEN);
    put_bits(out, &off, msg->timestamp_us & TS_MASK, TS_BITS);
    put_f16s(out, &off, msg->orientation_xyzw, 4U);
    put_bits(out, &off, 0U, 4U);               /* void4 */
    put_bits(out, &off, 0U, COV9_PREFIX_BITS); /* orientation_covariance: empty */
    put_f16s(out, &off, msg->angular_velocity, 3U);
    put_bits(out, &off, 0U, 4U);
    put_bits(out, &off, 0U, COV9_PREFIX_BITS);
    put_f16s(out, &off, msg->linear_acceleration, 3U);
    /* linear_acceleration_covariance: tail array, empty */
    *len = off / 8U;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_solution_decode(const uint8_t *payload, size_t len,
                                            imuq_dronecan_solution_t *msg)
{
    if ((payload == NULL) || (msg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    imuq_dronecan_solution_t m;
    reader_t r = {payload, len * 8U, 0U, false};
    m.timestamp_us = get_bits(&r, TS_BITS);
    get_f16s(&r, m.orientation_xyzw, 4U);
    (void)get_bits(&r, 4U);
    if (!skip_cov(&r, COV9_PREFIX_BITS, COV_MAX_SOLUTION)) {
        return IMUQ_ERR_LENGTH;
    }
    get_f16s(&r, m.angular_velocity, 3U);
    (void)get_bits(&r, 4U);
    if (!skip_cov(&r, COV9_PREFIX_BITS, COV_MAX_SOLUTION)) {
        return IMUQ_ERR_LENGTH;
    }
    get_f16s(&r, m.linear_acceleration, 3U);
    if (!tail_cov_ok(&r, COV_MAX_SOLUTION)) {
        return IMUQ_ERR_LENGTH;
    }
    *msg = m;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_raw_imu_encode(const imuq_dronecan_raw_imu_t *msg, uint8_t *out,
                                           size_t capacity, size_t *len)
{
    imuq_status_t st = enc_check(msg, out, len);
    if (st != IMUQ_OK) {
        return st;
    }
    *len = 0U;
    if (capacity < IMUQ_DRONECAN_RAW_IMU_LEN) {
        return IMUQ_ERR_LENGTH;
    }
    size_t off = 0U;
    zero(out, IMUQ_DRONECAN_RAW_IMU_LEN);
    put_bits(out, &off, msg->timestamp_us & TS_MASK, TS_BITS);
    put_bits(out, &off, msg->integration_interval, 32U);
    put_f16s(out, &off, msg->rate_gyro_latest, 3U);
    for (unsigned i = 0U; i < 3U; i++) {
        put_bits(out, &off, msg->rate_gyro_integral[i], 32U);
    }
    put_f16s(out, &off, msg->accelerometer_latest, 3U);
    for (unsigned i = 0U; i < 3U; i++) {
        put_bits(out, &off, msg->accelerometer_integral[i], 32U);
    }
    *len = off / 8U;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_raw_imu_decode(const uint8_t *payload, size_t len,
                                           imuq_dronecan_raw_imu_t *msg)
{
    if ((payload == NULL) || (msg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    imuq_dronecan_raw_imu_t m;
    reader_t r = {payload, len * 8U, 0U, false};
    m.timestamp_us = get_bits(&r, TS_BITS);
    m.integration_interval = (uint32_t)get_bits(&r, 32U);
    get_f16s(&r, m.rate_gyro_latest, 3U);
    for (unsigned i = 0U; i < 3U; i++) {
        m.rate_gyro_integral[i] = (uint32_t)get_bits(&r, 32U);
    }
    get_f16s(&r, m.accelerometer_latest, 3U);
    for (unsigned i = 0U; i < 3U; i++) {
        m.accelerometer_integral[i] = (uint32_t)get_bits(&r, 32U);
    }
    if (!tail_cov_ok(&r, COV_MAX_RAW_IMU)) {
        return IMUQ_ERR_LENGTH;
    }
    *msg = m;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_mag2_encode(const imuq_dronecan_mag2_t *msg, uint8_t *out,
                                        size_t capacity, size_t *len)
{
    imuq_status_t st = enc_check(msg, out, len);
    if (st != IMUQ_OK) {
        return st;
    }
    *len = 0U;
    if (capacity < IMUQ_DRONECAN_MAG2_LEN) {
        return IMUQ_ERR_LENGTH;
    }
    size_t off = 0U;
    zero(out, IMUQ_DRONECAN_MAG2_LEN);
    put_bits(out, &off, msg->sensor_id, 8U);
    put_f16s(out, &off, msg->magnetic_field_ga, 3U);
    *len = off / 8U;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_mag2_decode(const uint8_t *payload, size_t len,
                                        imuq_dronecan_mag2_t *msg)
{
    if ((payload == NULL) || (msg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    imuq_dronecan_mag2_t m;
    reader_t r = {payload, len * 8U, 0U, false};
    m.sensor_id = (uint8_t)get_bits(&r, 8U);
    get_f16s(&r, m.magnetic_field_ga, 3U);
    if (!tail_cov_ok(&r, COV_MAX_SOLUTION)) {
        return IMUQ_ERR_LENGTH;
    }
    *msg = m;
    return IMUQ_OK;
}

static bool status_in_range(const imuq_dronecan_node_status_t *s)
{
    return (s->health <= 3U) && (s->mode <= 7U) && (s->sub_mode <= 7U);
}

static void put_status(uint8_t *out, size_t *off, const imuq_dronecan_node_status_t *s)
{
    put_bits(out, off, s->uptime_sec, 32U);
    put_bits(out, off, s->health, 2U);
    put_bits(out, off, s->mode, 3U);
    put_bits(out, off, s->sub_mode, 3U);
    put_bits(out, off, s->vendor_specific_status_code, 16U);
}

static void get_status(reader_t *r, imuq_dronecan_node_status_t *s)
{
    s->uptime_sec = (uint32_t)get_bits(r, 32U);
    s->health = (uint8_t)get_bits(r, 2U);
    s->mode = (uint8_t)get_bits(r, 3U);
    s->sub_mode = (uint8_t)get_bits(r, 3U);
    s->vendor_specific_status_code = (uint16_t)get_bits(r, 16U);
}

imuq_status_t imuq_dronecan_node_status_encode(const imuq_dronecan_node_status_t *msg,
                                               uint8_t *out, size_t capacity, size_t *len)
{
    imuq_status_t st = enc_check(msg, out, len);
    if (st != IMUQ_OK) {
        return st;
    }
    *len = 0U;
    if (!status_in_range(msg)) {
        return IMUQ_ERR_RANGE;
    }
    if (capacity < IMUQ_DRONECAN_NODE_STATUS_LEN) {
        return IMUQ_ERR_LENGTH;
    }
    size_t off = 0U;
    zero(out, IMUQ_DRONECAN_NODE_STATUS_LEN);
    put_status(out, &off, msg);
    *len = off / 8U;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_node_status_decode(const uint8_t *payload, size_t len,
                                               imuq_dronecan_node_status_t *msg)
{
    if ((payload == NULL) || (msg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    if (len != IMUQ_DRONECAN_NODE_STATUS_LEN) {
        return IMUQ_ERR_LENGTH;
    }
    reader_t r = {payload, len * 8U, 0U, false};
    get_status(&r, msg);
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_node_info_encode(const imuq_dronecan_node_info_t *msg, uint8_t *out,
                                             size_t capacity, size_t *len)
{
    imuq_status_t st = enc_check(msg, out, len);
    if (st != IMUQ_OK) {
        return st;
    }
    *len = 0U;
    if (!status_in_range(&msg->status) || (msg->certificate_len > IMUQ_DRONECAN_CERT_MAX) ||
        (msg->name_len > IMUQ_DRONECAN_NAME_MAX) ||
        ((msg->certificate_len > 0U) && (msg->certificate == NULL)) ||
        ((msg->name_len > 0U) && (msg->name == NULL))) {
        return IMUQ_ERR_RANGE;
    }
    const size_t total = IMUQ_DRONECAN_NODE_INFO_FIXED_LEN + msg->certificate_len + msg->name_len;
    if (capacity < total) {
        return IMUQ_ERR_LENGTH;
    }
    size_t off = 0U;
    zero(out, total);
    put_status(out, &off, &msg->status);
    put_bits(out, &off, msg->sw_major, 8U);
    put_bits(out, &off, msg->sw_minor, 8U);
    put_bits(out, &off, msg->sw_optional_field_flags, 8U);
    put_bits(out, &off, msg->sw_vcs_commit, 32U);
    put_bits(out, &off, msg->sw_image_crc, 64U);
    put_bits(out, &off, msg->hw_major, 8U);
    put_bits(out, &off, msg->hw_minor, 8U);
    for (unsigned i = 0U; i < IMUQ_DRONECAN_UNIQUE_ID_LEN; i++) {
        put_bits(out, &off, msg->unique_id[i], 8U);
    }
    put_bits(out, &off, msg->certificate_len, CERT_PREFIX_BITS);
    for (size_t i = 0U; i < msg->certificate_len; i++) {
        put_bits(out, &off, msg->certificate[i], 8U);
    }
    for (size_t i = 0U; i < msg->name_len; i++) { /* tail array: no length prefix */
        put_bits(out, &off, msg->name[i], 8U);
    }
    *len = off / 8U;
    return IMUQ_OK;
}

imuq_status_t imuq_dronecan_node_info_decode(const uint8_t *payload, size_t len,
                                             imuq_dronecan_node_info_t *msg)
{
    if ((payload == NULL) || (msg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    imuq_dronecan_node_info_t m;
    reader_t r = {payload, len * 8U, 0U, false};
    get_status(&r, &m.status);
    m.sw_major = (uint8_t)get_bits(&r, 8U);
    m.sw_minor = (uint8_t)get_bits(&r, 8U);
    m.sw_optional_field_flags = (uint8_t)get_bits(&r, 8U);
    m.sw_vcs_commit = (uint32_t)get_bits(&r, 32U);
    m.sw_image_crc = get_bits(&r, 64U);
    m.hw_major = (uint8_t)get_bits(&r, 8U);
    m.hw_minor = (uint8_t)get_bits(&r, 8U);
    for (unsigned i = 0U; i < IMUQ_DRONECAN_UNIQUE_ID_LEN; i++) {
        m.unique_id[i] = (uint8_t)get_bits(&r, 8U);
    }
    m.certificate_len = (size_t)get_bits(&r, CERT_PREFIX_BITS);
    if (r.short_input || ((r.bits - r.off) < m.certificate_len * 8U)) {
        return IMUQ_ERR_LENGTH;
    }
    /* Every field so far is byte aligned, so the byte arrays can point into the payload. */
    m.certificate = payload + (r.off / 8U);
    r.off += m.certificate_len * 8U;
    m.name = payload + (r.off / 8U);
    m.name_len = (r.bits - r.off) / 8U;
    if (m.name_len > IMUQ_DRONECAN_NAME_MAX) {
        return IMUQ_ERR_LENGTH;
    }
    *msg = m;
    return IMUQ_OK;
}

/* ---- transfers ------------------------------------------------------------------------------- */

size_t imuq_dronecan_frame_count(size_t len)
{
    if (len <= IMUQ_DRONECAN_FRAME_PAYLOAD) {
        return 1U;
    }
    return (len + 2U + IMUQ_DRONECAN_FRAME_PAYLOAD - 1U) / IMUQ_DRONECAN_FRAME_PAYLOAD;
}

imuq_status_t imuq_dronecan_make_id(const imuq_dronecan_transfer_t *t, uint32_t *id)
{
    if ((t == NULL) || (id == NULL)) {
        return IMUQ_ERR_NULL;
    }
    if ((t->priority > IMUQ_DRONECAN_MAX_PRIORITY) || (t->source_node_id == 0U) ||
        (t->source_node_id > IMUQ_DRONECAN_MAX_NODE_ID) ||
        (t->transfer_id > IMUQ_DRONECAN_TRANSFER_ID_MASK)) {
        return IMUQ_ERR_RANGE;
    }
    uint32_t v = ((uint32_t)t->priority << 24) | (uint32_t)t->source_node_id;
    switch (t->kind) {
    case IMUQ_DRONECAN_KIND_MESSAGE:
        v |= (uint32_t)t->data_type_id << 8;
        break;
    case IMUQ_DRONECAN_KIND_REQUEST:
    case IMUQ_DRONECAN_KIND_RESPONSE:
        if ((t->data_type_id > 0xFFU) || (t->dest_node_id == 0U) ||
            (t->dest_node_id > IMUQ_DRONECAN_MAX_NODE_ID)) {
            return IMUQ_ERR_RANGE;
        }
        v |= ((uint32_t)t->data_type_id << 16) | ((uint32_t)t->dest_node_id << 8) | 0x80U;
        if (t->kind == IMUQ_DRONECAN_KIND_REQUEST) {
            v |= 0x8000U;
        }
        break;
    default:
        return IMUQ_ERR_RANGE;
    }
    *id = v;
    return IMUQ_OK;
}

/* Byte pos of the transfer stream: the CRC (low byte first) then the payload when the
 * transfer takes several frames, the payload alone when it fits one. */
static uint8_t stream_byte(bool multi, uint16_t crc, const uint8_t *payload, size_t pos)
{
    if (!multi) {
        return payload[pos];
    }
    if (pos == 0U) {
        return (uint8_t)(crc & 0xFFU);
    }
    if (pos == 1U) {
        return (uint8_t)(crc >> 8);
    }
    return payload[pos - 2U];
}

static uint8_t tail_byte(uint8_t transfer_id, size_t f, size_t n)
{
    uint8_t tail = (uint8_t)(transfer_id & IMUQ_DRONECAN_TRANSFER_ID_MASK);
    if (f == 0U) {
        tail = (uint8_t)(tail | TAIL_SOT);
    }
    if (f == (n - 1U)) {
        tail = (uint8_t)(tail | TAIL_EOT);
    }
    if ((f & 1U) != 0U) {
        tail = (uint8_t)(tail | TAIL_TOGGLE);
    }
    return tail;
}

imuq_status_t imuq_dronecan_encode_transfer(const imuq_dronecan_transfer_t *t,
                                            const uint8_t *payload, size_t len,
                                            imuq_can_frame_t *frames, size_t capacity,
                                            size_t *count)
{
    if ((t == NULL) || (frames == NULL) || (count == NULL) || ((payload == NULL) && (len > 0U))) {
        if (count != NULL) {
            *count = 0U;
        }
        return IMUQ_ERR_NULL;
    }
    *count = 0U;
    uint32_t id = 0U;
    const imuq_status_t st = imuq_dronecan_make_id(t, &id);
    if (st != IMUQ_OK) {
        return st;
    }
    const size_t n = imuq_dronecan_frame_count(len);
    if (capacity < n) {
        return IMUQ_ERR_LENGTH;
    }
    const bool multi = (n > 1U);
    const uint16_t crc = multi ? imuq_dronecan_transfer_crc(t->signature, payload, len) : 0U;
    const size_t stream_len = multi ? (len + 2U) : len; /* CRC bytes first, when any */
    size_t pos = 0U;
    for (size_t f = 0U; f < n; f++) {
        imuq_can_frame_t *fr = &frames[f];
        zero(fr->data, IMUQ_CAN_MAX_DLEN);
        fr->id = id;
        fr->extended = true;
        fr->fd = false;
        uint8_t k = 0U;
        while ((k < IMUQ_DRONECAN_FRAME_PAYLOAD) && (pos < stream_len)) {
            fr->data[k] = stream_byte(multi, crc, payload, pos);
            k++;
            pos++;
        }
        fr->data[k] = tail_byte(t->transfer_id, f, n);
        fr->len = (uint8_t)(k + 1U);
    }
    *count = n;
    return IMUQ_OK;
}

/* ---- reassembler ----------------------------------------------------------------------------- */

imuq_status_t imuq_dronecan_rx_init(imuq_dronecan_rx_t *rx, const imuq_dronecan_rx_config_t *cfg)
{
    if ((rx == NULL) || (cfg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    rx->ready = 0U;
    if ((cfg->types == NULL) || (cfg->type_count == 0U) || (cfg->slots == NULL) ||
        (cfg->slot_count == 0U) || (cfg->local_node_id > IMUQ_DRONECAN_MAX_NODE_ID)) {
        return IMUQ_ERR_CONFIG;
    }
    for (size_t i = 0U; i < cfg->slot_count; i++) {
        if ((cfg->slots[i].buf == NULL) || (cfg->slots[i].capacity < IMUQ_DRONECAN_FRAME_PAYLOAD)) {
            return IMUQ_ERR_CONFIG;
        }
    }
    rx->cfg = *cfg;
    for (size_t i = 0U; i < cfg->slot_count; i++) {
        imuq_dronecan_rx_slot_t *s = &cfg->slots[i];
        s->len = 0U;
        s->start_us = 0U;
        s->id = 0U;
        s->crc = 0U;
        s->transfer_id = 0U;
        s->next_toggle = 0U;
        s->active = false;
        s->has_last = false;
        s->last_tid = 0U;
        s->last_us = 0U;
    }
    const imuq_dronecan_rx_stats_t z = {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U};
    rx->stats = z;
    rx->ready = 1U;
    return IMUQ_OK;
}

/* The identifier without the priority: source, type and (services) destination. */
#define KEY_MASK 0x00FFFFFFU

static void slot_drop(imuq_dronecan_rx_slot_t *s)
{
    s->active = false;
    s->len = 0U;
}

static imuq_status_t parse_header(const imuq_dronecan_rx_t *rx, uint32_t id,
                                  imuq_dronecan_transfer_t *t)
{
    const uint8_t src = (uint8_t)(id & 0x7FU);
    t->priority = (uint8_t)((id >> 24) & 0x1FU);
    t->source_node_id = src;
    if ((id & 0x80U) != 0U) {
        t->kind = ((id & 0x8000U) != 0U) ? IMUQ_DRONECAN_KIND_REQUEST : IMUQ_DRONECAN_KIND_RESPONSE;
        t->data_type_id = (uint16_t)((id >> 16) & 0xFFU);
        t->dest_node_id = (uint8_t)((id >> 8) & 0x7FU);
        if ((rx->cfg.local_node_id != 0U) && (t->dest_node_id != rx->cfg.local_node_id)) {
            return IMUQ_ERR_UNKNOWN_ID;
        }
    } else {
        t->kind = IMUQ_DRONECAN_KIND_MESSAGE;
        t->data_type_id = (uint16_t)((id >> 8) & 0xFFFFU);
        t->dest_node_id = 0U;
    }
    if (src == 0U) {
        return IMUQ_ERR_UNKNOWN_ID; /* anonymous transfers are not supported */
    }
    for (size_t i = 0U; i < rx->cfg.type_count; i++) {
        const imuq_dronecan_rx_type_t *ty = &rx->cfg.types[i];
        if ((ty->kind == t->kind) && (ty->data_type_id == t->data_type_id)) {
            t->signature = ty->signature;
            return IMUQ_OK;
        }
    }
    return IMUQ_ERR_UNKNOWN_ID;
}

static imuq_status_t rx_reject(imuq_status_t st, uint32_t *counter)
{
    (*counter)++;
    return st;
}

/* The slot holding a transfer (in progress or just completed) of the key, or NULL. */
static imuq_dronecan_rx_slot_t *find_slot(const imuq_dronecan_rx_t *rx, uint32_t key)
{
    for (size_t i = 0U; i < rx->cfg.slot_count; i++) {
        imuq_dronecan_rx_slot_t *c = &rx->cfg.slots[i];
        if ((c->active || c->has_last) && ((c->id & KEY_MASK) == key)) {
            return c;
        }
    }
    return NULL;
}

/* A free slot: one never used, else the idle one that completed longest ago; NULL if every
 * slot holds a transfer in progress. */
static imuq_dronecan_rx_slot_t *free_slot(const imuq_dronecan_rx_t *rx)
{
    imuq_dronecan_rx_slot_t *s = NULL;
    for (size_t i = 0U; i < rx->cfg.slot_count; i++) {
        imuq_dronecan_rx_slot_t *c = &rx->cfg.slots[i];
        if (c->active) {
            continue;
        }
        if (!c->has_last) {
            return c;
        }
        if ((s == NULL) || (c->last_us < s->last_us)) {
            s = c;
        }
    }
    return s;
}

static void drop_if_active(imuq_dronecan_rx_slot_t *s)
{
    if ((s != NULL) && s->active) {
        slot_drop(s);
    }
}

/* A complete transfer in slot s. */
static imuq_status_t rx_done(imuq_dronecan_rx_t *rx, imuq_dronecan_rx_slot_t *s,
                             const imuq_dronecan_transfer_t *t, uint64_t start_us,
                             uint64_t now_us, imuq_dronecan_rx_transfer_t *out)
{
    s->active = false;
    s->has_last = true;
    s->last_tid = t->transfer_id;
    s->last_us = now_us;
    out->t = *t;
    out->payload = s->buf;
    out->len = s->len;
    out->timestamp_us = start_us;
    rx->stats.transfers++;
    return IMUQ_OK;
}

/* A start-of-transfer frame (payload bytes n, tail bits decoded). */
static imuq_status_t rx_start(imuq_dronecan_rx_t *rx, const imuq_can_frame_t *frame,
                              const imuq_dronecan_transfer_t *t, uint8_t n, bool toggle, bool eot,
                              uint64_t now_us, imuq_dronecan_rx_transfer_t *out)
{
    imuq_dronecan_rx_stats_t *stats = &rx->stats;
    imuq_dronecan_rx_slot_t *s = find_slot(rx, frame->id & KEY_MASK);
    if (toggle) {
        drop_if_active(s);
        return rx_reject(IMUQ_ERR_SEQUENCE, &stats->sequence);
    }
    if ((s != NULL) && s->has_last && (s->last_tid == t->transfer_id) &&
        ((now_us - s->last_us) <= IMUQ_DRONECAN_TRANSFER_TIMEOUT_US)) {
        drop_if_active(s);
        return rx_reject(IMUQ_ERR_SEQUENCE, &stats->sequence); /* repeated transfer */
    }
    if ((!eot) && (n < 2U)) {
        drop_if_active(s);
        return rx_reject(IMUQ_ERR_LENGTH, &stats->malformed); /* no room for the CRC */
    }
    if (s == NULL) {
        s = free_slot(rx);
        if (s == NULL) {
            return rx_reject(IMUQ_ERR_LENGTH, &stats->no_slot);
        }
    }
    s->id = frame->id;
    s->len = 0U;
    if (eot) { /* single frame: no CRC */
        if (n > s->capacity) {
            s->active = false;
            s->has_last = false;
            return rx_reject(IMUQ_ERR_LENGTH, &stats->overflow);
        }
        for (uint8_t i = 0U; i < n; i++) {
            s->buf[i] = frame->data[i];
        }
        s->len = n;
        return rx_done(rx, s, t, now_us, now_us, out);
    }
    s->active = true;
    s->start_us = now_us;
    s->transfer_id = t->transfer_id;
    s->crc = (uint16_t)((uint16_t)frame->data[0] | (uint16_t)((uint16_t)frame->data[1] << 8));
    s->has_last = false;
    for (uint8_t i = 2U; i < n; i++) {
        s->buf[s->len] = frame->data[i];
        s->len++;
    }
    s->next_toggle = 1U;
    return IMUQ_INFO_PENDING;
}

/* A continuation frame. */
static imuq_status_t rx_continue(imuq_dronecan_rx_t *rx, const imuq_can_frame_t *frame,
                                 const imuq_dronecan_transfer_t *t, uint8_t n, uint8_t toggle,
                                 bool eot, uint64_t now_us, imuq_dronecan_rx_transfer_t *out)
{
    imuq_dronecan_rx_stats_t *stats = &rx->stats;
    imuq_dronecan_rx_slot_t *s = find_slot(rx, frame->id & KEY_MASK);
    if ((s == NULL) || !s->active || (s->id != frame->id)) {
        return rx_reject(IMUQ_ERR_SEQUENCE, &stats->sequence);
    }
    if ((s->transfer_id != t->transfer_id) || (s->next_toggle != toggle)) {
        slot_drop(s);
        return rx_reject(IMUQ_ERR_SEQUENCE, &stats->sequence);
    }
    if ((s->capacity - s->len) < n) {
        slot_drop(s);
        return rx_reject(IMUQ_ERR_LENGTH, &stats->overflow);
    }
    for (uint8_t i = 0U; i < n; i++) {
        s->buf[s->len] = frame->data[i];
        s->len++;
    }
    s->next_toggle = (uint8_t)(toggle ^ 1U);
    if (!eot) {
        if (n != IMUQ_DRONECAN_FRAME_PAYLOAD) {
            slot_drop(s); /* only the last frame may be short */
            return rx_reject(IMUQ_ERR_LENGTH, &stats->malformed);
        }
        return IMUQ_INFO_PENDING;
    }
    s->active = false;
    if (imuq_dronecan_transfer_crc(t->signature, s->buf, s->len) != s->crc) {
        s->len = 0U;
        return rx_reject(IMUQ_ERR_CRC, &stats->crc);
    }
    return rx_done(rx, s, t, s->start_us, now_us, out);
}

static void rx_timeouts(imuq_dronecan_rx_t *rx, uint64_t now_us)
{
    for (size_t i = 0U; i < rx->cfg.slot_count; i++) {
        imuq_dronecan_rx_slot_t *s = &rx->cfg.slots[i];
        if (s->active && ((now_us - s->start_us) > IMUQ_DRONECAN_TRANSFER_TIMEOUT_US)) {
            slot_drop(s);
            rx->stats.timeouts++;
        }
    }
}

imuq_status_t imuq_dronecan_rx_accept(imuq_dronecan_rx_t *rx, const imuq_can_frame_t *frame,
                                      uint64_t now_us, imuq_dronecan_rx_transfer_t *out)
{
    if ((rx == NULL) || (frame == NULL) || (out == NULL)) {
        return IMUQ_ERR_NULL;
    }
    if (rx->ready != 1U) {
        return IMUQ_ERR_NOT_INIT;
    }
    rx_timeouts(rx, now_us);
    if (!frame->extended) {
        return rx_reject(IMUQ_ERR_UNKNOWN_ID, &rx->stats.malformed);
    }
    if (frame->fd || (frame->len == 0U) || (frame->len > 8U) ||
        (frame->id > IMUQ_CAN_MAX_EXT_ID)) {
        return rx_reject(IMUQ_ERR_LENGTH, &rx->stats.malformed);
    }
    imuq_dronecan_transfer_t t;
    if (parse_header(rx, frame->id, &t) != IMUQ_OK) {
        return rx_reject(IMUQ_ERR_UNKNOWN_ID, &rx->stats.unknown);
    }
    const uint8_t tail = frame->data[frame->len - 1U];
    const uint8_t toggle = ((tail & TAIL_TOGGLE) != 0U) ? 1U : 0U;
    const bool eot = (tail & TAIL_EOT) != 0U;
    const uint8_t n = (uint8_t)(frame->len - 1U);
    t.transfer_id = (uint8_t)(tail & IMUQ_DRONECAN_TRANSFER_ID_MASK);
    if ((tail & TAIL_SOT) != 0U) {
        return rx_start(rx, frame, &t, n, toggle != 0U, eot, now_us, out);
    }
    return rx_continue(rx, frame, &t, n, toggle, eot, now_us, out);
}

/* ---- node ------------------------------------------------------------------------------------ */

static const char default_name[] = "org.imuq.ahrs";

const imuq_dronecan_node_config_t imuq_dronecan_node_default_config = {
    42U, IMUQ_DRONECAN_PRIORITY_DEFAULT, STATUS_PERIOD_MAX_US, default_name,
    (uint8_t)IMUQ_VERSION_MAJOR, (uint8_t)IMUQ_VERSION_MINOR, 0U, 0U, 0U,
    {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U}};

static size_t name_len(const char *s)
{
    size_t n = 0U;
    while ((n <= IMUQ_DRONECAN_NAME_MAX) && (s[n] != '\0')) {
        n++;
    }
    return n;
}

imuq_status_t imuq_dronecan_node_init(imuq_dronecan_node_t *node,
                                      const imuq_dronecan_node_config_t *cfg)
{
    if ((node == NULL) || (cfg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    node->ready = 0U;
    if ((cfg->node_id == 0U) || (cfg->node_id > IMUQ_DRONECAN_MAX_NODE_ID) ||
        (cfg->priority > IMUQ_DRONECAN_MAX_PRIORITY) ||
        (cfg->status_period_us < STATUS_PERIOD_MIN_US) ||
        (cfg->status_period_us > STATUS_PERIOD_MAX_US) || (cfg->name == NULL)) {
        return IMUQ_ERR_CONFIG;
    }
    const size_t nl = name_len(cfg->name);
    if ((nl == 0U) || (nl > IMUQ_DRONECAN_NAME_MAX)) {
        return IMUQ_ERR_CONFIG;
    }
    node->cfg = *cfg;
    node->tid_solution = 0U;
    node->tid_raw_imu = 0U;
    node->tid_mag2 = 0U;
    node->tid_status = 0U;
    node->start_us = 0U;
    node->next_status_us = 0U;
    node->started = false;
    node->requests_answered = 0U;
    node->rx_type.kind = IMUQ_DRONECAN_KIND_REQUEST;
    node->rx_type.data_type_id = IMUQ_DRONECAN_GET_NODE_INFO_ID;
    node->rx_type.signature = IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE;
    node->rx_slot.buf = node->rx_buf;
    node->rx_slot.capacity = sizeof node->rx_buf;
    const imuq_dronecan_rx_config_t rc = {&node->rx_type, 1U, cfg->node_id, &node->rx_slot, 1U};
    const imuq_status_t st = imuq_dronecan_rx_init(&node->rx, &rc);
    if (st != IMUQ_OK) {
        return st;
    }
    node->ready = 1U;
    return IMUQ_OK;
}

void imuq_dronecan_health_from_flags(uint32_t flags, uint32_t errors, uint8_t *health,
                                     uint8_t *mode)
{
    uint8_t h = IMUQ_DRONECAN_HEALTH_OK;
    uint8_t m = IMUQ_DRONECAN_MODE_OPERATIONAL;
    if ((flags & FLAG_INITIALISED) == 0U) {
        m = IMUQ_DRONECAN_MODE_INITIALIZATION;
    }
    if ((flags & (FLAG_GYRO_ONLY | FLAG_REJECTED)) != 0U) {
        h = IMUQ_DRONECAN_HEALTH_WARNING;
    }
    if (errors != 0U) {
        h = IMUQ_DRONECAN_HEALTH_ERROR;
    }
    if (health != NULL) {
        *health = h;
    }
    if (mode != NULL) {
        *mode = m;
    }
}

/* Frame as a message of the node with *tid (advanced on success). */
static imuq_status_t publish(imuq_dronecan_node_t *node, uint16_t dtid, uint64_t sig,
                             uint8_t *tid, const uint8_t *payload, size_t len,
                             imuq_can_frame_t *frames, size_t capacity, size_t *count)
{
    const imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_MESSAGE, dtid, sig,
                                        node->cfg.priority, node->cfg.node_id, 0U, *tid};
    const imuq_status_t st = imuq_dronecan_encode_transfer(&t, payload, len, frames, capacity,
                                                           count);
    if (st == IMUQ_OK) {
        *tid = (uint8_t)((*tid + 1U) & IMUQ_DRONECAN_TRANSFER_ID_MASK);
    }
    return st;
}

static imuq_status_t node_check(const imuq_dronecan_node_t *node, const void *msg,
                                const imuq_can_frame_t *frames, size_t *count)
{
    if ((node == NULL) || (msg == NULL) || (frames == NULL) || (count == NULL)) {
        if (count != NULL) {
            *count = 0U;
        }
        return IMUQ_ERR_NULL;
    }
    *count = 0U;
    return (node->ready == 1U) ? IMUQ_OK : IMUQ_ERR_NOT_INIT;
}

imuq_status_t imuq_dronecan_node_publish_solution(imuq_dronecan_node_t *node,
                                                  const imuq_dronecan_solution_t *msg,
                                                  imuq_can_frame_t *frames, size_t capacity,
                                                  size_t *count)
{
    imuq_status_t st = node_check(node, msg, frames, count);
    uint8_t buf[IMUQ_DRONECAN_SOLUTION_LEN];
    size_t len = 0U;
    if (st == IMUQ_OK) {
        st = imuq_dronecan_solution_encode(msg, buf, sizeof buf, &len);
    }
    if (st == IMUQ_OK) {
        st = publish(node, IMUQ_DRONECAN_SOLUTION_ID, IMUQ_DRONECAN_SOLUTION_SIGNATURE,
                     &node->tid_solution, buf, len, frames, capacity, count);
    }
    return st;
}

imuq_status_t imuq_dronecan_node_publish_raw_imu(imuq_dronecan_node_t *node,
                                                 const imuq_dronecan_raw_imu_t *msg,
                                                 imuq_can_frame_t *frames, size_t capacity,
                                                 size_t *count)
{
    imuq_status_t st = node_check(node, msg, frames, count);
    uint8_t buf[IMUQ_DRONECAN_RAW_IMU_LEN];
    size_t len = 0U;
    if (st == IMUQ_OK) {
        st = imuq_dronecan_raw_imu_encode(msg, buf, sizeof buf, &len);
    }
    if (st == IMUQ_OK) {
        st = publish(node, IMUQ_DRONECAN_RAW_IMU_ID, IMUQ_DRONECAN_RAW_IMU_SIGNATURE,
                     &node->tid_raw_imu, buf, len, frames, capacity, count);
    }
    return st;
}

imuq_status_t imuq_dronecan_node_publish_mag2(imuq_dronecan_node_t *node,
                                              const imuq_dronecan_mag2_t *msg,
                                              imuq_can_frame_t *frames, size_t capacity,
                                              size_t *count)
{
    imuq_status_t st = node_check(node, msg, frames, count);
    uint8_t buf[IMUQ_DRONECAN_MAG2_LEN];
    size_t len = 0U;
    if (st == IMUQ_OK) {
        st = imuq_dronecan_mag2_encode(msg, buf, sizeof buf, &len);
    }
    if (st == IMUQ_OK) {
        st = publish(node, IMUQ_DRONECAN_MAG2_ID, IMUQ_DRONECAN_MAG2_SIGNATURE, &node->tid_mag2,
                     buf, len, frames, capacity, count);
    }
    return st;
}

static imuq_dronecan_node_status_t node_status_now(const imuq_dronecan_node_t *node,
                                                   uint64_t now_us, uint32_t flags,
                                                   uint32_t errors)
{
    imuq_dronecan_node_status_t s;
    const uint64_t up = (node->started && (now_us > node->start_us))
                            ? ((now_us - node->start_us) / US_PER_S) : 0U;
    s.uptime_sec = (up > 0xFFFFFFFFU) ? 0xFFFFFFFFU : (uint32_t)up;
    imuq_dronecan_health_from_flags(flags, errors, &s.health, &s.mode);
    s.sub_mode = 0U;
    s.vendor_specific_status_code = (uint16_t)(flags & 0xFFFFU);
    return s;
}

imuq_status_t imuq_dronecan_node_status_step(imuq_dronecan_node_t *node, uint64_t now_us,
                                             uint32_t flags, uint32_t errors,
                                             imuq_can_frame_t *frames, size_t capacity,
                                             size_t *count)
{
    imuq_status_t st = node_check(node, node, frames, count);
    if (st != IMUQ_OK) {
        return st;
    }
    if (!node->started) {
        node->started = true;
        node->start_us = now_us;
        node->next_status_us = now_us;
    }
    if (now_us < node->next_status_us) {
        return IMUQ_OK;
    }
    const imuq_dronecan_node_status_t s = node_status_now(node, now_us, flags, errors);
    uint8_t buf[IMUQ_DRONECAN_NODE_STATUS_LEN];
    size_t len = 0U;
    st = imuq_dronecan_node_status_encode(&s, buf, sizeof buf, &len);
    if (st == IMUQ_OK) {
        st = publish(node, IMUQ_DRONECAN_NODE_STATUS_ID, IMUQ_DRONECAN_NODE_STATUS_SIGNATURE,
                     &node->tid_status, buf, len, frames, capacity, count);
    }
    if (st == IMUQ_OK) {
        node->next_status_us += node->cfg.status_period_us;
        if (node->next_status_us <= now_us) { /* late: resynchronise instead of bursting */
            node->next_status_us = now_us + node->cfg.status_period_us;
        }
    }
    return st;
}

imuq_status_t imuq_dronecan_node_handle_frame(imuq_dronecan_node_t *node,
                                              const imuq_can_frame_t *frame, uint64_t now_us,
                                              uint32_t flags, uint32_t errors,
                                              imuq_can_frame_t *frames, size_t capacity,
                                              size_t *count)
{
    imuq_status_t st = node_check(node, frame, frames, count);
    if (st != IMUQ_OK) {
        return st;
    }
    imuq_dronecan_rx_transfer_t tr;
    st = imuq_dronecan_rx_accept(&node->rx, frame, now_us, &tr);
    if (st == IMUQ_ERR_UNKNOWN_ID) {
        return IMUQ_OK; /* not for this node */
    }
    if (st != IMUQ_OK) {
        return (st == IMUQ_INFO_PENDING) ? IMUQ_ERR_LENGTH : st; /* requests are empty */
    }
    imuq_dronecan_node_info_t info;
    info.status = node_status_now(node, now_us, flags, errors);
    info.sw_major = node->cfg.sw_major;
    info.sw_minor = node->cfg.sw_minor;
    info.sw_optional_field_flags = (node->cfg.sw_vcs_commit != 0U) ? 1U : 0U;
    info.sw_vcs_commit = node->cfg.sw_vcs_commit;
    info.sw_image_crc = 0U;
    info.hw_major = node->cfg.hw_major;
    info.hw_minor = node->cfg.hw_minor;
    for (unsigned i = 0U; i < IMUQ_DRONECAN_UNIQUE_ID_LEN; i++) {
        info.unique_id[i] = node->cfg.unique_id[i];
    }
    info.certificate = NULL;
    info.certificate_len = 0U;
    info.name = (const uint8_t *)(const void *)node->cfg.name;
    info.name_len = name_len(node->cfg.name);
    uint8_t buf[IMUQ_DRONECAN_NODE_INFO_FIXED_LEN + IMUQ_DRONECAN_NAME_MAX];
    size_t len = 0U;
    st = imuq_dronecan_node_info_encode(&info, buf, sizeof buf, &len);
    if (st != IMUQ_OK) {
        return st;
    }
    const imuq_dronecan_transfer_t t = {IMUQ_DRONECAN_KIND_RESPONSE,
                                        IMUQ_DRONECAN_GET_NODE_INFO_ID,
                                        IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE,
                                        tr.t.priority, node->cfg.node_id, tr.t.source_node_id,
                                        tr.t.transfer_id};
    st = imuq_dronecan_encode_transfer(&t, buf, len, frames, capacity, count);
    if (st == IMUQ_OK) {
        node->requests_answered++;
    }
    return st;
}
