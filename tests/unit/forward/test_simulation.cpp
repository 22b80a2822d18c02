// The simulation as a whole: rates and fractions, Poisson times, determinism, and how close the
// true LORs pass to their emission points.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;
using V = Eigen::Vector3d;

TrackSamples static_track(const Eigen::Vector3d& p, double duration_ms) {
    TrackSamples s;
    s.push_back(0.0, p.x(), p.y(), p.z());
    s.push_back(duration_ms, p.x(), p.y(), p.z());
    return s;
}

TrackSamples circle(double duration_ms) {
    TrackSamples s;
    for (double t = 0.0; t <= duration_ms; t += 0.5) {
        const double ph = 2 * M_PI * t / 1000.0;
        s.push_back(t, 40.0 * std::cos(ph), 40.0 * std::sin(ph), 10.0 * std::sin(3 * ph));
    }
    return s;
}

// Perpendicular distance from p to the line through a and b, and the fraction w of the way from
// a to b of p's foot point.
double line_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p,
                     double* w = nullptr) {
    const Eigen::Vector3d u = (b - a).normalized();
    const double s = (p - a).dot(u);
    if (w != nullptr) *w = s / (b - a).norm();
    return (p - a - s * u).norm();
}

Eigen::Vector3d end1(const LorBlock& l, std::size_t i) {
    return {l.x1[i], l.y1[i], l.z1[i]};
}
Eigen::Vector3d end2(const LorBlock& l, std::size_t i) {
    return {l.x2[i], l.y2[i], l.z2[i]};
}

TEST(ForwardSimulation, RatesAndFractionsMatchTheModelAtAFixedPoint) {
    // A source at the centre of the Forte at 525 mm (the reference curve's condition): the LOR
    // rate and the share of each kind are the count-rate model's closed form (count_rates.hpp)
    // with the event loop's efficiencies there, up to saturation.
    const Scanner forte = Scanner::adac_forte(525.0);
    for (double activity : {1.0, 10.0, 30.0, 50.0}) {
        const Rates want = forte.point_rates(forte.geometry().fov_centre(), activity);
        const double seconds = activity < 5 ? 8.0 : 2.0;
        SimulationOptions o;
        o.activity_mbq = activity;
        o.seed = 5;
        LorBlock lors;
        TruthBlock truth;
        const auto sum =
            simulate_track(forte, static_track({0, 0, 0}, seconds * 1e3), o, lors, truth);
        const double n = static_cast<double>(sum.lors);
        const double expected = want.total_per_s() * seconds;
        // Poisson error plus the efficiencies' 0.1 %.
        EXPECT_NEAR(n, expected, 4.0 * std::sqrt(expected) + 0.004 * expected) << activity;
        // Fractions of each kind (binomial errors).
        const double ft[3] = {want.true_per_s / want.total_per_s(),
                              want.scattered_per_s / want.total_per_s(),
                              want.random_per_s / want.total_per_s()};
        for (int k = 0; k < 3; ++k) {
            const double f = static_cast<double>(sum.by_kind[k]) / n;
            EXPECT_NEAR(f, ft[k], 4.0 * std::sqrt(ft[k] * (1 - ft[k]) / n) + 0.003)
                << activity << " MBq, kind " << k;
        }
        // The truth agrees with the counts.
        std::uint64_t kinds[3] = {0, 0, 0};
        for (std::size_t i = 0; i < truth.size(); ++i) ++kinds[truth.kind[i]];
        for (int k = 0; k < 3; ++k) EXPECT_EQ(kinds[k], sum.by_kind[k]);
    }
    // Saturation: the trues at 50 MBq are fewer than at 30 (paralysable dead time).
    const V c = forte.geometry().fov_centre();
    EXPECT_LT(forte.point_rates(c, 50.0).true_per_s, forte.point_rates(c, 30.0).true_per_s);
}

TEST(ForwardSimulation, TrueRateFollowsTheDetectionEfficiency) {
    // At 600 mm the centre sees fewer trues than at 525 mm: the heads cover a smaller solid
    // angle (fewer coincidences per decay) and see fewer singles (less dead time).
    const Scanner at600 = Scanner::adac_forte(600.0);
    const Scanner at525 = Scanner::adac_forte(525.0);
    const Rates r600 = at600.point_rates(at600.geometry().fov_centre(), 10.0);
    const Rates r525 = at525.point_rates(at525.geometry().fov_centre(), 10.0);
    EXPECT_LT(r600.true_per_s, 0.9 * r525.true_per_s);
    EXPECT_GT(r600.true_per_s, 0.6 * r525.true_per_s);
    EXPECT_GT(r600.live[0], r525.live[0]);
    EXPECT_LT(r600.random_per_s, r525.random_per_s);
    SimulationOptions o;
    o.activity_mbq = 10.0;
    LorBlock lors;
    TruthBlock truth;
    const double seconds = 2.0;
    const auto sum = simulate_track(at600, static_track({0, 0, 0}, seconds * 1e3), o, lors, truth);
    const double trues = r600.true_per_s * seconds;
    EXPECT_NEAR(static_cast<double>(sum.by_kind[0]), trues, 4 * std::sqrt(trues) + 0.005 * trues);
    const double randoms = r600.random_per_s * seconds;
    EXPECT_NEAR(static_cast<double>(sum.by_kind[2]), randoms, 4 * std::sqrt(randoms));
}

TEST(ForwardSimulation, DecayTimesArePoissonAcrossChunks) {
    const Scanner forte = Scanner::adac_forte(600.0, Physics{});
    SimulationOptions o;
    o.activity_mbq = 10.0;
    o.chunk_ms = 10.0;
    LorBlock lors;
    TruthBlock truth;
    const double duration = 3000.0;
    simulate_track(forte, static_track({0, 0, 0}, duration), o, lors, truth);
    ASSERT_GT(lors.size(), 100000u);
    // Counts in 1 ms bins (ten per chunk, some straddling no boundary, some at one): the
    // dispersion index variance / mean of a Poisson process is 1 +- sqrt(2 / bins).
    const int bins = static_cast<int>(duration);
    std::vector<int> counts(bins, 0);
    for (double t : lors.t) ++counts[std::min(bins - 1, static_cast<int>(t))];
    double m = 0, v = 0;
    for (int c : counts) m += c;
    m /= bins;
    for (int c : counts) v += (c - m) * (c - m);
    v /= bins - 1;
    EXPECT_NEAR(v / m, 1.0, 4 * std::sqrt(2.0 / bins));
    // Gaps are exponential: P(gap > mean) = 1/e, P(gap > 3 mean) = 1/e^3.
    const double mean_gap = duration / static_cast<double>(lors.size());
    int longer = 0, much_longer = 0;
    for (std::size_t i = 1; i < lors.size(); ++i) {
        ASSERT_GE(lors.t[i], lors.t[i - 1]);
        const double gap = lors.t[i] - lors.t[i - 1];
        longer += gap > mean_gap;
        much_longer += gap > 3 * mean_gap;
    }
    const double n = static_cast<double>(lors.size() - 1);
    EXPECT_NEAR(longer / n, std::exp(-1.0), 4 * std::sqrt(0.25 / n));
    EXPECT_NEAR(much_longer / n, std::exp(-3.0), 4 * std::sqrt(0.05 / n));
    // The first and last 1 ms of the chunks carry their share (no gap at the boundaries).
    double edge = 0, middle = 0;
    for (int b = 0; b < bins; ++b) (b % 10 == 0 || b % 10 == 9 ? edge : middle) += counts[b];
    EXPECT_NEAR(edge / (edge + middle), 0.2, 4 * std::sqrt(0.16 / (edge + middle)));
}

TEST(ForwardSimulation, SameSeedSameOutputWhateverTheThreads) {
    const Scanner forte = Scanner::adac_forte(600.0, Physics{});
    const TrackSamples track = circle(600.0);
    SimulationOptions o;
    o.seed = 77;
    LorBlock a, b, c, d;
    TruthBlock ta, tb, tc, td;
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    simulate_track(forte, track, o, a, ta);
    omp_set_num_threads(2);
    simulate_track(forte, track, o, b, tb);
    omp_set_num_threads(threads);
    SimulationOptions batched = o;
    batched.batch_chunks = 3;
    batched.read_samples = 17;  // the track read in small pieces
    simulate_track(forte, track, batched, c, tc);
    ASSERT_GT(a.size(), 10000u);
    for (const auto* other : {&b, &c}) {
        ASSERT_EQ(other->size(), a.size());
        EXPECT_EQ(other->t, a.t);
        EXPECT_EQ(other->x1, a.x1);
        EXPECT_EQ(other->z2, a.z2);
    }
    // Bit for bit (NaN points of randoms included).
    auto same_bits = [](const std::vector<double>& u, const std::vector<double>& v) {
        return u.size() == v.size() &&
               std::memcmp(u.data(), v.data(), u.size() * sizeof(double)) == 0;
    };
    EXPECT_EQ(tb.kind, ta.kind);
    EXPECT_EQ(tc.tracer, ta.tracer);
    EXPECT_TRUE(same_bits(tb.ax, ta.ax));
    EXPECT_TRUE(same_bits(tc.pz, ta.pz));
    // Another seed, another file.
    SimulationOptions other = o;
    other.seed = 78;
    simulate_track(forte, track, other, d, td);
    EXPECT_NE(d.t, a.t);
    EXPECT_NEAR(static_cast<double>(d.size()), static_cast<double>(a.size()),
                5 * std::sqrt(static_cast<double>(a.size())));
}

TEST(ForwardSimulation, TrueLorsPassWithinTheBlurOfTheirEmissionPoint) {
    // Blur alone: the offset at the annihilation point is (1 - w) b1 + w b2 in the face
    // directions, so E[d^2] = sigma^2 ((1 - w)^2 + w^2) (1 + u_z^2) for direction u.
    Physics ph = Physics::geometry_only();
    ph.blur.enabled = true;
    const Scanner forte = Scanner::adac_forte(600.0, ph);
    const double sigma = ph.blur.sigma();
    LorBlock lors;
    TruthBlock truth;
    SimulationOptions o;
    simulate_track(forte, circle(1000.0), o, lors, truth);
    ASSERT_GT(lors.size(), 20000u);
    double ratio = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < lors.size(); ++i) {
        ASSERT_EQ(truth.kind_at(i), LorKind::true_coincidence);
        const Eigen::Vector3d a(truth.ax[i], truth.ay[i], truth.az[i]);
        ASSERT_EQ(a, Eigen::Vector3d(truth.px[i], truth.py[i], truth.pz[i]));  // no range
        double w = 0;
        const double d = line_distance(end1(lors, i), end2(lors, i), a, &w);
        const Eigen::Vector3d u = (end2(lors, i) - end1(lors, i)).normalized();
        ratio += d * d / (sigma * sigma * ((1 - w) * (1 - w) + w * w) * (1 + u.z() * u.z()));
        worst = std::max(worst, d / sigma);
    }
    ratio /= static_cast<double>(lors.size());
    EXPECT_NEAR(ratio, 1.0, 0.03);
    EXPECT_LT(worst, 7.0);  // 2D Gaussian: P(r > 7 sigma) = 2e-11 per LOR
}

TEST(ForwardSimulation, BackProjectedResolutionOfTheForteIsAbout6MmFwhm) {
    // Every term on, a point source at the centre: where the true LORs cross the source's
    // plane z = 300 mm. The camera's resolution is about 6 mm FWHM for a back-projected point
    // (the Positron Imaging Centre's description of the ADAC Forte: docs/scanner-model.md, "The
    // terms"). In a water cylinder of radius 20 mm (along y), for scattered LORs.
    Physics ph;
    CylinderShape water;
    water.centre = {190, 255, 300};
    water.axis = Eigen::Vector3d::UnitY();
    water.radius = 20.0;
    water.length = 200.0;
    ph.medium.regions = {MediumRegion::make(water, find_material("water"))};
    const Scanner forte = Scanner::adac_forte(600.0, ph);
    LorBlock lors;
    TruthBlock truth;
    SimulationOptions o;
    simulate_track(forte, static_track({0, 0, 0}, 1500.0), o, lors, truth);
    std::vector<double> dx, dist_true, dist_scattered;
    for (std::size_t i = 0; i < lors.size(); ++i) {
        const Eigen::Vector3d a = end1(lors, i), b = end2(lors, i);
        const Eigen::Vector3d src(truth.ax[i], truth.ay[i], truth.az[i]);
        if (truth.kind_at(i) == LorKind::random) {
            EXPECT_TRUE(std::isnan(truth.ax[i]));
            EXPECT_EQ(truth.tracer[i], -1);
            continue;
        }
        EXPECT_LT((src - Eigen::Vector3d(190, 255, 300)).norm(), 20.0);  // positron range
        const double d = line_distance(a, b, src);
        if (truth.kind_at(i) == LorKind::scattered) {
            dist_scattered.push_back(d);
            continue;
        }
        dist_true.push_back(d);
        const double s = (300.0 - a.z()) / (b.z() - a.z());
        dx.push_back(a.x() + s * (b.x() - a.x()) - 190.0);
    }
    ASSERT_GT(dx.size(), 30000u);
    auto quantile = [](std::vector<double> v, double q) {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(q * v.size()), v.end());
        return v[static_cast<std::size_t>(q * v.size())];
    };
    // FWHM from the interquartile range of the core (Gaussian: FWHM = 2.355 IQR / 1.349).
    const double fwhm = 2.3548 * (quantile(dx, 0.75) - quantile(dx, 0.25)) / 1.349;
    std::printf("back-projected point at the centre of the default Forte: %.2f mm FWHM\n", fwhm);
    EXPECT_GT(fwhm, 5.5);
    EXPECT_LT(fwhm, 6.5);
    // 99 % of the true LORs pass within 10 mm of their annihilation point.
    EXPECT_LT(quantile(dist_true, 0.99), 10.0);
    // Scattered LORs miss by much more.
    EXPECT_GT(quantile(dist_scattered, 0.5), 4.0 * quantile(dist_true, 0.5));
}

TEST(ForwardSimulation, DurationAndTimeSpan) {
    const Scanner forte = Scanner::adac_forte(600.0, Physics{});
    TrackSamples track = circle(1000.0);
    for (auto& t : track.t) t += 5000.0;  // times need not start at zero
    SimulationOptions o;
    o.duration_ms = 250.0;
    LorBlock lors;
    TruthBlock truth;
    const auto sum = simulate_track(forte, track, o, lors, truth);
    ASSERT_FALSE(lors.empty());
    EXPECT_GE(lors.t.front(), 5000.0);
    EXPECT_LT(lors.t.back(), 5250.0);
    EXPECT_EQ(sum.t_begin, 5000.0);
    EXPECT_EQ(sum.t_end, 5250.0);
    EXPECT_EQ(sum.chunks,
              static_cast<std::uint64_t>(std::ceil(250.0 / o.chunk_ms)));  // 13 of 20 ms
    // A one-sample track spans no time.
    TrackSamples one;
    one.push_back(0, 0, 0, 0);
    EXPECT_THROW(simulate_track(forte, one, o, lors, truth), InputError);
    o.activity_mbq = 0.0;
    EXPECT_THROW(simulate_track(forte, track, o, lors, truth), ParameterError);
}

TEST(ForwardSimulation, SeveralTracersShareTheSinglesAndKeepTheirIdentity) {
    const Scanner forte = Scanner::adac_forte(600.0, Physics{});
    TrackSamples two;
    two.tracers = 2;
    for (double t : {0.0, 1000.0}) {
        two.t.push_back(t);
        for (double x : {-60.0, 60.0}) {
            two.x.push_back(x);
            two.y.push_back(0.0);
            two.z.push_back(0.0);
        }
    }
    SimulationOptions o;
    o.activity_mbq = 5.0;  // each: the heads' singles add up
    LorBlock lors;
    TruthBlock truth;
    const auto sum = simulate_track(forte, two, o, lors, truth);
    EXPECT_EQ(sum.tracers, 2u);
    std::size_t n[2] = {0, 0};
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth.kind_at(i) != LorKind::true_coincidence) continue;
        const int k = truth.tracer[i];
        ASSERT_TRUE(k == 0 || k == 1);
        ++n[k];
        EXPECT_NEAR(truth.px[i], 190.0 + (k == 0 ? -60.0 : 60.0), 1e-9);
    }
    // Symmetric positions: equal shares.
    EXPECT_NEAR(static_cast<double>(n[0]), static_cast<double>(n[1]),
                5 * std::sqrt(static_cast<double>(n[0] + n[1])));
    // The randoms: 2 tau_c S_1 L_1 S_2 L_2 of the two tracers' singles together (1 s).
    const V c = forte.geometry().fov_centre();
    const std::vector<V> at{c + V(-60, 0, 0), c + V(60, 0, 0)};
    const std::vector<double> a{5.0, 5.0};
    const double randoms = forte.singles_rates(at, a).random_per_s;
    EXPECT_NEAR(static_cast<double>(sum.by_kind[2]), randoms, 5 * std::sqrt(randoms));
}

}  // namespace
