// A text output file written atomically through a large buffer (CSV writers).
#pragma once

#include <cstdio>
#include <string>

#include "peptkit/core/atomic_file.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::core {

class TextOutput {
  public:
    // Creates FINAL.part-TOKEN (atomic_file.hpp); throws OutputError if it cannot.
    explicit TextOutput(const std::string& final_path);
    ~TextOutput();
    TextOutput(const TextOutput&) = delete;
    TextOutput& operator=(const TextOutput&) = delete;

    // The buffer to append text to; flushed to disk as it fills (call maybe_flush()).
    std::string& buffer() { return buf_; }
    void number(double v) { append_number(buf_, v); }
    void maybe_flush() {
        if (buf_.size() >= (1u << 20)) flush();
    }
    // Flushes, closes and moves the file to its final name; throws OutputError on failure.
    void commit();

  private:
    void flush();
    AtomicFile file_;
    std::FILE* out_ = nullptr;
    std::string buf_;
};

}  // namespace peptkit::core
