/* Error measurement of the fixed-point path against double-precision references.
 *
 * Shared by the test suites (test/test_fixed.c, test/test_quat_q30.c), which assert each
 * operation's bound, and by the report tool (test/tools/fixed_report.c, `make fixed-report`), which
 * prints the table written into docs/fixed-point.md. Each operation is measured over n random
 * inputs from a fixed-seed local PRNG plus its boundary list (INT32_MIN, INT32_MAX, 0, +/-1
 * LSB, values around each saturation point). Streaming statistics only: RAM stays small for
 * the on-target runs. */
#ifndef IMUQ_TEST_FIXED_ERR_H
#define IMUQ_TEST_FIXED_ERR_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Streaming error statistics of one operation. */
typedef struct fxe_stats {
    unsigned long n;       /* compared values (components count separately) */
    unsigned long cases;   /* inputs tried (random + boundary) */
    double max_err;        /* in the operation's unit */
    double sum_sq;         /* for the RMS */
    int32_t worst[8];      /* input of the worst case (for diagnostics) */
    double worst_ref;      /* reference value at the worst case */
    double worst_got;      /* fixed-point value at the worst case */
    unsigned long failures; /* structural failures (wrong status, exactness violated, ...) */
} fxe_stats_t;

/* One measured operation. */
typedef struct fxe_op {
    const char *name;   /* e.g. "imuq_quat_mul_q30" */
    const char *domain; /* input domain in words */
    const char *unit;   /* "LSB Q1.30", "rad", ... */
    double bound;       /* the bound the tests assert, in unit */
    void (*run)(fxe_stats_t *st, unsigned long n_random);
} fxe_op_t;

/* The table of operations, in report order; *count receives its length. */
const fxe_op_t *fxe_ops(size_t *count);
/* The operation called name, or NULL. */
const fxe_op_t *fxe_find(const char *name);
/* Runs op over n random inputs (plus its boundary list) into *st (which is reset first). */
void fxe_measure(const fxe_op_t *op, fxe_stats_t *st, unsigned long n_random);
/* RMS of st (0 when empty). */
double fxe_rms(const fxe_stats_t *st);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_TEST_FIXED_ERR_H */
