// Several track files merged onto the union of their sample times (combined_track_reader.hpp).
//
// A merge of sorted streams: each round takes the earliest unread sample time t among the
// files, advances the files whose next sample is at t, and writes one combined sample at t when
// every file has begun (its own samples before and after t give its position); a file that has
// ended before t ends the common span.
#include "peptkit/core/combined_track_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "peptkit/core/error.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::core {

// One file: its block of samples read ahead (the next one at `next`) and the last sample it
// has passed (`prev`, at or before the time being written).
struct CombinedTrackReader::Part {
    std::unique_ptr<TrackReader> reader;
    std::size_t first_tracer = 0;
    TrackSamples buf;
    std::size_t next = 0;
    bool eof = false;
    bool has_prev = false;
    bool consumed = false;  // passed a sample in this round
    double prev_t = 0.0;
    std::vector<double> prev_x, prev_y, prev_z;

    std::size_t tracers() const { return buf.tracers; }
    bool has_head() const { return next < buf.size(); }
    double head_t() const { return buf.t[next]; }
    void pass_head() {
        const std::size_t p = tracers();
        prev_t = buf.t[next];
        for (std::size_t k = 0; k < p; ++k) {
            prev_x[k] = buf.x[next * p + k];
            prev_y[k] = buf.y[next * p + k];
            prev_z[k] = buf.z[next * p + k];
        }
        has_prev = true;
        consumed = true;
        ++next;
    }
};

CombinedTrackReader::CombinedTrackReader(std::vector<std::unique_ptr<TrackReader>> parts)
    : begin_ms_(std::numeric_limits<double>::quiet_NaN()),
      end_ms_(std::numeric_limits<double>::quiet_NaN()) {
    if (parts.empty()) throw ParameterError("combined track: no track files");
    for (auto& r : parts) {
        if (r == nullptr) throw ParameterError("combined track: a track reader is null");
        if (r->tracers() == 0) throw InputError::in_file(r->name(), "the track holds no tracers");
        auto p = std::make_unique<Part>();
        p->first_tracer = tracers_;
        p->buf.tracers = r->tracers();
        p->prev_x.assign(r->tracers(), 0.0);
        p->prev_y.assign(r->tracers(), 0.0);
        p->prev_z.assign(r->tracers(), 0.0);
        tracers_ += r->tracers();
        if (!name_.empty()) name_ += " + ";
        name_ += r->name();
        p->reader = std::move(r);
        parts_.push_back(std::move(p));
    }
}

CombinedTrackReader::~CombinedTrackReader() = default;

std::size_t CombinedTrackReader::first_tracer(std::size_t i) const {
    if (i >= parts_.size()) {
        throw ParameterError("combined track: no part " + std::to_string(i) + " (of " +
                             std::to_string(parts_.size()) + ")");
    }
    return parts_[i]->first_tracer;
}

std::uint64_t CombinedTrackReader::done() const {
    std::uint64_t d = 0;
    for (const auto& p : parts_) d += p->reader->done();
    return d;
}

std::uint64_t CombinedTrackReader::total() const {
    std::uint64_t s = 0;
    for (const auto& p : parts_) {
        const std::uint64_t t = p->reader->total();
        if (t == 0) return 0;
        s += t;
    }
    return s;
}

// Reads the part's next block once its samples are used up; false when it has none left.
bool CombinedTrackReader::refill(Part& p, std::size_t block) {
    if (p.has_head()) return true;
    if (p.eof) return false;
    p.buf.clear();
    p.next = 0;
    if (p.reader->read(p.buf, block) == 0) {
        p.eof = true;
        if (!p.has_prev) throw InputError::in_file(p.reader->name(), "the track has no samples");
        return false;
    }
    return true;
}

void CombinedTrackReader::refuse_disjoint(const Part& ended, const Part& later) const {
    std::string what = "the track ends at t = ";
    append_number(what, ended.prev_t);
    what += " ms, before " + later.reader->name() + " begins (t = ";
    append_number(what, later.head_t());
    what +=
        " ms): the tracks of one recording must share a span of time (their tracers move at "
        "once)";
    throw InputError::in_file(ended.reader->name(), what);
}

std::size_t CombinedTrackReader::read(TrackSamples& out, std::size_t max_samples) {
    if (out.tracers != tracers_) {
        throw ParameterError("combined track: the output holds " + std::to_string(out.tracers) +
                             " tracers, the track " + std::to_string(tracers_));
    }
    const std::size_t block = std::max<std::size_t>(max_samples, 1024);
    std::size_t n = 0;
    while (n < max_samples && !finished_) {
        // The earliest time still to come.
        double t = std::numeric_limits<double>::infinity();
        for (auto& p : parts_) {
            if (refill(*p, block)) t = std::min(t, p->head_t());
        }
        // A file that has ended before t ends the common span.
        const Part* ended = nullptr;
        for (const auto& p : parts_) {
            if (!p->has_head() && p->prev_t < t) ended = p.get();
        }
        if (ended != nullptr || !std::isfinite(t)) {
            finished_ = true;
            for (const auto& p : parts_) {
                if (p->has_head()) trimmed_ = true;
            }
            if (written_ == 0) {
                for (const auto& p : parts_) {
                    if (p->has_head() && !p->has_prev) refuse_disjoint(*ended, *p);
                }
            }
            break;
        }
        bool all_begun = true;
        for (auto& p : parts_) {
            p->consumed = false;
            if (p->has_head() && p->head_t() == t) p->pass_head();
            all_begun = all_begun && p->has_prev;
        }
        if (!all_begun) {
            trimmed_ = true;  // samples before the common span
            continue;
        }
        out.t.push_back(t);
        for (const auto& p : parts_) {
            const std::size_t np = p->tracers();
            // Between the sample passed and the next one (exactly the sample when at t).
            double w = 0.0;
            if (!p->consumed && p->has_head() && p->head_t() > p->prev_t) {
                w = (t - p->prev_t) / (p->head_t() - p->prev_t);
            }
            for (std::size_t k = 0; k < np; ++k) {
                if (w == 0.0) {
                    out.x.push_back(p->prev_x[k]);
                    out.y.push_back(p->prev_y[k]);
                    out.z.push_back(p->prev_z[k]);
                    continue;
                }
                const std::size_t j = p->next * np + k;
                out.x.push_back(p->prev_x[k] + w * (p->buf.x[j] - p->prev_x[k]));
                out.y.push_back(p->prev_y[k] + w * (p->buf.y[j] - p->prev_y[k]));
                out.z.push_back(p->prev_z[k] + w * (p->buf.z[j] - p->prev_z[k]));
            }
        }
        if (written_ == 0) begin_ms_ = t;
        end_ms_ = t;
        ++written_;
        ++n;
    }
    return n;
}

std::unique_ptr<CombinedTrackReader> open_combined_track_reader(
    const std::vector<std::string>& paths) {
    std::vector<std::unique_ptr<TrackReader>> parts;
    parts.reserve(paths.size());
    for (const auto& path : paths) {
        if (is_liggghts_dump(path)) {
            throw InputError::in_file(path,
                                      "a LIGGGHTS dump needs its particle chosen, which is done "
                                      "for a single track file only: give the dump alone, or "
                                      "its particle's track as CSV t,x,y,z");
        }
        parts.push_back(open_track_reader(path));
    }
    return std::make_unique<CombinedTrackReader>(std::move(parts));
}

}  // namespace peptkit::core
