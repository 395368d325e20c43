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
/// State lives in a caller-owned imuq_robust_q30_t (no globals, no allocation; 320 bytes on a
/// 32-bit target). The configuration is validated once into an imuq_robust_params_q30_t
/// (imuq_robust_params_init_q30), which the filter reads and never writes: it may be const, in
/// flash, and shared by any number of filters (imuq_robust_default_params_q30 is the defaults'
/// one, 136 bytes of flash); it must outlive every filter initialised with it, unchanged.
///
/// Bad-input contract (every int32 is a number, so there is no NaN case):
/// - NULL self: IMUQ_ERR_NULL. Before a successful init: IMUQ_ERR_NOT_INIT.
/// - dt == 0 or dt > cfg.dt_max_s_uq32: sample rejected, state unchanged except the rejection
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
/// max(2^31 / (n + 1), k_tau) in Q30). Second generation (as robust_f32.h): Kalman filter of
/// the gyro bias (covariance at a scale 2^-pf chosen by init), two-interval coning correction,
/// jerk gate in m/s^3, new-field evidence from rotation and time, fallback weight after long
/// rejection, gyro clipping and fast clip recovery. The tilt loop rotates the low-pass at the
/// full Q1.30 precision (its correction rate is a bias measurement).
///
/// Cost and agreement with the float filter: the generated tables of docs/performance.md
/// (make bench-target) and docs/filter.md / docs/robust-filter.md (make accuracy, which fails
/// when fixed and float differ by more than 0.1 deg on any trial or stress cell).
#ifndef IMUQ_ROBUST_Q30_H
#define IMUQ_ROBUST_Q30_H

#include <stdint.h>

#include "imuq/conventions.h"
#include "imuq/filter_common.h"
#include "imuq/fixed.h"
#include "imuq/quat_q30.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Configuration, the same parameters as imuq_robust_config_f32_t field for field, in fixed
/// point: each name carries its unit and then its format (_q16: Q15.16, _q25: Q6.25 rad/s,
/// _q29: Q2.29 rad, _q30: Q1.30, _q8: Q23.8, _uq32: UQ0.32). Validated by init; the ranges
/// are those of the float config except where the format is narrower (noted).
typedef struct imuq_robust_config_q30 {
    int32_t tau_acc_s_q16;        ///< s, [0.05, 100]; also tau_acc >= 2.83 dt_max (x <= 0.25).
    int32_t tau_heading_s_q16;    ///< s, [0.05, 1000].
    int32_t rest_tau_s_q16;       ///< s, [0.01, 10].
    int32_t rest_min_s_q16;       ///< s, [0, 100].
    int32_t rest_gyr_rad_s_q25;   ///< rad/s, (0, 1] (format: float allows 10).
    int32_t rest_acc_m_s2_q16;    ///< m/s^2, (0, 10] (float: 100).
    int32_t rest_rate_rad_s_q25;  ///< rad/s, (0, 1] (float: 10).
    int32_t bias_sigma_init_rad_s_q25;   ///< rad/s, [0, 1].
    int32_t bias_sigma_motion_rad_s_q25; ///< rad/s, [0, 1] (0: no bias estimation in motion).
    int32_t bias_sigma_rest_rad_s_q25;   ///< rad/s, [1e-6, 1] (34 LSB and up).
    int32_t bias_forget_s_q16;    ///< s, [1, 32767] (float: 1e5).
    int32_t tau_bias_s_q16;       ///< s, [0.01, 1000].
    int32_t bias_max_rad_s_q25;   ///< rad/s, [0, 1].
    int32_t bias_acc_m_s2_q16;    ///< m/s^2, [0, 1000] (0: off).
    int32_t jerk_m_s3_q8;         ///< m/s^3, [1, 8e6] (float: 1e9).
    int32_t jerk_hold_s_q16;      ///< s, [0, 10].
    int32_t tau_mag_ref_s_q16;    ///< s, [0.1, 10000].
    int32_t mag_norm_rel_q30;     ///< 1, [0.001, 1].
    int32_t mag_dip_rad_q29;      ///< rad, [0.001, 1.5].
    int32_t mag_new_field_s_q16;  ///< s, [0.1, 10000].
    int32_t mag_new_field_rad_q16; ///< rad, [0.01, 10000].
    int32_t mag_reject_max_s_q16; ///< s, [0.1, 10000].
    int32_t mag_latency_s_q16;    ///< s, [-0.1, 0.1].
    int32_t gyro_range_rad_s_q25; ///< rad/s, [0, 64) (the Q6.25 input range; 0: unknown).
    int32_t clip_recover_s_q16;   ///< s, [0, 100].
    int32_t init_s_q16;           ///< s, [0, 10].
    uint32_t dt_max_s_uq32;       ///< s, (0, 1): UQ0.32, at least 1 LSB.
    imuq_earth_frame_t earth;     ///< Earth frame of every output and of set_quat.
} imuq_robust_config_q30_t;

/// The float defaults (imuq_robust_default_config_f32) rounded to these formats.
extern const imuq_robust_config_q30_t imuq_robust_default_config_q30;

/// Flags word bits (imuq_robust_get_flags_q30): IMUQ_ROBUST_FLAG_* of filter_common.h, the
/// same bits as the float filter.

/// Parameters derived from the config by init (private). Times Q12.20 s (uint32) unless noted.
typedef struct imuq_robust_params_q30 {
    uint64_t bias_r_motion; ///< 2^-pf (rad/s)^2 s: motion measurement noise density (0: off).
    uint64_t bias_r_head;   ///< 2^-pf (rad/s)^2 s: heading-rate noise density.
    uint32_t half_wc_q24;   ///< Q8.24 rad/s: sqrt(2) / (2 tau_acc).
    uint32_t inv_tau_q16[4]; ///< Q16.16 1/s: rest, bias, mag reference, heading.
    uint32_t rest_min;      ///< s.
    uint32_t rest_hold;     ///< s: rest_min + tau_bias (rest timer saturation).
    uint32_t tau_bias;      ///< s.
    uint32_t rest_gyr_sq;   ///< Q2.30 (rad/s)^2.
    uint32_t rest_rate_sq;  ///< Q2.30 (rad/s)^2.
    uint32_t rest_acc_sq;   ///< Q12.20 (m/s^2)^2.
    int32_t bias_p0;        ///< bias variance cap, 2^-pf (rad/s)^2.
    int32_t bias_p_rest;    ///< variance reached at rest, 2^-pf (rad/s)^2.
    uint32_t bias_q_m;      ///< random walk: q dt = bias_q_m dt 2^-bias_q_sh (2^-pf (rad/s)^2).
    int32_t bias_max;       ///< Q1.30 rad/s.
    uint32_t inv_bias_acc_sq; ///< Q16.16 (m/s^2)^-2 (0: off).
    uint32_t jerk_q8;       ///< Q23.8 m/s^3.
    uint32_t jerk_hold;     ///< s.
    int32_t norm_rel;       ///< Q1.30.
    int32_t inv_dip_q16;    ///< Q15.16 1/rad.
    uint32_t inv_nf_s_q16;  ///< Q16.16 1/s.
    uint32_t inv_nf_rad_q16; ///< Q16.16 1/rad.
    uint32_t reject_max;    ///< Q16.16 s.
    int32_t latency_q16;    ///< Q15.16 s.
    int32_t clip_q25;       ///< Q6.25 rad/s: clipping threshold (0: off).
    uint32_t clip_recover;  ///< s.
    uint32_t init;          ///< s.
    uint32_t settle;        ///< s: init + 2 tau_acc.
    uint32_t dt_max;        ///< UQ0.32 s.
    uint8_t pf;             ///< fraction bits of the bias covariance (30 + exponent).
    uint8_t bias_q_sh;
    uint8_t earth;          ///< imuq_earth_frame_t of the outputs.
    uint8_t ready;          ///< 1u after a successful imuq_robust_params_init_q30.
} imuq_robust_params_q30_t;

/// Filter state. Caller-owned; members private. Formats in the comments.
typedef struct imuq_robust_q30 {
    int32_t qg[4];        ///< Q1.30 gyro strapdown quaternion.
    int32_t qa[4];        ///< Q1.30 tilt correction.
    int32_t delta;        ///< Q2.29 rad heading correction.
    int32_t bias[3];      ///< Q1.30 rad/s gyro bias.
    int32_t bias_p[6];    ///< 2^-pf (rad/s)^2: bias covariance, upper triangle 00 01 02 11 12 22.
    int32_t gyr_lp[3];    ///< Q1.30 rad/s rest low-pass (saturates at +-2 rad/s).
    int32_t acc_lp[3];    ///< Q11.20 m/s^2 rest low-pass.
    int64_t lp_y[3];      ///< Q23.40 m/s^2 acc low-pass output, quasi-inertial frame.
    int64_t lp_p[3];      ///< Q23.40 m/s^2 low-pass rate state.
    int32_t lp_u[3];      ///< Q11.20 m/s^2 previous low-pass input (also the jerk).
    int32_t theta_prev[3]; ///< Q6.25 rad previous rotation vector (coning correction).
    int32_t rl_y[6];      ///< Q1.30 low-passed rows 0, 1 of R(qa qg) (bias measurement rows).
    int32_t rl_p[6];      ///< Q34 their rate states ((dt / 2) dy/dt).
    int32_t mag_norm;     ///< Q15.16 field norm reference.
    int32_t mag_dip;      ///< Q2.29 rad dip reference.
    int32_t cand_norm;    ///< Q15.16 candidate norm.
    int32_t cand_dip;     ///< Q2.29 rad candidate dip.
    uint32_t rest_t;      ///< Q12.20 s the rest conditions have held (saturates).
    uint32_t gate_t;      ///< Q12.20 s of tap gate left.
    uint32_t reject_t;    ///< Q16.16 s of continuous magnetic rejection.
    int32_t cand_t;       ///< Q1.30 evidence for the candidate field (accepted at 1).
    int32_t ref_e;        ///< Q1.30 evidence for the reference field.
    uint32_t clip_t;      ///< Q12.20 s of clip recovery left.
    uint32_t t;           ///< Q12.20 s since start-up (saturates at settle).
    uint32_t bk_t;        ///< UQ0.32 s in the current bias-update block.
    uint32_t bk_w;        ///< UQ0.32 s: block sum of the tilt-measurement weights.
    int32_t bk_e[2];      ///< Q1.30 rad: block sums of the weighted tilt innovations (x, y).
    uint32_t bk_hw;       ///< UQ0.32 s: block sum of the heading-measurement weights.
    int32_t bk_he;        ///< Q1.30 rad: block sum of the weighted heading innovations.
    int32_t bk_q[4];      ///< Q1.30 s: block sum of q(t) dt (the block's mean rotation).
    uint32_t bk_qt;       ///< UQ0.32 s: time summed in bk_q.
    const imuq_robust_params_q30_t *par; ///< The validated configuration (not owned).
    uint32_t rejected;    ///< Rejected samples (saturates).
    uint16_t flags;       ///< IMUQ_ROBUST_FLAG_* bits (0-10).
    uint16_t acc_n;       ///< Samples in the initial low-pass mean.
    uint16_t mag_n;       ///< Field samples in the growing memory (saturates).
    uint8_t ready;        ///< Init marker (1u after a successful init).
    uint8_t rl_ok;        ///< 1u once the R low-passes run (no padding: 320 bytes on 32 bits).
} imuq_robust_q30_t;

/// Validates cfg and derives the filter's parameters into *par. Ranges: the field comments
/// ("(0, x]" fields reject 0; the fields whose range starts at 0 accept it); dt_max_s_uq32 >= 1
/// and tau_acc >= 2.83 dt_max.
/// @return IMUQ_OK; IMUQ_ERR_NULL if par or cfg is NULL (a non-NULL par is marked invalid); IMUQ_ERR_CONFIG for a field out of
///         range, INT32 extremes included (*par is then marked invalid: init refuses it).
imuq_status_t imuq_robust_params_init_q30(imuq_robust_params_q30_t *par,
                                          const imuq_robust_config_q30_t *cfg);

/// imuq_robust_params_init_q30 of imuq_robust_default_config_q30, as a constant (flash); a unit
/// test checks the two agree field for field.
extern const imuq_robust_params_q30_t imuq_robust_default_params_q30;

/// Initialises self (identity, zero bias, counters zero) to run with par, which self keeps a
/// pointer to: par must stay valid and unchanged while self is used; filters may share one.
/// @return IMUQ_OK; IMUQ_ERR_NULL if self or par is NULL (a non-NULL self is left unusable); IMUQ_ERR_CONFIG if par did not come
///         from a successful imuq_robust_params_init_q30 (self left unusable: updates return
///         IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_robust_init_q30(imuq_robust_q30_t *self, const imuq_robust_params_q30_t *par);

/// Forgets orientation, bias, references, flags and counters; keeps the params.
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

/// Current estimate (Q1.30), sensor -> earth in cfg.earth, unit within a few LSB. Identity
/// (in every earth frame) for NULL, before init, and before the first sample that sets the
/// orientation.
imuq_quat_q30_t imuq_robust_get_quat_q30(const imuq_robust_q30_t *self);

/// Sets the orientation (Q1.30, sensor -> earth in cfg.earth; normalised here). The tilt
/// low-pass restarts at that orientation's gravity and the heading memory restarts; bias and
/// references are kept (as imuq_robust_set_quat_f32).
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_RANGE for |q|^2 <= 2^-40 (about
///         1e-12, the float bound; every int32 quadruple is otherwise accepted): state unchanged.
imuq_status_t imuq_robust_set_quat_q30(imuq_robust_q30_t *self, imuq_quat_q30_t q);

/// Euler ZYX angles (Q2.29 rad) of the estimate in cfg.earth (zero angles before the first
/// orientation-setting sample).
/// @return as imuq_quat_to_euler_q30; IMUQ_ERR_NULL for a NULL self (*out = zero angles) or a
///         NULL out.
imuq_status_t imuq_robust_get_euler_q30(const imuq_robust_q30_t *self, imuq_euler_q29_t *out);

/// Unit "up" vector (what the accelerometer reads at rest), Q1.30, sensor frame. (0, 0, 1) for
/// NULL or before init.
imuq_vec3_q30_t imuq_robust_get_gravity_q30(const imuq_robust_q30_t *self);

/// Linear acceleration acc - g_norm * up, in the sensor frame and in cfg.earth, all in one
/// Q15.16 unit (e.g. m/s^2 with g_norm = 9.80665 in Q15.16), as the Madgwick Q1.30 filter;
/// results saturate to the int32 range (INT32 extremes of acc and g_norm included). Either
/// output may be NULL.
/// @return IMUQ_OK; IMUQ_ERR_NULL (self NULL; outputs receive zero).
imuq_status_t imuq_robust_get_linear_accel_q30(const imuq_robust_q30_t *self, imuq_vec3_q16_t acc,
                                               imuq_q16_t g_norm, imuq_vec3_q16_t *sensor,
                                               imuq_vec3_q16_t *earth);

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
