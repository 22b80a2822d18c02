// What decides a locating method's locations, as (name, value) pairs for the provenance of an
// output (core/provenance.hpp): the Birmingham method's sample size, overlap and fopt; PEPT-ML's
// resolved options (its sizes as they follow from max_tracers, both passes, the separation).
// Numbers are written so that they read back the same (17 significant digits). And the names
// of PEPT-ML's separations, as the programs take them.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "peptkit/locate/birmingham.hpp"
#include "peptkit/locate/pept_ml.hpp"

namespace peptkit::locate {

using Settings = std::vector<std::pair<std::string, std::string>>;

// {"method", "Birmingham (Parker et al. 1993)"}, sample size, overlap, fopt.
Settings birmingham_settings(const BirminghamOptions& o);
// {"method", "PEPT-ML (Nicusan & Windows-Yule 2020)"}, then the resolved options.
Settings pept_ml_settings(const PeptMlOptions& o);

// "velocity", "segregate", "none", in that order (the first is the default).
const std::vector<std::string>& separation_names();
// The separation of that name; throws ParameterError naming the known ones.
Separation separation_named(const std::string& name);

// The limits the two separations share, given once and set in both.
struct SeparationLimits {
    double cut_distance = 10.0;                                          // mm
    std::size_t min_track = 5;                                           // locations
    double max_time_interval = std::numeric_limits<double>::infinity();  // ms
};
void set_separation_limits(PeptMlOptions& o, const SeparationLimits& limits);

}  // namespace peptkit::locate
