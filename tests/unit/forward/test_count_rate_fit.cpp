// The fit of the count-rate model (count_rate_fit.hpp): it recovers known parameters from a
// curve the model itself made (with noise); the reader of reference curves and its errors; and
// the built-in parameters of the ADAC Forte against every row of the GATE model's 50-row
// curve at 525 mm (PEPTKIT_SHARED_DATA/forte-gate-countrate/, skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/forward/count_rate_fit.hpp"
#include "peptkit/forward/material.hpp"
#include "peptkit/forward/medium.hpp"
#include "peptkit/forward/scanner.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

const std::string curve_path = PEPTKIT_SHARED_DATA "/forte-gate-countrate/countrate_525mm.csv";

ReferencePoint made_up_point() {
    ReferencePoint p;
    p.true_efficiency = 0.0105;
    p.scattered_efficiency = 0.0011;
    p.omega = {0.068, 0.068};
    return p;
}

TEST(ForwardCountRateFit, RecoversKnownParametersFromANoisyModelCurve) {
    CountRateParams truth;
    truth.efficiency = 0.81;
    truth.dead_time_us = 0.42;
    truth.window_ns = 11.5;
    const ReferencePoint point = made_up_point();
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 0.005);  // 0.5 % per value
    CountRateTable curve;
    for (int a = 1; a <= 50; ++a) {
        const Rates r = point_source_rates(truth, point, a);
        CountRatePoint q;
        q.activity_mbq = a;
        q.true_per_s = r.true_per_s * (1 + noise(rng));
        const double sr = (r.scattered_per_s + r.random_per_s) * (1 + noise(rng));
        q.total_per_s = q.true_per_s + sr;
        curve.points.push_back(q);
    }
    const CountRateFit fit = fit_count_rates(curve, point);
    EXPECT_NEAR(fit.params.efficiency, truth.efficiency, 4 * fit.efficiency_error);
    EXPECT_NEAR(fit.params.dead_time_us, truth.dead_time_us, 4 * fit.dead_time_error_us);
    EXPECT_NEAR(fit.params.window_ns, truth.window_ns, 4 * fit.window_error_ns);
    // The errors are those of 0.5 % noise: small, and not zero.
    EXPECT_LT(fit.efficiency_error, 0.01 * truth.efficiency);
    EXPECT_LT(fit.dead_time_error_us, 0.03 * truth.dead_time_us);
    EXPECT_LT(fit.window_error_ns, 0.03 * truth.window_ns);
    EXPECT_GT(fit.efficiency_error, 0.0);
    EXPECT_NEAR(fit.rms_residual, 0.005, 0.0025);
    ASSERT_EQ(fit.rows.size(), 50u);
    EXPECT_EQ(fit.rows[9].activity_mbq, 10.0);
    // Without noise the fit is exact.
    CountRateTable exact;
    for (int a = 1; a <= 50; a += 7) {
        const Rates r = point_source_rates(truth, point, a);
        exact.points.push_back({static_cast<double>(a), r.total_per_s(), r.true_per_s});
    }
    const CountRateFit e = fit_count_rates(exact, point);
    EXPECT_NEAR(e.params.efficiency, truth.efficiency, 1e-6);
    EXPECT_NEAR(e.params.dead_time_us, truth.dead_time_us, 1e-6);
    EXPECT_NEAR(e.params.window_ns, truth.window_ns, 1e-4);
    EXPECT_LT(e.max_residual, 1e-8);
}

std::string write_temp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path) << text;
    return path.string();
}

TEST(ForwardCountRateFit, ReadsReferenceCurvesAndNamesTheirErrors) {
    const std::string good = write_temp("peptkit_curve_good.csv",
                                        "# a comment\nactivity_MBq,total_kcps,true_kcps,other\n"
                                        "1,8.5,7.0,1\n2,16,13.25,1\n");
    const CountRateTable t = read_count_rate_curve(good);
    ASSERT_EQ(t.points.size(), 2u);
    EXPECT_EQ(t.points[1].total_per_s, 16000.0);
    EXPECT_EQ(t.points[1].true_per_s, 13250.0);
    EXPECT_EQ(t.points[0].scattered_random_per_s(), 1500.0);
    auto message = [](const std::string& path) {
        try {
            (void)read_count_rate_curve(path);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string header = write_temp("peptkit_curve_header.csv", "a,b,c\n1,2,3\n");
    EXPECT_NE(message(header).find("activity_MBq"), std::string::npos) << message(header);
    const std::string number =
        write_temp("peptkit_curve_number.csv", "activity_MBq,total_kcps,true_kcps\n1,x,2\n");
    EXPECT_NE(message(number).find(":2"), std::string::npos) << message(number);
    const std::string order =
        write_temp("peptkit_curve_order.csv", "activity_MBq,total_kcps,true_kcps\n2,9,8\n1,9,8\n");
    EXPECT_NE(message(order).find("increase"), std::string::npos) << message(order);
    const std::string trues =
        write_temp("peptkit_curve_true.csv", "activity_MBq,total_kcps,true_kcps\n1,7,8\n");
    EXPECT_NE(message(trues).find("true <= total"), std::string::npos) << message(trues);
    for (const auto& p : {good, header, number, order, trues}) std::filesystem::remove(p);
}

// The built-in parameters of the Forte reproduce the GATE model's curve at 525 mm, source at
// the centre, with the physics the fit used (the reference's phantom as the medium: a water
// line in a polyethylene cylinder; the scatter the single-scatter model of it misses a fitted
// number per true LOR): the total, the scattered + random and (not fitted) the true columns
// within 4 % at every row, saturation included (the residuals are at most 3.6 %:
// docs/scanner-model.md, "The fit", has the table).
TEST(ForwardCountRateFit, TheFortesParametersReproduceTheReferenceCurve) {
    if (!std::filesystem::exists(curve_path)) {
        GTEST_SKIP() << "no reference curve at " << curve_path;
    }
    const CountRateTable curve = read_count_rate_curve(curve_path);
    ASSERT_EQ(curve.points.size(), 50u);
    Physics ph;
    const Eigen::Vector3d centre = ParallelPlates(Scanner::adac_forte_params(525.0)).fov_centre();
    CylinderShape line;
    line.centre = centre;
    line.axis = Eigen::Vector3d::UnitY();
    line.radius = 6.0;
    line.length = 100.0;
    CylinderShape cylinder = line;
    cylinder.radius = 25.0;
    ph.medium.regions = {MediumRegion::make(cylinder, find_material("polyethylene")),
                         MediumRegion::make(line, find_material("water"))};
    const Scanner forte = Scanner::adac_forte(525.0, ph);
    const ReferencePoint point = forte.reference_point(forte.geometry().fov_centre());
    const CountRateFit fit = fit_count_rates(curve, point);
    // The fit made again lands on the built-in values.
    const CountRateParams& built_in = forte.count_rates();
    EXPECT_NEAR(fit.params.efficiency, built_in.efficiency, 3 * fit.efficiency_error);
    EXPECT_NEAR(fit.params.dead_time_us, built_in.dead_time_us, 3 * fit.dead_time_error_us);
    EXPECT_NEAR(fit.params.window_ns, built_in.window_ns, 3 * fit.window_error_ns);
    EXPECT_NEAR(fit.object_scatter_per_true, 0.062, 0.01);
    const double k = fit.object_scatter_per_true;
    for (const CountRatePoint& row : curve.points) {
        const Rates m = point_source_rates(built_in, point, row.activity_mbq);
        const double sr = m.scattered_per_s + k * m.true_per_s + m.random_per_s;
        EXPECT_NEAR((m.true_per_s + sr) / row.total_per_s, 1.0, 0.04) << row.activity_mbq;
        EXPECT_NEAR(sr / row.scattered_random_per_s(), 1.0, 0.04) << row.activity_mbq;
        EXPECT_NEAR(m.true_per_s / row.true_per_s, 1.0, 0.04) << row.activity_mbq;
    }
    // Without that extra scatter the phantom's single scatter and the randoms (growing as the
    // square of the activity) fall short of the scattered + random column at low activity,
    // where it grows like the activity: the fit is several times worse (5 % RMS against 1.3).
    CountRateFitOptions alone;
    alone.fit_object_scatter = false;
    EXPECT_GT(fit_count_rates(curve, point, alone).rms_residual, 3 * fit.rms_residual);
}

}  // namespace
