// The reference of a scenario file's keys, as Markdown tables generated from the tables that
// the reader, validate() and to_toml() iterate (scenario.hpp): one row per key with its type,
// unit (SI), default, the values allowed, the shapes or contact models that use it and what it
// means. docs/scenarios.md holds them between <!-- keys:TABLE --> and <!-- /keys -->, and a test
// checks that they are exactly these, so the page cannot drift from the code.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace peptkit::sim {

// The tables of a scenario file, in the file's order: "drum", "drum.section", "particles",
// "particles.species", "contact", "contact.pair", "run", "output".
std::vector<std::string> scenario_tables();
// The Markdown table of one of them (a header row, then one row per key, each line ending in a
// newline). Throws std::invalid_argument for another name.
std::string scenario_key_table_markdown(std::string_view table);
// Every table, each under a heading "### [drum]" ("### [[drum.section]]" for an array of
// tables), blank lines between them, for a program to print.
std::string scenario_key_tables_markdown();

}  // namespace peptkit::sim
