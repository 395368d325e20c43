#!/bin/sh
# A target that needs a tool beyond gcc and make stops before any work when the tool is
# missing, with one line naming it and its Debian package, and exits non-zero (issue 14:
# `make lint` on a machine without clang-tidy printed "clang-tidy: 0 finding(s)" and failed).
#   check_missing_tool.sh TOP MAKE BUILD
# Each case runs `MAKE -C TOP GOAL VAR=/nonexistent BUILD=BUILD` and expects a non-zero exit
# status, exactly one line of output, and that line to name /nonexistent and the package.
top=$1
mk=${2:-make}
build=$3
echo "== check_missing_tool"
passed=0
failed=0
for c in "lint CLANG_TIDY clang-tidy" "lint CPPCHECK cppcheck" "misra CPPCHECK cppcheck" \
         "coverage LCOV lcov" "fuzz FUZZ_CC clang" "interop TSHARK tshark" \
         "cross ARM_CC gcc-arm-none-eabi" "target-test RV_CC gcc-riscv64-unknown-elf"; do
    set -- $c
    out=$(env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u MAKEOVERRIDES $mk --no-print-directory \
        -C "$top" "$1" "$2=/nonexistent" BUILD="$build" 2>&1)
    rc=$?
    lines=$(printf '%s\n' "$out" | wc -l)
    if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] &&
        printf '%s\n' "$out" | grep -q "make $1: /nonexistent not found (Debian package: $3)"; then
        passed=$((passed + 1))
    else
        echo "check_missing_tool: FAIL make $1 $2=/nonexistent: exit status $rc, $lines line(s):"
        printf '%s\n' "$out" | head -n 5
        failed=$((failed + 1))
    fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
