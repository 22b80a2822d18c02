// Cell sums (cell_sums.hpp): allocation and addition. The sums of several runs (or frames, or
// chunks of a file) over one grid add cell by cell; the fields are derived from the totals.
#include "peptkit/fields/cell_sums.hpp"

#include <string>
#include <utility>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::fields {

CellSums::CellSums(Grid grid_, WeightKind kind_, std::vector<std::string> names,
                   std::vector<double> shares)
    : grid(grid_), kind(kind_), species_names(std::move(names)), volume_share(std::move(shares)) {
    if (species_names.empty()) throw core::ParameterError("cell sums need at least one species");
    if (volume_share.empty()) {
        // Equal shares by default (phi_S depends only on their ratio).
        volume_share.assign(species_names.size(), 1.0 / static_cast<double>(species_names.size()));
    }
    if (volume_share.size() != species_names.size()) {
        throw core::ParameterError("cell sums: " + std::to_string(volume_share.size()) +
                                   " volume shares for " + std::to_string(species_names.size()) +
                                   " species");
    }
    for (std::size_t s = 0; s < volume_share.size(); ++s) {
        const double w = volume_share[s];
        if (!(w > 0.0 && w <= 1e300)) {
            throw core::ParameterError("the volume share of species \"" + species_names[s] +
                                       "\" must be a positive number (got " + core::format_g(w) +
                                       ")");
        }
    }
    for (int a = 0; a < 3; ++a) {
        if (grid.shape[a] == 0 || !(grid.spacing[a] > 0.0)) {
            throw core::ParameterError(
                "cell sums: the grid has no cells or a spacing <= 0 on an axis");
        }
    }
    species.resize(species_names.size());
    for (SpeciesSums& s : species) zero(s);
}

void CellSums::zero(SpeciesSums& s) const {
    const std::size_t n = grid.cells();
    s.weight.assign(n, 0.0);
    s.velocity_sum.assign(3 * n, 0.0);
    s.speed_sum.assign(n, 0.0);
    s.samples.assign(n, 0);
}

void CellSums::add_species(std::string name, double share) {
    if (!(share > 0.0 && share <= 1e300)) {
        throw core::ParameterError("the volume share of species \"" + name +
                                   "\" must be a positive number (got " + core::format_g(share) +
                                   ")");
    }
    species_names.push_back(std::move(name));
    volume_share.push_back(share);
    zero(species.emplace_back());
}

void CellSums::add(const CellSums& other) {
    if (!(other.grid == grid))
        throw core::ParameterError("cell sums over different grids cannot be added");
    if (other.kind != kind) {
        throw core::ParameterError("cell sums of tracer time and of solid volume cannot be added");
    }
    if (other.species_names != species_names || other.volume_share != volume_share) {
        throw core::ParameterError("cell sums of different species cannot be added");
    }
    for (std::size_t s = 0; s < species.size(); ++s) {
        SpeciesSums& a = species[s];
        const SpeciesSums& b = other.species[s];
        for (std::size_t c = 0; c < a.weight.size(); ++c) a.weight[c] += b.weight[c];
        for (std::size_t c = 0; c < a.velocity_sum.size(); ++c)
            a.velocity_sum[c] += b.velocity_sum[c];
        for (std::size_t c = 0; c < a.speed_sum.size(); ++c) a.speed_sum[c] += b.speed_sum[c];
        for (std::size_t c = 0; c < a.samples.size(); ++c) a.samples[c] += b.samples[c];
        a.weight_outside += b.weight_outside;
        a.weight_total += b.weight_total;
    }
    has_velocity = has_velocity && other.has_velocity;
}

}  // namespace peptkit::fields
