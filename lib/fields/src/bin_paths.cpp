// Binning tracer paths into cell sums of tracer time: formulas, units and the threading scheme
// are in bin_paths.hpp.
#include "peptkit/fields/bin_paths.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/fields/traversal.hpp"

namespace peptkit::fields {

namespace {

// About this many segment start points choose the threads' cell ranges.
constexpr std::size_t partition_samples = 1 << 16;
constexpr std::size_t no_index = std::numeric_limits<std::size_t>::max();

// Segments [begin, end) of one part; segment i joins samples i and i + 1.
struct Block {
    std::size_t part = 0, begin = 0, end = 0;
};

struct BlockResult {
    double total = 0.0;          // ms of tracer time
    double outside = 0.0;        // ms of it outside the grid
    std::size_t bad = no_index;  // the first sample that fails the checks
    const char* why = nullptr;
};

Point position(const TracerPath& p, std::size_t i) {
    return {p.x[i], p.y[i], p.z[i]};
}

// Checks samples [first, last] of `p`; the time order is checked between neighbours inside it.
void check_samples(const TracerPath& p, std::size_t first, std::size_t last, BlockResult& r) {
    const bool vel = p.has_velocity();
    for (std::size_t i = first; i <= last; ++i) {
        if (!std::isfinite(p.t[i])) {
            r.bad = i, r.why = "a time that is not finite";
        } else if (i > first && p.t[i] < p.t[i - 1]) {
            r.bad = i, r.why = "a time earlier than the one before it";
        } else if (!(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i]))) {
            r.bad = i, r.why = "a position that is not finite";
        } else if (vel &&
                   !(std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]) && std::isfinite(p.vz[i]))) {
            r.bad = i, r.why = "a velocity that is not finite";
        }
        if (r.bad != no_index) return;
    }
}

void check_columns(const CellSums& sums, std::span<const PathSegments> parts) {
    for (const PathSegments& part : parts) {
        const TracerPath& p = *part.path;
        const std::size_t n = p.size();
        const std::string name = "tracer path " + std::to_string(part.number);
        if (p.x.size() != n || p.y.size() != n || p.z.size() != n) {
            throw core::ParameterError(name + ": " + std::to_string(n) + " times but " +
                                       std::to_string(p.x.size()) + ", " +
                                       std::to_string(p.y.size()) + ", " +
                                       std::to_string(p.z.size()) + " x, y, z positions");
        }
        const bool any_v = !p.vx.empty() || !p.vy.empty() || !p.vz.empty();
        if (any_v && !(p.vx.size() == n && p.vy.size() == n && p.vz.size() == n)) {
            throw core::ParameterError(
                name + ": " + std::to_string(n) + " times but " + std::to_string(p.vx.size()) +
                ", " + std::to_string(p.vy.size()) + ", " + std::to_string(p.vz.size()) +
                " vx, vy, vz velocities (none or one per time expected)");
        }
        if (p.species >= sums.species.size()) {
            throw core::ParameterError(name + ": species " + std::to_string(p.species) +
                                       ", but there are only " +
                                       core::counted(sums.species.size(), "species", "species"));
        }
        if (n > 0 && (part.begin > part.end || part.end > n - 1)) {
            throw core::ParameterError(name + ": segments [" + std::to_string(part.begin) + ", " +
                                       std::to_string(part.end) + ") of a path of " +
                                       std::to_string(n) + " samples");
        }
    }
}

// The cells of the threads (PathBinner::Partition): when the grid has enough cells along x these
// are whole slabs of x (i in [i_t, i_{t+1})), and a segment can reach them only if its x range
// meets [x_lo[t], x_hi[t]) (padded against rounding); otherwise any ranges of the flat index. The
// bounds come from the cells of a regular subsample of the segments' start points, so that each
// thread gets about as many.
using Partition = PathBinner::Partition;

Partition partition(const GridTraversal& walk, std::span<const PathSegments> parts,
                    std::size_t segments, int threads) {
    const Grid& g = walk.grid();
    const std::size_t nt = static_cast<std::size_t>(threads);
    Partition part;
    part.basis = segments;
    part.cell.assign(nt + 1, g.cells());
    part.cell[0] = 0;
    if (threads == 1) return part;
    part.slabs = g.shape[0] >= 2 * nt;
    const std::size_t every = std::max<std::size_t>(1, segments / partition_samples);
    std::vector<std::size_t> keys;
    keys.reserve(segments / every + parts.size() + 1);
    for (const PathSegments& ps : parts) {
        const TracerPath& p = *ps.path;
        for (std::size_t i = ps.begin; i < ps.end; i += every) {
            const std::size_t ix = walk.cell_along(0, p.x[i]);
            keys.push_back(
                part.slabs ? ix
                           : g.index(ix, walk.cell_along(1, p.y[i]), walk.cell_along(2, p.z[i])));
        }
    }
    const std::size_t slab = g.shape[1] * g.shape[2];
    std::sort(keys.begin(), keys.end());
    for (std::size_t t = 1; t < nt; ++t) {
        std::size_t key = keys.empty() ? (part.slabs ? g.shape[0] : g.cells()) * t / nt
                                       : keys[keys.size() * t / nt];
        if (part.slabs) key *= slab;
        part.cell[t] = std::max(part.cell[t - 1], key);
    }
    if (part.slabs) {
        constexpr double infinity = std::numeric_limits<double>::infinity();
        const double pad = 1e-6 * g.spacing[0];
        part.x_lo.resize(nt);
        part.x_hi.resize(nt);
        for (std::size_t t = 0; t < nt; ++t) {
            part.x_lo[t] =
                t == 0
                    ? -infinity
                    : g.origin[0] + static_cast<double>(part.cell[t] / slab) * g.spacing[0] - pad;
            part.x_hi[t] =
                t + 1 == nt ? infinity
                            : g.origin[0] +
                                  static_cast<double>(part.cell[t + 1] / slab) * g.spacing[0] + pad;
        }
    }
    return part;
}

}  // namespace

PathBinner::PathBinner(CellSums& sums, const BinOptions& options) : sums_(sums), options_(options) {
    if (sums.kind != WeightKind::tracer_time) {
        throw core::ParameterError("bin_paths: the cell sums are not of tracer time");
    }
    if (options.block_segments == 0) {
        throw core::ParameterError("bin_paths: the block size must be at least one segment");
    }
}

void PathBinner::add(std::span<const PathSegments> parts) {
    CellSums& sums = sums_;
    check_columns(sums, parts);
    const GridTraversal walk(sums.grid);
    const std::size_t block_size = options_.block_segments;

    std::vector<Block> blocks;
    std::size_t segments = 0;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const PathSegments& ps = parts[k];
        if (ps.path->empty()) continue;
        // A part without segments (a path of one sample) still has its sample checked.
        if (ps.begin == ps.end) blocks.push_back({k, ps.begin, ps.begin});
        for (std::size_t b = ps.begin; b < ps.end; b += block_size) {
            blocks.push_back({k, b, std::min(b + block_size, ps.end)});
        }
        segments += ps.end - ps.begin;
    }
    const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();

    // Pass 1: the checks and the scalars, per block.
    std::vector<BlockResult> results(blocks.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const Block& blk = blocks[b];
        const TracerPath& p = *parts[blk.part].path;
        BlockResult& r = results[b];
        check_samples(p, blk.begin, blk.end, r);
        if (r.bad != no_index) continue;
        for (std::size_t i = blk.begin; i < blk.end; ++i) {
            const double dt = p.t[i + 1] - p.t[i];
            if (!(dt > 0.0)) continue;
            r.total += dt;
            const double inside = walk.inside_fraction(position(p, i), position(p, i + 1));
            if (inside < 1.0) r.outside += dt * (1.0 - inside);
        }
    }
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        if (results[b].bad != no_index) {
            const PathSegments& ps = parts[blocks[b].part];
            throw core::ParameterError("tracer path " + std::to_string(ps.number) + ", sample " +
                                       std::to_string(ps.first_sample + results[b].bad) + ": " +
                                       results[b].why);
        }
    }

    // Pass 2: the cells, each thread over its own range of them.
#pragma omp parallel num_threads(threads)
    {
        const int nt = omp_get_num_threads();
        const int me = omp_get_thread_num();
        // The ranges of the first parts are kept while later calls bring no more than twice
        // their segments (cheap to choose: a subsample of the segments).
#pragma omp single
        {
            if (partition_.cell.size() != static_cast<std::size_t>(nt) + 1 ||
                segments > 2 * partition_.basis) {
                partition_ = partition(walk, parts, segments, nt);
            }
        }
        const Partition& part = partition_;
        const std::size_t c0 = part.cell[static_cast<std::size_t>(me)];
        const std::size_t span = part.cell[static_cast<std::size_t>(me) + 1] - c0;
        const double x_lo = part.slabs ? part.x_lo[static_cast<std::size_t>(me)] : 0.0;
        const double x_hi = part.slabs ? part.x_hi[static_cast<std::size_t>(me)] : 0.0;
        const Grid& g = sums.grid;
        if (span > 0) {
            for (const PathSegments& ps : parts) {
                const TracerPath& p = *ps.path;
                SpeciesSums& s = sums.species[p.species];
                const bool vel = p.has_velocity();
                for (std::size_t i = ps.begin; i < ps.end; ++i) {
                    const double dt = p.t[i + 1] - p.t[i];
                    if (!(dt > 0.0)) continue;
                    const Point a = position(p, i), b = position(p, i + 1);
                    if (part.slabs) {
                        if (std::max(a[0], b[0]) < x_lo || std::min(a[0], b[0]) >= x_hi) continue;
                    } else if (nt > 1) {
                        // The cells a segment crosses lie between the flat indices of the
                        // corners of its bounding box (the index grows along every axis).
                        std::size_t lo[3], hi[3];
                        for (int k = 0; k < 3; ++k) {
                            const std::size_t u = walk.cell_along(k, a[k]);
                            const std::size_t v = walk.cell_along(k, b[k]);
                            lo[k] = std::min(u, v), hi[k] = std::max(u, v);
                        }
                        if (g.index(hi[0], hi[1], hi[2]) < c0 ||
                            g.index(lo[0], lo[1], lo[2]) >= c0 + span) {
                            continue;
                        }
                    }
                    double v[3], speed;
                    if (vel) {
                        v[0] = 0.5 * (p.vx[i] + p.vx[i + 1]);
                        v[1] = 0.5 * (p.vy[i] + p.vy[i + 1]);
                        v[2] = 0.5 * (p.vz[i] + p.vz[i + 1]);
                        speed =
                            0.5 *
                            (std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
                             std::sqrt(p.vx[i + 1] * p.vx[i + 1] + p.vy[i + 1] * p.vy[i + 1] +
                                       p.vz[i + 1] * p.vz[i + 1]));
                    } else {
                        v[0] = (b[0] - a[0]) / dt;
                        v[1] = (b[1] - a[1]) / dt;
                        v[2] = (b[2] - a[2]) / dt;
                        speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                    }
                    walk(a, b, [&](std::size_t c, double f) {
                        if (c - c0 >= span) return;  // another thread's cell (wraps below c0)
                        const double w = dt * f;
                        s.weight[c] += w;
                        s.velocity_sum[3 * c] += w * v[0];
                        s.velocity_sum[3 * c + 1] += w * v[1];
                        s.velocity_sum[3 * c + 2] += w * v[2];
                        s.speed_sum[c] += w * speed;
                        ++s.samples[c];
                    });
                }
            }
        }
    }

    for (std::size_t b = 0; b < blocks.size(); ++b) {
        SpeciesSums& s = sums.species[parts[blocks[b].part].path->species];
        s.weight_total += results[b].total;
        s.weight_outside += results[b].outside;
    }
}

void bin_paths(CellSums& sums, const std::vector<TracerPath>& paths, const BinOptions& options) {
    std::vector<PathSegments> parts(paths.size());
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const std::size_t n = paths[k].size();
        parts[k] = {&paths[k], 0, n > 0 ? n - 1 : 0, k, 0};
    }
    PathBinner(sums, options).add(parts);
}

CellSums bin_paths(const Grid& grid, const std::vector<std::string>& species_names,
                   const std::vector<double>& volume_shares, const std::vector<TracerPath>& paths,
                   const BinOptions& options) {
    CellSums sums(grid, WeightKind::tracer_time, species_names, volume_shares);
    bin_paths(sums, paths, options);
    return sums;
}

}  // namespace peptkit::fields
