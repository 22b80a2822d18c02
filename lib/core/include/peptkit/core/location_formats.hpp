// The formats of locations files: one entry each (format_table.hpp). A new format is one entry
// here and one file with its reader and writer.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "peptkit/core/location_reader.hpp"
#include "peptkit/core/location_writer.hpp"

namespace peptkit::core {

struct LocationFormat {
    std::string_view name;
    std::string_view extensions;
    std::unique_ptr<LocationReader> (*open_reader)(const std::string& path);
    std::unique_ptr<LocationWriter> (*open_writer)(const std::string& path,
                                                   const std::string& provenance,
                                                   const LocationColumns& columns);
};

std::span<const LocationFormat> location_formats();

// The readers and writers of the table.
std::unique_ptr<LocationReader> open_csv_location_reader(const std::string& path);
std::unique_ptr<LocationReader> open_hdf5_location_reader(const std::string& path);
std::unique_ptr<LocationWriter> open_csv_location_writer(const std::string& path,
                                                         const std::string& provenance,
                                                         const LocationColumns& columns);
std::unique_ptr<LocationWriter> open_hdf5_location_writer(const std::string& path,
                                                          const std::string& provenance,
                                                          const LocationColumns& columns);

}  // namespace peptkit::core
