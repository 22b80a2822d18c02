// The fuzzer's bytes as a source of choices for the structure-aware targets (fuzz_h5md,
// fuzz_checkpoint): taken in order, zeros once they run out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

class FuzzBytes {
  public:
    FuzzBytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    // An index below n (0 if n is 0), from two bytes.
    std::uint64_t index(std::uint64_t n) {
        const std::uint64_t v = (std::uint64_t{byte()} << 8) | byte();
        return n == 0 ? 0 : v % n;
    }
    // Any double, from eight bytes: NaN, infinities and subnormals among them.
    double number() {
        std::uint8_t b[8];
        for (auto& x : b) x = byte();
        double v;
        std::memcpy(&v, b, sizeof v);
        return v;
    }
    // A string of up to 7 bytes.
    std::string text() {
        const std::size_t n = byte() % 8;
        std::string s;
        for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(byte());
        return s;
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_, at_ = 0;
};
