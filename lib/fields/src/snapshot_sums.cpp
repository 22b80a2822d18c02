// Solid volume of spheres per cell, and frames of particles into cell sums: the method is in
// snapshot_sums.hpp.
#include "peptkit/fields/snapshot_sums.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::fields {

namespace {

constexpr int max_nodes = 16;
constexpr double pi = std::numbers::pi;

// Gauss-Legendre nodes and weights on [-1, 1] for n = 1..max_nodes points: the roots of P_n
// by Newton's method from Tricomi's first guess, w = 2 / ((1 - x^2) P_n'(x)^2).
struct GaussRule {
    std::vector<double> x, w;
};

const GaussRule& gauss_rule(int n) {
    static const std::vector<GaussRule> rules = [] {
        std::vector<GaussRule> r(max_nodes + 1);
        for (int m = 1; m <= max_nodes; ++m) {
            for (int i = 0; i < m; ++i) {
                double x = std::cos(pi * (i + 0.75) / (m + 0.5));
                double dp = 1.0;
                for (int it = 0; it < 100; ++it) {
                    double p0 = 1.0, p1 = x;  // P_0, P_1
                    for (int k = 2; k <= m; ++k) {
                        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                        p0 = p1;
                        p1 = p2;
                    }
                    dp = m * (x * p1 - p0) / (x * x - 1.0);
                    const double dx = p1 / dp;
                    x -= dx;
                    if (std::abs(dx) < 1e-16) break;
                }
                r[m].x.push_back(x);
                r[m].w.push_back(2.0 / ((1.0 - x * x) * dp * dp));
            }
        }
        return r;
    }();
    return rules[static_cast<std::size_t>(n)];
}

// S(y) = integral from -r to y of sqrt(r^2 - t^2) dt, y in [-r, r].
double segment_integral(double r, double y) {
    const double s = std::sqrt(std::max(0.0, r * r - y * y));
    const double q = std::clamp(y / r, -1.0, 1.0);
    return 0.5 * (y * s + r * r * std::asin(q)) + 0.25 * pi * r * r;
}

// Q(u, v): the area of the disk of radius r centred at the origin with y < u and z < v.
double quadrant_area(double r, double u, double v) {
    if (!(r > 0.0) || u <= -r || v <= -r) return 0.0;
    const double uu = std::min(u, r);
    if (v >= r) return 2.0 * segment_integral(r, uu);
    // |v| < r: the chords |y| < w reach above and below v.
    const double w = std::sqrt(r * r - v * v);
    if (uu <= -w) return v >= 0.0 ? 2.0 * segment_integral(r, uu) : 0.0;
    const double m = std::min(uu, w);
    double q = v * (m + w) + segment_integral(r, m) - segment_integral(r, -w);  // chords [-s, v]
    if (v >= 0.0) {
        q += 2.0 * segment_integral(r, -w);  // full chords, y < -w
        if (uu > w) q += 2.0 * (segment_integral(r, uu) - segment_integral(r, w));  // y > w
    }
    return q;
}

struct Scratch {
    std::vector<double> breaks;
    std::vector<double> ey, ez;  // cell faces in y and z, relative to the centre
    std::vector<double> q;       // Q at the face pairs
    std::vector<double> vol;     // per cell of the sphere's box
};

double sphere_volumes(const Grid& g, const std::array<double, 3>& p, double radius, int nodes,
                      Scratch& sc, std::vector<std::pair<std::size_t, double>>& out) {
    const double total = 4.0 / 3.0 * pi * radius * radius * radius;
    const Bounds box = g.bounds();
    // The sphere's box clipped to the grid, and its cells.
    std::array<double, 3> lo, hi;
    std::array<std::size_t, 3> c0, c1;
    bool within = true;  // the sphere lies inside the grid
    for (int a = 0; a < 3; ++a) {
        lo[a] = std::max(p[a] - radius, box.lo[a]);
        hi[a] = std::min(p[a] + radius, box.hi[a]);
        if (!(lo[a] < hi[a])) return total;  // no overlap
        within = within && p[a] - radius >= box.lo[a] && p[a] + radius <= box.hi[a];
        const double h = g.spacing[a];
        const double last = static_cast<double>(g.shape[a] - 1);
        c0[a] =
            static_cast<std::size_t>(std::clamp(std::floor((lo[a] - g.origin[a]) / h), 0.0, last));
        c1[a] =
            static_cast<std::size_t>(std::clamp(std::floor((hi[a] - g.origin[a]) / h), 0.0, last));
        // A box ending on a face does not reach the next cell.
        if (c1[a] > c0[a] && g.origin[a] + static_cast<double>(c1[a]) * h >= hi[a]) --c1[a];
    }
    if (within && c0 == c1) {
        out.emplace_back(g.index(c0[0], c0[1], c0[2]), total);
        return 0.0;
    }
    const std::size_t ni = c1[0] - c0[0] + 1, nj = c1[1] - c0[1] + 1, nk = c1[2] - c0[2] + 1;
    const double r2 = radius * radius;

    // Faces relative to the centre: the outer ones are the grid's (or lie beyond the sphere).
    sc.ey.resize(nj + 1);
    sc.ez.resize(nk + 1);
    for (std::size_t j = 0; j <= nj; ++j) {
        sc.ey[j] = g.origin[1] + static_cast<double>(c0[1] + j) * g.spacing[1] - p[1];
    }
    for (std::size_t k = 0; k <= nk; ++k) {
        sc.ez[k] = g.origin[2] + static_cast<double>(c0[2] + k) * g.spacing[2] - p[2];
    }

    // Where A(x) is not smooth, and the faces in x, as angles theta (x = R sin theta relative to
    // the centre) within [lo, hi].
    auto angle = [&](double x) { return std::asin(std::clamp(x / radius, -1.0, 1.0)); };
    const double xa = lo[0] - p[0], xb = hi[0] - p[0];
    sc.breaks.clear();
    sc.breaks.push_back(angle(xa));
    sc.breaks.push_back(angle(xb));
    for (std::size_t i = 1; i < ni; ++i) {
        sc.breaks.push_back(
            angle(g.origin[0] + static_cast<double>(c0[0] + i) * g.spacing[0] - p[0]));
    }
    auto add_circle = [&](double d2) {  // r(x)^2 = d2
        if (d2 >= r2) return;
        const double x = std::sqrt(r2 - d2);
        if (x > xa && x < xb) sc.breaks.push_back(angle(x));
        if (-x > xa && -x < xb) sc.breaks.push_back(angle(-x));
    };
    for (double y : sc.ey) add_circle(y * y);
    for (double z : sc.ez) add_circle(z * z);
    for (double y : sc.ey) {
        for (double z : sc.ez) add_circle(y * y + z * z);
    }
    std::sort(sc.breaks.begin(), sc.breaks.end());

    sc.vol.assign(ni * nj * nk, 0.0);
    sc.q.resize((nj + 1) * (nk + 1));
    const GaussRule& rule = gauss_rule(nodes);
    for (std::size_t b = 0; b + 1 < sc.breaks.size(); ++b) {
        const double u = sc.breaks[b], v = sc.breaks[b + 1];
        if (!(v > u)) continue;
        const double half = 0.5 * (v - u), mid = 0.5 * (u + v);
        const double xm = p[0] + radius * std::sin(mid);
        std::size_t i = static_cast<std::size_t>(
            std::clamp(std::floor((xm - g.origin[0]) / g.spacing[0]), static_cast<double>(c0[0]),
                       static_cast<double>(c1[0])));
        i -= c0[0];
        for (std::size_t n = 0; n < rule.x.size(); ++n) {
            // x = R sin theta, r = R cos theta, dx = R cos theta dtheta.
            const double theta = mid + half * rule.x[n];
            const double r = radius * std::cos(theta);
            const double w = half * rule.w[n] * r;
            for (std::size_t j = 0; j <= nj; ++j) {
                for (std::size_t k = 0; k <= nk; ++k) {
                    sc.q[j * (nk + 1) + k] = quadrant_area(r, sc.ey[j], sc.ez[k]);
                }
            }
            double* slab = sc.vol.data() + i * nj * nk;
            for (std::size_t j = 0; j < nj; ++j) {
                for (std::size_t k = 0; k < nk; ++k) {
                    const double area = sc.q[(j + 1) * (nk + 1) + k + 1] -
                                        sc.q[j * (nk + 1) + k + 1] - sc.q[(j + 1) * (nk + 1) + k] +
                                        sc.q[j * (nk + 1) + k];
                    slab[j * nk + k] += w * area;
                }
            }
        }
    }
    if (within) {
        // The cells of a sphere inside the grid hold all of it: the quadrature's small error in
        // the total (that of integrating pi R^3 cos^3) is taken out.
        double sum = 0.0;
        for (double v : sc.vol) sum += v;
        if (sum > 0.0) {
            const double scale = total / sum;
            for (double& v : sc.vol) v *= scale;
        }
    }
    double inside = 0.0;
    for (std::size_t i = 0; i < ni; ++i) {
        for (std::size_t j = 0; j < nj; ++j) {
            for (std::size_t k = 0; k < nk; ++k) {
                const double v = sc.vol[(i * nj + j) * nk + k];
                if (!(v > 0.0)) continue;
                out.emplace_back(g.index(c0[0] + i, c0[1] + j, c0[2] + k), v);
                inside += v;
            }
        }
    }
    return within ? 0.0 : std::max(0.0, total - inside);
}

void check_nodes(int nodes) {
    if (nodes < 1 || nodes > max_nodes) {
        throw core::ParameterError("the quadrature nodes per piece must be 1 to " +
                                   std::to_string(max_nodes) + " (got " + std::to_string(nodes) +
                                   ")");
    }
}

void check_frame(const CellSums& sums, const ParticleFrame& f) {
    if (sums.kind != WeightKind::solid_volume) {
        throw core::ParameterError("add_snapshot: the cell sums are not of solid volume");
    }
    const std::size_t n = f.size();
    if (f.y.size() != n || f.z.size() != n || f.diameter.size() != n || f.species.size() != n) {
        throw core::ParameterError(
            "particle frame: " + std::to_string(n) + " x but " + std::to_string(f.y.size()) +
            " y, " + std::to_string(f.z.size()) + " z, " + std::to_string(f.diameter.size()) +
            " diameters, " + std::to_string(f.species.size()) + " species");
    }
    const bool vel = f.has_velocity();
    if (vel && !(f.vx.size() == n && f.vy.size() == n && f.vz.size() == n)) {
        throw core::ParameterError("particle frame: " + std::to_string(n) + " particles but " +
                                   std::to_string(f.vx.size()) + ", " +
                                   std::to_string(f.vy.size()) + ", " +
                                   std::to_string(f.vz.size()) + " vx, vy, vz");
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::string at = "particle frame, particle " + std::to_string(i) + ": ";
        if (!(std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.z[i]))) {
            throw core::ParameterError(at + "a position that is not finite");
        }
        if (!(f.diameter[i] > 0.0 && std::isfinite(f.diameter[i]))) {
            throw core::ParameterError(at + "the diameter must be a positive number of mm (got " +
                                       core::format_g(f.diameter[i]) + ")");
        }
        if (f.species[i] >= sums.species.size()) {
            throw core::ParameterError(at + "species " + std::to_string(f.species[i]) +
                                       ", but there are only " +
                                       core::counted(sums.species.size(), "species", "species"));
        }
        if (vel && !(std::isfinite(f.vx[i]) && std::isfinite(f.vy[i]) && std::isfinite(f.vz[i]))) {
            throw core::ParameterError(at + "a velocity that is not finite");
        }
    }
}

}  // namespace

double sphere_cell_volumes(const Grid& grid, const std::array<double, 3>& centre, double radius,
                           std::vector<std::pair<std::size_t, double>>& out, int quadrature_nodes) {
    check_nodes(quadrature_nodes);
    if (!(radius > 0.0 && std::isfinite(radius))) {
        throw core::ParameterError("a sphere's radius must be a positive number of mm (got " +
                                   core::format_g(radius) + ")");
    }
    Scratch sc;
    return sphere_volumes(grid, centre, radius, quadrature_nodes, sc, out);
}

std::vector<double> solid_fraction(const CellSums& sums, std::size_t frames) {
    if (sums.kind != WeightKind::solid_volume) {
        throw core::ParameterError("solid_fraction: the cell sums are not of solid volume");
    }
    if (frames == 0) throw core::ParameterError("solid_fraction: no frames");
    std::vector<double> f(sums.grid.cells(), 0.0);
    for (const SpeciesSums& s : sums.species) {
        for (std::size_t c = 0; c < f.size(); ++c) f[c] += s.weight[c];
    }
    const double inv = 1.0 / (static_cast<double>(frames) * sums.grid.cell_volume());
    for (double& v : f) v *= inv;
    return f;
}

void add_snapshot(CellSums& sums, const ParticleFrame& frame, const SnapshotOptions& options) {
    check_nodes(options.quadrature_nodes);
    check_frame(sums, frame);
    const std::size_t n = frame.size();
    const bool vel = frame.has_velocity();
    if (!vel && n > 0) sums.has_velocity = false;
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    constexpr std::size_t batch = 2048;
    std::vector<std::vector<std::pair<std::size_t, double>>> cells(std::min(n, batch));
    std::vector<double> outside(cells.size());
    for (std::size_t first = 0; first < n; first += batch) {
        const std::size_t count = std::min(batch, n - first);
#pragma omp parallel num_threads(threads)
        {
            Scratch sc;
#pragma omp for schedule(dynamic, 16)
            for (std::size_t q = 0; q < count; ++q) {
                const std::size_t i = first + q;
                cells[q].clear();
                outside[q] =
                    sphere_volumes(sums.grid, {frame.x[i], frame.y[i], frame.z[i]},
                                   0.5 * frame.diameter[i], options.quadrature_nodes, sc, cells[q]);
            }
        }
        for (std::size_t q = 0; q < count; ++q) {
            const std::size_t i = first + q;
            SpeciesSums& s = sums.species[frame.species[i]];
            const double r = 0.5 * frame.diameter[i];
            s.weight_total += 4.0 / 3.0 * pi * r * r * r;
            s.weight_outside += outside[q];
            double v[3] = {0.0, 0.0, 0.0}, speed = 0.0;
            if (vel) {
                v[0] = frame.vx[i], v[1] = frame.vy[i], v[2] = frame.vz[i];
                speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            }
            for (const auto& [c, vol] : cells[q]) {
                s.weight[c] += vol;
                s.velocity_sum[3 * c] += vol * v[0];
                s.velocity_sum[3 * c + 1] += vol * v[1];
                s.velocity_sum[3 * c + 2] += vol * v[2];
                s.speed_sum[c] += vol * speed;
                ++s.samples[c];
            }
        }
    }
}

}  // namespace peptkit::fields
