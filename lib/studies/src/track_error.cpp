#include "peptkit/studies/track_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"

namespace peptkit::studies {

TrackError track_error(const core::LocationBlock& locations, const core::TrackSamples& track,
                       std::size_t k) {
    TrackError e;
    if (k >= track.tracers)
        throw core::ParameterError("track_error: no tracer " + std::to_string(k));
    std::vector<double> d;
    d.reserve(locations.size());
    double sum2 = 0.0, sum = 0.0;
    std::size_t hint = 0;
    for (std::size_t i = 0; i < locations.size(); ++i) {
        const core::Location l = locations.at(i);
        const bool finite = std::isfinite(l.x) && std::isfinite(l.y) && std::isfinite(l.z);
        if (track.empty() || !finite || l.t < track.t.front() || l.t > track.t.back()) {
            ++e.skipped;
            continue;
        }
        double x = 0.0, y = 0.0, z = 0.0;
        core::track_position_at(track, k, l.t, hint, x, y, z);
        const double dx = l.x - x, dy = l.y - y, dz = l.z - z;
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        d.push_back(r);
        sum += r;
        sum2 += r * r;
        e.bias[0] += dx;
        e.bias[1] += dy;
        e.bias[2] += dz;
        e.rms_axis[0] += dx * dx;
        e.rms_axis[1] += dy * dy;
        e.rms_axis[2] += dz * dz;
    }
    e.compared = d.size();
    if (d.empty()) return e;
    const double n = static_cast<double>(d.size());
    e.rms = std::sqrt(sum2 / n);
    e.mean = sum / n;
    for (double& b : e.bias) b /= n;
    for (double& r : e.rms_axis) r = std::sqrt(r / n);
    std::sort(d.begin(), d.end());
    auto quantile = [&](double q) {
        const double pos = q * (n - 1.0);
        const std::size_t i = static_cast<std::size_t>(pos);
        const double w = pos - static_cast<double>(i);
        return i + 1 < d.size() ? d[i] * (1.0 - w) + d[i + 1] * w : d[i];
    };
    e.median = quantile(0.5);
    e.p95 = quantile(0.95);
    e.max = d.back();
    return e;
}

}  // namespace peptkit::studies
