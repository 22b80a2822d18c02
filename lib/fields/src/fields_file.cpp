// Writing and reading the fields file (fields_file.hpp has the layout).
#include "peptkit/fields/fields_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include "array_axes.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/text_items.hpp"
#include "peptkit/fields/xdmf.hpp"

namespace peptkit::fields {

namespace {

constexpr const char* axis_names = "xyz";
const std::vector<std::string> plane_names{"xy", "zy", "xz"};
const std::vector<std::string> axis_keys{"x", "y", "z"};

// "x,y" for the axes {0, 1}.
std::string axes_text(const std::vector<int>& axes) {
    std::string out;
    for (int a : axes) {
        if (!out.empty()) out += ',';
        out += axis_names[a];
    }
    return out;
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
    return out;
}

// The names of a comma-separated attribute, as written (join); none for an empty text.
std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    if (text.empty()) return out;
    for (std::string_view item : core::split_items(text)) out.emplace_back(item);
    return out;
}

std::string shape_text(const std::vector<hsize_t>& shape) {
    std::string out = "(";
    for (std::size_t i = 0; i < shape.size(); ++i)
        out += (i ? " x " : "") + std::to_string(shape[i]);
    return out + ")";
}

std::vector<hsize_t> dataset_shape(const Grid& grid, const std::vector<int>& axes,
                                   std::size_t components) {
    std::vector<hsize_t> shape;
    for (std::size_t n : detail::array_shape(grid, axes)) shape.push_back(n);
    if (components > 1) shape.push_back(components);
    return shape;
}

// --- checks before writing ------------------------------------------------------------------

void check_grid(const Grid& g, const std::string& what) {
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(g.origin[a]) || !(g.spacing[a] > 0.0) || !std::isfinite(g.spacing[a]) ||
            g.shape[a] == 0) {
            throw core::ParameterError(what +
                                       ": the grid needs a finite origin, spacing > 0 and at " +
                                       "least one cell on every axis");
        }
    }
}

void check_size(const std::vector<double>& v, std::size_t expected, bool optional,
                const std::string& what) {
    if ((optional && v.empty()) || v.size() == expected) return;
    throw core::ParameterError(what + ": " + std::to_string(v.size()) + " values for " +
                               std::to_string(expected) + " expected");
}

void check_species_name(const std::string& name, const std::string& what) {
    if (name.empty() || name == "." || name == ".." ||
        name.find_first_of("/,") != std::string::npos) {
        throw core::ParameterError(
            what + ": species name '" + name +
            "' cannot name an HDF5 group (empty, '.', '..', or with '/' or ',')");
    }
}

void check_set(const FieldSet& s, const std::string& what) {
    check_grid(s.grid, what);
    const std::size_t n = s.grid.cells();
    check_size(s.occupancy, n, false, what + ": occupancy");
    check_size(s.velocity, 3 * n, true, what + ": velocity");
    check_size(s.speed, n, true, what + ": speed");
    check_size(s.phi_small, n, true, what + ": phi_small");
    if (!s.species_occupancy.empty() && s.species_occupancy.size() != s.species_names.size()) {
        throw core::ParameterError(what + ": " + std::to_string(s.species_occupancy.size()) +
                                   " species occupancies for " +
                                   std::to_string(s.species_names.size()) + " species");
    }
    std::set<std::string> seen;
    for (const auto& name : s.species_names) {
        check_species_name(name, what);
        if (!seen.insert(name).second) {
            throw core::ParameterError(what + ": species '" + name + "' named twice");
        }
    }
    for (std::size_t i = 0; i < s.species_occupancy.size(); ++i)
        check_size(s.species_occupancy[i], n, false,
                   what + ": occupancy of species '" + s.species_names[i] + "'");
}

// A projection or profile over the 3D grid collapsed along the axes not in `kept`.
void check_collapsed(const FieldSet& s, const Grid& full, const std::vector<int>& kept,
                     const std::string& what) {
    check_set(s, what);
    for (int a = 0; a < 3; ++a) {
        const bool is_kept = std::find(kept.begin(), kept.end(), a) != kept.end();
        const std::size_t expected = is_kept ? full.shape[a] : 1;
        if (s.grid.shape[a] != expected) {
            throw core::ParameterError(what + ": " + std::to_string(s.grid.shape[a]) +
                                       " cells along " + axis_names[a] + ", " +
                                       std::to_string(expected) + " expected");
        }
    }
}

// --- writing --------------------------------------------------------------------------------

void write_grid_attributes(core::h5::Object& o, const Grid& g) {
    o.set_attribute("origin", std::vector<double>(g.origin.begin(), g.origin.end()));
    o.set_attribute("spacing", std::vector<double>(g.spacing.begin(), g.spacing.end()));
    o.set_attribute("shape", std::vector<std::uint64_t>(g.shape.begin(), g.shape.end()));
    o.set_attribute("unit", "mm");
}

void write_dataset(core::h5::File& f, const std::string& path, const FieldSet& s,
                   const std::vector<int>& axes, const std::vector<double>& values,
                   std::size_t components, const char* unit, const std::string& provenance = {}) {
    core::h5::Dataset d =
        core::h5::Dataset::write(f, path, dataset_shape(s.grid, axes, components),
                                 detail::to_array(s.grid, values, components, axes));
    d.set_attribute("unit", unit);
    if (components == 3) d.set_attribute("components", "x,y,z");
    if (!provenance.empty()) d.set_attribute("provenance", provenance);
    d.close();
}

// The datasets of a field set into `group` (which exists), its arrays along `axes`.
void write_set(core::h5::File& f, const std::string& group, const FieldSet& s,
               const std::vector<int>& axes, const std::string& provenance) {
    write_dataset(f, group + "/occupancy", s, axes, s.occupancy, 1, "1", provenance);
    if (!s.velocity.empty())
        write_dataset(f, group + "/velocity", s, axes, s.velocity, 3, "mm ms-1");
    if (!s.speed.empty()) write_dataset(f, group + "/speed", s, axes, s.speed, 1, "mm ms-1");
    if (!s.phi_small.empty()) write_dataset(f, group + "/phi_small", s, axes, s.phi_small, 1, "1");
    for (std::size_t i = 0; i < s.species_occupancy.size(); ++i) {
        const std::string path = group + "/species/" + s.species_names[i];
        f.create_group(path).close();
        write_dataset(f, path + "/occupancy", s, axes, s.species_occupancy[i], 1, "1");
    }
}

void write_set_attributes(core::h5::Object& g, const FieldSet& s) {
    if (!s.species_names.empty()) g.set_attribute("species", join(s.species_names));
    g.set_attribute("outside_fraction", std::vector<double>{s.outside_fraction});
}

void write_indices(core::h5::File& f, const FieldIndices& ix,
                   const std::vector<std::string>& species) {
    const bool any = ix.lacey || ix.lacey_particles_per_sample || ix.intensity_of_segregation ||
                     ix.flowing_layer_angle || !ix.axial_centre_of_mass.empty();
    if (!any) return;
    if (!ix.axial_centre_of_mass.empty() && ix.axial_centre_of_mass.size() != species.size()) {
        throw core::ParameterError("indices: " + std::to_string(ix.axial_centre_of_mass.size()) +
                                   " axial centres of mass for " + std::to_string(species.size()) +
                                   " species");
    }
    core::h5::Group g = f.create_group("/indices");
    auto scalar = [&](const char* name, const std::optional<double>& v) {
        if (v) g.set_attribute(name, std::vector<double>{*v});
    };
    scalar("lacey", ix.lacey);
    scalar("lacey_particles_per_sample", ix.lacey_particles_per_sample);
    scalar("intensity_of_segregation", ix.intensity_of_segregation);
    scalar("flowing_layer_angle", ix.flowing_layer_angle);
    g.close();
    if (!ix.axial_centre_of_mass.empty()) {
        core::h5::Dataset d =
            core::h5::Dataset::write(f, "/indices/axial_centre_of_mass",
                                     {ix.axial_centre_of_mass.size()}, ix.axial_centre_of_mass);
        d.set_attribute("unit", "mm");
        d.set_attribute("axis", "z");
        d.set_attribute("species", join(species));
        d.close();
    }
}

// --- reading --------------------------------------------------------------------------------

[[noreturn]] void bad(const core::h5::File& f, const std::string& path, const std::string& what) {
    throw core::InputError::in_file(f.file_name(), path + ": " + what);
}

Grid read_grid(const core::h5::File& f, const core::h5::Object& o) {
    const auto origin = o.numeric_attribute<double>("origin");
    const auto spacing = o.numeric_attribute<double>("spacing");
    const auto shape = o.numeric_attribute<std::uint64_t>("shape");
    const std::string& path = o.path();
    if (origin.size() != 3 || spacing.size() != 3 || shape.size() != 3) {
        bad(f, path, "expected the attributes origin, spacing and shape, 3 values each");
    }
    Grid g;
    std::uint64_t cells = 1;
    for (int a = 0; a < 3; ++a) {
        g.origin[a] = origin[a];
        g.spacing[a] = spacing[a];
        g.shape[a] = shape[a];
        if (!std::isfinite(origin[a]) || !(spacing[a] > 0.0) || !std::isfinite(spacing[a])) {
            bad(f, path, "expected a finite origin and a spacing > 0 (mm)");
        }
        if (shape[a] == 0 || shape[a] > std::numeric_limits<std::uint64_t>::max() / cells) {
            bad(f, path,
                "expected a shape of at least 1 cell per axis (found " + std::to_string(shape[a]) +
                    " along " + axis_names[a] + ")");
        }
        cells *= shape[a];
    }
    return g;
}

// The dataset at `path` as a field over `grid` (grid order), or empty if absent and optional.
std::vector<double> read_field(const core::h5::File& f, const std::string& path, const Grid& grid,
                               const std::vector<int>& axes, std::size_t components,
                               bool required) {
    if (!f.has(path)) {
        if (required) bad(f, path, "missing");
        return {};
    }
    const core::h5::Dataset d = core::h5::Dataset::open(f, path);
    const std::vector<hsize_t> expected = dataset_shape(grid, axes, components);
    if (d.shape() != expected) {
        bad(f, path, "expected shape " + shape_text(expected) + ", found " + d.shape_text());
    }
    if (d.type_class() != H5T_FLOAT) bad(f, path, "expected floating-point values");
    return detail::from_array(grid, d.read_all<double>(), components, axes);
}

FieldSet read_set(const core::h5::File& f, const std::string& group, const Grid& grid,
                  const std::vector<int>& axes) {
    FieldSet s;
    s.grid = grid;
    const core::h5::Group g = f.open_group(group);
    s.species_names = split(g.string_attribute("species"));
    const auto outside = g.numeric_attribute<double>("outside_fraction");
    if (outside.size() > 1) bad(f, group, "expected one value of outside_fraction");
    if (!outside.empty()) s.outside_fraction = outside[0];
    s.occupancy = read_field(f, group + "/occupancy", grid, axes, 1, true);
    s.velocity = read_field(f, group + "/velocity", grid, axes, 3, false);
    s.speed = read_field(f, group + "/speed", grid, axes, 1, false);
    s.phi_small = read_field(f, group + "/phi_small", grid, axes, 1, false);
    bool any_species = false;
    for (const auto& name : s.species_names) any_species |= f.has(group + "/species/" + name);
    if (any_species) {
        for (const auto& name : s.species_names) {
            s.species_occupancy.push_back(
                read_field(f, group + "/species/" + name + "/occupancy", grid, axes, 1, true));
        }
    }
    return s;
}

// A projection or profile group: its grid from its own attributes, checked against `axes`.
FieldSet read_collapsed(const core::h5::File& f, const std::string& group,
                        const std::vector<int>& axes) {
    const core::h5::Group g = f.open_group(group);
    const std::string stated = g.string_attribute("axes");
    if (stated != axes_text(axes)) {
        bad(f, group,
            "expected the attribute axes \"" + axes_text(axes) + "\", found \"" + stated + "\"");
    }
    const Grid grid = read_grid(f, g);
    for (int a = 0; a < 3; ++a) {
        if (std::find(axes.begin(), axes.end(), a) == axes.end() && grid.shape[a] != 1) {
            bad(f, group, std::string("expected one cell along the summed axis ") + axis_names[a]);
        }
    }
    return read_set(f, group, grid, axes);
}

std::optional<double> read_scalar(const core::h5::File& f, const core::h5::Group& g,
                                  const char* name) {
    const auto v = g.numeric_attribute<double>(name);
    if (v.empty()) return std::nullopt;
    if (v.size() != 1) bad(f, g.path(), std::string("expected one value of ") + name);
    return v[0];
}

}  // namespace

std::vector<int> projection_axes(const std::string& plane) {
    if (plane == "xy") return {0, 1};
    if (plane == "zy") return {2, 1};
    if (plane == "xz") return {0, 2};
    throw core::ParameterError("projection plane '" + plane + "': expected xy, zy or xz");
}

std::vector<int> profile_axes(const std::string& axis) {
    if (axis == "x") return {0};
    if (axis == "y") return {1};
    if (axis == "z") return {2};
    throw core::ParameterError("profile axis '" + axis + "': expected x, y or z");
}

const char* weight_kind_name(WeightKind kind) {
    return kind == WeightKind::solid_volume ? "solid_volume" : "tracer_time";
}

void write_fields(core::h5::File& f, const FieldsFile& c) {
    const FieldSet& s = c.fields;
    check_set(s, "fields");
    for (const auto& [plane, p] : c.projections)
        check_collapsed(p, s.grid, projection_axes(plane), "projection " + plane);
    for (const auto& [axis, p] : c.profiles)
        check_collapsed(p, s.grid, profile_axes(axis), "profile " + axis);

    core::h5::Group grid = f.create_group("/grid");
    write_grid_attributes(grid, s.grid);
    grid.close();
    core::h5::Group fields = f.create_group("/fields");
    write_set_attributes(fields, s);
    fields.set_attribute("weight", weight_kind_name(c.kind));
    fields.close();
    write_set(f, "/fields", s, {0, 1, 2}, c.provenance);

    auto write_collapsed = [&](const std::string& group, const FieldSet& p,
                               const std::vector<int>& axes) {
        core::h5::Group g = f.create_group(group);
        g.set_attribute("axes", axes_text(axes));
        write_grid_attributes(g, p.grid);
        write_set_attributes(g, p);
        g.close();
        write_set(f, group, p, axes, {});
    };
    for (const auto& [plane, p] : c.projections)
        write_collapsed("/projections/" + plane, p, projection_axes(plane));
    for (const auto& [axis, p] : c.profiles)
        write_collapsed("/profiles/" + axis, p, profile_axes(axis));
    write_indices(f, c.indices, s.species_names);
    write_xdmf_arrays(f, s);
}

void write_fields_file(const std::string& path, const FieldsFile& content) {
    core::Hdf5Output out(path);
    write_fields(out.file(), content);
    out.commit();
}

FieldsFile read_fields(const core::h5::File& f) {
    FieldsFile c;
    const Grid grid = read_grid(f, f.open_group("/grid"));
    c.fields = read_set(f, "/fields", grid, {0, 1, 2});
    const std::string weight = f.open_group("/fields").string_attribute("weight");
    if (weight == "solid_volume") {
        c.kind = WeightKind::solid_volume;
    } else if (!weight.empty() && weight != "tracer_time") {
        bad(f, "/fields",
            "attribute weight \"" + weight + "\": expected tracer_time or solid_volume");
    }
    c.provenance = core::h5::Dataset::open(f, "/fields/occupancy").string_attribute("provenance");
    for (const auto& plane : plane_names) {
        const std::string group = "/projections/" + plane;
        if (f.has(group)) c.projections[plane] = read_collapsed(f, group, projection_axes(plane));
    }
    for (const auto& axis : axis_keys) {
        const std::string group = "/profiles/" + axis;
        if (f.has(group)) c.profiles[axis] = read_collapsed(f, group, profile_axes(axis));
    }
    if (f.has("/indices")) {
        const core::h5::Group g = f.open_group("/indices");
        c.indices.lacey = read_scalar(f, g, "lacey");
        c.indices.lacey_particles_per_sample = read_scalar(f, g, "lacey_particles_per_sample");
        c.indices.intensity_of_segregation = read_scalar(f, g, "intensity_of_segregation");
        c.indices.flowing_layer_angle = read_scalar(f, g, "flowing_layer_angle");
        const std::string path = "/indices/axial_centre_of_mass";
        if (f.has(path)) {
            const Grid one{{0, 0, 0}, {1, 1, 1}, {c.fields.species_names.size(), 1, 1}};
            c.indices.axial_centre_of_mass = read_field(f, path, one, {0}, 1, true);
        }
    }
    return c;
}

FieldsFile read_fields_file(const std::string& path) {
    return read_fields(core::h5::File::open(path));
}

}  // namespace peptkit::fields
