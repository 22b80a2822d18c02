#include "peptkit/locate/pept_ml.hpp"

#include <algorithm>
#include <cmath>

#include "cluster_centroids.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/locate/sample_driver.hpp"

namespace peptkit::locate {

HdbscanOptions ClusterPassOptions::for_points(std::size_t n, std::size_t max_tracers) const {
    HdbscanOptions h;
    if (min_cluster_size) {
        h.min_cluster_size = *min_cluster_size;
    } else {
        const double share = std::floor(true_fraction * static_cast<double>(n) /
                                        static_cast<double>(std::max<std::size_t>(1, max_tracers)));
        h.min_cluster_size = std::max<std::size_t>(2, static_cast<std::size_t>(share));
    }
    h.min_samples = min_samples ? *min_samples : h.min_cluster_size;
    h.allow_single_cluster = single == SingleCluster::always;
    return h;
}

void ClusterPassOptions::validate(const char* pass) const {
    const std::string p(pass);
    if (!(true_fraction > 0.0 && true_fraction <= 1.0)) {
        throw core::ParameterError(p + " true fraction: must be in (0, 1], got " +
                                   core::format_g(true_fraction));
    }
    if (min_cluster_size && *min_cluster_size < 2) {
        throw core::ParameterError(p + " min cluster size: must be at least 2, got " +
                                   std::to_string(*min_cluster_size));
    }
    if (min_samples && *min_samples < 1) {
        throw core::ParameterError(p + " min samples: must be at least 1");
    }
}

PeptMlOptions PeptMlOptions::resolved() const {
    PeptMlOptions r = *this;
    const std::size_t mt = std::max<std::size_t>(1, max_tracers);
    if (r.sample_size == 0) {
        r.sample_size = 200 * mt;
        if (r.overlap == 0) r.overlap = 150 * mt;
    }
    if (r.second.window == 0) {
        r.second.window = 30 * mt;
        if (r.second.overlap == 0) r.second.overlap = r.second.window - 1;
    }
    if (r.segregate.window == 0) r.segregate.window = 20 * mt;
    return r;
}

void PeptMlOptions::validate() const {
    if (max_tracers < 1) throw core::ParameterError("max tracers: must be at least 1");
    if (sample_size < 2) {
        throw core::ParameterError("sample size: must be at least 2 LORs, got " +
                                   std::to_string(sample_size));
    }
    if (sample_size > max_sample_size) {
        throw core::ParameterError(
            "sample size: at most " + std::to_string(max_sample_size) + " LORs, got " +
            std::to_string(sample_size) +
            " (a sample's cutpoints and their clustering grow faster than its "
            "square)");
    }
    if (overlap >= sample_size) {
        throw core::ParameterError("overlap: must be smaller than the sample size (" +
                                   std::to_string(sample_size) + "), got " +
                                   std::to_string(overlap));
    }
    cutpoints.validate();
    first.validate("first pass");
    if (second.enabled) {
        if (second.window < 2) {
            throw core::ParameterError("second pass window: must be at least 2 locations, got " +
                                       std::to_string(second.window));
        }
        if (second.overlap >= second.window) {
            throw core::ParameterError("second pass overlap: must be smaller than its window (" +
                                       std::to_string(second.window) + "), got " +
                                       std::to_string(second.overlap));
        }
        second.cluster.validate("second pass");
    }
    if (separation == Separation::segregate) segregate.validate();
    if (separation == Separation::velocity) linking.validate();
}

std::vector<std::size_t> frame_starts(const core::LocationBlock& l) {
    std::vector<std::size_t> f;
    for (std::size_t i = 0; i < l.size(); ++i) {
        if (l.label[i] == 0) f.push_back(i);
    }
    return f;
}

SegregateSummary separate_tracks(core::LocationBlock& l, const PeptMlOptions& o) {
    SegregateSummary sum;
    switch (o.separation) {
        case Separation::none:
            sort_by_time(l);
            break;
        case Separation::velocity: {
            const auto frames = frame_starts(l);
            sum = link_tracks(l, frames, o.linking);
            sort_by_time(l);
            break;
        }
        case Separation::segregate:
            sort_by_time(l);
            sum = segregate(l, o.segregate);
            break;
    }
    return sum;
}

struct PeptMlWorkspace::Scratch {
    CutpointWorkspace cutpoints;
    CutpointBlock points;
    HdbscanWorkspace clustering;
    HdbscanResult result;
};

PeptMlWorkspace::PeptMlWorkspace() : scratch_(std::make_unique<Scratch>()) {}
PeptMlWorkspace::~PeptMlWorkspace() = default;
PeptMlWorkspace::PeptMlWorkspace(PeptMlWorkspace&&) noexcept = default;
PeptMlWorkspace& PeptMlWorkspace::operator=(PeptMlWorkspace&&) noexcept = default;

namespace {

// Clusters (x, y, z) with a pass's options; again with a single cluster allowed when the first
// try finds none and the pass says so.
void cluster_pass(HdbscanWorkspace& ws, std::span<const double> x, std::span<const double> y,
                  std::span<const double> z, const ClusterPassOptions& pass,
                  std::size_t max_tracers, const std::atomic<bool>* stop, HdbscanResult& out) {
    HdbscanOptions h = pass.for_points(x.size(), max_tracers);
    h.stop = stop;
    ws.cluster(x, y, z, h, out);
    if (out.clusters == 0 && pass.single == SingleCluster::when_none) {
        h.allow_single_cluster = true;
        ws.cluster(x, y, z, h, out);
    }
}

}  // namespace

std::size_t PeptMlWorkspace::locate(const core::LorView& sample, const PeptMlOptions& o,
                                    core::LocationBlock& out) {
    Scratch& s = *scratch_;
    CutpointOptions cutpoints = o.cutpoints;
    cutpoints.stop = o.stop;
    s.cutpoints.find(sample, cutpoints, s.points);
    const std::size_t n = s.points.size();
    if (n < 2) return n;
    cluster_pass(s.clustering, s.points.x, s.points.y, s.points.z, o.first, o.max_tracers, o.stop,
                 s.result);
    auto c = cluster_centroids(s.points.t, s.points.x, s.points.y, s.points.z, {}, s.result.labels,
                               s.result.probabilities, s.result.clusters);
    keep_largest(c, o.max_tracers);
    for (std::size_t k = 0; k < c.size(); ++k) {
        out.push_back(c[k].t, c[k].x, c[k].y, c[k].z, c[k].spread, static_cast<std::int32_t>(k),
                      static_cast<std::int32_t>(c[k].size));
    }
    return n;
}

static_assert(SampleStage<PeptMlFirstPass>);
static_assert(SampleStage<PeptMlSecondPass>);

void PeptMlSecondPass::run(Workspace& ws, const LocationWindow& w,
                           std::vector<core::Location>& found) const {
    const PeptMlOptions& o = *resolved;
    auto span = [&](const double* v) { return std::span<const double>(v, w.size); };
    cluster_pass(ws.clustering, span(w.x), span(w.y), span(w.z), o.second.cluster, o.max_tracers,
                 o.stop, ws.result);
    auto c = cluster_centroids(span(w.t), span(w.x), span(w.y), span(w.z), span(w.error),
                               ws.result.labels, ws.result.probabilities, ws.result.clusters);
    keep_largest(c, o.max_tracers);
    found.reserve(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
        const ClusterCentroid& g = c[k];
        found.push_back({g.t, g.x, g.y, g.z, g.mean_error, 0, static_cast<std::int32_t>(k),
                         static_cast<std::int32_t>(g.size)});
    }
}

std::size_t pept_ml_first_pass(const core::LorView& lors, const PeptMlOptions& o,
                               core::LocationBlock& out) {
    return run_samples(PeptMlFirstPass{&o}, lors, out);
}

core::LocationBlock pept_ml_second_pass(const core::LocationBlock& first, const PeptMlOptions& o) {
    core::LocationBlock out;
    run_samples(PeptMlSecondPass{&o}, LocationWindow::of(first), out);
    return out;
}

}  // namespace peptkit::locate
