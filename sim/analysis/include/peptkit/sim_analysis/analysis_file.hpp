// The HDF5 file of `sim-tracer analyse -o OUT.h5` (docs/analysis.md, "Output"), written under a
// temporary name and renamed when complete (core's hdf5_output.hpp). Times in ms, lengths in mm,
// energies in J, angles in rad, frequencies in Hz and in units of f_rot; every dataset has a
// `unit` attribute ("1": a pure number) and every scalar attribute with a unit a string
// attribute NAME_unit beside it.
//
//   /                 attributes input (the run's file), provenance (the program, its version,
//                     the input and every choice), notes (strings, when there are any)
//   /energy           time (K) ms, value (K) J: E(t) from t = start; attributes source,
//                     translational, start, mean, std_over_mean
//   /energy/revolution  index, start, end, coverage, samples, mean, min, max, max_over_min,
//                     std_over_mean (R): per revolution
//   /spectrum         frequency (M/2+1) Hz, frequency_f_rot, power (J2 Hz-1); attributes window,
//                     detrend, samples, padded, sample_interval, f_rot, omega, resolution_f_rot,
//                     search_floor_f_rot, dominant_frequency, dominant_frequency_f_rot
//   /fit              attributes order, order_source, model, and when fitted amplitude,
//                     amplitude_error, theta_0, theta_0_error, correlation, rms, samples,
//                     iterations, converged; dataset model (K) J (the model at E's times);
//                     /fit/revolution: index, coverage, samples, amplitude, amplitude_error,
//                     theta_0, theta_0_error, correlation, rms (R; NaN where not fitted)
//   /peaks            per period (P): start, end, coverage, counted, main_time, main_value, rise,
//                     secondary_count; /peaks/secondary: period, time, value, prominence (one
//                     row per secondary maximum); attributes prominence_threshold,
//                     first_ratio_threshold, counted_periods, periods_with_secondary,
//                     secondary_present, first_ratio, first_markedly_higher
//   /segregation      section_name (C), section_bounds (C, 2) mm; centre_time, centre_of_mass_z
//                     (., S) mm, drift (S) mm/revolution; from the snapshots time (F),
//                     count (F, C, S), number_ratio (F), radial_index (F, C); from the
//                     observables observed_time (K), observed_number_ratio (K); attributes
//                     species, large_species, small_species, section, section_index,
//                     bounds_source, periodic, centre_source, frames_compared,
//                     frames_differing, largest_count_difference
// A dataset with nothing to hold (no snapshots, one species, no fit) is left out.
#pragma once

#include <string>

#include "peptkit/sim_analysis/analysis_run.hpp"

namespace peptkit::sim_analysis {

// Throws OutputError naming `path` if it cannot be written.
void write_analysis_file(const std::string& path, const Analysis& a, const std::string& provenance);

}  // namespace peptkit::sim_analysis
