// The contact law: a linear spring-dashpot normal force with a Coulomb-capped tangential
// spring and an optional rolling resistance (P. A. Cundall & O. D. L. Strack, Geotechnique 29
// (1979) 47; S. Luding, Granular Matter 10 (2008) 235). One implementation serves particle-
// particle and particle-wall contacts: a wall is a partner of infinite mass at rest in its own
// frame (the contact loop gives the wall's velocity at the contact point).
//
// For a contact of overlap delta > 0, unit normal n (from the partner to the particle), relative
// velocity v of the particle's surface against the partner's at the contact point, reduced mass
// m = m_i m_j / (m_i + m_j) (m_i for a wall):
//   normal      f_n = max(0, k_n delta + gamma_n v_n),  v_n = -v.n = d(delta)/dt, the speed of
//               approach (the same force as -gamma_n v_n with v_n the separating speed, as it
//               is also written; docs/dem.md, "The contact law": the dashpot always resists
//               the relative motion),
//               k_n = m (pi^2 + ln^2 e) / t_c^2,  gamma_n = -2 m ln(e) / t_c,
//               so that a binary collision lasts t_c and rebounds with restitution e;
//   tangential  xi += v_t dt (v_t = v - (v.n) n), xi kept in the tangent plane (rotated with n,
//               its length preserved), f_t = -k_t xi - gamma_t v_t with k_t = 2/7 k_n and
//               gamma_t = 2/7 gamma_n (the same damping ratio for a solid sphere's tangential
//               oscillation as for the normal one); if |f_t| > mu f_n, f_t = mu f_n f_t/|f_t|
//               and xi is reset to the value that gives it: xi = -(f_t + gamma_t v_t) / k_t;
//   rolling     a torque -mu_r R f_n w_r/|w_r| against the relative rolling velocity w_r
//               (R the effective radius), the constant-torque model of J. Ai et al., Powder
//               Technol. 206 (2011) 269 (their model A); off when mu_r = 0.
// The three parts are separate types that combine (NormalSpringDashpot, TangentialSpring,
// RollingResistance); LinearSpringDashpot is their sum and satisfies the ContactLaw concept
// that the contact loop (force_loop.hpp) is written against. The per-contact arithmetic is
// inline here, so that the loop compiles it into its own body.
#pragma once

#include <cmath>
#include <concepts>

#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

// The state of a contact carried from step to step: the tangential spring's displacement (m).
struct ContactHistory {
    Vec3 xi = Vec3::Zero();
};

// What the law needs to know of one contact at one step.
struct ContactInput {
    Vec3 normal;            // unit, from the partner to the particle
    double overlap;         // m, > 0
    Vec3 velocity;          // m/s, particle surface minus partner surface at the contact point
    Vec3 rolling_velocity;  // rad/s, relative rolling angular velocity (w_i - w_j; w_i - w_wall)
    double reduced_mass;    // kg
    double radius;          // m, effective radius R = r_i r_j / (r_i + r_j) (r_i for a wall)
    double friction;        // sliding friction coefficient mu of this pair
};

// The force on the particle (its partner feels the opposite) and the rolling torque on it.
struct ContactForce {
    Vec3 force = Vec3::Zero();
    Vec3 rolling_torque = Vec3::Zero();
};

// The parameters common to every pair; stiffness and damping per unit reduced mass.
struct ContactParameters {
    double contact_time = 1e-4;  // s
    double restitution = 0.8;
    double rolling_friction = 0.0;
    double dt = 2e-6;  // s, the time step (the tangential spring integrates over it)
};

template <class L>
concept ContactLaw = requires(const L& law, const ContactInput& in, ContactHistory& h) {
    { law(in, h) } -> std::same_as<ContactForce>;
};

// f_n = max(0, k_n delta + gamma_n v_n), v_n the speed of approach; returns f_n >= 0.
struct NormalSpringDashpot {
    double stiffness_per_mass;  // (pi^2 + ln^2 e) / t_c^2, 1/s^2
    double damping_per_mass;    // -2 ln(e) / t_c, 1/s
    double magnitude(const ContactInput& in, double v_n) const {
        const double f =
            in.reduced_mass * (stiffness_per_mass * in.overlap + damping_per_mass * v_n);
        return f > 0.0 ? f : 0.0;
    }
};

// The tangential spring with its Coulomb cap; updates the history.
struct TangentialSpring {
    double stiffness_per_mass;  // 2/7 of the normal one
    double damping_per_mass;
    double dt;
    Vec3 force(const ContactInput& in, const Vec3& v_t, double f_n, ContactHistory& h) const {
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
};

struct RollingResistance {
    double coefficient;  // mu_r, dimensionless
    Vec3 torque(const ContactInput& in, double f_n) const {
        const double w2 = in.rolling_velocity.squaredNorm();
        if (coefficient == 0.0 || w2 == 0.0) return Vec3::Zero();
        return -coefficient * in.radius * f_n / std::sqrt(w2) * in.rolling_velocity;
    }
};

class LinearSpringDashpot {
  public:
    // Throws ParameterError for t_c <= 0, e outside (0, 1], mu_r < 0, dt <= 0.
    explicit LinearSpringDashpot(const ContactParameters& p);
    ContactForce operator()(const ContactInput& in, ContactHistory& h) const {
        const double v_dot_n = in.velocity.dot(in.normal);
        const double f_n = normal_.magnitude(in, -v_dot_n);
        const Vec3 v_t = in.velocity - v_dot_n * in.normal;
        ContactForce out;
        out.force = f_n * in.normal + tangential_.force(in, v_t, f_n, h);
        out.rolling_torque = rolling_.torque(in, f_n);
        return out;
    }

    const NormalSpringDashpot& normal() const { return normal_; }
    const TangentialSpring& tangential() const { return tangential_; }

  private:
    NormalSpringDashpot normal_;
    TangentialSpring tangential_;
    RollingResistance rolling_;
};

static_assert(ContactLaw<LinearSpringDashpot>);

}  // namespace peptkit::sim
