// Every map of a fields file from one set of cell sums: the fields over the 3D grid, the three
// 2D projections ("xy", "zy", "xz": one axis summed, projection.hpp) and the three 1D profiles
// ("x", "y", "z": two axes summed), each derived from its own totals (derive_fields.hpp). The
// indices and the provenance are left for the caller.
#pragma once

#include "peptkit/fields/cell_sums.hpp"
#include "peptkit/fields/derive_fields.hpp"
#include "peptkit/fields/fields_file.hpp"

namespace peptkit::fields {

FieldsFile field_maps(const CellSums& sums, const DeriveOptions& options = {});

}  // namespace peptkit::fields
