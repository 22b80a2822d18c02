#include "validate_command.hpp"

#include <cstdio>
#include <filesystem>

#include "peptkit/app/stop_signals.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/output_group.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/write_text_file.hpp"
#include "peptkit/sim/validation.hpp"
#include "peptkit/sim_figures/validation_charts.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_validate_command(CLI::App& app, ValidateCommand& c) {
    auto* validate = app.add_subcommand(
        "validate",
        "the DEM against closed-form answers (free fall, bounces off a floor, a pentagon face "
        "and its mesh, rebound against restitution, sliding to rolling, an elastic gas, a "
        "collision); prints a Markdown table (docs/dem.md)");
    validate->add_option("--png", c.png, "write the figures into this folder (dem-*.png)");
    validate->add_option("--table", c.table, "write the table to this file too");
    app::add_threads_option(*validate, c.threads,
                            "threads (0: all cores; default 1: the cases are small, and the "
                            "result is the same on any number)");
    return validate;
}

void run_validate(const ValidateCommand& c) {
    app::use_threads(c.threads);
    if (!c.png.empty() && !std::filesystem::is_directory(c.png))
        throw core::OutputError(c.png + ": not a folder (--png takes the folder of the figures)");
    // The table's file is checked before the cases run (a device there is refused, not replaced).
    core::OutputPlan plan;
    plan.output(c.table, "--table");
    plan.check();
    // The cases take a second or two and poll no flag: a signal is noticed when they are done,
    // before anything is written.
    const app::StopSignals stop;
    const sim::DemValidation v = sim::run_dem_validation();
    stop.throw_if_stopped();
    const std::string table = sim::dem_validation_table(v);
    std::fputs(table.c_str(), stdout);
    const std::string provenance = sim::dem_validation_provenance();
    // The table's file and the figures appear together, or none of them.
    core::OutputGroup outputs;
    outputs.write([&] {
        // In the table's file as a Markdown comment (not shown where the table is rendered).
        if (!c.table.empty())
            core::write_text_file(outputs.stage(c.table),
                                  table + "\n<!-- provenance\n" + provenance + "-->\n");
        if (!c.png.empty()) {
            const std::string dir = outputs.stage_folder(c.png);
            for (const sim_figures::NamedChart& f : sim_figures::validation_charts(v)) {
                stop.throw_if_stopped();
                f.chart.write_png((std::filesystem::path(dir) / f.file).string(), 800, 560,
                                  provenance);
            }
        }
    });
    stop.throw_if_stopped();
    outputs.commit();
}

}  // namespace peptkit::sim_tracer
