#include "peptkit/forward/detection.hpp"

#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

void Crystal::validate() const {
    if (!(thickness > 0.0) || !std::isfinite(thickness)) {
        throw core::ParameterError("crystal thickness must be > 0 mm, got " +
                                   core::format_g(thickness));
    }
    if (!(mu > 0.0) || !std::isfinite(mu)) {
        throw core::ParameterError("crystal attenuation coefficient must be > 0 /mm, got " +
                                   core::format_g(mu));
    }
    if (!(recorded_depth >= 0.0 && recorded_depth <= thickness)) {
        throw core::ParameterError("recorded depth must lie in the crystal, 0.." +
                                   core::format_g(thickness) + " mm, got " +
                                   core::format_g(recorded_depth));
    }
}

double Crystal::interaction_probability(double path) const {
    return std::isfinite(path) ? -std::expm1(-mu * path) : 1.0;
}

void DetectorBlur::validate() const {
    if (!(fwhm >= 0.0 && fwhm <= 100.0)) {
        throw core::ParameterError("detector blur FWHM must be in [0, 100] mm, got " +
                                   core::format_g(fwhm));
    }
}

}  // namespace peptkit::forward
