// The H5MD species shared by the tracer and snapshot readers (h5md_species.hpp).
#include "h5md_species.hpp"

#include <algorithm>

#include "peptkit/core/error.hpp"

namespace peptkit::fields {

H5mdSpecies read_h5md_species(const core::h5::File& file, const std::string& group,
                              std::size_t particles, const std::string& missing_name) {
    H5mdSpecies s;
    const std::string path = group + "/species";
    if (!file.has(path)) {
        if (missing_name.empty()) {
            throw core::InputError::in_file(
                file.file_name(), "no dataset " + path + " (each particle's species index)");
        }
        s.index.assign(particles, 0);
        s.names = {missing_name};
        return s;
    }
    const core::h5::Dataset d = core::h5::Dataset::open(file, path);
    if (d.shape().size() != 1 || d.shape()[0] != particles) {
        throw core::InputError::in_file(
            file.file_name(),
            path + " must have shape (" + std::to_string(particles) + "), found " + d.shape_text());
    }
    const std::vector<std::int64_t> raw = d.read_all<std::int64_t>();
    std::int64_t top = -1;
    for (std::size_t k = 0; k < raw.size(); ++k) {
        if (raw[k] < 0) {
            throw core::InputError::in_file(file.file_name(), path + "[" + std::to_string(k) +
                                                                  "] = " + std::to_string(raw[k]) +
                                                                  ": a species index is >= 0");
        }
        top = std::max(top, raw[k]);
        s.index.push_back(static_cast<std::size_t>(raw[k]));
    }
    if (file.has("/parameters/species_name")) {
        s.names = core::h5::Dataset::open(file, "/parameters/species_name").read_strings();
        if (top >= static_cast<std::int64_t>(s.names.size())) {
            throw core::InputError::in_file(file.file_name(),
                                            path + " holds species " + std::to_string(top) +
                                                " but /parameters/species_name names only " +
                                                std::to_string(s.names.size()));
        }
    } else {
        for (std::int64_t k = 0; k <= top; ++k) s.names.push_back("species " + std::to_string(k));
    }
    return s;
}

std::map<std::string, double> h5md_species_diameters(const std::string& path) {
    std::map<std::string, double> out;
    const core::h5::File f = core::h5::File::open(path);
    if (!f.has("/parameters/species_name") || !f.has("/parameters/species_diameter")) return out;
    const std::vector<std::string> names =
        core::h5::Dataset::open(f, "/parameters/species_name").read_strings();
    const std::vector<double> d =
        core::h5::Dataset::open(f, "/parameters/species_diameter").read_all<double>();
    for (std::size_t s = 0; s < names.size() && s < d.size(); ++s) out[names[s]] = d[s];
    return out;
}

}  // namespace peptkit::fields
