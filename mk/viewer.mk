# mk/viewer.mk -- the orientation viewer page: host_sim/sim/viewer.html compiled
# into libimuqhost.a as an array of lines (host_sim/tools/embed_text.sh), written by
# `imuq-sim --html FILE` and `imuq-replay --html FILE`.
#
#   make viewer-test   loads build/run/orientation.html (from `make run`) in headless chromium:
#                      no console error, and two slider positions draw different bodies

IMUQ_VIEWER_GEN_C := $(BUILD)/gen/viewer_html.c
IMUQ_VIEWER_GEN_O := $(BUILD)/obj/gen/viewer_html.o

$(IMUQ_VIEWER_GEN_C): host_sim/sim/viewer.html host_sim/tools/embed_text.sh
	sh host_sim/tools/embed_text.sh imuq_viewer_html host_sim/sim/viewer.html $@

$(IMUQ_VIEWER_GEN_O): $(IMUQ_VIEWER_GEN_C) $(IMUQ_FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -c $< -o $@

$(IMUQ_HOST_LIB): $(IMUQ_VIEWER_GEN_O)

.PHONY: viewer-test
viewer-test: run
	@python3 test/tools/viewer_check.py $(RUN_DIR)/orientation.html $(BUILD)/viewer-test
