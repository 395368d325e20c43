#!/bin/sh
# Runs a benchmark image under QEMU with one trace line per executed instruction
# (-singlestep -d exec,nochain) and counts, for each begin/end window, the instructions from
# entering imuq_bench_begin() to entering imuq_bench_end(). The trace goes through a FIFO to
# awk (nothing is stored: a float update on the M0 traces millions of lines). The image's
# "case NAME" lines name the windows in order.
# The image saves each case's warm-up state to "<case>.state" in QEMU's working directory
# (test/target/bench.c): a first, untraced run in a scratch directory warms up and saves;
# the traced run restores the states and so traces only the measured updates.
# Usage: count_insns.sh TARGET IMAGE.elf OUT.txt
# OUT.txt: the image's output, then one line "count NAME INSTRUCTIONS" per window.
target=$1
elf=$2
out=$3
here=$(dirname "$0")
case "$target" in
rv32) nm=${RV_NM:-riscv64-unknown-elf-nm} ;;
*) nm=${ARM_NM:-arm-none-eabi-nm} ;;
esac
addr() {
    a=$($nm "$elf" | awk -v s="$1" '$3 == s { print $1 }')
    [ -n "$a" ] || { echo "count_insns.sh: no symbol $1 in $elf" >&2; exit 2; }
    printf '%08x' $((0x$a & ~1)) # Thumb symbols have bit 0 set; the trace shows the PC
}
begin=$(addr imuq_bench_begin) || exit 2
end=$(addr imuq_bench_end) || exit 2
tmp=$(mktemp -d)
mkfifo "$tmp/trace"
here=$(cd "$here" && pwd)
case "$elf" in /*) ;; *) elf=$(pwd)/$elf ;; esac
case "$out" in /*) ;; *) out=$(pwd)/$out ;; esac
cd "$tmp" || exit 2
sh "$here/run_qemu.sh" "$target" "$elf" >"$tmp/warmup.txt" 2>&1 || {
    echo "count_insns.sh: warm-up run of $elf on $target failed:" >&2
    tail -n 5 "$tmp/warmup.txt" >&2
    exit 1
}
awk -v b="$begin" -v e="$end" '
    /^Trace/ {
        split($4, f, "/")
        pc = f[2]
        if (pc == b) { inwin = 1; n = 0 }
        else if (pc == e && inwin) { print n; inwin = 0 }
        if (inwin) n++
    }' <"$tmp/trace" >"$tmp/counts" &
awk_pid=$!
IMUQ_QEMU_TIMEOUT=${IMUQ_QEMU_TIMEOUT:-600} sh "$here/run_qemu.sh" "$target" "$elf" \
    -singlestep -d exec,nochain -D "$tmp/trace" >"$out" 2>&1
rc=$?
wait $awk_pid
grep '^case ' "$out" | awk '{ print $2 }' >"$tmp/names"
paste -d ' ' "$tmp/names" "$tmp/counts" | awk 'NF == 2 { print "count", $1, $2 }' >>"$out"
rm -rf "$tmp"
if grep -q ' warmed-up$' "$out"; then
    echo "count_insns.sh: the traced run did not restore every warm-up state" >&2
    rc=1
fi
if [ "$rc" -ne 0 ] || ! grep -q '^bench done' "$out"; then
    echo "count_insns.sh: $elf on $target failed (exit status $rc)" >&2
    exit 1
fi
