// pept-locate: locate positron-emitting tracers from LOR files, with the Birmingham method (one
// tracer) or PEPT-ML (several, labelled).
//
//   pept-locate INPUT... -o OUT(.csv|.h5) [--sample-size 200] [--overlap 0] [--fopt 0.5]
//               [--format auto|csv|screens|hdf5|adac] [--separation MM] [--threads N] [--quiet]
//   pept-locate INPUT... -o OUT --method pept-ml [--max-tracers N] [--max-distance MM] ...
//
// A thin front end: options -> peptkit::locate::locate_stream or peptkit::locate::pept_ml_stream;
// peptkit::app runs it and gives the exit codes (exit_codes.hpp). See docs/formats.md and
// docs/algorithms.md.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/app/run_report.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/lor_formats.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/version.hpp"
#include "peptkit/locate/locate_pipeline.hpp"
#include "peptkit/locate/method_settings.hpp"
#include "peptkit/locate/pept_ml_pipeline.hpp"

namespace {

// Six numbers x_min,x_max,y_min,y_max,z_min,z_max (mm) as a box.
peptkit::locate::CutoffBox cutoff_box(const std::vector<double>& v) {
    peptkit::locate::CutoffBox b;
    for (int a = 0; a < 3; ++a) b.min[a] = v[2 * a], b.max[a] = v[2 * a + 1];
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    namespace app = peptkit::app;
    // Idle OpenMP threads sleep instead of spinning while the main thread reads the input
    // (unless the user chose otherwise).
    ::setenv("OMP_WAIT_POLICY", "passive", 0);
    CLI::App cli{
        "pept-locate: locate tracers from lines of response (LORs): one with the Birmingham "
        "method (Parker et al. 1993), several at once with PEPT-ML (Nicusan & Windows-Yule "
        "2020: cutpoints, HDBSCAN, two passes, separation into labelled tracks).\nInputs are LOR "
        "files (CSV t,x1,y1,z1,x2,y2,z2; parallel-screens text export; HDF5 /lors; ADAC Forte "
        ".da01...), joined in time when several are given. Output: t,x,y,z,error (ms, mm): one "
        "location per sample (Birmingham); with PEPT-ML also label (the track) and "
        "cluster_size.",
        "pept-locate"};
    cli.set_version_flag("--version",
                         std::string("pept-locate (peptkit) ") + peptkit::core::version_string);
    std::vector<std::string> inputs;
    std::string output;
    peptkit::locate::BirminghamOptions opt;
    std::string method = "birmingham";
    peptkit::locate::PeptMlOptions ml;
    std::optional<std::size_t> sample_size, overlap;
    std::vector<double> cutoffs;
    std::vector<std::int32_t> labels;
    bool one_pass = false;
    std::string separation_method = peptkit::locate::separation_names().front();
    peptkit::locate::SeparationLimits limits;
    std::string format = "auto";
    std::optional<double> separation;
    double max_coordinate = peptkit::core::default_max_coordinate_mm;
    int threads = 0;
    bool quiet = false;
    cli.add_option("INPUT", inputs, "LOR files, read in the order given")
        ->required()
        ->check(CLI::ExistingFile);
    cli.add_option("-o,--output", output, "output locations file (.csv or .h5)")->required();
    cli.add_option("--method", method,
                   "birmingham (one tracer) or pept-ml (several; the options below its "
                   "group)")
        ->capture_default_str()
        ->check(CLI::IsMember({"birmingham", "pept-ml"}));
    cli.add_option("--sample-size", sample_size,
                   "LORs per sample (default: 200; pept-ml: 200 x max tracers)")
        ->transform(app::at_least(2));
    cli.add_option("--overlap", overlap,
                   "LORs shared by consecutive samples (default: 0; pept-ml: 150 x max tracers)");
    cli.add_option("--fopt", opt.fopt, "Birmingham: fraction of each sample's LORs kept, in (0, 1]")
        ->capture_default_str()
        ->transform(app::fraction());
    const char* g = "PEPT-ML (--method pept-ml)";
    cli.add_option("--max-tracers", ml.max_tracers,
                   "the most tracers expected at once (sets the sizes below)")
        ->capture_default_str()
        ->transform(app::at_least(1))
        ->group(g);
    cli.add_option("--max-distance", ml.cutpoints.max_distance,
                   "cutpoints: pairs of LORs closer than this (mm)")
        ->capture_default_str()
        ->transform(app::positive())
        ->group(g);
    cli.add_option("--cutoffs", cutoffs,
                   "cutpoints only inside x_min,x_max,y_min,y_max,z_min,z_max (mm; default: each "
                   "sample's LORs' extent)")
        ->delimiter(',')
        ->expected(6)
        ->transform(app::finite_number())
        ->group(g);
    cli.add_option("--true-fraction", ml.first.true_fraction,
                   "first pass: the share of cutpoints near a tracer, in (0, 1]; a cluster "
                   "needs true fraction / max tracers of them")
        ->capture_default_str()
        ->transform(app::fraction())
        ->group(g);
    cli.add_option("--min-cluster-size", ml.first.min_cluster_size,
                   "first pass: HDBSCAN min_cluster_size (instead of the true fraction's)")
        ->transform(app::at_least(2))
        ->group(g);
    cli.add_option("--min-samples", ml.first.min_samples,
                   "first pass: HDBSCAN min_samples (default: = min cluster size)")
        ->transform(app::at_least(1))
        ->group(g);
    cli.add_flag("--one-pass", one_pass, "no second pass over the first pass's locations")
        ->group(g);
    cli.add_option("--second-window", ml.second.window,
                   "second pass: first-pass locations per window (default: 30 x max tracers)")
        ->transform(app::at_least(2))
        ->group(g);
    cli.add_option("--second-overlap", ml.second.overlap,
                   "second pass: locations shared by consecutive windows (default: window - 1)")
        ->group(g);
    cli.add_option("--second-true-fraction", ml.second.cluster.true_fraction,
                   "second pass: the share of a window's locations of one tracer")
        ->capture_default_str()
        ->transform(app::fraction())
        ->group(g);
    cli.add_option("--tracks", separation_method,
                   "into tracks: velocity (each location joins the track whose predicted "
                   "position is nearest: tracers that cross keep their labels), segregate "
                   "(pept's Segregate: by distance alone), or none (labels: the cluster's number "
                   "in its sample)")
        ->capture_default_str()
        ->check(CLI::IsMember(peptkit::locate::separation_names()))
        ->group(g);
    cli.add_option("--cut-distance", limits.cut_distance,
                   "separation: the farthest a location may lie from its track (velocity: from "
                   "the prediction; segregate: from a neighbour) (mm)")
        ->capture_default_str()
        ->transform(app::positive())
        ->group(g);
    cli.add_option("--min-track", limits.min_track,
                   "separation: shorter tracks are labelled -1 (locations)")
        ->capture_default_str()
        ->group(g);
    cli.add_option("--max-time-interval", limits.max_time_interval,
                   "separation: a track ends after this long unseen (ms; default: never)")
        ->transform(app::positive())
        ->group(g);
    cli.add_option("--fit-time", ml.linking.fit_time,
                   "velocity separation: a track's prediction is the line fitted to its "
                   "locations of this long (ms)")
        ->capture_default_str()
        ->transform(app::positive())
        ->group(g);
    cli.add_option("--track-window", ml.segregate.window,
                   "segregate separation: each location is joined to this many after it "
                   "(default: 20 x max tracers)")
        ->transform(app::at_least(1))
        ->group(g);
    cli.add_option("--label", labels,
                   "write only the locations of these tracks (comma list; -1: those in no "
                   "track)")
        ->delimiter(',')
        ->transform(app::at_least(-1))
        ->group(g);
    cli.add_option("--format", format,
                   "input format: auto (from the file's contents and extension), csv, screens, "
                   "hdf5, adac")
        ->capture_default_str();
    cli.add_option("--separation", separation,
                   "screen separation (mm) for --format screens; overrides the "
                   "file's Separation= line")
        ->transform(app::positive());
    cli.add_option("--max-coordinate", max_coordinate,
                   "the largest |x|, |y|, |z| accepted in an LOR (mm); a larger one is an error "
                   "(a corrupt value, or not millimetres)")
        ->capture_default_str()
        ->transform(app::positive());
    app::add_threads_option(cli, threads);
    cli.add_flag("-q,--quiet", quiet, "no progress or summary on stderr");

    return app::run_program(cli, argc, argv, [&] {
        const app::StopSignals stop;
        const bool pept_ml = method == "pept-ml";
        if (pept_ml) {
            if (sample_size) ml.sample_size = *sample_size;
            if (overlap) ml.overlap = *overlap;
            if (!cutoffs.empty()) ml.cutpoints.cutoffs = cutoff_box(cutoffs);
            ml.second.enabled = !one_pass;
            ml.separation = peptkit::locate::separation_named(separation_method);
            peptkit::locate::set_separation_limits(ml, limits);
            ml.resolved().validate();
        } else {
            if (sample_size) opt.sample_size = *sample_size;
            if (overlap) opt.overlap = *overlap;
            opt.validate();
            // The options of PEPT-ML's group are its own.
            for (const CLI::Option* o :
                 cli.get_options([g](const CLI::Option* o) { return o->get_group() == g; })) {
                if (o->count() > 0) {
                    throw peptkit::core::ParameterError(o->get_name() +
                                                        ": applies to --method pept-ml only");
                }
            }
        }
        peptkit::core::LorReaderOptions ropt;
        if (format != "auto") peptkit::core::lor_format_named(format);  // an unknown name: an error
        ropt.format = format;
        if (separation) ropt.separation = *separation;
        ropt.max_coordinate = max_coordinate;
        app::use_threads(threads);
        // Every file the run writes (the CSV's provenance file too) against every input,
        // before any is read.
        peptkit::core::OutputPlan plan;
        plan.inputs(inputs);
        for (const std::string& path : peptkit::core::location_output_paths(output))
            plan.output(path, path == output ? "-o" : "the provenance file of -o");
        plan.check();

        app::RunReport report("pept-locate", quiet);
        if (separation) {
            for (const auto& in : inputs) {
                if (peptkit::core::lor_format_for(in, ropt).name != "screens") {
                    report.warning(
                        "--separation applies to parallel-screens input only; it is "
                        "ignored for %s",
                        in.c_str());
                }
            }
        }
        auto reader = peptkit::core::open_lor_readers(inputs, ropt);
        // What decides the locations (not --threads or --quiet: they change none of them).
        peptkit::locate::Settings settings = pept_ml ? peptkit::locate::pept_ml_settings(ml)
                                                     : peptkit::locate::birmingham_settings(opt);
        settings.emplace_back("format", format);
        settings.emplace_back("max coordinate",
                              peptkit::core::format_g(max_coordinate, 17) + " mm");
        if (separation)
            settings.emplace_back("separation", peptkit::core::format_g(*separation, 17) + " mm");
        if (!labels.empty()) {
            std::string v;
            for (auto l : labels) v += (v.empty() ? "" : ",") + std::to_string(l);
            settings.emplace_back("labels written", v);
        }
        const peptkit::core::LocationColumns columns{pept_ml, pept_ml};
        auto writer = peptkit::core::open_location_writer(
            output, peptkit::core::provenance_text("pept-locate", inputs, settings), columns);
        const auto on_progress = [&](const peptkit::locate::LocateProgress& p) {
            report.progress(p.bytes_done, p.bytes_total, "%.2f M LORs read, %llu locations",
                            static_cast<double>(p.lors_read) * 1e-6,
                            static_cast<unsigned long long>(p.locations));
        };
        peptkit::locate::LocateSummary summary;
        peptkit::locate::PeptMlSummary ml_summary;
        if (pept_ml) {
            ml_summary = peptkit::locate::pept_ml_stream(*reader, ml, *writer, {labels},
                                                         on_progress, stop.flag(), 0,
                                                         peptkit::locate::read_ahead_is_safe());
            summary = ml_summary.stream;
            summary.locations_written = ml_summary.locations_written;
            summary.samples_degenerate = 0;
        } else {
            summary =
                peptkit::locate::locate_stream(*reader, opt, *writer, on_progress, stop.flag(), 0,
                                               peptkit::locate::read_ahead_is_safe());
        }
        stop.throw_if_stopped();
        writer->commit();
        const double secs = report.seconds();
        for (const auto& w : reader->warnings()) report.warning("%s", w.c_str());
        if (pept_ml) {
            if (ml_summary.samples_empty > 0) {
                report.warning("%s in which no tracer was found",
                               peptkit::core::counted(ml_summary.samples_empty, "sample").c_str());
            }
            const auto resolved = ml.resolved();
            std::string passes =
                peptkit::core::counted(ml_summary.first_pass, "first-pass location");
            if (resolved.second.enabled) {
                passes +=
                    ", " + peptkit::core::counted(ml_summary.second_pass, "second-pass location");
            }
            if (resolved.separation != peptkit::locate::Separation::none) {
                report.summary(
                    "%s; %s, %s in none", passes.c_str(),
                    peptkit::core::counted(ml_summary.tracks.tracks, "track").c_str(),
                    peptkit::core::counted(ml_summary.tracks.unlabelled, "location").c_str());
            } else {
                report.summary("%s", passes.c_str());
            }
        }
        if (summary.samples == 0) {
            report.warning(
                "%llu LORs read, fewer than one sample of %zu: the output has no "
                "locations",
                static_cast<unsigned long long>(summary.lors_read),
                pept_ml ? ml.resolved().sample_size : opt.sample_size);
        }
        if (summary.samples > 0 && summary.locations_written == 0) {
            report.warning("%s located, but the output has no locations%s",
                           peptkit::core::counted(summary.samples, "sample").c_str(),
                           pept_ml ? ": no sample's cutpoints formed a cluster (try a larger "
                                     "--max-distance, or fewer --max-tracers)"
                                   : "");
        }
        if (summary.samples_degenerate > 0) {
            report.warning(
                "%s without a unique point (all their LORs parallel, or coordinates "
                "too large) skipped",
                peptkit::core::counted(summary.samples_degenerate, "sample").c_str());
        }
        report.summary("%s read, %s written to %s in %.2f s (%.2f M LORs/s)",
                       peptkit::core::counted(summary.lors_read, "LOR").c_str(),
                       peptkit::core::counted(summary.locations_written, "location").c_str(),
                       output.c_str(), secs,
                       secs > 0 ? static_cast<double>(summary.lors_read) * 1e-6 / secs : 0.0);
    });
}
