#include "peptkit/sim_analysis/analysis_run.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim_analysis/run_file.hpp"

namespace peptkit::sim_analysis {

namespace {

bool has_order(const sim::SectionSpec& s) {
    return s.shape == sim::SectionShape::polygon || s.shape == sim::SectionShape::star;
}

// The order of the cross-section, and where it came from (0 and a reason when there is none).
std::pair<int, std::string> drum_order(const sim::Scenario& s, std::size_t section,
                                       const std::vector<std::string>& names) {
    std::set<int> orders;
    for (const sim::SectionSpec& sec : s.drum.sections) {
        if (has_order(sec)) orders.insert(sec.n);
    }
    if (orders.size() == 1)
        return {*orders.begin(),
                "the scenario's sections (n = " + std::to_string(*orders.begin()) + ")"};
    if (orders.empty()) return {0, "the drum has no polygon or star section (give --order N)"};
    if (section < s.drum.sections.size() && has_order(s.drum.sections[section])) {
        const int n = s.drum.sections[section].n;
        return {n, "section " + names[section] + " (n = " + std::to_string(n) +
                       "; the drum's sections have different orders)"};
    }
    return {0, "the drum's sections have different orders and section " + names[section] +
                   " has none (give --order N)"};
}

}  // namespace

Analysis analyse_run(const std::string& input, const AnalysisOptions& options) {
    if (!(options.start >= 0.0) || !std::isfinite(options.start))
        throw core::ParameterError("start " + core::format_g(options.start) + " s: must be >= 0");
    if (options.padding < 1)
        throw core::ParameterError("padding " + std::to_string(options.padding) + ": must be >= 1");
    if (options.search_floor < 0.0)
        throw core::ParameterError("search floor " + core::format_g(options.search_floor) +
                                   " f_rot: must be >= 0");
    if (!(options.peaks.prominence >= 0.0 && options.peaks.prominence <= 1.0))
        throw core::ParameterError("prominence " + core::format_g(options.peaks.prominence) +
                                   ": must be in [0, 1] (a fraction of the period's rise)");
    if (options.order && *options.order < 3)
        throw core::ParameterError("order " + std::to_string(*options.order) +
                                   ": must be >= 3 (the model A / cos^2 needs n >= 3)");

    const RunFile file(input);
    Analysis a;
    a.input = input;
    a.options = options;
    a.notes = file.notes();
    a.omega = file.omega();
    a.f_rot = a.omega / (2.0 * std::numbers::pi);
    const TimeSeries& e = file.kinetic_energy();
    a.energy_dataset = e.path;
    a.translational = file.energy_is_translational();
    for (std::size_t k = 0; k < e.records(); ++k) {
        if (e.time[k] < options.start) continue;
        a.time.push_back(e.time[k]);
        a.energy.push_back(e.value[k]);
    }
    const std::string what =
        input + ": " + e.path +
        (options.start > 0.0 ? " from t = " + core::format_g(options.start) + " s" : "");
    SpectrumOptions so;
    so.detrend = options.detrend;
    so.padding = options.padding;
    so.search_floor = options.search_floor * a.f_rot;
    a.spectrum = power_spectrum(a.time, a.energy, so, what);
    a.interval = a.spectrum.interval;
    a.amplitude = energy_amplitude(a.time, a.energy, a.interval, a.omega);

    a.species_names = file.species_names();
    a.species_diameter = file.species_diameter();
    a.sections = file.sections();
    const std::size_t section = options.section.empty() ? 0 : a.sections.index_of(options.section);

    if (options.order) {
        a.order = *options.order;
        a.order_source = "--order";
    } else {
        auto [n, source] = drum_order(file.scenario(), section, a.sections.names);
        a.order = n;
        a.order_source = source;
        if (n == 0) a.notes.push_back("no fit and no peak structure: " + source);
    }
    if (a.order >= 3) {
        // A fit that fails (GSL finds no way forward) leaves the rest of the analysis standing.
        try {
            a.fit = fit_cos2(a.time, a.energy, a.omega, a.order, what);
        } catch (const core::InputError& e) {
            a.notes.push_back(std::string("no fit and no peak structure: ") + e.what());
        }
        for (const Interval& r :
             split_record(a.time, a.interval, 0.0, 2.0 * std::numbers::pi / a.omega)) {
            RevolutionFit rf;
            rf.revolution = r;
            if (a.fit && r.count >= min_fit_samples) {
                const std::span<const double> t(a.time.data() + r.first, r.count);
                const std::span<const double> v(a.energy.data() + r.first, r.count);
                try {
                    rf.fit = fit_cos2(t, v, a.omega, a.order, what);
                } catch (const core::InputError& e) {
                    a.notes.push_back("revolution " + std::to_string(r.index) + ": " + e.what());
                }
            }
            a.revolution_fits.push_back(rf);
        }
        if (a.fit)
            a.peaks = peak_structure(a.time, a.energy, a.interval, a.omega, a.order, a.fit->theta0,
                                     options.peaks);
    }

    a.segregation = segregation_series(file, section);
    const SegregationSeries& g = a.segregation;
    if (!file.has_snapshots()) {
        a.notes.push_back(
            "no snapshots (/particles/all/position): no counts of their own nor radial index; "
            "the centre of mass from " +
            (g.centre_source.empty() ? std::string("nowhere (no /observables/centre_of_mass)")
                                     : g.centre_source));
    }
    if (!g.bidisperse) {
        a.notes.push_back("one size of bead (" + core::counted(g.species, "species", "species") +
                          "): no number ratio R nor radial index");
    }
    if (g.frames_differing > 0) {
        a.notes.push_back("the counts per section of " + std::to_string(g.frames_differing) +
                          " of " + std::to_string(g.frames_compared) +
                          " snapshots differ from /observables/section_count (by up to " +
                          core::format_g(g.largest_count_difference) +
                          " beads): the section bounds (" + a.sections.source +
                          ") are not the simulation's");
    }
    return a;
}

}  // namespace peptkit::sim_analysis
