#include "count_rates_command.hpp"

#include <cstdio>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/forward/count_rate_fit.hpp"
#include "peptkit/forward/scanner.hpp"
#include "peptkit/studies/count_rate_report.hpp"
#include "table_and_figure.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_count_rates_command(CLI::App& app, CountRatesCommand& c) {
    auto* cmd = app.add_subcommand(
        "count-rates",
        "fit the count-rate model (per-photon efficiency, dead time, coincidence window) to a "
        "reference curve of the ADAC Forte (CSV: activity_MBq,total_kcps,true_kcps) for a "
        "source at the centre; prints the parameters and a Markdown table of the curve against "
        "the model");
    cmd->add_option("CURVE", c.curve, "the reference curve (CSV)")->required();
    cmd->add_option("--separation", c.separation, "head separation of the reference (mm)")
        ->capture_default_str()
        ->transform(app::positive());
    cmd->add_option("--draws", c.draws,
                    "draws of the event loop for the efficiencies at the centre")
        ->capture_default_str()
        ->transform(app::at_least(1000));
    cmd->add_flag("--no-object-scatter", c.no_object_scatter,
                  "do not fit the reference's object scatter (scattered LORs per true LOR): "
                  "when the physics describes the scattering object");
    cmd->add_option("--png", c.png, "write a figure of the curves (PNG)");
    cmd->add_option("--table", c.table, "write the table to this file too");
    app::add_threads_option(*cmd, c.threads);
    add_physics_options(*cmd, c.physics);
    add_medium_options(*cmd, c.medium);
    return cmd;
}

void run_count_rates(const CountRatesCommand& c) {
    check_table_and_figure(c.table, c.png);
    app::use_threads(c.threads);
    const forward::CountRateTable curve = forward::read_count_rate_curve(c.curve);
    forward::Physics ph = physics(c.physics);
    // The reference source's surroundings, about the centre of the field of view.
    const forward::ParallelPlates heads(forward::Scanner::adac_forte_params(c.separation));
    ph.medium = medium(c.medium, forward::Placement{}, heads.fov_centre());
    const forward::Scanner forte = forward::Scanner::adac_forte(c.separation, ph);
    const forward::ReferencePoint point =
        forte.reference_point(forte.geometry().fov_centre(), c.draws);
    forward::CountRateFitOptions options;
    options.randoms = forte.physics().randoms;
    options.positron_fraction = forte.physics().isotope.positron_fraction;
    options.fit_object_scatter = !c.no_object_scatter;
    const forward::CountRateFit fit = forward::fit_count_rates(curve, point, options);

    std::string text = "# Count-rate fit: " + studies::count_rate_fit_summary(fit) + "\n";
    text += "# reference point: centre of the Forte at " + core::format_g(c.separation) +
            " mm: " + core::format_g(point.true_efficiency, 6) + " true and " +
            core::format_g(point.scattered_efficiency, 6) +
            " scattered LORs per decay (before eta and dead time), singles efficiencies " +
            core::format_g(point.omega[0], 6) + " and " + core::format_g(point.omega[1], 6) + "\n";
    text += "# solver: " + std::to_string(fit.iterations) + " iterations, stopped on " +
            fit.stopped + "\n\n";
    const std::string table = studies::count_rate_fit_table(fit);
    std::fputs((text + table).c_str(), stdout);
    std::string provenance = core::provenance_text("sim-tracer count-rates", {c.curve}, {});
    provenance += "head separation: " + core::format_g(c.separation) + " mm\n";
    provenance += forte.describe();
    write_table_and_figure(
        c.table, text + table, c.png,
        studies::count_rate_fit_chart(fit, "ADAC Forte at " + core::format_g(c.separation) +
                                               " mm: reference curve and the "
                                               "singles model"),
        provenance);
}

}  // namespace peptkit::sim_tracer
