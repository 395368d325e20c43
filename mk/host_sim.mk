# mk/host_sim.mk -- host simulator. See docs/host-sim.md.
#
#   make tools            build/bin/imuq-sim and build/bin/imuq-canrx (plain `make` too)
#   make run [CAN=vcan0]  the built-in scenario -> build/run/{imuq.log,imuq.pcap,
#                         orientation.svg,orientation.csv,orientation.html}, then imuq-canrx
#                         decodes the log;
#                         prints both summaries. CAN=IFACE also sends on that interface.
#   make test-socketcan   the real SocketCAN round trip (classic + FD) on vcan0: on the host
#                         when it has AF_CAN and vcan, else inside a QEMU-booted Debian kernel
#                         (packages fetched with apt-get download into $(BUILD)/socketcan).

HOST_SIM_BIN := $(BUILD)/bin
HOST_SIM_TOOLS := $(HOST_SIM_BIN)/imuq-sim $(HOST_SIM_BIN)/imuq-canrx
RUN_DIR := $(BUILD)/run
SOCKETCAN_DIR := $(BUILD)/socketcan
CAN ?=

.PHONY: run test-socketcan

tools: $(HOST_SIM_TOOLS)

$(HOST_SIM_BIN)/imuq-sim: $(BUILD)/obj/host_sim/cli/sim_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

$(HOST_SIM_BIN)/imuq-canrx: $(BUILD)/obj/host_sim/cli/canrx_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $^ $(LDLIBS_ALL)

-include $(BUILD)/obj/host_sim/cli/sim_main.d $(BUILD)/obj/host_sim/cli/canrx_main.d

run: lib tools
	@mkdir -p $(RUN_DIR)
	@echo "== imuq-sim: built-in scenario -> $(RUN_DIR)/{imuq.log,imuq.pcap,orientation.svg,orientation.csv,orientation.html}$(if $(CAN), and $(CAN))"
	$(HOST_SIM_BIN)/imuq-sim --log $(RUN_DIR)/imuq.log --pcap $(RUN_DIR)/imuq.pcap \
	    --svg $(RUN_DIR)/orientation.svg --csv $(RUN_DIR)/orientation.csv \
	    --html $(RUN_DIR)/orientation.html $(if $(CAN),--can $(CAN))
	@echo
	@echo "== imuq-canrx: decoding $(RUN_DIR)/imuq.log"
	$(HOST_SIM_BIN)/imuq-canrx --log $(RUN_DIR)/imuq.log --strict --quiet

# ---- make test-socketcan ---------------------------------------------------------------------
# Static binaries for the guest (and the host-mode check), the initramfs writer, then the
# script does the rest (host run, or download + initramfs + QEMU boot).
SC_STATIC := $(SOCKETCAN_DIR)/bin/imuq-sim $(SOCKETCAN_DIR)/bin/imuq-canrx $(SOCKETCAN_DIR)/bin/init

$(SOCKETCAN_DIR)/bin/imuq-sim: $(BUILD)/obj/host_sim/cli/sim_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) -static -o $@ $^ $(LDLIBS_ALL)

$(SOCKETCAN_DIR)/bin/imuq-canrx: $(BUILD)/obj/host_sim/cli/canrx_main.o $(IMUQ_HOST_LIB) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) -static -o $@ $^ $(LDLIBS_ALL)

$(SOCKETCAN_DIR)/bin/init: host_sim/qemu/socketcan_check.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -static -o $@ $<

$(SOCKETCAN_DIR)/mkcpio: host_sim/qemu/mkcpio.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -o $@ $<

test-socketcan: $(SC_STATIC) $(SOCKETCAN_DIR)/mkcpio
	@sh host_sim/qemu/test_socketcan.sh $(SOCKETCAN_DIR)

# ---- host suites -----------------------------------------------------------------------------
IMUQ_TEST_HOST_test_host_transport := 1
IMUQ_TEST_HOST_test_host_sim := 1
IMUQ_TEST_HOST_test_robust_rates := 1
