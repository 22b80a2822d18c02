// The cross-section of an analytic drum section, in the (x, y) plane and centred on the drum's
// axis: a circle, a regular polygon {n} or a regular star polygon {n/m}. Lengths in m, angles in
// rad.
//
// Outline. A polygon has n vertices at the circumradius R, vertex k at the angle
// theta_k = angle + 2 pi k / n from +y, counter-clockwise: v_k = R (-sin theta_k, cos theta_k).
// A star {n/m} (the figure drawn by joining every m-th of n points, 2 <= m < n/2; {5/2} is the
// pentagram) is walled by its outline, a simple polygon of 2n vertices: vertex 2k is tip k (at
// R, theta_k, a convex corner of interior angle pi (n - 2m) / n) and vertex 2k + 1 is the reflex
// inner vertex between tips k and k + 1, at theta_k + pi / n and radius
//     rho = R cos(pi m / n) / cos(pi (m - 1) / n)
// (the tip-to-tip chords of the star lie at the distance R cos(pi m / n) from the centre; two
// neighbouring ones meet on the bisector between their tips). For the pentagram rho / R =
// (3 - sqrt 5) / 2 = 1 / phi^2. Vertices run counter-clockwise; edge k joins vertex k to vertex
// k + 1 (mod V), and the free space lies on its left, on the side of its inward normal.
//
// Areas: circle pi R^2; polygon n/2 R^2 sin(2 pi / n); star n R rho sin(pi / n) (2n triangles
// centre-tip-inner vertex). The inradius, the distance from the centre to the nearest outline
// point, is R, R cos(pi / n) and rho (for a star the foot of the centre on a chord falls outside
// its edge, so the reflex vertex is the nearest point).
//
// Nearest outline points (nearest()): for a point p strictly inside, the local minima of the
// distance from p to the outline that are closer than `reach`: the foot of p on an edge, where
// it falls inside the edge (0 <= u < L along it) with p on the edge's inner side, and a reflex
// vertex, where it is the closest point of both its edges (p beyond the end of the edge before
// it and before the start of the edge after it). A convex corner is never a local minimum for an
// inside point: a point in a star's tip gets the feet on both its edges. Only minima that face p
// count: a foot on the line of an edge with p on its outer side is reached through the wall (it
// happens near a reflex corner of exterior angle under 90 degrees, {7/3} say, where p beside one
// edge lies beyond the other's line) and is no contact. For a point on or
// outside the outline (a sphere pushed through the wall), the one closest outline point, at a
// negative signed distance. Every hit carries a feature id, stable as p moves: edge k is k,
// vertex k is V + k; the circle is the one feature 0.
//
// Boundary convention: contains() and nearest() are strict: a point on the outline is outside.
// Both decide by the same arithmetic, so they always agree.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "peptkit/sim/drum_spec.hpp"

namespace peptkit::sim {

using Vec2 = Eigen::Vector2d;

// One nearest outline point of a query point p.
struct OutlinePoint {
    Vec2 point;       // m, on the outline
    Vec2 normal;      // unit, into the cross-section: (p - point) / distance when p is inside
    double distance;  // m, signed: > 0 for p inside, <= 0 on or outside the outline
    int feature;      // edge k: k, vertex k: vertex_count() + k, circle: 0
};

// A fixed-capacity list of outline points (no allocation in the contact loop).
struct OutlinePoints {
    static constexpr int capacity = 8;
    std::array<OutlinePoint, capacity> items;
    int size = 0;
    void clear() { size = 0; }
    // Adds a point; beyond the capacity the farthest one (largest distance) is dropped.
    void add(const OutlinePoint& q);
};

// What nearest() found: how many points it appended, and whether p is strictly inside.
struct NearestResult {
    int added = 0;
    bool inside = false;
};

class CrossSection {
  public:
    enum class Kind { circle, polygon, star };

    // Throws ParameterError: radius <= 0 (or not finite), n < 3, m < 2 or m >= n/2 for a star,
    // a non-finite angle.
    static CrossSection circle(double radius);
    static CrossSection polygon(int n, double circumradius, double angle);
    static CrossSection star(int n, int m, double circumradius, double angle);
    // From a scenario's section (circle, polygon, star; a mesh is a ParameterError). `where`
    // prefixes messages ("drum.section[1]").
    static CrossSection from_spec(const SectionSpec& spec, const std::string& where = "section");

    // Whether p lies strictly inside.
    bool contains(const Vec2& p) const;
    // Appends to out the nearest outline points of p (see the header comment): for p inside,
    // every local minimum of the distance closer than reach; for p on or outside, the closest
    // point. No allocation; points closer to the centre than inradius() - reach return at once.
    NearestResult nearest(const Vec2& p, double reach, OutlinePoints& out) const;
    // For a wall neighbour list (section_drum.hpp): the edges whose segment lies closer than
    // reach to p, as bits (edge k: bit k; a circle: bit 0; outlines of at most 32 edges); and
    // nearest() for a p known to be strictly inside, testing only the edges given: the same
    // points in the same order as nearest() whenever every edge within reach is among them.
    static constexpr int most_planned_edges = 32;
    std::uint32_t edges_within(const Vec2& p, double reach) const;
    NearestResult nearest_among(const Vec2& p, double reach, std::uint32_t edges,
                                OutlinePoints& out) const;
    // The closest outline point of any p (inside or not), with its signed distance.
    OutlinePoint closest(const Vec2& p) const;

    Kind kind() const { return kind_; }
    double area() const { return area_; }
    double circumradius() const { return circumradius_; }
    double inradius() const { return inradius_; }
    int n() const { return n_; }
    int m() const { return m_; }
    double angle() const { return angle_; }
    // Outline vertices, counter-clockwise (empty for a circle).
    int vertex_count() const { return static_cast<int>(vertex_.size()); }
    const std::vector<Vec2>& vertices() const { return vertex_; }
    bool reflex(int k) const { return reflex_[static_cast<std::size_t>(k)] != 0; }
    // How many feature ids there are: 1 for a circle, 2 V for a polygonal outline.
    int feature_count() const { return vertex_.empty() ? 1 : 2 * vertex_count(); }
    // The axis-aligned box of the outline.
    Vec2 bounds_min() const { return lo_; }
    Vec2 bounds_max() const { return hi_; }
    // Whether the two outlines are the same point set (equal vertices up to rounding, in any
    // starting order): no wall between two such sections.
    bool same_outline(const CrossSection& o) const;

  private:
    CrossSection() = default;
    void set_outline(std::vector<Vec2> vertices, std::vector<char> reflex);
    // The index of the edge whose angular range [v_k, v_k+1) about the centre holds p, -1 for
    // the centre itself.
    int sector_edge(const Vec2& p) const;
    // nearest()'s candidate minima of edge k, for d = p - v_k with u along and s across it and
    // u_prev along edge k - 1: its foot within reach, and the vertex k where it is reflex and
    // the closest point of both edges.
    void add_candidates(int k, const Vec2& d, double u, double s, double u_prev, double reach,
                        OutlinePoints& found) const;

    Kind kind_ = Kind::circle;
    int n_ = 0, m_ = 0;
    double angle_ = 0.0;
    double circumradius_ = 0.0, inradius_ = 0.0, area_ = 0.0;
    double surely_inside_ =
        0.0;                     // a radius a hair under the inradius: inside whatever the rounding
    std::vector<Vec2> vertex_;   // V
    std::vector<Vec2> tangent_;  // unit, edge k from v_k to v_k+1
    std::vector<Vec2> inward_;   // unit, the left normal of edge k
    std::vector<double> length_;
    std::vector<char> reflex_;
    Vec2 lo_ = Vec2::Zero(), hi_ = Vec2::Zero();
};

}  // namespace peptkit::sim
