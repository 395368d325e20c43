/// @file can.h
/// @brief CAN frame type and the imuq orientation message codec (pure C, no OS).
///
/// The message set is documented in docs/can-protocol.md and described for tools by
/// docs/imuq.dbc (node 0, default base ID 0x100, 11-bit IDs). Summary:
///
/// | msg (offset)      | ID (node n)          | len | content                                   |
/// |-------------------|----------------------|-----|-------------------------------------------|
/// | IMUQ_QUAT     (0) | base + 0x00 + n      |  8  | QW QX QY QZ int16, 2^-14 (unprotected)    |
/// | IMUQ_EULER    (1) | base + 0x10 + n      |  8  | CRC, COUNTER, ROLL PITCH YAW int16 0.01 deg |
/// | IMUQ_GYRO     (2) | base + 0x20 + n      |  8  | CRC, COUNTER, GX GY GZ int16 0.001 rad/s  |
/// | IMUQ_ACCEL    (3) | base + 0x30 + n      |  8  | CRC, COUNTER, AX AY AZ int16 0.01 m/s^2   |
/// | IMUQ_STATUS   (4) | base + 0x40 + n      |  8  | CRC, COUNTER, flags, rejected, errors, samples |
/// | IMUQ_FD_STATE (5) | base + 0x50 + n      | 64  | CRC-32, COUNTER, flags, time, all floats  |
///
/// All signals are little-endian (Intel) and are packed with shifts, so the code is the same
/// on little- and big-endian hosts. Every classic message except IMUQ_QUAT carries, in the
/// spirit of AUTOSAR E2E profile 1: byte 0 = CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout
/// 0xFF) over the 16-bit data ID (low byte first) and bytes 1..7; byte 1 bits 0..3 = a 4-bit
/// rolling counter (0..15, wraps). IMUQ_FD_STATE carries a CRC-32/AUTOSAR (poly 0xF4ACFB13,
/// reflected, init and xorout 0xFFFFFFFF) over the data ID and bytes 4..63, and an 8-bit
/// counter. The data ID, `imuq_can_data_id()`, depends on message and node, so a frame is
/// never accepted as another message or as another node's frame.
///
/// Units (library conventions, conventions.h): quaternion (w, x, y, z) sensor -> earth;
/// Euler ZYX in rad in imuq_can_values_t (the classic wire unit is 0.01 deg, FD carries rad);
/// angular rate rad/s (sensor frame); acceleration m/s^2 (sensor frame); time in us.
///
/// Objects are caller-owned; nothing allocates; no function keeps hidden state. Pointer
/// arguments must not alias each other unless stated.
#ifndef IMUQ_CAN_H
#define IMUQ_CAN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "imuq/convert_f32.h"
#include "imuq/quat_f32.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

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

// ---- message set ---------------------------------------------------------------------------

/// The messages of the imuq set. The value is also the message's ID offset / 0x10.
typedef enum imuq_can_msg {
    IMUQ_CAN_MSG_QUAT = 0,     ///< orientation quaternion, 4 x int16 (2^-14), no E2E.
    IMUQ_CAN_MSG_EULER = 1,    ///< roll, pitch, yaw int16 (0.01 deg) + counter + CRC-8.
    IMUQ_CAN_MSG_GYRO = 2,     ///< angular rate 3 x int16 (0.001 rad/s) + counter + CRC-8.
    IMUQ_CAN_MSG_ACCEL = 3,    ///< acceleration 3 x int16 (0.01 m/s^2) + counter + CRC-8.
    IMUQ_CAN_MSG_STATUS = 4,   ///< heartbeat: flags, rejected, errors, sample count + E2E.
    IMUQ_CAN_MSG_FD_STATE = 5, ///< CAN FD 64 bytes: float32 everything + time + CRC-32.
    IMUQ_CAN_MSG_COUNT = 6     ///< number of messages (not a message).
} imuq_can_msg_t;

#define IMUQ_CAN_DEFAULT_BASE_ID 0x100U ///< default base identifier (11-bit).
#define IMUQ_CAN_MAX_NODE 15U           ///< node IDs are 0..15 (low nibble of the ID).
#define IMUQ_CAN_NODE_COUNT 16U         ///< number of node IDs.
#define IMUQ_CAN_ID_SPAN 0x60U          ///< IDs used by one base: base .. base + 0x5F.
#define IMUQ_CAN_MAX_STD_ID 0x7FFU      ///< largest 11-bit identifier.
#define IMUQ_CAN_MAX_EXT_ID 0x1FFFFFFFU ///< largest 29-bit identifier.
#define IMUQ_CAN_CLASSIC_LEN 8U         ///< payload length of every classic message.
#define IMUQ_CAN_FD_LEN 64U             ///< payload length of IMUQ_CAN_MSG_FD_STATE.

/// Wire scales (physical = raw * scale) and the raw limits used for saturation.
#define IMUQ_CAN_QUAT_SCALE (1.0f / 16384.0f) ///< quaternion component per LSB (2^-14).
#define IMUQ_CAN_EULER_SCALE_DEG 0.01f        ///< Euler angle per LSB, degrees.
#define IMUQ_CAN_GYRO_SCALE_RAD_S 0.001f      ///< angular rate per LSB, rad/s.
#define IMUQ_CAN_ACCEL_SCALE_M_S2 0.01f       ///< acceleration per LSB, m/s^2.
#define IMUQ_CAN_RAW_MIN (-32767)             ///< every int16 signal saturates to +-32767;
#define IMUQ_CAN_RAW_MAX 32767                ///< -32768 is never sent (symmetric range).

/// Values carried by the message set, in physical units. The encoder reads the fields of the
/// message it builds; the decoder writes only the fields carried by the decoded message.
typedef struct imuq_can_values {
    imuq_quat_f32_t quat;        ///< orientation, sensor -> earth, (w, x, y, z), unit.
    imuq_euler_f32_t euler;      ///< Tait-Bryan ZYX, rad.
    imuq_vec3_f32_t gyr_rad_s;   ///< angular rate, rad/s, sensor frame.
    imuq_vec3_f32_t acc_m_s2;    ///< acceleration (specific force), m/s^2, sensor frame.
    uint32_t flags;              ///< filter flags word; STATUS and FD carry the low 16 bits.
    uint32_t rejected_samples;   ///< samples the filter rejected (STATUS: saturates at 255).
    uint32_t errors;             ///< error count (STATUS: saturates at 255).
    uint32_t sample_count;       ///< samples processed (STATUS: modulo 65536).
    uint32_t timestamp_us;       ///< time of the sample, us (FD: modulo 2^32).
} imuq_can_values_t;

/// Zeroed values with the identity quaternion.
imuq_can_values_t imuq_can_values_zero(void);

/// DBC name of a message ("IMUQ_QUAT", ..., "IMUQ_FD_STATE"); "?" for an invalid value.
const char *imuq_can_msg_name(imuq_can_msg_t msg);

/// Payload length of msg: 8, or 64 for IMUQ_CAN_MSG_FD_STATE; 0 for an invalid value.
uint8_t imuq_can_msg_len(imuq_can_msg_t msg);

/// Identifier of msg sent by node: base_id + 0x10 * msg + node. No range check (see
/// imuq_can_tx_init / imuq_can_encode for the checked use).
uint32_t imuq_can_id(uint32_t base_id, imuq_can_msg_t msg, uint8_t node_id);

/// 16-bit E2E data ID of (msg, node): 0x5000 + 0x100 * msg + node. It enters the CRC
/// (low byte first) but is never transmitted.
uint16_t imuq_can_data_id(imuq_can_msg_t msg, uint8_t node_id);

// ---- checksums -----------------------------------------------------------------------------

/// CRC-8/SAE-J1850 (AUTOSAR Crc_CalculateCRC8): poly 0x1D, init 0xFF, not reflected,
/// xorout 0xFF. Check value over "123456789": 0x4B. len == 0 gives 0x00 (the CRC of no
/// bytes). data == NULL is read as an empty message whatever len says: the result is 0x00 and
/// nothing is dereferenced.
uint8_t imuq_crc8_sae_j1850(const uint8_t *data, size_t len);

/// CRC-32/AUTOSAR (AUTOSAR Crc_CalculateCRC32P4, E2E profile 4): poly 0xF4ACFB13,
/// reflected in and out, init 0xFFFFFFFF, xorout 0xFFFFFFFF. Check value over "123456789":
/// 0x1697D06A. len == 0 gives 0x00000000 (the CRC of no bytes). data == NULL is read as an
/// empty message whatever len says: the result is 0x00000000 and nothing is dereferenced.
uint32_t imuq_crc32_autosar(const uint8_t *data, size_t len);

// ---- encoder -------------------------------------------------------------------------------

/// Where a node's frames go on the bus.
typedef struct imuq_can_addr {
    uint32_t base_id; ///< first identifier of the block (base .. base + 0x5F are used).
    bool extended;    ///< true: 29-bit identifiers.
    uint8_t node_id;  ///< 0..15.
} imuq_can_addr_t;

/// Encodes one message of node addr->node_id into *out (all 64 data bytes are written, bytes
/// past len are zero). counter is the rolling counter to send (taken modulo 16, or modulo 256
/// for FD; ignored for IMUQ_QUAT).
///
/// Saturation: int16 signals outside +-32767 LSB are sent as +-32767 (quaternion +-1.99994,
/// Euler +-327.67 deg, rate +-32.767 rad/s, acceleration +-327.67 m/s^2); STATUS rejected and
/// error counts above 255 are sent as 255. Flags above 16 bits are cut to the low 16 bits,
/// sample_count is sent modulo 65536 and the counter modulo 16 / 256: these are wraps by
/// design and are not reported. Rounding is to nearest, ties away from zero. Non-finite
/// input: a NaN or Inf component is sent as 0 (a quaternion with any non-finite component is
/// sent as the identity); the frame is still valid. The quaternion is sent as given (not
/// renormalised). Both are informational results (positive): the frame is to be sent.
///
/// @return IMUQ_OK; IMUQ_INFO_SATURATED when a value was saturated (frame written);
///         IMUQ_INFO_REPLACED when a value was replaced (frame written; takes precedence);
///         IMUQ_ERR_NULL when addr, values or out is NULL (checked first; *out untouched);
///         IMUQ_ERR_RANGE for an invalid msg, node_id > 15 or an identifier past 0x7FF /
///         0x1FFFFFFF (*out untouched).
imuq_status_t imuq_can_encode(const imuq_can_addr_t *addr, imuq_can_msg_t msg, uint8_t counter,
                              const imuq_can_values_t *values, imuq_can_frame_t *out);

// ---- scheduler (transmit side) -------------------------------------------------------------

/// Transmit configuration: address and, per message, the divider of the filter rate.
typedef struct imuq_can_tx_config {
    imuq_can_addr_t addr;                    ///< base ID, 11/29-bit, node ID.
    uint16_t divider[IMUQ_CAN_MSG_COUNT];    ///< 0: never sent; N: sent every N-th sample.
} imuq_can_tx_config_t;

/// Transmit scheduler state (caller-owned; read the fields, do not write them).
typedef struct imuq_can_tx {
    imuq_can_tx_config_t cfg;                ///< validated copy of the configuration.
    uint32_t sample_index;                   ///< samples fed so far (wraps at 2^32).
    uint8_t counter[IMUQ_CAN_MSG_COUNT];     ///< next rolling counter per message.
    uint32_t frames_sent[IMUQ_CAN_MSG_COUNT];///< frames produced per message.
    uint32_t saturated;                      ///< frames in which a value saturated.
    uint32_t not_finite;                     ///< frames in which a non-finite value was replaced.
    bool initialised;                        ///< true after a successful imuq_can_tx_init.
} imuq_can_tx_t;

/// Defaults: base 0x100, 11-bit, node 0; dividers QUAT 1, EULER 2, GYRO 2, ACCEL 2,
/// STATUS 20, FD_STATE 0 (off). At 200 Hz: quaternion 200 Hz, Euler/rate/acc 100 Hz,
/// heartbeat 10 Hz.
extern const imuq_can_tx_config_t imuq_can_tx_default_config;

/// Validates cfg (node_id <= 15; base_id + 0x5F within the 11- or 29-bit range) and resets
/// tx: sample_index 0, every counter 0, statistics 0.
/// @return IMUQ_OK; IMUQ_ERR_NULL (*tx untouched); IMUQ_ERR_CONFIG (tx marked not
///         initialised, so imuq_can_tx_step then returns IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_can_tx_init(imuq_can_tx_t *tx, const imuq_can_tx_config_t *cfg);

/// Feeds one filter output (one sample). Message m is due when divider[m] != 0 and
/// sample_index % divider[m] == 0 (so the first sample sends every enabled message). The due
/// frames are written to frames[0..*count-1] in message order (lowest ID first); each
/// message's counter then advances. sample_index always advances on success.
/// capacity >= IMUQ_CAN_MSG_COUNT is always enough.
/// @return IMUQ_OK; IMUQ_INFO_SATURATED / IMUQ_INFO_REPLACED as imuq_can_encode (frames
///         written, counted in tx->saturated / tx->not_finite); IMUQ_ERR_NULL (nothing
///         written); IMUQ_ERR_NOT_INIT (*count = 0, frames untouched); IMUQ_ERR_LENGTH when
///         capacity is smaller than the number of frames due (frames and *tx untouched,
///         *count = 0: the sample is not consumed).
imuq_status_t imuq_can_tx_step(imuq_can_tx_t *tx, const imuq_can_values_t *values,
                               imuq_can_frame_t *frames, size_t capacity, size_t *count);

// ---- decoder (receive side) ----------------------------------------------------------------

/// Receive configuration.
typedef struct imuq_can_rx_config {
    uint32_t base_id;   ///< base identifier of the senders.
    bool extended;      ///< true: 29-bit identifiers (frames with the other format are unknown).
    uint16_t node_mask; ///< bit n set: accept node n (0xFFFF: every node).
} imuq_can_rx_config_t;

/// Receive state: the last valid counter per node and message (caller-owned).
typedef struct imuq_can_rx {
    imuq_can_rx_config_t cfg;
    uint8_t last_counter[IMUQ_CAN_NODE_COUNT][IMUQ_CAN_MSG_COUNT];
    uint16_t seen[IMUQ_CAN_MSG_COUNT]; ///< bit n: node n's message has been received.
    bool initialised;
} imuq_can_rx_t;

/// What the decoder learned about one frame.
typedef struct imuq_can_rx_result {
    imuq_can_msg_t msg;   ///< message (valid unless IMUQ_ERR_UNKNOWN_ID).
    uint8_t node_id;      ///< sender node (valid unless IMUQ_ERR_UNKNOWN_ID).
    uint8_t counter;      ///< received rolling counter (0 for IMUQ_QUAT).
    uint32_t lost;        ///< Counter jump: frames missing before this one (0: none or repeated).
    bool repeated;        ///< Same counter as the previous frame of this node and message.
    bool decoded;         ///< true when *values was written (ID, length and CRC passed).
    imuq_quat_f32_t quat_wire; ///< QUAT / FD: quaternion as sent (raw * scale), before
                               ///< renormalisation (for comparison with DBC tools).
} imuq_can_rx_result_t;

/// Defaults: base 0x100, 11-bit, every node.
extern const imuq_can_rx_config_t imuq_can_rx_default_config;

/// Validates cfg (base_id + 0x5F within range) and forgets every counter.
/// @return IMUQ_OK; IMUQ_ERR_NULL (*rx untouched); IMUQ_ERR_CONFIG (rx marked not
///         initialised, so imuq_can_rx_decode then returns IMUQ_ERR_NOT_INIT).
imuq_status_t imuq_can_rx_init(imuq_can_rx_t *rx, const imuq_can_rx_config_t *cfg);

/// Decodes one frame. Checks, in this order: identifier and its format (unknown, other
/// format or node not in node_mask: IMUQ_ERR_UNKNOWN_ID); FD flag and length (classic
/// messages need fd == false and len == 8, FD_STATE fd == true and len == 64, and len <= 64
/// always: IMUQ_ERR_LENGTH); CRC (IMUQ_ERR_CRC); counter against the last valid frame of the
/// same node and message: a jump or a repeat is IMUQ_INFO_SEQUENCE (informational: the frame
/// is valid and decoded) with result->lost = (counter - last - 1) mod 16, or mod 256 for FD;
/// a repeated counter gives lost 0 and repeated true. The first frame of a (node, message)
/// is accepted with any counter. Bytes past frame->len are never read.
///
/// Once ID, length and CRC have passed, result->decoded is true, the message's fields of
/// *values are written and the counter state follows the frame; on the errors before that
/// (UNKNOWN_ID, LENGTH, CRC) *values and the counter state are untouched and decoded is
/// false. The quaternion is renormalised; an all-zero quaternion gives the identity and
/// IMUQ_ERR_DEGENERATE, a non-finite FD float gives 0 (identity for the quaternion) and
/// IMUQ_ERR_NOT_FINITE (the other fields are still written): these are failures with a
/// documented fallback, so they outrank IMUQ_INFO_SEQUENCE (NOT_FINITE, then DEGENERATE,
/// then INFO_SEQUENCE); result->lost and result->repeated are set on every decoded frame
/// whatever the status. Reserved bits are ignored (they are covered by the CRC).
/// @return as above; IMUQ_ERR_NULL (nothing written); IMUQ_ERR_NOT_INIT (*values untouched,
///         *result reset: msg IMUQ_CAN_MSG_COUNT, node 0, counter 0, lost 0, decoded false).
imuq_status_t imuq_can_rx_decode(imuq_can_rx_t *rx, const imuq_can_frame_t *frame,
                                 imuq_can_values_t *values, imuq_can_rx_result_t *result);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CAN_H */
