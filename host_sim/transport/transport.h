/* host_sim: CAN transports behind one small send/receive interface (host code, POSIX).
 *
 * A transport moves imuq_can_frame_t frames (include/imuq/can.h) with a timestamp in
 * microseconds. Implementations:
 *   - in-memory bus (a caller-owned ring of frames; for tests),
 *   - candump -L log writer and reader ("(sec.usec) iface ID#DATA", FD "ID##FDATA"),
 *   - pcap writer (link type 227, LINKTYPE_CAN_SOCKETCAN),
 *   - Linux SocketCAN (PF_CAN, SOCK_RAW, CAN_RAW; classic or FD),
 *   - SLCAN (the Lawicel ASCII protocol of USB-CAN adapters) on a serial device or a
 *     pseudo-terminal (transport/slcan.c).
 *
 * Every open function fills a caller-owned imuq_transport_t and returns IMUQ_TR_OK or
 * IMUQ_TR_ERROR with a one-line message in t->err; imuq_transport_close() releases it (safe to
 * call on a transport that failed to open, or twice). Transports are not thread-safe. */
#ifndef IMUQ_HOST_TRANSPORT_H
#define IMUQ_HOST_TRANSPORT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "imuq/can.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Results of the transport calls. */
enum {
    IMUQ_TR_OK = 0,         /* a frame was sent / received */
    IMUQ_TR_END = 1,        /* receive: end of input (end of file, empty memory bus) */
    IMUQ_TR_TIMEOUT = 2,    /* receive: no frame within the timeout (live transports) */
    IMUQ_TR_ERROR = -1,     /* failure; message in t->err; the transport is still usable
                               only where the message says so */
    IMUQ_TR_DROPPED = -2,   /* send: the frame was dropped (bus full); counted in t->dropped */
    IMUQ_TR_MALFORMED = -3  /* receive: a malformed input line, skipped; "FILE:LINE: why" in
                               t->err; the next call goes on with the next line */
};

#define IMUQ_TR_ERR_LEN 512U

struct imuq_transport;

typedef struct imuq_transport_ops {
    int (*send)(struct imuq_transport *t, const imuq_can_frame_t *f, uint64_t ts_us);
    /* timeout_ms < 0: wait forever; only live transports wait. */
    int (*recv)(struct imuq_transport *t, imuq_can_frame_t *f, uint64_t *ts_us, int timeout_ms);
    void (*close)(struct imuq_transport *t);
} imuq_transport_ops_t;

/* The in-memory bus: a FIFO of frames in caller-owned storage. */
typedef struct imuq_mem_bus {
    imuq_can_frame_t *frames; /* capacity entries */
    uint64_t *ts_us;          /* capacity entries */
    size_t capacity;
    size_t head; /* next to read */
    size_t count;
} imuq_mem_bus_t;

typedef struct imuq_transport {
    const char *kind;                /* "mem", "candump", "pcap", "socketcan" */
    const imuq_transport_ops_t *ops; /* NULL: closed or never opened */
    uint64_t sent;     /* frames sent */
    uint64_t dropped;  /* frames dropped (bus full, ENOBUFS after retries) */
    uint64_t received; /* frames received */
    uint64_t retries;  /* SocketCAN: ENOBUFS retries (successful or not) */
    /* implementation state */
    FILE *file;
    imuq_mem_bus_t *bus;
    unsigned long line_no; /* candump reader: lines read */
    int fd;
    bool own_file;  /* close file on close (false for stdin/stdout) */
    bool fd_frames; /* SocketCAN: CAN FD enabled */
    char iface[32];
    char path[192];
    char err[IMUQ_TR_ERR_LEN]; /* the last error, one line */
    char line[40];  /* SLCAN: the line being received */
    size_t line_len;
    uint64_t ignored; /* SLCAN: lines that were not frames (commands, acks) */
} imuq_transport_t;

/* Generic calls: dispatch to the transport; IMUQ_TR_ERROR on a closed transport. */
int imuq_transport_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us);
int imuq_transport_recv(imuq_transport_t *t, imuq_can_frame_t *f, uint64_t *ts_us,
                        int timeout_ms);
void imuq_transport_close(imuq_transport_t *t);

/* true when f is a well-formed frame: id within 11/29 bits, len valid for classic/FD. */
bool imuq_can_frame_valid(const imuq_can_frame_t *f);
/* Length code <-> payload length: 0..8 classic, FD 9..15 -> 12,16,20,24,32,48,64. */
uint8_t imuq_can_len_to_dlc(uint8_t len);
uint8_t imuq_can_dlc_to_len(uint8_t dlc);

/* ---- in-memory --------------------------------------------------------------------------- */
/* Initialises bus over caller storage (frames[capacity], ts_us[capacity]). */
void imuq_mem_bus_init(imuq_mem_bus_t *bus, imuq_can_frame_t *frames, uint64_t *ts_us,
                       size_t capacity);
/* A transport on bus: send appends (IMUQ_TR_DROPPED when full), recv takes the oldest
 * (IMUQ_TR_END when empty). Several transports may share one bus. */
int imuq_mem_open(imuq_transport_t *t, imuq_mem_bus_t *bus);

/* ---- candump -L log ----------------------------------------------------------------------- */
/* Formats one log line without newline: "(1700000000.000000) vcan0 123#E803F0FF" (standard
 * IDs 3 hex digits, extended 8, data upper-case hex; FD "123##0<data>", flags nibble 0).
 * Returns the length written, or 0 when buf is too small or f is invalid. */
size_t imuq_candump_format(char *buf, size_t buf_len, const imuq_can_frame_t *f,
                           uint64_t ts_us, const char *iface);
/* Parses one log line (trailing newline/spaces allowed). Accepts, as can-utils does, IDs of
 * exactly 3 hex digits as standard (<= 0x7FF) and 8 as extended (<= 0x1FFFFFFF), "ID#DATA" (0..8 bytes, "R" for remote frames is rejected),
 * "ID##F<data>" FD with F one hex flags nibble and a valid FD length. iface may be NULL.
 * Returns IMUQ_TR_OK, or IMUQ_TR_MALFORMED with the reason in err (no line number). */
int imuq_candump_parse_line(const char *line, imuq_can_frame_t *f, uint64_t *ts_us,
                            char *iface, size_t iface_len, char *err, size_t err_len);
/* Writer on path ("-": stdout); frames are logged with interface name iface. */
int imuq_candump_open_write(imuq_transport_t *t, const char *path, const char *iface);
/* Reader on path ("-": stdin). Blank lines and lines starting with '#' are skipped; a
 * malformed line gives IMUQ_TR_MALFORMED with "PATH:LINE: reason". */
int imuq_candump_open_read(imuq_transport_t *t, const char *path);

/* ---- pcap (LINKTYPE_CAN_SOCKETCAN = 227) -------------------------------------------------- */
#define IMUQ_PCAP_LINKTYPE_CAN_SOCKETCAN 227U
#define IMUQ_PCAP_GLOBAL_HEADER_LEN 24U
#define IMUQ_PCAP_RECORD_HEADER_LEN 16U
/* The 24-byte global header: magic a1b2c3d4 written little-endian (d4 c3 b2 a1), version
 * 2.4, zone 0, sigfigs 0, snaplen 65535, network 227. */
void imuq_pcap_global_header(uint8_t out[IMUQ_PCAP_GLOBAL_HEADER_LEN]);
/* One record: 16-byte record header (ts sec, usec, incl_len, orig_len; little-endian) then
 * the SocketCAN frame: CAN ID big-endian with 0x80000000 set for extended IDs, length byte,
 * FD flags byte (CANFD_FDF 0x04 for FD frames, else 0), two reserved zero bytes, then the data
 * padded with zeros to 8 bytes (classic: 16-byte frame) or 64 (FD: 72-byte frame).
 * Returns the bytes written (32 or 88), or 0 when out_len is too small or f is invalid. */
size_t imuq_pcap_record(uint8_t *out, size_t out_len, const imuq_can_frame_t *f,
                        uint64_t ts_us);
int imuq_pcap_open_write(imuq_transport_t *t, const char *path);

/* ---- SocketCAN ---------------------------------------------------------------------------- */
/* Opens a raw CAN socket bound to iface. fd_frames: check the interface MTU (SIOCGIFMTU must
 * be CANFD_MTU) and enable CAN_RAW_FD_FRAMES. Errors (in t->err):
 *   "SocketCAN unavailable: this kernel has no AF_CAN support"
 *   "interface vcan0 not found — create it with: ip link add dev vcan0 type vcan && ip link set up vcan0"
 *   "interface vcan0 is not CAN FD capable (MTU 16) — set it with: ip link set vcan0 mtu 72"
 * send: writes one frame and checks the whole frame was written; on ENOBUFS polls (10 ms) and
 * retries up to IMUQ_SOCKETCAN_RETRIES times, then returns IMUQ_TR_DROPPED (counted).
 * recv: waits up to timeout_ms with poll; timestamps from the host clock. */
#define IMUQ_SOCKETCAN_RETRIES 50
int imuq_socketcan_open(imuq_transport_t *t, const char *iface, bool fd_frames);
/* ---- SLCAN (Lawicel) ------------------------------------------------------------------------ */
/* One frame as an SLCAN line with its CR: "t1238112233...\r" (11-bit: 3 hex digits of ID),
 * "T1234ABCD8...\r" (29-bit: 8 digits), then one length digit 0..8 and 2 hex digits per
 * byte, upper case. Returns the length written (without a NUL, which is added when room), or
 * 0 for an FD frame (SLCAN has no standard FD form), an invalid frame or a small buffer. */
size_t imuq_slcan_format(char *buf, size_t buf_len, const imuq_can_frame_t *f);
/* Parses one line without its CR. Returns IMUQ_TR_OK (a frame in *f), IMUQ_TR_END for a
 * line that is not a frame (a command such as "S6" or "O", an adapter answer "z", an empty
 * line: skip it), or IMUQ_TR_MALFORMED with the reason in err (bad hex, length digit > 8,
 * data not matching the length, an ID past 11 / 29 bits). A 4-digit time stamp after the
 * data is accepted and ignored. */
int imuq_slcan_parse_line(const char *line, size_t n, imuq_can_frame_t *f, char *err,
                          size_t err_len);
/* Opens device (a tty, e.g. /dev/ttyACM0: raw mode, 115200 baud) or, for "pty:LINK", a new
 * pseudo-terminal whose other side is linked as LINK (a symbolic link, replaced) so that
 * another program (python-can, the dronecan package) can open it. Sends "C", "S<n>" for
 * bitrate_bps (10k..1M) and "O". Commands received from the other side are answered as an
 * adapter would ("\r"; "F" -> "F00", "V" -> "V0101", "N" -> "NIMUQ"), so that host software
 * that waits for acknowledgements works against it; frames are delivered by recv.
 * send writes one line (EAGAIN: polls up to 1 s, then IMUQ_TR_DROPPED); recv waits up to
 * timeout_ms. FD frames are refused (IMUQ_TR_ERROR). */
int imuq_slcan_open(imuq_transport_t *t, const char *device, uint32_t bitrate_bps);

/* true when this kernel can create AF_CAN sockets; else reason (if non-NULL) is filled. */
bool imuq_socketcan_available(char *reason, size_t reason_len);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_TRANSPORT_H */
