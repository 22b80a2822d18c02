#include "score_command.hpp"

#include <cstdio>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/core/combined_track_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/location_reader.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/studies/multi_track_score.hpp"
#include "peptkit/studies/track_error.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_score_command(CLI::App& app, ScoreCommand& c) {
    auto* score = app.add_subcommand(
        "score",
        "the error of located positions (pept-locate output) against the track they came "
        "from, placed in the scanner as `sim-tracer lors` placed it. One tracer: one line of "
        "key=value (mm): compared skipped rms_mm mean_mm median_mm p95_mm max_mm bias_mm. "
        "Several tracers (several TRACKS, combined as `sim-tracer lors` combines them, or an "
        "H5MD file of several): each label (the locations' label column; without one, each "
        "location's nearest tracer) is matched to the tracer nearest to most of its "
        "locations, then one line per tracer: tracer labels locations coverage (fraction of "
        "--bin bins of the span with a location of its labels within --between of it) rms_mm "
        "rms_x_mm rms_y_mm rms_z_mm switches (label changes along the tracer, over the "
        "locations nearest to it within --between) between (its locations farther than "
        "--between from every tracer); then a line tracer=all: tracers labels compared skipped "
        "noise (label < 0) between switches rms_mm");
    score->add_option("LOCATIONS", c.locations, "locations file (.csv or .h5)")
        ->required()
        ->check(CLI::ExistingFile);
    score->add_option("TRACKS", c.tracks, "the track files given to `sim-tracer lors`")
        ->required()
        ->check(CLI::ExistingFile);
    score
        ->add_option("--tracer", c.tracer,
                     "one H5MD input: compare with tracer K only, or with the tracers K,L,... "
                     "(as `sim-tracer lors --tracer K,L,...` recorded them); not with several "
                     "TRACKS")
        ->delimiter(',')
        ->type_name("UINT");
    score
        ->add_option("--between", c.between_mm,
                     "several tracers: a location farther than this from every tracer is "
                     "'between tracers' (mm)")
        ->capture_default_str()
        ->transform(app::positive());
    score->add_option("--bin", c.bin_ms, "several tracers: the bins of the coverage (ms)")
        ->capture_default_str()
        ->transform(app::positive());
    score->add_flag("--per-tracer", c.per_tracer,
                    "the lines per tracer (and labels) for a single tracer too");
    add_scanner_options(*score, c.scanner);
    return score;
}

namespace {

core::TrackSamples read_tracks(const ScoreCommand& c) {
    if (c.tracks.size() == 1) {
        core::TrackReaderOptions topt;
        topt.tracers = c.tracer;
        return core::read_all_track(c.tracks.front(), topt);
    }
    if (!c.tracer.empty()) {
        throw app::UsageError(
            "--tracer chooses a tracer of a single track file; with several TRACKS each CSV "
            "is one tracer and an H5MD file gives all of its tracers");
    }
    auto reader = core::open_combined_track_reader(c.tracks);
    return core::read_all_track(*reader);
}

std::string label_list(const std::vector<std::int32_t>& labels) {
    if (labels.empty()) return "none";
    std::string s;
    for (std::int32_t l : labels) {
        if (!s.empty()) s += ',';
        s += std::to_string(l);
    }
    return s;
}

}  // namespace

void run_score(const ScoreCommand& c) {
    studies::MultiTrackScoreOptions mo;
    mo.between_mm = c.between_mm;
    mo.bin_ms = c.bin_ms;
    mo.validate();
    const auto geometry = forward::make_geometry(scanner_spec(c.scanner));
    const forward::Placement pl = placement(c.scanner);
    core::TrackSamples track = read_tracks(c);
    pl.apply(track.x.data(), track.y.data(), track.z.data(), track.x.size(),
             geometry->fov_centre());
    auto reader = core::open_location_reader(c.locations);
    const auto locations = core::read_all_locations(*reader);
    if (track.tracers == 1 && !c.per_tracer) {
        const studies::TrackError e = studies::track_error(locations, track, 0);
        if (e.compared == 0) {
            throw core::InputError(c.locations + ": no location lies within the track's time span");
        }
        std::printf(
            "compared=%zu skipped=%zu rms_mm=%.4f mean_mm=%.4f median_mm=%.4f p95_mm=%.4f "
            "max_mm=%.4f bias_mm=%.4f,%.4f,%.4f\n",
            e.compared, e.skipped, e.rms, e.mean, e.median, e.p95, e.max, e.bias[0], e.bias[1],
            e.bias[2]);
        return;
    }
    mo.labels_from_nearest = !reader->has_labels();
    if (mo.labels_from_nearest) {
        std::fprintf(stderr,
                     "sim-tracer score: note: %s has no label column: each location is taken "
                     "as its nearest tracer's\n",
                     c.locations.c_str());
    }
    const studies::MultiTrackScore s = studies::multi_track_score(locations, track, mo);
    if (s.compared == 0) {
        throw core::InputError(c.locations + ": no location lies within the track's time span");
    }
    for (std::size_t k = 0; k < s.tracers.size(); ++k) {
        const studies::TracerScore& t = s.tracers[k];
        std::printf(
            "tracer=%zu labels=%s locations=%zu coverage=%.4f rms_mm=%.4f rms_x_mm=%.4f "
            "rms_y_mm=%.4f rms_z_mm=%.4f switches=%zu between=%zu\n",
            k, label_list(t.labels).c_str(), t.locations, t.coverage, t.rms, t.rms_axis[0],
            t.rms_axis[1], t.rms_axis[2], t.switches, t.between);
    }
    std::printf(
        "tracer=all tracers=%zu labels=%zu compared=%zu skipped=%zu noise=%zu between=%zu "
        "switches=%zu rms_mm=%.4f\n",
        s.tracers.size(), s.labels, s.compared, s.skipped, s.noise, s.between, s.switches, s.rms);
}

}  // namespace peptkit::sim_tracer
