// StopSignals: SIGINT, SIGTERM and SIGHUP set the flag and are recorded; the handlers found
// before come back afterwards; one at a time; a second signal ends the program at once, unless
// it comes within a second of the first (the same request delivered twice).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "peptkit/app/stop_signals.hpp"
#include "peptkit/core/interrupt.hpp"

namespace {

using peptkit::app::StopSignals;

std::atomic<int> g_custom{0};
extern "C" void custom_handler(int sig) {
    g_custom.store(sig);
}

TEST(StopSignals, EachSignalSetsTheFlagAndIsRecorded) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        const StopSignals stop;
        EXPECT_FALSE(stop.flag()->load());
        EXPECT_EQ(StopSignals::received(), 0);
        EXPECT_NO_THROW(stop.throw_if_stopped());
        std::raise(sig);
        EXPECT_TRUE(stop.flag()->load());
        EXPECT_EQ(StopSignals::received(), sig);
        EXPECT_THROW(stop.throw_if_stopped(), peptkit::core::Interrupted);
    }
    // The signal stays readable after the handlers are gone (for the exit code).
    EXPECT_EQ(StopSignals::received(), SIGHUP);
}

TEST(StopSignals, RestoresTheHandlersFoundBefore) {
    std::signal(SIGTERM, custom_handler);
    {
        const StopSignals stop;
        std::raise(SIGTERM);
        EXPECT_EQ(g_custom.load(), 0);
        EXPECT_TRUE(stop.flag()->load());
    }
    std::raise(SIGTERM);
    EXPECT_EQ(g_custom.load(), SIGTERM);
    std::signal(SIGTERM, SIG_DFL);
}

TEST(StopSignals, OneAtATime) {
    const StopSignals stop;
    EXPECT_THROW(StopSignals another, std::logic_error);
}

// GNU timeout signals the process and then its process group: the same request, twice within a
// moment. The second is ignored and the first one's work (a checkpoint) goes on; it once ended
// the program at once.
TEST(StopSignalsDeathTest, ASecondSignalWithinASecondIsTheFirstOnesEcho) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            const StopSignals stop;
            std::raise(SIGTERM);  // the first: a clean stop is asked for
            std::raise(SIGTERM);  // its echo
            std::raise(SIGHUP);   // another, as a group's kill may add
            std::exit(StopSignals::received() == SIGTERM && stop.flag()->load() ? 3 : 4);
        },
        testing::ExitedWithCode(3), "");
}

TEST(StopSignalsDeathTest, ALaterSecondSignalEndsTheProgramAtOnce) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            const StopSignals stop;
            std::raise(SIGHUP);
            // Past the echo's second: a user who does not want to wait.
            std::this_thread::sleep_for(std::chrono::milliseconds(1100));
            std::raise(SIGINT);
            std::exit(0);
        },
        testing::KilledBySignal(SIGINT), "");
}

TEST(StopSignals, Names) {
    EXPECT_EQ(peptkit::app::signal_name(SIGINT), "SIGINT");
    EXPECT_EQ(peptkit::app::signal_name(SIGTERM), "SIGTERM");
    EXPECT_EQ(peptkit::app::signal_name(SIGHUP), "SIGHUP");
    EXPECT_EQ(peptkit::app::signal_name(SIGUSR1), "signal " + std::to_string(SIGUSR1));
}

}  // namespace
