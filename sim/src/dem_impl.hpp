// The engine's definitions (dem.hpp), included by the files that compile it for each contact
// model (dem_linear.cpp, dem_hertz.cpp) over every wall shape. Private to peptkit_sim.
#pragma once

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "force_loop.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/wall_shapes.hpp"

namespace peptkit::sim {

namespace dem_detail {

// Positions are checked this often, and at every rebuild of the neighbour list.
constexpr std::int64_t check_interval = 64;

inline std::string position_text(const Vec3& x) {
    return "(" + core::format_g(x.x() * 1e3) + ", " + core::format_g(x.y() * 1e3) + ", " +
           core::format_g(x.z() * 1e3) + ") mm";
}

inline void check_species(const Particles& p, int species) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.species[i] < 0 || p.species[i] >= species) {
            throw core::ParameterError("particle " + std::to_string(i) + " is of species " +
                                       std::to_string(p.species[i]) +
                                       ", but the contact model has " + std::to_string(species) +
                                       " (0 to " + std::to_string(species - 1) + ")");
        }
    }
}

}  // namespace dem_detail

template <WallShape W, ContactModelType M>
struct Dem<W, M>::Impl {
    W walls;
    Particles p;
    M model;
    DemSettings settings;
    DrumMotion motion;
    NeighbourList list;
    DemState<State> state;
    std::vector<PairSlot> slot;
    std::vector<State> scratch_state;  // the states of the list before a rebuild
    std::vector<DeepestContacts> deepest;
    DemStatistics statistics;
    double dt, period;
    double largest_growth = 0.0;  // m, of a radius over the whole growth (grow_radii())
    // Which particles may touch a wall before the next rebuild (mark_near_walls()); empty: all.
    std::vector<std::uint8_t> near_wall;
    // The walls' plan of each particle near them, made with near_wall (wall_contact.hpp); empty:
    // every query full.
    std::vector<WallPlan<W>> wall_plan;
    double near_angle = 0.0, near_angle_limit = 0.0;  // rad, the drum's angle at the marking

    Impl(W w, Particles particles, M m, const DemSettings& s, std::int64_t first_step)
        : walls(std::move(w)),
          p(std::move(particles)),
          model(std::move(m)),
          settings(s),
          motion(s.motion_spec),
          list(s.skin > 0.0 ? s.skin : 0.2 * (p.size() ? p.radius.maxCoeff() : 1e-3)),
          dt(s.dt),
          period(walls.periodic_length()) {
        if (!(dt > 0.0) || !std::isfinite(dt)) {
            throw core::ParameterError("time step must be positive, not " + core::format_g(dt));
        }
        dem_detail::check_species(p, model.species());
        if (model.dt() != dt) {
            throw core::ParameterError("the contact model integrates over " +
                                       core::format_g(model.dt()) + " s, the engine steps by " +
                                       core::format_g(dt) + " s");
        }
        state.first_step = first_step;
        state.time = static_cast<double>(first_step) * dt;
        state.wall_memory.assign(p.size(), WallMemory<State>{});
        check_positions();
        build_list();
        forces(0.0);
    }

    ForceLoop<M, W> loop() const {
        return {model, walls, motion, period, settings.fictitious_forces};
    }

    // Forces and torques at the present time, then the half kick half_step (0: none); then the
    // check of the deepest contacts.
    void forces(double half_step) {
        forget_walls_if_turned();
        loop().forces(p, list, slot, state.pair_state, state.wall_memory, near_wall, wall_plan,
                      state.time, half_step, deepest);
        check_depths();
    }

    void check_depths() {
        DeepestContacts worst;
        for (const DeepestContacts& d : deepest) {
            if (d.wall > worst.wall) {
                worst.wall = d.wall;
                worst.wall_particle = d.wall_particle;
                worst.wall_position = d.wall_position;
            }
            if (d.pair > worst.pair) {
                worst.pair = d.pair;
                worst.pair_particle = d.pair_particle;
                worst.pair_position = d.pair_position;
            }
        }
        statistics.largest_wall_overlap = std::max(statistics.largest_wall_overlap, worst.wall);
        statistics.largest_pair_overlap = std::max(statistics.largest_pair_overlap, worst.pair);
        const auto fail = [&](std::int64_t i, const Vec3& x, const std::string& what) {
            throw core::ParameterError("particle " + std::to_string(i) +
                                       " at t = " + core::format_g(state.time) + " s (at " +
                                       dem_detail::position_text(x) + ") " + what +
                                       ": the contact is too soft for the speeds in this drum (a "
                                       "shorter contact time or a stiffer material keeps it out)");
        };
        if (worst.wall > settings.overlap_limit) {
            fail(worst.wall_particle, worst.wall_position,
                 "overlaps a wall by " + core::format_g(100.0 * worst.wall, 3) +
                     " % of its radius: its centre went through the wall");
        }
        if (worst.pair > settings.overlap_limit) {
            fail(worst.pair_particle, worst.pair_position,
                 "overlaps a neighbour by " + core::format_g(100.0 * worst.pair, 3) +
                     " % of the smaller radius");
        }
    }

    void build_list() {
        list.build(p.position, p.radius, period);
        // Carry each pair's state over to its new entry.
        std::swap(scratch_state, state.pair_state);
        const auto from = list.carried_from();
        state.pair_state.resize(list.pairs());
        const auto pairs = static_cast<std::ptrdiff_t>(list.pairs());
#pragma omp parallel for schedule(static) if (pairs >= 8 * parallel_min_particles)
        for (std::ptrdiff_t e = 0; e < pairs; ++e) {
            const std::uint32_t old = from[static_cast<std::size_t>(e)];
            state.pair_state[static_cast<std::size_t>(e)] =
                old == NeighbourList::no_entry ? State{} : scratch_state[old];
        }
        mark_near_walls();
    }

    // Until the next rebuild a particle moves by less than skin/2 minus the growth of a radius
    // since the last build (step()); the drum (walls mode) turns under it by less than skin/4
    // while near_angle_limit holds (forces()). So a particle with no wall contact at radius
    // r + skin (and a hair more, for rounding) cannot touch a wall until then, and its wall
    // query is skipped: the forces are the same as with every wall queried. A wall shape whose
    // queries beyond the largest radius are slow (wall_queries_far_are_fast false: a mesh's cell
    // grid, mesh_walls.hpp; wall_shapes.hpp) has its particles left unmarked.
    void mark_near_walls() {
        if constexpr (!wall_queries_far_are_fast<W>) return;
        const auto n = static_cast<std::ptrdiff_t>(p.size());
        near_wall.resize(p.size());
        if constexpr (PlannedWalls<W>) wall_plan.resize(p.size());
        const double reach = list.skin() * (1.0 + 1e-6);
        const ZRotation to_drum = motion.to_drum(state.time);
        double axis_distance = 0.0;
#pragma omp parallel for schedule(static) \
    reduction(max                         \
              : axis_distance) if (n >= parallel_min_particles)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const Vec3 x = p.position.col(i);
            WallContacts found;
            const Vec3 xd = to_drum(x);
            walls.contacts(xd, p.radius[i] + reach, found);
            near_wall[static_cast<std::size_t>(i)] = found.size > 0 ? 1 : 0;
            if constexpr (PlannedWalls<W>) {
                // The same bound of the moves as for the mark: within reach until the next
                // rebuild, or until the drum has turned too far (both dropped then).
                wall_plan[static_cast<std::size_t>(i)] =
                    found.size > 0 ? walls.plan(xd, p.radius[i], reach) : WallPlan<W>{};
            }
            axis_distance = std::max(axis_distance, std::hypot(x.x(), x.y()));
        }
        near_angle = motion.angle(state.time);
        // A turn by a moves a point at distance d from the axis by less than a d.
        near_angle_limit = motion.mode() == RotationMode::walls && axis_distance > 0.0
                               ? 0.25 * list.skin() / axis_distance * (1.0 - 1e-6)
                               : HUGE_VAL;
    }

    // The marks and plans dropped once the drum has turned too far since the marking.
    void forget_walls_if_turned() {
        if (!near_wall.empty() &&
            std::abs(motion.angle(state.time) - near_angle) > near_angle_limit) {
            forget_walls();
        }
    }

    // Every wall queried in full until the next rebuild marks the particles again.
    void forget_walls() {
        near_wall.clear();
        wall_plan.clear();
    }

    // The opening half kick and the drift of the particles [range.first, range.second); whether
    // one of them moved farther than `limit` (m) from its position at the last build.
    bool kick_drift(std::pair<std::ptrdiff_t, std::ptrdiff_t> range, double limit) {
        const double h = 0.5 * dt;
        const bool listed = list.builds() > 0 && list.particles() == p.size();
        bool moved = !listed;
        for (std::ptrdiff_t i = range.first; i < range.second; ++i) {
            p.velocity.col(i) += (h * p.inv_mass[i]) * p.force.col(i);
            p.angular_velocity.col(i) += (h * p.inv_inertia[i]) * p.torque.col(i);
            p.position.col(i) += dt * p.velocity.col(i);
            if (period > 0.0) {
                double& z = p.position(2, i);
                z -= period * std::floor(z / period);
                if (z >= period) z -= period;  // -tiny wraps to period exactly
            }
            if (listed && list.moved_farther_than(i, p.position.col(i), limit)) moved = true;
        }
        return moved;
    }

    // How far a particle may move in the next step before the list is rebuilt (m; <= 0: now):
    // the list holds while displacement + growth since the build stays under skin/2.
    double drift_limit() const {
        const double t_next = static_cast<double>(state.first_step + state.step + 1) * dt;
        return 0.5 * list.skin() - (state.grown_since_build + growth_bound(state.time, t_next));
    }

    // The fraction of the growth done at time t (0 before it, 1 after).
    double growth_fraction(double t) const {
        const double span = state.growth_end - state.growth_start;
        const double s = span > 0.0 ? (t - state.growth_start) / span : 1.0;
        return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    }

    // A bound of the largest growth of a radius from time t0 to t1 (m).
    double growth_bound(double t0, double t1) const {
        if (state.grown_radius.size() == 0) return 0.0;
        const double ds = growth_fraction(t1) - growth_fraction(t0);
        return ds * largest_growth * (1.0 + 1e-9) + 1e-15;
    }

    void grow() {
        if (state.grown_radius.size() == 0) return;
        const double s = growth_fraction(state.time);
        const Eigen::VectorXd before = p.radius;
        p.radius = state.start_radius + s * (state.grown_radius - state.start_radius);
        state.grown_since_build += (p.radius - before).maxCoeff();
        if (s >= 1.0) {
            p.radius = state.grown_radius;
            state.grown_radius.resize(0);
            state.start_radius.resize(0);
        }
    }

    void check_positions() const {
        const auto n = static_cast<Eigen::Index>(p.size());
        for (Eigen::Index i = 0; i < n; ++i) {
            const Vec3 x = p.position.col(i);
            const Vec3 v = p.velocity.col(i);
            if (!x.allFinite() || !v.allFinite() || !p.angular_velocity.col(i).allFinite()) {
                throw core::ParameterError("particle " + std::to_string(i) +
                                           " at t = " + core::format_g(state.time) +
                                           " s has a non-finite position or velocity (position " +
                                           dem_detail::position_text(x) +
                                           "); the time step may be too long for "
                                           "the contact stiffness");
            }
            if (!walls.contains(motion.to_drum(state.time)(x))) {
                throw core::ParameterError(
                    "particle " + std::to_string(i) + " left the drum at t = " +
                    core::format_g(state.time) + " s, at " + dem_detail::position_text(x) +
                    " (drum frame " + dem_detail::position_text(motion.to_drum(state.time)(x)) +
                    "); a shorter time step or a stiffer contact keeps it in");
            }
        }
    }

    // The end of a step's drift (serial): the step and time advanced, the radii grown, the
    // positions checked; whether the list must be rebuilt (moved: the drift's answer).
    bool end_drift(bool moved, double limit) {
        ++state.step;
        state.time = static_cast<double>(state.first_step + state.step) * dt;
        grow();
        if (moved || !(limit > 0.0)) return true;
        if (state.step % dem_detail::check_interval == 0) check_positions();
        forget_walls_if_turned();
        return false;
    }

    // `steps` steps. The steps between two rebuilds of the list run in one parallel region, each
    // thread over its range of particles (work_split.hpp): the kick and drift over the ranges of
    // pass 2 (a thread kicks the particles whose forces it gathered), a barrier, the serial end
    // of the drift (one thread), pass 1, a barrier, pass 2 with the closing kick. The depths of a
    // step's contacts are checked by the serial part of the next step, before its results are
    // used, or after the region. A step that needs a rebuild ends the region: the list is rebuilt
    // and its forces computed outside it (forces()).
    void run(std::int64_t steps) {
        const auto n = static_cast<std::ptrdiff_t>(p.size());
        while (steps > 0) {
            struct alignas(64) Moved {
                bool value = false;
            };
            std::vector<Moved> moved(static_cast<std::size_t>(omp_get_max_threads()));
            deepest.assign(moved.size(), DeepestContacts{});
            WorkSplit pair_rows, gather_rows;
            double limit = drift_limit();
            std::int64_t done = 0;
            bool rebuild = false, checked = true;
            std::exception_ptr failure;
            const ForceLoop<M, W> forces_of = loop();
            slot.resize(list.pairs());
#pragma omp parallel if (n >= parallel_min_particles)
            {
                const int thread = omp_get_thread_num();
#pragma omp single
                {
                    ForceLoop<M, W>::plan(list, near_wall, n, omp_get_num_threads(), pair_rows,
                                          gather_rows);
                }
                DeepestContacts& mine = deepest[static_cast<std::size_t>(thread)];
                const auto pair_range = pair_rows.range(thread);
                const auto range = gather_rows.range(thread);
                for (;;) {
                    moved[static_cast<std::size_t>(thread)].value =
                        kick_drift(range, limit > 0.0 ? limit : 0.0);
#pragma omp barrier
#pragma omp single
                    {
                        try {
                            if (!checked) check_depths();
                            bool any = false;
                            for (const Moved& m : moved) any = any || m.value;
                            rebuild = end_drift(any, limit);
                            ++done;
                            limit = drift_limit();
                            checked = rebuild;  // a rebuild's forces are checked by forces()
                        } catch (...) {
                            failure = std::current_exception();
                        }
                    }
                    if (rebuild || failure) break;
                    mine = DeepestContacts{};
                    forces_of.pairs(p, list, slot, state.pair_state, mine, pair_range);
#pragma omp barrier
                    forces_of.gather(p, list, slot, state.wall_memory, near_wall, wall_plan,
                                     state.time, 0.5 * dt, mine, range);
                    if (done == steps) break;
                }
            }
            if (failure) std::rethrow_exception(failure);
            if (rebuild) {
                check_positions();
                build_list();
                state.grown_since_build = 0.0;
                forces(0.5 * dt);
            } else {
                check_depths();
            }
            steps -= done;
        }
    }
};

template <WallShape W, ContactModelType M>
Dem<W, M>::Dem(W walls, Particles particles, M model, const DemSettings& settings,
               std::int64_t first_step)
    : impl_(std::make_unique<Impl>(std::move(walls), std::move(particles), std::move(model),
                                   settings, first_step)) {}

template <WallShape W, ContactModelType M>
Dem<W, M>::Dem(W walls, Particles particles, const DemConfig& config,
               std::int64_t first_step) requires std::same_as<M, LinearModel> {
    int species = 1;
    for (const std::int32_t s : particles.species) species = std::max(species, s + 1);
    DemSettings settings;
    settings.dt = config.contact.dt;
    settings.motion_spec = config.motion_spec;
    settings.skin = config.skin;
    settings.overlap_limit = config.overlap_limit;
    // Discarded for other models: clang 14 instantiates this constrained constructor's body in
    // the explicit instantiation of Dem<W, HertzModel> (the fuzz build), where a linear model
    // cannot make an Impl.
    if constexpr (std::same_as<M, LinearModel>) {
        impl_ = std::make_unique<Impl>(std::move(walls), std::move(particles),
                                       uniform_linear_model(config, species), settings, first_step);
    }
}

template <WallShape W, ContactModelType M>
Dem<W, M>::~Dem() = default;
template <WallShape W, ContactModelType M>
Dem<W, M>::Dem(Dem&&) noexcept = default;
template <WallShape W, ContactModelType M>
Dem<W, M>& Dem<W, M>::operator=(Dem&&) noexcept = default;

template <WallShape W, ContactModelType M>
void Dem<W, M>::grow_radii(Eigen::VectorXd final_radius, double t0, double t1) {
    if (final_radius.size() != impl_->p.radius.size()) {
        throw core::ParameterError("grow_radii: one final radius per particle");
    }
    impl_->state.start_radius = impl_->p.radius;
    impl_->state.grown_radius = std::move(final_radius);
    impl_->state.growth_start = t0;
    impl_->state.growth_end = t1;
    impl_->largest_growth =
        (impl_->state.grown_radius - impl_->state.start_radius).cwiseAbs().maxCoeff();
}

template <WallShape W, ContactModelType M>
void Dem<W, M>::step() {
    impl_->run(1);
}
template <WallShape W, ContactModelType M>
void Dem<W, M>::run(std::int64_t steps) {
    impl_->run(steps);
}
template <WallShape W, ContactModelType M>
double Dem<W, M>::time() const {
    return impl_->state.time;
}
template <WallShape W, ContactModelType M>
std::int64_t Dem<W, M>::steps() const {
    return impl_->state.step;
}
template <WallShape W, ContactModelType M>
double Dem<W, M>::dt() const {
    return impl_->dt;
}
template <WallShape W, ContactModelType M>
const Particles& Dem<W, M>::particles() const {
    return impl_->p;
}
template <WallShape W, ContactModelType M>
Particles& Dem<W, M>::particles() {
    return impl_->p;
}
template <WallShape W, ContactModelType M>
const W& Dem<W, M>::walls() const {
    return impl_->walls;
}
template <WallShape W, ContactModelType M>
const M& Dem<W, M>::model() const {
    return impl_->model;
}
template <WallShape W, ContactModelType M>
const DrumMotion& Dem<W, M>::motion() const {
    return impl_->motion;
}
template <WallShape W, ContactModelType M>
const NeighbourList& Dem<W, M>::neighbours() const {
    return impl_->list;
}
template <WallShape W, ContactModelType M>
NeighbourList& Dem<W, M>::neighbours() {
    return impl_->list;
}
template <WallShape W, ContactModelType M>
const DemState<typename M::State>& Dem<W, M>::state() const {
    return impl_->state;
}
template <WallShape W, ContactModelType M>
DemStatistics Dem<W, M>::statistics() const {
    return impl_->statistics;
}
template <WallShape W, ContactModelType M>
void Dem<W, M>::restore(Particles particles, DemState<State> state) {
    if (particles.size() != impl_->p.size()) {
        throw core::ParameterError("restore: " + std::to_string(particles.size()) +
                                   " particles, the engine has " + std::to_string(impl_->p.size()));
    }
    dem_detail::check_species(particles, impl_->model.species());
    if (state.pair_state.size() != impl_->list.pairs()) {
        throw core::ParameterError("restore: " + std::to_string(state.pair_state.size()) +
                                   " contact states for the neighbour list's " +
                                   std::to_string(impl_->list.pairs()) + " pairs");
    }
    if (state.wall_memory.size() != particles.size()) {
        throw core::ParameterError("restore: wall contact states for " +
                                   std::to_string(state.wall_memory.size()) + " particles, not " +
                                   std::to_string(particles.size()));
    }
    for (std::size_t i = 0; i < state.wall_memory.size(); ++i) {
        const int used = state.wall_memory[i].used;
        if (used < 0 || used > WallMemory<State>::slots) {
            throw core::ParameterError("restore: particle " + std::to_string(i) + " has " +
                                       std::to_string(used) + " wall contacts (0 to " +
                                       std::to_string(WallMemory<State>::slots) + ")");
        }
    }
    impl_->p = std::move(particles);
    impl_->state = std::move(state);
    impl_->largest_growth =
        impl_->state.grown_radius.size() == impl_->p.radius.size() &&
                impl_->state.start_radius.size() == impl_->p.radius.size()
            ? (impl_->state.grown_radius - impl_->state.start_radius).cwiseAbs().maxCoeff()
            : 0.0;
    impl_->forget_walls();  // every wall queried until the next rebuild marks them again
    // The forces and torques were saved with the particles: recomputing them here would use
    // the velocities of the full step, not of the half step they came from, and advance the
    // springs twice.
}

}  // namespace peptkit::sim
