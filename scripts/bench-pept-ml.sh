#!/usr/bin/env bash
# Benchmark of PEPT-ML (pept-locate --method pept-ml) on recordings the scanner model makes of
# several tracers: the speed (LORs per second, whole process, 2 threads) for 2 and 5 tracers at
# the ADAC Forte's rates, and the accuracy against the truth (sim-tracer score: per tracer,
# per axis; fraction of time found; label switches; locations between tracers) against
# activity and the tracers' separation; then the real 2-tracer recordings. Prints Markdown
# tables (also written to out/bench/pept-ml.md).
#
#   scripts/bench-pept-ml.sh [BUILD_DIR]        (default: build)
#
# Environment: SECONDS_SIMULATED (default 4), THREADS (2), RUNS (3: the best wall time).
# The tracks: tracers on circles of 40 mm radius in planes across the camera's axis, at
# 0.5 rev/s, their centres SEPARATION mm apart along x (default 60), 1 kHz samples.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/bin
out=out/bench/pept-ml
secs=${SECONDS_SIMULATED:-4}
threads=${THREADS:-2}
runs=${RUNS:-3}
data=../shared/data/pept-example
mkdir -p "$out"
for p in pept-locate sim-tracer; do
    [ -x "$bin/$p" ] || { echo "bench-pept-ml: $bin/$p not found: build first" >&2; exit 1; }
done

# track FILE K N SEPARATION: tracer K of N, its circle's centre at x = (K - (N-1)/2) SEPARATION.
track() {
    awk -v k="$2" -v n="$3" -v sep="$4" -v secs="$secs" 'BEGIN {
        pi = 3.141592653589793; print "t,x,y,z";
        cx = (k - (n - 1) / 2) * sep; ph = 2 * pi * k / n;
        for (i = 0; i <= secs * 1000; i++) {
            a = 2 * pi * 0.5 * i / 1000 + ph;
            printf "%d,%.4f,%.4f,%.4f\n", i, cx + 40 * cos(a), 40 * sin(a), 0
        }
    }' > "$1"
}

# best_time CMD...: the best wall time (s) of RUNS runs.
best_time() {
    local best=""
    for _ in $(seq "$runs"); do
        local s e
        s=$(date +%s.%N)
        "$@" > /dev/null 2>&1
        e=$(date +%s.%N)
        local d
        d=$(echo "$e - $s" | bc -l)
        if [ -z "$best" ] || [ "$(echo "$d < $best" | bc -l)" = 1 ]; then best=$d; fi
    done
    printf "%.3f" "$best"
}

# recording N SEPARATION ACTIVITY: simulates N tracers; sets $lors and $tracks.
recording() {
    local n=$1 sep=$2 act=$3
    tracks=()
    for k in $(seq 0 $((n - 1))); do
        track "$out/track-$n-$sep-$k.csv" "$k" "$n" "$sep"
        tracks+=("$out/track-$n-$sep-$k.csv")
    done
    lors=$out/lors-$n-$sep-$act.h5
    [ -f "$lors" ] || "$bin/sim-tracer" lors "${tracks[@]}" --activity "$act" --seed 5 \
        -o "$lors" --quiet
}

# score N LOCATIONS: the totals line and the per-tracer lines of sim-tracer score.
score() {
    "$bin/sim-tracer" score "$2" "${tracks[@]}" --per-tracer
}

report=$out/report.md
{
echo "## PEPT-ML on simulated recordings ($secs s, ADAC Forte defaults, $threads threads)"
echo
echo "| tracers | separation (mm) | activity (MBq each) | LORs | wall time (s) | M LORs/s | located per tracer | coverage | RMS x / y / z (mm) | switches | between |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for cfg in "2 60 10" "5 60 5" "2 60 5" "2 60 15" "2 20 10" "2 10 10"; do
    set -- $cfg
    n=$1 sep=$2 act=$3
    recording "$n" "$sep" "$act"
    count=$(/usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1])['/lors'].shape[0])" "$lors")
    loc=$out/loc-$n-$sep-$act.csv
    t=$(best_time "$bin/pept-locate" "$lors" --method pept-ml --max-tracers "$n" \
        --threads "$threads" -o "$loc")
    rate=$(echo "$count / $t / 1000000" | bc -l)
    s=$(score "$n" "$loc")
    per=$(echo "$s" | grep -v "tracer=all" | awk '{
        for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
        loc = loc sep1 v["locations"]; cov = cov sep1 sprintf("%.2f", v["coverage"]);
        rms = rms sep1 sprintf("%.2f/%.2f/%.2f", v["rms_x_mm"], v["rms_y_mm"], v["rms_z_mm"]);
        sep1 = ", " } END { print loc "|" cov "|" rms }')
    all=$(echo "$s" | grep "tracer=all")
    sw=$(echo "$all" | sed -E 's/.*switches=([0-9]+).*/\1/')
    bt=$(echo "$all" | sed -E 's/.*between=([0-9]+).*/\1/')
    printf "| %s | %s | %s | %s | %s | %.2f | %s | %s | %s |\n" "$n" "$sep" "$act" "$count" "$t" \
        "$rate" "$(echo "$per" | cut -d'|' -f1)" "$(echo "$per" | cut -d'|' -f2)" \
        "$(echo "$per" | cut -d'|' -f3) | $sw | $bt"
done
echo
if [ -f "$data/sample_2p_42rpm.csv" ]; then
    echo "## The real 2-tracer recordings ($threads threads)"
    echo
    echo "| recording | LORs | wall time (s) | M LORs/s | tracks | locations per track | unlabelled |"
    echo "|---|---|---|---|---|---|---|"
    for f in sample_2p_static sample_2p_42rpm; do
        loc=$out/$f.csv
        t=$(best_time "$bin/pept-locate" "$data/$f.csv" --method pept-ml --max-tracers 2 \
            --threads "$threads" -o "$loc")
        count=$(grep -cE '^ *[0-9.]+\s+[0-9.-]+\s+[0-9.-]+\s+[0-9.-]+\s+[0-9.-]+\s*$' "$data/$f.csv")
        /usr/bin/python3 - "$loc" "$f" "$count" "$t" <<'P'
import sys, numpy as np
d = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
labels = sorted(set(d["label"].astype(int)) - {-1})
per = ", ".join(str(int((d["label"] == k).sum())) for k in labels)
n, t = int(sys.argv[3]), float(sys.argv[4])
print(f"| {sys.argv[2]} | {n} | {t:.3f} | {n / t / 1e6:.3f} | {len(labels)} | {per} | {int((d['label'] < 0).sum())} |")
P
    done
fi
} | tee "$report"

# The figure of the two tracks of the 42 rpm recording (docs/figures/pept-ml-42rpm.png).
if [ -f "$out/sample_2p_42rpm.csv" ] && /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    /usr/bin/python3 - "$out/sample_2p_42rpm.csv" "$out/pept-ml-42rpm.png" <<'P'
import sys, numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
fig, ax = plt.subplots(1, 2, figsize=(10, 4.6))
for k, colour in ((0, "tab:blue"), (1, "tab:orange"), (-1, "grey")):
    m = d["label"] == k
    if not m.any():
        continue
    name = f"track {k}" if k >= 0 else "in no track"
    ax[0].plot(d["x"][m], d["y"][m], ".", ms=2, color=colour, label=f"{name} ({m.sum()})")
    ax[1].plot(d["t"][m], d["x"][m], ".", ms=2, color=colour, label=name)
ax[0].set_xlabel("x (mm)"); ax[0].set_ylabel("y (mm)"); ax[0].set_aspect("equal")
ax[0].set_title("two tracers at 42 rpm, PEPT-ML")
ax[1].set_xlabel("t (ms)"); ax[1].set_ylabel("x (mm)"); ax[1].set_title("x against time")
ax[0].legend(loc="upper right", fontsize=8, markerscale=4)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
P
    echo "figure: $out/pept-ml-42rpm.png"
fi
