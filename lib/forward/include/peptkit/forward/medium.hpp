// The object around the tracer (the scatter medium): a few regions of material, each a convex
// shape, and the covers in front of the detectors' faces.
//
// A region is a shape (a finite cylinder or a box) filled with a material (material.hpp) at a
// fill fraction; where regions overlap the later one wins, so that a steel drum of glass beads
// is a steel cylinder and then, inside it, a cylinder of glass at fill 0.6. Outside every
// region is vacuum (air, mu about 1e-5 /mm at 511 keV, 0.1 % over 10 cm, is neglected).
//
// A shape is a small type satisfying the concept MediumShape below: for the ray o + t d (d a
// unit vector) the interval of t it spans (its chord; convex shapes have one), whether it holds
// a point, bounds of the length inside it of the rays of a bundle, itself moved by a rigid
// motion, its description. Medium's queries are written once,
// over the regions, whatever their shapes:
//   segments(o, d, t_max)      the pieces of the ray 0 <= t < t_max inside the medium, each
//                              with the region that fills it (the later of overlapping ones);
//   optical_depth(o, d, t_max) the integrals of mu_C and mu_R (at 511 keV) along them: the
//                              photon leaves unscattered and unabsorbed with probability
//                              exp(-(tau_C + tau_R)), at energy p 511 keV with
//                              exp(-(tau_C KN(p) + tau_R / p^3)) (material.hpp);
//   depth_point(o, d, t_max, tau, t, mu)
//                              where the optical depth tau (at 511 keV) is reached, and the
//                              attenuation there (to place a scatter point); false if the ray
//                              leaves the medium (or reaches t_max) first;
//   depth_bounds(bundle)       bounds of the optical depth of every ray of a bundle
//                              (ray_bundle.hpp), from each shape's length_bounds: what the
//                              event loop folds into its rates.
// Covers: a slab of a material and thickness in front of each detector face (e.g. 1 mm of
// aluminium), which a photon entering the crystal at angle theta to the face's normal crosses
// unscattered with probability exp(-mu t / cos theta). Covers only attenuate: a photon scattered
// in a cover is lost (in reality some would still be recorded, misplaced by at most a few mm).
//
// Positions are first given in the track's frame and placed as the track is (placed(): a
// drum's axis follows --rotate), so a Medium in Physics is in the scanner's frame.
// Units: mm, 1/mm.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "peptkit/forward/material.hpp"
#include "peptkit/forward/placement.hpp"
#include "peptkit/forward/ray_bundle.hpp"

namespace peptkit::forward {

// A range of the ray parameter t; empty unless t1 > t0.
struct Interval {
    double t0 = 0.0, t1 = 0.0;
    bool empty() const { return !(t1 > t0); }
};

// The t where t0 + t v lies in [-h, h] (a slab), as an interval.
inline Interval slab_interval(double x0, double v, double h) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (v == 0.0) return std::abs(x0) <= h ? Interval{-inf, inf} : Interval{};
    const double a = (-h - x0) / v, b = (h - x0) / v;
    return {std::min(a, b), std::max(a, b)};
}

// A finite cylinder: centre, unit axis, radius and length (mm).
struct CylinderShape {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    double radius = 0.0, length = 0.0;

    Interval chord(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
        constexpr double inf = std::numeric_limits<double>::infinity();
        const Eigen::Vector3d q = o - centre;
        const double qa = q.dot(axis), da = d.dot(axis);
        const Eigen::Vector3d qp = q - qa * axis, dp = d - da * axis;
        const double a = dp.squaredNorm(), b = qp.dot(dp), c = qp.squaredNorm() - radius * radius;
        Interval side;
        if (a > 0.0) {
            const double disc = b * b - a * c;
            if (!(disc > 0.0)) return {};
            const double r = std::sqrt(disc);
            side = {(-b - r) / a, (-b + r) / a};
        } else {
            if (!(c <= 0.0)) return {};
            side = {-inf, inf};
        }
        const Interval caps = slab_interval(qa, da, 0.5 * length);
        return {std::max(side.t0, caps.t0), std::min(side.t1, caps.t1)};
    }
    bool contains(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d q = p - centre;
        const double qa = q.dot(axis);
        return std::abs(qa) <= 0.5 * length && (q - qa * axis).squaredNorm() <= radius * radius;
    }
    // Bounds of the length of a ray of the bundle inside the cylinder. With every start inside
    // (the largest distance from the axis r and along it a over the box's corners: both convex),
    // the ray stays inside for at least min((R - r) / radial.hi, (L/2 - a) / axial.hi), as its
    // distance from the axis and along it change at most at those rates; any ray has left it
    // by min((R + r) / radial.lo, (L/2 + a) / axial.lo), and no chord is longer than the
    // diagonal sqrt(L^2 + 4 R^2).
    Bounds length_bounds(const RayBundle& b) const {
        double r = 0.0, a = 0.0;
        for (const Eigen::Vector3d& p : b.point_corners()) {
            const Eigen::Vector3d q = p - centre;
            const double qa = q.dot(axis);
            a = std::max(a, std::abs(qa));
            r = std::max(r, (q - qa * axis).norm());
        }
        const Bounds ax = b.axial(axis), rad = b.radial(axis, ax);
        const double h = 0.5 * length;
        const bool inside = r <= radius && a <= h;
        const double lo = inside ? std::min(ratio_or_infinity(radius - r, rad.hi),
                                            ratio_or_infinity(h - a, ax.hi))
                                 : 0.0;
        const double hi =
            std::min({ratio_or_infinity(radius + r, rad.lo), ratio_or_infinity(h + a, ax.lo),
                      std::sqrt(length * length + 4.0 * radius * radius)});
        return {std::min(lo, hi), hi};
    }
    // Moved by p -> t + r p.
    CylinderShape moved(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) const {
        CylinderShape s = *this;
        s.centre = t + r * centre;
        s.axis = (r * axis).normalized();
        return s;
    }
    std::string describe() const;
};

// A box: centre, its own axes (the columns of `axes`, orthonormal) and half sizes (mm).
struct BoxShape {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();

    Interval chord(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
        const Eigen::Vector3d q = axes.transpose() * (o - centre);
        const Eigen::Vector3d v = axes.transpose() * d;
        Interval r = slab_interval(q.x(), v.x(), half.x());
        for (int k = 1; k < 3; ++k) {
            const Interval s = slab_interval(q[k], v[k], half[k]);
            r = {std::max(r.t0, s.t0), std::min(r.t1, s.t1)};
        }
        return r;
    }
    bool contains(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d q = axes.transpose() * (p - centre);
        return (q.cwiseAbs().array() <= half.array()).all();
    }
    // Bounds of the length of a ray of the bundle inside the box: as the cylinder's, slab by
    // slab (a_k the largest |coordinate| along axis k over the corners).
    Bounds length_bounds(const RayBundle& b) const {
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& p : b.point_corners()) {
            a = a.cwiseMax((axes.transpose() * (p - centre)).cwiseAbs());
        }
        const bool inside = (a.array() <= half.array()).all();
        double lo = std::numeric_limits<double>::infinity();
        double hi = 2.0 * half.norm();
        for (int k = 0; k < 3; ++k) {
            const Bounds ax = b.axial(axes.col(k));
            lo = std::min(lo, ratio_or_infinity(half[k] - a[k], ax.hi));
            hi = std::min(hi, ratio_or_infinity(half[k] + a[k], ax.lo));
        }
        return {inside ? std::min(lo, hi) : 0.0, hi};
    }
    BoxShape moved(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) const {
        BoxShape s = *this;
        s.centre = t + r * centre;
        s.axes = r * axes;
        return s;
    }
    std::string describe() const;
};

// What Medium asks of a shape.
template <class S>
concept MediumShape = std::copy_constructible<S> &&
    requires(const S& s, const Eigen::Vector3d& v, const Eigen::Matrix3d& r, const RayBundle& b) {
    { s.chord(v, v) } -> std::same_as<Interval>;
    { s.contains(v) } -> std::same_as<bool>;
    { s.length_bounds(b) } -> std::same_as<Bounds>;
    { s.moved(r, v) } -> std::same_as<S>;
    { s.describe() } -> std::same_as<std::string>;
};

using Shape = std::variant<CylinderShape, BoxShape>;
static_assert(MediumShape<CylinderShape> && MediumShape<BoxShape>);

// One region: a shape of a material at a fill fraction; mu its attenuation (set by make()).
struct MediumRegion {
    Shape shape;
    const Material* material = nullptr;
    double fill = 1.0;
    Attenuation mu;

    // Throws ParameterError for a bad size, fill or missing material.
    static MediumRegion make(Shape shape, const Material& material, double fill = 1.0);
    Interval chord(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
        return std::visit([&](const auto& s) { return s.chord(o, d); }, shape);
    }
    bool contains(const Eigen::Vector3d& p) const {
        return std::visit([&](const auto& s) { return s.contains(p); }, shape);
    }
    Bounds length_bounds(const RayBundle& b) const {
        return std::visit([&](const auto& s) { return s.length_bounds(b); }, shape);
    }
    std::string describe() const;
};

// The covers of the detector faces: a slab of `material`, `thickness` mm.
struct HeadCovers {
    const Material* material = nullptr;
    double thickness = 0.0;
    Attenuation mu;

    static HeadCovers make(const Material& material, double thickness);
    bool present() const { return material != nullptr && thickness > 0.0; }
    // The optical depth of a photon at energy p 511 keV entering at cos theta to the normal.
    double optical_depth(double p, double cos_theta) const {
        return mu.at(p) * thickness / std::max(cos_theta, 1e-6);
    }
    std::string describe() const;
};

// A piece of a ray inside region `region`.
struct PathSegment {
    double t0 = 0.0, t1 = 0.0;
    std::size_t region = 0;
};

class Medium {
  public:
    static constexpr std::size_t max_regions = 8;
    using Segments = std::array<PathSegment, 2 * max_regions + 1>;

    std::vector<MediumRegion> regions;  // later regions win where they overlap
    HeadCovers covers;

    // Throws ParameterError for more than max_regions regions.
    void validate() const;
    bool has_regions() const { return !regions.empty(); }
    bool empty() const { return regions.empty() && !covers.present(); }

    // The pieces of the ray o + t d, 0 <= t < t_max, inside the medium, in order; their number.
    std::size_t segments(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                         Segments& out) const {
        const std::size_t n = regions.size();
        if (n == 1) {
            const Interval c = regions[0].chord(o, d);
            const double a = std::max(c.t0, 0.0), b = std::min(c.t1, t_max);
            out[0] = {a, b, 0};
            return b > a ? 1 : 0;
        }
        if (n == 2) {  // the usual drum: a wall and what it holds, at most three pieces
            const Interval c0 = regions[0].chord(o, d), c1 = regions[1].chord(o, d);
            const Interval a{std::max(c0.t0, 0.0), std::min(c0.t1, t_max)};
            const Interval b{std::max(c1.t0, 0.0), std::min(c1.t1, t_max)};
            std::size_t k = 0;
            if (b.empty()) {
                if (!a.empty()) out[k++] = {a.t0, a.t1, 0};
                return k;
            }
            if (!a.empty() && a.t0 < b.t0) out[k++] = {a.t0, std::min(a.t1, b.t0), 0};
            out[k++] = {b.t0, b.t1, 1};
            if (!a.empty() && a.t1 > b.t1) out[k++] = {std::max(a.t0, b.t1), a.t1, 0};
            return k;
        }
        std::array<Interval, max_regions> in{};
        std::array<double, 2 * max_regions> cuts{};
        std::size_t m = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const Interval c = regions[i].chord(o, d);
            in[i] = {std::max(c.t0, 0.0), std::min(c.t1, t_max)};
            if (in[i].empty()) continue;
            cuts[m++] = in[i].t0;
            cuts[m++] = in[i].t1;
        }
        for (std::size_t j = 1; j < m; ++j) {  // insertion sort: a few cuts
            const double x = cuts[j];
            std::size_t i = j;
            for (; i > 0 && cuts[i - 1] > x; --i) cuts[i] = cuts[i - 1];
            cuts[i] = x;
        }
        std::size_t k = 0;
        for (std::size_t j = 0; j + 1 < m; ++j) {
            const double a = cuts[j], b = cuts[j + 1];
            if (!(b > a)) continue;
            const double mid = 0.5 * (a + b);
            std::size_t owner = n;
            for (std::size_t i = 0; i < n; ++i) {
                if (in[i].t0 <= mid && mid < in[i].t1) owner = i;
            }
            if (owner == n) continue;
            if (k > 0 && out[k - 1].region == owner && out[k - 1].t1 == a) {
                out[k - 1].t1 = b;
            } else {
                out[k++] = {a, b, owner};
            }
        }
        return k;
    }

    // The integrals of mu_C and mu_R (511 keV) along the ray from o to o + t_max d.
    Attenuation optical_depth(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                              double t_max) const {
        Segments s;
        const std::size_t k = segments(o, d, t_max, s);
        Attenuation tau;
        for (std::size_t j = 0; j < k; ++j) {
            const double l = s[j].t1 - s[j].t0;
            tau.compton += l * regions[s[j].region].mu.compton;
            tau.rest += l * regions[s[j].region].mu.rest;
        }
        return tau;
    }
    // The same at photon energy p 511 keV, as one number.
    double optical_depth_at(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                            double p) const {
        const Attenuation tau = optical_depth(o, d, t_max);
        return p == 1.0 ? tau.total() : tau.at(p);
    }

    // Where the ray from o along d reaches the optical depth tau (511 keV): t and the
    // attenuation there. False if it leaves the medium (or reaches t_max) first.
    bool depth_point(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double tau,
                     double& t, Attenuation& there) const {
        Segments s;
        const std::size_t k = segments(o, d, t_max, s);
        double left = tau;
        for (std::size_t j = 0; j < k; ++j) {
            const Attenuation& mu = regions[s[j].region].mu;
            const double step = (s[j].t1 - s[j].t0) * mu.total();
            if (left < step) {
                t = s[j].t0 + left / mu.total();
                there = mu;
                return true;
            }
            left -= step;
        }
        return false;
    }

    // Bounds of the optical depth (511 keV) of the path of any ray of the bundle through the
    // medium, up to where it leaves it or (the lower bound) has run `reach` mm, a lower bound
    // of where it may stop (medium.cpp).
    Bounds depth_bounds(const RayBundle& b,
                        double reach = std::numeric_limits<double>::infinity()) const;

    // Every region moved from the track's frame as the placement moves the track.
    Medium placed(const Placement& placement, const Eigen::Vector3d& fov_centre) const;
    // Every region shifted by s (mm).
    Medium shifted(const Eigen::Vector3d& s) const;
    // One line per region and one for the covers ("none" if empty).
    std::string describe() const;
};

// "cylinder:radius=R,length=L,material=M[,fill=F][,axis=x|y|z|AX:AY:AZ][,centre=X:Y:Z]" or
// "box:size=WX:WY:WZ,material=M[,fill=F][,centre=X:Y:Z]" (mm, in the track's frame; the
// cylinder's axis z and the centres at the origin unless given). Throws ParameterError naming
// the key and what was expected.
MediumRegion parse_medium_region(std::string_view spec);
// "MATERIAL:THICKNESS_MM". Throws ParameterError.
HeadCovers parse_head_covers(std::string_view spec);

}  // namespace peptkit::forward
