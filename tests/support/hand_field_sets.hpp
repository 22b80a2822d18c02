// Field sets made by hand for the tests of the fields file, the .xdmf and the comparison:
// every value a known function of the cell, or seeded random, with NaN where asked.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "peptkit/fields/field_set.hpp"

namespace peptkit::testing {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

inline fields::Grid grid_of(std::array<double, 3> origin, std::array<double, 3> spacing,
                            std::array<std::size_t, 3> shape) {
    fields::Grid g;
    g.origin = origin;
    g.spacing = spacing;
    g.shape = shape;
    return g;
}

// Seeded random fields over `grid`, with `species` species (phi_small when two), occupancy
// normalised to 1 - outside; velocity, speed and phi NaN in about one cell in five.
inline fields::FieldSet random_set(const fields::Grid& grid, std::size_t species, unsigned seed,
                                   double outside = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0), v(-2.0, 2.0);
    fields::FieldSet s;
    s.grid = grid;
    const std::size_t n = grid.cells();
    for (std::size_t p = 0; p < species; ++p) {
        s.species_names.push_back(p == 0 ? "small" : "large" + std::to_string(p));
        s.species_occupancy.emplace_back(n);
        for (double& o : s.species_occupancy.back()) o = u(rng);
    }
    s.occupancy.resize(n);
    double total = 0.0;
    for (double& o : s.occupancy) total += (o = u(rng));
    for (double& o : s.occupancy) o *= (1.0 - outside) / total;
    s.outside_fraction = outside;
    s.velocity.resize(3 * n);
    s.speed.resize(n);
    if (species == 2) s.phi_small.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
        const bool empty = u(rng) < 0.2;
        for (int k = 0; k < 3; ++k) s.velocity[3 * c + k] = empty ? nan : v(rng);
        s.speed[c] = empty ? nan : u(rng) * 3.0;
        if (species == 2) s.phi_small[c] = empty ? nan : u(rng);
    }
    return s;
}

// Bit for bit the same values (NaN equal to NaN).
inline bool same_bits(double a, double b) {
    std::uint64_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

inline void expect_same_values(const std::vector<double>& a, const std::vector<double>& b,
                               const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_TRUE(same_bits(a[i], b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
}

inline void expect_same_set(const fields::FieldSet& a, const fields::FieldSet& b,
                            const std::string& what) {
    EXPECT_EQ(a.grid, b.grid) << what;
    EXPECT_EQ(a.species_names, b.species_names) << what;
    EXPECT_TRUE(same_bits(a.outside_fraction, b.outside_fraction)) << what;
    expect_same_values(a.occupancy, b.occupancy, what + " occupancy");
    expect_same_values(a.velocity, b.velocity, what + " velocity");
    expect_same_values(a.speed, b.speed, what + " speed");
    expect_same_values(a.phi_small, b.phi_small, what + " phi_small");
    ASSERT_EQ(a.species_occupancy.size(), b.species_occupancy.size()) << what;
    for (std::size_t p = 0; p < a.species_occupancy.size(); ++p)
        expect_same_values(a.species_occupancy[p], b.species_occupancy[p],
                           what + " species " + std::to_string(p));
}

// A 3D grid collapsed to one cell along the axes not kept (a projection's or profile's grid).
inline fields::Grid collapsed(const fields::Grid& g, std::array<bool, 3> kept) {
    fields::Grid c = g;
    for (int a = 0; a < 3; ++a) {
        if (kept[a]) continue;
        c.spacing[a] = g.spacing[a] * static_cast<double>(g.shape[a]);
        c.shape[a] = 1;
    }
    return c;
}

}  // namespace peptkit::testing
