// The table of locations formats, and opening a reader or writer by a file's name.
#include "peptkit/core/location_formats.hpp"

#include <array>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/provenance.hpp"

namespace peptkit::core {

namespace {

constexpr std::array<LocationFormat, 2> location_format_table{{
    {"csv", ".csv .txt", open_csv_location_reader, open_csv_location_writer},
    {"hdf5", ".h5 .hdf5", open_hdf5_location_reader, open_hdf5_location_writer},
}};

}  // namespace

std::span<const LocationFormat> location_formats() {
    return location_format_table;
}

std::unique_ptr<LocationReader> open_location_reader(const std::string& path) {
    const LocationFormat* f = format_by_path(location_formats(), path);
    if (f == nullptr) {
        throw InputError::in_file(
            path, "locations are read from " + format_extensions(location_formats()) + " files");
    }
    return f->open_reader(path);
}

std::string LocationColumns::names() const {
    std::string s = "t,x,y,z,error";
    if (label) s += ",label";
    if (cluster_size) s += ",cluster_size";
    return s;
}

std::unique_ptr<LocationWriter> open_location_writer(const std::string& path,
                                                     const std::string& provenance,
                                                     const LocationColumns& columns) {
    const LocationFormat* f = format_by_path(location_formats(), path);
    if (f == nullptr) {
        throw ParameterError(path + ": the output name must end in " +
                             format_extensions(location_formats()));
    }
    return f->open_writer(path, provenance, columns);
}

std::vector<std::string> location_output_paths(const std::string& path) {
    const LocationFormat* f = format_by_path(location_formats(), path);
    if (f != nullptr && f->name == "csv") return {path, provenance_path_for(path)};
    return {path};
}

LocationBlock read_all_locations(LocationReader& reader) {
    LocationBlock all;
    while (reader.read(all, 1 << 16) > 0) {
    }
    return all;
}

LocationBlock read_all_locations(const std::string& path) {
    auto reader = open_location_reader(path);
    return read_all_locations(*reader);
}

}  // namespace peptkit::core
