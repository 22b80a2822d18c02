#include "peptkit/locate/track_linking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "require_time_order.hpp"

namespace peptkit::locate {

void TrackLinkingOptions::validate() const {
    if (!(cut_distance > 0.0)) {
        throw core::ParameterError("track linking cut distance: must be positive, got " +
                                   core::format_g(cut_distance) + " mm");
    }
    if (!(max_time_interval > 0.0)) {
        throw core::ParameterError("track linking max time interval: must be positive, got " +
                                   core::format_g(max_time_interval) + " ms");
    }
    if (!(fit_time > 0.0 && std::isfinite(fit_time))) {
        throw core::ParameterError("track linking fit time: must be a positive number of ms, got " +
                                   core::format_g(fit_time));
    }
}

namespace {

// A track being followed: its locations (indices) and the straight line fitted through its
// last locations: position p + v (t - t0).
struct OpenTrack {
    std::vector<std::size_t> members;
    double t0 = 0.0, last_t = 0.0;
    double p[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, 0.0};

    double predicted(int axis, double t) const { return p[axis] + v[axis] * (t - t0); }
};

// The least-squares line through the locations of a track's last `fit_time` ms (at most 256 of
// them; position against time, through their mean position, so that one stray location moves it
// by a fraction only). Its slope is the velocity only when they span at least half of
// fit_time: the slope of a few locations close in time is noise (pass-two locations of
// consecutive windows may even coincide).
void fit_line(OpenTrack& k, const core::LocationBlock& l, double fit_time) {
    const std::size_t size = k.members.size();
    const std::size_t* all = k.members.data();
    k.last_t = l.t[all[size - 1]];
    std::size_t n = 1;
    while (n < size && n < 256 && l.t[all[size - 1 - n]] >= k.last_t - fit_time) ++n;
    const std::size_t* m = all + (size - n);
    double mt = 0.0;
    for (std::size_t i = 0; i < n; ++i) mt += l.t[m[i]];
    mt /= static_cast<double>(n);
    k.t0 = mt;
    const bool moving = k.last_t - l.t[m[0]] >= 0.5 * fit_time;
    const std::vector<double>* c[3] = {&l.x, &l.y, &l.z};
    double stt = 0.0;
    for (std::size_t i = 0; i < n; ++i) stt += (l.t[m[i]] - mt) * (l.t[m[i]] - mt);
    for (int a = 0; a < 3; ++a) {
        double mp = 0.0, stp = 0.0;
        for (std::size_t i = 0; i < n; ++i) mp += (*c[a])[m[i]];
        mp /= static_cast<double>(n);
        for (std::size_t i = 0; i < n; ++i) stp += (l.t[m[i]] - mt) * ((*c[a])[m[i]] - mp);
        k.p[a] = mp;
        k.v[a] = moving && stt > 0.0 ? stp / stt : 0.0;
    }
}

}  // namespace

SegregateSummary link_tracks(core::LocationBlock& l, std::span<const std::size_t> frame_starts,
                             const TrackLinkingOptions& o) {
    o.validate();
    const std::size_t n = l.size();
    std::vector<std::size_t> own;
    if (frame_starts.empty()) {
        require_time_order(l, "track linking");
        own.resize(n);
        for (std::size_t i = 0; i < n; ++i) own[i] = i;
        frame_starts = own;
    }
    std::vector<OpenTrack> tracks;
    std::vector<std::size_t> open;  // indices into tracks still followed
    std::vector<std::size_t> track_of(n);
    const double cut2 = o.cut_distance * o.cut_distance;
    struct Pair {
        double d2;
        std::size_t location, track;
    };
    std::vector<Pair> pairs;
    std::vector<char> track_taken;
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    for (std::size_t f = 0; f < frame_starts.size(); ++f) {
        const std::size_t b = frame_starts[f];
        const std::size_t e = f + 1 < frame_starts.size() ? frame_starts[f + 1] : n;
        if (b >= e) continue;
        // Tracks not seen for too long end.
        std::erase_if(
            open, [&](std::size_t k) { return l.t[b] - tracks[k].last_t > o.max_time_interval; });
        pairs.clear();
        for (std::size_t i = b; i < e; ++i) {
            for (std::size_t k : open) {
                const OpenTrack& tr = tracks[k];
                const double dx = l.x[i] - tr.predicted(0, l.t[i]);
                const double dy = l.y[i] - tr.predicted(1, l.t[i]);
                const double dz = l.z[i] - tr.predicted(2, l.t[i]);
                const double d2 = dx * dx + dy * dy + dz * dz;
                if (d2 < cut2) pairs.push_back({d2, i, k});
            }
        }
        // Nearest first; equal distances: the earlier location, then the older track.
        std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
            if (p.d2 != q.d2) return p.d2 < q.d2;
            if (p.location != q.location) return p.location < q.location;
            return p.track < q.track;
        });
        std::vector<std::size_t> chosen(e - b, none);
        track_taken.assign(tracks.size(), 0);
        for (const Pair& p : pairs) {
            if (chosen[p.location - b] != none || track_taken[p.track]) continue;
            chosen[p.location - b] = p.track;
            track_taken[p.track] = 1;
        }
        for (std::size_t i = b; i < e; ++i) {
            std::size_t k = chosen[i - b];
            if (k == none) {
                k = tracks.size();
                tracks.emplace_back();
                open.push_back(k);
            }
            track_of[i] = k;
        }
        for (std::size_t i = b; i < e; ++i) {
            OpenTrack& tr = tracks[track_of[i]];
            tr.members.push_back(i);
            fit_line(tr, l, o.fit_time);
        }
    }
    // Labels: tracks are numbered in the order of their first location already.
    SegregateSummary sum;
    std::vector<std::int32_t> label(tracks.size(), -1);
    for (std::size_t k = 0; k < tracks.size(); ++k) {
        if (tracks[k].members.size() >= o.min_trajectory_size) {
            label[k] = static_cast<std::int32_t>(sum.tracks++);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        l.label[i] = label[track_of[i]];
        if (l.label[i] < 0) ++sum.unlabelled;
    }
    return sum;
}

}  // namespace peptkit::locate
