// The number of particles of each species: N_s = round(F V p phi_s / V_s) (species_counts.hpp).
#include "peptkit/sim/species_counts.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

double mean_sphere_volume(double diameter, double spread) {
    return std::numbers::pi / 6.0 * diameter * diameter * diameter * (1.0 + spread * spread);
}

std::vector<std::int64_t> species_counts(const Scenario& s, double drum_volume_m3) {
    const std::string where = s.source_path.empty() ? "scenario" : s.source_path;
    if (!(drum_volume_m3 > 0.0) || !std::isfinite(drum_volume_m3)) {
        throw core::ParameterError(where + ": the drum volume " + core::format_g(drum_volume_m3) +
                                   " m^3 is out of range (allowed: a finite volume above 0)");
    }
    const ParticlesSpec& p = s.particles;
    const double solid_m3 = p.fill * drum_volume_m3 * p.packing;
    std::vector<std::int64_t> counts;
    double total_solid_m3 = 0.0;
    for (std::size_t i = 0; i < p.species.size(); ++i) {
        const SpeciesSpec& sp = p.species[i];
        const std::string key = "particles.species[" + std::to_string(i) + "]";
        const double v = mean_sphere_volume(sp.diameter, sp.spread);
        const std::int64_t n =
            sp.count ? *sp.count : std::llround(solid_m3 * sp.volume_fraction / v);
        if (n < 1) {
            throw core::ParameterError(where + ": " + key + ": fill " + core::format_g(p.fill) +
                                       " of a drum of " + core::format_g(drum_volume_m3) +
                                       " m^3 gives no particle of this species (allowed: a fill, "
                                       "volume fraction and diameter that give one or more)");
        }
        if (sp.tracers > n) {
            throw core::ParameterError(
                where + ": " + key + ".tracers: " + std::to_string(sp.tracers) +
                " is more than the " + std::to_string(n) +
                " particles of this species (allowed: tracers <= particles)");
        }
        total_solid_m3 += static_cast<double>(n) * v;
        counts.push_back(n);
    }
    if (total_solid_m3 > max_packing * drum_volume_m3) {
        throw core::ParameterError(where + ": particles.species: the particles' solid volume " +
                                   core::format_g(total_solid_m3) + " m^3 is above " +
                                   core::format_g(max_packing) + " of the drum's " +
                                   core::format_g(drum_volume_m3) +
                                   " m^3 (allowed: at most the densest packing of spheres)");
    }
    return counts;
}

double nominal_fill(const Scenario& s, const std::vector<std::int64_t>& counts,
                    double drum_volume_m3) {
    const ParticlesSpec& p = s.particles;
    bool counted = false;
    double solid_m3 = 0.0;
    for (std::size_t i = 0; i < p.species.size() && i < counts.size(); ++i) {
        const SpeciesSpec& sp = p.species[i];
        counted = counted || sp.count.has_value();
        solid_m3 += static_cast<double>(counts[i]) * mean_sphere_volume(sp.diameter, sp.spread);
    }
    return counted ? solid_m3 / (p.packing * drum_volume_m3) : p.fill;
}

}  // namespace peptkit::sim
