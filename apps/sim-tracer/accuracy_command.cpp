#include "accuracy_command.hpp"

#include <cstdio>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/studies/accuracy.hpp"
#include "peptkit/studies/accuracy_report.hpp"
#include "table_and_figure.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_accuracy_command(CLI::App& app, AccuracyCommand& c) {
    auto* accuracy = app.add_subcommand(
        "accuracy",
        "accuracy of the Birmingham method on synthetic data: a tracer on a circle, for "
        "several activities and speeds (track -> scanner model -> LORs -> locations); prints a "
        "Markdown table");
    accuracy->add_option("--activities", c.activities, "activities (MBq), comma-separated")
        ->delimiter(',')
        ->capture_default_str()
        ->transform(app::positive());
    accuracy->add_option("--speeds", c.speeds, "tracer speeds (m/s), comma-separated")
        ->delimiter(',')
        ->capture_default_str()
        ->transform(app::non_negative());
    accuracy->add_option("--circle-radius", c.radius, "radius of the tracer's circle (mm)")
        ->capture_default_str()
        ->transform(app::positive());
    accuracy
        ->add_option("--plane-offset", c.plane_offset,
                     "the circle's plane from the mid-plane, along the scanner's z axis (mm; "
                     "positive towards head 2)")
        ->capture_default_str();
    accuracy->add_option("--locations", c.locations, "locations per case (about)")
        ->capture_default_str()
        ->transform(app::at_least(1));
    accuracy->add_option("--sample-size", c.locate.sample_size, "LORs per sample")
        ->capture_default_str()
        ->transform(app::at_least(2));
    accuracy->add_option("--overlap", c.locate.overlap, "LORs shared by consecutive samples")
        ->capture_default_str();
    accuracy->add_option("--fopt", c.locate.fopt, "fraction of each sample's LORs kept")
        ->capture_default_str()
        ->transform(app::fraction());
    accuracy->add_option("--seed", c.seed, "random seed")->capture_default_str();
    accuracy->add_option("--png", c.png, "write a figure of RMS error versus activity (PNG)");
    accuracy->add_option("--table", c.table, "write the table to this file too");
    app::add_threads_option(*accuracy, c.threads);
    add_scanner_options(*accuracy, c.scanner);
    add_physics_options(*accuracy, c.physics);
    add_medium_options(*accuracy, c.medium);
    return accuracy;
}

void run_accuracy(const AccuracyCommand& c) {
    check_table_and_figure(c.table, c.png);
    app::use_threads(c.threads);
    const forward::ScannerSpec spec = scanner_spec(c.scanner);
    forward::Physics ph = physics(c.physics);
    // The object about the circle's centre, in its plane (placed as the study places the track).
    forward::Placement around_circle;
    around_circle.offset = Eigen::Vector3d(0.0, 0.0, c.plane_offset);
    ph.medium = medium(c.medium, around_circle, forward::make_geometry(spec)->fov_centre());
    const forward::Scanner scanner = forward::make_scanner(spec, ph);
    studies::AccuracyOptions opt;
    opt.radius_mm = c.radius;
    opt.plane_offset_mm = c.plane_offset;
    opt.locations = c.locations;
    opt.locate = c.locate;
    opt.seed = c.seed;
    const auto results = studies::run_accuracy_study(scanner, c.activities, c.speeds, opt);
    const std::string table = studies::accuracy_table(results);
    std::fputs(table.c_str(), stdout);
    const std::string provenance =
        studies::accuracy_provenance(scanner, c.activities, c.speeds, opt);
    write_table_and_figure(c.table, table, c.png,
                           studies::accuracy_chart(results, opt, c.scanner.spec.name), provenance);
}

}  // namespace peptkit::sim_tracer
