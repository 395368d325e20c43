/* vec3_f32: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_vec3_f32_placeholder_t;
