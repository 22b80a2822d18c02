// Throughput of the DEM engine (peptkit::sim::Simulation::advance), in particle-steps per second
// (items_per_second: particles x steps / wall time), and its inverse, the cost of one particle
// for one step (s_per_particle_step), which should stay flat as the particle count N grows.
//
// Beds (glass, 2500 kg/m^3; the composite drum's contact law: t_c = 5e-4 s, e = 0.8, mu = 0.5,
// dt = 1e-5 s; 4.0 and 2.5 mm beads in the composite drum's number ratio, 610 : 2,499):
//   composite  the Letter's drum (data-samples/scenarios/composite.toml): 3,109 beads,
//              settled for 0.3 s, then timed while it turns at pi/2 rad/s;
//   circle     a circular drum 22 mm wide with 20,000 beads (radius 83.2 mm) or 44 mm wide with
//              100,000 (radius 131.5 mm): the beads' solid volume is 0.55 of the drum's, so the
//              filling's lattice holds them at 0.7-0.8 of their size and, once grown, they touch
//              their neighbours as in a settled bed (bed_filling.hpp). Settling that many beads
//              through a whole second would take minutes, so these settle for 0.01 s only (the
//              growth takes its first half) and are timed in what follows: a dense bed still
//              sagging under gravity, not yet at rest, its drum not yet turning.
// Each bed is built and settled once, on 2 threads, and shared by its 1- and 2-thread cases
// (each continues from where the last one stopped). An iteration is advance(n) with about
// 2,000,000 particle-steps.
//
// Run: build/bench/bench_sim_dem --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/simulation.hpp"

namespace {

namespace sim = peptkit::sim;

// The contact law, run and output of composite.toml (output is not written by advance()).
constexpr const char* common_tail = R"(
[contact]
contact_time = 5.0e-4
restitution = 0.8
friction = 0.5
rolling_friction = 0.0
wall_friction = 0.5

[output]
tracer_interval = 0.001
snapshot_interval = 0.05
observable_interval = 0.005
)";

std::string composite_text() {
    return std::string(R"(
[drum]
omega = 1.5707963
gravity = 9.81
rotation = "gravity"
axial = "walls"

[[drum.section]]
shape = "star"
n = 5
m = 2
circumradius = 0.0595
angle = 0.0
width = 0.011

[[drum.section]]
shape = "polygon"
n = 5
circumradius = 0.0595
angle = 0.0
width = 0.011

[particles]
fill = 0.5
packing = 0.6
density = 2500.0

[[particles.species]]
name = "large"
diameter = 0.004
volume_fraction = 0.5
tracers = 1

[[particles.species]]
name = "small"
diameter = 0.0025
volume_fraction = 0.5
tracers = 1

[run]
settle = 0.3
duration = 8.0
dt = 1.0e-5
seed = 1
)") + common_tail;
}

// A circular drum with `large` beads of 4.0 mm and `small` of 2.5 mm.
std::string circle_text(double radius, double width, std::int64_t large, std::int64_t small) {
    return R"(
[drum]
omega = 1.5707963
gravity = 9.81
rotation = "gravity"
axial = "walls"

[[drum.section]]
shape = "circle"
circumradius = )" +
           std::to_string(radius) + R"(
width = )" +
           std::to_string(width) +
           R"(

[particles]
density = 2500.0

[[particles.species]]
name = "large"
diameter = 0.004
count = )" +
           std::to_string(large) +
           R"(

[[particles.species]]
name = "small"
diameter = 0.0025
count = )" +
           std::to_string(small) +
           R"(

[run]
settle = 0.01
duration = 1.0
dt = 1.0e-5
seed = 1
)" + common_tail;
}

// The bed of N particles (3,109: the composite drum), settled, built on first use.
sim::Simulation& bed(std::int64_t n) {
    static std::map<std::int64_t, std::unique_ptr<sim::Simulation>> beds;
    auto& slot = beds[n];
    if (!slot) {
        std::string text;
        if (n == 20000) {
            text = circle_text(0.0832, 0.022, 3924, 16076);
        } else if (n == 100000) {
            text = circle_text(0.1315, 0.044, 19620, 80380);
        } else {
            text = composite_text();
        }
        omp_set_num_threads(2);
        slot = std::make_unique<sim::Simulation>(sim::parse_scenario(text, "bench_sim_dem"));
        slot->advance(slot->settle_steps());
    }
    return *slot;
}

void BM_advance(benchmark::State& state) {
    const std::int64_t n_wanted = state.range(0);
    const int threads = static_cast<int>(state.range(1));
    sim::Simulation& s = bed(n_wanted);
    const auto n = static_cast<std::int64_t>(s.particles().size());
    const std::int64_t steps = std::max<std::int64_t>(1, 2000000 / n);
    omp_set_num_threads(threads);
    const std::uint64_t builds0 = s.neighbour_builds();
    for (auto _ : state) s.advance(steps);
    const double particle_steps = static_cast<double>(state.iterations() * steps * n);
    state.SetItemsProcessed(static_cast<std::int64_t>(particle_steps));
    state.counters["N"] = static_cast<double>(n);
    state.counters["s_per_particle_step"] = benchmark::Counter(
        particle_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["steps_per_rebuild"] = benchmark::Counter(
        static_cast<double>(state.iterations() * steps) /
        static_cast<double>(std::max<std::uint64_t>(1, s.neighbour_builds() - builds0)));
}

BENCHMARK(BM_advance)
    ->ArgNames({"N", "threads"})
    ->Args({3109, 1})
    ->Args({3109, 2})
    ->Args({20000, 1})
    ->Args({20000, 2})
    ->Args({100000, 1})
    ->Args({100000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
