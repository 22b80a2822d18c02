#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

void WallContacts::add(const WallContact& c) {
    if (size < capacity) {
        items[static_cast<std::size_t>(size++)] = c;
        return;
    }
    // Full: replace the shallowest if this one is deeper (never in the drums of a scenario,
    // where a sphere touches at most a few faces).
    std::size_t k = 0;
    for (std::size_t i = 1; i < items.size(); ++i) {
        if (items[i].overlap < items[k].overlap) k = i;
    }
    if (c.overlap > items[k].overlap) items[k] = c;
}

}  // namespace peptkit::sim
