// Scanner geometry and acceptance: recorded endpoints lie on the active areas, and the
// detection efficiency matches independent calculations (analytic solid angles; a brute-force
// Monte Carlo of the same physics without the event loop's sampling shortcuts).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include <string>
#include <tuple>
#include <type_traits>

#include "direction_sampler.hpp"
#include "event_geometry.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/forward/scanner_table.hpp"
#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

TrackSamples static_track(const Eigen::Vector3d& p, double duration_ms) {
    TrackSamples s;
    s.push_back(0.0, p.x(), p.y(), p.z());
    s.push_back(duration_ms, p.x(), p.y(), p.z());
    return s;
}

SimulationOptions scanner_frame(double activity = 10.0, std::uint64_t seed = 1) {
    SimulationOptions o;
    o.activity_mbq = activity;
    o.seed = seed;
    o.placement.centred = false;  // tracks given in scanner coordinates
    return o;
}

// Solid angle of the rectangle [x0, x1] x [y0, y1] in a plane at height h above the point
// (0, 0): the sum over corners of +-atan(x y / (h sqrt(x^2 + y^2 + h^2))).
double rectangle_solid_angle(double x0, double x1, double y0, double y1, double h) {
    auto f = [h](double x, double y) {
        return std::atan(x * y / (h * std::sqrt(x * x + y * y + h * h)));
    };
    return f(x1, y1) - f(x0, y1) - f(x1, y0) + f(x0, y0);
}

// The probability that an isotropic photon pair from p crosses the plane z = zb (above p) and
// the plane z = za (below p) both inside [0, w] x [0, h]: the crossings q on the upper plane
// must lie in the area and in its image through p scaled by -(zb - pz) / (pz - za).
double two_plane_efficiency(const Eigen::Vector3d& p, double za, double zb, double w, double ht) {
    const double h2 = zb - p.z(), h1 = p.z() - za;
    const double k = h2 / h1;
    double x0 = std::max(0.0, p.x() - k * (w - p.x())), x1 = std::min(w, p.x() + k * p.x());
    double y0 = std::max(0.0, p.y() - k * (ht - p.y())), y1 = std::min(ht, p.y() + k * p.y());
    if (!(x1 > x0 && y1 > y0)) return 0.0;
    const double omega = rectangle_solid_angle(x0 - p.x(), x1 - p.x(), y0 - p.y(), y1 - p.y(), h2);
    return 2.0 * omega / (4.0 * M_PI);
}

TEST(ForwardGeometry, EveryEndpointLiesOnAnActiveArea) {
    // A 60 mm slab of water across the middle of the gap (scanner frame), for scattered LORs.
    Physics ph;
    BoxShape gap;
    gap.centre = {190, 255, 300};
    gap.half = {190, 255, 30};
    ph.medium.regions = {MediumRegion::make(gap, find_material("water"))};
    const Scanner forte = Scanner::adac_forte(600.0, ph);
    const ParallelPlates& g = dynamic_cast<const ParallelPlates&>(forte.geometry());
    // A track sweeping across the whole field of view, close to the edges and the heads.
    TrackSamples track;
    for (int i = 0; i <= 200; ++i) {
        const double t = 5.0 * i;
        track.push_back(t, 5.0 + 370.0 * (i % 20) / 19.0, 5.0 + 500.0 * (i % 7) / 6.0,
                        5.0 + 590.0 * (i % 11) / 10.0);
    }
    LorBlock lors;
    TruthBlock truth;
    SimulationOptions o = scanner_frame(30.0);
    const auto sum = simulate_track(forte, track, o, lors, truth);
    ASSERT_GT(lors.size(), 20000u);
    EXPECT_GT(sum.by_kind[1], 1000u);
    EXPECT_GT(sum.by_kind[2], 1000u);
    for (std::size_t i = 0; i < lors.size(); ++i) {
        const Eigen::Vector3d a(lors.x1[i], lors.y1[i], lors.z1[i]);
        const Eigen::Vector3d b(lors.x2[i], lors.y2[i], lors.z2[i]);
        ASSERT_TRUE(g.on_active_area(a, 0.0)) << i << " " << a.transpose();
        ASSERT_TRUE(g.on_active_area(b, 0.0)) << i << " " << b.transpose();
        // Endpoint 1 on head 1 (z = -10 mm), endpoint 2 on head 2 (z = separation + 10 mm).
        ASSERT_EQ(a.z(), -10.0);
        ASSERT_EQ(b.z(), 610.0);
        ASSERT_TRUE(a.x() >= 0.0 && a.x() <= 380.0 && a.y() >= 0.0 && a.y() <= 510.0);
        ASSERT_TRUE(b.x() >= 0.0 && b.x() <= 380.0 && b.y() >= 0.0 && b.y() <= 510.0);
        if (i > 0) {
            ASSERT_GE(lors.t[i], lors.t[i - 1]);
        }
    }

    ScannerSpec ring;
    ring.name = "cylinder";
    // A water cylinder inside the ring (the track goes round it), and covers on the crystals.
    Physics pr;
    CylinderShape inner;
    inner.radius = 150.0;
    inner.length = 155.0;
    pr.medium.regions = {MediumRegion::make(inner, find_material("water"))};
    pr.medium.covers = HeadCovers::make(find_material("aluminium"), 1.0);
    const Scanner cyl = make_scanner(ring, pr);
    const Cylinder& c = dynamic_cast<const Cylinder&>(cyl.geometry());
    TrackSamples t2;
    for (int i = 0; i <= 100; ++i) {
        t2.push_back(5.0 * i, 300.0 * std::cos(i * 0.7), 300.0 * std::sin(i * 0.7),
                     60.0 * std::sin(i * 1.3));
    }
    const auto sum2 = simulate_track(cyl, t2, scanner_frame(10.0), lors, truth);
    ASSERT_GT(lors.size(), 10000u);
    EXPECT_GT(sum2.by_kind[1], 100u);
    for (std::size_t i = 0; i < lors.size(); ++i) {
        const Eigen::Vector3d a(lors.x1[i], lors.y1[i], lors.z1[i]);
        const Eigen::Vector3d b(lors.x2[i], lors.y2[i], lors.z2[i]);
        ASSERT_TRUE(c.on_active_area(a, 1e-9)) << i << " " << a.transpose();
        ASSERT_TRUE(c.on_active_area(b, 1e-9)) << i << " " << b.transpose();
        ASSERT_NEAR(std::hypot(a.x(), a.y()), 422.0, 1e-9);
        ASSERT_LE(std::abs(a.z()), 77.5);
    }
}

TEST(ForwardGeometry, EfficiencyOfTwoHeadsMatchesTheSolidAngle) {
    // Pure geometry: every photon is recorded where its line crosses the recorded depth
    // (10 mm behind the faces: z = -10 and 610), if that is on the 380 x 510 mm area.
    const Scanner forte = Scanner::adac_forte(600.0, Physics::geometry_only());
    const double duration = 2000.0;  // ms
    const Eigen::Vector3d points[] = {
        {190.0, 255.0, 300.0},  // centre of the field of view
        {20.0, 255.0, 300.0},   // 20 mm from an edge
        {40.0, 60.0, 120.0},    // near a corner, closer to head 1
        {300.0, 480.0, 520.0},  // near another corner, close to head 2
    };
    for (const auto& p : points) {
        // The decay rate there (the dead time depends on where the tracer is).
        const EmissionRates rates =
            forte.emission_rates(std::vector<Eigen::Vector3d>{p}, std::vector<double>{10.0});
        const double eff = two_plane_efficiency(p, -10.0, 610.0, 380.0, 510.0);
        const double expected = rates.true_per_ms[0] * duration * eff;
        LorBlock lors;
        TruthBlock truth;
        simulate_track(forte, static_track(p, duration), scanner_frame(), lors, truth);
        const double n = static_cast<double>(lors.size());
        EXPECT_NEAR(n, expected, 4.0 * std::sqrt(expected) + 0.003 * expected)
            << "at " << p.transpose() << ": efficiency " << eff << ", measured "
            << n / (rates.true_per_ms[0] * duration);
    }
    // The reference point's efficiency (the centre of the Forte at 525 mm, as the count-rate
    // fit uses it) against the same formula (2^20 draws).
    const Scanner at525 = Scanner::adac_forte(525.0, Physics::geometry_only());
    const double eff525 = two_plane_efficiency({190, 255, 262.5}, -10.0, 535.0, 380.0, 510.0);
    EXPECT_NEAR(at525.reference_point(at525.geometry().fov_centre()).true_efficiency, eff525,
                4.0 * std::sqrt(eff525 / (1 << 20)));
    // At the front faces instead (recorded depth 0).
    ScannerSpec spec;
    spec.recorded_depth = 0.0;
    const Scanner faces = make_scanner(spec, Physics::geometry_only());
    const Eigen::Vector3d c(190, 255, 300);
    const auto e = faces.engine().efficiency(c, LorKind::true_coincidence, 1 << 21, 99);
    EXPECT_NEAR(e.efficiency, two_plane_efficiency(c, 0.0, 600.0, 380.0, 510.0),
                4.0 * e.standard_error);
}

TEST(ForwardGeometry, EfficiencyOfARingMatchesTheAnalyticCone) {
    ScannerSpec spec;
    spec.name = "cylinder";
    spec.radius = 400.0;
    spec.length = 200.0;
    const Scanner ring = make_scanner(spec, Physics::geometry_only());
    const double r = 410.0;  // recorded radius
    for (double z0 : {0.0, 50.0, 90.0}) {
        // Both photons within |z| <= 100 at radius 410: |cot theta| <= (100 - |z0|) / 410.
        const double c = (100.0 - z0) / r;
        const double eff = c / std::sqrt(1.0 + c * c);
        const auto e =
            ring.engine().efficiency({0.0, 0.0, z0}, LorKind::true_coincidence, 1 << 20, 7);
        EXPECT_NEAR(e.efficiency, eff, 4.0 * e.standard_error + 1e-6) << z0;
    }
}

// The object of the brute-force Monte Carlo: a cylinder along y (centre, radius, length) of
// one material, with its attenuation at 511 keV split into Compton and the rest (1/mm).
struct BruteMedium {
    Eigen::Vector3d centre;
    double radius = 0.0, length = 0.0;
    double mu_compton = 0.0, mu_rest = 0.0;
};

// The Klein-Nishina total cross-section per electron, up to a constant, at k = E / 511 keV.
double kn_total(double k) {
    const double a = 1 + 2 * k, l = std::log(a);
    return (1 + k) / (k * k) * (2 * (1 + k) / a - l / k) + l / (2 * k) - (1 + 3 * k) / (a * a);
}

// A plain Monte Carlo of the physics of true and scattered coincidences, written independently
// of the event loop: isotropic pairs over the whole sphere, untruncated free paths, no bands,
// grids or pre-checks, the standard library's distributions. With a medium, each photon takes
// a free path in it (mu at its energy; Compton with probability mu_C / mu, else absorbed), a
// scattered photon takes the full Klein-Nishina angle and is lost below the threshold or if it
// interacts again; `scattered` counts the decays with exactly one photon scattered once and
// both recorded (per decay: either photon), else those with neither scattered.
double brute_force_efficiency(const Eigen::Vector3d& p, const Physics& ph, double separation,
                              bool scattered, int n, std::uint64_t seed, double& standard_error,
                              const BruteMedium* medium = nullptr) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> N(0.0, 1.0);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::exponential_distribution<double> Exp(0.034);
    std::exponential_distribution<double> free_path(1.0);
    const double T = 16.0, S = separation;
    const double sb = ph.blur.sigma(), sa = ph.acollinearity.sigma_rad();
    const double kmin = ph.scatter.energy_threshold_kev / 511.0;
    const PositronRange& pr = ph.positron_range;
    int hits = 0;
    auto face = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& d) {
        const double h = d.z() > 0 ? S - a.z() : a.z();
        return d.z() == 0 || !(h > 0) ? 0.0 : h / std::abs(d.z());
    };
    auto record = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& d, int& head) {
        const double h = d.z() > 0 ? S - a.z() : a.z();
        if (!(h > 0) || d.z() == 0) return false;
        const Eigen::Vector3d entry = a + (h / std::abs(d.z())) * d;
        const double l = Exp(g);
        if (l >= T / std::abs(d.z())) return false;
        const Eigen::Vector3d q = entry + l * d;
        const double x = q.x() + sb * N(g), y = q.y() + sb * N(g);
        head = d.z() > 0;
        return x >= 0 && x <= 380 && y >= 0 && y <= 510;
    };
    // The free path to a first interaction in the medium from a (inside it) along d at energy
    // k 511 keV, or infinity if the photon leaves it (or reaches the face) first.
    auto interaction = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& d, double k,
                           double& compton_share) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        if (!medium) return inf;
        const BruteMedium& m = *medium;
        const double mc = m.mu_compton * kn_total(k) / kn_total(1.0), mr = m.mu_rest / (k * k * k);
        compton_share = mc / (mc + mr);
        // Exit through the side (|(x, z) - centre| = R) or the caps (|y - yc| = L / 2).
        const double qx = a.x() - m.centre.x(), qz = a.z() - m.centre.z();
        const double A = d.x() * d.x() + d.z() * d.z(), B = qx * d.x() + qz * d.z(),
                     C = qx * qx + qz * qz - m.radius * m.radius;
        double out = A > 0 ? (-B + std::sqrt(B * B - A * C)) / A : inf;
        if (d.y() != 0) {
            const double yq = a.y() - m.centre.y();
            out = std::min(out, ((d.y() > 0 ? 0.5 : -0.5) * m.length - yq) / d.y());
        }
        out = std::min(out, face(a, d));
        const double s = free_path(g) / (mc + mr);
        return s < out ? s : inf;
    };
    for (int i = 0; i < n; ++i) {
        double e = std::clamp(pr.e_max_mev * (0.5 + N(g) / 6.0), 0.0, pr.e_max_mev);
        const double half = 0.5 * pr.extrapolated_range(e);
        const Eigen::Vector3d a = p + Eigen::Vector3d(half * N(g), half * N(g), half * N(g));
        const Eigen::Vector3d u = Eigen::Vector3d(N(g), N(g), N(g)).normalized();
        Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
        const Eigen::Vector3d v = (-u + sa * N(g) * e1 + sa * N(g) * e2).normalized();
        Eigen::Vector3d origin[2] = {a, a}, dir[2] = {u, v};
        int scatters = 0;
        bool lost = false;
        for (int k = 0; k < 2; ++k) {
            double share = 0.0;
            const double s = interaction(a, dir[k], 1.0, share);
            if (!std::isfinite(s)) continue;
            ++scatters;
            if (U(g) >= share) {
                lost = true;  // absorbed
                continue;
            }
            double c = 0;
            do {
                c = -1 + 2 * U(g);
            } while (2 * U(g) >= std::pow(1 / (2 - c), 2) * (1 / (2 - c) + (2 - c) - (1 - c * c)));
            const double ke = 1 / (2 - c);
            if (ke < kmin) lost = true;  // below the energy window
            const double phi = 2 * M_PI * U(g);
            const Eigen::Vector3d w = dir[k];
            const Eigen::Vector3d f1 = w.unitOrthogonal(), f2 = w.cross(f1);
            origin[k] = a + s * w;
            dir[k] = (c * w + std::sqrt(1 - c * c) * (std::cos(phi) * f1 + std::sin(phi) * f2))
                         .normalized();
            if (std::isfinite(interaction(origin[k], dir[k], ke, share))) lost = true;
        }
        if (lost || scatters != (scattered ? 1 : 0)) continue;
        int hu = 0, hv = 0;
        if (record(origin[0], dir[0], hu) && record(origin[1], dir[1], hv) && hu != hv) ++hits;
    }
    const double f = static_cast<double>(hits) / n;
    standard_error = std::sqrt(f * (1 - f) / n);
    return f;
}

// A cylinder along y of radius r and length 300 about c, of material m, for the event loop and
// for the brute force.
MediumRegion y_cylinder(const Eigen::Vector3d& c, double r, const char* m, BruteMedium& bm) {
    CylinderShape s;
    s.centre = c;
    s.axis = Eigen::Vector3d::UnitY();
    s.radius = r;
    s.length = 300.0;
    const MediumRegion region = MediumRegion::make(s, find_material(m));
    bm = {c, r, 300.0, region.mu.compton, region.mu.rest};
    return region;
}

TEST(ForwardGeometry, EventLoopAgreesWithABruteForceMonteCarlo) {
    Physics ph;  // every term on
    const Scanner forte = Scanner::adac_forte(600.0, ph);
    const Eigen::Vector3d centre(190, 255, 300), edge(15, 255, 300), corner(40, 40, 90);
    for (const Eigen::Vector3d& p : {centre, edge, corner}) {
        double se_bf = 0.0;
        const double bf = brute_force_efficiency(p, ph, 600.0, false, 1'200'000, 17, se_bf);
        const auto e = forte.engine().efficiency(p, LorKind::true_coincidence, 1'200'000, 18);
        EXPECT_NEAR(e.efficiency, bf, 4.0 * std::hypot(se_bf, e.standard_error))
            << "true at " << p.transpose();
    }
    // In an object: trues and scattered LORs (two per decay in the loop's terms: either photon
    // may scatter) in water about the centre and in steel about a point near an edge.
    for (const auto& [p, material, r] :
         {std::tuple{centre, "water", 80.0}, std::tuple{edge, "steel", 30.0}}) {
        Physics pm = ph;
        BruteMedium bm;
        pm.medium.regions = {y_cylinder(p, r, material, bm)};
        const Scanner s = Scanner::adac_forte(600.0, pm);
        for (const bool scattered : {false, true}) {
            double se_bf = 0.0;
            const double bf =
                brute_force_efficiency(p, pm, 600.0, scattered, 1'200'000, 19, se_bf, &bm);
            const auto e = s.engine().efficiency(
                p, scattered ? LorKind::scattered : LorKind::true_coincidence, 1'200'000, 20);
            const double f = scattered ? 2.0 : 1.0;
            EXPECT_NEAR(f * e.efficiency, bf, 4.0 * std::hypot(se_bf, f * e.standard_error))
                << (scattered ? "scattered" : "true") << " in " << material << " at "
                << p.transpose();
        }
    }
}

// Calls check(sampler, p, a, k, rng) for 3000 tracer positions p in each of 60 random tracer
// boxes over the field of view, each with an annihilation point a at one of the worst offsets
// from p: a corner of the cube of side 2 R (R = sp.point_margin).
template <class Check>
void probe_sampler(const ParallelPlates& g, const SamplerParams& sp, std::uint64_t seed,
                   Check check) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const double R = sp.point_margin;
    for (int trial = 0; trial < 60; ++trial) {
        const Eigen::Vector3d c(20 + 340 * U(rng), 20 + 470 * U(rng), 120 + 360 * U(rng));
        Box3 box;
        box.add(c);
        box.add(c + Eigen::Vector3d(12 * U(rng), 12 * U(rng), 12 * U(rng)));
        PlaneGridSampler s;
        s.prepare(g, box, sp);
        for (int k = 0; k < 3000; ++k) {
            const Eigen::Vector3d p =
                box.lo + (box.hi - box.lo).cwiseProduct(Eigen::Vector3d(U(rng), U(rng), U(rng)));
            const Eigen::Vector3d o(U(rng) < 0.5 ? -R : R, U(rng) < 0.5 ? -R : R,
                                    U(rng) < 0.5 ? -R : R);
            check(s, p, Eigen::Vector3d(p + o), k, rng);
        }
    }
}

// The sampler draws directions from the tracer position p, but photons leave the annihilation
// point a = p + o, |o| <= R along each axis (direction_sampler.hpp). Its region must still hold
// every direction in which a photon from a crosses the face within the blur-widened active
// area (and, for a true pair, in which the partner crosses the other face there too). Checked
// at the worst offsets, the corners of the cube of side 2R, for tracer boxes all over the
// field of view.
TEST(ForwardGeometry, DirectionsFromTheTracerCoverEveryReachableDirection) {
    const ParallelPlates g{ParallelPlates::Params{}};
    const double S = g.params().separation, blur = 18.4;
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (const double R : {0.0, 6.5, 30.0}) {
        SamplerParams sp;
        sp.blur_margin = blur;
        sp.point_margin = R;
        sp.tabulate_flat(g.crystal());
        int missed = 0, checked = 0;
        probe_sampler(g, sp, 31,
                      [&](const PlaneGridSampler& s, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& a, int k, std::mt19937_64& rng) {
                          const bool up = k % 2 == 1;
                          const Eigen::Vector3d x(-blur + (380 + 2 * blur) * U(rng),
                                                  -blur + (510 + 2 * blur) * U(rng), up ? S : 0.0);
                          const Eigen::Vector3d d = (x - a).normalized();
                          ++checked;
                          if (!s.covers(p, d, false)) ++missed;
                          // The partner along -d from a, on the other face.
                          const double t = (up ? a.z() : S - a.z()) / std::abs(d.z());
                          const Eigen::Vector3d y = a - t * d;
                          const bool pair = y.x() >= -blur && y.x() <= 380 + blur &&
                                            y.y() >= -blur && y.y() <= 510 + blur;
                          if (pair && !s.covers(p, d, true)) ++missed;
                      });
        EXPECT_EQ(missed, 0) << "of " << checked << " directions, R = " << R << " mm";
    }
}

// A blur window (direction_sampler.hpp) may only exclude deviates that could never bring the
// photon onto the active area: wherever the annihilation point lies (up to R from the tracer,
// along each axis) and wherever the photon interacts in the crystal, a deviate below the window
// leaves the recorded point off the area. Checked at the worst offsets, with the interaction
// anywhere along the photon's path through the crystal.
TEST(ForwardGeometry, BlurWindowsOnlyExcludeDeviatesThatCannotBeRecorded) {
    const ParallelPlates g{ParallelPlates::Params{}};
    const double S = g.params().separation, T = g.params().crystal.thickness;
    const double sigma = 3.06, blur = 6 * sigma;
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (const double R : {0.0, 6.5}) {
        SamplerParams sp;
        sp.blur_margin = blur;
        sp.blur_sigma = sigma;
        sp.point_margin = R;
        sp.tabulate_flat(g.crystal());
        int windowed = 0, wrong = 0;
        probe_sampler(
            g, sp, 41,
            [&](const PlaneGridSampler& s, const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                int k, std::mt19937_64& rng) {
                const bool up = k % 2 == 1;
                // A crossing near an edge (of x or of y), inside or out.
                auto near_edge = [&](double width) {
                    return U(rng) < 0.5 ? -blur - 15 + (blur + 30) * U(rng)
                                        : width - 15 + (blur + 30) * U(rng);
                };
                auto across = [&](double width) { return -blur + (width + 2 * blur) * U(rng); };
                const bool x_edge = k % 4 < 2;
                const Eigen::Vector3d q(x_edge ? near_edge(380) : across(380),
                                        x_edge ? across(510) : near_edge(510), up ? S : 0.0);
                const Eigen::Vector3d d = (q - a).normalized();
                const BlurWindow w = s.window(p, d);
                if (!w.x.bounded() && !w.y.bounded()) {
                    return;
                }
                ++windowed;
                // The interaction point, anywhere along the path through the crystal.
                const double l = U(rng) * T / std::abs(d.z());
                const double h = up ? S - a.z() : a.z();
                const Eigen::Vector3d hit = a + (h / std::abs(d.z()) + l) * d;
                // The deviates that would put it on the area must lie in the window.
                const double need_lo_x = (0.0 - hit.x()) / sigma,
                             need_hi_x = (380 - hit.x()) / sigma;
                const double need_lo_y = (0.0 - hit.y()) / sigma,
                             need_hi_y = (510 - hit.y()) / sigma;
                // Every deviate that records it (within the 6-sigma truncation) is in the window.
                const bool recordable =
                    need_lo_x <= 6 && need_hi_x >= -6 && need_lo_y <= 6 && need_hi_y >= -6;
                if (recordable && (std::max(need_lo_x, -6.0) < w.x.lo - 1e-9 ||
                                   std::min(need_hi_x, 6.0) > w.x.hi + 1e-9 ||
                                   std::max(need_lo_y, -6.0) < w.y.lo - 1e-9 ||
                                   std::min(need_hi_y, 6.0) > w.y.hi + 1e-9)) {
                    ++wrong;
                }
            });
        EXPECT_GT(windowed, 1000) << "R = " << R;
        EXPECT_EQ(wrong, 0) << "of " << windowed << " photons in windows, R = " << R << " mm";
    }
}

// Directions are drawn from the tracer position and the region of directions is widened for
// the positron range (direction_sampler.hpp): with a range ten times that of water (6 sigma is
// 65 mm) and no blur to hide it, a margin too small loses LORs near the edges and the corner.
TEST(ForwardGeometry, EventLoopAgreesWithABruteForceMonteCarloForALongPositronRange) {
    Physics ph;
    ph.positron_range.density = 0.1;
    ph.blur.enabled = false;
    const Scanner forte = Scanner::adac_forte(600.0, ph);
    const Eigen::Vector3d centre(190, 255, 300), edge(15, 255, 300), corner(40, 40, 120);
    for (const Eigen::Vector3d& p : {centre, edge, corner}) {
        double se_bf = 0.0;
        const double bf = brute_force_efficiency(p, ph, 600.0, false, 800'000, 23, se_bf);
        const auto e = forte.engine().efficiency(p, LorKind::true_coincidence, 800'000, 24);
        EXPECT_NEAR(e.efficiency, bf, 4.0 * std::hypot(se_bf, e.standard_error))
            << "true at " << p.transpose();
    }
    // Scattered near the edge, in water.
    Physics pm = ph;
    BruteMedium bm;
    pm.medium.regions = {y_cylinder(edge, 60.0, "water", bm)};
    const Scanner s = Scanner::adac_forte(600.0, pm);
    double se_bf = 0.0;
    const double bf = brute_force_efficiency(edge, pm, 600.0, true, 800'000, 25, se_bf, &bm);
    const auto e = s.engine().efficiency(edge, LorKind::scattered, 800'000, 26);
    EXPECT_NEAR(2.0 * e.efficiency, bf, 4.0 * std::hypot(se_bf, 2.0 * e.standard_error))
        << "scattered at the edge";
}

TEST(ForwardGeometry, ForteSeparationRangeAndParameters) {
    EXPECT_THROW(Scanner::adac_forte_params(249.0), ParameterError);
    EXPECT_THROW(Scanner::adac_forte_params(801.0), ParameterError);
    EXPECT_NO_THROW(Scanner::adac_forte_params(250.0));
    EXPECT_NO_THROW(Scanner::adac_forte_params(800.0));
    ScannerSpec s;
    s.name = "plates";
    s.separation = 1200.0;
    s.width = 1000.0;
    s.height = 100.0;
    auto g = make_geometry(s);
    EXPECT_EQ(g->fov_centre(), Eigen::Vector3d(500.0, 50.0, 600.0));
    s.name = "nonsense";
    EXPECT_THROW(make_geometry(s), ParameterError);
    ScannerSpec f;
    f.radius = 100.0;  // not a Forte parameter
    EXPECT_THROW(make_geometry(f), ParameterError);
    ParallelPlates::Params bad;
    bad.width = -1.0;
    EXPECT_THROW(ParallelPlates{bad}, ParameterError);
}

}  // namespace

namespace {

// The guide table of the direction sampler picks each index with its share of the weights and
// never one of weight zero, whatever the uniform (its ends included).
TEST(ForwardSampler, GuideTablePicksByWeight) {
    std::array<double, 12> w{0.0, 3.0, 0.0, 0.0, 1.0, 0.5, 0.0, 7.5, 2.0, 0.0, 1.0, 0.0};
    GuideTable<12> table;
    table.build(w);
    EXPECT_DOUBLE_EQ(table.total(), 15.0);
    std::array<int, 12> count{};
    const int n = 600'000;
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int i = 0; i < n; ++i) ++count[table.pick(U(g))];
    for (std::size_t i = 0; i < w.size(); ++i) {
        const double p = w[i] / 15.0;
        EXPECT_NEAR(static_cast<double>(count[i]) / n, p, 5 * std::sqrt(p * (1 - p) / n) + 1e-12)
            << i;
    }
    for (double u : {0.0, std::nextafter(1.0, 0.0), 0.2, 0.2 + 1e-17, 11.0 / 15.0}) {
        EXPECT_GT(w[table.pick(u)], 0.0) << u;
    }
}

}  // namespace

namespace {

// The bound on a scattered photon's crystal path (geometry.hpp): from any point between the
// heads, towards any point of interaction in the opposite head's crystal under the active area
// widened by the margin, the path T / |cos| through the crystal is within it. The corners of
// that area are the worst case, so they are always among the points tried.
// The ring's line test (may_record) is a necessary condition: a photon it drops is never
// recorded, whatever its depth in the crystal and its blur; and it drops most of the photons
// that cross the inner face beyond the active length. The recorded point is the interaction
// point moved by the tangential blur along the ring and by the axial blur along z, at the
// recorded radius.
TEST(ForwardGeometry, RingLineTestOnlyDropsPhotonsThatCannotBeRecorded) {
    const Cylinder g{Cylinder::Params{}};  // radius 412, length 155, crystal 30 mm
    const double m = 15.0, r_rec = 412.0 + g.crystal().recorded_depth;
    std::mt19937_64 rng(61);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> N(0.0, 1.0);
    int violations = 0, unrecordable = 0, dropped = 0, recordable = 0;
    for (int i = 0; i < 40000; ++i) {
        // Points inside the ring, some beyond the active length (a tracer outside the field
        // of view), and isotropic directions.
        const double rho = 350.0 * std::sqrt(U(rng)), phi = 2 * M_PI * U(rng);
        const Eigen::Vector3d p(rho * std::cos(phi), rho * std::sin(phi), -250 + 500 * U(rng));
        const Eigen::Vector3d d = Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized();
        PhotonEntry e;
        if (!g.enter(p, d, e)) continue;
        bool can = false;
        for (int k = 0; k < 12; ++k) {
            const double l = e.path * (k < 2 ? k : U(rng));
            const double b1 = m * (2 * U(rng) - 1);
            const double b2 = k % 3 == 0 ? -m : (k % 3 == 1 ? m : m * (2 * U(rng) - 1));
            Eigen::Vector3d out;
            if (!g.record(e, d, l, b1, b2, out)) continue;
            can = true;
            // At the recorded radius, displaced along the ring by atan(b1 / rho_i) and along
            // z by b2 from the interaction point q.
            const Eigen::Vector3d q = e.point + l * d;
            ASSERT_NEAR(std::hypot(out.x(), out.y()), r_rec, 1e-9);
            ASSERT_NEAR(out.z(), q.z() + b2, 1e-9);
            const double turn =
                std::atan2(q.x() * out.y() - q.y() * out.x(), q.x() * out.x() + q.y() * out.y());
            ASSERT_NEAR(turn, std::atan(b1 / std::hypot(q.x(), q.y())), 1e-12);
        }
        const bool may = g.may_record(p, d, m);
        violations += can && !may;
        recordable += can;
        unrecordable += !can;
        dropped += !can && !may;
    }
    EXPECT_EQ(violations, 0);
    EXPECT_GT(recordable, 2000);
    // Most lines that miss are dropped (the rest cross the face within the widened length).
    EXPECT_GT(dropped, 0.8 * unrecordable);
}

TEST(ForwardGeometry, ScatterPathBoundHoldsForEveryReachablePoint) {
    const ParallelPlates g{ParallelPlates::Params{}};
    const double S = g.params().separation, T = g.params().crystal.thickness, m = 18.4;
    std::mt19937_64 rng(53);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double tightest = 0.0;
    int violations = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d q(-50 + 480 * U(rng), -50 + 610 * U(rng), 1 + (S - 2) * U(rng));
        const bool b_up = i % 2 == 0;  // photon B towards head 1: the partner ends on head 0
        const Eigen::Vector3d db(0.1, -0.2, b_up ? 1.0 : -1.0);
        const double bound = g.scatter_path_bound(q, db, m);
        const double corner_x[2] = {-m, 380 + m}, corner_y[2] = {-m, 510 + m};
        for (int k = 0; k < 8; ++k) {
            const double x = k < 4 ? corner_x[k % 2] : -m + (380 + 2 * m) * U(rng);
            const double y = k < 4 ? corner_y[k / 2] : -m + (510 + 2 * m) * U(rng);
            const double depth = T * U(rng);
            const double z = b_up ? -depth : S + depth;
            const Eigen::Vector3d d = (Eigen::Vector3d(x, y, z) - q).normalized();
            const double path = T / std::abs(d.z());
            violations += path > bound * (1 + 1e-12);
            tightest = std::max(tightest, path / bound);
        }
    }
    EXPECT_EQ(violations, 0);
    EXPECT_GT(tightest, 0.95);  // the bound is reached (towards a corner, at the face)
}

}  // namespace

namespace {

// A stand-in geometry with every function of the event loop's interface (declared only: the
// concept looks at signatures), and variants that each break one requirement.
enum class Break { nothing, not_final, no_valid_pair, record_returns_void, crystal_by_value };

template <Break b>
struct FakeParts {
    using V = Eigen::Vector3d;
    std::conditional_t<b == Break::crystal_by_value, Crystal, const Crystal&> crystal() const;
    bool enter(const V& a, const V& d, PhotonEntry& e) const;
    double path_to_depth(const PhotonEntry& e, const V& d, double depth) const;
    std::conditional_t<b == Break::record_returns_void, void, bool> record(const PhotonEntry& e,
                                                                           const V& d, double l,
                                                                           double b1, double b2,
                                                                           V& out) const;
    DirectionBand band(const Box3& box, double margin) const;
    double max_path(const DirectionBand& band) const;
    bool may_record(const V& p, const V& d, double lateral) const;
    double scatter_path_bound(const V& q, const V& db, double margin) const;
    double distance_to_surface(const V& a, const V& d) const;
    double face_cos(const PhotonEntry& e, const V& d) const;
    template <class R>
    V random_endpoint(int head, R& rng) const;
    int heads() const;
    static bool valid_pair(int h1, int h2) requires(b != Break::no_valid_pair);
};
template <Break b>
struct FakeGeometry final : FakeParts<b> {};
struct OpenGeometry : FakeParts<Break::nothing> {};  // not final

// The concept the event loop is written against (event_geometry.hpp) holds for the built-in
// geometries and for any final class with the interface, and fails for a class that is not
// final, lacks one of the functions or has one of another signature. (Checked when this file
// compiles; the test names the check.)
TEST(ForwardGeometry, TheEventLoopsConceptStatesItsInterface) {
    static_assert(EventGeometry<ParallelPlates>);
    static_assert(EventGeometry<Cylinder>);
    static_assert(EventGeometry<FakeGeometry<Break::nothing>>);
    static_assert(!EventGeometry<OpenGeometry>);
    static_assert(!EventGeometry<FakeGeometry<Break::no_valid_pair>>);
    static_assert(!EventGeometry<FakeGeometry<Break::record_returns_void>>);
    static_assert(!EventGeometry<FakeGeometry<Break::crystal_by_value>>);
    static_assert(!EventGeometry<Crystal>);
    // The samplers the loop picks for the built-in geometries meet the sampler's concept.
    static_assert(DirectionSamplerFor<SamplerFor<ParallelPlates>::type, ParallelPlates>);
    static_assert(DirectionSamplerFor<SamplerFor<Cylinder>::type, Cylinder>);
    static_assert(!DirectionSamplerFor<BandSampler<Cylinder>, ParallelPlates>);
    SUCCEED();
}

}  // namespace

namespace {

// The scanner table (scanner_table.hpp): the names, the geometries, the options each takes and
// the calibration references all come from it.

// Gives the spec a valid value for the option (one that differs from every default).
void give(ScannerSpec& s, ScannerOption o) {
    switch (o) {
        case ScannerOption::separation:
            s.separation = 500.0;
            break;
        case ScannerOption::area:
            s.width = 300.0;
            s.height = 400.0;
            break;
        case ScannerOption::radius:
            s.radius = 300.0;
            break;
        case ScannerOption::length:
            s.length = 100.0;
            break;
        case ScannerOption::thickness:
            s.thickness = 20.0;
            break;
        case ScannerOption::mu:
            s.mu = 0.05;
            break;
        case ScannerOption::recorded_depth:
            s.recorded_depth = 5.0;
            break;
    }
}

std::string fingerprint(const Geometry& g) {
    return g.describe() + "; mu " + std::to_string(g.crystal().mu) + ", recorded at " +
           std::to_string(g.crystal().recorded_depth);
}

std::vector<ScannerOption> all_options() {
    std::vector<ScannerOption> v;
    for (std::size_t i = 0; i < scanner_option_count; ++i)
        v.push_back(static_cast<ScannerOption>(i));
    return v;
}

TEST(ForwardScannerTable, NamesAndLookUpComeFromTheTable) {
    std::vector<std::string> names;
    for (const ScannerKind& k : scanner_table()) names.emplace_back(k.name);
    EXPECT_EQ(scanner_names(), names);
    EXPECT_EQ(scanner_names(), (std::vector<std::string>{"forte", "plates", "cylinder"}));
    EXPECT_EQ(find_scanner("adac-forte").name, "forte");
    for (const ScannerKind& k : scanner_table()) {
        EXPECT_EQ(&find_scanner(k.name), &k);
        EXPECT_FALSE(k.description.empty()) << k.name;
        EXPECT_NE(
            scanner_help().find(std::string(k.name) + " (" + std::string(k.description) + ")"),
            std::string::npos)
            << k.name;
    }
    try {
        find_scanner("hrrt");
        ADD_FAILURE() << "no error for an unknown scanner";
    } catch (const ParameterError& e) {
        EXPECT_STREQ(e.what(), "unknown scanner 'hrrt' (known: forte, plates, cylinder)");
    }
    ScannerSpec s;
    s.name = "hrrt";
    EXPECT_THROW(make_geometry(s), ParameterError);
    // Titles in figures: the scanner's by either name, an unknown name as given.
    EXPECT_EQ(scanner_title("forte"), "ADAC Forte");
    EXPECT_EQ(scanner_title("adac-forte"), "ADAC Forte");
    EXPECT_EQ(scanner_title("cylinder"), "cylinder");
    EXPECT_EQ(scanner_title("hrrt"), "hrrt");
}

// What each built-in scanner takes, stated here independently of the table.
TEST(ForwardScannerTable, EachScannerTakesItsOwnOptions) {
    using O = ScannerOption;
    const std::vector<std::pair<std::string, std::vector<O>>> takes{
        {"forte", {O::separation, O::thickness, O::mu, O::recorded_depth}},
        {"plates", {O::separation, O::area, O::thickness, O::mu, O::recorded_depth}},
        {"cylinder", {O::radius, O::length, O::thickness, O::mu, O::recorded_depth}},
    };
    for (const auto& [name, options] : takes) {
        const ScannerKind& k = find_scanner(name);
        for (const O o : all_options()) {
            const bool expected = std::find(options.begin(), options.end(), o) != options.end();
            EXPECT_EQ(k.options.contains(o), expected) << name << " " << scanner_option_flag(o);
        }
    }
    EXPECT_EQ(scanners_taking(O::separation), "forte and plates");
    EXPECT_EQ(scanners_taking(O::area), "plates");
    EXPECT_EQ(scanners_taking(O::radius), "cylinder");
    EXPECT_EQ(scanners_taking(O::mu), "forte, plates and cylinder");
}

// Every entry builds a geometry from its defaults; each option that applies changes it; each
// that does not is refused, the message naming the option, the scanner and those it applies to.
TEST(ForwardScannerTable, EveryEntryBuildsItsGeometryAndRefusesOptionsOfOthers) {
    for (const ScannerKind& k : scanner_table()) {
        ScannerSpec spec;
        spec.name = std::string(k.name);
        const auto g = make_geometry(spec);
        ASSERT_TRUE(g) << k.name;
        EXPECT_TRUE(g->inside(g->fov_centre())) << k.name;
        if (!k.alias.empty()) {
            ScannerSpec a = spec;
            a.name = std::string(k.alias);
            EXPECT_EQ(fingerprint(*make_geometry(a)), fingerprint(*g)) << k.alias;
        }
        for (const ScannerOption o : all_options()) {
            ScannerSpec given = spec;
            give(given, o);
            ASSERT_TRUE(scanner_option_given(given, o));
            EXPECT_FALSE(scanner_option_given(spec, o));
            if (k.options.contains(o)) {
                const auto changed = make_geometry(given);
                EXPECT_NE(fingerprint(*changed), fingerprint(*g))
                    << k.name << " " << scanner_option_flag(o);
                continue;
            }
            // The scanners it applies to, from the table.
            std::vector<std::string> takers;
            for (const ScannerKind& other : scanner_table()) {
                if (other.options.contains(o)) takers.emplace_back(other.name);
            }
            ASSERT_FALSE(takers.empty());
            try {
                make_geometry(given);
                ADD_FAILURE() << scanner_option_flag(o) << " accepted by " << k.name;
            } catch (const ParameterError& e) {
                const std::string m = e.what();
                EXPECT_EQ(m, "the " + std::string(scanner_option_flag(o)) +
                                 " does not apply to scanner " + spec.name + " (only to " +
                                 scanners_taking(o) + ")");
                for (const auto& t : takers) EXPECT_NE(m.find(t), std::string::npos) << m;
            }
            EXPECT_THROW(make_scanner(given, Physics::geometry_only()), ParameterError);
        }
    }
    ScannerSpec f;
    f.radius = 300.0;
    f.length = 100.0;
    try {
        make_geometry(f);
        ADD_FAILURE() << "--radius accepted by the Forte";
    } catch (const ParameterError& e) {
        EXPECT_STREQ(e.what(), "the radius does not apply to scanner forte (only to cylinder)");
    }
}

// A scanner takes its entry's geometry and count-rate parameters (the Forte's, fitted: every
// built-in scanner has them).
TEST(ForwardScannerTable, ScannersTakeTheirEntrysCountRates) {
    for (const ScannerKind& k : scanner_table()) {
        ScannerSpec spec;
        spec.name = std::string(k.name);
        spec.thickness = 20.0;
        const Scanner s = make_scanner(spec, Physics::geometry_only());
        EXPECT_EQ(fingerprint(s.geometry()), fingerprint(*make_geometry(spec)));
        EXPECT_EQ(s.geometry().crystal().thickness, 20.0);
        EXPECT_EQ(s.count_rates().source, k.count_rates().source);
        EXPECT_EQ(s.count_rates().efficiency, CountRateParams::adac_forte().efficiency);
        EXPECT_EQ(s.count_rates().dead_time_us, CountRateParams::adac_forte().dead_time_us);
        EXPECT_EQ(s.count_rates().window_ns, CountRateParams::adac_forte().window_ns);
        EXPECT_EQ(s.geometry().heads(), k.name == "cylinder" ? 1 : 2);
    }
    ScannerSpec forte;
    const Scanner s = make_scanner(forte, Physics::geometry_only());
    EXPECT_NE(s.geometry().describe().find("600 mm apart"), std::string::npos);
    EXPECT_NE(s.describe().find("dead time"), std::string::npos) << s.describe();
}

}  // namespace

// The field of view: between the heads and over their area (plates); inside the ring and within
// its length (cylinder). A point between the planes but beside the heads is out of view.
TEST(ForwardGeometry, FieldOfViewIsTheHullOfTheActiveAreas) {
    const auto forte = peptkit::forward::make_geometry({});
    const Eigen::Vector3d c = forte->fov_centre();
    EXPECT_TRUE(forte->inside(c));
    EXPECT_TRUE(forte->inside({1.0, 1.0, 1.0}));
    EXPECT_FALSE(forte->inside(c + Eigen::Vector3d(5000.0, 0.0, 0.0)));
    EXPECT_FALSE(forte->inside({-1.0, 255.0, 300.0}));
    EXPECT_FALSE(forte->inside({190.0, 511.0, 300.0}));
    EXPECT_FALSE(forte->inside({190.0, 255.0, 600.0}));
    peptkit::forward::ScannerSpec ring;
    ring.name = "cylinder";
    const auto cyl = peptkit::forward::make_geometry(ring);
    EXPECT_TRUE(cyl->inside({0.0, 0.0, 77.0}));
    EXPECT_FALSE(cyl->inside({0.0, 0.0, 78.0}));  // beyond half the default 155 mm length
    EXPECT_FALSE(cyl->inside({413.0, 0.0, 0.0}));
}
