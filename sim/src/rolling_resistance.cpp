// The rolling part's coefficient (rolling_resistance.hpp).
#include "peptkit/sim/rolling_resistance.hpp"

#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

ConstantTorqueRolling::Pair ConstantTorqueRolling::make(const ResolvedPair& r) {
    if (!(r.rolling_friction >= 0.0) || !std::isfinite(r.rolling_friction)) {
        throw core::ParameterError("rolling friction must not be negative, not " +
                                   core::format_g(r.rolling_friction));
    }
    return {r.rolling_friction};
}

}  // namespace peptkit::sim
