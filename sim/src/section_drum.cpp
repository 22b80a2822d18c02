// The analytic drum of sections (contact rules and feature ids in section_drum.hpp).
#include "peptkit/sim/section_drum.hpp"

#include <cmath>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::sim {

namespace {

std::int64_t feature_id(std::int64_t slot, std::int64_t local) {
    return (slot << 32) | local;
}

}  // namespace

SectionDrum::SectionDrum(const DrumSpec& spec) {
    if (spec.sections.empty()) throw core::ParameterError("drum: at least one section is needed");
    periodic_ = spec.axial == AxialBoundary::periodic;
    z_.push_back(0.0);
    for (std::size_t i = 0; i < spec.sections.size(); ++i) {
        const std::string where = "drum.section[" + std::to_string(i) + "]";
        const SectionSpec& s = spec.sections[i];
        section_.push_back(CrossSection::from_spec(s, where));
        if (!(s.width > 0.0) || !std::isfinite(s.width)) {
            throw core::ParameterError(where + ": width must be > 0 m, got " +
                                       core::format_g(s.width));
        }
        z_.push_back(z_.back() + s.width);
        volume_ += section_.back().area() * s.width;
    }
    length_ = z_.back();
    const std::size_t n = section_.size();

    // Runs of the same outline share one side wall (one set of feature ids).
    segment_.assign(n, 0);
    wall_shape_.assign(n, 0);
    for (std::size_t j = 1; j < n; ++j) {
        const bool same = section_[j].same_outline(section_[j - 1]);
        segment_[j] = same ? segment_[j - 1] : segment_[j - 1] + 1;
        wall_shape_[j] = same ? wall_shape_[j - 1] : static_cast<int>(j);
    }
    const bool wrap_same = section_[n - 1].same_outline(section_[0]);
    if (periodic_ && wrap_same && segment_[n - 1] != 0) {
        const int last = segment_[n - 1];
        for (std::size_t j = 0; j < n; ++j) {
            if (segment_[j] == last) {
                segment_[j] = 0;
                wall_shape_[j] = 0;
            }
        }
    }
    wall_.assign(n + 1, 0);
    for (std::size_t b = 1; b < n; ++b) wall_[b] = !section_[b].same_outline(section_[b - 1]);
    wall_[0] = wall_[n] = periodic_ ? !wrap_same : 1;

    Vec2 lo = section_[0].bounds_min(), hi = section_[0].bounds_max();
    for (const CrossSection& s : section_) {
        lo = lo.cwiseMin(s.bounds_min());
        hi = hi.cwiseMax(s.bounds_max());
    }
    lo_ = Vec3(lo.x(), lo.y(), 0.0);
    hi_ = Vec3(hi.x(), hi.y(), length_);
}

int SectionDrum::section_at(double z) const {
    const int last = section_count() - 1;
    int j = 0;
    while (j < last && z >= z_[static_cast<std::size_t>(j + 1)]) ++j;
    return j;
}

namespace {

// z wrapped into [0, period).
double wrap(double z, double period) {
    double w = z - period * std::floor(z / period);
    return w < period ? w : 0.0;
}

}  // namespace

int SectionDrum::section_of(const Vec3& c) const {
    return section_at(periodic_ ? wrap(c.z(), length_) : c.z());
}

bool SectionDrum::contains(const Vec3& c) const {
    double z = c.z();
    if (periodic_) {
        z = wrap(z, length_);
    } else if (!(z > 0.0 && z < length_)) {
        return false;
    }
    return section_[static_cast<std::size_t>(section_at(z))].contains(Vec2(c.x(), c.y()));
}

template <bool may_cross>
inline int SectionDrum::section_contacts(const Vec3& c, double zw, double r, int j,
                                         WallContacts& out) const {
    const auto ju = static_cast<std::size_t>(j);
    const Vec2 p(c.x(), c.y());

    // The side wall at the centre's height.
    OutlinePoints side;
    const NearestResult found = side_outline(j).nearest(p, r, side);
    const std::int64_t slot = 2 * static_cast<std::int64_t>(segment_[ju]);
    if (!found.inside) [[unlikely]] {
        // A centre outside its section's outline: out by the shortest way (section_drum.hpp),
        // back through the side wall or across a junction plane into the section beyond it,
        // whose contacts it then gets.
        if constexpr (may_cross) {
            const Crossing way = way_out(p, zw, j, -side.items[0].distance);
            if (way.section != j) return section_contacts<false>(c, way.z, r, way.section, out);
        }
        const OutlinePoint& q = side.items[0];
        out.add({Vec3(q.point.x(), q.point.y(), c.z()), Vec3(q.normal.x(), q.normal.y(), 0.0),
                 r - q.distance, feature_id(slot, q.feature)});
        return 1;
    }
    return inside_contacts(c, zw, r, j, side, nullptr, out);
}

inline int SectionDrum::inside_contacts(const Vec3& c, double zw, double r, int j,
                                        const OutlinePoints& side, const Plan* plan,
                                        WallContacts& out) const {
    const auto ju = static_cast<std::size_t>(j);
    const std::int64_t slot = 2 * static_cast<std::int64_t>(segment_[ju]);
    int added = 0;
    for (int i = 0; i < side.size; ++i) {
        const OutlinePoint& q = side.items[static_cast<std::size_t>(i)];
        out.add({Vec3(q.point.x(), q.point.y(), c.z()), Vec3(q.normal.x(), q.normal.y(), 0.0),
                 r - q.distance, feature_id(slot, q.feature)});
        ++added;
    }

    // The planes below and above the section.
    const int n = section_count();
    if (wall_[ju]) {
        const int across = j > 0 ? j - 1 : (periodic_ ? n - 1 : -1);
        added += plane_contacts(c, zw, r, j, j, +1, across, out, plan);
    }
    if (wall_[ju + 1]) {
        const int across = j + 1 < n ? j + 1 : (periodic_ ? 0 : -1);
        added += plane_contacts(c, zw, r, j, j + 1, -1, across, out, plan);
    }
    return added;
}

int SectionDrum::contacts(const Vec3& c, double r, WallContacts& out) const {
    const double zw = periodic_ ? wrap(c.z(), length_) : c.z();
    return section_contacts<true>(c, zw, r, section_at(zw), out);
}

SectionDrum::Crossing SectionDrum::way_out(const Vec2& p, double zw, int j,
                                           double side_depth) const {
    Crossing best{j, zw};
    double least = side_depth;
    const int n = section_count();
    // The junction planes below (b = j) and above (b = j + 1) the section, and the section
    // across each: its prism, beyond the plane, is the free space the centre may have come from.
    for (const int side : {+1, -1}) {
        const int b = side > 0 ? j : j + 1;
        if (!wall_[static_cast<std::size_t>(b)]) continue;
        int k = side > 0 ? j - 1 : j + 1;
        double shift = 0.0;  // z of the centre in the frame of section k's own planes
        if (k < 0 || k >= n) {
            if (!periodic_) continue;  // an end wall: nothing across
            k = side > 0 ? n - 1 : 0;
            shift = side > 0 ? length_ : -length_;
        }
        const double h = side * (zw - z_[static_cast<std::size_t>(b)]);  // how far past it
        if (!(h < least)) continue;
        const CrossSection& other = side_outline(k);
        const double d = other.contains(p) ? 0.0 : -other.closest(p).distance;
        const double depth = std::hypot(d, h);
        if (depth < least) {
            least = depth;
            best = {k, zw + shift};
        }
    }
    return best;
}

int SectionDrum::plane_contacts(const Vec3& c, double zw, double r, int j, int b, int side,
                                int across, WallContacts& out, const Plan* plan) const {
    const double zb = z_[static_cast<std::size_t>(b)];
    const double h = side * (zw - zb);  // height above the plane on the sphere's side
    if (h >= r) return 0;
    const double z_plane = c.z() + (zb - zw);  // the plane in the sphere's periodic image
    const int n = section_count();
    const std::int64_t slot = 2 * static_cast<std::int64_t>(periodic_ ? b % n : b) + 1;
    const int from_above = side > 0 ? 1 : 0;
    const Vec2 p(c.x(), c.y());
    const auto plane = [&] {
        out.add({Vec3(p.x(), p.y(), z_plane), Vec3(0.0, 0.0, side), r - h,
                 feature_id(slot, from_above)});
        return 1;
    };
    // An end wall, or a centre that has crossed the junction plane from this section's side
    // (way_out(): its (x, y) lies outside the section across, so the wall is the plane there).
    if (across < 0 || h < 0.0) return plane();

    // A junction: the plane where p is outside the section across, else its ridge.
    const CrossSection& own = section_[static_cast<std::size_t>(j)];
    const CrossSection& other = section_[static_cast<std::size_t>(across)];
    OutlinePoints ridge;
    const double reach = std::sqrt(r * r - h * h);
    if (plan != nullptr) {
        const auto k = static_cast<std::size_t>(side > 0 ? 0 : 1);
        if (!plan->across_inside[k]) return plane();
        other.nearest_among(p, reach, plan->ridge[k], ridge);
    } else if (!other.nearest(p, reach, ridge).inside) {
        return plane();
    }
    int added = 0;
    for (int i = 0; i < ridge.size; ++i) {
        const OutlinePoint& q = ridge.items[static_cast<std::size_t>(i)];
        if (!own.contains(q.point)) continue;
        const Vec3 to_centre(p.x() - q.point.x(), p.y() - q.point.y(), zw - zb);
        const double dist = to_centre.norm();
        out.add({Vec3(q.point.x(), q.point.y(), z_plane), to_centre / dist, r - dist,
                 feature_id(slot, 2 + 2 * static_cast<std::int64_t>(q.feature) + from_above)});
        ++added;
    }
    return added;
}

SectionDrum::Plan SectionDrum::plan(const Vec3& c, double r, double margin) const {
    const double zw = periodic_ ? wrap(c.z(), length_) : c.z();
    const int j = section_at(zw);
    const Vec2 p(c.x(), c.y());
    const CrossSection& own = side_outline(j);
    const auto plannable = [](const CrossSection& s) {
        return s.vertex_count() <= CrossSection::most_planned_edges;
    };
    if (!plannable(own) || !(own.closest(p).distance > margin)) return {};
    Plan plan;
    plan.side = own.edges_within(p, r + margin);
    const int n = section_count();
    for (std::size_t k = 0; k < 2; ++k) {
        const int b = k == 0 ? j : j + 1;
        if (!wall_[static_cast<std::size_t>(b)]) continue;
        const int across = k == 0 ? (j > 0 ? j - 1 : (periodic_ ? n - 1 : -1))
                                  : (j + 1 < n ? j + 1 : (periodic_ ? 0 : -1));
        if (across < 0) continue;  // an end wall: the plane alone, whatever the plan
        const CrossSection& other = section_[static_cast<std::size_t>(across)];
        if (!plannable(other)) return {};
        const double d = other.closest(p).distance;
        if (!(std::abs(d) > margin)) return {};
        plan.across_inside[k] = d > 0.0 ? 1 : 0;
        plan.ridge[k] = other.edges_within(p, r + margin);
    }
    plan.section = j;
    return plan;
}

int SectionDrum::contacts(const Vec3& c, double r, const Plan& plan, WallContacts& out) const {
    const double zw = periodic_ ? wrap(c.z(), length_) : c.z();
    const int j = section_at(zw);
    if (plan.section != j) return section_contacts<true>(c, zw, r, j, out);
    OutlinePoints side;
    side_outline(j).nearest_among(Vec2(c.x(), c.y()), r, plan.side, side);
    return inside_contacts(c, zw, r, j, side, &plan, out);
}

}  // namespace peptkit::sim
