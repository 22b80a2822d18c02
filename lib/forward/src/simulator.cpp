#include "peptkit/forward/simulator.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/version.hpp"

namespace peptkit::forward {

void SimulationOptions::validate() const {
    if (!(activity_mbq > 0.0) || !std::isfinite(activity_mbq)) {
        throw core::ParameterError("activity must be > 0 MBq, got " +
                                   core::format_g(activity_mbq, 10));
    }
    if (!(chunk_ms > 0.0) || !std::isfinite(chunk_ms)) {
        throw core::ParameterError("chunk length must be > 0 ms, got " +
                                   core::format_g(chunk_ms, 10));
    }
    if (duration_ms && !(*duration_ms > 0.0)) {
        throw core::ParameterError("duration must be > 0, got " + core::format_g(*duration_ms, 10) +
                                   " ms");
    }
    // The bound a track's span has without a duration: a duration of 1e300 s would be simulated
    // until the disk fills.
    if (duration_ms && !(*duration_ms <= max_span_ms)) {
        throw core::ParameterError("duration must be at most " +
                                   core::format_g(max_span_ms / 3.6e6) + " h (" +
                                   core::format_g(max_span_ms / 1e3, 10) + " s), got " +
                                   core::format_g(*duration_ms / 1e3, 10) + " s");
    }
    if (read_samples == 0) throw core::ParameterError("read_samples must be > 0");
    for (std::size_t k = 0; k < tracer_activity_mbq.size(); ++k) {
        const double a = tracer_activity_mbq[k];
        if (!(a > 0.0) || !std::isfinite(a)) {
            throw core::ParameterError("activity of tracer " + std::to_string(k) +
                                       " must be > 0 MBq, got " + core::format_g(a, 10));
        }
    }
}

double SimulationOptions::total_activity_mbq(std::size_t tracers) const {
    const auto& a = tracer_activity_mbq;
    if (a.empty()) return activity_mbq * static_cast<double>(tracers);
    if (std::all_of(a.begin(), a.end(), [&](double v) { return v == a.front(); })) {
        return a.front() * static_cast<double>(a.size());
    }
    double total = 0.0;
    for (double v : a) total += v;
    return total;
}

std::vector<double> tracer_activities(const SimulationOptions& options, std::size_t tracers) {
    if (options.tracer_activity_mbq.empty()) {
        return std::vector<double>(tracers, options.activity_mbq);
    }
    if (options.tracer_activity_mbq.size() != tracers) {
        throw core::ParameterError(std::to_string(options.tracer_activity_mbq.size()) +
                                   " activities for " + std::to_string(tracers) +
                                   " tracers: give one activity for all, or one per tracer");
    }
    return options.tracer_activity_mbq;
}

EmissionRates emission_rates(const Scanner& scanner, const SimulationOptions& options,
                             std::size_t tracers) {
    return scanner.emission_rates(tracer_activities(options, tracers));
}

namespace {

// The track as the simulation consumes it: samples read in blocks, placed in the scanner, the
// ones outside the space between the detectors counted.
class PlacedTrack {
  public:
    PlacedTrack(core::TrackReader& reader, const SimulationOptions& options,
                const Geometry& geometry, SimulationSummary& sum)
        : reader_(reader), options_(options), geometry_(geometry), sum_(sum) {
        buf.tracers = sum.tracers;
    }
    // Reads the next block of samples; false at the end of the track.
    bool read_more() {
        const std::size_t ntr = buf.tracers;
        const std::size_t before = buf.size();
        const std::size_t n = reader_.read(buf, options_.read_samples);
        if (n == 0) {
            eof = true;
            return false;
        }
        const std::size_t first = before * ntr;
        const std::size_t count = n * ntr;
        options_.placement.apply(buf.x.data() + first, buf.y.data() + first, buf.z.data() + first,
                                 count, geometry_.fov_centre());
        for (std::size_t j = first; j < first + count; ++j) {
            if (!geometry_.inside({buf.x[j], buf.y[j], buf.z[j]})) ++sum_.samples_outside;
        }
        sum_.samples += n;
        return true;
    }
    // Drops the samples before the one at or before time t.
    void drop_before(double t) {
        auto it = std::upper_bound(buf.t.begin(), buf.t.end(), t);
        buf.erase_front(it == buf.t.begin() ? 0 : static_cast<std::size_t>(it - buf.t.begin()) - 1);
    }

    core::TrackSamples buf;
    bool eof = false;

  private:
    core::TrackReader& reader_;
    const SimulationOptions& options_;
    const Geometry& geometry_;
    SimulationSummary& sum_;
};

// The job of chunk k over [t0, t1): its streams' key and the samples bracketing it.
ChunkJob chunk_job(const core::TrackSamples& buf, std::uint64_t seed, std::uint64_t k, double t0,
                   double t1) {
    auto lo_it = std::upper_bound(buf.t.begin(), buf.t.end(), t0);
    std::size_t lo =
        lo_it == buf.t.begin() ? 0 : static_cast<std::size_t>(lo_it - buf.t.begin()) - 1;
    auto hi_it = std::lower_bound(buf.t.begin(), buf.t.end(), t1);
    std::size_t hi = std::min(static_cast<std::size_t>(hi_it - buf.t.begin()), buf.size() - 1);
    if (hi <= lo) hi = std::min(lo + 1, buf.size() - 1);
    const std::size_t ntr = buf.tracers;
    ChunkJob job;
    job.seed = seed;
    job.chunk = k;
    job.t0 = t0;
    job.t1 = t1;
    job.track.t = buf.t.data() + lo;
    job.track.x = buf.x.data() + lo * ntr;
    job.track.y = buf.y.data() + lo * ntr;
    job.track.z = buf.z.data() + lo * ntr;
    job.track.samples = hi - lo + 1;
    job.track.tracers = ntr;
    return job;
}

// The tracers' positions at time t in the job's window (linear between samples).
std::vector<Eigen::Vector3d> positions_at(const TrackWindow& tw, double t) {
    std::size_t i = 0;
    while (i + 2 < tw.samples && tw.t[i + 1] <= t) ++i;
    double w = 0.0;
    if (tw.samples > 1 && tw.t[i + 1] > tw.t[i]) {
        w = std::clamp((t - tw.t[i]) / (tw.t[i + 1] - tw.t[i]), 0.0, 1.0);
    }
    const std::size_t j = tw.samples > 1 ? i + 1 : i;
    std::vector<Eigen::Vector3d> p(tw.tracers);
    for (std::size_t k = 0; k < tw.tracers; ++k) {
        const std::size_t a = i * tw.tracers + k, b = j * tw.tracers + k;
        p[k] = {(1.0 - w) * tw.x[a] + w * tw.x[b], (1.0 - w) * tw.y[a] + w * tw.y[b],
                (1.0 - w) * tw.z[a] + w * tw.z[b]};
    }
    return p;
}

// Runs the jobs on the OpenMP threads (each chunk independent: its rates at the tracers'
// positions at its mid time, then its events), then writes their LORs in chunk order and adds
// up their counts.
void run_batch(const Scanner& scanner, const std::vector<double>& activities,
               std::vector<ChunkJob>& jobs, std::vector<EmissionRates>& rates,
               std::vector<ChunkResult>& results, ForwardWriter& out, SimulationSummary& sum) {
    const auto njobs = static_cast<std::ptrdiff_t>(jobs.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t j = 0; j < njobs; ++j) {
        const auto i = static_cast<std::size_t>(j);
        ChunkJob& job = jobs[i];
        rates[i] =
            scanner.emission_rates(positions_at(job.track, 0.5 * (job.t0 + job.t1)), activities);
        job.rates = &rates[i];
        results[i].clear();
        scanner.engine().run_chunk(job, results[i]);
    }
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const ChunkResult& r = results[j];
        if (!r.lors.empty()) out.write(r.lors.view(), r.truth);
        sum.lors += r.lors.size();
        sum.candidates += r.counts.candidates;
        for (int c = 0; c < 3; ++c) sum.by_kind[c] += r.counts.recorded[c];
    }
}

}  // namespace

SimulationSummary simulate_stream(const Scanner& scanner, core::TrackReader& track,
                                  const SimulationOptions& options, ForwardWriter& out,
                                  const std::function<void(const SimulationProgress&)>& progress,
                                  const std::atomic<bool>* stop) {
    options.validate();
    SimulationSummary sum;
    sum.tracers = track.tracers();
    const std::vector<double> activities = tracer_activities(options, sum.tracers);
    (void)scanner.emission_rates(activities);  // the activities checked before any work

    PlacedTrack placed(track, options, scanner.geometry(), sum);
    core::TrackSamples& buf = placed.buf;
    while (buf.size() < 2 && placed.read_more()) {
    }
    if (buf.size() < 2) {
        throw core::InputError::in_file(track.name(), "the track has " +
                                                          std::to_string(buf.size()) +
                                                          " sample(s); at least two are needed (a "
                                                          "track must span some time)");
    }

    const double t_begin = buf.t.front();
    const double limit = options.duration_ms ? t_begin + *options.duration_ms
                                             : std::numeric_limits<double>::infinity();
    const double dt = options.chunk_ms;
    const std::size_t batch =
        options.batch_chunks > 0 ? options.batch_chunks
                                 : 8 * static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    std::vector<ChunkResult> results(batch);
    std::vector<EmissionRates> rates(batch);
    std::vector<ChunkJob> jobs;
    jobs.reserve(batch);
    sum.t_begin = t_begin;
    sum.t_end = t_begin;

    std::uint64_t k = 0;  // next chunk
    for (;;) {
        if (stop != nullptr && stop->load()) throw core::Interrupted();
        // Samples up to the end of the batch (or of the track), then the batch's jobs.
        const double batch_end = t_begin + static_cast<double>(k + batch) * dt;
        while (!placed.eof && buf.t.back() < std::min(batch_end, limit)) placed.read_more();
        if (!options.duration_ms && buf.t.back() - t_begin > options.max_span_ms) {
            std::string what = "the track spans more than ";
            what += core::format_g(options.max_span_ms / 3.6e6) + " h (a time of ";
            core::append_number(what, buf.t.back());
            throw core::InputError::in_file(track.name(), what +
                                                              " ms): check its times, or give the "
                                                              "duration to simulate");
        }
        const double t_stop = placed.eof ? std::min(buf.t.back(), limit) : limit;
        jobs.clear();
        for (std::size_t j = 0; j < batch; ++j) {
            const double t0 = t_begin + static_cast<double>(k + j) * dt;
            if (!(t0 < t_stop)) break;
            const double t1 = std::min(t_begin + static_cast<double>(k + j + 1) * dt, t_stop);
            jobs.push_back(chunk_job(buf, options.seed, k + j, t0, t1));
        }
        if (jobs.empty()) break;

        run_batch(scanner, activities, jobs, rates, results, out, sum);
        k += jobs.size();
        sum.chunks = k;
        sum.t_end = jobs.back().t1;
        if (progress) {
            SimulationProgress p;
            p.done = track.done();
            p.total = track.total();
            p.t_ms = sum.t_end;
            p.lors = sum.lors;
            progress(p);
        }
        if (jobs.size() < batch) break;
        placed.drop_before(t_begin + static_cast<double>(k) * dt);  // the next chunk's start
    }
    return sum;
}

SimulationSummary simulate_track(const Scanner& scanner, const core::TrackSamples& track,
                                 const SimulationOptions& options, core::LorBlock& lors,
                                 TruthBlock& truth) {
    auto reader = core::make_memory_track_reader(track, "track");
    MemoryForwardWriter w;
    auto s = simulate_stream(scanner, *reader, options, w);
    lors = std::move(w.lors);
    truth = std::move(w.truth);
    return s;
}

std::string provenance(const Scanner& scanner, const SimulationOptions& options,
                       const std::string& track_name, std::size_t tracers) {
    return provenance(scanner, options, std::vector<std::string>{track_name}, tracers);
}

std::string provenance(const Scanner& scanner, const SimulationOptions& options,
                       const std::vector<std::string>& track_names, std::size_t tracers) {
    std::string s = core::provenance_text("sim-tracer lors", track_names, {});
    s += "tracers: " + std::to_string(tracers) + "\n";
    s += "seed: " + std::to_string(options.seed) +
         "; chunk: " + core::format_g(options.chunk_ms, 10) + " ms\n";
    if (options.tracer_activity_mbq.empty()) {
        s += "activity: " + core::format_g(options.activity_mbq, 10) + " MBq per tracer\n";
    } else {
        s += "activity: ";
        for (std::size_t k = 0; k < options.tracer_activity_mbq.size(); ++k) {
            if (k > 0) s += ", ";
            s += core::format_g(options.tracer_activity_mbq[k], 10);
        }
        s += " MBq (tracers 0, 1, ... in order)\n";
    }
    s += "placement: " + options.placement.describe() + "\n";
    s += "frame: scanner coordinates (mm), times as in the track (ms)\n";
    s += scanner.describe();
    if (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
}

}  // namespace peptkit::forward
