// Count rates from the singles (count_rates.hpp, geometry.hpp's singles_efficiency, the event
// loop's randoms): the singles efficiency against the analytic solid angle and a brute-force
// Monte Carlo, the model's closed forms, randoms growing as the square of the activity through
// the simulator, random rates following the solid angles with separation and position, randoms
// from a tracer outside the coincidence field of view, and random endpoints following each
// head's singles distribution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;
using V = Eigen::Vector3d;

// The solid angle of the rectangle [x1, x2] x [y1, y2] of a plane at height h, seen from the
// origin's foot point: the sum over its corners of atan(x y / (h sqrt(h^2 + x^2 + y^2))).
double rectangle_solid_angle(double h, double x1, double x2, double y1, double y2) {
    auto f = [h](double x, double y) {
        return std::atan(x * y / (h * std::sqrt(h * h + x * x + y * y)));
    };
    return f(x2, y2) - f(x1, y2) - f(x2, y1) + f(x1, y1);
}

ParallelPlates forte_plates(double separation, double mu = 0.034) {
    ParallelPlates::Params p = Scanner::adac_forte_params(separation);
    p.crystal.mu = mu;
    return ParallelPlates(p);
}

// omega_h by brute force: isotropic directions over the whole sphere, the face crossed within
// the active area, the interaction probability 1 - exp(-mu T / |cos theta|) as a weight.
// Returns the mean and its standard error.
std::pair<double, double> brute_force_omega(const ParallelPlates& g, const V& p, int head, int n,
                                            std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.0, 2.0 * std::numbers::pi);
    const auto& q = g.params();
    const double mu_t = q.crystal.mu * q.crystal.thickness;
    double s = 0.0, s2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double c = u(rng), a = phi(rng), sn = std::sqrt(1.0 - c * c);
        const V d(sn * std::cos(a), sn * std::sin(a), c);
        double w = 0.0;
        const double zf = head == 1 ? q.separation : 0.0;
        if ((head == 1 && c > 0.0) || (head == 0 && c < 0.0)) {
            const double t = (zf - p.z()) / c;
            const V f = p + t * d;
            if (f.x() >= q.x0 && f.x() <= q.x0 + q.width && f.y() >= q.y0 &&
                f.y() <= q.y0 + q.height) {
                w = 1.0 - std::exp(-mu_t / std::abs(c));
            }
        }
        s += w;
        s2 += w * w;
    }
    const double m = s / n;
    return {m, std::sqrt((s2 / n - m * m) / n)};
}

TEST(ForwardSingles, FlatHeadEfficiencyIsTheSolidAngleForAnOpaqueCrystal) {
    // mu T = 16000: every photon reaching the face interacts, omega = Omega / (4 pi).
    const ParallelPlates g = forte_plates(600.0, 1000.0);
    const V points[] = {{190, 255, 300}, {20, 255, 300}, {40, 60, 120},   {300, 480, 597},
                        {190, 255, 2},   {5, 5, 0.5},    {-50, 255, 300}, {500, 700, 100}};
    for (const V& p : points) {
        for (int head = 0; head < 2; ++head) {
            const double h = head == 1 ? 600.0 - p.z() : p.z();
            const double want =
                rectangle_solid_angle(h, -p.x(), 380.0 - p.x(), -p.y(), 510.0 - p.y()) /
                (4.0 * std::numbers::pi);
            EXPECT_NEAR(g.singles_efficiency(p, head), want, 1e-7 * want + 1e-14)
                << p.transpose() << " head " << head;
        }
    }
    // Behind a face: nothing.
    EXPECT_EQ(g.singles_efficiency({190, 255, -1}, 0), 0.0);
    EXPECT_EQ(g.singles_efficiency({190, 255, 601}, 1), 0.0);
}

TEST(ForwardSingles, FlatHeadEfficiencyMatchesABruteForceMonteCarlo) {
    const ParallelPlates g = forte_plates(525.0);
    const V points[] = {{190, 255, 262.5}, {30, 400, 100}, {190, 255, 15}, {-40, 255, 262.5}};
    std::uint64_t seed = 1;
    for (const V& p : points) {
        for (int head = 0; head < 2; ++head) {
            const auto [m, e] = brute_force_omega(g, p, head, 2'000'000, seed++);
            EXPECT_NEAR(g.singles_efficiency(p, head), m, 4.0 * e + 1e-9)
                << p.transpose() << " head " << head;
        }
    }
    // Symmetric heads: equal singles at the centre; the nearer head sees more elsewhere.
    const V c = g.fov_centre();
    EXPECT_NEAR(g.singles_efficiency(c, 0), g.singles_efficiency(c, 1), 1e-12);
    EXPECT_GT(g.singles_efficiency({190, 255, 100}, 0), g.singles_efficiency({190, 255, 100}, 1));
}

TEST(ForwardSingles, RingEfficiencyOnTheAxisIsClosedForm) {
    Cylinder::Params q;  // R 412, L 155, 30 mm BGO
    const Cylinder ring(q);
    const double r = q.radius, t = q.crystal.thickness, mu = q.crystal.mu;
    for (const double z : {0.0, 40.0, -70.0}) {
        // On the axis the horizontal chord is T at every azimuth:
        // omega = 1/2 integral_{u1}^{u2} (1 - exp(-mu T / sqrt(1 - u^2))) du (fine midpoints).
        const double w1 = (-77.5 - z) / r, w2 = (77.5 - z) / r;
        const double u1 = w1 / std::sqrt(1 + w1 * w1), u2 = w2 / std::sqrt(1 + w2 * w2);
        const int n = 200000;
        double s = 0.0;
        for (int i = 0; i < n; ++i) {
            const double u = u1 + (i + 0.5) * (u2 - u1) / n;
            s += 1.0 - std::exp(-mu * t / std::sqrt(1.0 - u * u));
        }
        const double want = 0.5 * s * (u2 - u1) / n;
        EXPECT_NEAR(ring.singles_efficiency({0, 0, z}, 0), want, 1e-7 * want) << z;
    }
    // Off the axis against a brute-force Monte Carlo through the shell.
    const V p(150.0, -80.0, 30.0);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.0, 2.0 * std::numbers::pi);
    double s = 0.0, s2 = 0.0;
    const int n = 2'000'000;
    for (int i = 0; i < n; ++i) {
        const double c = u(rng), a = phi(rng), sn = std::sqrt(1.0 - c * c);
        const V d(sn * std::cos(a), sn * std::sin(a), c);
        const double in = Cylinder::ray_to_radius(p, d, r);
        const double out = Cylinder::ray_to_radius(p, d, r + t);
        double w = 0.0;
        if (std::abs(p.z() + in * c) <= 77.5) w = 1.0 - std::exp(-mu * (out - in));
        s += w;
        s2 += w * w;
    }
    const double m = s / n, e = std::sqrt((s2 / n - m * m) / n);
    EXPECT_NEAR(ring.singles_efficiency(p, 0), m, 4.0 * e);
    EXPECT_EQ(ring.singles_efficiency({500, 0, 0}, 0), 0.0);  // outside the ring
}

TEST(ForwardSingles, ModelClosedForms) {
    CountRateParams p;
    p.efficiency = 0.8;
    p.dead_time_us = 0.5;
    p.window_ns = 12.0;
    const std::vector<TracerSingles> one{{10.0, {0.06, 0.03}}};
    const SinglesRates r = singles_rates(p, one, 2, {});
    const double pairs = 10e6 * f18_positron_fraction;
    const double s1 = 2 * pairs * 0.8 * 0.06, s2 = 2 * pairs * 0.8 * 0.03;
    EXPECT_NEAR(r.singles_per_s[0], s1, 1e-9 * s1);
    EXPECT_NEAR(r.singles_per_s[1], s2, 1e-9 * s2);
    const double l1 = std::exp(-s1 * 0.5e-6), l2 = std::exp(-s2 * 0.5e-6);
    EXPECT_NEAR(r.live[0], l1, 1e-12);
    EXPECT_NEAR(r.live[1], l2, 1e-12);
    EXPECT_NEAR(r.coincidence_decays_per_s[0], pairs * 0.64 * l1 * l2, 1e-6);
    EXPECT_NEAR(r.random_per_s, 2 * 12e-9 * s1 * l1 * s2 * l2, 1e-9);
    // Two tracers: singles add, the dead time is shared, each keeps its own decays.
    const std::vector<TracerSingles> two{{4.0, {0.06, 0.03}}, {6.0, {0.02, 0.05}}};
    const SinglesRates t = singles_rates(p, two, 2, {});
    const double a1 = 2 * 4e6 * f18_positron_fraction * 0.8 * 0.06;
    const double b1 = 2 * 6e6 * f18_positron_fraction * 0.8 * 0.02;
    EXPECT_NEAR(t.singles_per_s[0], a1 + b1, 1e-6);
    EXPECT_NEAR(t.singles_share[0][0], a1 / (a1 + b1), 1e-12);
    EXPECT_NEAR(t.coincidence_decays_per_s[0] / t.coincidence_decays_per_s[1], 4.0 / 6.0, 1e-12);
    EXPECT_NEAR(t.random_per_s, 2 * 12e-9 * t.recorded_singles(0) * t.recorded_singles(1), 1e-9);
    // A ring: one detector, R = tau_c (S L)^2, decays at P eta^2 L^2.
    const SinglesRates ring = singles_rates(p, one, 1, {});
    EXPECT_NEAR(ring.random_per_s, 12e-9 * std::pow(s1 * l1, 2), 1e-9);
    EXPECT_NEAR(ring.coincidence_decays_per_s[0], pairs * 0.64 * l1 * l1, 1e-6);
    // Saturation: the coincidences peak where S tau_d = 1/2 per head (symmetric heads).
    const std::vector<TracerSingles> sym{{1.0, {0.05, 0.05}}};
    const double s_per_mbq = 2 * 1e6 * f18_positron_fraction * 0.8 * 0.05;
    const double peak = 0.5 / (s_per_mbq * 0.5e-6);
    auto decays = [&](double a) {
        std::vector<TracerSingles> x{{a, {0.05, 0.05}}};
        return singles_rates(p, x, 2, {}).coincidence_decays_per_s[0];
    };
    EXPECT_GT(decays(peak), decays(0.9 * peak));
    EXPECT_GT(decays(peak), decays(1.1 * peak));
    // Switches and bounds.
    RandomCoincidences off;
    off.enabled = false;
    EXPECT_EQ(singles_rates(p, one, 2, off).random_per_s, 0.0);
    const std::vector<TracerSingles> huge{{600.0, {0.05, 0.05}}, {500.0, {0.05, 0.05}}};
    EXPECT_THROW(singles_rates(p, huge, 2, {}), ParameterError);
    const std::vector<TracerSingles> bad{{-1.0, {0.05, 0.05}}};
    EXPECT_THROW(singles_rates(p, bad, 2, {}), ParameterError);
    EXPECT_NO_THROW(singles_rates(p, std::vector<TracerSingles>{{1000.0, {0.05, 0.05}}}, 2, {}));
    CountRateParams wrong = p;
    wrong.efficiency = 1.5;
    EXPECT_THROW(wrong.validate(), ParameterError);
}

TrackSamples static_track(const V& p, double duration_ms) {
    TrackSamples s;
    s.push_back(0.0, p.x(), p.y(), p.z());
    s.push_back(duration_ms, p.x(), p.y(), p.z());
    return s;
}

SimulationOptions scanner_frame(double activity, std::uint64_t seed) {
    SimulationOptions o;
    o.activity_mbq = activity;
    o.seed = seed;
    o.placement.centred = false;  // tracks given in scanner coordinates
    return o;
}

TEST(ForwardSingles, RandomsGrowAsTheSquareOfTheActivity) {
    // randoms / trues = 2 tau_c S_1 S_2 / (P eta^2 eps_true): proportional to the activity
    // (the live fractions cancel), so doubling the activity doubles the ratio.
    const Scanner forte = Scanner::adac_forte(525.0);
    const V c = forte.geometry().fov_centre();
    double ratio[3], error[3];
    const double activities[3] = {0.5, 1.0, 2.0};
    for (int i = 0; i < 3; ++i) {
        const double seconds = 32.0 / (activities[i] * activities[i]);  // ~2500 randoms
        LorBlock lors;
        TruthBlock truth;
        const auto sum = simulate_track(forte, static_track(c, seconds * 1e3),
                                        scanner_frame(activities[i], 21 + i), lors, truth);
        const double t = static_cast<double>(sum.by_kind[0]);
        const double r = static_cast<double>(sum.by_kind[2]);
        ASSERT_GT(r, 1000.0);
        ratio[i] = r / t;
        error[i] = ratio[i] * std::sqrt(1.0 / r + 1.0 / t);
    }
    for (int i = 0; i < 2; ++i) {
        const double q = ratio[i + 1] / ratio[i];
        const double e = q * std::hypot(error[i + 1] / ratio[i + 1], error[i] / ratio[i]);
        EXPECT_NEAR(q, 2.0, 4.0 * e) << activities[i] << " -> " << activities[i + 1] << " MBq";
    }
}

// The random rate a simulation records against the model's 2 tau_c S_1 L_1 S_2 L_2 from the
// singles efficiencies; returns the recorded rate.
double check_random_rate(const Scanner& s, const V& p, double activity, std::uint64_t seed,
                         std::uint64_t* trues = nullptr) {
    const double seconds = 2.0;
    LorBlock lors;
    TruthBlock truth;
    const auto sum = simulate_track(s, static_track(p, seconds * 1e3),
                                    scanner_frame(activity, seed), lors, truth);
    const std::vector<V> at{p};
    const std::vector<double> a{activity};
    const SinglesRates want = s.singles_rates(at, a);
    const double n = want.random_per_s * seconds;
    const double got = static_cast<double>(sum.by_kind[2]);
    EXPECT_NEAR(got, n, 4.0 * std::sqrt(n) + 1.0) << p.transpose();
    if (trues) *trues = sum.by_kind[0];
    return got / seconds;
}

TEST(ForwardSingles, RandomRateFollowsTheSolidAnglesWithSeparationAndPosition) {
    // Separation: the centre of the Forte at 400, 600 and 800 mm; the product of the heads'
    // singles efficiencies (checked against the solid angle above) falls as the heads part.
    double rates[3];
    double product[3];
    const double seps[3] = {400.0, 600.0, 800.0};
    for (int i = 0; i < 3; ++i) {
        const Scanner f = Scanner::adac_forte(seps[i]);
        const V c = f.geometry().fov_centre();
        rates[i] = check_random_rate(f, c, 10.0, 31 + i);
        product[i] = f.geometry().singles_efficiency(c, 0) * f.geometry().singles_efficiency(c, 1);
    }
    EXPECT_GT(rates[0], 1.5 * rates[1]);
    EXPECT_GT(rates[1], 1.5 * rates[2]);
    EXPECT_GT(product[0], 1.5 * product[1]);
    // Position, in the Forte at 600 mm: centre, near an edge, and outside the coincidence field
    // of view (beyond the active area's edge, between the heads' planes, facing both): randoms,
    // no trues.
    const Scanner f = Scanner::adac_forte(600.0);
    const double centre = check_random_rate(f, {190, 255, 300}, 10.0, 41);
    const double edge = check_random_rate(f, {10, 255, 300}, 10.0, 42);
    std::uint64_t trues = 99;
    const V outside(-60, 255, 300);
    ASSERT_FALSE(f.geometry().inside(outside));
    const double out = check_random_rate(f, outside, 10.0, 43, &trues);
    EXPECT_GT(centre, 1.2 * edge);
    EXPECT_GT(edge, 1.2 * out);
    EXPECT_GT(out, 100.0);
    EXPECT_EQ(trues, 0u);
}

// The density of the recorded point of a photon from p on head 0's recorded plane (z = -d),
// without depth of interaction and blur: isotropic, so proportional to H / r^3 (H = p_z + d),
// on the active area. Its mean and standard deviation along x and y, by a fine midpoint rule.
void singles_moments(const V& p, double depth, double mean[2], double sd[2]) {
    const double hh = p.z() + depth;
    double w = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
    const int nx = 760, ny = 1020;
    for (int i = 0; i < nx; ++i) {
        const double x = (i + 0.5) * 380.0 / nx;
        for (int j = 0; j < ny; ++j) {
            const double y = (j + 0.5) * 510.0 / ny;
            const double r2 = hh * hh + (x - p.x()) * (x - p.x()) + (y - p.y()) * (y - p.y());
            const double f = hh / (r2 * std::sqrt(r2));
            w += f;
            sx += f * x;
            sy += f * y;
            sxx += f * x * x;
            syy += f * y * y;
        }
    }
    mean[0] = sx / w;
    mean[1] = sy / w;
    sd[0] = std::sqrt(sxx / w - mean[0] * mean[0]);
    sd[1] = std::sqrt(syy / w - mean[1] * mean[1]);
}

TEST(ForwardSingles, RandomEndpointsFollowEachHeadsSinglesDistribution) {
    Physics ph = Physics::geometry_only();
    ph.randoms.enabled = true;
    const Scanner f = Scanner::adac_forte(600.0, ph);
    const V p(120.0, 330.0, 60.0);  // near head 1 (z = 0), off its centre
    LorBlock lors;
    TruthBlock truth;
    simulate_track(f, static_track(p, 3000.0), scanner_frame(20.0, 51), lors, truth);
    double s[2] = {0, 0}, ss[2] = {0, 0}, n = 0;
    for (std::size_t i = 0; i < lors.size(); ++i) {
        if (truth.kind_at(i) != LorKind::random) continue;
        ASSERT_NEAR(lors.z1[i], -10.0, 1e-9);
        ASSERT_NEAR(lors.z2[i], 610.0, 1e-9);
        s[0] += lors.x1[i];
        s[1] += lors.y1[i];
        ss[0] += lors.x1[i] * lors.x1[i];
        ss[1] += lors.y1[i] * lors.y1[i];
        n += 1;
    }
    ASSERT_GT(n, 3000.0);
    double mean[2], sd[2];
    singles_moments(p, 10.0, mean, sd);
    for (int a = 0; a < 2; ++a) {
        const double m = s[a] / n, v = std::sqrt(ss[a] / n - m * m);
        EXPECT_NEAR(m, mean[a], 4.0 * sd[a] / std::sqrt(n)) << "axis " << a;
        // The standard deviation's error: about sd / sqrt(2 n) (a little more: heavy tails).
        EXPECT_NEAR(v, sd[a], 6.0 * sd[a] / std::sqrt(2.0 * n)) << "axis " << a;
    }
    // Under the tracer, not spread evenly over the head (centre 190, 255; 380 / sqrt 12 and
    // 510 / sqrt 12 for a uniform spread).
    EXPECT_LT(mean[0], 160.0);
    EXPECT_GT(mean[1], 280.0);
    EXPECT_LT(sd[0], 0.75 * 380.0 / std::sqrt(12.0));
    EXPECT_LT(sd[1], 0.75 * 510.0 / std::sqrt(12.0));
}

}  // namespace
