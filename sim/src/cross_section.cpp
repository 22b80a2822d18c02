// Circle, regular polygon and regular star cross-sections (formulas in cross_section.hpp).
#include "peptkit/sim/cross_section.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

constexpr double pi = std::numbers::pi;

void require_radius(double r, const std::string& where) {
    if (!(r > 0.0) || !std::isfinite(r)) {
        throw core::ParameterError(where + ": circumradius must be > 0 m, got " +
                                   core::format_g(r));
    }
}

void require_angle(double a, const std::string& where) {
    if (!std::isfinite(a)) throw core::ParameterError(where + ": angle must be finite");
}

// The point at radius r and angle a from +y, counter-clockwise.
Vec2 polar_from_y(double r, double a) {
    return {-r * std::sin(a), r * std::cos(a)};
}

// z component of a x b.
double cross(const Vec2& a, const Vec2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

void OutlinePoints::add(const OutlinePoint& q) {
    if (size < capacity) {
        items[static_cast<std::size_t>(size++)] = q;
        return;
    }
    std::size_t far = 0;
    for (std::size_t i = 1; i < items.size(); ++i) {
        if (items[i].distance > items[far].distance) far = i;
    }
    if (q.distance < items[far].distance) items[far] = q;
}

CrossSection CrossSection::circle(double radius) {
    require_radius(radius, "circle section");
    CrossSection s;
    s.kind_ = Kind::circle;
    s.circumradius_ = s.inradius_ = s.surely_inside_ = radius;
    s.area_ = pi * radius * radius;
    s.lo_ = Vec2(-radius, -radius);
    s.hi_ = Vec2(radius, radius);
    return s;
}

CrossSection CrossSection::polygon(int n, double circumradius, double angle) {
    const std::string where = "polygon section";
    if (n < 3) throw core::ParameterError(where + ": n must be >= 3, got " + std::to_string(n));
    require_radius(circumradius, where);
    require_angle(angle, where);
    CrossSection s;
    s.kind_ = Kind::polygon;
    s.n_ = n;
    s.angle_ = angle;
    s.circumradius_ = circumradius;
    s.inradius_ = circumradius * std::cos(pi / n);
    s.area_ = 0.5 * n * circumradius * circumradius * std::sin(2.0 * pi / n);
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) v.push_back(polar_from_y(circumradius, angle + 2.0 * pi * k / n));
    s.set_outline(std::move(v), std::vector<char>(static_cast<std::size_t>(n), 0));
    return s;
}

CrossSection CrossSection::star(int n, int m, double circumradius, double angle) {
    const std::string where = "star section";
    if (n < 5) throw core::ParameterError(where + ": n must be >= 5, got " + std::to_string(n));
    if (m < 2 || 2 * m >= n) {
        throw core::ParameterError(where + ": m must satisfy 2 <= m < n/2, got n = " +
                                   std::to_string(n) + ", m = " + std::to_string(m));
    }
    require_radius(circumradius, where);
    require_angle(angle, where);
    CrossSection s;
    s.kind_ = Kind::star;
    s.n_ = n;
    s.m_ = m;
    s.angle_ = angle;
    s.circumradius_ = circumradius;
    const double rho = circumradius * std::cos(pi * m / n) / std::cos(pi * (m - 1) / n);
    s.inradius_ = rho;
    s.area_ = n * circumradius * rho * std::sin(pi / n);
    std::vector<Vec2> v;
    std::vector<char> reflex;
    for (int k = 0; k < n; ++k) {
        const double a = angle + 2.0 * pi * k / n;
        v.push_back(polar_from_y(circumradius, a));
        reflex.push_back(0);
        v.push_back(polar_from_y(rho, a + pi / n));
        reflex.push_back(1);
    }
    s.set_outline(std::move(v), std::move(reflex));
    return s;
}

CrossSection CrossSection::from_spec(const SectionSpec& spec, const std::string& where) {
    try {
        switch (spec.shape) {
            case SectionShape::circle:
                return circle(spec.circumradius);
            case SectionShape::polygon:
                return polygon(spec.n, spec.circumradius, spec.angle);
            case SectionShape::star:
                return star(spec.n, spec.m, spec.circumradius, spec.angle);
            case SectionShape::mesh:
                break;
        }
    } catch (const core::ParameterError& e) {
        throw core::ParameterError(where + ": " + e.what());
    }
    throw core::ParameterError(where + ": a mesh section has no analytic cross-section");
}

void CrossSection::set_outline(std::vector<Vec2> vertices, std::vector<char> reflex) {
    vertex_ = std::move(vertices);
    reflex_ = std::move(reflex);
    const std::size_t nv = vertex_.size();
    tangent_.resize(nv);
    inward_.resize(nv);
    length_.resize(nv);
    lo_ = hi_ = vertex_[0];
    for (std::size_t k = 0; k < nv; ++k) {
        const Vec2 e = vertex_[(k + 1) % nv] - vertex_[k];
        length_[k] = e.norm();
        tangent_[k] = e / length_[k];
        inward_[k] = Vec2(-tangent_[k].y(), tangent_[k].x());
        lo_ = lo_.cwiseMin(vertex_[k]);
        hi_ = hi_.cwiseMax(vertex_[k]);
    }
    surely_inside_ = inradius_ * (1.0 - 1e-12);
}

int CrossSection::sector_edge(const Vec2& p) const {
    const int nv = vertex_count();
    double c_prev = cross(vertex_[static_cast<std::size_t>(nv - 1)], p);
    for (int k = 0; k < nv; ++k) {
        const double c = cross(vertex_[static_cast<std::size_t>(k)], p);
        if (c_prev >= 0.0 && c < 0.0) return k == 0 ? nv - 1 : k - 1;
        c_prev = c;
    }
    return -1;
}

bool CrossSection::contains(const Vec2& p) const {
    const double r2 = p.squaredNorm();
    if (r2 < surely_inside_ * surely_inside_) return true;
    if (r2 >= circumradius_ * circumradius_) return false;
    if (kind_ == Kind::circle) return true;
    // The outline is star-shaped about the centre: p is inside if it lies on the inner side of
    // the one edge in whose angular range it is.
    const int k = sector_edge(p);
    if (k < 0) return true;
    const auto e = static_cast<std::size_t>(k);
    return inward_[e].dot(p - vertex_[e]) > 0.0;
}

OutlinePoint CrossSection::closest(const Vec2& p) const {
    const bool inside = contains(p);
    if (kind_ == Kind::circle) {
        const double rho = p.norm();
        const Vec2 u = rho > 0.0 ? Vec2(p / rho) : Vec2(0.0, 1.0);
        return {circumradius_ * u, -u, circumradius_ - rho, 0};
    }
    const auto nv = vertex_.size();
    double best = std::numeric_limits<double>::infinity();
    OutlinePoint q{vertex_[0], inward_[0], 0.0, 0};
    for (std::size_t k = 0; k < nv; ++k) {
        const Vec2 d = p - vertex_[k];
        const double u = std::clamp(tangent_[k].dot(d), 0.0, length_[k]);
        const Vec2 f = vertex_[k] + u * tangent_[k];
        const double dd = (p - f).squaredNorm();
        if (dd < best) {
            best = dd;
            q.point = f;
            if (u <= 0.0) {
                q.feature = static_cast<int>(nv + k);
                q.normal = (inward_[k] + inward_[(k + nv - 1) % nv]).normalized();
            } else if (u >= length_[k]) {
                q.feature = static_cast<int>(nv + (k + 1) % nv);
                q.normal = (inward_[k] + inward_[(k + 1) % nv]).normalized();
            } else {
                q.feature = static_cast<int>(k);
                q.normal = inward_[k];
            }
        }
    }
    const double dist = std::sqrt(best);
    if (dist > 0.0) q.normal = (inside ? (p - q.point) : (q.point - p)) / dist;
    q.distance = inside ? dist : -dist;
    return q;
}

inline void CrossSection::add_candidates(int k, const Vec2& d, double u, double s, double u_prev,
                                         double reach, OutlinePoints& found) const {
    const auto e = static_cast<std::size_t>(k);
    if (s > 0.0 && s < reach && u >= 0.0 && u < length_[e])
        found.add({vertex_[e] + u * tangent_[e], inward_[e], s, k});
    const int nv = vertex_count();
    const auto b = static_cast<std::size_t>(k == 0 ? nv - 1 : k - 1);
    if (reflex_[e] && u < 0.0 && u_prev >= length_[b]) {
        const double dd = d.squaredNorm();
        if (dd < reach * reach && dd > 0.0) {
            const double dist = std::sqrt(dd);
            found.add({vertex_[e], d / dist, dist, nv + k});
        }
    }
}

NearestResult CrossSection::nearest(const Vec2& p, double reach, OutlinePoints& out) const {
    const double r2 = p.squaredNorm();
    if (reach < surely_inside_) {
        const double e = surely_inside_ - reach;
        if (r2 < e * e) return {0, true};
    }
    if (kind_ == Kind::circle) {
        if (!contains(p)) {
            out.add(closest(p));
            return {1, false};
        }
        const double rho = std::sqrt(r2);
        const double d = circumradius_ - rho;
        if (d >= reach) return {0, true};
        const Vec2 u = rho > 0.0 ? Vec2(p / rho) : Vec2(0.0, 1.0);
        out.add({circumradius_ * u, -u, d, 0});
        return {1, true};
    }
    if (r2 >= circumradius_ * circumradius_) {
        out.add(closest(p));
        return {1, false};
    }
    // One pass over the edges: the candidate minima, and the edge in whose angular range p lies
    // (the same arithmetic as contains()).
    const int nv = vertex_count();
    const Vec2* v = vertex_.data();
    const Vec2* t = tangent_.data();
    const Vec2* in = inward_.data();
    OutlinePoints found;
    const Vec2 d_last = p - v[nv - 1];
    double u_prev = t[nv - 1].dot(d_last);  // along the edge before vertex k
    double s_prev = in[nv - 1].dot(d_last);
    double c_prev = cross(v[nv - 1], p);
    bool sector_found = false;
    double s_sector = 0.0;
    for (int k = 0; k < nv; ++k) {
        const Vec2 d = p - v[k];
        const double u = t[k].dot(d);
        const double s = in[k].dot(d);
        const double c = cross(v[k], p);
        if (!sector_found && c_prev >= 0.0 && c < 0.0) {
            sector_found = true;
            s_sector = s_prev;
        }
        add_candidates(k, d, u, s, u_prev, reach, found);
        u_prev = u;
        s_prev = s;
        c_prev = c;
    }
    const bool inside = r2 < surely_inside_ * surely_inside_ || !sector_found || s_sector > 0.0;
    if (!inside) {
        out.add(closest(p));
        return {1, false};
    }
    for (int i = 0; i < found.size; ++i) out.add(found.items[static_cast<std::size_t>(i)]);
    return {found.size, true};
}

std::uint32_t CrossSection::edges_within(const Vec2& p, double reach) const {
    if (kind_ == Kind::circle) return 1u;
    std::uint32_t edges = 0;
    const int nv = vertex_count();
    for (int k = 0; k < nv && k < most_planned_edges; ++k) {
        const auto e = static_cast<std::size_t>(k);
        const Vec2 d = p - vertex_[e];
        const double u = std::clamp(tangent_[e].dot(d), 0.0, length_[e]);
        if ((d - u * tangent_[e]).squaredNorm() < reach * reach) edges |= 1u << k;
    }
    return edges;
}

NearestResult CrossSection::nearest_among(const Vec2& p, double reach, std::uint32_t edges,
                                          OutlinePoints& out) const {
    if (kind_ == Kind::circle) return nearest(p, reach, out);
    // nearest()'s tests, edge by edge in the same increasing order: an edge's foot, then the
    // reflex vertex it starts from (within reach only if the edge is).
    const int nv = vertex_count();
    const Vec2* v = vertex_.data();
    const Vec2* t = tangent_.data();
    const Vec2* in = inward_.data();
    OutlinePoints found;
    while (edges != 0) {
        const int k = std::countr_zero(edges);
        edges &= edges - 1;
        const Vec2 d = p - v[k];
        const double u = t[k].dot(d);
        const double s = in[k].dot(d);
        const int b = k == 0 ? nv - 1 : k - 1;
        add_candidates(k, d, u, s, t[b].dot(p - v[b]), reach, found);
    }
    for (int i = 0; i < found.size; ++i) out.add(found.items[static_cast<std::size_t>(i)]);
    return {found.size, true};
}

bool CrossSection::same_outline(const CrossSection& o) const {
    if (kind_ != o.kind_ || vertex_.size() != o.vertex_.size()) return false;
    const double tol = 1e-10 * std::max(circumradius_, o.circumradius_);
    if (std::abs(circumradius_ - o.circumradius_) > tol) return false;
    if (kind_ == Kind::circle) return true;
    const std::size_t nv = vertex_.size();
    for (std::size_t shift = 0; shift < nv; ++shift) {
        bool all = true;
        for (std::size_t k = 0; k < nv && all; ++k) {
            all = (vertex_[k] - o.vertex_[(k + shift) % nv]).norm() <= tol;
        }
        if (all) return true;
    }
    return false;
}

}  // namespace peptkit::sim
