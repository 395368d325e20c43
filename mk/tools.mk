# mk/tools.mk -- what each target needs beyond gcc and make (issue 14). A missing tool stops
# the target before any work with one line, e.g.
#   make lint CLANG_TIDY=/nonexistent
#   mk/tools.mk:NN: *** make lint: /nonexistent not found (Debian package: clang-tidy).  Stop.
# (imuq_need is defined in the Makefile; test/scripts/check_missing_tool.sh tests it.)
# Included last (mk/*.mk in sorted order), so every tool variable is set here.

IMUQ_TGT_GOALS := target-test target-build bench-target target-test-os $(IMUQ_TGT_NAMES:%=target-%)

$(call imuq_need,lint lint-cppcheck misra,$(CPPCHECK):cppcheck)
$(call imuq_need,lint lint-tidy,$(CLANG_TIDY):clang-tidy)
$(call imuq_need,misra fixed-ref can-vectors interop interop-check,python3:python3)
$(call imuq_need,coverage,$(COV_GCC):gcc gcov:gcc $(LCOV):lcov $(GENHTML):lcov)
$(call imuq_need,fuzz fuzz-build fuzz-libs,$(FUZZ_CC):clang)
$(call imuq_need,interop interop-check,$(TSHARK):tshark)
$(call imuq_need,cross cross-m0 cross-m4f cross-m7 fixed-cost $(IMUQ_TGT_GOALS),$(ARM_CC):gcc-arm-none-eabi)
$(call imuq_need,cross cross-rv32 $(filter-out target-m0 target-m3 target-m4f target-m7 target-test-os fixed-cost,$(IMUQ_TGT_GOALS)),$(RV_CC):gcc-riscv64-unknown-elf)
$(call imuq_need,fixed-cost target-test target-test-os bench-target,qemu-system-arm:qemu-system-arm)
$(call imuq_need,target-test bench-target,qemu-system-riscv32:qemu-system-misc)

# Python modules and newlib: not executables, checked the same way when their goal is given.
ifneq ($(filter interop interop-check can-vectors,$(MAKECMDGOALS)),)
ifeq ($(shell python3 -c 'import ensurepip' 2>/dev/null && echo ok),)
$(error make $(firstword $(filter interop interop-check can-vectors,$(MAKECMDGOALS))): python3 -m venv (ensurepip) not found (Debian package: python3-venv))
endif
endif
ifneq ($(filter fixed-ref,$(MAKECMDGOALS)),)
ifeq ($(shell python3 -c 'import mpmath' 2>/dev/null && echo ok),)
$(error make fixed-ref: the Python module mpmath not found (Debian package: python3-mpmath))
endif
endif
ifneq ($(filter fixed-cost $(IMUQ_TGT_GOALS),$(MAKECMDGOALS)),)
ifeq ($(wildcard $(shell $(ARM_CC) -print-file-name=nano.specs 2>/dev/null)),)
$(error make $(firstword $(filter fixed-cost $(IMUQ_TGT_GOALS),$(MAKECMDGOALS))): newlib for $(ARM_CC) (nano.specs) not found (Debian package: libnewlib-arm-none-eabi))
endif
endif
