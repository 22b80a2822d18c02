// A record cut into equal intervals of time (the revolutions of the drum, T = 2 pi / omega, or
// the periods of its cross-section, T / n): interval k holds the samples with
// t0 + k T <= t < t0 + (k + 1) T. Its coverage is the time its samples stand for, samples x the
// sample interval, over T (at most 1): 1 for a whole interval, less for the record's ends.
// Times in s.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace peptkit::sim_analysis {

struct Interval {
    long index = 0;                    // k
    double start = 0.0, end = 0.0;     // s: t0 + k T, t0 + (k + 1) T
    std::size_t first = 0, count = 0;  // the samples [first, first + count)
    double coverage = 0.0;
};

// The intervals of length `length` (s, > 0) from `origin` that hold samples of `t` (increasing,
// evenly spaced by `interval`), in order; those without samples are left out.
std::vector<Interval> split_record(std::span<const double> t, double interval, double origin,
                                   double length);

}  // namespace peptkit::sim_analysis
