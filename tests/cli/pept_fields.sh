#!/usr/bin/env bash
# End-to-end test of pept-fields. A tracer moving uniformly on a 40 mm circle (data-samples/
# track_circle.csv: 0.2513 mm/ms): the occupancy is on the ring only, sums to one, and the
# speed on the ring is the tracer's; the .xdmf and the figures come beside the file. A tiny
# simulation's tracers and snapshots go through the same program; compare gives zero against
# itself. Bad inputs (cell 0, inverted bounds, a grid too large, an unknown file, an empty
# track, tracers and snapshots at once) give a clear error and no output. A recording four
# times as long takes no more memory (the paths binned as they are read). The typed options
# (--origin X,Y,Z, --rotate items, --type-names) are checked and act; a signal while the
# figures are drawn ends the run with 128 + its number and leaves none of the outputs.
#   tests/cli/pept_fields.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/pept-fields
sim=$1/sim-tracer
src=$2
source "$src/tests/support/cli_checks.sh"
py=/usr/bin/python3
have_h5py=0
$py -c "import h5py, numpy" 2>/dev/null && have_h5py=1

mkdir "$w/png"
"$bin" "$src/data-samples/track_circle.csv" -o "$w/circle.h5" --cell 2 --png "$w/png" \
    >"$w/out" 2>"$w/log"
rc=$?
[ $rc -eq 0 ] && pass "circle track (exit 0)" || fail "circle track: exit $rc: $(head -c 400 "$w/log")"
[ -s "$w/circle.xdmf" ] && pass ".xdmf beside the file" || fail "no .xdmf"
grep -q 'circle.h5:/xdmf/occupancy' "$w/circle.xdmf" && pass ".xdmf names the HDF5 datasets" ||
    fail ".xdmf: $(head -c 300 "$w/circle.xdmf")"
for f in occupancy_xy velocity_xy occupancy_zy profile_occupancy_x; do
    [ -s "$w/png/$f.png" ] && [ -s "$w/png/$f.provenance.txt" ] && pass "figure $f" ||
        fail "figure $f missing"
done
grep -q "2001 locations" "$w/log" && pass "summary names the locations" || fail "summary: $(cat "$w/log")"

if [ $have_h5py -eq 1 ]; then
    $py - "$w/circle.h5" <<'P' && pass "ring occupancy, sum 1, speed 0.2513 mm/ms" || fail "circle fields"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
o = f["/fields/occupancy"][:]
sp = f["/fields/speed"][:]
origin = f["/grid"].attrs["origin"]; h = f["/grid"].attrs["spacing"]; shape = f["/grid"].attrs["shape"]
assert tuple(o.shape) == tuple(shape), (o.shape, shape)
assert abs(o.sum() + f["/fields"].attrs["outside_fraction"] - 1) < 1e-12, o.sum()
# Cell centres: every occupied cell lies on the ring (its centre within a cell diagonal of r = 40).
x = origin[0] + (np.arange(shape[0]) + 0.5) * h[0]
y = origin[1] + (np.arange(shape[1]) + 0.5) * h[1]
r = np.hypot(x[:, None], y[None, :])
occ = o.sum(axis=2)
assert (occ[np.abs(r - 40) > 1.5 * h[0]] == 0).all(), "occupancy off the ring"
assert (occ[np.abs(r - 40) < 0.5] > 0).all(), "a ring cell without occupancy"
# Uniform along the ring: equal time per unit of arc, so the 8 octants hold 1/8 each.
ang = np.arctan2(y[None, :], x[:, None]) % (2 * np.pi)
octant = (ang // (np.pi / 4)).astype(int)
shares = np.array([occ[octant == k].sum() for k in range(8)]) / occ.sum()
assert np.abs(shares - 1 / 8).max() < 0.01, shares
v = sp[np.isfinite(sp)]
assert v.size > 50 and np.abs(v - 2 * np.pi * 40 / 1000).max() < 0.003, (v.min(), v.max())
# Projections and profiles exist with their axes.
assert f["/projections/xy/occupancy"].shape == (shape[0], shape[1])
assert f["/projections/zy/occupancy"].shape == (shape[2], shape[1])
assert f["/profiles/z/occupancy"].shape == (shape[2],)
P
else
    echo "skip the field values: python3 with h5py and numpy not found"
fi

# Compare: a file against itself gives zero differences and a correlation of 1.
"$bin" compare "$w/circle.h5" "$w/circle.h5" -o "$w/diff.h5" >"$w/cmp" 2>"$w/log" &&
    pass "compare (exit 0)" || fail "compare: $(head -c 300 "$w/log")"
awk '$1 == "fields/occupancy" { ok = ($3 == 0 && $4 == 0 && $5 == 1) } END { exit !ok }' "$w/cmp" &&
    pass "compare: a file against itself: L1 = L2 = 0, r = 1" || fail "compare: $(grep occupancy "$w/cmp" | head -2)"
[ -s "$w/diff.h5" ] && [ -s "$w/diff.xdmf" ] && pass "compare -o writes the differences and their .xdmf" ||
    fail "no DIFF.h5 or no .xdmf beside it"

# A tiny simulation: its tracers (species and velocities from the file) and its snapshots.
"$sim" run "$src/data-samples/scenarios/tiny.toml" -o "$w/sim.h5" --duration 0.2 --threads 1 -q \
    2>"$w/log" || fail "sim-tracer run: $(head -c 300 "$w/log")"
"$bin" "$w/sim.h5" -o "$w/t.h5" --cell 2 2>"$w/log" && grep -q "velocities from the file" "$w/log" &&
    pass "simulated tracers, velocities from the file" || fail "simulated tracers: $(cat "$w/log")"
"$bin" --snapshots "$w/sim.h5" -o "$w/s.h5" --cell 2 2>"$w/log" && grep -q "frames of 9[0-9] particles" "$w/log" &&
    pass "snapshots of the bed" || fail "snapshots: $(cat "$w/log")"
if [ $have_h5py -eq 1 ]; then
    $py - "$w/s.h5" <<'P' && pass "snapshot occupancy sums to one, weight solid_volume" || fail "snapshot fields"
import sys, h5py
f = h5py.File(sys.argv[1], "r")
assert f["/fields"].attrs["weight"] == "solid_volume", f["/fields"].attrs["weight"]
s = f["/fields/occupancy"][:].sum() + f["/fields"].attrs["outside_fraction"]
assert abs(s - 1) < 1e-9, s
P
fi
"$bin" compare "$w/s.h5" "$w/t.h5" >"$w/cmp" 2>"$w/log" && grep -q "^fields/occupancy " "$w/cmp" &&
    pass "compare the tracer with the snapshots" || fail "compare t/s: $(head -c 300 "$w/log")"

# Bad inputs: an error naming the problem, a non-zero exit, and no output.
# expect_error NAME PATTERN ARGS...: the run fails, its message matches, and out.h5 is absent.
expect_error() {
    local name=$1 pattern=$2
    shift 2
    rm -f "$w/out.h5" "$w/out.xdmf"
    "$bin" "$@" >"$w/eout" 2>"$w/elog"
    local rc=$?
    if [ $rc -ne 0 ] && grep -qi -- "$pattern" "$w/elog" && [ ! -e "$w/out.h5" ] && [ ! -e "$w/out.xdmf" ]; then
        pass "$name: refused ($(head -c 120 "$w/elog" | tr '\n' ' '))"
    else
        fail "$name: exit $rc, $(head -c 300 "$w/elog")"
    fi
}
c=$src/data-samples/track_circle.csv
expect_error "cell 0" "cell" "$c" -o "$w/out.h5" --cell 0
expect_error "inverted bounds" "bounds" "$c" -o "$w/out.h5" --bounds 10:-10,0:1,0:1
expect_error "a grid too large" "cells" "$c" -o "$w/out.h5" --cell 0.001 --bounds -500:500,-500:500,-500:500
expect_error "unknown species file" "nothere.csv" --species small="$w/nothere.csv" -o "$w/out.h5"
printf 't,x,y,z\n' >"$w/empty.csv"
expect_error "empty track" "empty.csv" "$w/empty.csv" -o "$w/out.h5"
expect_error "tracers and snapshots" "snapshots" "$c" --snapshots "$w/sim.h5" -o "$w/out.h5"
expect_error "no output named" "-o" "$c"
expect_error "compare a missing file" "nothere" compare "$w/nothere.h5" "$w/circle.h5"

# --- typed options: --origin (three numbers), --rotate (checked item by item), --type-names -----
# expect_usage NAME TEXT ARGS...: a command-line mistake: exit 2, the message has TEXT.
expect_usage() {
    local name=$1 text=$2
    shift 2
    rm -f "$w/out.h5" "$w/out.xdmf"
    "$bin" "$@" >"$w/eout" 2>"$w/elog"
    local rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$text" "$w/elog" && [ ! -e "$w/out.h5" ]; then
        pass "$name: exit 2 ($(head -1 "$w/elog" | head -c 150))"
    else
        fail "$name: exit $rc, $(head -c 300 "$w/elog")"
    fi
}
expect_usage "--origin of two numbers" "--origin" "$c" -o "$w/out.h5" --origin 1,2
expect_usage "--origin not a number" "--origin: 'x' is not a number" "$c" -o "$w/out.h5" --origin 1,2,x
expect_usage "--rotate, an unknown axis" "'q:5': unknown axis" "$c" -o "$w/out.h5" --rotate x:90,q:5
expect_usage "--rotate without an angle" "rotation 'z': expected AXIS:DEGREES" "$c" -o "$w/out.h5" --rotate z
expect_usage "--cell 0" "--cell: must be > 0" "$c" -o "$w/out.h5" --cell 0
# The circle lies in z = 0: --origin 0,0,100 moves it to z = -100 (the grid's origin with it),
# --rotate x:90 turns its plane from x-y to x-z (y becomes z), both recorded as given.
grid_of() { sed -n 's/.*: grid \(.*\) cells of .* from (\(.*\)) mm$/\1 | \2/p' "$w/log"; }
"$bin" "$c" -o "$w/moved.h5" --cell 2 --origin 0,0,100 2>"$w/log" &&
    grid_of | grep -qE '^40 x 40 x 1 \| -40, -40, -101$' &&
    pass "--origin 0,0,100: the grid at z = -101 mm ($(grid_of))" || fail "--origin: $(cat "$w/log")"
"$bin" "$c" -o "$w/turned.h5" --cell 2 --rotate x:90 --origin 0,0,0 2>"$w/log" &&
    grid_of | grep -qE '^40 x 1 x 40 ' &&
    pass "--rotate x:90: the circle in the x-z plane ($(grid_of))" || fail "--rotate: $(cat "$w/log")"
h5dump -a /fields/occupancy/provenance "$w/turned.h5" >"$w/prov" 2>&1
grep -q "origin: 0,0,0" "$w/prov" && grep -q "rotate: x:90" "$w/prov" &&
    pass "--origin and --rotate recorded as given" || fail "provenance: $(head -c 400 "$w/prov")"
"$bin" --snapshots "$src/tests/data/liggghts/fall.dump" --dump-timestep 1e-5 \
    --type-names large,small -o "$w/lig.h5" -q 2>"$w/log" &&
    h5ls -r "$w/lig.h5" >"$w/ls" && grep -q "^/fields/species/large " "$w/ls" &&
    grep -q "^/fields/species/small " "$w/ls" &&
    pass "--type-names large,small: the LIGGGHTS types named" || fail "--type-names: $(cat "$w/log")"

# Memory bounded whatever the recording's length: locations files of 0.5 and 2 million
# locations (a tracer circling 60 mm drums at 1 kHz) are binned as they are read, so the
# larger one's peak resident memory is within 25 MB of the smaller one's, where holding the
# paths whole would add some 85 MB (56 bytes a location). The sanitizers' quarantine of freed
# memory is kept small for the comparison.
if [ $have_h5py -eq 1 ] && [ -x /usr/bin/time ]; then
    for n in 500000 2000000; do
        $py - "$w/long$n.h5" "$n" <<'P'
import sys, h5py, numpy as np
n = int(sys.argv[2]); t = np.arange(n, dtype=np.float64); a = 2 * np.pi * t / 4000.0
r = 40 + 15 * np.sin(t / 7000.0)
with h5py.File(sys.argv[1], "w") as f:
    d = f.create_dataset("locations", data=np.stack(
        [t, r * np.cos(a), r * np.sin(a), 10 + 5 * np.sin(t / 3000.0), np.full(n, 0.5)], axis=1))
    d.attrs["columns"] = "t,x,y,z,error"
P
        ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=1" /usr/bin/time -f "%M" \
            -o "$w/long$n.kb" "$bin" "$w/long$n.h5" -o "$w/long$n.fields.h5" --cell 4 \
            --threads 1 --hold-mb 0 -q 2>"$w/long$n.log" || fail "long recording $n: $(head -c 300 "$w/long$n.log")"
    done
    small=$(tail -1 "$w/long500000.kb") large=$(tail -1 "$w/long2000000.kb")
    [ $((large - small)) -lt 25600 ] &&
        pass "memory bounded: peak $((small / 1024)) MB for 0.5 M locations, $((large / 1024)) MB for 2 M" ||
        fail "memory grows with the recording: peak $((small / 1024)) MB for 0.5 M locations, $((large / 1024)) MB for 2 M"
fi

# --- a signal while the figures are drawn: exit 128 + N, none of the outputs -------------------
# The signal goes once the first figure is complete; the others take far longer to draw than the
# signal takes to arrive. interrupted NAME SIGNAL CODE COMMAND...: outputs in $w/sig.
interrupted() {
    local name=$1 sig=$2 code=$3
    shift 3
    rm -rf "$w/sig" && mkdir "$w/sig"
    "$@" >"$w/slog" 2>&1 &
    local pid=$! n=0 list
    # Globs only, no process: the poll must be quick (staged figures too).
    shopt -s nullglob
    for _ in $(seq 6000); do
        list=("$w"/sig/*/*.png "$w"/sig/*/.peptkit-stage-*/*.png)
        n=${#list[@]}
        [ "$n" -ge 1 ] && break
        sleep 0.005
    done
    shopt -u nullglob
    kill -"$sig" $pid
    wait $pid
    local rc=$?
    local left
    left=$(find "$w/sig" -mindepth 1 -printf '%P ')
    if [ "$n" -ge 1 ] && [ $rc -eq "$code" ] &&
       grep -q "interrupted by SIG$sig; no output written" "$w/slog" && [ -z "$left" ]; then
        pass "$name: SIG$sig while drawing: exit $code, nothing left"
    else
        fail "$name: SIG$sig while drawing: exit $rc after $n figures, left: $left; $(head -c 300 "$w/slog")"
    fi
}
interrupted "fields" INT 130 "$bin" "$c" -o "$w/sig/f.h5" --cell 2 --png "$w/sig/png"
interrupted "fields" TERM 143 "$bin" "$c" -o "$w/sig/f.h5" --cell 2 --png "$w/sig/png"
interrupted "compare" INT 130 "$bin" compare "$w/circle.h5" "$w/circle.h5" -o "$w/sig/d.h5" \
    --png "$w/sig/dpng"
finish
