#!/bin/sh
# Replaces the lines between "<!-- accuracy:begin -->" and "<!-- accuracy:end -->" of DOC with
# the contents of TABLE (make accuracy). Usage: splice_table.sh DOC TABLE
doc=$1
table=$2
grep -q '<!-- accuracy:begin -->' "$doc" || { echo "splice_table: no accuracy markers in $doc" >&2; exit 1; }
awk -v tf="$table" '
    /<!-- accuracy:begin -->/ { print; while ((getline l < tf) > 0) print l; skip = 1; next }
    /<!-- accuracy:end -->/ { skip = 0 }
    !skip { print }
' "$doc" > "$doc.tmp" && mv "$doc.tmp" "$doc"
