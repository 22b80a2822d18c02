// The bounds of a bundle of rays (ray_bundle.hpp), against brute force: for cones given by
// boxes of vectors (one on an axis, one straddling a plane, one far off every axis) and unit
// axes e, every direction v / |v| of a dense sample of the box, and directions tilted by the
// slack, lie within axial(e) = [lo, hi] of |d . e| and radial(e) of |d - (d . e) e|; for a
// narrow cone the bounds are the documented corner formulas, the radial one within ten per cent
// of the sampled extreme. "Every direction" is [0, 1].
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "peptkit/forward/geometry.hpp"
#include "peptkit/forward/ray_bundle.hpp"

using namespace peptkit::forward;

namespace {

Box3 box(Eigen::Vector3d lo, Eigen::Vector3d hi) {
    Box3 b;
    b.add(lo);
    b.add(hi);
    return b;
}

// A unit vector perpendicular to d.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& d) {
    const Eigen::Vector3d a =
        std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return d.cross(a).normalized();
}

struct Extremes {
    double axial_lo = 1.0, axial_hi = 0.0, radial_lo = 1.0, radial_hi = 0.0;
};

// Directions of the box's vectors (a grid of 21^3 and its corners), each also tilted by up to
// `slack` rad in random directions, measured against e.
Extremes sample(const Box3& v, const Eigen::Vector3d& e, double slack) {
    Extremes x;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 20;
    for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
            for (int k = 0; k <= n; ++k) {
                const Eigen::Vector3d w =
                    v.lo + (v.hi - v.lo).cwiseProduct(Eigen::Vector3d(i, j, k) / n);
                Eigen::Vector3d d = w.normalized();
                if (slack > 0.0) {
                    const double angle = slack * u(rng), turn = 2.0 * M_PI * u(rng);
                    const Eigen::Vector3d p = perpendicular(d);
                    const Eigen::Vector3d q = d.cross(p);
                    d = (std::cos(angle) * d +
                         std::sin(angle) * (std::cos(turn) * p + std::sin(turn) * q))
                            .normalized();
                }
                const double a = std::abs(d.dot(e));
                const double r = (d - d.dot(e) * e).norm();
                x.axial_lo = std::min(x.axial_lo, a);
                x.axial_hi = std::max(x.axial_hi, a);
                x.radial_lo = std::min(x.radial_lo, r);
                x.radial_hi = std::max(x.radial_hi, r);
            }
        }
    }
    return x;
}

}  // namespace

TEST(ForwardRayBundle, EverySampledDirectionLiesWithinTheBounds) {
    const Box3 cones[] = {
        box({-10, -10, 300}, {10, 10, 320}),  // about the z axis
        box({-50, 5, -200}, {60, 40, 250}),   // straddling the plane z = 0
        box({100, 150, 80}, {130, 190, 95}),  // far off every axis
    };
    const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                    Eigen::Vector3d(1, 2, -2).normalized()};
    for (double slack : {0.0, 0.01, 0.05}) {
        for (const Box3& v : cones) {
            RayBundle bundle;
            bundle.set_vectors(v);
            bundle.set_slack(slack);
            for (const Eigen::Vector3d& e : axes) {
                const Bounds a = bundle.axial(e);
                const Bounds r = bundle.radial(e, a);
                const Extremes x = sample(v, e, slack);
                const double tiny = 1e-12;
                EXPECT_LE(a.lo, x.axial_lo + tiny) << slack;
                EXPECT_GE(a.hi, x.axial_hi - tiny) << slack;
                EXPECT_LE(r.lo, x.radial_lo + tiny) << slack;
                EXPECT_GE(r.hi, x.radial_hi - tiny) << slack;
                EXPECT_GE(a.lo, 0.0);
                EXPECT_LE(a.hi, 1.0);
                EXPECT_LE(r.hi, 1.0);
            }
        }
    }
}

TEST(ForwardRayBundle, ANarrowConeAboutAnAxisHasTightBounds) {
    // Vectors from (-10..10, -10..10, 300..320): the documented bound of |d . z| is the least
    // |v . z| over the longest |v|, 300 / |(10, 10, 320)| = 0.937 (the truth, 300 / |(10, 10,
    // 300)| = 0.989, pairs them from one corner); the radial bound the widest |v - (v . z) z|
    // over the shortest |v|, sqrt(200) / 300.
    RayBundle bundle;
    bundle.set_vectors(box({-10, -10, 300}, {10, 10, 320}));
    const Bounds a = bundle.axial(Eigen::Vector3d::UnitZ());
    const Extremes x = sample(box({-10, -10, 300}, {10, 10, 320}), Eigen::Vector3d::UnitZ(), 0.0);
    EXPECT_NEAR(a.lo, 300.0 / std::sqrt(10.0 * 10.0 + 10.0 * 10.0 + 320.0 * 320.0), 1e-12);
    EXPECT_NEAR(a.hi, 1.0, 1e-12);  // the z axis itself is in the cone
    EXPECT_LT(a.lo, x.axial_lo);
    EXPECT_NEAR(x.axial_lo, 300.0 / std::sqrt(10.0 * 10.0 + 10.0 * 10.0 + 300.0 * 300.0), 1e-12);
    const Bounds r = bundle.radial(Eigen::Vector3d::UnitZ(), a);
    EXPECT_NEAR(r.hi, std::sqrt(200.0) / 300.0, 1e-12);  // the widest corner over the nearest
    EXPECT_GT(r.hi, x.radial_hi);
    EXPECT_LT(r.hi, x.radial_hi * 1.1);
}

TEST(ForwardRayBundle, EveryDirectionIsZeroToOne) {
    RayBundle bundle;
    bundle.set_every_direction();
    const Bounds a = bundle.axial(Eigen::Vector3d::UnitY());
    const Bounds r = bundle.radial(Eigen::Vector3d::UnitY(), a);
    EXPECT_EQ(a.lo, 0.0);
    EXPECT_EQ(a.hi, 1.0);
    EXPECT_EQ(r.lo, 0.0);
    EXPECT_EQ(r.hi, 1.0);
}
