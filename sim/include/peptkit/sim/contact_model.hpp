// A contact model composed of parts (as LAMMPS's granular sub-models and MercuryDPM's
// Species<Normal, Friction, ...>, but at compile time): a normal part N, a tangential part T and
// a rolling part R, each a small type in its own header, and a table of their parameters per
// pair of species and per species-wall pair (HOOMD's per-type-pair parameters). One contact
// loop (force_loop.hpp) runs over any model and any wall shape; there is no virtual call per
// contact.
//
// For a contact (contact_input.hpp) with v_n = -v.n the speed of approach and v_t = v - (v.n) n:
//     f_n = N::force(v_n), then f_n = max(0, f_n) if clip_normal_force (the default);
//     F   = f_n n + T::force(cap = mu max(0, f_n), v_t)   (mu: the pair's sliding friction);
//     M_r = R::torque(max(0, f_n))                        (the rolling torque on the particle).
// The parts:
//   normal      LinearNormal (linear_normal.hpp), HertzNormal (hertz_normal.hpp);
//   tangential  LinearTangential (linear_tangential.hpp), MindlinTangential
//   (mindlin_tangential.hpp),
//               both the Cundall-Strack history spring of tangential_spring.hpp;
//   rolling     ConstantTorqueRolling (rolling_resistance.hpp).
// The models (contact.model of a scenario): LinearModel = linear normal + linear tangential,
// HertzMindlinModel = Hertz normal + Mindlin tangential, both with the rolling resistance (off
// where mu_r = 0).
//
// Per-contact state: what the parts declare, composed into State (here the tangential spring's
// elongation; the normal and rolling parts are stateless). The neighbour list's entries, the
// wall memory and the checkpoints hold a State per contact, as numbers through State::save and
// State::load. The parameter table is indexed (a, b) with a, b species indices, b = species()
// for the walls; it is symmetric.
#pragma once

#include <concepts>
#include <string>
#include <vector>

#include "peptkit/sim/contact_input.hpp"
#include "peptkit/sim/contact_spec.hpp"
#include "peptkit/sim/hertz_normal.hpp"
#include "peptkit/sim/linear_normal.hpp"
#include "peptkit/sim/linear_tangential.hpp"
#include "peptkit/sim/mindlin_tangential.hpp"
#include "peptkit/sim/rolling_resistance.hpp"

namespace peptkit::sim {

// The state of a stateless part.
struct NoState {
    static constexpr int doubles = 0;
    void save(double*) const {}
    void load(const double*) {}
};

template <class N, class T, class R>
class ContactModel {
  public:
    using Normal = N;
    using Tangential = T;
    using Rolling = R;

    struct Pair {
        typename N::Pair normal;
        typename T::Pair tangential;
        typename R::Pair rolling;
        double friction;  // mu
    };

    struct State {
        typename T::State tangential;
        static constexpr int doubles = T::State::doubles;
        void save(double* out) const { tangential.save(out); }
        void load(const double* in) { tangential.load(in); }
    };

    // The table of every pair for these species (names in the scenario's order) from the spec;
    // dt (s) is the time step the tangential parts integrate over. Throws ParameterError for a
    // value out of its range (naming the pair).
    ContactModel(const ContactSpec& spec, const std::vector<std::string>& species, double dt);

    // The force and rolling torque on the particle of one contact; advances the state.
    [[gnu::always_inline]] ContactForce operator()(const Pair& p, const ContactInput& in,
                                                   State& s) const {
        const double v_dot_n = in.velocity.dot(in.normal);
        double f_n = N::force(p.normal, in, -v_dot_n);
        if (clip_) f_n = f_n > 0.0 ? f_n : 0.0;
        const Vec3 v_t = in.velocity - v_dot_n * in.normal;
        const double pushing = f_n > 0.0 ? f_n : 0.0;
        ContactForce out;
        out.force = f_n * in.normal +
                    T::force(p.tangential, p.friction * pushing, in, v_t, dt_, s.tangential);
        out.rolling_torque = R::torque(p.rolling, in, pushing);
        return out;
    }

    int species() const { return species_; }
    // The pair of species a and b; b = species() for the walls.
    const Pair& pair(int a, int b) const {
        return table_[static_cast<std::size_t>(a * (species_ + 1) + b)];
    }
    const Pair& wall_pair(int a) const { return pair(a, species_); }
    bool clips_normal_force() const { return clip_; }
    double dt() const { return dt_; }

  private:
    std::vector<Pair> table_;  // (species + 1)^2, symmetric
    int species_ = 0;
    bool clip_ = true;
    double dt_ = 0.0;
};

using LinearModel = ContactModel<LinearNormal, LinearTangential, ConstantTorqueRolling>;
using HertzMindlinModel = ContactModel<HertzNormal, MindlinTangential, ConstantTorqueRolling>;

// What the engine needs of a model.
template <class M>
concept ContactModelType = requires(const M& m, const typename M::Pair& p, const ContactInput& in,
                                    typename M::State& s, double* out, const double* in_values) {
    { m(p, in, s) } -> std::same_as<ContactForce>;
    { m.pair(0, 0) } -> std::same_as<const typename M::Pair&>;
    { m.wall_pair(0) } -> std::same_as<const typename M::Pair&>;
    { m.species() } -> std::same_as<int>;
    { M::State::doubles } -> std::convertible_to<int>;
    s.save(out);
    s.load(in_values);
};

static_assert(ContactModelType<LinearModel>);
static_assert(ContactModelType<HertzMindlinModel>);

// The model kind's name in scenarios and checkpoints ("linear", "hertz").
const char* model_name(ContactModelKind kind);

}  // namespace peptkit::sim
