// The typed options of the front ends: --threads and its bounds, the numeric checks (their
// messages name the flag and the bound, every item of a list is checked), and WIDTHxHEIGHT.
#include <gtest/gtest.h>
#include <omp.h>

#include <optional>
#include <string>
#include <vector>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/app/width_height.hpp"
#include "peptkit/core/error.hpp"

namespace {

namespace app = peptkit::app;

// Parses "prog ARGS..." into `cli`; returns CLI11's message ("" if it parsed).
std::string parse(CLI::App& cli, std::vector<std::string> args) {
    args.insert(args.begin(), "prog");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
        cli.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return {};
}

TEST(ThreadsOption, Bounds) {
    EXPECT_EQ(app::max_threads(1), 64);
    EXPECT_EQ(app::max_threads(2), 128);
    EXPECT_EQ(app::max_threads(16), 1024);
    EXPECT_EQ(app::max_threads(256), 1024);
    EXPECT_EQ(app::max_threads(0), 64);  // an unknown core count counts as one
    EXPECT_EQ(app::threads_problem("0", 2), "");
    EXPECT_EQ(app::threads_problem("1", 2), "");
    EXPECT_EQ(app::threads_problem("128", 2), "");
    EXPECT_EQ(app::threads_problem("1024", 64), "");
    EXPECT_EQ(app::threads_problem("129", 2),
              "129 is too many: at most 128 on this machine (64 per core, 2 cores; never more "
              "than 1024): more cannot run faster and may exhaust the system's threads; 0 uses "
              "all cores");
    EXPECT_NE(app::threads_problem("1025", 64).find("at most 1024"), std::string::npos);
    EXPECT_EQ(app::threads_problem("-1", 2), "must be >= 0 (0: all cores), got -1");
    EXPECT_EQ(app::threads_problem("1.5", 2), "'1.5' is not a whole number");
    EXPECT_EQ(app::threads_problem("many", 2), "'many' is not a whole number");
    EXPECT_EQ(app::threads_problem("", 2), "'' is not a whole number");
}

TEST(ThreadsOption, TheOptionChecksAndUseThreadsSetsOpenMP) {
    CLI::App cli;
    int threads = 0;
    app::add_threads_option(cli, threads);
    EXPECT_EQ(parse(cli, {"--threads", "3"}), "");
    EXPECT_EQ(threads, 3);
    const std::string too_many = parse(cli, {"--threads", "1000000000"});
    EXPECT_EQ(too_many.rfind("--threads: 1000000000 is too many: at most", 0), 0u) << too_many;
    EXPECT_EQ(parse(cli, {"--threads", "-2"}), "--threads: must be >= 0 (0: all cores), got -2");
    EXPECT_EQ(parse(cli, {"--threads", " 2 "}), "");
    EXPECT_EQ(threads, 2);

    app::use_threads(3);
    EXPECT_EQ(omp_get_max_threads(), 3);
    app::use_threads(0);  // 0 leaves OpenMP's choice alone
    EXPECT_EQ(omp_get_max_threads(), 3);
    EXPECT_THROW(app::use_threads(-1), peptkit::core::ParameterError);
    EXPECT_THROW(app::use_threads(app::max_threads(omp_get_num_procs()) + 1),
                 peptkit::core::ParameterError);
}

TEST(NumberChecks, MessagesNameTheFlagAndTheBound) {
    struct Case {
        CLI::Validator check;
        std::string good, bad, message;
    };
    const std::vector<Case> cases = {
        {app::positive(), "0.001", "0", "--x: must be > 0, got 0"},
        {app::positive(), "3", "-2", "--x: must be > 0, got -2"},
        {app::non_negative(), "0", "-0.5", "--x: must be >= 0, got -0.5"},
        {app::at_least(2), "2", "1", "--x: must be at least 2, got 1"},
        {app::fraction(), "1", "0", "--x: must be in (0, 1], got 0"},
        {app::fraction(), "0.5", "1.5", "--x: must be in (0, 1], got 1.5"},
        {app::finite_number(), "-1e3", "nan", "--x: 'nan' is not a number"},
        {app::positive(), "+4", "inf", "--x: 'inf' is not a number"},
        {app::positive(), "7", "3 mm", "--x: '3 mm' is not a number"},
    };
    for (const Case& c : cases) {
        CLI::App cli;
        double x = 0.0;
        cli.add_option("--x", x)->transform(c.check);
        EXPECT_EQ(parse(cli, {"--x", c.good}), "") << c.good;
        EXPECT_DOUBLE_EQ(x, std::stod(c.good));
        EXPECT_EQ(parse(cli, {"--x", c.bad}), c.message);
    }
}

TEST(NumberChecks, EveryItemOfAListIsChecked) {
    CLI::App cli;
    std::vector<double> v{1.0, 10.0, 30.0};
    cli.add_option("--activities", v)->delimiter(',')->transform(app::positive());
    EXPECT_EQ(parse(cli, {}), "");
    EXPECT_EQ(v, (std::vector<double>{1.0, 10.0, 30.0}));  // the default stays
    EXPECT_EQ(parse(cli, {"--activities", "1,10"}), "");
    EXPECT_EQ(v, (std::vector<double>{1.0, 10.0}));
    EXPECT_EQ(parse(cli, {"--activities", "5,0,7"}), "--activities: must be > 0, got 0");
    EXPECT_EQ(parse(cli, {"--activities", "a,7"}), "--activities: 'a' is not a number");
    EXPECT_EQ(parse(cli, {"--activities", ""}), "--activities: '' is not a number");
    // Blanks around the items are removed before CLI11 converts them.
    EXPECT_EQ(parse(cli, {"--activities", "2.5, 10 ,\t0.25 "}), "");
    EXPECT_EQ(v, (std::vector<double>{2.5, 10.0, 0.25}));
    EXPECT_EQ(parse(cli, {"--activities", "1, 0 "}), "--activities: must be > 0, got 0");
    // CLI11 drops the empty item between two commas.
    EXPECT_EQ(parse(cli, {"--activities", "5,,7"}), "");
    EXPECT_EQ(v, (std::vector<double>{5.0, 7.0}));
}

TEST(WidthHeight, Parse) {
    auto wh = [](const char* text) { return app::parse_width_height(text); };
    ASSERT_TRUE(wh("380x510"));
    EXPECT_EQ(wh("380x510")->width, 380.0);
    EXPECT_EQ(wh("380x510")->height, 510.0);
    EXPECT_EQ(wh("0.1X2.5e2")->width, 0.1);  // the nearest double, as std::stod gives
    EXPECT_EQ(wh("0.1X2.5e2")->height, 250.0);
    EXPECT_EQ(wh("+1x-2")->width, 1.0);
    EXPECT_EQ(wh("+1x-2")->height, -2.0);
    EXPECT_EQ(wh(" 300 x 400\t")->width, 300.0);  // blanks around the numbers
    EXPECT_EQ(wh(" 300 x 400\t")->height, 400.0);
    for (const char* bad : {"300x", "x300", "300", "", "x", "3x4x5", "a x b", "3 4x5", "infx1",
                            "1xnan", "3,4", "0x10x1"}) {
        EXPECT_FALSE(wh(bad)) << bad;
    }
}

TEST(WidthHeight, AsAnOption) {
    CLI::App cli;
    std::optional<app::WidthHeight> area;
    app::add_width_height_option(cli, "--area", area, "active area (mm)");
    EXPECT_EQ(parse(cli, {}), "");
    EXPECT_FALSE(area.has_value());
    EXPECT_EQ(parse(cli, {"--area", "300x400.5"}), "");
    ASSERT_TRUE(area.has_value());
    EXPECT_EQ(area->width, 300.0);
    EXPECT_EQ(area->height, 400.5);
    EXPECT_EQ(parse(cli, {"--area", " 30 X 40.25 "}), "");
    EXPECT_EQ(area->width, 30.0);
    EXPECT_EQ(area->height, 40.25);
    EXPECT_EQ(parse(cli, {"--area", "300x"}),
              "--area: expected WIDTHxHEIGHT, two numbers joined by 'x' (e.g. 380x510), got "
              "'300x'");
    EXPECT_NE(cli.help().find("--area WxH"), std::string::npos) << cli.help();
}

}  // namespace
