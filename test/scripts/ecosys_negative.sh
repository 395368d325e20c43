#!/bin/sh
# The hand-written ecosystem checkers can fail: each case breaks one rule in a copy and the
# checker must reject it with the expected message.
#   ecosys_negative.sh UNPACKED_ARDUINO_LIB WORKDIR PYTHON
set -eu
lib=$1
work=$2
py=$3
top=$(cd "$(dirname "$0")/../.." && pwd)
ver=$(sed -n 's/^version=//p' "$lib/library.properties")
n=0
fail=0
# expect NAME MESSAGE COMMAND...: COMMAND must exit non-zero and print MESSAGE
expect() {
    name=$1
    msg=$2
    shift 2
    n=$((n + 1))
    if out=$("$@" 2>&1); then
        echo "ecosys_negative: $name: accepted"; fail=1
    elif ! printf '%s\n' "$out" | grep -qF -- "$msg"; then
        echo "ecosys_negative: $name: rejected, but without '$msg':"; printf '%s\n' "$out"; fail=1
    fi
}
# arduino CASE MESSAGE EDIT: a fresh copy of the library, EDIT run inside it
arduino() {
    rm -rf "$work/a" && cp -r "$lib" "$work/a"
    (cd "$work/a" && sh -c "$3")
    expect "arduino: $1" "$2" python3 "$top/test/tools/check_arduino_library.py" "$work/a" --repo "$top" --version "$ver"
}
mkdir -p "$work"
arduino "version" "is not semver" "sed -i 's/^version=.*/version=1.0/' library.properties"
arduino "missing field" "required field maintainer" "sed -i '/^maintainer=/d' library.properties"
arduino "unknown field" "unknown field architecture" "sed -i 's/^architectures=/architecture=/' library.properties"
arduino "category" "category 'Sensor'" "sed -i 's/^category=.*/category=Sensor/' library.properties"
arduino "includes" "includes: src/nope.h does not exist" "sed -i 's/^includes=.*/includes=nope.h/' library.properties"
arduino "root source" "at the library root is ignored" "touch extra.c"
arduino "stray source" "is not a library source of sources.mk" "touch src/math/extra.c"
arduino "missing source" "is missing from src/" "rm src/math/quat_f32.c"
arduino "broken include" "resolves neither next to it nor in src/" "rm src/math/imuq_math.h"
arduino "example name" "must hold exactly" "mv examples/ImuOnly/ImuOnly.ino examples/ImuOnly/Imu.ino"
# zephyr/module.yml: a copy of the repository's zephyr/ folder
zephyr() {
    rm -rf "$work/z" && mkdir -p "$work/z" && cp -r "$top/zephyr" "$work/z/"
    (cd "$work/z" && sh -c "$3")
    expect "module.yml: $1" "$2" "$py" "$top/test/tools/check_zephyr_module.py" --repo "$work/z" --work "$work/zw" --module-yml-only
}
zephyr "unknown key" "unknown key build.cmake_dir" "sed -i 's/  cmake: zephyr/  cmake_dir: zephyr/' zephyr/module.yml"
zephyr "kconfig path" "build.kconfig is not a file" "rm zephyr/Kconfig"
zephyr "cmake folder" "not a folder with a CMakeLists.txt" "rm zephyr/CMakeLists.txt"
zephyr "name" "name missing" "sed -i 's/^name: imuq/name: imu q/' zephyr/module.yml"
[ $fail = 0 ] && echo "ecosys_negative: $n broken copies, each rejected with its message"
exit $fail
