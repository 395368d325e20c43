#!/bin/sh
# Fails when cross-compiled objects reference floating-point helpers they must not use.
# Usage: check_symbols.sh TARGET double|strict|fixed OBJ...
#   double: no double-precision helper and no libm function, double or float (every object:
#           the library's elementary functions are its own, src/math/trig_f32.c, and sqrtf
#           must compile to the VSQRT instruction, built with -fno-math-errno, where the
#           target has it);
#   strict: double, and no 64-bit integer to float conversion (core and filter objects);
#   fixed:  double, and no single-precision helper (integer-only path).
target=$1
mode=$2
shift 2
[ "$#" -gt 0 ] || exit 0
case "$target" in
rv32) NM=${RV_NM:-riscv64-unknown-elf-nm} ;;
*) NM=${ARM_NM:-arm-none-eabi-nm} ;;
esac
libm='acos|asin|atan|atan2|cos|cosh|sin|sinh|tan|tanh|exp|exp2|log|log2|log10|pow|sqrt|hypot|fabs|floor|ceil|round|trunc|fmod|fma|fmin|fmax|ldexp|frexp|modf|cbrt'
double_re="__aeabi_d|__aeabi_f2d|__aeabi_[ul]*[il]2d|^__[a-z]*df[a-z0-9]*\$|^($libm)f?\$"
# strict (core and filter objects): also no 64-bit integer to float conversion, which
# ARMv6-M's libgcc implements through double (a firmware would link the double helpers)
l2f_re="__aeabi_u?l2f|^__floatu?disf\$"
float_re="__aeabi_f|__aeabi_[ul]*[il]2f|^__[a-z]*sf[a-z0-9]*\$"
if [ "$mode" = fixed ]; then
    re="$double_re|$float_re"
elif [ "$mode" = strict ]; then
    re="$double_re|$l2f_re"
else
    re="$double_re"
fi
status=0
for obj in "$@"; do
    hits=$($NM -u "$obj" | awk '{print $NF}' | grep -E "$re")
    if [ -n "$hits" ]; then
        echo "check_symbols: $target: $obj references forbidden ($mode path) symbols:" $hits >&2
        status=1
    fi
done
exit $status
