// The event loop of the scanner model, written once and templated on the geometry: EngineFor<G>
// for any G satisfying EventGeometry (event_geometry.hpp), compiled once for each geometry in
// event_loop.cpp (explicit instantiations; extern declarations below, so that a file including
// this one does not compile it again).
//
// For one chunk of time [t0, t1):
//  1. For each tracer, the box its track spans in the chunk (and the largest positron-range
//     offset) prepares the geometry's direction sampler (direction_sampler.hpp): a region of
//     directions holding every recordable one, with a bound of its probability. The candidate
//     rate of each kind is the decay rate times that bound times the free-path truncation
//     factors (detection.hpp) and blur-window probabilities and, with a medium, the bounds of
//     its crossing and of A's chance to scatter in it over each region of directions
//     (MediumBounds) and the largest share of Compton scatters into the energy window. The
//     rates are the chunk's (count_rates.hpp, from the tracers' positions: ChunkJob::rates).
//  2. Candidates are a Poisson process at the summed rate (exponential gaps, `decay` stream);
//     each is marked true / scattered (and its tracer) or random in proportion to the rates.
//  3. A true candidate: photon B's direction from the sampler, from the tracer position
//     interpolated at the candidate's time (emission stream; thinned to the isotropic density);
//     the annihilation point (plus the positron range); photon A back to back with B but for
//     the acollinearity; a cheap test of A's line (may_record) drops most misses; then each
//     photon must interact (depth stream) and be recorded on an active area after blur (blur
//     stream; B's deviate in its blur window); last, with a medium (medium.hpp), both photons
//     must leave it and the head covers unscattered (attenuation stream: one uniform against
//     exp(-tau_A - tau_B) over the bound folded into the rate). A scattered candidate (only
//     with a medium): the same, but photon A is Compton-scattered in the medium (scatter
//     stream; scatter.hpp) before it reaches a detector: its scatter point at a free optical
//     depth (within the bound of its direction's), the kind of interaction and a bound of its
//     chance to interact in the crystal first, then photon B, then the deflection, then the
//     attenuation of B and of the scattered A at its new energy. Without a medium the
//     scattered category has no rate and the attenuation stage is skipped: the loop is then
//     exactly the one without these terms. A random: one singles photon on each detector
//     (randoms stream), each from a tracer chosen by its share of that detector's singles, at
//     its position at the random's time: isotropic in the geometry's band of directions from
//     the tracer's box (which holds every recordable direction), then the same interaction,
//     blur and acceptance as any photon, drawn again until one is recorded (count_rates.hpp:
//     the endpoints follow each detector's singles distribution).
//  Recorded pairs are appended in time order with their truth.
//
// Batches. Candidates are not followed one by one: up to `Lanes::capacity` of them at a time go
// through each stage together, each stage over the list of the candidates still alive, which it
// shortens without branching on the outcome. The random numbers of a stage are drawn first, in
// one tight loop, from that stage's own stream. This keeps the processor's pipelines full (the
// outcome of one candidate no longer stalls the next) and lets the cheap stages that reject
// most run before the costly ones. The order of the stages is a choice of the implementation:
// every candidate meets the same tests with draws from the same independent streams, so the
// process simulated is the same.
//
// The Gaussian terms (blur, positron range, acollinearity) are truncated at 6 standard
// deviations (truncated_normal.hpp: a draw beyond is redrawn, 2e-9 of them), which makes every
// bound exact. Nothing else is approximated, and nothing here allocates per event (each thread
// keeps its batch).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "compton_sampler.hpp"
#include "direction_sampler.hpp"
#include "event_geometry.hpp"
#include "peptkit/core/random.hpp"
#include "peptkit/forward/event_engine.hpp"
#include "peptkit/forward/geometry.hpp"
#include "peptkit/forward/physics.hpp"
#include "streams.hpp"
#include "truncated_normal.hpp"

namespace peptkit::forward {

// The streams of one chunk, one per term.
struct ChunkStreams {
    core::Rng decay, range, emission, acollinearity, depth, blur, scatter, randoms, attenuation;
    ChunkStreams(std::uint64_t seed, std::uint64_t chunk)
        : decay(seed, Stream::decay, chunk),
          range(seed, Stream::positron_range, chunk),
          emission(seed, Stream::emission, chunk),
          acollinearity(seed, Stream::acollinearity, chunk),
          depth(seed, Stream::depth, chunk),
          blur(seed, Stream::blur, chunk),
          scatter(seed, Stream::scatter, chunk),
          randoms(seed, Stream::randoms, chunk),
          attenuation(seed, Stream::attenuation, chunk) {}
};

// One batch of candidates, by slot j (structure of arrays), and the list of live slots.
struct Lanes {
    static constexpr std::size_t capacity = 256;
    using V = Eigen::Vector3d;
    std::array<double, capacity> t{};
    std::array<std::uint32_t, capacity> category{};
    std::array<std::uint8_t, capacity> recorded{};
    std::array<V, capacity> p, a;           // tracer position, annihilation point
    std::array<V, capacity> db, da, oa;     // photon B's direction; A's direction, scatter point
    std::array<double, capacity> pmb, pma;  // free-path truncation factors of B and A
    std::array<double, capacity> ka;        // A's energy / 511 keV (after a scatter)
    std::array<BlurWindow, capacity> wb;    // the blur window of B
    std::array<MediumBounds, capacity> mb;  // the medium's bounds of the candidate's direction
    std::array<PhotonEntry, capacity> eb, ea;
    std::array<double, capacity> lb, la;  // path lengths past the entries
    std::array<V, capacity> r1, r2;       // recorded endpoints (1 on the lower-numbered head)
    // Live slots of the stage running, and the candidates of each category (counting sort).
    std::array<std::uint32_t, capacity> live{}, order{};
    std::size_t n_live = 0;
    std::vector<std::size_t> first;  // first[c] .. first[c + 1]: category c in `order`
    std::vector<std::size_t> next;   // the next free place of each category while sorting
    // Random numbers of one stage (up to 6 per live slot, and spares).
    std::array<double, 6 * capacity + 2> draws{};
};

template <EventGeometry G>
class EngineFor final : public EventEngine {
  public:
    using Sampler = typename SamplerFor<G>::type;
    static_assert(DirectionSamplerFor<Sampler, G>);

    // Not copied: sp_ points into medium_.
    EngineFor(const EngineFor&) = delete;
    EngineFor& operator=(const EngineFor&) = delete;
    EngineFor(const G& geometry, const Physics& physics) : g_(geometry), ph_(physics) {
        ph_.validate();
        range_on_ = ph_.positron_range.enabled;
        range_ = ph_.positron_range.sampler();
        acol_sigma_ = ph_.acollinearity.sigma_rad();
        doi_ = ph_.depth.enabled;
        blur_sigma_ = ph_.blur.sigma();
        const Crystal& c = g_.crystal();
        inv_mu_ = 1.0 / c.mu;
        recorded_depth_ = c.recorded_depth;
        medium_ = ph_.medium;
        medium_on_ = medium_.has_regions();
        covers_on_ = medium_.covers.present();
        scatter_on_ = ph_.scatter.enabled && medium_on_;
        compton_ = ComptonSampler(ph_.scatter.cos_max_angle());
        accepted_ = ph_.scatter.accepted_fraction();
        // The largest chance that an interaction in the medium is a Compton scatter into the
        // energy window, folded into the scattered candidates' rate.
        for (const MediumRegion& r : medium_.regions) {
            compton_bound_ = std::max(compton_bound_, r.mu.compton / r.mu.total() * accepted_);
        }
        range_margin_ = tail_sigmas * ph_.positron_range.max_sigma();
        sp_.blur_margin = tail_sigmas * blur_sigma_;
        // The tilt's angle is sqrt(a^2 + b^2) for its two components, each within 6 sigma.
        sp_.acol_slack = tail_sigmas * std::sqrt(2.0) * acol_sigma_;
        sp_.doi = doi_;
        sp_.scatter = scatter_on_;
        sp_.point_margin = range_margin_;
        sp_.blur_sigma = blur_sigma_;
        sp_.medium = medium_on_ ? &medium_ : nullptr;
        sp_.cover_depth = covers_on_ ? medium_.covers.optical_depth(1.0, 1.0) : 0.0;
        sp_.tabulate_flat(c);
    }

    void run_chunk(const ChunkJob& job, ChunkResult& out) const override {
        const TrackWindow& tw = job.track;
        const std::size_t ntr = tw.tracers;
        if (tw.samples == 0 || !(job.t1 > job.t0)) return;
        const EmissionRates& rates = *job.rates;

        // Categories: per tracer true, scattered; then random.
        std::vector<Sampler> samplers(ntr);
        std::vector<double> cumulative(2 * ntr + 1);
        RandomSources sources{&tw, &rates, std::vector<DirectionBand>(ntr)};
        double total = 0.0;
        for (std::size_t k = 0; k < ntr; ++k) {
            const Box3 box = window_box(tw, k, job.t0, job.t1);
            samplers[k].prepare(g_, box, sp_);
            if (rates.random_per_ms > 0.0) sources.bands[k] = g_.band(box, sp_.blur_margin);
            total += rates.true_per_ms[k] * samplers[k].share(true);
            cumulative[2 * k] = total;
            if (scatter_on_) {
                total += rates.scattered_per_ms[k] * samplers[k].share(false) * compton_bound_;
            }
            cumulative[2 * k + 1] = total;
        }
        total += rates.random_per_ms;
        const std::size_t last = 2 * ntr;
        cumulative[last] = total;
        if (!(total > 0.0)) return;

        ChunkStreams st(job.seed, job.chunk);
        Lanes& w = lanes();
        const double inv_total = 1.0 / total;
        double t = job.t0;
        std::size_t seg = 0;                    // tw.t[seg] <= t < tw.t[seg + 1]
        std::size_t seg_of_slope = tw.samples;  // the segment inv_dt belongs to
        double inv_dt = 0.0;
        bool more = true;
        while (more) {
            // The next batch of candidates: times and categories.
            std::size_t n = 0;
            while (n < Lanes::capacity) {
                t += st.decay.exponential() * inv_total;
                if (!(t < job.t1)) {
                    more = false;
                    break;
                }
                const double u = st.decay.uniform() * total;
                // The first category whose cumulative rate exceeds u (counted without branches
                // for a few tracers).
                std::size_t c = 0;
                if (last <= 16) {
                    for (std::size_t k = 0; k < last; ++k) c += u >= cumulative[k] ? 1 : 0;
                } else {
                    c = std::min(last, pick(cumulative.begin(), cumulative.end(), u));
                }
                w.t[n] = t;
                w.category[n] = static_cast<std::uint32_t>(c);
                ++n;
            }
            if (n == 0) break;
            out.counts.candidates += n;
            // Tracer positions.
            for (std::size_t j = 0; j < n; ++j) {
                w.recorded[j] = 0;
                const std::uint32_t c = w.category[j];
                if (c == last) continue;
                while (seg + 2 < tw.samples && tw.t[seg + 1] <= w.t[j]) ++seg;
                if (seg != seg_of_slope) {
                    seg_of_slope = seg;
                    const double dt = tw.samples > 1 ? tw.t[seg + 1] - tw.t[seg] : 0.0;
                    inv_dt = dt > 0.0 ? 1.0 / dt : 0.0;
                }
                w.p[j] = interpolate(tw, seg, c / 2, w.t[j], inv_dt);
            }
            sort_by_category(w, n, last + 1);
            for (std::size_t c = 0; c < last; ++c) {
                w.n_live = w.first[c + 1] - w.first[c];
                std::copy_n(w.order.begin() + static_cast<std::ptrdiff_t>(w.first[c]), w.n_live,
                            w.live.begin());
                follow(w, samplers[c / 2], c % 2 == 1, st);
            }
            write_batch(out, w, n, last, sources, st);
        }
    }

    EfficiencyEstimate efficiency(const Eigen::Vector3d& point, LorKind kind,
                                  std::uint64_t candidates, std::uint64_t seed) const override {
        Box3 box;
        box.add(point);
        Sampler s;
        s.prepare(g_, box, sp_);
        const bool scattered = kind == LorKind::scattered;
        const double share = s.share(!scattered) * (scattered ? compton_bound_ : 1.0);
        EfficiencyEstimate e;
        e.candidates = candidates;
        if (candidates == 0 || !(share > 0.0) || (scattered && !scatter_on_)) return e;
        ChunkStreams st(seed, 0);
        Lanes& w = lanes();
        std::uint64_t hits = 0;
        for (std::uint64_t done = 0; done < candidates;) {
            const auto n = static_cast<std::size_t>(
                std::min<std::uint64_t>(Lanes::capacity, candidates - done));
            for (std::size_t j = 0; j < n; ++j) {
                w.p[j] = point;
                w.recorded[j] = 0;
                w.live[j] = static_cast<std::uint32_t>(j);
            }
            w.n_live = n;
            follow(w, s, scattered, st);
            for (std::size_t j = 0; j < n; ++j) hits += w.recorded[j];
            done += n;
        }
        const double p = static_cast<double>(hits) / static_cast<double>(candidates);
        e.efficiency = p * share;
        e.standard_error = std::sqrt(p * (1.0 - p) / static_cast<double>(candidates)) * share;
        return e;
    }

  private:
    using V = Eigen::Vector3d;

    static Lanes& lanes() {
        thread_local Lanes w;
        return w;
    }

    static V sample(const TrackWindow& tw, std::size_t i, std::size_t k) {
        const std::size_t j = i * tw.tracers + k;
        return {tw.x[j], tw.y[j], tw.z[j]};
    }

    static V interpolate(const TrackWindow& tw, std::size_t i, std::size_t k, double t) {
        if (tw.samples == 1) return sample(tw, 0, k);
        const double dt = tw.t[i + 1] - tw.t[i];
        return interpolate(tw, i, k, t, dt > 0.0 ? 1.0 / dt : 0.0);
    }
    // The same with inv_dt = 1 / (t[i + 1] - t[i]) given (0 if the samples share a time).
    static V interpolate(const TrackWindow& tw, std::size_t i, std::size_t k, double t,
                         double inv_dt) {
        if (tw.samples == 1) return sample(tw, 0, k);
        const double w = inv_dt > 0.0 ? std::clamp((t - tw.t[i]) * inv_dt, 0.0, 1.0) : 1.0;
        return (1.0 - w) * sample(tw, i, k) + w * sample(tw, i + 1, k);
    }

    // The segment [t[i], t[i + 1]] holding time t (the first or last one outside the samples).
    static std::size_t segment(const TrackWindow& tw, double t) {
        std::size_t i = 0;
        while (i + 2 < tw.samples && tw.t[i + 1] <= t) ++i;
        return i;
    }

    // The box spanned by tracer k over [t0, t1]: interpolated ends and the samples between.
    static Box3 window_box(const TrackWindow& tw, std::size_t k, double t0, double t1) {
        Box3 box;
        box.add(interpolate(tw, segment(tw, t0), k, t0));
        for (std::size_t j = 0; j < tw.samples; ++j) {
            if (tw.t[j] > t0 && tw.t[j] < t1) box.add(sample(tw, j, k));
        }
        box.add(interpolate(tw, segment(tw, t1), k, t1));
        return box;
    }

    // Where the randoms' singles come from: the chunk's track, rates (the shares of each
    // detector's singles by tracer) and, per tracer, a band of directions holding every
    // recordable one from anywhere in its box.
    struct RandomSources {
        const TrackWindow* track;
        const EmissionRates* rates;
        std::vector<DirectionBand> bands;
    };

    // A singles photon from p recorded on detector `head`: isotropic directions in the band
    // (towards the head for flat heads, either way along the axis for a ring), the free path in
    // the crystal (untruncated), the blur and the acceptance, drawn until one is recorded. The
    // band holds every recordable direction, so the recorded point follows the detector's
    // singles distribution exactly. (After 2^20 failures, which needs a tracer that hardly
    // sees the detector, a uniform point of the active area.)
    V singles_endpoint(const V& p, int head, const DirectionBand& band, core::Rng& rng) const {
        const bool two_heads = g_.heads() == 2;
        for (int tries = 0; tries < (1 << 20); ++tries) {
            const double u = band.lo + (band.hi - band.lo) * rng.uniform();
            const double sign =
                two_heads ? (head == 1 ? 1.0 : -1.0) : (rng.uniform() < 0.5 ? -1.0 : 1.0);
            double c = 0.0, sn = 0.0;
            normal_azimuth(rng, c, sn);
            const double s = std::sqrt(std::max(0.0, 1.0 - u * u));
            const V d(s * c, s * sn, sign * u);
            PhotonEntry e;
            if (!g_.enter(p, d, e) || e.head != head) continue;
            double l = 0.0;
            if (doi_) {
                l = rng.exponential() * inv_mu_;
                if (!(l < e.path)) continue;
            } else {
                l = g_.path_to_depth(e, d, recorded_depth_);
            }
            double b1 = 0.0, b2 = 0.0;
            if (blur_sigma_ > 0.0) rng.truncated_normal_pair(tail_sigmas, b1, b2);
            V out;
            if (g_.record(e, d, l, blur_sigma_ * b1, blur_sigma_ * b2, out)) return out;
        }
        return g_.random_endpoint(head, rng);
    }

    // The batch's randoms get their endpoints (in time order: the counting sort keeps it), and
    // its recorded LORs (randoms included) are appended to `out` in time order.
    void write_batch(ChunkResult& out, Lanes& w, std::size_t n, std::size_t last,
                     const RandomSources& src, ChunkStreams& st) const {
        // The randoms' endpoints (in time order: the counting sort keeps it): endpoint 1 on
        // detector 0, endpoint 2 on detector 1 (both on the ring for a ring).
        const V none = V::Constant(std::numeric_limits<double>::quiet_NaN());
        const TrackWindow& tw = *src.track;
        const std::size_t ntr = tw.tracers;
        for (std::size_t k = w.first[last]; k < w.first[last + 1]; ++k) {
            const std::uint32_t j = w.order[k];
            const std::size_t seg = segment(tw, w.t[j]);
            for (int end = 0; end < 2; ++end) {
                const int head = std::min(end, g_.heads() - 1);
                std::size_t tracer = 0;
                if (ntr > 1) {
                    const auto& cum = src.rates->singles_cumulative[static_cast<std::size_t>(head)];
                    const double u = st.randoms.uniform() * cum.back();
                    tracer = std::min(ntr - 1, pick(cum.begin(), cum.end(), u));
                }
                const V p = interpolate(tw, seg, tracer, w.t[j]);
                (end == 0 ? w.r1[j] : w.r2[j]) =
                    singles_endpoint(p, head, src.bands[tracer], st.randoms);
            }
            w.a[j] = none;
            w.p[j] = none;
            w.recorded[j] = 1;
        }
        // The recorded LORs in time order.
        std::size_t m = 0;
        for (std::size_t j = 0; j < n; ++j) {
            w.live[m] = static_cast<std::uint32_t>(j);
            m += w.recorded[j];
        }
        std::size_t row = out.lors.size();
        out.lors.resize(row + m);
        out.truth.resize(row + m);
        for (std::size_t k = 0; k < m; ++k, ++row) {
            const std::uint32_t j = w.live[k];
            const std::uint32_t c = w.category[j];
            const bool random = c == last;
            const auto kind = static_cast<LorKind>(random ? 2 : c % 2);
            put(out, row, w.t[j], w.r1[j], w.r2[j], kind, random ? -1 : static_cast<int>(c / 2),
                w.a[j], w.p[j]);
        }
    }

    // Slots 0..n sorted by category into w.order, category c at w.first[c] .. w.first[c + 1]
    // (counting sort: time order is kept within a category).
    static void sort_by_category(Lanes& w, std::size_t n, std::size_t categories) {
        w.first.assign(categories + 1, 0);
        for (std::size_t j = 0; j < n; ++j) ++w.first[w.category[j] + 1];
        for (std::size_t c = 0; c < categories; ++c) w.first[c + 1] += w.first[c];
        w.next.assign(w.first.begin(), w.first.end() - 1);
        for (std::size_t j = 0; j < n; ++j) {
            w.order[w.next[w.category[j]]++] = static_cast<std::uint32_t>(j);
        }
    }

    // Keeps the live slots for which keep(i, j) holds (i: position in the list, j: slot), in
    // order, without branching on the outcome.
    template <class Keep>
    static void keep_if(Lanes& w, Keep keep) {
        std::size_t m = 0;
        for (std::size_t i = 0; i < w.n_live; ++i) {
            const std::uint32_t j = w.live[i];
            const bool ok = keep(i, j);
            w.live[m] = j;
            m += ok ? 1 : 0;
        }
        w.n_live = m;
    }

    // The candidates w.live[0 .. n_live) (tracer positions set) of one kind through every
    // stage; sets w.recorded and the endpoints of those recorded.
    void follow(Lanes& w, const Sampler& s, bool scattered, ChunkStreams& st) const {
        if (w.n_live == 0) return;
        // Directions are drawn from the tracer position (direction_sampler.hpp), so the
        // positron range is drawn only for the candidates kept.
        keep_if(w, [&](std::size_t, std::uint32_t j) {
            return s.sample(st.emission, w.p[j], !scattered, w.db[j], w.pmb[j], w.pma[j], w.wb[j],
                            w.mb[j]);
        });
        annihilate(w, st);
        if (scattered) {
            // The cheap tests of A's scatter point first, then photon B, then A's deflection,
            // the costliest stage.
            scatter_point(w, st);
            interact(w, w.a, w.db, w.pmb, w.eb, w.lb, st);
            record(w, w.db, w.eb, w.lb, &w.wb, w.r2, st);
            deflect(w, st);
            interact(w, w.oa, w.da, w.pma, w.ea, w.la, st);
            record(w, w.da, w.ea, w.la, nullptr, w.r1, st);
            attenuate(w, true, st);
        } else {
            keep_if(w, [&](std::size_t, std::uint32_t j) {
                return g_.may_record(w.a[j], w.da[j], sp_.blur_margin);
            });
            interact(w, w.a, w.da, w.pma, w.ea, w.la, st);
            interact(w, w.a, w.db, w.pmb, w.eb, w.lb, st);
            record(w, w.da, w.ea, w.la, nullptr, w.r1, st);
            record(w, w.db, w.eb, w.lb, &w.wb, w.r2, st);
            if (medium_on_ | covers_on_) attenuate(w, false, st);
        }
        // r1 holds A's point and r2 B's; endpoint 1 is on the lower-numbered head (the
        // exchange is a selection, not a branch: which head B reached is a coin toss).
        for (std::size_t i = 0; i < w.n_live; ++i) {
            const std::uint32_t j = w.live[i];
            const int ha = w.ea[j].head, hb = w.eb[j].head;
            const bool exchange = ha > hb;
            const V p1 = w.r1[j], p2 = w.r2[j];
            for (int k = 0; k < 3; ++k) {
                w.r1[j][k] = exchange ? p2[k] : p1[k];
                w.r2[j][k] = exchange ? p1[k] : p2[k];
            }
            w.recorded[j] = G::valid_pair(ha, hb) ? 1 : 0;
        }
    }

    // Annihilation points, the tracer position plus the positron range (4 normals each), and
    // photon A's direction, back to back with B but for the acollinearity (2 normals each).
    void annihilate(Lanes& w, ChunkStreams& st) const {
        double* zr = w.draws.data();
        double* za = zr + 4 * Lanes::capacity;
        if (range_on_) fill_truncated_normals(st.range, 4 * w.n_live, zr);
        const bool acol = acol_sigma_ > 0.0;
        if (acol) fill_truncated_normals(st.acollinearity, 2 * w.n_live, za);
        for (std::size_t i = 0; i < w.n_live; ++i) {
            const std::uint32_t j = w.live[i];
            w.a[j] = range_on_ ? V(w.p[j] + range_.offset_from(zr + 4 * i)) : w.p[j];
            w.da[j] = acol ? acollinear_tilt(w.db[j], acol_sigma_ * za[2 * i],
                                             acol_sigma_ * za[2 * i + 1])
                           : V(-w.db[j]);
        }
    }

    // Photon A of a scattered candidate, first its scatter point: where the optical depth of
    // its path from the annihilation point reaches a free one, tau ~ Exp(1) (scatter stream);
    // if it leaves the medium or reaches the detectors' surface first it is not scattered (that
    // decay is counted among the trues). No path in the candidate's region of directions is
    // deeper than tau_max (MediumBounds::scatter = 1 - exp(-tau_max), folded into the rate), so
    // tau is drawn within [0, tau_max]. The interaction there is a Compton scatter into the
    // energy window with probability (mu_C / mu) accepted_fraction (scatter.hpp; else it is
    // absorbed, or scattered out of the window), drawn over its largest value in the medium,
    // compton_bound_, which the rate carries. From the scatter point the photon can only be
    // recorded on the face opposite B's head, at no more than the crystal path the geometry
    // bounds (scatter_path_bound); the chance that it interacts is at most pmax, the
    // interaction probability of that path. So it goes on with probability pmax (depth
    // stream), its free path in the crystal then drawn truncated by pmax: the same as an
    // untruncated draw, but most photons that would pass through the crystal are dropped
    // before their deflection is computed.
    void scatter_point(Lanes& w, ChunkStreams& st) const {
        double* u = w.draws.data();
        for (std::size_t i = 0; i < w.n_live; ++i) u[i] = st.depth.uniform();
        keep_if(w, [&](std::size_t i, std::uint32_t j) {
            const V& a = w.a[j];
            const V& da = w.da[j];
            // tau ~ Exp(1) within the bound of A's optical depth (the rest cannot scatter).
            const double tau = -core::fast_log(1.0 - st.scatter.uniform() * w.mb[j].scatter);
            const double kind = st.scatter.uniform();
            const double reach = g_.distance_to_surface(a, da);
            double s = 0.0;
            Attenuation mu;
            const bool inside = medium_.depth_point(a, da, reach, tau, s, mu);
            w.oa[j] = a + s * da;
            const double bound = g_.scatter_path_bound(w.oa[j], w.db[j], sp_.blur_margin);
            // The interaction probability of that path, bounded from the table (no exp).
            w.pma[j] = sp_.flat_pmax_at(g_.crystal().thickness / bound);
            const bool compton = kind * mu.total() * compton_bound_ < mu.compton * accepted_;
            return inside & compton & (u[i] < w.pma[j]);
        });
    }

    // Then its Klein-Nishina deflection at the scatter point, with a uniform azimuth; its
    // energy becomes 511 keV / (2 - cos theta).
    void deflect(Lanes& w, ChunkStreams& st) const {
        keep_if(w, [&](std::size_t, std::uint32_t j) {
            const V& da = w.da[j];
            const double c = compton_.sample(st.scatter);
            const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
            double ca = 0.0, sa = 0.0;
            normal_azimuth(st.scatter, ca, sa);
            V e1, e2;
            orthonormal_basis(da, e1, e2);
            const V ds = c * da + sn * (ca * e1 + sa * e2);  // a unit vector
            w.da[j] = ds;
            w.ka[j] = 1.0 / (2.0 - c);
            return g_.may_record(w.oa[j], ds, sp_.blur_margin);
        });
    }

    // Both photons must leave the medium and cross the head covers unscattered: one uniform
    // (attenuation stream) against exp(-tau_A - tau_B) over the candidate's bound of it
    // (MediumBounds::survival, which its rate carries), each optical depth taken along the
    // photon's path up to its entry into the crystal (A from its scatter point, at its
    // scattered energy, for a scattered candidate), the covers' along the slant path
    // t / cos theta.
    void attenuate(Lanes& w, bool scattered, ChunkStreams& st) const {
        double* u = w.draws.data();
        for (std::size_t i = 0; i < w.n_live; ++i) u[i] = st.attenuation.uniform();
        const HeadCovers& covers = medium_.covers;
        keep_if(w, [&](std::size_t i, std::uint32_t j) {
            const V& oa = scattered ? w.oa[j] : w.a[j];
            const double ka = scattered ? w.ka[j] : 1.0;
            double tau = 0.0;
            if (medium_on_) {
                tau +=
                    medium_.optical_depth(w.a[j], w.db[j], (w.eb[j].point - w.a[j]).norm()).total();
                tau += medium_.optical_depth_at(oa, w.da[j], (w.ea[j].point - oa).norm(), ka);
            }
            if (covers_on_) {
                tau += covers.optical_depth(1.0, g_.face_cos(w.eb[j], w.db[j])) +
                       covers.optical_depth(ka, g_.face_cos(w.ea[j], w.da[j]));
            }
            return u[i] * w.mb[j].survival < std::exp(-tau);
        });
    }

    // Each live photon (origin o, direction d) must reach a front face and interact in the
    // crystal: a free path truncated with factor pmax (depth stream), shorter than the path
    // through the crystal. Without depth of interaction, the path to the recorded depth.
    void interact(Lanes& w, const std::array<V, Lanes::capacity>& o,
                  const std::array<V, Lanes::capacity>& d,
                  const std::array<double, Lanes::capacity>& pmax,
                  std::array<PhotonEntry, Lanes::capacity>& e,
                  std::array<double, Lanes::capacity>& l, ChunkStreams& st) const {
        if (!doi_) {
            keep_if(w, [&](std::size_t, std::uint32_t j) {
                if (!g_.enter(o[j], d[j], e[j])) return false;
                l[j] = g_.path_to_depth(e[j], d[j], recorded_depth_);
                return true;
            });
            return;
        }
        double* u = w.draws.data();
        for (std::size_t i = 0; i < w.n_live; ++i) u[i] = st.depth.uniform();
        keep_if(w, [&](std::size_t i, std::uint32_t j) {
            const bool entered = g_.enter(o[j], d[j], e[j]);
            l[j] = -core::fast_log(1.0 - u[i] * pmax[j]) * inv_mu_;
            return entered & (l[j] < e[j].path);
        });
    }

    // The recorded position of each live photon after blur (2 normals each, blur stream; in
    // its blur window if it has one), kept if it falls on an active area.
    void record(Lanes& w, const std::array<V, Lanes::capacity>& d,
                const std::array<PhotonEntry, Lanes::capacity>& e,
                const std::array<double, Lanes::capacity>& l,
                const std::array<BlurWindow, Lanes::capacity>* windows,
                std::array<V, Lanes::capacity>& r, ChunkStreams& st) const {
        double* z = w.draws.data();
        const double sigma = blur_sigma_;
        if (sigma > 0.0) {
            fill_truncated_normals(st.blur, 2 * w.n_live, z);
        } else {
            std::fill_n(z, 2 * w.n_live, 0.0);
        }
        keep_if(w, [&](std::size_t i, std::uint32_t j) {
            double bx = z[2 * i], by = z[2 * i + 1];
            if (windows && sigma > 0.0) {
                const BlurWindow& win = (*windows)[j];
                bx = windowed_deviate(bx, win.x, st.blur);
                by = windowed_deviate(by, win.y, st.blur);
            }
            return g_.record(e[j], d[j], l[j], sigma * bx, sigma * by, r[j]);
        });
    }

    // Writes row `row` (already allocated) of the output.
    static void put(ChunkResult& out, std::size_t row, double t, const V& r1, const V& r2,
                    LorKind kind, int tracer, const V& a, const V& p) {
        core::LorBlock& l = out.lors;
        l.t[row] = t;
        l.x1[row] = r1.x();
        l.y1[row] = r1.y();
        l.z1[row] = r1.z();
        l.x2[row] = r2.x();
        l.y2[row] = r2.y();
        l.z2[row] = r2.z();
        out.truth.set(row, kind, tracer, a.x(), a.y(), a.z(), p.x(), p.y(), p.z());
        ++out.counts.recorded[static_cast<int>(kind)];
    }

    G g_;
    Physics ph_;
    bool range_on_ = true;
    PositronRange::Sampler range_;
    double acol_sigma_ = 0.0;
    bool doi_ = true;
    double blur_sigma_ = 0.0;
    double inv_mu_ = 0.0, recorded_depth_ = 0.0;
    Medium medium_;
    bool medium_on_ = false, covers_on_ = false;
    bool scatter_on_ = false;
    ComptonSampler compton_;
    double accepted_ = 0.0, compton_bound_ = 0.0;
    double range_margin_ = 0.0;
    SamplerParams sp_;
};

// Compiled in event_loop.cpp.
extern template class EngineFor<ParallelPlates>;
extern template class EngineFor<Cylinder>;

}  // namespace peptkit::forward
