// The per-LOR scratch of the Birmingham method for one sample (BirminghamLocator in
// birmingham.cpp) as a structure of arrays: columns of doubles named by Col in one allocation,
// columns of indices named by Idx in another, reused from sample to sample (they only grow).
// Private to peptkit_locate; BirminghamWorkspace owns one.
//
// Two kinds of row (see Col): by LOR, row i is the sample's LOR i (0 <= i < n), set once per
// sample; by position in the working set W, row j < m (m <= n) is the j-th LOR of W (W lists
// LORs in index order). W's points and directions are copies, so that the per-pass kernels
// read m contiguous rows. The two flag columns trade roles (in use, next pass) in swap_flags(),
// which swaps two pointers. Idx::picked holds the positions a selection picks: those beyond the
// threshold when adding back, those dropped when dropping.
//
// narrow() compacts W in place; restore() brings every LOR back into it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "peptkit/core/lor_block.hpp"

namespace peptkit::locate {

class BirminghamColumns {
  public:
    enum class Col : std::size_t {
        // By position in W (row j < m):
        ax,  // the LOR's first point (mm)
        ay,
        az,
        ux,  // its unit direction
        uy,
        uz,
        d2,       // its squared distance from the pass's point (mm^2)
        flags_a,  // flags in use or in the next pass (1.0 or 0.0): use(), next()
        flags_b,
        // By LOR (row i < n):
        mxx,  // the projector across the line, P_i = I - u_i u_i^T (symmetric: six terms)
        myy,
        mzz,
        mxy,
        mxz,
        myz,
        bx,  // P_i a_i (mm)
        by,
        bz,
        dir_x,  // the unit direction u_i, to refill W from
        dir_y,
        dir_z,
        // Scratch:
        values,  // distances being selected among
        count
    };
    // Columns of indices.
    enum class Idx : std::size_t {
        lor,     // by position in W: the LOR's index i in the sample
        picked,  // scratch: positions in W picked by a selection
        count
    };

    // What the distance kernel reads: W's points and directions.
    struct Lines {
        const double *ax, *ay, *az, *ux, *uy, *uz;
    };

    BirminghamColumns() = default;
    // Not copied or moved: the column starts point into its own storage.
    BirminghamColumns(const BirminghamColumns&) = delete;
    BirminghamColumns& operator=(const BirminghamColumns&) = delete;

    // Room for n LORs in every column (contents undefined); flags_a is the column in use.
    void resize(std::size_t n) {
        const std::size_t rows = (n + row_align - 1) / row_align * row_align;
        if (doubles_.size() < rows * double_columns) doubles_.resize(rows * double_columns);
        if (indices_.size() < rows * index_columns) indices_.resize(rows * index_columns);
        for (std::size_t k = 0; k < double_columns; ++k)
            doubles_at_[k] = doubles_.data() + k * rows;
        for (std::size_t k = 0; k < index_columns; ++k) indices_at_[k] = indices_.data() + k * rows;
        use_ = (*this)[Col::flags_a];
        next_ = (*this)[Col::flags_b];
        const auto& c = *this;
        lines_ = {c[Col::ax], c[Col::ay], c[Col::az], c[Col::ux], c[Col::uy], c[Col::uz]};
    }

    double* operator[](Col c) { return doubles_at_[static_cast<std::size_t>(c)]; }
    const double* operator[](Col c) const { return doubles_at_[static_cast<std::size_t>(c)]; }
    std::size_t* operator[](Idx c) { return indices_at_[static_cast<std::size_t>(c)]; }
    const std::size_t* operator[](Idx c) const { return indices_at_[static_cast<std::size_t>(c)]; }

    double* use() { return use_; }
    const double* use() const { return use_; }
    double* next() { return next_; }
    void swap_flags() { std::swap(use_, next_); }

    const Lines& lines() const { return lines_; }

    // Keeps in W, of its first m rows, those with d2 <= keep_r2: their point, direction, flag
    // in use and index move down, in order. Returns how many are kept.
    std::size_t narrow(std::size_t m, double keep_r2) {
        auto& c = *this;
        double *ax = c[Col::ax], *ay = c[Col::ay], *az = c[Col::az];
        double *ux = c[Col::ux], *uy = c[Col::uy], *uz = c[Col::uz];
        double* use = c.use();
        std::size_t* lor = c[Idx::lor];
        const double* d2 = c[Col::d2];
        std::size_t j = 0;
        for (std::size_t i = 0; i < m; ++i) {
            ax[j] = ax[i], ay[j] = ay[i], az[j] = az[i];
            ux[j] = ux[i], uy[j] = uy[i], uz[j] = uz[i];
            use[j] = use[i];
            lor[j] = lor[i];
            j += d2[i] <= keep_r2 ? 1 : 0;
        }
        return j;
    }

    // Refills W with every LOR of the sample s, in index order; each keeps the flag in use it
    // had in W's first m rows, and those that were outside W are not in use.
    void restore(const core::LorView& s, std::size_t m) {
        auto& c = *this;
        const std::size_t n = s.size;
        double* to = c.next();
        const double* from = c.use();
        std::size_t* lor = c[Idx::lor];
        std::fill(to, to + n, 0.0);
        for (std::size_t i = 0; i < m; ++i) to[lor[i]] = from[i];
        c.swap_flags();
        double *ax = c[Col::ax], *ay = c[Col::ay], *az = c[Col::az];
        double *ux = c[Col::ux], *uy = c[Col::uy], *uz = c[Col::uz];
        const double *dx = c[Col::dir_x], *dy = c[Col::dir_y], *dz = c[Col::dir_z];
        for (std::size_t i = 0; i < n; ++i) {
            ax[i] = s.x1[i], ay[i] = s.y1[i], az[i] = s.z1[i];
            ux[i] = dx[i], uy[i] = dy[i], uz[i] = dz[i];
            lor[i] = i;
        }
    }

  private:
    static constexpr std::size_t double_columns = static_cast<std::size_t>(Col::count);
    static constexpr std::size_t index_columns = static_cast<std::size_t>(Idx::count);
    // Rows per column are rounded up to a multiple of this (a 64-byte cache line of doubles),
    // so that every column starts alike relative to a cache line.
    static constexpr std::size_t row_align = 8;

    std::vector<double> doubles_;
    std::vector<std::size_t> indices_;
    // Where each column starts, and which flag column is which (set by resize()).
    std::array<double*, double_columns> doubles_at_{};
    std::array<std::size_t*, index_columns> indices_at_{};
    double* use_ = nullptr;
    double* next_ = nullptr;
    Lines lines_{};
};

}  // namespace peptkit::locate
