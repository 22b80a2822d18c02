// The streaming driver of pept-locate: read LORs in chunks, locate samples in parallel, write
// locations in input order. Memory stays bounded (a few chunks of LORs) whatever the input size.
// One loop for every method: a method is a stage over samples of LORs (sample_stage.hpp: the
// Birmingham method's BirminghamStage, PEPT-ML's first pass PeptMlFirstPass), run over each
// chunk by the driver (sample_driver.hpp).
#pragma once

#include <atomic>
#include <concepts>
#include <cstdint>
#include <functional>

#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/locate/birmingham.hpp"
#include "peptkit/locate/sample_stage.hpp"

namespace peptkit::locate {

struct LocateSummary {
    std::uint64_t lors_read = 0;
    std::uint64_t samples = 0;  // complete samples located
    std::uint64_t locations_written = 0;
    std::uint64_t samples_degenerate = 0;  // samples without a unique point (skipped)
};

struct LocateProgress {
    std::uint64_t bytes_done = 0, bytes_total = 0, lors_read = 0, locations = 0;
};

// A stage over samples of LORs (sample_stage.hpp): what locate_stream streams.
template <class S>
concept LorStage = SampleStage<S> && std::same_as<typename S::Input, core::LorView>;

// Runs a stage over the samples of the whole stream (as the Birmingham overload below): sample
// k covers the stream's LORs [k step, k step + size), whatever the chunks. Defined in
// src/locate_pipeline.cpp for the library's stages over LORs (a new stage adds its line there).
template <LorStage S>
LocateSummary locate_stream(core::LorReader& reader, const S& stage, core::LocationWriter& writer,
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
LocateSummary locate_stream(core::LorReader& reader, const BirminghamOptions& options,
                            core::LocationWriter& writer,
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

}  // namespace peptkit::locate
