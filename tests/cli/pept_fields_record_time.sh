#!/usr/bin/env bash
# End-to-end test of `pept-fields record-time`: two tracers of each species on circles (one a
# species in the reference's half of the drum), a reference map of all four made by pept-fields,
# then the study: its table holds every point and field, the whole set meets the reference
# exactly (L1 = 0), the answer on stdout says from when L1 stays below the threshold, a figure
# per field is written with its provenance; a count larger than the recordings, a recording
# given the pept-fields way and an output over an input give a clear error and no output.
#   tests/cli/pept_fields_record_time.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/pept-fields
src=$2
source "$src/tests/support/cli_checks.sh"

# circle FILE R Z PERIOD_MS: a tracer on a circle of radius R mm at height Z mm for 2 s.
circle() {
    awk -v r="$2" -v z="$3" -v p="$4" 'BEGIN {
        print "t,x,y,z,error"
        for (t = 0; t <= 2000; t += 5)
            printf "%g,%.9g,%.9g,%g,1\n", t, r * cos(6.283185307179586 * t / p), r * sin(6.283185307179586 * t / p), z
    }' >"$1"
}
circle "$w/s1.csv" 10 -6 1000
circle "$w/s2.csv" 30 2 800
circle "$w/l1.csv" 20 6 1200
circle "$w/l2.csv" 35 -2 900

"$bin" --species small="$w/s1.csv" --species large="$w/l1.csv" --species small="$w/s2.csv" \
    --species large="$w/l2.csv" --bounds -40:40,-40:40,-10:10 --cell 4 -o "$w/ref.h5" -q \
    --threads 1 2>"$w/log" && pass "the reference map" || fail "reference: $(head -c 300 "$w/log")"

"$bin" record-time "$w/ref.h5" --recording small="$w/s1.csv" --recording large="$w/l1.csv" \
    --recording small="$w/s2.csv" --recording large="$w/l2.csv" --durations 0.5,1,2 \
    --threshold 0.01 -o "$w/study.tsv" --png "$w/figs" --threads 1 >"$w/out" 2>"$w/log"
rc=$?
[ $rc -eq 0 ] && pass "record-time (exit 0)" || fail "record-time: exit $rc: $(head -c 400 "$w/log")"
# 2 counts x 3 durations, each with every field compared: a header and 6 lines per field.
[ "$(grep -c $'\tfields/occupancy\t' "$w/study.tsv")" = 6 ] && pass "table: six points" ||
    fail "table: $(head -c 400 "$w/study.tsv")"
awk -F'\t' '$1 == 2 && $2 == 2 && $5 == "fields/phi_small" { found = 1; bad = $7 != 0 || $11 != 1 }
    END { exit !(found && !bad) }' "$w/study.tsv" &&
    pass "the whole set is the reference (L1 = 0, coverage 1)" ||
    fail "whole set: $(grep $'^2\t2\t' "$w/study.tsv" | head -3)"
# One tracer a species: the cells it saw agree (each tracer keeps to its own plane here), but it
# saw only part of the reference's cells.
awk -F'\t' '$1 == 1 && $2 == 2 && $5 == "fields/phi_small" { found = 1; bad = !($11 < 0.9) }
    END { exit !(found && !bad) }' "$w/study.tsv" && pass "one tracer a species covers less" ||
    fail "one tracer: $(grep $'^1\t2\t' "$w/study.tsv" | head -3)"
grep -qP '^fields/phi_small\t2\t0\t1\t1$' "$w/out" &&
    pass "stdout: two tracers below 0.01 from 1 s (at 0.5 s too few cells seen)" ||
    fail "stdout: $(cat "$w/out")"
grep -qP '^fields/phi_small\t1\t[0-9.e-]+\t0\.[0-9]+\tnot reached$' "$w/out" &&
    pass "stdout: one tracer never below 0.01" || fail "stdout: $(cat "$w/out")"
for f in fields_phi_small profiles_z_phi_small projections_zy_phi_small fields_speed; do
    [ -s "$w/figs/record_time_$f.png" ] && [ -s "$w/figs/record_time_$f.provenance.txt" ] &&
        pass "figure $f" || fail "figure $f missing"
done

# expect_error NAME TEXT ARGS...: an error's exit (1 or 2, not a crash), the message holds TEXT,
# no table written.
expect_error() {
    local name=$1 text=$2
    shift 2
    rm -f "$w/bad.tsv"
    "$bin" "$@" >/dev/null 2>"$w/err"
    local rc=$?
    if { [ $rc -eq 1 ] || [ $rc -eq 2 ]; } && grep -qF -- "$text" "$w/err" && [ ! -e "$w/bad.tsv" ]; then
        pass "$name: exit $rc, says '$text'"
    else
        fail "$name: exit $rc: $(head -c 300 "$w/err")"
    fi
}
expect_error "more tracers than recordings" "no species has more than 2 recordings" \
    record-time "$w/ref.h5" --recording small="$w/s1.csv" --recording small="$w/s2.csv" \
    --tracers 3 -o "$w/bad.tsv"
expect_error "recordings the pept-fields way" "give the recordings with --recording" \
    --species small="$w/s1.csv" record-time "$w/ref.h5" --recording small="$w/s1.csv" \
    -o "$w/bad.tsv"
expect_error "the table over a recording" "would destroy the input" \
    record-time "$w/ref.h5" --recording small="$w/s1.csv" -o "$w/s1.csv"
cmp -s "$w/s1.csv" <(circle /dev/stdout 10 -6 1000) && pass "the recording is intact" ||
    fail "the recording was changed"
finish
