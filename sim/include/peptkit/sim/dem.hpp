// The DEM engine: spheres in a drum of any wall shape, moved by one contact law.
//
// One loop, written once (force_loop.hpp in src/), runs over the contact law and the wall
// shape (a WallShape: box_walls.hpp, section_drum.hpp, mesh_walls.hpp); Dem<W> is compiled once
// per wall shape (dem.cpp), like the scanner model's event loop over its geometries.
//
// A step of the velocity Verlet scheme (second order; the same for translation and rotation of
// spheres, whose inertia is isotropic):
//   v += dt/2 F/m, w += dt/2 T/I;  x += dt v  (z wrapped when periodic);
//   rebuild the neighbour list if needed; F, T at the new positions (velocities of the half
//   step in the dashpots, as LAMMPS's nve/sphere does); v += dt/2 F/m, w += dt/2 T/I.
// Forces: gravity, then every pair of the neighbour list in contact (each pair computed once,
// into its own slot; then gathered per particle in the list's fixed order), then each
// particle's wall contacts, all through LinearSpringDashpot. So the result is the same, bit for
// bit, on any number of threads, and the same for the same inputs on every run.
//
// Every few steps (and at every rebuild) positions are checked: a non-finite value or a
// particle outside the drum stops the run with a ParameterError naming the particle, the time
// and the position.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "peptkit/sim/contact_law.hpp"
#include "peptkit/sim/drum_motion.hpp"
#include "peptkit/sim/neighbour_list.hpp"
#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

struct DemConfig {
    ContactParameters contact;  // includes dt
    double friction = 0.5;
    double wall_friction = 0.5;
    DrumSpec motion_spec;  // omega, gravity, rotation mode
    double skin = 0.0;     // m; 0: a tenth of the largest diameter
};

// The tangential springs of one particle's wall contacts, kept by feature. A contact that moves
// on to a neighbouring feature (the next triangle of a mesh, a face to its edge) keeps its
// spring when the normals agree to within 25 degrees.
struct WallMemory {
    static constexpr int slots = 4;
    struct Slot {
        std::int64_t feature = -1;
        Vec3 normal = Vec3::Zero();
        ContactHistory history;
    };
    std::array<Slot, slots> slot;
    int used = 0;
};

// The state a checkpoint needs beyond the particles.
struct DemState {
    std::int64_t first_step = 0;  // time = (first_step + step) dt, never accumulated
    double time = 0.0;
    std::int64_t step = 0;
    std::vector<WallMemory> wall_memory;
    Eigen::VectorXd grown_radius;  // the radii at the end of growth (empty: no growth)
    double growth_start = 0.0, growth_end = 0.0;
    Eigen::VectorXd start_radius;
    double grown_since_build = 0.0;  // m, the largest growth of a radius since the last build
};

template <WallShape W>
class Dem {
  public:
    // The particles at time first_step dt; their forces are computed at once.
    Dem(W walls, Particles particles, const DemConfig& config, std::int64_t first_step = 0);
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
    const DrumMotion& motion() const;
    const NeighbourList& neighbours() const;
    NeighbourList& neighbours();
    const DemState& state() const;
    // Restores a checkpointed state: the particles (with their forces and torques, as saved),
    // the state; the neighbour list is restored through neighbours().restore().
    void restore(Particles particles, DemState state);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace peptkit::sim
