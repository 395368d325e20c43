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
# OUT.txt: the image's output, then per window one line "count NAME INSTRUCTIONS", one line
# "slow NAME N" (VDIV.F32 and VSQRT.F32 executed: 14 cycles each on Cortex-M4F and M7) and
# one line "fmac NAME N" (fused and chained multiply-accumulates VFMA/VFMS/VFNMA/VFNMS/VMLA/
# VMLS/VNMLA/VNMLS: 3 cycles each on the Cortex-M4F, Cortex-M4 TRM table 7-1). Addresses are
# compared as strings: awk would compare all-digit addresses such as 000944e0 as numbers.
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
# addresses of the multi-cycle FPU instructions, as the trace prints PCs (8 hex digits)
case "$target" in
rv32) : >"$tmp/slow"; : >"$tmp/fmac" ;;
*)
    od=${ARM_OBJDUMP:-arm-none-eabi-objdump}
    $od -d "$elf" | awk '$1 ~ /^[0-9a-f]+:$/ && $0 ~ /\tv(div|sqrt)\.f32/ { a = $1; sub(/:$/, "", a); while (length(a) < 8) a = "0" a; print a }' >"$tmp/slow"
    $od -d "$elf" | awk '$1 ~ /^[0-9a-f]+:$/ && $0 ~ /\tv(fma|fms|fnma|fnms|mla|mls|nmla|nmls)\.f32/ { a = $1; sub(/:$/, "", a); while (length(a) < 8) a = "0" a; print a }' >"$tmp/fmac"
    ;;
esac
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
awk -v b="x$begin" -v e="x$end" -v slowf="$tmp/slow" -v fmacf="$tmp/fmac" '
    BEGIN {
        while ((getline a < slowf) > 0) slow["x" a] = 1
        while ((getline a < fmacf) > 0) fmac["x" a] = 1
    }
    /^Trace/ {
        split($4, f, "/")
        pc = "x" f[2]
        if (pc == b) { inwin = 1; n = 0; ns = 0; nf = 0 }
        else if (pc == e && inwin) { print n, ns, nf; inwin = 0 }
        if (inwin) { n++; if (pc in slow) ns++; if (pc in fmac) nf++ }
    }' <"$tmp/trace" >"$tmp/counts" &
awk_pid=$!
IMUQ_QEMU_TIMEOUT=${IMUQ_QEMU_TIMEOUT:-600} sh "$here/run_qemu.sh" "$target" "$elf" \
    -singlestep -d exec,nochain -D "$tmp/trace" >"$out" 2>&1
rc=$?
wait $awk_pid
grep '^case ' "$out" | awk '{ print $2 }' >"$tmp/names"
paste -d ' ' "$tmp/names" "$tmp/counts" | awk 'NF == 4 { print "count", $1, $2; print "slow", $1, $3; print "fmac", $1, $4 }' >>"$out"
rm -rf "$tmp"
if grep -q ' warmed-up$' "$out"; then
    echo "count_insns.sh: the traced run did not restore every warm-up state" >&2
    rc=1
fi
if [ "$rc" -ne 0 ] || ! grep -q '^bench done' "$out"; then
    echo "count_insns.sh: $elf on $target failed (exit status $rc)" >&2
    exit 1
fi
