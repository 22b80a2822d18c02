#include "peptkit/forward/count_rates.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

CountRateTable CountRateTable::adac_forte() {
    CountRateTable t;
    t.points = {{1.0, 8.3e3, 7.0e3},
                {10.0, 64.6e3, 50.0e3},
                {20.0, 97.6e3, 68.5e3},
                {30.0, 111.2e3, 71.6e3}};
    t.source =
        "GATE model of the ADAC Forte at 525 mm head separation by the University of Birmingham "
        "Positron Imaging Centre: 4 of the 50 rows of "
        "models/Forte/SimpleOptimisation/Countrate_test_525mm.txt, "
        "github.com/uob-positron-imaging-centre/GATE_Models";
    return t;
}

void CountRateTable::validate() const {
    if (points.empty()) throw ParameterError("count-rate table: no rows");
    double last = 0.0;
    for (const auto& p : points) {
        if (!(p.activity_mbq > last)) {
            throw ParameterError("count-rate table: activities must increase from > 0 MBq");
        }
        if (!(p.true_per_s > 0.0 && p.total_per_s >= p.true_per_s) ||
            !std::isfinite(p.total_per_s)) {
            throw ParameterError("count-rate table: need 0 < true <= total at " +
                                 format_g(p.activity_mbq) + " MBq");
        }
        last = p.activity_mbq;
    }
}

Rates rates_at(const CountRateTable& table, double activity_mbq, const ScatterModel& scatter,
               const RandomCoincidences& randoms) {
    table.validate();
    if (!(activity_mbq > 0.0) || !std::isfinite(activity_mbq)) {
        throw ParameterError("activity must be > 0 MBq, got " + format_g(activity_mbq));
    }
    if (activity_mbq > table.max_activity() * (1.0 + 1e-12)) {
        throw ParameterError("activity " + format_g(activity_mbq) +
                             " MBq is beyond the count-rate table (" + table.source +
                             "), which ends at " + format_g(table.max_activity()) +
                             " MBq: the camera saturates there");
    }
    const auto& first = table.points.front();
    double true_rate = 0.0, corrupt = 0.0;
    if (activity_mbq <= first.activity_mbq) {
        const double f = activity_mbq / first.activity_mbq;
        true_rate = first.true_per_s * f;
        // Scattered LORs scale like the trues, randoms like the square of the activity.
        const double s0 = scatter.per_true * first.true_per_s;
        const double r0 = std::max(0.0, first.total_per_s - first.true_per_s - s0);
        corrupt = s0 * f + r0 * f * f;
    } else {
        std::size_t i = 1;
        while (table.points[i].activity_mbq < activity_mbq) ++i;
        const auto& a = table.points[i - 1];
        const auto& b = table.points[i];
        const double w = (activity_mbq - a.activity_mbq) / (b.activity_mbq - a.activity_mbq);
        true_rate = a.true_per_s + w * (b.true_per_s - a.true_per_s);
        const double total = a.total_per_s + w * (b.total_per_s - a.total_per_s);
        corrupt = total - true_rate;
    }
    Rates r;
    r.true_per_s = true_rate;
    const double scattered = scatter.per_true * true_rate;
    r.scattered_per_s = scatter.enabled ? scattered : 0.0;
    r.random_per_s = randoms.enabled ? std::max(0.0, corrupt - scattered) : 0.0;
    return r;
}

}  // namespace peptkit::forward
