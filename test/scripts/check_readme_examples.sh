#!/bin/sh
# Compiles and links every ```c block of README.md against libimuq, so the examples a new
# user copies cannot drift from the API (issue 14).
#   check_readme_examples.sh TOP OUTDIR LIB CC [CFLAGS...]
#
# Each block becomes OUTDIR/readme_example_N.c: its #include lines at the top, every other
# line inside the body of a function `void readme_example_N(void)` (the examples are
# statement sequences), after test/scripts/readme_stubs.h, which declares the application
# functions the examples call (read_imu, can_send). The file is compiled with CFLAGS and
# linked with readme_stubs.c and LIB, so every library symbol it names must exist; it is
# never run (the examples loop forever).
# Unused variables are allowed: an example shows a result it does not go on to use.
#
# Output in the harness's format: "check_readme_examples: FAIL block N (README.md:LINE)"
# with the compiler's messages, then "P passed, F failed"; exit status 1 on any failure.
top=$1
out=$2
lib=$3
shift 3
cc=$1
shift
readme=$top/README.md
echo "== check_readme_examples"
mkdir -p "$out"
rm -f "$out"/readme_example_*.c
# Split the blocks: one file per block with its first line number in the name.
awk -v out="$out" '
/^```c[ \t]*$/ { n++; inb = 1; start = NR + 1; body = out "/body_" n; print start > (out "/line_" n); next }
/^```/ && inb { inb = 0; next }
inb { print > (out "/body_" n) }
' "$readme"
passed=0
failed=0
n=1
while [ -f "$out/body_$n" ]; do
    line=$(cat "$out/line_$n")
    src=$out/readme_example_$n.c
    {
        echo "/* generated from README.md line $line by test/scripts/check_readme_examples.sh */"
        grep -E '^[[:space:]]*#[[:space:]]*include' "$out/body_$n"
        echo "#include \"readme_stubs.h\""
        echo "void readme_example_$n(void);"
        echo "void readme_example_$n(void)"
        echo "{"
        echo "#line $line \"README.md\""
        # keep the line count so that #line holds: an include becomes an empty line
        sed -E 's/^[[:space:]]*#[[:space:]]*include.*$//' "$out/body_$n"
        echo "}"
    } >"$src"
    if $cc "$@" -Wno-unused-variable -Wno-unused-but-set-variable -I"$top/include" \
        -I"$top/test/scripts" -c "$src" -o "$out/readme_example_$n.o" >"$out/cc_$n.log" 2>&1 &&
        $cc "$@" -I"$top/include" -I"$top/test/scripts" -o "$out/readme_example_$n" \
            "$top/test/scripts/readme_stubs.c" "$out/readme_example_$n.o" "$lib" -lm \
            >>"$out/cc_$n.log" 2>&1; then
        passed=$((passed + 1))
    else
        echo "check_readme_examples: FAIL block $n (README.md:$line)"
        sed -n 1,20p "$out/cc_$n.log"
        failed=$((failed + 1))
    fi
    rm -f "$out/body_$n" "$out/line_$n"
    n=$((n + 1))
done
if [ $((passed + failed)) -eq 0 ]; then
    echo "check_readme_examples: FAIL no \`\`\`c block in $readme"
    failed=1
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
