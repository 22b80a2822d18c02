#include "peptkit/sim_analysis/analysis_figures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "peptkit/core/number_format.hpp"

namespace peptkit::sim_analysis {

namespace {

plot::Series line(std::string label, std::vector<double> x, std::vector<double> y) {
    return plot::Series{std::move(label), std::move(x), std::move(y), true, false};
}
plot::Series dots(std::string label, std::vector<double> x, std::vector<double> y) {
    return plot::Series{std::move(label), std::move(x), std::move(y), false, true};
}

// Times (s) in revolutions.
std::vector<double> revolutions(const std::vector<double>& t, double f_rot) {
    std::vector<double> out;
    for (double v : t) out.push_back(v * f_rot);
    return out;
}

const char* time_label = "time since the end of settling (revolutions)";

plot::Chart energy_chart(const Analysis& a) {
    plot::Chart c;
    c.title = std::string(a.translational ? "Translational" : "Total") +
              " kinetic energy relative to the drum" +
              (a.fit ? ", and the model A / cos^2(phi), n = " + std::to_string(a.order) : "");
    c.x.label = time_label;
    c.y.label = "kinetic energy E (mJ)";
    c.y.min = 0.0;
    const std::vector<double> x = revolutions(a.time, a.f_rot);
    std::vector<double> e;
    for (double v : a.energy) e.push_back(v * 1e3);
    c.add(line(std::string("E(t), ") + (a.translational ? "translational" : "total"), x, e));
    if (a.fit) {
        // The model drawn finely: its cusps are sharp.
        std::vector<double> mx, my;
        const double t0 = a.time.front(), t1 = a.time.back();
        const int points =
            std::max(400, 40 * a.order * static_cast<int>(std::ceil((t1 - t0) * a.f_rot)));
        for (int k = 0; k <= points; ++k) {
            const double t = t0 + (t1 - t0) * k / points;
            mx.push_back(t * a.f_rot);
            my.push_back(1e3 * cos2_model(t, a.omega, a.order, a.fit->amplitude, a.fit->theta0));
        }
        c.add(line("model, A = " + core::format_g(a.fit->amplitude * 1e3, 3) + " mJ, theta_0 = " +
                       core::format_g(a.fit->theta0 * 180.0 / std::numbers::pi, 3) +
                       " deg, r = " + core::format_g(a.fit->correlation, 3),
                   mx, my));
    }
    return c;
}

plot::Chart spectrum_chart(const Analysis& a) {
    const Spectrum& s = a.spectrum;
    plot::Chart c;
    c.title = "Power spectrum of E(t): Hann window, " +
              std::string(detrend_name(a.options.detrend)) + " detrend, padded to " +
              std::to_string(s.padded) + " points";
    c.x.label = "frequency f / f_rot";
    c.y.label = "power spectral density (J^2 / Hz)";
    c.y.log = true;
    const double top = std::max(30.0, 3.0 * s.dominant / a.f_rot);
    double peak = 0.0;
    for (double p : s.power) peak = std::max(peak, p);
    std::vector<double> x, y;
    for (std::size_t k = 1; k < s.frequency.size(); ++k) {
        const double f = s.frequency[k] / a.f_rot;
        if (f > top) break;
        x.push_back(f);
        y.push_back(std::max(s.power[k], 1e-12 * peak));
    }
    c.x.min = 0.0;
    c.x.max = x.empty() ? top : x.back();
    c.add(line("P(f)", x, y));
    c.add(dots("dominant: f = " + core::format_g(s.dominant / a.f_rot, 4) + " f_rot",
               {s.dominant / a.f_rot}, {std::max(s.power[s.peak_bin], 1e-12 * peak)}));
    return c;
}

plot::Chart centre_chart(const Analysis& a) {
    const SegregationSeries& g = a.segregation;
    plot::Chart c;
    c.title = "Axial centre of mass of each species (drum axis z), from the " +
              std::string(g.centre_source == "snapshots" ? "snapshots" : "observables");
    c.x.label = time_label;
    c.y.label = "z(t) - z(0) (mm)";
    const std::vector<double> x = revolutions(g.centre_time, a.f_rot);
    for (std::size_t s = 0; s < g.species; ++s) {
        std::vector<double> y;
        const double z0 = g.centre_z[s];
        for (std::size_t k = 0; k < g.centre_time.size(); ++k)
            y.push_back(g.centre_z[k * g.species + s] - z0);
        c.add(plot::Series{a.species_names[s] + " (" + core::format_g(a.species_diameter[s], 3) +
                               " mm), drift " + core::format_g(g.drift[s], 3) + " mm/rev",
                           x, y, true, g.centre_time.size() <= 60});
    }
    return c;
}

plot::Chart ratio_chart(const Analysis& a) {
    const SegregationSeries& g = a.segregation;
    plot::Chart c;
    c.title = "Number ratio R = N_" + a.species_names[g.large] + " / N_" +
              a.species_names[g.small] + " in section " + a.sections.names[g.section] +
              ", over R(0)";
    c.x.label = time_label;
    c.y.label = "R(t) / R(0)";
    if (!g.observed_number_ratio.empty())
        c.add(line("/observables/section_count", revolutions(g.observed_time, a.f_rot),
                   g.observed_number_ratio));
    if (!g.number_ratio.empty())
        c.add(dots("snapshots", revolutions(g.time, a.f_rot), g.number_ratio));
    return c;
}

plot::Chart radial_chart(const Analysis& a) {
    const SegregationSeries& g = a.segregation;
    plot::Chart c;
    c.title = "Radial segregation: mean distance from the axis, " + a.species_names[g.large] +
              " over " + a.species_names[g.small];
    c.x.label = time_label;
    c.y.label = "<r>_large / <r>_small";
    const std::vector<double> x = revolutions(g.time, a.f_rot);
    for (std::size_t k = 0; k < g.sections; ++k) {
        std::vector<double> y;
        for (std::size_t f = 0; f < g.time.size(); ++f)
            y.push_back(g.radial_index[f * g.sections + k]);
        c.add(plot::Series{"section " + a.sections.names[k], x, y, true, g.time.size() <= 60});
    }
    return c;
}

bool any_finite(const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

AnalysisCharts analysis_charts(const Analysis& a) {
    AnalysisCharts out;
    out.charts.push_back({"energy.png", energy_chart(a)});
    // E less its trend zero to rounding (a relative spread below 1e-12): nothing to show.
    const bool flat = !(a.spectrum.windowed_variance > 1e-24 * a.amplitude.mean * a.amplitude.mean);
    if (!flat)
        out.charts.push_back({"spectrum.png", spectrum_chart(a)});
    else
        out.notes.push_back("no spectrum.png: E(t) less its trend is zero to rounding");
    const SegregationSeries& g = a.segregation;
    if (!g.centre_time.empty())
        out.charts.push_back({"centre_of_mass.png", centre_chart(a)});
    else
        out.notes.push_back("no centre_of_mass.png: no snapshots nor /observables/centre_of_mass");
    if (g.bidisperse && (any_finite(g.number_ratio) || any_finite(g.observed_number_ratio)))
        out.charts.push_back({"number_ratio.png", ratio_chart(a)});
    else
        out.notes.push_back("no number_ratio.png: " + std::string(g.bidisperse
                                                                      ? "no counts of the section"
                                                                      : "one size of bead"));
    if (g.bidisperse && any_finite(g.radial_index))
        out.charts.push_back({"radial_index.png", radial_chart(a)});
    else
        out.notes.push_back("no radial_index.png: " +
                            std::string(g.bidisperse ? "no snapshots" : "one size of bead"));
    return out;
}

std::vector<std::string> analysis_figure_files() {
    std::vector<std::string> files;
    for (const char* figure :
         {"energy", "spectrum", "centre_of_mass", "number_ratio", "radial_index"}) {
        files.push_back(std::string(figure) + ".png");
        files.push_back(std::string(figure) + ".provenance.txt");
    }
    return files;
}

}  // namespace peptkit::sim_analysis
