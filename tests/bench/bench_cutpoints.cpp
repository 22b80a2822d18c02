// Throughput of the PEPT-ML cutpoints (peptkit::locate::CutpointWorkspace::find), in LORs per
// second, pair by pair ("pairs": the plain double loop over i < j, vectorised) against the cell
// grid
// ("grid"), and the automatic choice ("auto"), on samples of 100 to 8000 LORs with
// max_distance 0.2 mm and the default box (each sample's LOR extent). All find the same
// cutpoints (tests/unit/locate/test_cutpoints.cpp); the counter cutpoints_per_sample shows it here
// too.
//
// Data sets:
//   synthetic  - parallel screens as the ADAC Forte's (z = 0 and 712 mm, x in [0, 600],
//                y in [0, 500] mm): two static point sources, LORs through them blurred by 2 mm
//                per axis (isotropic directions that hit both screens), 30 % random LORs
//                (endpoints uniform on the screens); 20,000 LORs, fixed seed;
//   background - the same screens with random LORs only (lines spread out: the grid's case);
//   real       - the recording pept-example/sample_2p_42rpm.csv (parallel-screens export, two
//                tracers in a rotating drum), its first 20,000 LORs, found through the
//                PEPTKIT_SHARED_DATA compile definition; left out, with a note, when missing.
// Each iteration runs over all the consecutive samples of the size in the 20,000 LORs.
//
// Run: build/bench/bench_cutpoints --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "peptkit/core/lor_reader.hpp"
#include "peptkit/locate/cutpoints.hpp"

namespace {

using peptkit::core::LorBlock;
using peptkit::locate::CutpointBlock;
using peptkit::locate::CutpointOptions;
using peptkit::locate::CutpointSearch;
using peptkit::locate::CutpointWorkspace;

constexpr std::size_t lor_count = 20000;

LorBlock make_synthetic(std::size_t n, std::uint64_t seed, double random_share) {
    constexpr double separation = 712.0, width_x = 600.0, width_y = 500.0, blur = 2.0;
    const std::array<std::array<double, 3>, 2> sources{{{220, 180, 330}, {390, 310, 400}}};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    LorBlock out;
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = 0.02 * static_cast<double>(k);
        if (uni(rng) < random_share) {
            out.push_back(t, width_x * uni(rng), width_y * uni(rng), 0.0, width_x * uni(rng),
                          width_y * uni(rng), separation);
            continue;
        }
        const auto& s = sources[k % 2];
        const double p[3] = {s[0] + blur * gauss(rng), s[1] + blur * gauss(rng),
                             s[2] + blur * gauss(rng)};
        for (;;) {
            const double u[3] = {gauss(rng), gauss(rng), gauss(rng)};
            if (std::abs(u[2]) < 1e-3) continue;
            const double s1 = -p[2] / u[2], s2 = (separation - p[2]) / u[2];
            const double x1 = p[0] + s1 * u[0], y1 = p[1] + s1 * u[1];
            const double x2 = p[0] + s2 * u[0], y2 = p[1] + s2 * u[1];
            if (x1 < 0 || x1 > width_x || y1 < 0 || y1 > width_y || x2 < 0 || x2 > width_x ||
                y2 < 0 || y2 > width_y) {
                continue;
            }
            out.push_back(t, x1, y1, 0.0, x2, y2, separation);
            break;
        }
    }
    return out;
}

void bm_cutpoints(benchmark::State& state, const LorBlock* lors, CutpointSearch search) {
    const auto sample_size = static_cast<std::size_t>(state.range(0));
    const std::size_t samples = lors->size() / sample_size;
    CutpointOptions options;
    options.max_distance = 0.2;
    options.search = search;
    CutpointWorkspace workspace;
    CutpointBlock out;
    double cutpoints = 0;
    for (auto _ : state) {
        for (std::size_t k = 0; k < samples; ++k) {
            workspace.find(lors->view().sub(k * sample_size, sample_size), options, out);
            cutpoints += static_cast<double>(out.size());
            benchmark::DoNotOptimize(out.t.data());
        }
    }
    const auto runs = static_cast<double>(state.iterations()) * static_cast<double>(samples);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(samples * sample_size));
    state.counters["cutpoints_per_sample"] = cutpoints / runs;
}

void register_set(const std::string& name, const LorBlock* lors) {
    for (auto [label, search] :
         {std::pair{"pairs", CutpointSearch::pairs}, std::pair{"grid", CutpointSearch::grid},
          std::pair{"auto", CutpointSearch::automatic}}) {
        auto* b = benchmark::RegisterBenchmark(("cutpoints/" + name + "/" + label).c_str(),
                                               bm_cutpoints, lors, search);
        for (int size : {100, 200, 300, 400, 800, 2000, 4000, 8000}) b->Arg(size);
        b->Unit(benchmark::kMillisecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
    static const LorBlock synthetic = make_synthetic(lor_count, 20241216, 0.3);
    register_set("synthetic", &synthetic);
    static const LorBlock background = make_synthetic(lor_count, 20241217, 1.0);
    register_set("background", &background);

    static LorBlock real;
    const std::string path = std::string(PEPTKIT_SHARED_DATA) + "/pept-example/sample_2p_42rpm.csv";
    if (std::filesystem::exists(path)) {
        real = peptkit::core::read_all_lors(path, {.format = "screens", .separation = {}});
        if (real.size() > lor_count) real.resize(lor_count);
        register_set("real", &real);
    } else {
        std::fprintf(stderr, "note: %s not found; the real-data benchmarks are left out\n",
                     path.c_str());
    }

    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
