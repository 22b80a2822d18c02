#include "peptkit/sim_analysis/analysis_file.hpp"

#include <cstdint>
#include <limits>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5_output.hpp"

namespace peptkit::sim_analysis {

namespace {

const double no_value = std::numeric_limits<double>::quiet_NaN();

// A scalar attribute, and its unit beside it when it has one.
void put(core::h5::Object& o, const std::string& name, double v, const std::string& unit = {}) {
    o.set_attribute(name, std::vector<double>{v});
    if (!unit.empty()) o.set_attribute(name + "_unit", unit);
}
void put_int(core::h5::Object& o, const std::string& name, std::int64_t v) {
    o.set_attribute(name, std::vector<std::int64_t>{v});
}

// A dataset with its unit (nothing when there are no values).
void data(core::h5::File& f, const std::string& path, const std::vector<hsize_t>& shape,
          const std::vector<double>& v, const std::string& unit) {
    if (v.empty()) return;
    core::h5::Dataset d = core::h5::Dataset::write(f, path, shape, v);
    d.set_attribute("unit", unit);
}
void data(core::h5::File& f, const std::string& path, const std::vector<double>& v,
          const std::string& unit) {
    data(f, path, {static_cast<hsize_t>(v.size())}, v, unit);
}
void counts(core::h5::File& f, const std::string& path, const std::vector<std::int64_t>& v) {
    if (v.empty()) return;
    core::h5::Dataset d = core::h5::Dataset::write(f, path, {static_cast<hsize_t>(v.size())}, v);
    d.set_attribute("unit", "1");
}
std::vector<double> ms(const std::vector<double>& s) {
    std::vector<double> out;
    for (double v : s) out.push_back(v * 1e3);
    return out;
}

void write_energy(core::h5::File& f, const Analysis& a) {
    core::h5::Group g = f.create_group("/energy");
    g.set_attribute("source", a.energy_dataset);
    put_int(g, "translational", a.translational ? 1 : 0);
    put(g, "start", a.options.start * 1e3, "ms");
    put(g, "mean", a.amplitude.mean, "J");
    put(g, "std_over_mean", a.amplitude.std_over_mean);
    data(f, "/energy/time", ms(a.time), "ms");
    data(f, "/energy/value", a.energy, "J");
    std::vector<std::int64_t> index, samples;
    std::vector<double> start, end, coverage, mean, min, max, ratio, rel;
    for (const RevolutionAmplitude& r : a.amplitude.revolutions) {
        index.push_back(r.revolution.index);
        samples.push_back(static_cast<std::int64_t>(r.revolution.count));
        start.push_back(r.revolution.start * 1e3);
        end.push_back(r.revolution.end * 1e3);
        coverage.push_back(r.revolution.coverage);
        mean.push_back(r.mean);
        min.push_back(r.min);
        max.push_back(r.max);
        ratio.push_back(r.max_over_min);
        rel.push_back(r.std_over_mean);
    }
    f.create_group("/energy/revolution");
    counts(f, "/energy/revolution/index", index);
    counts(f, "/energy/revolution/samples", samples);
    data(f, "/energy/revolution/start", start, "ms");
    data(f, "/energy/revolution/end", end, "ms");
    data(f, "/energy/revolution/coverage", coverage, "1");
    data(f, "/energy/revolution/mean", mean, "J");
    data(f, "/energy/revolution/min", min, "J");
    data(f, "/energy/revolution/max", max, "J");
    data(f, "/energy/revolution/max_over_min", ratio, "1");
    data(f, "/energy/revolution/std_over_mean", rel, "1");
}

void write_spectrum(core::h5::File& f, const Analysis& a) {
    const Spectrum& s = a.spectrum;
    core::h5::Group g = f.create_group("/spectrum");
    g.set_attribute("window", "Hann, DFT-even: w_n = sin^2(pi n / N)");
    g.set_attribute("detrend",
                    std::string(detrend_name(a.options.detrend)) +
                        (a.options.detrend == Detrend::mean ? ": the mean removed"
                                                            : ": the least-squares line removed"));
    put_int(g, "samples", static_cast<std::int64_t>(s.samples));
    put_int(g, "padded", static_cast<std::int64_t>(s.padded));
    put_int(g, "padding", a.options.padding);
    put(g, "sample_interval", s.interval * 1e3, "ms");
    put(g, "f_rot", a.f_rot, "Hz");
    put(g, "omega", a.omega, "rad s-1");
    put(g, "resolution_f_rot", s.resolution / a.f_rot);
    put(g, "search_floor_f_rot", s.search_floor / a.f_rot);
    put(g, "dominant_frequency", s.dominant, "Hz");
    put(g, "dominant_frequency_f_rot", s.dominant / a.f_rot);
    put(g, "windowed_variance", s.windowed_variance, "J2");
    g.set_attribute("interpolation",
                    "a parabola through ln P at the highest bin and its two neighbours");
    data(f, "/spectrum/frequency", s.frequency, "Hz");
    std::vector<double> rel;
    for (double v : s.frequency) rel.push_back(v / a.f_rot);
    data(f, "/spectrum/frequency_f_rot", rel, "1");
    data(f, "/spectrum/power", s.power, "J2 Hz-1");
}

void write_fit(core::h5::File& f, const Analysis& a) {
    core::h5::Group g = f.create_group("/fit");
    put_int(g, "order", a.order);
    g.set_attribute("order_source", a.order_source);
    g.set_attribute("model",
                    "E = A / cos^2(phi), phi = omega t - theta_0 reduced into [-pi/n, pi/n)");
    if (!a.fit) return;
    const Cos2Fit& c = *a.fit;
    put(g, "amplitude", c.amplitude, "J");
    put(g, "amplitude_error", c.amplitude_error, "J");
    put(g, "theta_0", c.theta0, "rad");
    put(g, "theta_0_error", c.theta0_error, "rad");
    put(g, "correlation", c.correlation);
    put(g, "rms", c.rms, "J");
    put_int(g, "samples", static_cast<std::int64_t>(c.samples));
    put_int(g, "iterations", c.iterations);
    put_int(g, "converged", c.converged ? 1 : 0);
    std::vector<double> model;
    for (double t : a.time) model.push_back(cos2_model(t, a.omega, a.order, c.amplitude, c.theta0));
    data(f, "/fit/model", model, "J");
    std::vector<std::int64_t> index, samples;
    std::vector<double> coverage, amp, amp_e, th, th_e, r, rms;
    for (const RevolutionFit& rf : a.revolution_fits) {
        index.push_back(rf.revolution.index);
        samples.push_back(static_cast<std::int64_t>(rf.revolution.count));
        coverage.push_back(rf.revolution.coverage);
        amp.push_back(rf.fit ? rf.fit->amplitude : no_value);
        amp_e.push_back(rf.fit ? rf.fit->amplitude_error : no_value);
        th.push_back(rf.fit ? rf.fit->theta0 : no_value);
        th_e.push_back(rf.fit ? rf.fit->theta0_error : no_value);
        r.push_back(rf.fit ? rf.fit->correlation : no_value);
        rms.push_back(rf.fit ? rf.fit->rms : no_value);
    }
    f.create_group("/fit/revolution");
    counts(f, "/fit/revolution/index", index);
    counts(f, "/fit/revolution/samples", samples);
    data(f, "/fit/revolution/coverage", coverage, "1");
    data(f, "/fit/revolution/amplitude", amp, "J");
    data(f, "/fit/revolution/amplitude_error", amp_e, "J");
    data(f, "/fit/revolution/theta_0", th, "rad");
    data(f, "/fit/revolution/theta_0_error", th_e, "rad");
    data(f, "/fit/revolution/correlation", r, "1");
    data(f, "/fit/revolution/rms", rms, "J");
}

void write_peaks(core::h5::File& f, const Analysis& a) {
    core::h5::Group g = f.create_group("/peaks");
    if (!a.peaks) return;
    const PeakStructure& p = *a.peaks;
    put(g, "prominence_threshold", p.options.prominence);
    put(g, "first_ratio_threshold", p.options.first_ratio);
    put_int(g, "counted_periods", static_cast<std::int64_t>(p.counted));
    put_int(g, "periods_with_secondary", static_cast<std::int64_t>(p.with_secondary));
    put_int(g, "secondary_present", p.secondary_present ? 1 : 0);
    put(g, "first_ratio", p.first_ratio);
    put_int(g, "first_markedly_higher", p.first_higher ? 1 : 0);
    std::vector<double> start, end, coverage, main_t, main_v, rise;
    std::vector<std::int64_t> counted, count, s_period;
    std::vector<double> s_time, s_value, s_prom;
    for (std::size_t k = 0; k < p.periods.size(); ++k) {
        const PeriodPeaks& pp = p.periods[k];
        start.push_back(pp.start * 1e3);
        end.push_back(pp.end * 1e3);
        coverage.push_back(pp.coverage);
        counted.push_back(pp.counted ? 1 : 0);
        main_t.push_back(pp.main_time * 1e3);
        main_v.push_back(pp.main_value);
        rise.push_back(pp.rise);
        count.push_back(static_cast<std::int64_t>(pp.secondary.size()));
        for (const SecondaryMaximum& s : pp.secondary) {
            s_period.push_back(static_cast<std::int64_t>(k));
            s_time.push_back(s.time * 1e3);
            s_value.push_back(s.value);
            s_prom.push_back(s.prominence);
        }
    }
    data(f, "/peaks/start", start, "ms");
    data(f, "/peaks/end", end, "ms");
    data(f, "/peaks/coverage", coverage, "1");
    counts(f, "/peaks/counted", counted);
    data(f, "/peaks/main_time", main_t, "ms");
    data(f, "/peaks/main_value", main_v, "J");
    data(f, "/peaks/rise", rise, "J");
    counts(f, "/peaks/secondary_count", count);
    if (!s_period.empty()) {
        f.create_group("/peaks/secondary");
        counts(f, "/peaks/secondary/period", s_period);
        data(f, "/peaks/secondary/time", s_time, "ms");
        data(f, "/peaks/secondary/value", s_value, "J");
        data(f, "/peaks/secondary/prominence", s_prom, "1");
    }
}

void write_segregation(core::h5::File& f, const Analysis& a) {
    const SegregationSeries& s = a.segregation;
    const auto S = static_cast<hsize_t>(s.species), C = static_cast<hsize_t>(s.sections);
    core::h5::Group g = f.create_group("/segregation");
    g.set_attribute("species", a.species_names);
    g.set_attribute("large_species", a.species_names[s.large]);
    g.set_attribute("small_species", a.species_names[s.small]);
    g.set_attribute("section", a.sections.names[s.section]);
    put_int(g, "section_index", static_cast<std::int64_t>(s.section));
    g.set_attribute("bounds_source", a.sections.source);
    put_int(g, "periodic", a.sections.periodic ? 1 : 0);
    g.set_attribute("centre_source", s.centre_source.empty() ? "none" : s.centre_source);
    put_int(g, "frames_compared", static_cast<std::int64_t>(s.frames_compared));
    put_int(g, "frames_differing", static_cast<std::int64_t>(s.frames_differing));
    put(g, "largest_count_difference", s.largest_count_difference);
    core::h5::Dataset::write_strings(f, "/segregation/section_name", a.sections.names);
    std::vector<double> bounds;
    for (const auto& b : a.sections.bounds) bounds.insert(bounds.end(), {b[0], b[1]});
    data(f, "/segregation/section_bounds", {C, 2}, bounds, "mm");
    const auto nc = static_cast<hsize_t>(s.centre_time.size());
    data(f, "/segregation/centre_time", ms(s.centre_time), "ms");
    data(f, "/segregation/centre_of_mass_z", {nc, S}, s.centre_z, "mm");
    data(f, "/segregation/drift", s.drift, "mm/revolution");
    const auto F = static_cast<hsize_t>(s.time.size());
    data(f, "/segregation/time", ms(s.time), "ms");
    data(f, "/segregation/count", {F, C, S}, s.count, "1");
    data(f, "/segregation/number_ratio", s.number_ratio, "1");
    if (s.bidisperse) data(f, "/segregation/radial_index", {F, C}, s.radial_index, "1");
    if (F > 1) {
        data(f, "/segregation/entering", {F - 1, S}, s.entering, "1");
        data(f, "/segregation/leaving", {F - 1, S}, s.leaving, "1");
        put(g, "revolutions", s.revolutions);
    }
    if (!s.observed_number_ratio.empty()) {
        data(f, "/segregation/observed_time", ms(s.observed_time), "ms");
        data(f, "/segregation/observed_number_ratio", s.observed_number_ratio, "1");
    }
}

}  // namespace

void write_analysis_file(const std::string& path, const Analysis& a,
                         const std::string& provenance) {
    core::Hdf5Output out(path);
    core::h5::File& f = out.file();
    f.set_attribute("input", a.input);
    if (!provenance.empty()) f.set_attribute("provenance", provenance);
    if (!a.notes.empty()) f.set_attribute("notes", a.notes);
    write_energy(f, a);
    write_spectrum(f, a);
    write_fit(f, a);
    write_peaks(f, a);
    write_segregation(f, a);
    out.commit();
}

}  // namespace peptkit::sim_analysis
