// The Gaussian terms of the scanner model (detector blur, positron range, acollinearity) drawn
// from the standard normal truncated at +-6 standard deviations, and the blur deviates drawn
// within a window of it.
//
// Truncation. A deviate beyond +-tail_sigmas (6) is redrawn: 2e-9 of the draws (2 Phi(-6)).
// This makes every bound of the event loop exact (event_loop.hpp): no blur moves a position by
// more than 6 sigma, no positron travels more than 6 sigma along an axis, no photon is tilted by
// more than 6 sigma.
//
// Windows. Photon B of a candidate whose line crosses a face outside the active area can only be
// recorded if the blur brings it back (direction_sampler.hpp), so its deviate is drawn from the
// truncated normal restricted to a window [lo, hi] along each axis of the face, lo = -inf or
// lo >= 0, hi = +inf or hi <= 0: without a bounded side, the deviate itself; from 0, its
// absolute value with the window's sign (the half-normal); else the tail beyond the window's
// edge a > 0, by exponential proposals of rate alpha = (a + sqrt(a^2 + 4)) / 2 above a, kept
// with probability exp(-(z - alpha)^2 / 2) (C. P. Robert, "Simulation of truncated normal
// variables", Stat. Comput. 5 (1995) 121), and below the truncation.
#pragma once

#include <cmath>
#include <cstddef>

#include "peptkit/core/random.hpp"

namespace peptkit::forward {

inline constexpr double tail_sigmas = 6.0;

// Fills out[0..n) with normal deviates truncated at +-6 from `rng`, two per draw; out must
// have room for n + 1 values (the last pair may spill one).
inline void fill_truncated_normals(core::Rng& rng, std::size_t n, double* out) {
    for (std::size_t k = 0; k < n; k += 2)
        rng.truncated_normal_pair(tail_sigmas, out[k], out[k + 1]);
}

// N(0, 1) restricted to [a, limit], 0 < a < limit (Robert's method, see the file comment).
inline double normal_tail(core::Rng& rng, double a, double limit) {
    const double alpha = 0.5 * (a + std::sqrt(a * a + 4.0));
    for (;;) {
        const double z = a + rng.exponential() / alpha;
        const double t = z - alpha;
        if (rng.uniform() <= std::exp(-0.5 * t * t) && z <= limit) return z;
    }
}

// The deviates (in standard deviations) allowed along one axis: unbounded sides are infinite; a
// bounded side is 0 or positive (lo) or 0 or negative (hi).
struct DeviateWindow {
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    bool bounded() const { return lo > -HUGE_VAL || hi < HUGE_VAL; }
};

// A deviate in the window w of the normal truncated at +-tail_sigmas, from z, a deviate of that
// truncated normal: z itself without a window, |z| or -|z| for a window from 0, else a draw of
// the tail beyond the window's edge from `rng`.
inline double windowed_deviate(double z, const DeviateWindow& w, core::Rng& rng) {
    if (!w.bounded()) return z;
    const bool upper = w.lo > -HUGE_VAL;  // the window lies above its edge
    const double edge = upper ? w.lo : -w.hi;
    const double x = edge == 0.0 ? std::abs(z) : normal_tail(rng, edge, tail_sigmas);
    return upper ? x : -x;
}

}  // namespace peptkit::forward
