// Rotations about the axes of a frame, as text: the value of sim-tracer's and pept-fields'
// --rotate, read by one parser.
//
// Items separated by commas, applied one after another, each one of
//   AXIS:DEGREES   DEGREES about the frame's axis AXIS (x, y or z, either case), by the right-hand
//                  rule: a positive angle turns y towards z about x, z towards x about y, x
//                  towards y about z; e.g. "x:90", "z:-30", "y:+12.5";
//   axis=AXIS      the rotation that takes the axis AXIS onto z: axis=x is y:-90, axis=y is
//                  x:90, axis=z is none.
// Blanks around items, axes and angles are allowed; an empty or blank text is no rotation. With
// R_k the rotation of the k-th item, R = R_n ... R_2 R_1; angles in degrees.
//
// A malformed item is a ParameterError naming it:
//   rotation 'x90': expected AXIS:DEGREES or axis=AXIS items ... (e.g. x:90,z:-30 or axis=y)
//   rotation 'q:90': unknown axis 'q' (x, y or z)
// (an angle that is not a finite number is malformed), after "WHAT: " when `what` is given: a
// program names its option there; the library names none.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace peptkit::core {

struct AxisRotation {
    int axis = 2;  // 0 x, 1 y, 2 z
    double degrees = 0.0;
};

// The rotations of a text as above (axis=AXIS as its AXIS:DEGREES equivalent, axis=z as none).
std::vector<AxisRotation> parse_axis_rotations(std::string_view text, const std::string& what = {});
// The same from items already split at the commas ({"x:90", "z:-30"}; none: no rotation), as a
// command line's list option gives them.
std::vector<AxisRotation> parse_axis_rotations(std::span<const std::string> items,
                                               const std::string& what = {});

// R = R_n ... R_1 (row-major). Quarter turns are exact: the cosine and sine of a multiple of 90
// degrees are taken as 0 and +-1, so that axes go onto axes without rounding.
std::array<double, 9> rotation_matrix(std::span<const AxisRotation> rotations);

}  // namespace peptkit::core
