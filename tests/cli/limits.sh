#!/usr/bin/env bash
# Numbers read from scenarios, checkpoints and command lines are checked before they are used
# (docs/reliability.md, "Numbers read from files and resource limits"): a unit slip refused in a
# moment with the beads and memory it would take; durations and intervals that overflow a step
# count; a crafted checkpoint's step, species, tracers and neighbour list; a resume given another
# scenario, seed or a duration already past; a misspelled flag, a pandas CSV, --bounds' exit code.
#   tests/cli/limits.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/sim-tracer
locate=$1/pept-locate
fields=$1/pept-fields
src=$2
source "$src/tests/support/cli_checks.sh"
py=/usr/bin/python3

# The tiny drum, short: 0.05 s of settling, 0.02 s recorded.
sed 's/^settle = .*/settle = 0.05/; s/^duration = .*/duration = 0.02/' \
    "$src/data-samples/scenarios/tiny.toml" > "$w/t.toml"

# expect NAME CODE PATTERN COMMAND...: the command exits with CODE and its stderr matches PATTERN.
expect() {
    local name=$1 code=$2 pattern=$3
    shift 3
    "$@" >"$w/out" 2>"$w/err"
    local rc=$?
    if [ "$rc" -eq "$code" ] && grep -qE -- "$pattern" "$w/err"; then
        pass "$name"
    else
        fail "$name: exit $rc, $(head -c 500 "$w/err")"
    fi
}

# A unit slip: circumradius = 12 (m) for a drum of 24 mm gives some 1e8 beads.
sed 's/^circumradius = .*/circumradius = 12/' "$w/t.toml" > "$w/slip.toml"
expect "circumradius = 12 refused before the filling, the key and the estimate named" 1 \
    "slip.toml: drum.section\[0\]: circumradius = 12 m, width = 0.01 m; particles.fill = 0.5 give 96000000 beads in a drum of 4.52 m\^3, about [0-9.]+ GB of memory: more than the limit of 10000000 beads.*--force" \
    timeout 20 "$bin" run "$w/slip.toml" -o "$w/slip.h5" --quiet
[ -e "$w/slip.h5" ] && fail "the refused run left slip.h5"
if "$bin" run "$w/slip.toml" --print >"$w/out" 2>"$w/err" &&
   grep -q "^# The run: 96000000 beads, about .* GB of memory (limits: 10000000 beads and the .* (above the limits: refused without --force)" "$w/out" &&
   "$bin" run "$w/t.toml" --print | grep -q "^# The run: 96 beads, about"; then
    pass "--print gives the beads and the memory, and says the slip is refused"
else
    fail "--print: $(tail -2 "$w/out") $(head -c 300 "$w/err")"
fi

# Durations and intervals beyond a step count.
expect "--duration 1e14 refused (it overflowed to 0 steps and an empty file)" 1 \
    "run.duration: 1e\+14 s is 1e\+19 steps of dt = 1e-05 s \(allowed: at most 2\^53" \
    "$bin" run "$w/t.toml" -o "$w/long.h5" --duration 1e14 --quiet
sed 's/^settle = .*/settle = 1e300/' "$w/t.toml" > "$w/settle.toml"
expect "run.settle = 1e300 refused" 1 "settle.toml: run.settle: 1e\+300 s is" \
    "$bin" run "$w/settle.toml" -o "$w/settle.h5" --quiet
sed 's/^snapshot_interval = .*/snapshot_interval = 1e300/' "$w/t.toml" > "$w/snap.toml"
expect "snapshot_interval = 1e300 gives one snapshot, at t = 0 (it gave one a step)" 0 \
    "96 particles, [0-9]+ steps .*; 21 tracer records, 1 snapshots" \
    "$bin" run "$w/snap.toml" -o "$w/snap.h5" --threads 1

# A misspelled flag is named, not taken for a missing input.
expect "a misspelled flag named, with the closest one" 2 \
    "pept-locate: error: The following argument was not expected: --sampel-size \(did you mean --sample-size\?\)" \
    "$locate" "$src/data-samples/lors_point_source.csv" -o "$w/l.csv" --sampel-size 100
expect "a misspelled flag of a subcommand named" 2 \
    "sim-tracer run: error: The following argument was not expected: --duraton \(did you mean --duration\?\)" \
    "$bin" run "$w/t.toml" -o "$w/x.h5" --duraton 1
# pandas' to_csv() writes its index first, under a header cell without a name.
printf ',t,x1,y1,z1,x2,y2,z2\n0,0,1,2,3,4,5,6\n1,1,1,2,3,4,5,6\n' > "$w/pandas.csv"
expect "a pandas CSV with its index: the header shown and the index named" 1 \
    "pandas.csv:2: expected 7 columns \(t,x1,y1,z1,x2,y2,z2\), found 8 under the header ',t,x1,y1,z1,x2,y2,z2': the header's first column has no name, as pandas' to_csv\(\) writes its index \(write the file with to_csv\(index=False\)" \
    "$locate" "$w/pandas.csv" -o "$w/p.csv"
expect "--bounds' bad value exits 2, as --cell's" 2 "--bounds" \
    "$fields" "$src/data-samples/lors_point_source.csv" -o "$w/f.h5" --bounds "1:0,0:1,0:1"

# A scenario of /dev/zero, and a mesh of it.
expect "a scenario of /dev/zero refused at 16 MB" 1 "/dev/zero: more than 16 MB: too large for a scenario file" \
    timeout 20 "$bin" run /dev/zero -o "$w/z.h5" --quiet
cat > "$w/mesh.toml" <<'EOF'
[drum]
[[drum.section]]
shape = "mesh"
file = "/dev/zero"
[particles]
[[particles.species]]
name = "glass"
diameter = 0.003
EOF
expect "a mesh of /dev/zero: not a regular file (it said: does not exist)" 1 \
    "drum.section\[0\].file: /dev/zero is not a regular file" \
    timeout 20 "$bin" run "$w/mesh.toml" -o "$w/m.h5" --quiet

# Checkpoints: one made by a short run (a checkpoint after every block), then changed.
"$bin" run "$w/t.toml" -o "$w/c.h5" --checkpoint "$w/ck.h5" --checkpoint-every 1e-9 --threads 1 \
    --quiet 2>"$w/err" || fail "the checkpointed run: $(head -c 300 "$w/err")"
if ! $py -c "import h5py, numpy" 2>/dev/null; then
    echo "skip crafted checkpoints: no h5py"
else
    # craft NAME DATASET VALUES: a copy of the checkpoint with DATASET replaced by VALUES.
    craft() {
        $py - "$w/ck.h5" "$w/$1" "$2" "$3" <<'EOF'
import shutil, sys, h5py, numpy as np
src, dst, path, values = sys.argv[1:]
shutil.copy(src, dst)
with h5py.File(dst, "r+") as f:
    old = f[path][...]
    conv = float if old.dtype.kind == "f" else int
    new = np.array([conv(v) for v in values.split(",")], dtype=old.dtype)
    if new.size == 1 and old.size > 1:
        old.flat[0] = new[0]
        new = old
    del f[path]
    f.create_dataset(path, data=new)
EOF
    }
    craft step_neg.h5 /state/step -100
    expect "checkpoint step -100 refused (it repeated records)" 1 \
        "step_neg.h5: /state/step: -100 \(t = -0.051 s\), expected 0 to 7000" \
        "$bin" run --resume "$w/step_neg.h5" -o "$w/r.h5" --quiet
    craft step_big.h5 /state/step 1000000000000000
    expect "checkpoint step 1e15 refused (it truncated the run, exit 0)" 1 \
        "step_big.h5: /state/step: 1000000000000000 .*expected 0 to 7000" \
        "$bin" run --resume "$w/step_big.h5" -o "$w/r.h5" --quiet
    craft first.h5 /state/first_step 5
    expect "checkpoint first step 5 refused" 1 "first.h5: /state/first_step: 5, expected -5000" \
        "$bin" run --resume "$w/first.h5" -o "$w/r.h5" --quiet
    craft species.h5 /state/species 7
    expect "checkpoint species 7 refused, the dataset named" 1 \
        "species.h5: /state/species: particle 0 is of species 7 \(expected 0 to 0" \
        "$bin" run --resume "$w/species.h5" -o "$w/r.h5" --quiet
    craft tracer.h5 /state/tracers 5
    expect "checkpoint of another tracer refused (the output named the scenario's)" 1 \
        "tracer.h5: /state/tracers: particles \[5\], but the scenario's filling chose \[[0-9]+\]" \
        "$bin" run --resume "$w/tracer.h5" -o "$w/r.h5" --quiet
    craft tracers.h5 /state/tracers 1,2
    expect "checkpoint of two tracers for one refused, the checkpoint named" 1 \
        "tracers.h5: /state/tracers: particles \[1, 2\]" \
        "$bin" run --resume "$w/tracers.h5" -o "$w/r.h5" --quiet
    craft partner.h5 /state/list/partner -7
    expect "checkpoint partner -7 shown as -7 (not 4294967289)" 1 \
        "partner.h5: /state/list/partner: entry 0 is -7 \(expected 0 to 95, a particle\)" \
        "$bin" run --resume "$w/partner.h5" -o "$w/r.h5" --quiet
    craft position.h5 /state/position nan
    expect "checkpoint position NaN refused as corrupt (the engine blamed the time step)" 1 \
        "position.h5: /state/position: particle 0 has nan \(expected finite: a corrupt checkpoint\)" \
        "$bin" run --resume "$w/position.h5" -o "$w/r.h5" --quiet
    craft radius.h5 /state/radius -0.001
    expect "checkpoint radius -1 mm refused" 1 \
        "radius.h5: /state/radius: particle 0 has -0.001 \(expected > 0: a corrupt checkpoint\)" \
        "$bin" run --resume "$w/radius.h5" -o "$w/r.h5" --quiet
    [ -e "$w/r.h5" ] && fail "a refused resume left r.h5"
fi

# A resume agrees with what is given beside it.
expect "resume with another SCENARIO refused, the difference shown" 1 \
    "snap.toml: not the scenario of the checkpoint .*ck.h5.*'snapshot_interval = 1e\+300" \
    "$bin" run "$w/snap.toml" --resume "$w/ck.h5" -o "$w/r.h5" --quiet
expect "resume with another --seed refused" 1 "--seed 2: the run in .*ck.h5 has seed 1" \
    "$bin" run --resume "$w/ck.h5" -o "$w/r.h5" --seed 2 --quiet
expect "resume with a --duration shorter than done refused" 1 \
    "ck.h5: /state/step: [0-9]+ \(t = 0.0[0-9]* s\), expected 0 to 6000.*a --duration shorter than what the checkpoint has done" \
    "$bin" run --resume "$w/ck.h5" -o "$w/r.h5" --duration 0.01 --quiet
if "$bin" run "$w/t.toml" --resume "$w/ck.h5" -o "$w/r.h5" --seed 1 --duration 0.02 --threads 1 \
        --quiet 2>"$w/err"; then
    pass "resume with the same SCENARIO, --seed and --duration (as scripts/reproduce.sh gives them)"
else
    fail "resume with the same scenario: $(head -c 300 "$w/err")"
fi

# A fill of 1 squeezes the beads: the run goes on, and says how deep its contacts went; the
# ordinary fill does not warn.
sed 's/^settle = .*/settle = 0.1/; s/^fill = .*/fill = 1.0/' "$w/t.toml" > "$w/full.toml"
expect "a fill of 1: the squeezed contacts warned about" 0 \
    "warning: contacts [0-9.]+ % deep \(of a radius\), above 10 %: the beads are squeezed" \
    "$bin" run "$w/full.toml" -o "$w/full.h5"
if "$bin" run "$w/t.toml" -o "$w/plain.h5" 2>"$w/err" && ! grep -q "above 10 %" "$w/err"; then
    pass "the ordinary fill: no warning of squeezed contacts"
else
    fail "the ordinary fill: $(head -c 300 "$w/err")"
fi

# Names from a file's text (a species, a section) are shown escaped: a terminal escape sequence
# in a species name reaches no terminal, from the run, from pept-fields reading its file, from
# pept-fields compare's table and from sim-tracer analyse.
sed 's/^name = "glass"/name = "gl\\u001B[31mass"/; s/^duration = .*/duration = 0.2/' "$w/t.toml" > "$w/esc.toml"
"$bin" run "$w/esc.toml" -o "$w/esc.h5" >"$w/out" 2>"$w/err"
"$fields" --snapshots "$w/esc.h5" -o "$w/escf.h5" --cell 4 >>"$w/out" 2>>"$w/err"
"$bin" analyse "$w/esc.h5" -o "$w/esca.h5" --start 0 >>"$w/out" 2>>"$w/err"
"$fields" compare "$w/escf.h5" "$w/escf.h5" >>"$w/out" 2>>"$w/err"
if grep -q 'gl\\x1B\[31mass' "$w/err" "$w/out" && ! grep -q $'\x1b' "$w/err" "$w/out"; then
    pass "a species name's escape sequence is shown escaped (run, pept-fields, compare, analyse)"
else
    fail "escape sequence: $(grep -a -c $'\x1b' "$w/err" "$w/out" | tr '\n' ' ') raw; $(cat -v "$w/err" | head -c 300)"
fi

# Every error and warning line is made safe for the terminal in one place (terminal_text.hpp):
# an option's value with an escape sequence comes back escaped.
printf 't,x,y,z\n0,0,0,0\n1,1,0,0\n' >"$w/one.csv"
expect "an escape sequence in an option's value, shown escaped in the error" 1 \
    '--species bad\\x1B\[31m: the volume share must be a positive number' \
    "$fields" --species $'bad\e[31m='"$w/one.csv"':-1' -o "$w/x.h5"
grep -q $'\x1b' "$w/err" && fail "the error line holds a raw escape byte"

# Interrupted with a checkpoint, the run says where its state is and how to go on.
sed 's/^duration = .*/duration = 100/' "$w/t.toml" > "$w/long.toml"
"$bin" run "$w/long.toml" -o "$w/long.h5" --checkpoint "$w/long.ckpt" --quiet 2>"$w/err" &
pid=$!
# Once its output is being written (the bed filled, the stepping begun), interrupt it.
for _ in $(seq 300); do
    compgen -G "$w/long.h5.part-*" >/dev/null && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
done
sleep 0.3
kill -INT $pid 2>/dev/null
wait $pid
rc=$?
if [ $rc -eq 130 ] && [ -s "$w/long.ckpt" ] &&
   grep -qF "the run's state is saved in $w/long.ckpt; go on with \`sim-tracer run --resume $w/long.ckpt -o $w/long.h5\`" "$w/err"; then
    pass "interrupted with a checkpoint: where the state is, and the command to go on"
else
    fail "interrupted: exit $rc, $(head -c 300 "$w/err")"
fi

finish
