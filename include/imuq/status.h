/// @file status.h
/// @brief The one status type returned by every imuq function that can fail.
///
/// `IMUQ_OK` is zero, errors are negative, and positive values are informational results
/// that still carry a valid output (for example an Euler conversion at gimbal lock). The one
/// rule: `status < 0` means the call failed (at most a documented fallback was written); a
/// result that is valid and complete is never negative, so callers need no list of "errors
/// that are not failures".
#ifndef IMUQ_STATUS_H
#define IMUQ_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/// Result of an imuq call. Test with `status < 0` for failure.
typedef enum imuq_status {
    IMUQ_OK = 0,                ///< Success.
    IMUQ_INFO_GIMBAL_LOCK = 1,  ///< Success at a singularity; the documented convention was applied.
    IMUQ_INFO_SATURATED = 2,    ///< Success, but a fixed-point result was saturated.
    IMUQ_INFO_PENDING = 3,      ///< Input taken; the result is not complete yet (a multi-frame
                                ///< transfer in progress).
    IMUQ_INFO_REPLACED = 4,     ///< Success; a non-finite input value was replaced by its
                                ///< documented substitute (CAN encode: sent as 0 / identity).
    IMUQ_INFO_SEQUENCE = 5,     ///< Success; the frame is valid and decoded, but its rolling
                                ///< counter jumped or repeated (CAN rx: result lost / repeated).
    IMUQ_ERR_NULL = -1,         ///< A required pointer argument was NULL.
    IMUQ_ERR_NOT_FINITE = -2,   ///< An input held NaN or Inf; the documented fallback was written.
    IMUQ_ERR_DEGENERATE = -3,   ///< Zero-length or otherwise singular input; fallback written.
    IMUQ_ERR_RANGE = -4,        ///< An argument (dt, t, gain, ...) was outside its valid range.
    IMUQ_ERR_CONFIG = -5,       ///< A configuration struct failed validation.
    IMUQ_ERR_NOT_INIT = -6,     ///< The object was used before a successful init.
    IMUQ_ERR_LENGTH = -7,       ///< A buffer or CAN frame had the wrong length.
    IMUQ_ERR_CRC = -8,          ///< A checksum did not match.
    IMUQ_ERR_UNKNOWN_ID = -9,   ///< A CAN identifier that does not belong to this message set.
    IMUQ_ERR_SEQUENCE = -10     ///< A sequence check failed and the input was not used (a
                                ///< decoder that accepts the input returns IMUQ_INFO_SEQUENCE).
} imuq_status_t;

/// Short constant English name of a status ("IMUQ_OK", ...); never NULL, "unknown" for others.
const char *imuq_status_str(imuq_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_STATUS_H */
