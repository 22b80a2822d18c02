// Triangle-mesh walls: STL files read and written (binary, ASCII, a binary header beginning with
// "solid", bad files with the byte or line at fault), the meshes of analytic drums (closed,
// outward, their volumes in closed form, inside tests against an independent point-in-polygon),
// and the contact rule on them: one contact on a face or a seam of coplanar triangles, on a ridge
// or at a reflex edge, two in a star's tip or a wall-cap corner, three in a 3-face corner; the
// grid against a brute-force search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/stl_file.hpp"
#include "peptkit/sim/triangle_mesh.hpp"
#include "temp_dir.hpp"

namespace {

namespace sim = peptkit::sim;
using sim::Vec3;
using Vec2 = Eigen::Vector2d;
constexpr double pi = std::numbers::pi;

// ---- Shapes ---------------------------------------------------------------------------------

sim::SectionSpec polygon(int n, double r, double width, double angle = 0.0) {
    sim::SectionSpec s;
    s.shape = sim::SectionShape::polygon;
    s.n = n;
    s.circumradius = r;
    s.width = width;
    s.angle = angle;
    return s;
}

sim::SectionSpec star(int n, int m, double r, double width, double angle = 0.0) {
    sim::SectionSpec s = polygon(n, r, width, angle);
    s.shape = sim::SectionShape::star;
    s.m = m;
    return s;
}

sim::SectionSpec circle(double r, double width) {
    sim::SectionSpec s = polygon(0, r, width);
    s.shape = sim::SectionShape::circle;
    return s;
}

sim::DrumSpec drum(std::vector<sim::SectionSpec> sections) {
    sim::DrumSpec d;
    d.sections = std::move(sections);
    return d;
}

// The outline's corners, counter-clockwise, computed here from the definition (angles from +y).
std::vector<Vec2> corners(const sim::SectionSpec& s, int circle_segments = 128) {
    std::vector<Vec2> out;
    auto at = [](double theta, double rho) {
        return Vec2(-rho * std::sin(theta), rho * std::cos(theta));
    };
    if (s.shape == sim::SectionShape::star) {
        const double inner =
            s.circumradius * std::cos(pi * s.m / s.n) / std::cos(pi * (s.m - 1) / s.n);
        for (int k = 0; k < s.n; ++k) {
            out.push_back(at(s.angle + 2 * pi * k / s.n, s.circumradius));
            out.push_back(at(s.angle + 2 * pi * k / s.n + pi / s.n, inner));
        }
    } else {
        const int n = s.shape == sim::SectionShape::circle ? circle_segments : s.n;
        for (int k = 0; k < n; ++k) out.push_back(at(s.angle + 2 * pi * k / n, s.circumradius));
    }
    return out;
}

// Even-odd crossing test, independent of the mesh code.
bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2 &a = poly[i], &b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
            in = !in;
        }
    }
    return in;
}

bool inside_drum(const sim::DrumSpec& d, const Vec3& p) {
    double z0 = 0.0;
    for (const auto& s : d.sections) {
        if (p.z() > z0 && p.z() < z0 + s.width) return inside_polygon(corners(s), p.head<2>());
        z0 += s.width;
    }
    return false;
}

// Two points of an outline edge's line; its inward unit normal (towards the axis side).
Vec2 inward_normal(const Vec2& a, const Vec2& b) {
    const Vec2 e = (b - a).normalized();
    return Vec2(-e.y(), e.x());  // left of a counter-clockwise edge
}

Vec3 xyz(const Vec2& p, double z) {
    return Vec3(p.x(), p.y(), z);
}

std::vector<sim::WallContact> contacts_of(const sim::MeshWalls& w, const Vec3& c, double r) {
    sim::WallContacts out;
    const int n = w.contacts(c, r, out);
    EXPECT_EQ(n, out.size);
    return {out.items.begin(), out.items.begin() + out.size};
}

bool is_face(const sim::MeshWalls& w, const sim::WallContact& c) {
    return c.feature < static_cast<std::int64_t>(w.mesh().triangle_count());
}
bool is_edge(const sim::MeshWalls& w, const sim::WallContact& c) {
    return !is_face(w, c) && c.feature < w.vertex_feature(0);
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (p - (a + s * (b - a))).norm();
}

// Plainly: to the plane if the foot falls inside the triangle, else to the nearest side.
double distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 foot = p - n.dot(p - a) * n;
    const bool in = n.dot((b - a).cross(foot - a)) >= 0 && n.dot((c - b).cross(foot - b)) >= 0 &&
                    n.dot((a - c).cross(foot - c)) >= 0;
    if (in) return std::abs(n.dot(p - a));
    return std::min(
        {distance_to_segment(p, a, b), distance_to_segment(p, b, c), distance_to_segment(p, c, a)});
}

constexpr double R = 0.06, W = 0.02;  // m, circumradius and width of the test drums
constexpr double max_r = 0.004;       // m, the largest sphere radius of the walls' grid

// A closed unit cube [0, 0.5]^3 from corners (float-exact coordinates), outward.
std::vector<std::array<Vec3, 3>> cube_corners() {
    const double s = 0.5;
    std::vector<Vec3> v;
    for (int i = 0; i < 8; ++i) v.emplace_back(s * (i & 1), s * ((i >> 1) & 1), s * ((i >> 2) & 1));
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    std::vector<std::array<Vec3, 3>> out;
    for (const auto& q : quads) {
        out.push_back({v[q[0]], v[q[1]], v[q[2]]});
        out.push_back({v[q[0]], v[q[2]], v[q[3]]});
    }
    return out;
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const peptkit::core::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

// ---- The mesh -------------------------------------------------------------------------------

TEST(SimTriangleMesh, CornersWeldIntoACubeWithItsAdjacency) {
    const auto m = sim::TriangleMesh::from_corners(cube_corners(), "cube");
    EXPECT_EQ(m.vertex_count(), 8u);
    EXPECT_EQ(m.triangle_count(), 12u);
    EXPECT_EQ(m.edge_count(), 18u);  // 12 cube edges and 6 diagonals
    EXPECT_TRUE(m.is_closed());
    EXPECT_DOUBLE_EQ(m.signed_volume(), 0.125);
    for (std::size_t e = 0; e < m.edge_count(); ++e) EXPECT_EQ(m.edge_triangles(e).size(), 2u);
    std::size_t around = 0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) around += m.vertex_triangles(v).size();
    EXPECT_EQ(around, 36u);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const auto e = m.edges()[m.triangle_edge(t, k)];
            const auto a = m.triangles()[t][k], b = m.triangles()[t][(k + 1) % 3];
            EXPECT_EQ(e[0], std::min(a, b));
            EXPECT_EQ(e[1], std::max(a, b));
        }
    }
}

TEST(SimTriangleMesh, BadTrianglesAndOpenSurfacesAreNamed) {
    auto c = cube_corners();
    c[3][1] = c[3][0];
    EXPECT_NE(error_of([&] {
                  sim::TriangleMesh::from_corners(c, "box.stl");
              }).find("box.stl: triangle 4 is degenerate"),
              std::string::npos);
    c = cube_corners();
    c[5][2] = Vec3(0.5, std::nan(""), 0);
    EXPECT_NE(error_of([&] { sim::TriangleMesh::from_corners(c, "box.stl"); }).find("non-finite"),
              std::string::npos);
    c = cube_corners();
    c.pop_back();
    const auto open = sim::TriangleMesh::from_corners(c, "open.stl");
    EXPECT_FALSE(open.is_closed());
    EXPECT_EQ(error_of([&] { open.check_closed(); }),
              "open.stl: not a closed surface (every edge in exactly two triangles, in opposite "
              "directions): 3 edges fail, the first from (0.5, 0, 0) m to (0.5, 0, 0.5) m is in 1 "
              "triangle (a hole)");
    c = cube_corners();
    std::swap(c[0][1], c[0][2]);
    EXPECT_NE(error_of([&] {
                  sim::TriangleMesh::from_corners(c, "flip.stl").check_closed();
              }).find("same direction"),
              std::string::npos);
    EXPECT_THROW(sim::MeshWalls(open, max_r), peptkit::core::InputError);
}

// ---- STL files ------------------------------------------------------------------------------

TEST(SimStl, BinaryAndAsciiRoundTrips) {
    peptkit::testing::TempDir dir;
    const auto cube = sim::TriangleMesh::from_corners(cube_corners(), "cube");
    for (auto enc : {sim::StlEncoding::binary, sim::StlEncoding::ascii}) {
        const std::string path = dir.file(enc == sim::StlEncoding::binary ? "b.stl" : "a.stl");
        sim::write_stl(path, cube, enc);
        const auto back = sim::read_stl(path);
        EXPECT_EQ(back.source(), path);
        EXPECT_EQ(back.vertices(), cube.vertices());
        EXPECT_EQ(back.triangles(), cube.triangles());
    }
    EXPECT_EQ(read_bytes(dir.file("b.stl")).size(), 84u + 50u * 12u);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.stl", "b.stl"}));

    // The pentagram drum: ASCII keeps the doubles, binary rounds them to floats.
    const auto m = sim::drum_mesh(drum({star(5, 2, R, W, 0.3)}));
    sim::write_stl(dir.file("m.stl"), m, sim::StlEncoding::ascii);
    const auto ascii = sim::read_stl(dir.file("m.stl"));
    EXPECT_EQ(ascii.vertices(), m.vertices());
    EXPECT_EQ(ascii.triangles(), m.triangles());
    sim::write_stl(dir.file("m.stl"), m);
    const auto binary = sim::read_stl(dir.file("m.stl"));
    ASSERT_EQ(binary.vertex_count(), m.vertex_count());
    EXPECT_EQ(binary.triangles(), m.triangles());
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        EXPECT_LT((binary.vertices()[v] - m.vertices()[v]).norm(), 1e-8);
    }
    EXPECT_TRUE(binary.is_closed());
}

TEST(SimStl, BinaryWhoseHeaderBeginsWithSolid) {
    peptkit::testing::TempDir dir;
    const auto cube = sim::TriangleMesh::from_corners(cube_corners(), "cube");
    sim::write_stl(dir.file("b.stl"), cube);
    std::string bytes = read_bytes(dir.file("b.stl"));
    bytes.replace(0, 12, "solid  cube ");
    const auto back = sim::read_stl(dir.write("s.stl", bytes));
    EXPECT_EQ(back.vertices(), cube.vertices());
    EXPECT_EQ(back.triangles(), cube.triangles());
    // Cut short, it is still reported as a binary file (it holds NUL bytes), at its last record.
    const std::string cut = dir.write("cut.stl", bytes.substr(0, bytes.size() - 7));
    EXPECT_EQ(error_of([&] {
                  sim::read_stl(cut);
              }).rfind(cut + ": byte 634: binary STL cut short: triangle 12 of 12", 0),
              0u);
}

TEST(SimStl, AsciiWithOddLayoutAndTwoSolids) {
    peptkit::testing::TempDir dir;
    std::string text = "  solid first part\n";
    const auto c = cube_corners();
    for (std::size_t t = 0; t < c.size(); ++t) {
        if (t == 6) text += "endsolid first\nSOLID second\n";
        text += "facet normal 0 0 +1e0\n outer   loop\n";
        for (const Vec3& p : c[t]) {
            text += "\tVertex " + std::to_string(p.x()) + "  " + std::to_string(p.y()) + " " +
                    std::to_string(p.z()) + "\n";
        }
        text += "endloop endfacet\n";
    }
    text += "endsolid";
    const auto m = sim::read_stl(dir.write("x.stl", text));
    EXPECT_EQ(m.triangle_count(), 12u);
    EXPECT_EQ(m.vertex_count(), 8u);
    EXPECT_TRUE(m.is_closed());
    EXPECT_DOUBLE_EQ(m.signed_volume(), 0.125);
}

TEST(SimStl, BadFilesSayWhere) {
    peptkit::testing::TempDir dir;
    const auto cube = sim::TriangleMesh::from_corners(cube_corners(), "cube");
    sim::write_stl(dir.file("b.stl"), cube);
    const std::string bytes = read_bytes(dir.file("b.stl"));

    const std::string cut = dir.write("cut.stl", bytes.substr(0, 84 + 50 * 5 + 20));
    EXPECT_EQ(error_of([&] { sim::read_stl(cut); }),
              cut +
                  ": byte 334: binary STL cut short: triangle 6 of 12 (50 bytes each after an "
                  "84-byte start, 684 bytes in all) ends past the end of the file (354 bytes)");
    const std::string longer = dir.write("long.stl", bytes + "xyz");
    EXPECT_EQ(error_of([&] { sim::read_stl(longer); }),
              longer +
                  ": byte 684: binary STL of 12 triangles ends here, but the file goes on "
                  "to 687 bytes");
    std::string nan = bytes;
    const std::uint32_t bits = 0x7fc00000u;            // a quiet NaN
    const std::size_t at = 84 + 50 * 2 + 12 + 12 + 4;  // triangle 3, corner 2, y
    for (int k = 0; k < 4; ++k) nan[at + k] = static_cast<char>((bits >> (8 * k)) & 0xffu);
    const std::string nan_path = dir.write("nan.stl", nan);
    EXPECT_EQ(error_of([&] { sim::read_stl(nan_path); }),
              nan_path + ": byte 212: triangle 3, corner 2: a non-finite coordinate");
    const std::string tiny = dir.write("tiny.stl", "abc");
    EXPECT_NE(error_of([&] { sim::read_stl(tiny); }).find("tiny.stl: byte 3: not an STL file"),
              std::string::npos);
    EXPECT_NE(error_of([&] { sim::read_stl(dir.file("missing.stl")); }).find("cannot open"),
              std::string::npos);

    const std::string head = "solid t\nfacet normal 0 0 1\nouter loop\n";
    const std::string bad = dir.write("bad.stl", head + "vertex 0 0 0\nvertex 1 0 x\n");
    EXPECT_EQ(error_of([&] { sim::read_stl(bad); }), bad + ":5: expected a number, found 'x'");
    const std::string four = dir.write(
        "four.stl", head + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\nendloop\n");
    EXPECT_EQ(error_of([&] { sim::read_stl(four); }),
              four + ":7: expected 'endloop' (a facet has exactly three vertices), found 'vertex'");
    const std::string flat = dir.write(
        "flat.stl", "solid t\n" + std::string("facet normal 0 0 1\nouter loop\nvertex 0 0 0\n") +
                        "vertex 1 0 0\nvertex 2 0 0\nendloop\nendfacet\nendsolid\n");
    EXPECT_EQ(error_of([&] { sim::read_stl(flat); }),
              flat + ":2: facet 1 is degenerate (its corners on one line)");
    const std::string inf = dir.write("inf.stl", head + "vertex 0 0 inf\n");
    EXPECT_EQ(error_of([&] { sim::read_stl(inf); }), inf + ":4: a non-finite coordinate 'inf'");
    const std::string open = dir.write("open.stl", head + "vertex 0 0 0\n");
    EXPECT_EQ(error_of([&] { sim::read_stl(open); }),
              open + ":4: expected 'vertex' (a facet has three), found the end of the file");
    const std::string empty = dir.write("empty.stl", "solid nothing\nendsolid nothing\n");
    EXPECT_EQ(error_of([&] { sim::read_stl(empty); }), empty + ": holds no triangles");
}

// ---- Meshes of analytic drums ----------------------------------------------------------------

struct Case {
    const char* name;
    sim::DrumSpec spec;
    double volume;  // closed form, m^3
};

std::vector<Case> cases() {
    const double pentagon = 2.5 * R * R * std::sin(2 * pi / 5);
    const double rho = R * std::cos(2 * pi / 5) / std::cos(pi / 5);
    const double pentagram = 5 * R * rho * std::sin(pi / 5);  // 10 triangles R rho sin(36)/2
    const double circle128 = 64 * R * R * std::sin(2 * pi / 128);
    const double hexagon = 1.5 * std::sqrt(3.0) * R * R;
    return {
        {"pentagon", drum({polygon(5, R, W)}), pentagon * W},
        {"pentagram", drum({star(5, 2, R, W)}), pentagram * W},
        {"circle", drum({circle(R, W)}), circle128 * W},
        {"pentagram|pentagon", drum({star(5, 2, R, W), polygon(5, R, W)}),
         (pentagram + pentagon) * W},
        {"pentagon|pentagram", drum({polygon(5, R, W), star(5, 2, R, 1.5 * W)}),
         pentagon * W + pentagram * 1.5 * W},
        {"turned pentagram|pentagon", drum({star(5, 2, R, W, 0.3), polygon(5, 0.8 * R, W)}),
         (pentagram + pentagon * 0.64) * W},
        {"circle|hexagram|hexagon|hexagon",
         drum({circle(0.9 * R, W), star(6, 2, R, W, 0.1), polygon(6, R, W), polygon(6, R, W)}),
         0.81 * circle128 * W +
             6 * R * (R * std::cos(pi / 3) / std::cos(pi / 6)) * std::sin(pi / 6) * W +
             2 * hexagon * W},
    };
}

TEST(SimDrumMesh, ClosedOutwardWithTheClosedFormVolumes) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const auto m = sim::drum_mesh(c.spec);
        EXPECT_TRUE(m.is_closed());
        EXPECT_NO_THROW(m.check_closed());
        for (std::size_t e = 0; e < m.edge_count(); ++e) EXPECT_EQ(m.edge_triangles(e).size(), 2u);
        EXPECT_NEAR(m.signed_volume(), c.volume, 1e-12 * c.volume);  // positive: outward
        // Every triangle's normal points out of the free space: a point just inside the
        // triangle's centroid is in the drum, just outside is not.
        for (std::size_t t = 0; t < m.triangle_count(); ++t) {
            const Vec3 g = (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) / 3;
            EXPECT_TRUE(inside_drum(c.spec, g - 1e-7 * m.unit_normal(t))) << t;
            EXPECT_FALSE(inside_drum(c.spec, g + 1e-7 * m.unit_normal(t))) << t;
        }
        const sim::MeshWalls walls(m, max_r);
        EXPECT_NEAR(walls.volume(), c.volume, 1e-12 * c.volume);
    }
}

TEST(SimDrumMesh, ContainsAgreesWithAPointInPolygonTest) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.05, 1.05);
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const sim::MeshWalls walls(sim::drum_mesh(c.spec), max_r);
        const double length = sim::drum_section_planes(c.spec).back();
        int inside = 0;
        for (int i = 0; i < 3000; ++i) {
            const Vec3 p(R * u(rng), R * u(rng), length * (0.5 + 0.55 * u(rng)));
            const bool expected = inside_drum(c.spec, p);
            ASSERT_EQ(walls.contains(p), expected) << p.transpose();
            inside += expected;
        }
        EXPECT_GT(inside, 300);
        EXPECT_NEAR(walls.winding_number(Vec3(0, 0, length / 2)), 1.0, 1e-9);
        EXPECT_NEAR(walls.winding_number(Vec3(2 * R, 0, length / 2)), 0.0, 1e-9);
    }
}

TEST(SimDrumMesh, SectionPlanesAndBadSpecs) {
    const auto spec = drum({star(5, 2, R, W), polygon(5, R, 1.5 * W)});
    EXPECT_EQ(sim::drum_section_planes(spec), (std::vector<double>{0.0, W, 2.5 * W}));
    sim::MeshWalls walls(sim::drum_mesh(spec), max_r);
    EXPECT_EQ(walls.section_count(), 1);
    walls.set_section_planes(sim::drum_section_planes(spec));
    EXPECT_EQ(walls.section_count(), 2);
    EXPECT_EQ(walls.section_of(Vec3(0, 0, 0.5 * W)), 0);
    EXPECT_EQ(walls.section_of(Vec3(0, 0, 1.5 * W)), 1);
    EXPECT_EQ(walls.section_of(Vec3(0, 0, 9 * W)), 1);
    EXPECT_EQ(walls.periodic_length(), 0.0);
    EXPECT_THROW(walls.set_section_planes({1.0, 0.5}), peptkit::core::ParameterError);

    auto periodic = spec;
    periodic.axial = sim::AxialBoundary::periodic;
    EXPECT_THROW(sim::drum_mesh(periodic), peptkit::core::ParameterError);
    EXPECT_THROW(sim::drum_mesh(drum({star(5, 3, R, W)})), peptkit::core::ParameterError);
    EXPECT_THROW(sim::drum_mesh(drum({polygon(5, R, 0.0)})), peptkit::core::ParameterError);
    EXPECT_THROW(sim::drum_mesh(drum({})), peptkit::core::ParameterError);
}

// ---- Contacts -------------------------------------------------------------------------------

TEST(SimMeshWalls, OneContactOnAFaceAndOnTheSeamOfItsTwoTriangles) {
    const auto spec = drum({polygon(5, R, W)});
    const sim::MeshWalls walls(sim::drum_mesh(spec), max_r);
    const auto v = corners(spec.sections[0]);
    const Vec2 n = inward_normal(v[0], v[1]);
    const double r = 0.002, overlap = 2e-4;
    // Off the seam: the face interior.
    {
        const Vec2 foot = v[0] + 0.25 * (v[1] - v[0]);
        const auto got = contacts_of(walls, xyz(foot + (r - overlap) * n, 0.3 * W), r);
        ASSERT_EQ(got.size(), 1u);
        EXPECT_TRUE(is_face(walls, got[0]));
        EXPECT_NEAR(got[0].overlap, overlap, 1e-12);
        EXPECT_NEAR((got[0].normal - xyz(n, 0)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((got[0].point - xyz(foot, 0.3 * W)).norm(), 0.0, 1e-12);
    }
    // On the seam (the diagonal from (v1, 0) to (v0, W)) at several points along it, clear of
    // the end caps.
    for (double s : {0.2, 0.5, 0.77}) {
        const Vec2 foot = v[0] + s * (v[1] - v[0]);
        const double z = (1 - s) * W;
        const auto got = contacts_of(walls, xyz(foot + (r - overlap) * n, z), r);
        ASSERT_EQ(got.size(), 1u) << s;
        EXPECT_TRUE(is_edge(walls, got[0]));
        EXPECT_NEAR(got[0].overlap, overlap, 1e-12);
        EXPECT_NEAR((got[0].normal - xyz(n, 0)).norm(), 0.0, 1e-9);
    }
    // Clear of the wall: nothing.
    const Vec2 foot = v[0] + 0.25 * (v[1] - v[0]);
    EXPECT_TRUE(contacts_of(walls, xyz(foot + (r + 1e-6) * n, 0.3 * W), r).empty());
}

TEST(SimMeshWalls, TwoContactsInAPentagramTipOneAtItsReflexEdge) {
    const auto spec = drum({star(5, 2, R, W)});
    const sim::MeshWalls walls(sim::drum_mesh(spec), max_r);
    const auto v = corners(spec.sections[0]);  // v[0] the tip at +y, v[1] the next reflex corner
    const double overlap = 1.5e-4;
    {
        // On the tip's bisector (the y axis) at 0.1 R from the tip: sin(18 deg) 0.1 R from both.
        const double gap = 0.1 * R * std::sin(pi / 10), r = gap + overlap;
        const Vec3 c(0, R - 0.1 * R, 0.3 * W);
        const auto got = contacts_of(walls, c, r);
        ASSERT_EQ(got.size(), 2u);
        for (const auto& k : got) {
            EXPECT_TRUE(is_face(walls, k));
            EXPECT_NEAR(k.overlap, overlap, 1e-12);
            EXPECT_NEAR(k.normal.y(), -std::sin(pi / 10), 1e-12);  // the faces' inward normals
            EXPECT_NEAR(std::abs(k.normal.x()), std::cos(pi / 10), 1e-12);
        }
        EXPECT_NEAR(got[0].normal.x(), -got[1].normal.x(), 1e-12);
    }
    {
        // The vertical edge at the reflex corner v[1], approached from the axis side.
        const double r = 0.002;
        const Vec2 towards_axis = -v[1].normalized();
        const Vec3 c = xyz(v[1] + (r - overlap) * towards_axis, 0.3 * W);
        const auto got = contacts_of(walls, c, r);
        ASSERT_EQ(got.size(), 1u);
        EXPECT_TRUE(is_edge(walls, got[0]));
        EXPECT_NEAR(got[0].overlap, overlap, 1e-12);
        EXPECT_NEAR((got[0].normal - xyz(towards_axis, 0)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((got[0].point - xyz(v[1], 0.3 * W)).norm(), 0.0, 1e-12);
    }
}

TEST(SimMeshWalls, OneContactOnTheRidgeOfAPentagramPentagonJunction) {
    // Pentagram below z = W, pentagon above: the floor of the pentagon outside the pentagram
    // meets the pentagram's side wall in a ridge along the pentagram's outline at z = W.
    const auto spec = drum({star(5, 2, R, W), polygon(5, R, W)});
    const sim::MeshWalls walls(sim::drum_mesh(spec), max_r);
    const auto v = corners(spec.sections[0]);
    const Vec2 edge = v[0] + 0.4 * (v[1] - v[0]);
    const Vec2 n = inward_normal(v[0], v[1]);
    const double r = 0.002, overlap = 1e-4;
    const Vec3 dir = Vec3(n.x(), n.y(), 1.0).normalized();  // into the pentagram, and up
    const auto got = contacts_of(walls, xyz(edge, W) + (r - overlap) * dir, r);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_TRUE(is_edge(walls, got[0]));
    EXPECT_NEAR(got[0].overlap, overlap, 1e-12);
    EXPECT_NEAR((got[0].normal - dir).norm(), 0.0, 1e-12);
    // Above the floor, outside the pentagram: the floor alone (normal +z).
    const Vec2 over_floor = edge - 0.003 * n;
    const auto floor = contacts_of(walls, xyz(over_floor, W + r - overlap), r);
    ASSERT_EQ(floor.size(), 1u);
    EXPECT_TRUE(is_face(walls, floor[0]));
    EXPECT_NEAR(floor[0].overlap, overlap, 1e-12);
    EXPECT_NEAR((floor[0].normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(SimMeshWalls, TwoContactsInTheCornerOfASideWallAndAnEndCapThreeInA3FaceCorner) {
    const auto spec = drum({polygon(5, R, W)});
    const sim::MeshWalls walls(sim::drum_mesh(spec), max_r);
    const auto v = corners(spec.sections[0]);
    const double r = 0.002;
    {
        const Vec2 n = inward_normal(v[0], v[1]);
        const Vec2 foot = v[0] + 0.3 * (v[1] - v[0]);
        const auto got = contacts_of(walls, xyz(foot + (r - 1e-4) * n, r - 2e-4), r);
        ASSERT_EQ(got.size(), 2u);
        std::multiset<double> overlaps;
        for (const auto& k : got) {
            EXPECT_TRUE(is_face(walls, k));
            overlaps.insert(std::round(k.overlap * 1e9) / 1e9);
            if (std::abs(k.overlap - 2e-4) < 1e-12) {
                EXPECT_NEAR((k.normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
            } else {
                EXPECT_NEAR(k.overlap, 1e-4, 1e-12);
                EXPECT_NEAR((k.normal - xyz(n, 0)).norm(), 0.0, 1e-12);
            }
        }
        EXPECT_EQ(overlaps, (std::multiset<double>{1e-4, 2e-4}));
    }
    {
        // On the bisector of the corner v[0] (towards the axis), near the cap at z = W: two side
        // faces at 108 degrees and the cap, all at r - overlap.
        const double overlap = 1e-4, gap = r - overlap;
        const double along = gap / std::sin(0.3 * pi);  // from the corner, half-angle 54 deg
        const Vec3 c = xyz(v[0] - along * v[0].normalized(), W - gap);
        const auto got = contacts_of(walls, c, r);
        ASSERT_EQ(got.size(), 3u);
        int caps = 0;
        for (const auto& k : got) {
            EXPECT_NEAR(k.overlap, overlap, 1e-12);
            caps += std::abs(k.normal.z() + 1.0) < 1e-12;
        }
        EXPECT_EQ(caps, 1);  // the cap's contact is on the seam of two fan triangles: once
    }
    {
        // On the axis at the cap z = 0: the centre vertex of the cap's fan of five triangles.
        const auto got = contacts_of(walls, Vec3(0, 0, r - 1e-4), r);
        ASSERT_EQ(got.size(), 1u);
        EXPECT_EQ(got[0].feature, walls.vertex_feature(0));  // the first vertex the mesh uses
        EXPECT_NEAR(got[0].overlap, 1e-4, 1e-12);
        EXPECT_NEAR((got[0].normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
    }
}

TEST(SimMeshWalls, TheGridFindsWhatABruteForceSearchFinds) {
    const auto spec = drum({star(5, 2, R, W, 0.2), polygon(5, R, W)});
    const auto mesh = sim::drum_mesh(spec);
    const sim::MeshWalls grid(mesh, max_r);
    const sim::MeshWalls brute(mesh, 1.0);  // one cell holds every triangle
    EXPECT_EQ(brute.cell_size(), 2.0);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), ur(0.001, max_r);
    int touching = 0, several = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 c(R * u(rng), R * u(rng), W * (1.0 + 1.02 * u(rng)));
        if (!grid.contains(c)) continue;
        const double r = ur(rng);
        auto a = contacts_of(grid, c, r), b = contacts_of(brute, c, r);
        ASSERT_EQ(a.size(), b.size()) << c.transpose();
        auto by_feature = [](const auto& x, const auto& y) { return x.feature < y.feature; };
        std::sort(a.begin(), a.end(), by_feature);
        std::sort(b.begin(), b.end(), by_feature);
        double deepest = 0.0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(a[k].feature, b[k].feature);
            EXPECT_EQ(a[k].overlap, b[k].overlap);
            EXPECT_GT(a[k].overlap, 0.0);
            EXPECT_NEAR(a[k].normal.norm(), 1.0, 1e-12);
            EXPECT_NEAR((c - a[k].point).norm(), r - a[k].overlap, 1e-12);
            deepest = std::max(deepest, a[k].overlap);
        }
        // The deepest contact is at the distance from c to the surface (the global minimum is
        // one of the local ones), found here over every triangle.
        double nearest = 1e9;
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            nearest = std::min(nearest, distance_to_triangle(c, mesh.corner(t, 0),
                                                             mesh.corner(t, 1), mesh.corner(t, 2)));
        }
        if (nearest < r) {
            EXPECT_NEAR(deepest, r - nearest, 1e-12) << c.transpose();
        } else {
            EXPECT_TRUE(a.empty());
        }
        touching += !a.empty();
        several += a.size() > 1;
    }
    EXPECT_GT(touching, 200);
    EXPECT_GT(several, 5);
}

TEST(SimMeshWalls, ContactsFullBeyondCapacityKeepTheDeepest) {
    sim::WallContacts out;
    for (int i = 0; i < 10; ++i) out.add({Vec3::Zero(), Vec3::UnitZ(), 0.1 * ((i * 7) % 10), i});
    ASSERT_EQ(out.size, sim::WallContacts::capacity);
    std::set<std::int64_t> kept;
    for (int i = 0; i < out.size; ++i) kept.insert(out.items[i].feature);
    // Overlaps 0, 0.7, 0.4, 0.1, 0.8, 0.5, 0.2, 0.9, 0.6, 0.3: the two shallowest (0, 0.1) go.
    EXPECT_EQ(kept, (std::set<std::int64_t>{1, 2, 4, 5, 6, 7, 8, 9}));
}

// ---- Centres outside the mesh (a sphere pushed through the wall) ------------------------------

// The one contact of a centre outside: at the nearest surface point, normal from the centre to
// it (back into the free space), overlap r + distance.
void expect_way_back(const std::vector<sim::WallContact>& got, const Vec3& c, double r,
                     const Vec3& point, std::int64_t feature) {
    ASSERT_EQ(got.size(), 1u) << c.transpose();
    const double d = (point - c).norm();
    EXPECT_NEAR(got[0].overlap, r + d, 1e-12) << c.transpose();
    EXPECT_NEAR((got[0].point - point).norm(), 0.0, 1e-12) << c.transpose();
    EXPECT_NEAR((got[0].normal - (point - c) / d).norm(), 0.0, 1e-9) << c.transpose();
    EXPECT_EQ(got[0].feature, feature) << c.transpose();
}

// The feature of a mesh whose closest point to c is `point` (a face, edge or vertex), found here
// from the mesh's own vertices: a vertex if point is one, else an edge if it lies on one, else
// the face holding it.
std::int64_t feature_at(const sim::MeshWalls& walls, const Vec3& point) {
    const sim::TriangleMesh& m = walls.mesh();
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        if ((m.vertices()[v] - point).norm() < 1e-12) return walls.vertex_feature(v);
    }
    for (std::size_t e = 0; e < m.edge_count(); ++e) {
        const Vec3 &a = m.vertices()[m.edges()[e][0]], &b = m.vertices()[m.edges()[e][1]];
        if (distance_to_segment(point, a, b) < 1e-12) return walls.edge_feature(e);
    }
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        if (distance_to_triangle(point, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)) < 1e-12) {
            return walls.face_feature(t);
        }
    }
    return -1;
}

TEST(SimMeshWalls, ACentreBehindAFaceAnEdgeOrAVertexOfACubeIsPushedBackIn) {
    const sim::MeshWalls walls(sim::TriangleMesh::from_corners(cube_corners(), "cube"), max_r);
    const double r = 0.002;
    for (const double depth : {1e-7, 3e-4, 0.0018}) {
        // Below the face z = 0, off its diagonal seam: the face, normal +z.
        Vec3 c(0.2, 0.3, -depth), q(0.2, 0.3, 0.0);
        expect_way_back(contacts_of(walls, c, r), c, r, q, feature_at(walls, q));
        EXPECT_TRUE(is_face(walls, contacts_of(walls, c, r)[0]));
        // Below the seam of its two triangles: the seam's edge, still +z.
        c = Vec3(0.25, 0.25, -depth), q = Vec3(0.25, 0.25, 0.0);
        expect_way_back(contacts_of(walls, c, r), c, r, q, feature_at(walls, q));
        EXPECT_TRUE(is_edge(walls, contacts_of(walls, c, r)[0]));
        // Beyond the cube's edge x = z = 0, in its quarter: the edge, normal into the cube.
        const double a = 0.6 * depth, b = 0.8 * depth;
        c = Vec3(-a, 0.3, -b), q = Vec3(0.0, 0.3, 0.0);
        expect_way_back(contacts_of(walls, c, r), c, r, q, feature_at(walls, q));
        EXPECT_TRUE(is_edge(walls, contacts_of(walls, c, r)[0]));
        // Beyond the corner at the origin, in its octant: the vertex.
        c = Vec3(-0.48 * depth, -0.6 * depth, -0.64 * depth), q = Vec3::Zero();
        expect_way_back(contacts_of(walls, c, r), c, r, q, walls.vertex_feature(0));
        // Beyond the far corner (0.5, 0.5, 0.5), where no diagonal of a face ends.
        c = Vec3(0.5 + 0.36 * depth, 0.5 + 0.48 * depth, 0.5 + 0.8 * depth);
        q = Vec3(0.5, 0.5, 0.5);
        expect_way_back(contacts_of(walls, c, r), c, r, q, feature_at(walls, q));
    }
    // Inside, the same points mirrored in: r - distance, normal away from the wall, as before.
    auto got = contacts_of(walls, Vec3(0.2, 0.3, 3e-4), r);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_NEAR(got[0].overlap, r - 3e-4, 1e-15);
    EXPECT_EQ(got[0].normal, Vec3::UnitZ());
    // Farther out than r: nothing.
    EXPECT_TRUE(contacts_of(walls, Vec3(0.2, 0.3, -r - 1e-6), r).empty());
}

// The Letter's composite drum as a mesh: the pentagram over [0, W), the pentagon over [W, 2W).
sim::DrumSpec star_then_pentagon() {
    return drum({star(5, 2, R, W), polygon(5, R, W)});
}

TEST(SimMeshWalls, ACentrePastTheJunctionOfTheCompositeDrumGetsTheFloorBack) {
    // Over the pentagon's floor (outside the pentagram, more than r from both outlines), the
    // centre pushed below z = W: the floor, normal +z, r + depth; not the pentagram's side wall
    // it is now behind as well.
    const auto spec = star_then_pentagon();
    const sim::MeshWalls walls(sim::drum_mesh(spec), max_r);
    const auto star_v = corners(spec.sections[0]), pentagon_v = corners(spec.sections[1]);
    const auto distance_to = [](const std::vector<Vec2>& v, const Vec2& p) {
        double best = 1e9;
        for (std::size_t i = 0; i < v.size(); ++i) {
            best = std::min(
                best, distance_to_segment(xyz(p, 0), xyz(v[i], 0), xyz(v[(i + 1) % v.size()], 0)));
        }
        return best;
    };
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(-R, R), ud(0.0, 1.0);
    int tested = 0;
    const double r = 0.002;
    while (tested < 1000) {
        const Vec2 p(u(rng), u(rng));
        if (!inside_polygon(pentagon_v, p) || inside_polygon(star_v, p)) continue;
        if (distance_to(star_v, p) < r || distance_to(pentagon_v, p) < r) continue;
        const double depth = 0.9 * r * (1.0 - ud(rng));  // in (0, 0.9 r]
        const Vec3 c = xyz(p, W - depth);
        const auto got = contacts_of(walls, c, r);
        ASSERT_EQ(got.size(), 1u) << c.transpose();
        EXPECT_TRUE(is_face(walls, got[0]) || is_edge(walls, got[0]));  // a seam of the floor
        EXPECT_NEAR((got[0].normal - Vec3::UnitZ()).norm(), 0.0, 1e-9) << c.transpose();
        EXPECT_NEAR(got[0].overlap, r + depth, 1e-12) << c.transpose();
        // Before the crossing: the same feature, r - depth.
        const auto before = contacts_of(walls, xyz(p, W + depth), r);
        ASSERT_EQ(before.size(), 1u);
        EXPECT_EQ(before[0].feature, got[0].feature);
        EXPECT_NEAR(before[0].overlap, r - depth, 1e-12);
        ++tested;
    }
    // Beyond the pentagram's tip (its vertical edge, in the pentagram's section): the edge, back
    // along the bisector; beyond the tip's corner with the end cap z = 0: the vertex.
    const Vec2 tip = star_v[0], out = tip.normalized();
    for (const double depth : {2e-4, 0.0012}) {
        const Vec3 c = xyz(tip + depth * out, 0.5 * W), q = xyz(tip, 0.5 * W);
        expect_way_back(contacts_of(walls, c, r), c, r, q, feature_at(walls, q));
        EXPECT_TRUE(is_edge(walls, contacts_of(walls, c, r)[0]));
        const Vec3 cv = xyz(tip + 0.6 * depth * out, -0.8 * depth), qv = xyz(tip, 0.0);
        const auto at_vertex = contacts_of(walls, cv, r);
        expect_way_back(at_vertex, cv, r, qv, feature_at(walls, qv));
        ASSERT_FALSE(at_vertex.empty());
        EXPECT_FALSE(is_face(walls, at_vertex[0]) || is_edge(walls, at_vertex[0]));
    }
}

TEST(SimMeshWalls, ACentreOutsideGetsOneContactAtTheNearestPointOfTheSurface) {
    // Random centres outside the drum (by an independent point-in-polygon test) and within r of
    // its surface (the distance found here over every triangle): one contact, at the nearest
    // point of the surface, overlap r + distance, normal from c to it.
    const auto spec = drum({star(5, 2, R, W, 0.2), polygon(5, R, W)});
    const auto mesh = sim::drum_mesh(spec);
    const sim::MeshWalls walls(mesh, max_r);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(-1.0, 1.0), ur(0.001, max_r);
    int outside = 0, far = 0;
    for (int i = 0; i < 60000 && outside < 1500; ++i) {
        const Vec3 c(1.05 * R * u(rng), 1.05 * R * u(rng), W * (1.0 + 1.2 * u(rng)));
        if (inside_drum(spec, c)) continue;
        const double r = ur(rng);
        double nearest = 1e9;
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            nearest = std::min(nearest, distance_to_triangle(c, mesh.corner(t, 0),
                                                             mesh.corner(t, 1), mesh.corner(t, 2)));
        }
        const auto got = contacts_of(walls, c, r);
        if (nearest >= r) {
            EXPECT_TRUE(got.empty()) << c.transpose();
            ++far;
            continue;
        }
        ++outside;
        ASSERT_EQ(got.size(), 1u) << c.transpose();
        EXPECT_NEAR(got[0].overlap, r + nearest, 1e-12) << c.transpose();
        EXPECT_NEAR(got[0].normal.norm(), 1.0, 1e-12);
        EXPECT_NEAR((c + nearest * got[0].normal - got[0].point).norm(), 0.0, 1e-12);
        double on_surface = 1e9;  // the contact point lies on the mesh
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            on_surface =
                std::min(on_surface, distance_to_triangle(got[0].point, mesh.corner(t, 0),
                                                          mesh.corner(t, 1), mesh.corner(t, 2)));
        }
        EXPECT_LT(on_surface, 1e-12) << c.transpose();
    }
    EXPECT_GE(outside, 1500);
    EXPECT_GT(far, 100);
}

}  // namespace
