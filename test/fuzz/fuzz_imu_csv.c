/* libFuzzer target: the replay CSV reader of host_sim (imu_csv.h).
 *
 * The input is written to a file in $TMPDIR (default /tmp) and read back through
 * imuq_imu_csv_open / imuq_imu_csv_read until the end or the first error.
 * Properties: open and read return only their documented values; every error message is a
 * NUL-terminated "FILE:LINE: reason" (or "FILE: cannot open: ...") whose LINE is the reader's
 * current 1-based line; rows carry strictly increasing line numbers; a file without the
 * truth columns gives NaN truth and moving 0, without magnetometer columns a zero mag.
 *
 * fuzz-needs: imuq_imu_csv_open imuq_imu_csv_read imuq_imu_csv_close
 * fuzz-host: yes
 * fuzz-args: -max_len=8192 */
#include "fuzz_util.h"

#include <unistd.h>

#include "sim/imu_csv.h"

static char g_path[512];

static void check_err(const imuq_csv_t *c)
{
    char prefix[600];
    FZ_CHECK(memchr(c->err, '\0', sizeof c->err) != NULL, "error message not terminated");
    (void)snprintf(prefix, sizeof prefix, "%s:%lu: ", g_path, c->line);
    FZ_CHECK(strncmp(c->err, prefix, strlen(prefix)) == 0 || strstr(c->err, "cannot open") != NULL,
             "error message '%s' does not start with '%s'", c->err, prefix);
    FZ_CHECK(strlen(c->err) > strlen(prefix), "empty error reason '%s'", c->err);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imuq_imu_csv_t r;
    imuq_imu_row_t row;
    FILE *fp;
    int rc;
    unsigned long last = 0UL;
    if (g_path[0] == '\0') {
        const char *tmp = getenv("TMPDIR");
        (void)snprintf(g_path, sizeof g_path, "%s/imuq-fuzz-csv-%ld.csv",
                       tmp != NULL ? tmp : "/tmp", (long)getpid());
    }
    fp = fopen(g_path, "wb");
    FZ_CHECK(fp != NULL, "cannot write %s", g_path);
    FZ_CHECK(fwrite(data, 1U, size, fp) == size && fclose(fp) == 0, "write %s", g_path);
    memset(&r, 0, sizeof r);
    rc = imuq_imu_csv_open(&r, g_path);
    FZ_CHECK(rc == 0 || rc == -1, "open returned %d", rc);
    if (rc != 0) {
        check_err(&r.csv);
        imuq_imu_csv_close(&r);
        return 0;
    }
    for (;;) {
        memset(&row, 0x5A, sizeof row);
        rc = imuq_imu_csv_read(&r, &row);
        FZ_CHECK(rc == 1 || rc == 0 || rc == -1, "read returned %d", rc);
        if (rc != 1) {
            break;
        }
        FZ_CHECK(row.line > last && row.line >= 2UL, "row line %lu after %lu", row.line, last);
        last = row.line;
        if (!r.has_truth) {
            FZ_CHECK(isnan(row.truth[0]) && row.moving == 0, "truth of a file without truth");
        } else {
            FZ_CHECK(row.moving == 0 || row.moving == 1, "moving %d", row.moving);
        }
        if (!r.has_mag) {
            FZ_CHECK(!(fabsf(row.mag[0]) > 0.0f) && !(fabsf(row.mag[1]) > 0.0f) &&
                         !(fabsf(row.mag[2]) > 0.0f),
                     "mag of a file without mag");
        }
    }
    if (rc == -1) {
        check_err(&r.csv);
    }
    imuq_imu_csv_close(&r);
    return 0;
}
