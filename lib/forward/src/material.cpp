#include "peptkit/forward/material.hpp"

#include <array>
#include <cmath>

#include "peptkit/core/error.hpp"

namespace peptkit::forward {

namespace {

constexpr double avogadro = 6.02214076e23;            // 1/mol
constexpr double electron_radius = 2.8179403262e-13;  // cm
constexpr double pi = 3.14159265358979323846;

// sigma_KN in cm^2 per electron at k = E / (m_e c^2).
double klein_nishina(double k) {
    const double a = 1.0 + 2.0 * k;
    const double l = std::log(a);
    const double s = (1.0 + k) / (k * k) * (2.0 * (1.0 + k) / a - l / k) + l / (2.0 * k) -
                     (1.0 + 3.0 * k) / (a * a);
    return 2.0 * pi * electron_radius * electron_radius * s;
}

// 511 keV is taken as m_e c^2 (510.999 keV): k = p.
const double kn_511 = klein_nishina(1.0);

// mu/rho at 511 keV: Hubbell & Seltzer's values at 0.5 and 0.6 MeV interpolated log-log
// (water 9.687e-2 and 8.956e-2, iron 8.414e-2 and 7.704e-2, aluminium 8.445e-2 and
// 7.802e-2, PMMA 9.406e-2 and 8.697e-2, polyethylene 9.947e-2 and 9.198e-2 cm^2/g); glass:
// see its entry.
const std::array<Material, 6> material_table = {{
    {"water", "liquid water", 1.000, 0.55508, 0.09597},
    {"glass",
     "soda-lime glass (72 % SiO2, 14 % Na2O, 9 % CaO, 4 % MgO, 1 % Al2O3 by mass), as glass "
     "beads are; the Klein-Nishina part for its Z/A plus a rest between those of aluminium and "
     "water",
     2.50, 0.49697, 0.08613},
    {"perspex", "PMMA (Perspex, Plexiglas, Lucite)", 1.19, 0.53937, 0.09318},
    {"aluminium", "aluminium", 2.699, 0.48181, 0.08366},
    {"steel", "iron (carbon steel; stainless steels differ by about 1 %)", 7.874, 0.46557, 0.08326},
    {"polyethylene", "polyethylene (the GATE Forte model's phantom)", 0.94, 0.57034, 0.09854},
}};

}  // namespace

double klein_nishina_ratio(double p) {
    return klein_nishina(p) / kn_511;
}

double Material::compton_per_mm(double fill) const {
    // electrons per cm^3 times cm^2, per cm; 0.1 to per mm.
    return 0.1 * avogadro * z_over_a * density * fill * kn_511;
}

std::span<const Material> materials() {
    return material_table;
}

const Material& find_material(std::string_view name) {
    for (const Material& m : material_table) {
        if (m.name == name) return m;
    }
    throw core::ParameterError("unknown material '" + std::string(name) +
                               "' (known: " + material_names() + ")");
}

std::string material_names() {
    std::string s;
    for (const Material& m : material_table) {
        if (!s.empty()) s += ", ";
        s += m.name;
    }
    return s;
}

}  // namespace peptkit::forward
