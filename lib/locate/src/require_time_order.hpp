// The separations need their locations in time order: an InputError naming the first location
// that is earlier than the one before it.
#pragma once

#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/location_block.hpp"

namespace peptkit::locate {

inline void require_time_order(const core::LocationBlock& l, const char* what) {
    for (std::size_t i = 1; i < l.size(); ++i) {
        if (l.t[i] < l.t[i - 1]) {
            throw core::InputError(
                std::string(what) + ": location " + std::to_string(i) +
                " is earlier than the one before it (the locations must be in time "
                "order)");
        }
    }
}

}  // namespace peptkit::locate
