# mk/filter.mk -- Madgwick filter, float32 and fixed point.
#
#   make              also builds build/bin/imuq-replay, imuq-bench and imuq-accuracy
#   make accuracy     scores the filters on the BROAD trials in $(BROAD_DIR) (when present) and
#                     regenerates the accuracy table of docs/filter.md
#   make bench        host ns/update, median of 9 repetitions of 100,000 updates (not a test)
#   make test         also runs the float Madgwick suites against a library built with -Os
#                     ($(BUILD)/os; printed as <suite>_Os): __OPTIMIZE_SIZE__ switches
#                     madgwick_f32 to its full path for every sample, which the -O2 suites
#                     never reach, and the -Os benchmark measures that path
#   make target-test-os  the same suites built -Os for the Cortex-M4F under QEMU
#
# BROAD_DIR defaults to the shared copy next to the repository (CI clones the repo next to
# shared/); override with `make accuracy BROAD_DIR=/path/to/broad`.

BROAD_DIR ?= $(CURDIR)/../shared/data/broad
ACCURACY_FILTERS ?= robust,robust-fixed,madgwick,madgwick-fixed
FILTER_DOC := docs/filter.md

tools: $(BUILD)/bin/imuq-replay $(BUILD)/bin/imuq-bench $(BUILD)/bin/imuq-accuracy

$(BUILD)/bin/imuq-replay: $(BUILD)/obj/host_sim/cli/replay_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

$(BUILD)/bin/imuq-bench: $(BUILD)/obj/host_sim/cli/bench_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

$(BUILD)/bin/imuq-accuracy: $(BUILD)/obj/host_sim/cli/accuracy_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

-include $(BUILD)/obj/host_sim/cli/replay_main.d $(BUILD)/obj/host_sim/cli/bench_main.d \
	 $(BUILD)/obj/host_sim/cli/accuracy_main.d

.PHONY: accuracy bench
accuracy: $(BUILD)/bin/imuq-accuracy
	@if [ -d "$(BROAD_DIR)" ] && ls "$(BROAD_DIR)"/*.csv >/dev/null 2>&1; then \
	    echo "accuracy: BROAD trials from $(BROAD_DIR)"; \
	    $(BUILD)/bin/imuq-accuracy --dir "$(BROAD_DIR)" --filters "$(ACCURACY_FILTERS)" --stress \
	        --markdown $(BUILD)/accuracy.md || exit 1; \
	    sh host_sim/tools/splice_table.sh $(FILTER_DOC) $(BUILD)/accuracy.md && \
	    echo "accuracy: table regenerated in $(FILTER_DOC)"; \
	else \
	    echo "accuracy: BROAD trials not found in $(BROAD_DIR) (set BROAD_DIR=...); nothing scored, $(FILTER_DOC) unchanged"; \
	fi

bench: $(BUILD)/bin/imuq-bench
	$(BUILD)/bin/imuq-bench

# The BROAD-excerpt suite replays through the host adapters and reads test/data/.
IMUQ_TEST_HOST_test_madgwick_broad := 1

# ---- issue 16: calibration tool and the BROAD distortion experiment -------------------------
#   make calib-broad   robust filter on the BROAD trials: undistorted, with the issue-16
#                      magnetometer distortion, and distorted through the online calibrator
tools: $(BUILD)/bin/imuq-calib
$(BUILD)/bin/imuq-calib: $(BUILD)/obj/host_sim/cli/calib_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)
-include $(BUILD)/obj/host_sim/cli/calib_main.d

.PHONY: calib-broad
calib-broad: $(BUILD)/bin/imuq-replay
	@sh host_sim/tools/calib_broad.sh $(BUILD)/bin/imuq-replay $(BROAD_DIR)

IMUQ_TGT_HOSTONLY_WHY_test_madgwick_broad := reads the 1.9 MB BROAD excerpt through host_sim/imu_csv.c

# ---- the float Madgwick suites built with -Os (host: part of `make test`; M4F: target-test-os)
IMUQ_OS_SUITES := test_madgwick_f32 test_bad_filter test_madgwick_broad
IMUQ_OS_BUILD := $(BUILD)/os
IMUQ_OS_RUNS := $(IMUQ_OS_SUITES:%=$(BUILD)/test/%_Os)
IMUQ_TEST_EXTRA_RUNS += $(IMUQ_OS_RUNS)
.PHONY: os-suites
os-suites:
	@$(MAKE) --no-print-directory BUILD=$(IMUQ_OS_BUILD) OPT="-Os -g" \
	    $(IMUQ_OS_SUITES:%=$(IMUQ_OS_BUILD)/test/%) >$(BUILD)/os-build.log 2>&1 || \
	    { tail -n 30 $(BUILD)/os-build.log; exit 1; }
$(IMUQ_OS_RUNS): $(BUILD)/test/%_Os: os-suites
	@mkdir -p $(@D)
	@printf '#!/bin/sh\nexec "%s/%s/test/%s" "$$@"\n' "$(CURDIR)" "$(IMUQ_OS_BUILD)" "$*" >$@
	@chmod +x $@

IMUQ_OS_TGT := m4f
IMUQ_OS_TGT_DIR := $(BUILD)/target-Os
.PHONY: target-test-os
target-test-os:
	@$(MAKE) --no-print-directory IMUQ_TGT_DIR=$(IMUQ_OS_TGT_DIR) IMUQ_TGT_OPT=-Os \
	    $(foreach s,$(filter-out $(IMUQ_TGT_HOSTONLY),$(IMUQ_OS_SUITES)),$(IMUQ_OS_TGT_DIR)/$(IMUQ_OS_TGT)/test/$(s).elf)
	@sh test/scripts/run_suites.sh -r "sh test/target/run_qemu.sh $(IMUQ_OS_TGT)" \
	    $(foreach s,$(filter-out $(IMUQ_TGT_HOSTONLY),$(IMUQ_OS_SUITES)),$(IMUQ_OS_TGT_DIR)/$(IMUQ_OS_TGT)/test/$(s).elf)

# ---- issue 13: the robust filters' default params as flash constants -----------------------
#   make robust-params   rewrite the generated block (params_init of the default config) at the
#                        end of src/filter/robust_f32.c and robust_q30.c; test_robust_f32/_q30
#                        check the committed constants against params_init
.PHONY: robust-params
robust-params: $(BUILD)/bin/gen_robust_params
	$(BUILD)/bin/gen_robust_params f32 > $(BUILD)/robust_params_f32.txt
	$(BUILD)/bin/gen_robust_params q30 > $(BUILD)/robust_params_q30.txt
	sh test/gen/splice_generated.sh src/filter/robust_f32.c $(BUILD)/robust_params_f32.txt
	sh test/gen/splice_generated.sh src/filter/robust_q30.c $(BUILD)/robust_params_q30.txt
	@echo "robust-params: the default params of src/filter/robust_{f32,q30}.c regenerated"
tools: $(BUILD)/bin/gen_robust_params
$(BUILD)/bin/gen_robust_params: test/gen/gen_robust_params.c $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)
