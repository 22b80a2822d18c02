#include "peptkit/sim_analysis/peak_structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "peptkit/sim_analysis/revolutions.hpp"

namespace peptkit::sim_analysis {

namespace {

// The topographic prominence of the local maximum at i: E_i less the higher of the lowest E
// between i and the nearest higher sample on each side (or the record's end on that side).
double prominence(std::span<const double> e, std::size_t i) {
    double left = e[i];
    for (std::size_t j = i; j-- > 0;) {
        if (e[j] > e[i]) break;
        left = std::min(left, e[j]);
    }
    double right = e[i];
    for (std::size_t j = i + 1; j < e.size(); ++j) {
        if (e[j] > e[i]) break;
        right = std::min(right, e[j]);
    }
    return e[i] - std::max(left, right);
}

}  // namespace

PeakStructure peak_structure(std::span<const double> t, std::span<const double> e, double interval,
                             double omega, int order, double theta0, const PeakOptions& options) {
    PeakStructure p;
    p.options = options;
    p.first_ratio = std::numeric_limits<double>::quiet_NaN();
    if (t.empty() || order < 1 || !(omega > 0.0)) return p;
    const double period = 2.0 * std::numbers::pi / (order * omega);
    std::vector<Interval> parts = split_record(t, interval, theta0 / omega, period);
    // A short first stretch is joined to the next period.
    if (parts.size() >= 2 && parts.front().coverage < 0.5) {
        parts[1].first = parts[0].first;
        parts[1].count += parts[0].count;
        parts[1].coverage += parts[0].coverage;
        parts[1].start = parts[0].start;
        parts.erase(parts.begin());
    }
    if (!parts.empty()) parts.front().start = std::max(parts.front().start, t.front());

    for (const Interval& v : parts) {
        PeriodPeaks pp;
        pp.start = v.start;
        pp.end = v.end;
        pp.coverage = v.coverage;
        pp.counted = v.coverage >= 0.5;
        const std::size_t first = v.first, last = v.first + v.count - 1;
        std::size_t main = first;
        double low = e[first];
        for (std::size_t i = first; i <= last; ++i) {
            if (e[i] > e[main]) main = i;
            low = std::min(low, e[i]);
        }
        pp.main_time = t[main];
        pp.main_value = e[main];
        pp.rise = e[main] - low;
        if (pp.rise > 0.0) {
            for (std::size_t i = std::max<std::size_t>(first, 1); i < main; ++i) {
                if (!(e[i - 1] < e[i] && e[i] >= e[i + 1])) continue;
                const double rel = prominence(e, i) / pp.rise;
                if (rel >= options.prominence) pp.secondary.push_back({t[i], e[i], rel});
            }
        }
        p.periods.push_back(pp);
    }

    std::vector<double> mains;
    for (const PeriodPeaks& pp : p.periods) {
        if (!pp.counted) continue;
        ++p.counted;
        if (!pp.secondary.empty()) ++p.with_secondary;
        mains.push_back(pp.main_value);
    }
    p.secondary_present = p.counted > 0 && 2 * p.with_secondary >= p.counted;
    if (mains.size() >= 2) {
        double rest = 0.0;
        for (std::size_t k = 1; k < mains.size(); ++k) rest += mains[k];
        rest /= static_cast<double>(mains.size() - 1);
        p.first_ratio = mains.front() / rest;
        p.first_higher = p.first_ratio >= options.first_ratio;
    }
    return p;
}

}  // namespace peptkit::sim_analysis
