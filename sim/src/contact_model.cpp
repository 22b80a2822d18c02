// The per-pair table of a contact model from a scenario's contact spec (contact_model.hpp).
#include "peptkit/sim/contact_model.hpp"

#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/quoted_text.hpp"

namespace peptkit::sim {

template <class N, class T, class R>
ContactModel<N, T, R>::ContactModel(const ContactSpec& spec,
                                    const std::vector<std::string>& species, double dt)
    : species_(static_cast<int>(species.size())), clip_(spec.clip_normal_force), dt_(dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw core::ParameterError("time step must be positive, not " + core::format_g(dt));
    }
    const int s = species_;
    table_.resize(static_cast<std::size_t>((s + 1) * (s + 1)));
    for (int a = 0; a < s; ++a) {
        for (int b = a; b <= s; ++b) {
            const bool wall = b == s;
            const ResolvedPair r = resolve_pair(spec, species, a, wall ? -1 : b);
            Pair p;
            try {
                if (!(r.friction >= 0.0) || !std::isfinite(r.friction)) {
                    throw core::ParameterError("friction must not be negative, not " +
                                               core::format_g(r.friction));
                }
                p.normal = N::make(r);
                p.tangential = T::make(r, p.normal, spec);
                p.rolling = R::make(r);
                p.friction = r.friction;
            } catch (const core::ParameterError& e) {
                const std::string other =
                    wall ? std::string(wall_name) : species[static_cast<std::size_t>(b)];
                throw core::ParameterError(
                    "contact between \"" + core::quoted_text(species[static_cast<std::size_t>(a)]) +
                    "\" and \"" + core::quoted_text(other) + "\": " + e.what());
            }
            table_[static_cast<std::size_t>(a * (s + 1) + b)] = p;
            table_[static_cast<std::size_t>(b * (s + 1) + a)] = p;
        }
    }
}

const char* model_name(ContactModelKind kind) {
    return kind == ContactModelKind::hertz ? "hertz" : "linear";
}

template class ContactModel<LinearNormal, LinearTangential, ConstantTorqueRolling>;
template class ContactModel<HertzNormal, MindlinTangential, ConstantTorqueRolling>;

}  // namespace peptkit::sim
