// The closed-form normal contact of the linear spring-dashpot (linear_normal.hpp): a contact of
// reduced mass m, stiffness k_n = m K and damping gamma_n = m G, with
//     K = (pi^2 + ln^2 e) / t_c^2,   G = -2 ln(e) / t_c,
// entered at the speed v0, is the damped oscillator delta'' = -K delta - G delta', delta(0) = 0,
// delta'(0) = v0:
//     delta(t) = v0 / w e^(-eta t) sin(w t),   eta = G / 2 = -ln(e) / t_c,   w = pi / t_c,
//     f_n(t) = m max(0, K delta + G delta').
// The force, never attractive, first vanishes at t* = (pi - atan2(G w, K - G eta)) / w < t_c,
// while delta > 0: the spheres separate then, at the rebound speed -delta'(t*), a little above
// e v0 (e = 0.1: 0.25 v0; 0.5: 0.55 v0; 0.8: 0.81 v0; 1: v0). After t* they fly apart freely.
// The reference the DEM's tests and its validation study (validation.hpp) compare against.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace peptkit::sim {

class NormalContactSolution {
  public:
    // t_c (s) > 0, 0 < e <= 1, v0 (m/s) the approach speed.
    NormalContactSolution(double contact_time, double restitution, double v0) : v0_(v0) {
        constexpr double pi = std::numbers::pi;
        const double ln_e = std::log(restitution);
        K_ = (pi * pi + ln_e * ln_e) / (contact_time * contact_time);
        G_ = -2.0 * ln_e / contact_time;
        eta_ = G_ / 2.0;
        w_ = pi / contact_time;
        t_star_ = (pi - std::atan2(G_ * w_, K_ - G_ * eta_)) / w_;
    }
    // K = k_n / m (1/s^2).
    double stiffness() const { return K_; }
    // When the force vanishes and the spheres separate (s).
    double t_star() const { return t_star_; }
    // The separation speed (m/s).
    double rebound_speed() const { return -rate(t_star_); }
    // delta(t) (m): the oscillation until t*, then the free separation (0 once apart).
    double overlap(double t) const {
        if (t <= 0.0) return 0.0;
        if (t < t_star_) return oscillation(t);
        return std::max(0.0, oscillation(t_star_) + rate(t_star_) * (t - t_star_));
    }
    // delta'(t) (m/s), constant after t*.
    double rate(double t) const {
        if (t <= 0.0) return v0_;
        const double s = std::min(t, t_star_);
        return v0_ * std::exp(-eta_ * s) * (std::cos(w_ * s) - eta_ / w_ * std::sin(w_ * s));
    }
    // f_n / m (m/s^2).
    double force_per_mass(double t) const {
        if (t <= 0.0 || t >= t_star_) return 0.0;
        return std::max(0.0, K_ * overlap(t) + G_ * rate(t));
    }

  private:
    double oscillation(double t) const { return v0_ / w_ * std::exp(-eta_ * t) * std::sin(w_ * t); }
    double v0_, K_, G_, eta_, w_, t_star_;
};

}  // namespace peptkit::sim
