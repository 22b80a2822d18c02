// Checks of values read from a file, each failure a ParameterError naming the file and the key:
// "FILE: KEY: VALUE UNIT is out of range (allowed: LO < NAME <= HI UNIT, note)". A range is
// lo (< or <=) v (< or <=) hi, an infinite bound meaning none; NaN and infinities are outside
// every range. range_text() gives the allowed part alone, for the reference tables.
#pragma once

#include <limits>
#include <string>
#include <string_view>

namespace peptkit::sim::detail {

struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    bool lo_inclusive = false;
    double hi = std::numeric_limits<double>::infinity();
    bool hi_inclusive = false;
    std::string_view note;  // appended to "allowed: ..." ("a fraction of the drum volume")

    bool contains(double v) const;
    Range noted(std::string_view text) const {
        Range r = *this;
        r.note = text;
        return r;
    }
};

// The usual ranges.
inline constexpr Range any_finite() {
    return {};
}
inline constexpr Range interval(double lo, bool lo_inclusive, double hi, bool hi_inclusive) {
    Range r;
    r.lo = lo;
    r.lo_inclusive = lo_inclusive;
    r.hi = hi;
    r.hi_inclusive = hi_inclusive;
    return r;
}
inline constexpr Range above(double lo) {
    return interval(lo, false, std::numeric_limits<double>::infinity(), false);
}
inline constexpr Range at_least(double lo) {
    return interval(lo, true, std::numeric_limits<double>::infinity(), false);
}

// "0 < fill <= 1", "diameter > 0 m", "a finite number" (without the note).
std::string range_text(std::string_view name, const Range& r, std::string_view unit);

class Checker {
  public:
    explicit Checker(std::string where) : where_(std::move(where)) {}

    const std::string& where() const { return where_; }
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

    // `name` in the message is the last part of the key.
    void range(const std::string& key, double v, std::string_view unit, const Range& r) const;
    void finite(const std::string& key, double v, std::string_view unit) const {
        range(key, v, unit, any_finite());
    }
    void positive(const std::string& key, double v, std::string_view unit,
                  std::string_view note = "") const {
        range(key, v, unit, above(0.0).noted(note));
    }
    void non_negative(const std::string& key, double v, std::string_view unit,
                      std::string_view note = "") const {
        range(key, v, unit, at_least(0.0).noted(note));
    }

  private:
    std::string where_;
};

}  // namespace peptkit::sim::detail
