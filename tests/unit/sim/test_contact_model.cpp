// The contact model's parts and their composition (contact_model.hpp) against closed forms and
// independent computations, through the engine at the production time step t_c/50: the pair
// table's precedence and coefficients; the linear law without the clip rebounding at exactly e;
// Hertz's collision time and overlap (e = 1) and its rebound at the given e whatever the speed,
// clipped or not; its damping's scaled collision integrated here (rebound e unclipped, the
// clipped linear law's rebound clipped); the
// Mindlin and linear tangential springs' oscillation period; rolling resisted but twisting not;
// per-pair restitutions in one engine; the state's numbers; out-of-range values named by pair.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/contact_model.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/normal_contact_solution.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double density = 2500.0;

Particles spheres(const std::vector<double>& radii) {
    Particles p;
    p.resize(radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i) p.set_sphere(i, radii[i], density);
    return p;
}

DemSettings settings(double dt, double gravity = 0.0) {
    DemSettings s;
    s.dt = dt;
    s.motion_spec.gravity = gravity;
    return s;
}

ContactSpec linear(double tc, double e, double mu, bool clip = true) {
    ContactSpec c;
    c.contact_time = tc;
    c.restitution = e;
    c.friction = c.wall_friction = mu;
    c.clip_normal_force = clip;
    return c;
}

ContactSpec hertz(double youngs, double nu, double e, double mu, bool clip = true) {
    ContactSpec c;
    c.model = ContactModelKind::hertz;
    c.youngs_modulus = youngs;
    c.poisson_ratio = nu;
    c.restitution = e;
    c.friction = c.wall_friction = mu;
    c.clip_normal_force = clip;
    return c;
}

const std::vector<std::string> one_species{"glass"};

// A sphere of radius r touching the floor y = 0 of a large box and moving into it at v0 (no
// gravity); run until it has left the floor: the rebound speed, the largest overlap and the
// time the overlap lasted.
struct Bounce {
    double rebound = 0.0, largest_overlap = 0.0, duration = 0.0;
};

template <class M>
Bounce bounce(const M& model, double r, double v0, double dt) {
    Particles p = spheres({r});
    p.position.col(0) = Vec3(0.0, r, 0.0);
    p.velocity.col(0) = Vec3(0.0, -v0, 0.0);
    Dem<BoxWalls, M> dem(BoxWalls(Vec3(-1, 0, -1), Vec3(1, 1, 1)), p, model, settings(dt));
    Bounce b;
    double first = -1.0, last = -1.0;
    for (int k = 0; k < 1000000; ++k) {
        dem.step();
        const double overlap = r - dem.particles().position(1, 0);
        if (overlap > 0.0) {
            if (first < 0.0) first = dem.time() - dt;
            last = dem.time();
            b.largest_overlap = std::max(b.largest_overlap, overlap);
        } else if (first >= 0.0) {
            break;
        }
    }
    b.rebound = dem.particles().velocity(1, 0);
    // The overlap starts at the first step and ends within the last: half a step each way.
    b.duration = last - first;
    return b;
}

// Hertz between a sphere and a wall of the same material: E* = E / (2 (1 - nu^2)).
double wall_modulus(double youngs, double nu) {
    return youngs / (2.0 * (1.0 - nu * nu));
}

}  // namespace

TEST(ContactSpec, PairValuesFollowTheirPrecedence) {
    ContactSpec spec = linear(5e-4, 0.8, 0.5);
    spec.wall_friction = 0.3;
    spec.wall_restitution = 0.6;
    spec.pairs.push_back({"small", "large", 2e-4, std::nullopt, 0.1, std::nullopt});
    spec.pairs.push_back({"wall", "small", std::nullopt, 0.9, std::nullopt, 0.01});
    const std::vector<std::string> names{"large", "small"};
    // Beads: the defaults, unless their pair says otherwise (in either order).
    ResolvedPair r = resolve_pair(spec, names, 0, 0);
    EXPECT_EQ(r.contact_time, 5e-4);
    EXPECT_EQ(r.restitution, 0.8);
    EXPECT_EQ(r.friction, 0.5);
    EXPECT_FALSE(r.wall);
    r = resolve_pair(spec, names, 0, 1);
    EXPECT_EQ(r.contact_time, 2e-4);
    EXPECT_EQ(r.restitution, 0.8);
    EXPECT_EQ(r.friction, 0.1);
    EXPECT_EQ(resolve_pair(spec, names, 1, 0).contact_time, 2e-4);
    // Walls: the wall_* values, else the beads'; then the pair.
    r = resolve_pair(spec, names, 0, -1);
    EXPECT_TRUE(r.wall);
    EXPECT_EQ(r.contact_time, 5e-4);
    EXPECT_EQ(r.restitution, 0.6);
    EXPECT_EQ(r.friction, 0.3);
    EXPECT_EQ(r.rolling_friction, 0.0);
    r = resolve_pair(spec, names, 1, -1);
    EXPECT_EQ(r.restitution, 0.9);
    EXPECT_EQ(r.friction, 0.3);
    EXPECT_EQ(r.rolling_friction, 0.01);
}

TEST(ContactModel, LinearTableHoldsEachPairsCoefficients) {
    ContactSpec spec = linear(5e-4, 0.8, 0.5);
    spec.wall_contact_time = 1e-3;
    spec.tangential_stiffness_ratio = 0.25;
    spec.pairs.push_back({"a", "b", std::nullopt, 0.5, 0.2, std::nullopt});
    const LinearModel m(spec, {"a", "b"}, 1e-5);
    ASSERT_EQ(m.species(), 2);
    const auto k = [](double tc, double e) {
        return (pi * pi + std::log(e) * std::log(e)) / (tc * tc);
    };
    const auto g = [](double tc, double e) { return -2.0 * std::log(e) / tc; };
    EXPECT_DOUBLE_EQ(m.pair(0, 0).normal.stiffness_per_mass, k(5e-4, 0.8));
    EXPECT_DOUBLE_EQ(m.pair(1, 1).normal.damping_per_mass, g(5e-4, 0.8));
    EXPECT_DOUBLE_EQ(m.pair(0, 1).normal.damping_per_mass, g(5e-4, 0.5));
    EXPECT_DOUBLE_EQ(m.pair(1, 0).normal.damping_per_mass, g(5e-4, 0.5));
    EXPECT_EQ(m.pair(0, 1).friction, 0.2);
    EXPECT_EQ(m.pair(0, 0).friction, 0.5);
    EXPECT_DOUBLE_EQ(m.wall_pair(1).normal.stiffness_per_mass, k(1e-3, 0.8));
    EXPECT_DOUBLE_EQ(m.pair(0, 0).tangential.stiffness_per_mass, 0.25 * k(5e-4, 0.8));
    EXPECT_DOUBLE_EQ(m.pair(0, 0).tangential.damping_per_mass, 0.25 * g(5e-4, 0.8));
    // The durations the checks use are t_c back.
    EXPECT_NEAR(LinearNormal::duration(m.wall_pair(0).normal, 0, 0, 0), 1e-3, 1e-15);
    EXPECT_NEAR(LinearNormal::duration(m.pair(0, 1).normal, 0, 0, 0), 5e-4, 1e-15);
}

TEST(ContactModel, LinearWithoutTheClipReboundsAtExactlyE) {
    // Unclipped, the overlap is the damped oscillator for the whole of t_c, and the rebound
    // v0 e^(-eta t_c) = e v0 exactly; clipped, it is NormalContactSolution's higher speed. The
    // time step's error is of first order (the dashpot sees the half step's velocity): 0.7-0.8 %
    // at t_c/50, measured, halving with the step.
    const double tc = 5e-4, r = 0.002, v0 = 0.7;
    for (double e : {0.3, 0.8, 0.95}) {
        const auto error = [&](double dt, bool clip) {
            const Bounce b =
                bounce(LinearModel(linear(tc, e, 0.5, clip), one_species, dt), r, v0, dt);
            const double exact = clip ? NormalContactSolution(tc, e, v0).rebound_speed() : e * v0;
            if (!clip) {
                EXPECT_NEAR(b.duration, tc, 1.01 * dt) << e;
            }
            return (b.rebound - exact) / v0;
        };
        const double coarse = error(tc / 50.0, false), fine = error(tc / 100.0, false);
        EXPECT_LT(std::abs(coarse), 0.01) << e;
        EXPECT_NEAR(coarse / fine, 2.0, 0.2) << e;  // first order: converging on e v0
        EXPECT_LT(std::abs(error(tc / 50.0, true)), 0.01) << e;
        EXPECT_LT(std::abs(error(tc / 100.0, true)), 0.005) << e;
    }
}

TEST(ContactModel, HertzUndampedCollisionHasItsClosedFormOverlapAndDuration) {
    // e = 1: delta_max = (15 m v^2 / (16 E* sqrt R))^(2/5), duration 2.9432 delta_max / v,
    // rebound v. The time step is t_c / 50 of that collision.
    const double youngs = 1e7, nu = 0.25, r = 0.002;
    const double m = density * 4.0 / 3.0 * pi * r * r * r;
    const double factor = 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    EXPECT_NEAR(factor, 2.9432, 1e-4);
    for (double v0 : {0.2, 1.5}) {
        const double dmax =
            std::pow(15.0 * m * v0 * v0 / (16.0 * wall_modulus(youngs, nu) * std::sqrt(r)), 0.4);
        const double tc = factor * dmax / v0, dt = tc / 50.0;
        const HertzMindlinModel model(hertz(youngs, nu, 1.0, 0.5), one_species, dt);
        EXPECT_NEAR(HertzNormal::duration(model.wall_pair(0).normal, m, r, v0), tc, 1e-12 * tc);
        const Bounce b = bounce(model, r, v0, dt);
        EXPECT_NEAR(b.largest_overlap, dmax, 2e-3 * dmax) << v0;
        EXPECT_NEAR(b.duration, tc, dt) << v0;
        EXPECT_NEAR(b.rebound, v0, 1e-3 * v0) << v0;
    }
}

TEST(ContactModel, HertzReboundsAtTheGivenRestitutionWhateverTheSpeed) {
    // Unclipped, the rebound is e v0 (Antypov and Elliott 2011); clipped, the clipped linear
    // law's (NormalContactSolution, whatever its t_c: the ratio depends on e alone), at every
    // impact speed. At a fiftieth of the collision the time step's error is 0.3 % at most
    // (measured).
    const double youngs = 1e7, nu = 0.25, r = 0.00125;
    const double m = density * 4.0 / 3.0 * pi * r * r * r;
    for (bool clip : {true, false}) {
        for (double e : {0.5, 0.8, 0.95}) {
            const double expected = clip ? NormalContactSolution(1e-3, e, 1.0).rebound_speed() : e;
            for (double v0 : {0.05, 0.5, 3.0}) {
                const double dmax = std::pow(
                    15.0 * m * v0 * v0 / (16.0 * wall_modulus(youngs, nu) * std::sqrt(r)), 0.4);
                const double dt = 2.9432 * dmax / v0 / 50.0;
                const HertzMindlinModel model(hertz(youngs, nu, e, 0.5, clip), one_species, dt);
                const Bounce b = bounce(model, r, v0, dt);
                EXPECT_NEAR(b.rebound / v0, expected, 3e-3)
                    << "e = " << e << ", v0 = " << v0 << ", clip " << clip;
            }
        }
    }
}

TEST(ContactModel, HertzDampingGivesEUnclippedAndTheLinearClippedReboundClipped) {
    // The scaled collision x'' = -(x^(3/2) + kappa x^(1/4) x'), x(0) = 0, x'(0) = 1, with
    // kappa = c sqrt(3/2) and the model's own c (from a HertzNormal pair), integrated here by
    // the classical Runge-Kutta scheme with 1e-4 of the scaled time, the end found by linear
    // interpolation: -x' at the end is e unclipped, and clipped the linear law's clipped
    // rebound, to 1e-6.
    const auto rebound = [](double c, bool clip) {
        const double kappa = c * std::sqrt(1.5), h = 1e-4;
        const auto force = [&](double x, double u) {
            const double q = std::max(x, 0.0);
            return q * std::sqrt(q) + kappa * std::sqrt(std::sqrt(q)) * u;
        };
        double x = 0.0, u = 1.0;
        for (int k = 0; k < 10000000; ++k) {
            const double k1x = u, k1u = -force(x, u);
            const double k2x = u + 0.5 * h * k1u, k2u = -force(x + 0.5 * h * k1x, k2x);
            const double k3x = u + 0.5 * h * k2u, k3u = -force(x + 0.5 * h * k2x, k3x);
            const double k4x = u + h * k3u, k4u = -force(x + h * k3x, k4x);
            const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
            const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
            if (clip && un < 0.0 && force(xn, un) <= 0.0) {
                const double f0 = force(x, u), f1 = force(xn, un);
                return -(u + f0 / (f0 - f1) * (un - u));
            }
            if (xn <= 0.0 && k > 0) return -(u + x / (x - xn) * (un - u));
            x = xn;
            u = un;
        }
        return 0.0;
    };
    for (double e : {0.1, 0.3, 0.5, 0.8, 0.95, 1.0}) {
        ResolvedPair pair;
        pair.restitution = e;
        pair.youngs_modulus_a = pair.youngs_modulus_b = 1e7;
        pair.poisson_ratio_a = pair.poisson_ratio_b = 0.25;
        const double c = HertzNormal::make(pair).damping;
        EXPECT_NEAR(rebound(c, false), e, 1e-6) << e;
        EXPECT_NEAR(rebound(c, true), NormalContactSolution(1e-3, e, 1.0).rebound_speed(), 1e-6)
            << e;
    }
}

TEST(ContactModel, TangentialSpringsOscillateAtTheirClosedFormPeriod) {
    // A sphere resting on a floor (equilibrium overlap under gravity, e = 1 so nothing damps,
    // mu large so it sticks) is given a small sideways speed and no spin. Its contact point's
    // tangential displacement oscillates at w_t = sqrt(k_t / m_t), with m_t the contact point's
    // effective mass, 1/m_t = 1/m + a^2/I (a = r - delta/2 the lever arm, I = 2/5 m r^2).
    // Linear: k_t = 2/7 k_n. Mindlin: k_t = 8 G* sqrt(R delta0), delta0 from m g = 4/3 E*
    // sqrt(R) delta0^(3/2); G* = 1 / (2 (2 - nu) / G), G = E / (2 (1 + nu)).
    const double r = 0.002, g = 9.81, mu = 10.0;
    const double m = density * 4.0 / 3.0 * pi * r * r * r, inertia = 0.4 * m * r * r;
    const auto period_of = [&](auto model, double overlap0, double dt) {
        using M = decltype(model);
        Particles p = spheres({r});
        p.position.col(0) = Vec3(0.0, r - overlap0, 0.0);
        p.velocity.col(0) = Vec3(1e-4, 0.0, 0.0);
        Dem<BoxWalls, M> dem(BoxWalls(Vec3(-1, 0, -1), Vec3(1, 1, 1)), p, model, settings(dt, g));
        // The contact point's speed u = v_x + w_z a (w along -z rolls it forward) changes sign
        // every half period: time the first four crossings.
        std::vector<double> crossings;
        double before = 1e-4;
        while (crossings.size() < 4 && dem.steps() < 200000) {
            dem.step();
            const double a = r - overlap0 / 2.0;
            const double u =
                dem.particles().velocity(0, 0) + dem.particles().angular_velocity(2, 0) * a;
            if ((u < 0.0) != (before < 0.0))
                crossings.push_back(dem.time() - dt * u / (u - before));
            before = u;
        }
        return crossings.size() == 4 ? (crossings[3] - crossings[1]) : 0.0;
    };
    const auto contact_mass = [&](double overlap0) {
        const double a = r - 0.5 * overlap0;
        return 1.0 / (1.0 / m + a * a / inertia);
    };
    {
        const double tc = 5e-4, dt = tc / 50.0;
        const double kn_per_m = pi * pi / (tc * tc);
        const double kt = 2.0 / 7.0 * kn_per_m * m;
        const double expected = 2.0 * pi * std::sqrt(contact_mass(g / kn_per_m) / kt);
        const double period =
            period_of(LinearModel(linear(tc, 1.0, mu), one_species, dt), g / kn_per_m, dt);
        EXPECT_NEAR(period, expected, 0.01 * expected);
    }
    {
        const double youngs = 1e7, nu = 0.25;
        const double e_star = wall_modulus(youngs, nu);
        const double shear = youngs / (2.0 * (1.0 + nu));
        const double g_star = 1.0 / (2.0 * (2.0 - nu) / shear);
        const double overlap0 = std::pow(m * g / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
        const double kt = 8.0 * g_star * std::sqrt(r * overlap0);
        const double expected = 2.0 * pi * std::sqrt(contact_mass(overlap0) / kt);
        const double dt = expected / 100.0;
        const double period =
            period_of(HertzMindlinModel(hertz(youngs, nu, 1.0, mu), one_species, dt), overlap0, dt);
        EXPECT_NEAR(period, expected, 0.01 * expected);
        // Not the linear law's 2/7 ratio: Mindlin's k_t / S_n = 4 G*/E* = 2 (1 - nu)/(2 - nu).
        EXPECT_NEAR(kt / (2.0 * e_star * std::sqrt(r * overlap0)), 2.0 * (1 - nu) / (2 - nu),
                    1e-12);
    }
}

TEST(ConstantTorqueRolling, ResistsRollingButNotTwisting) {
    const ConstantTorqueRolling::Pair p{0.02};
    ContactInput in;
    in.normal = Vec3(0, 1, 0);
    in.overlap = 1e-6;
    in.velocity = Vec3::Zero();
    in.reduced_mass = 1e-4;
    in.radius = 0.002;
    const double f_n = 3.0;
    // Rolling about x: the full torque against it.
    in.rolling_velocity = Vec3(5.0, 0.0, 0.0);
    Vec3 t = ConstantTorqueRolling::torque(p, in, f_n);
    EXPECT_NEAR((t - Vec3(-0.02 * 0.002 * 3.0, 0, 0)).norm(), 0.0, 1e-18);
    // Twisting about the normal: nothing.
    in.rolling_velocity = Vec3(0.0, 7.0, 0.0);
    EXPECT_EQ(ConstantTorqueRolling::torque(p, in, f_n), Vec3::Zero());
    // Both: only the rolling part, with the full magnitude.
    in.rolling_velocity = Vec3(3.0, 7.0, -4.0);
    t = ConstantTorqueRolling::torque(p, in, f_n);
    EXPECT_NEAR(t.y(), 0.0, 1e-18);
    EXPECT_NEAR(t.norm(), 0.02 * 0.002 * 3.0, 1e-15);
    EXPECT_NEAR(t.normalized().dot(Vec3(-3, 0, 4) / 5.0), 1.0, 1e-12);
    EXPECT_EQ(ConstantTorqueRolling::torque({0.0}, in, f_n), Vec3::Zero());
}

TEST(ContactModel, EachPairReboundsWithItsOwnRestitutionInOneEngine) {
    // Species a (2 mm) and b (1.25 mm); e = 0.9 between a's, 0.5 between a and b, 0.3 against
    // the wall for b; unclipped, so each rebound is e times the approach speed. Three
    // collisions far apart in one box, at the same time.
    const double tc = 5e-4, dt = tc / 50.0;
    ContactSpec spec = linear(tc, 0.9, 0.0, false);
    spec.pairs.push_back({"a", "b", std::nullopt, 0.5, std::nullopt, std::nullopt});
    spec.pairs.push_back({"b", "wall", std::nullopt, 0.3, std::nullopt, std::nullopt});
    const LinearModel model(spec, {"a", "b"}, dt);
    Particles p = spheres({0.002, 0.002, 0.002, 0.00125, 0.00125});
    p.species = {0, 0, 0, 1, 1};
    // a-a head on along x at y = 0.05; a-b along x at y = 0.1; b into the floor at x = 0.1.
    p.position.col(0) = Vec3(-0.0020001, 0.05, 0);
    p.position.col(1) = Vec3(0.0020001, 0.05, 0);
    p.position.col(2) = Vec3(-0.0020001, 0.1, 0);
    p.position.col(3) = Vec3(0.0012501, 0.1, 0);
    p.position.col(4) = Vec3(0.1, 0.00125, 0);
    const double v = 0.4;
    p.velocity.col(0) = Vec3(v, 0, 0);
    p.velocity.col(1) = Vec3(-v, 0, 0);
    p.velocity.col(2) = Vec3(v, 0, 0);
    p.velocity.col(3) = Vec3(-v, 0, 0);
    p.velocity.col(4) = Vec3(0, -v, 0);
    Dem<BoxWalls, LinearModel> dem(BoxWalls(Vec3(-0.2, 0, -0.2), Vec3(0.2, 0.2, 0.2)), p, model,
                                   settings(dt));
    dem.run(200);  // four contact times
    const Particles& q = dem.particles();
    // Each within the time step's first-order error (1 % of the approach speed at t_c/50,
    // LinearWithoutTheClipReboundsAtExactlyE), far from the others' e.
    EXPECT_NEAR(q.velocity(0, 1) - q.velocity(0, 0), 0.9 * 2 * v, 0.01 * 2 * v);
    EXPECT_NEAR(q.velocity(0, 3) - q.velocity(0, 2), 0.5 * 2 * v, 0.01 * 2 * v);
    EXPECT_NEAR(q.velocity(1, 4), 0.3 * v, 0.01 * v);
    // A species the model does not know is refused.
    Particles unknown = spheres({0.002});
    unknown.species = {2};
    unknown.position.col(0) = Vec3(0, 0.05, 0);
    EXPECT_THROW((Dem<BoxWalls, LinearModel>(BoxWalls(Vec3(-0.2, 0, -0.2), Vec3(0.2, 0.2, 0.2)),
                                             unknown, model, settings(dt))),
                 peptkit::core::ParameterError);
}

TEST(ContactModel, StateRoundTripsThroughItsNumbers) {
    LinearModel::State s;
    s.tangential.xi = Vec3(1e-7, -2.5e-6, 3.0e-300);
    static_assert(LinearModel::State::doubles == 3);
    double numbers[3];
    s.save(numbers);
    HertzMindlinModel::State back;
    back.load(numbers);
    EXPECT_EQ(back.tangential.xi, s.tangential.xi);
}

TEST(ContactModel, OutOfRangeValuesAreRefusedNamingThePair) {
    const auto message = [](auto make) {
        try {
            make();
        } catch (const peptkit::core::ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    ContactSpec spec = linear(5e-4, 0.8, 0.5);
    spec.pairs.push_back({"large", "wall", std::nullopt, 1.5, std::nullopt, std::nullopt});
    EXPECT_EQ(message([&] {
                  LinearModel(spec, {"large", "small"}, 1e-5);
              }),
              "contact between \"large\" and \"wall\": restitution must lie in (0, 1], not 1.5");
    spec = linear(5e-4, 0.8, -0.1);
    EXPECT_NE(
        message([&] { LinearModel(spec, {"large"}, 1e-5); }).find("friction must not be negative"),
        std::string::npos);
    spec = hertz(0.0, 0.25, 0.8, 0.5);
    EXPECT_NE(message([&] {
                  HertzMindlinModel(spec, {"glass"}, 1e-6);
              }).find("Young's modulus must be positive"),
              std::string::npos);
    spec = hertz(1e7, 0.25, 0.8, 0.5);
    spec.wall_poisson_ratio = 0.7;
    EXPECT_EQ(message([&] { HertzMindlinModel(spec, {"glass"}, 1e-6); }),
              "contact between \"glass\" and \"wall\": the wall's Poisson's ratio must lie in "
              "(-1, 0.5], not 0.7");
    EXPECT_THROW(LinearModel(linear(5e-4, 0.8, 0.5), {"a"}, 0.0), peptkit::core::ParameterError);
}
