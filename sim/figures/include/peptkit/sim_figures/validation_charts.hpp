// The figures of the DEM's validation study (validation.hpp): each case's simulated points over
// its closed form, as the line charts of the fields layer (plot.hpp). Above both the DEM and
// the fields layer, so that neither depends on the other.
#pragma once

#include <string>
#include <vector>

#include "peptkit/plot/chart.hpp"
#include "peptkit/sim/validation.hpp"

namespace peptkit::sim_figures {

// A figure with the file name it is written under (dem-bounce-overlap.png, ...).
struct NamedChart {
    std::string file;
    plot::Chart chart;
};

// The seven figures of docs/dem.md, "Validation".
std::vector<NamedChart> validation_charts(const sim::DemValidation& v);

}  // namespace peptkit::sim_figures
