// A triangle mesh in metres: shared (welded) vertices, triangles as three vertex indices, and the
// adjacency a wall contact needs: the edges, each edge's triangles and each vertex's triangles.
//
// Welding merges vertices with exactly equal coordinates (bit for bit, with +0 == -0): no
// tolerance, so a mesh whose neighbouring triangles repeat each corner exactly (as every STL
// exporter does, and drum_mesh.hpp) comes out connected, while two corners 1e-12 m apart stay
// two vertices. The welded vertices are numbered in the order the triangles first use them
// (unused ones are dropped), so a mesh written to a file and read back has the same numbering.
//
// Checks on construction (InputError naming the source file): every coordinate finite, every
// index in range, no degenerate triangle (two corners the same vertex, or an area below 1e-12
// of the square of its longest edge: all three corners on one line). A closed surface (every
// edge in exactly two triangles, run in opposite directions by them: watertight and
// consistently oriented) is checked separately, by check_closed(), as only walls need it.
//
// The normal of triangle (a, b, c) is (b - a) x (c - a) / |...|: counter-clockwise corners seen
// from the side it points to. The enclosed volume is V = 1/6 sum a . (b x c) (the divergence
// theorem with F = x / 3), positive when the normals point outwards.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

// Whether the triangle (a, b, c) has no area: twice its area below 1e-12 of the square of its
// longest edge (so also when two corners coincide).
bool degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

class TriangleMesh {
  public:
    using Triangle = std::array<std::int32_t, 3>;  // vertex indices, counter-clockwise
    using Edge = std::array<std::int32_t, 2>;      // vertex indices, the lower one first

    TriangleMesh() = default;
    // Welds the vertices, checks and builds the adjacency. `source` names the mesh in messages
    // (the file it was read from, or a description). Throws InputError.
    TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles, std::string source);
    // From a triangle soup: three corners per triangle, as an STL file stores them.
    static TriangleMesh from_corners(const std::vector<std::array<Vec3, 3>>& corners,
                                     std::string source);

    const std::string& source() const { return source_; }
    const std::vector<Vec3>& vertices() const { return vertices_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const std::vector<Edge>& edges() const { return edges_; }
    std::size_t vertex_count() const { return vertices_.size(); }
    std::size_t triangle_count() const { return triangles_.size(); }
    std::size_t edge_count() const { return edges_.size(); }

    const Vec3& corner(std::size_t t, int k) const { return vertices_[triangles_[t][k]]; }
    // The edge from corner k to corner k + 1 (mod 3) of triangle t.
    std::int32_t triangle_edge(std::size_t t, int k) const { return triangle_edges_[t][k]; }
    // The triangles holding edge e / vertex v, in increasing order.
    std::span<const std::int32_t> edge_triangles(std::size_t e) const;
    std::span<const std::int32_t> vertex_triangles(std::size_t v) const;

    Vec3 unit_normal(std::size_t t) const;
    // m^3, 1/6 sum a . (b x c): the enclosed volume, negative if the normals point inwards.
    double signed_volume() const;
    Vec3 bounds_min() const;
    Vec3 bounds_max() const;

    // Whether every edge is in exactly two triangles that run it in opposite directions.
    bool is_closed() const;
    // Throws InputError naming the source and one offending edge (its two corners, m) unless
    // is_closed().
    void check_closed() const;

  private:
    std::string source_;
    std::vector<Vec3> vertices_;
    std::vector<Triangle> triangles_;
    std::vector<Edge> edges_;
    std::vector<std::array<std::int32_t, 3>> triangle_edges_;
    std::vector<std::int32_t> edge_offsets_, edge_tris_;      // CSR: edge -> triangles
    std::vector<std::int32_t> vertex_offsets_, vertex_tris_;  // CSR: vertex -> triangles
};

}  // namespace peptkit::sim
