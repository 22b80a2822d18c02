// Seeded random streams, shared by every simulation of peptkit (the scanner model, the DEM).
//
// Every term of a simulation draws from its own stream, derived from the user's seed, the term
// and a piece of the work (a time chunk, a particle block): Rng(seed, term, chunk), the term
// an enum of the simulation's own (forward/streams.hpp for the scanner model). Pieces are
// simulated independently, in any order and on any thread, so a simulation depends on its seed
// alone and never on the thread count; and the terms do not share numbers, so changing one
// term's parameters does not reshuffle the draws of the others.
//
// Engine: xoshiro256++ (D. Blackman & S. Vigna, "Scrambled linear pseudorandom number
// generators", ACM Trans. Math. Softw. 47 (2021) 36), its state filled by splitmix64 (G. Steele,
// D. Lea & C. Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014) as its
// authors recommend. It satisfies std::uniform_random_bit_generator.
//
// Deviates (written out here rather than taken from <random>, so streams are identical with
// every standard library, and fast: no state besides the engine):
//   uniform()      U[0, 1) from the top 53 bits;  uniform_open() U(0, 1]
//   exponential()  -ln U, U in (0, 1]: mean 1 (ln by fast_log below)
//   uniform2()     two U(0, 1) of 32 bits from one draw
//   normal()       N(0, 1) by the ziggurat method with 256 layers (G. Marsaglia & W. W. Tsang,
//                  "The ziggurat method for generating random variables", J. Stat. Softw. 5
//                  (2000) 8), in J. A. Doornik's ZIGNOR form ("An improved ziggurat method to
//                  generate normal random samples", 2005): the layer index and the uniform come
//                  from disjoint bits (two deviates per 64-bit draw, 32 bits each); tail by
//                  Marsaglia's method (1964).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace peptkit::core {

// ln(x) for a finite normal x > 0, to within 2e-16 relative: x = m 2^e with m in
// [sqrt(1/2), sqrt(2)), ln x = e ln 2 + 2 atanh(s), s = (m - 1) / (m + 1) (|s| <= 0.172), by
// the series 2 (s + s^3/3 + ... + s^17/17). It builds the table of fast_log below.
inline double log_series(double x) {
    // Without a branch: counting exponents from the bits of sqrt(1/2) puts the mantissa in
    // [sqrt(1/2), sqrt(2)) directly.
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const std::int64_t e = static_cast<std::int64_t>(bits - 0x3fe6a09e667f3bcdULL) >> 52;
    const double m = std::bit_cast<double>(bits - (static_cast<std::uint64_t>(e) << 52));
    const double s = (m - 1.0) / (m + 1.0);
    const double s2 = s * s;
    // 1 + s2/3 + s2^2/5 + ... + s2^8/17, by Estrin's scheme (short dependency chains).
    const double s4 = s2 * s2, s8 = s4 * s4;
    const double p01 = 1.0 + s2 * (1.0 / 3.0), p23 = 1.0 / 5.0 + s2 * (1.0 / 7.0);
    const double p45 = 1.0 / 9.0 + s2 * (1.0 / 11.0), p67 = 1.0 / 13.0 + s2 * (1.0 / 15.0);
    const double p = (p01 + s4 * p23) + s8 * ((p45 + s4 * p67) + s8 * (1.0 / 17.0));
    return static_cast<double>(e) * 0.6931471805599453 + 2.0 * s * p;
}

// The table of fast_log: for each of 128 slices of mantissas, 1 / c and ln c of a point c in
// it (c = 1 for the two slices beside 1, so that ln x keeps its relative accuracy there).
struct LogTable {
    static constexpr int size = 128;
    std::array<double, size> inv_c{}, log_c{};
};
extern const LogTable log_table;

// ln(x) for a finite normal x > 0, to within 5e-16 absolute (1e-15 relative near 1), with
// no division and no branch: x = z 2^e with z in [0.6875, 1.375) (the offset-exponent split
// of the musl C library's log), z in one of 128 slices by its top mantissa bits, and
// ln x = e ln 2 + ln c + ln(1 + r), r = z / c - 1 (|r| < 2^-7), by the series to r^8.
// Faster than the C library's and the same on every platform, which keeps the streams'
// results identical everywhere.
inline double fast_log(double x) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t tmp = bits - 0x3fe6000000000000ULL;
    const std::int64_t e = static_cast<std::int64_t>(tmp) >> 52;
    const std::size_t i = (tmp >> 45) & (LogTable::size - 1);
    const double z = std::bit_cast<double>(bits - (tmp & (0xfffULL << 52)));
    const double r = z * log_table.inv_c[i] - 1.0;
    // ln(1 + r) = r + r^2 (-1/2 + r/3 - r^2/4 + r^3/5 - r^4/6 + r^5/7 - r^6/8), Estrin's scheme.
    const double r2 = r * r, r4 = r2 * r2;
    const double q01 = -0.5 + r * (1.0 / 3.0), q23 = -0.25 + r * 0.2;
    const double q45 = -1.0 / 6.0 + r * (1.0 / 7.0);
    const double q = (q01 + r2 * q23) + r4 * (q45 - r2 * 0.125);
    return (static_cast<double>(e) * 0.6931471805599453 + log_table.log_c[i]) + (r + r2 * q);
}

// One step of splitmix64: advances `state` and returns a well-mixed 64-bit value.
inline std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// The ziggurat's layer edges x[0..256], the density there, and ratios r[i] = x[i+1] / x[i]
// (Doornik 2005; R and V for 256 layers from Marsaglia & Tsang 2000).
struct ZigguratTables {
    static constexpr int layers = 256;
    static constexpr double tail_start = 3.6541528853610088;  // R: start of the tail
    static constexpr double layer_area = 4.92867323399e-3;    // V: area of every layer
    std::array<double, layers + 1> x{};
    std::array<double, layers + 1> f{};  // exp(-x^2 / 2) at the edges
    std::array<double, layers> r{};
};
extern const ZigguratTables ziggurat_tables;

class Rng {
  public:
    using result_type = std::uint64_t;

    explicit Rng(std::uint64_t seed = 0) { reseed(seed); }
    // The stream of one term (any enum, or its number) in one chunk of a simulation with this
    // seed.
    template <class Term>
    requires std::is_enum_v<Term> Rng(std::uint64_t seed, Term term, std::uint64_t chunk)
        : Rng(seed, static_cast<std::uint64_t>(term), chunk) {}
    Rng(std::uint64_t seed, std::uint64_t term, std::uint64_t chunk) {
        std::uint64_t h = seed;
        std::uint64_t k = splitmix64(h);
        k ^= term * 0xd1b54a32d192ed03ULL;
        std::uint64_t k2 = splitmix64(k);
        k2 ^= chunk * 0xaef17502108ef2d9ULL;
        reseed(splitmix64(k2));
    }

    // From a raw state (not all zero), for checks against the reference implementation.
    explicit Rng(const std::array<std::uint64_t, 4>& state) : s_(state) {}

    void reseed(std::uint64_t seed) {
        for (auto& w : s_) w = splitmix64(seed);
    }

    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return ~result_type{0}; }

    // xoshiro256++
    result_type operator()() {
        const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }
    double uniform_open() { return static_cast<double>(((*this)() >> 11) + 1) * 0x1.0p-53; }
    double exponential() { return -fast_log(uniform_open()); }

    // Two uniforms on (0, 1) from the halves of one draw (32 bits each), for draws that need
    // no more resolution (cell choices, thinning, points in a cell).
    void uniform2(double& a, double& b) {
        const std::uint64_t bits = (*this)();
        a = (static_cast<double>(static_cast<std::uint32_t>(bits)) + 0.5) * 0x1.0p-32;
        b = (static_cast<double>(bits >> 32) + 0.5) * 0x1.0p-32;
    }

    // N(0, 1): two deviates per 64-bit draw, each from 32 bits (8 for the layer, 24 for the
    // abscissa, centred: a resolution of 1e-7 standard deviations); the rare wedge and tail
    // cases draw more.
    double normal() {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        double first = 0.0;
        normal_pair(first, spare_);
        has_spare_ = true;
        return first;
    }

    // Two N(0, 1) deviates from one draw, past the spare of normal() (for filling buffers).
    void normal_pair(double& a, double& b) { truncated_normal_pair(HUGE_VAL, a, b); }
    // Two deviates of N(0, 1) truncated to |x| <= limit (limit >= the ziggurat's tail start
    // 3.44, so only the tail is affected: it is redrawn beyond the limit).
    void truncated_normal_pair(double limit, double& a, double& b) {
        const std::uint64_t bits = (*this)();
        a = normal_from(static_cast<std::uint32_t>(bits), limit);
        b = normal_from(static_cast<std::uint32_t>(bits >> 32), limit);
    }

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    double normal_from(std::uint32_t h, double limit) {
        const ZigguratTables& z = ziggurat_tables;
        const unsigned i = h & (ZigguratTables::layers - 1);
        const double u = (static_cast<double>(h >> 8) + 0.5) * 0x1.0p-23 - 1.0;
        if (std::abs(u) < z.r[i]) return u * z.x[i];
        return normal_slow(i, u, limit);
    }
    // The rare cases of the ziggurat (a wedge or the tail, the tail cut at `limit`), drawing
    // again when rejected.
    double normal_slow(unsigned i, double u, double limit);
    // One case of a wedge or the tail; false means "draw again".
    bool normal_edge(unsigned i, double u, double limit, double& x);

    std::array<std::uint64_t, 4> s_{};
    double spare_ = 0.0;
    bool has_spare_ = false;
};

}  // namespace peptkit::core
