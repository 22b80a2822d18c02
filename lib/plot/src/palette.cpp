#include "peptkit/plot/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace peptkit::plot {

namespace {

// viridis sampled at t = k / 17 (see the header), sRGB.
constexpr std::array<Rgb, 18> viridis_samples{{{0.2670, 0.0049, 0.3294},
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
constexpr Lab blue{40.0, 14.0, -55.0};
constexpr Lab neutral{96.0, 0.0, 1.5};
constexpr Lab red{40.0, 50.0, 30.0};

Lab mix(const Lab& p, const Lab& q, double u) {
    return {p.l + u * (q.l - p.l), p.a + u * (q.a - p.a), p.b + u * (q.b - p.b)};
}

// The series' colours (Okabe & Ito 2008).
constexpr std::array<Rgb, 8> series_colours{{{0.0, 0.447, 0.698},
                                             {0.835, 0.369, 0.0},
                                             {0.0, 0.620, 0.451},
                                             {0.800, 0.475, 0.655},
                                             {0.902, 0.624, 0.0},
                                             {0.337, 0.706, 0.914},
                                             {0.941, 0.894, 0.259},
                                             {0.0, 0.0, 0.0}}};

// Piecewise-linear interpolation in CIELAB between the samples, converted once.
class LabRamp {
  public:
    LabRamp() {
        for (std::size_t k = 0; k < viridis_samples.size(); ++k) {
            knots_[k] = to_cielab(viridis_samples[k]);
        }
    }
    Rgb at(double t) const {
        const double x = t * static_cast<double>(knots_.size() - 1);
        const std::size_t j = std::min(static_cast<std::size_t>(x), knots_.size() - 2);
        return from_cielab(mix(knots_[j], knots_[j + 1], x - static_cast<double>(j)));
    }

  private:
    std::array<Lab, viridis_samples.size()> knots_{};
};

}  // namespace

Rgb viridis(double t) {
    if (std::isnan(t)) return nan_colour(ColourScale::viridis);
    static const LabRamp ramp;
    return ramp.at(std::clamp(t, 0.0, 1.0));
}

Rgb diverging(double t) {
    if (std::isnan(t)) return nan_colour(ColourScale::diverging);
    t = std::clamp(t, 0.0, 1.0);
    return from_cielab(t < 0.5 ? mix(blue, neutral, 2.0 * t) : mix(neutral, red, 2.0 * t - 1.0));
}

Rgb colour_at(ColourScale scale, double t) {
    return scale == ColourScale::viridis ? viridis(t) : diverging(t);
}

Rgb nan_colour(ColourScale scale) {
    return scale == ColourScale::viridis ? Rgb{0.84, 0.84, 0.84} : Rgb{0.55, 0.55, 0.55};
}

Rgb series_colour(std::size_t k) {
    return series_colours[k % series_colours.size()];
}

}  // namespace peptkit::plot
