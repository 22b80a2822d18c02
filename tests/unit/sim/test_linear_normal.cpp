// The linear spring-dashpot normal part (linear_normal.hpp) on its own, against the damped
// oscillator's closed forms computed here: its coefficients K = (pi^2 + ln^2 e) / t_c^2 and
// G = -2 ln(e) / t_c; its force m (K delta + G v_n); a binary collision integrated here with the
// part's force (classical Runge-Kutta, t_c / 20000, unclipped) following
// delta(t) = v0 / w e^(-eta t) sin(w t), lasting t_c and rebounding at e v0 whatever the mass;
// the duration and overlap bound it reports; out-of-range t_c and e refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "contact_collision.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/linear_normal.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;

LinearNormal::Pair pair_of(double tc, double e) {
    ResolvedPair r;
    r.contact_time = tc;
    r.restitution = e;
    return LinearNormal::make(r);
}

// A collision of reduced mass m entering at v0, integrated here with the part's force in steps
// of t_c / 20000 (unclipped); the overlap sampled at t_c / 2.
peptkit::testing::NormalCollision collide(const LinearNormal::Pair& p, double tc, double m,
                                          double v0) {
    const auto accel = [&](double delta, double rate) {
        return -LinearNormal::force(p, peptkit::testing::contact_input(delta, m, 0.001), rate) / m;
    };
    return peptkit::testing::integrate_normal_collision(accel, v0, tc / 20000.0, 10000);
}

}  // namespace

TEST(LinearNormal, CoefficientsAreTheDampedOscillatorsOfTcAndE) {
    for (double tc : {1e-5, 1e-4, 5e-4}) {
        for (double e : {0.1, 0.5, 0.8, 1.0}) {
            const LinearNormal::Pair p = pair_of(tc, e);
            const double ln_e = std::log(e);
            EXPECT_DOUBLE_EQ(p.stiffness_per_mass, (pi * pi + ln_e * ln_e) / (tc * tc));
            EXPECT_NEAR(p.damping_per_mass, -2.0 * ln_e / tc, 1e-12 / tc);
        }
    }
    // e = 1: no damping, K = (pi / t_c)^2.
    EXPECT_EQ(pair_of(1e-4, 1.0).damping_per_mass, 0.0);
}

TEST(LinearNormal, ForceIsSpringPlusDashpotScaledByTheReducedMass) {
    const LinearNormal::Pair p = pair_of(2e-4, 0.7);
    const double m = 3e-5, delta = 4e-6;
    for (double v_n : {-0.3, 0.0, 0.5}) {
        const double k_n = m * p.stiffness_per_mass, gamma_n = m * p.damping_per_mass;
        EXPECT_NEAR(LinearNormal::force(p, peptkit::testing::contact_input(delta, m, 0.001), v_n),
                    k_n * delta + gamma_n * v_n, 1e-12 * (k_n * delta + std::abs(gamma_n * v_n)));
    }
    // Twice the mass, twice the force: the law is per unit reduced mass.
    EXPECT_DOUBLE_EQ(
        LinearNormal::force(p, peptkit::testing::contact_input(delta, 2 * m, 0.001), 0.2),
        2.0 * LinearNormal::force(p, peptkit::testing::contact_input(delta, m, 0.001), 0.2));
}

TEST(LinearNormal, CollisionLastsTcAndReboundsAtEWhateverTheMass) {
    const double tc = 1e-4, v0 = 0.8;
    for (double e : {0.2, 0.5, 0.8, 0.95, 1.0}) {
        for (double m : {1e-6, 4e-4}) {
            const peptkit::testing::NormalCollision c = collide(pair_of(tc, e), tc, m, v0);
            EXPECT_NEAR(c.rebound, e * v0, 1e-7 * v0) << "e = " << e << ", m = " << m;
            EXPECT_NEAR(c.duration, tc, 1e-6 * tc) << "e = " << e << ", m = " << m;
            // delta(t_c / 2) = v0 / w e^(-eta t_c / 2), w = pi / t_c, eta = -ln(e) / t_c.
            const double w = pi / tc, eta = -std::log(e) / tc;
            EXPECT_NEAR(c.sampled_overlap, v0 / w * std::exp(-eta * tc / 2.0), 1e-8 * v0 / w)
                << "e = " << e;
        }
    }
}

TEST(LinearNormal, ReportsTcAsDurationAndBoundsTheLargestOverlap) {
    const double tc = 3e-4, v0 = 1.5, m = 2e-5;
    for (double e : {0.3, 0.8, 1.0}) {
        const LinearNormal::Pair p = pair_of(tc, e);
        EXPECT_NEAR(LinearNormal::duration(p, m, 0.002, v0), tc, 1e-12 * tc);
        const double bound = LinearNormal::max_overlap(p, m, 0.002, v0);
        const double largest = collide(p, tc, m, v0).largest_overlap;
        EXPECT_LE(largest, bound * (1.0 + 1e-9)) << "e = " << e;
        // Undamped, the bound is reached: v0 / w with w = sqrt(K).
        if (e == 1.0) {
            EXPECT_NEAR(largest, v0 * tc / pi, 1e-8 * v0 * tc / pi);
        }
    }
}

TEST(LinearNormal, OutOfRangeContactTimeOrRestitutionIsRefused) {
    EXPECT_THROW(pair_of(0.0, 0.8), peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(-1e-4, 0.8), peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(std::numeric_limits<double>::infinity(), 0.8),
                 peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(std::numeric_limits<double>::quiet_NaN(), 0.8),
                 peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(1e-4, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(1e-4, 1.0001), peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(1e-4, std::numeric_limits<double>::quiet_NaN()),
                 peptkit::core::ParameterError);
    EXPECT_NO_THROW(pair_of(1e-4, 1.0));
}
