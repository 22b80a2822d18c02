// The plot library's heat maps of a lattice and its colour maps: the maps' perceptual
// properties, and heat maps read back from the PNG: cell colours equal the colour map at their
// values, NaN cells grey, the colour bar's ends, equal scales on both axes, arrows pointing the
// right way, bad input refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/plot/colour.hpp"
#include "peptkit/plot/heat_map.hpp"
#include "peptkit/plot/palette.hpp"
#include "temp_dir.hpp"

#ifdef PEPTKIT_HAVE_CAIRO
#include <cairo.h>
#endif

namespace {

using namespace peptkit::plot;
using peptkit::core::ParameterError;

const double quiet_nan = std::numeric_limits<double>::quiet_NaN();

double delta_e(const Rgb& p, const Rgb& q) {
    const Lab a = to_cielab(p), b = to_cielab(q);
    return std::hypot(a.l - b.l, a.a - b.a, a.b - b.b);
}

TEST(ColourMap, CielabRoundTripAndKnownValues) {
    // White is L* 100, a* = b* = 0; black L* 0; sRGB mid grey 0.5 has L* 53.39.
    EXPECT_NEAR(to_cielab({1, 1, 1}).l, 100.0, 1e-3);
    EXPECT_NEAR(to_cielab({1, 1, 1}).a, 0.0, 1e-3);
    EXPECT_NEAR(to_cielab({1, 1, 1}).b, 0.0, 1e-3);
    EXPECT_NEAR(to_cielab({0, 0, 0}).l, 0.0, 1e-9);
    EXPECT_NEAR(to_cielab({0.5, 0.5, 0.5}).l, 53.39, 0.01);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 1000; ++n) {
        const Rgb c{u(gen), u(gen), u(gen)};
        const Rgb back = from_cielab(to_cielab(c));
        // The matrices are the standard ones to 7 digits, inverse to each other to about that.
        EXPECT_NEAR(back.r, c.r, 1e-5);
        EXPECT_NEAR(back.g, c.g, 1e-5);
        EXPECT_NEAR(back.b, c.b, 1e-5);
    }
}

TEST(ColourMap, ViridisEndsAndUniformLightness) {
    // The published ends of viridis (#440154 and #fde725 to 8 bits).
    EXPECT_NEAR(viridis(0.0).r * 255, 0x44, 0.6);
    EXPECT_NEAR(viridis(0.0).g * 255, 0x01, 0.6);
    EXPECT_NEAR(viridis(0.0).b * 255, 0x54, 0.6);
    EXPECT_NEAR(viridis(1.0).r * 255, 0xfd, 0.6);
    EXPECT_NEAR(viridis(1.0).g * 255, 0xe7, 0.6);
    EXPECT_NEAR(viridis(1.0).b * 255, 0x25, 0.6);
    // The middle: #21918c (viridis at 0.5, to 8 bits), within Delta E 1.
    EXPECT_LT(delta_e(viridis(0.5), {0x21 / 255.0, 0x91 / 255.0, 0x8c / 255.0}), 1.0);
    // Clamped outside [0, 1].
    EXPECT_LT(delta_e(viridis(-3.0), viridis(0.0)), 1e-9);
    EXPECT_LT(delta_e(viridis(7.0), viridis(1.0)), 1e-9);
    // Lightness rises steadily: over 64 equal steps, each step's Delta L* within 20 % of the
    // mean step, and the colour difference per step (Delta E*ab) within a factor 2.5 (viridis
    // is uniform in CAM02-UCS; CIELAB overweights the chroma of its blue part; a rainbow map
    // fails this by far).
    const int steps = 64;
    double l_prev = to_cielab(viridis(0.0)).l;
    const double mean_dl = (to_cielab(viridis(1.0)).l - l_prev) / steps;
    EXPECT_GT(mean_dl, 1.1);  // L* from about 15 to 91
    double de_min = 1e9, de_max = 0.0;
    for (int k = 1; k <= steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        const double l = to_cielab(viridis(t)).l;
        EXPECT_NEAR(l - l_prev, mean_dl, 0.2 * mean_dl) << "at t = " << t;
        l_prev = l;
        const double de = delta_e(viridis(t), viridis(t - 1.0 / steps));
        de_min = std::min(de_min, de);
        de_max = std::max(de_max, de);
    }
    EXPECT_LT(de_max / de_min, 2.5);
}

TEST(ColourMap, NanColourIsUnlikeEveryColourOfTheMap) {
    for (ColourScale s : {ColourScale::viridis, ColourScale::diverging}) {
        const Rgb nan = nan_colour(s);
        EXPECT_LT(delta_e(colour_at(s, quiet_nan), nan), 1e-12);
        const Lab g = to_cielab(nan);
        EXPECT_LT(std::hypot(g.a, g.b), 0.5);  // neutral
        for (int k = 0; k <= 256; ++k) {
            EXPECT_GT(delta_e(colour_at(s, k / 256.0), nan), 10.0) << "t = " << k / 256.0;
        }
    }
}

TEST(ColourMap, DivergingIsSymmetricInLightnessAndLightestAtZero) {
    for (int k = 0; k <= 50; ++k) {
        const double t = k / 100.0;
        EXPECT_NEAR(to_cielab(diverging(t)).l, to_cielab(diverging(1.0 - t)).l, 0.05);
        EXPECT_LE(to_cielab(diverging(t)).l, to_cielab(diverging(0.5)).l + 1e-9);
    }
    // Blue below the middle, red above.
    EXPECT_GT(diverging(0.0).b, diverging(0.0).r);
    EXPECT_GT(diverging(1.0).r, diverging(1.0).b);
}

// A 4 x 3 map of known values (one NaN), cells 5 mm.
HeatMap small_map() {
    HeatMap m;
    m.title = "Test map";
    m.value_label = "occupancy";
    m.x0 = -10.0;
    m.y0 = 20.0;
    m.dx = m.dy = 5.0;
    m.nx = 4;
    m.ny = 3;
    m.values = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, quiet_nan, 8.0, 9.0, 10.0, 11.0};
    return m;
}

TEST(HeatMap, RefusesBadInput) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("bad.png");
    HeatMap m = small_map();
    m.values.pop_back();
    EXPECT_THROW(m.write_png(path), ParameterError);  // size mismatch
    m = small_map();
    for (double& v : m.values) v = quiet_nan;
    EXPECT_THROW(m.write_png(path), ParameterError);  // all NaN
    m = HeatMap{};
    EXPECT_THROW(m.write_png(path), ParameterError);  // empty
    m = small_map();
    m.dx = 0.0;
    EXPECT_THROW(m.write_png(path), ParameterError);
    m = small_map();
    m.min = 3.0;
    m.max = 3.0;
    EXPECT_THROW(m.write_png(path), ParameterError);  // empty colour range
    m = small_map();
    m.arrow_u.assign(12, 1.0);
    EXPECT_THROW(m.write_png(path), ParameterError);  // one component missing
    m.arrow_v.assign(11, 1.0);
    EXPECT_THROW(m.write_png(path), ParameterError);
    EXPECT_TRUE(dir.entries().empty());  // nothing written
}

#ifdef PEPTKIT_HAVE_CAIRO

// The PNG read back, pixels as 8-bit RGB.
class Image {
  public:
    explicit Image(const std::string& path) {
        s_ = cairo_image_surface_create_from_png(path.c_str());
        EXPECT_EQ(cairo_surface_status(s_), CAIRO_STATUS_SUCCESS);
        data_ = cairo_image_surface_get_data(s_);
        stride_ = cairo_image_surface_get_stride(s_);
        w_ = cairo_image_surface_get_width(s_);
        h_ = cairo_image_surface_get_height(s_);
    }
    ~Image() { cairo_surface_destroy(s_); }
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;
    int width() const { return w_; }
    int height() const { return h_; }
    // 0..255 each (ARGB32, opaque: B, G, R, A in memory).
    std::array<int, 3> at(int x, int y) const {
        const unsigned char* p = data_ + y * stride_ + 4 * x;
        return {p[2], p[1], p[0]};
    }

  private:
    cairo_surface_t* s_ = nullptr;
    unsigned char* data_ = nullptr;
    int stride_ = 0, w_ = 0, h_ = 0;
};

std::array<int, 3> bytes(const Rgb& c) {
    return {static_cast<int>(std::lround(255 * c.r)), static_cast<int>(std::lround(255 * c.g)),
            static_cast<int>(std::lround(255 * c.b))};
}

// Equal to within one unit of 8 bits per channel (Cairo's own rounding).
::testing::AssertionResult same_colour(const std::array<int, 3>& got,
                                       const std::array<int, 3>& want) {
    for (int c = 0; c < 3; ++c) {
        if (std::abs(got[c] - want[c]) > 1) {
            return ::testing::AssertionFailure()
                   << "got (" << got[0] << ", " << got[1] << ", " << got[2] << "), want ("
                   << want[0] << ", " << want[1] << ", " << want[2] << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

TEST(HeatMap, CellsHaveTheColourOfTheirValues) {
    peptkit::testing::TempDir dir;
    const HeatMap m = small_map();
    const std::string path = dir.file("map.png");
    const HeatMapLayout L = m.write_png(path, "program: test\n");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"map.png", "map.provenance.txt"}));
    Image img(path);
    EXPECT_EQ(img.width(), L.width);
    EXPECT_EQ(img.height(), L.height);
    EXPECT_EQ(L.value_min, 0.0);
    EXPECT_EQ(L.value_max, 11.0);
    ASSERT_EQ(L.column_edges.size(), 5u);
    ASSERT_EQ(L.row_edges.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            const double v = m.values[i * 3 + j];
            const Rgb want = std::isnan(v) ? nan_colour(ColourScale::viridis) : viridis(v / 11.0);
            // The centre and the corners of the cell's pixel rectangle: the whole cell is flat.
            const int x0 = L.column_edges[i], x1 = L.column_edges[i + 1] - 1;
            const int y0 = L.row_edges[j + 1], y1 = L.row_edges[j] - 1;
            for (auto [x, y] : {std::pair{(x0 + x1) / 2, (y0 + y1) / 2}, std::pair{x0, y0},
                                std::pair{x1, y1}, std::pair{x0, y1}, std::pair{x1, y0}}) {
                EXPECT_TRUE(same_colour(img.at(x, y), bytes(want)))
                    << "cell (" << i << ", " << j << ") at pixel (" << x << ", " << y << ")";
            }
        }
    }
    // Equal scales: cells of 5 mm x 5 mm are square, and the map 4 x 3 cells.
    EXPECT_EQ(L.column_edges[1] - L.column_edges[0], L.row_edges[0] - L.row_edges[1]);
    EXPECT_NEAR(static_cast<double>(L.plot_right - L.plot_left) / (L.plot_bottom - L.plot_top),
                4.0 / 3.0, 0.01);
    // The frame is drawn just outside the cells: black there, so the layout is where the image
    // says it is.
    const int cy = (L.plot_top + L.plot_bottom) / 2, cx = (L.plot_left + L.plot_right) / 2;
    EXPECT_TRUE(same_colour(img.at(L.plot_left - 1, cy), {0, 0, 0}));
    EXPECT_TRUE(same_colour(img.at(L.plot_right, cy), {0, 0, 0}));
    EXPECT_TRUE(same_colour(img.at(cx, L.plot_top - 1), {0, 0, 0}));
    EXPECT_TRUE(same_colour(img.at(cx, L.plot_bottom), {0, 0, 0}));
    // The colour bar: the low end at the bottom, the high end at the top, aligned with the map.
    EXPECT_EQ(L.bar_top, L.plot_top);
    EXPECT_EQ(L.bar_bottom, L.plot_bottom);
    const int bx = (L.bar_left + L.bar_right) / 2;
    EXPECT_TRUE(same_colour(img.at(bx, L.bar_bottom - 1), bytes(viridis(0.0))));
    EXPECT_TRUE(same_colour(img.at(bx, L.bar_top), bytes(viridis(1.0))));
    EXPECT_TRUE(same_colour(img.at(bx, (L.bar_top + L.bar_bottom - 1) / 2), bytes(viridis(0.5))));
    // The "no data" key, in the NaN colour.
    ASSERT_TRUE(L.nan_key);
    EXPECT_TRUE(
        same_colour(img.at(L.nan_key_x, L.nan_key_y), bytes(nan_colour(ColourScale::viridis))));
    // Text: dark pixels left of the map (tick labels, axis label) and above it (the title).
    int dark_left = 0, dark_top = 0;
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) {
            const auto p = img.at(x, y);
            if (p[0] + p[1] + p[2] > 150) continue;
            if (x < L.plot_left - 12) ++dark_left;
            if (y < L.plot_top - 12) ++dark_top;
        }
    }
    EXPECT_GT(dark_left, 200);
    EXPECT_GT(dark_top, 200);
}

TEST(HeatMap, FixedRangeAndNonSquareCells) {
    peptkit::testing::TempDir dir;
    HeatMap m = small_map();
    m.values[7] = 4.0;  // no NaN: no key
    m.min = 0.0;
    m.max = 20.0;  // values up to 11 use only the lower part of the map
    m.dx = 10.0;   // cells 10 mm x 5 mm
    const std::string path = dir.file("fixed.png");
    const HeatMapLayout L = m.write_png(path);
    Image img(path);
    EXPECT_EQ(L.value_min, 0.0);
    EXPECT_EQ(L.value_max, 20.0);
    EXPECT_FALSE(L.nan_key);
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            const int x = (L.column_edges[i] + L.column_edges[i + 1] - 1) / 2;
            const int y = (L.row_edges[j + 1] + L.row_edges[j] - 1) / 2;
            EXPECT_TRUE(same_colour(img.at(x, y), bytes(viridis(m.values[i * 3 + j] / 20.0))));
        }
    }
    // Twice as wide as high, to within the rounding of the edges to pixels.
    const int w = L.column_edges[1] - L.column_edges[0], h = L.row_edges[0] - L.row_edges[1];
    EXPECT_NEAR(static_cast<double>(w) / h, 2.0, 2.0 / h);
    EXPECT_NEAR((L.plot_right - L.plot_left) / L.pixels_per_mm, 40.0, 1.0 / L.pixels_per_mm);
    EXPECT_NEAR((L.plot_bottom - L.plot_top) / L.pixels_per_mm, 15.0, 1.0 / L.pixels_per_mm);
}

// Pixels of cell (i, j) that differ from its colour, counted on each side of its centre; those
// within `band` pixels of the centre lines (where a shaft along an axis lies) are left out, so
// what is counted is the arrow's head.
struct Sides {
    int left = 0, right = 0, above = 0, below = 0;
    int total() const { return left + right; }
};
Sides marks_in_cell(const Image& img, const HeatMapLayout& L, std::size_t i, std::size_t j,
                    const std::array<int, 3>& base, double band = 0.0) {
    Sides s;
    const int x0 = L.column_edges[i], x1 = L.column_edges[i + 1];
    const int y0 = L.row_edges[j + 1], y1 = L.row_edges[j];
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const auto p = img.at(x, y);
            const int d =
                std::abs(p[0] - base[0]) + std::abs(p[1] - base[1]) + std::abs(p[2] - base[2]);
            if (d < 60) continue;
            if (std::abs(y + 0.5 - cy) > band) (x + 0.5 < cx ? s.left : s.right) += 1;
            if (std::abs(x + 0.5 - cx) > band) (y + 0.5 < cy ? s.above : s.below) += 1;
        }
    }
    return s;
}

// A 5 x 5 map of one value with arrows along (u, v) in every cell.
HeatMapLayout arrow_map(const std::string& path, double value, double u, double v) {
    HeatMap m;
    m.nx = m.ny = 5;
    m.dx = m.dy = 4.0;
    m.values.assign(25, value);
    m.min = 0.0;
    m.max = 1.0;
    m.arrow_u.assign(25, u);
    m.arrow_v.assign(25, v);
    m.arrow_u[0] = quiet_nan;  // cell (0, 0): skipped
    m.arrow_every = 1;
    return m.write_png(path);
}

TEST(HeatMap, ArrowsPointTheRightWay) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("arrows.png");
    {
        // +x over light (yellow) cells: dark arrows, the head right of the centre.
        const HeatMapLayout L = arrow_map(path, 1.0, 2.0, 0.0);
        Image img(path);
        const auto base = bytes(viridis(1.0));
        EXPECT_GT(marks_in_cell(img, L, 2, 2, base).total(), 20);
        const Sides s = marks_in_cell(img, L, 2, 2, base, 2.5);
        EXPECT_GE(s.right, 6);
        EXPECT_GE(s.right, 5 * s.left);
        EXPECT_EQ(marks_in_cell(img, L, 0, 0, base).total(), 0);  // NaN component: no arrow
        // Dark, not light, pixels: the arrow is drawn in black here.
        const int cy = (L.row_edges[2] + L.row_edges[3]) / 2;
        int darkest = 765;
        for (int x = L.column_edges[2]; x < L.column_edges[3]; ++x) {
            const auto p = img.at(x, cy);
            darkest = std::min(darkest, p[0] + p[1] + p[2]);
        }
        EXPECT_LT(darkest, 100);
    }
    {
        // +y over dark (purple) cells: light arrows, the head above the centre (y is up).
        const HeatMapLayout L = arrow_map(path, 0.0, 0.0, 3.0);
        Image img(path);
        const Sides s = marks_in_cell(img, L, 2, 2, bytes(viridis(0.0)), 2.5);
        EXPECT_GE(s.above, 6);
        EXPECT_GE(s.above, 5 * s.below);
        // Light, not dark, pixels on the dark cell.
        const int cx = (L.column_edges[2] + L.column_edges[3]) / 2;
        int lightest = 0;
        for (int y = L.row_edges[3]; y < L.row_edges[2]; ++y) {
            const auto p = img.at(cx, y);
            lightest = std::max(lightest, p[0] + p[1] + p[2]);
        }
        EXPECT_GT(lightest, 600);
    }
    {
        // -x: the head on the left.
        const HeatMapLayout L = arrow_map(path, 1.0, -1.0, 0.0);
        Image img(path);
        const Sides s = marks_in_cell(img, L, 3, 1, bytes(viridis(1.0)), 2.5);
        EXPECT_GE(s.left, 6);
        EXPECT_GE(s.left, 5 * s.right);
    }
}

TEST(HeatMap, LongestArrowIsAboutACell) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("lengths.png");
    HeatMap m;
    m.nx = 3;
    m.ny = 1;
    m.dx = m.dy = 10.0;
    m.values = {1.0, 1.0, 1.0};
    m.min = 0.0;
    m.arrow_u = {1.0, 2.0, 0.0};  // half the longest, the longest, none
    m.arrow_v = {0.0, 0.0, 0.0};
    m.arrow_every = 1;
    const HeatMapLayout L = m.write_png(path);
    Image img(path);
    const auto base = bytes(viridis(1.0));
    const int cy = (L.row_edges[0] + L.row_edges[1]) / 2;
    // The horizontal extent of the marks on the middle row of each cell.
    auto extent = [&](std::size_t i) {
        int lo = 1 << 30, hi = -1;
        for (int x = L.column_edges[i]; x < L.column_edges[i + 1]; ++x) {
            const auto p = img.at(x, cy);
            if (std::abs(p[0] - base[0]) + std::abs(p[1] - base[1]) + std::abs(p[2] - base[2]) >
                60) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        }
        return hi < 0 ? 0 : hi - lo + 1;
    };
    const double cell_px = L.column_edges[2] - L.column_edges[1];
    EXPECT_NEAR(extent(1), 0.9 * cell_px, 3.0);
    EXPECT_NEAR(extent(0), 0.45 * cell_px, 3.0);
    EXPECT_EQ(extent(2), 0);
}

TEST(HeatMap, DivergingRangeIsSymmetric) {
    peptkit::testing::TempDir dir;
    HeatMap m = small_map();
    m.scale = ColourScale::diverging;
    for (double& v : m.values) v -= 3.0;  // -3 .. 8 (and NaN)
    const std::string path = dir.file("diff.png");
    const HeatMapLayout L = m.write_png(path);
    EXPECT_EQ(L.value_min, -8.0);
    EXPECT_EQ(L.value_max, 8.0);
    Image img(path);
    // Cell (1, 0) holds 3 - 3 = 0: the middle, the lightest colour.
    const int x = (L.column_edges[1] + L.column_edges[2] - 1) / 2;
    const int y = (L.row_edges[1] + L.row_edges[0] - 1) / 2;
    EXPECT_TRUE(same_colour(img.at(x, y), bytes(diverging(0.5))));
}

TEST(HeatMap, WriteFailureLeavesNothing) {
    peptkit::testing::TempDir dir;
    EXPECT_THROW(small_map().write_png(dir.file("missing/sub/map.png"), "program: test\n"),
                 peptkit::core::OutputError);
    EXPECT_TRUE(dir.entries().empty());
}

#endif

}  // namespace
