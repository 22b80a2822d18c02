#!/usr/bin/env bash
# Every public header of the checked layers is included by a test: some file of tests/unit,
# tests/support or tests/fuzz has its #include "peptkit/...", or tests/public_header_exemptions.txt
# lists it with a reason ("peptkit/x/y.hpp  # why"). An exemption for a header that is gone or
# that a test now includes is refused too, so that the list stays short. The layers checked: the
# DEM's (sim, sim_analysis, sim_figures); the others join as their headers get their tests.
#   public_headers.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -euo pipefail
src=$2
roots=("$src/sim/include" "$src/sim/analysis/include" "$src/sim/figures/include")
exemptions=$src/tests/public_header_exemptions.txt
tests=("$src/tests/unit" "$src/tests/support" "$src/tests/fuzz")
included() { grep -rqF "#include \"$1\"" "${tests[@]}"; }
declare -A exempt=()
while IFS= read -r line; do
    header=${line%%#*}
    header=${header//[[:space:]]/}
    [ -n "$header" ] || continue
    if [[ "$line" != *"#"?* ]]; then
        echo "$exemptions: $header has no reason"
        exit 1
    fi
    exempt[$header]=1
done <"$exemptions"
bad=0
found=()
for root in "${roots[@]}"; do
    while IFS= read -r file; do
        header=${file#"$root"/}
        found+=("$header")
        if ! included "$header" && [ -z "${exempt[$header]:-}" ]; then
            echo "no test includes $header (a test, or a line in tests/public_header_exemptions.txt)"
            bad=1
        fi
    done < <(find "$root" -name '*.hpp' | sort)
done
for header in "${!exempt[@]}"; do
    if included "$header"; then
        echo "$header is exempt but a test includes it: drop it from the exemptions"
        bad=1
    fi
    if [[ " ${found[*]} " != *" $header "* ]] && [[ $header == peptkit/sim* ]]; then
        echo "$header is exempt but is no public header"
        bad=1
    fi
done
exit $bad
