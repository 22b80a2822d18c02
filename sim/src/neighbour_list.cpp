// The Verlet list built by cell lists (neighbour_list.hpp): counting sort into cells, rows
// gathered per particle in parallel blocks and concatenated in order, histories merged.
#include "peptkit/sim/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

constexpr std::size_t block_size = 512;  // particles per block of rows built by one thread
// Below this many particles the loops run on one thread: forking costs more than it saves.
constexpr std::size_t parallel_min_particles = 512;
constexpr std::size_t max_index = std::numeric_limits<std::uint32_t>::max();

std::size_t particles_in(std::span<const std::uint32_t> offset) {
    return offset.empty() ? 0 : offset.size() - 1;
}

[[noreturn]] void fail(const std::string& what) {
    throw core::ParameterError("neighbour list: " + what);
}

}  // namespace

NeighbourList::NeighbourList(double skin) : skin_(skin), offset_{0}, rev_offset_{0} {
    if (!(skin > 0.0) || !std::isfinite(skin)) {
        fail("the skin must be a positive distance, got " + core::format_g(skin) + " m");
    }
}

void NeighbourList::build(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius,
                          double period) {
    const auto n = static_cast<std::size_t>(position.cols());
    if (static_cast<std::size_t>(radius.size()) != n) {
        fail(std::to_string(n) + " positions but " + std::to_string(radius.size()) + " radii");
    }
    if (n >= max_index) fail("more than 2^32 - 2 particles");
    if (!(period >= 0.0) || !std::isfinite(period)) {
        fail("the period must be >= 0 (0: not periodic), got " + core::format_g(period) + " m");
    }
    double r_max = 0.0;
    std::array<double, 3> lo{0.0, 0.0, 0.0}, hi{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<Eigen::Index>(i);
        if (!position.col(c).allFinite()) {
            fail("the position of particle " + std::to_string(i) + " is not finite");
        }
        if (!(radius(c) >= 0.0) || !std::isfinite(radius(c))) {
            fail("the radius of particle " + std::to_string(i) + " must be >= 0, got " +
                 core::format_g(radius(c)) + " m");
        }
        r_max = std::max(r_max, radius(c));
        for (int a = 0; a < 3; ++a) {
            const double x = position(a, c);
            lo[a] = i == 0 ? x : std::min(lo[a], x);
            hi[a] = i == 0 ? x : std::max(hi[a], x);
        }
    }

    // The grid: cells no smaller than the largest cut-off (a hair larger, so that rounding in
    // the cell index cannot separate a pair by two cells).
    const double side_min = (2.0 * r_max + skin_) * (1.0 + 1e-9);
    const bool periodic = period > 0.0;
    std::array<double, 3> extent{};
    for (int a = 0; a < 3; ++a) {
        if (a == 2 && periodic) {
            lo[a] = 0.0;
            extent[a] = period;
        } else {
            extent[a] = hi[a] - lo[a];
        }
        const double cells = std::floor(extent[a] / side_min);
        cells_[a] = static_cast<std::int64_t>(std::clamp(cells, 1.0, 1048576.0));
    }
    if (periodic && cells_[2] < 3) cells_[2] = 1;
    // At most a few cells per particle: a sparse cloud gets larger cells, not more memory.
    const auto max_cells = static_cast<std::int64_t>(4 * n + 64);
    while (cells_[0] * cells_[1] * cells_[2] > max_cells) {
        const auto a = static_cast<std::size_t>(std::max_element(cells_.begin(), cells_.end()) -
                                                cells_.begin());
        cells_[a] = std::max<std::int64_t>(1, cells_[a] / 2);
        if (a == 2 && periodic && cells_[2] < 3) cells_[2] = 1;
    }
    for (int a = 0; a < 3; ++a) {
        origin_[a] = lo[a];
        inv_side_[a] = extent[a] > 0.0 ? static_cast<double>(cells_[a]) / extent[a] : 0.0;
    }
    wrap_z_ = periodic && cells_[2] >= 3;
    const auto n_cells = static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]);

    // Counting sort of the particles into cells, stable in i. After the fill,
    // cell c holds sorted_[cell_start_[c] .. cell_start_[c+1]).
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<Eigen::Index>(i);
        std::array<double, 3> x{position(0, c), position(1, c), position(2, c)};
        if (periodic) x[2] -= period * std::floor(x[2] / period);
        std::array<std::int64_t, 3> k{};
        for (int a = 0; a < 3; ++a) {
            const auto v = static_cast<std::int64_t>((x[a] - origin_[a]) * inv_side_[a]);
            k[a] = std::clamp<std::int64_t>(v, 0, cells_[a] - 1);
        }
        cell_of_[i] = static_cast<std::uint32_t>((k[2] * cells_[1] + k[1]) * cells_[0] + k[0]);
    }
    cell_start_.assign(n_cells + 2, 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 2];
    for (std::size_t c = 2; c < n_cells + 2; ++c) cell_start_[c] += cell_start_[c - 1];
    sorted_.resize(n);
    sorted_index_.resize(n);
    rank_.resize(n);
    sorted_cell_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<Eigen::Index>(i);
        const std::uint32_t k = cell_start_[cell_of_[i] + 1]++;
        double z = position(2, c);
        if (periodic) z -= period * std::floor(z / period);  // wrapped: |z_j - z_i| < period
        sorted_[k] = {position(0, c), position(1, c), z, radius(c)};
        sorted_index_[k] = static_cast<std::uint32_t>(i);
        rank_[i] = k;
        sorted_cell_[k] = cell_of_[i];
    }
    cell_start_.resize(n_cells + 1);

    // The old list becomes scratch; the new rows are gathered per block, then concatenated.
    std::swap(old_offset_, offset_);
    std::swap(old_partner_, partner_);
    period_ = period;
    inv_period_ = period > 0.0 ? 1.0 / period : 0.0;
    // Rows are gathered in cell order (blocks of consecutive sorted particles, so that the
    // cells scanned are near each other in memory), each where its block's buffer puts it;
    // then copied into place by i.
    const std::size_t blocks = (n + block_size - 1) / block_size;
    if (block_rows_.size() < blocks) block_rows_.resize(blocks);
    row_begin_.resize(n);
    offset_.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 1) if (blocks > 1)
    for (std::size_t b = 0; b < blocks; ++b) {
        std::vector<std::uint32_t>& rows = block_rows_[b];
        rows.clear();
        const std::size_t end = std::min(n, (b + 1) * block_size);
        for (std::size_t k = b * block_size; k < end; ++k) {
            const std::size_t before = rows.size();
            gather_row(static_cast<std::uint32_t>(k), rows);
            row_begin_[k] = static_cast<std::uint32_t>(before);
            offset_[sorted_index_[k] + 1] = static_cast<std::uint32_t>(rows.size() - before);
        }
    }
    std::size_t total = 0;
    for (std::size_t b = 0; b < blocks; ++b) total += block_rows_[b].size();
    if (total >= max_index) fail("more than 2^32 - 2 pairs");
    for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
    partner_.resize(total);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t k = rank_[i];
        const std::uint32_t* row = block_rows_[k / block_size].data() + row_begin_[k];
        std::copy(row, row + (offset_[i + 1] - offset_[i]), partner_.begin() + offset_[i]);
    }

    match_old_entries(old_offset_, old_partner_);
    build_transposed();
    reference_ = position;
    ++builds_;
}

void NeighbourList::gather_row(std::uint32_t k_self, std::vector<std::uint32_t>& out) const {
    const std::size_t first = out.size();
    const std::int64_t nx = cells_[0], ny = cells_[1], nz = cells_[2];
    const std::uint32_t i = sorted_index_[k_self];
    const auto cell = static_cast<std::int64_t>(sorted_cell_[k_self]);
    const std::int64_t ix = cell % nx, iy = (cell / nx) % ny, iz = cell / (nx * ny);
    const std::int64_t x0 = std::max<std::int64_t>(0, ix - 1);
    const std::int64_t x1 = std::min<std::int64_t>(nx - 1, ix + 1);
    const std::int64_t y0 = std::max<std::int64_t>(0, iy - 1);
    const std::int64_t y1 = std::min<std::int64_t>(ny - 1, iy + 1);
    std::array<std::int64_t, 3> zs{};
    int z_count = 0;
    if (wrap_z_) {
        zs = {(iz + nz - 1) % nz, iz, (iz + 1) % nz};
        z_count = 3;
    } else {
        for (std::int64_t z = std::max<std::int64_t>(0, iz - 1);
             z <= std::min<std::int64_t>(nz - 1, iz + 1); ++z) {
            zs[static_cast<std::size_t>(z_count++)] = z;
        }
    }
    const Sorted* self = &sorted_[k_self];
    const double period = period_;
    // Not periodic: no separation exceeds infinity and no image is taken.
    const double half_period = period > 0.0 ? 0.5 * period : HUGE_VAL;
    const double reach = self->r + skin_;
    // The spans of sorted_ to scan: cells x0..x1 of a row of the grid are consecutive.
    const std::uint32_t* start = cell_start_.data();
    std::array<std::uint32_t, 9> span_begin{}, span_end{};
    std::size_t spans = 0, candidates = 0;
    for (int zc = 0; zc < z_count; ++zc) {
        for (std::int64_t y = y0; y <= y1; ++y) {
            const auto base =
                static_cast<std::size_t>((zs[static_cast<std::size_t>(zc)] * ny + y) * nx);
            span_begin[spans] = start[base + static_cast<std::size_t>(x0)];
            span_end[spans] = start[base + static_cast<std::size_t>(x1) + 1];
            candidates += span_end[spans] - span_begin[spans];
            ++spans;
        }
    }
    // Room for every candidate; partners are written without branches, the row then trimmed.
    out.resize(first + candidates);
    std::uint32_t* row = out.data() + first;
    const Sorted* sorted = sorted_.data();
    const std::uint32_t* index = sorted_index_.data();
    const double x = self->x, y = self->y, z = self->z;
    std::size_t found = 0;
    for (std::size_t s = 0; s < spans; ++s) {
        for (std::uint32_t k = span_begin[s]; k < span_end[s]; ++k) {
            const Sorted& q = sorted[k];
            const double dx = q.x - x, dy = q.y - y;
            double dz = q.z - z;  // both wrapped into [0, period]: one image at most away
            dz -= dz > half_period ? period : 0.0;
            dz += dz < -half_period ? period : 0.0;
            const double cut = reach + q.r;
            const std::uint32_t j = index[k];
            row[found] = j;
            found += static_cast<std::size_t>((j > i) & (dx * dx + dy * dy + dz * dz < cut * cut));
        }
    }
    out.resize(first + found);
    std::sort(row, row + found);
}

void NeighbourList::match_old_entries(std::span<const std::uint32_t> old_offset,
                                      std::span<const std::uint32_t> old_partner) {
    carried_from_.resize(partner_.size());
    const std::size_t n = particles_in(offset_);
    const std::size_t n_old = particles_in(old_offset);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t a = i < n_old ? old_offset[i] : 0;
        const std::uint32_t a_end = i < n_old ? old_offset[i + 1] : 0;
        for (std::uint32_t e = offset_[i]; e < offset_[i + 1]; ++e) {
            const std::uint32_t j = partner_[e];
            while (a < a_end && old_partner[a] < j) ++a;
            carried_from_[e] = a < a_end && old_partner[a] == j ? a++ : no_entry;
        }
    }
}

void NeighbourList::build_transposed() {
    const std::size_t n = particles_in(offset_);
    // Counting sort of the entries by partner, stable in e (the shifted-count fill as above).
    rev_offset_.assign(n + 2, 0);
    for (const std::uint32_t j : partner_) ++rev_offset_[j + 2];
    for (std::size_t j = 2; j < n + 2; ++j) rev_offset_[j] += rev_offset_[j - 1];
    rev_entry_.resize(partner_.size());
    for (std::size_t e = 0; e < partner_.size(); ++e) {
        rev_entry_[rev_offset_[partner_[e] + 1]++] = static_cast<std::uint32_t>(e);
    }
    rev_offset_.resize(n + 1);
}

bool NeighbourList::needs_rebuild(const Eigen::Matrix3Xd& position) const {
    if (builds_ == 0 || position.cols() != reference_.cols()) return true;
    for (Eigen::Index i = 0; i < position.cols(); ++i) {
        if (moved_too_far(i, position.col(i))) return true;
    }
    return false;
}

void NeighbourList::restore(std::vector<std::uint32_t> offset, std::vector<std::uint32_t> partner,
                            Eigen::Matrix3Xd reference, double period, std::uint64_t builds) {
    const auto n = static_cast<std::size_t>(reference.cols());
    if (offset.size() != n + 1) {
        fail("restore: " + std::to_string(offset.size()) + " row offsets for " + std::to_string(n) +
             " particles (expected N + 1)");
    }
    if (offset[0] != 0 || offset[n] != partner.size()) {
        fail("restore: the row offsets must run from 0 to the number of pairs (" +
             std::to_string(partner.size()) + ")");
    }
    if (!(period >= 0.0) || !std::isfinite(period)) {
        fail("restore: the period must be >= 0, got " + core::format_g(period) + " m");
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (offset[i + 1] < offset[i]) {
            fail("restore: the row offsets decrease at particle " + std::to_string(i));
        }
        for (std::uint32_t e = offset[i]; e < offset[i + 1]; ++e) {
            const std::uint32_t j = partner[e];
            const std::uint32_t previous =
                e > offset[i] ? partner[e - 1] : static_cast<std::uint32_t>(i);
            if (j <= previous || j >= n) {
                fail("restore: entry " + std::to_string(e) + " of row " + std::to_string(i) +
                     " has partner " + std::to_string(j) +
                     " (expected increasing partners in (i, N))");
            }
        }
    }
    offset_ = std::move(offset);
    partner_ = std::move(partner);
    carried_from_.assign(partner_.size(), no_entry);
    reference_ = std::move(reference);
    period_ = period;
    inv_period_ = period > 0.0 ? 1.0 / period : 0.0;
    builds_ = builds;
    build_transposed();
}

}  // namespace peptkit::sim
