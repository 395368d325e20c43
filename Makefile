# imuq -- plain Makefile build (first-class; CMake builds the same lists from sources.mk).
#
#   make            build/libimuq.a (+ host tools from mk/*.mk)
#   make test       build and run every host test suite; last line "N passed, M failed"
#   make test-pending  the suites written ahead of their fix (IMUQ_TESTS_PENDING)
#   make sanitize   the same suites under ASan + UBSan
#   make cross      compile the library for Cortex-M0/M4F/M7 and RV32, check for double/float leaks
#   make clean

include sources.mk

CC ?= cc
ifeq ($(origin CC),default)
CC := cc
endif
AR ?= ar
BUILD ?= build
STD ?= c99
OPT ?= -O2 -g
SANFLAGS ?=

IMUQ_WARN := -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wdouble-promotion \
	     -Wfloat-equal -Wshadow -Wundef -Wcast-align -Wmissing-prototypes -Werror

CFLAGS_ALL := -std=$(STD) $(OPT) $(IMUQ_WARN) -Iinclude $(SANFLAGS) $(EXTRA_CFLAGS)
LDFLAGS_ALL := $(SANFLAGS) $(EXTRA_LDFLAGS)
LDLIBS_ALL := -lm

IMUQ_LIB_SRCS := $(IMUQ_SRCS_CORE) $(IMUQ_SRCS_DUALQUAT) $(IMUQ_SRCS_FIXED) \
	         $(IMUQ_SRCS_FIXED_CONV) $(IMUQ_SRCS_FILTER) $(IMUQ_SRCS_FILTER_FIXED) \
	         $(IMUQ_SRCS_ROBUST) $(IMUQ_SRCS_ROBUST_FIXED) $(IMUQ_SRCS_CAN) \
	         $(IMUQ_SRCS_SENSOR) $(IMUQ_SRCS_SENSOR_FIXED) $(IMUQ_SRCS_BUS_FIXED) $(IMUQ_SRCS_BUS_F32)
IMUQ_LIB_OBJS := $(IMUQ_LIB_SRCS:%.c=$(BUILD)/obj/%.o)
IMUQ_LIB := $(BUILD)/libimuq.a

IMUQ_TESTS := $(IMUQ_TESTS_CORE) $(IMUQ_TESTS_DUALQUAT) $(IMUQ_TESTS_FIXED) \
	      $(IMUQ_TESTS_FILTER) $(IMUQ_TESTS_CAN) $(IMUQ_TESTS_BUS) $(IMUQ_TESTS_ROBUST) $(IMUQ_TESTS_SENSOR) \
	      $(IMUQ_TESTS_HOST)
IMUQ_TEST_BINS := $(IMUQ_TESTS:%=$(BUILD)/test/%)
HARNESS_OBJ := $(BUILD)/obj/test/harness/imuq_test.o
# Shared test helpers (test/util/): a small library every suite links.
IMUQ_TEST_UTIL_OBJS := $(IMUQ_TEST_UTIL_SRCS:%.c=$(BUILD)/obj/%.o)
IMUQ_TEST_UTIL_LIB := $(BUILD)/libimuqtestutil.a

IMUQ_HOST_SRCS := $(IMUQ_HOST_SRCS_COMMON) $(IMUQ_HOST_SRCS_REPLAY) $(IMUQ_HOST_SRCS_ROBUST) \
                  $(IMUQ_HOST_SRCS_CAN) $(IMUQ_HOST_SRCS_SIM)
IMUQ_HOST_OBJS := $(IMUQ_HOST_SRCS:%.c=$(BUILD)/obj/%.o)
IMUQ_HOST_LIB := $(BUILD)/libimuqhost.a

# Extra objects a suite links (host_sim modules and such): set IMUQ_TEST_EXTRA_<suite>.
.SECONDEXPANSION:

.PHONY: all lib test sanitize cross clean tools
all: lib tools

# Host tools (host_sim/): mk/*.mk fragments add prerequisites.
tools: $(IMUQ_HOST_LIB)

lib: $(IMUQ_LIB)

$(IMUQ_LIB): $(IMUQ_LIB_OBJS)
	@mkdir -p $(@D)
	rm -f $@
	$(AR) rcs $@ $^

$(IMUQ_TEST_UTIL_LIB): $(IMUQ_TEST_UTIL_OBJS)
	@mkdir -p $(@D)
	rm -f $@
	$(AR) rcs $@ $^

$(IMUQ_HOST_LIB): $(IMUQ_HOST_OBJS)
	@mkdir -p $(@D)
	rm -f $@
	$(AR) rcs $@ $^

# Objects depend on the compiler and flags they were built with: `make CC=clang test` in a
# directory that gcc built rebuilds everything instead of linking gcc's objects.
IMUQ_FLAGS_STAMP := $(BUILD)/flags.stamp
IMUQ_FLAGS_LINE := $(CC) $(CFLAGS_ALL) $(LDFLAGS_ALL)
$(IMUQ_FLAGS_STAMP): FORCE
	@mkdir -p $(@D)
	@if [ "$$(cat $@ 2>/dev/null)" != '$(IMUQ_FLAGS_LINE)' ]; then \
	    printf '%s\n' '$(IMUQ_FLAGS_LINE)' >$@; fi
.PHONY: FORCE
FORCE:

# host_sim/ code sees the library headers and host_sim/ itself.
$(BUILD)/obj/host_sim/%.o: host_sim/%.c $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -Ihost_sim -MMD -MP -c $< -o $@

$(BUILD)/obj/%.o: %.c $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -MMD -MP -c $< -o $@

# test/util/ helpers see test/ (their own folder by "util/...") and the library headers.
$(BUILD)/obj/test/util/%.o: test/util/%.c $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -Itest -MMD -MP -c $< -o $@

# A suite links the harness, its IMUQ_TEST_EXTRA_<suite> objects (set in mk/*.mk), the host
# library when IMUQ_TEST_HOST_<suite> is set to 1, the test helpers and libimuq.
$(BUILD)/test/%: test/%.c $(HARNESS_OBJ) $$(IMUQ_TEST_EXTRA_$$*) $$(if $$(IMUQ_TEST_HOST_$$*),$(IMUQ_HOST_LIB)) $(IMUQ_TEST_UTIL_LIB) $(IMUQ_LIB) $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -Itest/harness -Itest -Ihost_sim $(LDFLAGS_ALL) -o $@ \
	    $< $(HARNESS_OBJ) $(IMUQ_TEST_EXTRA_$*) $(if $(IMUQ_TEST_HOST_$*),$(IMUQ_HOST_LIB)) \
	    $(IMUQ_TEST_UTIL_LIB) $(IMUQ_LIB) $(LDLIBS_ALL)

$(HARNESS_OBJ): test/harness/imuq_test.c test/harness/imuq_test.h $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -c $< -o $@

# The bad-input matrix of docs/reliability.md runs as one more suite: every cell must name
# a test of a test_bad_* suite (test/scripts/check_bad_matrix.sh).
IMUQ_CHECK_BAD := $(BUILD)/test/check_bad_matrix
$(IMUQ_CHECK_BAD): test/scripts/check_bad_matrix.sh
	@mkdir -p $(@D)
	@printf '#!/bin/sh\nexec sh "%s/test/scripts/check_bad_matrix.sh" "%s"\n' "$(CURDIR)" "$(CURDIR)" >$@
	@chmod +x $@

# The include graph of src/ and include/imuq/: no cycle, no upward or sideways include
# between families (test/scripts/check_includes.sh), run as one more suite.
IMUQ_CHECK_INC := $(BUILD)/test/check_includes
$(IMUQ_CHECK_INC): test/scripts/check_includes.sh
	@mkdir -p $(@D)
	@printf '#!/bin/sh\nexec sh "%s/test/scripts/check_includes.sh" "%s"\n' "$(CURDIR)" "$(CURDIR)" >$@
	@chmod +x $@


# The ```c blocks of README.md compile and link against libimuq (one more suite).
IMUQ_CHECK_README := $(BUILD)/test/check_readme_examples
$(IMUQ_CHECK_README): test/scripts/check_readme_examples.sh $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	@printf '#!/bin/sh\nexec sh "%s/test/scripts/check_readme_examples.sh" "%s" "%s" "%s" %s\n' \
	    "$(CURDIR)" "$(CURDIR)" "$(CURDIR)/$(BUILD)/readme" "$(CURDIR)/$(IMUQ_LIB)" \
	    '$(CC) $(CFLAGS_ALL) $(LDFLAGS_ALL)' >$@
	@chmod +x $@

# A missing tool is named before any work (mk/tools.mk): checked for eight targets.
IMUQ_CHECK_TOOL := $(BUILD)/test/check_missing_tool
$(IMUQ_CHECK_TOOL): test/scripts/check_missing_tool.sh
	@mkdir -p $(@D)
	@printf '#!/bin/sh\nexec sh "%s/test/scripts/check_missing_tool.sh" "%s" "%s" "%s"\n' \
	    "$(CURDIR)" "$(CURDIR)" "$(MAKE)" "$(CURDIR)/$(BUILD)/tool-check" >$@
	@chmod +x $@
IMUQ_TEST_EXTRA_RUNS += $(IMUQ_CHECK_TOOL)

# mk/*.mk fragments add suites built another way (an executable each) to IMUQ_TEST_EXTRA_RUNS.
test: $(IMUQ_TEST_BINS) $(IMUQ_CHECK_BAD) $(IMUQ_CHECK_INC) $(IMUQ_CHECK_README) $$(IMUQ_TEST_EXTRA_RUNS)
	@sh test/scripts/run_suites.sh $(IMUQ_TEST_BINS) $(IMUQ_CHECK_BAD) $(IMUQ_CHECK_INC) \
	    $(IMUQ_CHECK_README) $(IMUQ_TEST_EXTRA_RUNS)

# Suites that are expected to fail until their fix lands (IMUQ_TESTS_PENDING, sources.mk).
.PHONY: test-pending
test-pending: $(IMUQ_TESTS_PENDING:%=$(BUILD)/test/%)
	@sh test/scripts/run_suites.sh $^

sanitize:
	$(MAKE) BUILD=$(BUILD)/sanitize CC=$(SAN_CC) \
	    SANFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
	    test
SAN_CC ?= $(CC)

# ---- cross compilation and the double/float leak check ---------------------------------
ARM_CC ?= arm-none-eabi-gcc
RV_CC ?= riscv64-unknown-elf-gcc
CROSS_CFLAGS := -std=$(STD) -O2 -fno-math-errno -ffunction-sections -fdata-sections \
	        $(IMUQ_WARN) -Iinclude
CROSS_TARGETS := m0 m4f m7 rv32
CROSS_FLAGS_m0 := -mcpu=cortex-m0 -mthumb
CROSS_FLAGS_m4f := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
CROSS_FLAGS_m7 := -mcpu=cortex-m7 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard
CROSS_FLAGS_rv32 := -march=rv32imac -mabi=ilp32 -ffreestanding
CROSS_CC_m0 := $(ARM_CC)
CROSS_CC_m4f := $(ARM_CC)
CROSS_CC_m7 := $(ARM_CC)
CROSS_CC_rv32 := $(RV_CC)
IMUQ_FIXED_PATH_SRCS := $(IMUQ_SRCS_FIXED) $(IMUQ_SRCS_FILTER_FIXED) $(IMUQ_SRCS_ROBUST_FIXED) \
	$(IMUQ_SRCS_SENSOR_FIXED) $(IMUQ_SRCS_BUS_FIXED)
IMUQ_STRICT_PATH_SRCS := $(IMUQ_SRCS_CORE) $(IMUQ_SRCS_FILTER) $(IMUQ_SRCS_ROBUST)

define cross_rules
$(BUILD)/cross/$(1)/%.o: %.c
	@mkdir -p $$(@D)
	$$(CROSS_CC_$(1)) $$(CROSS_CFLAGS) $$(CROSS_FLAGS_$(1)) -c $$< -o $$@
cross-$(1): $$(IMUQ_LIB_SRCS:%.c=$(BUILD)/cross/$(1)/%.o)
	@sh test/scripts/check_symbols.sh $(1) double $$^
	@sh test/scripts/check_symbols.sh $(1) strict $$(IMUQ_STRICT_PATH_SRCS:%.c=$(BUILD)/cross/$(1)/%.o)
	@sh test/scripts/check_symbols.sh $(1) fixed $$(IMUQ_FIXED_PATH_SRCS:%.c=$(BUILD)/cross/$(1)/%.o)
endef
$(foreach t,$(CROSS_TARGETS),$(eval $(call cross_rules,$(t))))

# An integer-only Cortex-M0 firmware (test/target/fixed_firmware.c: Madgwick Q1.30 and the
# imuq frames of imuq_can_encode_q30), linked with --gc-sections: the image must contain no
# float or double helper (test/scripts/check_firmware.sh).
IMUQ_FW_SRCS := test/target/fixed_firmware.c $(IMUQ_SRCS_FIXED) $(IMUQ_SRCS_FILTER_FIXED) \
	$(IMUQ_SRCS_CAN) src/math/status.c
IMUQ_FW_ELF := $(BUILD)/cross/m0/fixed_firmware.elf
$(IMUQ_FW_ELF): $(IMUQ_FW_SRCS:%.c=$(BUILD)/cross/m0/%.o)
	$(ARM_CC) $(CROSS_FLAGS_m0) --specs=nano.specs -nostartfiles -Wl,--gc-sections \
	    -Wl,-e,imuq_fw_main -Wl,--no-warn-rwx-segments -o $@ $^ -lgcc
cross-firmware: $(IMUQ_FW_ELF)
	@sh test/scripts/check_firmware.sh $<
.PHONY: cross-firmware

cross: $(CROSS_TARGETS:%=cross-%) cross-firmware
	@echo "cross: library built for $(CROSS_TARGETS); no double-precision, libm (sinf, sqrtf, ...) or fixed-path float symbols; integer-only M0 firmware links no float helper"

clean:
	rm -rf build build-cmake

-include $(IMUQ_LIB_OBJS:.o=.d) $(IMUQ_HOST_OBJS:.o=.d) $(IMUQ_TEST_UTIL_OBJS:.o=.d)

# imuq_need(GOALS,TOOL:PACKAGE ...): when one of GOALS is on the command line, a TOOL that
# is not on PATH stops make before any work, with one line naming it and its Debian package
# (mk/tools.mk lists what each target needs).
imuq_tool = $(firstword $(subst :, ,$(1)))
imuq_need = $(if $(filter $(1),$(MAKECMDGOALS)),$(foreach p,$(2),$(if $(shell command -v \
	$(call imuq_tool,$(p)) 2>/dev/null),,$(error make $(firstword $(filter $(1),$(MAKECMDGOALS))): \
	$(call imuq_tool,$(p)) not found (Debian package: $(word 2,$(subst :, ,$(p))))))))

# Module fragments: extra tools and targets owned by each module.
include $(sort $(wildcard mk/*.mk))
