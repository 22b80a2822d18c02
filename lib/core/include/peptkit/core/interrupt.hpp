// Stopping long work on request (Ctrl-C, a signal, a caller's flag).
//
// Long loops (locating, simulating) poll a flag between pieces of work and throw Interrupted
// when it is set; outputs are then not committed, so nothing that looks finished is left.
#pragma once

#include <stdexcept>

namespace peptkit::core {

class Interrupted : public std::runtime_error {
  public:
    Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace peptkit::core
