// The precedence of a pair's contact values (contact_spec.hpp).
#include "peptkit/sim/contact_spec.hpp"

#include <string>

namespace peptkit::sim {

namespace {

bool names_pair(const PairContactSpec& p, const std::string& a, const std::string& b) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
}

}  // namespace

ResolvedPair resolve_pair(const ContactSpec& spec, const std::vector<std::string>& species, int a,
                          int b) {
    ResolvedPair r;
    r.wall = b < 0;
    r.contact_time = spec.contact_time;
    r.restitution = spec.restitution;
    r.friction = spec.friction;
    r.rolling_friction = spec.rolling_friction;
    r.youngs_modulus_a = r.youngs_modulus_b = spec.youngs_modulus;
    r.poisson_ratio_a = r.poisson_ratio_b = spec.poisson_ratio;
    if (r.wall) {
        r.contact_time = spec.wall_contact_time.value_or(spec.contact_time);
        r.restitution = spec.wall_restitution.value_or(spec.restitution);
        r.friction = spec.wall_friction;
        r.rolling_friction = spec.wall_rolling_friction.value_or(spec.rolling_friction);
        r.youngs_modulus_b = spec.wall_youngs_modulus.value_or(spec.youngs_modulus);
        r.poisson_ratio_b = spec.wall_poisson_ratio.value_or(spec.poisson_ratio);
    }
    const auto name = [&](int k) {
        return k < 0 ? std::string(wall_name) : species.at(static_cast<std::size_t>(k));
    };
    const std::string na = name(a), nb = name(b);
    for (const PairContactSpec& p : spec.pairs) {
        if (!names_pair(p, na, nb)) continue;
        if (p.contact_time) r.contact_time = *p.contact_time;
        if (p.restitution) r.restitution = *p.restitution;
        if (p.friction) r.friction = *p.friction;
        if (p.rolling_friction) r.rolling_friction = *p.rolling_friction;
    }
    return r;
}

}  // namespace peptkit::sim
