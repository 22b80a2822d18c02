// Throughput of the scanner model: recorded LORs generated per second on one core.
//
//   build-fwd/bench/bench_forward [--benchmark_filter=...]
//
// Each benchmark simulates chunks of a tracer track through the event loop (the work of
// `sim-tracer lors` without reading or writing files) and reports items_per_second = recorded
// LORs (true + scattered + random) per second. One thread: the simulator runs chunks in
// parallel, so the per-core figure is what matters. Target: at least 5 million per second per
// core for the default ADAC Forte at 10 MBq (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "peptkit/forward/material.hpp"
#include "peptkit/forward/medium.hpp"
#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

// A circle of radius 40 mm about the FOV centre, one revolution per second, sampled every ms.
// Chunks of the simulator's default length (10 ms) unless said otherwise.
TrackSamples circle_track(const Geometry& g, double duration_ms) {
    TrackSamples s;
    const Eigen::Vector3d c = g.fov_centre();
    for (double t = 0.0; t <= duration_ms; t += 1.0) {
        const double ph = 2.0 * M_PI * t / 1000.0;
        s.push_back(t, c.x() + 40.0 * std::cos(ph), c.y() + 40.0 * std::sin(ph), c.z());
    }
    return s;
}

void run_chunks(benchmark::State& state, const Scanner& scanner, double activity,
                double chunk_ms = SimulationOptions{}.chunk_ms) {
    const TrackSamples track = circle_track(scanner.geometry(), 1000.0);
    const auto per_chunk = static_cast<std::size_t>(chunk_ms);  // samples are 1 ms apart
    const std::uint64_t chunks = static_cast<std::uint64_t>(990.0 / chunk_ms);
    const EmissionRates rates = scanner.emission_rates(activity, 1);
    ChunkResult out;
    std::uint64_t lors = 0;
    std::uint64_t candidates = 0;
    std::uint64_t chunk = 0;
    for (auto _ : state) {
        const std::uint64_t k = chunk % chunks;
        // The samples bracketing the chunk k.
        ChunkJob job;
        job.seed = 7;
        job.chunk = chunk++;
        job.t0 = static_cast<double>(k) * chunk_ms;
        job.t1 = job.t0 + chunk_ms;
        const std::size_t first = static_cast<std::size_t>(job.t0);
        job.track = {track.t.data() + first, track.x.data() + first, track.y.data() + first,
                     track.z.data() + first, per_chunk + 2,          1};
        job.rates = &rates;
        out.clear();
        scanner.engine().run_chunk(job, out);
        lors += out.lors.size();
        candidates += out.counts.candidates;
        benchmark::DoNotOptimize(out.lors.t.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(lors));
    state.counters["LOR/chunk"] =
        benchmark::Counter(static_cast<double>(lors) / static_cast<double>(chunk));
    state.counters["candidates/LOR"] =
        benchmark::Counter(static_cast<double>(candidates) / static_cast<double>(lors));
}

void BM_ForteDefault10MBq(benchmark::State& state) {
    static const Scanner scanner = Scanner::adac_forte(600.0);
    run_chunks(state, scanner, 10.0);
}
BENCHMARK(BM_ForteDefault10MBq)->Unit(benchmark::kMicrosecond);

void BM_ForteDefault30MBq(benchmark::State& state) {
    static const Scanner scanner = Scanner::adac_forte(600.0);
    run_chunks(state, scanner, 30.0);
}
BENCHMARK(BM_ForteDefault30MBq)->Unit(benchmark::kMicrosecond);

void BM_ForteDefault10MBqChunk50ms(benchmark::State& state) {
    static const Scanner scanner = Scanner::adac_forte(600.0);
    run_chunks(state, scanner, 10.0, 50.0);
}
BENCHMARK(BM_ForteDefault10MBqChunk50ms)->Unit(benchmark::kMicrosecond);

// The tracer in a drum (scripts/bench-scanner-accuracy.sh): a Perspex cylinder (radius 55 mm,
// length 100 mm) of glass beads (radius 50 mm, length 90 mm, 60 % of glass's density), its axis
// along z through the FOV centre: attenuation and single Compton scatter in it.
void BM_ForteDrum10MBq(benchmark::State& state) {
    static const Scanner scanner = [] {
        const Eigen::Vector3d c = ParallelPlates(Scanner::adac_forte_params(600.0)).fov_centre();
        CylinderShape wall;
        wall.centre = c;
        wall.axis = Eigen::Vector3d::UnitZ();
        wall.radius = 55.0;
        wall.length = 100.0;
        CylinderShape beads = wall;
        beads.radius = 50.0;
        beads.length = 90.0;
        Physics p;
        p.medium.regions = {MediumRegion::make(wall, find_material("perspex")),
                            MediumRegion::make(beads, find_material("glass"), 0.6)};
        return Scanner::adac_forte(600.0, p);
    }();
    run_chunks(state, scanner, 10.0);
}
BENCHMARK(BM_ForteDrum10MBq)->Unit(benchmark::kMicrosecond);

void BM_ForteTruesOnly(benchmark::State& state) {
    Physics p;
    p.scatter.enabled = false;
    p.randoms.enabled = false;
    static const Scanner scanner = Scanner::adac_forte(600.0, p);
    run_chunks(state, scanner, 10.0);
}
BENCHMARK(BM_ForteTruesOnly)->Unit(benchmark::kMicrosecond);

void BM_ForteGeometryOnly(benchmark::State& state) {
    static const Scanner scanner = Scanner::adac_forte(600.0, Physics::geometry_only());
    run_chunks(state, scanner, 10.0);
}
BENCHMARK(BM_ForteGeometryOnly)->Unit(benchmark::kMicrosecond);

void BM_Cylinder10MBq(benchmark::State& state) {
    ScannerSpec spec;
    spec.name = "cylinder";
    static const Scanner scanner = make_scanner(spec, Physics{});
    run_chunks(state, scanner, 10.0);
}
BENCHMARK(BM_Cylinder10MBq)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
