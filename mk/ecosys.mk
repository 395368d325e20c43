# mk/ecosys.mk -- the firmware ecosystems: PlatformIO, Arduino, ESP-IDF, Zephyr.
#
#   make arduino        build/arduino/imuq-<version>.zip: the Arduino library layout (library.
#                       properties, src/ = the library sources of sources.mk + public headers
#                       under src/imuq/ + src/imuq.h, examples/<Name>/<Name>.ino)
#   make arduino-check  the zip against the Arduino library specification
#                       (test/tools/check_arduino_library.py), then every example sketch
#                       compiled as C++ for Cortex-M0
#                       and for AVR (Uno; Mega 2560 for FixedPoint and MargSerial) against
#                       test/util/arduino/Arduino.h, with the library's src/ built the way
#                       the Arduino IDE does, each run under QEMU for 300 loop() calls
#   make pio-check      `pio pkg pack` of library.json (PlatformIO from PyPI) and the tarball
#                       checked to hold exactly the library, headers, examples and licence
#   make idf-check      CMakeLists.txt's ESP-IDF branch through an emulation of the IDF
#                       entry points (test/cmake/idf_check.cmake), and idf_component.yml
#                       through `compote component pack` (idf-component-manager from PyPI)
#   make zephyr-check   zephyr/module.yml against the module schema, zephyr/Kconfig through
#                       kconfiglib, zephyr/CMakeLists.txt through emulated zephyr_library_*
#                       calls, and `west manifest --validate` of a west.yml listing imuq
#   make ecosys-negative  the hand-written checkers (Arduino spec, module.yml schema) reject
#                       broken copies, each with its message
#   make ecosys-check   all of the above
# Python tools come from a venv under $(BUILD) (created on first use, pip from PyPI).

ECOSYS_DIR := $(BUILD)/ecosys
ECOSYS_VENV ?= $(BUILD)/ecosys-venv
ECOSYS_PY := $(ECOSYS_VENV)/bin/python
ECOSYS_PIP_PKGS := platformio west kconfiglib pyyaml idf-component-manager
IMUQ_VERSION := $(shell sed -n 's/^project.imuq VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
ARDUINO_STAGE := $(BUILD)/arduino/imuq
ARDUINO_ZIP := $(BUILD)/arduino/imuq-$(IMUQ_VERSION).zip
# internal headers travel with the sources (folders of the tree layout kept)
IMUQ_INTERNAL_HDRS := $(sort $(wildcard src/*.h src/*/*.h))
ARDUINO_EXAMPLES := $(sort $(dir $(wildcard examples/*/*.ino)))

.PHONY: arduino arduino-check pio-check idf-check zephyr-check ecosys-check ecosys-venv ecosys-negative
ecosys-check: arduino-check ecosys-negative pio-check idf-check zephyr-check

ecosys-venv: $(ECOSYS_VENV)/.installed
$(ECOSYS_VENV)/.installed:
	python3 -m venv $(ECOSYS_VENV)
	$(ECOSYS_VENV)/bin/pip install -q $(ECOSYS_PIP_PKGS)
	@touch $@

arduino: $(ARDUINO_ZIP)
$(ARDUINO_ZIP): library.properties LICENSE README.md sources.mk $(IMUQ_LIB_SRCS) $(IMUQ_HDRS) \
	    $(IMUQ_INTERNAL_HDRS) $(wildcard examples/*/*.ino) mk/ecosys.mk
	rm -rf $(BUILD)/arduino
	@mkdir -p $(ARDUINO_STAGE)/src/imuq
	cp library.properties LICENSE README.md $(ARDUINO_STAGE)/
	for f in $(IMUQ_LIB_SRCS) $(IMUQ_INTERNAL_HDRS); do \
	    mkdir -p $(ARDUINO_STAGE)/$$(dirname $$f) && cp $$f $(ARDUINO_STAGE)/$$f || exit 1; done
	cp $(IMUQ_HDRS) $(ARDUINO_STAGE)/src/imuq/
	printf '%s\n' '/* imuq for Arduino: the umbrella header (the public headers are in imuq/). */' \
	    '#include "imuq/imuq.h"' >$(ARDUINO_STAGE)/src/imuq.h
	for d in $(ARDUINO_EXAMPLES); do mkdir -p $(ARDUINO_STAGE)/$$d && cp $$d*.ino $(ARDUINO_STAGE)/$$d || exit 1; done
	cd $(BUILD)/arduino && python3 -m zipfile -c $(notdir $@) imuq
	@echo "arduino: $@"

arduino-check: $(ARDUINO_ZIP)
	rm -rf $(ECOSYS_DIR)/arduino $(ECOSYS_DIR)/arduino-build && mkdir -p $(ECOSYS_DIR)/arduino
	python3 -m zipfile -e $(ARDUINO_ZIP) $(ECOSYS_DIR)/arduino/
	python3 test/tools/check_arduino_library.py $(ECOSYS_DIR)/arduino/imuq --repo . --version $(IMUQ_VERSION)
	sh test/scripts/arduino_sketches.sh $(ECOSYS_DIR)/arduino/imuq $(ECOSYS_DIR)/arduino-build

# the hand-written checkers reject broken copies (test/scripts/ecosys_negative.sh)
ecosys-negative: $(ARDUINO_ZIP) $(ECOSYS_VENV)/.installed
	rm -rf $(ECOSYS_DIR)/negative && mkdir -p $(ECOSYS_DIR)/negative
	python3 -m zipfile -e $(ARDUINO_ZIP) $(ECOSYS_DIR)/negative/
	sh test/scripts/ecosys_negative.sh $(ECOSYS_DIR)/negative/imuq $(ECOSYS_DIR)/negative/work $(ECOSYS_PY)

pio-check: $(ECOSYS_VENV)/.installed
	rm -rf $(ECOSYS_DIR)/pio && mkdir -p $(ECOSYS_DIR)/pio
	$(ECOSYS_PY) test/tools/check_pio_pack.py --repo . --work $(ECOSYS_DIR)/pio \
	    --pio $(ECOSYS_VENV)/bin/pio --version $(IMUQ_VERSION)

idf-check: $(ECOSYS_VENV)/.installed
	rm -rf $(ECOSYS_DIR)/idf
	cmake -DIMUQ_DIR=$(CURDIR) -DWORK=$(CURDIR)/$(ECOSYS_DIR)/idf -P test/cmake/idf_check.cmake
	$(ECOSYS_PY) test/tools/check_idf_manifest.py --repo . --work $(ECOSYS_DIR)/idf-pack \
	    --compote $(ECOSYS_VENV)/bin/compote --version $(IMUQ_VERSION)

zephyr-check: $(ECOSYS_VENV)/.installed
	rm -rf $(ECOSYS_DIR)/zephyr
	$(ECOSYS_PY) test/tools/check_zephyr_module.py --repo . --work $(ECOSYS_DIR)/zephyr \
	    --west $(ECOSYS_VENV)/bin/west
