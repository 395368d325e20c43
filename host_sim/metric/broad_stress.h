/* host_sim: the stress variants of the BROAD development trials, as defined by
 * ../shared/tools/broad/stress.py (its header holds the definitions; this C version matches the
 * script's scores within 0.01 deg):
 *   base  the trial as recorded (286 Hz);
 *   r95   decimated by 3: each output sample is the mean of 3 consecutive input samples (gyro,
 *         acc, mag), with the time stamp, truth and moving flag of the block's last sample; a
 *         tail that does not fill a block is dropped;
 *   r48   the same with blocks of 6;
 *   bias  start in motion with a gyro bias: rows before the first moving sample are cut, t is
 *         shifted to start at 0, and (0.3, -0.5, 0.4) deg/s is added to every gyro sample.
 * Host code only (allocates). */
#ifndef IMUQ_HOST_BROAD_STRESS_H
#define IMUQ_HOST_BROAD_STRESS_H

#include "sim/imu_csv.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum imuq_stress_variant {
    IMUQ_STRESS_BASE = 0,
    IMUQ_STRESS_R95 = 1,
    IMUQ_STRESS_R48 = 2,
    IMUQ_STRESS_BIAS = 3,
    IMUQ_STRESS_COUNT = 4
} imuq_stress_variant_t;

/* "base", "r95", "r48", "bias" (NULL for an invalid v). */
const char *imuq_stress_name(imuq_stress_variant_t v);

/* Builds variant v of in (which must carry truth) into out (malloc; free with
 * imuq_imu_data_free). Returns 0, or -1 (out of memory, no moving sample for "bias", invalid v);
 * out is then empty. */
int imuq_stress_make(const imuq_imu_data_t *in, imuq_stress_variant_t v, imuq_imu_data_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_BROAD_STRESS_H */
