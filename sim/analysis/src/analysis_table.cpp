#include "peptkit/sim_analysis/analysis_table.hpp"

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "peptkit/core/number_format.hpp"
#include "peptkit/core/quoted_text.hpp"

namespace peptkit::sim_analysis {

namespace {

constexpr double degrees = 180.0 / std::numbers::pi;

std::string g(double v, int digits = 4) {
    return std::isfinite(v) ? core::format_g(v, digits)
                            : (std::isnan(v) ? "n/a" : core::format_g(v));
}

// "1.23 +- 0.04" with the error to 2 significant digits.
std::string pm(double v, double e, double scale = 1.0) {
    return g(v * scale, 5) + " +- " + g(e * scale, 2);
}

}  // namespace

std::string analysis_table(const Analysis& a) {
    std::vector<std::pair<std::string, std::string>> rows;
    const auto row = [&rows](std::string k, std::string v) {
        rows.emplace_back(std::move(k), std::move(v));
    };
    const Spectrum& s = a.spectrum;
    const double record = static_cast<double>(a.time.size()) * a.interval;
    row("input", a.input);
    row("E(t)",
        a.energy_dataset + (a.translational ? " (translational)" : " (total, with rotation)"));
    row("samples", std::to_string(a.time.size()) + " every " + g(a.interval * 1e3) + " ms, " +
                       g(record) + " s = " + g(record * a.f_rot, 3) + " revolutions" +
                       (a.options.start > 0.0 ? " from t = " + g(a.options.start) + " s" : ""));
    row("f_rot", g(a.f_rot) + " Hz (omega = " + g(a.omega) + " rad/s)");
    row("dominant frequency / f_rot",
        g(s.dominant / a.f_rot, 5) + " (resolution 1/T = " + g(s.resolution / a.f_rot, 3) +
            " f_rot; Hann window, " + detrend_name(a.options.detrend) + " detrend, " +
            std::to_string(s.samples) + " samples padded to " + std::to_string(s.padded) + ")");
    row("sigma / <E>", g(a.amplitude.std_over_mean) + " (<E> = " + g(a.amplitude.mean) + " J)");
    for (const RevolutionAmplitude& r : a.amplitude.revolutions) {
        row("revolution " + std::to_string(r.revolution.index) + ": max/min, sigma/<E>",
            g(r.max_over_min) + ", " + g(r.std_over_mean) +
                (r.revolution.coverage < 1.0
                     ? " (" + g(100.0 * r.revolution.coverage, 3) + " % covered)"
                     : ""));
    }
    if (a.fit) {
        const Cos2Fit& f = *a.fit;
        row("fit order n", std::to_string(a.order) + " (" + a.order_source + ")");
        row("fit A", pm(f.amplitude, f.amplitude_error) + " J");
        row("fit theta_0", pm(f.theta0, f.theta0_error, degrees) + " deg");
        row("fit correlation r", g(f.correlation) + (f.converged ? "" : " (not converged)"));
        row("fit residual RMS",
            g(f.rms) + " J (" + g(f.rms / a.amplitude.mean * 100.0, 3) + " % of <E>)");
        for (const RevolutionFit& rf : a.revolution_fits) {
            if (!rf.fit) continue;
            row("revolution " + std::to_string(rf.revolution.index) + ": A, theta_0, r",
                pm(rf.fit->amplitude, rf.fit->amplitude_error) + " J, " +
                    pm(rf.fit->theta0, rf.fit->theta0_error, degrees) + " deg, " +
                    g(rf.fit->correlation));
        }
    } else {
        row("fit", "none: " + a.order_source);
    }
    if (a.peaks) {
        const PeakStructure& p = *a.peaks;
        row("secondary maxima before the main peak",
            std::string(p.secondary_present ? "present" : "absent") + ": " +
                std::to_string(p.with_secondary) + " of " + std::to_string(p.counted) +
                " periods (prominence >= " + g(p.options.prominence) + " of the rise)");
        row("first peak / mean of the others",
            g(p.first_ratio) + ": " +
                (std::isnan(p.first_ratio) ? std::string("fewer than two periods")
                 : p.first_higher          ? "markedly higher"
                                           : "not markedly higher") +
                " (threshold " + g(p.options.first_ratio) + ")");
    }
    const SegregationSeries& seg = a.segregation;
    for (std::size_t k = 0; k < seg.species; ++k) {
        row("centre of mass drift, " + core::quoted_text(a.species_names[k], 80),
            g(seg.drift[k]) + " mm/revolution" +
                (seg.centre_source.empty() ? "" : " (" + seg.centre_source + ")"));
    }
    if (seg.bidisperse) {
        const std::string section = core::quoted_text(a.sections.names[seg.section], 80);
        if (!seg.number_ratio.empty())
            row("R final / R0, " + section + " (snapshots)", g(seg.number_ratio.back()));
        if (!seg.observed_number_ratio.empty())
            row("R final / R0, " + section + " (observables)", g(seg.observed_number_ratio.back()));
        if (seg.revolutions > 0.0) {
            for (std::size_t s : {seg.large, seg.small}) {
                double in = 0.0, out = 0.0;
                for (std::size_t k = s; k < seg.entering.size(); k += seg.species) {
                    in += seg.entering[k];
                    out += seg.leaving[k];
                }
                row("exchange, " + section + ": " + core::quoted_text(a.species_names[s], 80) +
                        " in / out",
                    g(in / seg.revolutions) + " / " + g(out / seg.revolutions) +
                        " beads a revolution (net " + g((in - out) / seg.revolutions) + ")");
            }
        }
        if (!seg.time.empty()) {
            for (std::size_t c = 0; c < seg.sections; ++c) {
                row("radial index <r>_large/<r>_small, " +
                        core::quoted_text(a.sections.names[c], 80),
                    g(seg.radial_index[(seg.time.size() - 1) * seg.sections + c]) +
                        " (last snapshot; " + g(seg.radial_index[c]) + " at t = 0)");
            }
        }
    }
    if (seg.frames_compared > 0) {
        row("section counts, snapshots vs observables",
            seg.frames_differing == 0
                ? "equal in all " + std::to_string(seg.frames_compared) + " shared records"
                : std::to_string(seg.frames_differing) + " of " +
                      std::to_string(seg.frames_compared) + " differ (by up to " +
                      g(seg.largest_count_difference) + ")");
    }
    std::size_t width = 0;
    for (const auto& r : rows) width = std::max(width, r.first.size());
    std::string out;
    for (const auto& [k, v] : rows) out += k + std::string(width + 2 - k.size(), ' ') + v + "\n";
    return out;
}

}  // namespace peptkit::sim_analysis
