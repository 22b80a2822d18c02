// Binning tracer paths (bin_paths.hpp) and deriving their fields (derive_fields.hpp): a tracer
// on a circle (uniform occupancy along the ring, zero elsewhere, the tangential velocity),
// conservation of time, identity with a plain one-thread loop for any number of threads, and
// the errors for bad paths.
#include "peptkit/fields/bin_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/derive_fields.hpp"
#include "peptkit/fields/traversal.hpp"

using peptkit::core::ParameterError;
using namespace peptkit::fields;
using ::testing::HasSubstr;

namespace {

constexpr double pi = std::numbers::pi;

// A tracer going once round the circle of radius r about (cx, cy) at height z in n steps of
// dt ms, with its exact velocity when `with_velocity`.
TracerPath circle(double cx, double cy, double z, double r, std::size_t n, double dt,
                  bool with_velocity) {
    TracerPath p;
    const double omega = 2.0 * pi / (static_cast<double>(n) * dt);
    for (std::size_t i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) * dt;
        const double a = omega * t;
        p.t.push_back(t);
        p.x.push_back(cx + r * std::cos(a));
        p.y.push_back(cy + r * std::sin(a));
        p.z.push_back(z);
        if (with_velocity) {
            p.vx.push_back(-omega * r * std::sin(a));
            p.vy.push_back(omega * r * std::cos(a));
            p.vz.push_back(0.0);
        }
    }
    return p;
}

struct ArcCell {
    double fraction = 0.0;      // of the circumference
    double vx = 0.0, vy = 0.0;  // mean tangential velocity over the arc in the cell
};

// The exact circle sampled at m angles: its share of the length in each cell and the mean
// velocity there.
std::map<std::size_t, ArcCell> arc_cells(const Grid& g, double cx, double cy, double z, double r,
                                         double speed, int m) {
    std::map<std::size_t, ArcCell> out;
    const GridTraversal walk(g);
    for (int s = 0; s < m; ++s) {
        const double a = 2.0 * pi * (s + 0.5) / m;
        const std::size_t c =
            g.index(walk.cell_along(0, cx + r * std::cos(a)),
                    walk.cell_along(1, cy + r * std::sin(a)), walk.cell_along(2, z));
        ArcCell& e = out[c];
        e.fraction += 1.0 / m;
        e.vx += -speed * std::sin(a) / m;
        e.vy += speed * std::cos(a) / m;
    }
    for (auto& [c, e] : out) {
        e.vx /= e.fraction;
        e.vy /= e.fraction;
    }
    return out;
}

void check_circle(bool with_velocity) {
    Grid g;
    g.origin = {-40.0, -40.0, 0.0};
    g.spacing = {2.0, 2.0, 2.0};
    g.shape = {40, 40, 1};
    const double cx = 0.3, cy = -0.2, z = 1.0, r = 30.0, dt = 1.0;
    const std::size_t n = 10000;
    const double speed = 2.0 * pi * r / (static_cast<double>(n) * dt);
    const CellSums sums =
        bin_paths(g, {"tracer"}, {}, {circle(cx, cy, z, r, n, dt, with_velocity)});
    EXPECT_NEAR(sums.species[0].weight_total, static_cast<double>(n) * dt, 1e-9);
    EXPECT_EQ(sums.species[0].weight_outside, 0.0);
    const FieldSet f = derive_fields(sums);
    const int m = 2000000;
    const auto ref = arc_cells(g, cx, cy, z, r, speed, m);
    double sum = 0.0;
    std::size_t ring = 0;
    for (std::size_t c = 0; c < g.cells(); ++c) {
        sum += f.occupancy[c];
        const auto it = ref.find(c);
        if (it == ref.end()) {
            // Off the ring: nothing (the polygon lies within 1.5e-6 mm of the circle, so a
            // cell it grazes that the circle misses gets next to nothing).
            EXPECT_LT(f.occupancy[c], 1e-6) << c;
            const std::size_t i = c / g.shape[1], j = c % g.shape[1];
            const double dx = g.centre(0, i) - cx, dy = g.centre(1, j) - cy;
            if (std::abs(std::hypot(dx, dy) - r) > 3.0) {
                EXPECT_EQ(f.occupancy[c], 0.0) << c;
                EXPECT_TRUE(std::isnan(f.speed[c])) << c;
            }
            continue;
        }
        // On it: the share of the ring's length in the cell (uniform in time along the ring).
        ++ring;
        EXPECT_NEAR(f.occupancy[c], it->second.fraction, 3.0 / m + 1e-7) << c;
        if (it->second.fraction < 1e-3) continue;  // velocity of a cell barely touched: rounding
        EXPECT_NEAR(f.velocity[3 * c], it->second.vx, 2e-4 * speed) << c;
        EXPECT_NEAR(f.velocity[3 * c + 1], it->second.vy, 2e-4 * speed) << c;
        EXPECT_EQ(f.velocity[3 * c + 2], 0.0);
        // Tangential: along the ring, of the right magnitude (an average over the cell's arc,
        // shorter than the speed by at most 1 - sin(x)/x for the arc's angle x < 0.1).
        const double v = std::hypot(f.velocity[3 * c], f.velocity[3 * c + 1]);
        EXPECT_NEAR(v, speed, 5e-4 * speed) << c;
        EXPECT_NEAR(f.speed[c], speed, (with_velocity ? 1e-12 : 1e-6) * speed) << c;
    }
    EXPECT_GT(ring, 100u);
    EXPECT_NEAR(sum + f.outside_fraction, 1.0, 1e-12);
}

TEST(FieldsBinPaths, CircleWithVelocities) {
    check_circle(true);
}
TEST(FieldsBinPaths, CircleFromDisplacements) {
    check_circle(false);
}

// Random walks in a box larger than the grid, in two species, some with velocities.
std::vector<TracerPath> random_paths(std::uint64_t seed, std::size_t paths, std::size_t n) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> step(0.0, 0.7);
    std::uniform_real_distribution<double> start(-12.0, 12.0), gap(0.5, 1.5);
    std::vector<TracerPath> out(paths);
    for (std::size_t k = 0; k < paths; ++k) {
        TracerPath& p = out[k];
        p.species = k % 2;
        double t = 0.0, x = start(rng), y = start(rng), z = start(rng);
        for (std::size_t i = 0; i < n; ++i) {
            p.t.push_back(t);
            p.x.push_back(x);
            p.y.push_back(y);
            p.z.push_back(z);
            if (k % 3 == 0) {
                p.vx.push_back(step(rng));
                p.vy.push_back(step(rng));
                p.vz.push_back(step(rng));
            }
            t += i % 50 == 7 ? 0.0 : gap(rng);  // some repeated times
            x += step(rng);
            y += step(rng);
            z += i % 40 == 0 ? 0.0 : step(rng);
        }
    }
    return out;
}

Grid random_grid() {
    Grid g;
    g.origin = {-10.0, -9.0, -8.0};
    g.spacing = {1.0, 1.0, 1.0};
    g.shape = {20, 18, 16};
    return g;
}

double norm(double x, double y, double z) {
    return std::sqrt(x * x + y * y + z * z);
}

// The plain way: one loop over the paths and segments.
CellSums plain_bin(const Grid& g, const std::vector<TracerPath>& paths) {
    CellSums sums(g, WeightKind::tracer_time, {"small", "large"}, {});
    const GridTraversal walk(g);
    for (const TracerPath& p : paths) {
        SpeciesSums& s = sums.species[p.species];
        for (std::size_t i = 0; i + 1 < p.size(); ++i) {
            const double dt = p.t[i + 1] - p.t[i];
            if (dt == 0.0) continue;
            const Point a{p.x[i], p.y[i], p.z[i]}, b{p.x[i + 1], p.y[i + 1], p.z[i + 1]};
            double v[3], speed;
            if (p.has_velocity()) {
                v[0] = 0.5 * (p.vx[i] + p.vx[i + 1]);
                v[1] = 0.5 * (p.vy[i] + p.vy[i + 1]);
                v[2] = 0.5 * (p.vz[i] + p.vz[i + 1]);
                speed = 0.5 * (norm(p.vx[i], p.vy[i], p.vz[i]) +
                               norm(p.vx[i + 1], p.vy[i + 1], p.vz[i + 1]));
            } else {
                for (int k = 0; k < 3; ++k) v[k] = (b[k] - a[k]) / dt;
                speed = norm(v[0], v[1], v[2]);
            }
            walk(a, b, [&](std::size_t c, double f) {
                s.weight[c] += dt * f;
                for (int k = 0; k < 3; ++k) s.velocity_sum[3 * c + k] += dt * f * v[k];
                s.speed_sum[c] += dt * f * speed;
                ++s.samples[c];
            });
        }
    }
    return sums;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void check_threads(const Grid& g) {
    const auto paths = random_paths(11, 9, 3000);
    const CellSums plain = plain_bin(g, paths);
    CellSums first;
    for (int threads : {1, 2, 3, 4, 7}) {
        const CellSums s = bin_paths(g, {"small", "large"}, {}, paths, {.threads = threads});
        for (std::size_t k = 0; k < 2; ++k) {
            const SpeciesSums &a = s.species[k], &b = plain.species[k];
            // The cells: bit for bit the plain loop's, whatever the threads.
            EXPECT_TRUE(same_bits(a.weight, b.weight)) << threads;
            EXPECT_TRUE(same_bits(a.velocity_sum, b.velocity_sum)) << threads;
            EXPECT_TRUE(same_bits(a.speed_sum, b.speed_sum)) << threads;
            EXPECT_TRUE(same_bits(a.samples, b.samples)) << threads;
            if (threads == 1) continue;
            // The scalars: the same for any number of threads.
            EXPECT_EQ(a.weight_total, first.species[k].weight_total) << threads;
            EXPECT_EQ(a.weight_outside, first.species[k].weight_outside) << threads;
        }
        if (threads == 1) first = s;
    }
}

// Threads owning slabs of x (20 cells along x), and, with too few cells along x for slabs,
// ranges of the flat index.
TEST(FieldsBinPaths, SameForAnyThreadCountAsOnePlainLoop) {
    check_threads(random_grid());
}
TEST(FieldsBinPaths, SameForAnyThreadCountOnAThinGrid) {
    Grid g = random_grid();
    g.shape[0] = 3;
    g.spacing[0] = 7.0;
    check_threads(g);
}

TEST(FieldsBinPaths, TimeIsConserved) {
    const Grid g = random_grid();
    const auto paths = random_paths(5, 6, 4000);
    const CellSums s = bin_paths(g, {"small", "large"}, {}, paths, {.threads = 2});
    for (std::size_t k = 0; k < 2; ++k) {
        double time = 0.0, inside = 0.0;
        for (const TracerPath& p : paths) {
            if (p.species == k) time += p.t.back() - p.t.front();
        }
        for (double w : s.species[k].weight) inside += w;
        EXPECT_NEAR(s.species[k].weight_total, time, 1e-9 * time);
        EXPECT_NEAR(inside + s.species[k].weight_outside, time, 1e-9 * time);
        // The walks leave the grid often: a real share is outside.
        EXPECT_GT(s.species[k].weight_outside, 0.05 * time);
    }
    const FieldSet f = derive_fields(s);
    double sum = f.outside_fraction;
    for (double o : f.occupancy) sum += o;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    for (std::size_t k = 0; k < 2; ++k) {
        double sk = s.species[k].weight_outside / s.species[k].weight_total;
        for (double o : f.species_occupancy[k]) sk += o;
        EXPECT_NEAR(sk, 1.0, 1e-12);
    }
    // Adding two halves gives the sums of the whole.
    std::vector<TracerPath> a(paths.begin(), paths.begin() + 3), b(paths.begin() + 3, paths.end());
    CellSums halves = bin_paths(g, {"small", "large"}, {}, a);
    halves.add(bin_paths(g, {"small", "large"}, {}, b));
    for (std::size_t c = 0; c < g.cells(); ++c) {
        EXPECT_NEAR(halves.species[1].weight[c], s.species[1].weight[c], 1e-12);
    }
}

TEST(FieldsBinPaths, AStillTracerAndRepeatedTimes) {
    Grid g;
    g.origin = {0.0, 0.0, 0.0};
    g.spacing = {1.0, 1.0, 1.0};
    g.shape = {3, 3, 3};
    TracerPath p;
    p.t = {0.0, 2.0, 2.0, 5.0};
    p.x = {1.5, 1.5, 2.5, 2.5};
    p.y = {1.5, 1.5, 1.5, 1.5};
    p.z = {1.5, 1.5, 1.5, 1.5};
    const CellSums s = bin_paths(g, {"t"}, {}, {p});
    // 2 ms still in the centre cell; the jump at t = 2 carries no time; 3 ms still in (2, 1, 1).
    EXPECT_EQ(s.species[0].weight[g.index(1, 1, 1)], 2.0);
    EXPECT_EQ(s.species[0].weight[g.index(2, 1, 1)], 3.0);
    EXPECT_EQ(s.species[0].samples[g.index(1, 1, 1)], 1u);
    EXPECT_EQ(s.species[0].weight_total, 5.0);
    const FieldSet f = derive_fields(s);
    EXPECT_EQ(f.speed[g.index(1, 1, 1)], 0.0);
    EXPECT_DOUBLE_EQ(f.occupancy[g.index(2, 1, 1)], 0.6);
    // One sample: no segment, no time.
    TracerPath one;
    one.t = {1.0};
    one.x = one.y = one.z = {0.5};
    EXPECT_EQ(bin_paths(g, {"t"}, {}, {one}).species[0].weight_total, 0.0);
    EXPECT_THAT([&] { derive_fields(bin_paths(g, {"t"}, {}, {one})); },
                ::testing::ThrowsMessage<ParameterError>(HasSubstr("no tracer time")));
}

template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(FieldsBinPaths, BadPathsAreRefusedAndTheSumsKept) {
    const Grid g = random_grid();
    const auto good = random_paths(3, 3, 50);
    CellSums sums(g, WeightKind::tracer_time, {"small", "large"}, {});
    bin_paths(sums, good);
    const CellSums before = sums;
    auto refused = [&](std::vector<TracerPath> paths) {
        const std::string m = error_of([&] { bin_paths(sums, paths); });
        EXPECT_TRUE(same_bits(sums.species[0].weight, before.species[0].weight));
        EXPECT_EQ(sums.species[1].weight_total, before.species[1].weight_total);
        return m;
    };
    auto p = good;
    p[1].y.pop_back();
    EXPECT_THAT(refused(p), HasSubstr("tracer path 1: 50 times but 50, 49, 50 x, y, z positions"));
    p = good;
    p[0].vz.pop_back();
    EXPECT_THAT(refused(p), HasSubstr("tracer path 0: 50 times but 50, 50, 49 vx, vy, vz"));
    p = good;
    p[2].species = 2;
    EXPECT_THAT(refused(p), HasSubstr("tracer path 2: species 2, but there are only 2 species"));
    p = good;
    p[1].t[30] = p[1].t[29] - 0.1;
    EXPECT_THAT(refused(p),
                HasSubstr("tracer path 1, sample 30: a time earlier than the one before"));
    p = good;
    p[2].z[49] = NAN;
    EXPECT_THAT(refused(p), HasSubstr("tracer path 2, sample 49: a position that is not finite"));
    p = good;
    p[0].vx[0] = INFINITY;
    EXPECT_THAT(refused(p), HasSubstr("tracer path 0, sample 0: a velocity that is not finite"));
    p = good;
    p[0].t[7] = NAN;
    EXPECT_THAT(refused(p), HasSubstr("tracer path 0, sample 7: a time that is not finite"));
    CellSums volume(g, WeightKind::solid_volume, {"a"}, {});
    EXPECT_THAT(error_of([&] { bin_paths(volume, good); }), HasSubstr("not of tracer time"));
}

}  // namespace
