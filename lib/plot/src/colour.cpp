#include "peptkit/plot/colour.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace peptkit::plot {

namespace {

constexpr std::array<double, 3> white{0.95047, 1.0, 1.08883};  // D65
constexpr double delta = 6.0 / 29.0;

double to_linear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double to_gamma(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
double lab_f(double t) {
    return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
}
double lab_f_inverse(double t) {
    return t > delta ? t * t * t : 3.0 * delta * delta * (t - 4.0 / 29.0);
}

}  // namespace

Lab to_cielab(const Rgb& c) {
    const double r = to_linear(c.r), g = to_linear(c.g), b = to_linear(c.b);
    const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
    const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
    const double fx = lab_f(x / white[0]), fy = lab_f(y / white[1]), fz = lab_f(z / white[2]);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Rgb from_cielab(const Lab& c) {
    const double fy = (c.l + 16.0) / 116.0;
    const double x = white[0] * lab_f_inverse(fy + c.a / 500.0);
    const double y = white[1] * lab_f_inverse(fy);
    const double z = white[2] * lab_f_inverse(fy - c.b / 200.0);
    const double r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
    const double g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
    const double b = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
    return {to_gamma(r), to_gamma(g), to_gamma(b)};
}

}  // namespace peptkit::plot
