/* libFuzzer target: the CANopen device (canopen.h): SDO server, NMT, SYNC, step.
 *
 * Each input is a sequence of steps on one device (node from the input):
 * - SDO request: fuzzed command byte, an index near the dictionary (or any), sub-index,
 *   data, length 0..255 (the length is usually 8);
 * - NMT command (any byte, any node), SYNC (any length), a raw frame with any identifier;
 * - step at a fuzzed later time with fuzzed values.
 * Properties: every status is documented; an SDO answer is one 8-byte frame on 0x580 + node
 * echoing index and sub-index, with command 0x43/0x47/0x4B/0x4F (upload), 0x60 (download) or
 * 0x80 (abort with one of the documented codes); after every step the dictionary stays
 * consistent: each TPDO maps at most 8 entries and 64 bits, and a TPDO frame is exactly as
 * long as its mapping; the NMT state is always one of the four; capacity is respected.
 *
 * fuzz-needs: imuq_canopen_init imuq_canopen_handle_frame imuq_canopen_step
 * fuzz-args: -max_len=4096 */
#include "fuzz_util.h"

#include "imuq/canopen.h"

static const uint32_t codes[] = {
    IMUQ_CANOPEN_ABORT_COMMAND, IMUQ_CANOPEN_ABORT_UNSUPPORTED, IMUQ_CANOPEN_ABORT_READ_ONLY,
    IMUQ_CANOPEN_ABORT_NO_OBJECT, IMUQ_CANOPEN_ABORT_NOT_MAPPABLE, IMUQ_CANOPEN_ABORT_PDO_LENGTH,
    IMUQ_CANOPEN_ABORT_LENGTH_HIGH, IMUQ_CANOPEN_ABORT_LENGTH_LOW, IMUQ_CANOPEN_ABORT_NO_SUBINDEX,
    IMUQ_CANOPEN_ABORT_VALUE, IMUQ_CANOPEN_ABORT_VALUE_HIGH};

static const uint16_t indices[] = {0x1000, 0x1001, 0x1005, 0x1017, 0x1018, 0x1800, 0x1801,
                                   0x1802, 0x1803, 0x1804, 0x1A00, 0x1A01, 0x1A02, 0x1A03,
                                   0x1A04, 0x2001, 0x2002, 0x2003, 0x2004, 0x2005, 0x2006};

static void check_answer(const imuq_canopen_device_t *d, const imuq_can_frame_t *rq,
                         const imuq_can_frame_t *a)
{
    FZ_CHECK(a->id == IMUQ_CANOPEN_COB_SDO_TX + d->cfg.node_id && a->len == 8U && !a->extended,
             "SDO answer id %x len %u", (unsigned)a->id, (unsigned)a->len);
    FZ_CHECK(a->data[1] == rq->data[1] && a->data[2] == rq->data[2] && a->data[3] == rq->data[3],
             "index/sub not echoed");
    const uint8_t c = a->data[0];
    if (c == 0x80U) {
        const uint32_t code = (uint32_t)a->data[4] | ((uint32_t)a->data[5] << 8) |
                              ((uint32_t)a->data[6] << 16) | ((uint32_t)a->data[7] << 24);
        int known = 0;
        for (size_t i = 0U; i < sizeof codes / sizeof codes[0]; i++) {
            known |= (codes[i] == code);
        }
        FZ_CHECK(known, "abort code %08x not documented", (unsigned)code);
    } else {
        FZ_CHECK(c == 0x43U || c == 0x47U || c == 0x4BU || c == 0x4FU || c == 0x60U,
                 "SDO answer command %02x", (unsigned)c);
    }
}

static void check_dictionary(const imuq_canopen_device_t *d)
{
    FZ_CHECK(d->state == IMUQ_CANOPEN_STATE_INITIALISING || d->state == IMUQ_CANOPEN_STATE_STOPPED ||
                 d->state == IMUQ_CANOPEN_STATE_OPERATIONAL ||
                 d->state == IMUQ_CANOPEN_STATE_PRE_OPERATIONAL,
             "state %d", (int)d->state);
    for (unsigned k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
        const imuq_canopen_tpdo_config_t *p = &d->tpdo[k];
        unsigned bits = 0U;
        FZ_CHECK(p->map_count <= 8U, "map count %u", (unsigned)p->map_count);
        for (unsigned i = 0U; i < p->map_count; i++) {
            bits += p->map[i] & 0xFFU;
        }
        FZ_CHECK(bits <= 64U, "TPDO%u maps %u bits", k + 1U, bits);
        FZ_CHECK(p->trans_type <= 240U || p->trans_type >= 254U, "trans type %u",
                 (unsigned)p->trans_type);
    }
}

static void check_frames(const imuq_canopen_device_t *d, const imuq_can_frame_t *f, size_t n,
                         size_t cap)
{
    FZ_CHECK(n <= cap, "count %zu > capacity %zu", n, cap);
    for (size_t i = 0U; i < n; i++) {
        FZ_CHECK(f[i].len <= 8U && !f[i].fd && !f[i].extended && f[i].id <= 0x7FFU, "frame shape");
        for (unsigned k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
            const imuq_canopen_tpdo_config_t *p = &d->tpdo[k];
            if ((p->cob_id & 0x80000000U) == 0U && f[i].id == (p->cob_id & 0x7FFU) &&
                f[i].id != IMUQ_CANOPEN_COB_SDO_TX + d->cfg.node_id &&
                f[i].id != IMUQ_CANOPEN_COB_HEARTBEAT + d->cfg.node_id) {
                unsigned bits = 0U;
                for (unsigned m = 0U; m < p->map_count; m++) {
                    bits += p->map[m] & 0xFFU;
                }
                FZ_CHECK(f[i].len * 8U == bits, "TPDO%u len %u for %u bits", k + 1U,
                         (unsigned)f[i].len, bits);
            }
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_cursor_t in = fz_init(data, size);
    imuq_canopen_device_t d;
    imuq_canopen_config_t cfg = imuq_canopen_default_config;
    cfg.node_id = (uint8_t)(1U + fz_u8(&in) % 127U);
    FZ_CHECK(imuq_canopen_init(&d, &cfg) == IMUQ_OK, "init");
    uint64_t now = 0U;
    imuq_can_frame_t out[8];
    size_t n = 0U;
    while (fz_more(&in)) {
        imuq_can_frame_t f;
        memset(&f, 0, sizeof f);
        const uint8_t op = fz_u8(&in) % 5U;
        const size_t cap = 1U + fz_u8(&in) % 8U;
        imuq_status_t s;
        if (op == 4U) {
            imuq_canopen_values_t v;
            for (int i = 0; i < 4; i++) {
                v.quat[i] = fz_i16(&in);
            }
            for (int i = 0; i < 3; i++) {
                v.gyr[i] = fz_i16(&in);
                v.acc[i] = fz_i16(&in);
                v.euler[i] = fz_i16(&in);
            }
            v.flags = fz_u16(&in);
            v.rejected = fz_u16(&in);
            v.errors = fz_u16(&in);
            now += (uint64_t)fz_u16(&in) * 50U;
            s = imuq_canopen_step(&d, now, &v, out, cap, &n);
            FZ_CHECK(s == IMUQ_OK || (s == IMUQ_ERR_LENGTH && cap < 6U && n == 0U), "step %d", (int)s);
            check_frames(&d, out, n, cap);
            check_dictionary(&d);
            continue;
        }
        if (op == 0U) { /* SDO */
            const uint8_t sel = fz_u8(&in);
            const uint16_t index = (sel < 240U) ? indices[sel % (sizeof indices / sizeof indices[0])]
                                                : fz_u16(&in);
            f.id = IMUQ_CANOPEN_COB_SDO_RX + d.cfg.node_id;
            f.len = ((fz_u8(&in) & 7U) == 0U) ? (uint8_t)(fz_u8(&in) % 9U) : 8U;
            f.data[0] = fz_u8(&in);
            f.data[1] = (uint8_t)index;
            f.data[2] = (uint8_t)(index >> 8);
            f.data[3] = (uint8_t)(fz_u8(&in) % 12U);
            for (int i = 4; i < 8; i++) {
                f.data[i] = fz_u8(&in);
            }
        } else if (op == 1U) { /* NMT */
            f.id = IMUQ_CANOPEN_COB_NMT;
            f.len = ((fz_u8(&in) & 7U) == 0U) ? (uint8_t)(fz_u8(&in) % 9U) : 2U;
            f.data[0] = fz_u8(&in);
            f.data[1] = ((fz_u8(&in) & 1U) != 0U) ? d.cfg.node_id : fz_u8(&in);
        } else if (op == 2U) { /* SYNC */
            f.id = IMUQ_CANOPEN_COB_SYNC;
            f.len = (uint8_t)(fz_u8(&in) % 3U);
        } else { /* raw */
            f.id = fz_u16(&in) & 0x7FFU;
            const uint8_t fl = fz_u8(&in);
            f.extended = (fl & 1U) != 0U;
            f.fd = (fl & 2U) != 0U;
            f.len = (uint8_t)(fl >> 4);
            for (int i = 0; i < 8; i++) {
                f.data[i] = fz_u8(&in);
            }
        }
        const uint32_t requests = d.sdo_requests;
        s = imuq_canopen_handle_frame(&d, &f, now, out, cap, &n);
        FZ_CHECK(s == IMUQ_OK || s == IMUQ_ERR_LENGTH || s == IMUQ_ERR_RANGE, "handle %d", (int)s);
        FZ_CHECK(s == IMUQ_OK || n == 0U, "error with frames");
        check_frames(&d, out, n, cap);
        if (s == IMUQ_OK && f.id == IMUQ_CANOPEN_COB_SDO_RX + d.cfg.node_id &&
            d.sdo_requests != requests && f.data[0] != 0x80U) {
            FZ_CHECK(n == 1U, "SDO request without one answer (%zu)", n);
            check_answer(&d, &f, &out[0]);
        }
        check_dictionary(&d);
    }
    return 0;
}
