// Placement: where the rig (the drum frame of a simulation, or any track's frame) sits in the
// scanner.
//
//     p_scanner = origin + offset + R p_track,    origin = the scanner's FOV centre
//
// so by default (R = I, offset = 0) a track's origin sits at the centre of the field of view,
// and LORs come out in the scanner's own coordinates, as a real recording would. R is built
// from rotations about the scanner axes applied in the order given ("x:90,z:30": first 90 deg
// about x, then 30 deg about z; right-handed, degrees). With `centred = false` the origin is the
// scanner frame's own origin (for tracks already in scanner coordinates).
// Example: the drum frame has its axis along z; with the Forte (z between the heads) the
// default places the axis along the line between the heads; "y:90" turns it along x.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

namespace peptkit::forward {

struct Placement {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // mm, scanner axes
    bool centred = true;

    Eigen::Vector3d to_scanner(const Eigen::Vector3d& p, const Eigen::Vector3d& fov_centre) const {
        return (centred ? fov_centre : Eigen::Vector3d::Zero()) + offset + rotation * p;
    }
    // Applies the placement to every position of a track (x, y, z columns in place).
    void apply(double* x, double* y, double* z, std::size_t n,
               const Eigen::Vector3d& fov_centre) const;
    std::string describe() const;
};

// "x:90,z:-30" -> rotation (degrees about scanner axes, applied in order); "" -> identity. The
// text is read by parse_axis_rotations (core/axis_rotations.hpp: its syntax, also axis=AXIS, and
// its messages); each item's matrix is Eigen's angle-axis one, as sim-tracer has always placed
// tracks (a quarter turn is exact there only to rounding). Throws ParameterError on bad text.
Eigen::Matrix3d parse_rotation(std::string_view text);
// The same from items already split at the commas ({"x:90", "z:-30"}; none: identity), as a
// command line's list option gives them; an error names the item.
Eigen::Matrix3d parse_rotation(std::span<const std::string> items);
// "dx,dy,dz" (mm) -> vector. Throws ParameterError on bad text.
Eigen::Vector3d parse_offset(std::string_view text);

}  // namespace peptkit::forward
