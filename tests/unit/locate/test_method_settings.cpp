// The locating methods' settings as the provenance records them, and PEPT-ML's separation names:
// the sizes recorded are the resolved ones (from max_tracers), numbers read back the same, each
// name maps to its separation and back, an unknown one is refused naming the known ones, and
// the shared separation limits reach both separations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/locate/method_settings.hpp"

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::locate;

namespace {

std::map<std::string, std::string> as_map(const Settings& s) {
    std::map<std::string, std::string> m;
    for (const auto& [name, value] : s) EXPECT_TRUE(m.emplace(name, value).second) << name;
    return m;
}

}  // namespace

TEST(MethodSettings, BirminghamRecordsItsSampleAndAFoptThatReadsBack) {
    BirminghamOptions o;
    o.sample_size = 350;
    o.overlap = 100;
    o.fopt = 0.1 + 0.2;  // 0.30000000000000004: 17 digits keep it
    const auto m = as_map(birmingham_settings(o));
    EXPECT_EQ(m.at("method"), "Birmingham (Parker et al. 1993)");
    EXPECT_EQ(m.at("sample size"), "350");
    EXPECT_EQ(m.at("overlap"), "100");
    EXPECT_EQ(std::strtod(m.at("fopt").c_str(), nullptr), o.fopt);
}

TEST(MethodSettings, PeptMlRecordsTheSizesResolvedFromMaxTracers) {
    PeptMlOptions o;
    o.max_tracers = 3;  // pept's recipe: 200 x N LORs a sample, 150 x N shared, windows of 30 x N
    auto m = as_map(pept_ml_settings(o));
    EXPECT_EQ(m.at("method"), "PEPT-ML (Nicusan & Windows-Yule 2020)");
    EXPECT_EQ(m.at("max tracers"), "3");
    EXPECT_EQ(m.at("sample size"), "600");
    EXPECT_EQ(m.at("overlap"), "450");
    EXPECT_EQ(m.at("second pass window"), "90, overlap 89");
    EXPECT_EQ(m.count("cutoffs"), 0u);
    EXPECT_EQ(m.at("separation").rfind("velocity: cut distance 10 mm", 0), 0u)
        << m.at("separation");

    o.second.enabled = false;
    o.separation = Separation::none;
    o.cutpoints.cutoffs = CutoffBox{{-1, -2, -3}, {1, 2, 3}};
    m = as_map(pept_ml_settings(o));
    EXPECT_EQ(m.at("second pass"), "off");
    EXPECT_EQ(m.count("second pass window"), 0u);
    EXPECT_EQ(m.at("separation"), "none");
    EXPECT_EQ(m.at("cutoffs"), "-1 to 1, -2 to 2, -3 to 3 mm");
}

TEST(MethodSettings, SeparationNamesMapToTheirSeparationsAndAnUnknownOneIsRefused) {
    ASSERT_EQ(separation_names().size(), 3u);
    EXPECT_EQ(separation_names().front(), "velocity");  // the default
    const Separation expected[] = {Separation::velocity, Separation::segregate, Separation::none};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(separation_named(separation_names()[k]), expected[k]);
    }
    try {
        separation_named("Velocity");
        ADD_FAILURE() << "an unknown name accepted";
    } catch (const ParameterError& e) {
        EXPECT_STREQ(e.what(), "unknown separation 'Velocity' (velocity, segregate or none)");
    }
}

TEST(MethodSettings, SeparationLimitsReachBothSeparations) {
    PeptMlOptions o;
    set_separation_limits(o, {4.5, 7, 250.0});
    EXPECT_EQ(o.linking.cut_distance, 4.5);
    EXPECT_EQ(o.segregate.cut_distance, 4.5);
    EXPECT_EQ(o.linking.min_trajectory_size, 7u);
    EXPECT_EQ(o.segregate.min_trajectory_size, 7u);
    EXPECT_EQ(o.linking.max_time_interval, 250.0);
    EXPECT_EQ(o.segregate.max_time_interval, 250.0);
}
