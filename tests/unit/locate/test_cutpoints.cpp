// PEPT-ML cutpoints: closed-form cases (lines crossing at a known point, skew lines at a known
// gap either side of max_distance, parallel lines, a LOR of zero length, the open box, times and
// their order), parameter checks, and exact identity (every double, both index columns and the
// order) of the pair-by-pair and the grid searches with a plain double loop written here from
// the definition, on random samples of several sizes and shapes: point sources with background
// between parallel screens (the ADAC Forte's z = 0 and 712 mm, x in [0, 600], y in [0, 500]),
// lines of isotropic direction through a small box, and lines between lattice points (exact
// crossings, parallel pairs, zero-length LORs, equal times).
#include "peptkit/locate/cutpoints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"

using peptkit::core::LorBlock;
using peptkit::core::ParameterError;
using peptkit::locate::CutoffBox;
using peptkit::locate::CutpointBlock;
using peptkit::locate::CutpointOptions;
using peptkit::locate::CutpointSearch;
using peptkit::locate::CutpointWorkspace;
using peptkit::locate::find_cutpoints;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// The plain reference: every pair i < j, the formulas of the definition in their written order,
// then a stable sort by time.

struct RefCut {
    double t, x, y, z;
    std::uint32_t i, j;
};

std::vector<RefCut> reference_cutpoints(const LorBlock& s, double max_distance,
                                        std::optional<CutoffBox> cutoffs) {
    std::vector<RefCut> out;
    const std::size_t n = s.size();
    if (n < 2) return out;
    CutoffBox box;
    if (cutoffs) {
        box = *cutoffs;
    } else {
        box.min = {s.x1[0], s.y1[0], s.z1[0]};
        box.max = box.min;
        for (std::size_t i = 0; i < n; ++i) {
            const std::array<double, 3> ends[2] = {{s.x1[i], s.y1[i], s.z1[i]},
                                                   {s.x2[i], s.y2[i], s.z2[i]}};
            for (const auto& e : ends) {
                for (int a = 0; a < 3; ++a) {
                    box.min[a] = std::min(box.min[a], e[a]);
                    box.max[a] = std::max(box.max[a], e[a]);
                }
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const double px = s.x1[i], py = s.y1[i], pz = s.z1[i];
            const double ux = s.x2[i] - s.x1[i], uy = s.y2[i] - s.y1[i], uz = s.z2[i] - s.z1[i];
            const double qx = s.x1[j], qy = s.y1[j], qz = s.z1[j];
            const double rx = s.x2[j] - s.x1[j], ry = s.y2[j] - s.y1[j], rz = s.z2[j] - s.z1[j];
            const double wx = qx - px, wy = qy - py, wz = qz - pz;  // Q - P
            const double a = ux * ux + uy * uy + uz * uz;
            const double b = ux * rx + uy * ry + uz * rz;
            const double c = rx * rx + ry * ry + rz * rz;
            const double d = ux * wx + uy * wy + uz * wz;
            const double e = wx * rx + wy * ry + wz * rz;
            const double D = b * b - a * c;
            if (D == 0.0) continue;
            const double s0 = (b * e - c * d) / D;
            const double t0 = (a * e - b * d) / D;
            const double Ax = px + s0 * ux, Ay = py + s0 * uy, Az = pz + s0 * uz;
            const double Cx = qx + t0 * rx, Cy = qy + t0 * ry, Cz = qz + t0 * rz;
            const double gx = Ax - Cx, gy = Ay - Cy, gz = Az - Cz;
            if (!(gx * gx + gy * gy + gz * gz < max_distance * max_distance)) continue;
            const double mx = (Ax + Cx) / 2, my = (Ay + Cy) / 2, mz = (Az + Cz) / 2;
            if (!(mx > box.min[0] && mx < box.max[0] && my > box.min[1] && my < box.max[1] &&
                  mz > box.min[2] && mz < box.max[2])) {
                continue;
            }
            out.push_back({(s.t[i] + s.t[j]) / 2, mx, my, mz, static_cast<std::uint32_t>(i),
                           static_cast<std::uint32_t>(j)});
        }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const RefCut& p, const RefCut& q) { return p.t < q.t; });
    return out;
}

// Every value, bit for bit (EXPECT_EQ on doubles: exact), and the order.
void expect_same(const std::vector<RefCut>& want, const CutpointBlock& got) {
    ASSERT_EQ(got.size(), want.size());
    ASSERT_EQ(got.x.size(), want.size());
    ASSERT_EQ(got.y.size(), want.size());
    ASSERT_EQ(got.z.size(), want.size());
    ASSERT_EQ(got.first.size(), want.size());
    ASSERT_EQ(got.second.size(), want.size());
    std::size_t wrong = 0;
    for (std::size_t k = 0; k < want.size() && wrong < 5; ++k) {
        const bool same = got.t[k] == want[k].t && got.x[k] == want[k].x && got.y[k] == want[k].y &&
                          got.z[k] == want[k].z && got.first[k] == want[k].i &&
                          got.second[k] == want[k].j;
        if (!same) ++wrong;
        EXPECT_EQ(got.t[k], want[k].t) << "row " << k;
        EXPECT_EQ(got.x[k], want[k].x) << "row " << k;
        EXPECT_EQ(got.y[k], want[k].y) << "row " << k;
        EXPECT_EQ(got.z[k], want[k].z) << "row " << k;
        EXPECT_EQ(got.first[k], want[k].i) << "row " << k;
        EXPECT_EQ(got.second[k], want[k].j) << "row " << k;
    }
}

CutpointOptions options(double max_distance, std::optional<CutoffBox> box = std::nullopt,
                        CutpointSearch search = CutpointSearch::automatic) {
    CutpointOptions o;
    o.max_distance = max_distance;
    o.cutoffs = box;
    o.search = search;
    return o;
}

// ---------------------------------------------------------------------------------------------
// Closed-form cases

TEST(Cutpoints, LinesCrossingAtAKnownPoint) {
    // Along x through (1, 2, 3), and along (0, 1, 1) through the same point (s = t = 1/2).
    LorBlock lors;
    lors.push_back(10.0, -3, 2, 3, 5, 2, 3);
    lors.push_back(13.0, 1, -2, -1, 1, 6, 7);
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        const CutpointBlock c = find_cutpoints(lors.view(), options(0.2, std::nullopt, search));
        ASSERT_EQ(c.size(), 1u);
        EXPECT_EQ(c.t[0], 11.5);
        EXPECT_EQ(c.x[0], 1.0);
        EXPECT_EQ(c.y[0], 2.0);
        EXPECT_EQ(c.z[0], 3.0);
        EXPECT_EQ(c.first[0], 0u);
        EXPECT_EQ(c.second[0], 1u);
    }
}

TEST(Cutpoints, CrossingOutsideBothSegmentsCounts) {
    // The lines are infinite: s and t are not clamped to [0, 1]. These segments stop short of
    // their crossing at (1, 2, 3) (s = 2, t = -1), which the given box holds.
    LorBlock lors;
    lors.push_back(0.0, -1, 2, 3, 0, 2, 3);
    lors.push_back(2.0, 1, 3, 4, 1, 4, 5);
    CutoffBox box{{-10, -10, -10}, {10, 10, 10}};
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        const CutpointBlock c = find_cutpoints(lors.view(), options(0.2, box, search));
        ASSERT_EQ(c.size(), 1u);
        EXPECT_EQ(c.t[0], 1.0);
        EXPECT_EQ(c.x[0], 1.0);
        EXPECT_EQ(c.y[0], 2.0);
        EXPECT_EQ(c.z[0], 3.0);
    }
}

// Along x at z = 0 and along y at z = gap: closest points (0, 0, 0) and (0, 0, gap).
LorBlock skew_pair(double gap) {
    LorBlock lors;
    lors.push_back(1.0, -4, 0, 0, 4, 0, 0);
    lors.push_back(2.0, 0, -4, gap, 0, 4, gap);
    return lors;
}

TEST(Cutpoints, SkewLinesJustBelowAndAboveMaxDistance) {
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        for (double md : {0.2, 0.1, 0.5}) {
            SCOPED_TRACE("max_distance " + std::to_string(md));
            const double below = std::nextafter(md, 0.0) * (1 - 1e-12);
            CutpointBlock c = find_cutpoints(skew_pair(below).view(), options(md, {}, search));
            ASSERT_EQ(c.size(), 1u);
            EXPECT_EQ(c.t[0], 1.5);
            EXPECT_EQ(c.x[0], 0.0);
            EXPECT_EQ(c.y[0], 0.0);
            EXPECT_EQ(c.z[0], below / 2);
            // At exactly max_distance: |A - C|^2 == max_distance^2, and the test is strict.
            EXPECT_EQ(find_cutpoints(skew_pair(md).view(), options(md, {}, search)).size(), 0u);
            EXPECT_EQ(
                find_cutpoints(skew_pair(md * (1 + 1e-12)).view(), options(md, {}, search)).size(),
                0u);
            EXPECT_EQ(find_cutpoints(skew_pair(2 * md).view(), options(md, {}, search)).size(), 0u);
        }
    }
}

TEST(Cutpoints, ParallelLinesGiveNone) {
    // 0.1 mm apart (closer than max_distance), parallel, antiparallel and on the same line:
    // D is exactly 0 for each pair.
    LorBlock lors;
    lors.push_back(0.0, -4, 0, 0, 4, 0, 0);
    lors.push_back(1.0, -4, 0.1, 0, 4, 0.1, 0);
    lors.push_back(2.0, 4, 0, 0.1, -4, 0, 0.1);
    lors.push_back(3.0, -2, 0, 0, 2, 0, 0);
    CutoffBox box{{-10, -10, -10}, {10, 10, 10}};
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        EXPECT_EQ(find_cutpoints(lors.view(), options(0.2, box, search)).size(), 0u);
    }
}

TEST(Cutpoints, ZeroLengthLorGivesNone) {
    // The second LOR is the point (0, 0, 0), on the first line: U = 0 makes D = 0.
    LorBlock lors;
    lors.push_back(0.0, -4, 0, -1, 4, 0, 1);
    lors.push_back(1.0, 0, 0, 0, 0, 0, 0);
    lors.push_back(2.0, 0, -4, 0, 0, 4, 0);
    CutoffBox box{{-10, -10, -10}, {10, 10, 10}};
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        const CutpointBlock c = find_cutpoints(lors.view(), options(0.2, box, search));
        ASSERT_EQ(c.size(), 1u);  // only lines 0 and 2, crossing at the origin
        EXPECT_EQ(c.first[0], 0u);
        EXPECT_EQ(c.second[0], 2u);
        EXPECT_EQ(c.x[0], 0.0);
        EXPECT_EQ(c.y[0], 0.0);
        EXPECT_EQ(c.z[0], 0.0);
        EXPECT_EQ(c.t[0], 1.0);
    }
}

TEST(Cutpoints, BoxIsOpen) {
    // The crossing at (1, 2, 3) of LinesCrossingAtAKnownPoint, with a face of the box on it.
    LorBlock lors;
    lors.push_back(10.0, -3, 2, 3, 5, 2, 3);
    lors.push_back(13.0, 1, -2, -1, 1, 6, 7);
    const CutoffBox big{{-10, -10, -10}, {10, 10, 10}};
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        EXPECT_EQ(find_cutpoints(lors.view(), options(0.2, big, search)).size(), 1u);
        for (int a = 0; a < 3; ++a) {
            const double at = a == 0 ? 1.0 : a == 1 ? 2.0 : 3.0;
            SCOPED_TRACE("axis " + std::to_string(a));
            CutoffBox box = big;
            box.max[a] = at;  // on the face: out
            EXPECT_EQ(find_cutpoints(lors.view(), options(0.2, box, search)).size(), 0u);
            box.max[a] = std::nextafter(at, infinity);  // just inside
            EXPECT_EQ(find_cutpoints(lors.view(), options(0.2, box, search)).size(), 1u);
            box = big;
            box.min[a] = at;
            EXPECT_EQ(find_cutpoints(lors.view(), options(0.2, box, search)).size(), 0u);
            box.min[a] = std::nextafter(at, -infinity);
            EXPECT_EQ(find_cutpoints(lors.view(), options(0.2, box, search)).size(), 1u);
        }
    }
    // The default box is the LORs' extent: a crossing beyond every endpoint is out of it.
    LorBlock outside;
    outside.push_back(0.0, -1, 2, 3, 0, 2, 3);
    outside.push_back(2.0, 1, 3, 4, 1, 4, 5);
    EXPECT_EQ(find_cutpoints(outside.view(), options(0.2)).size(), 0u);
    // An infinite bound is allowed (no limit on that axis; the grid then gives way to pairs).
    const CutoffBox open{{-infinity, -infinity, -infinity}, {infinity, infinity, infinity}};
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        EXPECT_EQ(find_cutpoints(outside.view(), options(0.2, open, search)).size(), 1u);
    }
}

TEST(Cutpoints, LorExtentIsTheBoxOfTheEndpoints) {
    LorBlock lors;
    lors.push_back(0.0, 1, -2, 3, -4, 5, 6);
    lors.push_back(1.0, 7, 0, -8, 2, 9, 1);
    const CutoffBox box = peptkit::locate::lor_extent(lors.view());
    EXPECT_EQ(box.min, (std::array<double, 3>{-4, -2, -8}));
    EXPECT_EQ(box.max, (std::array<double, 3>{7, 9, 6}));
    const CutoffBox none = peptkit::locate::lor_extent(LorBlock().view());
    EXPECT_FALSE(none.contains(0, 0, 0));
    EXPECT_EQ(none.min[0], infinity);
    EXPECT_EQ(none.max[2], -infinity);
}

TEST(Cutpoints, TimeIsTheMeanAndRowsAreSortedStably) {
    // Three lines through the origin (pairwise crossings there), and a fourth far from them.
    // Pair times: (0, 1) 5, (0, 2) 3, (1, 2) 6; so the order is (0, 2), (0, 1), (1, 2).
    LorBlock lors;
    lors.push_back(2.0, -4, 0, 0, 4, 0, 0);
    lors.push_back(8.0, 0, -4, 0, 0, 4, 0);
    lors.push_back(4.0, 0, 0, -4, 0, 0, 4);
    lors.push_back(0.0, 50, 50, -4, 51, 50, 4);
    const CutoffBox box{{-10, -10, -10}, {60, 60, 60}};
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        const CutpointBlock c = find_cutpoints(lors.view(), options(0.2, box, search));
        ASSERT_EQ(c.size(), 3u);
        EXPECT_EQ(c.t, (std::vector<double>{3, 5, 6}));
        EXPECT_EQ(c.first, (std::vector<std::uint32_t>{0, 0, 1}));
        EXPECT_EQ(c.second, (std::vector<std::uint32_t>{2, 1, 2}));
    }
    // All times equal: the pairs' own order (i, then j).
    for (std::size_t i = 0; i < lors.size(); ++i) lors.t[i] = 1.0;
    for (CutpointSearch search : {CutpointSearch::pairs, CutpointSearch::grid}) {
        const CutpointBlock c = find_cutpoints(lors.view(), options(0.2, box, search));
        ASSERT_EQ(c.size(), 3u);
        EXPECT_EQ(c.first, (std::vector<std::uint32_t>{0, 0, 1}));
        EXPECT_EQ(c.second, (std::vector<std::uint32_t>{1, 2, 2}));
    }
}

TEST(Cutpoints, SamplesOfNoneAndOneLor) {
    LorBlock one;
    one.push_back(0.0, -4, 0, 0, 4, 0, 0);
    const CutoffBox box{{-10, -10, -10}, {10, 10, 10}};
    for (CutpointSearch search :
         {CutpointSearch::automatic, CutpointSearch::pairs, CutpointSearch::grid}) {
        CutpointBlock c;
        c.t.push_back(1.0);  // replaced, not appended to
        c.first.push_back(7);
        CutpointWorkspace ws;
        ws.find(LorBlock().view(), options(0.2, std::nullopt, search), c);
        EXPECT_EQ(c.size(), 0u);
        EXPECT_TRUE(c.first.empty());
        ws.find(LorBlock().view(), options(0.2, box, search), c);
        EXPECT_EQ(c.size(), 0u);
        ws.find(one.view(), options(0.2, std::nullopt, search), c);
        EXPECT_EQ(c.size(), 0u);
        ws.find(one.view(), options(0.2, box, search), c);
        EXPECT_EQ(c.size(), 0u);
    }
}

TEST(Cutpoints, IndicesAreWithinTheSample) {
    LorBlock lors;
    lors.push_back(0.0, 40, 40, 40, 41, 40, 40);  // not in the sample
    lors.push_back(10.0, -3, 2, 3, 5, 2, 3);
    lors.push_back(13.0, 1, -2, -1, 1, 6, 7);
    const CutpointBlock c = find_cutpoints(lors.view().sub(1, 2), options(0.2));
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c.first[0], 0u);
    EXPECT_EQ(c.second[0], 1u);
}

TEST(Cutpoints, ValidateNamesTheValue) {
    auto message = [](const CutpointOptions& o) -> std::string {
        try {
            o.validate();
        } catch (const ParameterError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NO_THROW(options(0.2).validate());
    EXPECT_NO_THROW(options(1e-9, CutoffBox{{0, 0, 0}, {1, 1, 1}}).validate());
    EXPECT_NE(message(options(0.0)).find("max_distance"), std::string::npos);
    EXPECT_NE(message(options(0.0)).find("got 0"), std::string::npos);
    EXPECT_NE(message(options(-0.5)).find("got -0.5"), std::string::npos);
    EXPECT_NE(message(options(infinity)).find("got inf"), std::string::npos);
    EXPECT_NE(message(options(std::nan(""))).find("got nan"), std::string::npos);
    const std::string z = message(options(0.2, CutoffBox{{0, 0, 5}, {1, 1, 5}}));
    EXPECT_NE(z.find("z_min < z_max"), std::string::npos) << z;
    EXPECT_NE(z.find("z_min = 5, z_max = 5"), std::string::npos) << z;
    const std::string x = message(options(0.2, CutoffBox{{3, 0, 0}, {-1, 1, 1}}));
    EXPECT_NE(x.find("x_min = 3, x_max = -1"), std::string::npos) << x;
    const std::string y = message(options(0.2, CutoffBox{{0, std::nan(""), 0}, {1, 1, 1}}));
    EXPECT_NE(y.find("y_min = nan"), std::string::npos) << y;
    // find() checks its options.
    LorBlock lors = skew_pair(0.1);
    EXPECT_THROW(find_cutpoints(lors.view(), options(-1.0)), ParameterError);
    EXPECT_THROW(find_cutpoints(lors.view(), options(0.2, CutoffBox{{1, 0, 0}, {0, 1, 1}})),
                 ParameterError);
}

// ---------------------------------------------------------------------------------------------
// Random samples against the reference

using Point = std::array<double, 3>;

// Parallel screens of the ADAC Forte: z = 0 and z = 712 mm, x in [0, 600], y in [0, 500]. LORs
// through point sources (in turn) blurred by `blur` per axis, isotropic directions kept when both
// ends land on the screens; a share `background` of lines between uniform points instead.
LorBlock screens_sample(std::size_t n, const std::vector<Point>& sources, double blur,
                        double background, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    LorBlock out;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = 0.25 * static_cast<double>(k);
        if (sources.empty() || uni(rng) < background) {
            out.push_back(t, 600 * uni(rng), 500 * uni(rng), 0.0, 600 * uni(rng), 500 * uni(rng),
                          712.0);
            continue;
        }
        const Point& s = sources[k % sources.size()];
        const Point p{s[0] + blur * gauss(rng), s[1] + blur * gauss(rng), s[2] + blur * gauss(rng)};
        for (;;) {
            Point u{gauss(rng), gauss(rng), gauss(rng)};
            if (std::abs(u[2]) < 1e-3) continue;
            const double s1 = (0.0 - p[2]) / u[2], s2 = (712.0 - p[2]) / u[2];
            const double x1 = p[0] + s1 * u[0], y1 = p[1] + s1 * u[1];
            const double x2 = p[0] + s2 * u[0], y2 = p[1] + s2 * u[1];
            if (x1 < 0 || x1 > 600 || y1 < 0 || y1 > 500 || x2 < 0 || x2 > 600 || y2 < 0 ||
                y2 > 500) {
                continue;
            }
            out.push_back(t, x1, y1, 0.0, x2, y2, 712.0);
            break;
        }
    }
    return out;
}

// Lines of isotropic direction, through points uniform in [-50, 50]^3 or (half of them) near
// two sources, with ends 20 to 150 mm from that point on either side.
LorBlock isotropic_sample(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const Point sources[2] = {{10, -5, 3}, {-20, 15, -30}};
    LorBlock out;
    for (std::size_t k = 0; k < n; ++k) {
        Point p;
        if (k % 2 == 0) {
            for (double& v : p) v = 100 * uni(rng) - 50;
        } else {
            const Point& s = sources[(k / 2) % 2];
            for (int a = 0; a < 3; ++a) p[a] = s[a] + 0.5 * gauss(rng);
        }
        Point u{gauss(rng), gauss(rng), gauss(rng)};
        const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        const double back = 20 + 130 * uni(rng), ahead = 20 + 130 * uni(rng);
        out.push_back(static_cast<double>(k), p[0] - back * u[0] / norm, p[1] - back * u[1] / norm,
                      p[2] - back * u[2] / norm, p[0] + ahead * u[0] / norm,
                      p[1] + ahead * u[1] / norm, p[2] + ahead * u[2] / norm);
    }
    return out;
}

// Lines between points of the lattice {0..6}^3: exact crossings (many on lattice points),
// parallel and coincident pairs, zero-length LORs, and times shared by groups of four.
LorBlock lattice_sample(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> coord(0, 6);
    LorBlock out;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k / 4);
        out.push_back(t, coord(rng), coord(rng), coord(rng), coord(rng), coord(rng), coord(rng));
    }
    return out;
}

// Both searches and the automatic choice against the reference, for the default box and the
// given ones; returns the number of cutpoints of the reference summed over the boxes.
std::size_t check_all(const LorBlock& lors, double max_distance,
                      const std::vector<std::optional<CutoffBox>>& boxes) {
    std::size_t total = 0;
    CutpointWorkspace ws;  // reused from sample to sample, as the pipeline does
    CutpointBlock got;
    for (const auto& box : boxes) {
        SCOPED_TRACE(box ? "given box" : "default box");
        const std::vector<RefCut> want = reference_cutpoints(lors, max_distance, box);
        total += want.size();
        for (CutpointSearch search :
             {CutpointSearch::pairs, CutpointSearch::grid, CutpointSearch::automatic}) {
            SCOPED_TRACE("search " + std::to_string(static_cast<int>(search)));
            ws.find(lors.view(), options(max_distance, box, search), got);
            expect_same(want, got);
            if (::testing::Test::HasFailure()) return total;
        }
    }
    return total;
}

const std::vector<std::size_t> sizes_to_try = {2, 3, 17, 120, 400, 1100};

TEST(CutpointsAgainstReference, ScreensTwoSourcesWithBackground) {
    const std::vector<Point> sources = {{200, 150, 300}, {420, 330, 380}};
    const std::vector<std::optional<CutoffBox>> boxes = {
        std::nullopt, CutoffBox{{150, 100, 250}, {450, 400, 450}},  // inside the screens
        CutoffBox{{-100, -100, -50}, {700, 600, 800}}};             // larger than them
    std::size_t total = 0;
    for (std::size_t n : sizes_to_try) {
        for (double md : {0.05, 0.2, 1.0, 5.0}) {
            SCOPED_TRACE("n " + std::to_string(n) + ", max_distance " + std::to_string(md));
            total += check_all(screens_sample(n, sources, 2.0, 0.3, 1000 + n), md, boxes);
            if (HasFailure()) return;
        }
    }
    EXPECT_GT(total, 10000u);  // the comparison is not between empty sets
}

TEST(CutpointsAgainstReference, ScreensOneSharpSource) {
    // Most pairs close: a tight source (0.3 mm) and no background, the grid's worst case.
    const std::vector<std::optional<CutoffBox>> boxes = {
        std::nullopt, CutoffBox{{290, 240, 340}, {310, 260, 360}}};
    std::size_t total = 0;
    for (std::size_t n : {50, 500}) {
        for (double md : {0.2, 1.0}) {
            SCOPED_TRACE("n " + std::to_string(n) + ", max_distance " + std::to_string(md));
            total += check_all(screens_sample(n, {{300, 250, 350}}, 0.3, 0.0, 77 + n), md, boxes);
            if (HasFailure()) return;
        }
    }
    EXPECT_GT(total, 20000u);
}

TEST(CutpointsAgainstReference, ScreensBackgroundOnly) {
    std::size_t total = 0;
    for (std::size_t n : {400, 1500}) {
        for (double md : {0.2, 2.0}) {
            SCOPED_TRACE("n " + std::to_string(n) + ", max_distance " + std::to_string(md));
            total += check_all(screens_sample(n, {}, 0.0, 1.0, 5 + n), md, {std::nullopt});
            if (HasFailure()) return;
        }
    }
    EXPECT_GT(total, 1000u);
}

TEST(CutpointsAgainstReference, IsotropicDirections) {
    // The given boxes cut the lines: many leave through the sides, and cutpoints near a face
    // come from lines that pass just outside the box.
    const std::vector<std::optional<CutoffBox>> boxes = {
        std::nullopt, CutoffBox{{-30, -20, -40}, {25, 30, 10}},
        CutoffBox{{-0.5, -0.5, -0.5}, {20, 0.5, 0.5}}};
    std::size_t total = 0;
    for (std::size_t n : sizes_to_try) {
        for (double md : {0.05, 0.2, 1.0, 5.0}) {
            SCOPED_TRACE("n " + std::to_string(n) + ", max_distance " + std::to_string(md));
            total += check_all(isotropic_sample(n, 31 * n + 1), md, boxes);
            if (HasFailure()) return;
        }
    }
    EXPECT_GT(total, 10000u);
}

TEST(CutpointsAgainstReference, LatticeLinesWithTiesAndDegenerateLors) {
    const std::vector<std::optional<CutoffBox>> boxes = {
        std::nullopt, CutoffBox{{0.5, 0.5, 0.5}, {5.5, 5.5, 5.5}},
        CutoffBox{{1, 1, 1}, {5, 5, 5}}};  // faces on lattice planes
    std::size_t total = 0;
    for (std::size_t n : {2, 9, 60, 350}) {
        for (double md : {0.05, 0.2, 1.0}) {
            SCOPED_TRACE("n " + std::to_string(n) + ", max_distance " + std::to_string(md));
            total += check_all(lattice_sample(n, 9 * n), md, boxes);
            if (HasFailure()) return;
        }
    }
    EXPECT_GT(total, 10000u);
}

TEST(CutpointsAgainstReference, NonFiniteLorsGiveNoCutpoints) {
    // A NaN or infinite coordinate makes A or C non-finite: no cutpoint with any line. The grid
    // leaves such lines out; the result is the reference's.
    LorBlock lors = isotropic_sample(400, 4242);
    const double nan = std::nan("");
    lors.x1[3] = nan;
    lors.z2[10] = infinity;
    lors.y1[11] = -infinity;
    lors.x2[12] = lors.x1[12] = infinity;
    lors.y2[13] = nan;
    const std::vector<std::optional<CutoffBox>> box = {CutoffBox{{-60, -60, -60}, {60, 60, 60}}};
    for (double md : {0.2, 2.0}) {
        EXPECT_GT(check_all(lors, md, box), 0u);
        if (HasFailure()) return;
    }
    // Finite coordinates at the end of the doubles' range (the grid then gives way to pairs).
    lors.x1[50] = std::numeric_limits<double>::max();
    lors.x2[51] = -std::numeric_limits<double>::max();
    lors.z1[52] = 1e200;
    EXPECT_GT(check_all(lors, 2.0, box), 0u);
}

TEST(CutpointsAgainstReference, LargeSamplesAutomaticSearch) {
    // From 4000 LORs the automatic search lays the grid, and keeps it for spread-out lines
    // (random coincidences only) or drops it for lines crowding through tracers.
    std::size_t total = check_all(screens_sample(4500, {}, 0.0, 1.0, 4500), 0.5, {std::nullopt});
    total += check_all(screens_sample(4100, {{200, 150, 300}, {420, 330, 380}}, 2.0, 0.3, 4100),
                       0.2, {std::nullopt});
    EXPECT_GT(total, 100000u);
}

TEST(CutpointsAgainstReference, WorkspaceReusedAcrossSamples) {
    // Samples of different sizes and boxes in turn through one workspace (left-over scratch
    // must not leak into the next sample), and a moved workspace.
    CutpointWorkspace ws;
    CutpointBlock got;
    const LorBlock big = screens_sample(900, {{300, 250, 350}}, 2.0, 0.3, 99);
    const LorBlock small = isotropic_sample(40, 7);
    for (int round = 0; round < 2; ++round) {
        for (const LorBlock* lors : {&big, &small, &big}) {
            ws.find(lors->view(), options(0.5), got);
            expect_same(reference_cutpoints(*lors, 0.5, std::nullopt), got);
        }
        CutpointWorkspace moved(std::move(ws));
        moved.find(small.view(), options(0.5, std::nullopt, CutpointSearch::grid), got);
        expect_same(reference_cutpoints(small, 0.5, std::nullopt), got);
        ws = std::move(moved);
    }
}

}  // namespace
