# mk/sensor.mk -- sensor front-end (issue 16): alignment, calibration models, magnetometer
# calibrator. See docs/calibration.md.
#
#   make bench-magcal   instruction counts of the online magnetometer calibrator on the
#                       Cortex-M4F (QEMU mps2-an386, test/target/bench_magcal.c): the sample
#                       step, and every call of one complete 10-parameter solve

.PHONY: bench-magcal
bench-magcal: $(BUILD)/target/m4f/bench/bench_magcal.elf
	@mkdir -p $(BUILD)/bench-target
	@sh test/target/count_insns.sh m4f $< $(BUILD)/bench-target/magcal-m4f.txt
	@awk '/^bench magcal/ { print } \
	     $$1 == "count" && $$2 == "empty" { e = $$3 } \
	     $$1 == "count" && $$2 == "add" { add = $$3 } \
	     $$1 == "count" && $$2 ~ /^step_/ { n++; s += $$3 - e; if ($$3 - e > mx) mx = $$3 - e } \
	     END { printf "magcal M4F: sample step %.0f instructions; full solve %d instructions in %d calls, longest call %d\n", \
	           (add - e) / 16, s, n, mx }' $(BUILD)/bench-target/magcal-m4f.txt

# The compile-time bin count (IMUQ_MAGCAL_GRID, magcal.h): test_magcal at the other grids (3, 5) too.
.PHONY: magcal-grid-test
magcal-grid-test:
	@for g in 3 5; do \
	    $(MAKE) --no-print-directory BUILD=$(BUILD)/grid$$g EXTRA_CFLAGS=-DIMUQ_MAGCAL_GRID=$$g \
	        $(BUILD)/grid$$g/test/test_magcal >/dev/null || exit 1; \
	    echo "== IMUQ_MAGCAL_GRID=$$g"; $(BUILD)/grid$$g/test/test_magcal | tail -n 1; \
	    $(BUILD)/grid$$g/test/test_magcal >/dev/null || exit 1; \
	done
