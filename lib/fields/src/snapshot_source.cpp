// All-particle snapshots from sim-tracer H5MD or LIGGGHTS dumps (snapshot_source.hpp).
#include "peptkit/fields/snapshot_source.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>

#include "h5md_species.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/text_lines.hpp"
#include "peptkit/core/time_order.hpp"

namespace peptkit::fields {

namespace {

class H5mdSnapshots final : public SnapshotSource {
  public:
    H5mdSnapshots(const std::string& path, const SnapshotSourceOptions& options)
        : path_(path), transform_(options.transform) {
        file_ = core::h5::File::open(path);
        const std::string group = "/particles/all";
        if (!file_.has(group + "/position/value")) {
            throw core::InputError::in_file(
                path,
                "no snapshots: no /particles/all/position/value (sim-tracer "
                "run writes them with output.snapshot_interval > 0)");
        }
        series_ = core::open_h5md_series(file_, group + "/position", "mm");
        const std::size_t n = series_.particles;
        if (series_.frames == 0) throw core::InputError::in_file(path, "no snapshot frames");
        const H5mdSpecies s = read_h5md_species(file_, group, n, "");
        species_ = s.index;
        names_ = s.names;
        if (!file_.has(group + "/diameter")) {
            throw core::InputError::in_file(path, "no dataset " + group + "/diameter (mm)");
        }
        const core::h5::Dataset d = core::h5::Dataset::open(file_, group + "/diameter");
        if (d.shape().size() != 1 || d.shape()[0] != n) {
            throw core::InputError::in_file(
                path,
                d.path() + " must have shape (" + std::to_string(n) + "), found " + d.shape_text());
        }
        core::check_h5md_unit(d, "mm");
        diameter_ = d.read_all<double>();
        for (std::size_t k = 0; k < n; ++k) {
            if (!(std::isfinite(diameter_[k]) && diameter_[k] > 0.0)) {
                throw core::InputError::in_file(
                    path, d.path() + "[" + std::to_string(k) + "]: a diameter must be > 0");
            }
        }
        if (file_.has(group + "/velocity/value")) {
            velocity_ = core::h5::Dataset::open(file_, group + "/velocity/value");
            if (velocity_.shape() != series_.value.shape()) {
                throw core::InputError::in_file(
                    path, velocity_.path() + " has shape " + velocity_.shape_text() +
                              ", the positions " + series_.value.shape_text());
            }
            core::check_h5md_unit(velocity_, "mm ms-1");
        }
    }

    bool next(ParticleFrame& f) override {
        f.clear();
        if (frame_ >= series_.frames) return false;
        const std::size_t n = series_.particles;
        buffer_.resize(3 * n);
        series_.value.read_rows(frame_, 1, buffer_.data());
        series_.time.read_rows(frame_, 1, &f.t);
        if (auto problem = times_.check(f.t); !problem.empty()) {
            throw core::InputError::in_file(
                path_, series_.time.path() + " row " + std::to_string(frame_) + ": " + problem);
        }
        unpack(f.x, f.y, f.z, "position");
        if (velocity_.valid()) {
            velocity_.read_rows(frame_, 1, buffer_.data());
            unpack(f.vx, f.vy, f.vz, "velocity");
            transform_.apply_vectors(f.vx, f.vy, f.vz);
        }
        transform_.apply_positions(f.x, f.y, f.z);
        f.diameter = diameter_;
        f.species = species_;
        ++frame_;
        return true;
    }
    const std::vector<std::string>& species_names() const override { return names_; }
    std::size_t frames_read() const override { return frame_; }
    std::size_t frames_total() const override { return series_.frames; }
    const std::string& name() const override { return path_; }

  private:
    void unpack(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z,
                const char* what) const {
        const std::size_t n = series_.particles;
        x.resize(n);
        y.resize(n);
        z.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            x[k] = buffer_[3 * k];
            y[k] = buffer_[3 * k + 1];
            z[k] = buffer_[3 * k + 2];
            if (!std::isfinite(x[k]) || !std::isfinite(y[k]) || !std::isfinite(z[k])) {
                throw core::InputError::in_file(path_, "snapshot " + std::to_string(frame_) +
                                                           ", particle " + std::to_string(k) +
                                                           ": " + what + " is not finite");
            }
        }
    }

    std::string path_;
    FrameTransform transform_;
    core::h5::File file_;
    core::H5mdSeriesShape series_;
    core::h5::Dataset velocity_;
    std::vector<std::size_t> species_;
    std::vector<std::string> names_;
    std::vector<double> diameter_, buffer_;
    std::size_t frame_ = 0;
    core::TimeOrder times_;
};

// The first step of a dump file: the line after its first "ITEM: TIMESTEP".
std::int64_t first_step(const std::string& path) {
    core::TextLines lines(path);
    std::string_view line;
    if (!lines.next(line) || core::trim(line) != "ITEM: TIMESTEP") {
        throw core::InputError::at_line(path, lines.line_number(),
                                        "expected 'ITEM: TIMESTEP' (a LIGGGHTS dump)");
    }
    std::int64_t step = 0;
    const std::string_view s = lines.next(line) ? core::trim(line) : std::string_view();
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, step);
    if (s.empty() || ec != std::errc() || ptr != end) {
        throw core::InputError::at_line(path, lines.line_number(),
                                        "expected the step (an integer)");
    }
    return step;
}

class DumpSnapshots final : public SnapshotSource {
  public:
    DumpSnapshots(std::vector<std::string> paths, const SnapshotSourceOptions& options)
        : options_(options) {
        // The files in the order of their first steps (a shell's dump* is in text order).
        std::vector<std::pair<std::int64_t, std::string>> order;
        for (const std::string& p : paths) order.emplace_back(first_step(p), p);
        std::stable_sort(order.begin(), order.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        for (auto& [step, p] : order) paths_.push_back(std::move(p));
        name_ = paths_.front() + (paths_.size() > 1 ? " (and " + std::to_string(paths_.size() - 1) +
                                                          " more dump files)"
                                                    : "");
        dump_options_.timestep_s = options.dump_timestep_s;
        dump_options_.need_diameter = true;
        names_ = options.type_names;
        // The species from the first frame with particles, unless named.
        if (names_.empty()) {
            while (pull()) {
                have_ahead_ = false;
                std::int32_t top = 0;
                for (std::int32_t t : ahead_.type) top = std::max(top, t);
                for (std::int32_t k = 1; k <= top; ++k)
                    names_.push_back("type " + std::to_string(k));
                held_.push_back(std::move(ahead_));
                if (top > 0) break;
            }
            if (held_.empty()) throw core::InputError::in_file(name_, "no frames");
        }
    }

    bool next(ParticleFrame& f) override {
        f.clear();
        core::DumpFrame d;
        if (!held_.empty()) {
            d = std::move(held_.front());
            held_.pop_front();
        } else {
            if (!pull()) {
                if (frames_ == 0) throw core::InputError::in_file(name_, "no frames");
                return false;
            }
            d = std::move(ahead_);
            have_ahead_ = false;
        }
        convert(d, f);
        ++frames_;
        return true;
    }
    const std::vector<std::string>& species_names() const override { return names_; }
    std::size_t frames_read() const override { return frames_; }
    std::size_t frames_total() const override { return 0; }
    const std::string& name() const override { return name_; }

  private:
    // Reads the next frame of the files into ahead_; false after the last file.
    bool pull() {
        for (;;) {
            if (!reader_) {
                if (file_ >= paths_.size()) return false;
                reader_ = std::make_unique<core::LiggghtsDumpReader>(paths_[file_], dump_options_);
            }
            if (reader_->next(ahead_)) {
                if (last_step_ && ahead_.step <= *last_step_) {
                    throw core::InputError::in_file(
                        reader_->name(), "its frame of step " + std::to_string(ahead_.step) +
                                             " does not follow step " +
                                             std::to_string(*last_step_) +
                                             " of the dump files before it");
                }
                last_step_ = ahead_.step;
                have_ahead_ = true;
                return true;
            }
            reader_.reset();
            ++file_;
        }
    }

    void convert(core::DumpFrame& d, ParticleFrame& f) const {
        f.t = d.t;
        f.x = std::move(d.x);
        f.y = std::move(d.y);
        f.z = std::move(d.z);
        f.diameter = std::move(d.diameter);
        f.species.resize(d.size());
        for (std::size_t i = 0; i < d.size(); ++i) {
            const auto k = static_cast<std::size_t>(d.type[i]);
            if (k > names_.size()) {
                throw core::InputError::in_file(
                    name_, "the frame of step " + std::to_string(d.step) + " holds type " +
                               std::to_string(k) + " but only " + std::to_string(names_.size()) +
                               " species are known: name every type (type names)");
            }
            f.species[i] = k - 1;
        }
        if (d.has_velocity) {
            f.vx = std::move(d.vx);
            f.vy = std::move(d.vy);
            f.vz = std::move(d.vz);
            options_.transform.apply_vectors(f.vx, f.vy, f.vz);
        }
        options_.transform.apply_positions(f.x, f.y, f.z);
    }

    SnapshotSourceOptions options_;
    core::LiggghtsDumpOptions dump_options_;
    std::vector<std::string> paths_;
    std::string name_;
    std::vector<std::string> names_;
    std::size_t file_ = 0, frames_ = 0;
    std::unique_ptr<core::LiggghtsDumpReader> reader_;
    std::optional<std::int64_t> last_step_;
    core::DumpFrame ahead_;
    bool have_ahead_ = false;
    std::deque<core::DumpFrame> held_;  // frames read ahead while finding the species
};

}  // namespace

std::unique_ptr<SnapshotSource> open_snapshot_source(const std::vector<std::string>& paths,
                                                     const SnapshotSourceOptions& options) {
    if (paths.empty()) throw core::ParameterError("no snapshot file given");
    std::size_t dumps = 0;
    for (const std::string& p : paths) dumps += core::is_liggghts_dump(p) ? 1 : 0;
    if (dumps == paths.size()) return std::make_unique<DumpSnapshots>(paths, options);
    if (dumps > 0) {
        throw core::InputError::in_file(paths.front(),
                                        "snapshots: give either one H5MD file or "
                                        "LIGGGHTS dumps only, not a mix");
    }
    if (paths.size() > 1) {
        throw core::InputError::in_file(paths[1], "snapshots: one H5MD file at a time");
    }
    const std::string ext = core::lower_extension(paths.front());
    if (!core::extension_matches(".h5 .hdf5", ext)) {
        throw core::InputError::in_file(
            paths.front(),
            "unknown snapshot source: expected a sim-tracer H5MD file (.h5) "
            "or LIGGGHTS dumps (.liggghts, .dump, .lammpstrj; first line "
            "'ITEM: TIMESTEP')");
    }
    return std::make_unique<H5mdSnapshots>(paths.front(), options);
}

}  // namespace peptkit::fields
