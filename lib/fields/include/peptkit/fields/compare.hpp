// `pept-fields compare A.h5 B.h5`: two fields files (experiment and simulation, two
// simulations, a tracer and the snapshots) side by side on A's grid.
//
// When the two 3D grids are equal the fields are compared cell by cell; otherwise B is first
// moved onto A's grid (resample.hpp: occupancies conservatively by overlap volume, velocity,
// speed and phi_small as overlap-volume weighted means). Projections and profiles present in
// both files are compared the same way on A's projection and profile grids (the summed axis
// taken whole). The difference maps are B - A. Per field (each velocity component apart), over
// the N cells where both A and B are finite:
//   L1 = (1/N) sum |B - A|,   L2 = sqrt((1/N) sum (B - A)^2)   (in the field's unit),
//   correlation = Pearson's r = sum (A - mean A)(B - mean B) /
//                               sqrt(sum (A - mean A)^2 sum (B - mean B)^2),
// NaN when N = 0 or either side is constant. A field (or species, projection, profile) that
// only one file has is left out, and a note says so.
//
// DIFF.h5 has the layout of a fields file (fields_file.hpp: /grid, /fields, /projections,
// /profiles, /xdmf) holding the difference maps on A's grid, and a group /comparison:
//   attributes a, b (the two files' names), method (how B met A's grid, in words), resampled
//   (int8, 1 when B was resampled), weights ("A: ..., B: ...", each file's weight kind);
//   datasets field (strings: "fields/occupancy", "fields/velocity/x", "profiles/z/phi_small",
//   ...), unit (strings), l1, l2, correlation (float64), cells (uint64): one entry per field,
//   in the same order; notes (strings), when there are any.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "peptkit/fields/fields_file.hpp"

namespace peptkit::fields {

// One field of B against A.
struct FieldDifference {
    std::string field;  // "fields/occupancy", "fields/velocity/x", "projections/zy/speed", ...
    std::string unit;   // of l1 and l2: "1" or "mm ms-1"
    double l1 = 0.0;    // mean |B - A|
    double l2 = 0.0;    // root mean square of B - A
    double correlation = 0.0;  // Pearson's r of A and B
    std::size_t cells = 0;     // cells where both are finite
};

struct Comparison {
    std::string a_name, b_name;  // the files (as the user named them)
    bool resampled = false;      // B's 3D grid differed from A's and was resampled
    std::string method;          // how B met A's grid, in words
    std::string weights;         // "A: tracer_time, B: solid_volume"
    FieldsFile difference;       // B - A on A's grids (no indices)
    std::vector<FieldDifference> fields;
    std::vector<std::string> notes;  // what was not compared, and why
};

// Compares B with A. Throws InputError (naming B) if B's grid does not overlap A's at all.
Comparison compare_fields(const FieldsFile& a, const FieldsFile& b, const std::string& a_name,
                          const std::string& b_name);
// Reads both files (read_fields_file) and compares them.
Comparison compare_files(const std::string& a_path, const std::string& b_path);

// Writes DIFF.h5 (atomically; `provenance` on /fields/occupancy as in a fields file).
void write_comparison(const std::string& path, const Comparison& c,
                      const std::string& provenance = {});
// Reads DIFF.h5 back (the difference maps and /comparison).
Comparison read_comparison(const std::string& path);

// The comparison as a table for the terminal: the files, the method, one line per field
// (cells, L1, L2, correlation, unit) and the notes.
std::string comparison_report(const Comparison& c);

}  // namespace peptkit::fields
