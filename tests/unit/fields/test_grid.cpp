// The grid of pept-fields and the cell sums: --bounds parsing, the cells chosen for a box, the
// errors for bad input (inverted bounds, a cell of 0, a grid too large), and adding sums.
#include "peptkit/fields/grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/cell_sums.hpp"

using peptkit::core::ParameterError;
using namespace peptkit::fields;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// The message of the ParameterError `f` throws ("" if it throws none).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(FieldsGrid, ParsesBounds) {
    const Bounds b = parse_bounds("-60:60, -60.5:59.5,0:4e1");
    EXPECT_EQ(b.lo[0], -60.0);
    EXPECT_EQ(b.hi[0], 60.0);
    EXPECT_EQ(b.lo[1], -60.5);
    EXPECT_EQ(b.hi[1], 59.5);
    EXPECT_EQ(b.lo[2], 0.0);
    EXPECT_EQ(b.hi[2], 40.0);
}

TEST(FieldsGrid, RejectsMalformedBounds) {
    for (const char* text : {"", "1:2,3:4", "1:2,3:4,5:6,7:8", "1:2,3:4,5", "a:2,3:4,5:6",
                             "1:2,3:4,5:6x", "1:2;3:4;5:6", "1:2,3:4,:6"}) {
        const std::string m = error_of([&] { parse_bounds(text, "--bounds"); });
        EXPECT_THAT(m, HasSubstr("--bounds: expected x0:x1,y0:y1,z0:z1")) << text;
        EXPECT_THAT(m, HasSubstr(std::string("\"") + text + "\"")) << text;
    }
    EXPECT_THAT(error_of([] { parse_bounds("0:1,0:inf,0:1", "--box"); }),
                HasSubstr("--box: the y range is not finite"));
}

TEST(FieldsGrid, RejectsInvertedOrEmptyBounds) {
    // The library names the parameter; a program names its option (above).
    EXPECT_THAT(error_of([] { parse_bounds("0:10,5:-5,0:1"); }),
                HasSubstr("bounds: the y range is inverted or empty (5:-5"));
    EXPECT_THAT(error_of([] { parse_bounds("0:10,5:-5,0:1"); }), Not(HasSubstr("--")));
    EXPECT_THAT(error_of([] { parse_bounds("0:10,0:1,3:3"); }),
                HasSubstr("the z range is inverted or empty"));
    Bounds b = parse_bounds("0:10,0:10,0:10");
    b.lo[0] = 11.0;
    EXPECT_THAT(error_of([&] { make_grid(b, 1.0); }),
                HasSubstr("the grid's x bounds are inverted or empty"));
}

TEST(FieldsGrid, WholeCellsGrownSymmetrically) {
    // 120 mm in 2 mm cells is exactly 60 (not 61 by rounding); 41 mm in 2 mm is 21 cells, 42 mm
    // covering [-0.5, 41.5]; 0.3 mm in 2 mm is one cell.
    const Grid g = make_grid(parse_bounds("-60:60,0:41,0.1:0.4"), 2.0);
    EXPECT_EQ(g.shape[0], 60u);
    EXPECT_EQ(g.shape[1], 21u);
    EXPECT_EQ(g.shape[2], 1u);
    EXPECT_DOUBLE_EQ(g.origin[0], -60.0);
    EXPECT_DOUBLE_EQ(g.origin[1], -0.5);
    EXPECT_DOUBLE_EQ(g.origin[2], 0.25 - 1.0);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(g.spacing[a], 2.0);
    const Bounds b = g.bounds();
    EXPECT_DOUBLE_EQ(b.lo[1], -0.5);
    EXPECT_DOUBLE_EQ(b.hi[1], 41.5);
    EXPECT_DOUBLE_EQ(b.hi[2], 1.25);
    EXPECT_EQ(g.cells(), 60u * 21u);
    EXPECT_EQ(g.index(1, 2, 0), (1u * 21u + 2u) * 1u + 0u);
    EXPECT_DOUBLE_EQ(g.centre(0, 0), -59.0);
    // A length that is a whole number of cells but for rounding: 0.3 / 0.1.
    const Grid h = make_grid(parse_bounds("0:0.3,0:0.7,0:1.1"), 0.1);
    EXPECT_EQ(h.shape[0], 3u);
    EXPECT_EQ(h.shape[1], 7u);
    EXPECT_EQ(h.shape[2], 11u);
}

TEST(FieldsGrid, RejectsBadCells) {
    const Bounds b = parse_bounds("0:10,0:10,0:10");
    for (double cell : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()}) {
        EXPECT_THAT(error_of([&] { make_grid(b, cell); }),
                    HasSubstr("the cell size must be a positive number of mm"))
            << cell;
    }
}

TEST(FieldsGrid, RejectsGridsTooLarge) {
    const Bounds b = parse_bounds("0:1000,0:1000,0:1000");
    const std::string m = error_of([&] { make_grid(b, 0.01); });
    EXPECT_THAT(
        m, HasSubstr("a grid of 100000 x 100000 x 100000 = 1e+15 cells of 0.01 mm is too large"));
    EXPECT_THAT(m, HasSubstr("GiB per species"));
    EXPECT_THAT(m, HasSubstr("choose a larger cell size or smaller bounds"));
    EXPECT_THAT(m, Not(HasSubstr("--")));
    // Right at the limit it is fine; one cell more is not.
    EXPECT_EQ(make_grid(parse_bounds("0:10,0:10,0:10"), 1.0, 1000).cells(), 1000u);
    EXPECT_THAT(error_of([] { make_grid(parse_bounds("0:10,0:10,0:10.5"), 1.0, 1000); }),
                HasSubstr("at most 1000 cells"));
}

TEST(FieldsCellSums, ZeroedAndAdded) {
    const Grid g = make_grid(parse_bounds("0:4,0:2,0:2"), 1.0);
    CellSums a(g, WeightKind::tracer_time, {"small", "large"}, {});
    ASSERT_EQ(a.species.size(), 2u);
    EXPECT_EQ(a.volume_share, (std::vector<double>{0.5, 0.5}));
    EXPECT_EQ(a.species[1].velocity_sum.size(), 3 * g.cells());
    CellSums b = a;
    b.species[1].weight[3] = 2.0;
    b.species[1].velocity_sum[10] = -1.0;
    b.species[1].samples[3] = 4;
    b.species[0].weight_total = 5.0;
    b.species[0].weight_outside = 1.0;
    a.add(b);
    a.add(b);
    EXPECT_EQ(a.species[1].weight[3], 4.0);
    EXPECT_EQ(a.species[1].velocity_sum[10], -2.0);
    EXPECT_EQ(a.species[1].samples[3], 8u);
    EXPECT_EQ(a.species[0].weight_total, 10.0);
    EXPECT_EQ(a.species[0].weight_outside, 2.0);
    EXPECT_TRUE(a.has_velocity);
    b.has_velocity = false;
    a.add(b);
    EXPECT_FALSE(a.has_velocity);

    CellSums other_grid(make_grid(parse_bounds("0:4,0:2,0:3"), 1.0), WeightKind::tracer_time,
                        {"small", "large"}, {});
    EXPECT_THAT(error_of([&] { a.add(other_grid); }), HasSubstr("different grids"));
    CellSums other_kind(g, WeightKind::solid_volume, {"small", "large"}, {});
    EXPECT_THAT(error_of([&] { a.add(other_kind); }), HasSubstr("tracer time and of solid volume"));
    CellSums other_species(g, WeightKind::tracer_time, {"small", "big"}, {});
    EXPECT_THAT(error_of([&] { a.add(other_species); }), HasSubstr("different species"));
    EXPECT_THAT(error_of([&] {
                    CellSums(g, WeightKind::tracer_time, {"a"}, {0.5, 0.5});
                }),
                HasSubstr("2 volume shares for 1 species"));
    EXPECT_THAT(error_of([&] {
                    CellSums(g, WeightKind::tracer_time, {"a", "b"}, {0.5, 0.0});
                }),
                HasSubstr("the volume share of species \"b\" must be a positive number"));
    EXPECT_THAT(error_of([&] { CellSums(g, WeightKind::tracer_time, {}, {}); }),
                HasSubstr("at least one species"));
}

}  // namespace

TEST(FieldsGrid, AnExtentIsTheBoxOfItsPointsAtLeastACellWide) {
    Extent e;
    EXPECT_THROW(e.bounds(1.0, "tracks"), peptkit::core::InputError);
    e.add(1.0, -2.0, 5.0);
    e.add(4.0, 3.0, 5.0, 0.5);  // grown by half a millimetre
    const Bounds b = e.bounds(2.0, "tracks");
    EXPECT_EQ(b.lo[0], 1.0);
    EXPECT_EQ(b.hi[0], 4.5);
    EXPECT_EQ(b.lo[1], -2.0);
    EXPECT_EQ(b.hi[1], 3.5);
    // z spans 4.5 .. 5.5, one millimetre: widened to the 2 mm cell about its middle.
    EXPECT_EQ(b.lo[2], 4.0);
    EXPECT_EQ(b.hi[2], 6.0);
    try {
        Extent().bounds(1.0, "--snapshots run.h5");
        ADD_FAILURE() << "an empty extent gave bounds";
    } catch (const peptkit::core::InputError& err) {
        EXPECT_STREQ(err.what(), "--snapshots run.h5: no position to take the grid's extent from");
    }
}
