// A DEM scenario: the drum, the particles, the contact law, the run and its output, as read from
// a TOML file (docs/scenarios.md lists every key, its unit, default and range). SI units
// throughout, as in the file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/sim/contact_spec.hpp"

namespace peptkit::sim {

// The largest particles.packing: about the densest packing of equal spheres, pi / (3 sqrt 2).
inline constexpr double max_packing = 0.74;

enum class SectionShape { circle, polygon, star, mesh };
enum class RotationMode { gravity, walls };
enum class AxialBoundary { walls, periodic };

// One section of the drum; the members its shape does not use stay 0 or empty (validate()
// refuses others).
struct SectionSpec {
    SectionShape shape = SectionShape::circle;
    int n = 0;                  // polygon, star: vertices (points)
    int m = 0;                  // star: connect every m-th point, 2 <= m < n/2
    double circumradius = 0.0;  // m, centre to vertex (tip)
    double angle = 0.0;         // rad, first vertex from +y, counter-clockwise about +z
    double width = 0.0;         // m, axial length (not for a mesh: it has its own extent)
    std::string file;           // mesh: the STL file; read_scenario stores it resolved against
                                // the scenario's folder, as an absolute path

    bool operator==(const SectionSpec&) const = default;
};

struct DrumSpec {
    double omega = 0.0;     // rad/s, about +z
    double gravity = 9.81;  // m/s^2, along -y at time 0
    RotationMode rotation = RotationMode::gravity;
    AxialBoundary axial = AxialBoundary::walls;
    std::vector<SectionSpec> sections;  // placed one after another along +z from z = 0

    bool operator==(const DrumSpec&) const = default;
};

struct SpeciesSpec {
    std::string name;
    double diameter = 0.0;         // m
    double spread = 0.0;           // relative half-width of a uniform spread of diameters
    double volume_fraction = 1.0;  // share of the solid volume
    int tracers = 0;
    std::optional<std::int64_t> count;  // exact number, instead of fill and volume_fraction

    bool operator==(const SpeciesSpec&) const = default;
};

struct ParticlesSpec {
    double fill = 0.5;
    double packing = 0.6;
    double density = 2500.0;  // kg/m^3
    std::vector<SpeciesSpec> species;

    bool operator==(const ParticlesSpec&) const = default;
};

struct RunSpec {
    double settle = 1.0;    // s
    double duration = 8.0;  // s
    double dt = 0.0;        // s; 0: contact_time / 50 (effective_dt())
    std::uint64_t seed = 1;

    bool operator==(const RunSpec&) const = default;
};

struct OutputSpec {
    double tracer_interval = 1e-3;      // s
    double snapshot_interval = 0.05;    // s, 0: none
    double observable_interval = 5e-3;  // s

    bool operator==(const OutputSpec&) const = default;
};

struct Scenario {
    DrumSpec drum;
    ParticlesSpec particles;
    ContactSpec contact;
    RunSpec run;
    OutputSpec output;
    std::string source_path;  // the file it was read from ("" if built in code)
    std::string source_text;  // its full text, for provenance

    double effective_dt() const { return run.dt > 0.0 ? run.dt : contact.contact_time / 50.0; }

    // Equal scenarios describe the same run: where they were read from (source_path,
    // source_text) is provenance and not compared.
    bool operator==(const Scenario& o) const {
        return drum == o.drum && particles == o.particles && contact == o.contact && run == o.run &&
               output == o.output;
    }
};

// Reads and checks a scenario. Throws InputError for a file that cannot be read or is not TOML
// ("FILE:LINE:COL: ..."), ParameterError naming the file and the key for an unknown key, a wrong
// type or a missing key ("FILE:LINE: KEY: ...") or an impossible value ("FILE: KEY: ...":
// negative diameter, fill above 1, m >= n/2, zero width, a missing STL file, dt above
// contact_time / 10, ...).
Scenario read_scenario(const std::string& path);
// The same from text (path used in messages and to resolve mesh files).
Scenario parse_scenario(const std::string& text, const std::string& path);
// Checks every value (read_scenario calls it); for scenarios built in code.
void validate(const Scenario& s, const std::string& where);
// The scenario as TOML with every default filled in (`sim-tracer run --print`); reading it
// back gives the same scenario.
std::string to_toml(const Scenario& s);

}  // namespace peptkit::sim
