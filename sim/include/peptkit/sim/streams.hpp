// The DEM's seeded random streams (core/random.hpp): one per term, so changing how one term
// draws leaves the others' numbers alone.
#pragma once

#include <cstdint>

namespace peptkit::sim {

enum class Stream : std::uint64_t {
    sites = 101,  // which lattice sites the particles take
    species,      // which species on which site
    diameter,     // each particle's diameter within its species' spread
    jitter,       // each particle's offset within its site
    tracers,      // which particles of each species are its tracers
};

}  // namespace peptkit::sim
