// Sampling the direction of photon B so that few candidates are wasted, exactly.
//
// Decays emit isotropically: the pair's direction has density 1 / (4 pi) per steradian. Only a
// small share of directions can be recorded, so the event loop draws candidates only from a
// region R of directions known to contain every recordable one (from a box of annihilation
// points, for one chunk of time), at the rate lambda x (a bound of the probability of R), and
// thins them to the true density. The result is the Poisson process of recorded decays, as if
// every decay had been drawn over the whole sphere; only the waste differs.
//
// BandSampler (any geometry; rings): R is a band lo <= |cos theta| <= hi about the z axis
// (Geometry::band), cut into 4 sub-bands of equal width; within one, |cos theta| is uniform (so
// no thinning is needed) and the crystal path of photon B is bounded by the sub-band's own
// max_path, which tightens the free-path truncation of detection.hpp.
//
// PlaneGridSampler (two flat heads): directions are drawn from the tracer position p (the
// direction of a decay does not depend on where its positron annihilates, so it is isotropic
// from the annihilation point too). R is the set of directions whose line from p crosses a
// head's face plane within the active area widened by a margin: the blur (beyond 6 sigma it is
// excluded by truncation), parallax in the crystal (at most T tan theta, and nothing when the
// foot print of the annihilation points lies within the widened area, since parallax then only
// moves points outwards), and the positron range (a line from a = p + o crossing the face at X
// crosses it from p within R (1 + slope) of X along each axis). For true coincidences, cells
// whose image through the box (where photon A would cross the other face) misses the other
// head's widened area get no weight. Each face is cut into 14 x 17 cells: 10 x 13 over the
// area widened by the range margins and 2 narrow rim columns (rows) on each side over the blur
// band. A direction towards plane point q from p has density per unit plane area
// f(q; p) = h / (4 pi r^3) (h the height of p above the plane, r = |q - p|). For each cell the
// bound f_max = max over the cell and the box of f gives its weight w = area f_max (times the
// cell's free-path truncation factors and blur-window probability); a candidate picks a cell by
// weight (guide table), a point q uniform in it, and is kept with probability f(q; p) / f_max.
// Rim cells are wholly beyond an edge by a known distance when every annihilation point lies
// over the active area (parallax then moves interactions outwards): their photon B is only
// recorded if its blur deviate brings it back, so the cell's weight carries the probability of
// that window and the deviate is drawn within it (BlurWindow). Nothing is approximated: the
// kept directions have exactly the isotropic density over R and the recorded LORs exactly the
// distribution of untruncated, unwindowed drawing.
// With a medium (medium.hpp) the plane-grid sampler also bounds, per block of 2 x 2 cells, the
// optical depth of the rays from the annihilation box along the block's directions
// (Medium::depth_bounds over a RayBundle, ray_bundle.hpp): the pair's crossing is at least
// exp(-tau_min) likely, so the block's weight carries that factor and the event loop thins by
// the true crossing over it (MediumBounds); the same for photon B of a scattered candidate, and
// A's chance to scatter at all, 1 - exp(-tau_max). Most candidates the medium would absorb are
// then never drawn. The band sampler folds in nothing (its bounds are 1).
// If the annihilation points can reach a face plane the sampler falls back to the whole sphere.
//
// The samplers are templated on the geometry (EventGeometry, event_geometry.hpp) and picked by
// SamplerFor; what the event loop asks of one is the concept DirectionSamplerFor below. Drawing
// (sample) is inline, for the loop; the set-up, once per chunk and tracer (the plane-grid
// sampler's prepare, the flat crystal's table), is in direction_sampler.cpp.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

#include "event_geometry.hpp"
#include "guide_table.hpp"
#include "peptkit/forward/detection.hpp"
#include "peptkit/forward/emission.hpp"
#include "peptkit/forward/geometry.hpp"
#include "peptkit/forward/medium.hpp"
#include "truncated_normal.hpp"

namespace peptkit::forward {

struct SamplerParams {
    double blur_margin = 0.0;   // mm: the largest blur excursion (6 sigma)
    double acol_slack = 0.0;    // rad: the largest acollinearity tilt (6 sqrt(2) sigma: two
                                // components of at most 6 sigma each)
    bool doi = true;            // free paths truncated at the crystal-path bounds
    bool scatter = true;        // scattered candidates are drawn (else share(false) is not used)
    double point_margin = 0.0;  // mm: the largest offset of an annihilation point from the
                                // tracer along each axis (positron range, 6 sigma)
    double blur_sigma = 0.0;    // mm: the blur's standard deviation (blur_margin = its tail)
    // The object around the tracer (none: nullptr) and the optical depth of the head covers at
    // normal incidence (511 keV), whose crossing the plane-grid sampler bounds per cell.
    const Medium* medium = nullptr;
    double cover_depth = 0.0;

    // Upper bounds of the interaction probability 1 - exp(-mu T / c) of a flat crystal for
    // incidence cosines c >= j / levels: table[j] (so a lookup at floor(c levels) bounds it).
    static constexpr int levels = 1024;
    std::array<double, levels> flat_pmax{};
    void tabulate_flat(const Crystal& crystal);
    double flat_pmax_at(double c) const {
        if (!doi) return 1.0;
        if (!(c > 0.0)) return 1.0;
        return flat_pmax[std::min(static_cast<int>(c * levels), levels - 1)];
    }
};

// What the medium (medium.hpp) lets through, bounded over a candidate's region of directions:
// `survival`, at least the chance that its photons cross the medium and the covers unscattered
// (both photons for a true; photon B, and A's covers, for a scattered one), and `scatter`, at
// least the chance that photon A of a scattered candidate interacts in the medium at all:
// 1 - exp(-tau_max), tau_max a bound of its optical depth. Both are folded into the
// candidate's weight; the event loop draws A's scatter point within tau_max and thins the
// crossing by the true chance over `survival`. Without a medium both are 1.
struct MediumBounds {
    double survival = 1.0;
    double scatter = 1.0;
};

// The blur deviates (in standard deviations, along the face's x and y) with which photon B of
// a candidate can still be recorded: a candidate whose line crosses the face outside the active
// area can only be recorded if the blur brings it back, so its deviate is drawn from the normal
// restricted to the window (truncated_normal.hpp; the candidate's rate carries the window's
// probability).
struct BlurWindow {
    DeviateWindow x, y;  // along the face's x and y
};

// Index of the first cumulative weight above u (u < cumulative.back()).
template <class It>
inline std::size_t pick(It first, It last, double u) {
    return static_cast<std::size_t>(std::upper_bound(first, last, u) - first);
}

template <EventGeometry G>
class BandSampler {
  public:
    static constexpr int sub_bands = 4;

    // `box` holds the tracer positions; the annihilation points lie within sp.point_margin.
    void prepare(const G& g, const Box3& tracer_box, const SamplerParams& sp) {
        Box3 box = tracer_box;
        box.grow(sp.point_margin);
        const DirectionBand whole = g.band(box, sp.blur_margin);
        const double width = (whole.hi - whole.lo) / sub_bands;
        double with_a = 0.0, without_a = 0.0;
        for (int b = 0; b < sub_bands; ++b) {
            DirectionBand& band = band_[b];
            band.lo = whole.lo + b * width;
            band.hi = b + 1 == sub_bands ? whole.hi : whole.lo + (b + 1) * width;
            pmax_b_[b] = pmax_a_[b] = 1.0;
            if (sp.doi) {
                pmax_b_[b] = g.crystal().interaction_probability(g.max_path(band));
                const DirectionBand wide{std::max(0.0, band.lo - sp.acol_slack),
                                         std::min(1.0, band.hi + sp.acol_slack)};
                pmax_a_[b] = g.crystal().interaction_probability(g.max_path(wide));
            }
            without_a += band.fraction() * pmax_b_[b];
            with_a += band.fraction() * pmax_b_[b] * pmax_a_[b];
            cum_without_[b] = without_a;
            cum_with_[b] = with_a;
        }
    }
    // The probability bound of a candidate (both photons' truncations if with_a).
    double share(bool with_a) const {
        return with_a ? cum_with_[sub_bands - 1] : cum_without_[sub_bands - 1];
    }
    template <class Rng>
    bool sample(Rng& rng, const Eigen::Vector3d&, bool with_a, Eigen::Vector3d& d, double& pmax_b,
                double& pmax_a, BlurWindow& window, MediumBounds& medium) const {
        window = BlurWindow{};
        medium = MediumBounds{};
        const auto& cum = with_a ? cum_with_ : cum_without_;
        const double u = rng.uniform() * cum[sub_bands - 1];
        std::size_t b = 0;  // the first sub-band whose cumulative weight exceeds u (no branch)
        for (int k = 0; k + 1 < sub_bands; ++k) b += u >= cum[k] ? 1 : 0;
        d = isotropic_in_band(rng, band_[b]);
        pmax_b = pmax_b_[b];
        pmax_a = pmax_a_[b];
        return true;
    }

  private:
    std::array<DirectionBand, sub_bands> band_{};
    std::array<double, sub_bands> pmax_b_{}, pmax_a_{}, cum_with_{}, cum_without_{};
};

class PlaneGridSampler {
  public:
    // Columns (x) and rows (y) of each face's grid: `rim` narrow ones on each side for the
    // band outside the active area that only blur can bring back, and the rest across it.
    static constexpr int rim = 2;
    static constexpr int nx = 10 + 2 * rim, ny = 13 + 2 * rim, cells = nx * ny;

    // `box` holds the tracer positions; the annihilation points lie within sp.point_margin.
    void prepare(const ParallelPlates& g, const Box3& box, const SamplerParams& sp);
    double share(bool with_a) const {
        if (fallback_) return band_.share(with_a);
        return with_a ? with_.total() : without_.total();
    }
    // Whether direction d from tracer position p can be drawn (its cell has weight), for tests.
    bool covers(const Eigen::Vector3d& p, const Eigen::Vector3d& d, bool with_a) const;
    // The blur window given to direction d from tracer position p (for tests).
    BlurWindow window(const Eigen::Vector3d& p, const Eigen::Vector3d& d) const;
    template <class Rng>
    bool sample(Rng& rng, const Eigen::Vector3d& a, bool with_a, Eigen::Vector3d& d, double& pmax_b,
                double& pmax_a, BlurWindow& window, MediumBounds& medium) const {
        if (fallback_) return band_.sample(rng, a, with_a, d, pmax_b, pmax_a, window, medium);
        double u = 0.0, keep = 0.0, ux = 0.0, uy = 0.0;
        rng.uniform2(u, keep);
        rng.uniform2(ux, uy);
        const std::size_t k = (with_a ? with_ : without_).pick(u);
        const PlaneGrid& pg = grid_[k / cells];
        const int c = static_cast<int>(k % cells);
        const int i = c % nx, j = c / nx;
        const double qx = pg.xs[i] + ux * (pg.xs[i + 1] - pg.xs[i]);
        const double qy = pg.ys[j] + uy * (pg.ys[j + 1] - pg.ys[j]);
        const Eigen::Vector3d v(qx - a.x(), qy - a.y(), pg.z - a.z());
        const double r2 = v.squaredNorm();
        const double r = std::sqrt(r2);
        const double h = std::abs(v.z());
        // Keep with probability f(q; a) / f_max = (h / r^3) / f_max. The outputs are written
        // either way, so that the outcome is not a branch of the caller's loop.
        d = v * (1.0 / r);
        pmax_b = pg.pmax_b[c];
        pmax_a = pg.pmax_a[c];
        window.x = pg.wx[i];
        window.y = pg.wy[j];
        medium.survival = with_a ? pg.survival_pair[c] : pg.survival_scattered[c];
        medium.scatter = pg.scatter_a[c];
        return keep * pg.fmax[c] * r2 * r < h;
    }

  private:
    template <std::size_t N>
    using Edges = std::array<double, N + 1>;

    struct PlaneGrid {
        double z = 0.0;
        Edges<nx> xs{};
        Edges<ny> ys{};
        std::array<DeviateWindow, nx> wx{};
        std::array<DeviateWindow, ny> wy{};
        std::array<double, nx> phix{};
        std::array<double, ny> phiy{};
        std::array<double, cells> fmax{}, pmax_b{}, pmax_a{};
        std::array<double, cells> survival_pair{}, survival_scattered{}, scatter_a{};
    };
    // The medium's bounds of the cells of face `plane` (all 1 without a medium or covers).
    void bound_medium(const SamplerParams& sp, const Box3& box, const Box3& ga, int plane,
                      PlaneGrid& pg) const;
    std::array<PlaneGrid, 2> grid_{};
    double separation_ = 0.0;
    GuideTable<2 * cells> with_, without_;
    bool fallback_ = false;
    BandSampler<ParallelPlates> band_;
};

// The sampler each geometry uses: the band sampler unless a faster one is given.
template <EventGeometry G>
struct SamplerFor {
    using type = BandSampler<G>;
};
template <>
struct SamplerFor<ParallelPlates> {
    using type = PlaneGridSampler;
};

// What the event loop asks of the sampler of geometry G: prepare(g, box, params) for a box of
// tracer positions, share(with_a), the probability bound of a candidate (both photons'
// truncations if with_a), and sample(rng, p, with_a, d, pmax_b, pmax_a, window, medium): photon
// B's direction d from tracer position p, the free-path truncation factors of B and A, B's
// blur window and the medium's bounds; true if the candidate is kept (the outputs are written
// either way).
template <class S, class G>
concept DirectionSamplerFor = std::default_initializable<S> &&
    requires(S& s, const S& cs, const G& g, const Box3& box, const SamplerParams& sp,
             core::Rng& rng, const Eigen::Vector3d& p, bool with_a, Eigen::Vector3d& d,
             double& pmax, BlurWindow& window, MediumBounds& medium) {
    s.prepare(g, box, sp);
    { cs.share(with_a) } -> std::same_as<double>;
    { cs.sample(rng, p, with_a, d, pmax, pmax, window, medium) } -> std::same_as<bool>;
};

static_assert(DirectionSamplerFor<SamplerFor<ParallelPlates>::type, ParallelPlates>);
static_assert(DirectionSamplerFor<SamplerFor<Cylinder>::type, Cylinder>);

}  // namespace peptkit::forward
