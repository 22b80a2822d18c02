#include "peptkit/sim_analysis/cos2_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim_analysis {

namespace {

struct FitData {
    std::span<const double> t, e;
    double omega;
    int order;
};

// x = (A, theta_0).
int residuals(const gsl_vector* x, void* data, gsl_vector* f) {
    const auto& d = *static_cast<const FitData*>(data);
    const double a = gsl_vector_get(x, 0), theta0 = gsl_vector_get(x, 1);
    for (std::size_t i = 0; i < d.t.size(); ++i)
        gsl_vector_set(f, i, cos2_model(d.t[i], d.omega, d.order, a, theta0) - d.e[i]);
    return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* data, gsl_matrix* j) {
    const auto& d = *static_cast<const FitData*>(data);
    const double a = gsl_vector_get(x, 0), theta0 = gsl_vector_get(x, 1);
    for (std::size_t i = 0; i < d.t.size(); ++i) {
        const double phi = cos2_phase(d.t[i], d.omega, d.order, theta0);
        const double c = std::cos(phi), sec2 = 1.0 / (c * c);
        gsl_matrix_set(j, i, 0, sec2);
        gsl_matrix_set(j, i, 1, -2.0 * a * sec2 * std::tan(phi));
    }
    return GSL_SUCCESS;
}

// theta_0 reduced into [-std::numbers::pi / n, std::numbers::pi / n).
double reduced(double theta0, int order) {
    const double period = 2.0 * std::numbers::pi / order, half = std::numbers::pi / order;
    double r = theta0 - period * std::floor((theta0 + half) / period);
    if (r >= half) r -= period;  // rounding at the upper edge
    return r;
}

}  // namespace

double cos2_phase(double t, double omega, int order, double theta0) {
    return reduced(omega * t - theta0, order);
}

double cos2_model(double t, double omega, int order, double amplitude, double theta0) {
    const double c = std::cos(cos2_phase(t, omega, order, theta0));
    return amplitude / (c * c);
}

Cos2Fit fit_cos2(std::span<const double> t, std::span<const double> e, double omega, int order,
                 const std::string& what) {
    if (order < 3) {
        throw core::ParameterError(
            "the order of the cross-section is " + std::to_string(order) +
            ": the model A / cos^2(phi) needs n >= 3 (with |phi| <= pi / n, n = 2 "
            "reaches its pole at 90 degrees)");
    }
    if (!(omega > 0.0) || !std::isfinite(omega)) {
        throw core::ParameterError("omega " + core::format_g(omega) +
                                   " rad/s: the model needs a drum turning at omega > 0");
    }
    if (t.size() != e.size() || e.size() < min_fit_samples) {
        throw core::InputError(what + ": " + core::counted(e.size(), "sample") +
                               "; the fit of A / cos^2 needs at least " +
                               std::to_string(min_fit_samples));
    }
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (!std::isfinite(e[i]) || !std::isfinite(t[i]))
            throw core::InputError(what + ": sample " + std::to_string(i) + " is not finite");
    }
    const std::size_t n = e.size();

    // The start: the best theta_0 of a grid over one period, with its optimal A.
    double best_a = 0.0, best_theta = 0.0, best_rss = std::numeric_limits<double>::infinity();
    double see = 0.0;
    for (double v : e) see += v * v;
    const int grid = 96;
    for (int k = 0; k < grid; ++k) {
        const double theta0 =
            -std::numbers::pi / order + (2.0 * std::numbers::pi / order) * k / grid;
        double sg = 0.0, sgg = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double c = std::cos(cos2_phase(t[i], omega, order, theta0));
            const double g = 1.0 / (c * c);
            sg += e[i] * g;
            sgg += g * g;
        }
        const double rss = see - sg * sg / sgg;
        if (rss < best_rss) {
            best_rss = rss;
            best_a = sg / sgg;
            best_theta = theta0;
        }
    }

    static std::once_flag once;
    std::call_once(once, [] { gsl_set_error_handler_off(); });
    FitData data{t, e, omega, order};
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residuals;
    fdf.df = jacobian;
    fdf.n = n;
    fdf.p = 2;
    fdf.params = &data;
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace* w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, 2);
    gsl_vector* x = gsl_vector_alloc(2);
    gsl_matrix* covar = gsl_matrix_alloc(2, 2);
    if (w == nullptr || x == nullptr || covar == nullptr) {
        if (covar != nullptr) gsl_matrix_free(covar);
        if (x != nullptr) gsl_vector_free(x);
        if (w != nullptr) gsl_multifit_nlinear_free(w);
        throw std::bad_alloc();
    }
    gsl_vector_set(x, 0, best_a);
    gsl_vector_set(x, 1, best_theta);
    int info = 0;
    int status = gsl_multifit_nlinear_init(x, &fdf, w);
    if (status == GSL_SUCCESS)
        status = gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 0.0, nullptr, nullptr, &info, w);
    if (status != GSL_SUCCESS && status != GSL_EMAXITER) {
        const std::string why = gsl_strerror(status);
        gsl_matrix_free(covar);
        gsl_vector_free(x);
        gsl_multifit_nlinear_free(w);
        throw core::InputError(what + ": the fit of A / cos^2 failed (" + why + ")");
    }
    Cos2Fit fit;
    fit.samples = n;
    fit.converged = status == GSL_SUCCESS;
    fit.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
    const gsl_vector* sol = gsl_multifit_nlinear_position(w);
    fit.amplitude = gsl_vector_get(sol, 0);
    fit.theta0 = reduced(gsl_vector_get(sol, 1), order);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar);
    double rss = 0.0;
    gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &rss);
    const double s2 = n > 2 ? rss / static_cast<double>(n - 2) : 0.0;
    fit.amplitude_error = std::sqrt(s2 * gsl_matrix_get(covar, 0, 0));
    fit.theta0_error = std::sqrt(s2 * gsl_matrix_get(covar, 1, 1));
    gsl_matrix_free(covar);
    gsl_vector_free(x);
    gsl_multifit_nlinear_free(w);
    fit.rms = std::sqrt(rss / static_cast<double>(n));

    // Pearson's r between the model and the data.
    double mm = 0.0, me = 0.0;
    std::vector<double> model(n);
    for (std::size_t i = 0; i < n; ++i) {
        model[i] = cos2_model(t[i], omega, order, fit.amplitude, fit.theta0);
        mm += model[i];
        me += e[i];
    }
    mm /= static_cast<double>(n);
    me /= static_cast<double>(n);
    double smm = 0.0, see2 = 0.0, sme = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        smm += (model[i] - mm) * (model[i] - mm);
        see2 += (e[i] - me) * (e[i] - me);
        sme += (model[i] - mm) * (e[i] - me);
    }
    fit.correlation = (smm > 0.0 && see2 > 0.0) ? sme / std::sqrt(smm * see2)
                                                : std::numeric_limits<double>::quiet_NaN();
    return fit;
}

}  // namespace peptkit::sim_analysis
