// The band of a core distance: its bounds and the selection in it (hdbscan_band_select.hpp).
#include "hdbscan_band_select.hpp"

#include <algorithm>
#include <cmath>

#include "vector_kernel.hpp"

namespace peptkit::locate::hdbscan_detail {

namespace {

// (PEPTKIT_KERNEL: vector_kernel.hpp.)

// Counts, for the pivots p[0..7), the values of v[0..m) below each.
PEPTKIT_KERNEL void count_below(const double* v, std::size_t m, const double* p, double* below) {
    double c0 = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0, c5 = 0, c6 = 0;
    const double p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3], p4 = p[4], p5 = p[5], p6 = p[6];
#pragma omp simd reduction(+ : c0, c1, c2, c3, c4, c5, c6)
    for (std::size_t j = 0; j < m; ++j) {
        const double a = v[j];
        c0 += a < p0 ? 1.0 : 0.0;
        c1 += a < p1 ? 1.0 : 0.0;
        c2 += a < p2 ? 1.0 : 0.0;
        c3 += a < p3 ? 1.0 : 0.0;
        c4 += a < p4 ? 1.0 : 0.0;
        c5 += a < p5 ? 1.0 : 0.0;
        c6 += a < p6 ? 1.0 : 0.0;
    }
    below[0] = c0, below[1] = c1, below[2] = c2, below[3] = c3;
    below[4] = c4, below[5] = c5, below[6] = c6;
}

}  // namespace

PEPTKIT_KERNEL void narrow_band(const double* x, const double* y, const double* z, const double* c,
                                std::size_t m, double px, double py, double pz, double& lo,
                                double& hi) {
    double l = lo, h = hi;
#pragma omp simd reduction(max : l) reduction(min : h)
    for (std::size_t j = 0; j < m; ++j) {
        double dx = px - x[j], dy = py - y[j], dz = pz - z[j];
        double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        double up = c[j] + d, down = c[j] - d;
        h = up < h ? up : h;
        l = down > l ? down : l;
    }
    lo = l;
    hi = h;
}

PEPTKIT_KERNEL std::size_t split_at_band(const double* x, const double* y, const double* z,
                                         std::size_t m, double px, double py, double pz,
                                         double lower2, double upper2, double* row, double* band,
                                         std::size_t& count) {
    constexpr std::size_t block_size = 16;
    double below = 0.0;
    std::size_t c = count;
    for (std::size_t j = 0; j < m; j += block_size) {
        const std::size_t len = std::min(block_size, m - j);
        double* r = row + j;
        double under = 0.0, within = 0.0;
#pragma omp simd reduction(+ : under, within)
        for (std::size_t t = 0; t < len; ++t) {
            double dx = px - x[j + t], dy = py - y[j + t], dz = pz - z[j + t];
            double dd = dx * dx + dy * dy + dz * dz;
            r[t] = dd;
            under += dd < lower2 ? 1.0 : 0.0;
            within += (dd >= lower2) & (dd <= upper2) ? 1.0 : 0.0;
        }
        below += under;
        if (within > 0.0) {
            for (std::size_t t = 0; t < len; ++t) {
                band[c] = r[t];
                c += (r[t] >= lower2) & (r[t] <= upper2);
            }
        }
    }
    count = c;
    return static_cast<std::size_t>(below);
}

double select_rank(double* v, std::size_t m, std::size_t r, double lo, double hi) {
    constexpr std::size_t small = 32;
    while (m > small && hi > lo) {
        double p[9], below[9];
        p[0] = lo;
        for (int t = 1; t < 8; ++t) p[t] = lo + (hi - lo) * (t / 8.0);
        count_below(v, m, p + 1, below + 1);
        below[0] = 0.0;
        below[8] = static_cast<double>(m);
        p[8] = hi;
        // The part [p[t], p[t + 1]) (the last one closed) holding rank r.
        int t = 7;
        while (static_cast<double>(r) < below[t]) --t;
        const double from = p[t], to = p[t + 1];
        const bool last = t == 7;
        std::size_t kept = 0;
        for (std::size_t j = 0; j < m; ++j) {
            const double a = v[j];
            v[kept] = a;
            kept += (a >= from) & (last ? a <= to : a < to);
        }
        if (kept == m) break;  // no progress: equal values, or the range too fine to cut
        r -= static_cast<std::size_t>(below[t]);
        m = kept;
        lo = from;
        hi = to;
    }
    std::nth_element(v, v + r, v + m);
    return v[r];
}

}  // namespace peptkit::locate::hdbscan_detail
