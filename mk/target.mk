# mk/target.mk -- on-target tests and benchmarks under QEMU.
#
#   make target-test    every suite of sources.mk (except host-only ones) on Cortex-M0
#                       (micro:bit), M3 (mps2-an385), M4F (mps2-an386), M7 (mps2-an500) and
#                       RV32IMAC (virt); per-target totals, last line "N passed, M failed"
#   make bench-target   instruction counts (with the update call alone, VDIV/VSQRT and an
#                       M4F/M7 cycle estimate), minimal-firmware flash footprints, sizes,
#                       state and stack -> docs/performance.md
#   make target-<t>     build the images of one target (t in m0 m3 m4f m7 rv32)
#
# A suite is test/NAME.c from any IMUQ_TESTS_<LIST> line of sources.mk except
# IMUQ_TESTS_HOST; a suite with IMUQ_TEST_HOST_<suite> set, or whose IMUQ_TEST_EXTRA_<suite>
# objects come from host_sim/, needs the host and is left out, and must say why in
# IMUQ_TGT_HOSTONLY_WHY_<suite> (target-test fails loudly, naming the suite, otherwise). Its
# extra objects from other folders are rebuilt for the target. IMUQ_TGT_SKIP_<t> lists
# suites that do not fit a target, as suite:reason_with_underscores. IMUQ_TESTS_PENDING
# (suites ahead of their fix) run nowhere but `make test-pending`.

IMUQ_TGT_DIR := $(BUILD)/target
IMUQ_TGT_NAMES := m0 m3 m4f m7 rv32

IMUQ_TGT_LISTS := $(sort $(filter-out IMUQ_TESTS_HOST IMUQ_TESTS_PENDING,$(filter IMUQ_TESTS_%,$(.VARIABLES))))
IMUQ_TGT_ALL_SUITES = $(sort $(foreach l,$(IMUQ_TGT_LISTS),$($(l))))
imuq_tgt_hostonly = $(or $(IMUQ_TEST_HOST_$(1)),$(filter host_sim/%,$(IMUQ_TEST_EXTRA_$(1):$(BUILD)/obj/%=%)))
IMUQ_TGT_SUITES = $(foreach s,$(IMUQ_TGT_ALL_SUITES),$(if $(call imuq_tgt_hostonly,$(s)),,$(s)))
IMUQ_TGT_HOSTONLY = $(foreach s,$(IMUQ_TGT_ALL_SUITES),$(if $(call imuq_tgt_hostonly,$(s)),$(s)))
IMUQ_TGT_UNEXPLAINED = $(strip $(foreach s,$(IMUQ_TGT_HOSTONLY),$(if $(IMUQ_TGT_HOSTONLY_WHY_$(s)),,$(s))))

# Suites that cannot run on a target (suite:reason). Keep the reason honest and specific.
IMUQ_TGT_SKIP_m0 ?=
IMUQ_TGT_SKIP_m3 ?=
IMUQ_TGT_SKIP_m4f ?=
IMUQ_TGT_SKIP_m7 ?=
IMUQ_TGT_SKIP_rv32 ?=
imuq_tgt_skipped = $(foreach e,$(IMUQ_TGT_SKIP_$(1)),$(firstword $(subst :, ,$(e))))
imuq_tgt_suites_of = $(filter-out $(call imuq_tgt_skipped,$(1)),$(IMUQ_TGT_SUITES))

# Long loops: suites may divide large iteration counts by IMUQ_TEST_SCALE (see imuq_test.h).
IMUQ_TGT_SCALE_m0 ?= 20
IMUQ_TGT_SCALE_m3 ?= 20
IMUQ_TGT_SCALE_m4f ?= 20
IMUQ_TGT_SCALE_m7 ?= 20
IMUQ_TGT_SCALE_rv32 ?= 20

IMUQ_TGT_ARCH_m0 := $(CROSS_FLAGS_m0)
IMUQ_TGT_ARCH_m3 := -mcpu=cortex-m3 -mthumb
IMUQ_TGT_ARCH_m4f := $(CROSS_FLAGS_m4f)
IMUQ_TGT_ARCH_m7 := $(CROSS_FLAGS_m7)
IMUQ_TGT_ARCH_rv32 := $(CROSS_FLAGS_rv32)
IMUQ_TGT_CC_m0 := $(ARM_CC)
IMUQ_TGT_CC_m3 := $(ARM_CC)
IMUQ_TGT_CC_m4f := $(ARM_CC)
IMUQ_TGT_CC_m7 := $(ARM_CC)
IMUQ_TGT_CC_rv32 := $(RV_CC)
IMUQ_TGT_LD_m0 := microbit.ld
IMUQ_TGT_LD_m3 := mps2.ld
IMUQ_TGT_LD_m4f := mps2.ld
IMUQ_TGT_LD_m7 := mps2.ld
IMUQ_TGT_OPT ?= -O2

# The library exactly as `make cross` builds it (CROSS_CFLAGS: -O2 -fno-math-errno, warnings).
# Every IMUQ_SRCS_<module> list of sources.mk (a superset of the Makefile's IMUQ_LIB_SRCS).
IMUQ_TGT_LIB_SRCS = $(sort $(IMUQ_LIB_SRCS) $(foreach l,$(filter IMUQ_SRCS_%,$(.VARIABLES)),$($(l))))

IMUQ_TGT_CFLAGS = -std=$(STD) $(IMUQ_TGT_OPT) -fno-math-errno -ffunction-sections -fdata-sections \
	$(IMUQ_WARN) -Iinclude
IMUQ_TGT_SYSINC_rv32 := -isystem test/target/libc/include
IMUQ_TGT_TESTDEFS = -DIMUQ_TEST_TARGET=1 -DIMUQ_TEST_PUTC=imuq_target_putc

IMUQ_TGT_LIBC_SRCS := test/target/libc/printf.c test/target/libc/string.c test/target/libc/stdlib.c \
	test/target/libc/math.c
IMUQ_TGT_SUPPORT_arm := test/target/startup_cm.c test/target/target_io.c test/target/libc/printf.c
IMUQ_TGT_SUPPORT_rv32 := test/target/rv32/crt0.S test/target/target_io.c $(IMUQ_TGT_LIBC_SRCS) \
	test/target/libc/setjmp.S
imuq_tgt_support = $(if $(filter rv32,$(1)),$(IMUQ_TGT_SUPPORT_rv32),$(IMUQ_TGT_SUPPORT_arm))
imuq_tgt_objs = $(patsubst %.S,$(IMUQ_TGT_DIR)/$(1)/obj/%.o,$(patsubst %.c,$(IMUQ_TGT_DIR)/$(1)/obj/%.o,$(2)))
# a suite's IMUQ_TEST_EXTRA_<suite> objects, rebuilt for target $(1) (suite $(2))
imuq_tgt_extra = $(call imuq_tgt_objs,$(1),$(patsubst $(BUILD)/obj/%.o,%.c,$(IMUQ_TEST_EXTRA_$(2))))

IMUQ_TGT_ARM_LDFLAGS := --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections -Ltest/target \
	-Wl,--undefined=imuq_target_vectors -Wl,--no-warn-rwx-segments
IMUQ_TGT_RV_LDFLAGS := -nostdlib -nostartfiles -Wl,--gc-sections -T test/target/rv32/virt.ld \
	-Wl,--no-warn-rwx-segments
imuq_tgt_link_flags = $(if $(filter rv32,$(1)),$(IMUQ_TGT_RV_LDFLAGS),$(IMUQ_TGT_ARM_LDFLAGS) -T $(IMUQ_TGT_LD_$(1)))
imuq_tgt_link_libs = $(if $(filter rv32,$(1)),-lgcc,-lm)

# Filters the benchmark measures: those whose header exists and whose source is listed.
imuq_have = $(if $(and $(wildcard include/imuq/$(1).h),$(filter src/%/$(1).c,$(IMUQ_TGT_LIB_SRCS))),1,0)
IMUQ_BENCH_DEFS = -DIMUQ_BENCH_HAVE_MADGWICK_F32=$(call imuq_have,madgwick_f32) \
	-DIMUQ_BENCH_HAVE_MADGWICK_Q30=$(call imuq_have,madgwick_q30) \
	-DIMUQ_BENCH_HAVE_ROBUST_F32=$(call imuq_have,robust_f32) \
	-DIMUQ_BENCH_HAVE_ROBUST_Q30=$(call imuq_have,robust_q30) \
	-DIMUQ_BENCH_HAVE_DUALQUAT_F32=$(call imuq_have,dualquat_f32) \
	-DIMUQ_BENCH_HAVE_QUAT_Q30=$(call imuq_have,quat_q30)

IMUQ_TGT_HDR_DEPS := mk/target.mk test/harness/imuq_test.h test/target/target_io.h $(wildcard test/target/libc/include/*.h)

define imuq_tgt_rules
# library (same sources as libimuq.a)
$(IMUQ_TGT_DIR)/$(1)/obj/src/%.o: src/%.c
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_CFLAGS) $$(IMUQ_TGT_ARCH_$(1)) -fstack-usage -MMD -MP -c $$< -o $$@
$(IMUQ_TGT_DIR)/$(1)/libimuq.a: $$(IMUQ_TGT_LIB_SRCS:%.c=$(IMUQ_TGT_DIR)/$(1)/obj/%.o)
	@mkdir -p $$(@D)
	rm -f $$@
	$$(if $$(filter rv32,$(1)),riscv64-unknown-elf-ar,arm-none-eabi-ar) rcs $$@ $$^
# test support and benchmarks (startup, semihosting, libc shim: -fno-tree-loop-distribute-
# patterns keeps memcpy/memset loops from becoming calls to themselves; sources.mk: the
# benchmarks measure the modules that exist, IMUQ_BENCH_DEFS)
$(IMUQ_TGT_DIR)/$(1)/obj/test/target/%.o: test/target/%.c sources.mk $$(IMUQ_TGT_HDR_DEPS)
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_CFLAGS) $$(IMUQ_TGT_ARCH_$(1)) $$(IMUQ_TGT_SYSINC_$(1)) \
	    -fno-tree-loop-distribute-patterns $$(IMUQ_BENCH_DEFS) -Itest/target -MMD -MP -c $$< -o $$@
$(IMUQ_TGT_DIR)/$(1)/obj/test/target/%.o: test/target/%.S
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_ARCH_$(1)) $$(if $$(filter rv32,$(1)),-march=rv32imac_zicsr) -c $$< -o $$@
# harness with the semihosting output hook
$(IMUQ_TGT_DIR)/$(1)/obj/test/harness/imuq_test.o: test/harness/imuq_test.c $$(IMUQ_TGT_HDR_DEPS)
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_CFLAGS) $$(IMUQ_TGT_ARCH_$(1)) $$(IMUQ_TGT_SYSINC_$(1)) \
	    $$(IMUQ_TGT_TESTDEFS) -Itest/harness -Itest/target -c $$< -o $$@
# suites and their extra objects (tests see test/harness, test/ and include/)
$(IMUQ_TGT_DIR)/$(1)/obj/test/%.o: test/%.c $$(IMUQ_TGT_HDR_DEPS)
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_CFLAGS) $$(IMUQ_TGT_ARCH_$(1)) $$(IMUQ_TGT_SYSINC_$(1)) \
	    $$(IMUQ_TGT_TESTDEFS) -DIMUQ_TEST_SCALE=$$(IMUQ_TGT_SCALE_$(1)) -Itest/harness -Itest \
	    -MMD -MP -c $$< -o $$@
$(IMUQ_TGT_DIR)/$(1)/test/%.elf: $(IMUQ_TGT_DIR)/$(1)/obj/test/%.o \
	    $$$$(call imuq_tgt_extra,$(1),$$$$*) \
	    $(IMUQ_TGT_DIR)/$(1)/obj/test/harness/imuq_test.o \
	    $$(call imuq_tgt_objs,$(1),$$(IMUQ_TEST_UTIL_SRCS)) \
	    $$(call imuq_tgt_objs,$(1),$$(call imuq_tgt_support,$(1))) $(IMUQ_TGT_DIR)/$(1)/libimuq.a
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_ARCH_$(1)) $$(call imuq_tgt_link_flags,$(1)) \
	    -Wl,-Map=$$(@:.elf=.map) -o $$@ $$^ $$(call imuq_tgt_link_libs,$(1))
target-$(1): $$(foreach s,$$(call imuq_tgt_suites_of,$(1)),$(IMUQ_TGT_DIR)/$(1)/test/$$(s).elf)
# benchmark images (test/target/bench*.c)
$(IMUQ_TGT_DIR)/$(1)/bench/%.elf: $(IMUQ_TGT_DIR)/$(1)/obj/test/target/%.o \
	    $$(call imuq_tgt_objs,$(1),$$(call imuq_tgt_support,$(1))) $(IMUQ_TGT_DIR)/$(1)/libimuq.a
	@mkdir -p $$(@D)
	$$(IMUQ_TGT_CC_$(1)) $$(IMUQ_TGT_ARCH_$(1)) $$(call imuq_tgt_link_flags,$(1)) \
	    -Wl,-Map=$$(@:.elf=.map) -o $$@ $$^ $$(call imuq_tgt_link_libs,$(1))
endef
$(foreach t,$(IMUQ_TGT_NAMES),$(eval $(call imuq_tgt_rules,$(t))))

# Host check of the RV32 libc shim against the host's libm and printf.
IMUQ_TGT_GCC_INC = $(shell $(CC) -print-file-name=include 2>/dev/null)
$(IMUQ_TGT_DIR)/host/shim_%.o: test/target/libc/%.c test/target/libc/rename_for_host.h $(wildcard test/target/libc/include/*.h)
	@mkdir -p $(@D)
	$(CC) -std=$(STD) -O2 $(IMUQ_WARN) -ffreestanding -fno-builtin -nostdinc \
	    -isystem test/target/libc/include -isystem $(IMUQ_TGT_GCC_INC) \
	    -include test/target/libc/rename_for_host.h -c $< -o $@
$(IMUQ_TGT_DIR)/host/libc_check: test/target/libc_check.c $(IMUQ_TGT_DIR)/host/shim_math.o $(IMUQ_TGT_DIR)/host/shim_printf.o
	$(CC) -std=$(STD) -O2 -Wall -Wextra -Wno-format -o $@ $^ -lm

.PHONY: target-test target-build target-libc-check bench-target $(IMUQ_TGT_NAMES:%=target-%)
target-build: $(IMUQ_TGT_NAMES:%=target-%)

target-libc-check: $(IMUQ_TGT_DIR)/host/libc_check
	@$(IMUQ_TGT_DIR)/host/libc_check > $(IMUQ_TGT_DIR)/host/libc_check.log 2>&1 || \
	    { cat $(IMUQ_TGT_DIR)/host/libc_check.log; exit 1; }

# Builds what compiles (-k: a suite that does not build for a target counts as failed there,
# the others still run), then runs every image.
target-test:
	@if [ -n "$(IMUQ_TGT_UNEXPLAINED)" ]; then \
	    echo "target-test: library suite(s) left out of the targets without a stated reason:" \
	         "$(IMUQ_TGT_UNEXPLAINED) (they need the host: move the host part into an" \
	         "IMUQ_TESTS_HOST suite, or set IMUQ_TGT_HOSTONLY_WHY_<suite>)"; exit 1; fi
	@$(MAKE) --no-print-directory target-libc-check
	@mkdir -p $(IMUQ_TGT_DIR)
	@$(MAKE) -k --no-print-directory target-build > $(IMUQ_TGT_DIR)/build.log 2>&1 || \
	    { echo "target-test: some images did not build (full log: $(IMUQ_TGT_DIR)/build.log):"; \
	      grep -E 'error|undefined reference|overflow|\*\*\*' $(IMUQ_TGT_DIR)/build.log | head -n 40; }
	@sh test/target/target_test.sh $(IMUQ_TGT_DIR) "$(IMUQ_TGT_NAMES)" "$(IMUQ_TGT_SUITES)" \
	    "$(IMUQ_TESTS_HOST) $(IMUQ_TGT_HOSTONLY)" "$(foreach t,$(IMUQ_TGT_NAMES),$(foreach e,$(IMUQ_TGT_SKIP_$(t)),$(t):$(e)))"

# ---- bench-target -> docs/performance.md -----------------------------------------------------
IMUQ_BENCH_TARGETS ?= m0 m4f m7 rv32
IMUQ_BENCH_OS_TARGETS ?= m0 m4f
IMUQ_SIZE_TARGETS ?= m0 m4f
IMUQ_REPR_TARGETS ?= m0 m4f
IMUQ_BENCH_RES := $(BUILD)/bench-target
IMUQ_BENCH_OS_DIR := $(BUILD)/target-Os

.PHONY: bench-images
bench-images: $(IMUQ_BENCH_TARGETS:%=$(IMUQ_TGT_DIR)/%/bench/bench.elf) \
	$(IMUQ_REPR_TARGETS:%=$(IMUQ_TGT_DIR)/%/bench/bench_repr.elf) \
	$(IMUQ_SIZE_TARGETS:%=$(IMUQ_TGT_DIR)/%/libimuq.a)

bench-target:
	@$(MAKE) --no-print-directory bench-images
	@$(MAKE) --no-print-directory IMUQ_TGT_DIR=$(IMUQ_BENCH_OS_DIR) IMUQ_TGT_OPT=-Os \
	    IMUQ_BENCH_TARGETS="$(IMUQ_BENCH_OS_TARGETS)" bench-images
	@mkdir -p $(IMUQ_BENCH_RES)
	@for t in $(IMUQ_BENCH_TARGETS); do \
	    echo "bench-target: counting instructions on $$t (-O2)"; \
	    sh test/target/count_insns.sh $$t $(IMUQ_TGT_DIR)/$$t/bench/bench.elf $(IMUQ_BENCH_RES)/$$t-O2.txt || exit 1; \
	done
	@for t in $(IMUQ_BENCH_OS_TARGETS); do \
	    echo "bench-target: counting instructions on $$t (-Os)"; \
	    sh test/target/count_insns.sh $$t $(IMUQ_BENCH_OS_DIR)/$$t/bench/bench.elf $(IMUQ_BENCH_RES)/$$t-Os.txt || exit 1; \
	done
	@for t in $(IMUQ_REPR_TARGETS); do \
	    echo "bench-target: counting representation operations on $$t (-O2)"; \
	    sh test/target/count_insns.sh $$t $(IMUQ_TGT_DIR)/$$t/bench/bench_repr.elf $(IMUQ_BENCH_RES)/repr-$$t.txt || exit 1; \
	done
	@echo "bench-target: linking the minimal firmwares (-Os, --gc-sections)"
	@sh test/target/fw_size.sh $(IMUQ_BENCH_OS_DIR) $(IMUQ_BENCH_RES)/fw "$(IMUQ_SIZE_TARGETS)" > $(IMUQ_BENCH_RES)/fwsize.md
	@sh test/target/gen_sizeof.sh include/imuq/*.h > $(IMUQ_BENCH_RES)/sizeof.c
	@$(ARM_CC) -std=$(STD) -Iinclude $(CROSS_FLAGS_m4f) -c $(IMUQ_BENCH_RES)/sizeof.c -o $(IMUQ_BENCH_RES)/sizeof-m4f.o
	@$(RV_CC) -std=$(STD) -Iinclude $(CROSS_FLAGS_rv32) -c $(IMUQ_BENCH_RES)/sizeof.c -o $(IMUQ_BENCH_RES)/sizeof-rv32.o
	@arm-none-eabi-nm -S $(IMUQ_BENCH_RES)/sizeof-m4f.o | while read a s k n; do echo "$${n#imuq_sizeof_} $$((0x$$s))"; done | sort > $(IMUQ_BENCH_RES)/sizeof-m4f.txt
	@riscv64-unknown-elf-nm -S $(IMUQ_BENCH_RES)/sizeof-rv32.o | while read a s k n; do echo "$${n#imuq_sizeof_} $$((0x$$s))"; done | sort > $(IMUQ_BENCH_RES)/sizeof-rv32.txt
	@$(MAKE) --no-print-directory bench > $(IMUQ_BENCH_RES)/host-bench.txt 2>&1 || : > $(IMUQ_BENCH_RES)/host-bench.txt
	@mkdir -p docs
	@sh test/target/perf_report.sh $(IMUQ_TGT_DIR) $(IMUQ_BENCH_OS_DIR) $(IMUQ_BENCH_RES) \
	    "$(IMUQ_BENCH_TARGETS)" "$(IMUQ_SIZE_TARGETS)" $(IMUQ_BENCH_RES)/host-bench.txt > docs/performance.md
	@sh test/target/repr_report.sh $(IMUQ_BENCH_RES) "$(IMUQ_REPR_TARGETS)" > docs/representations.md
	@cat docs/performance.md

-include $(wildcard $(IMUQ_TGT_DIR)/*/obj/src/*/*.d $(IMUQ_TGT_DIR)/*/obj/test/*.d $(IMUQ_TGT_DIR)/*/obj/test/util/*.d)
