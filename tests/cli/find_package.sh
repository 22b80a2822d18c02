#!/usr/bin/env bash
# Installs this build into a temporary prefix and builds a separate project against it with
# find_package(peptkit) (tests/package/), then runs it; and a project that asks for the locate
# component only (tests/package/locate_only/), with every package but HDF5 and OpenMP made
# unfindable: it must configure, build and run, and its program must not load Cairo.
#   find_package.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -euo pipefail
build=$(cd "$1/.." && pwd)
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 ||
    { cat "$work/install.log"; exit 1; }
for f in lib/cmake/peptkit/peptkitConfig.cmake include/peptkit/core/lor_block.hpp \
         include/peptkit/locate/birmingham.hpp include/peptkit/core/version.hpp; do
    [ -f "$work/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
# The private headers of a target stay private.
[ ! -e "$work/prefix/include/peptkit/forward/event_loop.hpp" ] || { echo "event_loop.hpp installed"; exit 1; }
if ! { cmake -S "$src/tests/package" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
        -DCMAKE_BUILD_TYPE=Release && cmake --build "$work/consumer"; } >"$work/consumer.log" 2>&1; then
    cat "$work/consumer.log"
    exit 1
fi
out=$("$work/consumer/consumer")
echo "$out"
grep -q "^location 1.000000 2.000000 3.000000$" <<<"$out"
grep -q "^scanner parallel-plates$" <<<"$out"
# COMPONENTS locate: HDF5 and OpenMP only.
if ! { cmake -S "$src/tests/package/locate_only" -B "$work/locate_only" \
        -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON -DCMAKE_DISABLE_FIND_PACKAGE_GSL=ON \
        -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON &&
        cmake --build "$work/locate_only"; } >"$work/locate_only.log" 2>&1; then
    cat "$work/locate_only.log"
    exit 1
fi
out=$("$work/locate_only/locate_consumer")
echo "$out"
grep -q "^location 1.000000 2.000000 3.000000$" <<<"$out"
if ldd "$work/locate_only/locate_consumer" | grep -q cairo; then
    echo "the locate-only program loads Cairo"
    exit 1
fi
echo "find_package(peptkit): ok"
