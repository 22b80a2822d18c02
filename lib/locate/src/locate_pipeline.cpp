#include "peptkit/locate/locate_pipeline.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <future>

#include "peptkit/core/hdf5/handle.hpp"
#include "peptkit/locate/pept_ml.hpp"
#include "peptkit/locate/sample_driver.hpp"

namespace peptkit::locate {

namespace {

// What one read of a chunk found: how many LORs, and the reader's progress after it.
struct ChunkRead {
    std::size_t count = 0;
    bool end = false;  // the stream has no more LORs
    std::uint64_t bytes_done = 0, bytes_total = 0;
};

// Fills `into` (fewer only at the end of the stream).
ChunkRead read_chunk(core::LorReader& reader, core::LorSpan into) {
    // On a thread of its own, HDF5 would print its error stack besides our message.
    core::h5::silence_errors();
    ChunkRead c;
    while (c.count < into.size) {
        const std::size_t n = reader.read_into(into.sub(c.count, into.size - c.count));
        if (n == 0) {
            c.end = true;
            break;
        }
        c.count += n;
    }
    c.bytes_done = reader.bytes_done();
    c.bytes_total = reader.bytes_total();
    return c;
}

}  // namespace

std::size_t auto_chunk_lors() {
    const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    return std::max<std::size_t>(std::size_t{1} << 16, threads << 14);
}

bool read_ahead_is_safe() {
    return core::h5::library_is_threadsafe();
}

// Two buffers take turns: while the LORs of one are located, the next chunk is read into the
// other, after a room of one sample at its front. The LORs left over after the last complete
// sample (fewer than a sample) are then copied into that room, just before the new chunk, so
// the samples run on across chunks and no LOR is copied twice.
template <LorStage S>
LocateSummary locate_stream(core::LorReader& reader, const S& stage, core::LocationWriter& writer,
                            const std::function<void(const LocateProgress&)>& progress,
                            const std::atomic<bool>* stop, std::size_t chunk_lors,
                            bool read_ahead) {
    const SampleSplit split = stage.split();
    if (chunk_lors == 0) chunk_lors = auto_chunk_lors();
    chunk_lors = std::max(chunk_lors, split.size);
    const std::size_t room = split.size;
    LocateSummary sum;
    std::array<core::LorBuffer, 2> buffers{core::LorBuffer(room + chunk_lors),
                                           core::LorBuffer(room + chunk_lors)};
    core::LocationBlock found;
    const auto launch = read_ahead ? std::launch::async : std::launch::deferred;
    auto start_read = [&](const core::LorBuffer& into) {
        return std::async(launch, read_chunk, std::ref(reader), into.span(room, chunk_lors));
    };
    std::size_t cur = 0;
    std::size_t head = room, len = 0;  // the LORs to locate: buffers[cur][head, head + len)
    // (Declared after the buffers: on an error its destructor waits for the read first.)
    std::future<ChunkRead> next = start_read(buffers[cur]);
    bool more = true;
    while (more) {
        const ChunkRead chunk = next.get();  // rethrows what the reader threw
        more = !chunk.end;
        len += chunk.count;
        sum.lors_read += chunk.count;
        const core::LorBuffer& now = buffers[cur];
        const core::LorBuffer& other = buffers[1 - cur];
        if (more) next = start_read(other);
        if (stop != nullptr && stop->load()) throw core::Interrupted();
        found.clear();
        const core::LorView lors = now.span(head, len).view();
        const std::size_t count = sample_count(len, split);
        sum.samples_degenerate += run_samples(stage, lors, found);
        sum.samples += count;
        writer.write(found);
        sum.locations_written += found.size();
        // The LORs from the start of the next sample on go into the other buffer's room.
        const std::size_t used = std::min(len, count * split.step);
        const std::size_t tail = len - used;
        const auto src = now.span(head + used, tail).columns();
        const auto dst = other.span(room - tail, tail).columns();
        for (std::size_t k = 0; k < 7; ++k) std::copy_n(src[k], tail, dst[k]);
        head = room - tail;
        len = tail;
        cur = 1 - cur;
        if (progress) {
            progress({chunk.bytes_done, chunk.bytes_total, sum.lors_read, sum.locations_written});
        }
    }
    return sum;
}

// The library's stages over LORs (a new stage: one line here).
template LocateSummary locate_stream(core::LorReader&, const BirminghamStage&,
                                     core::LocationWriter&,
                                     const std::function<void(const LocateProgress&)>&,
                                     const std::atomic<bool>*, std::size_t, bool);
template LocateSummary locate_stream(core::LorReader&, const PeptMlFirstPass&,
                                     core::LocationWriter&,
                                     const std::function<void(const LocateProgress&)>&,
                                     const std::atomic<bool>*, std::size_t, bool);

LocateSummary locate_stream(core::LorReader& reader, const BirminghamOptions& options,
                            core::LocationWriter& writer,
                            const std::function<void(const LocateProgress&)>& progress,
                            const std::atomic<bool>* stop, std::size_t chunk_lors,
                            bool read_ahead) {
    options.validate();
    return locate_stream(reader, BirminghamStage{options}, writer, progress, stop, chunk_lors,
                         read_ahead);
}

}  // namespace peptkit::locate
