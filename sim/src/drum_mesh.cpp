#include "peptkit/sim/drum_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

using Vec2 = Eigen::Vector2d;
constexpr double two_pi = 2.0 * std::numbers::pi;

double cross2(const Vec2& a, const Vec2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

double wrap_angle(double phi) {
    phi = std::fmod(phi, two_pi);
    return phi < 0.0 ? phi + two_pi : phi;
}

// A cross-section's outline: its vertices in increasing polar angle phi (atan2 convention,
// [0, 2 pi)), counter-clockwise.
struct Outline {
    std::vector<Vec2> point;
    std::vector<double> phi;

    // The point of the outline on the ray at polar angle phi.
    Vec2 at(double phi_ray) const {
        const auto n = static_cast<std::ptrdiff_t>(phi.size());
        std::ptrdiff_t j = std::upper_bound(phi.begin(), phi.end(), phi_ray) - phi.begin() - 1;
        if (j < 0) j = n - 1;
        const Vec2& a = point[static_cast<std::size_t>(j)];
        const Vec2& b = point[static_cast<std::size_t>((j + 1) % n)];
        const Vec2 d(std::cos(phi_ray), std::sin(phi_ray)), e = b - a;
        return d * (cross2(a, e) / cross2(d, e));
    }
};

Outline make_outline(const SectionSpec& s, int circle_segments) {
    struct Corner {
        double theta, rho;
    };
    std::vector<Corner> corners;
    const double r = s.circumradius;
    const double pi = std::numbers::pi;
    if (s.shape == SectionShape::star) {
        const double inner = r * std::cos(pi * s.m / s.n) / std::cos(pi * (s.m - 1) / s.n);
        for (int k = 0; k < s.n; ++k) {
            const double tip = s.angle + two_pi * k / s.n;
            corners.push_back({tip, r});
            corners.push_back({tip + pi / s.n, inner});
        }
    } else {
        const int n = s.shape == SectionShape::circle ? circle_segments : s.n;
        for (int k = 0; k < n; ++k) corners.push_back({s.angle + two_pi * k / n, r});
    }
    // theta from +y counter-clockwise: the point (-rho sin theta, rho cos theta), at the polar
    // angle theta + pi/2.
    std::vector<std::pair<double, Vec2>> sorted;
    for (const Corner& c : corners) {
        sorted.emplace_back(wrap_angle(c.theta + pi / 2),
                            Vec2(-c.rho * std::sin(c.theta), c.rho * std::cos(c.theta)));
    }
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    Outline o;
    for (const auto& [phi, p] : sorted) {
        o.phi.push_back(phi);
        o.point.push_back(p);
    }
    return o;
}

void check_spec(const DrumSpec& spec, int circle_segments) {
    if (spec.axial != AxialBoundary::walls) {
        throw core::ParameterError("drum mesh: a periodic drum has no end walls to mesh");
    }
    if (spec.sections.empty()) throw core::ParameterError("drum mesh: the drum has no section");
    if (circle_segments < 3) {
        throw core::ParameterError("drum mesh: circle_segments must be at least 3, not " +
                                   std::to_string(circle_segments));
    }
    for (std::size_t i = 0; i < spec.sections.size(); ++i) {
        const SectionSpec& s = spec.sections[i];
        const std::string where = "drum mesh: section " + std::to_string(i + 1) + ": ";
        if (s.shape == SectionShape::mesh) {
            throw core::ParameterError(where + "a mesh section has no analytic shape to mesh");
        }
        if (!(s.circumradius > 0.0) || !std::isfinite(s.circumradius)) {
            throw core::ParameterError(where + "circumradius must be positive, not " +
                                       core::format_g(s.circumradius));
        }
        if (!(s.width > 0.0) || !std::isfinite(s.width)) {
            throw core::ParameterError(where + "width must be positive, not " +
                                       core::format_g(s.width));
        }
        if (!std::isfinite(s.angle)) throw core::ParameterError(where + "angle must be finite");
        if (s.shape != SectionShape::circle && s.n < 3) {
            throw core::ParameterError(where + "n must be at least 3, not " + std::to_string(s.n));
        }
        if (s.shape == SectionShape::star && (s.m < 2 || 2 * s.m >= s.n)) {
            throw core::ParameterError(where + "a star {n/m} needs 2 <= m < n/2, not {" +
                                       std::to_string(s.n) + "/" + std::to_string(s.m) + "}");
        }
    }
}

// A point of an outline at one plane: its polar angle, its mesh vertex, and which of the
// outline's own vertices it is (-1: a point inside one of its edges).
struct RingPoint {
    double phi;
    std::int32_t vertex;
    int own;
};
using Ring = std::vector<RingPoint>;

class Builder {
  public:
    std::int32_t vertex(const Vec2& p, double z) {
        vertices_.emplace_back(p.x(), p.y(), z);
        return static_cast<std::int32_t>(vertices_.size() - 1);
    }
    void triangle(std::int32_t a, std::int32_t b, std::int32_t c) {
        if (a != b && b != c && c != a) triangles_.push_back({a, b, c});
    }
    Vec2 xy(std::int32_t v) const { return vertices_[static_cast<std::size_t>(v)].head<2>(); }
    TriangleMesh finish(std::string source) {
        return TriangleMesh(std::move(vertices_), std::move(triangles_), std::move(source));
    }

  private:
    std::vector<Vec3> vertices_;
    std::vector<TriangleMesh::Triangle> triangles_;
};

// An end cap at z: the outline's own vertices and a fan from the axis, normal +z (top) or -z.
Ring end_cap(Builder& mesh, const Outline& o, double z, bool top) {
    Ring ring;
    for (std::size_t k = 0; k < o.point.size(); ++k) {
        ring.push_back({o.phi[k], mesh.vertex(o.point[k], z), static_cast<int>(k)});
    }
    const std::int32_t centre = mesh.vertex(Vec2::Zero(), z);
    for (std::size_t k = 0; k < ring.size(); ++k) {
        const std::int32_t a = ring[k].vertex, b = ring[(k + 1) % ring.size()].vertex;
        if (top) {
            mesh.triangle(centre, a, b);
        } else {
            mesh.triangle(centre, b, a);
        }
    }
    return ring;
}

// The junction at z between outline a (the section below) and b (above): the rings of both at
// this plane, and the triangles of the parts of each outside the other.
std::pair<Ring, Ring> junction(Builder& mesh, const Outline& a, const Outline& b, double z,
                               double tol) {
    // Both outlines' vertex angles, merged (equal within 1e-12 rad counts as one).
    struct Angle {
        double phi;
        int own_a = -1, own_b = -1;
        bool crossing = false;
        Vec2 cross_point = Vec2::Zero();
    };
    std::vector<Angle> angles;
    for (std::size_t k = 0; k < a.phi.size(); ++k) angles.push_back({a.phi[k], int(k), -1});
    for (std::size_t k = 0; k < b.phi.size(); ++k) angles.push_back({b.phi[k], -1, int(k)});
    std::sort(angles.begin(), angles.end(),
              [](const Angle& x, const Angle& y) { return x.phi < y.phi; });
    std::vector<Angle> merged;
    for (const Angle& x : angles) {
        if (!merged.empty() && x.phi - merged.back().phi <= 1e-12) {
            if (x.own_a >= 0) merged.back().own_a = x.own_a;
            if (x.own_b >= 0) merged.back().own_b = x.own_b;
        } else {
            merged.push_back(x);
        }
    }
    if (merged.size() > 1 && merged.front().phi + two_pi - merged.back().phi <= 1e-12) {
        if (merged.back().own_a >= 0) merged.front().own_a = merged.back().own_a;
        if (merged.back().own_b >= 0) merged.front().own_b = merged.back().own_b;
        merged.pop_back();
    }
    auto point_a = [&](const Angle& x) { return x.own_a >= 0 ? a.point[x.own_a] : a.at(x.phi); };
    auto point_b = [&](const Angle& x) { return x.own_b >= 0 ? b.point[x.own_b] : b.at(x.phi); };

    // Where the outlines cross between two consecutive angles (once at most: each is one
    // segment there).
    std::vector<Angle> all;
    for (std::size_t i = 0; i < merged.size(); ++i) {
        const Angle& x = merged[i];
        const Angle& y = merged[(i + 1) % merged.size()];
        all.push_back(x);
        const Vec2 ax = point_a(x), ay = point_a(y), bx = point_b(x), by = point_b(y);
        const double dx = ax.norm() - bx.norm(), dy = ay.norm() - by.norm();
        if (!((dx > tol && dy < -tol) || (dx < -tol && dy > tol))) continue;
        // ax + s (ay - ax) = bx + u (by - bx)
        const Vec2 ea = ay - ax, eb = by - bx;
        const double s = cross2(bx - ax, eb) / cross2(ea, eb);
        Angle c;
        c.cross_point = ax + s * ea;
        c.crossing = true;
        c.phi = wrap_angle(std::atan2(c.cross_point.y(), c.cross_point.x()));
        all.push_back(c);
    }

    Ring ring_a, ring_b;
    std::vector<double> rho_a, rho_b;
    for (const Angle& x : all) {
        const Vec2 pa = x.crossing ? x.cross_point : point_a(x);
        const Vec2 pb = x.crossing ? x.cross_point : point_b(x);
        std::int32_t va, vb;
        if ((pa - pb).norm() <= tol) {
            va = vb = mesh.vertex(x.own_a >= 0 || x.own_b < 0 ? pa : pb, z);
        } else {
            va = mesh.vertex(pa, z);
            vb = mesh.vertex(pb, z);
        }
        ring_a.push_back({x.phi, va, x.own_a});
        ring_b.push_back({x.phi, vb, x.own_b});
        rho_a.push_back(pa.norm());
        rho_b.push_back(pb.norm());
    }

    for (std::size_t i = 0; i < all.size(); ++i) {
        const std::size_t j = (i + 1) % all.size();
        const std::int32_t a0 = ring_a[i].vertex, a1 = ring_a[j].vertex;
        const std::int32_t b0 = ring_b[i].vertex, b1 = ring_b[j].vertex;
        if (a0 == b0 && a1 == b1) continue;  // the same segment: no wall here
        const double outside = (rho_a[i] - rho_b[i]) + (rho_a[j] - rho_b[j]);
        if (outside > 0.0) {
            // A outside B: the roof of A, normal +z (counter-clockwise seen from +z).
            mesh.triangle(b0, a0, a1);
            mesh.triangle(b0, a1, b1);
        } else {
            // B outside A: the floor of B, normal -z.
            mesh.triangle(a0, b1, b0);
            mesh.triangle(a0, a1, b1);
        }
    }
    return {ring_a, ring_b};
}

// The ring's points from own vertex k to own vertex k + 1 (both included), in order.
std::vector<RingPoint> edge_points(const Ring& ring, int k, int own_count) {
    std::size_t start = 0;
    while (ring[start].own != k) ++start;
    const int next = (k + 1) % own_count;
    std::vector<RingPoint> out{ring[start]};
    for (std::size_t i = (start + 1) % ring.size();; i = (i + 1) % ring.size()) {
        out.push_back(ring[i]);
        if (ring[i].own == next) break;
    }
    return out;
}

// A section's side wall between its bottom and top rings: for each outline edge a planar
// strip, triangulated by advancing along the edge on whichever side has the nearer next point.
void side_wall(Builder& mesh, const Outline& o, const Ring& bottom, const Ring& top) {
    const int n = static_cast<int>(o.point.size());
    for (int k = 0; k < n; ++k) {
        const Vec2 v0 = o.point[k], e = o.point[(k + 1) % n] - v0;
        auto param = [&](const RingPoint& p) { return (mesh.xy(p.vertex) - v0).dot(e) / e.dot(e); };
        const auto lo = edge_points(bottom, k, n), hi = edge_points(top, k, n);
        std::size_t i = 0, j = 0;
        while (i + 1 < lo.size() || j + 1 < hi.size()) {
            if (i + 1 < lo.size() && (j + 1 == hi.size() || param(lo[i + 1]) <= param(hi[j + 1]))) {
                mesh.triangle(lo[i].vertex, lo[i + 1].vertex, hi[j].vertex);
                ++i;
            } else {
                mesh.triangle(lo[i].vertex, hi[j + 1].vertex, hi[j].vertex);
                ++j;
            }
        }
    }
}

}  // namespace

std::vector<double> drum_section_planes(const DrumSpec& spec) {
    std::vector<double> z{spec.z_start};
    for (const SectionSpec& s : spec.sections) z.push_back(z.back() + s.width);
    return z;
}

TriangleMesh drum_mesh(const DrumSpec& spec, int circle_segments) {
    check_spec(spec, circle_segments);
    std::vector<Outline> outlines;
    double r_max = 0.0;
    for (const SectionSpec& s : spec.sections) {
        outlines.push_back(make_outline(s, circle_segments));
        r_max = std::max(r_max, s.circumradius);
    }
    const double tol = 1e-10 * r_max;
    const std::vector<double> z = drum_section_planes(spec);
    const std::size_t n = outlines.size();

    Builder mesh;
    // rings[p]: the outlines at plane p, of the section below and of the section above.
    std::vector<std::pair<Ring, Ring>> rings(n + 1);
    rings[0].second = end_cap(mesh, outlines[0], z[0], false);
    for (std::size_t p = 1; p < n; ++p) {
        rings[p] = junction(mesh, outlines[p - 1], outlines[p], z[p], tol);
    }
    rings[n].first = end_cap(mesh, outlines[n - 1], z[n], true);
    for (std::size_t s = 0; s < n; ++s) {
        side_wall(mesh, outlines[s], rings[s].second, rings[s + 1].first);
    }
    return mesh.finish("drum mesh (" + std::to_string(n) + " sections)");
}

}  // namespace peptkit::sim
