// The plot library's line charts: ticks, the series' colours, and a figure that really has the
// axes and series in it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "peptkit/core/error.hpp"
#include "peptkit/plot/chart.hpp"
#include "peptkit/plot/palette.hpp"
#include "peptkit/plot/ticks.hpp"
#include "temp_dir.hpp"

#ifdef PEPTKIT_HAVE_CAIRO
#include <cairo.h>
#endif

namespace {

using namespace peptkit::plot;

TEST(Plot, NiceTicks) {
    EXPECT_EQ(nice_ticks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    EXPECT_EQ(nice_ticks(0.0, 1.0, 5),
              (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
    const auto t = nice_ticks(-3.7, 12.2, 6);
    EXPECT_EQ(t, (std::vector<double>{-2, 0, 2, 4, 6, 8, 10, 12}));
    EXPECT_EQ(nice_ticks(3.0, 3.0).size(), 1u);
    EXPECT_EQ(log_ticks(0.5, 40.0), (std::vector<double>{0.5, 1, 2, 5, 10, 20}));
    EXPECT_EQ(log_ticks(1.0, 1e6), (std::vector<double>{1, 10, 100, 1e3, 1e4, 1e5, 1e6}));
    EXPECT_EQ(tick_label(0.1), "0.1");
    EXPECT_EQ(tick_label(20.0), "20");
    EXPECT_EQ(tick_label(0.0), "0");
    EXPECT_EQ(tick_label(1e6), "1e+06");
}

TEST(Plot, SeriesColoursAreOkabeItoInTurn) {
    // Blue, then vermilion (Okabe & Ito 2008), and the eight again from the ninth series.
    EXPECT_EQ(series_colour(0).r, 0.0);
    EXPECT_EQ(series_colour(0).g, 0.447);
    EXPECT_EQ(series_colour(0).b, 0.698);
    EXPECT_EQ(series_colour(1).r, 0.835);
    EXPECT_EQ(series_colour(7).r + series_colour(7).g + series_colour(7).b, 0.0);  // black
    for (std::size_t k = 0; k < 8; ++k) {
        EXPECT_EQ(series_colour(k + 8).r, series_colour(k).r);
        EXPECT_EQ(series_colour(k + 8).g, series_colour(k).g);
        EXPECT_EQ(series_colour(k + 8).b, series_colour(k).b);
    }
}

TEST(Plot, RejectsWhatCannotBeDrawn) {
    Chart c;
    EXPECT_THROW(c.write_png("/tmp/never.png"), peptkit::core::ParameterError);
    c.add({"bad", {1, 2}, {1}});
    EXPECT_THROW(c.write_png("/tmp/never.png"), peptkit::core::ParameterError);
    Chart l;
    l.x.log = true;
    l.add({"neg", {-1, 2}, {1, 2}});
    EXPECT_THROW(l.write_png("/tmp/never.png"), peptkit::core::ParameterError);
}

#ifdef PEPTKIT_HAVE_CAIRO
TEST(Plot, WritesAPngWithAxesAndSeries) {
    peptkit::testing::TempDir dir;
    Chart c;
    c.title = "A test chart";
    c.x.label = "activity (MBq)";
    c.x.log = true;
    c.y.label = "RMS error (mm)";
    c.add({"0.1 m/s", {1, 10, 30}, {2.0, 0.8, 0.7}});
    c.add({"1 m/s", {1, 10, 30}, {9.0, 1.6, 1.2}});
    const std::string path = dir.file("chart.png");
    c.write_png(path, 640, 480);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"chart.png"}));  // no temporary left

    // The PNG signature, then read it back.
    std::ifstream in(path, std::ios::binary);
    char sig[8];
    in.read(sig, 8);
    EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_image_surface_get_width(s), 640);
    EXPECT_EQ(cairo_image_surface_get_height(s), 480);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    // Count pixels of the two series colours (Okabe-Ito blue and vermilion) and dark ones.
    int blue = 0, orange = 0, dark = 0;
    for (int y = 0; y < 480; ++y) {
        for (int x = 0; x < 640; ++x) {
            const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
            if (p[0] > 150 && p[1] > 90 && p[1] < 140 && p[2] < 30) ++blue;
            if (p[2] > 190 && p[1] > 70 && p[1] < 110 && p[0] < 30) ++orange;
            if (p[0] < 60 && p[1] < 60 && p[2] < 60) ++dark;
        }
    }
    cairo_surface_destroy(s);
    EXPECT_GT(blue, 300);
    EXPECT_GT(orange, 300);
    EXPECT_GT(dark, 2000);  // frame, ticks and text
}
#endif

}  // namespace
