# mk/coverage.mk -- line and branch coverage of src/ from the host suites.
#
#   make coverage   builds the suites with gcc --coverage in $(BUILD)/coverage, runs them, and
#                   prints line and branch totals of src/ (lcov; HTML in $(COV_DIR)/html).
#                   Report only: targets are >= 95% lines and >= 85% branches, and the figures
#                   go into docs/reliability.md. A failing suite is reported, not fatal here
#                   (make test is the gate).
#
# Debian packages: lcov (1.16 tested; perl, no venv needed), gcc's own gcov.

LCOV ?= lcov
GENHTML ?= genhtml
COV_DIR := $(BUILD)/coverage
COV_GCC ?= gcc
COV_RC := --rc lcov_branch_coverage=1
COV_MIN_LINES ?= 95
COV_MIN_BRANCHES ?= 85

.PHONY: coverage

coverage:
	@mkdir -p $(COV_DIR)
	@find $(COV_DIR) -name '*.gcda' -delete
	@$(MAKE) --no-print-directory BUILD=$(COV_DIR) CC=$(COV_GCC) OPT="-O0 -g" \
	    SANFLAGS="--coverage" test >$(COV_DIR)/test.log 2>&1 || \
	    echo "coverage: WARNING: some suites failed or did not build (see $(COV_DIR)/test.log)"
	@echo "coverage run: $$(tail -n 1 $(COV_DIR)/test.log)"
	@# Baseline (--initial: zero counts from every .gcno) plus the run, so that a source no
	@# suite touches counts as 0% instead of disappearing from the total.
	@$(LCOV) --quiet $(COV_RC) --capture --initial --directory $(COV_DIR)/obj/src \
	    --base-directory . --output-file $(COV_DIR)/base.info 2>$(COV_DIR)/lcov.err || \
	    { cat $(COV_DIR)/lcov.err; exit 1; }
	@if find $(COV_DIR)/obj/src -name '*.gcda' | grep -q .; then \
	    $(LCOV) --quiet $(COV_RC) --capture --directory $(COV_DIR)/obj/src --base-directory . \
	        --output-file $(COV_DIR)/run.info 2>>$(COV_DIR)/lcov.err || { cat $(COV_DIR)/lcov.err; exit 1; }; \
	    $(LCOV) --quiet $(COV_RC) -a $(COV_DIR)/base.info -a $(COV_DIR)/run.info \
	        --output-file $(COV_DIR)/all.info; \
	else cp $(COV_DIR)/base.info $(COV_DIR)/all.info; fi
	@$(LCOV) --quiet $(COV_RC) --extract $(COV_DIR)/all.info '$(CURDIR)/src/*' \
	    --output-file $(COV_DIR)/src.info
	@$(GENHTML) --quiet $(COV_RC) --output-directory $(COV_DIR)/html $(COV_DIR)/src.info >/dev/null 2>&1 || true
	@echo "coverage of src/ per file (lines, branches):"
	@$(LCOV) $(COV_RC) --list $(COV_DIR)/src.info 2>/dev/null | grep -E '[|]' | sed 's/^/  /'
	@$(LCOV) $(COV_RC) --summary $(COV_DIR)/src.info 2>&1 | grep -E 'lines|branches' | \
	    awk -v ml=$(COV_MIN_LINES) -v mb=$(COV_MIN_BRANCHES) '{ \
	        pct = $$2; sub(/%/, "", pct); goal = ($$1 ~ /^lines/) ? ml : mb; \
	        printf "coverage total %-10s %s (target >= %s%%%s)\n", $$1, $$2 " " $$3 " " $$4 " " $$5 " " $$6, goal, \
	            (pct + 0 >= goal) ? "" : ", BELOW TARGET" }'
	@echo "html report: $(COV_DIR)/html/index.html"
