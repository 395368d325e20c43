/* libFuzzer target: the CAN message codec (can.h), classic and FD, every message.
 *
 * Each input is a receive configuration followed by a sequence of steps:
 * - raw frame: any identifier (often a valid one, so the deeper checks are reached), any
 *   extended/FD flags, any len (0..255), any payload -> decode;
 * - encoded frame: fuzzed physical values (NaN, Inf, huge, ...) encoded for any message and
 *   node, then decoded;
 * - bit flip: an encoded protected frame with one payload bit flipped -> must be IMUQ_ERR_CRC;
 * - the transmit scheduler with a fuzzed configuration and capacity.
 * Properties: every call returns a documented status; decoded values are always finite and the
 * quaternion unit; on the "untouched" errors neither the values nor the receiver state
 * change; the result never depends on bytes past len (each frame is decoded twice, with two
 * different fillings past len, and a frame with len > 64 sits at the very end of a heap block
 * so that ASan sees any read past the struct); the encoder writes len bytes and zero after;
 * an encode -> decode round trip is accepted and reproduces in-range values within 1 LSB.
 *
 * fuzz-needs: imuq_can_encode imuq_can_rx_decode imuq_can_rx_init imuq_can_tx_step
 * fuzz-args: -max_len=4096 */
#include "fuzz_util.h"

#include "imuq/can.h"

typedef struct ctx {
    imuq_can_rx_t rx;
    imuq_can_rx_config_t cfg;
    uint32_t base;
    int extended;
} ctx_t;

static int values_ok(const imuq_can_values_t *v)
{
    double n;
    if (!(fz_finite(v->quat.w) && fz_finite(v->quat.x) && fz_finite(v->quat.y) &&
          fz_finite(v->quat.z) && fz_finite(v->euler.roll) && fz_finite(v->euler.pitch) &&
          fz_finite(v->euler.yaw) && fz_finite(v->gyr_rad_s.x) && fz_finite(v->gyr_rad_s.y) &&
          fz_finite(v->gyr_rad_s.z) && fz_finite(v->acc_m_s2.x) && fz_finite(v->acc_m_s2.y) &&
          fz_finite(v->acc_m_s2.z))) {
        return 0;
    }
    n = sqrt((double)v->quat.w * (double)v->quat.w + (double)v->quat.x * (double)v->quat.x +
             (double)v->quat.y * (double)v->quat.y + (double)v->quat.z * (double)v->quat.z);
    return fabs(n - 1.0) <= 1e-5;
}

static int decode_status_ok(imuq_status_t s)
{
    return s == IMUQ_OK || s == IMUQ_ERR_UNKNOWN_ID || s == IMUQ_ERR_LENGTH || s == IMUQ_ERR_CRC ||
           s == IMUQ_INFO_SEQUENCE || s == IMUQ_ERR_DEGENERATE || s == IMUQ_ERR_NOT_FINITE;
}

/* Decodes *f with rx, checking the contract; returns the status. */
static imuq_status_t decode_checked(ctx_t *c, const imuq_can_frame_t *f, imuq_can_values_t *v,
                                    imuq_can_rx_result_t *r)
{
    imuq_can_rx_t before = c->rx;
    imuq_can_values_t vbefore = *v;
    imuq_status_t s = imuq_can_rx_decode(&c->rx, f, v, r);
    FZ_CHECK(decode_status_ok(s), "decode status %d (id %x len %u fd %d)", (int)s,
             (unsigned)f->id, (unsigned)f->len, (int)f->fd);
    FZ_CHECK(values_ok(v), "decode gave non-finite values or non-unit quat, status %d id %x",
             (int)s, (unsigned)f->id);
    FZ_CHECK(r->decoded == (s != IMUQ_ERR_UNKNOWN_ID && s != IMUQ_ERR_LENGTH && s != IMUQ_ERR_CRC),
             "decoded %d on status %d", (int)r->decoded, (int)s);
    if (s == IMUQ_ERR_UNKNOWN_ID || s == IMUQ_ERR_LENGTH || s == IMUQ_ERR_CRC) {
        FZ_CHECK(memcmp(&before, &c->rx, sizeof before) == 0, "rx state changed on status %d",
                 (int)s);
        FZ_CHECK(memcmp(&vbefore, v, sizeof vbefore) == 0, "values written on status %d", (int)s);
    }
    if (s == IMUQ_INFO_SEQUENCE) {
        FZ_CHECK(r->lost < (r->msg == IMUQ_CAN_MSG_FD_STATE ? 256U : 16U), "lost %u",
                 (unsigned)r->lost);
        FZ_CHECK(r->repeated ? r->lost == 0U : r->lost > 0U, "repeated %d lost %u",
                 (int)r->repeated, (unsigned)r->lost);
    }
    if (s != IMUQ_ERR_UNKNOWN_ID) {
        FZ_CHECK((int)r->msg >= 0 && r->msg < IMUQ_CAN_MSG_COUNT && r->node_id <= 15U,
                 "result msg %d node %u", (int)r->msg, (unsigned)r->node_id);
    }
    return s;
}

/* Decodes a copy of f twice, with different bytes past len, and compares everything. */
static imuq_status_t decode_both(ctx_t *c, const imuq_can_frame_t *f, imuq_can_values_t *v,
                                 imuq_can_rx_result_t *r)
{
    ctx_t c2 = *c;
    imuq_can_values_t v2 = *v;
    imuq_can_rx_result_t r2;
    imuq_can_frame_t g = *f;
    imuq_status_t s1;
    imuq_status_t s2;
    unsigned i;
    memset(r, 0, sizeof *r);
    memset(&r2, 0, sizeof r2);
    for (i = f->len; i < IMUQ_CAN_MAX_DLEN; ++i) {
        g.data[i] = (uint8_t)(0xA5U ^ i);
    }
    s1 = decode_checked(c, f, v, r);
    s2 = decode_checked(&c2, &g, &v2, &r2);
    FZ_CHECK(s1 == s2 && memcmp(&c->rx, &c2.rx, sizeof c->rx) == 0 &&
                 memcmp(v, &v2, sizeof v2) == 0 && memcmp(r, &r2, sizeof r2) == 0,
             "result depends on bytes past len (len %u, status %d / %d)", (unsigned)f->len,
             (int)s1, (int)s2);
    return s1;
}

static uint32_t pick_id(fz_cursor_t *in, const ctx_t *c)
{
    uint8_t k = fz_u8(in);
    if (k < 0xC0U) {
        return imuq_can_id(c->base, (imuq_can_msg_t)(k % 6U), (uint8_t)((k >> 3) & 0x0FU));
    }
    return fz_u32(in) & (k & 1U ? 0x1FFFFFFFU : 0x7FFU);
}

static void step_raw(fz_cursor_t *in, ctx_t *c)
{
    /* The frame sits at the end of an exact-size heap block (ASan catches reads past it). */
    imuq_can_frame_t *f = malloc(sizeof *f);
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    uint8_t flags;
    unsigned n;
    unsigned i;
    FZ_CHECK(f != NULL, "malloc");
    memset(f, 0, sizeof *f);
    f->id = pick_id(in, c);
    flags = fz_u8(in);
    f->extended = (flags & 1U) ? !c->extended : (c->extended != 0);
    f->fd = (flags & 2U) != 0U;
    f->len = fz_u8(in);
    if ((flags & 4U) == 0U) {
        f->len = (uint8_t)(f->fd ? 64U : 8U); /* mostly the right length */
    }
    n = f->len < IMUQ_CAN_MAX_DLEN ? f->len : IMUQ_CAN_MAX_DLEN;
    for (i = 0; i < n; ++i) {
        f->data[i] = fz_u8(in);
    }
    if ((flags & 8U) != 0U && n >= 2U) {
        /* Fix the CRC-8 now and then, so that counters and values are reached. */
        uint8_t buf[2 + 7];
        uint16_t did = imuq_can_data_id((imuq_can_msg_t)(((f->id - c->base) >> 4) % 6U),
                                        (uint8_t)(f->id & 0x0FU));
        buf[0] = (uint8_t)(did & 0xFFU);
        buf[1] = (uint8_t)(did >> 8);
        for (i = 1; i < 8U; ++i) {
            buf[i + 1U] = f->data[i];
        }
        f->data[0] = imuq_crc8_sae_j1850(buf, sizeof buf);
    }
    if (f->len <= IMUQ_CAN_MAX_DLEN) {
        (void)decode_both(c, f, &v, &r);
    } else {
        imuq_status_t s = decode_checked(c, f, &v, &r);
        FZ_CHECK(s == IMUQ_ERR_LENGTH || s == IMUQ_ERR_UNKNOWN_ID, "len %u accepted: %d",
                 (unsigned)f->len, (int)s);
    }
    free(f);
}

static imuq_can_values_t rd_values(fz_cursor_t *in)
{
    imuq_can_values_t v;
    v.quat.w = fz_float(in);
    v.quat.x = fz_float(in);
    v.quat.y = fz_float(in);
    v.quat.z = fz_float(in);
    v.euler.roll = fz_float(in);
    v.euler.pitch = fz_float(in);
    v.euler.yaw = fz_float(in);
    v.gyr_rad_s.x = fz_float(in);
    v.gyr_rad_s.y = fz_float(in);
    v.gyr_rad_s.z = fz_float(in);
    v.acc_m_s2.x = fz_float(in);
    v.acc_m_s2.y = fz_float(in);
    v.acc_m_s2.z = fz_float(in);
    v.flags = fz_u32(in);
    v.rejected_samples = fz_u32(in);
    v.errors = fz_u32(in);
    v.sample_count = fz_u32(in);
    v.timestamp_us = fz_u32(in);
    return v;
}

static int close_lsb(float sent, float got, float lsb)
{
    if (!fz_finite(sent) || fabsf(sent) > 32767.0f * lsb) {
        return 1; /* saturated or replaced: not judged here */
    }
    return fabs((double)sent - (double)got) <= 0.5 * (double)lsb * 1.001 + 1e-6 * fabs((double)sent);
}

static void step_encode(fz_cursor_t *in, ctx_t *c, int flip)
{
    imuq_can_addr_t addr;
    imuq_can_frame_t f;
    imuq_can_frame_t before;
    imuq_can_values_t in_v = rd_values(in);
    imuq_can_values_t out_v = imuq_can_values_zero();
    imuq_can_rx_result_t r;
    uint8_t m = fz_u8(in);
    uint8_t node = fz_u8(in);
    uint8_t counter = fz_u8(in);
    uint16_t bit = fz_u16(in);
    imuq_can_msg_t msg = (imuq_can_msg_t)(m % 8U); /* 6 and 7 are invalid */
    imuq_status_t s;
    unsigned i;
    addr.base_id = c->base;
    addr.extended = c->extended != 0;
    addr.node_id = (uint8_t)(node % 18U); /* 16 and 17 are invalid */
    memset(&f, 0x5A, sizeof f);
    before = f;
    s = imuq_can_encode(&addr, msg, counter, &in_v, &f);
    if ((int)msg >= (int)IMUQ_CAN_MSG_COUNT || addr.node_id > 15U) {
        FZ_CHECK(s == IMUQ_ERR_RANGE && memcmp(&f, &before, sizeof f) == 0,
                 "encode of invalid msg %d node %u: %d", (int)msg, (unsigned)addr.node_id, (int)s);
        return;
    }
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_SATURATED || s == IMUQ_INFO_REPLACED,
             "encode status %d", (int)s);
    FZ_CHECK(f.len == imuq_can_msg_len(msg) && (f.fd != 0) == (msg == IMUQ_CAN_MSG_FD_STATE) &&
                 (f.extended != 0) == (c->extended != 0) &&
                 f.id == imuq_can_id(c->base, msg, addr.node_id),
             "encoded frame header id %x len %u fd %d", (unsigned)f.id, (unsigned)f.len, (int)f.fd);
    for (i = f.len; i < IMUQ_CAN_MAX_DLEN; ++i) {
        FZ_CHECK(f.data[i] == 0U, "byte %u past len is %02x", i, (unsigned)f.data[i]);
    }
    if (flip) {
        if (msg == IMUQ_CAN_MSG_QUAT) {
            return; /* unprotected by design */
        }
        i = bit % (8U * f.len);
        f.data[i / 8U] = (uint8_t)(f.data[i / 8U] ^ (1U << (i % 8U)));
        s = decode_both(c, &f, &out_v, &r);
        FZ_CHECK(s == IMUQ_ERR_CRC || s == IMUQ_ERR_UNKNOWN_ID,
                 "bit %u flipped in msg %d went undetected: status %d", i, (int)msg, (int)s);
        return;
    }
    s = decode_both(c, &f, &out_v, &r);
    if (((c->cfg.node_mask >> addr.node_id) & 1U) == 0U) {
        FZ_CHECK(s == IMUQ_ERR_UNKNOWN_ID, "node %u not in mask %04x: status %d",
                 (unsigned)addr.node_id, (unsigned)c->cfg.node_mask, (int)s);
        return;
    }
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_SEQUENCE || s == IMUQ_ERR_DEGENERATE,
             "round trip of msg %d rejected: %d", (int)msg, (int)s);
    FZ_CHECK(r.msg == msg && r.node_id == addr.node_id, "round trip msg %d node %u -> %d %u",
             (int)msg, (unsigned)addr.node_id, (int)r.msg, (unsigned)r.node_id);
    if (msg == IMUQ_CAN_MSG_GYRO) {
        FZ_CHECK(close_lsb(in_v.gyr_rad_s.x, out_v.gyr_rad_s.x, IMUQ_CAN_GYRO_SCALE_RAD_S) &&
                     close_lsb(in_v.gyr_rad_s.y, out_v.gyr_rad_s.y, IMUQ_CAN_GYRO_SCALE_RAD_S) &&
                     close_lsb(in_v.gyr_rad_s.z, out_v.gyr_rad_s.z, IMUQ_CAN_GYRO_SCALE_RAD_S),
                 "gyro round trip %a -> %a", (double)in_v.gyr_rad_s.x, (double)out_v.gyr_rad_s.x);
    }
    if (msg == IMUQ_CAN_MSG_ACCEL) {
        FZ_CHECK(close_lsb(in_v.acc_m_s2.x, out_v.acc_m_s2.x, IMUQ_CAN_ACCEL_SCALE_M_S2) &&
                     close_lsb(in_v.acc_m_s2.y, out_v.acc_m_s2.y, IMUQ_CAN_ACCEL_SCALE_M_S2) &&
                     close_lsb(in_v.acc_m_s2.z, out_v.acc_m_s2.z, IMUQ_CAN_ACCEL_SCALE_M_S2),
                 "acc round trip %a -> %a", (double)in_v.acc_m_s2.x, (double)out_v.acc_m_s2.x);
    }
    if (msg == IMUQ_CAN_MSG_QUAT && fz_finite(in_v.quat.w) && fz_finite(in_v.quat.x) &&
        fz_finite(in_v.quat.y) && fz_finite(in_v.quat.z)) {
        FZ_CHECK(close_lsb(in_v.quat.w, r.quat_wire.w, IMUQ_CAN_QUAT_SCALE) &&
                     close_lsb(in_v.quat.x, r.quat_wire.x, IMUQ_CAN_QUAT_SCALE) &&
                     close_lsb(in_v.quat.y, r.quat_wire.y, IMUQ_CAN_QUAT_SCALE) &&
                     close_lsb(in_v.quat.z, r.quat_wire.z, IMUQ_CAN_QUAT_SCALE),
                 "quat round trip %a -> %a", (double)in_v.quat.w, (double)r.quat_wire.w);
    }
}

static void step_tx(fz_cursor_t *in, ctx_t *c)
{
    imuq_can_tx_config_t cfg = imuq_can_tx_default_config;
    imuq_can_tx_t tx;
    imuq_can_frame_t frames[IMUQ_CAN_MSG_COUNT + 1];
    imuq_can_values_t v = rd_values(in);
    size_t count = 99U;
    size_t cap = fz_u8(in) % (IMUQ_CAN_MSG_COUNT + 2U);
    unsigned steps = fz_u8(in) % 40U;
    unsigned i;
    imuq_status_t s;
    cfg.addr.base_id = (fz_u8(in) & 1U) ? fz_u32(in) : c->base;
    cfg.addr.extended = (fz_u8(in) & 1U) != 0U;
    cfg.addr.node_id = fz_u8(in);
    for (i = 0; i < IMUQ_CAN_MSG_COUNT; ++i) {
        cfg.divider[i] = (uint16_t)(fz_u8(in) % 5U);
    }
    s = imuq_can_tx_init(&tx, &cfg);
    FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_CONFIG, "tx_init %d", (int)s);
    if (s != IMUQ_OK) {
        FZ_CHECK(imuq_can_tx_step(&tx, &v, frames, cap, &count) == IMUQ_ERR_NOT_INIT,
                 "tx_step after failed init");
        return;
    }
    for (i = 0; i < steps; ++i) {
        s = imuq_can_tx_step(&tx, &v, frames, cap, &count);
        FZ_CHECK(s == IMUQ_OK || s == IMUQ_INFO_SATURATED || s == IMUQ_INFO_REPLACED ||
                     s == IMUQ_ERR_LENGTH,
                 "tx_step %d", (int)s);
        FZ_CHECK(count <= cap, "tx_step wrote %zu frames into capacity %zu", count, cap);
        if (s == IMUQ_ERR_LENGTH) {
            FZ_CHECK(count == 0U, "count %zu on IMUQ_ERR_LENGTH", count);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t in = fz_init(data, size);
    ctx_t c;
    uint8_t b = fz_u8(&in);
    imuq_status_t s;
    imuq_can_frame_t f;
    imuq_can_values_t v = imuq_can_values_zero();
    imuq_can_rx_result_t r;

    memset(&c, 0, sizeof c);
    c.extended = (b & 1U) != 0U;
    c.base = (b & 2U) ? (fz_u32(&in) & (c.extended ? 0x1FFFFFFFU : 0x7FFU)) : IMUQ_CAN_DEFAULT_BASE_ID;
    c.cfg = imuq_can_rx_default_config;
    c.cfg.base_id = c.base;
    c.cfg.extended = c.extended != 0;
    c.cfg.node_mask = (b & 4U) ? fz_u16(&in) : 0xFFFFU;
    memset(&f, 0, sizeof f);
    FZ_CHECK(imuq_can_rx_decode(&c.rx, &f, &v, &r) == IMUQ_ERR_NOT_INIT, "decode before init");
    s = imuq_can_rx_init(&c.rx, &c.cfg);
    if (s != IMUQ_OK) {
        FZ_CHECK(s == IMUQ_ERR_CONFIG, "rx_init %d", (int)s);
        c.base = IMUQ_CAN_DEFAULT_BASE_ID;
        c.cfg.base_id = c.base;
        FZ_CHECK(imuq_can_rx_init(&c.rx, &c.cfg) == IMUQ_OK, "rx_init default base");
    }
    FZ_CHECK(imuq_can_rx_decode(&c.rx, NULL, &v, &r) == IMUQ_ERR_NULL, "decode NULL frame");
    while (fz_more(&in)) {
        switch (fz_u8(&in) % 4U) {
        case 0: step_raw(&in, &c); break;
        case 1: step_encode(&in, &c, 0); break;
        case 2: step_encode(&in, &c, 1); break;
        default: step_tx(&in, &c); break;
        }
    }
    return 0;
}
