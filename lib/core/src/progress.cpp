#include "peptkit/core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace peptkit::core {

Progress::Progress(std::string label, bool wanted)
    : label_(std::move(label)), enabled_(wanted && ::isatty(STDERR_FILENO) == 1) {}

void Progress::update(std::uint64_t done, std::uint64_t total, const std::string& text) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    shown_ = true;
    if (total > 0) {
        std::fprintf(stderr, "\r%s: %5.1f%%  %s\x1b[K", label_.c_str(),
                     100.0 * static_cast<double>(done) / static_cast<double>(total), text.c_str());
    } else {
        std::fprintf(stderr, "\r%s: %s\x1b[K", label_.c_str(), text.c_str());
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (enabled_ && shown_) std::fprintf(stderr, "\r\x1b[K");
    shown_ = false;
}

}  // namespace peptkit::core
