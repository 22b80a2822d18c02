#include "peptkit/forward/count_rate_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

#include "peptkit/core/csv_header.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::forward {

CountRateTable read_count_rate_curve(const std::string& path) {
    core::TextLines lines(path);
    std::string_view line;
    int ca = -1, ct = -1, cr = -1;
    std::size_t columns = 0;
    CountRateTable table;
    table.source = path;
    while (lines.next(line)) {
        const std::string_view l = core::trim(line);
        if (l.empty() || l.front() == '#') continue;
        if (ca < 0) {
            const core::CsvHeader header(l);
            ca = header.find("activity_mbq");
            ct = header.find("total_kcps");
            cr = header.find("true_kcps");
            if (ca < 0 || ct < 0 || cr < 0) {
                throw core::InputError::at_line(
                    path, lines.line_number(),
                    "expected a header naming activity_MBq, total_kcps and "
                    "true_kcps, got '" +
                        header.shown() + "'");
            }
            columns = header.size();
            continue;
        }
        std::vector<double> v(columns);
        const core::FieldParse p = core::parse_number_fields(l, v);
        if (p.status != core::FieldStatus::ok) {
            throw core::InputError::at_line(path, lines.line_number(),
                                            core::describe_field_problem(p));
        }
        if (p.count != columns) {
            throw core::InputError::at_line(
                path, lines.line_number(),
                "expected " + std::to_string(columns) + " columns, got " + std::to_string(p.count));
        }
        CountRatePoint q;
        q.activity_mbq = v[static_cast<std::size_t>(ca)];
        q.total_per_s = 1e3 * v[static_cast<std::size_t>(ct)];
        q.true_per_s = 1e3 * v[static_cast<std::size_t>(cr)];
        const double last = table.points.empty() ? 0.0 : table.points.back().activity_mbq;
        if (!(q.activity_mbq > last)) {
            throw core::InputError::at_line(path, lines.line_number(),
                                            "activities must increase from > 0 MBq");
        }
        if (!(q.true_per_s > 0.0 && q.total_per_s >= q.true_per_s)) {
            throw core::InputError::at_line(path, lines.line_number(),
                                            "expected 0 < true <= total");
        }
        table.points.push_back(q);
    }
    if (table.points.empty())
        throw core::InputError::in_file(path, "no rows of a count-rate curve");
    return table;
}

namespace {

struct FitData {
    const CountRateTable* reference;
    const ReferencePoint* point;
    const CountRateFitOptions* options;
};

// The solver's variables are the logarithms of the parameters (which keeps them positive).
CountRateParams params_of(const gsl_vector* x) {
    CountRateParams p;
    p.efficiency = std::exp(gsl_vector_get(x, 0));
    p.dead_time_us = std::exp(gsl_vector_get(x, 1));
    p.window_ns = std::exp(gsl_vector_get(x, 2));
    return p;
}

// The model's rates (the efficiency clamped to 1: the solver may step beyond), and the
// reference's object scatter, `object` per true LOR, among the scattered.
Rates model_at(const CountRateParams& p, double object, const FitData& d, double activity) {
    CountRateParams q = p;
    q.efficiency = std::min(q.efficiency, 1.0);
    Rates r =
        point_source_rates(q, *d.point, activity, d.options->randoms, d.options->positron_fraction);
    r.scattered_per_s += object * r.true_per_s;
    return r;
}

double object_of(const gsl_vector* x, const FitData& d) {
    return d.options->fit_object_scatter ? gsl_vector_get(x, 3) : 0.0;
}

int residuals(const gsl_vector* x, void* data, gsl_vector* f) {
    const auto& d = *static_cast<const FitData*>(data);
    const CountRateParams p = params_of(x);
    const double object = object_of(x, d);
    const auto& rows = d.reference->points;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Rates m = model_at(p, object, d, rows[i].activity_mbq);
        gsl_vector_set(f, 2 * i, m.total_per_s() / rows[i].total_per_s - 1.0);
        const double sr = rows[i].scattered_random_per_s();
        const double msr = m.scattered_per_s + m.random_per_s;
        gsl_vector_set(f, 2 * i + 1, sr > 0.0 ? msr / sr - 1.0 : 0.0);
    }
    return GSL_SUCCESS;
}

}  // namespace

CountRateFit fit_count_rates(const CountRateTable& reference, const ReferencePoint& point,
                             const CountRateFitOptions& options) {
    reference.validate();
    options.start.validate();
    if (!(point.true_efficiency > 0.0)) {
        throw core::ParameterError(
            "count-rate fit: a source at the reference point is never recorded");
    }
    const std::size_t n = 2 * reference.points.size();
    const std::size_t np = options.fit_object_scatter ? 4 : 3;
    if (n <= np) throw core::ParameterError("count-rate fit: needs at least 2 rows");
    static std::once_flag once;
    std::call_once(once, [] { gsl_set_error_handler_off(); });

    FitData data{&reference, &point, &options};
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residuals;
    fdf.df = nullptr;
    fdf.fvv = nullptr;
    fdf.n = n;
    fdf.p = np;
    fdf.params = &data;
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace* w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, np);
    gsl_vector* x = gsl_vector_alloc(np);
    gsl_matrix* covar = gsl_matrix_alloc(np, np);
    gsl_vector_set(x, 0, std::log(options.start.efficiency));
    gsl_vector_set(x, 1, std::log(std::max(options.start.dead_time_us, 1e-6)));
    gsl_vector_set(x, 2, std::log(std::max(options.start.window_ns, 1e-6)));
    if (options.fit_object_scatter) gsl_vector_set(x, 3, 0.1);
    int info = 0;
    int status = gsl_multifit_nlinear_init(x, &fdf, w);
    if (status == GSL_SUCCESS) {
        status = gsl_multifit_nlinear_driver(static_cast<std::size_t>(options.max_iterations),
                                             1e-10, 1e-10, 1e-12, nullptr, nullptr, &info, w);
    }
    CountRateFit fit;
    if (status != GSL_SUCCESS && status != GSL_EMAXITER) {
        const std::string what = gsl_strerror(status);
        gsl_matrix_free(covar);
        gsl_vector_free(x);
        gsl_multifit_nlinear_free(w);
        throw core::ParameterError("count-rate fit failed: " + what);
    }
    fit.stopped = status == GSL_EMAXITER ? "the iteration limit"
                  : info == 1            ? "small steps"
                  : info == 2            ? "a small gradient"
                                         : "converged";
    fit.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
    fit.params = params_of(gsl_multifit_nlinear_position(w));
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar);
    double chi2 = 0.0;
    gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &chi2);
    const double scale = chi2 / static_cast<double>(n - np);
    // Errors of the logarithms, so relative errors of the parameters.
    fit.efficiency_error = fit.params.efficiency * std::sqrt(scale * gsl_matrix_get(covar, 0, 0));
    fit.dead_time_error_us =
        fit.params.dead_time_us * std::sqrt(scale * gsl_matrix_get(covar, 1, 1));
    fit.window_error_ns = fit.params.window_ns * std::sqrt(scale * gsl_matrix_get(covar, 2, 2));
    if (options.fit_object_scatter) {
        fit.object_scatter_per_true = gsl_vector_get(gsl_multifit_nlinear_position(w), 3);
        fit.object_scatter_error = std::sqrt(scale * gsl_matrix_get(covar, 3, 3));
    }
    gsl_matrix_free(covar);
    gsl_vector_free(x);
    gsl_multifit_nlinear_free(w);
    if (!(fit.params.efficiency <= 1.0)) {
        throw core::ParameterError(
            "count-rate fit: the per-photon efficiency came out at " +
            core::format_g(fit.params.efficiency) +
            " (> 1): the model cannot describe this curve with these physics");
    }

    double sum2 = 0.0;
    for (const CountRatePoint& r : reference.points) {
        CountRateFitRow row;
        row.activity_mbq = r.activity_mbq;
        row.reference = r;
        row.model = model_at(fit.params, fit.object_scatter_per_true, data, r.activity_mbq);
        row.total_residual = row.model.total_per_s() / r.total_per_s - 1.0;
        const double sr = r.scattered_random_per_s();
        row.scattered_random_residual =
            sr > 0.0 ? (row.model.scattered_per_s + row.model.random_per_s) / sr - 1.0 : 0.0;
        row.true_residual = row.model.true_per_s / r.true_per_s - 1.0;
        sum2 += row.total_residual * row.total_residual +
                row.scattered_random_residual * row.scattered_random_residual;
        fit.max_residual = std::max({fit.max_residual, std::abs(row.total_residual),
                                     std::abs(row.scattered_random_residual)});
        fit.rows.push_back(row);
    }
    fit.rms_residual = std::sqrt(sum2 / static_cast<double>(n));
    return fit;
}

}  // namespace peptkit::forward
