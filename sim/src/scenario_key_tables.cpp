// The keys of every table of a scenario file (scenario_key_tables.hpp): one row per key.
#include "scenario_key_tables.hpp"

#include <array>

namespace peptkit::sim::detail {

template <>
struct EnumNames<SectionShape> {
    static constexpr std::array<std::string_view, 4> names{"circle", "polygon", "star", "mesh"};
    static constexpr std::string_view what = "a shape";
};
template <>
struct EnumNames<RotationMode> {
    static constexpr std::array<std::string_view, 2> names{"gravity", "walls"};
    static constexpr std::string_view what = "a rotation mode";
};
template <>
struct EnumNames<AxialBoundary> {
    static constexpr std::array<std::string_view, 2> names{"walls", "periodic"};
    static constexpr std::string_view what = "an axial boundary";
};
template <>
struct EnumNames<ContactModelKind> {
    static constexpr std::array<std::string_view, 2> names{"linear", "hertz"};
    static constexpr std::string_view what = "a contact model";
};

std::string_view shape_name(SectionShape s) {
    return EnumNames<SectionShape>::names.at(static_cast<std::size_t>(s));
}
std::string_view model_name(ContactModelKind m) {
    return EnumNames<ContactModelKind>::names.at(static_cast<std::size_t>(m));
}

namespace {

// The users' bits.
constexpr unsigned shape_bit(SectionShape s) {
    return 1u << static_cast<unsigned>(s);
}
constexpr unsigned circle_shape = shape_bit(SectionShape::circle);
constexpr unsigned polygon_shape = shape_bit(SectionShape::polygon);
constexpr unsigned star_shape = shape_bit(SectionShape::star);
constexpr unsigned mesh_shape = shape_bit(SectionShape::mesh);
constexpr unsigned analytic_shapes = circle_shape | polygon_shape | star_shape;
constexpr unsigned linear_model = 1u << static_cast<unsigned>(ContactModelKind::linear);
constexpr unsigned hertz_model = 1u << static_cast<unsigned>(ContactModelKind::hertz);

constexpr Range fraction_range = interval(0.0, false, 1.0, true);
constexpr Range restitution_range = interval(0.0, false, 1.0, true);
// Poisson's ratio of an isotropic elastic solid: -1 < nu <= 0.5 (0.5 incompressible).
constexpr Range poisson_range = interval(-1.0, false, 0.5, true);

// [[contact.pair]] between = ["large", "small"]: two names into first and second.
Access<PairContactSpec> between_names() {
    Access<PairContactSpec> a;
    a.kind = KeyKind::names;
    a.read = [](const TableReader& r, std::string_view k, PairContactSpec& p) {
        r.two_names(k, p.first, p.second,
                    "two names (between = [\"large\", \"small\"], or a species and \"wall\")");
    };
    a.toml = [](const PairContactSpec& p) -> std::optional<std::string> {
        return "[" + toml_string(p.first) + ", " + toml_string(p.second) + "]";
    };
    a.is_set = [](const PairContactSpec& p) { return !p.first.empty() || !p.second.empty(); };
    return a;
}

}  // namespace

const Schema<DrumSpec>& drum_schema() {
    using D = DrumSpec;
    static const Key<D> keys[] = {
        {.name = "omega",
         .access = field<&D::omega>(),
         .unit = "rad/s",
         .range = any_finite(),
         .comment = "rotation rate about +z (0: none)"},
        {.name = "gravity",
         .access = field<&D::gravity>(),
         .unit = "m/s^2",
         .range = any_finite(),
         .comment = "along -y at time 0"},
        {.name = "rotation",
         .access = field<&D::rotation>(),
         .comment = "\"gravity\": gravity turns in the drum frame; \"walls\": the walls turn"},
        {.name = "fictitious_forces",
         .access = field<&D::fictitious_forces>(),
         .rule = "only with `rotation = \"gravity\"`",
         .comment =
             "gravity mode: add the drum frame's centrifugal and Coriolis forces (false: "
             "the model of González et al.'s Letter; true: the physics of a turning drum, as "
             "walls mode)"},
        {.name = "axial",
         .access = field<&D::axial>(),
         .rule = "`\"periodic\"`: a drum at least 2.2 d_max long, not a mesh",
         .comment = "\"walls\": solid end walls; \"periodic\": periodic along z"},
        {.name = "z_start",
         .access = field<&D::z_start>(),
         .unit = "m",
         .range = any_finite(),
         .rule = "not with a mesh (its sections start at its lowest z)",
         .comment = "where the first section starts along z, in the drum frame (the Letter's "
                    "composite drum: minus the first section's width, its junction at z = 0)"},
        {.name = "section",
         .access = sub_tables<D>(),
         .rule = "one or more",
         .required = true,
         .missing = "one or more [[drum.section]] tables",
         .comment = "the sections, one after another along +z from z_start (a mesh's: from its "
                    "lowest z)"},
    };
    static const Schema<D> schema{"drum", keys, {}};
    return schema;
}

const Schema<SectionSpec>& section_schema() {
    using S = SectionSpec;
    static const Key<S> keys[] = {
        {.name = "name",
         .access = field<&S::name>(),
         .rule = "non-empty, unique",
         .default_text = "`\"section0\"`, `\"section1\"`, ... (by index)",
         .comment = "names the section in the outputs (/parameters/section_name)"},
        {.name = "shape",
         .access = field<&S::shape>(),
         .selects = true,
         .comment = "the cross-section, or a mesh: the whole drum, or a slab of it along z"},
        {.name = "n",
         .access = field<&S::n>(),
         .rule = "polygon: n >= 3; star: n >= 5",
         .users = polygon_shape | star_shape,
         .required = true,
         .missing = "the number of vertices of a polygon, of points of a star",
         .comment = "vertices (points)"},
        {.name = "m",
         .access = field<&S::m>(),
         .rule = "2 <= m < n/2",
         .users = star_shape,
         .required = true,
         .missing = "a star {n/m} connects every m-th of its n points",
         .comment = "connect every m-th point: {n/m}, {5/2} the pentagram"},
        {.name = "circumradius",
         .access = field<&S::circumradius>(),
         .unit = "m",
         .range = above(0.0),
         .rule = "a bead fits: inradius > r_max",
         .users = analytic_shapes,
         .required = true,
         .missing = "m, from the centre to a vertex",
         .comment = "centre to vertex (a star's tip; a circle's radius)"},
        {.name = "angle",
         .access = field<&S::angle>(),
         .unit = "rad",
         .range = any_finite(),
         .users = polygon_shape | star_shape,
         .comment = "first vertex from +y, counter-clockwise about +z"},
        // Required for the analytic shapes (read_drum says so when it is missing): a mesh
        // section alone may leave it out (the mesh's own extent along z).
        {.name = "width",
         .access = field<&S::width>(),
         .unit = "m",
         .rule = "width > 0 m; width >= d_max; mesh: the sections' widths sum to the mesh's "
                 "length along z (within 1 um)",
         .default_text = "required (a lone mesh section: the mesh's length)",
         .comment = "axial length"},
        {.name = "file",
         .access = field<&S::file>(),
         .rule = "an existing file; every section a mesh section of this file",
         .users = mesh_shape,
         .required = true,
         .missing = "a mesh section needs the STL file, in metres",
         .comment = "triangle mesh (STL) in metres, relative to the scenario's folder"},
    };
    static const Schema<S> schema{
        "drum.section", keys, {EnumNames<SectionShape>::names, "Shapes", "a ", ""}};
    return schema;
}

const Schema<ParticlesSpec>& particles_schema() {
    using P = ParticlesSpec;
    static const Key<P> keys[] = {
        {.name = "fill",
         .access = field<&P::fill>(),
         .range = interval(0.0, false, 1.0, true).noted("a fraction of the drum volume"),
         .comment = "fraction of the drum volume filled by the settled bed"},
        {.name = "packing",
         .access = field<&P::packing>(),
         .range = interval(0.0, false, max_packing, true)
                      .noted("a solid fraction, at most about the densest packing of spheres"),
         .comment = "solid fraction of the bed, for counting the beads"},
        {.name = "density",
         .access = field<&P::density>(),
         .unit = "kg/m^3",
         .range = above(0.0),
         .comment = "of every bead"},
        {.name = "species",
         .access = sub_tables<P>(),
         .rule = "one or more",
         .required = true,
         .missing = "one or more [[particles.species]] tables",
         .comment = "the species of beads"},
    };
    static const Schema<P> schema{"particles", keys, {}};
    return schema;
}

const Schema<SpeciesSpec>& species_schema() {
    using S = SpeciesSpec;
    static const Key<S> keys[] = {
        {.name = "name",
         .access = field<&S::name>(),
         .rule = "non-empty, unique, not `\"wall\"`",
         .required = true,
         .missing = "every species needs a name",
         .comment = "names the species in the outputs and in [[contact.pair]]"},
        {.name = "diameter",
         .access = field<&S::diameter>(),
         .unit = "m",
         .range = above(0.0),
         .required = true,
         .missing = "m, the mean diameter",
         .comment = "mean diameter d"},
        {.name = "spread",
         .access = field<&S::spread>(),
         .range = interval(0.0, true, 1.0, false).noted("diameters uniform in d (1 +- spread)"),
         .comment = "diameters uniform in d (1 +- spread)"},
        {.name = "volume_fraction",
         .access = field<&S::volume_fraction>(),
         .range = fraction_range.noted("a share of the solid volume"),
         .rule = "not with `count`; the species without `count` sum to 1 (within 1e-9)",
         .comment = "share of the solid volume"},
        {.name = "tracers",
         .access = field<&S::tracers>(),
         .range = at_least(0.0),
         .rule = "at most the species' beads",
         .comment = "beads recorded as tracers"},
        {.name = "count",
         .access = field<&S::count>(),
         .range = at_least(1.0),
         .rule = "not with `volume_fraction`",
         .default_text = "fill and volume_fraction decide",
         .comment = "beads, instead of a volume fraction"},
    };
    static const Schema<S> schema{"particles.species", keys, {}};
    return schema;
}

const Schema<ContactSpec>& contact_schema() {
    using C = ContactSpec;
    static const Key<C> keys[] = {
        {.name = "model",
         .access = field<&C::model>(),
         .selects = true,
         .comment = "\"linear\": spring-dashpot; \"hertz\": Hertz-Mindlin"},
        {.name = "contact_time",
         .access = field<&C::contact_time>(),
         .unit = "s",
         .range = above(0.0),
         .users = linear_model,
         .comment = "duration of a bead-bead collision"},
        {.name = "restitution",
         .access = field<&C::restitution>(),
         .range = restitution_range,
         .comment = "normal coefficient of restitution, bead-bead"},
        {.name = "friction",
         .access = field<&C::friction>(),
         .range = at_least(0.0),
         .comment = "sliding friction coefficient, bead-bead"},
        {.name = "rolling_friction",
         .access = field<&C::rolling_friction>(),
         .range = at_least(0.0),
         .comment = "rolling friction coefficient, bead-bead"},
        {.name = "tangential_stiffness_ratio",
         .access = field<&C::tangential_stiffness_ratio>(),
         .range = above(0.0),
         .users = linear_model,
         .default_text = "2/7",
         .comment = "k_t / k_n (and gamma_t / gamma_n)"},
        {.name = "youngs_modulus",
         .access = field<&C::youngs_modulus>(),
         .unit = "Pa",
         .range = above(0.0),
         .users = hertz_model,
         .required = true,
         .missing = "Pa, the beads' Young's modulus, which model = \"hertz\" needs",
         .comment = "the beads' Young's modulus"},
        {.name = "poisson_ratio",
         .access = field<&C::poisson_ratio>(),
         .range = poisson_range,
         .users = hertz_model,
         .comment = "the beads' Poisson's ratio"},
        {.name = "wall_contact_time",
         .access = field<&C::wall_contact_time>(),
         .unit = "s",
         .range = above(0.0),
         .users = linear_model,
         .default_text = "contact_time applies",
         .comment = "duration of a bead-wall collision"},
        {.name = "wall_restitution",
         .access = field<&C::wall_restitution>(),
         .range = restitution_range,
         .default_text = "restitution applies",
         .comment = "normal coefficient of restitution, bead-wall"},
        {.name = "wall_friction",
         .access = field<&C::wall_friction>(),
         .range = at_least(0.0),
         .comment = "sliding friction coefficient, bead-wall"},
        {.name = "wall_rolling_friction",
         .access = field<&C::wall_rolling_friction>(),
         .range = at_least(0.0),
         .default_text = "rolling_friction applies",
         .comment = "rolling friction coefficient, bead-wall"},
        {.name = "wall_youngs_modulus",
         .access = field<&C::wall_youngs_modulus>(),
         .unit = "Pa",
         .range = above(0.0),
         .users = hertz_model,
         .default_text = "youngs_modulus applies",
         .comment = "the walls' Young's modulus"},
        {.name = "wall_poisson_ratio",
         .access = field<&C::wall_poisson_ratio>(),
         .range = poisson_range,
         .users = hertz_model,
         .default_text = "poisson_ratio applies",
         .comment = "the walls' Poisson's ratio"},
        {.name = "clip_normal_force",
         .access = field<&C::clip_normal_force>(),
         .comment = "f_n = max(0, elastic + dashpot); false: the dashpot may pull"},
        {.name = "pair",
         .access = sub_tables<C>(),
         .rule = "zero or more",
         .comment = "values of named pairs, over the ones above"},
    };
    static const Schema<C> schema{
        "contact", keys, {EnumNames<ContactModelKind>::names, "Models", "the ", " model"}};
    return schema;
}

const Schema<PairContactSpec>& pair_schema() {
    using P = PairContactSpec;
    static const Key<P> keys[] = {
        {.name = "between",
         .access = between_names(),
         .rule = "two species, or a species and `\"wall\"`, in either order; each pair once",
         .required = true,
         .missing = "the two species, or a species and \"wall\": between = [\"large\", \"small\"]",
         .comment = "two species, or a species and the walls"},
        {.name = "contact_time",
         .access = field<&P::contact_time>(),
         .unit = "s",
         .range = above(0.0),
         .users = linear_model,
         .default_text = "[contact]'s value applies",
         .comment = "duration of a collision of the pair"},
        {.name = "restitution",
         .access = field<&P::restitution>(),
         .range = restitution_range,
         .default_text = "[contact]'s value applies",
         .comment = "normal coefficient of restitution of the pair"},
        {.name = "friction",
         .access = field<&P::friction>(),
         .range = at_least(0.0),
         .default_text = "[contact]'s value applies",
         .comment = "sliding friction coefficient of the pair"},
        {.name = "rolling_friction",
         .access = field<&P::rolling_friction>(),
         .range = at_least(0.0),
         .default_text = "[contact]'s value applies",
         .comment = "rolling friction coefficient of the pair"},
    };
    static const Schema<P> schema{
        "contact.pair", keys, {EnumNames<ContactModelKind>::names, "Models", "the ", " model"}};
    return schema;
}

const Schema<RunSpec>& run_schema() {
    using R = RunSpec;
    static const Key<R> keys[] = {
        {.name = "settle",
         .access = field<&R::settle>(),
         .unit = "s",
         .range = at_least(0.0),
         .comment = "of settling before the rotation starts (not recorded)"},
        {.name = "duration",
         .access = field<&R::duration>(),
         .unit = "s",
         .range = above(0.0),
         .comment = "recorded after settling"},
        {.name = "dt",
         .access = field<&R::dt>(),
         .unit = "s",
         .range = at_least(0.0).noted("0 chooses the shortest contact_time/50"),
         .rule = "linear: at most the shortest contact_time/10; hertz: dt > 0",
         .comment = "time step (0: the shortest contact_time/50, linear only)"},
        {.name = "seed",
         .access = field<&R::seed>(),
         .rule = "0 <= seed <= 2^63 - 1",
         .comment = "seed of the initial placement"},
    };
    static const Schema<R> schema{"run", keys, {}};
    return schema;
}

const Schema<OutputSpec>& output_schema() {
    using O = OutputSpec;
    static const Key<O> keys[] = {
        {.name = "tracer_interval",
         .access = field<&O::tracer_interval>(),
         .unit = "s",
         .range = above(0.0),
         .rule = "at least dt",
         .comment = "between tracer records"},
        {.name = "snapshot_interval",
         .access = field<&O::snapshot_interval>(),
         .unit = "s",
         .range = at_least(0.0).noted("0: none"),
         .rule = "0, or at least dt",
         .comment = "between all-particle snapshots (0: none)"},
        {.name = "observable_interval",
         .access = field<&O::observable_interval>(),
         .unit = "s",
         .range = above(0.0),
         .rule = "at least dt",
         .comment = "between observable records"},
    };
    static const Schema<O> schema{"output", keys, {}};
    return schema;
}

}  // namespace peptkit::sim::detail
