#include "table_and_figure.hpp"

#include "peptkit/core/output_group.hpp"
#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/write_text_file.hpp"

namespace peptkit::sim_tracer {

void check_table_and_figure(const std::string& table_path, const std::string& png_path) {
    core::OutputPlan plan;
    plan.output(table_path, "--table");
    plan.output(png_path, "--png");
    if (!png_path.empty())
        plan.output(core::provenance_path_for(png_path), "the provenance file of --png");
    plan.check();
}

void write_table_and_figure(const std::string& table_path, const std::string& table,
                            const std::string& png_path, const plot::Chart& chart,
                            const std::string& provenance) {
    core::OutputGroup outputs;
    outputs.write([&] {
        if (!table_path.empty())
            core::write_text_file(outputs.stage(table_path),
                                  table + "\n<!-- provenance\n" + provenance + "-->\n");
        if (!png_path.empty()) chart.write_png(outputs.stage(png_path), 800, 560, provenance);
    });
    outputs.commit();
}

}  // namespace peptkit::sim_tracer
