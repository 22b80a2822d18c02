// How accurately the Birmingham method locates a tracer in synthetic data: the whole chain
// (track -> scanner model -> LORs -> Birmingham locations -> error against the track) for a
// tracer going round a circle at a given speed with a given activity.
//
// The circle (radius 40 mm by default) lies in a plane parallel to the heads of a two-head
// camera: the mid-plane through the centre of the field of view, or `plane_offset_mm` from it
// along the scanner's z axis (towards head 2 when positive), where the parallax of oblique
// photons shows. Each case simulates long enough to give about `locations` locations, and
// reports the distance of the locations from the track at their times (track_error.hpp): RMS
// 3D, and RMS and bias per axis (x, y across the faces, z between the heads). Used by `sim-tracer
// accuracy`, by scripts/bench-scanner-accuracy.sh and by the end-to-end tests.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "peptkit/core/track.hpp"
#include "peptkit/forward/scanner.hpp"
#include "peptkit/forward/simulator.hpp"
#include "peptkit/locate/birmingham.hpp"
#include "peptkit/studies/track_error.hpp"

namespace peptkit::studies {

struct AccuracyCase {
    double activity_mbq = 10.0;
    double speed_m_per_s = 1.0;  // = mm/ms
};

struct AccuracyOptions {
    double radius_mm = 40.0;
    double plane_offset_mm = 0.0;      // the circle's plane from the mid-plane (scanner z, mm)
    std::size_t locations = 300;       // aim for about this many locations per case
    double min_duration_ms = 1000.0;   // and simulate at least this long
    locate::BirminghamOptions locate;  // pept-locate's defaults: 200 LORs per sample, fopt 0.5
    std::uint64_t seed = 1;
};

struct AccuracyResult {
    AccuracyCase c;
    double duration_ms = 0.0;
    double lor_rate_per_s = 0.0;
    double sample_ms = 0.0;     // time span of one sample of LORs
    studies::TrackError error;  // locations against the track
};

// A circle of radius r (mm) about the origin in the x-y plane, `speed` mm/ms, sampled every
// `step_ms` ms over [0, duration_ms].
core::TrackSamples circle_track(double radius_mm, double speed_mm_per_ms, double duration_ms,
                                double step_ms = 0.1);

// Runs one case (the scanner's default placement: the circle's centre at the FOV centre).
AccuracyResult run_accuracy_case(const forward::Scanner& scanner, const AccuracyCase& c,
                                 const AccuracyOptions& options);

// Runs every case of the study: each speed, and for each speed every activity, in the order
// given (the order of the report's rows, accuracy_report.hpp). Throws ParameterError if
// either list is empty.
// The provenance of a study's table and figure: the scanner, the cases and the settings.
std::string accuracy_provenance(const forward::Scanner& scanner,
                                std::span<const double> activities_mbq,
                                std::span<const double> speeds_m_per_s,
                                const AccuracyOptions& options);

std::vector<AccuracyResult> run_accuracy_study(const forward::Scanner& scanner,
                                               std::span<const double> activities_mbq,
                                               std::span<const double> speeds_m_per_s,
                                               const AccuracyOptions& options);

}  // namespace peptkit::studies
