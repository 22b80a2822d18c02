#include "run_command.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/app/run_report.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/app/threads_option.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/quoted_text.hpp"
#include "peptkit/core/resource_limits.hpp"
#include "peptkit/core/same_file.hpp"
#include "peptkit/forward/forward_writer.hpp"
#include "peptkit/sim/checkpoint.hpp"
#include "peptkit/sim/run.hpp"
#include "peptkit/sim/run_size.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/scenario_reference.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_run_command(CLI::App& app, RunCommand& c) {
    auto* run = app.add_subcommand(
        "run",
        "run a DEM scenario (TOML, SI units; docs/scenarios.md): glass beads settle in the drum, "
        "then it turns; writes the tracers' tracks, snapshots of every particle and the "
        "observables in H5MD (docs/formats.md), read by `sim-tracer lors` and pept-fields");
    run->add_option("SCENARIO", c.scenario, "scenario file (.toml)")->check(CLI::ExistingFile);
    run->add_option("-o,--output", c.output, "output H5MD file (.h5)");
    run->add_option("--lors", c.lors,
                    "also write the tracers' synthetic LOR file (.csv or .h5) through the "
                    "scanner model, as `sim-tracer lors SIM.h5 -o LORS` would");
    run->add_option("--seed", c.seed, "random seed of the filling (overrides run.seed)");
    run->add_option("--duration", c.duration_s,
                    "seconds recorded after settling (overrides run.duration)")
        ->transform(app::positive());
    run->add_option("--checkpoint", c.checkpoint,
                    "write the run's state to this file periodically and on SIGINT/SIGTERM");
    run->add_option("--checkpoint-every", c.checkpoint_minutes,
                    "minutes of wall-clock time between periodic checkpoints")
        ->capture_default_str()
        ->transform(app::positive());
    run->add_option("--resume", c.resume,
                    "continue the run saved in this checkpoint (the same result, bit for bit, "
                    "as an uninterrupted run)")
        ->check(CLI::ExistingFile);
    run->add_flag("--print", c.print,
                  "print the scenario with every default filled in, and the beads and memory "
                  "it will take, and exit");
    run->add_flag("--force", c.force,
                  "run a scenario above the limits of its size (10,000,000 beads, the memory "
                  "available), which are refused otherwise");
    run->add_flag("--keys", c.keys,
                  "print the reference of every scenario key (Markdown tables: type, unit, "
                  "default, allowed values, meaning; docs/scenarios.md), and exit");
    app::add_threads_option(*run, c.threads,
                            "threads (0: all cores); the result is the same on any number");
    run->add_flag("-q,--quiet", c.quiet, "no progress or summary on stderr");
    run->add_option("--activity", c.lors_options.activity,
                    "with --lors: tracer activity (MBq), one for every tracer or a "
                    "comma-separated list of one per tracer")
        ->delimiter(',')
        ->allow_extra_args(false)
        ->default_str("10")
        ->transform(app::positive());
    add_scanner_options(*run, c.lors_options.scanner);
    add_physics_options(*run, c.lors_options.physics);
    add_medium_options(*run, c.lors_options.medium);
    return run;
}

namespace {

// "filling F of each section, nominal / measured at the end of settling: pentagon 0.5 / 0.483,
// pentagram 0.5 / 0.512 (packing of the bed's core 0.587, over 1203 beads; assumed 0.6)"
std::string fill_summary(const sim::RunSummary& sum) {
    std::string out = "filling F of each section, nominal / measured at the end of settling:";
    for (std::size_t j = 0; j < sum.section_names.size(); ++j) {
        // Names come from the scenario's text: escaped, never raw terminal escape sequences.
        out += (j == 0 ? " " : ", ") + core::quoted_text(sum.section_names[j], 80) + " " +
               core::format_g(sum.fill_nominal[j], 4) + " / " +
               (j < sum.fill_measured.size() ? core::format_g(sum.fill_measured[j], 4) : "-");
    }
    if (sum.fill_measured.empty()) return out + " (not measured)";
    if (!std::isfinite(sum.packing_measured)) {
        return out +
               " (not measured: the bed has no core, 1.5 largest diameters from the walls "
               "and below its surface)";
    }
    // Under a few hundred beads the core is a few diameters across and its packing follows the
    // layers along the walls and the surface more than the bulk's (docs/dem.md).
    const char* rough = sum.core_particles < 200 ? ": too few for more than a rough value" : "";
    return out + " (packing of the bed's core " + core::format_g(sum.packing_measured, 4) +
           ", over " + std::to_string(sum.core_particles) + " beads" + rough + "; assumed " +
           core::format_g(sum.packing_nominal, 4) + ")";
}

// The first line where two scenarios as written out differ: "LINE (here) / LINE (there)".
std::string first_difference(const std::string& a, const std::string& b) {
    std::size_t i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
    const auto line_at = [i](const std::string& s) {
        const std::size_t begin = s.rfind('\n', i == 0 ? 0 : i - 1);
        const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
        return s.substr(from, s.find('\n', from) - from);
    };
    return "'" + core::quoted_text(line_at(a), 200) + "' against the checkpoint's '" +
           core::quoted_text(line_at(b), 200) + "'";
}

// A SCENARIO, --seed or --duration given with --resume must agree with the checkpoint: the
// run goes on as the checkpoint's scenario says (its filling, made from its seed, is done),
// only to a later end. The same ones are accepted (scripts that resume give the command again).
void check_resume_agrees(const RunCommand& c, const sim::Scenario& checkpointed) {
    if (c.seed && *c.seed != checkpointed.run.seed) {
        throw core::ParameterError(
            "--seed " + std::to_string(*c.seed) + ": the run in " + c.resume + " has seed " +
            std::to_string(checkpointed.run.seed) +
            ", which chose its filling before the checkpoint was made (resume "
            "without --seed, or start a new run with this seed)");
    }
    if (c.scenario.empty()) return;
    sim::Scenario given = sim::read_scenario(c.scenario);
    sim::Scenario had = checkpointed;
    // Only the overridable keys may differ (they are checked above and by the checkpoint's
    // step), and where the files are.
    given.run.seed = had.run.seed;
    given.run.duration = had.run.duration;
    given.source_path.clear();
    had.source_path.clear();
    const std::string a = sim::to_toml(given), b = sim::to_toml(had);
    if (a != b) {
        throw core::ParameterError(
            c.scenario + ": not the scenario of the checkpoint " + c.resume +
            ", which the resumed run would follow: " + first_difference(a, b) +
            " (resume without SCENARIO, or give the checkpoint's)");
    }
}

}  // namespace

namespace {

// sim-tracer run writes H5MD, an HDF5 file: a name that says otherwise (sim.csv) would be read
// as text by the next program.
void refuse_non_h5md_name(const std::string& output) {
    std::string ext = std::filesystem::path(output).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".h5" && ext != ".hdf5" && ext != ".h5md") {
        throw app::UsageError("-o " + output +
                              ": sim-tracer run writes an H5MD (HDF5) file; give it a name "
                              "ending in .h5 (or .hdf5, .h5md)");
    }
}

}  // namespace

void run_run(RunCommand& c) {
    if (c.keys) {
        std::fputs(sim::scenario_key_tables_markdown().c_str(), stdout);
        return;
    }
    if (c.scenario.empty() && c.resume.empty()) {
        throw app::UsageError("sim-tracer run needs a SCENARIO file (or --resume CHECKPOINT)");
    }
    // A resumed run is the checkpoint's scenario, with the overrides it was started with.
    sim::Scenario scenario =
        c.resume.empty() ? sim::read_scenario(c.scenario) : sim::checkpoint_scenario(c.resume);
    // What the file records of its making: the overrides beside what the scenario said (the
    // scenario as run is recorded whole in the file too).
    if (!c.resume.empty()) check_resume_agrees(c, scenario);
    std::vector<std::pair<std::string, std::string>> settings;
    if (c.seed) {
        settings.emplace_back("seed", std::to_string(*c.seed) + " (--seed; the scenario has " +
                                          std::to_string(scenario.run.seed) + ")");
        scenario.run.seed = *c.seed;
    }
    if (c.duration_s) {
        // Seconds in the shortest form that reads back the same, as the scenario writes them.
        std::string given, had;
        core::append_number(given, *c.duration_s);
        core::append_number(had, scenario.run.duration);
        settings.emplace_back("duration",
                              given + " s (--duration; the scenario has " + had + " s)");
        scenario.run.duration = *c.duration_s;
    }
    if (!c.resume.empty()) settings.emplace_back("resumed from", c.resume);
    sim::validate(scenario, c.resume.empty() ? c.scenario : c.resume);
    if (c.print) {
        std::fputs(sim::to_toml(scenario).c_str(), stdout);
        // The size as a comment, so that the output still reads back as the scenario.
        const sim::RunSize size = sim::run_size(scenario);
        const core::MemoryBudget budget = core::memory_budget();
        std::string refused;
        try {
            sim::check_run_size(scenario, size, c.force, budget);
        } catch (const core::ParameterError&) {
            refused = c.force ? "" : " (above the limits: refused without --force)";
        }
        std::printf("\n# The run: %s%s.\n", sim::describe_run_size(size, budget).c_str(),
                    refused.c_str());
        return;
    }
    if (c.output.empty()) throw app::UsageError("sim-tracer run needs -o SIM.h5");
    refuse_non_h5md_name(c.output);
    std::vector<std::string> inputs;
    for (const std::string& in : {c.scenario, c.resume}) {
        if (!in.empty()) inputs.push_back(in);
    }
    settings.insert(
        settings.begin(),
        {"scenario", "as run in /parameters/scenario (the file's text in scenario_text)"});
    // Every file the run writes, checked against every file it reads before the DEM starts
    // (hours of work must not end in "the output is the input"): the H5MD file, the checkpoint,
    // the LOR file with its truth and provenance files; the scenario, its mesh, the checkpoint
    // resumed.
    core::OutputPlan plan;
    plan.input(c.scenario, "the scenario");
    for (const sim::SectionSpec& section : scenario.drum.sections)
        plan.input(section.file, "the scenario's mesh");
    // The checkpoint may be the one resumed: it is read whole at the start, then replaced.
    if (c.checkpoint.empty() || !core::same_file(c.resume, c.checkpoint))
        plan.input(c.resume, "--resume");
    plan.output(c.output, "-o");
    plan.output(c.checkpoint, "--checkpoint");
    if (!c.lors.empty()) {
        for (const std::string& path : forward::forward_output_paths(c.lors)) {
            plan.output(path, path == c.lors ? "--lors"
                              : path == forward::truth_path_for(c.lors)
                                  ? "the truth file of --lors"
                                  : "the provenance file of --lors");
        }
    }
    plan.check();

    app::use_threads(c.threads);
    {
        // The signals are watched while the DEM runs; run_lors watches them itself.
        const app::StopSignals stop;
        app::RunReport report("sim-tracer run", c.quiet);
        sim::RunOptions options;
        options.output = c.output;
        options.checkpoint = c.checkpoint;
        options.checkpoint_interval_s = c.checkpoint_minutes * 60.0;
        options.resume = c.resume;
        options.force_size = c.force;
        options.stop = stop.flag();
        options.progress = !c.quiet;
        options.provenance = core::provenance_text("sim-tracer run", inputs, settings);
        options.warn = [&report](const std::string& w) { report.warning("%s", w.c_str()); };
        sim::RunSummary sum;
        try {
            sum = sim::run_scenario(scenario, options);
        } catch (const core::Interrupted&) {
            // The checkpoint was written on the signal: say where the run can go on from.
            if (!c.checkpoint.empty()) {
                std::fprintf(stderr,
                             "sim-tracer run: the run's state is saved in %s; go on with "
                             "`sim-tracer run --resume %s -o %s`\n",
                             c.checkpoint.c_str(), c.checkpoint.c_str(), c.output.c_str());
            }
            throw;
        }
        report.summary(
            "%lld particles, %lld steps (%.2f M particle-steps/s); %lld tracer records, "
            "%lld snapshots written to %s in %.1f s",
            static_cast<long long>(sum.particles), static_cast<long long>(sum.steps),
            sum.particle_steps_per_second * 1e-6, static_cast<long long>(sum.tracer_records),
            static_cast<long long>(sum.snapshots), c.output.c_str(), report.seconds());
        report.summary(
            "deepest contacts: %.3g %% of a bead's radius with a wall, %.3g %% of the "
            "smaller radius between beads",
            100.0 * sum.largest_wall_overlap, 100.0 * sum.largest_pair_overlap);
        report.summary("%s", fill_summary(sum).c_str());
        // Beads that sink a tenth of their radius into each other are not the stiff glass the
        // contact law stands for (a fill of 1, or soft contacts): the numbers are run, but said.
        if (std::max(sum.largest_pair_overlap, sum.largest_wall_overlap) > 0.1) {
            report.warning(
                "contacts %.3g %% deep (of a radius), above 10 %%: the beads are squeezed (a "
                "fill near 1, or contacts too soft for the load: a shorter contact_time)",
                100.0 * std::max(sum.largest_pair_overlap, sum.largest_wall_overlap));
        }
    }
    if (!c.lors.empty()) {
        LorsCommand& l = c.lors_options;
        l.tracks = {c.output};
        l.output = c.lors;
        l.seed = scenario.run.seed;
        l.threads = c.threads;
        l.quiet = c.quiet;
        // The simulation's file is complete and stays: the LORs are remade from it at any time
        // with `sim-tracer lors SIM.h5 -o LORS` (a DEM run may have taken hours).
        const std::string kept = c.output +
                                 " is complete and kept; make the LOR file from it with "
                                 "`sim-tracer lors " +
                                 c.output + " -o " + c.lors + "`";
        try {
            run_lors(l);
        } catch (const core::Interrupted&) {
            std::fprintf(stderr, "sim-tracer run: the LOR file was not written; %s\n",
                         kept.c_str());
            throw;
        } catch (const app::UsageError&) {
            std::fprintf(stderr, "sim-tracer run: the LOR file was not written; %s\n",
                         kept.c_str());
            throw;
        } catch (const std::exception& e) {
            throw core::OutputError(std::string(e.what()) + " (" + kept + ")");
        }
    }
}

}  // namespace peptkit::sim_tracer
