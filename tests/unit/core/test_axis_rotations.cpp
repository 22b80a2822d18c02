// The one parser of rotations about the frame's axes (core/axis_rotations.hpp) and the two
// matrices built on it: pept-fields' exact quarter turns and sim-tracer's placement (Eigen's
// angle-axis form, kept bit for bit). Closed-form rotations, composition in order, the syntax
// both accept and the messages both give.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/core/axis_rotations.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/fields/frame_transform.hpp"
#include "peptkit/forward/placement.hpp"

namespace {

using peptkit::core::AxisRotation;
using peptkit::core::ParameterError;
using peptkit::core::parse_axis_rotations;
using peptkit::core::rotation_matrix;

std::string error_of(const std::string& text, const std::string& what = {}) {
    try {
        parse_axis_rotations(text, what);
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "no error";
}

std::array<double, 3> turned(const std::array<double, 9>& r, const std::array<double, 3>& v) {
    return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
            r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

TEST(AxisRotations, ItemsInOrderWithTheirAxesAndAngles) {
    const std::vector<AxisRotation> r = parse_axis_rotations(" x:90 , Y:-12.5,z:+3e1 ");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[0].axis, 0);
    EXPECT_EQ(r[0].degrees, 90.0);
    EXPECT_EQ(r[1].axis, 1);
    EXPECT_EQ(r[1].degrees, -12.5);
    EXPECT_EQ(r[2].axis, 2);
    EXPECT_EQ(r[2].degrees, 30.0);
    // axis=AXIS is the rotation taking that axis onto z; axis=z is none.
    const std::vector<AxisRotation> a = parse_axis_rotations("axis=x, axis= y ,axis=Z");
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].axis, 1);
    EXPECT_EQ(a[0].degrees, -90.0);
    EXPECT_EQ(a[1].axis, 0);
    EXPECT_EQ(a[1].degrees, 90.0);
    EXPECT_TRUE(parse_axis_rotations("").empty());
    EXPECT_TRUE(parse_axis_rotations("  \t").empty());
    // Items already split: the same rotations; none is none.
    const std::vector<std::string> items{" x:90 ", " Y:-12.5", "z:+3e1 "};
    const std::vector<AxisRotation> b = parse_axis_rotations(std::span<const std::string>(items));
    ASSERT_EQ(b.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(b[k].axis, r[k].axis);
        EXPECT_EQ(b[k].degrees, r[k].degrees);
    }
    EXPECT_TRUE(parse_axis_rotations(std::span<const std::string>()).empty());
}

TEST(AxisRotations, QuarterTurnsExactAndRightHanded) {
    using V = std::array<double, 3>;
    const auto m = [](const char* text) { return rotation_matrix(parse_axis_rotations(text)); };
    // A positive angle turns y towards z about x, z towards x about y, x towards y about z.
    EXPECT_EQ(turned(m("x:90"), {0, 1, 0}), (V{0, 0, 1}));
    EXPECT_EQ(turned(m("y:90"), {0, 0, 1}), (V{1, 0, 0}));
    EXPECT_EQ(turned(m("z:90"), {1, 0, 0}), (V{0, 1, 0}));
    EXPECT_EQ(turned(m("axis=x"), {1, 0, 0}), (V{0, 0, 1}));
    EXPECT_EQ(turned(m("axis=y"), {0, 1, 0}), (V{0, 0, 1}));
    EXPECT_EQ(m("z:-270"), m("z:90"));
    EXPECT_EQ(m("x:720"), m(""));
    // In order: x:90 takes y to z, then z:90 leaves z and takes x to y.
    EXPECT_EQ(turned(m("x:90,z:90"), {0, 1, 0}), (V{0, 0, 1}));
    EXPECT_EQ(turned(m("x:90,z:90"), {1, 0, 0}), (V{0, 1, 0}));
    // A general angle: cos and sin of it, and the composition is the product R_2 R_1.
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    const V p = turned(m("z:30"), {1, 0, 0});
    EXPECT_NEAR(p[0], c, 1e-16);
    EXPECT_NEAR(p[1], s, 1e-16);
    EXPECT_EQ(p[2], 0.0);
    const V v{0.3, -1.2, 2.5};
    const V once = turned(m("y:-37.5,x:12"), v);
    const V twice = turned(m("x:12"), turned(m("y:-37.5"), v));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(once[a], twice[a], 1e-15);
}

// The library names no option; a program's comes first when it gives one.
TEST(AxisRotations, MalformedItemsNamedWithTheProblem) {
    const std::string expected =
        "expected AXIS:DEGREES or axis=AXIS items with AXIS x, y or z, separated by commas (e.g. "
        "x:90,z:-30 or axis=y)";
    EXPECT_EQ(error_of("x90"), "rotation 'x90': " + expected);
    EXPECT_EQ(error_of("y:90, x:ten"), "rotation 'x:ten': " + expected);
    EXPECT_EQ(error_of("x:90,"), "rotation '': " + expected);
    EXPECT_EQ(error_of("x:inf"), "rotation 'x:inf': " + expected);
    EXPECT_EQ(error_of("x:nan"), "rotation 'x:nan': " + expected);
    EXPECT_EQ(error_of("x:1e999"), "rotation 'x:1e999': " + expected);
    EXPECT_EQ(error_of("x:"), "rotation 'x:': " + expected);
    EXPECT_EQ(error_of("q:90"), "rotation 'q:90': unknown axis 'q' (x, y or z)");
    EXPECT_EQ(error_of(":90"), "rotation ':90': unknown axis '' (x, y or z)");
    EXPECT_EQ(error_of("axis=w"), "rotation 'axis=w': unknown axis 'w' (x, y or z)");
    EXPECT_EQ(error_of("x:\x01"), "rotation 'x:\\x01': " + expected);
    EXPECT_EQ(error_of("q:90", "--rotate"),
              "--rotate: rotation 'q:90': unknown axis 'q' (x, y or z)");
}

// pept-fields and sim-tracer read the same text the same way: the same items accepted, the same
// messages; and each keeps the matrices it always made (fields: exact quarter turns; forward:
// Eigen's angle-axis matrices, which sim-tracer's outputs are made with).
TEST(AxisRotations, FieldsAndForwardShareTheParser) {
    auto fields_error = [](const std::string& text) {
        try {
            (void)peptkit::fields::parse_rotation(text);
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    auto forward_error = [](const std::string& text) {
        try {
            (void)peptkit::forward::parse_rotation(std::string_view(text));
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    for (const char* text : {"x:90", " x : 90 ,z:-30", "axis=y,z:25", "x90", "q:90", "x:inf",
                             "axis=w", "x:90,", "y:+12.5"}) {
        EXPECT_EQ(fields_error(text), forward_error(text)) << text;
        EXPECT_EQ(fields_error(text), error_of(text)) << text;
    }
    for (const char* text : {"x:90", "y:90", "x:90,z:-30", "y:12.5, Z:-7,x:+3", "axis=x,z:200"}) {
        // forward: the product of Eigen's angle-axis matrices, in order, as placement always made
        // it.
        Eigen::Matrix3d want = Eigen::Matrix3d::Identity();
        for (const AxisRotation& k : parse_axis_rotations(text)) {
            want = Eigen::AngleAxisd(k.degrees * M_PI / 180.0, Eigen::Vector3d::Unit(k.axis))
                       .toRotationMatrix() *
                   want;
        }
        const Eigen::Matrix3d got = peptkit::forward::parse_rotation(std::string_view(text));
        for (int i = 0; i < 9; ++i) EXPECT_EQ(got.data()[i], want.data()[i]) << text;
        // fields: the core's matrix; the two agree to rounding.
        const std::array<double, 9> exact = peptkit::fields::parse_rotation(text);
        EXPECT_EQ(exact, rotation_matrix(parse_axis_rotations(text))) << text;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(exact[3 * i + j], got(i, j), 1e-15) << text;
    }
}

}  // namespace
