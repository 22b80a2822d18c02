// Runs a command-line program: parses its options, runs its body, and maps what went wrong to
// the exit codes of exit_codes.hpp with one message on stderr. Every main() is then:
//
//   CLI::App app{"...", "pept-locate"};
//   ... options ...
//   return peptkit::app::run_program(app, argc, argv, [&] { ... call the libraries ... });
//
//   --help, --version             the text on stdout, exit 0
//   CLI11 parse error, UsageError "PROGRAM: error: WHAT" (+ where to find the options), exit 2
//   peptkit::core::Interrupted          "PROGRAM: interrupted by SIGTERM; no output written",
//                                 exit 128 + the signal (stop_signals.hpp; 130 if none came)
//   any other std::exception      "PROGRAM: error: WHAT", exit 1
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace peptkit::app {

// A usage error found after the options were read (a command this build does not have).
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The program's name and the subcommands given ("sim-tracer lors"), for messages.
std::string program_label(const CLI::App& app);

// Parses argv into `app`, then runs `body`; returns the exit code.
int run_program(CLI::App& app, int argc, const char* const* argv,
                const std::function<void()>& body);

}  // namespace peptkit::app
