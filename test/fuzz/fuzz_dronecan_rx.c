/* libFuzzer target: the DroneCAN reassembler and message decoders (dronecan.h).
 *
 * Each input is a sequence of steps on one receiver (3 slots of 64 bytes, every imuq type):
 * - raw frame: any identifier, flags, len 0..255 (len > 8 only with the bytes in the struct),
 *   any payload, any time step -> rx_accept;
 * - real transfer: a Solution / NodeStatus / GetNodeInfo response encoded by the library,
 *   its frames fed in a fuzzed order, with fuzzed drops, repeats and single-bit flips;
 * - a fuzzed payload through every decoder.
 * Properties: every status is a documented one; a complete transfer's payload lies in a
 * slot buffer and is no longer than its capacity; an unchanged in-order transfer always
 * completes with the payload sent; a multi-frame transfer with a flipped payload bit, a lost
 * or a moved frame never completes with a payload different from the one sent (CRC,
 * toggle; a flipped bit of a single-frame transfer is undetectable by design); decoders only
 * return IMUQ_OK or IMUQ_ERR_LENGTH and read no byte past len (ASan: payload copied to a
 * heap block of exactly len bytes).
 *
 * fuzz-needs: imuq_dronecan_rx_accept imuq_dronecan_rx_init imuq_dronecan_encode_transfer
 * fuzz-args: -max_len=4096 */
#include "fuzz_util.h"

#include "imuq/dronecan.h"

#define SLOTS 3U

typedef struct ctx {
    imuq_dronecan_rx_t rx;
    imuq_dronecan_rx_slot_t slots[SLOTS];
    uint8_t bufs[SLOTS][64];
    imuq_dronecan_rx_type_t types[3];
    uint64_t now;
} ctx_t;

static int accept_ok(imuq_status_t s)
{
    return s == IMUQ_OK || s == IMUQ_INFO_PENDING || s == IMUQ_ERR_LENGTH ||
           s == IMUQ_ERR_UNKNOWN_ID || s == IMUQ_ERR_SEQUENCE || s == IMUQ_ERR_CRC;
}

static imuq_status_t feed(ctx_t *c, const imuq_can_frame_t *f, imuq_dronecan_rx_transfer_t *t)
{
    imuq_status_t s = imuq_dronecan_rx_accept(&c->rx, f, c->now, t);
    FZ_CHECK(accept_ok(s), "rx_accept status %d", (int)s);
    if (s == IMUQ_OK) {
        int inside = 0;
        for (size_t i = 0U; i < SLOTS; i++) {
            if (t->payload == c->bufs[i] && t->len <= sizeof c->bufs[i]) {
                inside = 1;
            }
        }
        FZ_CHECK(inside, "payload outside the slots (len %zu)", t->len);
    }
    return s;
}

static void step_raw(fz_cursor_t *in, ctx_t *c)
{
    imuq_can_frame_t f;
    imuq_dronecan_rx_transfer_t t;
    memset(&f, 0, sizeof f);
    f.id = fz_u32(in);
    const uint8_t flags = fz_u8(in);
    f.extended = (flags & 1U) == 0U;
    f.fd = (flags & 2U) != 0U;
    if ((flags & 4U) == 0U) {
        f.id &= 0x1FFFFFFFU;
    }
    f.len = fz_u8(in);
    if (f.len > IMUQ_CAN_MAX_DLEN) {
        f.len = (uint8_t)(IMUQ_CAN_MAX_DLEN + (f.len & 1U));
    }
    for (size_t i = 0U; i < 8U; i++) {
        f.data[i] = fz_u8(in);
    }
    c->now += fz_u16(in) * 100U;
    (void)feed(c, &f, &t);
}

static void step_transfer(fz_cursor_t *in, ctx_t *c)
{
    uint8_t payload[64];
    size_t len = 0U;
    const uint8_t kind = fz_u8(in) % 3U;
    uint16_t dtid = IMUQ_DRONECAN_SOLUTION_ID;
    uint64_t sig = IMUQ_DRONECAN_SOLUTION_SIGNATURE;
    imuq_dronecan_kind_t k = IMUQ_DRONECAN_KIND_MESSAGE;
    if (kind == 0U) {
        imuq_dronecan_solution_t s;
        s.timestamp_us = fz_u32(in);
        for (int i = 0; i < 4; i++) {
            s.orientation_xyzw[i] = fz_u16(in);
        }
        for (int i = 0; i < 3; i++) {
            s.angular_velocity[i] = fz_u16(in);
            s.linear_acceleration[i] = fz_u16(in);
        }
        FZ_CHECK(imuq_dronecan_solution_encode(&s, payload, sizeof payload, &len) == IMUQ_OK, "enc");
    } else if (kind == 1U) {
        const imuq_dronecan_node_status_t s = {fz_u32(in), (uint8_t)(fz_u8(in) & 3U), 0U, 0U, fz_u16(in)};
        FZ_CHECK(imuq_dronecan_node_status_encode(&s, payload, sizeof payload, &len) == IMUQ_OK, "enc");
        dtid = IMUQ_DRONECAN_NODE_STATUS_ID;
        sig = IMUQ_DRONECAN_NODE_STATUS_SIGNATURE;
    } else {
        len = fz_u8(in) % 60U;
        for (size_t i = 0U; i < len; i++) {
            payload[i] = fz_u8(in);
        }
        dtid = IMUQ_DRONECAN_GET_NODE_INFO_ID;
        sig = IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE;
        k = IMUQ_DRONECAN_KIND_RESPONSE;
    }
    const imuq_dronecan_transfer_t t = {k, dtid, sig, (uint8_t)(fz_u8(in) & 31U),
                                        (uint8_t)(1U + fz_u8(in) % 127U), 5U,
                                        (uint8_t)(fz_u8(in) & 31U)};
    imuq_can_frame_t fr[12];
    size_t n = 0U;
    FZ_CHECK(imuq_dronecan_encode_transfer(&t, payload, len, fr, 12U, &n) == IMUQ_OK, "frame");
    const uint8_t mode = fz_u8(in);
    int tampered = 0;   /* a lost, moved or flipped frame in a multi-frame transfer */
    int unprotected = 0; /* a flipped bit in a single-frame transfer (no CRC by design) */
    if ((mode & 3U) == 1U && n > 1U) { /* drop one */
        const size_t d = fz_u8(in) % n;
        for (size_t i = d; i + 1U < n; i++) {
            fr[i] = fr[i + 1U];
        }
        n--;
        tampered = 1;
    } else if ((mode & 3U) == 2U) { /* flip one payload bit (not the tail) */
        const size_t i = fz_u8(in) % n;
        if (fr[i].len > 1U) {
            const uint8_t bit = fz_u8(in);
            fr[i].data[(bit >> 3) % (fr[i].len - 1U)] ^= (uint8_t)(1U << (bit & 7U));
            if (n > 1U) {
                tampered = 1;
            } else {
                unprotected = 1;
            }
        }
    } else if ((mode & 3U) == 3U && n > 2U) { /* swap two continuation frames */
        const size_t a = 1U + fz_u8(in) % (n - 1U);
        const size_t b = 1U + fz_u8(in) % (n - 1U);
        if (a != b && ((a ^ b) & 1U) != 0U) {
            const imuq_can_frame_t tmp = fr[a];
            fr[a] = fr[b];
            fr[b] = tmp;
            tampered = 1;
        }
    }
    /* A fresh receiver, so that slot state from the raw steps cannot interfere. */
    ctx_t local;
    memcpy(local.types, c->types, sizeof local.types);
    for (size_t i = 0U; i < SLOTS; i++) {
        local.slots[i].buf = local.bufs[i];
        local.slots[i].capacity = sizeof local.bufs[i];
    }
    const imuq_dronecan_rx_config_t cfg = {local.types, 3U, 5U, local.slots, SLOTS};
    FZ_CHECK(imuq_dronecan_rx_init(&local.rx, &cfg) == IMUQ_OK, "init");
    local.now = c->now;
    int done = 0;
    imuq_dronecan_rx_transfer_t tr;
    for (size_t i = 0U; i < n; i++) {
        if (feed(&local, &fr[i], &tr) == IMUQ_OK) {
            done++;
            if (!unprotected) {
                FZ_CHECK(tr.len == len && memcmp(tr.payload, payload, len) == 0,
                         "completed with a payload that was not sent (len %zu/%zu)", tr.len, len);
            }
        }
    }
    if (!tampered) {
        FZ_CHECK(done == 1, "an intact transfer did not complete (%d)", done);
    }
    (void)c;
}

static void step_decode(fz_cursor_t *in)
{
    const size_t len = fz_u8(in) % 140U;
    uint8_t *p = malloc(len > 0U ? len : 1U);
    for (size_t i = 0U; i < len; i++) {
        p[i] = fz_u8(in);
    }
    imuq_dronecan_solution_t s;
    imuq_dronecan_raw_imu_t r;
    imuq_dronecan_mag2_t m;
    imuq_dronecan_node_status_t st;
    imuq_dronecan_node_info_t ni;
    imuq_status_t e[5];
    e[0] = imuq_dronecan_solution_decode(p, len, &s);
    e[1] = imuq_dronecan_raw_imu_decode(p, len, &r);
    e[2] = imuq_dronecan_mag2_decode(p, len, &m);
    e[3] = imuq_dronecan_node_status_decode(p, len, &st);
    e[4] = imuq_dronecan_node_info_decode(p, len, &ni);
    for (int i = 0; i < 5; i++) {
        FZ_CHECK(e[i] == IMUQ_OK || e[i] == IMUQ_ERR_LENGTH, "decoder %d status %d", i, (int)e[i]);
    }
    if (e[4] == IMUQ_OK) {
        FZ_CHECK(ni.name_len <= IMUQ_DRONECAN_NAME_MAX && ni.certificate_len <= 255U &&
                     ni.name + ni.name_len <= p + len && ni.certificate + ni.certificate_len <= p + len,
                 "node info arrays outside the payload");
    }
    free(p);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t in = fz_init(data, size);
    ctx_t c;
    const imuq_dronecan_rx_type_t types[3] = {
        {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_SOLUTION_ID, IMUQ_DRONECAN_SOLUTION_SIGNATURE},
        {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_NODE_STATUS_ID, IMUQ_DRONECAN_NODE_STATUS_SIGNATURE},
        {IMUQ_DRONECAN_KIND_RESPONSE, IMUQ_DRONECAN_GET_NODE_INFO_ID,
         IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE}};
    memset(&c, 0, sizeof c);
    memcpy(c.types, types, sizeof types);
    for (size_t i = 0U; i < SLOTS; i++) {
        c.slots[i].buf = c.bufs[i];
        c.slots[i].capacity = sizeof c.bufs[i];
    }
    const imuq_dronecan_rx_config_t cfg = {c.types, 3U, (uint8_t)(fz_u8(&in) & 127U), c.slots, SLOTS};
    FZ_CHECK(imuq_dronecan_rx_init(&c.rx, &cfg) == IMUQ_OK, "init");
    while (fz_more(&in)) {
        switch (fz_u8(&in) % 3U) {
        case 0: step_raw(&in, &c); break;
        case 1: step_transfer(&in, &c); break;
        default: step_decode(&in); break;
        }
    }
    return 0;
}
