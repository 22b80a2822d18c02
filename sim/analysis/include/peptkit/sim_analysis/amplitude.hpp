// The relative amplitude of the kinetic energy E(t) (docs/analysis.md): how strongly it
// oscillates, the Letter's "much more consistent in the pentagon, with a smaller variation
// between minimum and maximum" put in numbers.
//
//   per revolution k (t in [k T, (k + 1) T), T = 2 pi / omega; revolutions.hpp):
//       max E / min E, and the standard deviation over the mean, sigma / <E>;
//   over the whole record: sigma / <E>.
// sigma is the population standard deviation, sqrt(<E^2> - <E>^2) (computed about the mean),
// of the samples themselves, not detrended. A revolution the record only partly covers is
// listed with its coverage. Times in s, energies in J.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <span>
#include <vector>

#include "peptkit/sim_analysis/revolutions.hpp"

namespace peptkit::sim_analysis {

struct RevolutionAmplitude {
    Interval revolution;
    double mean = 0.0, min = 0.0, max = 0.0;  // J
    double max_over_min = 0.0;                // inf when min is 0
    double std_over_mean = 0.0;
};

struct EnergyAmplitude {
    double mean = 0.0;  // J
    double std_over_mean = 0.0;
    std::vector<RevolutionAmplitude> revolutions;
};

// Of E at the times t (s, evenly spaced by `interval`), for a drum turning at omega (rad/s,
// > 0) from t = 0.
EnergyAmplitude energy_amplitude(std::span<const double> t, std::span<const double> e,
                                 double interval, double omega);

}  // namespace peptkit::sim_analysis
