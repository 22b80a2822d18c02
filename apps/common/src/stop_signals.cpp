#include "peptkit/app/stop_signals.hpp"

#include <time.h>

#include <csignal>
#include <iterator>
#include <stdexcept>

#include "peptkit/core/interrupt.hpp"

namespace peptkit::app {

namespace {

// Written from the signal handler: lock-free atomics only.
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
bool g_installed = false;

constexpr int handled_signals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[std::size(handled_signals)];

// When the first signal came (CLOCK_MONOTONIC, ns). A signal that follows it within echo_ns is
// the same request delivered twice: GNU timeout signals the process and then its process group,
// a shell's kill may reach the group too. Taken as the user's second signal it skipped the
// checkpoint and left a .part file.
std::atomic<long long> g_first_ns{0};
static_assert(std::atomic<long long>::is_always_lock_free);
constexpr long long echo_ns = 1'000'000'000;

long long now_ns() {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
    return static_cast<long long>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// The handler: C linkage, as sigaction expects, and internal, as everything of this file's.
extern "C" {
static void on_stop_signal(int sig);
}

void on_stop_signal(int sig) {
    int none = 0;
    if (g_signal.compare_exchange_strong(none, sig)) {
        g_first_ns.store(now_ns());
        g_stop.store(true);
        return;
    }
    if (now_ns() - g_first_ns.load() < echo_ns) return;  // the first one's echo
    // A second signal: the default action now (async-signal-safe calls only).
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

StopSignals::StopSignals() {
    if (g_installed) throw std::logic_error("StopSignals: only one at a time");
    g_signal.store(0);
    g_stop.store(false);
    struct sigaction action = {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // reads in progress go on; the flag is polled between chunks
    for (std::size_t i = 0; i < std::size(handled_signals); ++i) {
        sigaction(handled_signals[i], &action, &g_previous[i]);
    }
    g_installed = true;
}

StopSignals::~StopSignals() {
    for (std::size_t i = 0; i < std::size(handled_signals); ++i) {
        sigaction(handled_signals[i], &g_previous[i], nullptr);
    }
    g_installed = false;
}

const std::atomic<bool>* StopSignals::flag() const {
    return &g_stop;
}

void StopSignals::throw_if_stopped() const {
    if (g_stop.load()) throw core::Interrupted();
}

int StopSignals::received() {
    return g_signal.load();
}

std::string signal_name(int sig) {
    switch (sig) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        case SIGHUP:
            return "SIGHUP";
        case SIGQUIT:
            return "SIGQUIT";
        case SIGKILL:
            return "SIGKILL";
        default:
            return "signal " + std::to_string(sig);
    }
}

}  // namespace peptkit::app
