// The set-up of the direction samplers (direction_sampler.hpp), run once per chunk of time and
// tracer: the flat crystal's interaction-probability table, and the plane-grid sampler's cells,
// their weights, blur windows and truncation factors; with the look-ups the tests use.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "direction_sampler.hpp"

namespace peptkit::forward {

namespace {

template <std::size_t N>
using Edges = std::array<double, N + 1>;

// The edges of the columns over [e0, e1] (the area widened by the range margins), with
// `rim` columns over each blur band beyond it, their windows and window probabilities
// (of the normal truncated at `tail`).
template <std::size_t N>
void lay_out(Edges<N>& e, std::array<DeviateWindow, N>& win, std::array<double, N>& phi, double e0,
             double e1, double band, bool windows, double sigma, double tail) {
    constexpr int rim = PlaneGridSampler::rim;
    constexpr int inner = static_cast<int>(N) - 2 * rim;
    const double step = band / rim;
    for (int k = 0; k <= rim; ++k) {
        e[k] = e0 - band + k * step;
        e[N - k] = e1 + band - k * step;
    }
    for (int k = 1; k < inner; ++k) e[rim + k] = e0 + (e1 - e0) * k / inner;
    const double norm = std::erf(tail / M_SQRT2);
    for (std::size_t k = 0; k < N; ++k) {
        win[k] = DeviateWindow{};
        phi[k] = 1.0;
    }
    if (!windows) return;
    for (int k = 0; k < rim; ++k) {
        // Column k lies at least delta = e0 - (its upper edge) beyond the edge.
        const double lo = (e0 - e[k + 1]) / sigma;
        win[k].lo = lo;
        win[N - 1 - k].hi = -lo;
        const double p = 0.5 * (norm - std::erf(lo / M_SQRT2)) / norm;
        phi[k] = phi[N - 1 - k] = p;
    }
}

// Whether a + k (a - q) for a in [a0, a1], q in [q0, q1], k in [k0, k1] >= 0 can fall in
// [lo, hi]: it increases with a, decreases with q and is linear in k, so its extremes are
// at (a0, q1) and (a1, q0) with k at an end.
bool image_meets(double a0, double a1, double q0, double q1, double k0, double k1, double lo,
                 double hi) {
    const double mn = std::min(a0 + k0 * (a0 - q1), a0 + k1 * (a0 - q1));
    const double mx = std::max(a1 + k0 * (a1 - q0), a1 + k1 * (a1 - q0));
    return mx >= lo && mn <= hi;
}

}  // namespace

void SamplerParams::tabulate_flat(const Crystal& crystal) {
    flat_pmax[0] = 1.0;
    for (int j = 1; j < levels; ++j) {
        flat_pmax[j] = crystal.interaction_probability(crystal.thickness * levels / j);
    }
}

void PlaneGridSampler::prepare(const ParallelPlates& g, const Box3& box, const SamplerParams& sp) {
    const auto& p = g.params();
    const double T = p.crystal.thickness;
    const double S = p.separation;
    separation_ = S;
    // The annihilation points lie within point_margin of the box (of tracer positions).
    Box3 ga = box;
    ga.grow(sp.point_margin);
    fallback_ = !(ga.lo.z() > 1e-3 && ga.hi.z() < S - 1e-3);
    if (fallback_) {
        band_.prepare(g, box, sp);
        return;
    }
    const double ax0 = p.x0, ax1 = p.x0 + p.width, ay0 = p.y0, ay1 = p.y0 + p.height;
    // The area widened by the blur; and by the parallax bound T tan(theta_max) only if the
    // foot print of the annihilation points leaves it: from a foot point inside that convex
    // region, parallax moves an interaction away from the foot, so a line crossing the face
    // outside the region is never recorded.
    const double bx0 = ax0 - sp.blur_margin, bx1 = ax1 + sp.blur_margin;
    const double by0 = ay0 - sp.blur_margin, by1 = ay1 + sp.blur_margin;
    const bool foot_inside =
        ga.lo.x() >= bx0 && ga.hi.x() <= bx1 && ga.lo.y() >= by0 && ga.hi.y() <= by1;
    // Directions are drawn from the tracer position p, not from the annihilation point
    // a = p + o (|o| <= R = point_margin along each axis): the direction is independent of
    // o, so it is still isotropic from a. A line from a crossing the face at X crosses it
    // from p within R (1 + |d_x / d_z|) of X along x (and so for y), so the region is
    // widened by that along each axis, the slope bounded by the farthest point of the
    // region from the annihilation box over its lowest height.
    const double R = sp.point_margin;
    double margin_x[2], margin_y[2];
    for (int plane = 0; plane < 2; ++plane) {
        const double hmin = plane == 0 ? ga.lo.z() : S - ga.hi.z();
        const double far_x = std::max(bx1 - ga.lo.x(), ga.hi.x() - bx0);
        const double far_y = std::max(by1 - ga.lo.y(), ga.hi.y() - by0);
        const double parallax =
            foot_inside ? 0.0 : T * std::sqrt(far_x * far_x + far_y * far_y) / hmin;
        const double slope_x = (far_x + parallax) / hmin, slope_y = (far_y + parallax) / hmin;
        margin_x[plane] = parallax + (R > 0.0 ? R * (1.0 + slope_x) : 0.0);
        margin_y[plane] = parallax + (R > 0.0 ? R * (1.0 + slope_y) : 0.0);
    }
    // Blur windows. If every annihilation point lies over the active area itself, parallax
    // moves an interaction outwards from its crossing, so a line crossing a face at least
    // delta beyond an edge (from the annihilation point: delta less the range widening
    // from p) is only recorded if the blur along that axis brings it back by delta or more.
    // The rim columns span the blur band beyond the widened edge, so delta is known for
    // each; the others get no window.
    const bool windows = sp.blur_sigma > 0.0 && ga.lo.x() >= ax0 && ga.hi.x() <= ax1 &&
                         ga.lo.y() >= ay0 && ga.hi.y() <= ay1;
    const double tail = sp.blur_sigma > 0.0 ? sp.blur_margin / sp.blur_sigma : 0.0;
    std::array<double, 2 * cells> w_with{}, w_without{};
    for (int plane = 0; plane < 2; ++plane) {
        const double z = plane == 0 ? 0.0 : S;
        const double hmin = plane == 0 ? box.lo.z() : S - box.hi.z();
        const double hmax = plane == 0 ? box.hi.z() : S - box.lo.z();
        const double mx = margin_x[plane], my = margin_y[plane];
        PlaneGrid& pg = grid_[plane];
        pg.z = z;
        lay_out(pg.xs, pg.wx, pg.phix, ax0 - mx, ax1 + mx, sp.blur_margin, windows, sp.blur_sigma,
                tail);
        lay_out(pg.ys, pg.wy, pg.phiy, ay0 - my, ay1 + my, sp.blur_margin, windows, sp.blur_sigma,
                tail);
        bound_medium(sp, box, ga, plane, pg);
        // Photon A crosses the other face at a + k (a - q), k = h_other / h in [kmin, kmax]
        // if exactly back to back; a tilt by at most delta moves that crossing by at most
        // h_other delta / cos^2 (cos >= the cell's smallest |cos theta| - delta). Cells
        // whose image misses the other face's widened area get no weight for trues.
        const double kmin = (S - hmax) / hmax, kmax = (S - hmin) / hmin;
        for (int j = 0; j < ny; ++j) {
            const double cy0 = pg.ys[j], cy1 = pg.ys[j + 1];
            // Nearest and farthest lateral distances between the cell and the box.
            const double gy = std::max({0.0, cy0 - box.hi.y(), box.lo.y() - cy1});
            const double fy = std::max(cy1 - box.lo.y(), box.hi.y() - cy0);
            for (int i = 0; i < nx; ++i) {
                const int c = j * nx + i;
                const double cx0 = pg.xs[i], cx1 = pg.xs[i + 1];
                const double gx = std::max({0.0, cx0 - box.hi.x(), box.lo.x() - cx1});
                const double fx = std::max(cx1 - box.lo.x(), box.hi.x() - cx0);
                const double rho2 = gx * gx + gy * gy;
                // h / (h^2 + rho^2)^(3/2) rises up to h = rho / sqrt(2) and falls after
                // it, so its largest value over [hmin, hmax] is at that h clamped.
                const double h = std::clamp(std::sqrt(0.5 * rho2), hmin, hmax);
                const double q = h * h + rho2;
                const double fmax = h / (q * std::sqrt(q));
                pg.fmax[c] = fmax;
                const double cmin = hmin / std::sqrt(hmin * hmin + fx * fx + fy * fy);
                const double pb = sp.flat_pmax_at(cmin);
                const double pa = sp.flat_pmax_at(cmin - sp.acol_slack);
                pg.pmax_b[c] = pb;
                pg.pmax_a[c] = pa;
                const double ct = cmin - sp.acol_slack;
                const double tilt = ct > 0.0 ? (S - hmin) * sp.acol_slack / (ct * ct)
                                             : std::numeric_limits<double>::infinity();
                const double mox = margin_x[1 - plane] + tilt;
                const double moy = margin_y[1 - plane] + tilt;
                const bool pair =
                    image_meets(box.lo.x(), box.hi.x(), cx0, cx1, kmin, kmax, bx0 - mox,
                                bx1 + mox) &&
                    image_meets(box.lo.y(), box.hi.y(), cy0, cy1, kmin, kmax, by0 - moy, by1 + moy);
                const double w =
                    (cx1 - cx0) * (cy1 - cy0) * fmax / (4.0 * M_PI) * pg.phix[i] * pg.phiy[j];
                w_without[plane * cells + c] = w * pb * pg.survival_scattered[c] * pg.scatter_a[c];
                w_with[plane * cells + c] = pair ? w * pb * pa * pg.survival_pair[c] : 0.0;
            }
        }
    }
    with_.build(w_with);
    if (sp.scatter) without_.build(w_without);
}

// The medium's bounds, per block of block x block cells (a bound over a block holds for each of
// its cells, and costs a quarter as much): the rays from the annihilation points (ga) along
// the directions from the tracer box to the block, photon B towards this face, A towards the
// other within the acollinearity; each stops no sooner than its height above the face it goes
// to. The covers' slant depth is at least cover / cos_max; a scattered photon A still crosses
// the covers of the other face, at least at normal incidence and at 511 keV (mu only grows as
// the energy falls).
void PlaneGridSampler::bound_medium(const SamplerParams& sp, const Box3& box, const Box3& ga,
                                    int plane, PlaneGrid& pg) const {
    pg.survival_pair.fill(1.0);
    pg.survival_scattered.fill(1.0);
    pg.scatter_a.fill(1.0);
    const bool regions = sp.medium != nullptr && sp.medium->has_regions();
    if (!regions && !(sp.cover_depth > 0.0)) return;
    const double S = separation_;
    const double z = plane == 0 ? 0.0 : S;
    const double reach_b = plane == 0 ? ga.lo.z() : S - ga.hi.z();
    const double reach_a = plane == 0 ? S - ga.hi.z() : ga.lo.z();
    const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    constexpr int block = 2;
    RayBundle b;
    b.set_points(ga);
    for (int j0 = 0; j0 < ny; j0 += block) {
        const int j1 = std::min(j0 + block, ny);
        for (int i0 = 0; i0 < nx; i0 += block) {
            const int i1 = std::min(i0 + block, nx);
            Box3 v;
            v.lo = {pg.xs[i0] - box.hi.x(), pg.ys[j0] - box.hi.y(), z - box.hi.z()};
            v.hi = {pg.xs[i1] - box.lo.x(), pg.ys[j1] - box.lo.y(), z - box.lo.z()};
            b.set_vectors(v);
            b.set_slack(0.0);
            Bounds tb, ta;
            if (regions) tb = sp.medium->depth_bounds(b, reach_b);
            const double cb = sp.cover_depth / std::max(b.axial(normal).hi, 1e-12);
            b.set_slack(sp.acol_slack);
            if (regions) ta = sp.medium->depth_bounds(b, reach_a);
            const double ca = sp.cover_depth / std::max(b.axial(normal).hi, 1e-12);
            const double pair = std::exp(-(tb.lo + ta.lo + cb + ca));
            const double scattered = std::exp(-(tb.lo + cb + sp.cover_depth));
            const double scatter = regions ? -std::expm1(-ta.hi) : 1.0;
            for (int j = j0; j < j1; ++j) {
                for (int i = i0; i < i1; ++i) {
                    const int c = j * nx + i;
                    pg.survival_pair[c] = pair;
                    pg.survival_scattered[c] = scattered;
                    pg.scatter_a[c] = scatter;
                }
            }
        }
    }
}

bool PlaneGridSampler::covers(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                              bool with_a) const {
    if (fallback_) return true;
    if (d.z() == 0.0) return false;
    const int plane = d.z() > 0.0 ? 1 : 0;
    const PlaneGrid& pg = grid_[plane];
    const double s = (pg.z - p.z()) / d.z();
    if (!(s > 0.0)) return false;
    const double x = p.x() + s * d.x(), y = p.y() + s * d.y();
    const auto i = std::upper_bound(pg.xs.begin(), pg.xs.end(), x) - pg.xs.begin() - 1;
    const auto j = std::upper_bound(pg.ys.begin(), pg.ys.end(), y) - pg.ys.begin() - 1;
    if (!(i >= 0 && i < nx && j >= 0 && j < ny)) return false;
    const auto k = static_cast<std::size_t>(plane * cells + j * nx + i);
    return (with_a ? with_ : without_).weight(k) > 0.0;
}

BlurWindow PlaneGridSampler::window(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const {
    BlurWindow w;
    if (fallback_ || d.z() == 0.0) return w;
    const PlaneGrid& pg = grid_[d.z() > 0.0 ? 1 : 0];
    const double s = (pg.z - p.z()) / d.z();
    const double x = p.x() + s * d.x(), y = p.y() + s * d.y();
    const auto i = std::upper_bound(pg.xs.begin(), pg.xs.end(), x) - pg.xs.begin() - 1;
    const auto j = std::upper_bound(pg.ys.begin(), pg.ys.end(), y) - pg.ys.begin() - 1;
    if (!(s > 0.0 && i >= 0 && i < nx && j >= 0 && j < ny)) return w;
    w.x = pg.wx[static_cast<std::size_t>(i)];
    w.y = pg.wy[static_cast<std::size_t>(j)];
    return w;
}

}  // namespace peptkit::forward
