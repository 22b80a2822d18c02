// Cutpoints: the first step of PEPT-ML (Nicusan & Windows-Yule, "Positron emission particle
// tracking using machine learning", Rev. Sci. Instrum. 91 (2020) 013329), as the `pept` library
// defines them (pept.tracking.Cutpoints).
//
// For every pair i < j of LORs in a sample, with line i = P + s U (U = end2 - end1) and line
// j = Q + t R: a = U.U, b = U.R, c = R.R, d = U.(Q - P), e = (Q - P).R, D = b^2 - a c
// (= -|U x R|^2). A pair with D exactly 0 (parallel lines, or a LOR of zero length) is skipped.
// Otherwise s0 = (b e - c d) / D, t0 = (a e - b d) / D give the points of closest approach
// A = P + s0 U and C = Q + t0 R on the infinite lines. The pair gives a cutpoint when
// |A - C|^2 < max_distance^2; the cutpoint is (A + C) / 2, kept only when it lies strictly inside
// the cutoff box (x_min < x < x_max, and so on). Its time is the mean of the two LORs' times.
// Without a box, each sample's own box is used: the extent of its LORs' endpoints on each axis.
//
// Output order: by time, ties in the order the pairs are visited (i, then j), as a stable sort
// gives (pept sorts with an unstable sort, so its order of equal times is unspecified).
//
// The pairs are found through a grid of cells over the box: each LOR is entered in every cell
// its tube of radius max_distance / 2 meets, and a pair is tested only in the cells both
// entered, and kept only in the cell its cutpoint falls in; so a sample of N LORs costs far
// less than N^2 / 2 pair tests when most pairs are far apart. Small samples are tested pair by
// pair, and so are samples whose LORs crowd together (those through a tracer meet near it, in
// many cells): the grid is kept only when its count of pairs sharing a cell says it pays (see
// CutpointSearch). Both give exactly the cutpoints of the definition above (tested against a
// plain double loop), and both screen the pairs with one vectorised loop.
#pragma once

#include <atomic>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "peptkit/core/lor_block.hpp"

namespace peptkit::locate {

// A box [x_min, x_max] x [y_min, y_max] x [z_min, z_max] (mm).
struct CutoffBox {
    std::array<double, 3> min{}, max{};
    // Strictly inside.
    bool contains(double x, double y, double z) const {
        return x > min[0] && x < max[0] && y > min[1] && y < max[1] && z > min[2] && z < max[2];
    }
};

// How the pairs are found; the cutpoints are the same either way.
// - pairs: every pair i < j, in a loop that vectorises;
// - grid: through the cell grid (for a finite box; with an infinite bound, or coordinates beyond
//   1e150 mm, pair by pair);
// - automatic: pair by pair for samples below 4000 LORs; from there the grid is laid and kept
//   when 3 times its pairs sharing a cell are fewer than the sample's pairs, else pair by pair
//   (measured with bench_cutpoints: on PEPT samples, where most LORs pass through a few
//   tracers, the plain loop is the faster one).
enum class CutpointSearch { automatic, pairs, grid };

struct CutpointOptions {
    double max_distance = 0.2;         // mm; pairs of LORs closer than this give a cutpoint
    std::optional<CutoffBox> cutoffs;  // none: each sample's own box
    CutpointSearch search = CutpointSearch::automatic;
    // Polled every few dozen rows of pairs (a sample of 10^5 LORs takes seconds): when set,
    // find() throws Interrupted. Not owned; none: not polled.
    const std::atomic<bool>* stop = nullptr;

    // Throws ParameterError: max_distance finite and > 0; a box with min < max on each axis.
    void validate() const;
};

// Cutpoints in structure-of-arrays form: time (ms), the point (mm), and the indices in the sample
// of the two LORs that gave it (first < second).
struct CutpointBlock {
    std::vector<double> t, x, y, z;
    std::vector<std::uint32_t> first, second;

    std::size_t size() const { return t.size(); }
    void clear();
};

// The box of a sample's LOR endpoints (the default cutoffs). An empty sample gives an empty box
// (min +inf, max -inf), which holds no point.
CutoffBox lor_extent(const core::LorView& sample);

// Scratch memory for one thread, reused from sample to sample. Movable, not copyable.
class CutpointWorkspace {
  public:
    CutpointWorkspace();
    ~CutpointWorkspace();
    CutpointWorkspace(CutpointWorkspace&&) noexcept;
    CutpointWorkspace& operator=(CutpointWorkspace&&) noexcept;

    // Replaces `out` with the cutpoints of `sample`, in the order described above.
    void find(const core::LorView& sample, const CutpointOptions& options, CutpointBlock& out);

  private:
    struct Scratch;
    std::unique_ptr<Scratch> scratch_;
};

// The same with a fresh workspace (tests and small jobs).
CutpointBlock find_cutpoints(const core::LorView& sample, const CutpointOptions& options);

}  // namespace peptkit::locate
