// The contact loop, written once over a contact model M and a wall shape W (dem.hpp gives the
// scheme). Private to peptkit_sim.
//
// The passes run inside a parallel region of the caller (forces() opens one for a single
// evaluation; the engine runs the steps between two rebuilds of the neighbour list in one,
// dem_impl.hpp), each thread over its own contiguous range of particles of about equal work
// (work_split.hpp). Fewer than parallel_min_particles particles run on one thread: forking costs
// more than it saves.
// Pass 1, over the neighbour list's entries of the thread's rows: each pair in contact gets its
// force F on i, and the torques on i and on j, into the entry's own slot, from the model's
// parameters for the pair's two species; a pair no longer in contact has its state reset. Pass
// 2, per particle: gravity (and the drum frame's fictitious forces if asked), the sum of its
// rows' slots (+F) and of its transposed rows' (-F) in the list's order, then its wall contacts
// (skipped for the particles that near_wall marks as out of the walls' reach). A barrier
// separates the passes. No two threads write the same memory, and every sum is taken in an
// order fixed by the list, so any number of threads gives the same forces bit for bit.
//
// Contact geometry: n from j to i, overlap delta = r_i + r_j - |x_i - x_j|, lever arms
// a = r - delta/2 to the middle of the overlap; the surfaces' relative velocity there is
// v_i + w_i x (-a_i n) - v_j - w_j x (a_j n). The torque of F on i is (-a_i n) x F, on j
// (a_j n) x (-F), plus the rolling torque (opposite on j).
//
// Each thread keeps the deepest wall contact (as a fraction of the particle's radius) and the
// deepest pair overlap (of the smaller radius) it met, with where the particle was, for the
// engine's checks.
#pragma once

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "peptkit/sim/contact_model.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum_motion.hpp"
#include "peptkit/sim/neighbour_list.hpp"
#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/wall_contact.hpp"
#include "work_split.hpp"

namespace peptkit::sim {

// Below this many particles the loops run on one thread.
constexpr std::ptrdiff_t parallel_min_particles = 512;

struct PairSlot {
    Vec3 force, torque_i, torque_j;
};

// The deepest contacts one thread met in a pass, on a cache line of its own.
struct alignas(64) DeepestContacts {
    double wall = 0.0, pair = 0.0;  // overlap / radius
    std::int64_t wall_particle = -1, pair_particle = -1;
    Vec3 wall_position = Vec3::Zero(), pair_position = Vec3::Zero();  // m, of those particles
};

// The cost of a particle in each pass, in units of about 40 instructions, for the split of the
// work (from a profile of the composite drum: a listed pair ~300 in pass 1, a slot summed ~30,
// a wall query ~1,000, the kick and drift of a particle ~85).
struct PassCosts {
    template <class List>
    static double pairs(const List& list, std::ptrdiff_t i) {
        const auto k = static_cast<std::size_t>(i);
        return 0.5 + 7.5 * (list.offset()[k + 1] - list.offset()[k]);
    }
    template <class List>
    static double gather(const List& list, std::span<const std::uint8_t> near_wall,
                         std::ptrdiff_t i) {
        const auto k = static_cast<std::size_t>(i);
        const double slots = (list.offset()[k + 1] - list.offset()[k]) +
                             (list.rev_offset()[k + 1] - list.rev_offset()[k]);
        return 3.0 + 0.75 * slots + (near_wall.empty() || near_wall[k] ? 25.0 : 0.0);
    }
};

template <ContactModelType M, WallShape W>
struct ForceLoop {
    using State = typename M::State;
    const M& model;
    const W& walls;
    const DrumMotion& motion;
    double period;
    bool fictitious_forces;

    // Forces and torques on every particle at time t: pass 1, then pass 2, in a parallel region
    // of their own. near_wall: one flag per particle, 0 where no wall can be touched (empty:
    // every particle may touch one). half_step > 0: then v += half_step F/m, w += half_step T/I
    // (the closing half kick). deepest: one entry per thread (resized here), the deepest
    // contacts each met.
    void forces(Particles& p, const NeighbourList& list, std::vector<PairSlot>& slot,
                std::span<State> pair_state, std::vector<WallMemory<State>>& memory,
                std::span<const std::uint8_t> near_wall, std::span<const WallPlan<W>> plans,
                double t, double half_step, std::vector<DeepestContacts>& deepest) const {
        slot.resize(list.pairs());
        const auto n = static_cast<std::ptrdiff_t>(p.size());
        deepest.assign(static_cast<std::size_t>(omp_get_max_threads()), DeepestContacts{});
        WorkSplit pair_rows, gather_rows;
#pragma omp parallel if (n >= parallel_min_particles)
        {
#pragma omp single
            { plan(list, near_wall, n, omp_get_num_threads(), pair_rows, gather_rows); }
            const int thread = omp_get_thread_num();
            DeepestContacts& mine = deepest[static_cast<std::size_t>(thread)];
            pairs(p, list, slot, pair_state, mine, pair_rows.range(thread));
#pragma omp barrier
            gather(p, list, slot, memory, near_wall, plans, t, half_step, mine,
                   gather_rows.range(thread));
        }
    }

    // The split of both passes among `threads` threads.
    static void plan(const NeighbourList& list, std::span<const std::uint8_t> near_wall,
                     std::ptrdiff_t n, int threads, WorkSplit& pair_rows, WorkSplit& gather_rows) {
        pair_rows.plan(n, threads, [&](std::ptrdiff_t i) { return PassCosts::pairs(list, i); });
        gather_rows.plan(n, threads,
                         [&](std::ptrdiff_t i) { return PassCosts::gather(list, near_wall, i); });
    }

    // Pass 1 over the rows [rows.first, rows.second).
    void pairs(const Particles& p, const NeighbourList& list, std::vector<PairSlot>& slot,
               std::span<State> pair_state, DeepestContacts& deepest,
               std::pair<std::ptrdiff_t, std::ptrdiff_t> rows) const {
        const auto offset = list.offset();
        const auto partner = list.partner();
        const std::int32_t* species = p.species.data();
        const double inv_period = period > 0.0 ? 1.0 / period : 0.0;
        for (std::ptrdiff_t i = rows.first; i < rows.second; ++i) {
            const Vec3 xi = p.position.col(i);
            const double ri = p.radius[i], mi = p.mass[i];
            const int si = species[i];
            for (std::uint32_t e = offset[static_cast<std::size_t>(i)];
                 e < offset[static_cast<std::size_t>(i) + 1]; ++e) {
                const auto j = static_cast<Eigen::Index>(partner[e]);
                Vec3 d = xi - p.position.col(j);
                if (period > 0.0) d.z() -= period * std::nearbyint(d.z() * inv_period);
                const double rj = p.radius[j];
                const double reach = ri + rj;
                const double dist2 = d.squaredNorm();
                PairSlot& s = slot[e];
                if (dist2 >= reach * reach) {
                    pair_state[e] = State{};
                    s.force.setZero();
                    s.torque_i.setZero();
                    s.torque_j.setZero();
                    continue;
                }
                const double dist = std::sqrt(dist2);
                const Vec3 normal = d / dist;
                const double overlap = reach - dist;
                const double smaller = ri < rj ? ri : rj;
                if (overlap > deepest.pair * smaller) {
                    deepest.pair = overlap / smaller;
                    deepest.pair_particle = i;
                    deepest.pair_position = xi;
                }
                const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
                const Vec3 wi = p.angular_velocity.col(i), wj = p.angular_velocity.col(j);
                ContactInput in;
                in.normal = normal;
                in.overlap = overlap;
                in.velocity = p.velocity.col(i) - ai * wi.cross(normal) - p.velocity.col(j) -
                              aj * wj.cross(normal);
                in.rolling_velocity = wi - wj;
                const double mj = p.mass[j];
                in.reduced_mass = mi * mj / (mi + mj);
                in.radius = ri * rj / reach;
                const ContactForce f = model(model.pair(si, species[j]), in, pair_state[e]);
                const Vec3 nxf = normal.cross(f.force);
                s.force = f.force;
                s.torque_i = -ai * nxf + f.rolling_torque;
                s.torque_j = -aj * nxf - f.rolling_torque;
            }
        }
    }

    // Pass 2 over the particles [range.first, range.second). plans: the walls' plan of each
    // particle (wall_contact.hpp), made with near_wall; empty: every query full.
    void gather(Particles& p, const NeighbourList& list, const std::vector<PairSlot>& slot,
                std::vector<WallMemory<State>>& memory, std::span<const std::uint8_t> near_wall,
                std::span<const WallPlan<W>> plans, double t, double half_step,
                DeepestContacts& deepest, std::pair<std::ptrdiff_t, std::ptrdiff_t> range) const {
        const auto offset = list.offset();
        const auto rev_offset = list.rev_offset();
        const auto rev_entry = list.rev_entry();
        const Vec3 g = motion.gravity(t);
        const ZRotation to_drum = motion.to_drum(t);
        const ZRotation from_drum = to_drum.inverse();
        const Vec3 spin = motion.wall_spin(t);
        const bool frame_forces = fictitious_forces && motion.frame_turns(t);
        for (std::ptrdiff_t i = range.first; i < range.second; ++i) {
            const auto k = static_cast<std::size_t>(i);
            Vec3 f = p.mass[i] * g;
            if (frame_forces) {
                f += p.mass[i] * motion.frame_acceleration(t, p.position.col(i), p.velocity.col(i));
            }
            Vec3 tq = Vec3::Zero();
            for (std::uint32_t e = offset[k]; e < offset[k + 1]; ++e) {
                f += slot[e].force;
                tq += slot[e].torque_i;
            }
            for (std::uint32_t r = rev_offset[k]; r < rev_offset[k + 1]; ++r) {
                const PairSlot& s = slot[rev_entry[r]];
                f -= s.force;
                tq += s.torque_j;
            }
            if (near_wall.empty() || near_wall[k]) {
                wall_forces(p, i, memory[k], plans.empty() ? nullptr : &plans[k], t, to_drum,
                            from_drum, spin, f, tq, deepest);
            } else {
                memory[k].used = 0;
            }
            p.force.col(i) = f;
            p.torque.col(i) = tq;
            if (half_step > 0.0) {
                p.velocity.col(i) += (half_step * p.inv_mass[i]) * f;
                p.angular_velocity.col(i) += (half_step * p.inv_inertia[i]) * tq;
            }
        }
    }

    void wall_forces(const Particles& p, std::ptrdiff_t i, WallMemory<State>& memory,
                     const WallPlan<W>* plan, double t, const ZRotation& to_drum,
                     const ZRotation& from_drum, const Vec3& spin, Vec3& f, Vec3& tq,
                     DeepestContacts& deepest) const {
        const Vec3 x = p.position.col(i);
        const double r = p.radius[i];
        WallContacts found;
        if constexpr (PlannedWalls<W>) {
            if (plan != nullptr) {
                walls.contacts(to_drum(x), r, *plan, found);
            } else {
                walls.contacts(to_drum(x), r, found);
            }
        } else {
            walls.contacts(to_drum(x), r, found);
        }
        if (found.size == 0) {
            memory.used = 0;
            return;
        }
        const typename M::Pair& pair = model.wall_pair(p.species[static_cast<std::size_t>(i)]);
        WallMemory<State> next;
        const Vec3 v = p.velocity.col(i), w = p.angular_velocity.col(i);
        for (int c = 0; c < found.size; ++c) {
            const WallContact& wc = found.items[static_cast<std::size_t>(c)];
            if (wc.overlap > deepest.wall * r) {
                deepest.wall = wc.overlap / r;
                deepest.wall_particle = i;
                deepest.wall_position = x;
            }
            const Vec3 normal = from_drum(wc.normal);
            State h = carried(memory, wc.feature, normal);
            const double a = r - 0.5 * wc.overlap;
            const Vec3 lever = -a * normal;
            ContactInput in;
            in.normal = normal;
            in.overlap = wc.overlap;
            in.velocity = v + w.cross(lever) - motion.wall_velocity(t, x + lever);
            in.rolling_velocity = w - spin;
            in.reduced_mass = p.mass[i];
            in.radius = r;
            const ContactForce cf = model(pair, in, h);
            f += cf.force;
            tq += lever.cross(cf.force) + cf.rolling_torque;
            if (next.used < WallMemory<State>::slots) {
                next.slot[static_cast<std::size_t>(next.used++)] = {wc.feature, normal, h};
            }
        }
        memory = next;
    }

    static State carried(const WallMemory<State>& memory, std::int64_t feature,
                         const Vec3& normal) {
        for (int s = 0; s < memory.used; ++s) {
            if (memory.slot[static_cast<std::size_t>(s)].feature == feature) {
                return memory.slot[static_cast<std::size_t>(s)].state;
            }
        }
        constexpr double cos_25_degrees = 0.9063077870366499;
        for (int s = 0; s < memory.used; ++s) {
            if (memory.slot[static_cast<std::size_t>(s)].normal.dot(normal) > cos_25_degrees) {
                return memory.slot[static_cast<std::size_t>(s)].state;
            }
        }
        return {};
    }
};

}  // namespace peptkit::sim
