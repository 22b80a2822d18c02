// The contact law's coefficients from its parameters (the formulas in contact_law.hpp).
#include "peptkit/sim/contact_law.hpp"

#include <cmath>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {
constexpr double tangential_ratio = 2.0 / 7.0;
}

LinearSpringDashpot::LinearSpringDashpot(const ContactParameters& p) {
    if (!(p.contact_time > 0.0) || !std::isfinite(p.contact_time)) {
        throw ParameterError("contact time must be positive, not " + format_g(p.contact_time));
    }
    if (!(p.restitution > 0.0 && p.restitution <= 1.0)) {
        throw ParameterError("restitution must lie in (0, 1], not " + format_g(p.restitution));
    }
    if (!(p.rolling_friction >= 0.0)) {
        throw ParameterError("rolling friction must not be negative, not " +
                             format_g(p.rolling_friction));
    }
    if (!(p.dt > 0.0)) throw ParameterError("time step must be positive, not " + format_g(p.dt));
    const double ln_e = std::log(p.restitution);
    const double tc = p.contact_time;
    normal_.stiffness_per_mass = (std::numbers::pi * std::numbers::pi + ln_e * ln_e) / (tc * tc);
    normal_.damping_per_mass = -2.0 * ln_e / tc;
    tangential_.stiffness_per_mass = tangential_ratio * normal_.stiffness_per_mass;
    tangential_.damping_per_mass = tangential_ratio * normal_.damping_per_mass;
    tangential_.dt = p.dt;
    rolling_.coefficient = p.rolling_friction;
}

}  // namespace peptkit::sim
