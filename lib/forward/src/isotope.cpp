#include "peptkit/forward/isotope.hpp"

#include <array>
#include <cctype>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

namespace {

constexpr double minute = 60.0, hour = 3600.0;

// The table of isotope.hpp (its sources there).
const std::array<Isotope, 3>& isotope_table() {
    static const std::array<Isotope, 3> t = {
        Isotope{"F-18", 109.77 * minute, 0.6335, 0.2498, 0.9686, 8, 0.6, 2.4},
        Isotope{"Ga-68", 67.71 * minute, 1.8991, 0.8360, 0.8891, 30, 3.5, 9.2},
        Isotope{"Cu-64", 12.701 * hour, 0.6531, 0.2782, 0.1752, 28, 0.7, 2.5},
    };
    return t;
}

// Lower case without hyphens: "Ga-68" and "ga68" are the same name.
std::string folded(std::string_view s) {
    std::string out;
    for (char c : s) {
        if (c == '-') continue;
        out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

std::string half_life_text(double s) {
    return s >= 2 * hour ? core::format_g(s / hour) + " h" : core::format_g(s / minute) + " min";
}

}  // namespace

std::string Isotope::describe() const {
    return name + " (half-life " + half_life_text(half_life_s) + ", E_max " +
           core::format_g(e_max_mev) + " MeV, mean " + core::format_g(e_mean_mev) + " MeV, " +
           core::format_g(positron_fraction) + " positrons per decay)";
}

std::span<const Isotope> isotopes() {
    return isotope_table();
}

std::string isotope_names() {
    std::string s;
    for (const Isotope& i : isotope_table()) s += (s.empty() ? "" : ", ") + i.name;
    return s;
}

const Isotope& find_isotope(std::string_view name) {
    const std::string key = folded(name);
    for (const Isotope& i : isotope_table()) {
        if (!key.empty() && folded(i.name) == key) return i;
    }
    throw core::ParameterError("unknown isotope '" + std::string(name) +
                               "' (known: " + isotope_names() + ")");
}

const Isotope& default_isotope() {
    return isotope_table().front();
}

}  // namespace peptkit::forward
