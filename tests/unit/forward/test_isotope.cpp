// The isotopes of the scanner model: the table against its sources, the lookup, and the positron
// spectrum and range of each against the tabulated mean energy and ranges (isotope.hpp,
// positron_range.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/random.hpp"
#include "peptkit/forward/count_rates.hpp"
#include "peptkit/forward/isotope.hpp"
#include "peptkit/forward/physics.hpp"
#include "peptkit/forward/positron_range.hpp"

namespace {

using namespace peptkit::forward;
using peptkit::core::Rng;

// The allowed positron spectrum written apart from the library, in kinetic energy T (MeV):
// p W (W0 - W)^2 F with F = 2 pi eta / (exp(2 pi eta) - 1), eta = alpha Z W / p.
double independent_spectrum(double t, double e_max, int z) {
    const double me = 0.51099895, alpha = 1.0 / 137.035999;
    const double w = 1.0 + t / me, w0 = 1.0 + e_max / me;
    const double p = std::sqrt(w * w - 1.0);
    const double y = 2.0 * M_PI * alpha * z * w / p;
    const double f = z == 0 ? 1.0 : y / (std::exp(y) - 1.0);
    return p * w * (w0 - w) * (w0 - w) * f;
}

PositronRange range_of(const Isotope& iso) {
    PositronRange r;
    r.use_isotope(iso);
    return r;
}

TEST(ForwardIsotope, TableHoldsTheEvaluatedValues) {
    // NuDat 3 / ENSDF (isotope.hpp): E_max and positrons per decay.
    const Isotope& f = find_isotope("F-18");
    EXPECT_DOUBLE_EQ(f.e_max_mev, 0.6335);
    EXPECT_DOUBLE_EQ(f.positron_fraction, 0.9686);
    // The count-rate functions' default is this isotope's fraction.
    EXPECT_EQ(f.positron_fraction, f18_positron_fraction);
    EXPECT_NEAR(f.half_life_s, 109.77 * 60, 1e-9);
    EXPECT_EQ(f.daughter_z, 8);
    const Isotope& g = find_isotope("Ga-68");
    EXPECT_NEAR(g.e_max_mev, 1.899, 0.0005);
    EXPECT_NEAR(g.positron_fraction, 0.889, 0.0005);
    EXPECT_EQ(g.daughter_z, 30);
    const Isotope& c = find_isotope("Cu-64");
    EXPECT_DOUBLE_EQ(c.e_max_mev, 0.6531);
    EXPECT_NEAR(c.positron_fraction, 0.175, 0.0005);
    EXPECT_NEAR(c.half_life_s, 12.701 * 3600, 1e-6);
    EXPECT_EQ(c.daughter_z, 28);
    ASSERT_EQ(isotopes().size(), 3u);
    EXPECT_EQ(isotopes()[0].name, "F-18");
    EXPECT_EQ(&default_isotope(), &f);
    EXPECT_EQ(isotope_names(), "F-18, Ga-68, Cu-64");
    for (const Isotope& i : isotopes()) {
        EXPECT_GT(i.e_mean_mev, 0.3 * i.e_max_mev) << i.name;
        EXPECT_LT(i.e_mean_mev, 0.5 * i.e_max_mev) << i.name;
        EXPECT_GT(i.max_range_water_mm, i.mean_range_water_mm) << i.name;
    }
    EXPECT_EQ(f.describe(),
              "F-18 (half-life 109.77 min, E_max 0.6335 MeV, mean 0.2498 MeV, 0.9686 positrons "
              "per decay)");
    EXPECT_NE(c.describe().find("half-life 12.701 h"), std::string::npos);
}

TEST(ForwardIsotope, LookupIgnoresCaseAndHyphensAndNamesTheKnownOnes) {
    EXPECT_EQ(find_isotope("ga68").name, "Ga-68");
    EXPECT_EQ(find_isotope("CU-64").name, "Cu-64");
    EXPECT_EQ(find_isotope("f18").name, "F-18");
    for (const char* bad : {"Tc-99m", "", "-", "F-19"}) {
        try {
            (void)find_isotope(bad);
            ADD_FAILURE() << bad;
        } catch (const peptkit::core::ParameterError& e) {
            EXPECT_EQ(std::string(e.what()),
                      std::string("unknown isotope '") + bad + "' (known: F-18, Ga-68, Cu-64)");
        }
    }
}

TEST(ForwardIsotope, PhysicsCarriesTheIsotopeAndItsSpectrum) {
    const Physics p;
    EXPECT_EQ(p.isotope.name, "F-18");
    EXPECT_EQ(p.positron_range.e_max_mev, p.isotope.e_max_mev);
    EXPECT_EQ(p.positron_range.daughter_z, p.isotope.daughter_z);
    Physics q;
    q.isotope.positron_fraction = 0.0;
    EXPECT_THROW(q.validate(), peptkit::core::ParameterError);
    q.isotope.positron_fraction = 1.5;
    EXPECT_THROW(q.validate(), peptkit::core::ParameterError);
    // set_isotope sets the isotope and its spectrum together.
    Physics g;
    g.set_isotope(find_isotope("Ga-68"));
    EXPECT_EQ(g.isotope.name, "Ga-68");
    EXPECT_EQ(g.positron_range.e_max_mev, find_isotope("Ga-68").e_max_mev);
    EXPECT_EQ(g.positron_range.daughter_z, find_isotope("Ga-68").daughter_z);
    EXPECT_NO_THROW(g.validate());
}

TEST(ForwardIsotope, SpectrumIsTheAllowedShapeWithTheFermiFunction) {
    for (const Isotope& iso : isotopes()) {
        const PositronRange r = range_of(iso);
        // Proportional to the independent formula across the spectrum.
        const double k = r.spectrum(0.5 * iso.e_max_mev) /
                         independent_spectrum(0.5 * iso.e_max_mev, iso.e_max_mev, iso.daughter_z);
        for (double f : {0.01, 0.1, 0.3, 0.7, 0.95, 0.999}) {
            const double t = f * iso.e_max_mev;
            EXPECT_NEAR(
                r.spectrum(t), k * independent_spectrum(t, iso.e_max_mev, iso.daughter_z),
                1e-9 * k * independent_spectrum(0.5 * iso.e_max_mev, iso.e_max_mev, iso.daughter_z))
                << iso.name << " at " << t;
        }
        EXPECT_EQ(r.spectrum(0.0), 0.0);
        EXPECT_EQ(r.spectrum(iso.e_max_mev), 0.0);
        EXPECT_EQ(r.spectrum(-0.1), 0.0);
        // The mean energy of the shape against the evaluated mean (within 1.5 %: the Fermi
        // function is the non-relativistic one).
        EXPECT_NEAR(r.mean_energy(), iso.e_mean_mev, 0.015 * iso.e_mean_mev) << iso.name;
    }
    // Without the Coulomb factor (Z' = 0) the mean is lower: the repulsion pushes positrons up.
    PositronRange bare = range_of(find_isotope("Ga-68"));
    const double with = bare.mean_energy();
    bare.daughter_z = 0;
    EXPECT_LT(bare.mean_energy(), with - 0.03);
}

TEST(ForwardIsotope, SampledEnergiesFollowTheSpectrum) {
    for (const Isotope& iso : isotopes()) {
        const PositronRange r = range_of(iso);
        const PositronRange::Sampler s = r.sampler();
        // The cumulative distribution of the independent formula at ten energies.
        const int nq = 20000;
        std::vector<double> cdf(nq + 1, 0.0);
        for (int i = 0; i < nq; ++i) {
            cdf[i + 1] = cdf[i] + independent_spectrum((i + 0.5) * iso.e_max_mev / nq,
                                                       iso.e_max_mev, iso.daughter_z);
        }
        Rng rng(5);
        const int n = 400000;
        std::vector<int> below(10, 0);
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            const double e = s.energy_from(rng.normal());
            ASSERT_GE(e, 0.0);
            ASSERT_LE(e, iso.e_max_mev);
            sum += e;
            for (int b = 0; b < 10; ++b) below[b] += e < (b + 0.5) * 0.1 * iso.e_max_mev;
        }
        for (int b = 0; b < 10; ++b) {
            const double pexp = cdf[static_cast<int>((b + 0.5) * 0.1 * nq)] / cdf[nq];
            const double sd = std::sqrt(pexp * (1 - pexp) / n);
            EXPECT_NEAR(static_cast<double>(below[b]) / n, pexp, 5 * sd + 2e-4)
                << iso.name << " below " << (b + 0.5) * 0.1 << " E_max";
        }
        // The sampler's mean energy: the spectrum's, and the evaluated one within 1.5 %.
        const double mean = sum / n;
        EXPECT_NEAR(mean, r.mean_energy(), 0.003 * r.mean_energy()) << iso.name;
        EXPECT_NEAR(mean, iso.e_mean_mev, 0.015 * iso.e_mean_mev) << iso.name;
    }
}

TEST(ForwardIsotope, RangesAgainstTheTabulatedOnesInWater) {
    // Conti & Eriksson, EJNMMI Phys. 3 (2016) 8, Table 1 (isotope.hpp): mean and maximum
    // ranges in water. The mean of Palmer's extrapolated range over the spectrum is the mean
    // range within 10 %; R_ex(E_max) is the maximum range less 5-12 %.
    for (const Isotope& iso : isotopes()) {
        const PositronRange r = range_of(iso);
        EXPECT_NEAR(r.mean_extrapolated_range(), iso.mean_range_water_mm,
                    0.1 * iso.mean_range_water_mm)
            << iso.name;
        const double rmax = r.extrapolated_range(iso.e_max_mev);
        EXPECT_GT(rmax, 0.88 * iso.max_range_water_mm) << iso.name;
        EXPECT_LT(rmax, 0.95 * iso.max_range_water_mm) << iso.name;

        // The sampled offsets: N(0, R_ex / 2) per axis, so E[d_k^2] = E[(R_ex / 2)^2] over the
        // spectrum (by quadrature) and E|d| = 2 sqrt(2 / pi) E[R_ex / 2].
        const int nq = 20000;
        double w = 0.0, m2 = 0.0;
        for (int i = 0; i < nq; ++i) {
            const double t = (i + 0.5) * iso.e_max_mev / nq;
            const double f = independent_spectrum(t, iso.e_max_mev, iso.daughter_z);
            const double h = 0.5 * r.extrapolated_range(t);
            w += f;
            m2 += f * h * h;
        }
        m2 /= w;
        Rng rng(17);
        const PositronRange::Sampler s = r.sampler();
        const int n = 400000;
        double s2[3] = {0, 0, 0}, len = 0.0;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d d = s.offset(rng);
            for (int k = 0; k < 3; ++k) s2[k] += d[k] * d[k];
            len += d.norm();
            ASSERT_LE(d.cwiseAbs().maxCoeff(), 7.0 * r.max_sigma());
        }
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(s2[k] / n, m2, 0.02 * m2) << iso.name << k;
        EXPECT_NEAR(len / n, 2.0 * std::sqrt(2.0 / M_PI) * 0.5 * r.mean_extrapolated_range(),
                    0.01 * r.mean_extrapolated_range())
            << iso.name;
    }
    // Ga-68 positrons go about five times as far as F-18's.
    const double ratio = range_of(find_isotope("Ga-68")).mean_extrapolated_range() /
                         range_of(find_isotope("F-18")).mean_extrapolated_range();
    EXPECT_GT(ratio, 4.8);
    EXPECT_LT(ratio, 5.9);
}

}  // namespace
