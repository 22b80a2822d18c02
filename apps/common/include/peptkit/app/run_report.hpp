// What a program tells its user on stderr while and after it works, each line starting with
// its label ("pept-locate: ..."):
//   progress  one line, redrawn a few times a second, only when stderr is a terminal and not
//             --quiet (peptkit::core::Progress); cleared before anything else is printed, and by
//             the destructor (an error or an interrupt leaves no half line behind)
//   warning   "LABEL: warning: ...", always
//   summary   "LABEL: ...", unless --quiet; seconds() is the time since the report was
//             created, for the summary's "in 1.23 s"
//
//   peptkit::app::RunReport report("pept-locate", quiet);
//   ... [&](const LocateProgress& p) { report.progress(p.bytes_done, p.bytes_total, "%llu", n); }
//   report.summary("%llu LORs read in %.2f s", n, report.seconds());
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "peptkit/core/progress.hpp"

namespace peptkit::app {

class RunReport {
  public:
    RunReport(std::string label, bool quiet);
    ~RunReport();
    RunReport(const RunReport&) = delete;
    RunReport& operator=(const RunReport&) = delete;

    // done of total (bytes or items; total 0: unknown) and a printf-style text.
    // (The format attributes count `this` as argument 1.)
    [[gnu::format(printf, 4, 5)]] void progress(std::uint64_t done, std::uint64_t total,
                                                const char* format, ...);
    [[gnu::format(printf, 2, 3)]] void warning(const char* format, ...);
    [[gnu::format(printf, 2, 3)]] void summary(const char* format, ...);
    // Clears the progress line.
    void finish();

    double seconds() const;
    bool quiet() const { return quiet_; }
    const std::string& label() const { return label_; }

  private:
    std::string label_;
    bool quiet_;
    core::Progress progress_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace peptkit::app
