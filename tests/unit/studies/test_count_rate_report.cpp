// The report of a count-rate fit (count_rate_report.hpp) for a fit of known numbers: the
// summary line gives each parameter with its error and the residuals in per cent; the table has
// one row per reference point, rates in kLOR/s, the scattered + random columns from the
// reference's total less its trues and the model's scattered plus random, signed residuals.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "peptkit/studies/count_rate_report.hpp"

using namespace peptkit::forward;
using namespace peptkit::studies;

namespace {

CountRateFit known_fit() {
    CountRateFit fit;
    fit.params = {0.7484, 0.2966, 13.39, "fit"};
    fit.efficiency_error = 0.0012;
    fit.dead_time_error_us = 0.0021;
    fit.window_error_ns = 0.11;
    fit.object_scatter_per_true = 0.18;
    fit.object_scatter_error = 0.002;
    fit.rms_residual = 0.0123;
    fit.max_residual = 0.034;
    CountRateFitRow row;
    row.activity_mbq = 25;
    row.reference = {25, 40000, 30000};  // 10 k/s scattered + random
    row.model.true_per_s = 29500;
    row.model.scattered_per_s = 6000;
    row.model.random_per_s = 4200;
    row.model.live = {0.9876, 0.95};
    row.total_residual = -0.0075;
    row.scattered_random_residual = 0.02;
    row.true_residual = -1.0 / 60.0;
    fit.rows = {row, row};
    return fit;
}

}  // namespace

TEST(StudiesCountRateReport, TheSummaryGivesEachParameterWithItsError) {
    EXPECT_EQ(count_rate_fit_summary(known_fit()),
              "efficiency 0.7484 +- 0.0012, dead time 0.2966 +- 0.0021 us, window 13.39 +- 0.11 "
              "ns, object scatter 0.1800 +- 0.0020 per true; RMS residual 1.23 %, largest 3.40 % "
              "(total and scattered + random, 2 rows)");
}

TEST(StudiesCountRateReport, TheTableHasARowPerPointInKilosPerSecond) {
    std::istringstream table(count_rate_fit_table(known_fit()));
    std::vector<std::string> lines;
    for (std::string line; std::getline(table, line);) lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u);  // header, rule, two rows
    EXPECT_NE(lines[0].find("activity (MBq)"), std::string::npos);
    const std::string& r = lines[2];
    for (const char* cell : {"25", "40.00", "39.70", "-0.75", "10.00", "10.20", "+2.00", "30.00",
                             "29.50", "-1.67", "6.00", "4.20", "0.9876", "0.9500"}) {
        EXPECT_NE(r.find(std::string(" ") + cell + " "), std::string::npos) << cell << " in " << r;
    }
    EXPECT_EQ(lines[2], lines[3]);
}
