// Camera frame to drum frame: shift to the origin, then the rotations in order
// (frame_transform.hpp).
#include "peptkit/fields/frame_transform.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string_view>

#include "peptkit/core/error.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::fields {

namespace {

using Matrix = std::array<double, 9>;

constexpr Matrix identity{1, 0, 0, 0, 1, 0, 0, 0, 1};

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

std::vector<std::string_view> split_commas(std::string_view text) {
    std::vector<std::string_view> items;
    std::size_t from = 0;
    for (;;) {
        const std::size_t to = text.find(',', from);
        items.push_back(trim(text.substr(from, to == std::string_view::npos ? to : to - from)));
        if (to == std::string_view::npos) break;
        from = to + 1;
    }
    return items;
}

bool parse_double(std::string_view text, double& out) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end && !text.empty() && std::isfinite(out);
}

int axis_of(std::string_view name) {
    if (name == "x" || name == "X") return 0;
    if (name == "y" || name == "Y") return 1;
    if (name == "z" || name == "Z") return 2;
    return -1;
}

}  // namespace

bool FrameTransform::is_identity() const {
    return origin == std::array<double, 3>{} && rotation == identity;
}

void FrameTransform::apply_vector(double& x, double& y, double& z) const {
    const Matrix& r = rotation;
    const double a = r[0] * x + r[1] * y + r[2] * z;
    const double b = r[3] * x + r[4] * y + r[5] * z;
    const double c = r[6] * x + r[7] * y + r[8] * z;
    x = a;
    y = b;
    z = c;
}

void FrameTransform::apply_position(double& x, double& y, double& z) const {
    x -= origin[0];
    y -= origin[1];
    z -= origin[2];
    apply_vector(x, y, z);
}

void FrameTransform::apply_positions(std::vector<double>& x, std::vector<double>& y,
                                     std::vector<double>& z) const {
    if (is_identity()) return;
    for (std::size_t i = 0; i < x.size(); ++i) apply_position(x[i], y[i], z[i]);
}

void FrameTransform::apply_vectors(std::vector<double>& x, std::vector<double>& y,
                                   std::vector<double>& z) const {
    if (rotation == identity) return;
    for (std::size_t i = 0; i < x.size(); ++i) apply_vector(x[i], y[i], z[i]);
}

void FrameTransform::apply(TracerPath& path) const {
    apply_positions(path.x, path.y, path.z);
    if (path.has_velocity()) apply_vectors(path.vx, path.vy, path.vz);
}

std::array<double, 3> parse_origin(const std::string& text, const std::string& what) {
    const auto items = split_commas(text);
    std::array<double, 3> o{};
    if (items.size() != 3) {
        throw ParameterError(what + ": expected X,Y,Z (three numbers in mm), got '" + text + "'");
    }
    for (int a = 0; a < 3; ++a) {
        if (!parse_double(items[a], o[a])) {
            throw ParameterError(what + ": '" + std::string(items[a]) +
                                 "' is not a finite number (expected X,Y,Z in mm)");
        }
    }
    return o;
}

std::array<double, 9> parse_rotation(const std::string& text, const std::string& what) {
    Matrix r = identity;
    if (trim(text).empty()) return r;
    for (std::string_view item : split_commas(text)) {
        // "--rotate: 'ITEM': PROBLEM (expected ...)".
        auto fail = [&](const char* problem) {
            std::string m = what;
            m.append(": '").append(item).append("': ").append(problem);
            m.append(
                " (expected items AXIS:DEGREES or axis=AXIS, AXIS one of x, y, z, separated "
                "by commas, e.g. 'x:90' or 'axis=y,z:30')");
            throw ParameterError(m);
        };
        if (item.starts_with("axis=")) {
            const int a = axis_of(trim(item.substr(5)));
            if (a < 0) fail("unknown axis");
            // The camera axis a onto z: x by -90 degrees about y, y by 90 degrees about x.
            if (a == 0) r = multiply(about_axis(1, -90.0), r);
            if (a == 1) r = multiply(about_axis(0, 90.0), r);
            continue;
        }
        const std::size_t colon = item.find(':');
        if (colon == std::string_view::npos) fail("no ':'");
        const int a = axis_of(trim(item.substr(0, colon)));
        if (a < 0) fail("unknown axis");
        double degrees = 0.0;
        if (!parse_double(item.substr(colon + 1), degrees))
            fail("the angle is not a finite number");
        r = multiply(about_axis(a, degrees), r);
    }
    return r;
}

FrameTransform make_frame_transform(const std::string& origin_text,
                                    const std::string& rotate_text) {
    FrameTransform f;
    if (!trim(origin_text).empty()) f.origin = parse_origin(origin_text);
    f.rotation = parse_rotation(rotate_text);
    return f;
}

}  // namespace peptkit::fields
