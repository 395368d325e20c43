#!/bin/sh
# Compiler matrix (issue 8): gcc and clang x C99 and C11 x -m32 and -m64, each building the
# library and every host suite in its own build/matrix-<cc>-<std>-<bits> and running them:
#   make BUILD=build/matrix-<cc>-<std>-<bits> CC=<cc> STD=<std> EXTRA_CFLAGS=-m<bits> \
#        EXTRA_LDFLAGS=-m<bits> test
# Needs the Debian package gcc-multilib for -m32 (both compilers link with its 32-bit libgcc
# and libc). Usage: test/scripts/matrix.sh [-j N] [CC...]   (default: gcc clang)
# Prints one line per cell and "matrix: N cells passed, M failed"; exits 1 when any failed.
set -u
jobs=2
if [ "${1:-}" = "-j" ]; then
    jobs=$2
    shift 2
fi
ccs=${*:-gcc clang}
cd "$(dirname "$0")/../.." || exit 2
if ! printf 'int main(void){return 0;}\n' | gcc -m32 -x c - -o /tmp/imuq-m32-check.$$ 2>/dev/null; then
    echo "matrix: -m32 does not link: install gcc-multilib (apt-get install -y gcc-multilib)"
    rm -f /tmp/imuq-m32-check.$$
    exit 2
fi
rm -f /tmp/imuq-m32-check.$$
# Debian's gcc-multilib has no 32-bit <asm/*.h> (host_sim includes <errno.h>, which needs
# asm/errno.h). The x86 kernel headers of linux-libc-dev serve both ABIs (they test __i386__),
# so the -m32 cells see them last, through a directory that holds only that asm/ link.
asmdir=build/matrix-asm
m32_extra=""
if ! printf '#include <errno.h>\n' | gcc -m32 -E -x c - >/dev/null 2>&1; then
    for d in /usr/include/x86_64-linux-gnu/asm /usr/include/asm-generic; do
        if [ -d "$d" ]; then
            mkdir -p "$asmdir"
            ln -sfn "$d" "$asmdir/asm"
            m32_extra="-idirafter $(pwd)/$asmdir"
            break
        fi
    done
fi
pass=0
fail=0
bad=""
for cc in $ccs; do
    for std in c99 c11; do
        for bits in 64 32; do
            dir=build/matrix-$cc-$std-$bits
            mkdir -p "$dir"
            log=$dir/matrix.log
            extra=""
            # i386 float maths on the x87 keeps intermediates in 80-bit registers, and clang
            # does not round them at assignments and casts as ISO C requires (gcc does, with
            # -fexcess-precision=standard in ISO mode), so underflow/overflow guards see other
            # values. imuq's 32-bit targets have IEEE single-precision units (or soft float):
            # the -m32 cells use SSE2 maths, which matches them.
            [ "$bits" = 32 ] && extra="-msse2 -mfpmath=sse $m32_extra"
            make -j"$jobs" BUILD="$dir" CC="$cc" STD="$std" EXTRA_CFLAGS="-m$bits $extra" \
                EXTRA_LDFLAGS="-m$bits" test >"$log" 2>&1
            rc=$?
            summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
            if [ $rc -eq 0 ]; then
                pass=$((pass + 1))
                printf '%-6s %-4s -m%-3s ok    %s\n' "$cc" "$std" "$bits" "$summary"
            else
                fail=$((fail + 1))
                bad="$bad $cc-$std-$bits"
                printf '%-6s %-4s -m%-3s FAIL  %s (log %s)\n' "$cc" "$std" "$bits" \
                    "${summary:-build failed}" "$log"
                grep -E ' error: |: FAIL |^failing|Error [0-9]' "$log" | head -n 8 | sed 's/^/    /'
            fi
        done
    done
done
[ -n "$bad" ] && echo "failing cells:$bad"
echo "matrix: $pass cells passed, $fail failed"
[ "$fail" -eq 0 ]
