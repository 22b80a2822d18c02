// Comparing two fields files: a file against itself, fields shifted by one cell (closed-form
// differences), grids of different cells (conservative resampling, checked against a brute-force
// count of shared volume on a fine lattice), fields or species only one file has, DIFF.h5 and
// the printed report.
#include "peptkit/fields/compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <numeric>

#include "hand_field_sets.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/fields/resample.hpp"
#include "temp_dir.hpp"

using namespace peptkit::fields;
using peptkit::testing::collapsed;
using peptkit::testing::expect_same_set;
using peptkit::testing::grid_of;
const double missing = peptkit::testing::nan;
using peptkit::testing::random_set;
using peptkit::testing::TempDir;
namespace h5 = peptkit::core::h5;

namespace {

FieldsFile with_projections(const FieldSet& s, unsigned seed) {
    FieldsFile f;
    f.fields = s;
    f.projections["zy"] = random_set(collapsed(s.grid, {false, true, true}), 2, seed + 1);
    f.profiles["z"] = random_set(collapsed(s.grid, {false, false, true}), 2, seed + 2);
    return f;
}

const FieldDifference& row(const Comparison& c, const std::string& field) {
    for (const auto& r : c.fields)
        if (r.field == field) return r;
    throw std::runtime_error("no row " + field);
}

bool has_row(const Comparison& c, const std::string& field) {
    for (const auto& r : c.fields)
        if (r.field == field) return true;
    return false;
}

std::size_t finite_count(const std::vector<double>& v, std::size_t first = 0,
                         std::size_t stride = 1) {
    std::size_t n = 0;
    for (std::size_t i = first; i < v.size(); i += stride) n += std::isfinite(v[i]) ? 1 : 0;
    return n;
}

double finite_sum(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v)
        if (std::isfinite(x)) s += x;
    return s;
}

// The fields of `fine` summed (occupancies) and averaged (the others) over blocks of 2 x 2 x 2
// cells: the same data on a grid of twice the cell.
FieldSet coarsened(const FieldSet& fine) {
    const Grid& g = fine.grid;
    FieldSet c;
    c.grid = grid_of(g.origin, {2 * g.spacing[0], 2 * g.spacing[1], 2 * g.spacing[2]},
                     {g.shape[0] / 2, g.shape[1] / 2, g.shape[2] / 2});
    c.species_names = fine.species_names;
    const std::size_t n = c.grid.cells();
    c.occupancy.assign(n, 0.0);
    c.velocity.assign(3 * n, 0.0);
    c.speed.assign(n, 0.0);
    c.species_occupancy.assign(fine.species_occupancy.size(), std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < g.shape[0]; ++i) {
        for (std::size_t j = 0; j < g.shape[1]; ++j) {
            for (std::size_t k = 0; k < g.shape[2]; ++k) {
                const std::size_t f = g.index(i, j, k), t = c.grid.index(i / 2, j / 2, k / 2);
                c.occupancy[t] += fine.occupancy[f];
                for (std::size_t p = 0; p < c.species_occupancy.size(); ++p)
                    c.species_occupancy[p][t] += fine.species_occupancy[p][f];
                for (int q = 0; q < 3; ++q) c.velocity[3 * t + q] += fine.velocity[3 * f + q] / 8;
                c.speed[t] += fine.speed[f] / 8;
            }
        }
    }
    c.outside_fraction = fine.outside_fraction;
    return c;
}

// Fields without NaN: velocity, speed everywhere (for the resampling checks).
FieldSet dense_set(const Grid& g, unsigned seed) {
    FieldSet s = random_set(g, 2, seed);
    std::mt19937_64 rng(seed + 100);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double& v : s.velocity) v = u(rng);
    for (double& v : s.speed) v = u(rng);
    for (double& v : s.phi_small) v = u(rng);
    return s;
}

}  // namespace

TEST(FieldsCompare, AFileAgainstItselfDiffersByNothingAndCorrelatesPerfectly) {
    const FieldsFile a =
        with_projections(random_set(grid_of({-10, -8, 0}, {2, 2, 2}, {6, 5, 4}), 2, 11, 0.03), 20);
    const Comparison c = compare_fields(a, a, "a.h5", "a.h5");
    EXPECT_FALSE(c.resampled);
    EXPECT_EQ(c.method, "equal grids, compared cell by cell");
    EXPECT_TRUE(c.notes.empty());
    std::vector<std::string> names;
    for (const auto& r : c.fields) names.push_back(r.field);
    const std::vector<std::string> expected_names{"fields/occupancy",
                                                  "fields/velocity/x",
                                                  "fields/velocity/y",
                                                  "fields/velocity/z",
                                                  "fields/speed",
                                                  "fields/phi_small",
                                                  "fields/species/small/occupancy",
                                                  "fields/species/large1/occupancy",
                                                  "projections/zy/occupancy",
                                                  "projections/zy/velocity/x",
                                                  "projections/zy/velocity/y",
                                                  "projections/zy/velocity/z",
                                                  "projections/zy/speed",
                                                  "projections/zy/phi_small",
                                                  "projections/zy/species/small/occupancy",
                                                  "projections/zy/species/large1/occupancy",
                                                  "profiles/z/occupancy",
                                                  "profiles/z/velocity/x",
                                                  "profiles/z/velocity/y",
                                                  "profiles/z/velocity/z",
                                                  "profiles/z/speed",
                                                  "profiles/z/phi_small",
                                                  "profiles/z/species/small/occupancy",
                                                  "profiles/z/species/large1/occupancy"};
    EXPECT_EQ(names, expected_names);
    for (const auto& r : c.fields) {
        EXPECT_EQ(r.l1, 0.0) << r.field;
        EXPECT_EQ(r.l2, 0.0) << r.field;
        EXPECT_DOUBLE_EQ(r.correlation, 1.0) << r.field;
    }
    EXPECT_EQ(row(c, "fields/occupancy").cells, 120u);
    EXPECT_EQ(row(c, "fields/speed").cells, finite_count(a.fields.speed));
    EXPECT_EQ(row(c, "fields/velocity/y").cells, finite_count(a.fields.velocity, 1, 3));
    EXPECT_LT(row(c, "fields/speed").cells, 120u);  // the NaN cells are not compared
    EXPECT_EQ(row(c, "projections/zy/occupancy").cells, 20u);
    EXPECT_EQ(row(c, "profiles/z/occupancy").cells, 4u);
    for (std::size_t i = 0; i < 120; ++i) {
        EXPECT_EQ(c.difference.fields.occupancy[i], 0.0);
        EXPECT_EQ(std::isnan(c.difference.fields.speed[i]), std::isnan(a.fields.speed[i]));
    }
}

TEST(FieldsCompare, AFieldShiftedByOneCellGivesTheKnownDifference) {
    // Occupancy: all in cell c for A, all in the next cell along x for B; velocity: v_x = s x
    // (x the cell centre), B's shifted by one cell along x, NaN in B's first layer.
    const Grid g = grid_of({-5, 0, 0}, {2.5, 1, 1}, {4, 3, 2});
    const std::size_t n = g.cells();
    FieldsFile a, b;
    a.fields.grid = b.fields.grid = g;
    a.fields.occupancy.assign(n, 0.0);
    b.fields.occupancy.assign(n, 0.0);
    a.fields.occupancy[g.index(1, 2, 1)] = 1.0;
    b.fields.occupancy[g.index(2, 2, 1)] = 1.0;
    const double slope = 0.3;
    a.fields.velocity.assign(3 * n, 0.0);
    b.fields.velocity.assign(3 * n, 0.0);
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            for (std::size_t k = 0; k < 2; ++k) {
                const std::size_t cell = g.index(i, j, k);
                a.fields.velocity[3 * cell] = slope * g.centre(0, i);
                b.fields.velocity[3 * cell] = i == 0 ? missing : slope * g.centre(0, i - 1);
                if (i == 0)
                    b.fields.velocity[3 * cell + 1] = b.fields.velocity[3 * cell + 2] = missing;
            }
        }
    }
    const Comparison c = compare_fields(a, b, "a.h5", "b.h5");
    const auto N = static_cast<double>(n);
    const FieldDifference& occ = row(c, "fields/occupancy");
    EXPECT_EQ(occ.cells, n);
    EXPECT_DOUBLE_EQ(occ.l1, 2.0 / N);
    EXPECT_DOUBLE_EQ(occ.l2, std::sqrt(2.0 / N));
    EXPECT_NEAR(occ.correlation, -1.0 / (N - 1.0), 1e-15);  // two disjoint single cells
    EXPECT_EQ(c.difference.fields.occupancy[g.index(1, 2, 1)], -1.0);
    EXPECT_EQ(c.difference.fields.occupancy[g.index(2, 2, 1)], 1.0);
    EXPECT_EQ(c.difference.fields.occupancy[g.index(3, 2, 1)], 0.0);
    const FieldDifference& vx = row(c, "fields/velocity/x");
    EXPECT_EQ(vx.cells, 3u * 3u * 2u);  // the first layer of B is NaN
    EXPECT_NEAR(vx.l1, slope * 2.5, 1e-15);
    EXPECT_NEAR(vx.l2, slope * 2.5, 1e-15);
    EXPECT_NEAR(vx.correlation, 1.0, 1e-15);  // a shift keeps a linear field's shape
    EXPECT_TRUE(std::isnan(row(c, "fields/velocity/y").correlation));  // constant: no r
    EXPECT_EQ(row(c, "fields/velocity/y").l1, 0.0);
    for (std::size_t i = 1; i < 4; ++i)
        EXPECT_NEAR(c.difference.fields.velocity[3 * g.index(i, 1, 0)], -slope * 2.5, 1e-15);
    EXPECT_TRUE(std::isnan(c.difference.fields.velocity[3 * g.index(0, 1, 0)]));
}

TEST(FieldsCompare, TwoMillimetreCellsMeetFourMillimetreCellsOfTheSameData) {
    const Grid fine_grid = grid_of({-8, -6, -4}, {2, 2, 2}, {8, 6, 4});
    FieldSet fine = dense_set(fine_grid, 5);
    fine.phi_small.clear();
    const FieldSet coarse = coarsened(fine);
    FieldsFile a, b;
    a.fields = coarse;
    b.fields = fine;
    const Comparison c = compare_fields(a, b, "coarse.h5", "fine.h5");
    EXPECT_TRUE(c.resampled);
    for (const auto& r : c.fields) {
        EXPECT_NEAR(r.l1, 0.0, 1e-15) << r.field;
        EXPECT_EQ(r.cells, coarse.grid.cells()) << r.field;
    }
    // The fine grid's occupancy (and each species') lands whole in the coarse cells.
    const FieldSet on_coarse = resample(fine, coarse.grid);
    EXPECT_NEAR(finite_sum(on_coarse.occupancy), finite_sum(fine.occupancy), 1e-15);
    EXPECT_NEAR(finite_sum(on_coarse.species_occupancy[1]), finite_sum(fine.species_occupancy[1]),
                1e-13);
    EXPECT_NEAR(on_coarse.outside_fraction, fine.outside_fraction, 1e-15);
    // And the other way: each coarse cell shared equally by its 8 fine cells, means kept.
    const FieldSet on_fine = resample(coarse, fine.grid);
    EXPECT_NEAR(finite_sum(on_fine.occupancy), finite_sum(coarse.occupancy), 1e-15);
    const std::size_t f = fine_grid.index(5, 2, 3), t = coarse.grid.index(2, 1, 1);
    EXPECT_NEAR(on_fine.occupancy[f], coarse.occupancy[t] / 8, 1e-17);
    EXPECT_NEAR(on_fine.velocity[3 * f + 2], coarse.velocity[3 * t + 2], 1e-15);
    EXPECT_NEAR(on_fine.speed[f], coarse.speed[t], 1e-15);
}

TEST(FieldsCompare, ResamplingMatchesTheSharedVolumeCountedOnAFineLattice) {
    // Every cell boundary of both grids lies on a 0.5 mm lattice, so lattice cells of 0.25 mm
    // fall each in one cell of each grid: counting them gives the shared volumes exactly.
    const Grid target = grid_of({0, 0, 0}, {2, 2, 2}, {5, 4, 3});  // [0,10] x [0,8] x [0,6]
    const Grid source = grid_of({-0.5, 2.5, -1}, {3, 1.5, 2.5}, {4, 4, 3});
    FieldSet s = dense_set(source, 9);
    s.speed[source.index(1, 1, 1)] = missing;  // a hole in an intensive field
    const FieldSet r = resample(s, target);

    const double h = 0.25, cell_volume = h * h * h;
    std::vector<std::vector<double>> shared(target.cells(), std::vector<double>(source.cells()));
    auto cell_of = [](const Grid& g, const double p[3], std::size_t& index) {
        std::size_t ijk[3];
        for (int a = 0; a < 3; ++a) {
            const double u = (p[a] - g.origin[a]) / g.spacing[a];
            if (u < 0 || u >= static_cast<double>(g.shape[a])) return false;
            ijk[a] = static_cast<std::size_t>(u);
        }
        index = g.index(ijk[0], ijk[1], ijk[2]);
        return true;
    };
    for (double x = -0.5 + h / 2; x < 11.5; x += h) {
        for (double y = 0 + h / 2; y < 8.5; y += h) {
            for (double z = -1 + h / 2; z < 6.5; z += h) {
                const double p[3] = {x, y, z};
                std::size_t t, u;
                if (cell_of(target, p, t) && cell_of(source, p, u)) shared[t][u] += cell_volume;
            }
        }
    }
    const double source_volume = source.cell_volume();
    std::size_t empty_cells = 0;
    double kept = 0.0;
    for (std::size_t t = 0; t < target.cells(); ++t) {
        double occupancy = 0.0, volume = 0.0, speed = 0.0, speed_volume = 0.0, vy = 0.0;
        for (std::size_t u = 0; u < source.cells(); ++u) {
            const double v = shared[t][u];
            occupancy += s.occupancy[u] * v / source_volume;
            volume += v;
            vy += s.velocity[3 * u + 1] * v;
            if (std::isfinite(s.speed[u])) speed += s.speed[u] * v, speed_volume += v;
        }
        if (volume == 0.0) {
            ++empty_cells;
            EXPECT_TRUE(std::isnan(r.occupancy[t])) << t;
            EXPECT_TRUE(std::isnan(r.velocity[3 * t + 1])) << t;
            continue;
        }
        kept += occupancy;
        EXPECT_NEAR(r.occupancy[t], occupancy, 1e-15) << t;
        EXPECT_NEAR(r.velocity[3 * t + 1], vy / volume, 1e-14) << t;
        EXPECT_NEAR(r.speed[t], speed / speed_volume, 1e-14) << t;
    }
    EXPECT_EQ(empty_cells, 5u * 3u);  // the layer y in [0, 2] mm, which the source misses
    // What the target does not cover counts as outside.
    EXPECT_NEAR(r.outside_fraction, s.outside_fraction + finite_sum(s.occupancy) - kept, 1e-15);
    EXPECT_GT(r.outside_fraction, s.outside_fraction + 0.05);
}

TEST(FieldsCompare, ProfilesOnDifferentGridsAreResampledAlongTheirAxisOnly) {
    const Grid fine_grid = grid_of({-8, -6, -4}, {2, 2, 2}, {8, 6, 4});
    const Grid coarse_grid = grid_of({-8, -6, -4}, {4, 4, 4}, {4, 3, 2});
    FieldsFile a, b;
    a.fields = dense_set(coarse_grid, 1);
    b.fields = dense_set(fine_grid, 2);
    b.profiles["z"] = dense_set(collapsed(fine_grid, {false, false, true}), 3);
    // A's profile: B's, two cells to one (occupancy summed, the means averaged).
    FieldSet pa = b.profiles["z"];
    pa.grid = collapsed(coarse_grid, {false, false, true});
    for (auto* v : {&pa.occupancy, &pa.speed, &pa.phi_small}) {
        std::vector<double> half(2);
        for (std::size_t k = 0; k < 2; ++k) half[k] = (*v)[2 * k] + (*v)[2 * k + 1];
        if (v != &pa.occupancy)
            for (double& x : half) x /= 2;
        *v = half;
    }
    pa.velocity.clear();
    for (auto& o : pa.species_occupancy) o = {o[0] + o[1], o[2] + o[3]};
    a.profiles["z"] = pa;
    const Comparison c = compare_fields(a, b, "a.h5", "b.h5");
    EXPECT_EQ(row(c, "profiles/z/occupancy").cells, 2u);
    EXPECT_NEAR(row(c, "profiles/z/occupancy").l1, 0.0, 1e-15);
    EXPECT_NEAR(row(c, "profiles/z/speed").l1, 0.0, 1e-15);
    EXPECT_NEAR(row(c, "profiles/z/phi_small").l1, 0.0, 1e-15);
    EXPECT_NEAR(row(c, "profiles/z/species/large1/occupancy").l1, 0.0, 1e-15);
    EXPECT_FALSE(has_row(c, "profiles/z/velocity/x"));
    EXPECT_NE(std::find(c.notes.begin(), c.notes.end(),
                        "profiles/z/velocity: only in b.h5, not compared"),
              c.notes.end());
}

TEST(FieldsCompare, AFieldOnlyOneFileHasIsLeftOutAndSaidSo) {
    const Grid g = grid_of({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
    FieldsFile a, b;
    a.fields = random_set(g, 2, 1);  // phi_small, species small and large1
    b.fields = random_set(g, 2, 2);
    b.fields.phi_small.clear();
    b.fields.speed.clear();
    b.fields.species_names[1] = "medium";
    b.projections["xy"] = random_set(collapsed(g, {true, true, false}), 2, 3);
    const Comparison c = compare_fields(a, b, "a.h5", "b.h5");
    EXPECT_TRUE(has_row(c, "fields/occupancy"));
    EXPECT_TRUE(has_row(c, "fields/velocity/z"));
    EXPECT_TRUE(has_row(c, "fields/species/small/occupancy"));
    EXPECT_FALSE(has_row(c, "fields/speed"));
    EXPECT_FALSE(has_row(c, "fields/phi_small"));
    EXPECT_FALSE(has_row(c, "fields/species/large1/occupancy"));
    EXPECT_EQ(c.notes, (std::vector<std::string>{
                           "fields/speed: only in a.h5, not compared",
                           "fields/phi_small: only in a.h5, not compared",
                           "fields/species/large1/occupancy: only in a.h5, not compared",
                           "fields/species/medium/occupancy: only in b.h5, not compared",
                           "projections/xy: only in b.h5, not compared"}));
    EXPECT_TRUE(c.difference.fields.speed.empty());
    EXPECT_EQ(c.difference.fields.species_names, std::vector<std::string>{"small"});
    const std::string report = comparison_report(c);
    EXPECT_NE(report.find("note: fields/phi_small: only in a.h5, not compared"), std::string::npos)
        << report;
}

TEST(FieldsCompare, DiffFileHoldsTheMapsAndTheTableAndReadsBack) {
    TempDir dir;
    const Grid g = grid_of({-10, -8, 0}, {2, 2, 2}, {6, 5, 4});
    FieldsFile a = with_projections(random_set(g, 2, 1), 10);
    FieldsFile b = with_projections(random_set(g, 2, 2), 20);
    b.fields.phi_small.clear();
    b.kind = WeightKind::solid_volume;
    const Comparison c = compare_fields(a, b, "a.h5", "b.h5");
    write_comparison(dir.file("diff.h5"), c, "program: pept-fields compare (test)");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"diff.h5"});

    const Comparison r = read_comparison(dir.file("diff.h5"));
    EXPECT_EQ(r.a_name, "a.h5");
    EXPECT_EQ(r.b_name, "b.h5");
    EXPECT_EQ(r.method, c.method);
    EXPECT_EQ(r.weights, "A: tracer_time, B: solid_volume");
    EXPECT_EQ(r.resampled, c.resampled);
    EXPECT_EQ(r.notes, c.notes);
    ASSERT_EQ(r.fields.size(), c.fields.size());
    for (std::size_t i = 0; i < c.fields.size(); ++i) {
        EXPECT_EQ(r.fields[i].field, c.fields[i].field);
        EXPECT_EQ(r.fields[i].unit, c.fields[i].unit);
        EXPECT_TRUE(peptkit::testing::same_bits(r.fields[i].l1, c.fields[i].l1));
        EXPECT_TRUE(peptkit::testing::same_bits(r.fields[i].l2, c.fields[i].l2));
        EXPECT_TRUE(peptkit::testing::same_bits(r.fields[i].correlation, c.fields[i].correlation));
        EXPECT_EQ(r.fields[i].cells, c.fields[i].cells);
    }
    expect_same_set(r.difference.fields, c.difference.fields, "difference");
    expect_same_set(r.difference.projections.at("zy"), c.difference.projections.at("zy"), "zy");
    EXPECT_EQ(r.difference.fields.occupancy[17], b.fields.occupancy[17] - a.fields.occupancy[17]);
    // The notes say what differs: the weights, and phi_small only in A.
    EXPECT_EQ(c.notes.front().rfind("the weights differ", 0), 0u) << c.notes.front();
    EXPECT_EQ(row(c, "fields/speed").unit, "mm ms-1");

    const h5::File f = h5::File::open(dir.file("diff.h5"));
    EXPECT_EQ(h5::Dataset::open(f, "/comparison/field").read_strings()[0], "fields/occupancy");
    EXPECT_EQ(h5::Dataset::open(f, "/comparison/cells").read_all<std::uint64_t>()[0], 120u);
    EXPECT_EQ(h5::Dataset::open(f, "/fields/occupancy").string_attribute("provenance"),
              "program: pept-fields compare (test)");
    EXPECT_TRUE(f.has("/xdmf/occupancy"));
    EXPECT_FALSE(f.has("/fields/phi_small"));

    const std::string report = comparison_report(c);
    EXPECT_NE(report.find("A: a.h5\nB: b.h5\nequal grids, compared cell by cell\n"),
              std::string::npos)
        << report;
    EXPECT_NE(report.find("fields/occupancy"), std::string::npos);
    EXPECT_NE(report.find("correlation"), std::string::npos);
}

TEST(FieldsCompare, GridsThatDoNotOverlapAreAnError) {
    FieldsFile a, b;
    a.fields = random_set(grid_of({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), 1, 1);
    b.fields = random_set(grid_of({5, 0, 0}, {1, 1, 1}, {2, 2, 2}), 1, 2);
    try {
        compare_fields(a, b, "a.h5", "b.h5");
        ADD_FAILURE() << "compared grids that do not overlap";
    } catch (const peptkit::core::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "b.h5: its grid does not overlap the grid of a.h5: nothing to compare");
    }
}

TEST(FieldsCompare, EqualGridsWithNoCommonValueSaySoNotThatTheyDoNotOverlap) {
    // B's occupancy NaN in every cell (a run that binned nothing): the grids are the same, so
    // the message must not say they do not overlap.
    FieldsFile a, b;
    a.fields = random_set(grid_of({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), 1, 1);
    b.fields = random_set(grid_of({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), 1, 2);
    std::fill(b.fields.occupancy.begin(), b.fields.occupancy.end(), std::nan(""));
    try {
        compare_fields(a, b, "a.h5", "b.h5");
        ADD_FAILURE() << "compared a file with no value";
    } catch (const peptkit::core::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("b.h5: no cell has a value in both it and a.h5 (their grids are equal"),
                  std::string::npos)
            << m;
        EXPECT_EQ(m.find("does not overlap"), std::string::npos) << m;
    }
}

TEST(FieldsCompare, FilesAreReadAndComparedByName) {
    TempDir dir;
    FieldsFile a = with_projections(random_set(grid_of({0, 0, 0}, {1, 1, 1}, {3, 4, 5}), 2, 1), 3);
    write_fields_file(dir.file("a.h5"), a);
    const Comparison c = compare_files(dir.file("a.h5"), dir.file("a.h5"));
    EXPECT_EQ(c.a_name, dir.file("a.h5"));
    EXPECT_EQ(row(c, "fields/occupancy").l2, 0.0);
    EXPECT_THROW(compare_files(dir.file("a.h5"), dir.file("missing.h5")),
                 peptkit::core::InputError);
}
