// Stopping long work cleanly on SIGINT (Ctrl-C), SIGTERM and SIGHUP.
//
// While a StopSignals object lives, the first of these signals sets its flag, which the
// libraries poll between pieces of work (locate_stream, simulate_stream): they then throw
// peptkit::core::Interrupted, no output is committed, and run_program exits with 128 + the signal
// number (130 SIGINT, 143 SIGTERM, 129 SIGHUP). A second signal, while the first is being
// honoured, ends the program at once with the signal's default action (for a user who does
// not want to wait), unless it comes within a second of the first: that is the same request
// delivered twice (GNU timeout signals the process and then its process group), and the first
// one's work (a checkpoint) goes on. The destructor restores the handlers found before; the signal
// received stays readable (received()) for the message and the exit code.
//
// Signal handlers are process-wide: one StopSignals at a time (a second one throws
// std::logic_error). Programs that poll no flag install none, and a signal ends them at once.
#pragma once

#include <atomic>
#include <string>

namespace peptkit::app {

class StopSignals {
  public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    // The flag to hand to the libraries.
    const std::atomic<bool>* flag() const;
    // Throws peptkit::core::Interrupted if a signal came: called before committing an output, so
    // that a signal arriving after the last poll still leaves nothing behind.
    void throw_if_stopped() const;
    // The first signal received since the last StopSignals was created (0: none).
    static int received();
};

// "SIGINT", "SIGTERM", "SIGHUP", ...; "signal N" for others.
std::string signal_name(int sig);

}  // namespace peptkit::app
