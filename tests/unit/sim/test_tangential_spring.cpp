// The Cundall-Strack tangential spring with its Coulomb cap (tangential_spring.hpp), step by step
// against the law written out here: while it sticks, the elongation is the sum of v_t dt and the
// force -k xi - g v_t; once |f_t| would pass mu f_n the force is mu f_n along it and the spring
// is rescaled so that -k xi - g v_t gives that force; a turned normal turns the elongation into
// the new tangent plane with its length kept; no cap, no force; the state's numbers round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/tangential_spring.hpp"

using namespace peptkit::sim;

TEST(TangentialSpring, StickingForceIsTheSpringOfTheSummedSlipPlusTheDashpot) {
    const double k = 300.0, g = 0.02, dt = 1e-6, cap = 1e9;
    const Vec3 n = Vec3::UnitY();
    TangentialElongation s;
    Vec3 xi = Vec3::Zero();
    for (int step = 0; step < 50; ++step) {
        // A slip that turns in the tangent plane from step to step.
        const double a = 0.1 * step;
        const Vec3 v_t(0.3 * std::cos(a), 0.0, 0.3 * std::sin(a));
        xi += v_t * dt;
        const Vec3 f = tangential_spring_force(k, g, cap, n, v_t, dt, s);
        EXPECT_NEAR((f - (-k * xi - g * v_t)).norm(), 0.0, 1e-12 * (-k * xi - g * v_t).norm())
            << step;
        EXPECT_NEAR((s.xi - xi).norm(), 0.0, 1e-12 * xi.norm()) << step;
    }
}

TEST(TangentialSpring, SlidingForceIsCappedAtMuFnAndTheSpringRescaledToIt) {
    const double k = 1000.0, g = 0.05, dt = 1e-5, cap = 0.2;  // cap = mu f_n
    const Vec3 n = Vec3::UnitZ();
    const Vec3 v_t(0.4, -0.3, 0.0);
    TangentialElongation s;
    bool capped = false;
    for (int step = 0; step < 200; ++step) {
        const Vec3 before = s.xi;
        const Vec3 f = tangential_spring_force(k, g, cap, n, v_t, dt, s);
        // Never above the Coulomb bound.
        EXPECT_LE(f.norm(), cap * (1.0 + 1e-12)) << step;
        const Vec3 unclipped = -k * (before + v_t * dt) - g * v_t;
        if (unclipped.norm() > cap) {
            capped = true;
            // At the bound, along the force the spring would have given, against the slip.
            EXPECT_NEAR(f.norm(), cap, 1e-12 * cap) << step;
            EXPECT_NEAR(f.normalized().dot(unclipped.normalized()), 1.0, 1e-12) << step;
            EXPECT_LT(f.dot(v_t), 0.0);
            // The elongation that gives that force.
            EXPECT_NEAR((-k * s.xi - g * v_t - f).norm(), 0.0, 1e-12 * cap) << step;
        } else {
            EXPECT_NEAR((f - unclipped).norm(), 0.0, 1e-12 * cap) << step;
        }
    }
    EXPECT_TRUE(capped);
    // After sliding for long the elongation is the cap's: |xi| = (mu f_n - g |v_t|) / k.
    EXPECT_NEAR(s.xi.norm(), (cap - g * v_t.norm()) / k, 1e-12);
    // The slip stops: the spring, rescaled, pulls back with at most the cap.
    const Vec3 f = tangential_spring_force(k, g, cap, n, Vec3::Zero(), dt, s);
    EXPECT_NEAR(f.norm(), cap - g * v_t.norm(), 1e-12);
}

TEST(TangentialSpring, TurnedNormalTurnsTheElongationKeepingItsLength) {
    const double k = 500.0, g = 0.0, dt = 1e-5, cap = 1e9;
    TangentialElongation s;
    s.xi = Vec3(2e-6, 0.0, 0.0);  // in the plane of the normal y
    // The normal turns by 30 degrees about z: the old elongation leaves the new tangent plane.
    const double a = std::numbers::pi / 6.0;
    const Vec3 n(-std::sin(a), std::cos(a), 0.0);
    const Vec3 f = tangential_spring_force(k, g, cap, n, Vec3::Zero(), dt, s);
    EXPECT_NEAR(s.xi.dot(n), 0.0, 1e-18);
    EXPECT_NEAR(s.xi.norm(), 2e-6, 1e-18);
    // Along the projection of the old one: (cos a, sin a, 0).
    EXPECT_NEAR((s.xi - 2e-6 * Vec3(std::cos(a), std::sin(a), 0.0)).norm(), 0.0, 1e-18);
    EXPECT_NEAR((f + k * s.xi).norm(), 0.0, 1e-15);
    // An elongation along the new normal has no projection: it is dropped, no NaN.
    TangentialElongation along;
    along.xi = Vec3(0.0, 1e-6, 0.0);
    const Vec3 f0 = tangential_spring_force(k, g, cap, Vec3::UnitY(), Vec3::Zero(), dt, along);
    EXPECT_EQ(along.xi.norm(), 0.0);
    EXPECT_EQ(f0.norm(), 0.0);
}

TEST(TangentialSpring, NoNormalForceNoFriction) {
    TangentialElongation s;
    s.xi = Vec3(1e-6, 0.0, 0.0);
    const Vec3 f =
        tangential_spring_force(100.0, 0.01, 0.0, Vec3::UnitY(), Vec3(0.2, 0.0, 0.0), 1e-5, s);
    EXPECT_EQ(f.norm(), 0.0);
    // The spring is left at the elongation of no force: -(0 + g v_t) / k.
    EXPECT_NEAR((s.xi - Vec3(-0.01 * 0.2 / 100.0, 0.0, 0.0)).norm(), 0.0, 1e-18);
}

TEST(TangentialSpring, ElongationRoundTripsThroughItsThreeNumbers) {
    TangentialElongation s;
    s.xi = Vec3(-3.5e-7, 1e-300, 42.0);
    double numbers[TangentialElongation::doubles];
    s.save(numbers);
    EXPECT_EQ(numbers[0], -3.5e-7);
    EXPECT_EQ(numbers[2], 42.0);
    TangentialElongation back;
    back.load(numbers);
    EXPECT_EQ(back.xi, s.xi);
}
