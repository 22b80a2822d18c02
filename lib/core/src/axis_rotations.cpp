// Rotations about the frame's axes read from text, and their matrix (axis_rotations.hpp).
#include "peptkit/core/axis_rotations.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "peptkit/core/error.hpp"
#include "peptkit/core/quoted_text.hpp"
#include "peptkit/core/text_items.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::core {

namespace {

using Matrix = std::array<double, 9>;

constexpr Matrix identity{1, 0, 0, 0, 1, 0, 0, 0, 1};

int axis_of(std::string_view name) {
    if (name == "x" || name == "X") return 0;
    if (name == "y" || name == "Y") return 1;
    if (name == "z" || name == "Z") return 2;
    return -1;
}

[[noreturn]] void refuse(std::string_view item, const std::string& what,
                         const std::string& problem) {
    throw ParameterError((what.empty() ? std::string() : what + ": ") + "rotation '" +
                         quoted_text(item, 80) + "': " + problem);
}

// One item, appended to `out` (nothing for axis=z).
void parse_item(std::string_view item, const std::string& what, std::vector<AxisRotation>& out) {
    item = trim(item);
    if (item.starts_with("axis=")) {
        const std::string_view name = trim(item.substr(5));
        const int a = axis_of(name);
        if (a < 0) refuse(item, what, "unknown axis '" + quoted_text(name, 80) + "' (x, y or z)");
        // The axis a onto z: x by -90 degrees about y, y by 90 degrees about x.
        if (a == 0) out.push_back({1, -90.0});
        if (a == 1) out.push_back({0, 90.0});
        return;
    }
    const std::size_t colon = item.find(':');
    const std::optional<double> degrees =
        colon == std::string_view::npos ? std::nullopt : parse_number(item.substr(colon + 1));
    if (!degrees || !std::isfinite(*degrees)) {
        refuse(item, what,
               "expected AXIS:DEGREES or axis=AXIS items with AXIS x, y or z, separated by "
               "commas (e.g. x:90,z:-30 or axis=y)");
    }
    const std::string_view name = trim(item.substr(0, colon));
    const int a = axis_of(name);
    if (a < 0) refuse(item, what, "unknown axis '" + quoted_text(name, 80) + "' (x, y or z)");
    out.push_back({a, *degrees});
}

Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    return c;
}

// The rotation by `degrees` about axis a (0, 1, 2). Multiples of 90 degrees are exact.
Matrix about_axis(int a, double degrees) {
    double c = 0.0, s = 0.0;
    const double quarter = degrees / 90.0;
    if (quarter == std::round(quarter)) {
        const int q = static_cast<int>(std::fmod(std::fmod(quarter, 4.0) + 4.0, 4.0));
        constexpr double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        c = cs[q][0];
        s = cs[q][1];
    } else {
        const double r = degrees * std::numbers::pi / 180.0;
        c = std::cos(r);
        s = std::sin(r);
    }
    // The two other axes (b, d) in cyclic order: rotating b towards d.
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    Matrix m{};
    m[3 * a + a] = 1.0;
    m[3 * b + b] = c;
    m[3 * b + d] = -s;
    m[3 * d + b] = s;
    m[3 * d + d] = c;
    return m;
}

}  // namespace

std::vector<AxisRotation> parse_axis_rotations(std::string_view text, const std::string& what) {
    std::vector<AxisRotation> out;
    if (trim(text).empty()) return out;
    for (std::string_view item : split_items(text)) parse_item(item, what, out);
    return out;
}

std::vector<AxisRotation> parse_axis_rotations(std::span<const std::string> items,
                                               const std::string& what) {
    std::vector<AxisRotation> out;
    for (const std::string& item : items) parse_item(item, what, out);
    return out;
}

std::array<double, 9> rotation_matrix(std::span<const AxisRotation> rotations) {
    Matrix r = identity;
    for (const AxisRotation& k : rotations) r = multiply(about_axis(k.axis, k.degrees), r);
    return r;
}

}  // namespace peptkit::core
