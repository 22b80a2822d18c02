#include "peptkit/sim_analysis/segregation_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace peptkit::sim_analysis {

namespace {

const double no_value = std::numeric_limits<double>::quiet_NaN();

// The least-squares slope of y against x (NaN for fewer than 2 points or no spread in x).
double slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t stride,
             std::size_t column) {
    const std::size_t n = x.size();
    if (n < 2) return no_value;
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i * stride + column];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i * stride + column] - my);
    }
    return sxx > 0.0 ? sxy / sxx : no_value;
}

// R(t) / R(0) from counts (K, C, S) of section c.
std::vector<double> normalised_ratio(const std::vector<double>& count, std::size_t records,
                                     std::size_t sections, std::size_t species, std::size_t c,
                                     std::size_t large, std::size_t small) {
    std::vector<double> r(records);
    for (std::size_t k = 0; k < records; ++k) {
        const double* row = count.data() + (k * sections + c) * species;
        r[k] = row[small] > 0.0 ? row[large] / row[small] : no_value;
    }
    const double r0 = records > 0 ? r[0] : no_value;
    for (double& v : r) v = (r0 > 0.0 && std::isfinite(r0)) ? v / r0 : no_value;
    return r;
}

}  // namespace

SegregationSeries segregation_series(const RunFile& file, std::size_t section) {
    SegregationSeries g;
    const std::vector<double>& d = file.species_diameter();
    g.species = d.size();
    g.sections = file.sections().size();
    g.section = section;
    for (std::size_t s = 0; s < d.size(); ++s) {
        if (d[s] > d[g.large]) g.large = s;
        if (d[s] < d[g.small]) g.small = s;
    }
    g.bidisperse = d[g.large] > d[g.small];
    const std::size_t S = g.species, C = g.sections;

    if (file.has_snapshots()) {
        const std::size_t n = file.particles();
        const std::vector<std::size_t>& species = file.particle_species();
        std::vector<double> weight(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double di = file.particle_diameter()[i];
            weight[i] = di * di * di;
        }
        std::vector<double> xyz, mass(S), moment(S), radius(C * S);
        std::vector<std::size_t> was(n);  // each bead's section in the frame before
        for (std::size_t f = 0; f < file.frames(); ++f) {
            file.read_frame(f, xyz);
            std::fill(mass.begin(), mass.end(), 0.0);
            std::fill(moment.begin(), moment.end(), 0.0);
            std::fill(radius.begin(), radius.end(), 0.0);
            const std::size_t at = g.count.size();
            g.count.resize(at + C * S, 0.0);
            const std::size_t ex = g.entering.size();
            if (f > 0) {
                g.entering.resize(ex + S, 0.0);
                g.leaving.resize(ex + S, 0.0);
            }
            for (std::size_t i = 0; i < n; ++i) {
                const double x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
                const std::size_t s = species[i];
                mass[s] += weight[i];
                moment[s] += weight[i] * z;
                const std::size_t c = file.sections().section_of(z);
                g.count[at + c * S + s] += 1.0;
                if (f > 0 && c != was[i]) {
                    if (c == section) g.entering[ex + s] += 1.0;
                    if (was[i] == section) g.leaving[ex + s] += 1.0;
                }
                was[i] = c;
                radius[c * S + s] += std::hypot(x, y);
            }
            g.time.push_back(file.snapshot_time()[f]);
            g.centre_time.push_back(file.snapshot_time()[f]);
            for (std::size_t s = 0; s < S; ++s)
                g.centre_z.push_back(mass[s] > 0.0 ? moment[s] / mass[s] : no_value);
            for (std::size_t c = 0; c < C; ++c) {
                const double nl = g.count[at + c * S + g.large], ns = g.count[at + c * S + g.small];
                g.radial_index.push_back((g.bidisperse && nl > 0.0 && ns > 0.0)
                                             ? (radius[c * S + g.large] / nl) /
                                                   (radius[c * S + g.small] / ns)
                                             : no_value);
            }
        }
        g.centre_source = "snapshots";
        if (g.time.size() > 1)
            g.revolutions =
                (g.time.back() - g.time.front()) * file.omega() / (2.0 * std::numbers::pi);
        if (g.bidisperse)
            g.number_ratio =
                normalised_ratio(g.count, g.time.size(), C, S, section, g.large, g.small);
    } else if (file.centre_of_mass()) {
        const TimeSeries& c = *file.centre_of_mass();
        g.centre_time = c.time;
        for (std::size_t k = 0; k < c.records(); ++k)
            for (std::size_t s = 0; s < S; ++s) g.centre_z.push_back(c.value[(k * S + s) * 3 + 2]);
        g.centre_source = c.path;
    }
    const double revolution = 2.0 * std::numbers::pi / file.omega();
    for (std::size_t s = 0; s < S; ++s)
        g.drift.push_back(slope(g.centre_time, g.centre_z, S, s) * revolution);

    if (file.section_count()) {
        const TimeSeries& o = *file.section_count();
        g.observed_time = o.time;
        if (g.bidisperse)
            g.observed_number_ratio =
                normalised_ratio(o.value, o.records(), C, S, section, g.large, g.small);
        // The snapshots' counts against the observables' at the same steps (or times).
        if (!g.time.empty()) {
            const bool by_step = !o.step.empty() && !file.snapshot_step().empty();
            std::map<std::int64_t, std::size_t> step_at;
            if (by_step) {
                for (std::size_t k = 0; k < o.records(); ++k) step_at[o.step[k]] = k;
            }
            for (std::size_t f = 0; f < g.time.size(); ++f) {
                std::size_t k = o.records();
                if (by_step) {
                    const auto it = step_at.find(file.snapshot_step()[f]);
                    if (it != step_at.end()) k = it->second;
                } else {
                    for (std::size_t j = 0; j < o.records(); ++j) {
                        if (std::abs(o.time[j] - g.time[f]) <= 1e-9) k = j;
                    }
                }
                if (k == o.records()) continue;
                ++g.frames_compared;
                double worst = 0.0;
                for (std::size_t j = 0; j < C * S; ++j)
                    worst =
                        std::max(worst, std::abs(o.value[k * C * S + j] - g.count[f * C * S + j]));
                if (worst > 0.0) ++g.frames_differing;
                g.largest_count_difference = std::max(g.largest_count_difference, worst);
            }
        }
    }
    return g;
}

}  // namespace peptkit::sim_analysis
