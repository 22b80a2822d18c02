// The r-th smallest of m values known to lie in [lo, hi]: the selection step of HDBSCAN's core
// distances (hdbscan.cpp's brute force and hdbscan_core_distances.hpp), on the few dozen to few
// hundred values of a band of squared distances.
//
// While many values are left, seven pivots cut [lo, hi] into eight equal parts, one vectorised
// pass counts the values below each, and only the part holding rank r is kept (exact: the parts
// are defined by the same comparisons as the counts, so rounding in the pivots moves values
// between parts but loses none); then std::nth_element on the few left. Faster than
// std::nth_element alone, which spends most of its time mispredicting on such inputs.
#pragma once

#include <cstddef>

namespace peptkit::locate::hdbscan_detail {

// The r-th smallest (from 0, r < m) of v[0..m), all in [lo, hi] (hi may be +infinity); v is
// reordered.
double select_rank(double* v, std::size_t m, std::size_t r, double lo, double hi);

}  // namespace peptkit::locate::hdbscan_detail
