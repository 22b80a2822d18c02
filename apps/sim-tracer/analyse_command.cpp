#include "analyse_command.hpp"

#include <cstdio>
#include <filesystem>
#include <vector>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/app/run_report.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/output_group.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/sim_analysis/analysis_figures.hpp"
#include "peptkit/sim_analysis/analysis_file.hpp"
#include "peptkit/sim_analysis/analysis_run.hpp"
#include "peptkit/sim_analysis/analysis_table.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_analyse_command(CLI::App& app, AnalyseCommand& c) {
    auto* a = app.add_subcommand(
        "analyse",
        "the observables of González et al.'s Letter (\"Shaping Segregation: Convexity vs. "
        "concavity\"; docs/analysis.md) from a `sim-tracer run` output: the "
        "spectrum of the kinetic energy E(t) in units of the rotation frequency, the model "
        "A / cos^2 fitted to it, its peak structure, the centres of mass, the number ratio of a "
        "section and the radial segregation; a table on stdout");
    a->add_option("SIM", c.input, "the run's H5MD file (.h5)")->required();
    a->add_option("-o,--output", c.output, "write the results to this HDF5 file");
    a->add_option("--png", c.png, "write the figures into this folder (made if missing)");
    a->add_option("--section", c.section,
                  "the section whose number ratio R = N_large / N_small is followed (default: "
                  "the first)");
    a->add_option("--order", c.order,
                  "the cross-section's order n for the fit and the periods (default: the "
                  "scenario's polygon or star)")
        ->check(CLI::Range(3, 1000));
    a->add_option("--start", c.start,
                  "seconds after the end of settling from which E(t) is analysed (default 0; "
                  "the first peak's ratio needs the start)")
        ->transform(app::non_negative());
    a->add_option("--detrend", c.detrend, "what is removed before the spectrum")
        ->check(CLI::IsMember({"mean", "linear"}))
        ->capture_default_str();
    a->add_option("--padding", c.padding,
                  "zero-padding: the transform's length is the first power of two >= this x N")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    a->add_option("--min-frequency", c.search_floor,
                  "the dominant peak is looked for above this frequency, in units of f_rot "
                  "(default: 2 / T, the window's main lobe about 0)")
        ->transform(app::non_negative());
    a->add_option("--prominence", c.prominence,
                  "a secondary maximum counts from this prominence, as a fraction of its "
                  "period's rise")
        ->transform(app::fraction())
        ->capture_default_str();
    a->add_option("--first-ratio", c.first_ratio,
                  "the first peak is 'markedly higher' from this ratio to the others' mean")
        ->transform(app::positive())
        ->capture_default_str();
    a->add_flag("-q,--quiet", c.quiet, "no summary on stderr (notes and warnings stay)");
    return a;
}

void run_analyse(const AnalyseCommand& c) {
    sim_analysis::AnalysisOptions o;
    o.detrend = c.detrend == "mean" ? sim_analysis::Detrend::mean : sim_analysis::Detrend::linear;
    o.start = c.start;
    o.padding = c.padding;
    o.search_floor = c.search_floor;
    o.order = c.order;
    o.section = c.section;
    o.peaks.prominence = c.prominence;
    o.peaks.first_ratio = c.first_ratio;
    // The results file and every figure (with its provenance file) against the input.
    core::OutputPlan plan;
    plan.input(c.input);
    plan.output(c.output, "-o");
    plan.outputs_in(c.png, sim_analysis::analysis_figure_files(), "a figure of --png");
    plan.check();

    const app::StopSignals stop;
    app::RunReport report("sim-tracer analyse", c.quiet);
    const sim_analysis::Analysis a = sim_analysis::analyse_run(c.input, o);
    for (const std::string& n : a.notes) report.warning("%s", n.c_str());
    stop.throw_if_stopped();
    std::fputs(sim_analysis::analysis_table(a).c_str(), stdout);

    std::vector<std::pair<std::string, std::string>> settings{
        {"energy", a.energy_dataset},
        {"start", core::format_g(c.start) + " s"},
        {"window", "Hann (DFT-even)"},
        {"detrend", c.detrend},
        {"padding", std::to_string(c.padding)},
        {"min frequency",
         c.search_floor > 0.0 ? core::format_g(c.search_floor) + " f_rot" : "2 / T (default)"},
        {"order", std::to_string(a.order) + " (" + a.order_source + ")"},
        {"section", a.sections.names[a.segregation.section]},
        {"section bounds", a.sections.source},
        {"prominence", core::format_g(c.prominence)},
        {"first ratio", core::format_g(c.first_ratio)}};
    const std::string provenance = core::provenance_text("sim-tracer analyse", {c.input}, settings);

    core::OutputGroup group;
    group.write([&] {
        if (!c.output.empty())
            sim_analysis::write_analysis_file(group.stage(c.output), a, provenance);
        if (!c.png.empty()) {
            group.make_folder(c.png);
            for (const std::string& f : sim_analysis::analysis_figure_files())
                group.own((std::filesystem::path(c.png) / f).string());
            const std::string dir = group.stage_folder(c.png);
            const sim_analysis::AnalysisCharts charts = sim_analysis::analysis_charts(a);
            for (const std::string& n : charts.notes) report.warning("%s", n.c_str());
            for (const sim_analysis::NamedChart& f : charts.charts) {
                stop.throw_if_stopped();
                f.chart.write_png((std::filesystem::path(dir) / f.file).string(), 900, 560,
                                  provenance);
            }
        }
    });
    stop.throw_if_stopped();
    group.commit();
    if (!c.output.empty()) report.summary("wrote %s", c.output.c_str());
    if (!c.png.empty()) report.summary("figures in %s", c.png.c_str());
}

}  // namespace peptkit::sim_tracer
