/* host_sim: the protocols of imuq-sim --protocol (see sim_protocol.h). */
#include "sim/sim_protocol.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* DroneCAN message kinds. */
enum { DC_SOLUTION = 0, DC_RAW_IMU = 1, DC_MAG2 = 2, DC_NODE_STATUS = 3, DC_NODE_INFO = 4 };

const char *imuq_sim_protocol_name(imuq_sim_protocol_t p)
{
    switch (p) {
    case IMUQ_SIM_PROTO_IMUQ: return "imuq";
    case IMUQ_SIM_PROTO_DRONECAN: return "dronecan";
    case IMUQ_SIM_PROTO_CANOPEN: return "canopen";
    default: return NULL;
    }
}

int imuq_sim_protocol_parse(const char *s, imuq_sim_protocol_t *p)
{
    const imuq_sim_protocol_t all[] = {IMUQ_SIM_PROTO_IMUQ, IMUQ_SIM_PROTO_DRONECAN,
                                       IMUQ_SIM_PROTO_CANOPEN};
    size_t k;
    if (s == NULL) {
        return -1;
    }
    for (k = 0U; k < sizeof all / sizeof all[0]; ++k) {
        if (strcmp(s, imuq_sim_protocol_name(all[k])) == 0) {
            *p = all[k];
            return 0;
        }
    }
    return -1;
}

const char *imuq_sim_proto_msg_name(imuq_sim_protocol_t p, size_t k)
{
    static const char *const co[IMUQ_SIM_PROTO_MSGS] = {
        "TPDO1 quaternion", "TPDO2 rate", "TPDO3 acceleration", "TPDO4 Euler+flags",
        "heartbeat/boot-up", "SDO answers"};
    static const char *const dc[IMUQ_SIM_PROTO_MSGS] = {
        "ahrs.Solution", "ahrs.RawIMU", "ahrs.MagFieldStrength2", "NodeStatus",
        "GetNodeInfo resp", ""};
    if (k >= IMUQ_SIM_PROTO_MSGS) {
        return "";
    }
    if (p == IMUQ_SIM_PROTO_DRONECAN) {
        return dc[k];
    }
    if (p == IMUQ_SIM_PROTO_CANOPEN) {
        return co[k];
    }
    return "";
}

imuq_sim_dronecan_config_t imuq_sim_dronecan_default_config(void)
{
    imuq_sim_dronecan_config_t c;
    c.node = imuq_dronecan_node_default_config;
    c.solution_period_s = 0.01;
    c.raw_imu_period_s = 0.02;
    c.mag_period_s = 0.05;
    return c;
}

imuq_sim_canopen_config_t imuq_sim_canopen_default_config(void)
{
    imuq_sim_canopen_config_t c;
    c.dev = imuq_canopen_default_config;
    c.autostart = true;
    return c;
}

int imuq_sim_proto_init(imuq_sim_proto_t *p, imuq_sim_protocol_t protocol,
                        const imuq_sim_dronecan_config_t *dc,
                        const imuq_sim_canopen_config_t *co, char *err, size_t err_len)
{
    memset(p, 0, sizeof *p);
    p->protocol = protocol;
    p->dc = (dc != NULL) ? *dc : imuq_sim_dronecan_default_config();
    p->co = (co != NULL) ? *co : imuq_sim_canopen_default_config();
    if (protocol == IMUQ_SIM_PROTO_CANOPEN) {
        imuq_status_t st = imuq_canopen_init(&p->dev, &p->co.dev);
        if (st != IMUQ_OK) {
            (void)snprintf(err, err_len, "invalid CANopen configuration (node 1..127): %s",
                           imuq_status_str(st));
            return -1;
        }
        return 0;
    }
    if (protocol == IMUQ_SIM_PROTO_DRONECAN) {
        imuq_status_t st = imuq_dronecan_node_init(&p->node, &p->dc.node);
        if (st != IMUQ_OK || !(p->dc.solution_period_s > 0.0) || p->dc.raw_imu_period_s < 0.0 ||
            p->dc.mag_period_s < 0.0) {
            (void)snprintf(err, err_len, "invalid DroneCAN configuration (node 1..127: %s)",
                           imuq_status_str(st));
            return -1;
        }
        return 0;
    }
    (void)snprintf(err, err_len, "protocol %s is not available in this build",
                   imuq_sim_protocol_name(protocol) != NULL ? imuq_sim_protocol_name(protocol)
                                                           : "?");
    return -1;
}

/* true when message k is due at t_us (and schedules its next time). */
static bool due(imuq_sim_proto_t *p, size_t k, double period_s, uint64_t t_us)
{
    uint64_t period_us;
    if (!(period_s > 0.0)) {
        return false;
    }
    period_us = (uint64_t)llround(period_s * 1e6);
    if (period_us == 0U) {
        period_us = 1U;
    }
    if (t_us < p->next_us[k]) {
        return false;
    }
    p->next_us[k] += period_us;
    if (p->next_us[k] <= t_us) {
        p->next_us[k] = t_us + period_us;
    }
    return true;
}

static void count_fill(imuq_sim_proto_t *p, imuq_status_t st)
{
    if (st == IMUQ_INFO_SATURATED) {
        ++p->saturated;
    } else if (st == IMUQ_INFO_REPLACED) {
        ++p->not_finite;
    }
}

static int dc_emit(imuq_sim_proto_t *p, const imuq_sim_proto_sample_t *s,
                   imuq_can_frame_t *frames, size_t capacity, size_t *count, char *err,
                   size_t err_len)
{
    const imuq_vec3_f32_t g = {s->gyr[0], s->gyr[1], s->gyr[2]};
    const imuq_vec3_f32_t a = {s->acc[0], s->acc[1], s->acc[2]};
    size_t n = 0U;
    size_t k;
    imuq_status_t st = IMUQ_OK;
    if (!p->started) {
        p->started = true;
        for (k = 0U; k < IMUQ_SIM_PROTO_MSGS; ++k) {
            p->next_us[k] = s->t_us;
        }
    }
    for (k = 0U; k < 3U; ++k) {
        p->gyr_int[k] += s->gyr[k] * s->dt_s;
        p->acc_int[k] += s->acc[k] * s->dt_s;
    }
    p->int_s += s->dt_s;
    if (due(p, DC_SOLUTION, p->dc.solution_period_s, s->t_us)) {
        imuq_dronecan_solution_t m;
        size_t c = 0U;
        count_fill(p, imuq_dronecan_solution_from_f32(&m, s->t_us, &s->q, &g, &a));
        st = imuq_dronecan_node_publish_solution(&p->node, &m, frames + n, capacity - n, &c);
        n += c;
        p->frames[DC_SOLUTION] += (uint32_t)c;
        p->transfers[DC_SOLUTION] += (st == IMUQ_OK) ? 1U : 0U;
    }
    if (st == IMUQ_OK && due(p, DC_RAW_IMU, p->dc.raw_imu_period_s, s->t_us)) {
        const imuq_vec3_f32_t gi = {p->gyr_int[0], p->gyr_int[1], p->gyr_int[2]};
        const imuq_vec3_f32_t ai = {p->acc_int[0], p->acc_int[1], p->acc_int[2]};
        imuq_dronecan_raw_imu_t m;
        size_t c = 0U;
        count_fill(p, imuq_dronecan_raw_imu_from_f32(&m, s->t_us, p->int_s, &g, &a, &gi, &ai));
        st = imuq_dronecan_node_publish_raw_imu(&p->node, &m, frames + n, capacity - n, &c);
        n += c;
        p->frames[DC_RAW_IMU] += (uint32_t)c;
        p->transfers[DC_RAW_IMU] += (st == IMUQ_OK) ? 1U : 0U;
        memset(p->gyr_int, 0, sizeof p->gyr_int);
        memset(p->acc_int, 0, sizeof p->acc_int);
        p->int_s = 0.0f;
    }
    if (st == IMUQ_OK && s->has_mag && due(p, DC_MAG2, p->dc.mag_period_s, s->t_us)) {
        const imuq_vec3_f32_t b = {s->mag_ga[0], s->mag_ga[1], s->mag_ga[2]};
        imuq_dronecan_mag2_t m;
        size_t c = 0U;
        count_fill(p, imuq_dronecan_mag2_from_f32(&m, 0U, &b));
        st = imuq_dronecan_node_publish_mag2(&p->node, &m, frames + n, capacity - n, &c);
        n += c;
        p->frames[DC_MAG2] += (uint32_t)c;
        p->transfers[DC_MAG2] += (st == IMUQ_OK) ? 1U : 0U;
    }
    if (st == IMUQ_OK) {
        size_t c = 0U;
        st = imuq_dronecan_node_status_step(&p->node, s->t_us, s->flags, s->errors, frames + n,
                                            capacity - n, &c);
        n += c;
        p->frames[DC_NODE_STATUS] += (uint32_t)c;
        p->transfers[DC_NODE_STATUS] += (c > 0U) ? 1U : 0U;
    }
    *count = n;
    if (st != IMUQ_OK) {
        (void)snprintf(err, err_len, "DroneCAN node: %s", imuq_status_str(st));
        return -1;
    }
    return 0;
}

/* CANopen message kind of a frame the device sent. */
static size_t co_kind(const imuq_sim_proto_t *p, const imuq_can_frame_t *f)
{
    size_t k;
    for (k = 0U; k < IMUQ_CANOPEN_TPDO_COUNT; ++k) {
        if (f->id == (p->dev.tpdo[k].cob_id & 0x7FFU)) {
            return k;
        }
    }
    if (f->id == IMUQ_CANOPEN_COB_HEARTBEAT + p->dev.cfg.node_id) {
        return 4U;
    }
    return 5U;
}

static void co_count(imuq_sim_proto_t *p, const imuq_can_frame_t *frames, size_t n)
{
    size_t i;
    for (i = 0U; i < n; ++i) {
        const size_t k = co_kind(p, &frames[i]);
        ++p->frames[k];
        ++p->transfers[k];
    }
}

static int co_emit(imuq_sim_proto_t *p, const imuq_sim_proto_sample_t *s,
                   imuq_can_frame_t *frames, size_t capacity, size_t *count, char *err,
                   size_t err_len)
{
    const float q[4] = {s->q.w, s->q.x, s->q.y, s->q.z};
    imuq_canopen_values_t v;
    imuq_status_t st;
    count_fill(p, imuq_canopen_values_from_f32(&v, q, s->euler_rad, s->gyr, s->acc, s->flags,
                                               s->rejected, s->errors));
    st = imuq_canopen_step(&p->dev, s->t_us, &v, frames, capacity, count);
    if (st != IMUQ_OK) {
        (void)snprintf(err, err_len, "CANopen device: %s", imuq_status_str(st));
        return -1;
    }
    if (p->co.autostart && !p->started) {
        /* self-starting: the NMT start a master would send, applied locally */
        imuq_can_frame_t start;
        imuq_can_frame_t none[4];
        size_t n = 0U;
        memset(&start, 0, sizeof start);
        start.id = IMUQ_CANOPEN_COB_NMT;
        start.len = 2U;
        start.data[0] = IMUQ_CANOPEN_NMT_START;
        start.data[1] = p->dev.cfg.node_id;
        (void)imuq_canopen_handle_frame(&p->dev, &start, s->t_us, none, 4U, &n);
    }
    p->started = true;
    co_count(p, frames, *count);
    return 0;
}

int imuq_sim_proto_emit(imuq_sim_proto_t *p, const imuq_sim_proto_sample_t *s,
                        imuq_can_frame_t *frames, size_t capacity, size_t *count, char *err,
                        size_t err_len)
{
    if (p->protocol == IMUQ_SIM_PROTO_CANOPEN) {
        return co_emit(p, s, frames, capacity, count, err, err_len);
    }
    *count = 0U;
    if (p->protocol == IMUQ_SIM_PROTO_DRONECAN) {
        return dc_emit(p, s, frames, capacity, count, err, err_len);
    }
    (void)snprintf(err, err_len, "protocol not available");
    return -1;
}

void imuq_sim_proto_receive(imuq_sim_proto_t *p, const imuq_can_frame_t *f, uint64_t t_us,
                            uint32_t flags, uint32_t errors, imuq_can_frame_t *frames,
                            size_t capacity, size_t *count)
{
    *count = 0U;
    ++p->rx_frames;
    if (p->protocol == IMUQ_SIM_PROTO_CANOPEN) {
        const imuq_status_t st = imuq_canopen_handle_frame(&p->dev, f, t_us, frames, capacity,
                                                           count);
        (void)flags;
        (void)errors;
        if (st != IMUQ_OK) {
            ++p->rx_errors;
        }
        co_count(p, frames, *count);
        return;
    }
    if (p->protocol == IMUQ_SIM_PROTO_DRONECAN) {
        const imuq_status_t st = imuq_dronecan_node_handle_frame(&p->node, f, t_us, flags,
                                                                 errors, frames, capacity, count);
        if (st != IMUQ_OK) {
            ++p->rx_errors;
        }
        if (*count > 0U) {
            p->frames[DC_NODE_INFO] += (uint32_t)*count;
            ++p->transfers[DC_NODE_INFO];
        }
    }
}

