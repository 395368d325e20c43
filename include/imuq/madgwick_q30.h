/// @file madgwick_q30.h
/// @brief Madgwick's gradient-descent orientation filter (IMU and MARG), integer-only fixed
///        point: the same algorithm, contract and API shape as madgwick_f32.h.
///
/// Conventions (conventions.h): quaternion components (w, x, y, z), Hamilton product; the
/// estimate maps sensor to earth, v_E = q (0, v_S) q*, in the earth frame of the config.
/// The start-up modes (imuq_madgwick_start_t) and the flags bits (IMUQ_MADGWICK_FLAG_*) are
/// the shared ones of filter_common.h, the same as madgwick_f32.h (no float header involved).
///
/// Formats (fixed.h):
/// - state and output quaternion: Q1.30 (imuq_quat_q30_t), unit;
/// - gyroscope: Q6.25 rad/s (imuq_vec3_q25_t), or raw int16 counts times cfg.gyro_lsb_q37;
/// - accelerometer and magnetometer: any one int32 scale per vector (only the direction is
///   used): Q15.16 physical units (m/s^2, uT) or raw int16 sensor counts alike; each
///   component must stay within +/-2^30 (larger magnitudes are rejected as IMUQ_ERR_RANGE);
/// - dt: UQ0.32 seconds (imuq_dt_q32_t) or, in the _raw updates, microseconds (uint32);
/// - beta and zeta: Q6.25 (rad/s and rad/s^2); bias: Q6.25 rad/s.
/// The update uses 32-bit products of 16-bit-precision operands for the gradient (its
/// direction is all that matters) and exact 64-bit products for the integration of the
/// Q1.30 state, so its result stays within 0.1 degree of the float32 filter (test and
/// `make accuracy`). No division, no float, no table larger than 32 bytes.
///
/// Bad-input contract (the float filter's, with integer inputs): there is no NaN or Inf, so
/// "non-finite" does not arise; dt == 0 or dt > cfg.dt_max → rejected (IMUQ_ERR_RANGE,
/// state unchanged, counter incremented, IMUQ_MADGWICK_FLAG_REJECTED); a zero acceleration →
/// gyro-only integration (IMUQ_MADGWICK_FLAG_GYRO_ONLY); a zero magnetometer or one within
/// ~0.6 degree of the vertical → IMU update (IMUQ_MADGWICK_FLAG_IMU_ONLY). The quaternion
/// stays unit (| |q| - 1 | <= 8 LSB of Q1.30, measured <= 4.6) for every input sequence.
///
/// State lives in a caller-owned imuq_madgwick_q30_t; no globals, no allocation. Vectors are
/// passed by value; raw-count arrays are read only.
#ifndef IMUQ_MADGWICK_Q30_H
#define IMUQ_MADGWICK_Q30_H

#include <stdint.h>

#include "imuq/conventions.h"
#include "imuq/filter_common.h"
#include "imuq/fixed.h"
#include "imuq/quat_q30.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Fixed-point filter configuration. Validated by imuq_madgwick_init_q30.
typedef struct imuq_madgwick_config_q30 {
    imuq_rate_q25_t beta_rad_s_q25;    ///< rad/s, Q6.25, in [0, 16]: gradient-descent gain.
    imuq_ang_accel_q25_t zeta_rad_s2_q25; ///< rad/s^2, Q6.25, in [0, 16]: gyro-bias drift
                                          ///< gain (0 = off).
    imuq_dt_q32_t dt_max_s_uq32;       ///< s, UQ0.32, > 0: a sample with a larger dt is rejected.
    int32_t gyro_lsb_q37;     ///< rad/s per raw gyro count, times 2^37 (> 0; _raw updates only).
                              ///< Example: +/-2000 deg/s on 16 bits: 1.0653e-3 * 2^37 = 146410000.
    imuq_earth_frame_t earth; ///< Earth frame of every output and of set_quat.
    imuq_madgwick_start_t start; ///< Start-up behaviour (also after reset).
} imuq_madgwick_config_q30_t;

/// Recommended defaults, equal to imuq_madgwick_default_config_f32: beta 0.1 rad/s, zeta 0,
/// dt_max 0.5 s, gyro_lsb for +/-2000 deg/s on 16 bits, ENU, START_FIRST_SAMPLE.
extern const imuq_madgwick_config_q30_t imuq_madgwick_default_config_q30;

/// Filter state. Caller-owned; treat the members as private.
typedef struct imuq_madgwick_q30 {
    int32_t q[4];         ///< Estimate, sensor -> NWU internally, Q1.30, unit.
    int32_t bias[3];      ///< Gyro bias, Q6.25 rad/s.
    int32_t beta;         ///< Q6.25 rad/s.
    int32_t zeta;         ///< Q6.25 rad/s^2.
    uint32_t dt_max;      ///< UQ0.32 s.
    int32_t gyro_lsb_q37; ///< rad/s per count * 2^37.
    uint32_t flags;       ///< IMUQ_MADGWICK_FLAG_* bits.
    uint32_t rejected;    ///< Rejected samples since init/reset (saturates).
    uint8_t earth;        ///< imuq_earth_frame_t.
    uint8_t start;        ///< imuq_madgwick_start_t.
    uint8_t ready;        ///< Init marker.
    uint8_t reserved;
    /// Start-up from the first sample (set by init for START_FIRST_SAMPLE, else NULL): called
    /// through this pointer so that the update functions do not reference it and a firmware
    /// links the start-up code (CORDIC, Euler, normalisation) only through init.
    void (*startup)(struct imuq_madgwick_q30 *self, const int32_t *a15, const int32_t *m15,
                    uint8_t use_mag);
} imuq_madgwick_q30_t;

/// Validates cfg and initialises self (orientation per cfg->start, zero bias). beta = 0 and
/// zeta = 0 are valid (gyro only, no bias tracking); every dt_max > 0 up to UINT32_MAX
/// (~1 s) is valid.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_CONFIG for a field out of range: beta or zeta
///         negative or above 16 rad/s (INT32 extremes included), dt_max = 0, gyro_lsb_q37 <= 0,
///         an unknown earth or start (self is then unusable: updates return IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_madgwick_init_q30(imuq_madgwick_q30_t *self,
                                     const imuq_madgwick_config_q30_t *cfg);

/// Forgets orientation, bias, flags and counters and restarts as configured.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT.
imuq_status_t imuq_madgwick_reset_q30(imuq_madgwick_q30_t *self);

/// Sets the orientation (sensor -> earth in cfg.earth, Q1.30, normalised here) and marks the
/// filter initialised. Any non-zero scale is accepted, INT32_MIN / INT32_MAX components
/// included. @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_DEGENERATE for a zero
/// q (state unchanged).
imuq_status_t imuq_madgwick_set_quat_q30(imuq_madgwick_q30_t *self, imuq_quat_q30_t q);

/// One IMU update: gyro Q6.25 rad/s, acc any scale (see the file comment), dt UQ0.32 s.
/// Every gyro value is accepted (INT32_MIN / INT32_MAX included: the per-step half-angle is
/// limited to 0.25 rad, the quaternion stays unit).
/// @return IMUQ_OK (also for gyro-only samples); IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT;
///         IMUQ_ERR_RANGE (sample rejected, state unchanged except the counter and the flags:
///         dt == 0, dt > dt_max, or an acc/mag component beyond +/-2^30, INT32_MIN and
///         INT32_MAX included).
imuq_status_t imuq_madgwick_update_imu_q30(imuq_madgwick_q30_t *self, imuq_vec3_q25_t gyr,
                                           imuq_vec3_q16_t acc, imuq_dt_q32_t dt);

/// One MARG update: as update_imu plus the magnetometer (any scale). @return as update_imu.
imuq_status_t imuq_madgwick_update_marg_q30(imuq_madgwick_q30_t *self, imuq_vec3_q25_t gyr,
                                            imuq_vec3_q16_t acc, imuq_vec3_q16_t mag,
                                            imuq_dt_q32_t dt);

/// IMU update from raw int16 sensor counts (gyro scaled by cfg.gyro_lsb_q37) and dt in
/// microseconds (dt_us >= 1,000,000 is treated as 1 s, then checked against dt_max, so with
/// any dt_max below 1 s it is rejected; dt_us = 0 is rejected). Every int16 count is accepted
/// (INT16_MIN / INT16_MAX included). NULL self or arrays return IMUQ_ERR_NULL (nothing read).
/// @return as update_imu.
imuq_status_t imuq_madgwick_update_imu_raw_q30(imuq_madgwick_q30_t *self, const int16_t gyr[3],
                                               const int16_t acc[3], uint32_t dt_us);

/// MARG update from raw int16 counts and dt in microseconds. @return as update_imu.
imuq_status_t imuq_madgwick_update_marg_raw_q30(imuq_madgwick_q30_t *self, const int16_t gyr[3],
                                                const int16_t acc[3], const int16_t mag[3],
                                                uint32_t dt_us);

/// Residual of Madgwick's MARG objective at the current estimate, as
/// imuq_madgwick_get_residual_f32: |f| with f = (R^T (0,0,1) - acc/|acc|, R^T b - mag/|mag|),
/// b = (sqrt(h_x^2 + h_y^2), 0, h_z) from h = R mag/|mag|. acc and mag in any one Q15.16 scale
/// (directions only). *out in Q15.16, [0, 4.9]; 0 for an exact fit of noise-free data.
/// @return IMUQ_OK; IMUQ_ERR_NULL (self or out NULL); IMUQ_ERR_NOT_INIT; IMUQ_ERR_DEGENERATE
///         for a zero acc or mag (*out = 0 on every error).
imuq_status_t imuq_madgwick_get_residual_q30(const imuq_madgwick_q30_t *self, imuq_vec3_q16_t acc,
                                             imuq_vec3_q16_t mag, imuq_q16_t *out);

/// Current estimate, sensor -> earth in cfg.earth, Q1.30. Identity for NULL or uninitialised.
imuq_quat_q30_t imuq_madgwick_get_quat_q30(const imuq_madgwick_q30_t *self);

/// Euler ZYX angles (Q2.29 rad) of the estimate in cfg.earth.
/// @return as imuq_quat_to_euler_q30; IMUQ_ERR_NULL for a NULL self (*out = zero angles) or a
///         NULL out.
imuq_status_t imuq_madgwick_get_euler_q30(const imuq_madgwick_q30_t *self, imuq_euler_q29_t *out);

/// Unit "up" vector (Q1.30) in the sensor frame per the estimate. (0, 0, 1) for NULL.
imuq_vec3_q30_t imuq_madgwick_get_gravity_q30(const imuq_madgwick_q30_t *self);

/// Linear acceleration acc - g_norm * up, in the sensor frame and in cfg.earth, all in one
/// Q15.16 unit (e.g. m/s^2 with g_norm = 9.80665 in Q15.16); results saturate to the int32
/// range (INT32 extremes of acc and g_norm included). Either output may be NULL. @return IMUQ_OK; IMUQ_ERR_NULL (self NULL; outputs receive zero).
imuq_status_t imuq_madgwick_get_linear_accel_q30(const imuq_madgwick_q30_t *self,
                                                 imuq_vec3_q16_t acc, imuq_q16_t g_norm,
                                                 imuq_vec3_q16_t *sensor, imuq_vec3_q16_t *earth);

/// Gyro bias estimate, Q6.25 rad/s (zero while zeta == 0). Zero for NULL.
imuq_vec3_q25_t imuq_madgwick_get_bias_q30(const imuq_madgwick_q30_t *self);

/// The flags word (IMUQ_MADGWICK_FLAG_*); 0 for NULL.
uint32_t imuq_madgwick_get_flags_q30(const imuq_madgwick_q30_t *self);

/// Rejected samples since init or reset; 0 for NULL.
uint32_t imuq_madgwick_get_rejected_q30(const imuq_madgwick_q30_t *self);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_MADGWICK_Q30_H */
