#!/usr/bin/env bash
# The layers of docs/architecture.md: core <- locate, forward, fields, plot, sim <- studies,
# fields_figures, sim_figures, sim_analysis <- apps (lib/ never depends on sim/; fields and
# plot know nothing of each other). Each target's sources and headers include
# only their own target's headers and those of the targets below it; the CMake link lines declare no other edge. (The build refuses an include outside a
# target's include roots; this also catches a link line that would open one.)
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
[ $bad -eq 0 ] && echo "layering: every include and link follows the layers"
exit $bad
