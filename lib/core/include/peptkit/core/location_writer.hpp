// Writing locations files (CSV with a "t,x,y,z,error[,label][,cluster_size]" header, or HDF5
// /locations (N, 5 to 7) with `columns` and `units`; docs/formats.md), atomically.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "peptkit/core/location_block.hpp"

namespace peptkit::core {

// The optional columns a file carries after t,x,y,z,error.
struct LocationColumns {
    bool label = false;
    bool cluster_size = false;
    // "t,x,y,z,error" and the optional names, comma-separated.
    std::string names() const;
    std::size_t count() const { return 5 + (label ? 1 : 0) + (cluster_size ? 1 : 0); }
};

class LocationWriter {
  public:
    virtual ~LocationWriter() = default;
    virtual void write(const LocationBlock& locations) = 0;
    // Closes and moves the file to its final name. Without commit() nothing is left.
    virtual void commit() = 0;
};

// By the file's extension (location_formats.hpp); throws ParameterError for other names.
// `provenance` (provenance.hpp; empty: none) is recorded with the output.
std::unique_ptr<LocationWriter> open_location_writer(const std::string& path,
                                                     const std::string& provenance = {},
                                                     const LocationColumns& columns = {});
// Every file open_location_writer(path) writes: `path`, and beside a CSV output its provenance
// file (OUT.provenance.txt), for the check of outputs against inputs (output_plan.hpp).
std::vector<std::string> location_output_paths(const std::string& path);

}  // namespace peptkit::core
