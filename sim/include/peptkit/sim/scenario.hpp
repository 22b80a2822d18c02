// A DEM scenario: the drum, the particles, the contact law, the run and its output, as read from
// a TOML file (https://toml.io; docs/scenarios.md lists every key, its unit, default and range,
// in tables generated from the reader's own, scenario_reference.hpp). SI units throughout, as
// in the file. Each part is plain data of its own header: drum_spec.hpp, particles_spec.hpp,
// contact_spec.hpp, run_spec.hpp, output_spec.hpp.
//
// The time step: run.dt, or with the linear model and run.dt = 0, t_c / 50 for the shortest
// contact time t_c of any pair of species or of a species and the walls (resolve_pair() of
// contact_spec.hpp). validate() refuses a linear dt above that t_c / 10, and a Hertz scenario
// without a dt (its contact time depends on the impact speed).
#pragma once

#include <string>
#include <vector>

#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/output_spec.hpp"
#include "peptkit/sim/particles_spec.hpp"
#include "peptkit/sim/run_spec.hpp"

namespace peptkit::sim {

struct Scenario {
    DrumSpec drum;
    ParticlesSpec particles;
    ContactSpec contact;
    RunSpec run;
    OutputSpec output;
    std::string source_path;  // the file it was read from ("" if built in code)
    std::string source_text;  // its full text, for provenance

    // s: run.dt if > 0; else for the linear model the shortest contact time of any pair / 50
    // (contact.contact_time / 50 without species); else (Hertz, refused by validate()) 0.
    double effective_dt() const;

    // Equal scenarios describe the same run: where they were read from (source_path,
    // source_text) is provenance and not compared.
    bool operator==(const Scenario& o) const {
        return drum == o.drum && particles == o.particles && contact == o.contact && run == o.run &&
               output == o.output;
    }
};

// Reads and checks a scenario. Throws InputError for a file that cannot be read or is not TOML
// ("FILE:LINE:COL: ..."), ParameterError naming the file and the key for an unknown key, a key
// its section's shape or the contact model does not use, a wrong type or a missing key
// ("FILE:LINE: KEY: ...") or an impossible value ("FILE: KEY: ...": negative diameter, fill
// above 1, m >= n/2, zero width, a missing STL file, dt above contact_time / 10, a section
// narrower than the largest bead, an unknown species in a [[contact.pair]], ...).
Scenario read_scenario(const std::string& path);
// The same from text (path used in messages and to resolve mesh files).
Scenario parse_scenario(const std::string& text, const std::string& path);
// Checks every value (read_scenario calls it); for scenarios built in code.
void validate(const Scenario& s, const std::string& where);
// The scenario as TOML with every default filled in (`sim-tracer run --print`); reading it
// back gives the same scenario (an unset optional value is written as a comment).
std::string to_toml(const Scenario& s);
// What is allowed but likely a mistake, one message each ("FILE: KEY: ..."), for the program
// to print: a linear time step above the shortest contact time / 20.
std::vector<std::string> scenario_warnings(const Scenario& s);

}  // namespace peptkit::sim
