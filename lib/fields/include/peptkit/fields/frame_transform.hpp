// The rigid transform from the camera (scanner) frame to the drum frame, in which the drum axis
// is z: p_drum = R (p_camera - origin), v_drum = R v_camera (mm, mm/ms).
//
// The origin X,Y,Z (mm, camera frame): the point that becomes (0, 0, 0), e.g. the drum's centre.
// The rotation SPEC (pept-fields' --rotate): rotations applied one after another, each about an
// axis of the frame (right-hand rule: a positive angle turns y towards z about x, z towards x
// about y, x towards y about z), after the shift to the origin:
//   "x:90"          90 degrees about x (the camera's y axis becomes the drum's z axis);
//   "y:-90,z:30"    -90 degrees about y (x becomes z), then 30 degrees about z;
//   "axis=x"        the rotation that takes the camera's x axis onto z (the same as "y:-90"),
//   "axis=y"        ... its y axis onto z ("x:90"), "axis=z" none; may be followed by more items.
// With R_k the rotation of the k-th item, R = R_n ... R_2 R_1. Angles in degrees.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

struct FrameTransform {
    std::array<double, 3> origin{};                             // mm, camera frame
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major R

    bool is_identity() const;
    // In place: a position, a vector (velocity).
    void apply_position(double& x, double& y, double& z) const;
    void apply_vector(double& x, double& y, double& z) const;
    // Positions, and velocities when the path has them.
    void apply(TracerPath& path) const;
    // Arrays of positions (x, y, z of equal length) and, if not null, of vectors.
    void apply_positions(std::vector<double>& x, std::vector<double>& y,
                         std::vector<double>& z) const;
    void apply_vectors(std::vector<double>& x, std::vector<double>& y,
                       std::vector<double>& z) const;
};

// "X,Y,Z" (mm). Throws ParameterError naming `what` for other text or non-finite values.
std::array<double, 3> parse_origin(const std::string& text, const std::string& what = "origin");
// The rotation of a SPEC as above (empty text: identity), read by parse_axis_rotations
// (core/axis_rotations.hpp: the same syntax and messages as sim-tracer's placement), quarter
// turns exact. Throws ParameterError naming the item, after "WHAT: " when `what` is given, for
// an unknown axis, a missing or non-finite angle, or a malformed item.
std::array<double, 9> parse_rotation(const std::string& text, const std::string& what = {});
// Both at once (empty texts: the identity); `origin_what` and `rotate_what` as above (a program
// names its options there).
FrameTransform make_frame_transform(const std::string& origin_text, const std::string& rotate_text,
                                    const std::string& origin_what = "origin",
                                    const std::string& rotate_what = {});

}  // namespace peptkit::fields
