// Throughput of the Birmingham method (peptkit::locate::birmingham_locate_samples), in LORs per
// second, against a plain transcription of the reference implementation on the same data.
//
// Data sets:
//   synthetic - a tracer that dwells at a few locations between two parallel plates 600 mm
//               apart, hits blurred by 2-6 mm (per location), 20-30 % random LORs (endpoints
//               uniform over the plates); fixed seed, 250,000 LORs, 50 k LORs/s;
//   real      - the recording pept-example/sample_2p_42rpm.csv (parallel-screens export, two
//               tracers, 80,000 LORs), found through the PEPTKIT_SHARED_DATA compile definition;
//               left out, with a note, when the file is missing.
// Grid: sample size 100, 250, 1000 x fopt 0.5, 0.1, 0.05 x 1 and 2 OpenMP threads.
//
// Counters: items_per_second = LORs/s in all; lors_per_s_per_thread = the same divided by the
// threads used; for the reference benchmarks also max_diff_mm (largest distance between its
// location and ours over all samples) and used_mismatch (samples whose final used count
// differs), a check that both compute the same thing.
//
// The reference is the `pept` library's birmingham_method_ext.c (pept.tracking.
// BirminghamMethod), written again here from its semantics: per-line terms, a full 9-sum and
// 3x3 elimination each pass, then the threshold at 1.5 * error, then one-line-at-a-time rescans
// to add back the closest unused line or drop the farthest used one (O(N^2) passes when fopt is
// small). Its scratch arrays are allocated once per thread and call here, not per sample, so
// the speed-up measured is that of the algorithm, not of malloc.
//
// Run: build-bench/bench/bench_birmingham --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "peptkit/core/lor_reader.hpp"
#include "peptkit/locate/birmingham.hpp"

namespace {

using peptkit::core::Location;
using peptkit::core::LorBlock;
using peptkit::core::LorView;
using peptkit::locate::BirminghamOptions;

// ---------------------------------------------------------------------------------------------
// Synthetic data

struct Spot {
    double x, y, z;       // tracer position (mm)
    double blur;          // sigma of the hit blur on each plate (mm)
    double random_share;  // fraction of random LORs while the tracer is here
};

LorBlock make_synthetic(std::size_t n, std::uint64_t seed) {
    constexpr double separation = 600.0;                // plates at z = 0 and z = 600 mm
    constexpr double width_x = 600.0, width_y = 500.0;  // plate area [0, 600] x [0, 500] mm
    constexpr std::size_t dwell = 5000;                 // LORs recorded at one spot before moving
    const Spot spots[] = {{300.0, 250.0, 300.0, 2.0, 0.20},
                          {150.0, 120.0, 200.0, 3.0, 0.25},
                          {450.0, 350.0, 420.0, 4.5, 0.30},
                          {240.0, 400.0, 110.0, 6.0, 0.25}};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::exponential_distribution<double> gap(50.0);  // 50 LORs per ms
    LorBlock lors;
    lors.reserve(n);
    double t = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Spot& s = spots[(i / dwell) % std::size(spots)];
        t += gap(rng);
        if (unit(rng) < s.random_share) {
            lors.push_back(t, width_x * unit(rng), width_y * unit(rng), 0.0, width_x * unit(rng),
                           width_y * unit(rng), separation);
            continue;
        }
        // An isotropic emission whose photons both hit the plates (rejection sampling).
        double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
        for (;;) {
            double uz = 2.0 * unit(rng) - 1.0;
            if (std::abs(uz) < 1e-3) continue;
            double phi = 2.0 * M_PI * unit(rng);
            double r = std::sqrt(1.0 - uz * uz);
            double ux = r * std::cos(phi), uy = r * std::sin(phi);
            double s1 = -s.z / uz, s2 = (separation - s.z) / uz;
            x1 = s.x + s1 * ux, y1 = s.y + s1 * uy;
            x2 = s.x + s2 * ux, y2 = s.y + s2 * uy;
            if (x1 >= 0 && x1 <= width_x && y1 >= 0 && y1 <= width_y && x2 >= 0 && x2 <= width_x &&
                y2 >= 0 && y2 <= width_y) {
                break;
            }
        }
        lors.push_back(t, x1 + s.blur * gauss(rng), y1 + s.blur * gauss(rng), 0.0,
                       x2 + s.blur * gauss(rng), y2 + s.blur * gauss(rng), separation);
    }
    return lors;
}

// ---------------------------------------------------------------------------------------------
// The reference implementation, transcribed (see the file comment).

namespace reference {

struct Scratch {
    std::vector<double> t, x1, y1, z1, x12, y12, z12, r2;
    std::vector<double> a, b, c, d, e, f, p, q, r, dev;
    std::vector<int> used;
};

// The sums over the lines in use, the point from the elimination of the reference, every
// line's squared distance `dev`, and the RMS distance and mean time over the lines in use.
struct Pass {
    double t, x, y, z, error;
};

Pass calculate(Scratch& w, long n, long nused) {
    double sa = 0, sb = 0, sc = 0, sd = 0, se = 0, sf = 0, sp = 0, sq = 0, sr = 0;
    for (long i = 0; i < n; ++i) {
        if (w.used[i] == 1) {
            sa += w.a[i], sb += w.b[i], sc += w.c[i];
            sd += w.d[i], se += w.e[i], sf += w.f[i];
            sp += w.p[i], sq += w.q[i], sr += w.r[i];
        }
    }
    double ab = sa * sb - sp * sp;
    double dq = sd * sq + sa * sf;
    double dp = sd * sp + sa * se;
    double ar = sa * sr + sq * sp;
    double ac = sa * sc - sq * sq;
    double denom = ar * ar - ab * ac;
    if (denom == 0) denom = 1.0e-6;
    if (ar == 0) ar = 1.0e-6;
    if (sa == 0) sa = 1.0e-6;
    Pass out{};
    out.z = (ab * dq + dp * ar) / denom;
    out.y = (out.z * ac + dq) / ar;
    out.x = (out.y * sp + out.z * sq - sd) / sa;
    double err = 0, tsum = 0;
    for (long i = 0; i < n; ++i) {
        double dx = out.x - w.x1[i], dy = out.y - w.y1[i], dz = out.z - w.z1[i];
        double c1 = dx * w.z12[i] - dz * w.x12[i];
        double c2 = dy * w.x12[i] - dx * w.y12[i];
        double c3 = dz * w.y12[i] - dy * w.z12[i];
        w.dev[i] = (c1 * c1 + c2 * c2 + c3 * c3) / w.r2[i];
        if (w.used[i] == 1) {
            err += w.dev[i];
            tsum += w.t[i];
        }
    }
    out.error = std::sqrt(err / static_cast<double>(nused));
    out.t = tsum / static_cast<double>(nused);
    return out;
}

Location locate(const LorView& s, double fopt, Scratch& w) {
    const long n = static_cast<long>(s.size);
    for (auto* v : {&w.t, &w.x1, &w.y1, &w.z1, &w.x12, &w.y12, &w.z12, &w.r2, &w.a, &w.b, &w.c,
                    &w.d, &w.e, &w.f, &w.p, &w.q, &w.r, &w.dev}) {
        v->resize(s.size);
    }
    w.used.assign(s.size, 1);
    for (long i = 0; i < n; ++i) {
        double x1 = s.x1[i], y1 = s.y1[i], z1 = s.z1[i];
        double x2 = s.x2[i], y2 = s.y2[i], z2 = s.z2[i];
        double vx = x1 - x2, vy = y1 - y2, vz = z1 - z2;
        double r2 = vx * vx + vy * vy + vz * vz;
        w.t[i] = s.t[i], w.x1[i] = x1, w.y1[i] = y1, w.z1[i] = z1;
        w.x12[i] = vx, w.y12[i] = vy, w.z12[i] = vz, w.r2[i] = r2;
        w.r[i] = vy * vz / r2, w.q[i] = vx * vz / r2, w.p[i] = vx * vy / r2;
        w.a[i] = (vy * vy + vz * vz) / r2;
        w.b[i] = (vx * vx + vz * vz) / r2;
        w.c[i] = (vy * vy + vx * vx) / r2;
        w.d[i] = ((y2 * x1 - y1 * x2) * vy + (z2 * x1 - z1 * x2) * vz) / r2;
        w.e[i] = ((z2 * y1 - z1 * y2) * vz + (x2 * y1 - x1 * y2) * vx) / r2;
        w.f[i] = -((z2 * y1 - z1 * y2) * vy + (z2 * x1 - z1 * x2) * vx) / r2;
    }
    long nused = n;
    const long nfin = static_cast<long>(static_cast<double>(n) * fopt);
    long imin = 0, imax = 0;
    for (;;) {
        Pass pass = calculate(w, n, nused);
        if (nused == nfin) {
            return {pass.t, pass.x, pass.y, pass.z, pass.error, static_cast<std::size_t>(nused)};
        }
        long nprev = nused;
        nused = 0;
        for (long i = 0; i < n; ++i) {
            if (std::sqrt(w.dev[i]) > 150.0 * pass.error / 100.0) {
                w.used[i] = 0;
            } else {
                w.used[i] = 1;
                ++nused;
            }
        }
        // Too few: add back the closest unused line, one rescan per line.
        while (nused < nfin) {
            double best = DBL_MAX;
            for (long i = 0; i < n; ++i) {
                if (w.used[i] == 0 && w.dev[i] < best) imin = i, best = w.dev[i];
            }
            w.used[imin] = 1;
            ++nused;
        }
        // None removed: drop the farthest line in use, one rescan per line.
        while (nused >= nprev) {
            double worst = 0.0;
            for (long i = 0; i < n; ++i) {
                if (w.used[i] == 1 && w.dev[i] > worst) imax = i, worst = w.dev[i];
            }
            w.used[imax] = 0;
            --nused;
        }
    }
}

// Every complete sample, like birmingham_locate_samples (same sample split and threads).
std::vector<Location> locate_samples(const LorView& lors, const BirminghamOptions& opt) {
    const std::size_t count = peptkit::locate::birmingham_sample_count(lors.size, opt);
    std::vector<Location> found(count);
#pragma omp parallel
    {
        Scratch w;
#pragma omp for schedule(dynamic, 4)
        for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(count); ++k) {
            auto sample = lors.sub(static_cast<std::size_t>(k) * opt.step(), opt.sample_size);
            found[static_cast<std::size_t>(k)] = locate(sample, opt.fopt, w);
        }
    }
    return found;
}

}  // namespace reference

// ---------------------------------------------------------------------------------------------
// Benchmarks

struct Case {
    const LorBlock* lors;
    std::size_t sample_size;
    double fopt;
    int threads;
};

void set_rates(benchmark::State& state, const Case& c) {
    BirminghamOptions opt{c.sample_size, 0, c.fopt};
    double lors = static_cast<double>(
        peptkit::locate::birmingham_sample_count(c.lors->size(), opt) * c.sample_size);
    state.SetItemsProcessed(static_cast<std::int64_t>(lors) * state.iterations());
    state.counters["lors_per_s_per_thread"] =
        benchmark::Counter(lors / c.threads, benchmark::Counter::kIsIterationInvariantRate);
}

void bench_ours(benchmark::State& state, Case c) {
    omp_set_num_threads(c.threads);
    BirminghamOptions opt{c.sample_size, 0, c.fopt};
    peptkit::core::LocationBlock out;
    for (auto _ : state) {
        out.clear();
        peptkit::locate::birmingham_locate_samples(c.lors->view(), opt, out);
        benchmark::DoNotOptimize(out.x.data());
        benchmark::ClobberMemory();
    }
    set_rates(state, c);
}

void bench_reference(benchmark::State& state, Case c) {
    omp_set_num_threads(c.threads);
    BirminghamOptions opt{c.sample_size, 0, c.fopt};
    std::vector<Location> ref;
    for (auto _ : state) {
        ref = reference::locate_samples(c.lors->view(), opt);
        benchmark::DoNotOptimize(ref.data());
        benchmark::ClobberMemory();
    }
    set_rates(state, c);
    // Same answers? Every sample of ours against the reference's.
    peptkit::core::LocationBlock ours;
    std::size_t skipped = peptkit::locate::birmingham_locate_samples(c.lors->view(), opt, ours);
    double max_diff = 0.0, mismatch = static_cast<double>(skipped);
    if (skipped == 0 && ours.size() == ref.size()) {
        for (std::size_t k = 0; k < ref.size(); ++k) {
            double dx = ours.x[k] - ref[k].x, dy = ours.y[k] - ref[k].y, dz = ours.z[k] - ref[k].z;
            max_diff = std::max(max_diff, std::sqrt(dx * dx + dy * dy + dz * dz));
            if (std::abs(ours.t[k] - ref[k].t) > 1e-9 * std::abs(ref[k].t)) mismatch += 1;
        }
    } else {
        mismatch = static_cast<double>(ref.size());
    }
    state.counters["max_diff_mm"] = max_diff;
    state.counters["used_mismatch"] = mismatch;
}

void register_all(const std::string& data_name, const LorBlock* lors) {
    for (std::size_t n : {100, 250, 1000}) {
        for (double fopt : {0.5, 0.1, 0.05}) {
            for (int threads : {1, 2}) {
                char suffix[128];
                std::snprintf(suffix, sizeof suffix, "/%s/n:%zu/fopt:%.2f/threads:%d",
                              data_name.c_str(), n, fopt, threads);
                Case c{lors, n, fopt, threads};
                benchmark::RegisterBenchmark(("ours" + std::string(suffix)).c_str(), bench_ours, c)
                    ->UseRealTime();
                if (threads == 1) {
                    benchmark::RegisterBenchmark(("reference" + std::string(suffix)).c_str(),
                                                 bench_reference, c)
                        ->UseRealTime()
                        ->MinTime(0.2);
                }
            }
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

    static const LorBlock synthetic = make_synthetic(250000, 20240611);
    register_all("synthetic", &synthetic);

    static LorBlock real;
    const std::string path = std::string(PEPTKIT_SHARED_DATA) + "/pept-example/sample_2p_42rpm.csv";
    if (std::filesystem::exists(path)) {
        real = peptkit::core::read_all_lors(path, {.format = "screens", .separation = {}});
        register_all("real", &real);
    } else {
        std::fprintf(stderr, "bench_birmingham: %s not found: real-data benchmarks left out\n",
                     path.c_str());
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
