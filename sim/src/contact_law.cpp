#include "peptkit/sim/contact_law.hpp"

#include <cmath>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {
constexpr double tangential_ratio = 2.0 / 7.0;
}

Vec3 TangentialSpring::force(const ContactInput& in, const Vec3& v_t, double f_n,
                             ContactHistory& h) const {
    // Keep the spring in the tangent plane as the normal turns, with its length.
    const double before = h.xi.squaredNorm();
    h.xi -= in.normal * in.normal.dot(h.xi);
    const double after = h.xi.squaredNorm();
    if (after > 0.0) h.xi *= std::sqrt(before / after);
    h.xi += v_t * dt;
    const double k = in.reduced_mass * stiffness_per_mass;
    const double g = in.reduced_mass * damping_per_mass;
    Vec3 f = -k * h.xi - g * v_t;
    const double cap = in.friction * f_n;
    const double f2 = f.squaredNorm();
    if (f2 > cap * cap) {
        f *= cap / std::sqrt(f2);  // f2 > 0 here
        h.xi = -(f + g * v_t) / k;
    }
    return f;
}

Vec3 RollingResistance::torque(const ContactInput& in, double f_n) const {
    const double w2 = in.rolling_velocity.squaredNorm();
    if (coefficient == 0.0 || w2 == 0.0) return Vec3::Zero();
    return -coefficient * in.radius * f_n / std::sqrt(w2) * in.rolling_velocity;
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

ContactForce LinearSpringDashpot::operator()(const ContactInput& in, ContactHistory& h) const {
    const double v_dot_n = in.velocity.dot(in.normal);
    const double f_n = normal_.magnitude(in, -v_dot_n);
    const Vec3 v_t = in.velocity - v_dot_n * in.normal;
    ContactForce out;
    out.force = f_n * in.normal + tangential_.force(in, v_t, f_n, h);
    out.rolling_torque = rolling_.torque(in, f_n);
    return out;
}

}  // namespace peptkit::sim
