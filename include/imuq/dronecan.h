/// @file dronecan.h
/// @brief DroneCAN (UAVCAN v0) node for an IMU module: float16, message codecs, multi-frame
/// transfers, a reassembler and a node that publishes the AHRS messages and answers
/// uavcan.protocol.GetNodeInfo (pure C, no OS, no allocation).
///
/// Wire format (DroneCAN specification, "CAN bus transport layer"), 29-bit identifiers only:
///
/// | identifier bits | message frame            | service frame                         |
/// |-----------------|--------------------------|---------------------------------------|
/// | 28..24          | priority (0 highest)     | priority                              |
/// | 23..8           | data type ID (16 bits)   | 23..16 service type ID, 15 request,   |
/// |                 |                          | 14..8 destination node ID             |
/// | 7               | 0                        | 1                                     |
/// | 6..0            | source node ID (1..127)  | source node ID                        |
///
/// The last payload byte of each frame is the tail byte: bit 7 start of transfer, bit 6 end
/// of transfer, bit 5 toggle (0 in the first frame, alternating), bits 4..0 transfer ID. A
/// transfer that fits in 7 bytes is one frame. A longer one is split into frames of 7 payload
/// bytes (the last may be shorter); the first frame starts with the transfer CRC, low byte
/// first: CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, not reflected, xorout 0) over the
/// 64-bit data type signature (8 bytes, least significant first) followed by the payload.
///
/// Payload serialisation (DSDL v0): fields follow each other with no padding, bit by bit,
/// the stream filled from the most significant bit of each byte. A scalar of N bits is cut
/// into its little-endian bytes; whole bytes go in as they are, the N % 8 top bits go in as
/// the last chunk. A dynamic array has a length prefix of ceil(log2(max + 1)) bits, except
/// the last field of a transfer (tail array optimisation) when its element has 8 bits or
/// more: then the length is whatever is left of the payload.
///
/// float16 (IEEE 754 binary16), the DSDL "saturated float16" of the AHRS messages: rounding
/// to nearest, ties to even; finite values beyond +-65504 and infinities are sent as
/// +-65504 (0x7BFF / 0xFBFF), as the DSDL cast rule clamps every out-of-range value; NaN is
/// sent as 0x7E00 (quiet NaN). The message encoders of this header replace non-finite inputs
/// before conversion (see each), so a NaN never reaches the bus from them.
///
/// Fixed-point firmware: everything in this header except the functions whose names end in
/// `_f32` is integer-only (src/bus/dronecan.c; `make cross` checks that its Cortex-M0 object
/// references no float helper). Message structs carry float16 bit patterns (uint16_t) and
/// float32 bit patterns (uint32_t), which imuq_dronecan_f16_from_fixed() fills from Q-format
/// integers.
///
/// Units: quaternion (w, x, y, z) sensor -> earth, sent as orientation_xyzw (x, y, z, w);
/// angular rate rad/s, acceleration m/s^2, magnetic field gauss, time in us.
///
/// Objects are caller-owned; nothing allocates; no function keeps hidden state. Pointer
/// arguments must not alias each other unless stated.
#ifndef IMUQ_DRONECAN_H
#define IMUQ_DRONECAN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "imuq/can.h"
#include "imuq/quat_f32.h"
#include "imuq/status.h"
#include "imuq/vec3_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

// ---- data types ----------------------------------------------------------------------------

#define IMUQ_DRONECAN_SOLUTION_ID 1000U    ///< uavcan.equipment.ahrs.Solution (message).
#define IMUQ_DRONECAN_MAG2_ID 1002U        ///< uavcan.equipment.ahrs.MagneticFieldStrength2.
#define IMUQ_DRONECAN_RAW_IMU_ID 1003U     ///< uavcan.equipment.ahrs.RawIMU (message).
#define IMUQ_DRONECAN_NODE_STATUS_ID 341U  ///< uavcan.protocol.NodeStatus (message).
#define IMUQ_DRONECAN_GET_NODE_INFO_ID 1U  ///< uavcan.protocol.GetNodeInfo (service).

/// Data type signatures (DSDL v0, as the dronecan package computes them).
#define IMUQ_DRONECAN_SOLUTION_SIGNATURE 0x72A63A3C6F41FA9BULL
#define IMUQ_DRONECAN_MAG2_SIGNATURE 0xB6AC0C442430297EULL
#define IMUQ_DRONECAN_RAW_IMU_SIGNATURE 0x8280632C40E574B5ULL
#define IMUQ_DRONECAN_NODE_STATUS_SIGNATURE 0x0F0868D0C1A7C6F1ULL
#define IMUQ_DRONECAN_GET_NODE_INFO_SIGNATURE 0xEE468A8121C46A9EULL

/// Serialised payload lengths (bytes) of the messages as this node sends them (every
/// covariance array empty; each covariance then costs its length prefix only).
#define IMUQ_DRONECAN_SOLUTION_LEN 29U
#define IMUQ_DRONECAN_RAW_IMU_LEN 47U
#define IMUQ_DRONECAN_MAG2_LEN 7U
#define IMUQ_DRONECAN_NODE_STATUS_LEN 7U
#define IMUQ_DRONECAN_NODE_INFO_FIXED_LEN 41U ///< GetNodeInfo response without name and
                                              ///< certificate (status, versions, unique ID,
                                              ///< certificate length byte).
#define IMUQ_DRONECAN_NAME_MAX 80U            ///< longest node name (DSDL uint8[<=80]).
#define IMUQ_DRONECAN_CERT_MAX 255U           ///< longest certificate of authenticity.
#define IMUQ_DRONECAN_NODE_INFO_MAX_LEN (IMUQ_DRONECAN_NODE_INFO_FIXED_LEN + \
                                         IMUQ_DRONECAN_CERT_MAX + IMUQ_DRONECAN_NAME_MAX)
#define IMUQ_DRONECAN_UNIQUE_ID_LEN 16U

#define IMUQ_DRONECAN_MAX_NODE_ID 127U    ///< node IDs are 1..127 (0: anonymous, not used).
#define IMUQ_DRONECAN_MAX_PRIORITY 31U    ///< priorities 0 (highest) .. 31 (lowest).
#define IMUQ_DRONECAN_PRIORITY_DEFAULT 16U ///< the spec's "medium".
#define IMUQ_DRONECAN_TRANSFER_ID_MASK 0x1FU
#define IMUQ_DRONECAN_FRAME_PAYLOAD 7U    ///< payload bytes per classic frame (plus tail).
#define IMUQ_DRONECAN_TRANSFER_TIMEOUT_US 2000000U ///< a transfer spans at most 2 s.
#define IMUQ_DRONECAN_F16_MAX 0x7BFFU     ///< +65504, the saturated value.
#define IMUQ_DRONECAN_F16_NAN 0x7E00U     ///< what NaN is sent as.

/// Number of frames a payload of len bytes takes (1 up to 7 bytes, else ceil((len + 2) / 7)).
size_t imuq_dronecan_frame_count(size_t len);

// ---- float16 -------------------------------------------------------------------------------

/// float32 bit pattern -> float16, rounding to nearest, ties to even. Finite magnitudes that
/// round past 65504 and infinities give +-65504; NaN gives 0x7E00 (sign kept); float32
/// subnormals and values below 2^-25 give a signed zero. Integer-only.
uint16_t imuq_dronecan_f16_from_f32_bits(uint32_t bits);

/// float -> float16 as imuq_dronecan_f16_from_f32_bits (reads the bits with memcpy).
uint16_t imuq_dronecan_f16_from_f32(float x);

/// float16 -> float (exact: every float16 is a float). NaN stays NaN, infinities stay
/// infinite (imuq never sends them; a decoder sees them only from other senders).
float imuq_dronecan_f16_to_f32(uint16_t h);

/// Signed fixed-point value v * 2^-frac_bits -> float16, rounding to nearest, ties to
/// even, saturating at +-65504 (frac_bits 0..31; a larger frac_bits is taken as 31).
/// Integer-only: Q1.30 quaternion components use frac_bits 30.
uint16_t imuq_dronecan_f16_from_fixed(int32_t v, uint8_t frac_bits);

/// CRC-16/CCITT-FALSE continued from crc over data[0..len-1] (start with 0xFFFF). Check
/// value over "123456789": 0x29B1. data == NULL or len == 0 returns crc unchanged.
uint16_t imuq_dronecan_crc16_add(uint16_t crc, const uint8_t *data, size_t len);

/// Transfer CRC of a multi-frame transfer: CRC-16/CCITT-FALSE over the signature (8 bytes,
/// least significant first) then payload[0..len-1] (payload may be NULL when len is 0).
uint16_t imuq_dronecan_transfer_crc(uint64_t signature, const uint8_t *payload, size_t len);

// ---- messages (wire values: float16 / float32 bit patterns) --------------------------------

/// uavcan.equipment.ahrs.Solution as sent: the covariance arrays are empty.
typedef struct imuq_dronecan_solution {
    uint64_t timestamp_us;           ///< uint56, modulo 2^56 (0: unknown).
    uint16_t orientation_xyzw[4];    ///< float16 x, y, z, w.
    uint16_t angular_velocity[3];    ///< float16 rad/s, sensor frame.
    uint16_t linear_acceleration[3]; ///< float16 m/s^2, sensor frame.
} imuq_dronecan_solution_t;

/// uavcan.equipment.ahrs.RawIMU as sent: covariance empty.
typedef struct imuq_dronecan_raw_imu {
    uint64_t timestamp_us;            ///< uint56, modulo 2^56.
    uint32_t integration_interval;    ///< float32 bits, s.
    uint16_t rate_gyro_latest[3];     ///< float16 rad/s.
    uint32_t rate_gyro_integral[3];   ///< float32 bits, rad.
    uint16_t accelerometer_latest[3]; ///< float16 m/s^2.
    uint32_t accelerometer_integral[3]; ///< float32 bits, m/s.
} imuq_dronecan_raw_imu_t;

/// uavcan.equipment.ahrs.MagneticFieldStrength2 as sent: covariance empty.
typedef struct imuq_dronecan_mag2 {
    uint8_t sensor_id;
    uint16_t magnetic_field_ga[3]; ///< float16 gauss.
} imuq_dronecan_mag2_t;

/// NodeStatus health and mode values.
#define IMUQ_DRONECAN_HEALTH_OK 0U
#define IMUQ_DRONECAN_HEALTH_WARNING 1U
#define IMUQ_DRONECAN_HEALTH_ERROR 2U
#define IMUQ_DRONECAN_HEALTH_CRITICAL 3U
#define IMUQ_DRONECAN_MODE_OPERATIONAL 0U
#define IMUQ_DRONECAN_MODE_INITIALIZATION 1U
#define IMUQ_DRONECAN_MODE_MAINTENANCE 2U
#define IMUQ_DRONECAN_MODE_SOFTWARE_UPDATE 3U
#define IMUQ_DRONECAN_MODE_OFFLINE 7U

/// uavcan.protocol.NodeStatus.
typedef struct imuq_dronecan_node_status {
    uint32_t uptime_sec;
    uint8_t health;   ///< 0..3 (uint2).
    uint8_t mode;     ///< 0..7 (uint3).
    uint8_t sub_mode; ///< 0..7 (uint3).
    uint16_t vendor_specific_status_code;
} imuq_dronecan_node_status_t;

/// uavcan.protocol.GetNodeInfo response. The strings are not owned (decode points them into
/// the payload buffer given to it, so they live as long as that buffer; they are not
/// NUL-terminated).
typedef struct imuq_dronecan_node_info {
    imuq_dronecan_node_status_t status;
    uint8_t sw_major;
    uint8_t sw_minor;
    uint8_t sw_optional_field_flags; ///< bit 0: vcs_commit valid, bit 1: image_crc valid.
    uint32_t sw_vcs_commit;
    uint64_t sw_image_crc;
    uint8_t hw_major;
    uint8_t hw_minor;
    uint8_t unique_id[IMUQ_DRONECAN_UNIQUE_ID_LEN];
    const uint8_t *certificate; ///< certificate_len bytes (may be NULL when the length is 0).
    size_t certificate_len;     ///< 0..255.
    const uint8_t *name;        ///< name_len bytes, e.g. "org.imuq.ahrs".
    size_t name_len;            ///< 0..80 (0 is valid on the wire; a node should name itself).
} imuq_dronecan_node_info_t;

/// Serialises a message into out[0..*len-1] (capacity bytes available).
/// @return IMUQ_OK; IMUQ_ERR_NULL (nothing written); IMUQ_ERR_LENGTH when capacity is too
///         small (out untouched, *len = 0); IMUQ_ERR_RANGE for a NodeStatus field out of its
///         bit width, or a node-info string longer than its maximum (out untouched, *len 0).
imuq_status_t imuq_dronecan_solution_encode(const imuq_dronecan_solution_t *msg, uint8_t *out,
                                            size_t capacity, size_t *len);
imuq_status_t imuq_dronecan_raw_imu_encode(const imuq_dronecan_raw_imu_t *msg, uint8_t *out,
                                           size_t capacity, size_t *len);
imuq_status_t imuq_dronecan_mag2_encode(const imuq_dronecan_mag2_t *msg, uint8_t *out,
                                        size_t capacity, size_t *len);
imuq_status_t imuq_dronecan_node_status_encode(const imuq_dronecan_node_status_t *msg,
                                               uint8_t *out, size_t capacity, size_t *len);
imuq_status_t imuq_dronecan_node_info_encode(const imuq_dronecan_node_info_t *msg, uint8_t *out,
                                             size_t capacity, size_t *len);

/// Deserialises a payload. Covariance arrays are checked (length prefix within its maximum,
/// the tail array a whole number of float16 within its maximum) and skipped.
/// @return IMUQ_OK; IMUQ_ERR_NULL (nothing written); IMUQ_ERR_LENGTH for a payload that is
///         too short, too long, or whose array lengths exceed the DSDL maxima (*msg
///         untouched).
imuq_status_t imuq_dronecan_solution_decode(const uint8_t *payload, size_t len,
                                            imuq_dronecan_solution_t *msg);
imuq_status_t imuq_dronecan_raw_imu_decode(const uint8_t *payload, size_t len,
                                           imuq_dronecan_raw_imu_t *msg);
imuq_status_t imuq_dronecan_mag2_decode(const uint8_t *payload, size_t len,
                                        imuq_dronecan_mag2_t *msg);
imuq_status_t imuq_dronecan_node_status_decode(const uint8_t *payload, size_t len,
                                               imuq_dronecan_node_status_t *msg);
imuq_status_t imuq_dronecan_node_info_decode(const uint8_t *payload, size_t len,
                                             imuq_dronecan_node_info_t *msg);

/// Float convenience: fills a Solution from float values. Non-finite components are sent as
/// 0 (a quaternion with any non-finite component as the identity); finite values beyond
/// +-65504 saturate. The quaternion is sent as given.
/// @return IMUQ_OK; IMUQ_INFO_SATURATED (a value saturated); IMUQ_INFO_REPLACED (a non-finite
///         value replaced, takes precedence; *msg written); IMUQ_ERR_NULL (msg NULL, or q, gyr or
///         acc NULL: nothing written).
imuq_status_t imuq_dronecan_solution_from_f32(imuq_dronecan_solution_t *msg, uint64_t timestamp_us,
                                              const imuq_quat_f32_t *q,
                                              const imuq_vec3_f32_t *gyr_rad_s,
                                              const imuq_vec3_f32_t *acc_m_s2);

/// Float convenience for RawIMU: latest samples (float16, as the Solution) and the
/// integrals over integration_interval_s (float32; non-finite sent as 0).
/// @return as imuq_dronecan_solution_from_f32.
imuq_status_t imuq_dronecan_raw_imu_from_f32(imuq_dronecan_raw_imu_t *msg, uint64_t timestamp_us,
                                             float integration_interval_s,
                                             const imuq_vec3_f32_t *gyr_rad_s,
                                             const imuq_vec3_f32_t *acc_m_s2,
                                             const imuq_vec3_f32_t *gyr_integral_rad,
                                             const imuq_vec3_f32_t *acc_integral_m_s);

/// Float convenience for MagneticFieldStrength2 (field in gauss).
/// @return as imuq_dronecan_solution_from_f32.
imuq_status_t imuq_dronecan_mag2_from_f32(imuq_dronecan_mag2_t *msg, uint8_t sensor_id,
                                          const imuq_vec3_f32_t *field_ga);

// ---- transfers -----------------------------------------------------------------------------

/// Transfer kinds.
typedef enum imuq_dronecan_kind {
    IMUQ_DRONECAN_KIND_MESSAGE = 0,  ///< broadcast message.
    IMUQ_DRONECAN_KIND_REQUEST = 1,  ///< service request.
    IMUQ_DRONECAN_KIND_RESPONSE = 2  ///< service response.
} imuq_dronecan_kind_t;

/// Everything about one transfer except its payload.
typedef struct imuq_dronecan_transfer {
    imuq_dronecan_kind_t kind;
    uint16_t data_type_id;  ///< message 0..65535; service 0..255.
    uint64_t signature;     ///< data type signature (enters the CRC of multi-frame transfers).
    uint8_t priority;       ///< 0..31.
    uint8_t source_node_id; ///< 1..127.
    uint8_t dest_node_id;   ///< services: 1..127; messages: ignored (0 on decode).
    uint8_t transfer_id;    ///< 0..31.
} imuq_dronecan_transfer_t;

/// Identifier of a transfer's frames (see the table above).
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_RANGE for a field out of range (*id untouched).
imuq_status_t imuq_dronecan_make_id(const imuq_dronecan_transfer_t *t, uint32_t *id);

/// Splits payload[0..len-1] into frames[0..*count-1] (29-bit, classic, bytes past len zero).
/// @return IMUQ_OK; IMUQ_ERR_NULL (payload may be NULL only when len is 0); IMUQ_ERR_RANGE
///         as imuq_dronecan_make_id; IMUQ_ERR_LENGTH when capacity is smaller than
///         imuq_dronecan_frame_count(len) (frames untouched, *count = 0).
imuq_status_t imuq_dronecan_encode_transfer(const imuq_dronecan_transfer_t *t,
                                            const uint8_t *payload, size_t len,
                                            imuq_can_frame_t *frames, size_t capacity,
                                            size_t *count);

// ---- receiving: the reassembler --------------------------------------------------------------

/// One data type the receiver accepts.
typedef struct imuq_dronecan_rx_type {
    imuq_dronecan_kind_t kind;
    uint16_t data_type_id;
    uint64_t signature;
} imuq_dronecan_rx_type_t;

/// One reassembly slot (caller-owned storage; read nothing from it).
typedef struct imuq_dronecan_rx_slot {
    uint8_t *buf;          ///< payload storage (capacity bytes), given by the caller.
    size_t capacity;
    size_t len;            ///< bytes gathered (without the CRC).
    uint64_t start_us;     ///< time of the first frame.
    uint32_t id;           ///< identifier of the transfer in progress (0: slot free).
    uint16_t crc;          ///< the transfer CRC from the first frame.
    uint8_t transfer_id;
    uint8_t next_toggle;
    bool active;           ///< a transfer is in progress.
    bool has_last;         ///< last_tid holds the last completed transfer of id.
    uint8_t last_tid;      ///< its transfer ID (a start frame repeating it within the
                           ///< timeout is a repeated transfer and is rejected).
    uint64_t last_us;      ///< time it completed.
} imuq_dronecan_rx_slot_t;

/// Receive statistics (counted per rejected frame).
typedef struct imuq_dronecan_rx_stats {
    uint32_t transfers;  ///< complete transfers returned.
    uint32_t malformed;  ///< not a DroneCAN frame (standard ID, FD, length 0 or > 8).
    uint32_t unknown;    ///< data type not in the table, or a service for another node.
    uint32_t sequence;   ///< frames out of sequence (lost, repeated, out of order, no start).
    uint32_t crc;        ///< transfers that failed the transfer CRC.
    uint32_t overflow;   ///< transfers longer than the slot capacity.
    uint32_t no_slot;    ///< a start frame found every slot busy.
    uint32_t timeouts;   ///< transfers abandoned after IMUQ_DRONECAN_TRANSFER_TIMEOUT_US.
} imuq_dronecan_rx_stats_t;

/// Receiver configuration.
typedef struct imuq_dronecan_rx_config {
    const imuq_dronecan_rx_type_t *types; ///< accepted types (not copied: keep it alive).
    size_t type_count;
    uint8_t local_node_id;   ///< services addressed to other nodes are ignored; 0: accept
                             ///< services to any node (a bus monitor).
    imuq_dronecan_rx_slot_t *slots; ///< reassembly slots (not copied), each with its buffer.
    size_t slot_count;
} imuq_dronecan_rx_config_t;

/// Receiver state (caller-owned).
typedef struct imuq_dronecan_rx {
    imuq_dronecan_rx_config_t cfg;
    imuq_dronecan_rx_stats_t stats;
    uint8_t ready; ///< 1 after a successful init.
} imuq_dronecan_rx_t;

/// Validates cfg (types and slots non-NULL with a count >= 1, every slot with a buffer of at
/// least 7 bytes, local_node_id <= 127) and frees every slot.
/// @return IMUQ_OK; IMUQ_ERR_NULL (*rx untouched); IMUQ_ERR_CONFIG (rx marked not ready).
imuq_status_t imuq_dronecan_rx_init(imuq_dronecan_rx_t *rx, const imuq_dronecan_rx_config_t *cfg);

/// A complete transfer: its header and the payload, which points into a slot buffer (valid
/// until the next call of imuq_dronecan_rx_accept).
typedef struct imuq_dronecan_rx_transfer {
    imuq_dronecan_transfer_t t;
    const uint8_t *payload;
    size_t len;
    uint64_t timestamp_us; ///< time of the first frame.
} imuq_dronecan_rx_transfer_t;

/// Feeds one received frame at time now_us.
/// Checks, in this order: frame shape (a standard identifier is not DroneCAN:
/// IMUQ_ERR_UNKNOWN_ID; FD or len outside 1..8: IMUQ_ERR_LENGTH); source and type
/// (IMUQ_ERR_UNKNOWN_ID: source 0 (anonymous, not supported), a data type not in the table, a
/// service for another node); then sequence: a start frame with toggle 0 opens a slot
/// (replacing a transfer in progress from the same source and type), a continuation must
/// match the slot's transfer ID and expected toggle; a frame with no open transfer, a
/// repeated frame, a lost one or one out of order gives IMUQ_ERR_SEQUENCE and abandons the
/// transfer; more bytes than the slot holds give IMUQ_ERR_LENGTH (abandoned); at the end of a
/// multi-frame transfer the CRC is checked (IMUQ_ERR_CRC, abandoned). A start frame that
/// finds every slot busy gives IMUQ_ERR_LENGTH (counted in no_slot). A transfer older than
/// IMUQ_DRONECAN_TRANSFER_TIMEOUT_US is abandoned before the frame is looked at (timeouts).
/// Every rejection is counted in rx->stats; a rejected frame never changes another slot.
/// @return IMUQ_OK with *out filled when the frame completed a transfer; IMUQ_INFO_PENDING
///         when the frame was taken and the transfer goes on; IMUQ_ERR_NULL (nothing
///         changed); IMUQ_ERR_NOT_INIT; the errors above (*out untouched).
imuq_status_t imuq_dronecan_rx_accept(imuq_dronecan_rx_t *rx, const imuq_can_frame_t *frame,
                                      uint64_t now_us, imuq_dronecan_rx_transfer_t *out);

// ---- the node --------------------------------------------------------------------------------

/// Node configuration: identity and rates.
typedef struct imuq_dronecan_node_config {
    uint8_t node_id;        ///< 1..127.
    uint8_t priority;       ///< priority of the AHRS messages, 0..31.
    uint32_t status_period_us; ///< NodeStatus period (DroneCAN: 2 ms .. 1 s; default 1 s).
    const char *name;       ///< node name, 1..80 characters (not copied: keep it alive).
    uint8_t sw_major;
    uint8_t sw_minor;
    uint32_t sw_vcs_commit; ///< sent with optional_field_flags bit 0 set when non-zero.
    uint8_t hw_major;
    uint8_t hw_minor;
    uint8_t unique_id[IMUQ_DRONECAN_UNIQUE_ID_LEN]; ///< supplied by the product (chip UID).
} imuq_dronecan_node_config_t;

/// Defaults: node 42, priority 16, NodeStatus every 1 s, name "org.imuq.ahrs", software
/// version IMUQ_VERSION_MAJOR.MINOR, hardware 0.0, unique ID all zero (set it).
extern const imuq_dronecan_node_config_t imuq_dronecan_node_default_config;

/// Node state (caller-owned; read the fields, do not write them).
typedef struct imuq_dronecan_node {
    imuq_dronecan_node_config_t cfg;
    uint8_t tid_solution;   ///< next transfer IDs per published type.
    uint8_t tid_raw_imu;
    uint8_t tid_mag2;
    uint8_t tid_status;
    uint64_t start_us;      ///< time of the first call of imuq_dronecan_node_status_due.
    uint64_t next_status_us;
    bool started;
    uint32_t requests_answered;
    imuq_dronecan_rx_t rx;  ///< receives GetNodeInfo requests (single frame, empty).
    imuq_dronecan_rx_slot_t rx_slot;
    uint8_t rx_buf[IMUQ_DRONECAN_FRAME_PAYLOAD];
    imuq_dronecan_rx_type_t rx_type;
    uint8_t ready;          ///< 1 after a successful init.
} imuq_dronecan_node_t;

/// Validates cfg (node_id 1..127, priority <= 31, status period 2 ms .. 1 s, name 1..80
/// characters) and resets every transfer ID.
/// @return IMUQ_OK; IMUQ_ERR_NULL (*node untouched); IMUQ_ERR_CONFIG (node not ready).
imuq_status_t imuq_dronecan_node_init(imuq_dronecan_node_t *node,
                                      const imuq_dronecan_node_config_t *cfg);

/// Health and mode from the filter flags (filter_common bits): not yet initialised ->
/// mode INITIALIZATION, health OK; initialised -> OPERATIONAL; GYRO_ONLY or REJECTED on the
/// last sample -> WARNING; errors != 0 -> ERROR.
void imuq_dronecan_health_from_flags(uint32_t flags, uint32_t errors, uint8_t *health,
                                     uint8_t *mode);

/// Publishes one message of the node: serialises it, frames it with the node's next transfer
/// ID for that type (which then advances modulo 32) and the configured priority.
/// capacity >= 7 frames is enough for every message of this header.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; IMUQ_ERR_LENGTH (capacity too small:
///         nothing written, *count 0, transfer ID not consumed); IMUQ_ERR_RANGE (a NodeStatus
///         field out of range).
imuq_status_t imuq_dronecan_node_publish_solution(imuq_dronecan_node_t *node,
                                                  const imuq_dronecan_solution_t *msg,
                                                  imuq_can_frame_t *frames, size_t capacity,
                                                  size_t *count);
imuq_status_t imuq_dronecan_node_publish_raw_imu(imuq_dronecan_node_t *node,
                                                 const imuq_dronecan_raw_imu_t *msg,
                                                 imuq_can_frame_t *frames, size_t capacity,
                                                 size_t *count);
imuq_status_t imuq_dronecan_node_publish_mag2(imuq_dronecan_node_t *node,
                                              const imuq_dronecan_mag2_t *msg,
                                              imuq_can_frame_t *frames, size_t capacity,
                                              size_t *count);

/// NodeStatus when due at now_us: the first call is due (uptime 0) and sets the start time;
/// then every status_period_us. uptime_sec = (now_us - start) / 1 s. health and mode as
/// imuq_dronecan_health_from_flags. Not due: IMUQ_OK with *count 0.
/// @return as imuq_dronecan_node_publish_solution.
imuq_status_t imuq_dronecan_node_status_step(imuq_dronecan_node_t *node, uint64_t now_us,
                                             uint32_t flags, uint32_t errors,
                                             imuq_can_frame_t *frames, size_t capacity,
                                             size_t *count);

/// Feeds one received frame. A complete GetNodeInfo request addressed to this node is
/// answered: the response (same transfer ID and priority as the request, to its source)
/// goes to frames[0..*count-1]; capacity >= 18 frames holds the longest answer (name of 80
/// characters). Anything else is not for the node: IMUQ_OK with *count 0.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT; the reassembler's errors for a bad
///         frame that looked like a request to this node (*count 0); IMUQ_ERR_LENGTH when
///         the answer does not fit capacity (*count 0).
imuq_status_t imuq_dronecan_node_handle_frame(imuq_dronecan_node_t *node,
                                              const imuq_can_frame_t *frame, uint64_t now_us,
                                              uint32_t flags, uint32_t errors,
                                              imuq_can_frame_t *frames, size_t capacity,
                                              size_t *count);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_DRONECAN_H */
