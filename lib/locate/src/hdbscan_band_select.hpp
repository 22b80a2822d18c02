// The band of a core distance, shared by HDBSCAN's two core-distance paths (hdbscan.cpp's
// brute force and hdbscan_core_distances.hpp): its bounds, the distances split at it, and the
// selection of the k-th value
// among the few dozen to few hundred squared distances within it.
//
// Bounds. For a point q whose core distance c_q is known, at distance d from p, the triangle
// inequality bounds the core distance c of p: c_q - d <= c <= c_q + d (the k neighbours of q and
// q itself are k + 1 points within d + c_q of p, at least k of them not p; and the other way
// round). narrow_band takes the tightest over a few points q (square roots in a vectorised loop,
// without errno: the file is built with -fno-math-errno). The callers widen the band by a
// relative 1e-9 and check their result by counting, so rounding in the bounds cannot change it.
//
// Selection.
// While many values are left, seven pivots cut [lo, hi] into eight equal parts, one vectorised
// pass counts the values below each, and only the part holding rank r is kept (exact: the parts
// are defined by the same comparisons as the counts, so rounding in the pivots moves values
// between parts but loses none); then std::nth_element on the few left. Faster than
// std::nth_element alone, which spends most of its time mispredicting on such inputs.
#pragma once

#include <cstddef>

namespace peptkit::locate::hdbscan_detail {

// Narrows [lo, hi] (distances, not squared) to c_q - d <= c <= c_q + d over the m points q
// (coordinates x, y, z, core distances c, not squared) at distances d from p = (px, py, pz).
void narrow_band(const double* x, const double* y, const double* z, const double* c, std::size_t m,
                 double px, double py, double pz, double& lo, double& hi);

// The squared distances d2 = dx*dx + dy*dy + dz*dz (summed in that order, as every distance of
// HDBSCAN) from p = (px, py, pz) to the m points x, y, z, into row[0..m): returns how many are
// below lower2 and appends those within [lower2, upper2] to band at `count`, which it advances.
// Blocks of 16 with none within are not copied from (a vectorised test); with the points in
// Z order or tree order, the values within come in runs.
std::size_t split_at_band(const double* x, const double* y, const double* z, std::size_t m,
                          double px, double py, double pz, double lower2, double upper2,
                          double* row, double* band, std::size_t& count);

// The r-th smallest (from 0, r < m) of v[0..m), all in [lo, hi] (hi may be +infinity); v is
// reordered.
double select_rank(double* v, std::size_t m, std::size_t r, double lo, double hi);

}  // namespace peptkit::locate::hdbscan_detail
