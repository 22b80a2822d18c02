// The Birmingham method: closed-form answers, known synthetic truth, and identity with a plain
// transcription of the reference algorithm (the `pept` library's one-line-at-a-time version).
// The tests on the shared real recordings (PEPTKIT_SHARED_DATA/pept-example/) are skipped,
// saying so, when those are absent. The suite SlowBirmingham takes minutes: it carries the
// ctest label `slow` (tests/CMakeLists.txt).
#include "peptkit/locate/birmingham.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/core/number_format.hpp"
#include "synthetic_lors.hpp"

using peptkit::core::Location;
using peptkit::core::LorBlock;
using peptkit::locate::BirminghamOptions;
using peptkit::testing::add_source_lors;

namespace {

// Plain reference: the steps of the method (birmingham.hpp, docs/algorithms.md) written the slow,
// obvious way. Distances from the cross product, the point from an Eigen 3x3 solve, add-back and
// removal one line at a time.
Location reference_locate(const LorBlock& s, double fopt) {
    const std::size_t n = s.size();
    const std::size_t nfin = static_cast<std::size_t>(static_cast<double>(n) * fopt);
    std::vector<int> use(n, 1);
    std::vector<double> dev(n);
    std::size_t nused = n;
    Location out;
    while (true) {
        Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        double tsum = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!use[i]) continue;
            Eigen::Vector3d a(s.x1[i], s.y1[i], s.z1[i]);
            Eigen::Vector3d u = (Eigen::Vector3d(s.x2[i], s.y2[i], s.z2[i]) - a).normalized();
            Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - u * u.transpose();
            m += proj;
            b += proj * a;
            tsum += s.t[i];
        }
        Eigen::Vector3d p = m.fullPivLu().solve(b);
        double err2 = 0;
        for (std::size_t i = 0; i < n; ++i) {
            Eigen::Vector3d a(s.x1[i], s.y1[i], s.z1[i]);
            Eigen::Vector3d u = (Eigen::Vector3d(s.x2[i], s.y2[i], s.z2[i]) - a).normalized();
            dev[i] = (p - a).cross(u).norm();
            if (use[i]) err2 += dev[i] * dev[i];
        }
        double error = std::sqrt(err2 / static_cast<double>(nused));
        out = {tsum / static_cast<double>(nused), p.x(), p.y(), p.z(), error, nused};
        if (nused == nfin) return out;
        std::size_t nprev = nused;
        nused = 0;
        for (std::size_t i = 0; i < n; ++i) {
            use[i] = dev[i] <= 1.5 * error;
            nused += use[i];
        }
        while (nused < nfin) {  // restore the closest unused line
            std::size_t best = n;
            for (std::size_t i = 0; i < n; ++i)
                if (!use[i] && (best == n || dev[i] < dev[best])) best = i;
            use[best] = 1;
            ++nused;
        }
        while (nused >= nprev) {  // drop the farthest used line
            std::size_t worst = n;
            for (std::size_t i = 0; i < n; ++i)
                if (use[i] && (worst == n || dev[i] > dev[worst])) worst = i;
            use[worst] = 0;
            --nused;
        }
    }
}

LorBlock slice(const LorBlock& all, std::size_t begin, std::size_t count) {
    LorBlock b;
    b.append(all, begin, count);
    return b;
}

// The shared real recordings (parallel-screens exports of two tracers).
const std::string recordings_dir = PEPTKIT_SHARED_DATA "/pept-example/";

LorBlock read_recording(const std::string& path) {
    return peptkit::core::read_all_lors(path, {.format = "screens", .separation = {}});
}

// Ours against the reference: the same number of LORs used, the same point and error to
// 1e-7 mm and the same mean time (so the same LORs) to 1e-9 ms.
::testing::AssertionResult same_location(const Location& fast, const Location& ref) {
    auto close = [](double a, double b, double tol) { return std::abs(a - b) <= tol; };
    if (fast.used == ref.used && close(fast.x, ref.x, 1e-7) && close(fast.y, ref.y, 1e-7) &&
        close(fast.z, ref.z, 1e-7) && close(fast.error, ref.error, 1e-7) &&
        close(fast.t, ref.t, 1e-9)) {
        return ::testing::AssertionSuccess();
    }
    auto text = [](const Location& l) {
        auto g = [](double v) { return peptkit::core::format_g(v, 17); };
        return "t " + g(l.t) + ", (" + g(l.x) + ", " + g(l.y) + ", " + g(l.z) + "), error " +
               g(l.error) + ", used " + std::to_string(l.used);
    };
    return ::testing::AssertionFailure() << "ours " << text(fast) << "; reference " << text(ref);
}

}  // namespace

TEST(Birmingham, LinesThroughOnePointGiveThatPoint) {
    std::mt19937_64 rng(1);
    LorBlock lors;
    const Eigen::Vector3d source(12.5, -7.25, 3.125);
    add_source_lors(lors, source, 300, 0.0, 0.0, rng);
    for (double fopt : {1.0, 0.5, 0.05}) {
        Location l = peptkit::locate::birmingham_locate(lors.view(), fopt);
        EXPECT_NEAR(l.x, source.x(), 1e-9) << "fopt " << fopt;
        EXPECT_NEAR(l.y, source.y(), 1e-9);
        EXPECT_NEAR(l.z, source.z(), 1e-9);
        EXPECT_LT(l.error, 1e-9);
        EXPECT_EQ(l.used, static_cast<std::size_t>(300 * fopt));
    }
}

TEST(Birmingham, TwoCrossingLinesMeetAtTheirIntersection) {
    LorBlock lors;
    lors.push_back(0.0, -100, 5, 0, 100, 5, 0);  // along x through (., 5, 0)
    lors.push_back(1.0, 3, -100, 0, 3, 100, 0);  // along y through (3, ., 0)
    lors.push_back(2.0, 3, 5, -100, 3, 5, 100);  // along z through (3, 5, .)
    Location l = peptkit::locate::birmingham_locate(lors.view(), 1.0);
    EXPECT_NEAR(l.x, 3.0, 1e-12);
    EXPECT_NEAR(l.y, 5.0, 1e-12);
    EXPECT_NEAR(l.z, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(l.t, 1.0);
}

TEST(Birmingham, FindsABlurredSourceAmongRandoms) {
    // 250 LORs, 4 mm blur per axis, 30 % randoms, fopt 0.1: the 25 kept lines come from the
    // core of the blur. Lines run mostly along z (|u_z| >= 0.4), so z is the worst-constrained
    // axis. Measured with this seed: RMS 2.7 mm, worst 6 mm, bias under 0.3 mm; the bounds
    // leave room for other seeds, and are far below the untrimmed error (next test).
    std::mt19937_64 rng(7);
    const Eigen::Vector3d source(40.0, 25.0, -10.0);
    double sum2 = 0.0, worst = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    const int samples = 200;
    for (int k = 0; k < samples; ++k) {
        LorBlock lors;
        add_source_lors(lors, source, 250, 4.0, 0.3, rng);
        Location l = peptkit::locate::birmingham_locate(lors.view(), 0.1);
        Eigen::Vector3d d = Eigen::Vector3d(l.x, l.y, l.z) - source;
        sum2 += d.squaredNorm();
        worst = std::max(worst, d.norm());
        mean += d / samples;
    }
    double rms = std::sqrt(sum2 / samples);
    EXPECT_LT(rms, 3.5) << "RMS distance from the true source (mm)";
    EXPECT_LT(worst, 8.0);
    EXPECT_LT(mean.norm(), 0.5) << "bias (mm)";
}

TEST(Birmingham, RandomsWithoutTrimmingAreMuchWorse) {
    // The same data with fopt = 1 (no trimming) must be far less accurate: the test above can
    // fail if trimming is broken.
    std::mt19937_64 rng(7);
    const Eigen::Vector3d source(40.0, 25.0, -10.0);
    double sum2 = 0.0;
    for (int k = 0; k < 100; ++k) {
        LorBlock lors;
        add_source_lors(lors, source, 250, 4.0, 0.3, rng);
        Location l = peptkit::locate::birmingham_locate(lors.view(), 1.0);
        sum2 += (Eigen::Vector3d(l.x, l.y, l.z) - source).squaredNorm();
    }
    EXPECT_GT(std::sqrt(sum2 / 100), 5.0);
}

TEST(Birmingham, EqualsThePlainReferenceOnThousandsOfSamples) {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> pos(-150.0, 150.0);
    std::uniform_real_distribution<double> blur(0.5, 8.0);
    std::uniform_real_distribution<double> rnd(0.0, 0.5);
    std::uniform_int_distribution<int> size(20, 400);
    const double fopts[] = {1.0, 0.8, 0.5, 0.3, 0.1, 0.05};
    int compared = 0;
    for (int k = 0; k < 3000; ++k) {
        LorBlock lors;
        std::size_t n = static_cast<std::size_t>(size(rng));
        add_source_lors(lors, {pos(rng), pos(rng), 0.3 * pos(rng)}, n, blur(rng), rnd(rng), rng);
        double fopt = fopts[k % 6];
        if (peptkit::locate::birmingham_nfin(n, fopt) < 2) continue;
        Location fast = peptkit::locate::birmingham_locate(lors.view(), fopt);
        Location ref = reference_locate(lors, fopt);
        ASSERT_EQ(fast.used, ref.used) << "sample " << k;
        ASSERT_NEAR(fast.x, ref.x, 1e-7) << "sample " << k << " fopt " << fopt;
        ASSERT_NEAR(fast.y, ref.y, 1e-7) << "sample " << k;
        ASSERT_NEAR(fast.z, ref.z, 1e-7) << "sample " << k;
        ASSERT_NEAR(fast.error, ref.error, 1e-7) << "sample " << k;
        ASSERT_NEAR(fast.t, ref.t, 1e-9) << "sample " << k;
        ++compared;
    }
    EXPECT_GT(compared, 2900);
}

TEST(Birmingham, EqualsThePlainReferenceOnTheRealRecording) {
    // Every 7th window of the rotating-tracer recording (two tracers, real randoms and
    // scatter).
    const std::string path = recordings_dir + "sample_2p_42rpm.csv";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: test skipped";
    LorBlock all = read_recording(path);
    ASSERT_EQ(all.size(), 80000u);
    int compared = 0;
    for (auto [size, fopt] : {std::pair{250u, 0.05}, {250u, 0.5}, {100u, 0.1}, {1000u, 0.05}}) {
        for (std::size_t begin = 0; begin + size <= all.size(); begin += 7 * size) {
            LorBlock s = slice(all, begin, size);
            Location fast = peptkit::locate::birmingham_locate(s.view(), fopt);
            Location ref = reference_locate(s, fopt);
            ASSERT_EQ(fast.used, ref.used) << begin;
            ASSERT_NEAR(fast.x, ref.x, 1e-7) << begin << " fopt " << fopt;
            ASSERT_NEAR(fast.y, ref.y, 1e-7) << begin;
            ASSERT_NEAR(fast.z, ref.z, 1e-7) << begin;
            ASSERT_NEAR(fast.error, ref.error, 1e-7) << begin;
            ++compared;
        }
    }
    EXPECT_GT(compared, 100);
}

TEST(Birmingham, ExactTiesAreBrokenAsTheReferenceDoes) {
    // Duplicated rows make exact ties in distance; the reference drops (and restores) the
    // first in index order, so the kept set and thus the mean time must match.
    std::mt19937_64 rng(99);
    for (int k = 0; k < 200; ++k) {
        LorBlock base;
        add_source_lors(base, {5, 5, 5}, 60, 3.0, 0.3, rng);
        LorBlock s;
        for (std::size_t i = 0; i < base.size(); ++i) {
            auto r = base.row(i);
            s.push_back(r);
            r[0] += 0.001;  // a twin a moment later: same line, different time
            s.push_back(r);
        }
        for (double fopt : {0.5, 0.1, 0.05}) {
            Location fast = peptkit::locate::birmingham_locate(s.view(), fopt);
            Location ref = reference_locate(s, fopt);
            ASSERT_EQ(fast.used, ref.used);
            if (std::isnan(fast.x)) continue;  // 2 twins left: one line, no unique point
            ASSERT_NEAR(fast.x, ref.x, 1e-7) << k << " " << fopt;
            ASSERT_NEAR(fast.t, ref.t, 1e-9) << k << " " << fopt;
        }
    }
}

TEST(Birmingham, SamplesAreConsecutiveWindowsWithOverlap) {
    std::mt19937_64 rng(3);
    LorBlock lors;
    add_source_lors(lors, {1, 2, 3}, 1000, 2.0, 0.2, rng);
    BirminghamOptions opt{.sample_size = 100, .overlap = 40, .fopt = 0.3};
    peptkit::core::LocationBlock found;
    EXPECT_EQ(peptkit::locate::birmingham_locate_samples(lors.view(), opt, found), 0u);
    // Windows start 60 apart; the last complete one starts at 900: (1000 - 100) / 60 + 1 = 16.
    ASSERT_EQ(found.size(), 16u);
    ASSERT_EQ(peptkit::locate::birmingham_sample_count(1000, opt), 16u);
    for (std::size_t k = 0; k < found.size(); ++k) {
        LorBlock s = slice(lors, k * 60, 100);
        Location ref = reference_locate(s, 0.3);
        EXPECT_NEAR(found.x[k], ref.x, 1e-7);
        EXPECT_NEAR(found.t[k], ref.t, 1e-9);
    }
}

TEST(Birmingham, OneThreadEqualsTwo) {
    std::mt19937_64 rng(4);
    LorBlock lors;
    for (int k = 0; k < 50; ++k)
        add_source_lors(lors, {k * 2.0, 0, 0}, 250, 3.0, 0.25, rng, k * 5.0);
    BirminghamOptions opt{.sample_size = 250, .overlap = 0, .fopt = 0.05};
    peptkit::core::LocationBlock one, two;
    omp_set_num_threads(1);
    peptkit::locate::birmingham_locate_samples(lors.view(), opt, one);
    omp_set_num_threads(2);
    peptkit::locate::birmingham_locate_samples(lors.view(), opt, two);
    ASSERT_EQ(one.size(), 50u);
    ASSERT_EQ(two.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
        EXPECT_EQ(one.x[k], two.x[k]);
        EXPECT_EQ(one.t[k], two.t[k]);
        EXPECT_EQ(one.error[k], two.error[k]);
    }
}

TEST(Birmingham, AReusedWorkspaceGivesWhatAFreshOneGives) {
    // One workspace for samples that grow and shrink (its columns only grow, and are laid out
    // again for each size), then moved: every answer bit for bit that of a fresh workspace.
    std::mt19937_64 rng(11);
    peptkit::locate::BirminghamWorkspace ws;
    int compared = 0;
    for (std::size_t n : {300u, 20u, 1000u, 7u, 999u, 250u, 1001u, 64u}) {
        for (double fopt : {1.0, 0.5, 0.05}) {
            if (peptkit::locate::birmingham_nfin(n, fopt) < 2) continue;
            LorBlock lors;
            add_source_lors(lors, {10, -20, 30}, n, 3.0, 0.3, rng);
            const Location reused = ws.locate(lors.view(), fopt);
            const Location fresh = peptkit::locate::birmingham_locate(lors.view(), fopt);
            EXPECT_EQ(reused.x, fresh.x) << n << " " << fopt;
            EXPECT_EQ(reused.y, fresh.y);
            EXPECT_EQ(reused.z, fresh.z);
            EXPECT_EQ(reused.t, fresh.t);
            EXPECT_EQ(reused.error, fresh.error);
            EXPECT_EQ(reused.used, fresh.used);
            ++compared;
        }
        peptkit::locate::BirminghamWorkspace moved = std::move(ws);
        ws = std::move(moved);
    }
    EXPECT_EQ(compared, 22);
}

TEST(Birmingham, ParallelLinesHaveNoPointAndAreSkipped) {
    LorBlock lors;
    for (int i = 0; i < 10; ++i) lors.push_back(i, i, 0, -300, i, 0, 300);
    Location l = peptkit::locate::birmingham_locate(lors.view(), 0.5);
    EXPECT_TRUE(std::isnan(l.x));
    peptkit::core::LocationBlock found;
    BirminghamOptions opt{.sample_size = 10, .overlap = 0, .fopt = 0.5};
    EXPECT_EQ(peptkit::locate::birmingham_locate_samples(lors.view(), opt, found), 1u);
    EXPECT_TRUE(found.empty());
}

TEST(Birmingham, OptionsAreValidated) {
    auto bad = [](BirminghamOptions o) {
        EXPECT_THROW(o.validate(), peptkit::core::ParameterError)
            << o.sample_size << " " << o.overlap << " " << o.fopt;
    };
    bad({.sample_size = 1, .overlap = 0, .fopt = 1.0});
    bad({.sample_size = 100, .overlap = 0, .fopt = 0.0});
    bad({.sample_size = 100, .overlap = 0, .fopt = 1.5});
    bad({.sample_size = 100, .overlap = 0, .fopt = -0.1});
    bad({.sample_size = 100, .overlap = 0, .fopt = std::nan("")});
    bad({.sample_size = 100, .overlap = 100, .fopt = 0.5});
    bad({.sample_size = 100, .overlap = 0, .fopt = 0.01});  // keeps 1 line
    EXPECT_NO_THROW(
        (BirminghamOptions{.sample_size = 250, .overlap = 249, .fopt = 0.05}.validate()));
    EXPECT_NO_THROW((BirminghamOptions{.sample_size = 2, .overlap = 0, .fopt = 1.0}.validate()));
    EXPECT_EQ(peptkit::locate::birmingham_nfin(250, 0.05), 12u);
}

TEST(Birmingham, OptionErrorsNameTheParametersAsTheDocumentationDoes) {
    // In the library's words (the parameters as docs/algorithms.md names them, no command-line
    // flags), numbers as a user would write them.
    auto message = [](BirminghamOptions o) -> std::string {
        try {
            o.validate();
        } catch (const peptkit::core::ParameterError& e) {
            return e.what();
        }
        return "no error";
    };
    EXPECT_EQ(message({.sample_size = 1, .overlap = 0, .fopt = 1.0}),
              "sample size must be at least 2 (got 1)");
    EXPECT_EQ(message({.sample_size = 100, .overlap = 0, .fopt = 1.5}),
              "fopt must be in (0, 1] (got 1.5)");
    EXPECT_EQ(message({.sample_size = 100, .overlap = 0, .fopt = 0.0}),
              "fopt must be in (0, 1] (got 0)");
    EXPECT_EQ(message({.sample_size = 100, .overlap = 0, .fopt = -0.1}),
              "fopt must be in (0, 1] (got -0.1)");
    EXPECT_EQ(message({.sample_size = 100, .overlap = 0, .fopt = std::nan("")}),
              "fopt must be in (0, 1] (got nan)");
    EXPECT_EQ(message({.sample_size = 100, .overlap = 100, .fopt = 0.5}),
              "overlap must be smaller than the sample size (got overlap 100, sample size 100)");
    EXPECT_EQ(message({.sample_size = 100, .overlap = 0, .fopt = 0.015}),
              "fopt * sample size must keep at least 2 LORs (got floor(0.015 * 100) = 1)");
    EXPECT_EQ(message({.sample_size = 250, .overlap = 0, .fopt = 0.05}), "no error");
}

// Slow (ctest label `slow`): the identity with the plain reference over both real recordings
// and a wide grid of settings: sample sizes from 7 to 3000 LORs, fopt from 1 down to 0.02,
// overlaps from none to all but one LOR (340 settings: every pair of the grid that keeps at
// least 2 LORs). Each setting compares windows spread evenly over the recording, as many as
// its cost allows (the reference is O(N^2) per sample for small fopt): about 77,000 samples
// in all, about 1.5 min of one core in Release.
TEST(SlowBirmingham, EqualsThePlainReferenceOnBothRecordingsOverManySettings) {
    const std::size_t sizes[] = {7, 10, 16, 25, 40, 64, 100, 160, 250, 400, 640, 1000, 2000, 3000};
    const double fopts[] = {1.0, 0.9,  0.75, 0.6,  0.5,  0.4,  0.3,
                            0.2, 0.15, 0.1,  0.07, 0.05, 0.03, 0.02};
    std::size_t settings = 0, compared = 0;
    for (const char* name : {"sample_2p_static.csv", "sample_2p_42rpm.csv"}) {
        const std::string path = recordings_dir + name;
        if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: test skipped";
        const LorBlock all = read_recording(path);
        ASSERT_GT(all.size(), 30000u);
        peptkit::locate::BirminghamWorkspace ws;  // one for all sizes: it grows and shrinks
        for (std::size_t n : sizes) {
            for (double fopt : fopts) {
                if (peptkit::locate::birmingham_nfin(n, fopt) < 2) continue;
                // Overlaps in turn: none, a quarter, a half, all but one LOR.
                const std::size_t overlaps[] = {0, n / 4, n / 2, n - 1};
                BirminghamOptions opt{
                    .sample_size = n, .overlap = overlaps[settings % 4], .fopt = fopt};
                ASSERT_NO_THROW(opt.validate());
                ++settings;
                const std::size_t count = peptkit::locate::birmingham_sample_count(all.size(), opt);
                ASSERT_GT(count, 0u);
                ASSERT_LE((count - 1) * opt.step() + n, all.size());
                // The windows compared: about 5e7 LORs times the passes, evenly spread.
                const double passes = 1.0 + static_cast<double>(n) * (1.0 - fopt);
                const auto want = static_cast<std::size_t>(5e7 / (static_cast<double>(n) * passes));
                const std::size_t windows = std::clamp<std::size_t>(want, 3, 300);
                const std::size_t stride = std::max<std::size_t>(1, count / windows);
                for (std::size_t k = 0; k < count; k += stride) {
                    LorBlock s = slice(all, k * opt.step(), n);
                    Location fast = ws.locate(s.view(), fopt);
                    Location ref = reference_locate(s, fopt);
                    ASSERT_TRUE(same_location(fast, ref))
                        << name << ", sample size " << n << ", overlap " << opt.overlap << ", fopt "
                        << fopt << ", window " << k;
                    ++compared;
                }
            }
        }
    }
    EXPECT_EQ(settings, 340u);
    EXPECT_GT(compared, 70000u);
}

// Finite but absurd coordinates end instead of looping (the readers refuse such values; this is
// the method's own guard): beyond what the distances can hold (1e200, 1e300 mm) with no answer;
// an LOR 1e20 mm away is trimmed like any far one.
TEST(Birmingham, HugeCoordinatesEndWithoutAnAnswer) {
    std::mt19937_64 rng(8);
    LorBlock lors;
    add_source_lors(lors, {1, 2, 3}, 200, 2.0, 0.2, rng);
    {
        // 1e155 mm made the passes loop forever: it ends now (with a meaningless point).
        LorBlock s = lors;
        s.x1[5] = 1e155;
        (void)peptkit::locate::birmingham_locate(s.view(), 0.5);
    }
    for (double big : {1e300, 1e200}) {
        LorBlock s = lors;
        s.x1[5] = big;
        const Location l = peptkit::locate::birmingham_locate(s.view(), 0.5);
        EXPECT_TRUE(std::isnan(l.x)) << big;
        peptkit::core::LocationBlock found;
        EXPECT_EQ(peptkit::locate::birmingham_locate_samples(
                      s.view(), {.sample_size = 200, .overlap = 0, .fopt = 0.5}, found),
                  1u);
        EXPECT_TRUE(found.empty());
    }
    LorBlock all_big = lors;
    for (double& x : all_big.x1) x = 1e300;
    (void)peptkit::locate::birmingham_locate(all_big.view(), 0.05);  // ends
    LorBlock far = lors;
    far.x1[5] = 1e20;
    const Location l = peptkit::locate::birmingham_locate(far.view(), 0.5);
    const Location ref = peptkit::locate::birmingham_locate(lors.view(), 0.5);
    EXPECT_TRUE(std::isfinite(l.x));
    EXPECT_NEAR(l.x, 1.0, 1.0);
    EXPECT_NEAR(ref.x, 1.0, 1.0);
}
