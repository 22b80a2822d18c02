// The linear normal part's coefficients from t_c and e (linear_normal.hpp).
#include "peptkit/sim/linear_normal.hpp"

#include <cmath>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

LinearNormal::Pair LinearNormal::make(const ResolvedPair& r) {
    if (!(r.contact_time > 0.0) || !std::isfinite(r.contact_time)) {
        throw core::ParameterError("contact time must be positive, not " +
                                   core::format_g(r.contact_time));
    }
    if (!(r.restitution > 0.0 && r.restitution <= 1.0)) {
        throw core::ParameterError("restitution must lie in (0, 1], not " +
                                   core::format_g(r.restitution));
    }
    const double ln_e = std::log(r.restitution);
    const double tc = r.contact_time;
    return {(std::numbers::pi * std::numbers::pi + ln_e * ln_e) / (tc * tc), -2.0 * ln_e / tc};
}

}  // namespace peptkit::sim
