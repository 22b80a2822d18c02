// Progress on long work, printed to stderr only when it is a terminal (and not --quiet).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace peptkit::core {

class Progress {
  public:
    // `label` starts every line; enabled only if `wanted` and stderr is a terminal.
    Progress(std::string label, bool wanted);
    // Reports done/total (bytes or items) with a free text; throttled to a few lines a second.
    void update(std::uint64_t done, std::uint64_t total, const std::string& text);
    // Clears the progress line.
    void finish();
    bool enabled() const { return enabled_; }

  private:
    std::string label_;
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace peptkit::core
