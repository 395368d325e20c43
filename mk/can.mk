# mk/can.mk -- CAN codec: interop with cantools and tshark.
#
#   make interop        `make run` (H4: imuq-sim writes build/run/imuq.log and imuq.pcap), then
#                       host_sim/tools/interop_check.py: `cantools decode docs/imuq.dbc` decodes every
#                       frame of the log, its values equal `imuq-canrx --values` within one LSB,
#                       the E2E CRCs recomputed in Python match, and
#                       `tshark -r imuq.pcap -T fields -e can.id -e data.data` shows the same IDs
#                       and bytes as the log. A second pass does the same on a short run with
#                       CAN FD on and node 3. cantools comes from PyPI into $(BUILD)/venv.
#   make interop-check  the same checks on the files already in build/run (no rebuild, no run).
#   make can-bigendian  test_can built for s390x (big-endian) and run under qemu-s390x: the
#                       byte-layout vectors must hold unchanged on a big-endian host. Needs
#                       the Debian packages gcc-s390x-linux-gnu and qemu-user; without them
#                       it says SKIPPED and why.
#   make can-vectors    regenerate test/ref/can_vectors.h (the DBC byte-layout vectors of
#                       test_can) with cantools; the output is committed, `make test` never
#                       needs Python.
#
# Debian packages: python3-venv (the venv), tshark (the pcap check).

CAN_VENV := $(BUILD)/venv
CAN_PY := $(CAN_VENV)/bin/python
CAN_CANTOOLS := $(CAN_VENV)/bin/cantools
CAN_VENV_STAMP := $(CAN_VENV)/.cantools-installed
INTEROP_DIR ?= $(BUILD)/run
INTEROP_LOG ?= $(INTEROP_DIR)/imuq.log
INTEROP_PCAP ?= $(INTEROP_DIR)/imuq.pcap
INTEROP_CANRX ?= $(BUILD)/bin/imuq-canrx --values --log {log}
TSHARK ?= tshark

# The host-side value formatter and receiver statistics (host_sim/transport/can_values.c)
# have their own host suite; test_can is the library codec alone and runs on every target.
IMUQ_TEST_HOST_test_host_can_values := 1

.PHONY: interop interop-check can-vectors can-bigendian

$(CAN_VENV_STAMP):
	python3 -m venv $(CAN_VENV)
	$(CAN_VENV)/bin/pip install --quiet --disable-pip-version-check cantools
	@$(CAN_PY) -c "import cantools; print('interop: cantools', cantools.__version__)"
	@touch $@

INTEROP_CMD = $(CAN_PY) host_sim/tools/interop_check.py --dbc docs/imuq.dbc --log $(INTEROP_LOG) \
	--canrx "$(INTEROP_CANRX)" --pcap $(INTEROP_PCAP) --cantools $(CAN_CANTOOLS) --tshark $(TSHARK)

# Second pass: CAN FD on, node 3 (IDs off the DBC's node 0: cantools decodes with a mask).
INTEROP_FD_DIR := $(BUILD)/interop-fd
INTEROP_FD_SIM ?= $(BUILD)/bin/imuq-sim --fd --node 3 --duration 5 --quiet

interop: run $(CAN_VENV_STAMP)
	$(INTEROP_CMD)
	@mkdir -p $(INTEROP_FD_DIR)
	@echo "== interop, second pass: $(INTEROP_FD_SIM)"
	$(INTEROP_FD_SIM) --log $(INTEROP_FD_DIR)/imuq.log --pcap $(INTEROP_FD_DIR)/imuq.pcap
	$(MAKE) --no-print-directory interop-check INTEROP_DIR=$(INTEROP_FD_DIR)

interop-check: $(CAN_VENV_STAMP)
	$(INTEROP_CMD)

can-vectors: $(CAN_VENV_STAMP)
	$(CAN_PY) test/gen/gen_can_vectors.py > test/ref/can_vectors.h.tmp
	mv test/ref/can_vectors.h.tmp test/ref/can_vectors.h
	@echo "can-vectors: test/ref/can_vectors.h regenerated"

# s390x evaluates float arithmetic in double under ISO excess precision (FLT_EVAL_METHOD 1),
# which -Wdouble-promotion rejects; the imuq targets do not, so use the fast mode here: this
# build exists only to check byte order.
# Debian's gcc-multilib (needed by the -m32 compiler matrix) conflicts with every gcc cross
# compiler, so without s390x-linux-gnu-gcc this uses clang --target=s390x-linux-gnu with the
# cross libc and libgcc (libc6-dev-s390x-cross, libgcc-12-dev-s390x-cross,
# binutils-s390x-linux-gnu), which coexist with gcc-multilib.
CAN_BE_CC ?= $(if $(shell command -v s390x-linux-gnu-gcc),s390x-linux-gnu-gcc -fexcess-precision=fast,clang --target=s390x-linux-gnu)
CAN_BE_RUN ?= qemu-s390x
CAN_BE_SRCS := test/test_can.c test/harness/imuq_test.c $(IMUQ_SRCS_CAN) src/math/status.c src/math/trig_f32.c

can-bigendian:
	@if ! command -v $(firstword $(CAN_BE_CC)) >/dev/null || ! command -v $(CAN_BE_RUN) >/dev/null \
	    || ! [ -f /usr/s390x-linux-gnu/include/stdio.h ]; then \
	    echo "can-bigendian: SKIPPED: $(firstword $(CAN_BE_CC)), the s390x libc or $(CAN_BE_RUN)" \
	         "missing (apt-get install libc6-dev-s390x-cross libgcc-12-dev-s390x-cross" \
	         "binutils-s390x-linux-gnu qemu-user)"; exit 0; fi; \
	mkdir -p $(BUILD)/bigendian && \
	$(CAN_BE_CC) -std=$(STD) -O2 $(IMUQ_WARN) -Iinclude -Itest/harness \
	    -Itest -Ihost_sim -static -o $(BUILD)/bigendian/test_can $(CAN_BE_SRCS) -lm && \
	{ $(CAN_BE_RUN) $(BUILD)/bigendian/test_can >$(BUILD)/bigendian/test_can.log; rc=$$?; \
	  echo "can-bigendian: test_can on s390x (big-endian) under $(CAN_BE_RUN):" \
	       "$$(tail -n 1 $(BUILD)/bigendian/test_can.log)"; \
	  [ $$rc -eq 0 ] || grep FAIL $(BUILD)/bigendian/test_can.log; exit $$rc; }
