#include "peptkit/sim_analysis/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim_analysis {

namespace {

struct FftwFree {
    void operator()(void* p) const { fftw_free(p); }
};
struct PlanFree {
    void operator()(fftw_plan_s* p) const { fftw_destroy_plan(p); }
};

// x with its mean, or its least-squares line in t, removed.
std::vector<double> detrended(std::span<const double> t, std::span<const double> x, Detrend d) {
    const auto n = static_cast<double>(x.size());
    double mt = 0.0, mx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mt += t[i];
        mx += x[i];
    }
    mt /= n;
    mx /= n;
    double slope = 0.0;
    if (d == Detrend::linear) {
        double stt = 0.0, stx = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            stt += (t[i] - mt) * (t[i] - mt);
            stx += (t[i] - mt) * (x[i] - mx);
        }
        slope = stx / stt;
    }
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] - mx - slope * (t[i] - mt);
    return y;
}

}  // namespace

const char* detrend_name(Detrend d) {
    return d == Detrend::mean ? "mean" : "linear";
}

double even_interval(std::span<const double> t, const std::string& what) {
    if (t.size() < 2) {
        throw core::InputError(what + ": " + core::counted(t.size(), "sample") +
                               ": an evenly sampled record needs at least 2");
    }
    const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw core::InputError(what + ": the times do not increase (from " +
                               core::format_g(t.front() * 1e3) + " to " +
                               core::format_g(t.back() * 1e3) + " ms)");
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double expected = t.front() + static_cast<double>(i) * dt;
        if (!(std::abs(t[i] - expected) <= 1e-6 * dt)) {
            throw core::InputError(
                what + ": sample " + std::to_string(i) +
                " is at t = " + core::format_g(t[i] * 1e3, 10) + " ms, expected " +
                core::format_g(expected * 1e3, 10) +
                " ms: the samples are not evenly spaced (the spectrum needs them "
                "so)");
        }
    }
    return dt;
}

Spectrum power_spectrum(std::span<const double> t, std::span<const double> x,
                        const SpectrumOptions& options, const std::string& what) {
    if (t.size() != x.size()) {
        throw core::InputError(what + ": " + std::to_string(x.size()) + " values but " +
                               std::to_string(t.size()) + " times");
    }
    if (x.size() < min_spectrum_samples) {
        throw core::InputError(what + ": " + core::counted(x.size(), "sample") +
                               "; a spectrum needs at least " +
                               std::to_string(min_spectrum_samples) +
                               " (a longer run, or a shorter output.observable_interval)");
    }
    if (options.padding < 1) {
        throw core::ParameterError("padding " + std::to_string(options.padding) + ": must be >= 1");
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i])) {
            throw core::InputError(what + ": sample " + std::to_string(i) + " is not finite");
        }
    }
    Spectrum s;
    s.samples = x.size();
    s.interval = even_interval(t, what);
    const double fs = 1.0 / s.interval;
    const std::size_t n = x.size();
    s.resolution = fs / static_cast<double>(n);
    std::size_t m = 1;
    while (m < static_cast<std::size_t>(options.padding) * n) m *= 2;
    s.padded = m;
    s.search_floor = options.search_floor > 0.0 ? options.search_floor : 2.0 * s.resolution;
    if (!(s.search_floor < 0.5 * fs)) {
        throw core::ParameterError("the peak's search floor " + core::format_g(s.search_floor) +
                                   " Hz is at or above the Nyquist frequency " +
                                   core::format_g(0.5 * fs) + " Hz of " + what);
    }

    const std::vector<double> y = detrended(t, x, options.detrend);
    std::unique_ptr<double, FftwFree> in(fftw_alloc_real(m));
    std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(m / 2 + 1));
    if (!in || !out) throw std::bad_alloc();
    double s2 = 0.0, energy = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        if (i < n) {
            const double sn =
                std::sin(std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
            const double w = sn * sn;
            in.get()[i] = w * y[i];
            s2 += w * w;
            energy += in.get()[i] * in.get()[i];
        } else {
            in.get()[i] = 0.0;
        }
    }
    s.windowed_variance = energy / s2;
    {
        // Planning is not thread-safe in FFTW: one plan at a time (the analysis is serial).
        std::unique_ptr<fftw_plan_s, PlanFree> plan(fftw_plan_dft_r2c_1d(
            static_cast<int>(m), in.get(), out.get(), FFTW_ESTIMATE | FFTW_PRESERVE_INPUT));
        if (!plan)
            throw std::runtime_error("FFTW could not plan a transform of " + std::to_string(m) +
                                     " points");
        fftw_execute(plan.get());
    }
    const std::size_t half = m / 2;
    s.frequency.resize(half + 1);
    s.power.resize(half + 1);
    for (std::size_t k = 0; k <= half; ++k) {
        const double re = out.get()[k][0], im = out.get()[k][1];
        const double c = (k == 0 || k == half) ? 1.0 : 2.0;
        s.frequency[k] = static_cast<double>(k) * fs / static_cast<double>(m);
        s.power[k] = c * (re * re + im * im) / (fs * s2);
    }

    std::size_t best = half + 1;
    for (std::size_t k = 0; k <= half; ++k) {
        if (s.frequency[k] < s.search_floor) continue;
        if (best > half || s.power[k] > s.power[best]) best = k;
    }
    s.peak_bin = best;
    double delta = 0.0;
    if (best > 0 && best < half) {
        const double a = s.power[best - 1], b = s.power[best], c = s.power[best + 1];
        if (a > 0.0 && b > 0.0 && c > 0.0) {
            const double la = std::log(a), lb = std::log(b), lc = std::log(c);
            const double den = la - 2.0 * lb + lc;
            if (den < 0.0) delta = 0.5 * (la - lc) / den;
        }
    }
    s.dominant = (static_cast<double>(best) + delta) * fs / static_cast<double>(m);
    return s;
}

}  // namespace peptkit::sim_analysis
