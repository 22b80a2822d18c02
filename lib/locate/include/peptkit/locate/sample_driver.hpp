// The driver of every stage over samples (sample_stage.hpp): the one count of samples in an input
// and the one parallel loop over them.
//
// run_samples holds the OpenMP region, one workspace per thread, the samples' outputs kept in
// sample order and appended in that order (so the locations do not depend on the number of
// threads), and the count of skipped samples. It is defined in src/sample_driver.cpp for the
// library's stages (a new stage adds its line there).
#pragma once

#include <cstddef>

#include "peptkit/core/location_block.hpp"
#include "peptkit/locate/sample_stage.hpp"

namespace peptkit::locate {

// Complete samples in n items: sample k covers [k step, k step + size).
constexpr std::size_t sample_count(std::size_t n, const SampleSplit& split) {
    return n < split.size ? 0 : (n - split.size) / split.step + 1;
}

// Runs `stage` over every complete sample of `input`, in parallel with OpenMP, and appends the
// samples' locations to `out` in sample order. Returns the number of samples that gave none.
// What a sample's run throws is rethrown here once the parallel region has ended (the samples
// not yet started are then skipped); `out` is then unchanged.
template <SampleStage S>
std::size_t run_samples(const S& stage, const typename S::Input& input, core::LocationBlock& out);

}  // namespace peptkit::locate
