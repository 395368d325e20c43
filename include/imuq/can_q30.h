/// @file can_q30.h
/// @brief Integer entry point of the imuq CAN codec: fixed-point values in, frames out.
///
/// The same frames as imuq_can_encode (can.h, docs/can-protocol.md) from the fixed-point
/// types of fixed.h and quat_q30.h, with integer arithmetic only: an integer-only firmware
/// (the Madgwick or robust Q1.30 filter on a Cortex-M0) sends imuq frames with no float
/// helper linked (`make cross` links such a firmware and checks it). can.h is included for
/// its types only (frame, message, address); no float code is called.
///
/// Conversions, each rounded to nearest with ties away from zero (as the float encoder), and
/// saturated to +-32767 LSB:
/// - quaternion Q1.30 -> int16 at 2^-14: q >> 16;
/// - Euler Q2.29 rad -> int16 at 0.01 deg: a * (18000 / pi) / 2^29 (constant rounded to
///   32 bits: error below 1e-5 LSB before the rounding);
/// - rate Q6.25 rad/s -> int16 at 0.001 rad/s: g * 1000 / 2^25 (exact before the rounding);
/// - acceleration Q15.16 m/s^2 -> int16 at 0.01 m/s^2: a * 100 / 2^16 (exact before the
///   rounding).
/// For inputs whose exact scaled value is not within 1e-5 LSB of a rounding tie, the bytes
/// equal those of imuq_can_encode on the same values converted to float (test_can_q30).
///
/// Components (w, x, y, z), sensor -> earth; Euler ZYX; rate and acceleration in the sensor
/// frame; time in us. Pointer arguments must not alias.
#ifndef IMUQ_CAN_Q30_H
#define IMUQ_CAN_Q30_H

#include <stdint.h>

#include "imuq/can.h"
#include "imuq/fixed.h"
#include "imuq/quat_q30.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Values carried by the classic messages, in the fixed-point formats of the filters.
typedef struct imuq_can_values_q30 {
    imuq_quat_q30_t quat;        ///< orientation, sensor -> earth, Q1.30 (sent as given).
    imuq_euler_q29_t euler;      ///< Tait-Bryan ZYX, Q2.29 rad.
    imuq_vec3_q25_t gyr_rad_s;   ///< angular rate, Q6.25 rad/s, sensor frame.
    imuq_vec3_q16_t acc_m_s2;    ///< acceleration (specific force), Q15.16 m/s^2, sensor frame.
    uint32_t flags;              ///< filter flags word; STATUS carries the low 16 bits.
    uint32_t rejected_samples;   ///< samples the filter rejected (STATUS: saturates at 255).
    uint32_t errors;             ///< error count (STATUS: saturates at 255).
    uint32_t sample_count;       ///< samples processed (STATUS: modulo 65536).
} imuq_can_values_q30_t;

/// Encodes one classic message (QUAT, EULER, GYRO, ACCEL or STATUS) of node addr->node_id
/// into *out, byte for byte as imuq_can_encode: all 64 data bytes are written (bytes past
/// len are zero), counter is sent modulo 16 (ignored for QUAT), E2E CRC-8 as documented in
/// can.h. Saturation as imuq_can_encode: int16 signals beyond +-32767 LSB (quaternion
/// +-1.99994, Euler +-327.67 deg, rate +-32.767 rad/s, acceleration +-327.67 m/s^2) and
/// STATUS counts above 255 are sent at the limit. There is no non-finite input.
///
/// @return IMUQ_OK; IMUQ_INFO_SATURATED when a value was saturated (frame written);
///         IMUQ_ERR_NULL when addr, values or out is NULL (*out untouched);
///         IMUQ_ERR_RANGE for an invalid msg, IMUQ_CAN_MSG_FD_STATE (its payload is float32;
///         use imuq_can_encode), node_id > 15 or an identifier past 0x7FF / 0x1FFFFFFF
///         (*out untouched).
imuq_status_t imuq_can_encode_q30(const imuq_can_addr_t *addr, imuq_can_msg_t msg,
                                  uint8_t counter, const imuq_can_values_q30_t *values,
                                  imuq_can_frame_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CAN_Q30_H */
