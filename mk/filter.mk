# mk/filter.mk -- Madgwick filter, float32 and fixed point (issue 5). Owner: H5.
#
#   make              also builds build/bin/imuq-replay, imuq-bench and imuq-accuracy
#   make accuracy     scores the filters on the BROAD trials in $(BROAD_DIR) (when present) and
#                     regenerates the accuracy table of docs/filter.md
#   make bench        host ns/update, median of 9 repetitions of 100,000 updates (not a test)
#
# BROAD_DIR defaults to the shared copy next to the repository (CI clones the repo next to
# shared/); override with `make accuracy BROAD_DIR=/path/to/broad`.

BROAD_DIR ?= $(CURDIR)/../shared/data/broad
ACCURACY_FILTERS ?= robust,robust-fixed,madgwick,madgwick-fixed
FILTER_DOC := docs/filter.md

tools: $(BUILD)/bin/imuq-replay $(BUILD)/bin/imuq-bench $(BUILD)/bin/imuq-accuracy

$(BUILD)/bin/imuq-replay: $(BUILD)/obj/host_sim/replay_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

$(BUILD)/bin/imuq-bench: $(BUILD)/obj/host_sim/bench_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

$(BUILD)/bin/imuq-accuracy: $(BUILD)/obj/host_sim/accuracy_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

-include $(BUILD)/obj/host_sim/replay_main.d $(BUILD)/obj/host_sim/bench_main.d \
	 $(BUILD)/obj/host_sim/accuracy_main.d

.PHONY: accuracy bench
accuracy: $(BUILD)/bin/imuq-accuracy
	@if [ -d "$(BROAD_DIR)" ] && ls "$(BROAD_DIR)"/*.csv >/dev/null 2>&1; then \
	    echo "accuracy: BROAD trials from $(BROAD_DIR)"; \
	    $(BUILD)/bin/imuq-accuracy --dir "$(BROAD_DIR)" --filters "$(ACCURACY_FILTERS)" \
	        --markdown $(BUILD)/accuracy.md || exit 1; \
	    sh host_sim/splice_table.sh $(FILTER_DOC) $(BUILD)/accuracy.md && \
	    echo "accuracy: table regenerated in $(FILTER_DOC)"; \
	else \
	    echo "accuracy: BROAD trials not found in $(BROAD_DIR) (set BROAD_DIR=...); nothing scored, $(FILTER_DOC) unchanged"; \
	fi

bench: $(BUILD)/bin/imuq-bench
	$(BUILD)/bin/imuq-bench

# The BROAD-excerpt suite replays through the host adapters and reads test/data/.
IMUQ_TEST_HOST_test_madgwick_broad := 1
