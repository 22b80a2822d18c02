#include "peptkit/sim/mesh_walls.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

constexpr double snap = 1e-9;  // barycentric weights (and edge parameters) below this are zero
constexpr std::int64_t max_cells = std::int64_t{1} << 22;

// The barycentric weights (of a, b, c) of the point of triangle abc closest to p: Ericson's
// walk through the Voronoi regions of the vertices, then the edges, then the face.
std::array<double, 3> closest_weights(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double s = d1 / (d1 - d3);
        return {1.0 - s, s, 0.0};
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double s = d2 / (d2 - d6);
        return {1.0 - s, 0.0, s};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
        const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0.0, 1.0 - s, s};
    }
    const double sum = va + vb + vc;
    const double v = vb / sum, w = vc / sum;
    return {1.0 - v - w, v, w};
}

Vec3 closest_point(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const auto w = closest_weights(p, a, b, c);
    return w[0] * a + w[1] * b + w[2] * c;
}

}  // namespace

MeshWalls::MeshWalls(TriangleMesh mesh, double max_radius, double cell_size)
    : mesh_(std::move(mesh)), max_radius_(max_radius) {
    if (!(max_radius > 0.0) || !std::isfinite(max_radius)) {
        throw core::ParameterError("mesh walls: the largest sphere radius must be positive, not " +
                                   core::format_g(max_radius));
    }
    if (!(cell_size >= 0.0) || !std::isfinite(cell_size)) {
        throw core::ParameterError(
            "mesh walls: the grid cell must be positive (or 0: automatic), not " +
            core::format_g(cell_size));
    }
    mesh_.check_closed();
    const double signed_volume = mesh_.signed_volume();
    lo_ = mesh_.bounds_min();
    hi_ = mesh_.bounds_max();
    const double scale = (hi_ - lo_).prod();
    if (!(std::abs(signed_volume) > 1e-9 * scale)) {
        throw core::InputError::in_file(mesh_.source(), "the closed surface encloses no volume");
    }
    volume_ = std::abs(signed_volume);
    inward_ = signed_volume > 0.0 ? -1.0 : 1.0;

    // The angle-weighted pseudo-normals into the free space, by feature id: a face's normal, an
    // edge's the sum of its two faces' normals (each weighted by pi), a vertex's the sum over
    // its triangles of the normal times the triangle's angle there.
    pseudo_normal_.assign(mesh_.triangle_count() + mesh_.edge_count() + mesh_.vertex_count(),
                          Vec3::Zero());
    for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
        const Vec3 n = inward_ * mesh_.unit_normal(t);
        pseudo_normal_[static_cast<std::size_t>(face_feature(t))] = n;
        for (int k = 0; k < 3; ++k) {
            const auto e = static_cast<std::size_t>(mesh_.triangle_edge(t, k));
            pseudo_normal_[static_cast<std::size_t>(edge_feature(e))] += n;
            const Vec3 u = mesh_.corner(t, (k + 1) % 3) - mesh_.corner(t, k);
            const Vec3 w = mesh_.corner(t, (k + 2) % 3) - mesh_.corner(t, k);
            const double angle = std::atan2(u.cross(w).norm(), u.dot(w));
            const auto v = static_cast<std::size_t>(mesh_.triangles()[t][k]);
            pseudo_normal_[static_cast<std::size_t>(vertex_feature(v))] += angle * n;
        }
    }

    // The grid over the box grown by max_radius.
    cell_ = cell_size > 0.0 ? cell_size : 2.0 * max_radius;
    grid_lo_ = lo_ - Vec3::Constant(max_radius);
    const Vec3 extent = hi_ - lo_ + Vec3::Constant(2.0 * max_radius);
    for (;;) {
        nx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent.x() / cell_)));
        ny_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent.y() / cell_)));
        nz_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent.z() / cell_)));
        if (nx_ * ny_ * nz_ <= max_cells) break;
        cell_ *= 1.25;
    }
    const double reach = (max_radius + 0.5 * std::sqrt(3.0) * cell_) * (1.0 + 1e-9);
    std::vector<std::pair<std::int64_t, std::int32_t>> pairs;
    for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
        const Vec3 &a = mesh_.corner(t, 0), &b = mesh_.corner(t, 1), &c = mesh_.corner(t, 2);
        const Vec3 tlo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(max_radius) - grid_lo_;
        const Vec3 thi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(max_radius) - grid_lo_;
        auto first = [&](double x, std::int64_t n) {
            return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(x / cell_)), 0,
                                            n - 1);
        };
        for (std::int64_t iz = first(tlo.z(), nz_); iz <= first(thi.z(), nz_); ++iz) {
            for (std::int64_t iy = first(tlo.y(), ny_); iy <= first(thi.y(), ny_); ++iy) {
                for (std::int64_t ix = first(tlo.x(), nx_); ix <= first(thi.x(), nx_); ++ix) {
                    const Vec3 centre = grid_lo_ + cell_ * Vec3(static_cast<double>(ix) + 0.5,
                                                                static_cast<double>(iy) + 0.5,
                                                                static_cast<double>(iz) + 0.5);
                    if ((closest_point(centre, a, b, c) - centre).norm() <= reach) {
                        pairs.emplace_back((iz * ny_ + iy) * nx_ + ix,
                                           static_cast<std::int32_t>(t));
                    }
                }
            }
        }
    }
    cell_offsets_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_) + 1, 0);
    for (const auto& [cell, t] : pairs) ++cell_offsets_[static_cast<std::size_t>(cell) + 1];
    for (std::size_t k = 1; k < cell_offsets_.size(); ++k) cell_offsets_[k] += cell_offsets_[k - 1];
    cell_tris_.resize(pairs.size());
    std::vector<std::int32_t> fill(cell_offsets_.begin(), cell_offsets_.end() - 1);
    for (const auto& [cell, t] : pairs) cell_tris_[fill[static_cast<std::size_t>(cell)]++] = t;
}

MeshWalls::Closest MeshWalls::closest(std::size_t t, const Vec3& c) const {
    const Vec3 &a = mesh_.corner(t, 0), &b = mesh_.corner(t, 1), &p = mesh_.corner(t, 2);
    const auto w = closest_weights(c, a, b, p);
    const bool on[3] = {w[0] > snap, w[1] > snap, w[2] > snap};
    const int count = int(on[0]) + int(on[1]) + int(on[2]);
    const auto& tri = mesh_.triangles()[t];
    if (count == 3) return {w[0] * a + w[1] * b + w[2] * p, 0, static_cast<std::int32_t>(t)};
    if (count == 1) {
        const int k = on[0] ? 0 : (on[1] ? 1 : 2);
        return {mesh_.vertices()[tri[k]], 2, tri[k]};
    }
    // An edge: the one from corner k to k + 1 whose ends carry the weight. Its point and whether
    // it is an end are computed from the edge alone, the same in both its triangles.
    const int k = !on[2] ? 0 : (!on[0] ? 1 : 2);
    const std::int32_t e = mesh_.triangle_edge(t, k);
    const auto [lo, hi] = mesh_.edges()[static_cast<std::size_t>(e)];
    const Vec3 &p0 = mesh_.vertices()[lo], &p1 = mesh_.vertices()[hi];
    const Vec3 d = p1 - p0;
    const double s = (c - p0).dot(d) / d.squaredNorm();
    if (s <= snap) return {p0, 2, lo};
    if (s >= 1.0 - snap) return {p1, 2, hi};
    return {p0 + s * d, 1, e};
}

bool MeshWalls::contact_with(std::size_t t, const Vec3& c, double r, WallContacts& out) const {
    const Closest q = closest(t, c);
    const double d2 = (c - q.point).squaredNorm();
    if (!(d2 < r * r)) return false;
    std::int64_t feature = face_feature(t);
    if (q.kind != 0) {
        const auto sharing = q.kind == 1
                                 ? mesh_.edge_triangles(static_cast<std::size_t>(q.index))
                                 : mesh_.vertex_triangles(static_cast<std::size_t>(q.index));
        if (static_cast<std::size_t>(sharing[0]) != t) return false;  // reported by the first
        for (std::size_t i = 1; i < sharing.size(); ++i) {
            const Closest other = closest(static_cast<std::size_t>(sharing[i]), c);
            if (other.kind != q.kind || other.index != q.index) return false;
        }
        feature = q.kind == 1 ? edge_feature(static_cast<std::size_t>(q.index))
                              : vertex_feature(static_cast<std::size_t>(q.index));
    }
    const double d = std::sqrt(d2);
    const Vec3 normal = d > 0.0 ? Vec3((c - q.point) / d) : Vec3(inward_ * mesh_.unit_normal(t));
    out.add({q.point, normal, r - d, feature});
    return true;
}

std::int64_t MeshWalls::cell_of(const Vec3& c) const {
    const Vec3 u = (c - grid_lo_) / cell_;
    if (!(u.x() >= 0.0 && u.x() < static_cast<double>(nx_) && u.y() >= 0.0 &&
          u.y() < static_cast<double>(ny_) && u.z() >= 0.0 && u.z() < static_cast<double>(nz_))) {
        return -1;
    }
    const auto ix = static_cast<std::int64_t>(u.x()), iy = static_cast<std::int64_t>(u.y()),
               iz = static_cast<std::int64_t>(u.z());
    return (iz * ny_ + iy) * nx_ + ix;
}

int MeshWalls::contacts(const Vec3& c, double r, WallContacts& out) const {
    // Straight into out when it starts empty (as the contact loop passes it), so that a centre
    // found outside can take back what it added; otherwise through a list of its own.
    WallContacts own;
    WallContacts& found = out.size == 0 ? out : own;
    int added = 0;
    if (r <= max_radius_) {
        const std::int64_t cell = cell_of(c);
        if (cell < 0) return 0;
        const auto k = static_cast<std::size_t>(cell);
        for (std::int32_t i = cell_offsets_[k]; i < cell_offsets_[k + 1]; ++i) {
            added += contact_with(static_cast<std::size_t>(cell_tris_[static_cast<std::size_t>(i)]),
                                  c, r, found);
        }
    } else {
        for (std::size_t t = 0; t < mesh_.triangle_count(); ++t)
            added += contact_with(t, c, r, found);
    }
    if (found.size > 0) {
        // The nearest point of the surface is the deepest of the local minima (the first of
        // equals). Behind it, c is outside (on it, c - point = 0: inside): back in through it
        // alone.
        std::size_t deepest = 0;
        for (std::size_t i = 1; i < static_cast<std::size_t>(found.size); ++i) {
            if (found.items[i].overlap > found.items[deepest].overlap) deepest = i;
        }
        const WallContact& nearest = found.items[deepest];
        const Vec3& n = pseudo_normal_[static_cast<std::size_t>(nearest.feature)];
        if ((c - nearest.point).dot(n) < 0.0) [[unlikely]] {
            const double d = (c - nearest.point).norm();
            const WallContact back{nearest.point, (nearest.point - c) / d, r + d, nearest.feature};
            found.clear();
            out.add(back);
            return 1;
        }
    }
    if (&found != &out) {
        for (int i = 0; i < own.size; ++i) out.add(own.items[static_cast<std::size_t>(i)]);
    }
    return added;
}

double MeshWalls::winding_number(const Vec3& c) const {
    double sum = 0.0;
    for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
        const Vec3 a = mesh_.corner(t, 0) - c, b = mesh_.corner(t, 1) - c,
                   p = mesh_.corner(t, 2) - c;
        const double la = a.norm(), lb = b.norm(), lp = p.norm();
        const double num = a.dot(b.cross(p));
        const double den = la * lb * lp + a.dot(b) * lp + b.dot(p) * la + p.dot(a) * lb;
        sum += 2.0 * std::atan2(num, den);
    }
    return -inward_ * sum / (4.0 * std::numbers::pi);
}

bool MeshWalls::contains(const Vec3& c) const {
    if ((c.array() < lo_.array()).any() || (c.array() > hi_.array()).any()) return false;
    return winding_number(c) > 0.5;
}

int MeshWalls::section_count() const {
    return section_planes_.empty() ? 1 : static_cast<int>(section_planes_.size()) - 1;
}

int MeshWalls::section_of(const Vec3& c) const {
    if (section_planes_.size() < 3) return 0;
    const auto inner_begin = section_planes_.begin() + 1, inner_end = section_planes_.end() - 1;
    return static_cast<int>(std::upper_bound(inner_begin, inner_end, c.z()) - inner_begin);
}

void MeshWalls::set_section_planes(std::vector<double> z) {
    bool ok = z.size() >= 2;
    for (std::size_t i = 1; ok && i < z.size(); ++i) ok = z[i] > z[i - 1];
    if (!ok) {
        throw core::ParameterError(
            "mesh walls: section planes must be at least two z values, "
            "increasing");
    }
    section_planes_ = std::move(z);
}

}  // namespace peptkit::sim
