// The DEM's validation study (validation.hpp) and its figures (validation_charts.hpp): every
// row of the study within 2e-3 of its closed form (the worst, the rebound at e = 0.1, is
// 1.1e-3), the closed forms of the free fall, the end of sliding to rolling and the collision's
// momentum recomputed here from the cases (validation_cases.hpp), a value row's error its
// |simulated - expected| / |expected|, the free fall's series following y0 - g t^2 / 2 at each
// recorded time, one table line per row; the seven figures under the names docs/dem.md uses,
// each drawn to a PNG of the size asked for (its header read here).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/validation.hpp"
#include "peptkit/sim/validation_cases.hpp"
#include "peptkit/sim_figures/validation_charts.hpp"
#include "temp_dir.hpp"

using namespace peptkit::sim;
using namespace peptkit::sim_figures;

namespace {

// The study runs for about a second: once for every test here.
const DemValidation& study() {
    static const DemValidation v = run_dem_validation();
    return v;
}

const ValidationRow& row(const std::string& start) {
    for (const ValidationRow& r : study().rows) {
        if (r.name.rfind(start, 0) == 0) return r;
    }
    ADD_FAILURE() << "no row " << start;
    static const ValidationRow none;
    return none;
}

// Width and height from a PNG's IHDR chunk (bytes 16 to 23, big-endian).
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char b[24] = {};
    in.read(reinterpret_cast<char*>(b), 24);
    if (in.gcount() != 24 || b[1] != 'P' || b[2] != 'N' || b[3] != 'G') return {0, 0};
    const auto be = [&](int at) {
        return std::uint32_t{b[at]} << 24 | std::uint32_t{b[at + 1]} << 16 |
               std::uint32_t{b[at + 2]} << 8 | std::uint32_t{b[at + 3]};
    };
    return {be(16), be(20)};
}

}  // namespace

TEST(DemValidation, EveryRowIsWithinItsToleranceOfTheClosedForm) {
    const DemValidation& v = study();
    ASSERT_EQ(v.rows.size(), 20u);
    for (const ValidationRow& r : v.rows) {
        EXPECT_LT(r.relative_error, 2e-3) << r.name;
        EXPECT_TRUE(std::isfinite(r.simulated)) << r.name;
    }
    // Closed forms recomputed from the cases.
    const ValidationCase fall = free_fall_case();
    const double g = fall.config.motion_spec.gravity;
    const double t = static_cast<double>(fall.steps) * fall.config.contact.dt;
    EXPECT_NEAR(row("free fall, 0.3 s: height").expected,
                fall.particles.position(1, 0) - 0.5 * g * t * t, 1e-12);
    EXPECT_NEAR(row("free fall, 0.3 s: velocity").expected, -g * t, 1e-12);
    const ValidationCase rolling = rolling_case(0.3);
    EXPECT_NEAR(row("sliding to rolling, mu = 0.3: v at 2 t_roll").expected,
                5.0 / 7.0 * rolling.particles.velocity(0, 0), 1e-15);
    const ValidationCase pair = head_on_case();
    const Particles& p = pair.particles;
    EXPECT_NEAR(row("two spheres head on (4 and 2.5 mm), e = 0.8: momentum").expected,
                p.mass[0] * p.velocity(0, 0) + p.mass[1] * p.velocity(0, 1), 1e-20);
    // A value row's error is its relative deviation.
    const ValidationRow& rebound = row("bounce off the box floor, e = 0.8: rebound speed");
    EXPECT_NEAR(rebound.relative_error,
                std::abs(rebound.simulated - rebound.expected) / rebound.expected, 1e-15);
    EXPECT_GT(rebound.expected, 0.8);  // the clipped law's rebound, above e v
}

TEST(DemValidation, SeriesFollowTheirClosedFormsAtTheirTimes) {
    const DemValidation& v = study();
    const double y0 = v.fall_height, g = v.gravity;
    ASSERT_GT(v.fall.t.size(), 10u);
    for (std::size_t k = 0; k < v.fall.t.size(); ++k) {
        const double t = v.fall.t[k];
        EXPECT_NEAR(v.fall.expected[k], y0 - 0.5 * g * t * t, 1e-12) << t;
        EXPECT_NEAR(v.fall.simulated[k], v.fall.expected[k], 1e-11) << t;
    }
    // The elastic gas's energy drifts by less than 1e-4 of E0 throughout.
    ASSERT_EQ(v.energy.t.size(), v.energy.simulated.size());
    for (double d : v.energy.simulated) EXPECT_LT(std::abs(d), 1e-4);
    // Every series has as many values as times.
    for (const ValidationSeries* s : {&v.overlap_box, &v.force_box, &v.rolling_v, &v.rolling_wr,
                                      &v.collision_first, &v.collision_second}) {
        EXPECT_FALSE(s->t.empty());
        EXPECT_EQ(s->simulated.size(), s->t.size());
        EXPECT_EQ(s->expected.size(), s->t.size());
    }
    EXPECT_EQ(v.restitution.size(), 10u);
    EXPECT_EQ(v.ratio_mesh.size(), 10u);
}

TEST(DemValidation, TableHasALinePerRow) {
    const std::string table = dem_validation_table(study());
    std::istringstream in(table);
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), study().rows.size() + 2);
    EXPECT_EQ(lines[0], "| case | expected | simulated | relative error |");
    for (std::size_t k = 0; k < study().rows.size(); ++k) {
        EXPECT_EQ(lines[k + 2].rfind("| " + study().rows[k].name + " |", 0), 0u) << lines[k + 2];
    }
}

TEST(DemValidationCharts, SevenFiguresEachDrawnToAPngOfTheAskedSize) {
    const std::vector<NamedChart> charts = validation_charts(study());
    std::set<std::string> files;
    for (const NamedChart& c : charts) files.insert(c.file);
    EXPECT_EQ(files,
              (std::set<std::string>{"dem-bounce-overlap.png", "dem-bounce-force.png",
                                     "dem-restitution.png", "dem-rolling.png", "dem-energy.png",
                                     "dem-free-fall.png", "dem-collision.png"}));
    peptkit::testing::TempDir dir;
    for (const NamedChart& c : charts) {
        EXPECT_FALSE(c.chart.series.empty()) << c.file;
        const std::string path = dir.file(c.file);
#ifdef PEPTKIT_HAVE_CAIRO
        c.chart.write_png(path, 640, 480);
        EXPECT_EQ(png_size(path), (std::pair<std::uint32_t, std::uint32_t>{640, 480})) << c.file;
#else
        EXPECT_THROW(c.chart.write_png(path, 640, 480), peptkit::core::OutputError);
#endif
    }
}
