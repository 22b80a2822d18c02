// The peak structure of E(t) (peak_structure.hpp) on signals built with a known structure: a
// main peak per period with a smaller maximum before it, the first main peak 30 % higher than
// the others; the same without the secondary maxima, or with ones below the prominence
// threshold, or with noise; prominences worked out by hand on short sequences (one reaching
// back over a period's boundary); a short first stretch joined to the next period.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "peptkit/sim_analysis/peak_structure.hpp"

namespace {

using namespace peptkit::sim_analysis;
constexpr double pi = std::numbers::pi;

struct Signal {
    std::vector<double> t, e;
};

// The Letter's drum (omega = pi / 2, n = 5: periods of 0.8 s) over three revolutions, every
// 5 ms. Each period [k P, (k + 1) P): a base of 1, the main peak a Gaussian bump of height 2
// (2.9 in the first period: a peak E 30 % higher) at 0.7 P, and a secondary bump of height
// `secondary` at 0.35 P; both of standard deviation 0.03 P (so far apart that between them E
// comes back to the base to 1e-7). Noise of `sigma`.
Signal pentagram_like(double secondary, double sigma, unsigned seed = 1) {
    const double period = 0.8, width = 0.03 * period;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    Signal s;
    for (int i = 0; i < 2400; ++i) {
        const double t = 0.005 * i;
        const int k = static_cast<int>(std::floor(t / period));
        const double u = t - k * period;
        const double main = k == 0 ? 2.9 : 2.0;
        const double e = 1.0 + main * std::exp(-0.5 * std::pow((u - 0.7 * period) / width, 2)) +
                         secondary * std::exp(-0.5 * std::pow((u - 0.35 * period) / width, 2));
        s.t.push_back(t);
        s.e.push_back(e + (sigma > 0 ? noise(rng) : 0.0));
    }
    return s;
}

}  // namespace

TEST(SimAnalysisPeaks, SecondaryMaximaBeforeEachPeakAndAHigherFirstPeakAreFound) {
    const Signal s = pentagram_like(0.8, 0.0);
    const PeakStructure p = peak_structure(s.t, s.e, 0.005, pi / 2, 5, 0.0, {});
    ASSERT_EQ(p.periods.size(), 15u);
    EXPECT_EQ(p.counted, 15u);
    EXPECT_EQ(p.with_secondary, 15u);
    EXPECT_TRUE(p.secondary_present);
    for (std::size_t k = 0; k < 15; ++k) {
        const PeriodPeaks& pp = p.periods[k];
        EXPECT_NEAR(pp.start, 0.8 * k, 1e-9);
        EXPECT_NEAR(pp.main_time, 0.8 * k + 0.56, 0.0051);
        EXPECT_NEAR(pp.main_value, k == 0 ? 3.9 : 3.0, 1e-3);
        ASSERT_EQ(pp.secondary.size(), 1u) << "period " << k;
        EXPECT_NEAR(pp.secondary[0].time, 0.8 * k + 0.28, 0.0051);
        // Its prominence: 0.8 over the base of 1, of a rise of 2 (2.9 in the first period).
        EXPECT_NEAR(pp.secondary[0].prominence, 0.8 / (k == 0 ? 2.9 : 2.0), 1e-4);
    }
    EXPECT_NEAR(p.first_ratio, 1.3, 1e-3);
    EXPECT_TRUE(p.first_higher);  // at the default threshold of 1.2
    PeakOptions stricter;
    stricter.first_ratio = 1.35;
    EXPECT_FALSE(peak_structure(s.t, s.e, 0.005, pi / 2, 5, 0.0, stricter).first_higher);
}

TEST(SimAnalysisPeaks, WithoutSecondaryBumpsOrBelowTheThresholdTheyAreAbsent) {
    for (const double secondary : {0.0, 0.1}) {  // 0.1: 5 % of the rise or less, under 20 %
        const Signal s = pentagram_like(secondary, 0.0);
        const PeakStructure p = peak_structure(s.t, s.e, 0.005, pi / 2, 5, 0.0, {});
        EXPECT_EQ(p.with_secondary, 0u) << secondary;
        EXPECT_FALSE(p.secondary_present);
        EXPECT_TRUE(p.first_higher);
    }
    // A lower threshold counts the small bumps.
    PeakOptions low;
    low.prominence = 0.03;
    const Signal s = pentagram_like(0.1, 0.0);
    EXPECT_EQ(peak_structure(s.t, s.e, 0.005, pi / 2, 5, 0.0, low).with_secondary, 15u);
}

TEST(SimAnalysisPeaks, NoiseMakesNoSecondaryMaxima) {
    // Noise of 1 % of the rise: many local maxima of its own, none of 20 % prominence.
    const Signal s = pentagram_like(0.0, 0.02, 3);
    const PeakStructure p = peak_structure(s.t, s.e, 0.005, pi / 2, 5, 0.0, {});
    EXPECT_EQ(p.with_secondary, 0u);
    const Signal t = pentagram_like(0.8, 0.02, 3);
    EXPECT_EQ(peak_structure(t.t, t.e, 0.005, pi / 2, 5, 0.0, {}).with_secondary, 15u);
}

TEST(SimAnalysisPeaks, ProminenceAsWorkedOutByHand) {
    // One period of 8 samples (n = 5, dt = 1 s, omega = 2 pi / 40): E = 0 1 3 2 2.5 1 5 0.
    // The main peak 5 (index 6), rise 5. Index 2 (3): nothing higher on the left, lowest 0
    // there; on the right the lowest before the 5 is 1: prominence 3 - 1 = 2 (0.4 of the rise).
    // Index 4 (2.5): the 3 on its left with 2 between, 1 on its right: 2.5 - 2 = 0.5 (0.1).
    const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7}, e{0, 1, 3, 2, 2.5, 1, 5, 0};
    const double omega = 2 * pi / 40;
    PeakOptions tenth;
    tenth.prominence = 0.1;
    const PeakStructure p = peak_structure(t, e, 1.0, omega, 5, 0.0, tenth);
    ASSERT_EQ(p.periods.size(), 1u);
    const PeriodPeaks& pp = p.periods[0];
    EXPECT_EQ(pp.main_time, 6.0);
    EXPECT_EQ(pp.rise, 5.0);
    ASSERT_EQ(pp.secondary.size(), 2u);
    EXPECT_EQ(pp.secondary[0].time, 2.0);
    EXPECT_NEAR(pp.secondary[0].prominence, 0.4, 1e-12);
    EXPECT_EQ(pp.secondary[1].time, 4.0);
    EXPECT_NEAR(pp.secondary[1].prominence, 0.1, 1e-12);
    PeakOptions o;
    o.prominence = 0.15;
    EXPECT_EQ(peak_structure(t, e, 1.0, omega, 5, 0.0, o).periods[0].secondary.size(), 1u);
    EXPECT_TRUE(std::isnan(p.first_ratio));  // one period: nothing to compare with
}

TEST(SimAnalysisPeaks, ABumpJustAfterABoundaryIsMeasuredFromTheValleyBeforeIt) {
    // Two periods of 4 samples: E = 0 5 0.5 0.2 | 2.5 1 4 0. The 2.5 opens the second period;
    // its prominence reaches back over the boundary to the valley 0.2, bounded by the 5: it is
    // 2.5 - max(0.2, 1) = 1.5, 0.375 of the period's rise of 4.
    const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7}, e{0, 5, 0.5, 0.2, 2.5, 1, 4, 0};
    const PeakStructure p = peak_structure(t, e, 1.0, 2 * pi / 20, 5, 0.0, {});
    ASSERT_EQ(p.periods.size(), 2u);
    EXPECT_TRUE(p.periods[0].secondary.empty());
    ASSERT_EQ(p.periods[1].secondary.size(), 1u);
    EXPECT_EQ(p.periods[1].secondary[0].time, 4.0);
    EXPECT_NEAR(p.periods[1].secondary[0].prominence, 0.375, 1e-12);
}

TEST(SimAnalysisPeaks, AShortFirstStretchIsJoinedToTheNextPeriod) {
    // The boundaries at omega t = theta_0 + 2 pi k / 5. With theta_0 = 0.2 (2 pi / 5) the first
    // after t = 0 is at 0.2 P: the stretch [0, 0.16 s) is joined to [0.16, 0.96 s). With
    // theta_0 = -0.3 (2 pi / 5) it is at 0.7 P: the stretch [0, 0.56 s) is a period of its own.
    const Signal s = pentagram_like(0.0, 0.0);
    const double unit = 2 * pi / 5;
    const PeakStructure joined = peak_structure(s.t, s.e, 0.005, pi / 2, 5, 0.2 * unit, {});
    EXPECT_NEAR(joined.periods[0].start, 0.0, 1e-12);
    EXPECT_NEAR(joined.periods[0].end, 0.96, 1e-9);
    EXPECT_NEAR(joined.periods[0].coverage, 1.2, 1e-3);
    EXPECT_NEAR(joined.periods[1].start, 0.96, 1e-9);
    const PeakStructure own = peak_structure(s.t, s.e, 0.005, pi / 2, 5, -0.3 * unit, {});
    EXPECT_NEAR(own.periods[0].end, 0.56, 1e-9);
    EXPECT_NEAR(own.periods[0].coverage, 0.7, 1e-3);
    EXPECT_TRUE(own.periods[0].counted);
    // The record's last stretch, 0.3 of a period (t from 11.76 to 12 s), is not counted.
    EXPECT_FALSE(own.periods.back().counted);
    EXPECT_NEAR(own.periods.back().coverage, 0.3, 1e-3);
}
