#include "peptkit/sim/dem.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "force_loop.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/section_drum.hpp"

namespace peptkit::sim {

namespace {

// Positions are checked this often, and at every rebuild of the neighbour list.
constexpr std::int64_t check_interval = 64;

std::string position_text(const Vec3& x) {
    return "(" + format_g(x.x() * 1e3) + ", " + format_g(x.y() * 1e3) + ", " +
           format_g(x.z() * 1e3) + ") mm";
}

}  // namespace

template <WallShape W>
struct Dem<W>::Impl {
    W walls;
    Particles p;
    DemConfig config;
    DrumMotion motion;
    LinearSpringDashpot law;
    NeighbourList list;
    DemState state;
    std::vector<PairSlot> slot;
    double dt, period;
    // Which particles may touch a wall before the next rebuild (mark_near_walls()); empty: all.
    std::vector<std::uint8_t> near_wall;
    double near_angle = 0.0, near_angle_limit = 0.0;  // rad, the drum's angle at the marking

    Impl(W w, Particles particles, const DemConfig& c, std::int64_t first_step)
        : walls(std::move(w)),
          p(std::move(particles)),
          config(c),
          motion(c.motion_spec),
          law(c.contact),
          list(c.skin > 0.0 ? c.skin : 0.2 * (p.size() ? p.radius.maxCoeff() : 1e-3)),
          dt(c.contact.dt),
          period(walls.periodic_length()) {
        state.first_step = first_step;
        state.time = static_cast<double>(first_step) * dt;
        state.wall_memory.assign(p.size(), WallMemory{});
        check_positions();
        build_list();
        forces(0.0);
    }

    ForceLoop<LinearSpringDashpot, W> loop() const {
        return {law, walls, motion, config.friction, config.wall_friction, period};
    }

    // Forces and torques at the present time, then the half kick half_step (0: none).
    void forces(double half_step) {
        if (!near_wall.empty() &&
            std::abs(motion.angle(state.time) - near_angle) > near_angle_limit) {
            near_wall.clear();  // the drum turned too far since the marking
        }
        loop().forces(p, list, slot, state.wall_memory, near_wall, state.time, half_step);
    }

    void build_list() {
        list.build(p.position, p.radius, period);
        mark_near_walls();
    }

    // Until the next rebuild a particle moves less than skin/2 from where it is now, and its
    // radius grows by less than skin/4 (step()); the drum (walls mode) turns under it by less
    // than skin/4 while near_angle_limit holds (forces()). So a particle with no wall contact
    // at radius r + skin (and a hair more, for rounding) cannot touch a wall until then, and
    // its wall query is skipped: the forces are the same as with every wall queried.
    // A mesh answers queries quickly only up to the largest particle radius (its cell grid;
    // mesh_walls.hpp): beyond it every triangle is scanned, so its particles are not marked.
    void mark_near_walls() {
        if constexpr (std::is_same_v<W, MeshWalls>) return;
        const auto n = static_cast<std::ptrdiff_t>(p.size());
        near_wall.resize(p.size());
        const double reach = list.skin() * (1.0 + 1e-6);
        const ZRotation to_drum = motion.to_drum(state.time);
        double axis_distance = 0.0;
#pragma omp parallel for schedule(static) \
    reduction(max                         \
              : axis_distance) if (n >= parallel_min_particles)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const Vec3 x = p.position.col(i);
            WallContacts found;
            walls.contacts(to_drum(x), p.radius[i] + reach, found);
            near_wall[static_cast<std::size_t>(i)] = found.size > 0 ? 1 : 0;
            axis_distance = std::max(axis_distance, std::hypot(x.x(), x.y()));
        }
        near_angle = motion.angle(state.time);
        // A turn by a moves a point at distance d from the axis by less than a d.
        near_angle_limit = motion.mode() == RotationMode::walls && axis_distance > 0.0
                               ? 0.25 * list.skin() / axis_distance * (1.0 - 1e-6)
                               : HUGE_VAL;
    }

    // The opening half kick and the drift; whether some particle moved too far for the list.
    bool kick_drift() {
        const auto n = static_cast<std::ptrdiff_t>(p.size());
        const double h = 0.5 * dt;
        const bool listed = list.builds() > 0 && list.particles() == p.size();
        int moved = listed ? 0 : 1;
#pragma omp parallel for schedule(static) reduction(| : moved) if (n >= parallel_min_particles)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            p.velocity.col(i) += (h * p.inv_mass[i]) * p.force.col(i);
            p.angular_velocity.col(i) += (h * p.inv_inertia[i]) * p.torque.col(i);
            p.position.col(i) += dt * p.velocity.col(i);
            if (period > 0.0) {
                double& z = p.position(2, i);
                z -= period * std::floor(z / period);
                if (z >= period) z -= period;  // -tiny wraps to period exactly
            }
            if (listed) moved |= list.moved_too_far(i, p.position.col(i)) ? 1 : 0;
        }
        return moved != 0;
    }

    void grow() {
        if (state.grown_radius.size() == 0) return;
        const double t = state.time;
        const double span = state.growth_end - state.growth_start;
        double s = span > 0.0 ? (t - state.growth_start) / span : 1.0;
        s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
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
                throw ParameterError(
                    "particle " + std::to_string(i) + " at t = " + format_g(state.time) +
                    " s has a non-finite position or velocity (position " + position_text(x) +
                    "); the time step may be too long for "
                    "the contact stiffness");
            }
            if (!walls.contains(motion.to_drum(state.time)(x))) {
                throw ParameterError("particle " + std::to_string(i) +
                                     " left the drum at t = " + format_g(state.time) + " s, at " +
                                     position_text(x) + " (drum frame " +
                                     position_text(motion.to_drum(state.time)(x)) +
                                     "); a shorter time step or a stiffer contact keeps it in");
            }
        }
    }

    void step() {
        const bool moved = kick_drift();
        ++state.step;
        state.time = static_cast<double>(state.first_step + state.step) * dt;
        grow();
        if (state.grown_since_build > 0.25 * list.skin() || moved) {
            check_positions();
            build_list();
            state.grown_since_build = 0.0;
        } else if (state.step % check_interval == 0) {
            check_positions();
        }
        forces(0.5 * dt);
    }
};

template <WallShape W>
Dem<W>::Dem(W walls, Particles particles, const DemConfig& config, std::int64_t first_step)
    : impl_(std::make_unique<Impl>(std::move(walls), std::move(particles), config, first_step)) {}
template <WallShape W>
Dem<W>::~Dem() = default;
template <WallShape W>
Dem<W>::Dem(Dem&&) noexcept = default;
template <WallShape W>
Dem<W>& Dem<W>::operator=(Dem&&) noexcept = default;

template <WallShape W>
void Dem<W>::grow_radii(Eigen::VectorXd final_radius, double t0, double t1) {
    if (final_radius.size() != impl_->p.radius.size()) {
        throw ParameterError("grow_radii: one final radius per particle");
    }
    impl_->state.start_radius = impl_->p.radius;
    impl_->state.grown_radius = std::move(final_radius);
    impl_->state.growth_start = t0;
    impl_->state.growth_end = t1;
}

template <WallShape W>
void Dem<W>::step() {
    impl_->step();
}
template <WallShape W>
void Dem<W>::run(std::int64_t steps) {
    for (std::int64_t s = 0; s < steps; ++s) impl_->step();
}
template <WallShape W>
double Dem<W>::time() const {
    return impl_->state.time;
}
template <WallShape W>
std::int64_t Dem<W>::steps() const {
    return impl_->state.step;
}
template <WallShape W>
double Dem<W>::dt() const {
    return impl_->dt;
}
template <WallShape W>
const Particles& Dem<W>::particles() const {
    return impl_->p;
}
template <WallShape W>
Particles& Dem<W>::particles() {
    return impl_->p;
}
template <WallShape W>
const W& Dem<W>::walls() const {
    return impl_->walls;
}
template <WallShape W>
const DrumMotion& Dem<W>::motion() const {
    return impl_->motion;
}
template <WallShape W>
const NeighbourList& Dem<W>::neighbours() const {
    return impl_->list;
}
template <WallShape W>
NeighbourList& Dem<W>::neighbours() {
    return impl_->list;
}
template <WallShape W>
const DemState& Dem<W>::state() const {
    return impl_->state;
}
template <WallShape W>
void Dem<W>::restore(Particles particles, DemState state) {
    impl_->p = std::move(particles);
    impl_->state = std::move(state);
    impl_->near_wall.clear();  // every wall queried until the next rebuild marks them again
    // The forces and torques were saved with the particles: recomputing them here would use
    // the velocities of the full step, not of the half step they came from, and advance the
    // springs twice.
}

template class Dem<BoxWalls>;
template class Dem<SectionDrum>;
template class Dem<MeshWalls>;

}  // namespace peptkit::sim
