#include "peptkit/sim_analysis/revolutions.hpp"

#include <algorithm>
#include <cmath>

namespace peptkit::sim_analysis {

std::vector<Interval> split_record(std::span<const double> t, double interval, double origin,
                                   double length) {
    std::vector<Interval> out;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const auto k = static_cast<long>(std::floor((t[i] - origin) / length));
        if (out.empty() || out.back().index != k) {
            Interval v;
            v.index = k;
            v.start = origin + static_cast<double>(k) * length;
            v.end = v.start + length;
            v.first = i;
            out.push_back(v);
        }
        ++out.back().count;
    }
    for (Interval& v : out)
        v.coverage = std::min(1.0, static_cast<double>(v.count) * interval / length);
    return out;
}

}  // namespace peptkit::sim_analysis
