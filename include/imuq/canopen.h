/// @file canopen.h
/// @brief CANopen (CiA 301) device for an IMU module: NMT slave, heartbeat producer,
/// expedited SDO server over the object dictionary below, four TPDOs with the orientation
/// data (pure C, no OS, no allocation, integer-only: src/bus/canopen.c).
///
/// Identifiers (11-bit, node n = 1..127): NMT 0x000 (from the master), SYNC 0x080, TPDO1..4
/// 0x180/0x280/0x380/0x480 + n, SDO server -> client 0x580 + n, client -> server 0x600 + n,
/// heartbeat and boot-up 0x700 + n. Multi-byte values are little-endian (CiA 301), packed
/// with shifts; a TPDO carries its mapped objects in mapping order, least significant byte
/// first.
///
/// Object dictionary (docs/imuq.eds describes exactly this; "map" = may be mapped to a TPDO):
///
/// | index      | sub    | type  | access | content                                         |
/// |------------|--------|-------|--------|-------------------------------------------------|
/// | 0x1000     | 0      | U32   | ro     | device type (cfg)                               |
/// | 0x1001     | 0      | U8    | ro     | error register: bit 0 when errors != 0          |
/// | 0x1005     | 0      | U32   | ro     | COB-ID SYNC = 0x80                              |
/// | 0x1017     | 0      | U16   | rw     | producer heartbeat time, ms (0: off)            |
/// | 0x1018     | 0..4   | U8/U32| ro     | identity: 4; vendor ID, product code, revision, serial |
/// | 0x1800+k   | 0,1,2,3,5 | U8,U32,U8,U16,U16 | ro,rw.. | TPDO k+1 communication: 5; COB-ID (bit 31 not valid, bit 30 no RTR); transmission type; inhibit time (100 us); event timer (ms) |
/// | 0x1A00+k   | 0..8   | U8/U32| rw     | TPDO k+1 mapping: count 0..8; index<<16 sub<<8 bits |
/// | 0x2001     | 0..4   | I16   | ro map | quaternion w, x, y, z, 2^-14 per LSB            |
/// | 0x2002     | 0..3   | I16   | ro map | angular rate x, y, z, 0.001 rad/s per LSB       |
/// | 0x2003     | 0..3   | I16   | ro map | acceleration x, y, z, 0.01 m/s^2 per LSB        |
/// | 0x2004     | 0..3   | I16   | ro map | roll, pitch, yaw, 0.01 deg per LSB              |
/// | 0x2005     | 0..3   | U16   | ro map | filter flags (low 16 bits), rejected samples, errors (saturating) |
///
/// Default TPDOs: TPDO1 quaternion (event timer 10 ms), TPDO2 rate (20 ms), TPDO3
/// acceleration (20 ms), TPDO4 Euler + flags (100 ms); all transmission type 255.
/// Transmission types: 0 and 1..240 synchronous (type 0 is sent at every SYNC, type n at
/// every n-th SYNC), 254/255 event-driven (event timer; event timer 0: at every
/// imuq_canopen_step); 241..253 are refused. Inhibit time applies to 254/255.
///
/// NMT: after init or a reset the device sends its boot-up message and enters
/// pre-operational. SDO works in pre-operational and operational; TPDOs only in operational;
/// heartbeat in every state; in stopped only NMT is handled.
///
/// SDO: expedited transfers only (every object has at most 4 bytes); a segmented or block
/// request is refused with 0x05040001. Every refused access is answered with an abort frame
/// and the code of IMUQ_CANOPEN_ABORT_*.
///
/// Objects are caller-owned; nothing allocates; no function keeps hidden state. Pointer
/// arguments must not alias each other unless stated.
#ifndef IMUQ_CANOPEN_H
#define IMUQ_CANOPEN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "imuq/can.h"
#include "imuq/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/// NMT states (the values are those of the heartbeat byte).
typedef enum imuq_canopen_state {
    IMUQ_CANOPEN_STATE_INITIALISING = 0x00, ///< only during a reset (boot-up sent).
    IMUQ_CANOPEN_STATE_STOPPED = 0x04,
    IMUQ_CANOPEN_STATE_OPERATIONAL = 0x05,
    IMUQ_CANOPEN_STATE_PRE_OPERATIONAL = 0x7F
} imuq_canopen_state_t;

/// NMT command specifiers.
#define IMUQ_CANOPEN_NMT_START 0x01U
#define IMUQ_CANOPEN_NMT_STOP 0x02U
#define IMUQ_CANOPEN_NMT_PRE_OPERATIONAL 0x80U
#define IMUQ_CANOPEN_NMT_RESET_NODE 0x81U
#define IMUQ_CANOPEN_NMT_RESET_COMM 0x82U

/// SDO abort codes (CiA 301) this server sends.
#define IMUQ_CANOPEN_ABORT_COMMAND 0x05040001U      ///< command specifier not valid / unsupported.
#define IMUQ_CANOPEN_ABORT_UNSUPPORTED 0x06010000U  ///< unsupported access (mapping of a valid PDO).
#define IMUQ_CANOPEN_ABORT_READ_ONLY 0x06010002U    ///< write to a read-only object.
#define IMUQ_CANOPEN_ABORT_NO_OBJECT 0x06020000U    ///< object does not exist.
#define IMUQ_CANOPEN_ABORT_NOT_MAPPABLE 0x06040041U ///< object cannot be mapped to a PDO.
#define IMUQ_CANOPEN_ABORT_PDO_LENGTH 0x06040042U   ///< mapped objects exceed 64 bits.
#define IMUQ_CANOPEN_ABORT_LENGTH_HIGH 0x06070012U  ///< data longer than the object.
#define IMUQ_CANOPEN_ABORT_LENGTH_LOW 0x06070013U   ///< data shorter than the object.
#define IMUQ_CANOPEN_ABORT_NO_SUBINDEX 0x06090011U  ///< sub-index does not exist.
#define IMUQ_CANOPEN_ABORT_VALUE 0x06090030U        ///< invalid value.
#define IMUQ_CANOPEN_ABORT_VALUE_HIGH 0x06090031U   ///< value too high.

#define IMUQ_CANOPEN_TPDO_COUNT 4U
#define IMUQ_CANOPEN_MAX_MAP 8U
#define IMUQ_CANOPEN_MAX_NODE_ID 127U
#define IMUQ_CANOPEN_COB_NMT 0x000U
#define IMUQ_CANOPEN_COB_SYNC 0x080U
#define IMUQ_CANOPEN_COB_TPDO1 0x180U ///< TPDO k (0..3): 0x180 + 0x100 * k + node.
#define IMUQ_CANOPEN_COB_SDO_TX 0x580U
#define IMUQ_CANOPEN_COB_SDO_RX 0x600U
#define IMUQ_CANOPEN_COB_HEARTBEAT 0x700U
#define IMUQ_CANOPEN_PDO_NOT_VALID 0x80000000U ///< COB-ID bit 31: PDO disabled.
#define IMUQ_CANOPEN_PDO_NO_RTR 0x40000000U    ///< COB-ID bit 30: no RTR.
#define IMUQ_CANOPEN_PDO_EXTENDED 0x20000000U  ///< COB-ID bit 29: 29-bit (refused).

/// Manufacturer objects with the process data.
#define IMUQ_CANOPEN_OBJ_QUAT 0x2001U
#define IMUQ_CANOPEN_OBJ_GYRO 0x2002U
#define IMUQ_CANOPEN_OBJ_ACCEL 0x2003U
#define IMUQ_CANOPEN_OBJ_EULER 0x2004U
#define IMUQ_CANOPEN_OBJ_STATUS 0x2005U

/// One TPDO's communication and mapping parameters.
typedef struct imuq_canopen_tpdo_config {
    uint32_t cob_id;        ///< 0x180 + 0x100 k + node by default; bit 31: not valid.
    uint8_t trans_type;     ///< 0..240, 254, 255.
    uint16_t inhibit_100us; ///< minimum gap between two event-driven transmissions.
    uint16_t event_ms;      ///< event timer, ms (254/255).
    uint8_t map_count;      ///< 0..8.
    uint32_t map[IMUQ_CANOPEN_MAX_MAP]; ///< index << 16 | sub << 8 | bit length.
} imuq_canopen_tpdo_config_t;

/// Device configuration (the values a reset restores).
typedef struct imuq_canopen_config {
    uint8_t node_id;        ///< 1..127.
    uint16_t heartbeat_ms;  ///< 0x1017.
    uint32_t device_type;   ///< 0x1000.
    uint32_t vendor_id;     ///< 0x1018 sub 1..4.
    uint32_t product_code;
    uint32_t revision;
    uint32_t serial;
    bool cob_ids_follow_node; ///< true: a TPDO COB-ID of 0 means the default for node_id.
    imuq_canopen_tpdo_config_t tpdo[IMUQ_CANOPEN_TPDO_COUNT];
} imuq_canopen_config_t;

/// Defaults: node 10, heartbeat 1000 ms, device type 0, vendor 0 (set your own), product
/// 0x494D5551 ("IMUQ"), revision IMUQ_VERSION_MAJOR << 16 | MINOR, serial 0, the TPDOs of the
/// table above with COB-IDs that follow the node ID.
extern const imuq_canopen_config_t imuq_canopen_default_config;

/// Process data as sent (wire integers; see the table for scales). imuq_canopen_values_from_f32
/// (src/bus/canopen_f32.c) fills it from float values with the imuq CAN codec's rules.
typedef struct imuq_canopen_values {
    int16_t quat[4];  ///< w, x, y, z.
    int16_t gyr[3];
    int16_t acc[3];
    int16_t euler[3];
    uint16_t flags;
    uint16_t rejected;
    uint16_t errors;
} imuq_canopen_values_t;

/// Device state (caller-owned; read the fields, do not write them).
typedef struct imuq_canopen_device {
    imuq_canopen_config_t cfg;      ///< validated copy (reset restores from it).
    imuq_canopen_state_t state;
    uint16_t heartbeat_ms;          ///< 0x1017 as written.
    imuq_canopen_tpdo_config_t tpdo[IMUQ_CANOPEN_TPDO_COUNT]; ///< as written by SDO.
    imuq_canopen_values_t values;   ///< last values given to imuq_canopen_step.
    bool boot_pending;              ///< the boot-up message is due.
    bool started;                   ///< step has run once (times below are valid).
    uint64_t next_heartbeat_us;
    uint64_t next_event_us[IMUQ_CANOPEN_TPDO_COUNT];
    uint64_t last_tx_us[IMUQ_CANOPEN_TPDO_COUNT];
    bool sent_once[IMUQ_CANOPEN_TPDO_COUNT];
    uint8_t sync_count[IMUQ_CANOPEN_TPDO_COUNT];
    uint32_t last_abort;            ///< last abort code sent (0: none).
    uint32_t sdo_requests;
    uint32_t sdo_aborts;
    uint32_t tpdos_sent;
    uint8_t ready;                  ///< 1 after a successful init.
} imuq_canopen_device_t;

/// Validates cfg (node 1..127, every TPDO config as the SDO server would accept it) and
/// resets the device: state INITIALISING with the boot-up message due at the next step.
/// @return IMUQ_OK; IMUQ_ERR_NULL (*dev untouched); IMUQ_ERR_CONFIG (dev not ready).
imuq_status_t imuq_canopen_init(imuq_canopen_device_t *dev, const imuq_canopen_config_t *cfg);

/// Time step at now_us with the latest values (copied): boot-up message when due (then
/// PRE_OPERATIONAL), heartbeat when due, event-driven TPDOs when due and operational.
/// capacity >= 6 frames is always enough.
/// @return IMUQ_OK; IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT (*count 0); IMUQ_ERR_LENGTH when
///         capacity < 6 (nothing written, nothing consumed, *count 0).
imuq_status_t imuq_canopen_step(imuq_canopen_device_t *dev, uint64_t now_us,
                                const imuq_canopen_values_t *values, imuq_can_frame_t *frames,
                                size_t capacity, size_t *count);

/// Handles a received frame: NMT (0x000, 2 bytes: command, node 0 = all), SYNC (0x080:
/// synchronous TPDOs when operational), SDO requests (0x600 + node, 8 bytes; answer or abort
/// frame). Other identifiers are not for the device: IMUQ_OK with *count 0. capacity >= 4
/// frames is always enough.
/// @return IMUQ_OK (answers in frames[0..*count-1]); IMUQ_ERR_NULL; IMUQ_ERR_NOT_INIT;
///         IMUQ_ERR_LENGTH for an NMT frame that is not 2 bytes, an SDO request that is not
///         8 bytes, an extended or FD frame on one of the device's identifiers, or capacity
///         < 4 (no answer, no change); IMUQ_ERR_RANGE for an unknown NMT command (no
///         change). An SDO request refused with an abort frame returns IMUQ_OK (the abort is
///         the answer; dev->last_abort holds its code).
imuq_status_t imuq_canopen_handle_frame(imuq_canopen_device_t *dev, const imuq_can_frame_t *f,
                                        uint64_t now_us, imuq_can_frame_t *frames,
                                        size_t capacity, size_t *count);

/// Reads an object as the SDO server would (for tests and local use).
/// @return 0 with *value and *size_bytes set, or the abort code (NO_OBJECT, NO_SUBINDEX).
uint32_t imuq_canopen_od_read(const imuq_canopen_device_t *dev, uint16_t index, uint8_t sub,
                              uint32_t *value, uint8_t *size_bytes);

/// Fills values from floats (quaternion (w, x, y, z), Euler ZYX rad, rate rad/s,
/// acceleration m/s^2, with the scales of the table): rounding to nearest, ties away from
/// zero, saturating at +-32767 LSB; a non-finite component is sent as 0 (a quaternion with
/// any non-finite component as the identity); counts saturate at 65535, flags are cut to 16
/// bits. Float code, in src/bus/canopen_f32.c.
/// @return IMUQ_OK; IMUQ_INFO_SATURATED; IMUQ_INFO_REPLACED (a non-finite value replaced,
///         takes precedence, *out written); IMUQ_ERR_NULL (nothing written).
imuq_status_t imuq_canopen_values_from_f32(imuq_canopen_values_t *out, const float quat_wxyz[4],
                                           const float euler_rad[3], const float gyr_rad_s[3],
                                           const float acc_m_s2[3], uint32_t flags,
                                           uint32_t rejected, uint32_t errors);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CANOPEN_H */
