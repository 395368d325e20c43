/// @file robust_q30.h
/// @brief imuq's robust orientation filter, integer-only fixed point: the algorithm of
///        robust_f32.h step for step, for cores without an FPU (Cortex-M0).
///
/// Conventions (conventions.h): quaternion components (w, x, y, z), Hamilton product; the
/// estimate maps sensor to earth, v_E = q (0, v_S) q*, in the earth frame of the config
/// (internally ENU). Formats (fixed.h): gyroscope Q6.25 rad/s (imuq_vec3_q25_t), accelerometer
/// Q15.16 m/s^2 and magnetometer Q15.16 in any unit (imuq_vec3_q16_t), dt UQ0.32 s
/// (imuq_dt_q32_t, so dt < 1 s), output quaternion Q1.30. Internal formats and the numerics
/// are in docs/robust-filter.md ("Fixed point"); no float or double anywhere (`make cross`
/// checks the Cortex-M0 object). Every product is formed in int64_t; values that cannot fit
/// saturate.
///
/// State lives in a caller-owned imuq_robust_q30_t (256 bytes; no globals, no allocation).
///
/// Bad-input contract (every int32 is a number, so there is no NaN case):
/// - NULL self: IMUQ_ERR_NULL. Before a successful init: IMUQ_ERR_NOT_INIT.
/// - dt == 0 or dt > cfg.dt_max_s_q16: sample rejected, state unchanged except the rejection
///   counter and IMUQ_ROBUST_FLAG_REJECTED; returns IMUQ_ERR_RANGE.
/// - acceleration of (near) zero length (below 1/256 m/s^2): gyroscope-only integration,
///   IMUQ_ROBUST_FLAG_GYRO_ONLY, IMUQ_OK.
/// - magnetometer of zero length or within ~0.6 degrees of vertical: IMU update,
///   IMUQ_ROBUST_FLAG_IMU_ONLY, IMUQ_OK.
/// - every int32 gyro, acc and mag value is accepted (INT32_MIN / INT32_MAX included):
///   accelerations beyond +-2048 m/s^2 saturate, and the low-pass input beyond +-128 m/s^2
///   (13 g; taps above that are gated anyway); magnetometer components are clamped to +-2048
///   (Q15.16) for the rotation; the gyro is integrated in sub-steps up to 64 rad/s.
/// The quaternion is always unit within a few LSB.
///
/// Field references and heading start with the float filter's growing memory (gain
/// max(2^31 / (n + 1), k_tau) in Q30).
///
/// Cost (docs/robust-filter.md): 9,471 instructions per MARG update on a Cortex-M0 (6,978 IMU),
/// 4,507 on a Cortex-M4; agreement with the float filter within 0.006 deg on BROAD.
#ifndef IMUQ_ROBUST_Q30_H
#define IMUQ_ROBUST_Q30_H

#include <stdint.h>

#include "imuq/conventions.h"
#include "imuq/fixed.h"
#include "imuq/quat_q30.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Configuration, the same parameters as imuq_robust_config_f32_t in fixed point. Times are
/// Q15.16 seconds, rates Q6.25 rad/s, accelerations Q15.16 m/s^2. Validated by init.
typedef struct imuq_robust_config_q30 {
    int32_t tau_acc_s_q16;      ///< s, [0.05, 100]; also tau_acc >= 2.83 dt_max (x <= 0.25).
    int32_t tau_heading_s_q16;  ///< s, [0.05, 1000].
    int32_t rest_tau_s_q16;     ///< s, [0.01, 10].
    int32_t rest_min_s_q16;     ///< s, [0, 100].
    int32_t rest_gyr_q25;       ///< rad/s, (0, 1].
    int32_t rest_acc_q16;       ///< m/s^2, (0, 10].
    int32_t rest_rate_q25;      ///< rad/s, (0, 1].
    int32_t tau_bias_s_q16;     ///< s, [0.01, 1000].
    int32_t bias_max_q25;       ///< rad/s, [0, 1].
    int32_t jerk_q16;           ///< m/s^2, [0.1, 100].
    int32_t jerk_hold_s_q16;    ///< s, [0, 10].
    int32_t tau_mag_ref_s_q16;  ///< s, [0.1, 10000].
    int32_t mag_norm_rel_q30;   ///< 1, [0.001, 1].
    int32_t mag_dip_q29;        ///< rad, [0.001, 1.5].
    int32_t mag_new_field_s_q16; ///< s, [0.1, 10000].
    int32_t mag_latency_s_q16;  ///< s, [-0.1, 0.1].
    int32_t init_s_q16;         ///< s, [0, 10].
    int32_t dt_max_s_q16;       ///< s, (0, 1).
    imuq_earth_frame_t earth;   ///< Earth frame of the outputs.
} imuq_robust_config_q30_t;

/// The float defaults (imuq_robust_default_config_f32) rounded to these formats.
extern const imuq_robust_config_q30_t imuq_robust_default_config_q30;

#ifndef IMUQ_ROBUST_FLAG_INITIALISED
/* The flag bits are shared with robust_f32.h (identical definitions). */
#define IMUQ_ROBUST_FLAG_INITIALISED ((uint32_t)1u << 0) ///< A valid sample has set the orientation.
#define IMUQ_ROBUST_FLAG_GYRO_ONLY ((uint32_t)1u << 1)   ///< Acc unusable: gyro integration only.
#define IMUQ_ROBUST_FLAG_IMU_ONLY ((uint32_t)1u << 2)    ///< MARG call, mag unusable: IMU update.
#define IMUQ_ROBUST_FLAG_REJECTED ((uint32_t)1u << 3)    ///< Sample rejected (bad dt).
#define IMUQ_ROBUST_FLAG_AT_REST ((uint32_t)1u << 4)     ///< Rest detected.
#define IMUQ_ROBUST_FLAG_BIAS_LEARNING ((uint32_t)1u << 5) ///< Bias estimate updated by this sample.
#define IMUQ_ROBUST_FLAG_ACC_GATED ((uint32_t)1u << 6)   ///< Jerk gate active: low-pass input paused.
#define IMUQ_ROBUST_FLAG_MAG_REJECTED ((uint32_t)1u << 7) ///< Field disturbed: heading weight zero.
#define IMUQ_ROBUST_FLAG_MAG_NEW_FIELD ((uint32_t)1u << 8) ///< This sample accepted a new field reference.
#endif

/// Filter state (256 bytes). Caller-owned; members private. Formats in the comments.
typedef struct imuq_robust_q30 {
    int32_t qg[4];        ///< Q1.30 gyro strapdown quaternion.
    int32_t qa[4];        ///< Q1.30 tilt correction.
    int32_t delta;        ///< Q2.29 rad heading correction.
    int32_t bias[3];      ///< Q1.30 rad/s gyro bias.
    int32_t gyr_lp[3];    ///< Q1.30 rad/s rest low-pass (saturates at +-2 rad/s).
    int32_t acc_lp[3];    ///< Q11.20 m/s^2 rest low-pass.
    int64_t lp_y[3];      ///< Q23.40 m/s^2 acc low-pass output.
    int64_t lp_p[3];      ///< Q23.40 m/s^2 low-pass rate state.
    int32_t lp_u[3];      ///< Q11.20 m/s^2 previous low-pass input.
    int32_t mag_norm;     ///< Q15.16 field norm reference.
    int32_t mag_dip;      ///< Q2.29 rad dip reference.
    int32_t cand_norm;    ///< Q15.16 candidate norm.
    int32_t cand_dip;     ///< Q2.29 rad candidate dip.
    uint32_t rest_us;     ///< us the rest conditions have held (saturates at rest_min).
    uint32_t gate_us;     ///< us of jerk gate left.
    uint32_t reject_us;   ///< us of continuous magnetic rejection.
    uint32_t t_us;        ///< us since start-up (saturates at init).
    /* parameters derived from the config */
    uint32_t half_wc_q24; ///< Q8.24 rad/s: sqrt(2) / (2 tau_acc).
    uint32_t inv_tau_q16[4]; ///< Q16.16 1/s: rest, bias, mag reference, heading.
    int32_t rest_gyr_sq;  ///< Q1.30 (rad/s)^2.
    int32_t rest_rate_sq; ///< Q1.30 (rad/s)^2.
    int32_t rest_acc_sq;  ///< Q11.20 (m/s^2)^2.
    int32_t bias_max;     ///< Q1.30 rad/s.
    int32_t jerk_sq;      ///< Q21.10 (m/s^2)^2 (compared with Q5 differences).
    uint32_t jerk_hold_us;
    uint32_t rest_min_us;
    int32_t norm_rel;     ///< Q1.30.
    int32_t inv_dip_q16;  ///< Q15.16 1/rad.
    uint32_t new_field_us;
    int32_t latency_q16;  ///< Q15.16 s.
    uint32_t init_us;
    uint32_t dt_max_q32;  ///< UQ0.32 s.
    uint32_t flags;       ///< IMUQ_ROBUST_FLAG_* bits.
    uint32_t rejected;    ///< Rejected samples (saturates).
    uint16_t acc_n;       ///< Samples in the initial low-pass mean.
    uint16_t mag_n;       ///< Field samples in the growing memory (saturates).
    int16_t acc_prev[3];  ///< Q10.5 m/s^2 previous acc (jerk gate).
    uint8_t earth;        ///< imuq_earth_frame_t.
    uint8_t ready;        ///< Init marker.
} imuq_robust_q30_t;

/// Validates cfg and initialises self (identity, zero bias, counters zero). Ranges: the field
/// comments ("(0, x]" fields reject 0; bias_max, rest_min, jerk_hold, latency and init accept
/// 0); dt_max_s_q16 in [1, 65535] and tau_acc >= 2.83 dt_max.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_CONFIG for a field out of range, INT32 extremes
///         included (self left unusable: updates return IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_robust_init_q30(imuq_robust_q30_t *self, const imuq_robust_config_q30_t *cfg);

/// Forgets orientation, bias, references, flags and counters; keeps the config.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT.
imuq_status_t imuq_robust_reset_q30(imuq_robust_q30_t *self);

/// One IMU (6-axis) update. Bad input: see the file comment.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_RANGE (rejected, unchanged).
imuq_status_t imuq_robust_update_imu_q30(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr,
                                         imuq_vec3_q16_t acc, imuq_dt_q32_t dt);

/// One MARG (9-axis) update. Bad input: see the file comment.
/// @return as imuq_robust_update_imu_q30.
imuq_status_t imuq_robust_update_marg_q30(imuq_robust_q30_t *self, imuq_vec3_q25_t gyr,
                                          imuq_vec3_q16_t acc, imuq_vec3_q16_t mag,
                                          imuq_dt_q32_t dt);

/// Current estimate (Q1.30), sensor -> earth in cfg.earth, unit within a few LSB.
/// Identity for NULL or before init.
imuq_quat_q30_t imuq_robust_get_quat_q30(const imuq_robust_q30_t *self);

/// Gyro bias estimate, Q6.25 rad/s. Zero for NULL.
imuq_vec3_q25_t imuq_robust_get_bias_q30(const imuq_robust_q30_t *self);

/// The flags word (IMUQ_ROBUST_FLAG_* bits); 0 for NULL.
uint32_t imuq_robust_get_flags_q30(const imuq_robust_q30_t *self);

/// Number of rejected samples since init or reset (saturates); 0 for NULL.
uint32_t imuq_robust_get_rejected_q30(const imuq_robust_q30_t *self);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_ROBUST_Q30_H */
