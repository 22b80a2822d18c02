#!/usr/bin/env bash
# Times `sim-tracer lors` end to end (reading the track, simulating, writing LORs and truth to
# HDF5) on a long track: a tracer going round a circle of radius 40 mm once per second, sampled
# every 0.1 ms, for SECONDS seconds (default 60: 600,001 samples, about 2.7 M LORs at 10 MBq).
# Prints one Markdown row per run: threads, wall time, LORs, M LORs/s, peak memory.
#
#   scripts/bench-sim-tracer.sh [BUILD_DIR] [SECONDS] [RUNS]
#
#   BUILD_DIR  a build with sim-tracer (default build)
#   RUNS       runs per thread count (default 3); 1 thread is pinned to one core
# Work files go to out/bench-sim-tracer/ (removed at the end).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seconds=${2:-60}
runs=${3:-3}
sim=$build/bin/sim-tracer
[ -x "$sim" ] || { echo "bench-sim-tracer: no $sim (build first: scripts/setup.sh)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench-sim-tracer: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
work=out/bench-sim-tracer
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
awk -v n="$((seconds * 10000))" 'BEGIN {
    print "t,x,y,z"; pi = atan2(0, -1)
    for (k = 0; k <= n; k++) { t = k * 0.1; a = 2 * pi * t / 1000
        printf "%.1f,%.6f,%.6f,0\n", t, 40 * cos(a), 40 * sin(a) } }' >"$work/long.csv"
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
echo "| threads | wall time (s) | LORs | M LORs/s | max RSS (MiB) |"
echo "|---|---|---|---|---|"
for threads in 1 2; do
    for ((r = 1; r <= runs; r++)); do
        cmd=("$sim" lors "$work/long.csv" -o "$work/long.h5" --threads "$threads")
        [ "$threads" = 1 ] && cmd=("${pin[@]}" "${cmd[@]}")
        /usr/bin/time -f "%e %M" -o "$work/time" "${cmd[@]}" 2>"$work/log"
        lors=$(sed -n 's/^sim-tracer lors: \([0-9]*\) LORs.*/\1/p' "$work/log")
        read -r wall rss <"$work/time"
        awk -v t="$threads" -v w="$wall" -v l="$lors" -v m="$rss" \
            'BEGIN { printf "| %d | %.2f | %d | %.2f | %.0f |\n", t, w, l, l / w / 1e6, m / 1024 }'
    done
done
