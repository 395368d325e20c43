/* host_sim: replay CSV reader (see imu_csv.h). */
#include "sim/imu_csv.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static void set_err(imuq_csv_t *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void set_err(imuq_csv_t *c, const char *fmt, ...)
{
    va_list ap;
    int n = snprintf(c->err, sizeof c->err, "%s:%lu: ", c->name, c->line);
    if (n < 0 || (size_t)n >= sizeof c->err) {
        n = 0;
    }
    va_start(ap, fmt);
    (void)vsnprintf(c->err + n, sizeof c->err - (size_t)n, fmt, ap);
    va_end(ap);
}

/* Reads one line into c->buf (without the newline and a trailing '\r'). Returns 1, 0 at end
 * of file, -1 on error. */
static int read_line(imuq_csv_t *c)
{
    size_t len = 0;
    int ch;
    if (c->buf == NULL) {
        c->cap = 256;
        c->buf = malloc(c->cap);
        if (c->buf == NULL) {
            set_err(c, "out of memory");
            return -1;
        }
    }
    ch = getc(c->fp);
    if (ch == EOF) {
        if (ferror(c->fp)) {
            set_err(c, "read error: %s", strerror(errno));
            return -1;
        }
        return 0;
    }
    c->line++;
    while (ch != EOF && ch != '\n') {
        if (ch == '\0') {
            set_err(c, "NUL byte in the line");
            return -1;
        }
        if (len + 1 >= c->cap) {
            char *nb = realloc(c->buf, c->cap * 2);
            if (nb == NULL) {
                set_err(c, "out of memory");
                return -1;
            }
            c->buf = nb;
            c->cap *= 2;
        }
        c->buf[len++] = (char)ch;
        ch = getc(c->fp);
    }
    if (ch == EOF && ferror(c->fp)) {
        set_err(c, "read error: %s", strerror(errno));
        return -1;
    }
    if (len > 0 && c->buf[len - 1] == '\r') {
        len--;
    }
    c->buf[len] = '\0';
    return 1;
}

/* Splits buf in place at commas into out[]; returns the number of fields (or max + 1 when
 * there are more than max). */
static size_t split(char *buf, const char **out, size_t max)
{
    size_t n = 0;
    char *p = buf;
    for (;;) {
        char *comma = strchr(p, ',');
        if (n < max) {
            out[n] = p;
        }
        n++;
        if (comma == NULL) {
            break;
        }
        *comma = '\0';
        p = comma + 1;
    }
    return n;
}

static int is_blank(const char *s)
{
    while (*s == ' ' || *s == '\t') {
        s++;
    }
    return *s == '\0';
}

/* Strips leading and trailing blanks of a header name in place. */
static const char *trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t') {
        s++;
    }
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t')) {
        *--e = '\0';
    }
    return s;
}

int imuq_csv_open(imuq_csv_t *c, const char *path)
{
    int r;
    size_t i;
    size_t j;
    size_t n;
    memset(c, 0, sizeof *c);
    c->name = (strcmp(path, "-") == 0) ? "<stdin>" : path;
    if (strcmp(path, "-") == 0) {
        c->fp = stdin;
        c->owns_fp = false;
    } else {
        c->fp = fopen(path, "r");
        if (c->fp == NULL) {
            (void)snprintf(c->err, sizeof c->err, "%s: cannot open: %s", path, strerror(errno));
            return -1;
        }
        c->owns_fp = true;
    }
    do {
        r = read_line(c);
    } while (r == 1 && is_blank(c->buf));
    if (r != 1) {
        if (r == 0) {
            set_err(c, "empty file (no header line)");
        }
        return -1;
    }
    c->header_line = c->line;
    c->hdr_buf = c->buf; /* keep the header line; rows get a new buffer */
    c->buf = NULL;
    c->cap = 0;
    n = split(c->hdr_buf, c->col, IMUQ_CSV_MAX_COLS);
    if (n > IMUQ_CSV_MAX_COLS) {
        set_err(c, "header has %zu columns (at most %d supported)", n, IMUQ_CSV_MAX_COLS);
        return -1;
    }
    for (i = 0; i < n; ++i) {
        c->col[i] = trim(c->hdr_buf + (c->col[i] - c->hdr_buf));
        if (c->col[i][0] == '\0') {
            set_err(c, "header column %zu has an empty name", i + 1);
            return -1;
        }
        for (j = 0; j < i; ++j) {
            if (strcmp(c->col[i], c->col[j]) == 0) {
                set_err(c, "header names column '%s' twice", c->col[i]);
                return -1;
            }
        }
    }
    c->ncols = n;
    return 0;
}

int imuq_csv_column(const imuq_csv_t *c, const char *name)
{
    size_t i;
    for (i = 0; i < c->ncols; ++i) {
        if (strcmp(c->col[i], name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

int imuq_csv_require(imuq_csv_t *c, const char *const *names, size_t n, int *idx)
{
    size_t i;
    size_t len = 0;
    int missing = 0;
    char list[IMUQ_CSV_ERR_LEN / 2];
    list[0] = '\0';
    for (i = 0; i < n; ++i) {
        idx[i] = imuq_csv_column(c, names[i]);
        if (idx[i] < 0) {
            int w = snprintf(list + len, sizeof list - len, "%s%s", missing ? ", " : "", names[i]);
            if (w > 0 && len + (size_t)w < sizeof list) {
                len += (size_t)w;
            }
            missing++;
        }
    }
    if (missing) {
        unsigned long save = c->line;
        c->line = c->header_line;
        set_err(c, "missing column%s: %s", missing > 1 ? "s" : "", list);
        c->line = save;
        return -1;
    }
    return 0;
}

int imuq_csv_next(imuq_csv_t *c)
{
    int r;
    size_t n;
    do {
        r = read_line(c);
    } while (r == 1 && is_blank(c->buf));
    if (r != 1) {
        return r;
    }
    n = split(c->buf, c->field, IMUQ_CSV_MAX_COLS);
    if (n != c->ncols) {
        set_err(c, "%zu fields, the header has %zu", n, c->ncols);
        return -1;
    }
    return 1;
}

int imuq_csv_get(imuq_csv_t *c, int col, double *out)
{
    const char *s;
    char *end;
    double v;
    if (col < 0 || (size_t)col >= c->ncols) {
        set_err(c, "no column %d", col);
        return -1;
    }
    s = c->field[col];
    errno = 0;
    v = strtod(s, &end);
    while (*end == ' ' || *end == '\t') {
        end++;
    }
    if (end == s || *end != '\0' || is_blank(s)) {
        set_err(c, "column '%s': '%s' is not a number", c->col[col], s);
        return -1;
    }
    *out = v;
    return 0;
}

void imuq_csv_close(imuq_csv_t *c)
{
    if (c->fp != NULL && c->owns_fp) {
        (void)fclose(c->fp);
    }
    c->fp = NULL;
    free(c->buf);
    c->buf = NULL;
    free(c->hdr_buf);
    c->hdr_buf = NULL;
    c->ncols = 0;
}

/* ---- replay format ----------------------------------------------------------------------- */
static const char *const k_names[15] = {"t",  "gx", "gy", "gz", "ax", "ay", "az", "mx",
                                        "my", "mz", "qw", "qx", "qy", "qz", "moving"};

int imuq_imu_csv_open(imuq_imu_csv_t *r, const char *path)
{
    int i;
    int nmag = 0;
    int ntruth = 0;
    memset(r, 0, sizeof *r);
    if (imuq_csv_open(&r->csv, path) != 0) {
        return -1;
    }
    if (imuq_csv_require(&r->csv, k_names, 7, r->col) != 0) {
        return -1;
    }
    for (i = 7; i < 15; ++i) {
        r->col[i] = imuq_csv_column(&r->csv, k_names[i]);
        if (i < 10) {
            nmag += r->col[i] >= 0;
        } else {
            ntruth += r->col[i] >= 0;
        }
    }
    if (nmag != 0 && nmag != 3) {
        (void)imuq_csv_require(&r->csv, k_names + 7, 3, r->col + 7);
        return -1;
    }
    if (ntruth != 0 && ntruth != 5) {
        (void)imuq_csv_require(&r->csv, k_names + 10, 5, r->col + 10);
        return -1;
    }
    r->has_mag = nmag == 3;
    r->has_truth = ntruth == 5;
    return 0;
}

int imuq_imu_csv_read(imuq_imu_csv_t *r, imuq_imu_row_t *row)
{
    double v[15];
    int i;
    const int st = imuq_csv_next(&r->csv);
    if (st != 1) {
        return st;
    }
    for (i = 0; i < 15; ++i) {
        v[i] = 0.0;
        if (r->col[i] >= 0 && imuq_csv_get(&r->csv, r->col[i], &v[i]) != 0) {
            return -1;
        }
    }
    /* sensor values may be NaN (dropouts: the filter rejects those samples), time may not */
    if (!isfinite(v[0])) {
        set_err(&r->csv, "column 't' is not finite");
        return -1;
    }
    row->t = v[0];
    for (i = 0; i < 3; ++i) {
        row->gyr[i] = (float)v[1 + i];
        row->acc[i] = (float)v[4 + i];
        row->mag[i] = (float)v[7 + i];
    }
    if (r->has_truth) {
        for (i = 0; i < 4; ++i) {
            row->truth[i] = v[10 + i];
        }
        if (!(fabs(v[14]) < 1e-9 || fabs(v[14] - 1.0) < 1e-9)) {
            set_err(&r->csv, "column 'moving' must be 0 or 1");
            return -1;
        }
        row->moving = v[14] > 0.5;
    } else {
        for (i = 0; i < 4; ++i) {
            row->truth[i] = (double)NAN;
        }
        row->moving = 0;
    }
    row->line = r->csv.line;
    return 1;
}

void imuq_imu_csv_close(imuq_imu_csv_t *r)
{
    imuq_csv_close(&r->csv);
}

int imuq_imu_csv_load(const char *path, imuq_imu_data_t *out, char *err, size_t err_len)
{
    imuq_imu_csv_t r;
    size_t cap = 0;
    int st;
    memset(out, 0, sizeof *out);
    if (imuq_imu_csv_open(&r, path) != 0) {
        (void)snprintf(err, err_len, "%s", r.csv.err);
        imuq_imu_csv_close(&r);
        return -1;
    }
    out->has_mag = r.has_mag;
    out->has_truth = r.has_truth;
    for (;;) {
        if (out->n == cap) {
            size_t ncap = cap ? cap * 2 : 4096;
            imuq_imu_row_t *nr = realloc(out->rows, ncap * sizeof *nr);
            if (nr == NULL) {
                (void)snprintf(err, err_len, "%s: out of memory", path);
                st = -1;
                break;
            }
            out->rows = nr;
            cap = ncap;
        }
        st = imuq_imu_csv_read(&r, &out->rows[out->n]);
        if (st != 1) {
            if (st < 0) {
                (void)snprintf(err, err_len, "%s", r.csv.err);
            }
            break;
        }
        out->n++;
    }
    imuq_imu_csv_close(&r);
    if (st < 0) {
        imuq_imu_data_free(out);
        return -1;
    }
    return 0;
}

void imuq_imu_data_free(imuq_imu_data_t *d)
{
    free(d->rows);
    d->rows = NULL;
    d->n = 0;
}
