// Synthetic `sim-tracer run` outputs for the analysis tests (test_sim_analysis_*.cpp): every
// dataset given by the test, so the truth is known.
//
//   write_run_file_new_layout: written here with the core's HDF5 classes, in the layout of the
//     observables' additions (docs/analysis.md, "Input"): /observables/kinetic_energy and
//     /observables/kinetic_energy_translational, /parameters/section_name and section_bounds;
//   write_run_file_old_layout: written by the simulation's own H5MD writer (h5md_file.hpp), as
//     files made before those additions are: the total kinetic energy only, no section names.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/sim/h5md_file.hpp"
#include "peptkit/sim/units.hpp"

namespace peptkit::testing {

struct SyntheticRun {
    std::string scenario;  // a valid scenario's text (/parameters attribute scenario)
    std::vector<std::string> species_names;
    std::vector<double> species_diameter_mm;
    std::vector<std::string> section_names;  // new layout only
    std::vector<double> section_bounds_mm;   // (C, 2), new layout only
    // Observables, K records.
    std::vector<double> time_ms;
    std::vector<std::int64_t> step;
    std::vector<double> energy_total, energy_translational;  // J; translational: new layout only
    std::vector<double> section_count;                       // (K, C, S); empty: none
    std::vector<double> centre_of_mass_mm;                   // (K, S, 3); empty: none
    // Snapshots, F frames of N particles; empty: none.
    std::vector<double> snapshot_time_ms;
    std::vector<std::int64_t> snapshot_step;
    std::vector<std::int32_t> species;  // (N)
    std::vector<double> diameter_mm;    // (N)
    std::vector<double> position_mm;    // (F, N, 3)
    std::size_t sections() const { return section_names.size(); }
};

namespace synthetic_detail {

inline void series(core::h5::File& f, const std::string& group, const std::vector<hsize_t>& row,
                   const std::vector<double>& value, const std::vector<double>& time_ms,
                   const std::vector<std::int64_t>& step, const std::string& unit) {
    std::vector<hsize_t> shape{static_cast<hsize_t>(time_ms.size())};
    shape.insert(shape.end(), row.begin(), row.end());
    core::h5::Dataset v = core::h5::Dataset::write(f, group + "/value", shape, value);
    if (!unit.empty()) v.set_attribute("unit", unit);
    core::h5::Dataset t = core::h5::Dataset::write(f, group + "/time", {shape[0]}, time_ms);
    t.set_attribute("unit", "ms");
    core::h5::Dataset::write(f, group + "/step", {shape[0]}, step);
}

}  // namespace synthetic_detail

inline void write_run_file_new_layout(const std::string& path, const SyntheticRun& r) {
    using synthetic_detail::series;
    core::h5::File f = core::h5::File::create(path);
    {
        core::h5::Group g = f.create_group("/h5md");
        g.set_attribute("version", std::vector<std::int32_t>{1, 1});
        core::h5::Group p = f.create_group("/parameters");
        p.set_attribute("scenario", r.scenario);
        core::h5::Dataset::write_strings(f, "/parameters/species_name", r.species_names);
        core::h5::Dataset d =
            core::h5::Dataset::write(f, "/parameters/species_diameter",
                                     {r.species_diameter_mm.size()}, r.species_diameter_mm);
        d.set_attribute("unit", "mm");
        core::h5::Dataset::write_strings(f, "/parameters/section_name", r.section_names);
        core::h5::Dataset b = core::h5::Dataset::write(f, "/parameters/section_bounds",
                                                       {r.sections(), 2}, r.section_bounds_mm);
        b.set_attribute("unit", "mm");
        const hsize_t s = r.species_names.size(), c = r.sections();
        series(f, "/observables/kinetic_energy", {}, r.energy_total, r.time_ms, r.step, "J");
        series(f, "/observables/kinetic_energy_translational", {}, r.energy_translational,
               r.time_ms, r.step, "J");
        if (!r.section_count.empty())
            series(f, "/observables/section_count", {c, s}, r.section_count, r.time_ms, r.step, "");
        if (!r.centre_of_mass_mm.empty())
            series(f, "/observables/centre_of_mass", {s, 3}, r.centre_of_mass_mm, r.time_ms, r.step,
                   "mm");
        if (!r.snapshot_time_ms.empty()) {
            const hsize_t n = r.species.size();
            series(f, "/particles/all/position", {n, 3}, r.position_mm, r.snapshot_time_ms,
                   r.snapshot_step, "mm");
            core::h5::Dataset::write(f, "/particles/all/species", {n}, r.species);
            core::h5::Dataset dd =
                core::h5::Dataset::write(f, "/particles/all/diameter", {n}, r.diameter_mm);
            dd.set_attribute("unit", "mm");
        }
    }
    f.close();
}

inline void write_run_file_old_layout(const std::string& path, const SyntheticRun& r) {
    sim::H5mdFile out(path, "test");
    const std::size_t n = r.species.size();
    if (!r.snapshot_time_ms.empty()) {
        sim::H5mdParticles all;
        all.species = r.species;
        for (double d : r.diameter_mm) all.diameter_m.push_back(d * 1e-3);
        out.add_particles("all", all);
    }
    std::vector<double> diameter_m;
    for (double d : r.species_diameter_mm) diameter_m.push_back(d * 1e-3);
    out.set_parameters(r.species_names, diameter_m, r.scenario);
    const hsize_t s = r.species_names.size();
    const hsize_t c = r.section_count.empty() ? 0 : r.section_count.size() / r.time_ms.size() / s;
    auto& energy = out.add_series("/observables/kinetic_energy", {}, "J", 1.0);
    sim::H5mdSeries* count =
        c > 0 ? &out.add_series("/observables/section_count", {c, s}, "", 1.0) : nullptr;
    for (std::size_t k = 0; k < r.time_ms.size(); ++k) {
        energy.append(r.step[k], r.time_ms[k] * 1e-3, std::vector<double>{r.energy_total[k]});
        if (count != nullptr) {
            count->append(r.step[k], r.time_ms[k] * 1e-3,
                          std::vector<double>(r.section_count.begin() + k * c * s,
                                              r.section_count.begin() + (k + 1) * c * s));
        }
    }
    if (!r.snapshot_time_ms.empty()) {
        auto& pos = out.add_series("/particles/all/position", {n, 3}, "mm", sim::mm_per_m);
        for (std::size_t f = 0; f < r.snapshot_time_ms.size(); ++f) {
            std::vector<double> x;
            for (std::size_t j = 0; j < 3 * n; ++j)
                x.push_back(r.position_mm[f * 3 * n + j] * 1e-3);
            pos.append(r.snapshot_step[f], r.snapshot_time_ms[f] * 1e-3, x);
        }
    }
    out.commit();
}

// A small composite drum (pentagon and pentagram sections of 8 mm, 4 and 2.5 mm beads, omega =
// 2 pi rad/s: a revolution in 1 s) whose every number is known:
//   E(t): translational A / cos^2(phi) with n = 5, A = 1e-4 J, theta_0 = 0.2 rad, every 10 ms
//     for 2 s; the total 1.4 times that (the beads' rotation);
//   6 large beads of 3.8 to 4.3 mm at 10 mm from the axis moving along z at -2 mm/s from
//     z0 = -3 .. 7 mm, and 10 small beads of 2.5 mm at 5 mm, fixed at z = -7.5 .. 6 mm;
//   snapshots every 100 ms (steps of 10 us), the counts per section every 10 ms.
// In the new layout the sections are named pentagon (z in [-8, 0) mm) and pentagram ([0, 8)),
// as the Letter places them; in the old one they are the scenario's, section0 (the pentagon)
// from z = 0 and section1 from 8 mm, and every z is 8 mm higher, so that each bead is in the
// section of the same index.
struct CompositeTruth {
    static constexpr double omega = 2 * std::numbers::pi, amplitude = 1e-4, theta0 = 0.2;
    static constexpr double speed = -2.0;  // mm/s, the large beads along z
    static constexpr int large = 6, small = 10;
    static double large_diameter(int i) { return 3.8 + 0.1 * i; }
    static double large_z0(int i) { return -3.0 + 2.0 * i; }
    static double small_z(int i) { return -7.5 + 1.5 * i; }
};

inline const char* composite_scenario() {
    return R"([drum]
omega = 6.283185307179586
rotation = "gravity"
axial = "walls"
[[drum.section]]
shape = "polygon"
n = 5
circumradius = 0.025
width = 0.008
[[drum.section]]
shape = "star"
n = 5
m = 2
circumradius = 0.025
width = 0.008
[particles]
fill = 0.5
[[particles.species]]
name = "large"
diameter = 0.004
volume_fraction = 0.5
[[particles.species]]
name = "small"
diameter = 0.0025
volume_fraction = 0.5
[contact]
contact_time = 1.0e-3
[run]
settle = 0.3
duration = 2.0
dt = 1.0e-5
[output]
snapshot_interval = 0.1
observable_interval = 0.01
)";
}

inline SyntheticRun composite_run(bool new_layout) {
    using T = CompositeTruth;
    const double pi = std::numbers::pi, shift = new_layout ? 0.0 : 8.0;
    SyntheticRun r;
    r.scenario = composite_scenario();
    r.species_names = {"large", "small"};
    r.species_diameter_mm = {4.0, 2.5};
    r.section_names = {"pentagon", "pentagram"};
    r.section_bounds_mm = {-8.0, 0.0, 0.0, 8.0};
    const int n = T::large + T::small;
    for (int i = 0; i < n; ++i) {
        r.species.push_back(i < T::large ? 0 : 1);
        r.diameter_mm.push_back(i < T::large ? T::large_diameter(i) : 2.5);
    }
    // Positions at time t (s), mm.
    const auto positions = [&](double t) {
        std::vector<double> x;
        for (int i = 0; i < n; ++i) {
            const bool big = i < T::large;
            const double a = 0.7 * i, radius = big ? 10.0 : 5.0;
            const double z = big ? T::large_z0(i) + T::speed * t : T::small_z(i - T::large);
            x.insert(x.end(), {radius * std::cos(a), radius * std::sin(a), z + shift});
        }
        return x;
    };
    for (int k = 0; k <= 200; ++k) {
        const double t = 0.01 * k;
        r.time_ms.push_back(10.0 * k);
        r.step.push_back(1000 * k);
        double phi = std::fmod(T::omega * t - T::theta0 + pi / 5, 2 * pi / 5);
        if (phi < 0) phi += 2 * pi / 5;
        phi -= pi / 5;
        const double e = T::amplitude / std::pow(std::cos(phi), 2);
        r.energy_translational.push_back(e);
        r.energy_total.push_back(1.4 * e);
        // Counts by z: below 0 (8 mm in the old layout) the first section.
        const std::vector<double> x = positions(t);
        std::vector<double> count(4, 0.0);
        for (int i = 0; i < n; ++i) {
            const int c = x[3 * i + 2] - shift < 0.0 ? 0 : 1;
            count[2 * c + (i < T::large ? 0 : 1)] += 1.0;
        }
        r.section_count.insert(r.section_count.end(), count.begin(), count.end());
        if (k % 10 == 0) {
            r.snapshot_time_ms.push_back(10.0 * k);
            r.snapshot_step.push_back(1000 * k);
            r.position_mm.insert(r.position_mm.end(), x.begin(), x.end());
        }
    }
    return r;
}

}  // namespace peptkit::testing
