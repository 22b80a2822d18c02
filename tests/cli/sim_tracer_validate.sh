#!/usr/bin/env bash
# End-to-end test of `sim-tracer validate`: the DEM against its closed forms. The table on stdout
# and in --table (with its provenance), every relative error small (the free fall and the
# momentum to rounding), the figures written into --png's folder with their provenance, and a
# --png that is not a folder refused with no figure left.
#   tests/cli/sim_tracer_validate.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/sim-tracer
source "$2/tests/support/cli_checks.sh"

mkdir "$w/fig"
"$bin" validate --png "$w/fig" --table "$w/table.md" >"$w/out" 2>"$w/log"
rc=$?
[ $rc -eq 0 ] && pass "validate (exit 0)" || fail "validate: exit $rc: $(head -c 300 "$w/log")"

# The table: a header, a separator and one row per case, on stdout and in the file.
grep -q "^| case | expected | simulated | relative error |$" "$w/out" &&
    pass "table header" || fail "table header: $(head -2 "$w/out")"
rows=$(tail -n +3 "$w/out" | grep -c "^| ")
[ "$rows" -ge 20 ] && pass "table: $rows cases" || fail "table: only $rows cases"
head -n "$((rows + 2))" "$w/table.md" | cmp -s - "$w/out" &&
    pass "--table holds the printed table" || fail "--table differs from stdout"
grep -q "^program: sim-tracer validate" "$w/table.md" &&
    pass "--table carries the provenance" || fail "--table lacks the provenance"

# check_errors PATTERN LIMIT: every row whose case matches has a relative error below LIMIT.
check_errors() {
    local pattern=$1 limit=$2
    awk -F'|' -v pat="$pattern" -v lim="$limit" '
        NR > 2 && $2 ~ pat { n++; e = $5 + 0; if (!(e < lim)) { print "  " $2 ": " e; bad++ } }
        END { if (n == 0) { print "  no row matches " pat; exit 1 } exit bad > 0 }' "$w/out"
}
check_errors "." 5e-3 && pass "every relative error below 5e-3" || fail "an error above 5e-3"
check_errors "free fall" 1e-10 && pass "free fall to rounding" || fail "free fall"
check_errors "momentum" 1e-12 && pass "momentum conserved to rounding" || fail "momentum"
check_errors "rebound speed" 2e-3 && pass "rebound speeds within 2e-3" || fail "rebound speeds"
check_errors "energy" 1e-4 && pass "elastic gas: energy within 1e-4" || fail "elastic gas"

# The figures: PNG files with their provenance beside them.
for f in dem-bounce-overlap dem-bounce-force dem-restitution dem-rolling dem-energy \
    dem-free-fall dem-collision; do
    if [ "$(head -c 8 "$w/fig/$f.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] &&
        grep -q "sim-tracer validate" "$w/fig/$f.provenance.txt"; then
        pass "$f.png"
    else
        fail "$f.png or its provenance missing"
    fi
done

# --png must be a folder: exit 1, a clear message, nothing written.
touch "$w/file"
"$bin" validate --png "$w/file" >"$w/out2" 2>"$w/log2"
rc=$?
[ $rc -eq 1 ] && grep -q "not a folder" "$w/log2" && [ ! -s "$w/out2" ] &&
    pass "--png FILE refused (exit 1)" || fail "--png FILE: exit $rc: $(cat "$w/log2")"

finish
