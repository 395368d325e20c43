/// @file config.h
/// @brief Build-time configuration of imuq and the version number.
///
/// Define `IMUQ_CONFIG_HEADER` (for example `-DIMUQ_CONFIG_HEADER='"my_imuq_config.h"'`)
/// to have that header included here before the defaults below are applied. Every option is
/// range-checked with `#error`, and every option is exercised by a test or a CI build.
#ifndef IMUQ_CONFIG_H
#define IMUQ_CONFIG_H

#if defined(IMUQ_CONFIG_HEADER)
#include IMUQ_CONFIG_HEADER
#endif

#define IMUQ_VERSION_MAJOR 0
#define IMUQ_VERSION_MINOR 1
#define IMUQ_VERSION_PATCH 0

#endif /* IMUQ_CONFIG_H */
