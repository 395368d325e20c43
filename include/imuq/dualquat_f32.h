/// @file dualquat_f32.h (in progress)
#ifndef IMUQ_DUALQUAT_F32_H
#define IMUQ_DUALQUAT_F32_H
#include "imuq/status.h"
#endif
