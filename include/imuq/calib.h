/// @file calib.h
/// @brief Sensor models from raw counts to physical units, the magnetometer hard/soft-iron
///        model, and the offline calibrations: accelerometer six-position and gyro offset.
///
/// Inertial model (per sensor): v = M diag(s) (u - b), u the aligned raw counts
/// (imuq_vec3_i32_t from align.h), b the offset in counts, s the sensitivity per axis in
/// output units per count, M the cross-axis / misalignment matrix (3x3 row-major, identity
/// for an ideal chip). Raw saturation: a count with |u| >= sat_counts (the chip's full scale;
/// 32767 for a 16-bit chip, so both -32768 and +32767 count, before and after alignment) is
/// reported per axis (bit 0 x, bit 1 y, bit 2 z) and by IMUQ_INFO_SATURATED, with the value
/// still computed, so the filter's clipping handling can use the flag.
///
/// Magnetometer model: m = W^-1 (u - V), V the hard-iron offset, W^-1 the inverse soft-iron
/// matrix (symmetric, 3x3 row-major), both in the input unit (uT in imuq's tools). The
/// online calibrator (magcal.h) produces it; a fixed model is applied the same way.
///
/// Fixed point: the inertial model becomes imuq_calib_q30_t (gain matrix as a Q1.30 mantissa
/// with a power-of-two exponent, offset in Q23.8 counts) and writes straight into the
/// formats the fixed filters take: Q6.25 rad/s (gyro, imuq_calib_apply_q25) or Q15.16
/// (accelerometer m/s^2 and magnetometer, imuq_calib_apply_q16). The magnetometer model
/// becomes imuq_mag_model_q30_t (Q15.16 offset, Q1.30 matrix). Conversions from float run
/// once at start-up (calib_conv.c, float); the apply functions are integer-only.
///
/// Pointers: models are read through const pointers and never modified; outputs must not
/// alias models. Vectors are by value.
#ifndef IMUQ_CALIB_H
#define IMUQ_CALIB_H

#include <stdint.h>

#include "imuq/align.h"
#include "imuq/fixed.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Saturation bits of imuq_calib_apply_*: one per axis.
#define IMUQ_CALIB_SAT_X ((uint8_t)1u)
#define IMUQ_CALIB_SAT_Y ((uint8_t)2u)
#define IMUQ_CALIB_SAT_Z ((uint8_t)4u)
/// Counts are clamped to +-IMUQ_CALIB_COUNTS_MAX before the fixed-point model (2^20: any
/// real ADC fits, and the int64 sum of three products cannot overflow).
#define IMUQ_CALIB_COUNTS_MAX ((int32_t)1048576)

/// Inertial sensor model v = M diag(s) (u - b) in float32.
typedef struct imuq_calib_f32 {
    imuq_vec3_f32_t offset_counts; ///< b, counts.
    imuq_vec3_f32_t scale;         ///< s, output units per count (e.g. rad/s per LSB).
    float misalign[9];             ///< M, row-major, dimensionless (identity: ideal chip).
    int32_t sat_counts;            ///< |u| >= sat_counts flags saturation; 0 disables.
} imuq_calib_f32_t;

/// The same model in fixed point: v = G (u - b), G = gain_q30 * 2^(gain_exp - 30) in output
/// units per count, b = offset_counts_q8 / 256 counts.
typedef struct imuq_calib_q30 {
    int32_t offset_counts_q8[3]; ///< b, counts in Q23.8, |b| <= IMUQ_CALIB_COUNTS_MAX.
    imuq_q30_t gain_q30[9];      ///< M diag(s) mantissa, Q1.30, row-major.
    int8_t gain_exp;             ///< Power-of-two exponent of the gain, [-60, 20].
    int32_t sat_counts;          ///< As in imuq_calib_f32_t.
} imuq_calib_q30_t;

/// Magnetometer model m = W^-1 (u - V) in float32.
typedef struct imuq_mag_model_f32 {
    imuq_vec3_f32_t hard_iron; ///< V, input unit (uT).
    float soft_inv[9];         ///< W^-1, row-major, symmetric; identity when there is none.
    float field;               ///< Fitted field strength |m|, input unit (information).
} imuq_mag_model_f32_t;

/// Magnetometer model in fixed point (Q15.16 in and out).
typedef struct imuq_mag_model_q30 {
    imuq_vec3_q16_t hard_iron_q16; ///< V, Q15.16 input unit.
    imuq_q30_t soft_inv_q30[9];    ///< W^-1, Q1.30 (entries in [-2, 2)).
} imuq_mag_model_q30_t;

/// An ideal chip: offset 0, every axis scale_per_count, M = identity, full scale sat_counts.
/// @return IMUQ_OK; IMUQ_ERR_NULL (nothing written); IMUQ_ERR_RANGE for a scale that is not
///         finite or is zero, or sat_counts < 0 (*out written with scale 1).
imuq_status_t imuq_calib_init_f32(imuq_calib_f32_t *out, float scale_per_count, int32_t sat_counts);

/// v = M diag(s) (u - b) for aligned counts u. Saturation bits go to *sat (may be NULL).
/// A model holding NaN/Inf gives non-finite v: check models once with imuq_calib_check_f32.
/// @return IMUQ_OK; IMUQ_INFO_SATURATED when an axis is at full scale (v computed, bits set);
///         IMUQ_ERR_NULL for a NULL model or out (nothing written).
imuq_status_t imuq_calib_apply_f32(const imuq_calib_f32_t *model, imuq_vec3_i32_t u,
                                   imuq_vec3_f32_t *out, uint8_t *sat);
/// The same model applied to counts already held as floats (a recording, a host tool): no
/// saturation check. @return IMUQ_OK; IMUQ_ERR_NOT_FINITE for a NaN/Inf u (out = 0);
///         IMUQ_ERR_NULL for a NULL model or out.
imuq_status_t imuq_calib_apply_vec3_f32(const imuq_calib_f32_t *model, imuq_vec3_f32_t u,
                                        imuq_vec3_f32_t *out);
/// Checks a model: every field finite, no zero scale, sat_counts >= 0.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_FINITE; IMUQ_ERR_RANGE.
imuq_status_t imuq_calib_check_f32(const imuq_calib_f32_t *model);

/// Converts a float model to fixed point (start-up, uses float). The gain is scaled so its
/// largest entry lies in [0.5, 1) of Q1.30 (30 significant bits).
/// @return IMUQ_OK; IMUQ_ERR_NULL; the result of imuq_calib_check_f32; IMUQ_ERR_RANGE for an
///         offset beyond IMUQ_CALIB_COUNTS_MAX or a gain outside 2^-60 .. 2^20 (out = zero
///         gain, which gives v = 0).
imuq_status_t imuq_calib_to_q30(const imuq_calib_f32_t *model, imuq_calib_q30_t *out);
/// Gyro counts to Q6.25 rad/s (model gain in rad/s per count): integer only, rounded to
/// nearest, saturating at the int32 limits (+-64 rad/s); counts clamped to
/// +-IMUQ_CALIB_COUNTS_MAX. @return as imuq_calib_apply_f32.
imuq_status_t imuq_calib_apply_q25(const imuq_calib_q30_t *model, imuq_vec3_i32_t u,
                                   imuq_vec3_q25_t *out, uint8_t *sat);
/// Accelerometer (m/s^2) or magnetometer counts to Q15.16, as imuq_calib_apply_q25.
imuq_status_t imuq_calib_apply_q16(const imuq_calib_q30_t *model, imuq_vec3_i32_t u,
                                   imuq_vec3_q16_t *out, uint8_t *sat);

/// The identity magnetometer model (no hard or soft iron, field 0 = unknown).
void imuq_mag_model_identity_f32(imuq_mag_model_f32_t *out);
/// m = W^-1 (u - V). @return IMUQ_OK; IMUQ_ERR_NOT_FINITE for a NaN/Inf u (out = 0: the
///         robust filters treat a zero field as "no magnetometer"); IMUQ_ERR_NULL.
imuq_status_t imuq_mag_model_apply_f32(const imuq_mag_model_f32_t *model, imuq_vec3_f32_t u,
                                       imuq_vec3_f32_t *out);
/// Converts to fixed point. @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_FINITE for a
///         non-finite model; IMUQ_ERR_RANGE for a W^-1 entry outside [-2, 2) or an offset
///         outside Q15.16 (out = identity).
imuq_status_t imuq_mag_model_to_q30(const imuq_mag_model_f32_t *model, imuq_mag_model_q30_t *out);
/// m = W^-1 (u - V) in Q15.16, integer only: u - V saturates to int32, products in int64,
/// rounded to nearest, the result saturates to the int32 limits. Every input value accepted.
/// @return IMUQ_OK; IMUQ_ERR_NULL.
imuq_status_t imuq_mag_model_apply_q30(const imuq_mag_model_q30_t *model, imuq_vec3_q16_t u,
                                       imuq_vec3_q16_t *out);

/// Accelerometer calibration from rest windows: acc_mean[k] is the mean accelerometer
/// reading (counts, or units of a nominal model) of window k, held still in n different
/// orientations; every true vector has length gravity. Fits |M diag(s) (u - b)| = gravity:
/// with 6 to 8 windows offset and scale (diagonal M = I, the classic six-position test: +-x,
/// +-y, +-z up), with 9 or more also the cross-axis terms (M symmetric with unit diagonal;
/// the rotation part of M is not observable from gravity alone). sat_counts of *out is 0.
/// Cost: one 9x9 normal-equation solve, a few thousand flops.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_RANGE for n < 6 or gravity not finite > 0;
///         IMUQ_ERR_NOT_FINITE if a mean holds NaN/Inf; IMUQ_ERR_DEGENERATE for orientations
///         that do not determine the model (fewer than 6 distinct directions, all in one
///         plane, a non-ellipsoid fit). On error *out is the identity model with scale 1.
imuq_status_t imuq_calib_acc_fit_f32(const imuq_vec3_f32_t *acc_mean, unsigned n, float gravity,
                                     imuq_calib_f32_t *out);
/// Gyro offset: the mean of the rest-window gyro means gyr_mean[0..n-1] (one window is
/// enough), in their unit. @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_RANGE for n == 0;
///         IMUQ_ERR_NOT_FINITE if a mean holds NaN/Inf (out = 0).
imuq_status_t imuq_calib_gyro_offset_f32(const imuq_vec3_f32_t *gyr_mean, unsigned n,
                                         imuq_vec3_f32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CALIB_H */
