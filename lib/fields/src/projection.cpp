// Projections and profiles of cell sums: sums along axes (projection.hpp).
#include "peptkit/fields/projection.hpp"

#include "peptkit/core/error.hpp"

namespace peptkit::fields {

std::string plane_name(Plane plane) {
    switch (plane) {
        case Plane::xy:
            return "xy";
        case Plane::zy:
            return "zy";
        case Plane::xz:
            return "xz";
    }
    return "?";
}

int summed_axis(Plane plane) {
    switch (plane) {
        case Plane::xy:
            return 2;
        case Plane::zy:
            return 0;
        case Plane::xz:
            return 1;
    }
    return 2;
}

CellSums sum_along(const CellSums& sums, const std::array<bool, 3>& along) {
    Grid g = sums.grid;
    for (int a = 0; a < 3; ++a) {
        if (!along[a]) continue;
        g.spacing[a] = static_cast<double>(g.shape[a]) * g.spacing[a];
        g.shape[a] = 1;
    }
    CellSums out(g, sums.kind, sums.species_names, sums.volume_share);
    out.has_velocity = sums.has_velocity;
    const Grid& src = sums.grid;
    for (std::size_t s = 0; s < sums.species.size(); ++s) {
        const SpeciesSums& in = sums.species[s];
        SpeciesSums& o = out.species[s];
        o.weight_total = in.weight_total;
        o.weight_outside = in.weight_outside;
        // In the source's flat order: every new cell gets its terms in increasing index order.
        std::size_t c = 0;
        for (std::size_t i = 0; i < src.shape[0]; ++i) {
            for (std::size_t j = 0; j < src.shape[1]; ++j) {
                for (std::size_t k = 0; k < src.shape[2]; ++k, ++c) {
                    const std::size_t d =
                        g.index(along[0] ? 0 : i, along[1] ? 0 : j, along[2] ? 0 : k);
                    o.weight[d] += in.weight[c];
                    o.velocity_sum[3 * d] += in.velocity_sum[3 * c];
                    o.velocity_sum[3 * d + 1] += in.velocity_sum[3 * c + 1];
                    o.velocity_sum[3 * d + 2] += in.velocity_sum[3 * c + 2];
                    o.speed_sum[d] += in.speed_sum[c];
                    o.samples[d] += in.samples[c];
                }
            }
        }
    }
    return out;
}

CellSums project(const CellSums& sums, Plane plane) {
    std::array<bool, 3> along{false, false, false};
    along[summed_axis(plane)] = true;
    return sum_along(sums, along);
}

CellSums profile(const CellSums& sums, int axis) {
    if (axis < 0 || axis > 2) {
        throw core::ParameterError("a profile is along axis 0 (x), 1 (y) or 2 (z), not " +
                                   std::to_string(axis));
    }
    std::array<bool, 3> along{true, true, true};
    along[axis] = false;
    return sum_along(sums, along);
}

}  // namespace peptkit::fields
