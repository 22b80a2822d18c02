// The Letter's model E = A / cos^2(phi) and its fit (cos2_fit.hpp): the model's phase stays
// within pi / n of theta_0, so it is finite and periodic; A and theta_0 of noisy synthetic
// records are recovered within their stated errors, and those errors are the right size (over
// many noise seeds about 95 % of the estimates lie within two of them, and the error of A is
// the linear least-squares one computed here); theta_0 near the period's edge and given outside
// it comes back reduced; the guard against the pole (n < 3) and short records.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim_analysis/cos2_fit.hpp"

namespace {

using namespace peptkit::sim_analysis;
constexpr double pi = std::numbers::pi;

struct Record {
    std::vector<double> t, e;
};

// A / cos^2 of the angle reduced here as the header states, sampled every dt for `duration`,
// with Gaussian noise of `sigma`.
Record model_record(double omega, int n, double a, double theta0, double duration, double dt,
                    double sigma, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    Record r;
    const double period = 2 * pi / n;
    for (double t = 0.0; t < duration - 0.5 * dt; t += dt) {
        double phi = std::fmod(omega * t - theta0 + pi / n, period);
        if (phi < 0) phi += period;
        phi -= pi / n;
        r.t.push_back(t);
        r.e.push_back(a / (std::cos(phi) * std::cos(phi)) + (sigma > 0 ? noise(rng) : 0.0));
    }
    return r;
}

}  // namespace

TEST(SimAnalysisCos2Fit, ThePhaseStaysWithinPiOverNSoTheModelIsFinite) {
    // With theta reduced alone into [0, 2 pi / 5) and theta_0 = -pi / 5 subtracted after it,
    // the angle would reach 3 pi / 5 = 108 degrees, past the pole at 90: the model reduces
    // omega t - theta_0 itself.
    const double omega = pi / 2, a = 1.0;
    for (int n : {3, 5, 6, 12}) {
        const double bound = 1.0 / std::pow(std::cos(pi / n), 2);
        for (double theta0 : {-pi / n, -0.1, 0.0, 0.3 / n, pi / n - 1e-9}) {
            for (int k = 0; k < 4000; ++k) {
                const double t = 0.001 * k;
                const double phi = cos2_phase(t, omega, n, theta0);
                EXPECT_GE(phi, -pi / n);
                EXPECT_LT(phi, pi / n);
                const double e = cos2_model(t, omega, n, a, theta0);
                EXPECT_GE(e, a * (1 - 1e-15));
                EXPECT_LE(e, a * bound * (1 + 1e-12)) << "n " << n;
                // Periodic with 2 pi / (n omega).
                EXPECT_NEAR(cos2_model(t + 2 * pi / (n * omega), omega, n, a, theta0), e,
                            1e-9 * bound);
            }
        }
    }
    // The minimum A at omega t = theta_0, the cusp A / cos^2(36 deg) = 1.528 A halfway (n = 5).
    EXPECT_NEAR(cos2_model(0.2 / omega, omega, 5, 2.0, 0.2), 2.0, 1e-12);
    EXPECT_NEAR(cos2_model((0.2 + pi / 5 - 1e-12) / omega, omega, 5, 2.0, 0.2),
                2.0 / std::pow(std::cos(pi / 5), 2), 1e-9);
}

TEST(SimAnalysisCos2Fit, NoisyRecordGivesAAndTheta0WithinTheirStatedErrors) {
    // The Letter's drum: omega = pi / 2, n = 5, two revolutions every 5 ms; A = 2 mJ, theta_0 =
    // 0.3 rad, noise 5 % of A.
    const double omega = pi / 2, a = 2e-3, theta0 = 0.3, sigma = 1e-4;
    const Record r = model_record(omega, 5, a, theta0, 8.0, 0.005, sigma, 7);
    const Cos2Fit f = fit_cos2(r.t, r.e, omega, 5, "test");
    EXPECT_TRUE(f.converged);
    EXPECT_EQ(f.samples, 1600u);
    EXPECT_LT(std::abs(f.amplitude - a), 3 * f.amplitude_error);
    EXPECT_LT(std::abs(f.theta0 - theta0), 3 * f.theta0_error);
    // The error of A when theta_0 is known: linear least squares, sigma / sqrt(sum g^2) with
    // g = sec^2(phi) (the two are nearly uncorrelated by the model's symmetry about theta_0).
    double sgg = 0.0;
    for (double t : r.t) sgg += std::pow(cos2_model(t, omega, 5, 1.0, theta0), 2);
    EXPECT_NEAR(f.amplitude_error, sigma / std::sqrt(sgg), 0.1 * sigma / std::sqrt(sgg));
    EXPECT_NEAR(f.rms, sigma, 0.1 * sigma);
    EXPECT_GT(f.correlation, 0.9);
}

TEST(SimAnalysisCos2Fit, StatedErrorsCoverTheTruthAsOftenAsTheyShould) {
    // 60 records with independent noise: the truth within 2 stated errors in about 95 % of
    // them (binomial: 57 expected, fewer than 51 has a probability below 1 %), for A and
    // theta_0 alike; and the spread of the estimates matches the errors stated.
    const double omega = pi / 2, a = 1.0, theta0 = -0.45, sigma = 0.1;
    int inside_a = 0, inside_theta = 0;
    double sum_a = 0.0, sum_a2 = 0.0, stated = 0.0;
    const int runs = 60;
    for (int k = 0; k < runs; ++k) {
        const Record r = model_record(omega, 5, a, theta0, 4.0, 0.01, sigma, 100 + k);
        const Cos2Fit f = fit_cos2(r.t, r.e, omega, 5, "test");
        inside_a += std::abs(f.amplitude - a) < 2 * f.amplitude_error;
        inside_theta += std::abs(f.theta0 - theta0) < 2 * f.theta0_error;
        sum_a += f.amplitude;
        sum_a2 += f.amplitude * f.amplitude;
        stated += f.amplitude_error / runs;
    }
    EXPECT_GE(inside_a, 51);
    EXPECT_GE(inside_theta, 51);
    const double spread = std::sqrt(sum_a2 / runs - std::pow(sum_a / runs, 2));
    EXPECT_NEAR(spread, stated, 0.3 * stated);
}

TEST(SimAnalysisCos2Fit, Theta0AtTheEdgeOrBeyondComesBackReduced) {
    const double omega = pi / 2;
    // Near -pi / 5 (the period's lower edge, -36 deg): the fit may step past it and is reduced.
    const Record edge = model_record(omega, 5, 1.0, -pi / 5 + 0.01, 4.0, 0.01, 0.0, 1);
    const Cos2Fit fe = fit_cos2(edge.t, edge.e, omega, 5, "test");
    EXPECT_NEAR(fe.amplitude, 1.0, 1e-9);
    EXPECT_NEAR(fe.theta0, -pi / 5 + 0.01, 1e-9);
    EXPECT_NEAR(fe.correlation, 1.0, 1e-12);
    EXPECT_LT(fe.rms, 1e-9);
    // A record made with theta_0 = 0.9 (beyond pi / 5) is the model of 0.9 - 2 pi / 5.
    const Record beyond = model_record(omega, 5, 3.0, 0.9, 4.0, 0.01, 0.0, 1);
    const Cos2Fit fb = fit_cos2(beyond.t, beyond.e, omega, 5, "test");
    EXPECT_NEAR(fb.theta0, 0.9 - 2 * pi / 5, 1e-9);
    EXPECT_NEAR(fb.amplitude, 3.0, 1e-9);
    // A square (n = 4): the same model with its own period.
    const Record square = model_record(omega, 4, 2.0, 0.5, 4.0, 0.01, 0.0, 1);
    const Cos2Fit fs = fit_cos2(square.t, square.e, omega, 4, "test");
    EXPECT_NEAR(fs.theta0, 0.5, 1e-9);
    EXPECT_NEAR(fs.amplitude, 2.0, 1e-9);
}

TEST(SimAnalysisCos2Fit, OrdersBelowThreeAndShortRecordsAreRefused) {
    const Record r = model_record(pi / 2, 5, 1.0, 0.0, 1.0, 0.01, 0.0, 1);
    EXPECT_THROW(fit_cos2(r.t, r.e, pi / 2, 2, "test"), peptkit::core::ParameterError);
    EXPECT_THROW(fit_cos2(r.t, r.e, pi / 2, 0, "test"), peptkit::core::ParameterError);
    EXPECT_THROW(fit_cos2(r.t, r.e, 0.0, 5, "test"), peptkit::core::ParameterError);
    const std::vector<double> t(r.t.begin(), r.t.begin() + 7), e(r.e.begin(), r.e.begin() + 7);
    EXPECT_THROW(fit_cos2(t, e, pi / 2, 5, "test"), peptkit::core::InputError);
}
