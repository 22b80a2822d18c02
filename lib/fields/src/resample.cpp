// Overlap-volume remapping of a field set onto another grid (resample.hpp has the formulas).
#include "peptkit/fields/resample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "peptkit/core/error.hpp"

namespace peptkit::fields {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A source cell along one axis overlapping a target cell: its index, the length they share
// (mm) and that length as a fraction of the source cell.
struct Overlap {
    std::size_t source;
    double length;
    double fraction;
};

// For every target cell along axis a, the source cells it overlaps.
std::vector<std::vector<Overlap>> axis_overlaps(const Grid& source, const Grid& target, int a,
                                                bool whole) {
    std::vector<std::vector<Overlap>> out(target.shape[a]);
    if (whole) {
        out[0].push_back({0, 1.0, 1.0});
        return out;
    }
    const double s0 = source.origin[a], ds = source.spacing[a];
    const auto ns = static_cast<double>(source.shape[a]);
    for (std::size_t t = 0; t < target.shape[a]; ++t) {
        const double lo = target.origin[a] + static_cast<double>(t) * target.spacing[a];
        const double hi = lo + target.spacing[a];
        const double first = std::clamp(std::floor((lo - s0) / ds), 0.0, ns);
        const double last = std::clamp(std::ceil((hi - s0) / ds), 0.0, ns);
        for (auto s = static_cast<std::size_t>(first); s < static_cast<std::size_t>(last); ++s) {
            const double slo = s0 + static_cast<double>(s) * ds;
            const double length = std::min(hi, slo + ds) - std::max(lo, slo);
            if (length > 0.0) out[t].push_back({s, length, length / ds});
        }
    }
    return out;
}

}  // namespace

FieldSet resample(const FieldSet& src, const Grid& target, const std::array<bool, 3>& whole_axes) {
    for (int a = 0; a < 3; ++a) {
        if (whole_axes[a] && (src.grid.shape[a] != 1 || target.shape[a] != 1)) {
            throw core::ParameterError(
                "resample: an axis taken whole needs one cell in both grids");
        }
    }
    std::array<std::vector<std::vector<Overlap>>, 3> ov;
    for (int a = 0; a < 3; ++a) ov[a] = axis_overlaps(src.grid, target, a, whole_axes[a]);

    FieldSet out;
    out.grid = target;
    out.species_names = src.species_names;
    const std::size_t n = target.cells();
    const bool has_velocity = !src.velocity.empty(), has_speed = !src.speed.empty(),
               has_phi = !src.phi_small.empty();
    out.occupancy.assign(n, nan);
    if (has_velocity) out.velocity.assign(3 * n, nan);
    if (has_speed) out.speed.assign(n, nan);
    if (has_phi) out.phi_small.assign(n, nan);
    out.species_occupancy.assign(src.species_occupancy.size(), std::vector<double>(n, nan));

    std::vector<double> species(src.species_occupancy.size());
    for (std::size_t i = 0; i < target.shape[0]; ++i) {
        for (std::size_t j = 0; j < target.shape[1]; ++j) {
            for (std::size_t k = 0; k < target.shape[2]; ++k) {
                if (ov[0][i].empty() || ov[1][j].empty() || ov[2][k].empty()) continue;
                double occupancy = 0.0, speed = 0.0, speed_w = 0.0, phi = 0.0, phi_w = 0.0;
                double velocity[3] = {0.0, 0.0, 0.0}, velocity_w = 0.0;
                std::fill(species.begin(), species.end(), 0.0);
                for (const Overlap& x : ov[0][i]) {
                    for (const Overlap& y : ov[1][j]) {
                        for (const Overlap& z : ov[2][k]) {
                            const std::size_t s = src.grid.index(x.source, y.source, z.source);
                            const double fraction = x.fraction * y.fraction * z.fraction;
                            const double volume = x.length * y.length * z.length;
                            occupancy += src.occupancy[s] * fraction;
                            for (std::size_t p = 0; p < species.size(); ++p)
                                species[p] += src.species_occupancy[p][s] * fraction;
                            if (has_velocity && std::isfinite(src.velocity[3 * s]) &&
                                std::isfinite(src.velocity[3 * s + 1]) &&
                                std::isfinite(src.velocity[3 * s + 2])) {
                                for (int c = 0; c < 3; ++c)
                                    velocity[c] += src.velocity[3 * s + c] * volume;
                                velocity_w += volume;
                            }
                            if (has_speed && std::isfinite(src.speed[s])) {
                                speed += src.speed[s] * volume;
                                speed_w += volume;
                            }
                            if (has_phi && std::isfinite(src.phi_small[s])) {
                                phi += src.phi_small[s] * volume;
                                phi_w += volume;
                            }
                        }
                    }
                }
                const std::size_t t = target.index(i, j, k);
                out.occupancy[t] = occupancy;
                for (std::size_t p = 0; p < species.size(); ++p)
                    out.species_occupancy[p][t] = species[p];
                if (velocity_w > 0.0)
                    for (int c = 0; c < 3; ++c) out.velocity[3 * t + c] = velocity[c] / velocity_w;
                if (speed_w > 0.0) out.speed[t] = speed / speed_w;
                if (phi_w > 0.0) out.phi_small[t] = phi / phi_w;
            }
        }
    }
    double inside_source = 0.0, inside_target = 0.0;
    for (double o : src.occupancy)
        if (std::isfinite(o)) inside_source += o;
    for (double o : out.occupancy)
        if (std::isfinite(o)) inside_target += o;
    out.outside_fraction = src.outside_fraction + (inside_source - inside_target);
    return out;
}

}  // namespace peptkit::fields
