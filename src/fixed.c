/* fixed: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_fixed_placeholder_t;
