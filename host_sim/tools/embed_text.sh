#!/bin/sh
# embed_text.sh NAME IN OUT: writes OUT, a C file defining
#   const char *const NAME[] = { "line 1\n", "line 2\n", ..., NULL };
# with the lines of text file IN (one literal per line keeps every literal far below the 4095
# characters C99 guarantees). Used by the Makefile and CMake for the viewer template.
set -eu
name=$1
in=$2
out=$3
mkdir -p "$(dirname "$out")"
{
    printf '/* Generated from %s by host_sim/tools/embed_text.sh: do not edit. */\n' "$in"
    printf '#include <stddef.h>\n'
    printf 'extern const char *const %s[];\n' "$name"
    printf 'const char *const %s[] = {\n' "$name"
    LC_ALL=C awk '{
        gsub(/\\/, "\\\\"); gsub(/"/, "\\\""); gsub(/\t/, "\\t"); gsub(/\r/, ""); gsub(/\?/, "\\?")
        if (length($0) > 3000) { print "embed_text.sh: line " NR " longer than 3000 characters" > "/dev/stderr"; exit 1 }
        print "    \"" $0 "\\n\","
    }' "$in"
    printf '    NULL};\n'
} >"$out.tmp"
mv "$out.tmp" "$out"
