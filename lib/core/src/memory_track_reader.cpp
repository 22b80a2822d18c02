// A track already in memory, read like a file (checked the same way).
#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/time_order.hpp"
#include "peptkit/core/track_reader.hpp"

namespace peptkit::core {

namespace {

class MemoryTrackReader final : public TrackReader {
  public:
    MemoryTrackReader(TrackSamples s, std::string name) : s_(std::move(s)), name_(std::move(name)) {
        if (s_.tracers == 0) throw InputError::in_file(name_, "a track needs at least one tracer");
        const std::size_t n = s_.size() * s_.tracers;
        if (s_.x.size() != n || s_.y.size() != n || s_.z.size() != n) {
            throw InputError::in_file(name_, "track columns have different lengths");
        }
    }
    std::size_t tracers() const override { return s_.tracers; }
    std::uint64_t done() const override { return next_; }
    std::uint64_t total() const override { return s_.size(); }
    const std::string& name() const override { return name_; }
    std::size_t read(TrackSamples& out, std::size_t max_samples) override {
        const std::size_t m = std::min(max_samples, s_.size() - next_);
        const std::size_t p = s_.tracers;
        for (std::size_t i = next_; i < next_ + m; ++i) {
            if (auto problem = times_.check(s_.t[i]); !problem.empty()) {
                throw InputError::in_file(name_, "sample " + std::to_string(i) + ": " + problem);
            }
            out.t.push_back(s_.t[i]);
            for (std::size_t k = 0; k < p; ++k) {
                const std::size_t j = i * p + k;
                if (!std::isfinite(s_.x[j]) || !std::isfinite(s_.y[j]) || !std::isfinite(s_.z[j])) {
                    throw InputError::in_file(
                        name_, "sample " + std::to_string(i) + ": position is not finite");
                }
                out.x.push_back(s_.x[j]);
                out.y.push_back(s_.y[j]);
                out.z.push_back(s_.z[j]);
            }
        }
        next_ += m;
        return m;
    }

  private:
    TrackSamples s_;
    std::string name_;
    std::size_t next_ = 0;
    TimeOrder times_;
};

}  // namespace

std::unique_ptr<TrackReader> make_memory_track_reader(TrackSamples samples, std::string name) {
    return std::make_unique<MemoryTrackReader>(std::move(samples), std::move(name));
}

}  // namespace peptkit::core
