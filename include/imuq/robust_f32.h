/// @file robust_f32.h
/// @brief imuq's robust orientation filter (6D and 9D), float32: gyro bias estimated at rest
///        and in motion (a Kalman filter fed by the tilt and heading corrections), low-passed
///        accelerometer in a quasi-inertial frame, tap gating, horizontal-only magnetic heading
///        with disturbance rejection and re-acceptance, gyro clipping recovery. Every gain,
///        threshold and hold is in continuous time (one configuration from 25 Hz to 1 kHz).
///
/// Conventions (conventions.h): quaternion components (w, x, y, z), Hamilton product; the
/// estimate q maps sensor to earth, v_E = q (0, v_S) q*, in the earth frame chosen in the
/// config (ENU, NED or NWU; internally ENU). Gyroscope in rad/s and accelerometer in m/s^2
/// (specific force, +9.81 along "up" at rest; the rest and tap thresholds are in m/s^2), both
/// in the sensor frame; magnetometer in any unit (its thresholds are relative); dt in seconds,
/// per call. Vectors are passed by value, so arguments may alias freely.
///
/// The estimate is composed as q = q_z(delta) (x) q_a (x) q_g: q_g integrates the bias-
/// corrected gyro; q_a turns the 0.1 Hz low-pass of the accelerometer, taken in the frame of
/// q_g, to "up"; delta rotates about the vertical towards magnetic north. Heading never
/// touches q_a, so a magnetic disturbance cannot tilt the estimate. Design, numerics and the
/// parameter table: docs/robust-filter.md.
///
/// State lives in a caller-owned imuq_robust_f32_t (no globals, no allocation; 300 bytes on a
/// 32-bit target). The configuration is validated once into an imuq_robust_params_f32_t
/// (imuq_robust_params_init_f32), which the filter reads and never writes: it may be const, in
/// flash, and shared by any number of filters (imuq_robust_default_params_f32 is the defaults'
/// one, 120 bytes of flash). Every function taking `self` requires a successful
/// imuq_robust_init_f32 first, and the params it was given must outlive the filter unchanged.
///
/// Bad-input contract (update_imu / update_marg), as for the Madgwick filter:
/// - NULL self: IMUQ_ERR_NULL, nothing happens.
/// - NaN or Inf in any input (gyro, acc, mag or dt): sample rejected, state unchanged except
///   the rejection counter and IMUQ_ROBUST_FLAG_REJECTED; returns IMUQ_ERR_NOT_FINITE.
/// - dt <= 0 or dt > cfg.dt_max_s, or a physically impossible magnitude (|gyro| >= 1000 rad/s,
///   |acc| >= 1e4 m/s^2, |mag| >= 1e12 in its unit): sample rejected as above; returns
///   IMUQ_ERR_RANGE.
///   A NaN or Inf anywhere in the same sample takes precedence (IMUQ_ERR_NOT_FINITE). A
///   subnormal dt > 0 is a valid (tiny) step.
/// - acceleration of (near) zero length, below 1e-3 m/s^2 (subnormal components included):
///   gyroscope-only integration for this sample (the low-pass holds),
///   IMUQ_ROBUST_FLAG_GYRO_ONLY set, returns IMUQ_OK.
/// - magnetometer of (near) zero length (|mag|^2 <= 1e-20, subnormal components included), or
///   within about 0.6 degrees of vertical (no horizontal component): IMU update for this
///   sample, IMUQ_ROBUST_FLAG_IMU_ONLY set, returns IMUQ_OK.
/// No input sequence produces a NaN or a non-unit quaternion.
///
/// Field references and heading start with a growing memory: gain max(2 / (n + 1), dt / tau)
/// over the n field samples so far, so a start in motion (tilt still converging) cannot freeze
/// a wrong dip reference (docs/robust-filter.md, "Start in motion"). A rejected field comes
/// back: a consistent candidate is accepted on evidence from time and rotation, and after
/// mag_reject_max_s of rejection the field is used with a reduced weight.
///
/// Cost and accuracy: the generated tables of docs/performance.md (make bench-target) and
/// docs/robust-filter.md (make accuracy, with the stress matrix beside VQF).
#ifndef IMUQ_ROBUST_F32_H
#define IMUQ_ROBUST_F32_H

#include <stdint.h>

#include "imuq/conventions.h"
#include "imuq/convert_f32.h"
#include "imuq/filter_common.h"
#include "imuq/quat_f32.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Filter configuration. Validated by imuq_robust_init_f32 (every field finite; ranges below).
/// Times are in seconds, rates in rad/s, accelerations in m/s^2. Every gain, threshold and hold
/// is defined in continuous time, so one configuration behaves the same from 25 Hz to 1 kHz.
typedef struct imuq_robust_config_f32 {
    float tau_acc_s;          ///< s, [0.05, 100]: accelerometer low-pass time constant; the
                              ///< 2nd-order Butterworth has f_c = sqrt(2) / (2 pi tau).
    float tau_heading_s;      ///< s, [0.05, 1000]: heading (magnetometer) time constant
                              ///< (from t = 2 tau on; before, the growing memory is faster).
    float rest_tau_s;         ///< s, [0.01, 10]: low-pass of gyro and acc for rest detection.
    float rest_min_s;         ///< s, [0, 100]: time the rest conditions must hold.
    float rest_gyr_rad_s;     ///< rad/s, > 0: max |gyro - its low-pass| at rest.
    float rest_acc_m_s2;      ///< m/s^2, > 0: max |acc - its low-pass| at rest.
    float rest_rate_rad_s;    ///< rad/s, > 0: max |low-passed gyro - bias| at rest.
    float bias_sigma_init_rad_s;   ///< rad/s, [0, 1]: bias uncertainty at start-up (and the
                                   ///< cap of its growth while nothing observes it).
    float bias_sigma_motion_rad_s; ///< rad/s, [0, 1]: bias uncertainty that continuous motion
                                   ///< updates (tilt correction) settle at; 0: no bias
                                   ///< estimation in motion.
    float bias_sigma_rest_rad_s;   ///< rad/s, [1e-6, 1]: bias uncertainty after a rest.
    float bias_forget_s;      ///< s, [1, 1e5]: time in which an unobserved bias may drift by
                              ///< bias_sigma_motion (random-walk intensity).
    float tau_bias_s;         ///< s, [0.01, 1000]: at rest the bias is the mean of the low-passed
                              ///< gyro since the rest began, then follows it with this time
                              ///< constant.
    float bias_max_rad_s;     ///< rad/s, [0, 1]: bias estimate clipped to this per axis (0: off).
    float bias_acc_m_s2;      ///< m/s^2, [0, 1000]: linear acceleration (deviation of the acc from
                              ///< its rest low-pass) at which a motion update counts half (0: off).
    float jerk_m_s3;          ///< m/s^3, [1, 1e9]: jerk |d acc / dt| above this is a tap or an
                              ///< impact (a derivative, not a sample difference).
    float jerk_hold_s;        ///< s, [0, 10]: low-pass input paused this long after a tap.
    float tau_mag_ref_s;      ///< s, [0.1, 10000]: learning of the field norm/dip references
                              ///< (from t = 2 tau on, or after 65535 field samples).
    float mag_norm_rel;       ///< 1, (0, 1]: relative norm deviation where the weight is 0.
    float mag_dip_rad;        ///< rad, (0, 1.5]: dip deviation where the weight is 0; also the
                              ///< largest disagreement between a candidate field's north and the
                              ///< heading estimate for the candidate to gather evidence.
    float mag_new_field_s;    ///< s, [0.1, 10000]: a rejected field that stays consistent with
                              ///< itself for this long is accepted as the new reference ...
    float mag_new_field_rad;  ///< rad, [0.01, 10000]: ... or as soon as the sensor has turned
                              ///< through this angle meanwhile (the two add up; a less steady
                              ///< candidate gathers evidence more slowly).
    float mag_reject_max_s;   ///< s, [0.1, 10000]: after this much continuous rejection the
                              ///< field is used again with a reduced weight (the heading is
                              ///< never frozen while a field is present).
    float mag_latency_s;      ///< s, [-0.1, 0.1]: magnetometer latency compensation
                              ///< m += tau (m x omega) (0: off; see docs).
    float gyro_range_rad_s;   ///< rad/s, [0, 1000]: gyro full scale (0: unknown). A sample
                              ///< with any axis at or beyond 98 % of it is flagged clipped.
    float clip_recover_s;     ///< s, [0, 100]: after clipping, the tilt follows the quiet
                              ///< accelerometer 10x faster for this long.
    float init_s;             ///< s, [0, 10]: initial alignment window (acc running mean;
                              ///< no heading bias update before its end). Only the first field
                              ///< sample is taken untested (there is no reference before it).
    float dt_max_s;           ///< s, (0, 10]: a sample with a larger dt is rejected.
    imuq_earth_frame_t earth; ///< Earth frame of every output and of set_quat.
} imuq_robust_config_f32_t;

/// Recommended defaults (docs/robust-filter.md has the table and the reasons).
extern const imuq_robust_config_f32_t imuq_robust_default_config_f32;

/// Flags word bits (imuq_robust_get_flags_f32): IMUQ_ROBUST_FLAG_* of filter_common.h
/// (INITIALISED, GYRO_ONLY, IMU_ONLY, REJECTED, AT_REST, BIAS_LEARNING, ACC_GATED,
/// MAG_REJECTED, MAG_NEW_FIELD, GYRO_CLIPPED, CLIP_RECOVERY: bits 0-10). All but INITIALISED
/// describe the last update.

/// Parameters derived from a validated config by imuq_robust_params_init_f32. Members private;
/// read-only to the filters that use it.
typedef struct imuq_robust_params_f32 {
    float half_wc;       ///< rad/s: w_c / 2 = sqrt(2) / (2 tau_acc).
    float inv_tau_rest;  ///< 1/s.
    float inv_tau_ref;   ///< 1/s.
    float inv_tau_head;  ///< 1/s.
    float rest_min_s;    ///< s.
    float rest_gyr_sq;   ///< (rad/s)^2.
    float rest_acc_sq;   ///< (m/s^2)^2.
    float rest_rate_sq;  ///< (rad/s)^2.
    float bias_p0;       ///< (rad/s)^2: initial / largest bias variance.
    float bias_q;        ///< (rad/s)^2 / s: random-walk intensity.
    float bias_r_motion; ///< (rad/s)^2 s: motion measurement noise density (0: off).
    float bias_r_head;   ///< (rad/s)^2 s: heading-correction measurement noise density.
    float bias_p_rest;   ///< (rad/s)^2: bias variance reached at rest.
    float tau_bias_s;    ///< s.
    float bias_max;      ///< rad/s.
    float inv_bias_acc_sq; ///< 1 / bias_acc_m_s2^2 (0: off).
    float jerk_m_s3;     ///< m/s^3.
    float jerk_hold_s;   ///< s.
    float inv_norm_rel;  ///< 1 / mag_norm_rel.
    float inv_dip;       ///< 1/rad.
    float inv_new_field_s;   ///< 1/s.
    float inv_new_field_rad; ///< 1/rad.
    float reject_max_s;  ///< s.
    float latency_s;     ///< s.
    float clip_rad_s;    ///< rad/s: clipping threshold (0: off).
    float clip_recover_s; ///< s.
    float init_s;        ///< s.
    float settle_s;      ///< s: init_s + 2 tau_acc: the tilt low-pass has settled.
    float dt_max_s;      ///< s.
    uint8_t earth;       ///< imuq_earth_frame_t of the outputs.
    uint8_t ready;       ///< 1u after a successful imuq_robust_params_init_f32.
    uint8_t reserved[2];
} imuq_robust_params_f32_t;

/// Filter state. Caller-owned; treat the members as private (use the functions below).
typedef struct imuq_robust_f32 {
    imuq_quat_f32_t qg; ///< Gyro strapdown quaternion.
    imuq_quat_f32_t qa; ///< Tilt correction (earth-frame rotation applied after qg).
    float delta;      ///< rad: heading correction about the vertical.
    float bias[3];    ///< rad/s: gyro bias estimate.
    float bias_p[6];  ///< (rad/s)^2: bias covariance, upper triangle 00 01 02 11 12 22.
    float gyr_lp[3];  ///< rad/s: rest-detection low-pass of the gyro.
    float acc_lp[3];  ///< m/s^2: rest-detection low-pass of the acc.
    float lp_y[3];    ///< m/s^2: acc low-pass output, quasi-inertial frame.
    float lp_p[3];    ///< m/s^2: acc low-pass rate state (h * dy/dt, h = dt/2).
    float lp_u[3];    ///< m/s^2: previous low-pass input (quasi-inertial acc; also the jerk).
    float theta_prev[3]; ///< rad: previous rotation vector (coning correction).
    float rl_y[6];    ///< Low-passed rows 0, 1 of R(qa qg) (bias measurement rows).
    float rl_p[6];    ///< Their rate states.
    float mag_norm;   ///< Field norm reference (mag unit).
    float mag_dip;    ///< rad: dip reference.
    float cand_norm;  ///< New-field candidate norm.
    float cand_dip;   ///< rad: new-field candidate dip.
    float rest_t;     ///< s: time the rest conditions have held (saturates at rest_min_s + tau_bias_s).
    float gate_t;     ///< s: remaining tap-gate time.
    float reject_t;   ///< s: continuous magnetic rejection time.
    float cand_t;     ///< Evidence for the candidate field, 0..1 (accepted at 1).
    float ref_e;      ///< Evidence for the reference field, 0..1.
    float clip_t;     ///< s: remaining clip-recovery time.
    float t;          ///< s: time since start-up (saturates at settle_s).
    float bk_t;       ///< s: time in the current bias-update block.
    float bk_w;       ///< s: block sum of the tilt-measurement weights.
    float bk_e[2];    ///< rad/s s: block sums of the weighted tilt innovations (earth x, y).
    float bk_hw;      ///< s: block sum of the heading-measurement weights.
    float bk_he;      ///< rad/s s: block sum of the weighted heading innovations.
    imuq_quat_f32_t bk_q; ///< s: block sum of q(t) dt (the block's mean rotation).
    float bk_qt;      ///< s: time summed in bk_q.
    const imuq_robust_params_f32_t *par; ///< The validated configuration (not owned).
    uint32_t flags;   ///< IMUQ_ROBUST_FLAG_* bits.
    uint32_t rejected; ///< Samples rejected since init/reset (saturates).
    uint16_t acc_n;   ///< Samples in the initial low-pass mean (saturates).
    uint16_t mag_n;   ///< Field samples in the growing memory (saturates at UINT16_MAX).
    uint8_t ready;    ///< Init marker (1u after a successful init).
    uint8_t rl_ok;    ///< 1u once the R low-passes run.
    uint8_t reserved[2];
} imuq_robust_f32_t;

/// Validates cfg and derives the filter's parameters into *par. The ranges are those of the
/// field comments; "> 0" fields need at least 1e-9 (a subnormal is rejected), and the fields
/// whose range starts at 0 accept 0 and subnormals.
/// @return IMUQ_OK; IMUQ_ERR_NULL if par or cfg is NULL (a non-NULL par is marked invalid); IMUQ_ERR_CONFIG if a field is out of
///         range or not finite (*par is then marked invalid: imuq_robust_init_f32 refuses it).
imuq_status_t imuq_robust_params_init_f32(imuq_robust_params_f32_t *par,
                                          const imuq_robust_config_f32_t *cfg);

/// imuq_robust_params_init_f32 of imuq_robust_default_config_f32, as a constant (flash); a unit
/// test checks the two agree bit for bit.
extern const imuq_robust_params_f32_t imuq_robust_default_params_f32;

/// Initialises self (identity, zero bias, counters zero) to run with par, which self keeps a
/// pointer to: par must stay valid and unchanged while self is used (a const or static object,
/// or one that outlives the filter); several filters may share one.
/// @return IMUQ_OK; IMUQ_ERR_NULL if self or par is NULL (a non-NULL self is left unusable); IMUQ_ERR_CONFIG if par did not come
///         from a successful imuq_robust_params_init_f32 (self is then left unusable: updates
///         return IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_robust_init_f32(imuq_robust_f32_t *self, const imuq_robust_params_f32_t *par);

/// Forgets orientation, bias, references, flags and counters; keeps the params.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT before a successful init.
imuq_status_t imuq_robust_reset_f32(imuq_robust_f32_t *self);

/// One IMU (6-axis) update: gyro rad/s, acc m/s^2, dt s. Heading is then free (gyro only).
/// Bad input: see the file comment. Cost: O(1), no trigonometric call for rates below about
/// 57 rad/s at 286 Hz (see docs/robust-filter.md for instruction counts).
/// @return IMUQ_OK (also for gyro-only samples); IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT;
///         IMUQ_ERR_NOT_FINITE or IMUQ_ERR_RANGE (sample rejected, state unchanged).
imuq_status_t imuq_robust_update_imu_f32(imuq_robust_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                         imuq_vec3_f32_t acc_m_s2, float dt_s);

/// One MARG (9-axis) update: gyro rad/s, acc m/s^2, mag any unit, dt s. A mag that is zero or
/// vertical falls back to the IMU update. Bad input: see the file comment.
/// @return as imuq_robust_update_imu_f32.
imuq_status_t imuq_robust_update_marg_f32(imuq_robust_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                          imuq_vec3_f32_t acc_m_s2, imuq_vec3_f32_t mag,
                                          float dt_s);

/// Current estimate, sensor -> earth in cfg.earth, unit. Identity (in every earth frame) for
/// NULL, before init, and before the first sample that sets the orientation.
imuq_quat_f32_t imuq_robust_get_quat_f32(const imuq_robust_f32_t *self);

/// Sets the orientation (sensor -> earth in cfg.earth; normalised here, so any finite non-zero
/// scale, subnormal to FLT_MAX, is accepted) and marks the filter initialised. The tilt
/// low-pass restarts at that orientation's gravity and the heading memory restarts, so the
/// estimate continues from q; bias and field references are kept.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_NOT_FINITE or
///         IMUQ_ERR_DEGENERATE for a non-finite or zero q (state unchanged).
imuq_status_t imuq_robust_set_quat_f32(imuq_robust_f32_t *self, imuq_quat_f32_t q);

/// Euler ZYX angles (rad) of the estimate in cfg.earth (zero angles before init).
/// @return IMUQ_OK; IMUQ_INFO_GIMBAL_LOCK (see imuq_quat_to_euler_f32); IMUQ_ERR_NULL for a
///         NULL self (*out = zero angles) or a NULL out.
imuq_status_t imuq_robust_get_euler_f32(const imuq_robust_f32_t *self, imuq_euler_f32_t *out);

/// Unit "up" vector (what the accelerometer reads at rest) in the sensor frame. (0,0,1) for NULL.
imuq_vec3_f32_t imuq_robust_get_gravity_f32(const imuq_robust_f32_t *self);

/// Gyro bias estimate, rad/s, sensor frame. Zero for NULL.
imuq_vec3_f32_t imuq_robust_get_bias_f32(const imuq_robust_f32_t *self);

/// Linear acceleration: acc minus the gravity reading g_norm * up expected from the estimate,
/// in the sensor frame (*sensor) and in cfg.earth (*earth); acc and g_norm in one unit (m/s^2
/// and 9.80665, or g and 1). Either output may be NULL. Components beyond +/-1e30 saturate
/// first, so the outputs are always finite. Before the first sample "up" is (0, 0, 1).
/// @return IMUQ_OK; IMUQ_ERR_NULL (self NULL); IMUQ_ERR_NOT_FINITE for non-finite acc or
///         g_norm (outputs receive zero).
imuq_status_t imuq_robust_get_linear_accel_f32(const imuq_robust_f32_t *self, imuq_vec3_f32_t acc,
                                               float g_norm, imuq_vec3_f32_t *sensor,
                                               imuq_vec3_f32_t *earth);

/// The flags word (IMUQ_ROBUST_FLAG_* bits); 0 for NULL.
uint32_t imuq_robust_get_flags_f32(const imuq_robust_f32_t *self);

/// Number of samples rejected since init or reset (saturates at UINT32_MAX); 0 for NULL.
uint32_t imuq_robust_get_rejected_f32(const imuq_robust_f32_t *self);

/// The filter's accelerometer low-pass on its own (one channel), for tests and reuse: a
/// 2nd-order Butterworth, f_c = sqrt(2) / (2 pi tau), by the bilinear transform with
/// prewarping (the same transfer function as the textbook biquad b0 = C^2/D, b1 = 2 b0,
/// b2 = b0, a1 = 2 (C^2 - 1)/D, a2 = (1 - sqrt(2) C + C^2)/D, C = tan(pi f_c dt),
/// D = 1 + sqrt(2) C + C^2), computed in an increment form that keeps float32 accurate at
/// f_c / f_s ~ 1e-4 (docs/robust-filter.md). Members private.
typedef struct imuq_robust_lp2_f32 {
    float y;   ///< Output.
    float lo;  ///< Rounding residue of y (error feedback).
    float p;   ///< (dt/2) dy/dt.
    float u;   ///< Previous input.
    float k_e; ///< C^2 / D.
    float k_p; ///< (2 sqrt(2) C + 2 C^2) / D.
} imuq_robust_lp2_f32_t;

/// Sets the gains for time constant tau_s and period dt_s and starts at rest at y0. Any
/// 0 < dt_s <= tau_s is accepted (a subnormal dt or a huge tau give gains that round to 0:
/// the output then holds y0).
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_FINITE; IMUQ_ERR_RANGE unless 0 < dt_s <= tau_s
///         and |y0| < 1e30 (on error the filter is zeroed and passes nothing: gains 0).
imuq_status_t imuq_robust_lp2_init_f32(imuq_robust_lp2_f32_t *lp, float tau_s, float dt_s,
                                       float y0);

/// One sample; returns the new output. A non-finite x, or |x| >= 1e30 (which could overflow the
/// state), is ignored (the output holds), so the output is always finite; NULL gives 0.
float imuq_robust_lp2_step_f32(imuq_robust_lp2_f32_t *lp, float x);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_ROBUST_F32_H */
