#include "peptkit/studies/accuracy.hpp"

#include <algorithm>
#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/provenance.hpp"

namespace peptkit::studies {

core::TrackSamples circle_track(double radius_mm, double speed_mm_per_ms, double duration_ms,
                                double step_ms) {
    if (!(radius_mm > 0.0) || !(speed_mm_per_ms >= 0.0) || !(duration_ms > 0.0) ||
        !(step_ms > 0.0)) {
        throw core::ParameterError(
            "circle track: radius, duration and step must be > 0, speed >= 0");
    }
    core::TrackSamples s;
    const double omega = speed_mm_per_ms / radius_mm;  // rad/ms
    const auto n = static_cast<std::size_t>(std::ceil(duration_ms / step_ms));
    for (std::size_t i = 0; i <= n; ++i) {
        const double t = std::min(duration_ms, static_cast<double>(i) * step_ms);
        s.push_back(t, radius_mm * std::cos(omega * t), radius_mm * std::sin(omega * t), 0.0);
    }
    return s;
}

AccuracyResult run_accuracy_case(const forward::Scanner& scanner, const AccuracyCase& c,
                                 const AccuracyOptions& options) {
    options.locate.validate();
    AccuracyResult r;
    r.c = c;
    // Estimate the duration from the rate at the centre (the actual rate is lower off centre).
    const forward::Rates centre =
        scanner.point_rates(scanner.geometry().fov_centre(), c.activity_mbq, 1 << 16);
    const double rate_per_ms = centre.total_per_s() * 1e-3;
    const double wanted = static_cast<double>(options.locations * options.locate.step()) /
                          std::max(rate_per_ms, 1e-9);
    r.duration_ms = std::max(options.min_duration_ms, 1.3 * wanted);
    // Sample the circle finely enough that linear interpolation errs by < 1 micrometre.
    const double omega = c.speed_m_per_s / options.radius_mm;
    const double step =
        omega > 0.0 ? std::min(1.0, std::sqrt(8e-3 / options.radius_mm) / omega) : 1.0;
    const core::TrackSamples track =
        circle_track(options.radius_mm, c.speed_m_per_s, r.duration_ms, step);

    forward::SimulationOptions so;
    so.activity_mbq = c.activity_mbq;
    so.seed = options.seed;
    so.placement.offset = Eigen::Vector3d(0.0, 0.0, options.plane_offset_mm);
    core::LorBlock lors;
    forward::TruthBlock truth;
    const forward::SimulationSummary sum = forward::simulate_track(scanner, track, so, lors, truth);
    r.lor_rate_per_s = sum.lor_rate_per_s();
    r.sample_ms = r.lor_rate_per_s > 0.0
                      ? static_cast<double>(options.locate.sample_size) / r.lor_rate_per_s * 1e3
                      : 0.0;

    core::LocationBlock locations;
    locate::birmingham_locate_samples(lors.view(), options.locate, locations);
    // The track in the scanner frame, as the simulation placed it.
    core::TrackSamples placed = track;
    so.placement.apply(placed.x.data(), placed.y.data(), placed.z.data(), placed.size(),
                       scanner.geometry().fov_centre());
    r.error = studies::track_error(locations, placed);
    return r;
}

std::vector<AccuracyResult> run_accuracy_study(const forward::Scanner& scanner,
                                               std::span<const double> activities_mbq,
                                               std::span<const double> speeds_m_per_s,
                                               const AccuracyOptions& options) {
    if (activities_mbq.empty() || speeds_m_per_s.empty()) {
        throw core::ParameterError(
            "accuracy study: at least one activity and one speed are needed");
    }
    std::vector<AccuracyResult> results;
    results.reserve(activities_mbq.size() * speeds_m_per_s.size());
    for (double speed : speeds_m_per_s) {
        for (double activity : activities_mbq) {
            results.push_back(run_accuracy_case(scanner, {activity, speed}, options));
        }
    }
    return results;
}

std::string accuracy_provenance(const forward::Scanner& scanner,
                                std::span<const double> activities_mbq,
                                std::span<const double> speeds_m_per_s,
                                const AccuracyOptions& options) {
    auto list = [](std::span<const double> v) {
        std::string s;
        for (double x : v) {
            if (!s.empty()) s += ',';
            s += core::format_g(x, 10);
        }
        return s;
    };
    std::string s =
        core::provenance_text("sim-tracer accuracy", {},
                              {{"activities", list(activities_mbq) + " MBq"},
                               {"speeds", list(speeds_m_per_s) + " m/s"},
                               {"circle radius", core::format_g(options.radius_mm, 10) + " mm"},
                               {"circle plane", core::format_g(options.plane_offset_mm, 10) +
                                                    " mm from the mid-plane (scanner z)"},
                               {"locations per case", std::to_string(options.locations)},
                               {"sample size", std::to_string(options.locate.sample_size)},
                               {"overlap", std::to_string(options.locate.overlap)},
                               {"fopt", core::format_g(options.locate.fopt, 17)},
                               {"seed", std::to_string(options.seed)}});
    return s + scanner.describe();
}

}  // namespace peptkit::studies
