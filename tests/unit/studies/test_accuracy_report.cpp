// The accuracy study's report: the exact Markdown table of given results, the chart's series
// (three per speed: RMS x, y, z against activity), and the study itself: its cases in the report's
// order, each the same as run_accuracy_case alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/studies/accuracy.hpp"
#include "peptkit/studies/accuracy_report.hpp"

namespace {

using namespace peptkit::forward;
using namespace peptkit::studies;

AccuracyResult result(double activity, double speed, double rate, double sample_ms,
                      std::size_t compared, double rms, double median, double p95) {
    AccuracyResult r;
    r.c = {activity, speed};
    r.lor_rate_per_s = rate;
    r.sample_ms = sample_ms;
    r.error.compared = compared;
    r.error.rms = rms;
    r.error.median = median;
    r.error.p95 = p95;
    // Per axis: the 3D RMS shared out 1 : 2 : 2 (squares), biases of a tenth of each.
    r.error.rms_axis[0] = rms / 3.0;
    r.error.rms_axis[1] = r.error.rms_axis[2] = 2.0 * rms / 3.0;
    for (int a = 0; a < 3; ++a) r.error.bias[a] = (a == 1 ? -0.1 : 0.1) * r.error.rms_axis[a];
    return r;
}

TEST(AccuracyReport, TableText) {
    const std::vector<AccuracyResult> results = {
        result(1.0, 0.1, 3012.4, 66.3939, 301, 2.71828, 2.0004, 5.12345),
        result(30.0, 1.0, 123456.5, 1.62, 7, 0.5, 0.25, 1.0)};
    EXPECT_EQ(accuracy_table(results),
              "| activity (MBq) | speed (m/s) | LOR/s | sample (ms) | locations | RMS error (mm) | "
              "median (mm) | p95 (mm) | RMS x (mm) | RMS y (mm) | RMS z (mm) | bias x (mm) | "
              "bias y (mm) | bias z (mm) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
              "| 1 | 0.1 | 3012 | 66.39 | 301 | 2.718 | 2.000 | 5.123 | 0.906 | 1.812 | 1.812 | "
              "0.091 | -0.181 | 0.181 |\n"
              "| 30 | 1 | 123456 | 1.62 | 7 | 0.500 | 0.250 | 1.000 | 0.167 | 0.333 | 0.333 | "
              "0.017 | -0.033 | 0.033 |\n");
    EXPECT_EQ(accuracy_table({}),
              "| activity (MBq) | speed (m/s) | LOR/s | sample (ms) | locations | RMS error (mm) | "
              "median (mm) | p95 (mm) | RMS x (mm) | RMS y (mm) | RMS z (mm) | bias x (mm) | "
              "bias y (mm) | bias z (mm) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|"
              "---|\n");
}

TEST(AccuracyReport, ChartHasASeriesPerSpeedAndAxis) {
    const std::vector<AccuracyResult> results = {
        result(1.0, 0.1, 0, 0, 1, 3.0, 0, 0), result(10.0, 0.1, 0, 0, 1, 1.0, 0, 0),
        result(1.0, 1.0, 0, 0, 1, 4.0, 0, 0), result(10.0, 1.0, 0, 0, 1, 2.0, 0, 0),
        result(30.0, 0.1, 0, 0, 1, 0.5, 0, 0)};
    AccuracyOptions opt;
    opt.radius_mm = 40.0;
    const peptkit::plot::Chart c = accuracy_chart(results, opt, "forte");
    EXPECT_EQ(c.title,
              "Birmingham method (200 LORs, fopt 0.5) on synthetic ADAC Forte data, circle r = "
              "40 mm");
    EXPECT_TRUE(c.x.log);
    EXPECT_EQ(c.x.label, "activity (MBq)");
    EXPECT_EQ(c.y.label, "RMS error per axis (mm)");
    ASSERT_TRUE(c.y.min.has_value());
    EXPECT_EQ(*c.y.min, 0.0);
    ASSERT_EQ(c.series.size(), 6u);
    const char* axes[] = {"x", "y", "z"};
    const double share[] = {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(c.series[a].label, std::string("0.1 m/s, ") + axes[a]);
        EXPECT_EQ(c.series[a].x, (std::vector<double>{1.0, 10.0, 30.0}));
        EXPECT_EQ(c.series[a].y,
                  (std::vector<double>{3.0 * share[a], 1.0 * share[a], 0.5 * share[a]}));
        EXPECT_EQ(c.series[3 + a].label, std::string("1 m/s, ") + axes[a]);
        EXPECT_EQ(c.series[3 + a].x, (std::vector<double>{1.0, 10.0}));
        EXPECT_EQ(c.series[3 + a].y, (std::vector<double>{4.0 * share[a], 2.0 * share[a]}));
    }
    opt.plane_offset_mm = -150.0;
    EXPECT_EQ(accuracy_chart(results, opt, "forte").title,
              "Birmingham (200 LORs, fopt 0.5), synthetic ADAC Forte, r = 40 mm, -150 mm off "
              "mid-plane");
    opt.plane_offset_mm = 0.0;

    opt.locate.sample_size = 100;
    opt.locate.fopt = 0.25;
    opt.radius_mm = 12.5;
    EXPECT_EQ(accuracy_chart(results, opt, "plates").title,
              "Birmingham method (100 LORs, fopt 0.25) on synthetic plates data, circle r = "
              "12.5 mm");
}

TEST(AccuracyStudy, CasesInTheReportsOrderEachAsRunAlone) {
    const Scanner forte = Scanner::adac_forte(600.0);
    AccuracyOptions opt;
    opt.locations = 10;
    opt.min_duration_ms = 100.0;
    const std::vector<double> activities = {20.0, 5.0}, speeds = {1.0, 0.5};
    const auto results = run_accuracy_study(forte, activities, speeds, opt);
    ASSERT_EQ(results.size(), 4u);
    std::size_t i = 0;
    for (double v : speeds) {
        for (double a : activities) {
            const AccuracyResult alone = run_accuracy_case(forte, {a, v}, opt);
            EXPECT_EQ(results[i].c.activity_mbq, a);
            EXPECT_EQ(results[i].c.speed_m_per_s, v);
            EXPECT_EQ(results[i].lor_rate_per_s, alone.lor_rate_per_s);
            EXPECT_EQ(results[i].error.compared, alone.error.compared);
            EXPECT_EQ(results[i].error.rms, alone.error.rms);
            EXPECT_GT(results[i].error.compared, 0u);
            ++i;
        }
    }
    // The table's rows follow the results.
    const std::string table = accuracy_table(results);
    EXPECT_NE(table.find("\n| 20 | 1 | "), std::string::npos);
    EXPECT_LT(table.find("\n| 5 | 1 | "), table.find("\n| 20 | 0.5 | "));

    EXPECT_THROW(run_accuracy_study(forte, {}, speeds, opt), peptkit::core::ParameterError);
    EXPECT_THROW(run_accuracy_study(forte, activities, {}, opt), peptkit::core::ParameterError);
}

}  // namespace
