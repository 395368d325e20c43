#!/bin/sh
# Builds every example sketch of an unpacked Arduino library the way the Arduino IDE does and
# runs it against the minimal core of test/util/arduino/ (300 loop() calls, simulated clock):
#   - Cortex-M0 (arm-none-eabi-g++), run under QEMU micro:bit, output over semihosting;
#   - AVR (avr-g++, when installed): linked for the Uno (ATmega328P, 32 KB flash) and run under
#     qemu-system-avr -M uno; a sketch listed in AVR_UNO_TOO_BIG must overflow the Uno (the
#     check fails when it fits again, so the list and README stay true) and runs on the
#     Mega 2560 instead.
#   arduino_sketches.sh LIBDIR OUTDIR
# The sketch becomes C++ (#include <Arduino.h> prepended, as arduino-builder does; the
# examples define their functions before use, so no prototypes are generated), -std=gnu++11;
# every .c under LIBDIR/src is compiled with only LIBDIR/src on the include path (what the
# IDE passes), warnings as errors. A run passes when it ends, prints at least 10 "q w x y z"
# lines, no nan/ovf, and its last quaternion has |q| = 1 +- 1e-3.
set -eu
lib=$1
out=$2
top=$(cd "$(dirname "$0")/../.." && pwd)
# The fixed-point filters' 64-bit arithmetic compiles to about 40 KB of AVR code; the robust
# filter's second generation (bias Kalman filter, rotation low-passes) with the float
# helpers of AVR's soft float is about 35 KB in MargSerial.
AVR_UNO_TOO_BIG=${AVR_UNO_TOO_BIG:-FixedPoint MargSerial}
warn="-Wall -Wextra -Werror"
cxxopt="-Os -std=gnu++11 -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections $warn"
fail=0

# build_lib DIR CC FLAGS...: the library as the IDE compiles it (src/ recursively, -I src)
build_lib() {
    d=$1
    cc=$2
    shift 2
    mkdir -p "$d"
    for c in $(cd "$lib" && find src -name '*.c' | sort); do
        "$cc" "$@" -Os -std=gnu11 -ffunction-sections -fdata-sections $warn -I"$lib/src" \
            -c "$lib/$c" -o "$d/$(echo "$c" | tr / _).o"
    done
}

# sketch_cpp NAME: the .ino as arduino-builder hands it to the compiler
sketch_cpp() {
    { echo '#include <Arduino.h>'; echo "#line 1 \"$1.ino\""; cat "$lib/examples/$1/$1.ino"; } >"$out/$1.ino.cpp"
}

# verdict NAME TARGET STATUS TEXT SIZE
verdict() {
    v=$(awk -v rc="$3" '
        /^q / { n++; if ($0 ~ /nan|ovf|inf/) bad = bad " non-finite:" NR;
                w = $2; x = $3; y = $4; z = $5 }
        /^end/ { ended = 1 }
        END {
            norm = sqrt(w * w + x * x + y * y + z * z)
            if (rc != 0 && !ended) print "exit status " rc
            else if (bad != "") print bad
            else if (n < 10) print "only " n+0 " quaternion lines"
            else if (norm < 0.999 || norm > 1.001) print "last |q| = " norm
            else printf "ok: %d lines, last q %s %s %s %s\n", n, w, x, y, z
        }' "$4")
    echo "arduino sketch $1 ($2, $5): $v"
    case $v in ok:*) ;; *) fail=1; tail -n 5 "$4" ;; esac
}

sketches=$(cd "$lib/examples" && ls -d */ | tr -d /)
[ -n "$sketches" ] || { echo "arduino_sketches: no sketch in $lib/examples"; exit 1; }
mkdir -p "$out"
for name in $sketches; do sketch_cpp "$name"; done

# ---- Cortex-M0 under QEMU (micro:bit) ------------------------------------------------------
arm="-mcpu=cortex-m0 -mthumb"
build_lib "$out/m0/lib" arm-none-eabi-gcc $arm -fno-math-errno
arm-none-eabi-g++ $arm $cxxopt -I"$top/test/util/arduino" -I"$top/test/target" \
    -c "$top/test/util/arduino/core.cpp" -o "$out/m0/core.o"
for c in startup_cm.c target_io.c; do
    arm-none-eabi-gcc $arm -Os -std=c99 $warn -I"$top/test/target" -c "$top/test/target/$c" -o "$out/m0/$c.o"
done
for name in $sketches; do
    arm-none-eabi-g++ $arm $cxxopt -I"$top/test/util/arduino" -I"$lib/src" -c "$out/$name.ino.cpp" -o "$out/m0/$name.o"
    arm-none-eabi-gcc $arm --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections \
        -L"$top/test/target" -T microbit.ld -Wl,--undefined=imuq_target_vectors \
        -Wl,--no-warn-rwx-segments -o "$out/m0/$name.elf" \
        "$out/m0/$name.o" "$out/m0/core.o" "$out/m0/startup_cm.c.o" "$out/m0/target_io.c.o" \
        "$out"/m0/lib/*.o -lm
    rc=0
    timeout 60 qemu-system-arm -M microbit -nographic -monitor none \
        -semihosting-config enable=on,target=native -kernel "$out/m0/$name.elf" >"$out/m0/$name.txt" 2>&1 || rc=$?
    size=$(arm-none-eabi-size "$out/m0/$name.elf" | awk 'NR == 2 { print $1 + $2 " B flash, " $2 + $3 " B RAM" }')
    verdict "$name" "Cortex-M0" "$rc" "$out/m0/$name.txt" "$size"
done

# ---- AVR under qemu-system-avr: Uno, or Mega 2560 for what the Uno cannot hold --------------
if ! command -v avr-gcc >/dev/null 2>&1 || ! command -v qemu-system-avr >/dev/null 2>&1; then
    echo "arduino sketches: AVR skipped (no avr-gcc or qemu-system-avr)"
    exit $fail
fi
# run_avr MCU MACHINE NAME: link, run until the core prints "end" (QEMU's AVR boards cannot
# exit, so the run is stopped here, by its pid), give the verdict
run_avr() {
    mcu=$1
    machine=$2
    name=$3
    d="$out/$mcu"
    elf="$d/$name.elf"
    rm -f "$d/$name.txt"
    timeout 60 qemu-system-avr -M "$machine" -nographic -monitor none -serial stdio -bios "$elf" \
        >"$d/$name.txt" 2>&1 &
    pid=$!
    i=0
    while [ $i -lt 240 ] && ! grep -q '^end' "$d/$name.txt" 2>/dev/null; do
        sleep 0.25
        i=$((i + 1))
    done
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    size=$(avr-size "$elf" | awk 'NR == 2 { print $1 + $2 " B flash, " $2 + $3 " B RAM" }')
    verdict "$name" "AVR $machine" 0 "$d/$name.txt" "$size"
}
for mcu in atmega328p atmega2560; do
    avr="-mmcu=$mcu -DF_CPU=16000000UL"
    # -Wno-maybe-uninitialized: avr-gcc 5.4 misreads an out-parameter set on every path
    build_lib "$out/$mcu/lib" avr-gcc $avr -Wno-maybe-uninitialized
    avr-g++ $avr $cxxopt -I"$top/test/util/arduino" -c "$top/test/util/arduino/core.cpp" -o "$out/$mcu/core.o"
done
for name in $sketches; do
    for mcu in atmega328p atmega2560; do
        avr-g++ -mmcu=$mcu -DF_CPU=16000000UL $cxxopt -I"$top/test/util/arduino" -I"$lib/src" \
            -c "$out/$name.ino.cpp" -o "$out/$mcu/$name.o"
    done
    big=0
    case " $AVR_UNO_TOO_BIG " in *" $name "*) big=1 ;; esac
    if avr-gcc -mmcu=atmega328p -Wl,--gc-sections -o "$out/atmega328p/$name.elf" "$out/atmega328p/$name.o" \
        "$out/atmega328p/core.o" "$out"/atmega328p/lib/*.o -lm 2>"$out/atmega328p/$name.ld.txt"; then
        if [ $big = 1 ]; then
            echo "arduino sketch $name: fits the Uno now; remove it from AVR_UNO_TOO_BIG and README.md"
            fail=1
        fi
        run_avr atmega328p uno "$name"
    else
        if [ $big = 0 ]; then
            echo "arduino sketch $name: does not fit the Uno:"
            cat "$out/atmega328p/$name.ld.txt"
            fail=1
            continue
        fi
        echo "arduino sketch $name (AVR uno): too big, as declared ($(grep -o 'overflowed by [0-9]* bytes' "$out/atmega328p/$name.ld.txt"))"
        avr-gcc -mmcu=atmega2560 -Wl,--gc-sections -o "$out/atmega2560/$name.elf" "$out/atmega2560/$name.o" \
            "$out/atmega2560/core.o" "$out"/atmega2560/lib/*.o -lm
        run_avr atmega2560 mega2560 "$name"
    fi
done
exit $fail
