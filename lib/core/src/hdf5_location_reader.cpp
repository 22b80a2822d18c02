// Locations from HDF5: dataset /locations (N, >= 4), columns named by its `columns` attribute.
#include <array>
#include <cmath>

#include "integer_value.hpp"
#include "peptkit/core/csv_header.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/location_formats.hpp"
#include "peptkit/core/time_order.hpp"

namespace peptkit::core {

namespace {

class Hdf5LocationReader final : public LocationReader {
  public:
    explicit Hdf5LocationReader(const std::string& path) : name_(path) {
        file_ = h5::File::open(path);
        table_ = h5::Dataset::open(file_, "/locations");
        if (table_.rank() != 2 || table_.shape()[1] < 4) {
            throw InputError::in_file(
                path, "/locations must have shape (N, >= 4), found " + table_.shape_text());
        }
        const H5T_class_t c = table_.type_class();
        if (c != H5T_FLOAT && c != H5T_INTEGER) {
            throw InputError::in_file(path, "/locations must hold numbers");
        }
        width_ = table_.shape()[1];
        map_columns(table_.string_attribute("columns"));
    }

    std::size_t read(LocationBlock& out, std::size_t max_locations) override {
        const hsize_t n = std::min<hsize_t>(max_locations, table_.rows() - next_);
        if (n == 0) return 0;
        buffer_.resize(n * width_);
        table_.read_rows(next_, n, buffer_.data());
        // The block's columns sized once and filled by index (a push_back per column and row
        // cost more than the file's read); cut back to what was there on an error.
        const std::size_t base = out.size();
        out.resize(base + static_cast<std::size_t>(n));
        for (hsize_t i = 0; i < n; ++i) {
            const double* r = &buffer_[i * width_];
            const double t = r[column_[0]], x = r[column_[1]], y = r[column_[2]], z = r[column_[3]];
            const double e = column_[4] >= 0 ? r[column_[4]] : 0.0;
            std::string problem = times_.check(t);
            if (problem.empty() &&
                !(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(e))) {
                problem = "NaN or infinite value in a location";
            }
            std::int32_t label = 0, size = 0;
            if (problem.empty() && column_[5] >= 0) {
                problem = read_integer_value("label", r[column_[5]], -1, label);
            }
            if (problem.empty() && column_[6] >= 0) {
                problem = read_integer_value("cluster_size", r[column_[6]], 0, size);
            }
            if (!problem.empty()) {
                out.resize(base);
                throw InputError::in_file(
                    name_, "/locations row " + std::to_string(next_ + i) + ": " + problem);
            }
            const std::size_t k = base + static_cast<std::size_t>(i);
            out.t[k] = t;
            out.x[k] = x;
            out.y[k] = y;
            out.z[k] = z;
            out.error[k] = e;
            out.label[k] = label;
            out.cluster_size[k] = size;
        }
        next_ += n;
        return static_cast<std::size_t>(n);
    }
    std::uint64_t done() const override { return next_; }
    std::uint64_t total() const override { return table_.rows(); }
    const std::string& name() const override { return name_; }
    bool has_labels() const override { return column_[5] >= 0; }
    std::uint64_t locations_left() const override { return table_.rows() - next_; }

  private:
    // t, x, y, z[, error] by the `columns` attribute when it names them (label and
    // cluster_size too), else in that order.
    void map_columns(const std::string& names) {
        const std::array<const char*, 7> wanted{"t",     "x",     "y",           "z",
                                                "error", "label", "cluster_size"};
        if (names.empty()) {
            for (int k = 0; k < 5; ++k) column_[k] = k < static_cast<int>(width_) ? k : -1;
            return;
        }
        const CsvHeader header(names);
        if (header.size() != width_) {
            throw InputError::in_file(
                name_, "/locations: its columns attribute names " + std::to_string(header.size()) +
                           " columns, the dataset has " + std::to_string(width_));
        }
        for (std::size_t k = 0; k < wanted.size(); ++k) column_[k] = header.find(wanted[k]);
        if (column_[0] < 0 || column_[1] < 0 || column_[2] < 0 || column_[3] < 0) {
            throw InputError::in_file(
                name_, "/locations: its columns attribute '" + names + "' does not name t,x,y,z");
        }
    }

    std::string name_;
    h5::File file_;
    h5::Dataset table_;
    hsize_t width_ = 0;
    hsize_t next_ = 0;
    std::array<int, 7> column_{0, 1, 2, 3, 4, -1, -1};
    std::vector<double> buffer_;
    TimeOrder times_;
};

}  // namespace

std::unique_ptr<LocationReader> open_hdf5_location_reader(const std::string& path) {
    return std::make_unique<Hdf5LocationReader>(path);
}

}  // namespace peptkit::core
