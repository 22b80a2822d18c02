#!/usr/bin/env bash
# Benchmark of PEPT-ML (pept-locate --method pept-ml) on recordings the scanner model makes of
# several tracers: the speed (LORs per second, whole process, 2 threads) for 2 and 5 tracers at
# the ADAC Forte's rates, and the accuracy against the truth (sim-tracer score: per tracer,
# per axis; fraction of time found; label switches; locations between tracers) against
# activity and the tracers' separation; then the real 2-tracer recordings; and, when asked
# for, dense samples: many tracers in a small drum. Prints Markdown tables (also written to
# out/bench/pept-ml/report.md, the dense ones to out/bench/pept-ml-dense.md).
#
#   scripts/bench-pept-ml.sh [BUILD_DIR]        (default: build)
#   CASES="spread real dense" scripts/bench-pept-ml.sh
#
# Environment: CASES (default "spread real": the simulated tracers far apart, the real
# recordings; "dense" adds the dense samples, some 15 minutes on 2 cores), SECONDS_SIMULATED
# (default 4), THREADS (2), RUNS (3: the best wall time; the dense cases take the best wall and
# the best CPU time of DENSE_RUNS, default 1).
# The tracks: tracers on circles of 40 mm radius in planes across the camera's axis, at
# 0.5 rev/s, their centres SEPARATION mm apart along x (default 60), 1 kHz samples.
#
# Dense samples (CASES=dense): N = 4, 8 and 16 tracers in a drum 40 mm across and 40 mm long,
# its axis along the camera's z (the line between the heads), at 2 and 10 MBq each, for
# DENSE_SECONDS (default 1) s (DENSE_SETS: the "N ACTIVITY" pairs, ',' between). The tracers
# lie in layers of four across the axis (z = 0 for 4; -15 and 15 mm for 8; -15, -5, 5 and
# 15 mm for 16), each layer turned 45 degrees from the one below: two on a circle of 16 mm
# radius at 0.5 rev/s, half a turn apart, and two on one of 8 mm at 1 rev/s, half a turn apart
# and a quarter turn from the outer ones (all at 50 mm/s). So the inner tracers lap the outer
# ones and pass within 8 mm of them, and for 16 tracers the layers are 10 mm apart. Each case
# is located with pept's recipe (--max-tracers N: samples of 200 N LORs overlapping by 150 N,
# both passes, tracks by predicted motion) and with each of DENSE_VARIANTS (options added to
# that command, ';' between; default: the first pass's HDBSCAN min_samples at 20, with and
# without the second pass; docs/benchmarks.md says why), and scored per tracer. Beside them:
# the cutpoints of DENSE_CUT_SAMPLES (6) samples spread over the recording, counted as
# pept-locate defines them (cutpoints.hpp), the first pass's min_samples k that follows and the
# HDBSCAN search it selects (k-d tree when n >= 3500 + 14 k, hdbscan_kd_tree.hpp); the share of
# time each tracer is located, whatever the label, against its distance to the nearest other
# tracer; the 8-tracer case at 2 MBq timed over DENSE_LENGTHS (default "0.5 1 2") s; and the
# eight tracers of the DEM drum data-samples/scenarios/tiny_mix.toml (40 mm across, 10 mm wide,
# half full of 2 and 3 mm beads) from 1.5 to 2.5 s of its run, at 2 MBq each.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/bin
out=out/bench/pept-ml
secs=${SECONDS_SIMULATED:-4}
threads=${THREADS:-2}
runs=${RUNS:-3}
cases=" ${CASES:-spread real} "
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

# has CASE: whether CASES names it.
has() { [[ $cases == *" $1 "* ]]; }

report=$out/report.md
if has spread || has real; then
{
if has spread; then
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
fi
if has real && [ -f "$data/sample_2p_42rpm.csv" ]; then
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
fi

# The figure of the two tracks of the 42 rpm recording (docs/figures/pept-ml-42rpm.png).
if has real && [ -f "$out/sample_2p_42rpm.csv" ] && /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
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

has dense || exit 0

# Dense samples: many tracers in a small drum (the header).
dense_secs=${DENSE_SECONDS:-1}
dense_runs=${DENSE_RUNS:-1}
dense_cut_samples=${DENSE_CUT_SAMPLES:-6}
dense_lengths=${DENSE_LENGTHS:-0.5 1 2}
dense_variants=${DENSE_VARIANTS---min-samples 20;--min-samples 20 --one-pass}
dense_report=out/bench/pept-ml-dense.md
recipe="pept's recipe"
dense_tmp=$out/dense-tables
mkdir -p "$dense_tmp"
rm -f "$dense_tmp"/*.md

# dense_track FILE K N SECS: tracer K of N in the dense drum, in the drum's frame, 1 kHz samples.
dense_track() {
    awk -v k="$2" -v n="$3" -v secs="$4" 'BEGIN {
        pi = 3.141592653589793; print "t,x,y,z";
        layers = int((n + 3) / 4); l = int(k / 4); j = k % 4;
        z = layers == 1 ? 0 : -15 + 30 * l / (layers - 1);
        r = j < 2 ? 16 : 8; f = j < 2 ? 0.5 : 1.0;
        ph = pi * (j % 2) + (j < 2 ? 0 : pi / 2) + l * pi / 4;
        for (i = 0; i <= secs * 1000; i++) {
            a = 2 * pi * f * i / 1000 + ph;
            printf "%d,%.4f,%.4f,%.4f\n", i, r * cos(a), r * sin(a), z
        }
    }' > "$1"
}

# dense_recording N ACTIVITY SECS: simulates N tracers of the dense drum; sets $lors and $tracks.
dense_recording() {
    local n=$1 act=$2 secs=$3 f
    tracks=()
    for k in $(seq 0 $((n - 1))); do
        f=$out/dense-track-$n-$secs-$k.csv
        [ -f "$f" ] || dense_track "$f" "$k" "$n" "$secs"
        tracks+=("$f")
    done
    lors=$out/dense-lors-$n-$act-$secs.h5
    [ -f "$lors" ] || "$bin/sim-tracer" lors "${tracks[@]}" --activity "$act" --seed 5 \
        -o "$lors" --quiet
}

# mix_recording: the eight tracers of tiny_mix from 1.5 to 2.5 s, at 2 MBq; sets $lors, $tracks.
mix_recording() {
    local run=$out/tiny_mix.h5
    [ -f "$run" ] || "$bin/sim-tracer" run data-samples/scenarios/tiny_mix.toml -o "$run" \
        --threads 1 --quiet
    /usr/bin/python3 - "$run" "$out/mix-track" <<'P'
import sys, h5py, numpy as np
g = h5py.File(sys.argv[1])["/particles/tracers/position"]
t, v = g["time"][:], g["value"][:]
m = (t >= 1500) & (t <= 2500)
for k in range(v.shape[1]):
    np.savetxt(f"{sys.argv[2]}-{k}.csv", np.column_stack([t[m] - 1500, v[m, k]]),
               delimiter=",", header="t,x,y,z", comments="", fmt="%.4f")
P
    tracks=()
    for k in $(seq 0 7); do tracks+=("$out/mix-track-$k.csv"); done
    lors=$out/dense-lors-mix-2.h5
    [ -f "$lors" ] || "$bin/sim-tracer" lors "${tracks[@]}" --activity 2 --seed 5 -o "$lors" \
        --quiet
}

# timed CMD...: the best wall time and the best CPU time (user + system) of DENSE_RUNS runs, in
# $wall and $cpu (s).
timed() {
    wall="" cpu=""
    local r w c TIMEFORMAT='%R %U %S'
    for _ in $(seq "$dense_runs"); do
        r=$({ time "$@" > /dev/null 2>&1; } 2>&1)
        w=$(echo "$r" | awk '{ print $1 }')
        c=$(echo "$r" | awk '{ print $2 + $3 }')
        if [ -z "$wall" ] || [ "$(echo "$w < $wall" | bc -l)" = 1 ]; then wall=$w; fi
        if [ -z "$cpu" ] || [ "$(echo "$c < $cpu" | bc -l)" = 1 ]; then cpu=$c; fi
    done
}

# true_share LORS: the share of true coincidences in a simulated recording (its /truth/kind).
true_share() {
    /usr/bin/python3 -c "import h5py,sys; k = h5py.File(sys.argv[1])['/truth/kind'][:]
print(f'{(k == 0).mean():.2f}')" "$1"
}

lor_count() {
    /usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1])['/lors'].shape[0])" "$1"
}

# cut_counts LORS N: the cutpoints of DENSE_CUT_SAMPLES samples of pept's recipe spread over the
# recording (cutpoints.hpp: pairs closer than 0.2 mm, midpoint strictly inside the sample's
# extent), one count a sample on one line.
cut_counts() {
    /usr/bin/python3 - "$1" "$2" "$dense_cut_samples" <<'P'
import sys, h5py, numpy as np
lors, n, count = h5py.File(sys.argv[1])["/lors"][:], int(sys.argv[2]), int(sys.argv[3])
size, step = 200 * n, 50 * n
starts = np.unique(np.linspace(0, (len(lors) - size) // step, count).astype(int) * step)
found = []
for s in starts:
    p, u = lors[s:s + size, 1:4], lors[s:s + size, 4:7] - lors[s:s + size, 1:4]
    ends = np.concatenate([p, lors[s:s + size, 4:7]])
    lo, hi = ends.min(0), ends.max(0)
    c = 0
    for i in range(size - 1):
        q, r = p[i + 1:], u[i + 1:]
        a, b, cc = u[i] @ u[i], r @ u[i], (r * r).sum(1)
        w = q - p[i]
        d, e = w @ u[i], (w * r).sum(1)
        den = b * b - a * cc
        ok = den != 0
        den[~ok] = 1
        s0, t0 = (b * e - cc * d) / den, (a * e - b * d) / den
        pa, pc = p[i] + s0[:, None] * u[i], q + t0[:, None] * r
        near = ok & (((pa - pc) ** 2).sum(1) < 0.2 ** 2)
        mid = (pa[near] + pc[near]) / 2
        c += int(np.all((mid > lo) & (mid < hi), axis=1).sum())
    found.append(c)
print(" ".join(map(str, found)))
P
}

# cut_stats N OPTIONS COUNTS: for the cutpoint counts COUNTS (of cut_counts), the first pass's
# min_samples k (--min-samples in OPTIONS, else max(2, floor(0.15 n / N)) for n cutpoints:
# pept-ml.hpp) and the HDBSCAN search that follows (k-d tree when n >= 3500 + 14 k,
# hdbscan_kd_tree.hpp); prints "median (range)|k|search".
cut_stats() {
    /usr/bin/python3 - "$@" <<'P'
import sys, re, numpy as np
n, given = int(sys.argv[1]), re.search(r"--min-samples[ =]([0-9]+)", sys.argv[2])
found = np.array([int(c) for c in sys.argv[3].split()])
k = np.full(len(found), int(given[1])) if given else np.maximum(2, np.floor(0.15 * found / n)).astype(int)
tree = int((found >= 3500 + 14 * k).sum())
search = "k-d tree" if tree == len(found) else "brute force" if tree == 0 else f"k-d tree in {tree} of {len(found)}"
print(f"{int(np.median(found))} ({found.min()}-{found.max()})|{int(np.median(k))}|{search}")
P
}

# dense_tables CASE LOCATIONS SCORE: per-tracer rows and the coverage against the distance to the
# nearest other tracer (tracks: $tracks, placed at the Forte's centre of view as sim-tracer
# places them), from the output of `sim-tracer score` in the file SCORE; appends to the tables' files and prints the
# summary "found|labels|switches|between" (found: tracers with coverage >= 0.5).
dense_tables() {
    /usr/bin/python3 - "$1" "$2" "$3" "$dense_tmp" "${tracks[@]}" <<'P'
import sys, numpy as np
case, loc, score, tmp, files = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
rows = [dict(kv.split("=", 1) for kv in line.split()) for line in open(score) if "=" in line]
if not rows:  # no location: every tracer missed
    rows = [dict(tracer=str(k), labels="none", locations="0", coverage="0", rms_x_mm="nan",
                 rms_y_mm="nan", rms_z_mm="nan", switches="0", between="0") for k in range(len(files))]
    rows.append(dict(tracer="all", labels="0", switches="0", between="0"))
per, total = [r for r in rows if r["tracer"] != "all"], [r for r in rows if r["tracer"] == "all"][0]
fov = np.array([190.0, 255.0, 300.0])  # the Forte's centre of view, separation 600 mm
tr = [np.genfromtxt(f, delimiter=",", names=True) for f in files]
with open(f"{tmp}/per-tracer.md", "a") as o:
    for r, t in zip(per, tr):
        rad, z = np.hypot(t["x"], t["y"]).mean(), t["z"].mean()
        rms = "/".join("–" if r[f"rms_{a}_mm"] == "nan" else f"{float(r[f'rms_{a}_mm']):.2f}" for a in "xyz")
        o.write(f"| {case} | {r['tracer']} | {rad:.0f}, {z:.0f} | {r['labels']} | {r['locations']} | "
                f"{float(r['coverage']):.2f} | {rms} | {r['switches']} | {r['between']} |\n")
# coverage against the nearest other tracer: 10 ms bins of each tracer, found when a labelled
# location of the bin lies within 5 mm of it (sim-tracer score's definition), against the
# distance to the nearest other tracer at the bin's centre; the bins of the first and last
# 100 ms are left out (the second pass's windows, some 100 to 200 ms, cannot reach them)
names = open(loc).readline().strip().split(",")
with open(loc) as f:
    lines = f.readlines()
d = np.loadtxt(lines[1:], delimiter=",", ndmin=2) if len(lines) > 1 else np.zeros((0, len(names)))
d = {c: d[:, i] if len(d) else np.zeros(0) for i, c in enumerate(names)}
d = {c: v[d["label"] >= 0] for c, v in d.items()}
t0, t1 = max(t["t"][0] for t in tr), min(t["t"][-1] for t in tr)
bins = np.arange(t0 + 100, t1 - 100, 10.0)
pos = lambda tt: np.stack([np.stack([np.interp(tt, t["t"], t[a]) for a in "xyz"], -1) + fov for t in tr])
edges = [0, 10, 12, 14, 16, 20, np.inf]
hit, tot = np.zeros(len(edges) - 1), np.zeros(len(edges) - 1)
which = np.digitize(d["t"], bins) - 1
locs = np.stack([d["x"], d["y"], d["z"]], 1)
lp = pos(d["t"])  # tracers x locations x 3
near = np.linalg.norm(lp - locs[None], axis=2) < 5
centre = pos(bins + 5)
for k in range(len(tr)):
    other = np.min([np.linalg.norm(centre[k] - centre[j], axis=1) for j in range(len(tr)) if j != k], axis=0)
    got = np.zeros(len(bins), bool)
    w = which[near[k]]
    got[w[(w >= 0) & (w < len(bins))]] = True
    e = np.digitize(other, edges) - 1
    np.add.at(tot, e, 1)
    np.add.at(hit, e, got)
cells = " | ".join("–" if n == 0 else f"{h / n:.2f} ({int(n)})" for h, n in zip(hit, tot))
cells += f" | {hit.sum() / tot.sum():.2f}"
with open(f"{tmp}/nearest.md", "a") as o:
    o.write(f"| {case} | {cells} |\n")
found = sum(float(r["coverage"]) >= 0.5 for r in per)
print(f"{found} of {len(per)}|{total['labels']}|{total['switches']}|{total['between']}")
P
}

# dense_case NAME N ACTIVITY: locates $lors with pept's recipe and each variant, and scores it.
dense_case() {
    local name=$1 n=$2 act=$3 count counts cut variant loc tag summary share what samples
    count=$(lor_count "$lors")
    share=$(true_share "$lors")
    counts=$(cut_counts "$lors" "$n")
    local variants=()
    IFS=';' read -r -a variants <<< "$dense_variants"
    for variant in "" "${variants[@]}"; do
        variant=$(echo "$variant" | sed -E 's/^ +| +$//g')
        tag=$(echo "recipe $variant" | tr -c 'a-zA-Z0-9\n' '_')
        loc=$out/dense-loc-$name-$act-$tag.csv
        # shellcheck disable=SC2086
        cut=$(cut_stats "$n" "$variant" "$counts")
        timed "$bin/pept-locate" "$lors" --method pept-ml --max-tracers "$n" \
            --threads "$threads" -o "$loc" $variant
        if [ "$(wc -l < "$loc")" -gt 1 ]; then
            "$bin/sim-tracer" score "$loc" "${tracks[@]}" --per-tracer > "${loc%.csv}.score"
        else
            : > "${loc%.csv}.score"  # no location at all: nothing to score
        fi
        what=${variant:-$recipe}
        summary=$(dense_tables "$name, $act MBq, $what" "$loc" "${loc%.csv}.score")
        samples=$(((count - 150 * n) / (50 * n)))
        printf "| %s | %s | %s | %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %s | %s |\n" "$name" \
            "$act" "$what" "$count" "$share" "$samples" "$wall" "$cpu" \
            "$(echo "$count / $wall / 1000" | bc -l)" "$(echo "$count / $cpu / 1000" | bc -l)" \
            "$(echo "$cut" | tr '|' '\n' | paste -sd'|' | sed 's/|/ | /g')" \
            "$(echo "$summary" | sed 's/|/ | /g')" >> "$dense_tmp/speed.md"
    done
}

IFS=',' read -r -a dense_sets <<< "${DENSE_SETS:-4 2,4 10,8 2,8 10,16 2,16 10}"
for cfg in "${dense_sets[@]}"; do
    # shellcheck disable=SC2086
    set -- $cfg
    dense_recording "$1" "$2" "$dense_secs"
    dense_case "$1" "$1" "$2"
done
mix_recording
dense_case "8 (tiny_mix)" 8 2

# Time against the recording's length: the 8-tracer case at 2 MBq, pept's recipe.
for len in $dense_lengths; do
    dense_recording 8 2 "$len"
    count=$(lor_count "$lors")
    timed "$bin/pept-locate" "$lors" --method pept-ml --max-tracers 8 --threads "$threads" \
        -o "$out/dense-length-$len.csv"
    printf "| 8 | 2 | %s | %s | %.1f | %.1f | %.1f | %.1f |\n" "$len" "$count" "$wall" "$cpu" \
        "$(echo "$count / $wall / 1000" | bc -l)" "$(echo "$count / $cpu / 1000" | bc -l)" \
        >> "$dense_tmp/length.md"
done

{
echo "## PEPT-ML on dense samples ($dense_secs s, ADAC Forte defaults, $threads threads)"
echo
echo "| tracers | MBq each | command | LORs | true share | samples | wall (s) | CPU (s) | k LORs/s (wall) | k LORs/s (CPU) | cutpoints per sample, median (range) | first pass k = min_samples | HDBSCAN search | found (coverage >= 0.5) | labels | switches | between |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
cat "$dense_tmp/speed.md"
echo
echo "### Per tracer"
echo
echo "| case | tracer | r, z (mm) | labels | located | coverage | RMS x / y / z (mm) | switches | between |"
echo "|---|---|---|---|---|---|---|---|---|"
cat "$dense_tmp/per-tracer.md"
echo
echo "### Located, whatever the label, against the distance to the nearest other tracer"
echo
echo "The share of 10 ms bins of each tracer with a location in a track within 5 mm of it (the"
echo "bins in brackets), by the distance from the tracer to the nearest other one at the bin's centre;"
echo "the first and last 100 ms of the recording left out."
echo
echo "| case | < 10 mm | 10-12 | 12-14 | 14-16 | 16-20 | >= 20 | all |"
echo "|---|---|---|---|---|---|---|---|"
cat "$dense_tmp/nearest.md"
echo
echo "### Time against the recording's length (pept's recipe)"
echo
echo "| tracers | MBq each | length (s) | LORs | wall (s) | CPU (s) | k LORs/s (wall) | k LORs/s (CPU) |"
echo "|---|---|---|---|---|---|---|---|"
cat "$dense_tmp/length.md"
} | tee "$dense_report"
