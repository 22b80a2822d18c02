// The filling of a drum (bed_filling.hpp): every particle inside and apart, the species counts
// as asked, and the tracers a seeded sample of each species, anywhere in the bed (not where the
// lattice begins).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "peptkit/sim/bed_filling.hpp"
#include "peptkit/sim/scenario.hpp"

namespace sim = peptkit::sim;

namespace {

// A 40 x 40 x 40 mm box of 2 mm and 3 mm beads: 300 and 100 of them, 3 and 2 tracers.
sim::BedFilling fill(std::uint64_t seed) {
    sim::Scenario s;
    s.particles.species = {{"small", 0.002, 0.0, 0.5, 3, std::nullopt},
                           {"large", 0.003, 0.0, 0.5, 2, std::nullopt}};
    s.run.seed = seed;
    const sim::Vec3 lo(-0.02, -0.02, 0.0), hi(0.02, 0.02, 0.04);
    auto fits = [&](const sim::Vec3& c, double r) {
        for (int a = 0; a < 3; ++a)
            if (c[a] - r <= lo[a] || c[a] + r >= hi[a]) return false;
        return true;
    };
    return sim::fill_bed(s, {300, 100}, lo, hi, 0.0, fits);
}

}  // namespace

TEST(SimBedFilling, TracersAreDistinctMembersOfTheirSpecies) {
    const sim::BedFilling bed = fill(1);
    ASSERT_EQ(bed.tracers.size(), 5u);
    std::set<std::int64_t> seen(bed.tracers.begin(), bed.tracers.end());
    EXPECT_EQ(seen.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k)
        EXPECT_EQ(bed.particles.species[static_cast<std::size_t>(bed.tracers[k])], k < 3 ? 0 : 1)
            << "tracer " << k;
    EXPECT_TRUE(std::is_sorted(bed.tracers.begin(), bed.tracers.begin() + 3));
    EXPECT_TRUE(std::is_sorted(bed.tracers.begin() + 3, bed.tracers.end()));
    // The same seed, the same tracers.
    EXPECT_EQ(fill(1).tracers, bed.tracers);
}

TEST(SimBedFilling, TracersStartAnywhereInTheBedNotAtOneEnd) {
    // The lattice numbers its sites z first: the first particles of a species sit at the
    // lowest z. Over 20 seeds the tracers' heights must spread over the bed, their mean near its
    // middle.
    double sum = 0.0, lo = 1.0, hi = -1.0, bed_lo = 1.0, bed_hi = -1.0;
    int n = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const sim::BedFilling bed = fill(seed);
        for (Eigen::Index i = 0; i < bed.particles.position.cols(); ++i) {
            bed_lo = std::min(bed_lo, bed.particles.position(2, i));
            bed_hi = std::max(bed_hi, bed.particles.position(2, i));
        }
        for (std::int64_t t : bed.tracers) {
            const double z = bed.particles.position(2, static_cast<Eigen::Index>(t));
            sum += z;
            lo = std::min(lo, z);
            hi = std::max(hi, z);
            ++n;
        }
    }
    const double height = bed_hi - bed_lo, mean = sum / n;
    EXPECT_GT(hi - lo, 0.6 * height) << "tracers from " << lo << " to " << hi << " m";
    EXPECT_NEAR(mean, 0.5 * (bed_lo + bed_hi), 0.2 * height);
}
