#!/bin/sh
# Flash footprint of minimal firmwares (make bench-target): for each filter and target, links
# test/target/fw_size.c -Os with --gc-sections against the -Os library and the toolchain
# runtime, and splits the flash bytes (.text + .rodata + .data initialisers + unwind tables)
# by origin from the link map: imuq (libimuq.a), libgcc (soft-float and integer helpers),
# libm, libc (memcpy), and the skeleton (vector table, reset, main: test/target/fw_size.c).
# Usage: fw_size.sh OS_DIR OUT_DIR "TARGETS"   (OS_DIR: build/target-Os with <t>/libimuq.a)
# Prints a markdown table; the images and maps stay in OUT_DIR.
os=$1
out=$2
targets=$3
cc=${ARM_CC:-arm-none-eabi-gcc}
mkdir -p "$out"
arch() {
    case "$1" in
    m0) echo "-mcpu=cortex-m0 -mthumb" ;;
    m4f) echo "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard" ;;
    m7) echo "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard" ;;
    esac
}
fname() {
    case "$1" in
    1) echo "Madgwick float32" ;; 2) echo "Madgwick Q1.30" ;;
    3) echo "robust float32" ;; 4) echo "robust Q1.30" ;;
    esac
}
# split MAP -> "imuq libgcc libm libc skeleton total" (bytes of loaded input sections)
split() {
    awk '
        function hex(h,   i, v, d) {
            v = 0
            h = tolower(substr(h, 3))
            for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1
            return v
        }
        /^[.]text|^[.]ARM[.]exidx|^[.]data/ { inout = 1 }
        /^[.]bss|^[.]comment|^[.]debug|^[.]ARM[.]attributes|^\/DISCARD\// { inout = 0 }
        !inout { next }
        # an input section: " .name 0xADDR 0xSIZE origin", possibly wrapped after the name
        /^ [.*]/ && NF == 1 { pend = 1; next }
        {
            if (pend && $1 ~ /^0x/ && NF >= 3) { addr = $1; size = $2; o = $3; pend = 0 }
            else if ($1 ~ /^[.]/ && $2 ~ /^0x/ && NF >= 4) { addr = $2; size = $3; o = $4 }
            else if ($1 == "*fill*" && NF >= 3) { addr = $2; size = $3; o = "fill" }
            else next
            if (addr !~ /^0x/ || size !~ /^0x/) next
            n = hex(size)
            if (o ~ /libimuq[.]a/) imuq += n
            else if (o ~ /libgcc[.]a/) gcc += n
            else if (o ~ /libm[.]a/) m += n
            else if (o ~ /libc[.]a|libc_nano[.]a/) c += n
            else sk += n
        }
        END { printf "%d %d %d %d %d %d\n", imuq, gcc, m, c, sk, imuq + gcc + m + c + sk }' "$1"
}
echo "| filter, calls | target | flash total | imuq | libgcc | libm | libc | skeleton |"
echo "|---|---|---:|---:|---:|---:|---:|---:|"
for f in 1 2 3 4; do
    for calls in 1 2; do
        for t in $targets; do
            lib="$os/$t/libimuq.a"
            [ -f "$lib" ] || continue
            img="$out/fw-$f-$calls-$t.elf"
            # shellcheck disable=SC2046
            if ! $cc -std=c99 -Os $(arch "$t") -ffunction-sections -fdata-sections -Iinclude \
                -DFW_FILTER=$f -DFW_CALLS=$calls -nostartfiles -nostdlib -Wl,--gc-sections \
                -Wl,--no-warn-rwx-segments -T test/target/fw_size.ld -Wl,-Map="$img.map" \
                -o "$img" test/target/fw_size.c "$lib" -Wl,--start-group -lm -lc -lgcc \
                -Wl,--end-group 2>"$img.log"; then
                echo "| $(fname $f), $([ $calls = 1 ] && echo "MARG update only" || echo "init + both updates + get_quat") | $t | link failed (see $img.log) | | | | | |"
                continue
            fi
            set -- $(split "$img.map")
            tot=$(arm-none-eabi-size -A "$img" | awk '$1 == ".text" || $1 == ".data" || $1 == ".ARM.exidx" { s += $2 } END { print s }')
            echo "| $(fname $f), $([ $calls = 1 ] && echo "MARG update only" || echo "init + both updates + get_quat") | $t | $tot | $1 | $2 | $3 | $4 | $5 |"
        done
    done
done
