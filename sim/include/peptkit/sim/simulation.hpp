// A scenario made ready to run: its drum built, its bed filled (bed_filling.hpp), the engine
// (dem.hpp) set at the start of settling, t = -settle; time 0 is the end of settling, when the
// drum starts turning and recording starts. Steps are counted from the start of settling:
// step k is at t = (k - settle_steps()) dt. The drum's sections as the outputs name them
// (drum_sections.hpp), the beads of each species, the nominal filling and, once measure_fill()
// has been called at the end of settling, the measured one (bed_fill.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/sim/bed_fill.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum_motion.hpp"
#include "peptkit/sim/drum_sections.hpp"
#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/scenario.hpp"

namespace peptkit::sim {

class Simulation {
  public:
    // Throws ParameterError for a run above the limits of run_size.hpp, unless `force_size`.
    explicit Simulation(const Scenario& scenario, bool force_size = false);
    ~Simulation();

    const Scenario& scenario() const;
    void advance(std::int64_t steps);
    std::int64_t step() const;
    double time() const;
    double dt() const;
    std::int64_t settle_steps() const;
    std::int64_t total_steps() const;  // settling and recording

    const Particles& particles() const;
    const std::vector<std::int64_t>& tracers() const;
    const DrumMotion& motion() const;
    double drum_volume() const;  // m^3
    int section_count() const;
    int section_of(const Vec3& drum_position) const;
    double periodic_length() const;  // m, 0 if not periodic
    // The sections' names, bounds in the drum frame, volumes and side walls; z in the drum
    // frame = z of the simulation + sections().axial_offset.
    const DrumSections& sections() const;
    // Beads of each species; the nominal filling fraction (species_counts.hpp, nominal_fill).
    const std::vector<std::int64_t>& species_counts() const;
    double nominal_fill() const;
    // Measures the bed's filling now (bed_fill.hpp; the run does it at the end of settling,
    // t = 0) and keeps it; measured_fill() is empty before.
    void measure_fill();
    const std::optional<BedFill>& measured_fill() const;
    std::uint64_t neighbour_builds() const;
    // What the checks before the run found worth saying (contact_scales.hpp), and the largest
    // overlaps met so far (dem.hpp).
    const std::vector<std::string>& warnings() const;
    DemStatistics statistics() const;

    // Checkpoints (checkpoint.hpp) reach the engine's whole state through these.
    struct Impl;
    Impl& impl() { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace peptkit::sim
