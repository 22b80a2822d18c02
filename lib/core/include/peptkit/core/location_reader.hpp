// Reading locations files in chunks (pept-locate's output; the input of pept-fields, of
// `sim-tracer score`, and, as tracks, of `sim-tracer lors`).
//
// - CSV (.csv, .txt): a header line naming the columns, then one location per line; comma or
//   white-space separated; blank lines and lines starting with '#' are ignored. The columns are
//   found by name, in any order and case: t, x, y, z are needed, error is read if present (else
//   0), label and cluster_size too (whole numbers; else 0), others are ignored; every row has as
//   many fields as the header names.
// - HDF5 (.h5, .hdf5): dataset /locations (N, >= 4); its `columns` attribute names the columns
//   (as in CSV); without it they are t, x, y, z[, error] in that order.
// Readers stream (memory bounded whatever the file size) and check every value: a bad number,
// a wrong column count, a value that is not finite or a time going backwards ends with an
// InputError naming the file and the line (or row).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "peptkit/core/location_block.hpp"

namespace peptkit::core {

class LocationReader {
  public:
    virtual ~LocationReader() = default;
    // Appends at most `max_locations` locations to `out`; returns how many, 0 at the end.
    virtual std::size_t read(LocationBlock& out, std::size_t max_locations) = 0;
    // For progress reports: bytes (or rows) consumed so far and in all (0 when unknown).
    virtual std::uint64_t done() const = 0;
    virtual std::uint64_t total() const = 0;
    // The file's name, for messages.
    virtual const std::string& name() const = 0;
    // Whether the file has a label column (known once the header is read: after open for
    // HDF5, after the first read() for CSV).
    virtual bool has_labels() const = 0;
    // The locations still to read when the file states their number (HDF5: the rows left),
    // else 0 (CSV): a hint for reserving memory, not a promise.
    virtual std::uint64_t locations_left() const { return 0; }
};

// By the file's extension (location_formats.hpp). Throws InputError for other names and
// unreadable files.
std::unique_ptr<LocationReader> open_location_reader(const std::string& path);
// The CSV reader over text in memory (tests, fuzzing); `name` is used in messages.
std::unique_ptr<LocationReader> make_csv_location_reader_from_memory(std::string name,
                                                                     std::string_view contents);

// Reads a whole locations file (small files, tests).
LocationBlock read_all_locations(const std::string& path);
LocationBlock read_all_locations(LocationReader& reader);

}  // namespace peptkit::core
