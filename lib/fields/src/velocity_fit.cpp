// Sliding-window local polynomial velocities: the normal equations in plain double, GSL's QR
// least squares as the reference and the fallback (velocity_fit.hpp).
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

// The largest number of coefficients (degree + 1) the normal equations take; above it every
// window goes to QR.
constexpr std::size_t max_coefficients = 8;
// A pivot d_j of L D L^T below this fraction of G_jj sends the window to QR (velocity_fit.hpp).
constexpr double min_pivot_ratio = 1e-4;

// GSL's default error handler aborts the process: its status codes are checked instead.
void gsl_errors_as_codes() {
    static std::once_flag once;
    std::call_once(once, [] { gsl_set_error_handler_off(); });
}

// The n locations of a window, its columns from the first one, and the location c of the
// window whose velocity is fitted.
struct Window {
    const double *t, *x, *y, *z;
    std::size_t n, c;
};

Window window_of(const TracerPath& path, std::size_t first, std::size_t n, std::size_t i) {
    return {path.t.data() + first,
            path.x.data() + first,
            path.y.data() + first,
            path.z.data() + first,
            n,
            i - first};
}

// s = max_r |t_r - t_c| (ms), the scale of u: at an end of the window, the times being sorted
// (tracer_path.hpp).
inline double time_scale(const Window& w) {
    const double tc = w.t[w.c];
    return std::max(tc - w.t[0], w.t[w.n - 1] - tc);
}

// The GSL objects of a QR fit of n points by p coefficients, reused from window to window.
class QrFit {
  public:
    QrFit() = default;
    QrFit(const QrFit&) = delete;
    QrFit& operator=(const QrFit&) = delete;
    ~QrFit() { release(); }

    // The velocity (3 components) at t_c from the window, fitted by p coefficients (degree
    // p - 1).
    // s > 0 is the window's time_scale.
    void velocity(const Window& w, double s, std::size_t p, double v[3]) {
        resize(w.n, p);
        const double tc = w.t[w.c];
        for (std::size_t r = 0; r < n_; ++r) {
            const double u = (w.t[r] - tc) / s;
            double power = 1.0;
            for (std::size_t k = 0; k < p_; ++k) {
                gsl_matrix_set(X_, r, k, power);
                power *= u;
            }
        }
        check(gsl_linalg_QR_decomp(X_, tau_), "gsl_linalg_QR_decomp");
        const double* columns[3] = {w.x, w.y, w.z};
        for (int a = 0; a < 3; ++a) {
            for (std::size_t r = 0; r < n_; ++r) gsl_vector_set(y_, r, columns[a][r]);
            check(gsl_linalg_QR_lssolve(X_, tau_, y_, c_, residual_), "gsl_linalg_QR_lssolve");
            v[a] = gsl_vector_get(c_, 1) / s;
        }
    }

  private:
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

enum class Outcome { fitted, ill_conditioned };

// The velocity at t_c by the normal equations with p coefficients (P of them when P > 0, known
// at compile time so that the small loops unroll; otherwise `p_runtime`, <= max_coefficients);
// s > 0 is the window's time_scale. `u` holds n doubles of scratch. ill_conditioned: a pivot
// failed the test, `v` is not set. The divisions, whose latency chains the steps, are one per
// pivot (its reciprocal) and one for 1 / s.
template <std::size_t P>
Outcome normal_equations_velocity(const Window& w, double s, std::size_t p_runtime, double* u,
                                  double v[3]) {
    const std::size_t p = P > 0 ? P : p_runtime;
    const std::size_t n = w.n;
    const double tc = w.t[w.c];
    const double inv_s = 1.0 / s;
    // The power sums S_m = sum_r u_r^m, m = 0 .. 2p - 2: G_jk = S_{j+k}.
    double S[2 * max_coefficients - 1] = {};
    S[0] = static_cast<double>(n);
    for (std::size_t r = 0; r < n; ++r) {
        const double ur = (w.t[r] - tc) * inv_s;
        u[r] = ur;
        double power = ur;
        for (std::size_t m = 1; m + 1 < 2 * p; ++m) {
            S[m] += power;
            power *= ur;
        }
    }
    // G = L D L^T, L unit lower triangular (Golub and Van Loan, ch. 4), with the pivot test;
    // inv_d holds the reciprocals of the pivots.
    double L[max_coefficients][max_coefficients], inv_d[max_coefficients], d[max_coefficients];
    for (std::size_t j = 0; j < p; ++j) {
        double dj = S[2 * j];
        for (std::size_t k = 0; k < j; ++k) dj -= L[j][k] * L[j][k] * d[k];
        if (!(dj >= min_pivot_ratio * S[2 * j])) return Outcome::ill_conditioned;
        d[j] = dj;
        inv_d[j] = 1.0 / dj;
        for (std::size_t i = j + 1; i < p; ++i) {
            double g = S[i + j];
            for (std::size_t k = 0; k < j; ++k) g -= L[i][k] * L[j][k] * d[k];
            L[i][j] = g * inv_d[j];
        }
    }
    // a = G^-1 e_1: L z = e_1 (z_0 = 0, z_1 = 1), then L^T a = D^-1 z.
    double a[max_coefficients];
    a[0] = 0.0;
    a[1] = 1.0;
    for (std::size_t k = 2; k < p; ++k) {
        double zk = 0.0;
        for (std::size_t j = 1; j < k; ++j) zk -= L[k][j] * a[j];
        a[k] = zk;
    }
    for (std::size_t k = p; k-- > 0;) {
        double ak = a[k] * inv_d[k];
        for (std::size_t j = k + 1; j < p; ++j) ak -= L[j][k] * a[j];
        a[k] = ak;
    }
    // The weights w_r = sum_k a_k u_r^k (Horner), applied to the positions less x_c.
    const double xc = w.x[w.c], yc = w.y[w.c], zc = w.z[w.c];
    double vx = 0.0, vy = 0.0, vz = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
        double wr = a[p - 1];
        for (std::size_t k = p - 1; k-- > 0;) wr = wr * u[r] + a[k];
        vx += wr * (w.x[r] - xc);
        vy += wr * (w.y[r] - yc);
        vz += wr * (w.z[r] - zc);
    }
    v[0] = vx * inv_s;
    v[1] = vy * inv_s;
    v[2] = vz * inv_s;
    return Outcome::fitted;
}

// p = 3 (degree 2, the default) written out: the same L D L^T, arranged so that one division
// serves it. With d_0 = n, L_10 = S_1 / n, L_20 = S_2 / n,
//   d_1 = S_2 - L_10 S_1,   g = S_3 - L_10 S_2 (= L_21 d_1),   h = S_4 - L_20 S_2,
//   d_2 = h - g^2 / d_1,    e = d_1 d_2 = d_1 h - g^2,
// and G a = e_1 gives a_2 = -g / e, a_1 = h / e, a_0 = -(L_10 a_1 + L_20 a_2); the pivot test
// d_2 >= tau S_4 reads e >= tau S_4 d_1. The u are recomputed for the weights rather than
// stored.
Outcome normal_equations_velocity_3(const Window& w, double s, double v[3]) {
    const std::size_t n = w.n;
    const double tc = w.t[w.c];
    const double inv_s = 1.0 / s;
    double S1 = 0.0, S2 = 0.0, S3 = 0.0, S4 = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
        const double u = (w.t[r] - tc) * inv_s, u2 = u * u;
        S1 += u;
        S2 += u2;
        S3 += u2 * u;
        S4 += u2 * u2;
    }
    const double inv_n = 1.0 / static_cast<double>(n);
    const double L10 = S1 * inv_n, L20 = S2 * inv_n;
    const double d1 = S2 - L10 * S1;
    const double g = S3 - L10 * S2;
    const double h = S4 - L20 * S2;
    const double e = d1 * h - g * g;
    if (!(d1 >= min_pivot_ratio * S2 && e >= min_pivot_ratio * S4 * d1))
        return Outcome::ill_conditioned;
    const double inv_e = 1.0 / e;
    const double a2 = -g * inv_e, a1 = h * inv_e;
    const double a0 = -(L10 * a1 + L20 * a2);
    const double xc = w.x[w.c], yc = w.y[w.c], zc = w.z[w.c];
    double vx = 0.0, vy = 0.0, vz = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
        const double u = (w.t[r] - tc) * inv_s;
        const double wr = (a2 * u + a1) * u + a0;
        vx += wr * (w.x[r] - xc);
        vy += wr * (w.y[r] - yc);
        vz += wr * (w.z[r] - zc);
    }
    v[0] = vx * inv_s;
    v[1] = vy * inv_s;
    v[2] = vz * inv_s;
    return Outcome::fitted;
}

Outcome normal_equations_velocity(const Window& w, double s, std::size_t p, double* u,
                                  double v[3]) {
    switch (p) {
        case 2:
            return normal_equations_velocity<2>(w, s, p, u, v);
        case 3:
            return normal_equations_velocity_3(w, s, v);
        case 4:
            return normal_equations_velocity<4>(w, s, p, u, v);
        default:
            return normal_equations_velocity<0>(w, s, p, u, v);
    }
}

// Distinct values among t[first, first + n) (sorted times: count the steps).
std::size_t distinct_times(const std::vector<double>& t, std::size_t first, std::size_t n) {
    std::size_t d = 1;
    for (std::size_t j = first + 1; j < first + n; ++j) d += t[j] != t[j - 1];
    return d;
}

// What a thread keeps from window to window.
struct Workspace {
    QrFit full, lower;  // QR at the full degree, and at a lower one
    std::vector<double> u;
};

struct RangeCounts {
    std::size_t degenerate = 0, fallback = 0;
};

// Velocities at points [begin, end) of `path` (whose vx, vy, vz are sized).
RangeCounts fit_range(TracerPath& path, const VelocityFitOptions& o, std::size_t begin,
                      std::size_t end, Workspace& work) {
    const std::size_t n = path.size();
    const std::size_t w = std::min(o.window, n);
    const std::size_t p = std::min(o.degree, w - 1) + 1;
    const std::size_t h = (o.window - 1) / 2;
    const bool normal = o.method == VelocityFitMethod::normal_equations;
    work.u.resize(w);
    RangeCounts counts;
    for (std::size_t i = begin; i < end; ++i) {
        const std::size_t first = std::min(i > h ? i - h : 0, n - w);
        double v[3] = {0.0, 0.0, 0.0};
        const std::size_t d = distinct_times(path.t, first, w);
        const Window win = window_of(path, first, w, i);
        const double s = d >= 2 ? time_scale(win) : 0.0;
        if (s > 0.0) {
            const std::size_t q = std::min(d, p);  // coefficients the times allow
            Outcome outcome = Outcome::ill_conditioned;
            if (normal && q <= max_coefficients)
                outcome = normal_equations_velocity(win, s, q, work.u.data(), v);
            if (outcome == Outcome::ill_conditioned) {
                counts.fallback += normal ? 1 : 0;
                (q == p ? work.full : work.lower).velocity(win, s, q, v);
            }
        } else {
            ++counts.degenerate;  // a single distinct time
        }
        path.vx[i] = v[0];
        path.vy[i] = v[1];
        path.vz[i] = v[2];
    }
    return counts;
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
    std::vector<FitRange> ranges;
    ranges.reserve(paths.size());
    for (TracerPath& p : paths) ranges.push_back({&p, 0, p.size(), p.size()});
    return fit_velocities(ranges, options);
}

VelocityFitReport fit_velocities(std::span<const FitRange> ranges,
                                 const VelocityFitOptions& options) {
    options.validate();
    gsl_errors_as_codes();
    // Work in chunks of at most `chunk` points of one path, so that one long path and many
    // short ones both spread over the threads; each point's fit depends only on the path.
    constexpr std::size_t chunk = 4096;
    struct Piece {
        TracerPath* path;
        std::size_t begin, end, counted_end;
    };
    std::vector<Piece> pieces;
    VelocityFitReport report;
    for (const FitRange& r : ranges) {
        TracerPath& p = *r.path;
        const std::size_t n = p.size();
        if (r.begin > r.end || r.end > n || r.counted_end < r.begin || r.counted_end > r.end) {
            throw core::ParameterError("velocity fit: samples [" + std::to_string(r.begin) + ", " +
                                       std::to_string(r.end) + ") counted to " +
                                       std::to_string(r.counted_end) + " of a path of " +
                                       std::to_string(n));
        }
        size_velocities(p);
        report.points += r.counted_end - r.begin;
        if (n < 2) continue;  // a single location has no velocity: left at 0
        for (std::size_t b = r.begin; b < r.end; b += chunk) {
            const std::size_t e = std::min(r.end, b + chunk);
            pieces.push_back({&p, b, e, std::clamp(r.counted_end, b, e)});
        }
    }
    std::size_t degenerate = 0, fallback = 0;
    std::exception_ptr failure;
    std::mutex failure_mutex;
#pragma omp parallel reduction(+ : degenerate, fallback)
    {
        Workspace work;
#pragma omp for schedule(dynamic, 1)
        for (std::ptrdiff_t j = 0; j < static_cast<std::ptrdiff_t>(pieces.size()); ++j) {
            const Piece& q = pieces[static_cast<std::size_t>(j)];
            try {
                // The uncounted samples are fitted after the counted ones, in their own range.
                if (q.counted_end > q.begin) {
                    const RangeCounts c = fit_range(*q.path, options, q.begin, q.counted_end, work);
                    degenerate += c.degenerate;
                    fallback += c.fallback;
                }
                if (q.end > q.counted_end) fit_range(*q.path, options, q.counted_end, q.end, work);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
        }
    }
    if (failure) std::rethrow_exception(failure);
    report.degenerate = degenerate;
    report.fallback = fallback;
    return report;
}

}  // namespace peptkit::fields
