#!/bin/sh
# Counts the Cortex-M0 instructions of each case of test/tools/fixed_cost.c (see there).
# Usage: fixed_cost.sh IMAGE.elf   (prints "| case | instructions |" Markdown rows)
elf=$1
nm=${ARM_NM:-arm-none-eabi-nm}
addr() { printf '%08x' $((0x$($nm "$elf" | awk -v s="$1" '$3 == s { print $1 }') & ~1)); }
begin=$(addr fx_cost_begin)
end=$(addr fx_cost_end)
tmp=$(mktemp -d)
timeout 120 qemu-system-arm -M microbit -nographic -monitor none \
    -semihosting-config enable=on,target=native -singlestep -d exec,nochain -D "$tmp/trace" \
    -kernel "$elf" >"$tmp/out" 2>&1 || { cat "$tmp/out" >&2; rm -rf "$tmp"; exit 1; }
grep '^case ' "$tmp/out" | sed 's/^case //' >"$tmp/names"
awk -v b="$begin" -v e="$end" '
    /^Trace/ { split($4, f, "/"); pc = f[2]
               if (pc == b) { on = 1; n = 0; next }
               if (pc == e && on) { on = 0; print n; next }
               if (on) n++ }' "$tmp/trace" >"$tmp/counts"
paste -d '\t' "$tmp/names" "$tmp/counts" | awk -F '\t' '
    NR == 1 { base = $2; next }
    { printf "| `%s` | %d |\n", $1, $2 - base }'
rm -rf "$tmp"
