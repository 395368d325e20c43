#!/bin/sh
# The include graph of the library (src/ and include/imuq/) has no cycle and no include from
# a lower family to a higher or sibling one. Families, bottom to top:
#   ground:  include/imuq/{config,status,conventions,filter_common}.h
#   math:    src/math/ and the other public headers of the math layer
#   filter:  src/filter/, madgwick_*.h, robust_*.h      } siblings: never include each
#   bus:     src/bus/, can*.h, dronecan.h, canopen.h     } other
#   sensor:  src/sensor/, align.h, calib.h, magcal.h
#   umbrella: include/imuq/imuq.h (may include everything; nothing includes it)
# A public filter header includes no other filter header (filter_common.h is ground). Every
# quoted include must resolve inside src/ or include/ (nothing from host_sim/ or test/).
# Usage: check_includes.sh [TOP]   (prints one line per problem; last line "N passed, M failed")
top=${1:-.}
cd "$top" || exit 1
files=$(find src include/imuq -name '*.[ch]' | sort)
# edges "from to" with resolved paths
edges=$(for f in $files; do
    d=$(dirname "$f")
    sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" | while read -r inc; do
        if [ -f "$d/$inc" ]; then
            r=$(cd "$(dirname "$d/$inc")" && pwd)/$(basename "$inc")
        elif [ -f "include/$inc" ]; then
            r=$(pwd)/include/$inc
        else
            r="UNRESOLVED:$inc"
        fi
        echo "$f ${r#"$(pwd)/"}"
    done
done)
echo "$edges" | awk '
function family(p,   b) {
    if (p ~ /^UNRESOLVED:/) return "unresolved"
    if (p ~ /^src\/math\//) return "math"
    if (p ~ /^src\/filter\//) return "filter"
    if (p ~ /^src\/bus\//) return "bus"
    if (p ~ /^src\/sensor\//) return "sensor"
    if (p !~ /^include\/imuq\//) return "outside"
    b = p; sub(/^include\/imuq\//, "", b)
    if (b ~ /^(config|status|conventions|filter_common)\.h$/) return "ground"
    if (b == "imuq.h") return "umbrella"
    if (b ~ /^(madgwick|robust)_/) return "filter"
    if (b ~ /^(can|dronecan|canopen)/) return "bus"
    if (b ~ /^(align|calib|magcal)/) return "sensor"
    return "math"
}
function rank(f) {
    return (f == "ground") ? 0 : (f == "math") ? 1 : (f == "umbrella") ? 3 : 2
}
NF == 2 {
    from = $1; to = $2; ff = family(from); ft = family(to)
    n_edges++
    if (ft == "unresolved" || ft == "outside") {
        printf "check_includes: %s includes %s (not in src/ or include/)\n", from, to; bad++; next
    }
    if (ft == "umbrella") { printf "check_includes: %s includes the umbrella header\n", from; bad++ }
    else if (rank(ft) > rank(ff)) { printf "check_includes: %s (%s) includes %s (%s): upward\n", from, ff, to, ft; bad++ }
    else if (rank(ft) == 2 && rank(ff) == 2 && ft != ff) { printf "check_includes: %s (%s) includes %s (%s): sideways\n", from, ff, to, ft; bad++ }
    else if (from ~ /^include\/imuq\// && ff == "filter" && ft == "filter") {
        printf "check_includes: %s includes another filter header %s\n", from, to; bad++ }
    adj[from] = adj[from] " " to; node[from] = 1; node[to] = 1
}
function visit(v,   i, k, n, a) {
    state[v] = 1; stack[++sp] = v
    n = split(adj[v], a, " ")
    for (i = 1; i <= n; i++) {
        if (state[a[i]] == 1) {
            msg = a[i]; for (k = sp; k >= 1 && stack[k] != a[i]; k--) msg = stack[k] " -> " msg
            printf "check_includes: cycle: %s -> %s\n", a[i], msg; bad++
        } else if (state[a[i]] == 0) visit(a[i])
    }
    sp--; state[v] = 2
}
END {
    for (v in node) state[v] = 0
    for (v in node) if (state[v] == 0) visit(v)
    printf "check_includes: %d includes of src/ and include/imuq/ checked\n", n_edges
    if (n_edges == 0) { print "check_includes: no include found (wrong directory?)"; bad++ }
    if (bad) { print "0 passed, 1 failed"; exit 1 }
    print "1 passed, 0 failed"
}'
