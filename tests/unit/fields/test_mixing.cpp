// Mixing indices (mixing.hpp): the Lacey index near 1 for a random mixture and 0 for full
// segregation, the intensity of segregation 1/n and 1, the volume shares of tracer sums, the
// axial centres of mass, and the errors.
#include "peptkit/fields/mixing.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "peptkit/core/error.hpp"

using namespace peptkit::fields;

namespace {

Grid cube(std::size_t n) {
    Grid g;
    g.origin = {0.0, 0.0, 0.0};
    g.spacing = {2.0, 2.0, 2.0};
    g.shape = {n, n, n};
    return g;
}

// Cells of n particles of volume v each, small with probability p (Bernoulli draws from a
// fixed stream), or, segregated, small exactly in the cells with k < nz * p.
CellSums bed(std::size_t side, int n, double p, bool segregated) {
    const Grid g = cube(side);
    CellSums s(g, WeightKind::solid_volume, {"small", "large"}, {});
    std::mt19937_64 rng(42);
    const double v = 0.5;
    for (std::size_t c = 0; c < g.cells(); ++c) {
        int small = 0;
        if (segregated) {
            small = static_cast<double>(c % side) < static_cast<double>(side) * p ? n : 0;
        } else {
            for (int q = 0; q < n; ++q) {
                const double u = static_cast<double>(rng() >> 11) * 0x1p-53;
                small += u < p ? 1 : 0;
            }
        }
        s.species[0].weight[c] = v * small;
        s.species[1].weight[c] = v * (n - small);
        s.species[0].samples[c] = static_cast<std::uint64_t>(small);
        s.species[1].samples[c] = static_cast<std::uint64_t>(n - small);
        s.species[0].weight_total += v * small;
        s.species[1].weight_total += v * (n - small);
    }
    return s;
}

TEST(FieldsMixing, RandomMixtureHasLaceyOne) {
    const CellSums s = bed(12, 50, 0.4, false);  // 1728 cells of 50 particles
    const MixingIndices m = mixing_indices(s, {.particles_per_sample = 50.0});
    EXPECT_EQ(m.cells_used, 1728u);
    EXPECT_NEAR(m.small_fraction, 0.4, 0.01);
    // s^2 of a binomial fraction is p (1 - p) / n, with a relative spread of sqrt(2 / cells).
    EXPECT_NEAR(m.lacey, 1.0, 0.01);
    EXPECT_NEAR(m.intensity, 1.0 / 50.0, 0.1 / 50.0);
    EXPECT_NEAR(m.random_variance, m.small_fraction * (1 - m.small_fraction) / 50.0, 1e-15);
}

TEST(FieldsMixing, SegregatedHasLaceyZero) {
    const CellSums s = bed(10, 50, 0.3, true);  // small in the 3 lowest layers of z
    const MixingIndices m = mixing_indices(s, {.particles_per_sample = 50.0});
    EXPECT_NEAR(m.small_fraction, 0.3, 1e-15);
    EXPECT_NEAR(m.lacey, 0.0, 1e-14);
    EXPECT_NEAR(m.intensity, 1.0, 1e-14);
    // Axial centres: small over the layers k = 0..2 (z 1, 3, 5), large over k = 3..9.
    ASSERT_EQ(m.axial_centre.size(), 2u);
    EXPECT_NEAR(m.axial_centre[0], 3.0, 1e-12);
    EXPECT_NEAR(m.axial_centre[1], 13.0, 1e-12);
}

TEST(FieldsMixing, TracerTimeWithVolumeShares) {
    // Both tracers spread evenly over every cell: x_c the same everywhere, s^2 = 0,
    // M = 1 / (1 - 1/n) (better than random), I = 0.
    const Grid g = cube(4);
    CellSums s(g, WeightKind::tracer_time, {"small", "large"}, {0.2, 0.8});
    for (std::size_t c = 0; c < g.cells(); ++c) {
        s.species[0].weight[c] = 2.0;
        s.species[1].weight[c] = 5.0;
        s.species[0].samples[c] = s.species[1].samples[c] = 3;
    }
    s.species[0].weight_total = 2.0 * 64 + 10.0;  // some of it outside
    s.species[1].weight_total = 5.0 * 64;
    const MixingIndices m = mixing_indices(s, {.particles_per_sample = 20.0});
    // O each species' occupancy of its own total time (the small one's partly outside).
    const double os = 2.0 / 138.0, ol = 5.0 / 320.0;
    EXPECT_NEAR(m.small_fraction, 0.2 * os / (0.2 * os + 0.8 * ol), 1e-15);
    EXPECT_NEAR(m.variance, 0.0, 1e-18);
    EXPECT_NEAR(m.intensity, 0.0, 1e-15);
    EXPECT_NEAR(m.lacey, 1.0 / (1.0 - 1.0 / 20.0), 1e-14);
    EXPECT_NEAR(m.axial_centre[0], 4.0, 1e-12);
    // Cells with too few crossings are left out.
    s.species[0].samples[5] = s.species[1].samples[5] = 0;
    EXPECT_EQ(mixing_indices(s, {.particles_per_sample = 20.0, .min_samples = 1}).cells_used, 63u);
}

TEST(FieldsMixing, WithoutParticlesPerSampleOrTwoSpecies) {
    const CellSums s = bed(4, 10, 0.5, true);
    const MixingIndices m = mixing_indices(s);
    EXPECT_TRUE(std::isnan(m.lacey));
    EXPECT_NEAR(m.intensity, 1.0, 1e-14);
    for (double n : {1.0, 0.5, -2.0, std::nan(""), HUGE_VAL}) {
        EXPECT_THAT([&] { mixing_indices(s, {.particles_per_sample = n}); },
                    ::testing::ThrowsMessage<peptkit::core::ParameterError>(::testing::HasSubstr(
                        "particles per sample of the Lacey index must be more than 1")));
    }
    CellSums one(cube(3), WeightKind::solid_volume, {"all"}, {});
    one.species[0].weight[one.grid.index(0, 0, 2)] = 1.0;
    const MixingIndices m1 = mixing_indices(one, {.particles_per_sample = 10.0});
    EXPECT_TRUE(std::isnan(m1.lacey));
    EXPECT_TRUE(std::isnan(m1.intensity));
    EXPECT_EQ(m1.axial_centre[0], 5.0);
}

}  // namespace

TEST(FieldsMixing, SnapshotsGiveTheirParticlesPerCell) {
    // Three frames of a 2 x 2 x 2 grid: four cells hold solid, 6 mm^3 a frame each (two
    // particles of 3 mm^3: 24 particles counted over the frames, 72 mm^3 in all), four are empty.
    Grid g = cube(2);
    CellSums s(g, WeightKind::solid_volume, {"small", "large"}, {});
    for (std::size_t c = 0; c < 4; ++c) {
        s.species[0].weight[c] = 3.0 * 6.0 / 2.0;  // half the solid small, half large
        s.species[1].weight[c] = 3.0 * 6.0 / 2.0;
    }
    EXPECT_DOUBLE_EQ(snapshot_particles_per_cell(s, 3, 72.0, 24.0), 2.0);
    // Particles half the volume: twice as many in the same solid.
    EXPECT_DOUBLE_EQ(snapshot_particles_per_cell(s, 3, 36.0, 24.0), 4.0);
    EXPECT_EQ(snapshot_particles_per_cell(s, 3, 72.0, 0.0), 0.0);
    EXPECT_EQ(snapshot_particles_per_cell(CellSums(g, WeightKind::solid_volume, {"a"}, {}), 3, 72.0,
                                          24.0),
              0.0);  // no cell with solid
}
