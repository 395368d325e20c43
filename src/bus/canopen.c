/* CANopen (CiA 301) device: NMT, heartbeat, expedited SDO server, TPDOs (see
 * include/imuq/canopen.h). Integer-only; every byte is packed with shifts, little-endian. */
#include "imuq/canopen.h"

#include "imuq/config.h"

#define PRODUCT_IMUQ 0x494D5551U /* "IMUQ" */
#define US_PER_MS 1000U
#define US_PER_100US 100U
#define TT_SYNC_MAX 240U
#define TT_EVENT_MFR 254U
#define TT_EVENT_PROFILE 255U
#define COB_MASK 0x7FFU
#define PDO_MAX_BITS 64U

/* SDO command bytes. */
#define SDO_CCS_MASK 0xE0U
#define SDO_CCS_DOWNLOAD 0x20U    /* initiate download (client writes) */
#define SDO_CCS_UPLOAD 0x40U      /* initiate upload (client reads) */
#define SDO_CS_ABORT 0x80U
#define SDO_E 0x02U
#define SDO_S 0x01U
#define SDO_SCS_UPLOAD 0x40U
#define SDO_SCS_DOWNLOAD 0x60U

/* Access. */
#define ACC_RO 0U
#define ACC_RW 1U

#define MAP(index, sub, bits) (((uint32_t)(index) << 16) | ((uint32_t)(sub) << 8) | (uint32_t)(bits))

const imuq_canopen_config_t imuq_canopen_default_config = {
    10U,
    1000U,
    0U,
    0U,
    PRODUCT_IMUQ,
    (uint32_t)((IMUQ_VERSION_MAJOR * 65536) + IMUQ_VERSION_MINOR), /* major << 16 | minor */
    0U,
    true,
    {{0U, TT_EVENT_PROFILE, 0U, 10U, 4U,
      {MAP(IMUQ_CANOPEN_OBJ_QUAT, 1, 16), MAP(IMUQ_CANOPEN_OBJ_QUAT, 2, 16),
       MAP(IMUQ_CANOPEN_OBJ_QUAT, 3, 16), MAP(IMUQ_CANOPEN_OBJ_QUAT, 4, 16), 0U, 0U, 0U, 0U}},
     {0U, TT_EVENT_PROFILE, 0U, 20U, 3U,
      {MAP(IMUQ_CANOPEN_OBJ_GYRO, 1, 16), MAP(IMUQ_CANOPEN_OBJ_GYRO, 2, 16),
       MAP(IMUQ_CANOPEN_OBJ_GYRO, 3, 16), 0U, 0U, 0U, 0U, 0U}},
     {0U, TT_EVENT_PROFILE, 0U, 20U, 3U,
      {MAP(IMUQ_CANOPEN_OBJ_ACCEL, 1, 16), MAP(IMUQ_CANOPEN_OBJ_ACCEL, 2, 16),
       MAP(IMUQ_CANOPEN_OBJ_ACCEL, 3, 16), 0U, 0U, 0U, 0U, 0U}},
     {0U, TT_EVENT_PROFILE, 0U, 100U, 4U,
      {MAP(IMUQ_CANOPEN_OBJ_EULER, 1, 16), MAP(IMUQ_CANOPEN_OBJ_EULER, 2, 16),
       MAP(IMUQ_CANOPEN_OBJ_EULER, 3, 16), MAP(IMUQ_CANOPEN_OBJ_STATUS, 1, 16), 0U, 0U, 0U,
       0U}}}};

/* ---- object dictionary --------------------------------------------------------------------- */

/* Storage-free description of one entry. */
typedef struct od_entry {
    uint8_t size;  /* bytes */
    uint8_t access;
    bool mappable;
} od_entry_t;

static uint32_t u16_of(int16_t v)
{
    return (uint32_t)(uint16_t)v;
}

/* The process-data objects 0x2001..0x2005. */
static uint32_t od_process(const imuq_canopen_device_t *dev, uint16_t index, uint8_t sub,
                           od_entry_t *e, uint32_t *value)
{
    const imuq_canopen_values_t *v = &dev->values;
    uint8_t n;
    switch (index) {
    case IMUQ_CANOPEN_OBJ_QUAT: n = 4U; break;
    case IMUQ_CANOPEN_OBJ_GYRO:
    case IMUQ_CANOPEN_OBJ_ACCEL:
    case IMUQ_CANOPEN_OBJ_EULER:
    case IMUQ_CANOPEN_OBJ_STATUS: n = 3U; break;
    default: return IMUQ_CANOPEN_ABORT_NO_OBJECT;
    }
    e->access = ACC_RO;
    if (sub == 0U) {
        e->size = 1U;
        e->mappable = false;
        *value = n;
        return 0U;
    }
    if (sub > n) {
        return IMUQ_CANOPEN_ABORT_NO_SUBINDEX;
    }
    e->size = 2U;
    e->mappable = true;
    const uint8_t i = (uint8_t)(sub - 1U);
    switch (index) {
    case IMUQ_CANOPEN_OBJ_QUAT: *value = u16_of(v->quat[i]); break;
    case IMUQ_CANOPEN_OBJ_GYRO: *value = u16_of(v->gyr[i]); break;
    case IMUQ_CANOPEN_OBJ_ACCEL: *value = u16_of(v->acc[i]); break;
    case IMUQ_CANOPEN_OBJ_EULER: *value = u16_of(v->euler[i]); break;
    default:
        *value = (i == 0U) ? v->flags : ((i == 1U) ? v->rejected : v->errors);
        break;
    }
    return 0U;
}

/* The TPDO communication (0x1800 + k) and mapping (0x1A00 + k) parameters. */
static uint32_t od_pdo(const imuq_canopen_device_t *dev, bool comm, uint32_t k, uint8_t sub,
                       od_entry_t *e, uint32_t *value)
{
    if (k >= IMUQ_CANOPEN_TPDO_COUNT) {
        return IMUQ_CANOPEN_ABORT_NO_OBJECT;
    }
    if (comm) {
        const imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
        e->access = (uint8_t)((sub == 0U) ? ACC_RO : ACC_RW);
        switch (sub) {
        case 0U: e->size = 1U; *value = 5U; break;
        case 1U: e->size = 4U; *value = p->cob_id; break;
        case 2U: e->size = 1U; *value = p->trans_type; break;
        case 3U: e->size = 2U; *value = p->inhibit_100us; break;
        case 5U: e->size = 2U; *value = p->event_ms; break;
        default: return IMUQ_CANOPEN_ABORT_NO_SUBINDEX;
        }
        return 0U;
    }
    const imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
    if (sub > IMUQ_CANOPEN_MAX_MAP) {
        return IMUQ_CANOPEN_ABORT_NO_SUBINDEX;
    }
    e->access = ACC_RW;
    e->size = (sub == 0U) ? 1U : 4U;
    *value = (sub == 0U) ? p->map_count : p->map[sub - 1U];
    return 0U;
}

/* Looks up index:sub; 0 with *e and *value, or the abort code. */
static uint32_t od_lookup(const imuq_canopen_device_t *dev, uint16_t index, uint8_t sub,
                          od_entry_t *e, uint32_t *value)
{
    e->mappable = false;
    e->access = ACC_RO;
    if ((index == 0x1000U) || (index == 0x1001U) || (index == 0x1005U) || (index == 0x1017U)) {
        if (sub != 0U) {
            return IMUQ_CANOPEN_ABORT_NO_SUBINDEX;
        }
        switch (index) {
        case 0x1000U: e->size = 4U; *value = dev->cfg.device_type; break;
        case 0x1001U: e->size = 1U; *value = (dev->values.errors != 0U) ? 1U : 0U; break;
        case 0x1005U: e->size = 4U; *value = IMUQ_CANOPEN_COB_SYNC; break;
        default:
            e->size = 2U;
            e->access = ACC_RW;
            *value = dev->heartbeat_ms;
            break;
        }
        return 0U;
    }
    if (index == 0x1018U) {
        const uint32_t id[5] = {4U, dev->cfg.vendor_id, dev->cfg.product_code, dev->cfg.revision,
                                dev->cfg.serial};
        if (sub > 4U) {
            return IMUQ_CANOPEN_ABORT_NO_SUBINDEX;
        }
        e->size = (sub == 0U) ? 1U : 4U;
        *value = id[sub];
        return 0U;
    }
    if ((index & 0xFF00U) == 0x1800U) {
        return od_pdo(dev, true, (uint32_t)index - 0x1800U, sub, e, value);
    }
    if ((index & 0xFF00U) == 0x1A00U) {
        return od_pdo(dev, false, (uint32_t)index - 0x1A00U, sub, e, value);
    }
    return od_process(dev, index, sub, e, value);
}

uint32_t imuq_canopen_od_read(const imuq_canopen_device_t *dev, uint16_t index, uint8_t sub,
                              uint32_t *value, uint8_t *size_bytes)
{
    od_entry_t e;
    uint32_t v = 0U;
    if ((dev == NULL) || (value == NULL) || (size_bytes == NULL)) {
        return IMUQ_CANOPEN_ABORT_NO_OBJECT;
    }
    const uint32_t code = od_lookup(dev, index, sub, &e, &v);
    if (code == 0U) {
        *value = v;
        *size_bytes = e.size;
    }
    return code;
}

/* A mapping entry: the object must exist, be mappable and have exactly that bit length. */
static uint32_t check_map_entry(const imuq_canopen_device_t *dev, uint32_t m)
{
    od_entry_t e;
    uint32_t v = 0U;
    const uint16_t index = (uint16_t)(m >> 16);
    const uint8_t sub = (uint8_t)((m >> 8) & 0xFFU);
    const uint32_t bits = m & 0xFFU;
    const uint32_t code = od_lookup(dev, index, sub, &e, &v);
    if (code != 0U) {
        return code;
    }
    if (!e.mappable) {
        return IMUQ_CANOPEN_ABORT_NOT_MAPPABLE;
    }
    if (bits != ((uint32_t)e.size * 8U)) {
        return IMUQ_CANOPEN_ABORT_VALUE;
    }
    return 0U;
}

static uint32_t map_bits(const imuq_canopen_tpdo_config_t *p, uint8_t count)
{
    uint32_t bits = 0U;
    for (uint8_t i = 0U; i < count; i++) {
        bits += p->map[i] & 0xFFU;
    }
    return bits;
}

static bool trans_type_ok(uint32_t t)
{
    return (t <= TT_SYNC_MAX) || (t == TT_EVENT_MFR) || (t == TT_EVENT_PROFILE);
}

/* The default COB-ID of TPDO k for the device's node. */
static uint32_t default_cob(const imuq_canopen_device_t *dev, uint32_t k)
{
    return (IMUQ_CANOPEN_COB_TPDO1 + (0x100U * k) + dev->cfg.node_id);
}

/* TPDO k communication parameter sub = value (checked access and size). */
static uint32_t write_comm(imuq_canopen_device_t *dev, uint32_t k, uint8_t sub, uint32_t value)
{
    imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
    const bool valid = (p->cob_id & IMUQ_CANOPEN_PDO_NOT_VALID) == 0U;
    switch (sub) {
    case 1U:
        if (((value & IMUQ_CANOPEN_PDO_EXTENDED) != 0U) || ((value & COB_MASK) == 0U)) {
            return IMUQ_CANOPEN_ABORT_VALUE;
        }
        if (valid && ((value & IMUQ_CANOPEN_PDO_NOT_VALID) == 0U) &&
            ((value & COB_MASK) != (p->cob_id & COB_MASK))) {
            return IMUQ_CANOPEN_ABORT_VALUE; /* change the ID of a valid PDO: invalidate first */
        }
        p->cob_id = value & (IMUQ_CANOPEN_PDO_NOT_VALID | IMUQ_CANOPEN_PDO_NO_RTR | COB_MASK);
        dev->sent_once[k] = false;
        return 0U;
    case 2U:
        if (!trans_type_ok(value)) {
            return IMUQ_CANOPEN_ABORT_VALUE;
        }
        p->trans_type = (uint8_t)value;
        dev->sync_count[k] = 0U;
        return 0U;
    case 3U:
        if (valid) {
            return IMUQ_CANOPEN_ABORT_UNSUPPORTED; /* CiA 301: only while not valid */
        }
        p->inhibit_100us = (uint16_t)value;
        return 0U;
    default: /* 5: event timer */
        p->event_ms = (uint16_t)value;
        dev->sent_once[k] = false;
        return 0U;
    }
}

/* TPDO k mapping sub = value: only while the PDO is not valid, entries only while the
 * count is 0 (the CiA 301 procedure). */
static uint32_t write_map(imuq_canopen_device_t *dev, uint32_t k, uint8_t sub, uint32_t value)
{
    imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
    uint32_t code;
    if ((p->cob_id & IMUQ_CANOPEN_PDO_NOT_VALID) == 0U) {
        return IMUQ_CANOPEN_ABORT_UNSUPPORTED;
    }
    if (sub == 0U) {
        if (value > IMUQ_CANOPEN_MAX_MAP) {
            return IMUQ_CANOPEN_ABORT_VALUE_HIGH;
        }
        for (uint8_t i = 0U; i < (uint8_t)value; i++) {
            code = check_map_entry(dev, p->map[i]);
            if (code != 0U) {
                return code;
            }
        }
        if (map_bits(p, (uint8_t)value) > PDO_MAX_BITS) {
            return IMUQ_CANOPEN_ABORT_PDO_LENGTH;
        }
        p->map_count = (uint8_t)value;
        return 0U;
    }
    if (p->map_count != 0U) {
        return IMUQ_CANOPEN_ABORT_UNSUPPORTED;
    }
    if (value != 0U) {
        code = check_map_entry(dev, value);
        if (code != 0U) {
            return code;
        }
    }
    p->map[sub - 1U] = value;
    return 0U;
}

/* Writes index:sub = value (size bytes given by the client, 0: not indicated). */
static uint32_t od_write(imuq_canopen_device_t *dev, uint16_t index, uint8_t sub,
                         uint32_t value, uint8_t size)
{
    od_entry_t e;
    uint32_t old = 0U;
    const uint32_t code = od_lookup(dev, index, sub, &e, &old);
    if (code != 0U) {
        return code;
    }
    if (e.access != ACC_RW) {
        return IMUQ_CANOPEN_ABORT_READ_ONLY;
    }
    if (size != 0U) {
        if (size > e.size) {
            return IMUQ_CANOPEN_ABORT_LENGTH_HIGH;
        }
        if (size < e.size) {
            return IMUQ_CANOPEN_ABORT_LENGTH_LOW;
        }
    }
    if (e.size < 4U) {
        value &= ((uint32_t)1U << (8U * e.size)) - 1U;
    }
    if (index == 0x1017U) {
        dev->heartbeat_ms = (uint16_t)value;
        dev->next_heartbeat_us = 0U; /* restart the period from the next step */
        dev->started = false;
        return 0U;
    }
    /* od_lookup accepted it, so index is 0x1800 + k or 0x1A00 + k with k < 4 */
    const uint32_t k = ((uint32_t)index & 0xFFU) % IMUQ_CANOPEN_TPDO_COUNT;
    if ((index & 0xFF00U) == 0x1800U) {
        return write_comm(dev, k, sub, value);
    }
    return write_map(dev, k, sub, value);
}

/* ---- frames -------------------------------------------------------------------------------- */

static void frame_clear(imuq_can_frame_t *f, uint32_t id, uint8_t len)
{
    for (unsigned i = 0U; i < IMUQ_CAN_MAX_DLEN; i++) {
        f->data[i] = 0U;
    }
    f->id = id;
    f->extended = false;
    f->fd = false;
    f->len = len;
}

static void put_le(uint8_t *d, uint32_t v, uint8_t n)
{
    for (uint8_t i = 0U; i < n; i++) {
        d[i] = (uint8_t)((v >> (8U * i)) & 0xFFU);
    }
}

static uint32_t get_le(const uint8_t *d, uint8_t n)
{
    uint32_t v = 0U;
    for (uint8_t i = 0U; i < n; i++) {
        v |= (uint32_t)d[i] << (8U * i);
    }
    return v;
}

static bool tpdo_valid(const imuq_canopen_tpdo_config_t *p)
{
    return ((p->cob_id & IMUQ_CANOPEN_PDO_NOT_VALID) == 0U) && (p->map_count > 0U);
}

/* TPDO k from the current values. */
static void build_tpdo(imuq_canopen_device_t *dev, uint32_t k, imuq_can_frame_t *f, uint64_t now_us)
{
    const imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
    uint8_t pos = 0U;
    frame_clear(f, p->cob_id & COB_MASK, 0U);
    for (uint8_t i = 0U; i < p->map_count; i++) {
        od_entry_t e;
        uint32_t v = 0U;
        if (od_lookup(dev, (uint16_t)(p->map[i] >> 16), (uint8_t)((p->map[i] >> 8) & 0xFFU), &e,
                      &v) == 0U) {
            put_le(&f->data[pos], v, e.size);
            pos = (uint8_t)(pos + e.size);
        }
    }
    f->len = pos;
    dev->last_tx_us[k] = now_us;
    dev->sent_once[k] = true;
    dev->tpdos_sent++;
}

static void comm_reset(imuq_canopen_device_t *dev)
{
    dev->heartbeat_ms = dev->cfg.heartbeat_ms;
    for (uint32_t k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
        dev->tpdo[k] = dev->cfg.tpdo[k];
        if (dev->cfg.cob_ids_follow_node && ((dev->tpdo[k].cob_id & COB_MASK) == 0U)) {
            dev->tpdo[k].cob_id |= default_cob(dev, k);
        }
        dev->sent_once[k] = false;
        dev->sync_count[k] = 0U;
        dev->next_event_us[k] = 0U;
        dev->last_tx_us[k] = 0U;
    }
    dev->state = IMUQ_CANOPEN_STATE_INITIALISING;
    dev->boot_pending = true;
    dev->started = false;
}

imuq_status_t imuq_canopen_init(imuq_canopen_device_t *dev, const imuq_canopen_config_t *cfg)
{
    if ((dev == NULL) || (cfg == NULL)) {
        return IMUQ_ERR_NULL;
    }
    dev->ready = 0U;
    if ((cfg->node_id == 0U) || (cfg->node_id > IMUQ_CANOPEN_MAX_NODE_ID)) {
        return IMUQ_ERR_CONFIG;
    }
    dev->cfg = *cfg;
    const imuq_canopen_values_t zero = {{16384, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0U, 0U, 0U};
    dev->values = zero;
    comm_reset(dev);
    /* Validate each TPDO as the SDO server would (mapping entries, length, type). */
    for (uint32_t k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
        const imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
        if (!trans_type_ok(p->trans_type) || (p->map_count > IMUQ_CANOPEN_MAX_MAP) ||
            ((p->cob_id & IMUQ_CANOPEN_PDO_EXTENDED) != 0U) || ((p->cob_id & COB_MASK) == 0U) ||
            (map_bits(p, p->map_count) > PDO_MAX_BITS)) {
            return IMUQ_ERR_CONFIG;
        }
        for (uint8_t i = 0U; i < p->map_count; i++) {
            if (check_map_entry(dev, p->map[i]) != 0U) {
                return IMUQ_ERR_CONFIG;
            }
        }
    }
    dev->last_abort = 0U;
    dev->sdo_requests = 0U;
    dev->sdo_aborts = 0U;
    dev->tpdos_sent = 0U;
    dev->ready = 1U;
    return IMUQ_OK;
}

#define STEP_MIN_CAPACITY 6U   /* boot-up + heartbeat + 4 TPDOs */
#define HANDLE_MIN_CAPACITY 4U /* 4 synchronous TPDOs, or 1 boot-up, or 1 SDO answer */

/* true when event-driven TPDO k is due at now_us (and its next time is scheduled). */
static bool event_due(imuq_canopen_device_t *dev, uint32_t k, uint64_t now_us)
{
    const imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
    if (!tpdo_valid(p) || (p->trans_type < TT_EVENT_MFR)) {
        return false;
    }
    const uint64_t inhibit_us = (uint64_t)p->inhibit_100us * US_PER_100US;
    if (dev->sent_once[k] && ((now_us - dev->last_tx_us[k]) < inhibit_us)) {
        return false;
    }
    if (p->event_ms == 0U) {
        return true;
    }
    if (dev->sent_once[k] && (now_us < dev->next_event_us[k])) {
        return false;
    }
    const uint64_t period = (uint64_t)p->event_ms * US_PER_MS;
    if (dev->sent_once[k] && ((dev->next_event_us[k] + period) > now_us)) {
        dev->next_event_us[k] += period; /* keep the grid */
    } else {
        dev->next_event_us[k] = now_us + period; /* first, or late: restart */
    }
    return true;
}

/* The heartbeat when due. */
static bool heartbeat_due(imuq_canopen_device_t *dev, uint64_t now_us)
{
    const uint64_t period = (uint64_t)dev->heartbeat_ms * US_PER_MS;
    if (!dev->started) {
        dev->started = true;
        dev->next_heartbeat_us = now_us + period;
        return false;
    }
    if ((dev->heartbeat_ms == 0U) || (now_us < dev->next_heartbeat_us)) {
        return false;
    }
    dev->next_heartbeat_us += period;
    if (dev->next_heartbeat_us <= now_us) {
        dev->next_heartbeat_us = now_us + period;
    }
    return true;
}

static void boot_up(imuq_canopen_device_t *dev, imuq_can_frame_t *f)
{
    frame_clear(f, IMUQ_CANOPEN_COB_HEARTBEAT + dev->cfg.node_id, 1U);
    f->data[0] = 0x00U;
    dev->boot_pending = false;
    dev->state = IMUQ_CANOPEN_STATE_PRE_OPERATIONAL;
}

imuq_status_t imuq_canopen_step(imuq_canopen_device_t *dev, uint64_t now_us,
                                const imuq_canopen_values_t *values, imuq_can_frame_t *frames,
                                size_t capacity, size_t *count)
{
    if ((dev == NULL) || (values == NULL) || (frames == NULL) || (count == NULL)) {
        if (count != NULL) {
            *count = 0U;
        }
        return IMUQ_ERR_NULL;
    }
    *count = 0U;
    if (dev->ready != 1U) {
        return IMUQ_ERR_NOT_INIT;
    }
    if (capacity < STEP_MIN_CAPACITY) {
        return IMUQ_ERR_LENGTH;
    }
    dev->values = *values;
    size_t n = 0U;
    if (dev->boot_pending) {
        boot_up(dev, &frames[n]);
        n++;
    }
    if (heartbeat_due(dev, now_us)) {
        frame_clear(&frames[n], IMUQ_CANOPEN_COB_HEARTBEAT + dev->cfg.node_id, 1U);
        frames[n].data[0] = (uint8_t)dev->state;
        n++;
    }
    if (dev->state == IMUQ_CANOPEN_STATE_OPERATIONAL) {
        for (uint32_t k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
            if (event_due(dev, k, now_us)) {
                build_tpdo(dev, k, &frames[n], now_us);
                n++;
            }
        }
    }
    *count = n;
    return IMUQ_OK;
}

/* An SDO answer (4 data bytes) or abort. */
static void sdo_frame(imuq_canopen_device_t *dev, imuq_can_frame_t *f, uint8_t cmd,
                      uint16_t index, uint8_t sub, uint32_t data)
{
    frame_clear(f, IMUQ_CANOPEN_COB_SDO_TX + dev->cfg.node_id, 8U);
    f->data[0] = cmd;
    f->data[1] = (uint8_t)(index & 0xFFU);
    f->data[2] = (uint8_t)(index >> 8);
    f->data[3] = sub;
    put_le(&f->data[4], data, 4U);
}

static void sdo_abort(imuq_canopen_device_t *dev, imuq_can_frame_t *f, uint16_t index,
                      uint8_t sub, uint32_t code)
{
    sdo_frame(dev, f, SDO_CS_ABORT, index, sub, code);
    dev->last_abort = code;
    dev->sdo_aborts++;
}

/* Answers one request into *f; false when there is nothing to answer (a client abort). */
static bool sdo_server(imuq_canopen_device_t *dev, const imuq_can_frame_t *rq, imuq_can_frame_t *f)
{
    const uint8_t cmd = rq->data[0];
    const uint16_t index = (uint16_t)get_le(&rq->data[1], 2U);
    const uint8_t sub = rq->data[3];
    dev->sdo_requests++;
    if (cmd == SDO_CS_ABORT) {
        return false; /* the client aborts: no transfer is open (expedited only), nothing to answer */
    }
    if ((cmd & SDO_CCS_MASK) == SDO_CCS_UPLOAD) {
        if ((cmd & 0x1FU) != 0U) {
            sdo_abort(dev, f, index, sub, IMUQ_CANOPEN_ABORT_COMMAND);
            return true;
        }
        od_entry_t e;
        uint32_t v = 0U;
        const uint32_t code = od_lookup(dev, index, sub, &e, &v);
        if (code != 0U) {
            sdo_abort(dev, f, index, sub, code);
            return true;
        }
        const uint8_t c = (uint8_t)(SDO_SCS_UPLOAD | ((4U - (uint32_t)e.size) << 2) | SDO_E | SDO_S);
        sdo_frame(dev, f, c, index, sub, v);
        return true;
    }
    if ((cmd & SDO_CCS_MASK) == SDO_CCS_DOWNLOAD) {
        if (((cmd & SDO_E) == 0U) || ((cmd & 0x10U) != 0U)) {
            sdo_abort(dev, f, index, sub, IMUQ_CANOPEN_ABORT_COMMAND); /* segmented */
            return true;
        }
        const uint8_t size = ((cmd & SDO_S) != 0U) ? (uint8_t)(4U - ((cmd >> 2) & 3U)) : 0U;
        const uint32_t v = get_le(&rq->data[4], (size != 0U) ? size : 4U);
        const uint32_t code = od_write(dev, index, sub, v, size);
        if (code != 0U) {
            sdo_abort(dev, f, index, sub, code);
            return true;
        }
        sdo_frame(dev, f, SDO_SCS_DOWNLOAD, index, sub, 0U);
        return true;
    }
    sdo_abort(dev, f, index, sub, IMUQ_CANOPEN_ABORT_COMMAND);
    return true;
}

static imuq_status_t handle_nmt(imuq_canopen_device_t *dev, const imuq_can_frame_t *f,
                                imuq_can_frame_t *frames, size_t *count)
{
    if (f->len != 2U) {
        return IMUQ_ERR_LENGTH;
    }
    if ((f->data[1] != 0U) && (f->data[1] != dev->cfg.node_id)) {
        return IMUQ_OK;
    }
    switch (f->data[0]) {
    case IMUQ_CANOPEN_NMT_START: dev->state = IMUQ_CANOPEN_STATE_OPERATIONAL; break;
    case IMUQ_CANOPEN_NMT_STOP: dev->state = IMUQ_CANOPEN_STATE_STOPPED; break;
    case IMUQ_CANOPEN_NMT_PRE_OPERATIONAL: dev->state = IMUQ_CANOPEN_STATE_PRE_OPERATIONAL; break;
    case IMUQ_CANOPEN_NMT_RESET_NODE:
    case IMUQ_CANOPEN_NMT_RESET_COMM:
        comm_reset(dev);
        boot_up(dev, &frames[0]);
        *count = 1U;
        break;
    default: return IMUQ_ERR_RANGE;
    }
    if (dev->state == IMUQ_CANOPEN_STATE_OPERATIONAL) {
        for (uint32_t k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
            dev->sent_once[k] = false; /* event timers start now */
        }
    }
    return IMUQ_OK;
}

static imuq_status_t handle_sync(imuq_canopen_device_t *dev, const imuq_can_frame_t *f,
                                 uint64_t now_us, imuq_can_frame_t *frames, size_t *count)
{
    size_t n = 0U;
    if (f->len > 1U) {
        return IMUQ_ERR_LENGTH;
    }
    if (dev->state != IMUQ_CANOPEN_STATE_OPERATIONAL) {
        return IMUQ_OK;
    }
    for (uint32_t k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; k++) {
        const imuq_canopen_tpdo_config_t *p = &dev->tpdo[k];
        if (!tpdo_valid(p) || (p->trans_type > TT_SYNC_MAX)) {
            continue;
        }
        dev->sync_count[k]++;
        const uint8_t every = (p->trans_type == 0U) ? 1U : p->trans_type;
        if (dev->sync_count[k] >= every) {
            dev->sync_count[k] = 0U;
            build_tpdo(dev, k, &frames[n], now_us);
            n++;
        }
    }
    *count = n;
    return IMUQ_OK;
}

imuq_status_t imuq_canopen_handle_frame(imuq_canopen_device_t *dev, const imuq_can_frame_t *f,
                                        uint64_t now_us, imuq_can_frame_t *frames,
                                        size_t capacity, size_t *count)
{
    if ((dev == NULL) || (f == NULL) || (frames == NULL) || (count == NULL)) {
        if (count != NULL) {
            *count = 0U;
        }
        return IMUQ_ERR_NULL;
    }
    *count = 0U;
    if (dev->ready != 1U) {
        return IMUQ_ERR_NOT_INIT;
    }
    const uint32_t sdo_rx = IMUQ_CANOPEN_COB_SDO_RX + dev->cfg.node_id;
    const bool ours = (f->id == IMUQ_CANOPEN_COB_NMT) || (f->id == IMUQ_CANOPEN_COB_SYNC) ||
                      (f->id == sdo_rx);
    if (!ours) {
        return IMUQ_OK;
    }
    if (f->extended || f->fd || (capacity < HANDLE_MIN_CAPACITY)) {
        return IMUQ_ERR_LENGTH;
    }
    if (f->id == IMUQ_CANOPEN_COB_NMT) {
        return handle_nmt(dev, f, frames, count);
    }
    if (dev->state == IMUQ_CANOPEN_STATE_STOPPED) {
        return IMUQ_OK; /* stopped: only NMT */
    }
    if (f->id == IMUQ_CANOPEN_COB_SYNC) {
        return handle_sync(dev, f, now_us, frames, count);
    }
    if (f->len != 8U) {
        return IMUQ_ERR_LENGTH;
    }
    *count = sdo_server(dev, f, &frames[0]) ? 1U : 0U;
    return IMUQ_OK;
}
