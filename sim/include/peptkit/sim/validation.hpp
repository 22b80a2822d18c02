// The validation study of the DEM (dem.hpp): the engine against closed-form answers, the
// MFiX-DEM verification cases DEM-01..06 (Garg et al. 2012, docs/dem.md), with the time series
// behind each comparison and a Markdown table (`sim-tracer validate`, docs/dem.md, "Validation";
// the figures are drawn from these series by sim/figures, validation_charts.hpp).
//
// The closed forms. A normal contact: normal_contact_solution.hpp. Sliding to rolling (a sphere
// launched at v0 without spin on a floor of friction mu): v(t) = v0 - mu g t, w r(t) = 5/2 mu g t
// until they meet at t_roll = 2/7 v0 / (mu g), at v = w r = 5/7 v0. Free fall: y = y0 - g t^2 / 2,
// v = -g t. An elastic frictionless gas (e = 1, mu = 0): kinetic plus spring energy, sum 1/2 m v^2
// + sum 1/2 k_n delta^2, is conserved. Two spheres colliding: momentum is conserved and the
// relative speed rebounds as the reduced-mass oscillator's.
//
// The cases run with Dem<BoxWalls> (box_walls.hpp); the bounce is also run off a face of the
// Letter's pentagon, as the analytic drum (SectionDrum) and as its triangle mesh (MeshWalls of
// drum_mesh(): the sphere lands on the diagonal seam of the face's two triangles, where the
// contact must be counted once). Glass spheres (2500 kg/m^3) of 2 mm radius; t_c = 1e-4 s and
// dt = t_c / 1000 for the bounces (t_c / 100 for the gas, t_c = 5e-4 s and dt = t_c / 50 for
// rolling). Single threaded or not, the results are the same (dem.hpp).
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <string>
#include <vector>

namespace peptkit::sim {

// One comparison: for a curve, expected and simulated are its peaks and the relative error is
// the largest deviation over the curve divided by the expected peak.
struct ValidationRow {
    std::string name;  // what, with its unit: "free fall, 0.3 s: height (m)"
    double expected = 0.0, simulated = 0.0;
    double relative_error = 0.0;
};

// A time series: the simulation at each recorded step and the closed form at the same times.
struct ValidationSeries {
    std::vector<double> t;  // s
    std::vector<double> simulated, expected;
};

struct DemValidation {
    std::vector<ValidationRow> rows;
    // (a) the bounce at e = 0.8 off the box floor, the pentagon face and its mesh: overlap (m)
    // and normal force (N) against time from the first touch; the force's closed form.
    ValidationSeries overlap_box, overlap_pentagon, overlap_mesh, force_box;
    // The rebound speed ratio against e: simulated for each wall, the closed form.
    std::vector<double> restitution;  // e of the simulated points
    std::vector<double> ratio_box, ratio_pentagon, ratio_mesh;
    std::vector<double> closed_form_e, closed_form_ratio;  // a fine curve
    // (b) sliding to rolling: v (m/s) and w r (m/s) against time.
    ValidationSeries rolling_v, rolling_wr;
    double rolling_v0 = 0.0, rolling_time = 0.0;  // m/s; t_roll, s
    // (c) the elastic gas: (E - E0) / E0 against time (expected: 0).
    ValidationSeries energy;
    // (d) free fall: the height (m) against time.
    ValidationSeries fall;
    // (e) the head-on collision: each sphere's velocity (m/s) along the line of centres.
    ValidationSeries collision_first, collision_second;
    // The settings the closed forms need: the bounces' contact time (s), restitution and
    // impact speed (m/s); the sphere's mass (kg); the free fall's start height (m) and g (m/s^2).
    double bounce_contact_time = 0.0, bounce_restitution = 0.0, bounce_speed = 0.0;
    double sphere_mass = 0.0;
    double fall_height = 0.0, gravity = 0.0;
};

// Runs every case (about a second on one thread).
DemValidation run_dem_validation();

// The Markdown table: case, expected, simulated, relative error.
std::string dem_validation_table(const DemValidation& v);

// The provenance of the table and figures: the program and the settings of the cases.
std::string dem_validation_provenance();

}  // namespace peptkit::sim
