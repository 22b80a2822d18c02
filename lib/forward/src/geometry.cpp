#include "peptkit/forward/geometry.hpp"

#include <cstdio>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

namespace {

void require_positive(double v, const std::string& what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
        throw core::ParameterError(what + " must be > 0 mm, got " + core::format_g(v));
    }
}

}  // namespace

ParallelPlates::ParallelPlates(const Params& p) : p_(p) {
    require_positive(p.separation, "head separation");
    require_positive(p.width, "active area width");
    require_positive(p.height, "active area height");
    if (!std::isfinite(p.x0) || !std::isfinite(p.y0)) {
        throw core::ParameterError("active area corner must be finite");
    }
    p.crystal.validate();
    x1_ = p.x0 + p.width;
    y1_ = p.y0 + p.height;
    z_rec0_ = -p.crystal.recorded_depth;
    z_rec1_ = p.separation + p.crystal.recorded_depth;
}

std::string ParallelPlates::describe() const {
    return "parallel plates: active area " + core::format_g(p_.width) + " x " +
           core::format_g(p_.height) + " mm, " + core::format_g(p_.separation) +
           " mm apart, crystals " + core::format_g(p_.crystal.thickness) + " mm";
}

bool ParallelPlates::on_active_area(const Eigen::Vector3d& p, double tol) const {
    const bool depth = std::abs(p.z() - z_rec0_) <= tol || std::abs(p.z() - z_rec1_) <= tol;
    return depth && p.x() >= p_.x0 - tol && p.x() <= x1_ + tol && p.y() >= p_.y0 - tol &&
           p.y() <= y1_ + tol;
}

Cylinder::Cylinder(const Params& p) : p_(p) {
    require_positive(p.radius, "ring radius");
    require_positive(p.length, "axial length");
    p.crystal.validate();
    outer_ = p.radius + p.crystal.thickness;
    r_rec_ = p.radius + p.crystal.recorded_depth;
    half_length_ = 0.5 * p.length;
    max_chord_ = std::sqrt(outer_ * outer_ - p.radius * p.radius);
}

std::string Cylinder::describe() const {
    return "cylinder: ring radius " + core::format_g(p_.radius) + " mm, axial length " +
           core::format_g(p_.length) + " mm, crystals " + core::format_g(p_.crystal.thickness) +
           " mm";
}

bool Cylinder::on_active_area(const Eigen::Vector3d& p, double tol) const {
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    return std::abs(rho - r_rec_) <= tol && std::abs(p.z()) <= half_length_ + tol;
}

}  // namespace peptkit::forward
