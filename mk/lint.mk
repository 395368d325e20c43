# mk/lint.mk -- static analysis.
#
#   make lint    cppcheck (warning, style, performance, portability) and clang-tidy with the
#                committed .clang-tidy over src/, include/ and host_sim/; fails on any finding.
#   make misra   cppcheck's MISRA C 2012 addon over src/: a report (never fails), written to
#                $(BUILD)/lint/misra.txt with a per-rule count; see docs/reliability.md.
#
# Debian packages: cppcheck (2.10 tested), clang-tidy (14 tested). Every public header is also
# checked on its own (a one-line TU that includes it), which proves it is self-contained.

CPPCHECK ?= cppcheck
CLANG_TIDY ?= clang-tidy
LINT_DIR := $(BUILD)/lint

LINT_LIB_SRCS := $(sort $(wildcard src/*/*.c))
LINT_HOST_SRCS := $(sort $(wildcard host_sim/*/*.c))
LINT_HDRS := $(sort $(wildcard include/imuq/*.h))
LINT_CPPCHECK_FLAGS := --enable=warning,style,performance,portability --inline-suppr \
	--error-exitcode=1 --std=c99 --quiet -Iinclude -Ihost_sim -UIMUQ_CONFIG_HEADER \
	--suppress=missingIncludeSystem \
	--template='{file}:{line}: {severity}: {message} [{id}]'
LINT_TIDY_CFLAGS := -std=$(STD) -Iinclude

.PHONY: lint lint-cppcheck lint-tidy misra

lint: lint-cppcheck lint-tidy
	@echo "lint: cppcheck and clang-tidy clean over src/ include/ host_sim/"

lint-cppcheck:
	@mkdir -p $(LINT_DIR)
	@echo "cppcheck: src/ include/ host_sim/"
	@$(CPPCHECK) $(LINT_CPPCHECK_FLAGS) \
	    src include host_sim 2>$(LINT_DIR)/cppcheck.txt; rc=$$?; \
	    cat $(LINT_DIR)/cppcheck.txt; \
	    if [ $$rc -ne 0 ]; then echo "cppcheck: $$(grep -c ': ' $(LINT_DIR)/cppcheck.txt) finding(s)"; exit 1; fi

# One TU per public header, so that a header that is included by nothing is still checked.
lint-tidy:
	@mkdir -p $(LINT_DIR)/hdr
	@for h in $(LINT_HDRS); do \
	    n=$$(basename $$h .h); \
	    printf '#include "imuq/%s.h"\n' "$$n" > $(LINT_DIR)/hdr/hdr_$$n.c.new; \
	    cmp -s $(LINT_DIR)/hdr/hdr_$$n.c.new $(LINT_DIR)/hdr/hdr_$$n.c || \
	        mv $(LINT_DIR)/hdr/hdr_$$n.c.new $(LINT_DIR)/hdr/hdr_$$n.c; \
	    rm -f $(LINT_DIR)/hdr/hdr_$$n.c.new; \
	done
	@echo "clang-tidy: $(words $(LINT_LIB_SRCS)) src, $(words $(LINT_HOST_SRCS)) host_sim, $(words $(LINT_HDRS)) header TUs"
	@fail=0; : > $(LINT_DIR)/clang-tidy.txt; \
	for f in $(LINT_LIB_SRCS) $(LINT_HDRS:include/imuq/%.h=$(LINT_DIR)/hdr/hdr_%.c); do \
	    $(CLANG_TIDY) --quiet $$f -- $(LINT_TIDY_CFLAGS) >>$(LINT_DIR)/clang-tidy.txt 2>&1 || fail=1; \
	done; \
	for f in $(LINT_HOST_SRCS); do \
	    $(CLANG_TIDY) --quiet $$f -- $(LINT_TIDY_CFLAGS) -Ihost_sim >>$(LINT_DIR)/clang-tidy.txt 2>&1 || fail=1; \
	done; \
	grep -E '(warning|error):' $(LINT_DIR)/clang-tidy.txt | sort -u; \
	if [ $$fail -ne 0 ]; then \
	    echo "clang-tidy: $$(grep -E '(warning|error):' $(LINT_DIR)/clang-tidy.txt | sort -u | wc -l) finding(s); full log $(LINT_DIR)/clang-tidy.txt"; \
	    exit 1; fi

misra:
	@rm -rf $(LINT_DIR)/misra-tree && mkdir -p $(LINT_DIR)/misra-tree/cache
	@cp -R src include $(LINT_DIR)/misra-tree/
	@# cppcheck writes .dump/.ctu-info files next to the sources it checks: a private copy of
	@# the tree keeps concurrent runs (and the work tree) apart and makes every run complete.
	@cd $(LINT_DIR)/misra-tree && $(CPPCHECK) --addon=misra --std=c99 --quiet -Iinclude \
	    -UIMUQ_CONFIG_HEADER --suppress=missingIncludeSystem --cppcheck-build-dir=cache \
	    --template='{file}:{line}: {id}: {message}' src 2>../misra.txt || true
	@echo "MISRA C 2012 (cppcheck addon, report only): $$(grep -c 'misra-c2012' $(LINT_DIR)/misra.txt) finding(s) over src/"
	@grep -o 'misra-c2012-[0-9.]*' $(LINT_DIR)/misra.txt | sort -t- -k3 -V | uniq -c | \
	    awk '{printf "  rule %-6s %5d\n", substr($$2, 13), $$1}'
	@echo "full list: $(LINT_DIR)/misra.txt"
