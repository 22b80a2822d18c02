// Scalar mixing indices of a binary system over the cells of a grid (cell_sums.hpp).
//
// Per cell c the amounts of the small (first) and large (second) species are m_S,c and m_L,c:
// a_s O_s,c for tracer time (O the species' occupancy normalised to its own total, a its volume
// share, as phi_S in derive_fields.hpp), the solid volumes V_s,c for snapshots. The cell's
// concentration is x_c = m_S,c / (m_S,c + m_L,c) = phi_S, its weight w_c = m_S,c + m_L,c.
// Over the cells used (w_c > 0 and at least min_samples crossings, summed over the species):
//   p    = sum m_S,c / sum w_c                      (the overall small fraction)
//   s^2  = sum w_c (x_c - p)^2 / sum w_c            (the weighted variance of x over cells)
//   s0^2 = p (1 - p)                                 (fully segregated)
//   sr^2 = p (1 - p) / n                             (a random mixture, n particles a cell)
//   Lacey index       M = (s0^2 - s^2) / (s0^2 - sr^2)
//                     (P. M. C. Lacey, J. Appl. Chem. 4 (1954) 257): 0 segregated, 1 random;
//   intensity of segregation I = s^2 / (p (1 - p))
//                     (P. V. Danckwerts, Appl. Sci. Res. A 3 (1952) 279): 1 segregated,
//                     about 1/n for a random mixture, 0 perfectly uniform.
// n, the number of particles in a cell (a "sample" of the mixture), is the caller's to state:
// it depends on the cell and particle sizes and the packing, not on the sums (for cells of
// volume V_c, solid fraction f and particle volume v_p, n = f V_c / v_p).
// The axial centre of mass of species s is z_s = sum_c w_s,c z_c / sum_c w_s,c (mm, z_c the
// cell centre, the raw weights of the species, every cell of the grid).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "peptkit/fields/cell_sums.hpp"

namespace peptkit::fields {

struct MixingOptions {
    // n of the Lacey index; 0: not stated, and the Lacey index is NaN. Otherwise > 1.
    double particles_per_sample = 0.0;
    std::uint64_t min_samples = 1;  // cells crossed fewer times are left out of p and s^2
};

struct MixingIndices {
    // NaN unless there are exactly two species and both were seen in the cells used.
    double lacey = 0.0;
    double intensity = 0.0;
    double small_fraction = 0.0;   // p
    double variance = 0.0;         // s^2
    double random_variance = 0.0;  // sr^2 (NaN without n)
    std::size_t cells_used = 0;
    std::vector<double> axial_centre;  // mm, per species; NaN for a species not in the grid
};

// ParameterError for particles_per_sample not 0 and not > 1 (or not finite).
MixingIndices mixing_indices(const CellSums& sums, const MixingOptions& options = {});

// The n of the Lacey index that snapshot sums (solid volume, summed over `frames` frames) give
// themselves: the particles in a cell with solid, on average over frames, i.e. the solid volume
// per frame in such cells over the mean particle volume (`particle_volume_sum` over
// `particles`, the particles of every frame counted). 0 when no cell has solid or there are no
// particles.
double snapshot_particles_per_cell(const CellSums& sums, std::size_t frames,
                                   double particle_volume_sum, double particles);

}  // namespace peptkit::fields
