// The figures of a fields file's grid (peptkit_fields_figures): a plane of a projection as a
// lattice heat map (cells, axes and arrows taken from the grid's axes), a profile as a chart
// spanning the grid, bad planes refused.
#include <gtest/gtest.h>

#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/grid.hpp"
#include "peptkit/fields_figures/grid_heat_map.hpp"
#include "peptkit/fields_figures/profile_chart.hpp"

namespace {

using namespace peptkit::fields_figures;
using peptkit::core::ParameterError;
using peptkit::fields::Grid;
using peptkit::plot::HeatMap;

TEST(GridHeatMap, RefusesBadPlanes) {
    Grid g;
    g.origin = {0, 0, 0};
    g.spacing = {1, 1, 1};
    g.shape = {4, 3, 2};
    EXPECT_THROW(heat_map_of(g, std::vector<double>(24, 1.0), 0, 1), ParameterError);  // 3D
    g.shape = {4, 3, 1};
    EXPECT_THROW(heat_map_of(g, std::vector<double>(11, 1.0), 0, 1), ParameterError);
    EXPECT_THROW(heat_map_of(g, std::vector<double>(12, 1.0), 1, 1), ParameterError);
    EXPECT_THROW(heat_map_of(g, std::vector<double>(12, 1.0), 0, 3), ParameterError);
    HeatMap ok = heat_map_of(g, std::vector<double>(12, 1.0), 0, 1);
    EXPECT_THROW(add_arrows(ok, g, std::vector<double>(12, 1.0), 0, 1), ParameterError);
    EXPECT_THROW(profile_chart(g, 0, {{"a", std::vector<double>(4, 1.0)}}), ParameterError);
}

TEST(GridHeatMap, PlaneOfAProjection) {
    // A zy projection: one cell along x; the map has z across and y up.
    Grid g;
    g.origin = {-50, -30, -12};
    g.spacing = {100, 2, 3};
    g.shape = {1, 5, 8};
    std::vector<double> v(g.cells()), vec(3 * g.cells());
    for (std::size_t j = 0; j < 5; ++j) {
        for (std::size_t k = 0; k < 8; ++k) {
            const std::size_t n = g.index(0, j, k);
            v[n] = 10.0 * j + k;
            vec[3 * n] = 100.0;  // x: not in the plane
            vec[3 * n + 1] = j;
            vec[3 * n + 2] = -static_cast<double>(k);
        }
    }
    HeatMap m = heat_map_of(g, v, 2, 1);
    EXPECT_EQ(m.nx, 8u);
    EXPECT_EQ(m.ny, 5u);
    EXPECT_EQ(m.x0, -12.0);
    EXPECT_EQ(m.y0, -30.0);
    EXPECT_EQ(m.dx, 3.0);
    EXPECT_EQ(m.dy, 2.0);
    EXPECT_EQ(m.x_label, "z (mm)");
    EXPECT_EQ(m.y_label, "y (mm)");
    add_arrows(m, g, vec, 2, 1, 2);
    EXPECT_EQ(m.arrow_every, 2u);
    for (std::size_t i = 0; i < 8; ++i) {
        for (std::size_t j = 0; j < 5; ++j) {
            EXPECT_EQ(m.values[i * 5 + j], 10.0 * j + i);
            EXPECT_EQ(m.arrow_u[i * 5 + j], -static_cast<double>(i));  // z component
            EXPECT_EQ(m.arrow_v[i * 5 + j], static_cast<double>(j));   // y component
        }
    }
}

TEST(GridHeatMap, ProfileChartSpansTheGrid) {
    Grid g;
    g.origin = {-60, -60, -12};
    g.spacing = {120, 120, 2};
    g.shape = {1, 1, 12};
    const peptkit::plot::Chart c = profile_chart(g, 2, {{"phi", std::vector<double>(12, 0.5)}});
    ASSERT_EQ(c.series.size(), 1u);
    EXPECT_EQ(c.x.label, "z (mm)");
    EXPECT_EQ(*c.x.min, -12.0);
    EXPECT_EQ(*c.x.max, 12.0);
    EXPECT_EQ(c.series[0].x.front(), -11.0);
    EXPECT_EQ(c.series[0].x.back(), 11.0);
}

}  // namespace
