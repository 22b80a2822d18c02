// The axial sections of a drum as the outputs name them (/parameters/section_name,
// section_bounds; docs/formats.md) and as the measured filling needs them (bed_fill.hpp): each
// section's name, its z range in the drum frame, its volume and the signed distance from its
// side wall in its cross-section. SI units: m, m^3.
//
// The drum frame's z (drum_spec.hpp): an analytic drum's sections run from drum.z_start, while
// the engine places them from z = 0 (section_drum.hpp); a z shift commutes with the drum's
// rotation about z, so the two frames differ by z_drum = z_sim + axial_offset, axial_offset =
// z_start, applied only where positions are written (run.hpp). A mesh is in its own frame, the
// drum frame (axial_offset = 0); its sections are slabs of it, one after another along +z from
// its lowest z, each over its width (a lone section without a width: the whole mesh), and
// their widths must add up to the mesh's length along z within 1 um (an STL file stores single
// precision: 0.011 m comes back as 0.010999999940 m); a plane within 1 um of the mesh's
// vertices' height is put at it.
//
// Volumes: an analytic section's is its cross-section's area times its width; a mesh section's
// the mesh's volume between its planes (mesh_slab.hpp, exact for the polygonal walls). The side
// wall: an analytic section's outline (cross_section.hpp, closest()), a mesh section's outline
// in the plane halfway along it (MeshSlice).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/section_drum.hpp"

namespace peptkit::sim {

struct DrumSection {
    std::string name;
    double z_min = 0.0, z_max = 0.0;  // m, the drum frame
    double volume = 0.0;              // m^3
    // m: the signed distance of (x, y) from the section's side wall, > 0 inside.
    std::function<double(const Vec2&)> side_wall_distance;
};

struct DrumSections {
    std::vector<DrumSection> sections;
    double axial_offset = 0.0;  // m: z in the drum frame = z in the simulation + axial_offset
};

DrumSections drum_sections(const DrumSpec& spec, const SectionDrum& drum);
DrumSections drum_sections(const DrumSpec& spec, const MeshWalls& walls);

// The planes z_0 < z_1 < ... < z_C that bound the mesh sections of `spec` over `mesh`, which
// spans [z_lo, z_hi] along z: z_0 = z_lo, z_(i+1) = z_i + width_i, z_C = z_hi, a lone section
// without a width the whole mesh; a plane within 1 um of a height where the mesh has vertices
// is put there (the junction of a drum's mesh, 0 in the composite drum's rather than the 6e-11
// m that z_lo + width gives in single precision). Throws ParameterError (prefixed with
// `where`) unless the widths add up to z_hi - z_lo within 1 um.
std::vector<double> mesh_section_planes(const DrumSpec& spec, const TriangleMesh& mesh,
                                        const std::string& where);

}  // namespace peptkit::sim
