// The score of labelled locations against several tracers (multi_track_score.hpp): one pass
// finds each location's nearest tracer (labels matched by majority, switches counted), a
// second measures each location against the tracer its label is matched to.
#include "peptkit/studies/multi_track_score.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::studies {

void MultiTrackScoreOptions::validate() const {
    if (!(between_mm > 0.0) || !std::isfinite(between_mm)) {
        throw core::ParameterError("score: the distance 'between tracers' must be > 0 mm, got " +
                                   core::format_g(between_mm));
    }
    if (!(bin_ms > 0.0) || !std::isfinite(bin_ms)) {
        throw core::ParameterError("score: the coverage bin must be > 0 ms, got " +
                                   core::format_g(bin_ms));
    }
}

namespace {

// Tracer positions at increasing times (one interpolation hint per tracer).
class TracerPositions {
  public:
    explicit TracerPositions(const core::TrackSamples& track)
        : track_(track), hints_(track.tracers, 0) {}
    void at(std::size_t k, double t, double& x, double& y, double& z) {
        core::track_position_at(track_, k, t, hints_[k], x, y, z);
    }

  private:
    const core::TrackSamples& track_;
    std::vector<std::size_t> hints_;
};

struct Nearest {
    std::size_t k = 0;
    double d = 0.0;
};

}  // namespace

MultiTrackScore multi_track_score(const core::LocationBlock& locations,
                                  const core::TrackSamples& track,
                                  const MultiTrackScoreOptions& options) {
    options.validate();
    const std::size_t P = track.tracers;
    if (P == 0) throw core::ParameterError("score: the track has no tracers");
    MultiTrackScore s;
    s.tracers.resize(P);
    const std::size_t n = locations.size();

    // Pass 1: the locations within the span, their nearest tracer, the labels' votes.
    std::vector<std::uint8_t> compared(n, 0);
    std::vector<Nearest> nearest(n);
    std::vector<std::int32_t> label(n, -1);
    std::map<std::int32_t, std::vector<std::size_t>> votes;
    {
        TracerPositions pos(track);
        for (std::size_t i = 0; i < n; ++i) {
            const double t = locations.t[i], x = locations.x[i], y = locations.y[i],
                         z = locations.z[i];
            const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
            if (track.empty() || !finite || !(t >= track.t.front()) || !(t <= track.t.back())) {
                ++s.skipped;
                continue;
            }
            compared[i] = 1;
            ++s.compared;
            Nearest best{0, std::numeric_limits<double>::infinity()};
            for (std::size_t k = 0; k < P; ++k) {
                double px = 0, py = 0, pz = 0;
                pos.at(k, t, px, py, pz);
                const double d =
                    std::sqrt((x - px) * (x - px) + (y - py) * (y - py) + (z - pz) * (z - pz));
                if (d < best.d) best = {k, d};
            }
            nearest[i] = best;
            label[i] = options.labels_from_nearest ? static_cast<std::int32_t>(best.k)
                                                   : locations.label[i];
            if (best.d > options.between_mm) ++s.between;
            if (label[i] < 0) {
                ++s.noise;
                continue;
            }
            auto& v = votes[label[i]];
            if (v.empty()) v.assign(P, 0);
            ++v[best.k];
        }
    }

    // Each label to the tracer most of its locations are nearest to.
    std::map<std::int32_t, std::size_t> tracer_of;
    for (const auto& [l, v] : votes) {
        const std::size_t k =
            static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
        tracer_of[l] = k;
        s.tracers[k].labels.push_back(l);
    }
    s.labels = tracer_of.size();

    // Pass 2: errors against the matched tracer, coverage, switches.
    const double t0 = track.empty() ? 0.0 : track.t.front();
    const double span = track.empty() ? 0.0 : track.t.back() - t0;
    const auto bins =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(span / options.bin_ms)));
    std::vector<std::vector<std::uint8_t>> covered(P, std::vector<std::uint8_t>(bins, 0));
    std::vector<std::int32_t> last_label(P, -1);  // of the locations following tracer k
    std::vector<double> sum2(P, 0.0);
    std::vector<std::array<double, 3>> sum2_axis(P, {0.0, 0.0, 0.0});
    double sum2_all = 0.0;
    std::size_t matched_all = 0;
    TracerPositions pos(track);
    for (std::size_t i = 0; i < n; ++i) {
        if (!compared[i]) continue;
        const double t = locations.t[i];
        const std::int32_t l = label[i];
        // Switches: along the tracer this location follows.
        const Nearest& near = nearest[i];
        if (l >= 0 && near.d <= options.between_mm) {
            std::int32_t& last = last_label[near.k];
            if (last >= 0 && last != l) ++s.tracers[near.k].switches;
            last = l;
        }
        if (l < 0) continue;
        const std::size_t k = tracer_of.at(l);
        TracerScore& ts = s.tracers[k];
        double px = 0, py = 0, pz = 0;
        pos.at(k, t, px, py, pz);
        const double d[3] = {locations.x[i] - px, locations.y[i] - py, locations.z[i] - pz};
        const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        ++ts.locations;
        sum2[k] += r2;
        for (int a = 0; a < 3; ++a) sum2_axis[k][a] += d[a] * d[a];
        sum2_all += r2;
        ++matched_all;
        if (near.d > options.between_mm) ++ts.between;
        if (std::sqrt(r2) <= options.between_mm) {
            const auto b = std::min(bins - 1, static_cast<std::size_t>((t - t0) / options.bin_ms));
            covered[k][b] = 1;
        }
    }
    for (std::size_t k = 0; k < P; ++k) {
        TracerScore& ts = s.tracers[k];
        s.switches += ts.switches;
        ts.coverage = static_cast<double>(std::count(covered[k].begin(), covered[k].end(), 1)) /
                      static_cast<double>(bins);
        if (ts.locations == 0) continue;
        const double m = static_cast<double>(ts.locations);
        ts.rms = std::sqrt(sum2[k] / m);
        for (int a = 0; a < 3; ++a) ts.rms_axis[a] = std::sqrt(sum2_axis[k][a] / m);
    }
    if (matched_all > 0) s.rms = std::sqrt(sum2_all / static_cast<double>(matched_all));
    return s;
}

}  // namespace peptkit::studies
