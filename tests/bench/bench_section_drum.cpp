// Speed of the analytic drum's wall contacts (SectionDrum::contacts), in sphere queries per
// second, as the DEM's contact loop calls it: once per particle per step.
//
// Drums (circumradius 59.5 mm, sections 11 mm wide, spheres of radius 2 mm):
//   pentagram  - one periodic pentagram section (side walls only);
//   composite  - half pentagon, half pentagram, solid end walls (side walls, the junction, the
//                end walls);
//   circle     - one periodic circular section.
// Positions: `bed` - uniform over the drum's free space (most far from any wall, the usual case
// in a bed); `wall` - only positions within 1.5 radii of the surface (every query does the full
// search). 65,536 fixed positions (seed 1), cycled.
//
// Counters: items_per_second = queries/s; contacts_per_query = the mean number found.
//
// Run: build-bench/bench/bench_section_drum --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "peptkit/sim/section_drum.hpp"

namespace {

namespace sim = peptkit::sim;

constexpr double R = 0.0595, W = 0.011, r = 0.002;

sim::SectionSpec section(sim::SectionShape shape, int n, int m) {
    sim::SectionSpec s;
    s.shape = shape;
    s.n = n;
    s.m = m;
    s.circumradius = R;
    s.width = W;
    return s;
}

sim::SectionDrum make_drum(int which) {
    sim::DrumSpec d;
    if (which == 0) {
        d.sections = {section(sim::SectionShape::star, 5, 2)};
        d.axial = sim::AxialBoundary::periodic;
    } else if (which == 1) {
        d.sections = {section(sim::SectionShape::polygon, 5, 0),
                      section(sim::SectionShape::star, 5, 2)};
    } else {
        d.sections = {section(sim::SectionShape::circle, 0, 0)};
        d.axial = sim::AxialBoundary::periodic;
    }
    return sim::SectionDrum(d);
}

// Positions inside the drum; near_wall: only those with a contact at radius 1.5 r.
std::vector<sim::Vec3> positions(const sim::SectionDrum& drum, bool near_wall) {
    std::mt19937_64 rng(1);
    const sim::Vec3 lo = drum.bounds_min(), hi = drum.bounds_max();
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
        uz(lo.z(), hi.z());
    std::vector<sim::Vec3> p;
    while (p.size() < 65536) {
        const sim::Vec3 c(ux(rng), uy(rng), uz(rng));
        if (!drum.contains(c)) continue;
        if (near_wall) {
            sim::WallContacts w;
            if (drum.contacts(c, 1.5 * r, w) == 0) continue;
        }
        p.push_back(c);
    }
    return p;
}

void BM_Contacts(benchmark::State& state) {
    const sim::SectionDrum drum = make_drum(static_cast<int>(state.range(0)));
    const std::vector<sim::Vec3> p = positions(drum, state.range(1) != 0);
    std::size_t i = 0;
    long found = 0, queries = 0;
    for (auto _ : state) {
        sim::WallContacts w;
        found += drum.contacts(p[i], r, w);
        benchmark::DoNotOptimize(w);
        i = (i + 1) & (p.size() - 1);
        ++queries;
    }
    state.SetItemsProcessed(queries);
    state.counters["contacts_per_query"] =
        static_cast<double>(found) / static_cast<double>(queries);
    static const char* names[] = {"pentagram", "composite", "circle"};
    state.SetLabel(std::string(names[state.range(0)]) + (state.range(1) ? "/wall" : "/bed"));
}

BENCHMARK(BM_Contacts)->ArgsProduct({{0, 1, 2}, {0, 1}});

}  // namespace

BENCHMARK_MAIN();
