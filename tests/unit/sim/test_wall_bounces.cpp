// Bounces off the drum's walls through the engine (Dem<SectionDrum> and Dem<MeshWalls> of the
// same drum), at the production time step dt = t_c / 50, without gravity or friction (mu = 0),
// glass beads of r = 1.25 mm and 2 mm at e = 0.8, so that every answer is closed form
// (normal_contact_solution.hpp):
//  (a) into a reflex corner of the pentagram along its bisector: one contact, the vertex, so the
//      rebound is a flat wall's, back along the bisector;
//  (b) into a star tip along its bisector: both faces at once; with mu = 0 the motion stays on the
//      bisector, and its rebound follows from the two faces' normal forces (derived below);
//  (c) onto the junction wall from the pentagon's side, along -z: a flat wall's rebound, along
//      +z, nothing sideways;
//  (d) the same at t_c = 5 ms (a contact time the scenario reader accepts) and 1.5 m/s, where the
//      centre crosses the junction plane during the contact: still the flat wall's rebound along
//      +z and nothing sideways (before, the crossed centre was fired sideways into the star).
// The drum is the Letter's composite drum (data-samples/scenarios/composite.toml): the pentagram
// over z in [0, 11 mm), the pentagon over [11, 22 mm), circumradius 59.5 mm.
//
// Time-step error: the flat-wall rebound at dt = t_c / 50 differs from the closed form by an
// amount that depends on where in a step the contact begins: from +4.5e-3 (at a step's start)
// to -3.7e-3 of the speed, measured with BoxWalls over entry phases 0, 0.1, ..., 0.9 of a step
// (the same for any t_c, v0 and r: the law is linear). Every bounce here starts its contact
// half a step in, where the measured error is -7.0e-4 for a flat wall and -4.3e-5 for the
// star's tip (a softer contact, 114 steps long): the tolerance is 1e-3 of the speed. The same
// bounce off a BoxWalls floor, which has the same discrete dynamics, agrees to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/normal_contact_solution.hpp"
#include "peptkit/sim/section_drum.hpp"

namespace {

namespace sim = peptkit::sim;
using sim::Vec3;
using Vec2 = Eigen::Vector2d;

constexpr double pi = std::numbers::pi;
constexpr double density = 2500.0;       // glass, kg/m^3
constexpr double e = 0.8;                // restitution
constexpr double tc = 5e-4;              // s, the shipped scenarios' contact time
constexpr double R = 0.0595, W = 0.011;  // m, circumradius and section width
constexpr double phase = 0.5;            // where in a step each contact begins
constexpr double tolerance = 1e-3;       // of the speed, against the closed form (see above)
constexpr double radii[] = {0.00125, 0.002};

sim::DrumSpec composite_drum() {
    sim::SectionSpec star;
    star.shape = sim::SectionShape::star;
    star.n = 5;
    star.m = 2;
    star.circumradius = R;
    star.width = W;
    sim::SectionSpec pentagon = star;
    pentagon.shape = sim::SectionShape::polygon;
    pentagon.m = 0;
    sim::DrumSpec d;
    d.sections = {star, pentagon};
    return d;
}

sim::DemConfig config(double contact_time, double skin = 0.0) {
    sim::DemConfig c;
    c.contact.contact_time = contact_time;
    c.contact.restitution = e;
    c.contact.dt = contact_time / 50.0;
    c.friction = 0.0;
    c.wall_friction = 0.0;
    c.motion_spec.gravity = 0.0;
    c.motion_spec.omega = 0.0;
    c.skin = skin;
    return c;
}

sim::Particles one_sphere(const Vec3& x, const Vec3& v, double r) {
    sim::Particles p;
    p.resize(1);
    p.set_sphere(0, r, density);
    p.position.col(0) = x;
    p.velocity.col(0) = v;
    return p;
}

// A bounce: the velocity once the contact is over, the most wall contacts the sphere had at once,
// and the lowest z its centre reached.
struct Bounce {
    Vec3 velocity;
    int most_contacts = 0;
    double lowest_z = 1e300;
};

template <class Walls>
Bounce bounce(const Walls& walls, const Vec3& x, const Vec3& v, double r, const sim::DemConfig& c,
              int steps) {
    sim::Dem<Walls> dem(walls, one_sphere(x, v, r), c);
    Bounce b;
    for (int s = 0; s < steps; ++s) {
        dem.step();
        const Vec3 at = dem.particles().position.col(0);
        sim::WallContacts found;
        b.most_contacts = std::max(b.most_contacts, walls.contacts(at, r, found));
        b.lowest_z = std::min(b.lowest_z, at.z());
    }
    EXPECT_EQ(dem.particles().force.col(0).norm(), 0.0) << "still in contact at the end";
    b.velocity = dem.particles().velocity.col(0);
    return b;
}

// The flat-wall rebound speed of the clipped linear spring-dashpot.
double flat_wall(double contact_time, double v0) {
    return sim::NormalContactSolution(contact_time, e, v0).rebound_speed();
}

// The same bounce straight down onto a BoxWalls floor at z = 0, entering half a step in (a wide
// skin: see onto_the_junction()).
double box_floor(double contact_time, double v0, double r) {
    const sim::BoxWalls box(Vec3(-1, -1, 0), Vec3(1, 1, 1));
    const double gap = phase * v0 * contact_time / 50.0;
    sim::DemConfig c = config(contact_time, 0.02);
    c.overlap_limit = HUGE_VAL;  // as onto_the_junction()
    return bounce(box, Vec3(0, 0, r + gap), Vec3(0, 0, -v0), r, c, 100).velocity.z();
}

// The pentagram's outline vertex k (counter-clockwise from the tip on +y; odd k the reflex ones,
// at R cos 72 / cos 36 = R / phi^2), from the definition.
Vec2 star_vertex(int k) {
    const double rho = k % 2 ? R * std::cos(2 * pi / 5) / std::cos(pi / 5) : R;
    const double a = pi / 5 * k;
    return {-rho * std::sin(a), rho * std::cos(a)};
}

// ---- (a) a reflex corner ----------------------------------------------------------------------

template <class Walls>
void into_a_reflex_corner(const Walls& walls, double r, Vec3& rebound) {
    const double v0 = 1.0, dt = tc / 50.0;
    const Vec2 v = star_vertex(1);
    const Vec2 u = v.normalized();  // the bisector, outwards
    const Vec2 start = v - (r + phase * v0 * dt) * u;
    const Bounce b = bounce(walls, Vec3(start.x(), start.y(), 0.5 * W), Vec3(u.x(), u.y(), 0) * v0,
                            r, config(tc), 300);
    EXPECT_EQ(b.most_contacts, 1);  // the vertex alone, not its two faces
    const Vec2 out(b.velocity.x(), b.velocity.y());
    EXPECT_NEAR(-out.dot(u), flat_wall(tc, v0), tolerance * flat_wall(tc, v0)) << r;
    EXPECT_NEAR(-out.dot(u), box_floor(tc, v0, r), 1e-12) << r;
    EXPECT_NEAR(std::abs(out.x() * u.y() - out.y() * u.x()), 0.0, 1e-12) << r;  // on the bisector
    EXPECT_NEAR(b.velocity.z(), 0.0, 1e-12) << r;
    rebound = b.velocity;
}

TEST(WallBounce, IntoAReflexCornerOfThePentagramComesBackLikeOffAFlatWall) {
    const sim::SectionDrum drum(composite_drum());
    for (const double r : radii) {
        Vec3 analytic, mesh;
        into_a_reflex_corner(drum, r, analytic);
        into_a_reflex_corner(sim::MeshWalls(sim::drum_mesh(composite_drum()), r), r, mesh);
        EXPECT_LT((mesh - analytic).norm(), 1e-12) << r;
    }
}

// ---- (b) a star's tip -------------------------------------------------------------------------

// A sphere moving at v0 along the bisector into a convex corner of half-angle a touches both faces
// at once. Its distance x past first touch along the bisector is each face's overlap divided by
// sin a, and with mu = 0 the faces' forces m max(0, K delta + G delta') n_i sum along the bisector
// to -2 sin a m (K sin a x + G sin a x'): the motion is the clipped spring-dashpot oscillator
// with K' = s K and G' = s G, s = 2 sin^2 a. That is the oscillator of a contact time t' and
// restitution e' with K' = (pi^2 + ln^2 e') / t'^2 and G' = -2 ln(e') / t':
//     t' = pi / sqrt(K' - G'^2 / 4),   e' = exp(-G' t' / 2),
// and its rebound speed is NormalContactSolution(t', e', v0). (It is not the flat wall's rebound
// of each face's normal component, v0 sin a: the two faces act on one mass, so the oscillator is
// softer by s than a flat contact and, its damping scaled by s too, less damped relative to its
// stiffness by sqrt(s); for the pentagram's tip, a = 18 degrees, e' = 0.907 against e = 0.8.)
std::pair<double, double> corner_oscillator(double contact_time, double half_angle) {
    const sim::NormalContactSolution flat(contact_time, e, 1.0);
    const double K = flat.stiffness(), G = -2.0 * std::log(e) / contact_time;
    const double s = 2.0 * std::sin(half_angle) * std::sin(half_angle);
    const double K1 = s * K, G1 = s * G;
    const double t1 = pi / std::sqrt(K1 - 0.25 * G1 * G1);
    return {t1, std::exp(-0.5 * G1 * t1)};
}

template <class Walls>
void into_a_star_tip(const Walls& walls, double r, Vec3& rebound) {
    const double v0 = 1.0, dt = tc / 50.0, half = pi / 10;  // the tip's angle is 36 degrees
    // Tip 0 on +y: the sphere on the y axis, touching both faces at r / sin(18 degrees) from the
    // tip, each face approached at v0 sin(18 degrees), half a step away.
    const double y = R - r / std::sin(half) - phase * v0 * dt;
    const Bounce b = bounce(walls, Vec3(0, y, 0.5 * W), Vec3(0, v0, 0), r, config(tc), 400);
    EXPECT_EQ(b.most_contacts, 2);
    const auto [t1, e1] = corner_oscillator(tc, half);
    const double want = sim::NormalContactSolution(t1, e1, v0).rebound_speed();
    EXPECT_NEAR(-b.velocity.y(), want, tolerance * want) << r;
    EXPECT_NEAR(b.velocity.x(), 0.0, 1e-12) << r;  // along the bisector
    EXPECT_NEAR(b.velocity.z(), 0.0, 1e-12) << r;
    // The equivalent oscillator through a flat BoxWalls floor at the same step and entry phase
    // (its approach v0, its gap half a step): the same discrete motion.
    sim::DemConfig c = config(t1);
    c.contact.dt = dt;
    c.contact.restitution = e1;
    const sim::BoxWalls box(Vec3(-1, -1, 0), Vec3(1, 1, 1));
    const Bounce floor = bounce(box, Vec3(0, 0, r + phase * v0 * dt), Vec3(0, 0, -v0), r, c, 400);
    EXPECT_NEAR(-b.velocity.y(), floor.velocity.z(), 1e-12) << r;
    // Sanity of the derivation: well away from the flat wall's rebound.
    EXPECT_GT(want, flat_wall(tc, v0) + 0.05);
    rebound = b.velocity;
}

TEST(WallBounce, IntoAStarTipAlongItsBisectorBothFacesActAsOneSofterContact) {
    const sim::SectionDrum drum(composite_drum());
    for (const double r : radii) {
        Vec3 analytic, mesh;
        into_a_star_tip(drum, r, analytic);
        into_a_star_tip(sim::MeshWalls(sim::drum_mesh(composite_drum()), r), r, mesh);
        EXPECT_LT((mesh - analytic).norm(), 1e-12) << r;
    }
}

// ---- (c), (d) the junction --------------------------------------------------------------------

// Onto the junction wall from the pentagon's side, straight down, over the pentagon outside the
// pentagram (at 0.6 R on the bisector of the pentagram's reflex vertex 1, far from both
// outlines).
template <class Walls>
Bounce onto_the_junction(const Walls& walls, double r, double contact_time, double v0) {
    const double dt = contact_time / 50.0;
    const Vec2 p = 0.6 * R * star_vertex(1).normalized();
    // A wide skin: no list rebuild, so the engine's position check (at a rebuild and every 64
    // steps) does not fall in the contact, where the centre may be past the plane; and no limit
    // on the overlap, which stops a run once it passes the radius (dem.hpp), so that the walls'
    // answer to a centre past the plane is what is tested.
    sim::DemConfig c = config(contact_time, 0.02);
    c.overlap_limit = HUGE_VAL;
    return bounce(walls, Vec3(p.x(), p.y(), W + r + phase * v0 * dt), Vec3(0, 0, -v0), r, c, 100);
}

template <class Walls>
void off_the_junction(const Walls& walls, double r, double contact_time, double v0, Vec3& rebound) {
    const Bounce b = onto_the_junction(walls, r, contact_time, v0);
    EXPECT_EQ(b.most_contacts, 1);
    EXPECT_NEAR(b.velocity.z(), flat_wall(contact_time, v0),
                tolerance * flat_wall(contact_time, v0))
        << r;
    EXPECT_NEAR(b.velocity.z(), box_floor(contact_time, v0, r), 1e-12 * v0) << r;
    EXPECT_NEAR(std::hypot(b.velocity.x(), b.velocity.y()), 0.0, 1e-12) << r;
    rebound = b.velocity;
}

TEST(WallBounce, OffTheJunctionFromThePentagonSideAlongZ) {
    const sim::SectionDrum drum(composite_drum());
    for (const double r : radii) {
        Vec3 analytic, mesh;
        off_the_junction(drum, r, tc, 1.0, analytic);
        EXPECT_EQ(analytic.x(), 0.0);  // a plane's normal is exactly +z
        EXPECT_EQ(analytic.y(), 0.0);
        off_the_junction(sim::MeshWalls(sim::drum_mesh(composite_drum()), r), r, tc, 1.0, mesh);
        EXPECT_LT((mesh - analytic).norm(), 1e-12) << r;
    }
}

TEST(WallBounce, OffTheJunctionWhenTheCentreCrossesThePlaneDuringTheContact) {
    // t_c = 5 ms at 1.5 m/s: the overlap peaks near v0 t_c / pi e^(-ln(e) / 2) = 2.1 mm, beyond
    // either radius: the centre goes past z = W, and the contact must stay the plane's.
    const double slow = 5e-3, v0 = 1.5;
    const sim::SectionDrum drum(composite_drum());
    for (const double r : radii) {
        Vec3 analytic, mesh;
        EXPECT_LT(onto_the_junction(drum, r, slow, v0).lowest_z, W - 0.05 * r) << r;
        off_the_junction(drum, r, slow, v0, analytic);
        const sim::MeshWalls walls(sim::drum_mesh(composite_drum()), r);
        off_the_junction(walls, r, slow, v0, mesh);
        EXPECT_LT((mesh - analytic).norm(), 1e-12) << r;
    }
}

}  // namespace
