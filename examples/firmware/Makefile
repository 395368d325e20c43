# examples/firmware/Makefile -- builds imuq-example.elf for the Netduino Plus 2 (STM32F405).
#
#   make                      build $(OUT)/imuq-example.elf (and .bin for flashing)
#   make run                  run it under QEMU (netduinoplus2), USART1 on the terminal
#
# The library sources come from imuq's sources.mk (IMUQ is the repository's top folder);
# --gc-sections drops what the example does not call.

IMUQ ?= ../..
OUT ?= build
include $(IMUQ)/sources.mk

CC := arm-none-eabi-gcc
OBJCOPY := arm-none-eabi-objcopy
QEMU ?= qemu-system-arm
ARCH := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
# -fno-math-errno: sqrtf becomes one vsqrt.f32 instruction.
CFLAGS := -std=c99 -O2 -g $(ARCH) -fno-math-errno -ffunction-sections -fdata-sections \
	  -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow -Wundef -Werror \
	  -I$(IMUQ)/include $(EXTRA_CFLAGS)
LDFLAGS := $(ARCH) -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections \
	   -T netduinoplus2.ld -Wl,--no-warn-rwx-segments

LIB_SRCS := $(addprefix $(IMUQ)/,$(IMUQ_SRCS_CORE) $(IMUQ_SRCS_ROBUST))
APP_SRCS := startup.c main.c recording.c
OBJS := $(APP_SRCS:%.c=$(OUT)/%.o) $(LIB_SRCS:$(IMUQ)/%.c=$(OUT)/imuq/%.o)

.PHONY: all run clean
all: $(OUT)/imuq-example.elf $(OUT)/imuq-example.bin

$(OUT)/%.o: %.c recording.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -c $< -o $@

$(OUT)/imuq/%.o: $(IMUQ)/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -c $< -o $@

$(OUT)/imuq-example.elf: $(OBJS) netduinoplus2.ld
	$(CC) $(LDFLAGS) -o $@ $(OBJS) -lm
	arm-none-eabi-size $@

$(OUT)/imuq-example.bin: $(OUT)/imuq-example.elf
	$(OBJCOPY) -O binary $< $@

# Without EXAMPLE_QEMU_EXIT the firmware idles after the recording: stop QEMU with Ctrl-A X.
run: $(OUT)/imuq-example.elf
	$(QEMU) -M netduinoplus2 -nographic -monitor none -serial stdio \
	    -semihosting-config enable=on,target=native -kernel $<

clean:
	rm -rf $(OUT)
