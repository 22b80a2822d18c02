// The axial sections of a drum as the analysis knows them: a name and the bounds z_min, z_max
// (mm, drum frame; the drum's axis is z, so a rotation about it leaves z as it is) of each, in
// order along +z, and whether the drum is periodic along z.
//
// A particle is in the section that holds its z, found as the simulation finds it
// (section_drum.hpp, observables.hpp): z wrapped into [z_min of the first, z_max of the last)
// when the drum is periodic; then the last section j with z >= z_min(j), the first section for
// a z below every section's (a z above the last's stays in the last). So the counts from the
// snapshots equal /observables/section_count when the bounds are the simulation's.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "peptkit/sim/scenario.hpp"

namespace peptkit::sim_analysis {

struct SectionTable {
    std::vector<std::string> names;
    std::vector<std::array<double, 2>> bounds;  // mm, (z_min, z_max), increasing
    bool periodic = false;
    std::string source;  // where they came from, for the output's notes

    std::size_t size() const { return names.size(); }
    // The index of the section holding z (mm).
    std::size_t section_of(double z) const;
    // The index of the section called `name`; throws ParameterError listing the names if none.
    std::size_t index_of(const std::string& name) const;
};

// The sections of a scenario's drum: placed one after another along +z from z = 0 with their
// widths (drum_spec.hpp), named "section0", "section1", ...; a mesh drum is one section over
// every z.
SectionTable sections_of_scenario(const sim::Scenario& s);

}  // namespace peptkit::sim_analysis
