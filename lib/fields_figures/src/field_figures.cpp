#include "peptkit/fields_figures/field_figures.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>

#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/fields/projection.hpp"
#include "peptkit/fields_figures/grid_heat_map.hpp"
#include "peptkit/fields_figures/profile_chart.hpp"

namespace peptkit::fields_figures {

using fields::Comparison;
using fields::FieldSet;
using fields::FieldsFile;
using fields::Plane;
using fields::plane_name;
using fields::planes;
using fields::profile_axes;
using fields::projection_axes;
using fields::WeightKind;
using plot::ColourScale;
using plot::HeatMap;

namespace {

const char* axis_name(int a) {
    return a == 0 ? "x" : a == 1 ? "y" : "z";
}

// "x-y plane, summed along z" (occupancy) or "x-y plane, averaged along z" (the means).
std::string plane_words(const std::string& plane, const char* how) {
    const std::vector<int> ax = projection_axes(plane);
    const int summed = 3 - ax[0] - ax[1];
    return std::string(axis_name(ax[0])) + "-" + axis_name(ax[1]) + " plane, " + how + " along " +
           axis_name(summed);
}

bool any_finite(const std::vector<double>& v) {
    for (double x : v)
        if (std::isfinite(x)) return true;
    return false;
}

std::string path_in(const std::string& dir, const std::string& name) {
    return (std::filesystem::path(dir) / name).string();
}

class Writer {
  public:
    Writer(std::string dir, std::string provenance, const std::atomic<bool>* stop)
        : dir_(std::move(dir)), provenance_(std::move(provenance)), stop_(stop) {}

    // A heat map of `values` over a projection; arrows from `vectors` when given.
    void map(const std::string& name, const FieldSet& p, const std::string& plane,
             const std::vector<double>& values, std::string title, std::string value_label,
             std::optional<double> min, std::optional<double> max,
             const std::vector<double>* vectors = nullptr,
             ColourScale scale = ColourScale::viridis) {
        if (values.empty()) return;
        if (!any_finite(values)) {
            out_.notes.push_back(name + ": no cell has data; no figure");
            return;
        }
        const std::vector<int> ax = projection_axes(plane);
        HeatMap m = heat_map_of(p.grid, values, ax[0], ax[1]);
        if (vectors && any_finite(*vectors)) add_arrows(m, p.grid, *vectors, ax[0], ax[1]);
        m.title = std::move(title);
        m.value_label = std::move(value_label);
        m.scale = scale;
        m.min = min;
        m.max = max;
        const std::string path = path_in(dir_, name);
        check_stop();
        m.write_png(path, provenance_);
        out_.files.push_back(path);
    }

    void chart(const std::string& name, plot::Chart c) {
        const std::string path = path_in(dir_, name);
        check_stop();
        c.write_png(path, 800, 560, provenance_);
        out_.files.push_back(path);
    }

    void note(std::string n) { out_.notes.push_back(std::move(n)); }
    FiguresWritten done() {
        check_stop();
        return std::move(out_);
    }

  private:
    // Before each figure, and after the last: a signal while drawing is noticed.
    void check_stop() const {
        if (stop_ != nullptr && stop_->load()) throw core::Interrupted();
    }

    std::string dir_, provenance_;
    const std::atomic<bool>* stop_;
    FiguresWritten out_;
};

}  // namespace

FiguresWritten write_field_figures(const FieldsFile& f, const std::string& dir,
                                   const std::string& provenance, const std::atomic<bool>* stop) {
    Writer w(dir, provenance, stop);
    const bool volume = f.kind == WeightKind::solid_volume;
    const std::string occupancy_words = volume ? "Solid volume" : "Occupancy";
    const std::string small =
        f.fields.species_names.empty() ? std::string() : f.fields.species_names.front();
    for (const auto& [plane, p] : f.projections) {
        const std::string where = ", " + plane_words(plane, "averaged");
        w.map("occupancy_" + plane + ".png", p, plane, p.occupancy,
              occupancy_words + ", " + plane_words(plane, "summed"),
              volume ? "fraction of the solid volume" : "fraction of the time", 0.0, std::nullopt);
        w.map("velocity_" + plane + ".png", p, plane, p.speed, "Velocity" + where, "speed (mm/ms)",
              0.0, std::nullopt, &p.velocity);
        if (!p.phi_small.empty())
            w.map("phi_small_" + plane + ".png", p, plane, p.phi_small,
                  "Concentration of the " + small + " species" + where, "φ_S", 0.0, 1.0);
    }
    for (const auto& [axis_text, p] : f.profiles) {
        const int axis = profile_axes(axis_text)[0];
        const std::string across = std::string(axis_name(axis)) + " (mm)";
        std::vector<ProfileSeries> series{{"all", p.occupancy}};
        for (std::size_t s = 0; s < p.species_occupancy.size() && p.species_names.size() > 1; ++s)
            series.push_back({p.species_names[s], p.species_occupancy[s]});
        plot::Chart c = profile_chart(p.grid, axis, series);
        c.title = occupancy_words + " along " + axis_name(axis);
        c.x.label = across;
        c.y.label = "fraction per cell";
        c.y.min = 0.0;
        w.chart("profile_occupancy_" + axis_text + ".png", std::move(c));
        if (!p.phi_small.empty()) {
            if (!any_finite(p.phi_small)) {
                w.note("profile_phi_small_" + axis_text + ": no cell has data; no figure");
                continue;
            }
            plot::Chart phi = profile_chart(p.grid, axis, {{"phi_S", p.phi_small}});
            phi.title = "Concentration of the " + small + " species along " + axis_name(axis);
            phi.x.label = across;
            phi.y.label = "phi_S";
            phi.y.min = 0.0;
            phi.y.max = 1.0;
            w.chart("profile_phi_small_" + axis_text + ".png", std::move(phi));
        }
    }
    return w.done();
}

FiguresWritten write_difference_figures(const Comparison& c, const std::string& dir,
                                        const std::string& provenance,
                                        const std::atomic<bool>* stop) {
    Writer w(dir, provenance, stop);
    for (const auto& [plane, p] : c.difference.projections) {
        const std::string where = ", " + plane_words(plane, "projected");
        w.map("diff_occupancy_" + plane + ".png", p, plane, p.occupancy, "Occupancy, B - A" + where,
              "difference", std::nullopt, std::nullopt, nullptr, ColourScale::diverging);
        w.map("diff_speed_" + plane + ".png", p, plane, p.speed, "Speed, B - A" + where,
              "difference (mm/ms)", std::nullopt, std::nullopt, nullptr, ColourScale::diverging);
        if (!p.phi_small.empty())
            w.map("diff_phi_small_" + plane + ".png", p, plane, p.phi_small, "φ_S, B - A" + where,
                  "difference", std::nullopt, std::nullopt, nullptr, ColourScale::diverging);
    }
    return w.done();
}

namespace {

// Each figure's name and its provenance file's (core's provenance.hpp).
std::vector<std::string> with_provenance(const std::vector<std::string>& figures) {
    std::vector<std::string> files;
    for (const std::string& f : figures) {
        files.push_back(f);
        files.push_back(core::provenance_path_for(f));
    }
    return files;
}

}  // namespace

std::vector<std::string> field_figure_files() {
    std::vector<std::string> figures;
    for (Plane p : planes) {
        for (const char* field : {"occupancy_", "velocity_", "phi_small_"})
            figures.push_back(field + plane_name(p) + ".png");
    }
    for (const char* axis : {"x", "y", "z"}) {
        for (const char* field : {"profile_occupancy_", "profile_phi_small_"})
            figures.push_back(std::string(field) + axis + ".png");
    }
    return with_provenance(figures);
}

std::vector<std::string> difference_figure_files() {
    std::vector<std::string> figures;
    for (Plane p : planes) {
        for (const char* field : {"diff_occupancy_", "diff_speed_", "diff_phi_small_"})
            figures.push_back(field + plane_name(p) + ".png");
    }
    return with_provenance(figures);
}

}  // namespace peptkit::fields_figures
