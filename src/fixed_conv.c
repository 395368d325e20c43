/* fixed_conv: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_fixed_conv_placeholder_t;
