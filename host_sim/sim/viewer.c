/* host_sim: the orientation viewer page (viewer.h). */
#define _POSIX_C_SOURCE 200809L

#include "viewer.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* The template, one string per line (generated from viewer.html, see viewer.h). */
extern const char *const imuq_viewer_html[];

#define VIEWER_DATA_LINE "/*IMUQ_DATA*/\n"
#define VIEWER_FLAG_BITS 32

/* Names of the flag bits of the filter called name (NULL: no name for that bit). */
static void flag_names(const char *filter, const char *names[VIEWER_FLAG_BITS])
{
    static const char *const common[] = {"initialised", "gyro_only", "imu_only", "rejected"};
    static const char *const robust[] = {"at_rest", "bias_learning", "acc_gated", "mag_rejected",
                                         "mag_new_field"};
    size_t k;
    for (k = 0U; k < VIEWER_FLAG_BITS; ++k) {
        names[k] = NULL;
    }
    for (k = 0U; k < sizeof common / sizeof common[0]; ++k) {
        names[k] = common[k];
    }
    if (filter != NULL && strncmp(filter, "robust", 6) == 0) {
        for (k = 0U; k < sizeof robust / sizeof robust[0]; ++k) {
            names[4U + k] = robust[k];
        }
    }
    names[31] = "clipping";
}

/* A JSON string of s (quotes and control characters escaped). */
static void json_string(FILE *f, const char *s)
{
    (void)fputc('"', f);
    for (; s != NULL && *s != '\0'; ++s) {
        const unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') {
            (void)fprintf(f, "\\%c", c);
        } else if (c < 0x20U || c == '<') { /* '<' too: no "</script>" inside the script */
            (void)fprintf(f, "\\u%04x", (unsigned)c);
        } else {
            (void)fputc((int)c, f);
        }
    }
    (void)fputc('"', f);
}

static void json_number(FILE *f, double v, const char *fmt)
{
    if (isfinite(v)) {
        (void)fprintf(f, fmt, v);
    } else {
        (void)fputs("null", f);
    }
}

/* The page's fixed fields: title, filter, earth, sizes and the flag names. */
static void write_header(FILE *f, const imuq_viewer_input_t *in, size_t stride)
{
    const char *names[VIEWER_FLAG_BITS];
    int k;
    flag_names(in->filter, names);
    (void)fputs("const IMUQ = {\"title\": ", f);
    json_string(f, in->title);
    (void)fputs(", \"filter\": ", f);
    json_string(f, in->filter);
    (void)fputs(", \"earth\": ", f);
    json_string(f, in->earth);
    (void)fprintf(f, ", \"n_total\": %zu, \"stride\": %zu, \"flag_names\": [", in->n, stride);
    for (k = 0; k < VIEWER_FLAG_BITS; ++k) {
        if (names[k] != NULL) {
            json_string(f, names[k]);
        } else {
            (void)fputs("null", f);
        }
        (void)fputs((k + 1 < VIEWER_FLAG_BITS) ? ", " : "],\n", f);
    }
}

/* What one array holds. */
typedef enum { COL_TIME, COL_EST, COL_TRUTH } viewer_col_t;

/* One JSON array of every stride-th sample: times, or 4 components per quaternion (unknown
 * truth as null). */
static void write_column(FILE *f, const imuq_viewer_input_t *in, size_t stride, viewer_col_t col)
{
    imuq_viewer_sample_t s;
    size_t i;
    int k;
    (void)fputc('[', f);
    for (i = 0U; i < in->n; i += stride) {
        in->get(in->ctx, i, &s);
        if (col == COL_TIME) {
            (void)fputs((i > 0U) ? "," : "", f);
            json_number(f, s.t_s, "%.4f");
            continue;
        }
        for (k = 0; k < 4; ++k) {
            const double v = (col == COL_EST) ? s.est_q[k]
                                              : (isfinite(s.truth_q[0]) ? s.truth_q[k] : (double)NAN);
            (void)fputs((i > 0U || k > 0) ? "," : "", f);
            json_number(f, v, "%.5f");
        }
    }
    (void)fputc(']', f);
}

/* Whether any sample has a truth. */
static int any_truth(const imuq_viewer_input_t *in)
{
    imuq_viewer_sample_t s;
    size_t i;
    for (i = 0U; i < in->n; ++i) {
        in->get(in->ctx, i, &s);
        if (isfinite(s.truth_q[0])) {
            return 1;
        }
    }
    return 0;
}

/* The flags of every stride-th point: the OR over the samples it stands for. */
static void write_flags(FILE *f, const imuq_viewer_input_t *in, size_t stride)
{
    imuq_viewer_sample_t s;
    size_t i;
    size_t j;
    (void)fputc('[', f);
    for (i = 0U; i < in->n; i += stride) {
        uint32_t fl = 0U;
        for (j = i; j < i + stride && j < in->n; ++j) {
            in->get(in->ctx, j, &s);
            fl |= s.flags;
        }
        (void)fprintf(f, "%s%lu", (i > 0U) ? "," : "", (unsigned long)fl);
    }
    (void)fputc(']', f);
}

/* The data line: const IMUQ = {...}; with every stride-th sample. */
static void write_data(FILE *f, const imuq_viewer_input_t *in, size_t stride)
{
    write_header(f, in, stride);
    (void)fputs("\"t\": ", f);
    write_column(f, in, stride, COL_TIME);
    (void)fputs(",\n\"q\": ", f);
    write_column(f, in, stride, COL_EST);
    (void)fputs(",\n\"qt\": ", f);
    if (any_truth(in)) {
        write_column(f, in, stride, COL_TRUTH);
    } else {
        (void)fputs("null", f);
    }
    (void)fputs(",\n\"f\": ", f);
    write_flags(f, in, stride);
    (void)fputs("};\n", f);
}

int imuq_viewer_write_html(const char *path, const imuq_viewer_input_t *in, char *err,
                           size_t err_len)
{
    char tmp[4096];
    const size_t max_points =
        (in != NULL && in->max_points > 0U) ? in->max_points : IMUQ_VIEWER_DEFAULT_POINTS;
    size_t stride;
    size_t k;
    FILE *f;
    int rc = 0;
    int seen_data = 0;
    if (path == NULL || in == NULL || in->get == NULL || in->earth == NULL) {
        (void)snprintf(err, err_len, "viewer: no output path or no data");
        return -1;
    }
    stride = (in->n > max_points) ? (in->n + max_points - 1U) / max_points : 1U;
    (void)snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    f = fopen(tmp, "w");
    if (f == NULL) {
        (void)snprintf(err, err_len, "%s: %s", tmp, strerror(errno));
        return -1;
    }
    for (k = 0U; imuq_viewer_html[k] != NULL; ++k) {
        if (strcmp(imuq_viewer_html[k], VIEWER_DATA_LINE) == 0) {
            write_data(f, in, stride);
            seen_data = 1;
        } else {
            (void)fputs(imuq_viewer_html[k], f);
        }
    }
    if (ferror(f)) {
        rc = -1;
    }
    if (fclose(f) != 0) {
        rc = -1;
    }
    if (rc == 0 && !seen_data) {
        (void)snprintf(err, err_len, "viewer: the template has no IMUQ_DATA line");
        rc = -1;
    } else if (rc != 0) {
        (void)snprintf(err, err_len, "%s: write failed", path);
    } else if (rename(tmp, path) != 0) {
        (void)snprintf(err, err_len, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
        rc = -1;
    }
    if (rc != 0) {
        (void)remove(tmp);
    }
    return rc;
}
