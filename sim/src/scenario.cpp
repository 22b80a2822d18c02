// Scenario files: TOML (read with toml++) into the Scenario of scenario.hpp, every value checked,
// and written back with every default filled in. The keys of each table are rows of
// scenario_key_tables.cpp, which reading, checking, writing and docs/scenarios.md's tables all
// iterate; this file holds what a row cannot say: the tables' nesting, and the rules across keys.
//
// Reading is strict, so that a typing error never silently leaves a default in place:
//  - a key that is not in the reference, or that the section's shape or the contact model does
//    not use (m on a polygon, youngs_modulus with model = "linear"), is an error naming its
//    path, sections, species and pairs counted from 0
//    ("FILE:LINE: drum.section[2].shapee: unknown key (allowed here: ...)");
//  - a value of the wrong type likewise ("particles.fill: expected a number, got a string");
//    an integer is accepted where a number is expected (omega = 0), not the other way round;
//  - a required key that is absent ("drum.section[0].circumradius: missing (...)");
//  - a TOML syntax error is an InputError "FILE:LINE:COL: what toml++ says".
// Values are then checked by validate(), which names the file and the key
// ("FILE: KEY: VALUE is out of range (allowed: 0 < fill <= 1)").
//
// The rules across keys, besides the rows' ranges: the species' volume fractions sum to 1 and a
// count excludes a fraction; the sections' names are unique ("section<i>" when not given); a
// polygon has n >= 3, a star n >= 5 and 2 <= m < n/2; mesh sections are all of one file, with
// no other shape, not periodic and without drum.z_start, each with a width unless alone; the
// largest bead, d_max = max d (1 + spread) over the species, fits every section (width >= d_max,
// inradius > d_max / 2: R, R cos(pi/n), R cos(pi m/n) / cos(pi (m-1)/n)) and a periodic drum is at
// least 2.2 d_max long (the neighbour list's minimum image needs a period of at least 2 (2 r_max +
// skin), its skin a fifth of r_max: neighbour_list.hpp, dem.hpp); a [[contact.pair]] names known
// species or "wall", not two walls, each pair once, with a value; the time step: a linear dt at
// most the shortest contact time / 10, a Hertz scenario a dt > 0; records at least a step apart.
//
// to_toml() writes numbers in their shortest exact form (std::to_chars), so reading its output
// gives back the same scenario.
#include "peptkit/sim/scenario.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/quoted_text.hpp"
#include "peptkit/core/resource_limits.hpp"
#include "peptkit/sim/cross_section.hpp"
#include "scenario_key_tables.hpp"

namespace peptkit::sim {
namespace detail {
namespace {

constexpr double volume_fraction_tolerance = 1e-9;
// The shortest periodic drum, in largest diameters: 2 (2 r_max + r_max / 5) = 2.2 d_max.
constexpr double shortest_period = 2.2;
// The most vertices of a polygon or star.
constexpr int most_vertices = 10000;

std::string where_of(const std::string& path) {
    return path.empty() ? "scenario" : path;
}

std::string indexed(std::string_view table, std::size_t i) {
    return std::string(table) + "[" + std::to_string(i) + "]";
}

std::string quoted_name(const std::string& name) {
    return "\"" + core::quoted_text(name) + "\"";
}

int shape_user(const SectionSpec& s) {
    return static_cast<int>(s.shape);
}
int model_user(const ContactSpec& c) {
    return static_cast<int>(c.model);
}
int no_user(const auto&) {
    return -1;
}

// The folder that relative mesh paths are resolved against: the scenario's own.
std::filesystem::path resolve_mesh(const std::string& scenario_path, const std::string& file) {
    std::filesystem::path p(file);
    if (p.is_relative()) p = std::filesystem::path(scenario_path).parent_path() / p;
    return std::filesystem::absolute(p).lexically_normal();
}

std::vector<std::string> species_names(const Scenario& s) {
    std::vector<std::string> names;
    for (const SpeciesSpec& sp : s.particles.species) names.push_back(sp.name);
    return names;
}

// ---- Reading ----

void read_drum(const TableReader& top, const std::string& file, const std::string& scenario_path,
               DrumSpec& d) {
    const toml::table* t = top.sub_table("drum");
    if (t == nullptr) top.missing("drum", "a [drum] table with one or more [[drum.section]]");
    const TableReader r(*t, "drum", file);
    read_keys(r, drum_schema(), d, no_user<DrumSpec>);
    const toml::array* sections = r.table_array("section");
    for (std::size_t i = 0; i < sections->size(); ++i) {
        SectionSpec s;
        const TableReader sr(*sections->get(i)->as_table(), indexed("drum.section", i), file);
        read_keys(sr, section_schema(), s, shape_user);
        if (s.shape != SectionShape::mesh && !sr.has("width")) {
            sr.missing("width", "m, the axial length of the section");
        }
        if (!sr.has("name")) {
            s.name = "section" + std::to_string(i);
        } else if (s.name.empty()) {
            sr.fail(sr.where("name"), "name", "empty (allowed: a non-empty name)");
        }
        if (s.shape == SectionShape::mesh) s.file = resolve_mesh(scenario_path, s.file).string();
        d.sections.push_back(s);
    }
}

void read_particles(const TableReader& top, const std::string& file, ParticlesSpec& p) {
    const toml::table* t = top.sub_table("particles");
    if (t == nullptr) top.missing("particles", "a [particles] table with [[particles.species]]");
    const TableReader r(*t, "particles", file);
    read_keys(r, particles_schema(), p, no_user<ParticlesSpec>);
    const toml::array* species = r.table_array("species");
    for (std::size_t i = 0; i < species->size(); ++i) {
        SpeciesSpec s;
        const TableReader sr(*species->get(i)->as_table(), indexed("particles.species", i), file);
        read_keys(sr, species_schema(), s, no_user<SpeciesSpec>);
        if (sr.has("count") && sr.has("volume_fraction")) {
            sr.fail(sr.where("volume_fraction"), "volume_fraction",
                    "not used with count (allowed: one of count and volume_fraction)");
        }
        p.species.push_back(s);
    }
}

void read_contact(const TableReader& top, const std::string& file, ContactSpec& c) {
    const toml::table* t = top.sub_table("contact");
    if (t == nullptr) return;
    const TableReader r(*t, "contact", file);
    read_keys(r, contact_schema(), c, model_user);
    const toml::array* pairs = r.table_array("pair");
    if (pairs == nullptr) return;
    for (std::size_t i = 0; i < pairs->size(); ++i) {
        PairContactSpec p;
        const TableReader pr(*pairs->get(i)->as_table(), indexed("contact.pair", i), file);
        read_keys(pr, pair_schema(), p, [&](const PairContactSpec&) { return model_user(c); });
        c.pairs.push_back(p);
    }
}

template <class S>
void read_plain(const TableReader& top, const std::string& file, const char* table,
                const Schema<S>& schema, S& out) {
    const toml::table* t = top.sub_table(table);
    if (t == nullptr) return;
    read_keys(TableReader(*t, table, file), schema, out, no_user<S>);
}

// ---- Checking ----

// The largest bead: d_max = d (1 + spread) of the species that has it (the first of equals).
struct LargestBead {
    double diameter = 0.0;  // m
    std::string species;    // its name, quoted

    // "species \"large\": diameter (1 + spread)"
    std::string origin() const { return "species " + species + ": diameter (1 + spread)"; }
};

LargestBead largest_bead(const ParticlesSpec& p) {
    LargestBead b;
    for (const SpeciesSpec& s : p.species) {
        const double d = s.diameter * (1.0 + s.spread);
        if (d > b.diameter) b = {d, quoted_name(s.name)};
    }
    return b;
}

void check_section(const Checker& c, const Scenario& sc, std::size_t i) {
    const SectionSpec& s = sc.drum.sections[i];
    const std::string key = indexed("drum.section", i);
    check_keys(c, key, section_schema(), s, shape_user(s));
    const std::string name = section_name(sc.drum, i);
    for (std::size_t j = 0; j < i; ++j) {
        if (section_name(sc.drum, j) == name) {
            c.fail(key + ".name", quoted_name(name) + " is already the name of " +
                                      indexed("drum.section", j) + " (allowed: a name of its own)");
        }
    }
    if (s.shape == SectionShape::mesh) {
        if (s.file.empty()) {
            c.fail(key + ".file",
                   "missing (allowed: the STL file, relative to the scenario's folder)");
        }
        const std::filesystem::path p = resolve_mesh(sc.source_path, s.file);
        std::error_code ec;
        const std::filesystem::file_status st = std::filesystem::status(p, ec);
        if (!std::filesystem::exists(st)) {
            c.fail(key + ".file", p.string() +
                                      " does not exist (allowed: an STL file, relative to "
                                      "the scenario's folder)");
        }
        if (!std::filesystem::is_regular_file(st)) {
            c.fail(key + ".file", p.string() +
                                      " is not a regular file (a device, a FIFO or a folder; "
                                      "allowed: an STL file, relative to the scenario's folder)");
        }
        if (!is_mesh_drum(sc.drum)) {
            c.fail(key + ".shape",
                   "\"mesh\" together with sections of other shapes (allowed: mesh sections "
                   "only, slabs of one mesh along z, or none)");
        }
        const SectionSpec& first = sc.drum.sections[0];
        if (i > 0 && resolve_mesh(sc.source_path, first.file) != p) {
            const auto path = [](const std::string& f) {
                // Appended, not "\"" + text: GCC 12 warns of a bogus overlap (-Wrestrict) there.
                std::string quoted(1, '"');
                quoted += core::quoted_text(f, 1000);
                quoted += '"';
                return quoted;
            };
            c.fail(key + ".file", path(s.file) + " is not drum.section[0]'s file " +
                                      path(first.file) +
                                      " (allowed: one mesh, the same file in every section)");
        }
        if (sc.drum.axial == AxialBoundary::periodic) {
            c.fail("drum.axial",
                   "\"periodic\" with a mesh section (allowed: \"walls\": a mesh is "
                   "closed by its own surface)");
        }
        if (sc.drum.z_start != 0.0) {
            c.fail("drum.z_start",
                   core::format_g(sc.drum.z_start) +
                       " m with a mesh (allowed: 0 m: a mesh's sections start at its lowest z, "
                       "in the mesh's own coordinates)");
        }
        // A lone mesh section may leave its width at 0 (the mesh's own extent).
        if (s.width != 0.0 || sc.drum.sections.size() > 1) {
            c.range(key + ".width", s.width, "m", above(0.0));
        }
        return;
    }
    c.range(key + ".width", s.width, "m", above(0.0));
    if (s.shape == SectionShape::polygon && s.n < 3) {
        c.fail(key + ".n",
               std::to_string(s.n) + " is out of range (allowed: n >= 3 for a polygon)");
    }
    // Every vertex is a wall feature a bead is tested against; a polygon of 10,000 sides is a
    // circle to 5e-8 of its radius.
    if ((s.shape == SectionShape::polygon || s.shape == SectionShape::star) &&
        s.n > most_vertices) {
        c.fail(key + ".n", std::to_string(s.n) +
                               " is out of range (allowed: n <= " + std::to_string(most_vertices) +
                               "; a polygon of that many sides is a circle to 5e-8 of its "
                               "radius: shape = \"circle\")");
    }
    if (s.shape == SectionShape::star) {
        if (s.n < 5) {
            c.fail(key + ".n",
                   std::to_string(s.n) + " is out of range (allowed: n >= 5 for a star)");
        }
        if (s.m < 2 || 2 * s.m >= s.n) {
            c.fail(key + ".m", std::to_string(s.m) +
                                   " is out of range for n = " + std::to_string(s.n) +
                                   " (allowed: 2 <= m < n/2; {5/2} is the pentagram)");
        }
    }
}

void check_particles(const Checker& c, const ParticlesSpec& p) {
    check_keys(c, "particles", particles_schema(), p, -1);
    if (p.species.empty()) {
        c.fail("particles.species", "no species (allowed: one or more [[particles.species]])");
    }
    std::set<std::string> names;
    double fraction_sum = 0.0;
    bool any_fraction = false;
    for (std::size_t i = 0; i < p.species.size(); ++i) {
        const SpeciesSpec& s = p.species[i];
        const std::string key = indexed("particles.species", i);
        check_keys(c, key, species_schema(), s, -1);
        if (s.name.empty()) c.fail(key + ".name", "empty (allowed: a non-empty name)");
        if (s.name == wall_name) {
            c.fail(key + ".name",
                   "\"wall\" names the walls in [[contact.pair]] (allowed: another name)");
        }
        if (!names.insert(s.name).second) {
            c.fail(key + ".name", quoted_name(s.name) +
                                      " is already the name of another species (allowed: "
                                      "a name of its own)");
        }
        if (s.count) {
            if (s.tracers > *s.count) {
                c.fail(key + ".tracers",
                       std::to_string(s.tracers) + " is more than the " + std::to_string(*s.count) +
                           " particles of the species (allowed: tracers <= count)");
            }
            if (s.volume_fraction != 1.0) {
                c.fail(key + ".volume_fraction",
                       "not used with count (allowed: one of count and volume_fraction)");
            }
        } else {
            fraction_sum += s.volume_fraction;
            any_fraction = true;
        }
    }
    if (any_fraction && std::abs(fraction_sum - 1.0) > volume_fraction_tolerance) {
        c.fail("particles.species",
               "the volume fractions sum to " + core::format_g(fraction_sum, 12) +
                   " (allowed: a sum of 1 within 1e-9, over the species without count)");
    }
}

// Every section holds the largest bead, and a periodic drum is long enough for the neighbour
// list's minimum image.
void check_bead_fits(const Checker& c, const Scenario& sc) {
    const LargestBead bead = largest_bead(sc.particles);
    const double d_max = bead.diameter, r_max = d_max / 2.0;
    double length = 0.0;
    for (std::size_t i = 0; i < sc.drum.sections.size(); ++i) {
        const SectionSpec& s = sc.drum.sections[i];
        if (s.shape == SectionShape::mesh) return;  // alone, and its own extent
        const std::string key = indexed("drum.section", i);
        length += s.width;
        if (s.width < d_max) {
            c.fail(key + ".width", core::format_g(s.width) + " m is below d_max = " +
                                       core::format_g(d_max) + " m, the largest bead's diameter (" +
                                       bead.origin() + ") (allowed: width >= d_max)");
        }
        const double inradius = CrossSection::from_spec(s, key).inradius();
        if (!(inradius > r_max)) {
            const char* formula = s.shape == SectionShape::circle ? "R"
                                  : s.shape == SectionShape::polygon
                                      ? "R cos(pi/n)"
                                      : "R cos(pi m/n) / cos(pi (m-1)/n)";
            c.fail(key + ".circumradius",
                   core::format_g(s.circumradius) + " m gives the " +
                       std::string(shape_name(s.shape)) + " an inradius of " +
                       core::format_g(inradius) + " m, not above r_max = " + core::format_g(r_max) +
                       " m, the largest bead's radius (" + bead.origin() +
                       " / 2) (allowed: an inradius " + formula + " > r_max: the bead fits)");
        }
    }
    if (sc.drum.axial == AxialBoundary::periodic && length < shortest_period * d_max) {
        c.fail("drum.axial",
               "\"periodic\" with a drum " + core::format_g(length) +
                   " m long (its sections' widths), below 2.2 d_max = " +
                   core::format_g(shortest_period * d_max) + " m, d_max = " +
                   core::format_g(d_max) + " m the largest bead's diameter (" + bead.origin() +
                   ") (allowed: a length >= 2.2 d_max: the neighbour list's minimum image needs "
                   "a period of at least 2 (2 r_max + skin), its skin r_max / 5)");
    }
}

// ["large", "wall"]
std::string pair_text(const std::string& a, const std::string& b) {
    return "[" + quoted_name(a) + ", " + quoted_name(b) + "]";
}

void check_contact(const Checker& c, const Scenario& sc) {
    const ContactSpec& contact = sc.contact;
    const int model = model_user(contact);
    check_keys(c, "contact", contact_schema(), contact, model);
    const std::vector<std::string> names = species_names(sc);
    std::string known;
    for (const std::string& n : names) known += quoted_name(n) + ", ";
    known += "or \"wall\"";
    const auto is_known = [&](const std::string& n) {
        return n == wall_name || std::find(names.begin(), names.end(), n) != names.end();
    };
    std::string values;  // the keys a pair can set under this model
    for (const Key<PairContactSpec>& k : pair_schema().keys) {
        if (k.name != "between" && uses(k, model)) {
            values += (values.empty() ? "" : ", ") + std::string(k.name);
        }
    }
    for (std::size_t i = 0; i < contact.pairs.size(); ++i) {
        const PairContactSpec& p = contact.pairs[i];
        const std::string key = indexed("contact.pair", i);
        for (const std::string* n : {&p.first, &p.second}) {
            if (!is_known(*n)) {
                c.fail(key + ".between",
                       quoted_name(*n) + " is not a species (allowed: " + known + ")");
            }
        }
        if (p.first == wall_name && p.second == wall_name) {
            c.fail(key + ".between", pair_text(p.first, p.second) +
                                         " is not a pair of beads or of a bead and the walls "
                                         "(allowed: two species, or a species and \"wall\")");
        }
        for (std::size_t j = 0; j < i; ++j) {
            const PairContactSpec& q = contact.pairs[j];
            if ((q.first == p.first && q.second == p.second) ||
                (q.first == p.second && q.second == p.first)) {
                c.fail(key + ".between", pair_text(p.first, p.second) + " is already " +
                                             indexed("contact.pair", j) +
                                             " (allowed: one [[contact.pair]] per pair, in "
                                             "either order)");
            }
        }
        check_keys(c, key, pair_schema(), p, model);
        if (!p.contact_time && !p.restitution && !p.friction && !p.rolling_friction) {
            c.fail(key, "no value (allowed: one or more of " + values + ")");
        }
    }
}

// The shortest contact time of the linear model over every pair of species and of a species
// and the walls, and the pair that has it (the first of equals).
struct ShortestContact {
    double time = std::numeric_limits<double>::infinity();  // s
    std::string pair;                                       // ["large", "wall"]
};

ShortestContact shortest_contact(const Scenario& sc) {
    const std::vector<std::string> names = species_names(sc);
    ShortestContact best;
    const int n = static_cast<int>(names.size());
    for (int a = 0; a < n; ++a) {
        for (int b = a; b <= n; ++b) {
            const int partner = b < n ? b : -1;  // the walls last
            const double t = resolve_pair(sc.contact, names, a, partner).contact_time;
            if (t < best.time) {
                best = {t, pair_text(names[static_cast<std::size_t>(a)],
                                     partner < 0 ? std::string(wall_name)
                                                 : names[static_cast<std::size_t>(b)])};
            }
        }
    }
    if (n == 0) best = {sc.contact.contact_time, "of beads"};
    return best;
}

// The most steps a run counts: 2^53, below which steps and their times t = k dt are exact in a
// double (and far from the 2^63 where llround stops being defined: a duration of 1e14 s at
// dt = 1e-5 s once rounded to 0 steps and wrote an empty file).
constexpr double most_steps = 9007199254740992.0;

void check_step_count(const Checker& c, const char* key, double seconds, double dt) {
    if (!(dt > 0.0)) return;  // refused by its own check
    const double steps = seconds / dt;
    if (!(steps <= most_steps)) {
        c.fail(key, core::format_g(seconds) + " s is " + core::format_g(steps, 3) +
                        " steps of dt = " + core::format_g(dt) +
                        " s (allowed: at most 2^53 = " + core::format_g(most_steps, 3) +
                        " steps, the most a run counts exactly; a duration in ms?)");
    }
}

void check_run(const Checker& c, const Scenario& s) {
    check_keys(c, "run", run_schema(), s.run, -1);
    check_step_count(c, "run.settle", s.run.settle, s.effective_dt());
    check_step_count(c, "run.duration", s.run.duration, s.effective_dt());
    if (s.run.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        c.fail("run.seed", std::to_string(s.run.seed) +
                               " is out of range (allowed: 0 <= seed <= 2^63 - 1, a TOML integer)");
    }
    if (s.contact.model == ContactModelKind::hertz) {
        if (s.run.dt == 0.0) {
            c.fail("run.dt",
                   "give run.dt: with model = \"hertz\" the contact time depends on the impact "
                   "speed (allowed: dt > 0 s; dt = 0, the shortest contact_time/50, is the linear "
                   "model's rule)");
        }
        return;
    }
    const ShortestContact shortest = shortest_contact(s);
    const double max_dt = shortest.time / 10.0;
    if (s.run.dt > max_dt) {
        c.fail("run.dt", "run.dt = " + core::format_g(s.run.dt) + " s is above contact_time/10 = " +
                             core::format_g(max_dt) + " s of the pair " + shortest.pair +
                             ": the contact would be integrated in fewer than 10 steps");
    }
}

void check_output(const Checker& c, const Scenario& s) {
    check_keys(c, "output", output_schema(), s.output, -1);
    const double dt = s.effective_dt();
    const auto interval = [&](const char* key, double v) {
        if (v > 0.0 && v < dt) {
            c.fail(key, core::format_g(v) + " s is below the time step dt = " + core::format_g(dt) +
                            " s (allowed: at least one step between records)");
        }
    };
    interval("output.tracer_interval", s.output.tracer_interval);
    interval("output.snapshot_interval", s.output.snapshot_interval);
    interval("output.observable_interval", s.output.observable_interval);
}

}  // namespace
}  // namespace detail

double Scenario::effective_dt() const {
    if (run.dt > 0.0) return run.dt;
    if (contact.model != ContactModelKind::linear) return 0.0;
    return detail::shortest_contact(*this).time / 50.0;
}

void validate(const Scenario& s, const std::string& where) {
    using namespace detail;
    const Checker c(where_of(where));
    check_keys(c, "drum", drum_schema(), s.drum, -1);
    if (s.drum.fictitious_forces && s.drum.rotation == RotationMode::walls) {
        c.fail("drum.fictitious_forces",
               "true with rotation = \"walls\" (allowed: only with \"gravity\": walls mode runs "
               "in the lab, where there are none)");
    }
    if (s.drum.sections.empty()) {
        c.fail("drum.section", "no section (allowed: one or more [[drum.section]])");
    }
    for (std::size_t i = 0; i < s.drum.sections.size(); ++i) check_section(c, s, i);
    check_particles(c, s.particles);
    check_bead_fits(c, s);
    check_contact(c, s);
    check_run(c, s);
    check_output(c, s);
}

std::vector<std::string> scenario_warnings(const Scenario& s) {
    using namespace detail;
    std::vector<std::string> out;
    if (s.contact.model == ContactModelKind::linear && s.run.dt > 0.0) {
        const ShortestContact shortest = shortest_contact(s);
        const double limit = shortest.time / 20.0;
        if (s.run.dt > limit) {
            out.push_back(where_of(s.source_path) +
                          ": run.dt: run.dt = " + core::format_g(s.run.dt) +
                          " s is above contact_time/20 = " + core::format_g(limit) +
                          " s of the pair " + shortest.pair +
                          ": contacts are integrated in fewer than 20 steps; t_c/50 is the "
                          "usual choice");
        }
    }
    return out;
}

Scenario parse_scenario(const std::string& text, const std::string& path) {
    using namespace detail;
    const std::string where = where_of(path);
    toml::table root;
    try {
        root = toml::parse(std::string_view(text), std::string_view(path));
    } catch (const toml::parse_error& e) {
        const toml::source_position& at = e.source().begin;
        throw core::InputError(where + ":" + std::to_string(at.line) + ":" +
                               std::to_string(at.column) + ": " + std::string(e.description()));
    }
    Scenario s;
    s.source_path = path;
    s.source_text = text;
    const TableReader top(root, "", where);
    static constexpr std::string_view tables[] = {"drum", "particles", "contact", "run", "output"};
    top.allow_only(tables);
    read_drum(top, where, path, s.drum);
    read_particles(top, where, s.particles);
    read_contact(top, where, s.contact);
    read_plain(top, where, "run", run_schema(), s.run);
    read_plain(top, where, "output", output_schema(), s.output);
    validate(s, where);
    return s;
}

Scenario read_scenario(const std::string& path) {
    // A scenario is a few kB; /dev/zero or a recording given by mistake is refused at 16 MB.
    return parse_scenario(core::read_file_within(path, 16'000'000, "a scenario file"), path);
}

std::string to_toml(const Scenario& s) {
    using namespace detail;
    TomlText t;
    t.comment("A sim-tracer scenario with every key given (docs/scenarios.md); SI units.");
    if (!s.source_path.empty())
        t.comment("Read from " + core::quoted_text(s.source_path, 200) + ".");

    t.header("[drum]");
    write_keys(t, drum_schema(), s.drum, -1);
    for (std::size_t i = 0; i < s.drum.sections.size(); ++i) {
        SectionSpec sec = s.drum.sections[i];
        sec.name = section_name(s.drum, i);  // the default, when a spec made in code has none
        t.header("[[drum.section]]");
        write_keys(t, section_schema(), sec, shape_user(sec), [&](const Key<SectionSpec>& k) {
            // A lone mesh section's width of 0 is its default: the mesh's own extent.
            return sec.shape == SectionShape::mesh && sec.width == 0.0 && k.name == "width";
        });
    }

    t.header("[particles]");
    write_keys(t, particles_schema(), s.particles, -1);
    for (const SpeciesSpec& sp : s.particles.species) {
        t.header("[[particles.species]]");
        // With a count the volume fraction is not used.
        write_keys(t, species_schema(), sp, -1, [&](const Key<SpeciesSpec>& k) {
            return sp.count.has_value() && k.name == "volume_fraction";
        });
    }

    const int model = model_user(s.contact);
    t.header("[contact]");
    write_keys(t, contact_schema(), s.contact, model);
    for (const PairContactSpec& p : s.contact.pairs) {
        t.header("[[contact.pair]]");
        write_keys(t, pair_schema(), p, model);
    }

    t.header("[run]");
    write_keys(t, run_schema(), s.run, -1);
    t.header("[output]");
    write_keys(t, output_schema(), s.output, -1);
    return t.str();
}

}  // namespace peptkit::sim
