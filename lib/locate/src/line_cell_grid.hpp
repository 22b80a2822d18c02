// A uniform grid of cubic cells over a box, listing the lines that pass near each cell: the
// spatial index of the cutpoint search (cutpoints.cpp).
//
// Cells have side h; the cell of a point p has index floor((p - lo) * (1 / h)) on each axis
// (lo: the box's lower corner), and every point of the box lies in exactly one cell.
//
// Line i (P + s U, line_pair_cutpoint.hpp) is entered in every cell that its tube of radius
// `reach` may meet. The tube is covered by the union of the cubes of half-side `reach` centred on
// the line, which is walked layer by layer along the line's dominant axis k (the largest
// |U_k|): with g_a = U_a / U_k the line's coordinate a at height z is
// X_a(z) = P_a + (z - P_k) g_a, so in a layer [z_lo, z_hi] of cells on axis k the cubes reach,
// on each other axis a, from min(X_a(z_lo - reach), X_a(z_hi + reach)) - reach to the max of the
// same plus reach: a rectangle of cells per layer, each cell once (the cell-index intervals
// change only where X_a +- reach crosses a cell plane). The bounds go through the same monotone
// formula as the points, so a point of the box within `reach` of a line lies in a cell that
// lists the line, rounding included. Two lines with a cutpoint m (within max_distance / 2 of
// both) are therefore both listed in m's cell when reach >= max_distance / 2.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "line_pair_cutpoint.hpp"
#include "peptkit/locate/cutpoints.hpp"

namespace peptkit::locate {

class LineCellGrid {
  public:
    // Lays cells of side `side` over `box` (finite, min < max) and counts, for each, the lines
    // `used` (increasing indices; P and U finite, U != 0) with tubes of radius `reach` that
    // meet it. Returns the pairs of lines listed together, summed over the cells.
    double count(const LineColumns& lines, std::span<const std::uint32_t> used,
                 const CutoffBox& box, double reach, double side);
    // Then lists the lines of each cell.
    void fill(const LineColumns& lines, std::span<const std::uint32_t> used);

    std::size_t cells() const { return start_.size() - 1; }
    // The lines of cell c, in increasing index.
    std::span<const std::uint32_t> lines_in(std::size_t c) const {
        return {lines_.data() + start_[c], lines_.data() + start_[c + 1]};
    }
    // The cell of the point (x, y, z) of the box.
    std::size_t cell_of(double x, double y, double z) const {
        return (index(x, 0) * n_[1] + index(y, 1)) * n_[2] + index(z, 2);
    }

    // Cells along each axis for side `side`.
    static std::array<std::size_t, 3> counts(const CutoffBox& box, double side);

  private:
    // floor((v - lo_a) / side) within [0, n_a - 1] (points of the box are within already).
    std::size_t index(double v, int a) const {
        const double f = std::floor((v - lo_[a]) * inv_side_);
        if (!(f > 0.0)) return 0;
        const auto top = static_cast<double>(n_[a] - 1);
        return f < top ? static_cast<std::size_t>(f) : n_[a] - 1;
    }
    // Calls visit(cell) for each cell line i is entered in.
    template <class Visit>
    void walk(const LineColumns& lines, std::size_t i, Visit&& visit) const;

    std::array<double, 3> lo_{}, hi_{};
    double side_ = 1.0, inv_side_ = 1.0, reach_ = 0.0;
    std::array<std::size_t, 3> n_{1, 1, 1};
    // Cell c lists the lines lines_[start_[c], start_[c + 1]).
    std::vector<std::size_t> start_{0};
    std::vector<std::uint32_t> lines_;
};

}  // namespace peptkit::locate
