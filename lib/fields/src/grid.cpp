// The regular grid of pept-fields (grid.hpp): parsing the bounds, choosing the cells.
//
// make_grid: n_a = ceil(L_a / c) cells along axis a for a box of length L_a and a cell of c mm
// (a ratio within 1e-9 of a whole number is taken as that number, so 120 mm in 2 mm cells is 60
// cells, not 61 through rounding); the box grows by (n_a c - L_a) / 2 on each side.
#include "peptkit/fields/grid.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/text_items.hpp"

namespace peptkit::fields {

namespace {

constexpr const char* axes = "xyz";

// The memory of the sums of one species over `cells` cells (cell_sums.hpp: weight, 3 velocity
// components, speed, samples), as text.
std::string sums_memory(double cells) {
    const double bytes = cells * 6.0 * 8.0;
    if (bytes >= 1024.0 * 1024.0 * 1024.0)
        return core::format_g(bytes / (1024.0 * 1024.0 * 1024.0), 3) + " GiB";
    return core::format_g(bytes / (1024.0 * 1024.0), 3) + " MiB";
}

}  // namespace

Bounds parse_bounds(const std::string& text, const std::string& what) {
    const std::string expected =
        what + ": expected x0:x1,y0:y1,z0:z1 in mm (e.g. -60:60,-60:60,0:40), got \"" + text + "\"";
    const std::vector<std::string_view> ranges = core::split_items(text);
    if (ranges.size() != 3) throw core::ParameterError(expected);
    Bounds b;
    for (int a = 0; a < 3; ++a) {
        const std::string_view range = ranges[static_cast<std::size_t>(a)];
        const std::size_t colon = range.find(':');
        if (colon == std::string_view::npos) throw core::ParameterError(expected);
        const std::optional<double> lo = core::parse_number(range.substr(0, colon));
        const std::optional<double> hi = core::parse_number(range.substr(colon + 1));
        if (!lo || !hi) throw core::ParameterError(expected);
        if (!std::isfinite(*lo) || !std::isfinite(*hi)) {
            throw core::ParameterError(what + ": the " + axes[a] + " range is not finite (got \"" +
                                       std::string(range) + "\")");
        }
        if (!(*lo < *hi)) {
            throw core::ParameterError(what + ": the " + std::string(1, axes[a]) +
                                       " range is inverted or empty (" + core::format_g(*lo) + ":" +
                                       core::format_g(*hi) +
                                       "; the lower end must be below the upper end)");
        }
        b.lo[a] = *lo;
        b.hi[a] = *hi;
    }
    return b;
}

Bounds Grid::bounds() const {
    Bounds b;
    for (int a = 0; a < 3; ++a) {
        b.lo[a] = origin[a];
        b.hi[a] = origin[a] + static_cast<double>(shape[a]) * spacing[a];
    }
    return b;
}

Grid make_grid(const Bounds& bounds, double cell, std::size_t max_cells) {
    if (!(std::isfinite(cell) && cell > 0.0)) {
        throw core::ParameterError("the cell size must be a positive number of mm (got " +
                                   core::format_g(cell) + ")");
    }
    Grid g;
    std::array<double, 3> count{};
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
        const double lo = bounds.lo[a], hi = bounds.hi[a];
        if (!(std::isfinite(lo) && std::isfinite(hi))) {
            throw core::ParameterError(std::string("the grid's ") + axes[a] +
                                       " bounds are not finite (" + core::format_g(lo) + ":" +
                                       core::format_g(hi) + ")");
        }
        if (!(lo < hi)) {
            throw core::ParameterError(std::string("the grid's ") + axes[a] +
                                       " bounds are inverted or empty (" + core::format_g(lo) +
                                       ":" + core::format_g(hi) +
                                       "; the lower end must be below the upper end)");
        }
        const double q = (hi - lo) / cell;
        double n = std::ceil(q);
        if (n - q > 1.0 - 1e-9 && n > 1.0) n -= 1.0;  // q a whole number but for rounding
        if (n < 1.0) n = 1.0;
        count[a] = n;
        cells *= n;
    }
    if (!(cells <= static_cast<double>(max_cells))) {
        throw core::ParameterError(
            "a grid of " + core::format_g(count[0], 10) + " x " + core::format_g(count[1], 10) +
            " x " + core::format_g(count[2], 10) + " = " + core::format_g(cells, 4) + " cells of " +
            core::format_g(cell) + " mm is too large (at most " + std::to_string(max_cells) +
            " cells; its sums alone would take " + sums_memory(cells) +
            " per species): choose a larger cell size or smaller bounds");
    }
    for (int a = 0; a < 3; ++a) {
        const double n = count[a];
        g.spacing[a] = cell;
        g.shape[a] = static_cast<std::size_t>(n);
        const double grow = (n * cell - (bounds.hi[a] - bounds.lo[a])) / 2.0;
        g.origin[a] = bounds.lo[a] - grow;
    }
    return g;
}

Bounds Extent::bounds(double cell, const std::string& what) const {
    if (!any_) throw core::InputError(what + ": no position to take the grid's extent from");
    Bounds b;
    for (int a = 0; a < 3; ++a) {
        double lo = lo_[a], hi = hi_[a];
        if (hi - lo < cell) {
            const double mid = 0.5 * (lo + hi);
            lo = mid - 0.5 * cell;
            hi = mid + 0.5 * cell;
        }
        b.lo[a] = lo;
        b.hi[a] = hi;
    }
    return b;
}

}  // namespace peptkit::fields
