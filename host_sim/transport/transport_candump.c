/* host_sim: candump -L log format, writer and line-numbered reader.
 *
 *   (1700000000.000000) vcan0 123#E803F0FFD00730F8       classic, standard ID (3 hex digits)
 *   (1700000000.005000) vcan0 18FF0102#0102              classic, extended ID (8 hex digits)
 *   (1700000000.010000) vcan0 124##0<64 bytes in hex>    CAN FD, flags nibble 0
 */
#define _POSIX_C_SOURCE 200809L // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "transport/transport.h"

static const char k_hex[] = "0123456789ABCDEF";

size_t imuq_candump_format(char *buf, size_t buf_len, const imuq_can_frame_t *f,
                           uint64_t ts_us, const char *iface)
{
    int n;
    size_t pos;
    uint8_t i;
    if (buf == NULL || f == NULL || !imuq_can_frame_valid(f)) {
        return 0U;
    }
    n = snprintf(buf, buf_len, "(%llu.%06llu) %s %0*lX#%s",
                 (unsigned long long)(ts_us / 1000000U), (unsigned long long)(ts_us % 1000000U),
                 (iface != NULL && iface[0] != '\0') ? iface : "can0", f->extended ? 8 : 3,
                 (unsigned long)f->id, f->fd ? "#0" : "");
    if (n < 0 || (size_t)n >= buf_len) {
        return 0U;
    }
    pos = (size_t)n;
    if (pos + 2U * (size_t)f->len + 1U > buf_len) {
        return 0U;
    }
    for (i = 0U; i < f->len; ++i) {
        buf[pos++] = k_hex[(f->data[i] >> 4) & 15U];
        buf[pos++] = k_hex[f->data[i] & 15U];
    }
    buf[pos] = '\0';
    return pos;
}

static int hex_value(char c)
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

static int fail(char *err, size_t err_len, const char *msg, const char *detail)
{
    if (err != NULL && err_len > 0U) {
        (void)snprintf(err, err_len, "%s%s", msg, detail);
    }
    return IMUQ_TR_MALFORMED;
}

/* "(sec.frac)": returns NULL and advances *pp, or the reason. */
static const char *parse_timestamp(const char **pp, uint64_t *ts_us)
{
    const char *p = *pp;
    unsigned long long sec = 0U;
    unsigned long long frac = 0U;
    int digits = 0;
    int frac_digits = 0;
    if (*p != '(') {
        return "expected '(' and a timestamp at the start of the line";
    }
    ++p;
    for (; *p >= '0' && *p <= '9'; ++p, ++digits) {
        if (digits >= 12) {
            return "timestamp seconds too large";
        }
        sec = sec * 10U + (unsigned long long)(*p - '0');
    }
    if (digits == 0 || *p != '.') {
        return "bad timestamp: expected (seconds.microseconds)";
    }
    for (++p; *p >= '0' && *p <= '9'; ++p, ++frac_digits) {
        if (frac_digits < 6) {
            frac = frac * 10U + (unsigned long long)(*p - '0');
        }
    }
    if (frac_digits == 0 || frac_digits > 9 || *p != ')') {
        return "bad timestamp: expected (seconds.microseconds)";
    }
    for (digits = frac_digits; digits < 6; ++digits) {
        frac *= 10U;
    }
    *ts_us = sec * 1000000U + frac;
    *pp = p + 1;
    return NULL;
}

/* " iface ": returns NULL, the name and its length, and advances *pp; or the reason. */
static const char *parse_iface(const char **pp, const char **name, size_t *name_len)
{
    const char *p = *pp;
    if (*p != ' ') {
        return "expected a space and an interface name after the timestamp";
    }
    while (*p == ' ') {
        ++p;
    }
    *name = p;
    while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') {
        ++p;
    }
    *name_len = (size_t)(p - *name);
    if (*name_len == 0U || *p != ' ') {
        return "missing interface name or frame";
    }
    while (*p == ' ') {
        ++p;
    }
    *pp = p;
    return NULL;
}

/* "ID#": 3 hex digits standard, 8 extended. */
static const char *parse_id(const char **pp, imuq_can_frame_t *fr)
{
    const char *p = *pp;
    uint32_t id = 0U;
    int id_digits = 0;
    for (; hex_value(*p) >= 0; ++p, ++id_digits) {
        if (id_digits >= 8) {
            return "CAN ID must have 3 (standard) or 8 (extended) hex digits";
        }
        id = (id << 4) | (uint32_t)hex_value(*p);
    }
    if (id_digits == 0) {
        return "missing CAN ID";
    }
    if (*p != '#') {
        return "expected '#' after the CAN ID";
    }
    if (id_digits != 3 && id_digits != 8) {
        return "CAN ID must have 3 (standard) or 8 (extended) hex digits";
    }
    fr->extended = (id_digits == 8);
    if (!fr->extended && id > 0x7FFU) {
        return "standard CAN ID above 0x7FF";
    }
    if (fr->extended && id > 0x1FFFFFFFU) {
        return "extended CAN ID above 0x1FFFFFFF";
    }
    fr->id = id;
    *pp = p + 1;
    return NULL;
}

/* After "ID#": "DATA" classic, "#F" + DATA for FD; bytes may be separated by '.'. */
static const char *parse_data(const char **pp, imuq_can_frame_t *fr)
{
    const char *p = *pp;
    if (*p == '#') {
        if (hex_value(p[1]) < 0) {
            return "CAN FD frame: expected a flags nibble after '##'";
        }
        fr->fd = true;
        p += 2;
    } else if (*p == 'R' || *p == 'r') {
        return "remote (RTR) frames are not supported";
    }
    for (;;) {
        int hi;
        int lo;
        if (*p == '.') {
            ++p;
            continue;
        }
        hi = hex_value(*p);
        if (hi < 0) {
            break;
        }
        lo = hex_value(p[1]);
        if (lo < 0) {
            return "odd number of hex digits in the data";
        }
        if (fr->len >= (fr->fd ? 64U : 8U)) {
            return fr->fd ? "CAN FD data longer than 64 bytes"
                          : "classic CAN data longer than 8 bytes";
        }
        fr->data[fr->len++] = (uint8_t)((hi << 4) | lo);
        p += 2;
    }
    if (*p == '_') {
        return "DLC suffix (_N) not supported";
    }
    *pp = p;
    return NULL;
}

int imuq_candump_parse_line(const char *line, imuq_can_frame_t *f, uint64_t *ts_us,
                            char *iface, size_t iface_len, char *err, size_t err_len)
{
    const char *p = line;
    const char *name = NULL;
    size_t name_len = 0U;
    uint64_t ts = 0U;
    imuq_can_frame_t fr;
    const char *why;

    if (line == NULL || f == NULL || ts_us == NULL) {
        return fail(err, err_len, "no line", "");
    }
    memset(&fr, 0, sizeof fr);
    why = parse_timestamp(&p, &ts);
    if (why == NULL) {
        why = parse_iface(&p, &name, &name_len);
    }
    if (why == NULL) {
        why = parse_id(&p, &fr);
    }
    if (why == NULL) {
        why = parse_data(&p, &fr);
    }
    if (why != NULL) {
        return fail(err, err_len, why, "");
    }
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') {
        ++p;
    }
    if (*p != '\0') {
        char what[24];
        (void)snprintf(what, sizeof what, " near '%.8s'", p);
        return fail(err, err_len, "unexpected characters in the frame", what);
    }
    if (fr.fd && !imuq_can_frame_valid(&fr)) {
        char what[40];
        (void)snprintf(what, sizeof what, " (%u bytes)", (unsigned)fr.len);
        return fail(err, err_len, "not a valid CAN FD length", what);
    }
    if (iface != NULL && iface_len > 0U) {
        size_t n = (name_len < iface_len - 1U) ? name_len : iface_len - 1U;
        memcpy(iface, name, n);
        iface[n] = '\0';
    }
    *f = fr;
    *ts_us = ts;
    return IMUQ_TR_OK;
}

/* ---- writer --------------------------------------------------------------------------------- */

static int log_send(imuq_transport_t *t, const imuq_can_frame_t *f, uint64_t ts_us)
{
    char line[256];
    size_t n = imuq_candump_format(line, sizeof line, f, ts_us, t->iface);
    if (n == 0U) {
        (void)snprintf(t->err, sizeof t->err, "cannot format frame");
        return IMUQ_TR_ERROR;
    }
    if (fprintf(t->file, "%s\n", line) < 0) {
        (void)snprintf(t->err, sizeof t->err, "%s: write failed: %s", t->path, strerror(errno));
        return IMUQ_TR_ERROR;
    }
    ++t->sent;
    return IMUQ_TR_OK;
}

static void log_close(imuq_transport_t *t)
{
    if (t->file != NULL) {
        if (t->own_file) {
            (void)fclose(t->file);
        } else {
            (void)fflush(t->file);
        }
        t->file = NULL;
    }
}

static const imuq_transport_ops_t k_log_write_ops = {log_send, NULL, log_close};

static void base_init(imuq_transport_t *t, const char *kind, const char *path)
{
    memset(t, 0, sizeof *t);
    t->fd = -1;
    t->kind = kind;
    (void)snprintf(t->path, sizeof t->path, "%s", (path != NULL) ? path : "");
}

int imuq_candump_open_write(imuq_transport_t *t, const char *path, const char *iface)
{
    base_init(t, "candump", path);
    (void)snprintf(t->iface, sizeof t->iface, "%s",
                   (iface != NULL && iface[0] != '\0') ? iface : "can0");
    if (path == NULL) {
        (void)snprintf(t->err, sizeof t->err, "no log file name");
        return IMUQ_TR_ERROR;
    }
    if (strcmp(path, "-") == 0) {
        t->file = stdout;
    } else {
        t->file = fopen(path, "w");
        t->own_file = true;
        if (t->file == NULL) {
            (void)snprintf(t->err, sizeof t->err, "%s: cannot create: %s", path,
                           strerror(errno));
            return IMUQ_TR_ERROR;
        }
    }
    t->ops = &k_log_write_ops;
    return IMUQ_TR_OK;
}

/* ---- reader --------------------------------------------------------------------------------- */

/* Reads one line (without its newline) into buf. Returns 1 for a line, 0 at the end of the
 * file, -1 on a read error. *nul is set when the line held a NUL byte, *too_long when it did
 * not fit (the rest of that line, up to its newline, is consumed either way, so one bad line
 * never costs the next one). fgets cannot tell a NUL from the end of the line. */
static int read_log_line(FILE *fp, char *buf, size_t cap, bool *nul, bool *too_long)
{
    size_t n = 0U;
    int c = getc(fp);
    *nul = false;
    *too_long = false;
    if (c == EOF) {
        return ferror(fp) ? -1 : 0;
    }
    while (c != EOF && c != '\n') {
        if (c == '\0') {
            *nul = true;
        } else if (n + 1U < cap) {
            buf[n++] = (char)c;
        } else {
            *too_long = true;
        }
        c = getc(fp);
    }
    buf[n] = '\0';
    return (c == EOF && ferror(fp)) ? -1 : 1;
}

static int log_recv(imuq_transport_t *t, imuq_can_frame_t *f, uint64_t *ts_us, int timeout_ms)
{
    char line[512];
    (void)timeout_ms;
    for (;;) {
        char why[160];
        bool nul;
        bool too_long;
        int rc = read_log_line(t->file, line, sizeof line, &nul, &too_long);
        if (rc <= 0) {
            if (rc < 0) {
                (void)snprintf(t->err, sizeof t->err, "%s: read error: %s", t->path,
                               strerror(errno));
                return IMUQ_TR_ERROR;
            }
            return IMUQ_TR_END;
        }
        ++t->line_no;
        if (nul || too_long) {
            (void)snprintf(t->err, sizeof t->err, "%s:%lu: %s", t->path, t->line_no,
                           nul ? "NUL byte in the line" : "line too long");
            return IMUQ_TR_MALFORMED;
        }
        if (line[0] == '\r' || line[0] == '#' || line[0] == '\0') {
            continue;
        }
        rc = imuq_candump_parse_line(line, f, ts_us, t->iface, sizeof t->iface, why, sizeof why);
        if (rc != IMUQ_TR_OK) {
            (void)snprintf(t->err, sizeof t->err, "%s:%lu: %s", t->path, t->line_no, why);
            return IMUQ_TR_MALFORMED;
        }
        ++t->received;
        return IMUQ_TR_OK;
    }
}

static const imuq_transport_ops_t k_log_read_ops = {NULL, log_recv, log_close};

int imuq_candump_open_read(imuq_transport_t *t, const char *path)
{
    base_init(t, "candump", path);
    if (path == NULL) {
        (void)snprintf(t->err, sizeof t->err, "no log file name");
        return IMUQ_TR_ERROR;
    }
    if (strcmp(path, "-") == 0) {
        t->file = stdin;
        (void)snprintf(t->path, sizeof t->path, "<stdin>");
    } else {
        t->file = fopen(path, "r");
        t->own_file = true;
        if (t->file == NULL) {
            (void)snprintf(t->err, sizeof t->err, "%s: cannot open: %s", path, strerror(errno));
            return IMUQ_TR_ERROR;
        }
    }
    t->ops = &k_log_read_ops;
    return IMUQ_TR_OK;
}
