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

#include "imuq/madgwick_f32.h"
#include "imuq/madgwick_q30.h"
#include "imuq/robust_f32.h"
#include "imuq/robust_q30.h"

#include "imuq/can.h"

#endif /* IMUQ_IMUQ_H */
