// Scenario files: TOML (read with toml++) into the Scenario of scenario.hpp, every value checked,
// and written back with every default filled in. docs/scenarios.md is the reference of the keys,
// their units (SI), defaults and ranges. The strict reading of a table: toml_table_reader.hpp;
// the checks of values: value_checker.hpp; the TOML written: toml_writer.hpp.
//
// Reading is strict, so that a typing error never silently leaves a default in place:
//  - a key that is not in the reference, or that the section's shape does not use (m on a
//    polygon), is an error naming its path, sections and species counted from 0
//    ("FILE:LINE: drum.section[2].shapee: unknown key (allowed here: ...)");
//  - a value of the wrong type likewise ("particles.fill: expected a number, got a string");
//    an integer is accepted where a number is expected (omega = 0), not the other way round;
//  - a required key that is absent ("drum.section[0].circumradius: missing (...)");
//  - a TOML syntax error is an InputError "FILE:LINE:COL: what toml++ says".
// Values are then checked by validate(), which names the file and the key
// ("FILE: KEY: VALUE is out of range (allowed: 0 < fill <= 1)").
//
// to_toml() writes numbers in their shortest exact form (std::to_chars), so reading its output
// gives back the same scenario.
#include "peptkit/sim/scenario.hpp"

#include <toml++/toml.h>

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
#include "toml_table_reader.hpp"
#include "toml_writer.hpp"
#include "value_checker.hpp"

namespace peptkit::sim {
namespace detail {
namespace {

constexpr double kVolumeFractionTolerance = 1e-9;

std::string where_of(const std::string& path) {
    return path.empty() ? "scenario" : path;
}

std::string shape_name(SectionShape s) {
    switch (s) {
        case SectionShape::circle:
            return "circle";
        case SectionShape::polygon:
            return "polygon";
        case SectionShape::star:
            return "star";
        case SectionShape::mesh:
            return "mesh";
    }
    return "?";
}

std::string rotation_name(RotationMode r) {
    return r == RotationMode::walls ? "walls" : "gravity";
}
std::string axial_name(AxialBoundary a) {
    return a == AxialBoundary::periodic ? "periodic" : "walls";
}

// The shapes that use a section key ("" for every shape).
std::string_view shapes_using(std::string_view key) {
    if (key == "n") return "polygon, star";
    if (key == "m") return "star";
    if (key == "angle") return "polygon, star";
    if (key == "circumradius" || key == "width") return "circle, polygon, star";
    if (key == "file") return "mesh";
    return "";
}

bool shape_uses(SectionShape shape, std::string_view key) {
    const std::string_view users = shapes_using(key);
    return users.empty() || users.find(shape_name(shape)) != std::string_view::npos;
}

// The folder that relative mesh paths are resolved against: the scenario's own.
std::filesystem::path scenario_folder(const std::string& path) {
    return std::filesystem::path(path).parent_path();
}

std::filesystem::path resolve_mesh(const std::string& scenario_path, const std::string& file) {
    std::filesystem::path p(file);
    if (p.is_relative()) p = scenario_folder(scenario_path) / p;
    return std::filesystem::absolute(p).lexically_normal();
}

void read_section(const toml::table& t, const std::string& path, const std::string& file,
                  const std::string& scenario_path, SectionSpec& s) {
    TableReader r(t, path, file);
    static constexpr std::string_view keys[] = {"shape", "n",     "m",   "circumradius",
                                                "angle", "width", "file"};
    r.allow_only(keys);
    static constexpr std::string_view shapes[] = {"circle", "polygon", "star", "mesh"};
    const int shape = r.choice("shape", shapes, "a shape");
    if (shape >= 0) s.shape = static_cast<SectionShape>(shape);
    for (auto&& [k, v] : t) {
        if (!shape_uses(s.shape, k.str())) {
            r.fail(k.source(), k.str(),
                   "not used by a " + shape_name(s.shape) +
                       " (used by: " + std::string(shapes_using(k.str())) + ")");
        }
    }
    r.integer("n", s.n);
    r.integer("m", s.m);
    r.number("circumradius", s.circumradius);
    r.number("angle", s.angle);
    r.number("width", s.width);
    r.text("file", s.file);
    if (s.shape == SectionShape::mesh) {
        if (!r.has("file")) r.missing("file", "a mesh section needs the STL file, in metres");
        s.file = resolve_mesh(scenario_path, s.file).string();
        return;
    }
    if (s.shape != SectionShape::circle && !r.has("n"))
        r.missing("n", "the number of vertices of the " + shape_name(s.shape));
    if (s.shape == SectionShape::star && !r.has("m"))
        r.missing("m", "a star {n/m} connects every m-th of its n points");
    if (!r.has("circumradius")) r.missing("circumradius", "m, from the centre to a vertex");
    if (!r.has("width")) r.missing("width", "m, the axial length of the section");
}

void read_drum(const TableReader& top, const std::string& file, const std::string& scenario_path,
               DrumSpec& d) {
    const toml::table* t = top.sub_table("drum");
    if (t == nullptr) top.missing("drum", "a [drum] table with one or more [[drum.section]]");
    TableReader r(*t, "drum", file);
    static constexpr std::string_view keys[] = {"omega", "gravity", "rotation", "axial", "section"};
    r.allow_only(keys);
    r.number("omega", d.omega);
    r.number("gravity", d.gravity);
    static constexpr std::string_view rotations[] = {"gravity", "walls"};
    const int rotation = r.choice("rotation", rotations, "a rotation mode");
    if (rotation >= 0) d.rotation = static_cast<RotationMode>(rotation);
    static constexpr std::string_view axials[] = {"walls", "periodic"};
    const int axial = r.choice("axial", axials, "an axial boundary");
    if (axial >= 0) d.axial = static_cast<AxialBoundary>(axial);
    const toml::array* sections = r.table_array("section");
    if (sections == nullptr) r.missing("section", "one or more [[drum.section]] tables");
    for (std::size_t i = 0; i < sections->size(); ++i) {
        SectionSpec s;
        read_section(*sections->get(i)->as_table(), "drum.section[" + std::to_string(i) + "]", file,
                     scenario_path, s);
        d.sections.push_back(s);
    }
}

void read_particles(const TableReader& top, const std::string& file, ParticlesSpec& p) {
    const toml::table* t = top.sub_table("particles");
    if (t == nullptr) top.missing("particles", "a [particles] table with [[particles.species]]");
    TableReader r(*t, "particles", file);
    static constexpr std::string_view keys[] = {"fill", "packing", "density", "species"};
    r.allow_only(keys);
    r.number("fill", p.fill);
    r.number("packing", p.packing);
    r.number("density", p.density);
    const toml::array* species = r.table_array("species");
    if (species == nullptr) r.missing("species", "one or more [[particles.species]] tables");
    for (std::size_t i = 0; i < species->size(); ++i) {
        const std::string path = "particles.species[" + std::to_string(i) + "]";
        TableReader sr(*species->get(i)->as_table(), path, file);
        static constexpr std::string_view species_keys[] = {
            "name", "diameter", "spread", "volume_fraction", "tracers", "count"};
        sr.allow_only(species_keys);
        SpeciesSpec s;
        sr.text("name", s.name);
        sr.number("diameter", s.diameter);
        sr.number("spread", s.spread);
        sr.number("volume_fraction", s.volume_fraction);
        sr.integer("tracers", s.tracers);
        if (sr.has("count")) {
            std::int64_t count = 0;
            sr.integer("count", count);
            s.count = count;
            if (sr.has("volume_fraction")) {
                sr.fail(sr.where("volume_fraction"), "volume_fraction",
                        "not used with count (allowed: one of count and volume_fraction)");
            }
        }
        if (!sr.has("name")) sr.missing("name", "every species needs a name");
        if (!sr.has("diameter")) sr.missing("diameter", "m, the mean diameter");
        p.species.push_back(s);
    }
}

void read_contact(const TableReader& top, const std::string& file, ContactSpec& c) {
    const toml::table* t = top.sub_table("contact");
    if (t == nullptr) return;
    TableReader r(*t, "contact", file);
    static constexpr std::string_view keys[] = {"contact_time", "restitution", "friction",
                                                "rolling_friction", "wall_friction"};
    r.allow_only(keys);
    r.number("contact_time", c.contact_time);
    r.number("restitution", c.restitution);
    r.number("friction", c.friction);
    r.number("rolling_friction", c.rolling_friction);
    r.number("wall_friction", c.wall_friction);
}

void read_run(const TableReader& top, const std::string& file, RunSpec& run) {
    const toml::table* t = top.sub_table("run");
    if (t == nullptr) return;
    TableReader r(*t, "run", file);
    static constexpr std::string_view keys[] = {"settle", "duration", "dt", "seed"};
    r.allow_only(keys);
    r.number("settle", run.settle);
    r.number("duration", run.duration);
    r.number("dt", run.dt);
    r.integer("seed", run.seed);
}

void read_output(const TableReader& top, const std::string& file, OutputSpec& o) {
    const toml::table* t = top.sub_table("output");
    if (t == nullptr) return;
    TableReader r(*t, "output", file);
    static constexpr std::string_view keys[] = {"tracer_interval", "snapshot_interval",
                                                "observable_interval"};
    r.allow_only(keys);
    r.number("tracer_interval", o.tracer_interval);
    r.number("snapshot_interval", o.snapshot_interval);
    r.number("observable_interval", o.observable_interval);
}

void check_section(const Checker& c, const Scenario& sc, std::size_t i) {
    const SectionSpec& s = sc.drum.sections[i];
    const std::string key = "drum.section[" + std::to_string(i) + "]";
    const std::string shape = shape_name(s.shape);
    const auto unused = [&](const char* k, bool set) {
        if (set) {
            c.fail(key + "." + k,
                   "not used by a " + shape + " (used by: " + std::string(shapes_using(k)) + ")");
        }
    };
    unused("n", !shape_uses(s.shape, "n") && s.n != 0);
    unused("m", !shape_uses(s.shape, "m") && s.m != 0);
    unused("angle", !shape_uses(s.shape, "angle") && s.angle != 0.0);
    unused("circumradius", !shape_uses(s.shape, "circumradius") && s.circumradius != 0.0);
    unused("width", !shape_uses(s.shape, "width") && s.width != 0.0);
    unused("file", !shape_uses(s.shape, "file") && !s.file.empty());
    if (s.shape == SectionShape::mesh) {
        if (s.file.empty()) {
            c.fail(key + ".file",
                   "missing (allowed: the STL file, relative to the scenario's folder)");
        }
        const std::filesystem::path p = resolve_mesh(sc.source_path, s.file);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(p, ec)) {
            c.fail(key + ".file", p.string() +
                                      " does not exist (allowed: an STL file, relative to "
                                      "the scenario's folder)");
        }
        if (sc.drum.sections.size() > 1) {
            c.fail(key + ".shape",
                   "\"mesh\" together with other sections (allowed: a mesh section alone, the mesh "
                   "being the whole drum)");
        }
        if (sc.drum.axial == AxialBoundary::periodic) {
            c.fail("drum.axial",
                   "\"periodic\" with a mesh section (allowed: \"walls\": a mesh is "
                   "closed by its own surface)");
        }
        return;
    }
    if (s.shape == SectionShape::polygon && s.n < 3) {
        c.fail(key + ".n",
               std::to_string(s.n) + " is out of range (allowed: n >= 3 for a polygon)");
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
    c.positive(key + ".circumradius", s.circumradius, "m");
    c.finite(key + ".angle", s.angle, "rad");
    c.positive(key + ".width", s.width, "m");
}

void check_particles(const Checker& c, const ParticlesSpec& p) {
    c.range("particles.fill", p.fill, "",
            interval(0.0, false, 1.0, true).noted("a fraction of the drum volume"));
    c.range("particles.packing", p.packing, "",
            interval(0.0, false, max_packing, true)
                .noted("a solid fraction, at most about the densest packing of spheres"));
    c.positive("particles.density", p.density, "kg/m^3");
    if (p.species.empty()) {
        c.fail("particles.species", "no species (allowed: one or more [[particles.species]])");
    }
    std::set<std::string> names;
    double fraction_sum = 0.0;
    bool any_fraction = false;
    for (std::size_t i = 0; i < p.species.size(); ++i) {
        const SpeciesSpec& s = p.species[i];
        const std::string key = "particles.species[" + std::to_string(i) + "]";
        if (s.name.empty()) c.fail(key + ".name", "empty (allowed: a non-empty name)");
        if (!names.insert(s.name).second) {
            c.fail(key + ".name", "\"" + quoted_text(s.name) +
                                      "\" is already the name of another species (allowed: "
                                      "a name of its own)");
        }
        c.positive(key + ".diameter", s.diameter, "m");
        c.range(key + ".spread", s.spread, "",
                interval(0.0, true, 1.0, false).noted("diameters uniform in d (1 +- spread)"));
        if (s.tracers < 0) {
            c.fail(key + ".tracers",
                   std::to_string(s.tracers) + " is out of range (allowed: tracers >= 0)");
        }
        if (s.count) {
            if (*s.count < 1) {
                c.fail(key + ".count",
                       std::to_string(*s.count) + " is out of range (allowed: count >= 1)");
            }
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
            c.range(key + ".volume_fraction", s.volume_fraction, "",
                    interval(0.0, false, 1.0, true).noted("a share of the solid volume"));
            fraction_sum += s.volume_fraction;
            any_fraction = true;
        }
    }
    if (any_fraction && std::abs(fraction_sum - 1.0) > kVolumeFractionTolerance) {
        c.fail("particles.species",
               "the volume fractions sum to " + format_g(fraction_sum, 12) +
                   " (allowed: a sum of 1 within 1e-9, over the species without count)");
    }
}

}  // namespace
}  // namespace detail

void validate(const Scenario& s, const std::string& where) {
    using namespace detail;
    const Checker c(where_of(where));
    c.finite("drum.omega", s.drum.omega, "rad/s");
    c.finite("drum.gravity", s.drum.gravity, "m/s^2");
    if (s.drum.sections.empty()) {
        c.fail("drum.section", "no section (allowed: one or more [[drum.section]])");
    }
    for (std::size_t i = 0; i < s.drum.sections.size(); ++i) check_section(c, s, i);
    check_particles(c, s.particles);

    c.positive("contact.contact_time", s.contact.contact_time, "s");
    c.range("contact.restitution", s.contact.restitution, "", interval(0.0, false, 1.0, true));
    c.non_negative("contact.friction", s.contact.friction, "");
    c.non_negative("contact.rolling_friction", s.contact.rolling_friction, "");
    c.non_negative("contact.wall_friction", s.contact.wall_friction, "");

    c.non_negative("run.settle", s.run.settle, "s");
    c.positive("run.duration", s.run.duration, "s");
    c.non_negative("run.dt", s.run.dt, "s", "0 chooses contact_time/50");
    const double max_dt = s.contact.contact_time / 10.0;
    if (s.run.dt > max_dt) {
        c.fail("run.dt", "run.dt = " + format_g(s.run.dt) +
                             " s is above contact_time/10 = " + format_g(max_dt) +
                             " s: the contact would be integrated in fewer than 10 steps");
    }
    if (s.run.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        c.fail("run.seed", std::to_string(s.run.seed) +
                               " is out of range (allowed: 0 <= seed <= 2^63 - 1, a TOML integer)");
    }

    const double dt = s.effective_dt();
    const auto interval = [&](const char* key, double v, bool zero_allowed) {
        if (zero_allowed) {
            c.non_negative(key, v, "s", "0: none");
        } else {
            c.positive(key, v, "s");
        }
        if (v > 0.0 && v < dt) {
            c.fail(key, format_g(v) + " s is below the time step dt = " + format_g(dt) +
                            " s (allowed: at least one step between records)");
        }
    };
    interval("output.tracer_interval", s.output.tracer_interval, false);
    interval("output.snapshot_interval", s.output.snapshot_interval, true);
    interval("output.observable_interval", s.output.observable_interval, false);
}

Scenario parse_scenario(const std::string& text, const std::string& path) {
    using namespace detail;
    const std::string where = where_of(path);
    toml::table root;
    try {
        root = toml::parse(std::string_view(text), std::string_view(path));
    } catch (const toml::parse_error& e) {
        const toml::source_position& at = e.source().begin;
        throw InputError(where + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                         ": " + std::string(e.description()));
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
    read_run(top, where, s.run);
    read_output(top, where, s.output);
    validate(s, where);
    return s;
}

Scenario read_scenario(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError::in_file(path, "is a directory, not a scenario file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError::in_file(path, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw InputError::in_file(path, std::string("cannot read: ") + std::strerror(errno));
    return parse_scenario(text.str(), path);
}

std::string to_toml(const Scenario& s) {
    using namespace detail;
    TomlText t;
    t.comment("A sim-tracer scenario with every key given (docs/scenarios.md); SI units.");
    if (!s.source_path.empty()) t.comment("Read from " + quoted_text(s.source_path, 200) + ".");

    t.header("[drum]");
    t.entry("omega", toml_number(s.drum.omega), "rad/s, rotation rate about +z (0: none)");
    t.entry("gravity", toml_number(s.drum.gravity), "m/s^2, along -y at time 0");
    t.entry("rotation", toml_string(rotation_name(s.drum.rotation)),
            "\"gravity\": gravity turns in the drum frame; \"walls\": the walls turn");
    t.entry("axial", toml_string(axial_name(s.drum.axial)),
            "\"walls\": solid end walls; \"periodic\": periodic along z");
    for (const SectionSpec& sec : s.drum.sections) {
        t.header("[[drum.section]]");
        t.entry("shape", toml_string(shape_name(sec.shape)),
                "\"circle\" | \"polygon\" | \"star\" | \"mesh\"");
        if (sec.shape == SectionShape::mesh) {
            t.entry("file", toml_string(sec.file), "triangle mesh (STL) in metres");
            continue;
        }
        if (sec.shape != SectionShape::circle)
            t.entry("n", std::to_string(sec.n), "vertices (points)");
        if (sec.shape == SectionShape::star)
            t.entry("m", std::to_string(sec.m), "connect every m-th point");
        t.entry("circumradius", toml_number(sec.circumradius), "m, centre to vertex");
        if (sec.shape != SectionShape::circle)
            t.entry("angle", toml_number(sec.angle), "rad, first vertex from +y");
        t.entry("width", toml_number(sec.width), "m, axial length");
    }

    t.header("[particles]");
    t.entry("fill", toml_number(s.particles.fill), "fraction of the drum volume filled by the bed");
    t.entry("packing", toml_number(s.particles.packing), "solid fraction of the bed");
    t.entry("density", toml_number(s.particles.density), "kg/m^3");
    for (const SpeciesSpec& sp : s.particles.species) {
        t.header("[[particles.species]]");
        t.entry("name", toml_string(sp.name), "");
        t.entry("diameter", toml_number(sp.diameter), "m, mean diameter");
        t.entry("spread", toml_number(sp.spread), "diameters uniform in d (1 +- spread)");
        if (sp.count) {
            t.entry("count", std::to_string(*sp.count), "particles, instead of a volume fraction");
        } else {
            t.entry("volume_fraction", toml_number(sp.volume_fraction),
                    "share of the solid volume");
        }
        t.entry("tracers", std::to_string(sp.tracers), "particles recorded as tracers");
    }

    t.header("[contact]");
    t.entry("contact_time", toml_number(s.contact.contact_time), "s");
    t.entry("restitution", toml_number(s.contact.restitution), "normal coefficient of restitution");
    t.entry("friction", toml_number(s.contact.friction), "sliding, particle-particle");
    t.entry("rolling_friction", toml_number(s.contact.rolling_friction), "");
    t.entry("wall_friction", toml_number(s.contact.wall_friction), "sliding, particle-wall");

    t.header("[run]");
    t.entry("settle", toml_number(s.run.settle), "s of settling before rotation (not recorded)");
    t.entry("duration", toml_number(s.run.duration), "s recorded after settling");
    t.entry("dt", toml_number(s.run.dt), "s, time step (0: contact_time/50)");
    t.entry("seed", std::to_string(s.run.seed), "");

    t.header("[output]");
    t.entry("tracer_interval", toml_number(s.output.tracer_interval), "s between tracer records");
    t.entry("snapshot_interval", toml_number(s.output.snapshot_interval),
            "s between all-particle snapshots (0: none)");
    t.entry("observable_interval", toml_number(s.output.observable_interval),
            "s between observable records");
    return t.str();
}

}  // namespace peptkit::sim
