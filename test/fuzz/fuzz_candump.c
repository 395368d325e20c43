/* libFuzzer target: the candump -L log line parser of host_sim (transport.h).
 *
 * The input is one line (any bytes; a NUL ends it, as it would a C string) placed at the end
 * of an exact-size heap block, so ASan sees any read past its terminator, plus two bytes that
 * choose the sizes of the iface and error buffers (1..64).
 * Properties: the parser returns IMUQ_TR_OK or IMUQ_TR_MALFORMED; the error message and the
 * interface name are NUL-terminated inside their buffers; an accepted frame is valid (classic
 * len <= 8, FD len one of 0..8,12,16,20,24,32,48,64, standard ID <= 0x7FF, extended <=
 * 0x1FFFFFFF, bytes past len zero), and formatting it and parsing the result gives the same
 * frame and timestamp back.
 *
 * fuzz-needs: imuq_candump_parse_line imuq_candump_format
 * fuzz-host: yes
 * fuzz-args: -max_len=512 */
#include "fuzz_util.h"

#include "transport/transport.h"

static int fd_len_ok(unsigned len)
{
    return len <= 8U || len == 12U || len == 16U || len == 20U || len == 24U || len == 32U ||
           len == 48U || len == 64U;
}

static void check_frame(const imuq_can_frame_t *f, const char *line)
{
    unsigned i;
    FZ_CHECK(f->fd ? fd_len_ok(f->len) : f->len <= 8U, "accepted len %u (fd %d) from '%s'",
             (unsigned)f->len, (int)f->fd, line);
    FZ_CHECK(f->id <= (f->extended ? 0x1FFFFFFFU : 0x7FFU), "accepted id %x (ext %d) from '%s'",
             (unsigned)f->id, (int)f->extended, line);
    for (i = f->len; i < IMUQ_CAN_MAX_DLEN; ++i) {
        FZ_CHECK(f->data[i] == 0U, "byte %u past len is %02x from '%s'", i, (unsigned)f->data[i],
                 line);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t iface_len;
    size_t err_len;
    char *line;
    char *iface;
    char *err;
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    int rc;
    if (size < 2U) {
        return 0;
    }
    iface_len = 1U + data[0] % 64U;
    err_len = 1U + data[1] % 64U;
    line = malloc(size - 2U + 1U);
    iface = malloc(iface_len);
    err = malloc(err_len);
    FZ_CHECK(line != NULL && iface != NULL && err != NULL, "malloc");
    memcpy(line, data + 2, size - 2U);
    line[size - 2U] = '\0';
    memset(&f, 0x5A, sizeof f);
    memset(iface, 'x', iface_len);
    memset(err, 'x', err_len);
    rc = imuq_candump_parse_line(line, &f, &ts, iface, iface_len, err, err_len);
    FZ_CHECK(rc == IMUQ_TR_OK || rc == IMUQ_TR_MALFORMED, "parse returned %d", rc);
    if (rc == IMUQ_TR_MALFORMED) {
        FZ_CHECK(memchr(err, '\0', err_len) != NULL, "error message not terminated in %zu bytes",
                 err_len);
    } else {
        char buf[256];
        imuq_can_frame_t g;
        uint64_t ts2 = 0U;
        size_t n;
        FZ_CHECK(memchr(iface, '\0', iface_len) != NULL, "iface not terminated in %zu bytes",
                 iface_len);
        check_frame(&f, line);
        n = imuq_candump_format(buf, sizeof buf, &f, ts, iface[0] != '\0' ? iface : "can0");
        FZ_CHECK(n > 0U && n < sizeof buf && strlen(buf) == n, "format of an accepted frame: %zu",
                 n);
        memset(&g, 0, sizeof g);
        rc = imuq_candump_parse_line(buf, &g, &ts2, NULL, 0U, err, err_len);
        FZ_CHECK(rc == IMUQ_TR_OK && ts2 == ts && g.id == f.id && g.extended == f.extended &&
                     g.fd == f.fd && g.len == f.len && memcmp(g.data, f.data, sizeof g.data) == 0,
                 "round trip of '%s' via '%s' failed (rc %d)", line, buf, rc);
    }
    /* A NULL iface buffer is allowed by the header. */
    (void)imuq_candump_parse_line(line, &f, &ts, NULL, 0U, err, err_len);
    free(line);
    free(iface);
    free(err);
    return 0;
}
