// run_program: one set of exit codes for every program. 0 for success, --help and --version;
// 2 for a usage error (CLI11's parse errors, UsageError), with "PROGRAM: error: ..." and where
// to find the options; 1 for an error in an input, an output or a parameter; 128 + N after a
// stop by signal N.
#include <gtest/gtest.h>

#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "peptkit/app/exit_codes.hpp"
#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"

namespace {

namespace app = peptkit::app;

struct Outcome {
    int code = -1;
    bool ran = false;
    std::string out, err;
};

// Runs "prog ARGS..." (options --n N > 0, flag -q, subcommand "sub") with `body`.
Outcome run(
    std::vector<std::string> args, const std::function<void()>& body = [] {}) {
    CLI::App cli{"a test program", "prog"};
    cli.set_version_flag("--version", "prog 1.2.3");
    int n = 1;
    bool q = false;
    cli.add_option("--n", n, "a positive number")->transform(app::positive());
    cli.add_flag("-q", q, "quiet");
    int m = 0;
    cli.add_subcommand("sub", "a subcommand")->add_option("--m", m, "m")->required();
    args.insert(args.begin(), "prog");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    Outcome r;
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    r.code = app::run_program(cli, static_cast<int>(argv.size()), argv.data(), [&] {
        r.ran = true;
        body();
    });
    r.err = testing::internal::GetCapturedStderr();
    r.out = testing::internal::GetCapturedStdout();
    return r;
}

TEST(RunProgram, TheCodesAreTheDocumentedOnes) {
    EXPECT_EQ(app::exit_code::success, 0);
    EXPECT_EQ(app::exit_code::error, 1);
    EXPECT_EQ(app::exit_code::usage, 2);
    EXPECT_EQ(app::exit_code::signal_base + SIGINT, 130);
    EXPECT_EQ(app::exit_code::signal_base + SIGTERM, 143);
    EXPECT_EQ(app::exit_code::signal_base + SIGHUP, 129);
}

TEST(RunProgram, SuccessRunsTheBody) {
    const Outcome r = run({"--n", "3"});
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(r.ran);
    EXPECT_EQ(r.err, "");
}

TEST(RunProgram, HelpAndVersionExitZeroWithoutRunning) {
    Outcome r = run({"--help"});
    EXPECT_EQ(r.code, 0);
    EXPECT_FALSE(r.ran);
    EXPECT_NE(r.out.find("Usage: prog"), std::string::npos) << r.out;
    r = run({"--version"});
    EXPECT_EQ(r.code, 0);
    EXPECT_FALSE(r.ran);
    EXPECT_NE(r.out.find("prog 1.2.3"), std::string::npos) << r.out;
    r = run({"sub", "--help"});
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("--m"), std::string::npos) << r.out;
}

TEST(RunProgram, ParseErrorsAreUsageErrors) {
    Outcome r = run({"--n", "0"});
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(r.ran);
    EXPECT_EQ(r.err, "prog: error: --n: must be > 0, got 0\nRun 'prog --help' for the options.\n");
    r = run({"--bogus"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind("prog: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
    r = run({"--n"});
    EXPECT_EQ(r.code, 2);
    r = run({"--n", "x"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--n: 'x' is not a number"), std::string::npos) << r.err;
    // A subcommand's error names the subcommand.
    r = run({"sub"});
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(r.ran);
    EXPECT_EQ(r.err.rfind("prog sub: error: --m is required", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("Run 'prog sub --help' for the options."), std::string::npos) << r.err;
}

TEST(RunProgram, ErrorsOfTheLibrariesExitOne) {
    Outcome r = run({}, [] { throw peptkit::core::InputError::at_line("f.csv", 3, "bad"); });
    EXPECT_TRUE(r.ran);
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "prog: error: f.csv:3: bad\n");
    r = run({"sub", "--m", "1"}, [] { throw peptkit::core::ParameterError("--x must be > 0"); });
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "prog sub: error: --x must be > 0\n");
    r = run({}, [] { throw peptkit::core::OutputError("o.csv: write failed"); });
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "prog: error: o.csv: write failed\n");
    r = run({}, [] { throw std::runtime_error("anything else"); });
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "prog: error: anything else\n");
}

TEST(RunProgram, UsageErrorFromTheBodyExitsTwo) {
    const Outcome r = run({}, [] { throw app::UsageError("not in this build"); });
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "prog: error: not in this build\n");
}

TEST(RunProgram, InterruptedWithoutASignal) {
    const Outcome r = run({}, [] { throw peptkit::core::Interrupted(); });
    EXPECT_EQ(r.code, 130);
    EXPECT_EQ(r.err, "prog: interrupted; no output written\n");
}

TEST(RunProgram, InterruptedBySignalExits128PlusIt) {
    for (const auto& [sig, name] : {std::pair{SIGINT, "SIGINT"}, std::pair{SIGTERM, "SIGTERM"},
                                    std::pair{SIGHUP, "SIGHUP"}}) {
        const int s = sig;
        const Outcome r = run({}, [s] {
            const app::StopSignals stop;
            std::raise(s);
            stop.throw_if_stopped();
        });
        EXPECT_EQ(r.code, 128 + sig) << name;
        EXPECT_EQ(r.err, std::string("prog: interrupted by ") + name + "; no output written\n");
    }
}

}  // namespace
