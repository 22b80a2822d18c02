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

void PathSplitter::close_path(std::vector<TracerPath>& out) {
    const std::size_t n = current_.size();
    if (n == 0) return;
    if (n < options_.min_points) {
        report_.dropped_short += n;
        ++report_.short_paths;
    } else {
        report_.kept += n;
        ++report_.paths;
        // Room reserved for far more than the path holds (expect()) is given back.
        if (current_.t.capacity() > 2 * n) {
            for (auto* c : {&current_.t, &current_.x, &current_.y, &current_.z}) c->shrink_to_fit();
        }
        out.push_back(std::move(current_));
    }
    current_ = TracerPath{};
    current_.species = species_;
}

void PathSplitter::add(const core::LocationBlock& block, std::vector<TracerPath>& out) {
    // The kept locations between two events (a location dropped, a split) are appended as
    // ranges of the block's columns.
    const std::size_t n = block.size();
    const std::size_t expected = expected_;  // from the start of this block
    expected_ = expected > n ? expected - n : 0;
    report_.locations += n;
    std::size_t run = 0;  // the first location of the run not yet appended
    auto append = [&](std::size_t end) {
        if (end <= run) return;
        if (current_.empty() && expected > run) {
            for (auto* c : {&current_.t, &current_.x, &current_.y, &current_.z})
                c->reserve(expected - run);
        }
        const auto from = static_cast<std::ptrdiff_t>(run), to = static_cast<std::ptrdiff_t>(end);
        current_.t.insert(current_.t.end(), block.t.begin() + from, block.t.begin() + to);
        current_.x.insert(current_.x.end(), block.x.begin() + from, block.x.begin() + to);
        current_.y.insert(current_.y.end(), block.y.begin() + from, block.y.begin() + to);
        current_.z.insert(current_.z.end(), block.z.begin() + from, block.z.begin() + to);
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
                close_path(out);
            }
            last = block.t[i];
            any = true;
        }
    }
    append(n);
}

void PathSplitter::finish(std::vector<TracerPath>& out) {
    close_path(out);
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
