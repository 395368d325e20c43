/* host_sim: imuq-canrx --protocol (see proto_rx.h). */
#include "sim/proto_rx.h"

#include <string.h>

enum { DC_SOLUTION = 0, DC_RAW_IMU = 1, DC_MAG2 = 2, DC_NODE_STATUS = 3, DC_NODE_INFO = 4 };

int imuq_proto_rx_init(imuq_proto_rx_t *p, imuq_sim_protocol_t protocol)
{
    size_t k;
    memset(p, 0, sizeof *p);
    p->protocol = protocol;
    if (protocol == IMUQ_SIM_PROTO_CANOPEN) {
        return 0;
    }
    if (protocol != IMUQ_SIM_PROTO_DRONECAN) {
        return -1;
    }
    const imuq_dronecan_rx_type_t types[] = {
        {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_SOLUTION_ID, IMUQ_DRONECAN_SOLUTION_SIGNATURE},
        {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_RAW_IMU_ID, IMUQ_DRONECAN_RAW_IMU_SIGNATURE},
        {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_MAG2_ID, IMUQ_DRONECAN_MAG2_SIGNATURE},
        {IMUQ_DRONECAN_KIND_MESSAGE, IMUQ_DRONECAN_NODE_STATUS_ID,
         IMUQ_DRONECAN_NODE_STATUS_SIGNATURE},
        {IMUQ_DRONECAN_KIND_RESPONSE, IMUQ_DRONECAN_GET_NODE_INFO_ID,
         IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE},
        {IMUQ_DRONECAN_KIND_REQUEST, IMUQ_DRONECAN_GET_NODE_INFO_ID,
         IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE}};
    memcpy(p->types, types, sizeof types);
    for (k = 0U; k < IMUQ_PROTO_RX_SLOTS; ++k) {
        p->slots[k].buf = p->bufs[k];
        p->slots[k].capacity = sizeof p->bufs[k];
    }
    const imuq_dronecan_rx_config_t c = {p->types, 6U, 0U, p->slots, IMUQ_PROTO_RX_SLOTS};
    return (imuq_dronecan_rx_init(&p->dc, &c) == IMUQ_OK) ? 0 : -1;
}

static void print_f16s(FILE *out, const char *name, const uint16_t *h, size_t n)
{
    size_t k;
    (void)fprintf(out, " %s=", name);
    for (k = 0U; k < n; ++k) {
        (void)fprintf(out, "%s%.9g", k > 0U ? "," : "", (double)imuq_dronecan_f16_to_f32(h[k]));
    }
}

static float f32_of(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static imuq_status_t dc_solution(imuq_proto_rx_t *p, const imuq_dronecan_rx_transfer_t *tr,
                                 const char *head, bool values, FILE *out)
{
    imuq_dronecan_solution_t m;
    const imuq_status_t st = imuq_dronecan_solution_decode(tr->payload, tr->len, &m);
    if (st == IMUQ_OK) {
        ++p->transfers[DC_SOLUTION];
        if (values) {
            (void)fprintf(out, "%s uavcan.equipment.ahrs.Solution usec=%llu", head,
                          (unsigned long long)m.timestamp_us);
            print_f16s(out, "orientation_xyzw", m.orientation_xyzw, 4U);
            print_f16s(out, "angular_velocity", m.angular_velocity, 3U);
            print_f16s(out, "linear_acceleration", m.linear_acceleration, 3U);
            (void)fputc('\n', out);
        }
    }
    return st;
}

static imuq_status_t dc_raw_imu(imuq_proto_rx_t *p, const imuq_dronecan_rx_transfer_t *tr,
                                const char *head, bool values, FILE *out)
{
    imuq_dronecan_raw_imu_t m;
    const imuq_status_t st = imuq_dronecan_raw_imu_decode(tr->payload, tr->len, &m);
    if (st == IMUQ_OK) {
        ++p->transfers[DC_RAW_IMU];
        if (values) {
            (void)fprintf(out, "%s uavcan.equipment.ahrs.RawIMU usec=%llu "
                          "integration_interval=%.9g", head, (unsigned long long)m.timestamp_us,
                          (double)f32_of(m.integration_interval));
            print_f16s(out, "rate_gyro_latest", m.rate_gyro_latest, 3U);
            (void)fprintf(out, " rate_gyro_integral=%.9g,%.9g,%.9g",
                          (double)f32_of(m.rate_gyro_integral[0]),
                          (double)f32_of(m.rate_gyro_integral[1]),
                          (double)f32_of(m.rate_gyro_integral[2]));
            print_f16s(out, "accelerometer_latest", m.accelerometer_latest, 3U);
            (void)fprintf(out, " accelerometer_integral=%.9g,%.9g,%.9g\n",
                          (double)f32_of(m.accelerometer_integral[0]),
                          (double)f32_of(m.accelerometer_integral[1]),
                          (double)f32_of(m.accelerometer_integral[2]));
        }
    }
    return st;
}

static imuq_status_t dc_mag2(imuq_proto_rx_t *p, const imuq_dronecan_rx_transfer_t *tr,
                             const char *head, bool values, FILE *out)
{
    imuq_dronecan_mag2_t m;
    const imuq_status_t st = imuq_dronecan_mag2_decode(tr->payload, tr->len, &m);
    if (st == IMUQ_OK) {
        ++p->transfers[DC_MAG2];
        if (values) {
            (void)fprintf(out, "%s uavcan.equipment.ahrs.MagneticFieldStrength2 sensor_id=%u",
                          head, (unsigned)m.sensor_id);
            print_f16s(out, "magnetic_field_ga", m.magnetic_field_ga, 3U);
            (void)fputc('\n', out);
        }
    }
    return st;
}

static imuq_status_t dc_status(imuq_proto_rx_t *p, const imuq_dronecan_rx_transfer_t *tr,
                               const char *head, bool values, FILE *out)
{
    imuq_dronecan_node_status_t m;
    const imuq_status_t st = imuq_dronecan_node_status_decode(tr->payload, tr->len, &m);
    if (st == IMUQ_OK) {
        ++p->transfers[DC_NODE_STATUS];
        if (values) {
            (void)fprintf(out, "%s uavcan.protocol.NodeStatus uptime_sec=%u health=%u mode=%u "
                          "sub_mode=%u vendor_specific_status_code=%u\n", head,
                          (unsigned)m.uptime_sec, (unsigned)m.health, (unsigned)m.mode,
                          (unsigned)m.sub_mode, (unsigned)m.vendor_specific_status_code);
        }
    }
    return st;
}

static imuq_status_t dc_info(imuq_proto_rx_t *p, const imuq_dronecan_rx_transfer_t *tr,
                             const char *head, bool values, FILE *out)
{
    imuq_dronecan_node_info_t m;
    const imuq_status_t st = imuq_dronecan_node_info_decode(tr->payload, tr->len, &m);
    if (st == IMUQ_OK) {
        ++p->transfers[DC_NODE_INFO];
        if (values) {
            (void)fprintf(out, "%s uavcan.protocol.GetNodeInfo.Response dst=%u name=%.*s "
                          "uptime_sec=%u sw=%u.%u\n", head, (unsigned)tr->t.dest_node_id,
                          (int)m.name_len, (const char *)m.name, (unsigned)m.status.uptime_sec,
                          (unsigned)m.sw_major, (unsigned)m.sw_minor);
        }
    }
    return st;
}

static imuq_status_t dc_print(imuq_proto_rx_t *p, const imuq_dronecan_rx_transfer_t *tr,
                              uint64_t ts_us, bool values, FILE *out)
{
    imuq_status_t st;
    const unsigned id = tr->t.data_type_id;
    const bool msg = (tr->t.kind == IMUQ_DRONECAN_KIND_MESSAGE);
    char head[96];
    (void)snprintf(head, sizeof head, "(%llu.%06llu) src=%u tid=%u",
                   (unsigned long long)(ts_us / 1000000U), (unsigned long long)(ts_us % 1000000U),
                   (unsigned)tr->t.source_node_id, (unsigned)tr->t.transfer_id);
    if (msg && id == IMUQ_DRONECAN_SOLUTION_ID) {
        st = dc_solution(p, tr, head, values, out);
    } else if (msg && id == IMUQ_DRONECAN_RAW_IMU_ID) {
        st = dc_raw_imu(p, tr, head, values, out);
    } else if (msg && id == IMUQ_DRONECAN_MAG2_ID) {
        st = dc_mag2(p, tr, head, values, out);
    } else if (msg && id == IMUQ_DRONECAN_NODE_STATUS_ID) {
        st = dc_status(p, tr, head, values, out);
    } else if (tr->t.kind == IMUQ_DRONECAN_KIND_RESPONSE) {
        st = dc_info(p, tr, head, values, out);
    } else {
        st = IMUQ_OK; /* a request: nothing to decode */
        ++p->transfers[5];
    }
    if (st != IMUQ_OK) {
        ++p->decode_errors;
    }
    return st;
}

static int16_t i16_at(const uint8_t *d, unsigned k)
{
    const size_t at = (size_t)2U * k;
    const uint16_t u = (uint16_t)(d[at] | (d[at + 1U] << 8));
    return (int16_t)(u >= 0x8000U ? (int32_t)u - 65536 : (int32_t)u);
}

/* CANopen: default TPDO mapping of docs/imuq.eds. */
static imuq_status_t co_frame(imuq_proto_rx_t *p, const imuq_can_frame_t *f, uint64_t ts_us,
                              bool values, FILE *out)
{
    static const char *const names[4] = {"TPDO1 quat", "TPDO2 gyro", "TPDO3 acc",
                                         "TPDO4 euler_flags"};
    static const uint8_t lens[4] = {8U, 6U, 6U, 8U};
    const uint32_t base = f->id & 0x780U;
    const unsigned node = (unsigned)(f->id & 0x7FU);
    unsigned k;
    if (f->extended || f->fd || node == 0U) {
        ++p->other;
        return IMUQ_ERR_UNKNOWN_ID;
    }
    if (base == IMUQ_CANOPEN_COB_HEARTBEAT) {
        if (f->len != 1U) {
            ++p->co_bad_length;
            return IMUQ_ERR_LENGTH;
        }
        ++p->co_frames[4];
        if (values) {
            (void)fprintf(out, "(%llu.%06llu) node=%u %s state=%u\n",
                          (unsigned long long)(ts_us / 1000000U),
                          (unsigned long long)(ts_us % 1000000U), node,
                          f->data[0] == 0U ? "boot-up" : "heartbeat", (unsigned)f->data[0]);
        }
        return IMUQ_OK;
    }
    if (base < IMUQ_CANOPEN_COB_TPDO1 || base > IMUQ_CANOPEN_COB_TPDO1 + 0x300U ||
        (base & 0x7FU) != 0U || ((base - IMUQ_CANOPEN_COB_TPDO1) % 0x100U) != 0U) {
        ++p->other;
        return IMUQ_ERR_UNKNOWN_ID;
    }
    k = (base - IMUQ_CANOPEN_COB_TPDO1) / 0x100U;
    if (f->len != lens[k]) {
        ++p->co_bad_length;
        return IMUQ_ERR_LENGTH;
    }
    ++p->co_frames[k];
    if (values) {
        unsigned i;
        (void)fprintf(out, "(%llu.%06llu) node=%u %s", (unsigned long long)(ts_us / 1000000U),
                      (unsigned long long)(ts_us % 1000000U), node, names[k]);
        for (i = 0U; i < (unsigned)f->len / 2U; ++i) {
            if (k == 3U && i == 3U) {
                (void)fprintf(out, " %u", (unsigned)(uint16_t)i16_at(f->data, i));
            } else {
                (void)fprintf(out, " %d", (int)i16_at(f->data, i));
            }
        }
        (void)fputc('\n', out);
    }
    return IMUQ_OK;
}

imuq_status_t imuq_proto_rx_frame(imuq_proto_rx_t *p, const imuq_can_frame_t *f, uint64_t ts_us,
                                  bool values, FILE *out)
{
    imuq_dronecan_rx_transfer_t tr;
    imuq_status_t st;
    ++p->frames;
    if (p->protocol == IMUQ_SIM_PROTO_CANOPEN) {
        return co_frame(p, f, ts_us, values, out);
    }
    st = imuq_dronecan_rx_accept(&p->dc, f, ts_us, &tr);
    if (st == IMUQ_OK) {
        return dc_print(p, &tr, ts_us, values, out);
    }
    if (st == IMUQ_ERR_UNKNOWN_ID) {
        ++p->other;
    }
    return st;
}

unsigned long long imuq_proto_rx_summary(const imuq_proto_rx_t *p, FILE *out)
{
    static const char *const names[IMUQ_SIM_PROTO_MSGS] = {
        "ahrs.Solution", "ahrs.RawIMU", "ahrs.MagFieldStrength2", "NodeStatus",
        "GetNodeInfo resp", "GetNodeInfo req"};
    const imuq_dronecan_rx_stats_t *s = &p->dc.stats;
    size_t k;
    (void)fprintf(out, "imuq-canrx summary (protocol %s)\n", imuq_sim_protocol_name(p->protocol));
    if (p->protocol == IMUQ_SIM_PROTO_CANOPEN) {
        static const char *const co[5] = {"TPDO1 quaternion", "TPDO2 rate", "TPDO3 acceleration",
                                          "TPDO4 Euler+flags", "heartbeat/boot-up"};
        (void)fprintf(out, "  frames            %llu\n", p->frames);
        for (k = 0U; k < 5U; ++k) {
            (void)fprintf(out, "    %-22s  %llu\n", co[k], p->co_frames[k]);
        }
        (void)fprintf(out, "  wrong length      %llu\n", p->co_bad_length);
        (void)fprintf(out, "  other frames      %llu\n", p->other);
        return p->co_bad_length;
    }
    (void)fprintf(out, "  frames            %llu\n", p->frames);
    (void)fprintf(out, "  transfers         %u\n", (unsigned)s->transfers);
    for (k = 0U; k < IMUQ_SIM_PROTO_MSGS; ++k) {
        if (p->transfers[k] > 0U) {
            (void)fprintf(out, "    %-22s  %llu\n", names[k], p->transfers[k]);
        }
    }
    (void)fprintf(out, "  transfer CRC errors %u\n", (unsigned)s->crc);
    (void)fprintf(out, "  sequence errors   %u (lost, repeated or out-of-order frames)\n",
                  (unsigned)s->sequence);
    (void)fprintf(out, "  malformed         %u, overflow %u, no slot %u, timeouts %u\n",
                  (unsigned)s->malformed, (unsigned)s->overflow, (unsigned)s->no_slot,
                  (unsigned)s->timeouts);
    (void)fprintf(out, "  other frames      %llu (not DroneCAN or an unknown type)\n", p->other);
    (void)fprintf(out, "  decode errors     %llu\n", p->decode_errors);
    return (unsigned long long)s->crc + s->sequence + s->malformed + s->overflow + s->no_slot +
           s->timeouts + p->decode_errors;
}
