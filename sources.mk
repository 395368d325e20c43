# The one list of sources, read by the Makefile and by CMakeLists.txt (which parses the
# "NAME := files" lines below, so keep each list on one line, paths relative to the top).
#
# Library sources by module. The "fixed" list is the integer-only path: `make cross` checks
# that its Cortex-M0 objects reference no float or double helper.
IMUQ_SRCS_CORE := src/status.c src/vec3_f32.c src/quat_f32.c src/convert_f32.c src/interp_f32.c
IMUQ_SRCS_DUALQUAT := src/dualquat_f32.c
IMUQ_SRCS_FIXED := src/fixed.c src/quat_q30.c
IMUQ_SRCS_FIXED_CONV := src/fixed_conv.c
IMUQ_SRCS_FILTER := src/madgwick_f32.c src/madgwick_f32_util.c
IMUQ_SRCS_FILTER_FIXED := src/madgwick_q30.c src/madgwick_q30_util.c
IMUQ_SRCS_ROBUST := src/robust_f32.c
IMUQ_SRCS_ROBUST_FIXED := src/robust_q30.c
IMUQ_SRCS_CAN := src/can.c src/can_crc.c

# Public headers (installed).
IMUQ_HDRS := include/imuq/imuq.h include/imuq/config.h include/imuq/status.h include/imuq/conventions.h include/imuq/vec3_f32.h include/imuq/quat_f32.h include/imuq/convert_f32.h include/imuq/interp_f32.h include/imuq/dualquat_f32.h include/imuq/fixed.h include/imuq/quat_q30.h include/imuq/fixed_conv.h include/imuq/can.h include/imuq/madgwick_f32.h include/imuq/madgwick_q30.h include/imuq/robust_f32.h include/imuq/robust_q30.h

# Host test suites: each NAME is test/NAME.c linked with the harness and libimuq.
IMUQ_TESTS_CORE := test_harness test_vec3_f32 test_quat_f32 test_convert_f32 test_interp_f32 test_bad_core
IMUQ_TESTS_DUALQUAT := test_dualquat_f32 test_bad_dualquat
IMUQ_TESTS_FIXED := test_fixed test_quat_q30 test_bad_fixed
IMUQ_TESTS_FILTER := test_madgwick_f32 test_madgwick_q30 test_madgwick_broad test_bad_filter
IMUQ_TESTS_CAN := test_can test_bad_can
IMUQ_TESTS_ROBUST := test_robust_lp test_robust_f32 test_robust_q30 test_bad_robust
IMUQ_TESTS_HOST := test_host_transport test_host_sim

# Host-only code (host_sim/, POSIX allowed): linked into build/libimuqhost.a for the tools
# (build/bin/) and for the suites that test host code.
IMUQ_HOST_SRCS_COMMON := host_sim/filter_registry.c
IMUQ_HOST_SRCS_REPLAY := host_sim/adapter_madgwick.c host_sim/imu_csv.c host_sim/broad_metric.c
IMUQ_HOST_SRCS_ROBUST := host_sim/adapter_robust.c
IMUQ_HOST_SRCS_CAN := host_sim/can_values.c
IMUQ_HOST_SRCS_SIM := host_sim/transport.c host_sim/transport_candump.c host_sim/transport_pcap.c host_sim/transport_socketcan.c host_sim/svg.c host_sim/scenario.c host_sim/busload.c host_sim/sim.c
