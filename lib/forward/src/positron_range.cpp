#include "peptkit/forward/positron_range.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/forward/isotope.hpp"

namespace peptkit::forward {

namespace {

constexpr double electron_rest_mev = 0.51099895;    // m_e c^2 (CODATA 2018)
constexpr double fine_structure = 7.2973525693e-3;  // alpha (CODATA 2018)
constexpr int cumulative_steps = 4096;              // of the sampler's inverse distribution
constexpr int quadrature_steps = 20000;             // of mean_energy()

void require_positive(double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
        throw core::ParameterError(std::string("positron range: ") + what + " must be > 0, got " +
                                   core::format_g(v));
    }
}

// The midpoint rule over (0, E_max) of g(T) times the spectrum, divided by the spectrum's
// integral.
template <class G>
double spectrum_mean(const PositronRange& r, G g) {
    const double de = r.e_max_mev / quadrature_steps;
    double sum = 0.0, weighted = 0.0;
    for (int i = 0; i < quadrature_steps; ++i) {
        const double e = (i + 0.5) * de;
        const double n = r.spectrum(e);
        sum += n;
        weighted += n * g(e);
    }
    return weighted / sum;
}

}  // namespace

void PositronRange::use_isotope(const Isotope& isotope) {
    e_max_mev = isotope.e_max_mev;
    daughter_z = isotope.daughter_z;
}

double PositronRange::b1() const {
    return 4.569 * a_eff / std::pow(z_eff, 1.209);
}

double PositronRange::b2() const {
    return 1.0 / (2.873 - 0.02309 * z_eff);
}

void PositronRange::validate() const {
    require_positive(e_max_mev, "E_max (MeV)");
    require_positive(z_eff, "Z");
    require_positive(a_eff, "A");
    require_positive(density, "density (g/cm^3)");
    if (!(2.873 - 0.02309 * z_eff > 0.0)) {
        throw core::ParameterError("positron range: Z must be below 124 for the Palmer fit");
    }
    if (daughter_z < 0 || daughter_z > 120) {
        throw core::ParameterError(
            "positron range: the daughter's atomic number must be 0-120, got " +
            std::to_string(daughter_z));
    }
}

double PositronRange::extrapolated_range(double e_mev) const {
    if (!(e_mev > 0.0)) return 0.0;
    return b1() * e_mev * e_mev / ((b2() + e_mev) * density);
}

double PositronRange::spectrum(double e_mev) const {
    if (!(e_mev > 0.0) || !(e_mev < e_max_mev)) return 0.0;
    const double w = 1.0 + e_mev / electron_rest_mev;
    const double w0 = 1.0 + e_max_mev / electron_rest_mev;
    const double p = std::sqrt(w * w - 1.0);
    // Fermi function of a positron: x = -2 pi alpha Z' W / p <= 0, F = x / (1 - exp(-x)), which
    // tends to 1 as x -> 0 and to 0 as x -> -inf.
    const double x = -2.0 * M_PI * fine_structure * daughter_z * w / p;
    const double fermi = x > -1e-9 ? 1.0 : x / -std::expm1(-x);
    return p * w * (w0 - w) * (w0 - w) * fermi;
}

double PositronRange::mean_energy() const {
    return spectrum_mean(*this, [](double e) { return e; });
}

double PositronRange::mean_extrapolated_range() const {
    return spectrum_mean(*this, [this](double e) { return extrapolated_range(e); });
}

PositronRange::Sampler PositronRange::sampler() const {
    Sampler s;
    s.b1 = b1();
    s.b2 = b2();
    s.inv_density = 1.0 / density;
    // The cumulative distribution at the edges of equal energy bins (midpoint rule per bin,
    // linear within it), then its inverse at Phi(z0) for each node z0.
    const double de = e_max_mev / cumulative_steps;
    std::vector<double> c(cumulative_steps + 1, 0.0);
    for (int i = 0; i < cumulative_steps; ++i) c[i + 1] = c[i] + spectrum((i + 0.5) * de);
    const double total = c.back();
    for (double& v : c) v /= total;
    for (int k = 0; k <= Sampler::steps; ++k) {
        const double z = -Sampler::z_span + 2.0 * Sampler::z_span * k / Sampler::steps;
        const double u = 0.5 * std::erfc(-z / std::sqrt(2.0));
        // The bin holding u: c[i] <= u < c[i + 1] (bins of zero probability are skipped).
        const auto it = std::upper_bound(c.begin(), c.end(), u);
        const int i = std::clamp(static_cast<int>(it - c.begin()) - 1, 0, cumulative_steps - 1);
        const double width = c[i + 1] - c[i];
        const double f = width > 0.0 ? std::clamp((u - c[i]) / width, 0.0, 1.0) : 0.0;
        s.energy[k] = (i + f) * de;
    }
    return s;
}

}  // namespace peptkit::forward
