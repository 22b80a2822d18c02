// The contact law of a scenario, as plain data: which model, its parameters for every pair of
// bead species and for every species against the walls, and the overrides of named pairs
// (scenario keys [contact] and [[contact.pair]], docs/scenarios.md; the physics in
// contact_model.hpp). SI units.
//
// A pair's value is, in order of precedence: the [[contact.pair]] naming it; for a bead-wall
// pair the wall_* key of [contact]; the bead-bead key of [contact]. resolve_pair() applies
// this; the engine builds its per-pair table from it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace peptkit::sim {

// "linear": a linear spring-dashpot normal force (k_n and gamma_n from t_c and e per pair's
// reduced mass) and a linear Cundall-Strack tangential spring (k_t a fixed ratio of k_n).
// "hertz": a Hertz normal force with its damping from e, and a Mindlin tangential spring
// (k_t = 8 G* sqrt(R* delta)), from Young's modulus and Poisson's ratio.
enum class ContactModelKind { linear, hertz };

// The name a pair uses for the walls ([[contact.pair]] between = ["large", "wall"]).
inline constexpr const char* wall_name = "wall";

// One [[contact.pair]]: two species by name (the second may be "wall"), and the values that
// replace the defaults for that pair; unset ones keep the default.
struct PairContactSpec {
    std::string first, second;
    std::optional<double> contact_time;      // s, linear only
    std::optional<double> restitution;       // normal coefficient of restitution, (0, 1]
    std::optional<double> friction;          // sliding friction coefficient, >= 0
    std::optional<double> rolling_friction;  // rolling friction coefficient, >= 0

    bool operator==(const PairContactSpec&) const = default;
};

struct ContactSpec {
    ContactModelKind model = ContactModelKind::linear;
    // Bead-bead pairs.
    double contact_time = 1e-4;  // s, linear: the duration of a binary collision
    double restitution = 0.8;
    double friction = 0.5;
    double rolling_friction = 0.0;
    // Linear: k_t / k_n (and gamma_t / gamma_n); 2/7 gives a solid sphere's tangential
    // oscillation the normal one's period and damping ratio.
    double tangential_stiffness_ratio = 2.0 / 7.0;
    // Hertz: the beads' material (Pa; dimensionless, -1 < nu <= 0.5).
    double youngs_modulus = 0.0;
    double poisson_ratio = 0.25;
    // Bead-wall pairs: unset values are the beads' (wall_friction has always had its own
    // default). The walls' material, for Hertz, likewise.
    double wall_friction = 0.5;
    std::optional<double> wall_contact_time, wall_restitution, wall_rolling_friction;
    std::optional<double> wall_youngs_modulus, wall_poisson_ratio;
    // f_n = max(0, elastic + dashpot): the dashpot never pulls the surfaces together (true, the
    // default, as LIGGGHTS's limitForce and LAMMPS's limit_damping); false: the force may turn
    // attractive at the end of a contact, as in MercuryDPM (a linear rebound is then exactly e).
    bool clip_normal_force = true;
    std::vector<PairContactSpec> pairs;

    bool operator==(const ContactSpec&) const = default;
};

// The values of one pair after the precedence above.
struct ResolvedPair {
    double contact_time = 0.0;  // s (linear)
    double restitution = 0.0;
    double friction = 0.0;
    double rolling_friction = 0.0;
    // Hertz: the two bodies' moduli (the wall's for a bead-wall pair).
    double youngs_modulus_a = 0.0, poisson_ratio_a = 0.0;
    double youngs_modulus_b = 0.0, poisson_ratio_b = 0.0;
    bool wall = false;
};

// The pair of species a and b (indices into `species`, the scenario's species names in order);
// b < 0 for the walls. The pair [[contact.pair]] entries are matched by name in either order.
ResolvedPair resolve_pair(const ContactSpec& spec, const std::vector<std::string>& species, int a,
                          int b);

}  // namespace peptkit::sim
