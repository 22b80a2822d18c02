// The report of a count-rate fit (count_rate_fit.hpp): the parameters with their standard
// errors, a Markdown table of the reference curve against the fitted model row by row, and a
// chart of the curves.
//
//   | activity (MBq) | total ref (k/s) | total model | res (%) | S+R ref | S+R model | res (%) |
//   | true ref | true model | res (%) | scattered model | random model | live 1 | live 2 |
// (the model's scattered rate with the fit's object scatter).
//
// Rates in kLOR/s (%.2f), residuals (model - reference) / reference in per cent (%+.2f), live
// fractions %.4f. The chart: the reference's total, true and scattered + random columns as
// markers, the model's total, true, scattered + random and random as lines, against activity.
#pragma once

#include <string>

#include "peptkit/forward/count_rate_fit.hpp"
#include "peptkit/plot/chart.hpp"

namespace peptkit::studies {

// "efficiency 0.7484 +- 0.0012, dead time 0.2966 +- 0.0021 us, window 13.39 +- 0.11 ns,
// object scatter 0.1800 +- 0.0020 per true; RMS residual 1.23 %, largest 3.40 % (total and
// scattered + random, 50 rows)".
std::string count_rate_fit_summary(const forward::CountRateFit& fit);

// The Markdown table of every row.
std::string count_rate_fit_table(const forward::CountRateFit& fit);

// The figure; `title` heads it.
plot::Chart count_rate_fit_chart(const forward::CountRateFit& fit, const std::string& title);

}  // namespace peptkit::studies
