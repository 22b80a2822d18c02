// The linear tangential part's coefficients (linear_tangential.hpp).
#include "peptkit/sim/linear_tangential.hpp"

#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

LinearTangential::Pair LinearTangential::make(const ResolvedPair&, const LinearNormal::Pair& n,
                                              const ContactSpec& spec) {
    const double ratio = spec.tangential_stiffness_ratio;
    if (!(ratio > 0.0) || !std::isfinite(ratio)) {
        throw core::ParameterError("the tangential stiffness ratio must be positive, not " +
                                   core::format_g(ratio));
    }
    return {ratio * n.stiffness_per_mass, ratio * n.damping_per_mass};
}

}  // namespace peptkit::sim
