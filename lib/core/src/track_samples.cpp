#include "peptkit/core/track.hpp"

#include <algorithm>
#include <limits>

namespace peptkit::core {

void TrackSamples::clear() {
    t.clear();
    x.clear();
    y.clear();
    z.clear();
}

void TrackSamples::push_back(double t_, double x_, double y_, double z_) {
    t.push_back(t_);
    x.push_back(x_);
    y.push_back(y_);
    z.push_back(z_);
}

void TrackSamples::erase_front(std::size_t n) {
    n = std::min(n, size());
    auto cut = [](std::vector<double>& v, std::size_t k) {
        v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k));
    };
    cut(t, n);
    cut(x, n * tracers);
    cut(y, n * tracers);
    cut(z, n * tracers);
}

void track_position_at(const TrackSamples& track, std::size_t k, double t, std::size_t& hint,
                       double& x, double& y, double& z) {
    const std::size_t n = track.size();
    const std::size_t p = track.tracers;
    if (n == 0) {
        x = y = z = std::numeric_limits<double>::quiet_NaN();
        return;
    }
    if (n == 1 || t <= track.t[0]) {
        x = track.x[k];
        y = track.y[k];
        z = track.z[k];
        return;
    }
    if (t >= track.t[n - 1]) {
        const std::size_t j = (n - 1) * p + k;
        x = track.x[j];
        y = track.y[j];
        z = track.z[j];
        return;
    }
    // The last sample at or before t: walk on from the hint, or search.
    std::size_t i = 0;
    bool found = false;
    if (hint < n - 1 && track.t[hint] <= t) {
        i = hint;
        for (int steps = 0; steps < 16 && track.t[i + 1] <= t; ++steps) ++i;
        found = track.t[i + 1] > t;
    }
    if (!found) {
        auto it = std::upper_bound(track.t.begin(), track.t.end(), t);
        i = static_cast<std::size_t>(it - track.t.begin()) - 1;
    }
    hint = i;
    const double t0 = track.t[i], t1 = track.t[i + 1];
    const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    const std::size_t a = i * p + k, b = (i + 1) * p + k;
    x = track.x[a] + w * (track.x[b] - track.x[a]);
    y = track.y[a] + w * (track.y[b] - track.y[a]);
    z = track.z[a] + w * (track.z[b] - track.z[a]);
}

}  // namespace peptkit::core
