#include "peptkit/sim_analysis/amplitude.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace peptkit::sim_analysis {

namespace {

// Mean and population standard deviation.
std::pair<double, double> mean_and_sigma(std::span<const double> e) {
    double mean = 0.0;
    for (double v : e) mean += v;
    mean /= static_cast<double>(e.size());
    double ss = 0.0;
    for (double v : e) ss += (v - mean) * (v - mean);
    return {mean, std::sqrt(ss / static_cast<double>(e.size()))};
}

}  // namespace

EnergyAmplitude energy_amplitude(std::span<const double> t, std::span<const double> e,
                                 double interval, double omega) {
    EnergyAmplitude a;
    if (e.empty()) return a;
    const auto [mean, sigma] = mean_and_sigma(e);
    a.mean = mean;
    a.std_over_mean = sigma / mean;
    for (const Interval& r : split_record(t, interval, 0.0, 2.0 * std::numbers::pi / omega)) {
        RevolutionAmplitude ra;
        ra.revolution = r;
        const auto part = e.subspan(r.first, r.count);
        const auto [m, s] = mean_and_sigma(part);
        ra.mean = m;
        ra.std_over_mean = s / m;
        ra.min = *std::min_element(part.begin(), part.end());
        ra.max = *std::max_element(part.begin(), part.end());
        ra.max_over_min = ra.min > 0.0 ? ra.max / ra.min : std::numeric_limits<double>::infinity();
        a.revolutions.push_back(ra);
    }
    return a;
}

}  // namespace peptkit::sim_analysis
