#!/bin/sh
# Installs imuq with CMake into a temporary prefix, then builds and runs a consumer that finds
# it with find_package(imuq CONFIG REQUIRED), and one that uses pkg-config's imuq.pc.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$top" -B "$work/build" -DIMUQ_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
cmake --install "$work/build" --prefix "$work/prefix" >/dev/null
cmake -S "$top/test/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/app"
pc_dir=$(dirname "$(find "$work/prefix" -name imuq.pc | head -n 1)")
if command -v pkg-config >/dev/null 2>&1; then
    flags=$(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs --static imuq)
    # shellcheck disable=SC2086
    cc -std=c99 -o "$work/app_pc" "$top/test/consumer/main.c" $flags
    "$work/app_pc"
    echo "cmake_consume: find_package and pkg-config consumers built and ran"
else
    echo "cmake_consume: find_package consumer built and ran (pkg-config not installed)"
fi
