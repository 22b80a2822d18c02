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
        out.push_back(std::move(current_));
    }
    current_ = TracerPath{};
    current_.species = species_;
}

void PathSplitter::add(const core::LocationBlock& block, std::vector<TracerPath>& out) {
    for (std::size_t i = 0; i < block.size(); ++i) {
        ++report_.locations;
        if (options_.max_error && block.error[i] > *options_.max_error) {
            ++report_.dropped_error;
            continue;
        }
        if (options_.max_gap && !current_.empty() &&
            block.t[i] - current_.t.back() > *options_.max_gap) {
            ++report_.splits;
            close_path(out);
        }
        current_.t.push_back(block.t[i]);
        current_.x.push_back(block.x[i]);
        current_.y.push_back(block.y[i]);
        current_.z.push_back(block.z[i]);
    }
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
