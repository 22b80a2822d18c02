// A closed triangle mesh (triangle_mesh.hpp) cut by planes z = const: the volume of its inside
// below a plane, and its outline in a plane. Metres. For the sections of a mesh drum
// (drum_sections.hpp): their volumes and the side wall of each, halfway along it.
//
// Volume below z = c. The divergence theorem over the part of the inside below the plane, with
// the field F = (x, 0, 0) (div F = 1), whose flux through the cut (normal +z) is zero:
//     V(c) = integral over the surface below c of x n_x dA
//          = sum over the triangles, each clipped to z < c (a polygon P, fanned into triangles
//            t = (a, b, d)), of A_x(t) (a_x + b_x + d_x) / 3,
// A(t) = (b - a) x (d - a) / 2 the triangle's vector area, the integral of x over a triangle
// being its area times its centroid's x. Exact for a closed mesh (up to rounding); the sign is
// taken from the mesh's orientation (its signed volume), so inward normals give the same answer.
//
// Outline at z = c: each triangle with corners on both sides of the plane (a corner counts as
// above when z >= c, so a corner on the plane belongs to one side) cut along the plane: a
// segment between the points where its two crossing edges meet the plane. The segments of a
// closed mesh close into the outline of the cross-section. A point (x, y) is inside when a ray
// from it along +x crosses the segments an odd number of times (the crossing-number test); its
// signed distance is the distance to the nearest segment, > 0 inside.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "peptkit/sim/triangle_mesh.hpp"

namespace peptkit::sim {

// m^3: the volume of the inside of the closed `mesh` below the plane z = c.
double mesh_volume_below(const TriangleMesh& mesh, double c);

class MeshSlice {
  public:
    // The outline of the closed `mesh` in the plane z = c.
    MeshSlice(const TriangleMesh& mesh, double c);

    // m, > 0 inside the outline, <= 0 on or outside it; the distance to the nearest segment.
    double signed_distance(const Eigen::Vector2d& p) const;
    bool contains(const Eigen::Vector2d& p) const;
    const std::vector<std::array<Eigen::Vector2d, 2>>& segments() const { return segments_; }

  private:
    std::vector<std::array<Eigen::Vector2d, 2>> segments_;
};

}  // namespace peptkit::sim
