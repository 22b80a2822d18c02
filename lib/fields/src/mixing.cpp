// Mixing indices over cells: the formulas and references are in mixing.hpp.
#include "peptkit/fields/mixing.hpp"

#include <cmath>
#include <limits>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::fields {

MixingIndices mixing_indices(const CellSums& sums, const MixingOptions& options) {
    constexpr double quiet_nan = std::numeric_limits<double>::quiet_NaN();
    const double n = options.particles_per_sample;
    if (!(n == 0.0 || (n > 1.0 && std::isfinite(n)))) {
        throw core::ParameterError(
            "the particles per sample of the Lacey index must be more than 1 (got " +
            core::format_g(n) + ")");
    }
    const Grid& g = sums.grid;
    MixingIndices m;
    m.lacey = m.intensity = m.small_fraction = m.variance = m.random_variance = quiet_nan;

    // Axial centres of mass, every species.
    for (const SpeciesSums& s : sums.species) {
        double w = 0.0, wz = 0.0;
        std::size_t c = 0;
        for (std::size_t i = 0; i < g.shape[0]; ++i) {
            for (std::size_t j = 0; j < g.shape[1]; ++j) {
                for (std::size_t k = 0; k < g.shape[2]; ++k, ++c) {
                    w += s.weight[c];
                    wz += s.weight[c] * g.centre(2, k);
                }
            }
        }
        m.axial_centre.push_back(w > 0.0 ? wz / w : quiet_nan);
    }
    if (sums.species.size() != 2) return m;

    const bool tracer = sums.kind == WeightKind::tracer_time;
    const SpeciesSums& small = sums.species[0];
    const SpeciesSums& large = sums.species[1];
    const double a_s = tracer ? sums.volume_share[0] / small.weight_total : 1.0;
    const double a_l = tracer ? sums.volume_share[1] / large.weight_total : 1.0;
    if (tracer && !(small.weight_total > 0.0 && large.weight_total > 0.0)) return m;
    const std::size_t cells = g.cells();
    auto used = [&](std::size_t c) {
        return small.samples[c] + large.samples[c] >= options.min_samples &&
               a_s * small.weight[c] + a_l * large.weight[c] > 0.0;
    };
    double sum_w = 0.0, sum_s = 0.0;
    for (std::size_t c = 0; c < cells; ++c) {
        if (!used(c)) continue;
        const double ms = a_s * small.weight[c], ml = a_l * large.weight[c];
        sum_s += ms;
        sum_w += ms + ml;
        ++m.cells_used;
    }
    if (!(sum_w > 0.0)) return m;
    const double p = sum_s / sum_w;
    double sum_d2 = 0.0;
    for (std::size_t c = 0; c < cells; ++c) {
        if (!used(c)) continue;
        const double ms = a_s * small.weight[c], ml = a_l * large.weight[c];
        const double w = ms + ml;
        const double d = ms / w - p;
        sum_d2 += w * d * d;
    }
    m.small_fraction = p;
    m.variance = sum_d2 / sum_w;
    const double s0 = p * (1.0 - p);
    if (!(s0 > 0.0)) return m;  // one species alone in the cells used
    m.intensity = m.variance / s0;
    if (n > 0.0) {
        m.random_variance = s0 / n;
        m.lacey = (s0 - m.variance) / (s0 - m.random_variance);
    }
    return m;
}

double snapshot_particles_per_cell(const CellSums& sums, std::size_t frames,
                                   double particle_volume_sum, double particles) {
    double solid = 0.0;
    std::size_t cells = 0;
    for (std::size_t c = 0; c < sums.grid.cells(); ++c) {
        double w = 0.0;
        for (const SpeciesSums& s : sums.species) w += s.weight[c];
        if (w > 0.0) {
            solid += w;
            ++cells;
        }
    }
    if (cells == 0 || !(particles > 0.0) || frames == 0) return 0.0;
    return solid / static_cast<double>(frames) / static_cast<double>(cells) /
           (particle_volume_sum / particles);
}

}  // namespace peptkit::fields
