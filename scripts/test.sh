#!/usr/bin/env bash
# The whole test suite: set up and build, run the tests (ctest, without the 'slow' label),
# then the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, then a bounded
# libFuzzer run of every reader. Idempotent.
#   PEPTKIT_FUZZ_SECONDS=30 (per fuzz target)   PEPTKIT_QUICK=1 skips the sanitizer and fuzz passes
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
passed=0
failed=0
# run_ctest BUILD_DIR EXCLUDED_LABELS [env...]: runs the suite but the tests of those labels (a
# ctest regular expression), adds its counts to the totals.
run_ctest() {
    local dir=$1 excluded=$2
    shift 2
    local log=$dir/ctest.log rc=0
    # The minutes-long tests must keep their label, or CI runs them (it once did, for an hour).
    if ! ctest --test-dir "$dir" -N -L slow | grep -qE "Total Tests: [1-9]"; then
        echo "tests: no test in $dir carries the label slow; the suite's labels are lost"
        exit 1
    fi
    env "$@" ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE "$excluded" 2>&1 | tee "$log" || rc=$?
    local line
    line=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -1 || true)
    if [ -z "$line" ]; then
        echo "tests: ctest in $dir ran no test (see $log)"
        exit 1
    fi
    local total=${line##* out of }
    local bad
    bad=$(echo "$line" | sed -E 's/.* ([0-9]+) tests failed.*/\1/')
    passed=$((passed + total - bad))
    failed=$((failed + bad))
    if [ "$rc" -ne 0 ] || [ "$bad" -ne 0 ]; then
        echo "tests: $passed passed, $failed failed"
        exit 1
    fi
}

scripts/setup.sh build
echo "== tests (Release)"
run_ctest build slow

if [ "${PEPTKIT_QUICK:-0}" = 1 ]; then
    echo "tests: $passed passed, $failed failed"
    exit 0
fi

# The sanitized builds with line tables only (-g1): enough for the sanitizers' stack traces
# (file and line), a third less compile time than RelWithDebInfo's -g; the tests' own code at
# -O1 (tests/CMakeLists.txt), the libraries at -O2, where the tests spend their time.
sanitized=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
           "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DPEPTKIT_BENCHMARKS=OFF)

echo "== tests under AddressSanitizer + UndefinedBehaviorSanitizer"
scripts/setup.sh build-asan "${sanitized[@]}" -DPEPTKIT_SANITIZE=ON
# The checks of the build itself (label build: layering, the installed package) ran above, and
# so did the long computations over code the other tests also run (label heavy).
run_ctest build-asan "slow|build|heavy" ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

echo "== fuzzing the readers (libFuzzer, ${PEPTKIT_FUZZ_SECONDS:-30} s each)"
# Only the fuzzers are built here: the rest of this build is tested above.
PEPTKIT_BUILD_TARGET=fuzz_targets scripts/setup.sh build-fuzz "${sanitized[@]}" -DPEPTKIT_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
if scripts/fuzz.sh build-fuzz "${PEPTKIT_FUZZ_SECONDS:-30}"; then
    passed=$((passed + 1))
else
    failed=$((failed + 1))
fi
# The closing line: every ctest test of both builds, and the fuzzing pass as one.
echo "tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
