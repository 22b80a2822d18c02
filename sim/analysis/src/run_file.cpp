#include "peptkit/sim_analysis/run_file.hpp"

#include <cmath>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/h5md_input.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim_analysis {

namespace {

std::string shape_text(const std::vector<hsize_t>& shape) {
    std::string s = "(";
    for (std::size_t k = 0; k < shape.size(); ++k)
        s += (k > 0 ? " x " : "") + std::string(shape[k] == 0 ? "K" : std::to_string(shape[k]));
    return s + ")";
}

}  // namespace

RunFile::RunFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw core::InputError::in_file(path, "no such file");
    if (std::filesystem::is_directory(path, ec))
        throw core::InputError::in_file(path, "is a folder, not a sim-tracer run's H5MD file");
    file_ = core::h5::File::open(path);
    if (!file_.has("/h5md") || !file_.open_group("/h5md").has_attribute("version")) {
        throw core::InputError::in_file(
            path,
            "not an H5MD file: no group /h5md with attribute version (the "
            "output of `sim-tracer run` is expected, docs/formats.md)");
    }
    read_parameters();
    read_sections();

    const std::string translational = "/observables/kinetic_energy_translational";
    const std::string total = "/observables/kinetic_energy";
    if (file_.has(translational + "/value")) {
        energy_ = read_series(translational, {}, "J");
        translational_ = true;
    } else if (file_.has(total + "/value")) {
        energy_ = read_series(total, {}, "J");
        notes_.push_back("no " + translational +
                         " (the file predates it): E(t) is the total kinetic energy " + total +
                         ", which includes the beads' rotation");
    } else {
        throw core::InputError::in_file(path, "no kinetic energy: neither " + translational +
                                                  "/value nor " + total +
                                                  "/value (the observables of `sim-tracer run`)");
    }

    const auto s = static_cast<hsize_t>(species_names_.size());
    const auto c = static_cast<hsize_t>(sections_.size());
    if (file_.has("/observables/section_count/value")) {
        const core::h5::Dataset d =
            core::h5::Dataset::open(file_, "/observables/section_count/value");
        if (d.rank() == 3 && d.shape()[1] != c) {
            notes_.push_back("/observables/section_count counts " + std::to_string(d.shape()[1]) +
                             " sections, the drum has " + std::to_string(c) + " (" +
                             sections_.source + "): its counts are not used");
        } else {
            section_count_ = read_series("/observables/section_count", {c, s}, "");
        }
    }
    if (file_.has("/observables/centre_of_mass/value"))
        centre_of_mass_ = read_series("/observables/centre_of_mass", {s, 3}, "mm");
    read_snapshots();
}

void RunFile::read_parameters() {
    if (!file_.has("/parameters"))
        throw core::InputError::in_file(path_, "no group /parameters (sim-tracer run writes it)");
    const core::h5::Group p = file_.open_group("/parameters");
    const std::string text = p.string_attribute("scenario");
    if (text.empty()) {
        throw core::InputError::in_file(
            path_,
            "/parameters has no attribute scenario (the scenario as run, "
            "which gives the drum's rotation and sections)");
    }
    try {
        scenario_ = sim::parse_scenario(text, path_ + ": /parameters/scenario");
    } catch (const std::exception& e) {
        throw core::InputError(std::string(e.what()) + " (the scenario recorded in " + path_ + ")");
    }
    if (!(scenario_.drum.omega > 0.0)) {
        throw core::InputError::in_file(path_, "the scenario's drum.omega is " +
                                                   core::format_g(scenario_.drum.omega) +
                                                   " rad/s: the analysis needs a turning drum");
    }
    for (const char* name : {"/parameters/species_name", "/parameters/species_diameter"}) {
        if (!file_.has(name))
            throw core::InputError::in_file(path_, std::string("no dataset ") + name);
    }
    species_names_ = core::h5::Dataset::open(file_, "/parameters/species_name").read_strings();
    const core::h5::Dataset d = core::h5::Dataset::open(file_, "/parameters/species_diameter");
    core::check_h5md_unit(d, "mm");
    species_diameter_ = d.read_all<double>();
    if (species_diameter_.size() != species_names_.size() || species_names_.empty()) {
        throw core::InputError::in_file(
            path_, "/parameters/species_diameter has " + std::to_string(species_diameter_.size()) +
                       " values for " + std::to_string(species_names_.size()) +
                       " species in /parameters/species_name");
    }
}

void RunFile::read_sections() {
    const bool names = file_.has("/parameters/section_name");
    const bool bounds = file_.has("/parameters/section_bounds");
    if (!names || !bounds) {
        sections_ = sections_of_scenario(scenario_);
        notes_.push_back(std::string("no /parameters/") +
                         (names ? "section_bounds" : "section_name") +
                         " (the file predates it): sections named by index, their bounds from " +
                         sections_.source);
        return;
    }
    sections_.names = core::h5::Dataset::open(file_, "/parameters/section_name").read_strings();
    const core::h5::Dataset b = core::h5::Dataset::open(file_, "/parameters/section_bounds");
    const std::string unit = b.string_attribute("unit");
    if (!unit.empty() && unit != "mm")
        throw core::InputError::in_file(
            path_, "/parameters/section_bounds has unit '" + unit + "', expected 'mm'");
    if (b.rank() != 2 || b.shape()[1] != 2 || b.shape()[0] != sections_.names.size()) {
        throw core::InputError::in_file(
            path_, "/parameters/section_bounds must have shape (" +
                       std::to_string(sections_.names.size()) +
                       " x 2), one (z_min, z_max) per section name; found " + b.shape_text());
    }
    const std::vector<double> z = b.read_all<double>();
    for (std::size_t k = 0; k < sections_.names.size(); ++k) {
        sections_.bounds.push_back({z[2 * k], z[2 * k + 1]});
        const bool ordered = z[2 * k] < z[2 * k + 1] && (k == 0 || z[2 * k] >= z[2 * k - 1] - 1e-9);
        if (!ordered) {
            throw core::InputError::in_file(
                path_, "/parameters/section_bounds: section " + std::to_string(k) + " spans " +
                           core::format_g(z[2 * k]) + " to " + core::format_g(z[2 * k + 1]) +
                           " mm: sections must be in order along +z");
        }
    }
    sections_.periodic = scenario_.drum.axial == sim::AxialBoundary::periodic;
    sections_.source = "/parameters/section_bounds";
}

TimeSeries RunFile::read_series(const std::string& group, const std::vector<hsize_t>& row_shape,
                                const std::string& unit) const {
    TimeSeries s;
    s.path = group;
    s.row_shape = row_shape;
    for (const char* part : {"/value", "/time"}) {
        if (!file_.has(group + part))
            throw core::InputError::in_file(path_, "no dataset " + group + part);
    }
    const core::h5::Dataset value = core::h5::Dataset::open(file_, group + "/value");
    const core::h5::Dataset time = core::h5::Dataset::open(file_, group + "/time");
    std::vector<hsize_t> want{value.rows()};
    want.insert(want.end(), row_shape.begin(), row_shape.end());
    if (value.shape() != want) {
        std::vector<hsize_t> expected{0};
        expected.insert(expected.end(), row_shape.begin(), row_shape.end());
        throw core::InputError::in_file(path_, group + "/value must have shape " +
                                                   shape_text(expected) + ", found " +
                                                   value.shape_text());
    }
    if (time.rank() != 1 || time.rows() != value.rows()) {
        throw core::InputError::in_file(path_, group + "/time must have shape (" +
                                                   std::to_string(value.rows()) + "), found " +
                                                   time.shape_text());
    }
    core::check_h5md_unit(value, unit);
    core::check_h5md_unit(time, "ms");
    s.value = value.read_all<double>();
    for (double t : time.read_all<double>()) s.time.push_back(t * 1e-3);
    if (file_.has(group + "/step")) {
        const core::h5::Dataset step = core::h5::Dataset::open(file_, group + "/step");
        if (step.rank() == 1 && step.rows() == value.rows()) s.step = step.read_all<std::int64_t>();
    }
    return s;
}

void RunFile::read_snapshots() {
    const std::string group = "/particles/all";
    if (!file_.has(group + "/position/value")) return;
    core::H5mdSeriesShape shape = core::open_h5md_series(file_, group + "/position", "mm");
    frames_ = shape.frames;
    particles_ = shape.particles;
    position_ = std::move(shape.value);
    for (double t : shape.time.read_all<double>()) snapshot_time_.push_back(t * 1e-3);
    if (file_.has(group + "/position/step")) {
        const core::h5::Dataset step = core::h5::Dataset::open(file_, group + "/position/step");
        if (step.rank() == 1 && step.rows() == frames_)
            snapshot_step_ = step.read_all<std::int64_t>();
    }
    for (const char* name : {"/species", "/diameter"}) {
        const std::string p = group + name;
        if (!file_.has(p)) {
            throw core::InputError::in_file(path_, "no dataset " + p + " beside the snapshots (" +
                                                       std::to_string(particles_) + " particles)");
        }
        const core::h5::Dataset d = core::h5::Dataset::open(file_, p);
        if (d.rank() != 1 || d.rows() != particles_) {
            throw core::InputError::in_file(path_, p + " must have shape (" +
                                                       std::to_string(particles_) + "), found " +
                                                       d.shape_text());
        }
    }
    for (std::int64_t sp :
         core::h5::Dataset::open(file_, group + "/species").read_all<std::int64_t>()) {
        if (sp < 0 || sp >= static_cast<std::int64_t>(species_names_.size())) {
            throw core::InputError::in_file(path_, group + "/species holds " + std::to_string(sp) +
                                                       ": expected an index into the " +
                                                       std::to_string(species_names_.size()) +
                                                       " species of /parameters/species_name");
        }
        particle_species_.push_back(static_cast<std::size_t>(sp));
    }
    const core::h5::Dataset d = core::h5::Dataset::open(file_, group + "/diameter");
    core::check_h5md_unit(d, "mm");
    particle_diameter_ = d.read_all<double>();
    for (std::size_t k = 0; k < particles_; ++k) {
        if (!(particle_diameter_[k] > 0.0 && std::isfinite(particle_diameter_[k]))) {
            throw core::InputError::in_file(
                path_, group + "/diameter[" + std::to_string(k) + "]: a diameter must be > 0 mm");
        }
    }
}

void RunFile::read_frame(std::size_t k, std::vector<double>& xyz) const {
    xyz.resize(3 * particles_);
    if (particles_ > 0) position_.read_rows(static_cast<hsize_t>(k), 1, xyz.data());
}

}  // namespace peptkit::sim_analysis
