#!/usr/bin/env bash
# The Letter's PEPT figures through the PEPT pipeline (docs/reproduction.md, "Through the PEPT
# pipeline"): the tracers of a composite run (data-samples/scenarios/letter/pept_F60.toml, run
# by scripts/reproduce.sh) recorded by the scanner model, located, mapped, and compared with the
# simulation's own maps; then how long one must record.
#
#   scripts/reproduce-pept.sh [BUILD_DIR] [RUN.h5] [OUT_DIR]
#
#   BUILD_DIR  a build with sim-tracer, pept-locate and pept-fields (default build)
#   RUN.h5     a `sim-tracer run` output with tracers and snapshots (default
#              out/reproduce/pept_F60.h5)
#   OUT_DIR    default out/reproduce/pept
#
# Environment: PEPT_ACTIVITY (MBq per tracer, default 10), PEPT_CELL (mm, default 2),
# PEPT_THREADS (default 1), PEPT_DURATION (s of each recording, default all of the run).
#
# Steps, each skipped when its output exists (so the script resumes after an interruption),
# each command, its start, end, wall time and exit status logged to OUT_DIR/log.tsv:
#  1. the references on one grid over the drum (x, y within +-60 mm; z over the sections):
#     eulerian.h5, every particle of every snapshot (`pept-fields --snapshots`: the Eulerian
#     truth of phi_S; no velocities), and true_tracks.h5, the tracers' own tracks (`pept-fields
#     RUN.h5`: velocities from the simulation);
#  2. each tracer alone, as a PEPT experiment records one: its LORs from `sim-tracer lors
#     --tracer K` in the ADAC Forte (default placement: the drum's centre at the field of
#     view's centre, its axis along the heads' normal), the drum as the scattering medium (a
#     Perspex cylinder of 65 mm radius and 34 mm, the bed as glass at a third of its density
#     inside), located by pept-locate (Birmingham, its defaults), scored against its track
#     (`sim-tracer score`); the LOR file is removed once located (about 2.6 million LORs, 150 MB
#     a tracer); loc/tracer_K.csv and loc/tracer_K.score kept;
#  3. two tracers at once (the first of each species), located together by PEPT-ML
#     (`--method pept-ml --max-tracers 2`), scored per tracer (pept_ml.score: coverage, error,
#     label switches), mapped with each label's species from the score (pept_ml.h5) and compared
#     with the true tracks' map (compare_pept_ml_true_tracks.txt; the true tracks are of all the
#     tracers, so the difference includes what two tracers did not see);
#  4. pept.h5: the map of every tracer's locations, by species (`--origin` the field of view's
#     centre), with its figures; compared with eulerian.h5 and true_tracks.h5 (compare_*.txt);
#  5. each section apart (sections/pept_NAME.h5, sections/true_tracks_NAME.h5 and their
#     figures): the x-y velocity field of the convex and of the concave half, and the flowing
#     layer's inclination in each (the summary in sections/*.txt);
#  6. `pept-fields record-time`: L1 and coverage against the recorded time for 1, 2, 4, ... all
#     tracers a species, against eulerian.h5 (phi_S) and true_tracks.h5 (phi_S and speed):
#     record_time_*.tsv, record_time_*.txt (the answer), record_time_*/ (figures).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
run=${2:-out/reproduce/pept_F60.h5}
dir=${3:-out/reproduce/pept}
bin=$build/bin
activity=${PEPT_ACTIVITY:-10}
cell=${PEPT_CELL:-2}
threads=${PEPT_THREADS:-1}
duration=()
[ -z "${PEPT_DURATION:-}" ] || duration=(--duration "$PEPT_DURATION")
for p in sim-tracer pept-locate pept-fields; do
    [ -x "$bin/$p" ] || { echo "reproduce-pept: no $bin/$p (build first: scripts/setup.sh)" >&2; exit 2; }
done
[ -s "$run" ] || { echo "reproduce-pept: no $run (run scripts/reproduce.sh build '^pept_F60\$' first)" >&2; exit 2; }
command -v h5dump >/dev/null || { echo "reproduce-pept: h5dump (Debian's hdf5-tools) is needed" >&2; exit 2; }
mkdir -p "$dir/loc"
log=$dir/log.tsv
source scripts/logged.sh

# dataset FILE PATH: the values of an HDF5 dataset, comma-separated (strings unquoted).
dataset() {
    h5dump -y -w 0 -d "$2" "$1" | awk '/DATA \{/ { f = 1; next } f && /\}/ { exit } f' |
        tr -d ' \n"'
}
species_of=$(dataset "$run" /particles/tracers/species)
names=$(dataset "$run" /parameters/species_name)
bounds=$(dataset "$run" /parameters/section_bounds)
IFS=, read -r -a species_of <<<"$species_of"
IFS=, read -r -a names <<<"$names"
IFS=, read -r -a zb <<<"$bounds"
IFS=, read -r -a diameters <<<"$(dataset "$run" /parameters/species_diameter)"
# phi_S's small species: the one of the smallest diameter (pept-fields would otherwise take the
# first species given for locations files, which state no diameters).
small=${names[0]}
smallest=${diameters[0]}
for ((s = 1; s < ${#names[@]}; ++s)); do
    if awk -v a="${diameters[$s]}" -v b="$smallest" 'BEGIN { exit !(a < b) }'; then
        small=${names[$s]}
        smallest=${diameters[$s]}
    fi
done
z0=${zb[0]}
z1=${zb[${#zb[@]} - 1]}
grid=(--bounds "-60:60,-60:60,$z0:$z1" --cell "$cell")
tracers=${#species_of[@]}
echo "reproduce-pept: $run: $tracers tracers (species ${names[*]}; small: $small), z from $z0 to $z1 mm"
# The field of view's centre of the Forte at its default separation (600 mm): where
# `sim-tracer lors` puts the track's origin; the drum frame's origin for pept-fields.
origin=(--origin 190,255,300)
medium=(--medium cylinder:radius=65,length=34,material=perspex
        --medium "cylinder:radius=59.5,length=$(awk -v a="$z0" -v b="$z1" 'BEGIN { print b - a }'),material=glass,fill=0.3")

# 1. The references.
[ -s "$dir/eulerian.h5" ] || logged eulerian "$bin/pept-fields" --snapshots "$run" "${grid[@]}" \
    -o "$dir/eulerian.h5" --png "$dir/eulerian" --threads "$threads" -q
[ -s "$dir/true_tracks.h5" ] || logged true_tracks "$bin/pept-fields" "$run" "${grid[@]}" \
    -o "$dir/true_tracks.h5" --png "$dir/true_tracks" --threads "$threads" -q

# 2. Each tracer alone.
species_args=()
recordings=()
for ((k = 0; k < tracers; ++k)); do
    name=${names[${species_of[$k]}]}
    loc=$dir/loc/tracer_$k.csv
    if [ ! -s "$loc" ]; then
        lors=$dir/loc/tracer_$k.lors.h5
        logged "lors $k" "$bin/sim-tracer" lors "$run" --tracer "$k" --activity "$activity" \
            --seed $((k + 1)) "${medium[@]}" "${duration[@]}" -o "$lors" --threads "$threads" -q
        logged "locate $k" "$bin/pept-locate" "$lors" -o "$loc" --threads "$threads" -q
        logged "score $k" "$bin/sim-tracer" score "$loc" "$run" --tracer "$k" >"$dir/loc/tracer_$k.score"
        rm -f "$lors" "$lors".truth*
    fi
    species_args+=(--species "$name=$loc")
    recordings+=(--recording "$name=$loc")
done

# 3. Two tracers at once, located together by PEPT-ML: the first tracer of each species.
first=()
for ((s = 0; s < ${#names[@]}; ++s)); do
    for ((k = 0; k < tracers; ++k)); do
        if [ "${species_of[$k]}" = "$s" ]; then first+=("$k"); break; fi
    done
done
if [ ${#first[@]} -ge 2 ] && [ ! -s "$dir/pept_ml.h5" ]; then
    pair=$(IFS=,; echo "${first[*]}")
    lors=$dir/loc/pept_ml.lors.h5
    logged "lors $pair" "$bin/sim-tracer" lors "$run" --tracer "$pair" --activity "$activity" \
        --seed 101 "${medium[@]}" "${duration[@]}" -o "$lors" --threads "$threads" -q
    logged "pept-ml $pair" "$bin/pept-locate" "$lors" --method pept-ml --max-tracers ${#first[@]} \
        -o "$dir/loc/pept_ml.csv" --threads "$threads" -q
    rm -f "$lors"
    logged "score $pair" "$bin/sim-tracer" score "$dir/loc/pept_ml.csv" "$run" --tracer "$pair" \
        >"$dir/pept_ml.score"
    # Each label's species: the species of the tracer the score matched it to.
    label_species=$(awk -v pair="$pair" -v species="$(IFS=,; echo "${species_of[*]}")" \
        -v names="$(IFS=,; echo "${names[*]}")" '
        BEGIN { split(pair, p, ","); split(species, s, ","); split(names, n, ",") }
        $1 ~ /^tracer=[0-9]+$/ {
            k = substr($1, 8) + 1
            split(substr($2, 8), labels, ",")
            for (i in labels) if (labels[i] != "") out = out (out ? "," : "") labels[i] "=" n[s[p[k] + 1] + 1]
        }
        END { print out }' "$dir/pept_ml.score")
    logged "pept-ml map" "$bin/pept-fields" "$dir/loc/pept_ml.csv" --label-species "$label_species" \
        --small "$small" "${origin[@]}" "${grid[@]}" -o "$dir/pept_ml.h5" --png "$dir/pept_ml" \
        --threads "$threads" -q
    logged "compare pept-ml" "$bin/pept-fields" compare "$dir/true_tracks.h5" "$dir/pept_ml.h5" \
        >"$dir/compare_pept_ml_true_tracks.txt"
fi

# 4. The PEPT map of every tracer, and its comparisons.
if [ ! -s "$dir/pept.h5" ]; then
    logged pept_map "$bin/pept-fields" "${species_args[@]}" --small "$small" "${origin[@]}" "${grid[@]}" \
        -o "$dir/pept.h5" --png "$dir/pept" --threads "$threads" -q
fi
# The tracers' own maps against the bed's: the sampling error of a few tracers, without the camera.
[ -s "$dir/compare_true_tracks_eulerian.txt" ] ||
    logged "compare true_tracks eulerian" "$bin/pept-fields" compare "$dir/eulerian.h5" \
        "$dir/true_tracks.h5" >"$dir/compare_true_tracks_eulerian.txt"
for ref in eulerian true_tracks; do
    [ -s "$dir/compare_$ref.txt" ] ||
        logged "compare $ref" "$bin/pept-fields" compare "$dir/$ref.h5" "$dir/pept.h5" \
            -o "$dir/compare_$ref.h5" --png "$dir/compare_$ref" >"$dir/compare_$ref.txt"
done

# 5. Each section apart (the Letter's x-y velocity fields of the convex and the concave halves):
# the PEPT map and the true tracks' map over its z range, with the flowing layer's inclination.
IFS=, read -r -a sections <<<"$(dataset "$run" /parameters/section_name)"
mkdir -p "$dir/sections"
for ((c = 0; c < ${#sections[@]}; ++c)); do
    box=(--bounds "-60:60,-60:60,${zb[$((2 * c))]}:${zb[$((2 * c + 1))]}" --cell "$cell")
    for source in pept true_tracks; do
        out=$dir/sections/${source}_${sections[$c]}
        [ -s "$out.h5" ] && continue
        if [ "$source" = pept ]; then
            inputs=("${species_args[@]}" --small "$small" "${origin[@]}")
        else
            inputs=("$run")
        fi
        logged "$source ${sections[$c]}" "$bin/pept-fields" "${inputs[@]}" "${box[@]}" \
            -o "$out.h5" --png "$out" --threads "$threads" 2>"$out.txt"
    done
done
grep -H "flowing layer" "$dir"/sections/*.txt || true

# 6. How long one must record.
for ref in eulerian true_tracks; do
    [ -s "$dir/record_time_$ref.txt" ] ||
        logged "record-time $ref" "$bin/pept-fields" record-time "$dir/$ref.h5" "${recordings[@]}" \
            "${origin[@]}" --small "$small" -o "$dir/record_time_$ref.tsv" \
            --png "$dir/record_time_$ref" --threads "$threads" >"$dir/record_time_$ref.txt"
    cat "$dir/record_time_$ref.txt"
done
echo "reproduce-pept: done (log: $log)"
