// The depth of interaction as the ADAC Forte records it: a tracer off the mid-plane is located
// where the parallax of its LORs puts it, away from the mid-plane by the amount derived below.
//
// The camera measures the position of an interaction across the face (Anger logic) but not its
// depth; the ADAC reader places every position at the recorded depth D = 10 mm behind the face
// (z1 = -D, z2 = S + D; docs/formats.md, "ADAC Forte list mode"), and so does the model
// (detection.hpp). A photon pair from a point at height a above head 1 (b = S - a below head 2)
// interacting at depths d1 and d2 (along z) is recorded as a line that crosses the vertical
// through the point at
//
//     z* - a = [D (a - b) + d1 (b + D) - d2 (a + D)] / (S + d1 + d2)
//
// whatever its slope (the lateral offsets of both ends scale alike), so every LOR passes through
// the point's vertical, and the least-squares point of the LORs is sum w z* / sum w with
// w = 1 - u_z^2 (u the recorded LOR's direction). At incidence theta the depth along z is
// exponential of rate k = mu / cos(theta) truncated at l = T (the photon interacts within the
// crystal) or, near an edge of the active area, at the depth where the photon's lateral position
// leaves it, of mean m = 1 / k - l / (e^{kl} - 1) and variance
// v = 2 / k^2 - (l^2 + 2 l / k) / (e^{kl} - 1) - m^2, independently at both ends (m1, v1 and
// m2, v2; the pair is recorded with probability (1 - e^{-k l1}) (1 - e^{-k l2})). To second
// order in d / S, with Q = S + m1 + m2 and C = [v1 (b + D) - v2 (a + D)] / Q = Cov(d1 + d2, z*),
//
//     E[w z*] / E[w] = [D (a - b) + m1 (b + D) - m2 (a + D)] / Q - C / Q + 2 C / ((1 + r^2) Q)
//
// the last term because the weight depends on the depths too: the recorded slope r is the true
// one times (S + d1 + d2) / (S + 2 D), and w = r^2 / (1 + r^2). The test averages this over
// isotropic directions (a quadrature over the slopes) and compares it with the least-squares
// point of the simulated LORs. With D above the mean depth (7.3 mm at normal incidence in 16 mm
// of NaI) a point is located further from the mid-plane than it is, by about
// 2.7 x 400 / 615 = 1.8 mm at 200 mm from it (less 0.04 mm for the depth-dependent weights and
// 0.02 mm for the edges).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

struct Bias {
    double measured = 0.0, expected = 0.0;
    std::size_t lors = 0;
};

// Mean and variance of the depth along z of an interaction within [0, limit]: exponential of rate
// k truncated there.
void truncated_depth(double k, double limit, double& mean, double& var) {
    const double g = std::expm1(k * limit);
    mean = 1.0 / k - limit / g;
    var = 2.0 / (k * k) - (limit * limit + 2.0 * limit / k) / g - mean * mean;
}

// The expected least-squares bias for a point at (x0, y0, a) between two heads of the given
// area: the closed form per direction (file comment) averaged over isotropic directions, by the
// midpoint rule over the slopes (sx, sy) = (u_x, u_y) / u_z of the LOR (dOmega = dsx dsy /
// (1 + sx^2 + sy^2)^(3/2)). A direction is recorded if both photons interact within the
// crystal and within the active area; the active area cuts the depths at each head at the depth
// where the photon's lateral position leaves it, so the depth there is exponential truncated at
// min(T, that depth) and the pair is recorded with probability (1 - e^{-k l1})(1 - e^{-k l2}).
double expected_bias(const ParallelPlates::Params& g, double x0, double y0, double a, double d) {
    const double s = g.separation, t = g.crystal.thickness, mu = g.crystal.mu;
    const double b = s - a;
    const double x_lo = g.x0, x_hi = g.x0 + g.width, y_lo = g.y0, y_hi = g.y0 + g.height;
    const double far = std::max(a, b);
    const double sx_max = std::max(x_hi - x0, x0 - x_lo) / far;
    const double sy_max = std::max(y_hi - y0, y0 - y_lo) / far;
    const int n = 800;
    const double hx = 2.0 * sx_max / n, hy = 2.0 * sy_max / n;
    // The depth at which a photon with lateral slope sl (per mm of height) that left the point
    // h above its head reaches the edge: lateral room / |sl| - h.
    auto edge_depth = [](double sl, double room_plus, double room_minus, double h) {
        const double room = sl > 0.0 ? room_plus : room_minus;
        return sl == 0.0 ? std::numeric_limits<double>::infinity() : room / std::abs(sl) - h;
    };
    double wsum = 0.0, sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double sx = -sx_max + (i + 0.5) * hx;
        for (int j = 0; j < n; ++j) {
            const double sy = -sy_max + (j + 0.5) * hy;
            const double s2 = sx * sx + sy * sy;
            // Head 2 (photon along +u) and head 1 (along -u: lateral slope -s).
            const double l2 = std::min({t, edge_depth(sx, x_hi - x0, x0 - x_lo, b),
                                        edge_depth(sy, y_hi - y0, y0 - y_lo, b)});
            const double l1 = std::min({t, edge_depth(-sx, x_hi - x0, x0 - x_lo, a),
                                        edge_depth(-sy, y_hi - y0, y0 - y_lo, a)});
            if (!(l1 > 0.0) || !(l2 > 0.0)) continue;
            const double k = mu * std::sqrt(1.0 + s2);  // mu / cos(theta)
            double m1, v1, m2, v2;
            truncated_depth(k, l1, m1, v1);
            truncated_depth(k, l2, m2, v2);
            const double q = s + m1 + m2;
            // The recorded slope (lateral span over s + 2 D) and the weight of the LOR.
            const double r2 = s2 * (q / (s + 2.0 * d)) * (q / (s + 2.0 * d));
            const double cov = (v1 * (b + d) - v2 * (a + d)) / q;  // Cov(d1 + d2, z*)
            const double bias = (d * (a - b) + m1 * (b + d) - m2 * (a + d)) / q - cov / q +
                                2.0 / ((1.0 + r2) * q) * cov;
            const double recorded = -std::expm1(-k * l1) * -std::expm1(-k * l2);
            const double w = r2 / (1.0 + r2) * recorded / std::pow(1.0 + s2, 1.5);
            wsum += w;
            sum += w * bias;
        }
    }
    return sum / wsum;
}

// A tracer at height `a` above head 1 of the 600 mm Forte, on the axis through the heads'
// centres, depth of interaction the only term on besides acceptance: the z bias of the
// least-squares point of its LORs, and its expectation.
Bias parallax_bias(double a, double recorded_depth, double seconds) {
    Physics ph = Physics::geometry_only();
    ph.depth.enabled = true;
    ParallelPlates::Params params = Scanner::adac_forte_params(600.0);
    params.crystal.recorded_depth = recorded_depth;
    const Scanner forte(std::make_shared<ParallelPlates>(params), ph);
    const double s = params.separation;
    const Eigen::Vector3d truth(params.x0 + 0.5 * params.width, params.y0 + 0.5 * params.height, a);
    TrackSamples track;  // track coordinates: relative to the centre of the field of view
    track.push_back(0.0, 0.0, 0.0, a - 0.5 * s);
    track.push_back(seconds * 1e3, 0.0, 0.0, a - 0.5 * s);
    LorBlock lors;
    TruthBlock tb;
    SimulationOptions o;
    o.seed = 7;
    simulate_track(forte, track, o, lors, tb);

    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < lors.size(); ++i) {
        EXPECT_EQ(tb.kind_at(i), LorKind::true_coincidence);
        const Eigen::Vector3d p1(lors.x1[i], lors.y1[i], lors.z1[i]);
        const Eigen::Vector3d p2(lors.x2[i], lors.y2[i], lors.z2[i]);
        const Eigen::Vector3d u = (p2 - p1).normalized();
        const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - u * u.transpose();
        m += proj;
        rhs += proj * p1;
    }
    const Eigen::Vector3d located = m.ldlt().solve(rhs);
    EXPECT_NEAR(located.x(), truth.x(), 0.05);
    EXPECT_NEAR(located.y(), truth.y(), 0.05);
    return {located.z() - a, expected_bias(params, truth.x(), truth.y(), a, recorded_depth),
            lors.size()};
}

TEST(ForwardParallax, BiasOffTheMidPlaneIsTheCamerasOwn) {
    // The Forte records at the depth where the ADAC reader places the camera's positions
    // (z1 = -10 mm, z2 = separation + 10 mm).
    const double reader_depth = Scanner::adac_forte_params().crystal.recorded_depth;
    ASSERT_EQ(reader_depth, 10.0);
    // 200 mm off the mid-plane, towards head 1.
    const Bias near1 = parallax_bias(100.0, reader_depth, 5.0);
    std::printf(
        "tracer 200 mm off the mid-plane (z = 100 mm), %zu true LORs: z bias %.3f mm, "
        "expected %.3f mm\n",
        near1.lors, near1.measured, near1.expected);
    ASSERT_GT(near1.lors, 60000u);
    EXPECT_NEAR(near1.measured, near1.expected, 0.05);
    EXPECT_LT(near1.measured, -1.6);  // towards head 1, away from the mid-plane
    EXPECT_GT(near1.measured, -2.1);
    // The other side: the same bias, mirrored.
    const Bias near2 = parallax_bias(500.0, reader_depth, 2.5);
    EXPECT_NEAR(near2.measured, near2.expected, 0.05);
    EXPECT_NEAR(near2.measured, -near1.measured, 0.08);
    // At the mid-plane there is none.
    const Bias mid = parallax_bias(300.0, reader_depth, 1.25);
    EXPECT_NEAR(mid.expected, 0.0, 1e-12);
    EXPECT_NEAR(mid.measured, 0.0, 0.05);
    // Recorded at the front faces instead (D = 0) the points are pulled towards the mid-plane
    // by the whole mean depth: the bias follows D.
    const Bias faces = parallax_bias(100.0, 0.0, 1.25);
    EXPECT_NEAR(faces.measured, faces.expected, 0.05);
    EXPECT_GT(faces.measured, 4.0);
}

}  // namespace
