// sim-tracer: simulated tracers and their synthetic PEPT recordings.
//
//   sim-tracer lors TRACKS(.csv|.h5) -o LORS(.csv|.h5) [--scanner NAME] [--activity MBQ]
//              [--seed S] [scanner, placement and physics options]
//   sim-tracer score LOCATIONS TRACKS [scanner and placement options]
//   sim-tracer accuracy [--activities 1,10,30] [--speeds 0.1,1] [--png FIG] [--table FILE]
//   sim-tracer count-rates CURVE.csv [--separation 525] [--png FIG] [--table FILE]
//              [physics options]
//   sim-tracer validate [--png DIR] [--table FILE]
//   sim-tracer run SCENARIO.toml -o SIM.h5 [--lors LORS] [--seed S] [--duration SECONDS]
//              [--checkpoint FILE] [--resume FILE] [--print] [scanner options for --lors]
//   sim-tracer mesh SCENARIO.toml -o DRUM.stl [--ascii] [--circle-segments N]
//   sim-tracer analyse SIM.h5 [-o OUT.h5] [--png DIR] [--section NAME] [--order N]
//              [--detrend mean|linear] [--padding F] [--min-frequency F]
//
// A thin front end: each subcommand (run_command, lors_command, score_command,
// accuracy_command, count_rates_command, analyse_command) reads its options and calls
// peptkit::sim, peptkit::sim_analysis, peptkit::forward and peptkit::studies; peptkit::app runs it
// and gives the exit codes (exit_codes.hpp). See docs/scanner-model.md and docs/formats.md.
#include <CLI/CLI.hpp>
#include <string>

#include "accuracy_command.hpp"
#include "analyse_command.hpp"
#include "count_rates_command.hpp"
#include "lors_command.hpp"
#include "mesh_command.hpp"
#include "peptkit/app/run_program.hpp"
#include "peptkit/core/version.hpp"
#include "run_command.hpp"
#include "score_command.hpp"
#include "validate_command.hpp"

// Cairo's text (figures of `accuracy --png`) loads fontconfig's configuration once for the
// life of the process, which LeakSanitizer reports as a leak: suppressed (read only under LSan).
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libfontconfig.so\n";
}

int main(int argc, char** argv) {
    using namespace peptkit::sim_tracer;
    CLI::App app{
        "sim-tracer: simulated tracers and their synthetic PEPT recordings.\n"
        "`sim-tracer lors` turns a tracer track into the LOR file a scanner (the ADAC Forte by "
        "default) would record, with the truth beside it; see docs/scanner-model.md.",
        "sim-tracer"};
    app.set_version_flag("--version",
                         std::string("sim-tracer (peptkit) ") + peptkit::core::version_string);
    app.require_subcommand(1);

    LorsCommand lc;
    const CLI::App* lors = add_lors_command(app, lc);
    ScoreCommand sc;
    const CLI::App* score = add_score_command(app, sc);
    AccuracyCommand ac;
    const CLI::App* accuracy = add_accuracy_command(app, ac);
    CountRatesCommand cc;
    const CLI::App* count_rates = add_count_rates_command(app, cc);
    ValidateCommand vc;
    const CLI::App* validate = add_validate_command(app, vc);
    MeshCommand mc;
    const CLI::App* mesh = add_mesh_command(app, mc);
    RunCommand rc;
    const CLI::App* run = add_run_command(app, rc);
    AnalyseCommand anc;
    const CLI::App* analyse = add_analyse_command(app, anc);

    return peptkit::app::run_program(app, argc, argv, [&] {
        if (*lors) return run_lors(lc);
        if (*score) return run_score(sc);
        if (*accuracy) return run_accuracy(ac);
        if (*count_rates) return run_count_rates(cc);
        if (*validate) return run_validate(vc);
        if (*run) return run_run(rc);
        if (*mesh) return run_mesh(mc);
        if (*analyse) return run_analyse(anc);
    });
}
