// The H5MD output of a simulation (H5MD 1.1; the layout of docs/formats.md, "Simulation
// output: H5MD"), written atomically (FINAL.part-TOKEN, renamed by commit()).
//
//   /h5md                       attributes version = [1, 1]; groups author (name) and creator
//                               (name = "peptkit", version)
//   /particles/NAME/box         attributes dimension = 3, boundary = "none" | "periodic" per axis
//   /particles/NAME/species, diameter (mm), id     time-independent, one value per particle
//   /particles/NAME/position, velocity, ...        time series (h5md_series.hpp)
//   /observables/NAME                              time series
//   /parameters/species_name, species_diameter (mm); attributes scenario (the scenario as run,
//                               every default filled in), scenario_text (the scenario file's
//                               text, when there is one) and provenance (program, version,
//                               inputs and settings; core's provenance.hpp), when given
//   /parameters/NAME            further parameters of the run (add_parameter: numbers, integers
//                               or strings), with a `unit` attribute when they have one
//
// Quantities are given in SI and written in mm, ms and mm/ms (units.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/sim/h5md_series.hpp"

namespace peptkit::sim {

// The time-independent data of one particle group.
struct H5mdParticles {
    std::vector<std::int32_t> species;
    std::vector<double> diameter_m;
    std::vector<std::int64_t> id;  // empty: not written
    std::array<bool, 3> periodic{false, false, false};
};

class H5mdFile {
  public:
    // Throws OutputError if the file cannot be created.
    H5mdFile(const std::string& final_path, const std::string& author);

    void add_particles(const std::string& name, const H5mdParticles& particles);
    // `scenario_text` and `provenance` are written when not empty.
    void set_parameters(const std::vector<std::string>& species_names,
                        const std::vector<double>& species_diameter_m, const std::string& scenario,
                        const std::string& scenario_text = {}, const std::string& provenance = {});
    // /parameters/NAME of `shape`: `values` (SI) times `scale`, with the attribute unit =
    // `unit` unless it is empty; integers; strings. Returns the dataset (for more attributes).
    core::h5::Dataset add_parameter(const std::string& name, const std::vector<hsize_t>& shape,
                                    const std::vector<double>& values, const std::string& unit = {},
                                    double scale = 1.0);
    core::h5::Dataset add_parameter(const std::string& name,
                                    const std::vector<std::int64_t>& values);
    core::h5::Dataset add_parameter(const std::string& name,
                                    const std::vector<std::string>& values);
    // A time series in the group `path` ("/particles/tracers/position", "/observables/...").
    H5mdSeries& add_series(const std::string& path, const std::vector<hsize_t>& row_shape,
                           const std::string& unit, double scale, hsize_t chunk_rows = 256);
    // Closes every series, then the file, and moves it to its final name.
    void commit();

  private:
    core::Hdf5Output out_;
    std::vector<std::unique_ptr<H5mdSeries>> series_;
};

}  // namespace peptkit::sim
