// Containment: a dense bed turning in the Letter's pentagram drum (the shipped scenario, F = 60 %)
// stays inside the drum, checked against an independent inside test of the star (the centre
// inside the outline, its distance to every edge above r minus a small overlap). A short run in
// CI; a few revolutions in the slow suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/simulation.hpp"

using namespace peptkit::sim;

namespace {

// The pentagram {5/2} of circumradius R, first tip on +y: its 10 outline vertices.
std::vector<Vec3> pentagram(double R) {
    const double inner = R * std::cos(2 * std::numbers::pi / 5) / std::cos(std::numbers::pi / 5);
    std::vector<Vec3> v;
    for (int k = 0; k < 10; ++k) {
        const double a = std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const double rad = k % 2 ? inner : R;
        v.emplace_back(rad * std::cos(a), rad * std::sin(a), 0.0);
    }
    return v;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

bool inside_polygon(const Vec3& p, const std::vector<Vec3>& v) {
    bool in = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
            p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x()) {
            in = !in;
        }
    }
    return in;
}

void check_contained(double settle, double duration, double omega, double dt) {
    Scenario s = read_scenario(std::string(PEPTKIT_SOURCE_DIR) +
                               "/data-samples/scenarios/pentagram_F60.toml");
    s.run.settle = settle;
    s.run.duration = duration;
    s.drum.omega = omega;
    s.run.dt = dt;
    Simulation sim(s);
    const std::vector<Vec3> star = pentagram(s.drum.sections[0].circumradius);
    const double width = s.drum.sections[0].width;
    const std::int64_t every = 500;
    int checks = 0;
    double deepest = 0.0;
    while (sim.step() < sim.total_steps()) {
        sim.advance(std::min(every, sim.total_steps() - sim.step()));
        const Particles& p = sim.particles();
        const double t = sim.time();
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 x =
                sim.motion().drum_position(t, p.position.col(static_cast<Eigen::Index>(i)));
            const double r = p.radius[static_cast<Eigen::Index>(i)];
            ASSERT_TRUE(inside_polygon(x, star)) << "particle " << i << " at t = " << t;
            ASSERT_TRUE(x.z() >= 0.0 && x.z() < width) << "periodic z not wrapped";
            for (std::size_t k = 0; k < star.size(); ++k) {
                const double d = distance_to_segment(x, star[k], star[(k + 1) % star.size()]);
                deepest = std::max(deepest, r - d);
            }
        }
        ++checks;
    }
    EXPECT_GT(checks, 10);
    // Overlaps with the walls stay a small fraction of a radius (mg / k_n and the flow's
    // impacts): no particle is pushed through.
    EXPECT_LT(deepest, 0.05 * 0.00175) << "deepest wall overlap " << deepest * 1e3 << " mm";
}

}  // namespace

TEST(SimContainment, DenseBedInThePentagramStaysInside) {
    // A third of a revolution at eight times the Letter's rate after a short settling, with a
    // time step of t_c / 20 (short enough under the sanitizers too).
    check_contained(0.1, 0.15, 4 * 3.14159265, 2.5e-5);
}

TEST(SlowSimContainment, DenseBedInThePentagramStaysInsideForThreeRevolutions) {
    check_contained(1.0, 12.0, 1.5707963, 1e-5);
}
