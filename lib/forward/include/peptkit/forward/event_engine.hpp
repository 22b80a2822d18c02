// The interface between the simulator (time chunks, tracks, output) and the per-geometry event
// loop (private to the library): one chunk of time in, the recorded LORs and their truth out.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "peptkit/core/lor_block.hpp"
#include "peptkit/forward/truth.hpp"

namespace peptkit::forward {

// Tracer positions in the scanner frame: samples at times t[i] (ms, non-decreasing, shared by
// all tracers); tracer k at sample i is (x, y, z)[i * tracers + k] (mm). Positions between
// samples are interpolated linearly in time.
struct TrackWindow {
    const double* t = nullptr;
    const double* x = nullptr;
    const double* y = nullptr;
    const double* z = nullptr;
    std::size_t samples = 0;
    std::size_t tracers = 1;
};

// The rates of one chunk (count_rates.hpp, evaluated at the tracers' positions in the chunk):
// per tracer, the decay rate at which true and scattered candidates are simulated (per ms:
// P eta^2 L_1 L_2, the same for both kinds); the random coincidence rate (per ms); and, per
// detector, the cumulative shares of its singles by tracer (the tracer a random endpoint on
// that detector comes from; empty for one tracer).
struct EmissionRates {
    std::vector<double> true_per_ms;
    std::vector<double> scattered_per_ms;
    double random_per_ms = 0.0;
    std::array<std::vector<double>, 2> singles_cumulative;
};

struct ChunkJob {
    std::uint64_t seed = 0;
    std::uint64_t chunk = 0;    // index of the chunk: with the seed, it fixes the streams
    double t0 = 0.0, t1 = 0.0;  // the chunk covers [t0, t1) ms
    TrackWindow track;          // samples bracketing [t0, t1]
    const EmissionRates* rates = nullptr;  // of this chunk
};

struct ChunkCounts {
    std::uint64_t candidates = 0;
    std::uint64_t recorded[3] = {0, 0, 0};  // by LorKind
};

struct ChunkResult {
    core::LorBlock lors;
    TruthBlock truth;
    ChunkCounts counts;
    void clear() {
        lors.clear();
        truth.clear();
        counts = {};
    }
};

struct EfficiencyEstimate {
    double efficiency = 0.0;      // recorded LORs per decay
    double standard_error = 0.0;  // of the estimate
    std::uint64_t candidates = 0;
};

class EventEngine {
  public:
    virtual ~EventEngine() = default;
    // Simulates the decays of one chunk and appends the recorded LORs (in time order) and their
    // truth to `out`. Depends only on the job (seed, chunk index, window, rates).
    virtual void run_chunk(const ChunkJob& job, ChunkResult& out) const = 0;
    // The probability that one decay at `point` is recorded as a LOR of `kind` (true or
    // scattered; with every switched-on term), estimated from `candidates` draws of the same
    // event code on streams of `seed`.
    virtual EfficiencyEstimate efficiency(const Eigen::Vector3d& point, LorKind kind,
                                          std::uint64_t candidates, std::uint64_t seed) const = 0;
};

}  // namespace peptkit::forward
