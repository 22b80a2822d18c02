#!/usr/bin/env bash
# Runs every libFuzzer target in BUILD/fuzz for SECONDS each, starting from the seeds in
# tests/fuzz/corpus/<target without the fuzz_ prefix> (fuzz_adac: tests/fuzz/corpus/adac) and the
# inputs earlier runs found (out/fuzz/<target>/corpus). A crash, an AddressSanitizer or an
# UndefinedBehaviorSanitizer report leaves its input in out/fuzz/<target>/ and fails the run.
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS]     (BUILD_DIR relative to the current or the source folder)
#
# PEPTKIT_FUZZ_SKIP (default "fuzz_checkpoint"): targets left out. That one gives the fuzzer's
# bytes to HDF5 as a file, and within seconds reaches faults of libhdf5 itself (Debian 12's
# 1.10.8), not of the reader: an allocation of 0x7f00000000000198 bytes in H5C_protect. Until it
# drives a valid file's datasets instead of its bytes (as fuzz_h5md does), it runs by hand:
# `PEPTKIT_FUZZ_SKIP= scripts/fuzz.sh build-fuzz 60`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build-fuzz}
seconds=${2:-60}
[ -d "$build" ] || build=$root/$build
if [ ! -d "$build" ]; then echo "fuzz: no build folder ${1:-build-fuzz}"; exit 1; fi
build=$(cd "$build" && pwd)
cd "$root"
# The fuzz build compiles UBSan checks in recover mode: make the first report stop the run.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
shopt -s nullglob
targets=("$build"/fuzz/fuzz_*)
if [ ${#targets[@]} -eq 0 ]; then echo "fuzz: no targets in $build/fuzz"; exit 1; fi
skip=" ${PEPTKIT_FUZZ_SKIP-fuzz_checkpoint} "
for target in "${targets[@]}"; do
    name=$(basename "$target")
    if [[ $skip == *" $name "* ]]; then
        echo "fuzz: $name left out (PEPTKIT_FUZZ_SKIP)"
        continue
    fi
    work=out/fuzz/$name
    mkdir -p "$work/corpus"
    seeds=tests/fuzz/corpus/${name#fuzz_}
    corpora=("$work/corpus")
    if [ -d "$seeds" ]; then corpora+=("$seeds"); else echo "fuzz: $name has no seeds in $seeds"; fi
    echo "fuzz: $name for $seconds s (seeds: $seeds)"
    if ! "$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
            -artifact_prefix="$work/" -print_final_stats=0 "${corpora[@]}" \
            >"$work/log" 2>&1 || grep -q "runtime error:" "$work/log"; then
        echo "fuzz: $name FAILED; see $work/log and the crash input in $work/"
        tail -30 "$work/log"
        status=1
    else
        grep -E "^#[0-9]+.*DONE" "$work/log" | tail -1 || true
    fi
done
exit $status
