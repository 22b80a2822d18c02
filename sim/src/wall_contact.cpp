#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

void WallContacts::add(const WallContact& c) {
    if (size < capacity) {
        items[static_cast<std::size_t>(size++)] = c;
        return;
    }
    std::size_t shallowest = 0;
    for (std::size_t i = 1; i < items.size(); ++i) {
        if (items[i].overlap < items[shallowest].overlap) shallowest = i;
    }
    if (c.overlap > items[shallowest].overlap) items[shallowest] = c;
}

}  // namespace peptkit::sim
