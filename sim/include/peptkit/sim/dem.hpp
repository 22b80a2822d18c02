// The DEM engine: spheres in a drum of any wall shape, moved by a contact model.
//
// One loop, written once (force_loop.hpp in src/), runs over the contact model (a ContactModel
// of parts, contact_model.hpp) and the wall shape (a WallShape: box_walls.hpp, section_drum.hpp,
// mesh_walls.hpp); Dem<W, M> is compiled once per wall shape and model (dem_linear.cpp,
// dem_hertz.cpp), like the scanner model's event loop over its geometries.
//
// A step of the velocity Verlet scheme (second order; the same for translation and rotation of
// spheres, whose inertia is isotropic):
//   v += dt/2 F/m, w += dt/2 T/I;  x += dt v  (z wrapped when periodic);
//   rebuild the neighbour list if needed; F, T at the new positions (velocities of the half
//   step in the dashpots and the Coriolis force, as LAMMPS's nve/sphere does); v += dt/2 F/m,
//   w += dt/2 T/I.
// Forces: gravity (and, if asked, the drum frame's centrifugal and Coriolis forces,
// drum_motion.hpp), then every pair of the neighbour list in contact (each pair computed once,
// into its own slot; then gathered per particle in the list's fixed order), then each
// particle's wall contacts, all through the one model. So the result is the same, bit for bit,
// on any number of threads, and the same for the same inputs on every run.
//
// The neighbour list (skin s) is rebuilt when, since its last build, the largest displacement of
// a particle plus the largest growth of a radius exceeds s/2: a pair left out at the build (gap
// > s) cannot then have closed its gap, whatever the growth (grow_radii()).
//
// Checks. Every step: a wall contact deeper than the particle's radius (its centre has gone
// through the wall) or a pair overlapping by more than the smaller radius (overlap_limit of
// them, 1 by default) stops the run with a
// ParameterError naming the particle, the time and the depth (the contact is too soft for the
// speeds, or the time step too long). Every 64 steps (and at every rebuild): a non-finite value,
// or a particle whose centre is outside the drum, stops it likewise. The largest overlaps met
// are kept (statistics()).
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "peptkit/sim/contact_model.hpp"
#include "peptkit/sim/drum_motion.hpp"
#include "peptkit/sim/neighbour_list.hpp"
#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

// The uniform linear law of the validation cases and tests: one t_c, e and mu_r for every pair
// (walls included), and the time step.
struct ContactParameters {
    double contact_time = 1e-4;  // s
    double restitution = 0.8;
    double rolling_friction = 0.0;
    double dt = 2e-6;  // s, the time step
};

// An engine with the uniform linear law: the contact parameters, the frictions, the motion.
struct DemConfig {
    ContactParameters contact;  // includes dt
    double friction = 0.5;
    double wall_friction = 0.5;
    DrumSpec motion_spec;        // omega, gravity, rotation mode
    double skin = 0.0;           // m; 0: a tenth of the largest diameter
    double overlap_limit = 1.0;  // as DemSettings
};

// What the engine needs besides its walls, particles and contact model.
struct DemSettings {
    double dt = 0.0;       // s
    DrumSpec motion_spec;  // omega, gravity, rotation mode
    double skin = 0.0;     // m; 0: a tenth of the largest diameter
    // In gravity mode: the drum frame's centrifugal and Coriolis forces (drum_motion.hpp).
    bool fictitious_forces = false;
    // The deepest contact a run tolerates, as a fraction of a radius (the checks below); a test
    // of the walls' answer to a centre pushed through them may lift it (HUGE_VAL: no limit).
    double overlap_limit = 1.0;
};

// The LinearModel of a DemConfig for particles of species 0 .. species - 1.
LinearModel uniform_linear_model(const DemConfig& config, int species);

// The states of one particle's wall contacts, kept by feature. A contact that moves on to a
// neighbouring feature (the next triangle of a mesh, a face to its edge) keeps its state when
// the normals agree to within 25 degrees.
template <class State>
struct WallMemory {
    static constexpr int slots = 4;
    struct Slot {
        std::int64_t feature = -1;
        Vec3 normal = Vec3::Zero();
        State state;
    };
    std::array<Slot, slots> slot;
    int used = 0;
};

// The state a checkpoint needs beyond the particles and the neighbour list.
template <class State>
struct DemState {
    std::int64_t first_step = 0;  // time = (first_step + step) dt, never accumulated
    double time = 0.0;
    std::int64_t step = 0;
    std::vector<State> pair_state;  // one per neighbour-list entry
    std::vector<WallMemory<State>> wall_memory;
    Eigen::VectorXd grown_radius;  // the radii at the end of growth (empty: no growth)
    double growth_start = 0.0, growth_end = 0.0;
    Eigen::VectorXd start_radius;
    double grown_since_build = 0.0;  // m, the largest growth of a radius since the last build
};

// The largest overlaps since the engine started, as fractions of a radius: of a wall contact
// (of the particle's radius) and of a pair (of the smaller radius).
struct DemStatistics {
    double largest_wall_overlap = 0.0;
    double largest_pair_overlap = 0.0;
};

template <WallShape W, ContactModelType M = LinearModel>
class Dem {
  public:
    using Model = M;
    using State = typename M::State;

    // The particles at time first_step dt; their forces are computed at once. Throws
    // ParameterError for a particle of a species the model has no parameters for.
    Dem(W walls, Particles particles, M model, const DemSettings& settings,
        std::int64_t first_step = 0);
    // The uniform linear law of a DemConfig.
    Dem(W walls, Particles particles, const DemConfig& config,
        std::int64_t first_step = 0) requires std::same_as<M, LinearModel>;
    ~Dem();
    Dem(Dem&&) noexcept;
    Dem& operator=(Dem&&) noexcept;

    // Radii grow linearly from their present values to `final_radius` between t0 and t1 (the
    // insertion of a dense bed at a reduced size; masses are those of the final radii).
    void grow_radii(Eigen::VectorXd final_radius, double t0, double t1);

    void step();
    void run(std::int64_t steps);

    double time() const;
    std::int64_t steps() const;
    double dt() const;
    const Particles& particles() const;
    Particles& particles();
    const W& walls() const;
    const M& model() const;
    const DrumMotion& motion() const;
    const NeighbourList& neighbours() const;
    NeighbourList& neighbours();
    const DemState<State>& state() const;
    DemStatistics statistics() const;
    // Restores a checkpointed state: the particles (with their forces and torques, as saved),
    // the state (one pair state per entry of the neighbour list, which is restored first through
    // neighbours().restore()). Throws ParameterError for states that do not match the list or
    // the particles, or a species out of the model's range.
    void restore(Particles particles, DemState<State> state);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace peptkit::sim
