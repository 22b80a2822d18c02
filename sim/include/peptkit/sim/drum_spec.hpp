// The drum of a scenario, as plain data: its rotation, gravity, axial boundary and the sections
// placed one after another along its axis (scenario keys [drum] and [[drum.section]],
// docs/scenarios.md). SI units: m, rad, rad/s, m/s^2.
//
// The drum frame's z: the analytic sections follow one another along +z from z_start (0 unless
// given; the Letter's composite drum gives -w, so that its junction is at z = 0, the pentagon at
// z < 0 and the pentagram at z > 0). The mesh sections of a mesh drum follow one another from
// the mesh's lowest z, each over its width (a lone mesh section without a width: the whole
// mesh). Each section has a name (unique; "section0", "section1", ... by index when not given)
// for the outputs (/parameters/section_name, docs/formats.md).
//
// A section is a prism of a cross-section in the (x, y) plane, centred on the z axis: a circle
// of radius R, a regular polygon {n} or a regular star polygon {n/m} of circumradius R (the
// geometry and its formulas: cross_section.hpp), or the whole drum as a closed triangle mesh
// (drum_mesh.hpp, mesh_walls.hpp). A bead of radius r fits in a cross-section when r is below
// its inradius: R for a circle, R cos(pi/n) for a polygon, R cos(pi m/n) / cos(pi (m-1)/n) for a
// star (Coxeter, Regular Polytopes, 1973, ch. 2 for the star polygons).
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <string>
#include <vector>

namespace peptkit::sim {

enum class SectionShape { circle, polygon, star, mesh };
enum class RotationMode { gravity, walls };
enum class AxialBoundary { walls, periodic };

// One section of the drum; the members its shape does not use stay 0 or empty (validate()
// refuses others).
struct SectionSpec {
    std::string name;  // "" : "section<index>" (section_name(); read_scenario fills it)
    SectionShape shape = SectionShape::circle;
    int n = 0;                  // polygon, star: vertices (points)
    int m = 0;                  // star: connect every m-th point, 2 <= m < n/2
    double circumradius = 0.0;  // m, centre to vertex (tip)
    double angle = 0.0;         // rad, first vertex from +y, counter-clockwise about +z
    double width = 0.0;         // m, axial length (a lone mesh section: 0, the mesh's own extent)
    std::string file;           // mesh: the STL file (the same in every mesh section);
                                // read_scenario stores it resolved against the scenario's
                                // folder, as an absolute path

    bool operator==(const SectionSpec&) const = default;
};

struct DrumSpec {
    double omega = 0.0;     // rad/s, about +z
    double gravity = 9.81;  // m/s^2, along -y at time 0
    RotationMode rotation = RotationMode::gravity;
    // Gravity mode: the drum frame's centrifugal and Coriolis forces too (drum_motion.hpp).
    bool fictitious_forces = false;
    AxialBoundary axial = AxialBoundary::walls;
    // m, drum frame: where the first analytic section starts (not with a mesh, whose sections
    // start at its lowest z).
    double z_start = 0.0;
    std::vector<SectionSpec> sections;  // placed one after another along +z from z_start

    bool operator==(const DrumSpec&) const = default;
};

// The name of section i: its own, or "section<i>" when it has none.
std::string section_name(const DrumSpec& drum, std::size_t i);

// Whether the drum is a triangle mesh (its sections are all mesh sections).
bool is_mesh_drum(const DrumSpec& drum);

}  // namespace peptkit::sim
