# The one list of sources, read by the Makefile and by CMakeLists.txt (which parses the
# "NAME := files" lines below, so keep each list on one line, paths relative to the top).
#
# Library sources by module. The "fixed" list is the integer-only path: `make cross` checks
# that its Cortex-M0 objects reference no float or double helper.
IMUQ_SRCS_CORE := src/math/status.c src/math/trig_f32.c src/math/vec3_f32.c src/math/quat_f32.c src/math/convert_f32.c src/math/interp_f32.c
IMUQ_SRCS_DUALQUAT := src/math/dualquat_f32.c
IMUQ_SRCS_FIXED := src/math/fixed.c src/math/quat_q30.c
IMUQ_SRCS_FIXED_CONV := src/math/fixed_conv.c
IMUQ_SRCS_FILTER := src/filter/madgwick_f32.c
IMUQ_SRCS_FILTER_FIXED := src/filter/madgwick_q30.c src/filter/madgwick_q30_util.c
IMUQ_SRCS_ROBUST := src/filter/robust_f32.c
IMUQ_SRCS_ROBUST_FIXED := src/filter/robust_q30.c
IMUQ_SRCS_CAN := src/bus/can.c src/bus/can_crc.c src/bus/can_q30.c
IMUQ_SRCS_SENSOR := src/sensor/align.c src/sensor/calib.c src/sensor/calib_conv.c src/sensor/ellipsoid.c src/sensor/magcal.c
IMUQ_SRCS_SENSOR_FIXED := src/sensor/calib_q30.c

# DroneCAN and CANopen: src/bus/dronecan.c and src/bus/canopen.c are integer-only (checked
# like the fixed list); the float helpers sit in their own _f32 files.
IMUQ_SRCS_BUS_FIXED := src/bus/dronecan.c src/bus/canopen.c
IMUQ_SRCS_BUS_F32 := src/bus/dronecan_f32.c src/bus/canopen_f32.c


# Public headers (installed).
IMUQ_HDRS := include/imuq/imuq.h include/imuq/config.h include/imuq/status.h include/imuq/conventions.h include/imuq/vec3_f32.h include/imuq/quat_f32.h include/imuq/convert_f32.h include/imuq/interp_f32.h include/imuq/dualquat_f32.h include/imuq/fixed.h include/imuq/quat_q30.h include/imuq/fixed_conv.h include/imuq/can.h include/imuq/can_q30.h include/imuq/filter_common.h include/imuq/dronecan.h include/imuq/canopen.h include/imuq/madgwick_f32.h include/imuq/madgwick_q30.h include/imuq/robust_f32.h include/imuq/robust_q30.h include/imuq/align.h include/imuq/calib.h include/imuq/magcal.h

# Host test suites: each NAME is test/NAME.c linked with the harness and libimuq.
IMUQ_TESTS_CORE := test_harness test_f32_util test_trig_f32 test_vec3_f32 test_quat_f32 test_convert_f32 test_interp_f32 test_bad_core
IMUQ_TESTS_DUALQUAT := test_dualquat_f32 test_bad_dualquat
IMUQ_TESTS_FIXED := test_fixed test_fixed_util test_quat_q30 test_bad_fixed
IMUQ_TESTS_FILTER := test_madgwick_f32 test_madgwick_q30 test_madgwick_broad test_bad_filter
IMUQ_TESTS_CAN := test_can test_bad_can test_can_q30
IMUQ_TESTS_BUS := test_dronecan test_canopen test_bad_bus
IMUQ_TESTS_ROBUST := test_robust_lp test_robust_f32 test_robust_q30 test_robust_q30_gains test_bad_robust test_robust_frames
IMUQ_TESTS_SENSOR := test_align test_calib test_magcal test_bad_sensor
IMUQ_TESTS_HOST := test_host_transport test_host_sim test_host_can_values test_robust_rates
# Suites written before the code that passes them: built and run by `make test-pending`, not by
# `make test` (none today; test_robust_frames moved into IMUQ_TESTS_ROBUST with the rewrite).
IMUQ_TESTS_PENDING :=

# Shared test helpers (test/util/), built as a small library that every suite links.
IMUQ_TEST_UTIL_SRCS := test/util/fixed_err.c

# Host-only code (host_sim/, POSIX allowed): linked into build/libimuqhost.a for the tools
# (build/bin/) and for the suites that test host code.
IMUQ_HOST_SRCS_COMMON := host_sim/sim/filter_registry.c
IMUQ_HOST_SRCS_REPLAY := host_sim/sim/adapter_madgwick.c host_sim/sim/imu_csv.c host_sim/metric/broad_metric.c host_sim/metric/broad_stress.c host_sim/sim/mag_distort.c
IMUQ_HOST_SRCS_ROBUST := host_sim/sim/adapter_robust.c
IMUQ_HOST_SRCS_CAN := host_sim/transport/can_values.c
IMUQ_HOST_SRCS_SIM := host_sim/transport/transport.c host_sim/transport/transport_candump.c host_sim/transport/transport_pcap.c host_sim/transport/transport_socketcan.c host_sim/transport/slcan.c host_sim/sim/svg.c host_sim/sim/scenario.c host_sim/sim/busload.c host_sim/sim/sim_protocol.c host_sim/sim/proto_rx.c host_sim/sim/sim.c host_sim/sim/viewer.c
