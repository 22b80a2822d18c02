#include "peptkit/app/run_report.hpp"

#include <cstdarg>
#include <cstdio>

#include "peptkit/app/terminal_text.hpp"
#include "peptkit/core/printf_text.hpp"

namespace peptkit::app {

namespace {

std::string vformat(const char* format, std::va_list args) {
    // Names in the text may come from files: no raw control bytes reach the terminal.
    return terminal_text(core::vprintf_text(format, args));
}

}  // namespace

RunReport::RunReport(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      progress_(label_, !quiet),
      start_(std::chrono::steady_clock::now()) {}

RunReport::~RunReport() {
    finish();
}

void RunReport::progress(std::uint64_t done, std::uint64_t total, const char* format, ...) {
    if (!progress_.enabled()) return;
    std::va_list args;
    va_start(args, format);
    const std::string text = vformat(format, args);
    va_end(args);
    progress_.update(done, total, text);
}

void RunReport::warning(const char* format, ...) {
    finish();
    std::va_list args;
    va_start(args, format);
    const std::string text = vformat(format, args);
    va_end(args);
    std::fprintf(stderr, "%s: warning: %s\n", label_.c_str(), text.c_str());
}

void RunReport::summary(const char* format, ...) {
    finish();
    if (quiet_) return;
    std::va_list args;
    va_start(args, format);
    const std::string text = vformat(format, args);
    va_end(args);
    std::fprintf(stderr, "%s: %s\n", label_.c_str(), text.c_str());
}

void RunReport::finish() {
    progress_.finish();
}

double RunReport::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace peptkit::app
