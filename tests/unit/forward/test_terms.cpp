// Each physics term of the scanner model on its own, against its formula.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "compton_sampler.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/random.hpp"
#include "peptkit/forward/count_rates.hpp"
#include "peptkit/forward/detection.hpp"
#include "peptkit/forward/emission.hpp"
#include "peptkit/forward/positron_range.hpp"
#include "peptkit/forward/scatter.hpp"

namespace {

using namespace peptkit::forward;
using peptkit::core::Rng;

TEST(ForwardPositronRange, PalmerFitForF18InWater) {
    PositronRange r;
    // b1 = 4.569 A / Z^1.209, b2 = 1 / (2.873 - 0.02309 Z) with Z = 7.22, A = 13.
    const double b1 = 4.569 * 13.0 / std::pow(7.22, 1.209);
    const double b2 = 1.0 / (2.873 - 0.02309 * 7.22);
    EXPECT_NEAR(r.b1(), b1, 1e-12);
    EXPECT_NEAR(r.b2(), b2, 1e-12);
    const double rmax = r.extrapolated_range(0.6335);
    EXPECT_NEAR(rmax, b1 * 0.6335 * 0.6335 / (b2 + 0.6335), 1e-12);
    // The maximum range of F-18 positrons in water is about 2.4 mm (M. Conti & L. Eriksson,
    // EJNMMI Phys. 3 (2016) 8, Table 1); the fit gives 2.18 mm.
    EXPECT_GT(rmax, 2.0);
    EXPECT_LT(rmax, 2.4);
    EXPECT_EQ(r.extrapolated_range(0.0), 0.0);
    EXPECT_EQ(r.extrapolated_range(-1.0), 0.0);
}

TEST(ForwardPositronRange, OffsetsHaveTheModelsSpread) {
    PositronRange r;
    // Expected per-axis variance: E[(R_ex(E) / 2)^2] with E from the F-18 positron spectrum
    // (positron_range.hpp), by quadrature.
    const double emax = r.e_max_mev;
    double var = 0.0, wsum = 0.0;
    for (int i = 0; i < 8000; ++i) {
        const double e = (i + 0.5) * emax / 8000;
        const double w = r.spectrum(e);
        const double h = 0.5 * r.extrapolated_range(e);
        var += w * h * h;
        wsum += w;
    }
    var /= wsum;
    Rng rng(11);
    const auto sampler = r.sampler();
    const int n = 400000;
    double s2[3] = {0, 0, 0}, s1 = 0;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = sampler.offset(rng);
        for (int k = 0; k < 3; ++k) s2[k] += d[k] * d[k];
        s1 += d.x();
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s2[k] / n, var, 0.02 * var) << k;
    EXPECT_NEAR(s1 / n, 0.0, 5 * std::sqrt(var / n));
    // F-18 in water: 0.38 mm r.m.s. per axis over the spectrum.
    EXPECT_NEAR(std::sqrt(var), 0.377, 0.005);

    // A denser medium shortens the range as 1 / density.
    PositronRange glass = r;
    glass.density = 2.5;
    EXPECT_NEAR(glass.extrapolated_range(0.5), r.extrapolated_range(0.5) / 2.5, 1e-12);
}

TEST(ForwardPositronRange, RejectsBadParameters) {
    PositronRange r;
    r.density = 0.0;
    EXPECT_THROW(r.validate(), peptkit::core::ParameterError);
    r = PositronRange{};
    r.e_max_mev = -1;
    EXPECT_THROW(r.validate(), peptkit::core::ParameterError);
}

TEST(ForwardEmission, IsotropicOverTheWholeSphere) {
    Rng rng(12);
    const int n = 400000;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = isotropic_in_band(rng, DirectionBand{0.0, 1.0});
        ASSERT_NEAR(d.norm(), 1.0, 1e-12);
        mean += d;
        second += d * d.transpose();
    }
    mean /= n;
    second /= n;
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(mean[k], 0.0, 5 * std::sqrt(1.0 / 3 / n));
        EXPECT_NEAR(second(k, k), 1.0 / 3.0, 0.003);
        for (int j = 0; j < k; ++j) EXPECT_NEAR(second(k, j), 0.0, 0.003);
    }
}

TEST(ForwardEmission, BandIsUniformInCosThetaAndAzimuth) {
    Rng rng(13);
    const DirectionBand band{0.6, 0.9};
    const int n = 400000;
    int up = 0;
    double sc = 0, sc2 = 0, cphi = 0, sphi = 0;
    int quadrant[4] = {0, 0, 0, 0};
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = isotropic_in_band(rng, band);
        const double c = std::abs(d.z());
        ASSERT_GE(c, band.lo - 1e-12);
        ASSERT_LE(c, band.hi + 1e-12);
        up += d.z() > 0;
        sc += c;
        sc2 += c * c;
        const double phi = std::atan2(d.y(), d.x());
        cphi += std::cos(phi);
        sphi += std::sin(phi);
        ++quadrant[static_cast<int>(std::floor((phi + M_PI) / (M_PI / 2))) & 3];
    }
    EXPECT_NEAR(static_cast<double>(up) / n, 0.5, 5 * std::sqrt(0.25 / n));
    const double w = band.hi - band.lo;
    EXPECT_NEAR(sc / n, 0.5 * (band.lo + band.hi), 5 * w / std::sqrt(12.0 * n));
    EXPECT_NEAR(sc2 / n - (sc / n) * (sc / n), w * w / 12.0, 2e-4);
    EXPECT_NEAR(cphi / n, 0.0, 0.005);
    EXPECT_NEAR(sphi / n, 0.0, 0.005);
    for (int q : quadrant) EXPECT_NEAR(static_cast<double>(q) / n, 0.25, 0.005);
}

TEST(ForwardEmission, AcollinearityHasTheRequestedFwhm) {
    Rng rng(14);
    Acollinearity acol;  // 0.5 deg FWHM
    const double sigma = acol.sigma_rad();
    EXPECT_NEAR(sigma * 2.0 * std::sqrt(2.0 * std::log(2.0)) * 180.0 / M_PI, 0.5, 1e-12);
    const int n = 200000;
    double s2 = 0, t2 = 0;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = isotropic_in_band(rng, DirectionBand{0.0, 1.0});
        const Eigen::Vector3d b = acollinear_partner(d, sigma, rng);
        ASSERT_NEAR(b.norm(), 1.0, 1e-12);
        Eigen::Vector3d e1, e2;
        orthonormal_basis(d, e1, e2);
        ASSERT_NEAR(e1.dot(d), 0.0, 1e-12);
        ASSERT_NEAR(e2.dot(d), 0.0, 1e-12);
        ASSERT_NEAR(e1.dot(e2), 0.0, 1e-12);
        // Projected angle of the deviation from back-to-back along e1, and the full angle.
        const double a = std::atan2(b.dot(e1), -b.dot(d));
        s2 += a * a;
        const double theta = std::acos(std::clamp(-b.dot(d), -1.0, 1.0));
        t2 += theta * theta;
    }
    EXPECT_NEAR(std::sqrt(s2 / n), sigma, 0.01 * sigma);
    EXPECT_NEAR(t2 / n, 2 * sigma * sigma, 0.02 * 2 * sigma * sigma);
    // Off: exactly back to back.
    acol.enabled = false;
    EXPECT_EQ(acol.sigma_rad(), 0.0);
}

TEST(ForwardScatter, KleinNishinaAngles) {
    ScatterModel m;  // 350 keV threshold
    const double cmin = m.cos_max_angle();
    EXPECT_NEAR(cmin, 2.0 - 511.0 / 350.0, 1e-12);
    // Density of cos(theta) on [cmin, 1]: P^2 (P + 1/P - sin^2), P = 1 / (2 - c).
    auto f = [](double c) {
        const double p = 1.0 / (2.0 - c);
        return p * p * (p + 1.0 / p - (1.0 - c * c));
    };
    const int bins = 20, n = 400000;
    std::vector<double> expected(bins);
    double total = 0;
    for (int b = 0; b < bins; ++b) {
        // Simpson on each bin.
        const double a = cmin + (1 - cmin) * b / bins, c = a + (1 - cmin) / bins;
        expected[b] = (c - a) / 6.0 * (f(a) + 4 * f(0.5 * (a + c)) + f(c));
        total += expected[b];
    }
    // The event loop's sampler (step envelope) against the binned density.
    const ComptonSampler stepped(cmin);
    std::vector<int> h(bins, 0);
    Rng rng(15);
    for (int i = 0; i < n; ++i) {
        const double c = stepped.sample(rng);
        ASSERT_GE(c, cmin);
        ASSERT_LE(c, 1.0);
        ++h[std::min(bins - 1, static_cast<int>((c - cmin) / (1 - cmin) * bins))];
    }
    double chi2 = 0;
    for (int b = 0; b < bins; ++b) {
        const double e = n * expected[b] / total;
        chi2 += (h[b] - e) * (h[b] - e) / e;
    }
    EXPECT_LT(chi2, 43.8);  // 19 degrees of freedom, 99.9 %
    // The density falls from backscatter to a minimum and rises after it: no interior
    // maximum, so the step envelope's height, the larger end of a slice, bounds it there.
    int falls = 0;
    for (int k = 0; k < 2000; ++k) {
        const bool falling = f(-1.0 + k / 1000.0) > f(-1.0 + (k + 1) / 1000.0);
        if (falling) {
            EXPECT_EQ(falls, k) << "the density falls again after rising, at " << k;
            ++falls;
        }
    }
    EXPECT_GT(falls, 0);
    EXPECT_LT(falls, 1000);
    // Scattered photons lose energy: E' = 511 / (2 - cos) >= the threshold.
    EXPECT_NEAR(511.0 / (2.0 - cmin), 350.0, 1e-9);
}

TEST(ForwardDetection, InteractionProbabilityOfNaI) {
    Crystal nai;  // 16 mm, 0.034 /mm
    EXPECT_NEAR(nai.interaction_probability(16.0), 1.0 - std::exp(-0.544), 1e-12);
    EXPECT_EQ(nai.interaction_probability(INFINITY), 1.0);
    Crystal bad = nai;
    bad.recorded_depth = 20.0;
    EXPECT_THROW(bad.validate(), peptkit::core::ParameterError);
    DetectorBlur blur;
    EXPECT_NEAR(blur.sigma() * 2.0 * std::sqrt(2.0 * std::log(2.0)), 7.2, 1e-12);
}

TEST(ForwardCountRates, PointSourceRatesAreTheSinglesModelsClosedForm) {
    CountRateParams p;
    p.efficiency = 0.36;
    p.dead_time_us = 0.4;
    p.window_ns = 20.0;
    ReferencePoint at;
    at.true_efficiency = 0.056;
    at.scattered_efficiency = 0.01;
    at.omega = {0.063, 0.063};
    for (const double a : {0.5, 1.0, 10.0, 30.0, 50.0}) {
        const Rates r = point_source_rates(p, at, a);
        const double pairs = a * 1e6 * f18_positron_fraction;
        const double s = 2 * pairs * 0.36 * 0.063, l = std::exp(-s * 0.4e-6);
        EXPECT_NEAR(r.true_per_s, pairs * 0.36 * 0.36 * l * l * 0.056, 1e-9 * r.true_per_s);
        EXPECT_NEAR(r.scattered_per_s, pairs * 0.36 * 0.36 * l * l * 0.01, 1e-9 * r.true_per_s);
        EXPECT_NEAR(r.random_per_s, 2 * 20e-9 * s * l * s * l, 1e-9 * r.random_per_s);
        EXPECT_NEAR(r.live[0], l, 1e-12);
        EXPECT_EQ(r.live[0], r.live[1]);
    }
    // Low activity: trues proportional to the activity, randoms to its square (the dead time
    // negligible: within 0.1 % at 0.01 MBq).
    const Rates lo = point_source_rates(p, at, 0.01), lo2 = point_source_rates(p, at, 0.02);
    EXPECT_NEAR(lo2.true_per_s / lo.true_per_s, 2.0, 2e-3);
    EXPECT_NEAR(lo2.random_per_s / lo.random_per_s, 4.0, 4e-3);
    // Saturation (paralysable): the trues fall beyond their peak.
    EXPECT_LT(point_source_rates(p, at, 50.0).true_per_s,
              point_source_rates(p, at, 30.0).true_per_s);
}

TEST(ForwardCountRates, SwitchesAndLimits) {
    const CountRateParams p = CountRateParams::adac_forte();
    ReferencePoint at;
    at.true_efficiency = 0.05;
    at.omega = {0.06, 0.06};
    RandomCoincidences randoms;
    const Rates on = point_source_rates(p, at, 10.0, randoms);
    randoms.enabled = false;
    const Rates off = point_source_rates(p, at, 10.0, randoms);
    EXPECT_EQ(off.random_per_s, 0.0);
    EXPECT_EQ(off.true_per_s, on.true_per_s);  // one term off leaves the others
    EXPECT_GT(on.random_per_s, 0.0);
    EXPECT_THROW(point_source_rates(p, at, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(point_source_rates(p, at, -1.0), peptkit::core::ParameterError);
    EXPECT_THROW(point_source_rates(p, at, NAN), peptkit::core::ParameterError);
    EXPECT_THROW(point_source_rates(p, at, 1000.5), peptkit::core::ParameterError);
    EXPECT_NO_THROW(point_source_rates(p, at, 100.0));  // saturated, not refused
    CountRateTable t;
    t.points = {{1.0, 8e3, 7e3}, {0.5, 9e3, 8e3}};
    EXPECT_THROW(t.validate(), peptkit::core::ParameterError);
    t.points = {{1.0, 6e3, 7e3}};
    EXPECT_THROW(t.validate(), peptkit::core::ParameterError);
}

}  // namespace
