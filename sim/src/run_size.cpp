// The size of a run before it starts (run_size.hpp).
#include "peptkit/sim/run_size.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <variant>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim/drum.hpp"
#include "peptkit/sim/species_counts.hpp"

namespace peptkit::sim {

namespace {

constexpr double base_bytes = 32e6;
constexpr double bytes_per_bead = 1000.0;
constexpr double bytes_per_site = 32.0;  // a site (24 B) and its place in the shuffle (8 B)

std::string where_of(const Scenario& s) {
    return s.source_path.empty() ? "scenario" : s.source_path;
}

// What gives the beads: the species with a count, else the drum's largest section and the fill.
std::string origin_of(const Scenario& s, const std::vector<std::int64_t>& counts) {
    std::string counted;
    for (std::size_t i = 0; i < s.particles.species.size() && i < counts.size(); ++i) {
        if (s.particles.species[i].count) {
            counted += (counted.empty() ? "" : ", ") + std::string("particles.species[") +
                       std::to_string(i) + "].count = " + std::to_string(counts[i]);
        }
    }
    std::string drum;
    const auto& sections = s.drum.sections;
    if (!sections.empty() && sections[0].shape == SectionShape::mesh) {
        drum = "drum.section[0].file's mesh";
    } else if (!sections.empty()) {
        std::size_t big = 0;
        for (std::size_t i = 1; i < sections.size(); ++i) {
            const auto size = [&](std::size_t k) {
                return sections[k].circumradius * sections[k].circumradius * sections[k].width;
            };
            if (size(i) > size(big)) big = i;
        }
        drum = "drum.section[" + std::to_string(big) +
               "]: circumradius = " + core::format_g(sections[big].circumradius) +
               " m, width = " + core::format_g(sections[big].width) + " m";
    }
    std::string fill = "particles.fill = " + core::format_g(s.particles.fill);
    return counted.empty() ? drum + "; " + fill : counted + " (" + drum + ")";
}

}  // namespace

RunSize run_size(const Scenario& s, double drum_volume, const Vec3& bounds_min,
                 const Vec3& bounds_max, double period) {
    const std::vector<std::int64_t> counts = species_counts(s, drum_volume);
    RunSize r;
    r.drum_volume = drum_volume;
    // Summed in double: counts of a crafted scenario may overflow int64.
    const double beads = std::accumulate(counts.begin(), counts.end(), 0.0,
                                         [](double a, std::int64_t n) { return a + double(n); });
    r.beads =
        beads >= 9e18 ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(beads);
    double d_max = 0.0;
    for (const SpeciesSpec& sp : s.particles.species) {
        d_max = std::max(d_max, sp.diameter * (1.0 + sp.spread));
    }
    const double spacing = 1.02 * d_max;
    double sites = 1.0;
    for (int a = 0; a < 3; ++a) {
        const double extent = a == 2 && period > 0.0 ? period : bounds_max[a] - bounds_min[a];
        sites *= spacing > 0.0 ? std::floor(std::max(0.0, extent) / spacing) : 0.0;
    }
    r.lattice_sites = std::max(sites, 2.0 * beads);
    r.memory_bytes = base_bytes + bytes_per_bead * beads + bytes_per_site * r.lattice_sites;
    r.origin = origin_of(s, counts);
    return r;
}

RunSize run_size(const Scenario& s) {
    double max_radius = 0.0;
    for (const SpeciesSpec& sp : s.particles.species) {
        max_radius = std::max(max_radius, 0.5 * sp.diameter * (1.0 + sp.spread));
    }
    const Drum drum = make_drum(s.drum, max_radius, where_of(s));
    return std::visit(
        [&](const auto& w) {
            return run_size(s, w.volume(), w.bounds_min(), w.bounds_max(), w.periodic_length());
        },
        drum);
}

std::string describe_run_size(const RunSize& size, const core::MemoryBudget& budget) {
    return std::to_string(size.beads) + " beads, about " + core::format_bytes(size.memory_bytes) +
           " of memory (limits: " + std::to_string(max_beads) + " beads and the " +
           core::format_bytes(budget.bytes) + " of " + budget.source + "; --force lifts them)";
}

void check_run_size(const Scenario& s, const RunSize& size, bool force,
                    const core::MemoryBudget& budget) {
    const std::string head = where_of(s) + ": " + size.origin + " give " +
                             std::to_string(size.beads) + " beads in a drum of " +
                             core::format_g(size.drum_volume, 3) + " m^3, about " +
                             core::format_bytes(size.memory_bytes) + " of memory";
    if (size.beads > hard_max_beads) {
        throw core::ParameterError(
            head + ", more than the " + std::to_string(hard_max_beads) +
            " beads the neighbour list's 32-bit entries can hold (lengths in "
            "millimetres where the scenario wants metres?)");
    }
    if (force) return;
    const std::string short_of = core::memory_shortfall(size.memory_bytes, budget);
    if (size.beads <= max_beads && short_of.empty()) return;
    std::string why;
    if (size.beads > max_beads) {
        why = "more than the limit of " + std::to_string(max_beads) + " beads";
    }
    if (!short_of.empty()) {
        why += (why.empty() ? "" : ", and ") + std::string("the memory is ") + short_of;
    }
    throw core::ParameterError(
        head + ": " + why +
        " (lengths in millimetres where the scenario wants metres? Give --force "
        "to run it anyway: it needs about " +
        core::format_bytes(size.memory_bytes) + ")");
}

}  // namespace peptkit::sim
