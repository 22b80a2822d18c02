// The outputs of a study of sim-tracer (accuracy, count-rates): its Markdown table (--table) and
// its figure (--png), which appear together or not at all (an output group: a failure of the
// second leaves neither). The table's file ends with the provenance as a Markdown comment (not
// shown where the table is rendered); the figure gets its own .provenance.txt beside it.
#pragma once

#include <string>

#include "peptkit/plot/chart.hpp"

namespace peptkit::sim_tracer {

// Checks, before the study runs, the paths write_table_and_figure will write (the table, the
// figure and its provenance file): a device or FIFO there, or one path twice, is refused
// (core's output_plan.hpp).
void check_table_and_figure(const std::string& table_path, const std::string& png_path);

// Writes the table to `table_path` and the chart to `png_path`, each only if its path is not
// empty. Throws OutputError naming the final path of the one that failed.
void write_table_and_figure(const std::string& table_path, const std::string& table,
                            const std::string& png_path, const plot::Chart& chart,
                            const std::string& provenance);

}  // namespace peptkit::sim_tracer
