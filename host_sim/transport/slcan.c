/* host_sim: SLCAN (Lawicel) transport on a serial device or a pseudo-terminal (see
 * transport.h). */
#define _XOPEN_SOURCE 600 // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro (posix_openpt)
#define _DEFAULT_SOURCE   // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): cfmakeraw

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "transport/transport.h"

static const char k_hex[] = "0123456789ABCDEF";

size_t imuq_slcan_format(char *buf, size_t buf_len, const imuq_can_frame_t *f)
{
    size_t n = 0U;
    unsigned digits;
    unsigned i;
    if (buf == NULL || f == NULL || f->fd || f->len > 8U || !imuq_can_frame_valid(f)) {
        return 0U;
    }
    digits = f->extended ? 8U : 3U;
    if (buf_len < 1U + digits + 1U + 2U * f->len + 1U) {
        return 0U;
    }
    buf[n++] = f->extended ? 'T' : 't';
    for (i = 0U; i < digits; ++i) {
        buf[n++] = k_hex[(f->id >> (4U * (digits - 1U - i))) & 0xFU];
    }
    buf[n++] = (char)('0' + f->len);
    for (i = 0U; i < f->len; ++i) {
        buf[n++] = k_hex[f->data[i] >> 4];
        buf[n++] = k_hex[f->data[i] & 0xFU];
    }
    buf[n++] = '\r';
    if (n < buf_len) {
        buf[n] = '\0';
    }
    return n;
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    return -1;
}

int imuq_slcan_parse_line(const char *line, size_t n, imuq_can_frame_t *f, char *err,
                          size_t err_len)
{
    size_t digits;
    size_t i;
    size_t pos;
    uint32_t id = 0U;
    int len;
    if (line == NULL || f == NULL) {
        (void)snprintf(err, err_len, "no line");
        return IMUQ_TR_MALFORMED;
    }
    if (n == 0U || (line[0] != 't' && line[0] != 'T')) {
        return IMUQ_TR_END; /* a command, an acknowledgement or an empty line */
    }
    digits = (line[0] == 'T') ? 8U : 3U;
    if (n < 1U + digits + 1U) {
        (void)snprintf(err, err_len, "SLCAN frame line too short (%zu characters)", n);
        return IMUQ_TR_MALFORMED;
    }
    for (i = 0U; i < digits; ++i) {
        const int v = hexval(line[1U + i]);
        if (v < 0) {
            (void)snprintf(err, err_len, "SLCAN identifier is not hex");
            return IMUQ_TR_MALFORMED;
        }
        id = (id << 4) | (uint32_t)v;
    }
    if ((digits == 3U && id > IMUQ_CAN_MAX_STD_ID) || (digits == 8U && id > IMUQ_CAN_MAX_EXT_ID)) {
        (void)snprintf(err, err_len, "SLCAN identifier %X out of range", (unsigned)id);
        return IMUQ_TR_MALFORMED;
    }
    len = hexval(line[1U + digits]);
    if (len < 0 || len > 8) {
        (void)snprintf(err, err_len, "SLCAN length digit '%c' is not 0..8", line[1U + digits]);
        return IMUQ_TR_MALFORMED;
    }
    pos = 2U + digits;
    if (n != pos + 2U * (size_t)len && n != pos + 2U * (size_t)len + 4U) {
        (void)snprintf(err, err_len, "SLCAN data does not match length %d", len);
        return IMUQ_TR_MALFORMED;
    }
    memset(f, 0, sizeof *f);
    for (i = 0U; i < (size_t)len; ++i) {
        const int hi = hexval(line[pos + 2U * i]);
        const int lo = hexval(line[pos + 2U * i + 1U]);
        if (hi < 0 || lo < 0) {
            (void)snprintf(err, err_len, "SLCAN data is not hex");
            return IMUQ_TR_MALFORMED;
        }
        f->data[i] = (uint8_t)((hi << 4) | lo);
    }
    for (i = pos + 2U * (size_t)len; i < n; ++i) { /* the optional time stamp */
        if (hexval(line[i]) < 0) {
            (void)snprintf(err, err_len, "SLCAN time stamp is not hex");
            return IMUQ_TR_MALFORMED;
        }
    }
    f->id = id;
    f->extended = (digits == 8U);
    f->fd = false;
    f->len = (uint8_t)len;
    return IMUQ_TR_OK;
}

/* Writes all of buf. A slow reader (a pty whose client decodes in Python) gets back-pressure:
 * up to 1 s of polling before the frame counts as dropped, so that no frame of a multi-frame
 * transfer is lost to a full buffer. 0, or -1 (errno kept). */
static int write_all(int fd, const char *buf, size_t n)
{
    size_t done = 0U;
    int waits = 0;
    while (done < n) {
        const ssize_t w = write(fd, buf + done, n - done);
        if (w > 0) {
            done += (size_t)w;
            continue;
        }
        if (w < 0 && errno == EINTR) {
            continue;
        }
        if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && waits < 100) {
            struct pollfd p = {fd, POLLOUT, 0};
            ++waits;
            (void)poll(&p, 1U, 10);
            continue;
        }
        return -1;
    }
    return 0;
}

static int slcan_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us)
{
    char line[40];
    const size_t n = imuq_slcan_format(line, sizeof line, f);
    (void)ts_us;
    if (n == 0U) {
        (void)snprintf(t->err, sizeof t->err, "SLCAN cannot carry this frame (CAN FD)");
        return IMUQ_TR_ERROR;
    }
    if (write_all(t->fd, line, n) != 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK) {
            ++t->dropped;
            return IMUQ_TR_DROPPED;
        }
        (void)snprintf(t->err, sizeof t->err, "%s: write: %s", t->path, strerror(errno));
        return IMUQ_TR_ERROR;
    }
    ++t->sent;
    return IMUQ_TR_OK;
}

/* Answers a command line from the other side as an adapter would. */
static void answer_command(imuq_transport_t *t, const char *line, size_t n)
{
    const char *reply = "\r";
    if (n == 0U) {
        return; /* an empty line: never answered, so two endpoints cannot ping-pong */
    }
    switch (line[0]) {
    case 'F': reply = "F00\r"; break;
    case 'V': reply = "V0101\r"; break;
    case 'N': reply = "NIMUQ\r"; break;
    case 'z': case 'Z': case 'r': case 'R': return; /* answers and remote frames: silence */
    default: break;
    }
    (void)write_all(t->fd, reply, strlen(reply));
}

static uint64_t now_us(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000U + (uint64_t)ts.tv_nsec / 1000U;
}

/* One received byte. Returns IMUQ_TR_OK (*f filled), IMUQ_TR_MALFORMED, or IMUQ_TR_END when
 * the line is not complete yet or was not a frame. */
static int take_byte(imuq_transport_t *t, char c, imuq_can_frame_t *f, uint64_t *ts_us)
{
    size_t n;
    int rc;
    if (c != '\r' && c != '\a' && c != '\n') {
        if (t->line_len < sizeof t->line) {
            t->line[t->line_len] = c;
        }
        ++t->line_len;
        return IMUQ_TR_END;
    }
    n = t->line_len;
    t->line_len = 0U;
    if (n >= sizeof t->line) {
        (void)snprintf(t->err, sizeof t->err, "%s: SLCAN line too long", t->path);
        return IMUQ_TR_MALFORMED;
    }
    t->line[n] = '\0';
    rc = imuq_slcan_parse_line(t->line, n, f, t->err, sizeof t->err);
    if (rc == IMUQ_TR_END) {
        ++t->ignored;
        if (c == '\r') {
            answer_command(t, t->line, n);
        }
    } else if (rc == IMUQ_TR_OK) {
        ++t->received;
        *ts_us = now_us();
    }
    return rc;
}

/* Waits for input. Returns IMUQ_TR_OK (readable, or worth another read), IMUQ_TR_TIMEOUT or
 * IMUQ_TR_ERROR. */
static int wait_input(imuq_transport_t *t, int *timeout_ms)
{
    struct pollfd p = {t->fd, POLLIN, 0};
    int pr;
    if (*timeout_ms == 0) {
        return IMUQ_TR_TIMEOUT;
    }
    pr = poll(&p, 1U, *timeout_ms);
    if (pr == 0) {
        return IMUQ_TR_TIMEOUT;
    }
    if (pr < 0) {
        if (errno == EINTR) {
            return IMUQ_TR_OK;
        }
        (void)snprintf(t->err, sizeof t->err, "%s: poll: %s", t->path, strerror(errno));
        return IMUQ_TR_ERROR;
    }
    if ((p.revents & POLLHUP) != 0 && (p.revents & POLLIN) == 0) {
        /* a pty whose other side is not (or no longer) open: wait a little */
        struct timespec ts = {0, 10000000L};
        (void)nanosleep(&ts, NULL);
        if (*timeout_ms > 0) {
            *timeout_ms = (*timeout_ms > 10) ? *timeout_ms - 10 : 0;
        }
    }
    return IMUQ_TR_OK;
}

static int slcan_recv(imuq_transport_t *t, imuq_can_frame_t *f, uint64_t *ts_us, int timeout_ms)
{
    int budget = timeout_ms;
    for (;;) {
        char c;
        const ssize_t r = read(t->fd, &c, 1U);
        int rc;
        if (r == 1) {
            rc = take_byte(t, c, f, ts_us);
            if (rc != IMUQ_TR_END) {
                return rc;
            }
            continue;
        }
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EIO) {
            (void)snprintf(t->err, sizeof t->err, "%s: read: %s", t->path, strerror(errno));
            return IMUQ_TR_ERROR;
        }
        rc = wait_input(t, &budget);
        if (rc != IMUQ_TR_OK) {
            return rc;
        }
    }
}

static void slcan_close(imuq_transport_t *t)
{
    if (t->fd >= 0) {
        (void)write_all(t->fd, "C\r", 2U);
        (void)close(t->fd);
    }
    t->fd = -1;
}

static const imuq_transport_ops_t k_slcan_ops = {slcan_send, slcan_recv, slcan_close};

static int bitrate_code(uint32_t bps)
{
    static const uint32_t rates[] = {10000U, 20000U, 50000U, 100000U, 125000U,
                                     250000U, 500000U, 800000U, 1000000U};
    size_t i;
    for (i = 0U; i < sizeof rates / sizeof rates[0]; ++i) {
        if (rates[i] == bps) {
            return (int)i;
        }
    }
    return -1;
}

int imuq_slcan_open(imuq_transport_t *t, const char *device, uint32_t bitrate_bps)
{
    struct termios tio;
    char init[16];
    const int code = bitrate_code(bitrate_bps);
    memset(t, 0, sizeof *t);
    t->kind = "slcan";
    t->fd = -1;
    if (device == NULL || code < 0) {
        (void)snprintf(t->err, sizeof t->err, "SLCAN: %s",
                       device == NULL ? "no device" : "bitrate must be 10k, 20k, 50k, 100k, 125k, 250k, 500k, 800k or 1M");
        return IMUQ_TR_ERROR;
    }
    if (strncmp(device, "pty:", 4U) == 0) {
        const char *link = device + 4;
        const char *slave;
        t->fd = posix_openpt(O_RDWR | O_NOCTTY);
        if (t->fd < 0 || grantpt(t->fd) != 0 || unlockpt(t->fd) != 0 ||
            (slave = ptsname(t->fd)) == NULL) {
            (void)snprintf(t->err, sizeof t->err, "SLCAN: cannot create a pseudo-terminal: %s",
                           strerror(errno));
            if (t->fd >= 0) {
                (void)close(t->fd);
            }
            t->fd = -1;
            return IMUQ_TR_ERROR;
        }
        (void)unlink(link);
        if (symlink(slave, link) != 0) {
            (void)snprintf(t->err, sizeof t->err, "SLCAN: cannot link %s to %s: %s", link, slave,
                           strerror(errno));
            (void)close(t->fd);
            t->fd = -1;
            return IMUQ_TR_ERROR;
        }
        (void)snprintf(t->path, sizeof t->path, "%s", link);
    } else {
        t->fd = open(device, O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (t->fd < 0) {
            (void)snprintf(t->err, sizeof t->err, "SLCAN: cannot open %s: %s", device,
                           strerror(errno));
            return IMUQ_TR_ERROR;
        }
        (void)snprintf(t->path, sizeof t->path, "%s", device);
    }
    if (tcgetattr(t->fd, &tio) == 0) {
        cfmakeraw(&tio);
        (void)cfsetispeed(&tio, B115200);
        (void)cfsetospeed(&tio, B115200);
        (void)tcsetattr(t->fd, TCSANOW, &tio);
    }
    (void)fcntl(t->fd, F_SETFL, fcntl(t->fd, F_GETFL) | O_NONBLOCK);
    (void)snprintf(init, sizeof init, "C\rS%d\rO\r", code);
    (void)write_all(t->fd, init, strlen(init));
    t->ops = &k_slcan_ops;
    return IMUQ_TR_OK;
}
