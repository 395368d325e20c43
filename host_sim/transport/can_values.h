/* host_sim: human- and tool-readable values of one imuq CAN frame (host code).
 *
 * Prints a frame as one line
 *     MSG_NAME SIGNAL=value SIGNAL=value ...
 * with exactly the message and signal names of docs/imuq.dbc, in the DBC's signal order, and
 * the DBC's physical values (raw * factor + offset, in the DBC's unit: Euler in deg on
 * IMUQ_EULER, rad on IMUQ_FD_STATE; the quaternion as sent, before renormalisation). The
 * values come from the library decoder (imuq_can_rx_decode), so comparing these lines with
 * `cantools decode docs/imuq.dbc` checks the C codec against the DBC
 * (host_sim/tools/interop_check.py, `make interop`).
 *
 * Numbers are printed with "%.9g" (floats round-trip exactly; scaled integers within far
 * less than one LSB). A frame the decoder rejects is printed as
 *     INVALID id=0x123 len=8 status=IMUQ_ERR_CRC
 * A decoded frame whose counter jumped or repeated (IMUQ_INFO_SEQUENCE) is printed with its
 * values followed by " LOST=n" or " REPEATED=1"; a fallback written by the decoder adds
 * " STATUS=IMUQ_ERR_...". */
#ifndef IMUQ_HOST_CAN_VALUES_H
#define IMUQ_HOST_CAN_VALUES_H

#include <stddef.h>

#include "imuq/can.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Formats a frame already decoded by the caller's receiver: status, values and result are
 * what imuq_can_rx_decode returned for f. Writes a NUL-terminated line without newline.
 * Returns the length written (excluding the NUL), or 0 when buf is too small (buf then holds
 * an empty string when len > 0) or an argument is NULL. 256 bytes always suffice for
 * classic frames, 640 for FD (IMUQ_CAN_VALUES_LINE_MAX). */
#define IMUQ_CAN_VALUES_LINE_MAX 640U
size_t imuq_can_format_decoded(const imuq_can_frame_t *f, imuq_status_t status,
                               const imuq_can_values_t *values,
                               const imuq_can_rx_result_t *result, char *buf, size_t len);

/* Stateless convenience: decodes f with a fresh receiver on cfg (NULL: the default
 * configuration, base 0x100, 11-bit, every node), so no sequence check, and formats it.
 * *status (if non-NULL) receives the decoder's status. Same return as above. */
size_t imuq_can_format_values(const imuq_can_frame_t *f, const imuq_can_rx_config_t *cfg,
                              char *buf, size_t len, imuq_status_t *status);

/* What a receiver counts (imuq-canrx's summary). A repeated frame counts in `repeated`, a
 * counter jump in `counter_jumps` with its lost frames in `lost_frames`; neither is a failed
 * frame (`ok` counts every frame with a status >= 0). */
typedef struct imuq_can_rx_stats {
    unsigned long long frames;
    unsigned long long ok;
    unsigned long long per_msg[IMUQ_CAN_MSG_COUNT];
    unsigned long long crc_errors;
    unsigned long long length_errors;
    unsigned long long unknown_ids;
    unsigned long long counter_jumps;
    unsigned long long lost_frames;
    unsigned long long repeated;
    unsigned long long degenerate;
    unsigned long long not_finite;
    unsigned long long malformed_lines;
} imuq_can_rx_stats_t;

/* Counts one frame that imuq_can_rx_decode returned status and *result for. */
void imuq_can_rx_stats_add(imuq_can_rx_stats_t *st, imuq_status_t status,
                           const imuq_can_rx_result_t *result);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_CAN_VALUES_H */
