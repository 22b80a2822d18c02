#include "peptkit/sim_analysis/section_table.hpp"

#include <cmath>
#include <limits>

#include "peptkit/core/error.hpp"

namespace peptkit::sim_analysis {

std::size_t SectionTable::section_of(double z) const {
    if (bounds.empty()) return 0;
    if (periodic) {
        const double lo = bounds.front()[0], length = bounds.back()[1] - lo;
        if (length > 0.0 && std::isfinite(length)) {
            double w = z - lo - length * std::floor((z - lo) / length);
            if (!(w < length)) w = 0.0;
            z = lo + w;
        }
    }
    std::size_t j = 0;
    while (j + 1 < bounds.size() && z >= bounds[j + 1][0]) ++j;
    return j;
}

std::size_t SectionTable::index_of(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (names[k] == name) return k;
    }
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw core::ParameterError("section '" + name +
                               "': no such section (the drum's sections: " + known + ")");
}

SectionTable sections_of_scenario(const sim::Scenario& s) {
    SectionTable t;
    t.periodic = s.drum.axial == sim::AxialBoundary::periodic;
    t.source = "the scenario's [[drum.section]] widths, from z = 0";
    double z = 0.0;
    for (std::size_t k = 0; k < s.drum.sections.size(); ++k) {
        const sim::SectionSpec& sec = s.drum.sections[k];
        t.names.push_back("section" + std::to_string(k));
        if (sec.shape == sim::SectionShape::mesh) {
            const double inf = std::numeric_limits<double>::infinity();
            t.bounds.push_back({-inf, inf});
            t.periodic = false;
            t.source = "a mesh drum: one section over every z";
            continue;
        }
        const double w = sec.width * 1e3;
        t.bounds.push_back({z, z + w});
        z += w;
    }
    return t;
}

}  // namespace peptkit::sim_analysis
