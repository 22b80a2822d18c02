// The structure of the peaks of E(t) that the Letter describes for the pentagram (the text
// around Fig. 3): "local maxima preceding each of the main peaks" and "the initial maximum in E
// is markedly higher than the following peaks". Measured per period of the cross-section,
// T_n = 2 pi / (n omega) (docs/analysis.md, "Peaks"):
//
// Periods. Their boundaries are the fitted model's minima (cos2_fit.hpp), omega t = theta_0 +
// 2 pi k / n, so that each holds one of the model's maxima halfway. The record's first stretch,
// from its start to the first boundary, is a period of its own when it covers at least half a
// period, and is joined to the next one otherwise (it holds the bed's start from rest, not a peak
// of its own). A period is counted in the statistics below when the samples cover at least half of
// it (the record's last stretch may not).
//
// Main peak: the largest E of the period (the first such sample). Its height h = E_main - E_min
// over the period's lowest sample.
//
// Secondary maxima: the samples i from the period's start to before its main peak that are local
// maxima (E_{i-1} < E_i >= E_{i+1}) with a prominence of at least `prominence` x h (0.2 by
// default: a DEM's E(t) carries bumps of 10 to 20 % of a period's rise lasting 50 to 100 ms,
// the flowing layer's own fluctuations, measured in the Letter's pentagon at F = 50 %). The
// prominence is the topographic one, as scipy.signal's peak_prominences computes it over the
// whole record: E_i minus the higher of the two lowest E between i and the nearest sample
// higher than E_i on each side (or the record's end on that side). On the right that sample is
// at the latest the main peak; on the left it is usually the previous period's main peak, so
// a bump just after a boundary is measured from the valley before it.
//
// Verdicts: secondary maxima are "present" when at least half of the counted periods have one.
// The first peak's ratio: the main peak of the first counted period over the mean of the main
// peaks of the other counted periods (NaN with fewer than two); "markedly higher" at a ratio of
// `first_ratio` (1.2) or more.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace peptkit::sim_analysis {

struct PeakOptions {
    double prominence = 0.2;   // of the period's rise h, for a secondary maximum to count
    double first_ratio = 1.2;  // the first peak's ratio from which it is "markedly higher"
};

struct SecondaryMaximum {
    double time = 0.0, value = 0.0;  // s, J
    double prominence = 0.0;         // as a fraction of the period's rise h
};

struct PeriodPeaks {
    double start = 0.0, end = 0.0;  // s: the period's boundaries (the first may start at t = 0)
    double coverage = 0.0;          // the samples' share of a period (more for a joined one)
    bool counted = false;
    double main_time = 0.0, main_value = 0.0;  // s, J
    double rise = 0.0;                         // h, J
    std::vector<SecondaryMaximum> secondary;   // in time order
};

struct PeakStructure {
    std::vector<PeriodPeaks> periods;
    std::size_t counted = 0, with_secondary = 0;  // counted periods, and those with a secondary
    bool secondary_present = false;
    double first_ratio = 0.0;  // NaN with fewer than two counted periods
    bool first_higher = false;
    PeakOptions options;
};

// Of E at times t (s, evenly spaced by `interval`), for a drum of order n >= 3 turning at omega
// (rad/s) whose fitted model has its minima at theta_0 (rad).
PeakStructure peak_structure(std::span<const double> t, std::span<const double> e, double interval,
                             double omega, int order, double theta0, const PeakOptions& options);

}  // namespace peptkit::sim_analysis
