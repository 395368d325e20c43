# mk/fuzz.mk -- libFuzzer targets.
#
#   make fuzz [FUZZ_SECONDS=30] [FUZZ_TARGETS="can quat_f32"]   (FUZZ_SECONDS=0: replay the
#       committed seeds and the local work corpus once, a quick regression check)
#       builds libimuq (and the host library) with clang, ASan, UBSan and fuzzer coverage in
#       $(FUZZ_BUILD), then builds and runs each target of test/fuzz/fuzz_<name>.c for
#       FUZZ_SECONDS seconds, starting from its committed seed corpus test/fuzz/corpus/<name>/.
#       A target is built only when every symbol named on its "fuzz-needs:" line is defined
#       in the libraries (so `make fuzz` works while modules are still landing; it says which
#       targets it skipped and why). Any finding (crash, sanitizer report, broken property,
#       timeout, leak) fails the run; the input is saved as $(FUZZ_BUILD)/artifacts/<name>-*.
#       Reproduce with: $(FUZZ_BUILD)/bin/fuzz_<name> <artifact>
#   make fuzz FUZZ_RUNS=N   N executions per target from a fixed seed instead of a time
#       budget: deterministic, so CI uses it (a finding then fails the change that made it).
#   make fuzz-build   build the targets only.
#
# Debian packages: clang (14 tested) and libclang-rt-14-dev (libFuzzer and the sanitizer
# runtimes; the clang package pulls it in on Debian 12).

FUZZ_SECONDS ?= 30
FUZZ_CC ?= clang
FUZZ_BUILD ?= $(BUILD)/fuzz
FUZZ_TARGETS ?= $(patsubst test/fuzz/fuzz_%.c,%,$(sort $(wildcard test/fuzz/fuzz_*.c)))
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

.PHONY: fuzz fuzz-build fuzz-libs

# libimuq is required; the host library is optional (host_sim/ may be mid-change), and the
# targets that need it are skipped when it did not build.
FUZZ_SUBMAKE = $(MAKE) --no-print-directory BUILD=$(FUZZ_BUILD) CC=$(FUZZ_CC) OPT="-O1 -g" \
	    SANFLAGS="$(FUZZ_SAN) -fsanitize=fuzzer-no-link"
fuzz-libs:
	@mkdir -p $(FUZZ_BUILD)
	@$(FUZZ_SUBMAKE) $(FUZZ_BUILD)/libimuq.a >$(FUZZ_BUILD)/libs.log 2>&1 || \
	    { tail -n 30 $(FUZZ_BUILD)/libs.log; exit 1; }
	@rm -f $(FUZZ_BUILD)/libimuqhost.a
	@$(FUZZ_SUBMAKE) $(FUZZ_BUILD)/libimuqhost.a >$(FUZZ_BUILD)/hostlib.log 2>&1 || \
	    echo "fuzz: host library did not build (see $(FUZZ_BUILD)/hostlib.log); host targets skip"

fuzz-build: fuzz-libs
	@FUZZ_CC="$(FUZZ_CC)" FUZZ_SAN="$(FUZZ_SAN)" FUZZ_WARN="$(IMUQ_WARN)" STD=$(STD) \
	    sh test/fuzz/run.sh build $(FUZZ_BUILD) 0 $(FUZZ_TARGETS)

FUZZ_RUNS ?= 0
fuzz: fuzz-libs
	@FUZZ_RUNS=$(FUZZ_RUNS) FUZZ_CC="$(FUZZ_CC)" FUZZ_SAN="$(FUZZ_SAN)" FUZZ_WARN="$(IMUQ_WARN)" STD=$(STD) \
	    sh test/fuzz/run.sh run $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)
