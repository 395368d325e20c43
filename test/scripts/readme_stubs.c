/* Definitions for readme_stubs.h, and a main that never calls an example (they loop). */
#include "readme_stubs.h"

void read_imu(imuq_vec3_f32_t *gyr, imuq_vec3_f32_t *acc, imuq_vec3_f32_t *mag)
{
    (void)gyr;
    (void)acc;
    (void)mag;
}

void can_send(const imuq_can_frame_t *frame) { (void)frame; }

int main(void) { return 0; }
