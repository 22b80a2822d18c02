#include "line_cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace peptkit::locate {

std::array<std::size_t, 3> LineCellGrid::counts(const CutoffBox& box, double side) {
    const double inv = 1.0 / side;
    std::array<std::size_t, 3> n{};
    for (int a = 0; a < 3; ++a) {
        n[a] = static_cast<std::size_t>(std::floor((box.max[a] - box.min[a]) * inv)) + 1;
    }
    return n;
}

template <class Visit>
void LineCellGrid::walk(const LineColumns& lines, std::size_t i, Visit&& visit) const {
    const std::array<double, 3> p{lines.px[i], lines.py[i], lines.pz[i]};
    const std::array<double, 3> u{lines.ux[i], lines.uy[i], lines.uz[i]};
    int k = 0;
    if (std::abs(u[1]) > std::abs(u[k])) k = 1;
    if (std::abs(u[2]) > std::abs(u[k])) k = 2;
    const std::array<int, 2> other{(k + 1) % 3, (k + 2) % 3};
    const std::array<double, 2> g{u[other[0]] / u[k], u[other[1]] / u[k]};

    // The heights z (on axis k) where the line is within 2 reach of the box on the other axes,
    // widened by a cell and a reach: a superset of the layers with cells the line is entered
    // in (a point of the box within reach of the line has its nearest line point there).
    double z_min = lo_[k], z_max = hi_[k];
    for (int o = 0; o < 2; ++o) {
        const int a = other[o];
        const double below = lo_[a] - 2 * reach_, above = hi_[a] + 2 * reach_;
        if (g[o] == 0.0) {
            if (!(p[a] >= below && p[a] <= above)) return;
            continue;
        }
        double z1 = p[k] + (below - p[a]) / g[o], z2 = p[k] + (above - p[a]) / g[o];
        if (z2 < z1) std::swap(z1, z2);
        z_min = std::max(z_min, z1);
        z_max = std::min(z_max, z2);
    }
    if (!(z_min <= z_max)) return;
    const double top_k = static_cast<double>(n_[k] - 1);
    const double l_first = std::floor((z_min - side_ - reach_ - lo_[k]) * inv_side_);
    const double l_last = std::floor((z_max + side_ + reach_ - lo_[k]) * inv_side_);
    if (!(l_first <= top_k) || !(l_last >= 0.0)) return;
    const std::size_t first = l_first > 0.0 ? static_cast<std::size_t>(l_first) : 0;
    const std::size_t last = l_last < top_k ? static_cast<std::size_t>(l_last) : n_[k] - 1;

    const std::array<std::size_t, 3> stride{n_[1] * n_[2], n_[2], 1};
    std::array<std::size_t, 3> from{}, to{};
    for (std::size_t layer = first; layer <= last; ++layer) {
        const double z_lo = lo_[k] + static_cast<double>(layer) * side_ - reach_;
        const double z_hi = lo_[k] + static_cast<double>(layer + 1) * side_ + reach_;
        bool empty = false;
        for (int o = 0; o < 2; ++o) {
            const int a = other[o];
            double v1 = p[a] + (z_lo - p[k]) * g[o], v2 = p[a] + (z_hi - p[k]) * g[o];
            if (v2 < v1) std::swap(v1, v2);
            const double top = static_cast<double>(n_[a] - 1);
            const double f0 = std::floor((v1 - reach_ - lo_[a]) * inv_side_);
            const double f1 = std::floor((v2 + reach_ - lo_[a]) * inv_side_);
            if (!(f0 <= top) || !(f1 >= 0.0)) {
                empty = true;
                break;
            }
            from[a] = f0 > 0.0 ? static_cast<std::size_t>(f0) : 0;
            to[a] = f1 < top ? static_cast<std::size_t>(f1) : n_[a] - 1;
        }
        if (empty) continue;
        from[k] = to[k] = layer;
        for (std::size_t ix = from[0]; ix <= to[0]; ++ix) {
            for (std::size_t iy = from[1]; iy <= to[1]; ++iy) {
                const std::size_t row = ix * stride[0] + iy * stride[1];
                for (std::size_t iz = from[2]; iz <= to[2]; ++iz) visit(row + iz);
            }
        }
    }
}

double LineCellGrid::count(const LineColumns& lines, std::span<const std::uint32_t> used,
                           const CutoffBox& box, double reach, double side) {
    lo_ = box.min;
    hi_ = box.max;
    side_ = side;
    inv_side_ = 1.0 / side;
    reach_ = reach;
    n_ = counts(box, side);
    const std::size_t total = n_[0] * n_[1] * n_[2];
    // The lines of cell c counted in start_[c + 1].
    start_.assign(total + 1, 0);
    for (std::uint32_t i : used) walk(lines, i, [&](std::size_t c) { ++start_[c + 1]; });
    double pairs = 0.0;
    for (std::size_t c = 1; c <= total; ++c) {
        const auto k = static_cast<double>(start_[c]);
        pairs += k * (k - 1) / 2;
    }
    return pairs;
}

void LineCellGrid::fill(const LineColumns& lines, std::span<const std::uint32_t> used) {
    // Sum the counts up to the start of each cell, fill (moving each start to the cell's end),
    // and shift back.
    const std::size_t total = start_.size() - 1;
    for (std::size_t c = 1; c <= total; ++c) start_[c] += start_[c - 1];
    lines_.resize(start_[total]);
    for (std::uint32_t i : used) walk(lines, i, [&](std::size_t c) { lines_[start_[c]++] = i; });
    for (std::size_t c = total; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
}

}  // namespace peptkit::locate
