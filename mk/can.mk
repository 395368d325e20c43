# mk/can.mk -- CAN codec: interop with cantools and tshark (issue 6, library side). Owner: H3.
#
#   make interop        `make run` (H4: imuq-sim writes build/run/imuq.log and imuq.pcap), then
#                       host_sim/interop_check.py: `cantools decode docs/imuq.dbc` decodes every
#                       frame of the log, its values equal `imuq-canrx --values` within one LSB,
#                       the E2E CRCs recomputed in Python match, and
#                       `tshark -r imuq.pcap -T fields -e can.id -e data.data` shows the same IDs
#                       and bytes as the log. cantools comes from PyPI into $(BUILD)/venv.
#   make interop-check  the same checks on the files already in build/run (no rebuild, no run).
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

# test_can also checks the host-side value formatter (host_sim/can_values.c), alone.
IMUQ_TEST_EXTRA_test_can := $(BUILD)/obj/host_sim/can_values.o

.PHONY: interop interop-check can-vectors

$(CAN_VENV_STAMP):
	python3 -m venv $(CAN_VENV)
	$(CAN_VENV)/bin/pip install --quiet --disable-pip-version-check cantools
	@$(CAN_PY) -c "import cantools; print('interop: cantools', cantools.__version__)"
	@touch $@

INTEROP_CMD = $(CAN_PY) host_sim/interop_check.py --dbc docs/imuq.dbc --log $(INTEROP_LOG) \
	--canrx "$(INTEROP_CANRX)" --pcap $(INTEROP_PCAP) --cantools $(CAN_CANTOOLS) --tshark $(TSHARK)

interop: run $(CAN_VENV_STAMP)
	$(INTEROP_CMD)

interop-check: $(CAN_VENV_STAMP)
	$(INTEROP_CMD)

can-vectors: $(CAN_VENV_STAMP)
	$(CAN_PY) test/gen/gen_can_vectors.py > test/ref/can_vectors.h.tmp
	mv test/ref/can_vectors.h.tmp test/ref/can_vectors.h
	@echo "can-vectors: test/ref/can_vectors.h regenerated"
