#include "peptkit/locate/cutpoints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "line_cell_grid.hpp"
#include "line_pair_cutpoint.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::locate {

void CutpointOptions::validate() const {
    if (!(std::isfinite(max_distance) && max_distance > 0.0)) {
        throw core::ParameterError("cutpoints: max_distance must be finite and > 0 mm (got " +
                                   core::format_g(max_distance) + ")");
    }
    if (cutoffs) {
        static const char* const axes[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            if (!(cutoffs->min[a] < cutoffs->max[a])) {
                const std::string name = axes[a];
                throw core::ParameterError(
                    "cutpoints: the cutoff box needs " + name + "_min < " + name + "_max (got " +
                    name + "_min = " + core::format_g(cutoffs->min[a]) + ", " + name +
                    "_max = " + core::format_g(cutoffs->max[a]) + ")");
            }
        }
    }
}

void CutpointBlock::clear() {
    for (auto* c : {&t, &x, &y, &z}) c->clear();
    first.clear();
    second.clear();
}

CutoffBox lor_extent(const core::LorView& sample) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    CutoffBox box{{inf, inf, inf}, {-inf, -inf, -inf}};
    const std::array<std::array<const double*, 2>, 3> ends{
        {{sample.x1, sample.x2}, {sample.y1, sample.y2}, {sample.z1, sample.z2}}};
    for (int a = 0; a < 3; ++a) {
        for (const double* column : ends[a]) {
            for (std::size_t i = 0; i < sample.size; ++i) {
                const double v = column[i];
                if (v < box.min[a]) box.min[a] = v;
                if (v > box.max[a]) box.max[a] = v;
            }
        }
    }
    return box;
}

namespace {

// The automatic search: pair by pair below grid_from LORs. From there it lays the grid and
// counts the pairs of lines listed together in a cell (summed over the cells); it keeps the grid
// when cell_pair_cost times that is below the sample's n (n - 1) / 2 pairs, and tests the pairs
// one by one otherwise. LORs through a tracer meet each other near it in many cells, so
// samples dominated by tracers (PEPT data) stay with the plain loop; samples where lines are
// spread out (random coincidences, moving tracers, large samples) take the grid. Measured with
// bench_cutpoints: below 4000 LORs the plain loop (vectorised) was faster on every data set,
// and from there the grid paid when its pair count was below about a third of the plain
// loop's.
constexpr std::size_t grid_from = 4000;
constexpr double cell_pair_cost = 3.0;
// Cell side = cell_scale * sqrt(box volume / total length of the lines in the box), the side at
// which a cell meets about cell_scale^2 lines; at least 2 reach, and at most cells_per_line
// cells per line (plus cells_min).
constexpr double cell_scale = 4.0;
constexpr double cells_per_line = 64.0;
constexpr double cells_min = 4096.0;
// Cells of at most this many lines are tested pair by pair directly, larger ones through
// close_lines (whose set-up costs more than a few pairs).
constexpr std::size_t small_cell = 16;
// The tube radius is widened by this share of max_distance / 2 and of the largest coordinate,
// far above the rounding of the cutpoint and of the cell bounds.
constexpr double margin = 1e-9;
// Beyond this coordinate (mm) the pairs are tested one by one (the grid's bounds stay finite).
constexpr double max_scale = 1e150;

struct Found {
    double t, x, y, z;
    std::uint32_t i, j;
};

// By time, NaN last; ties by (i, j), the order in which the pairs are visited.
bool before(const Found& a, const Found& b) {
    if (a.t < b.t) return true;
    if (b.t < a.t) return false;
    const bool nan_a = std::isnan(a.t), nan_b = std::isnan(b.t);
    if (nan_a != nan_b) return nan_b;
    return a.i != b.i ? a.i < b.i : a.j < b.j;
}

bool finite(const CutoffBox& box) {
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(box.min[a]) || !std::isfinite(box.max[a])) return false;
    }
    return true;
}

// The length of line i (P + s U) inside the box (0 if it misses it).
double length_inside(const LineColumns& lines, std::size_t i, const CutoffBox& box) {
    const std::array<double, 3> p{lines.px[i], lines.py[i], lines.pz[i]};
    const std::array<double, 3> u{lines.ux[i], lines.uy[i], lines.uz[i]};
    double s_lo = -std::numeric_limits<double>::infinity(), s_hi = -s_lo;
    for (int a = 0; a < 3; ++a) {
        if (u[a] == 0.0) {
            if (!(p[a] > box.min[a] && p[a] < box.max[a])) return 0.0;
            continue;
        }
        double s1 = (box.min[a] - p[a]) / u[a], s2 = (box.max[a] - p[a]) / u[a];
        if (s2 < s1) std::swap(s1, s2);
        s_lo = std::max(s_lo, s1);
        s_hi = std::min(s_hi, s2);
    }
    if (!(s_lo < s_hi)) return 0.0;
    return (s_hi - s_lo) * std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

}  // namespace

struct CutpointWorkspace::Scratch {
    LineColumns lines;
    std::vector<std::uint32_t> used;  // the lines the grid holds
    LineCellGrid grid;
    LineColumns local;                // a cell's lines side by side
    std::vector<std::uint8_t> flags;  // close_lines' answers
    std::vector<Found> found;

    const std::atomic<bool>* stop = nullptr;

    void search_pairs(double max_distance2, const CutoffBox& box);
    bool search_grid(double max_distance, const CutoffBox& box, bool forced);
    // Every 64th call of a loop's row (or cell) `i`, the stop flag.
    void poll(std::size_t i) const {
        if ((i & 63) == 0 && stop != nullptr && stop->load(std::memory_order_relaxed)) {
            throw core::Interrupted();
        }
    }
};

void CutpointWorkspace::Scratch::search_pairs(double max_distance2, const CutoffBox& box) {
    const std::size_t n = lines.size();
    flags.resize(n);
    PairCutpoint cut;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        poll(i);
        if (close_lines(lines.line(i), lines, i + 1, n, max_distance2, flags.data()) == 0) {
            continue;
        }
        for (std::size_t j = i + 1; j < n; ++j) {
            if (flags[j - i - 1] && line_pair_cutpoint(lines, i, j, max_distance2, box, cut)) {
                found.push_back({cut.t, cut.x, cut.y, cut.z, static_cast<std::uint32_t>(i),
                                 static_cast<std::uint32_t>(j)});
            }
        }
    }
}

// Lines with a coordinate or direction that is not finite give no cutpoint (A or C is then
// not finite, so the distance test fails), nor do lines of zero length (D = 0): the grid
// leaves them out. Returns false, having found nothing, when the pairs are better tested one by
// one (not `forced`: too many pairs share cells; or coordinates too large for the grid).
bool CutpointWorkspace::Scratch::search_grid(double max_distance, const CutoffBox& box,
                                             bool forced) {
    const std::size_t n = lines.size();
    used.clear();
    double scale = 0.0, length = 0.0;
    for (int a = 0; a < 3; ++a) {
        scale = std::max({scale, std::abs(box.min[a]), std::abs(box.max[a])});
    }
    for (std::size_t i = 0; i < n; ++i) {
        const SampleLine l = lines.line(i);
        const bool finite_line = std::isfinite(l.px) && std::isfinite(l.py) &&
                                 std::isfinite(l.pz) && std::isfinite(l.ux) &&
                                 std::isfinite(l.uy) && std::isfinite(l.uz);
        if (!finite_line || (l.ux == 0.0 && l.uy == 0.0 && l.uz == 0.0)) continue;
        scale = std::max({scale, std::abs(l.px) + std::abs(l.ux), std::abs(l.py) + std::abs(l.uy),
                          std::abs(l.pz) + std::abs(l.uz)});
        used.push_back(static_cast<std::uint32_t>(i));
        length += length_inside(lines, i, box);
    }
    if (used.size() < 2) return true;  // no pair can give a cutpoint
    if (!(scale < max_scale)) return false;

    const double reach = max_distance / 2 * (1 + margin) + margin * scale;
    double extent = 0.0, volume = 1.0;
    for (int a = 0; a < 3; ++a) {
        extent = std::max(extent, box.max[a] - box.min[a]);
        volume *= box.max[a] - box.min[a];
    }
    double side = length > 0.0 ? cell_scale * std::sqrt(volume / length) : extent;
    side = std::max(std::min(side, extent), 2 * reach);
    const double max_cells = cells_per_line * static_cast<double>(used.size()) + cells_min;
    for (;;) {
        const auto c = LineCellGrid::counts(box, side);
        const double cells =
            static_cast<double>(c[0]) * static_cast<double>(c[1]) * static_cast<double>(c[2]);
        if (cells <= max_cells) break;
        side *= std::max(1.01, std::cbrt(cells / max_cells));
    }
    const double cell_pairs = grid.count(lines, used, box, reach, side);
    const auto nd = static_cast<double>(n);
    if (!forced && cell_pairs * cell_pair_cost > nd * (nd - 1) / 2) return false;
    grid.fill(lines, used);

    // The lines of each cell side by side in `local`, screened pair by pair as in
    // search_pairs; a cutpoint is kept in its own cell only.
    const double max_distance2 = max_distance * max_distance;
    PairCutpoint cut;
    for (std::size_t c = 0; c < grid.cells(); ++c) {
        poll(c);
        const auto in = grid.lines_in(c);
        const std::size_t k = in.size();
        if (k < 2) continue;
        if (k <= small_cell) {
            for (std::size_t p = 0; p + 1 < k; ++p) {
                for (std::size_t q = p + 1; q < k; ++q) {
                    if (line_pair_cutpoint(lines, in[p], in[q], max_distance2, box, cut) &&
                        grid.cell_of(cut.x, cut.y, cut.z) == c) {
                        found.push_back({cut.t, cut.x, cut.y, cut.z, in[p], in[q]});
                    }
                }
            }
            continue;
        }
        for (auto* col : {&local.px, &local.py, &local.pz, &local.ux, &local.uy, &local.uz}) {
            col->resize(k);
        }
        for (std::size_t p = 0; p < k; ++p) {
            const std::uint32_t i = in[p];
            local.px[p] = lines.px[i];
            local.py[p] = lines.py[i];
            local.pz[p] = lines.pz[i];
            local.ux[p] = lines.ux[i];
            local.uy[p] = lines.uy[i];
            local.uz[p] = lines.uz[i];
        }
        flags.resize(k);
        for (std::size_t p = 0; p + 1 < k; ++p) {
            if (close_lines(local.line(p), local, p + 1, k, max_distance2, flags.data()) == 0) {
                continue;
            }
            for (std::size_t q = p + 1; q < k; ++q) {
                if (flags[q - p - 1] &&
                    line_pair_cutpoint(lines, in[p], in[q], max_distance2, box, cut) &&
                    grid.cell_of(cut.x, cut.y, cut.z) == c) {
                    found.push_back({cut.t, cut.x, cut.y, cut.z, in[p], in[q]});
                }
            }
        }
    }
    return true;
}

CutpointWorkspace::CutpointWorkspace() : scratch_(std::make_unique<Scratch>()) {}
CutpointWorkspace::~CutpointWorkspace() = default;
CutpointWorkspace::CutpointWorkspace(CutpointWorkspace&&) noexcept = default;
CutpointWorkspace& CutpointWorkspace::operator=(CutpointWorkspace&&) noexcept = default;

void CutpointWorkspace::find(const core::LorView& sample, const CutpointOptions& options,
                             CutpointBlock& out) {
    options.validate();
    scratch_->stop = options.stop;
    if (sample.size > std::numeric_limits<std::uint32_t>::max()) {
        throw core::ParameterError("cutpoints: a sample holds at most 4294967295 LORs (got " +
                                   std::to_string(sample.size) + ")");
    }
    out.clear();
    if (!scratch_) scratch_ = std::make_unique<Scratch>();
    Scratch& s = *scratch_;
    s.found.clear();
    if (sample.size < 2) return;
    const CutoffBox box = options.cutoffs ? *options.cutoffs : lor_extent(sample);
    // An open box with min >= max on an axis holds no point.
    for (int a = 0; a < 3; ++a) {
        if (!(box.min[a] < box.max[a])) return;
    }
    s.lines.assign(sample);
    const bool grid = options.search == CutpointSearch::grid ||
                      (options.search == CutpointSearch::automatic && sample.size >= grid_from);
    const bool forced = options.search == CutpointSearch::grid;
    if (!(grid && finite(box) && s.search_grid(options.max_distance, box, forced))) {
        s.search_pairs(options.max_distance * options.max_distance, box);
    }
    std::sort(s.found.begin(), s.found.end(), before);

    const std::size_t m = s.found.size();
    for (auto* c : {&out.t, &out.x, &out.y, &out.z}) c->resize(m);
    out.first.resize(m);
    out.second.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
        const Found& f = s.found[k];
        out.t[k] = f.t;
        out.x[k] = f.x;
        out.y[k] = f.y;
        out.z[k] = f.z;
        out.first[k] = f.i;
        out.second[k] = f.j;
    }
}

CutpointBlock find_cutpoints(const core::LorView& sample, const CutpointOptions& options) {
    CutpointBlock out;
    CutpointWorkspace().find(sample, options, out);
    return out;
}

}  // namespace peptkit::locate
