// The linear tangential part (linear_tangential.hpp) against its law written out here: k_t and
// gamma_t are r k_n and r gamma_n of the linear normal part (K and G from t_c and e computed
// here), scaled by the contact's reduced mass; one sticking step from rest gives
// -(k_t dt + gamma_t) v_t, a sliding one mu f_n against the slip; with r = 2/7 a sphere's contact
// point on a wall (effective mass 2/7 m) oscillates tangentially at the normal frequency
// sqrt(K); a ratio that is not positive is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "contact_collision.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/linear_normal.hpp"
#include "peptkit/sim/linear_tangential.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;

struct Parts {
    LinearNormal::Pair normal;
    LinearTangential::Pair tangential;
};

Parts parts(double tc, double e, double ratio) {
    ResolvedPair r;
    r.contact_time = tc;
    r.restitution = e;
    ContactSpec spec;
    spec.tangential_stiffness_ratio = ratio;
    const LinearNormal::Pair n = LinearNormal::make(r);
    return {n, LinearTangential::make(r, n, spec)};
}

ContactInput contact(double reduced_mass) {
    return peptkit::testing::contact_input(1e-6, reduced_mass, 0.002);
}

}  // namespace

TEST(LinearTangential, CoefficientsAreTheRatioOfTheNormalOnes) {
    const double tc = 2e-4, e = 0.6;
    const double K = (pi * pi + std::log(e) * std::log(e)) / (tc * tc), G = -2.0 * std::log(e) / tc;
    for (double ratio : {2.0 / 7.0, 0.25, 1.0}) {
        const Parts p = parts(tc, e, ratio);
        EXPECT_NEAR(p.tangential.stiffness_per_mass, ratio * K, 1e-12 * K);
        EXPECT_NEAR(p.tangential.damping_per_mass, ratio * G, 1e-12 * G);
    }
}

TEST(LinearTangential, OneStickingStepFromRestIsSpringAndDashpotOfTheSlip) {
    const double tc = 1e-4, e = 0.8, ratio = 2.0 / 7.0, m = 3e-5, dt = 2e-6;
    const double K = (pi * pi + std::log(e) * std::log(e)) / (tc * tc), G = -2.0 * std::log(e) / tc;
    const double k_t = ratio * m * K, gamma_t = ratio * m * G;
    const Parts p = parts(tc, e, ratio);
    const Vec3 v_t(0.01, 0.0, -0.02);
    LinearTangential::State s;
    const Vec3 f = LinearTangential::force(p.tangential, 1e9, contact(m), v_t, dt, s);
    const Vec3 expected = -(k_t * dt + gamma_t) * v_t;
    EXPECT_NEAR((f - expected).norm(), 0.0, 1e-12 * expected.norm());
    EXPECT_NEAR((s.xi - v_t * dt).norm(), 0.0, 1e-20);
    // Sliding: a cap below that gives the cap, against the slip.
    LinearTangential::State t;
    const double cap = 0.1 * expected.norm();
    const Vec3 g = LinearTangential::force(p.tangential, cap, contact(m), v_t, dt, t);
    EXPECT_NEAR((g + cap * v_t.normalized()).norm(), 0.0, 1e-12 * cap);
}

TEST(LinearTangential, TwoSeventhsGiveASpheresContactPointTheNormalFrequency) {
    // The contact point of a solid sphere on a wall, sticking, moves as a mass 2/7 m on the
    // tangential spring (1/m_t = 1/m + r^2 / (2/5 m r^2)): undamped (e = 1), integrated here by
    // the part's force with velocity Verlet, it reverses its speed after half the normal period,
    // t_c.
    const double tc = 1e-4, m = 1e-4, dt = tc / 2000.0;
    const Parts p = parts(tc, 1.0, 2.0 / 7.0);
    const double m_t = 2.0 / 7.0 * m;
    LinearTangential::State s;
    double u = 0.05, crossing = -1.0;
    // Half-step velocity Verlet on u (the contact point's speed): the force of the spring at
    // xi (the part sums u dt) drives u.
    Vec3 f = Vec3::Zero();
    for (int k = 0; k < 4000 && crossing < 0.0; ++k) {
        const double half = u + 0.5 * dt * f.x() / m_t;
        f = LinearTangential::force(p.tangential, 1e9, contact(m), Vec3(half, 0, 0), dt, s);
        const double next = half + 0.5 * dt * f.x() / m_t;
        // The first return of u to -u0 (a half period of x: the speed's minimum).
        if (k > 0 && next > u && u < 0.0) crossing = k * dt;
        u = next;
    }
    // u(t) = u0 cos(w t): its minimum at t = pi / w = t_c when w = pi / t_c.
    EXPECT_NEAR(crossing, tc, 2.0 * dt);
}

TEST(LinearTangential, RatioThatIsNotPositiveIsRefused) {
    EXPECT_THROW(parts(1e-4, 0.8, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(parts(1e-4, 0.8, -0.5), peptkit::core::ParameterError);
    EXPECT_THROW(parts(1e-4, 0.8, std::numeric_limits<double>::infinity()),
                 peptkit::core::ParameterError);
    EXPECT_THROW(parts(1e-4, 0.8, std::numeric_limits<double>::quiet_NaN()),
                 peptkit::core::ParameterError);
}
