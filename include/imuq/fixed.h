/// @file fixed.h (in progress)
#ifndef IMUQ_FIXED_H
#define IMUQ_FIXED_H
#include "imuq/status.h"
#endif
