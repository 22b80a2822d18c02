#!/usr/bin/env bash
# Compares a Google Benchmark program of this tree with the same program built from another
# commit, in interleaved runs pinned to one core: on a machine whose speed drifts (shared
# virtual machines drift by 20-30 % over minutes) the ratio of interleaved runs is what can be
# trusted, not a figure measured alone. Prints, for each benchmark, the best items/s of each
# side over the rounds and their ratio.
#
#   scripts/bench-compare.sh REF [PROGRAM] [FILTER] [ROUNDS]
#
#   REF      a commit, tag or branch (built once in out/compare/REF/, a git worktree)
#   PROGRAM  a benchmark program (default bench_forward)
#   FILTER   --benchmark_filter regular expression (default: all)
#   ROUNDS   rounds of alternating runs (default 3)
#
# This tree is built in build-bench/ (Release). Example:
#   scripts/bench-compare.sh a345204 bench_forward 'ForteDefault10MBq$' 5
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
ref=$1
program=${2:-bench_forward}
filter=${3:-.}
rounds=${4:-3}
sha=$(git rev-parse --short "$ref^{commit}") || { echo "bench-compare: no commit $ref" >&2; exit 2; }
tree=out/compare/$sha
if [ ! -d "$tree" ]; then
    mkdir -p out/compare
    git worktree add --detach "$tree" "$sha" >/dev/null
fi
build() {  # source dir, build dir
    cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DPEPTKIT_BENCHMARKS=ON >/dev/null
    cmake --build "$2" -j"$(nproc)" --target "$program" >/dev/null
}
echo "building $program at $sha and in this tree ..." >&2
build "$tree" "$tree/build"
build . build-bench
theirs=$tree/build/bench/$program
ours=build-bench/bench/$program
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for ((r = 1; r <= rounds; r++)); do
    for side in theirs ours; do
        bin=$theirs
        [ "$side" = ours ] && bin=$ours
        "${pin[@]}" "$bin" --benchmark_filter="$filter" --benchmark_min_time=1 2>/dev/null |
            awk -v side="$side" '/items_per_second=/ && !/_(mean|median|stddev|cv) / { for (i = 1; i <= NF; i++) if ($i ~ /^items_per_second=/) {
                v = substr($i, 18); f = 1; if (v ~ /k\/s$/) f = 1e-3; if (v ~ /G\/s$/) f = 1e3;
                sub(/[kMG]?\/s$/, "", v); print side, $1, v * f } }' >>"$results"
    done
    echo "round $r of $rounds done" >&2
done
echo "| benchmark | $sha (M items/s) | this tree (M items/s) | ratio |"
echo "|---|---|---|---|"
awk '{ k = $2; if ($3 > best[$1, k]) best[$1, k] = $3; names[k] = 1 }
     END { for (k in names) printf "| %s | %.3f | %.3f | %.2f |\n", k, best["theirs", k],
           best["ours", k], (best["theirs", k] > 0 ? best["ours", k] / best["theirs", k] : 0) }' \
    "$results" | sort
