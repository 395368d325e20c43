# mk/dualquat.mk -- dual quaternions.
#
#   make dualquat-ref   rebuild the double-precision 4x4-matrix reference generator with the
#                       host compiler and regenerate test/ref/dualquat_ref.h (committed;
#                       `make test` never runs this).

HOST_CC ?= cc

.PHONY: dualquat-ref
dualquat-ref: $(BUILD)/bin/gen_dualquat_ref
	$(BUILD)/bin/gen_dualquat_ref > test/ref/dualquat_ref.h.tmp
	mv test/ref/dualquat_ref.h.tmp test/ref/dualquat_ref.h
	@echo "dualquat-ref: test/ref/dualquat_ref.h regenerated"

# Host tool, built with the same warnings but never part of the library (it uses double).
$(BUILD)/bin/gen_dualquat_ref: test/gen/gen_dualquat_ref.c
	@mkdir -p $(@D)
	$(HOST_CC) -std=c99 -O2 $(IMUQ_WARN) -Wno-double-promotion -Wno-float-equal -o $@ $< -lm

# plain `make` builds the generator too, so it cannot rot unnoticed
tools: $(BUILD)/bin/gen_dualquat_ref
