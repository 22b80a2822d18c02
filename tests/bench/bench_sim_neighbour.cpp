// Time of a rebuild of the DEM's neighbour list (peptkit::sim::NeighbourList::build) at the
// packing of a drum's bed, and of the rebuild test run every step (needs_rebuild).
//
// Packing: spheres of diameter d = 3 mm (glass beads) on a face-centred cubic lattice spread to
// a solid fraction of 0.55 (nearest-neighbour distance d (0.7405 / 0.55)^(1/3) = 1.104 d),
// each moved by a uniform jitter of +-0.05 d per axis (fixed seed), the first N lattice sites of
// a cube of cubic cells, numbered in random order; skin 0.1 d. Open, or periodic along z with the
// period of the cube. Each timed build follows one on the same positions, so it carries every
// history over, as a rebuild in a run does.
//
// Grid: N = 3,000, 20,000, 100,000 x 1 and 2 OpenMP threads.
// Counters: pairs_per_particle (list entries / N), items_per_second = particles per second.
//
// Run: build/bench/bench_sim_neighbour --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "peptkit/sim/neighbour_list.hpp"

namespace {

constexpr double diameter = 3e-3;  // m
constexpr double skin = 0.1 * diameter;

struct Bed {
    Eigen::Matrix3Xd position;
    Eigen::VectorXd radius;
    double period;  // m, the cube's edge (for the periodic case)
};

Bed make_bed(std::size_t n) {
    const double spacing = diameter * std::cbrt(0.7405 / 0.55);  // nearest neighbours
    const double a = spacing * std::sqrt(2.0);                   // the cubic cell's edge
    const auto cells = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n) / 4.0)));
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> jitter(-0.05 * diameter, 0.05 * diameter);
    Bed bed;
    bed.position.resize(3, static_cast<Eigen::Index>(n));
    bed.radius = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), 0.5 * diameter);
    bed.period = cells * a;
    Eigen::Index i = 0;
    for (int z = 0; z < cells && i < bed.radius.size(); ++z) {
        for (int y = 0; y < cells && i < bed.radius.size(); ++y) {
            for (int x = 0; x < cells && i < bed.radius.size(); ++x) {
                for (int b = 0; b < 4 && i < bed.radius.size(); ++b, ++i) {
                    bed.position.col(i) << (x + basis[b][0]) * a + jitter(rng),
                        (y + basis[b][1]) * a + jitter(rng), (z + basis[b][2]) * a + jitter(rng);
                    // Wrapped into [0, period), as the integrator keeps them.
                    bed.position(2, i) -= bed.period * std::floor(bed.position(2, i) / bed.period);
                }
            }
        }
    }
    // Indices in random order: in a drum that has turned a while, a particle's index says
    // nothing of where it is.
    std::vector<Eigen::Index> order(n);
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::shuffle(order.begin(), order.end(), rng);
    const Eigen::Matrix3Xd sorted = bed.position;
    for (std::size_t k = 0; k < n; ++k)
        bed.position.col(order[k]) = sorted.col(static_cast<Eigen::Index>(k));
    return bed;
}

void run_build(benchmark::State& state, bool periodic) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const int threads = static_cast<int>(state.range(1));
    const Bed bed = make_bed(n);
    const double period = periodic ? bed.period : 0.0;
    omp_set_num_threads(threads);
    peptkit::sim::NeighbourList list(skin);
    list.build(bed.position, bed.radius, period);
    for (auto _ : state) {
        list.build(bed.position, bed.radius, period);
        benchmark::DoNotOptimize(list.partner().data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
    state.counters["pairs_per_particle"] =
        static_cast<double>(list.pairs()) / static_cast<double>(n);
}

void BM_build_open(benchmark::State& state) {
    run_build(state, false);
}
void BM_build_periodic_z(benchmark::State& state) {
    run_build(state, true);
}

void BM_needs_rebuild(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const Bed bed = make_bed(n);
    peptkit::sim::NeighbourList list(skin);
    list.build(bed.position, bed.radius, bed.period);
    for (auto _ : state) benchmark::DoNotOptimize(list.needs_rebuild(bed.position));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void grid(benchmark::internal::Benchmark* b) {
    for (const int n : {3000, 20000, 100000}) {
        for (const int t : {1, 2}) b->Args({n, t});
    }
    b->ArgNames({"N", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_build_open)->Apply(grid);
BENCHMARK(BM_build_periodic_z)->Apply(grid);
BENCHMARK(BM_needs_rebuild)->Arg(100000)->ArgName("N")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
