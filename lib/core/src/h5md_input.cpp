// An H5MD time series opened for reading, shapes and units checked (h5md_input.hpp).
#include "peptkit/core/h5md_input.hpp"

#include "peptkit/core/error.hpp"
#include "peptkit/core/resource_limits.hpp"

namespace peptkit::core {

void check_h5md_unit(const h5::Dataset& dataset, const std::string& want) {
    const std::string unit = dataset.string_attribute("unit");
    if (!unit.empty() && unit != want) {
        throw InputError::in_file(dataset.file_name(), dataset.path() + " has unit '" + unit +
                                                           "', expected '" + want + "'");
    }
}

H5mdSeriesShape open_h5md_series(const h5::File& file, const std::string& group,
                                 const std::string& unit) {
    H5mdSeriesShape s;
    for (const char* part : {"/value", "/time"}) {
        if (!file.has(group + part)) {
            throw InputError::in_file(file.file_name(), "no dataset " + group + part +
                                                            " (the H5MD layout of sim-tracer "
                                                            "run, docs/formats.md)");
        }
    }
    s.value = h5::Dataset::open(file, group + "/value");
    s.time = h5::Dataset::open(file, group + "/time");
    const auto& vs = s.value.shape();
    if (vs.size() != 3 || vs[2] != 3) {
        throw InputError::in_file(
            file.file_name(),
            s.value.path() + " must have shape (T, N, 3), found " + s.value.shape_text());
    }
    if (s.time.shape().size() != 1 || s.time.shape()[0] != vs[0]) {
        throw InputError::in_file(file.file_name(), s.time.path() + " must have shape (" +
                                                        std::to_string(vs[0]) + "), found " +
                                                        s.time.shape_text());
    }
    // Frames are read a few at a time: the file must hold what it declares, and memory a frame
    // (and a value per particle, which readers keep, even of a file without frames).
    s.value.check_declared_size(1, sizeof(double));
    s.time.check_declared_size(1, sizeof(double));
    checked_count({file.file_name(), s.value.path() + " " + s.value.shape_text(), "particles"},
                  vs[1], 0, unknown_size, 3 * sizeof(double));
    check_h5md_unit(s.value, unit);
    check_h5md_unit(s.time, "ms");
    s.frames = vs[0];
    s.particles = vs[1];
    return s;
}

}  // namespace peptkit::core
