// What the H5MD readers of pept-fields share (private): a time series of particle vectors
// (value (F, N, 3), time (F)) with its units checked, and the particles' species and names.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"

namespace peptkit::fields {

struct H5mdSeriesShape {
    h5::Dataset value, time;
    std::size_t frames = 0, particles = 0;
};

// GROUP/value (F, N, 3) in `unit` and GROUP/time (F) in ms. Throws InputError naming what is
// missing or of the wrong shape or unit.
H5mdSeriesShape open_h5md_series(const h5::File& file, const std::string& group,
                                 const std::string& unit);
// A dataset's `unit` attribute, when present, must be `want`.
void check_h5md_unit(const h5::Dataset& dataset, const std::string& want);

struct H5mdSpecies {
    std::vector<std::size_t> index;  // per particle, into names
    std::vector<std::string> names;
};
// GROUP/species (N) named by /parameters/species_name (or "species K" without names). Without
// GROUP/species: every particle of one species named `missing_name`, or InputError when
// `missing_name` is empty.
H5mdSpecies read_h5md_species(const h5::File& file, const std::string& group, std::size_t particles,
                              const std::string& missing_name);

}  // namespace peptkit::fields
