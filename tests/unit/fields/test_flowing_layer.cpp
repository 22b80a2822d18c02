// The flowing layer's inclination (flowing_layer.hpp) on x-y maps whose answer is known: a band
// of fast cells moving down a slope of 30 degrees over a bed creeping every way, both ways
// down; a few wild cells do not move the threshold; the layer's angle goes through a fields
// file and back; maps it cannot read are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/fields_file.hpp"
#include "peptkit/fields/flowing_layer.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::fields;

// A 40 x 40 x-y map: cells within 3 mm of the line y = -tan(30 deg) x (a surface descending
// towards +x, or towards -x when `towards_minus_x`) flow at 0.5 mm/ms along it; the others
// creep at 0.02 mm/ms in random directions. Occupancy 1 everywhere.
FieldSet slope_map(bool towards_minus_x, unsigned seed = 1) {
    FieldSet m;
    m.grid.origin = {-40.0, -40.0, 0.0};
    m.grid.spacing = {2.0, 2.0, 10.0};
    m.grid.shape = {40, 40, 1};
    const std::size_t n = m.grid.cells();
    m.occupancy.assign(n, 1.0 / static_cast<double>(n));
    m.velocity.assign(3 * n, 0.0);
    m.speed.assign(n, 0.0);
    const double a = 30.0 * std::numbers::pi / 180.0, s = towards_minus_x ? -1.0 : 1.0;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> turn(0.0, 2.0 * std::numbers::pi);
    for (std::size_t i = 0; i < 40; ++i)
        for (std::size_t j = 0; j < 40; ++j) {
            const std::size_t c = m.grid.index(i, j, 0);
            const double x = m.grid.centre(0, i), y = m.grid.centre(1, j);
            // Distance from the line through 0 along (cos a, -s sin a).
            const double d = std::abs(x * s * std::sin(a) + y * std::cos(a));
            double vx, vy;
            if (d < 3.0) {
                vx = 0.5 * s * std::cos(a);
                vy = -0.5 * std::sin(a);
            } else {
                const double phi = turn(rng);
                vx = 0.02 * std::cos(phi);
                vy = 0.02 * std::sin(phi);
            }
            m.velocity[3 * c] = vx;
            m.velocity[3 * c + 1] = vy;
            m.speed[c] = std::hypot(vx, vy);
        }
    return m;
}

TEST(FieldsFlowingLayer, ABandDownAThirtyDegreeSlope) {
    for (bool minus : {false, true}) {
        SCOPED_TRACE(minus ? "towards -x" : "towards +x");
        const auto layer = flowing_layer(slope_map(minus));
        ASSERT_TRUE(layer);
        EXPECT_NEAR(layer->angle_deg, 30.0, 1e-9);
        EXPECT_EQ(layer->descends_towards_plus_x, !minus);
        EXPECT_NEAR(layer->mean_speed, 0.5, 1e-12);
        EXPECT_GT(layer->cells, 40u);
    }
}

TEST(FieldsFlowingLayer, AFewWildCellsDoNotSetTheThreshold) {
    // Five cells at 50 mm/ms (under 1 % of the 1,600): the 99th percentile is still the band's
    // speed, so the band is the layer; the wild cells join it (at or above the threshold), and
    // they move straight down, which tilts the mean a little towards the vertical.
    FieldSet m = slope_map(false);
    for (std::size_t c : {3u, 200u, 777u, 1000u, 1500u}) {
        m.velocity[3 * c] = 0.0;
        m.velocity[3 * c + 1] = -50.0;
        m.speed[c] = 50.0;
    }
    const auto layer = flowing_layer(m);
    ASSERT_TRUE(layer);
    EXPECT_GT(layer->cells, 40u);  // the band is in: the threshold is not 25 mm/ms
    EXPECT_GT(layer->angle_deg, 30.0);
}

TEST(FieldsFlowingLayer, NoneAndRefusals) {
    FieldSet m = slope_map(false);
    std::fill(m.speed.begin(), m.speed.end(), std::nan(""));
    EXPECT_FALSE(flowing_layer(m));
    FieldSet still = slope_map(false);
    std::fill(still.velocity.begin(), still.velocity.end(), 0.0);
    std::fill(still.speed.begin(), still.speed.end(), 0.0);
    EXPECT_FALSE(flowing_layer(still));
    FieldSet deep = slope_map(false);
    deep.grid.shape[2] = 2;
    EXPECT_THROW(flowing_layer(deep), ParameterError);
    FieldSet no_velocity = slope_map(false);
    no_velocity.velocity.clear();
    EXPECT_THROW(flowing_layer(no_velocity), ParameterError);
    EXPECT_THROW(flowing_layer(slope_map(false), 1.0), ParameterError);
}

TEST(FieldsFlowingLayer, TheAngleGoesThroughAFieldsFile) {
    peptkit::testing::TempDir dir;
    FieldsFile f;
    f.fields = slope_map(false);
    f.fields.species_names = {"tracer"};
    f.fields.species_occupancy = {f.fields.occupancy};
    f.indices.flowing_layer_angle = -31.5;
    write_fields_file(dir.file("f.h5"), f);
    const FieldsFile back = read_fields_file(dir.file("f.h5"));
    ASSERT_TRUE(back.indices.flowing_layer_angle);
    EXPECT_EQ(*back.indices.flowing_layer_angle, -31.5);
}

}  // namespace
