// The Mindlin tangential spring, a tangential part of contact_model.hpp, used with the Hertz
// normal part (hertz_normal.hpp): the Cundall-Strack history spring with its Coulomb cap
// (tangential_spring.hpp) with a stiffness that grows with the contact's size (R. D. Mindlin,
// J. Appl. Mech. 16 (1949) 259, without the micro-slip within the contact area, as LIGGGHTS's
// "tangential history" with "model hertz" and EDEM's Hertz-Mindlin "no slip"):
//     k_t = S_t = 8 G* sqrt(R delta),   gamma_t = c sqrt(m S_t),
// G* and the damping c those of the normal part (the same c, as LIGGGHTS).
#pragma once

#include <cmath>

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/hertz_normal.hpp"
#include "peptkit/sim/tangential_spring.hpp"

namespace peptkit::sim {

struct MindlinTangential {
    struct Pair {
        double eight_shear_modulus;  // 8 G*, Pa
        double damping;              // c
    };
    using State = TangentialElongation;
    static Pair make(const ResolvedPair&, const HertzNormal::Pair& normal, const ContactSpec&) {
        return {8.0 * normal.shear_modulus, normal.damping};
    }

    [[gnu::always_inline]] static Vec3 force(const Pair& p, double cap, const ContactInput& in,
                                             const Vec3& v_t, double dt, State& s) {
        const double k = p.eight_shear_modulus * std::sqrt(in.radius * in.overlap);
        return tangential_spring_force(k, p.damping * std::sqrt(in.reduced_mass * k), cap,
                                       in.normal, v_t, dt, s);
    }
};

}  // namespace peptkit::sim
