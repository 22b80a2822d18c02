// The Cundall-Strack tangential spring with its Coulomb cap (P. A. Cundall and O. D. L. Strack,
// Geotechnique 29 (1979) 47; S. Luding, Granular Matter 10 (2008) 235): the mechanics that the
// linear and the Mindlin tangential parts share (linear_tangential.hpp, mindlin_tangential.hpp);
// they differ only in the stiffness k_t and damping gamma_t they pass in.
//
// The state of a contact is the spring's elongation xi (m), carried from step to step. At each
// step, with n the contact normal and v_t = v - (v.n) n the tangential slip velocity:
//   xi is turned into the tangent plane as n turns, its length kept: xi -= n (n.xi), rescaled;
//   xi += v_t dt;
//   f_t = -k_t xi - gamma_t v_t;
//   if |f_t| > mu f_n (sliding): f_t = mu f_n f_t/|f_t|, and xi is reset to the elongation that
//   gives it, xi = -(f_t + gamma_t v_t) / k_t.
// f_n is the normal force, never negative here (an attractive normal force, possible without the
// clip of contact_model.hpp, caps the friction at zero).
#pragma once

#include <cmath>

#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

// The spring's elongation: the per-contact state of the tangential parts.
struct TangentialElongation {
    Vec3 xi = Vec3::Zero();  // m

    // The state as numbers, for checkpoints (contact_model.hpp): xi's three components.
    static constexpr int doubles = 3;
    void save(double* out) const {
        out[0] = xi.x();
        out[1] = xi.y();
        out[2] = xi.z();
    }
    void load(const double* in) { xi = Vec3(in[0], in[1], in[2]); }
};

// One step of the spring: updates the elongation, returns f_t (N). k (N/m) > 0, g (N s/m) >= 0,
// cap = mu f_n >= 0 (N).
[[gnu::always_inline]] inline Vec3 tangential_spring_force(double k, double g, double cap,
                                                           const Vec3& normal, const Vec3& v_t,
                                                           double dt, TangentialElongation& s) {
    const double before = s.xi.squaredNorm();
    s.xi -= normal * normal.dot(s.xi);
    const double after = s.xi.squaredNorm();
    if (after > 0.0) s.xi *= std::sqrt(before / after);
    s.xi += v_t * dt;
    Vec3 f = -k * s.xi - g * v_t;
    const double f2 = f.squaredNorm();
    if (f2 > cap * cap) {
        f *= cap / std::sqrt(f2);  // f2 > 0 here
        s.xi = -(f + g * v_t) / k;
    }
    return f;
}

}  // namespace peptkit::sim
