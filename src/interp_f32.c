/* interp_f32: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_interp_f32_placeholder_t;
