# mk/fixed.mk -- integer-only fixed-point math.
#
#   make fixed-report   build build/bin/imuq-fixed-report, print the measured error table of
#                       every fixed-point operation (>= 100,000 random inputs each + boundary
#                       lists, against double references) and write it into docs/fixed-point.md
#                       between the FIXED-REPORT markers.

tools: $(BUILD)/bin/imuq-fixed-report

$(BUILD)/bin/imuq-fixed-report: test/tools/fixed_report.c $(IMUQ_TEST_UTIL_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -Itest $(LDFLAGS_ALL) -o $@ $< $(IMUQ_TEST_UTIL_LIB) $(IMUQ_LIB) $(LDLIBS_ALL)

.PHONY: fixed-report
fixed-report: $(BUILD)/bin/imuq-fixed-report
	$(BUILD)/bin/imuq-fixed-report --doc docs/fixed-point.md

# The Cortex-M0 multiply-by-parts path of src/math/fixed_internal.h (fx_umul64, fx_mulq),
# tested on the host: the fixed-point core and filter suites and their bad-input suites rebuilt
# with IMUQ_FIXED_TEST_MUL_BY_PARTS (and UBSan) into build/fixed-parts.
.PHONY: fixed-parts-test
fixed-parts-test:
	$(MAKE) BUILD=$(BUILD)/fixed-parts EXTRA_CFLAGS="-DIMUQ_FIXED_TEST_MUL_BY_PARTS -fsanitize=undefined -fno-sanitize-recover=all" \
	    EXTRA_LDFLAGS=-fsanitize=undefined $(BUILD)/fixed-parts/test/test_fixed $(BUILD)/fixed-parts/test/test_fixed_util $(BUILD)/fixed-parts/test/test_quat_q30 \
	    $(BUILD)/fixed-parts/test/test_bad_fixed $(BUILD)/fixed-parts/test/test_madgwick_q30 \
	    $(BUILD)/fixed-parts/test/test_robust_q30 $(BUILD)/fixed-parts/test/test_robust_q30_gains \
	    $(BUILD)/fixed-parts/test/test_bad_filter $(BUILD)/fixed-parts/test/test_bad_robust
	$(BUILD)/fixed-parts/test/test_fixed
	$(BUILD)/fixed-parts/test/test_fixed_util
	$(BUILD)/fixed-parts/test/test_quat_q30
	$(BUILD)/fixed-parts/test/test_bad_fixed
	$(BUILD)/fixed-parts/test/test_madgwick_q30
	$(BUILD)/fixed-parts/test/test_robust_q30
	$(BUILD)/fixed-parts/test/test_robust_q30_gains
	$(BUILD)/fixed-parts/test/test_bad_filter
	$(BUILD)/fixed-parts/test/test_bad_robust

# Cortex-M0 instruction counts of the fixed-point operations under QEMU (micro:bit), linked
# with the on-target support objects of mk/target.mk (issue 7) and the fixed-path sources
# (compiled here exactly as `make cross` does). Prints a Markdown table.
IMUQ_FIXED_COST_DIR := $(BUILD)/target/m0/fixed-cost
.PHONY: fixed-cost
fixed-cost:
	$(MAKE) $(BUILD)/target/m0/obj/test/target/startup_cm.o $(BUILD)/target/m0/obj/test/target/target_io.o
	@mkdir -p $(IMUQ_FIXED_COST_DIR)
	for f in $(IMUQ_SRCS_FIXED) test/tools/fixed_cost.c; do \
	    $(ARM_CC) $(CROSS_CFLAGS) $(CROSS_FLAGS_m0) -Itest/target -c $$f \
	        -o $(IMUQ_FIXED_COST_DIR)/$$(basename $$f .c).o || exit 1; done
	$(ARM_CC) $(CROSS_FLAGS_m0) --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections \
	    -Ltest/target -Wl,--undefined=imuq_target_vectors -Wl,--no-warn-rwx-segments -T microbit.ld \
	    -o $(IMUQ_FIXED_COST_DIR)/fixed_cost.elf $(IMUQ_FIXED_COST_DIR)/*.o \
	    $(BUILD)/target/m0/obj/test/target/startup_cm.o $(BUILD)/target/m0/obj/test/target/target_io.o
	@echo "| operation (Cortex-M0, -O2, one call) | instructions |"
	@echo "|---|---:|"
	@sh test/tools/fixed_cost.sh $(IMUQ_FIXED_COST_DIR)/fixed_cost.elf

# Regenerate the committed high-precision reference vectors (needs python3 + mpmath; `make
# test` never runs this).
.PHONY: fixed-ref
fixed-ref:
	python3 test/gen/gen_fixed_ref.py > test/ref/fixed_ref.h.tmp
	mv test/ref/fixed_ref.h.tmp test/ref/fixed_ref.h
	@echo "fixed-ref: test/ref/fixed_ref.h regenerated"
