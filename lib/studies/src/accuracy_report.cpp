#include "peptkit/studies/accuracy_report.hpp"

#include "peptkit/core/markdown_table.hpp"
#include "peptkit/core/printf_text.hpp"
#include "peptkit/forward/scanner_table.hpp"

namespace peptkit::studies {

std::string accuracy_table(const std::vector<AccuracyResult>& results) {
    core::MarkdownTable table({"activity (MBq)", "speed (m/s)", "LOR/s", "sample (ms)", "locations",
                               "RMS error (mm)", "median (mm)", "p95 (mm)", "RMS x (mm)",
                               "RMS y (mm)", "RMS z (mm)", "bias x (mm)", "bias y (mm)",
                               "bias z (mm)"});
    for (const AccuracyResult& r : results) {
        const studies::TrackError& e = r.error;
        table.add_row(
            {core::printf_text("%g", r.c.activity_mbq), core::printf_text("%g", r.c.speed_m_per_s),
             core::printf_text("%.0f", r.lor_rate_per_s), core::printf_text("%.2f", r.sample_ms),
             core::printf_text("%zu", e.compared), core::printf_text("%.3f", e.rms),
             core::printf_text("%.3f", e.median), core::printf_text("%.3f", e.p95),
             core::printf_text("%.3f", e.rms_axis[0]), core::printf_text("%.3f", e.rms_axis[1]),
             core::printf_text("%.3f", e.rms_axis[2]), core::printf_text("%.3f", e.bias[0]),
             core::printf_text("%.3f", e.bias[1]), core::printf_text("%.3f", e.bias[2])});
    }
    return table.str();
}

plot::Chart accuracy_chart(const std::vector<AccuracyResult>& results,
                           const AccuracyOptions& options, const std::string& scanner_name) {
    plot::Chart chart;
    const std::string scanner = forward::scanner_title(scanner_name);
    chart.title =
        options.plane_offset_mm == 0.0
            ? core::printf_text(
                  "Birmingham method (%zu LORs, fopt %g) on synthetic %s data, circle r = %g mm",
                  options.locate.sample_size, options.locate.fopt, scanner.c_str(),
                  options.radius_mm)
            // Shorter, to leave room for the plane.
            : core::printf_text(
                  "Birmingham (%zu LORs, fopt %g), synthetic %s, r = %g mm, %g mm off mid-plane",
                  options.locate.sample_size, options.locate.fopt, scanner.c_str(),
                  options.radius_mm, options.plane_offset_mm);
    chart.x.label = "activity (MBq)";
    chart.x.log = true;
    chart.y.label = "RMS error per axis (mm)";
    chart.y.min = 0.0;
    // Three series per speed (x, y, z), in the order the speeds first appear.
    static constexpr const char* axis_names[3] = {"x", "y", "z"};
    std::vector<double> speeds;
    for (const AccuracyResult& r : results) {
        std::size_t k = 0;
        while (k < speeds.size() && speeds[k] != r.c.speed_m_per_s) ++k;
        if (k == speeds.size()) {
            speeds.push_back(r.c.speed_m_per_s);
            for (const char* a : axis_names) {
                chart.add(
                    plot::Series{core::printf_text("%g m/s, %s", r.c.speed_m_per_s, a), {}, {}});
            }
        }
        for (std::size_t a = 0; a < 3; ++a) {
            chart.series[3 * k + a].x.push_back(r.c.activity_mbq);
            chart.series[3 * k + a].y.push_back(r.error.rms_axis[a]);
        }
    }
    return chart;
}

}  // namespace peptkit::studies
