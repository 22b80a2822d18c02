#!/usr/bin/env bash
# The layers of docs/architecture.md: core <- locate, forward, fields, plot, sim <- studies,
# fields_figures, sim_figures, sim_analysis <- apps (lib/ never depends on sim/; fields and
# plot know nothing of each other). Each target's sources and headers include
# only their own target's headers and those of the targets below it; the CMake link lines declare no other edge. (The build refuses an include outside a
# target's include roots; this also catches a link line that would open one.)
# Namespaces equal targets (peptkit_app's too): every `namespace peptkit...` a target's files
# open is peptkit::TARGET or one inside it, and every strong symbol (functions and objects) of
# its static library is in peptkit::TARGET (nm). Inline and template code is checked by the
# first half only, and a declaration outside any namespace in a header by neither (review).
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
    [app]="core"
)
# target_dir TARGET, target_lib TARGET BIN_DIR: a target's folder and its static library.
target_dir() {
    case $1 in
        sim) echo "$src/sim" ;;
        sim_figures) echo "$src/sim/figures" ;;
        sim_analysis) echo "$src/sim/analysis" ;;
        app) echo "$src/apps/common" ;;
        *) echo "$src/lib/$1" ;;
    esac
}
target_lib() {
    case $1 in
        sim) echo "$2/../sim/libpeptkit_sim.a" ;;
        sim_figures | sim_analysis) echo "$2/../sim/${1#sim_}/libpeptkit_$1.a" ;;
        app) echo "$2/../apps/common/libpeptkit_app.a" ;;
        *) echo "$2/../lib/$1/libpeptkit_$1.a" ;;
    esac
}
bad=0
for target in "${!allowed[@]}"; do
    dir=$(target_dir "$target")
    if [ ! -d "$dir" ]; then
        echo "layering: the folder of target $target, $dir, is missing"
        bad=1
        continue
    fi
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
    dir=$(target_dir "$target")
    lib=$(target_lib "$target" "$bin")
    [ -d "$dir" ] || continue  # said above
    skip=()
    [ "$target" = sim ] && skip=(--exclude-dir=figures --exclude-dir=analysis)
    while IFS= read -r line; do
        echo "namespace outside the target: ${line%%:*:*} opens ${line#*:*:} (expected peptkit::$target)"
        bad=1
    done < <(grep -rnE "${skip[@]}" '^\s*(inline\s+)?namespace\s+peptkit(::[A-Za-z0-9_:]+)?\s*(\{|$)' "$dir" |
             grep -vE ":\s*(inline\s+)?namespace\s+peptkit::$target(::[A-Za-z0-9_:]+)?\s*(\{|$)" || true)
    if [ ! -f "$lib" ]; then
        echo "layering: $lib not found (is $bin a build's bin/ folder?)"
        bad=1
        continue
    fi
    if ! symbols=$(nm -C --defined-only -g "$lib"); then
        echo "layering: nm could not read $lib"
        bad=1
        continue
    fi
    while IFS= read -r symbol; do
        echo "symbol outside the target: $(basename "$lib") defines $symbol (expected peptkit::$target::)"
        bad=1
    done < <(awk '$2 ~ /^[TDBR]$/' <<<"$symbols" |
             sed -E 's/^[0-9a-f]+ [A-Za-z] //; s/^(vtable|typeinfo|typeinfo name|VTT|guard variable) for //' |
             grep -vE "^(peptkit::$target::|DW\.ref\.)" | sort -u | head -20)
done
[ $bad -eq 0 ] && echo "layering: every include and link follows the layers; every namespace and symbol is its target's"
exit $bad
