#include "peptkit/forward/placement.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/core/axis_rotations.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/printf_text.hpp"
#include "peptkit/core/text_items.hpp"

namespace peptkit::forward {

namespace {

// The rotations as one matrix, each by Eigen's angle-axis form, R = R_n ... R_1.
Eigen::Matrix3d eigen_rotation(const std::vector<core::AxisRotation>& rotations) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (const core::AxisRotation& k : rotations) {
        r = Eigen::AngleAxisd(k.degrees * M_PI / 180.0, Eigen::Vector3d::Unit(k.axis))
                .toRotationMatrix() *
            r;
    }
    return r;
}

}  // namespace

void Placement::apply(double* x, double* y, double* z, std::size_t n,
                      const Eigen::Vector3d& fov_centre) const {
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p = to_scanner({x[i], y[i], z[i]}, fov_centre);
        x[i] = p.x();
        y[i] = p.y();
        z[i] = p.z();
    }
}

std::string Placement::describe() const {
    return core::printf_text("%s + (%g, %g, %g) mm + R p, R = [%g %g %g; %g %g %g; %g %g %g]",
                             centred ? "FOV centre" : "scanner origin", offset.x(), offset.y(),
                             offset.z(), rotation(0, 0), rotation(0, 1), rotation(0, 2),
                             rotation(1, 0), rotation(1, 1), rotation(1, 2), rotation(2, 0),
                             rotation(2, 1), rotation(2, 2));
}

Eigen::Matrix3d parse_rotation(std::string_view text) {
    return eigen_rotation(core::parse_axis_rotations(text));
}

Eigen::Matrix3d parse_rotation(std::span<const std::string> items) {
    return eigen_rotation(core::parse_axis_rotations(items));
}

Eigen::Vector3d parse_offset(std::string_view text) {
    const std::vector<std::string_view> parts = core::split_items(text);
    Eigen::Vector3d v;
    bool ok = parts.size() == 3;
    for (Eigen::Index a = 0; ok && a < 3; ++a) {
        const std::optional<double> d = core::parse_number(parts[static_cast<std::size_t>(a)]);
        ok = d && std::isfinite(*d);
        if (ok) v[a] = *d;
    }
    if (!ok) {
        throw core::ParameterError("offset '" + std::string(text) +
                                   "': expected three numbers DX,DY,DZ in mm, e.g. 0,-20,35");
    }
    return v;
}

}  // namespace peptkit::forward
