// What the analysis reads of a `sim-tracer run` output (H5MD 1.1, docs/formats.md "Simulation
// output: H5MD"; the datasets the observables branch adds: docs/analysis.md, "Input"), with
// every shape and unit checked:
//
//   /h5md                                   attribute version (an H5MD file)
//   /parameters                             attribute scenario: the scenario as run, read by
//                                           the scenario reader (omega, the sections' shapes)
//   /parameters/species_name, species_diameter (S) strings, mm
//   /parameters/section_name, section_bounds (C), (C, 2) mm: when present; otherwise the
//                                           sections of the scenario (section_table.hpp), said
//                                           in notes()
//   /observables/kinetic_energy_translational/{value,time,step}  (K) J: E(t) of the Letter;
//                                           otherwise /observables/kinetic_energy, which holds
//                                           the beads' rotation too (said in notes())
//   /observables/section_count/...          (K, C, S), when present
//   /observables/centre_of_mass/...         (K, S, 3) mm, drum frame, when present
//   /particles/all/position/{value,time,step}  (F, N, 3) mm, lab frame, when present; with
//                                           /particles/all/species (N) and diameter (N, mm)
//
// Times are returned in s (the file's are ms); other values in the file's units. Snapshots are
// read one frame at a time. Every problem is an InputError "FILE: what was found, what was
// expected".
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim_analysis/section_table.hpp"

namespace peptkit::sim_analysis {

// An H5MD time series read whole: K records of `row_size` values each.
struct TimeSeries {
    std::string path;                // the element's group, "/observables/kinetic_energy"
    std::vector<double> time;        // s
    std::vector<std::int64_t> step;  // empty when the file has none
    std::vector<double> value;       // (K, row...) row-major, in the file's unit
    std::vector<hsize_t> row_shape;
    std::size_t records() const { return time.size(); }
};

class RunFile {
  public:
    // Opens and checks the file, reads its parameters. Throws InputError.
    explicit RunFile(const std::string& path);

    const std::string& path() const { return path_; }
    const sim::Scenario& scenario() const { return scenario_; }
    double omega() const { return scenario_.drum.omega; }  // rad/s
    const std::vector<std::string>& species_names() const { return species_names_; }
    const std::vector<double>& species_diameter() const { return species_diameter_; }  // mm
    const SectionTable& sections() const { return sections_; }
    // The fallbacks taken for a file that predates a dataset, one sentence each.
    const std::vector<std::string>& notes() const { return notes_; }

    // E(t), J: the translational kinetic energy when the file has it, else the total.
    const TimeSeries& kinetic_energy() const { return energy_; }
    bool energy_is_translational() const { return translational_; }
    const std::optional<TimeSeries>& section_count() const { return section_count_; }
    const std::optional<TimeSeries>& centre_of_mass() const { return centre_of_mass_; }

    bool has_snapshots() const { return frames_ > 0; }
    std::size_t frames() const { return frames_; }
    std::size_t particles() const { return particles_; }
    const std::vector<double>& snapshot_time() const { return snapshot_time_; }  // s
    const std::vector<std::int64_t>& snapshot_step() const { return snapshot_step_; }
    const std::vector<std::size_t>& particle_species() const { return particle_species_; }
    const std::vector<double>& particle_diameter() const { return particle_diameter_; }  // mm
    // The positions of frame k, (N, 3) mm in the lab frame, into xyz.
    void read_frame(std::size_t k, std::vector<double>& xyz) const;

  private:
    TimeSeries read_series(const std::string& group, const std::vector<hsize_t>& row_shape,
                           const std::string& unit) const;
    void read_parameters();
    void read_sections();
    void read_snapshots();

    std::string path_;
    core::h5::File file_;
    core::h5::Dataset position_;  // after the file: closed before it
    sim::Scenario scenario_;
    std::vector<std::string> species_names_;
    std::vector<double> species_diameter_;
    SectionTable sections_;
    std::vector<std::string> notes_;
    TimeSeries energy_;
    bool translational_ = false;
    std::optional<TimeSeries> section_count_, centre_of_mass_;
    std::size_t frames_ = 0, particles_ = 0;
    std::vector<double> snapshot_time_;
    std::vector<std::int64_t> snapshot_step_;
    std::vector<std::size_t> particle_species_;
    std::vector<double> particle_diameter_;
};

}  // namespace peptkit::sim_analysis
