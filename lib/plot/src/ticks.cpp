#include "peptkit/plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace peptkit::plot {

std::vector<double> nice_ticks(double lo, double hi, int target) {
    std::vector<double> ticks;
    if (!std::isfinite(lo) || !std::isfinite(hi)) return ticks;
    if (hi < lo) std::swap(lo, hi);
    if (hi == lo) {
        ticks.push_back(lo);
        return ticks;
    }
    target = std::max(target, 2);
    // The step of 1, 2 or 5 x 10^k whose number of ticks is closest to the target.
    const double raw = (hi - lo) / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    double best = std::numeric_limits<double>::infinity();
    for (double m : {0.5, 1.0, 2.0, 5.0, 10.0}) {
        const double s = m * mag;
        const double count = std::floor(hi / s + 1e-9) - std::ceil(lo / s - 1e-9) + 1.0;
        if (std::abs(count - target) < best) {
            best = std::abs(count - target);
            step = s;
        }
    }
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + 1e-9 * step; v += step) {
        ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    }
    return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
    std::vector<double> ticks;
    if (!(lo > 0.0) || !(hi >= lo)) return ticks;
    const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool dense = std::log10(hi / lo) < 3.0;
    for (int d = d0; d <= d1; ++d) {
        const double base = std::pow(10.0, d);
        for (double m : {1.0, 2.0, 5.0}) {
            if (m != 1.0 && !dense) continue;
            const double v = m * base;
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
        }
    }
    return ticks;
}

std::string tick_label(double v) {
    char buf[32];
    if (v == 0.0) return "0";
    const double a = std::abs(v);
    if (a >= 1e5 || a < 1e-3) {
        std::snprintf(buf, sizeof buf, "%.0e", v);
    } else {
        std::snprintf(buf, sizeof buf, "%.6g", v);
    }
    return buf;
}

}  // namespace peptkit::plot
