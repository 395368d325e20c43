#!/bin/sh
# Fails when cross-compiled objects reference floating-point helpers they must not use.
# Usage: check_symbols.sh TARGET double|fixed OBJ...
#   double: no double-precision helper or libm double function (every object);
#   fixed:  additionally no single-precision helper or libm float function (integer-only path).
target=$1
mode=$2
shift 2
[ "$#" -gt 0 ] || exit 0
case "$target" in
rv32) NM=${RV_NM:-riscv64-unknown-elf-nm} ;;
*) NM=${ARM_NM:-arm-none-eabi-nm} ;;
esac
libm='acos|asin|atan|atan2|cos|cosh|sin|sinh|tan|tanh|exp|exp2|log|log2|log10|pow|sqrt|hypot|fabs|floor|ceil|round|trunc|fmod|fma|fmin|fmax|ldexp|frexp|modf|cbrt'
double_re="__aeabi_d|__aeabi_f2d|__aeabi_[ul]*[il]2d|^__[a-z]*df[a-z0-9]*\$|^($libm)\$"
float_re="__aeabi_f|__aeabi_[ul]*[il]2f|^__[a-z]*sf[a-z0-9]*\$|^($libm)f\$"
if [ "$mode" = fixed ]; then
    re="$double_re|$float_re"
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
