// What the H5MD readers of pept-fields share (private) beyond the core's time series
// (core/h5md_input.hpp, whose checks the track reader uses too): the particles' species and
// their names.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "peptkit/core/h5md_input.hpp"

namespace peptkit::fields {

struct H5mdSpecies {
    std::vector<std::size_t> index;  // per particle, into names
    std::vector<std::string> names;
};
// GROUP/species (N) named by /parameters/species_name (or "species K" without names). Without
// GROUP/species: every particle of one species named `missing_name`, or InputError when
// `missing_name` is empty.
H5mdSpecies read_h5md_species(const core::h5::File& file, const std::string& group,
                              std::size_t particles, const std::string& missing_name);
// The species' diameters (mm) an H5MD file states (/parameters/species_name and
// species_diameter), by name; none when it states none.
std::map<std::string, double> h5md_species_diameters(const std::string& path);

}  // namespace peptkit::fields
