// What the tests of the contact model's parts share (tests/unit/sim/test_linear_normal.cpp,
// tests/unit/sim/test_hertz_normal.cpp, ...): a ContactInput of one contact, a pair of two
// materials, and a binary collision integrated in the test, independently of the engine, with a
// part's force.
#pragma once

#include <algorithm>

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"

namespace peptkit::testing {

// A contact of this overlap (m), reduced mass (kg) and effective radius (m) along `normal`,
// at rest (no slip, no spin) unless the test sets them.
inline sim::ContactInput contact_input(double overlap, double reduced_mass, double radius,
                                       const sim::Vec3& normal = sim::Vec3::UnitY()) {
    sim::ContactInput in;
    in.normal = normal;
    in.overlap = overlap;
    in.velocity = sim::Vec3::Zero();
    in.rolling_velocity = sim::Vec3::Zero();
    in.reduced_mass = reduced_mass;
    in.radius = radius;
    return in;
}

// A pair of bodies of Young's moduli ea, eb (Pa) and Poisson's ratios na, nb, restitution e.
inline sim::ResolvedPair two_materials(double ea, double na, double eb, double nb, double e) {
    sim::ResolvedPair r;
    r.youngs_modulus_a = ea;
    r.poisson_ratio_a = na;
    r.youngs_modulus_b = eb;
    r.poisson_ratio_b = nb;
    r.restitution = e;
    return r;
}

struct NormalCollision {
    double rebound = 0.0;          // m/s, the speed of separation
    double duration = 0.0;         // s, the end found by linear interpolation
    double largest_overlap = 0.0;  // m, the largest at a step's end
    double sampled_overlap = 0.0;  // m, after `sample_step` steps
};

// The overlap delta'' = accel(delta, delta'), delta(0) = 0, delta'(0) = v0, integrated by the
// classical Runge-Kutta scheme in steps of h until delta is back to zero (the force may pull:
// no clip). accel is the part's force over the reduced mass, with the sign of the approach.
template <class Accel>
NormalCollision integrate_normal_collision(Accel accel, double v0, double h, long sample_step = -1,
                                           long max_steps = 100000000) {
    NormalCollision c;
    double x = 0.0, u = v0, t = 0.0;
    for (long k = 0; k < max_steps; ++k) {
        const double k1x = u, k1u = accel(x, u);
        const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, k2x);
        const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, k3x);
        const double k4x = u + h * k3u, k4u = accel(x + h * k3x, k4x);
        const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (k + 1 == sample_step) c.sampled_overlap = xn;
        if (xn <= 0.0 && k > 0) {
            const double s = x / (x - xn);
            c.duration = t + s * h;
            c.rebound = -(u + s * (un - u));
            return c;
        }
        x = xn;
        u = un;
        t += h;
        c.largest_overlap = std::max(c.largest_overlap, x);
    }
    return c;
}

}  // namespace peptkit::testing
