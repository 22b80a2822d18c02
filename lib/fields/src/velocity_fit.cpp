// Sliding-window local polynomial velocities with GSL's QR least squares (velocity_fit.hpp).
#include "peptkit/fields/velocity_fit.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"

namespace peptkit::fields {

namespace {

// GSL's default error handler aborts the process: its status codes are checked instead.
void gsl_errors_as_codes() {
    static std::once_flag once;
    std::call_once(once, [] { gsl_set_error_handler_off(); });
}

// The GSL objects of a fit of n points by p coefficients, reused from window to window.
class LocalFit {
  public:
    LocalFit() = default;
    LocalFit(const LocalFit&) = delete;
    LocalFit& operator=(const LocalFit&) = delete;
    ~LocalFit() { release(); }

    void resize(std::size_t n, std::size_t p) {
        if (n == n_ && p == p_) return;
        release();
        n_ = n;
        p_ = p;
        X_ = gsl_matrix_alloc(n, p);
        y_ = gsl_vector_alloc(n);
        c_ = gsl_vector_alloc(p);
        tau_ = gsl_vector_alloc(p);
        residual_ = gsl_vector_alloc(n);
        if (X_ == nullptr || y_ == nullptr || c_ == nullptr || tau_ == nullptr ||
            residual_ == nullptr) {
            release();
            throw std::bad_alloc();
        }
    }

    // The velocity (3 components) at t[i] from the n points of the window starting at `first`,
    // fitted at degree p - 1. Returns false for a window of a single distinct time.
    bool velocity_at(const TracerPath& path, std::size_t first, std::size_t i, double v[3]) {
        const double ti = path.t[i];
        double s = 0.0;
        for (std::size_t j = first; j < first + n_; ++j) s = std::max(s, std::abs(path.t[j] - ti));
        if (!(s > 0.0)) {
            v[0] = v[1] = v[2] = 0.0;
            return false;
        }
        for (std::size_t r = 0; r < n_; ++r) {
            const double u = (path.t[first + r] - ti) / s;
            double power = 1.0;
            for (std::size_t k = 0; k < p_; ++k) {
                gsl_matrix_set(X_, r, k, power);
                power *= u;
            }
        }
        check(gsl_linalg_QR_decomp(X_, tau_), "gsl_linalg_QR_decomp");
        const std::vector<double>* columns[3] = {&path.x, &path.y, &path.z};
        for (int a = 0; a < 3; ++a) {
            for (std::size_t r = 0; r < n_; ++r) gsl_vector_set(y_, r, (*columns[a])[first + r]);
            check(gsl_linalg_QR_lssolve(X_, tau_, y_, c_, residual_), "gsl_linalg_QR_lssolve");
            v[a] = gsl_vector_get(c_, 1) / s;
        }
        return true;
    }

  private:
    static void check(int status, const char* what) {
        if (status != GSL_SUCCESS) {
            throw std::runtime_error(std::string("velocity fit: ") + what + ": " +
                                     gsl_strerror(status));
        }
    }
    void release() {
        if (residual_ != nullptr) gsl_vector_free(residual_);
        if (tau_ != nullptr) gsl_vector_free(tau_);
        if (c_ != nullptr) gsl_vector_free(c_);
        if (y_ != nullptr) gsl_vector_free(y_);
        if (X_ != nullptr) gsl_matrix_free(X_);
        X_ = nullptr;
        y_ = c_ = tau_ = residual_ = nullptr;
        n_ = p_ = 0;
    }

    std::size_t n_ = 0, p_ = 0;
    gsl_matrix* X_ = nullptr;
    gsl_vector *y_ = nullptr, *c_ = nullptr, *tau_ = nullptr, *residual_ = nullptr;
};

// Distinct values among t[first, first + n) (sorted times: count the steps).
std::size_t distinct_times(const std::vector<double>& t, std::size_t first, std::size_t n) {
    std::size_t d = 1;
    for (std::size_t j = first + 1; j < first + n; ++j) d += t[j] != t[j - 1];
    return d;
}

// Velocities at points [begin, end) of `path` (whose vx, vy, vz are sized); returns the
// degenerate windows.
std::size_t fit_range(TracerPath& path, const VelocityFitOptions& o, std::size_t begin,
                      std::size_t end, LocalFit& fit, LocalFit& lower) {
    const std::size_t n = path.size();
    const std::size_t w = std::min(o.window, n);
    const std::size_t p = std::min(o.degree, w - 1) + 1;
    const std::size_t h = (o.window - 1) / 2;
    std::size_t degenerate = 0;
    fit.resize(w, p);
    for (std::size_t i = begin; i < end; ++i) {
        const std::size_t first = std::min(i > h ? i - h : 0, n - w);
        double v[3];
        const std::size_t d = distinct_times(path.t, first, w);
        bool ok = true;
        if (d >= p) {
            ok = fit.velocity_at(path, first, i, v);
        } else if (d >= 2) {
            lower.resize(w, d);
            ok = lower.velocity_at(path, first, i, v);
        } else {
            v[0] = v[1] = v[2] = 0.0;
            ok = false;
        }
        degenerate += ok ? 0 : 1;
        path.vx[i] = v[0];
        path.vy[i] = v[1];
        path.vz[i] = v[2];
    }
    return degenerate;
}

void size_velocities(TracerPath& path) {
    path.vx.assign(path.size(), 0.0);
    path.vy.assign(path.size(), 0.0);
    path.vz.assign(path.size(), 0.0);
}

}  // namespace

void VelocityFitOptions::validate() const {
    if (window < 3 || window % 2 == 0) {
        throw core::ParameterError(
            "velocity window: the window of a velocity fit must be an odd number of locations "
            ">= 3, got " +
            std::to_string(window));
    }
    if (degree < 1 || degree >= window) {
        throw core::ParameterError(
            "velocity degree: the degree of a velocity fit must be >= 1 and below the window (" +
            std::to_string(window) + "), got " + std::to_string(degree));
    }
}

VelocityFitReport fit_velocities(TracerPath& path, const VelocityFitOptions& options) {
    std::vector<TracerPath> one(1);
    one[0] = std::move(path);
    VelocityFitReport r;
    try {
        r = fit_velocities(one, options);
    } catch (...) {
        path = std::move(one[0]);
        throw;
    }
    path = std::move(one[0]);
    return r;
}

VelocityFitReport fit_velocities(std::vector<TracerPath>& paths,
                                 const VelocityFitOptions& options) {
    options.validate();
    gsl_errors_as_codes();
    // Work in chunks of at most `chunk` points of one path, so that one long path and many
    // short ones both spread over the threads; each point's fit depends only on the path.
    constexpr std::size_t chunk = 4096;
    struct Piece {
        std::size_t path, begin, end;
    };
    std::vector<Piece> pieces;
    VelocityFitReport report;
    for (std::size_t k = 0; k < paths.size(); ++k) {
        TracerPath& p = paths[k];
        const std::size_t n = p.size();
        size_velocities(p);
        report.points += n;
        if (n < 2) continue;  // a single location has no velocity: left at 0
        for (std::size_t b = 0; b < n; b += chunk) pieces.push_back({k, b, std::min(n, b + chunk)});
    }
    std::size_t degenerate = 0;
    std::exception_ptr failure;
    std::mutex failure_mutex;
#pragma omp parallel reduction(+ : degenerate)
    {
        LocalFit fit, lower;
#pragma omp for schedule(dynamic, 1)
        for (std::ptrdiff_t j = 0; j < static_cast<std::ptrdiff_t>(pieces.size()); ++j) {
            const Piece& q = pieces[static_cast<std::size_t>(j)];
            try {
                degenerate += fit_range(paths[q.path], options, q.begin, q.end, fit, lower);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
        }
    }
    if (failure) std::rethrow_exception(failure);
    report.degenerate = degenerate;
    return report;
}

}  // namespace peptkit::fields
