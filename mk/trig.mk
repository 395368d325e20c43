# mk/trig.mk -- float32 elementary functions of imuq's own (src/math/trig_f32.c).
#
#   make trig-report   measured error bounds of imuq_sinf & co. against the host's double libm
#                      (test/tools/trig_report.c; the bounds documented in src/math/trig_f32.h)

.PHONY: trig-report
$(BUILD)/bin/trig_report: test/tools/trig_report.c src/math/trig_f32.c src/math/trig_f32.h src/math/imuq_math.h
	@mkdir -p $(@D)
	$(HOST_CC) -std=c99 -O2 $(IMUQ_WARN) -Wno-double-promotion -Wno-float-equal -Wno-float-conversion \
	    -Iinclude -o $@ test/tools/trig_report.c src/math/trig_f32.c -lm

trig-report: $(BUILD)/bin/trig_report
	@$(BUILD)/bin/trig_report
#   make trig-ref      regenerate test/ref/trig_ref.h (double-precision references for
#                      test/test_trig_f32.c, committed; `make test` never runs this)

.PHONY: trig-ref
$(BUILD)/bin/gen_trig_ref: test/gen/gen_trig_ref.c
	@mkdir -p $(@D)
	$(HOST_CC) -std=c99 -O2 $(IMUQ_WARN) -Wno-double-promotion -Wno-float-equal -o $@ $< -lm

trig-ref: $(BUILD)/bin/gen_trig_ref
	$(BUILD)/bin/gen_trig_ref > test/ref/trig_ref.h.tmp
	mv test/ref/trig_ref.h.tmp test/ref/trig_ref.h
	@echo "trig-ref: test/ref/trig_ref.h regenerated"

tools: $(BUILD)/bin/gen_trig_ref
