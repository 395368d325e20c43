#!/bin/sh
# Runs one test or benchmark image under QEMU with semihosting; the exit status is the
# image's (SYS_EXIT_EXTENDED code), 124 on a timeout.
# Usage: run_qemu.sh TARGET IMAGE.elf [extra qemu options...]
#   TARGET: m0 (micro:bit, Cortex-M0), m3 (mps2-an385), m4f (mps2-an386), m7 (mps2-an500),
#           rv32 (virt, RV32IMAC)
target=$1
elf=$2
shift 2
timeout_s=${IMUQ_QEMU_TIMEOUT:-300}
semi="-semihosting-config enable=on,target=native"
case "$target" in
m0) exec timeout "$timeout_s" qemu-system-arm -M microbit -nographic -monitor none $semi "$@" -kernel "$elf" ;;
m3) exec timeout "$timeout_s" qemu-system-arm -M mps2-an385 -nographic -monitor none $semi "$@" -kernel "$elf" ;;
m4f) exec timeout "$timeout_s" qemu-system-arm -M mps2-an386 -nographic -monitor none $semi "$@" -kernel "$elf" ;;
m7) exec timeout "$timeout_s" qemu-system-arm -M mps2-an500 -nographic -monitor none $semi "$@" -kernel "$elf" ;;
rv32) exec timeout "$timeout_s" qemu-system-riscv32 -M virt -bios none -nographic -monitor none $semi "$@" -kernel "$elf" ;;
*) echo "run_qemu.sh: unknown target $target" >&2; exit 2 ;;
esac
