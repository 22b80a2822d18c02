// Neighbour search: a Verlet list with a skin, built by cell lists (M. P. Allen & D. J.
// Tildesley, Computer Simulation of Liquids, 2nd ed., OUP 2017, sec. 5.3).
//
// The list holds every pair i < j whose surfaces are closer than `skin`:
// |x_i - x_j| < r_i + r_j + skin, the z separation taken as the minimum image when the drum is
// periodic along z (period > 0). It stays valid, with no contact missed, until some particle
// has moved more than skin/2 from where it was at the build (needs_rebuild). Pairs are stored
// in compressed rows: the partners of i are partner[offset[i] .. offset[i+1]), sorted by j. Each
// entry carries its contact's history; a rebuild keeps the history of every pair that is in
// both the old and the new list, so tangential springs survive rebuilds.
//
// The transposed rows (the entries in which j is the partner) let a contact loop compute each
// pair once and gather the forces per particle in a fixed order, without races and with the
// same result on any number of threads.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "peptkit/sim/contact_law.hpp"
#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

class NeighbourList {
  public:
    explicit NeighbourList(double skin);  // m, > 0

    // Builds the list for these positions (3 x N, m) and radii; period = 0: not periodic.
    void build(const Eigen::Matrix3Xd& position, const Eigen::VectorXd& radius, double period);
    // Whether some particle moved more than skin/2 since the last build (true before any).
    bool needs_rebuild(const Eigen::Matrix3Xd& position) const;

    std::size_t particles() const;
    std::size_t pairs() const { return partner_.size(); }
    std::span<const std::uint32_t> offset() const { return offset_; }    // N + 1
    std::span<const std::uint32_t> partner() const { return partner_; }  // pairs()
    std::span<ContactHistory> history() { return history_; }             // pairs()
    std::span<const ContactHistory> history() const { return history_; }
    // Transposed rows: the entries e with partner[e] == j are entry[rev_offset[j] ..
    // rev_offset[j+1]), in increasing order of e.
    std::span<const std::uint32_t> rev_offset() const { return rev_offset_; }
    std::span<const std::uint32_t> rev_entry() const { return rev_entry_; }
    double skin() const { return skin_; }
    std::uint64_t builds() const { return builds_; }

    // For checkpoints: the whole state (list, history, positions at the last build), so a
    // resumed run rebuilds exactly when the uninterrupted one would have.
    const Eigen::Matrix3Xd& reference_position() const { return reference_; }
    void restore(std::vector<std::uint32_t> offset, std::vector<std::uint32_t> partner,
                 std::vector<ContactHistory> history, Eigen::Matrix3Xd reference,
                 double period, std::uint64_t builds);
    double period() const { return period_; }

  private:
    double skin_;
    double period_ = 0.0;
    std::uint64_t builds_ = 0;
    std::vector<std::uint32_t> offset_, partner_, rev_offset_, rev_entry_;
    std::vector<ContactHistory> history_;
    Eigen::Matrix3Xd reference_;
};

}  // namespace peptkit::sim
