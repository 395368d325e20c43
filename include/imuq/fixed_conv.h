/// @file fixed_conv.h (in progress)
#ifndef IMUQ_FIXED_CONV_H
#define IMUQ_FIXED_CONV_H
#include "imuq/status.h"
#endif
