/* host_sim: the bus protocol the simulated module speaks (imuq-sim --protocol).
 *
 *   imuq      the imuq frame set (include/imuq/can.h; sim.c drives it directly),
 *   dronecan  a DroneCAN node (include/imuq/dronecan.h): ahrs.Solution, RawIMU,
 *             MagneticFieldStrength2 (when the input has a magnetometer), NodeStatus 1 Hz,
 *             GetNodeInfo answered when a live sink delivers a request,
 *   canopen   a CiA 301 device (include/imuq/canopen.h): boot-up, heartbeat, TPDO1..4
 *             (quaternion, rate, acceleration, Euler + flags), SDO server and NMT on a live
 *             sink. Without a live sink (a log-only run) the device starts itself (as an
 *             NMT self-starting node would), so the log carries TPDOs.
 *
 * Periods are in seconds of sample time (a message is due at the first sample at or after
 * its next due time), so the rates do not depend on the sample rate. */
#ifndef IMUQ_HOST_SIM_PROTOCOL_H
#define IMUQ_HOST_SIM_PROTOCOL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "imuq/can.h"
#include "imuq/canopen.h"
#include "imuq/dronecan.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum imuq_sim_protocol {
    IMUQ_SIM_PROTO_IMUQ = 0,
    IMUQ_SIM_PROTO_DRONECAN = 1,
    IMUQ_SIM_PROTO_CANOPEN = 2
} imuq_sim_protocol_t;

/* "imuq", "dronecan", "canopen"; NULL for another value. */
const char *imuq_sim_protocol_name(imuq_sim_protocol_t p);
/* Parses a name. Returns 0 or -1. */
int imuq_sim_protocol_parse(const char *s, imuq_sim_protocol_t *p);

#define IMUQ_SIM_PROTO_MSGS 6U   /* message kinds counted per protocol */
#define IMUQ_SIM_PROTO_MAX_FRAMES 40U /* frames one sample (or one request) can produce */

typedef struct imuq_sim_dronecan_config {
    imuq_dronecan_node_config_t node;
    double solution_period_s; /* default 0.01 (100 Hz) */
    double raw_imu_period_s;  /* default 0.02 (50 Hz); 0: off */
    double mag_period_s;      /* default 0.05 (20 Hz); 0: off */
} imuq_sim_dronecan_config_t;

imuq_sim_dronecan_config_t imuq_sim_dronecan_default_config(void);

typedef struct imuq_sim_canopen_config {
    imuq_canopen_config_t dev;
    bool autostart; /* enter OPERATIONAL right after the boot-up (no master needed) */
} imuq_sim_canopen_config_t;

imuq_sim_canopen_config_t imuq_sim_canopen_default_config(void);

/* One sample as the protocols see it. */
typedef struct imuq_sim_proto_sample {
    uint64_t t_us;          /* sample time (the run's t0 included) */
    imuq_quat_f32_t q;
    float gyr[3];
    float acc[3];
    float mag_ga[3];
    bool has_mag;
    float euler_rad[3];
    uint32_t rejected;
    float dt_s;
    uint32_t flags;
    uint32_t errors;
} imuq_sim_proto_sample_t;

typedef struct imuq_sim_proto {
    imuq_sim_protocol_t protocol;
    imuq_sim_dronecan_config_t dc;
    imuq_dronecan_node_t node;
    imuq_sim_canopen_config_t co;
    imuq_canopen_device_t dev;
    uint64_t next_us[IMUQ_SIM_PROTO_MSGS];
    bool started;
    float gyr_int[3]; /* RawIMU integrals since the last RawIMU */
    float acc_int[3];
    float int_s;
    uint32_t frames[IMUQ_SIM_PROTO_MSGS];    /* frames per message kind */
    uint32_t transfers[IMUQ_SIM_PROTO_MSGS]; /* transfers per message kind */
    uint32_t rx_frames;     /* frames received from the bus */
    uint32_t rx_errors;     /* received frames the protocol rejected (bad frame) */
    uint32_t saturated;
    uint32_t not_finite;
} imuq_sim_proto_t;

/* Name of message kind k of the protocol ("" when unused). */
const char *imuq_sim_proto_msg_name(imuq_sim_protocol_t p, size_t k);

/* Returns 0, or -1 with err set (bad configuration). */
int imuq_sim_proto_init(imuq_sim_proto_t *p, imuq_sim_protocol_t protocol,
                        const imuq_sim_dronecan_config_t *dc,
                        const imuq_sim_canopen_config_t *co, char *err, size_t err_len);

/* The frames due for one sample. Returns 0 or -1 (err). */
int imuq_sim_proto_emit(imuq_sim_proto_t *p, const imuq_sim_proto_sample_t *s,
                        imuq_can_frame_t *frames, size_t capacity, size_t *count, char *err,
                        size_t err_len);

/* A frame received from the bus at t_us; answers go to frames[0..*count-1]. */
void imuq_sim_proto_receive(imuq_sim_proto_t *p, const imuq_can_frame_t *f, uint64_t t_us,
                            uint32_t flags, uint32_t errors, imuq_can_frame_t *frames,
                            size_t capacity, size_t *count);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_SIM_PROTOCOL_H */
