// pept-fields: tracer locations (measured or simulated) and all-particle snapshots to
// occupancy, velocity and phi_S fields, projections, profiles and mixing indices; and the
// comparison of two such files.
//
//   pept-fields [INPUT...] [--species NAME=FILE[:VOLUME_SHARE] ...] -o OUT.h5 [--cell MM]
//               [--bounds x0:x1,y0:y1,z0:z1] [--max-error MM] [--max-gap MS] [--png DIR]
//               [--threads N]
//   pept-fields compare A.h5 B.h5 [-o DIFF.h5] [--png DIR]
//   pept-fields record-time REFERENCE.h5 --recording NAME=FILE ... [-o TABLE.tsv] [--png DIR]
//               [--tracers K,...] [--durations S,...] [--threshold L1] [--field F ...]
//               [pept-fields' filter, velocity and frame options]
//
// A thin front end: options -> peptkit::fields::run_fields / compare_files,
// peptkit::studies::record_time; peptkit::app runs it
// and gives the exit codes. See docs/fields.md and docs/formats.md.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/parsed_by.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/app/run_report.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/output_group.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/version.hpp"
#include "peptkit/core/write_text_file.hpp"
#include "peptkit/fields/compare.hpp"
#include "peptkit/fields/fields_run.hpp"
#include "peptkit/fields/frame_transform.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"
#include "peptkit/fields/xdmf.hpp"
#include "peptkit/fields_figures/field_figures.hpp"
#include "peptkit/studies/record_time.hpp"

// Cairo's text (the figures of --png) loads fontconfig's configuration once for the life of the
// process, which LeakSanitizer reports as a leak: suppressed (read only under LSan).
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libfontconfig.so\n";
}

namespace {

namespace fields = peptkit::fields;
namespace fields_figures = peptkit::fields_figures;

// The figures' folder, made when absent (and removed again if the outputs are not committed);
// a file of that name is an error.
void make_png_folder(peptkit::core::OutputGroup& outputs, const std::string& dir) {
    if (dir.empty()) return;
    try {
        outputs.make_folder(dir);
    } catch (const peptkit::core::OutputError& e) {
        throw peptkit::core::OutputError(std::string(e.what()) +
                                         " (--png takes the folder of the figures)");
    }
}

// The values of a list option as given, joined by commas (for the provenance).
std::string given(const CLI::Option* option) {
    std::string text;
    for (const std::string& v : option->results()) text += (text.empty() ? "" : ",") + v;
    return text;
}

// record-time's figure of a field: record_time_FIELD.png, the slashes as underscores.
std::string record_time_figure(std::string field) {
    for (char& c : field)
        if (c == '/') c = '_';
    return "record_time_" + field + ".png";
}

std::string g17(double v) {
    return peptkit::core::format_g(v, 17);
}

}  // namespace

int main(int argc, char** argv) {
    namespace app = peptkit::app;
    ::setenv("OMP_WAIT_POLICY", "passive", 0);
    CLI::App cli{
        "pept-fields: time-averaged fields from tracer locations (pept-locate CSV or HDF5), "
        "simulated tracers (sim-tracer H5MD), LIGGGHTS dumps, or all-particle snapshots: "
        "occupancy, velocity, speed and the concentration phi_S of the small species on a grid, "
        "with 2D projections, 1D profiles, mixing indices, an .xdmf for ParaView and figures "
        "(docs/fields.md).\n`pept-fields compare A.h5 B.h5` compares two such files.",
        "pept-fields"};
    cli.set_version_flag("--version",
                         std::string("pept-fields (peptkit) ") + peptkit::core::version_string);
    cli.require_subcommand(0, 1);

    fields::FieldsRunOptions o;
    std::string png_dir;  // pept-fields' --png: the figures, drawn after run_fields
    std::string bounds;
    std::vector<double> origin;
    std::vector<std::string> rotate;
    std::optional<double> max_error, max_gap;
    std::vector<std::size_t> tracers;
    std::optional<long long> particle_id;
    std::string label_species;
    bool quiet = false;
    cli.add_option(
           "INPUT", o.inputs,
           "tracer inputs: " + fields::tracer_input_choices() + "; a dump needs --particle-id")
        ->check(CLI::ExistingFile);
    cli.add_option("--species", o.species,
                   "NAME=FILE[:VOLUME_SHARE]: a tracer input of species NAME, whose share of the "
                   "solid volume weighs its occupancy in phi_S (default: equal shares); the "
                   "first species given is the small one unless --small says otherwise");
    cli.add_option("--snapshots", o.snapshots,
                   "all-particle snapshots instead of tracers: a sim-tracer H5MD file "
                   "(/particles/all) or LIGGGHTS dumps")
        ->check(CLI::ExistingFile);
    cli.add_option("-o,--output", o.output, "output fields file (.h5; the .xdmf goes beside it)");
    cli.add_option("--cell", o.cell, "cell size (mm)")
        ->capture_default_str()
        ->transform(app::positive());
    cli.add_option("--bounds", bounds,
                   "x0:x1,y0:y1,z0:z1 (mm, drum frame): the grid's box (default: the data's "
                   "extent, for which tracer inputs larger than --hold-mb are read twice)");
    double hold_mb = static_cast<double>(o.hold_bytes >> 20);
    cli.add_option("--hold-mb", hold_mb,
                   "without --bounds, tracer inputs of at most this many MB in all are read "
                   "once and held whole; larger ones are read twice (first for the grid's "
                   "extent) and binned as they are read, in bounded memory (0: always so)")
        ->capture_default_str()
        ->transform(app::non_negative());
    cli.add_option("--max-error", max_error, "drop locations whose error (mm) is larger")
        ->transform(app::positive());
    cli.add_option("--max-gap", max_gap,
                   "split a track where successive locations are further apart in time (ms)")
        ->transform(app::positive());
    const CLI::Option* origin_option =
        cli.add_option("--origin", origin,
                       "X,Y,Z (mm, camera frame): the point that becomes the origin of the drum "
                       "frame")
            ->delimiter(',')
            ->expected(3)
            ->type_name("FLOAT")
            ->transform(app::finite_number());
    const CLI::Option* rotate_option =
        cli.add_option("--rotate", rotate,
                       "rotations from the camera to the drum frame, applied in order after "
                       "--origin, e.g. \"x:90\" or \"y:-90,z:30\" (axis:degrees; axis=x, y or z: "
                       "that axis onto z), so that the drum axis becomes z")
            ->delimiter(',')
            ->type_name("AXIS:DEG")
            ->check(app::parsed_by(
                [](const std::string& item) { return fields::parse_rotation(item, "--rotate"); },
                "AXIS:DEG", "--rotate"));
    cli.add_option("--velocity-window", o.tracer.fit.window, "locations per velocity fit (odd)")
        ->capture_default_str();
    cli.add_option("--velocity-degree", o.tracer.fit.degree,
                   "degree of the local polynomial fitted for velocities")
        ->capture_default_str();
    cli.add_flag("--refit-velocity", o.tracer.refit_velocity,
                 "fit velocities even where a simulation file has them");
    const CLI::Option* tracer_option =
        cli.add_option("--tracer", tracers, "sim-tracer H5MD inputs: only these tracers (0-based)");
    cli.add_option("--particle-id", particle_id, "LIGGGHTS dump inputs: the particle to follow");
    cli.add_option("--labels", o.tracer.labels,
                   "labelled locations (pept-locate --method pept-ml): only these tracks (comma "
                   "list; default: all; locations in no track, -1, are always left out)")
        ->delimiter(',')
        ->transform(app::at_least(0));
    cli.add_option("--label-species", label_species,
                   "labelled locations: the species of each track, LABEL=NAME,... (e.g. "
                   "0=large,1=small), or 'each' for a species per label ('label 0', ...); "
                   "default: the file's species");
    cli.add_option("--dump-timestep", o.tracer.dump_timestep_s,
                   "LIGGGHTS dumps: the simulation's timestep (s), to turn steps into times")
        ->transform(app::positive());
    const CLI::Option* type_names_option =
        cli.add_option("--type-names", o.type_names,
                       "LIGGGHTS snapshots: names of particle types 1, 2, ... (comma separated)")
            ->delimiter(',');
    cli.add_option("--small", o.small,
                   "the small species of phi_S (default: the smallest diameter where the "
                   "inputs state diameters, else the first species)");
    cli.add_option("--min-samples", o.min_samples,
                   "cells crossed fewer times have no velocity or speed (NaN)")
        ->capture_default_str();
    cli.add_option("--lacey-particles", o.lacey_particles,
                   "particles per cell for the Lacey index (> 1; default: estimated for "
                   "snapshots; not computed for tracers)")
        ->transform(app::finite_number());
    cli.add_option("--png", png_dir, "write the figures into this folder (made if absent)");
    app::add_threads_option(cli, o.threads);
    cli.add_flag("-q,--quiet", quiet, "no progress or summary on stderr");

    std::string a_file, b_file, diff_file, diff_png;
    auto* compare = cli.add_subcommand(
        "compare",
        "compare two fields files (experiment and simulation, two simulations, a tracer and the "
        "snapshots): B - A on A's grid (B resampled when the grids differ), and per field the "
        "L1 and L2 differences, the correlation and the cells compared");
    compare->add_option("A", a_file, "the reference fields file")
        ->required()
        ->check(CLI::ExistingFile);
    compare->add_option("B", b_file, "the fields file compared with it")
        ->required()
        ->check(CLI::ExistingFile);
    compare->add_option("-o,--output", diff_file,
                        "write the differences to this file (.h5; its .xdmf beside it)");
    compare->add_option("--png", diff_png,
                        "write the difference maps into this folder (made if absent)");

    std::string reference, table_file, study_png;
    std::vector<std::string> recordings,
        study_fields{"fields/phi_small", "projections/zy/phi_small", "profiles/z/phi_small",
                     "fields/speed"};
    std::vector<std::size_t> study_tracers;
    std::vector<double> study_durations;
    double threshold = 0.05, min_coverage = 0.9;
    auto* record = cli.add_subcommand(
        "record-time",
        "how long must one record? The maps of one file per tracer (--recording), for growing "
        "tracer counts and recorded times, against a reference fields file (the Eulerian truth: "
        "pept-fields --snapshots of the simulation, or its true tracks), on the reference's grid: "
        "per field the L1 difference against the time recorded, and the time from which it stays "
        "below --threshold; pept-fields' filter, velocity and frame options (--origin, --rotate, "
        "--max-error, ...) apply to the recordings");
    record->fallthrough();  // the filter, velocity and frame options are pept-fields' own
    record->add_option("REFERENCE", reference, "the reference fields file (pept-fields output)")
        ->required()
        ->check(CLI::ExistingFile);
    record
        ->add_option("--recording", recordings,
                     "NAME=FILE[:VOLUME_SHARE]: one tracer's recording (locations) of species "
                     "NAME; give each tracer's file, in the order they are taken")
        ->required();
    record
        ->add_option("--tracers", study_tracers,
                     "tracer counts per species (comma list; default 1, 2, 4, ... up to all)")
        ->delimiter(',')
        ->transform(app::at_least(1));
    record
        ->add_option("--durations", study_durations,
                     "recorded times (s, comma list; default: the shortest recording's span / "
                     "32, / 16, ..., whole)")
        ->delimiter(',')
        ->transform(app::positive());
    record
        ->add_option("--threshold", threshold,
                     "the L1 difference to stay below, in each field's unit (phi_S: a fraction; "
                     "speed: mm/ms = m/s)")
        ->capture_default_str()
        ->transform(app::positive());
    record
        ->add_option("--field", study_fields,
                     "the fields reported and drawn (as pept-fields compare names them)")
        ->capture_default_str();
    record->add_option("-o,--output", table_file,
                       "write the table (tab-separated, every field compared) to this file");
    record->add_option("--png", study_png,
                       "write a figure per --field into this folder (made if absent)");

    // The filter, velocity, frame and tracer options into o.tracer; the threads.
    auto set_tracer_options = [&] {
        o.tracer.filter.max_error = max_error;
        o.tracer.filter.max_gap = max_gap;
        o.hold_bytes = static_cast<std::uintmax_t>(std::min(hold_mb, 1e12) * 1048576.0);
        o.tracer.filter.validate();
        o.tracer.fit.validate();
        if (!origin.empty()) o.tracer.transform.origin = {origin[0], origin[1], origin[2]};
        o.tracer.transform.rotation = fields::parse_rotation(given(rotate_option), "--rotate");
        o.tracer.tracers = tracers;
        if (particle_id) o.tracer.particle_id = *particle_id;
        if (!label_species.empty())
            fields::parse_label_species(label_species, o.tracer, "--label-species");
        app::use_threads(o.threads);
    };

    return app::run_program(cli, argc, argv, [&] {
        const app::StopSignals stop;
        // Every output of a run is staged and appears, all together, only when the run is
        // complete and not stopped: the .h5, its .xdmf and the figures.
        peptkit::core::OutputGroup outputs;
        if (compare->parsed()) {
            // Every file the comparison writes (the .xdmf, each map and its provenance file)
            // against both inputs, before any work.
            peptkit::core::OutputPlan plan;
            plan.input(a_file, "A");
            plan.input(b_file, "B");
            plan.output(diff_file, "-o");
            if (!diff_file.empty())
                plan.output(fields::xdmf_path_for(diff_file), "the .xdmf of -o");
            plan.outputs_in(diff_png, fields_figures::difference_figure_files(), "a map of --png");
            plan.check();
            make_png_folder(outputs, diff_png);
            if (!diff_png.empty()) {
                for (const std::string& f : fields_figures::difference_figure_files())
                    outputs.own((std::filesystem::path(diff_png) / f).string());
            }
            const fields::Comparison c = fields::compare_files(a_file, b_file);
            std::fputs(fields::comparison_report(c).c_str(), stdout);
            const std::string prov =
                peptkit::core::provenance_text("pept-fields compare", {a_file, b_file}, {});
            std::vector<std::string> notes;
            outputs.write([&] {
                if (!diff_file.empty()) {
                    const std::string h5 = outputs.stage(diff_file);
                    fields::write_comparison(h5, c, prov);
                    stop.throw_if_stopped();
                    fields::write_xdmf(outputs.stage(fields::xdmf_path_for(diff_file)), h5,
                                       c.difference.fields);
                }
                if (!diff_png.empty()) {
                    notes = fields_figures::write_difference_figures(
                                c, outputs.stage_folder(diff_png), prov, stop.flag())
                                .notes;
                }
            });
            stop.throw_if_stopped();
            outputs.commit();
            for (const auto& n : notes)
                std::fprintf(stderr, "pept-fields compare: warning: %s\n", n.c_str());
            return;
        }
        if (record->parsed()) {
            if (!o.inputs.empty() || !o.species.empty() || !o.snapshots.empty() ||
                !o.output.empty() || !png_dir.empty())
                throw peptkit::core::ParameterError(
                    "record-time: give the recordings with --recording NAME=FILE, and -o and "
                    "--png after record-time (INPUT, --species, --snapshots are pept-fields' "
                    "own)");
            set_tracer_options();
            namespace studies = peptkit::studies;
            studies::RecordTimeOptions ro;
            std::vector<std::string> inputs{reference};
            for (const std::string& r : recordings) {
                ro.recordings.push_back(fields::parse_species_option(r, "--recording"));
                inputs.push_back(ro.recordings.back().file);
            }
            peptkit::core::OutputPlan plan;
            plan.input(reference, "REFERENCE");
            plan.inputs(std::vector<std::string>(inputs.begin() + 1, inputs.end()), "--recording");
            if (!table_file.empty()) plan.output(table_file, "-o");
            std::vector<std::string> figures;
            for (const std::string& f : study_fields) {
                const std::string name = record_time_figure(f);
                figures.insert(figures.end(),
                               {name, name.substr(0, name.size() - 4) + ".provenance.txt"});
            }
            plan.outputs_in(study_png, figures, "a figure of --png");
            plan.check();
            make_png_folder(outputs, study_png);
            ro.tracer = o.tracer;
            ro.tracer_counts = study_tracers;
            for (double d : study_durations) ro.durations_ms.push_back(1000.0 * d);
            ro.small = o.small;
            ro.min_samples = o.min_samples;
            ro.threads = o.threads;
            app::RunReport report("pept-fields record-time", quiet);
            const fields::FieldsFile ref = fields::read_fields_file(reference);
            const studies::RecordTimeStudy study = studies::record_time(
                ref, ro,
                [&](const std::string& line) { report.progress(0, 0, "%s", line.c_str()); },
                stop.flag());
            const std::string prov = peptkit::core::provenance_text(
                "pept-fields record-time", inputs,
                {{"threshold", g17(threshold)},
                 {"min coverage", g17(min_coverage)},
                 {"velocity fit", "window " + std::to_string(o.tracer.fit.window) + ", degree " +
                                      std::to_string(o.tracer.fit.degree)}});
            // The fields asked for that some map compared (a reference of snapshots has no
            // velocities, so no speed).
            std::vector<std::string> drawn;
            for (const std::string& f : study_fields) {
                bool compared = false;
                for (const auto& p : study.points)
                    compared = compared || (p.find(f) != nullptr && std::isfinite(p.find(f)->l1));
                if (compared)
                    drawn.push_back(f);
                else
                    report.warning("%s: not compared (absent from the reference or the maps)",
                                   f.c_str());
            }
            outputs.write([&] {
                if (!table_file.empty())
                    peptkit::core::write_text_file(outputs.stage(table_file),
                                                   studies::record_time_table(study));
                if (!study_png.empty()) {
                    const std::string dir = outputs.stage_folder(study_png);
                    for (const std::string& f : drawn) {
                        studies::record_time_chart(study, f, threshold)
                            .write_png(dir + "/" + record_time_figure(f), 800, 560, prov);
                        stop.throw_if_stopped();
                    }
                }
            });
            stop.throw_if_stopped();
            outputs.commit();
            report.finish();
            // The answer, on stdout: per field and tracer count, the time from which L1 stays
            // below the threshold.
            std::printf(
                "field\ttracers\tl1_at_longest\tcoverage_at_longest\ttime_below_s (L1 < %g, "
                "coverage >= %g)\n",
                threshold, min_coverage);
            for (const std::string& f : drawn) {
                for (std::size_t k : study.tracer_counts) {
                    double last = std::numeric_limits<double>::quiet_NaN(), covered = 0.0;
                    for (const auto& p : study.points) {
                        const fields::FieldDifference* d = p.find(f);
                        if (p.tracers != k || d == nullptr) continue;
                        last = d->l1;
                        covered = p.coverage[static_cast<std::size_t>(d - p.fields.data())];
                    }
                    const std::optional<double> t =
                        studies::time_below(study, f, k, threshold, min_coverage);
                    std::printf("%s\t%zu\t%.4g\t%.3g\t%s\n", f.c_str(), k, last, covered,
                                t ? g17(*t / 1000.0).c_str() : "not reached");
                }
            }
            for (const auto& n : study.notes) report.warning("%s", n.c_str());
            return;
        }
        if (o.output.empty()) throw peptkit::core::ParameterError("-o OUT.h5 is needed");
        const bool tracer_inputs = !o.inputs.empty() || !o.species.empty();
        if (tracer_inputs && !o.snapshots.empty())
            throw peptkit::core::ParameterError(
                "--snapshots: give either tracer inputs (INPUT, --species) or snapshots, not "
                "both (run pept-fields twice and compare the files)");
        if (!tracer_inputs && o.snapshots.empty())
            throw peptkit::core::ParameterError(
                "no input: give locations or tracks (INPUT, --species NAME=FILE) "
                "or --snapshots FILE");
        if (o.lacey_particles != 0.0 && !(o.lacey_particles > 1.0))
            throw peptkit::core::ParameterError("--lacey-particles " + g17(o.lacey_particles) +
                                                ": the particles per cell must be > 1");
        if (!bounds.empty()) {
            // A flag's own value: a usage error (exit 2), as --cell's.
            try {
                o.bounds = fields::parse_bounds(bounds, "--bounds");
            } catch (const peptkit::core::ParameterError& e) {
                throw peptkit::app::UsageError(e.what());
            }
        }
        set_tracer_options();
        std::vector<std::string> all_inputs = o.inputs;
        for (const auto& s : o.species)
            all_inputs.push_back(fields::parse_species_option(s, "--species").file);
        all_inputs.insert(all_inputs.end(), o.snapshots.begin(), o.snapshots.end());
        // Every file the run writes (the .xdmf, each figure and its provenance file) against
        // every input, before any is read: an input inside --png DIR named like a figure's
        // provenance file would otherwise be replaced.
        peptkit::core::OutputPlan plan;
        plan.inputs(all_inputs);
        plan.output(o.output, "-o");
        plan.output(fields::xdmf_path_for(o.output), "the .xdmf of -o");
        plan.outputs_in(png_dir, fields_figures::field_figure_files(), "a figure of --png");
        plan.check();
        make_png_folder(outputs, png_dir);
        // A figure of an earlier run into the same folder that this run does not draw (a second
        // species' phi_S) is removed when the outputs are committed: the folder shows one run.
        if (!png_dir.empty()) {
            for (const std::string& f : fields_figures::field_figure_files())
                outputs.own((std::filesystem::path(png_dir) / f).string());
        }

        app::RunReport report("pept-fields", quiet);
        std::vector<std::pair<std::string, std::string>> settings{
            {"cell", g17(o.cell) + " mm"},
            {"velocity fit", "window " + std::to_string(o.tracer.fit.window) + ", degree " +
                                 std::to_string(o.tracer.fit.degree)},
            {"min samples", std::to_string(o.min_samples)}};
        if (!bounds.empty()) settings.emplace_back("bounds", bounds);
        if (max_error) settings.emplace_back("max error", g17(*max_error) + " mm");
        if (max_gap) settings.emplace_back("max gap", g17(*max_gap) + " ms");
        if (!origin.empty()) settings.emplace_back("origin", given(origin_option));
        if (!rotate.empty()) settings.emplace_back("rotate", given(rotate_option));
        for (const auto& s : o.species) settings.emplace_back("species", s);
        if (!label_species.empty()) settings.emplace_back("label species", label_species);
        if (!o.tracer.labels.empty()) {
            std::string v;
            for (auto l : o.tracer.labels) v += (v.empty() ? "" : ",") + std::to_string(l);
            settings.emplace_back("labels", v);
        }
        if (!o.small.empty()) settings.emplace_back("small", o.small);
        // What the inputs were read as, and the settings that read them.
        for (const auto& f : o.snapshots) settings.emplace_back("snapshots", f);
        if (!o.type_names.empty()) settings.emplace_back("type names", given(type_names_option));
        if (o.tracer.dump_timestep_s)
            settings.emplace_back("dump timestep", g17(*o.tracer.dump_timestep_s) + " s");
        if (!tracers.empty()) settings.emplace_back("tracers", given(tracer_option));
        if (particle_id) settings.emplace_back("particle id", std::to_string(*particle_id));
        if (o.tracer.refit_velocity) settings.emplace_back("refit velocity", "yes");
        if (o.lacey_particles != 0.0)
            settings.emplace_back("lacey particles", g17(o.lacey_particles));
        o.provenance = peptkit::core::provenance_text("pept-fields", all_inputs, settings);

        const auto progress = [&](const std::string& line) {
            report.progress(0, 0, "%s", line.c_str());
        };
        fields::FieldsRunSummary s = fields::run_fields(o, outputs, progress, stop.flag());
        if (!png_dir.empty()) {
            // The figures of what run_fields wrote, staged into the same group.
            progress("drawing the figures into " + png_dir);
            outputs.write([&] {
                const fields_figures::FiguresWritten w = fields_figures::write_field_figures(
                    s.result, outputs.stage_folder(png_dir), o.provenance, stop.flag());
                for (const std::string& file : w.files) s.files.push_back(outputs.final_text(file));
                s.notes.insert(s.notes.end(), w.notes.begin(), w.notes.end());
            });
        }
        // A signal after the library's last look still leaves nothing.
        stop.throw_if_stopped();
        outputs.commit();
        report.finish();
        for (const auto& in : s.inputs) {
            std::string labelled;
            if (in.unlabelled > 0 || in.tracers > 1) {
                labelled = ", " + std::to_string(in.tracers) + " tracks (" +
                           std::to_string(in.unlabelled) + " locations in none, left out)";
            }
            // The velocity fit's special windows, when there were any (velocity_fit.hpp).
            std::string fit;
            if (in.fit.degenerate > 0)
                fit += ", " + std::to_string(in.fit.degenerate) +
                       " velocity windows of one time (velocity 0)";
            if (in.fit.fallback > 0)
                fit += ", " + std::to_string(in.fit.fallback) + " velocity windows fitted by QR";
            report.summary(
                "%s (%s): %zu locations, %zu dropped (error), %zu paths, %zu gaps split%s%s%s",
                in.file.c_str(), std::string(in.format->description).c_str(), in.paths.locations,
                in.paths.dropped_error, in.paths.paths, in.paths.splits, labelled.c_str(),
                in.velocities_from_file ? ", velocities from the file" : "", fit.c_str());
        }
        if (s.frames > 0) report.summary("%zu frames of %zu particles", s.frames, s.particles);
        const auto& g = s.result.fields.grid;
        report.summary("grid %zu x %zu x %zu cells of %s mm from (%s, %s, %s) mm", g.shape[0],
                       g.shape[1], g.shape[2], g17(o.cell).c_str(), g17(g.origin[0]).c_str(),
                       g17(g.origin[1]).c_str(), g17(g.origin[2]).c_str());
        const auto& ix = s.result.indices;
        const auto& names = s.result.fields.species_names;
        for (std::size_t k = 0; k < ix.axial_centre_of_mass.size() && k < names.size(); ++k)
            report.summary("axial centre of mass of %s: %.3f mm", names[k].c_str(),
                           ix.axial_centre_of_mass[k]);
        if (ix.intensity_of_segregation)
            report.summary("intensity of segregation: %.4f", *ix.intensity_of_segregation);
        if (ix.flowing_layer_angle)
            report.summary("flowing layer: inclined %.1f deg, descending towards %sx",
                           std::abs(*ix.flowing_layer_angle),
                           *ix.flowing_layer_angle >= 0.0 ? "+" : "-");
        if (ix.lacey)
            report.summary("Lacey index: %.4f (%.1f particles per cell)", *ix.lacey,
                           ix.lacey_particles_per_sample.value_or(0.0));
        for (const auto& n : s.notes) report.warning("%s", n.c_str());
        if (!s.lacey_missing.empty())
            report.warning("%s with --lacey-particles N", s.lacey_missing.c_str());
        report.summary("%zu files written (%s and its .xdmf%s) in %.2f s", s.files.size(),
                       o.output.c_str(), png_dir.empty() ? "" : ", figures", report.seconds());
    });
}
