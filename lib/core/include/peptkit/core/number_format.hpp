// Writing numbers as text: the shortest form that reads back to the same double, and short
// forms for messages and descriptions.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>

namespace peptkit::core {

// Appends `v` to `out` in the shortest round-trip form (std::to_chars).
inline void append_number(std::string& out, double v) {
    char buf[32];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ec == std::errc() ? ptr : buf);
}

// `v` in printf's %g form with `digits` significant digits (6: for messages and
// descriptions; 10: for provenance attributes).
inline std::string format_g(double v, int digits = 6) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

// "1 location", "2 locations" (`plural` when the plural is not the singular plus "s").
inline std::string counted(std::uint64_t n, const std::string& singular,
                           const std::string& plural = {}) {
    return std::to_string(n) + " " +
           (n == 1 ? singular : (plural.empty() ? singular + "s" : plural));
}

}  // namespace peptkit::core
