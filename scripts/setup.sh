#!/usr/bin/env bash
# Sets everything up on a Debian machine: installs the Debian packages that are missing,
# configures and builds peptkit (Release) in build/. Idempotent: a second run only rebuilds
# what changed.
#   scripts/setup.sh [BUILD_DIR [extra cmake args...]]
#   PEPTKIT_BUILD_TARGET=T builds target T alone (default: everything)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config clang libclang-rt-14-dev clang-tidy libomp-14-dev
          libeigen3-dev libhdf5-dev hdf5-tools libfftw3-dev libgsl-dev libcli11-dev
          libtomlplusplus-dev libcairo2-dev libgtest-dev libgmock-dev libbenchmark-dev
          python3 python3-numpy python3-h5py time
          python3-paraview)  # VTK's XDMF readers, for the .xdmf test (python3-vtk9 has none)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    sudo_cmd=()
    [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi

build=${1:-build}
shift || true
mkdir -p "$build"
log=$build/setup.log
echo "setup: configuring and building in $build/ (log: $log)"
if ! { cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" && cmake --build "$build" -j "$(nproc)" ${PEPTKIT_BUILD_TARGET:+--target "$PEPTKIT_BUILD_TARGET"}; } >"$log" 2>&1; then
    tail -40 "$log"
    echo "setup: the build failed; the whole log is in $log" >&2
    exit 1
fi
grep -E "warning:" "$log" | head -20 || true
echo "setup: built peptkit in $build/ (programs in $build/bin/)"
