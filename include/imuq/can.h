/// @file can.h
/// @brief CAN frame type and the imuq orientation message codec (pure C, no OS).
///
/// (The message set, encoder and decoder are being written; the frame type below is the
/// contract shared with host_sim/ transports.)
#ifndef IMUQ_CAN_H
#define IMUQ_CAN_H

#include <stdbool.h>
#include <stdint.h>

#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Largest payload of a frame: 8 bytes classic CAN, 64 bytes CAN FD.
#define IMUQ_CAN_MAX_DLEN 64U

/// One CAN or CAN FD frame, independent of any OS header.
typedef struct imuq_can_frame {
    uint32_t id;       ///< 11-bit (standard) or 29-bit (extended) identifier, no flag bits.
    bool extended;     ///< true: 29-bit identifier.
    bool fd;           ///< true: CAN FD frame (len may be up to 64).
    uint8_t len;       ///< payload length in bytes: 0..8 classic; 0..8,12,16,20,24,32,48,64 FD.
    uint8_t data[IMUQ_CAN_MAX_DLEN]; ///< payload; bytes past len are zero.
} imuq_can_frame_t;

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CAN_H */
