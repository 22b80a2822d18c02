// The Letter's model of the kinetic energy in a drum of n-fold symmetry (González et al.,
// "Shaping Segregation: Convexity vs. concavity", the text around Fig. 3): the flowing layer's
// length goes as 1 / cos(theta), so
//
//     E(t) = A / cos^2(phi),   phi = (omega t - theta_0) reduced modulo 2 pi / n into
//                                    [-pi / n, pi / n),
//
// theta = omega t the drum's angle (t = 0 at the end of settling), n the order of the
// cross-section (a polygon {n} or a star {n/m}), A (J) the energy at the minimum of each period
// and theta_0 (rad, in [-pi / n, pi / n)) the angle of that minimum. The model is periodic with
// period 2 pi / n, continuous, with a cusp (its maximum, A / cos^2(pi / n)) halfway between two
// minima.
//
// The pole. 1 / cos^2 diverges at phi = +-pi / 2. Reducing theta alone modulo 2 pi / n into
// [0, 2 pi / n) and subtracting theta_0 afterwards, as the Letter's wording may be read, leaves
// theta - theta_0 anywhere in [-pi / n, 3 pi / n): for n = 5 up to 108 degrees, past the pole.
// Reducing theta - theta_0 itself, centred as above, keeps |phi| <= pi / n: 36 degrees for
// n = 5, where cos^2 >= cos^2(36 deg) = 0.65 and the model is at most 1.53 A. So the model is
// finite for every n >= 3 (cos^2(pi / n) >= 1/4); n = 2 reaches the pole at the period's edge and
// n < 2 has none: fit_cos2 refuses n < 3.
//
// The fit: least squares over A and theta_0, sum_i (E_i - E(t_i))^2, by GSL's
// gsl_multifit_nlinear (trust region, Levenberg-Marquardt) with the analytic Jacobian
//     dE/dA = sec^2(phi),   dE/dtheta_0 = -2 A sec^2(phi) tan(phi),
// started from the best of 96 values of theta_0 over the period, each with its optimal A
// (linear: A = sum E_i g_i / sum g_i^2, g = sec^2(phi)), so that it starts in the right valley.
// theta_0 is reduced into [-pi / n, pi / n) at the end. Standard errors: the square roots of the
// diagonal of s^2 (J^T J)^-1, s^2 = RSS / (N - 2), at the solution (independent, equal errors
// assumed: consecutive samples of a DEM's E(t) are correlated, so these are lower bounds there).
// Also: Pearson's r between the model and the data at the samples, and the residual RMS,
// sqrt(RSS / N).
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace peptkit::sim_analysis {

// The model, E at time t (s) for omega (rad/s), order n, A (J), theta_0 (rad).
double cos2_model(double t, double omega, int order, double amplitude, double theta0);
// phi of the model: omega t - theta_0 reduced into [-pi / n, pi / n).
double cos2_phase(double t, double omega, int order, double theta0);

struct Cos2Fit {
    double amplitude = 0.0, amplitude_error = 0.0;  // A, J
    double theta0 = 0.0, theta0_error = 0.0;        // rad
    double correlation = 0.0;                       // Pearson's r, model against data
    double rms = 0.0;                               // J
    std::size_t samples = 0;
    int iterations = 0;
    bool converged = false;  // false: the iteration limit was reached (the values are the last)
};

// The fewest samples fit_cos2 takes.
inline constexpr std::size_t min_fit_samples = 8;

// Fits E at times t (s). Throws ParameterError for order < 3 or omega <= 0, InputError (naming
// `what`) for fewer than min_fit_samples samples or a non-finite value.
Cos2Fit fit_cos2(std::span<const double> t, std::span<const double> e, double omega, int order,
                 const std::string& what);

}  // namespace peptkit::sim_analysis
