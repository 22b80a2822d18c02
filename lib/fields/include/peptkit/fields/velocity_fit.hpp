// Velocities of a tracer at every location by a sliding-window local polynomial fit.
//
// For location i the `window` locations around it (i - h .. i + h, h = (window - 1) / 2; near
// the ends of the path the window is shifted to stay inside it, so it always holds `window`
// locations) are fitted, separately in x, y and z, by the least-squares polynomial of
// `degree` in the time measured from t_i:
//
//   x(t) ~ sum_{k=0..degree} c_k u^k,   u = (t - t_i) / s,   s = max_j |t_j - t_i| over the window,
//
// (the times being sorted, s is taken at an end of the window) and the velocity at t_i is
// dx/dt = c_1 / s (mm/ms). Centring the time on t_i and scaling it to [-1, 1] keeps the small
// least-squares problem well conditioned whatever the times' magnitude.
// Times need not be equally spaced (PEPT locations are not); for equally spaced times this is the
// Savitzky-Golay derivative filter (A. Savitzky and M. J. E. Golay, Anal. Chem. 36 (1964)
// 1627-1639; P. A. Gorry, Anal. Chem. 62 (1990) 570-573 for the ends), the smoothing
// differentiator commonly used to get tracer velocities from noisy PEPT locations (which Parker
// et al., Nucl. Instrum. Methods A 326 (1993) 592-607 locate).
//
// How it is solved (method normal_equations, the default): by the normal equations of the
// window's n points and p = degree + 1 coefficients, in plain double,
//
//   G a = e_1,   G_jk = sum_r u_r^(j+k)   (j, k = 0 .. p-1; a Hankel matrix of power sums),
//   w_r = sum_k a_k u_r^k / s,   dx/dt = sum_r w_r (x_r - x_i)   (and so for y and z),
//
// since c = G^-1 X^T x (X_rk = u_r^k) and only c_1 = e_1^T G^-1 X^T x is needed: a = G^-1 e_1 is
// found once per window and serves the three coordinates, whose velocities are then one dot
// product each with the weights w (the uneven-spacing Savitzky-Golay derivative weights;
// subtracting x_i, which leaves c_1 unchanged as sum_r w_r = 0, keeps the positions' magnitude
// out of the rounding). G is factored as L D L^T (Cholesky without square roots), with one
// reciprocal per pivot; for degree 2 (the default) the same factorisation is written out so
// that a single division serves it (velocity_fit.cpp). On one core this is some 20 times
// faster than GSL's QR (bench_fields_velocity_fit).
//
// The fallback: the normal equations square the condition number of the least-squares problem
// (G. H. Golub and C. F. Van Loan, Matrix Computations, 4th ed., 2013, sec. 5.3; N. J. Higham,
// Accuracy and Stability of Numerical Algorithms, 2nd ed., 2002, ch. 20), so a window whose
// powers of u are nearly dependent is fitted by GSL's Householder QR least squares instead
// (gsl_linalg_QR_decomp, then gsl_linalg_QR_lssolve for each coordinate), the backward-stable
// reference. The test: a pivot d_j of L D L^T below 1e-4 of its diagonal entry G_jj. The ratio
// d_j / G_jj is sin^2 of the angle between the column u^j of X and the span of the lower powers
// (d_j is that column's squared distance from the span, G_jj its squared length), so the test
// is independent of the scaling and catches times clustered so tightly that the polynomial is
// barely determined. The error of the normal equations grows about as 1e-15 / (the smallest
// ratio): at the threshold it is some 2e-11 of the velocity, so above it the two methods agree
// to 1e-9 (checked against exact rational arithmetic on random windows of 2 to 8 coefficients,
// and against QR in tests/unit/fields/test_velocity_fit.cpp). For evenly spaced times the
// smallest ratio is 0.03 at degree 2 and 0.003 at degree 3 (at the ends of a path, where u runs
// over [0, 1]; 0.4 and 0.14 in the middle), so PEPT times rarely fall back there (none of 2
// million locations with exponentially distributed spacings did, nor evenly jittered ones); at
// degree 4 the ends are near the threshold (2e-4), from degree 5 they fall back, and the middle
// from degree 7 or 8. Degrees over 7 always use QR. Each QR fit of this method is counted
// (VelocityFitReport::fallback). Method qr fits every window by QR (the reference, for the
// tests and benchmarks).
//
// A path shorter than the window is fitted as a whole (window = its length, degree at most
// length - 1); a polynomial of degree d through a window reproduces any motion of degree <= d
// exactly. A window whose times take fewer distinct values than degree + 1 is fitted at the
// lower degree its times allow; with a single distinct time the velocity is 0 (counted). Each
// location's velocity depends only on its window: the results do not depend on the thread count.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

enum class VelocityFitMethod {
    normal_equations,  // L D L^T of the normal equations, QR where they are ill-conditioned
    qr,                // GSL's Householder QR for every window (the reference)
};

struct VelocityFitOptions {
    std::size_t window = 7;  // locations per fit: odd, >= 3
    std::size_t degree = 2;  // polynomial degree: >= 1, < window
    VelocityFitMethod method = VelocityFitMethod::normal_equations;
    // Throws ParameterError naming the parameter (velocity window, velocity degree).
    void validate() const;
};

struct VelocityFitReport {
    std::size_t points = 0;      // velocities fitted
    std::size_t degenerate = 0;  // windows of one distinct time (velocity set to 0)
    std::size_t fallback = 0;    // normal_equations: windows fitted by QR instead (see above)
};

// Sets path.vx, vy, vz (replacing any there were) at every location.
VelocityFitReport fit_velocities(TracerPath& path, const VelocityFitOptions& options);
// Every path; in parallel (OpenMP), the result independent of the thread count.
VelocityFitReport fit_velocities(std::vector<TracerPath>& paths, const VelocityFitOptions& options);

// Samples [begin, end) of a path, whose windows are those of the whole path (so a piece of a
// path with enough context, path_piece.hpp, gets the whole path's velocities there); the report
// counts those before `counted_end` (<= end; a sample two pieces share is counted once).
struct FitRange {
    TracerPath* path = nullptr;
    std::size_t begin = 0, end = 0, counted_end = 0;
};
// Sets vx, vy, vz of each range's path (sized to the path, 0 outside the ranges; a path must
// not appear twice) at the samples of its range; in parallel as above.
VelocityFitReport fit_velocities(std::span<const FitRange> ranges,
                                 const VelocityFitOptions& options);

}  // namespace peptkit::fields
