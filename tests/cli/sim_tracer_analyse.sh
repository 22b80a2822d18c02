#!/usr/bin/env bash
# End-to-end tests of `sim-tracer analyse` on a short run of the tiny drum: the table on stdout,
# the HDF5 output's layout and units, the figures with their provenance, no fallback note for a
# current run's file (it has the translational energy and section names), --order for a drum
# without a polygon or star;
# and bad inputs (a missing file, a file that is not HDF5, an HDF5 file that is not H5MD, too
# few samples for a spectrum, an unknown section, the output over the input, a bad flag): a
# message naming the file and what was expected, exit 1 (2 for a flag), nothing left behind.
#   tests/cli/sim_tracer_analyse.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/sim-tracer
src=$2
source "$src/tests/support/cli_checks.sh"

# The tiny drum, 0.1 s of settling and 0.3 s of rotation: 31 observable records.
sed 's/^settle = .*/settle = 0.1/; s/^duration = .*/duration = 0.3/' \
    "$src/data-samples/scenarios/tiny.toml" > "$w/tiny.toml"
"$bin" run "$w/tiny.toml" -o "$w/sim.h5" --threads 1 --quiet 2>"$w/log" ||
    fail "run the tiny drum: $(head -c 400 "$w/log")"

if "$bin" analyse "$w/sim.h5" -o "$w/an.h5" --png "$w/figs" >"$w/table" 2>"$w/err"; then
    pass "analyse the tiny drum"
else
    fail "analyse the tiny drum: $(head -c 400 "$w/err")"
fi
if grep -q "^dominant frequency / f_rot " "$w/table" && grep -q "^sigma / <E> " "$w/table" &&
   grep -q "^fit  *none: the drum has no polygon or star section (give --order N)" "$w/table" &&
   grep -q "^centre of mass drift, glass " "$w/table"; then
    pass "the table's rows"
else
    fail "table: $(cat "$w/table")"
fi
# A run's file has the translational energy and the section names: no fallback said on stderr
# (the fallbacks for older files are tested on synthetic files, tests/unit/sim_analysis/test_end_to_end.cpp).
if ! grep -q "predates" "$w/err" && ! grep -q "no /parameters/section_name" "$w/err"; then
    pass "no fallback for a current run's file"
else
    fail "notes: $(cat "$w/err")"
fi
h5ls -r "$w/an.h5" > "$w/ls" 2>&1
ok=1
for d in "/energy/value 31" "/energy/time 31" "/spectrum/power [0-9]+" "/spectrum/frequency_f_rot [0-9]+" \
         "/segregation/centre_of_mass_z 4, 1" "/segregation/count 4, 1, 1" "/segregation/section_name 1"; do
    path=${d%% *}; dims=${d#* }
    grep -qE "^$path +Dataset \{$dims\}" "$w/ls" || { ok=0; fail "layout: no $path {$dims}: $(grep -F "$path" "$w/ls")"; }
done
[ $ok -eq 1 ] && pass "the output's layout"
if h5dump -a /spectrum/power/unit "$w/an.h5" | grep -q '"J2 Hz-1"' &&
   h5dump -a /spectrum/dominant_frequency_f_rot "$w/an.h5" >/dev/null 2>&1 &&
   h5dump -a /provenance "$w/an.h5" | grep -q "program: sim-tracer analyse" &&
   h5dump -a /input "$w/an.h5" | grep -qF "$w/sim.h5"; then
    pass "units, the input and the provenance in the file"
else
    fail "attributes: $(h5dump -A "$w/an.h5" | head -c 600)"
fi
if [ -s "$w/figs/energy.png" ] && [ -s "$w/figs/spectrum.png" ] && [ -s "$w/figs/centre_of_mass.png" ] &&
   [ -s "$w/figs/energy.provenance.txt" ] && [ ! -e "$w/figs/number_ratio.png" ]; then
    pass "the figures (no number ratio for one species)"
else
    fail "figures: $(ls "$w/figs" | tr '\n' ' ')"
fi
if "$bin" analyse "$w/sim.h5" --order 5 --detrend mean --quiet >"$w/table5" 2>"$w/err5" &&
   grep -q "^fit A " "$w/table5" && grep -q "^fit order n  *5 (--order)" "$w/table5" &&
   grep -q "mean detrend" "$w/table5"; then
    pass "--order 5 fits the model, --detrend mean"
else
    fail "--order 5: $(cat "$w/table5" "$w/err5" | head -c 600)"
fi

# check_refused NAME TEXT CODE ARGS...: refused with TEXT on stderr, exit CODE, no output file.
check_refused() {
    local name=$1 text=$2 code=$3
    shift 3
    rm -f "$w/out.h5"
    "$bin" analyse "$@" -o "$w/out.h5" >/dev/null 2>"$w/log"
    local rc=$?
    if [ $rc -ne "$code" ]; then fail "$name: exit $rc, not $code: $(head -c 300 "$w/log")"; return; fi
    if ! grep -qF -- "$text" "$w/log"; then fail "$name: message: $(head -c 300 "$w/log")"; return; fi
    if ls "$w" | grep -q "^out.h5"; then fail "$name: output left: $(ls "$w" | grep out)"; return; fi
    pass "$name: refused (exit $code)"
}
check_refused "missing file" "$w/none.h5: no such file" 1 "$w/none.h5"
echo "t,x,y,z" > "$w/text.h5"
check_refused "not HDF5" "$w/text.h5: not a readable HDF5 file" 1 "$w/text.h5"
check_refused "not H5MD (an analysis file)" "$w/an.h5: not an H5MD file" 1 "$w/an.h5"
"$bin" run "$w/tiny.toml" -o "$w/short.h5" --duration 0.05 --threads 1 --quiet 2>"$w/log"
check_refused "too few samples" "short.h5: /observables/kinetic_energy_translational: 6 samples; a spectrum needs at least 16" 1 "$w/short.h5"
check_refused "unknown section" "section 'pentagon': no such section (the drum's sections: section0)" 1 "$w/sim.h5" --section pentagon
check_refused "bad detrend" "--detrend" 2 "$w/sim.h5" --detrend cubic
check_refused "order below 3" "--order" 2 "$w/sim.h5" --order 2
if "$bin" analyse "$w/sim.h5" -o "$w/sim.h5" >/dev/null 2>"$w/log"; then
    fail "output over the input accepted"
elif grep -q "is the input" "$w/log" && h5ls "$w/sim.h5/particles" >/dev/null 2>&1; then
    pass "the output over the input: refused, the input kept"
else
    fail "output over input: $(head -c 300 "$w/log")"
fi
finish
