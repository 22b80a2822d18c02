#include "peptkit/app/run_program.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "peptkit/app/exit_codes.hpp"
#include "peptkit/app/stop_signals.hpp"
#include "peptkit/app/terminal_text.hpp"
#include "peptkit/core/interrupt.hpp"

namespace peptkit::app {

std::string program_label(const CLI::App& app) {
    std::string label = app.get_name();
    const CLI::App* at = &app;
    while (!at->get_subcommands().empty()) {
        at = at->get_subcommands().front();
        label += " " + at->get_name();
    }
    return label;
}

namespace {

// Edits between two names (Levenshtein), for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The first `--name` on the command line that no option of its (sub)command or of the commands
// above it knows, with the closest known name: CLI11 checks the values of the positional
// arguments first, so `--sampel-size 100` was reported as "INPUT: File does not exist: 100".
std::string unknown_flag(CLI::App& app, int argc, const char* const* argv, std::string& label) {
    CLI::App* at = &app;
    label = app.get_name();
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        CLI::App* sub = nullptr;
        for (CLI::App* c : at->get_subcommands([](CLI::App*) { return true; })) {
            if (!c->get_name().empty() && c->check_name(arg)) sub = c;
        }
        if (sub != nullptr) {
            at = sub;
            label += " " + sub->get_name();
            continue;
        }
        if (arg.size() < 3 || arg.rfind("--", 0) != 0) continue;
        const std::string name = arg.substr(0, arg.find('='));
        bool known = false;
        for (CLI::App* a = at; a != nullptr && !known; a = a->get_parent()) {
            known = a->get_option_no_throw(name) != nullptr;
        }
        if (known) continue;
        std::string best;
        std::size_t best_distance = 4;  // at most 3 edits away
        for (CLI::App* a = at; a != nullptr; a = a->get_parent()) {
            for (const CLI::Option* o : a->get_options()) {
                for (const std::string& l : o->get_lnames()) {
                    const std::size_t d = edit_distance(name, "--" + l);
                    if (d < best_distance) {
                        best_distance = d;
                        best = "--" + l;
                    }
                }
            }
        }
        // Worded as CLI11 words an unexpected argument once it gets to it.
        return "The following argument was not expected: " + name +
               (best.empty() ? "" : " (did you mean " + best + "?)");
    }
    return {};
}

}  // namespace

int run_program(CLI::App& app, int argc, const char* const* argv,
                const std::function<void()>& body) {
    try {
        std::string label;
        if (const std::string unknown = unknown_flag(app, argc, argv, label); !unknown.empty()) {
            std::fprintf(stderr, "%s: error: %s\nRun '%s --help' for the options.\n", label.c_str(),
                         terminal_text(unknown).c_str(), label.c_str());
            return exit_code::usage;
        }
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version arrive as "errors" whose exit code is success.
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
        const std::string label = program_label(app);
        std::fprintf(stderr, "%s: error: %s\nRun '%s --help' for the options.\n", label.c_str(),
                     terminal_text(e.what()).c_str(), label.c_str());
        return exit_code::usage;
    }
    const std::string label = program_label(app);
    try {
        body();
        return exit_code::success;
    } catch (const core::Interrupted&) {
        const int sig = StopSignals::received();
        if (sig == 0) {
            std::fprintf(stderr, "%s: interrupted; no output written\n", label.c_str());
            return exit_code::signal_base + SIGINT;
        }
        std::fprintf(stderr, "%s: interrupted by %s; no output written\n", label.c_str(),
                     signal_name(sig).c_str());
        return exit_code::signal_base + sig;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: error: %s\n", label.c_str(), terminal_text(e.what()).c_str());
        return exit_code::usage;
    } catch (const std::exception& e) {
        // Messages name files and what they hold: no raw control bytes reach the terminal.
        std::fprintf(stderr, "%s: error: %s\n", label.c_str(), terminal_text(e.what()).c_str());
        return exit_code::error;
    }
}

}  // namespace peptkit::app
