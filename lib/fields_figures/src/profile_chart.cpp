#include "peptkit/fields_figures/profile_chart.hpp"

#include "peptkit/core/error.hpp"

namespace peptkit::fields_figures {

plot::Chart profile_chart(const fields::Grid& grid, int axis,
                          const std::vector<ProfileSeries>& series) {
    static const char* const names[3] = {"x", "y", "z"};
    if (axis < 0 || axis > 2) {
        throw core::ParameterError("profile: the axis must be 0 (x), 1 (y) or 2 (z); got " +
                                   std::to_string(axis));
    }
    for (int a = 0; a < 3; ++a) {
        if (a != axis && grid.shape[a] != 1) {
            throw core::ParameterError(std::string("profile along ") + names[axis] +
                                       ": the grid has " + std::to_string(grid.shape[a]) +
                                       " cells along " + names[a] +
                                       "; a profile needs one (a projection) there");
        }
    }
    if (series.empty()) throw core::ParameterError("profile: no series to draw");
    const std::size_t n = grid.shape[axis];
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = grid.centre(axis, i);
    plot::Chart chart;
    chart.x.label = std::string(names[axis]) + " (mm)";
    chart.x.min = grid.origin[axis];
    chart.x.max = grid.origin[axis] + static_cast<double>(n) * grid.spacing[axis];
    for (const ProfileSeries& s : series) {
        if (s.values.size() != n) {
            throw core::ParameterError("profile: series '" + s.label + "' has " +
                                       std::to_string(s.values.size()) + " values for " +
                                       std::to_string(n) + " cells");
        }
        chart.add({s.label, x, s.values, true, n <= 60});
    }
    return chart;
}

}  // namespace peptkit::fields_figures
