// A stage over samples: what locates one sample of an input, with no state of its own besides its
// options (the `pept` library's `Filter.fit_sample`). The driver (sample_driver.hpp) runs a stage
// over every sample of an input in parallel; the Birmingham method (birmingham.hpp) and the two
// passes of PEPT-ML (pept_ml.hpp) are stages.
//
// A stage S names
// - S::Input: what is cut into samples, a view with a `size` and `sub(first, count)` (LorView;
//   LocationWindow for the locations of PEPT-ML's second pass);
// - S::Workspace: the scratch memory of one thread, made once per thread and reused from sample
//   to sample;
// - S::Output: what one sample gives, filled by `run`;
// - S::max_grain: the most samples a thread takes at once (small when samples cost very
//   different times);
// and has
// - split(): how its input is cut into samples;
// - run(workspace, sample, output): locates one sample into its (fresh) output;
// - append(output, locations): appends a sample's locations to `locations`, returning how many
//   (0: the sample is counted as skipped).
// run may throw (Interrupted, for one); append must not.
#pragma once

#include <concepts>
#include <cstddef>
#include <utility>

#include "peptkit/core/location_block.hpp"

namespace peptkit::locate {

// How an input is cut into samples: sample k covers the items [k step, k step + size), so
// consecutive samples share size - step items.
struct SampleSplit {
    std::size_t size = 0;
    std::size_t step = 0;
};

template <class S>
concept SampleStage = std::default_initializable<typename S::Workspace> &&
    std::default_initializable<typename S::Output> &&
    requires(const S& stage, typename S::Workspace& workspace, const typename S::Input& input,
             typename S::Output& output, core::LocationBlock& locations) {
    { S::max_grain } -> std::convertible_to<std::size_t>;
    { stage.split() } -> std::same_as<SampleSplit>;
    { input.size } -> std::convertible_to<std::size_t>;
    { input.sub(std::size_t{}, std::size_t{}) } -> std::same_as<typename S::Input>;
    stage.run(workspace, input, output);
    { stage.append(std::as_const(output), locations) } -> std::same_as<std::size_t>;
};

}  // namespace peptkit::locate
