#include "peptkit/sim/h5md_series.hpp"

#include <numeric>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/units.hpp"

namespace peptkit::sim {

H5mdSeries::H5mdSeries(core::h5::File& file, const std::string& group,
                       const std::vector<hsize_t>& row_shape, const std::string& unit, double scale,
                       hsize_t chunk_rows)
    : scale_(scale),
      row_size_(std::accumulate(row_shape.begin(), row_shape.end(), std::size_t{1},
                                std::multiplies<>())) {
    value_ = core::h5::Dataset::create_rows<double>(file, group + "/value", row_shape, chunk_rows);
    if (!unit.empty()) value_.set_attribute("unit", unit);
    time_ = core::h5::Dataset::create_rows<double>(file, group + "/time", {}, chunk_rows);
    time_.set_attribute("unit", "ms");
    step_ = core::h5::Dataset::create_rows<std::int64_t>(file, group + "/step", {}, chunk_rows);
}

void H5mdSeries::append(std::int64_t step, double time_s, std::span<const double> values) {
    if (values.size() != row_size_) {
        throw core::ParameterError("H5MD series " + value_.path() + ": a record holds " +
                                   std::to_string(row_size_) + " values, got " +
                                   std::to_string(values.size()));
    }
    scaled_.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) scaled_[i] = values[i] * scale_;
    value_.append(std::span<const double>(scaled_));
    const double t = time_s * ms_per_s;
    time_.append(std::span<const double>(&t, 1));
    step_.append(std::span<const std::int64_t>(&step, 1));
}

H5mdSeries::Records H5mdSeries::records_so_far() const {
    Records r;
    r.values = value_.read_all<double>();
    r.times_ms = time_.read_all<double>();
    r.steps = step_.read_all<std::int64_t>();
    return r;
}

void H5mdSeries::append_stored(const Records& r) {
    if (r.times_ms.size() != r.steps.size() || r.values.size() != r.steps.size() * row_size_) {
        throw core::ParameterError("H5MD series " + value_.path() +
                                   ": stored records of another shape");
    }
    if (r.steps.empty()) return;
    value_.append(std::span<const double>(r.values));
    time_.append(std::span<const double>(r.times_ms));
    step_.append(std::span<const std::int64_t>(r.steps));
}

void H5mdSeries::close() {
    value_.close();
    time_.close();
    step_.close();
}

}  // namespace peptkit::sim
