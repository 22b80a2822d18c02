#include "peptkit/sim/validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <utility>

#include "peptkit/core/markdown_table.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/printf_text.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/random.hpp"
#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/normal_contact_solution.hpp"
#include "peptkit/sim/section_drum.hpp"
#include "peptkit/sim/validation_cases.hpp"

namespace peptkit::sim {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double density = 2500.0;  // kg/m^3, glass
constexpr double radius = 0.002;    // m
// The bounces.
constexpr double bounce_tc = 1e-4, bounce_dt = bounce_tc / 1000.0, bounce_speed = 1.0;
constexpr double bounce_e = 0.8;
// The Letter's pentagon.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
constexpr double pentagon_circumradius = 0.0595, pentagon_width = 0.011;
// Sliding to rolling.
constexpr double rolling_tc = 5e-4, rolling_dt = rolling_tc / 50.0, rolling_speed = 0.5;
constexpr double rolling_mu = 0.3, gravity = 9.81;
// The elastic gas.
constexpr double gas_tc = 1e-4, gas_dt = gas_tc / 100.0, gas_box = 0.03;
constexpr int gas_particles = 200, gas_steps = 10000, gas_record = 100;
// Free fall.
constexpr double fall_dt = 1e-5, fall_height = 0.5;
constexpr int fall_steps = 30000;
// The collision of a 4 mm and a 2.5 mm bead.
constexpr double collision_tc = 1e-4, collision_dt = collision_tc / 1000.0, collision_e = 0.8;
constexpr int collision_steps = 3000;

double relative(double simulated, double expected) {
    return std::abs(simulated - expected) / std::abs(expected);
}

// The largest deviation of a curve over its expected peak; the two peaks.
ValidationRow curve_row(std::string name, const ValidationSeries& s, double scale) {
    ValidationRow r;
    r.name = std::move(name);
    double deviation = 0.0;
    for (std::size_t k = 0; k < s.t.size(); ++k) {
        r.expected = std::max(r.expected, s.expected[k]);
        r.simulated = std::max(r.simulated, s.simulated[k]);
        deviation = std::max(deviation, std::abs(s.simulated[k] - s.expected[k]));
    }
    r.relative_error = deviation / r.expected;
    r.expected *= scale;
    r.simulated *= scale;
    return r;
}

ValidationRow value_row(std::string name, double expected, double simulated) {
    return {std::move(name), expected, simulated, relative(simulated, expected)};
}

struct Bounce {
    double rebound = 0.0;   // m/s, along the wall's normal
    double duration = 0.0;  // s, the middle of the step in which the force vanished
    ValidationSeries overlap, force;
};

// A sphere touching the wall at face_point (normal: the wall's unit inward normal) at t = 0,
// moving into it at bounce_speed, no gravity.
template <WallShape W>
Bounce bounce(W walls, const Vec3& face_point, const Vec3& normal, double e, bool record) {
    // The box floor's case, moved to the face.
    ValidationCase c = bounce_case(e);
    c.particles.position.col(0) = face_point + radius * normal;
    c.particles.velocity.col(0) = -bounce_speed * normal;
    Dem<W> dem(std::move(walls), c.particles, c.config);
    const NormalContactSolution osc(bounce_tc, e, bounce_speed);
    const double mass = dem.particles().mass[0];
    Bounce b;
    for (std::int64_t k = 0; k < c.steps; ++k) {
        dem.step();
        const double t = dem.time();
        const Vec3 x = dem.particles().position.col(0);
        const double f = Vec3(dem.particles().force.col(0)).dot(normal);
        if (b.duration == 0.0 && f == 0.0) b.duration = t - 0.5 * bounce_dt;
        if (record) {
            b.overlap.t.push_back(t);
            b.overlap.simulated.push_back(std::max(0.0, radius - (x - face_point).dot(normal)));
            b.overlap.expected.push_back(osc.overlap(t));
            b.force.t.push_back(t);
            b.force.simulated.push_back(f);
            b.force.expected.push_back(mass * osc.force_per_mass(t));
        }
    }
    b.rebound = Vec3(dem.particles().velocity.col(0)).dot(normal);
    return b;
}

// The Letter's pentagon drum between end walls, still, without gravity.
DrumSpec pentagon_drum() {
    DrumSpec spec;
    spec.omega = 0.0;
    spec.gravity = 0.0;
    spec.axial = AxialBoundary::walls;
    SectionSpec s;
    s.shape = SectionShape::polygon;
    s.n = 5;
    s.circumradius = pentagon_circumradius;
    s.width = pentagon_width;
    spec.sections = {s};
    return spec;
}

// The middle of the pentagon's edge 1 (its lower left face) at mid-width, and its inward normal.
std::pair<Vec3, Vec3> pentagon_face(const SectionDrum& drum) {
    const CrossSection& cs = drum.section(0);
    const Vec2 a = cs.vertices()[1], b = cs.vertices()[2];
    const Vec2 t = (b - a).normalized();
    const Vec2 m = 0.5 * (a + b);
    return {Vec3(m.x(), m.y(), 0.5 * pentagon_width), Vec3(-t.y(), t.x(), 0.0)};
}

struct Walls {
    SectionDrum drum{pentagon_drum()};
    std::pair<Vec3, Vec3> face = pentagon_face(drum);
    Bounce on_box(double e, bool record) const {
        return bounce(bounce_case(e).box, Vec3::Zero(), Vec3::UnitY(), e, record);
    }
    Bounce on_pentagon(double e, bool record) const {
        return bounce(drum, face.first, face.second, e, record);
    }
    Bounce on_mesh(double e, bool record) const {
        return bounce(MeshWalls(drum_mesh(pentagon_drum()), radius), face.first, face.second, e,
                      record);
    }
};

void bounces(DemValidation& v) {
    const Walls walls;
    const NormalContactSolution osc(bounce_tc, bounce_e, bounce_speed);
    const Bounce box = walls.on_box(bounce_e, true);
    const Bounce pentagon = walls.on_pentagon(bounce_e, true);
    const Bounce mesh = walls.on_mesh(bounce_e, true);
    v.overlap_box = box.overlap;
    v.overlap_pentagon = pentagon.overlap;
    v.overlap_mesh = mesh.overlap;
    v.force_box = box.force;
    v.rows.push_back(
        curve_row("bounce off the box floor, e = 0.8: overlap delta(t) (um)", box.overlap, 1e6));
    v.rows.push_back(
        curve_row("bounce off the box floor, e = 0.8: normal force f_n(t) (N)", box.force, 1.0));
    v.rows.push_back(value_row("bounce off the box floor, e = 0.8: contact duration t* (us)",
                               osc.t_star() * 1e6, box.duration * 1e6));
    v.rows.push_back(value_row("bounce off the box floor, e = 0.8: rebound speed (m/s)",
                               osc.rebound_speed(), box.rebound));
    v.rows.push_back(curve_row("bounce off a pentagon face (analytic drum): overlap delta(t) (um)",
                               pentagon.overlap, 1e6));
    v.rows.push_back(value_row("bounce off a pentagon face (analytic drum): rebound speed (m/s)",
                               osc.rebound_speed(), pentagon.rebound));
    v.rows.push_back(curve_row(
        "bounce off a pentagon face (mesh, on a seam): overlap delta(t) (um)", mesh.overlap, 1e6));
    v.rows.push_back(value_row("bounce off a pentagon face (mesh, on a seam): rebound speed (m/s)",
                               osc.rebound_speed(), mesh.rebound));

    // The rebound ratio against e: the worst of the ten values for each wall.
    struct Worst {
        double e = 0, expected = 0, simulated = 0, error = -1;
        void add(double e_, double x, double s) {
            if (relative(s, x) > error) *this = {e_, x, s, relative(s, x)};
        }
    } worst_box, worst_pentagon, worst_mesh;
    for (int k = 1; k <= 10; ++k) {
        const double e = 0.1 * k;
        const double expected = NormalContactSolution(bounce_tc, e, 1.0).rebound_speed();
        const double b = walls.on_box(e, false).rebound / bounce_speed;
        const double p = walls.on_pentagon(e, false).rebound / bounce_speed;
        const double m = walls.on_mesh(e, false).rebound / bounce_speed;
        v.restitution.push_back(e);
        v.ratio_box.push_back(b);
        v.ratio_pentagon.push_back(p);
        v.ratio_mesh.push_back(m);
        worst_box.add(e, expected, b);
        worst_pentagon.add(e, expected, p);
        worst_mesh.add(e, expected, m);
    }
    for (int k = 1; k <= 100; ++k) {
        const double e = 0.01 * k;
        v.closed_form_e.push_back(e);
        v.closed_form_ratio.push_back(NormalContactSolution(bounce_tc, e, 1.0).rebound_speed());
    }
    auto worst_row = [&](const char* wall, const Worst& w) {
        v.rows.push_back(
            value_row(core::printf_text(
                          "rebound speed ratio, e = 0.1 .. 1, %s: the worst (e = %.1f)", wall, w.e),
                      w.expected, w.simulated));
    };
    worst_row("box floor", worst_box);
    worst_row("pentagon face", worst_pentagon);
    worst_row("pentagon mesh", worst_mesh);
}

void rolling(DemValidation& v) {
    const double t_roll = 2.0 / 7.0 * rolling_speed / (rolling_mu * gravity);
    const ValidationCase c = rolling_case(rolling_mu);
    Dem<BoxWalls> dem(c.box, c.particles, c.config);
    auto expected_v = [&](double t) {
        return t < t_roll ? rolling_speed - rolling_mu * gravity * t : 5.0 / 7.0 * rolling_speed;
    };
    auto expected_wr = [&](double t) {
        return t < t_roll ? 2.5 * rolling_mu * gravity * t : 5.0 / 7.0 * rolling_speed;
    };
    const auto half = static_cast<std::int64_t>(std::llround(0.5 * t_roll / rolling_dt));
    auto record = [&] {
        const double t = dem.time();
        v.rolling_v.t.push_back(t);
        v.rolling_v.simulated.push_back(dem.particles().velocity(0, 0));
        v.rolling_v.expected.push_back(expected_v(t));
        v.rolling_wr.t.push_back(t);
        v.rolling_wr.simulated.push_back(-dem.particles().angular_velocity(2, 0) * radius);
        v.rolling_wr.expected.push_back(expected_wr(t));
    };
    record();
    for (std::int64_t k = 1; k <= c.steps; ++k) {
        dem.step();
        if (k == half) {
            v.rows.push_back(value_row("sliding to rolling, mu = 0.3: v at t_roll / 2 (m/s)",
                                       expected_v(dem.time()), dem.particles().velocity(0, 0)));
            v.rows.push_back(value_row("sliding to rolling, mu = 0.3: w r at t_roll / 2 (m/s)",
                                       expected_wr(dem.time()),
                                       -dem.particles().angular_velocity(2, 0) * radius));
        }
        if (k % 20 == 0) record();
    }
    v.rolling_v0 = rolling_speed;
    v.rolling_time = t_roll;
    v.rows.push_back(value_row("sliding to rolling, mu = 0.3: v at 2 t_roll, 5/7 v0 (m/s)",
                               5.0 / 7.0 * rolling_speed, dem.particles().velocity(0, 0)));
    v.rows.push_back(value_row("sliding to rolling, mu = 0.3: w r at 2 t_roll, 5/7 v0 (m/s)",
                               5.0 / 7.0 * rolling_speed,
                               -dem.particles().angular_velocity(2, 0) * radius));
}

void gas(DemValidation& v) {
    const ValidationCase c = elastic_gas_case();
    const double e0 = elastic_gas_energy(c.particles);
    Dem<BoxWalls> dem(c.box, c.particles, c.config);
    double worst = e0;
    v.energy.t.push_back(0.0);
    v.energy.simulated.push_back(0.0);
    v.energy.expected.push_back(0.0);
    for (std::int64_t k = 0; k < c.steps; k += gas_record) {
        dem.run(gas_record);
        const double e = elastic_gas_energy(dem.particles());
        if (std::abs(e - e0) > std::abs(worst - e0)) worst = e;
        v.energy.t.push_back(dem.time());
        v.energy.simulated.push_back((e - e0) / e0);
        v.energy.expected.push_back(0.0);
    }
    v.rows.push_back(value_row(
        "elastic frictionless gas, 200 spheres, 10^4 steps: energy, the farthest from E0 (J)", e0,
        worst));
}

void free_fall(DemValidation& v) {
    const ValidationCase c = free_fall_case();
    Dem<BoxWalls> dem(c.box, c.particles, c.config);
    auto height = [](double t) { return fall_height - 0.5 * gravity * t * t; };
    v.fall.t.push_back(0.0);
    v.fall.simulated.push_back(fall_height);
    v.fall.expected.push_back(fall_height);
    for (std::int64_t k = 0; k < c.steps; k += 1000) {
        dem.run(1000);
        v.fall.t.push_back(dem.time());
        v.fall.simulated.push_back(dem.particles().position(1, 0));
        v.fall.expected.push_back(height(dem.time()));
    }
    const double t = dem.time();
    v.rows.push_back(value_row("free fall, 0.3 s: height y0 - g t^2 / 2 (m)", height(t),
                               dem.particles().position(1, 0)));
    v.rows.push_back(value_row("free fall, 0.3 s: velocity -g t (m/s)", -gravity * t,
                               dem.particles().velocity(1, 0)));
}

void collision(DemValidation& v) {
    const ValidationCase c = head_on_case();
    const Particles& p = c.particles;
    const double m0 = p.mass[0], m1 = p.mass[1], total = m0 + m1;
    const double u0 = p.velocity(0, 0), u1 = p.velocity(0, 1);
    const double momentum = m0 * u0 + m1 * u1, v_cm = momentum / total;
    const double approach = u0 - u1;
    // The first touch.
    const double t0 = (p.position(0, 1) - p.position(0, 0) - p.radius[0] - p.radius[1]) / approach;
    const NormalContactSolution osc(collision_tc, collision_e, approach);
    // The relative velocity v1 - v0 = -delta'.
    auto relative_velocity = [&](double t) { return -osc.rate(t - t0); };
    Dem<BoxWalls> dem(c.box, p, c.config);
    for (std::int64_t k = 1; k <= c.steps; ++k) {
        dem.step();
        if (k % 10 != 0) continue;
        const double t = dem.time();
        const double u = relative_velocity(t);
        v.collision_first.t.push_back(t);
        v.collision_first.simulated.push_back(dem.particles().velocity(0, 0));
        v.collision_first.expected.push_back(v_cm - m1 / total * u);
        v.collision_second.t.push_back(t);
        v.collision_second.simulated.push_back(dem.particles().velocity(0, 1));
        v.collision_second.expected.push_back(v_cm + m0 / total * u);
    }
    const Particles& q = dem.particles();
    v.rows.push_back(value_row("two spheres head on (4 and 2.5 mm), e = 0.8: momentum (kg m/s)",
                               momentum, m0 * q.velocity(0, 0) + m1 * q.velocity(0, 1)));
    v.rows.push_back(
        value_row("two spheres head on (4 and 2.5 mm), e = 0.8: separation speed (m/s)",
                  osc.rebound_speed(), q.velocity(0, 1) - q.velocity(0, 0)));
}

}  // namespace

DemConfig validation_config(double tc, double e, double mu, double dt, double g) {
    DemConfig c;
    c.contact.contact_time = tc;
    c.contact.restitution = e;
    c.contact.dt = dt;
    c.friction = mu;
    c.wall_friction = mu;
    c.motion_spec.gravity = g;
    c.motion_spec.omega = 0.0;
    return c;
}

Particles validation_sphere(const Vec3& x, const Vec3& v, double r) {
    Particles p;
    p.resize(1);
    p.set_sphere(0, r, density);
    p.position.col(0) = x;
    p.velocity.col(0) = v;
    return p;
}

ValidationCase free_fall_case() {
    return {BoxWalls(Vec3(-1, -1, -1), Vec3(1, 1, 1)),
            validation_sphere(Vec3(0, fall_height, 0), Vec3(0.1, 0, 0)),
            validation_config(1e-4, 0.8, 0.5, fall_dt, gravity), fall_steps};
}

ValidationCase bounce_case(double e) {
    const Vec3 normal = Vec3::UnitY();
    return {BoxWalls(Vec3(-0.05, 0.0, -0.05), Vec3(0.05, 0.05, 0.05)),
            validation_sphere(radius * normal, -bounce_speed * normal),
            validation_config(bounce_tc, e, 0.5, bounce_dt, 0.0),
            static_cast<std::int64_t>(std::llround(1.2 * bounce_tc / bounce_dt))};
}

ValidationCase rolling_case(double mu) {
    const double K = (pi * pi + std::pow(std::log(0.8), 2)) / (rolling_tc * rolling_tc);
    const double t_roll = 2.0 / 7.0 * rolling_speed / (mu * gravity);
    // Resting on the floor at its equilibrium overlap g / K.
    return {BoxWalls(Vec3(-10, 0, -1), Vec3(10, 1, 1)),
            validation_sphere(Vec3(0, radius - gravity / K, 0), Vec3(rolling_speed, 0, 0)),
            validation_config(rolling_tc, 0.8, mu, rolling_dt, gravity),
            static_cast<std::int64_t>(std::llround(2.0 * t_roll / rolling_dt))};
}

ValidationCase elastic_gas_case() {
    Particles p;
    p.resize(gas_particles);
    core::Rng rng(7);
    for (int i = 0; i < gas_particles; ++i) {
        p.set_sphere(static_cast<std::size_t>(i), i % 2 ? 0.002 : 0.00125, density);
        p.position.col(i) =
            Vec3(0.005 * (i % 6) + 0.003, 0.005 * ((i / 6) % 6) + 0.003, 0.005 * (i / 36) + 0.003);
        p.velocity.col(i) = Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    }
    return {BoxWalls(Vec3::Zero(), Vec3::Constant(gas_box)), std::move(p),
            validation_config(gas_tc, 1.0, 0.0, gas_dt, 0.0), gas_steps};
}

// The springs' energy of every contact (e = 1, mu = 0: no damping, no tangential force).
double elastic_gas_energy(const Particles& s) {
    const double K = pi * pi / (gas_tc * gas_tc);
    const auto n = static_cast<Eigen::Index>(s.size());
    double e = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        e += 0.5 * s.mass[i] * s.velocity.col(i).squaredNorm();
        for (Eigen::Index j = i + 1; j < n; ++j) {
            const double d =
                s.radius[i] + s.radius[j] - (s.position.col(i) - s.position.col(j)).norm();
            if (d > 0.0) e += 0.5 * s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]) * K * d * d;
        }
        for (int a = 0; a < 3; ++a) {
            const double lo = s.radius[i] - s.position(a, i);
            const double hi = s.position(a, i) + s.radius[i] - gas_box;
            if (lo > 0.0) e += 0.5 * s.mass[i] * K * lo * lo;
            if (hi > 0.0) e += 0.5 * s.mass[i] * K * hi * hi;
        }
    }
    return e;
}

ValidationCase head_on_case() {
    Particles p;
    p.resize(2);
    p.set_sphere(0, 0.002, density);
    p.set_sphere(1, 0.00125, density);
    p.position.col(0) = Vec3(-0.00205, 0, 0);
    p.position.col(1) = Vec3(0.0013, 0, 0);
    p.velocity.col(0) = Vec3(0.7, 0, 0);
    p.velocity.col(1) = Vec3(-0.5, 0, 0);
    return {BoxWalls(Vec3(-1, -1, -1), Vec3(1, 1, 1)), std::move(p),
            validation_config(collision_tc, collision_e, 0.5, collision_dt, 0.0), collision_steps};
}

DemValidation run_dem_validation() {
    DemValidation v;
    v.bounce_contact_time = bounce_tc;
    v.bounce_restitution = bounce_e;
    v.bounce_speed = bounce_speed;
    v.sphere_mass = density * 4.0 / 3.0 * pi * radius * radius * radius;
    v.fall_height = fall_height;
    v.gravity = gravity;
    free_fall(v);
    bounces(v);
    rolling(v);
    gas(v);
    collision(v);
    return v;
}

std::string dem_validation_table(const DemValidation& v) {
    core::MarkdownTable table({"case", "expected", "simulated", "relative error"});
    for (const ValidationRow& r : v.rows) {
        table.add_row({r.name, core::printf_text("%.7g", r.expected),
                       core::printf_text("%.7g", r.simulated),
                       core::printf_text("%.1e", r.relative_error)});
    }
    return table.str();
}

std::string dem_validation_provenance() {
    return core::provenance_text(
        "sim-tracer validate", {},
        {{"spheres", "glass, 2500 kg/m^3, radius 2 mm (collision: 2 and 1.25 mm)"},
         {"bounces", "1 m/s, t_c = 1e-4 s, dt = t_c / 1000, no gravity; e = 0.8 and 0.1 .. 1"},
         {"pentagon", "circumradius 59.5 mm, width 11 mm, the face of edge 1 at mid-width"},
         {"rolling", "v0 = 0.5 m/s, mu = 0.3, g = 9.81 m/s^2, t_c = 5e-4 s, dt = t_c / 50"},
         {"gas", "200 spheres in a 30 mm box, e = 1, mu = 0, t_c = 1e-4 s, dt = t_c / 100, seed 7"},
         {"free fall", "0.3 s from 0.5 m, dt = 1e-5 s"},
         {"collision", "0.7 and -0.5 m/s, e = 0.8, t_c = 1e-4 s, dt = t_c / 1000"}});
}

}  // namespace peptkit::sim
