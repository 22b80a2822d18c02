// The filling fraction measured in a settled bed (bed_fill.hpp) against planted arrangements of
// known packing and volume: beads of radius r on a simple cubic lattice of spacing a = 2 r fill
// each section's cross-section below a height, in whole layers across its width. Each bead then
// owns a cell a^3, so the bed's volume is N a^3 and its packing pi/6 (known without the code
// under test); the measured packing of the core and the measured F of each section must be
// these. Also: a stray bead on the surface does not move the surface, a bed too shallow for a
// core gives NaN, and the mesh of the same drum measures the same.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/sim/bed_fill.hpp"
#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/drum_sections.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/section_drum.hpp"

namespace {

namespace sim = peptkit::sim;
using sim::Vec3;
using Vec2 = Eigen::Vector2d;
constexpr double pi = std::numbers::pi;
constexpr double R = 0.0595, W = 0.01;  // m
constexpr double r = 0.001, a = 2 * r;  // m: touching beads, 5 layers across W

// The Letter's composite drum, 10 mm sections, the junction at z = 0.
sim::DrumSpec composite() {
    sim::DrumSpec d;
    d.z_start = -W;
    sim::SectionSpec p;
    p.name = "pentagon";
    p.shape = sim::SectionShape::polygon;
    p.n = 5;
    p.circumradius = R;
    p.width = W;
    sim::SectionSpec s = p;
    s.name = "pentagram";
    s.shape = sim::SectionShape::star;
    s.m = 2;
    d.sections = {p, s};
    return d;
}

struct Planted {
    Eigen::Matrix3Xd position;
    Eigen::VectorXd radius;
    std::vector<int> section;
    std::vector<std::int64_t> per_section;  // beads planted in each
};

// Beads on the square lattice (i a, j a) turned by 0.3 rad (so that no row runs along the
// core's border, where a whole row would fall on one side of it) where they fit in `outline`
// (their centre at least r inside it) and lie at or below y_top, in every layer z = z0 + r + k a
// of the width.
void plant(Planted& p, const sim::CrossSection& outline, double y_top, double z0, int section) {
    std::vector<Vec3> centres;
    const int n = static_cast<int>(2 * R / a) + 2;
    const double c = std::cos(0.3), s = std::sin(0.3);
    for (int i = -n; i <= n; ++i) {
        for (int j = -n; j <= n; ++j) {
            const Vec2 q(c * i * a - s * j * a, s * i * a + c * j * a);
            if (q.y() > y_top || !outline.contains(q) || outline.closest(q).distance < r) continue;
            for (int k = 0; k < static_cast<int>(std::lround(W / a)); ++k) {
                centres.emplace_back(q.x(), q.y(), z0 + r + k * a);
            }
        }
    }
    const Eigen::Index old = p.position.cols();
    p.position.conservativeResize(3, old + static_cast<Eigen::Index>(centres.size()));
    p.radius.conservativeResize(old + static_cast<Eigen::Index>(centres.size()));
    for (std::size_t c = 0; c < centres.size(); ++c) {
        p.position.col(old + static_cast<Eigen::Index>(c)) = centres[c];
        p.radius[old + static_cast<Eigen::Index>(c)] = r;
        p.section.push_back(section);
    }
    p.per_section.push_back(static_cast<std::int64_t>(centres.size()));
}

Planted composite_bed(double pentagon_top, double pentagram_top) {
    Planted p;
    p.position.resize(3, 0);
    plant(p, sim::CrossSection::polygon(5, R, 0.0), pentagon_top, -W, 0);
    plant(p, sim::CrossSection::star(5, 2, R, 0.0), pentagram_top, 0.0, 1);
    return p;
}

}  // namespace

// A lattice bed half filling the pentagon (up to y = 0) and filling the pentagram up to
// y = -5 mm: the packing pi/6 = 0.5236, and each section's F = N a^3 / V (V the closed-form
// area times the width), within 1 % (the lattice's beads counted by their centres along the
// core's border, against the grid's area of it). Measured: 0.5214 against pi/6 = 0.5236, and the
// two F within 0.5 % (0.4715 for 0.4695, 0.3366 for 0.3352).
TEST(SimBedFill, APlantedLatticeGivesItsPackingAndItsFill) {
    const sim::DrumSpec spec = composite();
    const sim::DrumSections sections = sim::drum_sections(spec, sim::SectionDrum(spec));
    const Planted bed = composite_bed(0.0, -0.005);
    const sim::BedFill fill =
        sim::measure_bed_fill(sections, bed.position, bed.radius, bed.section);
    EXPECT_NEAR(fill.packing, pi / 6, 0.01 * pi / 6);
    EXPECT_GT(fill.core_particles, 2000);
    const double areas[2] = {
        0.5 * 5 * R * R * std::sin(2 * pi / 5),
        5 * R * (R * std::cos(2 * pi / 5) / std::cos(pi / 5)) * std::sin(pi / 5)};
    ASSERT_EQ(fill.section_fill.size(), 2u);
    for (int j = 0; j < 2; ++j) {
        const double truth = static_cast<double>(bed.per_section[static_cast<std::size_t>(j)]) * a *
                             a * a / (areas[j] * W);
        EXPECT_NEAR(fill.section_fill[static_cast<std::size_t>(j)], truth, 0.01 * truth)
            << sections.sections[static_cast<std::size_t>(j)].name;
    }
    // The pentagon is about half full (y = 0 halves it but for the wall's bead-free layer).
    EXPECT_NEAR(fill.section_fill[0], 0.5, 0.05);

    // A stray bead resting 20 mm above the pentagon's surface does not move it (the median of
    // the columns' tops), and so does not change the core.
    Planted stray = bed;
    stray.position.conservativeResize(3, stray.position.cols() + 1);
    stray.radius.conservativeResize(stray.radius.size() + 1);
    stray.position.col(stray.position.cols() - 1) = Vec3(0.0, 0.02, -0.5 * W);
    stray.radius[stray.radius.size() - 1] = r;
    stray.section.push_back(0);
    const sim::BedFill with_stray =
        sim::measure_bed_fill(sections, stray.position, stray.radius, stray.section);
    EXPECT_EQ(with_stray.packing, fill.packing);
    EXPECT_EQ(with_stray.core_particles, fill.core_particles);
}

// The same bed in the drum's mesh: the mesh sections' volumes and outlines (polygonal, as the
// analytic drum) give the same measure.
TEST(SimBedFill, TheMeshOfTheDrumMeasuresTheSame) {
    const sim::DrumSpec spec = composite();
    const sim::DrumSections analytic = sim::drum_sections(spec, sim::SectionDrum(spec));
    sim::DrumSpec mesh_spec;
    for (const char* name : {"pentagon", "pentagram"}) {
        sim::SectionSpec s;
        s.name = name;
        s.shape = sim::SectionShape::mesh;
        s.width = W;
        mesh_spec.sections.push_back(s);
    }
    sim::MeshWalls walls(sim::drum_mesh(spec), r);
    const sim::DrumSections mesh = sim::drum_sections(mesh_spec, walls);
    const Planted bed = composite_bed(0.01, -0.01);
    const sim::BedFill a_fill =
        sim::measure_bed_fill(analytic, bed.position, bed.radius, bed.section);
    const sim::BedFill m_fill = sim::measure_bed_fill(mesh, bed.position, bed.radius, bed.section);
    EXPECT_NEAR(m_fill.packing, a_fill.packing, 1e-9);
    for (std::size_t j = 0; j < 2; ++j) {
        EXPECT_NEAR(m_fill.section_fill[j], a_fill.section_fill[j], 1e-9);
    }
    EXPECT_NEAR(a_fill.packing, pi / 6, 0.01 * pi / 6);
}

// Two layers of beads at the bottom of the pentagon: no point is 1.5 d_max from both the walls
// and the surface, so there is no core: NaN. An empty section measures 0 beside a core elsewhere.
TEST(SimBedFill, NoCoreNoMeasureAndAnEmptySectionIsEmpty) {
    const sim::DrumSpec spec = composite();
    const sim::DrumSections sections = sim::drum_sections(spec, sim::SectionDrum(spec));
    const double bottom = -R * std::cos(pi / 5);
    Planted shallow;
    shallow.position.resize(3, 0);
    plant(shallow, sim::CrossSection::polygon(5, R, 0.0), bottom + 2 * a, -W, 0);
    ASSERT_GT(shallow.radius.size(), 0);
    const sim::BedFill none =
        sim::measure_bed_fill(sections, shallow.position, shallow.radius, shallow.section);
    EXPECT_TRUE(std::isnan(none.packing));
    EXPECT_TRUE(std::isnan(none.section_fill[0]));
    EXPECT_EQ(none.core_particles, 0);

    Planted one;
    one.position.resize(3, 0);
    plant(one, sim::CrossSection::polygon(5, R, 0.0), 0.0, -W, 0);
    const sim::BedFill f = sim::measure_bed_fill(sections, one.position, one.radius, one.section);
    EXPECT_NEAR(f.packing, pi / 6, 0.01 * pi / 6);
    EXPECT_EQ(f.section_fill[1], 0.0);
}
