#!/bin/sh
# Checks that every cell of the bad-input matrix in docs/reliability.md has its unit test.
#   check_bad_matrix.sh [TOP]        (TOP: the source tree, default .)
#
# The section "## Bad-input matrix" holds one table per module under a "### ..." heading that
# names the suite in backticks (`test_bad_<module>`). Each table ends with a `key` column.
# A column of a kind of bad input maps to a test-name suffix:
#   NaN -> nan, +-Inf -> inf, zero... -> zero, denormal -> denormal, huge... / INT32... -> huge,
#   non-unit... -> nonunit, aliasing -> alias, NULL -> null, dt -> dt.
# Every cell of such a column that is not "n/a" (nor "val" in the aliasing column: arguments by
# value, which no test can break) needs `RUN_TEST(test_bad_<key>_<suffix>);` and
# the definition `static void test_bad_<key>_<suffix>(void)` in test/<suite>.c. A table with no
# kind column (CAN: one row per bad input) needs `test_bad_<key>` per row. The other way round,
# every RUN_TEST(test_bad_...) of a test_bad_* suite must belong to a cell (no stray tests),
# and every table must have a key column and a suite.
#
# Output in the harness's format: "check_bad_matrix: FAIL ..." per problem, then the summary
# "1 passed, 0 failed" (the whole matrix is one test) or "0 passed, M failed" (M problems);
# exit status 1 on any failure. -v also lists every cell with its test.
# test/scripts/run_suites.sh runs it as one suite of `make test`.
verbose=0
if [ "${1:-}" = "-v" ]; then
    verbose=1
    shift
fi
top=${1:-.}
doc=$top/docs/reliability.md
if [ ! -f "$doc" ]; then
    echo "check_bad_matrix: FAIL no $doc"
    echo "0 passed, 1 failed"
    exit 1
fi
echo "== check_bad_matrix"
# RUN_TEST lines and definitions of every test_bad_* suite, as "suite run|def name".
tests=$(for f in "$top"/test/test_bad_*.c; do
    [ -f "$f" ] || continue
    s=$(basename "$f" .c)
    sed -nE "s/^[[:space:]]*RUN_TEST\((test_bad_[A-Za-z0-9_]+)\);.*/$s run \1/p" "$f"
    sed -nE "s/^static void (test_bad_[A-Za-z0-9_]+)\(void\).*/$s def \1/p" "$f"
done)
printf '%s\n' "$tests" | awk -v doc="$doc" -v verbose="$verbose" '
function trim(s) { gsub(/^[ \t]+|[ \t]+$/, "", s); return s }
function suffix(h) {
    h = trim(h)
    if (h == "NaN") return "nan"
    if (h == "+-Inf") return "inf"
    if (h ~ /^zero/) return "zero"
    if (h == "denormal") return "denormal"
    if (h ~ /^huge/ || h ~ /^INT32/) return "huge"
    if (h ~ /^non-unit/) return "nonunit"
    if (h == "aliasing") return "alias"
    if (h == "NULL") return "null"
    if (h == "dt") return "dt"
    return ""
}
function split_row(line, cells,    n) {
    gsub(/\\\|/, "\001", line)          # escaped pipes are cell text
    sub(/^[ \t]*\|/, "", line); sub(/\|[ \t]*$/, "", line)
    n = split(line, cells, "|")
    return n
}
function need(suite, name, where) {
    if (need_seen[suite SUBSEP name]++) {
        fail("duplicate cell test " name " (" where ")"); return
    }
    required[suite SUBSEP name] = where
}
function fail(msg) { print "check_bad_matrix: FAIL " msg; nfail++ }
BEGIN { nfail = 0; npass = 0 }
{ have[$1 SUBSEP $2 SUBSEP $3] = 1; if ($2 == "run") runs[$1 SUBSEP $3] = 1 }
END {
    insec = 0; suite = ""; header_n = 0; keycol = 0; lineno = 0; tables = 0
    while ((getline line < doc) > 0) {
        lineno++
        if (line ~ /^## /) { insec = (line ~ /^## Bad-input matrix/); continue }
        if (!insec) continue
        if (line ~ /^### /) {
            suite = ""
            if (match(line, /`test_bad_[A-Za-z0-9_]+`/))
                suite = substr(line, RSTART + 1, RLENGTH - 2)
            else
                fail(doc ":" lineno ": heading names no `test_bad_*` suite")
            header_n = 0; continue
        }
        if (line !~ /^\|/) { header_n = 0; continue }
        if (line ~ /^\|[ \t]*-/) continue  # the |---| line
        if (header_n == 0) {                # a table header
            header_n = split_row(line, hdr); keycol = 0; nkinds = 0; tables++
            for (i = 1; i <= header_n; i++) {
                kind[i] = suffix(hdr[i]); if (kind[i] != "") nkinds++
                if (trim(hdr[i]) == "key") keycol = i
            }
            if (keycol == 0) fail(doc ":" lineno ": table without a key column")
            if (suite == "") fail(doc ":" lineno ": table outside a suite heading")
            continue
        }
        if (keycol == 0 || suite == "") continue
        n = split_row(line, cells)
        key = trim(cells[keycol]); gsub(/`/, "", key)
        if (key !~ /^[A-Za-z0-9_]+$/) { fail(doc ":" lineno ": bad key \"" key "\""); continue }
        if (nkinds == 0) { need(suite, "test_bad_" key, doc ":" lineno); continue }
        for (i = 1; i <= n; i++) {
            if (kind[i] == "") continue
            c = trim(cells[i])
            if (c == "n/a") continue
            # "val": arguments by value, so aliasing cannot occur in C and no test could fail
            if (kind[i] == "alias" && c == "val") continue
            if (c == "" || c ~ /TODO/) { fail(doc ":" lineno ": " key " " hdr[i] ": cell is empty or TODO"); continue }
            need(suite, "test_bad_" key "_" kind[i], doc ":" lineno)
        }
    }
    if (tables == 0) fail(doc ": no bad-input tables")
    for (sk in required) {
        split(sk, p, SUBSEP)
        if (!have[p[1] SUBSEP "run" SUBSEP p[2]] || !have[p[1] SUBSEP "def" SUBSEP p[2]])
            fail(required[sk] ": no test " p[2] " (RUN_TEST and static definition) in test/" p[1] ".c")
        else { if (verbose) print "cell " p[1] ":" p[2]; npass++ }
    }
    for (sk in runs) {
        split(sk, p, SUBSEP)
        if (!(sk in required)) fail("test/" p[1] ".c: " p[2] " belongs to no cell of the matrix")
    }
    if (nfail == 0) {
        printf "PASS check_bad_matrix: %d cells, each with its test in a test_bad_* suite\n", npass
        print "1 passed, 0 failed"
    } else
        printf "0 passed, %d failed\n", nfail
    exit nfail != 0
}'
