#!/usr/bin/env bash
# The DEM end to end: `sim-tracer run` of the Letter's composite drum (composite.toml: 610 beads
# of 4.0 mm and 2,499 of 2.5 mm) settling for 0.3 s and then turning for 0.2 s at pi/2 rad/s,
# 50,000 steps of 1e-5 s, output included (tracers every 1 ms, snapshots every 0.05 s,
# observables every 5 ms), on 1 and 2 threads, RUNS runs each; and, when LIGGGHTS is installed
# (`liggghts`, Debian package liggghts), the same work in LIGGGHTS (tests/bench/liggghts/drum.in)
# on 1 process and, with mpirun, on 2, for the ratio of wall times.
#
# What LIGGGHTS is given: the beads as peptkit has them once grown to full size (a peptkit run
# of 0.02 s of settling; the filling's lattice holds them at a fraction of their size and they
# grow over the first half of settling, docs/scenarios.md), at rest, as a data file; the drum as
# the STL mesh of `sim-tracer mesh`; the same linear spring-dashpot (hooke/stiffness with
# tangential history, k_n per pair of bead sizes, docs/benchmarks.md), friction, gravity, time
# step and neighbour skin; 30,000 steps at rest, then 20,000 with the mesh turning at the same
# omega and a dump of every bead every 5,000 steps, thermo every 500.
#
#   scripts/bench-dem.sh [BUILD_DIR] [RUNS] [MODEL]
#
#   BUILD_DIR  a build with sim-tracer (default build)
#   RUNS       runs per case (default 3); the median is reported.
#   MODEL      linear (default: composite.toml's linear spring-dashpot, against LIGGGHTS's
#              hooke/stiffness) or hertz (the same drum with contact.model = "hertz", Young's
#              modulus 5 MPa, Poisson's ratio 0.25, e = 0.8, mu = 0.5, the same dt; against
#              LIGGGHTS's model hertz tangential history with the same material).
#   One thread (one process) is pinned to one core. On a loaded machine, OMP_WAIT_POLICY=passive in the
#              environment keeps peptkit's waiting threads from spinning on a shared core.
# Prints a Markdown table: case, median wall time, whole-process M particle-steps/s (particles
# x 50,000 steps / wall time), the engine's own figure (peptkit's summary; LIGGGHTS's loop times
# while settling / while turning), peak memory, and the wall time over peptkit's on 1 thread.
# Work files go to out/bench-dem/ (removed at the end).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
runs=${2:-3}
model=${3:-linear}
case $model in linear | hertz) ;; *) echo "bench-dem: MODEL is linear or hertz, not $model" >&2; exit 2 ;; esac
sim=$build/bin/sim-tracer
[ -x "$sim" ] || { echo "bench-dem: no $sim (build first: scripts/setup.sh)" >&2; exit 2; }
work=out/bench-dem
mkdir -p "$work"
[ -n "${BENCH_DEM_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
# BENCH_DEM_SETTLE and BENCH_DEM_DURATION (s) shorten it, to try the script.
settle=${BENCH_DEM_SETTLE:-0.3}
duration=${BENCH_DEM_DURATION:-0.2}
settle_steps=$(awk -v s="$settle" 'BEGIN { printf "%d", s / 1e-5 + 0.5 }')
rotate_steps=$(awk -v s="$duration" 'BEGIN { printf "%d", s / 1e-5 + 0.5 }')
steps=$((settle_steps + rotate_steps))
sed -e "s/^settle = .*/settle = $settle/" -e "s/^duration = .*/duration = $duration/" \
    data-samples/scenarios/composite.toml >"$work/composite.toml"
youngs=5.0e6
poisson=0.25
if [ "$model" = hertz ]; then
    # The [contact] table of a Hertz-Mindlin law of the same restitution and friction.
    sed -i -e "s/^contact_time = .*/model = \"hertz\"\nyoungs_modulus = $youngs\npoisson_ratio = $poisson/" \
        "$work/composite.toml"
fi

pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
timer=()
[ -x /usr/bin/time ] && timer=(/usr/bin/time -f "%e %M" -o "$work/time")

# run_timed LOG CMD...: runs CMD (stdout and stderr to LOG), sets wall (s) and rss (KiB, or "").
run_timed() {
    local log=$1
    shift
    if [ ${#timer[@]} -gt 0 ]; then
        "${timer[@]}" "$@" >"$log" 2>&1
        read -r wall rss <"$work/time"
    else
        local t0 t1
        t0=$(date +%s.%N)
        "$@" >"$log" 2>&1
        t1=$(date +%s.%N)
        wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
        rss=""
    fi
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

rows=()
base_wall=""
# row NAME WALLS_FILE ENGINE_FIGURE RSS_FILE
row() {
    local name=$1 walls=$2 engine=$3 rssfile=$4 w m
    w=$(median <"$walls")
    m=$( [ -s "$rssfile" ] && median <"$rssfile" || echo "")
    [ -z "$base_wall" ] && base_wall=$w
    rows+=("$(awk -v n="$name" -v w="$w" -v p="$particles" -v s="$steps" -v e="$engine" \
        -v m="$m" -v b="$base_wall" 'BEGIN {
            printf "| %s | %.1f | %.2f | %s | %s | %.2f |", n, w, p * s / w / 1e6, e,
                (m == "" ? "-" : sprintf("%.0f", m / 1024)), w / b }')")
}

# peptkit
particles=""
for threads in 1 2; do
    : >"$work/walls" && : >"$work/rss" && : >"$work/engine"
    for ((r = 1; r <= runs; r++)); do
        cmd=("$sim" run "$work/composite.toml" -o "$work/run.h5" --threads "$threads")
        [ "$threads" = 1 ] && cmd=("${pin[@]}" "${cmd[@]}")
        run_timed "$work/log" "${cmd[@]}"
        line=$(grep 'particle-steps/s' "$work/log")
        particles=$(sed -n 's/.*: \([0-9]*\) particles, .*/\1/p' <<<"$line")
        sed -n 's/.*(\([0-9.]*\) M particle-steps\/s).*/\1/p' <<<"$line" >>"$work/engine"
        echo "$wall" >>"$work/walls"
        [ -n "$rss" ] && echo "$rss" >>"$work/rss"
        rm -f "$work/run.h5"
    done
    row "peptkit, $threads thread$([ "$threads" = 2 ] && echo s)" "$work/walls" \
        "$(median <"$work/engine")" "$work/rss"
done

# LIGGGHTS
lig=$(command -v liggghts || command -v lmp_serial || true)
notes=()
if [ -z "$lig" ]; then
    notes+=("LIGGGHTS not installed (apt-get install liggghts): peptkit timed alone.")
elif ! command -v h5dump >/dev/null; then
    notes+=("LIGGGHTS found but h5dump (hdf5-tools) is not: it is needed to hand it peptkit's beads.")
else
    # The drum, and the beads once grown (the snapshot at the end of a 0.02 s settling).
    "$sim" mesh "$work/composite.toml" -o "$work/drum.stl" --ascii >/dev/null 2>&1
    sed -e "s/^settle = .*/settle = 0.02/" -e "s/^duration = .*/duration = 0.00001/" \
        "$work/composite.toml" >"$work/grow.toml"
    "$sim" run "$work/grow.toml" -o "$work/grow.h5" -q
    h5dump -y -w 0 -m '%.17g' -o "$work/pos.txt" -d /particles/all/position/value "$work/grow.h5" >/dev/null
    h5dump -y -w 0 -m '%.17g' -o "$work/dia.txt" -d /particles/all/diameter "$work/grow.h5" >/dev/null
    h5dump -y -w 0 -o "$work/spc.txt" -d /particles/all/species "$work/grow.h5" >/dev/null
    # Positions mm -> m, diameters mm -> m; species 0 (large) -> type 1, 1 (small) -> type 2.
    awk -v n="$particles" -v rho=2500 '
        FNR == 1 { f++ }
        { gsub(/,/, " "); for (i = 1; i <= NF; i++) { if (f == 1) p[np++] = $i; else if (f == 2) d[nd++] = $i; else s[ns++] = $i } }
        END {
            if (np != 3 * n || nd != n || ns != n) { print "bench-dem: snapshot of " np / 3 " beads, expected " n > "/dev/stderr"; exit 1 }
            print "LIGGGHTS data file: the composite drum'"'"'s beads, grown, at rest (peptkit)\n"
            print n " atoms\n3 atom types\n"
            print "-0.07 0.07 xlo xhi\n-0.07 0.07 ylo yhi\n-0.016 0.016 zlo zhi\n\nAtoms\n"
            for (i = 0; i < n; i++)
                printf "%d %d %.9g %g %.9g %.9g %.9g\n", i + 1, s[i] + 1, d[i] / 1000, rho,
                    p[3 * i] / 1000, p[3 * i + 1] / 1000, p[3 * i + 2] / 1000
        }' "$work/pos.txt" "$work/dia.txt" "$work/spc.txt" >"$work/beads.data"
    # The contact law of composite.toml, per pair of types (1 large, 2 small, 3 wall).
    read -r tc e mu < <(awk -F'[ =#]+' '/^contact_time/ { t = $2 } /^restitution/ { e = $2 }
        /^friction/ { m = $2 } END { print (t == "" ? "-" : t), e, m }' "$work/composite.toml")
    if [ "$model" = hertz ]; then
        vars="-var contact tests/bench/liggghts/contact_hertz.in -var model hertz -var youngs $youngs"
        vars+=" -var poisson $poisson -var e $e -var mu $mu -var skin $(awk 'BEGIN { print 0.2 * 0.002 }')"
    else
    vars=$(awk -v tc="$tc" -v e="$e" -v mu="$mu" -v rho=2500 'BEGIN {
        pi = atan2(0, -1); ml = rho * pi / 6 * 0.004 ^ 3; ms = rho * pi / 6 * 0.0025 ^ 3
        k = (pi * pi + log(e) ^ 2) / tc ^ 2; g = -2 * log(e) / tc
        split("11 12 13 22 23", pair, " ")
        meff["11"] = ml / 2; meff["12"] = ml * ms / (ml + ms); meff["13"] = ml
        meff["22"] = ms / 2; meff["23"] = ms
        for (i = 1; i <= 5; i++) {
            q = pair[i]; printf "-var kn%s %.9g -var kt%s %.9g ", q, meff[q] * k, q, meff[q] * k * 2 / 7 }
        printf "-var gn %.9g -var gt %.9g -var mu %s -var skin %.9g", g, g * 2 / 7, mu, 0.2 * 0.002
        printf " -var contact tests/bench/liggghts/contact_hooke.in -var model hooke/stiffness" }')
    fi
    # shellcheck disable=SC2206
    largs=(-in tests/bench/liggghts/drum.in -log none -echo none -screen "$work/screen"
        -var data "$work/beads.data" -var stl "$work/drum.stl" $vars -var dt 1e-5
        -var settle_steps "$settle_steps" -var rotate_steps "$rotate_steps"
        -var period "$(awk 'BEGIN { print 2 * atan2(0, -1) / 1.5707963 }')"
        -var dump_every 5000 -var thermo_every 500 -var dump "$work/snap*.liggghts")
    mpi=()
    launcher=$(command -v mpirun || command -v mpiexec || command -v mpirun.openmpi || true)
    if [ -n "$launcher" ]; then
        mpi=("$launcher" -np 2)
        [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
    else
        notes+=("mpirun not found: LIGGGHTS on 1 process only.")
    fi
    for np in 1 2; do
        [ "$np" = 2 ] && [ ${#mpi[@]} -eq 0 ] && continue
        : >"$work/walls" && : >"$work/rss" && : >"$work/engine"
        for ((r = 1; r <= runs; r++)); do
            if [ "$np" = 1 ]; then cmd=("${pin[@]}" "$lig" "${largs[@]}"); else cmd=("${mpi[@]}" "$lig" "${largs[@]}"); fi
            run_timed "$work/log" "${cmd[@]}" || { cat "$work/log" "$work/screen" >&2; exit 1; }
            grep -q 'ERROR' "$work/screen" && { grep 'ERROR' "$work/screen" >&2; exit 1; }
            # "Loop time of T on P procs for S steps with N atoms", once per run command.
            awk '/^Loop time of/ { printf "%s%.2f", (k++ ? " / " : ""), $9 * $12 / $4 / 1e6 } END { print "" }' \
                "$work/screen" >>"$work/engine"
            echo "$wall" >>"$work/walls"
            [ -n "$rss" ] && echo "$rss" >>"$work/rss"
            rm -f "$work"/snap*.liggghts
        done
        # rss of mpirun is that of the largest process.
        row "LIGGGHTS 3.8 ($([ "$model" = hertz ] && echo hertz || echo hooke/stiffness)), $np process$([ "$np" = 2 ] && echo es)" "$work/walls" \
            "$(sort "$work/engine" | sed -n "$(((runs + 1) / 2))p")" "$work/rss"
    done
fi

echo "composite drum, $model contact model: $particles beads, $steps steps ($settle s settling, $duration s turning), $runs runs each, median"
echo "load before: $load_before"
echo
echo "| case | wall time (s) | M particle-steps/s | engine's own (M/s) | max RSS (MiB) | time / peptkit 1 thread |"
echo "|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
for n in "${notes[@]}"; do echo; echo "$n"; done
echo
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
