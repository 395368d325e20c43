/// @file madgwick_f32.h
/// @brief Madgwick's gradient-descent orientation filter (IMU and MARG), float32.
///
/// Conventions (conventions.h): quaternion components (w, x, y, z), Hamilton product; the
/// estimate q maps sensor to earth, v_E = q (0, v_S) q*, in the earth frame chosen in the
/// config (ENU, NED or NWU). Gyroscope in rad/s in the sensor frame; accelerometer and
/// magnetometer in any unit (only their directions are used); dt in seconds, per call.
///
/// The algorithm is the one of S. Madgwick, "An efficient orientation filter for inertial
/// and inertial/magnetic sensor arrays" (2010), eqs. (25)-(34) and (42)-(48), with the
/// magnetic reference computed correctly, b_x = sqrt(h_x^2 + h_y^2), b_z = h_z (the widely
/// copied C code uses half of it). See docs/filter.md for the equations and the contract.
///
/// State lives in a caller-owned imuq_madgwick_f32_t (no globals, no allocation). Every
/// function taking `self` requires a successful imuq_madgwick_init_f32 first. Vectors are
/// passed by value, so arguments may alias freely.
///
/// Bad-input contract (update_imu / update_marg):
/// - NULL self: IMUQ_ERR_NULL, nothing happens.
/// - NaN or Inf in any input (gyro, acc, mag or dt): sample rejected, state unchanged except
///   the rejection counter and IMUQ_MADGWICK_FLAG_REJECTED; returns IMUQ_ERR_NOT_FINITE.
/// - dt <= 0 or dt > cfg.dt_max_s: sample rejected as above; returns IMUQ_ERR_RANGE. A
///   subnormal dt > 0 is a valid (tiny) step.
/// - finite but physically impossible magnitudes: acc or mag with |v|^2 >= 1e30 (components
///   beyond ~1e15 in the caller's unit), or a gyro so large that the step overflows: rejected
///   as above with IMUQ_ERR_RANGE.
/// - A NaN or Inf anywhere in the sample takes precedence over every RANGE case above (bad dt
///   included): IMUQ_ERR_NOT_FINITE.
/// - acceleration of zero length (or too small to normalise: |acc|^2 <= 1e-30, which includes
///   subnormal components): gyroscope-only integration for this sample,
///   IMUQ_MADGWICK_FLAG_GYRO_ONLY set, returns IMUQ_OK (before start-up nothing is integrated).
/// - magnetometer of zero length (|mag|^2 <= 1e-30, subnormal components included), or within
///   about 0.6 degrees of the vertical of the current estimate (no horizontal component): IMU
///   update for this sample,
///   IMUQ_MADGWICK_FLAG_IMU_ONLY set, returns IMUQ_OK.
/// No input sequence produces a NaN or a non-unit quaternion.
#ifndef IMUQ_MADGWICK_F32_H
#define IMUQ_MADGWICK_F32_H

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

/// Start-up modes: imuq_madgwick_start_t (IMUQ_MADGWICK_START_FIRST_SAMPLE, _IDENTITY) of
/// filter_common.h.
/// To start from a known orientation, call imuq_madgwick_set_quat_f32 after init.

/// Filter configuration. Validated by imuq_madgwick_init_f32.
typedef struct imuq_madgwick_config_f32 {
    float beta;      ///< rad/s, [0, 1e6]: gradient-descent gain (Madgwick's beta; 0 = gyro only).
    float zeta;      ///< rad/s^2, [0, 1e6]: gyro-bias drift gain (Madgwick's zeta; 0 = off).
    float dt_max_s;  ///< s, in (0, 10]: a sample with a larger dt is rejected.
    imuq_earth_frame_t earth;    ///< Earth frame of every output and of set_quat.
    imuq_madgwick_start_t start; ///< Start-up behaviour (also after reset).
} imuq_madgwick_config_f32_t;

/// Recommended defaults: beta 0.1 rad/s, zeta 0 (bias compensation off), dt_max_s 0.5 s,
/// ENU, START_FIRST_SAMPLE. beta 0.04-0.15 suits MEMS IMUs at 100-1000 Hz (higher converges
/// faster and follows accelerometer noise more); zeta ~0.002-0.02 rad/s^2 when the gyro bias
/// drifts (see docs/filter.md).
extern const imuq_madgwick_config_f32_t imuq_madgwick_default_config_f32;

/// Flags word bits (imuq_madgwick_get_flags_f32): IMUQ_MADGWICK_FLAG_INITIALISED, _GYRO_ONLY,
/// _IMU_ONLY, _REJECTED of filter_common.h (bits 0-3). All but INITIALISED describe the last
/// update call.

/// Filter state. Caller-owned; treat the members as private (use the functions below).
typedef struct imuq_madgwick_f32 {
    float q[4];      ///< Estimate, sensor -> NWU internally (w, x, y, z), unit.
    float bias[3];   ///< Gyro bias estimate, rad/s, sensor frame.
    float beta;      ///< rad/s.
    float zeta;      ///< rad/s^2.
    float dt_max_s;  ///< s.
    uint32_t flags;  ///< IMUQ_MADGWICK_FLAG_* bits.
    uint32_t rejected; ///< Number of rejected samples since init/reset (saturates).
    uint8_t earth;   ///< imuq_earth_frame_t.
    uint8_t start;   ///< imuq_madgwick_start_t.
    uint8_t ready;   ///< Init marker: 1u after a successful init.
    uint8_t reserved;
    /// Start-up from the first sample (set by init for START_FIRST_SAMPLE, else NULL): called
    /// through this pointer so that the update functions do not reference it and a firmware
    /// links the start-up code only through init.
    void (*startup)(struct imuq_madgwick_f32 *self, const float am[6], uint8_t use_mag);
} imuq_madgwick_f32_t;

/// Validates cfg and initialises self (orientation per cfg->start, zero bias, counters zero).
/// Subnormal beta or zeta are valid (they act as zero); dt_max_s = 0 is not.
/// @return IMUQ_OK; IMUQ_ERR_NULL if self or cfg is NULL; IMUQ_ERR_CONFIG if a field is out of
///         range or not finite (self is then left unusable: updates return IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_madgwick_init_f32(imuq_madgwick_f32_t *self,
                                     const imuq_madgwick_config_f32_t *cfg);

/// Forgets orientation, bias, flags and counters and restarts as configured (cfg.start).
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT before a successful init.
imuq_status_t imuq_madgwick_reset_f32(imuq_madgwick_f32_t *self);

/// Sets the orientation (sensor -> earth in cfg.earth; normalised here, so any finite non-zero
/// scale, subnormal to FLT_MAX, is accepted) and marks the filter initialised. Bias is kept.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_NOT_FINITE or
///         IMUQ_ERR_DEGENERATE for a non-finite or zero q (state unchanged).
imuq_status_t imuq_madgwick_set_quat_f32(imuq_madgwick_f32_t *self, imuq_quat_f32_t q);

/// One IMU (6-axis) update: gyro rad/s, acc any unit, dt s. Bad input: see the file comment.
/// Cost: O(1), one square root per normalisation (no divisions besides 1/sqrt).
/// @return IMUQ_OK (also for gyro-only samples); IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT;
///         IMUQ_ERR_NOT_FINITE (NaN/Inf input) or IMUQ_ERR_RANGE (bad dt or an impossibly
///         large finite input): sample rejected, state unchanged.
imuq_status_t imuq_madgwick_update_imu_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                           imuq_vec3_f32_t acc, float dt_s);

/// One MARG (9-axis) update: gyro rad/s, acc and mag any unit, dt s. A mag that is zero or
/// parallel to acc falls back to the IMU update. Bad input: see the file comment.
/// @return as imuq_madgwick_update_imu_f32.
imuq_status_t imuq_madgwick_update_marg_f32(imuq_madgwick_f32_t *self, imuq_vec3_f32_t gyr_rad_s,
                                            imuq_vec3_f32_t acc, imuq_vec3_f32_t mag, float dt_s);

/// Current estimate, sensor -> earth in cfg.earth, unit, w >= 0 not guaranteed.
/// Identity when self is NULL or not initialised.
imuq_quat_f32_t imuq_madgwick_get_quat_f32(const imuq_madgwick_f32_t *self);

/// Euler ZYX angles (rad) of the estimate in cfg.earth (zero angles before init).
/// @return IMUQ_OK; IMUQ_INFO_GIMBAL_LOCK (see imuq_quat_to_euler_f32); IMUQ_ERR_NULL for a
///         NULL self (*out = zero angles) or a NULL out.
imuq_status_t imuq_madgwick_get_euler_f32(const imuq_madgwick_f32_t *self, imuq_euler_f32_t *out);

/// Unit vector of "up" (the direction the accelerometer reads at rest, opposite to the
/// gravitational acceleration) in the sensor frame, per the estimate. (0,0,1) for NULL.
imuq_vec3_f32_t imuq_madgwick_get_gravity_f32(const imuq_madgwick_f32_t *self);

/// Linear acceleration: acc minus the gravity reading g_norm * up expected from the estimate,
/// in the sensor frame (*sensor) and in cfg.earth (*earth). acc and g_norm in the same unit
/// (e.g. m/s^2 and 9.80665, or g and 1). Either output pointer may be NULL. Finite components
/// of acc and a g_norm beyond +/-1e30 saturate to +/-1e30 first, so the outputs are always
/// finite (the float analogue of the fixed-point filter's saturation).
/// @return IMUQ_OK; IMUQ_ERR_NULL (self NULL); IMUQ_ERR_NOT_FINITE for non-finite acc or
///         g_norm (outputs receive zero).
imuq_status_t imuq_madgwick_get_linear_accel_f32(const imuq_madgwick_f32_t *self,
                                                 imuq_vec3_f32_t acc, float g_norm,
                                                 imuq_vec3_f32_t *sensor, imuq_vec3_f32_t *earth);

/// Residual of Madgwick's MARG objective at the current estimate: |f| with
/// f = (R^T (0,0,1) - acc/|acc|, R^T b - mag/|mag|), b = (sqrt(h_x^2 + h_y^2), 0, h_z) the
/// reference computed from h = R mag/|mag| (the filter's own formulas). Zero (to rounding) when
/// the estimate is the exact orientation of noise-free data; with the halved reference of the
/// classic C code it would be ~0.5. A diagnostic: how well the measurements fit the estimate.
/// @return IMUQ_OK; IMUQ_ERR_NULL (self or out NULL); IMUQ_ERR_NOT_FINITE; IMUQ_ERR_DEGENERATE
///         for a zero acc or mag (*out = 0 on error).
imuq_status_t imuq_madgwick_get_residual_f32(const imuq_madgwick_f32_t *self, imuq_vec3_f32_t acc,
                                         imuq_vec3_f32_t mag, float *out);

/// Gyro bias estimate, rad/s, sensor frame (zero while zeta == 0). Zero for NULL or before init.
imuq_vec3_f32_t imuq_madgwick_get_bias_f32(const imuq_madgwick_f32_t *self);

/// The flags word (IMUQ_MADGWICK_FLAG_* bits); 0 for NULL.
uint32_t imuq_madgwick_get_flags_f32(const imuq_madgwick_f32_t *self);

/// Number of samples rejected since init or reset (saturates at UINT32_MAX); 0 for NULL.
uint32_t imuq_madgwick_get_rejected_f32(const imuq_madgwick_f32_t *self);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_MADGWICK_F32_H */
