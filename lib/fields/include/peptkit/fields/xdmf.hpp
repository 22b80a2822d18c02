// The .xdmf file beside a fields file, with which ParaView (or VisIt) opens the 3D fields as
// cell data on a uniform grid in mm.
//
// XDMF (www.xdmf.org, "XDMF Model and Format"; version 3, which ParaView's Xdmf3 and Xdmf2
// readers both open): a 3DCoRectMesh topology whose Dimensions are the point counts listed
// slowest first, "nz+1 ny+1 nx+1", and an ORIGIN_DXDYDZ geometry whose origin and spacing
// are listed in the same order, z, y, x. An attribute's array is read with its last index
// fastest and that index running along x. The fields file stores its fields as (nx, ny, nz),
// z fastest (grid.hpp), which a reader would lay along x; so write_xdmf_arrays() stores a copy
// of each 3D field as (nz, ny, nx) (x fastest) under /xdmf/, and the .xdmf refers to those
// ("OUT.h5:/xdmf/occupancy", the HDF5 file by its name relative to the .xdmf). Checked with
// VTK's vtkXdmfReader and vtkXdmf3Reader: cell (i, j, k) holds the value of cell (i, j, k) at
// the centre origin + (i + 0.5, j + 0.5, k + 0.5) * spacing.
//
// Attributes: occupancy, speed, phi_small and occupancy_NAME per species (Scalar), velocity
// (Vector, 3 components), all Center="Cell".
#pragma once

#include <string>

#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/fields/field_set.hpp"

namespace peptkit::fields {

// OUT.h5 -> OUT.xdmf (the extension replaced; added if there is none).
std::string xdmf_path_for(const std::string& h5_path);

// Writes the x-fastest copies of the 3D fields the .xdmf reads, /xdmf/FIELD (write_fields()
// does this for every fields file).
void write_xdmf_arrays(core::h5::File& file, const FieldSet& fields);

// The XML describing `fields`, stored in the HDF5 file `h5_reference` (the name the .xdmf
// gives it, relative to the .xdmf's folder).
std::string xdmf_text(const FieldSet& fields, const std::string& h5_reference);

// Writes `xdmf_path` (atomically) for the fields stored in `h5_path` (a fields file written
// with `fields`), naming the HDF5 file relative to the .xdmf's folder. Throws OutputError.
void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, const FieldSet& fields);

}  // namespace peptkit::fields
