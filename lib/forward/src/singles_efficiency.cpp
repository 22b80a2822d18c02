// The singles efficiency of a detector, omega_h(p): the probability that one photon emitted
// isotropically at p interacts in the crystal of detector h, entering through its front face
// within the active area (geometry.hpp; the singles rates of count_rates.hpp are built on it).
//
// Flat head (ParallelPlates), at height h above the face plane (h > 0), the face's rectangle
// [x0 - px, x1 - px] x [y0 - py, y1 - py] taken about the foot point of p:
//     omega = integral of h / (4 pi r^3) (1 - exp(-mu T r / h)) dx dy,  r^2 = h^2 + x^2 + y^2
// (cos theta = h / r; the crystal path of a photon entering at angle theta is T / cos theta).
// The integrand peaks at the foot point over a width of about h, so each axis is cut at the
// foot point and then at h, 2h, 4h, ... from it, and every cell takes 8-point Gauss-Legendre
// nodes (the grid is the product of the two axes' nodes): a relative error below 1e-7 at any
// height (checked against the rectangle's analytic solid angle when mu T is large, and
// against a brute-force Monte Carlo, in tests/unit/forward/test_singles.cpp). About 256 evaluations
// at the centre of the Forte (a few microseconds), more near a face.
//
// Ring (Cylinder), inner face of radius R, crystal R..R+T, active length |z| <= L/2, the point
// p inside the ring: a direction of azimuth phi and cos theta = u crosses the inner face at the
// horizontal distance s(phi) = -b + sqrt(b^2 + R^2 - rho^2) (b = p_xy . (cos phi, sin phi)),
// at height z = p_z + s u / sqrt(1 - u^2), and passes through the crystal along
// c(phi) / sqrt(1 - u^2), c(phi) the horizontal chord s_{R+T}(phi) - s_R(phi). So
//     omega = 1 / (4 pi) integral dphi integral_{u1(phi)}^{u2(phi)} du
//             (1 - exp(-mu c(phi) / sqrt(1 - u^2))),
// with u1, u2 the exact limits of the active length (cot theta = (+-L/2 - p_z) / s):
// the trapezoid rule in phi (periodic and smooth: 64 nodes), two 8-point Gauss-Legendre cells
// in u. (Photons entering through the crystal's ends are not counted.)
#include <cmath>
#include <numbers>
#include <vector>

#include "peptkit/forward/geometry.hpp"

namespace peptkit::forward {

namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1] (positive half).
constexpr double gl_x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                            0.9602898564975363};
constexpr double gl_w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                            0.1012285362903763};

// Appends the nodes of [a, b] (8 of them) to `x` and `w`.
void add_cell(double a, double b, std::vector<double>& x, std::vector<double>& w) {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    for (int i = 0; i < 4; ++i) {
        x.push_back(c - h * gl_x[i]);
        w.push_back(h * gl_w[i]);
        x.push_back(c + h * gl_x[i]);
        w.push_back(h * gl_w[i]);
    }
}

// The nodes of [lo, hi] (0 <= lo < hi), cut at scale, 2 scale, 4 scale, ...
void add_graded(double lo, double hi, double scale, std::vector<double>& x,
                std::vector<double>& w) {
    double a = lo;
    double cut = scale;
    while (cut <= a) cut *= 2.0;
    while (cut < hi) {
        add_cell(a, cut, x, w);
        a = cut;
        cut *= 2.0;
    }
    add_cell(a, hi, x, w);
}

// The nodes of [a, b] in distance from 0 (the integrand depends on |x| only): cut at 0.
void add_axis(double a, double b, double scale, std::vector<double>& x, std::vector<double>& w) {
    if (!(b > a)) return;
    if (a >= 0.0) {
        add_graded(a, b, scale, x, w);
    } else if (b <= 0.0) {
        add_graded(-b, -a, scale, x, w);
    } else {
        add_graded(0.0, -a, scale, x, w);
        add_graded(0.0, b, scale, x, w);
    }
}

}  // namespace

double ParallelPlates::singles_efficiency(const Eigen::Vector3d& p, int head) const {
    const double h = head == 1 ? p_.separation - p.z() : p.z();
    if (!(h > 0.0)) return 0.0;
    thread_local std::vector<double> xs, xw, ys, yw;
    xs.clear();
    xw.clear();
    ys.clear();
    yw.clear();
    add_axis(p_.x0 - p.x(), x1_ - p.x(), h, xs, xw);
    add_axis(p_.y0 - p.y(), y1_ - p.y(), h, ys, yw);
    const double mu_t = p_.crystal.mu * p_.crystal.thickness;
    const double h2 = h * h, inv_h = 1.0 / h;
    double sum = 0.0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const double rx2 = h2 + xs[i] * xs[i];
        double row = 0.0;
        for (std::size_t j = 0; j < ys.size(); ++j) {
            const double r2 = rx2 + ys[j] * ys[j];
            const double r = std::sqrt(r2);
            row += yw[j] * (1.0 - std::exp(-mu_t * r * inv_h)) / (r2 * r);
        }
        sum += xw[i] * row;
    }
    return sum * h / (4.0 * std::numbers::pi);
}

double Cylinder::singles_efficiency(const Eigen::Vector3d& p, int) const {
    const double rho2 = p.x() * p.x() + p.y() * p.y();
    const double r2 = p_.radius * p_.radius;
    if (!(rho2 < r2)) return 0.0;
    const double o2 = outer_ * outer_;
    constexpr int n_phi = 64;
    const double dphi = 2.0 * std::numbers::pi / n_phi;
    double sum = 0.0;
    for (int k = 0; k < n_phi; ++k) {
        const double phi = (k + 0.5) * dphi;
        const double b = p.x() * std::cos(phi) + p.y() * std::sin(phi);
        const double s = -b + std::sqrt(b * b + r2 - rho2);
        const double chord = -b + std::sqrt(b * b + o2 - rho2) - s;
        const double w1 = (-half_length_ - p.z()) / s, w2 = (half_length_ - p.z()) / s;
        const double u1 = w1 / std::sqrt(1.0 + w1 * w1), u2 = w2 / std::sqrt(1.0 + w2 * w2);
        const double mu_c = p_.crystal.mu * chord;
        double inner = 0.0;
        for (int cell = 0; cell < 2; ++cell) {
            const double a = u1 + 0.5 * cell * (u2 - u1);
            const double c = a + 0.25 * (u2 - u1), hw = 0.25 * (u2 - u1);
            for (int i = 0; i < 4; ++i) {
                for (const double u : {c - hw * gl_x[i], c + hw * gl_x[i]}) {
                    inner += hw * gl_w[i] * (1.0 - std::exp(-mu_c / std::sqrt(1.0 - u * u)));
                }
            }
        }
        sum += inner;
    }
    return sum * dphi / (4.0 * std::numbers::pi);
}

}  // namespace peptkit::forward
