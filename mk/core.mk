# mk/core.mk -- float32 core.
#
#   make core-ref   rebuild the double-precision reference generator with the host compiler and
#                   regenerate test/ref/core_ref.h (committed; `make test` never runs this).

HOST_CC ?= cc

.PHONY: core-ref
core-ref: $(BUILD)/bin/gen_core_ref
	$(BUILD)/bin/gen_core_ref > test/ref/core_ref.h.tmp
	mv test/ref/core_ref.h.tmp test/ref/core_ref.h
	@echo "core-ref: test/ref/core_ref.h regenerated"

# Host tool, built with the same warnings but never part of the library (it uses double).
$(BUILD)/bin/gen_core_ref: test/gen/gen_core_ref.c
	@mkdir -p $(@D)
	$(HOST_CC) -std=c99 -O2 $(IMUQ_WARN) -Wno-double-promotion -Wno-float-equal -o $@ $< -lm

# plain `make` builds the generator too, so it cannot rot unnoticed
tools: $(BUILD)/bin/gen_core_ref
