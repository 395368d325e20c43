/* host_sim: CAN bus time of frames, worst-case bit stuffing (host code).
 *
 * Classic CAN (ISO 11898-1; Davis, Burns, Bril, Lukkien 2007): a frame with n data bytes
 * takes at most  g + 8n + 13 + floor((g + 8n - 1) / 4)  bit times, with g = 34 control bits
 * for 11-bit IDs and 54 for 29-bit IDs, and 13 the stuff-free tail (CRC delimiter, ACK, EOF)
 * plus the 3-bit intermission.
 * CAN FD (ISO 11898-1:2015), at one bit rate (no bit-rate switch): the header from SOF to the
 * DLC is 22 bits (11-bit ID: SOF, ID 11, RRS, IDE, FDF, res, BRS, ESI, DLC 4) or 41 (29-bit),
 * then 8n data bits; dynamic stuffing adds at most floor((L - 1) / 4) bits over those L bits;
 * the CRC field is the 4-bit stuff count plus a 17-bit (n <= 16) or 21-bit CRC with a fixed
 * stuff bit every 4 bits (6 or 7 bits), then 13 bits of tail and intermission. */
#ifndef IMUQ_HOST_BUSLOAD_H
#define IMUQ_HOST_BUSLOAD_H

#include <stdint.h>

#include "imuq/can.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Worst-case number of bit times the frame occupies on the bus (with intermission). */
uint32_t imuq_can_frame_bits_worst(const imuq_can_frame_t *f);

/* Same without stuff bits (the best case). */
uint32_t imuq_can_frame_bits_nostuff(const imuq_can_frame_t *f);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_BUSLOAD_H */
