// Binning tracer paths (tracer_path.hpp) into cell sums (cell_sums.hpp) of tracer time.
//
// Between samples i and i + 1 of a path the tracer is taken to move in a straight line at
// constant speed, so the time dt = t[i+1] - t[i] (ms) of the segment is spread over the cells
// it crosses in proportion to the length crossed (traversal.hpp): cell c receives
// w_c = dt * f_c, f_c its fraction of the segment's length, and the part of dt outside the grid
// goes to weight_outside. Per cell and species:
//   weight       += w_c                           (ms)
//   velocity_sum += w_c * v_seg                   (mm/ms * ms)
//   speed_sum    += w_c * s_seg
//   samples      += 1                             (segments that crossed the cell)
// with the segment's velocity v_seg = (v_i + v_{i+1}) / 2 and speed s_seg = (|v_i| + |v_{i+1}|)
// / 2 when the path has velocities (the velocity fit, or the simulation), and otherwise the
// displacement over the time, v_seg = (p_{i+1} - p_i) / dt, s_seg = |v_seg|. weight_total
// gets every dt. These are the time-averaged fields of single-particle tracking (the residence
// time and mean velocity per cell, by ergodicity those of the whole species: R. D. Wildman,
// J. M. Huntley, J.-P. Hansen, D. J. Parker, D. A. Allen, Phys. Rev. E 62 (2000) 3826), with
// the time between locations apportioned exactly rather than by the cell of each location.
//
// Segments with dt = 0 carry no time and are skipped; a path of one sample has no segment.
//
// Threads (OpenMP): every cell is owned by one thread (contiguous ranges of the flat index,
// chosen so the threads get about as many segments each); a thread walks the segments that
// can reach its range and adds only to its own cells. Each cell therefore receives its terms
// in the order of the paths and segments, exactly as one thread would add them: the sums are
// bit for bit the same for any number of threads, and no per-thread copy of the grid is made.
// The scalars weight_total and weight_outside are summed over fixed blocks of segments, then
// over the blocks in order: also the same for any number of threads.
//
// Pieces (path_piece.hpp): a PathBinner adds the segments of paths given in parts, call after
// call, to the same sums. Parts of one path given in order, each starting at a multiple of the
// block size in its path, give the sums its whole path gives, bit for bit (each cell's terms and
// the blocks' scalars arrive in the same order). The threads' cell ranges are chosen from the
// first parts and kept (they decide only which thread adds to a cell, not the sums).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "peptkit/fields/cell_sums.hpp"
#include "peptkit/fields/grid.hpp"
#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

struct BinOptions {
    int threads = 0;  // OpenMP threads; 0: the OpenMP default
    // Segments per block of the scalar sums (a path's parts start at multiples of it); > 0.
    std::size_t block_segments = 4096;
};

// Segments [begin, end) of a path (segment i joins samples i and i + 1; end <= size() - 1, or 0
// for a path of one sample, whose sample is checked); messages name the path `number` and its
// samples counted from `first_sample`.
struct PathSegments {
    const TracerPath* path = nullptr;
    std::size_t begin = 0, end = 0;
    std::size_t number = 0, first_sample = 0;
};

class PathBinner {
  public:
    // Adds to `sums` (kind tracer_time; ParameterError otherwise), which must outlive it.
    explicit PathBinner(CellSums& sums, const BinOptions& options = {});
    // Adds the parts' segments, throwing ParameterError as bin_paths does (naming the part's
    // path and sample); the sums are then unchanged by this call.
    void add(std::span<const PathSegments> parts);

    // The threads' cell ranges: thread t owns the flat indices [cell[t], cell[t + 1]) (slabs of
    // x between x_lo[t] and x_hi[t] when `slabs`), chosen from `basis` segments.
    struct Partition {
        std::vector<std::size_t> cell;
        std::vector<double> x_lo, x_hi;
        bool slabs = false;
        std::size_t basis = 0;
    };

  private:
    CellSums& sums_;
    BinOptions options_;
    Partition partition_;
};

// Adds the paths to `sums` (kind tracer_time). Throws ParameterError, naming the path and the
// sample, for columns of different lengths, a species the sums do not have, times that are not
// finite or decrease, and positions or velocities that are not finite; `sums` is then unchanged.
void bin_paths(CellSums& sums, const std::vector<TracerPath>& paths,
               const BinOptions& options = {});

// New sums over `grid` for the species named (volume shares as CellSums takes them) holding
// `paths`.
CellSums bin_paths(const Grid& grid, const std::vector<std::string>& species_names,
                   const std::vector<double>& volume_shares, const std::vector<TracerPath>& paths,
                   const BinOptions& options = {});

}  // namespace peptkit::fields
