// The object around the tracer (medium.hpp, material.hpp) and what the event loop does with it:
// chords and optical depths against closed forms, a narrow beam against exp(-mu L), the trues'
// attenuation at the centre of a water cylinder against a quadrature, the scatter fraction
// growing with the object's size, and no object scatter without a medium.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/forward/medium.hpp"
#include "peptkit/forward/simulator.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;
using V = Eigen::Vector3d;

MediumRegion cylinder(double r, double length, const char* material, double fill = 1.0,
                      V centre = V::Zero(), V axis = V::UnitZ()) {
    CylinderShape c;
    c.centre = centre;
    c.axis = axis;
    c.radius = r;
    c.length = length;
    return MediumRegion::make(c, find_material(material), fill);
}

MediumRegion box(V size, const char* material, V centre = V::Zero()) {
    BoxShape b;
    b.centre = centre;
    b.half = 0.5 * size;
    return MediumRegion::make(b, find_material(material));
}

V direction(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

TEST(ForwardMaterial, AttenuationCoefficientsAt511keV) {
    // mu/rho (cm^2/g) of the table, and the Compton share of each.
    const struct {
        const char* name;
        double mu_rho;
    } want[] = {{"water", 0.0960},     {"perspex", 0.0932}, {"polyethylene", 0.0985},
                {"aluminium", 0.0837}, {"steel", 0.0833},   {"glass", 0.0861}};
    for (const auto& w : want) {
        const Material& m = find_material(w.name);
        EXPECT_NEAR(m.mass_attenuation, w.mu_rho, 0.0005) << w.name;
        EXPECT_NEAR(m.total_per_mm(), 0.1 * w.mu_rho * m.density, 1e-4) << w.name;
        // Compton dominates at 511 keV: over 99 % for light materials, over 95 % for iron.
        const double share = m.compton_per_mm() / m.total_per_mm();
        EXPECT_GT(share, m.name == "steel" ? 0.95 : 0.99) << w.name;
        EXPECT_LT(share, 1.0) << w.name;
        EXPECT_NEAR(m.total_per_mm(0.6), 0.6 * m.total_per_mm(), 1e-12);
    }
    // Water's mean free path at 511 keV: 104 mm.
    EXPECT_NEAR(1.0 / find_material("water").total_per_mm(), 104.2, 0.3);
    EXPECT_THROW(find_material("lead"), ParameterError);
}

TEST(ForwardMaterial, KleinNishinaTotalCrossSection) {
    EXPECT_DOUBLE_EQ(klein_nishina_ratio(1.0), 1.0);
    // Towards the Thomson limit at low energy: sigma_T / sigma_KN(511) = 6.6524e-25 /
    // 2.8654e-25 = 2.3216 (k -> 0).
    EXPECT_NEAR(klein_nishina_ratio(1e-4), 2.3216, 0.002);
    // Decreasing with energy.
    EXPECT_GT(klein_nishina_ratio(0.7), klein_nishina_ratio(0.8));
    // The same total from integrating the differential cross-section the angle sampler uses
    // (ScatterModel::density at 511 keV; sigma = pi r_e^2 * integral over cos theta):
    // Simpson over [-1, 1].
    const int n = 2000;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double c = -1.0 + 2.0 * i / n;
        s += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * ScatterModel::density(c);
    }
    s *= 2.0 / n / 3.0;
    const double re = 2.8179403262e-13;
    EXPECT_NEAR(M_PI * re * re * s, 2.8654e-25, 0.0002e-25);
}

TEST(ForwardMaterial, AcceptedFractionOfComptonScatters) {
    // The share of Klein-Nishina scatters at 511 keV leaving the photon above the threshold:
    // a plain rejection sample of the full density against ScatterModel::accepted_fraction().
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (double kev : {350.0, 250.0, 450.0}) {
        ScatterModel m;
        m.energy_threshold_kev = kev;
        const double cmin = 2.0 - 511.0 / kev;
        int kept = 0, in = 0;
        while (kept < 400000) {
            const double c = -1.0 + 2.0 * U(g);
            if (2.0 * U(g) >= ScatterModel::density(c)) continue;
            ++kept;
            in += c >= cmin;
        }
        const double f = static_cast<double>(in) / kept;
        EXPECT_NEAR(m.accepted_fraction(), f, 4.0 * std::sqrt(f * (1 - f) / kept)) << kev;
    }
    ScatterModel m;
    EXPECT_GT(m.accepted_fraction(), 0.3);
    EXPECT_LT(m.accepted_fraction(), 0.7);
}

TEST(ForwardMedium, ChordsOfACylinderAndABox) {
    Medium m;
    m.regions = {cylinder(50.0, 200.0, "water")};
    const double mu = find_material("water").total_per_mm();
    // From the centre: out through the side (R / sin theta) or a cap (L/2 / |cos theta|).
    for (double theta : {0.05, 0.3, 0.46, 0.47, 1.0, 1.5707963, 2.0, 3.0}) {
        const V d = direction(theta, 0.7);
        const double want = std::min(50.0 / std::sin(theta), 100.0 / std::abs(std::cos(theta)));
        EXPECT_NEAR(m.optical_depth(V::Zero(), d, 1e9).total(), mu * want, 1e-9 * want) << theta;
    }
    // Across it at impact parameter b, from outside: 2 sqrt(R^2 - b^2); a miss: 0.
    for (double b : {0.0, 20.0, 49.0, 51.0}) {
        const V o(-300.0, b, 30.0);
        const double want = b < 50.0 ? 2.0 * std::sqrt(2500.0 - b * b) : 0.0;
        EXPECT_NEAR(m.optical_depth(o, V::UnitX(), 1e9).total(), mu * want, 1e-9) << b;
        // t_max cuts the path: up to the centre line, half of it.
        EXPECT_NEAR(m.optical_depth(o, V::UnitX(), 300.0).total(), 0.5 * mu * want, 1e-9) << b;
    }
    // A box 100 x 60 x 40 about (10, 0, 0): from its centre the nearest face along each ray.
    m.regions = {box(V(100, 60, 40), "steel", V(10, 0, 0))};
    const double mus = find_material("steel").total_per_mm();
    for (double theta : {0.1, 0.8, 1.2, 1.5707963, 2.5}) {
        for (double phi : {0.0, 0.4, 1.0, 2.0, 4.0}) {
            const V d = direction(theta, phi);
            double want = 1e300;
            const V half(50, 30, 20);
            for (int k = 0; k < 3; ++k) {
                if (std::abs(d[k]) > 0) want = std::min(want, half[k] / std::abs(d[k]));
            }
            EXPECT_NEAR(m.optical_depth(V(10, 0, 0), d, 1e9).total(), mus * want, 1e-9 * want)
                << theta << " " << phi;
        }
    }
}

TEST(ForwardMedium, OverlappingRegionsTheLaterWins) {
    // A steel drum (radius 80) of glass beads (radius 75, fill 0.6) along z, from its centre
    // along x: 75 mm of beads then 5 mm of steel.
    const double mg = find_material("glass").total_per_mm(0.6);
    const double ms = find_material("steel").total_per_mm();
    Medium drum;
    drum.regions = {cylinder(80.0, 220.0, "steel"), cylinder(75.0, 200.0, "glass", 0.6)};
    EXPECT_NEAR(drum.optical_depth(V::Zero(), V::UnitX(), 1e9).total(), 75 * mg + 5 * ms, 1e-9);
    // Along the axis: 100 mm of beads then the 10 mm steel base.
    EXPECT_NEAR(drum.optical_depth(V::Zero(), V::UnitZ(), 1e9).total(), 100 * mg + 10 * ms, 1e-9);
    // In the other order the steel, later, fills it all.
    Medium solid;
    solid.regions = {cylinder(75.0, 200.0, "glass", 0.6), cylinder(80.0, 220.0, "steel")};
    EXPECT_NEAR(solid.optical_depth(V::Zero(), V::UnitX(), 1e9).total(), 80 * ms, 1e-9);
    // The segments from outside through the drum: steel, beads, steel.
    Medium::Segments s;
    const std::size_t k = drum.segments(V(-200, 0, 0), V::UnitX(), 1e9, s);
    ASSERT_EQ(k, 3u);
    EXPECT_EQ(s[0].region, 0u);
    EXPECT_EQ(s[1].region, 1u);
    EXPECT_EQ(s[2].region, 0u);
    EXPECT_NEAR(s[0].t0, 120.0, 1e-9);
    EXPECT_NEAR(s[1].t0, 125.0, 1e-9);
    EXPECT_NEAR(s[2].t0, 275.0, 1e-9);
    EXPECT_NEAR(s[2].t1, 280.0, 1e-9);
    // Scatter points: the optical depth reached in the beads, then in the steel wall.
    double t = 0.0;
    Attenuation there;
    ASSERT_TRUE(drum.depth_point(V::Zero(), V::UnitX(), 1e9, 0.5 * 75 * mg, t, there));
    EXPECT_NEAR(t, 37.5, 1e-9);
    EXPECT_NEAR(there.total(), mg, 1e-15);
    ASSERT_TRUE(drum.depth_point(V::Zero(), V::UnitX(), 1e9, 75 * mg + 2 * ms, t, there));
    EXPECT_NEAR(t, 77.0, 1e-9);
    EXPECT_NEAR(there.total(), ms, 1e-15);
    EXPECT_FALSE(drum.depth_point(V::Zero(), V::UnitX(), 1e9, 75 * mg + 5.01 * ms, t, there));
    // Cut short by t_max (a detector face): no scatter point beyond it.
    EXPECT_FALSE(drum.depth_point(V::Zero(), V::UnitX(), 30.0, 0.5 * 75 * mg, t, there));
}

TEST(ForwardMedium, TwoRegionsGiveTheSamePiecesAsMany) {
    // Two regions take a shorter way (medium.hpp); a third region far from every ray sends the
    // same two through the general one. Drums both ways round, disjoint and crossing regions.
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const std::vector<std::vector<MediumRegion>> pairs = {
        {cylinder(80.0, 220.0, "steel"), cylinder(75.0, 200.0, "glass", 0.6)},
        {cylinder(75.0, 200.0, "glass", 0.6), cylinder(80.0, 220.0, "steel")},
        {box(V(60, 60, 60), "water", V(-50, 0, 0)), box(V(40, 80, 40), "aluminium", V(60, 10, 0))},
        {cylinder(50.0, 300.0, "perspex", 1.0, V::Zero(), V::UnitX()),
         cylinder(40.0, 300.0, "water")}};
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        Medium two, three;
        two.regions = pairs[k];
        three.regions = pairs[k];
        three.regions.push_back(box(V(1, 1, 1), "steel", V(5000, 5000, 5000)));
        for (int r = 0; r < 2000; ++r) {
            const V o = 150.0 * V(U(g), U(g), U(g));
            const V d = V(U(g), U(g), U(g)).normalized();
            const double t_max = 400.0 * (0.5 + 0.5 * U(g));
            Medium::Segments a, b;
            const std::size_t na = two.segments(o, d, t_max, a),
                              nb = three.segments(o, d, t_max, b);
            ASSERT_EQ(na, nb) << k << " " << r;
            for (std::size_t j = 0; j < na; ++j) {
                EXPECT_EQ(a[j].region, b[j].region);
                EXPECT_NEAR(a[j].t0, b[j].t0, 1e-9);
                EXPECT_NEAR(a[j].t1, b[j].t1, 1e-9);
            }
            EXPECT_NEAR(two.optical_depth(o, d, t_max).total(),
                        three.optical_depth(o, d, t_max).total(), 1e-12);
        }
    }
}

TEST(ForwardMedium, NarrowBeamFollowsExpMinusMuL) {
    // A pencil beam through a 100 mm water slab and a 20 mm steel slab: photons given free
    // optical depths Exp(1) leave unscattered with probability exp(-mu L).
    std::mt19937_64 g(11);
    std::exponential_distribution<double> E(1.0);
    for (const auto& [material, thickness] :
         {std::pair{"water", 100.0}, std::pair{"steel", 20.0}}) {
        Medium m;
        m.regions = {box(V(500, 500, thickness), material, V(0, 0, 200))};
        const V o(3, -4, 0);
        const int n = 400000;
        int through = 0;
        for (int i = 0; i < n; ++i) {
            double t = 0.0;
            Attenuation there;
            through += m.depth_point(o, V::UnitZ(), 1e9, E(g), t, there) ? 0 : 1;
        }
        const double want = std::exp(-find_material(material).total_per_mm() * thickness);
        const double f = static_cast<double>(through) / n;
        EXPECT_NEAR(f, want, 4.0 * std::sqrt(want * (1 - want) / n)) << material;
        // The same as an attenuation of the event loop: exp of minus the optical depth.
        EXPECT_NEAR(std::exp(-m.optical_depth(o, V::UnitZ(), 1e9).total()), want, 1e-12);
    }
}

// A unit vector at angle at most `angle` from d (uniform in the cap's angle and azimuth).
V tilted(const V& d, double angle, std::mt19937_64& g) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const V e1 = d.unitOrthogonal(), e2 = d.cross(e1);
    const double a = angle * U(g), phi = 2.0 * M_PI * U(g);
    return (std::cos(a) * d + std::sin(a) * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
}

TEST(ForwardMedium, DepthBoundsHoldForEveryRayOfABundle) {
    // Rays from a box of points along directions from a box of tracer positions to a cell of a
    // plane (tilted by up to the slack): every one's optical depth, cut at `reach` for the lower
    // bound, lies within the bundle's bounds. Drums (nested cylinders) at tilted axes and a
    // rotated box, with the points inside, across a wall and outside.
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const V axis = V(0.3, 1.0, 0.2).normalized();
    BoxShape b;
    b.centre = V(10, -5, 0);
    b.half = V(40, 25, 30);
    b.axes = Eigen::AngleAxisd(0.4, V(1, 2, 3).normalized()).toRotationMatrix();
    std::vector<Medium> media(3);
    media[0].regions = {cylinder(55.0, 100.0, "perspex", 1.0, V::Zero(), axis),
                        cylinder(50.0, 90.0, "glass", 0.6, V::Zero(), axis)};
    media[1].regions = {cylinder(60.0, 300.0, "steel", 1.0, V(5, 0, 0), V::UnitZ()),
                        cylinder(57.0, 290.0, "water", 1.0, V(5, 0, 0), V::UnitZ())};
    media[2].regions = {MediumRegion::make(b, find_material("aluminium"))};
    int tight = 0;
    for (std::size_t k = 0; k < media.size(); ++k) {
        const Medium& m = media[k];
        for (int trial = 0; trial < 60; ++trial) {
            // Points about a centre up to 65 mm out (inside, across the walls or outside).
            const V c = 65.0 * V(U(g) - 0.5, U(g) - 0.5, U(g) - 0.5) * 2.0 / std::sqrt(3.0);
            const double size = trial % 3 == 0 ? 0.0 : 6.0 * U(g);
            Box3 tracers;
            tracers.add(c);
            tracers.add(c + V(size, size * U(g), size * U(g)));
            Box3 points = tracers;
            points.grow(trial % 2 == 0 ? 0.0 : 2.0);
            // A cell of the plane z = +-300, 40 x 30 mm somewhere within 200 mm of the axis.
            const double z = trial % 2 == 0 ? 300.0 : -300.0;
            const V cell0(400.0 * (U(g) - 0.5), 400.0 * (U(g) - 0.5), z);
            const V cell1 = cell0 + V(40, 30, 0);
            Box3 vectors;
            vectors.lo = {cell0.x() - tracers.hi.x(), cell0.y() - tracers.hi.y(),
                          z - tracers.hi.z()};
            vectors.hi = {cell1.x() - tracers.lo.x(), cell1.y() - tracers.lo.y(),
                          z - tracers.lo.z()};
            const double slack = trial % 4 == 0 ? 0.02 : 0.0;
            const bool towards = trial % 5 != 0;  // else photon A, opposite
            RayBundle bundle;
            bundle.set_points(points);
            bundle.set_vectors(vectors);
            bundle.set_slack(slack);
            const double reach = 100.0 + 200.0 * U(g);
            const Bounds bound = m.depth_bounds(bundle, reach);
            ASSERT_LE(bound.lo, bound.hi);
            double lowest = 1e300;
            for (int r = 0; r < 400; ++r) {
                const V a = points.lo + (points.hi - points.lo).cwiseProduct(V(U(g), U(g), U(g)));
                const V p =
                    tracers.lo + (tracers.hi - tracers.lo).cwiseProduct(V(U(g), U(g), U(g)));
                const V q = cell0 + (cell1 - cell0).cwiseProduct(V(U(g), U(g), 0.0));
                V d = tilted((q - p).normalized(), slack, g);
                if (!towards) d = -d;
                const double cut = m.optical_depth(a, d, reach).total();
                const double whole = m.optical_depth(a, d, 1e9).total();
                ASSERT_LE(bound.lo, cut + 1e-12) << k << " " << trial;
                ASSERT_GE(bound.hi, whole - 1e-12) << k << " " << trial;
                lowest = std::min(lowest, cut);
            }
            // Not only true but of use: where the rays are all inside, the lower bound is a
            // good part of the smallest depth met.
            if (bound.lo > 0.5 * lowest) ++tight;
        }
    }
    EXPECT_GT(tight, 20);
    // Every direction from the centre of a water cylinder: at least mu R (its radius), at most
    // mu times its diagonal.
    Medium w;
    w.regions = {cylinder(50.0, 200.0, "water")};
    RayBundle all;
    Box3 centre;
    centre.add(V::Zero());
    all.set_points(centre);
    all.set_every_direction();
    const double mu = find_material("water").total_per_mm();
    const Bounds bw = w.depth_bounds(all);
    EXPECT_NEAR(bw.lo, mu * 50.0, 1e-12);
    EXPECT_NEAR(bw.hi, mu * std::sqrt(200.0 * 200.0 + 100.0 * 100.0), 1e-12);
}

// The scattered coincidences of the event loop against a brute-force single-scatter Monte
// Carlo written here from scatter.hpp's description, for a point at the centre of the Forte
// inside a water cylinder (geometry only but scatter: no range, acollinearity, depth of
// interaction or blur): photon B isotropic, A opposite; A's free optical depth Exp(1) places its
// scatter point; a Compton scatter with probability mu_C / mu, its angle drawn by rejection
// from the Klein-Nishina density over all angles and kept in the energy window; B and the
// scattered A must reach different heads, be recorded on the active areas at the recorded depth
// and cross the medium unscattered (A at its new energy). Every bound the loop folds into its
// rates (the cells' crossings, the scatter depth, the Compton share) is thereby checked.
TEST(ForwardMedium, ScatteredCoincidencesMatchABruteForceSingleScatter) {
    const V c(190, 255, 300);
    Physics ph = Physics::geometry_only();
    ph.scatter.enabled = true;
    ph.medium.regions = {cylinder(50.0, 200.0, "perspex", 1.0, c, V::UnitY()),
                         cylinder(45.0, 180.0, "glass", 0.6, c, V::UnitY())};
    const Scanner s = Scanner::adac_forte(600.0, ph);
    const auto loop = s.engine().efficiency(c, LorKind::scattered, 1 << 21, 4);

    // Recorded at depth 10 mm behind a face (z = 0 or 600) on the 380 x 510 mm area.
    auto recorded = [](const V& o, const V& d, int& head, V& entry) {
        if (d.z() == 0.0) return false;
        head = d.z() > 0.0 ? 1 : 0;
        const double t = ((head == 1 ? 600.0 : 0.0) - o.z()) / d.z();
        if (!(t > 0.0)) return false;
        entry = o + t * d;
        const V at = entry + (10.0 / std::abs(d.z())) * d;
        return at.x() >= 0.0 && at.x() <= 380.0 && at.y() >= 0.0 && at.y() <= 510.0;
    };
    const double cos_max = ph.scatter.cos_max_angle();
    std::mt19937_64 g(21);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const Medium& m = ph.medium;
    const long n = 1L << 23;
    long hits = 0;
    for (long i = 0; i < n; ++i) {
        const double cz = 2.0 * U(g) - 1.0, phi = 2.0 * M_PI * U(g);
        const double sz = std::sqrt(1.0 - cz * cz);
        const V db(sz * std::cos(phi), sz * std::sin(phi), cz);
        int hb = 0;
        V eb;
        if (!recorded(c, db, hb, eb)) continue;
        const V da = -db;
        double t = 0.0;
        Attenuation there;
        const double reach = ((da.z() > 0.0 ? 600.0 : 0.0) - c.z()) / da.z();
        if (!m.depth_point(c, da, reach, -std::log(1.0 - U(g)), t, there)) continue;
        if (!(U(g) * there.total() < there.compton)) continue;
        double ct = 0.0;
        do ct = 2.0 * U(g) - 1.0;
        while (!(U(g) * 2.0 < ScatterModel::density(ct)));
        if (ct < cos_max) continue;
        const double st = std::sqrt(1.0 - ct * ct), az = 2.0 * M_PI * U(g);
        const V e1 = da.unitOrthogonal(), e2 = da.cross(e1);
        const V ds = ct * da + st * (std::cos(az) * e1 + std::sin(az) * e2);
        const V o = c + t * da;
        int hs = 0;
        V es;
        if (!recorded(o, ds, hs, es) || hs == hb) continue;
        const double k = 1.0 / (2.0 - ct);
        const double tau = m.optical_depth(c, db, (eb - c).norm()).total() +
                           m.optical_depth_at(o, ds, (es - o).norm(), k);
        hits += U(g) < std::exp(-tau) ? 1 : 0;
    }
    const double want = static_cast<double>(hits) / static_cast<double>(n);
    const double sigma = std::hypot(std::sqrt(want / static_cast<double>(n)), loop.standard_error);
    EXPECT_GT(hits, 20000);
    EXPECT_NEAR(loop.efficiency, want, 4.0 * sigma);
}

TEST(ForwardMedium, ParsesRegionsAndCovers) {
    const MediumRegion r =
        parse_medium_region("cylinder:radius=75,length=200,material=glass,fill=0.6,axis=x");
    const auto& c = std::get<CylinderShape>(r.shape);
    EXPECT_EQ(c.radius, 75.0);
    EXPECT_EQ(c.length, 200.0);
    EXPECT_EQ(c.axis, V::UnitX());
    EXPECT_EQ(r.fill, 0.6);
    EXPECT_EQ(r.material->name, "glass");
    const MediumRegion b = parse_medium_region("box:size=10:20:30,material=water,centre=1:2:3");
    EXPECT_EQ(std::get<BoxShape>(b.shape).half, V(5, 10, 15));
    EXPECT_EQ(std::get<BoxShape>(b.shape).centre, V(1, 2, 3));
    const HeadCovers hc = parse_head_covers("aluminium:1.5");
    EXPECT_EQ(hc.thickness, 1.5);
    EXPECT_NEAR(hc.optical_depth(1.0, 0.5), 3.0 * find_material("aluminium").total_per_mm(), 1e-12);
    // Errors name the key and what was expected.
    auto message = [](const char* spec) {
        try {
            (void)parse_medium_region(spec);
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("cylinder:radius=-1,length=2,material=water")
                  .find("radius: expected a "
                        "number > 0"),
              std::string::npos);
    EXPECT_NE(message("cylinder:length=2,material=water").find("needs radius"), std::string::npos);
    EXPECT_NE(message("sphere:radius=2").find("unknown shape 'sphere'"), std::string::npos);
    EXPECT_NE(message("box:size=1:2,material=water").find("size: expected three numbers"),
              std::string::npos);
    EXPECT_NE(message("box:size=1:2:3,material=lead").find("unknown material 'lead'"),
              std::string::npos);
    EXPECT_NE(message("box:size=1:2:3,material=water,fill=1.5").find("fill: expected a fraction"),
              std::string::npos);
    EXPECT_NE(message("box:size=1:2:3,material=water,radius=3").find("unknown key 'radius'"),
              std::string::npos);
    EXPECT_THROW(parse_head_covers("aluminium"), ParameterError);
    EXPECT_THROW(parse_head_covers("aluminium:0"), ParameterError);
}

TEST(ForwardMedium, PlacedAsTheTrack) {
    // A drum along z in the track's frame, turned by y:90 and centred in the Forte: its axis
    // runs along x through the centre of the field of view.
    Medium m;
    m.regions = {cylinder(50.0, 200.0, "water")};
    Placement p;
    p.rotation = parse_rotation("y:90");
    const V centre(190, 255, 300);
    const Medium placed = m.placed(p, centre);
    const double mu = find_material("water").total_per_mm();
    EXPECT_NEAR(placed.optical_depth(centre, V::UnitX(), 1e9).total(), 100 * mu, 1e-9);
    EXPECT_NEAR(placed.optical_depth(centre, V::UnitZ(), 1e9).total(), 50 * mu, 1e-9);
    const Medium shifted = placed.shifted(V(0, 0, -37.5));
    EXPECT_NEAR(shifted.optical_depth(V(190, 255, 262.5), V::UnitZ(), 1e9).total(), 50 * mu, 1e-9);
}

// The efficiency of trues per decay at the centre of the Forte (600 mm), with and without a
// medium.
double true_efficiency(const Physics& ph, const V& p) {
    const Scanner s = Scanner::adac_forte(600.0, ph);
    return s.engine().efficiency(p, LorKind::true_coincidence, 1 << 21, 9).efficiency;
}

TEST(ForwardMedium, TruesAtTheCentreOfAWaterCylinderAreAttenuated) {
    // A long water cylinder of radius 50 along x (parallel to the heads) through the centre:
    // both photons of a pair leave it after R / sin(theta) each, theta their angle to the axis,
    // so the trues are thinned by the mean of exp(-2 mu R / sin theta) over the directions the
    // heads accept. The mean by quadrature over head 2's area (a direction towards (x, y) on
    // its face, weighted by its solid angle h dx dy / r^3; at the centre the opposite
    // direction meets head 1 exactly when this one meets head 2), independent of the loop.
    const double R = 50.0, mu = find_material("water").total_per_mm();
    const V c(190, 255, 300);
    // The mean of exp(-2 mu R / sin theta - 2 t / cos_face) over head 2's area (t: the covers'
    // optical depth at normal incidence).
    auto mean_crossing = [&](double t) {
        double num = 0.0, den = 0.0;
        const int n = 760;
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) {
                const double x = (i + 0.5) * 380.0 / n - 190.0, y = (j + 0.5) * 510.0 / n - 255.0;
                const double r = std::sqrt(x * x + y * y + 300.0 * 300.0);
                const double w = 300.0 / (r * r * r);
                const double sin_theta = std::sqrt(1.0 - (x / r) * (x / r));
                const double cos_face = 300.0 / r;
                num += w * std::exp(-2.0 * mu * R / sin_theta - 2.0 * t / cos_face);
                den += w;
            }
        }
        return num / den;
    };
    const double want = mean_crossing(0.0);
    Physics ph = Physics::geometry_only();
    const double bare = true_efficiency(ph, c);
    ph.medium.regions = {cylinder(R, 2000.0, "water", 1.0, c, V::UnitX())};
    const double in_water = true_efficiency(ph, c);
    // Binomial errors of the two efficiencies (2^21 draws each, about 0.2 % of the ratio).
    const double ratio = in_water / bare;
    EXPECT_NEAR(ratio, want, 0.006 * want);
    EXPECT_LT(ratio, std::exp(-2.0 * mu * R) * 1.001);  // never less than 2R of water
    // And covers of 2 mm of aluminium on top: exp(-mu t / cos) on each side.
    ph.medium.covers = HeadCovers::make(find_material("aluminium"), 2.0);
    const double covered = true_efficiency(ph, c);
    const double want_covered = mean_crossing(find_material("aluminium").total_per_mm() * 2.0);
    EXPECT_NEAR(covered / bare, want_covered, 0.006 * want_covered);
}

// The scatter fraction S / (S + T) at the centre of the Forte (600 mm) inside a water cylinder
// of radius r (length 200 mm, axis along y, parallel to the heads), every term on.
double scatter_fraction(double r) {
    Physics ph;
    const V c(190, 255, 300);
    ph.medium.regions = {cylinder(r, 200.0, "water", 1.0, c, V::UnitY())};
    const Scanner s = Scanner::adac_forte(600.0, ph);
    const double t = s.engine().efficiency(c, LorKind::true_coincidence, 1 << 20, 5).efficiency;
    // Either photon may scatter: the scattered category runs at twice the decay rate.
    const double sc = 2.0 * s.engine().efficiency(c, LorKind::scattered, 1 << 20, 6).efficiency;
    return sc / (sc + t);
}

TEST(ForwardMedium, ScatterFractionGrowsWithTheObject) {
    const double f25 = scatter_fraction(25.0), f50 = scatter_fraction(50.0),
                 f100 = scatter_fraction(100.0);
    EXPECT_LT(f25, f50);
    EXPECT_LT(f50, f100);
    // Magnitude: a 20 cm water cylinder in a 3D PET scanner with a 350-450 keV window gives
    // 30-40 % (NEMA NU 2 scatter fractions; e.g. the ECAT EXACT HR+ in 3D mode, 36 %); the
    // Forte's open geometry (no septa, large heads) is in the same regime. The single-scatter
    // model misses multiple scatters (about a fifth of the scattered coincidences in such a
    // phantom), so it must come out at 20-45 %, and a 5 cm cylinder well below.
    EXPECT_GT(f100, 0.20);
    EXPECT_LT(f100, 0.45);
    EXPECT_LT(f25, 0.15);
    EXPECT_GT(f25, 0.02);
}

TEST(ForwardMedium, NoMediumNoObjectScatter) {
    const Scanner s = Scanner::adac_forte(600.0, Physics{});
    const V c(190, 255, 300);
    EXPECT_EQ(s.engine().efficiency(c, LorKind::scattered, 1 << 16, 1).efficiency, 0.0);
    EXPECT_EQ(s.reference_point(c, 1 << 16).scattered_efficiency, 0.0);
    const EmissionRates e = s.emission_rates(10.0, 1);
    EXPECT_EQ(e.scattered_per_ms[0], 0.0);
    EXPECT_EQ(s.point_rates(c, 10.0, 1 << 16).scattered_per_s, 0.0);
    SimulationOptions o;
    o.activity_mbq = 10.0;
    TrackSamples track;
    track.push_back(0.0, 0, 0, 0);
    track.push_back(500.0, 0, 0, 0);
    LorBlock lors;
    TruthBlock truth;
    const auto sum = simulate_track(s, track, o, lors, truth);
    EXPECT_GT(sum.by_kind[0], 10000u);
    EXPECT_EQ(sum.by_kind[1], 0u);
    // With a medium the decay rate is the same (it depends on the activity and the camera), the
    // scattered decay rate twice the true one (either photon may scatter), and the trues are
    // attenuated.
    Physics ph;
    ph.medium.regions = {cylinder(50.0, 200.0, "water", 1.0, c, V::UnitY())};
    const Scanner w = Scanner::adac_forte(600.0, ph);
    const EmissionRates ew = w.emission_rates(10.0, 1);
    EXPECT_EQ(ew.true_per_ms[0], e.true_per_ms[0]);
    EXPECT_EQ(ew.scattered_per_ms[0], 2.0 * ew.true_per_ms[0]);
    EXPECT_GT(w.reference_point(c, 1 << 16).scattered_efficiency, 0.0);
    const auto sw = simulate_track(w, track, o, lors, truth);
    EXPECT_GT(sw.by_kind[1], 1000u);
    // At least the attenuation of 2 x 50 mm of water, at most that of the longest paths.
    const double mu = find_material("water").total_per_mm();
    const double ratio = static_cast<double>(sw.by_kind[0]) / static_cast<double>(sum.by_kind[0]);
    EXPECT_LT(ratio, std::exp(-mu * 100.0) * 1.03);
    EXPECT_GT(ratio, std::exp(-mu * 100.0 / 0.8) * 0.97);
}

}  // namespace
