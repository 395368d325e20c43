/* The fixed-only application of the Zephyr emulation (test/cmake/zephyr_check.cmake): 100
 * robust-filter updates on the integer path; exit 0 when the estimate turned as the gyro said
 * (0.1 rad/s for 1 s: q.z = sin(0.05) = 0.04998). */
#include <stdio.h>
#include "imuq/imuq.h"

int main(void)
{
    imuq_robust_q30_t f;
    const imuq_vec3_q25_t gyr = {0, 0, IMUQ_RATE_Q25_ONE / 10};
    const imuq_vec3_q16_t acc = {0, 0, 642908}; /* 9.81 m/s^2 */
    const imuq_dt_q32_t dt = 42949673u;         /* 0.01 s */
    imuq_quat_q30_t q;
    int i;
    if (imuq_robust_init_q30(&f, &imuq_robust_default_params_q30) != IMUQ_OK) {
        return 1;
    }
    for (i = 0; i < 100; ++i) {
        if (imuq_robust_update_imu_q30(&f, gyr, acc, dt) != IMUQ_OK) {
            return 2;
        }
    }
    q = imuq_robust_get_quat_q30(&f);
    printf("app_q30: q.z = %ld / 2^30\n", (long)q.z);
    return (q.z > IMUQ_Q30_ONE / 25 && q.z < IMUQ_Q30_ONE / 16) ? 0 : 3;
}
