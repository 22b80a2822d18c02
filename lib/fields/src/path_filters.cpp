// Locations to tracer paths: error filter, gap splitting, short paths dropped (path_filters.hpp).
#include "peptkit/fields/path_filters.hpp"

#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::fields {

namespace {

void check_positive(const std::optional<double>& v, const char* name, const char* unit) {
    if (v && !(std::isfinite(*v) && *v > 0.0)) {
        throw core::ParameterError(std::string(name) + ": must be a positive number of " + unit +
                                   ", got " + core::format_g(*v));
    }
}

void push_point(TracerPath& p, const TracerPath& from, std::size_t i, bool velocity) {
    p.t.push_back(from.t[i]);
    p.x.push_back(from.x[i]);
    p.y.push_back(from.y[i]);
    p.z.push_back(from.z[i]);
    if (velocity) {
        p.vx.push_back(from.vx[i]);
        p.vy.push_back(from.vy[i]);
        p.vz.push_back(from.vz[i]);
    }
}

}  // namespace

void PathFilterOptions::validate() const {
    check_positive(max_error, "max error", "mm");
    check_positive(max_gap, "max gap", "ms");
    if (min_points < 2) {
        throw core::ParameterError("a path needs at least 2 locations (min_points), got " +
                                   std::to_string(min_points));
    }
}

PathFilterReport& PathFilterReport::operator+=(const PathFilterReport& o) {
    locations += o.locations;
    dropped_error += o.dropped_error;
    splits += o.splits;
    dropped_short += o.dropped_short;
    short_paths += o.short_paths;
    paths += o.paths;
    kept += o.kept;
    return *this;
}

PathSplitter::PathSplitter(const PathFilterOptions& options, std::size_t species)
    : options_(options), species_(species) {
    options_.validate();
    current_.species = species_;
}

void PathSplitter::close_path(PathSink& sink) {
    const std::size_t n = base_ + current_.size();
    if (n == 0) return;
    if (n < options_.min_points) {  // never cut: pieces start at min_points
        report_.dropped_short += n;
        ++report_.short_paths;
    } else {
        report_.kept += n;
        ++report_.paths;
        PathPiece piece;
        if (next_ == 0) {
            // Room reserved for far more than the path holds (expect()) is given back.
            if (current_.t.capacity() > 2 * n) {
                for (auto* c : {&current_.t, &current_.x, &current_.y, &current_.z})
                    c->shrink_to_fit();
            }
            piece = whole_piece(std::move(current_));
        } else {
            piece.first_sample = base_;
            piece.begin = next_ - base_;
            piece.end = n - 1 - base_;
            piece.path_start = false;
            piece.path = std::move(current_);
        }
        sink.take(std::move(piece));
    }
    current_ = TracerPath{};
    current_.species = species_;
    base_ = next_ = 0;
}

// Hands on the pieces the path holds whole (with their context after them), once it is long
// enough to be kept, and keeps from the rest the samples the next piece needs.
void PathSplitter::cut_pieces(PathSink& sink) {
    const PieceSize size = sink.pieces();
    if (size.segments == 0) return;
    const std::size_t ctx = size.context;
    const std::size_t total = base_ + current_.size();
    if (total < options_.min_points) return;
    while (total >= next_ + size.segments + ctx + 1) {
        const std::size_t s0 = next_, s1 = s0 + size.segments;
        const std::size_t a = s0 >= ctx ? s0 - ctx : 0, b = s1 + ctx + 1;
        PathPiece piece;
        piece.path.species = species_;
        const auto from = static_cast<std::ptrdiff_t>(a - base_);
        const auto to = static_cast<std::ptrdiff_t>(b - base_);
        TracerPath& p = piece.path;
        p.t.assign(current_.t.begin() + from, current_.t.begin() + to);
        p.x.assign(current_.x.begin() + from, current_.x.begin() + to);
        p.y.assign(current_.y.begin() + from, current_.y.begin() + to);
        p.z.assign(current_.z.begin() + from, current_.z.begin() + to);
        piece.first_sample = a;
        piece.begin = s0 - a;
        piece.end = s1 - a;
        piece.path_start = s0 == 0;
        piece.path_end = false;
        sink.take(std::move(piece));
        next_ = s1;
    }
    const std::size_t keep = next_ >= ctx ? next_ - ctx : 0;
    if (keep > base_) {
        const auto drop = static_cast<std::ptrdiff_t>(keep - base_);
        for (auto* c : {&current_.t, &current_.x, &current_.y, &current_.z})
            c->erase(c->begin(), c->begin() + drop);
        base_ = keep;
    }
}

void PathSplitter::add(const core::LocationBlock& block, std::vector<TracerPath>& out) {
    CollectPaths sink(out);
    add(block, sink);
}

void PathSplitter::finish(std::vector<TracerPath>& out) {
    CollectPaths sink(out);
    finish(sink);
}

void PathSplitter::add(const core::LocationBlock& block, PathSink& sink) {
    // The kept locations between two events (a location dropped, a split) are appended as
    // ranges of the block's columns.
    const std::size_t n = block.size();
    const std::size_t expected = expected_;  // from the start of this block
    expected_ = expected > n ? expected - n : 0;
    report_.locations += n;
    std::size_t run = 0;  // the first location of the run not yet appended
    auto append = [&](std::size_t end) {
        if (end <= run) return;
        if (current_.empty() && expected > run && sink.pieces().segments == 0) {
            for (auto* c : {&current_.t, &current_.x, &current_.y, &current_.z})
                c->reserve(expected - run);
        }
        const auto from = static_cast<std::ptrdiff_t>(run), to = static_cast<std::ptrdiff_t>(end);
        current_.t.insert(current_.t.end(), block.t.begin() + from, block.t.begin() + to);
        current_.x.insert(current_.x.end(), block.x.begin() + from, block.x.begin() + to);
        current_.y.insert(current_.y.end(), block.y.begin() + from, block.y.begin() + to);
        current_.z.insert(current_.z.end(), block.z.begin() + from, block.z.begin() + to);
        cut_pieces(sink);
    };
    if (options_.max_error || options_.max_gap) {
        bool any = !current_.empty();  // a location kept before i in the current path
        double last = any ? current_.t.back() : 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (options_.max_error && block.error[i] > *options_.max_error) {
                append(i);
                run = i + 1;
                ++report_.dropped_error;
                continue;
            }
            if (options_.max_gap && any && block.t[i] - last > *options_.max_gap) {
                append(i);
                run = i;
                ++report_.splits;
                close_path(sink);
            }
            last = block.t[i];
            any = true;
        }
    }
    append(n);
}

void PathSplitter::finish(PathSink& sink) {
    close_path(sink);
}

std::vector<TracerPath> split_into_paths(const core::LocationBlock& locations, std::size_t species,
                                         const PathFilterOptions& options,
                                         PathFilterReport* report) {
    PathSplitter s(options, species);
    std::vector<TracerPath> out;
    s.add(locations, out);
    s.finish(out);
    if (report != nullptr) *report += s.report();
    return out;
}

std::vector<TracerPath> split_at_gaps(const TracerPath& path, const PathFilterOptions& options,
                                      PathFilterReport* report) {
    options.validate();
    PathFilterReport r;
    std::vector<TracerPath> out;
    const bool velocity = path.has_velocity();
    TracerPath current;
    current.species = path.species;
    auto close = [&] {
        if (current.size() < options.min_points) {
            if (!current.empty()) {
                r.dropped_short += current.size();
                ++r.short_paths;
            }
        } else {
            r.kept += current.size();
            ++r.paths;
            out.push_back(std::move(current));
        }
        current = TracerPath{};
        current.species = path.species;
    };
    for (std::size_t i = 0; i < path.size(); ++i) {
        ++r.locations;
        if (options.max_gap && !current.empty() &&
            path.t[i] - current.t.back() > *options.max_gap) {
            ++r.splits;
            close();
        }
        push_point(current, path, i, velocity);
    }
    close();
    if (report != nullptr) *report += r;
    return out;
}

}  // namespace peptkit::fields
