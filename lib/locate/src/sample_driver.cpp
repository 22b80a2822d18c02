#include "peptkit/locate/sample_driver.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <vector>

#include "peptkit/locate/birmingham.hpp"
#include "peptkit/locate/pept_ml.hpp"

namespace peptkit::locate {

template <SampleStage S>
std::size_t run_samples(const S& stage, const typename S::Input& input, core::LocationBlock& out) {
    const SampleSplit split = stage.split();
    const std::size_t count = sample_count(input.size, split);
    std::vector<typename S::Output> found(count);
    // Chunks small enough to balance the threads (samples cost very different times).
    const auto chunk = static_cast<long>(std::clamp<std::size_t>(
        count / (16 * static_cast<std::size_t>(omp_get_max_threads())), 1, S::max_grain));
    // An exception cannot leave a parallel region: the first one is kept, the samples after it
    // are skipped, and it is thrown again once the region has ended.
    std::atomic<bool> failed{false};
    std::exception_ptr error;
#pragma omp parallel
    {
        typename S::Workspace workspace;
#pragma omp for schedule(dynamic, chunk)
        for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(count); ++k) {
            if (failed.load(std::memory_order_relaxed)) continue;
            const auto i = static_cast<std::size_t>(k);
            try {
                stage.run(workspace, input.sub(i * split.step, split.size), found[i]);
            } catch (...) {
#pragma omp critical(peptkit_sample_driver_error)
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    }
    if (error) std::rethrow_exception(error);
    std::size_t skipped = 0;
    out.reserve(out.size() + count);
    for (const auto& f : found) skipped += stage.append(f, out) == 0 ? 1 : 0;
    return skipped;
}

// The library's stages (a new stage: one line here).
template std::size_t run_samples(const BirminghamStage&, const core::LorView&,
                                 core::LocationBlock&);
template std::size_t run_samples(const PeptMlFirstPass&, const core::LorView&,
                                 core::LocationBlock&);
template std::size_t run_samples(const PeptMlSecondPass&, const LocationWindow&,
                                 core::LocationBlock&);

}  // namespace peptkit::locate
