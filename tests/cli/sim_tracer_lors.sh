#!/usr/bin/env bash
# End-to-end tests of `sim-tracer lors`: file layouts, the truth beside the LORs, pept-locate on
# the result, determinism, flags, and every kind of bad input (clear message, non-zero exit, no
# output left behind).
#   tests/cli/sim_tracer_lors.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/sim-tracer
locate=$1/pept-locate
source "$2/tests/support/cli_checks.sh"
py=/usr/bin/python3

# check_error CODE NAME EXPECTED_TEXT ARGS... : `lors ARGS` exits CODE, its message contains the
# text, no output (nor its truth, nor a temporary file) is left.
check_error() {
    local code=$1 name=$2 text=$3
    shift 3
    rm -f "$w"/out.*
    "$bin" lors "$@" -o "$w/out.csv" --quiet >"$w/log" 2>&1
    local rc=$?
    if [ $rc -ne "$code" ]; then
        fail "$name: exit $rc, not $code: $(head -c 300 "$w/log")"; return
    fi
    if ! grep -qF -- "$text" "$w/log"; then
        fail "$name: message lacks '$text': $(head -c 300 "$w/log")"; return
    fi
    if ls "$w"/out.* >/dev/null 2>&1; then fail "$name: output left behind: $(ls "$w")"; return; fi
    pass "$name (exit $code)"
}
# An error in an input, an output or a parameter: exit 1. A usage error: exit 2.
expect_error() { check_error 1 "$@"; }
expect_usage() { check_error 2 "$@"; }

# --- tracks ---------------------------------------------------------------------------------
# A circle of radius 40 mm at one revolution per second (ms, mm), 1 s, and the contract's track.
$py - "$w" <<'P'
import sys, numpy as np
d = sys.argv[1]
t = np.arange(0, 1000.05, 0.1)
ph = 2 * np.pi * t / 1000
np.savetxt(f"{d}/circle.csv", np.column_stack([t, 40 * np.cos(ph), 40 * np.sin(ph), 0 * t]),
           delimiter=",", header="t,x,y,z", comments="")
t = np.arange(0, 500, 1.0)
np.savetxt(f"{d}/track.csv", np.column_stack([t, 30 * np.cos(t / 100), 30 * np.sin(t / 100), 0 * t]),
           delimiter=",", header="t,x,y,z", comments="")
P

# --- help and version: exit 0 ---------------------------------------------------------------
"$bin" --help >"$w/log" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q "lors" "$w/log" && pass "--help (exit 0)" || fail "--help: exit $rc"
"$bin" --version >"$w/log" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q "sim-tracer (peptkit)" "$w/log" && pass "--version (exit 0)" || fail "--version: exit $rc"
"$bin" lors --help >"$w/log" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q -- "--activity" "$w/log" && grep -q -- "--no-blur" "$w/log" &&
    pass "lors --help lists the flags (exit 0)" || fail "lors --help: exit $rc"

# --- CSV output with its truth --------------------------------------------------------------
"$bin" lors "$w/track.csv" -o "$w/syn.csv" --activity 10 --seed 1 \
    --medium cylinder:radius=30,length=200,material=water,axis=y >"$w/log" 2>&1 ||
    fail "CSV run: $(cat "$w/log")"
grep -q "LORs over 0.499 s" "$w/log" && pass "summary line" || fail "summary: $(cat "$w/log")"
$py - "$w/syn.csv" "$w/syn.truth.csv" <<'P' && pass "CSV LORs on the heads, in time order, truth row per LOR" || fail "CSV layout"
import sys, numpy as np
lines = open(sys.argv[1]).readline().strip()
assert lines == "t,x1,y1,z1,x2,y2,z2", lines
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
assert d.shape[1] == 7 and len(d) > 10000, d.shape
assert np.all(np.diff(d[:, 0]) >= 0)
assert np.all(d[:, 3] == -10) and np.all(d[:, 6] == 610)
for c in (1, 4): assert d[:, c].min() >= 0 and d[:, c].max() <= 380
for c in (2, 5): assert d[:, c].min() >= 0 and d[:, c].max() <= 510
tr = np.genfromtxt(sys.argv[2], delimiter=",", comments="#", names=True)
assert len(tr) == len(d), (len(tr), len(d))
assert np.array_equal(tr["t"], d[:, 0])
k = tr["kind"].astype(int)
assert set(np.unique(k)) == {0, 1, 2}
assert np.all(np.isnan(tr["annihilation_x"][k == 2])) and np.all(tr["tracer"][k == 2] == -1)
t = k == 0
# The tracer position of the trues is the track (placed at the FOV centre 190, 255, 300).
tt = tr["t"][t]
assert np.abs(tr["tracer_x"][t] - (190 + 30 * np.cos(tt / 100))).max() < 0.02
assert np.abs(tr["tracer_z"][t] - 300).max() < 1e-9
assert np.abs(tr["annihilation_x"][t] - tr["tracer_x"][t]).max() < 10
frac = t.mean()
# (The scattered candidates are simulated at the trues' decay rate, count_rates.hpp: about 0.58
# of the trues with the built-in scatter term, until a scatter medium thins them.)
assert 0.5 < frac < 0.85, frac
P

# --- HDF5 output: /lors and /truth in one file ----------------------------------------------
"$bin" lors "$w/circle.csv" -o "$w/c.h5" --activity 10 --seed 1 --quiet >"$w/log" 2>&1 ||
    fail "HDF5 run: $(cat "$w/log")"
[ -s "$w/log" ] && fail "--quiet printed: $(cat "$w/log")" || pass "--quiet prints nothing"
[ -e "$w/c.truth.csv" ] && fail "HDF5 output wrote a CSV truth" || pass "HDF5 keeps its truth inside"
$py - "$w/c.h5" <<'P' && pass "HDF5 /lors (N,7) with columns and units, /truth datasets" || fail "HDF5 layout"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
l = f["lors"]
a = lambda o, k: o.attrs[k].decode() if isinstance(o.attrs[k], bytes) else str(o.attrs[k])
assert l.ndim == 2 and l.shape[1] == 7 and l.shape[0] > 30000
assert a(l, "columns") == "t,x1,y1,z1,x2,y2,z2" and a(l, "units") == "ms,mm,mm,mm,mm,mm,mm"
n = l.shape[0]
assert f["truth/kind"].shape == (n,) and f["truth/tracer"].shape == (n,)
assert f["truth/annihilation"].shape == (n, 3) and f["truth/tracer_position"].shape == (n, 3)
assert "provenance" in f["truth"].attrs and "ADAC Forte" in a(f["truth"], "provenance")
P

# --- through pept-locate: the accuracy of docs/scanner-model.md -----------------------------
"$locate" "$w/c.h5" -o "$w/loc.csv" --quiet >"$w/log" 2>&1 || fail "pept-locate: $(cat "$w/log")"
"$bin" score "$w/loc.csv" "$w/circle.csv" >"$w/score" 2>&1 || fail "score: $(cat "$w/score")"
rms=$(sed -n 's/.*rms_mm=\([0-9.]*\).*/\1/p' "$w/score")
awk -v r="$rms" 'BEGIN { exit !(r > 0 && r < 1.2) }' && pass "circle at 10 MBq: RMS $rms mm < 1.2 mm" ||
    fail "circle RMS: $(cat "$w/score")"
"$bin" lors "$w/circle.csv" -o "$w/b.h5" --activity 10 --seed 1 --blur-fwhm 72 --quiet &&
    "$locate" "$w/b.h5" -o "$w/locb.csv" --quiet &&
    rmsb=$("$bin" score "$w/locb.csv" "$w/circle.csv" | sed -n 's/.*rms_mm=\([0-9.]*\).*/\1/p')
awk -v r="${rmsb:-0}" 'BEGIN { exit !(r > 4) }' && pass "tenfold blur: RMS $rmsb mm > 4 mm" ||
    fail "tenfold blur RMS ${rmsb:-?}"

# --- determinism ----------------------------------------------------------------------------
"$bin" lors "$w/track.csv" -o "$w/r1.csv" --seed 9 --threads 1 --quiet &&
    "$bin" lors "$w/track.csv" -o "$w/r2.csv" --seed 9 --threads 2 --quiet &&
    cmp -s "$w/r1.csv" "$w/r2.csv" && cmp -s "$w/r1.truth.csv" "$w/r2.truth.csv" &&
    pass "same seed, 1 and 2 threads: identical files" || fail "same seed differs"
"$bin" lors "$w/track.csv" -o "$w/r3.csv" --seed 10 --quiet &&
    ! cmp -s "$w/r1.csv" "$w/r3.csv" && pass "another seed, another file" || fail "seed ignored"

# --- flags ----------------------------------------------------------------------------------
"$bin" lors "$w/circle.csv" -o "$w/d.csv" --duration 0.2 --no-scatter --no-randoms --quiet &&
    $py - "$w/d.csv" "$w/d.truth.csv" <<'P' && pass "--duration 0.2 and --no-scatter --no-randoms" || fail "--duration / switches"
import sys, numpy as np
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
assert d[:, 0].max() < 200 and len(d) > 5000
k = np.genfromtxt(sys.argv[2], delimiter=",", comments="#", names=True)["kind"]
assert np.all(k == 0)
P
# --isotope: the positron spectrum of each (per-axis r.m.s. offset of the annihilation points
# from the tracer: F-18 0.38 mm, Ga-68 1.87 mm), named in --print-scanner and the provenance.
for iso in F-18 ga68; do
    "$bin" lors "$w/track.csv" -o "$w/iso_$iso.csv" --isotope "$iso" --duration 0.2 --no-scatter \
        --no-randoms --print-scanner --quiet 2>"$w/iso_$iso.log" || fail "--isotope $iso: $(cat "$w/iso_$iso.log")"
done
grep -q "^isotope: Ga-68 (half-life 67.71 min, E_max 1.8991 MeV" "$w/iso_ga68.log" &&
    grep -q "^isotope: Ga-68" "$w/iso_ga68.provenance.txt" && grep -q "^isotope: F-18" "$w/iso_F-18.provenance.txt" &&
    $py - "$w/iso_F-18.truth.csv" "$w/iso_ga68.truth.csv" <<'P' && pass "--isotope F-18 / ga68: spectra and provenance" || fail "--isotope"
import sys, numpy as np
def rms(path):
    d = np.genfromtxt(path, delimiter=",", comments="#", names=True)
    off = np.column_stack([d["annihilation_" + c] - d["tracer_" + c] for c in "xyz"])
    return np.sqrt(np.mean(off ** 2)), len(d)
f, nf = rms(sys.argv[1])
g, ng = rms(sys.argv[2])
assert nf > 5000 and ng > 5000, (nf, ng)
assert abs(f - 0.377) < 0.02 and abs(g - 1.873) < 0.08, (f, g)
P
expect_error "unknown isotope" "unknown isotope 'Tc-99m' (known: F-18, Ga-68, Cu-64)" "$w/track.csv" --isotope Tc-99m
"$bin" lors "$w/circle.csv" -o "$w/p.csv" --scanner plates --area 600x600 --separation 900 \
    --offset 10,-20,30 --rotate y:90 --duration 0.1 --quiet &&
    $py - "$w/p.truth.csv" "$w/p.csv" <<'P' && pass "plates scanner with placement" || fail "plates / placement"
import sys, numpy as np
tr = np.genfromtxt(sys.argv[1], delimiter=",", comments="#", names=True)
d = np.loadtxt(sys.argv[2], delimiter=",", skiprows=1, ndmin=2)
assert np.all(d[:, 3] == -10) and np.all(d[:, 6] == 910) and d[:, 1].max() > 500
t = tr["kind"] == 0
ph = 2 * np.pi * tr["t"][t] / 1000
# Rotated 90 deg about y: (x, y, z) -> (z, y, -x); then centre (300, 300, 450) + offset.
assert np.abs(tr["tracer_x"][t] - 310).max() < 1e-6
assert np.abs(tr["tracer_z"][t] - (480 - 40 * np.cos(ph))).max() < 0.02
P
"$bin" lors "$w/circle.csv" -o "$w/cyl.csv" --scanner cylinder --radius 400 --length 200 \
    --duration 0.1 --quiet && pass "cylinder scanner" || fail "cylinder scanner"

# --- H5MD track input -----------------------------------------------------------------------
$py - "$w/sim.h5" <<'P'
import sys, h5py, numpy as np
t = np.arange(0, 200.0, 0.5)
pos = np.zeros((len(t), 2, 3)); pos[:, 0, 0] = -50; pos[:, 1, 0] = 50 + 0.01 * t
with h5py.File(sys.argv[1], "w") as f:
    f.create_group("h5md").attrs["version"] = [1, 1]
    v = f.create_dataset("particles/tracers/position/value", data=pos); v.attrs["unit"] = "mm"
    tt = f.create_dataset("particles/tracers/position/time", data=t); tt.attrs["unit"] = "ms"
P
"$bin" lors "$w/sim.h5" -o "$w/h.csv" --quiet && $py - "$w/h.truth.csv" <<'P' && pass "H5MD track: both tracers" || fail "H5MD input"
import sys, numpy as np
tr = np.genfromtxt(sys.argv[1], delimiter=",", comments="#", names=True)
k = tr["tracer"][tr["kind"] == 0]
assert set(np.unique(k)) == {0, 1}, np.unique(k)
P
"$bin" lors "$w/sim.h5" -o "$w/h1.csv" --tracer 1 --quiet && $py - "$w/h1.truth.csv" <<'P' && pass "H5MD --tracer 1" || fail "H5MD --tracer"
import sys, numpy as np
tr = np.genfromtxt(sys.argv[1], delimiter=",", comments="#", names=True)
t = tr["kind"] == 0
assert np.all(tr["tracer"][t] == 0) and tr["tracer_x"][t].min() > 239
P
"$bin" lors "$w/sim.h5" -o "$w/h10.csv" --tracer 1,0 --quiet && $py - "$w/h10.truth.csv" <<'P' &&
import sys, numpy as np
tr = np.genfromtxt(sys.argv[1], delimiter=",", comments="#", names=True)
t = tr["kind"] == 0
# In the order asked for: the file's tracer 1 (x = 50 mm and on: scanner x > 239) is tracer 0.
a, b = t & (tr["tracer"] == 0), t & (tr["tracer"] == 1)
assert a.sum() > 0 and b.sum() > 0
assert tr["tracer_x"][a].min() > 239 and np.abs(tr["tracer_x"][b] - 140).max() < 1e-6
P
    pass "H5MD --tracer 1,0: both, in that order" || fail "H5MD --tracer 1,0"

# --- a LIGGGHTS dump (written by LIGGGHTS: tests/data/liggghts/fall.in): one particle's track --
dump=$2/tests/data/liggghts/fall.dump
"$bin" lors "$dump" --tracer 2 --dump-timestep 1e-5 -o "$w/lig.csv" --quiet >"$w/log" 2>&1 &&
    $py - "$w/lig.truth.csv" <<'P' && pass "LIGGGHTS dump --tracer 2 --dump-timestep 1e-5: bead 2 in free fall" || fail "LIGGGHTS dump input: $(cat "$w/log")"
import sys, numpy as np
tr = np.genfromtxt(sys.argv[1], delimiter=",", comments="#", names=True)
t = tr["kind"] == 0
tt = tr["t"][t]
assert t.sum() > 100 and tt.min() >= 0 and tt.max() <= 50, (t.sum(), tt.min(), tt.max())
# x = x0 + 0.2 t (mm, ms); z = z0 + 0.5 t - 9.81e-3 t^2 / 2, linear between the 5 ms frames.
x = tr["tracer_x"][t] - 0.2 * tt
z = tr["tracer_z"][t] - (0.5 * tt - 0.5 * 9.81e-3 * tt**2)
assert np.ptp(x) < 1e-3 and np.ptp(z) < 0.05, (np.ptp(x), np.ptp(z))
P
expect_error "a dump without --dump-timestep" "the frames give steps, not times" "$dump" --tracer 2
expect_error "a dump without --tracer" "needs the id of the particle to follow" "$dump" --dump-timestep 1e-5
expect_usage "a dump with two --tracer ids" "a LIGGGHTS dump gives one particle, by its id" "$dump" \
    --tracer 1,2 --dump-timestep 1e-5
expect_error "a dump without the particle" "no frame of the dump (11 frames) holds the particle of id 9" "$dump" --tracer 9 --dump-timestep 1e-5
expect_usage "a negative timestep" "--dump-timestep: must be > 0" "$dump" --tracer 2 --dump-timestep -1

# --- bad input ------------------------------------------------------------------------------
printf 't,x,y,z\n0,1,2,3\n1,2,abc,4\n' >"$w/badnum.csv"
expect_error "bad number names file and line" "badnum.csv:3: column 3: 'abc' is not a number" "$w/badnum.csv"
printf 't,x,y,z\n0,1,2,3\n5,2,3,4\n4,2,3,4\n' >"$w/back.csv"
expect_error "time going backwards names the line" "back.csv:4: time goes backwards" "$w/back.csv"
printf '0,1,2,3\n1,2,3,4\n' >"$w/nohead.csv"
expect_error "missing header" "nohead.csv:1: expected a header line naming the columns t,x,y,z" "$w/nohead.csv"
printf 't,x,y,z\n0,1,2\n' >"$w/short.csv"
expect_error "wrong column count" "short.csv:2: expected 4 columns" "$w/short.csv"
printf 't,x,y,z\n0,1,2,3\n' >"$w/one.csv"
expect_error "one sample" "one.csv: the track has 1 sample(s)" "$w/one.csv"
expect_usage "activity 0" "sim-tracer lors: error: --activity: must be > 0, got 0" "$w/track.csv" --activity 0
expect_usage "negative activity" "--activity: must be > 0, got -2" "$w/track.csv" --activity -2
expect_error "activity beyond the sanity bound" "the sanity bound of the count-rate model" "$w/track.csv" --activity 1001
expect_error "unknown scanner" "unknown scanner 'hrrt' (known: forte, plates, cylinder)" "$w/track.csv" --scanner hrrt
expect_error "Forte separation range" "head separation must be 250-800 mm" "$w/track.csv" --separation 900
expect_error "flag of another scanner" "the radius does not apply to scanner forte" "$w/track.csv" --radius 300
expect_error "HDF5 track that is not H5MD" "not an H5MD track: no /particles/tracers/position/value" "$w/c.h5"
expect_usage "bad rotation" "--rotate: rotation 'x90': expected AXIS:DEGREES" "$w/track.csv" --rotate x90
expect_usage "unknown rotation axis" "--rotate: rotation 'q:90': unknown axis 'q'" "$w/track.csv" --rotate q:90
expect_usage "bad second rotation" "--rotate: rotation 'z:ten': expected AXIS:DEGREES" "$w/track.csv" --rotate y:90,z:ten
expect_usage "missing track file" "does not exist" "$w/nothing.csv"
rm -f "$w"/o.*
"$bin" lors "$w/track.csv" -o "$w/o.dat" --quiet >"$w/log" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "must end in .csv, .txt, .h5 or .hdf5" "$w/log" && ! ls "$w"/o.* >/dev/null 2>&1 &&
    pass "bad output name (exit 1)" || fail "bad output name: exit $rc $(cat "$w/log")"
"$bin" run x.toml >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "sim-tracer run: error: SCENARIO: File does not exist: x.toml" "$w/log" &&
    pass "run with a missing scenario (exit 2)" || fail "run without its scenario: exit $rc $(cat "$w/log")"

# --- typed options: WxH, exactly three offsets, comma lists -----------------------------------
expect_usage "--area without a height" "--area: expected WIDTHxHEIGHT, two numbers joined by 'x' (e.g. 380x510), got '300x'" \
    "$w/track.csv" --scanner plates --area 300x
expect_usage "--area not numbers" "--area: expected WIDTHxHEIGHT" "$w/track.csv" --scanner plates --area wide
expect_error "--area on the Forte" "the area does not apply to scanner forte" "$w/track.csv" --area 300x400
expect_usage "--offset of two numbers" "--offset: At least 3 required but received 2" "$w/track.csv" --offset 1,2
expect_usage "--offset of four numbers" "--offset: At Most 3 required but received 4" "$w/track.csv" --offset 1,2,3,4
expect_usage "--offset not a number" "--offset: 'up' is not a number" "$w/track.csv" --offset 1,up,3
expect_usage "--duration 0" "--duration: must be > 0, got 0" "$w/track.csv" --duration 0
expect_usage "--chunk not a number" "--chunk: 'long' is not a number" "$w/track.csv" --chunk long
# --offset given as DX,DY,DZ or as three words places the track the same.
"$bin" lors "$w/track.csv" -o "$w/o1.csv" --offset=-5,2.5,7 --duration 0.05 --quiet &&
    "$bin" lors "$w/track.csv" -o "$w/o2.csv" --offset -5 2.5 7 --duration 0.05 --quiet &&
    "$bin" lors "$w/track.csv" -o "$w/o3.csv" --offset "-5, 2.5 , 7" --duration 0.05 --quiet &&
    cmp -s "$w/o1.truth.csv" "$w/o2.truth.csv" && cmp -s "$w/o1.truth.csv" "$w/o3.truth.csv" && $py - "$w/o1.truth.csv" <<'P' && pass "--offset=-5,2.5,7 = --offset -5 2.5 7 = --offset '-5, 2.5 , 7': the track shifted" || fail "--offset forms"
import sys, numpy as np
tr = np.genfromtxt(sys.argv[1], delimiter=",", comments="#", names=True)
t = tr["kind"] == 0
tt = tr["t"][t]
assert np.abs(tr["tracer_x"][t] - (185 + 30 * np.cos(tt / 100))).max() < 0.02
assert np.abs(tr["tracer_z"][t] - 307).max() < 1e-9
P

# --- usage errors and --threads: exit 2 ---------------------------------------------------------
expect_usage "unknown flag" "sim-tracer lors: error: The following argument was not expected: --bogus" "$w/track.csv" --bogus
expect_usage "usage error names --help" "Run 'sim-tracer lors --help'" "$w/track.csv" --bogus
"$bin" >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "sim-tracer: error: A subcommand is required" "$w/log" && pass "no subcommand: exit 2" ||
    fail "no subcommand: exit $rc $(cat "$w/log")"
"$bin" lors "$w/track.csv" >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- "--output is required" "$w/log" && pass "no -o: exit 2" || fail "no -o: exit $rc $(cat "$w/log")"
expect_usage "--threads < 0" "--threads: must be >= 0 (0: all cores), got -1" "$w/track.csv" --threads -1
expect_usage "--threads too many" "--threads: 1000000000 is too many: at most" "$w/track.csv" --threads 1000000000
"$bin" accuracy --threads 100000 >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- "sim-tracer accuracy: error: --threads: 100000 is too many" "$w/log" &&
    grep -q "never more than 1024" "$w/log" && pass "accuracy --threads 100000: exit 2" ||
    fail "accuracy --threads: exit $rc $(cat "$w/log")"

# --- accuracy: typed lists ----------------------------------------------------------------------
"$bin" accuracy --activities "1, 10" --speeds 1 --locations 20 --table "$w/acc.md" >"$w/acc.out" 2>"$w/log" &&
    head -c "$(wc -c <"$w/acc.out")" "$w/acc.md" | cmp -s - "$w/acc.out" &&
    grep -q "^<!-- provenance$" "$w/acc.md" && grep -q "^activities: 1,10 MBq$" "$w/acc.md" &&
    $py - "$w/acc.out" <<'P' && pass "accuracy --activities '1, 10': two rows, --table the same with its provenance" || fail "accuracy lists: $(cat "$w/log")"
import sys
rows = open(sys.argv[1]).read().splitlines()
assert rows[0].startswith("| activity (MBq) | speed (m/s) | LOR/s |") and rows[1] == "|---" * 14 + "|", rows
assert rows[0].endswith("| RMS x (mm) | RMS y (mm) | RMS z (mm) | bias x (mm) | bias y (mm) | bias z (mm) |"), rows[0]
cells = [r.split("|")[1:3] for r in rows[2:]]
assert [[c.strip() for c in r] for r in cells] == [["1", "1"], ["10", "1"]], cells
for r in rows[2:]:
    v = [float(c) for c in r.split("|")[1:-1]]
    rms, axes, bias = v[5], v[8:11], v[11:14]
    assert 0 < rms < 5, r
    # The per-axis RMS add up to the 3D one (to the table's rounding); no bias beyond them.
    assert abs(sum(a * a for a in axes) ** 0.5 - rms) < 0.01, r
    assert all(abs(b) <= a + 0.001 for a, b in zip(axes, bias)), r
P
# The circle's plane 150 mm off the mid-plane: the track is placed there as the tracer was (the
# z error would be 150 mm if the two disagreed), the provenance says where.
"$bin" accuracy --activities 10 --speeds 1 --locations 20 --plane-offset 150 --table "$w/acc_off.md" >"$w/acc_off.out" 2>"$w/log" &&
    grep -q "^circle plane: 150 mm from the mid-plane (scanner z)$" "$w/acc_off.md" &&
    $py - "$w/acc_off.out" <<'P' && pass "accuracy --plane-offset 150: located in that plane" || fail "accuracy --plane-offset: $(cat "$w/log")"
import sys
row = open(sys.argv[1]).read().splitlines()[2]
v = [float(c) for c in row.split("|")[1:-1]]
assert v[4] >= 10 and v[10] < 5 and abs(v[13]) < 3, row
P
"$bin" accuracy --activities 0,10 >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- "--activities: must be > 0, got 0" "$w/log" && pass "accuracy --activities 0,10: exit 2" ||
    fail "accuracy --activities 0: exit $rc $(cat "$w/log")"
"$bin" accuracy --speeds 1,fast >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- "--speeds: 'fast' is not a number" "$w/log" && pass "accuracy --speeds 1,fast: exit 2" ||
    fail "accuracy --speeds: exit $rc $(cat "$w/log")"
"$bin" accuracy --fopt 2 >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- "--fopt: must be in (0, 1], got 2" "$w/log" && pass "accuracy --fopt 2: exit 2" ||
    fail "accuracy --fopt: exit $rc $(cat "$w/log")"

# --- an interrupted run leaves nothing ----------------------------------------------------------
# The track is a FIFO we feed by hand, so the signal lands mid-run whatever the machine speed: once
# the output's temporary file exists (the run is under way), the signal, then the rest and the end.
# interrupted SIGNAL CODE [EXT]: the run, writing int.EXT (csv), exits CODE (128 + the signal),
# says so, leaves no output.
$py - "$w/long.csv" <<'P'
import sys, numpy as np
t = np.arange(0, 4000, 0.1)
np.savetxt(sys.argv[1], np.column_stack([t, 40 * np.cos(t / 100), 40 * np.sin(t / 100), 0 * t]),
           delimiter=",", fmt="%.6f")
P
interrupted() {
    local sig=$1 code=$2 ext=${3:-csv}
    rm -f "$w"/int.* "$w/fifo.csv"
    mkfifo "$w/fifo.csv"
    "$bin" lors "$w/fifo.csv" -o "$w/int.$ext" >"$w/log" 2>&1 &
    local pid=$!
    exec 3<>"$w/fifo.csv"
    { echo "t,x,y,z"; head -20000 "$w/long.csv"; } | timeout 60 cat >&3
    for _ in $(seq 300); do ls "$w"/int."$ext".part-* >/dev/null 2>&1 && break; sleep 0.1; done
    kill -"$sig" $pid
    sleep 0.2
    tail -n +20001 "$w/long.csv" | timeout 60 cat >&3
    exec 3>&-
    wait $pid
    local rc=$?
    if [ $rc -eq "$code" ] && grep -q "sim-tracer lors: interrupted by SIG$sig; no output written" "$w/log" &&
       ! ls "$w"/int.* >/dev/null 2>&1; then
        pass "SIG$sig ($ext output): exit $code, no LOR file, no truth, no OUT.part-* file"
    else fail "SIG$sig: rc=$rc $(cat "$w/log"); $(ls "$w")"; fi
}
interrupted INT 130
interrupted TERM 143
interrupted HUP 129
interrupted INT 130 h5

# A track spanning 1e300 ms would be simulated until the disk fills: refused (a duration given
# simulates its first part).
printf 't,x,y,z\n0,0,0,0\n1e300,0,0,0\n' >"$w/endless.csv"
expect_error "a track spanning 1e300 ms" "endless.csv: the track spans more than 24 h" "$w/endless.csv"
if "$bin" lors "$w/endless.csv" -o "$w/endless_lors.csv" --duration 0.1 --quiet 2>"$w/log"; then
    pass "... with --duration 0.1 its first 0.1 s are simulated"
else fail "--duration 0.1 on a long track: $(cat "$w/log")"; fi
# An explicit duration has the same bound: --duration 1e300 would write until the disk fills.
expect_error "--duration 1e300" "duration must be at most 24 h (86400 s), got 1e+300 s" \
    "$w/endless.csv" --duration 1e300
expect_error "--duration of a day and a second" "duration must be at most 24 h" \
    "$2/data-samples/track_circle.csv" --duration 86401

# A track far to the side of the heads (x = 5000 mm) lies between their planes but out of view:
# it is warned about (the check looked at z only).
printf 't,x,y,z\n0,5000,0,0\n100,5000,0,0\n' >"$w/aside.csv"
if "$bin" lors "$w/aside.csv" -o "$w/aside_lors.csv" --quiet 2>"$w/log" &&
    grep -q "2 of 2 track positions lie outside the field of view" "$w/log"; then
    pass "a track beside the heads is warned about"
else fail "a track beside the heads: $(cat "$w/log")"; fi

# --- the object around the tracer (--medium, --covers) ----------------------------------------
# Without a medium: no scattered LORs. With a water cylinder about the track: scattered LORs,
# a scatter fraction growing with its radius, the medium in the provenance.
printf 't,x,y,z\n0,0,0,0\n1000,0,0,0\n' >"$w/point.csv"
sf() {  # the scatter fraction S / (S + T) of a truth file
    $py -c "import sys, numpy as np
k = np.genfromtxt(sys.argv[1], delimiter=',', names=True)['kind']
print((k == 1).sum() / max(1, ((k == 0) | (k == 1)).sum()))" "$1"
}
"$bin" lors "$w/point.csv" -o "$w/m0.csv" --no-randoms --quiet &&
    [ "$(sf "$w/m0.truth.csv")" = "0.0" ] && pass "no --medium: no scattered LORs" ||
    fail "no --medium: $(sf "$w/m0.truth.csv")"
"$bin" lors "$w/point.csv" -o "$w/m1.csv" --no-randoms --quiet \
    --medium cylinder:radius=25,length=200,material=water,axis=y &&
    "$bin" lors "$w/point.csv" -o "$w/m2.csv" --no-randoms --quiet \
        --medium cylinder:radius=100,length=200,material=water,axis=y --covers aluminium:1 &&
    $py -c "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); sys.exit(not (0.03 < a < b and 0.2 < b < 0.45))" \
        "$(sf "$w/m1.truth.csv")" "$(sf "$w/m2.truth.csv")" &&
    grep -q "region 1: cylinder radius 100 mm" "$w/m2.provenance.txt" &&
    grep -q "head covers: 1 mm of aluminium" "$w/m2.provenance.txt" &&
    pass "--medium: scatter fraction $(sf "$w/m1.truth.csv") (r 25) < $(sf "$w/m2.truth.csv") (r 100), in the provenance" ||
    fail "--medium: $(sf "$w/m1.truth.csv") $(sf "$w/m2.truth.csv")"
expect_usage "--medium with a bad radius" "radius: expected a number > 0, got '-5'" \
    "$w/point.csv" --medium cylinder:radius=-5,length=200,material=water
expect_usage "--medium of an unknown material" "unknown material 'lead'" \
    "$w/point.csv" --medium box:size=10:10:10,material=lead
expect_usage "--medium with an unknown key" "unknown key 'radius' for a box" \
    "$w/point.csv" --medium box:size=10:10:10,material=water,radius=3
expect_usage "--covers without a thickness" "expected MATERIAL:THICKNESS_MM" \
    "$w/point.csv" --covers aluminium
expect_usage "--scatter-per-true is gone" "--scatter-per-true is gone: scattered coincidences now come from the object around the tracer, --medium SPEC" \
    "$w/point.csv" --scatter-per-true 0.2
expect_usage "--scatter-path is gone" "--scatter-path is gone" "$w/point.csv" --scatter-path 50

finish
