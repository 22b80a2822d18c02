// The exact voxel traversal (traversal.hpp): against brute-force fine sampling of random
// segments (inside, partly and wholly outside the grid), conservation of the length, and the
// cases with one answer by convention: segments in cell faces, through edges and corners,
// zero-length segments, points on the box's faces.
#include "peptkit/fields/traversal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "peptkit/fields/grid.hpp"

using namespace peptkit::fields;

namespace {

using Pieces = std::map<std::size_t, double>;

struct Walked {
    Pieces pieces;
    double outside = 0.0;
    std::vector<std::size_t> order;
};

Walked walk(const Grid& g, const Point& a, const Point& b) {
    Walked w;
    w.outside = traverse_segment(g, a, b, [&](std::size_t c, double f) {
        EXPECT_GT(f, 0.0);
        EXPECT_EQ(w.pieces.count(c), 0u) << "cell " << c << " visited twice";
        w.pieces[c] = f;
        w.order.push_back(c);
    });
    return w;
}

// Brute force: the segment cut into m equal pieces, each given to the cell of its midpoint.
Walked sample(const Grid& g, const Point& a, const Point& b, int m) {
    Walked w;
    const Bounds box = g.bounds();
    for (int s = 0; s < m; ++s) {
        const double t = (s + 0.5) / m;
        std::size_t idx[3];
        bool in = true;
        for (int k = 0; k < 3; ++k) {
            const double x = a[k] + t * (b[k] - a[k]);
            if (x < box.lo[k] || x > box.hi[k]) {
                in = false;
                break;
            }
            const double u = std::floor((x - g.origin[k]) / g.spacing[k]);
            idx[k] = static_cast<std::size_t>(std::min(u, static_cast<double>(g.shape[k] - 1)));
        }
        if (in) {
            w.pieces[g.index(idx[0], idx[1], idx[2])] += 1.0 / m;
        } else {
            w.outside += 1.0 / m;
        }
    }
    return w;
}

Grid test_grid() {
    Grid g;
    g.origin = {-10.0, -6.0, 1.0};
    g.spacing = {2.0, 1.5, 2.5};
    g.shape = {10, 8, 4};
    return g;
}

TEST(FieldsTraversal, MatchesFineSamplingOfRandomSegments) {
    const Grid g = test_grid();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(-14.0, 14.0), uy(-9.0, 9.0), uz(-2.0, 14.0);
    std::uniform_real_distribution<double> len(0.0, 1.0);
    constexpr int walk_samples = 200000;
    for (int n = 0; n < 300; ++n) {
        const Point a{ux(rng), uy(rng), uz(rng)};
        Point b;
        // Short segments (as between PEPT locations), and long ones across the grid.
        const double s = n % 3 == 0 ? 20.0 : 3.0 * len(rng);
        for (int k = 0; k < 3; ++k) b[k] = a[k] + s * (2.0 * len(rng) - 1.0);
        const Walked w = walk(g, a, b);
        const Walked ref = sample(g, a, b, walk_samples);
        double sum = w.outside;
        for (const auto& [c, f] : w.pieces) sum += f;
        EXPECT_NEAR(sum, 1.0, 1e-13) << n;
        EXPECT_NEAR(w.outside, ref.outside, 4.0 / walk_samples) << n;
        // Every cell of the sampling is found, with its share, and no other cell
        // (a cell the samples miss holds less than two samples' length).
        for (const auto& [c, f] : ref.pieces) {
            ASSERT_EQ(w.pieces.count(c), 1u) << n << " cell " << c;
            EXPECT_NEAR(w.pieces.at(c), f, 4.0 / walk_samples) << n << " cell " << c;
        }
        for (const auto& [c, f] : w.pieces) {
            if (ref.pieces.count(c) == 0) {
                EXPECT_LT(f, 2.0 / walk_samples) << n << " cell " << c;
            }
        }
    }
}

TEST(FieldsTraversal, VisitsInOrderFromTheStart) {
    const Grid g = test_grid();
    // Along x at the centre of row (j, k) = (3, 1): cells i = 9, 8, ..., 0 in turn, 1/10 each.
    const double y = -6.0 + 3.5 * 1.5, z = 1.0 + 1.5 * 2.5;
    const Walked w = walk(g, {10.0, y, z}, {-10.0, y, z});
    ASSERT_EQ(w.order.size(), 10u);
    for (std::size_t n = 0; n < 10; ++n) {
        EXPECT_EQ(w.order[n], g.index(9 - n, 3, 1));
        EXPECT_NEAR(w.pieces.at(w.order[n]), 0.1, 1e-15);
    }
    EXPECT_EQ(w.outside, 0.0);
}

TEST(FieldsTraversal, SegmentsInFacesGoToTheCellAbove) {
    const Grid g = test_grid();
    // In the face y = -3 (between rows j = 1 and 2) and z = 3.5 (between k = 0 and 1): the edge
    // of four cells; the segment goes wholly to (i, 2, 1).
    const Walked w = walk(g, {-9.0, -3.0, 3.5}, {-5.0, -3.0, 3.5});
    ASSERT_EQ(w.pieces.size(), 3u);
    EXPECT_NEAR(w.pieces.at(g.index(0, 2, 1)), 0.25, 1e-15);
    EXPECT_NEAR(w.pieces.at(g.index(1, 2, 1)), 0.5, 1e-15);
    EXPECT_NEAR(w.pieces.at(g.index(2, 2, 1)), 0.25, 1e-15);
    // The same in reverse.
    const Walked r = walk(g, {-5.0, -3.0, 3.5}, {-9.0, -3.0, 3.5});
    EXPECT_EQ(r.pieces.size(), 3u);
    EXPECT_NEAR(r.pieces.at(g.index(1, 2, 1)), 0.5, 1e-15);
    // On the box's upper faces: the last cells.
    const Walked top = walk(g, {-9.5, 6.0, 11.0}, {-8.5, 6.0, 11.0});
    ASSERT_EQ(top.pieces.size(), 1u);
    EXPECT_NEAR(top.pieces.at(g.index(0, 7, 3)), 1.0, 1e-15);
    EXPECT_EQ(top.outside, 0.0);
}

TEST(FieldsTraversal, ThroughEdgesAndCorners) {
    Grid g;
    g.origin = {0.0, 0.0, 0.0};
    g.spacing = {1.0, 1.0, 1.0};
    g.shape = {4, 4, 4};
    // The main diagonal passes through the corners of cells (n, n, n) only.
    const Walked d = walk(g, {0.0, 0.0, 0.0}, {4.0, 4.0, 4.0});
    ASSERT_EQ(d.pieces.size(), 4u);
    for (std::size_t n = 0; n < 4; ++n) EXPECT_NEAR(d.pieces.at(g.index(n, n, n)), 0.25, 1e-15);
    // Backwards too (the corner points now belong to the cells the walk leaves).
    const Walked b = walk(g, {4.0, 4.0, 4.0}, {0.0, 0.0, 0.0});
    ASSERT_EQ(b.pieces.size(), 4u);
    for (std::size_t n = 0; n < 4; ++n) EXPECT_NEAR(b.pieces.at(g.index(n, n, n)), 0.25, 1e-15);
    // A diagonal of the face z = 0.5 through the edges x = y = 1, 2, 3.
    const Walked e = walk(g, {0.5, 0.5, 0.5}, {3.5, 3.5, 0.5});
    ASSERT_EQ(e.pieces.size(), 4u);
    EXPECT_NEAR(e.pieces.at(g.index(0, 0, 0)), 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(e.pieces.at(g.index(1, 1, 0)), 1.0 / 3.0, 1e-15);
}

TEST(FieldsTraversal, ZeroLengthSegments) {
    const Grid g = test_grid();
    const Walked in = walk(g, {0.3, 0.2, 5.0}, {0.3, 0.2, 5.0});
    ASSERT_EQ(in.pieces.size(), 1u);
    EXPECT_EQ(in.pieces.at(g.index(5, 4, 1)), 1.0);
    EXPECT_EQ(in.outside, 0.0);
    // On a face between cells: the upper one.
    const Walked face = walk(g, {0.0, 0.0, 6.0}, {0.0, 0.0, 6.0});
    ASSERT_EQ(face.pieces.size(), 1u);
    EXPECT_EQ(face.pieces.at(g.index(5, 4, 2)), 1.0);
    // Outside.
    const Walked out = walk(g, {0.3, 0.2, 50.0}, {0.3, 0.2, 50.0});
    EXPECT_TRUE(out.pieces.empty());
    EXPECT_EQ(out.outside, 1.0);
    // Shorter than can be resolved along one axis: treated as parallel to its faces.
    const Walked tiny = walk(g, {0.3, 0.2, 5.0}, {0.3 + 1e-310, 0.2, 5.5});
    ASSERT_EQ(tiny.pieces.size(), 1u);
    EXPECT_NEAR(tiny.pieces.at(g.index(5, 4, 1)), 1.0, 1e-15);
}

TEST(FieldsTraversal, OutsideAndPartlyOutside) {
    const Grid g = test_grid();  // x in [-10, 10]
    // Wholly outside, passing beside the box, touching a corner only, not finite.
    EXPECT_EQ(walk(g, {-20.0, 0.0, 5.0}, {-11.0, 0.0, 5.0}).outside, 1.0);
    EXPECT_EQ(walk(g, {-20.0, 7.0, 5.0}, {20.0, 7.0, 5.0}).outside, 1.0);
    const Walked corner = walk(g, {-11.0, -7.0, 5.0}, {-9.0, -5.0, 5.0});  // reaches in
    EXPECT_NEAR(corner.outside, 0.5, 1e-15);
    const Walked touch = walk(g, {-11.0, -5.0, 5.0}, {-9.0, -7.0, 5.0});  // touches (-10, -6)
    EXPECT_TRUE(touch.pieces.empty());
    EXPECT_EQ(touch.outside, 1.0);
    EXPECT_EQ(walk(g, {NAN, 0.0, 5.0}, {1.0, 0.0, 5.0}).outside, 1.0);
    // Half out on each side along x.
    const Walked through = walk(g, {-20.0, 0.1, 5.0}, {20.0, 0.1, 5.0});
    EXPECT_NEAR(through.outside, 0.5, 1e-15);
    EXPECT_EQ(through.pieces.size(), 10u);
    EXPECT_NEAR(GridTraversal(g).inside_fraction({-20.0, 0.1, 5.0}, {20.0, 0.1, 5.0}), 0.5, 1e-15);
}

TEST(FieldsTraversal, LongSegmentsDoNotDrift) {
    // 10^4 cells along x; the pieces add to the length and each is 1e-4 to rounding.
    Grid g;
    g.origin = {0.0, 0.0, 0.0};
    g.spacing = {0.1, 1.0, 1.0};
    g.shape = {10000, 1, 1};
    double sum = 0.0, worst = 0.0;
    std::size_t n = 0;
    const double outside =
        traverse_segment(g, {0.0, 0.3, 0.3}, {1000.0, 0.7, 0.6}, [&](std::size_t, double f) {
            sum += f;
            worst = std::max(worst, std::abs(f - 1e-4));
            ++n;
        });
    EXPECT_EQ(n, 10000u);
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_LT(worst, 1e-12);
    EXPECT_NEAR(outside, 0.0, 1e-15);
}

}  // namespace
