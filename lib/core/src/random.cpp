#include "peptkit/core/random.hpp"

namespace peptkit::core {

namespace {

ZigguratTables make_ziggurat_tables() {
    ZigguratTables z;
    constexpr int c = ZigguratTables::layers;
    constexpr double r = ZigguratTables::tail_start;
    constexpr double v = ZigguratTables::layer_area;
    double f = std::exp(-0.5 * r * r);
    z.x[0] = v / f;  // the bottom layer includes the tail: its width is V / f(R)
    z.x[1] = r;
    z.x[c] = 0.0;
    for (int i = 2; i < c; ++i) {
        z.x[i] = std::sqrt(-2.0 * std::log(v / z.x[i - 1] + f));
        f = std::exp(-0.5 * z.x[i] * z.x[i]);
    }
    for (int i = 0; i < c; ++i) z.r[i] = z.x[i + 1] / z.x[i];
    for (int i = 0; i <= c; ++i) z.f[i] = std::exp(-0.5 * z.x[i] * z.x[i]);
    return z;
}

}  // namespace

const ZigguratTables ziggurat_tables = make_ziggurat_tables();

namespace {

LogTable make_log_table() {
    LogTable t;
    constexpr std::uint64_t offset = 0x3fe6000000000000ULL;
    for (int i = 0; i < LogTable::size; ++i) {
        const std::uint64_t lo = offset + (static_cast<std::uint64_t>(i) << 45);
        const double z0 = std::bit_cast<double>(lo);
        const double z1 = std::bit_cast<double>(lo + (1ULL << 45));
        // The slices [1 - 2^-8, 1) and [1, 1 + 2^-7) take c = 1: ln x = ln(1 + r) exactly.
        const double c = (z1 == 1.0 || z0 == 1.0) ? 1.0 : 0.5 * (z0 + z1);
        t.inv_c[i] = 1.0 / c;
        // ln c for the c that 1 / c was rounded from, so z * inv_c - 1 is r exactly.
        t.log_c[i] = -log_series(t.inv_c[i]);
    }
    return t;
}

}  // namespace

const LogTable log_table = make_log_table();

double Rng::normal_slow(unsigned i, double u, double limit) {
    for (;;) {
        double x = 0.0;
        if (normal_edge(i, u, limit, x)) return x;
        // Rejected: a fresh deviate at full resolution.
        const std::uint64_t bits = (*this)();
        i = static_cast<unsigned>(bits & (ZigguratTables::layers - 1));
        u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
        if (std::abs(u) < ziggurat_tables.r[i]) return u * ziggurat_tables.x[i];
    }
}

bool Rng::normal_edge(unsigned i, double u, double limit, double& x) {
    const ZigguratTables& z = ziggurat_tables;
    if (i == 0) {
        // Tail beyond R (Marsaglia 1964): x = R + e1 / R with 2 e2 > (e1 / R)^2; drawn again
        // beyond the limit (the tail of a truncated normal).
        constexpr double r = ZigguratTables::tail_start;
        double a = 0.0, b = 0.0;
        do {
            a = std::log(uniform_open()) / r;
            b = std::log(uniform_open());
        } while (-2.0 * b < a * a || r - a > limit);
        x = u < 0.0 ? a - r : r - a;
        return true;
    }
    // Wedge of layer i: accept x = u x[i] if a uniform height between f(x[i]) and f(x[i+1])
    // lies under f(x); both divided by f(x).
    x = u * z.x[i];
    return z.f[i] + uniform() * (z.f[i + 1] - z.f[i]) < std::exp(-0.5 * x * x);
}

}  // namespace peptkit::core
