#include "peptkit/app/threads_option.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "parse_number.hpp"
#include "peptkit/core/error.hpp"

namespace peptkit::app {

namespace {

constexpr int threads_per_core = 64;
constexpr int most_threads = 1024;

}  // namespace

int max_threads(int cores) {
    return std::min(threads_per_core * std::max(cores, 1), most_threads);
}

std::string threads_problem(const std::string& text, int cores) {
    const auto v = parse_number(text);
    if (!v || *v != std::floor(*v)) return "'" + text + "' is not a whole number";
    if (*v < 0) return "must be >= 0 (0: all cores), got " + text;
    const int most = max_threads(cores);
    if (*v > most) {
        return text + " is too many: at most " + std::to_string(most) + " on this machine (" +
               std::to_string(threads_per_core) + " per core, " +
               std::to_string(std::max(cores, 1)) + " cores; never more than " +
               std::to_string(most_threads) +
               "): more cannot run faster and may exhaust the system's threads; 0 uses all "
               "cores";
    }
    return {};
}

CLI::Option* add_threads_option(CLI::App& app, int& threads, const std::string& description) {
    return app.add_option("--threads", threads, description)
        ->transform(CLI::Validator(
            [](std::string& text) {
                text = std::string(trim_blanks(text));
                return threads_problem(text, omp_get_num_procs());
            },
            "", "threads"))
        ->capture_default_str();
}

void use_threads(int threads) {
    const std::string problem = threads_problem(std::to_string(threads), omp_get_num_procs());
    if (!problem.empty()) throw core::ParameterError("--threads: " + problem);
    if (threads > 0) omp_set_num_threads(threads);
}

}  // namespace peptkit::app
