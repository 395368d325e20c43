/* host_sim: the simulated IMU module behind imuq-sim (host code; allocates).
 *
 * One run: samples from the built-in scenario (scenario.h) or from a replay CSV
 * (imu_csv.h) -> a filter through filter_adapter.h -> imuq_can_tx_step (include/imuq/can.h)
 * -> every sink transport. It keeps per-message frame counts, the bus time of the frames
 * (busload.h), and the orientation error against the truth (when the input has one).
 * Timestamps: frame k of sample i is stamped t0_us + t_i (the sample time). */
#ifndef IMUQ_HOST_SIM_H
#define IMUQ_HOST_SIM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "sim/imu_csv.h"
#include "imuq/align.h"
#include "imuq/can.h"
#include "imuq/magcal.h"
#include "sim/scenario.h"
#include "sim/sim_protocol.h"
#include "transport/transport.h"

#ifdef __cplusplus
extern "C" {
#endif

#define IMUQ_SIM_ERR_LEN 512U

typedef struct imuq_sim_config {
    imuq_scenario_config_t scenario; /* used when replay is NULL */
    const imuq_imu_data_t *replay;   /* replay samples (not owned), or NULL */
    const char *filter;              /* adapter name; NULL: "robust", else "madgwick" */
    bool six_d;                      /* ignore the magnetometer */
    imuq_can_tx_config_t tx;         /* message set, IDs, dividers (protocol imuq) */
    imuq_sim_protocol_t protocol;    /* imuq (default), dronecan, canopen */
    imuq_sim_dronecan_config_t dronecan; /* protocol dronecan: node and periods */
    imuq_sim_canopen_config_t canopen;   /* protocol canopen: device; autostart is cleared
                                            when a live sink (SocketCAN, SLCAN) is present */
    uint64_t t0_us;                  /* timestamp of the first sample */
    bool realtime;                   /* pace the samples at their own rate (wall clock) */
    bool record;                     /* keep the per-sample record (for --csv / --svg / --html) */
    double warmup_s;                 /* error statistics "after warm-up" skip this long */
    /* issue 16, the sensor front-end: the module's chip is mounted as `mount` (samples are
     * turned into that sensor frame, then imuq_align_imu_f32 turns them back), mag_distort
     * applies hard iron (20, -35, 10) uT and soft-iron scales (1.15, 0.90, 1.05) under a 20 deg
     * rotation about (1, 1, 1) to the magnetometer, and mag_cal runs the online calibrator
     * (~20 Hz, one step per sample) before the filter, which gets no magnetometer until the
     * calibrator has a solution. */
    imuq_align_t mount;
    bool mag_distort;
    bool mag_cal;
} imuq_sim_config_t;

typedef struct imuq_sim_record {
    double t_s;
    double truth_deg[3]; /* roll, pitch, yaw; NaN without truth */
    double est_deg[3];
    double err_deg;      /* rotation angle between truth and estimate; NaN without truth */
    double est_q[4];     /* estimate (w, x, y, z), sensor -> ENU */
    double truth_q[4];   /* truth, NaN without */
    uint32_t flags;      /* the filter's flags word after this sample */
    bool clipped;        /* scenario: a sensor channel clipped at full scale */
} imuq_sim_record_t;

typedef struct imuq_sim_error_stats {
    uint64_t n;          /* samples with truth */
    double rms_deg;      /* rotation-angle error */
    double max_deg;
    double axis_rms_deg[3]; /* roll, pitch, yaw (wrapped differences) */
} imuq_sim_error_stats_t;

typedef struct imuq_sim_result {
    char filter[32];        /* the adapter used */
    char filter_note[256];  /* why a fallback was taken ("" if none) */
    uint64_t samples;
    double duration_s;      /* time span of the samples (count / rate) */
    double rate_hz;
    uint32_t frames[IMUQ_CAN_MSG_COUNT];    /* protocol imuq: frames per message */
    imuq_sim_protocol_t protocol;
    uint32_t proto_frames[IMUQ_SIM_PROTO_MSGS];    /* other protocols: frames per kind */
    uint32_t proto_transfers[IMUQ_SIM_PROTO_MSGS]; /* and transfers (PDOs, SDOs...) */
    uint64_t rx_frames;     /* frames received from live sinks and handled */
    uint64_t rx_errors;     /* of those, frames the protocol rejected */
    uint64_t frames_total;
    uint64_t bits_worst;    /* bus time of all frames, worst-case stuffing */
    uint64_t bits_nostuff;
    uint64_t send_errors;   /* frames a sink refused (error) */
    uint64_t send_dropped;  /* frames a sink dropped (bus full) */
    uint32_t encode_saturated;
    uint32_t encode_not_finite;
    uint64_t filter_errors; /* updates that returned an error */
    uint64_t sensor_saturated; /* scenario: int16 channels clipped */
    imuq_magcal_info_t magcal; /* mag_cal: the calibrator's final report */
    double magcal_t_s;         /* mag_cal: time of the first solution, -1 if none */
    bool has_truth;
    imuq_sim_error_stats_t all;
    imuq_sim_error_stats_t after_warmup;
    double final_err_deg;
    /* the built-in scenario: the filter's gyro bias estimate at the end against the
     * scenario's bias (rad/s, sensor frame); has_bias false for a replay */
    bool has_bias;
    double bias_est_rad_s[3];
    double bias_true_rad_s[3];
    imuq_sim_record_t *rec; /* samples entries when cfg.record (malloc) */
    size_t nrec;
} imuq_sim_result_t;

/* Defaults: the default scenario, filter NULL (robust, then madgwick), 9D, the codec's default
 * tx config, t0 = 1700000000 s, not realtime, no record, 2 s warm-up. */
imuq_sim_config_t imuq_sim_default_config(void);

/* Runs the simulation into the sinks. Returns 0, or -1 with err set (no filter could be
 * created, bad config, a sink failed: the run stops at the first sink error). res is filled
 * in both cases (free it with imuq_sim_result_free). */
int imuq_sim_run(const imuq_sim_config_t *cfg, imuq_transport_t *const *sinks, size_t nsinks,
                 imuq_sim_result_t *res, char *err, size_t err_len);

void imuq_sim_result_free(imuq_sim_result_t *res);

/* Bus load in percent of bitrate_bps for the run's frames (worst-case stuffing). */
double imuq_sim_bus_load_pct(const imuq_sim_result_t *res, double bitrate_bps);

/* The end-of-run summary (frames per message, bus load at 500 kbit/s and 1 Mbit/s,
 * orientation error). */
void imuq_sim_print_summary(FILE *out, const imuq_sim_result_t *res);

/* The record as CSV: t_s,truth_roll_deg,truth_pitch_deg,truth_yaw_deg,est_roll_deg,
 * est_pitch_deg,est_yaw_deg,err_deg. Returns 0 or -1 (err). */
int imuq_sim_write_csv(const char *path, const imuq_sim_result_t *res, char *err,
                       size_t err_len);

/* Roll, pitch and yaw of estimate and truth over time (svg.h). Returns 0 or -1 (err). */
int imuq_sim_write_svg(const char *path, const imuq_sim_result_t *res, char *err,
                       size_t err_len);

/* The orientation viewer page (sim/viewer.h) of the record. Returns 0 or -1 (err). */
int imuq_sim_write_html(const char *path, const imuq_sim_result_t *res, const char *title,
                        char *err, size_t err_len);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_SIM_H */
