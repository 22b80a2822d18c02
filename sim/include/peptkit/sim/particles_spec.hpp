// The beads of a scenario, as plain data: the bed's fill and packing, the glass's density and
// the species (scenario keys [particles] and [[particles.species]], docs/scenarios.md). SI
// units: m, kg/m^3.
//
// Species s has diameters uniform in d (1 +- spread); without a count it takes the share phi_s
// (volume_fraction) of the bed's solid volume F V p, so N_s = round(F V p phi_s / V_s) with
// V_s = pi/6 d^3 (1 + spread^2) (species_counts.hpp). The largest bead of a species has the
// diameter d (1 + spread), which the drum's sections must hold.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace peptkit::sim {

// The largest particles.packing: about the densest packing of equal spheres, pi / (3 sqrt 2)
// (Kepler's conjecture, proved by T. C. Hales, Ann. Math. 162, 1065, 2005).
inline constexpr double max_packing = 0.74;

struct SpeciesSpec {
    std::string name;
    double diameter = 0.0;         // m
    double spread = 0.0;           // relative half-width of a uniform spread of diameters
    double volume_fraction = 1.0;  // share of the solid volume
    int tracers = 0;
    std::optional<std::int64_t> count;  // exact number, instead of fill and volume_fraction

    bool operator==(const SpeciesSpec&) const = default;
};

struct ParticlesSpec {
    double fill = 0.5;
    double packing = 0.6;
    double density = 2500.0;  // kg/m^3
    std::vector<SpeciesSpec> species;

    bool operator==(const ParticlesSpec&) const = default;
};

}  // namespace peptkit::sim
