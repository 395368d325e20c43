/* host_sim: reader for the replay CSV format (host code only: stdio, malloc).
 *
 * The format (../shared/data/broad/README.md): one header line of comma-separated column
 * names, then one row per IMU sample. Columns are found by name, in any order; unknown
 * columns are ignored. Required: t,gx,gy,gz,ax,ay,az (s, rad/s, m/s^2); optional magnetometer
 * mx,my,mz (uT) and the truth columns qw,qx,qy,qz,moving (all five or none). Numbers are
 * parsed with strtod ("nan" accepted, so untracked truth rows read as NaN). Blank lines and a
 * trailing '\r' are tolerated; a NUL byte is an error. Errors carry the file name and the
 * 1-based line number.
 *
 * Two layers: imuq_csv_* (generic: header, columns by name, fields of one row) and
 * imuq_imu_csv_* (the replay format on top of it), plus imuq_imu_csv_load (whole file). */
#ifndef IMUQ_HOST_IMU_CSV_H
#define IMUQ_HOST_IMU_CSV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define IMUQ_CSV_MAX_COLS 64
#define IMUQ_CSV_ERR_LEN 512

/* ---- generic layer ----------------------------------------------------------------------- */
typedef struct imuq_csv {
    FILE *fp;
    bool owns_fp;                       /* false for stdin */
    const char *name;                   /* file name for messages ("-" is shown as "<stdin>") */
    unsigned long line;                 /* 1-based number of the last line read */
    unsigned long header_line;          /* line number of the header (blank lines may precede) */
    size_t ncols;                       /* columns in the header */
    char *hdr_buf;                      /* header storage (col names point into it) */
    const char *col[IMUQ_CSV_MAX_COLS]; /* header names */
    char *buf;                          /* current row */
    size_t cap;
    const char *field[IMUQ_CSV_MAX_COLS]; /* fields of the current row (point into buf) */
    char err[IMUQ_CSV_ERR_LEN];         /* last error message */
} imuq_csv_t;

/* Opens path ("-" = stdin) and reads the header. Returns 0, or -1 with c->err set (cannot
 * open, empty file, too many or empty/duplicate column names). */
int imuq_csv_open(imuq_csv_t *c, const char *path);
/* Index of the column called name, or -1. */
int imuq_csv_column(const imuq_csv_t *c, const char *name);
/* Looks up n names; idx[i] receives each index. Returns 0 when all are present, else -1 with
 * c->err listing every missing column ("missing columns: gx, az"). */
int imuq_csv_require(imuq_csv_t *c, const char *const *names, size_t n, int *idx);
/* Reads the next non-blank row and splits it into fields. Returns 1 (row read), 0 (end of
 * file) or -1 (error: wrong number of fields, read error; c->err names the line). */
int imuq_csv_next(imuq_csv_t *c);
/* Parses field col of the current row as a number. Returns 0, or -1 with c->err naming the
 * line and column when the field is not a number. */
int imuq_csv_get(imuq_csv_t *c, int col, double *out);
/* Closes the file (not stdin) and frees the buffers. Safe on a zeroed or closed reader. */
void imuq_csv_close(imuq_csv_t *c);

/* ---- replay format ----------------------------------------------------------------------- */
typedef struct imuq_imu_row {
    double t;         /* s */
    float gyr[3];     /* rad/s */
    float acc[3];     /* m/s^2 */
    float mag[3];     /* uT; zero when the file has no magnetometer */
    double truth[4];  /* qw,qx,qy,qz (may be NaN); NaN when the file has no truth */
    int moving;       /* 0/1; 0 when the file has no truth */
    unsigned long line; /* line number in the file */
} imuq_imu_row_t;

typedef struct imuq_imu_csv {
    imuq_csv_t csv;
    bool has_mag;   /* mx,my,mz present */
    bool has_truth; /* qw,qx,qy,qz,moving present */
    int col[15];    /* t,gx,gy,gz,ax,ay,az,mx,my,mz,qw,qx,qy,qz,moving (-1 if absent) */
} imuq_imu_csv_t;

/* Opens a replay CSV and checks its columns. Returns 0, or -1 with r->csv.err set. */
int imuq_imu_csv_open(imuq_imu_csv_t *r, const char *path);
/* Reads one sample. Returns 1, 0 at end of file, -1 on a malformed line (r->csv.err). */
int imuq_imu_csv_read(imuq_imu_csv_t *r, imuq_imu_row_t *row);
void imuq_imu_csv_close(imuq_imu_csv_t *r);

/* A whole file in memory. */
typedef struct imuq_imu_data {
    imuq_imu_row_t *rows;
    size_t n;
    bool has_mag;
    bool has_truth;
} imuq_imu_data_t;

/* Reads all of path into out (malloc). Returns 0, or -1 with the message in err. */
int imuq_imu_csv_load(const char *path, imuq_imu_data_t *out, char *err, size_t err_len);
void imuq_imu_data_free(imuq_imu_data_t *d);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_IMU_CSV_H */
