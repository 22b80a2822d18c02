// Tracers of different activities in one simulation (Scanner::emission_rates over a list,
// SimulationOptions::tracer_activity_mbq): each tracer's decays in proportion to its activity
// under the dead time of all of them, identity with one activity for all, the recorded LORs
// split by activity, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

const Scanner& forte() {
    static const Scanner s = Scanner::adac_forte(525.0, Physics{});
    return s;
}

TEST(ForwardTracerActivity, EqualActivitiesAreOneActivityForAll) {
    const std::vector<double> a{7.5, 7.5, 7.5};
    const EmissionRates list = forte().emission_rates(a);
    const EmissionRates one = forte().emission_rates(7.5, 3);
    EXPECT_EQ(list.true_per_ms, one.true_per_ms);
    EXPECT_EQ(list.scattered_per_ms, one.scattered_per_ms);
    EXPECT_EQ(list.random_per_ms, one.random_per_ms);
    SimulationOptions so;
    so.tracer_activity_mbq = a;
    EXPECT_EQ(so.total_activity_mbq(3), 7.5 * 3);
    so.tracer_activity_mbq.clear();
    so.activity_mbq = 4.0;
    EXPECT_EQ(so.total_activity_mbq(5), 20.0);
}

TEST(ForwardTracerActivity, EachTracerTakesItsShareUnderTheDeadTimeOfAll) {
    // Tracers at one point: their singles add up as one source of the total would, so each
    // tracer's decays are its share a_k / A of that source's, and the randoms are the total's.
    const std::vector<double> a{1.0, 3.0, 6.0};
    const EmissionRates list = forte().emission_rates(a);
    const EmissionRates all = forte().emission_rates(10.0, 1);  // one source of the total
    ASSERT_EQ(list.true_per_ms.size(), 3u);
    double sum_true = 0.0, sum_scattered = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(list.true_per_ms[k], all.true_per_ms[0] * a[k] / 10.0,
                    1e-12 * all.true_per_ms[0]);
        EXPECT_NEAR(list.scattered_per_ms[k], all.scattered_per_ms[0] * a[k] / 10.0,
                    1e-12 * all.scattered_per_ms[0]);
        sum_true += list.true_per_ms[k];
        sum_scattered += list.scattered_per_ms[k];
    }
    EXPECT_NEAR(sum_true, all.true_per_ms[0], 1e-12 * sum_true);
    EXPECT_NEAR(sum_scattered, all.scattered_per_ms[0], 1e-12 * sum_scattered);
    EXPECT_NEAR(list.random_per_ms, all.random_per_ms, 1e-12 * all.random_per_ms);
    // The heads' singles by tracer, cumulative: 0.1, 0.4, 1.
    for (int h = 0; h < 2; ++h) {
        ASSERT_EQ(list.singles_cumulative[h].size(), 3u);
        EXPECT_NEAR(list.singles_cumulative[h][0], 0.1, 1e-12);
        EXPECT_NEAR(list.singles_cumulative[h][1], 0.4, 1e-12);
        EXPECT_NEAR(list.singles_cumulative[h][2], 1.0, 1e-12);
    }
    // Dead time: ten times the activity gives fewer than ten times the decays recorded.
    const EmissionRates one = forte().emission_rates(1.0, 1);
    EXPECT_LT(all.true_per_ms[0], 10.0 * one.true_per_ms[0]);
    SimulationOptions so;
    so.tracer_activity_mbq = a;
    EXPECT_EQ(so.total_activity_mbq(3), 10.0);
    const EmissionRates via = emission_rates(forte(), so, 3);
    EXPECT_EQ(via.true_per_ms, list.true_per_ms);
}

// Two tracers at the centre, 3 MBq and 1 MBq: the true LORs split 3 : 1, and their total is
// the model's rate of one source of 4 MBq there (within five standard deviations).
TEST(ForwardTracerActivity, RecordedLorsSplitByActivity) {
    TrackSamples two;  // at the track's origin: the centre of the field of view
    two.tracers = 2;
    for (double t : {0.0, 2000.0}) {
        two.t.push_back(t);
        for (int k = 0; k < 2; ++k) {
            two.x.push_back(0.0);
            two.y.push_back(0.0);
            two.z.push_back(0.0);
        }
    }
    SimulationOptions so;
    so.tracer_activity_mbq = {3.0, 1.0};
    so.seed = 11;
    LorBlock lors;
    TruthBlock truth;
    const SimulationSummary sum = simulate_track(forte(), two, so, lors, truth);
    EXPECT_EQ(sum.tracers, 2u);
    double n[2] = {0, 0};
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth.kind_at(i) == LorKind::true_coincidence) n[truth.tracer[i]] += 1;
    }
    const double trues = n[0] + n[1];
    const double expected =
        forte().point_rates(forte().geometry().fov_centre(), 4.0).true_per_s * 2.0;
    EXPECT_NEAR(trues, expected, 5.0 * std::sqrt(expected));
    const double share = n[0] / trues;
    EXPECT_NEAR(share, 0.75, 5.0 * std::sqrt(0.75 * 0.25 / trues)) << n[0] << " " << n[1];
}

TEST(ForwardTracerActivity, Errors) {
    EXPECT_THROW(forte().emission_rates(std::vector<double>{}), ParameterError);
    EXPECT_THROW(forte().emission_rates(std::vector<double>{1.0, 0.0}), ParameterError);
    EXPECT_THROW(forte().emission_rates(std::vector<double>{1.0, NAN}), ParameterError);
    // Beyond the model's sanity bound (1000 MBq in all).
    EXPECT_THROW(forte().emission_rates(std::vector<double>{600.0, 500.0}), ParameterError);
    EXPECT_NO_THROW(forte().emission_rates(std::vector<double>{20.0, 15.0}));
    SimulationOptions so;
    so.tracer_activity_mbq = {2.0, -1.0};
    try {
        so.validate();
        ADD_FAILURE() << "a negative activity passed";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("activity of tracer 1 must be > 0"), std::string::npos)
            << e.what();
    }
    so.tracer_activity_mbq = {2.0, 1.0};
    try {
        (void)emission_rates(forte(), so, 3);
        ADD_FAILURE() << "2 activities for 3 tracers passed";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("2 activities for 3 tracers"), std::string::npos)
            << e.what();
    }
}

}  // namespace
