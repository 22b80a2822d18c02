// The axial sections of a drum for the outputs and the measured filling (drum_sections.hpp).
#include "peptkit/sim/drum_sections.hpp"

#include <cmath>
#include <memory>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim/mesh_slab.hpp"

namespace peptkit::sim {

namespace {

constexpr double mesh_length_tolerance = 1e-6;  // m

}  // namespace

DrumSections drum_sections(const DrumSpec& spec, const SectionDrum& drum) {
    DrumSections out;
    out.axial_offset = spec.z_start;
    const int n = drum.section_count();
    for (int j = 0; j < n; ++j) {
        DrumSection s;
        s.name = section_name(spec, static_cast<std::size_t>(j));
        const double start = drum.section_start(j);
        const double end = j + 1 < n ? drum.section_start(j + 1) : drum.length();
        s.z_min = start + spec.z_start;
        s.z_max = end + spec.z_start;
        s.volume = drum.section(j).area() * (end - start);
        auto outline = std::make_shared<CrossSection>(drum.section(j));
        s.side_wall_distance = [outline](const Vec2& p) { return outline->closest(p).distance; };
        out.sections.push_back(std::move(s));
    }
    return out;
}

std::vector<double> mesh_section_planes(const DrumSpec& spec, const TriangleMesh& mesh,
                                        const std::string& where) {
    const double z_lo = mesh.bounds_min().z(), z_hi = mesh.bounds_max().z();
    std::vector<double> z{z_lo};
    if (spec.sections.size() == 1 && spec.sections[0].width == 0.0) {
        z.push_back(z_hi);
        return z;
    }
    for (const SectionSpec& s : spec.sections) z.push_back(z.back() + s.width);
    // Interior planes onto the nearest height of the mesh's vertices within the tolerance.
    for (std::size_t j = 1; j + 1 < z.size(); ++j) {
        double best = mesh_length_tolerance;
        double at = z[j];
        for (const Vec3& v : mesh.vertices()) {
            if (std::abs(v.z() - z[j]) < best) {
                best = std::abs(v.z() - z[j]);
                at = v.z();
            }
        }
        z[j] = at;
    }
    if (!(std::abs(z.back() - z_hi) <= mesh_length_tolerance)) {
        throw core::ParameterError(where + ": drum.section: the mesh sections' widths add up to " +
                                   core::format_g(z.back() - z_lo) + " m, the mesh is " +
                                   core::format_g(z_hi - z_lo) + " m long along z (from " +
                                   core::format_g(z_lo) + " to " + core::format_g(z_hi) +
                                   " m) (allowed: widths that add up to its length, within 1 um)");
    }
    z.back() = z_hi;
    return z;
}

DrumSections drum_sections(const DrumSpec& spec, const MeshWalls& walls) {
    DrumSections out;
    const TriangleMesh& mesh = walls.mesh();
    const std::vector<double> z = mesh_section_planes(spec, mesh, mesh.source());
    for (std::size_t j = 0; j + 1 < z.size(); ++j) {
        DrumSection s;
        s.name = section_name(spec, j);
        s.z_min = z[j];
        s.z_max = z[j + 1];
        s.volume = j + 2 == z.size() ? walls.volume() - mesh_volume_below(mesh, z[j])
                                     : mesh_volume_below(mesh, z[j + 1]) -
                                           (j == 0 ? 0.0 : mesh_volume_below(mesh, z[j]));
        auto slice = std::make_shared<MeshSlice>(mesh, 0.5 * (z[j] + z[j + 1]));
        s.side_wall_distance = [slice](const Vec2& p) { return slice->signed_distance(p); };
        out.sections.push_back(std::move(s));
    }
    return out;
}

}  // namespace peptkit::sim
