// The drum's sections as the outputs name them (drum_sections.hpp) and a mesh cut by planes
// (mesh_slab.hpp): the volume of a mesh below a plane against the closed-form areas of its
// cross-sections times heights, whatever the mesh's orientation; a mesh's outline in a plane
// against the analytic cross-section's distances and closed-form inradii; the sections' names,
// bounds (drum frame, with z_start) and volumes for the analytic drum and its mesh; mesh sections
// whose widths do not add up refused; a mesh drum's sections counted as a hand count by z says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/drum.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/drum_sections.hpp"
#include "peptkit/sim/mesh_slab.hpp"
#include "peptkit/sim/stl_file.hpp"
#include "temp_dir.hpp"

namespace {

namespace sim = peptkit::sim;
using sim::Vec3;
using Vec2 = Eigen::Vector2d;
constexpr double pi = std::numbers::pi;
constexpr double R = 0.0595, W = 0.011;  // the Letter's drum: m

sim::SectionSpec section(sim::SectionShape shape, int n, int m, const std::string& name,
                         double angle = 0.0) {
    sim::SectionSpec s;
    s.name = name;
    s.shape = shape;
    s.n = n;
    s.m = m;
    s.circumradius = R;
    s.angle = angle;
    s.width = W;
    return s;
}

// The Letter's composite drum: pentagon, then pentagram, the junction at z = 0.
sim::DrumSpec composite() {
    sim::DrumSpec d;
    d.z_start = -W;
    d.sections = {section(sim::SectionShape::polygon, 5, 0, "pentagon"),
                  section(sim::SectionShape::star, 5, 2, "pentagram")};
    return d;
}

// Closed-form areas: a polygon n/2 R^2 sin(2 pi/n), the star n R rho sin(pi/n) with
// rho = R cos(pi m/n) / cos(pi (m-1)/n).
double polygon_area(int n) {
    return 0.5 * n * R * R * std::sin(2 * pi / n);
}
double star_area(int n, int m) {
    const double rho = R * std::cos(pi * m / n) / std::cos(pi * (m - 1) / n);
    return n * R * rho * std::sin(pi / n);
}

// The same mesh with every triangle turned round (normals inwards).
sim::TriangleMesh flipped(const sim::TriangleMesh& m) {
    std::vector<sim::TriangleMesh::Triangle> t = m.triangles();
    for (auto& tri : t) std::swap(tri[1], tri[2]);
    return sim::TriangleMesh(m.vertices(), t, "flipped");
}

}  // namespace

// V(c) of the composite drum's mesh: the pentagon's area times the height below c in the
// pentagon, then the pentagon's whole volume plus the pentagram's area times the height above
// the junction; 0 below the drum and the whole volume above it; the same with the normals
// turned inwards.
TEST(SimMeshSlab, VolumeBelowAPlaneIsTheAreaTimesTheHeight) {
    const sim::TriangleMesh mesh = sim::drum_mesh(composite());
    const double a5 = polygon_area(5), a52 = star_area(5, 2);
    const double whole = (a5 + a52) * W;
    for (const sim::TriangleMesh& m : {mesh, flipped(mesh)}) {
        EXPECT_NEAR(sim::mesh_volume_below(m, -2 * W), 0.0, 1e-18);
        EXPECT_NEAR(sim::mesh_volume_below(m, -W), 0.0, 1e-18);
        for (double f : {0.1, 0.37, 0.5, 0.99}) {
            EXPECT_NEAR(sim::mesh_volume_below(m, -W + f * W), a5 * f * W, 1e-13 * whole) << f;
            EXPECT_NEAR(sim::mesh_volume_below(m, f * W), (a5 + a52 * f) * W, 1e-13 * whole) << f;
        }
        EXPECT_NEAR(sim::mesh_volume_below(m, 0.0), a5 * W, 1e-13 * whole);
        EXPECT_NEAR(sim::mesh_volume_below(m, W), whole, 1e-13 * whole);
        EXPECT_NEAR(sim::mesh_volume_below(m, 3 * W), whole, 1e-13 * whole);
    }
}

// The outline halfway along each section: its signed distance equals the analytic
// cross-section's at random points (inside and out), and is the inradius at the centre:
// R cos(pi/5) for the pentagon, rho = 0.382 R for the pentagram.
TEST(SimMeshSlab, OutlineInAPlaneIsTheCrossSection) {
    const sim::TriangleMesh mesh = sim::drum_mesh(composite());
    const sim::MeshSlice pentagon(mesh, -0.5 * W), pentagram(mesh, 0.5 * W);
    // The segments (the side walls' strips are cut into several triangles) add up to the
    // perimeters: 5 sides 2 R sin(pi/5); 10 edges from a tip to a reflex vertex at rho, pi/5 away.
    const auto perimeter = [](const sim::MeshSlice& s) {
        double sum = 0.0;
        for (const auto& [a, b] : s.segments()) sum += (b - a).norm();
        return sum;
    };
    const double rho = R * std::cos(2 * pi / 5) / std::cos(pi / 5);
    EXPECT_NEAR(perimeter(pentagon), 10 * R * std::sin(pi / 5), 1e-12);
    EXPECT_NEAR(perimeter(pentagram),
                10 * std::sqrt(R * R + rho * rho - 2 * R * rho * std::cos(pi / 5)), 1e-12);
    EXPECT_NEAR(pentagon.signed_distance(Vec2::Zero()), R * std::cos(pi / 5), 1e-12);
    EXPECT_NEAR(pentagram.signed_distance(Vec2::Zero()),
                R * std::cos(2 * pi / 5) / std::cos(pi / 5), 1e-12);
    const sim::CrossSection p5 = sim::CrossSection::polygon(5, R, 0.0);
    const sim::CrossSection s52 = sim::CrossSection::star(5, 2, R, 0.0);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.1 * R, 1.1 * R);
    int inside = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec2 p(u(rng), u(rng));
        ASSERT_NEAR(pentagon.signed_distance(p), p5.closest(p).distance, 1e-12) << p.transpose();
        ASSERT_NEAR(pentagram.signed_distance(p), s52.closest(p).distance, 1e-12) << p.transpose();
        EXPECT_EQ(pentagram.contains(p), s52.contains(p));
        inside += pentagram.contains(p);
    }
    EXPECT_GT(inside, 200);
}

// The analytic composite drum: names, bounds from z_start in the drum frame (the junction at 0),
// volumes the closed-form areas times the width, the axial offset z_start; its side walls are
// the sections' outlines.
TEST(SimDrumSections, TheAnalyticDrumsSectionsInTheDrumFrame) {
    const sim::DrumSpec spec = composite();
    const sim::DrumSections s = sim::drum_sections(spec, sim::SectionDrum(spec));
    ASSERT_EQ(s.sections.size(), 2u);
    EXPECT_EQ(s.axial_offset, -W);
    EXPECT_EQ(s.sections[0].name, "pentagon");
    EXPECT_EQ(s.sections[1].name, "pentagram");
    EXPECT_EQ(s.sections[0].z_min, -W);
    EXPECT_EQ(s.sections[0].z_max, 0.0);
    EXPECT_EQ(s.sections[1].z_min, 0.0);
    EXPECT_EQ(s.sections[1].z_max, W);
    EXPECT_NEAR(s.sections[0].volume, polygon_area(5) * W, 1e-15);
    EXPECT_NEAR(s.sections[1].volume, star_area(5, 2) * W, 1e-15);
    EXPECT_NEAR(s.sections[0].side_wall_distance(Vec2::Zero()), R * std::cos(pi / 5), 1e-12);
    // 1 mm inside the pentagon's lowest edge, straight below the centre (the edge at
    // y = -R cos(pi/5) when the first vertex points up).
    EXPECT_NEAR(s.sections[0].side_wall_distance(Vec2(0.0, -R * std::cos(pi / 5) + 1e-3)), 1e-3,
                1e-12);

    // Without names or z_start: "section0", "section1" from z = 0.
    sim::DrumSpec plain = spec;
    plain.z_start = 0.0;
    for (auto& sec : plain.sections) sec.name.clear();
    const sim::DrumSections p = sim::drum_sections(plain, sim::SectionDrum(plain));
    EXPECT_EQ(p.axial_offset, 0.0);
    EXPECT_EQ(p.sections[0].name, "section0");
    EXPECT_EQ(p.sections[1].name, "section1");
    EXPECT_EQ(p.sections[0].z_min, 0.0);
    EXPECT_EQ(p.sections[1].z_max, 2 * W);
}

// The composite drum's mesh (made in the drum frame, z from -W to W, written to an STL file in
// single precision and read back), split into two mesh sections of width W: the same names,
// bounds within the STL's rounding, volumes the closed forms to its precision; the drum frame is
// the mesh's (no offset). make_drum splits the walls at the same plane: a hand count of points
// by z agrees with section_of.
TEST(SimDrumSections, AMeshDrumsSectionsAreSlabsOfTheMesh) {
    peptkit::testing::TempDir dir;
    const std::string stl = dir.file("composite.stl");
    sim::write_stl(stl, sim::drum_mesh(composite()));
    sim::DrumSpec spec;
    for (const char* name : {"pentagon", "pentagram"}) {
        sim::SectionSpec s;
        s.name = name;
        s.shape = sim::SectionShape::mesh;
        s.file = stl;
        s.width = W;
        spec.sections.push_back(s);
    }
    const sim::Drum drum = sim::make_drum(spec, 0.002, "mesh.toml");
    const auto& walls = std::get<sim::MeshWalls>(drum);
    const sim::DrumSections s = sim::drum_sections(spec, walls);
    ASSERT_EQ(s.sections.size(), 2u);
    EXPECT_EQ(s.axial_offset, 0.0);
    EXPECT_EQ(s.sections[1].name, "pentagram");
    const double single = 1e-8;  // m: a float's rounding of 0.011
    EXPECT_NEAR(s.sections[0].z_min, -W, single);
    EXPECT_EQ(s.sections[0].z_max, 0.0);  // onto the junction's vertices
    EXPECT_EQ(s.sections[1].z_min, 0.0);
    EXPECT_NEAR(s.sections[1].z_max, W, single);
    EXPECT_NEAR(s.sections[0].volume, polygon_area(5) * W, 1e-6 * polygon_area(5) * W);
    EXPECT_NEAR(s.sections[1].volume, star_area(5, 2) * W, 1e-6 * star_area(5, 2) * W);
    EXPECT_NEAR(s.sections[0].volume + s.sections[1].volume, walls.volume(),
                1e-12 * walls.volume());
    EXPECT_NEAR(s.sections[1].side_wall_distance(Vec2::Zero()),
                R * std::cos(2 * pi / 5) / std::cos(pi / 5), 1e-7);

    ASSERT_EQ(walls.section_count(), 2);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> z(-1.2 * W, 1.2 * W);
    int counts[2] = {0, 0}, hand[2] = {0, 0};
    for (int i = 0; i < 1000; ++i) {
        const Vec3 c(0.01, -0.02, z(rng));
        ++counts[walls.section_of(c)];
        ++hand[c.z() < s.sections[0].z_max ? 0 : 1];
    }
    EXPECT_EQ(counts[0], hand[0]);
    EXPECT_EQ(counts[1], hand[1]);
    EXPECT_GT(hand[0], 300);
    EXPECT_GT(hand[1], 300);

    // A lone mesh section without a width is the whole mesh.
    sim::DrumSpec lone;
    lone.sections = {spec.sections[0]};
    lone.sections[0].width = 0.0;
    const sim::Drum whole = sim::make_drum(lone, 0.002, "lone.toml");
    const sim::DrumSections one = sim::drum_sections(lone, std::get<sim::MeshWalls>(whole));
    ASSERT_EQ(one.sections.size(), 1u);
    EXPECT_NEAR(one.sections[0].z_min, -W, single);
    EXPECT_NEAR(one.sections[0].z_max, W, single);
    EXPECT_NEAR(one.sections[0].volume, std::get<sim::MeshWalls>(whole).volume(), 1e-15);

    // Widths that do not add up to the mesh's length are refused, naming the file of the
    // scenario and the lengths.
    spec.sections[1].width = 0.9 * W;
    try {
        sim::make_drum(spec, 0.002, "mesh.toml");
        FAIL() << "accepted";
    } catch (const peptkit::core::ParameterError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("mesh.toml: drum.section: the mesh sections' widths add up to ", 0),
                  0u)
            << what;
        EXPECT_NE(what.find("the mesh is 0.022 m long along z"), std::string::npos) << what;
    }
}

// The mesh section planes: from the mesh's lowest z, each width, within 1 um of its length;
// a plane within 1 um of the mesh's vertices' height put at it (the mesh of three polygonal
// sections from z = -0.1 m, of 10, 20 and 5 mm: vertices at -0.1, -0.09, -0.07, -0.065).
TEST(SimDrumSections, MeshSectionPlanes) {
    sim::DrumSpec analytic;
    analytic.z_start = -0.1;
    for (double w : {0.01, 0.02, 0.005}) {
        analytic.sections.push_back(section(sim::SectionShape::polygon, 6, 0, ""));
        analytic.sections.back().width = w;
    }
    const sim::TriangleMesh mesh = sim::drum_mesh(analytic);
    const std::vector<double> vertices = sim::drum_section_planes(analytic);
    sim::DrumSpec spec;
    spec.sections.resize(3);
    for (auto& s : spec.sections) s.shape = sim::SectionShape::mesh;
    spec.sections[0].width = 0.01 + 4e-7;  // off by under 1 um: onto the vertices
    spec.sections[1].width = 0.02 - 4e-7;
    spec.sections[2].width = 0.005;
    EXPECT_EQ(sim::mesh_section_planes(spec, mesh, "m"), vertices);
    // Planes where the mesh has no vertices stay where the widths put them.
    spec.sections[0].width = 0.015;
    spec.sections[1].width = 0.015;
    const std::vector<double> z = sim::mesh_section_planes(spec, mesh, "m");
    ASSERT_EQ(z.size(), 4u);
    EXPECT_EQ(z[0], -0.1);
    EXPECT_NEAR(z[1], -0.085, 1e-15);
    EXPECT_NEAR(z[2], -0.07, 1e-15);
    EXPECT_EQ(z[3], vertices[3]);
    spec.sections[2].width = 0.005 + 2e-6;
    EXPECT_THROW(sim::mesh_section_planes(spec, mesh, "m"), peptkit::core::ParameterError);
}
