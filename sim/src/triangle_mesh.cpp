#include "peptkit/sim/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

std::string point_text(const Vec3& p) {
    return "(" + core::format_g(p.x(), 10) + ", " + core::format_g(p.y(), 10) + ", " +
           core::format_g(p.z(), 10) + ") m";
}

std::string name_of(const std::string& source) {
    return source.empty() ? std::string("triangle mesh") : source;
}

// Offsets and items of a CSR table from (key, item) pairs sorted by key.
void fill_csr(const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs, std::size_t keys,
              std::vector<std::int32_t>& offsets, std::vector<std::int32_t>& items) {
    offsets.assign(keys + 1, 0);
    for (const auto& [key, item] : pairs) ++offsets[static_cast<std::size_t>(key) + 1];
    for (std::size_t k = 0; k < keys; ++k) offsets[k + 1] += offsets[k];
    items.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) items[i] = pairs[i].second;
}

}  // namespace

bool degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    return !((b - a).cross(c - a).norm() > 1e-12 * longest);
}

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles,
                           std::string source)
    : source_(std::move(source)) {
    const std::string where = name_of(source_);
    if (vertices.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
        triangles.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 3)) {
        throw core::InputError::in_file(where, "too many vertices or triangles for 32-bit indices");
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        if (!vertices[i].allFinite()) {
            throw core::InputError::in_file(
                where, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
        }
    }
    const auto n_vertices = static_cast<std::int32_t>(vertices.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (std::int32_t v : triangles[t]) {
            if (v < 0 || v >= n_vertices) {
                throw core::InputError::in_file(
                    where, "triangle " + std::to_string(t + 1) + " refers to vertex " +
                               std::to_string(v) + ", not one of the " +
                               std::to_string(n_vertices) + " vertices");
            }
        }
    }

    // Weld exact duplicates: sort the indices by coordinates, map each group to its first member,
    // and number the kept vertices in the order the triangles first use them.
    std::vector<std::int32_t> order(vertices.size());
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](std::int32_t i) {
        const Vec3& p = vertices[static_cast<std::size_t>(i)];
        return std::make_tuple(p.x(), p.y(), p.z(), i);
    };
    std::sort(order.begin(), order.end(),
              [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
    std::vector<std::int32_t> first(vertices.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const auto i = static_cast<std::size_t>(order[k]);
        const bool same = k > 0 && vertices[i] == vertices[static_cast<std::size_t>(order[k - 1])];
        first[i] = same ? first[static_cast<std::size_t>(order[k - 1])] : order[k];
    }
    std::vector<std::int32_t> renumber(vertices.size(), -1);
    triangles_ = std::move(triangles);
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        Triangle& tri = triangles_[t];
        for (auto& v : tri) {
            const auto kept = static_cast<std::size_t>(first[static_cast<std::size_t>(v)]);
            if (renumber[kept] < 0) {
                renumber[kept] = static_cast<std::int32_t>(vertices_.size());
                vertices_.push_back(vertices[kept]);
            }
            v = renumber[kept];
        }
        const Vec3 &a = vertices_[tri[0]], &b = vertices_[tri[1]], &c = vertices_[tri[2]];
        if (degenerate_triangle(a, b, c)) {
            throw core::InputError::in_file(
                where, "triangle " + std::to_string(t + 1) + " is degenerate (no area): corners " +
                           point_text(a) + ", " + point_text(b) + ", " + point_text(c));
        }
    }

    // Edges: every (lower, higher, triangle, corner) sorted, equal pairs grouped.
    struct Side {
        std::int32_t lo, hi, tri, k;
    };
    std::vector<Side> sides;
    sides.reserve(3 * triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::int32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
            sides.push_back({std::min(a, b), std::max(a, b), static_cast<std::int32_t>(t), k});
        }
    }
    std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
        return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri);
    });
    triangle_edges_.resize(triangles_.size());
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    pairs.reserve(sides.size());
    for (std::size_t s = 0; s < sides.size(); ++s) {
        if (s == 0 || sides[s].lo != sides[s - 1].lo || sides[s].hi != sides[s - 1].hi) {
            edges_.push_back({sides[s].lo, sides[s].hi});
        }
        const auto e = static_cast<std::int32_t>(edges_.size() - 1);
        triangle_edges_[static_cast<std::size_t>(sides[s].tri)][sides[s].k] = e;
        pairs.emplace_back(e, sides[s].tri);
    }
    fill_csr(pairs, edges_.size(), edge_offsets_, edge_tris_);

    pairs.clear();
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        for (std::int32_t v : triangles_[t]) pairs.emplace_back(v, static_cast<std::int32_t>(t));
    }
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    fill_csr(pairs, vertices_.size(), vertex_offsets_, vertex_tris_);
}

TriangleMesh TriangleMesh::from_corners(const std::vector<std::array<Vec3, 3>>& corners,
                                        std::string source) {
    std::vector<Vec3> vertices;
    std::vector<Triangle> triangles;
    vertices.reserve(3 * corners.size());
    triangles.reserve(corners.size());
    for (const auto& tri : corners) {
        const auto i = static_cast<std::int32_t>(vertices.size());
        vertices.insert(vertices.end(), tri.begin(), tri.end());
        triangles.push_back({i, i + 1, i + 2});
    }
    return TriangleMesh(std::move(vertices), std::move(triangles), std::move(source));
}

std::span<const std::int32_t> TriangleMesh::edge_triangles(std::size_t e) const {
    return {edge_tris_.data() + edge_offsets_[e],
            static_cast<std::size_t>(edge_offsets_[e + 1] - edge_offsets_[e])};
}

std::span<const std::int32_t> TriangleMesh::vertex_triangles(std::size_t v) const {
    return {vertex_tris_.data() + vertex_offsets_[v],
            static_cast<std::size_t>(vertex_offsets_[v + 1] - vertex_offsets_[v])};
}

Vec3 TriangleMesh::unit_normal(std::size_t t) const {
    const Vec3 &a = corner(t, 0), &b = corner(t, 1), &c = corner(t, 2);
    return (b - a).cross(c - a).normalized();
}

double TriangleMesh::signed_volume() const {
    // Each term relative to the first vertex: the same sum for a closed surface, less rounding
    // far from the origin.
    if (vertices_.empty()) return 0.0;
    const Vec3 o = vertices_[0];
    double six_v = 0.0;
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        six_v += (corner(t, 0) - o).dot((corner(t, 1) - o).cross(corner(t, 2) - o));
    }
    return six_v / 6.0;
}

Vec3 TriangleMesh::bounds_min() const {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    for (const auto& tri : triangles_) {
        for (std::int32_t v : tri) lo = lo.cwiseMin(vertices_[v]);
    }
    return lo;
}

Vec3 TriangleMesh::bounds_max() const {
    Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
    for (const auto& tri : triangles_) {
        for (std::int32_t v : tri) hi = hi.cwiseMax(vertices_[v]);
    }
    return hi;
}

namespace {

// Whether triangle `tri` runs the edge from a to b (rather than from b to a).
bool runs_forward(const TriangleMesh::Triangle& tri, std::int32_t a, std::int32_t b) {
    for (int k = 0; k < 3; ++k) {
        if (tri[k] == a && tri[(k + 1) % 3] == b) return true;
    }
    return false;
}

}  // namespace

bool TriangleMesh::is_closed() const {
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        const auto tris = edge_triangles(e);
        if (tris.size() != 2) return false;
        const auto [a, b] = edges_[e];
        if (runs_forward(triangles_[tris[0]], a, b) == runs_forward(triangles_[tris[1]], a, b)) {
            return false;
        }
    }
    return !triangles_.empty();
}

void TriangleMesh::check_closed() const {
    const std::string where = name_of(source_);
    if (triangles_.empty()) throw core::InputError::in_file(where, "holds no triangles");
    std::size_t bad = 0, first = 0;
    std::string why;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        const auto tris = edge_triangles(e);
        const auto [a, b] = edges_[e];
        std::string problem;
        if (tris.size() != 2) {
            problem = "is in " + core::counted(tris.size(), "triangle") + " (" +
                      (tris.size() < 2 ? "a hole" : "a non-manifold edge") + ")";
        } else if (runs_forward(triangles_[tris[0]], a, b) ==
                   runs_forward(triangles_[tris[1]], a, b)) {
            problem = "is run in the same direction by triangles " + std::to_string(tris[0] + 1) +
                      " and " + std::to_string(tris[1] + 1) + " (inconsistent orientation)";
        }
        if (!problem.empty() && bad++ == 0) {
            first = e;
            why = std::move(problem);
        }
    }
    if (bad > 0) {
        const auto [a, b] = edges_[first];
        throw core::InputError::in_file(
            where,
            "not a closed surface (every edge in exactly two triangles, in opposite "
            "directions): " +
                core::counted(bad, "edge") + " fail, the first from " + point_text(vertices_[a]) +
                " to " + point_text(vertices_[b]) + " " + why);
    }
}

}  // namespace peptkit::sim
