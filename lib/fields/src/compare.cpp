// Two fields files on A's grid: difference maps and per-field statistics (compare.hpp).
#include "peptkit/fields/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/quoted_text.hpp"
#include "peptkit/fields/resample.hpp"

namespace peptkit::fields {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// L1, L2, r and N of b against a, over the entries `stride` apart from `first` where both are
// finite.
FieldDifference statistics(const std::string& field, const std::string& unit,
                           const std::vector<double>& a, const std::vector<double>& b,
                           std::size_t first = 0, std::size_t stride = 1) {
    FieldDifference r{field, unit, nan, nan, nan, 0};
    double sum_a = 0.0, sum_b = 0.0;
    for (std::size_t i = first; i < a.size(); i += stride) {
        if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
        sum_a += a[i];
        sum_b += b[i];
        ++r.cells;
    }
    if (r.cells == 0) return r;
    const double n = static_cast<double>(r.cells);
    const double mean_a = sum_a / n, mean_b = sum_b / n;
    double abs = 0.0, sq = 0.0, saa = 0.0, sbb = 0.0, sab = 0.0;
    for (std::size_t i = first; i < a.size(); i += stride) {
        if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
        const double d = b[i] - a[i], da = a[i] - mean_a, db = b[i] - mean_b;
        abs += std::abs(d);
        sq += d * d;
        saa += da * da;
        sbb += db * db;
        sab += da * db;
    }
    r.l1 = abs / n;
    r.l2 = std::sqrt(sq / n);
    r.correlation = saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : nan;
    return r;
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) d[i] = b[i] - a[i];
    return d;
}

class Comparer {
  public:
    Comparer(Comparison& c) : c_(c) {}

    // Compares the sets a and b (b already on a's grid) under the name `prefix`; returns the
    // difference set.
    FieldSet compare(const std::string& prefix, const FieldSet& a, const FieldSet& b) {
        FieldSet d;
        d.grid = a.grid;
        d.outside_fraction = b.outside_fraction - a.outside_fraction;
        d.occupancy = difference(a.occupancy, b.occupancy);
        add(statistics(prefix + "/occupancy", "1", a.occupancy, b.occupancy));
        if (both(prefix + "/velocity", a.velocity, b.velocity)) {
            d.velocity = difference(a.velocity, b.velocity);
            for (std::size_t comp = 0; comp < 3; ++comp) {
                add(statistics(prefix + "/velocity/" + "xyz"[comp], "mm ms-1", a.velocity,
                               b.velocity, comp, 3));
            }
        }
        if (both(prefix + "/speed", a.speed, b.speed)) {
            d.speed = difference(a.speed, b.speed);
            add(statistics(prefix + "/speed", "mm ms-1", a.speed, b.speed));
        }
        if (both(prefix + "/phi_small", a.phi_small, b.phi_small)) {
            d.phi_small = difference(a.phi_small, b.phi_small);
            add(statistics(prefix + "/phi_small", "1", a.phi_small, b.phi_small));
        }
        for (std::size_t i = 0; i < a.species_occupancy.size(); ++i) {
            const std::string& name = a.species_names[i];
            const std::string field = prefix + "/species/" + name + "/occupancy";
            const auto it = std::find(b.species_names.begin(), b.species_names.end(), name);
            const auto j = static_cast<std::size_t>(it - b.species_names.begin());
            if (j >= b.species_occupancy.size()) {
                note(field + ": only in " + c_.a_name + ", not compared");
                continue;
            }
            d.species_names.push_back(name);
            d.species_occupancy.push_back(
                difference(a.species_occupancy[i], b.species_occupancy[j]));
            add(statistics(field, "1", a.species_occupancy[i], b.species_occupancy[j]));
        }
        for (std::size_t j = 0; j < b.species_occupancy.size(); ++j) {
            const std::string& name = b.species_names[j];
            const auto it = std::find(a.species_names.begin(), a.species_names.end(), name);
            if (static_cast<std::size_t>(it - a.species_names.begin()) >=
                a.species_occupancy.size()) {
                note(prefix + "/species/" + name + "/occupancy: only in " + c_.b_name +
                     ", not compared");
            }
        }
        return d;
    }

    // The projections or profiles (`what`) that both files have, B's on A's grids.
    void compare_all(const std::string& what, const std::map<std::string, FieldSet>& a,
                     const std::map<std::string, FieldSet>& b,
                     std::map<std::string, FieldSet>& out) {
        for (const auto& [key, pa] : a) {
            const auto it = b.find(key);
            if (it == b.end()) {
                note(what + "/" + key + ": only in " + c_.a_name + ", not compared");
                continue;
            }
            std::array<bool, 3> whole{};
            for (int axis = 0; axis < 3; ++axis)
                whole[axis] = pa.grid.shape[axis] == 1 && it->second.grid.shape[axis] == 1;
            const FieldSet pb =
                pa.grid == it->second.grid ? it->second : resample(it->second, pa.grid, whole);
            out[key] = compare(what + "/" + key, pa, pb);
        }
        for (const auto& [key, pb] : b) {
            if (!a.count(key)) note(what + "/" + key + ": only in " + c_.b_name + ", not compared");
        }
    }

  private:
    bool both(const std::string& field, const std::vector<double>& a,
              const std::vector<double>& b) {
        if (!a.empty() && !b.empty()) return true;
        if (!a.empty()) note(field + ": only in " + c_.a_name + ", not compared");
        if (!b.empty()) note(field + ": only in " + c_.b_name + ", not compared");
        return false;
    }
    void add(FieldDifference r) { c_.fields.push_back(std::move(r)); }
    void note(std::string text) { c_.notes.push_back(std::move(text)); }

    Comparison& c_;
};

std::string padded(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

std::string right(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

}  // namespace

Comparison compare_fields(const FieldsFile& a, const FieldsFile& b, const std::string& a_name,
                          const std::string& b_name) {
    Comparison c;
    c.a_name = a_name;
    c.b_name = b_name;
    c.weights = std::string("A: ") + weight_kind_name(a.kind) + ", B: " + weight_kind_name(b.kind);
    c.resampled = !(a.fields.grid == b.fields.grid);
    c.method = c.resampled ? "B resampled onto A's grid (occupancy conservatively by overlap "
                             "volume, velocity, speed and phi_small as overlap-volume means)"
                           : "equal grids, compared cell by cell";
    if (a.kind != b.kind) {
        c.notes.push_back("the weights differ (" + c.weights +
                          "): the occupancies are fractions of different totals");
    }
    Comparer comparer(c);
    const FieldSet b_on_a = c.resampled ? resample(b.fields, a.fields.grid) : b.fields;
    c.difference.fields = comparer.compare("fields", a.fields, b_on_a);
    if (c.fields.front().cells == 0) {
        // Equal grids always overlap: then every cell is empty (NaN) in one file or the other.
        throw core::InputError::in_file(
            b_name, c.resampled
                        ? "its grid does not overlap the grid of " + a_name + ": nothing to compare"
                        : "no cell has a value in both it and " + a_name +
                              " (their grids are equal, but every cell of one is empty, NaN: "
                              "a run that binned nothing?): nothing to compare");
    }
    comparer.compare_all("projections", a.projections, b.projections, c.difference.projections);
    comparer.compare_all("profiles", a.profiles, b.profiles, c.difference.profiles);
    c.difference.kind = a.kind;
    return c;
}

Comparison compare_files(const std::string& a_path, const std::string& b_path) {
    return compare_fields(read_fields_file(a_path), read_fields_file(b_path), a_path, b_path);
}

void write_comparison(const std::string& path, const Comparison& c, const std::string& provenance) {
    core::Hdf5Output out(path);
    core::h5::File& f = out.file();
    FieldsFile d = c.difference;
    d.provenance = provenance;
    write_fields(f, d);
    core::h5::Group g = f.create_group("/comparison");
    g.set_attribute("a", c.a_name);
    g.set_attribute("b", c.b_name);
    g.set_attribute("method", c.method);
    g.set_attribute("weights", c.weights);
    g.set_attribute("resampled",
                    std::vector<std::int8_t>{c.resampled ? std::int8_t{1} : std::int8_t{0}});
    g.close();
    const hsize_t n = c.fields.size();
    std::vector<std::string> names, units;
    std::vector<double> l1, l2, r;
    std::vector<std::uint64_t> cells;
    for (const FieldDifference& x : c.fields) {
        names.push_back(x.field);
        units.push_back(x.unit);
        l1.push_back(x.l1);
        l2.push_back(x.l2);
        r.push_back(x.correlation);
        cells.push_back(x.cells);
    }
    core::h5::Dataset::write_strings(f, "/comparison/field", names).close();
    core::h5::Dataset::write_strings(f, "/comparison/unit", units).close();
    core::h5::Dataset::write(f, "/comparison/l1", {n}, l1).close();
    core::h5::Dataset::write(f, "/comparison/l2", {n}, l2).close();
    core::h5::Dataset::write(f, "/comparison/correlation", {n}, r).close();
    core::h5::Dataset::write(f, "/comparison/cells", {n}, cells).close();
    if (!c.notes.empty()) core::h5::Dataset::write_strings(f, "/comparison/notes", c.notes).close();
    out.commit();
}

Comparison read_comparison(const std::string& path) {
    const core::h5::File f = core::h5::File::open(path);
    Comparison c;
    c.difference = read_fields(f);
    const core::h5::Group g = f.open_group("/comparison");
    c.a_name = g.string_attribute("a");
    c.b_name = g.string_attribute("b");
    c.method = g.string_attribute("method");
    c.weights = g.string_attribute("weights");
    const auto names = core::h5::Dataset::open(f, "/comparison/field").read_strings();
    const auto units = core::h5::Dataset::open(f, "/comparison/unit").read_strings();
    auto column = [&](const std::string& name) {
        core::h5::Dataset d = core::h5::Dataset::open(f, "/comparison/" + name);
        if (d.rank() != 1 || d.rows() != names.size()) {
            throw core::InputError::in_file(path, "/comparison/" + name + ": expected " +
                                                      std::to_string(names.size()) +
                                                      " values, found " + d.shape_text());
        }
        return d;
    };
    if (units.size() != names.size()) column("unit");
    const auto l1 = column("l1").read_all<double>();
    const auto l2 = column("l2").read_all<double>();
    const auto r = column("correlation").read_all<double>();
    const auto cells = column("cells").read_all<std::uint64_t>();
    for (std::size_t i = 0; i < names.size(); ++i)
        c.fields.push_back({names[i], units[i], l1[i], l2[i], r[i], cells[i]});
    if (f.has("/comparison/notes"))
        c.notes = core::h5::Dataset::open(f, "/comparison/notes").read_strings();
    const auto resampled = g.numeric_attribute<std::int8_t>("resampled");
    c.resampled = !resampled.empty() && resampled[0] != 0;
    return c;
}

std::string comparison_report(const Comparison& c) {
    std::string out = "A: " + c.a_name + "\nB: " + c.b_name + "\n" + c.method + "\n" +
                      "L1: mean |B - A|, L2: RMS of B - A, correlation: Pearson's r, over the " +
                      "cells where both are finite\n";
    // The field names hold species names from the files: escaped, never raw terminal escape
    // sequences (quoted_text.hpp); so are the notes, which name species and fields.
    std::vector<std::string> names;
    std::size_t width = 5;
    for (const auto& x : c.fields) {
        names.push_back(core::quoted_text(x.field, 200));
        width = std::max(width, names.back().size());
    }
    out += padded("field", width) + right("cells", 10) + right("L1", 13) + right("L2", 13) +
           right("correlation", 13) + "  unit\n";
    for (std::size_t i = 0; i < c.fields.size(); ++i) {
        const auto& x = c.fields[i];
        out += padded(names[i], width) + right(std::to_string(x.cells), 10) +
               right(core::format_g(x.l1, 5), 13) + right(core::format_g(x.l2, 5), 13) +
               right(core::format_g(x.correlation, 6), 13) + "  " + x.unit + "\n";
    }
    for (const auto& n : c.notes) out += "note: " + core::quoted_text(n, 400) + "\n";
    return out;
}

}  // namespace peptkit::fields
