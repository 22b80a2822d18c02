// The linear tangential spring, a tangential part of contact_model.hpp: the Cundall-Strack
// history spring with its Coulomb cap (tangential_spring.hpp) with constant coefficients per
// pair, a ratio of the linear normal part's (linear_normal.hpp):
//     k_t = r k_n,   gamma_t = r gamma_n,   r = contact.tangential_stiffness_ratio (2/7 by
//     default).
// With r = 2/7 the tangential oscillation of a solid sphere's contact point (effective mass 2/7 m
// against a wall, I = 2/5 m r^2) has the normal oscillation's frequency and damping ratio, so a
// sticking oblique impact reverses the contact point's tangential velocity as the normal one's.
#pragma once

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/linear_normal.hpp"
#include "peptkit/sim/tangential_spring.hpp"

namespace peptkit::sim {

struct LinearTangential {
    struct Pair {
        double stiffness_per_mass;  // r K, 1/s^2
        double damping_per_mass;    // r G, 1/s
    };
    using State = TangentialElongation;
    // Throws ParameterError for a ratio that is not positive.
    static Pair make(const ResolvedPair& r, const LinearNormal::Pair& normal,
                     const ContactSpec& spec);

    // cap = mu f_n (N).
    [[gnu::always_inline]] static Vec3 force(const Pair& p, double cap, const ContactInput& in,
                                             const Vec3& v_t, double dt, State& s) {
        return tangential_spring_force(in.reduced_mass * p.stiffness_per_mass,
                                       in.reduced_mass * p.damping_per_mass, cap, in.normal, v_t,
                                       dt, s);
    }
};

}  // namespace peptkit::sim
