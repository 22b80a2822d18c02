// Solid volume per cell from all-particle frames (snapshot_sums.hpp): spheres cut by cell
// faces against closed forms (octants, caps), the quadrature's convergence and a brute-force
// point count, lattices of spheres with known volume fractions and phi_S, velocities, thread
// counts and bad frames.
#include "peptkit/fields/particle_frame.hpp"
#include "peptkit/fields/snapshot_sums.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/derive_fields.hpp"

using namespace peptkit::fields;
using ::testing::HasSubstr;

namespace {

constexpr double pi = std::numbers::pi;

double ball(double r) {
    return 4.0 / 3.0 * pi * r * r * r;
}

// The volume of the cap of a ball of radius r beyond a plane at distance a from its centre.
double cap(double r, double a) {
    const double h = r - a;
    return pi * h * h * (3.0 * r - h) / 3.0;
}

std::map<std::size_t, double> volumes(const Grid& g, std::array<double, 3> p, double r,
                                      int nodes = 8, double* outside = nullptr) {
    std::vector<std::pair<std::size_t, double>> out;
    const double o = sphere_cell_volumes(g, p, r, out, nodes);
    if (outside) *outside = o;
    std::map<std::size_t, double> m;
    std::size_t last = 0;
    for (std::size_t n = 0; n < out.size(); ++n) {
        if (n > 0) {
            EXPECT_GT(out[n].first, last) << "cells out of order";
        }
        last = out[n].first;
        m[out[n].first] = out[n].second;
    }
    return m;
}

Grid grid(double h, std::array<std::size_t, 3> shape, std::array<double, 3> origin = {}) {
    Grid g;
    g.origin = origin;
    g.spacing = {h, h, h};
    g.shape = shape;
    return g;
}

TEST(FieldsSnapshot, ClosedForms) {
    const double r = 1.7;
    // Within one cell: all of it.
    auto one = volumes(grid(10.0, {2, 2, 2}), {5.0, 4.0, 3.0}, r);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one.begin()->second, ball(r));
    // Centred on a vertex of 8 cells: an eighth each.
    const Grid g = grid(10.0, {2, 2, 2});
    auto eight = volumes(g, {10.0, 10.0, 10.0}, r);
    ASSERT_EQ(eight.size(), 8u);
    for (const auto& [c, v] : eight) EXPECT_NEAR(v, ball(r) / 8.0, 1e-13 * ball(r));
    // Cut by one face, along each axis in turn: the cap and the rest.
    for (int axis = 0; axis < 3; ++axis) {
        std::array<double, 3> p{5.0, 5.0, 5.0};
        p[axis] = 10.0 - 0.6;  // 0.6 below the face between cells 0 and 1
        double outside = -1.0;
        auto two = volumes(g, p, r, 8, &outside);
        ASSERT_EQ(two.size(), 2u) << axis;
        std::array<std::size_t, 3> hi{0, 0, 0};
        hi[static_cast<std::size_t>(axis)] = 1;
        const double v_cap = two.at(g.index(hi[0], hi[1], hi[2]));
        // Through an x face the integrand is smooth in theta; through y and z faces it has the
        // (theta - theta_b)^(3/2) kink: with 8 nodes the cap is within 1e-5 of its volume.
        EXPECT_NEAR(v_cap, cap(r, 0.6), (axis == 0 ? 1e-10 : 1e-5) * cap(r, 0.6)) << axis;
        EXPECT_NEAR(volumes(g, p, r, 16).at(g.index(hi[0], hi[1], hi[2])), cap(r, 0.6),
                    (axis == 0 ? 1e-10 : 1e-6) * cap(r, 0.6))
            << axis;
        EXPECT_NEAR(two.at(0) + v_cap, ball(r), 1e-13 * ball(r)) << axis;
        EXPECT_EQ(outside, 0.0);
    }
    // Half outside the grid.
    double outside = 0.0;
    auto half = volumes(g, {0.0, 5.0, 5.0}, r, 8, &outside);
    ASSERT_EQ(half.size(), 1u);
    EXPECT_NEAR(half.begin()->second, ball(r) / 2.0, 1e-11 * ball(r));
    EXPECT_NEAR(outside, ball(r) / 2.0, 1e-11 * ball(r));
    // Wholly outside.
    EXPECT_TRUE(volumes(g, {-5.0, 5.0, 5.0}, r, 8, &outside).empty());
    EXPECT_EQ(outside, ball(r));
}

TEST(FieldsSnapshot, ConvergedAndMatchingAPointCount) {
    // Spheres larger than the cells, anywhere: 6 nodes against 16 (converged), and against
    // counting a fine lattice of points in the sphere.
    const Grid g = grid(1.0, {8, 8, 8}, {-4.0, -4.0, -4.0});
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0), ur(0.6, 2.2);
    for (int n = 0; n < 6; ++n) {
        const std::array<double, 3> p{u(rng), u(rng), u(rng)};
        const double r = ur(rng);
        const auto v6 = volumes(g, p, r, 8);
        const auto v16 = volumes(g, p, r, 16);
        double sum = 0.0;
        for (const auto& [c, v] : v16) {
            const auto it = v6.find(c);
            EXPECT_NEAR(it == v6.end() ? 0.0 : it->second, v, 1e-7 * ball(r)) << n << " " << c;
            sum += v;
        }
        EXPECT_NEAR(sum, ball(r), 1e-12 * ball(r));
        // The point count: the centres of sub-cells of 1/50 of a cell (so the cell faces fall
        // between points) inside the sphere.
        const double h = 1.0 / 50.0;
        std::map<std::size_t, double> count;
        const auto first = [&](int a) {
            return static_cast<int>(std::floor((p[a] - r + 4.0) / h));
        };
        const auto last = [&](int a) { return static_cast<int>(std::ceil((p[a] + r + 4.0) / h)); };
        for (int i = first(0); i < last(0); ++i) {
            const double x = -4.0 + (i + 0.5) * h;
            for (int j = first(1); j < last(1); ++j) {
                const double y = -4.0 + (j + 0.5) * h;
                for (int k = first(2); k < last(2); ++k) {
                    const double z = -4.0 + (k + 0.5) * h;
                    const double dx = x - p[0], dy = y - p[1], dz = z - p[2];
                    if (dx * dx + dy * dy + dz * dz >= r * r) continue;
                    const auto cell = [&](double q) {
                        return static_cast<std::size_t>(std::floor(q + 4.0));
                    };
                    count[g.index(cell(x), cell(y), cell(z))] += h * h * h;
                }
            }
        }
        for (const auto& [c, v] : v16) EXPECT_NEAR(count[c], v, 2e-4 * ball(r)) << n << " " << c;
    }
}

// A simple cubic lattice of spheres of spacing a (mm), its sites offset from the grid, filling
// a box larger than the grid; species by the parity of the site along x.
ParticleFrame lattice(double a, double d_even, double d_odd, std::array<double, 3> offset,
                      int sites, bool velocities) {
    ParticleFrame f;
    for (int i = -sites; i < sites; ++i) {
        for (int j = -sites; j < sites; ++j) {
            for (int k = -sites; k < sites; ++k) {
                f.x.push_back(offset[0] + i * a);
                f.y.push_back(offset[1] + j * a);
                f.z.push_back(offset[2] + k * a);
                const bool odd = (i % 2 + 2) % 2 == 1;
                f.diameter.push_back(odd ? d_odd : d_even);
                f.species.push_back(odd ? 1 : 0);
                if (velocities) {
                    f.vx.push_back(1.0);
                    f.vy.push_back(odd ? -2.0 : 2.0);
                    f.vz.push_back(0.5);
                }
            }
        }
    }
    return f;
}

TEST(FieldsSnapshot, LatticeVolumeFractions) {
    // Cells of two lattice periods (4 mm) hold 4 spheres of each species whatever the offset:
    // solid fraction 4 (V_S + V_L) / 64, phi_S = d_S^3 / (d_S^3 + d_L^3).
    const double a = 2.0, ds = 1.0, dl = 1.6;
    const Grid g = grid(4.0, {4, 4, 4}, {-8.0, -8.0, -8.0});
    const ParticleFrame f = lattice(a, ds, dl, {0.37, 0.81, -0.23}, 6, true);
    CellSums s(g, WeightKind::solid_volume, {"small", "large"}, {});
    add_snapshot(s, f);
    add_snapshot(s, f);  // two frames
    const FieldSet fs = derive_fields(s);
    const std::vector<double> solid = solid_fraction(s, 2);
    const double vs = ball(ds / 2.0), vl = ball(dl / 2.0);
    for (std::size_t c = 0; c < g.cells(); ++c) {
        EXPECT_NEAR(s.species[0].weight[c] / 2.0, 4.0 * vs, 1e-8 * vs) << c;
        EXPECT_NEAR(s.species[1].weight[c] / 2.0, 4.0 * vl, 1e-8 * vl) << c;
        EXPECT_NEAR(solid[c], 4.0 * (vs + vl) / 64.0, 1e-10) << c;
        EXPECT_NEAR(fs.phi_small[c], ds * ds * ds / (ds * ds * ds + dl * dl * dl), 1e-10) << c;
        // Velocities: the volume-weighted mean.
        EXPECT_NEAR(fs.velocity[3 * c], 1.0, 1e-12);
        EXPECT_NEAR(fs.velocity[3 * c + 1], 2.0 * (vs - vl) / (vs + vl), 1e-9);
        EXPECT_NEAR(fs.speed[c], std::sqrt(1.0 + 4.0 + 0.25), 1e-12);
    }
    // Everything counted: inside plus outside is every sphere of both frames.
    const double n = static_cast<double>(f.size()) / 2.0;
    EXPECT_NEAR(s.species[0].weight_total, 2.0 * n * vs, 1e-9 * n * vs);
    double inside = 0.0;
    for (double w : s.species[1].weight) inside += w;
    EXPECT_NEAR(inside + s.species[1].weight_outside, 2.0 * n * vl, 1e-9 * n * vl);
    EXPECT_TRUE(s.has_velocity);
    // Cells of one period (2 mm) and one species: one sphere's volume each.
    const Grid g2 = grid(2.0, {6, 5, 4}, {-6.0, -5.0, -4.0});
    CellSums s2(g2, WeightKind::solid_volume, {"all"}, {});
    ParticleFrame one = lattice(a, 1.9, 1.9, {0.1, 0.95, 1.0}, 6, false);
    one.species.assign(one.size(), 0);
    add_snapshot(s2, one);
    for (std::size_t c = 0; c < g2.cells(); ++c) {
        EXPECT_NEAR(s2.species[0].weight[c], ball(0.95), 1e-9 * ball(0.95)) << c;
    }
    EXPECT_FALSE(s2.has_velocity);
    EXPECT_TRUE(std::isnan(derive_fields(s2).speed[0]));
}

TEST(FieldsSnapshot, SameForAnyThreadCount) {
    const Grid g = grid(1.5, {10, 10, 10}, {-7.5, -7.5, -7.5});
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-9.0, 9.0), d(0.5, 4.0);
    ParticleFrame f;
    for (int n = 0; n < 5000; ++n) {
        f.x.push_back(u(rng));
        f.y.push_back(u(rng));
        f.z.push_back(u(rng));
        f.diameter.push_back(d(rng));
        f.species.push_back(static_cast<std::size_t>(n % 2));
    }
    CellSums first;
    for (int threads : {1, 2, 3}) {
        CellSums s(g, WeightKind::solid_volume, {"a", "b"}, {});
        add_snapshot(s, f, {.threads = threads});
        if (threads == 1) {
            first = s;
            continue;
        }
        for (std::size_t k = 0; k < 2; ++k) {
            const auto& w = s.species[k].weight;
            EXPECT_EQ(std::memcmp(w.data(), first.species[k].weight.data(), w.size() * 8), 0);
            EXPECT_EQ(s.species[k].samples, first.species[k].samples);
            EXPECT_EQ(s.species[k].weight_outside, first.species[k].weight_outside);
        }
    }
}

TEST(FieldsSnapshot, BadFramesAreRefused) {
    const Grid g = grid(1.0, {2, 2, 2});
    CellSums s(g, WeightKind::solid_volume, {"a", "b"}, {});
    ParticleFrame f = lattice(1.0, 0.5, 0.5, {0.0, 0.0, 0.0}, 1, true);
    auto refused = [&](const ParticleFrame& bad) {
        try {
            add_snapshot(s, bad);
        } catch (const peptkit::core::ParameterError& e) {
            EXPECT_EQ(s.species[0].weight_total, 0.0);
            return std::string(e.what());
        }
        return std::string();
    };
    ParticleFrame b = f;
    b.diameter[3] = 0.0;
    EXPECT_THAT(refused(b), HasSubstr("particle 3: the diameter must be a positive number of mm"));
    b = f;
    b.y[2] = NAN;
    EXPECT_THAT(refused(b), HasSubstr("particle 2: a position that is not finite"));
    b = f;
    b.species[5] = 2;
    EXPECT_THAT(refused(b), HasSubstr("particle 5: species 2, but there are only 2 species"));
    b = f;
    b.vz.pop_back();
    EXPECT_THAT(refused(b), HasSubstr("8 particles but 8, 8, 7 vx, vy, vz"));
    b = f;
    b.diameter.pop_back();
    EXPECT_THAT(refused(b), HasSubstr("8 x but 8 y, 8 z, 7 diameters"));
    EXPECT_THROW(add_snapshot(s, f, {.quadrature_nodes = 0}), peptkit::core::ParameterError);
    EXPECT_THROW(add_snapshot(s, f, {.quadrature_nodes = 17}), peptkit::core::ParameterError);
    CellSums tracer(g, WeightKind::tracer_time, {"a", "b"}, {});
    EXPECT_THROW(add_snapshot(tracer, f), peptkit::core::ParameterError);
    EXPECT_THROW(solid_fraction(tracer, 1), peptkit::core::ParameterError);
    EXPECT_THROW(solid_fraction(s, 0), peptkit::core::ParameterError);
}

}  // namespace

namespace {

// A source's frame is reused from frame to frame: clear() leaves nothing of the last one, and
// a frame has velocities exactly when its velocity columns are filled.
TEST(ParticleFrame, ClearEmptiesEveryColumnAndTheTime) {
    ParticleFrame f;
    f.t = 12.5;
    f.x = f.y = f.z = {1.0, 2.0};
    f.diameter = {3.0, 3.0};
    f.species = {0, 1};
    EXPECT_FALSE(f.has_velocity());
    f.vx = f.vy = f.vz = {0.5, 0.5};
    EXPECT_TRUE(f.has_velocity());
    EXPECT_EQ(f.size(), 2u);
    f.clear();
    EXPECT_EQ(f.t, 0.0);
    EXPECT_EQ(f.size(), 0u);
    EXPECT_TRUE(f.y.empty() && f.z.empty() && f.diameter.empty() && f.species.empty());
    EXPECT_FALSE(f.has_velocity());
    EXPECT_TRUE(f.vy.empty() && f.vz.empty());
}

}  // namespace
