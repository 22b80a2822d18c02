// Time of HDBSCAN (peptkit::locate::HdbscanWorkspace::cluster) on one thread, by number of points.
//
// Data: two Gaussian blobs (sigma 1 mm per axis, centres 20 mm apart), 40 % of the points each,
// and 20 % noise uniform in a 100 mm box around them; fixed seed. allow_single_cluster off. The
// workspace is reused from call to call, as in a pipeline.
//   BM_Hdbscan: min_cluster_size = n / 10, min_samples = 0 (the same): k a fixed share of n, as
//     PEPT-ML sets it (the brute force; O(n^2));
//   BM_HdbscanFewNeighbours: min_cluster_size = n / 10, min_samples = 10: few neighbours (the
//     automatic choice takes the k-d tree from 3640 points: hdbscan_kd_tree.hpp, kd_tree_pays);
//   BM_HdbscanFewNeighboursBruteForce, BM_HdbscanFewNeighboursKdTree: the same, each search
//     forced (HdbscanSearch), for the crossover.
//
// Counters: clusters (found; 2 expected) and noise_share (points labelled -1; about 0.2), a check
// that the clustering did what it should; items_per_second = points per second.
//
// Run: build/bench/bench_hdbscan --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "peptkit/locate/hdbscan.hpp"

namespace {

struct Points {
    std::vector<double> x, y, z;
};

Points two_blobs(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> box(-50.0, 50.0);
    Points p;
    const std::size_t noise = n / 5;
    for (std::size_t i = 0; i < n; ++i) {
        if (i < noise) {
            p.x.push_back(box(rng));
            p.y.push_back(box(rng));
            p.z.push_back(box(rng));
        } else {
            double cx = i % 2 == 0 ? -10.0 : 10.0;
            p.x.push_back(cx + gauss(rng));
            p.y.push_back(gauss(rng));
            p.z.push_back(gauss(rng));
        }
    }
    return p;
}

void run(benchmark::State& state, std::size_t min_samples,
         peptkit::locate::HdbscanSearch search = peptkit::locate::HdbscanSearch::automatic) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const Points p = two_blobs(n, 20260214);
    peptkit::locate::HdbscanOptions options;
    options.min_cluster_size = n / 10;
    options.min_samples = min_samples;
    options.search = search;
    peptkit::locate::HdbscanWorkspace workspace;
    peptkit::locate::HdbscanResult result;
    for (auto _ : state) {
        workspace.cluster(p.x, p.y, p.z, options, result);
        benchmark::DoNotOptimize(result.labels.data());
    }
    std::size_t noise = 0;
    for (auto l : result.labels) noise += l < 0;
    state.counters["clusters"] = static_cast<double>(result.clusters);
    state.counters["noise_share"] = static_cast<double>(noise) / static_cast<double>(n);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void BM_Hdbscan(benchmark::State& state) {
    run(state, 0);
}
void BM_HdbscanFewNeighbours(benchmark::State& state) {
    run(state, 10);
}
void BM_HdbscanFewNeighboursBruteForce(benchmark::State& state) {
    run(state, 10, peptkit::locate::HdbscanSearch::brute_force);
}
void BM_HdbscanFewNeighboursKdTree(benchmark::State& state) {
    run(state, 10, peptkit::locate::HdbscanSearch::kd_tree);
}

BENCHMARK(BM_Hdbscan)
    ->Arg(200)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(5000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HdbscanFewNeighbours)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(5000)
    ->Arg(20000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HdbscanFewNeighboursBruteForce)->Arg(2000)->Arg(5000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HdbscanFewNeighboursKdTree)->Arg(2000)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
