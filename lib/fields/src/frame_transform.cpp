// Camera frame to drum frame: shift to the origin, then the rotations in order
// (frame_transform.hpp).
#include "peptkit/fields/frame_transform.hpp"

#include <cmath>
#include <optional>
#include <string_view>

#include "peptkit/core/axis_rotations.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/text_items.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::fields {

namespace {

using Matrix = std::array<double, 9>;

constexpr Matrix identity{1, 0, 0, 0, 1, 0, 0, 0, 1};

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
    const std::vector<std::string_view> items = core::split_items(text);
    std::array<double, 3> o{};
    if (items.size() != 3) {
        throw core::ParameterError(what + ": expected X,Y,Z (three numbers in mm), got '" + text +
                                   "'");
    }
    for (std::size_t a = 0; a < 3; ++a) {
        const std::optional<double> v = core::parse_number(items[a]);
        if (!v || !std::isfinite(*v)) {
            throw core::ParameterError(what + ": '" + std::string(core::trim(items[a])) +
                                       "' is not a finite number (expected X,Y,Z in mm)");
        }
        o[a] = *v;
    }
    return o;
}

std::array<double, 9> parse_rotation(const std::string& text, const std::string& what) {
    return core::rotation_matrix(core::parse_axis_rotations(text, what));
}

FrameTransform make_frame_transform(const std::string& origin_text, const std::string& rotate_text,
                                    const std::string& origin_what,
                                    const std::string& rotate_what) {
    FrameTransform f;
    if (!core::trim(origin_text).empty()) f.origin = parse_origin(origin_text, origin_what);
    f.rotation = parse_rotation(rotate_text, rotate_what);
    return f;
}

}  // namespace peptkit::fields
