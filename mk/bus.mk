# mk/bus.mk -- DroneCAN and CANopen (issue 17): interop with the real Python clients.
#
#   make interop-bus     (also run by `make interop`) imuq-sim --protocol dronecan plays the
#                        `make run` scenario into $(BUS_RUN)/dronecan.{log,pcap,csv}; then
#                        host_sim/tools/dronecan_interop.py: the `dronecan` package (PyPI)
#                        reassembles and CRC-checks every transfer, names every type, and its
#                        values equal imuq-canrx --protocol dronecan --values exactly; every
#                        Solution is within float16 resolution of the estimate sent. Then
#                        imuq-sim --protocol canopen -> $(BUS_RUN)/canopen.{log,csv} and
#                        host_sim/tools/canopen_interop.py: the `canopen` package loads
#                        docs/imuq.eds, decodes every TPDO with the EDS mapping (raw values
#                        equal imuq-canrx's; physical values within one LSB of the estimate),
#                        boot-up first, heartbeat at the EDS period.
#   make bus-load        the make-run scenario once per protocol (imuq, dronecan, canopen): frames
#                        per message and bus load at 500 kbit/s and 1 Mbit/s (the table of
#                        docs/can-protocol.md "Which protocol").
#   make eds             regenerate docs/imuq.eds (host_sim/tools/gen_eds.py); committed.
#   make slcan-session   real clients over SLCAN on a pseudo-terminal (imuq-sim --slcan
#                        pty:LINK --realtime): a dronecan node gets Solution and NodeStatus and
#                        a GetNodeInfo answer; a canopen master resets, reads every EDS entry
#                        back by SDO, gets the abort codes, NMT-starts, changes the heartbeat,
#                        receives TPDOs at their rates, re-maps TPDO1, stops the node
#                        (host_sim/tools/slcan_session.py; about 25 s).
#   make dronecan-vectors  regenerate test/ref/dronecan_vectors.h (frames serialised by the
#                        dronecan package, compared byte for byte by test_dronecan); committed.
#
# The packages go into $(BUS_VENV) (python3 -m venv; Debian package python3-venv).

BUS_VENV := $(BUILD)/venv-bus
BUS_PY := $(BUS_VENV)/bin/python
BUS_VENV_STAMP := $(BUS_VENV)/.installed
BUS_RUN := $(BUILD)/run-bus
BUS_PIP_PACKAGES ?= dronecan canopen python-can pyserial

.PHONY: interop-bus dronecan-vectors eds slcan-session bus-load

$(BUS_VENV_STAMP): mk/bus.mk
	python3 -m venv $(BUS_VENV)
	$(BUS_VENV)/bin/pip install --quiet --disable-pip-version-check $(BUS_PIP_PACKAGES)
	@$(BUS_PY) -c "import dronecan, canopen; print('interop-bus: dronecan', dronecan.__version__, '/ canopen', canopen.__version__)"
	@touch $@

interop: interop-bus

interop-bus: lib tools $(BUS_VENV_STAMP)
	@mkdir -p $(BUS_RUN)
	@echo "== interop-bus: imuq-sim --protocol dronecan -> $(BUS_RUN)/dronecan.log"
	$(HOST_SIM_BIN)/imuq-sim --protocol dronecan --log $(BUS_RUN)/dronecan.log \
	    --pcap $(BUS_RUN)/dronecan.pcap --csv $(BUS_RUN)/dronecan.csv
	$(HOST_SIM_BIN)/imuq-canrx --protocol dronecan --log $(BUS_RUN)/dronecan.log --strict --quiet
	$(BUS_PY) host_sim/tools/dronecan_interop.py --log $(BUS_RUN)/dronecan.log \
	    --canrx "$(HOST_SIM_BIN)/imuq-canrx --protocol dronecan --values --log {log}" \
	    --csv $(BUS_RUN)/dronecan.csv
	@echo "== interop-bus: imuq-sim --protocol canopen -> $(BUS_RUN)/canopen.log"
	$(HOST_SIM_BIN)/imuq-sim --protocol canopen --log $(BUS_RUN)/canopen.log \
	    --pcap $(BUS_RUN)/canopen.pcap --csv $(BUS_RUN)/canopen.csv
	$(HOST_SIM_BIN)/imuq-canrx --protocol canopen --log $(BUS_RUN)/canopen.log --strict --quiet
	$(BUS_PY) host_sim/tools/canopen_interop.py --eds docs/imuq.eds --log $(BUS_RUN)/canopen.log \
	    --canrx "$(HOST_SIM_BIN)/imuq-canrx --protocol canopen --values --log {log}" \
	    --csv $(BUS_RUN)/canopen.csv

slcan-session: lib tools $(BUS_VENV_STAMP)
	$(BUS_PY) host_sim/tools/slcan_session.py --sim $(HOST_SIM_BIN)/imuq-sim --eds docs/imuq.eds \
	    --dir $(BUILD)/slcan

bus-load: tools
	@for p in imuq dronecan canopen; do \
	    $(HOST_SIM_BIN)/imuq-sim --protocol $$p | sed -n '/^  protocol/,/^  bus load/p'; done

eds:
	python3 host_sim/tools/gen_eds.py > docs/imuq.eds.tmp
	mv docs/imuq.eds.tmp docs/imuq.eds

dronecan-vectors: $(BUS_VENV_STAMP)
	$(BUS_PY) test/gen/gen_dronecan_vectors.py > test/ref/dronecan_vectors.h.tmp
	mv test/ref/dronecan_vectors.h.tmp test/ref/dronecan_vectors.h
	@echo "dronecan-vectors: test/ref/dronecan_vectors.h regenerated"
