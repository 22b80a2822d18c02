#include "peptkit/forward/count_rates.hpp"

#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

void CountRateTable::validate() const {
    if (points.empty()) throw core::ParameterError("count-rate table: no rows");
    double last = 0.0;
    for (const auto& p : points) {
        if (!(p.activity_mbq > last)) {
            throw core::ParameterError("count-rate table: activities must increase from > 0 MBq");
        }
        if (!(p.true_per_s > 0.0 && p.total_per_s >= p.true_per_s) ||
            !std::isfinite(p.total_per_s)) {
            throw core::ParameterError("count-rate table: need 0 < true <= total at " +
                                       core::format_g(p.activity_mbq) + " MBq");
        }
        last = p.activity_mbq;
    }
}

void CountRateParams::validate() const {
    if (!(efficiency > 0.0 && efficiency <= 1.0)) {
        throw core::ParameterError(
            "count rates: the per-photon efficiency must be in (0, 1], got " +
            core::format_g(efficiency));
    }
    if (!(dead_time_us >= 0.0) || !std::isfinite(dead_time_us)) {
        throw core::ParameterError("count rates: the dead time must be >= 0 us, got " +
                                   core::format_g(dead_time_us));
    }
    if (!(window_ns >= 0.0) || !std::isfinite(window_ns)) {
        throw core::ParameterError("count rates: the coincidence window must be >= 0 ns, got " +
                                   core::format_g(window_ns));
    }
}

SinglesRates singles_rates(const CountRateParams& params, std::span<const TracerSingles> tracers,
                           int heads, const RandomCoincidences& randoms, double positron_fraction) {
    if (heads != 1 && heads != 2) throw core::ParameterError("count rates: 1 or 2 detectors");
    if (tracers.empty()) throw core::ParameterError("no tracers to simulate");
    double total = 0.0;
    for (std::size_t k = 0; k < tracers.size(); ++k) {
        const double a = tracers[k].activity_mbq;
        if (!(a > 0.0) || !std::isfinite(a)) {
            throw core::ParameterError("activity of tracer " + std::to_string(k) +
                                       " must be > 0 MBq, got " + core::format_g(a));
        }
        total += a;
    }
    if (total > max_activity_mbq) {
        throw core::ParameterError("activity " + core::format_g(total) + " MBq in all is beyond " +
                                   core::format_g(max_activity_mbq) +
                                   " MBq, the sanity bound of the count-rate model (the camera is "
                                   "saturated long before)");
    }
    SinglesRates r;
    r.heads = heads;
    const double eta = params.efficiency;
    const std::size_t n = tracers.size();
    std::vector<double> pairs(n);
    for (int h = 0; h < heads; ++h) r.singles_share[h].assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        pairs[k] = tracers[k].activity_mbq * 1e6 * positron_fraction;
        for (int h = 0; h < heads; ++h) {
            const double s = 2.0 * pairs[k] * eta * tracers[k].omega[h];
            r.singles_share[h][k] = s;
            r.singles_per_s[h] += s;
        }
    }
    const double tau_d = params.dead_time_us * 1e-6;
    for (int h = 0; h < heads; ++h) {
        r.live[h] = std::exp(-r.singles_per_s[h] * tau_d);
        for (double& s : r.singles_share[h]) {
            s = r.singles_per_s[h] > 0.0 ? s / r.singles_per_s[h] : 0.0;
        }
    }
    const double live = heads == 2 ? r.live[0] * r.live[1] : r.live[0] * r.live[0];
    r.coincidence_decays_per_s.resize(n);
    for (std::size_t k = 0; k < n; ++k) r.coincidence_decays_per_s[k] = pairs[k] * eta * eta * live;
    if (randoms.enabled) {
        const double tau_c = params.window_ns * 1e-9;
        r.random_per_s = heads == 2 ? 2.0 * tau_c * r.recorded_singles(0) * r.recorded_singles(1)
                                    : tau_c * r.recorded_singles(0) * r.recorded_singles(0);
    }
    return r;
}

Rates point_source_rates(const CountRateParams& params, const ReferencePoint& point,
                         double activity_mbq, const RandomCoincidences& randoms,
                         double positron_fraction) {
    const TracerSingles t{activity_mbq, point.omega};
    const SinglesRates s = singles_rates(params, std::span<const TracerSingles>(&t, 1), point.heads,
                                         randoms, positron_fraction);
    Rates r;
    const double decays = s.coincidence_decays_per_s[0];
    r.true_per_s = decays * point.true_efficiency;
    r.scattered_per_s = decays * point.scattered_efficiency;
    r.random_per_s = s.random_per_s;
    r.live = s.live;
    if (point.heads == 1) r.live[1] = r.live[0];
    return r;
}

}  // namespace peptkit::forward
