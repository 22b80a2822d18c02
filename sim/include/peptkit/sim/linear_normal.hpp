// The linear spring-dashpot normal force (P. A. Cundall and O. D. L. Strack, Geotechnique 29
// (1979) 47; S. Luding, Granular Matter 10 (2008) 235), a normal part of contact_model.hpp.
//
// For a contact of overlap delta, speed of approach v_n = d(delta)/dt and reduced mass m:
//     f_n = k_n delta + gamma_n v_n,   k_n = m (pi^2 + ln^2 e) / t_c^2,   gamma_n = -2 m ln(e) /
//     t_c,
// so that a binary collision is the damped oscillator delta(t) = v0/w e^(-eta t) sin(w t)
// (eta = -ln(e)/t_c, w = pi/t_c): it lasts t_c and rebounds at e v0 if the force may pull at the
// end, a little faster if it is clipped at zero (normal_contact_solution.hpp). Both scale with
// the pair's reduced mass, so every pair of the same t_c and e has that duration and rebound,
// whatever its masses. Per pair: t_c and e (contact_spec.hpp).
#pragma once

#include <cmath>

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"

namespace peptkit::sim {

struct LinearNormal {
    struct Pair {
        double stiffness_per_mass;  // K = (pi^2 + ln^2 e) / t_c^2, 1/s^2
        double damping_per_mass;    // G = -2 ln(e) / t_c, 1/s
    };
    // Throws ParameterError for t_c <= 0 or e outside (0, 1].
    static Pair make(const ResolvedPair& r);

    // The force before any clip, N (k_n delta + gamma_n v_n).
    [[gnu::always_inline]] static double force(const Pair& p, const ContactInput& in, double v_n) {
        return in.reduced_mass * (p.stiffness_per_mass * in.overlap + p.damping_per_mass * v_n);
    }

    // For the checks of a scenario (contact_scales.hpp): the contact's duration (s) and an upper
    // bound of its largest overlap (m, the undamped oscillator's v / sqrt(K)) at the impact
    // speed v (m/s), for reduced mass m (kg) and effective radius R (m).
    static double duration(const Pair& p, double /*m*/, double /*R*/, double /*v*/) {
        // K - G^2/4 = pi^2 / t_c^2.
        const double w2 = p.stiffness_per_mass - 0.25 * p.damping_per_mass * p.damping_per_mass;
        return 3.141592653589793 / std::sqrt(w2);
    }
    static double max_overlap(const Pair& p, double /*m*/, double /*R*/, double v) {
        return v / std::sqrt(p.stiffness_per_mass);
    }
};

}  // namespace peptkit::sim
