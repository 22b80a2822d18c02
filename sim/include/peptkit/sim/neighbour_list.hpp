// Neighbour search: a Verlet list with a skin, built by cell lists (M. P. Allen & D. J.
// Tildesley, Computer Simulation of Liquids, 2nd ed., OUP 2017, sec. 5.3).
//
// The list holds every pair i < j whose surfaces are closer than `skin`:
// |x_i - x_j| < r_i + r_j + skin, the z separation taken as the minimum image when the drum is
// periodic along z (period > 0). It stays valid, with no contact missed, until some particle
// has moved more than skin/2 from where it was at the build (needs_rebuild). Pairs are stored
// in compressed rows: the partners of i are partner[offset[i] .. offset[i+1]), sorted by j. The
// list knows nothing of the contacts' state: after a build, carried_from() gives for each entry
// the entry of the same pair in the list before (or none), so that the engine carries its
// per-contact state (a contact model's, contact_model.hpp) over to the new list and tangential
// springs survive rebuilds.
//
// The transposed rows (the entries in which j is the partner) let a contact loop compute each
// pair once and gather the forces per particle in a fixed order, without races and with the
// same result on any number of threads.
//
// Build: the particles are counting-sorted into cells of side >= 2 r_max + skin over the
// positions' bounding box (along a periodic z: over [0, period), the cells wrapping around;
// with fewer than three such cells, one cell spans the period and every z pair is tested with
// the minimum image), and each row i is gathered from the 27 cells around i's, filtered to
// j > i and sorted. Rows are built in parallel in fixed blocks of i and concatenated in order,
// so the list is the same for any thread count. The old entries of the new pairs are found by
// merging each new row with the old one (both sorted by j): O(pairs). Pairs are identified by
// particle index, so a run that appends particles keeps its states; one that reorders or
// removes particles must map them itself.
//
// Periodic z: the integrator wraps positions into [0, period); the displacement that
// needs_rebuild measures is taken with the minimum image along z, so a particle crossing the
// seam has moved by its true (unwrapped) distance. The number of cells is capped at a few per
// particle (larger cells for a sparse, spread-out cloud), so memory stays O(N).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

class NeighbourList {
  public:
    explicit NeighbourList(double skin);  // m, > 0; throws ParameterError otherwise

    // Builds the list for these positions (3 x N, m) and radii; period = 0: not periodic.
    // Throws ParameterError for radii not matching the positions, a non-finite position, a
    // negative or non-finite radius or period, or more than 2^32 - 1 particles or pairs.
    void build(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius, double period);
    // Whether some particle moved more than skin/2 since the last build (true before any).
    bool needs_rebuild(const Eigen::Matrix3Xd& position) const;
    // The same test for one particle i at x (a loop that moves the particles asks it as it
    // goes); valid only after a build for the same number of particles (builds() > 0).
    bool moved_too_far(Eigen::Index i, const Vec3& x) const {
        return moved_farther_than(i, x, 0.5 * skin_);
    }
    // Whether particle i at x is farther than `limit` (m) from its position at the last build
    // (a NaN position is).
    bool moved_farther_than(Eigen::Index i, const Vec3& x, double limit) const {
        const double dx = x.x() - reference_(0, i);
        const double dy = x.y() - reference_(1, i);
        double dz = x.z() - reference_(2, i);
        if (period_ > 0.0) dz -= period_ * std::nearbyint(dz * inv_period_);
        // Written so that a NaN position asks for a rebuild (where build() reports it).
        return !(dx * dx + dy * dy + dz * dz <= limit * limit);
    }

    std::size_t particles() const { return static_cast<std::size_t>(reference_.cols()); }
    std::size_t pairs() const { return partner_.size(); }
    std::span<const std::uint32_t> offset() const { return offset_; }    // N + 1
    std::span<const std::uint32_t> partner() const { return partner_; }  // pairs()
    // For each entry of the last build, the entry of the same pair in the list before it, or
    // no_entry (a new pair; every entry after the first build or a restore()).
    static constexpr std::uint32_t no_entry = 0xffffffffu;
    std::span<const std::uint32_t> carried_from() const { return carried_from_; }
    // Transposed rows: the entries e with partner[e] == j are entry[rev_offset[j] ..
    // rev_offset[j+1]), in increasing order of e.
    std::span<const std::uint32_t> rev_offset() const { return rev_offset_; }
    std::span<const std::uint32_t> rev_entry() const { return rev_entry_; }
    double skin() const { return skin_; }
    std::uint64_t builds() const { return builds_; }

    // For checkpoints: the whole state (list, positions at the last build), so a resumed run
    // rebuilds exactly when the uninterrupted one would have. restore() checks the rows (offset
    // of size N + 1 from 0 to pairs, partners in (i, N) increasing along a row, period >= 0) and
    // throws ParameterError if they are not a list; the transposed rows are recomputed.
    const Eigen::Matrix3Xd& reference_position() const { return reference_; }
    void restore(std::vector<std::uint32_t> offset, std::vector<std::uint32_t> partner,
                 Eigen::Matrix3Xd reference, double period, std::uint64_t builds);
    double period() const { return period_; }

  private:
    // The row of particle sorted_index_[k] (its partners j > i in the cells around its own,
    // sorted), appended to `out`.
    void gather_row(std::uint32_t k, std::vector<std::uint32_t>& out) const;
    // carried_from_ for the new rows from the old ones (merge of sorted rows).
    void match_old_entries(std::span<const std::uint32_t> old_offset,
                           std::span<const std::uint32_t> old_partner);
    void build_transposed();

    double skin_;
    double period_ = 0.0, inv_period_ = 0.0;
    std::uint64_t builds_ = 0;
    std::vector<std::uint32_t> offset_, partner_, rev_offset_, rev_entry_, carried_from_;
    Eigen::Matrix3Xd reference_;

    // Scratch of build(), kept so that rebuilds do not allocate.
    struct Sorted {  // a particle in cell order: its position, radius and index
        double x, y, z, r;
    };
    std::vector<Sorted> sorted_;
    std::vector<std::uint32_t> sorted_index_, rank_, sorted_cell_, cell_of_, cell_start_;
    std::vector<std::uint32_t> row_begin_;  // where sorted particle k's row is in its block's
    std::vector<std::vector<std::uint32_t>> block_rows_;
    std::vector<std::uint32_t> old_offset_, old_partner_;
    // The cell grid of the last build.
    std::array<double, 3> origin_{}, inv_side_{};
    std::array<std::int64_t, 3> cells_{};
    bool wrap_z_ = false;  // periodic with >= 3 cells along z: neighbour cells wrap
};

}  // namespace peptkit::sim
