#!/usr/bin/env bash
# Runs every libFuzzer target in BUILD/fuzz for SECONDS each, starting from the seeds in
# tests/fuzz/corpus/<target without the fuzz_ prefix> (fuzz_adac: tests/fuzz/corpus/adac) and the
# inputs earlier runs found (out/fuzz/<target>/corpus). A crash, an AddressSanitizer or an
# UndefinedBehaviorSanitizer report leaves its input in out/fuzz/<target>/ and fails the run.
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS]     (BUILD_DIR relative to the current or the source folder)
#
# PEPTKIT_FUZZ_JOBS (default: the number of cores): targets run at once, each on one core.
# PEPTKIT_FUZZ_SKIP (default none): targets left out, by name (`PEPTKIT_FUZZ_SKIP="fuzz_adac"`).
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
statuses=()
shopt -s nullglob
targets=("$build"/fuzz/fuzz_*)
if [ ${#targets[@]} -eq 0 ]; then echo "fuzz: no targets in $build/fuzz"; exit 1; fi
skip=" ${PEPTKIT_FUZZ_SKIP-} "
jobs=${PEPTKIT_FUZZ_JOBS:-$(nproc)}
# fuzz_one TARGET: one target's run; its exit status is the verdict.
fuzz_one() {
    local target=$1 name work seeds
    name=$(basename "$target")
    work=out/fuzz/$name
    seeds=tests/fuzz/corpus/${name#fuzz_}
    local corpora=("$work/corpus")
    [ -d "$seeds" ] && corpora+=("$seeds")
    "$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$work/" -print_final_stats=0 "${corpora[@]}" >"$work/log" 2>&1 || return 1
    ! grep -q "runtime error:" "$work/log"
}
names=()
pids=()
for target in "${targets[@]}"; do
    name=$(basename "$target")
    if [[ $skip == *" $name "* ]]; then
        echo "fuzz: $name left out (PEPTKIT_FUZZ_SKIP)"
        continue
    fi
    mkdir -p "out/fuzz/$name/corpus"
    seeds=tests/fuzz/corpus/${name#fuzz_}
    [ -d "$seeds" ] || echo "fuzz: $name has no seeds in $seeds"
    echo "fuzz: $name for $seconds s (seeds: $seeds)"
    # No more than `jobs` at once: wait for the oldest before starting another.
    if [ ${#pids[@]} -ge "$jobs" ]; then
        k=$((${#pids[@]} - jobs))
        wait "${pids[$k]}" && statuses[$k]=0 || statuses[$k]=1
    fi
    fuzz_one "$target" &
    pids+=($!)
    names+=("$name")
done
for k in "${!pids[@]}"; do
    if [ -z "${statuses[$k]:-}" ]; then
        wait "${pids[$k]}" && statuses[$k]=0 || statuses[$k]=1
    fi
done
for k in "${!names[@]}"; do
    name=${names[$k]}
    work=out/fuzz/$name
    if [ "${statuses[$k]}" -ne 0 ]; then
        echo "fuzz: $name FAILED; see $work/log and the crash input in $work/"
        tail -30 "$work/log"
        status=1
    else
        echo "fuzz: $name: $(grep -E "^#[0-9]+.*DONE" "$work/log" | tail -1 || true)"
    fi
done
exit $status
