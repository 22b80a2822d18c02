// The fields file pept-fields writes (docs/formats.md, "Fields"), and its reader.
//
// Layout (every number float64 unless stated; `unit` attributes "mm", "ms", "mm ms-1" or "1"):
//
//   /grid                 attributes origin (3, mm: the corner of cell 0), spacing (3, mm),
//                         shape (3, uint64: cells along x, y, z), unit "mm"
//   /fields               attributes species (strings, in order; the first is the small one),
//                         weight ("tracer_time" or "solid_volume"), outside_fraction (1: the
//                         fraction of the weight outside the grid)
//   /fields/occupancy     (nx, ny, nz), unit "1", with the attribute provenance (core's
//                         provenance.hpp): the main dataset
//   /fields/velocity      (nx, ny, nz, 3), unit "mm ms-1", components "x,y,z"; NaN: no data
//   /fields/speed         (nx, ny, nz), unit "mm ms-1"; NaN: no data
//   /fields/phi_small     (nx, ny, nz), unit "1", with two species; NaN: no data
//   /fields/species/NAME/occupancy   (nx, ny, nz), unit "1": each species' own occupancy
//   /projections/PLANE    PLANE xy (summed along z), zy (along x), xz (along y); the group has
//                         the attributes axes ("x,y", "z,y" or "x,z": which spatial axis each
//                         array axis is, in order), origin, spacing, shape (3 each, x, y, z:
//                         the projection's grid, one cell along the summed axis spanning the
//                         whole grid), unit "mm", species, outside_fraction; and the datasets
//                         of /fields with the two axes of `axes`: xy (nx, ny), zy (nz, ny),
//                         xz (nx, nz); velocity (n0, n1, 3) keeps its components x, y, z
//   /profiles/AXIS        AXIS x, y or z (summed over the other two): as a projection, with
//                         axes "x", "y" or "z" and 1-D datasets (nx), (ny) or (nz)
//   /indices              attributes lacey, lacey_particles_per_sample,
//                         intensity_of_segregation (each 1 value, dimensionless; absent when
//                         not computed); dataset axial_centre_of_mass (one per species, mm,
//                         along z) with the attributes unit "mm", axis "z", species
//   /xdmf/FIELD           the 3D fields again, as (nz, ny, nx[, 3]) (x fastest), the order in
//                         which XDMF readers take them (xdmf.hpp); FIELD occupancy, velocity,
//                         speed, phi_small, occupancy_NAME
//
// A projection or profile comes in as a FieldSet on its own grid (the 3D grid with one cell
// along the summed axes); the writer stores its cells along the axes named and the reader
// rebuilds the same FieldSet. The file is written to a temporary name and renamed when
// complete (core's hdf5_output.hpp). Units: mm, ms, mm/ms.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/fields/cell_sums.hpp"
#include "peptkit/fields/field_set.hpp"

namespace peptkit::fields {

// The scalar indices of a run (computed by the caller, mixing.hpp); an empty one is not stored.
struct FieldIndices {
    std::optional<double> lacey;                       // Lacey mixing index M (1 mixed, 0 not)
    std::optional<double> lacey_particles_per_sample;  // n in the random-mixture variance
    std::optional<double> intensity_of_segregation;    // Danckwerts' I (0 mixed, 1 segregated)
    std::vector<double> axial_centre_of_mass;          // mm along z, per species; or empty
    // The free surface's inclination from the horizontal (flowing_layer.hpp, from the x-y
    // projection), degrees: positive when the flowing layer descends towards +x, negative
    // towards -x; absent without velocities.
    std::optional<double> flowing_layer_angle;
};

// Everything a fields file holds.
struct FieldsFile {
    FieldSet fields;                              // over the 3D grid
    std::map<std::string, FieldSet> projections;  // by plane: "xy", "zy", "xz"
    std::map<std::string, FieldSet> profiles;     // by axis: "x", "y", "z"
    FieldIndices indices;
    WeightKind kind = WeightKind::tracer_time;
    std::string provenance;  // stored as /fields/occupancy's attribute `provenance`
};

// The spatial axes (0 x, 1 y, 2 z) of a projection's array, in array order: "xy" {0, 1},
// "zy" {2, 1}, "xz" {0, 2}; of a profile's: "x" {0}, "y" {1}, "z" {2}. Throws ParameterError
// for another name.
std::vector<int> projection_axes(const std::string& plane);
std::vector<int> profile_axes(const std::string& axis);

// "tracer_time" or "solid_volume".
const char* weight_kind_name(WeightKind kind);

// Writes `content` to `path` atomically. Throws ParameterError for inconsistent content (an
// array whose size does not fit its grid, an unknown plane or axis, a projection whose grid is
// not the 3D grid collapsed along its summed axis, a species name that is empty or holds '/'),
// OutputError if the file cannot be written; nothing is left at `path` then.
void write_fields_file(const std::string& path, const FieldsFile& content);

// The same into an open file (for files that add to the layout, such as compare's DIFF.h5).
void write_fields(core::h5::File& file, const FieldsFile& content);

// Reads a fields file. /grid, /fields and /fields/occupancy are required; the other fields,
// the projections, profiles and indices are read when present (an absent field is an empty
// vector). Throws InputError naming the file and the dataset for a missing or malformed part
// (a dataset of the wrong shape or type, a grid attribute missing or out of range).
FieldsFile read_fields_file(const std::string& path);
FieldsFile read_fields(const core::h5::File& file);

}  // namespace peptkit::fields
