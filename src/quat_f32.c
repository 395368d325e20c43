/* quat_f32: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_quat_f32_placeholder_t;
