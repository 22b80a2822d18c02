// The sliding-window velocity fit: exact for motions of the fit's degree (also at the ends,
// where the window is shifted), close for a circle, degenerate windows, options, threads; the
// normal equations against GSL's QR (the reference) on random, uneven, nearly singular and
// repeated time spacings, and the QR fallback and its count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/velocity_fit.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::fields;

// Times 0, ~1, ~2, ... ms with a random jitter (PEPT locations are not equally spaced).
std::vector<double> jittered_times(std::size_t n, unsigned seed, double jitter = 0.4) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) + u(rng);
    return t;
}

template <class Position>
TracerPath path_of(const std::vector<double>& t, Position position) {
    TracerPath p;
    p.t = t;
    for (double ti : t) {
        const auto r = position(ti);
        p.x.push_back(r[0]);
        p.y.push_back(r[1]);
        p.z.push_back(r[2]);
    }
    return p;
}

TEST(FieldsVelocityFit, LinearMotionIsExactAtEveryLocation) {
    const auto t = jittered_times(40, 1);
    TracerPath p = path_of(t, [](double s) {
        return std::array<double, 3>{3.0 + 0.25 * s, -1.0 - 0.5 * s, 7.0 + 0.125 * s};
    });
    for (std::size_t degree : {1u, 2u, 3u}) {
        VelocityFitOptions o;
        o.window = 7;
        o.degree = degree;
        const VelocityFitReport r = fit_velocities(p, o);
        EXPECT_EQ(r.points, 40u);
        EXPECT_EQ(r.degenerate, 0u);
        ASSERT_TRUE(p.has_velocity());
        for (std::size_t i = 0; i < p.size(); ++i) {
            EXPECT_NEAR(p.vx[i], 0.25, 1e-12) << i;
            EXPECT_NEAR(p.vy[i], -0.5, 1e-12) << i;
            EXPECT_NEAR(p.vz[i], 0.125, 1e-12) << i;
        }
    }
}

TEST(FieldsVelocityFit, QuadraticIsExactWithDegreeTwoAndNotWithDegreeOneAtTheEnds) {
    // Large times (a recording an hour in): centring the time keeps the fit accurate.
    auto t = jittered_times(30, 2);
    for (double& s : t) s += 3.6e6;
    auto position = [](double s) {
        const double u = s - 3.6e6;
        return std::array<double, 3>{1.0 + 0.3 * u - 0.02 * u * u, 0.01 * u * u, -2.0 * u};
    };
    TracerPath p = path_of(t, position);
    VelocityFitOptions o;
    o.window = 5;
    o.degree = 2;
    fit_velocities(p, o);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double u = t[i] - 3.6e6;
        EXPECT_NEAR(p.vx[i], 0.3 - 0.04 * u, 1e-7) << i;
        EXPECT_NEAR(p.vy[i], 0.02 * u, 1e-7) << i;
        EXPECT_NEAR(p.vz[i], -2.0, 1e-7) << i;
    }
    // The control: a straight line through a shifted window misses the curvature at the ends.
    o.degree = 1;
    fit_velocities(p, o);
    EXPECT_GT(std::abs(p.vx.front() - 0.3), 0.02);
    EXPECT_GT(std::abs(p.vx.back() - (0.3 - 0.04 * (t.back() - 3.6e6))), 0.02);
}

TEST(FieldsVelocityFit, CircleAtConstantAngularSpeedGivesTheTangentialSpeed) {
    // Radius 50 mm, one revolution per second: speed 2 pi 50 / 1000 mm/ms.
    const double r = 50.0, w = 2.0 * std::numbers::pi / 1000.0;
    const auto t = jittered_times(2000, 3, 0.3);
    TracerPath p = path_of(t, [&](double s) {
        return std::array<double, 3>{r * std::cos(w * s), r * std::sin(w * s), 5.0};
    });
    VelocityFitOptions o;
    o.window = 9;
    o.degree = 2;
    fit_velocities(p, o);
    // Relative errors of the speed: where the window is centred, and at the ends (shifted).
    double worst_speed = 0.0, worst_end = 0.0, worst_radial = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double speed = std::hypot(p.vx[i], p.vy[i], p.vz[i]);
        const double e = std::abs(speed - r * w) / (r * w);
        double& worst = i < 4 || i + 4 >= p.size() ? worst_end : worst_speed;
        worst = std::max(worst, e);
        // Tangential: perpendicular to the radius.
        const double radial = (p.vx[i] * p.x[i] + p.vy[i] * p.y[i]) / (r * speed);
        worst_radial = std::max(worst_radial, std::abs(radial));
        EXPECT_NEAR(p.vz[i], 0.0, 1e-12);
    }
    // A degree-2 fit errs by the order of (w h)^2 / 10 with h = 4 ms the half window (w h =
    // 0.025; measured 9e-5), a few times more at the ends where the window is shifted (2.4e-4).
    std::printf("circle: speed error %.2e (middle), %.2e (ends); radial %.2e\n", worst_speed,
                worst_end, worst_radial);
    EXPECT_LT(worst_speed, 2e-4);
    EXPECT_LT(worst_end, 1e-3);
    EXPECT_LT(worst_radial, 1e-4);
}

TEST(FieldsVelocityFit, ShortPathsDuplicateTimesAndOptions) {
    // Two locations: the difference quotient.
    TracerPath two;
    two.t = {1.0, 3.0};
    two.x = {0.0, 4.0};
    two.y = {1.0, 1.0};
    two.z = {2.0, 0.0};
    VelocityFitOptions o;
    fit_velocities(two, o);
    EXPECT_DOUBLE_EQ(two.vx[0], 2.0);
    EXPECT_DOUBLE_EQ(two.vx[1], 2.0);
    EXPECT_DOUBLE_EQ(two.vz[0], -1.0);
    // Repeated times: fitted at the degree the distinct times allow; one time only: 0, counted.
    TracerPath dup;
    dup.t = {0.0, 1.0, 1.0, 1.0, 2.0, 3.0, 3.0};
    for (double s : dup.t) {
        dup.x.push_back(2.0 * s);
        dup.y.push_back(0.0);
        dup.z.push_back(0.0);
    }
    EXPECT_EQ(fit_velocities(dup, o).degenerate, 0u);
    for (double v : dup.vx) EXPECT_NEAR(v, 2.0, 1e-12);
    TracerPath still;
    still.t = {5.0, 5.0, 5.0};
    still.x = still.y = still.z = {1.0, 1.0, 1.0};
    EXPECT_EQ(fit_velocities(still, o).degenerate, 3u);
    EXPECT_EQ(still.vx, (std::vector<double>{0.0, 0.0, 0.0}));
    // Options.
    for (auto [window, degree] :
         {std::pair<std::size_t, std::size_t>{6, 2}, {1, 0}, {3, 0}, {5, 5}, {2, 1}}) {
        VelocityFitOptions bad;
        bad.window = window;
        bad.degree = degree;
        EXPECT_THROW(fit_velocities(two, bad), ParameterError) << window << " " << degree;
    }
    // The messages name the parameters, not a program's options.
    auto message = [](std::size_t window, std::size_t degree) {
        VelocityFitOptions bad;
        bad.window = window;
        bad.degree = degree;
        try {
            bad.validate();
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(6, 2),
              "velocity window: the window of a velocity fit must be an odd number of locations "
              ">= 3, got 6");
    EXPECT_EQ(message(5, 5),
              "velocity degree: the degree of a velocity fit must be >= 1 and below the window "
              "(5), got 5");
}

TEST(FieldsVelocityFit, ResultsIndependentOfTheThreadCount) {
    std::vector<TracerPath> paths;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.5);
    for (std::size_t k = 0; k < 12; ++k) {
        const std::size_t n = k == 0 ? 9000 : 3 + 50 * k;  // one path longer than a chunk
        TracerPath p = path_of(jittered_times(n, static_cast<unsigned>(k)), [&](double s) {
            return std::array<double, 3>{std::sin(s / 50) * 40 + noise(rng), s * 0.1 + noise(rng),
                                         noise(rng)};
        });
        paths.push_back(std::move(p));
    }
    auto one = paths, two = paths;
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    fit_velocities(one, VelocityFitOptions{});
    omp_set_num_threads(2);
    fit_velocities(two, VelocityFitOptions{});
    omp_set_num_threads(before);
    for (std::size_t k = 0; k < paths.size(); ++k) {
        EXPECT_EQ(one[k].vx, two[k].vx);
        EXPECT_EQ(one[k].vy, two[k].vy);
        EXPECT_EQ(one[k].vz, two[k].vz);
    }
    // Noise: the fitted velocity scatters around the truth without bias (0.1 mm/ms along y).
    double mean = 0.0;
    for (double v : one[0].vy) mean += v;
    mean /= static_cast<double>(one[0].size());
    EXPECT_NEAR(mean, 0.1, 0.02);
}

// Times of `n` locations with gaps drawn by `gap` (ms), from t0.
template <class Gap>
std::vector<double> times_with_gaps(std::size_t n, double t0, Gap gap) {
    std::vector<double> t(n);
    double now = t0;
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = now;
        now += gap(i);
    }
    return t;
}

// A tracer drifting along a wavy line with 0.3 mm of noise from t[0]: velocities of order
// 0.1-1 mm/ms, positions within some 400 mm of the origin.
TracerPath noisy_path(const std::vector<double>& t, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.3);
    return path_of(t, [&, t0 = t.front()](double s) {
        const double e = s - t0;
        return std::array<double, 3>{40.0 * std::cos(e / 30.0) + noise(rng),
                                     -25.0 + 0.2 * e + noise(rng), 10.0 + noise(rng)};
    });
}

struct Agreement {
    double worst = 0.0;  // the largest |v - v_qr| / tolerance scale seen
    VelocityFitReport normal, qr;
};

// Fits `p` by both methods and compares every component: |v - v_qr| against the larger of the
// fitted speed |v_qr| and the window's own velocity scale, the largest position change in it
// over its time scale (a velocity near 0 is only as accurate as the data it comes from, for
// QR as for any least squares).
Agreement compare_methods(const TracerPath& p, std::size_t window, std::size_t degree) {
    VelocityFitOptions o;
    o.window = window;
    o.degree = degree;
    TracerPath a = p, b = p;
    Agreement result;
    result.normal = fit_velocities(a, o);
    o.method = VelocityFitMethod::qr;
    result.qr = fit_velocities(b, o);
    const std::size_t n = p.size(), w = std::min(window, n), h = (window - 1) / 2;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t first = std::min(i > h ? i - h : 0, n - w);
        double s = 0.0, spread = 0.0;
        for (std::size_t r = first; r < first + w; ++r) {
            s = std::max(s, std::abs(p.t[r] - p.t[i]));
            spread = std::max({spread, std::abs(p.x[r] - p.x[i]), std::abs(p.y[r] - p.y[i]),
                               std::abs(p.z[r] - p.z[i])});
        }
        const double speed = std::hypot(b.vx[i], b.vy[i], b.vz[i]);
        const double scale = std::max(speed, s > 0.0 ? spread / s : 0.0);
        const double ours[3] = {a.vx[i], a.vy[i], a.vz[i]};
        const double theirs[3] = {b.vx[i], b.vy[i], b.vz[i]};
        for (int k = 0; k < 3; ++k) {
            if (!std::isfinite(theirs[k])) {
                // QR itself failed (a window too nearly singular even for it): the fallback
                // gives the same.
                EXPECT_TRUE(std::isnan(theirs[k]) ? std::isnan(ours[k]) : ours[k] == theirs[k])
                    << i;
            } else if (scale > 0.0) {
                result.worst = std::max(result.worst, std::abs(ours[k] - theirs[k]) / scale);
            } else {
                EXPECT_EQ(ours[k], theirs[k]) << i;
            }
        }
    }
    return result;
}

TEST(FieldsVelocityFit, NormalEquationsEqualQrOnRandomAndUnevenSpacings) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> jitter(0.2, 1.8);
    std::exponential_distribution<double> poisson(1.0);
    std::uniform_real_distribution<double> burst(0.0, 1.0);
    const std::vector<std::pair<const char*, std::vector<double>>> spacings = {
        {"jittered", times_with_gaps(600, 3.6e6, [&](std::size_t) { return jitter(rng); })},
        {"poisson", times_with_gaps(600, 0.0, [&](std::size_t) { return poisson(rng); })},
        // Bursts of close locations between long gaps: uneven by four orders of magnitude.
        {"bursts", times_with_gaps(600, 1e3, [&](std::size_t) {
             return burst(rng) < 0.2 ? 5.0 + 20.0 * burst(rng) : 1e-3 + 0.01 * burst(rng);
         })}};
    double worst = 0.0;
    for (const auto& [name, t] : spacings) {
        const TracerPath p = noisy_path(t, 5);
        for (std::size_t window : {3u, 5u, 7u, 9u, 15u}) {
            for (std::size_t degree = 1; degree < std::min<std::size_t>(window, 5); ++degree) {
                const Agreement a = compare_methods(p, window, degree);
                EXPECT_LE(a.worst, 1e-9) << name << " window " << window << " degree " << degree;
                EXPECT_EQ(a.normal.points, a.qr.points);
                EXPECT_EQ(a.normal.degenerate, a.qr.degenerate);
                EXPECT_EQ(a.qr.fallback, 0u);
                // Jittered times at degree 2: no window needs QR.
                if (std::string(name) == "jittered" && degree <= 2) {
                    EXPECT_EQ(a.normal.fallback, 0u) << window << " " << degree;
                }
                worst = std::max(worst, a.worst);
            }
        }
    }
    std::printf("normal equations against QR: worst difference %.2e of the velocity scale\n",
                worst);
}

TEST(FieldsVelocityFit, NormalEquationsEqualQrOnNearlySingularSpacingsWithTheFallback) {
    // Clusters of 6 locations delta apart, 1 ms between clusters: a window of 7 holds one
    // cluster and one far location, or parts of two. From delta = 1 (even) down to 1e-12 the
    // powers of u grow nearly dependent; the smallest deltas must fall back to QR.
    std::size_t fallback_small = 0;
    for (int k = 0; k <= 12; ++k) {
        const double delta = std::pow(10.0, -k);
        std::vector<double> t;
        for (int c = 0; t.size() < 420; ++c)
            for (int j = 0; j < 6; ++j) t.push_back(c * (1.0 + 5.0 * delta) + j * delta);
        const TracerPath p = noisy_path(t, static_cast<unsigned>(k));
        for (std::size_t degree : {1u, 2u, 3u}) {
            const Agreement a = compare_methods(p, 7, degree);
            EXPECT_LE(a.worst, 1e-9) << "delta " << delta << " degree " << degree;
            EXPECT_EQ(a.normal.degenerate, 0u);
            EXPECT_LE(a.normal.fallback, p.size());
            if (k == 0) {
                EXPECT_EQ(a.normal.fallback, 0u) << degree;
            }
            if (k >= 8) fallback_small += a.normal.fallback;
        }
    }
    std::printf("delta <= 1e-8: %zu windows fitted by QR\n", fallback_small);
    EXPECT_GT(fallback_small, 0u);
}

TEST(FieldsVelocityFit, NormalEquationsEqualQrWithRepeatedTimes) {
    // Each time repeated 1 to 4 times: windows of fewer distinct times than degree + 1 are
    // fitted at a lower degree, by both methods alike; a window of one time is degenerate.
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> repeats(1, 4);
    std::vector<double> t;
    for (int i = 0; t.size() < 500; ++i)
        for (int r = repeats(rng); r > 0; --r) t.push_back(0.7 * i);
    const TracerPath p = noisy_path(t, 3);
    for (std::size_t window : {3u, 5u, 7u}) {
        for (std::size_t degree = 1; degree < window; ++degree) {
            const Agreement a = compare_methods(p, window, degree);
            EXPECT_LE(a.worst, 1e-9) << window << " " << degree;
            EXPECT_EQ(a.normal.degenerate, a.qr.degenerate) << window << " " << degree;
        }
    }
    EXPECT_GT(compare_methods(p, 3, 2).normal.degenerate, 0u);  // some windows of one time
}

TEST(FieldsVelocityFit, NormalEquationsReproduceCubicAndQuarticMotion) {
    // Uneven times an hour into a recording; the ends (shifted windows) included. A cubic at
    // degree 3 needs no QR; a quartic at degree 4 is exact whichever way each window goes (its
    // ends are near the fallback's threshold).
    const auto t = times_with_gaps(80, 3.6e6, [](std::size_t i) {
        return 0.5 + 0.45 * std::sin(static_cast<double>(i) * 1.7);
    });
    auto cubic = [](double s) {
        const double u = (s - 3.6e6) / 10.0;
        return std::array<double, 3>{2.0 + u - 0.3 * u * u + 0.02 * u * u * u, -u,
                                     5.0 + 0.5 * u * u * u};
    };
    auto quartic = [](double s) {
        const double u = (s - 3.6e6) / 10.0;
        return std::array<double, 3>{0.01 * u * u * u * u - u, 3.0, -0.2 * u * u * u * u};
    };
    for (std::size_t window : {7u, 9u, 15u}) {
        TracerPath p = path_of(t, cubic);
        VelocityFitOptions o;
        o.window = window;
        o.degree = 3;
        const VelocityFitReport r = fit_velocities(p, o);
        EXPECT_EQ(r.fallback, 0u) << window;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double u = (t[i] - 3.6e6) / 10.0;  // dx/dt = dx/du / 10
            EXPECT_NEAR(p.vx[i], (1.0 - 0.6 * u + 0.06 * u * u) / 10.0, 1e-9) << i;
            EXPECT_NEAR(p.vy[i], -0.1, 1e-9) << i;
            EXPECT_NEAR(p.vz[i], 1.5 * u * u / 10.0, 1e-9) << i;
        }
        TracerPath q = path_of(t, quartic);
        o.degree = 4;
        fit_velocities(q, o);
        for (std::size_t i = 0; i < q.size(); ++i) {
            const double u = (t[i] - 3.6e6) / 10.0;
            EXPECT_NEAR(q.vx[i], (0.04 * u * u * u - 1.0) / 10.0, 1e-9) << i;
            EXPECT_NEAR(q.vy[i], 0.0, 1e-9) << i;
            EXPECT_NEAR(q.vz[i], -0.08 * u * u * u, 1e-9) << i;
        }
    }
}

TEST(FieldsVelocityFit, HighDegreesAlwaysFallBackToQrAndAreCounted) {
    // Degree 8 (9 coefficients): more than the normal equations take; every window is QR's,
    // counted, and the velocities are QR's to the bit.
    const TracerPath p = noisy_path(jittered_times(300, 4), 8);
    TracerPath a = p, b = p;
    VelocityFitOptions o;
    o.window = 13;
    o.degree = 8;
    const VelocityFitReport normal = fit_velocities(a, o);
    o.method = VelocityFitMethod::qr;
    const VelocityFitReport qr = fit_velocities(b, o);
    EXPECT_EQ(normal.fallback, p.size());
    EXPECT_EQ(qr.fallback, 0u);
    EXPECT_EQ(a.vx, b.vx);
    EXPECT_EQ(a.vy, b.vy);
    EXPECT_EQ(a.vz, b.vz);
    // A path of one time: degenerate, not a fallback.
    TracerPath still;
    still.t = {2.0, 2.0, 2.0, 2.0};
    still.x = still.y = still.z = {1.0, 2.0, 3.0, 4.0};
    const VelocityFitReport r = fit_velocities(still, VelocityFitOptions{});
    EXPECT_EQ(r.degenerate, 4u);
    EXPECT_EQ(r.fallback, 0u);
}

}  // namespace
