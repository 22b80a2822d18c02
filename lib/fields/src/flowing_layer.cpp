#include "peptkit/fields/flowing_layer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "peptkit/core/error.hpp"

namespace peptkit::fields {

std::optional<FlowingLayer> flowing_layer(const FieldSet& xy, double fraction) {
    if (!(fraction > 0.0 && fraction < 1.0))
        throw core::ParameterError(
            "flowing layer: the fraction of the fast speed must be in (0, 1)");
    const std::size_t n = xy.grid.cells();
    if (xy.grid.shape[2] != 1)
        throw core::ParameterError("flowing layer: needs a projection along z (one cell along z)");
    if (xy.speed.size() != n || xy.velocity.size() != 3 * n || xy.occupancy.size() != n)
        throw core::ParameterError("flowing layer: the map has no velocities");
    std::vector<double> speeds;
    for (std::size_t c = 0; c < n; ++c)
        if (std::isfinite(xy.speed[c])) speeds.push_back(xy.speed[c]);
    if (speeds.empty()) return std::nullopt;
    const std::size_t at = static_cast<std::size_t>(0.99 * static_cast<double>(speeds.size() - 1));
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(at),
                     speeds.end());
    const double threshold = fraction * speeds[at];
    double w = 0.0, vx = 0.0, vy = 0.0;
    FlowingLayer layer;
    for (std::size_t c = 0; c < n; ++c) {
        const double s = xy.speed[c];
        if (!std::isfinite(s) || s < threshold || !(xy.occupancy[c] > 0.0)) continue;
        if (!std::isfinite(xy.velocity[3 * c]) || !std::isfinite(xy.velocity[3 * c + 1])) continue;
        w += xy.occupancy[c];
        vx += xy.occupancy[c] * xy.velocity[3 * c];
        vy += xy.occupancy[c] * xy.velocity[3 * c + 1];
        ++layer.cells;
    }
    if (!(w > 0.0)) return std::nullopt;
    vx /= w;
    vy /= w;
    if (vx == 0.0 && vy == 0.0) return std::nullopt;
    layer.angle_deg = std::atan2(-vy, std::abs(vx)) * 180.0 / std::numbers::pi;
    layer.descends_towards_plus_x = vx > 0.0;
    layer.mean_speed = std::hypot(vx, vy);
    return layer;
}

}  // namespace peptkit::fields
