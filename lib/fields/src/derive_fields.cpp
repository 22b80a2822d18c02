// The fields from cell sums: the formulas are in derive_fields.hpp.
#include "peptkit/fields/derive_fields.hpp"

#include <limits>

#include "peptkit/core/error.hpp"

namespace peptkit::fields {

FieldSet derive_fields(const CellSums& sums, const DeriveOptions& options) {
    constexpr double quiet_nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = sums.grid.cells();
    const std::size_t ns = sums.species.size();
    double total = 0.0, outside = 0.0;
    for (const SpeciesSums& s : sums.species) {
        total += s.weight_total;
        outside += s.weight_outside;
    }
    if (!(total > 0.0)) {
        throw core::ParameterError(
            sums.kind == WeightKind::tracer_time
                ? "no tracer time to derive fields from (no path of two samples)"
                : "no solid volume to derive fields from (no particle)");
    }

    FieldSet f;
    f.grid = sums.grid;
    f.species_names = sums.species_names;
    f.outside_fraction = outside / total;
    f.occupancy.assign(n, 0.0);
    f.velocity.assign(3 * n, quiet_nan);
    f.speed.assign(n, quiet_nan);
    f.species_occupancy.assign(ns, std::vector<double>(n, 0.0));
    for (std::size_t s = 0; s < ns; ++s) {
        const SpeciesSums& ss = sums.species[s];
        if (!(ss.weight_total > 0.0)) continue;  // a species never seen: O_s = 0
        const double inv = 1.0 / ss.weight_total;
        for (std::size_t c = 0; c < n; ++c) f.species_occupancy[s][c] = ss.weight[c] * inv;
    }
    const double inv_total = 1.0 / total;
    for (std::size_t c = 0; c < n; ++c) {
        double w = 0.0, v0 = 0.0, v1 = 0.0, v2 = 0.0, sp = 0.0;
        std::uint64_t samples = 0;
        for (const SpeciesSums& ss : sums.species) {
            w += ss.weight[c];
            v0 += ss.velocity_sum[3 * c];
            v1 += ss.velocity_sum[3 * c + 1];
            v2 += ss.velocity_sum[3 * c + 2];
            sp += ss.speed_sum[c];
            samples += ss.samples[c];
        }
        f.occupancy[c] = w * inv_total;
        if (sums.has_velocity && w > 0.0 && samples >= options.min_samples) {
            f.velocity[3 * c] = v0 / w;
            f.velocity[3 * c + 1] = v1 / w;
            f.velocity[3 * c + 2] = v2 / w;
            f.speed[c] = sp / w;
        }
    }
    if (ns == 2) {
        f.phi_small.assign(n, quiet_nan);
        const bool tracer = sums.kind == WeightKind::tracer_time;
        const double a_s = tracer ? sums.volume_share[0] : 1.0;
        const double a_l = tracer ? sums.volume_share[1] : 1.0;
        for (std::size_t c = 0; c < n; ++c) {
            const double small =
                a_s * (tracer ? f.species_occupancy[0][c] : sums.species[0].weight[c]);
            const double large =
                a_l * (tracer ? f.species_occupancy[1][c] : sums.species[1].weight[c]);
            const double d = small + large;
            if (d > 0.0) f.phi_small[c] = small / d;
        }
    }
    return f;
}

}  // namespace peptkit::fields
