// Throughput of the velocity fit (peptkit::fields::fit_velocities), in locations per second:
// one tracer path of 1,000,000 locations (a noisy circle, jittered times about 1 ms apart), the
// window and degree of the grid below, on 1 and 2 OpenMP threads, by the normal equations (the
// default, method 0) and by GSL's QR for every window (the reference, method 1). For the
// whole-process figure of pept-fields (a 10-million-location file), this is the part that fits
// velocities.
//
// Run: build/bench/bench_fields_velocity_fit --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "peptkit/fields/velocity_fit.hpp"

namespace {

using namespace peptkit::fields;

const TracerPath& circle_path() {
    static const TracerPath path = [] {
        TracerPath p;
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> jitter(-0.3, 0.3);
        std::normal_distribution<double> noise(0.0, 0.5);
        const std::size_t n = 1000000;
        for (std::size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) + jitter(rng);
            p.t.push_back(t);
            p.x.push_back(50 * std::cos(t / 160) + noise(rng));
            p.y.push_back(50 * std::sin(t / 160) + noise(rng));
            p.z.push_back(noise(rng));
        }
        return p;
    }();
    return path;
}

void BM_FitVelocities(benchmark::State& state) {
    VelocityFitOptions o;
    o.window = static_cast<std::size_t>(state.range(0));
    o.degree = static_cast<std::size_t>(state.range(1));
    const int threads = static_cast<int>(state.range(2));
    o.method = state.range(3) == 0 ? VelocityFitMethod::normal_equations : VelocityFitMethod::qr;
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    std::vector<TracerPath> paths{circle_path()};
    for (auto _ : state) {
        fit_velocities(paths, o);
        benchmark::DoNotOptimize(paths[0].vx.data());
    }
    omp_set_num_threads(before);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(paths[0].size()));
}
BENCHMARK(BM_FitVelocities)
    ->ArgNames({"window", "degree", "threads", "method"})
    ->Args({7, 2, 1, 0})
    ->Args({7, 2, 2, 0})
    ->Args({15, 3, 1, 0})
    ->Args({15, 3, 2, 0})
    ->Args({7, 2, 1, 1})
    ->Args({7, 2, 2, 1})
    ->Args({15, 3, 1, 1})
    ->Args({15, 3, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
