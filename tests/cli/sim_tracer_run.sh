#!/usr/bin/env bash
# End-to-end tests of `sim-tracer run` and `sim-tracer mesh`: the H5MD layout of docs/formats.md,
# the scenario as run and the provenance recorded (--seed and --duration overrides), the
# run -> lors -> pept-locate -> score chain, the summary's filling, --print read back, determinism across thread counts,
# an interrupted run resumed from its checkpoint giving the same file, the drum as an STL mesh
# run like the analytic one, and bad scenarios (a message naming the file and the key, exit 1,
# nothing left behind); the mesh's provenance beside it.
#   tests/cli/sim_tracer_run.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/sim-tracer
locate=$1/pept-locate
src=$2
source "$src/tests/support/cli_checks.sh"

# A short version of the README's tiny drum: 0.1 s of settling, 0.2 s of rotation.
sed 's/^settle = .*/settle = 0.1/; s/^duration = .*/duration = 0.2/' \
    "$src/data-samples/scenarios/tiny.toml" > "$w/tiny.toml"

# h5ls prints "PATH Dataset {DIMS}" for every dataset.
layout_has() { grep -qE "^$2 +Dataset \{$3\}" "$1"; }

if "$bin" run "$w/tiny.toml" -o "$w/sim.h5" --threads 1 --quiet 2>"$w/log"; then
    pass "run the tiny drum"
else
    fail "run the tiny drum: $(head -c 400 "$w/log")"
fi
h5ls -r "$w/sim.h5" > "$w/ls" 2>&1
ok=1
for d in "/particles/tracers/position/value 201/Inf, 1, 3" "/particles/tracers/position/time 201/Inf" \
         "/particles/tracers/position/step 201/Inf" "/particles/tracers/velocity/value 201/Inf, 1, 3" \
         "/particles/all/position/value 3/Inf, [0-9]+, 3" "/particles/all/species [0-9]+" \
         "/observables/kinetic_energy/value 21/Inf" "/observables/kinetic_energy_by_species/value 21/Inf, 1" \
         "/observables/centre_of_mass/value 21/Inf, 1, 3" "/observables/section_count/value 21/Inf, 1, 1" \
         "/observables/kinetic_energy_translational/value 21/Inf" \
         "/observables/kinetic_energy_rotational/value 21/Inf" \
         "/observables/kinetic_energy_translational_by_species/value 21/Inf, 1" \
         "/observables/kinetic_energy_rotational_by_species/value 21/Inf, 1" \
         "/parameters/species_name 1" "/parameters/species_diameter 1" "/parameters/species_count 1" \
         "/parameters/section_name 1" "/parameters/section_bounds 1, 2" \
         "/parameters/section_fill_nominal 1" "/parameters/section_fill_measured 1"; do
    path=${d%% *}; dims=${d#* }
    layout_has "$w/ls" "$path" "$dims" || { ok=0; fail "layout: no $path {$dims}: $(grep -F "$path" "$w/ls")"; }
done
[ $ok -eq 1 ] && pass "H5MD layout of the formats' table"
if h5dump -a /particles/tracers/position/value/unit "$w/sim.h5" | grep -q '"mm"' &&
   h5dump -a /particles/tracers/velocity/value/unit "$w/sim.h5" | grep -q '"mm ms-1"' &&
   h5dump -a /parameters/scenario "$w/sim.h5" | grep -q 'circumradius = 0.012'; then
    pass "units and the scenario's text in the file"
else
    fail "units or scenario attribute missing"
fi

# The summary gives each section's nominal and measured filling.
"$bin" run "$w/tiny.toml" -o "$w/summary.h5" --duration 0.01 --threads 1 2>"$w/log"
if grep -q "filling F of each section, nominal / measured at the end of settling: section0 0.5 / [0-9.]* (packing of the bed's core [0-9.]*, over [0-9]* beads: too few for more than a rough value; assumed 0.6)" "$w/log"; then
    pass "the summary's filling: $(grep -o 'section0.*' "$w/log")"
else
    fail "summary's filling: $(head -c 600 "$w/log")"
fi

# The same run on two threads writes the same data.
"$bin" run "$w/tiny.toml" -o "$w/sim2.h5" --threads 2 --quiet 2>"$w/log"
if h5diff "$w/sim.h5" "$w/sim2.h5" >"$w/diff" 2>&1; then
    pass "one and two threads write the same data"
else
    fail "threads change the result: $(head -c 400 "$w/diff")"
fi

# run -> lors -> pept-locate -> score: the tracer located within a few mm of its track.
if "$bin" run "$w/tiny.toml" -o "$w/tour.h5" --lors "$w/tour_lors.h5" --activity 30 --quiet \
        2>"$w/log" && [ -s "$w/tour_lors.h5" ] &&
   "$locate" "$w/tour_lors.h5" -o "$w/tour_loc.csv" --sample-size 200 --fopt 0.5 --quiet \
        2>>"$w/log"; then
    score=$("$bin" score "$w/tour_loc.csv" "$w/tour.h5" 2>>"$w/log")
    rms=$(echo "$score" | tr ' ' '\n' | sed -n 's/^rms_mm=//p')
    n=$(echo "$score" | tr ' ' '\n' | sed -n 's/^compared=//p')
    if [ -n "$rms" ] && awk -v r="$rms" -v n="${n:-0}" 'BEGIN { exit !(r < 6 && n >= 20) }'; then
        pass "run --lors, pept-locate, score: $score"
    else
        fail "tour: $score $(head -c 300 "$w/log")"
    fi
else
    fail "tour: $(head -c 400 "$w/log")"
fi

# --print: every default filled in; read back, it prints the same again.
"$bin" run "$w/tiny.toml" --print > "$w/printed.toml" 2>"$w/log"
"$bin" run "$w/printed.toml" --print > "$w/printed2.toml" 2>>"$w/log"
# (The first comment names the file it was read from.)
if grep -q '^rolling_friction = ' "$w/printed.toml" &&
   cmp -s <(grep -v '^#' "$w/printed.toml") <(grep -v '^#' "$w/printed2.toml"); then
    pass "--print fills the defaults and reads back to itself"
else
    fail "--print: $(head -c 300 "$w/log")"
fi

# The file records the scenario as run (the overrides of --seed and --duration applied), the
# scenario file's own text, and what made it (program, input, the overrides).
"$bin" run "$w/tiny.toml" -o "$w/over.h5" --seed 7 --duration 0.1 --threads 1 --quiet 2>"$w/log"
h5dump -a /parameters/scenario "$w/over.h5" >"$w/as_run" 2>&1
h5dump -a /parameters/scenario_text "$w/over.h5" >"$w/text" 2>&1
h5dump -a /parameters/provenance "$w/over.h5" >"$w/prov" 2>&1
last_t=$(h5dump -d /particles/tracers/position/time "$w/over.h5" 2>/dev/null | tr -s ' ,' '\n\n' |
    grep -E '^[0-9.]+$' | tail -1)
if grep -q 'seed = 7' "$w/as_run" && grep -q 'duration = 0.1' "$w/as_run" &&
   grep -q 'seed = 1' "$w/text" && grep -q 'duration = 0.2' "$w/text" &&
   grep -q "program: sim-tracer run (peptkit " "$w/prov" && grep -qF "input: $w/tiny.toml" "$w/prov" &&
   grep -q "seed: 7 (--seed; the scenario has 1)" "$w/prov" &&
   grep -q "duration: 0.1 s (--duration; the scenario has 0.2 s)" "$w/prov" &&
   awk -v t="$last_t" 'BEGIN { exit !(t == 100) }'; then
    pass "--seed 7 --duration 0.1: recorded as run (seed 7, 0.1 s, data to $last_t ms), the file's text and the provenance beside"
else
    fail "overrides: last time $last_t; $(grep -E 'seed|duration' "$w/as_run" "$w/text" | head -6); $(head -c 400 "$w/prov")"
fi

# An interrupted run leaves no output but a checkpoint; resumed, it writes the same file.
sed 's/^duration = .*/duration = 0.6/' "$w/tiny.toml" > "$w/long.toml"
"$bin" run "$w/long.toml" -o "$w/whole.h5" --threads 2 --quiet 2>"$w/log"
"$bin" run "$w/long.toml" -o "$w/cut.h5" --checkpoint "$w/ck.h5" --threads 2 --quiet 2>"$w/log" &
pid=$!
# Wait until the run is past its settling (its temporary output exists and has grown), then stop.
for _ in $(seq 1 100); do
    sleep 0.1
    ls "$w"/cut.h5.part* >/dev/null 2>&1 && break
done
sleep 1.5
kill -INT $pid
wait $pid
rc=$?
if [ $rc -eq 0 ]; then
    pass "resume: the run ended before the signal (machine fast): nothing to resume"
elif [ $rc -eq 130 ] && [ ! -e "$w/cut.h5" ] && [ -s "$w/ck.h5" ]; then
    if "$bin" run --resume "$w/ck.h5" -o "$w/cut.h5" --checkpoint "$w/ck.h5" --threads 2 --quiet \
            2>"$w/log" &&
            h5diff --exclude-attribute /parameters "$w/whole.h5" "$w/cut.h5" >"$w/diff" 2>&1 &&
            cmp -s <(h5dump -a /parameters/scenario "$w/whole.h5") \
                   <(h5dump -a /parameters/scenario "$w/cut.h5" | sed "s|$w/cut.h5|$w/whole.h5|") &&
            h5dump -a /parameters/provenance "$w/cut.h5" | grep -qF "resumed from: $w/ck.h5"; then
        # (The provenance differs: the resumed file names its checkpoint.)
        pass "SIGINT: exit 130, a checkpoint and no output; resumed, the same data and scenario as a whole run"
    else
        fail "resume: $(head -c 300 "$w/log") $(head -c 300 "$w/diff")"
    fi
else
    fail "SIGINT: exit $rc, output $(ls "$w" | tr '\n' ' ') $(head -c 300 "$w/log")"
fi

# A signal while --lors makes the LORs: the simulation's file is complete and kept (and the
# message says how to make the LORs from it); no LOR file, truth or temporary file is left.
"$bin" run "$w/long.toml" -o "$w/kept.h5" --lors "$w/kept_lors.csv" --activity 30 --threads 2 \
    --quiet 2>"$w/log" &
pid=$!
for _ in $(seq 30000); do [ -e "$w/kept.h5" ] && break; sleep 0.002; done
kill -INT $pid
wait $pid
rc=$?
if [ $rc -eq 0 ]; then
    pass "--lors, SIGINT: the run ended before the signal (machine fast)"
elif [ $rc -eq 130 ] && grep -qF "$w/kept.h5 is complete and kept" "$w/log" &&
     h5diff "$w/whole.h5" "$w/kept.h5" >/dev/null 2>&1 && ! ls "$w"/kept_lors* >/dev/null 2>&1; then
    pass "--lors, SIGINT while the LORs are made: exit 130, SIM.h5 kept whole, no LOR file"
else
    fail "--lors, SIGINT: exit $rc, $(ls "$w" | grep kept | tr '\n' ' '); $(head -c 300 "$w/log")"
fi

# The drum as an STL mesh: written, read back, and run like the analytic drum.
sed 's/^shape = "circle"/shape = "polygon"\nn = 6/' "$w/tiny.toml" > "$w/hex.toml"
if "$bin" mesh "$w/hex.toml" -o "$w/hex.stl" 2>"$w/log" && [ "$(stat -c %s "$w/hex.stl")" -eq $((84 + 50 * 24)) ]; then
    pass "mesh: a hexagonal drum as 24 triangles (12 on the sides, two caps of 6)"
else
    fail "mesh: $(head -c 300 "$w/log") $(stat -c %s "$w/hex.stl" 2>/dev/null)"
fi
# What made it, beside it (STL has no place for it).
if grep -q "^program: sim-tracer mesh (peptkit " "$w/hex.provenance.txt" 2>/dev/null &&
   grep -qF "input: $w/hex.toml" "$w/hex.provenance.txt" &&
   grep -q "^circle segments: 128$" "$w/hex.provenance.txt" &&
   grep -q "^encoding: binary" "$w/hex.provenance.txt"; then
    pass "mesh: its provenance in hex.provenance.txt"
else
    fail "mesh provenance: $(cat "$w/hex.provenance.txt" 2>&1 | head -c 300)"
fi
awk '/^shape = "polygon"/ { print "shape = \"mesh\""; print "file = \"hex.stl\""; skip = 4; next }
     skip > 0 && /^(n|circumradius|width|angle) =/ { skip--; next } { print }' "$w/hex.toml" > "$w/hexmesh.toml"
if "$bin" run "$w/hexmesh.toml" -o "$w/hexmesh.h5" --quiet 2>"$w/log"; then
    pass "a mesh drum runs"
else
    fail "mesh drum: $(head -c 400 "$w/log")"
fi

# check_error NAME TEXT SED_EXPR : the scenario edited by SED_EXPR is refused with TEXT, exit 1,
# no output left.
check_error() {
    local name=$1 text=$2 expr=$3
    sed "$expr" "$w/tiny.toml" > "$w/bad.toml"
    rm -f "$w"/out.*
    "$bin" run "$w/bad.toml" -o "$w/out.h5" --quiet >"$w/log" 2>&1
    local rc=$?
    if [ $rc -ne 1 ]; then fail "$name: exit $rc, not 1: $(head -c 300 "$w/log")"; return; fi
    if ! grep -qF -- "$text" "$w/log"; then fail "$name: message lacks '$text': $(head -c 300 "$w/log")"; return; fi
    if ls "$w"/out.* >/dev/null 2>&1; then fail "$name: output left behind"; return; fi
    pass "$name"
}
check_error "unknown key" "bad.toml:11: drum.section[0].shapee: unknown key" 's/^shape = /shapee = /'
check_error "negative diameter" "particles.species[0].diameter" 's/^diameter = 0.003/diameter = -0.003/'
check_error "fill above 1" "particles.fill" 's/^fill = 0.5/fill = 1.5/'
check_error "star with m >= n/2" "drum.section[0].m" 's/^shape = "circle"/shape = "star"\nn = 5\nm = 3/'
check_error "zero width" "drum.section[0].width" 's/^width = 0.010/width = 0/'
check_error "missing STL" "missing.stl" 's/^shape = "circle"/shape = "mesh"\nfile = "missing.stl"/; /^circumradius/d; /^width/d'
check_error "dt above t_c/10" "run.dt" 's/^dt = 1.0e-5/dt = 1.0e-4/'
check_error "TOML syntax" "bad.toml:" 's/^fill = 0.5/fill = = 0.5/'

finish
