#!/usr/bin/env bash
# pept-fields end to end on a long recording: a locations file (HDF5 /locations, t,x,y,z,error)
# of N locations (default 10 million: 2.8 hours at one location a millisecond) of a tracer
# circulating in a 120 mm drum (radius and depth wandering slowly, 0.3 mm of location noise),
# binned on a 2 mm grid with the velocity fit, projections, profiles, the .xdmf and no figures,
# on 1 and 2 threads; then the binning alone (Google Benchmark bench_fields_binning, when the
# build has it).
#
#   scripts/bench-fields.sh [BUILD_DIR] [N]
#
# Prints a Markdown table: threads, wall time, M locations per second of the whole process, peak
# memory. Work files go to out/bench-fields/ (removed at the end). Needs python3 with numpy and
# h5py to write the input.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
n=${2:-10000000}
work=out/bench-fields
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$work/track.h5" "$n" <<'P'
import sys, numpy as np, h5py
path, n = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(1)
t = np.arange(n, dtype=np.float64)                     # ms
# A slow wander of the radius (10..55 mm) and depth (2..18 mm of a 20 mm drum), a turn every 4 s.
r = 32.5 + 22.5 * np.sin(2 * np.pi * t / 61_000.0) * np.cos(2 * np.pi * t / 17_000.0)
phase = 2 * np.pi * t / 4000.0 + 0.3 * np.sin(2 * np.pi * t / 9000.0)
x = r * np.cos(phase) + rng.normal(0, 0.3, n)
y = r * np.sin(phase) + rng.normal(0, 0.3, n)
z = 10 + 8 * np.sin(2 * np.pi * t / 23_000.0) + rng.normal(0, 0.3, n)
err = np.abs(rng.normal(0.8, 0.2, n))
with h5py.File(path, "w") as f:
    d = f.create_dataset("locations", data=np.stack([t, x, y, z, err], axis=1))
    d.attrs["columns"] = "t,x,y,z,error"
P
echo "input: $n locations ($(du -h "$work/track.h5" | cut -f1)), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| threads | wall (s) | M locations/s | peak memory (MB) |"
echo "|---|---|---|---|"
for threads in 1 2; do
    /usr/bin/time -f "%e %M" -o "$work/time" env OMP_WAIT_POLICY=passive "$build/bin/pept-fields" \
        "$work/track.h5" -o "$work/fields.h5" --cell 2 --threads "$threads" -q
    read -r wall kb <"$work/time"
    awk -v t="$threads" -v w="$wall" -v kb="$kb" -v n="$n" \
        'BEGIN { printf "| %d | %.2f | %.2f | %.0f |\n", t, w, n / w / 1e6, kb / 1024 }'
done
if [ -x "$build/bench/bench_fields_binning" ]; then
    echo
    OMP_WAIT_POLICY=passive "$build/bench/bench_fields_binning" --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "median|Benchmark"
fi
