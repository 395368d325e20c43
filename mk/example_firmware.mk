# mk/example_firmware.mk -- the example firmware of examples/firmware/.
#
#   make example-firmware   build it (arm-none-eabi-gcc), run it under QEMU (netduinoplus2,
#                           STM32F405), and compare every quaternion it prints on USART1 with
#                           build/bin/imuq-replay (robust filter) over the same samples,
#                           built from this tree: each component within 1e-5. Fails also
#                           if the image links a double-precision helper.

EXFW_DIR := $(BUILD)/example-firmware
EXFW_QEMU ?= qemu-system-arm
EXFW_PY ?= python3

.PHONY: example-firmware
example-firmware: $(BUILD)/bin/imuq-replay
	@mkdir -p $(EXFW_DIR)
	$(EXFW_PY) examples/firmware/gen_recording.py test/data/broad_07_excerpt.csv \
	    --check examples/firmware/recording.c --csv-out $(EXFW_DIR)/excerpt.csv
	$(MAKE) -C examples/firmware OUT=$(abspath $(EXFW_DIR)) IMUQ=$(CURDIR) \
	    EXTRA_CFLAGS=-DEXAMPLE_QEMU_EXIT
	@if arm-none-eabi-nm $(EXFW_DIR)/imuq-example.elf | grep -E ' __aeabi_(d|f2d|d2f)'; then \
	    echo "example-firmware: double-precision helpers linked in"; exit 1; fi
	timeout 120 $(EXFW_QEMU) -M netduinoplus2 -nographic -monitor none -serial stdio \
	    -semihosting-config enable=on,target=native \
	    -kernel $(EXFW_DIR)/imuq-example.elf >$(EXFW_DIR)/usart1.txt
	@head -n 3 $(EXFW_DIR)/usart1.txt; echo ...; tail -n 2 $(EXFW_DIR)/usart1.txt
	$(BUILD)/bin/imuq-replay --in $(EXFW_DIR)/excerpt.csv --out $(EXFW_DIR)/host.csv \
	    --filter robust --earth enu \
	    --rate $$(sed -n 's/.* samples at \([0-9.]*\) Hz.*/\1/p' $(EXFW_DIR)/usart1.txt)
	$(EXFW_PY) test/tools/firmware_vs_host.py $(EXFW_DIR)/usart1.txt $(EXFW_DIR)/host.csv --tol 1e-5
	@# the comparison can fail: the same output against the IMU-only (no magnetometer) replay
	@$(BUILD)/bin/imuq-replay --in $(EXFW_DIR)/excerpt.csv --out $(EXFW_DIR)/host-6d.csv \
	    --filter robust --earth enu --6d \
	    --rate $$(sed -n 's/.* samples at \([0-9.]*\) Hz.*/\1/p' $(EXFW_DIR)/usart1.txt)
	@if $(EXFW_PY) test/tools/firmware_vs_host.py $(EXFW_DIR)/usart1.txt $(EXFW_DIR)/host-6d.csv \
	    --tol 1e-5 >$(EXFW_DIR)/negative.txt; then \
	    echo "example-firmware: the comparison accepted the IMU-only replay"; exit 1; \
	else echo "example-firmware: and it rejects the IMU-only replay ($$(head -n 1 $(EXFW_DIR)/negative.txt | sed 's/.*max/max/'))"; fi
