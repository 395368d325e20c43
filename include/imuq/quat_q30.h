/// @file quat_q30.h (in progress)
#ifndef IMUQ_QUAT_Q30_H
#define IMUQ_QUAT_Q30_H
#include "imuq/status.h"
#endif
