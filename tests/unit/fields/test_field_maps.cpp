// Every map of a fields file from one set of cell sums (field_maps.hpp), against the 3D field
// it comes from: the three projections and three profiles lie on the 3D grid collapsed along the
// summed axes; their occupancy in a cell is the sum of the 3D occupancies along those axes
// (occupancy adds up), per species too; and their phi_S is made from the summed species
// occupancies, not averaged from the 3D cells' phi_S (which would weight an empty corner like a
// full one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "peptkit/fields/bin_paths.hpp"
#include "peptkit/fields/field_maps.hpp"
#include "peptkit/fields/fields_file.hpp"

using namespace peptkit::fields;

namespace {

// Two species of tracer, each a random walk, the small one drifting up in z.
CellSums two_walks() {
    Grid g;
    g.origin = {-5.0, -4.0, 2.0};
    g.spacing = {1.0, 1.0, 1.0};
    g.shape = {6, 5, 4};
    std::mt19937_64 rng(11);
    std::normal_distribution<double> step(0.0, 0.6);
    std::vector<TracerPath> paths(2);
    for (std::size_t k = 0; k < 2; ++k) {
        TracerPath& p = paths[k];
        p.species = k;
        double x = -2.0, y = -1.5, z = 4.0;
        for (int i = 0; i < 5000; ++i) {
            p.t.push_back(i);
            p.x.push_back(x);
            p.y.push_back(y);
            p.z.push_back(z);
            x = std::clamp(x + step(rng), -6.0, 2.0);
            y = std::clamp(y + step(rng), -5.0, 2.0);
            z = std::clamp(z + step(rng) + (k == 0 ? 0.03 : -0.03), 1.0, 7.0);
        }
    }
    return bin_paths(g, {"small", "large"}, {0.4, 0.6}, paths);
}

}  // namespace

TEST(FieldsFieldMaps, ProjectionsAndProfilesAreTheSumsOfThe3dOccupancy) {
    const CellSums sums = two_walks();
    const FieldsFile f = field_maps(sums);
    const Grid& g = f.fields.grid;
    ASSERT_EQ(f.projections.size(), 3u);
    ASSERT_EQ(f.profiles.size(), 3u);
    const struct {
        const FieldSet* map;
        std::array<bool, 3> summed;
    } maps[] = {{&f.projections.at("xy"), {false, false, true}},
                {&f.projections.at("zy"), {true, false, false}},
                {&f.projections.at("xz"), {false, true, false}},
                {&f.profiles.at("x"), {false, true, true}},
                {&f.profiles.at("y"), {true, false, true}},
                {&f.profiles.at("z"), {true, true, false}}};
    for (const auto& m : maps) {
        const Grid& p = m.map->grid;
        for (int a = 0; a < 3; ++a) EXPECT_EQ(p.shape[a], m.summed[a] ? 1u : g.shape[a]);
        std::vector<double> total(p.cells(), 0.0), small(p.cells(), 0.0), large(p.cells(), 0.0);
        for (std::size_t i = 0; i < g.shape[0]; ++i) {
            for (std::size_t j = 0; j < g.shape[1]; ++j) {
                for (std::size_t k = 0; k < g.shape[2]; ++k) {
                    const std::size_t c = g.index(i, j, k);
                    const std::size_t q =
                        p.index(m.summed[0] ? 0 : i, m.summed[1] ? 0 : j, m.summed[2] ? 0 : k);
                    total[q] += f.fields.occupancy[c];
                    small[q] += f.fields.species_occupancy[0][c];
                    large[q] += f.fields.species_occupancy[1][c];
                }
            }
        }
        for (std::size_t q = 0; q < p.cells(); ++q) {
            EXPECT_NEAR(m.map->occupancy[q], total[q], 1e-12);
            EXPECT_NEAR(m.map->species_occupancy[0][q], small[q], 1e-12);
            if (small[q] + large[q] > 0.0) {
                const double phi = 0.4 * small[q] / (0.4 * small[q] + 0.6 * large[q]);
                EXPECT_NEAR(m.map->phi_small[q], phi, 1e-12);
            } else {
                EXPECT_TRUE(std::isnan(m.map->phi_small[q]));
            }
        }
    }
}
