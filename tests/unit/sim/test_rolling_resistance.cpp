// The constant-torque rolling resistance (rolling_resistance.hpp) against its law written out
// here, M_r = -mu_r R f_n w_r / |w_r| with w_r the relative spin's part in the tangent plane:
// for many spins and normals its size is the bound mu_r R f_n whatever |w_r|, it lies in the
// tangent plane against w_r, so its power M_r . w_rel = -mu_r R f_n |w_r| always dissipates;
// twisting about the normal and no spin give nothing, as does mu_r = 0; it is linear in f_n;
// a negative or non-finite mu_r is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "contact_collision.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/rolling_resistance.hpp"

using namespace peptkit::sim;

namespace {

ContactInput contact(const Vec3& normal, const Vec3& spin, double radius) {
    ContactInput in = peptkit::testing::contact_input(1e-6, 1e-4, radius, normal);
    in.rolling_velocity = spin;
    return in;
}

ConstantTorqueRolling::Pair pair_of(double mu_r) {
    ResolvedPair r;
    r.rolling_friction = mu_r;
    return ConstantTorqueRolling::make(r);
}

}  // namespace

TEST(ConstantTorqueRolling, TorqueHasTheBoundsSizeAgainstTheRollingSpinWhateverItsSpeed) {
    const double mu_r = 0.03, R = 0.0015, f_n = 2.5;
    const ConstantTorqueRolling::Pair p = pair_of(mu_r);
    EXPECT_EQ(p.coefficient, mu_r);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> gauss;
    for (int k = 0; k < 200; ++k) {
        const Vec3 n = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        // Spins from 1e-6 to 1e3 rad/s.
        const double speed = std::pow(10.0, -6.0 + 9.0 * (k % 10) / 9.0);
        const Vec3 w = speed * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        const Vec3 w_r = w - n * n.dot(w);
        const Vec3 m = ConstantTorqueRolling::torque(p, contact(n, w, R), f_n);
        EXPECT_NEAR(m.norm(), mu_r * R * f_n, 1e-12 * mu_r * R * f_n) << k;
        EXPECT_NEAR(m.dot(n), 0.0, 1e-12 * m.norm()) << k;
        EXPECT_NEAR(m.normalized().dot(w_r.normalized()), -1.0, 1e-12) << k;
        // The power against the relative spin: always dissipated, at the rolling part's rate.
        EXPECT_NEAR(m.dot(w), -mu_r * R * f_n * w_r.norm(), 1e-9 * mu_r * R * f_n * w_r.norm())
            << k;
    }
}

TEST(ConstantTorqueRolling, TwistingNoSpinOrNoCoefficientGiveNoTorque) {
    const Vec3 n = Vec3(1.0, 2.0, -2.0) / 3.0;
    EXPECT_EQ(ConstantTorqueRolling::torque(pair_of(0.05), contact(n, 40.0 * n, 0.002), 1.0),
              Vec3::Zero());
    EXPECT_EQ(ConstantTorqueRolling::torque(pair_of(0.05), contact(n, Vec3::Zero(), 0.002), 1.0),
              Vec3::Zero());
    EXPECT_EQ(ConstantTorqueRolling::torque(pair_of(0.0), contact(n, Vec3(5.0, 0, 0), 0.002), 1.0),
              Vec3::Zero());
}

TEST(ConstantTorqueRolling, TorqueIsLinearInTheNormalForceAndTheRadius) {
    const ConstantTorqueRolling::Pair p = pair_of(0.02);
    const Vec3 n = Vec3::UnitY(), w(3.0, 1.0, -4.0);
    const Vec3 base = ConstantTorqueRolling::torque(p, contact(n, w, 0.001), 1.0);
    // w_r = (3, 0, -4): the torque is 0.02 * 0.001 * 1 along -(3, 0, -4) / 5.
    EXPECT_NEAR((base - 2e-5 * Vec3(-0.6, 0.0, 0.8)).norm(), 0.0, 1e-18);
    EXPECT_NEAR((ConstantTorqueRolling::torque(p, contact(n, w, 0.001), 3.0) - 3.0 * base).norm(),
                0.0, 1e-18);
    EXPECT_NEAR((ConstantTorqueRolling::torque(p, contact(n, w, 0.004), 1.0) - 4.0 * base).norm(),
                0.0, 1e-18);
    EXPECT_EQ(ConstantTorqueRolling::torque(p, contact(n, w, 0.001), 0.0).norm(), 0.0);
}

TEST(ConstantTorqueRolling, NegativeOrNonFiniteCoefficientIsRefused) {
    EXPECT_THROW(pair_of(-1e-3), peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(std::numeric_limits<double>::quiet_NaN()), peptkit::core::ParameterError);
    EXPECT_THROW(pair_of(std::numeric_limits<double>::infinity()), peptkit::core::ParameterError);
    EXPECT_NO_THROW(pair_of(0.0));
}
