#include "peptkit/forward/medium.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/text_items.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::forward {

namespace {

// X:Y:Z, rounding errors of a rotation (below 1e-12) shown as 0.
std::string vec3(const Eigen::Vector3d& v) {
    auto f = [](double x) { return core::format_g(std::abs(x) < 1e-12 ? 0.0 : x); };
    return f(v.x()) + ":" + f(v.y()) + ":" + f(v.z());
}

// One key=value item of a region's text; an error names the text and the key.
struct Items {
    std::string_view spec;
    std::vector<std::pair<std::string, std::string>> kv;

    [[noreturn]] void fail(const std::string& what) const {
        throw core::ParameterError("medium '" + std::string(spec) + "': " + what);
    }
    const std::string* find(std::string_view key) const {
        for (const auto& [k, v] : kv) {
            if (k == key) return &v;
        }
        return nullptr;
    }
    double number(std::string_view key, const std::string& v, bool positive) const {
        const auto x = core::parse_number(v);
        if (!x || !std::isfinite(*x) || (positive && !(*x > 0.0))) {
            fail(std::string(key) + ": expected " + (positive ? "a number > 0" : "a number") +
                 ", got '" + v + "'");
        }
        return *x;
    }
    std::optional<double> positive(std::string_view key, bool required) const {
        const std::string* v = find(key);
        if (!v) {
            if (required) fail("needs " + std::string(key) + "=... (mm)");
            return std::nullopt;
        }
        return number(key, *v, true);
    }
    // X:Y:Z
    std::optional<Eigen::Vector3d> triple(std::string_view key, bool positive_values) const {
        const std::string* v = find(key);
        if (!v) return std::nullopt;
        const auto parts = core::split_items(*v, ':');
        if (parts.size() != 3) {
            fail(std::string(key) + ": expected three numbers X:Y:Z, got '" + *v + "'");
        }
        Eigen::Vector3d r;
        for (int k = 0; k < 3; ++k) {
            r[k] = number(key, std::string(parts[static_cast<std::size_t>(k)]), positive_values);
        }
        return r;
    }
};

Items split_spec(std::string_view spec, std::string_view& kind) {
    Items it{spec, {}};
    const std::size_t colon = spec.find(':');
    if (colon == std::string_view::npos) {
        it.fail("expected SHAPE:KEY=VALUE,... with SHAPE cylinder or box");
    }
    kind = core::trim(spec.substr(0, colon));
    if (kind != "cylinder" && kind != "box") {
        it.fail("unknown shape '" + std::string(kind) + "' (expected cylinder or box)");
    }
    for (std::string_view item : core::split_items(spec.substr(colon + 1), ',')) {
        item = core::trim(item);
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos) {
            it.fail("expected KEY=VALUE, got '" + std::string(item) + "'");
        }
        const std::string key(core::trim(item.substr(0, eq)));
        const std::string value(core::trim(item.substr(eq + 1)));
        static constexpr std::array<std::string_view, 6> cylinder_keys = {
            "radius", "length", "material", "fill", "axis", "centre"};
        static constexpr std::array<std::string_view, 4> box_keys = {"size", "material", "fill",
                                                                     "centre"};
        const std::span<const std::string_view> keys =
            kind == "cylinder" ? std::span<const std::string_view>(cylinder_keys)
                               : std::span<const std::string_view>(box_keys);
        bool known = false;
        for (std::string_view k : keys) known = known || k == key;
        if (!known) {
            std::string list;
            for (std::string_view k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
            it.fail("unknown key '" + key + "' for a " + std::string(kind) + " (keys: " + list +
                    ")");
        }
        if (it.find(key)) it.fail(key + " given twice");
        it.kv.emplace_back(key, value);
    }
    return it;
}

}  // namespace

std::string CylinderShape::describe() const {
    return "cylinder radius " + core::format_g(radius) + " mm, length " + core::format_g(length) +
           " mm, centre " + vec3(centre) + ", axis " + vec3(axis);
}

std::string BoxShape::describe() const {
    std::string s = "box " + core::format_g(2 * half.x()) + " x " + core::format_g(2 * half.y()) +
                    " x " + core::format_g(2 * half.z()) + " mm, centre " + vec3(centre);
    if (!axes.isIdentity(1e-12)) {
        s += ", axes " + vec3(axes.col(0)) + " " + vec3(axes.col(1)) + " " + vec3(axes.col(2));
    }
    return s;
}

MediumRegion MediumRegion::make(Shape shape, const Material& material, double fill) {
    if (!(fill > 0.0 && fill <= 1.0)) {
        throw core::ParameterError("medium: fill fraction must be in (0, 1], got " +
                                   core::format_g(fill));
    }
    const bool ok = std::visit(
        [](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, CylinderShape>) {
                return s.radius > 0.0 && s.length > 0.0 && std::isfinite(s.radius) &&
                       std::isfinite(s.length) && std::abs(s.axis.norm() - 1.0) < 1e-9;
            } else {
                return (s.half.array() > 0.0).all() && s.half.allFinite();
            }
        },
        shape);
    if (!ok) throw core::ParameterError("medium: a region's sizes must be finite and > 0");
    MediumRegion r;
    r.shape = std::move(shape);
    r.material = &material;
    r.fill = fill;
    r.mu = {material.compton_per_mm(fill), material.rest_per_mm(fill)};
    return r;
}

std::string MediumRegion::describe() const {
    return std::visit([](const auto& s) { return s.describe(); }, shape) + ", " +
           std::string(material->name) + (fill < 1.0 ? " at fill " + core::format_g(fill) : "") +
           " (mu " + core::format_g(mu.total()) + " /mm at 511 keV, Compton " +
           core::format_g(mu.compton) + ")";
}

HeadCovers HeadCovers::make(const Material& material, double thickness) {
    if (!(thickness > 0.0) || !std::isfinite(thickness)) {
        throw core::ParameterError("covers: thickness must be > 0 mm, got " +
                                   core::format_g(thickness));
    }
    HeadCovers c;
    c.material = &material;
    c.thickness = thickness;
    c.mu = {material.compton_per_mm(), material.rest_per_mm()};
    return c;
}

std::string HeadCovers::describe() const {
    if (!present()) return "none";
    return core::format_g(thickness) + " mm of " + std::string(material->name) + " (mu " +
           core::format_g(mu.total()) + " /mm at 511 keV; attenuation only)";
}

void Medium::validate() const {
    if (regions.size() > max_regions) {
        throw core::ParameterError("medium: at most " + std::to_string(max_regions) +
                                   " regions, got " + std::to_string(regions.size()));
    }
}

// The upper bound adds every region's longest length (where regions overlap a piece is counted
// twice: still a bound). The lower bound: a ray stays inside each region i that holds every
// start for at least lo_i; sorted so that lo_(1) <= lo_(2) <= ..., on [lo_(k-1), lo_(k)) it is
// inside the regions (k), (k+1), ... at least, so the region that fills it (the latest that
// holds it) comes no earlier than the latest of them, I_k, and its mu is at least the smallest
// of the regions from I_k on. Every length is cut at `reach`, where the ray may stop (a
// detector).
Bounds Medium::depth_bounds(const RayBundle& b, double reach) const {
    const std::size_t n = regions.size();
    std::array<Bounds, max_regions> len{};
    std::array<std::size_t, max_regions> held{};
    std::size_t m = 0;
    double hi = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        len[i] = regions[i].length_bounds(b);
        len[i].lo = std::min(len[i].lo, std::max(reach, 0.0));
        hi += len[i].hi * regions[i].mu.total();
        if (len[i].lo > 0.0) held[m++] = i;
    }
    // By lo (insertion sort: at most max_regions).
    for (std::size_t k = 1; k < m; ++k) {
        for (std::size_t j = k; j > 0 && len[held[j]].lo < len[held[j - 1]].lo; --j) {
            std::swap(held[j], held[j - 1]);
        }
    }
    double lo = 0.0, from = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
        std::size_t latest = 0;
        for (std::size_t j = k; j < m; ++j) latest = std::max(latest, held[j]);
        double mu = std::numeric_limits<double>::infinity();
        for (std::size_t j = latest; j < n; ++j) mu = std::min(mu, regions[j].mu.total());
        const double to = len[held[k]].lo;
        lo += mu * (to - from);
        from = to;
    }
    return {std::min(lo, hi), hi};
}

Medium Medium::placed(const Placement& placement, const Eigen::Vector3d& fov_centre) const {
    Medium m = *this;
    const Eigen::Vector3d t = placement.to_scanner(Eigen::Vector3d::Zero(), fov_centre);
    for (MediumRegion& r : m.regions) {
        r.shape = std::visit([&](const auto& s) { return Shape(s.moved(placement.rotation, t)); },
                             r.shape);
    }
    return m;
}

Medium Medium::shifted(const Eigen::Vector3d& s) const {
    Medium m = *this;
    for (MediumRegion& r : m.regions) {
        r.shape = std::visit(
            [&](const auto& x) { return Shape(x.moved(Eigen::Matrix3d::Identity(), s)); }, r.shape);
    }
    return m;
}

std::string Medium::describe() const {
    std::string s;
    if (regions.empty()) s = "none (no object scatter, trues not attenuated)";
    for (std::size_t i = 0; i < regions.size(); ++i) {
        s += (i ? "; " : "") + ("region " + std::to_string(i + 1) + ": ") + regions[i].describe();
    }
    s += "; head covers: " + covers.describe();
    return s;
}

MediumRegion parse_medium_region(std::string_view spec) {
    std::string_view kind;
    const Items it = split_spec(spec, kind);
    const std::string* name = it.find("material");
    if (!name) it.fail("needs material=NAME (" + material_names() + ")");
    const Material* material = nullptr;
    try {
        material = &find_material(*name);
    } catch (const core::ParameterError& e) {
        it.fail(std::string("material: ") + e.what());
    }
    double fill = 1.0;
    if (const std::string* f = it.find("fill")) {
        fill = it.number("fill", *f, true);
        if (!(fill <= 1.0)) it.fail("fill: expected a fraction in (0, 1], got '" + *f + "'");
    }
    const Eigen::Vector3d centre = it.triple("centre", false).value_or(Eigen::Vector3d::Zero());
    if (kind == "cylinder") {
        CylinderShape c;
        c.centre = centre;
        c.radius = *it.positive("radius", true);
        c.length = *it.positive("length", true);
        if (const std::string* a = it.find("axis")) {
            if (*a == "x" || *a == "y" || *a == "z") {
                c.axis = Eigen::Vector3d::Unit(*a == "x" ? 0 : *a == "y" ? 1 : 2);
            } else {
                const auto parts = core::split_items(*a, ':');
                if (parts.size() != 3) {
                    it.fail("axis: expected x, y, z or AX:AY:AZ, got '" + *a + "'");
                }
                Eigen::Vector3d v;
                for (int k = 0; k < 3; ++k) {
                    v[k] =
                        it.number("axis", std::string(parts[static_cast<std::size_t>(k)]), false);
                }
                if (!(v.norm() > 0.0)) it.fail("axis: the vector must not be zero");
                c.axis = v.normalized();
            }
        }
        return MediumRegion::make(c, *material, fill);
    }
    BoxShape b;
    b.centre = centre;
    const auto size = it.triple("size", true);
    if (!size) it.fail("needs size=WX:WY:WZ (mm)");
    b.half = 0.5 * *size;
    return MediumRegion::make(b, *material, fill);
}

HeadCovers parse_head_covers(std::string_view spec) {
    const std::size_t colon = spec.rfind(':');
    if (colon == std::string_view::npos) {
        throw core::ParameterError("covers '" + std::string(spec) +
                                   "': expected MATERIAL:THICKNESS_MM (e.g. aluminium:1)");
    }
    const Material& m = find_material(core::trim(spec.substr(0, colon)));
    const auto t = core::parse_number(spec.substr(colon + 1));
    if (!t || !(*t > 0.0) || !std::isfinite(*t)) {
        throw core::ParameterError("covers '" + std::string(spec) +
                                   "': thickness: expected a number > 0 (mm), got '" +
                                   std::string(spec.substr(colon + 1)) + "'");
    }
    return HeadCovers::make(m, *t);
}

}  // namespace peptkit::forward
