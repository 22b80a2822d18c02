// The regular grid of pept-fields: cells of equal size (mm) covering an axis-aligned box.
//
// Cell (i, j, k) spans origin + (i, j, k) * spacing to origin + (i + 1, j + 1, k + 1) * spacing.
// Arrays over the grid are flat, C order, as HDF5 stores an (nx, ny, nz) dataset:
// index(i, j, k) = (i * ny + j) * nz + k. A vector field of 3 components stores component c of
// cell n at 3 * n + c.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string>

namespace peptkit::fields {

// An axis-aligned box, mm: lo[a] < hi[a] on every axis a.
struct Bounds {
    std::array<double, 3> lo{};
    std::array<double, 3> hi{};
};

// "x0:x1,y0:y1,z0:z1" (mm). Throws ParameterError naming `what` (a program names its option
// there) for a malformed text, a value that is not finite, or an inverted or empty range.
Bounds parse_bounds(const std::string& text, const std::string& what = "bounds");

// The box holding every point, grown by `margin` (mm) on each side.
class Extent {
  public:
    void add(double x, double y, double z, double margin = 0.0) {
        const double p[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
            lo_[a] = std::min(lo_[a], p[a] - margin);
            hi_[a] = std::max(hi_[a], p[a] + margin);
        }
        any_ = true;
    }
    // The box, each axis at least one cell wide (a flat or single-point extent is centred in it).
    // Throws InputError naming `what` when no point was added.
    Bounds bounds(double cell, const std::string& what) const;

  private:
    double lo_[3] = {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    double hi_[3] = {-std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};
    bool any_ = false;
};

struct Grid {
    std::array<double, 3> origin{};      // mm, the corner of cell (0, 0, 0)
    std::array<double, 3> spacing{};     // mm, > 0
    std::array<std::size_t, 3> shape{};  // cells along x, y, z, >= 1

    std::size_t cells() const { return shape[0] * shape[1] * shape[2]; }
    std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
        return (i * shape[1] + j) * shape[2] + k;
    }
    double cell_volume() const { return spacing[0] * spacing[1] * spacing[2]; }
    // The centre of cell i along axis a (mm).
    double centre(int a, std::size_t i) const {
        return origin[a] + (static_cast<double>(i) + 0.5) * spacing[a];
    }
    // The box the grid covers.
    Bounds bounds() const;
    bool operator==(const Grid&) const = default;
};

// Cells of `cell` mm on every axis covering `bounds`: the cell count per axis is rounded up and
// the box grown symmetrically to whole cells. Throws ParameterError for cell <= 0 (or not
// finite), inverted bounds, or more than `max_cells` cells (the message gives the count and the
// memory it would take).
Grid make_grid(const Bounds& bounds, double cell, std::size_t max_cells = std::size_t{1} << 27);

}  // namespace peptkit::fields
