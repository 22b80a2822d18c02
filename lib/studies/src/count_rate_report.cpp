#include "peptkit/studies/count_rate_report.hpp"

#include <cstdio>

#include "peptkit/core/markdown_table.hpp"
#include "peptkit/core/printf_text.hpp"

namespace peptkit::studies {

std::string count_rate_fit_summary(const forward::CountRateFit& fit) {
    return core::printf_text(
        "efficiency %.4f +- %.4f, dead time %.4f +- %.4f us, window %.2f +- %.2f ns, "
        "object scatter %.4f +- %.4f per true; RMS residual %.2f %%, largest %.2f %% "
        "(total and scattered + random, %zu rows)",
        fit.params.efficiency, fit.efficiency_error, fit.params.dead_time_us,
        fit.dead_time_error_us, fit.params.window_ns, fit.window_error_ns,
        fit.object_scatter_per_true, fit.object_scatter_error, 100.0 * fit.rms_residual,
        100.0 * fit.max_residual, fit.rows.size());
}

std::string count_rate_fit_table(const forward::CountRateFit& fit) {
    core::MarkdownTable table({"activity (MBq)", "total ref (k/s)", "total model", "res (%)",
                               "S+R ref", "S+R model", "res (%)", "true ref", "true model",
                               "res (%)", "scattered model", "random model", "live 1", "live 2"});
    for (const forward::CountRateFitRow& r : fit.rows) {
        const forward::Rates& m = r.model;
        table.add_row({core::printf_text("%g", r.activity_mbq),
                       core::printf_text("%.2f", 1e-3 * r.reference.total_per_s),
                       core::printf_text("%.2f", 1e-3 * m.total_per_s()),
                       core::printf_text("%+.2f", 100 * r.total_residual),
                       core::printf_text("%.2f", 1e-3 * r.reference.scattered_random_per_s()),
                       core::printf_text("%.2f", 1e-3 * (m.scattered_per_s + m.random_per_s)),
                       core::printf_text("%+.2f", 100 * r.scattered_random_residual),
                       core::printf_text("%.2f", 1e-3 * r.reference.true_per_s),
                       core::printf_text("%.2f", 1e-3 * m.true_per_s),
                       core::printf_text("%+.2f", 100 * r.true_residual),
                       core::printf_text("%.2f", 1e-3 * m.scattered_per_s),
                       core::printf_text("%.2f", 1e-3 * m.random_per_s),
                       core::printf_text("%.4f", m.live[0]), core::printf_text("%.4f", m.live[1])});
    }
    return table.str();
}

plot::Chart count_rate_fit_chart(const forward::CountRateFit& fit, const std::string& title) {
    plot::Chart chart;
    chart.title = title;
    chart.x.label = "activity (MBq)";
    chart.x.min = 0.0;
    chart.y.label = "count rate (k LOR/s)";
    chart.y.min = 0.0;
    plot::Series total_ref{"total (reference)", {}, {}, false, true};
    plot::Series true_ref{"true (reference)", {}, {}, false, true};
    plot::Series sr_ref{"scattered + random (reference)", {}, {}, false, true};
    plot::Series total{"total (model)", {}, {}, true, false};
    plot::Series trues{"true (model)", {}, {}, true, false};
    plot::Series sr{"scattered + random (model)", {}, {}, true, false};
    plot::Series randoms{"random (model)", {}, {}, true, false};
    for (const forward::CountRateFitRow& r : fit.rows) {
        const double a = r.activity_mbq;
        const forward::Rates& m = r.model;
        for (plot::Series* s : {&total_ref, &true_ref, &sr_ref, &total, &trues, &sr, &randoms}) {
            s->x.push_back(a);
        }
        total_ref.y.push_back(1e-3 * r.reference.total_per_s);
        true_ref.y.push_back(1e-3 * r.reference.true_per_s);
        sr_ref.y.push_back(1e-3 * r.reference.scattered_random_per_s());
        total.y.push_back(1e-3 * m.total_per_s());
        trues.y.push_back(1e-3 * m.true_per_s);
        sr.y.push_back(1e-3 * (m.scattered_per_s + m.random_per_s));
        randoms.y.push_back(1e-3 * m.random_per_s);
    }
    for (plot::Series* s : {&total_ref, &true_ref, &sr_ref, &total, &trues, &sr, &randoms}) {
        chart.add(std::move(*s));
    }
    return chart;
}

}  // namespace peptkit::studies
