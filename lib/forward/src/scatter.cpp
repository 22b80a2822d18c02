#include "peptkit/forward/scatter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

namespace {

// An antiderivative of `density` in u = 2 - cos theta: density = u^-3 + 3 u^-2 - 3 u^-1 + 1, so
// the integral over [c, 1] is kn_integral(2 - c) - kn_integral(1).
double kn_integral(double u) {
    return -0.5 / (u * u) - 3.0 / u - 3.0 * std::log(u) + u;
}

}  // namespace

void ScatterModel::validate() const {
    if (!(per_true >= 0.0 && per_true <= 10.0)) {
        throw core::ParameterError("scatter: scattered per true LOR must be in [0, 10], got " +
                                   core::format_g(per_true));
    }
    if (!(energy_threshold_kev > 511.0 / 3.0 && energy_threshold_kev < 511.0)) {
        throw core::ParameterError(
            "scatter: energy threshold must be between 170.3 keV (backscatter) and 511 keV, got " +
            core::format_g(energy_threshold_kev));
    }
}

double ScatterModel::cos_max_angle() const {
    return std::clamp(2.0 - 511.0 / energy_threshold_kev, -1.0, 1.0);
}

double ScatterModel::accepted_fraction() const {
    const double all = kn_integral(3.0) - kn_integral(1.0);
    return (kn_integral(2.0 - cos_max_angle()) - kn_integral(1.0)) / all;
}

}  // namespace peptkit::forward
