#include "peptkit/forward/scanner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/forward/scanner_table.hpp"

namespace peptkit::forward {

namespace {

std::string on_off(bool on) {
    return on ? "on" : "off";
}

// The efficiency at a point from 16 blocks of draws on their own streams, in parallel: the
// result does not depend on the number of threads.
EfficiencyEstimate efficiency_at(const EventEngine& engine, const Eigen::Vector3d& point,
                                 LorKind kind, std::uint64_t candidates, std::uint64_t seed) {
    constexpr int blocks = 16;
    std::array<EfficiencyEstimate, blocks> part{};
    const std::uint64_t per = (candidates + blocks - 1) / blocks;
#pragma omp parallel for schedule(static)
    for (int b = 0; b < blocks; ++b) {
        part[static_cast<std::size_t>(b)] =
            engine.efficiency(point, kind, per, seed + static_cast<std::uint64_t>(b));
    }
    EfficiencyEstimate e;
    double var = 0.0;
    for (const auto& p : part) {
        e.efficiency += p.efficiency / blocks;
        var += p.standard_error * p.standard_error;
        e.candidates += p.candidates;
    }
    e.standard_error = std::sqrt(var) / blocks;
    return e;
}

}  // namespace

Scanner::Scanner(std::shared_ptr<const Geometry> geometry, const Physics& physics,
                 CountRateParams count_rates)
    : geometry_(std::move(geometry)), physics_(physics), rates_(std::move(count_rates)) {
    if (!geometry_) throw core::ParameterError("scanner: no geometry");
    physics_.validate();
    rates_.validate();
    engine_ = geometry_->make_engine(physics_);
}

ParallelPlates::Params Scanner::adac_forte_params(double separation) {
    if (!(separation >= 250.0 && separation <= 800.0)) {
        throw core::ParameterError("ADAC Forte: head separation must be 250-800 mm, got " +
                                   core::format_g(separation) +
                                   " (the 'plates' scanner takes any separation)");
    }
    ParallelPlates::Params p;
    p.separation = separation;
    p.width = 380.0;
    p.height = 510.0;
    p.crystal = Crystal{16.0, 0.034, 10.0};
    return p;
}

Scanner Scanner::adac_forte(double separation, const Physics& physics) {
    return Scanner(std::make_shared<ParallelPlates>(adac_forte_params(separation)), physics,
                   CountRateParams::adac_forte());
}

SinglesRates Scanner::singles_rates(std::span<const Eigen::Vector3d> positions,
                                    std::span<const double> activities_mbq) const {
    if (positions.size() != activities_mbq.size()) {
        throw core::ParameterError("count rates: " + std::to_string(activities_mbq.size()) +
                                   " activities for " + std::to_string(positions.size()) +
                                   " tracers");
    }
    const int heads = geometry_->heads();
    std::vector<TracerSingles> t(positions.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
        t[k].activity_mbq = activities_mbq[k];
        for (int h = 0; h < heads; ++h) {
            t[k].omega[static_cast<std::size_t>(h)] =
                geometry_->singles_efficiency(positions[k], h);
        }
    }
    return forward::singles_rates(rates_, t, heads, physics_.randoms,
                                  physics_.isotope.positron_fraction);
}

EmissionRates Scanner::emission_rates(std::span<const Eigen::Vector3d> positions,
                                      std::span<const double> activities_mbq) const {
    const SinglesRates s = singles_rates(positions, activities_mbq);
    EmissionRates e;
    e.true_per_ms.resize(positions.size());
    for (std::size_t k = 0; k < positions.size(); ++k) {
        e.true_per_ms[k] = s.coincidence_decays_per_s[k] * 1e-3;
    }
    // Scattered candidates: either photon of a pair may scatter in the medium (none without).
    e.scattered_per_ms.resize(positions.size());
    for (std::size_t k = 0; k < positions.size(); ++k) {
        e.scattered_per_ms[k] = scatters() ? scattered_decays_per_true * e.true_per_ms[k] : 0.0;
    }
    e.random_per_ms = s.random_per_s * 1e-3;
    if (positions.size() > 1) {
        for (int h = 0; h < s.heads; ++h) {
            auto& c = e.singles_cumulative[static_cast<std::size_t>(h)];
            double sum = 0.0;
            for (const double share : s.singles_share[static_cast<std::size_t>(h)]) {
                sum += share;
                c.push_back(sum);
            }
        }
    }
    return e;
}

EmissionRates Scanner::emission_rates(std::span<const double> activities_mbq) const {
    const std::vector<Eigen::Vector3d> at(activities_mbq.size(), geometry_->fov_centre());
    return emission_rates(at, activities_mbq);
}

EmissionRates Scanner::emission_rates(double activity_mbq, std::size_t tracers) const {
    if (tracers == 0) throw core::ParameterError("no tracers to simulate");
    const std::vector<double> a(tracers, activity_mbq);
    return emission_rates(a);
}

ReferencePoint Scanner::reference_point(const Eigen::Vector3d& point, std::uint64_t draws) const {
    ReferencePoint r;
    r.heads = geometry_->heads();
    for (int h = 0; h < r.heads; ++h) {
        r.omega[static_cast<std::size_t>(h)] = geometry_->singles_efficiency(point, h);
    }
    if (draws < 1000)
        throw core::ParameterError("scanner: at least 1000 efficiency draws are needed");
    r.true_efficiency =
        efficiency_at(*engine_, point, LorKind::true_coincidence, draws, efficiency_seed)
            .efficiency;
    // Scattered LORs per decay: the engine's per scattered candidate, of which there are
    // scattered_decays_per_true per decay (either photon may scatter); none without a medium.
    if (scatters()) {
        r.scattered_efficiency =
            scattered_decays_per_true *
            efficiency_at(*engine_, point, LorKind::scattered, draws, efficiency_seed + 1000)
                .efficiency;
    }
    return r;
}

Rates Scanner::point_rates(const Eigen::Vector3d& point, double activity_mbq,
                           std::uint64_t draws) const {
    return point_source_rates(rates_, reference_point(point, draws), activity_mbq, physics_.randoms,
                              physics_.isotope.positron_fraction);
}

std::string Scanner::describe() const {
    const Physics& p = physics_;
    const Crystal& c = geometry_->crystal();
    std::string s;
    s += "geometry: " + geometry_->describe() + "\n";
    s += "count rates: singles model, per-photon efficiency " + core::format_g(rates_.efficiency) +
         ", paralysable dead time " + core::format_g(rates_.dead_time_us) +
         " us per detector, coincidence window " + core::format_g(rates_.window_ns) + " ns (" +
         rates_.source + ")\n";
    s += "isotope: " + p.isotope.describe() + "\n";
    s += "positron range: " + on_off(p.positron_range.enabled) + " (E_max " +
         core::format_g(p.positron_range.e_max_mev) + " MeV, Z " +
         core::format_g(p.positron_range.z_eff) + ", A " + core::format_g(p.positron_range.a_eff) +
         ", density " + core::format_g(p.positron_range.density) + " g/cm3)\n";
    s += "acollinearity: " + on_off(p.acollinearity.enabled) + " (" +
         core::format_g(p.acollinearity.fwhm_deg) + " deg FWHM)\n";
    s += "depth of interaction: " + on_off(p.depth.enabled) + " (crystal " +
         core::format_g(c.thickness) + " mm, mu " + core::format_g(c.mu) + " /mm, recorded at " +
         core::format_g(c.recorded_depth) + " mm)\n";
    s += "detector blur: " + on_off(p.blur.enabled) + " (" + core::format_g(p.blur.fwhm) +
         " mm FWHM per hit)\n";
    s += "medium: " + p.medium.describe() + "\n";
    s += "scatter: " + on_off(p.scatter.enabled) +
         (p.medium.has_regions() ? " (single Compton scatter in the medium" : " (no medium") +
         ", energy threshold " + core::format_g(p.scatter.energy_threshold_kev) + " keV)\n";
    s += "randoms: " + on_off(p.randoms.enabled) + "\n";
    return s;
}

std::vector<std::string> scanner_names() {
    std::vector<std::string> names;
    for (const ScannerKind& k : scanner_table()) names.emplace_back(k.name);
    return names;
}

std::shared_ptr<const Geometry> make_geometry(const ScannerSpec& spec) {
    const ScannerKind& kind = find_scanner(spec.name);
    check_scanner_options(kind, spec);
    return kind.geometry(spec);
}

Scanner make_scanner(const ScannerSpec& spec, const Physics& physics) {
    const ScannerKind& kind = find_scanner(spec.name);
    check_scanner_options(kind, spec);
    return Scanner(kind.geometry(spec), physics, kind.count_rates());
}

}  // namespace peptkit::forward
