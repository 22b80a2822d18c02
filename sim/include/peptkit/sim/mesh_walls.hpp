// Walls given as a closed triangle mesh (triangle_mesh.hpp; from an STL file or drum_mesh.hpp):
// the general geometry for any rig (mills, mixers, kilns). Satisfies WallShape
// (wall_contact.hpp). Metres, the drum frame; the free space is the inside of the mesh.
//
// Contacts. For every triangle closer to the sphere's centre c than its radius r, the closest
// point of the triangle (C. Ericson, Real-Time Collision Detection, 2005, section 5.1.5: the
// Voronoi regions of its vertices, edges and face), classified by its barycentric weights as
// the face's interior, an edge or a vertex (a weight below 1e-9 counts as zero, and a point on
// an edge within 1e-9 of its length from an end as that vertex, both computed from the edge's
// own two vertices so that all its triangles agree). Then:
//  - a face point always counts;
//  - an edge or vertex point counts only if every triangle sharing that edge or vertex has that
//    same feature as its closest point: c lies in the feature's own Voronoi region, past a
//    ridge or a reflex corner. It counts once (reported by the lowest-numbered such triangle).
// So a sphere over the seam of two coplanar triangles gets one contact, a sphere in a valley
// touching both faces two (two face points), a sphere on a ridge or a reflex corner one. The
// normal is (c - point) / |c - point| (the face's inward normal if c is on the wall), the
// overlap r - |c - point|. Feature ids are stable: a face is its triangle's index t, an edge
// T + e, a vertex T + E + v (T triangles, E edges, as in the mesh).
//
// A centre outside the mesh (a sphere pushed through the wall) by a signed distance: the deepest
// of the contacts above (the nearest point of the whole surface, when closer than r, is one of
// the local minima; the first of equals), its feature, and the sign of (c - point) . N with N
// the feature's angle-weighted pseudo-normal into the free space (J. A. Baerentzen and H. Aanaes,
// "Signed distance computation using the angle weighted pseudonormal", IEEE TVCG 11 (2005) 243):
// a face's normal; an edge's the sum of its two faces' normals; a vertex's the sum over its
// triangles of the normal times the triangle's angle at it. For the nearest point of a closed,
// consistently oriented mesh the sign is exact: negative outside. Such a centre gets one
// contact, that feature: normal (point - c) / |point - c|, back inside, overlap r + |c - point|.
// The other triangles in reach are dropped: the centre is behind some of them too (past the
// pentagon's floor at the composite drum's junction it is also behind the pentagram's side
// wall), and their contacts would push it further out or sideways. Before, the unsigned
// distance gave the crossed face the normal (c - point) / |c - point|, now pointing out of the
// drum, and r - |c - point|: it pushed the sphere further out. A centre farther than r outside
// touches nothing; at the surface (distance 0) it counts as inside. The contacts of centres
// inside are as above, bit for bit.
//
// Search: a uniform grid of cubic cells over the mesh's box grown by max_radius; each cell
// lists every triangle that comes within max_radius of it (tested conservatively: within
// max_radius + half the cell's diagonal of its centre). A sphere with r <= max_radius then
// tests only the triangles of the one cell holding its centre, with no allocation; a larger r
// tests every triangle (correct, slow). The cell is 2 max_radius (the largest particle's
// diameter) unless the caller sets it, enlarged if the grid would exceed 2^22 cells.
//
// Inside: the generalised winding number (A. Jacobson, L. Kavan, O. Sorkine-Hornung, "Robust
// inside-outside segmentation using generalized winding numbers", SIGGRAPH 2013): the sum of the
// triangles' solid angles seen from c (A. Van Oosterom, J. Strackee, IEEE Trans. Biomed. Eng.
// 30, 1983: tan(Omega/2) = a . (b x c) / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|)) over
// 4 pi: 1 inside, 0 outside, with no special case for rays through edges or vertices; O(T) per
// call (for seeding and checks, not the contact loop). Volume by the divergence theorem. A mesh
// whose normals all point inwards is accepted (its orientation is read from the volume's sign).
//
// Sections: one by default; set_section_planes() splits the drum by z (as drum_section_planes()
// of drum_mesh.hpp gives for a drum's sections).
#pragma once

#include <cstdint>
#include <vector>

#include "peptkit/sim/triangle_mesh.hpp"
#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

class MeshWalls {
  public:
    // Throws InputError (naming the mesh's source) unless the mesh is closed and consistently
    // oriented, ParameterError unless max_radius > 0 and cell_size >= 0 (0: 2 max_radius).
    MeshWalls(TriangleMesh mesh, double max_radius, double cell_size = 0.0);

    int contacts(const Vec3& c, double r, WallContacts& out) const;
    bool contains(const Vec3& c) const;
    // The generalised winding number at c (1 inside, 0 outside, 1/2 on the surface).
    double winding_number(const Vec3& c) const;
    double volume() const { return volume_; }
    Vec3 bounds_min() const { return lo_; }
    Vec3 bounds_max() const { return hi_; }
    double periodic_length() const { return 0.0; }
    int section_count() const;
    int section_of(const Vec3& c) const;

    // Sections by z: planes z_0 < z_1 < ... < z_k give k sections, [z_i, z_i+1); a point below
    // z_1 is in section 0, from z_(k-1) up in section k - 1. Throws ParameterError unless at least
    // two planes, increasing.
    void set_section_planes(std::vector<double> z);

    const TriangleMesh& mesh() const { return mesh_; }
    double cell_size() const { return cell_; }
    std::int64_t face_feature(std::size_t t) const { return static_cast<std::int64_t>(t); }
    std::int64_t edge_feature(std::size_t e) const {
        return static_cast<std::int64_t>(mesh_.triangle_count() + e);
    }
    std::int64_t vertex_feature(std::size_t v) const {
        return static_cast<std::int64_t>(mesh_.triangle_count() + mesh_.edge_count() + v);
    }

  private:
    // The closest point of triangle t to c and its feature (kind 0 face, 1 edge, 2 vertex; the
    // index of the triangle, edge or vertex).
    struct Closest {
        Vec3 point;
        int kind;
        std::int32_t index;
    };
    Closest closest(std::size_t t, const Vec3& c) const;
    // Adds the contact of triangle t with the sphere if it counts; whether it did.
    bool contact_with(std::size_t t, const Vec3& c, double r, WallContacts& out) const;
    std::int64_t cell_of(const Vec3& c) const;  // -1 outside the grid

    TriangleMesh mesh_;
    double volume_ = 0.0;
    double inward_ = -1.0;  // the sign turning a triangle's normal into the free space
    Vec3 lo_, hi_;
    double max_radius_, cell_;
    Vec3 grid_lo_;
    std::int64_t nx_ = 1, ny_ = 1, nz_ = 1;
    std::vector<std::int32_t> cell_offsets_, cell_tris_;  // CSR: cell -> triangles
    std::vector<Vec3> pseudo_normal_;  // by feature id, into the free space (unit for a face)
    std::vector<double> section_planes_;
};

static_assert(WallShape<MeshWalls>);

}  // namespace peptkit::sim
