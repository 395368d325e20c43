/* host_sim: the receive side of imuq-canrx --protocol dronecan|canopen: reassembles and
 * decodes every transfer, counts what failed, prints one values line per transfer.
 * canopen: TPDO1..4 with the default mapping of docs/imuq.eds (any node), heartbeats and
 * boot-up messages; a TPDO of the wrong length is counted as an error. */
#ifndef IMUQ_HOST_PROTO_RX_H
#define IMUQ_HOST_PROTO_RX_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "imuq/can.h"
#include "imuq/dronecan.h"
#include "sim/sim_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define IMUQ_PROTO_RX_SLOTS 16U

typedef struct imuq_proto_rx {
    imuq_sim_protocol_t protocol;
    imuq_dronecan_rx_t dc;
    imuq_dronecan_rx_slot_t slots[IMUQ_PROTO_RX_SLOTS];
    uint8_t bufs[IMUQ_PROTO_RX_SLOTS][IMUQ_DRONECAN_NODE_INFO_MAX_LEN];
    imuq_dronecan_rx_type_t types[6];
    unsigned long long frames;
    unsigned long long transfers[IMUQ_SIM_PROTO_MSGS];
    unsigned long long decode_errors; /* complete transfers whose payload did not decode */
    unsigned long long other;         /* frames of other protocols / types (ignored) */
    /* canopen: frames per kind (TPDO1..4, heartbeat, boot-up), bad lengths */
    unsigned long long co_frames[IMUQ_SIM_PROTO_MSGS];
    unsigned long long co_bad_length;
} imuq_proto_rx_t;

/* Returns 0, or -1 for a protocol without a receive side. */
int imuq_proto_rx_init(imuq_proto_rx_t *p, imuq_sim_protocol_t protocol);

/* One frame; with values, prints "(ts) MSG field=value ..." for each decoded transfer to out.
 * Returns the status of the frame (IMUQ_OK, IMUQ_INFO_PENDING, or an error). */
imuq_status_t imuq_proto_rx_frame(imuq_proto_rx_t *p, const imuq_can_frame_t *f, uint64_t ts_us,
                                  bool values, FILE *out);

/* Summary lines; returns the number of failures (CRC, sequence, length, decode). */
unsigned long long imuq_proto_rx_summary(const imuq_proto_rx_t *p, FILE *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_PROTO_RX_H */
