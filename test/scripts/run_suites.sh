#!/bin/sh
# Runs test suite executables and prints the grand total as the very last line:
#   N passed, M failed[, K skipped]
# Usage: run_suites.sh [-r "RUNNER CMD"] SUITE...
# With -r, each suite runs as: RUNNER CMD SUITE (for example a QEMU command line).
# A suite counts as failed (1 failure, at least) when it exits non-zero or prints no summary.
runner=""
if [ "${1:-}" = "-r" ]; then
    runner=$2
    shift 2
fi
passed=0
failed=0
skipped=0
bad=""
for suite in "$@"; do
    log="$suite.log"
    if [ -n "$runner" ]; then
        $runner "$suite" >"$log" 2>&1
    else
        "$suite" >"$log" 2>&1
    fi
    rc=$?
    grep -E '^(.*: FAIL |.*: SKIP )' "$log"
    summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
    if [ -z "$summary" ]; then
        echo "$(basename "$suite"): no summary line (exit status $rc); last lines of $log:"
        tail -n 5 "$log"
        failed=$((failed + 1))
        bad="$bad $(basename "$suite")"
        continue
    fi
    p=$(echo "$summary" | sed -E 's/^([0-9]+) passed.*/\1/')
    f=$(echo "$summary" | sed -E 's/^[0-9]+ passed, ([0-9]+) failed.*/\1/')
    s=$(echo "$summary" | sed -nE 's/.*, ([0-9]+) skipped.*/\1/p')
    s=${s:-0}
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        f=1
    fi
    printf '%-28s %s\n' "$(basename "$suite")" "$summary"
    passed=$((passed + p))
    failed=$((failed + f))
    skipped=$((skipped + s))
    [ "$f" -ne 0 ] && bad="$bad $(basename "$suite")"
done
[ -n "$bad" ] && echo "failing suites:$bad"
if [ "$skipped" -gt 0 ]; then
    echo "$passed passed, $failed failed, $skipped skipped"
else
    echo "$passed passed, $failed failed"
fi
[ "$failed" -eq 0 ]
