#!/usr/bin/env bash
# pept-fields end to end on a long recording: a locations file (HDF5 /locations, t,x,y,z,error)
# of N locations (default 10 million: 2.8 hours at one location a millisecond) of a tracer
# circulating in a 120 mm drum (radius and depth wandering slowly, 0.3 mm of location noise),
# binned on a 2 mm grid with the velocity fit, projections, profiles, the .xdmf and no figures,
# on 1 and 2 threads; then the binning alone (Google Benchmark bench_fields_binning, when the
# build has it).
#
#   scripts/bench-fields.sh [BUILD_DIR] [N]
#   REF=OTHER/pept-fields [PAIRS=3] [THREADS=2] scripts/bench-fields.sh [BUILD_DIR] [N]
#
# Prints a Markdown table: threads, wall time, M locations per second of the whole process, peak
# memory. With REF (another build's pept-fields, e.g. a copy kept before a change) it runs REF
# and this build alternately, PAIRS times on THREADS threads (on a machine whose load drifts the
# pairs are what can be compared), with the CPU time (user + system) and the load beside the
# wall time, and then compares the two outputs: counts and occupancies exactly, every other
# field to 1e-9 relative (a mean velocity relative to its cell's mean speed, as its parts may
# cancel). BOUNDS=x0:x1,y0:y1,z0:z1 gives every run that --bounds (pept-fields then reads its
# input once; without it, inputs larger than --hold-mb are read twice: the first time for the
# grid's extent). THIS_ARGS: options added to this build's runs only (e.g. "--hold-mb 0" to
# stream an input that would be held whole). Work files go to
# out/bench-fields/ (removed at the end). Needs python3 with numpy and h5py to write the input.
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
echo "input: $n locations ($(du -h "$work/track.h5" | cut -f1)), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)${BOUNDS:+, --bounds $BOUNDS}${THIS_ARGS:+, this build: $THIS_ARGS}"
bounds=()
[ -z "${BOUNDS:-}" ] || bounds=("--bounds=$BOUNDS")
this_args=()
[ -z "${THIS_ARGS:-}" ] || read -r -a this_args <<< "$THIS_ARGS"
run() {  # BINARY THREADS OUTPUT [ARGS...]: one timed run, its figures in $work/time
    local extra=("${@:4}")
    /usr/bin/time -f "%e %M %U %S" -o "$work/time" env OMP_WAIT_POLICY=passive "$1" \
        "$work/track.h5" -o "$3" --cell 2 --velocity-window 7 --velocity-degree 2 --threads "$2" \
        "${bounds[@]}" "${extra[@]}" -q
}
if [ -n "${REF:-}" ]; then
    threads=${THREADS:-2}
    echo
    echo "| pair | binary | wall (s) | CPU (s) | M locations/s | peak memory (MB) | load |"
    echo "|---|---|---|---|---|---|---|"
    for pair in $(seq "${PAIRS:-3}"); do
        for side in ref this; do
            if [ "$side" = ref ]; then
                run "$REF" "$threads" "$work/fields-$side.h5"
            else
                run "$build/bin/pept-fields" "$threads" "$work/fields-$side.h5" "${this_args[@]}"
            fi
            read -r wall kb user sys <"$work/time"
            awk -v p="$pair" -v s="$side" -v w="$wall" -v kb="$kb" -v u="$user" -v y="$sys" \
                -v n="$n" -v l="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
                    printf "| %d | %s | %.2f | %.2f | %.2f | %.0f | %s |\n",
                           p, s, w, u + y, n / w / 1e6, kb / 1024, l }'
        done
    done
    echo
    /usr/bin/python3 - "$work/fields-ref.h5" "$work/fields-this.h5" <<'P'
import sys, numpy as np, h5py
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
names = []
a.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
worst, problems = 0.0, 0
for n in names:
    x, y = a[n][()], b[n][()]
    if x.shape != y.shape or x.dtype.kind != y.dtype.kind:
        print("differs in shape or type:", n); problems += 1; continue
    if x.dtype.kind != "f" or "occupancy" in n:
        if not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
            print("not equal:", n); problems += 1
        continue
    if np.any(np.isnan(x) != np.isnan(y)):
        print("NaN where the other has none:", n); problems += 1; continue
    scale = np.maximum(np.abs(x), np.abs(y))
    speed = n[: -len("velocity")] + "speed"
    if n.endswith("velocity") and speed in a:
        scale = np.maximum(scale, a[speed][()][..., None])
    ok = ~np.isnan(x)
    rel = np.abs(x - y)[ok] / np.where(scale[ok] > 0, scale[ok], 1.0)
    if rel.size: worst = max(worst, float(rel.max()))
    if rel.size and rel.max() > 1e-9:
        print("differs by %.2e: %s" % (rel.max(), n)); problems += 1
print("outputs: %d datasets, occupancies and counts %s, others within %.1e relative%s" %
      (len(names), "equal" if problems == 0 else "NOT all equal", worst,
       "" if problems == 0 else "; %d problems" % problems))
sys.exit(1 if problems else 0)
P
    exit
fi
echo
echo "| threads | wall (s) | M locations/s | peak memory (MB) |"
echo "|---|---|---|---|"
for threads in 1 2; do
    run "$build/bin/pept-fields" "$threads" "$work/fields.h5" "${this_args[@]}"
    read -r wall kb _ _ <"$work/time"
    awk -v t="$threads" -v w="$wall" -v kb="$kb" -v n="$n" \
        'BEGIN { printf "| %d | %.2f | %.2f | %.0f |\n", t, w, n / w / 1e6, kb / 1024 }'
done
if [ -x "$build/bench/bench_fields_binning" ]; then
    echo
    OMP_WAIT_POLICY=passive "$build/bench/bench_fields_binning" --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "median|Benchmark"
fi
