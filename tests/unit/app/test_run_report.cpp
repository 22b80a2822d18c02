// What a program prints on stderr (run_report.hpp): a warning is "LABEL: warning: TEXT" always,
// a summary "LABEL: TEXT" unless quiet; printf formats are filled in, however long the text
// (longer than any fixed buffer); terminal escape sequences in the text reach no terminal
// (terminal_text.hpp's filter); no progress line when stderr is not a terminal.
#include <gtest/gtest.h>

#include <string>

#include "peptkit/app/run_report.hpp"

using peptkit::app::RunReport;

TEST(AppRunReport, WarningsAlwaysAndSummariesUnlessQuiet) {
    ::testing::internal::CaptureStderr();
    {
        RunReport loud("pept-locate", false);
        loud.summary("%d LORs read in %.2f s", 4000, 0.5);
        loud.warning("%s skipped", "3 samples");
        RunReport quiet("sim-tracer lors", true);
        quiet.summary("never shown");
        quiet.warning("shown: %d", 7);
        quiet.progress(1, 2, "not on a terminal");
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              "pept-locate: 4000 LORs read in 0.50 s\n"
              "pept-locate: warning: 3 samples skipped\n"
              "sim-tracer lors: warning: shown: 7\n");
}

TEST(AppRunReport, LongTextIsPrintedWhole) {
    const std::string word(5000, 'w');
    ::testing::internal::CaptureStderr();
    {
        RunReport r("x", false);
        r.summary("[%s]", word.c_str());
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "x: [" + word + "]\n");
}

TEST(AppRunReport, EscapeSequencesInTheTextReachNoTerminal) {
    ::testing::internal::CaptureStderr();
    {
        RunReport r("x", false);
        r.warning("species %s", "bad\x1b[31m");
    }
    const std::string got = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(got.find('\x1b'), std::string::npos) << got;
    EXPECT_NE(got.find("bad"), std::string::npos) << got;
}
