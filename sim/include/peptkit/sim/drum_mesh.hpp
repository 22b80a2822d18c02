// The triangle mesh of an analytic drum (scenario.hpp's DrumSpec with solid end walls): the
// walls of the free space, so a drum of circles, polygons and stars can be run through the
// general mesh walls (mesh_walls.hpp) or shipped as an STL file (stl_file.hpp).
//
// Cross-sections, in the plane z = const, angles from +y counter-clockwise about +z:
//  - regular polygon {n}: n vertices at the circumradius R, the first at `angle`;
//  - star {n/m}: 2n vertices, n tips at R (the first at `angle`) and between them n reflex
//    vertices at R cos(pi m / n) / cos(pi (m - 1) / n) (the inner corners of the star polygon;
//    {5/2}: 0.382 R);
//  - circle: the polygon of `circle_segments` sides inscribed in it (so its area is
//    n/2 R^2 sin(2 pi / n), below pi R^2 by 1 - sin(2 pi/n) n / (2 pi): 0.04 % for n = 128).
// Sections follow one another along +z from drum.z_start (0 unless given), each over its width:
// the mesh is in the drum frame.
//
// Surfaces, every triangle's normal pointing out of the free space:
//  - each section's side wall: one planar strip per outline edge, cut into triangles between
//    the points its two ends share with the neighbouring surfaces;
//  - the end caps at z = z_start and z = z_start + L (L the sum of widths): a fan from the axis;
//  - at each junction of two different sections A (below) and B (above): the part of A outside
//    B (the roof of A, normal +z) and the part of B outside A (the floor of B, normal -z). All
//    outlines
//    are star-shaped about the axis, so between two consecutive polar angles taken from both
//    outlines' vertices and their crossings each outline is one straight segment and one lies
//    outside the other: the region between them is a convex quadrilateral (or a triangle where
//    they meet), cut in two.
// The surfaces share their vertices exactly (no T-junctions): the mesh is closed and
// consistently oriented (TriangleMesh::check_closed), its volume that of the polygonal drum.
#pragma once

#include <vector>

#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/triangle_mesh.hpp"

namespace peptkit::sim {

// Throws ParameterError for a periodic drum (it has no end walls), a mesh section, no section,
// or an impossible one (n < 3, a star with m outside [2, n/2), R or width not positive,
// circle_segments < 3).
TriangleMesh drum_mesh(const DrumSpec& spec, int circle_segments = 128);

// The z of the section ends, m: z_start, z_start + w0, z_start + w0 + w1, ..., z_start + L
// (section_count + 1 values).
std::vector<double> drum_section_planes(const DrumSpec& spec);

}  // namespace peptkit::sim
