// The Mindlin tangential part (mindlin_tangential.hpp) against its law written out here: the
// stiffness k_t = 8 G* sqrt(R delta), G* from the two materials (1/G* = (2 - nu_a)/G_a +
// (2 - nu_b)/G_b, G = E / (2 (1 + nu))), and the damping c sqrt(m k_t) with the Hertz part's c:
// one sticking step from rest gives -(k_t dt + gamma_t) v_t, the stiffness growing as the square
// root of the overlap; its ratio to the normal stiffness 2 E* sqrt(R delta) is
// 2 (1 - nu) / (2 - nu) for one material; a sliding step gives mu f_n against the slip.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_collision.hpp"
#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/hertz_normal.hpp"
#include "peptkit/sim/mindlin_tangential.hpp"

using namespace peptkit::sim;

namespace {

struct Parts {
    HertzNormal::Pair normal;
    MindlinTangential::Pair tangential;
};

Parts parts(double ea, double na, double eb, double nb, double e) {
    const ResolvedPair r = peptkit::testing::two_materials(ea, na, eb, nb, e);
    const HertzNormal::Pair n = HertzNormal::make(r);
    return {n, MindlinTangential::make(r, n, ContactSpec{})};
}

ContactInput contact(double overlap, double reduced_mass, double radius) {
    return peptkit::testing::contact_input(overlap, reduced_mass, radius);
}

// One step from an unstretched spring at slip v_t, far from the cap.
Vec3 first_step(const MindlinTangential::Pair& p, const ContactInput& in, const Vec3& v_t,
                double dt) {
    MindlinTangential::State s;
    return MindlinTangential::force(p, 1e9, in, v_t, dt, s);
}

}  // namespace

TEST(MindlinTangential, StiffnessIsEightGStarSqrtRDeltaAndDampingTheNormalPartsC) {
    const double ea = 6.3e10, na = 0.24, eb = 2e11, nb = 0.3;
    const double ga = ea / (2.0 * (1.0 + na)), gb = eb / (2.0 * (1.0 + nb));
    const double g_star = 1.0 / ((2.0 - na) / ga + (2.0 - nb) / gb);
    const Parts p = parts(ea, na, eb, nb, 0.7);
    EXPECT_NEAR(p.tangential.eight_shear_modulus, 8.0 * g_star, 1e-12 * 8.0 * g_star);
    EXPECT_EQ(p.tangential.damping, p.normal.damping);
    const double m = 5e-5, R = 0.0015, dt = 1e-7;
    const Vec3 v_t(0.0, 0.0, 0.02);
    for (double delta : {1e-8, 1e-6, 4e-5}) {
        const double k_t = 8.0 * g_star * std::sqrt(R * delta);
        const double gamma_t = p.normal.damping * std::sqrt(m * k_t);
        const Vec3 f = first_step(p.tangential, contact(delta, m, R), v_t, dt);
        const Vec3 expected = -(k_t * dt + gamma_t) * v_t;
        EXPECT_NEAR((f - expected).norm(), 0.0, 1e-12 * expected.norm()) << delta;
    }
    // Undamped (e = 1) the step is the spring alone: four times the overlap, twice the force.
    const Parts elastic = parts(ea, na, eb, nb, 1.0);
    const Vec3 a = first_step(elastic.tangential, contact(1e-6, m, R), v_t, dt);
    const Vec3 b = first_step(elastic.tangential, contact(4e-6, m, R), v_t, dt);
    EXPECT_NEAR(b.z() / a.z(), 2.0, 1e-12);
}

TEST(MindlinTangential, RatioToTheNormalStiffnessIsTwoOneMinusNuOverTwoMinusNu) {
    const double m = 1e-4, R = 0.002, delta = 3e-6, dt = 1e-8;
    for (double nu : {0.0, 0.25, 0.45}) {
        const Parts p = parts(1e8, nu, 1e8, nu, 1.0);
        const double s_n = 2.0 * p.normal.effective_modulus * std::sqrt(R * delta);
        const Vec3 v_t(1.0, 0.0, 0.0);
        const double k_t = -first_step(p.tangential, contact(delta, m, R), v_t, dt).x() / dt;
        EXPECT_NEAR(k_t / s_n, 2.0 * (1.0 - nu) / (2.0 - nu), 1e-12) << nu;
    }
}

TEST(MindlinTangential, SlidingStepGivesTheCapAgainstTheSlip) {
    const Parts p = parts(1e8, 0.25, 1e8, 0.25, 0.8);
    const Vec3 v_t(0.3, 0.0, -0.4);
    MindlinTangential::State s;
    const double cap = 1e-4;
    const Vec3 f =
        MindlinTangential::force(p.tangential, cap, contact(1e-5, 1e-4, 0.002), v_t, 1e-5, s);
    EXPECT_NEAR((f + cap * v_t.normalized()).norm(), 0.0, 1e-12 * cap);
}
