// The Hertz normal part's moduli and damping (hertz_normal.hpp).
#include "peptkit/sim/hertz_normal.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

void check_material(double youngs, double poisson, const std::string& whose) {
    if (!(youngs > 0.0) || !std::isfinite(youngs)) {
        throw core::ParameterError(whose + "Young's modulus must be positive, not " +
                                   core::format_g(youngs) + " Pa");
    }
    if (!(poisson > -1.0 && poisson <= 0.5)) {
        throw core::ParameterError(whose + "Poisson's ratio must lie in (-1, 0.5], not " +
                                   core::format_g(poisson));
    }
}

}  // namespace

HertzNormal::Pair HertzNormal::make(const ResolvedPair& r) {
    check_material(r.youngs_modulus_a, r.poisson_ratio_a, "");
    check_material(r.youngs_modulus_b, r.poisson_ratio_b, r.wall ? "the wall's " : "");
    const double ea = r.youngs_modulus_a, na = r.poisson_ratio_a;
    const double eb = r.youngs_modulus_b, nb = r.poisson_ratio_b;
    const double ga = ea / (2.0 * (1.0 + na)), gb = eb / (2.0 * (1.0 + nb));
    Pair p;
    p.effective_modulus = 1.0 / ((1.0 - na * na) / ea + (1.0 - nb * nb) / eb);
    p.shear_modulus = 1.0 / ((2.0 - na) / ga + (2.0 - nb) / gb);
    if (!(r.restitution > 0.0 && r.restitution <= 1.0)) {
        throw core::ParameterError("restitution must lie in (0, 1], not " +
                                   core::format_g(r.restitution));
    }
    const double ln_e = std::log(r.restitution);
    p.damping = 2.0 * std::sqrt(5.0 / 6.0) * -ln_e /
                std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
    return p;
}

double HertzNormal::duration(const Pair& p, double m, double R, double v) {
    // 2 integral_0^1 dx / sqrt(1 - x^(5/2)) = 4/5 Gamma(2/5) Gamma(1/2) / Gamma(9/10).
    static const double factor = 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    return factor * max_overlap(p, m, R, v) / v;
}

}  // namespace peptkit::sim
