/* dualquat_f32: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_dualquat_f32_placeholder_t;
