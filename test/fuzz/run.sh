#!/bin/sh
# Builds and runs the libFuzzer targets of test/fuzz/ (called by mk/fuzz.mk).
#   run.sh build|run FUZZ_BUILD SECONDS TARGET...   (SECONDS 0: replay the corpora only)
# Environment: FUZZ_CC, FUZZ_SAN, FUZZ_WARN, STD (set by mk/fuzz.mk); FUZZ_RUNS=N (N > 0)
# replaces the time budget by N executions from a fixed seed (-seed=1) with a fresh work
# corpus, so a run is deterministic: the same tree gives the same inputs and the same verdict
# (what CI uses: a finding then belongs to the change that brought it).
# A target test/fuzz/fuzz_NAME.c declares in comment lines
#   fuzz-needs: SYMBOL...   every symbol must be defined in libimuq/libimuqhost, else skipped
#   fuzz-host: yes          link the host library (host_sim/) too
#   fuzz-args: ARGS         extra libFuzzer options (e.g. -max_len=4096)
# Prints one line per target and "fuzz: N targets run, M skipped, K failed"; exits non-zero
# when any target failed (a crash, sanitizer report, broken property, timeout or leak).
set -u
set -f  # no globbing: option lines from the sources must never expand to file names
mode=$1
out=$2
secs=$3
shift 3
lib=$out/libimuq.a
hostlib=$out/libimuqhost.a
mkdir -p "$out/bin" "$out/logs" "$out/artifacts" "$out/work"
defined=$out/defined-symbols.txt
nm --defined-only "$lib" "$hostlib" 2>/dev/null | awk 'NF == 3 && $2 ~ /[TDRB]/ {print $3}' | sort -u >"$defined"
ran=0
skipped=0
failed=0
bad=""
for t in "$@"; do
    src=test/fuzz/fuzz_$t.c
    if [ ! -f "$src" ]; then
        echo "fuzz: no target $src"
        failed=$((failed + 1)); bad="$bad $t"; continue
    fi
    needs=$(sed -n 's/^.*fuzz-needs:\(.*\)$/\1/p' "$src" | sed 's#\*/##' | tr '\n' ' ')
    missing=""
    for s in $needs; do
        grep -qx "$s" "$defined" || missing="$missing $s"
    done
    if [ -n "$missing" ]; then
        printf '%-14s SKIP (not landed yet:%s)\n' "$t" "$(echo "$missing" | cut -c1-80)"
        skipped=$((skipped + 1))
        continue
    fi
    libs=$lib
    if grep -q 'fuzz-host: *yes' "$src"; then
        libs="$hostlib $lib"
    fi
    bin=$out/bin/fuzz_$t
    # shellcheck disable=SC2086
    if ! $FUZZ_CC -std="$STD" -O1 -g $FUZZ_WARN -Wno-unused-function -Iinclude -Ihost_sim \
        -Itest/fuzz $FUZZ_SAN -fsanitize=fuzzer "$src" $libs -lm -o "$bin" \
        >"$out/logs/$t.build.log" 2>&1; then
        printf '%-14s BUILD FAILED\n' "$t"
        cat "$out/logs/$t.build.log"
        failed=$((failed + 1)); bad="$bad $t"; continue
    fi
    if [ "$mode" = build ]; then
        printf '%-14s built %s\n' "$t" "$bin"
        continue
    fi
    args=$(sed -n 's/^.*fuzz-args:\(.*\)$/\1/p' "$src" | sed 's#\*/##' | tr '\n' ' ')
    work=$out/work/$t
    fruns=${FUZZ_RUNS:-0}
    norand=""
    if [ "$fruns" -gt 0 ]; then
        work=$out/work-runs/$t
        rm -rf "$work"
    fi
    mkdir -p "$work"
    seeds=test/fuzz/corpus/$t
    [ -d "$seeds" ] || seeds=""
    log=$out/logs/$t.log
    ran=$((ran + 1))
    # New inputs go to the work corpus only; the committed seeds are read, never written.
    # SECONDS = 0 replays the seeds and the work corpus once (a regression check), since
    # libFuzzer reads -max_total_time=0 as "no limit".
    if [ "$fruns" -gt 0 ]; then
        limit="-runs=$fruns -seed=1"
        # Heap addresses reach libFuzzer through comparison tracing; without ASLR the same
        # tree replays the same executions (checked: identical corpora from two runs).
        if setarch "$(uname -m)" -R true 2>/dev/null; then
            norand="setarch $(uname -m) -R"
        fi
    elif [ "$secs" -eq 0 ]; then
        limit=-runs=0
    else
        limit=-max_total_time=$secs
    fi
    # shellcheck disable=SC2086
    $norand "$bin" $limit -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$out/artifacts/$t-" $args "$work" $seeds >"$log" 2>&1
    rc=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -n 1)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2)
    if [ $rc -ne 0 ]; then
        printf '%-14s FAILED (exit %s) after %s execs; log %s\n' "$t" "$rc" \
            "$(grep -oE '^#[0-9]+' "$log" | tail -n 1 | tr -d '#')" "$log"
        grep -E 'fuzz property failed|ERROR: |SUMMARY: |runtime error|Test unit written' "$log" | head -n 12
        grep -A2 'fuzz property failed' "$log" | sed -n 2p
        failed=$((failed + 1)); bad="$bad $t"
    else
        if [ "$fruns" -gt 0 ]; then
            printf '%-14s ok  %12s execs (-runs=%s -seed=1), cov %s, new inputs %s\n' "$t" \
                "${runs:-?}" "$fruns" "${cov:-?}" "$(ls "$work" | wc -l)"
        else
            printf '%-14s ok  %12s execs in %s s (%s/s), cov %s, corpus %s\n' "$t" "${runs:-?}" "$secs" \
                "$(( ${runs:-0} / (secs > 0 ? secs : 1) ))" "${cov:-?}" "$(ls "$work" | wc -l)"
        fi
    fi
done
[ -n "$bad" ] && echo "failing fuzz targets:$bad"
if [ "${FUZZ_RUNS:-0}" -gt 0 ]; then
    echo "fuzz: $ran targets run for $FUZZ_RUNS executions each (seed 1), $skipped skipped, $failed failed"
else
    echo "fuzz: $ran targets run for $secs s each, $skipped skipped, $failed failed"
fi
[ "$failed" -eq 0 ]
