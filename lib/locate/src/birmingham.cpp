#include "peptkit/locate/birmingham.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "birmingham_columns.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/locate/sample_driver.hpp"
#include "vector_kernel.hpp"

namespace peptkit::locate {

// The largest sample: a million LORs (ten seconds of a strong source). Its scratch is about
// 200 bytes a LOR per thread, and the reader's two buffers hold two samples each: 200 MB a
// thread and 220 MB. A larger one (1e11, 2^64 - 1) would fail to allocate, or take the
// machine's memory, instead of being refused with a reason.
constexpr std::size_t max_sample_size = 1'000'000;

// The parameters are named as the documentation names them; counts are written exactly,
// fopt by format_g.
void BirminghamOptions::validate() const {
    if (sample_size < 2) {
        throw core::ParameterError("sample size must be at least 2 (got " +
                                   std::to_string(sample_size) + ")");
    }
    if (sample_size > max_sample_size) {
        throw core::ParameterError("sample size must be at most " +
                                   std::to_string(max_sample_size) + " LORs (got " +
                                   std::to_string(sample_size) +
                                   "): a sample's scratch takes about 200 bytes a LOR per thread");
    }
    if (!(fopt > 0.0 && fopt <= 1.0)) {
        throw core::ParameterError("fopt must be in (0, 1] (got " + core::format_g(fopt) + ")");
    }
    if (overlap >= sample_size) {
        throw core::ParameterError("overlap must be smaller than the sample size (got overlap " +
                                   std::to_string(overlap) + ", sample size " +
                                   std::to_string(sample_size) + ")");
    }
    if (birmingham_nfin(sample_size, fopt) < 2) {
        throw core::ParameterError("fopt * sample size must keep at least 2 LORs (got floor(" +
                                   core::format_g(fopt) + " * " + std::to_string(sample_size) +
                                   ") = " + std::to_string(birmingham_nfin(sample_size, fopt)) +
                                   ")");
    }
}

std::size_t birmingham_nfin(std::size_t n, double fopt) {
    return static_cast<std::size_t>(static_cast<double>(n) * fopt);
}

namespace {

// The method's threshold: LORs within 1.5 error are kept.
constexpr double cut_factor = 1.5;
// Working set: after a pass, the LORs farther than reach_factor * threshold + drift_factor * (the
// last move of the point) are dropped from it, once that leaves at most shrink of it.
constexpr double reach_factor = 1.15;
constexpr double drift_factor = 4.0;
constexpr double shrink = 0.6;
// Up to this many LORs dropped in one pass are found in one scan; beyond, by a selection.
constexpr std::size_t top_max = 4;

// The loops run every pass, over the working set. With GCC on x86-64 they are also built for
// AVX2 (4 doubles a vector instead of SSE2's 2) and the variant the CPU supports is chosen at
// load time: the default build stays portable (no -march). FMA is not enabled, so both
// variants round every operation alike; only the order of the sums differs (to rounding).
// (PEPTKIT_KERNEL: vector_kernel.hpp.)

// Squared distances of the m LORs from p into d2; returns the sum over those in use.
PEPTKIT_KERNEL double distances(const BirminghamColumns::Lines& w, std::size_t m, double px,
                                double py, double pz, const double* use, double* d2) {
    const double *ax = w.ax, *ay = w.ay, *az = w.az, *ux = w.ux, *uy = w.uy, *uz = w.uz;
    double sum_d2 = 0.0;
#pragma omp simd reduction(+ : sum_d2)
    for (std::size_t i = 0; i < m; ++i) {
        double wx = px - ax[i], wy = py - ay[i], wz = pz - az[i];
        double cx = wy * uz[i] - wz * uy[i];
        double cy = wz * ux[i] - wx * uz[i];
        double cz = wx * uy[i] - wy * ux[i];
        double dd = cx * cx + cy * cy + cz * cz;
        d2[i] = dd;
        sum_d2 += use[i] * dd;
    }
    return sum_d2;
}

// The threshold over W, in one pass: next = within the threshold and in use (1.0 or 0.0).
struct Threshold {
    double within = 0;           // LORs within the threshold
    double entered = 0;          // ... of them not in use
    double left = 0;             // LORs in use beyond it
    double nearest_entered = 0;  // smallest squared distance of those entered (or inf)
    double farthest_kept = 0;    // largest of those in use and within (or -1)
};

PEPTKIT_KERNEL void threshold(const double* d2, std::size_t m, double lim2, const double* use,
                              double* next, Threshold& t) {
    double within = 0.0, kept = 0.0, in_use = 0.0;
#pragma omp simd reduction(+ : within, kept, in_use)
    for (std::size_t i = 0; i < m; ++i) {
        double f = d2[i] <= lim2 ? 1.0 : 0.0;
        double fu = f * use[i];
        next[i] = fu;
        within += f;
        kept += fu;
        in_use += use[i];
    }
    t.within = within;
    t.entered = within - kept;
    t.left = in_use - kept;
}

// Sets t.nearest_entered (smallest squared distance of the LORs within lim2 not in use, or the
// largest double) and t.farthest_kept (largest of those within and in use, or -1). Masks are
// arithmetic (exact: x * 1 + 0 == x) so that the loops vectorise.
PEPTKIT_KERNEL void extremes(const double* d2, std::size_t m, double lim2, const double* use,
                             Threshold& t) {
    constexpr double big = std::numeric_limits<double>::max();
    double nearest = big, farthest = -1.0;
#pragma omp simd reduction(min : nearest)
    for (std::size_t i = 0; i < m; ++i) {
        double ent = static_cast<double>(d2[i] <= lim2) * (1.0 - use[i]);
        double e = ent * d2[i] + (1.0 - ent) * big;
        nearest = e < nearest ? e : nearest;
    }
#pragma omp simd reduction(max : farthest)
    for (std::size_t i = 0; i < m; ++i) {
        double kept = static_cast<double>(d2[i] <= lim2) * use[i];
        double kv = kept * d2[i] + (kept - 1.0);
        farthest = kv > farthest ? kv : farthest;
    }
    t.nearest_entered = nearest;
    t.farthest_kept = farthest;
}

// next = the flags of d2 <= lim2.
PEPTKIT_KERNEL void flag_within(const double* d2, std::size_t m, double lim2, double* next) {
#pragma omp simd
    for (std::size_t i = 0; i < m; ++i) next[i] = d2[i] <= lim2 ? 1.0 : 0.0;
}

// How many of d2 lie in (from, to].
PEPTKIT_KERNEL std::size_t count_between(const double* d2, std::size_t m, double from, double to) {
    double c = 0.0;
#pragma omp simd reduction(+ : c)
    for (std::size_t i = 0; i < m; ++i) c += d2[i] > from && d2[i] <= to ? 1.0 : 0.0;
    return static_cast<std::size_t>(c);
}

// The largest of d2 <= lim2 (-1 if none).
PEPTKIT_KERNEL double largest_within(const double* d2, std::size_t m, double lim2) {
    double vmax = -1.0;
#pragma omp simd reduction(max : vmax)
    for (std::size_t i = 0; i < m; ++i) {
        double v = d2[i] <= lim2 ? d2[i] : -1.0;
        vmax = v > vmax ? v : vmax;
    }
    return vmax;
}

// Sums over the LORs in use: M = sum (I - u u^T) (6 terms), b = sum (I - u u^T) a, and the
// times minus the sample's first time.
struct Sums {
    double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0, bx = 0, by = 0, bz = 0, t = 0;
};

}  // namespace

// How this meets the semantics of birmingham.hpp fast (same used sets, same answer to
// rounding):
// - Every pass uses the k closest LORs for some k, so each pass only needs the distances of
//   the LORs that can still be among the closest. A working set W (the first m rows of the
//   working-set columns of BirminghamColumns, in index order) holds them: every LOR outside W
//   was farther than `reach_r` from the point `pref` where W was last narrowed, so (the
//   distance to a line being 1-Lipschitz in the point) it is farther than reach_r - |p - pref|
//   from the current point p. Each pass checks that the threshold (and, when adding back, the
//   nfin-th distance) lies within that bound; if not, W is restored to all N LORs and the
//   pass's distances computed again.
// - The sums over the LORs in use are updated by the LORs that changed when few change
//   (typically the one dropped, for small fopt), otherwise summed again in index order; they
//   are also summed again once the changes since the last fresh sum outnumber the LORs in use,
//   so that their rounding error stays that of a fresh sum (ill-conditioned final sets of a
//   few nearly parallel LORs need it).
// - Dropping the r farthest (when the threshold drops none): usually they are the LORs that
//   came back within the threshold plus the farthest one in use (one vectorised pass checks
//   it); otherwise one scan finds them for small r, or a selection among the candidates
//   beyond a guessed distance. Adding back selects among those beyond the threshold. Ties in
//   distance are broken as the reference does (the first in index order is dropped first,
//   and added back first).
// - The per-pass loops are small kernels that vectorise (see PEPTKIT_KERNEL).
//
// One call of BirminghamWorkspace::locate is one BirminghamLocator: its state is that of the
// iteration (the working set, the sums, the point), its stages are the steps of a pass; the
// per-LOR columns are the workspace's BirminghamColumns.
class BirminghamLocator {
  public:
    BirminghamLocator(BirminghamColumns& c, const core::LorView& s, double fopt);
    core::Location run();

  private:
    using Col = BirminghamColumns::Col;
    using Idx = BirminghamColumns::Idx;
    struct Point {
        double x = 0.0, y = 0.0, z = 0.0;
    };
    // What a pass decided about the next set (its flags are in the next() column).
    struct Plan {
        std::size_t want = 0;      // LORs in use in the next pass
        double flips = 0.0;        // LORs whose flag changes
        bool flips_known = false;  // ... and they are exactly those dropped
        std::size_t ndropped = 0;  // positions dropped (in Idx::picked)
        bool may_narrow = true;    // W may be narrowed after the pass
        double keep_r2 = 0.0;      // squared radius W may be narrowed to
    };
    enum class Step { done, next, redo };

    void load();
    // sum += w * (the terms of LOR j).
    void add_terms(Sums& sum, std::size_t j, double w) const {
        const BirminghamColumns& c = c_;
        sum.xx += w * c[Col::mxx][j], sum.yy += w * c[Col::myy][j], sum.zz += w * c[Col::mzz][j];
        sum.xy += w * c[Col::mxy][j], sum.xz += w * c[Col::mxz][j], sum.yz += w * c[Col::myz][j];
        sum.bx += w * c[Col::bx][j], sum.by += w * c[Col::by][j], sum.bz += w * c[Col::bz][j];
        sum.t += w * (s_.t[j] - t0_);
    }
    bool solve(Point& p) const;
    void restore_all();
    Step pass(const Point& p, double tmean, Plan& plan, core::Location& loc);
    bool add_back(std::size_t k, double lim2, double reach, Plan& plan);
    void drop_farthest(Threshold th, std::size_t k, double lim2, Plan& plan);
    void drop_by_scan(std::size_t r, double lim2, Plan& plan);
    void drop_by_selection(std::size_t r, std::size_t k, double lim2, Plan& plan);
    void update_sums(const Plan& plan);
    void narrow(double keep_r2, const Point& p);

    BirminghamColumns& c_;
    const core::LorView& s_;
    const std::size_t n_, nfin_;
    const double t0_;
    Sums sum_;
    std::size_t m_;             // LORs in the working set
    std::size_t nused_;         // LORs in use
    double reach_r_;            // LORs outside W were farther than this from pref_
    Point pref_, q_;            // where W was last narrowed; the previous pass's point
    double step_ = 0.0;         // how far the point moved in the previous pass
    double since_fresh_ = 0.0;  // LORs added or removed by difference since the last fresh sum
    double guess_ = 2.0;        // candidates sought, relative to the uniform-density share
};

BirminghamLocator::BirminghamLocator(BirminghamColumns& c, const core::LorView& s, double fopt)
    : c_(c),
      s_(s),
      n_(s.size),
      nfin_(birmingham_nfin(s.size, fopt)),
      t0_(s.size > 0 ? s.t[0] : 0.0),
      m_(s.size),
      nused_(s.size),
      reach_r_(std::numeric_limits<double>::infinity()) {
    c_.resize(n_);
}

// Per-LOR terms: P_i = I - u u^T (the projector across the line) and P_i a_i; every LOR in
// use and in W; the sums over all.
void BirminghamLocator::load() {
    BirminghamColumns& c = c_;
    double *ax = c[Col::ax], *ay = c[Col::ay], *az = c[Col::az];
    double *ux = c[Col::ux], *uy = c[Col::uy], *uz = c[Col::uz];
    double *dir_x = c[Col::dir_x], *dir_y = c[Col::dir_y], *dir_z = c[Col::dir_z];
    double *mxx = c[Col::mxx], *myy = c[Col::myy], *mzz = c[Col::mzz];
    double *mxy = c[Col::mxy], *mxz = c[Col::mxz], *myz = c[Col::myz];
    double *bx = c[Col::bx], *by = c[Col::by], *bz = c[Col::bz];
    double* use = c.use();
    std::size_t* lor = c[Idx::lor];
    for (std::size_t i = 0; i < n_; ++i) {
        double x = s_.x1[i], y = s_.y1[i], z = s_.z1[i];
        double dx = s_.x2[i] - x, dy = s_.y2[i] - y, dz = s_.z2[i] - z;
        double len = std::sqrt(dx * dx + dy * dy + dz * dz);
        double inv = len > 0.0 ? 1.0 / len : 0.0;
        double vx = dx * inv, vy = dy * inv, vz = dz * inv;
        ax[i] = x, ay[i] = y, az[i] = z;
        ux[i] = vx, uy[i] = vy, uz[i] = vz;
        dir_x[i] = vx, dir_y[i] = vy, dir_z[i] = vz;
        double pxx = 1.0 - vx * vx, pyy = 1.0 - vy * vy, pzz = 1.0 - vz * vz;
        double pxy = -vx * vy, pxz = -vx * vz, pyz = -vy * vz;
        mxx[i] = pxx, myy[i] = pyy, mzz[i] = pzz;
        mxy[i] = pxy, mxz[i] = pxz, myz[i] = pyz;
        bx[i] = pxx * x + pxy * y + pxz * z;
        by[i] = pxy * x + pyy * y + pyz * z;
        bz[i] = pxz * x + pyz * y + pzz * z;
        use[i] = 1.0;
        lor[i] = i;
    }
    for (std::size_t i = 0; i < n_; ++i) add_terms(sum_, i, 1.0);
}

// The point closest (least squares) to the LORs in use: Cramer's rule on the symmetric 3x3
// system; false if it is singular (all LORs parallel).
bool BirminghamLocator::solve(Point& p) const {
    const Sums& s = sum_;
    double c00 = s.yy * s.zz - s.yz * s.yz;
    double c01 = s.xz * s.yz - s.xy * s.zz;
    double c02 = s.xy * s.yz - s.xz * s.yy;
    double det = s.xx * c00 + s.xy * c01 + s.xz * c02;
    double scale = s.xx + s.yy + s.zz;
    if (!(std::abs(det) > 1e-12 * scale * scale * scale)) return false;
    double c11 = s.xx * s.zz - s.xz * s.xz;
    double c12 = s.xy * s.xz - s.xx * s.yz;
    double c22 = s.xx * s.yy - s.xy * s.xy;
    p.x = (c00 * s.bx + c01 * s.by + c02 * s.bz) / det;
    p.y = (c01 * s.bx + c11 * s.by + c12 * s.bz) / det;
    p.z = (c02 * s.bx + c12 * s.by + c22 * s.bz) / det;
    return true;
}

// Brings every LOR back into the working set, in index order, keeping the flags in use.
void BirminghamLocator::restore_all() {
    c_.restore(s_, m_);
    m_ = n_;
    reach_r_ = std::numeric_limits<double>::infinity();
}

// One pass at point p: the distances and the location (loc), then the next set (in next(), as
// `plan` says). Step::done when exactly nfin LORs are in use; Step::redo when the working set
// could not hold the LORs the pass needs (it has been restored: the pass is done again).
BirminghamLocator::Step BirminghamLocator::pass(const Point& p, double tmean, Plan& plan,
                                                core::Location& loc) {
    double reach = std::numeric_limits<double>::infinity();  // LORs outside W are farther
    if (m_ < n_) {
        double dx = p.x - pref_.x, dy = p.y - pref_.y, dz = p.z - pref_.z;
        reach = reach_r_ * (1.0 - 1e-9) - std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    // Distances over W (all LORs that can matter); RMS over those in use.
    double* d2 = c_[Col::d2];
    double sum_d2 = distances(c_.lines(), m_, p.x, p.y, p.z, c_.use(), d2);
    double error = std::sqrt(sum_d2 / static_cast<double>(nused_));
    loc = {tmean, p.x, p.y, p.z, error, nused_};
    if (!std::isfinite(error)) {
        // Coordinates so large (beyond about 1e150 mm) that the distances overflow: no answer.
        loc.x = loc.y = loc.z = loc.error = std::numeric_limits<double>::quiet_NaN();
        return Step::done;
    }
    if (nused_ == nfin_) return Step::done;

    // The LORs within 1.5 error, clamped to the [nfin, nprev - 1] closest.
    const double limit = cut_factor * error;
    const double lim2 = limit * limit;
    if (!(limit < reach)) {
        restore_all();
        return Step::redo;
    }
    const double rk = std::min(reach_factor * limit + drift_factor * step_, reach);
    // next = within and in use, for now (see below).
    Threshold th;
    threshold(d2, m_, lim2, c_.use(), c_.next(), th);
    const auto k = static_cast<std::size_t>(th.within);
    plan = Plan{};
    plan.keep_r2 = std::max(rk * rk, lim2);
    plan.want = k;
    plan.flips = th.entered + th.left;
    plan.flips_known = plan.flips == 0.0;
    if (k < nfin_) {
        if (add_back(k, lim2, reach, plan)) return Step::next;
        restore_all();
        return Step::redo;
    }
    if (k >= nused_) {
        drop_farthest(th, k, lim2, plan);
    } else if (th.entered > 0.0) {
        flag_within(d2, m_, lim2, c_.next());  // the next set is all those within
    }
    return Step::next;
}

// Fewer than nfin within the threshold: the next set is the nfin closest in all (ties: first
// index), those within plus the closest others, found by selection over the distances beyond
// the threshold. False if W cannot be known to hold them.
bool BirminghamLocator::add_back(std::size_t k, double lim2, double reach, Plan& plan) {
    if (m_ < nfin_) return false;
    const double* d2 = c_[Col::d2];
    double* next = c_.next();
    double* vals = c_[Col::values];
    std::size_t* beyond = c_[Idx::picked];  // positions beyond the threshold
    const std::size_t need = nfin_ - k;
    std::size_t c = 0;
    for (std::size_t i = 0; i < m_; ++i) {
        beyond[c] = i;
        c += static_cast<std::size_t>(d2[i] > lim2);
    }
    for (std::size_t j = 0; j < c; ++j) vals[j] = d2[beyond[j]];
    std::nth_element(vals, vals + (need - 1), vals + c);
    const double cut = vals[need - 1];
    if (!(std::sqrt(cut) < reach)) return false;
    // Those below the cut and the first ones at it.
    std::size_t at_cut = need;
    for (std::size_t j = 0; j + 1 < need; ++j) at_cut -= vals[j] < cut ? 1 : 0;
    flag_within(d2, m_, lim2, next);
    for (std::size_t j = 0; j < c; ++j) {
        double dd = d2[beyond[j]];
        bool add = dd < cut;
        if (dd == cut && at_cut > 0) add = true, --at_cut;
        if (add) next[beyond[j]] = 1.0;
    }
    plan.want = nfin_;
    plan.flips = static_cast<double>(m_);  // unknown: scan them all
    plan.flips_known = false;
    plan.may_narrow = false;
    return true;
}

// The threshold drops none: drop the farthest until one fewer than before (ties: first index
// first).
void BirminghamLocator::drop_farthest(Threshold th, std::size_t k, double lim2, Plan& plan) {
    const double* d2 = c_[Col::d2];
    const double* use = c_.use();
    double* next = c_.next();
    std::size_t* dropped = c_[Idx::picked];
    plan.want = nused_ - 1;
    const std::size_t r = k - plan.want;
    bool entered_farthest = th.entered + 1.0 == static_cast<double>(r);
    if (entered_farthest) {
        extremes(d2, m_, lim2, use, th);
        entered_farthest = th.nearest_entered > th.farthest_kept;
    }
    if (entered_farthest) {
        // The r farthest are those that entered (they stay out: next already says so) and
        // the farthest in use, the first of them on a tie.
        std::size_t i = 0;
        while (!(d2[i] == th.farthest_kept && use[i] != 0.0)) ++i;
        next[i] = 0.0;
        dropped[0] = i;
        plan.ndropped = 1;
        plan.flips = th.left + 1.0;
        plan.flips_known = th.left == 0.0;
        return;
    }
    if (th.entered > 0.0) flag_within(d2, m_, lim2, next);
    if (r == 1) {
        // The farthest within the threshold: the first with the largest distance.
        const double vmax = largest_within(d2, m_, lim2);
        std::size_t i = 0;
        while (!(d2[i] == vmax && next[i] != 0.0)) ++i;
        dropped[0] = i;
        plan.ndropped = 1;
    } else if (r <= top_max) {
        drop_by_scan(r, lim2, plan);
    } else {
        drop_by_selection(r, k, lim2, plan);
    }
    for (std::size_t j = 0; j < plan.ndropped; ++j) {
        next[dropped[j]] = 0.0;
        plan.flips += use[dropped[j]] != 0.0 ? 1.0 : -1.0;
    }
}

// The r farthest within the threshold in one scan, kept in a small buffer ordered by
// distance (descending) and then position (ascending): the reference's order.
void BirminghamLocator::drop_by_scan(std::size_t r, double lim2, Plan& plan) {
    const double* d2 = c_[Col::d2];
    std::size_t* dropped = c_[Idx::picked];
    std::size_t c = 0;
    double floor2 = -1.0;  // the smallest distance in a full buffer
    for (std::size_t i = 0; i < m_; ++i) {
        double v = d2[i] <= lim2 ? d2[i] : -1.0;  // only those within
        if (!(v > floor2)) continue;
        std::size_t j = c < r ? c++ : r - 1;
        while (j > 0 && d2[dropped[j - 1]] < v) {
            dropped[j] = dropped[j - 1];
            --j;
        }
        dropped[j] = i;
        if (c == r) floor2 = d2[dropped[r - 1]];
    }
    plan.ndropped = r;
}

// The r farthest of the k within the threshold, for larger r. Candidates: those beyond a
// guessed distance that leaves at least r of them (widened until it does); then the r
// farthest of the candidates by selection, in the same order as drop_by_scan.
void BirminghamLocator::drop_by_selection(std::size_t r, std::size_t k, double lim2, Plan& plan) {
    const double* d2 = c_[Col::d2];
    double* vals = c_[Col::values];
    std::size_t* dropped = c_[Idx::picked];
    double frac = guess_ * static_cast<double>(r) / static_cast<double>(k);
    double from = lim2 * (1.0 - frac);
    for (int tries = 0; tries < 4; ++tries) {
        std::size_t cnt = count_between(d2, m_, from, lim2);
        if (cnt >= r && cnt <= 3 * r) break;
        frac *= cnt == 0 ? 4.0
                         : std::clamp(1.5 * static_cast<double>(r) / static_cast<double>(cnt), 0.25,
                                      4.0);
        from = frac < 1.0 ? lim2 * (1.0 - frac) : -1.0;
    }
    guess_ = std::clamp(frac * static_cast<double>(k) / static_cast<double>(r), 0.5, 8.0);
    std::size_t c = 0;
    for (std::size_t i = 0; i < m_; ++i) {
        dropped[c] = i;
        c += static_cast<std::size_t>((d2[i] > from) & (d2[i] <= lim2));
    }
    if (c < r) {  // the guess left too few: take all within
        c = 0;
        for (std::size_t i = 0; i < m_; ++i) {
            dropped[c] = i;
            c += static_cast<std::size_t>(d2[i] <= lim2);
        }
    }
    // The r-th largest candidate distance, by selection over their values; all beyond it are
    // dropped, and of those at it the first ones.
    for (std::size_t j = 0; j < c; ++j) vals[j] = d2[dropped[j]];
    std::nth_element(vals, vals + (c - r), vals + c);
    const double cut = vals[c - r];
    std::size_t at_cut = r;
    for (std::size_t j = c - r; j < c; ++j) at_cut -= vals[j] > cut ? 1 : 0;
    std::size_t nd = 0;
    for (std::size_t j = 0; j < c; ++j) {
        double dd = d2[dropped[j]];
        bool drop = dd > cut;
        if (dd == cut && at_cut > 0) drop = true, --at_cut;
        if (drop) dropped[nd++] = dropped[j];
    }
    plan.ndropped = r;
}

// The sums over the next set: by difference when few change, else summed again.
void BirminghamLocator::update_sums(const Plan& plan) {
    const double flips = plan.flips;
    if (flips == 0.0) return;
    const double* use = c_.use();
    const double* next = c_.next();
    const std::size_t* lor = c_[Idx::lor];
    const auto want = static_cast<double>(plan.want);
    if (2.0 * flips > want || since_fresh_ + flips > want) {
        since_fresh_ = 0.0;
        sum_ = Sums{};
        for (std::size_t i = 0; i < m_; ++i) {
            if (next[i] != 0.0) add_terms(sum_, lor[i], 1.0);
        }
        return;
    }
    Sums delta;
    if (plan.flips_known) {
        const std::size_t* dropped = c_[Idx::picked];
        for (std::size_t j = 0; j < plan.ndropped; ++j) add_terms(delta, lor[dropped[j]], -1.0);
    } else {
        // Blocks of 8 without a change are skipped on one test.
        auto left = static_cast<std::size_t>(flips);
        for (std::size_t b = 0; left > 0; b += 8) {
            std::size_t e = std::min(b + 8, m_);
            double any = 0.0;
            for (std::size_t i = b; i < e; ++i) any += std::abs(next[i] - use[i]);
            if (any == 0.0) continue;
            for (std::size_t i = b; i < e; ++i) {
                if (next[i] != use[i]) {
                    add_terms(delta, lor[i], next[i] - use[i]);
                    --left;
                }
            }
        }
    }
    sum_.xx += delta.xx, sum_.yy += delta.yy, sum_.zz += delta.zz;
    sum_.xy += delta.xy, sum_.xz += delta.xz, sum_.yz += delta.yz;
    sum_.bx += delta.bx, sum_.by += delta.by, sum_.bz += delta.bz;
    sum_.t += delta.t;
    since_fresh_ += flips;
}

// Narrows W to the LORs within sqrt(keep_r2) of p.
void BirminghamLocator::narrow(double keep_r2, const Point& p) {
    m_ = c_.narrow(m_, keep_r2);
    reach_r_ = std::sqrt(keep_r2);
    pref_ = p;
}

core::Location BirminghamLocator::run() {
    load();
    core::Location loc;
    // Every pass uses fewer LORs than the one before (or exactly nfin, the last), so there are at
    // most n of them; the bound makes that plain whatever the numbers.
    for (std::size_t passes = 0; passes <= n_; ++passes) {
        const double tmean = t0_ + sum_.t / static_cast<double>(nused_);
        Point p;
        if (!solve(p)) {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            loc.x = loc.y = loc.z = loc.error = nan;
            loc.t = tmean;
            loc.used = nused_;
            return loc;
        }
        Plan plan;
        // A redo restores the whole working set, after which a pass cannot ask for one again.
        Step step = pass(p, tmean, plan, loc);
        if (step == Step::redo) step = pass(p, tmean, plan, loc);
        if (step == Step::done) return loc;
        if (step == Step::redo) break;
        update_sums(plan);
        c_.swap_flags();
        // Narrow W to the LORs within the keep radius when that drops enough of it.
        if (plan.may_narrow && static_cast<double>(plan.want) <= shrink * static_cast<double>(m_)) {
            narrow(plan.keep_r2, p);
        }
        double dx = p.x - q_.x, dy = p.y - q_.y, dz = p.z - q_.z;
        step_ = nused_ == n_ ? 0.0 : std::sqrt(dx * dx + dy * dy + dz * dz);
        q_ = p;
        nused_ = plan.want;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    loc.x = loc.y = loc.z = loc.error = nan;
    return loc;
}

BirminghamWorkspace::BirminghamWorkspace() = default;
BirminghamWorkspace::~BirminghamWorkspace() = default;
BirminghamWorkspace::BirminghamWorkspace(BirminghamWorkspace&&) noexcept = default;
BirminghamWorkspace& BirminghamWorkspace::operator=(BirminghamWorkspace&&) noexcept = default;

core::Location BirminghamWorkspace::locate(const core::LorView& s, double fopt) {
    if (!columns_) columns_ = std::make_unique<BirminghamColumns>();
    BirminghamLocator locator(*columns_, s, fopt);
    return locator.run();
}

core::Location birmingham_locate(const core::LorView& sample, double fopt) {
    BirminghamWorkspace ws;
    return ws.locate(sample, fopt);
}

static_assert(SampleStage<BirminghamStage>);

std::size_t BirminghamStage::append(const core::Location& found, core::LocationBlock& out) const {
    if (std::isnan(found.x)) return 0;
    out.push_back(found);
    return 1;
}

std::size_t birmingham_sample_count(std::size_t n, const BirminghamOptions& options) {
    return sample_count(n, BirminghamStage{options}.split());
}

std::size_t birmingham_locate_samples(const core::LorView& lors, const BirminghamOptions& options,
                                      core::LocationBlock& out) {
    return run_samples(BirminghamStage{options}, lors, out);
}

}  // namespace peptkit::locate
