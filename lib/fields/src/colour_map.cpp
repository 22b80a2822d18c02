#include "peptkit/fields/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace peptkit::fields {

namespace {

constexpr std::array<double, 3> kWhite{0.95047, 1.0, 1.08883};  // D65
constexpr double kDelta = 6.0 / 29.0;

double to_linear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double to_gamma(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
double lab_f(double t) {
    return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3.0 * kDelta * kDelta) + 4.0 / 29.0;
}
double lab_f_inverse(double t) {
    return t > kDelta ? t * t * t : 3.0 * kDelta * kDelta * (t - 4.0 / 29.0);
}

// viridis sampled at t = k / 17 (see the header), sRGB.
constexpr std::array<Rgb, 18> kViridisSamples{{{0.2670, 0.0049, 0.3294},
                                               {0.2819, 0.0897, 0.4124},
                                               {0.2803, 0.1657, 0.4765},
                                               {0.2637, 0.2376, 0.5188},
                                               {0.2374, 0.3052, 0.5419},
                                               {0.2086, 0.3678, 0.5527},
                                               {0.1823, 0.4262, 0.5571},
                                               {0.1592, 0.4822, 0.5581},
                                               {0.1378, 0.5375, 0.5549},
                                               {0.1211, 0.5927, 0.5446},
                                               {0.1281, 0.6477, 0.5235},
                                               {0.1807, 0.7014, 0.4882},
                                               {0.2741, 0.7520, 0.4366},
                                               {0.3952, 0.7975, 0.3678},
                                               {0.5356, 0.8358, 0.2819},
                                               {0.6889, 0.8654, 0.1827},
                                               {0.8456, 0.8873, 0.0997},
                                               {0.9932, 0.9062, 0.1439}}};

// The diverging map's three anchors in CIELAB: low end, middle, high end.
constexpr Lab kBlue{40.0, 14.0, -55.0};
constexpr Lab kNeutral{96.0, 0.0, 1.5};
constexpr Lab kRed{40.0, 50.0, 30.0};

Lab mix(const Lab& p, const Lab& q, double u) {
    return {p.l + u * (q.l - p.l), p.a + u * (q.a - p.a), p.b + u * (q.b - p.b)};
}

// Piecewise-linear interpolation in CIELAB between the samples, converted once.
class LabRamp {
  public:
    LabRamp() {
        for (std::size_t k = 0; k < kViridisSamples.size(); ++k) {
            knots_[k] = to_cielab(kViridisSamples[k]);
        }
    }
    Rgb at(double t) const {
        const double x = t * static_cast<double>(knots_.size() - 1);
        const std::size_t j = std::min(static_cast<std::size_t>(x), knots_.size() - 2);
        return from_cielab(mix(knots_[j], knots_[j + 1], x - static_cast<double>(j)));
    }

  private:
    std::array<Lab, kViridisSamples.size()> knots_{};
};

}  // namespace

Lab to_cielab(const Rgb& c) {
    const double r = to_linear(c.r), g = to_linear(c.g), b = to_linear(c.b);
    const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
    const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
    const double fx = lab_f(x / kWhite[0]), fy = lab_f(y / kWhite[1]), fz = lab_f(z / kWhite[2]);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Rgb from_cielab(const Lab& c) {
    const double fy = (c.l + 16.0) / 116.0;
    const double x = kWhite[0] * lab_f_inverse(fy + c.a / 500.0);
    const double y = kWhite[1] * lab_f_inverse(fy);
    const double z = kWhite[2] * lab_f_inverse(fy - c.b / 200.0);
    const double r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
    const double g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
    const double b = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
    return {to_gamma(r), to_gamma(g), to_gamma(b)};
}

Rgb viridis(double t) {
    if (std::isnan(t)) return nan_colour(ColourScale::viridis);
    static const LabRamp ramp;
    return ramp.at(std::clamp(t, 0.0, 1.0));
}

Rgb diverging(double t) {
    if (std::isnan(t)) return nan_colour(ColourScale::diverging);
    t = std::clamp(t, 0.0, 1.0);
    return from_cielab(t < 0.5 ? mix(kBlue, kNeutral, 2.0 * t)
                               : mix(kNeutral, kRed, 2.0 * t - 1.0));
}

Rgb colour_at(ColourScale scale, double t) {
    return scale == ColourScale::viridis ? viridis(t) : diverging(t);
}

Rgb nan_colour(ColourScale scale) {
    return scale == ColourScale::viridis ? Rgb{0.84, 0.84, 0.84} : Rgb{0.55, 0.55, 0.55};
}

}  // namespace peptkit::fields
