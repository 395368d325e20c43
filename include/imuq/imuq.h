/// @file imuq.h
/// @brief Umbrella header: includes every public imuq module.
#ifndef IMUQ_IMUQ_H
#define IMUQ_IMUQ_H

#include "imuq/config.h"
#include "imuq/conventions.h"
#include "imuq/status.h"

#include "imuq/vec3_f32.h"
#include "imuq/quat_f32.h"
#include "imuq/convert_f32.h"
#include "imuq/interp_f32.h"
#include "imuq/dualquat_f32.h"

#include "imuq/fixed.h"
#include "imuq/quat_q30.h"

#include "imuq/filter_common.h"
#include "imuq/madgwick_f32.h"
#include "imuq/madgwick_q30.h"
#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"

#include "imuq/can.h"
#include "imuq/align.h"
#include "imuq/calib.h"
#include "imuq/magcal.h"
#include "imuq/dronecan.h"
#include "imuq/canopen.h"
#include "imuq/can_q30.h"

#endif /* IMUQ_IMUQ_H */
