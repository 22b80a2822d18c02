// Tracer locations binned per second (peptkit::fields::bin_paths) with the exact voxel
// traversal, at a 2 mm grid over a 120 mm drum.
//
// The track: a tracer in a drum of radius 60 mm and width 24 mm (axis z), sampled every 1 ms.
// In the bed (below the free surface, a line through the axis at 30 degrees to the
// horizontal) it turns with the drum at omega = pi/2 rad/s (0.01 to 0.09 mm per sample); on
// reaching the surface it avalanches straight down it at 1 to 2 mm/ms, re-enters the bed at a
// random radius and turns again; z wanders by a random walk. Each location carries a Gaussian
// error of 0.2 mm per axis, as located positions do, so the segments between locations are
// about 0.1 to 2 mm. Fixed seed; 2,000,000 locations in 4 paths of 500,000.
// Grid: [-60, 60] x [-60, 60] x [0, 24] mm in 2 mm cells (60 x 60 x 12).
//
// Benchmarks: BM_BinPaths/threads/velocities (with velocities at the locations, as the velocity
// fit gives them, or from the displacements), 1 and 2 OpenMP threads; BM_Traversal: the
// traversal alone on one thread, summing the fractions, for scale; BM_Snapshot/threads: one
// all-particle frame (add_snapshot) of 20,000 spheres of 2.5 and 4 mm diameter at random in
// the lower half of the drum, on the same grid, items = particles per second.
// Counters: items_per_second = locations binned per second (wall clock);
// locations_per_cpu_s = locations per second of CPU time summed over the process's threads,
// which on a shared machine says what the cores would do if they were free (on two free
// cores, 2 x this figure of the two-thread run is what items_per_second would approach).
//
// Run: build/bench/bench_fields_binning --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "peptkit/fields/bin_paths.hpp"
#include "peptkit/fields/snapshot_sums.hpp"
#include "peptkit/fields/traversal.hpp"

namespace {

using namespace peptkit::fields;

constexpr double pi = std::numbers::pi;
constexpr std::size_t path_count = 4;
constexpr std::size_t per_path = 500000;

std::vector<TracerPath> drum_track(bool velocities) {
    std::mt19937_64 rng(2024);
    std::normal_distribution<double> noise(0.0, 0.2), wander(0.0, 0.02);
    std::uniform_real_distribution<double> radius(8.0, 57.0), fast(1.0, 2.0);
    const double omega = 0.5 * pi * 1e-3;  // rad/ms
    const double tilt = pi / 6.0;          // the free surface's angle to the horizontal
    // The surface: the line through the axis along (cos tilt, -sin tilt)... the bed below it.
    const double ux = std::cos(tilt), uy = std::sin(tilt);
    std::vector<TracerPath> out(path_count);
    double theta = -pi / 2.0, r = 40.0, z = 12.0;
    bool flowing = false;
    double fx = 0.0, fy = 0.0, fvx = 0.0, fvy = 0.0;
    for (std::size_t k = 0; k < path_count; ++k) {
        TracerPath& p = out[k];
        for (std::size_t i = 0; i < per_path; ++i) {
            double x, y, vx, vy;
            if (!flowing) {
                theta += omega;
                x = r * std::cos(theta), y = r * std::sin(theta);
                vx = -omega * y, vy = omega * x;
                // Above the surface line (y > x tan tilt on the rising side): avalanche.
                if (x * uy - y * ux < 0.0 && x > 0.0) {
                    flowing = true;
                    fx = x, fy = y;
                    const double s = fast(rng);
                    fvx = -s * ux, fvy = -s * uy;
                }
            } else {
                fx += fvx, fy += fvy;
                x = fx, y = fy, vx = fvx, vy = fvy;
                if (x < 0.0 && std::hypot(x, y) >= r) {
                    flowing = false;
                    r = radius(rng);
                    theta = std::atan2(y, x);
                }
            }
            z = std::clamp(z + wander(rng), 1.0, 23.0);
            p.t.push_back(static_cast<double>(k * per_path + i));
            p.x.push_back(x + noise(rng));
            p.y.push_back(y + noise(rng));
            p.z.push_back(z + noise(rng));
            if (velocities) {
                p.vx.push_back(vx);
                p.vy.push_back(vy);
                p.vz.push_back(0.0);
            }
        }
    }
    return out;
}

Grid drum_grid() {
    Grid g;
    g.origin = {-60.0, -60.0, 0.0};
    g.spacing = {2.0, 2.0, 2.0};
    g.shape = {60, 60, 12};
    return g;
}

const std::vector<TracerPath>& track(bool velocities) {
    static const std::vector<TracerPath> with = drum_track(true);
    static const std::vector<TracerPath> without = drum_track(false);
    return velocities ? with : without;
}

// CPU time of the whole process (all threads), s.
double process_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_BinPaths(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    const auto& paths = track(state.range(1) != 0);
    const Grid g = drum_grid();
    double cpu = 0.0;
    for (auto _ : state) {
        const double c0 = process_cpu_s();
        CellSums s = bin_paths(g, {"tracer"}, {}, paths, {.threads = threads});
        benchmark::DoNotOptimize(s.species[0].weight.data());
        cpu += process_cpu_s() - c0;
    }
    const double n =
        static_cast<double>(state.iterations()) * static_cast<double>(path_count * per_path);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(path_count * per_path));
    state.counters["locations_per_cpu_s"] = n / cpu;
}
BENCHMARK(BM_BinPaths)
    ->ArgNames({"threads", "velocities"})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Args({2, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_Traversal(benchmark::State& state) {
    const auto& paths = track(false);
    const GridTraversal walk(drum_grid());
    for (auto _ : state) {
        double sum = 0.0;
        for (const TracerPath& p : paths) {
            for (std::size_t i = 0; i + 1 < p.size(); ++i) {
                sum += walk({p.x[i], p.y[i], p.z[i]}, {p.x[i + 1], p.y[i + 1], p.z[i + 1]},
                            [&](std::size_t, double f) { sum += f; });
            }
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(path_count * per_path));
}
BENCHMARK(BM_Traversal)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Snapshot(benchmark::State& state) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-58.0, 58.0), uz(2.0, 22.0);
    ParticleFrame f;
    while (f.size() < 20000) {
        const double x = u(rng), y = u(rng);
        if (y > 0.0 || x * x + y * y > 56.0 * 56.0) continue;
        f.x.push_back(x);
        f.y.push_back(y);
        f.z.push_back(uz(rng));
        f.species.push_back(f.size() % 2);
        f.diameter.push_back(f.size() % 2 ? 4.0 : 2.5);
    }
    const int threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        CellSums s(drum_grid(), WeightKind::solid_volume, {"small", "large"}, {});
        add_snapshot(s, f, {.threads = threads});
        benchmark::DoNotOptimize(s.species[0].weight.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.size()));
}
BENCHMARK(BM_Snapshot)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
