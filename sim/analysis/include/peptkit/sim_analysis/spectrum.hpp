// The power spectrum of an evenly sampled record x_0 .. x_{N-1} (interval dt, s), as the
// analysis takes it of the kinetic energy E(t) (docs/analysis.md, "The spectrum"):
//
//   1. detrend: the mean removed, or the least-squares line a + b t (the default, which also
//      takes out a slow drift of the bed's state);
//   2. window: the DFT-even Hann window w_n = sin^2(pi n / N) (Harris 1978), which keeps the
//      leakage of a peak to its main lobe, |f - f_peak| < 2 / T (T = N dt, the record's length);
//   3. zero-padding to M, the first power of two >= padding x N (8 by default): finer bins,
//      fs / M, on the same spectrum (the resolution stays 1 / T);
//   4. the DFT X_k = sum_n w_n y_n exp(-2 pi i k n / M) (FFTW's r2c, FFTW_ESTIMATE: the same
//      plan, so the same bits, on every run) and the one-sided power spectral density
//        P_k = c_k |X_k|^2 / (fs S2),  S2 = sum_n w_n^2,  c_k = 1 at k = 0 and M/2, else 2,
//      at f_k = k fs / M, k = 0 .. M/2, in (unit of x)^2 / Hz. With this scaling
//      sum_k P_k fs / M = sum_n (w_n y_n)^2 / S2 (Parseval), and a sine of amplitude a well inside
//      the band gives a peak of area a^2 / 2 (Heinzel, Ruediger & Schilling 2002, "Spectrum and
//      spectral density estimation by the DFT", sections 9 and 10).
//
// The dominant frequency: the largest P_k at f_k >= the search floor (by default 2 / T, the
// Hann main lobe's half width about f = 0, so that what is left of the trend is not taken for a
// peak), refined by a parabola through ln P at that bin and its two neighbours,
//   delta = (ln P_{k-1} - ln P_{k+1}) / (2 (ln P_{k-1} - 2 ln P_k + ln P_{k+1})),
//   f = (k + delta) fs / M
// (exact for a Gaussian peak; the Hann lobe sampled finely is close to one: for a pure tone of
// 7 to 50 cycles in the record the error measured is below 3e-4 / T padded 8 times, below
// 1.4e-2 / T unpadded). Two peaks closer than about 2 / T are not told apart.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace peptkit::sim_analysis {

enum class Detrend { mean, linear };
const char* detrend_name(Detrend d);

struct SpectrumOptions {
    Detrend detrend = Detrend::linear;
    int padding = 8;            // M >= padding x N (>= 1)
    double search_floor = 0.0;  // Hz: the dominant peak is looked for at f >= this; 0: 2 / T
};

// The fewest samples a spectrum is taken of.
inline constexpr std::size_t min_spectrum_samples = 16;

struct Spectrum {
    std::vector<double> frequency;   // Hz, f_k = k fs / M, k = 0 .. M/2
    std::vector<double> power;       // (unit of x)^2 / Hz
    std::size_t samples = 0;         // N
    std::size_t padded = 0;          // M
    double interval = 0.0;           // s, dt
    double resolution = 0.0;         // Hz, 1 / T = 1 / (N dt)
    double search_floor = 0.0;       // Hz, as used
    std::size_t peak_bin = 0;        // k of the largest P_k at f_k >= search_floor
    double dominant = 0.0;           // Hz, interpolated
    double windowed_variance = 0.0;  // sum_n (w_n y_n)^2 / S2 (= sum_k P_k fs / M)
};

// The spectrum of x at the times t (s, evenly spaced). `what` names the record in messages
// ("SIM.h5: /observables/kinetic_energy_translational"). Throws InputError for fewer than
// min_spectrum_samples samples, times not evenly spaced (to 1e-6 of dt) or not increasing, or
// a non-finite value; ParameterError for padding < 1 or a search floor at or above the Nyquist
// frequency.
Spectrum power_spectrum(std::span<const double> t, std::span<const double> x,
                        const SpectrumOptions& options, const std::string& what);

// The sample interval of evenly spaced times (s); throws InputError (naming `what`) as above.
double even_interval(std::span<const double> t, const std::string& what);

}  // namespace peptkit::sim_analysis
