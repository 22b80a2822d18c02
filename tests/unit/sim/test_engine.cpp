// The engine's own rules (dem.hpp), each against an answer computed here: the neighbour list's
// rebuild while beads grow (the worst case planted: no contact missed); the drum frame's
// fictitious forces (a free particle and a bed at rest in the drum give the same drum-frame
// motion in gravity mode as in walls mode, and differ without them); a contact deeper than a
// radius stopping the run at once; the contact scales refused or warned before a run
// (contact_scales.hpp); a restored state of an unknown species refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/contact_scales.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/normal_contact_solution.hpp"
#include "peptkit/sim/section_drum.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double density = 2500.0;

DemConfig config(double tc, double e, double mu, double dt, double gravity) {
    DemConfig c;
    c.contact.contact_time = tc;
    c.contact.restitution = e;
    c.contact.dt = dt;
    c.friction = c.wall_friction = mu;
    c.motion_spec.gravity = gravity;
    return c;
}

// A rotation by a about z, written here (not the engine's ZRotation).
Vec3 turn(double a, const Vec3& v) {
    return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y(),
            v.z()};
}

std::string message_of(auto&& run) {
    try {
        run();
    } catch (const peptkit::core::ParameterError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(DemRebuild, GrowingBeadsClosingAGapAreNeverMissed) {
    // Two beads of 1 mm start 1.01 skins apart (so not listed), approach each other at v and
    // grow by 0.24 skin over T: their gap closes by 2 (0.4 + 0.24) = 1.28 skins by T. A rule
    // that rebuilds only after a displacement of skin/2 or a growth of skin/4 (each alone) would
    // rebuild at 1.25 T and miss the contact from 0.79 T on. The list must hold the pair, and
    // the force act, at every step the beads overlap.
    const double skin = 2e-4, r0 = 1e-3, grow = 0.24 * skin, T = 2e-3, dt = 1e-5;
    const double v = 0.4 * skin / T;
    Particles p;
    p.resize(2);
    for (std::size_t i = 0; i < 2; ++i) p.set_sphere(i, r0 + grow, density);
    p.radius.setConstant(r0);
    const double half = r0 + 0.505 * skin;
    p.position.col(0) = Vec3(0.05 - half, 0.05, 0.05);
    p.position.col(1) = Vec3(0.05 + half, 0.05, 0.05);
    p.velocity.col(0) = Vec3(v, 0, 0);
    p.velocity.col(1) = Vec3(-v, 0, 0);
    DemConfig c = config(5e-4, 0.8, 0.0, dt, 0.0);
    c.skin = skin;
    Dem<BoxWalls> dem(BoxWalls(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)), p, c, 0);
    dem.grow_radii(Eigen::VectorXd::Constant(2, r0 + grow), 0.0, T);
    EXPECT_EQ(dem.neighbours().pairs(), 0u);
    int overlapping = 0;
    for (int k = 0; k < 400; ++k) {
        dem.step();
        const Particles& q = dem.particles();
        const double gap =
            (q.position.col(1) - q.position.col(0)).norm() - q.radius[0] - q.radius[1];
        if (gap < 0.0) {
            ++overlapping;
            ASSERT_EQ(dem.neighbours().pairs(), 1u) << "t = " << dem.time();
            // While they approach, the spring pushes them apart (at the end of a contact the
            // clipped force may vanish before the overlap does).
            if (q.velocity(0, 1) < q.velocity(0, 0)) {
                ASSERT_LT(q.force(0, 0), 0.0) << "t = " << dem.time();
            }
        }
    }
    EXPECT_GT(overlapping, 20);
    // They bounced apart.
    EXPECT_LT(dem.particles().velocity(0, 0), 0.0);
    EXPECT_GT(dem.particles().velocity(0, 1), 0.0);
}

TEST(DemFrame, AFreeParticleMovesAlikeInBothModesWithTheFictitiousForces) {
    // No contact, gravity, the drum turning at 10 rad/s. Walls mode runs in the lab, where the
    // motion is a parabola; gravity mode runs in the drum's frame. With the centrifugal and
    // Coriolis forces the drum-frame trajectories agree to the integration error, which is of
    // first order (the Coriolis force sees the half step's velocity, as the dashpots do):
    // 21 um after 0.15 s at dt = 10 us and 10 rad/s (measured), halving with dt. Without them
    // they part by centimetres.
    const double omega = 10.0, g = 9.81, r = 0.002, duration = 0.15;
    const Vec3 x0(0.03, 0.02, 0.01), v0(0.3, 0.5, 0.0);
    const auto run = [&](RotationMode mode, bool fictitious, double dt) {
        const auto steps = static_cast<int>(std::lround(duration / dt));
        DemSettings s;
        s.dt = dt;
        s.motion_spec.omega = omega;
        s.motion_spec.gravity = g;
        s.motion_spec.rotation = mode;
        s.fictitious_forces = fictitious;
        Particles p;
        p.resize(1);
        p.set_sphere(0, r, density);
        // Start at t = dt (step 1), when the drum has turned by omega dt.
        const double a0 = omega * dt;
        if (mode == RotationMode::walls) {
            p.position.col(0) = x0;
            p.velocity.col(0) = v0;
        } else {
            p.position.col(0) = turn(-a0, x0);
            p.velocity.col(0) = turn(-a0, v0 - Vec3(-omega * x0.y(), omega * x0.x(), 0.0));
        }
        ContactSpec contact;
        Dem<BoxWalls, LinearModel> dem(BoxWalls(Vec3(-2, -2, -2), Vec3(2, 2, 2)), p,
                                       LinearModel(contact, {"bead"}, dt), s, 1);
        std::vector<Vec3> drum;
        for (int k = 0; k < steps; ++k) {
            dem.step();
            const Vec3 x = dem.particles().position.col(0);
            drum.push_back(mode == RotationMode::walls ? turn(-omega * dem.time(), x) : x);
        }
        return drum;
    };
    const auto worst = [&](double dt) {
        const std::vector<Vec3> lab = run(RotationMode::walls, false, dt);
        const std::vector<Vec3> frame = run(RotationMode::gravity, true, dt);
        double w = 0.0;
        for (std::size_t k = 0; k < lab.size(); ++k) w = std::max(w, (frame[k] - lab[k]).norm());
        return w;
    };
    const double coarse = worst(1e-5), fine = worst(5e-6);
    EXPECT_LT(coarse, 3e-5);
    EXPECT_NEAR(coarse / fine, 2.0, 0.1);
    const std::vector<Vec3> lab = run(RotationMode::walls, false, 1e-5);
    const std::vector<Vec3> letter = run(RotationMode::gravity, false, 1e-5);
    EXPECT_GT((letter.back() - lab.back()).norm(), 0.01);
    // The lab parabola itself, as a check of the comparison's frame.
    const Vec3 parabola = x0 + v0 * duration + Vec3(0, -0.5 * g * duration * duration, 0);
    EXPECT_LT((turn(omega * (duration + 1e-5), lab.back()) - parabola).norm(), 1e-9);
}

TEST(DemFrame, ABedAtRestInTheDrumHasNoDrumFrameKineticEnergyInEitherMode) {
    // No gravity, a pentagon drum turning at 20 rad/s: a bead in each corner, pressed into it by
    // the centrifugal force, starts at rest in the drum (in walls mode: turning with it, spin
    // included) and settles (e = 0.5). Its kinetic energy relative to the drum falls to the
    // integration's first-order residue (1.5e-10 of the drum's, measured, in walls mode; the
    // walls' motion is exact but the dashpot sees the half step's velocity), and both modes
    // (gravity mode with the fictitious forces) bring it to the same place to 0.06 um.
    const double omega = 20.0, R = 0.0595, r = 0.002, tc = 5e-4, dt = tc / 50.0;
    DrumSpec drum;
    SectionSpec pentagon;
    pentagon.shape = SectionShape::polygon;
    pentagon.n = 5;
    pentagon.circumradius = R;
    pentagon.width = 0.011;
    drum.sections = {pentagon};
    drum.omega = omega;
    drum.gravity = 0.0;
    const auto run = [&](RotationMode mode) {
        DrumSpec d = drum;
        d.rotation = mode;
        DemSettings s;
        s.dt = dt;
        s.motion_spec = d;
        s.fictitious_forces = mode == RotationMode::gravity;
        Particles p;
        p.resize(5);
        for (int k = 0; k < 5; ++k) {
            p.set_sphere(static_cast<std::size_t>(k), r, density);
            // Vertex k at angle 2 pi k / 5 from +y; the corner's bisector points to the centre;
            // a sphere touching both faces has its centre r / sin(54 deg) from the vertex.
            const double a = 2.0 * pi * k / 5.0;
            const Vec3 vertex(-R * std::sin(a), R * std::cos(a), 0.0055);
            const Vec3 in = Vec3(-vertex.x(), -vertex.y(), 0.0).normalized();
            p.position.col(k) = vertex + (r / std::sin(0.3 * pi) + 1e-6) * in;
            if (mode == RotationMode::walls) {
                // In the lab, where the drum has turned by omega dt at the start (step 1).
                const Vec3 x = turn(omega * dt, p.position.col(k));
                p.position.col(k) = x;
                p.velocity.col(k) = Vec3(-omega * x.y(), omega * x.x(), 0.0);
                p.angular_velocity.col(k) = Vec3(0, 0, omega);
            }
        }
        ContactSpec contact;
        contact.contact_time = tc;
        contact.restitution = 0.5;
        Dem<SectionDrum, LinearModel> dem(SectionDrum(d), p, LinearModel(contact, {"bead"}, dt), s,
                                          1);
        dem.run(20000);  // 0.2 s: 400 contact times
        const Particles& q = dem.particles();
        const double t = dem.time();
        double energy = 0.0, scale = 0.0;
        std::vector<Vec3> where;
        for (int k = 0; k < 5; ++k) {
            Vec3 x = q.position.col(k), v = q.velocity.col(k), w = q.angular_velocity.col(k);
            if (mode == RotationMode::walls) {
                v -= Vec3(-omega * x.y(), omega * x.x(), 0.0);
                w -= Vec3(0, 0, omega);
                x = turn(-omega * t, x);
            }
            energy += 0.5 * q.mass[k] * v.squaredNorm() + 0.5 / q.inv_inertia[k] * w.squaredNorm();
            scale += 0.5 * q.mass[k] * omega * omega * R * R;
            where.push_back(x);
        }
        EXPECT_LT(energy, 1e-9 * scale) << (mode == RotationMode::walls ? "walls" : "gravity");
        return where;
    };
    const std::vector<Vec3> walls = run(RotationMode::walls);
    const std::vector<Vec3> gravity = run(RotationMode::gravity);
    for (int k = 0; k < 5; ++k) EXPECT_LT((walls[k] - gravity[k]).norm(), 2e-7) << k;
}

TEST(DemChecks, AContactDeeperThanTheRadiusStopsTheRunAtOnce) {
    // A soft contact (t_c = 20 ms) hit at 0.5 m/s overlaps by about v t_c / pi = 3.2 mm, more
    // than the bead's 2 mm: its centre crosses the floor and comes back within the contact's
    // 50 steps, between two of the every-64-steps position checks. The run stops at the step.
    const double tc = 0.02, dt = tc / 50.0, r = 0.002;
    Particles p;
    p.resize(1);
    p.set_sphere(0, r, density);
    p.position.col(0) = Vec3(0.05, r, 0.05);
    p.velocity.col(0) = Vec3(0, -0.5, 0);
    Dem<BoxWalls> dem(BoxWalls(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)), p,
                      config(tc, 0.8, 0.5, dt, 0.0));
    const std::string what = message_of([&] { dem.run(60); });
    EXPECT_NE(what.find("particle 0 at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("its centre went through the wall"), std::string::npos) << what;
    EXPECT_LT(dem.steps(), 30);  // at the step: the overlap reaches r after about 14 steps
    // Two beads likewise, and a gentle contact leaves statistics below the limits.
    Particles two;
    two.resize(2);
    two.set_sphere(0, r, density);
    two.set_sphere(1, r, density);
    two.position.col(0) = Vec3(0.05 - r, 0.05, 0.05);
    two.position.col(1) = Vec3(0.05 + r, 0.05, 0.05);
    two.velocity.col(0) = Vec3(0.5, 0, 0);
    two.velocity.col(1) = Vec3(-0.5, 0, 0);
    Dem<BoxWalls> pair(BoxWalls(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)), two,
                       config(tc, 0.8, 0.5, dt, 0.0));
    EXPECT_NE(message_of([&] { pair.run(60); }).find("overlaps a neighbour by"), std::string::npos);
    two.velocity.col(0) = Vec3(0.05, 0, 0);
    two.velocity.col(1) = Vec3(-0.05, 0, 0);
    Dem<BoxWalls> gentle(BoxWalls(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)), two,
                         config(tc, 0.8, 0.5, dt, 0.0));
    gentle.run(100);
    // The largest overlap of the closed-form collision at 0.1 m/s (the clipped oscillator).
    const NormalContactSolution exact(tc, 0.8, 0.1);
    double deepest = 0.0;
    for (int k = 0; k <= 10000; ++k) deepest = std::max(deepest, exact.overlap(k * tc / 10000));
    EXPECT_NEAR(gentle.statistics().largest_pair_overlap, deepest / r, 0.01 * deepest / r);
    EXPECT_EQ(gentle.statistics().largest_wall_overlap, 0.0);
}

TEST(ContactScales, SoftContactsAreRefusedOrWarnedAndTheLettersAreNot) {
    const std::vector<SpeciesBead> beads{
        {"large", 0.002, density * 4.0 / 3.0 * pi * 8e-9},
        {"small", 0.00125, density * 4.0 / 3.0 * pi * 0.00125 * 0.00125 * 0.00125}};
    const std::vector<std::string> names{"large", "small"};
    // The largest speed in the Letter's drum: a fall across 119 mm.
    const double v = largest_bead_speed(9.81, 0.0595, 1.5707963, false);
    EXPECT_NEAR(v, std::sqrt(2 * 9.81 * 0.119), 1e-12);
    EXPECT_NEAR(largest_bead_speed(9.81, 0.0595, 2.0, true), v + 2.0 * 0.0595, 1e-12);
    const auto spec = [](double tc) {
        ContactSpec c;
        c.contact_time = tc;
        return c;
    };
    // t_c = 0.5 ms: v t_c / pi = 0.24 mm, a fifth of the small beads' radius: nothing to say.
    EXPECT_TRUE(check_contact_scales(LinearModel(spec(5e-4), names, 1e-5), beads, v, 1e-5, "s")
                    .warnings.empty());
    // 2 ms: 0.97 mm, above half the small radius (0.625 mm), under half the large one: warned
    // for the three pairs with a small bead (large-small, small-small, small-wall).
    const ContactScaleReport soft =
        check_contact_scales(LinearModel(spec(2e-3), names, 4e-5), beads, v, 4e-5, "s");
    EXPECT_EQ(soft.warnings.size(), 3u);
    for (const std::string& w : soft.warnings) EXPECT_NE(w.find("small"), std::string::npos) << w;
    // 5 ms: 2.4 mm, more than every radius: refused, naming the pair.
    const std::string refused = message_of(
        [&] { check_contact_scales(LinearModel(spec(5e-3), names, 1e-4), beads, v, 1e-4, "s"); });
    EXPECT_NE(refused.find("s: contact between \"large\" and \"large\""), std::string::npos)
        << refused;
    EXPECT_NE(refused.find("the beads could pass"), std::string::npos) << refused;
    // A step that moves a bead by half its radius.
    EXPECT_NE(message_of([&] {
                  check_contact_scales(LinearModel(spec(5e-4), names, 1e-3), beads, v, 1e-3, "s");
              }).find("shorten run.dt"),
              std::string::npos);
    // Hertz: the time step against the collision at the largest speed.
    ContactSpec h;
    h.model = ContactModelKind::hertz;
    h.youngs_modulus = 1e7;
    const double m = beads[1].mass / 2.0, R = beads[1].radius / 2.0;
    const HertzMindlinModel probe(h, names, 1e-6);
    const double duration = HertzNormal::duration(probe.pair(1, 1).normal, m, R, v);
    EXPECT_NE(message_of([&] {
                  check_contact_scales(HertzMindlinModel(h, names, duration / 8.0), beads, v,
                                       duration / 8.0, "s");
              }).find("fewer than 10 steps"),
              std::string::npos);
    const ContactScaleReport coarse = check_contact_scales(
        HertzMindlinModel(h, names, duration / 15.0), beads, v, duration / 15.0, "s");
    ASSERT_FALSE(coarse.warnings.empty());
    for (const std::string& w : coarse.warnings) {
        EXPECT_NE(w.find("fewer than 20 steps"), std::string::npos) << w;
    }
}

TEST(DemChecks, ARestoredStateOfAnUnknownSpeciesIsRefused) {
    Particles p;
    p.resize(1);
    p.set_sphere(0, 0.002, density);
    p.position.col(0) = Vec3(0.05, 0.05, 0.05);
    Dem<BoxWalls> dem(BoxWalls(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)), p,
                      config(5e-4, 0.8, 0.5, 1e-5, 9.81));
    Particles bad = dem.particles();
    bad.species[0] = 7;
    const std::string what = message_of([&] { dem.restore(bad, dem.state()); });
    EXPECT_NE(what.find("particle 0 is of species 7, but the contact model has 1"),
              std::string::npos)
        << what;
    bad.species[0] = 1 << 30;
    EXPECT_THROW(dem.restore(bad, dem.state()), peptkit::core::ParameterError);
    DemState<LinearModel::State> wrong = dem.state();
    wrong.pair_state.resize(5);
    EXPECT_THROW(dem.restore(dem.particles(), wrong), peptkit::core::ParameterError);
}
