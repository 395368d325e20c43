/* The application of the ESP-IDF and Zephyr emulations (test/cmake/idf_check.cmake and
 * zephyr_check.cmake): 100 robust-filter updates through the public headers; exit 0 when the
 * estimate turned as the gyro said (0.1 rad/s for 1 s: q.z = sin(0.05) = 0.04998). */
#include <stdio.h>
#include "imuq/imuq.h"

int main(void)
{
    imuq_robust_f32_t f;
    const imuq_vec3_f32_t gyr = {0.0f, 0.0f, 0.1f};
    const imuq_vec3_f32_t acc = {0.0f, 0.0f, 9.81f};
    imuq_quat_f32_t q;
    int i;
    if (imuq_robust_init_f32(&f, &imuq_robust_default_params_f32) != IMUQ_OK) {
        return 1;
    }
    for (i = 0; i < 100; ++i) {
        if (imuq_robust_update_imu_f32(&f, gyr, acc, 0.01f) != IMUQ_OK) {
            return 2;
        }
    }
    q = imuq_robust_get_quat_f32(&f);
    printf("app_f32: q = %.4f %.4f %.4f %.4f\n", (double)q.w, (double)q.x, (double)q.y,
           (double)q.z);
    return (q.w > 0.99f && q.z > 0.04f && q.z < 0.06f) ? 0 : 3;
}
