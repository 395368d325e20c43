/* Application functions the README examples call; test/scripts/check_readme_examples.sh
 * compiles each example after this header and links it with readme_stubs.c. */
#ifndef IMUQ_README_STUBS_H
#define IMUQ_README_STUBS_H

#include "imuq/imuq.h"

void read_imu(imuq_vec3_f32_t *gyr, imuq_vec3_f32_t *acc, imuq_vec3_f32_t *mag);
void can_send(const imuq_can_frame_t *frame);

#endif /* IMUQ_README_STUBS_H */
