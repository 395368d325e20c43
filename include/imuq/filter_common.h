/// @file filter_common.h
/// @brief What every orientation filter shares, float and fixed point alike: the flags-word
/// bits, the start-up modes and the check of the earth-frame enum.
///
/// Bottom layer: includes only conventions.h and <stdint.h>, so a fixed-point filter header
/// needs no float header (and the other way round). Each bit and each mode is defined here
/// once; the per-filter names (IMUQ_MADGWICK_FLAG_*, IMUQ_ROBUST_FLAG_*,
/// IMUQ_MADGWICK_START_*) are spellings of these values, kept so that code written against one
/// filter reads naturally.
///
/// Conventions (conventions.h): the filters estimate q mapping sensor to earth,
/// v_E = q (0, v_S) q*, components (w, x, y, z), Hamilton product, in the earth frame of their
/// config (imuq_earth_frame_t).
#ifndef IMUQ_FILTER_COMMON_H
#define IMUQ_FILTER_COMMON_H

#include <stdint.h>

#include "imuq/conventions.h"

#ifdef __cplusplus
extern "C" {
#endif

/// @name Flags-word bits (get_flags of every filter). All but INITIALISED describe the last
/// update call. Bits 0-3 mean the same in every filter; bits 4-8 are set by the robust
/// filters only.
/// @{
#define IMUQ_FILTER_FLAG_INITIALISED ((uint32_t)1u << 0) ///< An orientation has been set (start-up done).
#define IMUQ_FILTER_FLAG_GYRO_ONLY ((uint32_t)1u << 1)   ///< Last sample: acc unusable, gyro integration only.
#define IMUQ_FILTER_FLAG_IMU_ONLY ((uint32_t)1u << 2)    ///< Last MARG call: mag unusable, IMU update.
#define IMUQ_FILTER_FLAG_REJECTED ((uint32_t)1u << 3)    ///< Last sample rejected (non-finite or bad dt).
#define IMUQ_FILTER_FLAG_AT_REST ((uint32_t)1u << 4)     ///< Rest detected (robust).
#define IMUQ_FILTER_FLAG_BIAS_LEARNING ((uint32_t)1u << 5) ///< Bias estimate updated by this sample (robust).
#define IMUQ_FILTER_FLAG_ACC_GATED ((uint32_t)1u << 6)   ///< Jerk gate active: low-pass input paused (robust).
#define IMUQ_FILTER_FLAG_MAG_REJECTED ((uint32_t)1u << 7) ///< Field disturbed: heading weight zero (robust).
#define IMUQ_FILTER_FLAG_MAG_NEW_FIELD ((uint32_t)1u << 8) ///< This sample accepted a new field reference (robust).
#define IMUQ_FILTER_FLAG_GYRO_CLIPPED ((uint32_t)1u << 9) ///< A gyro axis at >= 98 % of the configured range (robust).
#define IMUQ_FILTER_FLAG_CLIP_RECOVERY ((uint32_t)1u << 10) ///< Fast tilt recovery after clipping (robust).
/// @}

/// @name The same bits under each filter's name.
/// @{
#define IMUQ_MADGWICK_FLAG_INITIALISED IMUQ_FILTER_FLAG_INITIALISED
#define IMUQ_MADGWICK_FLAG_GYRO_ONLY IMUQ_FILTER_FLAG_GYRO_ONLY
#define IMUQ_MADGWICK_FLAG_IMU_ONLY IMUQ_FILTER_FLAG_IMU_ONLY
#define IMUQ_MADGWICK_FLAG_REJECTED IMUQ_FILTER_FLAG_REJECTED
#define IMUQ_ROBUST_FLAG_INITIALISED IMUQ_FILTER_FLAG_INITIALISED
#define IMUQ_ROBUST_FLAG_GYRO_ONLY IMUQ_FILTER_FLAG_GYRO_ONLY
#define IMUQ_ROBUST_FLAG_IMU_ONLY IMUQ_FILTER_FLAG_IMU_ONLY
#define IMUQ_ROBUST_FLAG_REJECTED IMUQ_FILTER_FLAG_REJECTED
#define IMUQ_ROBUST_FLAG_AT_REST IMUQ_FILTER_FLAG_AT_REST
#define IMUQ_ROBUST_FLAG_BIAS_LEARNING IMUQ_FILTER_FLAG_BIAS_LEARNING
#define IMUQ_ROBUST_FLAG_ACC_GATED IMUQ_FILTER_FLAG_ACC_GATED
#define IMUQ_ROBUST_FLAG_MAG_REJECTED IMUQ_FILTER_FLAG_MAG_REJECTED
#define IMUQ_ROBUST_FLAG_MAG_NEW_FIELD IMUQ_FILTER_FLAG_MAG_NEW_FIELD
#define IMUQ_ROBUST_FLAG_GYRO_CLIPPED IMUQ_FILTER_FLAG_GYRO_CLIPPED
#define IMUQ_ROBUST_FLAG_CLIP_RECOVERY IMUQ_FILTER_FLAG_CLIP_RECOVERY
/// @}

/// How a filter obtains its first orientation (also after reset).
typedef enum imuq_filter_start {
    /// The first valid sample sets the orientation directly: tilt from the accelerometer and,
    /// in a MARG update with a usable magnetometer, heading from the magnetometer (so there is
    /// no slow convergence from the identity). Until then the filter reports the identity and
    /// IMUQ_FILTER_FLAG_INITIALISED is clear.
    IMUQ_FILTER_START_FIRST_SAMPLE = 0,
    /// Start at the identity and converge from there (Madgwick's original behaviour).
    IMUQ_FILTER_START_IDENTITY = 1
} imuq_filter_start_t;

/// The Madgwick filters' name for the start modes (same type, same values).
typedef imuq_filter_start_t imuq_madgwick_start_t;
#define IMUQ_MADGWICK_START_FIRST_SAMPLE IMUQ_FILTER_START_FIRST_SAMPLE
#define IMUQ_MADGWICK_START_IDENTITY IMUQ_FILTER_START_IDENTITY

/// 1 when e is one of IMUQ_EARTH_ENU, IMUQ_EARTH_NED, IMUQ_EARTH_NWU, else 0 (a filter's init
/// rejects any other value). Takes an int so that a value outside the enum's range (a corrupt
/// config) is checked as it is.
static inline int imuq_filter_earth_valid(int e)
{
    return (e == (int)IMUQ_EARTH_ENU) || (e == (int)IMUQ_EARTH_NED) ||
           (e == (int)IMUQ_EARTH_NWU);
}

/// 1 when s is one of the imuq_filter_start_t values, else 0.
static inline int imuq_filter_start_valid(int s)
{
    return (s == (int)IMUQ_FILTER_START_FIRST_SAMPLE) || (s == (int)IMUQ_FILTER_START_IDENTITY);
}

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_FILTER_COMMON_H */
