#include "lors_command.hpp"

#include <algorithm>
#include <cstdio>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/app/run_report.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/core/combined_track_reader.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/forward/simulator.hpp"
#include "peptkit/studies/record_tracks.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_lors_command(CLI::App& app, LorsCommand& c) {
    c.chunk_ms = forward::SimulationOptions{}.chunk_ms;
    auto* lors = app.add_subcommand(
        "lors",
        "synthetic LORs of a track: TRACKS is a CSV t,x,y,z (ms, mm; a pept-locate locations "
        "file will do), an H5MD file of `sim-tracer run` (/particles/tracers/position) or a "
        "LIGGGHTS dump (`dump custom` with id and x y z, SI; one particle: --tracer ID). "
        "Several TRACKS are several tracers recorded at once: tracers in file order (a CSV is "
        "one tracer, an H5MD file adds all of its tracers; no LIGGGHTS dumps), each file "
        "interpolated linearly onto the union of the files' sample times, over the span they "
        "share. Output: a LOR file pept-locate reads (CSV or HDF5 /lors), in the scanner's "
        "coordinates, in time order, with its truth (CSV: LORS.truth.csv; HDF5: /truth; its "
        "`tracer` column is the tracer index)");
    lors->add_option("TRACKS", c.tracks,
                     "track files (.csv/.txt, H5MD .h5, or one LIGGGHTS dump .liggghts/.dump)")
        ->required()
        ->check(CLI::ExistingFile);
    lors->add_option("-o,--output", c.output, "output LOR file (.csv or .h5)")->required();
    lors->add_option(
            "--activity", c.activity,
            "tracer activity (MBq; count rates from the singles model, up to 1000 in all): "
            "one value for every tracer, or a comma-separated list of one per tracer")
        ->delimiter(',')
        ->allow_extra_args(false)
        ->default_str("10")
        ->transform(app::positive());
    lors->add_option("--seed", c.seed, "random seed (the same seed gives the same file)")
        ->capture_default_str();
    lors->add_option("--duration", c.duration_s,
                     "simulate at most this long from the first sample (seconds)")
        ->transform(app::positive());
    lors->add_option("--tracer", c.tracer,
                     "one H5MD input: simulate only tracer K (0-based), or the tracers K,L,... "
                     "recorded at once, in that order; LIGGGHTS dump: the particle of id K "
                     "(needed); not with several TRACKS")
        ->delimiter(',')
        ->type_name("UINT");
    lors->add_option("--dump-timestep", c.dump_timestep_s,
                     "LIGGGHTS dump: the run's timestep (s), times = step x timestep")
        ->transform(app::positive());
    lors->add_option("--chunk", c.chunk_ms,
                     "time chunk of the simulation (ms); changes the random numbers like a seed")
        ->capture_default_str()
        ->transform(app::positive());
    app::add_threads_option(*lors, c.threads, "threads (0: all cores); never changes the output");
    lors->add_flag("-q,--quiet", c.quiet, "no progress or summary on stderr");
    lors->add_flag("--print-scanner", c.print_scanner,
                   "print the scanner model (every term and its value) to stderr");
    add_scanner_options(*lors, c.scanner);
    add_physics_options(*lors, c.physics);
    add_medium_options(*lors, c.medium);
    return lors;
}

namespace {

// The track of one file (a chosen tracer or dump particle), or of several at once.
std::unique_ptr<core::TrackReader> open_tracks(const LorsCommand& c) {
    if (c.tracks.size() == 1) {
        const std::string& path = c.tracks.front();
        core::TrackReaderOptions topt;
        if (core::is_liggghts_dump(path)) {
            if (c.tracer.size() > 1)
                throw app::UsageError("--tracer: a LIGGGHTS dump gives one particle, by its id");
            if (!c.tracer.empty()) topt.particle_id = static_cast<std::int64_t>(c.tracer[0]);
            topt.dump_timestep_s = c.dump_timestep_s;
        } else {
            topt.tracers = c.tracer;
        }
        return core::open_track_reader(path, topt);
    }
    if (!c.tracer.empty()) {
        throw app::UsageError(
            "--tracer chooses a tracer of a single track file; with several TRACKS each CSV "
            "is one tracer and an H5MD file gives all of its tracers");
    }
    return core::open_combined_track_reader(c.tracks);
}

}  // namespace

void run_lors(const LorsCommand& c) {
    const app::StopSignals stop;
    app::use_threads(c.threads);
    const forward::ScannerSpec spec = scanner_spec(c.scanner);
    forward::Physics ph = physics(c.physics);
    ph.medium = medium(c.medium, placement(c.scanner), forward::make_geometry(spec)->fov_centre());
    const forward::Scanner scanner = forward::make_scanner(spec, ph);
    forward::SimulationOptions so;
    so.activity_mbq = c.activity.front();
    if (c.activity.size() > 1) so.tracer_activity_mbq = c.activity;
    so.seed = c.seed;
    so.chunk_ms = c.chunk_ms;
    if (c.duration_s) so.duration_ms = *c.duration_s * 1e3;
    so.placement = placement(c.scanner);
    so.validate();
    // The activity is checked before any output.
    if (so.tracer_activity_mbq.empty()) {
        (void)scanner.emission_rates(so.activity_mbq, 1);
    } else {
        (void)scanner.emission_rates(so.tracer_activity_mbq);
    }
    if (c.print_scanner) {
        std::fprintf(stderr, "%s", scanner.describe().c_str());
    }

    // The LOR file, and beside a CSV its truth and provenance files, against every track file.
    core::OutputPlan plan;
    plan.inputs(c.tracks);
    for (const std::string& path : forward::forward_output_paths(c.output)) {
        plan.output(path, path == c.output ? "-o"
                          : path == forward::truth_path_for(c.output)
                              ? "the truth file of -o"
                              : "the provenance file of -o");
    }
    plan.check();
    auto reader = open_tracks(c);
    const std::size_t tracers = reader->tracers();
    if (!so.tracer_activity_mbq.empty() && so.tracer_activity_mbq.size() != tracers) {
        throw app::UsageError("--activity: " + std::to_string(so.tracer_activity_mbq.size()) +
                              " values for " + std::to_string(tracers) +
                              (tracers == 1 ? " tracer" : " tracers") +
                              ": give one value for all, or one per tracer");
    }
    app::RunReport report("sim-tracer lors", c.quiet);
    const studies::RecordedTracks recorded = studies::record_tracks(
        scanner, *reader, c.tracks, so, c.output,
        [&](const forward::SimulationProgress& p) {
            report.progress(p.done, p.total, "t = %.1f s, %.2f M LORs", p.t_ms * 1e-3,
                            static_cast<double>(p.lors) * 1e-6);
        },
        stop.flag());
    const forward::SimulationSummary& sum = recorded.simulation;
    const double secs = report.seconds();
    if (sum.samples_outside > 0) {
        report.warning(
            "%llu of %llu track positions lie outside the field of view (the space between the "
            "active areas), where no true LOR can be recorded (check --offset/--rotate)",
            static_cast<unsigned long long>(sum.samples_outside),
            static_cast<unsigned long long>(sum.samples * sum.tracers));
    }
    if (recorded.trimmed) {
        report.warning(
            "the track files share t = %g .. %g ms: the samples of the longer ones outside "
            "that span were not simulated",
            recorded.shared_begin_ms, recorded.shared_end_ms);
    }
    if (sum.lors == 0) report.warning("no LORs were recorded");
    const double n = std::max<double>(1.0, static_cast<double>(sum.lors));
    report.summary(
        "%llu LORs over %.3f s (%.1f k/s; %.1f %% true, %.1f %% scattered, %.1f %% random) "
        "written to %s in %.2f s",
        static_cast<unsigned long long>(sum.lors), sum.duration_s(), sum.lor_rate_per_s() * 1e-3,
        100.0 * static_cast<double>(sum.by_kind[0]) / n,
        100.0 * static_cast<double>(sum.by_kind[1]) / n,
        100.0 * static_cast<double>(sum.by_kind[2]) / n, c.output.c_str(), secs);
}

}  // namespace peptkit::sim_tracer
