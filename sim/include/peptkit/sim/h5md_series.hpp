// One time-dependent element of an H5MD file (H5MD 1.1, "time-dependent data"): a group holding
// `value` (T, row shape...), `time` (T) and `step` (T), grown by one row per record.
//
// Values and times are given in SI and written in the file's units: a value is multiplied by
// `scale` (units.hpp: m -> mm is 1e3) and carries the `unit` attribute ("mm", "mm ms-1", "J");
// times are written in ms. Chunks of `chunk_rows` records keep memory bounded whatever the
// length of the run.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"

namespace peptkit::sim {

class H5mdSeries {
  public:
    H5mdSeries(core::h5::File& file, const std::string& group,
               const std::vector<hsize_t>& row_shape, const std::string& unit, double scale,
               hsize_t chunk_rows = 256);
    // One record: `values` in SI, row_size() of them; time in s.
    void append(std::int64_t step, double time_s, std::span<const double> values);
    std::size_t row_size() const { return row_size_; }
    hsize_t records() const { return value_.rows(); }
    // Every record so far, as stored (values in the file's units, times in ms): for checkpoints,
    // which carry a run's records to the process that resumes it.
    struct Records {
        std::vector<double> values, times_ms;
        std::vector<std::int64_t> steps;
    };
    Records records_so_far() const;
    // Appends records as stored (from records_so_far() of an earlier process).
    void append_stored(const Records& r);
    // Closes the three datasets (checked).
    void close();

  private:
    core::h5::Dataset value_, time_, step_;
    double scale_;
    std::size_t row_size_;
    std::vector<double> scaled_;
};

}  // namespace peptkit::sim
