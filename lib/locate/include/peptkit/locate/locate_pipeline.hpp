// The streaming driver of pept-locate: read LORs in chunks, locate samples in parallel, write
// locations in input order. Memory stays bounded (a few chunks of LORs) whatever the input size.
// One loop for every method: a method is a SampleLocator (the Birmingham method's is below;
// PEPT-ML's in pept_ml_pipeline.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/locate/birmingham.hpp"

namespace peptkit {

struct LocateSummary {
    std::uint64_t lors_read = 0;
    std::uint64_t samples = 0;  // complete samples located
    std::uint64_t locations_written = 0;
    std::uint64_t samples_degenerate = 0;  // samples without a unique point (skipped)
};

struct LocateProgress {
    std::uint64_t bytes_done = 0, bytes_total = 0, lors_read = 0, locations = 0;
};

// What locate_stream runs over the samples of each chunk: sample k of a chunk covers the LORs
// [k step, k step + sample_size).
class SampleLocator {
  public:
    virtual ~SampleLocator() = default;
    virtual std::size_t sample_size() const = 0;
    virtual std::size_t step() const = 0;
    // Locates every complete sample of `lors` (in parallel), appending to `out` in sample order;
    // returns the number of samples without an answer.
    virtual std::size_t locate_samples(const LorView& lors, LocationBlock& out) = 0;
    // Complete samples in n LORs.
    std::size_t sample_count(std::size_t n) const {
        return n < sample_size() ? 0 : (n - sample_size()) / step() + 1;
    }
};

// Runs a method over the whole stream (as the Birmingham overload below).
LocateSummary locate_stream(LorReader& reader, SampleLocator& method, LocationWriter& writer,
                            const std::function<void(const LocateProgress&)>& progress = {},
                            const std::atomic<bool>* stop = nullptr, std::size_t chunk_lors = 0,
                            bool read_ahead = false);

// Runs the Birmingham method over the whole stream. `chunk_lors` LORs are read at a time (so
// at most about two chunks are held at once); 0 chooses auto_chunk_lors(). With `read_ahead`, the
// next chunk is read on a thread of its own while the current one is located (the reader is then
// used from another thread than the caller's, one call at a time, and concurrently with the writer:
// pass read_ahead_is_safe()). `stop`, if given, is polled between chunks: when it becomes true,
// throws Interrupted (the writer is then not committed, so no partial output is left). What the
// reader throws is rethrown here. The locations do not depend on the chunk size or on
// read_ahead.
LocateSummary locate_stream(LorReader& reader, const BirminghamOptions& options,
                            LocationWriter& writer,
                            const std::function<void(const LocateProgress&)>& progress = {},
                            const std::atomic<bool>* stop = nullptr, std::size_t chunk_lors = 0,
                            bool read_ahead = false);

// The chunk locate_stream reads at a time by default: 16384 LORs per thread that locates, and at
// least 65536. Small chunks stay in the processor's caches and need fresh memory less often
// (2 M LORs of HDF5 on 2 threads: 65536 takes 0.81x the time of 262144); each still holds
// enough samples to keep every thread busy.
std::size_t auto_chunk_lors();

// Whether a reader and a writer may run on two threads at once: HDF5 readers and writers share
// the HDF5 library, which allows that only when it is built thread-safe (Debian's is).
bool read_ahead_is_safe();

}  // namespace peptkit
