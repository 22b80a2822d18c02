// What the readers of H5MD files share (H5MD 1.1, "time-dependent data", as `sim-tracer run`
// writes them, docs/formats.md): a time series of particle vectors, GROUP/value (T, N, 3) and
// GROUP/time (T), opened with its shapes and units checked. Used by the track reader
// (h5md_track_reader.cpp) and by pept-fields' tracer and snapshot readers.
//
// Units: an H5MD element carries the `unit` attribute (H5MD's own name; peptkit's other
// datasets say `units`, docs/formats.md); a dataset without it is taken to be in the unit
// expected, one with another unit is refused.
#pragma once

#include <cstddef>
#include <string>

#include "peptkit/core/hdf5/dataset.hpp"

namespace peptkit::core {

struct H5mdSeriesShape {
    h5::Dataset value, time;
    std::size_t frames = 0, particles = 0;  // T and N
};

// GROUP/value (T, N, 3) in `unit` and GROUP/time (T) in ms. Throws InputError naming the file
// and what is missing or of the wrong shape or unit.
H5mdSeriesShape open_h5md_series(const h5::File& file, const std::string& group,
                                 const std::string& unit);
// A dataset's `unit` attribute, when present, must be `want` (InputError otherwise).
void check_h5md_unit(const h5::Dataset& dataset, const std::string& want);

}  // namespace peptkit::core
