// Velocities of a tracer at every location by a sliding-window local polynomial fit.
//
// For location i the `window` locations around it (i - h .. i + h, h = (window - 1) / 2; near
// the ends of the path the window is shifted to stay inside it, so it always holds `window`
// locations) are fitted, separately in x, y and z, by the least-squares polynomial of
// `degree` in the time measured from t_i:
//
//   x(t) ~ sum_{k=0..degree} c_k u^k,   u = (t - t_i) / s,   s = max_j |t_j - t_i| over the window,
//
// and the velocity at t_i is dx/dt = c_1 / s (mm/ms). Centring the time on t_i and scaling it to
// [-1, 1] keeps the small least-squares problem well conditioned whatever the times' magnitude;
// it is solved by GSL's Householder QR least squares (gsl_linalg_QR_decomp, then
// gsl_linalg_QR_lssolve for each coordinate; as accurate as the SVD of gsl_multifit_linear for
// these small full-rank problems, and twice as fast: bench_fields_velocity_fit). Times need not be
// equally spaced (PEPT locations are not); for equally spaced times this is the Savitzky-Golay
// derivative filter (A. Savitzky and M. J. E. Golay, Anal. Chem. 36 (1964) 1627-1639; P. A. Gorry,
// Anal. Chem. 62 (1990) 570-573 for the ends), the smoothing differentiator commonly used to get
// tracer velocities from noisy PEPT locations (which Parker et al., Nucl. Instrum. Methods A 326
// (1993) 592-607 locate).
//
// A path shorter than the window is fitted as a whole (window = its length, degree at most
// length - 1); a polynomial of degree d through a window reproduces any motion of degree <= d
// exactly. A window whose times take fewer distinct values than degree + 1 is fitted at the
// lower degree its times allow; with a single distinct time the velocity is 0 (counted).
#pragma once

#include <cstddef>
#include <vector>

#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

struct VelocityFitOptions {
    std::size_t window = 7;  // locations per fit: odd, >= 3
    std::size_t degree = 2;  // polynomial degree: >= 1, < window
    // Throws ParameterError naming the parameter (velocity window, velocity degree).
    void validate() const;
};

struct VelocityFitReport {
    std::size_t points = 0;      // velocities fitted
    std::size_t degenerate = 0;  // windows of one distinct time (velocity set to 0)
};

// Sets path.vx, vy, vz (replacing any there were) at every location.
VelocityFitReport fit_velocities(TracerPath& path, const VelocityFitOptions& options);
// Every path; in parallel (OpenMP), the result independent of the thread count.
VelocityFitReport fit_velocities(std::vector<TracerPath>& paths, const VelocityFitOptions& options);

}  // namespace peptkit::fields
