// The analytic drum's geometry: cross-sections (circle, polygon, star) and the contacts of a
// sphere with the walls of a drum of sections. Closed-form cases (a face, a convex corner, a
// pentagram's tip and reflex corner, the pentagon-pentagram junction, end walls, periodic wrap),
// areas and volumes against independent formulas and grid counts, and brute-force checks: the
// local minima of the distance over a dense sampling of the outline, and the distance to the
// drum's surface sampled densely.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/section_drum.hpp"

namespace {

namespace sim = peptkit::sim;
using sim::CrossSection;
using sim::SectionDrum;
using sim::Vec2;
using sim::Vec3;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// Independent construction of the outlines: tips on the circle, a star's inner vertices as the
// intersections of neighbouring tip-to-tip chords.
Vec2 on_circle(double r, double a) {
    return {-r * std::sin(a), r * std::cos(a)};
}

Vec2 intersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
    const Vec2 da = a1 - a0, db = b1 - b0;
    const double t =
        ((b0 - a0).x() * db.y() - (b0 - a0).y() * db.x()) / (da.x() * db.y() - da.y() * db.x());
    return a0 + t * da;
}

std::vector<Vec2> outline(int n, int m, double R, double angle) {
    std::vector<Vec2> tip, v;
    for (int k = 0; k < n; ++k) tip.push_back(on_circle(R, angle + 2 * pi * k / n));
    const auto at = [&](int k) { return tip[static_cast<std::size_t>(((k % n) + n) % n)]; };
    for (int k = 0; k < n; ++k) {
        v.push_back(at(k));
        if (m > 0) v.push_back(intersect(at(k), at(k + m), at(k + 1), at(k + 1 - m)));
    }
    return v;
}

// Crossing-number point-in-polygon.
bool inside_polygon(const std::vector<Vec2>& v, const Vec2& p) {
    bool in = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
            p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x()) {
            in = !in;
        }
    }
    return in;
}

// The outline sampled every `step` (m), vertices included.
std::vector<Vec2> sample_outline(const std::vector<Vec2>& v, double step) {
    std::vector<Vec2> s;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % v.size()];
        const int k = static_cast<int>(std::ceil((b - a).norm() / step));
        for (int j = 0; j < k; ++j) s.push_back(a + (b - a) * (static_cast<double>(j) / k));
    }
    return s;
}

std::vector<Vec2> sample_circle(double R, double step) {
    std::vector<Vec2> s;
    const int k = static_cast<int>(std::ceil(2 * pi * R / step));
    for (int j = 0; j < k; ++j) s.push_back(on_circle(R, 2 * pi * j / k));
    return s;
}

sim::SectionSpec polygon_spec(int n, double R, double width, double angle = 0.0) {
    sim::SectionSpec s;
    s.shape = sim::SectionShape::polygon;
    s.n = n;
    s.circumradius = R;
    s.width = width;
    s.angle = angle;
    return s;
}

sim::SectionSpec star_spec(int n, int m, double R, double width, double angle = 0.0) {
    sim::SectionSpec s = polygon_spec(n, R, width, angle);
    s.shape = sim::SectionShape::star;
    s.m = m;
    return s;
}

sim::SectionSpec circle_spec(double R, double width) {
    sim::SectionSpec s;
    s.shape = sim::SectionShape::circle;
    s.circumradius = R;
    s.width = width;
    return s;
}

sim::DrumSpec drum_spec(std::vector<sim::SectionSpec> sections,
                        sim::AxialBoundary axial = sim::AxialBoundary::walls) {
    sim::DrumSpec d;
    d.sections = std::move(sections);
    d.axial = axial;
    return d;
}

std::int64_t id(std::int64_t slot, std::int64_t local) {
    return (slot << 32) | local;
}

sim::WallContacts contacts_of(const SectionDrum& drum, const Vec3& c, double r) {
    sim::WallContacts out;
    const int n = drum.contacts(c, r, out);
    EXPECT_EQ(n, out.size);
    return out;
}

// Every contact is geometrically consistent: unit normal, point = c - (r - overlap) n.
void expect_consistent(const sim::WallContacts& w, const Vec3& c, double r) {
    std::set<std::int64_t> ids;
    for (int i = 0; i < w.size; ++i) {
        const sim::WallContact& k = w.items[static_cast<std::size_t>(i)];
        EXPECT_GT(k.overlap, 0.0);
        EXPECT_NEAR(k.normal.norm(), 1.0, 1e-12);
        EXPECT_LT((c - (r - k.overlap) * k.normal - k.point).norm(), 1e-12);
        EXPECT_TRUE(ids.insert(k.feature).second) << "feature " << k.feature << " twice";
    }
}

constexpr double R = 0.0595;  // the paper's drums: circumradius 59.5 mm
constexpr double W = 0.011;   // section width
constexpr double r = 0.002;   // sphere radius

// ---------------------------------------------------------------------------------------------
// Cross-sections

TEST(CrossSection, VerticesAreTheTipsAndTheChordIntersections) {
    for (auto [n, m] : {std::pair{5, 2}, {7, 2}, {7, 3}, {8, 3}, {5, 0}, {6, 0}, {3, 0}}) {
        const double angle = 0.3;
        const CrossSection cs =
            m > 0 ? CrossSection::star(n, m, R, angle) : CrossSection::polygon(n, R, angle);
        const std::vector<Vec2> want = outline(n, m, R, angle);
        ASSERT_EQ(cs.vertex_count(), static_cast<int>(want.size()));
        for (std::size_t k = 0; k < want.size(); ++k) {
            EXPECT_LT((cs.vertices()[k] - want[k]).norm(), 1e-14) << n << "/" << m << " " << k;
            EXPECT_EQ(cs.reflex(static_cast<int>(k)), m > 0 && k % 2 == 1);
        }
    }
}

TEST(CrossSection, PentagonAndPentagramInClosedForm) {
    const CrossSection pentagon = CrossSection::polygon(5, R, 0.0);
    EXPECT_NEAR(pentagon.area(), 2.5 * R * R * std::sin(72 * deg), 1e-15);
    EXPECT_NEAR(pentagon.inradius(), R * std::cos(36 * deg), 1e-14);
    EXPECT_DOUBLE_EQ(pentagon.circumradius(), R);

    // The pentagram: inner radius R / phi^2, area the inner pentagon plus five triangles.
    const CrossSection star = CrossSection::star(5, 2, R, 0.0);
    const double rho = R * (3.0 - std::sqrt(5.0)) / 2.0;
    EXPECT_NEAR(star.inradius(), rho, 1e-14);
    EXPECT_NEAR(star.vertices()[1].norm(), rho, 1e-15);
    const double inner_pentagon = 2.5 * rho * rho * std::sin(72 * deg);
    const double leg = rho * std::sin(36 * deg) * (R - rho * std::cos(36 * deg));
    EXPECT_NEAR(star.area(), inner_pentagon + 5 * leg, 1e-15);

    const CrossSection circle = CrossSection::circle(R);
    EXPECT_DOUBLE_EQ(circle.area(), pi * R * R);
}

TEST(CrossSection, AreaMatchesAGridCountAndContainsMatchesCrossingNumber) {
    std::mt19937_64 rng(7);
    for (auto [n, m] : {std::pair{5, 2}, {7, 3}, {8, 3}, {6, 0}, {5, 0}}) {
        const CrossSection cs =
            m > 0 ? CrossSection::star(n, m, R, 0.2) : CrossSection::polygon(n, R, 0.2);
        const std::vector<Vec2> v = outline(n, m, R, 0.2);
        // Grid count over the square [-R, R]^2, cell centres.
        const int g = 800;
        const double h = 2 * R / g;
        long inside = 0;
        for (int i = 0; i < g; ++i) {
            for (int j = 0; j < g; ++j) {
                inside += cs.contains(Vec2(-R + (i + 0.5) * h, -R + (j + 0.5) * h));
            }
        }
        EXPECT_NEAR(inside * h * h / cs.area(), 1.0, 3e-3) << n << "/" << m;
        std::uniform_real_distribution<double> u(-1.05 * R, 1.05 * R);
        for (int i = 0; i < 20000; ++i) {
            const Vec2 p(u(rng), u(rng));
            ASSERT_EQ(cs.contains(p), inside_polygon(v, p)) << p.transpose();
            sim::OutlinePoints o;
            ASSERT_EQ(cs.nearest(p, 0.004, o).inside, cs.contains(p)) << p.transpose();
        }
        // Points a hair from the outline: contains() and nearest() decide alike.
        for (std::size_t k = 0; k < v.size(); ++k) {
            const Vec2 a = v[k], b = v[(k + 1) % v.size()];
            const Vec2 nrm = Vec2(-(b - a).y(), (b - a).x()).normalized();
            for (double f : {0.0, 0.3, 0.999}) {
                for (double e : {-1e-12, 0.0, 1e-12}) {
                    const Vec2 q = a + f * (b - a) + e * R * nrm;
                    sim::OutlinePoints o;
                    ASSERT_EQ(cs.nearest(q, 0.004, o).inside, cs.contains(q)) << q.transpose();
                }
            }
        }
    }
    const CrossSection circle = CrossSection::circle(R);
    EXPECT_TRUE(circle.contains(Vec2(0.99 * R, 0)));
    EXPECT_FALSE(circle.contains(Vec2(R, 0)));
    EXPECT_FALSE(circle.contains(Vec2(0.8 * R, 0.8 * R)));
}

TEST(CrossSection, ImpossibleShapesAreParameterErrors) {
    EXPECT_THROW(CrossSection::polygon(2, R, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::polygon(5, 0.0, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::polygon(5, -1.0, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::polygon(5, R, std::nan("")), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::star(5, 1, R, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::star(6, 3, R, 0.0), peptkit::core::ParameterError);  // m = n/2
    EXPECT_THROW(CrossSection::star(5, 3, R, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::star(4, 2, R, 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::circle(0.0), peptkit::core::ParameterError);
    EXPECT_THROW(CrossSection::circle(std::nan("")), peptkit::core::ParameterError);
    sim::SectionSpec mesh;
    mesh.shape = sim::SectionShape::mesh;
    EXPECT_THROW(CrossSection::from_spec(mesh), peptkit::core::ParameterError);
    try {
        CrossSection::from_spec(star_spec(5, 3, R, W), "drum.section[1]");
        FAIL();
    } catch (const peptkit::core::ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("drum.section[1]"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("m = 3"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(CrossSection::star(7, 3, R, 0.0));
}

// The local minima of the distance from p to a densely sampled closed outline, closer than reach,
// that face p: seen from the outline point, p lies on the free side (a foot reached through the
// wall, as from near a reflex corner of exterior angle below 90 degrees onto the line of the
// other edge, is not a contact).
template <class Inside>
std::vector<std::pair<Vec2, double>> sampled_minima(const std::vector<Vec2>& s, const Vec2& p,
                                                    double reach, const Inside& inside) {
    std::vector<double> d(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) d[i] = (s[i] - p).norm();
    std::vector<std::pair<Vec2, double>> minima;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double prev = d[(i + n - 1) % n], next = d[(i + 1) % n];
        if (d[i] < reach && d[i] < prev && d[i] <= next && inside(s[i] + 1e-3 * (p - s[i]))) {
            minima.emplace_back(s[i], d[i]);
        }
    }
    return minima;
}

TEST(CrossSection, NearestPointsAreTheLocalMinimaOfADenseSampling) {
    std::mt19937_64 rng(11);
    const double step = 4e-6;
    const double reach = 0.004;
    for (auto [n, m] : {std::pair{5, 2}, {7, 3}, {6, 0}, {1, -1}}) {
        const CrossSection cs = m < 0   ? CrossSection::circle(R)
                                : m > 0 ? CrossSection::star(n, m, R, 0.4)
                                        : CrossSection::polygon(n, R, 0.4);
        const std::vector<Vec2> samples =
            m < 0 ? sample_circle(R, step) : sample_outline(outline(n, m, R, 0.4), step);
        std::uniform_real_distribution<double> u(-R, R);
        int tested = 0, several = 0;
        while (tested < 250) {
            const Vec2 p(u(rng), u(rng));
            if (!cs.contains(p)) continue;
            sim::OutlinePoints out;
            const sim::NearestResult res = cs.nearest(p, reach, out);
            EXPECT_TRUE(res.inside);
            EXPECT_EQ(res.added, out.size);
            if (cs.inradius() - p.norm() > reach) {
                EXPECT_EQ(out.size, 0);
                continue;
            }
            const auto minima =
                sampled_minima(samples, p, reach, [&](const Vec2& q) { return cs.contains(q); });
            double closest = 1e300;
            for (const Vec2& q : samples) closest = std::min(closest, (q - p).norm());
            if (closest < 20 * step) continue;  // closer than the sampling resolves
            ++tested;
            ASSERT_EQ(out.size, static_cast<int>(minima.size()))
                << n << "/" << m << " at " << p.transpose();
            several += out.size > 1;
            for (const auto& [q, dq] : minima) {
                bool matched = false;
                for (int i = 0; i < out.size; ++i) {
                    const sim::OutlinePoint& o = out.items[static_cast<std::size_t>(i)];
                    if ((o.point - q).norm() < 2 * step) {
                        matched = true;
                        EXPECT_NEAR(o.distance, dq, step * step / (4 * dq) + 1e-15);
                        EXPECT_NEAR((o.point - p).norm(), o.distance, 1e-15);
                        EXPECT_LT((p - o.point - o.distance * o.normal).norm(), 1e-15);
                    }
                }
                EXPECT_TRUE(matched) << "sampled minimum at " << q.transpose() << " missed";
            }
        }
        if (m > 0) {
            EXPECT_GT(several, 0) << "no tip or neighbouring-edge case drawn";
        }
    }
}

TEST(CrossSection, OutsidePointsGetTheClosestOutlinePoint) {
    const CrossSection star = CrossSection::star(5, 2, R, 0.0);
    // Beyond tip 0 (on +y): the tip itself, a vertex feature.
    sim::OutlinePoints out;
    sim::NearestResult res = star.nearest(Vec2(0, R + 0.001), r, out);
    EXPECT_FALSE(res.inside);
    ASSERT_EQ(out.size, 1);
    EXPECT_NEAR(out.items[0].distance, -0.001, 1e-15);
    EXPECT_EQ(out.items[0].feature, 10 + 0);
    EXPECT_LT((out.items[0].normal - Vec2(0, -1)).norm(), 1e-12);
    // Just outside edge 0, in its middle: the foot, normal along the edge's inward normal.
    const Vec2 a = star.vertices()[0], b = star.vertices()[1];
    const Vec2 nrm = Vec2(-(b - a).y(), (b - a).x()).normalized();
    out.clear();
    res = star.nearest(0.5 * (a + b) - 0.0005 * nrm, r, out);
    EXPECT_FALSE(res.inside);
    ASSERT_EQ(out.size, 1);
    EXPECT_EQ(out.items[0].feature, 0);
    EXPECT_NEAR(out.items[0].distance, -0.0005, 1e-15);
    EXPECT_LT((out.items[0].normal - nrm).norm(), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// The drum: closed-form contacts

TEST(SectionDrum, SphereOnAPentagonFace) {
    const SectionDrum drum(drum_spec({polygon_spec(5, R, W)}));
    // Edge 0 joins vertex 0 (+y) and vertex 1 (72 degrees on); its middle is at 36 degrees, at
    // the inradius R cos 36.
    const Vec2 dir = on_circle(1.0, 36 * deg);
    const double a = R * std::cos(36 * deg), depth = 0.0005;
    const Vec3 c(dir.x() * (a - r + depth), dir.y() * (a - r + depth), 0.5 * W);
    const sim::WallContacts w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 1);
    EXPECT_NEAR(w.items[0].overlap, depth, 1e-15);
    EXPECT_LT((w.items[0].normal - Vec3(-dir.x(), -dir.y(), 0)).norm(), 1e-14);
    EXPECT_LT((w.items[0].point - Vec3(a * dir.x(), a * dir.y(), 0.5 * W)).norm(), 1e-15);
    EXPECT_EQ(w.items[0].feature, id(0, 0));
    expect_consistent(w, c, r);
    // Out of reach: nothing.
    EXPECT_EQ(contacts_of(drum, Vec3(0.9 * c.x(), 0.9 * c.y(), c.z()), r).size, 0);
}

TEST(SectionDrum, SphereInAPentagonCornerTouchesBothFaces) {
    const SectionDrum drum(drum_spec({polygon_spec(5, R, W)}));
    // On the bisector of vertex 0 (interior angle 108 degrees), delta below it: each face at
    // delta sin 54.
    const double delta = 0.002;
    const Vec3 c(0.0, R - delta, 0.5 * W);
    const sim::WallContacts w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 2);
    for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(w.items[static_cast<std::size_t>(i)].overlap, r - delta * std::sin(54 * deg),
                    1e-15);
    }
    std::set<std::int64_t> f{w.items[0].feature, w.items[1].feature};
    EXPECT_EQ(f, (std::set<std::int64_t>{id(0, 0), id(0, 4)}));
    expect_consistent(w, c, r);
}

TEST(SectionDrum, SphereInAPentagramTipTouchesBothFaces) {
    const SectionDrum drum(drum_spec({star_spec(5, 2, R, W)}));
    // Tip 0 on +y, interior angle 36 degrees: each face at delta sin 18 from a point on the
    // bisector; edge 0 lies on the chord from tip 0 to tip 2, whose inward normal is at
    // 72 + 180 degrees, edge 9 on the chord to tip 3.
    const double delta = 0.004;
    const Vec3 c(0.0, R - delta, 0.3 * W);
    const sim::WallContacts w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 2);
    const Vec2 n0 = -on_circle(1.0, 72 * deg), n9 = -on_circle(1.0, -72 * deg);
    for (int i = 0; i < 2; ++i) {
        const sim::WallContact& k = w.items[static_cast<std::size_t>(i)];
        EXPECT_NEAR(k.overlap, r - delta * std::sin(18 * deg), 1e-15);
        const Vec2 want = k.feature == id(0, 0) ? n0 : n9;
        EXPECT_TRUE(k.feature == id(0, 0) || k.feature == id(0, 9)) << k.feature;
        EXPECT_LT((Vec2(k.normal.x(), k.normal.y()) - want).norm(), 1e-12);
        EXPECT_EQ(k.normal.z(), 0.0);
        EXPECT_EQ(k.point.z(), c.z());
    }
    EXPECT_NE(w.items[0].feature, w.items[1].feature);
    expect_consistent(w, c, r);
}

TEST(SectionDrum, SphereAtAPentagramReflexCornerTouchesTheVertexOnce) {
    const SectionDrum drum(drum_spec({star_spec(5, 2, R, W)}));
    const CrossSection& star = drum.section(0);
    const Vec2 v = star.vertices()[1];  // the inner vertex between tips 0 and 1, at 36 degrees
    const Vec2 u = v.normalized();
    const double delta = 0.0012;
    const Vec2 p = v - delta * u;  // towards the centre, in the corner's cone
    const Vec3 c(p.x(), p.y(), 0.5 * W);
    const sim::WallContacts w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 1);
    EXPECT_NEAR(w.items[0].overlap, r - delta, 1e-15);
    EXPECT_LT((w.items[0].normal - Vec3(-u.x(), -u.y(), 0)).norm(), 1e-12);
    EXPECT_LT((w.items[0].point - Vec3(v.x(), v.y(), c.z())).norm(), 1e-15);
    EXPECT_EQ(w.items[0].feature, id(0, 10 + 1));
    // The cone spans 72 degrees about the bisector: 30 degrees off it still the vertex, 45
    // degrees off it the foot on the edge.
    for (auto [off, feature] : {std::pair{30.0, 11}, {-30.0, 11}, {45.0, 0}, {-45.0, 1}}) {
        const double a = off * deg;
        const Vec2 d(-u.x() * std::cos(a) + u.y() * std::sin(a),
                     -u.y() * std::cos(a) - u.x() * std::sin(a));
        const Vec2 q = v + delta * d;
        const sim::WallContacts k = contacts_of(drum, Vec3(q.x(), q.y(), 0.5 * W), r);
        ASSERT_EQ(k.size, 1) << off;
        EXPECT_EQ(k.items[0].feature, id(0, feature)) << off;
        if (feature == 11) {
            EXPECT_NEAR(k.items[0].overlap, r - delta, 1e-15);
        } else {
            EXPECT_NEAR(k.items[0].overlap, r - delta * std::cos(std::abs(off) * deg - 36 * deg),
                        1e-15);
        }
    }
}

// Half pentagon (z in [0, W)), half pentagram (z in [W, 2W)), same circumradius and angle: the
// pentagram lies inside the pentagon, touching it at the tips.
SectionDrum composite(sim::AxialBoundary axial = sim::AxialBoundary::walls) {
    return SectionDrum(drum_spec({polygon_spec(5, R, W), star_spec(5, 2, R, W)}, axial));
}

TEST(SectionDrum, JunctionOfPentagonAndPentagram) {
    const SectionDrum drum = composite();
    EXPECT_TRUE(drum.has_wall(1));
    const double h = 0.0008;
    // (a) In the pentagon, below the junction, where the pentagon is outside the pentagram: the
    // plane, facing -z, at distance h.
    const Vec2 p = on_circle(0.6 * R, 36 * deg);
    Vec3 c(p.x(), p.y(), W - h);
    sim::WallContacts w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 1);
    EXPECT_NEAR(w.items[0].overlap, r - h, 1e-15);
    EXPECT_EQ(w.items[0].normal, Vec3(0, 0, -1));
    EXPECT_LT((w.items[0].point - Vec3(p.x(), p.y(), W)).norm(), 1e-15);
    EXPECT_EQ(w.items[0].feature, id(3, 0));
    expect_consistent(w, c, r);

    // (b) Straddling the pentagram's outline (centre inside it, e from edge 0): one ridge
    // contact at the foot, distance sqrt(e^2 + h^2).
    const CrossSection& star = drum.section(1);
    const Vec2 a = star.vertices()[0], b = star.vertices()[1];
    const Vec2 nrm = Vec2(-(b - a).y(), (b - a).x()).normalized();
    const double e = 0.001;
    const Vec2 foot = 0.4 * a + 0.6 * b;
    const Vec2 q = foot + e * nrm;
    c = Vec3(q.x(), q.y(), W - h);
    w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 1);
    const double dist = std::hypot(e, h);
    EXPECT_NEAR(w.items[0].overlap, r - dist, 1e-15);
    EXPECT_LT((w.items[0].point - Vec3(foot.x(), foot.y(), W)).norm(), 1e-15);
    EXPECT_LT((w.items[0].normal - Vec3(e * nrm.x(), e * nrm.y(), -h) / dist).norm(), 1e-12);
    EXPECT_EQ(w.items[0].feature, id(3, 2 + 2 * 0));
    expect_consistent(w, c, r);
    // The same (x, y) just outside the pentagram: the plane, continuous with the ridge.
    const Vec2 q_out = foot - 1e-9 * nrm;
    w = contacts_of(drum, Vec3(q_out.x(), q_out.y(), W - h), r);
    ASSERT_EQ(w.size, 1);
    EXPECT_EQ(w.items[0].feature, id(3, 0));
    EXPECT_NEAR(w.items[0].overlap, r - h, 1e-15);

    // At the pentagram's reflex corner, seen across the junction: one ridge contact at the
    // vertex.
    const Vec2 v = star.vertices()[1];
    const Vec2 qv = v - 0.001 * v.normalized();
    w = contacts_of(drum, Vec3(qv.x(), qv.y(), W - h), r);
    ASSERT_EQ(w.size, 1);
    EXPECT_EQ(w.items[0].feature, id(3, 2 + 2 * 11));
    EXPECT_NEAR(w.items[0].overlap, r - std::hypot(0.001, h), 1e-15);

    // (c) Well inside both: nothing, on either side.
    EXPECT_EQ(contacts_of(drum, Vec3(0, 0, W - h), r).size, 0);
    EXPECT_EQ(contacts_of(drum, Vec3(0, 0, W + h), r).size, 0);

    // (d) In the pentagram, above the junction, near its face: the face only (the pentagon's
    // outline lies outside the pentagram: no ridge, and no plane facing the pentagram).
    c = Vec3(q.x(), q.y(), W + h);
    w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 1);
    EXPECT_EQ(w.items[0].feature, id(2, 0));
    EXPECT_NEAR(w.items[0].overlap, r - e, 1e-15);
    EXPECT_EQ(w.items[0].normal.z(), 0.0);
}

TEST(SectionDrum, EndWallsAndTheirCornersWithTheSideWall) {
    const SectionDrum drum(drum_spec({polygon_spec(5, R, W)}));
    const double h = 0.0007;
    sim::WallContacts w = contacts_of(drum, Vec3(0.01, 0.0, h), r);
    ASSERT_EQ(w.size, 1);
    EXPECT_EQ(w.items[0].normal, Vec3(0, 0, 1));
    EXPECT_NEAR(w.items[0].overlap, r - h, 1e-15);
    EXPECT_EQ(w.items[0].point, Vec3(0.01, 0.0, 0.0));
    EXPECT_EQ(w.items[0].feature, id(1, 1));
    w = contacts_of(drum, Vec3(0.01, 0.0, W - h), r);
    ASSERT_EQ(w.size, 1);
    EXPECT_EQ(w.items[0].normal, Vec3(0, 0, -1));
    EXPECT_NEAR(w.items[0].overlap, r - h, 1e-15);
    EXPECT_EQ(w.items[0].feature, id(3, 0));
    // Pushed through the end wall: overlap r + depth, still pushing in.
    w = contacts_of(drum, Vec3(0.01, 0.0, -0.0005), r);
    ASSERT_EQ(w.size, 1);
    EXPECT_EQ(w.items[0].normal, Vec3(0, 0, 1));
    EXPECT_NEAR(w.items[0].overlap, r + 0.0005, 1e-15);

    // The corner of face 0 and the lower end wall: both.
    const Vec2 dir = on_circle(1.0, 36 * deg);
    const double a = R * std::cos(36 * deg), e = 0.0011;
    const Vec3 c(dir.x() * (a - e), dir.y() * (a - e), h);
    w = contacts_of(drum, c, r);
    ASSERT_EQ(w.size, 2);
    std::set<std::int64_t> f{w.items[0].feature, w.items[1].feature};
    EXPECT_EQ(f, (std::set<std::int64_t>{id(0, 0), id(1, 1)}));
    for (int i = 0; i < 2; ++i) {
        const sim::WallContact& k = w.items[static_cast<std::size_t>(i)];
        EXPECT_NEAR(k.overlap, k.feature == id(0, 0) ? r - e : r - h, 1e-15);
    }
    expect_consistent(w, c, r);
}

TEST(SectionDrum, PeriodicDrumWrapsTheJunctionBetweenLastAndFirst) {
    const SectionDrum drum = composite(sim::AxialBoundary::periodic);
    EXPECT_DOUBLE_EQ(drum.periodic_length(), 2 * W);
    EXPECT_TRUE(drum.has_wall(0));
    EXPECT_TRUE(drum.has_wall(2));
    // In the pentagon just above z = 0, outside the pentagram: the plane at z = 0 facing +z (the
    // pentagram section is across, at z < 0 = 2W), the same in every periodic image.
    const Vec2 p = on_circle(0.6 * R, 36 * deg);
    const double h = 0.0009;
    for (int image = -2; image <= 2; ++image) {
        const double z0 = image * 2 * W;
        const sim::WallContacts w = contacts_of(drum, Vec3(p.x(), p.y(), z0 + h), r);
        ASSERT_EQ(w.size, 1) << image;
        EXPECT_EQ(w.items[0].normal, Vec3(0, 0, 1));
        EXPECT_NEAR(w.items[0].overlap, r - h, 1e-15);
        EXPECT_NEAR(w.items[0].point.z(), z0, 1e-15);
        EXPECT_EQ(w.items[0].feature, id(1, 1));  // boundary 0, seen from above
        EXPECT_EQ(drum.section_of(Vec3(0, 0, z0 + h)), 0);
        EXPECT_EQ(drum.section_of(Vec3(0, 0, z0 - h)), 1);
    }
    // A walled drum has end walls there instead: the plane wherever the centre is inside.
    const SectionDrum walled = composite();
    EXPECT_DOUBLE_EQ(walled.periodic_length(), 0.0);
    EXPECT_EQ(contacts_of(walled, Vec3(0, 0, h), r).size, 1);
    EXPECT_EQ(contacts_of(drum, Vec3(0, 0, h), r).size, 0);

    // One periodic section: no axial wall at all; side-wall ids the same in every image.
    const SectionDrum one(drum_spec({star_spec(5, 2, R, W)}, sim::AxialBoundary::periodic));
    EXPECT_FALSE(one.has_wall(0));
    EXPECT_EQ(contacts_of(one, Vec3(0, 0, 1e-5), r).size, 0);
    const sim::WallContacts a = contacts_of(one, Vec3(0, R - 0.004, 0.2 * W), r);
    const sim::WallContacts b = contacts_of(one, Vec3(0, R - 0.004, 0.2 * W + 3 * W), r);
    ASSERT_EQ(a.size, 2);
    ASSERT_EQ(b.size, 2);
    EXPECT_EQ(a.items[0].feature, b.items[0].feature);
    EXPECT_NEAR(b.items[0].point.z(), 0.2 * W + 3 * W, 1e-15);
}

TEST(SectionDrum, SectionsOfTheSameOutlineShareOneWall) {
    // Two equal pentagons (the second's first vertex one step on: the same outline), then a
    // pentagram; periodic, so the pentagram meets the first pentagon at z = 0.
    const SectionDrum drum(
        drum_spec({polygon_spec(5, R, W), polygon_spec(5, R, W, 72 * deg), star_spec(5, 2, R, W)},
                  sim::AxialBoundary::periodic));
    EXPECT_EQ(drum.section_count(), 3);
    EXPECT_FALSE(drum.has_wall(1));
    EXPECT_TRUE(drum.has_wall(2));
    EXPECT_EQ(drum.segment_of_section(0), drum.segment_of_section(1));
    EXPECT_NE(drum.segment_of_section(1), drum.segment_of_section(2));
    EXPECT_EQ(contacts_of(drum, Vec3(0, 0, W + 1e-4), r).size, 0);
    // A sphere on face 0 keeps its feature as it crosses z = W.
    const Vec2 dir = on_circle(1.0, 36 * deg);
    const double a = R * std::cos(36 * deg) - 0.001;
    const sim::WallContacts below = contacts_of(drum, Vec3(a * dir.x(), a * dir.y(), W - 1e-4), r);
    const sim::WallContacts above = contacts_of(drum, Vec3(a * dir.x(), a * dir.y(), W + 1e-4), r);
    ASSERT_EQ(below.size, 1);
    ASSERT_EQ(above.size, 1);
    EXPECT_EQ(below.items[0].feature, above.items[0].feature);
    EXPECT_EQ(drum.section_of(Vec3(0, 0, W + 1e-4)), 1);
    EXPECT_EQ(drum.section_of(Vec3(0, 0, 2.5 * W)), 2);
    EXPECT_EQ(drum.section_of(Vec3(0, 0, 3.5 * W)), 0);
    EXPECT_EQ(drum.section_of(Vec3(0, 0, -0.5 * W)), 2);
}

TEST(SectionDrum, CircularSection) {
    const double Rc = 0.05;
    const SectionDrum drum(drum_spec({circle_spec(Rc, W)}, sim::AxialBoundary::periodic));
    sim::WallContacts w = contacts_of(drum, Vec3(0, Rc - 0.0013, 0.4 * W), r);
    ASSERT_EQ(w.size, 1);
    EXPECT_NEAR(w.items[0].overlap, r - 0.0013, 1e-15);
    EXPECT_LT((w.items[0].normal - Vec3(0, -1, 0)).norm(), 1e-15);
    EXPECT_LT((w.items[0].point - Vec3(0, Rc, 0.4 * W)).norm(), 1e-15);
    const double s = std::sqrt(0.5);
    w = contacts_of(drum, Vec3(s * (Rc + 0.001), s * (Rc + 0.001), 0.4 * W), r);
    ASSERT_EQ(w.size, 1);  // pushed through: overlap r + depth, normal back in
    EXPECT_NEAR(w.items[0].overlap, r + 0.001, 1e-15);
    EXPECT_LT((w.items[0].normal - Vec3(-s, -s, 0)).norm(), 1e-15);
    EXPECT_EQ(contacts_of(drum, Vec3(0, Rc - 0.0021, 0.4 * W), r).size, 0);
    EXPECT_NEAR(drum.volume(), pi * Rc * Rc * W, 1e-18);
}

TEST(SectionDrum, VolumeBoundsContainsAndBadSpecs) {
    const SectionDrum drum = composite();
    const double pentagon = 2.5 * R * R * std::sin(72 * deg);
    const double rho = R * (3.0 - std::sqrt(5.0)) / 2.0;
    const double pentagram = 5 * R * rho * std::sin(36 * deg);
    EXPECT_NEAR(drum.volume(), (pentagon + pentagram) * W, 1e-18);
    EXPECT_EQ(drum.section_count(), 2);
    EXPECT_DOUBLE_EQ(drum.length(), 2 * W);
    EXPECT_NEAR(drum.bounds_min().x(), -R * std::sin(72 * deg), 1e-15);
    EXPECT_NEAR(drum.bounds_max().x(), R * std::sin(72 * deg), 1e-15);
    EXPECT_NEAR(drum.bounds_min().y(), -R * std::cos(36 * deg), 1e-15);
    EXPECT_NEAR(drum.bounds_max().y(), R, 1e-15);
    EXPECT_EQ(drum.bounds_min().z(), 0.0);
    EXPECT_DOUBLE_EQ(drum.bounds_max().z(), 2 * W);

    const Vec2 between = on_circle(0.6 * R, 36 * deg);  // in the pentagon, not the pentagram
    EXPECT_TRUE(drum.contains(Vec3(between.x(), between.y(), 0.5 * W)));
    EXPECT_FALSE(drum.contains(Vec3(between.x(), between.y(), 1.5 * W)));
    EXPECT_TRUE(drum.contains(Vec3(0, 0, 1.5 * W)));
    EXPECT_FALSE(drum.contains(Vec3(0, 0, -1e-6)));
    EXPECT_FALSE(drum.contains(Vec3(0, 0, 2 * W + 1e-6)));
    EXPECT_TRUE(composite(sim::AxialBoundary::periodic).contains(Vec3(0, 0, 2 * W + 1e-6)));

    // The volume by counting points of a grid.
    long inside = 0;
    const int g = 200, gz = 20;
    const Vec3 lo = drum.bounds_min(), hi = drum.bounds_max();
    const Vec3 cell = (hi - lo).cwiseQuotient(Vec3(g, g, gz));
    for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j)
            for (int k = 0; k < gz; ++k)
                inside += drum.contains(lo + cell.cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5)));
    EXPECT_NEAR(inside * cell.prod() / drum.volume(), 1.0, 1e-2);

    EXPECT_THROW((void)SectionDrum(drum_spec({})), peptkit::core::ParameterError);
    EXPECT_THROW((void)SectionDrum(drum_spec({polygon_spec(5, R, 0.0)})),
                 peptkit::core::ParameterError);
    EXPECT_THROW((void)SectionDrum(drum_spec({polygon_spec(5, R, W), star_spec(5, 3, R, W)})),
                 peptkit::core::ParameterError);
    sim::SectionSpec mesh;
    mesh.shape = sim::SectionShape::mesh;
    mesh.width = W;
    EXPECT_THROW((void)SectionDrum(drum_spec({mesh})), peptkit::core::ParameterError);
}

// ---------------------------------------------------------------------------------------------
// Brute force: the deepest contact against the distance to a dense sampling of the surface.

struct SampledSection {
    std::vector<Vec2> vertices;  // empty: a circle
    double radius;
    std::vector<Vec2> samples, coarse;
    bool inside(const Vec2& p) const {
        return vertices.empty() ? p.norm() < radius : inside_polygon(vertices, p);
    }
};

// The distance from c to the surface of a drum of sections (the side walls, the junction
// planes' symmetric differences, the end walls), the outlines sampled every `step`.
double sampled_distance(const std::vector<SampledSection>& s, const std::vector<double>& z,
                        bool periodic, const Vec3& c, bool coarse = false) {
    const double length = z.back();
    const Vec2 p(c.x(), c.y());
    const auto nearest_sample = [&](const std::vector<Vec2>& v) {
        double best = 1e300;
        for (const Vec2& q : v) best = std::min(best, (q - p).squaredNorm());
        return best;
    };
    double best = 1e300;
    // Periodic images: the sphere's z and its neighbours.
    std::vector<double> shifts{0.0};
    if (periodic) shifts = {-length, 0.0, length};
    const std::size_t n = s.size();
    for (double shift : shifts) {
        const double cz = c.z() - shift;
        for (std::size_t j = 0; j < n; ++j) {
            const double dz = std::clamp(cz, z[j], z[j + 1]) - cz;
            best = std::min(best, nearest_sample(coarse ? s[j].coarse : s[j].samples) + dz * dz);
        }
        for (std::size_t b = 0; b <= n; ++b) {
            const double dz = cz - z[b];
            if (std::abs(dz) > 0.01) continue;
            const SampledSection* below = b > 0 ? &s[b - 1] : (periodic ? &s[n - 1] : nullptr);
            const SampledSection* above = b < n ? &s[b] : (periodic ? &s[0] : nullptr);
            const bool in_below = below && below->inside(p), in_above = above && above->inside(p);
            double d2 = 0.0;
            if (in_below == in_above) {  // not over the wall: its distance is to its boundary
                d2 = 1e300;
                if (below)
                    d2 = std::min(d2, nearest_sample(coarse ? below->coarse : below->samples));
                if (above)
                    d2 = std::min(d2, nearest_sample(coarse ? above->coarse : above->samples));
            }
            if (below && above && below->vertices == above->vertices &&
                below->radius == above->radius) {
                continue;  // no wall between equal sections
            }
            best = std::min(best, d2 + dz * dz);
        }
    }
    return std::sqrt(best);
}

void check_against_sampling(const std::vector<sim::SectionSpec>& specs, sim::AxialBoundary axial,
                            std::uint64_t seed) {
    const SectionDrum drum(drum_spec(specs, axial));
    const bool periodic = axial == sim::AxialBoundary::periodic;
    const double step = 1e-5, coarse_step = 5e-4;
    std::vector<SampledSection> sampled;
    std::vector<double> z{0.0};
    for (const sim::SectionSpec& sp : specs) {
        SampledSection ss;
        ss.radius = sp.circumradius;
        if (sp.shape == sim::SectionShape::circle) {
            ss.samples = sample_circle(sp.circumradius, step);
            ss.coarse = sample_circle(sp.circumradius, coarse_step);
        } else {
            ss.vertices = outline(sp.n, sp.shape == sim::SectionShape::star ? sp.m : 0,
                                  sp.circumradius, sp.angle);
            ss.samples = sample_outline(ss.vertices, step);
            ss.coarse = sample_outline(ss.vertices, coarse_step);
        }
        sampled.push_back(std::move(ss));
        z.push_back(z.back() + sp.width);
    }
    std::mt19937_64 rng(seed);
    const Vec3 lo = drum.bounds_min(), hi = drum.bounds_max();
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
        uz(periodic ? -z.back() : lo.z(), periodic ? 2 * z.back() : hi.z());
    int near = 0, deep = 0, multiple = 0;
    for (int trial = 0; trial < 200000 && near < 600; ++trial) {
        const Vec3 c(ux(rng), uy(rng), uz(rng));
        if (!drum.contains(c)) continue;
        // The coarse sampling overestimates the distance by at most half its step.
        if (sampled_distance(sampled, z, periodic, c, true) > 1.5 * r + coarse_step) continue;
        const double d = sampled_distance(sampled, z, periodic, c);
        if (d > 1.5 * r) continue;
        ++near;
        const sim::WallContacts w = contacts_of(drum, c, r);
        expect_consistent(w, c, r);
        // The sampling overestimates the distance by at most step^2 / (8 d).
        const double tol = 1.5 * std::min(0.5 * step, step * step / (8 * d)) + 1e-12;
        if (d > r + tol) {
            EXPECT_EQ(w.size, 0) << "at " << c.transpose() << ", surface " << d;
            continue;
        }
        if (d < r - tol) {
            ++deep;
            ASSERT_GE(w.size, 1) << "at " << c.transpose() << ", surface " << d;
            double deepest = 0.0;
            for (int i = 0; i < w.size; ++i) {
                deepest = std::max(deepest, w.items[static_cast<std::size_t>(i)].overlap);
                // No contact is closer than the surface.
                EXPECT_GE(r - w.items[static_cast<std::size_t>(i)].overlap, d - tol);
            }
            EXPECT_NEAR(deepest, r - d, tol) << "at " << c.transpose();
            multiple += w.size > 1;
        }
    }
    EXPECT_GT(near, 500);
    EXPECT_GT(deep, 200);
    EXPECT_GT(multiple, 0);
}

TEST(SectionDrum, DeepestContactMatchesASampledSurfaceWalled) {
    check_against_sampling({polygon_spec(5, R, W), star_spec(5, 2, R, W)},
                           sim::AxialBoundary::walls, 1);
}

TEST(SectionDrum, DeepestContactMatchesASampledSurfacePeriodic) {
    check_against_sampling({star_spec(5, 2, R, W), polygon_spec(5, R, W)},
                           sim::AxialBoundary::periodic, 2);
}

TEST(SectionDrum, DeepestContactMatchesASampledSurfaceMixedShapes) {
    // A circle, a rotated square and a {7/3} star: outlines that cross one another.
    check_against_sampling(
        {circle_spec(0.05, 0.006), polygon_spec(4, 0.06, 0.005, 0.3), star_spec(7, 3, R, 0.007)},
        sim::AxialBoundary::walls, 3);
}

// ---------------------------------------------------------------------------------------------
// Centres outside the free space (a sphere pushed through a wall): back out by the shortest way.

// The distance from p to a closed polygonal outline, plainly over its edges.
double distance_to_outline(const std::vector<Vec2>& v, const Vec2& p) {
    double best = 1e300;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % v.size()];
        const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (a + u * (b - a))).norm());
    }
    return best;
}

// The Letter's composite drum: the pentagram over z in [0, W), the pentagon over [W, 2W) (as in
// data-samples/scenarios/composite.toml); the junction wall is the pentagon outside the
// pentagram, facing +z.
SectionDrum star_then_pentagon(sim::AxialBoundary axial = sim::AxialBoundary::walls) {
    return SectionDrum(drum_spec({star_spec(5, 2, R, W), polygon_spec(5, R, W)}, axial));
}

TEST(SectionDrum, ACentrePastTheJunctionPlaneGetsThePlaneBackNotTheStarsSide) {
    // A sphere in the pentagon section over the junction wall (its (x, y) outside the
    // pentagram, at least r from either outline, so that nothing else is in reach), pushed so
    // that its centre lies `depth` below z = W: one contact, the plane it crossed, normal +z,
    // overlap r + depth, the plane's own feature id (boundary 1 seen from above: its tangential
    // spring carries on). Then the same through the other order of sections (the pentagon
    // below, crossed upwards) and through the periodic wrap at z = 0 in several images.
    const std::vector<Vec2> star = outline(5, 2, R, 0.0), pentagon = outline(5, 0, R, 0.0);
    struct Case {
        SectionDrum drum;
        double plane;  // z of the junction
        double up;     // +1: the pentagon section lies above the plane, -1: below
        std::int64_t feature;
        double period;
    };
    const std::vector<Case> cases = {
        {star_then_pentagon(), W, +1.0, id(3, 1), 0.0},
        {composite(), W, -1.0, id(3, 0), 0.0},
        {composite(sim::AxialBoundary::periodic), 0.0, +1.0, id(1, 1), 2 * W},
    };
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> ux(-R, R), uy(-R, R), udepth(0.0, 0.9 * r);
    for (const Case& k : cases) {
        int tested = 0;
        while (tested < 3000) {
            const Vec2 p(ux(rng), uy(rng));
            if (!inside_polygon(pentagon, p) || inside_polygon(star, p)) continue;
            if (distance_to_outline(star, p) < r || distance_to_outline(pentagon, p) < r) continue;
            const double depth = 0.9 * r - udepth(rng);  // in (0, 0.9 r]
            const double image = k.period * static_cast<double>(tested % 5 - 2);
            const double z_plane = k.plane + image;
            const Vec3 c(p.x(), p.y(), z_plane - k.up * depth);
            ASSERT_FALSE(k.drum.contains(c));
            const sim::WallContacts w = contacts_of(k.drum, c, r);
            ASSERT_EQ(w.size, 1) << c.transpose();
            const sim::WallContact& got = w.items[0];
            EXPECT_EQ(got.normal, Vec3(0, 0, k.up)) << c.transpose();
            EXPECT_NEAR(got.overlap, r + depth, 1e-15) << c.transpose();
            EXPECT_LT((got.point - Vec3(p.x(), p.y(), z_plane)).norm(), 1e-15);
            EXPECT_EQ(got.feature, k.feature);
            expect_consistent(w, c, r);
            // Just before the crossing, the same plane with the same feature.
            const sim::WallContacts before =
                contacts_of(k.drum, Vec3(p.x(), p.y(), z_plane + k.up * depth), r);
            ASSERT_EQ(before.size, 1);
            EXPECT_EQ(before.items[0].feature, got.feature);
            EXPECT_EQ(before.items[0].normal, got.normal);
            EXPECT_NEAR(before.items[0].overlap, r - depth, 1e-15);
            ++tested;
        }
    }
}

TEST(SectionDrum, PastTheJunctionNearAWallTheLeastPenetrationWins) {
    const SectionDrum drum = star_then_pentagon();
    const std::vector<Vec2> star = outline(5, 2, R, 0.0), pentagon = outline(5, 0, R, 0.0);
    std::mt19937_64 rng(22);
    std::uniform_real_distribution<double> ux(-R, R), uy(-R, R), udepth(0.0, 0.9 * r);
    int near_star = 0, near_pentagon = 0;
    for (int trial = 0; trial < 400000 && (near_star < 1000 || near_pentagon < 1000); ++trial) {
        const Vec2 p(ux(rng), uy(rng));
        if (!inside_polygon(pentagon, p) || inside_polygon(star, p)) continue;
        const double e = distance_to_outline(star, p), d = distance_to_outline(pentagon, p);
        if (e >= r && d >= r) continue;  // the previous test's ground
        const double depth = 0.9 * r - udepth(rng);
        if (std::abs(e - depth) < 1e-9) continue;  // a tie between the two ways out
        const Vec3 c(p.x(), p.y(), W - depth);
        const sim::WallContacts w = contacts_of(drum, c, r);
        expect_consistent(w, c, r);
        if (e < depth) {
            // Closer to the pentagram's side wall than to the plane: back into the pentagram
            // (the star's edge, or its reflex vertex), through the wall it is nearest to.
            ++near_star;
            ASSERT_EQ(w.size, 1) << c.transpose();
            EXPECT_NEAR(w.items[0].overlap, r + e, 1e-12) << c.transpose();
            EXPECT_EQ(w.items[0].normal.z(), 0.0);
            EXPECT_TRUE(drum.section(0).contains(Vec2(p.x() + 1.01 * e * w.items[0].normal.x(),
                                                      p.y() + 1.01 * e * w.items[0].normal.y())));
            EXPECT_EQ(w.items[0].feature >> 32, 0);  // the pentagram's side wall
            continue;
        }
        // The plane, r + depth, and the pentagon's side wall where it is in reach, as the sphere
        // had them before it crossed (no contact with the pentagram's side wall).
        ++near_pentagon;
        double plane = 0.0, side = 0.0;
        int planes = 0, sides = 0;
        for (int i = 0; i < w.size; ++i) {
            const sim::WallContact& k = w.items[static_cast<std::size_t>(i)];
            if (k.normal == Vec3(0, 0, 1)) {
                ++planes;
                plane = k.overlap;
                EXPECT_EQ(k.feature, id(3, 1));
            } else {
                ++sides;
                side = std::max(side, k.overlap);
                EXPECT_EQ(k.normal.z(), 0.0);
                EXPECT_EQ(k.feature >> 32, 2);  // the pentagon's side wall
            }
        }
        ASSERT_EQ(planes, 1) << c.transpose();
        EXPECT_NEAR(plane, r + depth, 1e-15);
        if (d < r) {
            EXPECT_GE(sides, 1);
            EXPECT_NEAR(side, r - d, 1e-12) << c.transpose();
        } else {
            EXPECT_EQ(sides, 0) << c.transpose();
        }
    }
    EXPECT_GE(near_star, 1000);
    EXPECT_GE(near_pentagon, 1000);
}

TEST(SectionDrum, ACentreOutsideBothOutlinesPastTheJunctionGetsThePentagonWall) {
    // Pushed through the corner of the pentagon's side wall and the junction plane: outside the
    // pentagon by e and below z = W by h (in the pentagram's section, far outside the
    // pentagram): back through the pentagon's face, which it crossed, not into the star.
    const SectionDrum drum = star_then_pentagon();
    const Vec2 dir = on_circle(1.0, 36 * deg);  // the middle of the pentagon's face 0
    const double a = R * std::cos(36 * deg);
    for (auto [e, h] : {std::pair{0.0004, 0.0003}, {0.0002, 0.0011}, {0.001, 0.0001}}) {
        const Vec3 c(dir.x() * (a + e), dir.y() * (a + e), W - h);
        const sim::WallContacts w = contacts_of(drum, c, r);
        ASSERT_EQ(w.size, 1);
        EXPECT_NEAR(w.items[0].overlap, r + e, 1e-15);
        EXPECT_LT((w.items[0].normal - Vec3(-dir.x(), -dir.y(), 0)).norm(), 1e-12);
        EXPECT_EQ(w.items[0].feature, id(2, 0));
        // The same as just above the plane, where it is in the pentagon's section.
        const sim::WallContacts above = contacts_of(drum, Vec3(c.x(), c.y(), W + h), r);
        ASSERT_EQ(above.size, 1);
        EXPECT_EQ(above.items[0].feature, w.items[0].feature);
        EXPECT_NEAR(above.items[0].overlap, w.items[0].overlap, 1e-15);
    }
}

TEST(SectionDrum, ACentrePastAnEndWallGetsThePlaneBack) {
    // Over either end wall, with its (x, y) inside the section and at least r from the side
    // wall: one contact, the end wall, normal back in, overlap r + depth.
    const SectionDrum drum = star_then_pentagon();
    const std::vector<Vec2> star = outline(5, 2, R, 0.0), pentagon = outline(5, 0, R, 0.0);
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> ux(-R, R), uy(-R, R), udepth(0.0, 0.9 * r);
    for (const bool low : {true, false}) {
        const std::vector<Vec2>& shape = low ? star : pentagon;
        int tested = 0;
        while (tested < 2000) {
            const Vec2 p(ux(rng), uy(rng));
            if (!inside_polygon(shape, p) || distance_to_outline(shape, p) < r) continue;
            const double depth = 0.9 * r - udepth(rng);
            const Vec3 c(p.x(), p.y(), low ? -depth : 2 * W + depth);
            const sim::WallContacts w = contacts_of(drum, c, r);
            ASSERT_EQ(w.size, 1) << c.transpose();
            EXPECT_EQ(w.items[0].normal, Vec3(0, 0, low ? 1 : -1));
            EXPECT_NEAR(w.items[0].overlap, r + depth, 1e-15);
            EXPECT_EQ(w.items[0].feature, low ? id(1, 1) : id(5, 0));
            ++tested;
        }
    }
}

TEST(SectionDrum, ACentreJustOutsideASideWallGetsTheSideWallBack) {
    const SectionDrum drum = star_then_pentagon();
    const CrossSection& star = drum.section(0);
    const Vec2 a = star.vertices()[0], b = star.vertices()[1];
    const Vec2 nrm = Vec2(-(b - a).y(), (b - a).x()).normalized();  // into the pentagram
    const Vec2 foot = 0.3 * a + 0.7 * b;
    for (const double e : {1e-6, 0.0003, 0.0015}) {
        const double tol = 4e-16 * R / e;  // the normal, a difference over e
        // Through the pentagram's face 0, in the middle of its section: the face, back in.
        const Vec2 q = foot - e * nrm;
        Vec3 c(q.x(), q.y(), 0.5 * W);
        sim::WallContacts w = contacts_of(drum, c, r);
        ASSERT_EQ(w.size, 1);
        EXPECT_NEAR(w.items[0].overlap, r + e, 1e-15);
        EXPECT_LT((w.items[0].normal - Vec3(nrm.x(), nrm.y(), 0)).norm(), tol);
        EXPECT_EQ(w.items[0].feature, id(0, 0));
        // The same, a little under the junction (farther from it than e): still the face.
        c.z() = W - 1.5 * e - 1e-6;
        w = contacts_of(drum, c, r);
        ASSERT_EQ(w.size, 1);
        EXPECT_EQ(w.items[0].feature, id(0, 0));
        EXPECT_NEAR(w.items[0].overlap, r + e, 1e-15);
        // Nearer to the junction than to the face: up through the plane, into the pentagon.
        c.z() = W - 0.5 * e;
        w = contacts_of(drum, c, r);
        ASSERT_GE(w.size, 1);
        EXPECT_EQ(w.items[0].normal, Vec3(0, 0, 1));
        EXPECT_NEAR(w.items[0].overlap, r + 0.5 * e, 1e-15);
        // Through the pentagon's face 0 in its section: that face.
        const Vec2 dir = on_circle(1.0, 36 * deg);
        const double ra = R * std::cos(36 * deg) + e;
        w = contacts_of(drum, Vec3(ra * dir.x(), ra * dir.y(), 1.5 * W), r);
        ASSERT_EQ(w.size, 1);
        EXPECT_NEAR(w.items[0].overlap, r + e, 1e-15);
        EXPECT_LT((w.items[0].normal - Vec3(-dir.x(), -dir.y(), 0)).norm(), tol);
        EXPECT_EQ(w.items[0].feature, id(2, 0));
    }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The wall neighbour list: contacts through a plan are the full query's, bit for bit, for every
// sphere moved and grown by less than the plan's margin.

namespace {

void expect_same_contacts(const sim::WallContacts& planned, const sim::WallContacts& full,
                          const Vec3& c) {
    ASSERT_EQ(planned.size, full.size) << "at " << c.transpose();
    for (int i = 0; i < full.size; ++i) {
        const sim::WallContact& a = planned.items[static_cast<std::size_t>(i)];
        const sim::WallContact& b = full.items[static_cast<std::size_t>(i)];
        EXPECT_EQ(a.feature, b.feature) << "at " << c.transpose();
        EXPECT_EQ(a.overlap, b.overlap) << "at " << c.transpose();
        EXPECT_EQ(a.point, b.point) << "at " << c.transpose();
        EXPECT_EQ(a.normal, b.normal) << "at " << c.transpose();
    }
}

// Spheres planned at random centres near the walls, then moved by up to 0.75 of the margin and
// grown by up to 0.2 of it (the engine's bounds, dem_impl.hpp): planned and full queries agree.
// Returns how many planned queries found contacts.
int check_plans(const SectionDrum& drum, std::uint64_t seed, bool expect_plans = true) {
    std::mt19937_64 rng(seed);
    const Vec3 lo = drum.bounds_min(), hi = drum.bounds_max();
    const double length = drum.length();
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
        uz(drum.periodic() ? -0.5 * length : 0.0, drum.periodic() ? 1.5 * length : length),
        unit(-1.0, 1.0), radius(0.00125, 0.002);
    const double margin = 0.0004;  // a skin of a tenth of the largest diameter
    int planned = 0, touching = 0;
    for (int trial = 0; trial < 40000; ++trial) {
        const Vec3 c0(ux(rng), uy(rng), uz(rng));
        const double r0 = radius(rng);
        if (!drum.contains(c0)) continue;
        sim::WallContacts near;
        if (drum.contacts(c0, r0 + margin, near) == 0) continue;  // the engine plans only these
        const SectionDrum::Plan plan = drum.plan(c0, r0, margin);
        planned += plan.section >= 0;
        for (int move = 0; move < 4; ++move) {
            Vec3 step(unit(rng), unit(rng), unit(rng));
            step *= 0.75 * margin * std::abs(unit(rng)) / step.norm();
            const Vec3 c = c0 + step;
            const double r = r0 + 0.2 * margin * std::abs(unit(rng));
            sim::WallContacts through_plan;
            const int n = drum.contacts(c, r, plan, through_plan);
            EXPECT_EQ(n, through_plan.size);
            expect_same_contacts(through_plan, contacts_of(drum, c, r), c);
            touching += plan.section >= 0 && n > 0;
        }
    }
    if (expect_plans) {
        EXPECT_GT(planned, 1000);
        EXPECT_GT(touching, 1000);
    } else {
        EXPECT_EQ(planned, 0);
    }
    return touching;
}

}  // namespace

TEST(SectionDrumPlan, PlannedContactsAreTheFullQueryWalled) {
    check_plans(SectionDrum(drum_spec({polygon_spec(5, R, W), star_spec(5, 2, R, W)})), 11);
}

TEST(SectionDrumPlan, PlannedContactsAreTheFullQueryPeriodic) {
    check_plans(SectionDrum(drum_spec({star_spec(5, 2, R, W), polygon_spec(5, R, W)},
                                      sim::AxialBoundary::periodic)),
                12);
}

TEST(SectionDrumPlan, PlannedContactsAreTheFullQueryMixedShapes) {
    // Outlines that cross: a circle, a rotated square and a {7/3} star, with narrow sections so
    // that spheres reach both planes.
    check_plans(SectionDrum(drum_spec({circle_spec(0.05, 0.004), polygon_spec(4, 0.06, 0.004, 0.3),
                                       star_spec(7, 3, R, 0.004)})),
                13);
}

TEST(SectionDrumPlan, AnOutlineOfMoreThan32EdgesIsNeverPlanned) {
    // A 40-gon: no plan, and the query through the empty plan is the full one.
    check_plans(SectionDrum(drum_spec({polygon_spec(40, R, W)})), 14, false);
}

TEST(SectionDrumPlan, NearestAmongEveryEdgeIsNearest) {
    // nearest_among() with every edge is nearest() for points inside, bit for bit.
    const CrossSection star = CrossSection::star(5, 2, R, 0.1);
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> u(-R, R);
    int found = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec2 p(u(rng), u(rng));
        if (!star.contains(p)) continue;
        sim::OutlinePoints a, b;
        star.nearest(p, 0.004, a);
        star.nearest_among(p, 0.004, star.edges_within(p, 0.004), b);
        ASSERT_EQ(a.size, b.size) << p.transpose();
        for (int i = 0; i < a.size; ++i) {
            EXPECT_EQ(a.items[static_cast<std::size_t>(i)].feature,
                      b.items[static_cast<std::size_t>(i)].feature);
            EXPECT_EQ(a.items[static_cast<std::size_t>(i)].distance,
                      b.items[static_cast<std::size_t>(i)].distance);
        }
        found += a.size;
    }
    EXPECT_GT(found, 500);
}
