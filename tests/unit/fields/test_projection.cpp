// Projections and profiles (projection.hpp): the summed sums equal the sums of the 3D cells
// along the axes, the grids they lie on, and the fields derived from them equal the totals of
// the 3D field (occupancy), the weighted means (velocity) and phi_S from the summed
// occupancies, not averages of ratios.
#include "peptkit/fields/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/bin_paths.hpp"
#include "peptkit/fields/derive_fields.hpp"

using namespace peptkit::fields;

namespace {

CellSums random_sums() {
    Grid g;
    g.origin = {-5.0, -4.0, 2.0};
    g.spacing = {1.0, 1.0, 1.0};
    g.shape = {10, 8, 6};
    std::mt19937_64 rng(3);
    std::normal_distribution<double> step(0.0, 0.6);
    std::vector<TracerPath> paths(2);
    for (std::size_t k = 0; k < 2; ++k) {
        TracerPath& p = paths[k];
        p.species = k;
        double x = 0.0, y = 0.0, z = 5.0;
        for (int i = 0; i < 20000; ++i) {
            p.t.push_back(i);
            p.x.push_back(x);
            p.y.push_back(y);
            p.z.push_back(z);
            x = std::clamp(x + step(rng), -6.0, 6.0);
            y = std::clamp(y + step(rng), -5.0, 5.0);
            z = std::clamp(z + step(rng) + (k == 0 ? 0.05 : -0.05), 1.0, 9.0);
        }
    }
    return bin_paths(g, {"small", "large"}, {0.3, 0.7}, paths);
}

TEST(FieldsProjection, SumsAlongAxes) {
    const CellSums s = random_sums();
    const Grid& g = s.grid;
    for (int mask = 1; mask < 8; ++mask) {
        const std::array<bool, 3> along{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
        const CellSums p = sum_along(s, along);
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(p.grid.shape[a], along[a] ? 1u : g.shape[a]);
            EXPECT_EQ(p.grid.origin[a], g.origin[a]);
            EXPECT_DOUBLE_EQ(p.grid.bounds().hi[a], g.bounds().hi[a]);
        }
        for (std::size_t k = 0; k < 2; ++k) {
            const SpeciesSums& in = s.species[k];
            const SpeciesSums& out = p.species[k];
            EXPECT_EQ(out.weight_total, in.weight_total);
            EXPECT_EQ(out.weight_outside, in.weight_outside);
            // Brute force: every 3D cell into the 2D/1D cell it projects to.
            std::vector<double> w(p.grid.cells(), 0.0), vy(p.grid.cells(), 0.0);
            std::vector<std::uint64_t> n(p.grid.cells(), 0);
            for (std::size_t i = 0; i < g.shape[0]; ++i) {
                for (std::size_t j = 0; j < g.shape[1]; ++j) {
                    for (std::size_t l = 0; l < g.shape[2]; ++l) {
                        const std::size_t c = g.index(i, j, l);
                        const std::size_t d =
                            p.grid.index(along[0] ? 0 : i, along[1] ? 0 : j, along[2] ? 0 : l);
                        w[d] += in.weight[c];
                        vy[d] += in.velocity_sum[3 * c + 1];
                        n[d] += in.samples[c];
                    }
                }
            }
            for (std::size_t d = 0; d < p.grid.cells(); ++d) {
                EXPECT_NEAR(out.weight[d], w[d], 1e-12 * in.weight_total);
                EXPECT_NEAR(out.velocity_sum[3 * d + 1], vy[d], 1e-12 * in.weight_total);
                EXPECT_EQ(out.samples[d], n[d]);
            }
        }
    }
}

TEST(FieldsProjection, FieldsFromTheTotals) {
    const CellSums s = random_sums();
    const FieldSet f3 = derive_fields(s);
    const Grid& g = s.grid;
    for (Plane plane : planes) {
        const int axis = summed_axis(plane);
        const CellSums ps = project(s, plane);
        const FieldSet f2 = derive_fields(ps);
        EXPECT_EQ(f2.outside_fraction, f3.outside_fraction);
        double total = 0.0;
        for (std::size_t d = 0; d < ps.grid.cells(); ++d) {
            // The column's cells: d's indices with the summed axis running.
            std::size_t ijk[3] = {d / (ps.grid.shape[1] * ps.grid.shape[2]),
                                  (d / ps.grid.shape[2]) % ps.grid.shape[1], d % ps.grid.shape[2]};
            double occ = 0.0, os = 0.0, ol = 0.0, w = 0.0, wvx = 0.0;
            for (std::size_t m = 0; m < g.shape[axis]; ++m) {
                ijk[axis] = m;
                const std::size_t c = g.index(ijk[0], ijk[1], ijk[2]);
                occ += f3.occupancy[c];
                os += f3.species_occupancy[0][c];
                ol += f3.species_occupancy[1][c];
                for (std::size_t k = 0; k < 2; ++k) {
                    w += s.species[k].weight[c];
                    wvx += s.species[k].velocity_sum[3 * c];
                }
            }
            total += f2.occupancy[d];
            EXPECT_NEAR(f2.occupancy[d], occ, 1e-14) << plane_name(plane) << " " << d;
            EXPECT_NEAR(f2.species_occupancy[0][d], os, 1e-14);
            if (w > 0.0) {
                EXPECT_NEAR(f2.velocity[3 * d], wvx / w, 1e-12);
                EXPECT_NEAR(f2.phi_small[d], 0.3 * os / (0.3 * os + 0.7 * ol), 1e-12);
            } else {
                EXPECT_TRUE(std::isnan(f2.phi_small[d]));
            }
        }
        EXPECT_NEAR(total + f2.outside_fraction, 1.0, 1e-12);
    }
    EXPECT_EQ(plane_name(Plane::zy), "zy");
    EXPECT_EQ(project(s, Plane::zy).grid.shape[0], 1u);
    EXPECT_EQ(project(s, Plane::xz).grid.shape[1], 1u);
    EXPECT_EQ(project(s, Plane::xy).grid.shape[2], 1u);
}

TEST(FieldsProjection, AxialProfileOfPhi) {
    // Small drifts up in z, large down: the axial profile of phi_S falls from the top to the
    // bottom, and its total is the sum of the 3D sums over each plane of constant z.
    const CellSums s = random_sums();
    const CellSums pz = profile(s, 2);
    EXPECT_EQ(pz.grid.shape[0], 1u);
    EXPECT_EQ(pz.grid.shape[1], 1u);
    EXPECT_EQ(pz.grid.shape[2], s.grid.shape[2]);
    const FieldSet f = derive_fields(pz);
    ASSERT_EQ(f.phi_small.size(), 6u);
    EXPECT_GT(f.phi_small[5], f.phi_small[0]);
    EXPECT_THROW(profile(s, 3), peptkit::core::ParameterError);
}

}  // namespace
