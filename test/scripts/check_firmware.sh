#!/bin/sh
# Fails when a linked firmware image contains a float or double helper or a libm function
# (the integer-only path must link none; objects alone do not show what --gc-sections keeps).
# Usage: check_firmware.sh ELF
elf=$1
NM=${ARM_NM:-arm-none-eabi-nm}
libm='acos|asin|atan|atan2|cos|cosh|sin|sinh|tan|tanh|exp|exp2|log|log2|log10|pow|sqrt|hypot|fabs|floor|ceil|round|trunc|fmod|fma|fmin|fmax|ldexp|frexp|modf|cbrt'
re="^__aeabi_[fd]|^__aeabi_[ul]*[il]2[fd]\$|^__[a-z]*[sd]f[a-z0-9]*\$|^($libm)f?\$"
syms=$($NM "$elf" | awk 'NF >= 2 {print $NF}') || exit 1
[ -n "$syms" ] || { echo "check_firmware: $elf: no symbols read" >&2; exit 1; }
# the check must see the code it is about
echo "$syms" | grep -qx imuq_can_encode_q30 && echo "$syms" | grep -qx imuq_madgwick_update_marg_q30 || {
    echo "check_firmware: $elf: the filter or the encoder is missing from the image" >&2; exit 1; }
hits=$(echo "$syms" | grep -E "$re")
if [ -n "$hits" ]; then
    echo "check_firmware: $elf links float/double helpers:" $hits >&2
    exit 1
fi
echo "check_firmware: $(basename "$elf"): integer-only Cortex-M0 firmware (Madgwick Q1.30 + imuq frames), no float or double helper linked"
