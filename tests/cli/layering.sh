#!/usr/bin/env bash
# The layers of docs/architecture.md: core <- locate, forward, fields, sim <- studies <- apps. Each
# target's sources and headers include only their own target's headers and those of the targets
# below it; the CMake link lines declare no other edge. (The build refuses an include outside a
# target's include roots; this also catches a link line that would open one.)
#   layering.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -euo pipefail
src=$2
declare -A allowed=(
    [core]=""
    [locate]="core"
    [forward]="core"
    [fields]="core"
    [sim]="core"
    [studies]="core locate forward fields sim"
)
bad=0
for target in "${!allowed[@]}"; do
    if [ "$target" = sim ]; then dir=$src/sim; else dir=$src/lib/$target; fi
    [ -d "$dir" ] || continue
    ok=" $target ${allowed[$target]} "
    while IFS= read -r line; do
        file=${line%%:*}
        used=$(sed -E 's/.*#include "peptkit\/([a-z]+)\/.*/\1/' <<<"$line")
        if [[ "$ok" != *" $used "* ]]; then
            echo "backward edge: $file includes peptkit/$used/ (allowed for $target:${allowed[$target]:- none})"
            bad=1
        fi
    done < <(grep -rnE '#include "peptkit/[a-z]+/' "$dir" || true)
    # The link line: peptkit::X named in the target's CMakeLists.txt.
    for used in $(grep -oE 'peptkit::[a-z]+' "$dir/CMakeLists.txt" | sed 's/peptkit:://' | sort -u); do
        if [[ "$ok" != *" $used "* ]]; then
            echo "backward edge: $dir/CMakeLists.txt links peptkit::$used"
            bad=1
        fi
    done
done
[ $bad -eq 0 ] && echo "layering: every include and link follows the layers"
exit $bad
