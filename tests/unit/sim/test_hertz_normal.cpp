// The Hertz normal part (hertz_normal.hpp) on its own, against closed forms computed here: the
// pair's moduli 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b and 1/G* = (2 - nu_a)/G_a +
// (2 - nu_b)/G_b (G = E / (2 (1 + nu))) for two different materials, and its damping
// c = 2 sqrt(5/6) |ln e| / sqrt(ln^2 e + pi^2); the force 4/3 E* sqrt(R) delta^(3/2) +
// c sqrt(m 2 E* sqrt(R delta)) v_n; an undamped collision integrated here with the part's force
// (classical Runge-Kutta) reaching (15 m v^2 / (16 E* sqrt R))^(2/5) and lasting the duration the
// part reports; a damped one, unclipped, rebounding at e (Antypov and Elliott 2011) whatever the
// speed; out-of-range materials and restitutions refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact_collision.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/hertz_normal.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;

ResolvedPair materials(double ea, double na, double eb, double nb, double e) {
    return peptkit::testing::two_materials(ea, na, eb, nb, e);
}

ContactInput contact(double overlap, double reduced_mass, double radius) {
    return peptkit::testing::contact_input(overlap, reduced_mass, radius);
}

// A collision entering at v0, integrated here with the part's force (unclipped) in steps of h.
peptkit::testing::NormalCollision collide(const HertzNormal::Pair& p, double m, double R, double v0,
                                          double h) {
    const auto accel = [&](double delta, double rate) {
        const double q = std::max(delta, 0.0);
        return q > 0.0 ? -HertzNormal::force(p, contact(q, m, R), rate) / m : 0.0;
    };
    return peptkit::testing::integrate_normal_collision(accel, v0, h);
}

}  // namespace

TEST(HertzNormal, ModuliAndDampingOfTwoMaterials) {
    const double ea = 6.3e10, na = 0.24, eb = 2e11, nb = 0.3;
    for (double e : {0.1, 0.5, 0.8, 1.0}) {
        const HertzNormal::Pair p = HertzNormal::make(materials(ea, na, eb, nb, e));
        const double ga = ea / (2.0 * (1.0 + na)), gb = eb / (2.0 * (1.0 + nb));
        EXPECT_NEAR(p.effective_modulus, 1.0 / ((1.0 - na * na) / ea + (1.0 - nb * nb) / eb),
                    1e-12 * p.effective_modulus);
        EXPECT_NEAR(p.shear_modulus, 1.0 / ((2.0 - na) / ga + (2.0 - nb) / gb),
                    1e-12 * p.shear_modulus);
        const double ln_e = std::log(e);
        EXPECT_NEAR(p.damping,
                    2.0 * std::sqrt(5.0 / 6.0) * -ln_e / std::sqrt(ln_e * ln_e + pi * pi), 1e-14);
    }
    // The same material on both sides: E* = E / (2 (1 - nu^2)), symmetric in the two bodies.
    const HertzNormal::Pair same = HertzNormal::make(materials(1e7, 0.25, 1e7, 0.25, 0.8));
    EXPECT_NEAR(same.effective_modulus, 1e7 / (2.0 * (1.0 - 0.0625)), 1e-6);
    const HertzNormal::Pair ab = HertzNormal::make(materials(ea, na, eb, nb, 0.8));
    const HertzNormal::Pair ba = HertzNormal::make(materials(eb, nb, ea, na, 0.8));
    EXPECT_DOUBLE_EQ(ab.effective_modulus, ba.effective_modulus);
    EXPECT_DOUBLE_EQ(ab.shear_modulus, ba.shear_modulus);
}

TEST(HertzNormal, ForceIsHertzsElasticTermPlusItsDashpot) {
    const HertzNormal::Pair p = HertzNormal::make(materials(1e8, 0.25, 1e8, 0.25, 0.6));
    const double m = 2e-5, R = 0.001;
    for (double delta : {1e-8, 1e-6, 2e-5}) {
        const double elastic =
            4.0 / 3.0 * p.effective_modulus * std::sqrt(R) * std::pow(delta, 1.5);
        EXPECT_NEAR(HertzNormal::force(p, contact(delta, m, R), 0.0), elastic, 1e-12 * elastic);
        // The dashpot: c sqrt(m S_n) v_n with S_n = 2 E* sqrt(R delta) = d(elastic)/d(delta).
        const double s_n = 2.0 * p.effective_modulus * std::sqrt(R * delta);
        for (double v_n : {-0.4, 0.9}) {
            const double expected = elastic + p.damping * std::sqrt(m * s_n) * v_n;
            EXPECT_NEAR(HertzNormal::force(p, contact(delta, m, R), v_n), expected,
                        1e-12 * (elastic + std::abs(expected)))
                << delta << " " << v_n;
        }
        // S_n is the elastic term's slope, by a central difference.
        const double d = 1e-4 * delta;
        const double slope = (HertzNormal::force(p, contact(delta + d, m, R), 0.0) -
                              HertzNormal::force(p, contact(delta - d, m, R), 0.0)) /
                             (2.0 * d);
        EXPECT_NEAR(slope, s_n, 1e-6 * s_n);
    }
}

TEST(HertzNormal, UndampedCollisionReachesTheClosedFormOverlapInTheReportedDuration) {
    const HertzNormal::Pair p = HertzNormal::make(materials(1e7, 0.25, 1e7, 0.25, 1.0));
    const double R = 0.002, m = 2500.0 * 4.0 / 3.0 * pi * R * R * R;
    for (double v0 : {0.1, 2.0}) {
        const double dmax =
            std::pow(15.0 * m * v0 * v0 / (16.0 * p.effective_modulus * std::sqrt(R)), 0.4);
        EXPECT_NEAR(HertzNormal::max_overlap(p, m, R, v0), dmax, 1e-12 * dmax);
        const double tc = HertzNormal::duration(p, m, R, v0);
        const peptkit::testing::NormalCollision c = collide(p, m, R, v0, tc * 1e-5);
        EXPECT_NEAR(c.largest_overlap, dmax, 1e-8 * dmax) << v0;
        EXPECT_NEAR(c.duration, tc, 1e-5 * tc) << v0;
        EXPECT_NEAR(c.rebound, v0, 1e-6 * v0) << v0;
    }
}

TEST(HertzNormal, DampedCollisionUnclippedReboundsAtEWhateverTheSpeed) {
    const double R = 0.00125, m = 2500.0 * 4.0 / 3.0 * pi * R * R * R;
    for (double e : {0.3, 0.7, 0.9}) {
        const HertzNormal::Pair p = HertzNormal::make(materials(1e7, 0.25, 2e9, 0.3, e));
        for (double v0 : {0.05, 3.0}) {
            const double h = HertzNormal::duration(p, m, R, v0) * 1e-5;
            EXPECT_NEAR(collide(p, m, R, v0, h).rebound, e * v0, 1e-5 * v0)
                << "e = " << e << ", v0 = " << v0;
        }
    }
}

TEST(HertzNormal, OutOfRangeMaterialsAndRestitutionAreRefused) {
    EXPECT_THROW(HertzNormal::make(materials(0.0, 0.25, 1e7, 0.25, 0.8)),
                 peptkit::core::ParameterError);
    EXPECT_THROW(HertzNormal::make(materials(1e7, 0.25, -1e7, 0.25, 0.8)),
                 peptkit::core::ParameterError);
    EXPECT_THROW(HertzNormal::make(materials(1e7, 0.6, 1e7, 0.25, 0.8)),
                 peptkit::core::ParameterError);
    EXPECT_THROW(HertzNormal::make(materials(1e7, -1.0, 1e7, 0.25, 0.8)),
                 peptkit::core::ParameterError);
    EXPECT_THROW(HertzNormal::make(materials(1e7, 0.25, 1e7, 0.25, 0.0)),
                 peptkit::core::ParameterError);
    EXPECT_THROW(HertzNormal::make(materials(1e7, 0.25, 1e7, 0.25, 1.2)),
                 peptkit::core::ParameterError);
    EXPECT_NO_THROW(HertzNormal::make(materials(1e7, 0.5, 1e7, -0.9, 1.0)));
}
