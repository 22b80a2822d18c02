// The DEM at the production time step, dt = t_c / 50 (t_c = 0.5 ms, glass beads of 2500 kg/m^3),
// against closed forms of the contact law (contact_model.hpp): the normal rebound off a flat wall
// and a head-on collision of two beads (normal_contact_solution.hpp); a sphere on an incline,
// rolling without slipping below tan(theta) = 7 mu / 2 and sliding above; the deceleration of a
// rolling sphere by the constant rolling torque (J. Ai, J.-F. Chen, J. M. Rotter and J. Y. Ooi,
// Powder Technol. 206 (2011) 269), which must leave a twist about the contact normal alone (off
// a wall and between two beads); oblique impacts on a flat wall in the normalised angles of
// N. Maw, J. R. Barber and J. N. Fawcett (Wear 38 (1976) 101) as C. Thornton, S. J. Cummins and
// P. W. Cleary (Powder Technol. 233 (2013) 30) use them, against the two closed-form limits and
// an independent RK4 integration of the same contact; and an oblique collision of two equal
// beads. Each test derives its closed form where it stands, states the tolerance measured at
// dt = t_c / 50, and says why it cannot pass by accident.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/normal_contact_solution.hpp"
#include "peptkit/sim/section_drum.hpp"
#include "peptkit/sim/validation_cases.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double density = 2500.0;  // kg/m^3, glass
constexpr double g = 9.81;          // m/s^2
constexpr double tc = 5e-4;         // s, the contact time
constexpr double dt = tc / 50.0;    // s, the production time step

// K = k_n / m of the linear law (1/s^2), written here from its definition (linear_normal.hpp).
double stiffness_per_mass(double e) {
    const double l = std::log(e);
    return (pi * pi + l * l) / (tc * tc);
}

// The validation cases' settings (validation_cases.hpp) at t_c and the production step.
DemConfig config(double e, double mu, double mu_r, double gravity) {
    DemConfig c = validation_config(tc, e, mu, dt, gravity);
    c.contact.rolling_friction = mu_r;
    return c;
}

Particles one_sphere(const Vec3& x, const Vec3& v, const Vec3& w, double r) {
    Particles p = validation_sphere(x, v, r);
    p.angular_velocity.col(0) = w;
    return p;
}

std::int64_t steps_for(double seconds) {
    return static_cast<std::int64_t>(std::llround(seconds / dt));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Normal contacts

// A sphere touching the floor at t = 0 (centre at y = r) and moving into it at v0, without
// gravity, run with the contact time t_c and the time step t_c / steps_per_contact; the state
// after 2 t_c, and the largest deviation of its overlap r - y from the closed form.
struct Bounce {
    double rebound = 0.0;           // m/s, the final upward velocity
    double overlap_error = 0.0;     // m, the largest |delta - delta_exact| over the steps
    double last_loaded = 0.0;       // s, the last step with a positive normal force
    double tangential_speed = 0.0;  // m/s, |v_x| + |v_z| + |w|, after
};

Bounce bounce(double e, double v0, double r, int steps_per_contact) {
    const NormalContactSolution exact(tc, e, v0);
    DemConfig c = config(e, 0.5, 0.0, 0.0);
    c.contact.dt = tc / steps_per_contact;
    BoxWalls box(Vec3(-1, 0, -1), Vec3(1, 1, 1));
    Dem<BoxWalls> dem(box, one_sphere(Vec3(0, r, 0), Vec3(0, -v0, 0), Vec3::Zero(), r), c);
    Bounce out;
    for (int s = 0; s < 2 * steps_per_contact; ++s) {
        dem.step();
        const double t = dem.time();
        const double overlap = std::max(0.0, r - dem.particles().position(1, 0));
        out.overlap_error = std::max(out.overlap_error, std::abs(overlap - exact.overlap(t)));
        if (dem.particles().force(1, 0) > 0.0) out.last_loaded = t;
    }
    const Particles& p = dem.particles();
    out.rebound = p.velocity(1, 0);
    out.tangential_speed =
        std::abs(p.velocity(0, 0)) + std::abs(p.velocity(2, 0)) + p.angular_velocity.norm();
    return out;
}

TEST(ClosedFormBounce, OffAFlatWallAtTheProductionStep) {
    // The overlap delta = r - y obeys m delta'' = -f_n = -m max(0, K delta + G delta'),
    // delta(0) = 0, delta'(0) = v0: the damped oscillator of NormalContactSolution until the
    // force vanishes at t*, then a free flight at the rebound speed -delta'(t*).
    // The tolerances are the errors measured at dt = t_c / 50, rounded up. They are the first
    // order error of the dashpot, which sees the velocity of the half step: halving dt halves
    // them (measured at t_c / 50, 100, 200, 400: 2.34, 1.15, 0.56, 0.28 % at e = 0.1; 0.45,
    // 0.21, 0.10, 0.05 % at e = 0.8), and the extrapolation 2 v(dt / 2) - v(dt) falls within
    // 0.052 % of the closed form (asserted: 0.1 %). The last step with a positive force comes
    // 0.5 (e = 0.95) to 1.9 (e = 0.1) steps before t*: the simulated contact ends up to two
    // steps early. Not by accident: for e <= 0.5 the rebound differs from the unclipped law's
    // e v0 by more than five times its tolerance (measured: 8.5 to 25 times), and so does the
    // extrapolated one for e <= 0.8 (asserted: more than 0.5 % of it; 1.0 % at e = 0.8); the
    // overlap is compared at every step.
    struct Case {
        double e, rebound, overlap;  // relative tolerances: of the rebound, of the peak overlap
    };
    const double r = 0.002, v0 = 1.0;
    for (const Case& c :
         {Case{0.1, 0.025, 0.036}, Case{0.3, 0.017, 0.025}, Case{0.5, 0.012, 0.017},
          Case{0.8, 0.005, 0.007}, Case{0.95, 0.002, 0.0025}, Case{1.0, 2e-4, 6e-4}}) {
        const NormalContactSolution exact(tc, c.e, v0);
        double peak = 0.0;
        for (double t = 0.0; t < tc; t += tc / 1e4) peak = std::max(peak, exact.overlap(t));
        const Bounce b = bounce(c.e, v0, r, 50);
        const double speed = exact.rebound_speed();
        EXPECT_NEAR(b.rebound, speed, c.rebound * speed) << "e = " << c.e;
        EXPECT_LT(b.overlap_error, c.overlap * peak) << "e = " << c.e;
        EXPECT_GT(exact.t_star(), b.last_loaded) << "e = " << c.e;
        EXPECT_LE(exact.t_star() - b.last_loaded, 2.0 * dt) << "e = " << c.e;
        if (c.e <= 0.5) {
            EXPECT_GT(b.rebound - c.e * v0, 5.0 * c.rebound * speed) << "e = " << c.e;
        }
        EXPECT_EQ(b.tangential_speed, 0.0) << "e = " << c.e;
        // The error is the time step's: first order, so the extrapolation removes it.
        const double extrapolated = 2.0 * bounce(c.e, v0, r, 100).rebound - b.rebound;
        EXPECT_NEAR(extrapolated, speed, 1e-3 * speed) << "e = " << c.e;
        if (c.e <= 0.8) {
            EXPECT_GT(extrapolated - c.e * v0, 5e-3 * speed) << "e = " << c.e;
        }
    }
}

TEST(ClosedFormCollision, TwoBeadsHeadOnAtTheProductionStep) {
    // Beads of 4 and 2.5 mm touching at t = 0 meet head on at the relative speed v = v1 - v2.
    // Their overlap obeys the bounce's oscillator with the reduced mass m = m1 m2 / (m1 + m2)
    // (k_n and gamma_n scale with it), so they part at the rebound speed e* v of
    // NormalContactSolution(t_c, e, v), and the impulse J = m (1 + e*) v gives each bead's
    // final velocity, v1' = v1 - J / m1 and v2' = v2 + J / m2; momentum is conserved to rounding.
    // Measured at dt = t_c / 50: the separation speed 0.45 % above e* v (as off the wall, at
    // e = 0.8), the beads' velocities within 0.07 % and 0.29 % of v. Tolerances: 0.5 % of e* v
    // for the separation, 0.4 % of v for each bead. Not by accident: the final velocities
    // depend on the mass ratio, and each is asserted.
    const double e = 0.8, r1 = 0.002, r2 = 0.00125, v1 = 0.7, v2 = -0.5;
    Particles p;
    p.resize(2);
    p.set_sphere(0, r1, density);
    p.set_sphere(1, r2, density);
    p.position.col(0) = Vec3(-r1, 0, 0);
    p.position.col(1) = Vec3(r2, 0, 0);
    p.velocity.col(0) = Vec3(v1, 0, 0);
    p.velocity.col(1) = Vec3(v2, 0, 0);
    const double m1 = p.mass[0], m2 = p.mass[1];
    BoxWalls box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    Dem<BoxWalls> dem(box, p, config(e, 0.5, 0.0, 0.0));
    dem.run(100);
    const double v = v1 - v2;
    const double rebound = NormalContactSolution(tc, e, v).rebound_speed();
    const double impulse = m1 * m2 / (m1 + m2) * (v + rebound);
    const Particles& q = dem.particles();
    EXPECT_NEAR(q.velocity(0, 1) - q.velocity(0, 0), rebound, 5e-3 * rebound);
    EXPECT_NEAR(q.velocity(0, 0), v1 - impulse / m1, 4e-3 * v);
    EXPECT_NEAR(q.velocity(0, 1), v2 + impulse / m2, 4e-3 * v);
    const double before = m1 * v1 + m2 * v2, after = m1 * q.velocity(0, 0) + m2 * q.velocity(0, 1);
    EXPECT_NEAR(after, before, 1e-14 * (m1 + m2) * v);
    EXPECT_EQ(q.velocity.row(1).norm() + q.velocity.row(2).norm(), 0.0);
    EXPECT_EQ(q.angular_velocity.norm(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// A sphere on an incline

// A sphere of radius r on the bottom face of a square section (n = 4, circumradius 1 m,
// periodic along z) turned by angle = pi/4 + theta: the vertices at pi/4 + theta + k pi/2 from
// +y (cross_section.hpp) put its bottom edge at the distance cos(pi/4) m from the centre,
// tilted by theta, rising towards +x: inward normal n = (-sin theta, cos theta), downhill
// d = -(cos theta, sin theta). The sphere starts at rest mid-face at its equilibrium overlap
// g cos(theta) / K, with gravity along -y. Along d, its speed s' = v.d; rolling down it turns
// about +z (w = s' / a z for a contact point at rest, a = r - delta/2 the lever arm).
struct InclineRun {
    double acceleration;  // m/s^2, (s'(t2) - s'(t1)) / (t2 - t1)
    double spin_rate;     // m/s^2, r (w_z(t2) - w_z(t1)) / (t2 - t1)
    double speed, slip;   // m/s, s'(t2) and s' - r w_z (the contact point's speed, for a = r)
    double off_plane;     // m/s, |v.n| + |v_z| + |w_x| r + |w_y| r at t2
};

InclineRun incline(double theta, double mu) {
    constexpr double r = 0.002, e = 0.8, t1 = 0.02, t2 = 0.06;
    DrumSpec spec;
    spec.axial = AxialBoundary::periodic;
    SectionSpec square;
    square.shape = SectionShape::polygon;
    square.n = 4;
    square.circumradius = 1.0;
    square.angle = pi / 4.0 + theta;
    square.width = 0.01;
    spec.sections = {square};
    const Vec3 n(-std::sin(theta), std::cos(theta), 0.0),
        d(-std::cos(theta), -std::sin(theta), 0.0);
    const double inradius = std::cos(pi / 4.0);
    const double overlap = g * std::cos(theta) / stiffness_per_mass(e);
    const Vec3 start = -inradius * n + Vec3(0, 0, 0.005) + (r - overlap) * n;
    Dem<SectionDrum> dem(SectionDrum(spec), one_sphere(start, Vec3::Zero(), Vec3::Zero(), r),
                         config(e, mu, 0.0, g));
    dem.run(steps_for(t1));
    const double s1 = Vec3(dem.particles().velocity.col(0)).dot(d);
    const double w1 = dem.particles().angular_velocity(2, 0);
    dem.run(steps_for(t2 - t1));
    const Particles& p = dem.particles();
    const Vec3 v = p.velocity.col(0), w = p.angular_velocity.col(0);
    InclineRun out;
    out.acceleration = (v.dot(d) - s1) / (t2 - t1);
    out.spin_rate = r * (w.z() - w1) / (t2 - t1);
    out.speed = v.dot(d);
    out.slip = v.dot(d) - r * w.z();
    out.off_plane = std::abs(v.dot(n)) + std::abs(v.z()) + r * (std::abs(w.x()) + std::abs(w.y()));
    return out;
}

TEST(ClosedFormIncline, RollsBelowTanThetaSevenHalvesMuAndSlidesAbove) {
    // Along the incline, with the friction F up the slope at the contact point and the normal
    // force N = m g cos(theta): m s'' = m g sin(theta) - F, I w' = F r (I = 2/5 m r^2).
    // Rolling without slipping (s' = w r) needs F = I s'' / r^2, so s'' = g sin(theta) /
    // (1 + I / (m r^2)) = 5/7 g sin(theta) and F = 2/7 m g sin(theta); the Coulomb bound
    // F <= mu N holds while tan(theta) <= 7 mu / 2. Above it the contact slides, F = mu N:
    // s'' = g (sin(theta) - mu cos(theta)) and r w' = 5/2 mu g cos(theta), slower than s''.
    // (The lever arm a = r - delta/2 changes these by delta / r, under 1e-4.)
    // Measured from t1 = 20 ms (nine damping times 1/eta after the start) to t2 = 60 ms at
    // dt = t_c / 50: rolling, the acceleration and r w_z' within 3.2e-5 of 5/7 g sin(theta) and
    // s' - r w_z within 5.6e-5 of s' (the lever arm's delta / 2r; s' - a w_z is 2e-13 of s');
    // sliding, the acceleration within 7e-12 (each step caps the friction at exactly mu N) and
    // r w_z' within 4.8e-5 (the lever arm); off the plane of the motion, 1.2e-11 of s'.
    // Tolerances: 1e-4 of the closed forms and of s', 1e-9 for the sliding acceleration.
    // Not by accident: each mu is run on both sides of its threshold, near it (tan(theta) at
    // 0.85 and 1.15 times 7 mu / 2, where the two regimes' accelerations differ by 7 and 5 %) and
    // far from it; theta = 45 degrees rolls with mu = 0.4 and slides with mu = 0.2.
    constexpr double deg = pi / 180.0;
    for (const double mu : {0.2, 0.4}) {
        const double threshold = std::atan(3.5 * mu);
        for (const double theta : {25.0 * deg, 45.0 * deg, 60.0 * deg, std::atan(0.85 * 3.5 * mu),
                                   std::atan(1.15 * 3.5 * mu)}) {
            const bool rolls = theta < threshold;
            const double sn = std::sin(theta), cs = std::cos(theta);
            const InclineRun run = incline(theta, mu);
            const std::string where =
                "mu = " + std::to_string(mu) + ", theta = " + std::to_string(theta / deg);
            if (rolls) {
                const double acceleration = 5.0 / 7.0 * g * sn;
                EXPECT_NEAR(run.acceleration, acceleration, 1e-4 * acceleration) << where;
                EXPECT_NEAR(run.spin_rate, acceleration, 1e-4 * acceleration) << where;
                EXPECT_NEAR(run.slip, 0.0, 1e-4 * run.speed) << where;
            } else {
                const double acceleration = g * (sn - mu * cs), spin = 2.5 * mu * g * cs;
                EXPECT_NEAR(run.acceleration, acceleration, 1e-9 * acceleration) << where;
                EXPECT_NEAR(run.spin_rate, spin, 1e-4 * spin) << where;
                EXPECT_GT(run.slip, 0.1 * run.speed) << where;
            }
            EXPECT_LT(run.off_plane, 1e-9 * run.speed) << where;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Rolling resistance

// A sphere of radius 2 mm on a floor (mu = 0.5) at its equilibrium overlap delta = g / K,
// rolling along +x at v0 = 0.1 m/s without slipping (w_z = -v0 / a, a = r - delta/2), with
// the spin `twist` about the contact normal +y besides; rolling resistance mu_r.
struct RollingRun {
    double deceleration;  // m/s^2, (v_x(t1) - v_x(t2)) / (t2 - t1)
    double slip;          // m/s, v_x + r w_z at t2 (the contact point's speed, for a = r)
    double twist;         // rad/s, w_y at t2
    double speed;         // m/s, v_x at t2
};

RollingRun rolling(double mu_r, double twist, double t1 = 0.01, double t2 = 0.05) {
    constexpr double r = 0.002, e = 0.8, v0 = 0.1;
    const double overlap = g / stiffness_per_mass(e), a = r - 0.5 * overlap;
    BoxWalls floor(Vec3(-1, 0, -1), Vec3(1, 1, 1));
    Dem<BoxWalls> dem(
        floor, one_sphere(Vec3(0, r - overlap, 0), Vec3(v0, 0, 0), Vec3(0, twist, -v0 / a), r),
        config(e, 0.5, mu_r, g));
    dem.run(steps_for(t1));
    const double v1 = dem.particles().velocity(0, 0);
    dem.run(steps_for(t2 - t1));
    const Particles& p = dem.particles();
    return {(v1 - p.velocity(0, 0)) / (t2 - t1), p.velocity(0, 0) + r * p.angular_velocity(2, 0),
            p.angular_velocity(1, 0), p.velocity(0, 0)};
}

TEST(ClosedFormRollingResistance, ARollingSphereDeceleratesAtFiveSeventhsMuRG) {
    // The constant rolling torque M = mu_r R N against the rolling spin (R = r for a wall,
    // N = m g) and the friction F at the contact point (along +x on the sphere): m v' = F,
    // I w_z' = r F + M (w_z < 0, so M acts along +z). Rolling without slipping, v = -r w_z:
    // v' = -r w_z' = -(r^2 F + r M) / I, with F = m v': v' (I + m r^2) = -r M, so
    // v' = -mu_r m g r^2 / (7/5 m r^2) = -5/7 mu_r g, and F = -5/7 mu_r m g stays under mu N
    // (it needs mu_r <= 7/5 mu). Measured from t1 = 10 ms to t2 = 50 ms at dt = t_c / 50:
    // within 3.3e-5 of 5/7 mu_r g (the lever arm a = r - delta/2 shifts it by about delta / r),
    // v + r w_z within 6.2e-5 of v (delta / 2r; v + a w_z is 2e-13 of v); tolerances 1e-4. Not by
    // accident: two mu_r, and a torque on a sphere free to spin without the rolling constraint
    // (5/2 mu_r g / r on w alone) or on v alone (mu_r g) gives another value.
    for (const double mu_r : {0.01, 0.03}) {
        const RollingRun run = rolling(mu_r, 0.0);
        const double expected = 5.0 / 7.0 * mu_r * g;
        EXPECT_NEAR(run.deceleration, expected, 1e-4 * expected) << "mu_r = " << mu_r;
        EXPECT_NEAR(run.slip, 0.0, 1e-4 * run.speed) << "mu_r = " << mu_r;
    }
}

TEST(ClosedFormRollingResistance, ATwistAboutTheContactNormalIsNotResisted) {
    // Ai et al.'s constant torque acts against the rolling part of the relative spin, its
    // projection on the tangent plane w_r = w - (w.n) n. A sphere spinning about the floor's
    // normal only (w = w0 y, at rest on the floor) has w_r = 0: no rolling torque; its contact
    // point does not move (w x (-a n) = 0), so no tangential force either: w stays w0 exactly,
    // up to rounding. A rolling sphere that twists as well decelerates as one that does not
    // (5/7 mu_r g) and keeps its twist. The engine without the projection turns the torque
    // against the whole spin: the twist alone slows at 5/2 mu_r g / r (245 rad/s^2 here: from
    // 10 to 5.1 rad/s in 20 ms), and with a twist as fast as the rolling spin the rolling
    // decelerates at first at 1/sqrt(2) of 5/7 mu_r g (0.73 of it over the run).
    const double mu_r = 0.02, w0 = 10.0;
    {
        constexpr double r = 0.002, e = 0.8;
        const double overlap = g / stiffness_per_mass(e);
        BoxWalls floor(Vec3(-1, 0, -1), Vec3(1, 1, 1));
        Dem<BoxWalls> dem(floor,
                          one_sphere(Vec3(0, r - overlap, 0), Vec3::Zero(), Vec3(0, w0, 0), r),
                          config(e, 0.5, mu_r, g));
        dem.run(steps_for(0.02));
        const Particles& p = dem.particles();
        EXPECT_NEAR(p.angular_velocity(1, 0), w0, 1e-12 * w0);
        EXPECT_LT(p.velocity.col(0).norm(), 1e-12);
        EXPECT_EQ(p.angular_velocity(0, 0), 0.0);
        EXPECT_EQ(p.angular_velocity(2, 0), 0.0);
    }
    const double twist = 0.1 / 0.002;  // as fast as the rolling spin v0 / r
    const RollingRun both = rolling(mu_r, twist);
    const double expected = 5.0 / 7.0 * mu_r * g;
    EXPECT_NEAR(both.deceleration, expected, 1e-4 * expected);
    EXPECT_NEAR(both.twist, twist, 1e-12 * twist);
}

TEST(ClosedFormRollingResistance, ATwistBetweenTwoBeadsIsNotResisted) {
    // The same between two beads: bead 1 rests on bead 0, which rests on the floor (r = 2 mm,
    // each contact at its equilibrium overlap: the floor carries 2 m g with the bead's mass,
    // overlap 2 g / K; the pair carries m g with the reduced mass m / 2, overlap 2 g / K too),
    // and bead 1 spins about the vertical line of centres at w0. The pair's relative spin
    // w1 - w0 lies along the contact normal: no rolling part, no rolling torque, and no
    // tangential force (both contact points' velocities are zero), so bead 1 keeps w0 and bead
    // 0 stays still, to rounding. The engine without the projection slows bead 1's twist at
    // mu_r R m g / I with R = r/2 (from 10 to 7.5 rad/s in 20 ms) and turns bead 0 the other
    // way.
    constexpr double r = 0.002, e = 0.8, mu_r = 0.02, w0 = 10.0;
    const double overlap = 2.0 * g / stiffness_per_mass(e);
    Particles p;
    p.resize(2);
    p.set_sphere(0, r, density);
    p.set_sphere(1, r, density);
    p.position.col(0) = Vec3(0, r - overlap, 0);
    p.position.col(1) = Vec3(0, r - overlap + 2.0 * r - overlap, 0);
    p.angular_velocity.col(1) = Vec3(0, w0, 0);
    BoxWalls floor(Vec3(-1, 0, -1), Vec3(1, 1, 1));
    Dem<BoxWalls> dem(floor, p, config(e, 0.5, mu_r, g));
    dem.run(steps_for(0.02));
    const Particles& q = dem.particles();
    EXPECT_NEAR(q.angular_velocity(1, 1), w0, 1e-12 * w0);
    EXPECT_LT(q.angular_velocity.col(0).norm(), 1e-12 * w0);
    EXPECT_LT(q.velocity.norm(), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Oblique impacts
//
// A sphere of radius r touches a flat wall at t = 0 (no spin, no gravity), its centre moving
// into it at v_n0 and along it at u0: the contact point's tangential velocity u = v_x + a w_z
// (a = r - delta/2 the lever arm, n = +y, x along the wall) starts at u0. Per unit mass the
// normal law is delta'' = -(K delta + G delta') while the force is positive (the bounce above,
// until t*), and the tangential spring xi (xi' = u while it sticks) pulls with
// F/m = -kappa (K xi + G u), kappa = k_t / k_n = 2/7, capped at mu f_n / m. The sphere answers
// with v_x' = F/m and w_z' = a F / I, so u' = (1 + m a^2 / I) F/m = 7/2 F/m for a = r:
//  - sticking throughout: u' = -(K xi + G u) with xi' = u, xi(0) = 0, u(0) = u0, the normal
//    oscillator itself, so xi = (u0 / v_n0) delta and u = (u0 / v_n0) delta': F / f_n =
//    -kappa u0 / v_n0 is constant, the spring and the normal force vanish together at t*, and
//    u leaves at -e* u0, e* v_n0 the clipped law's rebound speed. It holds while
//    kappa |u0| / v_n0 <= mu;
//  - beyond that the cap holds from the start, F = -mu f_n sgn(u0) throughout (sliding goes on
//    while kappa u >= mu delta', which the sliding solution keeps whenever kappa u0 > mu v_n0),
//    so the tangential impulse is mu times the normal impulse m (v_n0 + e* v_n0).
// In the normalised angles of Maw et al. as Thornton et al. write them, with kappa in place of
// Mindlin's 2 (1 - nu) / (2 - nu): psi1 = kappa u0 / (mu v_n0) at incidence and
// psi2 = kappa u_end / (mu v_n0) at rebound,
//     psi2 = -e* psi1 for psi1 <= 1,   psi2 = psi1 - (1 + e*) for psi1 >= 1,
// and the spin w_z = 5/2 dv_x / r, with dv_x = 2/7 (u_end - u0). The two limits meet at
// psi1 = 1; with the lever arm a = r - delta/2 the ratio F / f_n is no longer constant, and
// the test's own integration (below) gives the whole curve.

// The state of the contact per unit mass: overlap and its rate, the spring, the sphere's
// tangential velocity and spin.
struct ImpactState {
    double delta = 0.0, rate = 0.0, xi = 0.0, vx = 0.0, wz = 0.0;
    ImpactState operator+(const ImpactState& o) const {
        return {delta + o.delta, rate + o.rate, xi + o.xi, vx + o.vx, wz + o.wz};
    }
    ImpactState operator*(double h) const { return {delta * h, rate * h, xi * h, vx * h, wz * h}; }
};

// The two ODEs of the oblique impact, with the Coulomb cap, integrated by RK4 with a fixed step
// of t_c / 10000 until the normal force vanishes. While the cap holds, the spring follows it:
// xi' keeps K xi + G u = +-mu f_n / (kappa m), as long as sticking would push the spring
// further (sgn (u - xi') >= 0); otherwise it sticks again, xi' = u.
struct ObliqueImpact {
    double K, G, mu, r;
    bool lever = true;  // a = r - delta/2, as the engine; false: a = r (the closed forms')
    static constexpr double kappa = 2.0 / 7.0;

    ImpactState derivative(const ImpactState& y) const {
        const double fn = std::max(0.0, K * y.delta + G * y.rate);  // f_n / m
        const double a = lever ? r - 0.5 * y.delta : r;
        const double da = lever ? -0.5 * y.rate : 0.0;
        const double m_over_i = 1.0 / (0.4 * r * r);
        const double u = y.vx + a * y.wz;
        const double trial = kappa * (K * y.xi + G * u);  // -F/m if it sticks
        const double cap = mu * fn;
        double f = -trial, xi_rate = u;
        if (std::abs(trial) >= cap) {
            const double s = trial >= 0.0 ? 1.0 : -1.0;
            f = -s * cap;
            const double du = f + da * y.wz + a * (a * f * m_over_i);
            const double dcap = fn > 0.0 ? mu * (K * y.rate - G * fn) : 0.0;
            const double follow = (s * dcap / kappa - G * du) / K;
            if (s * (u - follow) >= 0.0) xi_rate = follow;
        }
        ImpactState d;
        d.delta = y.rate;
        d.rate = -fn;
        d.xi = xi_rate;
        d.vx = f;
        d.wz = a * f * m_over_i;
        return d;
    }

    // The state when the normal force vanishes (v_x and w_z are then final).
    ImpactState run(double v_n0, double u0) const {
        ImpactState y;
        y.rate = v_n0;
        y.vx = u0;
        const double h = tc / 10000.0;
        for (int step = 0; step < 20000; ++step) {
            const ImpactState k1 = derivative(y);
            const ImpactState k2 = derivative(y + k1 * (0.5 * h));
            const ImpactState k3 = derivative(y + k2 * (0.5 * h));
            const ImpactState k4 = derivative(y + k3 * h);
            y = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            if (K * y.delta + G * y.rate <= 0.0) break;
        }
        return y;
    }
};

// The same impact in the engine at dt = t_c / steps_per_contact: the sphere's velocity and spin
// after 2 t_c.
struct Rebound {
    double vx, vy, wz;
};

Rebound engine_impact(double e, double mu, double r, double v_n0, double u0,
                      int steps_per_contact = 50) {
    DemConfig c = config(e, mu, 0.0, 0.0);
    c.contact.dt = tc / steps_per_contact;
    BoxWalls floor(Vec3(-1, 0, -1), Vec3(1, 1, 1));
    Dem<BoxWalls> dem(floor, one_sphere(Vec3(0, r, 0), Vec3(u0, -v_n0, 0), Vec3::Zero(), r), c);
    dem.run(2 * steps_per_contact);
    const Particles& p = dem.particles();
    return {p.velocity(0, 0), p.velocity(1, 0), p.angular_velocity(2, 0)};
}

// The closed-form rebound for a = r: psi2 from psi1, and the spin.
struct ClosedRebound {
    double psi2, wz;
};

ClosedRebound closed_rebound(double e, double mu, double r, double v_n0, double psi1) {
    const double es = NormalContactSolution(tc, e, 1.0).rebound_speed();
    const double psi2 = psi1 <= 1.0 ? -es * psi1 : psi1 - (1.0 + es);
    // u_end - u0 = 7/2 dv_x, in units of mu v_n0 / kappa.
    const double dvx = (psi2 - psi1) * mu * v_n0 / ObliqueImpact::kappa / 3.5;
    return {psi2, 2.5 * dvx / r};
}

double psi(double mu, double v_n0, double u) {
    return ObliqueImpact::kappa * u / (mu * v_n0);
}

TEST(ClosedFormObliqueImpact, TheReferenceIntegrationMeetsBothClosedForms) {
    // The reference integration itself, with a = r, against the two closed forms across the
    // whole range of incidence (the kink at psi1 = 1 included): it must reproduce them to the
    // accuracy of RK4 at t_c / 10000 (measured: 1.7e-9 in psi2, 1.1e-9 of the spin, 3e-9 of the
    // normal rebound, the error of the last step, across which the force is clipped; asserted:
    // 1e-8), or the comparisons below would rest on nothing.
    const double r = 0.002, v_n0 = 0.1;
    for (const auto& [e, mu] : {std::pair{0.5, 0.5}, std::pair{0.8, 0.3}}) {
        const ObliqueImpact exact{stiffness_per_mass(e), -2.0 * std::log(e) / tc, mu, r, false};
        for (int k = 1; k <= 40; ++k) {
            const double psi1 = 0.1 * k;
            const ImpactState y = exact.run(v_n0, psi1 * mu * v_n0 / ObliqueImpact::kappa);
            const ClosedRebound cf = closed_rebound(e, mu, r, v_n0, psi1);
            EXPECT_NEAR(psi(mu, v_n0, y.vx + r * y.wz), cf.psi2, 1e-8) << "psi1 = " << psi1;
            EXPECT_NEAR(y.wz, cf.wz, 1e-8 * std::abs(cf.wz)) << "psi1 = " << psi1;
            EXPECT_NEAR(-y.rate, NormalContactSolution(tc, e, v_n0).rebound_speed(), 1e-8 * v_n0);
        }
    }
}

TEST(ClosedFormObliqueImpact, StickingAndGrossSlidingAtTheProductionStep) {
    // The engine at dt = t_c / 50 against the two limits, well inside each (psi1 = 0.2, 0.5,
    // 0.8 sticking; 1.5, 2.5, 4 sliding), at v_n0 = 0.02 m/s, where the lever arm's share
    // (delta / r, 0.1 %) is under the time step's. Measured: psi2 = -e* psi1 within 1.2 %
    // (e = 0.5) and 0.55 % (e = 0.8), the time step's error of e* itself (the bounce above);
    // psi2 = psi1 - (1 + e*) within 0.0055 and 0.0029; the spin within 0.41 % and 0.23 %.
    // Two relations hold whatever the time step, in the same run: in gross sliding the
    // tangential impulse is mu times the normal one, m dv_x = -mu m (v_y,end + v_n0) (each step
    // caps F at mu f_n: measured to 4e-15), and while sticking the contact point's tangential
    // velocity reverses as the normal one does, -u_end / u0 = v_y,end / v_n0 (to 0.1 %, the lever
    // arm's). Not by accident: psi2 is negative while sticking and grows one for one with psi1
    // while sliding, two e and two mu are run, and the spin is asserted too.
    const double r = 0.002, v_n0 = 0.02;
    struct Case {
        double e, mu, stick, slide, spin;  // tolerances: relative, absolute in psi2, relative
    };
    for (const Case& c :
         {Case{0.5, 0.5, 0.013, 0.007, 0.005}, Case{0.8, 0.3, 0.006, 0.004, 0.003}}) {
        for (const double psi1 : {0.2, 0.5, 0.8, 1.5, 2.5, 4.0}) {
            const double u0 = psi1 * c.mu * v_n0 / ObliqueImpact::kappa;
            const Rebound b = engine_impact(c.e, c.mu, r, v_n0, u0);
            const ClosedRebound cf = closed_rebound(c.e, c.mu, r, v_n0, psi1);
            const double psi2 = psi(c.mu, v_n0, b.vx + r * b.wz);
            const std::string where =
                "e = " + std::to_string(c.e) + ", psi1 = " + std::to_string(psi1);
            if (psi1 < 1.0) {
                EXPECT_NEAR(psi2, cf.psi2, c.stick * std::abs(cf.psi2)) << where;
                EXPECT_NEAR(-(b.vx + r * b.wz) / u0, b.vy / v_n0, 2e-3 * b.vy / v_n0) << where;
            } else {
                EXPECT_NEAR(psi2, cf.psi2, c.slide) << where;
                EXPECT_NEAR(b.vx - u0, -c.mu * (b.vy + v_n0), 1e-12 * v_n0) << where;
            }
            EXPECT_NEAR(b.wz, cf.wz, c.spin * std::abs(cf.wz)) << where;
        }
    }
}

TEST(ClosedFormObliqueImpact, AcrossTheRangeAgainstAnIndependentIntegration) {
    // The whole curve psi2(psi1), the transition included, against the test's own RK4
    // integration of the two ODEs with the Coulomb cap and the engine's lever arm
    // a = r - delta/2, at v_n0 = 0.1 m/s, where that lever arm moves psi2 off the closed forms
    // by up to 0.0036 and rounds the kink at psi1 = 1. psi1 from 0.1 to 4 by 0.1, and 0.95 to
    // 1.05 by 0.01. Measured at dt = t_c / 50: psi2 within 0.0059 (e = 0.5) and 0.0036
    // (e = 0.8), the spin within 0.38 % and 0.20 %: the time step's error of the normal
    // impulse. It is first order: the extrapolation 2 x(t_c / 100) - x(t_c / 50) meets the
    // integration to 2.2e-4 in psi2 and 1.5e-4 of the spin (asserted: 4e-4 and 3e-4), ten
    // times closer than the closed forms without the lever arm are: so the engine converges
    // to this contact model, not to a neighbouring one.
    const double r = 0.002, v_n0 = 0.1;
    struct Case {
        double e, mu, psi, spin;  // tolerances at t_c / 50: absolute in psi2, relative
    };
    std::vector<double> angles;
    for (int k = 1; k <= 40; ++k) angles.push_back(0.1 * k);
    for (int k = -5; k <= 5; ++k) angles.push_back(1.0 + 0.01 * k);
    for (const Case& c : {Case{0.5, 0.5, 0.007, 0.0045}, Case{0.8, 0.3, 0.0045, 0.0025}}) {
        const ObliqueImpact model{stiffness_per_mass(c.e), -2.0 * std::log(c.e) / tc, c.mu, r};
        double farthest_closed = 0.0;
        for (const double psi1 : angles) {
            const double u0 = psi1 * c.mu * v_n0 / ObliqueImpact::kappa;
            const ImpactState y = model.run(v_n0, u0);
            const double expected = psi(c.mu, v_n0, y.vx + r * y.wz);
            const Rebound b = engine_impact(c.e, c.mu, r, v_n0, u0);
            const Rebound half = engine_impact(c.e, c.mu, r, v_n0, u0, 100);
            const double psi2 = psi(c.mu, v_n0, b.vx + r * b.wz);
            const double extrapolated = 2.0 * psi(c.mu, v_n0, half.vx + r * half.wz) - psi2;
            const std::string where =
                "e = " + std::to_string(c.e) + ", psi1 = " + std::to_string(psi1);
            EXPECT_NEAR(psi2, expected, c.psi) << where;
            EXPECT_NEAR(b.wz, y.wz, c.spin * std::abs(y.wz)) << where;
            EXPECT_NEAR(extrapolated, expected, 4e-4) << where;
            EXPECT_NEAR(2.0 * half.wz - b.wz, y.wz, 3e-4 * std::abs(y.wz)) << where;
            farthest_closed =
                std::max(farthest_closed,
                         std::abs(expected - closed_rebound(c.e, c.mu, r, v_n0, psi1).psi2));
        }
        EXPECT_GT(farthest_closed, 2e-3) << "e = " << c.e;  // the lever arm does show
    }
}

TEST(ClosedFormObliqueImpact, TwoEqualBeadsConserveMomentumAndReboundAsOffAWall) {
    // Two equal beads 0 and 1 (r = 2 mm) touching at t = 0 along x, meeting at the relative
    // normal speed v_n0 and sliding past each other at the relative speed u0 along y. Linear
    // momentum is conserved, and so is angular momentum about the origin, sum m x cross v + I w:
    // the contact forces are equal and opposite and act at one point, the middle of the overlap
    // (both lever arms are r - delta/2), so their torques about the origin cancel, and the
    // kicks and drifts of velocity Verlet keep both to rounding. Relative to each other the
    // beads repeat the wall's impact: the reduced mass m/2 scales k_n, gamma_n and k_t alike,
    // and the contact points' relative velocity u = (v0 - v1 + (w0 + w1) x (-a n)).y answers
    // the force F on bead 0 with u' = (2/m + 2 a^2 / I) F = 7 F / m, against
    // k_t = 2/7 (m/2) K: the same u'' = -(K u + G u') as off the wall, so psi2 = -e* psi1
    // (sticking) and psi2 = psi1 - (1 + e*) (sliding), and by symmetry both beads spin alike.
    // Unlike the wall's, this normal turns during the contact, by about u0 t* / 2r, which
    // shifts psi2 by as much: at v_n0 = 0.02 m/s (0.5 % of a radian at psi1 = 2) psi2 is
    // 0.0094 off; at v_n0 = 2 mm/s, run here, it turns by 5e-4. Both beads drift besides, at
    // the same velocity, which changes nothing of the collision. Measured at dt = t_c / 50:
    // momentum to 5e-16 of m v and angular momentum to 3e-15 of m v r (asserted: 1e-14); psi2
    // within 0.45 % (sticking; 0.55 % off the wall) and 0.0024 (sliding; 0.0029 off the wall),
    // asserted with the wall's tolerances. Not by accident: the beads start without spin, and both
    // regimes are run.
    const double r = 0.002, e = 0.8, mu = 0.3, v_n0 = 0.002;
    const double es = NormalContactSolution(tc, e, 1.0).rebound_speed();
    for (const double psi1 : {0.5, 2.0}) {
        const double u0 = psi1 * mu * v_n0 / ObliqueImpact::kappa;
        Particles p;
        p.resize(2);
        p.set_sphere(0, r, density);
        p.set_sphere(1, r, density);
        p.position.col(0) = Vec3(-r, 0, 0);
        p.position.col(1) = Vec3(r, 0, 0);
        const Vec3 drift(0.001, -0.003, 0.002);  // m/s, both: the pair's momentum is not zero
        p.velocity.col(0) = Vec3(0.5 * v_n0, 0.5 * u0, 0) + drift;
        p.velocity.col(1) = Vec3(-0.5 * v_n0, -0.5 * u0, 0) + drift;
        auto momentum = [](const Particles& s) {
            return Vec3(s.mass[0] * s.velocity.col(0) + s.mass[1] * s.velocity.col(1));
        };
        auto angular = [](const Particles& s) {
            Vec3 l = Vec3::Zero();
            for (Eigen::Index i = 0; i < 2; ++i) {
                l += s.mass[i] * Vec3(s.position.col(i)).cross(Vec3(s.velocity.col(i)));
                l += Vec3(s.angular_velocity.col(i)) / s.inv_inertia[i];
            }
            return l;
        };
        const Vec3 p0 = momentum(p), l0 = angular(p);
        BoxWalls box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
        Dem<BoxWalls> dem(box, p, config(e, mu, 0.0, 0.0));
        dem.run(100);
        const Particles& q = dem.particles();
        const double scale = q.mass[0] * (v_n0 + u0 + drift.norm());
        const std::string where = "psi1 = " + std::to_string(psi1);
        EXPECT_LT((momentum(q) - p0).norm(), 1e-14 * scale) << where;
        EXPECT_LT((angular(q) - l0).norm(), 1e-14 * scale * r) << where;
        // After the contact (a = r; n = -x, from bead 1 to bead 0).
        const Vec3 n(-1, 0, 0);
        const Vec3 w0 = q.angular_velocity.col(0), w1 = q.angular_velocity.col(1);
        const Vec3 u =
            Vec3(q.velocity.col(0)) + r * w0.cross(-n) - Vec3(q.velocity.col(1)) - r * w1.cross(n);
        const double psi2 = psi(mu, v_n0, u.y());
        if (psi1 < 1.0) {
            EXPECT_NEAR(psi2, -es * psi1, 0.006 * es * psi1) << where;
        } else {
            EXPECT_NEAR(psi2, psi1 - (1.0 + es), 0.004) << where;
        }
        EXPECT_GT(std::abs(w0.z()), 0.1) << where;  // rad/s: friction spun them
        EXPECT_NEAR(w1.z(), w0.z(), 1e-12 * std::abs(w0.z())) << where;
    }
}
