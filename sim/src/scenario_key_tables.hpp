// The keys of every table of a scenario file, one row each (scenario_schema.hpp): [drum],
// [[drum.section]], [particles], [[particles.species]], [contact], [[contact.pair]], [run] and
// [output], with their members, units (SI), ranges, defaults, users and comments. The reader,
// validate(), to_toml() and the reference tables of docs/scenarios.md all iterate them. The
// users: a section's shape (circle, polygon, star, mesh), the contact model (linear, hertz).
#pragma once

#include <string_view>

#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/output_spec.hpp"
#include "peptkit/sim/particles_spec.hpp"
#include "peptkit/sim/run_spec.hpp"
#include "scenario_schema.hpp"

namespace peptkit::sim::detail {

std::string_view shape_name(SectionShape s);
std::string_view model_name(ContactModelKind m);

const Schema<DrumSpec>& drum_schema();
const Schema<SectionSpec>& section_schema();
const Schema<ParticlesSpec>& particles_schema();
const Schema<SpeciesSpec>& species_schema();
const Schema<ContactSpec>& contact_schema();
const Schema<PairContactSpec>& pair_schema();
const Schema<RunSpec>& run_schema();
const Schema<OutputSpec>& output_schema();

}  // namespace peptkit::sim::detail
