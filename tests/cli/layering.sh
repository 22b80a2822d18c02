#!/usr/bin/env bash
# The layers of docs/architecture.md: core <- locate, forward, fields, plot, sim <- studies,
# fields_figures, sim_figures, sim_analysis <- apps (lib/ never depends on sim/; fields and
# plot know nothing of each other). Each target's sources and headers include
# only their own target's headers and those of the targets below it; the CMake link lines declare no other edge. (The build refuses an include outside a
# target's include roots; this also catches a link line that would open one.)
# Namespaces equal targets: what a target declares is in peptkit::TARGET (its namespace lines and
# its library's symbols).
#   layering.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -euo pipefail
src=$2
declare -A allowed=(
    [core]=""
    [locate]="core"
    [forward]="core"
    [fields]="core"
    [plot]="core"
    [sim]="core"
    [fields_figures]="core fields plot"
    [studies]="core locate forward fields plot"
    [sim_figures]="core sim plot"
    [sim_analysis]="core sim plot"
)
bad=0
for target in "${!allowed[@]}"; do
    case $target in
        sim) dir=$src/sim ;;
        sim_figures) dir=$src/sim/figures ;;
        sim_analysis) dir=$src/sim/analysis ;;
        *) dir=$src/lib/$target ;;
    esac
    [ -d "$dir" ] || continue
    # sim's own files only: its figures and its analysis are targets of their own, one layer up.
    skip=()
    [ "$target" = sim ] && skip=(--exclude-dir=figures --exclude-dir=analysis)
    ok=" $target ${allowed[$target]} "
    while IFS= read -r line; do
        file=${line%%:*}
        used=$(sed -E 's/.*#include "peptkit\/([a-z_]+)\/.*/\1/' <<<"$line")
        if [[ "$ok" != *" $used "* ]]; then
            echo "backward edge: $file includes peptkit/$used/ (allowed for $target:${allowed[$target]:- none})"
            bad=1
        fi
    done < <(grep -rnE "${skip[@]}" '#include "peptkit/[a-z_]+/' "$dir" || true)
    # The link line: peptkit::X named in the target's CMakeLists.txt.
    for used in $(grep -oE 'peptkit::[a-z_]+' "$dir/CMakeLists.txt" | sed 's/peptkit:://' | sort -u); do
        if [[ "$ok" != *" $used "* ]]; then
            echo "backward edge: $dir/CMakeLists.txt links peptkit::$used"
            bad=1
        fi
    done
done
# Namespaces equal targets: every namespace a target's files open under peptkit is
# peptkit::TARGET or one inside it, and every function and object the target's library defines
# (its strong symbols) is in peptkit::TARGET.
bin=$1
for target in "${!allowed[@]}"; do
    case $target in
        sim) dir=$src/sim; lib=$bin/../sim/libpeptkit_sim.a ;;
        sim_figures) dir=$src/sim/figures; lib=$bin/../sim/figures/libpeptkit_sim_figures.a ;;
        sim_analysis) dir=$src/sim/analysis; lib=$bin/../sim/analysis/libpeptkit_sim_analysis.a ;;
        *) dir=$src/lib/$target; lib=$bin/../lib/$target/libpeptkit_$target.a ;;
    esac
    [ -d "$dir" ] || continue
    skip=()
    [ "$target" = sim ] && skip=(--exclude-dir=figures --exclude-dir=analysis)
    while IFS= read -r line; do
        echo "namespace outside the target: ${line%%:*:*} opens ${line#*:*:} (expected peptkit::$target)"
        bad=1
    done < <(grep -rnE "${skip[@]}" '^\s*namespace peptkit(::[a-z_:]+)?\s*\{' "$dir" |
             grep -vE ":\s*namespace peptkit::$target(::[a-z_:]+)?\s*\{" || true)
    if [ -f "$lib" ] && command -v nm >/dev/null; then
        while IFS= read -r symbol; do
            echo "symbol outside the target: $(basename "$lib") defines $symbol (expected peptkit::$target::)"
            bad=1
        done < <(nm -C --defined-only -g "$lib" 2>/dev/null | awk '$2 ~ /^[TDBR]$/' |
                 sed -E 's/^[0-9a-f]+ [A-Za-z] //; s/^(vtable|typeinfo|typeinfo name|VTT|guard variable) for //' |
                 grep -vE "^(peptkit::$target::|DW\.ref\.)" | sort -u | head -20)
    elif [ ! -f "$lib" ]; then
        echo "layering: $lib not found (is $bin a build's bin/ folder?)"
        bad=1
    fi
done
[ $bad -eq 0 ] && echo "layering: every include and link follows the layers; every namespace and symbol is its target's"
exit $bad
