// The Hertz normal force with a viscous damping from the restitution, a normal part of
// contact_model.hpp (H. Hertz, J. reine angew. Math. 92 (1882) 156; the damping's form as in
// Y. Tsuji, T. Tanaka and T. Ishida, Powder Technol. 71 (1992) 239, and as LIGGGHTS's
// "model hertz" writes it).
//
// For a contact of overlap delta, speed of approach v_n, reduced mass m and effective radius R:
//     f_n = 4/3 E* sqrt(R delta) delta + c sqrt(m S_n) v_n,   S_n = 2 E* sqrt(R delta),
//     c = 2 sqrt(5/6) |ln e| / sqrt(ln^2 e + pi^2),
//     1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b   (E Young's modulus, nu Poisson's ratio; a
//     wall's from contact.wall_youngs_modulus and wall_poisson_ratio, of infinite radius and mass).
// Scaled by delta = L x, t = (L / v0) s with L^(5/2) = 3 m v0^2 / (4 E* sqrt(R)), a collision is
//     x'' = -(x^(3/2) + kappa x^(1/4) x'),   x(0) = 0, x'(0) = 1,   kappa = c sqrt(3/2),
// whatever v0, m, R and E*: its restitution depends on c alone. With this c it is e exactly when
// the force may pull at the end of the contact (D. Antypov and J. A. Elliott, "On an analytical
// solution for the damped Hertzian spring", EPL 94 (2011) 50004), as for the linear law; with the
// force clipped at zero (contact_model.hpp) it is the clipped linear law's rebound
// (normal_contact_solution.hpp: 0.808 for e = 0.8), a match found by integrating both
// (tests/unit/sim/test_contact_model.cpp). So e means the same in both models.
// Undamped, the largest overlap at impact speed v is delta_max = (15 m v^2 / (16 E* sqrt R))^(2/5)
// and the contact lasts 2.9432 delta_max / v (the exact factor: 4/5 Gamma(2/5) Gamma(1/2) /
// Gamma(9/10)).
#pragma once

#include <cmath>

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"

namespace peptkit::sim {

struct HertzNormal {
    struct Pair {
        double effective_modulus;  // E*, Pa
        double shear_modulus;  // G*, Pa: 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b, G = E/(2(1+nu))
        double damping;        // c, dimensionless
    };
    // Throws ParameterError for E <= 0, nu outside (-1, 0.5] or e outside (0, 1].
    static Pair make(const ResolvedPair& r);

    [[gnu::always_inline]] static double force(const Pair& p, const ContactInput& in, double v_n) {
        const double s = std::sqrt(in.radius * in.overlap);      // sqrt(R delta), m
        const double stiffness = 2.0 * p.effective_modulus * s;  // S_n, N/m
        return (2.0 / 3.0) * stiffness * in.overlap +
               p.damping * std::sqrt(in.reduced_mass * stiffness) * v_n;
    }

    // For the checks of a scenario (contact_scales.hpp), undamped: the duration (s) and the
    // largest overlap (m) of a collision at speed v (m/s), reduced mass m (kg), radius R (m).
    static double max_overlap(const Pair& p, double m, double R, double v) {
        return std::pow(15.0 * m * v * v / (16.0 * p.effective_modulus * std::sqrt(R)), 0.4);
    }
    static double duration(const Pair& p, double m, double R, double v);
};

}  // namespace peptkit::sim
