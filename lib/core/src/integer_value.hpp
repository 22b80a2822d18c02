// The integer columns of a table of numbers (a location's label and cluster size): a value read
// as a double is accepted when it is a whole number within [lowest, int32 max].
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "peptkit/core/number_format.hpp"

namespace peptkit::core {

// Empty when `v` is a whole number in range (stored in `out`), else what is wrong with it.
inline std::string read_integer_value(const char* column, double v, std::int32_t lowest,
                                      std::int32_t& out) {
    const double top = std::numeric_limits<std::int32_t>::max();
    if (!(v >= lowest && v <= top) || std::floor(v) != v) {
        return std::string(column) + " must be a whole number from " + std::to_string(lowest) +
               " to " + format_g(top) + ", found " + format_g(v);
    }
    out = static_cast<std::int32_t>(v);
    return {};
}

}  // namespace peptkit::core
