/* Consumer of an installed imuq: rotates a vector by 90 degrees about z. */
#include <stdio.h>

#include "imuq/imuq.h"

int main(void)
{
    imuq_quat_f32_t q;
    const imuq_vec3_f32_t z = {0.0f, 0.0f, 1.0f};
    const imuq_vec3_f32_t x = {1.0f, 0.0f, 0.0f};
    imuq_vec3_f32_t r;
    if (imuq_quat_from_axis_angle_f32(z, 1.57079632679f, &q) != IMUQ_OK) {
        return 1;
    }
    r = imuq_quat_rotate_f32(q, x);
    printf("imuq %d.%d.%d: R(90 deg about z) x = (%.3f, %.3f, %.3f)\n", IMUQ_VERSION_MAJOR,
           IMUQ_VERSION_MINOR, IMUQ_VERSION_PATCH, (double)r.x, (double)r.y, (double)r.z);
    return (r.y > 0.999f && r.x < 0.001f && r.x > -0.001f) ? 0 : 1;
}
