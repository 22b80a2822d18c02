// The particles' fields (particles.hpp) against a solid sphere's closed forms computed here: the
// mass rho 4/3 pi r^3 from the density, 1/m and the moment of inertia 2/5 m r^2 of each sphere
// set, the others left alone; resize() giving n particles with every field zero; every field
// visited once by for_each_field.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <type_traits>

#include "peptkit/sim/particles.hpp"

using namespace peptkit::sim;

TEST(Particles, SetSphereGivesASolidSpheresMassAndInertiaFromItsDensity) {
    Particles p;
    p.resize(3);
    const double pi = std::numbers::pi;
    const struct { double r, rho; } beads[] = {{0.002, 2500.0}, {0.00125, 7800.0}};
    for (std::size_t i = 0; i < 2; ++i) {
        p.set_sphere(i, beads[i].r, beads[i].rho);
        const double r = beads[i].r;
        const double m = beads[i].rho * 4.0 / 3.0 * pi * r * r * r;
        EXPECT_EQ(p.radius[static_cast<Eigen::Index>(i)], r);
        EXPECT_NEAR(p.mass[static_cast<Eigen::Index>(i)], m, 1e-15 * m);
        EXPECT_NEAR(p.inv_mass[static_cast<Eigen::Index>(i)], 1.0 / m, 1e-15 / m);
        EXPECT_NEAR(p.inv_inertia[static_cast<Eigen::Index>(i)], 1.0 / (0.4 * m * r * r),
                    1e-15 / (0.4 * m * r * r));
    }
    // A 2 mm glass bead: 8.3776e-5 kg.
    EXPECT_NEAR(p.mass[0], 8.37758e-5, 1e-10);
    // The third was not set.
    EXPECT_EQ(p.mass[2], 0.0);
    EXPECT_EQ(p.radius[2], 0.0);
}

TEST(Particles, ResizeGivesNParticlesWithEveryFieldZero) {
    Particles p;
    p.resize(2);
    p.set_sphere(0, 0.002, 2500.0);
    p.position.col(1) = Vec3(1, 2, 3);
    p.species[1] = 4;
    p.resize(5);
    EXPECT_EQ(p.size(), 5u);
    int fields = 0;
    std::set<std::string> names;
    Particles::for_each_field(p, [&](const char* name, const auto& field) {
        ++fields;
        names.insert(name);
        using Field = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<Field, Eigen::Matrix3Xd>) {
            EXPECT_EQ(field.rows(), 3) << name;
            EXPECT_EQ(field.cols(), 5) << name;
            EXPECT_EQ(field.cwiseAbs().maxCoeff(), 0.0) << name;
        } else if constexpr (std::is_same_v<Field, Eigen::VectorXd>) {
            EXPECT_EQ(field.size(), 5) << name;
            EXPECT_EQ(field.cwiseAbs().maxCoeff(), 0.0) << name;
        } else {
            EXPECT_EQ(field.size(), 5u) << name;
            for (auto v : field) EXPECT_EQ(v, 0) << name;
        }
    });
    // Ten fields, each once.
    EXPECT_EQ(fields, 10);
    EXPECT_EQ(names.size(), 10u);
    EXPECT_EQ(names.count("inv_inertia"), 1u);
}
