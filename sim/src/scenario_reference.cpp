// The reference tables of a scenario file's keys, generated from the key tables
// (scenario_reference.hpp).
#include "peptkit/sim/scenario_reference.hpp"

#include <stdexcept>

#include "scenario_key_tables.hpp"

namespace peptkit::sim {

namespace {

// Arrays of tables ([[drum.section]]) as opposed to tables ([drum]).
bool is_table_array(std::string_view table) {
    return table.find('.') != std::string_view::npos;
}

}  // namespace

std::vector<std::string> scenario_tables() {
    return {"drum",    "drum.section", "particles", "particles.species",
            "contact", "contact.pair", "run",       "output"};
}

std::string scenario_key_table_markdown(std::string_view table) {
    using namespace detail;
    if (table == "drum") return markdown_table(drum_schema());
    if (table == "drum.section") return markdown_table(section_schema());
    if (table == "particles") return markdown_table(particles_schema());
    if (table == "particles.species") return markdown_table(species_schema());
    if (table == "contact") return markdown_table(contact_schema());
    if (table == "contact.pair") return markdown_table(pair_schema());
    if (table == "run") return markdown_table(run_schema());
    if (table == "output") return markdown_table(output_schema());
    throw std::invalid_argument("no scenario table \"" + std::string(table) + "\"");
}

std::string scenario_key_tables_markdown() {
    std::string out;
    for (const std::string& t : scenario_tables()) {
        if (!out.empty()) out += "\n";
        out += is_table_array(t) ? "### [[" + t + "]]\n\n" : "### [" + t + "]\n\n";
        out += scenario_key_table_markdown(t);
    }
    return out;
}

}  // namespace peptkit::sim
