// The fields from the sums (derive_fields.hpp): phi_S of two synthetic species with known
// distributions (all small on one side, mixed on the other; NaN where neither was), the volume
// shares, the normalisation of the occupancies, the minimum-samples threshold, and sums
// without velocities.
#include "peptkit/fields/derive_fields.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/bin_paths.hpp"

using namespace peptkit::fields;

namespace {

// A tracer going back and forth along x between x0 and x1 (mm) at 0.5 mm/ms, `passes` times,
// sampled every 1 ms, on the axis y = z = 0.
TracerPath shuttle(std::size_t species, double x0, double x1, int passes) {
    TracerPath p;
    p.species = species;
    const int steps = static_cast<int>(std::lround((x1 - x0) / 0.5));
    double t = 0.0;
    for (int n = 0; n < passes; ++n) {
        for (int i = 0; i < steps; ++i) {
            const double x = n % 2 == 0 ? x0 + 0.5 * i : x1 - 0.5 * i;
            p.t.push_back(t);
            p.x.push_back(x);
            p.y.push_back(0.0);
            p.z.push_back(0.0);
            t += 1.0;
        }
    }
    p.t.push_back(t);
    p.x.push_back(passes % 2 == 0 ? x0 : x1);
    p.y.push_back(0.0);
    p.z.push_back(0.0);
    return p;
}

Grid line_grid() {
    // x in [-20, 24]: 22 cells of 2 mm; one cell across y and z.
    Grid g;
    g.origin = {-20.0, -1.0, -1.0};
    g.spacing = {2.0, 2.0, 2.0};
    g.shape = {22, 1, 1};
    return g;
}

TEST(FieldsDerive, PhiSmallOfKnownDistributions) {
    // Small particles everywhere in [-20, 20], large ones only in [0, 20]: phi_S = 1 on the
    // left; on the right O_S = 2/40, O_L = 2/20 per cell, phi_S = a_S / (a_S + 2 a_L).
    const std::vector<TracerPath> paths{shuttle(0, -20.0, 20.0, 6), shuttle(1, 0.0, 20.0, 10)};
    const Grid g = line_grid();
    for (const auto& [shares, right] : std::vector<std::pair<std::vector<double>, double>>{
             {{}, 1.0 / 3.0}, {{0.75, 0.25}, 0.6}}) {
        const CellSums s = bin_paths(g, {"small", "large"}, shares, paths);
        const FieldSet f = derive_fields(s);
        ASSERT_EQ(f.phi_small.size(), g.cells());
        for (std::size_t i = 0; i < 22; ++i) {
            if (i < 10) {
                EXPECT_DOUBLE_EQ(f.phi_small[i], 1.0) << i;
                EXPECT_DOUBLE_EQ(f.species_occupancy[0][i], 1.0 / 20.0) << i;
                EXPECT_EQ(f.species_occupancy[1][i], 0.0) << i;
            } else if (i < 20) {
                EXPECT_NEAR(f.phi_small[i], right, 1e-14) << i;
                EXPECT_NEAR(f.species_occupancy[1][i], 1.0 / 10.0, 1e-15) << i;
            } else {
                EXPECT_TRUE(std::isnan(f.phi_small[i])) << i;  // neither was seen
                EXPECT_TRUE(std::isnan(f.speed[i])) << i;
                EXPECT_EQ(f.occupancy[i], 0.0);
            }
        }
        // The occupancy of both: the time in the cell over the time of both tracers.
        const double ts = 6 * 80.0, tl = 10 * 40.0;
        EXPECT_NEAR(f.occupancy[3], (ts / 20.0) / (ts + tl), 1e-15);
        EXPECT_NEAR(f.occupancy[13], (ts / 20.0 + tl / 10.0) / (ts + tl), 1e-15);
        EXPECT_EQ(f.outside_fraction, 0.0);
        // Back and forth at 0.5 mm/ms: mean velocity 0, mean speed 0.5 mm/ms.
        EXPECT_NEAR(f.speed[5], 0.5, 1e-14);
        EXPECT_NEAR(f.velocity[3 * 5], 0.0, 1e-14);
        EXPECT_NEAR(f.speed[15], 0.5, 1e-14);
    }
}

TEST(FieldsDerive, MinimumSamples) {
    const Grid g = line_grid();
    const std::vector<TracerPath> paths{shuttle(0, -20.0, 20.0, 3)};
    const CellSums s = bin_paths(g, {"tracer"}, {}, paths);
    // Each cell is crossed by 4 segments a pass (2 mm at 0.5 mm per segment).
    EXPECT_EQ(s.species[0].samples[4], 12u);
    const FieldSet some = derive_fields(s, {.min_samples = 12});
    EXPECT_NEAR(some.speed[4], 0.5, 1e-14);
    const FieldSet none = derive_fields(s, {.min_samples = 13});
    EXPECT_TRUE(std::isnan(none.speed[4]));
    EXPECT_TRUE(std::isnan(none.velocity[3 * 4 + 1]));
    EXPECT_EQ(none.occupancy[4], some.occupancy[4]);
    EXPECT_TRUE(none.phi_small.empty());  // one species
}

TEST(FieldsDerive, SolidVolumeAndNoVelocities) {
    Grid g;
    g.origin = {0.0, 0.0, 0.0};
    g.spacing = {1.0, 1.0, 1.0};
    g.shape = {3, 1, 1};
    CellSums s(g, WeightKind::solid_volume, {"small", "large"}, {0.9, 0.1});
    // Cell 0: small only; cell 1: 1 of small, 3 of large; cell 2: nothing. 2 outside.
    s.species[0].weight = {2.0, 1.0, 0.0};
    s.species[1].weight = {0.0, 3.0, 0.0};
    s.species[0].samples = {1, 1, 0};
    s.species[1].samples = {0, 2, 0};
    s.species[0].weight_total = 3.0;
    s.species[1].weight_total = 5.0;
    s.species[1].weight_outside = 2.0;
    s.has_velocity = false;
    const FieldSet f = derive_fields(s);
    // For solid volume phi_S is the ratio of the volumes (the shares do not enter).
    EXPECT_EQ(f.phi_small[0], 1.0);
    EXPECT_EQ(f.phi_small[1], 0.25);
    EXPECT_TRUE(std::isnan(f.phi_small[2]));
    EXPECT_EQ(f.occupancy[1], 0.5);
    EXPECT_EQ(f.outside_fraction, 0.25);
    for (double v : f.speed) EXPECT_TRUE(std::isnan(v));
    for (double v : f.velocity) EXPECT_TRUE(std::isnan(v));
    s.species[0].weight_total = s.species[1].weight_total = 0.0;
    EXPECT_THROW(derive_fields(s), peptkit::core::ParameterError);
}

}  // namespace
