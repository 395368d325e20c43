#!/bin/sh
# Runs every target's test images under QEMU (test/target/run_qemu.sh) through
# test/scripts/run_suites.sh, prints each target's totals and, as the very last line, the
# grand total "N passed, M failed[, K skipped]". A suite that did not build counts as failed.
# Usage: target_test.sh TARGET_DIR "TARGETS" "SUITES" "HOST_ONLY_SUITES" "t:suite:reason..."
dir=$1
targets=$2
suites=$3
hostonly=$4
skips=$5
here=$(dirname "$0")
tp=0
tf=0
ts=0
summary=""
jobs=${IMUQ_TGT_JOBS:-$(nproc 2>/dev/null || echo 2)}
# Each target's suites run in one background job (at most $jobs at a time); the outputs are
# printed afterwards in target order.
running=""
nrun=0
for t in $targets; do
    images=""
    for s in $suites; do
        skipped=""
        for e in $skips; do
            case "$e" in "$t:$s:"*) skipped=${e#"$t:$s:"} ;; esac
        done
        if [ -n "$skipped" ]; then
            summary="$summary
  $t: $s not run: $(echo "$skipped" | tr '_' ' ')"
            continue
        fi
        images="$images $dir/$t/test/$s.elf"
    done
    mkdir -p "$dir/$t"
    if [ -z "$images" ]; then
        echo "0 passed, 0 failed" >"$dir/$t/run.txt"
        continue
    fi
    # shellcheck disable=SC2086
    sh "$here/../scripts/run_suites.sh" -r "sh $here/run_qemu.sh $t" $images >"$dir/$t/run.txt" 2>&1 &
    running="$running $!"
    nrun=$((nrun + 1))
    if [ "$nrun" -ge "$jobs" ]; then
        first=${running# }
        first=${first%% *}
        wait "$first"
        running=${running#" $first"}
        nrun=$((nrun - 1))
    fi
done
wait
for t in $targets; do
    echo "== target $t"
    sed '$d' "$dir/$t/run.txt"
    line=$(tail -n 1 "$dir/$t/run.txt")
    echo "target $t: $line"
    p=$(echo "$line" | sed -E 's/^([0-9]+) passed.*/\1/')
    f=$(echo "$line" | sed -E 's/^[0-9]+ passed, ([0-9]+) failed.*/\1/')
    k=$(echo "$line" | sed -nE 's/.*, ([0-9]+) skipped.*/\1/p')
    tp=$((tp + p))
    tf=$((tf + f))
    ts=$((ts + ${k:-0}))
    totals="$totals
  $(printf '%-5s %s' "$t" "$line")"
done
echo "== per-target totals$totals"
[ -n "$summary" ] && echo "== suites left out$summary"
[ -n "$(echo $hostonly)" ] && echo "== host-only suites (not built for targets): $hostonly"
if [ "$ts" -gt 0 ]; then
    echo "$tp passed, $tf failed, $ts skipped"
else
    echo "$tp passed, $tf failed"
fi
[ "$tf" -eq 0 ]
