// The Birmingham method for locating a positron-emitting tracer from a sample of LORs.
//
// Parker, Broadbent, Fowles, Hawkesworth & McNeil, "Positron emission particle tracking - a
// technique for studying flow within engineering equipment", Nucl. Instr. Meth. A 326 (1993)
// 592-607. Semantics of the reference implementation in the `pept` library
// (pept.tracking.BirminghamMethod), so identical input gives identical locations to rounding:
//
//   For one sample of N LORs, with nfin = floor(fopt * N):
//   1. p = argmin sum_{i in use} d_i(p)^2, d_i the perpendicular distance from p to LOR i:
//      with u_i the unit direction and a_i a point of LOR i, M = sum (I - u_i u_i^T),
//      b = sum (I - u_i u_i^T) a_i, and p solves M p = b (3x3, symmetric);
//   2. d_i for all N LORs; error = sqrt(mean_{i in use} d_i^2);
//   3. stop when exactly nfin LORs are in use;
//   4. use exactly the LORs with d_i <= 1.5 error; if fewer than nfin, add back the closest
//      others until nfin; if not fewer than before, drop the farthest until it is; go to 1.
//   Output: t = mean time of the LORs in use, p, error.
//
// Our formulation (details in docs/algorithms.md and above BirminghamLocator in birmingham.cpp):
// - every pass uses the k closest LORs, k = the count within the threshold clamped to
//   [nfin, previous - 1], so a pass needs a count, not a sort; the LORs to drop or add back are
//   found in one vectorised scan or by selection, never by the reference's one-line-at-a-time
//   rescans (O(N^2) for small fopt); ties go as in the reference (first index first);
// - a working set: LORs proved (the distance to a line is 1-Lipschitz in the point) too far to
//   be among the closest are left out of later passes, and all are brought back if the bound
//   ever fails;
// - the 3x3 sums are updated by the LORs that changed, and summed afresh before the updates
//   outnumber the LORs in use (so their rounding stays that of a fresh sum);
// - the per-pass loops are small kernels built for SSE2 and AVX2 (GCC, x86-64), chosen at
//   load time.
// The used sets are those of the reference, so the answers agree to rounding (tested against
// a plain transcription of it in tests/unit/locate/test_birmingham.cpp).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "peptkit/core/location_block.hpp"
#include "peptkit/core/lor_block.hpp"
#include "peptkit/locate/sample_stage.hpp"

namespace peptkit::locate {

struct BirminghamOptions {
    std::size_t sample_size = 200;  // LORs per sample
    std::size_t overlap = 0;        // LORs shared by consecutive samples
    double fopt = 0.5;              // fraction of a sample's LORs kept in the end

    // Throws ParameterError: 2 <= sample_size <= 1,000,000 (a sample's scratch memory is about
    // 200 bytes a LOR per thread), 0 < fopt <= 1, overlap < sample_size and at least 2 LORs
    // kept (floor(fopt * sample_size) >= 2).
    void validate() const;
    std::size_t step() const { return sample_size - overlap; }
};

// floor(fopt * n) as the reference computes it.
std::size_t birmingham_nfin(std::size_t n, double fopt);

class BirminghamColumns;  // the per-LOR columns (private: lib/locate/src/)

// Scratch memory for one thread, reused from sample to sample (allocated by the first
// locate, grown as samples grow). Movable, not copyable.
class BirminghamWorkspace {
  public:
    BirminghamWorkspace();
    ~BirminghamWorkspace();
    BirminghamWorkspace(BirminghamWorkspace&&) noexcept;
    BirminghamWorkspace& operator=(BirminghamWorkspace&&) noexcept;

    // Locates one sample. A sample whose kept LORs are all parallel has no unique point, and
    // one whose coordinates are so large that its sums overflow (beyond about 1e150 mm) has no
    // answer: the result then has NaN coordinates (callers drop it). Every finite input ends,
    // in at most as many passes as the sample has LORs.
    core::Location locate(const core::LorView& sample, double fopt);

  private:
    std::unique_ptr<BirminghamColumns> columns_;
};

// Locates one sample with a fresh workspace (convenience for tests and small jobs).
core::Location birmingham_locate(const core::LorView& sample, double fopt);

// The Birmingham method as a stage over samples of LORs (sample_stage.hpp): one location per
// sample, none for a sample without a unique point (NaN coordinates).
struct BirminghamStage {
    using Input = core::LorView;
    using Workspace = BirminghamWorkspace;
    using Output = core::Location;
    static constexpr std::size_t max_grain = 64;

    BirminghamOptions options;

    SampleSplit split() const { return {options.sample_size, options.step()}; }
    void run(Workspace& workspace, const core::LorView& sample, core::Location& found) const {
        found = workspace.locate(sample, options.fopt);
    }
    std::size_t append(const core::Location& found, core::LocationBlock& out) const;
};

// Locates every complete sample of `lors` (sample k covers [k*step, k*step + sample_size)),
// in parallel with OpenMP (run_samples, sample_driver.hpp), and appends the locations in sample
// order. Samples without a unique point are skipped; their number is returned.
std::size_t birmingham_locate_samples(const core::LorView& lors, const BirminghamOptions& options,
                                      core::LocationBlock& out);

// Number of complete samples in n LORs (sample_count, sample_driver.hpp).
std::size_t birmingham_sample_count(std::size_t n, const BirminghamOptions& options);

}  // namespace peptkit::locate
