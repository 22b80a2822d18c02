// The spectrum of E(t) (spectrum.hpp) against records whose spectrum is known: sums of sines
// found at their frequencies within the stated resolution, their power (area a^2 / 2 under each
// peak) and Parseval's sum computed here in the time domain; a line removed by the linear
// detrend; the padding; the relative amplitude per revolution (amplitude.hpp) against a signal
// whose extremes are known; and the errors on bad records.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim_analysis/amplitude.hpp"
#include "peptkit/sim_analysis/spectrum.hpp"

namespace {

using namespace peptkit::sim_analysis;
constexpr double pi = std::numbers::pi;

struct Record {
    std::vector<double> t, x;
};

// n samples every dt of f(t), from t = 0.
template <class F>
Record sampled(std::size_t n, double dt, F f) {
    Record r;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) * dt;
        r.t.push_back(t);
        r.x.push_back(f(t));
    }
    return r;
}

// The area of P over [f0, f1].
double band_power(const Spectrum& s, double f0, double f1) {
    const double df = s.frequency[1] - s.frequency[0];
    double sum = 0.0;
    for (std::size_t k = 0; k < s.frequency.size(); ++k) {
        if (s.frequency[k] >= f0 && s.frequency[k] <= f1) sum += s.power[k] * df;
    }
    return sum;
}

}  // namespace

TEST(SimAnalysisSpectrum, SumOfSinesPeaksAtTheStrongestWithinTheResolution) {
    // 3 + 2 sin(2 pi 1.37 t) + 0.5 sin(2 pi 4.71 t + 0.4), 1000 samples every 5 ms: T = 5 s,
    // resolution 1 / T = 0.2 Hz; both tones between bins of the unpadded transform.
    const Record r = sampled(1000, 0.005, [](double t) {
        return 3.0 + 2.0 * std::sin(2 * pi * 1.37 * t) + 0.5 * std::sin(2 * pi * 4.71 * t + 0.4);
    });
    for (const Detrend d : {Detrend::mean, Detrend::linear}) {
        SpectrumOptions o;
        o.detrend = d;
        const Spectrum s = power_spectrum(r.t, r.x, o, "test");
        EXPECT_NEAR(s.resolution, 0.2, 1e-12);
        EXPECT_EQ(s.padded, 8192u);                     // the first power of two >= 8 x 1000
        EXPECT_NEAR(s.frequency.back(), 100.0, 1e-12);  // Nyquist, fs / 2
        // Within the resolution, as promised; the interpolation does much better (measured
        // 2e-4 Hz, a thousandth of 1/T, with the linear detrend's small bias on a sine).
        EXPECT_NEAR(s.dominant, 1.37, s.resolution);
        EXPECT_NEAR(s.dominant, 1.37, 0.01 * s.resolution) << detrend_name(d);
        // The power of each tone, the area of its peak: a^2 / 2 (Heinzel et al. 2002).
        EXPECT_NEAR(band_power(s, 1.37 - 0.6, 1.37 + 0.6), 2.0, 0.02 * 2.0) << detrend_name(d);
        EXPECT_NEAR(band_power(s, 4.71 - 0.6, 4.71 + 0.6), 0.125, 0.02 * 0.125) << detrend_name(d);
    }
    // With the floor above the strongest tone, the weaker one is found.
    SpectrumOptions above;
    above.search_floor = 3.0;
    EXPECT_NEAR(power_spectrum(r.t, r.x, above, "test").dominant, 4.71, 0.01 * 0.2);
}

TEST(SimAnalysisSpectrum, ParsevalHoldsWithTheWindowComputedHere) {
    // Sum_k P_k fs / M equals sum_n (w_n y_n)^2 / sum_n w_n^2, y the record less its mean, with
    // the Hann window sin^2(pi n / N) written here.
    const Record r = sampled(777, 0.01, [](double t) {
        return 1.0 + std::sin(2 * pi * 0.9 * t) + 0.3 * std::cos(2 * pi * 7.3 * t) +
               0.1 * std::sin(2 * pi * 31.0 * t * t);
    });
    SpectrumOptions o;
    o.detrend = Detrend::mean;
    o.padding = 3;
    const Spectrum s = power_spectrum(r.t, r.x, o, "test");
    EXPECT_EQ(s.padded, 4096u);  // >= 3 x 777 = 2331
    double mean = 0.0;
    for (double v : r.x) mean += v;
    mean /= static_cast<double>(r.x.size());
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < r.x.size(); ++i) {
        const double w = std::pow(std::sin(pi * static_cast<double>(i) / 777.0), 2);
        num += w * w * (r.x[i] - mean) * (r.x[i] - mean);
        den += w * w;
    }
    const double df = s.frequency[1];
    double area = 0.0;
    for (double p : s.power) area += p * df;
    EXPECT_NEAR(area, num / den, 1e-12 * num / den);
    EXPECT_NEAR(s.windowed_variance, num / den, 1e-12 * num / den);
}

TEST(SimAnalysisSpectrum, LinearDetrendRemovesALineAndTheMeanDetrendDoesNot) {
    // E = 5 + 3 t + 0.01 sin(2 pi 2 t): with the line removed the sine is the dominant peak;
    // with the mean alone, the ramp's leakage (falling as 1/f^2 from f = 0 under the window)
    // outweighs it at the default floor 2 / T and the peak found is not 2 Hz.
    const Record r = sampled(
        400, 0.01, [](double t) { return 5.0 + 3.0 * t + 0.01 * std::sin(2 * pi * 2 * t); });
    SpectrumOptions lin;
    EXPECT_NEAR(power_spectrum(r.t, r.x, lin, "test").dominant, 2.0, 0.01 * 0.25);
    SpectrumOptions mean;
    mean.detrend = Detrend::mean;
    EXPECT_GT(std::abs(power_spectrum(r.t, r.x, mean, "test").dominant - 2.0), 0.25);
    // A line alone leaves nothing after the linear detrend.
    const Record line = sampled(400, 0.01, [](double t) { return 5.0 + 3.0 * t; });
    const Spectrum s = power_spectrum(line.t, line.x, lin, "test");
    double top = 0.0;
    for (double p : s.power) top = std::max(top, p);
    EXPECT_LT(top, 1e-24);
}

TEST(SimAnalysisSpectrum, BadRecordsAreRefusedWithTheirReason) {
    const Record r = sampled(15, 0.01, [](double t) { return t; });
    try {
        power_spectrum(r.t, r.x, {}, "sim.h5: /observables/kinetic_energy");
        FAIL() << "15 samples accepted";
    } catch (const peptkit::core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("sim.h5: /observables/kinetic_energy: 15 samples"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("at least 16"), std::string::npos) << e.what();
    }
    Record uneven = sampled(40, 0.01, [](double t) { return std::sin(t); });
    uneven.t[20] += 0.003;
    EXPECT_THROW(power_spectrum(uneven.t, uneven.x, {}, "test"), peptkit::core::InputError);
    Record bad = sampled(40, 0.01, [](double t) { return std::sin(t); });
    bad.x[3] = std::nan("");
    EXPECT_THROW(power_spectrum(bad.t, bad.x, {}, "test"), peptkit::core::InputError);
    SpectrumOptions high;
    high.search_floor = 50.0;  // the Nyquist frequency of 10 ms samples
    const Record ok = sampled(40, 0.01, [](double t) { return std::sin(t); });
    EXPECT_THROW(power_spectrum(ok.t, ok.x, high, "test"), peptkit::core::ParameterError);
    SpectrumOptions none;
    none.padding = 0;
    EXPECT_THROW(power_spectrum(ok.t, ok.x, none, "test"), peptkit::core::ParameterError);
}

TEST(SimAnalysisAmplitude, MaxOverMinAndRelativeSpreadPerRevolution) {
    // E = 2 + cos(5 omega t) over two revolutions and a half at omega = pi/2 rad/s (T = 4 s),
    // sampled every 5 ms: each whole revolution holds the extremes 1 and 3 (max/min = 3) and
    // sigma / <E> = (1 / sqrt 2) / 2; the last half revolution is covered at 50 %.
    const double omega = pi / 2;
    const Record r = sampled(2000, 0.005, [&](double t) { return 2.0 + std::cos(5 * omega * t); });
    const EnergyAmplitude a = energy_amplitude(r.t, r.x, 0.005, omega);
    ASSERT_EQ(a.revolutions.size(), 3u);
    for (int k = 0; k < 2; ++k) {
        const RevolutionAmplitude& v = a.revolutions[static_cast<std::size_t>(k)];
        EXPECT_EQ(v.revolution.index, k);
        EXPECT_NEAR(v.revolution.coverage, 1.0, 1e-6);
        EXPECT_NEAR(v.max_over_min, 3.0, 1e-9);
        EXPECT_NEAR(v.std_over_mean, std::sqrt(0.5) / 2.0, 1e-6);
    }
    EXPECT_NEAR(a.revolutions[2].revolution.coverage, 0.5, 1e-6);
    EXPECT_NEAR(a.revolutions[2].max_over_min, 3.0, 1e-9);
    // Overall, the plain mean and population spread of all the samples.
    double sum = 0.0, sum2 = 0.0;
    for (double v : r.x) sum += v;
    const double mean = sum / 2000.0;
    for (double v : r.x) sum2 += (v - mean) * (v - mean);
    EXPECT_NEAR(a.mean, mean, 1e-12);
    EXPECT_NEAR(a.std_over_mean, std::sqrt(sum2 / 2000.0) / mean, 1e-12);
}
