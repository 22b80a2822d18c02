// The sliding-window velocity fit: exact for motions of the fit's degree (also at the ends,
// where the window is shifted), close for a circle, degenerate windows, options, threads.
#include <gtest/gtest.h>
#include <omp.h>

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

}  // namespace
