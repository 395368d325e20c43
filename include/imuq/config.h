/// @file config.h
/// @brief Build-time configuration of imuq and the version number.
///
/// What it does today: it defines the version number, and nothing else. imuq has no
/// build-time options yet; the library's behaviour does not depend on any macro a user sets.
/// Only the umbrella header imuq.h includes this file (no module reads it).
///
/// The hook for later options: define `IMUQ_CONFIG_HEADER` (for example
/// `-DIMUQ_CONFIG_HEADER='"my_imuq_config.h"'`) to have that header included here first. It
/// is a place reserved for options, not an option itself: whatever it defines changes
/// nothing in imuq today. The rule for the first real option: it is defaulted here,
/// range-checked with `#error`, and exercised by a test or a CI build.
#ifndef IMUQ_CONFIG_H
#define IMUQ_CONFIG_H

#if defined(IMUQ_CONFIG_HEADER)
#include IMUQ_CONFIG_HEADER
#endif

#define IMUQ_VERSION_MAJOR 0
#define IMUQ_VERSION_MINOR 1
#define IMUQ_VERSION_PATCH 0

#endif /* IMUQ_CONFIG_H */
