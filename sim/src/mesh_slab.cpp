// Volumes and outlines of a closed mesh cut by planes z = c (mesh_slab.hpp).
#include "peptkit/sim/mesh_slab.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace peptkit::sim {

namespace {

// The point of the segment from a to b at height c (a and b on opposite sides of it).
Vec3 at_height(const Vec3& a, const Vec3& b, double c) {
    const double t = (c - a.z()) / (b.z() - a.z());
    return a + t * (b - a);
}

}  // namespace

double mesh_volume_below(const TriangleMesh& mesh, double c) {
    double v = 0.0;
    std::array<Vec3, 4> kept;  // a triangle clipped to z < c has at most four corners
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        int n = 0;
        for (int k = 0; k < 3; ++k) {
            const Vec3& a = mesh.corner(t, k);
            const Vec3& b = mesh.corner(t, (k + 1) % 3);
            const bool a_in = a.z() < c, b_in = b.z() < c;
            if (a_in) kept[static_cast<std::size_t>(n++)] = a;
            if (a_in != b_in) kept[static_cast<std::size_t>(n++)] = at_height(a, b, c);
        }
        for (int k = 1; k + 1 < n; ++k) {
            const Vec3& a = kept[0];
            const Vec3& b = kept[static_cast<std::size_t>(k)];
            const Vec3& d = kept[static_cast<std::size_t>(k + 1)];
            const double area_x = 0.5 * (b - a).cross(d - a).x();
            v += area_x * (a.x() + b.x() + d.x()) / 3.0;
        }
    }
    return mesh.signed_volume() < 0.0 ? -v : v;
}

MeshSlice::MeshSlice(const TriangleMesh& mesh, double c) {
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        std::array<Eigen::Vector2d, 2> cut;
        int n = 0;
        for (int k = 0; k < 3 && n < 2; ++k) {
            const Vec3& a = mesh.corner(t, k);
            const Vec3& b = mesh.corner(t, (k + 1) % 3);
            if ((a.z() >= c) != (b.z() >= c)) {
                const Vec3 q = at_height(a, b, c);
                cut[static_cast<std::size_t>(n++)] = Eigen::Vector2d(q.x(), q.y());
            }
        }
        if (n == 2 && (cut[0] - cut[1]).squaredNorm() > 0.0) segments_.push_back(cut);
    }
}

bool MeshSlice::contains(const Eigen::Vector2d& p) const {
    bool in = false;
    for (const auto& [a, b] : segments_) {
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < x) in = !in;
        }
    }
    return in;
}

double MeshSlice::signed_distance(const Eigen::Vector2d& p) const {
    double d2 = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : segments_) {
        const Eigen::Vector2d ab = b - a;
        const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        d2 = std::min(d2, (p - (a + u * ab)).squaredNorm());
    }
    const double d = std::sqrt(d2);
    return contains(p) ? d : -d;
}

}  // namespace peptkit::sim
