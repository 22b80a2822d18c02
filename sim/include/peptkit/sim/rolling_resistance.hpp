// The constant-torque rolling resistance (J. Ai, J.-F. Chen, J. M. Rotter and J. Y. Ooi, Powder
// Technol. 206 (2011) 269, their model A), the rolling part of contact_model.hpp:
//     M_r = -mu_r R f_n w_r / |w_r|,   w_r = w_rel - (w_rel . n) n,
// w_rel = w_i - w_j (w_i - w_wall) the relative angular velocity and n the contact normal: only
// the rolling part of the relative spin, in the tangent plane, is resisted; a spin about the
// normal (twisting) is not. Off for mu_r = 0. R is the effective radius, f_n the normal force
// (never negative here). A sphere rolling on a plane then decelerates at 5/7 mu_r g. The torque
// does not fall to zero with w_r, so a sphere at rest jitters about w_r = 0 by mu_r R f_n dt / I,
// the model's known limit (Ai et al., section 2.1).
#pragma once

#include <cmath>

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"

namespace peptkit::sim {

struct ConstantTorqueRolling {
    struct Pair {
        double coefficient;  // mu_r
    };
    // Throws ParameterError for mu_r < 0.
    static Pair make(const ResolvedPair& r);

    [[gnu::always_inline]] static Vec3 torque(const Pair& p, const ContactInput& in, double f_n) {
        if (p.coefficient == 0.0) return Vec3::Zero();
        const Vec3 w = in.rolling_velocity - in.normal * in.normal.dot(in.rolling_velocity);
        const double w2 = w.squaredNorm();
        // A spin about the normal alone (twisting) leaves of the projection its rounding error,
        // some 1e-16 of the spin, which is no rolling: below 1e-12 of the spin, no torque.
        if (w2 <= 1e-24 * in.rolling_velocity.squaredNorm()) return Vec3::Zero();
        return -p.coefficient * in.radius * f_n / std::sqrt(w2) * w;
    }
};

}  // namespace peptkit::sim
