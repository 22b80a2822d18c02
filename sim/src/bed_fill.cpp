// The filling fraction measured in the settled bed (bed_fill.hpp).
#include "peptkit/sim/bed_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace peptkit::sim {

namespace {

constexpr double core_margin = 1.5;  // R_c in largest diameters
constexpr int grid_per_margin = 32;  // grid cells per R_c

double sphere_volume(double r) {
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// The free surface's height: the median over columns of width `column` along x of each
// column's highest bead top.
double surface_height(const std::vector<Eigen::Index>& beads, const Eigen::Matrix3Xd& x,
                      const Eigen::VectorXd& r, double column) {
    double x_lo = x(0, beads[0]);
    for (const Eigen::Index i : beads) x_lo = std::min(x_lo, x(0, i));
    std::vector<double> top;
    for (const Eigen::Index i : beads) {
        const auto k = static_cast<std::size_t>(std::floor((x(0, i) - x_lo) / column));
        if (k >= top.size()) top.resize(k + 1, -std::numeric_limits<double>::infinity());
        top[k] = std::max(top[k], x(1, i) + r[i]);
    }
    std::erase_if(top, [](double t) { return std::isinf(t); });
    std::sort(top.begin(), top.end());
    const std::size_t n = top.size();
    return n % 2 == 1 ? top[n / 2] : 0.5 * (top[n / 2 - 1] + top[n / 2]);
}

}  // namespace

BedFill measure_bed_fill(const DrumSections& sections, const Eigen::Matrix3Xd& position,
                         const Eigen::VectorXd& radius, const std::vector<int>& section) {
    const std::size_t nc = sections.sections.size();
    BedFill out;
    out.section_fill.assign(nc, std::numeric_limits<double>::quiet_NaN());
    const double d_max = radius.size() > 0 ? 2.0 * radius.maxCoeff() : 0.0;
    const double margin = core_margin * d_max;
    std::vector<std::vector<Eigen::Index>> beads(nc);
    for (Eigen::Index i = 0; i < radius.size(); ++i) {
        const auto j = static_cast<std::size_t>(section[static_cast<std::size_t>(i)]);
        if (j < nc) beads[j].push_back(i);
    }
    std::vector<double> solid(nc, 0.0);
    double core_solid = 0.0;
    for (std::size_t j = 0; j < nc; ++j) {
        for (const Eigen::Index i : beads[j]) solid[j] += sphere_volume(radius[i]);
        if (beads[j].empty()) continue;
        const DrumSection& s = sections.sections[j];
        const double top = surface_height(beads[j], position, radius, d_max) - margin;
        const auto in_core = [&](const Vec2& p) {
            return p.y() <= top && s.side_wall_distance(p) >= margin;
        };
        for (const Eigen::Index i : beads[j]) {
            if (in_core(Vec2(position(0, i), position(1, i)))) {
                core_solid += sphere_volume(radius[i]);
                ++out.core_particles;
            }
        }
        // The core's area on a grid of cell h over the beads' box (the bed lies within it).
        double x_lo = position(0, beads[j][0]), x_hi = x_lo, y_lo = position(1, beads[j][0]);
        for (const Eigen::Index i : beads[j]) {
            x_lo = std::min(x_lo, position(0, i));
            x_hi = std::max(x_hi, position(0, i));
            y_lo = std::min(y_lo, position(1, i));
        }
        if (!(top > y_lo)) continue;
        const double h = margin / grid_per_margin;
        const auto nx = static_cast<std::int64_t>(std::ceil((x_hi - x_lo) / h));
        const auto ny = static_cast<std::int64_t>(std::ceil((top - y_lo) / h));
        std::int64_t cells = 0;
        for (std::int64_t a = 0; a < nx; ++a) {
            for (std::int64_t b = 0; b < ny; ++b) {
                const Vec2 p(x_lo + (static_cast<double>(a) + 0.5) * h,
                             y_lo + (static_cast<double>(b) + 0.5) * h);
                if (in_core(p)) ++cells;
            }
        }
        out.core_volume += static_cast<double>(cells) * h * h * (s.z_max - s.z_min);
    }
    if (!(out.core_volume > 0.0)) return out;
    out.packing = core_solid / out.core_volume;
    for (std::size_t j = 0; j < nc; ++j) {
        out.section_fill[j] = solid[j] / (out.packing * sections.sections[j].volume);
    }
    return out;
}

}  // namespace peptkit::sim
