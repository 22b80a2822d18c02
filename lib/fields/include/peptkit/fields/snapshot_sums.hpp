// Cell sums of solid volume (cell_sums.hpp, WeightKind::solid_volume) from frames of all the
// particles of a simulation: the Eulerian fields a tracer's time averages should converge to.
//
// Every particle is a sphere of centre p and radius R = d / 2 (mm). The volume of the sphere in
// a cell [x0, x1] x [y0, y1] x [z0, z1] is
//   V_c = integral over x in [x0, x1] of A(x) dx,
// A(x) the area of the disk of radius r(x) = sqrt(R^2 - (x - p_x)^2) inside the rectangle
// [y0, y1] x [z0, z1], which is exact in closed form: with Q(u, v) the area of the disk centred
// at the origin below u in y and below v in z, built from the circular-segment integral
//   S(y) = integral from -r to y of sqrt(r^2 - t^2) dt = (y sqrt(r^2 - y^2) + r^2 asin(y / r)) / 2
//          + pi r^2 / 4,
// the rectangle's area is Q(y1, z1) - Q(y0, z1) - Q(y1, z0) + Q(y0, z0) (relative to the
// centre). The x integral is by Gauss-Legendre quadrature in the angle theta, x - p_x = R sin
// theta (so r = R cos theta and dx = R cos theta dtheta are smooth up to the sphere's ends), on
// the pieces between the cell faces in x and the angles where A is not smooth: where the
// disk's edge meets a face in y or z (r = |y_e - p_y|, |z_e - p_z|) or an edge of the cells
// (r^2 = (y_e - p_y)^2 + (z_e - p_z)^2). There A has a (theta - theta_b)^(3/2) kink, so the
// error falls as about n^-5 with the nodes n per piece: with the default 8, about 1e-5 of the
// volume cut off by a face (the unit test measures it against closed forms: caps, octants, a
// lattice). The cells of a sphere inside the grid are scaled to add up to (4/3) pi R^3
// exactly; a sphere within one cell gives it its whole volume without quadrature.
//
// Per cell and species, summed over particles and frames: weight += V_c (mm^3), velocity_sum
// += V_c v, speed_sum += V_c |v| (v the particle's velocity, when the frame has them),
// samples += 1 per particle reaching the cell; weight_total += (4/3) pi R^3, and what lies
// outside the grid goes to weight_outside. A frame without velocities marks the sums as
// having none (CellSums::has_velocity).
//
// Threads (OpenMP) compute the particles' cell volumes; they are added to the sums in the
// order of the particles, so the sums are the same for any number of threads.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "peptkit/fields/cell_sums.hpp"
#include "peptkit/fields/grid.hpp"
#include "peptkit/fields/particle_frame.hpp"

namespace peptkit::fields {

struct SnapshotOptions {
    int quadrature_nodes = 8;  // Gauss-Legendre nodes per piece, 1..16
    int threads = 0;           // OpenMP threads; 0: the OpenMP default
};

// The volume (mm^3) of the sphere of `centre` and `radius` (mm) in each cell of `grid` it
// reaches, as (flat cell index, volume) in increasing cell order, appended to `out`. Returns
// the volume outside the grid.
double sphere_cell_volumes(const Grid& grid, const std::array<double, 3>& centre, double radius,
                           std::vector<std::pair<std::size_t, double>>& out,
                           int quadrature_nodes = 8);

// The solid (volume) fraction of each cell averaged over `frames` frames: the solid volume of
// all species in the cell / (frames * the cell's volume). On a projection or profile
// (projection.hpp) the cell is the whole column, so this is the depth-averaged fraction.
// ParameterError for frames == 0 or sums not of solid volume.
std::vector<double> solid_fraction(const CellSums& sums, std::size_t frames);

// Adds one frame to `sums` (kind solid_volume). ParameterError, naming the particle, for
// columns of different lengths, a species the sums do not have, a diameter that is not a
// positive number, positions or velocities that are not finite; `sums` is then unchanged.
void add_snapshot(CellSums& sums, const ParticleFrame& frame, const SnapshotOptions& options = {});

}  // namespace peptkit::fields
