// The DEM engine against closed-form answers (docs/dem.md, "Validation": the MFiX-DEM
// verification cases DEM-01..06): free fall, a bounce off a wall, two-particle collisions,
// energy conservation of an elastic frictionless gas, sliding to rolling at 5/7 of the initial
// speed; and determinism across thread counts. DEM-01, 02, 03, 05 and 06 are the validation
// study's own cases (validation_cases.hpp), run here with this file's tolerances. The contacts
// here run at t_c / 1000 (t_c / 50 for rolling); tests/unit/sim/test_closed_forms.cpp holds the
// cases at the production step t_c / 50.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/random.hpp"
#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/normal_contact_solution.hpp"
#include "peptkit/sim/section_drum.hpp"
#include "peptkit/sim/validation_cases.hpp"

using namespace peptkit::sim;

namespace {

constexpr double density = 2500.0;

// The linear spring-dashpot's closed-form rebound (normal_contact_solution.hpp): {t*, speed}.
std::pair<double, double> closed_form_rebound(double tc, double e, double v0) {
    const NormalContactSolution c(tc, e, v0);
    return {c.t_star(), c.rebound_speed()};
}

}  // namespace

TEST(DemFreeFall, FollowsHalfGTSquared) {
    // DEM-01: no contact, constant gravity: velocity Verlet is exact up to rounding.
    const ValidationCase c = free_fall_case();
    const double g = c.config.motion_spec.gravity;
    ASSERT_EQ(g, 9.81);
    ASSERT_EQ(c.particles.position.col(0), Vec3(0, 0.5, 0));
    ASSERT_EQ(c.particles.velocity.col(0), Vec3(0.1, 0, 0));
    Dem<BoxWalls> dem(c.box, c.particles, c.config);
    dem.run(c.steps);
    const double t = dem.time();
    EXPECT_NEAR(t, 0.3, 1e-15);
    const Vec3 x = dem.particles().position.col(0), v = dem.particles().velocity.col(0);
    EXPECT_NEAR(x.y(), 0.5 - 0.5 * g * t * t, 1e-12);
    EXPECT_NEAR(x.x(), 0.1 * t, 1e-12);
    EXPECT_NEAR(v.y(), -g * t, 1e-12);
    EXPECT_EQ(dem.particles().angular_velocity.col(0).norm(), 0.0);
}

TEST(DemBounce, ReboundSpeedAndDurationOffAWall) {
    // DEM-02: a sphere hits the floor at 1 m/s (no gravity): it leaves at the closed-form speed
    // (about e v), after the closed-form contact time (about t_c); sideways, nothing changes.
    for (double e : {0.5, 0.8, 0.95}) {
        const ValidationCase c = bounce_case(e);
        const double tc = c.config.contact.contact_time, dt = c.config.contact.dt;
        const double r = c.particles.radius[0];
        ASSERT_EQ(c.particles.velocity.col(0), Vec3(0, -1.0, 0));
        ASSERT_EQ(c.particles.position(1, 0), r);  // touching the floor at t = 0
        ASSERT_GT(c.steps * dt, tc);
        Dem<BoxWalls> dem(c.box, c.particles, c.config);
        // The contact starts at t = 0 and ends in the step after which the force is zero.
        double end = -1;
        for (std::int64_t s = 0; s < c.steps; ++s) {
            dem.step();
            if (end < 0 && dem.particles().force(1, 0) == 0.0) end = dem.time();
        }
        const auto [t_star, speed] = closed_form_rebound(tc, e, 1.0);
        // Measured: within 5.1e-4, 2.0e-4 and 5.1e-5 of the closed form (e = 0.5, 0.8, 0.95).
        const double rebound = dem.particles().velocity(1, 0);
        EXPECT_NEAR(rebound, speed, 1e-3 * speed) << "e = " << e;
        // The clipped force rebounds above e v (0.55 at e = 0.5, 0.81 at 0.8): the simulation
        // must tell the two laws apart, by more than five times the tolerance above.
        if (e <= 0.8) {
            EXPECT_GT(rebound - e * 1.0, 5e-3 * speed) << "e = " << e;
        }
        EXPECT_NEAR(end, t_star, 3 * dt) << "e = " << e;
        EXPECT_EQ(dem.particles().velocity(0, 0), 0.0);
    }
}

TEST(DemCollision, TwoSpheresConserveMomentumAndRebound) {
    // DEM-06: a head-on collision of a 4 mm and a 2.5 mm bead: momentum conserved, relative
    // speed after = the closed-form rebound of the reduced-mass oscillator.
    const ValidationCase c = head_on_case();
    const Particles& p = c.particles;
    const double tc = c.config.contact.contact_time, e = c.config.contact.restitution;
    ASSERT_EQ(p.velocity(0, 0) - p.velocity(0, 1), 1.2);
    ASSERT_GT(c.steps * c.config.contact.dt, 2 * tc);
    const Vec3 momentum = p.mass[0] * p.velocity.col(0) + p.mass[1] * p.velocity.col(1);
    Dem<BoxWalls> dem(c.box, p, c.config);
    dem.run(c.steps);
    const Particles& q = dem.particles();
    const Vec3 after = q.mass[0] * q.velocity.col(0) + q.mass[1] * q.velocity.col(1);
    EXPECT_NEAR((after - momentum).norm(), 0.0, 1e-14 * momentum.norm() + 1e-18);
    const auto [t_star, speed] = closed_form_rebound(tc, e, 1.2);
    EXPECT_NEAR(q.velocity(0, 1) - q.velocity(0, 0), speed, 2e-3 * speed);
    EXPECT_EQ(q.angular_velocity.norm(), 0.0);
}

TEST(DemCollision, ObliqueImpactConservesAngularMomentum) {
    // An off-centre collision with friction: linear momentum and angular momentum about the
    // origin (orbital + spin, I = 2/5 m r^2) are conserved.
    const double tc = 1e-4, dt = tc / 500.0;
    Particles p;
    p.resize(2);
    p.set_sphere(0, 0.002, density);
    p.set_sphere(1, 0.002, density);
    p.position.col(0) = Vec3(-0.0025, 0.001, 0);
    p.position.col(1) = Vec3(0.0025, -0.001, 0);
    p.velocity.col(0) = Vec3(1.0, 0, 0);
    p.velocity.col(1) = Vec3(-1.0, 0, 0);
    auto angular = [](const Particles& s) {
        Vec3 l = Vec3::Zero();
        for (Eigen::Index i = 0; i < 2; ++i) {
            l += s.mass[i] * Vec3(s.position.col(i)).cross(Vec3(s.velocity.col(i)));
            l += Vec3(s.angular_velocity.col(i)) / s.inv_inertia[i];
        }
        return l;
    };
    const Vec3 l0 = angular(p);
    BoxWalls box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    Dem<BoxWalls> dem(box, p, validation_config(tc, 0.7, 0.4, dt, 0.0));
    dem.run(10000);
    const Particles& q = dem.particles();
    EXPECT_GT(q.angular_velocity.col(0).norm(), 1.0);  // friction did spin them
    EXPECT_NEAR((angular(q) - l0).norm(), 0.0, 1e-9 * l0.norm());
}

TEST(DemEnergy, ElasticFrictionlessGasConservesEnergy) {
    // DEM-03: e = 1, mu = 0, no gravity: kinetic + spring energy stays within 1e-4.
    const ValidationCase c = elastic_gas_case();
    ASSERT_EQ(c.particles.size(), 200u);
    ASSERT_EQ(c.config.contact.restitution, 1.0);
    ASSERT_EQ(c.config.friction, 0.0);
    ASSERT_EQ(c.config.wall_friction, 0.0);
    const double e0 = elastic_gas_energy(c.particles);
    Dem<BoxWalls> dem(c.box, c.particles, c.config);
    int contacts = 0;
    for (std::int64_t block = 0; block < c.steps / 200; ++block) {
        dem.run(200);
        EXPECT_NEAR(elastic_gas_energy(dem.particles()), e0, 1e-4 * e0) << "after " << dem.steps();
        contacts = static_cast<int>(dem.neighbours().pairs());
    }
    EXPECT_GT(contacts, 0);
    EXPECT_GT(dem.neighbours().builds(), 1u);  // the particles did move through the list
}

TEST(DemRolling, SlidingSphereEndsRollingAtFiveSevenths) {
    // DEM-05: a sphere launched sliding on a floor (mu = 0.3, 0.6) without spin. While it slides
    // the friction mu m g acts against the slip: v = v0 - mu g t, x = v0 t - mu g t^2 / 2, and
    // its torque r mu m g on I = 2/5 m r^2 spins it up, w r = 5/2 mu g t (w along -z). They
    // meet at t_roll = 2/7 v0 / (mu g), at 5/7 v0 whatever mu, and it rolls on: w r = v.
    // Checked at t_roll / 2 (the sliding phase, which depends on mu) and at 2 t_roll. Measured
    // at dt = t_c / 50: v and x to 1.5e-14 (velocity Verlet is exact for a constant force), w r
    // within 6.2e-5 of itself (2.2e-5 of v0: the lever arm is r - delta/2, delta / 2r = 6.2e-5),
    // the end state within 4.4e-5 of v0; tolerances 1e-12 and 1e-4 of v0.
    for (double mu : {0.3, 0.6}) {
        const ValidationCase c = rolling_case(mu);
        const double tc = c.config.contact.contact_time, dt = c.config.contact.dt;
        const double r = c.particles.radius[0], v0 = c.particles.velocity(0, 0);
        const double g = c.config.motion_spec.gravity;
        // Resting at its equilibrium overlap m g / k_n (K = k_n / m), sliding without spin.
        const double K =
            (std::numbers::pi * std::numbers::pi + std::pow(std::log(0.8), 2)) / (tc * tc);
        ASSERT_EQ(c.config.contact.restitution, 0.8);
        ASSERT_NEAR(c.particles.position(1, 0), r - g / K, 1e-15);
        ASSERT_EQ(c.particles.angular_velocity.col(0).norm(), 0.0);
        ASSERT_EQ(c.config.friction, mu);
        Dem<BoxWalls> dem(c.box, c.particles, c.config);
        const double t_roll = 2.0 / 7.0 * v0 / (mu * g);
        dem.run(static_cast<std::int64_t>(std::llround(0.5 * t_roll / dt)));
        const double t = dem.time();
        EXPECT_NEAR(dem.particles().velocity(0, 0), v0 - mu * g * t, 1e-12 * v0) << "mu = " << mu;
        EXPECT_NEAR(dem.particles().position(0, 0), v0 * t - 0.5 * mu * g * t * t, 1e-12 * v0 * t)
            << "mu = " << mu;
        EXPECT_NEAR(-dem.particles().angular_velocity(2, 0) * r, 2.5 * mu * g * t, 1e-4 * v0)
            << "mu = " << mu;
        dem.run(static_cast<std::int64_t>(1.5 * t_roll / dt));
        const double v = dem.particles().velocity(0, 0);
        const double w = dem.particles().angular_velocity(2, 0);
        EXPECT_NEAR(v, 5.0 / 7.0 * v0, 1e-4 * v0) << "mu = " << mu;
        EXPECT_NEAR(-w * r, v, 1e-4 * v0) << "mu = " << mu;
    }
}

TEST(DemDeterminism, SameResultOnOneAndTwoThreadsInATurningCompositeDrum) {
    // 900 beads (above the engine's 512 for a second thread) falling into the pentagon half of
    // the composite drum turning in walls mode: the ranges of equal work per thread, the steps
    // between rebuilds in one parallel region and the walls' plans change nothing, on one
    // thread or two, and against the plans forgotten every step (restore() drops them).
    auto drum = [] {
        DrumSpec d;
        SectionSpec pentagon, pentagram;
        pentagon.shape = SectionShape::polygon;
        pentagon.n = 5;
        pentagon.circumradius = 0.0595;
        pentagon.width = 0.011;
        pentagram = pentagon;
        pentagram.shape = SectionShape::star;
        pentagram.m = 2;
        d.sections = {pentagon, pentagram};
        return SectionDrum(d);
    };
    auto beads = [] {
        const int n = 900;
        Particles p;
        p.resize(n);
        peptkit::core::Rng rng(5);
        for (int i = 0; i < n; ++i) {
            p.set_sphere(static_cast<std::size_t>(i), i % 4 ? 0.00125 : 0.0015, density);
            p.position.col(i) = Vec3(0.0034 * (i % 15) - 0.0238, 0.0034 * (i / 45) - 0.038,
                                     0.0034 * ((i / 15) % 3) + 0.0025);
            p.velocity.col(i) = 0.2 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, 0.0);
        }
        return p;
    };
    DemConfig c = validation_config(5e-4, 0.8, 0.5, 1e-5, 9.81);
    c.motion_spec.omega = 3.0;
    c.motion_spec.rotation = RotationMode::walls;
    auto run = [&](int threads, bool forget_every_step) {
        omp_set_num_threads(threads);
        Dem<SectionDrum> dem(drum(), beads(), c);
        for (int s = 0; s < 2000; ++s) {
            dem.step();
            if (forget_every_step) dem.restore(dem.particles(), dem.state());
        }
        return dem.particles().position;
    };
    const Eigen::Matrix3Xd one = run(1, false), two = run(2, false), full = run(1, true);
    omp_set_num_threads(2);
    EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((one - full).cwiseAbs().maxCoeff(), 0.0);
    // The beads moved: a bed falling, not a lattice at rest.
    EXPECT_GT((one - beads().position).cwiseAbs().maxCoeff(), 0.003);
}

TEST(DemDeterminism, SameResultOnOneAndTwoThreads) {
    // A settling heap of 400 beads: the engine's result does not depend on the thread count.
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        const int n = 400;
        Particles p;
        p.resize(n);
        peptkit::core::Rng rng(3);
        for (int i = 0; i < n; ++i) {
            p.set_sphere(static_cast<std::size_t>(i), i % 3 ? 0.00125 : 0.002, density);
            p.position.col(i) = Vec3(0.0045 * (i % 8) + 0.0025, 0.0045 * (i / 64) + 0.0025,
                                     0.0045 * ((i / 8) % 8) + 0.0025);
            p.velocity.col(i) = 0.1 * Vec3(rng.uniform() - 0.5, rng.uniform(), rng.uniform());
        }
        BoxWalls box(Vec3(0, 0, 0), Vec3(0.036, 0.1, 0.036));
        Dem<BoxWalls> dem(box, p, validation_config(1e-4, 0.7, 0.5, 2e-6, 9.81));
        dem.run(5000);
        return dem.particles().position;
    };
    const Eigen::Matrix3Xd one = run(1), two = run(2);
    omp_set_num_threads(2);
    EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((one - run(2)).cwiseAbs().maxCoeff(), 0.0);
}

TEST(DemBounce, OffAPolygonFaceAndTheSameFaceAsAMesh) {
    // DEM-02 on the drum's walls: a sphere dropped on the bottom face of a pentagon (the face
    // at y = -R cos 36 deg), as an analytic section and as a triangle mesh: the same rebound as
    // off a flat wall, along the face's normal.
    const double tc = 1e-4, e = 0.8, dt = tc / 1000.0, r = 0.002, R = 0.0595;
    DrumSpec spec;
    SectionSpec pentagon;
    pentagon.shape = SectionShape::polygon;
    pentagon.n = 5;
    pentagon.circumradius = R;
    pentagon.width = 0.02;
    spec.sections = {pentagon};
    const double floor = -R * std::cos(std::numbers::pi / 5.0);
    const Particles start =
        validation_sphere(Vec3(0.01, floor + r + 1e-6, 0.01), Vec3(0, -1, 0), r);
    const auto [t_star, speed] = closed_form_rebound(tc, e, 1.0);
    (void)t_star;
    Dem<SectionDrum> analytic(SectionDrum(spec), start, validation_config(tc, e, 0.5, dt, 0.0));
    analytic.run(3000);
    EXPECT_NEAR(analytic.particles().velocity(1, 0), speed, 2e-3 * speed);
    EXPECT_NEAR(analytic.particles().velocity(0, 0), 0.0, 1e-12);
    Dem<MeshWalls> mesh(MeshWalls(drum_mesh(spec), r), start,
                        validation_config(tc, e, 0.5, dt, 0.0));
    mesh.run(3000);
    EXPECT_NEAR(mesh.particles().velocity(1, 0), speed, 2e-3 * speed);
    EXPECT_NEAR(mesh.particles().velocity(1, 0), analytic.particles().velocity(1, 0), 1e-9);
}

TEST(DemChecks, AParticleOutsideTheDrumOrNotFiniteStopsTheRun) {
    BoxWalls box(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1));
    const DemConfig c = validation_config(1e-4, 0.8, 0.5, 1e-6, 9.81);
    try {
        Dem<BoxWalls> dem(box, validation_sphere(Vec3(0.05, 0.2, 0.05), Vec3::Zero(), 0.002), c);
        FAIL() << "a particle outside was accepted";
    } catch (const peptkit::core::ParameterError& err) {
        const std::string what = err.what();
        EXPECT_NE(what.find("particle 0 left the drum at t = 0 s"), std::string::npos) << what;
        EXPECT_NE(what.find("(50, 200, 50) mm"), std::string::npos) << what;
    }
    Dem<BoxWalls> dem(box, validation_sphere(Vec3(0.05, 0.05, 0.05), Vec3::Zero(), 0.002), c);
    dem.particles().velocity(0, 0) = std::numeric_limits<double>::quiet_NaN();
    try {
        dem.run(200);
        FAIL() << "a NaN velocity went unnoticed";
    } catch (const peptkit::core::ParameterError& err) {
        EXPECT_NE(std::string(err.what()).find("particle 0 at t = "), std::string::npos);
        EXPECT_NE(std::string(err.what()).find("non-finite"), std::string::npos);
    }
}
