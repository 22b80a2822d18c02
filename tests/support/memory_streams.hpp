// A LOR reader over a block in memory and a locations writer that keeps what it is given:
// the two ends of the streaming drivers, for tests.
#pragma once

#include <algorithm>

#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/lor_reader.hpp"

namespace peptkit::testing {

// Hands out the block's LORs, at most `max_read` per call.
class BlockReader final : public core::LorReader {
  public:
    BlockReader(const core::LorBlock& b, std::size_t max_read) : b_(b), max_(max_read) {}
    std::size_t read(core::LorBlock& out, std::size_t max_lors) override {
        const std::size_t n = std::min({max_lors, max_, b_.size() - next_});
        out.append(b_, next_, n);
        next_ += n;
        return n;
    }
    std::uint64_t bytes_done() const override { return next_; }
    std::uint64_t bytes_total() const override { return b_.size(); }

  private:
    const core::LorBlock& b_;
    std::size_t max_;
    std::size_t next_ = 0;
};

class MemoryWriter final : public core::LocationWriter {
  public:
    void write(const core::LocationBlock& l) override { all.append(l); }
    void commit() override {}
    core::LocationBlock all;
};

}  // namespace peptkit::testing
