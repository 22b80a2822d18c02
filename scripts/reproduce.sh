#!/usr/bin/env bash
# The reproduction of the Letter (../shared/seed/; docs/reproduction.md): runs its cases, the
# scenarios of data-samples/scenarios/letter/, through `sim-tracer run` and each result through
# `sim-tracer analyse`, one case after another, resumably.
#
#   scripts/reproduce.sh [BUILD_DIR] [PATTERN]
#
#   BUILD_DIR  a build with sim-tracer (default build)
#   PATTERN    only the cases whose name matches this extended regular expression (default:
#              all); `scripts/reproduce.sh build --list` lists the cases in their order.
#
# Environment: REPRODUCE_DIR (default out/reproduce), REPRODUCE_THREADS (threads per run,
# default 1: the results are the same on any number), REPRODUCE_CHECKPOINT_MINUTES (default 10),
# REPRODUCE_DURATION (s recorded after settling, instead of the scenarios': to try the script,
# at least 3, since E(t) is analysed from t = 2 s; use another REPRODUCE_DIR for it).
#
# Each case is NAME (a scenario of letter/ and a seed): its run writes DIR/NAME.h5, with a
# checkpoint DIR/NAME.checkpoint.h5 every REPRODUCE_CHECKPOINT_MINUTES minutes and on SIGINT or
# SIGTERM; then `sim-tracer analyse` writes DIR/NAME.analysis.h5, DIR/NAME/ (figures) and
# DIR/NAME.analysis.txt (its table). Run again after an interruption, the script skips every
# case whose analysis exists, resumes a run from its checkpoint (the same result, bit for bit,
# as an uninterrupted run), and starts the others. Every command, its start, end, wall time and
# exit status go to DIR/log.tsv (tab-separated, one line per command).
#
# The cases, the main claims first (the run times are those of the scenarios' headers, one core):
#   segregation_F50 seeds 1-2   Fig. 6 left, 10 revolutions, ~40 min each
#   et_pentagram_F50, et_pentagon_F50, et_pentagram_F50_walls   Fig. 3, 5 revolutions, 5-10 min
#   segregation_F50 seed 3      Fig. 6 left's third seed
#   pept_F60                    Fig. 5's drum (Delta z = 24 mm, F = 60 %, 8 tracers a species),
#                               for scripts/reproduce-pept.sh, ~55 min
#   segregation_F50_wide        Fig. 6 left with Delta z = 22 mm a section (44 mm in all), ~80 min
#   et_*_F40, et_*_F60          Fig. 3's other fillings
#   segregation_F30 ... _F70    Fig. 6 right (F = 50 % is the seed 1 run above)
#   control_*                   the convex controls
#   *_tc0.1ms, *_e0.88          the sensitivity to the contact parameters
#   segregation_F{40,60,70}_seed{2,3}  Fig. 6 right's other seeds (one seed's R scatters by
#                               0.08 at 50 %: three seeds a filling to place the maximum)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
pattern=${2:-.}
sim=$build/bin/sim-tracer
scenarios=data-samples/scenarios/letter
dir=${REPRODUCE_DIR:-out/reproduce}
threads=${REPRODUCE_THREADS:-1}
every=${REPRODUCE_CHECKPOINT_MINUTES:-10}
duration=()
[ -z "${REPRODUCE_DURATION:-}" ] || duration=(--duration "$REPRODUCE_DURATION")

# NAME SCENARIO SEED [analyse options...], in the order they run. Every analysis starts E(t) at
# t = 2 s (half a revolution: the bed, at rest at the end of settling, takes about 0.4 s to start
# flowing; the centres of mass and R are taken from t = 0).
cases=(
    "segregation_F50_seed1 segregation_F50 1 --section pentagon"
    "segregation_F50_seed2 segregation_F50 2 --section pentagon"
    "et_pentagram_F50 et_pentagram_F50 1"
    "et_pentagon_F50 et_pentagon_F50 1"
    "et_pentagram_F50_walls et_pentagram_F50_walls 1"
    "segregation_F50_seed3 segregation_F50 3 --section pentagon"
    "pept_F60 pept_F60 1 --section pentagon"
    "segregation_F50_wide segregation_F50_wide 1 --section pentagon"
    "et_pentagram_F40 et_pentagram_F40 1"
    "et_pentagram_F60 et_pentagram_F60 1"
    "et_pentagon_F40 et_pentagon_F40 1"
    "et_pentagon_F60 et_pentagon_F60 1"
    "segregation_F30 segregation_F30 1 --section pentagon"
    "segregation_F40 segregation_F40 1 --section pentagon"
    "segregation_F60 segregation_F60 1 --section pentagon"
    "segregation_F70 segregation_F70 1 --section pentagon"
    "control_circle_square control_circle_square 1"
    "control_pentagon_square control_pentagon_square 1"
    "control_square_square45 control_square_square45 1"
    "segregation_F50_tc0.1ms segregation_F50_tc0.1ms 1 --section pentagon"
    "segregation_F50_e0.88 segregation_F50_e0.88 1 --section pentagon"
    "et_pentagram_F50_tc0.1ms et_pentagram_F50_tc0.1ms 1"
    "et_pentagram_F50_e0.88 et_pentagram_F50_e0.88 1"
    "et_pentagon_F50_tc0.1ms et_pentagon_F50_tc0.1ms 1"
    "et_pentagon_F50_e0.88 et_pentagon_F50_e0.88 1"
    "segregation_F40_seed2 segregation_F40 2 --section pentagon"
    "segregation_F60_seed2 segregation_F60 2 --section pentagon"
    "segregation_F70_seed2 segregation_F70 2 --section pentagon"
    "segregation_F40_seed3 segregation_F40 3 --section pentagon"
    "segregation_F60_seed3 segregation_F60 3 --section pentagon"
    "segregation_F70_seed3 segregation_F70 3 --section pentagon"
)

if [ "$pattern" = --list ]; then
    for c in "${cases[@]}"; do
        read -r name scenario seed _ <<<"$c"
        echo "$name: $scenarios/$scenario.toml, seed $seed"
    done
    exit 0
fi
[ -x "$sim" ] || { echo "reproduce: no $sim (build first: scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$dir"
log=$dir/log.tsv
source scripts/logged.sh

stopped=0
trap 'stopped=1' INT TERM
failed=()
for c in "${cases[@]}"; do
    [ "$stopped" = 0 ] || break
    read -r name scenario seed options <<<"$c"
    [[ $name =~ $pattern ]] || continue
    out=$dir/$name
    if [ -s "$out.analysis.h5" ]; then
        echo "reproduce: $name done ($out.analysis.h5)"
        continue
    fi
    if [ ! -s "$out.h5" ]; then
        run=("$sim" run "$scenarios/$scenario.toml" --seed "$seed" -o "$out.h5" --threads "$threads"
             --checkpoint "$out.checkpoint.h5" --checkpoint-every "$every" "${duration[@]}")
        if [ -s "$out.checkpoint.h5" ]; then
            echo "reproduce: $name resumed from $out.checkpoint.h5"
            run+=(--resume "$out.checkpoint.h5")
        else
            echo "reproduce: $name started"
        fi
        if ! logged "$name" "${run[@]}"; then
            # Interrupted (the checkpoint was written on the signal) or failed (the log says).
            [ "$stopped" = 1 ] && break
            failed+=("$name (run)")
            continue
        fi
        rm -f "$out.checkpoint.h5"
    fi
    # shellcheck disable=SC2086 # the analysis options are words
    if logged "$name" "$sim" analyse "$out.h5" -o "$out.analysis.h5" --png "$out" --start 2 $options \
        >"$out.analysis.txt"; then
        cat "$out.analysis.txt"
    else
        failed+=("$name (analyse)")
    fi
done
if [ "$stopped" = 1 ]; then
    echo "reproduce: interrupted; run it again to resume (log: $log)" >&2
    exit 130
fi
if [ ${#failed[@]} -gt 0 ]; then
    echo "reproduce: failed: ${failed[*]} (log: $log)" >&2
    exit 1
fi
echo "reproduce: every case selected is done (log: $log)"
