/// @file align.h
/// @brief Sensor-to-body axis alignment: the 24 right-angle mountings (exact) and an arbitrary
///        mounting rotation (float32 and Q1.30), applied to gyro, accelerometer and magnetometer
///        in one call.
///
/// Conventions (conventions.h): a mounting maps sensor axes to body axes, v_B = R v_S. A
/// right-angle mounting is named by where the three sensor axes point in the body frame, in
/// the order sensor x, sensor y, sensor z: `+Y-X+Z` means sensor x points along body +Y,
/// sensor y along body -X and sensor z along body +Z (a 90 degree turn about z), so
/// v_B = (-v_S.y, v_S.x, v_S.z). Only the 24 proper rotations (det R = +1) exist here; a
/// mirrored chip (det -1) is a wiring error, not a mounting. An arbitrary mounting is a unit
/// quaternion q_BS (w, x, y, z; Hamilton) with v_B = q_BS (0, v_S) q_BS*.
///
/// Exactness: a right-angle alignment only permutes components and flips signs, so float
/// results are bit-exact (a NaN stays NaN, -0 and +0 swap with the sign) and integer counts
/// are exact: int16 counts widen to int32 so that -(-32768) = 32768 is representable; the
/// int32 variant negates with saturation (INT32_MIN becomes INT32_MAX, the only inexact case).
///
/// Bad input: an imuq_align_t outside [0, IMUQ_ALIGN_COUNT) is treated as the identity
/// (`+X+Y+Z`) by the by-value functions and rejected with IMUQ_ERR_RANGE by those returning a
/// status. NaN/Inf float components are moved like any other value (no status on the vector
/// functions); arguments are by value, so they may alias.
#ifndef IMUQ_ALIGN_H
#define IMUQ_ALIGN_H

#include <stdint.h>

#include "imuq/fixed.h"
#include "imuq/quat_f32.h"
#include "imuq/quat_q30.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Raw sensor counts as the chip delivers them (x, y, z).
typedef struct imuq_vec3_i16 {
    int16_t x;
    int16_t y;
    int16_t z;
} imuq_vec3_i16_t;

/// Counts after alignment, widened so that every aligned int16 value is exact.
typedef struct imuq_vec3_i32 {
    int32_t x;
    int32_t y;
    int32_t z;
} imuq_vec3_i32_t;

/// The 24 right-angle mountings, named by the body direction of sensor x, y, z
/// (`P` = +, `N` = -): IMUQ_ALIGN_PY_NX_PZ is `+Y-X+Z`. IMUQ_ALIGN_PX_PY_PZ (0) is identity.
typedef enum imuq_align {
    IMUQ_ALIGN_PX_PY_PZ = 0,
    IMUQ_ALIGN_PX_NY_NZ,
    IMUQ_ALIGN_NX_PY_NZ,
    IMUQ_ALIGN_NX_NY_PZ,
    IMUQ_ALIGN_PX_PZ_NY,
    IMUQ_ALIGN_PX_NZ_PY,
    IMUQ_ALIGN_NX_PZ_PY,
    IMUQ_ALIGN_NX_NZ_NY,
    IMUQ_ALIGN_PY_PX_NZ,
    IMUQ_ALIGN_PY_NX_PZ,
    IMUQ_ALIGN_NY_PX_PZ,
    IMUQ_ALIGN_NY_NX_NZ,
    IMUQ_ALIGN_PY_PZ_PX,
    IMUQ_ALIGN_PY_NZ_NX,
    IMUQ_ALIGN_NY_PZ_NX,
    IMUQ_ALIGN_NY_NZ_PX,
    IMUQ_ALIGN_PZ_PX_PY,
    IMUQ_ALIGN_PZ_NX_NY,
    IMUQ_ALIGN_NZ_PX_NY,
    IMUQ_ALIGN_NZ_NX_PY,
    IMUQ_ALIGN_PZ_PY_NX,
    IMUQ_ALIGN_PZ_NY_PX,
    IMUQ_ALIGN_NZ_PY_PX,
    IMUQ_ALIGN_NZ_NY_NX,
    IMUQ_ALIGN_COUNT ///< Number of mountings (24); not a mounting.
} imuq_align_t;

/// Name of a mounting ("+Y-X+Z"); "invalid" for a value outside the enum. Never NULL.
const char *imuq_align_name(imuq_align_t align);
/// Parses a name such as "+Y-X+Z" (case-insensitive x/y/z, signs required).
/// @return IMUQ_OK; IMUQ_ERR_NULL for a NULL argument (nothing written); IMUQ_ERR_RANGE for
///         a string that is not one of the 24 names (mirrored or repeated axes included),
///         *out = IMUQ_ALIGN_PX_PY_PZ.
imuq_status_t imuq_align_from_name(const char *name, imuq_align_t *out);
/// The mounting as a unit quaternion q_BS (exact components 0, +-1/2, +-sqrt(1/2), +-1,
/// canonical: w >= 0). An invalid value gives the identity.
imuq_quat_f32_t imuq_align_to_quat_f32(imuq_align_t align);
/// The mounting as a Q1.30 quaternion (the same exact components; sqrt(1/2) rounded).
imuq_quat_q30_t imuq_align_to_quat_q30(imuq_align_t align);

/// v_B = R v_S for a float vector: permutation and sign flips only (bit-exact).
imuq_vec3_f32_t imuq_align_vec3_f32(imuq_align_t align, imuq_vec3_f32_t v);
/// v_B = R v_S for raw int16 counts, widened to int32: exact for every input.
imuq_vec3_i32_t imuq_align_vec3_i16(imuq_align_t align, imuq_vec3_i16_t v);
/// v_B = R v_S for any int32 fixed-point vector (Q15.16, Q6.25, counts): exact except that a
/// negated INT32_MIN saturates to INT32_MAX.
imuq_vec3_i32_t imuq_align_vec3_i32(imuq_align_t align, imuq_vec3_i32_t v);

/// Applies one mounting to the three sensors of an IMU in place: v[0] gyro, v[1]
/// accelerometer, v[2] magnetometer (n = 2 for a 6-axis IMU, n = 3 with a magnetometer).
/// @return IMUQ_OK; IMUQ_ERR_NULL for v == NULL; IMUQ_ERR_RANGE for n outside [1, 3] or an
///         invalid align (v unchanged).
imuq_status_t imuq_align_imu_f32(imuq_align_t align, imuq_vec3_f32_t *v, unsigned n);
/// The same for raw counts: in[0..n-1] (int16) to out[0..n-1] (int32, exact).
/// @return IMUQ_OK; IMUQ_ERR_NULL for a NULL pointer; IMUQ_ERR_RANGE for n outside [1, 3] or
///         an invalid align (out unchanged). in and out must not overlap.
imuq_status_t imuq_align_imu_i16(imuq_align_t align, const imuq_vec3_i16_t *in,
                                 imuq_vec3_i32_t *out, unsigned n);

/// Arbitrary mounting rotation in float32: v[k] = q_BS (0, v[k]) q_BS* for k < n, in place,
/// q_BS normalised first (one normalisation for all n vectors), error within the core's
/// imuq_quat_rotate_f32 (1e-6 |v|).
/// @return IMUQ_OK; IMUQ_ERR_NULL for v == NULL; IMUQ_ERR_RANGE for n outside [1, 3];
///         IMUQ_ERR_NOT_FINITE / IMUQ_ERR_DEGENERATE for a NaN/Inf or zero q (v unchanged).
///         NaN/Inf in v propagate (IEEE) through the rotation.
imuq_status_t imuq_align_rotate_imu_f32(imuq_quat_f32_t q_bs, imuq_vec3_f32_t *v, unsigned n);
/// Arbitrary mounting rotation in fixed point: gyro Q6.25 rad/s, accelerometer and
/// magnetometer Q15.16 (any of the three may be NULL to skip it), q_BS in Q1.30 (normalised
/// inside imuq_quat_rotate_q30). Error within the core's Q1.30 rotate (<= 4 LSB per component),
/// components that leave int32 saturate. A zero q leaves the vectors unchanged.
/// @return IMUQ_OK (integers have no bad values; NULL pointers are skipped).
imuq_status_t imuq_align_rotate_imu_q30(imuq_quat_q30_t q_bs, imuq_vec3_q25_t *gyr,
                                        imuq_vec3_q16_t *acc, imuq_vec3_q16_t *mag);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_ALIGN_H */
