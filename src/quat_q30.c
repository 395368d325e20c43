/* quat_q30: implementation in progress. */
#include "imuq/config.h"
typedef int imuq_quat_q30_placeholder_t;
