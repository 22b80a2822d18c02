// LIGGGHTS / LAMMPS `dump custom` frames, SI converted to mm, ms, mm/ms (liggghts_dump.hpp).
#include "peptkit/core/liggghts_dump.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "peptkit/core/csv_header.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/quoted_text.hpp"
#include "peptkit/core/resource_limits.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::core {

namespace {

constexpr double mm_per_m = 1e3;
constexpr double ms_per_s = 1e3;
// Integers stored in doubles are exact up to 2^53.
constexpr double max_exact_integer = 9007199254740992.0;

// The text after "ITEM:" of a section line, trimmed; empty if the line is not one.
std::string_view item_name(std::string_view line) {
    const std::string_view s = trim(line);
    if (!s.starts_with("ITEM:")) return {};
    return trim(s.substr(5));
}

bool parse_integer(std::string_view text, std::int64_t& out) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end && !text.empty();
}

std::string shown(std::string_view text) {
    std::string s = quoted_text(text.substr(0, 80));
    if (text.size() > 80) s += "...";
    return "'" + s + "'";
}

}  // namespace

void DumpFrame::clear() {
    step = 0;
    t = 0.0;
    box_lo = {};
    box_hi = {};
    id.clear();
    type.clear();
    diameter.clear();
    x.clear();
    y.clear();
    z.clear();
    vx.clear();
    vy.clear();
    vz.clear();
    has_diameter = false;
    has_velocity = false;
}

std::ptrdiff_t DumpFrame::find(std::int64_t particle_id) const {
    const auto it = std::find(id.begin(), id.end(), particle_id);
    return it == id.end() ? -1 : it - id.begin();
}

LiggghtsDumpReader::LiggghtsDumpReader(const std::string& path, const LiggghtsDumpOptions& options)
    : options_(options) {
    check_options();
    lines_ = std::make_unique<TextLines>(path);
}

LiggghtsDumpReader::LiggghtsDumpReader(std::string name, std::string_view contents,
                                       const LiggghtsDumpOptions& options)
    : options_(options) {
    check_options();
    lines_ = std::make_unique<TextLines>(std::move(name), contents);
}

LiggghtsDumpReader::~LiggghtsDumpReader() = default;

void LiggghtsDumpReader::check_options() const {
    if (options_.timestep_s && !(std::isfinite(*options_.timestep_s) && *options_.timestep_s > 0)) {
        throw ParameterError("the dump's timestep must be a positive number of seconds, not " +
                             format_g(*options_.timestep_s));
    }
}

std::uint64_t LiggghtsDumpReader::done() const {
    return lines_->bytes_done();
}
std::uint64_t LiggghtsDumpReader::total() const {
    return lines_->bytes_total();
}
const std::string& LiggghtsDumpReader::name() const {
    return lines_->name();
}

void LiggghtsDumpReader::fail(const std::string& what) const {
    throw InputError::at_line(lines_->name(), lines_->line_number(), what);
}

void LiggghtsDumpReader::fail_at_end(const std::string& expected) const {
    throw InputError::at_line(
        lines_->name(), lines_->line_number(),
        "the file ends here, inside a frame: expected " + expected + " (a truncated dump?)");
}

double LiggghtsDumpReader::read_time() {
    const std::string_view line = next_line("the time after 'ITEM: TIME'");
    double v = 0.0;
    const FieldParse p = parse_number_fields(line, std::span<double>(&v, 1));
    if (p.status != FieldStatus::ok || p.count != 1) {
        fail("expected the time (s), found " + shown(line));
    }
    return v;
}

void LiggghtsDumpReader::read_units() {
    const std::string_view line = next_line("the units after 'ITEM: UNITS'");
    if (trim(line) != "si") {
        fail("units " + shown(trim(line)) +
             ": only SI dumps (`units si`) are read, their lengths in m");
    }
}

std::string_view LiggghtsDumpReader::next_line(const char* expected) {
    std::string_view line;
    if (!lines_->next(line)) fail_at_end(expected);
    return line;
}

void LiggghtsDumpReader::read_atoms_header(std::string_view line) {
    // "ITEM: ATOMS id type ..." : the names after "ATOMS".
    const std::string_view names = trim(item_name(line).substr(5));
    const CsvHeader header(names);
    Columns c;
    c.count = header.size();
    c.id = header.find("id");
    c.type = header.find("type");
    c.diameter = header.find("diameter");
    c.radius = header.find("radius");
    const std::array<std::array<const char*, 3>, 3> position_sets{
        {{"x", "y", "z"}, {"xu", "yu", "zu"}, {"xs", "ys", "zs"}}};
    for (std::size_t s = 0; s < position_sets.size() && c.position[0] < 0; ++s) {
        std::array<int, 3> p{};
        for (int a = 0; a < 3; ++a) p[a] = header.find(position_sets[s][a]);
        const int found = (p[0] >= 0) + (p[1] >= 0) + (p[2] >= 0);
        if (found == 3) {
            c.position = p;
            c.scaled = s == 2;
        } else if (found > 0) {
            fail(std::string("the ATOMS line names only some of the columns ") +
                 position_sets[s][0] + " " + position_sets[s][1] + " " + position_sets[s][2] +
                 ": found " + shown(names));
        }
    }
    for (int a = 0; a < 3; ++a) c.velocity[a] = header.find(std::array{"vx", "vy", "vz"}[a]);
    const int velocities = (c.velocity[0] >= 0) + (c.velocity[1] >= 0) + (c.velocity[2] >= 0);
    std::string missing;
    auto need = [&](bool ok, const char* what) {
        if (!ok) missing += missing.empty() ? what : std::string(", ") + what;
    };
    need(c.id >= 0, "id");
    need(c.type >= 0, "type");
    need(!options_.need_diameter || c.diameter >= 0 || c.radius >= 0, "diameter (or radius)");
    need(c.position[0] >= 0, "x y z (or xu yu zu, or xs ys zs)");
    if (!missing.empty()) {
        fail("the ATOMS line lacks the column(s) " + missing + ": found " + shown(names) +
             " (write the dump with `dump ... custom N FILE id type diameter x y z vx vy vz`)");
    }
    if (velocities != 0 && velocities != 3) {
        fail("the ATOMS line names only some of the velocity columns vx vy vz: found " +
             shown(names));
    }
    columns_ = c;
    values_.assign(c.count, 0.0);
}

bool LiggghtsDumpReader::next(DumpFrame& frame) {
    frame.clear();
    std::string_view line;
    // The frame's first line: ITEM: TIMESTEP (blank lines between frames are allowed).
    for (;;) {
        if (!lines_->next(line)) {
            if (frames_ == 0) {
                throw InputError::in_file(lines_->name(),
                                          "empty: expected LIGGGHTS dump frames, each starting "
                                          "with the line 'ITEM: TIMESTEP'");
            }
            return false;
        }
        if (!is_blank(line)) break;
    }
    // LAMMPS writes ITEM: UNITS (`dump_modify units yes`, in the first frame) and ITEM: TIME
    // (`dump_modify time yes`) before the frame's TIMESTEP.
    std::optional<double> time_s;
    while (item_name(line) == "UNITS" || item_name(line) == "TIME") {
        if (item_name(line) == "UNITS") {
            read_units();
        } else {
            time_s = read_time();
        }
        line = next_line("'ITEM: TIMESTEP'");
    }
    if (item_name(line) != "TIMESTEP") {
        fail("expected 'ITEM: TIMESTEP' (the start of a LIGGGHTS dump frame), found " +
             shown(line));
    }
    line = next_line("the step after 'ITEM: TIMESTEP'");
    std::int64_t step = 0;
    if (!parse_integer(line, step)) fail("expected the step (an integer), found " + shown(line));
    if (last_step_ && step <= *last_step_) {
        fail("step " + std::to_string(step) + " does not follow step " +
             std::to_string(*last_step_) + ": the frames must be in increasing step order");
    }
    frame.step = step;

    std::optional<std::int64_t> atoms;
    std::uint64_t atoms_line = 0;
    bool box = false, triclinic = false;
    for (;;) {
        line = next_line("'ITEM: ATOMS ...' and the particles' rows");
        const std::string_view item = item_name(line);
        if (item.empty()) fail("expected an 'ITEM: ...' line, found " + shown(line));
        if (item == "TIME") {
            time_s = read_time();
        } else if (item == "UNITS") {
            read_units();
        } else if (item == "NUMBER OF ATOMS") {
            line = next_line("the number of atoms");
            std::int64_t n = 0;
            if (!parse_integer(line, n) || n < 0) {
                fail("expected the number of atoms (an integer >= 0), found " + shown(line));
            }
            atoms = n;
            atoms_line = lines_->line_number();
        } else if (item.starts_with("BOX BOUNDS")) {
            triclinic = item.find("xy") != std::string_view::npos;
            for (int a = 0; a < 3; ++a) {
                line = next_line("three lines of box bounds");
                std::array<double, 3> v{};
                const std::size_t want = triclinic ? 3 : 2;
                const FieldParse p = parse_number_fields(line, std::span<double>(v.data(), want));
                if (p.status != FieldStatus::ok) fail("box bounds: " + describe_field_problem(p));
                if (p.count != want) {
                    fail("expected " + std::to_string(want) + " numbers (box bounds of axis " +
                         "xyz"[a] + "), found " + std::to_string(p.count));
                }
                frame.box_lo[a] = v[0] * mm_per_m;
                frame.box_hi[a] = v[1] * mm_per_m;
            }
            box = true;
        } else if (item.starts_with("ATOMS")) {
            break;
        } else {
            fail("unknown section " + shown(line) +
                 " (a LIGGGHTS `dump custom` frame has TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS "
                 "and ATOMS)");
        }
    }
    if (!atoms) fail("'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS': the frame's size is unknown");
    read_atoms_header(line);
    const Columns& c = columns_;
    if (c.scaled && !box) fail("scaled coordinates (xs ys zs) but no 'ITEM: BOX BOUNDS' before");
    if (c.scaled && triclinic) {
        fail("scaled coordinates (xs ys zs) in a triclinic box are not read: write x y z");
    }
    if (time_s) {
        frame.t = *time_s * ms_per_s;
    } else if (options_.timestep_s) {
        frame.t = static_cast<double>(step) * *options_.timestep_s * ms_per_s;
    } else {
        fail(
            "the frames give steps, not times: the run's timestep (s) is needed to turn them into "
            "times");
    }

    // A row holds a number and a separator per column at least; a frame keeps nine values of
    // at most 8 bytes per atom. A count whose frame would take more than 16 MB must fit in the
    // bytes left in the file, and any in memory, before anything is reserved for it (a smaller
    // frame cut short is told by its rows, "the file ends here, inside a frame").
    const std::uint64_t total = lines_->bytes_total(), done = lines_->bytes_done();
    const auto claimed = static_cast<std::uint64_t>(*atoms);
    const bool large = static_cast<double>(claimed) * 9 * sizeof(double) > 16e6;
    const auto n = static_cast<std::size_t>(checked_count(
        {lines_->name(), "line " + std::to_string(atoms_line), "rows of atoms"}, claimed,
        2 * static_cast<std::uint64_t>(c.count),
        total == 0 || !large ? unknown_size : total - std::min(total, done), 9 * sizeof(double)));
    frame.has_diameter = c.diameter >= 0 || c.radius >= 0;
    frame.has_velocity = c.velocity[0] >= 0;
    frame.id.reserve(n);
    frame.type.reserve(n);
    frame.x.reserve(n);
    frame.y.reserve(n);
    frame.z.reserve(n);
    if (frame.has_diameter) frame.diameter.reserve(n);
    if (frame.has_velocity) {
        frame.vx.reserve(n);
        frame.vy.reserve(n);
        frame.vz.reserve(n);
    }
    const std::string rows_expected =
        std::to_string(n) + " rows of atoms (the frame's NUMBER OF ATOMS)";
    for (std::size_t i = 0; i < n; ++i) {
        if (!lines_->next(line)) {
            fail_at_end(rows_expected + ", found " + std::to_string(i));
        }
        if (!item_name(line).empty()) {
            fail("expected " + rows_expected + ", found " + std::to_string(i) + " before " +
                 shown(line) + " (a truncated frame?)");
        }
        const FieldParse p = parse_number_fields(line, values_);
        if (p.status != FieldStatus::ok) fail(describe_field_problem(p));
        if (p.count != c.count) {
            fail("expected " + std::to_string(c.count) +
                 " columns as the ATOMS line names, found " + std::to_string(p.count));
        }
        const double id = values_[c.id], type = values_[c.type];
        if (id != std::floor(id) || std::abs(id) > max_exact_integer) {
            fail("id " + shown(format_g(id, 17)) + " is not an integer");
        }
        if (type != std::floor(type) || type < 1 || type > 2147483647.0) {
            fail("type " + shown(format_g(type, 17)) + " is not an integer >= 1");
        }
        frame.id.push_back(static_cast<std::int64_t>(id));
        frame.type.push_back(static_cast<std::int32_t>(type));
        std::array<double, 3> r{values_[c.position[0]], values_[c.position[1]],
                                values_[c.position[2]]};
        for (int a = 0; a < 3; ++a) {
            r[a] = c.scaled ? frame.box_lo[a] + r[a] * (frame.box_hi[a] - frame.box_lo[a])
                            : r[a] * mm_per_m;
        }
        frame.x.push_back(r[0]);
        frame.y.push_back(r[1]);
        frame.z.push_back(r[2]);
        if (frame.has_diameter) {
            const double d = c.diameter >= 0 ? values_[c.diameter] : 2.0 * values_[c.radius];
            if (!(d > 0)) fail("diameter " + format_g(d) + " m: a diameter must be > 0");
            frame.diameter.push_back(d * mm_per_m);
        }
        if (frame.has_velocity) {
            // m/s = mm/ms.
            frame.vx.push_back(values_[c.velocity[0]]);
            frame.vy.push_back(values_[c.velocity[1]]);
            frame.vz.push_back(values_[c.velocity[2]]);
        }
    }
    // Ids are unique within a frame.
    std::vector<std::int64_t> sorted = frame.id;
    std::sort(sorted.begin(), sorted.end());
    if (auto d = std::adjacent_find(sorted.begin(), sorted.end()); d != sorted.end()) {
        throw InputError::at_line(lines_->name(), lines_->line_number(),
                                  "the frame of step " + std::to_string(step) +
                                      " (ending here) holds id " + std::to_string(*d) +
                                      " more than once");
    }
    last_step_ = step;
    ++frames_;
    return true;
}

bool is_liggghts_dump(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (extension_matches(".liggghts .dump .lammpstrj", ext)) return true;
    if (extension_matches(".h5 .hdf5 .csv", ext)) return false;
    // Only a regular file is looked into: reading a pipe would take its data from its reader.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return false;
    char buffer[64] = {};
    const std::size_t got = std::fread(buffer, 1, sizeof buffer - 1, f);
    std::fclose(f);
    std::string_view head(buffer, got);
    if (head.starts_with("\xEF\xBB\xBF")) head.remove_prefix(3);
    head = head.substr(0, head.find('\n'));
    const std::string_view item = item_name(head);
    return item == "TIMESTEP" || item == "UNITS" || item == "TIME";
}

}  // namespace peptkit::core
