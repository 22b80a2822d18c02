// The random streams of the scanner model: engine, deviates, stream derivation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "peptkit/core/random.hpp"
#include "streams.hpp"
#include "truncated_normal.hpp"

namespace {

using peptkit::core::fast_log;
using peptkit::core::Rng;
using peptkit::forward::Stream;

TEST(ForwardRandom, SameSeedSameStreamOtherwiseDifferent) {
    Rng a(42, Stream::blur, 7), b(42, Stream::blur, 7);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(a(), b());
    Rng c(42, Stream::blur, 8), d(42, Stream::depth, 7), e(43, Stream::blur, 7);
    Rng ref(42, Stream::blur, 7);
    int same_c = 0, same_d = 0, same_e = 0;
    for (int i = 0; i < 1000; ++i) {
        const auto r = ref();
        same_c += c() == r;
        same_d += d() == r;
        same_e += e() == r;
    }
    EXPECT_EQ(same_c, 0);
    EXPECT_EQ(same_d, 0);
    EXPECT_EQ(same_e, 0);
}

TEST(ForwardRandom, XoshiroMatchesTheReferenceRecurrence) {
    // xoshiro256++ as in the authors' reference C code (prng.di.unimi.it), from {1, 2, 3, 4}.
    std::uint64_t s[4] = {1, 2, 3, 4};
    auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
    auto reference = [&]() {
        const std::uint64_t result = rotl(s[0] + s[3], 23) + s[0];
        const std::uint64_t t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = rotl(s[3], 45);
        return result;
    };
    Rng r(std::array<std::uint64_t, 4>{1, 2, 3, 4});
    EXPECT_EQ(r(), 41943041ULL);  // rotl(1 + 4, 23) + 1
    reference();
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(r(), reference()) << i;
}

TEST(ForwardRandom, UniformMomentsAndRange) {
    Rng r(1);
    const int n = 1'000'000;
    double s = 0, s2 = 0, lo = 1, hi = 0;
    for (int i = 0; i < n; ++i) {
        const double u = r.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        s += u;
        s2 += u * u;
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        const double v = r.uniform_open();
        ASSERT_GT(v, 0.0);
        ASSERT_LE(v, 1.0);
    }
    EXPECT_NEAR(s / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(s2 / n - (s / n) * (s / n), 1.0 / 12, 1e-3);
}

TEST(ForwardRandom, NormalMomentsAndTails) {
    Rng r(2);
    const int n = 2'000'000;
    double s = 0, s2 = 0, s3 = 0, s4 = 0;
    int beyond1 = 0, beyond3 = 0, beyond_tail = 0;
    for (int i = 0; i < n; ++i) {
        const double x = r.normal();
        s += x;
        s2 += x * x;
        s3 += x * x * x;
        s4 += x * x * x * x;
        beyond1 += std::abs(x) > 1.0;
        beyond3 += std::abs(x) > 3.0;
        beyond_tail += std::abs(x) > 3.442619855899;  // the ziggurat's tail region
    }
    EXPECT_NEAR(s / n, 0.0, 5 / std::sqrt(n));
    EXPECT_NEAR(s2 / n, 1.0, 5 * std::sqrt(2.0 / n));
    EXPECT_NEAR(s3 / n, 0.0, 5 * std::sqrt(15.0 / n));
    EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0 / n));
    auto expect_fraction = [&](int count, double p) {
        EXPECT_NEAR(static_cast<double>(count) / n, p, 5 * std::sqrt(p * (1 - p) / n)) << p;
    };
    expect_fraction(beyond1, std::erfc(1.0 / std::sqrt(2.0)));
    expect_fraction(beyond3, std::erfc(3.0 / std::sqrt(2.0)));
    expect_fraction(beyond_tail, std::erfc(3.442619855899 / std::sqrt(2.0)));
}

TEST(ForwardRandom, NormalHistogramMatchesTheDensity) {
    // Chi-square against the normal distribution in 40 bins over [-4, 4].
    Rng r(3);
    const int n = 1'000'000, bins = 40;
    std::vector<int> h(bins, 0);
    for (int i = 0; i < n; ++i) {
        const double x = r.normal();
        const int b = static_cast<int>(std::floor((x + 4.0) / 8.0 * bins));
        if (b >= 0 && b < bins) ++h[b];
    }
    double chi2 = 0;
    for (int b = 0; b < bins; ++b) {
        const double a = -4.0 + 8.0 * b / bins, c = a + 8.0 / bins;
        const double p = 0.5 * (std::erfc(-c / std::sqrt(2.0)) - std::erfc(-a / std::sqrt(2.0)));
        const double e = n * p;
        chi2 += (h[b] - e) * (h[b] - e) / e;
    }
    // 39 degrees of freedom: the 99.9 % point is 72.1.
    EXPECT_LT(chi2, 72.1);
}

TEST(ForwardRandom, ExponentialMean) {
    Rng r(4);
    const int n = 1'000'000;
    double s = 0;
    int beyond2 = 0;
    for (int i = 0; i < n; ++i) {
        const double x = r.exponential();
        ASSERT_GE(x, 0.0);
        s += x;
        beyond2 += x > 2.0;
    }
    EXPECT_NEAR(s / n, 1.0, 5 / std::sqrt(n));
    const double p = std::exp(-2.0);
    EXPECT_NEAR(static_cast<double>(beyond2) / n, p, 5 * std::sqrt(p * (1 - p) / n));
}

TEST(ForwardRandom, FastLogAgreesWithTheLibrary) {
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> e(-300.0, 300.0);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x = std::pow(10.0, e(g) / 10.0);
        const double ref = std::log(x);
        const double err = std::abs(fast_log(x) - ref) / std::max(1.0, std::abs(ref));
        worst = std::max(worst, err);
    }
    EXPECT_LT(worst, 1e-15);
    EXPECT_EQ(fast_log(1.0), 0.0);
    EXPECT_NEAR(fast_log(0x1.0p-53), -53 * std::log(2.0), 1e-13);
    EXPECT_NEAR(fast_log(std::nextafter(1.0, 0.0)), std::log(std::nextafter(1.0, 0.0)), 1e-18);
}

}  // namespace

namespace {

// Every one of fast_log's 128 table slices, at their ends and inside, over many binades; and
// relative accuracy next to 1, where the result is small.
TEST(ForwardRandom, FastLogIsAccurateInEverySliceAndNextToOne) {
    double worst = 0.0;
    for (int binade = -60; binade <= 60; binade += 3) {
        for (int i = 0; i <= 128 * 8; ++i) {
            const double x = std::ldexp(0.6875 * (1.0 + i / 1024.0), binade);
            for (double y : {std::nextafter(x, 0.0), x, std::nextafter(x, 2.0 * x)}) {
                const double ref = std::log(y);
                worst = std::max(worst, std::abs(fast_log(y) - ref) / std::max(1.0, std::abs(ref)));
            }
        }
    }
    EXPECT_LT(worst, 6e-16);  // a few units in the last place
    double worst_rel = 0.0;
    for (int k = 1; k <= 4096; ++k) {
        for (double y :
             {1.0 + k * 0x1.0p-52, 1.0 - k * 0x1.0p-53, 1.0 + k * 0x1.0p-20, 1.0 - k * 0x1.0p-21}) {
            const double ref = std::log(y);
            worst_rel = std::max(worst_rel, std::abs(fast_log(y) - ref) / std::abs(ref));
        }
    }
    EXPECT_LT(worst_rel, 1e-15);
    EXPECT_EQ(fast_log(0.5), -std::log(2.0));
}

}  // namespace

namespace {

// The truncated pairs only redraw the ziggurat's tail: no deviate beyond the limit, and the
// share inside (3, 4] is that of a normal truncated at 4, P(3 < |x| <= 4) / P(|x| <= 4).
TEST(ForwardRandom, TruncatedNormalPairsStayWithinTheLimit) {
    Rng rng(77);
    const int n = 2'000'000;
    int beyond = 0, band = 0;
    double sum2 = 0.0;
    for (int i = 0; i < n / 2; ++i) {
        double a = 0.0, b = 0.0;
        rng.truncated_normal_pair(4.0, a, b);
        for (double x : {a, b}) {
            beyond += std::abs(x) > 4.0;
            band += std::abs(x) > 3.0;
            sum2 += x * x;
        }
    }
    EXPECT_EQ(beyond, 0);
    const double p4 = std::erf(4.0 / std::sqrt(2.0)), p3 = std::erf(3.0 / std::sqrt(2.0));
    const double p = (p4 - p3) / p4;
    EXPECT_NEAR(static_cast<double>(band) / n, p, 5 * std::sqrt(p * (1 - p) / n));
    EXPECT_NEAR(sum2 / n, 1.0, 0.005);
}

}  // namespace

namespace {

// The tail of the blur windows: N(0, 1) restricted to [3, 6], against its closed-form share
// beyond 3.5 and mean; and the window's sides (a window from 0 is the half-normal).
TEST(ForwardRandom, NormalTailAndWindowedDeviates) {
    using peptkit::forward::DeviateWindow;
    using peptkit::forward::normal_tail;
    using peptkit::forward::windowed_deviate;
    Rng rng(91);
    const int n = 400'000;
    auto Q = [](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); };
    auto phi = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI); };
    int above = 0, outside = 0;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = normal_tail(rng, 3.0, 6.0);
        outside += x < 3.0 || x > 6.0;
        above += x > 3.5;
        sum += x;
    }
    EXPECT_EQ(outside, 0);
    const double mass = Q(3.0) - Q(6.0);
    const double p = (Q(3.5) - Q(6.0)) / mass;
    EXPECT_NEAR(static_cast<double>(above) / n, p, 5 * std::sqrt(p * (1 - p) / n));
    EXPECT_NEAR(sum / n, (phi(3.0) - phi(6.0)) / mass, 0.002);
    EXPECT_EQ(windowed_deviate(-1.25, DeviateWindow{}, rng), -1.25);
    EXPECT_EQ(windowed_deviate(-1.25, DeviateWindow{0.0, HUGE_VAL}, rng), 1.25);
    EXPECT_EQ(windowed_deviate(1.25, DeviateWindow{-HUGE_VAL, 0.0}, rng), -1.25);
    for (int i = 0; i < 1000; ++i) {
        const double x = windowed_deviate(0.3, DeviateWindow{-HUGE_VAL, -3.0}, rng);
        ASSERT_TRUE(x <= -3.0 && x >= -6.0) << x;
    }
}

}  // namespace

namespace {

// The ziggurat's layers all have the area V (a rectangle x[i] wide between the density's
// heights at x[i] and x[i+1]), the top one closing at the density's peak, and the base layer
// (rectangle plus tail) has it too: the tables are those of the normal density.
TEST(ForwardRandom, ZigguratLayersHaveEqualAreas) {
    using peptkit::core::ziggurat_tables;
    using peptkit::core::ZigguratTables;
    const auto& z = ziggurat_tables;
    constexpr double V = ZigguratTables::layer_area, R = ZigguratTables::tail_start;
    for (int i = 1; i < ZigguratTables::layers; ++i) {
        ASSERT_NEAR(z.x[i] * (z.f[i + 1] - z.f[i]), V, 1e-9 * V) << i;
    }
    EXPECT_NEAR(z.f[ZigguratTables::layers], 1.0, 1e-15);
    const double tail = std::sqrt(M_PI / 2.0) * std::erfc(R / std::sqrt(2.0));
    EXPECT_NEAR(R * std::exp(-0.5 * R * R) + tail, V, 1e-9 * V);
}

}  // namespace
