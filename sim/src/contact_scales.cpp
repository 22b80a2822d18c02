// The contacts' scales against the beads and the time step (contact_scales.hpp).
#include "peptkit/sim/contact_scales.hpp"

#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/quoted_text.hpp"

namespace peptkit::sim {

double largest_bead_speed(double gravity, double radius, double omega, bool walls_turn) {
    return std::sqrt(2.0 * std::abs(gravity) * 2.0 * radius) +
           (walls_turn ? std::abs(omega) * radius : 0.0);
}

template <ContactModelType M>
ContactScaleReport check_contact_scales(const M& model, const std::vector<SpeciesBead>& beads,
                                        double v, double dt, const std::string& where) {
    using N = typename M::Normal;
    ContactScaleReport report;
    report.largest_speed = v;
    const auto percent = [](double x) { return core::format_g(100.0 * x, 3) + " %"; };
    const int s = static_cast<int>(beads.size());
    for (int a = 0; a < s; ++a) {
        const SpeciesBead& ba = beads[static_cast<std::size_t>(a)];
        if (v * dt >= 0.5 * ba.radius) {
            throw core::ParameterError(where + ": a bead of \"" + core::quoted_text(ba.name) +
                                       "\" at " + core::format_g(v, 3) + " m/s moves " +
                                       core::format_g(v * dt * 1e3, 3) + " mm in a step of " +
                                       core::format_g(dt) +
                                       " s, half its radius or more: shorten run.dt");
        }
        for (int b = a; b <= s; ++b) {
            const bool wall = b == s;
            const SpeciesBead& bb = wall ? ba : beads[static_cast<std::size_t>(b)];
            const double m = wall ? ba.mass : ba.mass * bb.mass / (ba.mass + bb.mass);
            const double r = wall ? ba.radius : ba.radius * bb.radius / (ba.radius + bb.radius);
            const double smaller = std::min(ba.radius, bb.radius);
            const auto& pair = model.pair(a, b).normal;
            const double overlap = N::max_overlap(pair, m, r, v);
            const std::string what =
                "contact between \"" + core::quoted_text(ba.name) + "\" and \"" +
                (wall ? std::string(wall_name) : core::quoted_text(bb.name)) + "\"";
            const std::string at =
                " at " + core::format_g(v, 3) + " m/s (the largest speed in this drum)";
            if (overlap >= smaller) {
                throw core::ParameterError(
                    where + ": " + what + ": a collision" + at + " would overlap by " +
                    core::format_g(overlap * 1e3, 3) + " mm, " + percent(overlap / smaller) +
                    " of the " + (wall ? "bead's" : "smaller bead's") + " radius: " +
                    (wall ? "its centre could go through the wall" : "the beads could pass") +
                    "; a shorter contact time or a stiffer material keeps them apart");
            }
            if (overlap > 0.5 * smaller) {
                report.warnings.push_back(where + ": " + what + ": a collision" + at +
                                          " may overlap by " + core::format_g(overlap * 1e3, 3) +
                                          " mm, " + percent(overlap / smaller) +
                                          " of the radius (a soft contact)");
            }
            if constexpr (std::is_same_v<N, HertzNormal>) {
                const double duration = N::duration(pair, m, r, v);
                if (dt > duration / 10.0) {
                    throw core::ParameterError(
                        where + ": run.dt = " + core::format_g(dt) + " s: the " + what + " lasts " +
                        core::format_g(duration) + " s" + at +
                        ", fewer than 10 steps (allowed: dt <= " + core::format_g(duration / 10.0) +
                        " s)");
                }
                if (dt > duration / 20.0) {
                    report.warnings.push_back(where + ": run.dt = " + core::format_g(dt) +
                                              " s: the " + what + " lasts " +
                                              core::format_g(duration) + " s" + at +
                                              ", fewer than 20 steps; 50 is the usual "
                                              "resolution");
                }
            }
        }
    }
    return report;
}

template ContactScaleReport check_contact_scales(const LinearModel&,
                                                 const std::vector<SpeciesBead>&, double, double,
                                                 const std::string&);
template ContactScaleReport check_contact_scales(const HertzMindlinModel&,
                                                 const std::vector<SpeciesBead>&, double, double,
                                                 const std::string&);

}  // namespace peptkit::sim
