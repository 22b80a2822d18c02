// Writing LOR files (CSV or HDF5 /lors, see docs/formats.md), atomically.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/lor_block.hpp"

namespace peptkit::core {

class LorWriter {
  public:
    virtual ~LorWriter() = default;
    virtual void write(const LorView& lors) = 0;
    // Flushes, closes and moves the file to its final name. Without commit() nothing is left.
    virtual void commit() = 0;
};

// By the file's extension (lor_formats.hpp): .csv/.txt -> CSV with a "t,x1,y1,z1,x2,y2,z2"
// header; .h5/.hdf5 -> HDF5 /lors. Throws ParameterError for a name of no written format.
// `provenance` (provenance.hpp; empty: none) is recorded with the output.
std::unique_ptr<LorWriter> open_lor_writer(const std::string& path,
                                           const std::string& provenance = {});
std::unique_ptr<LorWriter> make_csv_lor_writer(const std::string& path,
                                               const std::string& provenance = {});
std::unique_ptr<LorWriter> make_hdf5_lor_writer(const std::string& path,
                                                const std::string& provenance = {});

// The /lors table of an HDF5 file being written: float64 (N, 7), chunked and extendible, with
// `columns` and `units`; shared by the LOR writer and the scanner model's writer.
class Hdf5LorTable {
  public:
    // `provenance`, if not empty, becomes the table's attribute of that name.
    explicit Hdf5LorTable(h5::File& file, const std::string& provenance = {});
    void write(const LorView& lors);
    void close() { table_.close(); }

  private:
    h5::Dataset table_;
    std::vector<double> rows_;
};

}  // namespace peptkit::core
