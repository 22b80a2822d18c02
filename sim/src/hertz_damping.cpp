// The scaled Hertz collision and the damping that gives a restitution (hertz_damping.hpp).
#include "peptkit/sim/hertz_damping.hpp"

#include <cmath>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

constexpr double step = 1e-4;
constexpr double largest_damping = 1e3;

struct Phase {
    double x, u;  // scaled overlap and its rate
};

double force(double kappa, const Phase& p) {
    const double x = p.x > 0.0 ? p.x : 0.0;
    const double root = std::sqrt(x);
    return x * root + kappa * std::sqrt(root) * p.u;
}

Phase rate(double kappa, const Phase& p) {
    return {p.u, -force(kappa, p)};
}

Phase advance(double kappa, const Phase& p, double h) {
    const Phase k1 = rate(kappa, p);
    const Phase k2 = rate(kappa, {p.x + 0.5 * h * k1.x, p.u + 0.5 * h * k1.u});
    const Phase k3 = rate(kappa, {p.x + 0.5 * h * k2.x, p.u + 0.5 * h * k2.u});
    const Phase k4 = rate(kappa, {p.x + h * k3.x, p.u + h * k3.u});
    return {p.x + h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
            p.u + h / 6.0 * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u)};
}

}  // namespace

double hertz_restitution(double damping, bool clip) {
    const double kappa = damping * std::sqrt(1.5);
    Phase p{0.0, 1.0};
    // Far longer than any collision that ends (the undamped one lasts 3.2); a collision whose
    // overlap never returns to zero (overdamped, unclipped) rebounds at 0.
    for (int k = 0; k < 2000000; ++k) {
        const Phase next = advance(kappa, p, step);
        if (clip && next.u < 0.0) {
            const double f0 = force(kappa, p), f1 = force(kappa, next);
            if (f1 <= 0.0) {
                const double s = f0 > 0.0 ? f0 / (f0 - f1) : 0.0;
                return -(p.u + s * (next.u - p.u));
            }
        }
        if (next.x <= 0.0 && k > 0) {
            const double s = p.x / (p.x - next.x);
            return -(p.u + s * (next.u - p.u));
        }
        p = next;
    }
    return 0.0;
}

double hertz_damping_for(double restitution, bool clip) {
    if (!(restitution > 0.0 && restitution <= 1.0)) {
        throw ParameterError("restitution must lie in (0, 1], not " + format_g(restitution));
    }
    if (restitution == 1.0) return 0.0;
    double lo = 0.0, hi = 1.0;
    while (hertz_restitution(hi, clip) > restitution) {
        hi *= 2.0;
        if (hi > largest_damping) {
            throw ParameterError(
                "restitution " + format_g(restitution) +
                " is below what the Hertz law reaches with its normal force clipped at zero (" +
                format_g(hertz_restitution(largest_damping, clip), 3) +
                "): set contact.clip_normal_force = false, or a higher restitution");
        }
    }
    for (int k = 0; k < 100 && hi - lo > 1e-13 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (hertz_restitution(mid, clip) > restitution ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double liggghts_hertz_damping(double restitution) {
    const double ln_e = std::log(restitution);
    return 2.0 * std::sqrt(5.0 / 6.0) * -ln_e /
           std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
}

}  // namespace peptkit::sim
