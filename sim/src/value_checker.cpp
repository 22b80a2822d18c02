// Checks of values, each naming the file and the key (value_checker.hpp).
#include "value_checker.hpp"

#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim::detail {

namespace {

// " m", or nothing.
std::string unit_suffix(std::string_view unit) {
    std::string u;
    if (!unit.empty()) {
        u = " ";
        u += unit;
    }
    return u;
}

}  // namespace

bool Range::contains(double v) const {
    return std::isfinite(v) && (lo_inclusive ? v >= lo : v > lo) &&
           (hi_inclusive ? v <= hi : v < hi);
}

std::string range_text(std::string_view name, const Range& r, std::string_view unit) {
    const std::string u = unit_suffix(unit);
    const std::string n(name);
    if (std::isinf(r.lo) && std::isinf(r.hi)) return "a finite number";
    if (std::isinf(r.hi)) return n + (r.lo_inclusive ? " >= " : " > ") + core::format_g(r.lo) + u;
    if (std::isinf(r.lo)) return n + (r.hi_inclusive ? " <= " : " < ") + core::format_g(r.hi) + u;
    return core::format_g(r.lo) + (r.lo_inclusive ? " <= " : " < ") + n +
           (r.hi_inclusive ? " <= " : " < ") + core::format_g(r.hi) + u;
}

void Checker::fail(const std::string& key, const std::string& what) const {
    throw core::ParameterError(where_ + ": " + key + ": " + what);
}

void Checker::range(const std::string& key, double v, std::string_view unit, const Range& r) const {
    if (r.contains(v)) return;
    const std::string u = unit_suffix(unit);
    fail(key, core::format_g(v) + u + " is out of range (allowed: " +
                  range_text(key.substr(key.rfind('.') + 1), r, unit) +
                  (r.note.empty() ? "" : ", " + std::string(r.note)) + ")");
}

}  // namespace peptkit::sim::detail
